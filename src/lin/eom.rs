//! The one place where linearization calls the equations of motion: FAST's RtHS through
//! [`structure::eom::rths_call`](crate::structure::eom::rths_call) (the evaluation function
//! `f(p, x, u, other, ws)` with the deck's loads and no Control), CalcOuts, and
//! `Simulation::step` of a prepared run.
//!
//! FAST v7 linearizes with AnalMode = 2, in which RtHS never calls `Control` (FAST.f90 calls it
//! only when AnalMode = 1): pitch and yaw stay where CalcSteady or the perturbations put them.
//! [`NoControl`] gives the structure the deck's loads without that call.

#![allow(non_snake_case)]

use crate::channels::OutParam;
use crate::output::calcouts::{calc_outs, AllOuts, OutputInputs};
use crate::sim::deck_forcing::DeckForcing;
use crate::sim::prepare::PreparedRun;
use crate::sim::{MemorySink, SimForcing};
use crate::structure::params::{Dofs, StructParams, MAXDOF};
use crate::counters::Counters;
use crate::structure::eom::{rths_call, ContStates, OtherStates};
use crate::structure::rths::{Forcing, Loads, RtHS, StructInputs};

/// FAST's `IterRtHS`: RtHS is called twice per perturbation, so that AeroDyn's induction
/// iteration restarts from the perturbed state (FAST_Lin.f90, v6.10d).
pub const ITER_RTHS: usize = 2;

/// The deck's aerodynamics and drivetrain without the controller call of RtHS (AnalMode 2).
struct NoControl<'a>(&'a mut DeckForcing);

impl Forcing for NoControl<'_> {
    fn control(&mut self, _: f64, _: &[f64; MAXDOF], _: &[f64; MAXDOF], _: &OtherStates, _: &mut StructInputs, _: &mut Dofs) -> crate::Result<()> {
        Ok(())
    }
    fn loads(&mut self, time: f64, kin: &RtHS, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], loads: &mut Loads) -> crate::Result<()> {
        self.0.loads(time, kin, QT, QDT, loads)
    }
    fn hss_brake_deployed(&self, time: f64) -> bool {
        self.0.hss_brake_deployed(time)
    }
    fn hss_brake_torque_applied(&self) -> f64 {
        self.0.hss_brake_torque_applied()
    }
    fn set_hss_brake_torque(&mut self, torque: f64, locked: bool) {
        self.0.set_hss_brake_torque(torque, locked)
    }
}

impl SimForcing for NoControl<'_> {
    fn output_inputs(&mut self, time: f64, rths: &RtHS) -> OutputInputs {
        self.0.output_inputs(time, rths)
    }
}

/// The equations of motion of one prepared deck, as linearization sees them.
pub struct Eom {
    run: PreparedRun,
    outs: AllOuts,
    /// The deck's wind when AeroDyn is off (FAST initialises AeroDyn's wind whatever CompAero
    /// says, and CalcSteady checks that it is steady).
    wind: Option<crate::inflow::Wind>,
}

impl Eom {
    pub fn new(run: PreparedRun) -> crate::Result<Self> {
        let wind = match (&run.forcing.aero, &run.deck.aerodyn) {
            (None, Some(ad)) => Some(crate::inflow::Wind::read(&ad.Wind)?),
            _ => None,
        };
        Ok(Eom { run, outs: AllOuts::new(), wind })
    }

    /// The structural parameters.
    pub fn params(&self) -> &StructParams {
        &self.run.sim.p
    }

    /// The enabled DOFs.
    pub fn dofs(&self) -> &Dofs {
        &self.run.sim.dofs
    }

    /// The prepared run (turbine, deck, output channels).
    pub fn run(&self) -> &PreparedRun {
        &self.run
    }

    /// The control inputs in effect (pitch, neutral yaw and its rate).
    pub fn inputs(&self) -> StructInputs {
        self.run.sim.u.cmd
    }

    /// Sets the control inputs used by the next evaluations and steps.
    pub fn set_inputs(&mut self, inputs: StructInputs) {
        self.run.sim.u.cmd = inputs;
    }

    /// The current integrator state: displacements, velocities, accelerations.
    pub fn state(&self) -> ([f64; MAXDOF], [f64; MAXDOF], [f64; MAXDOF]) {
        let i = &self.run.sim.integ;
        (*i.q(), *i.qd(), *i.qd2())
    }

    /// The state one step back (FAST's `IC(2)`).
    pub fn previous_state(&self) -> ([f64; MAXDOF], [f64; MAXDOF], [f64; MAXDOF]) {
        let i = &self.run.sim.integ;
        let k = i.IC[1];
        (i.Q[k], i.QD[k], i.QD2[k])
    }

    /// Changes the current displacement of DOF `i` (a trim of the yaw angle with the yaw DOF
    /// off, as CalcSteady writes `Q(DOF_Yaw,IC(1))`).
    pub fn set_displacement(&mut self, i: usize, value: f64) {
        self.run.sim.integ.q_mut()[i] = value;
    }

    /// The undisturbed hub-height wind at `time` (AD_GetUndisturbedWind at (0, 0, FASTHH)).
    pub fn hub_wind(&mut self, time: f64) -> Option<[f64; 3]> {
        match &self.wind {
            Some(w) => w.velocity(time, &[0.0, 0.0, self.run.turbine.conf.FASTHH]).ok(),
            None => self.run.forcing.output_inputs(time, &self.run.sim.rths).HHWndVec,
        }
    }

    /// Time steps taken (FAST's Step).
    pub fn step_count(&self) -> u64 {
        self.run.sim.integ.Step
    }

    /// The simulated time (Step*DT).
    pub fn time(&self) -> f64 {
        self.run.sim.time()
    }

    /// One time step of FAST's Solver without controller calls, outputs kept in memory only.
    pub fn step(&mut self) -> crate::Result<f64> {
        let mut sink = MemorySink::default();
        let mut f = NoControl(&mut self.run.forcing);
        self.run.sim.step(&mut f, &mut sink)
    }

    /// FAST's `CALL RtHS` [`ITER_RTHS`] times at `time` and state (`q`, `qd`) with the control
    /// inputs `inputs`; returns the accelerations QD2T of every DOF.
    pub fn accelerations(&mut self, time: f64, q: &[f64; MAXDOF], qd: &[f64; MAXDOF], inputs: &StructInputs) -> crate::Result<[f64; MAXDOF]> {
        let sim = &mut self.run.sim;
        sim.u.cmd = *inputs;
        let x = ContStates::new(q, qd);
        let mut f = NoControl(&mut self.run.forcing);
        let mut off = Counters::off();
        let mut qd2 = [0.0; MAXDOF];
        for _ in 0..ITER_RTHS {
            qd2 = rths_call(time, &sim.p, &mut sim.dofs, &x, &mut sim.u, &mut sim.other, &mut sim.rths, &mut f, &mut off)?.QD2T;
        }
        Ok(qd2)
    }

    /// AeroDyn's LinearizeFlag: loads recomputed at every call, also at the same time.
    pub fn set_aero_linearize(&mut self, on: bool) {
        if let Some(a) = self.run.forcing.aero.as_mut() {
            a.linearize = on;
        }
    }

    /// The generator torque (N·m, HSS side) of the last DrvTrTrq call (FAST's `GenTrq`).
    pub fn gen_torque(&self) -> f64 {
        self.run.forcing.servo.x.GenTrq
    }

    /// FAST_Prog's `CALL DrvTrTrq ( RotSpeed, GBoxTrq )` before linearizing about the initial
    /// conditions: the generator torque at the LSS speed `lss_spd` (rad/s) and `time`.
    pub fn drvtr_trq(&mut self, time: f64, lss_spd: f64) -> crate::Result<f64> {
        Ok(self.run.forcing.servo.drvtr_trq(time, lss_spd)?.GenTrq)
    }

    /// FAST's `DelGenTrq`: the generator-torque perturbation the torque models add (N·m, HSS side).
    pub fn set_gen_torque_perturbation(&mut self, del: f64) {
        self.run.forcing.servo.x.DelGenTrq = del;
    }

    /// The generator torque a TrimCase 2 analysis holds (FAST's `VSContrl = 9999` with its
    /// `GenTrq`), or None for the deck's torque model.
    pub fn trimmed_gen_torque(&self) -> Option<f64> {
        self.run.forcing.servo.x.GenTrqTrim
    }

    /// Overrides the generator torque models by a fixed torque (TrimCase 2), or restores them.
    pub fn set_trimmed_gen_torque(&mut self, torque: Option<f64>) {
        self.run.forcing.servo.x.GenTrqTrim = torque;
    }

    /// WindInf_LinearizePerturbation: the hub-height wind's (V, Delta, VZ, HShr, VShr, VLinShr,
    /// VGust) perturbed by `dels`; from the first call on, the first row of the wind file holds at
    /// every time, as HHWind does. Needs AeroDyn and hub-height wind.
    pub fn set_wind_perturbation(&mut self, dels: [f64; 7]) -> crate::Result<()> {
        match self.run.forcing.aero.as_mut() {
            Some(a) => a.wind_mut().set_linearize_perturbation(dels),
            None => Err(crate::Error::Unsupported("wind disturbances need the aerodynamics (CompAero True)".into())),
        }
    }

    /// `AugMat(i, j)` of the last evaluation: the mass matrix entry of DOFs `i`, `j`.
    pub fn mass(&self, i: usize, j: usize) -> f64 {
        self.run.sim.rths.AugMat[i][j]
    }

    /// FAST's CalcOuts after the last evaluation, then the selected channels (OutData).
    pub fn outputs(&mut self, time: f64, q: &[f64; MAXDOF], qd: &[f64; MAXDOF], channels: &[OutParam]) -> Vec<f64> {
        let sim = &self.run.sim;
        let oi = self.run.forcing.output_inputs(time, &sim.rths);
        calc_outs(&mut self.outs, time, &sim.p, &sim.op, &sim.rths, &ContStates::new(q, qd), &sim.u.cmd, &oi);
        channels.iter().map(|c| c.value(&self.outs.values)).collect()
    }
}
