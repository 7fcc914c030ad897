//! Section 3.5.2 with the curved geometry: the blade gage moments of a swept blade, parked
//! with blade 1 horizontal and feathered and every DOF off (a static state under gravity), equal the moment
//! of the outboard weight about the gage point computed here from the blade's reference axis
//! (PrecrvRef, PreswpRef) and node masses, and the sweep makes the torsional gage moment
//! (SpnMLzb) substantial.

mod curve_dyn_support;
use curve_dyn_support::*;

use curvefast::output::calcouts::OutputParams;
use curvefast::channels::{resolve, OutChannelSpec};
use curvefast::sim::{MemorySink, RunConfig, Simulation};
use curvefast::structure::params::{Dofs, StructParams, MAXDOF};
use curvefast::structure::rths::StructInputs;

#[test]
fn swept_gage_moments_use_the_curved_arms() {
    let deck = test13();
    let t = turbine(&deck, Some(&data("WP_Swept0_CurveFAST_Blade.dat")), |p| {
        vacuum(p);
        p.Gravity = 9.80665;
        p.FlapDOF1 = false;
        p.FlapDOF2 = false;
        p.EdgeDOF = false;
        p.TorsDOF = false;
        p.Azimuth = 90.0;
        // feathered: the in-plane presweep (along j2) is horizontal, across the weight
        p.BlPitch = vec![std::f64::consts::FRAC_PI_2; 3];
    })
    .expect("turbine");
    let p = StructParams::from_turbine(&t);
    let ic = t.initial_conditions();
    let mut q0 = [0.0; MAXDOF];
    for i in 0..ic.Q.len() {
        q0[i] = ic.Q[i];
    }
    let gages = vec![2usize, 8, 12];
    let op = OutputParams { TipRad: t.conf.TipRad, BldGagNd: gages.clone(), ..Default::default() };
    let mut inputs = StructInputs::default();
    for k in 0..3 {
        inputs.BlPitch[k] = t.cont.BlPitch[k];
    }
    let cfg = RunConfig { DT: 0.01, TMax: 0.01, TStart: 0.0, DecFact: 1, SttsTime: 1e9 };
    let mut sim = Simulation::new(p.clone(), op, Dofs::default(), &q0, &[0.0; MAXDOF], inputs, cfg).unwrap();
    let mut names = Vec::new();
    for g in 1..=3 {
        for c in ["x", "y", "z"] {
            names.push((format!("Spn{g}ML{c}b1"), 1));
        }
    }
    let mut sink = MemorySink { channels: resolve(&names, &OutChannelSpec { NumBl: 3, NBlGages: 3, ..Default::default() }, std::path::Path::new("t.fst")).unwrap(), ..Default::default() };
    sim.step(&mut Quiet, &mut sink).unwrap();
    let row = sink.rows.last().unwrap();

    let cs = &sim.rths.cs;
    let (j1, j2, j3, z2) = (cs.j1[0], cs.j2[0], cs.j3[0], cs.z2);
    let b = &t.blades;
    let at = |j: usize| {
        let r = if j == b.BldNodes { b.BldFlexL } else { b.RNodes[j] };
        j1 * b.RefAxisxb[0][j] + j2 * b.RefAxisyb[0][j] + j3 * r
    };
    let g = 9.80665;
    let mut worst_z: f64 = 0.0;
    for (gi, &gn) in gages.iter().enumerate() {
        let pg = at(gn);
        let mut m = (at(b.BldNodes) - pg).cross(&(z2 * (-g * t.mass.TipMass[0])));
        for j in (gn + 1)..b.BldNodes {
            m += (at(j) - pg).cross(&(z2 * (-g * b.MassB[0][j] * b.DRNodes[j])));
        }
        // the outboard half of the gage element, along its (undeflected, curved) axis
        let n = &cs.nodes[0][gn];
        m += (n.n3 * (0.25 * b.DRNodes[gn])).cross(&(z2 * (-g * b.MassB[0][gn] * 0.5 * b.DRNodes[gn])));
        let want = [m.dot(&n.n1) * 1e-3, m.dot(&n.n2) * 1e-3, m.dot(&n.n3) * 1e-3];
        for c in 0..3 {
            let got = row[3 * gi + c];
            assert!((got - want[c]).abs() < 1e-6 * (1.0 + want[c].abs()), "gage {} component {c}: {got} vs {}", gi + 1, want[c]);
        }
        worst_z = worst_z.max(want[2].abs());
    }
    // the presweep's lever arm twists the blade under its own weight
    eprintln!("largest torsional gage moment {worst_z:.2} kN·m");
    assert!(worst_z > 1.0, "torsional gage moment {worst_z} kN·m");
}
