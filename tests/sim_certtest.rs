//! CertTest decks run end to end and compared with FAST v7.00.01a's own outputs
//! (regression/fast-v7.00.01a/) within 1% RMS / 5% max of each channel's range: the decks
//! that pass and run quickly enough for CI.

use std::path::{Path, PathBuf};

use curvefast::output::out_file::OutFile;
use curvefast::post::compare::{compare, CompareOptions};
use curvefast::sim::driver::{run_deck, RunOptions};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Copies the CertTest tree to a scratch directory so that runs never write into the source tree.
fn scratch(tag: &str) -> PathBuf {
    fn copy(from: &Path, to: &Path) {
        std::fs::create_dir_all(to).unwrap();
        for e in std::fs::read_dir(from).unwrap() {
            let e = e.unwrap();
            let dest = to.join(e.file_name());
            if e.file_type().unwrap().is_dir() {
                copy(&e.path(), &dest);
            } else {
                std::fs::copy(e.path(), dest).unwrap();
            }
        }
    }
    let dir = std::env::temp_dir().join(format!("curvefast-sim-certtest-{tag}-{}", std::process::id()));
    copy(&root().join("legacy_inputs/fast-v7.00.01a-certtest"), &dir);
    dir
}

fn check(test: &str) {
    let dir = scratch(test);
    let outcome = run_deck(&dir.join(format!("{test}.fst")), &RunOptions::default()).unwrap();
    let reference = OutFile::read(&root().join(format!("regression/fast-v7.00.01a/{test}.out"))).unwrap();
    let new = OutFile::read(&outcome.out_file).unwrap();
    let c = compare(&reference, &new, &CompareOptions::default());
    let worst: Vec<String> =
        c.worst().iter().take(5).map(|s| format!("{} RMS {:.3}% max {:.3}%", s.name, 100.0 * s.rms_rel, 100.0 * s.max_rel)).collect();
    std::fs::remove_dir_all(&dir).ok();
    assert!(c.passed(), "{test}: {}\nworst: {}", c.summary(), worst.join("; "));
}

#[test]
fn test10_uae_phase_vi_no_dofs_ramped_wind() {
    check("Test10");
}

#[test]
fn test01_awt27_many_dofs_teeter_fixed_yaw_error() {
    check("Test01");
}

#[test]
fn test11_windpact_pitch_failure() {
    check("Test11");
}

#[test]
fn test15_swrt_free_yaw_rotor_and_tail_furl_tail_fin() {
    check("Test15");
}

#[test]
fn test14_linearization_is_reported_unsupported() {
    let dir = scratch("Test14");
    let e = run_deck(&dir.join("Test14.fst"), &RunOptions::default()).unwrap_err();
    std::fs::remove_dir_all(&dir).ok();
    assert!(matches!(e, curvefast::Error::Unsupported(_)) && e.to_string().contains("AnalMode"), "{e}");
}
