//! Issue 6 audit, bad input: every variable of the CurveFAST blade-file section, spoiled in a
//! copy of a CurveFEM-written blade file, is refused by the deck's turbine build with an error
//! that names the file, the 1-based line of the spoiled value and the variable; so are a
//! spoiled TorsDOF line in the primary file and an FE table that is not at the AeroDyn nodes.

mod curve_dyn_support;
use curve_dyn_support::*;

use std::path::PathBuf;

fn tmp_dir() -> PathBuf {
    let d = std::env::temp_dir().join(format!("curve_audit_bad_input_{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn lines() -> Vec<String> {
    std::fs::read_to_string(data("WP_Straight_CurveFAST_Blade.dat")).unwrap().lines().map(str::to_string).collect()
}

/// 0-based index of the line whose label is `var`.
fn at(l: &[String], var: &str) -> usize {
    l.iter().position(|s| s.split_whitespace().nth(1) == Some(var)).unwrap_or_else(|| panic!("no {var} line"))
}

/// The error of building the Test13 turbine with every blade read from `text`.
fn error_of(name: &str, text: &[String]) -> String {
    let path = tmp_dir().join(name);
    std::fs::write(&path, text.join("\r\n")).unwrap();
    let deck = test13();
    match curvefast::input::blade::BladeFile::read(&path) {
        Err(e) => e.to_string(),
        Ok(bf) => {
            let mut p = deck.primary.clone();
            vacuum(&mut p);
            match turbine_with_blade(&deck, &bf, p) {
                Ok(_) => panic!("{name}: accepted"),
                Err(e) => e.to_string(),
            }
        }
    }
}

fn replace_value(l: &mut [String], i: usize, value: &str) {
    let v = l[i].split_whitespace().next().unwrap().to_string();
    l[i] = l[i].replacen(&v, value, 1);
}

#[test]
fn every_section_variable_is_named_with_its_line() {
    let kinds = [
        ("BldTrDmp", "real"),
        ("TrStTunr", "real"),
        ("UseFEModes", "logical"),
        ("SweepAero", "logical"),
        ("SwpMassCor", "logical"),
        ("FreqBF1", "real"),
        ("FreqBF2", "real"),
        ("FreqBE1", "real"),
        ("FreqBT1", "real"),
        ("NFENodes", "integer"),
    ];
    for (var, kind) in kinds {
        let mut l = lines();
        let i = at(&l, var);
        replace_value(&mut l, i, "abc");
        let e = error_of(&format!("Bad_{var}.dat"), &l);
        let want = format!("Bad_{var}.dat:{}: {var} ({kind}) expected, found \"abc\"", i + 1);
        assert!(e.ends_with(&want), "{var}: {e}\n  wanted ...{want}");
    }
    // frequencies must be positive, with the line named
    for var in ["FreqBF1", "FreqBT1"] {
        let mut l = lines();
        let i = at(&l, var);
        replace_value(&mut l, i, "0.0");
        let e = error_of(&format!("Zero_{var}.dat"), &l);
        assert!(e.contains(&format!("Zero_{var}.dat:{}: {var} must be positive", i + 1)), "{e}");
    }
    let mut l = lines();
    let i = at(&l, "NFENodes");
    replace_value(&mut l, i, "0");
    let e = error_of("Zero_NFENodes.dat", &l);
    assert!(e.contains(&format!("Zero_NFENodes.dat:{}: NFENodes must be at least 1", i + 1)), "{e}");
}

#[test]
fn fe_table_rows_are_named_with_their_line() {
    let base = lines();
    let first = at(&base, "NFENodes") + 3; // after the column names and units
    // a non-number in row 4
    let mut l = base.clone();
    l[first + 3] = l[first + 3].replacen("E-0", "X-0", 1);
    let e = error_of("Bad_row.dat", &l);
    assert!(e.contains(&format!("Bad_row.dat:{}: RNodeFE(4)", first + 4)), "{e}");
    // a short row 2
    let mut l = base.clone();
    l[first + 1] = l[first + 1].split_whitespace().take(7).collect::<Vec<_>>().join("  ");
    let e = error_of("Short_row.dat", &l);
    assert!(e.contains(&format!("Short_row.dat:{}: RNodeFE(2) (25 values) expected, found 7", first + 2)), "{e}");
    // rows out of order
    let mut l = base.clone();
    l.swap(first + 5, first + 6);
    let e = error_of("Order.dat", &l);
    assert!(e.contains(&format!("Order.dat:{}: RNodeFE(7) must increase down the table", first + 7)), "{e}");
    // the file ends before the table does
    let mut l = base.clone();
    l.truncate(first + 10);
    let e = error_of("Cut.dat", &l);
    assert!(e.contains("Cut.dat:") && e.contains("RNodeFE(11) expected, found end of file"), "{e}");
    // one row too many (17 for 15 analysis nodes plus the tip): NFENodes named on its line
    let mut l = base.clone();
    let n = at(&l, "NFENodes");
    replace_value(&mut l, n, "17");
    let last = l[first + 15].clone();
    let extra = last.replacen("35.00000", "36.00000", 1);
    l.insert(first + 16, extra);
    let e = error_of("Long.dat", &l);
    assert!(e.contains(&format!("Long.dat:{}: NFENodes the FE nodes must be the 15 AeroDyn analysis nodes plus the tip (16 rows", n + 1)) && e.ends_with("found 17"), "{e}");
    // the tip row away from TipRad
    let mut l = base.clone();
    l[first + 15] = l[first + 15].replacen("35.00000", "34.90000", 1);
    let e = error_of("Tip.dat", &l);
    assert!(e.contains(&format!("Tip.dat:{}: RNodeFE(16)", first + 16)) && e.contains("TipRad = 35"), "{e}");
}

#[test]
fn spoiled_torsdof_line_is_named() {
    let src = root().join("legacy_inputs/fast-v7.00.01a-certtest");
    let text = std::fs::read_to_string(src.join("Test13.fst")).unwrap();
    let mut l: Vec<String> = text.lines().map(str::to_string).collect();
    let e = l.iter().position(|s| s.split_whitespace().nth(1) == Some("EdgeDOF")).unwrap();
    l.insert(e + 1, "maybe       TorsDOF     - First torsional blade mode DOF (flag)".into());
    let path = tmp_dir().join("TorsDOF.fst");
    std::fs::write(&path, l.join("\r\n")).unwrap();
    let msg = curvefast::input::fst::PrimaryFile::read(&path).err().expect("a spoiled TorsDOF is refused").to_string();
    assert!(msg.contains(&format!(":{}: TorsDOF (logical) expected, found \"maybe\"", e + 2)), "{msg}");
}
