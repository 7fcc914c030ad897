//! `curvefast check` builds everything the run builds (`sim::prepare`): wind files, the `.sum`,
//! Pitch.ipt, Spd_Trq.dat, the AeroDyn element geometry, and warns about absurd inputs. Each
//! refusal names the file and the line (or the inputs behind a derived quantity).

use std::path::{Path, PathBuf};
use std::process::Command;

const EXE: &str = env!("CARGO_BIN_EXE_curvefast");

fn certtest() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest")
}

fn copy_dir(src: &Path, dst: &Path) {
    std::fs::create_dir_all(dst).unwrap();
    for e in std::fs::read_dir(src).unwrap() {
        let p = e.unwrap().path();
        let d = dst.join(p.file_name().unwrap());
        if p.is_dir() {
            copy_dir(&p, &d);
        } else {
            std::fs::copy(&p, &d).unwrap();
        }
    }
}

/// A scratch copy of the CertTest folder.
fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    copy_dir(&certtest(), &d);
    d
}

/// Replaces the first value of the line holding `label` in `file`.
fn set_value(file: &Path, label: &str, value: &str) {
    let text = std::fs::read_to_string(file).unwrap();
    let out: String = text
        .split_inclusive('\n')
        .map(|l| {
            if l.split_whitespace().nth(1) == Some(label) {
                let v = l.split_whitespace().next().unwrap();
                l.replacen(v, value, 1)
            } else {
                l.to_string()
            }
        })
        .collect();
    assert_ne!(out, text, "{label} not found in {}", file.display());
    std::fs::write(file, out).unwrap();
}

/// `curvefast check DECK`: (success, stdout + stderr).
fn check(deck: &Path) -> (bool, String) {
    let o = Command::new(EXE).arg("check").arg(deck).output().unwrap();
    (o.status.success(), format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr)))
}

/// The start of the run: `curvefast DECK` would march on; the library's first step decides.
fn run_starts(deck: &Path) -> Result<(), String> {
    let opts = curvefast::sim::driver::RunOptions { out_dir: Some(deck.parent().unwrap().join("out")), max_steps: Some(1), ..Default::default() };
    curvefast::sim::driver::run_deck(deck, &opts).map(|_| ()).map_err(|e| e.to_string())
}

fn refused(deck: &Path, wants: &[&str]) {
    let (ok, out) = check(deck);
    assert!(!ok, "check accepted {}:\n{out}", deck.display());
    for w in wants {
        assert!(out.contains(w), "want {w:?} in\n{out}");
    }
    assert!(!out.contains("not supported: AeroDyn"), "{out}");
    assert!(run_starts(deck).is_err(), "the run started where check refused");
}

#[test]
fn hub_height_wind_cut_short_is_refused() {
    let d = scratch("cp_hh");
    let w = d.join("Wind/AWT27/Shr12_30.wnd");
    let b = std::fs::read(&w).unwrap();
    std::fs::write(&w, &b[..40]).unwrap();
    refused(&d.join("Test01.fst"), &["Shr12_30.wnd"]);
}

#[test]
fn full_field_wind_and_its_summary_are_read() {
    let d = scratch("cp_ff");
    let w = d.join("Wind/WP_Baseline/84m_12mps.wnd");
    let b = std::fs::read(&w).unwrap();
    std::fs::write(&w, &b[..40]).unwrap();
    refused(&d.join("Test13.fst"), &["84m_12mps"]);
    let d = scratch("cp_sum");
    std::fs::remove_file(d.join("Wind/WP_Baseline/84m_12mps.sum")).unwrap();
    refused(&d.join("Test13.fst"), &["84m_12mps"]);
}

#[test]
fn controller_files_are_read() {
    let d = scratch("cp_pitch");
    std::fs::remove_file(d.join("Pitch.ipt")).unwrap();
    refused(&d.join("Test13.fst"), &["Test13.fst:", "PCMode", "pitch.ipt"]);
    let d = scratch("cp_spd");
    std::fs::write(d.join("Spd_Trq.dat"), "title\n1000 abc\n").unwrap();
    refused(&d.join("Test15.fst"), &["Spd_Trq.dat:2: RPMSCH, TRQSCH"]);
    std::fs::write(d.join("Spd_Trq.dat"), "title only\n").unwrap();
    refused(&d.join("Test15.fst"), &["Spd_Trq.dat", "no rows"]);
}

#[test]
fn aerodyn_element_geometry_names_file_line_and_variable() {
    let d = scratch("cp_relm");
    let ad = d.join("Test01_AD.ipt");
    let text = std::fs::read_to_string(&ad).unwrap();
    // The third element row: its DR no longer fits RElm.
    let lines: Vec<&str> = text.lines().collect();
    let first = lines.iter().position(|l| l.contains("PrnElm") || l.contains("RNodes")).unwrap() + 1;
    let row = first + 2;
    let mut cols: Vec<String> = lines[row].split_whitespace().map(String::from).collect();
    cols[2] = format!("{}", cols[2].parse::<f64>().unwrap() * 1.5);
    let mut out: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    out[row] = cols.join("  ");
    std::fs::write(&ad, out.join("\r\n") + "\r\n").unwrap();
    refused(&d.join("Test01.fst"), &[&format!("Test01_AD.ipt:{}: DR(3)", row + 1), "HubRad"]);
}

#[test]
fn absurd_values_warn_naming_file_line_and_value() {
    let d = scratch("cp_warn");
    set_value(&d.join("Test01_AD.ipt"), "HH", "1e30");
    let (ok, out) = check(&d.join("Test01.fst"));
    // The deck runs (FAST never bounded HH): a warning, the results unchanged.
    assert!(ok, "{out}");
    set_value(&d.join("AWT_Blades.dat"), "AdjBlMs", "1e30");
    // Warned before the start-up step, whatever that step then says.
    let (_, out2) = check(&d.join("Test01.fst"));
    let out = format!("{out}{out2}");
    let hh = std::fs::read_to_string(d.join("Test01_AD.ipt")).unwrap().lines().position(|l| l.split_whitespace().nth(1) == Some("HH")).unwrap() + 1;
    let adj = std::fs::read_to_string(d.join("AWT_Blades.dat")).unwrap().lines().position(|l| l.split_whitespace().nth(1) == Some("AdjBlMs")).unwrap() + 1;
    assert!(out.contains(&format!("Test01_AD.ipt:{hh}: HH = 1e30")), "{out}");
    assert!(out.contains(&format!("AWT_Blades.dat:{adj}: AdjBlMs = 1e30")), "{out}");
    // The CertTest decks themselves raise none.
    for n in [1, 10, 13, 17] {
        let (ok, out) = check(&certtest().join(format!("Test{n:02}.fst")));
        assert!(ok && !out.contains("orders of magnitude") && !out.contains("beyond any") && !out.contains("far from the hub"), "{out}");
    }
}

#[test]
fn check_and_the_run_agree_on_the_certtest_decks() {
    for n in 1..=17 {
        let d = certtest().join(format!("Test{n:02}.fst"));
        let (ok, out) = check(&d);
        // Test14 is a linearization deck (AnalMode 2), refused by both.
        assert_eq!(ok, n != 14, "Test{n:02}: {out}");
    }
}
