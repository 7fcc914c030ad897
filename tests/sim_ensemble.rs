//! Perturbed runs and ensembles (sim::driver::Perturbation, sim::ensemble) on CertTest 01, a
//! non-chaotic deck: a 1e-9 perturbation changes the run, and only by about that much.

use std::path::PathBuf;

use curvefast::output::out_file::OutFile;
use curvefast::post::compare::{compare, CompareOptions};
use curvefast::sim::driver::{run_deck, Perturbation, RunOptions};
use curvefast::sim::ensemble::{run_ensemble, EnsembleOptions, PerturbWhat};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A scratch copy of the CertTest decks, so that runs never write into the source tree.
fn scratch(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("curvefast-ensemble-{tag}-{}", std::process::id()));
    curvefast::input::paths::copy_tree(&root().join("legacy_inputs/fast-v7.00.01a-certtest"), &dir).unwrap();
    dir
}

#[test]
fn a_tiny_perturbation_changes_test01_by_a_tiny_amount() {
    let dir = scratch("pair");
    let deck = dir.join("Test01.fst");
    let run = |p: Perturbation, keep: bool, out: &str| run_deck(&deck, &RunOptions { out_dir: Some(dir.join(out)), perturbation: p, keep_series: keep, ..Default::default() }).unwrap();
    let plain = run(Perturbation::default(), false, "plain");
    assert!(plain.series.is_none());
    let base = run(Perturbation::default(), true, "base");
    // Keeping the series does not change the file.
    let (a, b) = (OutFile::read(&plain.out_file).unwrap(), OutFile::read(&base.out_file).unwrap());
    assert_eq!((&a.names, &a.columns), (&b.names, &b.columns));
    let s0 = base.series.unwrap();
    assert_eq!(s0.names, b.names);
    assert_eq!(s0.columns[0].len(), b.columns[0].len());

    for p in [Perturbation { rot_speed_rel: 1e-9, azimuth: 0.0 }, Perturbation { rot_speed_rel: 0.0, azimuth: 1e-9 }] {
        let s1 = run(p, true, "member").series.unwrap();
        let c = compare(&s0, &s1, &CompareOptions::default());
        assert!(c.passed(), "{p:?}: {}", c.summary());
        let moved = c.channels.iter().filter(|ch| ch.max_abs > 0.0).count();
        assert!(moved > c.channels.len() / 2, "{p:?}: only {moved} channels moved");
        for ch in &c.channels {
            assert!(ch.rms_rel < 1e-4 && ch.max_rel < 1e-3, "{p:?}: {} moved {} RMS / {} max of range", ch.name, ch.rms_rel, ch.max_rel);
        }
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn test01_ensemble_passes_and_stays_together() {
    let dir = scratch("ens");
    let reference = OutFile::read(&root().join("regression/fast-v7.00.01a/Test01.out")).unwrap();
    let opts = EnsembleOptions { members: 2, ..Default::default() };
    assert_eq!(opts.what, PerturbWhat::Azimuth);
    let e = run_ensemble(&dir.join("Test01.fst"), Some(&reference), &dir.join("out"), &opts).unwrap();
    let base = e.base.as_ref().unwrap();
    assert!(base.pass);
    assert_eq!(e.members.len(), 2);
    assert_eq!(e.members_passing(), 2);
    // The members score as the unperturbed run does, to far below the tolerance.
    for m in &e.members {
        assert!((m.rms - base.rms).abs() < 1e-5 && (m.max - base.max).abs() < 1e-4, "{m:?} vs {base:?}");
    }
    // Three runs, three pairs: apart, but by much less than 1e-4 of range.
    assert!(e.pair_rms.min > 0.0 && e.pair_rms.max < 1e-4, "{:?}", e.pair_rms);
    assert!(e.chaotic(1e-4).is_empty());
    assert_eq!(e.channels.len(), reference.names.len() - 1);
    let ch = e.channels.iter().find(|c| c.name == base.rms_channel).unwrap();
    assert_eq!(ch.base_ref_rms, Some(base.rms));
    std::fs::remove_dir_all(&dir).ok();
}
