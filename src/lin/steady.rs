//! The operating point of a linearization: FAST_Prog's initial-condition operating point
//! (CalcStdy = False) and FAST_Lin.f90's CalcSteady (CalcStdy = True).

#![allow(non_snake_case)]

use std::f64::consts::TAU;

use super::eom::Eom;
use super::{OperatingPoint, SteadyKind};
use crate::input::linear::LinearFile;
use crate::model::BladeMode;
use crate::model::modes::SHP;
use crate::structure::params::*;

/// FAST_Prog with CalcStdy = False: every azimuth step takes the initial conditions, the
/// generator azimuth advanced by 2 pi / NAzimStep per step; accelerations zero (FAST's QD2
/// before the first step).
pub fn initial_conditions(eom: &Eom, n_azim: usize) -> OperatingPoint {
    let (q0, qd0, _) = eom.state();
    let mut op = OperatingPoint { kind: SteadyKind::InitialConditions, q: Vec::new(), qd: Vec::new(), qd2: Vec::new(), iterations: 0, disp_norm: 0.0, vel_norm: 0.0, time: 0.0 };
    for l in 0..n_azim {
        let mut q = q0;
        q[DOF_GeAz] = q0[DOF_GeAz] + (TAU / n_azim as f64) * l as f64;
        if q[DOF_GeAz] >= TAU {
            q[DOF_GeAz] -= TAU;
        }
        op.q.push(q);
        op.qd.push(qd0);
        op.qd2.push([0.0; MAXDOF]);
    }
    op
}

/// The weight of each DOF in CalcSteady's 2-norms (QWeight, also QDWeight): the tip slope of
/// the tower and blade modes, 0.01 for the platform translations (a 100 m reference depth),
/// 1 otherwise. CurveFAST's torsion coordinate is a tip twist already: weight 1.
pub fn norm_weights(eom: &Eom) -> [f64; MAXDOF] {
    let t = &eom.run().turbine;
    let p = eom.params();
    let di = p.dof_index();
    let mut w = [1.0; MAXDOF];
    let twr = |c| SHP(1.0, t.tower.TwrFlexL, c, 1);
    w[DOF_TFA1] = twr(&t.modes.TwFAM1Sh);
    w[DOF_TSS1] = twr(&t.modes.TwSSM1Sh);
    w[DOF_TFA2] = twr(&t.modes.TwFAM2Sh);
    w[DOF_TSS2] = twr(&t.modes.TwSSM2Sh);
    let sh = &t.modes.BladeShapes;
    for k in 0..p.NumBl {
        w[di.DOF_BF[k][0]] = sh.slope(k, BladeMode::Flap1, 1.0);
        w[di.DOF_BF[k][1]] = sh.slope(k, BladeMode::Flap2, 1.0);
        w[di.DOF_BE[k]] = sh.slope(k, BladeMode::Edge1, 1.0);
    }
    w[DOF_Sg] = 0.01;
    w[DOF_Sw] = 0.01;
    w[DOF_Hv] = 0.01;
    w
}

/// Fortran's SIGN(a, b): |a| with the sign of b (+ for b = 0).
fn sign(a: f64, b: f64) -> f64 {
    if b >= 0.0 {
        a.abs()
    } else {
        -a.abs()
    }
}

/// FAST's CalcSteady: marches one rotor period at a time (one second for a parked rotor) until
/// the weighted 2-norms of the change of the displacements and velocities over the period are
/// within DispTol and VelTol, trimming nacelle yaw (TrimCase 1), generator torque (TrimCase 2,
/// the torque models overridden from zero torque on) or collective pitch (TrimCase 3) on the
/// relative speed error when GenDOF; then steps on to the NAzimStep equally spaced
/// azimuths and interpolates the states there. Fails when the next period would pass TMax or
/// the wind is not steady.
pub fn calc_steady(eom: &mut Eom, lin: &LinearFile) -> crate::Result<OperatingPoint> {
    let fst = eom.run().deck.primary.clone();
    let t = eom.run().turbine.clone();
    let p = eom.params().clone();
    let GenDOF = eom.dofs().DOF_Flag[DOF_GeAz];
    let YawDOF = eom.dofs().DOF_Flag[DOF_Yaw];
    let RotSpeed = fst.RotSpeed;
    let DT = fst.DT;
    let (DispTol, VelTol) = (lin.DispTol.unwrap_or(0.0), lin.VelTol.unwrap_or(0.0));
    let trim = if GenDOF { lin.TrimCase } else { None };
    let kind = match trim {
        Some(c) => SteadyKind::Trim(c),
        None if RotSpeed == 0.0 => SteadyKind::StaticEquilibrium,
        None => SteadyKind::ConstantSpeed,
    };
    let NStep = if RotSpeed == 0.0 { (1.0 / DT).ceil() as u64 } else { (TAU / RotSpeed / DT).round() as u64 };
    // Gains of the trims (KDamp, FAST's artificial damping, is zero and not applied). KGenTrq is
    // 1/10 of the rule of thumb "rated rotor torque = 15 R^3" cast to the generator side.
    let KYawPos = 0.1;
    let KGenTrq = 10.0 * super::linearize::gen_torque_perturbation(t.conf.AvgNrmTpRd, t.drivetrain.GBRatio);
    let KBlPitch = 0.1;
    if trim == Some(2) {
        // FAST's VSContrl = 9999: the torque models give way to the trimmed torque, from zero.
        eom.set_trimmed_gen_torque(Some(0.0));
    }
    let weight = norm_weights(eom);
    let ndof = p.dof_index().NDOF;
    let hub_wind = |eom: &mut Eom, time: f64| eom.hub_wind(time);

    log::info!(
        "Beginning iteration to find a steady state solution of type: {}",
        match kind {
            SteadyKind::StaticEquilibrium => "Static equilibrium (RotSpeed = 0.0)".to_string(),
            SteadyKind::ConstantSpeed => "Constant speed (GenDOF = False)".to_string(),
            SteadyKind::Trim(1) => "Trimmed nacelle yaw (TrimCase = 1)".to_string(),
            SteadyKind::Trim(2) => "Trimmed generator torque (TrimCase = 2)".to_string(),
            SteadyKind::Trim(c) => format!("Trimmed collective blade pitch (TrimCase = {c})"),
            SteadyKind::InitialConditions => unreachable!(),
        }
    );
    log::info!("              Avg Rotor    Nacelle  Generator      Blade   Dsplcmnt   Velocity");
    log::info!(" Iter    Time     Speed Yaw Demand     Torque      Pitch     2-norm     2-norm");
    log::info!(" Nmbr   (sec)     (rpm)      (deg)     (kN-m)      (deg)      (rad)    (rad/s)");
    log::info!(" -----------------------------------------------------------------------------");
    let mut wind = hub_wind(eom, eom.time());
    let mut iteration = 0usize;
    let (mut qn, mut qdn) = (f64::NAN, f64::NAN);
    loop {
        iteration += 1;
        let (qs, qds, _) = eom.state();
        let step = eom.step_count();
        if (step + 2 * NStep) as f64 * DT > fst.TMax {
            return Err(crate::Error::Sim(crate::error::SimError {
                time: eom.time(),
                dof: "CalcSteady".into(),
                reason: format!(
                    "the solution does not appear to converge after TMax = {} s (iteration {iteration}: displacement 2-norm {:.3e} > DispTol {DispTol:e} or velocity 2-norm {:.3e} > VelTol {VelTol:e}); \
                     try increasing the total run time TMax ({}:{}), increasing system damping, or increasing DispTol and/or VelTol ({}); the linearized system matrices were not formed",
                    fst.TMax,
                    qn,
                    qdn,
                    fst.path.display(),
                    fst.line_of("TMax").unwrap_or(0),
                    lin.path.display()
                ),
            }));
        }
        let mut avg = 0.0;
        for _ in 0..NStep {
            let time = eom.step()?;
            let w = hub_wind(eom, time);
            if w != wind {
                return Err(crate::Error::Unsupported(format!(
                    "time varying winds discovered at t = {time:.4} s: a steady state solution can't be found using time varying winds; use a steady hub-height wind input instead"
                )));
            }
            wind = w;
            let (_, qd, _) = eom.state();
            avg += (qd[DOF_GeAz] + qd[DOF_DrTr]) / NStep as f64;
        }
        (qn, qdn) = last_norm(eom, &qs, &qds, &weight, ndof);
        let (q, _, _) = eom.state();
        let inputs = eom.inputs();
        let yaw = if YawDOF { inputs.YawNeut } else { q[DOF_Yaw] };
        log::info!(
            " {iteration:>4} {:>7.2} {:>9.5} {:>10.5} {:>10.5} {:>10.5} {:>10.7} {:>10.7}",
            eom.time(),
            avg * 30.0 / std::f64::consts::PI,
            yaw.to_degrees(),
            0.001 * eom.gen_torque(),
            inputs.BlPitch[0].to_degrees(),
            qn,
            qdn
        );
        if qn <= DispTol && qdn <= VelTol {
            break;
        }
        if let Some(case) = trim {
            let err = (avg - RotSpeed) / RotSpeed;
            let mut inputs = eom.inputs();
            match case {
                1 if YawDOF => inputs.YawNeut += sign(KYawPos, inputs.YawNeut) * err,
                1 => eom.set_displacement(DOF_Yaw, q[DOF_Yaw] + sign(KYawPos, q[DOF_Yaw]) * err),
                3 => {
                    for k in 0..p.NumBl {
                        inputs.BlPitch[k] += KBlPitch * err;
                    }
                }
                // FAST's GenTrq: the trimmed torque, or 0 while the generator is off line.
                2 => eom.set_trimmed_gen_torque(Some(eom.gen_torque() + KGenTrq * err)),
                _ => unreachable!("the reader takes TrimCase 1, 2 or 3 only"),
            }
            eom.set_inputs(inputs);
        }
    }
    log::info!("Steady state solution found in {iteration} iterations!");
    let mut op = OperatingPoint { kind, q: Vec::new(), qd: Vec::new(), qd2: Vec::new(), iterations: iteration, disp_norm: qn, vel_norm: qdn, time: 0.0 };
    if RotSpeed == 0.0 {
        let (q, qd, qd2) = eom.state();
        op.q.push(q);
        op.qd.push(qd);
        op.qd2.push(qd2);
    } else {
        interpolate_azimuths(eom, lin.NAzimStep, t.init.QAzimInit, &mut op)?;
    }
    op.time = eom.time();
    Ok(op)
}

/// The weighted 2-norms of the change of displacements and velocities since (`qs`, `qds`).
fn last_norm(eom: &Eom, qs: &[f64; MAXDOF], qds: &[f64; MAXDOF], w: &[f64; MAXDOF], ndof: usize) -> (f64, f64) {
    let (q, qd, _) = eom.state();
    let (mut a, mut b) = (0.0, 0.0);
    for i in 0..ndof {
        a += ((q[i] - qs[i]) * w[i]).powi(2);
        b += ((qd[i] - qds[i]) * w[i]).powi(2);
    }
    (a.sqrt(), b.sqrt())
}

/// CalcSteady's last part for a spinning rotor: steps on through one more revolution and
/// interpolates linearly in rotor azimuth between the two steps around each of the NAzimStep
/// azimuths `QAzimInit + 2 pi (L-1)/NAzimStep`. The time loop wraps the generator azimuth into
/// [0, 2 pi); FAST does not here, so the azimuth is unwrapped before the interpolation.
fn interpolate_azimuths(eom: &mut Eom, n: usize, QAzimInit: f64, op: &mut OperatingPoint) -> crate::Result<()> {
    let mut offset = 0.0;
    let unwrap = |mut s: ([f64; MAXDOF], [f64; MAXDOF], [f64; MAXDOF]), off: f64| {
        s.0[DOF_GeAz] += off;
        s
    };
    let azim = |s: &([f64; MAXDOF], [f64; MAXDOF], [f64; MAXDOF])| s.0[DOF_GeAz] + s.0[DOF_DrTr];
    let mut cur = eom.state();
    let mut prev = eom.previous_state();
    if prev.0[DOF_GeAz] > cur.0[DOF_GeAz] + std::f64::consts::PI {
        prev.0[DOF_GeAz] -= TAU;
    }
    let mut rot: Vec<f64> = (0..n)
        .map(|l| {
            let a = QAzimInit + (TAU / n as f64) * l as f64 + TAU;
            if a >= 2.0 * TAU {
                a - TAU
            } else {
                a
            }
        })
        .collect();
    let mut lstart = 0;
    let mut mindif = TAU;
    for l in 0..n {
        let mut d = rot[l] - azim(&cur);
        if d >= TAU {
            rot[l] -= TAU;
            d -= TAU;
        }
        if d < mindif {
            lstart = l;
            mindif = d;
        }
    }
    op.q = vec![[0.0; MAXDOF]; n];
    op.qd = vec![[0.0; MAXDOF]; n];
    op.qd2 = vec![[0.0; MAXDOF]; n];
    let mut l = lstart;
    loop {
        while !(rot[l] >= azim(&prev) && rot[l] < azim(&cur)) {
            let before = eom.state().0[DOF_GeAz];
            let time = eom.step()?;
            let now = eom.state();
            if now.0[DOF_GeAz] < before - std::f64::consts::PI {
                offset += TAU;
            }
            prev = cur;
            cur = unwrap(now, offset);
            if azim(&cur) <= azim(&prev) {
                return Err(crate::Error::Sim(crate::error::SimError {
                    time,
                    dof: "CalcSteady".into(),
                    reason: "the rotor azimuth DOF does not monotonically increase when finding the periodic operating points; \
                             make sure the rotor speed is fast enough and/or the drivetrain is stiff enough that the rotor azimuth does not double back on itself; \
                             the linearized system matrices were not formed"
                        .into(),
                }));
            }
        }
        let fract = (rot[l] - azim(&prev)) / (azim(&cur) - azim(&prev));
        for i in 0..MAXDOF {
            op.q[l][i] = prev.0[i] + fract * (cur.0[i] - prev.0[i]);
            op.qd[l][i] = prev.1[i] + fract * (cur.1[i] - prev.1[i]);
            op.qd2[l][i] = prev.2[i] + fract * (cur.2[i] - prev.2[i]);
        }
        l = (l + 1) % n;
        if l == lstart {
            break;
        }
    }
    for q in op.q.iter_mut() {
        while q[DOF_GeAz] + q[DOF_DrTr] >= TAU {
            q[DOF_GeAz] -= TAU;
        }
    }
    Ok(())
}
