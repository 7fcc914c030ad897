//! The WindPACT pitch controller of the CertTest (PitchCntrl_ACH.f90, C. Hansen): PCMode = 1.
//!
//! A PID on rotor speed (CntrlRgn 3, LSS rpm) or electrical power (CntrlRgn 2, kW) built from
//! four transfer functions read from `Pitch.ipt`: TF1 the integral path (with anti-windup
//! feedback), TF2 the PD path, TF3 tower-top acceleration feedback, TF4 the actuator (TF3 and
//! TF4 are skipped when their order is 0). The error is scaled by a power-law gain schedule
//! on blade-1 pitch, ramped from zero over the first 5 s of control. Each transfer function is
//! put in state-space form and stepped by fourth-order Runge-Kutta over the control interval
//! CNST(6) with its input held.
//!
//! Faithful details, kept on purpose:
//! * The first call after TPCOn only reads the file and records the start time; it leaves the
//!   pitch command as it was. FAST v7 left the command unset there, which with TPCOn = 0 is
//!   whatever is in memory (run-to-run noise); here the command is the previous one, which is
//!   the initial BlPitch, so the start is deterministic.
//! * TFINIT (the state initialisation on a transfer function's first use) overwrites the
//!   first state for first-order functions and gives the steady state of the opposite sign;
//!   it divides by 0.001 when the lowest denominator coefficient is zero. Reproduced.
//! * The control-interval check `ZTime - OLDTIME < DTCNTRL` is evaluated in single precision
//!   with ZTime = REAL(Step)*DT, as in FAST v7's single-precision build, so that the control
//!   instants fall on the same time steps as in the reference outputs (with DTCNTRL an exact
//!   multiple of DT the check is decided by rounding).
//! * The debug file `pitcntrl.plt` (CNST(11) = 1) is not written.
#![allow(non_snake_case)]

use std::path::Path;

use super::params::{D2R, R2D, RPS2RPM};
use super::user::{UserCtx, UserPitchCont};
use crate::input::pitch_ipt::{PitchIpt, MSZ, NSZ};
use crate::Result;

/// One transfer function in the controller's state-space form (normalised so that the
/// highest-power denominator coefficient is 1; `AC[j]`, `BC[j]` are FAST's AC(j), BC(j)).
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpaceTf {
    pub NORDER: usize,
    /// AC(1..=N) at indices 1..=N (index 0 unused).
    pub AC: Vec<f64>,
    /// BC(0..=N).
    pub BC: Vec<f64>,
    /// States X(1..=N) at indices 1..=N.
    pub X: Vec<f64>,
    /// Set once TFINIT has run.
    pub initialised: bool,
}

impl StateSpaceTf {
    /// Builds the state-space coefficients from ascending-power coefficients, as the reading
    /// loop of PitchCntrl does.
    pub fn from_coefficients(num: &[f64], den: &[f64]) -> Self {
        let n = num.len() - 1;
        // FAST's BC(i) is the coefficient of s^(N-i): the file lists c0..cN.
        let mut BC: Vec<f64> = (0..=n).map(|i| num[n - i]).collect();
        let mut AC: Vec<f64> = (0..=n).map(|i| den[n - i]).collect();
        let A0 = den[n];
        for b in BC.iter_mut() {
            *b /= A0;
        }
        for a in AC.iter_mut().skip(1) {
            *a /= A0;
        }
        AC[0] = 0.0;
        for i in 1..=n {
            let mut sum = 0.0;
            for j in 1..=i {
                sum -= AC[j] * BC[i - j];
            }
            BC[i] += sum;
        }
        StateSpaceTf { NORDER: n, AC, BC, X: vec![0.0; n + 1], initialised: false }
    }

    /// XDOT: state derivatives for input `u` at states `x` (1-based).
    fn xdot(&self, u: f64, x: &[f64], dxdt: &mut [f64]) {
        let n = self.NORDER;
        for i in 1..n {
            dxdt[i] = x[i + 1] + self.BC[i] * u;
        }
        let mut sum = 0.0;
        for i in 1..=n {
            sum -= x[i] * self.AC[n + 1 - i];
        }
        dxdt[n] = sum + self.BC[n] * u;
    }

    /// TFINIT: initial states for input `u` and current output `y`.
    fn init(&mut self, u: f64, y: f64) {
        let n = self.NORDER;
        if n == 0 {
            return;
        }
        self.X[1] = y - self.BC[0] * u;
        for i in 1..n {
            self.X[i + 1] = -self.BC[i] * u;
        }
        let mut sum = 0.0;
        for i in 1..n {
            sum -= self.X[i] * self.AC[n + 1 - i];
        }
        let div = if self.AC[1] != 0.0 { self.AC[1] } else { 0.001 };
        self.X[n] = (-sum - self.BC[n] * u) / div;
    }

    /// TFSISO: one RK4 step of length `dt` with input `u` held; `y` is the output (read on the
    /// first call for the initialisation, then overwritten).
    pub fn step(&mut self, u: f64, y: &mut f64, dt: f64) {
        if !self.initialised {
            self.init(u, *y);
            self.initialised = true;
        }
        let n = self.NORDER;
        let hdt = 0.5 * dt;
        let dt6 = dt / 6.0;
        let mut xt = self.X.clone();
        let mut dxdt = vec![0.0; n + 1];
        let mut dxt = vec![0.0; n + 1];
        let mut dxm = vec![0.0; n + 1];
        self.xdot(u, &xt, &mut dxdt);
        for i in 1..=n {
            xt[i] = self.X[i] + hdt * dxdt[i];
        }
        self.xdot(u, &xt, &mut dxt);
        for i in 1..=n {
            xt[i] = self.X[i] + hdt * dxt[i];
        }
        self.xdot(u, &xt, &mut dxm);
        for i in 1..=n {
            xt[i] = self.X[i] + dt * dxm[i];
            dxm[i] += dxt[i];
        }
        self.xdot(u, &xt, &mut dxt);
        for i in 1..=n {
            self.X[i] += dt6 * (dxdt[i] + dxt[i] + 2.0 * dxm[i]);
        }
        let x1 = if n >= 1 { self.X[1] } else { 0.0 };
        *y = x1 + self.BC[0] * u;
    }
}

/// FAST's SAT2.
fn sat2(x: f64, xmin: f64, xmax: f64) -> f64 {
    if x > xmax {
        xmax
    } else if x < xmin {
        xmin
    } else {
        x
    }
}

/// The controller's memory (the SAVEd variables of PitchCntrl, CTRL4 and TFSISO).
#[derive(Debug, Clone, PartialEq)]
pub struct AchState {
    /// PitchCntrl's INITFLAG has been cleared (the first call happened).
    pub started: bool,
    /// Time of the first call (PitchCntrl's saved TPCOn).
    pub TPCOn: f64,
    /// CTRL4's TRIMFLAG has been cleared.
    pub trimmed: bool,
    pub PHI0: f64,
    pub PHI1: f64,
    pub PHI2: f64,
    pub TWROUTPUT: f64,
    pub AWIND: f64,
    /// Time of the last control action, single precision as in FAST v7.
    pub OLDTIME: f32,
    /// Last pitch command (rad).
    pub OLDTFOUTPUT: f64,
    /// Last gain-schedule value (for inspection).
    pub GAINSCHED: f64,
}

/// PitchCntrl_ACH with its `Pitch.ipt` data.
#[derive(Debug, Clone)]
pub struct AchPitchCntrl {
    pub ipt: PitchIpt,
    pub tf: Vec<StateSpaceTf>,
    pub state: AchState,
}

impl AchPitchCntrl {
    /// Reads `pitch.ipt` from the deck's directory (case-insensitive, as the CertTest needs).
    pub fn from_deck_dir(deck: &Path, line: usize) -> Result<Self> {
        let path = crate::input::paths::resolve(deck, line, "PCMode", "pitch.ipt")?;
        Ok(Self::new(PitchIpt::read(&path)?))
    }

    pub fn new(ipt: PitchIpt) -> Self {
        debug_assert!(ipt.TF.len() == NSZ && ipt.CNST.len() <= MSZ);
        let tf = ipt.TF.iter().map(|t| StateSpaceTf::from_coefficients(&t.Num, &t.Den)).collect();
        if ipt.CNST.get(10).copied().unwrap_or(0.0) == 1.0 {
            log::warn!("Pitch.ipt CNST(11) = 1 asks for the pitcntrl.plt debug file, which is not written");
        }
        AchPitchCntrl {
            ipt,
            tf,
            state: AchState {
                started: false,
                TPCOn: 0.0,
                trimmed: false,
                PHI0: 0.0,
                PHI1: 0.0,
                PHI2: 0.0,
                TWROUTPUT: 0.0,
                AWIND: 0.0,
                OLDTIME: 0.0,
                OLDTFOUTPUT: 0.0,
                GAINSCHED: 0.0,
            },
        }
    }

    fn c(&self, i: usize) -> f64 {
        self.ipt.CNST[i - 1]
    }

    /// CTRL4: the control law, after the first (initialisation) call.
    fn ctrl4(&mut self, BlPitch: &[f64], TFInput: f64, TwrAccel: f64, ZTime: f64, DT: f64, TFOutput: &mut [f64]) {
        let PITMIN = self.c(4);
        let PITMAX = self.c(5);
        let DTCNTRL = self.c(6);
        let (GSPit1, GSPit2, GSCoef, GSExp) = (self.c(7), self.c(8), self.c(9), self.c(10));
        let s = &mut self.state;
        if !s.trimmed {
            s.PHI0 = BlPitch[0] * R2D;
            s.OLDTFOUTPUT = BlPitch[0];
            s.trimmed = true;
        }
        // Single-precision time check (see module doc).
        let step = (ZTime / DT).round();
        let zt32 = (step as f32) * (DT as f32);
        if zt32 - s.OLDTIME < DTCNTRL as f32 {
            TFOutput.iter_mut().for_each(|p| *p = s.OLDTFOUTPUT);
            return;
        }
        s.OLDTIME = zt32;

        let x = sat2(BlPitch[0], GSPit1, GSPit2);
        let mut gs = GSCoef * x.powf(GSExp);
        let dtstrt = ZTime - s.TPCOn + 0.01;
        if dtstrt < 5.0 {
            gs *= dtstrt / 5.0;
        }
        s.GAINSCHED = gs;
        let U1 = gs * self.ipt.CNST[0] * (self.ipt.CNST[1] - TFInput);
        let U2 = gs * self.ipt.CNST[2] * s.AWIND;

        self.tf[0].step(U1 - U2, &mut s.PHI0, DTCNTRL);
        self.tf[1].step(U1, &mut s.PHI1, DTCNTRL);
        s.PHI1 += s.PHI0;
        if self.tf[2].NORDER == 0 {
            s.TWROUTPUT = 0.0;
        } else {
            self.tf[2].step(TwrAccel, &mut s.TWROUTPUT, DTCNTRL);
        }
        s.PHI1 += s.TWROUTPUT;
        s.PHI2 = sat2(s.PHI1, PITMIN, PITMAX);
        s.AWIND = s.PHI1 - s.PHI2;
        let out_deg = if self.tf[3].NORDER == 0 {
            s.PHI2
        } else {
            // FAST passes TFOutput(1), the previous command in radians, as the initial output.
            let mut y = TFOutput[0];
            self.tf[3].step(s.PHI2, &mut y, DTCNTRL);
            y
        };
        TFOutput.iter_mut().for_each(|p| *p = out_deg * D2R);
        s.OLDTFOUTPUT = TFOutput[0];
    }
}

impl UserPitchCont for AchPitchCntrl {
    /// PitchCntrl (PitchCntrl_ACH.f90).
    fn pitch_cntrl(
        &mut self,
        ctx: &UserCtx<'_>,
        BlPitch: &[f64],
        ElecPwr: f64,
        HSS_Spd: f64,
        GBRatio: f64,
        TwrAccel: f64,
        BlPitchCom: &mut [f64],
    ) -> Result<()> {
        if !self.state.started {
            self.state.started = true;
            self.state.TPCOn = ctx.ZTime;
            log::info!("Running with control option using data from: {}", self.ipt.DESCRIP.trim());
            return Ok(());
        }
        let TFInput = match self.ipt.CntrlRgn {
            2 => 0.001 * ElecPwr,
            _ => HSS_Spd / GBRatio * RPS2RPM,
        };
        self.ctrl4(BlPitch, TFInput, TwrAccel, ctx.ZTime, ctx.DT, BlPitchCom);
        Ok(())
    }

    fn as_any(&self) -> Option<&dyn std::any::Any> {
        Some(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_space_of_first_order_lead_lag() {
        // (5.14 + 0.08 s)/(1 + 0.02 s) = 4 + 57/(s + 50).
        let tf = StateSpaceTf::from_coefficients(&[5.14, 0.08], &[1.0, 0.02]);
        assert!((tf.BC[0] - 4.0).abs() < 1e-12);
        assert!((tf.AC[1] - 50.0).abs() < 1e-12);
        assert!((tf.BC[1] - 57.0).abs() < 1e-10);
    }

    #[test]
    fn rk4_second_order_matches_exact_step_response() {
        // 1/(s^2 + 3 s + 2): step response 1/2 - e^-t + e^-2t/2. Start from rest (the
        // TFINIT of u = 0, y = 0 is zero state).
        let mut tf = StateSpaceTf::from_coefficients(&[1.0, 0.0, 0.0], &[2.0, 3.0, 1.0]);
        let mut y = 0.0;
        tf.step(0.0, &mut y, 0.01);
        let dt = 0.01;
        let mut t = 0.0;
        for _ in 0..300 {
            tf.step(1.0, &mut y, dt);
            t += dt;
        }
        // y is evaluated from the state after the step: X(1) + BC(0) u.
        let exact = 0.5 - (-t as f64).exp() + 0.5 * (-2.0 * t as f64).exp();
        assert!((y - exact).abs() < 1e-8, "{y} vs {exact}");
    }
}
