//! Mutated inputs never panic the AeroDyn-side readers: they return a value or an error.

use std::path::{Path, PathBuf};

use proptest::prelude::*;

use curvefast::input::aerodyn::AeroDynInput;
use curvefast::input::airfoil::{AirfoilFile, AirfoilOptions};
use curvefast::input::ff_wind::{BladedSummary, FullFieldWind};
use curvefast::input::grammar::SourceFile;
use curvefast::input::hh_wind::HubHeightWind;

fn certtest() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest")
}

fn bytes(rel: &str) -> Vec<u8> {
    std::fs::read(certtest().join(rel)).unwrap()
}

/// Applies edits (position, byte) and a truncation to a byte buffer.
fn mutate(mut b: Vec<u8>, edits: &[(usize, u8)], cut: usize) -> Vec<u8> {
    if !b.is_empty() {
        for &(at, v) in edits {
            let n = b.len();
            b[at % n] = v;
        }
    }
    let keep = b.len() - cut.min(b.len());
    b.truncate(keep);
    b
}

/// Bytes that matter to a text reader: digits, signs, letters, separators, line ends.
fn text_byte() -> impl Strategy<Value = u8> {
    prop_oneof![
        Just(b'\n'),
        Just(b' '),
        Just(b','),
        Just(b'"'),
        Just(b'!'),
        Just(b'-'),
        Just(b'.'),
        Just(b'E'),
        Just(b'/'),
        b'0'..=b'9',
        b'A'..=b'Z',
        any::<u8>(),
    ]
}

fn edits() -> impl Strategy<Value = Vec<(usize, u8)>> {
    prop::collection::vec((any::<usize>(), text_byte()), 0..6)
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 48, ..ProptestConfig::default() })]

    #[test]
    fn aerodyn_mutated(e in edits(), cut in prop_oneof![Just(0usize), 0usize..3000]) {
        let b = mutate(bytes("Test15_AD.ipt"), &e, cut);
        let src = SourceFile::from_bytes(&certtest().join("Test15_AD.ipt"), &b);
        let _ = AeroDynInput::parse(&src);
    }

    #[test]
    fn airfoil_mutated(e in edits(), cut in prop_oneof![Just(0usize), 0usize..4000], cm in any::<bool>(), ds in any::<bool>()) {
        let b = mutate(bytes("AeroData/SWRT/SH3052Mod_AllRe_Hanley.dat"), &e, cut);
        let src = SourceFile::from_bytes(Path::new("foil.dat"), &b);
        let _ = AirfoilFile::parse(&src, AirfoilOptions { use_cm: cm, dstall: ds });
    }

    #[test]
    fn hub_height_mutated(e in edits(), cut in prop_oneof![Just(0usize), 0usize..9000]) {
        let b = mutate(bytes("Wind/WP_Baseline/ECD_00PR.wnd"), &e, cut);
        let _ = HubHeightWind::parse(&SourceFile::from_bytes(Path::new("w.wnd"), &b));
    }

    #[test]
    fn summary_mutated(e in edits(), cut in prop_oneof![Just(0usize), 0usize..8000]) {
        let b = mutate(bytes("Wind/AWT27/42m_12mps.sum"), &e, cut);
        let _ = BladedSummary::parse(&SourceFile::from_bytes(Path::new("w.sum"), &b));
    }

    #[test]
    fn bladed_binary_mutated(e in prop::collection::vec((0usize..200, any::<u8>()), 0..8), cut in prop_oneof![Just(0usize), 0usize..320000]) {
        let sum = BladedSummary::read(&certtest().join("Wind/AWT27/42m_12mps.sum")).unwrap();
        let b = mutate(bytes("Wind/AWT27/42m_12mps.wnd"), &e, cut);
        let _ = FullFieldWind::parse_bladed(Path::new("w.wnd"), &b, &sum, Path::new("w.sum"));
    }

    #[test]
    fn turbsim_binary_garbage(b in prop::collection::vec(any::<u8>(), 0..400), head in 0usize..3) {
        // Start from a plausible header so parsing reaches the data loops sometimes.
        let mut v: Vec<u8> = vec![7, 0];
        for n in [2i32, 2, head as i32, 2] { v.extend_from_slice(&n.to_le_bytes()); }
        for x in [1.0f32, 1.0, 0.1, 10.0, 50.0, 40.0, 1.0, 0.0, 1.0, 0.0, 1.0, 0.0] { v.extend_from_slice(&x.to_le_bytes()); }
        v.extend_from_slice(&0i32.to_le_bytes());
        v.extend_from_slice(&b);
        let _ = FullFieldWind::parse_turbsim(Path::new("t.bts"), &v);
        let _ = FullFieldWind::parse_turbsim(Path::new("t.bts"), &b);
    }
}
