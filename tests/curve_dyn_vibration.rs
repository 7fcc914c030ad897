//! Test 3 of issue 6: free vibration in vacuum. Gravity 0, no aerodynamics, rotor parked,
//! every DOF off but the four blade modes (F1, F2, E1 and the torsion DOF); one mode is
//! given an initial displacement and the frequency seen in that DOF must match CurveFEM's
//! (the frequencies in the blade file's extension) to 1%, for the straight and the swept
//! WindPACT blade.

mod curve_dyn_support;
use curve_dyn_support::*;

fn check_blade(file: &str) {
    let deck = test13();
    let path = data(file);
    let t = turbine(&deck, Some(&path), |p| {
        vacuum(p);
        p.FlapDOF1 = true;
        p.FlapDOF2 = true;
        p.EdgeDOF = true;
        p.TorsDOF = true;
    })
    .expect("turbine");
    let ext = t.blades.CurveExt[0].clone().expect("CurveFAST blade file");
    let freqs = ext.frequencies();
    let d = &t.dofs;
    let dof = [d.DOF_BF[0][0], d.DOF_BF[0][1], d.DOF_BE[0][0], d.DOF_BT[0][0]];
    let amp = [0.2, 0.05, 0.05, 0.005];
    for m in 0..4 {
        let periods = 8.0;
        let tmax = periods / freqs[m];
        let dt = (1.0 / freqs[m]) / 200.0;
        let mut sim = simulation(&t, dt, tmax, &[(dof[m], amp[m])]);
        let (ts, qs) = history(&mut sim, tmax);
        let x: Vec<f64> = qs.iter().map(|q| q[dof[m]]).collect();
        let f = zero_crossing_frequency(&ts, &x);
        let err = (f - freqs[m]) / freqs[m];
        eprintln!("{file}: mode {} CurveFEM {:.5} Hz, simulated {:.5} Hz ({:+.3}%)", ["F1", "F2", "E1", "T1"][m], freqs[m], f, 100.0 * err);
        assert!(err.abs() < 0.01, "{file} mode {m}: {f} Hz vs CurveFEM {} Hz", freqs[m]);
    }
}

#[test]
fn straight_blade_frequencies_match_curvefem() {
    check_blade("WP_Straight_CurveFAST_Blade.dat");
}

#[test]
fn swept_blade_frequencies_match_curvefem() {
    check_blade("WP_Swept0_CurveFAST_Blade.dat");
}

/// The torsion channels: TwstDefl1 (TipRDzc1) carries the tip twist about the tip's axis
/// (the torsion mode is normalised to 1 rad there), Q_BT1 / QD_BT1 / QD2_BT1 the torsion DOF.
#[test]
fn torsion_channels_carry_the_twist() {
    let deck = test13();
    let t = turbine(&deck, Some(&data("WP_Swept0_CurveFAST_Blade.dat")), |p| {
        vacuum(p);
        p.TorsDOF = true;
        p.FlapDOF1 = false;
        p.FlapDOF2 = false;
        p.EdgeDOF = false;
    })
    .expect("turbine");
    let bt = t.dofs.DOF_BT[0][0];
    let tmax = 0.5;
    let mut sim = simulation(&t, 0.001, tmax, &[(bt, 0.01)]);
    let (ts, c) = outputs(&mut sim, tmax, &["TwstDefl1", "Q_BT1", "QD_BT1", "QD2_BT1", "Q_BT2", "TipRDzb1"]);
    let r2d = 180.0 / std::f64::consts::PI;
    let f = t.blades.CurveExt[0].as_ref().unwrap().FreqBT1;
    let w2 = (std::f64::consts::TAU * f).powi(2);
    let mut seen = 0.0f64;
    // (from step 4: during the Runge-Kutta start-up the last RtHS call, whose QD2T CalcOuts
    // reports as FAST's does, is not at the final state)
    for i in 4..ts.len() - 1 {
        // only the torsion DOF moves: the tip twist is the DOF itself (rz = 1 at the tip)
        assert!((c[0][i] - c[1][i] * r2d).abs() < 1e-4 * 0.01 * r2d, "{} vs {}", c[0][i], c[1][i] * r2d);
        assert_eq!(c[0][i], c[5][i]);
        // velocity: central difference of the displacement; acceleration ≈ -ω² q
        let v = (c[1][i + 1] - c[1][i - 1]) / (ts[i + 1] - ts[i - 1]);
        assert!((v - c[2][i]).abs() < 0.02 * 0.01 * (w2.sqrt()), "QD_BT1 {} vs {v}", c[2][i]);
        let h = ts[i + 1] - ts[i];
        let a = (c[1][i + 1] - 2.0 * c[1][i] + c[1][i - 1]) / (h * h);
        assert!((c[3][i] - a).abs() < 0.01 * w2 * 0.01, "QD2_BT1 {} vs {a} at step {i}", c[3][i]);
        assert_eq!(c[4][i], 0.0);
        seen = seen.max(c[1][i].abs());
    }
    assert!(seen > 0.009);
}

/// Eq. 3.35: the stiffness-proportional damping of the torsion mode gives the decay of
/// BldTrDmp (5% of critical in the file), measured from successive peaks of the free
/// vibration (the effective ratio is ζ ω_seen / ω_CurveFEM, within 2% of ζ here).
#[test]
fn torsion_damping_follows_bldtrdmp() {
    let deck = test13();
    let t = turbine(&deck, Some(&data("WP_Straight_CurveFAST_Blade.dat")), |p| {
        vacuum(p);
        p.TorsDOF = true;
        p.FlapDOF1 = false;
        p.FlapDOF2 = false;
        p.EdgeDOF = false;
    })
    .expect("turbine");
    let ext = t.blades.CurveExt[0].clone().unwrap();
    let zeta = 0.01 * ext.BldTrDmp;
    let bt = t.dofs.DOF_BT[0][0];
    let tmax = 6.0 / ext.FreqBT1;
    let mut sim = simulation(&t, 0.0005, tmax, &[(bt, 0.01)]);
    let (_, qs) = history(&mut sim, tmax);
    let x: Vec<f64> = qs.iter().map(|q| q[bt]).collect();
    let peaks: Vec<f64> = (1..x.len() - 1).filter(|&i| x[i] > x[i - 1] && x[i] >= x[i + 1] && x[i] > 0.0).map(|i| x[i]).collect();
    assert!(peaks.len() >= 4, "{} peaks", peaks.len());
    let n = peaks.len() - 1;
    let delta = (peaks[0] / peaks[n]).ln() / n as f64; // logarithmic decrement
    let seen = delta / (4.0 * std::f64::consts::PI * std::f64::consts::PI + delta * delta).sqrt();
    eprintln!("torsion damping: BldTrDmp {:.2}%, seen {:.3}%", 100.0 * zeta, 100.0 * seen);
    assert!(((seen - zeta) / zeta).abs() < 0.02, "damping ratio {seen} vs {zeta}");
}
