//! Study cases written, run, restarted and summarised, on short runs of Test13's WindPACT
//! turbine in steady wind (the variations change results with the FAST v7 dynamics: blade mass
//! and wind speed).

use std::path::{Path, PathBuf};
use std::process::Command;

use curvefast::study::edit::column_values;
use curvefast::study::{self, Plan, Study};

mod study_support;
use study_support::{scratch, test13_study, write_study, ROOT, VARY, WIND};

const EXE: &str = env!("CARGO_BIN_EXE_curvefast");

/// The Test13 study without ADAMS output, 2 s discarded; `extra_set` goes into `[set]`.
fn study_text(extra_set: &str) -> String {
    test13_study("discard = 2.0", &format!("ADAMSPrep = 1\n{extra_set}"), WIND, VARY, "RootMyc1")
}

#[test]
fn case_deck_has_the_edits() {
    let dir = scratch("study_edits");
    let s = Study::read(&write_study(&dir, &study_text(""))).unwrap();
    let plan = Plan::new(&s);
    let case = &plan.cases[3];
    assert_eq!(plan.variants[case.variant].factor, 1.1);
    let fst = study::write_case_deck(&s, &plan, case).unwrap();
    let text = std::fs::read_to_string(&fst).unwrap();
    assert!(text.contains("\"Baseline_Blade.dat\"    BldFile(1)"), "blade names point into the case folder");
    assert!(text.contains("\"Test13_AD.ipt\"         ADFile"));
    assert!(text.lines().any(|l| l.trim_start().starts_with("6.0") && l.contains("TMax")));
    let twr = format!("\"{ROOT}/legacy_inputs/fast-v7.00.01a-certtest/Baseline_Tower.dat\"");
    assert!(text.contains(&twr), "untouched files by absolute path");
    assert!(text.contains("\"GenPwr,OoPDefl1,RootMyc1\""), "the summary's channels are added to the OutList");
    let base = std::fs::read_to_string(format!("{ROOT}/legacy_inputs/fast-v7.00.01a-certtest/Baseline_Blade.dat")).unwrap();
    let edited = std::fs::read_to_string(case.dir.join("Baseline_Blade.dat")).unwrap();
    let (b, e) = (column_values(&base, "BMassDen").unwrap(), column_values(&edited, "BMassDen").unwrap());
    assert_eq!(b.len(), 21);
    for (x, y) in b.iter().zip(&e) {
        assert!((y / (1.1 * x) - 1.0).abs() < 1e-6, "{x} -> {y}");
    }
    assert_eq!(column_values(&base, "FlpStff").unwrap(), column_values(&edited, "FlpStff").unwrap());
    let ad = std::fs::read_to_string(case.dir.join("Test13_AD.ipt")).unwrap();
    assert!(ad.contains("\"steady_14mps.hh\"") && ad.contains("/AeroData/WP_Baseline/cylinder.dat\""), "{ad}");
    let wind = std::fs::read_to_string(case.dir.join("steady_14mps.hh")).unwrap();
    assert!(wind.lines().filter(|l| !l.starts_with('!')).all(|l| l.split_whitespace().nth(1) == Some("14")));
    assert!(case.dir.join("Pitch.ipt").exists());
    // The case deck is a valid deck.
    curvefast::input::deck::Deck::load(&fst).unwrap();
}

/// Table 4.5's figures against the blade-mass variant (`[reference]`, appended to a study).
const REFERENCE: &str = "[reference]\nsource = \"Larwood (2009), table 4.5\"\nvariant = \"v1_blade_mass_x1.1\"\nchange = { AEP = 5.0, RootMyc1 = -6.6, max_tip = 1 }\nscatter = { AEP = 0.4, RootMyc1 = 1.4 }\n";

/// The numbers of the reference block's row starting with `name` in the printed summary:
/// every token that parses as a number (`±0.06` as 0.06), `-` as NaN.
fn block_row(stdout: &str, name: &str) -> Vec<f64> {
    let l = stdout.lines().find(|l| l.starts_with(&format!("  {name} "))).unwrap_or_else(|| panic!("no row {name}:\n{stdout}"));
    l[name.len() + 2..].split_whitespace().filter_map(|t| if t == "-" { Some(f64::NAN) } else { t.trim_start_matches('±').parse().ok() }).collect()
}

/// Column `name` of summary.csv's row `row` (1 = baseline).
fn csv_value(csv: &str, row: usize, name: &str) -> f64 {
    let lines: Vec<Vec<&str>> = csv.lines().map(|l| l.split(',').collect()).collect();
    let k = lines[0].iter().position(|c| *c == name).unwrap_or_else(|| panic!("no column {name}"));
    lines[row][k].parse().unwrap()
}

/// Equal, or both missing (NaN), to the printed two decimals.
fn printed(got: f64, want: f64) -> bool {
    (got.is_nan() && want.is_nan()) || (got - want).abs() <= 0.005 + 1e-9
}

#[test]
fn runs_restarts_and_summarises() {
    let dir = scratch("study_run");
    let file = write_study(&dir, &format!("{}{REFERENCE}", study_text("")));
    let run = || Command::new(EXE).args(["study", file.to_str().unwrap(), "-j", "2", "-q"]).output().unwrap();
    let o = run();
    let err = String::from_utf8_lossy(&o.stderr);
    let stdout = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(o.status.success(), "{err}\n{stdout}");
    let out = dir.join("s-runs");
    let csv = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    // One seed per speed: the block has this study's changes and the reference's figures, no
    // standard errors and no scatter here.
    assert!(stdout.contains("Larwood (2009), table 4.5: v1_blade_mass_x1.1 against the baseline"), "{stdout}");
    for (name, col, reference, scatter) in [("AEP", "AEP_change_pct", 5.0, 0.4), ("DEL RootMyc1", "DEL_RootMyc1_change_pct", -6.6, 1.4)] {
        let v = block_row(&stdout, name);
        assert_eq!(v.len(), 4, "{name}: change, reference, -, reference scatter: {v:?}");
        assert!(printed(v[0], csv_value(&csv, 2, col)) && v[1] == reference && v[2].is_nan() && v[3] == scatter, "{name}: {v:?}");
    }
    let v = block_row(&stdout, "max_tip");
    assert!(v.len() == 2 && printed(v[0], csv_value(&csv, 2, "max_tip_change_pct")) && v[1] == 1.0, "{v:?}");
    assert!(stdout.contains("one seed per speed: no seed scatter here"));
    assert!(stdout.starts_with(&std::fs::read_to_string(out.join("summary.txt")).unwrap()), "summary.txt is the printed summary");
    let rows: Vec<Vec<&str>> = csv.lines().map(|l| l.split(',').collect()).collect();
    assert_eq!(rows[0][..7], ["variant", "parameter", "factor", "cases_ok", "cases", "AEP_kWh", "AEP_change_pct"]);
    assert_eq!(rows.len(), 3);
    assert_eq!(rows[1][0], "baseline");
    assert_eq!(rows[1][3..5], ["2", "2"]);
    let aep: f64 = rows[1][5].parse().unwrap();
    assert!(aep > 1e5, "AEP of a 1.5 MW turbine in kWh: {aep}");
    let del_change: f64 = rows[2][8].parse().unwrap();
    assert!(del_change.abs() > 0.01, "10% more blade mass changes the flap DEL: {del_change}%");
    // AEP by hand from the cases' mean power (eqs. 4.7-4.9) and the tip maximum.
    let cases = std::fs::read_to_string(out.join("cases.csv")).unwrap();
    let base: Vec<Vec<&str>> = cases.lines().skip(1).map(|l| l.split(',').collect()).filter(|r: &Vec<&str>| r[1] == "baseline").collect();
    assert_eq!(base.len(), 2);
    let pts: Vec<curvefast::post::aep::PowerPoint> =
        base.iter().map(|r| curvefast::post::aep::PowerPoint { wind_speed: r[2].parse().unwrap(), power: r[5].parse().unwrap() }).collect();
    let want = curvefast::post::aep::annual_energy(&pts, 8.5, 1.0).total;
    assert!((aep / want - 1.0).abs() < 1e-5, "{aep} vs {want}");
    let tip: f64 = rows[1][9].parse().unwrap();
    let tips: Vec<f64> = base.iter().map(|r| r[6].parse().unwrap()).collect();
    assert_eq!(tip, tips.iter().cloned().fold(0.0, f64::max));
    for f in ["del_RootMyc1.svg", "del_RootMyc1.png", "aep.svg", "max_tip.png", "cases.csv", "del_speed_RootMyc1.svg", "del_speed_RootMyc1.png"] {
        assert!(out.join(f).exists(), "{f}");
    }
    // Restart: every case is finished, nothing runs again.
    let status = out.join("cases/baseline/ws8/case.json");
    let before = std::fs::metadata(&status).unwrap().modified().unwrap();
    let o = run();
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("4 of 4 cases already finished"));
    assert_eq!(std::fs::metadata(&status).unwrap().modified().unwrap(), before);
    // A lost case (interrupted run) is run again, the rest skipped.
    std::fs::remove_file(&status).unwrap();
    let o = run();
    assert!(o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("3 of 4 cases already finished"));
    assert!(status.exists());
    // --collect alone rewrites the same summary.
    let o = Command::new(EXE).args(["study", file.to_str().unwrap(), "--collect"]).output().unwrap();
    assert!(o.status.success());
    assert_eq!(std::fs::read_to_string(out.join("summary.csv")).unwrap(), csv);
}

/// Standard error over the seed sets in percent of the mean (the summary's seed scatter).
fn scatter_pct(xs: &[f64]) -> f64 {
    let k = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / k;
    100.0 * (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (k - 1.0) / k).sqrt() / mean
}

/// Standard error of the mean of `xs`.
fn std_error(xs: &[f64]) -> f64 {
    let k = xs.len() as f64;
    let mean = xs.iter().sum::<f64>() / k;
    (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (k - 1.0) / k).sqrt()
}

/// Table 4.5's block with several seeds (3 seeds of turbulence from the built-in generator, one
/// speed): every number re-derived from summary.csv, and the standard errors and the baseline's
/// scatter also from the per-case values in cases.csv (one speed: each seed set is one case, its
/// AEP proportional to its mean power and its lifetime DEL to its 1-Hz DEL).
#[test]
fn the_reference_block_with_seed_scatter() {
    let dir = scratch("study_reference");
    let wind = "speeds = [12]\nseeds = [1, 2, 3]\n[turbulence]\ngrid = [5, 5]\nsize = 84.0\nhub_height = 84.2876\ntime_step = 0.1\nduration = 20.0";
    let text = format!("{}{REFERENCE}", test13_study("discard = 2.0", "ADAMSPrep = 1", wind, VARY, "RootMyc1"));
    let file = write_study(&dir, &text);
    let o = Command::new(EXE).args(["study", file.to_str().unwrap(), "-j", "2", "-q"]).output().unwrap();
    let stdout = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(o.status.success(), "{}\n{stdout}", String::from_utf8_lossy(&o.stderr));
    let out = dir.join("s-runs");
    let csv = std::fs::read_to_string(out.join("summary.csv")).unwrap();
    assert_eq!(std::fs::read_to_string(out.join("summary.txt")).unwrap(), stdout[..stdout.find("wrote ").unwrap()], "summary.txt is the printed summary");
    let cases = std::fs::read_to_string(out.join("cases.csv")).unwrap();
    let per_case: Vec<Vec<&str>> = cases.lines().skip(1).map(|l| l.split(',').collect()).collect();
    // (mean power, 1-Hz DEL) by seed of a variant.
    let of = |v: &str| -> Vec<(f64, f64)> { per_case.iter().filter(|r| r[1] == v).map(|r| (r[5].parse().unwrap(), r[7].parse().unwrap())).collect() };
    let (b, v) = (of("baseline"), of("v1_blade_mass_x1.1"));
    assert_eq!((b.len(), v.len()), (3, 3));
    let change = |get: &dyn Fn(&(f64, f64)) -> f64| -> Vec<f64> { v.iter().zip(&b).map(|(x, y)| 100.0 * (get(x) / get(y) - 1.0)).collect() };
    for (name, col, k, reference, scatter) in [("AEP", "AEP", 0, 5.0, 0.4), ("DEL RootMyc1", "DEL_RootMyc1", 1, -6.6, 1.4)] {
        let get = |r: &(f64, f64)| if k == 0 { r.0 } else { r.1 };
        let row = block_row(&stdout, name);
        assert_eq!(row.len(), 5, "{name}: change, ±, reference, here, reference scatter: {row:?}");
        let (c, se, here) = (csv_value(&csv, 2, &format!("{col}_change_pct")), csv_value(&csv, 2, &format!("{col}_change_se")), csv_value(&csv, 1, &format!("{col}_scatter_pct")));
        assert!(printed(row[0], c) && printed(row[1], se) && row[2] == reference && printed(row[3], here) && row[4] == scatter, "{name}: {row:?} vs csv {c} ±{se}, {here}");
        // From the cases.
        assert!((se - std_error(&change(&get))).abs() < 1e-4 + 1e-3 * se, "{name}: se {se} vs cases {}", std_error(&change(&get)));
        let own: Vec<f64> = b.iter().map(get).collect();
        assert!((here - scatter_pct(&own)).abs() < 1e-4 + 1e-3 * here, "{name}: scatter {here} vs cases {}", scatter_pct(&own));
        assert!(here > 0.0 && se > 0.0, "three fields, three different results");
    }
    let row = block_row(&stdout, "max_tip");
    assert!(row.len() == 2 && printed(row[0], csv_value(&csv, 2, "max_tip_change_pct")) && row[1] == 1.0, "{row:?}");
    assert!(stdout.contains("±: standard error of the change over the seed sets"));
    // --collect prints the same block.
    let o = Command::new(EXE).args(["study", file.to_str().unwrap(), "--collect"]).output().unwrap();
    let again = String::from_utf8_lossy(&o.stdout).to_string();
    assert!(o.status.success() && again.starts_with(&stdout[..stdout.find("wrote ").unwrap()]), "{again}");
}

#[test]
fn a_value_every_case_would_refuse_stops_the_study_before_any_case_runs() {
    let dir = scratch("study_fail");
    // DT = "abc" would break every case's deck: the study is refused at its [set] line.
    let text = study_text("DT = \"abc\"");
    let file = write_study(&dir, &text);
    let o = Command::new(EXE).args(["study", file.to_str().unwrap(), "-q"]).output().unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    let line = text.lines().position(|l| l.starts_with("DT =")).unwrap() + 1;
    assert!(err.contains(&format!("s.toml:{line}: DT")) && err.contains("(real) expected, found \"abc\""), "{err}");
    assert!(!dir.join("s-runs/cases").exists(), "no case may run");
}

#[test]
fn one_case_from_the_array_index() {
    let dir = scratch("study_case");
    let file = write_study(&dir, &study_text(""));
    let o = Command::new(EXE).args(["study", file.to_str().unwrap(), "--case"]).env("AWS_BATCH_JOB_ARRAY_INDEX", "2").env_remove("SLURM_ARRAY_TASK_ID").output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(dir.join("s-runs/cases/v1_blade_mass_x1.1/ws8/case.json").exists());
    assert!(!dir.join("s-runs/cases/baseline/ws8/case.json").exists());
    // Collect with three cases missing: they are listed, exit non-zero.
    let o = Command::new(EXE).args(["study", file.to_str().unwrap(), "--collect"]).output().unwrap();
    assert!(!o.status.success());
    assert!(String::from_utf8_lossy(&o.stderr).contains("3 of 4 cases failed"));
    let o = Command::new(EXE).args(["study", file.to_str().unwrap(), "--case", "9"]).output().unwrap();
    assert!(!o.status.success());
    // Slurm scripts.
    let o = Command::new(EXE).args(["study", file.to_str().unwrap(), "--slurm"]).output().unwrap();
    assert!(o.status.success());
    let sb = std::fs::read_to_string(dir.join("s-runs/slurm/cases.sbatch")).unwrap();
    assert!(sb.contains("#SBATCH --array=0-3") && sb.contains("--case \"$SLURM_ARRAY_TASK_ID\""), "{sb}");
    assert!(dir.join("s-runs/slurm/collect.sbatch").exists() && dir.join("s-runs/slurm/submit.sh").exists());
    // The array script runs its task's case when the batch system sets the index.
    let o = Command::new("bash").arg(dir.join("s-runs/slurm/cases.sbatch")).env("SLURM_ARRAY_TASK_ID", "0").output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(dir.join("s-runs/cases/baseline/ws8/case.json").exists());
}

fn blade_study(blade: &str, fem: &str, vary: &str) -> String {
    format!(
        "base = \"{ROOT}/legacy_inputs/fast-v7.00.01a-certtest/Test13.fst\"\nblade = \"{ROOT}/examples/curvefem/{blade}\"\nfem = \"{ROOT}/examples/curvefem/{fem}\"\n[wind]\nspeeds = [8]\nsteady = true\n{vary}"
    )
}

fn freq(text: &str, name: &str) -> f64 {
    curvefast::study::edit::get_value(text, name).unwrap().parse().unwrap()
}

#[test]
fn gj_variant_goes_through_curvefem() {
    let dir = scratch("study_gj");
    let vary = "[[vary]]\nwhat = \"gj\"\nfactors = [1.2]\n";
    let s = Study::read(&write_study(&dir, &blade_study("WP_Baseline_CurveFAST_Blade.dat", "WP_Baseline.fem", vary))).unwrap();
    let plan = Plan::new(&s);
    assert_eq!(plan.cases.len(), 2);
    let mut blades = Vec::new();
    for c in &plan.cases {
        study::write_case_deck(&s, &plan, c).unwrap();
        blades.push(std::fs::read_to_string(c.dir.join("WP_Baseline_CurveFAST_Blade.dat")).unwrap());
    }
    let (b, v) = (&blades[0], &blades[1]);
    for (x, y) in column_values(b, "GJStff").unwrap().iter().zip(column_values(v, "GJStff").unwrap()) {
        assert!((y / (1.2 * x) - 1.0).abs() < 1e-6);
    }
    // The regenerated CurveFAST section: torsion frequency up by about sqrt(1.2) (uniform GJ
    // scaling of a nearly uncoupled torsion mode), bending frequencies unchanged.
    let r = freq(v, "FreqBT1") / freq(b, "FreqBT1");
    assert!((r / 1.2f64.sqrt() - 1.0).abs() < 0.01, "FreqBT1 ratio {r}");
    assert!((freq(v, "FreqBF1") / freq(b, "FreqBF1") - 1.0).abs() < 1e-3);
    assert_eq!(v.matches("NFENodes").count(), 1, "one extension section");
}

#[test]
fn sweep_variants_reshape_preswpref() {
    let dir = scratch("study_sweep");
    let vary = "[[vary]]\nwhat = \"tip_sweep\"\nfactors = [1.2]\n[[vary]]\nwhat = \"sweep_exponent\"\nfactors = [1.5]\n";
    let s = Study::read(&write_study(&dir, &blade_study("WP_Swept_CurveFAST_Blade.dat", "WP_Swept.fem", vary))).unwrap();
    let plan = Plan::new(&s);
    assert_eq!(plan.cases.len(), 3);
    let mut sweeps = Vec::new();
    for c in &plan.cases {
        study::write_case_deck(&s, &plan, c).unwrap();
        let t = std::fs::read_to_string(c.dir.join("WP_Swept_CurveFAST_Blade.dat")).unwrap();
        sweeps.push(column_values(&t, "PreswpRef").unwrap());
    }
    let n = sweeps[0].len();
    assert_eq!(sweeps[0][n - 1], 1.5);
    for k in 0..n {
        assert!((sweeps[1][k] - 1.2 * sweeps[0][k]).abs() < 1e-6, "tip sweep x 1.2 at {k}");
    }
    // Larger exponent: same start and tip, less sweep in between.
    assert!((sweeps[2][n - 1] - 1.5).abs() < 1e-9);
    assert!(sweeps[2][n - 5] < sweeps[0][n - 5] && sweeps[2][n - 5] > 0.0);
    assert!(sweeps[2].iter().zip(&sweeps[0]).all(|(a, b)| (*b == 0.0) == (*a == 0.0)));
    // Sweep variations of a straight blade are refused with the reason.
    let s = Study::read(&write_study(&dir, &blade_study("WP_Baseline_CurveFAST_Blade.dat", "WP_Baseline.fem", vary))).unwrap();
    let plan = Plan::new(&s);
    let e = study::write_case_deck(&s, &plan, &plan.cases[1]).unwrap_err().to_string();
    assert!(e.contains("s.toml:7: vary") && e.contains("no tip sweep"), "{e}");
}

#[test]
fn torsdof_line_is_added_to_a_fast_deck() {
    let dir = scratch("study_tors");
    let s = Study::read(&write_study(&dir, &study_text("TorsDOF = true"))).unwrap();
    let plan = Plan::new(&s);
    let fst = study::write_case_deck(&s, &plan, &plan.cases[0]).unwrap();
    let text = std::fs::read_to_string(&fst).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    let k = lines.iter().position(|l| l.contains("EdgeDOF")).unwrap();
    assert!(lines[k + 1].starts_with("True        TorsDOF"), "{}", lines[k + 1]);
    let p = curvefast::input::fst::PrimaryFile::read(&fst).unwrap();
    assert!(p.TorsDOF);
}

#[test]
fn one_missing_wind_file_stops_the_study_before_any_case_runs() {
    let dir = scratch("study_partial");
    let text = format!(
        "base = \"{ROOT}/legacy_inputs/fast-v7.00.01a-certtest/Test13.fst\"\n[set]\nADAMSPrep = 1\nTMax = 3.0\nTStart = 0.0\n[wind]\nspeeds = [12, 14]\nfiles = \"{ROOT}/legacy_inputs/fast-v7.00.01a-certtest/Wind/WP_Baseline/84m_{{speed}}mps\"\n"
    );
    let file = write_study(&dir, &text);
    let o = Command::new(EXE).args(["study", file.to_str().unwrap(), "-q"]).output().unwrap();
    assert!(!o.status.success());
    let err = String::from_utf8_lossy(&o.stderr);
    // 84m_12mps exists, 84m_14mps does not: named at the files line before anything runs.
    assert!(err.contains("s.toml:8: files") && err.contains("84m_14mps") && err.contains("14 m/s"), "{err}");
    assert!(!dir.join("s-runs/cases").exists(), "no case may run");
}

#[test]
fn swept_blade_modes_are_tracked_across_variants() {
    // Tracked by MAC against the baseline blade's modes, the swept Curve1500's T1 (5.43 Hz)
    // must fall and rise with GJ, by about the square root of the factor.
    let dir = scratch("study_track");
    let text = format!(
        "base = \"{ROOT}/examples/curve1500/Curve1500.fst\"\nfem = \"{ROOT}/examples/curve1500/Curve1500_Swept.fem\"\n[wind]\nspeeds = [8]\nsteady = true\n[[vary]]\nwhat = \"gj\"\nfactors = [0.8, 1.2]\n"
    );
    let s = Study::read(&write_study(&dir, &text)).unwrap();
    let plan = Plan::new(&s);
    let mut t1 = Vec::new();
    for c in &plan.cases {
        study::write_case_deck(&s, &plan, c).unwrap();
        t1.push(freq(&std::fs::read_to_string(c.dir.join("Curve1500_Swept_CurveFAST_Blade.dat")).unwrap(), "FreqBT1"));
    }
    assert!(t1[1] < t1[0] && t1[0] < t1[2], "T1 for GJ x 1, 0.8, 1.2: {t1:?}");
    assert!((t1[1] / t1[0] - 1.0).abs() < 0.15 && (t1[2] / t1[0] - 1.0).abs() < 0.15, "{t1:?}");
}

#[test]
fn tracked_t1_keeps_the_unit_tip_twist() {
    // With the sweep exponent x 1.2 the swept Curve1500's T1 (5.47 Hz) is "coupled" and
    // CurveFEM's own pick for T1 is another mode: the tracked mode must still be written with
    // the torsion role's scale, a tip twist of +1 rad about the tip element's axis.
    use curvefast::fem::{assembly::frames, io};
    let dir = scratch("study_track_scale");
    let fem = format!("{ROOT}/examples/curve1500/Curve1500_Swept.fem");
    let text = format!(
        "base = \"{ROOT}/examples/curve1500/Curve1500.fst\"\nfem = \"{fem}\"\n[wind]\nspeeds = [8]\nsteady = true\n[[vary]]\nwhat = \"sweep_exponent\"\nfactors = [1.2]\n"
    );
    let s = Study::read(&write_study(&dir, &text)).unwrap();
    let plan = Plan::new(&s);
    let case = plan.cases.iter().find(|c| c.variant != 0).unwrap();
    study::write_case_deck(&s, &plan, case).unwrap();
    let blade_path = case.dir.join("Curve1500_Swept_CurveFAST_Blade.dat");
    let text = std::fs::read_to_string(&blade_path).unwrap();
    let tip: Vec<f64> = text.lines().rev().find(|l| !l.trim().is_empty()).unwrap().split_whitespace().map(|v| v.parse().unwrap()).collect();
    assert_eq!(tip.len(), 25, "the last line is the tip row");
    let mut input = io::read_input(Path::new(&fem)).unwrap();
    input.BldFile = blade_path.clone();
    let blade = curvefast::input::blade::BladeFile::read(&blade_path).unwrap();
    let model = io::build_model(&input, &blade).unwrap();
    let f = frames(&model).unwrap();
    let k = model.elements.iter().position(|e| e.b == model.tip).unwrap();
    let twist = f[k].axis().dot(&nalgebra::Vector3::new(tip[22], tip[23], tip[24]));
    assert!((twist - 1.0).abs() < 1e-5, "T1 tip twist {twist} rad, tip row {:?}", &tip[19..]);
}

/// `--case N` (a job-array task) checks only its own case: a task must not fail, nor pay for
/// checking every case, because of another task's input. The whole study is checked once, by
/// the run of all cases and by `--slurm` before it writes the scripts.
#[test]
fn a_single_case_checks_only_itself() {
    let dir = scratch("study_case_own");
    let text = format!(
        "base = \"{ROOT}/legacy_inputs/fast-v7.00.01a-certtest/Test13.fst\"\n[set]\nADAMSPrep = 1\nTMax = 1.0\nTStart = 0.0\n[wind]\nspeeds = [12, 14]\nfiles = \"{ROOT}/legacy_inputs/fast-v7.00.01a-certtest/Wind/WP_Baseline/84m_{{speed}}mps\"\n"
    );
    let file = write_study(&dir, &text);
    // Case 0 (12 m/s) has its wind file: it runs although case 1's is missing.
    let o = Command::new(EXE).args(["study", file.to_str().unwrap(), "--case", "0"]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(dir.join("s-runs/cases/baseline/ws12/case.json").exists());
    // Case 1 fails on its own missing file, naming it.
    let o = Command::new(EXE).args(["study", file.to_str().unwrap(), "--case", "1"]).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("case 1 failed") && err.contains("84m_14mps"), "{err}");
    // --slurm checks the whole study first and writes no scripts.
    let o = Command::new(EXE).args(["study", file.to_str().unwrap(), "--slurm"]).output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success() && err.contains("84m_14mps"), "{err}");
    assert!(!dir.join("s-runs/slurm/cases.sbatch").exists());
}

/// SIGTERM stops a study as it stops a single run: the running case stops after its step with
/// its whole rows renamed into place and is recorded as unfinished, no other case starts, a
/// message says what happened, and the exit status is 143.
#[test]
fn sigterm_stops_a_study_cleanly() {
    use std::process::Stdio;
    use std::time::{Duration, Instant};
    let dir = scratch("study_sigterm");
    let text = study_text("").replace("TMax = 6.0", "TMax = 400.0");
    let file = write_study(&dir, &text);
    let child = Command::new(EXE).args(["study", file.to_str().unwrap(), "-j", "1", "-q"]).stdout(Stdio::null()).stderr(Stdio::piped()).spawn().unwrap();
    let cases = dir.join("s-runs/cases");
    let t0 = Instant::now();
    let running = loop {
        let found = walk(&cases).into_iter().find(|p| p.to_string_lossy().ends_with(".out.partial") && std::fs::metadata(p).is_ok_and(|m| m.len() > 4000));
        if let Some(p) = found {
            break p;
        }
        assert!(t0.elapsed() < Duration::from_secs(120), "no case started");
        std::thread::sleep(Duration::from_millis(20));
    };
    assert!(Command::new("kill").arg("-TERM").arg(child.id().to_string()).status().unwrap().success());
    let o = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(143), "{err}");
    assert!(err.contains("study stopped by SIGTERM") && err.contains("1 stopped part-way") && err.contains("3 not started"), "{err}");
    assert!(err.contains("interrupted by SIGTERM") && err.contains("rows kept in"), "{err}");
    // The stopped case: whole rows under the final name, no partial file, not finished.
    let out = PathBuf::from(running.to_string_lossy().trim_end_matches(".partial"));
    let body = std::fs::read(&out).unwrap();
    assert!(body.len() > 4000 && body.ends_with(b"\n") && !running.exists(), "{}", out.display());
    let s = Study::read(&file).unwrap();
    let plan = Plan::new(&s);
    assert!(plan.cases.iter().all(|c| !study::is_finished(&s, &plan, c)));
    let status = std::fs::read_to_string(out.parent().unwrap().join("case.json")).unwrap();
    assert!(status.contains("interrupted by SIGTERM"), "{status}");
    assert!(walk(&cases).iter().filter(|p| p.extension().is_some_and(|e| e == "out")).count() == 1, "other cases started");
    assert!(!dir.join("s-runs/summary.csv").exists());
}

fn walk(d: &Path) -> Vec<PathBuf> {
    let mut v = Vec::new();
    if let Ok(rd) = std::fs::read_dir(d) {
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                v.extend(walk(&p));
            } else {
                v.push(p);
            }
        }
    }
    v
}
