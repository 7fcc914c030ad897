//! The structure's equations of motion as OpenFAST's modules split their data, without the
//! boilerplate: parameters `p` ([`StructParams`], built once from the model), continuous
//! states `x` ([`ContStates`]: q, qdot; the integrator keeps its own history), inputs `u`
//! ([`Inputs`]: the controllers' commands and the aerodynamic and drivetrain loads), other
//! states ([`OtherStates`]: what one evaluation hands the next), a private workspace
//! ([`RtHS`]) and the outputs ([`Outputs`]: the accelerations and what the next evaluation
//! needs).
//!
//! [`eval`] is the one evaluation of FAST's RtHS: pure in `p`, `x`, `u` and the other states
//! (it reads them and writes only the workspace), so it can be called again and again at
//! perturbed states and inputs (linearization). [`motions`] is its first half, for a caller
//! whose loads depend on the motion (AeroDyn's markers are filled from it). [`rths_call`] is
//! the evaluation as FAST's time loop makes it: Control, the motions, the loads, [`eval`]
//! and the update of the other states.

#![allow(non_snake_case)]

use super::params::*;
use super::rths::{Forcing, Loads, Outputs, RtHS, StructInputs};
use crate::counters::{Counters, Stage};

/// The continuous states: DOF displacements and velocities (FAST's QT, QDT).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ContStates {
    pub q: [f64; MAXDOF],
    pub qd: [f64; MAXDOF],
}

impl ContStates {
    pub fn new(q: &[f64; MAXDOF], qd: &[f64; MAXDOF]) -> Self {
        ContStates { q: *q, qd: *qd }
    }
}

/// The structure's inputs: what the controllers command (blade pitch, neutral yaw and yaw
/// rate) and the loads from aerodynamics and the drivetrain, teeter and furl models.
#[derive(Debug, Clone)]
pub struct Inputs {
    pub cmd: StructInputs,
    pub loads: Loads,
}

impl Inputs {
    /// The commands `cmd` and no loads yet (sized for `p`).
    pub fn new(p: &StructParams, cmd: StructInputs) -> Self {
        Inputs { cmd, loads: Loads::new(p) }
    }
}

/// What carries from one evaluation to the next (FAST's RtHS and PitchCntrl module
/// variables): [`eval`] reads `SgnPrvLSTQ` and never writes either; [`OtherStates::update`]
/// takes them from an evaluation's outputs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OtherStates {
    /// Sign of the low-speed-shaft torque at the previous evaluation (+1 or -1): which way
    /// the gearbox losses act (GBoxEffFac = GBoxEff^SgnPrvLSTQ).
    pub SgnPrvLSTQ: f64,
    /// Tower-top acceleration along b1 at the previous evaluation: the TwrAccel the pitch
    /// controller reads (not used by [`eval`]).
    pub TwrAccel: f64,
}

impl Default for OtherStates {
    fn default() -> Self {
        OtherStates { SgnPrvLSTQ: 1.0, TwrAccel: 0.0 }
    }
}

impl OtherStates {
    /// The other states after the evaluation that returned `y` (what FAST's RtHS leaves in
    /// its module variables).
    pub fn update(&mut self, y: &Outputs) {
        self.SgnPrvLSTQ = y.SgnLSTQ;
        self.TwrAccel = y.TwrAccel;
    }
}

/// The first half of [`eval`]: positions, velocities, partial velocities and the
/// acceleration terms independent of the DOF accelerations of every body and point at
/// `x` with the commanded blade pitch `cmd.BlPitch` (FAST's SetCoordSy and RtHS up to
/// AD_CalculateLoads), left in the workspace, which the caller reads to compute the loads
/// (AeroDyn's markers). [`eval`] at the same `x`, pitch and `dofs` reuses them.
pub fn motions<'w>(time: f64, p: &StructParams, dofs: &Dofs, x: &ContStates, cmd: &StructInputs, ws: &'w mut RtHS) -> &'w RtHS {
    ws.motions(p, dofs, &x.q, &x.qd, &cmd.BlPitch, time);
    ws
}

/// The equations of motion at one point (FAST's RtHS from the kinematics on): the motions
/// at `x` (unless the workspace holds them for the same `x`, blade pitch and `dofs`), the
/// partial loads body by body with `u.loads`, the augmented matrix `[M | f]` of the enabled
/// DOFs (yaw spring about `u.cmd.YawNeut`, gearbox losses by `other.SgnPrvLSTQ`) and its
/// solution. Returns the outputs, also left in `ws.y`; the workspace also keeps the
/// kinematics and partial loads CalcOuts reads.
///
/// Reads `p`, `dofs`, `x`, `u` and `other` only: calling it again with the same arguments
/// gives the same outputs bit for bit, whatever was evaluated in between. `time` only names
/// the time in an error (a non-positive generalized mass, a non-finite acceleration).
pub fn eval<'w>(time: f64, p: &StructParams, dofs: &Dofs, x: &ContStates, u: &Inputs, other: &OtherStates, ws: &'w mut RtHS) -> crate::Result<&'w Outputs> {
    eval_counted(time, p, dofs, x, u, other, ws, &mut Counters::off())
}

/// [`eval`], its stages timed in `counters`.
#[allow(clippy::too_many_arguments)]
fn eval_counted<'w>(
    time: f64,
    p: &StructParams,
    dofs: &Dofs,
    x: &ContStates,
    u: &Inputs,
    other: &OtherStates,
    ws: &'w mut RtHS,
    counters: &mut Counters,
) -> crate::Result<&'w Outputs> {
    counters.start(Stage::Kinematics);
    ws.motions(p, dofs, &x.q, &x.qd, &u.cmd.BlPitch, time);
    counters.pause(Stage::Kinematics);
    counters.start(Stage::Assembly);
    ws.assemble(p, dofs, &x.q, &x.qd, u, other.SgnPrvLSTQ);
    counters.pause(Stage::Assembly);
    counters.start(Stage::Solve);
    let r = ws.solve(p, time);
    counters.pause(Stage::Solve);
    r?;
    Ok(&ws.y)
}

/// One RtHS call as FAST's time loop makes it at `time`: Control (when `time` > 0: may
/// change `u.cmd` and switch `dofs`), the [`motions`], the loads into `u.loads`, [`eval`],
/// and the other states updated from its outputs. `counters` times each stage.
#[allow(clippy::too_many_arguments)]
pub fn rths_call<'w>(
    time: f64,
    p: &StructParams,
    dofs: &mut Dofs,
    x: &ContStates,
    u: &mut Inputs,
    other: &mut OtherStates,
    ws: &'w mut RtHS,
    forcing: &mut dyn Forcing,
    counters: &mut Counters,
) -> crate::Result<&'w Outputs> {
    counters.rths_evaluations += 1;
    if time > 0.0 {
        counters.start(Stage::Control);
        let r = forcing.control(time, &x.q, &x.qd, other, &mut u.cmd, dofs);
        counters.pause(Stage::Control);
        r?;
    }
    counters.start(Stage::Kinematics);
    ws.motions(p, dofs, &x.q, &x.qd, &u.cmd.BlPitch, time);
    counters.pause(Stage::Kinematics);
    counters.start(Stage::Loads);
    let r = forcing.loads(time, ws, &x.q, &x.qd, &mut u.loads);
    counters.pause(Stage::Loads);
    r?;
    // The motions are the workspace's already: eval only assembles and solves.
    let y = eval_counted(time, p, dofs, x, u, other, ws, counters)?;
    other.update(y);
    Ok(y)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rotor on a flexible tower, with a gearbox whose losses depend on the torque sign.
    fn turbine() -> StructParams {
        let mut p = StructParams::blank(3, 4, 4);
        p.RefTwrHt = 30.0;
        p.HubRad = 1.0;
        p.BldFlexL = 8.0;
        p.YawBrMass = 1000.0;
        let top = p.TwrNodes;
        p.TwrFASF[top][0] = [1.0, 0.0, 0.0];
        p.KTFA[0][0] = 4.0e5;
        for j in 0..4 {
            p.RNodes[j] = 1.0 + 2.0 * j as f64;
            p.DRNodes[j] = 2.0;
        }
        for b in p.blades.iter_mut() {
            for j in 0..4 {
                b.MassB[j] = 10.0;
            }
        }
        p.GenIner = 5.0;
        p.GBRatio = 10.0;
        p.GBoxEff = 0.95;
        p
    }

    fn bits(a: &[f64; MAXDOF]) -> [u64; MAXDOF] {
        a.map(f64::to_bits)
    }

    #[test]
    fn eval_is_pure_in_states_and_inputs_and_repeatable() {
        let p = turbine();
        let mut dofs = Dofs::default();
        dofs.DOF_Flag[DOF_GeAz] = true;
        dofs.DOF_Flag[DOF_TFA1] = true;
        let mut x1 = ContStates::new(&[0.0; MAXDOF], &[0.0; MAXDOF]);
        x1.q[DOF_TFA1] = 0.1;
        x1.qd[DOF_GeAz] = 2.0;
        let mut x2 = x1;
        x2.q[DOF_TFA1] += 1e-3;
        x2.qd[DOF_GeAz] += 0.1;
        let mut u = Inputs::new(&p, StructInputs::default());
        u.loads.GBoxTrq = 100.0;
        let other = OtherStates::default();
        let mut ws = RtHS::new(&p);

        let y1 = *eval(0.0, &p, &dofs, &x1, &u, &other, &mut ws).unwrap();
        assert!(y1.QD2T[DOF_GeAz] != 0.0 && y1.QD2T[DOF_TFA1] != 0.0);
        assert_eq!(bits(&eval(0.0, &p, &dofs, &x1, &u, &other, &mut ws).unwrap().QD2T), bits(&y1.QD2T), "same arguments, same outputs");
        let y2 = *eval(0.0, &p, &dofs, &x2, &u, &other, &mut ws).unwrap();
        assert_ne!(bits(&y2.QD2T), bits(&y1.QD2T));
        assert_eq!(bits(&eval(0.0, &p, &dofs, &x1, &u, &other, &mut ws).unwrap().QD2T), bits(&y1.QD2T), "nothing carries over from x2");

        // The other states are read (the gearbox losses follow the previous torque sign) but
        // not written.
        let flipped = OtherStates { SgnPrvLSTQ: -y1.SgnLSTQ, ..other };
        let yf = *eval(0.0, &p, &dofs, &x1, &u, &flipped, &mut ws).unwrap();
        assert_ne!(yf.QD2T[DOF_GeAz].to_bits(), y1.QD2T[DOF_GeAz].to_bits());
        assert_eq!(bits(&eval(0.0, &p, &dofs, &x1, &u, &other, &mut ws).unwrap().QD2T), bits(&y1.QD2T));

        // An input perturbation (pitch moves the blades; a generator torque) and back.
        let mut up = u.clone();
        up.cmd.BlPitch = [0.1; MAXBL];
        up.loads.GBoxTrq += 10.0;
        let yp = *eval(0.0, &p, &dofs, &x1, &up, &other, &mut ws).unwrap();
        assert_ne!(bits(&yp.QD2T), bits(&y1.QD2T));
        assert_eq!(bits(&eval(0.0, &p, &dofs, &x1, &u, &other, &mut ws).unwrap().QD2T), bits(&y1.QD2T));

        // motions first (for a caller computing loads from them), then eval: the same.
        let m = motions(0.0, &p, &dofs, &x2, &u.cmd, &mut ws);
        assert!(m.blade[0][p.BldNodes].LinVelES.norm() > 0.0);
        assert_eq!(bits(&eval(0.0, &p, &dofs, &x2, &u, &other, &mut ws).unwrap().QD2T), bits(&y2.QD2T));
        // The time loop's call updates the other states from the outputs.
        let mut o = other;
        let mut d = dofs.clone();
        let mut uu = u.clone();
        let yc = *rths_call(0.0, &p, &mut d, &x1, &mut uu, &mut o, &mut ws, &mut super::super::NoForcing, &mut Counters::off()).unwrap();
        assert_eq!(bits(&yc.QD2T), bits(&y1.QD2T));
        assert_eq!((o.SgnPrvLSTQ, o.TwrAccel), (y1.SgnLSTQ, y1.TwrAccel));
    }
}
