//! Mode shapes: FAST's polynomial shape function `SHP` (FAST_Mods.f90, module Modes) and the
//! [`BladeModeShapes`] interface through which the blade parameters (Coeff) and the structure
//! read blade modes.
//!
//! FAST v7 describes each blade and tower mode by a polynomial in the fractional span
//! `x = r / FlexL` with coefficients of `x^2 .. x^6` (PolyOrd = 6). CurveFAST (Larwood 2009,
//! section 3.2) replaces these by eigenvector mode shapes from CurveFEM and adds a torsion mode;
//! it plugs in here as another [`BladeModeShapes`] implementation.

#![allow(non_snake_case, non_upper_case_globals)]

/// Order of the mode-shape polynomials (FAST `PolyOrd`).
pub const PolyOrd: usize = 6;

/// Number of polynomial coefficients (powers 2..=PolyOrd). Coefficient arrays are FAST's
/// `(2:PolyOrd)` arrays 0-based: index `p` holds the coefficient of `x^(p+2)`.
pub const NCoef: usize = PolyOrd - 1;

/// FAST `SHP(Fract, FlexL, ModShpAry, Deriv)`: the mode shape (`deriv` 0), its slope
/// (`deriv` 1, per metre) or its curvature (`deriv` 2, per metre squared) at fractional span
/// `fract` of a flexible beam of length `flex_l`. Other `deriv` values give 0.
pub fn SHP(fract: f64, flex_l: f64, coef: &[f64; NCoef], deriv: u32) -> f64 {
    if deriv > 2 {
        return 0.0;
    }
    let mut shp = 0.0;
    for (p, &c) in coef.iter().enumerate() {
        let i = (p + 2) as u32; // power of this coefficient
        let factor = match deriv {
            0 => 1.0,
            1 => i as f64,
            _ => (i * (i - 1)) as f64,
        };
        if i == 2 && deriv == 2 {
            // the constant term of the curvature: no power of fract (FAST special-cases it)
            shp = c * factor / flex_l.powi(2);
        } else {
            shp += c * factor * fract.powi((i - deriv) as i32) / flex_l.powi(deriv as i32);
        }
    }
    shp
}

/// The blade modes of the model, in the per-blade DOF order of CurveFAST's table 3.2
/// (F1, E1, F2, T1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum BladeMode {
    /// First flapwise bending mode (FAST `DOF_BF(K,1)`).
    Flap1,
    /// First edgewise bending mode (FAST `DOF_BE(K,1)`).
    Edge1,
    /// Second flapwise bending mode (FAST `DOF_BF(K,2)`).
    Flap2,
    /// First torsion mode (CurveFAST `B<K>T1`); FAST v7 has none.
    Torsion1,
}

impl BladeMode {
    /// All modes in DOF order.
    pub const ALL: [BladeMode; 4] = [BladeMode::Flap1, BladeMode::Edge1, BladeMode::Flap2, BladeMode::Torsion1];
}

/// Blade mode shapes as the structural model reads them: for blade `blade` (0-based) and mode
/// `mode`, the modal deflection (`shape`, m per unit modal coordinate; rad for torsion), its
/// spanwise derivative (`slope`, 1/m) and second derivative (`curvature`, 1/m^2) at the
/// fractional span `fract` (0 at the root of the flexible blade, 1 at the tip), measured along
/// the mode's own principal direction before structural twist is applied.
///
/// FAST's polynomial modes are normalised so that `shape(.., 1.0) == 1` at the tip.
pub trait BladeModeShapes: std::fmt::Debug + Send + Sync {
    /// Whether this description provides `mode` (FAST polynomials: no torsion).
    fn has_mode(&self, mode: BladeMode) -> bool;
    /// The `deriv`-th spanwise derivative (0, 1 or 2) of the mode shape; 0 for a missing mode.
    fn eval(&self, blade: usize, mode: BladeMode, fract: f64, deriv: u32) -> f64;
    /// The mode shape.
    fn shape(&self, blade: usize, mode: BladeMode, fract: f64) -> f64 {
        self.eval(blade, mode, fract, 0)
    }
    /// The slope, d(shape)/dr (1/m).
    fn slope(&self, blade: usize, mode: BladeMode, fract: f64) -> f64 {
        self.eval(blade, mode, fract, 1)
    }
    /// The curvature, d^2(shape)/dr^2 (1/m^2).
    fn curvature(&self, blade: usize, mode: BladeMode, fract: f64) -> f64 {
        self.eval(blade, mode, fract, 2)
    }
}

/// FAST v7's blade modes: the sixth-order polynomials of the blade files (BldFl1Sh, BldFl2Sh,
/// BldEdgSh), evaluated with [`SHP`]. Arrays are per blade (0-based).
#[derive(Debug, Clone, PartialEq)]
pub struct PolynomialModeShapes {
    /// Flexible blade length (m), `TipRad - HubRad`.
    pub BldFlexL: f64,
    /// Flap mode 1 coefficients per blade; `[k][p]` is the coefficient of `x^(p+2)`.
    pub BldFl1Sh: Vec<[f64; NCoef]>,
    /// Flap mode 2 coefficients per blade.
    pub BldFl2Sh: Vec<[f64; NCoef]>,
    /// Edge mode 1 coefficients per blade.
    pub BldEdgSh: Vec<[f64; NCoef]>,
}

impl BladeModeShapes for PolynomialModeShapes {
    fn has_mode(&self, mode: BladeMode) -> bool {
        mode != BladeMode::Torsion1
    }

    fn eval(&self, blade: usize, mode: BladeMode, fract: f64, deriv: u32) -> f64 {
        let coef = match mode {
            BladeMode::Flap1 => &self.BldFl1Sh[blade],
            BladeMode::Flap2 => &self.BldFl2Sh[blade],
            BladeMode::Edge1 => &self.BldEdgSh[blade],
            BladeMode::Torsion1 => return 0.0,
        };
        SHP(fract, self.BldFlexL, coef, deriv)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shp_matches_hand_polynomial() {
        // 0.5 x^2 + 0.5 x^3 on a 10 m beam at x = 0.4
        let c = [0.5, 0.5, 0.0, 0.0, 0.0];
        let x: f64 = 0.4;
        assert!((SHP(x, 10.0, &c, 0) - (0.5 * x * x + 0.5 * x.powi(3))).abs() < 1e-15);
        assert!((SHP(x, 10.0, &c, 1) - (1.0 * x + 1.5 * x * x) / 10.0).abs() < 1e-15);
        assert!((SHP(x, 10.0, &c, 2) - (1.0 + 3.0 * x) / 100.0).abs() < 1e-15);
        assert_eq!(SHP(x, 10.0, &c, 3), 0.0);
        // curvature at the root is the x^2 term alone
        assert!((SHP(0.0, 10.0, &c, 2) - 0.01).abs() < 1e-15);
    }
}
