//! FAST v7's Solver: a fourth-order Runge-Kutta start-up for the first three steps, then the
//! fourth-order Adams-Bashforth predictor / Adams-Moulton corrector, with the HSS-brake
//! locking fix (FixHSSBrTq). Every DOF is integrated, enabled or not: a disabled DOF keeps
//! its rate (QD2T = 0), which is how a fixed rotor speed turns the azimuth.

#![allow(non_snake_case)]

use super::eom::{rths_call, ContStates, Inputs, OtherStates};
use super::params::*;
use super::rths::{gauss, Forcing, RtHS};
use crate::counters::{Counters, Stage as Timed};

/// Number of stored time levels (FAST's NMX).
pub const NMX: usize = 4;

/// Which integration stage calls FixHSSBrTq.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    Predictor,
    Corrector,
}

/// The integrator state: displacements, velocities and accelerations at the last NMX steps
/// (a ring indexed through `IC`, `IC[0]` the current level, `IC[NMX-1]` the oldest and the
/// next one written) and the step counter.
#[derive(Debug, Clone)]
pub struct Integrator {
    pub Q: [[f64; MAXDOF]; NMX],
    pub QD: [[f64; MAXDOF]; NMX],
    pub QD2: [[f64; MAXDOF]; NMX],
    pub IC: [usize; NMX],
    pub Step: u64,
    pub DT: f64,
    pub NDOF: usize,
}

impl Integrator {
    /// Starts from the initial displacements and velocities (FAST's Initialize: `Q(:,1)`).
    pub fn new(DT: f64, NDOF: usize, Q0: &[f64; MAXDOF], QD0: &[f64; MAXDOF]) -> Self {
        let mut s = Integrator {
            Q: [[0.0; MAXDOF]; NMX],
            QD: [[0.0; MAXDOF]; NMX],
            QD2: [[0.0; MAXDOF]; NMX],
            IC: [0; NMX],
            Step: 0,
            DT,
            NDOF,
        };
        s.Q[0] = *Q0;
        s.QD[0] = *QD0;
        s.IC[0] = 0;
        for i in 1..NMX {
            s.IC[i] = (s.IC[0] + NMX - i) % NMX;
        }
        s
    }

    /// Current displacements, velocities and accelerations.
    pub fn q(&self) -> &[f64; MAXDOF] {
        &self.Q[self.IC[0]]
    }
    pub fn qd(&self) -> &[f64; MAXDOF] {
        &self.QD[self.IC[0]]
    }
    pub fn qd2(&self) -> &[f64; MAXDOF] {
        &self.QD2[self.IC[0]]
    }
    /// Mutable access to the current displacements (TimeMarch's azimuth wrap).
    pub fn q_mut(&mut self) -> &mut [f64; MAXDOF] {
        let i = self.IC[0];
        &mut self.Q[i]
    }

    /// One FAST Solver call: advances from `time` (= Step*DT) by DT. RtHS is evaluated at
    /// `time` for every stage ([`rths_call`]: control into `u`, loads, the equations of
    /// motion, `other` updated), as in FAST. On return `rths` holds the evaluation at the new
    /// state (what CalcOuts reads). `counters` times the integrator's own work as
    /// *integrate* (the caller starts it) and the evaluations by their stages.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        p: &StructParams,
        dofs: &mut Dofs,
        u: &mut Inputs,
        other: &mut OtherStates,
        rths: &mut RtHS,
        forcing: &mut dyn Forcing,
        counters: &mut Counters,
        time: f64,
    ) -> crate::Result<()> {
        // One RtHS call at (q, qd): its accelerations.
        macro_rules! rhs {
            ($q:expr, $qd:expr) => {{
                counters.pause(Timed::Integrate);
                let r = rths_call(time, p, dofs, &ContStates::new($q, $qd), u, other, rths, forcing, counters).map(|y| y.QD2T);
                counters.start(Timed::Integrate);
                r?
            }};
        }
        let n = self.NDOF;
        let dt = self.DT;
        let dt24 = dt / 24.0;
        let ic = self.IC;
        let (i1, inx) = (ic[0], ic[NMX - 1]);
        if self.Step < 3 {
            let q0 = self.Q[i1];
            let qd0 = self.QD[i1];
            let mut qt = q0;
            let mut qdt = qd0;
            let qd2t = rhs!(&qt, &qdt);
            let mut k1 = [0.0; MAXDOF];
            let mut k1d = [0.0; MAXDOF];
            for i in 0..n {
                k1[i] = dt * qd0[i];
                k1d[i] = dt * qd2t[i];
                qt[i] = q0[i] + 0.5 * k1[i];
                qdt[i] = qd0[i] + 0.5 * k1d[i];
            }
            let qd2t = rhs!(&qt, &qdt);
            let mut k2 = [0.0; MAXDOF];
            let mut k2d = [0.0; MAXDOF];
            for i in 0..n {
                k2[i] = dt * (qd0[i] + 0.5 * k1d[i]);
                k2d[i] = dt * qd2t[i];
                qt[i] = q0[i] + 0.5 * k2[i];
                qdt[i] = qd0[i] + 0.5 * k2d[i];
            }
            let qd2t = rhs!(&qt, &qdt);
            let mut k3 = [0.0; MAXDOF];
            let mut k3d = [0.0; MAXDOF];
            for i in 0..n {
                k3[i] = dt * (qd0[i] + 0.5 * k2d[i]);
                k3d[i] = dt * qd2t[i];
                qt[i] = q0[i] + k3[i];
                qdt[i] = qd0[i] + k3d[i];
            }
            let qd2t = rhs!(&qt, &qdt);
            for i in 0..n {
                let k4 = dt * (qd0[i] + k3d[i]);
                let k4d = dt * qd2t[i];
                self.Q[inx][i] = q0[i] + (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4) / 6.0;
                self.QD[inx][i] = qd0[i] + (k1d[i] + 2.0 * k2d[i] + 2.0 * k3d[i] + k4d) / 6.0;
            }
        } else {
            let (i2, i3, i4) = (ic[1], ic[2], ic[3]);
            for i in 0..n {
                let qp = self.Q[i1][i] + dt24 * (55.0 * self.QD[i1][i] - 59.0 * self.QD[i2][i] + 37.0 * self.QD[i3][i] - 9.0 * self.QD[i4][i]);
                let qdp = self.QD[i1][i] + dt24 * (55.0 * self.QD2[i1][i] - 59.0 * self.QD2[i2][i] + 37.0 * self.QD2[i3][i] - 9.0 * self.QD2[i4][i]);
                self.Q[inx][i] = qp;
                self.QD[inx][i] = qdp;
            }
            let (qt, qdt) = (self.Q[inx], self.QD[inx]);
            let qd2t = rhs!(&qt, &qdt);
            self.QD2[inx] = qd2t;
            for i in 0..n {
                self.Q[inx][i] = self.Q[i1][i] + dt24 * (9.0 * self.QD[inx][i] + 19.0 * self.QD[i1][i] - 5.0 * self.QD[i2][i] + self.QD[i3][i]);
                self.QD[inx][i] = self.QD[i1][i] + dt24 * (9.0 * self.QD2[inx][i] + 19.0 * self.QD2[i1][i] - 5.0 * self.QD2[i2][i] + self.QD2[i3][i]);
            }
            if dofs.DOF_Flag[DOF_GeAz] && forcing.hss_brake_deployed(time) {
                self.fix_hss_brake(rths, forcing, Stage::Corrector);
            }
        }
        let (qt, qdt) = (self.Q[inx], self.QD[inx]);
        self.QD2[inx] = rhs!(&qt, &qdt);

        // Rotate the ring: the level just written becomes the current one.
        let mut nic = [0usize; NMX];
        nic[0] = (ic[0] + 1) % NMX;
        for i in 1..NMX {
            nic[i] = (nic[0] + NMX - i) % NMX;
        }
        self.IC = nic;
        if dofs.DOF_Flag[DOF_GeAz] && forcing.hss_brake_deployed(time) && self.Step >= 3 {
            let (c1, c2, c3, c4, cn) = (nic[0], nic[1], nic[2], nic[3], nic[NMX - 1]);
            self.QD[cn][DOF_GeAz] = self.QD[c1][DOF_GeAz]
                + dt24 * (55.0 * self.QD2[c1][DOF_GeAz] - 59.0 * self.QD2[c2][DOF_GeAz] + 37.0 * self.QD2[c3][DOF_GeAz] - 9.0 * self.QD2[c4][DOF_GeAz]);
            self.fix_hss_brake(rths, forcing, Stage::Predictor);
        }
        self.Step += 1;
        Ok(())
    }

    /// FAST's FixHSSBrTq: if the brake can hold the generator, find the brake torque that
    /// makes the next generator-azimuth velocity zero and re-solve with that acceleration.
    fn fix_hss_brake(&mut self, rths: &mut RtHS, forcing: &mut dyn Forcing, stage: Stage) {
        let ic = self.IC;
        let dt24 = self.DT / 24.0;
        let g = DOF_GeAz;
        let qd2tc = rths.y.QD2T;
        let rqd = match stage {
            Stage::Corrector => (-self.QD[ic[0]][g] / dt24 - 19.0 * self.QD2[ic[0]][g] + 5.0 * self.QD2[ic[1]][g] - self.QD2[ic[2]][g]) / 9.0,
            Stage::Predictor => (-self.QD[ic[0]][g] / dt24 + 59.0 * self.QD2[ic[1]][g] - 37.0 * self.QD2[ic[2]][g] + 9.0 * self.QD2[ic[3]][g]) / 55.0,
        };
        let srt = rths.sets.SrtPS;
        let nact = srt.n;
        let am = &mut rths.AugMat;
        for &i in srt.as_slice() {
            am[i][MAXDOF] -= am[i][g] * rqd;
            am[i][g] = 0.0;
            am[g][i] = 0.0;
        }
        am[g][g] = 1.0;
        am[g][MAXDOF] = rqd;
        let mut sys = [[0.0; MAXDOF + 1]; MAXDOF];
        for (r, &i) in srt.as_slice().iter().enumerate() {
            for (c, &j) in srt.as_slice().iter().enumerate() {
                sys[r][c] = am[i][j];
            }
            sys[r][nact] = am[i][MAXDOF];
        }
        gauss(&mut sys, nact);
        let mut qd2t = [0.0; MAXDOF];
        for (r, &i) in srt.as_slice().iter().enumerate() {
            qd2t[i] = sys[r][nact];
        }
        let mut rqd_frc = 0.0;
        for &i in srt.as_slice() {
            rqd_frc += rths.OgnlGeAzRo[i] * qd2t[i];
        }
        let full = forcing.hss_brake_torque_applied();
        // GBRatio enters through the caller's parameters; FAST: HSSBrTrqC + (f - Rqd)*GBoxEffFac/GBRatio.
        let trq = full + (rths.OgnlGeAzRo[MAXDOF] - rqd_frc) * rths.y.GBoxEffFac / rths.GBRatio;
        if trq.abs() > full.abs() {
            forcing.set_hss_brake_torque(full, false);
            rths.y.QD2T = qd2tc;
        } else {
            rths.y.QD2T = qd2t;
            match stage {
                Stage::Corrector => {
                    let inx = ic[NMX - 1];
                    self.QD2[inx] = qd2t;
                    for i in 0..self.NDOF {
                        self.QD[inx][i] = self.QD[ic[0]][i] + dt24 * (9.0 * self.QD2[inx][i] + 19.0 * self.QD2[ic[0]][i] - 5.0 * self.QD2[ic[1]][i] + self.QD2[ic[2]][i]);
                    }
                }
                Stage::Predictor => {
                    self.QD2[ic[0]] = qd2t;
                }
            }
            forcing.set_hss_brake_torque(trq, true);
        }
    }
}
