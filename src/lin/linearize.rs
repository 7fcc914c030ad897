//! FAST_Lin.f90's Linearize: central differences of the equations of motion about the
//! operating point at each azimuth step, with FAST's perturbation sizes, for the DOF
//! velocities and displacements, the control inputs and the output measurements; then the
//! second-order matrices from the mass matrix (MdlOrder 2).

#![allow(non_snake_case)]

use nalgebra::DMatrix;

use super::eom::Eom;
use super::steady::norm_weights;
use super::{fast_dof_order, AzimuthModel, Column, LinModel, OperatingPoint};
use crate::channels::{Channel, OutParam};
use crate::input::linear::LinearFile;
use crate::structure::params::*;
use crate::structure::rths::StructInputs;

const D2R: f64 = std::f64::consts::PI / 180.0;

/// FAST's DOF perturbations DelQ (also DelQD): 2 deg for rigid-body DOFs; for the tower and
/// blade modes 0.2 deg over the tip slope of the mode (the reciprocal of CalcSteady's norm
/// weight), for the platform translations 0.2 deg over 0.01. CurveFAST's torsion coordinate is
/// a tip twist (rad): 0.2 deg.
pub fn dof_perturbations(eom: &Eom) -> [f64; MAXDOF] {
    let w = norm_weights(eom);
    let p = eom.params();
    let di = p.dof_index();
    let mut d = [2.0 * D2R; MAXDOF];
    let mut flexible = vec![DOF_TFA1, DOF_TSS1, DOF_TFA2, DOF_TSS2, DOF_Sg, DOF_Sw, DOF_Hv];
    for k in 0..p.NumBl {
        flexible.extend([di.DOF_BF[k][0], di.DOF_BF[k][1], di.DOF_BE[k]]);
        d[di.DOF_BT[k]] = 0.2 * D2R;
    }
    for i in flexible {
        d[i] = 0.2 * D2R / w[i];
    }
    d
}

/// A control input and how it is perturbed.
#[derive(Debug, Clone, Copy)]
enum Input {
    YawPos,
    YawRate,
    GenTrq,
    CollPitch,
    Pitch(usize),
}

/// FAST's wind-disturbance perturbations (DelV, DelDELTA, DelVZ, DelHSHR, DelVSHR, DelVLINSHR,
/// DelVGUST) in the order of `LinPerturbations`, and the descriptions Linearize writes.
const DISTURBANCES: [(f64, &str); 7] = [
    (0.1, " = horizontal hub-height wind speed  (m/s) "),
    (2.0 * D2R, " = horizontal wind direction         (rad) "),
    (0.1, " = vertical wind speed               (m/s) "),
    (0.01, " = horizontal shear parameter          (-) "),
    (0.01, " = vertical power law shear exponent   (-) "),
    (0.01, " = linear vertical shear parameter     (-) "),
    (0.1, " = horizontal hub-height wind gust   (m/s) "),
];

/// Linearize's generator-torque perturbation DelGenTq (N·m, HSS side): 1/100 of the rule of
/// thumb "rated rotor torque = 15 R^3" cast to the generator side. CalcSteady's TrimCase 2 gain
/// KGenTrq is ten times this.
pub fn gen_torque_perturbation(AvgNrmTpRd: f64, GBRatio: f64) -> f64 {
    0.15 * AvgNrmTpRd.powi(3) / GBRatio
}

/// The azimuth channels whose MOD FAST skips while linearizing (IgnoreMOD): their central
/// differences are taken on the unwrapped angle.
fn is_azimuth(c: &OutParam) -> bool {
    matches!(c.channel, Channel::LSSTipPxa | Channel::LSSGagPxa | Channel::CThrstAzm)
}

/// Central difference of two output rows, the azimuth channels unwrapped.
fn diff_outputs(plus: &[f64], minus: &[f64], channels: &[OutParam], del: f64) -> Vec<f64> {
    plus.iter()
        .zip(minus)
        .zip(channels)
        .map(|((a, b), c)| {
            let mut d = a - b;
            if is_azimuth(c) {
                d -= 360.0 * (d / 360.0).round();
            }
            d / (2.0 * del)
        })
        .collect()
}

/// One operating point of one azimuth step, for the perturbations that are not of q, qd or the
/// structural inputs.
struct Point<'a> {
    time: f64,
    q: &'a [f64; MAXDOF],
    qd: &'a [f64; MAXDOF],
    u: &'a StructInputs,
    ps: &'a [usize],
    channels: &'a [OutParam],
}

impl Point<'_> {
    /// `CALL RtHS` (twice) and CalcOuts at the operating point: the active DOFs' accelerations and the outputs.
    fn eval(&self, eom: &mut Eom) -> crate::Result<(Vec<f64>, Vec<f64>)> {
        let a = eom.accelerations(self.time, self.q, self.qd, self.u)?;
        Ok((self.ps.iter().map(|&i| a[i]).collect(), eom.outputs(self.time, self.q, self.qd, self.channels)))
    }

    /// Central differences of the accelerations and outputs between the evaluations after
    /// `set(eom, +1)` and `set(eom, -1)`, perturbation `del`.
    fn central(&self, eom: &mut Eom, del: f64, mut set: impl FnMut(&mut Eom, f64) -> crate::Result<()>) -> crate::Result<(Vec<f64>, Vec<f64>)> {
        set(eom, 1.0)?;
        let (ap, yp) = self.eval(eom)?;
        set(eom, -1.0)?;
        let (am, ym) = self.eval(eom)?;
        let da = ap.iter().zip(&am).map(|(a, b)| (a - b) / (2.0 * del)).collect();
        Ok((da, diff_outputs(&yp, &ym, self.channels, del)))
    }

    /// Linearize's generator-torque column: DelGenTrq = +-DelGenTq, which the torque models
    /// add; under TrimCase 2 (FAST's VSContrl = 9999) the trimmed torque itself is perturbed.
    fn torque_column(&self, eom: &mut Eom, DelGenTq: f64, GenTrqop: f64, trimmed: bool) -> crate::Result<(Vec<f64>, Vec<f64>)> {
        let r = self.central(eom, DelGenTq, |eom, s| {
            eom.set_gen_torque_perturbation(s * DelGenTq);
            if trimmed {
                eom.set_trimmed_gen_torque(Some(GenTrqop + s * DelGenTq));
            }
            Ok(())
        });
        eom.set_gen_torque_perturbation(0.0);
        if trimmed {
            eom.set_trimmed_gen_torque(Some(GenTrqop));
        }
        r
    }

    /// Linearize's column of wind disturbance `k` (0-based: V, Delta, VZ, HShr, VShr, VLinShr,
    /// VGust): the hub-height wind parameter perturbed by +-its FAST size, then reset to zero.
    fn disturbance_column(&self, eom: &mut Eom, k: usize) -> crate::Result<(Vec<f64>, Vec<f64>)> {
        let del = DISTURBANCES[k].0;
        let r = self.central(eom, del, |eom, s| {
            let mut dels = [0.0; 7];
            dels[k] = s * del;
            eom.set_wind_perturbation(dels)
        })?;
        eom.set_wind_perturbation([0.0; 7])?;
        Ok(r)
    }
}

type Matrices2 = (Option<DMatrix<f64>>, Option<DMatrix<f64>>, Option<DMatrix<f64>>, Option<DMatrix<f64>>, Option<DMatrix<f64>>);

/// Linearize's 2nd-order model: mass M, damping -M A22, stiffness -M A21, input M B2 and
/// disturbance M Bd2 (the lower halves of the first-order matrices).
fn second_order(M: &DMatrix<f64>, A: &DMatrix<f64>, B: &DMatrix<f64>, Bd: &DMatrix<f64>) -> Matrices2 {
    let n = M.nrows();
    let a21 = A.view((n, 0), (n, n)).clone_owned();
    let a22 = A.view((n, n), (n, n)).clone_owned();
    let b2 = B.view((n, 0), (n, B.ncols())).clone_owned();
    let bd2 = Bd.view((n, 0), (n, Bd.ncols())).clone_owned();
    (Some(M.clone()), Some(-(M * a22)), Some(-(M * a21)), Some(M * b2), Some(M * bd2))
}

/// Linearize's "Order of Control Inputs": each CntrlInpt with its description and operating
/// value (`ops`: yaw angle, yaw rate, generator torque; then the pitch angles).
fn input_columns(lin: &LinearFile, ops: [f64; 3], BlPitchop: &[f64]) -> crate::Result<Vec<(Input, Column)>> {
    let mut inputs = Vec::new();
    for &c in &lin.CntrlInpt {
        let (kind, desc, v) = match c {
            1 => (Input::YawPos, " = nacelle yaw angle                 (rad) ", ops[0]),
            2 => (Input::YawRate, " = nacelle yaw rate                (rad/s) ", ops[1]),
            3 => (Input::GenTrq, " = electrical generator torque       (N\u{b7}m) ", ops[2]),
            4 => (Input::CollPitch, " = rotor collective blade pitch      (rad) ", BlPitchop[0]),
            5 => (Input::Pitch(0), " = individual pitch of blade 1       (rad) ", BlPitchop[0]),
            6 => (Input::Pitch(1), " = individual pitch of blade 2       (rad) ", BlPitchop[1]),
            7 => (Input::Pitch(2), " = individual pitch of blade 3       (rad) ", BlPitchop[2]),
            _ => return Err(crate::Error::Unsupported(format!("CntrlInpt {c} is not supported in linearization"))),
        };
        inputs.push((kind, Column { code: c, desc: desc.to_string(), op: v }));
    }
    Ok(inputs)
}

/// Linearize's "Order of Input Wind Disturbances": each Disturbnc (its 0-based index into
/// [`DISTURBANCES`]) with its description; FAST names no operating value (NaN here).
fn disturbance_columns(lin: &LinearFile) -> crate::Result<Vec<(usize, Column)>> {
    lin.Disturbnc
        .iter()
        .map(|&d| {
            let k = usize::try_from(d - 1).ok().filter(|&k| k < 7).ok_or_else(|| crate::Error::Unsupported(format!("Disturbnc {d} is not a wind disturbance (1 to 7)")))?;
            Ok((k, Column { code: d, desc: DISTURBANCES[k].1.to_string(), op: f64::NAN }))
        })
        .collect()
}

/// FAST's Linearize.
pub fn linearize(eom: &mut Eom, lin: &LinearFile, op: &OperatingPoint) -> crate::Result<LinModel> {
    let p = eom.params().clone();
    let di = p.dof_index();
    let flags = eom.dofs().DOF_Flag;
    let ps = fast_dof_order(&di, p.NumBl, &flags);
    let n = ps.len();
    let channels: Vec<OutParam> = eom.run().channels.clone();
    let nout = channels.len();
    let turbine = eom.run().turbine.clone();
    let desc = turbine.dofs.DOF_Desc.clone();
    let YawDOF = flags[DOF_Yaw];
    let time = op.time;
    let DelQ = dof_perturbations(eom);
    let DelQD = DelQ;
    let DelYawPos = 2.0 * D2R;
    let DelYawRate = 2.0 * D2R;
    let DelBlPtch = 0.2 * D2R;
    let DelGenTq = gen_torque_perturbation(turbine.conf.AvgNrmTpRd, turbine.drivetrain.GBRatio);

    // Operating values of the control inputs.
    let base = eom.inputs();
    let YawPosop = if YawDOF { base.YawNeut } else { op.q[0][DOF_Yaw] };
    let YawRateop = if YawDOF { base.YawRateNeut } else { op.qd[0][DOF_Yaw] };
    let BlPitchop = base.BlPitch;
    let GenTrqop = eom.gen_torque();
    // With TrimCase 2 the trimmed torque is perturbed itself (FAST's VSContrl = 9999 ignores DelGenTrq).
    let trimmed = eom.trimmed_gen_torque().is_some();
    let inputs = input_columns(lin, [YawPosop, YawRateop, GenTrqop], &BlPitchop)?;
    let ni = inputs.len();
    let disturbances = disturbance_columns(lin)?;
    let nd = disturbances.len();
    eom.set_aero_linearize(true);

    let mut azimuths = Vec::with_capacity(op.q.len());
    for l in 0..op.q.len() {
        let (qop, qdop) = (op.q[l], op.qd[l]);
        let mut A = DMatrix::zeros(2 * n, 2 * n);
        let mut B = DMatrix::zeros(2 * n, ni);
        let mut C = DMatrix::zeros(nout, 2 * n);
        let mut D = DMatrix::zeros(nout, ni);
        let (mut Bd, mut Dd) = (DMatrix::zeros(2 * n, nd), DMatrix::zeros(nout, nd));
        for i in 0..n {
            A[(i, i + n)] = 1.0;
        }
        // The operating point: mass matrix and outputs.
        eom.accelerations(time, &qop, &qdop, &base)?;
        let yop = eom.outputs(time, &qop, &qdop, &channels);
        let M = DMatrix::from_fn(n, n, |i, j| eom.mass(ps[i], ps[j]));

        let central = |eom: &mut Eom, qp: [f64; MAXDOF], qdp: [f64; MAXDOF], qm: [f64; MAXDOF], qdm: [f64; MAXDOF], up: StructInputs, um: StructInputs, del: f64| -> crate::Result<(Vec<f64>, Vec<f64>)> {
            let ap = eom.accelerations(time, &qp, &qdp, &up)?;
            let yp = eom.outputs(time, &qp, &qdp, &channels);
            let am = eom.accelerations(time, &qm, &qdm, &um)?;
            let ym = eom.outputs(time, &qm, &qdm, &channels);
            let da = ps.iter().map(|&i| (ap[i] - am[i]) / (2.0 * del)).collect();
            Ok((da, diff_outputs(&yp, &ym, &channels, del)))
        };

        // Velocities, then displacements (FAST's order: the induction state carries over).
        for (c, &j) in ps.iter().enumerate() {
            let (mut qdp, mut qdm) = (qdop, qdop);
            qdp[j] += DelQD[j];
            qdm[j] -= DelQD[j];
            let (da, dy) = central(eom, qop, qdp, qop, qdm, base, base, DelQD[j])?;
            for i in 0..n {
                A[(i + n, c + n)] = da[i];
            }
            for i in 0..nout {
                C[(i, c + n)] = dy[i];
            }
        }
        for (c, &j) in ps.iter().enumerate() {
            let (mut qp, mut qm) = (qop, qop);
            qp[j] += DelQ[j];
            qm[j] -= DelQ[j];
            let (da, dy) = central(eom, qp, qdop, qm, qdop, base, base, DelQ[j])?;
            for i in 0..n {
                A[(i + n, c)] = da[i];
            }
            for i in 0..nout {
                C[(i, c)] = dy[i];
            }
        }
        // Control inputs in FAST's order (yaw angle, yaw rate, torque, collective, individual
        // pitch: the codes' order; the induction state carries over between evaluations).
        let mut order: Vec<usize> = (0..ni).collect();
        order.sort_by_key(|&c| inputs[c].1.code);
        for &c in &order {
            let kind = &inputs[c].0;
            let (mut qp, mut qm, mut qdp, mut qdm, mut up, mut um) = (qop, qop, qdop, qdop, base, base);
            if let Input::GenTrq = kind {
                let at = Point { time, q: &qop, qd: &qdop, u: &base, ps: &ps, channels: &channels };
                let (db, dy) = at.torque_column(eom, DelGenTq, GenTrqop, trimmed)?;
                for i in 0..n {
                    B[(i + n, c)] = db[i];
                }
                for i in 0..nout {
                    D[(i, c)] = dy[i];
                }
                continue;
            }
            let del = match *kind {
                Input::YawPos if YawDOF => {
                    up.YawNeut = YawPosop + DelYawPos;
                    um.YawNeut = YawPosop - DelYawPos;
                    DelYawPos
                }
                Input::YawPos => {
                    qp[DOF_Yaw] = YawPosop + DelYawPos;
                    qm[DOF_Yaw] = YawPosop - DelYawPos;
                    DelYawPos
                }
                Input::YawRate if YawDOF => {
                    up.YawRateNeut = YawRateop + DelYawRate;
                    um.YawRateNeut = YawRateop - DelYawRate;
                    DelYawRate
                }
                Input::YawRate => {
                    qdp[DOF_Yaw] = YawRateop + DelYawRate;
                    qdm[DOF_Yaw] = YawRateop - DelYawRate;
                    DelYawRate
                }
                Input::CollPitch => {
                    for k in 0..p.NumBl {
                        up.BlPitch[k] = BlPitchop[k] + DelBlPtch;
                        um.BlPitch[k] = BlPitchop[k] - DelBlPtch;
                    }
                    DelBlPtch
                }
                Input::Pitch(k) => {
                    up.BlPitch[k] = BlPitchop[k] + DelBlPtch;
                    um.BlPitch[k] = BlPitchop[k] - DelBlPtch;
                    DelBlPtch
                }
                Input::GenTrq => unreachable!("handled above"),
            };
            let (da, dy) = central(eom, qp, qdp, qm, qdm, up, um, del)?;
            for i in 0..n {
                B[(i + n, c)] = da[i];
            }
            for i in 0..nout {
                D[(i, c)] = dy[i];
            }
        }
        eom.set_inputs(base);
        // Wind disturbances: the hub-height wind's parameters perturbed in AeroDyn's wind.
        let mut order: Vec<usize> = (0..nd).collect();
        order.sort_by_key(|&c| disturbances[c].0);
        for &c in &order {
            let at = Point { time, q: &qop, qd: &qdop, u: &base, ps: &ps, channels: &channels };
            let (db, dy) = at.disturbance_column(eom, disturbances[c].0)?;
            for i in 0..n {
                Bd[(i + n, c)] = db[i];
            }
            for i in 0..nout {
                Dd[(i, c)] = dy[i];
            }
        }
        let (M2, Cd, K, F, Fd) = if lin.MdlOrder == 2 { second_order(&M, &A, &B, &Bd) } else { (None, None, None, None, None) };
        let az = (qop[DOF_GeAz] + qop[DOF_DrTr]) * (1.0 / D2R) + turbine.conf.AzimB1Up + 90.0;
        azimuths.push(AzimuthModel {
            azimuth_deg: az - 360.0 * (az / 360.0).trunc(),
            q: ps.iter().map(|&i| qop[i]).collect(),
            qd: ps.iter().map(|&i| qdop[i]).collect(),
            qd2: ps.iter().map(|&i| op.qd2[l][i]).collect(),
            A,
            B,
            Bd,
            yop,
            C,
            D,
            Dd,
            Fd,
            M: M2,
            Cdamp: Cd,
            K,
            F,
        });
    }
    eom.set_aero_linearize(false);
    let fst = &eom.run().deck.primary;
    Ok(LinModel {
        title: fst.FTitle.clone(),
        kind: op.kind,
        rot_speed: fst.RotSpeed,
        iterations: op.iterations,
        disp_norm: op.disp_norm,
        vel_norm: op.vel_norm,
        mdl_order: lin.MdlOrder,
        states: ps.iter().map(|&i| desc[i].clone()).collect(),
        ps,
        inputs: inputs.into_iter().map(|(_, c)| c).collect(),
        disturbances: disturbances.into_iter().map(|(_, c)| c).collect(),
        outputs: channels.iter().map(|c| (c.name.clone(), c.units.clone())).collect(),
        azimuths,
        AzimB1Up: turbine.conf.AzimB1Up,
        NumBl: p.NumBl,
    })
}
