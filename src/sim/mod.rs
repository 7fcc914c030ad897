//! The glue: owns time stepping and calls inflow, aero, control and structure in order.
//!
//! [`Simulation`] is FAST v7's TimeMarch: it owns the structure's parameters, continuous
//! states (in the integrator, with their history), inputs, other states and workspace, and
//! the output buffer; one [`Simulation::step`] runs the stages of a time step in order and
//! times each in its [`Counters`]:
//!
//! 1. **integrate** (FAST's Solver): Runge-Kutta start-up then Adams-Bashforth-Moulton; each
//!    right-hand-side evaluation runs *control*, *kinematics*, *loads* (aerodynamics and the
//!    control torques through [`SimForcing`]), *assembly* and *solve* (RtHS);
//! 2. the azimuth wrap and the divergence checks;
//! 3. **outputs** (CalcOuts) on the rows that are written (TStart, DecFact).
//!
//! Aerodynamics and controls are reached only through [`SimForcing`], so that the structure
//! never calls AeroDyn: the glue passes kinematics one way and loads the other.

#![allow(non_snake_case)]

pub mod deck_forcing;
pub mod driver;
pub mod nrel5mw;
pub mod ensemble;
pub mod prepare;
pub mod warnings;

use std::time::{Duration, Instant};

use crate::counters::{Counters, Stage};
use crate::error::SimError;
use crate::output::calcouts::{calc_outs, AllOuts, OutputInputs, OutputParams};
use crate::channels::OutParam;
use crate::structure::params::*;
use crate::structure::eom::{ContStates, Inputs, OtherStates};
use crate::structure::rths::{Forcing, RtHS, StructInputs};
use crate::structure::solver::Integrator;

/// Aerodynamics and controls as the time loop sees them: the RtHS hooks of [`Forcing`],
/// plus the non-structural values CalcOuts reports (hub-height wind, generator torque, ...).
pub trait SimForcing: Forcing {
    /// The values for CalcOuts at `time`, after the step.
    fn output_inputs(&mut self, time: f64, rths: &RtHS) -> OutputInputs;
    /// Called after each output row, for the models' own per-output files (AeroDyn's `.elm`).
    fn after_output(&mut self, _time: f64) -> crate::Result<()> {
        Ok(())
    }
    /// True when a model reads the outputs of every step (a Bladed-style controller reads
    /// FAST's AllOuts, which CalcOuts fills at every step): then they are computed at every
    /// step and handed to [`Self::measured`], whether or not the row is written.
    fn measures_every_step(&self) -> bool {
        false
    }
    /// The outputs of the step just taken (only when [`Self::measures_every_step`]).
    fn measured(&mut self, _outs: &AllOuts) {}
}

/// Where written output rows go (the `.out` writer, a buffer in tests).
pub trait OutputSink {
    fn row(&mut self, time: f64, outs: &AllOuts) -> crate::Result<()>;
}

/// Collects rows in memory (tests, the scoreboard).
#[derive(Debug, Default)]
pub struct MemorySink {
    /// The channels to keep (a resolved OutList).
    pub channels: Vec<OutParam>,
    pub times: Vec<f64>,
    pub rows: Vec<Vec<f64>>,
}

impl OutputSink for MemorySink {
    fn row(&mut self, time: f64, outs: &AllOuts) -> crate::Result<()> {
        self.times.push(time);
        self.rows.push(self.channels.iter().map(|c| c.value(&outs.values)).collect());
        Ok(())
    }
}

/// Writes rows to a FAST `.out` file (WrOutput).
pub struct OutFileSink {
    pub channels: Vec<OutParam>,
    pub writer: crate::output::out_file::OutWriter,
    row: Vec<f64>,
}

impl OutFileSink {
    pub fn new(channels: Vec<OutParam>, writer: crate::output::out_file::OutWriter) -> Self {
        let row = Vec::with_capacity(channels.len());
        OutFileSink { channels, writer, row }
    }
}

impl OutputSink for OutFileSink {
    fn row(&mut self, time: f64, outs: &AllOuts) -> crate::Result<()> {
        self.row.clear();
        // FAST v7 holds AllOuts in single precision: magnitudes below its smallest normal
        // number are zero there, and an ES10.3E2 field cannot show them anyway.
        self.row.extend(self.channels.iter().map(|c| {
            let v = c.value(&outs.values);
            if v.abs() < f32::MIN_POSITIVE as f64 {
                0.0
            } else {
                v
            }
        }));
        self.writer.write_row(time, &self.row)?;
        Ok(())
    }
}

/// Time-stepping controls from the primary file.
#[derive(Debug, Clone, Copy)]
pub struct RunConfig {
    pub DT: f64,
    pub TMax: f64,
    pub TStart: f64,
    pub DecFact: u64,
    pub SttsTime: f64,
}

/// FAST's closing run-time report.
#[derive(Debug, Clone, Copy)]
pub struct RunReport {
    pub simulated: f64,
    pub wall: Duration,
    pub steps: u64,
    pub rows: u64,
    /// Wall time per stage and the number of RtHS evaluations.
    pub stages: Counters,
    /// First and last step time at which SmllRotTrans found the small-angle assumption
    /// violated (FAST warns only the first time) and the number of such steps, if any.
    pub large_rotation: Option<(f64, f64, u64)>,
}

impl RunReport {
    /// Simulated seconds per wall-clock second.
    pub fn ratio(&self) -> f64 {
        let w = self.wall.as_secs_f64();
        if w > 0.0 {
            self.simulated / w
        } else {
            f64::INFINITY
        }
    }
    /// Wall time per step.
    pub fn per_step(&self) -> Duration {
        if self.steps == 0 {
            Duration::ZERO
        } else {
            self.wall / self.steps as u32
        }
    }
}

/// The time loop, the structure's states and inputs, and the workspaces.
pub struct Simulation {
    /// The structure's parameters.
    pub p: StructParams,
    pub op: OutputParams,
    /// The enabled DOFs (a controller may switch them).
    pub dofs: Dofs,
    /// The continuous states and their history.
    pub integ: Integrator,
    /// The structure's inputs (commands and loads) as the last evaluation had them.
    pub u: Inputs,
    /// What one evaluation hands the next.
    pub other: OtherStates,
    /// The workspace of the evaluations (the last one's kinematics and outputs).
    pub rths: RtHS,
    pub outs: AllOuts,
    pub cfg: RunConfig,
    /// Stage timers (on by default; `counters.enabled = false` reads no clock).
    pub counters: Counters,
    /// Time of the last status message (TiLstPrn).
    last_status: f64,
    rows: u64,
    large_rotation: Option<(f64, f64, u64)>,
}

impl Simulation {
    /// A simulation at t = 0 from the initial displacements `q0` and velocities `qd0` (FAST's
    /// Initialize), the initial controller inputs and the enabled DOFs.
    pub fn new(p: StructParams, op: OutputParams, dofs: Dofs, q0: &[f64; MAXDOF], qd0: &[f64; MAXDOF], inputs: StructInputs, cfg: RunConfig) -> crate::Result<Self> {
        p.validate().map_err(|m| crate::Error::Unsupported(format!("inconsistent structural model: {m}")))?;
        if !(cfg.DT > 0.0) || cfg.DecFact == 0 {
            return Err(crate::Error::Unsupported(format!("invalid time step DT = {} or DecFact = {}", cfg.DT, cfg.DecFact)));
        }
        let di = p.dof_index();
        Ok(Simulation {
            integ: Integrator::new(cfg.DT, di.NDOF, q0, qd0),
            u: Inputs::new(&p, inputs),
            other: OtherStates::default(),
            rths: RtHS::new(&p),
            outs: AllOuts::new(),
            p,
            op,
            dofs,
            cfg,
            counters: Counters::default(),
            last_status: 0.0,
            rows: 0,
            large_rotation: None,
        })
    }

    /// The current simulated time (Step*DT).
    pub fn time(&self) -> f64 {
        self.integ.Step as f64 * self.cfg.DT
    }

    /// One time step: integrate, wrap the azimuth, check for divergence, and write the
    /// outputs of the new time when it is an output row. Returns the new time.
    pub fn step(&mut self, forcing: &mut dyn SimForcing, sink: &mut dyn OutputSink) -> crate::Result<f64> {
        let time = self.time();
        self.counters.start(Stage::Integrate);
        let r = self.integ.step(&self.p, &mut self.dofs, &mut self.u, &mut self.other, &mut self.rths, forcing, &mut self.counters, time);
        if r.is_err() {
            self.counters.pause(Stage::Integrate);
        }
        r?;
        {
            let q = self.integ.q_mut();
            if q[DOF_GeAz] + q[DOF_DrTr] >= std::f64::consts::TAU {
                q[DOF_GeAz] -= std::f64::consts::TAU;
            }
        }
        let time = self.time();
        let r = self.check_bounds(time);
        self.counters.pause(Stage::Integrate);
        r?;
        if self.rths.cs.large_rotation.is_some() {
            self.large_rotation = Some(match self.large_rotation {
                Some((first, _, n)) => (first, time, n + 1),
                None => (time, time, 1),
            });
        }

        let write = time >= self.cfg.TStart && self.integ.Step % self.cfg.DecFact == 0;
        let every = forcing.measures_every_step();
        if write || every {
            self.counters.start(Stage::Outputs);
            let oi = forcing.output_inputs(time, &self.rths);
            let x = ContStates::new(self.integ.q(), self.integ.qd());
            calc_outs(&mut self.outs, time, &self.p, &self.op, &self.rths, &x, &self.u.cmd, &oi);
            if every {
                forcing.measured(&self.outs);
            }
            let r = if write {
                sink.row(time, &self.outs).and_then(|_| forcing.after_output(time)).map(|_| self.rows += 1)
            } else {
                Ok(())
            };
            self.counters.pause(Stage::Outputs);
            r?;
        }
        Ok(time)
    }

    /// A diverging run stops here: non-finite states, or deflections past physical bounds.
    fn check_bounds(&self, time: f64) -> crate::Result<()> {
        let di = &self.rths.di;
        let (q, qd) = (self.integ.q(), self.integ.qd());
        let name = |i: usize| di.name(self.p.NumBl, i);
        for i in 0..di.NDOF {
            if !q[i].is_finite() || !qd[i].is_finite() {
                return Err(SimError { time, dof: name(i), reason: format!("the state is not finite (q = {}, qdot = {})", q[i], qd[i]) }.into());
            }
        }
        let blade_limit = self.p.BldFlexL;
        for k in 0..self.p.NumBl {
            for i in [di.DOF_BF[k][0], di.DOF_BF[k][1], di.DOF_BE[k]] {
                if q[i].abs() > blade_limit {
                    return Err(SimError {
                        time,
                        dof: name(i),
                        reason: format!("the blade deflection {:.3} m exceeds the flexible blade length {:.3} m", q[i], blade_limit),
                    }
                    .into());
                }
            }
        }
        let twr_limit = self.p.RefTwrHt.abs().max(1.0);
        for i in [DOF_TFA1, DOF_TSS1, DOF_TFA2, DOF_TSS2] {
            if q[i].abs() > twr_limit {
                return Err(SimError { time, dof: name(i), reason: format!("the tower-top deflection {:.3} m exceeds the tower height {:.3} m", q[i], twr_limit) }.into());
            }
        }
        for i in [DOF_R, DOF_P] {
            if q[i].abs() > std::f64::consts::FRAC_PI_2 {
                return Err(SimError { time, dof: name(i), reason: format!("the platform tilt {:.1} deg exceeds 90 deg", q[i].to_degrees()) }.into());
            }
        }
        Ok(())
    }

    /// FAST's TimeMarch: steps until the time passes TMax, with a status message every
    /// SttsTime and the closing run-time report. Rows written before an error stay written.
    pub fn run(&mut self, forcing: &mut dyn SimForcing, sink: &mut dyn OutputSink) -> crate::Result<RunReport> {
        self.run_until(forcing, sink, None)
    }

    /// Output rows written so far.
    pub fn rows_written(&self) -> u64 {
        self.rows
    }

    /// [`Simulation::run`], stopping after the step in which `stop` becomes non-zero (the
    /// number of the signal that asked, SIGINT 2 or SIGTERM 15): a SimError naming the time
    /// reached and the signal.
    pub fn run_until(&mut self, forcing: &mut dyn SimForcing, sink: &mut dyn OutputSink, stop: Option<&std::sync::atomic::AtomicUsize>) -> crate::Result<RunReport> {
        let start = Instant::now();
        let t_begin = self.time();
        self.last_status = t_begin;
        log::info!("Timestep: {:>8.3} of {} seconds.", t_begin, self.cfg.TMax);
        loop {
            let time = self.step(forcing, sink)?;
            if let Some(sig) = stop.map(|s| s.load(std::sync::atomic::Ordering::Relaxed)).filter(|&s| s != 0) {
                let name = match sig {
                    2 => "SIGINT".to_string(),
                    15 => "SIGTERM".to_string(),
                    n => format!("signal {n}"),
                };
                return Err(SimError { time, dof: "the time loop".into(), reason: format!("interrupted by {name} (TMax = {} s)", self.cfg.TMax) }.into());
            }
            if time - self.last_status >= self.cfg.SttsTime {
                self.last_status = time;
                let elapsed = start.elapsed().as_secs_f64();
                let done = (time - t_begin).max(1e-12);
                let left = elapsed * (self.cfg.TMax - time).max(0.0) / done;
                log::info!("Timestep: {:>8.3} of {} seconds. Estimated time left: {:.1} s.", time, self.cfg.TMax, left);
            }
            if time > self.cfg.TMax {
                break;
            }
        }
        let report = self.report(start.elapsed(), self.time() - t_begin);
        log::info!(
            "Total real time: {:.3} s; simulated time: {:.3} s; time ratio (simulated/real): {:.2}",
            report.wall.as_secs_f64(),
            report.simulated,
            report.ratio()
        );
        Ok(report)
    }

    /// At most `n` steps of [`Simulation::run`] (stopping early past TMax), without the status
    /// messages: the start of a run.
    pub fn run_steps(&mut self, n: u64, forcing: &mut dyn SimForcing, sink: &mut dyn OutputSink) -> crate::Result<RunReport> {
        let start = Instant::now();
        let t_begin = self.time();
        for _ in 0..n {
            if self.step(forcing, sink)? > self.cfg.TMax {
                break;
            }
        }
        Ok(self.report(start.elapsed(), self.time() - t_begin))
    }

    fn report(&self, wall: Duration, simulated: f64) -> RunReport {
        RunReport { simulated, wall, steps: self.integ.Step, rows: self.rows, stages: self.counters, large_rotation: self.large_rotation }
    }
}

/// Deck features the simulation does not provide, checked before anything runs:
/// linearization (AnalMode 2, run by `crate::lin` instead) and offshore platforms (PtfmModel 2, 3) are Unsupported;
/// ADAMSPrep 2 or 3 runs the simulation and warns that no ADAMS dataset is written.
pub fn check_supported(fst: &crate::input::fst::PrimaryFile) -> crate::Result<()> {
    let name = fst.path.display();
    if fst.AnalMode == 2 {
        return Err(crate::Error::Unsupported(format!(
            "{name}: AnalMode = 2 (linearization) is not a time-marching run; `curvefast {name}` linearizes it (crate::lin)"
        )));
    }
    if fst.PtfmModel == 2 || fst.PtfmModel == 3 {
        return Err(crate::Error::Unsupported(format!(
            "{name}: PtfmModel = {} (offshore platform) is not supported; PtfmModel 0 or 1 is",
            fst.PtfmModel
        )));
    }
    if fst.ADAMSPrep == 2 || fst.ADAMSPrep == 3 {
        log::warn!("{name}: ADAMSPrep = {}: no ADAMS dataset is written; running the FAST simulation only", fst.ADAMSPrep);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::channels::{resolve, OutChannelSpec};
    use crate::structure::rths::{Loads, NoForcing};

    struct Quiet;
    impl Forcing for Quiet {
        fn control(&mut self, t: f64, q: &[f64; MAXDOF], qd: &[f64; MAXDOF], r: &OtherStates, i: &mut StructInputs, d: &mut Dofs) -> crate::Result<()> {
            NoForcing.control(t, q, qd, r, i, d)
        }
        fn loads(&mut self, t: f64, k: &RtHS, q: &[f64; MAXDOF], qd: &[f64; MAXDOF], l: &mut Loads) -> crate::Result<()> {
            NoForcing.loads(t, k, q, qd, l)
        }
    }
    impl SimForcing for Quiet {
        fn output_inputs(&mut self, _: f64, _: &RtHS) -> OutputInputs {
            OutputInputs::default()
        }
    }

    fn rotor() -> StructParams {
        let mut p = StructParams::blank(3, 4, 3);
        p.RefTwrHt = 20.0;
        p.HubRad = 1.0;
        p.BldFlexL = 8.0;
        p.YawBrMass = 100.0;
        for j in 0..4 {
            p.RNodes[j] = 1.0 + 2.0 * j as f64;
            p.DRNodes[j] = 2.0;
        }
        for b in p.blades.iter_mut() {
            for j in 0..4 {
                b.MassB[j] = 10.0;
            }
        }
        p
    }

    #[test]
    fn fixed_speed_rotor_turns_and_rows_follow_tstart_and_decfact() {
        let p = rotor();
        // Azimuth 0 with AzimB1Up 0 (model::init): FAST's internal azimuth 270 deg; 2 rad/s.
        let (mut q, mut qd) = ([0.0; MAXDOF], [0.0; MAXDOF]);
        q[DOF_GeAz] = 270f64.to_radians();
        qd[DOF_GeAz] = 2.0;
        let cfg = RunConfig { DT: 0.01, TMax: 2.0, TStart: 1.0, DecFact: 5, SttsTime: 1.0 };
        let mut sim = Simulation::new(p, OutputParams::default(), Dofs::default(), &q, &qd, StructInputs::default(), cfg).unwrap();
        let mut sink = MemorySink::default();
        let names: Vec<(String, usize)> = ["LSSTipVxa", "LSSTipPxa", "RootFzc1"].iter().map(|n| (n.to_string(), 1)).collect();
        sink.channels = resolve(&names, &OutChannelSpec::default(), std::path::Path::new("test.fst")).unwrap();
        let report = sim.run(&mut Quiet, &mut sink).unwrap();
        // As FAST, the loop ends once the time passes TMax: 200 * 0.01 is exactly 2.0.
        assert_eq!(report.steps, 201);
        // Rows at 1.00, 1.05, ..., 2.00.
        assert_eq!(sink.times.len(), 21);
        assert!((sink.times[0] - 1.0).abs() < 1e-9 && (sink.times[20] - 2.0).abs() < 1e-9);
        for (t, row) in sink.times.iter().zip(&sink.rows) {
            assert!((row[0] - 2.0 * 60.0 / std::f64::consts::TAU).abs() < 1e-9);
            // Output azimuth: Azimuth at t = 0 plus the angle turned.
            let az = (2.0 * t).to_degrees() % 360.0;
            assert!((row[1] - az).abs() < 1e-6, "{} vs {az} at {t}", row[1]);
        }
        assert!(report.stages.rths_evaluations >= 200);
    }

    #[test]
    fn zero_mass_dof_stops_with_a_sim_error_and_keeps_rows() {
        let mut p = StructParams::blank(3, 4, 3);
        p.RefTwrHt = 20.0;
        p.BldFlexL = 8.0;
        let mut dofs = Dofs::default();
        dofs.DOF_Flag[DOF_TFA1] = true;
        let cfg = RunConfig { DT: 0.01, TMax: 1.0, TStart: 0.0, DecFact: 1, SttsTime: 10.0 };
        let q = [0.0; MAXDOF];
        let mut sim = Simulation::new(p, OutputParams::default(), dofs, &q, &q, StructInputs::default(), cfg).unwrap();
        let mut sink = MemorySink::default();
        let e = sim.run(&mut Quiet, &mut sink).unwrap_err();
        assert!(e.to_string().contains("DOF_TFA1"), "{e}");
    }
}
