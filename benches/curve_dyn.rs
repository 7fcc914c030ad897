//! Cost of CurveFAST's dynamics (issue 6): `cargo bench --bench curve_dyn`.
//!
//! CertTest 13 (WindPACT 1.5 MW, turbulence, 40 s) run three ways from a scratch copy of
//! legacy_inputs/: as FAST v7 (polynomial modes), with CurveFEM's eigenvector modes
//! (tests/data/curve/WP_Straight_CurveFAST_Blade.dat, TorsDOF False), and with the eigenvector
//! modes and the torsion DOF. Best of three runs each; the ratio is to the polynomial run.

use std::path::{Path, PathBuf};

use curvefast::sim::driver::{run_deck, RunOptions};

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let dest = to.join(e.file_name());
        if e.file_type().unwrap().is_dir() {
            copy_dir(&e.path(), &dest);
        } else {
            std::fs::copy(e.path(), dest).unwrap();
        }
    }
}

fn main() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let dir = std::env::temp_dir().join(format!("curvefast-bench-curve-dyn-{}", std::process::id()));
    copy_dir(&root.join("legacy_inputs/fast-v7.00.01a-certtest"), &dir);
    std::fs::copy(root.join("tests/data/curve/WP_Straight_CurveFAST_Blade.dat"), dir.join("WP_Straight_CurveFAST_Blade.dat")).unwrap();
    let base = std::fs::read_to_string(dir.join("Test13.fst")).unwrap();
    let fe = base.replace("\"Baseline_Blade.dat\"", "\"WP_Straight_CurveFAST_Blade.dat\"");
    let tors = fe.replace(
        "True        EdgeDOF     - First edgewise blade mode DOF (flag)",
        "True        EdgeDOF     - First edgewise blade mode DOF (flag)\r\nTrue        TorsDOF     - First torsional blade mode DOF (flag)",
    );
    assert!(tors.contains("TorsDOF"), "Test13.fst changed: no EdgeDOF line to extend");
    let cases = [("polynomial modes (FAST v7)", base), ("FE modes, TorsDOF False", fe), ("FE modes + TorsDOF", tors)];
    let mut reference = None;
    for (i, (name, text)) in cases.iter().enumerate() {
        let deck = dir.join(format!("Bench{i}.fst"));
        std::fs::write(&deck, text).unwrap();
        let mut best: Option<curvefast::sim::RunReport> = None;
        for _ in 0..3 {
            match run_deck(&deck, &RunOptions::default()) {
                Ok(o) => {
                    if best.as_ref().is_none_or(|b| o.report.wall < b.wall) {
                        best = Some(o.report);
                    }
                }
                Err(e) => {
                    eprintln!("{name}: {e}");
                    break;
                }
            }
        }
        let Some(r) = best else { continue };
        let wall = r.wall.as_secs_f64();
        let rel = reference.map_or(1.0, |w0: f64| wall / w0);
        reference.get_or_insert(wall);
        println!(
            "{name:<28} wall {wall:>7.3} s, {:>6.1} us/step, simulated/wall {:>6.1}, x{rel:.3} of the polynomial run",
            wall / r.steps as f64 * 1e6,
            r.ratio()
        );
    }
    std::fs::remove_dir_all(&dir).ok();
}
