//! Hand-derivable checks of the drivetrain, brake, hinge and tail-fin models.
#![allow(non_snake_case)]

use std::f64::consts::PI;
use std::path::PathBuf;

use curvefast::control::models::*;
use curvefast::control::params::*;
use curvefast::control::*;

const RPM: f64 = PI / 30.0;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

/// A 3-bladed deck with everything off, to be modified per test.
fn base() -> ServoParams {
    let nb = 3;
    ServoParams {
        NumBl: nb,
        DT: 0.005,
        yaw: YawParams {
            YCMode: 0,
            TYCOn: 9999.9,
            NacYaw: 0.0,
            YawSpr: 0.0,
            YawDamp: 0.0,
            YawNeut: 0.0,
            TYawManS: 9999.9,
            TYawManE: 9999.9,
            NacYawF: 0.0,
        },
        pitch: PitchParams {
            PCMode: 0,
            TPCOn: 9999.9,
            BlPitchInit: vec![7.5 * D2R; nb],
            TPitManS: vec![9999.9; nb],
            TPitManE: vec![9999.9; nb],
            BlPitchF: vec![7.5 * D2R; nb],
        },
        gen: GeneratorParams {
            VSContrl: 0,
            GenModel: 1,
            GenTiStr: true,
            GenTiStp: true,
            SpdGenOn: 9999.9 * RPM,
            TimGenOn: 0.0,
            TimGenOf: 9999.9,
            GenEff: 0.9,
            GBoxEff: 1.0,
            GBRatio: 22.5,
            GBRevers: false,
            vs: None,
            sig: Some(SimpleInductionGen::from_deck(1.5125, 1200.0, 1367.9, 2.0)),
            tec: None,
        },
        brake: BrakeParams {
            HSSBrMode: 1,
            THSSBrDp: 9999.9,
            HSSBrDT: 0.5,
            HSSBrTqF: 6000.0,
            TiDynBrk: 0.0,
            TTpBrDp: vec![9999.9; nb],
            TBDepISp: vec![9999.9 * RPM; nb],
            TBDrConN: 0.007,
            TBDrConD: 2.5,
            TpBrDT: 0.5,
        },
        teeter: TeeterParams {
            TeetMod: 0,
            TeetDmpP: 0.0,
            TeetDmp: 0.0,
            TeetCDmp: 0.0,
            TeetSStP: 0.0,
            TeetHStP: 0.0,
            TeetSSSp: 0.0,
            TeetHSSp: 0.0,
        },
        rfrl: FurlSpring::none(),
        tfrl: FurlSpring::none(),
        tfin: TailFinParams::none(),
    }
}

fn servo(p: ServoParams) -> ServoDyn {
    ServoDyn::new(p, UserRoutines::default(), PathBuf::from("Test")).unwrap()
}

#[test]
fn simple_induction_generator_torque_at_slip() {
    // AWT-27: synchronous 1200 rpm, 1.5125 % rated slip, 1367.9 N·m rated, pull-out ratio 2.
    let g = SimpleInductionGen::from_deck(1.5125, 1200.0, 1367.9, 2.0);
    let sync = 1200.0 * RPM;
    let rated = sync * 1.015125;
    assert!(close(sig_torque(&g, sync), 0.0, 1e-12));
    assert!(close(sig_torque(&g, rated), 1367.9, 1e-12));
    assert!(close(sig_torque(&g, sync + 0.5 * (rated - sync)), 0.5 * 1367.9, 1e-12));
    // Motoring below synchronous speed: negative torque, linear.
    assert!(close(sig_torque(&g, sync - 0.25 * (rated - sync)), -0.25 * 1367.9, 1e-12));
    // Past pull-out slip (2x rated slip): constant pull-out torque with the sign of the slip.
    assert!(close(sig_torque(&g, sync + 2.5 * (rated - sync)), 2.0 * 1367.9, 1e-12));
    assert!(close(sig_torque(&g, sync - 3.0 * (rated - sync)), -2.0 * 1367.9, 1e-12));
    // Through DrvTrTrq: power with efficiency subtractive when generating, additive motoring.
    let mut s = servo(base());
    let o = s.drvtr_trq(0.0, rated / 22.5).unwrap();
    assert!(close(o.GenTrq, 1367.9, 1e-12));
    assert!(close(o.ElecPwr, 1367.9 * rated * 0.9, 1e-12));
    assert!(close(o.GBoxTrq, 1367.9 * 22.5, 1e-12));
    let w = sync - 0.5 * (rated - sync);
    let o = s.drvtr_trq(0.0, w / 22.5).unwrap();
    assert!(close(o.ElecPwr, -0.5 * 1367.9 * w / 0.9, 1e-12));
}

/// Complex arithmetic for the independent equivalent-circuit solution.
#[derive(Clone, Copy, Debug)]
struct C(f64, f64);
impl C {
    fn add(self, o: C) -> C {
        C(self.0 + o.0, self.1 + o.1)
    }
    fn sub(self, o: C) -> C {
        C(self.0 - o.0, self.1 - o.1)
    }
    fn mul(self, o: C) -> C {
        C(self.0 * o.0 - self.1 * o.1, self.0 * o.1 + self.1 * o.0)
    }
    fn div(self, o: C) -> C {
        let d = o.0 * o.0 + o.1 * o.1;
        C((self.0 * o.0 + self.1 * o.1) / d, (self.1 * o.0 - self.0 * o.1) / d)
    }
    fn abs2(self) -> f64 {
        self.0 * self.0 + self.1 * self.1
    }
}

#[test]
fn thevenin_torque_matches_full_equivalent_circuit() {
    // AWT-27 Thevenin data (Test02): 60 Hz, 6 poles, 480 V.
    let (f, np, rs, rr, vll, xs, xr, xm) = (60.0, 6, 0.0185, 0.017, 480.0, 0.034, 0.005, 0.775);
    let g = TheveninGen::from_deck(f, np, rs, rr, vll, xs, xr, xm);
    let ws = 4.0 * PI * f / np as f64;
    assert!(close(g.TEC_SySp, 1200.0 * RPM, 1e-12));
    for slip_ratio in [-0.05, -0.01, -0.002, 0.003, 0.01, 0.02, 0.1, 0.5] {
        let w = ws * (1.0 + slip_ratio);
        // Conventional slip s = (ws - w)/ws = -slip_ratio; rotor branch R2/s + jX2.
        let s = -slip_ratio;
        let v = C(vll / 3f64.sqrt(), 0.0);
        let z1 = C(rs, xs);
        let zm = C(0.0, xm);
        let z2 = C(rr / s, xr);
        let zpar = zm.mul(z2).div(zm.add(z2));
        let i1 = v.div(z1.add(zpar));
        let vm = v.sub(i1.mul(z1));
        let i2 = vm.div(z2);
        // Air-gap power 3|I2|² R2/s = electromagnetic torque × synchronous speed; FAST's sign
        // is positive when generating (s < 0).
        let t_exact = -3.0 * i2.abs2() * (rr / s) / ws;
        let t = thevenin_torque(&g, w);
        assert!(close(t, t_exact, 1e-10), "slip ratio {slip_ratio}: {t} vs {t_exact}");
        // Closed form in the Thevenin quantities.
        let r2s = rr / slip_ratio;
        let t_cf = 3.0 * g.TEC_V1a * g.TEC_V1a * r2s / (ws * ((g.TEC_Re1 - r2s).powi(2) + (g.TEC_Xe1 + xr).powi(2)));
        assert!(close(t, t_cf, 1e-10));
        // Electrical power: mechanical less copper losses (FAST's approximation of the
        // magnetising current by -j V1a/MR).
        let p = thevenin_elec_pwr(&g, w, t);
        let re = g.TEC_Re1 - r2s;
        let den = re * re + (g.TEC_Xe1 + xr).powi(2);
        let ir = g.TEC_V1a * re / den;
        let ii = -g.TEC_V1a * (g.TEC_Xe1 + xr) / den;
        let loss = 3.0 * (ir * ir + (ii - g.TEC_V1a / xm).powi(2)) * rs + 3.0 * (ir * ir + ii * ii) * rr;
        assert!(close(p, t * w - loss, 1e-10));
        if slip_ratio > 0.0 {
            assert!(p < t * w);
        }
    }
    // At synchronous speed: no torque, only the magnetising (stator) loss.
    assert_eq!(thevenin_torque(&g, ws), 0.0);
    let p0 = thevenin_elec_pwr(&g, ws, 0.0);
    assert!(close(p0, -3.0 * (g.TEC_V1a / xm).powi(2) * rs, 1e-12), "{p0}");
}

fn vs_params(slpc: f64, k_rpm: f64) -> SimpleVs {
    SimpleVs::from_deck(1800.0, 8376.58, k_rpm, slpc)
}

#[test]
fn simple_vs_regions() {
    // WindPACT 1.5 MW (Tests 11-14): VS_SlPc = 9999.9E-9 is below sqrt(single epsilon), so
    // FAST v7 makes region 2 run up to rated speed and jump to rated torque there.
    let v = vs_params(9999.9e-9, 0.002585);
    assert_eq!(v.VS_TrGnSp, v.VS_RtGnSp);
    assert_eq!(v.VS_Slope, 9999.9);
    // Region 2: K Ω² with K in N·m/rpm².
    assert!(close(simple_vs_torque(&v, 1000.0 * RPM), 0.002585 * 1000.0 * 1000.0, 1e-12));
    assert!(close(simple_vs_torque(&v, 1799.0 * RPM), 0.002585 * 1799.0 * 1799.0, 1e-12));
    // Region 3.
    assert_eq!(simple_vs_torque(&v, 1800.0 * RPM), 8376.58);
    assert_eq!(simple_vs_torque(&v, 2000.0 * RPM), 8376.58);

    // A 10 % slip line: region 2½ between the transition speed and rated.
    let v = vs_params(10.0, 0.002585);
    let sync = 1800.0 / 1.1 * RPM;
    assert!(close(v.VS_SySp, sync, 1e-12));
    let slope = 8376.58 / (1800.0 * RPM - sync);
    assert!(close(v.VS_Slope, slope, 1e-12));
    let k = 0.002585 / (RPM * RPM);
    // The transition speed is where the quadratic meets the line (smaller root).
    assert!(close(k * v.VS_TrGnSp * v.VS_TrGnSp, slope * (v.VS_TrGnSp - sync), 1e-9));
    assert!(v.VS_TrGnSp > sync && v.VS_TrGnSp < 1800.0 * RPM);
    let mid = 0.5 * (v.VS_TrGnSp + 1800.0 * RPM);
    assert!(close(simple_vs_torque(&v, mid), slope * (mid - sync), 1e-12));
    // Continuous at both ends of region 2½.
    let e = 1e-9;
    assert!(close(simple_vs_torque(&v, v.VS_TrGnSp - e), simple_vs_torque(&v, v.VS_TrGnSp + e), 1e-6));
    assert!(close(simple_vs_torque(&v, 1800.0 * RPM - e), 8376.58, 1e-6));

    // Flat region 2 (K = 0): FAST v7's simple VS has no separate region 1½; with K = 0 the
    // induction line starting at zero torque at the synchronous speed plays that part.
    let v = vs_params(10.0, 0.0);
    assert_eq!(v.VS_TrGnSp, v.VS_SySp);
    assert_eq!(simple_vs_torque(&v, 0.9 * v.VS_SySp), 0.0);
    assert!(close(simple_vs_torque(&v, 1.05 * v.VS_SySp), v.VS_Slope * 0.05 * v.VS_SySp, 1e-12));

    // Region 1: below cut-in the generator is off line (start by speed).
    let mut p = base();
    p.gen.VSContrl = 1;
    p.gen.vs = Some(vs_params(10.0, 0.002585));
    p.gen.GBRatio = 87.965;
    p.gen.GenTiStr = false;
    p.gen.SpdGenOn = 600.0 * RPM;
    let mut s = servo(p);
    let o = s.drvtr_trq(1.0, 500.0 * RPM / 87.965).unwrap();
    assert_eq!((o.GenTrq, o.ElecPwr), (0.0, 0.0));
    let o = s.drvtr_trq(1.1, 1000.0 * RPM / 87.965).unwrap();
    assert!(close(o.GenTrq, 2585.0, 1e-12));
    assert!(close(o.ElecPwr, 2585.0 * 1000.0 * RPM * 0.9, 1e-12));
    // Once on line it stays on when the speed falls again (GenTiStp = true).
    let o = s.drvtr_trq(1.2, 500.0 * RPM / 87.965).unwrap();
    assert!(close(o.GenTrq, 0.002585 * 500.0 * 500.0, 1e-12));
}

#[test]
fn generator_start_stop_and_loss_of_grid() {
    // Start and stop by time (Test02: on at 6 s, off at 12 s, for good).
    let mut p = base();
    p.gen.TimGenOn = 6.0;
    p.gen.TimGenOf = 12.0;
    let mut s = servo(p.clone());
    let w = 1220.0 * RPM / 22.5;
    assert_eq!(s.drvtr_trq(5.995, w).unwrap().GenTrq, 0.0);
    assert!(s.drvtr_trq(6.0, w).unwrap().GenTrq > 0.0);
    assert!(s.drvtr_trq(11.995, w).unwrap().GenTrq > 0.0);
    assert_eq!(s.drvtr_trq(12.0, w).unwrap().GenTrq, 0.0);
    assert!(s.x.Off4Good);
    assert_eq!(s.drvtr_trq(6.5, w).unwrap().GenTrq, 0.0);

    // Stop when the power is no longer positive (GenTiStp = false): the generator motors for
    // an instant, then goes off line for good.
    p.gen.TimGenOn = 0.0;
    p.gen.GenTiStp = false;
    let mut s = servo(p);
    assert!(s.drvtr_trq(1.0, w).unwrap().ElecPwr > 0.0);
    let o = s.drvtr_trq(1.005, 1190.0 * RPM / 22.5).unwrap();
    assert_eq!((o.GenTrq, o.ElecPwr), (0.0, 0.0));
    assert!(s.x.Off4Good && !s.x.GenOnLin);
    assert_eq!(s.drvtr_trq(1.01, w).unwrap().GenTrq, 0.0);
}

#[test]
fn hss_brake_ramp_and_fix() {
    let mut p = base();
    p.brake.THSSBrDp = 13.0;
    p.gen.TimGenOn = 9999.0; // generator off: only the brake acts
    let mut s = servo(p);
    let w = 50.0 * RPM;
    assert_eq!(s.drvtr_trq(12.99, w).unwrap().HSSBrTrq, 0.0);
    assert!(close(s.drvtr_trq(13.25, w).unwrap().HSSBrTrq, 3000.0, 1e-12));
    let o = s.drvtr_trq(13.5, w).unwrap();
    assert_eq!(o.HSSBrTrq, 6000.0);
    assert!(close(o.GBoxTrq, 6000.0 * 22.5, 1e-12));
    // The brake resists the motion.
    assert_eq!(s.drvtr_trq(14.0, -w).unwrap().HSSBrTrq, -6000.0);
    assert!(close(hss_brake_frac_simple(13.1, 13.0, 0.5), 0.2, 1e-12));

    // FixHSSBrTq: accepted when it lowers the magnitude, refused otherwise.
    s.drvtr_trq(14.0, w).unwrap();
    assert!(!s.hss_brake_fix_needed(13.0, true));
    assert!(s.hss_brake_fix_needed(13.005, true) && !s.hss_brake_fix_needed(14.0, false));
    // New torque = 6000 + (F0 - Freq) η / GBRatio.
    assert!(s.fix_hss_br_trq(100.0, 100.0 + 22.5 * 1000.0, 1.0));
    assert!(close(s.x.HSSBrTrq, 5000.0, 1e-12));
    assert!(!s.fix_hss_br_trq(100.0, 100.0 - 22.5 * 1000.0, 1.0));
    assert_eq!(s.x.HSSBrTrq, 6000.0);
}

#[test]
fn gearbox_efficiency_reverses_with_power_flow() {
    let (f, f2) = gearbox_factors(0.95, 1);
    assert!(close(f, 0.95, 1e-15) && close(f2, 1.0 / 0.95 - 1.0, 1e-15));
    let (f, f2) = gearbox_factors(0.95, -1);
    assert!(close(f, 1.0 / 0.95, 1e-15) && close(f2, 0.95 - 1.0, 1e-12));
    assert_eq!(sgn_lss_torque(-3.0), -1);
    assert_eq!(sgn_lss_torque(0.0), 1);
}

#[test]
fn tip_brake_deployment_by_speed_and_time() {
    let mut p = base();
    p.brake.TBDepISp = vec![59.0 * RPM, 59.0 * RPM, 1e9];
    p.brake.TTpBrDp = vec![9999.9, 9999.9, 2.0];
    let mut s = servo(p);
    // Below the deployment speed: normal drag.
    assert_eq!(s.tip_brake_drcon(0, 1.0, 58.0 * RPM), 0.007);
    // Speed reached at 1.2 s: deployment starts now, still normal drag at this call.
    assert_eq!(s.tip_brake_drcon(0, 1.2, 59.5 * RPM), 0.007);
    assert_eq!(s.x.TTpBrDp[0], 1.2);
    assert!(close(s.x.TTpBrFl[0], 1.7, 1e-12));
    // S-curve: r = ((t - 1.2)/0.5)², f = r (2 - r).
    for t in [1.3, 1.45, 1.6] {
        let r: f64 = ((t - 1.2) / 0.5f64).powi(2);
        let want = 0.007 + (2.5 - 0.007) * r * (2.0 - r);
        assert!(close(s.tip_brake_drcon(0, t, 10.0 * RPM), want, 1e-12), "{t}");
    }
    assert_eq!(s.tip_brake_drcon(0, 1.7, 0.0), 2.5);
    // Blade 2 untouched; blade 3 deploys by time at 2 s.
    assert_eq!(s.tip_brake_drcon(1, 1.7, 0.0), 0.007);
    assert_eq!(s.tip_brake_drcon(2, 2.0, 0.0), 0.007);
    assert!(close(s.tip_brake_drcon(2, 2.25, 0.0), 0.007 + (2.5 - 0.007) * 0.4375, 1e-12));
    assert_eq!(s.tip_brake_drcon(2, 2.6, 0.0), 2.5);
    // Drag force resists the tip velocity along m2.
    assert!(close(tip_drag_m2(2.5, 1.225, 10.0), -0.5 * 1.225 * 100.0 * 2.5, 1e-12));
    assert!(close(tip_drag_m2(2.5, 1.225, -10.0), 0.5 * 1.225 * 100.0 * 2.5, 1e-12));
}

#[test]
fn teeter_springs_stops_damper_friction() {
    let t = TeeterParams {
        TeetMod: 1,
        TeetDmpP: 20.0 * D2R,
        TeetDmp: 4.0e4,
        TeetCDmp: 500.0,
        TeetSStP: 5.0 * D2R,
        TeetHStP: 10.0 * D2R,
        TeetSSSp: 1.0e5,
        TeetHSSp: 5.0e6,
    };
    assert_eq!(teeter_moment(&t, 3.0 * D2R, 0.0), 0.0);
    assert!(close(teeter_moment(&t, 7.0 * D2R, 0.0), -2.0 * D2R * 1.0e5, 1e-12));
    assert!(close(teeter_moment(&t, -7.0 * D2R, 0.0), 2.0 * D2R * 1.0e5, 1e-12));
    let m = teeter_moment(&t, 12.0 * D2R, 0.0);
    assert!(close(m, -7.0 * D2R * 1.0e5 - 2.0 * D2R * 5.0e6, 1e-12));
    assert!(close(teeter_moment(&t, -12.0 * D2R, 0.0), -m, 1e-12));
    // Damper at 1° although TeetDmpP is 20° (FAST v7 never uses TeetDmpP), plus friction.
    assert!(close(teeter_moment(&t, 1.0 * D2R, 0.1), -4.0e3 - 500.0, 1e-12));
    assert!(close(teeter_moment(&t, 1.0 * D2R, -0.1), 4.0e3 + 500.0, 1e-12));

    let mut p = base();
    p.NumBl = 2;
    p.pitch.BlPitchInit.truncate(2);
    p.pitch.BlPitchF.truncate(2);
    p.pitch.TPitManS.truncate(2);
    p.pitch.TPitManE.truncate(2);
    p.brake.TTpBrDp.truncate(2);
    p.brake.TBDepISp.truncate(2);
    p.teeter = t.clone();
    let mut s = servo(p.clone());
    assert!(close(s.teeter(0.0, 12.0 * D2R, 0.0).unwrap(), m, 1e-15));
    // A user teeter routine that is not linked in is refused, naming the input.
    p.teeter.TeetMod = 2;
    let e = ServoDyn::new(p, UserRoutines::default(), PathBuf::from("x")).unwrap_err();
    assert!(e.to_string().contains("TeetMod = 2") && e.to_string().contains("UserTeet"), "{e}");
}

#[test]
fn furl_stops_and_coulomb_damping() {
    // SWRT tail furl (SWRT_Furl.dat), angles in rad.
    let f = FurlSpring {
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
    };
    // Between the stops: damper only.
    assert!(close(furl_moment(&f, 40.0 * D2R, 0.2), -2.0, 1e-12));
    // Up-stop: spring and damper.
    assert!(close(furl_moment(&f, 90.0 * D2R, 0.2), -1.0e3 * 5.0 * D2R - 10.0 * 0.2 - 1.0e3 * 0.2, 1e-12));
    // Below the down-stop spring position but above the down-stop damper position.
    assert!(close(furl_moment(&f, 1.0 * D2R, -0.1), -1.7e4 * (-2.0 * D2R) + 1.0, 1e-12));
    // Below both.
    assert!(close(furl_moment(&f, -1.0 * D2R, -0.1), 1.7e4 * 4.0 * D2R + 1.0 + 13.7, 1e-12));
    // Linear spring and Coulomb damping (rotor-furl shape).
    let r = FurlSpring { Spr: 200.0, CDmp: 5.0, USSP: 1.0, DSSP: -1.0, USDP: 1.0, DSDP: -1.0, ..f.clone() };
    assert!(close(furl_moment(&r, 0.1, 0.3), -20.0 - 3.0 - 5.0, 1e-12));
    assert!(close(furl_moment(&r, 0.1, -0.3), -20.0 + 3.0 + 5.0, 1e-12));
    assert!(close(furl_moment(&r, 0.1, 0.0), -20.0, 1e-12));

    let mut p = base();
    p.tfrl = f.clone();
    p.rfrl = r.clone();
    let mut s = servo(p);
    assert!(close(s.tfurling(0.0, 90.0 * D2R, 0.2).unwrap(), furl_moment(&f, 90.0 * D2R, 0.2), 0.0));
    assert!(close(s.rfurling(0.0, 0.1, 0.3).unwrap(), -28.0, 1e-12));
}

#[test]
fn override_pitch_and_yaw_maneuvers() {
    // Test11's pitch failure: blade 1 from 7.5° to 45° between 13 and 15 s.
    // Test09's yaw ramp: 0 to -45° between 10 and 30 s (yaw DOF off).
    let mut p = base();
    p.pitch.TPitManS[0] = 13.0;
    p.pitch.TPitManE[0] = 15.0;
    p.pitch.BlPitchF[0] = 45.0 * D2R;
    p.yaw.TYawManS = 10.0;
    p.yaw.TYawManE = 30.0;
    p.yaw.NacYawF = -45.0 * D2R;
    let mut s = servo(p);
    let mut pitch = vec![7.5 * D2R; 3];
    let mut yaw = 0.0;
    let mut seen = Vec::new();
    let dt = 0.005;
    for n in 1..=(32.0 / dt) as usize {
        let t = n as f64 * dt;
        let o = s
            .control(&ControlInput {
                ZTime: t,
                YawDOF: false,
                QT_Yaw: yaw,
                QDT_Yaw: 0.0,
                QT_PtfmYaw: 0.0,
                HHWndVec: None,
                BlPitch: &pitch,
                QDT_GeAz: 0.0,
                TwrAccel: 0.0,
            })
            .unwrap();
        assert!(o.SetYawStates);
        pitch = o.BlPitch.clone();
        yaw = o.YawPosCom;
        if (t - 14.0).abs() < 1e-9 || (t - 20.0).abs() < 1e-9 || (t - 31.0).abs() < 1e-9 {
            seen.push((t, pitch[0], pitch[1], yaw, o.YawRateCom));
        }
    }
    let (_, p1, p2, y, yr) = seen[0];
    assert!(close(p1, (7.5 + 0.5 * 37.5) * D2R, 1e-12) && close(p2, 7.5 * D2R, 1e-12));
    assert!(close(y, -9.0 * D2R, 1e-12) && close(yr, -45.0 * D2R / 20.0, 1e-12));
    let (_, p1, _, y, yr) = seen[1];
    assert!(close(p1, 45.0 * D2R, 1e-12));
    assert!(close(y, -22.5 * D2R, 1e-12) && close(yr, -45.0 * D2R / 20.0, 1e-12));
    let (_, _, _, y, yr) = seen[2];
    assert!(close(y, -45.0 * D2R, 1e-12) && yr == 0.0);
}

#[test]
fn yaw_actuator_neutral_follows_commands_with_yaw_dof() {
    let mut p = base();
    p.yaw.YawSpr = 1.0e6;
    p.yaw.YawDamp = 2.0e5;
    p.yaw.YawNeut = 5.0 * D2R;
    p.yaw.TYawManS = 1.0;
    p.yaw.TYawManE = 3.0;
    p.yaw.NacYawF = 15.0 * D2R;
    let mut s = servo(p);
    let pitch = vec![7.5 * D2R; 3];
    let inp = |t: f64, q: f64| ControlInput {
        ZTime: t,
        YawDOF: true,
        QT_Yaw: q,
        QDT_Yaw: 0.0,
        QT_PtfmYaw: 0.0,
        HHWndVec: None,
        BlPitch: &pitch,
        QDT_GeAz: 0.0,
        TwrAccel: 0.0,
    };
    let o = s.control(&inp(0.5, 4.0 * D2R)).unwrap();
    assert!(!o.SetYawStates);
    assert!(close(s.yaw_moment(4.0 * D2R, 0.01), -1.0e6 * (-1.0 * D2R) - 2.0e5 * 0.01, 1e-12));
    // The maneuver starts from the actual yaw (4°) at its first call.
    s.control(&inp(1.0, 4.0 * D2R)).unwrap();
    s.control(&inp(2.0, 9.0 * D2R)).unwrap();
    assert!(close(s.x.YawNeut, 9.5 * D2R, 1e-12));
    assert!(close(s.x.YawRateNeut, 5.5 * D2R, 1e-12));
}

#[test]
fn tail_fin_forces_by_hand() {
    let mut p = base();
    p.tfin = TailFinParams { TFinMod: 1, TFinNFoil: 1, TFinArea: 1.017, SubAxInd: true };
    let mut s = servo(p);
    let u = TFinInput {
        TFinCPxi: 2.0,
        TFinCPyi: 0.1,
        TFinCPzi: 35.0,
        TFinCPVx: 0.0,
        TFinCPVy: 0.5,
        TFinCPVz: 0.0,
        p1: [1.0, 0.0, 0.0],
        p2: [0.0, 1.0, 0.0],
        p3: [0.0, 0.0, 1.0],
        c1: [1.0, 0.0, 0.0],
        TFrlDef: 0.0,
        TFrlRate: 0.0,
        PtfmRef: 0.0,
        AirDens: 1.2,
        AvgInfl: Some(1.0),
    };
    let mut at = None;
    // AeroDyn wind: 10 m/s downwind, 2 m/s lateral (+y AeroDyn = -z FAST: Vy = +2 before the
    // fin's own motion).
    let mut wind = |x: [f64; 3]| {
        at = Some(x);
        Ok([10.0, 2.0, 0.0])
    };
    let mut clcd = |a: f64, n: i32| {
        assert_eq!(n, 1);
        Ok((2.0 * PI * a, 0.01 + a * a, 0.0))
    };
    let o = s.tfin_aero(0.0, &u, &mut wind, &mut clcd).unwrap();
    assert_eq!(at, Some([2.0, 0.1, 35.0]));
    let (vx, vy) = (10.0 - 1.0, 2.0 - 0.5);
    let a = f64::atan2(vy, vx);
    let q = 0.5 * 1.2 * (vx * vx + vy * vy);
    let (cl, cd) = (2.0 * PI * a, 0.01 + a * a);
    assert!(close(o.TFinAOA, a, 1e-12) && close(o.TFinQ, q, 1e-12));
    assert!(close(o.TFinKFx, (cd * a.cos() - cl * a.sin()) * q * 1.017, 1e-12));
    assert!(close(o.TFinKFy, (cd * a.sin() + cl * a.cos()) * q * 1.017, 1e-12));
    assert_eq!(o.TFinKMz, 0.0);
    let fk = o.FKAero(&u.p1, &u.p3);
    assert!(close(fk[0], o.TFinKFx, 1e-15) && close(fk[2], -o.TFinKFy, 1e-15));
    // Without AeroDyn's average induction FAST v7 zeroes the fin's wind.
    let u2 = TFinInput { AvgInfl: None, ..u };
    let o = s.tfin_aero(0.0, &u2, &mut |_| Ok([10.0, 2.0, 0.0]), &mut |a, _| Ok((2.0 * PI * a, 0.01, 0.0))).unwrap();
    assert!(close(o.TFinAOA, f64::atan2(-0.5, 0.0), 1e-12));
}

#[test]
fn unsupported_modes_name_the_input() {
    for (f, want) in [
        ((|p: &mut ServoParams| p.pitch.PCMode = 2) as fn(&mut ServoParams), "PCMode = 2"),
        (|p| p.pitch.PCMode = 1, "PCMode = 1"),
        (|p| p.yaw.YCMode = 1, "YCMode = 1"),
        (|p| p.gen.VSContrl = 3, "VSContrl = 3"),
        (|p| p.gen.VSContrl = 2, "UserVSCont"),
        (|p| p.gen.GenModel = 3, "UserGen"),
        (|p| p.brake.HSSBrMode = 2, "UserHSSBr"),
        (|p| p.tfrl.Mod = 2, "UserTFrl"),
        (|p| p.rfrl.Mod = 2, "UserRFrl"),
        (|p| p.tfin.TFinMod = 2, "UserTFin"),
    ] {
        let mut p = base();
        f(&mut p);
        let e = ServoDyn::new(p, UserRoutines::default(), PathBuf::from("x")).unwrap_err();
        assert!(matches!(e, curvefast::Error::Unsupported(_)), "{e}");
        assert!(e.to_string().contains(want), "{e} lacks {want}");
    }
}

#[test]
fn a_linked_user_routine_is_called() {
    struct Half;
    impl user::UserHSSBr for Half {
        fn user_hss_br(&mut self, _c: &UserCtx<'_>, _g: f64, _p: f64, _w: f64, _r: f64) -> curvefast::Result<f64> {
            Ok(0.5)
        }
    }
    struct Bad;
    impl user::UserHSSBr for Bad {
        fn user_hss_br(&mut self, _c: &UserCtx<'_>, _g: f64, _p: f64, _w: f64, _r: f64) -> curvefast::Result<f64> {
            Ok(1.5)
        }
    }
    let mut p = base();
    p.brake.HSSBrMode = 2;
    p.brake.THSSBrDp = 1.0;
    let mut u = UserRoutines::default();
    u.user_hss_br = Some(Box::new(Half));
    let mut s = ServoDyn::new(p.clone(), u, PathBuf::from("x")).unwrap();
    assert_eq!(s.drvtr_trq(2.0, 1.0).unwrap().HSSBrTrq, 3000.0);
    assert_eq!(s.drvtr_trq(0.5, 1.0).unwrap().HSSBrTrq, 0.0);
    let mut u = UserRoutines::default();
    u.user_hss_br = Some(Box::new(Bad));
    let mut s = ServoDyn::new(p, u, PathBuf::from("x")).unwrap();
    let e = s.drvtr_trq(2.0, 1.0).unwrap_err();
    assert!(e.to_string().contains("HSSBrFrac = 1.5"), "{e}");
}

#[test]
fn fast_placeholders_are_opt_in() {
    let mut p = base();
    p.brake.HSSBrMode = 2;
    p.brake.THSSBrDp = 0.0;
    p.yaw.YCMode = 1;
    p.yaw.TYCOn = 0.0;
    p.tfrl.Mod = 2;
    assert!(ServoDyn::new(p.clone(), UserRoutines::default(), PathBuf::from("x")).is_err());
    let mut u = UserRoutines::default();
    u.fill_fast_placeholders();
    let mut s = ServoDyn::new(p, u, PathBuf::from("x")).unwrap();
    assert_eq!(s.drvtr_trq(1.0, 10.0).unwrap().HSSBrTrq, 0.0);
    assert_eq!(s.tfurling(1.0, 0.3, 0.1).unwrap(), 0.0);
    let pitch = vec![0.0; 3];
    let o = s
        .control(&ControlInput {
            ZTime: 1.0,
            YawDOF: true,
            QT_Yaw: 0.2,
            QDT_Yaw: 0.0,
            QT_PtfmYaw: 0.0,
            HHWndVec: Some([10.0, 1.0, 0.0]),
            BlPitch: &pitch,
            QDT_GeAz: 0.0,
            TwrAccel: 0.0,
        })
        .unwrap();
    assert_eq!((o.YawPosCom, o.YawRateCom), (0.0, 0.0));
}

#[test]
fn user_yaw_controller_gets_wind_direction_and_yaw_error() {
    use std::sync::{Arc, Mutex};
    struct Rec(Arc<Mutex<Vec<f64>>>);
    impl user::UserYawCont for Rec {
        fn user_yaw_cont(&mut self, c: &UserCtx<'_>, pos: f64, rate: f64, dir: f64, err: f64) -> curvefast::Result<(f64, f64)> {
            self.0.lock().unwrap().extend([c.ZTime, pos, rate, dir, err]);
            Ok((pos + err, 0.01))
        }
    }
    let seen = Arc::new(Mutex::new(Vec::new()));
    let mut p = base();
    p.yaw.YCMode = 1;
    p.yaw.TYCOn = 2.0;
    let mut u = UserRoutines::default();
    u.user_yaw_cont = Some(Box::new(Rec(seen.clone())));
    let mut s = ServoDyn::new(p, u, PathBuf::from("x")).unwrap();
    let pitch = vec![0.0; 3];
    let mut inp = ControlInput {
        ZTime: 1.0,
        YawDOF: true,
        QT_Yaw: 0.1,
        QDT_Yaw: 0.02,
        QT_PtfmYaw: 0.05,
        HHWndVec: Some([10.0, 10.0, 0.0]),
        BlPitch: &pitch,
        QDT_GeAz: 0.0,
        TwrAccel: 0.0,
    };
    // Before TYCOn the neutral yaw holds.
    let o = s.control(&inp).unwrap();
    assert_eq!(o.YawPosCom, 0.0);
    assert!(seen.lock().unwrap().is_empty());
    inp.ZTime = 2.0;
    let o = s.control(&inp).unwrap();
    let v = seen.lock().unwrap().clone();
    assert_eq!(&v[..3], &[2.0, 0.1, 0.02]);
    assert!(close(v[3], PI / 4.0, 1e-15) && close(v[4], PI / 4.0 - 0.15, 1e-15));
    assert!(close(o.YawPosCom, PI / 4.0 - 0.05, 1e-15) && o.YawRateCom == 0.01);
    assert_eq!((s.x.YawNeut, s.x.YawRateNeut), (o.YawPosCom, 0.01));
}
