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
