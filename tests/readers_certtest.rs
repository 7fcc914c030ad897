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
