//! The blade mode-shape interface: FAST's polynomial shapes are 1 at the tip, their slope and
//! curvature agree with finite differences, and Coeff's integrated twisted shape functions
//! reproduce them.

use std::path::PathBuf;

use curvefast::input::blade::BladeFile;
use curvefast::model::{BladeMode, BladeModeShapes, PolynomialModeShapes};

fn certtest(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest").join(name)
}

fn shapes(file: &str, flex: f64) -> PolynomialModeShapes {
    let b = BladeFile::read(&certtest(file)).unwrap();
    PolynomialModeShapes {
        BldFlexL: flex,
        BldFl1Sh: vec![b.BldFl1Sh],
        BldFl2Sh: vec![b.BldFl2Sh],
        BldEdgSh: vec![b.BldEdgSh],
    }
}

#[test]
fn polynomial_shapes_are_one_at_the_tip_and_differentiate_consistently() {
    let files = ["AWT_Blades.dat", "AOC_Blade.dat", "UAE_Ames_Blades.dat", "Baseline_Blade.dat", "SWRT_Blade.dat"];
    for file in files {
        let flex = 12.5;
        let s = shapes(file, flex);
        for mode in [BladeMode::Flap1, BladeMode::Flap2, BladeMode::Edge1] {
            assert!(s.has_mode(mode));
            // FAST accepts coefficients summing to 1 within 0.001
            assert!((s.shape(0, mode, 1.0) - 1.0).abs() < 1.0e-3, "{file} {mode:?} tip {}", s.shape(0, mode, 1.0));
            assert_eq!(s.shape(0, mode, 0.0), 0.0);
            assert_eq!(s.slope(0, mode, 0.0), 0.0);
            let h = 1.0e-5;
            for i in 1..20 {
                let x = i as f64 / 20.0;
                let fd_slope = (s.shape(0, mode, x + h) - s.shape(0, mode, x - h)) / (2.0 * h * flex);
                let fd_curv = (s.slope(0, mode, x + h) - s.slope(0, mode, x - h)) / (2.0 * h * flex);
                let sl = s.slope(0, mode, x);
                let cu = s.curvature(0, mode, x);
                assert!((fd_slope - sl).abs() <= 1e-6 * (1.0 + sl.abs()), "{file} {mode:?} slope at {x}");
                assert!((fd_curv - cu).abs() <= 1e-6 * (1.0 + cu.abs()), "{file} {mode:?} curvature at {x}");
            }
        }
        assert!(!s.has_mode(BladeMode::Torsion1));
        assert_eq!(s.shape(0, BladeMode::Torsion1, 0.5), 0.0);
    }
}
