//! Shared set-up of the CurveFAST dynamics tests: the WindPACT 1.5 MW deck of CertTest 13
//! with its blade files swapped for CurveFAST ones (tests/data/curve, written by `curvefem`
//! from tests/data/curve/*.fem), run without aerodynamics or controls.
#![allow(dead_code, non_snake_case)]

use std::path::{Path, PathBuf};

use curvefast::input::blade::BladeFile;
use curvefast::input::deck::Deck;
use curvefast::input::fst::PrimaryFile;
use curvefast::model::{AeroNodes, Turbine};
use curvefast::output::calcouts::{OutputInputs, OutputParams};
use curvefast::sim::driver::InitialState;
use curvefast::sim::{MemorySink, RunConfig, SimForcing, Simulation};
use curvefast::structure::params::{Dofs, StructParams, MAXDOF};
use curvefast::structure::rths::{Forcing, Loads, NoForcing, RtHS, StructInputs};

pub fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

pub fn data(name: &str) -> PathBuf {
    root().join("tests/data/curve").join(name)
}

pub fn test13() -> Deck {
    Deck::load(&root().join("legacy_inputs/fast-v7.00.01a-certtest/Test13.fst")).expect("Test13 deck")
}

/// Every DOF off, no gravity, no aerodynamics, rotor parked: the blade modes alone.
pub fn vacuum(p: &mut PrimaryFile) {
    p.Gravity = 0.0;
    p.CompAero = false;
    p.RotSpeed = 0.0;
    p.GenDOF = false;
    p.DrTrDOF = false;
    p.YawDOF = false;
    p.TeetDOF = false;
    p.TwFADOF1 = false;
    p.TwFADOF2 = false;
    p.TwSSDOF1 = false;
    p.TwSSDOF2 = false;
    p.OoPDefl = 0.0;
    p.IPDefl = 0.0;
}

/// The deck's turbine with `blade` (a blade file path) on every blade and `edit` applied to
/// the primary file.
pub fn turbine(deck: &Deck, blade: Option<&Path>, edit: impl FnOnce(&mut PrimaryFile)) -> curvefast::Result<Turbine> {
    let mut p = deck.primary.clone();
    edit(&mut p);
    let bf = match blade {
        Some(path) => BladeFile::read(path)?,
        None => deck.blades[0].clone(),
    };
    turbine_with_blade(deck, &bf, p)
}

/// The deck's turbine with the blade file `bf` on every blade and the primary file `p`.
pub fn turbine_with_blade(deck: &Deck, bf: &BladeFile, p: PrimaryFile) -> curvefast::Result<Turbine> {
    let blades: Vec<&BladeFile> = (0..p.NumBl).map(|_| bf).collect();
    let ad = deck.aerodyn.as_ref().expect("AeroDyn input");
    Turbine::from_files_with(&p, &deck.tower, &blades, None, None, &AeroNodes::from_aerodyn(ad))
}

/// No loads at all (NoForcing) as a SimForcing.
pub struct Quiet;
impl Forcing for Quiet {
    fn control(&mut self, t: f64, q: &[f64; MAXDOF], qd: &[f64; MAXDOF], r: &curvefast::structure::OtherStates, i: &mut StructInputs, d: &mut Dofs) -> curvefast::Result<()> {
        NoForcing.control(t, q, qd, r, i, d)
    }
    fn loads(&mut self, t: f64, k: &RtHS, q: &[f64; MAXDOF], qd: &[f64; MAXDOF], l: &mut Loads) -> curvefast::Result<()> {
        NoForcing.loads(t, k, q, qd, l)
    }
}
impl SimForcing for Quiet {
    fn output_inputs(&mut self, _: f64, _: &RtHS) -> OutputInputs {
        OutputInputs::default()
    }
}

/// The start of a run of `t`: the structural parameters, DOF flags and initial states as
/// the deck driver sets them, with `q_extra` added to the initial displacements.
pub fn simulation(t: &Turbine, dt: f64, tmax: f64, q_extra: &[(usize, f64)]) -> Simulation {
    simulation_with(t, StructParams::from_turbine(t), dt, tmax, q_extra)
}

/// [`simulation`] with the structural parameters given (e.g. edited).
pub fn simulation_with(t: &Turbine, p: StructParams, dt: f64, tmax: f64, q_extra: &[(usize, f64)]) -> Simulation {
    let InitialState { mut q0, qd0, dofs, inputs } = InitialState::from_turbine(t, p.NumBl);
    for &(i, v) in q_extra {
        q0[i] += v;
    }
    let cfg = RunConfig { DT: dt, TMax: tmax, TStart: 0.0, DecFact: 1, SttsTime: 1e9 };
    Simulation::new(p, OutputParams::default(), dofs, &q0, &qd0, inputs, cfg).expect("simulation")
}

/// Runs `sim` to `tmax` and returns the time and the displacements of every DOF per step.
pub fn history(sim: &mut Simulation, tmax: f64) -> (Vec<f64>, Vec<[f64; MAXDOF]>) {
    let mut sink = MemorySink::default();
    let (mut ts, mut qs) = (vec![sim.time()], vec![*sim.integ.q()]);
    while sim.time() < tmax - 1e-9 {
        sim.step(&mut Quiet, &mut sink).expect("step");
        ts.push(sim.time());
        qs.push(*sim.integ.q());
    }
    (ts, qs)
}

/// The mean frequency (Hz) of a signal from its upward zero crossings (linear interpolation).
pub fn zero_crossing_frequency(t: &[f64], x: &[f64]) -> f64 {
    let mean = x.iter().sum::<f64>() / x.len() as f64;
    let mut ups = Vec::new();
    for i in 1..x.len() {
        let (a, b) = (x[i - 1] - mean, x[i] - mean);
        if a < 0.0 && b >= 0.0 {
            ups.push(t[i - 1] + (t[i] - t[i - 1]) * (-a) / (b - a));
        }
    }
    assert!(ups.len() >= 3, "too few oscillations ({})", ups.len());
    (ups.len() - 1) as f64 / (ups[ups.len() - 1] - ups[0])
}

/// Runs `sim` to `tmax` and keeps the output channels `names` at every step.
pub fn outputs(sim: &mut Simulation, tmax: f64, names: &[&str]) -> (Vec<f64>, Vec<Vec<f64>>) {
    use curvefast::channels::{resolve, OutChannelSpec};
    let mut sink = MemorySink::default();
    let list: Vec<(String, usize)> = names.iter().map(|n| (n.to_string(), 1)).collect();
    let spec = OutChannelSpec { NumBl: sim.p.NumBl, ..Default::default() };
    sink.channels = resolve(&list, &spec, Path::new("test.fst")).expect("channels");
    while sim.time() < tmax - 1e-9 {
        sim.step(&mut Quiet, &mut sink).expect("step");
    }
    let cols = (0..names.len()).map(|c| sink.rows.iter().map(|r| r[c]).collect()).collect();
    (sink.times, cols)
}

/// RMS and maximum of the difference of two signals, as fractions of the first one's range.
pub fn diff_of_range(a: &[f64], b: &[f64]) -> (f64, f64) {
    let (lo, hi) = a.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &v| (l.min(v), h.max(v)));
    let range = (hi - lo).max(1e-30);
    let n = a.len().min(b.len());
    let (mut s, mut m) = (0.0f64, 0.0f64);
    for i in 0..n {
        let d = (a[i] - b[i]).abs();
        s += d * d;
        m = m.max(d);
    }
    ((s / n as f64).sqrt() / range, m / range)
}
