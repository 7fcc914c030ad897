//! Every CertTest deck of FAST v7.00.01a reads and validates as FAST accepts it.

use std::path::{Path, PathBuf};

use curvefast::input::blade::BladeFile;
use curvefast::input::fst::PrimaryFile;
use curvefast::input::paths;
use curvefast::input::tower::TowerFile;

fn deck(n: u32) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("legacy_inputs/fast-v7.00.01a-certtest/Test{n:02}.fst"))
}

#[test]
fn primary_tower_blade_files_of_all_17_decks() {
    for n in 1..=17 {
        let p = PrimaryFile::read(&deck(n)).unwrap_or_else(|e| panic!("Test{n:02}: {e}"));
        let tw = paths::resolve(&p.path, p.line_of("TwrFile").unwrap(), "TwrFile", &p.TwrFile).unwrap();
        let t = TowerFile::read_for(&tw, p.ADAMSPrep).unwrap_or_else(|e| panic!("Test{n:02}: {e}"));
        assert!(t.NTwInpSt >= 1);
        for (k, f) in p.BldFile.iter().enumerate() {
            let bp = paths::resolve(&p.path, p.line_of(&format!("BldFile({})", k + 1)).unwrap(), "BldFile", f).unwrap();
            let b = BladeFile::read_for(&bp, p.ADAMSPrep).unwrap_or_else(|e| panic!("Test{n:02}: {e}"));
            assert_eq!(b.stations.len(), b.NBlInpSt);
        }
    }
}

#[test]
fn all_17_decks_load_and_validate() {
    use curvefast::input::deck::Deck;
    for n in 1..=17 {
        let d = Deck::load(&deck(n)).unwrap_or_else(|e| panic!("Test{n:02}: {e}"));
        let p = &d.primary;
        assert_eq!(d.blades.len(), p.NumBl, "Test{n:02}");
        assert_eq!(d.furl.is_some(), p.Furling, "Test{n:02}");
        assert_eq!(d.platform.is_some(), p.PtfmModel != 0, "Test{n:02}");
        assert_eq!(d.linear.is_some(), p.AnalMode == 2, "Test{n:02}");
        // Every CertTest deck asks for an ADAMS model, so all table columns are read.
        assert!(d.tower.stations.iter().all(|s| s.adams.is_some()), "Test{n:02}");
        assert!(d.blades.iter().all(|b| b.stations.iter().all(|s| s.adams.is_some())), "Test{n:02}");
        if p.AnalMode == 1 {
            assert!(!p.OutList.is_empty(), "Test{n:02}");
        }
    }
}

#[test]
fn known_deck_traps() {
    use curvefast::input::deck::Deck;
    // Test03: an output-list line with a quoted list glued to its description.
    let d = Deck::load(&deck(3)).unwrap();
    let names: Vec<&str> = d.out_list().map(|(n, _)| n).collect();
    assert!(names.windows(3).any(|w| w == ["NacYaw", "NacYawV", "NacYawA"]), "{names:?}");
    // Test14: ADAMSFile glued to its label, linearization file read.
    let d = Deck::load(&deck(14)).unwrap();
    assert_eq!(d.primary.ADAMSFile, "Baseline_ADAMS_LIN.dat");
    assert!(d.linear.is_some());
    // Test09/10 name a missing UAE_Linear.dat, unread with AnalMode 1.
    for n in [9, 10] {
        let d = Deck::load(&deck(n)).unwrap();
        assert_eq!(d.primary.LinFile, "UAE_Linear.dat");
        assert!(d.linear.is_none());
    }
}

#[test]
fn check_subcommand_accepts_a_certtest_deck() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_curvefast"))
        .args(["check", deck(13).to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("deck OK"), "{text}");
    assert!(text.contains("NumBl 3"), "{text}");
}

#[test]
fn check_subcommand_rejects_a_bad_deck() {
    let dir = std::env::temp_dir().join(format!("cf_readers_check_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = std::fs::read_to_string(deck(13)).unwrap().replacen("   2        NumBl", "   4        NumBl", 1);
    let text = if text.contains("   4        NumBl") { text } else { text.replacen("   3        NumBl", "   4        NumBl", 1) };
    let bad = dir.join("Bad.fst");
    std::fs::write(&bad, text).unwrap();
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_curvefast")).args(["check", bad.to_str().unwrap()]).output().unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("Bad.fst:9: NumBl must be either 2 or 3, found 4"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn curvefast_blade_file_keeps_its_extension_section() {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/curvefem/WP_Baseline_CurveFAST_Blade.dat");
    let b = BladeFile::read(&p).unwrap();
    let ext = b.curve_ext.expect("extension section");
    assert!(ext.header.contains("BLADE TORSION AND FINITE-ELEMENT MODE SHAPES"));
    assert_eq!(ext.header_line, 56);
    assert_eq!(ext.lines[0].0, 57);
    assert!(ext.lines[0].1.contains("BldTrDmp"));
}

#[test]
fn echo_file_written_when_echo_is_true() {
    use curvefast::input::deck::Deck;
    let tmp = std::env::temp_dir().join(format!("cf_readers_echo_{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let dir = deck(1).parent().unwrap().to_path_buf();
    let text = std::fs::read_to_string(deck(1)).unwrap().replacen("False       Echo", "True        Echo", 1);
    // File names made absolute so that the copy finds the deck's files.
    let text = text
        .replace("\"AWT_Tower.dat\"", &format!("\"{}\"", dir.join("AWT_Tower.dat").display()))
        .replace("\"AWT_Blades.dat\"", &format!("\"{}\"", dir.join("AWT_Blades.dat").display()))
        .replace("\"Test01_AD.ipt\"", &format!("\"{}\"", dir.join("Test01_AD.ipt").display()));
    let fst = tmp.join("Echo01.fst");
    std::fs::write(&fst, text).unwrap();
    let d = Deck::load(&fst).unwrap();
    let written = d.write_echo().unwrap().unwrap();
    assert_eq!(written, tmp.join("Echo01.ech"));
    let e = std::fs::read_to_string(&written).unwrap();
    assert!(e.contains("Turbine input data from file"), "{e}");
    assert!(e.lines().any(|l| l.starts_with("   4.0000E-03  DT")), "{e}");
    assert!(e.lines().any(|l| l.starts_with("            T  Echo")), "{e}");
    assert!(e.contains("Blade 1 input data from file"));
    std::fs::remove_dir_all(&tmp).ok();
}
