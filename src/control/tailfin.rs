//! Tail-fin aerodynamics of furling turbines (AeroCalc.f90, TFinAero; TFinMod 1).
//!
//! The undisturbed wind at the fin's centre of pressure (less the average rotor axial
//! induction along the shaft when SubAxInd) is taken into the fin frame, the fin's own
//! velocity subtracted, and the fin treated as one airfoil section of area TFinArea at the
//! angle of attack `atan2(Vy, Vx)`. Only the in-plane components enter the dynamic pressure.
//! FAST v7 never sets the fin's pitching moment TFinKMz: it stays zero.
#![allow(non_snake_case)]

use crate::Result;

/// What RtHS hands to TFinAero.
#[derive(Debug, Clone, Copy)]
pub struct TFinInput {
    /// Fin centre of pressure, downwind / lateral / vertical from the inertial origin
    /// (FAST passes `rK(1), -rK(3), rK(2)`).
    pub TFinCPxi: f64,
    pub TFinCPyi: f64,
    pub TFinCPzi: f64,
    /// Fin centre-of-pressure velocity along p1, -p3 and p2 (m/s).
    pub TFinCPVx: f64,
    pub TFinCPVy: f64,
    pub TFinCPVz: f64,
    /// Fin-frame unit vectors (chordline, in-plane up, normal to the fin) and the shaft axis
    /// c1, in FAST's inertial frame (x downwind, y up, z lateral).
    pub p1: [f64; 3],
    pub p2: [f64; 3],
    pub p3: [f64; 3],
    pub c1: [f64; 3],
    /// Tail-furl angle and rate, for UserTFin.
    pub TFrlDef: f64,
    pub TFrlRate: f64,
    /// Platform reference height (m): the wind is sampled at `TFinCPzi - PtfmRef`.
    pub PtfmRef: f64,
    /// Air density (kg/m^3).
    pub AirDens: f64,
    /// AeroDyn's average axial induction velocity (m/s), `None` if AeroDyn cannot give it
    /// (FAST v7 then zeroes the fin's wind).
    pub AvgInfl: Option<f64>,
}

/// TFinAero's results (FAST's TailAero module variables, also CalcOuts channels).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TFinOutput {
    /// Angle of attack (rad).
    pub TFinAOA: f64,
    /// Dynamic pressure (Pa).
    pub TFinQ: f64,
    pub TFinCL: f64,
    pub TFinCD: f64,
    pub TFinCM: f64,
    /// Force along the chordline and normal to the fin (N) at the centre of pressure.
    pub TFinKFx: f64,
    pub TFinKFy: f64,
    /// Pitching moment (N·m): always zero in FAST v7.
    pub TFinKMz: f64,
}

impl TFinOutput {
    /// FKAero = TFinKFx p1 - TFinKFy p3 (RtHS), the aerodynamic force on the fin.
    pub fn FKAero(&self, p1: &[f64; 3], p3: &[f64; 3]) -> [f64; 3] {
        [0, 1, 2].map(|i| self.TFinKFx * p1[i] - self.TFinKFy * p3[i])
    }

    /// MAAero = TFinKMz p2 (RtHS).
    pub fn MAAero(&self, p2: &[f64; 3]) -> [f64; 3] {
        [0, 1, 2].map(|i| self.TFinKMz * p2[i])
    }
}

fn dot(a: &[f64; 3], b: &[f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// TFinAero, TFinMod 1. `wind(x, y, z)` returns the undisturbed wind (AeroDyn frame: x
/// downwind, y lateral, z up) at an AeroDyn-frame position; `clcd(alpha, nfoil)` returns
/// (CL, CD, CM) of airfoil `nfoil` (1-based) at `alpha` (rad), as AeroDyn's CLCD.
pub fn tfin_aero_standard(
    TFinArea: f64,
    SubAxInd: bool,
    TFinNFoil: i32,
    u: &TFinInput,
    wind: &mut dyn FnMut([f64; 3]) -> Result<[f64; 3]>,
    clcd: &mut dyn FnMut(f64, i32) -> Result<(f64, f64, f64)>,
) -> Result<TFinOutput> {
    let w = wind([u.TFinCPxi, u.TFinCPyi, u.TFinCPzi - u.PtfmRef])?;
    // AeroDyn (x, y, z) to FAST inertial (x, z, -y).
    let mut WindVelEK = [w[0], w[2], -w[1]];
    if SubAxInd {
        match u.AvgInfl {
            Some(a) => {
                for i in 0..3 {
                    WindVelEK[i] -= a * u.c1[i];
                }
            }
            None => WindVelEK = [0.0; 3],
        }
    }
    let TFinWndVx = dot(&WindVelEK, &u.p1);
    let TFinWndVy = -dot(&WindVelEK, &u.p3);
    let Vx = TFinWndVx - u.TFinCPVx;
    let Vy = TFinWndVy - u.TFinCPVy;
    let TFinQ = 0.5 * u.AirDens * (Vx * Vx + Vy * Vy);
    let TFinQArea = TFinQ * TFinArea;
    let TFinAOA = Vy.atan2(Vx);
    let (s, c) = TFinAOA.sin_cos();
    let (TFinCL, TFinCD, TFinCM) = clcd(TFinAOA, TFinNFoil)?;
    Ok(TFinOutput {
        TFinAOA,
        TFinQ,
        TFinCL,
        TFinCD,
        TFinCM,
        TFinKFx: (TFinCD * c - TFinCL * s) * TFinQArea,
        TFinKFy: (TFinCD * s + TFinCL * c) * TFinQArea,
        TFinKMz: 0.0,
    })
}
