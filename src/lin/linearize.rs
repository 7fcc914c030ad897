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
    CollPitch,
    Pitch(usize),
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

    // Operating values of the control inputs.
    let base = eom.inputs();
    let YawPosop = if YawDOF { base.YawNeut } else { op.q[0][DOF_Yaw] };
    let YawRateop = if YawDOF { base.YawRateNeut } else { op.qd[0][DOF_Yaw] };
    let BlPitchop = base.BlPitch;
    let mut inputs: Vec<(Input, Column)> = Vec::new();
    for &c in &lin.CntrlInpt {
        let (kind, desc, v) = match c {
            1 => (Input::YawPos, " = nacelle yaw angle                 (rad) ", YawPosop),
            2 => (Input::YawRate, " = nacelle yaw rate                (rad/s) ", YawRateop),
            4 => (Input::CollPitch, " = rotor collective blade pitch      (rad) ", BlPitchop[0]),
            5 => (Input::Pitch(0), " = individual pitch of blade 1       (rad) ", BlPitchop[0]),
            6 => (Input::Pitch(1), " = individual pitch of blade 2       (rad) ", BlPitchop[1]),
            7 => (Input::Pitch(2), " = individual pitch of blade 3       (rad) ", BlPitchop[2]),
            _ => return Err(crate::Error::Unsupported(format!("CntrlInpt {c} is not supported in linearization"))),
        };
        inputs.push((kind, Column { code: c, desc: desc.to_string(), op: v }));
    }
    let ni = inputs.len();
    eom.set_aero_linearize(true);

    let mut azimuths = Vec::with_capacity(op.q.len());
    for l in 0..op.q.len() {
        let (qop, qdop) = (op.q[l], op.qd[l]);
        let mut A = DMatrix::zeros(2 * n, 2 * n);
        let mut B = DMatrix::zeros(2 * n, ni);
        let mut C = DMatrix::zeros(nout, 2 * n);
        let mut D = DMatrix::zeros(nout, ni);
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
        // Control inputs.
        for (c, (kind, _)) in inputs.iter().enumerate() {
            let (mut qp, mut qm, mut qdp, mut qdm, mut up, mut um) = (qop, qop, qdop, qdop, base, base);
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

        let (M2, Cd, K, F) = if lin.MdlOrder == 2 {
            let a21 = A.view((n, 0), (n, n)).clone_owned();
            let a22 = A.view((n, n), (n, n)).clone_owned();
            let b2 = B.view((n, 0), (n, ni)).clone_owned();
            (Some(M.clone()), Some(-(&M * a22)), Some(-(&M * a21)), Some(&M * b2))
        } else {
            (None, None, None, None)
        };
        let az = (qop[DOF_GeAz] + qop[DOF_DrTr]) * (1.0 / D2R) + turbine.conf.AzimB1Up + 90.0;
        azimuths.push(AzimuthModel {
            azimuth_deg: az - 360.0 * (az / 360.0).trunc(),
            q: ps.iter().map(|&i| qop[i]).collect(),
            qd: ps.iter().map(|&i| qdop[i]).collect(),
            qd2: ps.iter().map(|&i| op.qd2[l][i]).collect(),
            A,
            B,
            Bd: DMatrix::zeros(2 * n, 0),
            yop,
            C,
            D,
            Dd: DMatrix::zeros(nout, 0),
            Fd: M2.as_ref().map(|_| DMatrix::zeros(n, 0)),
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
        disturbances: Vec::new(),
        outputs: channels.iter().map(|c| (c.name.clone(), c.units.clone())).collect(),
        azimuths,
        AzimB1Up: turbine.conf.AzimB1Up,
        NumBl: p.NumBl,
    })
}
