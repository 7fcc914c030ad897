//! Blade-element momentum (EQUIL): AeroDyn's VIND iteration on AXIND, the Prandtl tip/hub-loss
//! factors (GetPrandtlLoss, GetTipLoss with the Georgia Tech correction), the skewed-wake
//! correction VNMOD and GetReynolds.

use super::airfoil::{clcd, mpi2pi, OutsideTable};
use super::params::{AirfoilSet, TipLoss, VIND_MAX_ITERATIONS};
use std::f64::consts::{FRAC_PI_2, PI};

/// GetPrandtlLoss: F = (2/pi) acos(exp(-|c / sin phi|)), 1 when |sin phi| < 1e-4 or the
/// exponent exceeds 7.
#[inline]
pub fn prandtl_loss(lcnst: f64, sphi: f64) -> f64 {
    if sphi.abs() < 1e-4 {
        return 1.0;
    }
    let f = (lcnst / sphi).abs();
    if f < 7.0 {
        (-f).exp().acos() / FRAC_PI_2
    } else {
        1.0
    }
}

/// GetReynolds: element Reynolds number in millions.
#[inline]
pub fn reynolds(speed: f64, chord: f64, kin_visc: f64) -> f64 {
    1.0e-6 * speed * chord / kin_visc
}

/// The saved state of GetTipLoss's Georgia Tech correction: the element nearest r/R = 0.7 and
/// its Prandtl factor, found during the first pass through the elements.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GTechState {
    first_pass: bool,
    dist_to_pt7: f64,
    jpt7: Option<usize>,
    tl_pt7: f64,
}

impl Default for GTechState {
    fn default() -> Self {
        GTechState { first_pass: true, dist_to_pt7: 0.7, jpt7: None, tl_pt7: 0.0 }
    }
}

/// GetTipLoss for element `j` (0-based) of `nelm`.
pub fn tip_loss(
    model: TipLoss,
    j: usize,
    nelm: usize,
    tlcnst: f64,
    sphi: f64,
    rlocal: f64,
    r: f64,
    g: &mut GTechState,
) -> f64 {
    let mut tl = prandtl_loss(tlcnst, sphi);
    if model != TipLoss::GTech {
        return tl;
    }
    let pr = rlocal / r;
    if g.first_pass {
        if (pr - 0.7).abs() < g.dist_to_pt7 {
            g.dist_to_pt7 = (pr - 0.7).abs();
            g.jpt7 = Some(j);
            g.tl_pt7 = tl;
        }
        if j + 1 == nelm {
            g.first_pass = false;
        } else {
            return tl;
        }
    }
    if g.jpt7 == Some(j) {
        g.tl_pt7 = tl;
    }
    if pr >= 0.7 {
        tl = (tl.powf(0.85) + 0.5) / 2.0;
    } else {
        tl = 1.0 - pr * (1.0 - g.tl_pt7) / 0.7;
    }
    tl
}

/// The fixed inputs of one element's induction solution.
#[derive(Debug, Clone, Copy)]
pub struct InductionInputs {
    /// Wind velocity normal to the element plane (VNW), element normal velocity (VNB),
    /// tangential velocity (VT), squared rotor-normal wind (VNROTOR2).
    pub vnw: f64,
    pub vnb: f64,
    pub vt: f64,
    pub vnrotor2: f64,
    pub pitnow: f64,
    pub rlocal: f64,
    pub r: f64,
    pub chord: f64,
    pub num_blades: usize,
    pub j: usize,
    pub nelm: usize,
    pub tlcnst: f64,
    pub hlcnst: f64,
}

/// The model switches AXIND uses.
#[derive(Debug, Clone, Copy)]
pub struct InductionModels {
    pub tip: TipLoss,
    pub hub: bool,
    pub swirl: bool,
    /// EquilDT (PROP-PC tangential induction with drag).
    pub equil_dt: bool,
    /// EqAIDmult (1 with EQUILDA/DB, else 0).
    pub eq_aid_mult: f64,
    pub atoler: f64,
    /// CurveFAST's 1/cos²Λ on the drag coefficient (eq. 3.26), 1 for AeroDyn.
    pub cd_factor: f64,
}

/// AXIND: one update of the axial (`a2`) and tangential (`a2p`, in/out) induction factors.
#[allow(clippy::too_many_arguments)]
pub fn axind(
    inp: &InductionInputs,
    m: &InductionModels,
    foil: &AirfoilSet,
    foil_index: usize,
    solfact: f64,
    vt2_inv: f64,
    a2: f64,
    a2p: &mut f64,
    multab_loc: &mut f64,
    gtech: &mut GTechState,
) -> Result<f64, OutsideTable> {
    let vna = inp.vnw * (1.0 - a2) + inp.vnb;
    let vta = inp.vt * (1.0 + *a2p);
    let phi = vna.atan2(vta);
    let alpha = mpi2pi(phi - inp.pitnow);
    let (cla, cda, _) = clcd(foil, foil_index, alpha, multab_loc)?;
    let cda = cda * m.cd_factor;
    let w2 = vna * vna + vta * vta;
    let sphi = vna / w2.sqrt();
    let cphi = phi.cos();
    let mut ch = w2 * solfact * (cla * cphi + m.eq_aid_mult * cda * sphi);
    let tiploss = if m.tip != TipLoss::None {
        tip_loss(m.tip, inp.j, inp.nelm, inp.tlcnst, sphi, inp.rlocal, inp.r, gtech)
    } else {
        1.0
    };
    let hubloss = if m.hub { prandtl_loss(inp.hlcnst, sphi) } else { 1.0 };
    let loss = tiploss * hubloss;
    if ch.abs() > 2.0 {
        ch = 2.0f64.copysign(ch);
    }
    let a_new = if ch < 0.96 * loss {
        0.5 * (1.0 - (1.0 - ch / loss).sqrt())
    } else {
        0.1432 + (-0.55106 + 0.6427 * ch / loss).sqrt()
    };
    if m.swirl {
        if m.equil_dt {
            let sgn = |v: f64, s: f64| v.abs().copysign(s);
            let k = solfact * (1.0 + *a2p) * inp.vnrotor2 / (4.0 * loss);
            *a2p = if sphi.abs() > 0.01 && cphi.abs() > 0.01 {
                k * (cla * sphi - cda * cphi) / (sphi * cphi)
            } else if sphi.abs() > 0.01 {
                k * (cla * sphi - cda * sgn(0.01, cphi)) / (sphi * sgn(0.01, cphi))
            } else {
                k * (cla * sgn(0.01, sphi) - cda * cphi) / (sgn(0.01, sphi) * cphi)
            };
        } else {
            let arg = 1.0 + 4.0 * loss * a_new * inp.vnw * vna * vt2_inv;
            *a2p = if arg < 0.0 { 0.0 } else { 0.5 * (-1.0 + arg.sqrt()) };
        }
    } else {
        *a2p = 0.0;
    }
    Ok(a_new)
}

/// What VIND did, for the caller's warnings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VindOutcome {
    Converged,
    /// VNROTOR2 < 0.1: no induction.
    LowInflow,
    /// |VNB| > 100 or |VT| > 400 m/s: induction skipped (AeroDyn's VINDERR warning).
    HighVelocity,
    /// 1000 iterations without convergence: previous factors kept.
    NotConverged,
}

/// The per-element memory of VIND: the last converged factors (OLD_A_NS, OLD_AP_NS).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct VindMemory {
    pub a: f64,
    pub ap: f64,
}

/// VIND: the relaxed fixed-point iteration on AXIND. Returns the axial factor, updates the
/// tangential factor `ap` and the tangential velocity (VT * (1 + a')) and the memory.
#[allow(clippy::too_many_arguments)]
pub fn vind(
    inp: &InductionInputs,
    m: &InductionModels,
    foil: &AirfoilSet,
    foil_index: usize,
    mem: &mut VindMemory,
    a: &mut f64,
    ap: &mut f64,
    vt: &mut f64,
    multab_loc: &mut f64,
    gtech: &mut GTechState,
) -> Result<VindOutcome, OutsideTable> {
    let atoler2 = 2.0 * m.atoler;
    let atolerby10 = 0.1 * m.atoler;
    if inp.vnrotor2 < 0.1 {
        *a = 0.0;
        return Ok(VindOutcome::LowInflow);
    }
    let solfact = if inp.rlocal == 0.0 {
        1.0 / inp.vnrotor2
    } else {
        inp.num_blades as f64 * inp.chord / (2.0 * PI * inp.rlocal * inp.vnrotor2)
    };
    let vt2_inv = 1.0 / (inp.vt * inp.vt);
    let mut ai = mem.a;
    let mut dai1: f64 = 0.05;
    let mut a2p = mem.ap;
    let mut astep = 0.5;
    let mut icount = 0;
    if inp.vnb.abs() > 100.0 || inp.vt.abs() > 400.0 {
        *a = 0.0;
        return Ok(VindOutcome::HighVelocity);
    }
    let mut a2 = axind(inp, m, foil, foil_index, solfact, vt2_inv, ai, &mut a2p, multab_loc, gtech)?;
    let mut dai = a2 - ai;
    let mut delai = astep * dai;
    let sign = |x: f64| if x >= 0.0 { 1 } else { -1 };
    let mut outcome = VindOutcome::Converged;
    while delai.abs() > atolerby10 && dai.abs() > atoler2 {
        icount += 1;
        a2 = axind(inp, m, foil, foil_index, solfact, vt2_inv, ai, &mut a2p, multab_loc, gtech)?;
        dai = a2 - ai;
        delai = astep * dai;
        if icount > VIND_MAX_ITERATIONS {
            a2 = mem.a;
            a2p = mem.ap;
            outcome = VindOutcome::NotConverged;
            break;
        }
        if sign(dai) != sign(dai1) {
            astep = (0.5 * astep).max(1.0e-4);
        }
        ai += delai;
        dai1 = delai;
    }
    *a = a2;
    *ap = a2p;
    *vt *= 1.0 + a2p;
    mem.a = a2;
    mem.ap = a2p;
    Ok(outcome)
}

/// VNMOD: the skewed-wake correction of the axial induction.
#[inline]
pub fn skew_correction(a: f64, rlocal: f64, r: f64, psi: f64, angflw: f64, sdel: f64, cdel: f64) -> f64 {
    let sang = angflw.sin();
    let bb = 0.7363 * ((1.0 - sang) / (1.0 + sang)).sqrt();
    a * (1.0 + 2.0 * rlocal / r * bb * (sdel * psi.sin() + cdel * psi.cos()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prandtl_formula() {
        // F = 2/pi acos(exp(-B (R - r) / (2 r sin phi))) with the constant 0.5 B (R - r)/r.
        let (b, r_tip, r, phi) = (3.0f64, 40.0f64, 30.0f64, 0.2f64);
        let c = 0.5 * b * (r_tip - r) / r;
        let expect = 2.0 / PI * (-(b * (r_tip - r)) / (2.0 * r * phi.sin())).exp().acos();
        assert!((prandtl_loss(c, phi.sin()) - expect).abs() < 1e-14);
        assert_eq!(prandtl_loss(c, 1e-5), 1.0);
        assert_eq!(prandtl_loss(100.0, 0.5), 1.0);
        // Symmetric in the sign of sin(phi), zero at the tip.
        assert_eq!(prandtl_loss(c, -0.3), prandtl_loss(c, 0.3));
        assert!(prandtl_loss(0.0, 0.3) < 1e-15);
    }

    #[test]
    fn gtech_correction_after_first_pass() {
        let mut g = GTechState::default();
        let rs = [10.0, 20.0, 28.0, 36.0];
        let r_tip = 40.0;
        let sphi = 0.3;
        let mut first = vec![];
        for (j, &r) in rs.iter().enumerate() {
            let c = 0.5 * 3.0 * (r_tip - r) / r;
            first.push(tip_loss(TipLoss::GTech, j, rs.len(), c, sphi, r, r_tip, &mut g));
        }
        // Before the last element the plain Prandtl factor is returned.
        let c0 = 0.5 * 3.0 * 30.0 / 10.0;
        assert_eq!(first[0], prandtl_loss(c0, sphi));
        // Element 3 (r/R = 0.7) is the reference; inboard elements now scale linearly.
        let c2 = 0.5 * 3.0 * 12.0 / 28.0;
        let tl7 = prandtl_loss(c2, sphi);
        let inb = tip_loss(TipLoss::GTech, 0, 4, c0, sphi, 10.0, r_tip, &mut g);
        assert!((inb - (1.0 - 0.25 * (1.0 - tl7) / 0.7)).abs() < 1e-14);
        let out = tip_loss(TipLoss::GTech, 3, 4, 0.5 * 3.0 * 4.0 / 36.0, sphi, 36.0, r_tip, &mut g);
        let p = prandtl_loss(0.5 * 3.0 * 4.0 / 36.0, sphi);
        assert!((out - (p.powf(0.85) + 0.5) / 2.0).abs() < 1e-14);
    }

    #[test]
    fn skew_correction_neutral_without_skew() {
        assert_eq!(skew_correction(0.3, 10.0, 20.0, 1.0, 0.5, 0.0, 0.0), 0.3);
        // psi = 0 with the wake skewed toward psi = 0 increases the induction.
        assert!(skew_correction(0.3, 10.0, 20.0, 0.0, 0.5, 0.0, 1.0) > 0.3);
    }
}
