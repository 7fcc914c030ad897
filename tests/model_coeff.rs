//! Coeff and the initial conditions on a synthetic turbine with known answers: a uniform
//! cantilever blade (Rayleigh estimate of the first flap frequency, Southwell stiffening), the
//! twisted shape functions of an untwisted blade, InitBlDefl, and the DOF layout.

use std::f64::consts::PI;

use curvefast::model::dofs::*;
use curvefast::model::{AeroNodes, BladeStations, TowerStations, Turbine};

/// Uniform-load static deflection (6x^2 - 4x^3 + x^4)/3: 1 at the tip.
const STATIC_SHAPE: [f64; 5] = [2.0, -4.0 / 3.0, 1.0 / 3.0, 0.0, 0.0];

const L: f64 = 30.0; // flexible blade length
const EI: f64 = 2.0e8;
const MU: f64 = 100.0;

fn turbine(num_bl: usize, twist_deg: f64, rot_speed: f64) -> Turbine {
    let mut t = Turbine::blank(num_bl);
    t.general.ADAMSPrep = 1;
    t.sim.DT = 0.01;
    t.env.Gravity = 0.0;
    t.init.RotSpeed = rot_speed;
    let c = &mut t.conf;
    c.HubRad = 0.0;
    c.TipRad = L;
    c.PreCone = vec![0.0; num_bl];
    c.TowerHt = 60.0;
    c.Twr2Shft = 2.0;
    c.Delta3 = 0.0;
    t.mass.TipMass = vec![0.0; num_bl];
    t.cont.BlPitch = vec![0.0; num_bl];
    t.cont.TTpBrDp = vec![9999.0; num_bl];
    t.blades.BldFDamp = vec![[1.0, 1.0]; num_bl];
    t.blades.BldEDamp = vec![[1.0]; num_bl];
    t.blades.FStTunr = vec![[1.0, 1.0]; num_bl];
    t.modes.BldFl1Sh = vec![STATIC_SHAPE; num_bl];
    t.modes.BldFl2Sh = vec![[0.0, 0.0, 0.0, 2.0, -1.0]; num_bl];
    t.modes.BldEdgSh = vec![STATIC_SHAPE; num_bl];
    t.modes.TwFAM1Sh = STATIC_SHAPE;
    t.modes.TwFAM2Sh = [0.0, 0.0, 0.0, 2.0, -1.0];
    t.modes.TwSSM1Sh = STATIC_SHAPE;
    t.modes.TwSSM2Sh = [0.0, 0.0, 0.0, 2.0, -1.0];
    t.tower.TwrNodes = 40;
    t.tower.TwrFADmp = [1.0, 1.0];
    t.tower.TwrSSDmp = [1.0, 1.0];
    t.tower.FAStTunr = [1.0, 1.0];
    t.tower.SSStTunr = [1.0, 1.0];
    t.features.FlapDOF1 = true;
    t.features.EdgeDOF = true;
    t.features.GenDOF = true;
    let st = BladeStations {
        BlFract: vec![0.0, 1.0],
        AerCen: vec![0.25, 0.25],
        StrcTwst: vec![twist_deg.to_radians(); 2],
        BMassDen: vec![MU; 2],
        FlpStff: vec![EI; 2],
        EdgStff: vec![4.0 * EI; 2],
        ..Default::default()
    };
    let tw = TowerStations {
        HtFract: vec![0.0, 1.0],
        TMassDen: vec![1000.0; 2],
        TwFAStif: vec![1.0e10; 2],
        TwSSStif: vec![1.0e10; 2],
        ..Default::default()
    };
    let n = 60;
    let dr = L / n as f64;
    let aero = AeroNodes {
        RElm: (0..n).map(|j| (j as f64 + 0.5) * dr).collect(),
        Twist: vec![0.0; n],
        Chord: vec![1.0; n],
        AirDens: 1.225,
        DTAero: 0.01,
    };
    t.complete(&vec![st; num_bl], &tw, &aero).unwrap();
    t
}

#[test]
fn uniform_cantilever_frequencies() {
    let t = turbine(3, 0.0, 0.0);
    // exact first cantilever frequency 3.516/(2 pi) sqrt(EI/(mu L^4)); the Rayleigh quotient
    // of the static shape is 0.4% above it
    let exact = 3.5160 / (2.0 * PI) * (EI / (MU * L.powi(4))).sqrt();
    let f = t.modes.FreqBF[0][0][0];
    assert!(f > exact && f < 1.006 * exact, "flap 1: {f} vs {exact}");
    let fe = t.modes.FreqBE[0][0][0];
    assert!((fe / f - 2.0).abs() < 1e-9, "edge is 4x stiffer: {fe} vs {f}");
    // no tip mass: with and without tip mass agree; no rotation: no stiffening
    assert_eq!(t.modes.FreqBF[0][0][0], t.modes.FreqBF[0][0][1]);
    assert_eq!(t.modes.FreqBF[0][0][1], t.modes.FreqBF[0][0][2]);
    // mass integrals of a uniform blade
    assert!((t.mass.BldMass[0] - MU * L).abs() < 1e-9);
    assert!((t.mass.BldCG[0] - L / 2.0).abs() < 1e-9);
    assert!((t.mass.SecondMom[0] - MU * L.powi(3) / 3.0).abs() / (MU * L.powi(3) / 3.0) < 1e-3);
    // damping: 1% of critical on the mode without tip mass
    let c = t.blades.CBF[0][0][0];
    let k = t.blades.KBF[0][0][0];
    assert!((c - 0.01 * k / (PI * f)).abs() < 1e-9 * c);
    // tower: uniform, no top-mass effect in FreqTFA[.][0]
    let ft = t.modes.FreqTFA[0][0];
    let exact_t = 3.5160 / (2.0 * PI) * (1.0e10 / (1000.0 * 60.0f64.powi(4))).sqrt();
    assert!(ft > exact_t && ft < 1.006 * exact_t, "tower: {ft} vs {exact_t}");
    assert_eq!(t.modes.FreqTSS[0][0], ft);
}

#[test]
fn centrifugal_stiffening_is_southwell_like() {
    let omega = 2.0;
    let t = turbine(3, 0.0, omega);
    let f0 = t.modes.FreqBF[0][0][1] * 2.0 * PI;
    let f = t.modes.FreqBF[0][0][2] * 2.0 * PI;
    // first flap mode of a uniform cantilever at the rotor centre: Southwell coefficient ~1.19
    let s = (f * f - f0 * f0) / (omega * omega);
    assert!((s - 1.19).abs() < 0.03, "Southwell coefficient {s}");
}

#[test]
fn twisted_shapes_of_an_untwisted_and_a_twisted_blade() {
    let t = turbine(2, 0.0, 0.0);
    let b = &t.blades;
    let tip = b.TipNode;
    // Phi1 (flap 1 along xb) integrates back to the shape: 1 at the tip, slope 4/3 / L
    let phi1 = b.TwistedSF[0][0][0][tip];
    assert!((phi1[0] - 1.0).abs() < 2e-3, "tip {}", phi1[0]);
    assert!((phi1[1] - (4.0 / 3.0) / L).abs() < 1e-3 / L, "slope {}", phi1[1]);
    assert_eq!(b.TwistedSF[0][1][0][tip][0], 0.0); // no twist: no Psi component of flap
    // axial-reduction term at the tip: the integral of slope^2 over the blade (RtHS applies
    // the 1/2), here (1/L) * integral of (4x - 4x^2 + 4x^3/3)^2 = 8/(7L)
    let ax = b.AxRedBld[0][0][0][tip];
    let exact = 8.0 / 7.0 / L;
    assert!((ax - exact).abs() / exact < 2e-3, "{ax} vs {exact}");
    // a 90 deg twist turns flap into -Psi and edge into Phi
    let t = turbine(2, 90.0, 0.0);
    let b = &t.blades;
    assert!(b.TwistedSF[0][0][0][tip][0].abs() < 1e-9);
    assert!((b.TwistedSF[0][1][0][tip][0] + 1.0).abs() < 2e-3);
    assert!((b.TwistedSF[0][0][2][tip][0] - 1.0).abs() < 2e-3);
}

#[test]
fn initial_blade_deflection_reaches_the_requested_tip_position() {
    let mut t = turbine(3, 20.0, 1.0);
    t.init.OoPDefl = 0.5;
    t.init.IPDefl = -0.2;
    t.cont.BlPitch = vec![0.1, 0.2, 0.3];
    let ic = t.initial_conditions();
    let tip = t.blades.TipNode;
    for k in 0..3 {
        let sf = &t.blades.TwistedSF[k];
        let (cp, sp) = (t.cont.BlPitch[k].cos(), t.cont.BlPitch[k].sin());
        let q1 = ic.Q[t.dofs.DOF_BF[k][0]];
        let qe = ic.Q[t.dofs.DOF_BE[k][0]];
        let oop = q1 * (sf[0][0][tip][0] * cp + sf[1][0][tip][0] * sp) + qe * (sf[0][2][tip][0] * cp + sf[1][2][tip][0] * sp);
        let ip = q1 * (-sf[0][0][tip][0] * sp + sf[1][0][tip][0] * cp) + qe * (-sf[0][2][tip][0] * sp + sf[1][2][tip][0] * cp);
        assert!((oop - 0.5).abs() < 1e-12 && (ip + 0.2).abs() < 1e-12, "blade {k}: {oop} {ip}");
        assert_eq!(ic.Q[t.dofs.DOF_BF[k][1]], 0.0);
    }
    assert!(ic.warnings.is_empty());
    assert_eq!(ic.QD[DOF_GeAz], 1.0);
    // with the edge mode off, the flap mode alone is fitted in the least-squares sense
    let mut t = turbine(3, 20.0, 1.0);
    t.features.EdgeDOF = false;
    t.init.OoPDefl = 0.5;
    t.init.IPDefl = -0.2;
    t.cont.BlPitch = vec![0.0; 3];
    let ic = t.initial_conditions();
    assert!(ic.Q[t.dofs.DOF_BF[0][0]] != 0.0);
    // the 2x2 system is still regular (flap has an in-plane part through twist), so FAST
    // solves it exactly and gives the disabled edge DOF a fixed value
    assert!(ic.Q[t.dofs.DOF_BE[0][0]] != 0.0);
}

#[test]
fn dof_layout_and_start_up_flags() {
    let t = turbine(3, 0.0, 0.0);
    assert_eq!(t.dofs.NDOF, 27);
    assert_eq!(t.dofs.NDOF_FAST, 24);
    assert_eq!(t.dofs.n_active(), 3 + 3 + 1);
    assert!(t.dofs.DOF_Flag[DOF_GeAz]);
    for k in 0..3 {
        assert!(!t.dofs.DOF_Flag[t.dofs.DOF_BT[k][0]], "torsion off for FAST shapes");
    }
    let e = t.dofs.enabled_index_arrays(&t.dofs.DOF_Flag);
    assert_eq!(e.PS, vec![DOF_GeAz, 15, 19, 23, 16, 20, 24]);
    let t2 = turbine(2, 0.0, 0.0);
    assert_eq!(t2.dofs.NDOF, 24);
    assert_eq!(t2.dofs.NAug, 25);
    // QAzimInit: Azimuth 0, AzimB1Up 0 -> 270 deg
    assert!((t2.init.QAzimInit - 1.5 * PI).abs() < 1e-12);
    let mut t3 = Turbine::blank(3);
    t3.features.TorsDOF = true;
    t3.conf.TipRad = 1.0;
    let err = t3.complete(&vec![BladeStations::default(); 3], &TowerStations::default(), &AeroNodes::default());
    assert!(matches!(err, Err(curvefast::Error::Unsupported(_))));
}
