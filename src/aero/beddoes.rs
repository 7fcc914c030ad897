//! Beddoes-Leishman dynamic stall as AeroDyn implements it: BEDINIT (first pass from the static
//! table), ATTACH (attached-flow impulsive and circulatory loads with compressibility), SEPAR
//! (trailing-edge separation through the f-tables), VORTEX (leading-edge vortex lift) and
//! BedUpdate (current values become the previous ones at each new aerodynamic time).

use super::airfoil::{bracket, bracket_at, locate_bin_hinted, mpi2pi, FTables};
use super::fastexp::exps;
use super::params::{AirfoilSet, BEDDOES_TF, BEDDOES_TP, BEDDOES_TV, BEDDOES_TVL, SPEED_OF_SOUND};
use std::f64::consts::{FRAC_PI_2, PI};

/// The Beddoes state of one element: current values and, suffixed `_1`, those of the previous
/// aerodynamic step (AeroDyn's ANE / ANE1, OLDXN / XN, ...). `repr(C)` with the current and the
/// previous values each in one run, in the same order, lets BedUpdate compile to block moves.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
#[repr(C)]
pub struct BeddoesElement {
    pub ane: f64,
    pub adot: f64,
    pub xn: f64,
    pub yn: f64,
    pub cnpot: f64,
    pub dpp: f64,
    pub fsp: f64,
    pub fspc: f64,
    pub tau: f64,
    pub df: f64,
    pub dfc: f64,
    pub dn: f64,
    pub cnv: f64,
    pub cvn: f64,
    pub cnp: f64,
    pub cnpd: f64,
    pub qx: f64,
    pub dq: f64,
    pub afe: f64,
    pub dqp: f64,
    pub dfafe: f64,
    pub ane_1: f64,
    pub adot_1: f64,
    pub xn_1: f64,
    pub yn_1: f64,
    pub cnpot_1: f64,
    pub dpp_1: f64,
    pub fsp_1: f64,
    pub fspc_1: f64,
    pub tau_1: f64,
    pub df_1: f64,
    pub dfc_1: f64,
    pub dn_1: f64,
    pub cnv_1: f64,
    pub cvn_1: f64,
    pub cnp_1: f64,
    pub cnpd_1: f64,
    pub qx_1: f64,
    pub dq_1: f64,
    pub afe_1: f64,
    pub dqp_1: f64,
    pub dfafe_1: f64,
    pub sep: bool,
    pub sep_1: bool,
}

impl BeddoesElement {
    /// BedUpdate.
    pub fn update(&mut self) {
        self.ane_1 = self.ane;
        self.adot_1 = self.adot;
        self.xn_1 = self.xn;
        self.yn_1 = self.yn;
        self.cnpot_1 = self.cnpot;
        self.dpp_1 = self.dpp;
        self.fsp_1 = self.fsp;
        self.fspc_1 = self.fspc;
        self.tau_1 = self.tau;
        self.df_1 = self.df;
        self.dfc_1 = self.dfc;
        self.dn_1 = self.dn;
        self.cnv_1 = self.cnv;
        self.cvn_1 = self.cvn;
        self.cnp_1 = self.cnp;
        self.cnpd_1 = self.cnpd;
        self.qx_1 = self.qx;
        self.dq_1 = self.dq;
        self.afe_1 = self.afe;
        self.dqp_1 = self.dqp;
        self.dfafe_1 = self.dfafe;
        self.sep_1 = self.sep;
    }
}

/// Errors AeroDyn aborts on inside the Beddoes model.
#[derive(Debug, Clone, PartialEq)]
pub enum BeddoesError {
    /// SEPAR: the effective angle of attack left the table.
    OutsideTable { alpha_deg: f64 },
}

impl std::fmt::Display for BeddoesError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            BeddoesError::OutsideTable { alpha_deg } if !alpha_deg.is_finite() => write!(
                f,
                "the effective angle of attack of the Beddoes-Leishman model (StallMod = BEDDOES) is not finite ({alpha_deg}): the element's inflow or motion has stopped being a number"
            ),
            BeddoesError::OutsideTable { alpha_deg } => write!(
                f,
                "the effective angle of attack {alpha_deg:.3} deg of the Beddoes-Leishman model (StallMod = BEDDOES) is outside the element's airfoil table"
            ),
        }
    }
}

impl std::error::Error for BeddoesError {}

/// The f-value transform shared by BEDINIT and SEPAR: from the table Cn/CNA and Cc/CNA to the
/// separation points f and fc (clamped to [-1, 1]).
fn separation_points(fsp: f64, fspc: f64, afe: f64, aol1: f64) -> (f64, f64) {
    if (afe - aol1).abs() < 1e-10 {
        return (1.0, 1.0);
    }
    let t = 2.0 * (fsp / (afe - aol1)).abs().sqrt() - 1.0;
    let f = (t * t).copysign(t).clamp(-1.0, 1.0);
    let fc = if afe.abs() < 1e-10 {
        1.0
    } else {
        let t = fspc / ((afe - aol1) * afe);
        (t * t).copysign(t).clamp(-1.0, 1.0)
    };
    (f, fc)
}

fn alpha_bracket(al: &[f64], x: f64) -> (usize, usize, f64) {
    // P1 = (AL(I1) - x) / (AL(I1) - AL(I1P1)), i.e. the weight of the upper point.
    let x = x.max(al[0]).min(al[al.len() - 1]);
    bracket(x, al)
}

/// BEDINIT: the first pass sets the state from the static table at `alpha`.
pub fn init(st: &mut BeddoesElement, set: &AirfoilSet, ft: &FTables, alpha: f64, multab_loc: &mut f64) {
    st.ane = alpha;
    st.afe = alpha;
    let (k, tabs) = ft.consts_and_tables(set, multab_loc);
    st.cnpot = k.cna * (alpha - k.aol);
    st.cnp = st.cnpot;
    let (i1, i1p1, p1) = alpha_bracket(&set.alpha, alpha);
    let (fsp, fspc) = ft.f_at(i1, i1p1, p1, tabs);
    let (f, fc) = separation_points(fsp, fspc, st.afe, k.aol);
    st.fsp = f;
    st.fspc = fc;
    let srfp = f.abs().sqrt().copysign(f) + 1.0;
    let fk = 0.25 * srfp * srfp;
    st.cvn = st.cnpot * (1.0 - fk);
}

/// Values that stay fixed over one aerodynamic step (the warning latch of ATTACH).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BeddoesGlobal {
    pub supersonic: bool,
}

/// SAT: the pitch-rate saturation of ATTACH.
#[inline]
fn sat(x: f64, val: f64, slope: f64) -> f64 {
    if x.abs() <= val {
        x
    } else if x > val {
        slope * x + val * (1.0 - slope)
    } else {
        slope * x - val * (1.0 - slope)
    }
}

/// BEDDOES: dynamic lift, drag and moment coefficients at `alpha` (rad) for relative speed
/// squared `w2`, chord `chord`, over the aerodynamic step `dt`. `hint` is the element's alpha-table
/// bin of the previous call (see [`locate_bin_hinted`]; any value gives the same result).
/// On an airfoil of zero lift slope AeroDyn returns CL = 0 and CD = CDO and leaves CM as it was:
/// the moment is `None` then (the caller keeps ELEMFRC's previous CMA).
#[allow(clippy::too_many_arguments)]
#[inline(always)]
pub fn coefficients(
    st: &mut BeddoesElement,
    g: &mut BeddoesGlobal,
    set: &AirfoilSet,
    ft: &FTables,
    w2: f64,
    alpha: f64,
    chord: f64,
    dt: f64,
    multab_loc: &mut f64,
    hint: &mut usize,
) -> Result<(f64, f64, Option<f64>), BeddoesError> {
    let (k, tabs) = ft.consts_and_tables(set, multab_loc);
    if k.cna == 0.0 {
        return Ok((0.0, k.cdo, None));
    }
    let an = alpha;
    let vrel = w2.sqrt();

    // ATTACH
    st.ane = if an.abs() <= FRAC_PI_2 {
        an
    } else if an > FRAC_PI_2 {
        PI - an
    } else {
        -PI - an
    };
    let mut xm = vrel / SPEED_OF_SOUND;
    if !g.supersonic && xm >= 1.0 {
        xm = 0.7;
        g.supersonic = true;
        log::warn!("Beddoes: an element is supersonic; Mach number set to 0.7 to attempt continuation");
    } else if g.supersonic && xm < 1.0 {
        g.supersonic = false;
        log::warn!("Beddoes: supersonic condition has subsided");
    }
    let b2 = 1.0 - xm * xm;
    let ds = 2.0 * dt * vrel / chord;
    let bs = b2 * ds;
    let xka = 0.75 / ((1.0 - xm) + PI * b2 * xm * xm * 0.413);
    let x = dt * SPEED_OF_SOUND / chord / xka;
    let co = xka * chord / SPEED_OF_SOUND / xm;
    let da = st.ane - st.ane_1;
    st.adot = da / dt;
    let prp = sat(st.adot * chord / vrel, 0.03, 0.1);
    st.adot = prp * vrel / chord;
    // The step's exponential decays, each argument written as AeroDyn does, gathered here and
    // after SHIFT into two batches (see [`exps`]). The vortex decay of the branch without
    // VORTEX's lift (the more frequent) goes in the first batch, so that its second needs one
    // group of four, not two.
    let [ex, ex2, exk, exk2, e14, e07, e53, e265, etp, etp2, etv_off] = exps([
        -x,
        -0.5 * x,
        -x / xka,
        -0.5 * x / xka,
        -0.14 * bs,
        -0.07 * bs,
        -0.53 * bs,
        -0.265 * bs,
        -ds / BEDDOES_TP,
        -0.5 * ds / BEDDOES_TP,
        -ds / (BEDDOES_TV * 0.5),
    ]);
    st.dn = st.dn_1 * ex + (st.adot - st.adot_1) * ex2;
    let cni = 4.0 * co * (st.adot - st.dn);
    let cmi = -0.25 * cni;
    st.qx = (st.adot - st.adot_1) * chord / vrel / dt;
    st.dq = st.dq_1 * ex + (st.qx - st.qx_1) * ex2;
    let cnq = -co * (st.qx - st.dq);
    st.dqp = st.dqp_1 * exk + (st.qx - st.qx_1) * exk2;
    let cmq = -0.25 * cnq - (xka * co / 3.0) * (st.qx - st.dqp);
    let cniq = (cni + cnq).abs().min(1.0).copysign(cni + cnq);
    st.xn = st.xn_1 * e14 + 0.3 * da * e07;
    st.yn = st.yn_1 * e53 + 0.7 * da * e265;
    let ae = st.ane - st.yn - st.xn;
    let cncp = k.cna * (ae - k.aol);
    st.cnpot = cncp + cniq;
    let mut cc = st.cnpot * ae;

    // SEPAR
    let mut tfe = BEDDOES_TF;
    st.dpp = st.dpp_1 * etp + (st.cnpot - st.cnpot_1) * etp2;
    st.cnp = st.cnpot - st.dpp;
    st.cnpd = st.cnp - st.cnp_1;
    let shift = st.ane * st.cnpd < 0.0;
    let aff = st.cnp / k.cna + k.aol;
    st.afe = if an.abs() <= FRAC_PI_2 {
        aff
    } else if an > FRAC_PI_2 {
        PI - aff
    } else {
        -PI - aff
    };
    st.afe = mpi2pi(st.afe);
    let al = &set.alpha;
    let nft = al.len();
    if st.afe < al[0] || st.afe > al[nft - 1] || !st.afe.is_finite() {
        return Err(BeddoesError::OutsideTable { alpha_deg: st.afe.to_degrees() });
    }
    // alpha_bracket of the (in-range) AFE with the hinted LocateBin.
    let (i1, i1p1, p1) = bracket_at(st.afe, al, locate_bin_hinted(st.afe, al, hint));
    let (fsp, fspc) = ft.f_at(i1, i1p1, p1, tabs);
    let (f, fc) = separation_points(fsp, fspc, st.afe, k.aol);
    st.fsp = f;
    st.fspc = fc;
    if st.cnp > k.cns || st.cnp < k.cnsl {
        st.sep = true;
    }
    if st.sep {
        st.tau = st.tau_1 + ds / BEDDOES_TVL;
    }
    if shift {
        tfe *= 1.5;
    }
    // VORTEX's branch is known here (tau is not touched again before it).
    let vor = st.tau < 1.0 && !shift;
    let [etf, etf2, etf1, etf12, etv, etv2] = if vor {
        exps([-ds / tfe, -0.5 * ds / tfe, -ds / (0.1 * tfe), -0.5 * ds / (0.1 * tfe), -ds / BEDDOES_TV, -0.5 * ds / BEDDOES_TV])
    } else {
        let [a, b, c, d] = exps([-ds / tfe, -0.5 * ds / tfe, -ds / (0.1 * tfe), -0.5 * ds / (0.1 * tfe)]);
        [a, b, c, d, etv_off, 0.0]
    };
    st.df = st.df_1 * etf + (st.fsp - st.fsp_1) * etf2;
    st.dfc = st.dfc_1 * etf + (st.fspc - st.fspc_1) * etf2;
    let fp = st.fsp - st.df;
    let fpc = st.fspc - st.dfc;
    let srfp = fp.abs().sqrt().copysign(fp) + 1.0;
    let srfpc = fpc.abs().sqrt().copysign(fpc);
    let fk = 0.25 * srfp * srfp;
    let mut cn = cncp * fk + cniq;
    cc *= srfpc;
    st.dfafe = st.dfafe_1 * etf1 + (st.afe - st.afe_1) * etf12;
    let afep = (st.afe - st.dfafe).max(al[0]).min(al[nft - 1]);
    let (j1, j1p1, q1) = {
        // AFEP lags AFE by DFAFE: AFE's bin is the hint (not stored back).
        let mut h = *hint;
        let i = locate_bin_hinted(afep, al, &mut h);
        if i == 0 {
            (0, 1, 0.0)
        } else if i == nft {
            (nft - 2, nft - 1, 1.0)
        } else {
            (i - 1, i, (al[i - 1] - afep) / (al[i - 1] - al[i]))
        }
    };
    let mut pmc = ft.cm_at(j1, j1p1, q1, tabs);

    // VORTEX
    st.cvn = cncp * (1.0 - fk);
    if vor {
        st.cnv = st.cnv_1 * etv + (st.cvn - st.cvn_1) * etv2;
    } else {
        st.cnv = st.cnv_1 * etv;
    }
    cn += st.cnv;
    cc += st.cnv * ae * (1.0 - st.tau);
    // cos(0) is exactly 1: skip the call in attached flow (tau = 0).
    let cos_tau = if st.tau == 0.0 { 1.0 } else { (PI * st.tau).cos() };
    let cmv = -0.2 * (1.0 - cos_tau) * st.cnv;
    pmc += cmv + cmi + cmq;
    let tsh = 2.0 * (1.0 - fp) / 0.19;
    if st.tau > 1.0 + tsh / BEDDOES_TVL && !shift {
        st.tau = 0.0;
        st.sep = false;
    }
    if st.tau > 1.0 {
        if st.ane < 0.0 {
            if st.cnpd <= 0.0 && st.cnpd_1 >= 0.0 {
                st.sep = false;
                st.tau = 0.0;
            }
            if st.ane_1 > 0.0 {
                st.sep = false;
                st.tau = 0.0;
            }
        } else {
            if st.cnpd >= 0.0 && st.cnpd_1 <= 0.0 {
                st.sep = false;
                st.tau = 0.0;
            }
            if st.ane_1 < 0.0 {
                st.sep = false;
                st.tau = 0.0;
            }
        }
    }

    let (sa, ca) = an.sin_cos();
    let cla = cn * ca + cc * sa;
    let cda = cn * sa - cc * ca + k.cdo;
    Ok((cla, cda, Some(pmc)))
}

#[cfg(test)]
mod message_tests {
    use super::BeddoesError;

    #[test]
    fn beddoes_errors_read_as_sentences() {
        for a in [f64::NAN, 270.0] {
            let m = BeddoesError::OutsideTable { alpha_deg: a }.to_string();
            assert!(m.contains("StallMod") && !m.contains('{') && !m.contains("OutsideTable"), "{m}");
        }
    }
}
