//! Every CertTest AeroDyn file, with the airfoil and wind files it names, is read; values are
//! spot-checked against the files.

use std::path::{Path, PathBuf};

use curvefast::input::aerodyn::{AeroDynInput, InfModel, IndModel, MultiTab, StallMod, TipLoss, TowerInfluence};
use curvefast::input::ff_wind::{read_wind, WindData, WindFileKind};

fn deck(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest").join(name)
}

fn ad(n: usize) -> AeroDynInput {
    let p = deck(&format!("Test{n:02}_AD.ipt"));
    AeroDynInput::read(&p).unwrap_or_else(|e| panic!("{e}"))
}

#[test]
fn every_certtest_aerodyn_file_reads() {
    for n in 1..=17 {
        let a = ad(n);
        assert_eq!(a.airfoils.len(), a.NumFoil, "Test{n:02}");
        assert_eq!(a.elements.len(), a.BldNodes, "Test{n:02}");
        for e in &a.elements {
            assert!(e.NFoil >= 1 && e.NFoil <= a.NumFoil);
        }
        // The wind file it names is read too.
        match read_wind(&a.Wind).unwrap_or_else(|e| panic!("Test{n:02}: {e}")) {
            WindData::HubHeight(h) => assert!(h.NumDataLines() >= 1),
            WindData::FullField(f) => assert!(f.NFFSteps > 1 && f.data.len() == f.NFFSteps * f.NZGrids * f.NYGrids * 3),
        }
    }
}

#[test]
fn test01_values() {
    let a = ad(1);
    assert_eq!(a.Title, "AWT-27CR aerodynamic parameters for FAST certification test #1.");
    assert_eq!(a.StallMod, StallMod::Beddoes);
    assert!(!a.UseCm);
    assert_eq!(a.InfModel, InfModel::Dynin);
    assert_eq!(a.IndModel, IndModel::Swirl);
    // DYNIN: AeroDyn leaves tip loss off whatever the line says.
    assert_eq!(a.TLModel, TipLoss::None);
    assert_eq!(a.AToler, 0.005);
    assert_eq!(a.HH, 42.672);
    assert_eq!(a.Tower, TowerInfluence::Shadow { TwrShad: 0.3, ShadHWid: 1.0, T_Shad_Refpt: 2.432 });
    assert_eq!(a.AirDens, 1.225);
    assert_eq!(a.KinVisc, 1.4639e-5);
    assert_eq!(a.DTAero, 0.004);
    assert_eq!(a.NumFoil, 10);
    assert_eq!(a.FoilNm[9], "AeroData/AWT27/AWT27_95.dat");
    assert_eq!(a.BldNodes, 10);
    let e0 = &a.elements[0];
    assert_eq!((e0.RNodes, e0.DRNodes, e0.Chord, e0.NFoil), (1.81265, 1.2573, 0.859, 1));
    assert!((e0.AeroTwst - 5.80f64.to_radians()).abs() < 1e-15);
    let e9 = &a.elements[9];
    assert_eq!((e9.RNodes, e9.Chord, e9.NFoil), (13.12835, 0.493, 10));
    assert_eq!(a.MultiTab, MultiTab::Single);
    assert!(matches!(a.Wind, WindFileKind::HubHeight { .. }));
    // AWT27_05.dat: first and last rows, Beddoes lines.
    let f = &a.airfoils[0];
    assert_eq!(f.NTables, 1);
    assert_eq!(f.NLIFT(), 195 - 14);
    assert!((f.AL[0] + std::f64::consts::PI).abs() < 1e-15);
    assert_eq!((f.tables[0].CL[0], f.tables[0].CD[0]), (0.0, 0.012));
    assert_eq!((f.tables[0].CL[1], f.tables[0].CD[1]), (0.1255, 0.016));
    let b = f.tables[0].beddoes.as_ref().unwrap();
    assert!((b.AOL - (-4.245f64).to_radians()).abs() < 1e-15);
    assert_eq!((b.CNA, b.CNS, b.CNSL, b.CDO), (6.009, 1.809, -1.0, 0.01072));
    assert_eq!(f.tables[0].StallAngle, Some(13.0));
}

#[test]
fn test06_backslashes_and_upper_case_dat() {
    let a = ad(6);
    assert_eq!(a.FoilNm[0], "AeroData\\AOC\\S814_1.DAT");
    assert!(a.airfoils[0].path.ends_with("AeroData/AOC/S814_1.dat"));
    let f = &a.airfoils[0];
    // First row has a trailing comment; last row too.
    assert_eq!((f.tables[0].CL[0], f.tables[0].CD[0]), (0.137, 0.0547));
    assert_eq!(*f.tables[0].CL.last().unwrap(), 0.137);
    assert_eq!(a.InfModel, InfModel::Equil);
    assert_eq!(a.TLModel, TipLoss::Prandtl);
    assert_eq!(a.StallMod, StallMod::Steady);
}

#[test]
fn test10_use_cm_and_print_flags() {
    let a = ad(10);
    assert!(a.UseCm);
    assert_eq!(a.BldNodes, 21);
    let printed: Vec<usize> = a.elements.iter().enumerate().filter(|(_, e)| e.PrnElm).map(|(i, _)| i + 1).collect();
    assert_eq!(printed, vec![16]);
    let f = &a.airfoils[1]; // Mod_S809_129.dat, CM column
    assert!(f.has_cm);
    assert_eq!((f.tables[0].CL[1], f.tables[0].CD[1], f.tables[0].CM[1]), (0.23, 0.2116, 0.4));
    assert_eq!(*f.tables[0].CM.last().unwrap(), 0.0);
}

#[test]
fn test13_name_without_extension_is_bladed_full_field() {
    let a = ad(13);
    assert_eq!(a.WindFile, "Wind\\WP_Baseline\\84m_12mps");
    let WindFileKind::Bladed { wnd, sum, twr } = &a.Wind else { panic!("{:?}", a.Wind) };
    assert!(wnd.ends_with("Wind/WP_Baseline/84m_12mps.wnd"));
    assert!(sum.ends_with("Wind/WP_Baseline/84m_12mps.sum"));
    assert!(twr.is_none());
}

#[test]
fn test15_renum_three_tables() {
    let a = ad(15);
    assert_eq!(a.MultiTab, MultiTab::ReNum);
    let f = &a.airfoils[1];
    assert_eq!(f.NTables, 3);
    let ids: Vec<f64> = f.tables.iter().map(|t| t.MulTabMet).collect();
    assert_eq!(ids, vec![0.3, 0.5, 1.2]);
    assert_eq!(f.tables[2].CD[0], 0.054);
    assert_eq!(f.tables[1].CL[1], 0.42561);
    let b = f.tables[2].beddoes.as_ref().unwrap();
    assert_eq!(b.CNS, 2.141);
    // EOG_01_R.WND on disk, named .wnd, no .sum: hub-height.
    assert!(matches!(&a.Wind, WindFileKind::HubHeight { path } if path.ends_with("Wind/SWRT/EOG_01_R.WND")));
}
