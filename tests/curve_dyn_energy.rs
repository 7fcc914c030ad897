//! Test 4 of issue 6: without damping, aerodynamics and gravity, the total mechanical energy
//! of the CurveFAST blade modes (kinetic ½ q̇ᵀ M(q) q̇ with RtHS's own mass matrix, elastic
//! ½ qᵀ K q with the eq. 3.29 stiffness) stays constant over many periods, for the swept
//! blade with all four blade DOFs (the torsion DOF included), rotor parked.

mod curve_dyn_support;
use curve_dyn_support::*;

use curvefast::structure::params::{StructParams, MAXDOF};
use curvefast::structure::rths::RtHS;
use curvefast::structure::{eval, ContStates, Inputs, OtherStates};

fn energy(p: &StructParams, dofs: &mut curvefast::structure::params::Dofs, q: &[f64; MAXDOF], qd: &[f64; MAXDOF]) -> (f64, f64) {
    let mut r = RtHS::new(p);
    let u = Inputs::new(p, Default::default());
    eval(0.0, p, dofs, &ContStates::new(q, qd), &u, &OtherStates::default(), &mut r).expect("RtHS");
    let srt = r.sets.SrtPS.as_slice().to_vec();
    let mut kin = 0.0;
    for &i in &srt {
        for &l in &srt {
            kin += 0.5 * qd[i] * r.AugMat[i][l] * qd[l];
        }
    }
    let di = p.dof_index();
    let mut ela = 0.0;
    for k in 0..p.NumBl {
        let d = [di.DOF_BF[k][0], di.DOF_BF[k][1], di.DOF_BE[k], di.DOF_BT[k]];
        for m in 0..4 {
            for l in 0..4 {
                ela += 0.5 * q[d[m]] * p.blades[k].KB4[m][l] * q[d[l]];
            }
        }
    }
    (kin, ela)
}

#[test]
fn undamped_swept_blade_conserves_energy() {
    let deck = test13();
    let t = turbine(&deck, Some(&data("WP_Swept0_CurveFAST_Blade.dat")), |p| {
        vacuum(p);
        p.FlapDOF1 = true;
        p.FlapDOF2 = true;
        p.EdgeDOF = true;
        p.TorsDOF = true;
    })
    .expect("turbine");
    let mut p = curvefast::structure::params::StructParams::from_turbine(&t);
    for b in p.blades.iter_mut() {
        assert!(b.curve);
        b.CB4 = [[0.0; 4]; 4];
    }
    let d = &t.dofs;
    // every mode of blade 1 and a torsion twist of blade 2
    let init = [(d.DOF_BF[0][0], 0.5), (d.DOF_BF[0][1], 0.05), (d.DOF_BE[0][0], 0.1), (d.DOF_BT[0][0], 0.01), (d.DOF_BT[1][0], -0.01)];
    let (dt, tmax) = (0.001, 8.0); // ten F1 periods, seventy-five T1 periods
    let mut sim = simulation_with(&t, p.clone(), dt, tmax, &init);
    let mut dofs = sim.dofs.clone();
    let (e0k, e0e) = energy(&p, &mut dofs, sim.integ.q(), sim.integ.qd());
    let e0 = e0k + e0e;
    assert!(e0e > 0.0 && e0k == 0.0);
    let mut sink = curvefast::sim::MemorySink::default();
    let mut worst: f64 = 0.0;
    let mut n = 0;
    while sim.time() < tmax - 1e-9 {
        sim.step(&mut Quiet, &mut sink).expect("step");
        n += 1;
        if n % 50 == 0 {
            let (k, e) = energy(&p, &mut dofs, sim.integ.q(), sim.integ.qd());
            worst = worst.max(((k + e) - e0).abs() / e0);
        }
    }
    eprintln!("energy {e0:.6e} J, worst relative drift {worst:.3e} over {tmax} s");
    assert!(worst < 1e-4, "energy drifts by {worst:e} of its initial value");
    // and the energy did move between kinetic and elastic (the test can fail)
    let (k, _) = energy(&p, &mut dofs, sim.integ.q(), sim.integ.qd());
    assert!(k > 1e-3 * e0);
}
