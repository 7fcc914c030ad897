//! Steady rotor performance, the WT_Perf step of Larwood (2009, section 4.3.1): power, thrust and
//! torque coefficients over tip-speed ratio and blade pitch from the deck's own AeroDyn, the rotor
//! rigid (every structural DOF off), equilibrium inflow (EQUIL), static airfoil tables (STEADY),
//! no tower shadow, in steady uniform wind. The rotor turns about a level shaft: the deck's shaft
//! tilt is not modelled (the reported `tilt_ignored` says when it is not zero); precone is.
//!
//! Cp = Q Ω / (½ ρ π R² V³), Ct = T / (½ ρ π R² V²), Cq = Q / (½ ρ π R³ V²), R = TipRad.

use crate::aero::rigid::RigidRotor;
use crate::aero::AeroDyn;
use crate::error::Result;
use crate::input::aerodyn::{AeroDynInput, InfModel, StallMod, TowerInfluence};
use crate::input::fst::PrimaryFile;
use nalgebra::Vector3;
use std::path::Path;

/// Coefficient surfaces: rows are tip-speed ratios, columns pitch angles.
#[derive(Debug, Clone, PartialEq)]
pub struct Surfaces {
    pub tsr: Vec<f64>,
    /// deg
    pub pitch_deg: Vec<f64>,
    /// Wind speed of the runs (m/s).
    pub wind: f64,
    pub air_density: f64,
    pub tip_rad: f64,
    pub cp: Vec<Vec<f64>>,
    pub ct: Vec<Vec<f64>>,
    pub cq: Vec<Vec<f64>>,
    /// The deck's shaft tilt (deg) when not zero.
    pub tilt_ignored: Option<f64>,
}

/// `a:b:c` (from a to c in steps of b, MATLAB's order) or one value.
pub fn parse_range(s: &str) -> std::result::Result<Vec<f64>, String> {
    let v: Vec<f64> = s.split(':').map(|x| x.trim().parse::<f64>().map_err(|_| format!("\"{s}\": \"{x}\" is not a number"))).collect::<std::result::Result<_, _>>()?;
    match v.as_slice() {
        [x] => Ok(vec![*x]),
        [a, b, c] => {
            if !(*b > 0.0) || c < a {
                return Err(format!("\"{s}\" needs a step > 0 and an end >= the start (a:step:end)"));
            }
            let n = ((c - a) / b + 1e-9).floor() as usize;
            if n > 10_000 {
                return Err(format!("\"{s}\" has {} points; at most 10001", n + 1));
            }
            Ok((0..=n).map(|k| a + k as f64 * b).collect())
        }
        _ => Err(format!("\"{s}\" must be a value or a:step:end")),
    }
}

/// Steady BEM surfaces of the deck at `fst_path` in uniform wind `wind` (m/s).
pub fn surfaces(fst_path: &Path, tsr: &[f64], pitch_deg: &[f64], wind: f64) -> Result<Surfaces> {
    let fst = PrimaryFile::read(fst_path)?;
    let ad_path = crate::input::paths::resolve(fst_path, fst.line_of("ADFile").unwrap_or(0), "ADFile", &fst.ADFile)?;
    let mut input = AeroDynInput::read(&ad_path)?;
    input.StallMod = StallMod::Steady;
    input.InfModel = InfModel::Equil;
    input.Tower = TowerInfluence::Shadow { TwrShad: 0.0, ShadHWid: 9999.9, T_Shad_Refpt: 9999.9 };
    let q = 0.5 * input.AirDens * std::f64::consts::PI * fst.TipRad * fst.TipRad * wind * wind;
    let mut s = Surfaces {
        tsr: tsr.to_vec(),
        pitch_deg: pitch_deg.to_vec(),
        wind,
        air_density: input.AirDens,
        tip_rad: fst.TipRad,
        cp: Vec::new(),
        ct: Vec::new(),
        cq: Vec::new(),
        tilt_ignored: (fst.ShftTilt != 0.0).then(|| fst.ShftTilt.to_degrees()),
    };
    for &l in tsr {
        let (mut rp, mut rt, mut rq) = (Vec::new(), Vec::new(), Vec::new());
        for &p in pitch_deg {
            let (torque, thrust) = operating_point(&fst, &input, wind, l * wind / fst.TipRad, p.to_radians())?;
            rq.push(torque / (q * fst.TipRad));
            rt.push(thrust / q);
            rp.push(torque * l * wind / fst.TipRad / (q * wind));
        }
        s.cp.push(rp);
        s.ct.push(rt);
        s.cq.push(rq);
    }
    Ok(s)
}

/// Aerodynamic torque and thrust (N·m, N) of the rigid rotor at `rot_speed` (rad/s) and
/// `pitch` (rad), averaged over three azimuths of one blade passage (after AeroDyn's first,
/// induction-free call).
pub fn operating_point(fst: &PrimaryFile, input: &AeroDynInput, wind: f64, rot_speed: f64, pitch: f64) -> Result<(f64, f64)> {
    let rr = RigidRotor {
        num_blades: fst.NumBl,
        precone: fst.PreCone[0],
        hub_rad: fst.HubRad,
        tip_rad: fst.TipRad,
        hub_position: Vector3::new(fst.OverHang, 0.0, input.HH),
        rot_speed,
        pitch: vec![pitch; fst.NumBl],
    };
    let w = crate::inflow::Wind::HubHeight(crate::inflow::HubHeight::steady(wind, input.HH, 2.0 * fst.TipRad));
    let mut ad = AeroDyn::init(input, w, &rr.config())?;
    let els = ad.params.elements.clone();
    let mut m = rr.new_markers(els.len());
    let dt = ad.dt_aero();
    let n = 3;
    let (mut q, mut t) = (0.0, 0.0);
    // AeroDyn's first call has no induction (ELEMFRC skips it until loads exist): discard it.
    for k in 0..=n {
        let az = 2.0 * std::f64::consts::PI / (fst.NumBl as f64) * k as f64 / n as f64;
        rr.fill_markers(az, &els, &mut m);
        let loads = ad.calculate_loads(k as f64 * dt, &m)?;
        if k > 0 {
            let (qk, tk) = rr.torque_thrust(loads, &m, &els);
            q += qk / n as f64;
            t += tk / n as f64;
        }
    }
    Ok((q, t))
}

fn bracket(x: f64, v: &[f64]) -> (usize, f64) {
    if v.len() < 2 {
        return (0, 0.0);
    }
    let i = v.windows(2).position(|w| x <= w[1]).unwrap_or(v.len() - 2);
    let t = (x - v[i]) / (v[i + 1] - v[i]);
    (i, t.clamp(0.0, 1.0))
}

impl Surfaces {
    /// Bilinear interpolation of a surface at (tsr, pitch deg), held at the grid's edges.
    pub fn interp(&self, table: &[Vec<f64>], tsr: f64, pitch_deg: f64) -> f64 {
        let (i, u) = bracket(tsr, &self.tsr);
        let (j, w) = bracket(pitch_deg, &self.pitch_deg);
        let at = |a: usize, b: usize| table[a.min(self.tsr.len() - 1)][b.min(self.pitch_deg.len() - 1)];
        let (i1, j1) = ((i + 1).min(self.tsr.len() - 1), (j + 1).min(self.pitch_deg.len() - 1));
        (1.0 - u) * ((1.0 - w) * at(i, j) + w * at(i, j1)) + u * ((1.0 - w) * at(i1, j) + w * at(i1, j1))
    }

    /// The grid point of maximum Cp: (Cp, tsr, pitch deg).
    pub fn cp_max(&self) -> (f64, f64, f64) {
        let mut best = (f64::MIN, 0.0, 0.0);
        for (i, row) in self.cp.iter().enumerate() {
            for (j, &c) in row.iter().enumerate() {
                if c > best.0 {
                    best = (c, self.tsr[i], self.pitch_deg[j]);
                }
            }
        }
        best
    }

    /// ROSCO's `Cp_Ct_Cq` text layout (ROSCO toolbox `write_rotor_performance`): pitch vector,
    /// TSR vector, wind speed, then the three matrices (rows TSR, columns pitch).
    pub fn rosco_text(&self, title: &str) -> String {
        use std::fmt::Write;
        let mut o = String::new();
        let _ = writeln!(o, "# ----- Rotor performance tables for the {title} wind turbine ----- ");
        let _ = writeln!(o, "# ------------ Written by CurveFAST {} (curvefast perf: steady BEM, EQUIL, STEADY, rigid rotor) ------------ ", crate::PROGRAM_VERSION);
        let _ = writeln!(o);
        let _ = writeln!(o, "# Pitch angle vector, {} entries - x axis (matrix columns) (deg)", self.pitch_deg.len());
        let _ = writeln!(o, "{}", self.pitch_deg.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>().join("   "));
        let _ = writeln!(o, "# TSR vector, {} entries - y axis (matrix rows) (-)", self.tsr.len());
        let _ = writeln!(o, "{}", self.tsr.iter().map(|v| format!("{v:.4}")).collect::<Vec<_>>().join("    "));
        let _ = writeln!(o, "# Wind speed vector - z axis (m/s)");
        let _ = writeln!(o, "{:.4}    ", self.wind);
        for (name, t) in [("# Power coefficient", &self.cp), ("#  Thrust coefficient", &self.ct), ("# Torque coefficient", &self.cq)] {
            let _ = writeln!(o);
            let _ = writeln!(o, "{name}");
            let _ = writeln!(o);
            for row in t {
                let _ = writeln!(o, "{}   ", row.iter().map(|v| format!("{v:.6}")).collect::<Vec<_>>().join("   "));
            }
            let _ = writeln!(o);
        }
        o
    }
}
