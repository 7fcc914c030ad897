//! The SWRT variable-speed controller of the CertTest (UserVSCont_KP.f90, K. Pierce):
//! VSContrl = 2 (UserVSCont) and, as in the distributed FAST v7, GenModel = 3 (UserGen calls
//! the same routine).
//!
//! Every 5 time steps the generator speed (rpm) is low-pass filtered
//! (`FRPM = 0.7 FRPM_prev + 0.3 RPM`), clamped to the table and looked up in `Spd_Trq.dat`;
//! at every new time step the commanded torque passes a first-order lag of time constant
//! 0.05 s (discretised as `FTRQ = C1 FTRQ + C2 OLTRQ`, `C1 = exp(-DT/0.05)`), one step
//! behind. The routine returns the torque on the LSS side and so insists on GBRatio = 1.
#![allow(non_snake_case)]

use std::path::Path;

use super::user::{GenInput, UserCtx, UserGen, UserVSCont};
use crate::error::InputError;
use crate::input::spd_trq::SpdTrq;
use crate::Result;

/// Time constant of the torque lag (s).
pub const TCONST: f64 = 0.05;
/// Time steps between table look-ups.
pub const NST: usize = 5;

/// Linear interpolation in an increasing table, clamped at both ends (NWTC InterpBin).
pub fn interp_bin(x: f64, xs: &[f64], ys: &[f64]) -> f64 {
    let n = xs.len();
    if x <= xs[0] {
        return ys[0];
    }
    if x >= xs[n - 1] {
        return ys[n - 1];
    }
    let (mut lo, mut hi) = (0usize, n - 1);
    while hi - lo > 1 {
        let mid = (hi + lo) / 2;
        if x >= xs[mid] {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    ys[lo] + (ys[hi] - ys[lo]) * (x - xs[lo]) / (xs[hi] - xs[lo])
}

/// The SAVEd variables of UserVSCont_KP.
#[derive(Debug, Clone, PartialEq)]
pub struct KpState {
    /// Filtered rpm history, FRPM(1..5) at 0..4.
    pub FRPM: [f64; 5],
    /// Table torque of the last look-up (N·m).
    pub TRQ: f64,
    /// Lagged torque (N·m): the generator torque.
    pub FTRQ: f64,
    /// Table torque fed into the lag at the last update.
    pub OLTRQ: f64,
    /// Time of the last look-up.
    pub TLST: f64,
    /// Half a step past the time of the last lag update.
    pub TTRQ: f64,
}

/// UserVSCont_KP with its `Spd_Trq.dat` table.
#[derive(Debug, Clone)]
pub struct KpVsCont {
    pub table: SpdTrq,
    /// The schedule as used (at least two points, as FAST pads it).
    pub RPMSCH: Vec<f64>,
    pub TRQSCH: Vec<f64>,
    pub SMPDT: f64,
    pub C1: f64,
    pub C2: f64,
    pub state: KpState,
}

impl KpVsCont {
    /// Reads `spd_trq.dat` from the deck's directory. GBRatio must be 1 (FAST v7 aborts at the
    /// first call otherwise; here the deck is refused up front).
    pub fn from_deck_dir(deck: &Path, line: usize, variable: &str, GBRatio: f64, DT: f64) -> Result<Self> {
        if GBRatio != 1.0 {
            return Err(InputError::invalid(
                deck,
                Some(line),
                variable,
                format!("selects UserVSCont_KP, which needs GBRatio = 1.0 (it returns LSS torque), found GBRatio = {GBRatio}"),
            )
            .into());
        }
        let path = crate::input::paths::resolve(deck, line, variable, "spd_trq.dat")?;
        Ok(Self::new(SpdTrq::read(&path)?, DT))
    }

    pub fn new(table: SpdTrq, DT: f64) -> Self {
        let mut RPMSCH = table.RPMSCH.clone();
        let mut TRQSCH = table.TRQSCH.clone();
        if RPMSCH.is_empty() {
            RPMSCH.push(0.0);
            TRQSCH.push(0.0);
        }
        if RPMSCH.len() < 2 {
            RPMSCH.push(RPMSCH[0]);
            TRQSCH.push(TRQSCH[0]);
        }
        let C1 = (-DT / TCONST).exp();
        KpVsCont {
            table,
            RPMSCH,
            TRQSCH,
            SMPDT: NST as f64 * DT,
            C1,
            C2: 1.0 - C1,
            state: KpState { FRPM: [0.0; 5], TRQ: 0.0, FTRQ: 0.0, OLTRQ: 0.0, TLST: 0.0, TTRQ: 0.0 },
        }
    }

    /// UserVSCont (UserVSCont_KP.f90): returns (GenTrq, ElecPwr).
    pub fn compute(&mut self, ZTime: f64, DT: f64, u: &GenInput) -> (f64, f64) {
        let s = &mut self.state;
        let DELT = ZTime - s.TLST;
        if DELT >= self.SMPDT - 0.5 * DT {
            s.TLST = ZTime;
            for i in (1..5).rev() {
                s.FRPM[i] = s.FRPM[i - 1];
            }
            let RPM = u.HSS_Spd * 30.0 / std::f64::consts::PI;
            s.FRPM[0] = 0.7 * s.FRPM[1] + 0.3 * RPM;
            let n = self.RPMSCH.len();
            s.FRPM[0] = s.FRPM[0].max(self.RPMSCH[0]).min(self.RPMSCH[n - 1]);
            s.TRQ = interp_bin(s.FRPM[0], &self.RPMSCH, &self.TRQSCH);
        }
        if ZTime > s.TTRQ {
            s.FTRQ = self.C1 * s.FTRQ + self.C2 * s.OLTRQ;
            s.OLTRQ = s.TRQ;
            s.TTRQ = ZTime + 0.5 * DT;
        }
        let GenTrq = s.FTRQ + u.DelGenTrq;
        let ElecPwr = if GenTrq > 0.0 { GenTrq * u.HSS_Spd * u.GenEff } else { GenTrq * u.HSS_Spd / u.GenEff };
        (GenTrq, ElecPwr)
    }
}

impl UserVSCont for KpVsCont {
    fn user_vs_cont(&mut self, ctx: &UserCtx<'_>, u: &GenInput) -> Result<(f64, f64)> {
        Ok(self.compute(ctx.ZTime, ctx.DT, u))
    }
}

impl UserGen for KpVsCont {
    /// UserGen of UserVSCont_KP.f90: the same as UserVSCont.
    fn user_gen(&mut self, ctx: &UserCtx<'_>, u: &GenInput) -> Result<(f64, f64)> {
        Ok(self.compute(ctx.ZTime, ctx.DT, u))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interpolation_clamps_and_hits_nodes() {
        let xs = [0.0, 10.0, 20.0];
        let ys = [1.0, 3.0, 7.0];
        assert_eq!(interp_bin(-5.0, &xs, &ys), 1.0);
        assert_eq!(interp_bin(25.0, &xs, &ys), 7.0);
        assert_eq!(interp_bin(10.0, &xs, &ys), 3.0);
        assert!((interp_bin(15.0, &xs, &ys) - 5.0).abs() < 1e-12);
    }
}
