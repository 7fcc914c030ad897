//! The models against FAST v7's own CertTest outputs, where an output row holds both a
//! model's inputs and its result: the Thevenin generator (Tests 05, 06: HSS speed → generator
//! torque and power, with the on/off times), the tail-furl spring/damper/stops (Tests 15-17:
//! furl angle and rate → bearing moment), the tail-fin force resolution (Tests 15-17), and the
//! override pitch maneuver with FAST's call time (Test11). Printed values have four
//! significant digits, so each check allows the model's spread over the rounding interval of
//! its inputs plus half a unit of the printed result.
#![allow(non_snake_case)]

use std::collections::HashMap;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use curvefast::control::models::{furl_moment, thevenin_elec_pwr, thevenin_torque};
use curvefast::control::params::{FurlSpring, TheveninGen, D2R};
use curvefast::control::*;
use curvefast::input::fst::PrimaryFile;

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

/// A FAST `.out` file: channel name → column, rows of values.
struct Out {
    col: HashMap<String, usize>,
    rows: Vec<Vec<f64>>,
}

impl Out {
    fn read(test: &str) -> Out {
        let bytes = std::fs::read(root().join(format!("regression/fast-v7.00.01a/{test}.out"))).unwrap();
        let text: String = bytes.iter().map(|&b| b as char).collect();
        let lines: Vec<&str> = text.lines().collect();
        let hdr = lines.iter().position(|l| l.trim_start().starts_with("Time")).unwrap();
        let col = lines[hdr].split('\t').enumerate().map(|(i, n)| (n.trim().to_string(), i)).collect();
        let rows = lines[hdr + 2..]
            .iter()
            .filter(|l| !l.trim().is_empty())
            .map(|l| l.split('\t').map(|v| v.trim().parse::<f64>().unwrap()).collect())
            .collect();
        Out { col, rows }
    }

    fn get(&self, row: &[f64], name: &str) -> f64 {
        row[self.col[name]]
    }
}

/// Half a unit in the last printed digit of an ES10.3 value.
fn half_unit(v: f64) -> f64 {
    if v == 0.0 {
        return 5e-104;
    }
    0.5 * 10f64.powi(v.abs().log10().floor() as i32 - 3)
}

/// min and max of f over the rounding box of its printed inputs (corners and centre).
fn spread(inputs: &[f64], f: &dyn Fn(&[f64]) -> f64) -> (f64, f64) {
    let n = inputs.len();
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for mask in 0..(1usize << n) {
        for centre in [false, true] {
            let x: Vec<f64> = inputs
                .iter()
                .enumerate()
                .map(|(i, &v)| if centre { v } else if mask >> i & 1 == 1 { v + half_unit(v) } else { v - half_unit(v) })
                .collect();
            let y = f(&x);
            lo = lo.min(y);
            hi = hi.max(y);
        }
    }
    (lo, hi)
}

fn within(got: f64, (lo, hi): (f64, f64)) -> bool {
    let h = half_unit(got);
    got >= lo - h - 1e-9 * lo.abs() && got <= hi + h + 1e-9 * hi.abs()
}

#[test]
fn thevenin_generator_against_tests_05_and_06() {
    for test in ["Test05", "Test06"] {
        let pf = PrimaryFile::read(&root().join(format!("legacy_inputs/fast-v7.00.01a-certtest/{test}.fst"))).unwrap();
        assert_eq!(pf.GenModel, 2);
        let g = TheveninGen::from_deck(
            pf.TEC_Freq, pf.TEC_NPol, pf.TEC_SRes, pf.TEC_RRes, pf.TEC_VLL, pf.TEC_SLR, pf.TEC_RLR, pf.TEC_MR,
        );
        let out = Out::read(test);
        let mut on_rows = 0;
        for r in &out.rows {
            let t = out.get(r, "Time");
            let (w, tq, pw) = (out.get(r, "HSShftV"), out.get(r, "GenTq"), out.get(r, "GenPwr"));
            // The row at time t comes from the step whose RtHS calls ran with ZTime = t - DT.
            let call = t - pf.DT;
            let on = call >= pf.TimGenOn - 1e-9 && call < pf.TimGenOf - 1e-9;
            if !on {
                assert_eq!((tq, pw), (0.0, 0.0), "{test} t = {t}: generator should be off");
                continue;
            }
            on_rows += 1;
            let torque = |x: &[f64]| thevenin_torque(&g, x[0] * PI / 30.0) * 0.001;
            assert!(within(tq, spread(&[w], &torque)), "{test} t = {t}: GenTq {tq} vs {:?}", spread(&[w], &torque));
            let power = |x: &[f64]| {
                let ws = x[0] * PI / 30.0;
                thevenin_elec_pwr(&g, ws, thevenin_torque(&g, ws)) * 0.001
            };
            assert!(within(pw, spread(&[w], &power)), "{test} t = {t}: GenPwr {pw} vs {:?}", spread(&[w], &power));
        }
        assert!(on_rows > 50, "{test}: {on_rows}");
    }
}

/// Tail-furl spring/damper/stops of SWRT_Furl.dat, in radians.
fn swrt_tail_furl() -> FurlSpring {
    FurlSpring {
        Mod: 1,
        Spr: 0.0,
        Dmp: 10.0,
        CDmp: 0.0,
        USSP: 85.0 * D2R,
        DSSP: 3.0 * D2R,
        USSpr: 1.0e3,
        DSSpr: 1.7e4,
        USDP: 85.0 * D2R,
        DSDP: 0.0,
        USDmp: 1.0e3,
        DSDmp: 137.0,
    }
}

#[test]
fn tail_furl_moment_against_tests_15_to_17() {
    let f = swrt_tail_furl();
    for test in ["Test15", "Test16", "Test17"] {
        let out = Out::read(test);
        let pos = if out.col.contains_key("TailFurlP") { "TailFurlP" } else { "TailFurl" };
        let mut n = 0;
        for r in &out.rows {
            let (p, v, m) = (out.get(r, pos), out.get(r, "TailFurlV"), out.get(r, "TFrlBrM"));
            // The tail-furl bearing moment balances the hinge's spring/damper moment.
            let model = |x: &[f64]| -furl_moment(&f, x[0] * D2R, x[1] * D2R) * 0.001;
            let s = spread(&[p, v], &model);
            // 0.01 N·m of slack for what else the bearing carries (tiny here).
            let s = (s.0 - 1e-5, s.1 + 1e-5);
            assert!(within(m, s), "{test} t = {}: TFrlBrM {m} vs {s:?}", out.get(r, "Time"));
            n += 1;
        }
        assert!(n > 1000);
    }
}

#[test]
fn tail_fin_force_resolution_against_tests_15_and_16() {
    let area = 1.017;
    for test in ["Test15", "Test16"] {
        let out = Out::read(test);
        for r in &out.rows {
            let x = [
                out.get(r, "TFinAlpha"),
                out.get(r, "TFinCLift"),
                out.get(r, "TFinCDrag"),
                out.get(r, "TFinDnPrs"),
            ];
            let fx = |x: &[f64]| {
                let (s, c) = (x[0] * D2R).sin_cos();
                (x[2] * c - x[1] * s) * x[3] * area * 0.001
            };
            let fy = |x: &[f64]| {
                let (s, c) = (x[0] * D2R).sin_cos();
                (x[2] * s + x[1] * c) * x[3] * area * 0.001
            };
            let t = out.get(r, "Time");
            let (gx, gy) = (out.get(r, "TFinCPFx"), out.get(r, "TFinCPFy"));
            assert!(within(gx, spread(&x, &fx)), "{test} t = {t}: TFinCPFx {gx} vs {:?}", spread(&x, &fx));
            assert!(within(gy, spread(&x, &fy)), "{test} t = {t}: TFinCPFy {gy} vs {:?}", spread(&x, &fy));
        }
    }
}

#[test]
fn pitch_maneuver_of_test11_with_fasts_call_time() {
    // Blade 1 of Test11 ramps to 45° over 13-15 s from the pitch the controller had given it.
    // Each output row at t comes from Control calls with ZTime = t - DT; feeding the pitch of
    // the 13.000 s row as the pitch in use reproduces the printed ramp.
    let pf = PrimaryFile::read(&root().join("legacy_inputs/fast-v7.00.01a-certtest/Test11.fst")).unwrap();
    let out = Out::read("Test11");
    let row13 = out.rows.iter().find(|r| (out.get(r, "Time") - 13.0).abs() < 1e-9).unwrap();
    let p13 = out.get(row13, "BldPitch1") * D2R;
    let d = curvefast::input::deck::Deck::load(&root().join("legacy_inputs/fast-v7.00.01a-certtest/Test11.fst")).unwrap();
    let t = curvefast::model::Turbine::from_deck(&d).unwrap();
    let mut p = ServoParams::from_turbine(&t, &pf).unwrap();
    p.pitch.PCMode = 0;
    p.pitch.BlPitchInit = vec![p13; 3];
    let mut s = ServoDyn::new(p, UserRoutines::default(), PathBuf::from("Test11")).unwrap();
    let mut pitch = vec![p13; 3];
    let mut checked = 0;
    for n in 2601..=3100usize {
        let zt = (n - 1) as f64 * pf.DT;
        let o = s
            .control(&ControlInput {
                ZTime: zt,
                YawDOF: false,
                QT_Yaw: 0.0,
                QDT_Yaw: 0.0,
                QT_PtfmYaw: 0.0,
                HHWndVec: None,
                BlPitch: &pitch,
                QDT_GeAz: 0.0,
                TwrAccel: 0.0,
            })
            .unwrap();
        pitch = o.BlPitch;
        let t = n as f64 * pf.DT;
        if let Some(r) = out.rows.iter().find(|r| (out.get(r, "Time") - t).abs() < 1e-6) {
            let printed = out.get(r, "BldPitch1");
            let mine = pitch[0] / D2R;
            assert!((mine - printed).abs() <= half_unit(printed) + 1e-3 * half_unit(printed), "t = {t}: {mine} vs {printed}");
            checked += 1;
        }
    }
    assert_eq!(checked, 50);
}
