//! FAST.f90 Coeff: blade and tower integrals, generalized masses, stiffnesses and damping,
//! natural frequencies, twisted shape functions and axial-reduction terms.
//!
//! All integrals are FAST's midpoint sums over the analysis elements; the twisted shape
//! functions and axial-reduction terms are integrated from the root outward by the
//! trapezoid-like half-element accumulation FAST uses, so that RtHS sees exactly FAST's
//! discrete values.

#![allow(non_snake_case, non_upper_case_globals)]

use std::f64::consts::PI;

use super::modes::{BladeMode, SHP};
use super::Turbine;
use crate::error::Error;

/// `1 / (2 pi)`.
const Inv2Pi: f64 = 1.0 / (2.0 * PI);

/// A Coeff consistency check failed (FAST aborts there): the message names the inputs.
fn bad(msg: &str) -> Error {
    Error::Inconsistent(format!("inconsistent turbine inputs: {msg}"))
}

/// FAST Coeff. Needs the interpolated blade and tower properties, the geometry and masses
/// set by Input(); fills the generalized quantities, frequencies, shape functions and
/// the mass integrals reported in the summary.
pub fn coeff(t: &mut Turbine) -> crate::Result<()> {
    aero_centre_offsets(t);
    t.drivetrain.GenDir = if t.drivetrain.GBRevers { -1 } else { 1 };
    furl_nacelle_hub_inertias(t)?;
    let fmom_abv_nd = blade_mass_integrals(t);
    blade_generalized(t, &fmom_abv_nd);
    tower_generalized(t);
    let m = &mut t.mass;
    m.TurbMass = m.TwrTpMass + m.TwrMass;
    m.TotalMass = m.TurbMass + m.PtfmMass;
    Ok(())
}

/// Coeff: the aerodynamic-centre offsets from point S (25% chord) in the n1/n2 directions.
fn aero_centre_offsets(t: &mut Turbine) {
    let nb = t.conf.NumBl;
    let nn = t.blades.BldNodes;
    let b = &mut t.blades;
    b.rSAerCenn1 = vec![vec![0.0; nn]; nb];
    b.rSAerCenn2 = vec![vec![0.0; nn]; nb];
    for k in 0..nb {
        for j in 0..nn {
            let dist = (b.AeroCent[k][j] - 0.25) * b.Chord[j];
            let dj1 = dist * b.SAeroTwst[j];
            let dj2 = dist * b.CAeroTwst[j];
            b.rSAerCenn1[k][j] = dj1 * b.CThetaS[k][j] - dj2 * b.SThetaS[k][j];
            b.rSAerCenn2[k][j] = dj1 * b.SThetaS[k][j] + dj2 * b.CThetaS[k][j];
        }
    }
}

/// Coeff: the inertias of the furling structure, tail boom and nacelle about their axes and
/// of the hub (FAST's consistency checks on them); starts the rotor mass and inertia sums.
fn furl_nacelle_hub_inertias(t: &mut Turbine) -> crate::Result<()> {
    let nb = t.conf.NumBl;
    let c = &t.conf;
    let m = &mut t.mass;
    m.RrfaIner = m.RFrlIner
        - m.RFrlMass
            * (c.rVDxn * c.rVDxn * (1.0 - c.CRFrlSkw2 * c.CRFrlTlt2)
                + c.rVDzn * c.rVDzn * c.CRFrlTlt2
                + c.rVDyn * c.rVDyn * (1.0 - c.SRFrlSkw2 * c.CRFrlTlt2)
                - 2.0 * c.rVDxn * c.rVDzn * c.CRFrlSkew * c.CSRFrlTlt
                - 2.0 * c.rVDxn * c.rVDyn * c.CSRFrlSkw * c.CRFrlTlt2
                - 2.0 * c.rVDzn * c.rVDyn * c.SRFrlSkew * c.CSRFrlTlt);
    if m.RrfaIner < 0.0 {
        return Err(bad("RFrlIner must not be less than RFrlMass*(perpendicular distance between the rotor-furl axis and the CM of the structure that furls with the rotor)^2"));
    }
    m.AtfaIner = m.TFrlIner
        - m.BoomMass
            * (c.rWIxn * c.rWIxn * (1.0 - c.CTFrlSkw2 * c.CTFrlTlt2)
                + c.rWIzn * c.rWIzn * c.CTFrlTlt2
                + c.rWIyn * c.rWIyn * (1.0 - c.STFrlSkw2 * c.CTFrlTlt2)
                - 2.0 * c.rWIxn * c.rWIzn * c.CTFrlSkew * c.CSTFrlTlt
                - 2.0 * c.rWIxn * c.rWIyn * c.CSTFrlSkw * c.CTFrlTlt2
                - 2.0 * c.rWIzn * c.rWIyn * c.STFrlSkew * c.CSTFrlTlt);
    if m.AtfaIner < 0.0 {
        return Err(bad("TFrlIner must not be less than BoomMass*(perpendicular distance between the tail-furl axis and the tail boom CM)^2"));
    }
    m.Nacd2Iner = m.NacYIner - m.NacMass * (c.NacCMxn * c.NacCMxn + c.NacCMyn * c.NacCMyn);
    if m.Nacd2Iner < 0.0 {
        return Err(bad("NacYIner must not be less than NacMass*(NacCMxn^2 + NacCMyn^2)"));
    }
    // 2-blader: hub as a cylinder transverse to the shaft; 3-blader: HubIner is about the shaft
    if nb == 2 {
        m.Hubg1Iner =
            (m.HubIner - m.HubMass * (c.UndSling - c.HubCM).powi(2)) / c.Delta3.cos().powi(2);
        m.Hubg2Iner = m.Hubg1Iner;
        if m.Hubg1Iner < 0.0 {
            return Err(bad("HubIner must not be less than HubMass*(UndSling - HubCM)^2 for a 2-blader"));
        }
    } else {
        m.Hubg1Iner = m.HubIner;
        m.Hubg2Iner = 0.0;
    }
    m.RotMass = m.HubMass;
    m.RotIner = m.Hubg1Iner;
    Ok(())
}

/// Coeff: blade mass, first and second mass moments, CG and the rotor mass and inertia
/// (outermost element first, as FAST sums them); returns `FMomAbvNd`, the first moment
/// about the shaft of everything outboard of each node, for the centrifugal stiffening.
fn blade_mass_integrals(t: &mut Turbine) -> Vec<Vec<f64>> {
    let nb = t.conf.NumBl;
    let nn = t.blades.BldNodes;
    let c = &t.conf;
    let m = &mut t.mass;
    let b = &mut t.blades;
    let HubRad = c.HubRad;
    let TipRad = c.TipRad;
    let BldFlexL = b.BldFlexL;
    m.BldMass = vec![0.0; nb];
    m.FirstMom = vec![0.0; nb];
    m.SecondMom = vec![0.0; nb];
    m.BldCG = vec![0.0; nb];
    b.BElmntMass = vec![vec![0.0; nn]; nb];
    let mut FMomAbvNd = vec![vec![0.0; nn]; nb];
    for k in 0..nb {
        let tipm = m.TipMass[k];
        m.BldMass[k] = tipm;
        m.FirstMom[k] = tipm * BldFlexL;
        m.SecondMom[k] = tipm * BldFlexL * BldFlexL;
        let mut el_mass_old = 0.0;
        for j in (0..nn).rev() {
            let em = b.MassB[k][j] * b.DRNodes[j];
            b.BElmntMass[k][j] = em;
            m.BldMass[k] += em;
            m.FirstMom[k] += em * b.RNodes[j];
            m.SecondMom[k] += em * b.RNodes[j] * b.RNodes[j];
            // first moment about the shaft of everything outboard of node j
            FMomAbvNd[k][j] = 0.5 * em * (HubRad + b.RNodes[j] + 0.5 * b.DRNodes[j]);
            if j == nn - 1 {
                FMomAbvNd[k][j] += tipm * TipRad;
            } else {
                FMomAbvNd[k][j] += FMomAbvNd[k][j + 1]
                    + 0.5 * el_mass_old * (HubRad + b.RNodes[j + 1] - 0.5 * b.DRNodes[j + 1]);
            }
            el_mass_old = em;
        }
        m.BldCG[k] = m.FirstMom[k] / m.BldMass[k];
        m.RotMass += m.BldMass[k];
        m.RotIner += (m.SecondMom[k] + m.BldMass[k] * HubRad * (2.0 * m.BldCG[k] + HubRad))
            * c.PreCone[k].cos().powi(2);
    }
    FMomAbvNd
}

/// Coeff: generalized blade masses, stiffnesses (with the centrifugal stiffening at the
/// initial rotor speed) and damping, natural frequencies, the twisted shape functions and
/// the axial-reduction terms, integrated root to tip as FAST does.
fn blade_generalized(t: &mut Turbine, FMomAbvNd: &[Vec<f64>]) {
    let nb = t.conf.NumBl;
    let nn = t.blades.BldNodes;
    let tip = t.blades.TipNode;
    let m = &t.mass;
    let b = &mut t.blades;
    let shapes = t.modes.BladeShapes.clone();
    let RotSpeed = t.init.RotSpeed;
    b.MBF = vec![[[0.0; 2]; 2]; nb];
    b.MBE = vec![[[0.0; 1]; 1]; nb];
    b.KBF = vec![[[0.0; 2]; 2]; nb];
    b.KBE = vec![[[0.0; 1]; 1]; nb];
    b.KBFCent = vec![[[0.0; 2]; 2]; nb];
    b.KBECent = vec![[[0.0; 1]; 1]; nb];
    b.CBF = vec![[[0.0; 2]; 2]; nb];
    b.CBE = vec![[[0.0; 1]; 1]; nb];
    let empty_sf = || std::array::from_fn(|_| vec![[0.0; 3]; tip + 1]);
    b.TwistedSF = (0..nb).map(|_| [empty_sf(), empty_sf()]).collect();
    b.AxRedBld = (0..nb)
        .map(|_| std::array::from_fn(|_| std::array::from_fn(|_| vec![0.0; tip + 1])))
        .collect();
    t.modes.FreqBF = vec![[[0.0; 3]; 2]; nb];
    t.modes.FreqBE = vec![[[0.0; 3]; 1]; nb];

    use BladeMode::{Edge1, Flap1, Flap2};
    for k in 0..nb {
        let tipm = m.TipMass[k];
        b.MBF[k][0][0] = tipm;
        b.MBF[k][1][1] = tipm;
        b.MBE[k][0][0] = tipm;
        let mut sf_old = [[[0.0f64; 2]; 3]; 2]; // [i][l][deriv 0 or 1] of the previous element
        let mut ax_old = [[0.0f64; 3]; 3];
        // the curvature of the twisted shapes at radius fraction x with twist (c, s)
        let twisted_curv = |x: f64, cth: f64, sth: f64| -> [[f64; 3]; 2] {
            let f1 = shapes.curvature(k, Flap1, x);
            let f2 = shapes.curvature(k, Flap2, x);
            let e1 = shapes.curvature(k, Edge1, x);
            [[f1 * cth, f2 * cth, e1 * sth], [-f1 * sth, -f2 * sth, e1 * cth]]
        };
        for j in 0..nn {
            let x = b.RNodesNorm[j];
            let em = b.MassB[k][j] * b.DRNodes[j];
            let s1 = shapes.shape(k, Flap1, x);
            let s2 = shapes.shape(k, Flap2, x);
            let se = shapes.shape(k, Edge1, x);
            b.MBF[k][0][0] += em * s1 * s1;
            b.MBF[k][1][1] += em * s2 * s2;
            b.MBE[k][0][0] += em * se * se;

            let esf = b.StiffBF[k][j] * b.DRNodes[j];
            let c1 = shapes.curvature(k, Flap1, x);
            let c2 = shapes.curvature(k, Flap2, x);
            b.KBF[k][0][0] += esf * c1 * c1;
            b.KBF[k][0][1] += esf * c1 * c2;
            b.KBF[k][1][0] += esf * c2 * c1;
            b.KBF[k][1][1] += esf * c2 * c2;
            let ese = b.StiffBE[k][j] * b.DRNodes[j];
            let ce = shapes.curvature(k, Edge1, x);
            b.KBE[k][0][0] += ese * ce * ce;

            // centrifugal stiffening at the initial rotor speed
            let esc = FMomAbvNd[k][j] * b.DRNodes[j] * RotSpeed * RotSpeed;
            let p1 = shapes.slope(k, Flap1, x);
            let p2 = shapes.slope(k, Flap2, x);
            let pe = shapes.slope(k, Edge1, x);
            b.KBFCent[k][0][0] += esc * p1 * p1;
            b.KBFCent[k][1][1] += esc * p2 * p2;
            b.KBECent[k][0][0] += esc * pe * pe;

            let curv = twisted_curv(x, b.CThetaS[k][j], b.SThetaS[k][j]);
            let half = 0.5 * b.DRNodes[j];
            let mut sf_new = [[[0.0f64; 2]; 3]; 2];
            for i in 0..2 {
                for l in 0..3 {
                    b.TwistedSF[k][i][l][j][2] = curv[i][l];
                    // slope: integrate the curvature over the inner half of this element,
                    // then add everything inboard
                    sf_new[i][l][1] = curv[i][l] * half;
                    let mut v1 = sf_new[i][l][1];
                    if j > 0 {
                        v1 += b.TwistedSF[k][i][l][j - 1][1] + sf_old[i][l][1];
                    }
                    b.TwistedSF[k][i][l][j][1] = v1;
                }
            }
            for i in 0..2 {
                for l in 0..3 {
                    sf_new[i][l][0] = b.TwistedSF[k][i][l][j][1] * half;
                    let mut v0 = sf_new[i][l][0];
                    if j > 0 {
                        v0 += b.TwistedSF[k][i][l][j - 1][0] + sf_old[i][l][0];
                    }
                    b.TwistedSF[k][i][l][j][0] = v0;
                }
            }
            let mut ax_new = [[0.0f64; 3]; 3];
            for i in 0..3 {
                for l in 0..3 {
                    ax_new[i][l] = half
                        * (b.TwistedSF[k][0][i][j][1] * b.TwistedSF[k][0][l][j][1]
                            + b.TwistedSF[k][1][i][j][1] * b.TwistedSF[k][1][l][j][1]);
                    let mut v = ax_new[i][l];
                    if j > 0 {
                        v += b.AxRedBld[k][i][l][j - 1] + ax_old[i][l];
                    }
                    b.AxRedBld[k][i][l][j] = v;
                }
            }
            sf_old = sf_new;
            ax_old = ax_new;
        }

        // modal stiffness tuners
        for i in 0..2 {
            for l in 0..2 {
                b.KBF[k][i][l] *= (b.FStTunr[k][i] * b.FStTunr[k][l]).sqrt();
            }
        }

        let fr = &mut t.modes.FreqBF[k];
        for i in 0..2 {
            fr[i][0] = Inv2Pi * (b.KBF[k][i][i] / (b.MBF[k][i][i] - tipm)).sqrt();
            fr[i][1] = Inv2Pi * (b.KBF[k][i][i] / b.MBF[k][i][i]).sqrt();
            fr[i][2] = Inv2Pi * ((b.KBF[k][i][i] + b.KBFCent[k][i][i]) / b.MBF[k][i][i]).sqrt();
        }
        let fe = &mut t.modes.FreqBE[k][0];
        fe[0] = Inv2Pi * (b.KBE[k][0][0] / (b.MBE[k][0][0] - tipm)).sqrt();
        fe[1] = Inv2Pi * (b.KBE[k][0][0] / b.MBE[k][0][0]).sqrt();
        fe[2] = Inv2Pi * ((b.KBE[k][0][0] + b.KBECent[k][0][0]) / b.MBE[k][0][0]).sqrt();

        // damping proportional to stiffness, from the damping ratio of each mode (%)
        let fbf = t.modes.FreqBF[k];
        for i in 0..2 {
            for l in 0..2 {
                b.CBF[k][i][l] = (0.01 * b.BldFDamp[k][l]) * b.KBF[k][i][l] / (PI * fbf[l][0]);
            }
        }
        b.CBE[k][0][0] =
            (0.01 * b.BldEDamp[k][0]) * b.KBE[k][0][0] / (PI * t.modes.FreqBE[k][0][0]);

        // the tip: curvature with the outermost element's twist, then the last half element
        let curv = twisted_curv(1.0, b.CThetaS[k][nn - 1], b.SThetaS[k][nn - 1]);
        for i in 0..2 {
            for l in 0..3 {
                b.TwistedSF[k][i][l][tip][2] = curv[i][l];
                b.TwistedSF[k][i][l][tip][1] = b.TwistedSF[k][i][l][nn - 1][1] + sf_old[i][l][1];
                b.TwistedSF[k][i][l][tip][0] = b.TwistedSF[k][i][l][nn - 1][0] + sf_old[i][l][0];
            }
        }
        for i in 0..3 {
            for l in 0..3 {
                b.AxRedBld[k][i][l][tip] = b.AxRedBld[k][i][l][nn - 1] + ax_old[i][l];
            }
        }
    }
}

/// Coeff: tower element masses, generalized tower masses, stiffnesses (with gravitational
/// destiffening), damping, frequencies, shape functions and axial-reduction terms.
fn tower_generalized(t: &mut Turbine) {
    let m = &mut t.mass;
    m.TwrTpMass = m.RotMass + m.RFrlMass + m.BoomMass + m.TFinMass + m.NacMass + m.YawBrMass;
    let tw = &mut t.tower;
    let nt = tw.TwrNodes;
    let ttop = tw.TTopNode;
    let g = t.env.Gravity;
    m.TwrMass = 0.0;
    tw.TElmntMass = vec![0.0; nt];
    let mut TMssAbvNd = vec![0.0; nt];
    let mut el_mass_old = 0.0;
    for j in (0..nt).rev() {
        let em = tw.MassT[j] * tw.DHNodes[j];
        tw.TElmntMass[j] = em;
        m.TwrMass += em;
        TMssAbvNd[j] = 0.5 * em;
        if j == nt - 1 {
            TMssAbvNd[j] += m.TwrTpMass;
        } else {
            TMssAbvNd[j] = 0.5 * el_mass_old + TMssAbvNd[j] + TMssAbvNd[j + 1];
        }
        el_mass_old = em;
    }

    tw.MTFA = [[0.0; 2]; 2];
    tw.MTSS = [[0.0; 2]; 2];
    tw.KTFA = [[0.0; 2]; 2];
    tw.KTSS = [[0.0; 2]; 2];
    tw.KTFAGrav = [[0.0; 2]; 2];
    tw.KTSSGrav = [[0.0; 2]; 2];
    for i in 0..2 {
        tw.MTFA[i][i] = m.TwrTpMass;
        tw.MTSS[i][i] = m.TwrTpMass;
    }
    let fa = [t.modes.TwFAM1Sh, t.modes.TwFAM2Sh];
    let ss = [t.modes.TwSSM1Sh, t.modes.TwSSM2Sh];
    let flex = tw.TwrFlexL;
    let sf_at = |coef: &[f64; super::modes::NCoef], x: f64| -> [f64; 3] {
        [SHP(x, flex, coef, 0), SHP(x, flex, coef, 1), SHP(x, flex, coef, 2)]
    };
    tw.TwrFASF = std::array::from_fn(|_| vec![[0.0; 3]; ttop + 1]);
    tw.TwrSSSF = std::array::from_fn(|_| vec![[0.0; 3]; ttop + 1]);
    tw.AxRedTFA = std::array::from_fn(|_| std::array::from_fn(|_| vec![0.0; ttop + 1]));
    tw.AxRedTSS = std::array::from_fn(|_| std::array::from_fn(|_| vec![0.0; ttop + 1]));
    let mut axfa_old = [[0.0f64; 2]; 2];
    let mut axss_old = [[0.0f64; 2]; 2];
    for j in 0..nt {
        let x = tw.HNodesNorm[j];
        for i in 0..2 {
            tw.TwrFASF[i][j] = sf_at(&fa[i], x);
            tw.TwrSSSF[i][j] = sf_at(&ss[i], x);
        }
        let em = tw.MassT[j] * tw.DHNodes[j];
        for i in 0..2 {
            tw.MTFA[i][i] += em * tw.TwrFASF[i][j][0] * tw.TwrFASF[i][j][0];
            tw.MTSS[i][i] += em * tw.TwrSSSF[i][j][0] * tw.TwrSSSF[i][j][0];
        }
        let efa = tw.StiffTFA[j] * tw.DHNodes[j];
        let ess = tw.StiffTSS[j] * tw.DHNodes[j];
        for i in 0..2 {
            for l in 0..2 {
                tw.KTFA[i][l] += efa * tw.TwrFASF[i][j][2] * tw.TwrFASF[l][j][2];
                tw.KTSS[i][l] += ess * tw.TwrSSSF[i][j][2] * tw.TwrSSSF[l][j][2];
            }
        }
        // gravitational destiffening by everything above node j
        let eg = -TMssAbvNd[j] * tw.DHNodes[j] * g;
        for i in 0..2 {
            tw.KTFAGrav[i][i] += eg * tw.TwrFASF[i][j][1] * tw.TwrFASF[i][j][1];
            tw.KTSSGrav[i][i] += eg * tw.TwrSSSF[i][j][1] * tw.TwrSSSF[i][j][1];
        }
        let half = 0.5 * tw.DHNodes[j];
        let mut axfa = [[0.0f64; 2]; 2];
        let mut axss = [[0.0f64; 2]; 2];
        for i in 0..2 {
            for l in 0..2 {
                axfa[i][l] = half * tw.TwrFASF[i][j][1] * tw.TwrFASF[l][j][1];
                axss[i][l] = half * tw.TwrSSSF[i][j][1] * tw.TwrSSSF[l][j][1];
                let (mut vfa, mut vss) = (axfa[i][l], axss[i][l]);
                if j > 0 {
                    vfa += tw.AxRedTFA[i][l][j - 1] + axfa_old[i][l];
                    vss += tw.AxRedTSS[i][l][j - 1] + axss_old[i][l];
                }
                tw.AxRedTFA[i][l][j] = vfa;
                tw.AxRedTSS[i][l][j] = vss;
            }
        }
        axfa_old = axfa;
        axss_old = axss;
    }
    for i in 0..2 {
        for l in 0..2 {
            tw.KTFA[i][l] *= (tw.FAStTunr[i] * tw.FAStTunr[l]).sqrt();
            tw.KTSS[i][l] *= (tw.SSStTunr[i] * tw.SSStTunr[l]).sqrt();
        }
    }
    let (ffa, fss) = (&mut t.modes.FreqTFA, &mut t.modes.FreqTSS);
    for i in 0..2 {
        ffa[i][0] = Inv2Pi * (tw.KTFA[i][i] / (tw.MTFA[i][i] - m.TwrTpMass)).sqrt();
        ffa[i][1] = Inv2Pi * ((tw.KTFA[i][i] + tw.KTFAGrav[i][i]) / tw.MTFA[i][i]).sqrt();
        fss[i][0] = Inv2Pi * (tw.KTSS[i][i] / (tw.MTSS[i][i] - m.TwrTpMass)).sqrt();
        fss[i][1] = Inv2Pi * ((tw.KTSS[i][i] + tw.KTSSGrav[i][i]) / tw.MTSS[i][i]).sqrt();
    }
    for i in 0..2 {
        for l in 0..2 {
            tw.CTFA[i][l] = (0.01 * tw.TwrFADmp[l]) * tw.KTFA[i][l] / (PI * ffa[l][0]);
            tw.CTSS[i][l] = (0.01 * tw.TwrSSDmp[l]) * tw.KTSS[i][l] / (PI * fss[l][0]);
        }
    }
    for i in 0..2 {
        tw.TwrFASF[i][ttop] = sf_at(&fa[i], 1.0);
        tw.TwrSSSF[i][ttop] = sf_at(&ss[i], 1.0);
        for l in 0..2 {
            tw.AxRedTFA[i][l][ttop] = tw.AxRedTFA[i][l][nt - 1] + axfa_old[i][l];
            tw.AxRedTSS[i][l][ttop] = tw.AxRedTSS[i][l][nt - 1] + axss_old[i][l];
        }
    }
}
