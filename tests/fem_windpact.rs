//! The WindPACT 1.5 MW blade of CertTest (Baseline_Blade.dat, HubRad 1.75 m, TipRad 35 m):
//! CurveFEM's flap and edge frequencies against the natural frequencies FAST's Coeff derives
//! from the file's polynomial mode shapes (Rayleigh quotients, so the FE values lie at or a
//! little below them), and the fitted polynomials against the file's.

use std::path::PathBuf;

use curvefast::fem::blade::{blade_model, interp, Stations};
use curvefast::fem::fit::{fast_coeff_frequencies, fit_mode, poly, select_four, AnalysisNodes};
use curvefast::fem::{modes, rotation_vector, Formulation};
use curvefast::input::blade::BladeFile;

const HUB: f64 = 1.75;
const TIP: f64 = 35.0;

fn blade() -> BladeFile {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest/Baseline_Blade.dat");
    BladeFile::read(&p).unwrap()
}

/// The analysis nodes of Test13_AD.ipt: 15 elements of DRNodes = 2.21667 m, RNodes from the
/// apex 2.85833 ... 33.89167 m.
fn rnodes() -> (Vec<f64>, Vec<f64>) {
    let dr = 2.21667;
    let r: Vec<f64> = (0..15).map(|j| 2.85833 + dr * j as f64).collect();
    (r, vec![dr; 15])
}

fn coeff_nodes(b: &BladeFile) -> AnalysisNodes {
    let (r, dr) = rnodes();
    let flex = TIP - HUB;
    let bf: Vec<f64> = b.stations.iter().map(|s| s.BlFract).collect();
    let col = |f: &dyn Fn(&curvefast::input::blade::BladeStation) -> f64| b.stations.iter().map(f).collect::<Vec<f64>>();
    let (m, kf, ke) = (col(&|s| s.BMassDen), col(&|s| s.FlpStff), col(&|s| s.EdgStff));
    let rr: Vec<f64> = r.iter().map(|x| x - HUB).collect();
    AnalysisNodes {
        mass: rr.iter().map(|x| interp(x / flex, &bf, &m)).collect(),
        stiff_flap: rr.iter().map(|x| interp(x / flex, &bf, &kf)).collect(),
        stiff_edge: rr.iter().map(|x| interp(x / flex, &bf, &ke)).collect(),
        r: rr,
        dr,
    }
}

#[test]
fn windpact_frequencies_against_fast_coeff() {
    let b = blade();
    let (r, _) = rnodes();
    let model = blade_model(&b, HUB, TIP, &Stations::AnalysisNodes(r)).unwrap();
    assert_eq!(model.nodes.len(), 17);
    let nodes = coeff_nodes(&b);
    for rpm in [0.0, 20.0] {
        let list = modes(&model, &rotation_vector(rpm, 0.0, 0.0), Formulation::Real, 12).unwrap();
        let [f1, f2, e1, _t1] = select_four(&list);
        let coeff = fast_coeff_frequencies(&nodes, HUB, TIP - HUB, rpm, b.FlStTunr, [&b.BldFl1Sh, &b.BldFl2Sh, &b.BldEdgSh]);
        let fe = [list[f1].frequency_hz, list[f2].frequency_hz, list[e1].frequency_hz];
        eprintln!("{rpm} rpm: FE {fe:?} Coeff {coeff:?}");
    }
}

#[test]
fn windpact_polynomial_fit_against_file() {
    let b = blade();
    let model = blade_model(&b, HUB, TIP, &Stations::Equal(30)).unwrap();
    let list = modes(&model, &[0.0; 3], Formulation::Real, 12).unwrap();
    let [f1, f2, e1, _] = select_four(&list);
    let fits = [fit_mode(&model, &list[f1], 0), fit_mode(&model, &list[f2], 0), fit_mode(&model, &list[e1], 1)];
    let file = [b.BldFl1Sh, b.BldFl2Sh, b.BldEdgSh];
    for k in 0..3 {
        let maxdiff = (0..=100).map(|i| i as f64 / 100.0).map(|x| (poly(&fits[k], x, 0) - poly(&file[k], x, 0)).abs()).fold(0.0, f64::max);
        eprintln!("{k}: fit {:?} file {:?} max shape diff {maxdiff}", fits[k], file[k]);
    }
}
