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
