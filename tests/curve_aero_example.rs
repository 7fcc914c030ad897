//! The Curve1500 example (examples/curve1500/): the decks load and validate, the blade files are
//! what CurveFEM generates from their inputs and follow the documented design (eq. 3.27 sweep,
//! 39.15 m radius, GJ 74% lower), and issue 6's test 5: in steady 12 m/s wind the swept rotor
//! twists its tip toward feather and carries a lower mean root flap moment than its unswept twin.

use std::path::PathBuf;
use std::process::Command;
use std::sync::OnceLock;

use curvefast::fem::ext::{parse_curve_ext, CurveExt};
use curvefast::fem::io;
use curvefast::input::blade::{BladeFile, BladeStation};
use curvefast::input::deck::Deck;
use curvefast::input::grammar::SourceFile;
use curvefast::output::out_file::OutFile;
use curvefast::sim::driver::{is_curvefast, run_deck, sweep_aero_flags, RunOptions};

const SWEPT: &str = "Curve1500.fst";
const STRAIGHT: &str = "Curve1500_Straight.fst";
/// Eq. 3.27 as the README documents it.
const TIP_SWEEP: f64 = 2.8;
const SWEEP_ONSET: f64 = 0.4;
const SWEEP_EXP: f64 = 2.0;

fn example() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples/curve1500")
}

/// A scratch copy of the example so that runs never write into the source tree; `edit` may
/// rewrite the decks' text.
fn scratch(tag: &str, edit: impl Fn(&str) -> String) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("curvefast-curve1500-{tag}-{}", std::process::id()));
    curvefast::input::paths::copy_tree(&example(), &dir).unwrap();
    for deck in [SWEPT, STRAIGHT] {
        let p = dir.join(deck);
        let text = std::fs::read_to_string(&p).unwrap();
        std::fs::write(&p, edit(&text)).unwrap();
    }
    dir
}

fn curve_ext(deck: &Deck, k: usize) -> CurveExt {
    parse_curve_ext(&deck.paths.blades[k], deck.blades[k].curve_ext.as_ref().expect("CurveFAST section")).unwrap()
}

#[test]
fn decks_pass_curvefast_check() {
    for deck in [SWEPT, STRAIGHT] {
        let out = Command::new(env!("CARGO_BIN_EXE_curvefast")).arg("check").arg(example().join(deck)).output().unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{deck}: {}{}", text, String::from_utf8_lossy(&out.stderr));
        assert!(text.contains("deck OK") && text.contains("TorsDOF") && text.contains("TipRad 39.15 m"), "{text}");
    }
}

#[test]
fn decks_load_with_the_documented_design() {
    let swept = Deck::load(&example().join(SWEPT)).unwrap();
    let straight = Deck::load(&example().join(STRAIGHT)).unwrap();
    for d in [&swept, &straight] {
        assert!(d.primary.TorsDOF);
        assert_eq!(d.primary.TipRad, 39.15);
        assert_eq!(d.primary.DT, 0.005, "DT as Test13");
        assert!(d.primary.TMax <= 60.0);
        // AeroDyn's stretched nodes: contiguous from the hub to the 39.15 m tip.
        let ad = d.aerodyn.as_ref().unwrap();
        let (sum_dr, last) = ad.elements.iter().fold((0.0, 0.0), |(s, _), e| (s + e.DRNodes, e.RNodes + 0.5 * e.DRNodes));
        assert!((d.primary.HubRad + sum_dr - 39.15).abs() < 1e-3 && (last - 39.15).abs() < 1e-3);
    }
    // The SweepAero flag reaches the AeroDyn configuration for the swept rotor only.
    assert_eq!(sweep_aero_flags(&swept).unwrap(), vec![true; 3]);
    assert_eq!(sweep_aero_flags(&straight).unwrap(), vec![false; 3]);

    let base = Deck::load(
        &PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest/Test13.fst"),
    )
    .unwrap();
    assert_eq!(sweep_aero_flags(&base).unwrap(), vec![false; 3], "FAST blade files: no correction");
    assert!(is_curvefast(&swept) && is_curvefast(&straight) && !is_curvefast(&base));
    // The blade tables with their ADAMS columns (GJStff, PreswpRef, ...).
    let full = |d: &Deck| BladeFile::parse(&SourceFile::read(&d.paths.blades[0]).unwrap(), true).unwrap();
    let (bs, bt, b0) = (full(&swept), full(&straight), full(&base));
    let cols = |s: &BladeStation| s.adams.clone().expect("ADAMS columns");
    for (s, t) in bs.stations.iter().zip(&bt.stations) {
        let f = s.BlFract;
        let (a, b) = (cols(s), cols(t));
        // Eq. 3.27 presweep outboard of the onset, none on the twin.
        let want = if f > SWEEP_ONSET { TIP_SWEEP * ((f - SWEEP_ONSET) / (1.0 - SWEEP_ONSET)).powf(SWEEP_EXP) } else { 0.0 };
        assert!((a.PreswpRef - want).abs() < 6e-5, "BlFract {f}: PreswpRef {} vs {want}", a.PreswpRef);
        assert_eq!(b.PreswpRef, 0.0);
        // Same stiffness on both rotors; GJ 74% lower than the WindPACT blade's at the same fraction.
        assert_eq!((s.FlpStff, s.EdgStff, a.GJStff), (t.FlpStff, t.EdgStff, b.GJStff));
        let w = b0.stations.iter().find(|w| (w.BlFract - f).abs() < 1e-9).unwrap();
        assert!((a.GJStff / cols(w).GJStff - 0.26).abs() < 1e-4, "BlFract {f}");
        assert!((s.FlpStff / w.FlpStff - 1.0).abs() < 1e-4);
    }
    assert_eq!(cols(bs.stations.last().unwrap()).PreswpRef, TIP_SWEEP);
    // The CurveFAST sections: FE nodes at the AeroDyn nodes plus the tip.
    for d in [&swept, &straight] {
        let ext = curve_ext(d, 0);
        let ad = d.aerodyn.as_ref().unwrap();
        assert_eq!(ext.NFENodes, ad.elements.len() + 1);
        for (row, e) in ext.nodes.iter().zip(&ad.elements) {
            assert!((row.RNodeFE - e.RNodes).abs() < 1e-4, "{} vs {}", row.RNodeFE, e.RNodes);
        }
        assert!((ext.nodes.last().unwrap().RNodeFE - 39.15).abs() < 1e-4);
        assert!(ext.UseFEModes);
    }
    assert!(curve_ext(&swept, 0).SweepAero && !curve_ext(&straight, 0).SweepAero);
}

/// The committed CurveFAST blade files are what `curvefem` writes from the committed inputs.
#[test]
fn blade_files_are_curvefem_output() {
    for (fem, blade) in [
        ("Curve1500_Swept.fem", "Curve1500_Swept_CurveFAST_Blade.dat"),
        ("Curve1500_Straight.fem", "Curve1500_Straight_CurveFAST_Blade.dat"),
    ] {
        let input = io::read_input(&example().join(fem)).unwrap();
        let text = io::out_blade_text(&io::run(&input).unwrap()).unwrap();
        let committed = std::fs::read_to_string(example().join(blade)).unwrap();
        let split = |t: &str| t.split_once("BLADE TORSION AND FINITE-ELEMENT MODE SHAPES").map(|(a, b)| (a.to_string(), b.to_string())).unwrap();
        let ((head_new, ext_new), (head_old, ext_old)) = (split(&text), split(&committed));
        assert_eq!(head_new, head_old, "{blade}: blade tables");
        // Numbers compared with a tolerance (eigen-solutions may differ in the last digit).
        let nums = |t: &str| -> Vec<f64> { t.split_whitespace().filter_map(|w| w.parse::<f64>().ok()).collect() };
        let (a, b) = (nums(&ext_new), nums(&ext_old));
        assert_eq!(a.len(), b.len(), "{blade}");
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() <= 1e-5 * (1.0 + y.abs()), "{blade}: {x} vs {y}");
        }
    }
}

fn mean_between(out: &OutFile, channel: &str, t0: f64, t1: f64) -> f64 {
    let v = out.column(channel).unwrap_or_else(|| panic!("no channel {channel}"));
    let sel: Vec<f64> = out.time().iter().zip(v).filter(|(t, _)| **t >= t0 && **t < t1).map(|(_, x)| *x).collect();
    assert!(!sel.is_empty());
    sel.iter().sum::<f64>() / sel.len() as f64
}

fn mean_after(out: &OutFile, channel: &str, t0: f64) -> f64 {
    mean_between(out, channel, t0, f64::INFINITY)
}

/// Both decks run once (release: about 3 s each) and the two tests below share the outputs.
fn runs() -> &'static (OutFile, OutFile) {
    static RUNS: OnceLock<(OutFile, OutFile)> = OnceLock::new();
    RUNS.get_or_init(|| {
        let dir = scratch("runs", |t| t.to_string());
        let run = |deck: &str| OutFile::read(&run_deck(&dir.join(deck), &RunOptions::default()).unwrap().out_file).unwrap();
        let out = (run(SWEPT), run(STRAIGHT));
        std::fs::remove_dir_all(&dir).ok();
        out
    })
}

/// The controllers settle both stretched rotors at rated power in the 12 m/s wind, without
/// oscillation over the output window (30-60 s).
#[test]
fn decks_run_at_rated_power() {
    let (swept, straight) = runs();
    for (name, out) in [(SWEPT, swept), (STRAIGHT, straight)] {
        assert!((mean_after(out, "WindVxi", 30.0) - 12.0).abs() < 1e-9);
        let power = mean_after(out, "GenPwr", 30.0);
        assert!((power - 1500.0).abs() < 15.0, "{name}: GenPwr {power} kW");
        let pitch = mean_after(out, "BldPitch1", 30.0);
        assert!(pitch > 2.6 && pitch < 15.0, "{name}: pitch {pitch} deg");
        // Settled: the means of 30-45 s and 45-60 s agree (the steady wind leaves the 1P
        // gravity cycle, which averages out over the ~20 revolutions of each half).
        for ch in ["GenPwr", "BldPitch1", "TwstDefl1", "RootMyb1"] {
            let (a, b) = (mean_between(out, ch, 30.0, 45.0), mean_between(out, ch, 45.0, 60.1));
            assert!((a - b).abs() < 0.01 * a.abs().max(0.5), "{name}: {ch} drifts, {a} then {b}");
        }
    }
}

/// Issue 6, test 5. Twist toward feather is negative TwstDefl1 (FAST's tip rotation about +zb;
/// positive pitch turns the blade about -zb). Means over 30-60 s; see examples/curve1500/README.md
/// for the figures.
#[test]
fn swept_rotor_twists_toward_feather_and_lowers_root_flap_moment() {
    let (swept, straight) = runs();
    let twist_s = mean_after(swept, "TwstDefl1", 30.0);
    let twist_t = mean_after(straight, "TwstDefl1", 30.0);
    let flap_s = mean_after(swept, "RootMyb1", 30.0);
    let flap_t = mean_after(straight, "RootMyb1", 30.0);
    let oop_s = mean_after(swept, "RootMyc1", 30.0);
    let oop_t = mean_after(straight, "RootMyc1", 30.0);
    eprintln!(
        "test 5: tip twist swept {twist_s:.3} deg, straight {twist_t:.3} deg; RootMyb1 swept {flap_s:.1} kN·m, straight {flap_t:.1} kN·m ({:+.1}%); RootMyc1 {oop_s:.1} vs {oop_t:.1} kN·m ({:+.1}%)",
        100.0 * (flap_s / flap_t - 1.0),
        100.0 * (oop_s / oop_t - 1.0)
    );
    assert!(twist_s < 0.0, "swept tip twists toward feather: TwstDefl1 = {twist_s} deg");
    assert!(twist_s < twist_t, "more toward feather than the straight twin ({twist_s} vs {twist_t} deg)");
    assert!(flap_s < flap_t, "lower mean root flap moment: {flap_s} vs {flap_t} kN·m");
    assert!(oop_s < oop_t, "lower mean out-of-plane root moment: {oop_s} vs {oop_t} kN·m");
}

/// The drag correction reaches the swept deck's AeroDyn end to end: with the blade file's
/// SweepAero switched off the run differs, and with it on the extra drag costs rotor torque, so
/// the pitch controller holds rated speed with less pitch.
#[test]
fn sweep_aero_flag_changes_the_swept_run() {
    let dir = scratch("noswpaero", |t| t.to_string());
    let blade = dir.join("Curve1500_Swept_CurveFAST_Blade.dat");
    let text = std::fs::read_to_string(&blade).unwrap();
    assert!(text.contains("        True   SweepAero"));
    std::fs::write(&blade, text.replace("        True   SweepAero", "       False   SweepAero")).unwrap();
    let off = OutFile::read(&run_deck(&dir.join(SWEPT), &RunOptions::default()).unwrap().out_file).unwrap();
    std::fs::remove_dir_all(&dir).ok();
    let (on, _) = runs();
    let (p_on, p_off) = (mean_after(on, "BldPitch1", 30.0), mean_after(&off, "BldPitch1", 30.0));
    eprintln!("SweepAero on: pitch {p_on:.4} deg; off: {p_off:.4} deg");
    assert!(p_on < p_off, "pitch with the drag correction {p_on} vs without {p_off}");
    // A small effect: Λ stays under 10° on this blade, 1/cos²Λ under 1.03.
    assert!(p_off - p_on < 0.1, "{p_on} vs {p_off}");
}
