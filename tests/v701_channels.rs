//! The 453 output channels FAST v7.01 added, computed on the NREL 5 MW deck against FAST
//! v7.02.00b built from source (regression/fast-v7.02-nrel5mw-v701/): three cases, each the
//! gust case with nine blade and nine tower gages and a third of the channels as its OutList
//! (sim::nrel5mw::prepare_v701_channels). Every channel is held to the scoreboard's 1% RMS /
//! 5% max of range, with one exception stated where it applies ([`AXIAL_FLOOR`]). The deck
//! is not in this repository: without it these tests say so loudly and check nothing else.
//!
//! `QD2_Yaw` (the stiff yaw spring's acceleration) is the closest call: 0.70% RMS / 3.7% max
//! in part 3. That is FAST's own reproducibility: the local FAST v7.02 build run twice on the
//! same deck differs by up to 2.2% RMS / 16% max of range on it (README, "FAST v7.01/v7.02
//! decks"); the output decimation (DecFact 20) changes nothing in either program.

use std::path::PathBuf;

use curvefast::output::out_file::OutFile;
use curvefast::post::compare::{compare, CompareOptions};
use curvefast::sim::driver::{run_deck, RunOptions};
use curvefast::sim::nrel5mw;

/// The normalising floor (m) of the axial deflections `Spn<N>TDzb<K>` and `TwHt<N>TDzt`:
/// each is the difference of two positions of up to 90 m that FAST holds in single precision
/// (resolution 6e-8 of the position, 5e-6 m at the tower top); at the innermost gages the
/// whole deflection (1e-7..1e-5 m) is of that size, and the 1e-6 m default floor would judge
/// FAST's rounding.
const AXIAL_FLOOR: f64 = 5e-5;

fn axial(name: &str) -> bool {
    let u = name.to_ascii_uppercase();
    (u.starts_with("SPN") && u[4..].starts_with("TDZB")) || (u.starts_with("TWHT") && u.ends_with("TDZT"))
}

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn part_matches_fast_v702(part: usize) {
    let Some(d) = nrel5mw::find_deck(&root()) else {
        let looked: Vec<String> = nrel5mw::deck_candidates(&root()).iter().map(|p| p.display().to_string()).collect();
        eprintln!("\n*** NREL 5 MW deck not found (looked in {}): the v7.01 channel checks were SKIPPED ***\n", looked.join(", "));
        return;
    };
    let dir = std::env::temp_dir().join(format!("curvefast-v701ch{}-{}", part + 1, std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let inputs = root().join("regression/fast-v7.02-nrel5mw/inputs");
    let fst = nrel5mw::prepare_v701_channels(&d, &inputs, part, &dir).unwrap();
    let reference = root().join(format!("regression/fast-v7.02-nrel5mw-v701/5MW_v701ch{}.out", part + 1));
    assert!(reference.is_file(), "no reference {}; the case is prepared at {}", reference.display(), fst.display());
    let o = run_deck(&fst, &RunOptions::default()).unwrap();
    let r = OutFile::read(&reference).unwrap();
    let n = OutFile::read(&o.out_file).unwrap();
    let c = compare(&r, &n, &CompareOptions::default());
    std::fs::remove_dir_all(&dir).ok();
    // every channel of the part is in the reference, with FAST v7.02's units
    let names = nrel5mw::v701_channel_part(part);
    for name in &names {
        assert!(r.names.iter().any(|x| x.eq_ignore_ascii_case(name)), "{name} not in {}", reference.display());
    }
    assert_eq!(c.channels.iter().filter(|s| !s.name.eq_ignore_ascii_case("time")).count(), names.len(), "{}", c.summary());
    for s in &c.channels {
        assert!(s.new_units.is_none(), "{}: units {} here, {} in FAST v7.02", s.name, s.new_units.as_deref().unwrap_or(""), s.units);
    }
    let floored = compare(&r, &n, &CompareOptions { floor_abs: AXIAL_FLOOR, ..CompareOptions::default() });
    assert!(c.missing.is_empty() && c.problems.is_empty() && c.time.not_covered == 0, "{}", c.summary());
    let mut failed = Vec::new();
    for (i, s) in c.channels.iter().enumerate() {
        let ok = if axial(&s.name) {
            floored.channels[i].pass
        } else {
            s.pass
        };
        if !ok {
            failed.push(format!("{} RMS {:.2}% max {:.2}%", s.name, 100.0 * s.rms_rel, 100.0 * s.max_rel));
        }
    }
    assert!(failed.is_empty(), "beyond tolerance: {}\n{}", failed.join("; "), c.summary());
}

#[test]
fn v701_channels_part1() {
    part_matches_fast_v702(0);
}

#[test]
fn v701_channels_part2() {
    part_matches_fast_v702(1);
}

#[test]
fn v701_channels_part3() {
    part_matches_fast_v702(2);
}
