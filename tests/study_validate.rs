//! Study files are checked whole before any case runs, also for `--list` and `--slurm`:
//! unknown `[set]` variables, columns, files and channels, bad values, missing wind files,
//! `discard` past TMax, malformed speeds and a missing `base`, each named by file, line and key.

use std::path::PathBuf;
use std::process::Command;

mod study_support;
use study_support::{scratch, test13_study as study, write_study, VARY, WIND};

const EXE: &str = env!("CARGO_BIN_EXE_curvefast");

/// `curvefast study FILE ARGS` on the study text: (success, stderr, the study file).
fn run(name: &str, text: &str, args: &[&str]) -> (bool, String, PathBuf) {
    let dir = scratch(name);
    let file = write_study(&dir, text);
    let o = Command::new(EXE).arg("study").arg(&file).args(args).output().unwrap();
    (o.status.success(), String::from_utf8_lossy(&o.stderr).to_string(), dir)
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

/// Refused with `s.toml:LINE: KEY` for `--list` and `--slurm`, and no case folder written.
fn refused(name: &str, text: &str, line_needle: Option<&str>, key: &str, also: &str) {
    for args in [&["--list"][..], &["--slurm"][..]] {
        let (ok, err, dir) = run(name, text, args);
        assert!(!ok, "{name} {args:?} passed");
        let at = match line_needle {
            Some(n) => format!("s.toml:{}: {key}", line_of(text, n)),
            None => format!("s.toml: {key}"),
        };
        assert!(err.contains(&at) && err.contains(also), "{name} {args:?}: want {at:?} and {also:?} in\n{err}");
        assert!(!err.contains("untagged") && !err.contains("Raw") && !err.contains("variant"), "{err}");
        assert!(!dir.join("s-runs/cases").exists() && !dir.join("s-runs/slurm").exists(), "{name}: cases written");
    }
}

#[test]
fn a_good_study_lists_its_cases() {
    let (ok, err, _) = run("sv_good", &study("", "", WIND, VARY, "RootMyc1"), &["--list"]);
    assert!(ok, "{err}");
}

#[test]
fn unknown_set_variable() {
    refused("sv_set", &study("", "NoSuchVar = 3", WIND, VARY, "RootMyc1"), Some("NoSuchVar"), "NoSuchVar", "is not a variable");
}

#[test]
fn bad_set_value() {
    refused("sv_tmax", &study("", "", WIND, VARY, "RootMyc1").replace("TMax = 6.0", "TMax = \"abc\""), Some("TMax"), "TMax", "\"abc\"");
}

#[test]
fn unknown_column_and_file() {
    refused("sv_col", &study("", "", WIND, "file = \"blade\"\ncolumn = \"NoColumn\"", "RootMyc1"), Some("[[vary]]"), "vary", "NoColumn");
    refused("sv_file", &study("", "", WIND, "file = \"nosuch.dat\"\ncolumn = \"BMassDen\"", "RootMyc1"), Some("[[vary]]"), "file", "nosuch.dat");
}

#[test]
fn unknown_channel() {
    refused("sv_chan", &study("", "", WIND, VARY, "NoSuchChannel"), Some("NoSuchChannel"), "name", "not an output channel");
}

#[test]
fn missing_wind_file() {
    refused("sv_wind", &study("", "", "speeds = [8, 14]\nfiles = \"wind_{speed}.hh\"", VARY, "RootMyc1"), Some("files ="), "files", "does not exist");
}

#[test]
fn discard_past_tmax() {
    refused("sv_discard", &study("discard = 10.0", "", WIND, VARY, "RootMyc1"), Some("discard"), "discard", "TMax = 6");
}

#[test]
fn speeds_of_the_wrong_type() {
    refused("sv_speeds", &study("", "", "speeds = \"twelve\"\nsteady = true", VARY, "RootMyc1"), Some("speeds"), "speeds", "must be a list of wind speeds");
}

#[test]
fn missing_base() {
    let t = study("", "", WIND, VARY, "RootMyc1");
    let t: String = t.lines().skip(1).map(|l| format!("{l}\n")).collect();
    refused("sv_base", &t, None, "base", "is missing");
}
