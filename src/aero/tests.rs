//! Model-level tests of the AeroDyn port against hand-derivable cases.

use super::airfoil::clcd;
use super::params::*;
use super::rigid::RigidRotor;
use super::AeroDyn;
use crate::inflow::{FullField, HubHeight, Wind};
use nalgebra::Vector3;
use std::f64::consts::PI;

/// A thin-airfoil-like table covering -180..180 deg.
pub(crate) fn plate(cna: f64) -> AirfoilSet {
    let alpha: Vec<f64> = (-180..=180).map(|d| (d as f64).to_radians()).collect();
    let cl = alpha.iter().map(|a| cna * a.sin() * a.cos()).collect();
    let cd = alpha.iter().map(|a| 0.01 + 1.8 * a.sin().powi(2)).collect();
    let cm = alpha.iter().map(|a| -0.05 * a.sin()).collect();
    AirfoilSet {
        name: "plate".into(),
        table_id: vec![0.0],
        alpha,
        cl: vec![cl],
        cd: vec![cd],
        cm: vec![cm],
        aol: vec![0.0],
        cna: vec![cna],
        cns: vec![2.0],
        cnsl: vec![-2.0],
        aod: vec![0.0],
        cdo: vec![0.01],
    }
}

/// `n` equal elements from `hub` to `tip` with linear chord and twist.
pub(crate) fn elements(n: usize, hub: f64, tip: f64, chord: (f64, f64), twist_deg: (f64, f64)) -> Vec<ElementDef> {
    let dr = (tip - hub) / n as f64;
    (0..n)
        .map(|i| {
            let f = (i as f64 + 0.5) / n as f64;
            ElementDef {
                relm: hub + (i as f64 + 0.5) * dr,
                twist: (twist_deg.0 + f * (twist_deg.1 - twist_deg.0)).to_radians(),
                dr,
                chord: chord.0 + f * (chord.1 - chord.0),
                foil: 0,
                print: i == n / 2,
                print_wind: false,
            }
        })
        .collect()
}

pub(crate) fn params(elements: Vec<ElementDef>, inflow: InfModel, wake: IndModel, stall: StallMod) -> AeroParams {
    AeroParams {
        title: "test rotor".into(),
        stall,
        use_cm: true,
        inflow,
        wake,
        atoler: 0.005,
        tip_loss: TipLoss::Prandtl,
        hub_loss: HubLoss::Prandtl,
        wind_file: "steady.wnd".into(),
        ref_ht: 30.0,
        tower: TowerModel::Shadow { twr_shad: 0.0, shad_hwid: 1.0, t_shad_refpt: 1.0 },
        rho: 1.225,
        kin_visc: 1.464e-5,
        dt_aero: 0.01,
        foil_names: vec!["plate.dat".into()],
        airfoils: vec![plate(2.0 * PI)],
        elements,
        multi_tab: MultiTab::Single,
        curvefast: false,
        source: Default::default(),
    }
}

pub(crate) fn rotor(nb: usize, hub: f64, tip: f64, rpm: f64, pitch_deg: f64) -> RigidRotor {
    RigidRotor {
        num_blades: nb,
        precone: 0.0,
        hub_rad: hub,
        tip_rad: tip,
        hub_position: Vector3::new(-3.0, 0.0, 30.0),
        rot_speed: rpm * PI / 30.0,
        pitch: vec![pitch_deg.to_radians(); nb],
    }
}

fn equil() -> InfModel {
    InfModel::Equil
}

#[test]
fn induction_off_gives_table_lift_and_drag() {
    let els = elements(1, 1.0, 11.0, (1.0, 1.0), (0.0, 0.0));
    let p = params(els.clone(), equil(), IndModel::None, StallMod::Steady);
    let rr = rotor(1, 1.0, 11.0, 60.0, 0.0);
    let mut ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(8.0, 30.0, 22.0)), &rr.config()).unwrap();
    let mut m = rr.new_markers(1);
    // Blade horizontal (azimuth 90 deg): the element sits at hub height.
    rr.fill_markers(PI / 2.0, &els, &mut m);
    let loads = ad.calculate_loads(0.0, &m).unwrap().clone();
    let omega_r = 2.0 * PI * 6.0;
    let w2 = 64.0 + omega_r * omega_r;
    let phi = 8.0f64.atan2(omega_r);
    let (cl, cd, cm) = clcd(&ad.params.airfoils[0], 0, phi, &mut 0.0).unwrap();
    assert!((ad.alpha(0, 0) - phi).abs() < 1e-12);
    assert!((ad.w2(0, 0) - w2).abs() < 1e-9);
    let q = 0.5 * 1.225 * w2 * 1.0;
    // Force per unit length along the rotor normal and against the rotation direction.
    let fn_ = q * (cl * phi.cos() + cd * phi.sin());
    let ft = q * (cl * phi.sin() - cd * phi.cos());
    let l = &loads.blade[0][0];
    let mk = &m.blade[0][0];
    let f = l.force[0] * mk.axis(0) + l.force[1] * mk.axis(1);
    assert!((f[0] - fn_).abs() < 1e-9 * fn_.abs(), "{} vs {}", f[0], fn_);
    // Tangential force drives the rotor: at azimuth 90 the blade points right (-y) and moves down.
    assert!((-f[2] - ft).abs() < 1e-9 * ft.abs(), "{} vs {}", -f[2], ft);
    assert!((l.moment[2] - q * cm * 1.0).abs() < 1e-12);
    // Lift and drag recovered from the loads match the table.
    let lift = fn_ * phi.cos() + ft * phi.sin();
    let drag = fn_ * phi.sin() - ft * phi.cos();
    assert!((lift / q - cl).abs() < 1e-12 && (drag / q - cd).abs() < 1e-12);
}

#[test]
fn loads_held_between_aero_steps() {
    let els = elements(4, 1.0, 11.0, (1.0, 0.5), (10.0, 0.0));
    let p = params(els.clone(), equil(), IndModel::Swirl, StallMod::Steady);
    let rr = rotor(3, 1.0, 11.0, 60.0, 2.0);
    let mut ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(8.0, 30.0, 22.0)), &rr.config()).unwrap();
    let mut m = rr.new_markers(4);
    assert!(ad.reads_markers(0.0), "the first call always calculates");
    rr.fill_markers(0.0, &els, &mut m);
    ad.calculate_loads(0.0, &m).unwrap();
    rr.fill_markers(0.3, &els, &mut m);
    assert!(ad.reads_markers(0.01));
    let l1 = ad.calculate_loads(0.01, &m).unwrap().clone();
    rr.fill_markers(0.35, &els, &mut m);
    // The glue skips filling the markers when AeroDyn will not read them.
    assert!(!ad.reads_markers(0.015) && !ad.is_new_step(0.015));
    let l2 = ad.calculate_loads(0.015, &m).unwrap().clone();
    assert_eq!(l1, l2, "held within DTAero");
    assert!(ad.reads_markers(0.02));
    assert_eq!(ad.time(), 0.01);
    let l3 = ad.calculate_loads(0.02, &m).unwrap().clone();
    assert_ne!(l1, l3);
    assert_eq!(ad.time(), 0.02);
}

/// Runs a rotor in steady wind and returns (thrust, torque, mean axial induction).
fn run_steady(inflow: InfModel, tip: TipLoss, secs: f64) -> (f64, f64, f64) {
    let els = elements(10, 1.5, 20.0, (1.6, 0.6), (14.0, 0.0));
    let mut p = params(els.clone(), inflow, IndModel::Wake, StallMod::Steady);
    p.tip_loss = tip;
    p.hub_loss = HubLoss::None;
    p.dt_aero = 0.01;
    let rr = rotor(3, 1.5, 20.0, 40.0, 0.0);
    let mut ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(10.0, 30.0, 40.0)), &rr.config()).unwrap();
    let mut m = rr.new_markers(els.len());
    let n = (secs / 0.01).round() as usize;
    let (mut q, mut t) = (0.0, 0.0);
    for i in 0..=n {
        let time = i as f64 * 0.01;
        rr.fill_markers(rr.rot_speed * time, &els, &mut m);
        let loads = ad.calculate_loads(time, &m).unwrap().clone();
        let (qq, tt) = rr.torque_thrust(&loads, &m, &els);
        q = qq;
        t = tt;
    }
    let mean_a = (0..3).flat_map(|b| (0..els.len()).map(move |j| (b, j))).map(|(b, j)| ad.induction(b, j).0).sum::<f64>()
        / (3 * els.len()) as f64;
    (t, q, mean_a)
}

#[test]
fn gdw_steady_state_approaches_equil() {
    let (t_eq, q_eq, a_eq) = run_steady(InfModel::Equil, TipLoss::Prandtl, 0.5);
    let (t_dy, q_dy, a_dy) = run_steady(InfModel::Dynin, TipLoss::None, 8.0);
    assert!(a_eq > 0.05 && a_eq < 0.5, "EQUIL induction {a_eq}");
    assert!((a_dy - a_eq).abs() < 0.2 * a_eq, "mean induction GDW {a_dy} vs EQUIL {a_eq}");
    assert!((t_dy - t_eq).abs() < 0.1 * t_eq, "thrust GDW {t_dy} vs EQUIL {t_eq}");
    assert!((q_dy - q_eq).abs() < 0.2 * q_eq.abs(), "torque GDW {q_dy} vs EQUIL {q_eq}");
}

#[test]
fn gdw_off_for_low_mean_wind() {
    let els = elements(4, 1.5, 20.0, (1.6, 0.6), (14.0, 0.0));
    let p = params(els, InfModel::Dynin, IndModel::Wake, StallMod::Steady);
    let rr = rotor(3, 1.5, 20.0, 40.0, 0.0);
    let ff = |mean: f64| {
        Wind::FullField(FullField {
            ny: 2,
            nz: 2,
            ncomp: 1,
            nt: 2,
            dt: 1.0,
            dy: 50.0,
            dz: 50.0,
            y_half_width: 25.0,
            z_half_height: 25.0,
            grid_base: 5.0,
            ref_ht: 30.0,
            mean_ws: mean,
            data: vec![mean; 24],
            n_tower: 0,
            tower: vec![],
        })
    };
    let ad = AeroDyn::new(p.clone(), ff(7.9), &rr.config()).unwrap();
    assert!(!ad.dynamic_inflow_active());
    let ad = AeroDyn::new(p.clone(), ff(8.1), &rr.config()).unwrap();
    assert!(ad.dynamic_inflow_active());
    let mut p9 = p;
    p9.curvefast = true;
    let ad = AeroDyn::new(p9, ff(8.1), &rr.config()).unwrap();
    assert!(!ad.dynamic_inflow_active());
}

#[test]
fn beddoes_quasi_steady_returns_static_table() {
    let els = elements(1, 2.0, 12.0, (1.0, 1.0), (0.0, 0.0));
    let mut p = params(els.clone(), equil(), IndModel::None, StallMod::Beddoes);
    p.dt_aero = 0.01;
    let mut rr = rotor(1, 2.0, 12.0, 30.0, 0.0);
    let mut ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(6.0, 30.0, 24.0)), &rr.config()).unwrap();
    let mut m = rr.new_markers(1);
    let mut worst: f64 = 0.0;
    for i in 0..=3000 {
        let time = i as f64 * 0.01;
        // Pitch slowly (period 40 s) so that alpha sweeps about 2..12 deg.
        rr.pitch[0] = (4.0 * (2.0 * PI * time / 40.0).sin()).to_radians() + (8.0f64).to_radians();
        rr.fill_markers(PI / 2.0, &els, &mut m);
        ad.calculate_loads(time, &m).unwrap();
        if time > 5.0 {
            let o = ad.printed_elements()[0];
            let (cl, cd, _) = clcd(&ad.params.airfoils[0], 0, o.alpha_deg.to_radians(), &mut 0.0).unwrap();
            // Lift relative to its level (0.5 floor); drag within 0.001 (ten times less weight).
            let e = ((o.cl - cl).abs() / cl.abs().max(0.5)).max((o.cd - cd).abs() * 10.0);
            if e > worst && std::env::var("BED_DEBUG").is_ok() {
                eprintln!("t={time} a={} cl={} {} cd={} {}", o.alpha_deg, o.cl, cl, o.cd, cd);
            }
            worst = worst.max(e);
        }
    }
    assert!(worst < 0.01, "Beddoes departs from the static table by {worst}");
}

#[test]
fn element_outside_wind_grid_is_an_error() {
    let els = elements(4, 1.5, 20.0, (1.6, 0.6), (14.0, 0.0));
    let p = params(els.clone(), equil(), IndModel::Wake, StallMod::Steady);
    let rr = rotor(3, 1.5, 20.0, 40.0, 0.0);
    let wind = Wind::FullField(FullField {
        ny: 2,
        nz: 2,
        ncomp: 3,
        nt: 10,
        dt: 1.0,
        dy: 10.0,
        dz: 10.0,
        y_half_width: 5.0,
        z_half_height: 5.0,
        grid_base: 25.0,
        ref_ht: 30.0,
        mean_ws: 10.0,
        data: vec![10.0; 2 * 2 * 3 * 10],
        n_tower: 0,
        tower: vec![],
    });
    let mut ad = AeroDyn::new(p, wind, &rr.config()).unwrap();
    let mut m = rr.new_markers(4);
    rr.fill_markers(0.0, &els, &mut m);
    let e = ad.calculate_loads(0.0, &m).unwrap_err().to_string();
    assert!(e.contains("boundaries violated") && e.contains("blade 1 element"), "{e}");
}

#[test]
fn bad_input_is_reported() {
    let els = elements(4, 1.5, 20.0, (1.6, 0.6), (14.0, 0.0));
    let rr = rotor(3, 1.5, 20.0, 40.0, 0.0);
    let w = || Wind::HubHeight(HubHeight::steady(8.0, 30.0, 40.0));
    let mut p = params(els.clone(), equil(), IndModel::Wake, StallMod::Steady);
    p.elements[2].chord = -0.1;
    let e = AeroDyn::new(p, w(), &rr.config()).unwrap_err().to_string();
    assert!(e.contains("element 3") && e.contains("chord"), "{e}");
    let mut p = params(els.clone(), equil(), IndModel::Wake, StallMod::Steady);
    p.elements[1].foil = 3;
    let e = AeroDyn::new(p, w(), &rr.config()).unwrap_err().to_string();
    assert!(e.contains("between 1 and 1") && e.contains("found 4"), "{e}");
    let mut p = params(els.clone(), equil(), IndModel::Wake, StallMod::Steady);
    let f = &mut p.airfoils[0];
    f.alpha.truncate(300);
    f.cl[0].truncate(300);
    f.cd[0].truncate(300);
    f.cm[0].truncate(300);
    let e = AeroDyn::new(p, w(), &rr.config()).unwrap_err().to_string();
    assert!(e.contains("-180 to 180"), "{e}");
    let mut p = params(els.clone(), equil(), IndModel::Wake, StallMod::Steady);
    p.elements[0].dr *= 1.5;
    let e = AeroDyn::new(p, w(), &rr.config()).unwrap_err().to_string();
    assert!(e.contains("DR"), "{e}");
}

#[test]
fn tip_loss_constants_match_aerodyn() {
    let els = elements(4, 1.5, 20.0, (1.6, 0.6), (14.0, 0.0));
    let p = params(els.clone(), equil(), IndModel::Wake, StallMod::Steady);
    let rr = rotor(3, 1.5, 20.0, 40.0, 0.0);
    let ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(8.0, 30.0, 40.0)), &rr.config()).unwrap();
    for (j, e) in els.iter().enumerate() {
        assert!((ad.tip_loss_constants()[j] - 1.5 * (20.0 - e.relm) / e.relm).abs() < 1e-12);
        assert!((ad.hub_loss_constants()[j] - 1.5 * (e.relm - 1.5) / 1.5).abs() < 1e-12);
    }
    assert!((ad.rotor_radius() - 20.0).abs() < 1e-12 && (ad.hub_radius() - 1.5).abs() < 1e-12);
}

#[test]
fn wind_element_file_layout() {
    let mut els = elements(3, 1.0, 11.0, (1.0, 1.0), (0.0, 0.0));
    els[1].print_wind = true;
    els[1].print = false;
    let p = params(els.clone(), equil(), IndModel::Wake, StallMod::Steady);
    let rr = rotor(2, 1.0, 11.0, 60.0, 0.0);
    let mut ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(8.0, 30.0, 22.0)), &rr.config()).unwrap();
    assert!(ad.writes_elm() && ad.writes_elm_wind());
    let mut m = rr.new_markers(3);
    rr.fill_markers(0.0, &els, &mut m);
    ad.calculate_loads(0.0, &m).unwrap();
    let mut out = Vec::new();
    ad.write_elm_wind_header(&mut out, "X", "d", "t", "\n").unwrap();
    ad.write_elm_wind_row(&mut out, "\n").unwrap();
    let s = String::from_utf8(out).unwrap();
    let l: Vec<&str> = s.lines().collect();
    assert_eq!(l[1], "Time\tVX02-B1\tVY02-B1\tVZ02-B1\tVX02-B2\tVY02-B2\tVZ02-B2");
    assert_eq!(l[2].matches("(m/sec)").count(), 6);
    assert_eq!(l[3], "     0.000\t 8.00000E+00\t 0.00000E+00\t 0.00000E+00\t 8.00000E+00\t 0.00000E+00\t 0.00000E+00");
}

#[test]
fn newtower_potential_flow_upwind_deficit() {
    use super::tower::Tower;
    let table = TowerDragTable {
        file: "twr.dat".into(),
        height_fraction: vec![0.0, 1.0],
        width: vec![2.0, 2.0],
        cd_column: vec![1, 1],
        reynolds: vec![0.1],
        cd: vec![vec![0.0]],
        wake_constant: 0.0,
    };
    let t = Tower::new(&TowerModel::Influence { potential: true, shadow: false, table: Some(table) });
    let mut warned = false;
    // Two tower radii upwind, below the hub: potential flow about a cylinder gives 1 - 1/4.
    let mut v = [10.0, 0.0, 0.0];
    t.disturb(&mut v, &[-2.0, 0.0, 20.0], 30.0, 1.5e-5, &mut warned);
    assert!((v[0] - 7.5).abs() < 1e-12 && v[1].abs() < 1e-12, "{v:?}");
    // Beside the tower the flow speeds up: 1 + 1/4.
    let mut v = [10.0, 0.0, 0.0];
    t.disturb(&mut v, &[0.0, 2.0, 20.0], 30.0, 1.5e-5, &mut warned);
    assert!((v[0] - 12.5).abs() < 1e-12, "{v:?}");
}

#[test]
fn renum_interpolates_tables_by_element_reynolds_number() {
    let els = elements(1, 1.0, 11.0, (1.0, 1.0), (0.0, 0.0));
    let mut p = params(els.clone(), equil(), IndModel::None, StallMod::Steady);
    p.multi_tab = MultiTab::ReNum;
    let f = &mut p.airfoils[0];
    f.table_id = vec![0.1, 10.0];
    let cl2: Vec<f64> = f.cl[0].iter().map(|c| 2.0 * c).collect();
    f.cl.push(cl2);
    f.cd.push(f.cd[0].clone());
    f.cm.push(f.cm[0].clone());
    let rr = rotor(1, 1.0, 11.0, 60.0, 0.0);
    let mut ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(8.0, 30.0, 22.0)), &rr.config()).unwrap();
    let mut m = rr.new_markers(1);
    rr.fill_markers(PI / 2.0, &els, &mut m);
    ad.calculate_loads(0.0, &m).unwrap();
    let o = ad.printed_elements()[0];
    let re = ad.w2(0, 0).sqrt() * 1.0 / 1.464e-5 * 1e-6;
    assert!((o.reynolds - re).abs() < 1e-12);
    let (cl1, _, _) = clcd(&plate(2.0 * PI), 0, ad.alpha(0, 0), &mut 0.0).unwrap();
    let w = (re - 0.1) / 9.9;
    assert!((o.cl - cl1 * (1.0 + w)).abs() < 1e-9, "{} vs {}", o.cl, cl1 * (1.0 + w));
}

#[test]
fn gtech_and_drag_variants_change_the_solution() {
    let run = |inflow: InfModel, tip: TipLoss| {
        let els = elements(8, 1.5, 20.0, (1.6, 0.6), (14.0, 0.0));
        let mut p = params(els.clone(), inflow, IndModel::Swirl, StallMod::Steady);
        p.tip_loss = tip;
        let rr = rotor(3, 1.5, 20.0, 40.0, 0.0);
        let mut ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(10.0, 30.0, 40.0)), &rr.config()).unwrap();
        let mut m = rr.new_markers(8);
        let mut out = (0.0, 0.0);
        for i in 0..20 {
            let t = i as f64 * 0.01;
            rr.fill_markers(rr.rot_speed * t, &els, &mut m);
            let l = ad.calculate_loads(t, &m).unwrap();
            out = rr.torque_thrust(l, &m, &els);
        }
        out
    };
    let base = run(equil(), TipLoss::Prandtl);
    let gtech = run(equil(), TipLoss::GTech);
    let db = run(InfModel::EquilDB, TipLoss::Prandtl);
    let none = run(equil(), TipLoss::None);
    assert!(base.0 > 0.0 && base.1 > 0.0);
    // Tip loss raises the induction near the tip and lowers the thrust.
    assert!(none.1 > base.1, "no tip loss {} vs Prandtl {}", none.1, base.1);
    assert!((gtech.1 - base.1).abs() > 1e-3 * base.1);
    assert!((db.0 - base.0).abs() > 1e-4 * base.0.abs());
}

/// One element of a one-bladed rigid rotor at azimuth 90° (hub height), induction off, with its
/// reference axis swept by `sweep` about the rotor-normal axis (aft, toward the root frame's
/// row 1); returns (lift, drag) per unit length, the element's alpha, W2 and Λ, and the printed CD.
fn swept_element_loads(sweep: f64, flags: Vec<bool>) -> (f64, f64, f64, f64, f64, f64) {
    let els = elements(1, 1.0, 11.0, (1.0, 1.0), (0.0, 0.0));
    let p = params(els.clone(), equil(), IndModel::None, StallMod::Steady);
    let rr = rotor(1, 1.0, 11.0, 60.0, 0.0);
    let mut cfg = rr.config();
    cfg.sweep_aero = flags;
    let mut ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(8.0, 30.0, 22.0)), &cfg).unwrap();
    let mut m = rr.new_markers(1);
    rr.fill_markers(PI / 2.0, &els, &mut m);
    let mk = &mut m.blade[0][0];
    let (e1, t) = (mk.axis(1), mk.axis(2));
    let (s, c) = sweep.sin_cos();
    let (e1s, ts) = (c * e1 - s * t, s * e1 + c * t);
    for k in 0..3 {
        mk.orientation[(1, k)] = e1s[k];
        mk.orientation[(2, k)] = ts[k];
    }
    let loads = ad.calculate_loads(0.0, &m).unwrap().clone();
    let l = &loads.blade[0][0];
    // Zero pitch and twist: force[0] is the normal force, -force[1] the tangential one.
    let (fn_, ft) = (l.force[0], -l.force[1]);
    let phi = ad.alpha(0, 0);
    let lift = fn_ * phi.cos() + ft * phi.sin();
    let drag = fn_ * phi.sin() - ft * phi.cos();
    (lift, drag, phi, ad.w2(0, 0), ad.sweep_angle(0, 0), ad.printed_elements()[0].cd)
}

#[test]
fn sweep_correction_divides_drag_by_cos2_and_keeps_lift() {
    let sweep = 15f64.to_radians();
    let (l_off, d_off, a_off, w2_off, s_off, cd_off) = swept_element_loads(sweep, vec![]);
    let (l_on, d_on, a_on, w2_on, s_on, cd_on) = swept_element_loads(sweep, vec![true]);
    // The kinematics do not move: AeroDyn already sees the velocity normal to the swept axis.
    assert_eq!((a_on, w2_on), (a_off, w2_off));
    // The element sits on the pitch axis, so Λ is the turn of its reference axis.
    assert_eq!(s_off, 0.0);
    assert!((s_on - sweep).abs() < 1e-12, "Λ = {s_on}");
    let f = 1.0 / sweep.cos().powi(2);
    assert!((l_on - l_off).abs() < 1e-12 * l_off.abs(), "lift {l_on} vs {l_off}");
    assert!((d_on / d_off - f).abs() < 1e-12, "drag ratio {} vs 1/cos² {f}", d_on / d_off);
    assert!((cd_on / cd_off - f).abs() < 1e-14, "printed CD");
    // The lift is on the normal velocity: the sweep lowers W² by the spanwise part of VT.
    let (_, _, _, w2_straight, _, _) = swept_element_loads(0.0, vec![true]);
    let vt2 = (2.0 * PI * 6.0f64).powi(2);
    assert!((w2_straight - w2_on - vt2 * sweep.sin().powi(2)).abs() < 1e-9 * w2_straight);
}

#[test]
fn sweep_correction_leaves_straight_elements_and_unflagged_blades_alone() {
    let off = swept_element_loads(0.0, vec![]);
    let on = swept_element_loads(0.0, vec![true]);
    // Λ is round-off (the rigid rotor's frame at 90° azimuth), the loads are bit for bit.
    assert!(on.4.abs() < 1e-15, "Λ = {}", on.4);
    assert_eq!((on.0, on.1, on.2, on.3, on.5), (off.0, off.1, off.2, off.3, off.5), "straight element, flag on");
    assert_eq!(swept_element_loads(0.0, vec![false]), off, "flag off given explicitly");
    let sw = 10f64.to_radians();
    let sw_off = swept_element_loads(sw, vec![]);
    assert_eq!(swept_element_loads(sw, vec![false]), sw_off, "swept element, flag off");
}

#[test]
fn sweep_correction_with_induction_and_three_blades() {
    // EQUIL with drag in the induction: the correction reaches AXIND too, the flagged blade's
    // drag grows, the unflagged blades match a plain AeroDyn run exactly.
    let els = elements(6, 1.5, 20.0, (1.6, 0.6), (14.0, 0.0));
    let run = |flags: Vec<bool>| {
        let p = params(els.clone(), InfModel::EquilDB, IndModel::Swirl, StallMod::Steady);
        let rr = rotor(3, 1.5, 20.0, 40.0, 0.0);
        let mut cfg = rr.config();
        cfg.sweep_aero = flags;
        let mut ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(10.0, 30.0, 40.0)), &cfg).unwrap();
        let mut m = rr.new_markers(els.len());
        rr.fill_markers(0.4, &els, &mut m);
        for b in 0..3 {
            // Sweep every element by 12° about its rotor-normal axis.
            for mk in m.blade[b].iter_mut() {
                let (e1, t) = (mk.axis(1), mk.axis(2));
                let (s, c) = 12f64.to_radians().sin_cos();
                let (e1s, ts) = (c * e1 - s * t, s * e1 + c * t);
                for k in 0..3 {
                    mk.orientation[(1, k)] = e1s[k];
                    mk.orientation[(2, k)] = ts[k];
                }
            }
        }
        ad.calculate_loads(0.0, &m).unwrap();
        let loads = ad.calculate_loads(0.01, &m).unwrap().clone();
        let ind: Vec<(f64, f64)> = (0..els.len()).map(|j| ad.induction(0, j)).collect();
        (loads, ind)
    };
    let (plain, ind_plain) = run(vec![]);
    let (flagged, ind_flagged) = run(vec![true, false, false]);
    assert_eq!(flagged.blade[1], plain.blade[1]);
    assert_eq!(flagged.blade[2], plain.blade[2]);
    assert_ne!(ind_flagged, ind_plain, "the induction sees the corrected drag");
    // More drag: less driving tangential force on every element of blade 1.
    for j in 0..els.len() {
        assert!(-flagged.blade[0][j].force[1] < -plain.blade[0][j].force[1], "element {j}");
    }
}

#[test]
fn sweep_correction_refuses_flags_for_missing_blades() {
    let els = elements(1, 1.0, 11.0, (1.0, 1.0), (0.0, 0.0));
    let p = params(els, equil(), IndModel::None, StallMod::Steady);
    let rr = rotor(1, 1.0, 11.0, 60.0, 0.0);
    let mut cfg = rr.config();
    cfg.sweep_aero = vec![true, true];
    let e = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(8.0, 30.0, 22.0)), &cfg).unwrap_err();
    assert!(e.to_string().contains("2 blades"), "{e}");
}

#[test]
fn sweep_past_sixty_degrees_stops_the_run() {
    let els = elements(1, 1.0, 11.0, (1.0, 1.0), (0.0, 0.0));
    let p = params(els.clone(), equil(), IndModel::None, StallMod::Steady);
    let rr = rotor(1, 1.0, 11.0, 60.0, 0.0);
    let mut cfg = rr.config();
    cfg.sweep_aero = vec![true];
    let mut ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(8.0, 30.0, 22.0)), &cfg).unwrap();
    let mut m = rr.new_markers(1);
    rr.fill_markers(PI / 2.0, &els, &mut m);
    let mk = &mut m.blade[0][0];
    let (e1, t) = (mk.axis(1), mk.axis(2));
    let (s, c) = 65f64.to_radians().sin_cos();
    let (e1s, ts) = (c * e1 - s * t, s * e1 + c * t);
    for k in 0..3 {
        mk.orientation[(1, k)] = e1s[k];
        mk.orientation[(2, k)] = ts[k];
    }
    let e = ad.calculate_loads(0.0, &m).unwrap_err().to_string();
    assert!(e.contains("sweep") && e.contains("element 1"), "{e}");
}

/// BEDDOES on an airfoil of zero lift slope (the 5 MW deck's root cylinders) leaves CM as the
/// element before it set it (FAST's static locals): CL = 0, CD = CDO, and the pitching moment of
/// the element computed last, blade by blade and element by element, across time steps.
#[test]
fn beddoes_zero_lift_slope_keeps_the_previous_elements_cm() {
    let mut els = elements(2, 2.0, 12.0, (1.0, 1.0), (0.0, 0.0));
    els[0].foil = 1;
    let mut p = params(els.clone(), equil(), IndModel::None, StallMod::Beddoes);
    p.airfoils.push(plate(0.0));
    p.foil_names.push("cylinder.dat".into());
    p.dt_aero = 0.01;
    let mut rr = rotor(2, 2.0, 12.0, 30.0, 0.0);
    let mut ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(6.0, 30.0, 24.0)), &rr.config()).unwrap();
    let mut m = rr.new_markers(2);
    let cm_of = |ad: &AeroDyn, l: &super::AeroLoads, ib: usize, j: usize| l.blade[ib][j].moment[2] / (0.5 * 1.225 * ad.w2(ib, j) * 1.0);
    let mut last_tip_cm = f64::NAN;
    for i in 0..50 {
        let time = i as f64 * 0.01;
        rr.pitch = vec![(8.0 + 3.0 * (time * 5.0).sin()).to_radians(); 2];
        rr.fill_markers(0.3 + time, &els, &mut m);
        let l = ad.calculate_loads(time, &m).unwrap().clone();
        let cm: Vec<[f64; 2]> = (0..2).map(|ib| [cm_of(&ad, &l, ib, 0), cm_of(&ad, &l, ib, 1)]).collect();
        assert!(cm[0][1] != 0.0 && cm[1][1] != 0.0);
        if i >= 1 {
            // the first call is BEDINIT's static look-up; from the second on BEDDOES runs
            assert!((cm[1][0] - cm[0][1]).abs() < 1e-12, "step {i}: {cm:?}");
            if i >= 2 {
                assert!((cm[0][0] - last_tip_cm).abs() < 1e-12, "step {i}: {cm:?} {last_tip_cm}");
            }
        }
        last_tip_cm = cm[1][1];
    }
}

/// The `calculate_loads(p, d, x, u, other, ws, y)` form: on copies of the module's states it
/// gives the module's loads and states; the workspace's content does not matter; equal
/// arguments give equal outputs; LinearizeFlag recomputes at the time of the last step.
#[test]
fn calculate_loads_is_a_function_of_its_arguments() {
    use super::aerodyn::{calculate_loads, AeroInputs, AeroWorkspace};
    let els = elements(4, 1.0, 11.0, (1.0, 0.5), (10.0, 0.0));
    let mut p = params(els.clone(), equil(), IndModel::Swirl, StallMod::Beddoes);
    p.dt_aero = 0.01;
    let rr = rotor(3, 1.0, 11.0, 60.0, 2.0);
    let mut ad = AeroDyn::new(p, Wind::HubHeight(HubHeight::steady(8.0, 30.0, 22.0)), &rr.config()).unwrap();
    let mut m = rr.new_markers(4);
    for i in 0..20 {
        let t = i as f64 * 0.01;
        rr.fill_markers(2.0 * PI * t, &els, &mut m);
        ad.calculate_loads(t, &m).unwrap();
    }
    let t = 0.2;
    rr.fill_markers(2.0 * PI * t, &els, &mut m);
    let n = 3 * 4;
    let set_multab = vec![None; n];
    let (x0, other0, y0) = (ad.states.clone(), ad.other.clone(), ad.outputs.clone());
    let run = |x: &mut super::AeroStates, u: &AeroInputs, hint: usize| {
        let (mut other, mut y) = (other0.clone(), y0.clone());
        let mut ws = AeroWorkspace { alpha_hints: vec![hint; n] };
        calculate_loads(&ad.params, ad.derived(), x, u, &mut other, &mut ws, &mut y).unwrap();
        y
    };
    let u = AeroInputs { time: t, markers: &m, wind: ad.wind(), set_multab: &set_multab, linearize: false };
    let (mut x1, mut x2) = (x0.clone(), x0.clone());
    let y1 = run(&mut x1, &u, 0);
    let y2 = run(&mut x2, &u, 7);
    assert_eq!((&x1, &y1), (&x2, &y2), "the workspace is no state");
    assert_ne!(y1.loads, y0.loads, "a new step");
    // Same time again: held, unless linearizing.
    rr.fill_markers(2.0 * PI * t + 0.1, &els, &mut m);
    let u = AeroInputs { time: t, markers: &m, wind: ad.wind(), set_multab: &set_multab, linearize: false };
    let mut x3 = x1.clone();
    assert_eq!(run(&mut x3, &u, 0).loads, y0.loads, "held within DTAero (y as given)");
    assert_eq!(x3, x1);
    let u = AeroInputs { linearize: true, ..u };
    let (mut x4, mut x5) = (x1.clone(), x1.clone());
    let (y4, y5) = (run(&mut x4, &u, 0), run(&mut x5, &u, 3));
    assert_eq!((&x4, &y4), (&x5, &y5), "equal arguments, equal outputs");
    assert_ne!(y4.loads, y1.loads, "linearizing recomputes at the same time");
    // The module's own call is the same function.
    rr.fill_markers(2.0 * PI * t, &els, &mut m);
    let l = ad.calculate_loads(t, &m).unwrap().clone();
    assert_eq!((l, &ad.states), (y1.loads.clone(), &x1));
    assert_eq!(ad.outputs, y1);
}
