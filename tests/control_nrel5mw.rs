//! The NREL 5 MW deck (old-NWTC/FAST 06d00dac, CertTest/5MWTestCases/NRELOffshrBsline5MW_Onshore)
//! driven by real Bladed-style controllers: its own DISCON.f90 compiled here with gfortran, and
//! ROSCO's libdiscon.so from the PyPI package `rosco` with ROSCO's NREL-5MW DISCON.IN.
//!
//! Neither the deck nor DISCON.f90 nor ROSCO's DISCON.IN may live in this repository (fetched
//! files); they are looked up under shared/ (CI: ../shared beside the clone; locally
//! /work/shared, or `CURVEFAST_SHARED`):
//!   shared/legacy/fast-v7.02-nrel5mw/                 the Onshore folder as published (the .fst, .dat, .ipt,
//!                                   AeroData/, DISCON.f90)
//!   shared/rosco/NREL-5MW/          DISCON.IN and Cp_Ct_Cq.NREL5MW.txt of NREL/ROSCO's
//!                                   Examples/Test_Cases/NREL-5MW
//! Where they are absent the tests say so loudly and check nothing else.
//!
//! The deck is run unchanged but for its wind file (it names an unpublished file on an L:
//! drive): a steady hub-height wind written here, and TMax = 60 s.

use std::path::{Path, PathBuf};
use std::process::Command;

use curvefast::control::bladed::ControllerSpec;
use curvefast::output::out_file::OutFile;
use curvefast::sim::driver::{run_deck, RunOptions};

const DECK: &str = "NRELOffshrBsline5MW_Onshore.fst";
const AD: &str = "NRELOffshrBsline5MW_AeroDyn.ipt";

/// `rel` below shared/ (curvefast::shared_data), said loudly where it is absent.
fn find(rel: &str) -> Option<PathBuf> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let hit = curvefast::shared_data::find(root, rel);
    if hit.is_none() {
        let looked = curvefast::shared_data::looked_for(root, rel);
        loud(&format!("shared/{rel} NOT FOUND (looked in {looked:?}): this NREL 5 MW controller check is SKIPPED"));
    }
    hit
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        if e.path().is_dir() {
            copy_dir(&e.path(), &to.join(e.file_name()));
        } else {
            std::fs::copy(e.path(), to.join(e.file_name())).unwrap();
        }
    }
}

/// The deck in a scratch folder with a steady `wind` m/s hub-height wind and TMax = 60 s.
fn deck(src: &Path, name: &str, wind: f64) -> PathBuf {
    let hh = format!("! steady wind\n! t V dir vz hsh vsh lvsh gust\n0.0 {wind} 0 0 0 0 0 0\n9999.9 {wind} 0 0 0 0 0 0\n");
    deck_with(src, name, &hh, 60.0)
}

/// The deck in a scratch folder with the hub-height wind file `hh` (its text) and TMax.
fn deck_with(src: &Path, name: &str, hh: &str, tmax: f64) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join("control_nrel5mw").join(name);
    let _ = std::fs::remove_dir_all(&d);
    copy_dir(src, &d);
    std::fs::write(d.join("wind.hh"), hh).unwrap();
    let ad = std::fs::read_to_string(d.join(AD)).unwrap();
    let ad: Vec<String> = ad.lines().map(|l| if l.contains("WindFile") { "\"wind.hh\"   WindFile - steady wind".to_string() } else { l.to_string() }).collect();
    std::fs::write(d.join(AD), ad.join("\r\n") + "\r\n").unwrap();
    let fst = std::fs::read_to_string(d.join(DECK)).unwrap();
    let fst: Vec<String> = fst.lines().map(|l| if l.split_whitespace().nth(1) == Some("TMax") { format!("  {tmax:.1}      TMax        - Total run time (s)") } else { l.to_string() }).collect();
    std::fs::write(d.join(DECK), fst.join("\r\n") + "\r\n").unwrap();
    d.join(DECK)
}

fn run(deck: &Path, spec: ControllerSpec) -> OutFile {
    let o = run_deck(deck, &RunOptions { keep_series: true, controller: Some(spec), ..Default::default() }).unwrap_or_else(|e| panic!("{}: {e}", deck.display()));
    o.series.unwrap()
}

/// Mean of a channel over the last 20 s.
fn tail_mean(o: &OutFile, ch: &str) -> f64 {
    let i = o.names.iter().position(|n| n.eq_ignore_ascii_case(ch)).unwrap_or_else(|| panic!("no {ch}"));
    let (t, v) = (&o.columns[0], &o.columns[i]);
    let xs: Vec<f64> = t.iter().zip(v).filter(|(t, _)| **t >= 40.0).map(|(_, v)| *v).collect();
    xs.iter().sum::<f64>() / xs.len() as f64
}

/// DISCON.f90 of the deck folder compiled by the library's `compile_discon` into its own
/// folder per test (the tests run in parallel); skipped loudly without gfortran.
fn discon_lib(deck_dir: &Path, tag: &str) -> Option<PathBuf> {
    let out = Path::new(env!("CARGO_TARGET_TMPDIR")).join("control_nrel5mw").join(tag);
    match curvefast::sim::nrel5mw::compile_discon(deck_dir, &out) {
        Ok(lib) => Some(lib),
        Err(why) if why.starts_with("gfortran not found") => {
            loud(&format!("{why}: the NREL 5 MW DISCON check is SKIPPED"));
            None
        }
        Err(why) => panic!("{why}"),
    }
}

#[test]
fn nrel5mw_with_its_discon_reaches_rated_power_at_12_and_stays_below_at_8() {
    let Some(src) = find("legacy/fast-v7.02-nrel5mw") else { return };
    let Some(lib) = discon_lib(&src, "rated") else { return };
    let spec = ControllerSpec::from_arg(&lib.to_string_lossy());
    let o = run(&deck(&src, "discon12", 12.0), spec.clone());
    let (p, pitch) = (tail_mean(&o, "GenPwr"), tail_mean(&o, "BldPitch1"));
    assert!((p - 5000.0).abs() < 50.0, "12 m/s: GenPwr {p} kW, rated 5000");
    assert!(pitch > 2.0, "12 m/s: pitched to regulate ({pitch} deg)");
    let o = run(&deck(&src, "discon8", 8.0), spec);
    let (p, pitch) = (tail_mean(&o, "GenPwr"), tail_mean(&o, "BldPitch1"));
    assert!(p > 1000.0 && p < 3000.0, "8 m/s: GenPwr {p} kW");
    assert!(pitch.abs() < 0.1, "8 m/s: below rated the pitch stays at 0 ({pitch} deg)");
}

#[test]
fn nrel5mw_with_rosco_from_pypi_reaches_rated_power_at_12() {
    let Some(src) = find("legacy/fast-v7.02-nrel5mw") else { return };
    let Some(infile) = find("rosco/NREL-5MW/DISCON.IN") else { return };
    let lib = std::env::var("ROSCO_LIB").ok().map(PathBuf::from).or_else(|| {
        let o = Command::new("python3").args(["-c", "import importlib.util, os; s = importlib.util.find_spec('rosco'); print(os.path.join(s.submodule_search_locations[0], 'lib', 'libdiscon.so'))"]).output().ok()?;
        o.status.success().then(|| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()))
    });
    let Some(lib) = lib.filter(|l| l.is_file()) else {
        loud(&format!("ROSCO's libdiscon.so NOT FOUND (pip install rosco, or set ROSCO_LIB): the ROSCO check is SKIPPED"));
        return;
    };
    let spec = ControllerSpec::from_arg(&format!("{}:{}", lib.display(), infile.display()));
    let o = run(&deck(&src, "rosco12", 12.0), spec);
    let p = tail_mean(&o, "GenPwr");
    assert!(p > 0.97 * 5000.0 && p < 1.02 * 5000.0, "ROSCO 12 m/s: GenPwr {p} kW, rated 5000");
}

/// FAST v7.02 + the same DISCON built from source (regression/fast-v7.02-nrel5mw-discon/): a
/// steady 12 m/s, a steady 8 m/s and a gust with shear and direction change, 90 s each, every
/// channel within 1% RMS / 5% max of its range. FAST prints its single-precision time to the
/// millisecond (15.012 for 15.0125), so rows are matched within 1.1 ms; the azimuth is compared
/// modulo 360 deg (a hair's difference at the wrap is not a 360 deg error).
#[test]
fn nrel5mw_with_its_discon_matches_fast_v702_with_the_same_discon() {
    use curvefast::post::compare::{compare, CompareOptions};
    let Some(src) = find("legacy/fast-v7.02-nrel5mw") else { return };
    let Some(lib) = discon_lib(&src, "fast702") else { return };
    let refs = Path::new(env!("CARGO_MANIFEST_DIR")).join("regression/fast-v7.02-nrel5mw-discon");
    let winds = Path::new(env!("CARGO_MANIFEST_DIR")).join("regression/fast-v7.02-nrel5mw/inputs");
    let mut report = Vec::new();
    let mut all = true;
    for case in ["steady12", "steady8", "gust"] {
        // The wind files are the built-in-controller references' own (the same three cases).
        let hh = std::fs::read_to_string(winds.join(format!("{case}.hh"))).unwrap();
        let deck = deck_with(&src, &format!("fast702_{case}"), &hh, 90.0);
        let mut new = run(&deck, ControllerSpec::from_arg(&lib.to_string_lossy()));
        let reference = OutFile::read(&refs.join(format!("{case}.out"))).unwrap();
        let ia = |o: &OutFile| o.names.iter().position(|n| n == "Azimuth");
        if let (Some(ri), Some(ni)) = (ia(&reference), ia(&new)) {
            // Put the new azimuth on the reference's branch at the same time.
            let (rt, nt) = (reference.columns[0].clone(), new.columns[0].clone());
            let mut j = 0;
            for (k, t) in nt.iter().enumerate() {
                while j + 1 < rt.len() && rt[j + 1] <= *t + 1.1e-3 {
                    j += 1;
                }
                let r = reference.columns[ri][j];
                let v = new.columns[ni][k];
                new.columns[ni][k] = r + (v - r + 180.0).rem_euclid(360.0) - 180.0;
            }
        }
        let c = compare(&reference, &new, &CompareOptions { time_tol: 1.1e-3, ..Default::default() });
        assert!(c.time.samples == reference.columns[0].len(), "{case}: {} of {} reference rows matched", c.time.samples, reference.columns[0].len());
        all &= c.passed();
        report.push(format!("{case}: {}", c.summary()));
        for w in c.worst().iter().take(3) {
            report.push(format!("    {:<10} RMS {:.3}% max {:.3}%", w.name, 100.0 * w.rms_rel, 100.0 * w.max_rel));
        }
    }
    eprintln!("{}", report.join("\n"));
    assert!(all, "{}", report.join("\n"));
}

/// A message that shows even when the test harness captures output (a skipped check must be
/// seen in CI logs).
fn loud(msg: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "\n*** {msg} ***\n");
}
