//! Issue 6 audit, the Curve1500 decks as a user meets them: `curvefast check`, the `.fsm`
//! summary (27 DOFs, the torsion DOF line, the swept-length mass correction in the blade
//! mass), the frequencies FAST reports from the FE modes, the new output channels in the
//! catalogue with their units, and the torsion mode the CurveFEM-written blade files carry.

use std::path::{Path, PathBuf};
use std::process::Command;

use curvefast::input::deck::Deck;
use curvefast::model::Turbine;
use curvefast::channels::{resolve, OutChannelSpec};

fn example(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples/curve1500").join(name)
}

fn turbine(name: &str) -> Turbine {
    Turbine::from_deck(&Deck::load(&example(name)).expect("deck")).expect("turbine")
}

fn check(deck: &Path) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_curvefast")).arg("check").arg(deck).output().expect("curvefast check");
    (out.status.success(), format!("{}{}", String::from_utf8_lossy(&out.stdout), String::from_utf8_lossy(&out.stderr)))
}

#[test]
fn curvefast_check_accepts_the_curve1500_decks() {
    for d in ["Curve1500.fst", "Curve1500_Straight.fst"] {
        let (ok, text) = check(&example(d));
        assert!(ok, "{d}: {text}");
        assert!(text.contains("deck OK") && text.contains("TorsDOF") && text.contains("TipRad 39.15 m"), "{d}: {text}");
    }
}

/// A copy of the Curve1500 example with `edit` applied to the swept CurveFAST blade file.
fn spoiled_copy(tag: &str, edit: impl Fn(&str) -> String) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("curve_audit_deck_{tag}_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    for sub in ["", "AeroData", "Wind"] {
        std::fs::create_dir_all(dir.join(sub)).unwrap();
        for e in std::fs::read_dir(example(sub)).unwrap() {
            let p = e.unwrap().path();
            if p.is_file() {
                std::fs::copy(&p, dir.join(sub).join(p.file_name().unwrap())).unwrap();
            }
        }
    }
    let b = dir.join("Curve1500_Swept_CurveFAST_Blade.dat");
    let text = std::fs::read_to_string(&b).unwrap();
    std::fs::write(&b, edit(&text)).unwrap();
    dir.join("Curve1500.fst")
}

/// `curvefast check` must refuse what `curvefast run` refuses: it reads the deck's files
/// (Deck::load) but does not build the turbine, where the CurveFAST section is parsed and the
/// FE nodes are checked against AeroDyn's (model::curve::read_extensions), so it reports
/// "deck OK" for a blade file that `run` rejects. Fix (src/bin/curvefast/check.rs, `main`):
/// call `curvefast::model::Turbine::from_deck(&deck)?` after `Deck::load`.
#[test]
fn curvefast_check_refuses_a_spoiled_curvefast_section() {
    let deck = spoiled_copy("freq", |t| t.replacen("1.025388   FreqBF1", "   abc     FreqBF1", 1));
    let run = Turbine::from_deck(&Deck::load(&deck).unwrap()).err().expect("the model build refuses it").to_string();
    assert!(run.contains("FreqBF1 (real) expected, found \"abc\""), "{run}");
    let (ok, text) = check(&deck);
    assert!(!ok && text.contains("FreqBF1"), "check accepted it: {text}");
}

/// The `.fsm` of a CurveFAST deck counts table 3.2's 27 DOFs and lists the torsion DOF. It
/// says "18 of 24 DOFs" and has no torsion line: src/output/summary.rs (PrintSum) decides by
/// `t.modes.BladeShapes.has_mode(BladeMode::Torsion1)`, which the polynomial shapes never
/// have. Fix (both places in `summary_text`): test `t.blades.Curve.iter().any(Option::is_some)`.
#[test]
fn fsm_counts_the_torsion_dofs() {
    let sw = turbine("Curve1500.fst");
    let fsm = curvefast::output::summary::summary_text(&sw, "");
    // 3 blades x 4 modes + the rest of FAST's: table 3.2's 27 DOFs, 18 enabled
    assert!(fsm.contains("The model has 18 of 27 DOFs active (enabled) at start-up."), "{fsm}");
    assert!(fsm.contains(" Enabled    Torsional blade mode DOF."), "{fsm}");
}

#[test]
fn fsm_of_a_curvefast_deck() {
    let sw = turbine("Curve1500.fst");
    let st = turbine("Curve1500_Straight.fst");
    let test13 = Turbine::from_deck(&Deck::load(&PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest/Test13.fst")).unwrap()).unwrap();
    let f13 = curvefast::output::summary::summary_text(&test13, "");
    assert!(f13.contains("of 24 DOFs") && !f13.contains("Torsional"), "a FAST deck keeps FAST's summary");

    // SwpMassCor (swept file True, twin False): the blade mass grows by the swept length,
    // Σ m_j DR_j sqrt(1 + h1'^2 + h2'^2) / Σ m_j DR_j with the slopes of PreswpRef
    let mass = |t: &Turbine| -> f64 {
        let text = curvefast::output::summary::summary_text(t, "");
        let l = text.lines().find(|l| l.trim_start().starts_with("Mass                  (kg)")).expect("blade mass line");
        l.split_whitespace().nth(2).unwrap().parse().unwrap()
    };
    let (b, c) = (&st.blades, sw.blades.Curve[0].as_ref().unwrap());
    assert!(c.SwpMassCor && !st.blades.Curve[0].as_ref().unwrap().SwpMassCor);
    let (mut m0, mut m1) = (0.0, 0.0);
    for j in 0..b.BldNodes {
        let s = c.RefSlope[j];
        let dm = b.MassB[0][j] * b.DRNodes[j];
        m0 += dm;
        m1 += dm * (1.0 + s[0] * s[0] + s[1] * s[1]).sqrt();
    }
    let (ms, mt) = (mass(&sw), mass(&st));
    eprintln!("blade mass: swept {ms} kg, twin {mt} kg, ratio {:.5} (swept length {:.5})", ms / mt, m1 / m0);
    assert!((ms / mt - m1 / m0).abs() < 2e-4, "{ms} / {mt} vs {}", m1 / m0);
    assert!(ms > mt * 1.001);

    // FAST's reported blade frequencies come from the FE modes (K = φᵀKφ over FAST's
    // lumped masses): close to CurveFEM's (consistent masses) at 0 rpm
    for t in [&sw, &st] {
        let e = t.blades.CurveExt[0].as_ref().unwrap();
        let got = [t.modes.FreqBF[0][0][0], t.modes.FreqBF[0][1][0], t.modes.FreqBE[0][0][0]];
        let want = [e.FreqBF1, e.FreqBF2, e.FreqBE1];
        for (g, w) in got.iter().zip(want) {
            eprintln!("FAST-reported {g:.4} Hz vs CurveFEM {w:.4} Hz ({:+.2}%)", 100.0 * (g / w - 1.0));
            assert!((g / w - 1.0).abs() < 0.01, "{g} vs {w}");
        }
    }
}

#[test]
fn torsion_channels_in_the_catalogue() {
    let names: Vec<(String, usize)> = ["Q_BT1", "QD_BT1", "QD2_BT1", "Q_BT2", "QD_BT2", "QD2_BT2", "Q_BT3", "QD_BT3", "QD2_BT3", "TwstDefl1", "-Q_BT1"].iter().map(|n| (n.to_string(), 1)).collect();
    let units = ["(rad)", "(rad/s)", "(rad/s^2)", "(rad)", "(rad/s)", "(rad/s^2)", "(rad)", "(rad/s)", "(rad/s^2)", "(deg)", "(rad)"];
    let three = resolve(&names, &OutChannelSpec { NumBl: 3, ..Default::default() }, Path::new("t.fst")).unwrap();
    for (o, u) in three.iter().zip(units) {
        assert!(!o.invalid && o.units == u, "{}: {} invalid {}", o.name, o.units, o.invalid);
    }
    assert_eq!(three[10].sign, -1.0);
    assert_eq!(three[10].channel, three[0].channel);
    let two = resolve(&names, &OutChannelSpec { NumBl: 2, ..Default::default() }, Path::new("t.fst")).unwrap();
    for (i, o) in two.iter().enumerate() {
        assert_eq!(o.invalid, (6..9).contains(&i), "{} on a two-bladed rotor", o.name);
    }
}

/// Number of sign changes of the T1 twist about j3 along the span (|rz| above 2% of the tip's).
fn twist_nodes(file: &Path) -> usize {
    let bf = curvefast::input::blade::BladeFile::read(file).unwrap();
    let ext = curvefast::fem::ext::parse_curve_ext(&bf.path, bf.curve_ext.as_ref().unwrap()).unwrap();
    let rz: Vec<f64> = ext.nodes.iter().map(|n| n.modes[3][5]).collect();
    let tip = rz[rz.len() - 1];
    let sig: Vec<f64> = rz.into_iter().filter(|v| v.abs() > 0.02 * tip.abs()).collect();
    sig.windows(2).filter(|w| w[0] * w[1] < 0.0).count()
}

#[test]
fn straight_twin_carries_the_first_torsion_mode() {
    assert_eq!(twist_nodes(&example("Curve1500_Straight_CurveFAST_Blade.dat")), 0);
}

/// T1 must be the first torsion mode (no node in the twist). For the swept Curve1500 the
/// first torsion-dominated mode, 5.43 Hz (torsion share 0.577, flap 0.318), is "coupled" by
/// the 60% rule (src/fem/classify.rs); CurveFEM once took mode 7, 8.86 Hz (torsion 0.730),
/// whose twist changes sign at about 27 m. `fem::fit::select_four` now takes the lowest mode
/// whose largest share is torsion (plurality) first, and the example's blade file is
/// regenerated with it.
#[test]
fn swept_curve1500_carries_the_first_torsion_mode() {
    assert_eq!(twist_nodes(&example("Curve1500_Swept_CurveFAST_Blade.dat")), 0);
}

/// CurveFEM's own choice on the swept Curve1500: T1 is mode 4 (5.43 Hz), "coupled" by the 60%
/// rule but torsion-led, scaled to a tip twist of +1 rad about the tip element's axis, and
/// the file written carries that mode.
#[test]
fn swept_curve1500_t1_is_the_torsion_led_coupled_mode_with_unit_tip_twist() {
    use curvefast::fem::{assembly::frames, classify::ModeKind, fit::plurality, io};
    let input = io::read_input(&example("Curve1500_Swept.fem")).unwrap();
    let run = io::run(&input).unwrap();
    let t1 = &run.selection_modes[run.selection[3]];
    assert_eq!(run.selection[3], 3, "mode 4 of the first RotSpeed");
    assert_eq!((t1.kind, plurality(&t1.energy)), (ModeKind::Coupled, ModeKind::Torsion));
    assert!((t1.frequency_hz - 5.428).abs() < 0.01, "{}", t1.frequency_hz);
    // Every classified torsion mode lies above it (the 8.86 Hz second torsion mode).
    assert!(run.selection_modes.iter().filter(|m| m.kind == ModeKind::Torsion).all(|m| m.frequency_hz > 8.0));
    let f = frames(&run.model).unwrap();
    let tip = run.model.tip;
    let k = run.model.elements.iter().position(|e| e.b == tip).unwrap();
    let s = &t1.shape[tip];
    let twist = f[k].axis().dot(&nalgebra::Vector3::new(s[3], s[4], s[5]));
    assert!((twist - 1.0).abs() < 1e-12, "tip twist {twist}");
    let ext = io::curve_ext(&run);
    assert_eq!(ext.FreqBT1, t1.frequency_hz);
    assert_eq!(ext.nodes.last().unwrap().modes[3], *s);
}
