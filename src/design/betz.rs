//! The Betz-optimum blade of Gasch and Twele (*Wind Power Plants*, ch. 5, "blade design
//! according to Betz"), which Larwood (2009, section 4.3.1) used for the Curve1500 planform.
//!
//! Derivation (no drag, no wake rotation, optimum axial induction a = 1/3): with the local
//! speed ratio λ_r = λ r / R the inflow angle is tan φ = (1 − a) V / (Ω r) = 2 / (3 λ_r) and the
//! relative speed W = V sqrt(λ_r² + 4/9). Momentum on an annulus gives
//! dT = 4π r ρ V² a (1 − a) dr = (8/9) π r ρ V² dr; the blade elements give
//! dT = B ½ ρ W² c C_L cos φ dr with cos φ = λ_r / sqrt(λ_r² + 4/9). Equating the two,
//!
//!   c(r) = 16 π R / (9 B C_L λ sqrt(λ_r² + 4/9)),
//!
//! and the twist that sets the design angle of attack α_D is θ(r) = φ(r) − α_D.

use crate::input::airfoil::AirfoilFile;

/// Betz-optimum chord (m) at radius `r` of a rotor of tip radius `tip_rad` with `blades`
/// blades, design lift coefficient `cl` and design tip-speed ratio `tsr` (Gasch and Twele).
pub fn chord(r: f64, tip_rad: f64, blades: usize, cl: f64, tsr: f64) -> f64 {
    let lr = tsr * r / tip_rad;
    16.0 * std::f64::consts::PI * tip_rad / (9.0 * blades as f64 * cl * tsr * (lr * lr + 4.0 / 9.0).sqrt())
}

/// Betz inflow angle φ (rad) at radius `r`: tan φ = 2 / (3 λ_r).
pub fn inflow_angle(r: f64, tip_rad: f64, tsr: f64) -> f64 {
    (2.0 / (3.0 * tsr * r / tip_rad)).atan()
}

/// Betz twist θ = φ − α_D (rad) for the design angle of attack `alpha_d` (rad).
pub fn twist(r: f64, tip_rad: f64, tsr: f64, alpha_d: f64) -> f64 {
    inflow_angle(r, tip_rad, tsr) - alpha_d
}

/// The design point of an airfoil: the angle of attack of maximum lift-to-drag ratio.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DesignPoint {
    /// Angle of attack (rad).
    pub alpha: f64,
    pub cl: f64,
    pub cd: f64,
}

impl DesignPoint {
    pub fn lift_to_drag(&self) -> f64 {
        self.cl / self.cd
    }
}

/// The row of maximum C_L / C_D of the airfoil's first table, over attached-flow angles
/// (−10° to 20°, C_D > 0), as read off a table by hand; None when no row qualifies.
pub fn max_lift_to_drag(foil: &AirfoilFile) -> Option<DesignPoint> {
    let t = foil.tables.first()?;
    let (lo, hi) = (-10f64.to_radians(), 20f64.to_radians());
    foil.AL
        .iter()
        .enumerate()
        .filter(|&(k, &a)| a >= lo && a <= hi && t.CD[k] > 0.0)
        .map(|(k, &a)| DesignPoint { alpha: a, cl: t.CL[k], cd: t.CD[k] })
        .max_by(|p, q| p.lift_to_drag().total_cmp(&q.lift_to_drag()))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// R = 27 m, B = 3, C_L = 1, λ = 6 at r/R = 2/3: λ_r = 4, c = 8π / sqrt(148) = 2.065899 m by hand.
    #[test]
    fn chord_by_hand() {
        let c = chord(18.0, 27.0, 3, 1.0, 6.0);
        assert!((c - 8.0 * std::f64::consts::PI / 148f64.sqrt()).abs() < 1e-12, "{c}");
        assert!((c - 2.065899).abs() < 1e-6);
        // c scales as 1/(B C_L)
        assert!((chord(18.0, 27.0, 2, 0.5, 6.0) - 3.0 * c).abs() < 1e-12);
    }

    /// λ_r = 4: tan φ = 1/6, φ = 9.4623°; twist = φ − α_D.
    #[test]
    fn twist_by_hand() {
        let phi = inflow_angle(18.0, 27.0, 6.0).to_degrees();
        assert!((phi - 9.462322).abs() < 1e-6, "{phi}");
        let th = twist(18.0, 27.0, 6.0, 5f64.to_radians()).to_degrees();
        assert!((th - 4.462322).abs() < 1e-6, "{th}");
    }
}
