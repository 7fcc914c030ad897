//! The NREL 5 MW deck (FAST v7.02) unchanged, and its cases against FAST v7.02 built from
//! source (regression/fast-v7.02-nrel5mw/). The deck is not in this repository: it is looked
//! for in the shared data (sim::nrel5mw::find_deck); without it these tests say so loudly and
//! check nothing else.

use std::path::{Path, PathBuf};

use curvefast::input::deck::Deck;
use curvefast::input::fst::DeckRevision;
use curvefast::output::out_file::OutFile;
use curvefast::post::compare::{compare, CompareOptions};
use curvefast::sim::driver::{run_deck, RunOptions};
use curvefast::sim::nrel5mw;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn deck() -> Option<PathBuf> {
    let d = nrel5mw::find_deck(&root());
    if d.is_none() {
        let looked: Vec<String> = nrel5mw::deck_candidates(&root()).iter().map(|p| p.display().to_string()).collect();
        eprintln!("\n*** NREL 5 MW deck not found (looked in {}): the 5 MW checks were SKIPPED ***\n", looked.join(", "));
    }
    d
}

fn scratch(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("curvefast-5mw-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn latin1(p: &Path) -> String {
    std::fs::read(p).unwrap().iter().map(|&b| b as char).collect()
}

/// As published, the deck stops at its WindFile (a file on drive L:), named with file and line;
/// with only that path changed it reads whole, as FAST v7.02's layout.
#[test]
fn deck_unchanged_but_for_the_wind_file() {
    let Some(d) = deck() else { return };
    let e = Deck::load(&d.join(nrel5mw::PRIMARY)).unwrap_err().to_string();
    assert!(e.starts_with("NRELOffshrBsline5MW_AeroDyn.ipt:10: WindFile \"L:\\") || e.contains("NRELOffshrBsline5MW_AeroDyn.ipt:10: WindFile"), "{e}");
    assert!(e.contains("names a file on drive L:"), "{e}");

    let dir = scratch("wind");
    curvefast::input::paths::copy_tree(&d, &dir).unwrap();
    std::fs::copy(root().join("regression/fast-v7.02-nrel5mw/inputs/steady12.hh"), dir.join("steady12.hh")).unwrap();
    let ad = dir.join("NRELOffshrBsline5MW_AeroDyn.ipt");
    let text = latin1(&ad);
    let start = text.find("\"L:").unwrap();
    let end = start + 1 + text[start + 1..].find('"').unwrap() + 1;
    let edited = format!("{}\"steady12.hh\"{}", &text[..start], &text[end..]);
    std::fs::write(&ad, edited.chars().map(|c| c as u8).collect::<Vec<u8>>()).unwrap();
    let deck = Deck::load(&dir.join(nrel5mw::PRIMARY)).unwrap();
    assert_eq!(deck.primary.revision, DeckRevision::V702);
    assert_eq!(deck.primary.OutFileFmt, curvefast::input::fst::OutFileFmt::Text);
    // DU25_A17.dat's repeated -13 deg row was dropped: one row fewer than lines.
    let du25 = deck.aerodyn.as_ref().unwrap().airfoils.iter().find(|a| a.path.ends_with("DU25_A17.dat")).unwrap();
    assert_eq!(du25.AL.iter().filter(|&&a| (a.to_degrees() + 13.0).abs() < 1e-9).count(), 1);
    std::fs::remove_dir_all(&dir).ok();
}

/// The 8 m/s case (built-in controllers) against FAST v7.02 within 1% RMS / 5% max of range.
#[test]
fn steady8_matches_fast_v702() {
    let Some(d) = deck() else { return };
    let dir = scratch("steady8");
    let refs = root().join("regression/fast-v7.02-nrel5mw");
    let fst = nrel5mw::prepare(&d, &refs.join("inputs"), "steady8", &dir).unwrap();
    let o = run_deck(&fst, &RunOptions::default()).unwrap();
    let c = compare(&OutFile::read(&refs.join("5MW_steady8.out")).unwrap(), &OutFile::read(&o.out_file).unwrap(), &CompareOptions::default());
    std::fs::remove_dir_all(&dir).ok();
    assert!(c.passed(), "{}", c.summary());
}
