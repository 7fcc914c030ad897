//! The AeroDyn 13 interface types (SharedTypes.f90: Marker, Load, AllAeroMarkers, AllAeroLoads,
//! AeroConfig), in AeroDyn's coordinate convention.
//!
//! AeroDyn's inertial frame, as FAST fills it (FAST.f90, RtHS, the "ADAeroMarkers" block):
//! x downwind (FAST's z1 / xi), y to the left looking downwind (FAST's -z3 / yi), z up (FAST's z2 / zi),
//! origin at the undeflected tower centreline on the nominal tower-base height (FAST subtracts PtfmRef).
//! A FAST vector `v` in the (z1, z2, z3) system becomes `[v[0], -v[2], v[1]]` here.
//!
//! Orientations are direction cosine matrices stored by rows, exactly as AeroDyn's
//! `Orientation(i,:)`: row `i` (0-based here) is the i-th axis of the marker's frame expressed in the
//! inertial frame. For a blade element FAST sets row 0 to its te1 (chordwise, toward the trailing
//! edge in the rotor plane), row 1 to te2, row 2 to te3 (spanwise), each converted as above.

use nalgebra::{Matrix3, Vector3};

/// A FAST vector in its (z1, z2, z3) inertial system (z1 downwind, z2 up, z3 lateral) in
/// AeroDyn's (x, y, z): `[v[0], -v[2], v[1]]` (FAST.f90, RtHS).
#[inline]
pub fn from_fast(v: &[f64; 3]) -> Vector3<f64> {
    Vector3::new(v[0], -v[2], v[1])
}

/// A FAST position measured from the inertial origin in AeroDyn's frame, whose origin is at
/// the nominal tower base: FAST subtracts PtfmRef from the height.
#[inline]
pub fn position_from_fast(r: &[f64; 3], ptfm_ref: f64) -> Vector3<f64> {
    Vector3::new(r[0], -r[2], r[1] - ptfm_ref)
}

/// An orientation from three FAST unit vectors, each converted with [`from_fast`] into a row.
/// FAST fills the AeroDyn orientations this way with: blade elements (te1, te2, te3), blade
/// roots (i1, i2, i3), hub (e1, e2, e3), rotor-furl (c1, -c3, c2), nacelle (d1, -d3, d2).
/// Rotation velocities are FAST's AngVelEL (hub), AngVelER (rotor-furl), AngVelEN (nacelle) and
/// AngVelEX (tower, i.e. the platform), element translation velocities LinVelES, all converted
/// with [`from_fast`].
pub fn orientation_from_fast(r0: &[f64; 3], r1: &[f64; 3], r2: &[f64; 3]) -> Matrix3<f64> {
    let (a, b, c) = (from_fast(r0), from_fast(r1), from_fast(r2));
    Matrix3::new(a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2])
}

/// A point with a frame attached and its motion (SharedTypes `Marker`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Marker {
    /// Position in the AeroDyn inertial frame (m).
    pub position: Vector3<f64>,
    /// Direction cosine matrix, rows are the marker's axes in the inertial frame (AeroDyn `Orientation`).
    pub orientation: Matrix3<f64>,
    /// Translational velocity in the inertial frame (m/s).
    pub translation_vel: Vector3<f64>,
    /// Angular velocity in the inertial frame (rad/s).
    pub rotation_vel: Vector3<f64>,
}

impl Default for Marker {
    fn default() -> Self {
        Marker {
            position: Vector3::zeros(),
            orientation: Matrix3::identity(),
            translation_vel: Vector3::zeros(),
            rotation_vel: Vector3::zeros(),
        }
    }
}

impl Marker {
    /// Marker from FAST quantities: position from the inertial origin (PtfmRef subtracted),
    /// the three FAST frame vectors of [`orientation_from_fast`], and FAST velocities.
    pub fn from_fast(
        position: &[f64; 3],
        ptfm_ref: f64,
        frame: [&[f64; 3]; 3],
        translation_vel: &[f64; 3],
        rotation_vel: &[f64; 3],
    ) -> Marker {
        Marker {
            position: position_from_fast(position, ptfm_ref),
            orientation: orientation_from_fast(frame[0], frame[1], frame[2]),
            translation_vel: from_fast(translation_vel),
            rotation_vel: from_fast(rotation_vel),
        }
    }

    /// Row `i` (0-based) of the orientation: the marker's i-th axis in inertial coordinates.
    #[inline]
    pub fn axis(&self, i: usize) -> Vector3<f64> {
        Vector3::new(self.orientation[(i, 0)], self.orientation[(i, 1)], self.orientation[(i, 2)])
    }
}

/// A force and a moment (SharedTypes `Load`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Load {
    pub force: Vector3<f64>,
    pub moment: Vector3<f64>,
}

/// The markers the structural side passes to AeroDyn every call (SharedTypes `AllAeroMarkers`
/// for the blade elements, plus the turbine components FAST passes as `ADInterfaceComponents`).
///
/// `blade[k][j]` is element `j` of blade `k` (AeroDyn stores `Blade(J,K)`); its position is the
/// element's aerodynamic centre, its `translation_vel` the element's velocity (FAST passes the
/// velocity of the blade analysis node), its orientation the element frame described in the module
/// docs. `blade_root[k]` is FAST's `ADInterfaceComponents%Blade(k)` (the coned blade-root frame
/// whose row 0 is the rotor-normal of blade k, used for the element pitch). `hub`, `rotor_furl`,
/// `nacelle`, `tower` (tower base) are the interface components of AD_CalculateLoads; `tail` is
/// carried for completeness (AeroDyn 13 computes no tail loads; FAST's TFinAero uses
/// [`crate::aero::AeroDyn::wind_with_disturbance`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AeroMarkers {
    pub blade: Vec<Vec<Marker>>,
    pub blade_root: Vec<Marker>,
    pub hub: Marker,
    pub rotor_furl: Marker,
    pub nacelle: Marker,
    pub tower: Marker,
    pub tail: Marker,
}

impl AeroMarkers {
    /// Markers sized for `num_blades` x `num_elements`, every marker at its default.
    pub fn new(num_blades: usize, num_elements: usize) -> Self {
        AeroMarkers {
            blade: vec![vec![Marker::default(); num_elements]; num_blades],
            blade_root: vec![Marker::default(); num_blades],
            ..Default::default()
        }
    }
}

/// The loads AeroDyn returns (SharedTypes `AllAeroLoads`): `blade[k][j]` per unit span length
/// (N/m and N·m/m) in the element frame of the marker: force[0] along marker row 0 (normal to the
/// chord line plane, FAST's te1), force[1] along marker row 1 (te2), moment[2] the pitching moment
/// about the span axis. AeroDyn divides the element loads by DR; multiply by the element length to
/// get the element force.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AeroLoads {
    pub blade: Vec<Vec<Load>>,
}

/// The initial configuration of the turbine passed to AD_Init (SharedTypes `AeroConfig`).
///
/// `blade[k]` is the blade-root marker of blade k (position at the root on the hub radius, rows of
/// the orientation as FAST_IO.f90 sets them: row 2 the coned span axis), `blade_length` is
/// TipRad - HubRad, `hub` the hub (apex) marker whose row 0 is the shaft axis.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AeroConfig {
    pub blade: Vec<Marker>,
    pub blade_length: f64,
    pub hub: Marker,
    pub rotor_furl: Marker,
    pub nacelle: Marker,
    pub tail_fin: Marker,
    pub tower: Marker,
    pub substructure: Marker,
    pub foundation: Marker,
    /// CurveFAST: sweep-corrected drag (the blade file's SweepAero) per blade; blades beyond
    /// the list (all of them when it is empty, as for every FAST deck) are uncorrected.
    pub sweep_aero: Vec<bool>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fast_conversion() {
        // FAST z2 (up) is AeroDyn z; FAST z3 is AeroDyn -y.
        assert_eq!(from_fast(&[1.0, 2.0, 3.0]), Vector3::new(1.0, -3.0, 2.0));
        assert_eq!(position_from_fast(&[0.0, 90.0, 0.0], 10.0), Vector3::new(0.0, 0.0, 80.0));
        let o = orientation_from_fast(&[1.0, 0.0, 0.0], &[0.0, 0.0, -1.0], &[0.0, 1.0, 0.0]);
        assert_eq!(o, Matrix3::identity());
        let m = Marker::from_fast(&[1.0, 2.0, 3.0], 0.0, [&[1.0, 0.0, 0.0], &[0.0, 0.0, -1.0], &[0.0, 1.0, 0.0]], &[0.0; 3], &[5.0, 0.0, 0.0]);
        assert_eq!(m.rotation_vel, Vector3::new(5.0, 0.0, 0.0));
        assert_eq!(m.axis(2), Vector3::new(0.0, 0.0, 1.0));
    }
}

impl AeroConfig {
    /// The configuration FAST_IO.f90 builds before AD_Init for a rigid rotor with `num_blades`
    /// blades, precone `precone[k]` (rad), hub radius `hub_rad` and tip radius `tip_rad`: blade
    /// roots at `hub_rad` along the coned span axis, hub at the origin, shaft along +x.
    pub fn fast_initial(precone: &[f64], hub_rad: f64, tip_rad: f64) -> Self {
        let blade = precone
            .iter()
            .map(|&pc| {
                let (s, c) = pc.sin_cos();
                let orientation = Matrix3::new(c, 0.0, -s, 0.0, 1.0, 0.0, s, 0.0, c);
                Marker {
                    position: Vector3::new(s * hub_rad, 0.0, c * hub_rad),
                    orientation,
                    ..Default::default()
                }
            })
            .collect();
        AeroConfig { blade, blade_length: tip_rad - hub_rad, ..Default::default() }
    }
}
