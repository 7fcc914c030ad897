//! The aerodynamic step benchmark `curvefast bench` calls: a synthetic three-blade rotor
//! (WindPACT-like proportions) turning in steady sheared wind, timed per blade element for
//! EQUIL with STEADY stall and for DYNIN with BEDDOES.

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
    /// Rotor thrust after the last step (N), to keep the work observable.
    pub final_thrust: f64,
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
        BenchCase::Equil => (InflowModel::Equil { drag_axial: false, drag_tangential: false }, StallModel::Steady),
        BenchCase::DyninBeddoes => (InflowModel::Dynin, StallModel::Beddoes),
    };
    let params = AeroParams {
        title: "benchmark rotor".into(),
        stall,
        use_cm: true,
        inflow,
        wake: WakeModel::Swirl,
        atoler: 0.005,
        tip_loss: TipLossModel::Prandtl,
        hub_loss: HubLossModel::Prandtl,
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
        dynin_min_mean_wind: DYNIN_MIN_MEAN_WIND_FAST,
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
    let mut ad = AeroDyn::new(params, Wind::HubHeight(wind), &rotor.config())?;
    let mut m = rotor.new_markers(n);
    // Warm up past DYNIN's one-second start so that every model runs in the timed loop.
    let warm = 120;
    let mut thrust = 0.0;
    let mut t0 = Instant::now();
    for i in 0..warm + steps {
        if i == warm {
            t0 = Instant::now();
        }
        let time = i as f64 * 0.01;
        rotor.fill_markers(rotor.rot_speed * time, &els, &mut m);
        let loads = ad.calculate_loads(time, &m)?;
        if i + 1 == warm + steps {
            thrust = rotor.torque_thrust(loads, &m, &els).1;
        }
    }
    let secs = t0.elapsed().as_secs_f64();
    let steps_f = steps.max(1) as f64;
    Ok(BenchResult {
        case,
        steps,
        elements_per_step: 3 * n,
        seconds_per_step: secs / steps_f,
        seconds_per_element: secs / steps_f / (3 * n) as f64,
        final_thrust: thrust,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bench_runs_both_cases() {
        for case in [BenchCase::Equil, BenchCase::DyninBeddoes] {
            let r = bench_aero_step(case, 8, 20).unwrap();
            assert_eq!(r.elements_per_step, 24);
            assert!(r.final_thrust > 1.0e4 && r.final_thrust < 1.0e6, "{case:?} thrust {}", r.final_thrust);
            assert!(r.seconds_per_element > 0.0);
        }
    }
}
