//! The finite-element model: nodes in the pitched blade system j, elements, clamps, and the
//! element transformations [Λ1], [Λ2] of section 2.2.1; the rotor-speed vector for pitch and
//! precone (eqs. 2.1-2.2, with FAST's SetCoordSy sign conventions).

use super::elements::{Mat3, Section, Vec3};
use crate::error::{Error, Result};

/// One node: position in the pitched j system measured from the rotor apex (the rotation
/// axis passes through the origin along g1), the section properties there, and the
/// structural twist θs (rad, positive toward feather as FAST's StrcTwst).
#[derive(Debug, Clone, PartialEq)]
pub struct Node {
    pub pos: [f64; 3],
    pub section: Section,
    pub twist: f64,
}

/// An element from its inboard node `a` to its outboard node `b` (the axial force runs from
/// the tip towards the clamp, eq. 2.43).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Element {
    pub a: usize,
    pub b: usize,
}

/// A frame of beam elements with its clamped nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    pub nodes: Vec<Node>,
    pub elements: Vec<Element>,
    /// Nodes with all six DOFs fixed (the blade root; both ends for a fixed-fixed beam).
    pub clamped: Vec<usize>,
    /// The node whose motion normalises the modes (the blade tip).
    pub tip: usize,
}

impl Model {
    /// A chain of elements through `nodes` in order, clamped at the first node, tip at the last.
    pub fn chain(nodes: Vec<Node>) -> Self {
        let n = nodes.len();
        let elements = (1..n).map(|i| Element { a: i - 1, b: i }).collect();
        Model { nodes, elements, clamped: vec![0], tip: n.saturating_sub(1) }
    }

    pub fn n_dof(&self) -> usize {
        6 * self.nodes.len()
    }
}

/// Geometry of one element: its length and [R] = [T_EP] = [Λ2][Λ1] (eq. 2.7, section 2.2.1),
/// whose rows are the principal axes x, y, z in j components.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    pub length: f64,
    pub r: Mat3,
}

impl Frame {
    /// The unit vector {s} along the element (eq. 2.8): the third row of [R].
    pub fn axis(&self) -> Vec3 {
        Vec3::new(self.r[(2, 0)], self.r[(2, 1)], self.r[(2, 2)])
    }
}

/// [Λ1] of section 2.2.1 from the direction cosines (l, m, n) of the element axis, then [Λ2]
/// for the structural twist θs about -z (FAST's Lj1 = cos θs j1 - sin θs j2).
///
/// [Λ1] is undefined when the element is parallel to j1 (d = √(m² + n²) = 0); that element is
/// refused with an error naming it (`what` says which element).
pub fn element_frame(pa: &[f64; 3], pb: &[f64; 3], twist: f64, what: &str) -> Result<Frame> {
    let dx = [pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]];
    let length = (dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]).sqrt();
    if !(length > 0.0) || !length.is_finite() {
        return Err(Error::Unsupported(format!("{what} has zero length (its two nodes coincide)")));
    }
    let (l, m, n) = (dx[0] / length, dx[1] / length, dx[2] / length);
    let d = (m * m + n * n).sqrt();
    if d < 1e-9 {
        return Err(Error::Unsupported(format!(
            "{what} lies along the j1 (rotor-axis) direction: the transformation [Λ1] of \
             section 2.2.1 is undefined there (d = 0); the two nodes would sit at the same \
             radial position"
        )));
    }
    let lambda1 = Mat3::new(
        d, -l * m / d, -l * n / d, //
        0.0, n / d, -m / d, //
        l, m, n,
    );
    let (c, s) = (twist.cos(), twist.sin());
    let lambda2 = Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
    Ok(Frame { length, r: lambda2 * lambda1 })
}

/// The rotor angular velocity in j components (rad/s) for rotor speed `rpm`, blade pitch and
/// precone (rad). FAST's SetCoordSy: i1 = cos β g1 - sin β g3, i3 = sin β g1 + cos β g3,
/// j1 = cos θp i1 - sin θp i2, j2 = sin θp i1 + cos θp i2; the rotor spins about g1, so
/// ω = Ω (cos β cos θp, cos β sin θp, sin β) in j.
pub fn rotation_vector(rpm: f64, pitch: f64, precone: f64) -> [f64; 3] {
    let w = rpm * std::f64::consts::PI / 30.0;
    [w * precone.cos() * pitch.cos(), w * precone.cos() * pitch.sin(), w * precone.sin()]
}

/// The skew matrix [Ω] with [Ω]x = ω × x (eq. 2.5 for ω along X).
pub fn skew(w: &[f64; 3]) -> Mat3 {
    Mat3::new(0.0, -w[2], w[1], w[2], 0.0, -w[0], -w[1], w[0], 0.0)
}

/// [Ω]ᵀ[Ω] = Ω²I - ωωᵀ (eq. 2.16 for ω along X): the centrifugal acceleration is this
/// matrix times the position.
pub fn centrifugal(w: &[f64; 3]) -> Mat3 {
    let v = Vec3::new(w[0], w[1], w[2]);
    Mat3::identity() * v.norm_squared() - v * v.transpose()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_frame_is_twist_only() {
        let f = element_frame(&[0.0, 0.0, 1.0], &[0.0, 0.0, 3.0], 0.2, "e").unwrap();
        assert!((f.length - 2.0).abs() < 1e-15);
        let (c, s) = (0.2f64.cos(), 0.2f64.sin());
        let want = Mat3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0);
        assert!((f.r - want).abs().max() < 1e-15);
    }

    #[test]
    fn frame_is_orthonormal_and_right_handed() {
        let f = element_frame(&[0.1, -0.3, 1.0], &[0.5, 0.4, 1.8], -0.7, "e").unwrap();
        assert!((f.r * f.r.transpose() - Mat3::identity()).abs().max() < 1e-14);
        assert!((f.r.determinant() - 1.0).abs() < 1e-14);
        let ax = f.axis();
        let d = Vec3::new(0.4, 0.7, 0.8).normalize();
        assert!((ax - d).norm() < 1e-14);
        // y stays normal to j1 before the twist: Λ1's second row has no j1 component.
        let l1 = element_frame(&[0.1, -0.3, 1.0], &[0.5, 0.4, 1.8], 0.0, "e").unwrap();
        assert_eq!(l1.r[(1, 0)], 0.0);
    }

    #[test]
    fn element_along_rotor_axis_is_refused() {
        let e = element_frame(&[0.0, 0.0, 1.0], &[2.0, 0.0, 1.0], 0.0, "element 3").unwrap_err();
        let msg = e.to_string();
        assert!(msg.contains("element 3") && msg.contains("d = 0"), "{msg}");
    }

    #[test]
    fn rotation_vector_conventions() {
        let w = rotation_vector(30.0 / std::f64::consts::PI, 0.0, 0.0);
        assert_eq!(w, [1.0, 0.0, 0.0]);
        // Precone tilts the blade downwind: the rotor axis gains a +j3 component.
        let w = rotation_vector(30.0 / std::f64::consts::PI, 0.0, 0.1);
        assert!((w[2] - 0.1f64.sin()).abs() < 1e-15);
        let s = centrifugal(&[1.0, 0.0, 0.0]);
        assert_eq!(s, Mat3::new(0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0));
        let x = Vec3::new(0.3, 0.2, -0.5);
        let wv = [0.4, -0.1, 0.9];
        let wx = Vec3::new(wv[0], wv[1], wv[2]);
        assert!((skew(&wv) * x - wx.cross(&x)).norm() < 1e-15);
        assert!((centrifugal(&wv) * x + wx.cross(&wx.cross(&x))).norm() < 1e-15);
    }
}
