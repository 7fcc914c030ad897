//! Crunch statistics and DELs on a CertTest reference `.out`, checked against NREL Crunch's own
//! `.sts` for that file and against an independent computation written here.

use std::path::PathBuf;

use curvefast::output::out_file::OutFile;
use curvefast::post::crunch::{crunch, CrunchOptions};

fn reference(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("regression/fast-v7.00.01a").join(name)
}

/// Crunch's Test10.sts: every channel's min, mean, max, range, std, skewness, kurtosis and
/// mean-crossing frequency, printed to 4 digits.
#[test]
fn statistics_match_crunch_sts() {
    let out = OutFile::read(&reference("Test10.out")).unwrap();
    let sts = std::fs::read(reference("Test10.sts")).unwrap();
    let sts: String = sts.iter().map(|&b| b as char).collect();
    let r = crunch(&out, &CrunchOptions::default()).unwrap();
    let mut checked = 0;
    for line in sts.lines().skip(9) {
        let f: Vec<&str> = line.split_whitespace().collect();
        if f.len() < 10 || f[0] == "Time" {
            continue;
        }
        let c = &r.channels[f[0]];
        let v: Vec<f64> = f[2..10].iter().map(|s| s.parse().unwrap()).collect();
        let s = &c.stats;
        let ours = [s.min, s.mean, s.max, s.max_range, s.std, s.skewness, s.kurtosis, s.mean_cross_freq];
        for (k, (a, b)) in ours.iter().zip(&v).enumerate() {
            // 4 significant digits, plus the float noise of Crunch's single precision on
            // near-zero means and higher moments.
            let tol = 6e-4 * b.abs() + if k >= 5 { 2e-3 } else { 1e-6 * s.max_range.max(1e-12) };
            assert!((a - b).abs() <= tol, "{} column {k}: ours {a}, Crunch {b}", f[0]);
        }
        checked += 1;
    }
    assert_eq!(checked, out.channel_names().len());
}

/// Rainflow by a different formulation (repeatedly removing the first interior range that is
/// no larger than both neighbours, then the residual as half cycles), for the DEL cross-check.
fn independent_del(x: &[f64], m: f64, n_eq: f64) -> f64 {
    let mut tp: Vec<f64> = Vec::new();
    for &v in x {
        if tp.last() == Some(&v) {
            continue;
        }
        if tp.len() >= 2 {
            let n = tp.len();
            if (tp[n - 1] - tp[n - 2]) * (v - tp[n - 1]) > 0.0 {
                tp[n - 1] = v;
                continue;
            }
        }
        tp.push(v);
    }
    let mut damage = 0.0;
    // ASTM: a range Y = |b - a| is a full cycle when the following range X = |c - b| >= Y and Y
    // does not contain the starting point; with the start, Y is a half cycle.
    let mut s: Vec<f64> = Vec::new();
    for &p in &tp {
        s.push(p);
        loop {
            let n = s.len();
            if n < 3 {
                break;
            }
            let y = (s[n - 2] - s[n - 3]).abs();
            let xr = (s[n - 1] - s[n - 2]).abs();
            if xr < y {
                break;
            }
            if n == 3 {
                damage += 0.5 * y.powf(m);
                s.drain(0..1);
            } else {
                damage += y.powf(m);
                s.drain(n - 3..n - 1);
            }
        }
    }
    for w in s.windows(2) {
        damage += 0.5 * (w[1] - w[0]).abs().powf(m);
    }
    (damage / n_eq).powf(1.0 / m)
}

#[test]
fn del_matches_independent_computation() {
    let out = OutFile::read(&reference("Test13.out")).unwrap();
    let opts = CrunchOptions { wohler: vec![4.0, 10.0], ..Default::default() };
    let r = crunch(&out, &opts).unwrap();
    let t = out.time();
    let duration = t[t.len() - 1] - t[0];
    for name in ["RootMyc1", "RootMxc1", "TwrBsMyt", "LSSTipMya"] {
        let Some(x) = out.column(name) else { continue };
        let c = &r.channels[name];
        for &(m, d) in &c.del {
            let e = independent_del(x, m, duration);
            assert!((d - e).abs() <= 1e-9 * e.abs(), "{name} m={m}: {d} vs {e}");
            assert!(d > 0.0 && d <= c.stats.max_range * 1.0001 * (out.rows() as f64).powf(1.0 / m));
        }
    }
}

#[test]
fn crunch_json_cli() {
    let exe = env!("CARGO_BIN_EXE_curvefast");
    let o = std::process::Command::new(exe)
        .args(["crunch", reference("Test10.out").to_str().unwrap(), "--wohler", "4,10", "--json"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let f = &j["files"][0];
    assert!((f["duration_s"].as_f64().unwrap() - 20.0).abs() < 1e-9);
    let ch = &f["channels"]["RootMOoP1"];
    for k in ["mean", "std", "min", "max"] {
        assert!(ch[k].is_number(), "{k}");
    }
    assert!(ch["del"]["4"].as_f64().unwrap() > 0.0 && ch["del"]["10"].as_f64().unwrap() > 0.0);
    let bad = std::process::Command::new(exe).args(["crunch", "/nonexistent.out"]).output().unwrap();
    assert!(!bad.status.success());
}

#[test]
fn aep_cli_hand_calculation() {
    let exe = env!("CARGO_BIN_EXE_curvefast");
    let o = std::process::Command::new(exe)
        .args(["aep", "5:100", "7:300", "9:600", "--vave", "8.5", "--json"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let f = |v: f64| 1.0 - (-std::f64::consts::PI / 4.0 * (v / 8.5f64).powi(2)).exp();
    let expect = 8760.0 * (100.0 * (f(5.0) - f(4.0)) + 300.0 * (f(7.0) - f(5.0)) + 600.0 * (f(9.0) - f(7.0)));
    assert!((j["aep"].as_f64().unwrap() - expect).abs() < 1e-6 * expect);
}
