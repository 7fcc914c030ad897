//! FAST v7's CalcOuts: every output channel from the state of the last RtHS evaluation.
//!
//! Values go into [`AllOuts`], one slot per FAST output parameter, indexed as FAST's `AllOuts`
//! array by [`Channel::index`] (slot 0 is the time), so that an OutList resolved by
//! [`crate::channels::resolve`] reads its values with `OutParam::value`.
//! Units follow FAST: loads in kN and kN m, angles in degrees, speeds in rpm.

#![allow(non_snake_case)]

use crate::channels::groups as g;
use crate::channels::{Ch, Channel};
use crate::structure::coords::V3;
use crate::structure::params::*;
use crate::structure::eom::ContStates;
use crate::structure::rths::{RtHS, StructInputs};

use crate::consts::{R2D, RPS2RPM};

/// Output parameters CalcOuts needs beyond the structural ones (FAST's SetParameters).
#[derive(Debug, Clone, Default)]
pub struct OutputParams {
    /// Length of the flexible tower (TwrFlexL, m).
    pub TwrFlexL: f64,
    /// Azimuth of blade 1 pointing up, in the azimuth convention of the outputs (deg).
    pub AzimB1Up: f64,
    /// Tip radius normal to the shaft averaged over the blades, and the swept area.
    pub AvgNrmTpRd: f64,
    pub ProjArea: f64,
    pub TipRad: f64,
    /// Distance of the shaft strain gage from the teeter pin / apex (m).
    pub ShftGagL: f64,
    /// Blade and tower gage nodes (0-based analysis-node indices).
    pub BldGagNd: Vec<usize>,
    pub TwrGagNd: Vec<usize>,
}

/// Non-structural values CalcOuts reports: wind, tail-fin aerodynamics, drivetrain.
#[derive(Debug, Clone, Copy, Default)]
pub struct OutputInputs {
    /// Undisturbed hub-height wind (AeroDyn's AD_GetUndisturbedWind), when CompAero.
    pub HHWndVec: Option<[f64; 3]>,
    pub TFinAOA: f64,
    pub TFinCL: f64,
    pub TFinCD: f64,
    pub TFinQ: f64,
    pub TFinKFx: f64,
    pub TFinKFy: f64,
    /// HSS brake torque, generator torque (N m) and electrical power (W).
    pub HSSBrTrq: f64,
    pub GenTrq: f64,
    pub ElecPwr: f64,
}

/// The values of every channel at one time (FAST's `AllOuts(0:533)` and CurveFAST's torsion
/// channels), indexed by [`Channel`]: `outs[Ch::YawBrRAyp] = ...`.
#[derive(Debug, Clone)]
pub struct AllOuts {
    pub time: f64,
    /// Indexed by [`Channel::index`]; `values[0]` is the time.
    pub values: [f64; Channel::COUNT],
}

impl Default for AllOuts {
    fn default() -> Self {
        Self::new()
    }
}

impl AllOuts {
    pub fn new() -> Self {
        AllOuts { time: 0.0, values: [0.0; Channel::COUNT] }
    }

    /// The current value of a channel by any name FAST accepts for it ("Time" gives the
    /// time): for readers of a finished step; CalcOuts itself writes through the typed index.
    pub fn get(&self, name: &str) -> Option<f64> {
        if name.eq_ignore_ascii_case("time") {
            return Some(self.time);
        }
        Channel::lookup(name).map(|c| self[c])
    }
}

impl std::ops::Index<Channel> for AllOuts {
    type Output = f64;
    #[inline]
    fn index(&self, c: Channel) -> &f64 {
        &self.values[c as usize]
    }
}

impl std::ops::IndexMut<Channel> for AllOuts {
    #[inline]
    fn index_mut(&mut self, c: Channel) -> &mut f64 {
        &mut self.values[c as usize]
    }
}

/// The accelerations and loads of the last RtHS evaluation with their QD2T terms (loads in
/// kN and kN m): what CalcOuts derives from RtHS's partials before it writes any channel.
struct Acc {
    AngAccEB: V3,
    AngAccER: V3,
    AngAccEX: V3,
    LinAccEIMU: V3,
    LinAccEO: V3,
    LinAccEZ: V3,
    FrcONcRt: V3,
    FrcPRot: V3,
    FrcT0Trb: V3,
    MomBNcRt: V3,
    MomLPRot: V3,
    MomNGnRt: V3,
    MomNTail: V3,
    MomX0Trb: V3,
    LinAccES: [Vec<V3>; MAXBL],
    FrcS0B: [V3; MAXBL],
    MomH0B: [V3; MAXBL],
    AngAccEM: [Vec<V3>; MAXBL],
    LinAccET: Vec<V3>,
}

/// What every CalcOuts stage reads.
#[derive(Clone, Copy)]
struct Ctx<'a> {
    p: &'a StructParams,
    op: &'a OutputParams,
    r: &'a RtHS,
    QT: &'a [f64; MAXDOF],
    QDT: &'a [f64; MAXDOF],
    oi: &'a OutputInputs,
    a: &'a Acc,
    cmd: &'a StructInputs,
}

/// FAST's CalcOuts: fills `out` from the last evaluation of the equations of motion
/// (`structure::eval`, at the state `x` with the commands `cmd`): its outputs `r.y` and the
/// kinematics and partial loads its workspace `r` keeps; the structural parameters `p`, the
/// output parameters `op` and the aerodynamic and drivetrain values `oi`.
#[allow(clippy::too_many_arguments)]
pub fn calc_outs(
    out: &mut AllOuts,
    time: f64,
    p: &StructParams,
    op: &OutputParams,
    r: &RtHS,
    x: &ContStates,
    cmd: &StructInputs,
    oi: &OutputInputs,
) {
    let (QT, QDT) = (&x.q, &x.qd);
    out.values.fill(0.0);
    out.time = time;
    out[Ch::Time] = time;
    let a = accelerations(p, r);
    let c = Ctx { p, op, r, QT, QDT, oi, a: &a, cmd };
    wind_and_blade_motions(out, &c);
    rotor_nacelle_tower_motions(out, &c);
    blade_loads(out, &c);
    shaft_and_tower_loads(out, &c);
}

/// The QD2T terms added to RtHS's accelerations and loads (CalcOuts's first part).
fn accelerations(p: &StructParams, r: &RtHS) -> Acc {
    let QD2T = &r.y.QD2T;
    let srt = r.sets.SrtPS.as_slice();

    // Accelerations and loads including the QD2T terms.
    let mut AngAccEB = r.AngAccEBt;
    let mut AngAccER = r.AngAccERt;
    let mut AngAccEX = r.AngAccEXt;
    let mut LinAccEIMU = r.LinAccEIMUt;
    let mut LinAccEO = r.LinAccEOt;
    let mut LinAccEZ = V3::zeros();
    let mut FrcONcRt = r.FrcONcRtt;
    let mut FrcPRot = r.FrcPRott;
    let mut FrcT0Trb = r.FrcT0Trbt;
    let mut MomBNcRt = r.MomBNcRtt;
    let mut MomLPRot = r.MomLPRott;
    let mut MomNGnRt = r.MomNGnRtt;
    let mut MomNTail = r.MomNTailt;
    let mut MomX0Trb = r.MomX0Trbt;
    for &i in srt {
        let a = QD2T[i];
        AngAccEB += r.PAngVelEB[i][0] * a;
        AngAccER += r.PAngVelER[i][0] * a;
        LinAccEIMU += r.PLinVelEIMU[i][0] * a;
        LinAccEO += r.PLinVelEO[i][0] * a;
        FrcONcRt += r.PFrcONcRt[i] * a;
        FrcPRot += r.PFrcPRot[i] * a;
        FrcT0Trb += r.PFrcT0Trb[i] * a;
        MomBNcRt += r.PMomBNcRt[i] * a;
        MomLPRot += r.PMomLPRot[i] * a;
        MomNGnRt += r.PMomNGnRt[i] * a;
        MomNTail += r.PMomNTail[i] * a;
        MomX0Trb += r.PMomX0Trb[i] * a;
    }
    for &i in r.sets.PYE.as_slice() {
        AngAccEX += r.PAngVelEX[i][0] * QD2T[i];
        LinAccEZ += r.PLinVelEZ[i][0] * QD2T[i];
    }
    let nb = p.NumBl;
    let mut LinAccES: [Vec<V3>; MAXBL] = [Vec::new(), Vec::new(), Vec::new()];
    let mut FrcS0B = [V3::zeros(); MAXBL];
    let mut MomH0B = [V3::zeros(); MAXBL];
    for k in 0..nb {
        let pse = r.sets.PSE[k].as_slice();
        FrcS0B[k] = r.FrcS0Bt[k];
        MomH0B[k] = r.MomH0Bt[k];
        for &i in pse {
            FrcS0B[k] += r.PFrcS0B[k][i] * QD2T[i];
            MomH0B[k] += r.PMomH0B[k][i] * QD2T[i];
        }
        LinAccES[k] = r.blade[k]
            .iter()
            .enumerate()
            .map(|(j, n)| {
                let mut a = n.LinAccESt;
                for &i in pse {
                    a += r.plinvel_es(k, j, i) * QD2T[i];
                }
                a
            })
            .collect();
    }
    // CurveFAST blades: the elements' angular accelerations, for the twist inertia in the
    // gage moments
    let mut AngAccEM: [Vec<V3>; MAXBL] = [Vec::new(), Vec::new(), Vec::new()];
    for k in 0..nb {
        if p.blades[k].curve {
            let pse = r.sets.PSE[k].as_slice();
            AngAccEM[k] = (0..p.BldNodes)
                .map(|j| {
                    let mut a = r.blade[k][j].AngAccEMt;
                    for &i in pse {
                        a += r.pangvel_em(k, j, i) * QD2T[i];
                    }
                    a
                })
                .collect();
        }
    }
    let LinAccET: Vec<V3> = r
        .tower
        .iter()
        .map(|t| {
            let mut a = t.LinAccETt;
            for &i in r.sets.PTE.as_slice() {
                a += t.PLinVelET[i][0] * QD2T[i];
            }
            a
        })
        .collect();
    FrcONcRt *= 0.001;
    FrcPRot *= 0.001;
    FrcT0Trb *= 0.001;
    MomBNcRt *= 0.001;
    MomLPRot *= 0.001;
    MomNGnRt *= 0.001;
    MomNTail *= 0.001;
    MomX0Trb *= 0.001;
    for k in 0..nb {
        FrcS0B[k] *= 0.001;
        MomH0B[k] *= 0.001;
    }

    Acc { AngAccEB, AngAccER, AngAccEX, LinAccEIMU, LinAccEO, LinAccEZ, FrcONcRt, FrcPRot, FrcT0Trb, MomBNcRt, MomLPRot, MomNGnRt, MomNTail, MomX0Trb, LinAccES, FrcS0B, MomH0B, AngAccEM, LinAccET }
}

/// The wind, tail-fin, blade-motion and teeter channels.
fn wind_and_blade_motions(out: &mut AllOuts, c: &Ctx) {
    let Ctx { p, op, r, QT, QDT, oi, a, .. } = *c;
    let (nb, tip) = (p.NumBl, p.BldNodes);
    let di = &r.di;
    let cs = &r.cs;
    let QD2T = &r.y.QD2T;
    let (d1, d2, d3) = (cs.d1, cs.d2, cs.d3);

    let LinAccES = &a.LinAccES;
    // Wind and tail fin.
    if let Some(w) = oi.HHWndVec {
        out[Ch::WindVxi] = w[0];
        out[Ch::WindVyi] = w[1];
        out[Ch::WindVzi] = w[2];
        out[Ch::TotWindV] = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        let hor = (w[0] * w[0] + w[1] * w[1]).sqrt();
        out[Ch::HorWindV] = hor;
        out[Ch::HorWndDir] = w[1].atan2(w[0]) * R2D;
        out[Ch::VerWndDir] = w[2].atan2(hor) * R2D;
        out[Ch::TFinAlpha] = oi.TFinAOA * R2D;
        out[Ch::TFinCLift] = oi.TFinCL;
        out[Ch::TFinCDrag] = oi.TFinCD;
        out[Ch::TFinDnPrs] = oi.TFinQ;
        out[Ch::TFinCPFx] = oi.TFinKFx * 0.001;
        out[Ch::TFinCPFy] = oi.TFinKFy * 0.001;
    }

    // Blade motions.
    for k in 0..nb {
        let bk = &r.blade[k];
        let (i1, i2, i3) = (cs.i1[k], cs.i2[k], cs.i3[k]);
        let (j1, j2, j3) = (cs.j1[k], cs.j2[k], cs.j3[k]);
        let bp = &p.blades[k];
        // CurveFAST: deflection from the undeflected curved tip (eq. 3.4's offsets)
        let rSTipPSTip = if bp.curve {
            bk[tip].rS0S - j3 * p.BldFlexL - j1 * bp.RefAxis[tip][0] - j2 * bp.RefAxis[tip][1]
        } else {
            bk[tip].rS0S - j3 * p.BldFlexL
        };
        let rOSTip = bk[tip].rS - r.rO;
        let xn = rOSTip.dot(&d1);
        let yn = -rOSTip.dot(&d3);
        let zn = rOSTip.dot(&d2);
        out[g::TipDxc[k]] = rSTipPSTip.dot(&i1);
        out[g::TipDyc[k]] = rSTipPSTip.dot(&i2);
        out[g::TipDzc[k]] = rSTipPSTip.dot(&i3);
        out[g::TipDxb[k]] = rSTipPSTip.dot(&j1);
        out[g::TipDyb[k]] = rSTipPSTip.dot(&j2);
        let nl = &cs.nodes[k][tip - 1];
        out[g::TipALxb[k]] = LinAccES[k][tip].dot(&nl.n1);
        out[g::TipALyb[k]] = LinAccES[k][tip].dot(&nl.n2);
        out[g::TipALzb[k]] = LinAccES[k][tip].dot(&nl.n3);
        out[g::TipRDxb[k]] = bk[tip].AngPosHM.dot(&j1) * R2D;
        out[g::TipRDyb[k]] = bk[tip].AngPosHM.dot(&j2) * R2D;
        if bp.curve {
            // TwstDefl: the tip's rotation about its undeflected axis (j3 for a straight
            // blade), from the torsion DOF and the bending-twist coupling of the modes
            let t = bp.RefRot[tip] * nalgebra::Vector3::z();
            let axis = j1 * t.x + j2 * t.y + j3 * t.z;
            out[g::TipRDzc[k]] = bk[tip].AngPosHM.dot(&axis) * R2D;
        }
        let bt = di.DOF_BT[k];
        out[g::Q_BT[k]] = QT[bt];
        out[g::QD_BT[k]] = QDT[bt];
        out[g::QD2_BT[k]] = QD2T[bt];
        let clr = if zn > 0.0 { (xn * xn + yn * yn + zn * zn).sqrt() } else { (xn * xn + yn * yn).sqrt() };
        out[g::TipClrnc[k]] = clr;
        // Gage motions; the deflections and rotations are v7.01's (CalcOuts of v7.02.00b)
        let dof4 = [di.DOF_BF[k][0], di.DOF_BF[k][1], di.DOF_BE[k], di.DOF_BT[k]];
        for (gi, &gn) in op.BldGagNd.iter().enumerate().take(9) {
            let n = &cs.nodes[k][gn];
            let a = LinAccES[k][gn];
            out[g::SpnALxb[k][gi]] = a.dot(&n.n1);
            out[g::SpnALyb[k][gi]] = a.dot(&n.n2);
            out[g::SpnALzb[k][gi]] = a.dot(&n.n3);
            // rSPS: from the undeflected node (CurveFAST: on the curved reference axis)
            let mut rSPS = bk[gn].rS0S - j3 * p.RNodes[gn];
            if bp.curve {
                rSPS -= j1 * bp.RefAxis[gn][0] + j2 * bp.RefAxis[gn][1];
            }
            out[g::SpnTDxb[k][gi]] = rSPS.dot(&j1);
            out[g::SpnTDyb[k][gi]] = rSPS.dot(&j2);
            out[g::SpnTDzb[k][gi]] = rSPS.dot(&j3);
            // AngPosHM at the gage node, as RtHS forms it at every node in v7.01
            let m = &bk[gn].PAngVelEM;
            let AngPosHM: V3 = (0..4).map(|i| m[i] * QT[dof4[i]]).sum();
            out[g::SpnRDxb[k][gi]] = AngPosHM.dot(&j1) * R2D;
            out[g::SpnRDyb[k][gi]] = AngPosHM.dot(&j2) * R2D;
            if bp.curve {
                // FAST leaves SpnRDzb zero (no torsion); CurveFAST's twist about the
                // undeflected local axis, as for TipRDzc
                let t = bp.RefRot[gn] * nalgebra::Vector3::z();
                out[g::SpnRDzb[k][gi]] = AngPosHM.dot(&(j1 * t.x + j2 * t.y + j3 * t.z)) * R2D;
            }
        }
        out[g::PtchPMzc[k]] = c.cmd.BlPitch[k] * R2D;
    }
    if nb == 2 {
        out[Ch::TeetPya] = QT[di.DOF_Teet] * R2D;
        out[Ch::TeetVya] = QDT[di.DOF_Teet] * R2D;
        out[Ch::TeetAya] = QD2T[di.DOF_Teet] * R2D;
    }
    dof_values(out, c);

}

/// FAST v7.01's DOF channels: every DOF's displacement, velocity and acceleration in its own
/// units (m or rad), the blades' for blades present, teeter on a two-blader only.
fn dof_values(out: &mut AllOuts, c: &Ctx) {
    let Ctx { p, r, QT, QDT, .. } = *c;
    let (di, QD2T) = (&r.di, &r.y.QD2T);
    let fixed = [
        (Ch::Q_DrTr, Ch::QD_DrTr, Ch::QD2_DrTr, DOF_DrTr),
        (Ch::Q_GeAz, Ch::QD_GeAz, Ch::QD2_GeAz, DOF_GeAz),
        (Ch::Q_RFrl, Ch::QD_RFrl, Ch::QD2_RFrl, DOF_RFrl),
        (Ch::Q_TFrl, Ch::QD_TFrl, Ch::QD2_TFrl, DOF_TFrl),
        (Ch::Q_Yaw, Ch::QD_Yaw, Ch::QD2_Yaw, DOF_Yaw),
        (Ch::Q_TFA1, Ch::QD_TFA1, Ch::QD2_TFA1, DOF_TFA1),
        (Ch::Q_TSS1, Ch::QD_TSS1, Ch::QD2_TSS1, DOF_TSS1),
        (Ch::Q_TFA2, Ch::QD_TFA2, Ch::QD2_TFA2, DOF_TFA2),
        (Ch::Q_TSS2, Ch::QD_TSS2, Ch::QD2_TSS2, DOF_TSS2),
        (Ch::Q_Sg, Ch::QD_Sg, Ch::QD2_Sg, DOF_Sg),
        (Ch::Q_Sw, Ch::QD_Sw, Ch::QD2_Sw, DOF_Sw),
        (Ch::Q_Hv, Ch::QD_Hv, Ch::QD2_Hv, DOF_Hv),
        (Ch::Q_R, Ch::QD_R, Ch::QD2_R, DOF_R),
        (Ch::Q_P, Ch::QD_P, Ch::QD2_P, DOF_P),
        (Ch::Q_Y, Ch::QD_Y, Ch::QD2_Y, DOF_Y),
    ];
    let mut put = |(q, qd, qd2, i): (Channel, Channel, Channel, usize)| {
        out[q] = QT[i];
        out[qd] = QDT[i];
        out[qd2] = QD2T[i];
    };
    fixed.into_iter().for_each(&mut put);
    for k in 0..p.NumBl {
        put((g::Q_BE1[k], g::QD_BE1[k], g::QD2_BE1[k], di.DOF_BE[k]));
        put((g::Q_BF1[k], g::QD_BF1[k], g::QD2_BF1[k], di.DOF_BF[k][0]));
        put((g::Q_BF2[k], g::QD_BF2[k], g::QD2_BF2[k], di.DOF_BF[k][1]));
    }
    if p.NumBl == 2 {
        put((Ch::Q_Teet, Ch::QD_Teet, Ch::QD2_Teet, di.DOF_Teet));
    }
}

/// The shaft, nacelle IMU, furl, yaw, tower-top, tower-gage and platform motions.
fn rotor_nacelle_tower_motions(out: &mut AllOuts, c: &Ctx) {
    let Ctx { p, op, r, QT, QDT, oi, a, .. } = *c;
    let cs = &r.cs;
    let QD2T = &r.y.QD2T;
    let (a1, a2, a3) = (cs.a1, cs.a2, cs.a3);
    let (b1, b2, b3) = (cs.b1, cs.b2, cs.b3);
    let (c1, c2, c3) = (cs.c1, cs.c2, cs.c3);

    let (AngAccEB, AngAccER, AngAccEX, LinAccEIMU, LinAccEO, LinAccEZ) = (a.AngAccEB, a.AngAccER, a.AngAccEX, a.LinAccEIMU, a.LinAccEO, a.LinAccEZ);
    let LinAccET = &a.LinAccET;
    // Shaft motions.
    let fmod = |x: f64| x - 360.0 * (x / 360.0).trunc();
    out[Ch::LSSTipPxa] = fmod((QT[DOF_GeAz] + QT[DOF_DrTr]) * R2D + op.AzimB1Up + 90.0);
    out[Ch::LSSGagPxa] = fmod(QT[DOF_GeAz] * R2D + op.AzimB1Up + 90.0);
    out[Ch::LSSTipVxa] = (QDT[DOF_GeAz] + QDT[DOF_DrTr]) * RPS2RPM;
    out[Ch::LSSTipAxa] = (QD2T[DOF_GeAz] + QD2T[DOF_DrTr]) * R2D;
    out[Ch::LSSGagVxa] = QDT[DOF_GeAz] * RPS2RPM;
    out[Ch::LSSGagAxa] = QD2T[DOF_GeAz] * R2D;
    out[Ch::HSShftV] = p.GBRatio * out[Ch::LSSGagVxa];
    out[Ch::HSShftA] = p.GBRatio * out[Ch::LSSGagAxa];
    let wvx = out[Ch::WindVxi];
    if wvx != 0.0 {
        out[Ch::TipSpdRat] = (QDT[DOF_GeAz] + QDT[DOF_DrTr]) * op.AvgNrmTpRd / wvx;
    }

    // Nacelle IMU.
    out[Ch::NcIMUTVxs] = r.LinVelEIMU.dot(&c1);
    out[Ch::NcIMUTVys] = -r.LinVelEIMU.dot(&c3);
    out[Ch::NcIMUTVzs] = r.LinVelEIMU.dot(&c2);
    out[Ch::NcIMUTAxs] = LinAccEIMU.dot(&c1);
    out[Ch::NcIMUTAys] = -LinAccEIMU.dot(&c3);
    out[Ch::NcIMUTAzs] = LinAccEIMU.dot(&c2);
    out[Ch::NcIMURVxs] = r.AngVelER.dot(&c1) * R2D;
    out[Ch::NcIMURVys] = -r.AngVelER.dot(&c3) * R2D;
    out[Ch::NcIMURVzs] = r.AngVelER.dot(&c2) * R2D;
    out[Ch::NcIMURAxs] = AngAccER.dot(&c1) * R2D;
    out[Ch::NcIMURAys] = -AngAccER.dot(&c3) * R2D;
    out[Ch::NcIMURAzs] = AngAccER.dot(&c2) * R2D;

    // Furl and yaw.
    out[Ch::RotFurlP] = QT[DOF_RFrl] * R2D;
    out[Ch::RotFurlV] = QDT[DOF_RFrl] * R2D;
    out[Ch::RotFurlA] = QD2T[DOF_RFrl] * R2D;
    out[Ch::TailFurlP] = QT[DOF_TFrl] * R2D;
    out[Ch::TailFurlV] = QDT[DOF_TFrl] * R2D;
    out[Ch::TailFurlA] = QD2T[DOF_TFrl] * R2D;
    out[Ch::YawPzn] = QT[DOF_Yaw] * R2D;
    out[Ch::YawVzn] = QDT[DOF_Yaw] * R2D;
    out[Ch::YawAzn] = QD2T[DOF_Yaw] * R2D;

    // Tower top.
    let rOPO = r.rT0O - a2 * op.TwrFlexL;
    out[Ch::YawBrTDxp] = rOPO.dot(&b1);
    out[Ch::YawBrTDyp] = -rOPO.dot(&b3);
    out[Ch::YawBrTDzp] = rOPO.dot(&b2);
    out[Ch::YawBrTDxt] = rOPO.dot(&a1);
    out[Ch::YawBrTDyt] = -rOPO.dot(&a3);
    out[Ch::YawBrTDzt] = rOPO.dot(&a2);
    out[Ch::YawBrTAxp] = LinAccEO.dot(&b1);
    out[Ch::YawBrTAyp] = -LinAccEO.dot(&b3);
    out[Ch::YawBrTAzp] = LinAccEO.dot(&b2);
    out[Ch::YawBrRDxt] = r.AngPosXB.dot(&a1) * R2D;
    out[Ch::YawBrRDyt] = -r.AngPosXB.dot(&a3) * R2D;
    out[Ch::YawBrRDzt] = r.AngPosXB.dot(&a2) * R2D;
    out[Ch::YawBrRVxp] = r.AngVelEB.dot(&b1) * R2D;
    out[Ch::YawBrRVyp] = -r.AngVelEB.dot(&b3) * R2D;
    out[Ch::YawBrRVzp] = r.AngVelEB.dot(&b2) * R2D;
    out[Ch::YawBrRAxp] = AngAccEB.dot(&b1) * R2D;
    out[Ch::YawBrRAyp] = -AngAccEB.dot(&b3) * R2D;
    out[Ch::YawBrRAzp] = AngAccEB.dot(&b2) * R2D;

    // Tower gages.
    for (gi, &gn) in op.TwrGagNd.iter().enumerate().take(9) {
        let a = LinAccET[gn];
        out[g::TwHtALxt[gi]] = a.dot(&cs.t1[gn]);
        out[g::TwHtALyt[gi]] = -a.dot(&cs.t3[gn]);
        out[g::TwHtALzt[gi]] = a.dot(&cs.t2[gn]);
        // v7.01: deflection and rotation relative to the undeflected tower (TwHtRDzt, the
        // tower's torsion, is zero in FAST and stays so), position and orientation in the
        // inertial frame
        let t = &r.tower[gn];
        let rTPT = t.rT0T - a2 * p.HNodes[gn];
        out[g::TwHtTDxt[gi]] = rTPT.dot(&a1);
        out[g::TwHtTDyt[gi]] = -rTPT.dot(&a3);
        out[g::TwHtTDzt[gi]] = rTPT.dot(&a2);
        let AngPosXF = t.AngPosEF - r.AngPosEX;
        out[g::TwHtRDxt[gi]] = AngPosXF.dot(&a1) * R2D;
        out[g::TwHtRDyt[gi]] = -AngPosXF.dot(&a3) * R2D;
        out[g::TwHtTPxi[gi]] = t.rT[0];
        out[g::TwHtTPyi[gi]] = -t.rT[2];
        out[g::TwHtTPzi[gi]] = t.rT[1] - p.PtfmRef;
        out[g::TwHtRPxi[gi]] = t.AngPosEF[0] * R2D;
        out[g::TwHtRPyi[gi]] = -t.AngPosEF[2] * R2D;
        out[g::TwHtRPzi[gi]] = t.AngPosEF[1] * R2D;
    }

    // Platform motions.
    out[Ch::PtfmTDxt] = r.rZ.dot(&a1);
    out[Ch::PtfmTDyt] = -r.rZ.dot(&a3);
    out[Ch::PtfmTDzt] = r.rZ.dot(&a2);
    out[Ch::PtfmTDxi] = QT[DOF_Sg];
    out[Ch::PtfmTDyi] = QT[DOF_Sw];
    out[Ch::PtfmTDzi] = QT[DOF_Hv];
    out[Ch::PtfmTVxt] = r.LinVelEZ.dot(&a1);
    out[Ch::PtfmTVyt] = -r.LinVelEZ.dot(&a3);
    out[Ch::PtfmTVzt] = r.LinVelEZ.dot(&a2);
    out[Ch::PtfmTVxi] = QDT[DOF_Sg];
    out[Ch::PtfmTVyi] = QDT[DOF_Sw];
    out[Ch::PtfmTVzi] = QDT[DOF_Hv];
    out[Ch::PtfmTAxt] = LinAccEZ.dot(&a1);
    out[Ch::PtfmTAyt] = -LinAccEZ.dot(&a3);
    out[Ch::PtfmTAzt] = LinAccEZ.dot(&a2);
    out[Ch::PtfmTAxi] = QD2T[DOF_Sg];
    out[Ch::PtfmTAyi] = QD2T[DOF_Sw];
    out[Ch::PtfmTAzi] = QD2T[DOF_Hv];
    out[Ch::PtfmRDxi] = QT[DOF_R] * R2D;
    out[Ch::PtfmRDyi] = QT[DOF_P] * R2D;
    out[Ch::PtfmRDzi] = QT[DOF_Y] * R2D;
    out[Ch::PtfmRVxt] = r.AngVelEX.dot(&a1) * R2D;
    out[Ch::PtfmRVyt] = -r.AngVelEX.dot(&a3) * R2D;
    out[Ch::PtfmRVzt] = r.AngVelEX.dot(&a2) * R2D;
    out[Ch::PtfmRVxi] = QDT[DOF_R] * R2D;
    out[Ch::PtfmRVyi] = QDT[DOF_P] * R2D;
    out[Ch::PtfmRVzi] = QDT[DOF_Y] * R2D;
    out[Ch::PtfmRAxt] = AngAccEX.dot(&a1) * R2D;
    out[Ch::PtfmRAyt] = -AngAccEX.dot(&a3) * R2D;
    out[Ch::PtfmRAzt] = AngAccEX.dot(&a2) * R2D;
    out[Ch::PtfmRAxi] = QD2T[DOF_R] * R2D;
    out[Ch::PtfmRAyi] = QD2T[DOF_P] * R2D;
    out[Ch::PtfmRAzi] = QD2T[DOF_Y] * R2D;
    if oi.HHWndVec.is_some() {
        let e = out[Ch::HorWndDir] - out[Ch::YawPzn] - out[Ch::YawBrRDzt] - out[Ch::PtfmRDzi];
        out[Ch::NacYawErr] = e;
    }

}

/// The blade root and span loads.
fn blade_loads(out: &mut AllOuts, c: &Ctx) {
    let Ctx { p, op, r, a, .. } = *c;
    let (nb, tip) = (p.NumBl, p.BldNodes);
    let cs = &r.cs;
    let z2 = cs.z2;
    let g = p.Gravity;

    let (LinAccES, FrcS0B, MomH0B, AngAccEM) = (&a.LinAccES, &a.FrcS0B, &a.MomH0B, &a.AngAccEM);
    // Blade root and span loads.
    for k in 0..nb {
        let bp = &p.blades[k];
        let (i1, i2, i3) = (cs.i1[k], cs.i2[k], cs.i3[k]);
        let (j1, j2, j3) = (cs.j1[k], cs.j2[k], cs.j3[k]);
        out[g::RootFxc[k]] = FrcS0B[k].dot(&i1);
        out[g::RootFyc[k]] = FrcS0B[k].dot(&i2);
        out[g::RootFzc[k]] = FrcS0B[k].dot(&i3);
        out[g::RootFxb[k]] = FrcS0B[k].dot(&j1);
        out[g::RootFyb[k]] = FrcS0B[k].dot(&j2);
        out[g::RootMxc[k]] = MomH0B[k].dot(&i1);
        out[g::RootMyc[k]] = MomH0B[k].dot(&i2);
        out[g::RootMzc[k]] = MomH0B[k].dot(&i3);
        out[g::RootMxb[k]] = MomH0B[k].dot(&j1);
        out[g::RootMyb[k]] = MomH0B[k].dot(&j2);
        let bk = &r.blade[k];
        for (gi, &gn) in op.BldGagNd.iter().enumerate().take(9) {
            let r0 = bk[gn].rS0S;
            // the force (v7.01's SpnFL) and moment of the blade outboard of the gage
            let ftip = r.FSTipDrag[k] - (z2 * g + LinAccES[k][tip]) * bp.TipMass;
            let mut f = ftip;
            let mut m = (bk[tip].rS0S - r0).cross(&ftip);
            for j in (gn + 1)..p.BldNodes {
                let fj = r.FSAero[k][j] - (z2 * g + LinAccES[k][j]) * bp.MassB[j];
                f += fj * p.DRNodes[j];
                let t = (bk[j].rS0S - r0).cross(&fj);
                m += (t + r.MMAero[k][j]) * p.DRNodes[j];
            }
            f += (r.FSAero[k][gn] - (z2 * g + LinAccES[k][gn]) * bp.MassB[gn]) * (0.5 * p.DRNodes[gn]);
            f *= 0.001;
            if bp.curve {
                // CurveFAST, section 3.5.2 with the curved geometry: the outboard half of the
                // gage element lies along its deflected axis n3, and every element outboard
                // carries its twist inertia moment (eq. 3.24)
                let twist = |j: usize| {
                    let (jc, n3, w) = (bp.InerBTor[j], cs.nodes[k][j].n3, bk[j].AngVelEM);
                    let h = |v: &V3| n3 * (jc * n3.dot(v));
                    -h(&AngAccEM[k][j]) - w.cross(&h(&w))
                };
                for j in (gn + 1)..p.BldNodes {
                    m += twist(j);
                }
                let arm = cs.nodes[k][gn].n3 * (0.25 * p.DRNodes[gn]);
                let t = arm.cross(&(r.FSAero[k][gn] - (z2 * g + LinAccES[k][gn]) * bp.MassB[gn]));
                m += (t + r.MMAero[k][gn]) * (0.5 * p.DRNodes[gn]) + twist(gn) * 0.5;
            } else {
                let t = (j3 * (0.25 * p.DRNodes[gn])).cross(&(r.FSAero[k][gn] - (z2 * g + LinAccES[k][gn]) * bp.MassB[gn]));
                m += (t + r.MMAero[k][gn]) * (0.5 * p.DRNodes[gn]);
            }
            m *= 0.001;
            let n = &cs.nodes[k][gn];
            out[g::SpnMLxb[k][gi]] = m.dot(&n.n1);
            out[g::SpnMLyb[k][gi]] = m.dot(&n.n2);
            out[g::SpnMLzb[k][gi]] = m.dot(&n.n3);
            out[g::SpnFLxb[k][gi]] = f.dot(&n.n1);
            out[g::SpnFLyb[k][gi]] = f.dot(&n.n2);
            out[g::SpnFLzb[k][gi]] = f.dot(&n.n3);
        }
    }
}

/// The shaft loads and rotor performance, the yaw bearing, tower base and tower gage loads.
fn shaft_and_tower_loads(out: &mut AllOuts, c: &Ctx) {
    let Ctx { p, op, r, QDT, oi, a, .. } = *c;
    let cs = &r.cs;
    let (z1, z2, z3) = (cs.z1, cs.z2, cs.z3);
    let (a1, a2, a3) = (cs.a1, cs.a2, cs.a3);
    let (b1, b3) = (cs.b1, cs.b3);
    let (c2, c3) = (cs.c2, cs.c3);
    let (d1, d2, d3) = (cs.d1, cs.d2, cs.d3);
    let (e1, e2, e3) = (cs.e1, cs.e2, cs.e3);
    let g = p.Gravity;

    let (LinAccEO, FrcONcRt, FrcPRot, FrcT0Trb, MomBNcRt, MomLPRot, MomNGnRt, MomNTail, MomX0Trb) = (a.LinAccEO, a.FrcONcRt, a.FrcPRot, a.FrcT0Trb, a.MomBNcRt, a.MomLPRot, a.MomNGnRt, a.MomNTail, a.MomX0Trb);
    let LinAccET = &a.LinAccET;
    let wvx = out[Ch::WindVxi];
    let fmod = |x: f64| x - 360.0 * (x / 360.0).trunc();
    // Shaft loads and rotor performance.
    let com_denom = 0.5 * p.AirDens * op.ProjArea * wvx * wvx;
    out[Ch::LSShftFxa] = FrcPRot.dot(&e1);
    out[Ch::LSShftFya] = FrcPRot.dot(&e2);
    out[Ch::LSShftFza] = FrcPRot.dot(&e3);
    out[Ch::LSShftFys] = -FrcPRot.dot(&c3);
    out[Ch::LSShftFzs] = FrcPRot.dot(&c2);
    out[Ch::LSShftMxa] = MomLPRot.dot(&e1);
    out[Ch::LSSTipMya] = MomLPRot.dot(&e2);
    out[Ch::LSSTipMza] = MomLPRot.dot(&e3);
    out[Ch::LSSTipMys] = -MomLPRot.dot(&c3);
    out[Ch::LSSTipMzs] = MomLPRot.dot(&c2);
    let fxa = out[Ch::LSShftFxa];
    if fxa != 0.0 {
        let ys = -out[Ch::LSSTipMzs] / fxa;
        let zs = out[Ch::LSSTipMys] / fxa;
        out[Ch::CThrstAzm] = fmod((-zs).atan2(-ys) * R2D + 360.0 + op.AzimB1Up + 90.0);
        out[Ch::CThrstRad] = ((ys * ys + zs * zs).sqrt() / op.AvgNrmTpRd).min(1.0);
    }
    let mxa = out[Ch::LSShftMxa];
    out[Ch::RotPwr] = (QDT[DOF_GeAz] + QDT[DOF_DrTr]) * mxa;
    if com_denom != 0.0 {
        out[Ch::RotCq] = 1000.0 * mxa / (com_denom * op.TipRad);
        out[Ch::RotCp] = 1000.0 * out[Ch::RotPwr] / (com_denom * wvx);
        out[Ch::RotCt] = 1000.0 * fxa / com_denom;
    }
    out[Ch::LSSGagMya] = out[Ch::LSSTipMya] + op.ShftGagL * out[Ch::LSShftFza];
    out[Ch::LSSGagMza] = out[Ch::LSSTipMza] - op.ShftGagL * out[Ch::LSShftFya];
    out[Ch::LSSGagMys] = out[Ch::LSSTipMys] + op.ShftGagL * out[Ch::LSShftFzs];
    out[Ch::LSSGagMzs] = out[Ch::LSSTipMzs] - op.ShftGagL * out[Ch::LSShftFys];
    out[Ch::HSShftTq] = mxa * r.y.GBoxEffFac / p.GBRatio;
    out[Ch::HSShftPwr] = out[Ch::HSShftTq] * p.GBRatio * QDT[DOF_GeAz];
    out[Ch::HSSBrTq] = 0.001 * oi.HSSBrTrq;
    out[Ch::GenTq] = 0.001 * oi.GenTrq;
    out[Ch::GenPwr] = 0.001 * oi.ElecPwr;
    if com_denom != 0.0 {
        out[Ch::HSShftCq] = 1000.0 * out[Ch::HSShftTq] / (com_denom * op.TipRad);
        out[Ch::HSShftCp] = 1000.0 * out[Ch::HSShftPwr] / (com_denom * wvx);
        out[Ch::GenCq] = 1000.0 * out[Ch::GenTq] / (com_denom * op.TipRad);
        out[Ch::GenCp] = 1000.0 * out[Ch::GenPwr] / (com_denom * wvx);
    }
    out[Ch::RFrlBrM] = MomNGnRt.dot(&cs.rfa);
    out[Ch::TFrlBrM] = MomNTail.dot(&cs.tfa);

    // Yaw bearing and tower base.
    out[Ch::YawBrFxn] = FrcONcRt.dot(&d1);
    out[Ch::YawBrFyn] = -FrcONcRt.dot(&d3);
    out[Ch::YawBrFzn] = FrcONcRt.dot(&d2);
    out[Ch::YawBrFxp] = FrcONcRt.dot(&b1);
    out[Ch::YawBrFyp] = -FrcONcRt.dot(&b3);
    out[Ch::YawBrMxn] = MomBNcRt.dot(&d1);
    out[Ch::YawBrMyn] = -MomBNcRt.dot(&d3);
    out[Ch::YawBrMzn] = MomBNcRt.dot(&d2);
    out[Ch::YawBrMxp] = MomBNcRt.dot(&b1);
    out[Ch::YawBrMyp] = -MomBNcRt.dot(&b3);
    out[Ch::TwrBsFxt] = FrcT0Trb.dot(&a1);
    out[Ch::TwrBsFyt] = -FrcT0Trb.dot(&a3);
    out[Ch::TwrBsFzt] = FrcT0Trb.dot(&a2);
    out[Ch::TwrBsMxt] = MomX0Trb.dot(&a1);
    out[Ch::TwrBsMyt] = -MomX0Trb.dot(&a3);
    out[Ch::TwrBsMzt] = MomX0Trb.dot(&a2);

    // Tower gage loads (tower aerodynamic and hydrodynamic loads are zero in FAST v7 on land).
    let FrcONcRtN = FrcONcRt * 1000.0;
    let MomBNcRtN = MomBNcRt * 1000.0;
    for (gi, &gn) in op.TwrGagNd.iter().enumerate().take(9) {
        let r0 = r.tower[gn].rZT;
        // the force (v7.01's TwHtFL) and moment of what is above the gage
        let ftop = FrcONcRtN - (z2 * g + LinAccEO) * p.YawBrMass;
        let mut f = ftop;
        let mut m = (r.rZO - r0).cross(&ftop) + MomBNcRtN;
        for j in (gn + 1)..p.TwrNodes {
            let fj = -(z2 * g + LinAccET[j]) * p.MassT[j];
            f += fj * p.DHNodes[j];
            m += (r.tower[j].rZT - r0).cross(&fj) * p.DHNodes[j];
        }
        let fg = -(z2 * g + LinAccET[gn]) * p.MassT[gn];
        f += fg * (0.5 * p.DHNodes[gn]);
        f *= 0.001;
        m += (a2 * (0.25 * p.DHNodes[gn])).cross(&fg) * (0.5 * p.DHNodes[gn]);
        m *= 0.001;
        out[g::TwHtFLxt[gi]] = f.dot(&cs.t1[gn]);
        out[g::TwHtFLyt[gi]] = -f.dot(&cs.t3[gn]);
        out[g::TwHtFLzt[gi]] = f.dot(&cs.t2[gn]);
        out[g::TwHtMLxt[gi]] = m.dot(&cs.t1[gn]);
        out[g::TwHtMLyt[gi]] = -m.dot(&cs.t3[gn]);
        out[g::TwHtMLzt[gi]] = m.dot(&cs.t2[gn]);
    }
    // Platform loads (PtfmFxt ...) stay zero: no platform loading without PtfmModel 2/3.
    let _ = (z1, z3);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::structure::eom::{Inputs, OtherStates};

    #[test]
    fn slots_follow_fast_allouts_indices() {
        let outs = AllOuts::new();
        let mut outs = outs;
        assert_eq!(outs.values.len(), Channel::COUNT);
        outs[Ch::RootMyc1] = 7.0;
        assert_eq!(outs.values[Channel::RootMyc1.index()], 7.0);
        assert_eq!(outs.get("RootMOoP1"), Some(7.0), "read back by an alias");
    }

    fn loaded_turbine(nb: usize) -> StructParams {
        let mut p = StructParams::blank(nb, 5, 6);
        p.RefTwrHt = 30.0;
        p.HubRad = 1.0;
        p.BldFlexL = 10.0;
        p.OverHang = -2.0;
        p.NacMass = 2000.0;
        p.HubMass = 500.0;
        p.YawBrMass = 100.0;
        p.GBRatio = 30.0;
        for j in 0..6 {
            p.HNodes[j] = 2.5 + 5.0 * j as f64;
            p.DHNodes[j] = 5.0;
            p.MassT[j] = 200.0;
        }
        for j in 0..5 {
            p.RNodes[j] = 1.0 + 2.0 * j as f64;
            p.DRNodes[j] = 2.0;
        }
        for b in p.blades.iter_mut() {
            b.TipMass = 3.0;
            for j in 0..5 {
                b.MassB[j] = 20.0;
            }
        }
        p
    }

    #[test]
    fn every_channel_written_exists_and_weight_reaches_the_tower_base() {
        for nb in [2, 3] {
            let p = loaded_turbine(nb);
            p.validate().unwrap();
            let mut r = RtHS::new(&p);
            let dofs = Dofs::default();
            let q = [0.0; MAXDOF];
            let mut qd = [0.0; MAXDOF];
            qd[DOF_GeAz] = 2.0;
            let (x, u) = (ContStates::new(&q, &qd), Inputs::new(&p, StructInputs::default()));
            crate::structure::eval(0.0, &p, &dofs, &x, &u, &OtherStates::default(), &mut r).unwrap();
            let op = OutputParams {
                TwrFlexL: 30.0,
                AvgNrmTpRd: 11.0,
                ProjArea: std::f64::consts::PI * 121.0,
                TipRad: 11.0,
                BldGagNd: (0..5).collect(),
                TwrGagNd: (0..6).collect(),
                ..Default::default()
            };
            let oi = OutputInputs { HHWndVec: Some([8.0, 0.0, 0.0]), ..Default::default() };
            let mut out = AllOuts::new();
            // Debug builds assert that every name set is a FAST channel.
            calc_outs(&mut out, 1.0, &p, &op, &r, &x, &u.cmd, &oi);
            let m_total = p.NacMass + p.HubMass + p.YawBrMass + 6.0 * 1000.0 + nb as f64 * (3.0 + 5.0 * 40.0);
            let fz = out.get("TwrBsFzt").unwrap();
            assert!((fz + m_total * p.Gravity / 1000.0).abs() < 1e-9, "{fz} vs {}", -m_total * p.Gravity / 1000.0);
            assert!((out.get("LSSTipVxa").unwrap() - 2.0 * RPS2RPM).abs() < 1e-12);
            assert!((out.get("HSShftV").unwrap() - 60.0 * RPS2RPM).abs() < 1e-9);
            // The centrifugal root force of a spinning blade points outward along i3.
            let fc: f64 = 2.0f64 * 2.0 * (3.0 * 11.0 + (0..5).map(|j| 40.0 * (2.0 + 2.0 * j as f64)).sum::<f64>()) / 1000.0;
            let fzc = out.get("RootFzc1").unwrap();
            let grav = (3.0 + 200.0) * p.Gravity / 1000.0;
            assert!((fzc - fc).abs() <= grav + 1e-9, "RootFzc1 {fzc} vs centrifugal {fc}");
        }
    }
}
