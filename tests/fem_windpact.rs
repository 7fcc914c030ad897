//! The WindPACT 1.5 MW blade of CertTest (Baseline_Blade.dat, HubRad 1.75 m, TipRad 35 m):
//! CurveFEM's flap and edge frequencies against the natural frequencies FAST's Coeff derives
//! from the file's polynomial mode shapes (Rayleigh quotients, so the FE values lie at or a
//! little below them), and the fitted polynomials against the file's.

use std::path::PathBuf;

use curvefast::fem::blade::{blade_model, interp, Stations};
use curvefast::fem::fit::{fast_coeff_frequencies, fit_mode, poly, select_four, AnalysisNodes};
use curvefast::fem::assembly::assemble;
use curvefast::fem::{modes, rotation_vector, Formulation, ModeKind};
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

/// Nodal DOFs of a FAST polynomial shape on the FE model: displacement along j1 (flap) or
/// j2 (edge) and the matching slope rotation.
fn poly_dofs(model: &curvefast::fem::Model, c: &[f64; 5], comp: usize) -> nalgebra::DVector<f64> {
    let mut q = nalgebra::DVector::zeros(model.n_dof());
    let z0 = model.nodes[0].pos[2];
    let len = model.nodes[model.tip].pos[2] - z0;
    for (i, n) in model.nodes.iter().enumerate() {
        let x = (n.pos[2] - z0) / len;
        let (v, d) = (poly(c, x, 0), poly(c, x, 1) / len);
        if comp == 0 {
            q[6 * i] = v;
            q[6 * i + 4] = d;
        } else {
            q[6 * i + 1] = v;
            q[6 * i + 3] = -d;
        }
    }
    q
}

#[test]
fn windpact_frequencies_against_fast_coeff() {
    let b = blade();
    let (r, _) = rnodes();
    // Table 2.1: FE nodes at the root, the 15 analysis nodes and the tip.
    let model = blade_model(&b, HUB, TIP, &Stations::AnalysisNodes(r)).unwrap();
    assert_eq!(model.nodes.len(), 17);
    let nodes = coeff_nodes(&b);
    let shapes = [&b.BldFl1Sh, &b.BldFl2Sh, &b.BldEdgSh];
    for rpm in [0.0, 20.0] {
        let w = rotation_vector(rpm, 0.0, 0.0);
        let list = modes(&model, &w, Formulation::Real, 12).unwrap();
        let [f1, f2, e1, t1] = select_four(&list);
        assert_eq!(
            [list[f1].kind, list[f2].kind, list[e1].kind, list[t1].kind],
            [ModeKind::Flap, ModeKind::Flap, ModeKind::Edge, ModeKind::Torsion]
        );
        let coeff = fast_coeff_frequencies(&nodes, HUB, TIP - HUB, rpm, b.FlStTunr, shapes);
        let fe = [list[f1].frequency_hz, list[f2].frequency_hz, list[e1].frequency_hz];
        // FAST's Coeff integrates midpoint values on the 15 analysis elements and so misses the
        // stiff root of the table (BlFract 0-0.021) that the FE root element keeps: the two
        // agree within 1.5%.
        for k in 0..3 {
            assert!((fe[k] - coeff[k]).abs() < 0.015 * coeff[k], "{rpm} rpm mode {k}: FE {} vs Coeff {}", fe[k], coeff[k]);
        }
        // Rayleigh's principle on the FE model itself: the file's polynomials are admissible
        // trial shapes, so their quotients lie at or above the FE's first flap and edge values.
        let sys = assemble(&model, &w).unwrap();
        let kk = sys.stiffness();
        for (shape, comp, fe_f) in [(shapes[0], 0, fe[0]), (shapes[2], 1, fe[2])] {
            let q = poly_dofs(&model, shape, comp);
            let rq = ((q.transpose() * &kk * &q)[0] / (q.transpose() * &sys.m * &q)[0]).sqrt() / (2.0 * std::f64::consts::PI);
            assert!(rq >= fe_f * (1.0 - 1e-9) && rq < fe_f * 1.03, "{rpm} rpm: Rayleigh quotient {rq} vs FE {fe_f}");
        }
        if rpm > 0.0 {
            // Centrifugal stiffening raises flap; edge gains less (spin softening).
            let zero = modes(&model, &[0.0; 3], Formulation::Real, 12).unwrap();
            let [z1, _, ze, _] = select_four(&zero);
            assert!(fe[0] / zero[z1].frequency_hz > fe[2] / zero[ze].frequency_hz);
        }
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
    let nodes = coeff_nodes(&b);
    let coeff_fit = fast_coeff_frequencies(&nodes, HUB, TIP - HUB, 0.0, b.FlStTunr, [&fits[0], &fits[1], &fits[2]]);
    let coeff_file = fast_coeff_frequencies(&nodes, HUB, TIP - HUB, 0.0, b.FlStTunr, [&file[0], &file[1], &file[2]]);
    // The x^2..x^6 basis is ill-conditioned (coefficients trade off against each other), so
    // the comparison is on the shapes they describe and on the frequencies FAST derives.
    for (k, tol) in [(0, 0.02), (1, 0.04), (2, 0.01)] {
        assert!((fits[k].iter().sum::<f64>() - 1.0).abs() < 1e-12, "tip value 1");
        let maxdiff = (0..=100).map(|i| i as f64 / 100.0).map(|x| (poly(&fits[k], x, 0) - poly(&file[k], x, 0)).abs()).fold(0.0, f64::max);
        assert!(maxdiff < tol, "mode {k}: fit {:?} file {:?}: shapes differ by {maxdiff}", fits[k], file[k]);
        assert!((coeff_fit[k] - coeff_file[k]).abs() < 0.02 * coeff_file[k], "mode {k}: {} vs {}", coeff_fit[k], coeff_file[k]);
    }
}
