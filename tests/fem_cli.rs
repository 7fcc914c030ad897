//! CurveFEM input file -> run -> report, JSON and CurveFAST blade file, end to end.

use std::path::PathBuf;

use curvefast::fem::ext::parse_curve_ext;
use curvefast::fem::io;
use curvefast::input::blade::BladeFile;

fn certtest() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest")
}

fn input_text(nelem: usize, out_blade: &str, gyro: bool) -> String {
    format!(
        "------- CurveFEM INPUT FILE ------\nWindPACT test\n\"{}\"    BldFile\n  35.0  TipRad\n  1.75  HubRad\n  {nelem}  NElem\n\"\"  ADFile\n\"0 20\"  RotSpeed\n 0.0 BlPitch\n 0.0 PreCone\n 6 NModes\n{} Gyro\n\"{out_blade}\" OutBlade\n",
        certtest().join("Baseline_Blade.dat").display(),
        if gyro { "True" } else { "False" }
    )
}

fn temp_dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("curvefem-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

#[test]
fn run_report_json_and_out_blade() {
    let dir = temp_dir("run");
    let file = dir.join("wp.fem");
    std::fs::write(&file, input_text(16, "wp_curvefast_blade.dat", false)).unwrap();
    let input = io::read_input(&file).unwrap();
    let run = io::run(&input).unwrap();
    assert_eq!(run.cases.len(), 2);
    let report = io::report(&run);
    assert!(report.contains("Campbell table"));
    assert!(report.contains("BldFl1Sh(2)"), "straight blade: polynomial block");
    // JSON: the documented shape, modes sorted by frequency.
    let j = io::json(&run);
    let cases = j["cases"].as_array().unwrap();
    assert_eq!(cases[1]["rotor_speed_rpm"].as_f64(), Some(20.0));
    let f: Vec<f64> = cases[0]["modes"].as_array().unwrap().iter().map(|m| m["frequency_hz"].as_f64().unwrap()).collect();
    assert_eq!(f.len(), 6);
    assert!(f.windows(2).all(|w| w[0] <= w[1]));
    assert_eq!(cases[0]["modes"][0]["kind"].as_str(), Some("flap"));
    // OutBlade: the blade file plus the extension section, readable by the blade reader and
    // by the extension parser.
    let written = io::write_out_blade(&run).unwrap().unwrap();
    let b = BladeFile::read(&written).unwrap();
    let sec = b.curve_ext.as_ref().expect("extension section kept by the blade reader");
    let ext = parse_curve_ext(&written, sec).unwrap();
    assert_eq!(ext.NFENodes, 16);
    assert_eq!(ext.nodes.len(), 16);
    assert!((ext.nodes.last().unwrap().RNodeFE - 35.0).abs() < 1e-9);
    let sel = run.selection.map(|k| run.selection_modes[k].frequency_hz);
    for (a, b) in ext.frequencies().iter().zip(sel) {
        assert!((a - b).abs() < 1e-5 * b);
    }
    // Flap tip translation 1 m; torsion tip twist 1 rad.
    let tip = ext.nodes.last().unwrap();
    assert!((tip.modes[0][0] - 1.0).abs() < 1e-5 && (tip.modes[2][1] - 1.0).abs() < 1e-5 && (tip.modes[3][5] - 1.0).abs() < 1e-5);
    // The original blade data are intact.
    assert_eq!(b.stations.len(), 21);
    assert_eq!(b.BldFl1Sh[1], 1.6525);
    // Re-running on the written file replaces (not duplicates) the extension section.
    let again = dir.join("again.fem");
    std::fs::write(&again, input_text(16, "again_blade.dat", false).replace(&certtest().join("Baseline_Blade.dat").display().to_string(), &written.display().to_string())).unwrap();
    let run2 = io::run(&io::read_input(&again).unwrap()).unwrap();
    let text = io::out_blade_text(&run2).unwrap();
    assert_eq!(text.matches("BLADE TORSION AND FINITE-ELEMENT MODE SHAPES").count(), 1);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn gyroscopic_option_runs_and_is_close_for_a_blade() {
    let dir = temp_dir("gyro");
    let file = dir.join("g.fem");
    std::fs::write(&file, input_text(8, "", true)).unwrap();
    let g = io::run(&io::read_input(&file).unwrap()).unwrap();
    std::fs::write(&file, input_text(8, "", false)).unwrap();
    let r = io::run(&io::read_input(&file).unwrap()).unwrap();
    // The blade's gyroscopic coupling is weak (the dissertation's reason to neglect it).
    for (a, b) in g.cases[1].modes.iter().zip(&r.cases[1].modes).take(3) {
        assert!((a.frequency_hz - b.frequency_hz).abs() < 0.02 * b.frequency_hz);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn blade_without_adams_columns_is_refused_with_its_line() {
    let dir = temp_dir("cols");
    let b6 = dir.join("six.dat");
    // Keep only the 6 FAST columns of every table row.
    let mut out = Vec::new();
    let mut in_table = false;
    for l in std::fs::read_to_string(certtest().join("Baseline_Blade.dat")).unwrap().lines() {
        if l.contains("BLADE MODE SHAPES") {
            in_table = false;
        }
        if in_table && l.split_whitespace().count() == 17 && l.trim().chars().next().is_some_and(|c| c.is_ascii_digit()) {
            out.push(l.split_whitespace().take(6).collect::<Vec<_>>().join("  "));
        } else {
            out.push(l.to_string());
        }
        if l.starts_with("(-)") {
            in_table = true;
        }
    }
    std::fs::write(&b6, out.join("\n")).unwrap();
    let file = dir.join("c.fem");
    std::fs::write(&file, input_text(8, "", false).replace(&certtest().join("Baseline_Blade.dat").display().to_string(), &b6.display().to_string())).unwrap();
    let e = io::run(&io::read_input(&file).unwrap()).unwrap_err().to_string();
    assert!(e.contains("six.dat:") && e.contains("GJStff") && e.contains("17-column"), "{e}");
    let _ = std::fs::remove_dir_all(&dir);
}
