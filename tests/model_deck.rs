//! Turbine::from_deck on CertTest decks: units after Input(), the DOF layout and the initial
//! conditions FAST derives.

use std::f64::consts::PI;
use std::path::PathBuf;

use curvefast::input::deck::Deck;
use curvefast::model::dofs::*;
use curvefast::model::Turbine;

fn turbine(n: u32) -> Turbine {
    let fst = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join(format!("legacy_inputs/fast-v7.00.01a-certtest/Test{n:02}.fst"));
    Turbine::from_deck(&Deck::load(&fst).unwrap()).unwrap()
}

#[test]
fn test01_two_blader_with_teeter() {
    let t = turbine(1);
    assert_eq!(t.conf.NumBl, 2);
    assert_eq!(t.dofs.NDOF, 24);
    assert_eq!(t.dofs.n_active(), 13);
    assert!(t.dofs.DOF_Flag[DOF_Teet]);
    assert!((t.constants.TwoPiNB - PI).abs() < 1e-15);
    let ic = t.initial_conditions();
    // NacYaw -15 deg, RotSpeed 53.333 rpm, Azimuth 0 and AzimB1Up 0 -> GeAz 270 deg
    assert!((ic.Q[DOF_Yaw] + 15f64.to_radians()).abs() < 1e-12);
    assert!((ic.QD[DOF_GeAz] - 53.333 * PI / 30.0).abs() < 1e-12);
    assert!((ic.Q[DOF_GeAz] - 1.5 * PI).abs() < 1e-12);
    assert!(ic.Q.iter().enumerate().all(|(i, q)| *q == 0.0 || i == DOF_Yaw || i == DOF_GeAz));
    assert_eq!(ic.DOF_FlagInit, t.dofs.DOF_Flag);
    // the generalized quantities are finite and positive
    for k in 0..2 {
        for i in 0..2 {
            assert!(t.modes.FreqBF[k][i][0] > 0.0 && t.modes.FreqBF[k][i][2].is_finite());
            assert!(t.blades.KBF[k][i][i] > 0.0 && t.blades.MBF[k][i][i] > 0.0);
        }
        assert!(t.modes.FreqBE[k][0][0] > t.modes.FreqBF[k][0][0]);
    }
    for i in 0..2 {
        assert!(t.modes.FreqTFA[i][1] > 0.0 && t.modes.FreqTSS[i][1] > 0.0);
        // gravity and the tower-top mass lower the tower frequencies
        assert!(t.modes.FreqTFA[i][1] < t.modes.FreqTFA[i][0]);
    }
}

#[test]
fn test13_three_blader_units() {
    let t = turbine(13);
    assert_eq!(t.dofs.NDOF, 27);
    assert_eq!(t.dofs.NDOF_FAST, 24);
    assert_eq!(t.dofs.n_active(), 15);
    assert!((t.conf.FASTHH - 84.2876).abs() < 1e-3);
    assert!(t.drivetrain.GBoxEff <= 1.0 && t.drivetrain.GBoxEff > 0.9);
    // simple VS control with VS_SlPc = 9999.9E-9: FAST's single-precision test finds no
    // region 2 1/2
    assert_eq!(t.cont.VSContrl, 1);
    assert!((t.cont.VS_RtGnSp - 1800.0 * PI / 30.0).abs() < 1e-9);
    assert_eq!(t.cont.VS_Slope, 9999.9);
    assert_eq!(t.cont.VS_TrGnSp, t.cont.VS_RtGnSp);
    assert!((t.cont.VS_Rgn2K - 0.002585 / (PI / 30.0).powi(2)).abs() < 1e-9);
    assert!(t.conf.CShftTilt < 1.0 && (t.conf.CShftTilt.powi(2) + t.conf.SShftTilt.powi(2) - 1.0).abs() < 1e-12);
    assert!((t.conf.ProjArea - PI * t.conf.AvgNrmTpRd.powi(2)).abs() < 1e-9);
    assert_eq!(t.blades.TwistedSF[0][0][0].len(), t.blades.BldNodes + 1);
    assert_eq!(t.tower.TwrFASF[0].len(), t.tower.TwrNodes + 1);
    // the tip shape of flap 1 is close to 1 in the j1/j2 plane
    let tip = t.blades.TipNode;
    let (phi, psi) = (t.blades.TwistedSF[0][0][0][tip][0], t.blades.TwistedSF[0][1][0][tip][0]);
    assert!(((phi * phi + psi * psi).sqrt() - 1.0).abs() < 0.05);
}

#[test]
fn test15_furling_small_turbine() {
    let t = turbine(15);
    assert!(t.general.Furling);
    assert!(t.features.TFrlDOF || t.features.RFrlDOF);
    assert!(t.mass.AtfaIner >= 0.0 && t.mass.RrfaIner >= 0.0);
    assert!((t.tailaero.SQRTTFinA.powi(2) - t.tailaero.TFinArea).abs() < 1e-12);
}
