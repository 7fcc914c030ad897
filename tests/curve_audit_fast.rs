//! Issue 6 audit, test 1 (no extension in the deck: FAST v7's results). The scoreboard
//! (tests/sim_certtest.rs: Tests 01, 10, 11, 15 against FAST's own outputs; `curvefast
//! regress` for all decks) covers the decks as shipped. This adds what the CertTest decks do
//! not exercise: a FAST blade file (no CurveFAST section) whose PrecrvRef and PreswpRef columns
//! are non-zero runs exactly as with zero columns, bit for bit, since FAST v7 passed them only
//! to its ADAMS preprocessor.

mod curve_dyn_support;
use curve_dyn_support::*;

#[test]
fn fast_blade_file_ignores_precrvref_and_preswpref() {
    let deck = test13();
    let plain = deck.blades[0].clone();
    assert!(plain.curve_ext.is_none());
    let mut bent = plain.clone();
    for (i, s) in bent.stations.iter_mut().enumerate() {
        let a = s.adams.as_mut().expect("Test13's blade file has the 17-column table");
        a.PrecrvRef = 0.05 * i as f64;
        a.PreswpRef = -0.03 * (i * i) as f64;
    }
    let run = |bf: &curvefast::input::blade::BladeFile| {
        let mut p = deck.primary.clone();
        vacuum(&mut p);
        p.Gravity = 9.80665;
        p.RotSpeed = 2.0;
        p.FlapDOF1 = true;
        p.FlapDOF2 = true;
        p.EdgeDOF = true;
        p.OoPDefl = 0.5;
        p.IPDefl = 0.1;
        let t = turbine_with_blade(&deck, bf, p).expect("turbine");
        assert!(t.blades.Curve.iter().all(Option::is_none));
        let mut sim = simulation(&t, 0.01, 1.0, &[]);
        history(&mut sim, 1.0).1
    };
    let (a, b) = (run(&plain), run(&bent));
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert!(x.iter().zip(y).all(|(u, v)| u.to_bits() == v.to_bits()), "the reference-axis columns changed a FAST run");
    }
    // and the run moved: the check above compares motion, not rest
    assert!(a.last().unwrap().iter().zip(a.first().unwrap()).any(|(u, v)| (u - v).abs() > 1e-3));
}
