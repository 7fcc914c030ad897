//! The AeroDyn inputs as part of the validated turbine: `Turbine::from_deck` holds them checked
//! (errors name file, line and variable), and the run's `AeroParams` come from the turbine only.

use std::path::{Path, PathBuf};

use curvefast::aero::params::{DYNIN_MIN_MEAN_WIND_CURVEFAST, DYNIN_MIN_MEAN_WIND_FAST};
use curvefast::aero::AeroParams;
use curvefast::input::deck::Deck;
use curvefast::model::aerodyn::AeroDynModel;
use curvefast::model::Turbine;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

#[test]
fn turbine_holds_the_aerodyn_inputs() {
    let deck = Deck::load(&root().join("legacy_inputs/fast-v7.00.01a-certtest/Test01.fst")).unwrap();
    let t = Turbine::from_deck(&deck).unwrap();
    let ad = deck.aerodyn.as_ref().unwrap();
    let m = t.aerodyn.as_ref().expect("CompAero = True: the turbine holds AeroDyn's inputs");
    assert_eq!(m.elements.len(), ad.elements.len());
    assert_eq!(m.airfoils.len(), ad.airfoils.len());
    assert!(!m.curvefast);
    // AD_Init's element checks cite the primary file's HubRad and TipRad with their lines.
    let l = deck.primary.line_of("HubRad").unwrap();
    assert!(m.source.hub_rad.starts_with("HubRad, ") && m.source.hub_rad.ends_with(&format!("Test01.fst:{l}")), "{}", m.source.hub_rad);
    let p = AeroParams::from_turbine(&t).unwrap();
    assert_eq!(p.elements, m.elements);
    assert_eq!(p.airfoils, m.airfoils);
    assert_eq!(p.dynin_min_mean_wind(), DYNIN_MIN_MEAN_WIND_FAST);
    p.validate().unwrap();

    // No aerodynamics: no AeroDyn parameters.
    let mut off = deck.clone();
    off.primary.CompAero = false;
    let t = Turbine::from_deck(&off).unwrap();
    assert!(t.aerodyn.is_none() && AeroParams::from_turbine(&t).is_none());
}

#[test]
fn curvefast_deck_moves_the_dynin_threshold() {
    let deck = Deck::load(&root().join("examples/curve1500/Curve1500.fst")).unwrap();
    let t = Turbine::from_deck(&deck).unwrap();
    assert!(t.aerodyn.as_ref().unwrap().curvefast);
    assert_eq!(AeroParams::from_turbine(&t).unwrap().dynin_min_mean_wind(), DYNIN_MIN_MEAN_WIND_CURVEFAST);
}

#[test]
fn bad_aerodyn_tables_name_file_line_and_variable() {
    let deck = Deck::load(&root().join("legacy_inputs/fast-v7.00.01a-certtest/Test01.fst")).unwrap();
    let mut ad = deck.aerodyn.clone().unwrap();
    let n = ad.airfoils.len();
    ad.elements[3].NFoil = n + 5;
    let e = AeroDynModel::from_input(&ad, Some(&deck.primary)).unwrap_err().to_string();
    let l = ad.line_of("RNodes(4)").unwrap();
    assert!(e.contains(&format!("Test01_AD.ipt:{l}: NFoil ")), "{e}");
    assert!(e.contains(&format!("between 1 and {n} (found {})", n + 5)), "{e}");

    let mut ad = deck.aerodyn.clone().unwrap();
    ad.DTAero = 0.0;
    let e = AeroDynModel::from_input(&ad, None).unwrap_err().to_string();
    assert!(e.contains("Test01_AD.ipt") && e.contains("DTAero") && e.contains("must be positive"), "{e}");

    // The same check through the whole deck: Turbine::from_deck refuses it.
    let mut bad = deck.clone();
    bad.aerodyn.as_mut().unwrap().elements[0].NFoil = n + 1;
    let e = Turbine::from_deck(&bad).unwrap_err().to_string();
    assert!(e.contains("Test01_AD.ipt:") && e.contains("NFoil"), "{e}");
}
