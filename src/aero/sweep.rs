//! CurveFAST's sweep-corrected aerodynamics (Larwood 2009, section 3.4.2, eqs. 3.26-3.27;
//! docs/curvefast-aero.md).
//!
//! AeroDyn resolves the relative velocity on the first two rows of the element marker
//! (ELEMFRC's VN and VT), so when the structure makes row 2 the local reference (spanwise)
//! axis of the swept element, the spanwise component is already removed and the lift acts on
//! the normal component, as in the Adams model. What is left is the drag: eq. 3.26 divides
//! the drag coefficient by cos²Λ so that the drag acts on the full relative velocity.

use super::types::Marker;
use nalgebra::Vector3;

/// Largest local sweep angle (deg) for which the correction runs; beyond it cos²Λ < 0.25 and
/// the strip assumption behind eq. 3.26 has long lost its meaning.
pub const MAX_SWEEP_DEG: f64 = 60.0;

/// Sweep angle (deg) past which the dissertation reports the correction as unverified
/// (the STAR lifting-surface comparison held to about 20°); runs go on with a warning.
pub const VERIFIED_SWEEP_DEG: f64 = 20.0;

/// The local sweep angle Λ of one element and the drag factor 1/cos²Λ of eq. 3.26.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepCorrection {
    /// Λ = γ − β (rad), positive when the reference axis turns from the pitch axis toward row 1
    /// of the blade-root frame (FAST's i2, toward the trailing edge: aft sweep).
    pub lambda: f64,
    /// 1 / cos²Λ, the factor on CD.
    pub cd_factor: f64,
}

/// Fig. 3.4 and eq. 3.26: the local sweep angle Λ, the angle between the rotational velocity
/// (normal to the radial position vector) and the normal to the local reference axis, which is
/// the angle between the radial position vector and the reference-axis tangent.
///
/// Both are measured from the pitch axis in the plane of the pitch axis and the rotor-plane
/// direction normal to it (rows 2 and 1 of the blade-root marker, FAST's i3 and i2), as the
/// dissertation measures them with no out-of-plane curvature:
/// β = atan2(d·i2, d·i3) for the position d of the element from the rotor apex (`hub_position`),
/// γ = atan2(t·i2, t·i3) for the element's reference axis t (row 2 of its marker), Λ = γ − β.
/// Coning, flap deflection and pitch tilt t and d out of that plane and leave Λ alone; in-plane
/// (edgewise) deflection and presweep change it.
pub fn sweep_correction(root: &Marker, hub_position: &Vector3<f64>, element: &Marker) -> SweepCorrection {
    let pitch_axis = root.axis(2);
    let in_plane = root.axis(1);
    let d = element.position - hub_position;
    let t = element.axis(2);
    let beta = d.dot(&in_plane).atan2(d.dot(&pitch_axis));
    let gamma = t.dot(&in_plane).atan2(t.dot(&pitch_axis));
    let lambda = gamma - beta;
    let c = lambda.cos();
    SweepCorrection { lambda, cd_factor: 1.0 / (c * c) }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3;

    fn rows(r0: Vector3<f64>, r1: Vector3<f64>, r2: Vector3<f64>) -> Matrix3<f64> {
        Matrix3::new(r0[0], r0[1], r0[2], r1[0], r1[1], r1[2], r2[0], r2[1], r2[2])
    }

    /// Blade-root frame of a blade pointing up (i3 = z), i1 downwind (x), i2 = i3 x i1 = y.
    fn root() -> Marker {
        let (x, y, z) = (Vector3::x(), Vector3::y(), Vector3::z());
        Marker { position: 1.5 * z, orientation: rows(x, y, z), ..Default::default() }
    }

    /// An element at `pos` whose reference axis is turned by `gamma` from z toward y.
    fn element(pos: Vector3<f64>, gamma: f64) -> Marker {
        let (s, c) = gamma.sin_cos();
        let t = Vector3::new(0.0, s, c);
        let e1 = Vector3::new(0.0, c, -s);
        Marker { position: pos, orientation: rows(e1.cross(&t), e1, t), ..Default::default() }
    }

    #[test]
    fn straight_element_has_no_sweep() {
        let s = sweep_correction(&root(), &Vector3::zeros(), &element(Vector3::new(0.0, 0.0, 20.0), 0.0));
        assert_eq!(s.lambda, 0.0);
        assert_eq!(s.cd_factor, 1.0);
    }

    #[test]
    fn swept_tangent_minus_position_angle() {
        // Eq. 3.27 with a 2.8 m tip sweep, quadratic from 40% of a 37.4 m blade: at the tip the
        // tangent is at atan(2 * 2.8 / 22.44) and the position vector at atan(2.8 / 39.15).
        let (ys, l, hub): (f64, f64, f64) = (2.8, 37.4, 1.75);
        let gamma = (2.0 * ys / (0.6 * l)).atan();
        let pos = Vector3::new(0.0, ys, hub + l);
        let s = sweep_correction(&root(), &Vector3::zeros(), &element(pos, gamma));
        let beta = (ys / (hub + l)).atan();
        assert!((s.lambda - (gamma - beta)).abs() < 1e-14);
        assert!((s.cd_factor - 1.0 / (gamma - beta).cos().powi(2)).abs() < 1e-14);
        assert!(s.lambda > 0.0, "aft sweep (toward i2) is positive");
        // Forward sweep: same factor, opposite sign.
        let f = sweep_correction(&root(), &Vector3::zeros(), &element(Vector3::new(0.0, -ys, hub + l), -gamma));
        assert!((f.lambda + s.lambda).abs() < 1e-14 && (f.cd_factor - s.cd_factor).abs() < 1e-14);
    }

    #[test]
    fn flap_and_cone_do_not_count_as_sweep() {
        // Reference axis and position both tilted downwind (x): no in-plane angle.
        let a: f64 = 0.2;
        let t = Vector3::new(a.sin(), 0.0, a.cos());
        let e1 = Vector3::y();
        let m = Marker { position: 30.0 * t, orientation: rows(e1.cross(&t), e1, t), ..Default::default() };
        let s = sweep_correction(&root(), &Vector3::zeros(), &m);
        assert!(s.lambda.abs() < 1e-15 && (s.cd_factor - 1.0).abs() < 1e-15);
    }

    #[test]
    fn pitch_keeps_the_in_plane_projection() {
        // Pitch θ turns the presweep (along j2) about i3, FAST's -z rotation: j2 = sin θ i1 +
        // cos θ i2. Only the in-plane part counts: tan γ' = tan γ cos θ, tan β' = tan β cos θ.
        let (th, g, ys, r): (f64, f64, f64, f64) = (0.3, 0.2, 2.0, 30.0);
        let j2 = Vector3::new(th.sin(), th.cos(), 0.0);
        let t = g.cos() * Vector3::z() + g.sin() * j2;
        let e1 = t.cross(&Vector3::new(th.cos(), -th.sin(), 0.0)).normalize();
        let m = Marker { position: r * Vector3::z() + ys * j2, orientation: rows(e1.cross(&t), e1, t), ..Default::default() };
        let s = sweep_correction(&root(), &Vector3::zeros(), &m);
        let want = (g.tan() * th.cos()).atan() - (ys / r * th.cos()).atan();
        assert!((s.lambda - want).abs() < 1e-14, "{} vs {want}", s.lambda);
    }

    #[test]
    fn radial_offset_alone_is_sweep_against_the_position_vector() {
        // A straight element parallel to the pitch axis but offset in the rotor plane: the
        // rotational velocity is normal to the position vector, not to the axis, so Λ = -β.
        let pos = Vector3::new(0.0, 1.0, 20.0);
        let s = sweep_correction(&root(), &Vector3::zeros(), &element(pos, 0.0));
        assert!((s.lambda + (1.0f64 / 20.0).atan()).abs() < 1e-14);
    }
}
