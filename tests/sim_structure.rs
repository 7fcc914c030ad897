//! Structural dynamics checks on simple configurations: free vibration of a tower mode against
//! its analytic frequency, the rigid-rotor inertia, and conservation of energy of a free,
//! undamped teetering rotor with flapping blades on a yawing nacelle.

#![allow(non_snake_case)]

use curvefast::structure::params::*;
use curvefast::counters::Counters;
use curvefast::structure::{eval, ContStates, Inputs, Integrator, NoForcing, OtherStates, RtHS, StructParams};

/// A 2-bladed rotor: point masses along each blade, a hub, a nacelle that yaws.
fn two_blader() -> StructParams {
    let nb = 6;
    let mut p = StructParams::blank(2, nb, 2);
    p.Gravity = 0.0;
    p.HubRad = 0.5;
    p.BldFlexL = 5.0;
    p.OverHang = -1.2;
    p.UndSling = 0.1;
    p.HubMass = 50.0;
    p.Hubg1Iner = 20.0;
    p.Hubg2Iner = 10.0;
    p.HubCM = 0.05;
    p.NacMass = 400.0;
    p.Nacd2Iner = 300.0;
    p.NacCMxn = 0.3;
    p.GenIner = 0.5;
    p.GBRatio = 20.0;
    p.RefTwrHt = 20.0;
    p.CShftTilt = (0.08f64).cos();
    p.SShftTilt = (0.08f64).sin();
    let dr = p.BldFlexL / nb as f64;
    for j in 0..nb {
        p.RNodes[j] = (j as f64 + 0.5) * dr;
        p.DRNodes[j] = dr;
    }
    for b in p.blades.iter_mut() {
        b.CosPreC = (0.05f64).cos();
        b.SinPreC = (0.05f64).sin();
        b.TipMass = 1.0;
        for j in 0..=nb {
            let r = if j == nb { 5.0 } else { (j as f64 + 0.5) * dr };
            let x = r / 5.0;
            // Flap 1: phi = x^2 along j1, slope 2x/L; axial reduction int(phi'^2) = 4 r^3 / (3 L^4).
            b.TwistedSF[j][0][0] = [x * x, 2.0 * x / 5.0, 2.0 / 25.0];
            b.AxRedBld[j][0][0] = 4.0 * r * r * r / (3.0 * 625.0);
            if j < nb {
                b.MassB[j] = 10.0;
            }
        }
        b.KBF = [[2000.0, 0.0], [0.0, 0.0]];
    }
    p
}

fn energy(rths: &RtHS, p: &StructParams, q: &[f64; MAXDOF], qd: &[f64; MAXDOF]) -> f64 {
    let srt = rths.sets.SrtPS.as_slice();
    let mut ke = 0.0;
    for &i in srt {
        for &j in srt {
            ke += 0.5 * qd[i] * rths.AugMat[i][j] * qd[j];
        }
    }
    let di = p.dof_index();
    let mut pe = 0.0;
    for k in 0..p.NumBl {
        let f1 = di.DOF_BF[k][0];
        pe += 0.5 * p.blades[k].KBF[0][0] * q[f1] * q[f1];
    }
    ke + pe
}

#[test]
fn free_teetering_flapping_yawing_rotor_conserves_energy() {
    let p = two_blader();
    p.validate().unwrap();
    let di = p.dof_index();
    let mut dofs = Dofs::default();
    for i in [DOF_GeAz, DOF_Yaw, di.DOF_Teet, di.DOF_BF[0][0], di.DOF_BF[1][0]] {
        dofs.DOF_Flag[i] = true;
    }
    let mut q0 = [0.0; MAXDOF];
    let mut qd0 = [0.0; MAXDOF];
    qd0[DOF_GeAz] = 3.0;
    qd0[DOF_Yaw] = 0.2;
    q0[di.DOF_Teet] = 0.05;
    q0[di.DOF_BF[0][0]] = 0.1;
    q0[di.DOF_BF[1][0]] = -0.05;
    let dt = 0.001;
    let mut integ = Integrator::new(dt, di.NDOF, &q0, &qd0);
    let mut rths = RtHS::new(&p);
    let (mut u, mut other) = (Inputs::new(&p, Default::default()), OtherStates::default());
    let mut f = NoForcing;
    eval(0.0, &p, &dofs, &ContStates::new(&q0, &qd0), &Inputs::new(&p, Default::default()), &OtherStates::default(), &mut rths).unwrap();
    let e0 = energy(&rths, &p, &q0, &qd0);
    assert!(e0 > 0.0);
    let mut t = 0.0;
    let mut max_dev: f64 = 0.0;
    for _ in 0..2000 {
        integ.step(&p, &mut dofs, &mut u, &mut other, &mut rths, &mut f, &mut Counters::off(), t).unwrap();
        t += dt;
        let (q, qd) = (*integ.q(), *integ.qd());
        eval(t, &p, &dofs, &ContStates::new(&q, &qd), &Inputs::new(&p, Default::default()), &OtherStates::default(), &mut rths).unwrap();
        max_dev = max_dev.max((energy(&rths, &p, &q, &qd) - e0).abs() / e0);
    }
    // The motion is far from trivial: the blades flap and the rotor teeters and yaws.
    assert!(integ.q()[DOF_Yaw].abs() > 0.05);
    // FAST's Adams-Bashforth start-up takes the (never computed, zero) accelerations at t = 0
    // as the oldest level, which costs one low-order step: the drift is small, not round-off.
    assert!(max_dev < 2e-6, "relative energy drift {max_dev:e}");
}

#[test]
fn rigid_rotor_generalized_inertia() {
    let p = two_blader();
    let di = p.dof_index();
    let mut dofs = Dofs::default();
    dofs.DOF_Flag[DOF_GeAz] = true;
    let mut rths = RtHS::new(&p);
    let q = [0.0; MAXDOF];
    eval(0.0, &p, &dofs, &ContStates::new(&q, &q), &Inputs::new(&p, Default::default()), &OtherStates::default(), &mut rths).unwrap();
    // Generator inertia through the gearbox, hub inertia about the shaft, blade point masses
    // at their distance from the shaft axis (coned by PreCone).
    let mut expect = p.GenIner * p.GBRatio * p.GBRatio + p.Hubg1Iner;
    let cone = 0.05f64;
    for b in &p.blades {
        for j in 0..p.BldNodes {
            let r = (p.HubRad + p.RNodes[j]) * cone.cos();
            expect += b.MassB[j] * p.DRNodes[j] * r * r;
        }
        let r = (p.HubRad + p.BldFlexL) * cone.cos();
        expect += b.TipMass * r * r;
    }
    let m = rths.AugMat[DOF_GeAz][DOF_GeAz];
    assert!((m - expect).abs() < 1e-9 * expect, "{m} vs {expect}");
    let _ = di;
}

/// Free vibration of the first fore-aft tower mode with a tower-top mass: the worst
/// deviation from `q0 cos(w t)` over ten seconds.
fn tower_free_vibration_error(dt: f64, seed_start: bool) -> f64 {
    let mut p = StructParams::blank(3, 2, 4);
    p.Gravity = 0.0;
    p.RefTwrHt = 30.0;
    p.YawBrMass = 1000.0;
    let top = p.TwrNodes;
    p.TwrFASF[top][0] = [1.0, 0.0, 0.0];
    p.KTFA[0][0] = 4.0e5;
    let mut dofs = Dofs::default();
    dofs.DOF_Flag[DOF_TFA1] = true;
    let mut q0 = [0.0; MAXDOF];
    q0[DOF_TFA1] = 0.2;
    let qd0 = [0.0; MAXDOF];
    let mut integ = Integrator::new(dt, p.dof_index().NDOF, &q0, &qd0);
    let mut rths = RtHS::new(&p);
    let (mut u, mut other) = (Inputs::new(&p, Default::default()), OtherStates::default());
    if seed_start {
        eval(0.0, &p, &dofs, &ContStates::new(&q0, &qd0), &Inputs::new(&p, Default::default()), &OtherStates::default(), &mut rths).unwrap();
        let i = integ.IC[0];
        integ.QD2[i] = rths.y.QD2T;
    }
    let w = (p.KTFA[0][0] / p.YawBrMass).sqrt();
    let steps = (10.0 / dt).round() as usize;
    let mut worst: f64 = 0.0;
    for n in 0..steps {
        let t = n as f64 * dt;
        integ.step(&p, &mut dofs, &mut u, &mut other, &mut rths, &mut NoForcing, &mut Counters::off(), t).unwrap();
        worst = worst.max((integ.q()[DOF_TFA1] - 0.2 * (w * (t + dt)).cos()).abs());
    }
    worst
}

#[test]
fn tower_mode_free_vibration_matches_analytic_frequency() {
    // About 32 periods of 0.31 s.
    let e1 = tower_free_vibration_error(0.005, false);
    let e2 = tower_free_vibration_error(0.0025, false);
    assert!(e1 < 2e-3 * 0.2, "worst deviation {e1:e}");
    // As FAST v7, the first Adams-Bashforth step takes the accelerations at t = 0 as zero
    // (they are never stored), a one-step loss that makes the global error second order.
    assert!((e1 / e2 - 4.0).abs() < 0.5, "error ratio {} ({e1:e} / {e2:e})", e1 / e2);
    // With that level seeded, the predictor-corrector is fourth order.
    let s1 = tower_free_vibration_error(0.005, true);
    let s2 = tower_free_vibration_error(0.0025, true);
    assert!(s1 < e1 && s1 / s2 > 12.0, "seeded error ratio {} ({s1:e} / {s2:e})", s1 / s2);
}

#[test]
fn diverging_run_reports_the_dof() {
    let mut p = StructParams::blank(3, 2, 2);
    p.RefTwrHt = 30.0;
    let mut dofs = Dofs::default();
    // A DOF with zero generalized mass cannot be solved: a clear error, not NaN.
    dofs.DOF_Flag[DOF_TFA1] = true;
    let mut rths = RtHS::new(&p);
    let q = [0.0; MAXDOF];
    let e = eval(1.5, &p, &dofs, &ContStates::new(&q, &q), &Inputs::new(&p, Default::default()), &OtherStates::default(), &mut rths).unwrap_err();
    let msg = e.to_string();
    assert!(msg.contains("DOF_TFA1") && msg.contains("1.5"), "{msg}");
    p.YawBrMass = 1.0;
}
