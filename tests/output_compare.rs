//! `post::compare` on real FAST outputs and the `curvefast compare` command's exit codes.

use std::path::{Path, PathBuf};
use std::process::Command;

use curvefast::output::fortran_fmt::FortranFormat;
use curvefast::output::out_file::{OutColumn, OutFile, OutHeader, OutWriter};
use curvefast::post::compare::{compare, CompareOptions};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn reference(t: u32) -> PathBuf {
    root().join(format!("regression/fast-v7.00.01a/Test{t:02}.out"))
}

fn tmpdir(tag: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("curvefast-output-cmp-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Writes `f` again with another layout, its columns optionally edited.
fn rewrite(f: &OutFile, path: &Path, tab: bool, crlf: bool, edit: impl Fn(&str, usize, f64) -> f64, drop: &[&str]) {
    let keep: Vec<usize> = (1..f.names.len()).filter(|&i| !drop.contains(&f.names[i].as_str())).collect();
    let cols: Vec<OutColumn> =
        keep.iter().map(|&i| OutColumn { name: f.names[i].clone(), units: f.units[i].clone() }).collect();
    let header = OutHeader { crlf, ..OutHeader::new(&f.title, tab, FortranFormat::parse("ES12.5E2").unwrap()) };
    let mut w = OutWriter::create(path, &header, &cols).unwrap();
    for r in 0..f.rows() {
        let row: Vec<f64> = keep.iter().map(|&i| edit(&f.names[i], r, f.columns[i][r])).collect();
        w.write_row(f.time()[r], &row).unwrap();
    }
    w.finish().unwrap();
}

fn cli(args: &[&Path], extra: &[&str]) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_curvefast"))
        .arg("compare")
        .args(args)
        .args(extra)
        .output()
        .unwrap();
    (out.status.code().unwrap_or(-1), String::from_utf8_lossy(&out.stdout).into_owned())
}

#[test]
fn line_ends_and_padding_do_not_matter() {
    let d = tmpdir("layout");
    let f = OutFile::read(&reference(8)).unwrap();
    let lf_fixed = d.join("lf_fixed.out");
    rewrite(&f, &lf_fixed, false, false, |_, _, v| v, &[]);
    assert!(!std::fs::read(&lf_fixed).unwrap().contains(&b'\r'));
    let g = OutFile::read(&lf_fixed).unwrap();
    assert!(!g.tab_delimited && !g.crlf);
    let c = compare(&f, &g, &CompareOptions::default());
    assert!(c.passed(), "{}", c.summary());
    assert!(c.time.same_grid);
    assert!(c.channels.iter().all(|s| s.max_abs == 0.0), "{}", c.summary());
    let (code, out) = cli(&[&reference(8), &lf_fixed], &[]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("PASS"));
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn perturbed_and_missing_channels_fail() {
    let d = tmpdir("perturb");
    let f = OutFile::read(&reference(1)).unwrap();
    let col = f.column("RootMyc1").unwrap();
    let range = col.iter().cloned().fold(f64::NEG_INFINITY, f64::max) - col.iter().cloned().fold(f64::INFINITY, f64::min);
    // 2% of the range on every sample of RootMyc1: beyond 1% RMS, within 5% max.
    let perturbed = d.join("perturbed.out");
    rewrite(&f, &perturbed, true, true, |n, _, v| if n == "RootMyc1" { v + 0.02 * range } else { v }, &[]);
    let c = compare(&f, &OutFile::read(&perturbed).unwrap(), &CompareOptions::default());
    assert!(!c.passed());
    assert_eq!(c.worst()[0].name, "RootMyc1");
    assert!((c.worst()[0].rms_rel - 0.02).abs() < 1e-3, "{}", c.worst()[0].rms_rel);
    assert_eq!(c.failures(), 1);

    let (code, out) = cli(&[&reference(1), &perturbed], &[]);
    assert_eq!(code, 1, "{out}");
    assert!(out.contains("FAIL"));
    // Looser tolerances pass it; both spellings are accepted.
    assert_eq!(cli(&[&reference(1), &perturbed], &["--tol-rms", "3%"]).0, 0);
    assert_eq!(cli(&[&reference(1), &perturbed], &["--tol-rms", "0.03", "--tol-max", "0.05"]).0, 0);
    let (code, json) = cli(&[&reference(1), &perturbed], &["--json"]);
    assert_eq!(code, 1);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert_eq!(v["worst"][0], "RootMyc1");
    assert_eq!(v["passed"], false);

    let missing = d.join("missing.out");
    rewrite(&f, &missing, true, true, |_, _, v| v, &["TeetDefl", "RotTorq"]);
    let c = compare(&f, &OutFile::read(&missing).unwrap(), &CompareOptions::default());
    assert_eq!(c.missing, vec!["TeetDefl", "RotTorq"]);
    let (code, out) = cli(&[&reference(1), &missing], &[]);
    assert_eq!(code, 1);
    assert!(out.contains("missing in new file: TeetDefl, RotTorq"), "{out}");
    // The other way round they are extra channels, which do not fail.
    let (code, out) = cli(&[&missing, &reference(1)], &[]);
    assert_eq!(code, 0, "{out}");
    assert!(out.contains("extra in new file: TeetDefl, RotTorq"), "{out}");
    std::fs::remove_dir_all(&d).unwrap();
}

#[test]
fn unreadable_file_is_an_error() {
    let (code, _) = cli(&[&reference(1), Path::new("/nonexistent/x.out")], &[]);
    assert_eq!(code, 2);
    let (code, _) = cli(&[&reference(1), &reference(1)], &["--tol-rms", "abc"]);
    assert_eq!(code, 2);
}
