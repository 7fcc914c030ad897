//! The aerodynamic step benchmark `curvefast bench` calls: a synthetic three-blade rotor
//! (WindPACT-like proportions) turning in steady sheared wind, timed per blade element for
//! EQUIL with STEADY stall, for DYNIN with BEDDOES, and for EQUIL on a swept rotor with
//! CurveFAST's drag correction.

use super::params::*;
use super::rigid::RigidRotor;
use super::AeroDyn;
use crate::inflow::{HubHeight, Wind};
use nalgebra::Vector3;
use std::f64::consts::PI;
use std::time::Instant;

/// Which AeroDyn configuration to time.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BenchCase {
    /// EQUIL, SWIRL, Prandtl tip and hub loss, STEADY stall.
    Equil,
    /// DYNIN (generalized dynamic wake), SWIRL, BEDDOES dynamic stall.
    DyninBeddoes,
    /// [`BenchCase::Equil`] on a swept rotor with CurveFAST's drag correction (SweepAero) on
    /// every blade: reference axes turned by the slope of an eq. 3.27 sweep (2.8 m at the tip,
    /// quadratic from 40% span).
    EquilSwept,
}

/// The result of [`bench_aero_step`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BenchResult {
    pub case: BenchCase,
    pub steps: usize,
    pub elements_per_step: usize,
    /// Mean wall time of one aerodynamic step (s).
    pub seconds_per_step: f64,
    /// Mean wall time per blade element and step (s).
    pub seconds_per_element: f64,
    /// CPU time of this thread per blade element and step (s), where the OS reports it
    /// (Linux `/proc/thread-self/schedstat`); unlike wall time it does not grow with machine load.
    pub cpu_seconds_per_element: Option<f64>,
    /// Rotor thrust after the last step (N), to keep the work observable.
    pub final_thrust: f64,
}

/// CPU time consumed by the calling thread (ns), if the OS exposes it.
fn thread_cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

/// A synthetic airfoil with a linear lift range, stall and flat-plate post-stall behaviour.
fn synthetic_airfoil() -> AirfoilSet {
    let alpha: Vec<f64> = (-180..=180).map(|d| (d as f64).to_radians()).collect();
    let stall = 12f64.to_radians();
    let cl: Vec<f64> = alpha
        .iter()
        .map(|&a| {
            let plate = 2.0 * a.sin() * a.cos();
            if a.abs() < stall {
                2.0 * PI * a * 0.95
            } else {
                let w = (-(a.abs() - stall) / 0.1).exp();
                w * 2.0 * PI * 0.95 * stall.copysign(a) + (1.0 - w) * plate
            }
        })
        .collect();
    let cd = alpha.iter().map(|a| 0.008 + 1.9 * a.sin().powi(2)).collect();
    let cm = alpha.iter().map(|a| -0.08 * a.sin()).collect();
    AirfoilSet {
        name: "synthetic".into(),
        table_id: vec![0.0],
        alpha,
        cl: vec![cl],
        cd: vec![cd],
        cm: vec![cm],
        aol: vec![0.0],
        cna: vec![2.0 * PI * 0.95],
        cns: vec![1.3],
        cnsl: vec![-0.8],
        aod: vec![0.0],
        cdo: vec![0.008],
    }
}

/// Times `steps` aerodynamic steps (DTAero = 0.01 s, 20 rpm, 11 m/s with shear) of a
/// three-blade, 35 m rotor with `elements` elements per blade. Errors only if the model fails.
pub fn bench_aero_step(case: BenchCase, elements: usize, steps: usize) -> crate::Result<BenchResult> {
    let (hub, tip) = (1.75, 35.0);
    let n = elements.max(1);
    let dr = (tip - hub) / n as f64;
    let els: Vec<ElementDef> = (0..n)
        .map(|i| {
            let f = (i as f64 + 0.5) / n as f64;
            ElementDef {
                relm: hub + (i as f64 + 0.5) * dr,
                twist: (11.0 * (1.0 - f)).to_radians(),
                dr,
                chord: 2.8 - 1.8 * f,
                foil: 0,
                print: false,
                print_wind: false,
            }
        })
        .collect();
    let (inflow, stall) = match case {
        BenchCase::Equil | BenchCase::EquilSwept => (InfModel::Equil, StallMod::Steady),
        BenchCase::DyninBeddoes => (InfModel::Dynin, StallMod::Beddoes),
    };
    let params = AeroParams {
        title: "benchmark rotor".into(),
        stall,
        use_cm: true,
        inflow,
        wake: IndModel::Swirl,
        atoler: 0.005,
        tip_loss: TipLoss::Prandtl,
        hub_loss: HubLoss::Prandtl,
        wind_file: "synthetic".into(),
        ref_ht: 84.0,
        tower: TowerModel::Shadow { twr_shad: 0.0, shad_hwid: 1.0, t_shad_refpt: 1.0 },
        rho: 1.225,
        kin_visc: 1.464e-5,
        dt_aero: 0.01,
        foil_names: vec!["synthetic".into()],
        airfoils: vec![synthetic_airfoil()],
        elements: els.clone(),
        multi_tab: MultiTab::Single,
        curvefast: false,
        source: Default::default(),
    };
    let mut wind = HubHeight::steady(11.0, 84.0, 70.0);
    wind.vert_shear[0] = 0.14;
    let rotor = RigidRotor {
        num_blades: 3,
        precone: (-2.5f64).to_radians(),
        hub_rad: hub,
        tip_rad: tip,
        hub_position: Vector3::new(-3.3, 0.0, 84.0),
        rot_speed: 20.0 * PI / 30.0,
        pitch: vec![2f64.to_radians(); 3],
    };
    let swept = case == BenchCase::EquilSwept;
    let mut config = rotor.config();
    if swept {
        config.sweep_aero = vec![true; 3];
    }
    // Sine and cosine of the reference-axis slope of each element (eq. 3.27), for the swept case.
    let slope: Vec<(f64, f64)> = els
        .iter()
        .map(|e| {
            let f = (e.relm - hub) / (tip - hub);
            let d = if swept && f > 0.4 { 2.0 * 2.8 * (f - 0.4) / (0.36 * (tip - hub)) } else { 0.0 };
            d.atan().sin_cos()
        })
        .collect();
    let mut ad = AeroDyn::new(params, Wind::HubHeight(wind), &config)?;
    let mut m = rotor.new_markers(n);
    // Warm up past DYNIN's one-second start so that every model runs in the timed loop.
    let warm = 120;
    let mut thrust = 0.0;
    let mut t0 = Instant::now();
    let mut c0 = None;
    for i in 0..warm + steps {
        if i == warm {
            t0 = Instant::now();
            c0 = thread_cpu_ns();
        }
        let time = i as f64 * 0.01;
        rotor.fill_markers(rotor.rot_speed * time, &els, &mut m);
        if swept {
            for blade in m.blade.iter_mut() {
                for (mk, &(s, c)) in blade.iter_mut().zip(&slope) {
                    let (e1, t) = (mk.axis(1), mk.axis(2));
                    let (e1s, ts) = (c * e1 - s * t, s * e1 + c * t);
                    for k in 0..3 {
                        mk.orientation[(1, k)] = e1s[k];
                        mk.orientation[(2, k)] = ts[k];
                    }
                }
            }
        }
        let loads = ad.calculate_loads(time, &m)?;
        if i + 1 == warm + steps {
            thrust = rotor.torque_thrust(loads, &m, &els).1;
        }
    }
    let secs = t0.elapsed().as_secs_f64();
    let steps_f = steps.max(1) as f64;
    let cpu = match (c0, thread_cpu_ns()) {
        (Some(a), Some(b)) if b >= a => Some((b - a) as f64 * 1e-9 / steps_f / (3 * n) as f64),
        _ => None,
    };
    Ok(BenchResult {
        case,
        steps,
        elements_per_step: 3 * n,
        seconds_per_step: secs / steps_f,
        seconds_per_element: secs / steps_f / (3 * n) as f64,
        cpu_seconds_per_element: cpu,
        final_thrust: thrust,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bench_runs_every_case() {
        for case in [BenchCase::Equil, BenchCase::DyninBeddoes, BenchCase::EquilSwept] {
            let r = bench_aero_step(case, 8, 20).unwrap();
            assert_eq!(r.elements_per_step, 24);
            assert!(r.final_thrust > 1.0e4 && r.final_thrust < 1.0e6, "{case:?} thrust {}", r.final_thrust);
            assert!(r.seconds_per_element > 0.0);
        }
    }
}
