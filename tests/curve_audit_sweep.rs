//! Issue 6 audit, sweep-corrected aerodynamics end to end (section 3.4.2, Fig. 3.4): the
//! structure's element frames for the swept Curve1500 blade (te3 = deflected spanwise axis,
//! the rows AeroDyn's markers get) fed to `aero::sweep::sweep_correction` give the local sweep
//! angle Λ = γ − β computed here from the blade file's PreswpRef column alone: γ the angle of
//! the reference-axis tangent (central differences over the node radii), β that of the
//! node's position vector from the apex. Aft sweep (PreswpRef > 0, toward j2, the trailing
//! edge) is Λ > 0; te1 and te2, on which AeroDyn resolves the relative velocity, are normal
//! to te3.

use std::path::PathBuf;

use curvefast::aero::sweep::sweep_correction;
use curvefast::aero::types::Marker;
use curvefast::input::blade::BladeFile;
use curvefast::input::deck::Deck;
use curvefast::model::Turbine;
use curvefast::structure::params::{StructParams, MAXDOF};
use curvefast::structure::rths::RtHS;
use nalgebra::{Matrix3, Vector3};

fn rows(a: &Vector3<f64>, b: &Vector3<f64>, c: &Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(a.x, a.y, a.z, b.x, b.y, b.z, c.x, c.y, c.z)
}

#[test]
fn sweep_angle_from_the_structure_frames_matches_preswpref() {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("examples/curve1500");
    let deck = Deck::load(&dir.join("Curve1500.fst")).unwrap();
    let t = Turbine::from_deck(&deck).unwrap();
    let p = StructParams::from_turbine(&t);
    let mut r = RtHS::new(&p);
    r.kinematics(&p, &[0.0; MAXDOF], &[0.0; MAXDOF], &[0.0; curvefast::structure::MAXBL]);

    // independent: PreswpRef at the nodes (linear in BlFract), central differences
    let bf = BladeFile::read(&dir.join("Curve1500_Swept_CurveFAST_Blade.dat")).unwrap();
    let xs: Vec<f64> = bf.stations.iter().map(|s| s.BlFract).collect();
    let ys: Vec<f64> = bf.stations.iter().map(|s| s.adams.as_ref().unwrap().PreswpRef).collect();
    let (hub, flex) = (deck.primary.HubRad, t.blades.BldFlexL);
    let mut rn = t.blades.RNodes.clone();
    rn.push(flex);
    let h: Vec<f64> = rn.iter().map(|&x| curvefast::fem::blade::interp(x / flex, &xs, &ys)).collect();
    let n = t.blades.BldNodes;
    let root = Marker { orientation: rows(&r.cs.i1[0], &r.cs.i2[0], &r.cs.i3[0]), ..Default::default() };
    let mut lam_tip = 0.0;
    for j in 0..n {
        let (r0, h0) = if j == 0 { (0.0, ys[0]) } else { (rn[j - 1], h[j - 1]) };
        let gamma = ((h[j + 1] - h0) / (rn[j + 1] - r0)).atan();
        let beta = (h[j] / (hub + rn[j])).atan();
        let tr = &r.cs.nodes[0][j];
        let el = Marker { position: r.blade[0][j].rS, orientation: rows(&tr.te1, &tr.te2, &tr.te3), ..Default::default() };
        let s = sweep_correction(&root, &r.rP, &el);
        assert!((s.lambda - (gamma - beta)).abs() < 1e-6, "node {}: Λ {} vs γ − β = {}", j + 1, s.lambda.to_degrees(), (gamma - beta).to_degrees());
        assert!((s.cd_factor - 1.0 / s.lambda.cos().powi(2)).abs() < 1e-12);
        assert!(tr.te1.dot(&tr.te3).abs() < 1e-12 && tr.te2.dot(&tr.te3).abs() < 1e-12 && (tr.te3.norm() - 1.0).abs() < 1e-12);
        if h[j] > 0.05 {
            assert!(s.lambda > 0.0, "aft sweep is positive (node {})", j + 1);
        } else if h[j + 1] == 0.0 {
            assert_eq!(s.lambda, 0.0, "unswept inboard node {}", j + 1);
        }
        lam_tip = s.lambda;
    }
    // docs/curvefast-aero.md quotes Λ = 9.9° at the tip of the undeflected blade (the last
    // analysis node is half an element inboard of it)
    eprintln!("Λ at the outermost analysis node {:.3}°", lam_tip.to_degrees());
    assert!(lam_tip.to_degrees() > 8.0 && lam_tip.to_degrees() < 10.5, "{}", lam_tip.to_degrees());
}
