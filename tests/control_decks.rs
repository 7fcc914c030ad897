//! The CertTest decks' control settings, and the two CertTest user controllers against
//! independent computations.
#![allow(non_snake_case)]

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use curvefast::control::params::D2R;
use curvefast::control::*;
use curvefast::input::deck::Deck;
use curvefast::input::fst::PrimaryFile;
use curvefast::model::Turbine;

fn certtest() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest")
}

/// CertTest deck `n`'s primary file and validated turbine.
fn deck(n: usize) -> (PrimaryFile, Turbine) {
    let d = Deck::load(&certtest().join(format!("Test{n:02}.fst"))).unwrap_or_else(|e| panic!("Test{n:02}: {e}"));
    let t = Turbine::from_deck(&d).unwrap_or_else(|e| panic!("Test{n:02}: {e}"));
    (d.primary, t)
}

#[test]
fn every_certtest_deck_builds_its_controllers() {
    for n in 1..=17 {
        let (pf, t) = deck(n);
        let s = ServoDyn::from_turbine(&t, &pf).unwrap_or_else(|e| panic!("Test{n:02}: {e}"));
        // The same through the whole-deck loader.
        let d = curvefast::input::deck::Deck::load(&certtest().join(format!("Test{n:02}.fst")))
            .unwrap_or_else(|e| panic!("Test{n:02}: {e}"));
        let s2 = ServoDyn::from_loaded_deck(&d).unwrap();
        assert_eq!(s.p, s2.p);
        // The validated turbine passes the deck's values through unchanged.
        assert_eq!((s.p.gen.GBRatio, s.p.yaw.YawNeut, s.p.brake.THSSBrDp, s.p.DT), (pf.GBRatio, pf.YawNeut, pf.THSSBrDp, pf.DT), "Test{n:02}");
        assert_eq!(s.p.pitch.BlPitchInit, pf.BlPitch[..pf.NumBl].to_vec(), "Test{n:02}");
        if let Some(vs) = &s.p.gen.vs {
            assert_eq!((vs.VS_RtGnSp, vs.VS_RtTq, vs.VS_SlPc), (pf.VS_RtGnSp, pf.VS_RtTq, pf.VS_SlPc), "Test{n:02}");
        }
        assert_eq!(s.user.pitch_cntrl.is_some(), pf.PCMode == 1, "Test{n:02}");
        assert_eq!(s.user.user_vs_cont.is_some(), pf.VSContrl == 2, "Test{n:02}");
        if n >= 15 {
            assert_eq!(s.p.tfrl.Mod, 1);
            assert!((s.p.tfrl.USSP - 85.0 * D2R).abs() < 1e-12);
            assert_eq!(s.p.tfin.TFinMod, 1);
        }
        if n == 1 {
            assert_eq!(s.p.teeter.TeetMod, 1);
            assert!((s.p.teeter.TeetHStP - PI).abs() < 1e-12);
        }
    }
}

#[test]
fn missing_controller_file_names_the_deck_line() {
    let dir = std::env::temp_dir().join(format!("cf_control_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let src = certtest().join("Test13.fst");
    let dst = dir.join("Test13.fst");
    std::fs::copy(&src, &dst).unwrap();
    let pf = PrimaryFile::read(&dst).unwrap();
    let (_, t) = deck(13);
    let e = ServoDyn::from_turbine(&t, &pf).unwrap_err().to_string();
    assert!(e.contains("Test13.fst:15: PCMode names file \"pitch.ipt\""), "{e}");
    std::fs::remove_dir_all(&dir).ok();
}

/// RK4 on x' = a x + b u with u held over h, as an exact recurrence: x+ = R x + (R-1)/a b u,
/// R the RK4 stability polynomial of z = a h (a = 0: x+ = x + b u h).
fn rk4_linear(a: f64, b: f64, x: f64, u: f64, h: f64) -> f64 {
    if a == 0.0 {
        return x + b * u * h;
    }
    let z = a * h;
    let r = 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
    r * x + (r - 1.0) / a * b * u
}

/// Runs Test13's controller (from its Pitch.ipt) at constant rotor speed and compares the
/// pitch commands with an independent evaluation of the same PID: TF1 = 2.22/s, TF2 =
/// (5.14 + 0.08 s)/(1 + 0.02 s) = 4 + 57/(s + 50), gains scheduled on pitch, ramped in over
/// 5 s, anti-windup gain 0.3, limits 2.6°..90°, TF3 and TF4 off; initial states as the
/// controller's TFINIT sets them.
fn ach_step_response(rpm: f64) -> (Vec<f64>, Vec<f64>) {
    let (pf, t) = deck(13);
    let mut p = ServoParams::from_turbine(&t, &pf).unwrap();
    // A binary time step makes the control instants exact: every 4 steps (0.03125 s >= 0.025 s).
    let dt = 1.0 / 128.0;
    p.DT = dt;
    let mut s = ServoDyn::for_deck(p, &ControllerFiles::from_primary(&pf)).unwrap();
    let mut pitch = pf.BlPitch.clone();
    let (mut got, mut want) = (Vec::new(), Vec::new());

    let (h, tpcon) = (0.025, 5.0);
    let (mut x1, mut x2, mut awind) = (0.0, 0.0, 0.0);
    let mut ind_pitch = pf.BlPitch[0];
    let mut first = true;
    for n in 1..=(12.0 / dt) as usize {
        let t = n as f64 * dt;
        // Two RtHS evaluations per step with the same ZTime (predictor and corrector).
        for _ in 0..2 {
            let o = s
                .control(&ControlInput {
                    ZTime: t,
                    YawDOF: false,
                    QT_Yaw: 0.0,
                    QDT_Yaw: 0.0,
                    QT_PtfmYaw: 0.0,
                    HHWndVec: None,
                    BlPitch: &pitch,
                    QDT_GeAz: rpm * PI / 30.0,
                    TwrAccel: 0.0,
                })
                .unwrap();
            pitch = o.BlPitch;
        }
        if t < tpcon {
            assert_eq!(pitch, pf.BlPitch);
            continue;
        }
        let k = ((t - tpcon) / dt).round() as usize;
        if k % 4 != 0 {
            continue;
        }
        // Independent evaluation at this control instant.
        let xs = ind_pitch.clamp(0.0454, 0.5);
        let mut gs = 0.213 * xs.powf(-0.5);
        let dtstrt = t - tpcon + 0.01;
        if dtstrt < 5.0 {
            gs *= dtstrt / 5.0;
        }
        let u1 = gs * -1.0 * (20.463 - rpm);
        let u2 = gs * 0.3 * awind;
        if first {
            x1 = -2.22 * (u1 - u2) / 0.001;
            x2 = -57.0 * u1 / 50.0;
            first = false;
        }
        x1 = rk4_linear(0.0, 2.22, x1, u1 - u2, h);
        x2 = rk4_linear(-50.0, 57.0, x2, u1, h);
        let phi1 = x1 + x2 + 4.0 * u1;
        let phi2 = phi1.clamp(2.6, 90.0);
        awind = phi1 - phi2;
        ind_pitch = phi2 * D2R;
        got.push(pitch[0]);
        want.push(ind_pitch);
        assert!(pitch.iter().all(|&b| b == pitch[0]), "collective");
    }
    (got, want)
}

#[test]
fn ach_pitch_controller_step_responses() {
    for rpm in [22.0, 20.8, 15.0] {
        let (got, want) = ach_step_response(rpm);
        assert_eq!(got.len(), 7 * 32 + 1, "control instants between 5 s and 12 s");
        for (i, (g, w)) in got.iter().zip(&want).enumerate() {
            assert!((g - w).abs() < 1e-9, "rpm {rpm}, instant {i}: {g} vs {w}");
        }
        let last = *got.last().unwrap();
        if rpm > 20.463 {
            // The integrator starts from -TF1 gain x input / 0.001 (TFINIT), not from the
            // initial pitch, so the pitch first drops to the limit, then feathers.
            assert!((got[0] - 2.6 * D2R).abs() < 1e-12);
            assert!(last > got[180] && got[180] > got[150], "over-speed pitches to feather: {}", last / D2R);
        } else {
            // Under-speed winds down to the minimum pitch and stays there (anti-windup).
            assert!((last - 2.6 * D2R).abs() < 1e-12, "{}", last / D2R);
        }
    }
}

#[test]
fn ach_control_interval_in_single_precision() {
    // With DT = 0.005 and a 0.025 s interval the check is decided by rounding, as in FAST's
    // single-precision build: the controller acts every 5 or 6 steps, never sooner.
    let (pf, t) = deck(13);
    let mut s = ServoDyn::from_turbine(&t, &pf).unwrap();
    let mut pitch = pf.BlPitch.clone();
    let mut acted = Vec::new();
    let mut last = 0.0f32;
    for n in 1..=3000usize {
        let t = n as f64 * 0.005;
        let o = s
            .control(&ControlInput {
                ZTime: t,
                YawDOF: false,
                QT_Yaw: 0.0,
                QDT_Yaw: 0.0,
                QT_PtfmYaw: 0.0,
                HHWndVec: None,
                BlPitch: &pitch,
                QDT_GeAz: 20.5 * PI / 30.0,
                TwrAccel: 0.0,
            })
            .unwrap();
        pitch = o.BlPitch;
        let ach = s.user.pitch_cntrl.as_ref().unwrap().as_any().unwrap();
        let old = ach.downcast_ref::<curvefast::control::pitch_ach::AchPitchCntrl>().unwrap().state.OLDTIME;
        if old != last {
            acted.push(n);
            last = old;
        }
    }
    assert!(acted.len() > 300, "{}", acted.len());
    assert_eq!(acted[0], 1001, "the first call after TPCOn only initialises");
    for w in acted.windows(2) {
        let d = w[1] - w[0];
        assert!(d == 5 || d == 6, "interval of {d} steps at step {}", w[0]);
    }
}

#[test]
fn kp_torque_controller_table_and_lag() {
    let (pf, t) = deck(15);
    let mut s = ServoDyn::from_turbine(&t, &pf).unwrap();
    let dt = pf.DT;
    assert_eq!(pf.GBRatio, 1.0);
    // Spd_Trq.dat: 10-rpm rows from 0 to 500, then 504.75 and 1000.
    let tq = [
        0.00, 0.00, 0.00, 0.00, 0.00, 4.17, 18.13, 32.08, 46.01, 59.88, 73.69, 87.41, 101.03, 114.51, 127.86, 141.03,
        154.02, 166.81,
    ];
    let table = |r: f64| {
        let i = (r / 10.0).floor() as usize;
        tq[i] + (tq[i + 1] - tq[i]) * (r - 10.0 * i as f64) / 10.0
    };
    let rpm = 155.0;
    let w = rpm * PI / 30.0;
    let c1 = (-dt / 0.05f64).exp();
    let (mut frpm, mut trq, mut ftrq, mut oltrq, mut tlst, mut ttrq) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    for n in 0..=3000usize {
        let t = n as f64 * dt;
        let mut o = None;
        for _ in 0..2 {
            o = Some(s.drvtr_trq(t, w).unwrap());
        }
        let o = o.unwrap();
        // Independent: look-up every 5 steps, lag one step behind.
        if t - tlst >= 5.0 * dt - 0.5 * dt {
            tlst = t;
            frpm = 0.7 * frpm + 0.3 * rpm;
            trq = table(frpm);
        }
        if t > ttrq {
            ftrq = c1 * ftrq + (1.0 - c1) * oltrq;
            oltrq = trq;
            ttrq = t + 0.5 * dt;
        }
        assert!((o.GenTrq - ftrq).abs() < 1e-9, "t = {t}: {} vs {ftrq}", o.GenTrq);
        assert!((o.ElecPwr - ftrq * w * 0.83).abs() < 1e-6);
    }
    assert!((ftrq - (141.03 + 154.02) / 2.0).abs() < 1e-6, "settles on the table: {ftrq}");
}

#[test]
fn kp_table_end_points_and_clamping() {
    let (pf, t) = deck(15);
    // Steady torque after 3 s at a constant speed: the table value at that speed.
    for (rpm, want) in [(40.0, 0.0), (502.375, 9.2), (504.75, 0.0), (2000.0, 0.0), (195.0, (191.69 + 207.0) / 2.0)] {
        let mut s = ServoDyn::from_turbine(&t, &pf).unwrap();
        let w = rpm * PI / 30.0;
        let mut o = None;
        for n in 0..=3000usize {
            o = Some(s.drvtr_trq(n as f64 * pf.DT, w).unwrap());
        }
        let g = o.unwrap().GenTrq;
        assert!((g - want).abs() < 1e-6, "{rpm} rpm: {g} vs {want}");
    }
}

#[test]
fn pitch_failure_of_test11_overrides_one_blade() {
    // Test11: the ACH controller runs from 5 s; blade 1 is driven to 45° between 13 and 15 s
    // and stays there while blades 2 and 3 follow the controller.
    let (pf, t) = deck(11);
    let mut s = ServoDyn::from_turbine(&t, &pf).unwrap();
    let mut pitch = pf.BlPitch.clone();
    let mut at_13 = None;
    for n in 1..=(18.0 / pf.DT) as usize {
        let t = n as f64 * pf.DT;
        let o = s
            .control(&ControlInput {
                ZTime: t,
                YawDOF: false,
                QT_Yaw: 0.0,
                QDT_Yaw: 0.0,
                QT_PtfmYaw: 0.0,
                HHWndVec: None,
                BlPitch: &pitch,
                QDT_GeAz: 21.5 * PI / 30.0,
                TwrAccel: 0.0,
            })
            .unwrap();
        pitch = o.BlPitch;
        if n == 2600 {
            at_13 = Some(pitch[0]);
            assert_eq!(pitch[0], pitch[1]);
        }
        if n == 2800 {
            // Halfway through the ramp, from the pitch at 13 s to 45°.
            let p13 = at_13.unwrap();
            assert!((pitch[0] - (p13 + 0.5 * (45.0 * D2R - p13))).abs() < 1e-12);
        }
        if t >= 15.0 {
            assert_eq!(pitch[0], 45.0 * D2R);
            assert!(pitch[1] < 40.0 * D2R && pitch[1] == pitch[2]);
        }
    }
}

#[test]
fn ach_with_tpcon_zero_starts_from_the_initial_pitch() {
    // FAST v7 leaves the command unset on the controller's first call (memory garbage with
    // TPCOn = 0); here it stays at the initial BlPitch.
    let (pf, t) = deck(13);
    let mut p = ServoParams::from_turbine(&t, &pf).unwrap();
    p.pitch.TPCOn = 0.0;
    let mut s = ServoDyn::for_deck(p, &ControllerFiles::from_primary(&pf)).unwrap();
    let pitch = pf.BlPitch.clone();
    let mut first_change = None;
    for n in 1..=10usize {
        let inp = ControlInput {
            ZTime: n as f64 * pf.DT,
            YawDOF: false,
            QT_Yaw: 0.0,
            QDT_Yaw: 0.0,
            QT_PtfmYaw: 0.0,
            HHWndVec: None,
            BlPitch: &pitch,
            QDT_GeAz: 20.463 * PI / 30.0,
            TwrAccel: 0.0,
        };
        for _ in 0..2 {
            let o = s.control(&inp).unwrap();
            if o.BlPitch != pf.BlPitch && first_change.is_none() {
                first_change = Some(n);
            }
        }
    }
    // The controller's clock starts at 0, so its first action waits one control interval.
    let n = first_change.expect("the controller acts");
    assert!(n == 5 || n == 6, "{n}");
}

#[test]
fn certtest_controller_files_read() {
    use curvefast::input::pitch_ipt::PitchIpt;
    use curvefast::input::spd_trq::SpdTrq;
    let p = PitchIpt::read(&certtest().join("Pitch.ipt")).unwrap();
    assert_eq!(p.DESCRIP.trim(), "Speed controller for ADAMS WindPACT 15A1001 model April, 2002.");
    assert_eq!((p.CntrlRgn, p.NCNST), (3, 11));
    assert_eq!(p.CNST, vec![-1.0, 20.463, 0.3, 2.6, 90.0, 0.025, 0.0454, 0.5, 0.213, -0.5, 0.0]);
    assert_eq!(p.TF.iter().map(|t| t.NORDER).collect::<Vec<_>>(), vec![1, 1, 0, 0]);
    assert_eq!(p.TF[0].Num, vec![2.22, 0.0]);
    assert_eq!(p.TF[2].Num, vec![9.64]);
    assert_eq!(p.TF[3].Den, vec![85.696]);
    let t = SpdTrq::read(&certtest().join("Spd_Trq.dat")).unwrap();
    assert_eq!(t.RPMSCH.len(), 53);
    assert_eq!((t.RPMSCH[51], t.TRQSCH[51]), (504.75, 0.0));
    assert_eq!((t.RPMSCH[33], t.TRQSCH[33]), (330.0, 326.2));
    // The controllers open the files in lower case; the case-insensitive fallback finds them.
    let deck = certtest().join("Test13.fst");
    assert!(curvefast::input::paths::resolve(&deck, 15, "PCMode", "pitch.ipt").unwrap().ends_with("Pitch.ipt"));
    assert!(curvefast::input::paths::resolve(&deck, 17, "VSContrl", "spd_trq.dat").unwrap().ends_with("Spd_Trq.dat"));
}
