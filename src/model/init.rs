//! Initial values of the DOFs (FAST.f90 Initialize, the state part, and InitBlDefl).

#![allow(non_snake_case, non_upper_case_globals)]

use super::dofs::*;
use super::Turbine;

/// The initial displacements and velocities of every DOF in the layout of
/// [`crate::model::dofs`], as FAST's Initialize sets `Q(:,1)` and `QD(:,1)`.
#[derive(Debug, Clone, PartialEq)]
pub struct InitialConditions {
    /// Initial displacements (m, rad), length NDOF.
    pub Q: Vec<f64>,
    /// Initial velocities (m/s, rad/s), length NDOF.
    pub QD: Vec<f64>,
    /// Start-up DOF flags (FAST `DOF_FlagInit`).
    pub DOF_FlagInit: Vec<bool>,
    /// Messages FAST would print about incompatible initial tip deflections (InitBlDefl).
    pub warnings: Vec<String>,
}

/// The result of FAST InitBlDefl for one blade: initial flap 1, flap 2 and edge 1 modal
/// displacements.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InitBladeDefl {
    pub InitQF1: f64,
    pub InitQF2: f64,
    pub InitQE1: f64,
}

/// FAST InitBlDefl: the blade-mode displacements that put blade `k`'s tip at OoPDefl
/// (out of plane) and IPDefl (in plane), given the enabled modes and the pitch. When the
/// enabled modes cannot reach both, FAST solves in the least-squares sense or drops one
/// deflection and says so; the messages are pushed to `warnings`.
pub fn InitBlDefl(t: &Turbine, k: usize, warnings: &mut Vec<String>) -> InitBladeDefl {
    let f = &t.features;
    let b = &t.blades;
    let tip = b.TipNode;
    let sf = |l: usize| (b.TwistedSF[k][0][l][tip][0], b.TwistedSF[k][1][l][tip][0]);
    let (cp, sp) = (t.cont.BlPitch[k].cos(), t.cont.BlPitch[k].sin());
    let OoPDefl = t.init.OoPDefl;
    let IPDefl = t.init.IPDefl;
    let blade = format!(" Blade {}:", k + 1);
    let incompat = " Initial blade tip displacements are Incompat with enabled DOFs.";
    let mut warn = |lines: &[&str]| {
        for l in lines {
            warnings.push(format!("{blade}{l}"));
        }
    };
    const APPROX: &str = " An approximate characterization of the specified blade deflection will be made.";
    const BAD_IP: &str = " Initial blade in-plane tip displacement will be ignored.";
    const BAD_OOP: &str = " Initial blade out-of-plane tip displacement will be ignored.";
    const IGNORE: &str = " All initial blade tip displacements will be ignored.";

    // tip deflection of each mode resolved out of plane (row 0) and in plane (row 1)
    let (p3, s3) = sf(2);
    let a12 = p3 * cp + s3 * sp;
    let a22 = -p3 * sp + s3 * cp;
    let a13 = OoPDefl;
    let a23 = IPDefl;

    let mut out = InitBladeDefl::default();

    // one-variable fits of the two equations a1*q = a13, a2*q = a23
    let single = |a1: f64, a2: f64, warn: &mut dyn FnMut(&[&str])| -> f64 {
        if a1 != 0.0 {
            if a2 != 0.0 {
                let q = (a1 * a13 + a2 * a23) / (a1 * a1 + a2 * a2);
                let resid = ((a1 * q - a13).powi(2) + (a2 * q - a23).powi(2)).sqrt();
                if resid != 0.0 {
                    warn(&[incompat, APPROX]);
                }
                q
            } else {
                if IPDefl != 0.0 {
                    warn(&[incompat, BAD_IP]);
                }
                a13 / a1
            }
        } else if a2 != 0.0 {
            if OoPDefl != 0.0 {
                warn(&[incompat, BAD_OOP]);
            }
            a23 / a2
        } else {
            if OoPDefl != 0.0 || IPDefl != 0.0 {
                let mut l = vec![incompat];
                if OoPDefl != 0.0 {
                    l.push(BAD_OOP);
                }
                if IPDefl != 0.0 {
                    l.push(BAD_IP);
                }
                warn(&l);
            }
            0.0
        }
    };

    if f.FlapDOF1 || f.FlapDOF2 {
        // the flap mode that takes the flap deflection: mode 1 if enabled, else mode 2
        let l = if f.FlapDOF1 { 0 } else { 1 };
        let (pf, sf_) = sf(l);
        let a11 = pf * cp + sf_ * sp;
        let a21 = -pf * sp + sf_ * cp;
        let det = a11 * a22 - a12 * a21;
        let (qf, qe) = if det != 0.0 {
            ((a13 * a22 - a12 * a23) / det, (a11 * a23 - a13 * a21) / det)
        } else if !f.EdgeDOF {
            (single(a11, a21, &mut warn), 0.0)
        } else {
            if OoPDefl != 0.0 || IPDefl != 0.0 {
                warn(&[incompat, IGNORE]);
            }
            (0.0, 0.0)
        };
        if l == 0 {
            out.InitQF1 = qf;
        } else {
            out.InitQF2 = qf;
        }
        out.InitQE1 = qe;
    } else {
        out.InitQE1 = single(a12, a22, &mut warn);
    }
    out
}

impl Turbine {
    /// FAST Initialize: the initial DOF values and start-up flags.
    pub fn initial_conditions(&self) -> InitialConditions {
        let n = self.dofs.NDOF;
        let mut Q = vec![0.0; n];
        let mut QD = vec![0.0; n];
        let mut warnings = Vec::new();
        for k in 0..self.conf.NumBl {
            let d = InitBlDefl(self, k, &mut warnings);
            Q[self.dofs.DOF_BF[k][0]] = d.InitQF1;
            Q[self.dofs.DOF_BF[k][1]] = d.InitQF2;
            Q[self.dofs.DOF_BE[k][0]] = d.InitQE1;
        }
        for w in &warnings {
            log::warn!("{w}");
        }
        let i = &self.init;
        let f = &self.features;
        if self.conf.NumBl == 2 {
            Q[DOF_Teet] = i.TeetDefl;
        }
        Q[DOF_GeAz] = i.QAzimInit;
        QD[DOF_GeAz] = i.RotSpeed;
        Q[DOF_RFrl] = i.RotFurl;
        Q[DOF_TFrl] = i.TailFurl;
        Q[DOF_Yaw] = i.NacYaw;
        // the tower-top displacement goes to mode 1 if enabled, else to mode 2
        if f.TwFADOF1 {
            Q[DOF_TFA1] = i.TTDspFA;
        } else if f.TwFADOF2 {
            Q[DOF_TFA2] = i.TTDspFA;
        }
        // FAST's side-to-side DOF is positive toward -yt, hence the sign
        if f.TwSSDOF1 {
            Q[DOF_TSS1] = -i.TTDspSS;
        } else if f.TwSSDOF2 {
            Q[DOF_TSS2] = -i.TTDspSS;
        }
        Q[DOF_Sg] = i.PtfmSurge;
        Q[DOF_Sw] = i.PtfmSway;
        Q[DOF_Hv] = i.PtfmHeave;
        Q[DOF_R] = i.PtfmRoll;
        Q[DOF_P] = i.PtfmPitch;
        Q[DOF_Y] = i.PtfmYaw;
        InitialConditions { Q, QD, DOF_FlagInit: self.dofs.DOF_Flag.clone(), warnings }
    }
}
