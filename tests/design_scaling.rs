//! The scaling recipe of Larwood (2009), section 4.3.1, piece by piece on the WindPACT 1.5 MW
//! (CertTest 13's deck), and the steady performance surfaces against time-domain runs.

use curvefast::design::{betz, perf, scaled_deck, scaling};
use curvefast::study::edit;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

fn test13() -> PathBuf {
    root().join("legacy_inputs/fast-v7.00.01a-certtest/Test13.fst")
}

fn base() -> scaling::BaseRotor {
    scaling::BaseRotor::from_deck(&test13()).expect("Test13 deck")
}

#[test]
fn swept_area_grows_by_the_ratio() {
    let b = base();
    let s = scaling::derive(&b, &scaling::Recipe::default()).unwrap();
    let ratio = (s.tip_rad / b.tip_rad).powi(2);
    assert!((ratio - 1.25).abs() < 1e-12, "{ratio}");
    assert!((s.tip_rad - 39.1312).abs() < 1e-4, "{}", s.tip_rad);
    assert!((s.design_tsr - 7.0 * 1.25f64.sqrt()).abs() < 1e-12);
    assert_eq!(s.hub_rad, b.hub_rad);
}

#[test]
fn static_moment_is_kept_and_stiffness_follows_the_fraction() {
    let b = base();
    let r = scaling::Recipe::default();
    let s = scaling::derive(&b, &r).unwrap();
    let (l0, l1) = (b.blade_length(), s.blade_length());
    let m0 = scaling::static_moment(&b.stations, l0, 0.0);
    let m1 = scaling::static_moment(&s.stations, l1, 0.0);
    assert!(((m1 - m0) / m0).abs() < 1e-12, "{m0} {m1}");
    // same m(f) on a longer blade: the factor is (L0/L1)^2
    assert!((s.mass_factor - (l0 / l1).powi(2)).abs() < 1e-12, "{}", s.mass_factor);
    // hand check on a two-station blade: m = 10 and 2 kg/m over 10 m: S = ∫ m(x) x dx
    let two = [
        scaling::Station { fract: 0.0, mass: 10.0, flp_stff: 0.0, edg_stff: 0.0, gj_stff: 0.0, ea_stff: 0.0, twist_deg: 0.0, sweep: 0.0 },
        scaling::Station { fract: 1.0, mass: 2.0, flp_stff: 0.0, edg_stff: 0.0, gj_stff: 0.0, ea_stff: 0.0, twist_deg: 0.0, sweep: 0.0 },
    ];
    assert!((scaling::static_moment(&two, 10.0, 0.0) - 100.0).abs() < 1e-12); // trapezoid of m x: (0 + 20)/2 * 10
    for (a, n) in b.stations.iter().zip(&s.stations) {
        assert_eq!(a.fract, n.fract);
        assert_eq!(a.flp_stff, n.flp_stff);
        assert_eq!(a.edg_stff, n.edg_stff);
        assert_eq!(a.ea_stff, n.ea_stff);
        assert!((n.gj_stff - 0.26 * a.gj_stff).abs() <= 1e-9 * a.gj_stff);
        assert!((n.mass - s.mass_factor * a.mass).abs() <= 1e-12 * a.mass);
        assert!(n.twist_deg <= 11.1 + 1e-12);
    }
    // eq. 3.27: 2.8 m at the tip, nothing inboard of the onset, the exponent between
    let tip = s.stations.last().unwrap();
    assert!((tip.sweep - 2.8).abs() < 1e-12);
    for n in &s.stations {
        if n.fract <= 0.4 {
            assert_eq!(n.sweep, 0.0);
        } else {
            let u = (n.fract - 0.4) / 0.6;
            assert!((n.sweep - 2.8 * u * u).abs() < 1e-12);
        }
    }
}

#[test]
fn planform_is_betz_at_75_and_baseline_maximum_at_25() {
    let b = base();
    let s = scaling::derive(&b, &scaling::Recipe::default()).unwrap();
    // design airfoil at 75% radius: the element nearest that blade fraction (s825_2103, No. 3)
    assert_eq!(s.design_foil, 3);
    // its maximum L/D, by scanning the table here
    let f = &b.airfoils[2];
    let t = &f.tables[0];
    let best = (0..f.AL.len())
        .filter(|&k| f.AL[k].to_degrees() >= -10.0 && f.AL[k].to_degrees() <= 20.0 && t.CD[k] > 0.0)
        .max_by(|&i, &j| (t.CL[i] / t.CD[i]).total_cmp(&(t.CL[j] / t.CD[j])))
        .unwrap();
    assert_eq!(s.design_point.cl, t.CL[best]);
    assert_eq!(s.design_point.alpha, f.AL[best]);
    // Betz chord at 0.75 R by hand
    let (r, lam, cl) = (s.tip_rad, s.design_tsr, s.design_point.cl);
    let lr = 0.75 * lam;
    let hand = 16.0 * std::f64::consts::PI * r / (9.0 * 3.0 * cl * lam * (lr * lr + 4.0 / 9.0).sqrt());
    assert!((s.chord_betz - hand).abs() < 1e-12, "{} {hand}", s.chord_betz);
    assert!((s.chord(&b, 0.75 * r) - hand).abs() < 1e-12);
    assert!((s.chord(&b, 0.25 * r) - 2.743).abs() < 1e-12, "max chord kept");
    // linear between, floor at the tip
    let mid = s.chord(&b, 0.5 * r);
    assert!((mid - 0.5 * (2.743 + hand)).abs() < 1e-12);
    for e in &s.elements {
        assert!(e.chord >= 0.3 - 1e-12 && e.chord <= 2.743 + 1e-12, "{e:?}");
        let phi = (2.0 / (3.0 * lam * e.r / r)).atan().to_degrees();
        let tw = (phi - s.design_point.alpha.to_degrees()).min(11.1);
        assert!((e.twist_deg - tw).abs() < 1e-9, "{e:?} {tw}");
    }
    // 15 equal elements over the new blade
    let dr = s.blade_length() / 15.0;
    assert!((s.elements[0].r - (s.hub_rad + 0.5 * dr)).abs() < 1e-12);
    assert!((s.elements[14].r - (s.tip_rad - 0.5 * dr)).abs() < 1e-12);
    // the report prints the dissertation's figures beside ours
    let rep = scaling::report(&b, &s);
    assert!(rep.contains("39.15") && rep.contains("table 4.5") && rep.contains("0.7368"), "{rep}");
    eprintln!("{rep}");
}

#[test]
fn betz_design_point_is_max_lift_to_drag() {
    let b = base();
    for f in &b.airfoils[1..] {
        let p = betz::max_lift_to_drag(f).unwrap();
        assert!(p.alpha.to_degrees() > 0.0 && p.alpha.to_degrees() < 15.0, "{:?}", p);
        assert!(p.lift_to_drag() > 20.0);
    }
}

/// Test13's deck, rigid (every DOF off, no tilt, fixed speed and pitch), EQUIL / STEADY AeroDyn,
/// in a steady uniform wind: the time-domain RotCp, RotCt against `curvefast perf`'s surfaces.
#[test]
fn cp_surface_matches_steady_runs_of_test13() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("design_scaling_cp");
    std::fs::create_dir_all(&dir).unwrap();
    let src = test13();
    let text = String::from_utf8_lossy(&std::fs::read(&src).unwrap()).into_owned();
    let ad_src = src.with_file_name("Test13_AD.ipt");
    let mut ad = edit::absolute_file_names(&String::from_utf8_lossy(&std::fs::read(&ad_src).unwrap()), &ad_src, &["WindFile"]);
    ad = edit::set_value(&ad, "StallMod", "STEADY").unwrap();
    ad = edit::set_value(&ad, "InfModel", "EQUIL").unwrap();
    // (wind speed, rotor rpm, pitch deg): region 2, near rated, above rated
    for (k, &(v, rpm, pitch)) in [(8.0, 15.0, 2.6), (11.0, 20.463, 0.0), (16.0, 20.463, 12.0)].iter().enumerate() {
        let case = dir.join(format!("op{k}"));
        std::fs::create_dir_all(&case).unwrap();
        std::fs::write(case.join("steady.hh"), format!("! steady\n! t V dir vz hs vs lvs gust\n0.0 {v} 0 0 0 0 0 0\n999.0 {v} 0 0 0 0 0 0\n")).unwrap();
        std::fs::write(case.join("ad.ipt"), edit::set_value(&ad, "WindFile", "steady.hh").unwrap()).unwrap();
        let mut t = edit::absolute_file_names(&text, &src, &["ADFile"]);
        for (var, val) in [("ADFile", "ad.ipt".to_string()), ("TMax", "6.0".into()), ("TStart", "3.0".into()), ("ShftTilt", "0.0".into()), ("PCMode", "0".into()), ("RotSpeed", format!("{rpm}")), ("DecFact", "1".into())] {
            t = edit::set_value(&t, var, &val).unwrap();
        }
        for b in 1..=3 {
            t = edit::set_value(&t, &format!("BlPitch({b})"), &format!("{pitch}")).unwrap();
        }
        for dof in ["FlapDOF1", "FlapDOF2", "EdgeDOF", "DrTrDOF", "GenDOF", "TwFADOF1", "TwFADOF2", "TwSSDOF1", "TwSSDOF2"] {
            t = edit::set_value(&t, dof, "False").unwrap();
        }
        t = t
            .split_inclusive('\n')
            .map(|l| if l.trim_start().starts_with("OutList") { format!("{l}\"RotCp, RotCt, RotPwr\"   - added by the test\r\n") } else { l.to_string() })
            .collect();
        let fst = case.join("rigid.fst");
        std::fs::write(&fst, &t).unwrap();
        let out = curvefast::sim::driver::run_deck(&fst, &Default::default()).expect("run");
        let o = curvefast::output::out_file::OutFile::read(&out.out_file).unwrap();
        let col = |n: &str| {
            let c = &o.columns[o.names.iter().position(|x| x == n).unwrap_or_else(|| panic!("{n} in {:?}", o.names))];
            c.iter().sum::<f64>() / c.len() as f64
        };
        let (cp_run, ct_run) = (col("RotCp"), col("RotCt"));
        let tsr = rpm * std::f64::consts::PI / 30.0 * 35.0 / v;
        let s = perf::surfaces(&fst, &[tsr], &[pitch], v).unwrap();
        let (cp, ct) = (s.cp[0][0], s.ct[0][0]);
        eprintln!("V {v} lambda {tsr:.3} pitch {pitch}: Cp run {cp_run:.5} perf {cp:.5}; Ct run {ct_run:.5} perf {ct:.5}");
        assert!((cp - cp_run).abs() < 0.003 + 0.005 * cp_run.abs(), "Cp {cp} vs {cp_run}");
        assert!((ct - ct_run).abs() < 0.003 + 0.005 * ct_run.abs(), "Ct {ct} vs {ct_run}");
    }
}

#[test]
fn derived_deck_is_written_and_runs() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("design_scaling_deck");
    let _ = std::fs::remove_dir_all(&dir);
    let grid = scaled_deck::PerfGrid { tsr: (0..=24).map(|k| 3.0 + 0.5 * k as f64).collect(), pitch_deg: (0..=30).map(|k| -4.0 + 1.0 * k as f64).collect(), wind: 8.0 };
    let d = scaled_deck::derive_deck(&test13(), &scaling::Recipe::default(), &dir, "Curve1500", &grid).expect("derive");
    eprintln!("{}", d.report);
    for f in ["Curve1500.fst", "Curve1500_TorsDOF.fst", "Curve1500_AD.ipt", "Curve1500_Blade.dat", "Curve1500_CurveFAST_Blade.dat", "Curve1500.fem", "Pitch.ipt", "Curve1500_Cp_Ct_Cq.txt", "Curve1500_derivation.txt"] {
        assert!(dir.join(f).exists(), "{f}");
    }
    // the decks load, with TipRad, the blade's extension and the torsion flag
    let deck = curvefast::input::deck::Deck::load(&d.fst_torsion).expect("deck loads");
    assert!((deck.primary.TipRad - d.blade.tip_rad).abs() < 1e-3);
    let cf = String::from_utf8_lossy(&std::fs::read(dir.join("Curve1500_CurveFAST_Blade.dat")).unwrap()).into_owned();
    assert!(cf.contains("BLADE TORSION AND FINITE-ELEMENT MODE SHAPES"));
    assert!(deck.blades[0].curve_ext.is_some());
    // k = 0.5 rho pi R^5 Cp_max / lambda^3 / N^3 by hand, in N m/rpm^2, from the ROSCO file's surface
    let l = &d.new_law;
    let hand = 0.5 * 1.225 * std::f64::consts::PI * d.blade.tip_rad.powi(5) * l.cp_max / l.tsr_opt.powi(3) / 87.965f64.powi(3) * (std::f64::consts::PI / 30.0).powi(2);
    assert!((l.k_rpm2 - hand).abs() < 1e-6 * hand, "{} {hand}", l.k_rpm2);
    assert_eq!(l.rated_torque, 8376.58);
    assert!(l.cp_max > 0.4 && l.cp_max < 0.593, "{}", l.cp_max);
    // region 2 1/2: k w_r^2 below the rated torque (this rotor) takes the 10% slip line, whose
    // lower crossing with k w^2 is where region 2 ends: k w_t^2 = slope (w_t - w_s) by hand
    assert!(l.k_rpm2 * 1800f64.powi(2) < l.rated_torque);
    assert_eq!(l.slip_pct, 10.0);
    let (ws, slope) = (1800.0 / 1.1, l.rated_torque / (1800.0 - 1800.0 / 1.1));
    let wt = l.transition_rpm;
    assert!(wt > ws && wt < 1800.0, "{wt}");
    assert!((l.k_rpm2 * wt * wt - slope * (wt - ws)).abs() < 1e-6 * l.rated_torque);
    assert!((d.base_law.transition_rpm - 1800.0).abs() < 1.0, "{}", d.base_law.transition_rpm);
    assert!(d.pitch_factor.is_some_and(|f| f > 0.2 && f < 5.0), "{:?}", d.pitch_factor);
    // Cp_Ct_Cq in ROSCO's layout
    let rosco = std::fs::read_to_string(dir.join("Curve1500_Cp_Ct_Cq.txt")).unwrap();
    assert!(rosco.contains("# Pitch angle vector") && rosco.contains("# TSR vector") && rosco.contains("#  Thrust coefficient"));
    // a short run of the derived deck (torsion off) in steady 12 m/s wind
    let ad = dir.join("Curve1500_AD.ipt");
    std::fs::write(dir.join("steady12.hh"), "! steady\n! t V\n0.0 12 0 0 0 0 0 0\n999.0 12 0 0 0 0 0 0\n").unwrap();
    let t = edit::set_value(&std::fs::read_to_string(&ad).unwrap(), "WindFile", &dir.join("steady12.hh").display().to_string()).unwrap();
    std::fs::write(&ad, t).unwrap();
    let f = edit::set_value(&std::fs::read_to_string(&d.fst).unwrap(), "TMax", "3.0").unwrap();
    let f = edit::set_value(&f, "TStart", "0.0").unwrap();
    std::fs::write(&d.fst, f).unwrap();
    curvefast::sim::driver::run_deck(&d.fst, &Default::default()).expect("derived deck runs");
}
