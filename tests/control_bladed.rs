//! The Bladed-style controller interface (src/control/bladed.rs) driven by test controllers
//! compiled here from tests/controllers/: `echo_discon.c` (C binding, `DISCON`) and
//! `echo_discon.f90` (gfortran, `discon_` with hidden string lengths). They log every swap array
//! they are handed; the tests check its records against FAST v7.02's BladedDLLInterface rules
//! and the run's own outputs, and the errors for failures and refused modes.
//!
//! The deck is CertTest Test13 switched to PCMode = 1, VSContrl = 2 (and, per test, HSSBrMode = 2,
//! YCMode = 1) from t = 0, 0.5 s, every step written.

use std::path::{Path, PathBuf};
use std::process::Command;

use curvefast::control::bladed::ControllerSpec;
use curvefast::output::out_file::OutFile;
use curvefast::sim::driver::{run_deck, RunOptions};

const DT: f64 = 0.005;

fn legacy_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest")
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let p = e.path();
        if p.is_dir() {
            copy_dir(&p, &to.join(e.file_name()));
        } else {
            std::fs::copy(&p, to.join(e.file_name())).unwrap();
        }
    }
}

/// A scratch directory for one test.
fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("control_bladed").join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Compiles a test controller; `None` (said loudly) when the compiler is absent.
fn compile(src: &str, compiler: &str, out: &Path) -> Option<PathBuf> {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/controllers").join(src);
    let lib = out.join(format!("{}.so", src.file_stem().unwrap().to_string_lossy()));
    match Command::new(compiler).args(["-shared", "-fPIC", "-O1", "-o"]).arg(&lib).arg(&src).status() {
        Ok(s) if s.success() => Some(lib),
        Ok(s) => panic!("{compiler} failed on {}: {s}", src.display()),
        Err(e) => {
            loud(&format!("{compiler} NOT FOUND ({e}): the {} controller test is SKIPPED (.ci/run installs it)", src.display()));
            None
        }
    }
}

/// Test13 in `dir`, with its control lines set as `set` says (label, value) and the outputs
/// every step from 0 to TMax; `dll` adds the deck's optional DLL_FileName / DLL_InFile lines.
fn deck(dir: &Path, set: &[(&str, &str)], extra_outs: &str, dll: Option<(&str, &str)>) -> PathBuf {
    copy_dir(&legacy_dir(), &dir.join("deck"));
    let path = dir.join("deck/Test13.fst");
    let text = std::fs::read_to_string(&path).unwrap();
    let mut out = String::new();
    for line in text.lines() {
        let mut items = line.split_whitespace();
        let (v, label) = (items.next(), items.next());
        let mut l = line.to_string();
        if let (Some(v), Some(label)) = (v, label) {
            if let Some((_, nv)) = set.iter().find(|(k, _)| *k == label) {
                l = line.replacen(v, nv, 1);
            }
        }
        out.push_str(&l);
        out.push_str("\r\n");
        if label == Some("BlPitchF(3)") {
            if let Some((lib, inf)) = dll {
                out.push_str(&format!("\"{lib}\"   DLL_FileName - controller library\r\n\"{inf}\"   DLL_InFile - its input file\r\n"));
            }
        }
        if line.trim_start().starts_with("OutList") {
            out.push_str(extra_outs);
        }
    }
    std::fs::write(&path, out).unwrap();
    path
}

const OUTS: &str = "\"BldPitch1, BldPitch2, BldPitch3, GenSpeed, RotSpeed, GenTq, GenPwr, RotPwr, HorWindV, NacYawErr\"\r\n\"RootMyc1, RootMyc2, RootMyc3, RootMxc1, RootMxc2, RootMxc3, LSSTipPxa, YawBrTAxp, YawBrTAyp, HSSBrTq, YawPzn\"\r\n\"LSSTipMya, LSSTipMza, LSSTipMys, LSSTipMzs, YawBrMyn, YawBrMzn, NcIMURAxs, NcIMURAys, NcIMURAzs, YawBrRDzt, PtfmRDzi\"\r\n";

fn base_settings() -> Vec<(&'static str, &'static str)> {
    vec![("TMax", "0.5"), ("TPCOn", "0.0"), ("VSContrl", "2"), ("TStart", "0.0"), ("DecFact", "1")]
}

/// The controller's log: per call, records 1..90 and the trailing fields.
fn read_log(path: &Path) -> Vec<(Vec<f64>, Vec<String>)> {
    std::fs::read_to_string(path)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .lines()
        .map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            (f[1..91].iter().map(|x| x.parse().unwrap()).collect(), f[91..].iter().map(|s| s.to_string()).collect())
        })
        .collect()
}

fn col<'a>(o: &'a OutFile, name: &str) -> &'a [f64] {
    let i = o.names.iter().position(|n| n.eq_ignore_ascii_case(name)).unwrap_or_else(|| panic!("no channel {name}"));
    &o.columns[i]
}

fn run(deck: &Path, spec: Option<ControllerSpec>, out: &Path) -> curvefast::Result<OutFile> {
    let o = run_deck(deck, &RunOptions { out_dir: Some(out.to_path_buf()), keep_series: true, controller: spec, ..Default::default() })?;
    Ok(o.series.unwrap())
}

fn f32eq(a: f64, b: f64) -> bool {
    a as f32 == b as f32
}

#[test]
fn c_controller_sees_fast_v702_swap_records_and_drives_pitch_and_torque() {
    let dir = scratch("c_echo");
    let Some(lib) = compile("echo_discon.c", "cc", &dir) else { return };
    let inf = dir.join("echo.in");
    std::fs::write(&inf, "").unwrap();
    let deck = deck(&dir, &base_settings(), OUTS, None);
    let spec = ControllerSpec::from_arg(&format!("{}:{}", lib.display(), inf.display()));
    let o = run(&deck, Some(spec), &dir).unwrap();
    let log = read_log(&dir.join("echo.in.log"));
    let t = &o.columns[0];
    let d2r = std::f64::consts::PI / 180.0;
    let rpm = std::f64::consts::PI / 30.0;
    // One call per step, the first at t = DT (no outputs exist at t = 0), every step after.
    let steps = t.iter().filter(|&&x| x > 0.0).count();
    assert!(log.len() == steps || log.len() == steps - 1, "{} calls for {steps} steps", log.len());
    for (k, (r, tail)) in log.iter().enumerate() {
        let tk = (k + 1) as f64 * DT;
        let i = t.iter().position(|&x| (x - tk).abs() < 1e-9).expect("output row at the call time");
        let ctx = format!("call {} at t = {tk}", k + 1);
        assert_eq!(r[0], if k == 0 { 0.0 } else { 1.0 }, "{ctx}: status");
        assert!(f32eq(r[1], tk), "{ctx}: time {}", r[1]);
        assert!(f32eq(r[2], (tk as f32 - (tk - if k == 0 { tk } else { DT }) as f32) as f64), "{ctx}: interval {}", r[2]);
        // The measurements are the outputs at the call time (FAST's AllOuts of the last CalcOuts).
        for (rec, ch, scale) in [
            (4, "BldPitch1", d2r),
            (33, "BldPitch2", d2r),
            (34, "BldPitch3", d2r),
            (14, "RotPwr", 1000.0),
            (15, "GenPwr", 1000.0),
            (20, "GenSpeed", rpm),
            (21, "RotSpeed", rpm),
            (23, "GenTq", 1000.0),
            (24, "NacYawErr", d2r),
            (27, "HorWindV", 1.0),
            (30, "RootMyc1", 1000.0),
            (31, "RootMyc2", 1000.0),
            (32, "RootMyc3", 1000.0),
            (53, "YawBrTAxp", 1.0),
            (54, "YawBrTAyp", 1.0),
            (60, "LSSTipPxa", d2r),
            (69, "RootMxc1", 1000.0),
            (70, "RootMxc2", 1000.0),
            (71, "RootMxc3", 1000.0),
            (73, "LSSTipMya", 1000.0),
            (74, "LSSTipMza", 1000.0),
            (75, "LSSTipMys", 1000.0),
            (76, "LSSTipMzs", 1000.0),
            (77, "YawBrMyn", 1000.0),
            (78, "YawBrMzn", 1000.0),
            (82, "NcIMURAxs", d2r),
            (83, "NcIMURAys", d2r),
            (84, "NcIMURAzs", d2r),
        ] {
            let want = col(&o, ch)[i] * scale;
            assert!(f32eq(r[rec - 1], want), "{ctx}: record {rec} = {} but {ch} gives {want}", r[rec - 1]);
        }
        let yaw = (col(&o, "YawPzn")[i] + col(&o, "YawBrRDzt")[i] + col(&o, "PtfmRDzi")[i]) * d2r;
        assert!(f32eq(r[36], yaw), "{ctx}: record 37");
        // The constants FAST sets.
        for (rec, v) in [(10, 0.0), (12, 0.0), (25, 0.0), (26, 0.0), (28, 0.0), (29, 0.0), (35, 1.0), (36, 0.0), (49, 256.0), (61, 3.0), (62, 0.0), (63, 0.0), (64, 0.0)] {
            assert_eq!(r[rec - 1], v, "{ctx}: record {rec}");
        }
        // C binding: string counts include the NUL (as OpenFAST and ROSCO count them).
        assert_eq!(r[49] as usize, inf.to_string_lossy().len() + 1, "{ctx}: record 50");
        let root = dir.join("deck/Test13").to_string_lossy().into_owned();
        assert_eq!((r[50] as usize, tail[2].as_str()), (root.len() + 1, root.as_str()), "{ctx}: record 51 and OUTNAME");
        // Record 11 is the pitch demand held from the previous call (0 before the first).
        let prev_demand = if k == 0 { 0.0 } else { 0.02 + 0.01 * (k as f64 * DT) };
        assert!((r[10] - prev_demand).abs() < 1e-7, "{ctx}: record 11 = {} not {prev_demand}", r[10]);
        // One step late: the pitch and torque measured now are the demands of the previous call.
        if k > 0 {
            assert!((r[3] - prev_demand).abs() < 1e-6, "{ctx}: measured pitch {} vs demand {prev_demand}", r[3]);
            let prev_trq = 40.0 * (log[k - 1].0[19] as f32) as f64;
            assert!((r[22] - prev_trq).abs() <= 1e-5 * prev_trq.abs(), "{ctx}: measured torque {} vs demand {prev_trq}", r[22]);
        }
    }
    // The demand of the call at t_n is the pitch of the row at t_(n+1).
    for (k, _) in log.iter().enumerate() {
        let tn = (k + 1) as f64 * DT;
        if let Some(i) = t.iter().position(|&x| (x - tn - DT).abs() < 1e-9) {
            for ch in ["BldPitch1", "BldPitch2", "BldPitch3"] {
                let want = (0.02f32 + 0.01f32 * tn as f32) as f64 / d2r;
                assert!((col(&o, ch)[i] - want).abs() < 1e-5, "{ch} at {}: {} vs {want}", t[i], col(&o, ch)[i]);
            }
        }
    }
    // Before the first call (the row at t = DT comes from the step at t = 0): torque 0.
    let i1 = t.iter().position(|&x| (x - DT).abs() < 1e-9).unwrap();
    assert_eq!((col(&o, "GenTq")[i1], col(&o, "GenTq")[i1 + 1] > 0.0), (0.0, true));
}

#[test]
fn hss_brake_and_yaw_rate_from_the_deck_lines() {
    let dir = scratch("c_ipc");
    let Some(lib) = compile("echo_discon.c", "cc", &dir) else { return };
    std::fs::write(dir.join("deck_in.txt"), "brake_at 0.2\n").unwrap();
    let mut set = base_settings();
    set.extend([("HSSBrMode", "2"), ("THSSBrDp", "0.0"), ("HSSBrTqF", "1000.0"), ("YCMode", "1"), ("TYCOn", "0.0"), ("YawDOF", "True")]);
    // The deck lines name the library and input file relative to the deck's folder.
    let deck = deck(&dir, &set, OUTS, Some(("../c_ipc_lib.so", "../deck_in.txt")));
    std::fs::rename(&lib, dir.join("c_ipc_lib.so")).unwrap();
    let o = run(&deck, None, &dir).unwrap();
    let log = read_log(&dir.join("deck/../deck_in.txt.log"));
    let t = &o.columns[0];
    // Brake on (record 36 = 1) from the call at t >= 0.2: full HSSBrTqF from the next row.
    let brake = col(&o, "HSSBrTq");
    for (i, &ti) in t.iter().enumerate() {
        let on = ti - DT >= 0.2 - 1e-9;
        assert_eq!(brake[i].abs() > 0.999, on, "HSSBrTq at t = {ti}: {}", brake[i]);
    }
    assert!(log.iter().any(|(r, _)| r[35] == 1.0), "record 36 reports the brake back");
    // Yaw: the rate demand 0.01 rad/s integrates into the commanded yaw; the yaw DOF follows.
    let yaw = col(&o, "YawPzn");
    assert!(yaw.last().unwrap() > &0.0, "the nacelle yaws under the 0.01 rad/s demand: {}", yaw.last().unwrap());
}

fn expect_error(name: &str, config: &str, what: &[&str]) {
    let dir = scratch(name);
    let Some(lib) = compile("echo_discon.c", "cc", &dir) else { return };
    let inf = dir.join("echo.in");
    std::fs::write(&inf, config).unwrap();
    let deck = deck(&dir, &base_settings(), "", None);
    let spec = ControllerSpec::from_arg(&format!("{}:{}", lib.display(), inf.display()));
    let e = run(&deck, Some(spec), &dir).unwrap_err().to_string();
    for w in what {
        assert!(e.contains(w), "{name}: {e:?} lacks {w:?}");
    }
    // Rows written before the stop stay written.
    let out = std::fs::read(dir.join("Test13.out")).unwrap();
    assert!(out.iter().filter(|&&b| b == b'\n').count() > 10, "{name}: the rows before the error are kept");
}

#[test]
fn controller_failure_and_stop_requests_name_time_and_message() {
    expect_error("fail", "fail_at 0.1\n", &["t = 0.1000", "aviFAIL = -1", "echo controller failing as asked at t = 0.100"]);
    expect_error("stop", "stop_at 0.1\n", &["t = 0.1000", "requested the simulation to stop", "echo controller asks to stop"]);
}

#[test]
fn modes_fast_refuses_are_errors() {
    expect_error("pitch_override", "pitch_override_at 0.05\n", &["t = 0.0500", "record 55", "pitch override"]);
    expect_error("torque_override", "torque_override_at 0.05\n", &["record 56", "torque override"]);
    expect_error("rate_actuator", "rate_actuator_at 0.05\n", &["record 10", "pitch rate actuator"]);
    expect_error("yaw_torque", "yaw_torque_at 0.05\n", &["record 29", "yaw torque control"]);
    expect_error("contactor", "contactor2_at 0.05\n", &["record 35", "only 0 (off) and 1 (main generator)"]);
    expect_error("logging", "logging_at 0.05\n", &["record 65", "logging outputs"]);
    expect_error("nan", "nan_at 0.05\n", &["record 47", "not finite"]);
}

#[test]
fn a_warning_does_not_stop_the_run() {
    let dir = scratch("warn");
    let Some(lib) = compile("echo_discon.c", "cc", &dir) else { return };
    let inf = dir.join("echo.in");
    std::fs::write(&inf, "warn_at 0.1\n").unwrap();
    let deck = deck(&dir, &base_settings(), "", None);
    run(&deck, Some(ControllerSpec::from_arg(&format!("{}:{}", lib.display(), inf.display()))), &dir).unwrap();
}

#[test]
fn a_library_the_deck_never_calls_or_cannot_load_is_refused_before_the_run() {
    let dir = scratch("unused");
    let Some(lib) = compile("echo_discon.c", "cc", &dir) else { return };
    let deck = deck(&dir, &[("PCMode", "0"), ("VSContrl", "1")], "", None);
    let e = run(&deck, Some(ControllerSpec::from_arg(&lib.to_string_lossy())), &dir).unwrap_err().to_string();
    assert!(e.contains("would never be called") && e.contains("PCMode = 1"), "{e}");
    let deck = self::deck(&dir, &base_settings(), "", Some(("no_such_lib.so", "")));
    let e = run(&deck, None, &dir).unwrap_err().to_string();
    assert!(e.contains("Test13.fst:52: DLL_FileName") && e.contains("no_such_lib.so"), "{e}");
    // An input file that does not exist.
    let e = run(&deck, Some(ControllerSpec::from_arg(&format!("{}:{}", lib.display(), dir.join("nope.in").display()))), &dir).unwrap_err().to_string();
    assert!(e.contains("--controller: INFILE names") && e.contains("nope.in") && e.contains("does not exist"), "{e}");
}

#[test]
fn gfortran_controller_gets_hidden_lengths_and_fast_v7_counts() {
    let dir = scratch("f_echo");
    let Some(lib) = compile("echo_discon.f90", "gfortran", &dir) else { return };
    let inf = dir.join("echo.in");
    std::fs::write(&inf, "fail_at 0.3\n").unwrap();
    let deck = deck(&dir, &base_settings(), OUTS, None);
    let spec = ControllerSpec::from_arg(&format!("{}:{}", lib.display(), inf.display()));
    let e = run(&deck, Some(spec), &dir).unwrap_err().to_string();
    assert!(e.contains("t = 0.3000") && e.contains("fortran echo controller failing as asked"), "{e}");
    let log = read_log(&dir.join("echo.in.log"));
    let root = dir.join("deck/Test13").to_string_lossy().into_owned();
    let n_in = inf.to_string_lossy().len();
    for (k, (r, tail)) in log.iter().enumerate() {
        assert_eq!(r[0], if k == 0 { 0.0 } else { 1.0 });
        assert!(f32eq(r[1], (k + 1) as f64 * DT));
        // gfortran: records 50/51 are FAST v7's LEN_TRIM; the hidden lengths say the same.
        assert_eq!((r[49] as usize, r[50] as usize), (n_in, root.len()), "call {}", k + 1);
        assert_eq!(tail, &[n_in.to_string(), root.len().to_string(), "256".to_string()], "call {}", k + 1);
        if k > 0 {
            let prev = 0.02 + 0.01 * (k as f64 * DT);
            assert!((r[3] - prev).abs() < 1e-6 && (r[10] - prev).abs() < 1e-7, "call {}: pitch {} / {}", k + 1, r[3], r[10]);
        }
    }
    assert_eq!(log.len(), 60, "one call per step from t = DT to the failing call at t = 0.3");
}

/// A message that shows even when the test harness captures output (a skipped check must be
/// seen in CI logs).
fn loud(msg: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "\n*** {msg} ***\n");
}

/// The interface on its own: individual pitch (Ptch_Cntrl = 1), the torque-speed table records,
/// and the DTCntrl gate (the library is called only when the output time has moved on by
/// DTCntrl; every other request returns the held demands).
#[test]
fn individual_pitch_table_records_and_the_communication_interval() {
    use curvefast::control::bladed::{BladedInterface, BladedParams};
    use curvefast::output::calcouts::AllOuts;
    let dir = scratch("api");
    let Some(lib) = compile("echo_discon.c", "cc", &dir) else { return };
    let inf = dir.join("api.in");
    std::fs::write(&inf, "").unwrap();
    let spec = ControllerSpec::from_arg(&format!("{}:{}", lib.display(), inf.display()));
    let p = BladedParams { Ptch_Cntrl: 1, DTCntrl: 0.02, TLU: vec![(70.0, 0.0), (120.0, 20000.0)], Gain_OM: 2.0, ..Default::default() };
    let mut b = BladedInterface::load(&spec, p, 3, DT, &dir.join("root")).unwrap();
    let mut outs = AllOuts::new();
    // Before any outputs (t = 0) nothing is called: FAST's initial demands.
    let d = b.update().unwrap().clone();
    assert_eq!((b.calls, d.BlPitchCom.clone(), d.GenTrq, d.BrkState, d.GenState), (0, vec![0.0; 3], 0.0, 0, 1));
    for step in 1..=20 {
        let t = step as f64 * DT;
        outs.time = t;
        outs.values[0] = t;
        b.measure(&outs);
        for _ in 0..3 {
            b.update().unwrap();
        }
        // Called at t = 0.02, 0.04, ... (OnePlusEps keeps 0.02 - 0 >= 0.02 true in single precision).
        assert_eq!(b.calls, (t / 0.02 + 1e-9).floor() as u64, "t = {t}");
    }
    let s = b.swap();
    assert_eq!((s[24], s[25], s[84], s[85], s[86], s[87]), (85.0, 2.0, 70.0, 0.0, 120.0, 20000.0), "table records 25, 26, 85..88");
    assert_eq!((s[15], s[27]), (0.0, 1.0), "record 16 is 0 with a table; record 28 says individual pitch");
    assert_eq!(s[2], (20.0 * DT) as f32 - (16.0 * DT) as f32, "record 3, the interval since the last call (single precision, as FAST)");
    let t = (20.0 * DT) as f32;
    let d = b.demands();
    for k in 0..3 {
        assert_eq!(d.BlPitchCom[k], (0.01 * (k + 1) as f32 + 0.01 * t) as f64, "blade {}", k + 1);
    }
}
