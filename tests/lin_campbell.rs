//! `curvefast campbell` on time-marching decks (its own linearization set-up), mode tracking with
//! two-rpm steps, and the Curve1500's F2-T1 flutter boundary from the linearized model against
//! the time-domain runs at the same fixed speed, pitch and aerodynamic models
//! (docs/flutter.md).

use std::path::{Path, PathBuf};

use curvefast::lin::campbell::{campbell, BladeVariant, Campbell, Setup};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn certtest(name: &str) -> PathBuf {
    Path::new(ROOT).join("legacy_inputs/fast-v7.00.01a-certtest").join(name)
}

fn run(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_curvefast")).arg("campbell").args(args).env("RUST_LOG", "error").output().unwrap()
}

/// Every tracked mode found at every rotor speed, no column restarted.
fn all_tracked(j: &serde_json::Value, n_modes: usize) {
    let modes = j["modes"].as_array().unwrap();
    assert_eq!(modes.len(), n_modes, "{:?}", modes.iter().map(|m| m["name"].clone()).collect::<Vec<_>>());
    for m in modes {
        assert!(m["frequency_hz"].as_array().unwrap().iter().all(|f| f.is_f64()), "{} lost at some speed: {m}", m["name"]);
    }
}

#[test]
fn test13_time_marching_deck_gets_its_own_linearization_setup() {
    let d = tempfile::tempdir().unwrap();
    let o = run(&[certtest("Test13.fst").to_str().unwrap(), "--rpm", "0:4:12", "--out-dir", d.path().to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let setup: Vec<&str> = j["setup"].as_array().unwrap().iter().map(|v| v.as_str().unwrap()).collect();
    for what in ["GenDOF False", "PCMode 0", "aerodynamics off", "CalcStdy False", "NAzimStep"] {
        assert!(setup.iter().any(|l| l.contains(what)), "{what} not stated: {setup:?}");
    }
    // Test13's 24 DOFs less the generator: 14 modes (Test14's), each followed over 0-12 rpm.
    all_tracked(&j, 14);
    let lin = std::fs::read_to_string(d.path().join("Test13.campbell-linear.dat")).unwrap();
    assert!(lin.contains("CalcStdy") && lin.contains("NAzimStep"));
    let png = std::fs::read(d.path().join("Test13.campbell.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    // The text output says what the set-up fixed.
    let o = run(&[certtest("Test13.fst").to_str().unwrap(), "--rpm", "0:12:12", "--out-dir", d.path().to_str().unwrap()]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("linearization set-up") && text.contains("constant rotor speed"), "{text}");
    // The set-up's options are refused on a linearization deck, whose own file rules.
    let o = run(&[certtest("Test14.fst").to_str().unwrap(), "--rpm", "0:12:12", "--out-dir", d.path().to_str().unwrap(), "--wind-speed", "8"]);
    assert!(!o.status.success() && String::from_utf8_lossy(&o.stderr).contains("AnalMode = 2"));
}

/// Two-rpm steps from a parked rotor: the near-degenerate cosine, sine and collective 1st flap
/// modes (1.217, 1.228, 1.258 Hz at 0 rpm) split into backward and forward whirl. The greedy
/// largest-MAC-first pairing on participation magnitudes paired them wrongly at the first step
/// and restarted a column; the assignment keeps all 14.
#[test]
fn test14_two_rpm_steps_track_every_mode() {
    let d = tempfile::tempdir().unwrap();
    let o = run(&[certtest("Test14.fst").to_str().unwrap(), "--rpm", "0:2:8", "--out-dir", d.path().to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    all_tracked(&j, 14);
    let f = |name: &str| -> Vec<f64> {
        let m = j["modes"].as_array().unwrap().iter().find(|m| m["name"] == name).unwrap_or_else(|| panic!("no {name}"));
        m["frequency_hz"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect()
    };
    let (bw, fw) = (f("rotor 1st flapwise backward whirl"), f("rotor 1st flapwise forward whirl"));
    // Backward whirl falls and forward whirl rises by about 1P per rpm step.
    for i in 1..bw.len() {
        assert!(bw[i] < bw[i - 1] && fw[i] > fw[i - 1], "{bw:?} {fw:?}");
        let split = (fw[i] - bw[i]) / 2.0;
        let p1 = 2.0 * i as f64 / 60.0;
        assert!((split / p1 - 1.0).abs() < 0.3, "whirl split {split} Hz against 1P {p1} Hz");
    }
}

fn fem() -> PathBuf {
    Path::new(ROOT).join("examples/curve1500/Curve1500_Swept.fem")
}

/// The Curve1500 linearized at 15 m/s, pitch 12.46 deg (the baseline's equilibrium at rated),
/// blade GJ x `gj`, at `rpm`.
fn curve1500(gj: f64, rpm: &[f64], name: &str) -> Campbell {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("lin_campbell_{name}"));
    let s = Setup { wind: Some(15.0), pitch_deg: Some(12.46), blade: Some(BladeVariant { gj, tip_sweep_m: None, fem: fem() }), ..Setup::default() };
    campbell(&Path::new(ROOT).join("examples/curve1500/Curve1500.fst"), rpm, Some(&s), &dir, "Curve1500").unwrap()
}

/// The damping ratios of the collective 1st torsion mode (the F2-T1 flutter mode's collective
/// member; its backward and forward whirls cross zero within 0.05 rpm of it).
fn torsion_damping(c: &Campbell) -> Vec<f64> {
    let m = c.modes.iter().find(|m| m.name == "rotor collective 1st torsion-mode").unwrap_or_else(|| panic!("{:?}", c.modes.iter().map(|m| &m.name).collect::<Vec<_>>()));
    m.damping_ratio.iter().map(|z| z.unwrap()).collect()
}

/// Half the peak-to-peak tip twist (deg) over t >= 25 s, less its 0.5 s running mean.
fn twist_amplitude(out: &Path) -> f64 {
    let f = curvefast::output::out_file::OutFile::read(out).unwrap();
    let t = f.column("Time").unwrap();
    let x = f.column("TwstDefl1").unwrap();
    let w = (0.5 / (t[1] - t[0])).round() as usize;
    let mut amp: f64 = 0.0;
    for i in w..x.len() - w {
        if t[i] >= 25.0 {
            let mean = x[i - w / 2..i + w / 2].iter().sum::<f64>() / (2 * (w / 2)) as f64;
            amp = amp.max((x[i] - mean).abs());
        }
    }
    amp
}

/// The time-domain run of the same model: 40 s at fixed speed `rpm` and pitch 12.46 deg in
/// steady 15 m/s, STEADY stall and EQUIL inflow (the linearization's aerodynamics), every DOF
/// of the deck but the generator; the tip-twist amplitude of the GJ x `gj` blade after 25 s.
fn time_domain(gj: f64, rpm: f64, name: &str) -> f64 {
    use curvefast::study::{self, Plan, Study};
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("lin_campbell_td_{name}"));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let text = format!(
        "base = \"{ROOT}/examples/curve1500/Curve1500.fst\"\nfem = \"{ROOT}/examples/curve1500/Curve1500_Swept.fem\"\n[set]\nGenDOF = \"False\"\nPCMode = 0\n\"BlPitch(1)\" = 12.46\n\"BlPitch(2)\" = 12.46\n\"BlPitch(3)\" = 12.46\nRotSpeed = {rpm}\nTMax = 40.0\nTStart = 0.0\n[set_aerodyn]\nStallMod = \"STEADY\"\nInfModel = \"EQUIL\"\n[wind]\nspeeds = [15]\nsteady = true\nshear = 0.0\n[[vary]]\nwhat = \"gj\"\nfactors = [{gj}]\n"
    );
    let p = dir.join("s.toml");
    std::fs::write(&p, text).unwrap();
    let s = Study::read(&p).unwrap();
    let plan = Plan::new(&s);
    let case = plan.cases.iter().find(|c| (plan.variants[c.variant].factor - gj).abs() < 1e-12).unwrap();
    let st = study::run_case(&s, &plan, case);
    assert!(st.ok, "{:?}", st.reason);
    twist_amplitude(&case.dir.join(st.out_file.unwrap()))
}

/// The linearized model puts the flutter boundary (zero damping of the F2-T1 mode) between the
/// two rotor speeds where the time-domain run goes from settling to a growing twist
/// oscillation, for the baseline blade and for GJ x 0.8; GJ x 0.8's boundary lies lower.
#[test]
fn curve1500_flutter_boundary_matches_the_time_domain() {
    for (gj, lo, hi, name) in [(1.0, 19.0, 21.0, "gj1"), (0.8, 15.5, 17.5, "gj08")] {
        let c = curve1500(gj, &[lo, hi], name);
        let z = torsion_damping(&c);
        let (a_lo, a_hi) = (time_domain(gj, lo, &format!("{name}_lo")), time_domain(gj, hi, &format!("{name}_hi")));
        eprintln!("GJ x {gj}: linearized damping {:.2}% at {lo} rpm, {:.2}% at {hi} rpm; time-domain twist amplitude {a_lo:.3} and {a_hi:.2} deg", 100.0 * z[0], 100.0 * z[1]);
        assert!(z[0] > 0.0 && z[1] < 0.0, "GJ x {gj}: {z:?}");
        assert!(a_lo < 0.5 && a_hi > 5.0, "GJ x {gj}: time domain {a_lo} {a_hi}");
        let x = c.crossings.iter().find(|x| x.mode == "rotor collective 1st torsion-mode" && x.downward).unwrap();
        assert!(x.rpm > lo && x.rpm < hi && x.frequency_hz > 4.0 && x.frequency_hz < 5.2, "{x:?}");
    }
    // At rated speed (20.463 rpm) with these aerodynamics the stiffer blade is still stable.
    let z = torsion_damping(&curve1500(1.2, &[20.463], "gj12"));
    assert!(z[0] > 0.0, "{z:?}");
}

/// `campbell --wind A:S:B --rpm R`: the Curve1500 (GJ x 1.0) at 19 rpm, pitch 12.46 deg, over
/// 5-25 m/s. The CSV and JSON have wind speed on the x axis at one rotor speed, and every
/// crossing reported lies where the JSON's damping of that mode changes sign. The collective
/// T1 goes stable above about 8.7 m/s and unstable again above about 16.2 m/s (docs/flutter.md).
#[test]
fn curve1500_wind_sweep_finds_the_t1_zero_crossings() {
    let d = tempfile::tempdir().unwrap();
    let deck = Path::new(ROOT).join("examples/curve1500/Curve1500.fst");
    let o = run(&[deck.to_str().unwrap(), "--wind", "5:1:25", "--rpm", "19", "--pitch", "12.46", "--gj", "1.0", "--fem", fem().to_str().unwrap(), "--out-dir", d.path().to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(j["swept"], "wind_speed");
    let wind: Vec<f64> = j["wind_speed"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(wind, (5..=25).map(f64::from).collect::<Vec<_>>());
    assert!(j["rpm"].as_array().unwrap().iter().all(|r| r.as_f64() == Some(19.0)));
    assert!(j["setup"].as_array().unwrap().iter().any(|l| l.as_str().unwrap().contains("rotor speed fixed at 19 rpm")));
    let csv = std::fs::read_to_string(d.path().join("Curve1500.campbell.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert!(rows[0].starts_with("wind speed (m/s),"), "{}", rows[0]);
    let first: Vec<f64> = rows[1..].iter().map(|r| r.split(',').next().unwrap().parse().unwrap()).collect();
    assert_eq!(first, wind);
    // Each crossing against the JSON's damping values of its mode.
    let modes = j["modes"].as_array().unwrap();
    let crossings = j["crossings"].as_array().unwrap();
    assert!(!crossings.is_empty());
    for x in crossings {
        let m = modes.iter().find(|m| m["name"] == x["mode"]).unwrap();
        let z: Vec<Option<f64>> = m["damping_ratio"].as_array().unwrap().iter().map(|v| v.as_f64()).collect();
        let v = x["wind_speed"].as_f64().unwrap();
        assert_eq!(x["rpm"].as_f64(), Some(19.0));
        let i = wind.iter().position(|&w| w > v).unwrap();
        let (z0, z1) = (z[i - 1].unwrap(), z[i].unwrap());
        assert!((z0 >= 0.0) != (z1 >= 0.0) && x["downward"].as_bool() == Some(z1 < z0), "{x} between {z0} and {z1}");
        // Linear interpolation of the zero.
        assert!((v - (wind[i - 1] + z0 / (z0 - z1))).abs() < 1e-9, "{x}");
    }
    let t1: Vec<(f64, bool)> = crossings.iter().filter(|x| x["mode"] == "rotor collective 1st torsion-mode").map(|x| (x["wind_speed"].as_f64().unwrap(), x["downward"].as_bool().unwrap())).collect();
    assert!(t1.len() == 2 && !t1[0].1 && (8.0..9.5).contains(&t1[0].0) && t1[1].1 && (15.0..17.0).contains(&t1[1].0), "{t1:?}");
    // The text output names the crossings in m/s.
    let o = run(&[deck.to_str().unwrap(), "--wind", "8:1:10", "--rpm", "19", "--pitch", "12.46", "--gj", "1.0", "--fem", fem().to_str().unwrap(), "--out-dir", d.path().to_str().unwrap()]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("wind speeds at 19 rpm") && text.contains(" m/s ("), "{text}");
}

/// `--tip-sweep 0`: the study's tip-sweep edit makes the Curve1500's blade straight (PreswpRef
/// 0 at every station) and CurveFEM regenerates its modes; at rated speed and pitch over
/// 5-25 m/s no mode of the straight blade is unstable, where the swept blade's T1 is.
#[test]
fn curve1500_straight_variant_is_stable_at_rated() {
    let d = tempfile::tempdir().unwrap();
    let deck = Path::new(ROOT).join("examples/curve1500/Curve1500.fst");
    let fem = fem();
    let min_damping = |extra: &[&str]| -> f64 {
        let mut a = vec![deck.to_str().unwrap(), "--wind", "5:4:25", "--rpm", "20.463", "--pitch", "12.46", "--fem", fem.to_str().unwrap(), "--out-dir", d.path().to_str().unwrap(), "--json"];
        a.extend_from_slice(extra);
        let o = run(&a);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        j["modes"].as_array().unwrap().iter().flat_map(|m| m["damping_ratio"].as_array().unwrap().iter().filter_map(|z| z.as_f64()).collect::<Vec<_>>()).fold(f64::INFINITY, f64::min)
    };
    let straight = min_damping(&["--tip-sweep", "0"]);
    let blade = std::fs::read_to_string(d.path().join("Curve1500.gj1.ts0.edited_blade.dat")).unwrap();
    let sweep = curvefast::study::edit::column_values(&blade, "PreswpRef").unwrap();
    assert!(sweep.iter().all(|&s| s == 0.0), "{sweep:?}");
    let swept = min_damping(&["--gj", "1.0"]);
    assert!(straight > 0.01 && swept < 0.0, "straight {straight}, swept {swept}");
}

/// The wind sweep's command line: one of rotor speed and wind speed swept at a time, and each
/// bad value named.
#[test]
fn wind_sweep_bad_command_lines_fail_clearly() {
    let d = tempfile::tempdir().unwrap();
    let deck = Path::new(ROOT).join("examples/curve1500/Curve1500.fst");
    let deck = deck.to_str().unwrap();
    let out = d.path().to_str().unwrap();
    let fem = fem();
    let straight = Path::new(ROOT).join("examples/curve1500/Curve1500_Straight.fst");
    let straight_fem = Path::new(ROOT).join("examples/curve1500/Curve1500_Straight.fem");
    let t14 = certtest("Test14.fst");
    for (args, why) in [
        (vec![deck, "--wind", "5:1:25", "--rpm", "0:2:24"], "one of rotor speed and wind speed is swept at a time"),
        (vec![deck, "--wind", "5:1:25", "--rpm", "fast"], "expected one rotor speed"),
        (vec![deck, "--wind", "5:0:25", "--rpm", "20"], "--wind \"5:0:25\": STEP must be positive"),
        (vec![deck, "--wind", "5:1", "--rpm", "20"], "--wind \"5:1\": 2 field(s)"),
        (vec![deck, "--wind", "5:1:25", "--rpm", "20", "--wind-speed", "15"], "cannot be used with"),
        (vec![deck, "--rpm", "20"], "--rpm \"20\": 1 field(s)"),
        (vec![deck, "--rpm", "20:1:21", "--tip-sweep", "0"], "--fem"),
        (vec![deck, "--rpm", "20:1:21", "--fem", fem.to_str().unwrap()], "--fem is for --gj or --tip-sweep"),
        (vec![straight.to_str().unwrap(), "--rpm", "20:1:21", "--tip-sweep", "1", "--fem", straight_fem.to_str().unwrap()], "no tip sweep"),
        (vec![t14.to_str().unwrap(), "--wind", "5:1:25", "--rpm", "20"], "AnalMode = 2"),
    ] {
        let mut a = args.clone();
        a.extend_from_slice(&["--out-dir", out]);
        let o = run(&a);
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(!o.status.success() && e.contains(why), "{args:?}: {e}");
    }
}
