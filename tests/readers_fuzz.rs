//! Mutated inputs never panic the FAST-side readers or the shared grammar: every call returns
//! a value or an error. Mutations of CertTest files: lines deleted, duplicated, swapped or
//! garbled, bytes overwritten, the file cut short; plus random bytes.

use std::path::{Path, PathBuf};

use proptest::prelude::*;

use curvefast::input::blade::BladeFile;
use curvefast::input::deck::Deck;
use curvefast::input::fst::PrimaryFile;
use curvefast::input::furl::FurlFile;
use curvefast::input::grammar::{self, SourceFile, Tracked};
use curvefast::input::linear::{LinContext, LinearFile};
use curvefast::input::platform::{PlatformFile, PtfmContext};
use curvefast::input::tower::TowerFile;

fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest")
}

fn bytes(name: &str) -> Vec<u8> {
    std::fs::read(dir().join(name)).unwrap()
}

/// One edit of a file seen as lines.
#[derive(Debug, Clone)]
enum LineEdit {
    Delete(usize),
    Duplicate(usize),
    Swap(usize, usize),
    /// Replace the line by these bytes.
    Garble(usize, Vec<u8>),
    /// Overwrite one byte of the line.
    Poke(usize, usize, u8),
}

fn text_byte() -> impl Strategy<Value = u8> {
    prop_oneof![
        Just(b' '),
        Just(b','),
        Just(b'"'),
        Just(b'\''),
        Just(b'-'),
        Just(b'.'),
        Just(b'E'),
        Just(b'D'),
        Just(b'T'),
        Just(b'F'),
        Just(b'*'),
        Just(b'/'),
        Just(b'\t'),
        Just(b'\r'),
        b'0'..=b'9',
        b'a'..=b'z',
        any::<u8>(),
    ]
}

fn line_edit() -> impl Strategy<Value = LineEdit> {
    prop_oneof![
        any::<usize>().prop_map(LineEdit::Delete),
        any::<usize>().prop_map(LineEdit::Duplicate),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| LineEdit::Swap(a, b)),
        (any::<usize>(), prop::collection::vec(text_byte(), 0..24)).prop_map(|(a, v)| LineEdit::Garble(a, v)),
        (any::<usize>(), any::<usize>(), text_byte()).prop_map(|(a, b, c)| LineEdit::Poke(a, b, c)),
    ]
}

/// Applies line edits, then keeps at most `keep` lines (a cut).
fn mutate(src: &[u8], edits: &[LineEdit], keep: Option<usize>) -> Vec<u8> {
    let mut lines: Vec<Vec<u8>> = src.split(|&b| b == b'\n').map(|l| l.to_vec()).collect();
    for e in edits {
        if lines.is_empty() {
            break;
        }
        let n = lines.len();
        match e {
            LineEdit::Delete(i) => {
                lines.remove(i % n);
            }
            LineEdit::Duplicate(i) => {
                let l = lines[i % n].clone();
                lines.insert(i % n, l);
            }
            LineEdit::Swap(a, b) => lines.swap(a % n, b % n),
            LineEdit::Garble(i, v) => lines[i % n] = v.clone(),
            LineEdit::Poke(i, j, c) => {
                let l = &mut lines[i % n];
                if !l.is_empty() {
                    let m = l.len();
                    l[j % m] = *c;
                }
            }
        }
    }
    if let Some(k) = keep {
        lines.truncate(k);
    }
    lines.join(&b'\n')
}

fn edits() -> impl Strategy<Value = Vec<LineEdit>> {
    prop::collection::vec(line_edit(), 1..5)
}

fn keep() -> impl Strategy<Value = Option<usize>> {
    prop_oneof![3 => Just(None), 1 => (0usize..220).prop_map(Some)]
}

fn src(name: &str, b: &[u8]) -> SourceFile {
    SourceFile::from_bytes(Path::new(name), b)
}

const PRIMARIES: [&str; 4] = ["Test01.fst", "Test13.fst", "Test14.fst", "Test15.fst"];
const TOWERS: [&str; 3] = ["AWT_Tower.dat", "Baseline_Tower.dat", "SWRT_Tower.dat"];
const BLADES: [&str; 3] = ["AWT_Blades.dat", "Baseline_Blade.dat", "UAE_Ames_Blades.dat"];

proptest! {
    #![proptest_config(ProptestConfig { cases: 160, ..ProptestConfig::default() })]

    #[test]
    fn grammar_never_panics(line in prop::collection::vec(any::<u8>(), 0..80), n in 0usize..12) {
        let s = src("g.txt", &line);
        let mut c = s.cursor();
        let _ = c.real("A");
        let _ = c.int("B");
        let _ = s.cursor().logical("C");
        let _ = s.cursor().string("D");
        let _ = s.cursor().reals("E", n);
        let _ = s.cursor().ints("F", n);
        let _ = s.cursor().int_list("G", n);
        let _ = s.cursor().out_list("OutList");
        let _ = s.cursor().keyword("K", &["SI", "ENGLISH"]);
        let _ = s.cursor().peek_label();
        let mut t = Tracked::new(&s);
        let _ = t.real_lines("R", n);
        let mut t = Tracked::new(&s);
        let _ = t.int_row("I", n);
        for l in &s.lines {
            for it in grammar::items(l) {
                let _ = grammar::parse_real(it.text);
                let _ = grammar::parse_int(it.text);
                let _ = grammar::parse_logical(it.text);
            }
        }
    }

    #[test]
    fn primary_mutated(which in 0usize..4, e in edits(), k in keep()) {
        let name = PRIMARIES[which];
        let b = mutate(&bytes(name), &e, k);
        let _ = PrimaryFile::parse(&src(name, &b));
    }

    #[test]
    fn primary_random_bytes(b in prop::collection::vec(text_byte(), 0..2000)) {
        let _ = PrimaryFile::parse(&src("R.fst", &b));
    }

    #[test]
    fn tower_mutated(which in 0usize..3, e in edits(), k in keep(), adams in any::<bool>()) {
        let name = TOWERS[which];
        let b = mutate(&bytes(name), &e, k);
        let _ = TowerFile::parse(&src(name, &b), adams);
    }

    #[test]
    fn blade_mutated(which in 0usize..3, e in edits(), k in keep(), adams in any::<bool>()) {
        let name = BLADES[which];
        let b = mutate(&bytes(name), &e, k);
        let _ = BladeFile::parse(&src(name, &b), adams);
    }

    #[test]
    fn furl_mutated(e in edits(), k in keep()) {
        let b = mutate(&bytes("SWRT_Furl.dat"), &e, k);
        let _ = FurlFile::parse(&src("SWRT_Furl.dat", &b));
    }

    #[test]
    fn platform_mutated(model in 1i32..4, e in edits(), k in keep()) {
        let ctx = PtfmContext { PtfmModel: model, TowerHt: 80.0, TwrRBHt: 0.0, TMax: 60.0, TwrNodes: 20, Gravity: 9.8 };
        let b = mutate(&bytes("Platform.dat"), &e, k);
        let _ = PlatformFile::parse(&src("Platform.dat", &b), &ctx);
    }

    #[test]
    fn linear_mutated(which in 0usize..2, gen in any::<bool>(), nb in 2usize..4, e in edits(), k in keep()) {
        let name = ["AWT_Linear.dat", "Baseline_Linear.dat"][which];
        let ctx = LinContext { NumBl: nb, GenDOF: gen, DrTrDOF: true, CompAero: true, BlPitch: vec![0.0; nb] };
        let b = mutate(&bytes(name), &e, k);
        let _ = LinearFile::parse(&src(name, &b), &ctx);
    }

    #[test]
    fn other_readers_on_random_bytes(b in prop::collection::vec(text_byte(), 0..1500)) {
        let _ = TowerFile::parse(&src("t", &b), true);
        let _ = BladeFile::parse(&src("b", &b), false);
        let _ = FurlFile::parse(&src("f", &b));
        let ctx = PtfmContext { PtfmModel: 3, TowerHt: 80.0, TwrRBHt: 0.0, TMax: 60.0, TwrNodes: 20, Gravity: 9.8 };
        let _ = PlatformFile::parse(&src("p", &b), &ctx);
        let lctx = LinContext { NumBl: 3, GenDOF: true, DrTrDOF: true, CompAero: true, BlPitch: vec![0.0; 3] };
        let _ = LinearFile::parse(&src("l", &b), &lctx);
    }
}

proptest! {
    // The deck loader reads files from disk: fewer cases.
    #![proptest_config(ProptestConfig { cases: 40, ..ProptestConfig::default() })]

    #[test]
    fn deck_with_mutated_primary(which in 0usize..4, e in edits()) {
        let name = PRIMARIES[which];
        // Make the quoted file names absolute so that the copy finds the deck's other files.
        let text: String = bytes(name).iter().map(|&b| b as char).collect();
        let mut abs = String::new();
        for l in text.split_inclusive('\n') {
            match l.strip_prefix('"').and_then(|r| r.split_once('"')) {
                Some((n, rest)) if !n.is_empty() && dir().join(n.replace('\\', "/")).exists() => {
                    abs.push_str(&format!("\"{}\"{rest}", dir().join(n).display()));
                }
                _ => abs.push_str(l),
            }
        }
        let absb: Vec<u8> = abs.chars().map(|c| c as u8).collect();
        let b = mutate(&absb, &e, None);
        let tmp = std::env::temp_dir().join(format!("cf_readers_fuzz_{}", std::process::id()));
        std::fs::create_dir_all(&tmp).unwrap();
        let f = tmp.join(name);
        std::fs::write(&f, &b).unwrap();
        // And everything a run builds before its first step (curvefast check), which must
        // refuse with an error or accept, never panic.
        if Deck::load(&f).is_ok() {
            let _ = curvefast::sim::prepare::check(&f, None);
        }
        std::fs::remove_dir_all(&tmp).ok();
    }
}

fn example(rel: &str) -> Vec<u8> {
    std::fs::read(Path::new(env!("CARGO_MANIFEST_DIR")).join(rel)).unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, ..ProptestConfig::default() })]

    /// The controllers' files (PitchCntrl_ACH's pitch.ipt, UserVSCont_KP's spd_trq.dat).
    #[test]
    fn controller_files_mutated(e in edits(), k in keep()) {
        let _ = curvefast::input::pitch_ipt::PitchIpt::parse(&src("Pitch.ipt", &mutate(&bytes("Pitch.ipt"), &e, k)));
        let _ = curvefast::input::spd_trq::SpdTrq::parse(&src("Spd_Trq.dat", &mutate(&bytes("Spd_Trq.dat"), &e, k)));
    }

    /// CurveFEM's input file (the straight WindPACT and the swept Curve1500 blades).
    #[test]
    fn curvefem_input_mutated(which in 0usize..2, e in edits(), k in keep()) {
        let rel = ["examples/study/WP_Baseline_AD.fem", "examples/curve1500/Curve1500_Swept.fem"][which];
        let _ = curvefast::fem::io::parse_input(&src("blade.fem", &mutate(&example(rel), &e, k)));
    }

    /// Study files: a TOML error or a study, never a panic.
    #[test]
    fn study_file_mutated(e in edits(), k in keep()) {
        let b = mutate(&example("examples/study/windpact_gj.toml"), &e, k);
        let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/study/fuzz.toml");
        let _ = curvefast::study::Study::parse(&p, &String::from_utf8_lossy(&b));
    }
}
