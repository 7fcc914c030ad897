//! `curvefast regress [--tests 01,10,..] [--json]`: the CertTest scoreboard. Every
//! time-domain CertTest deck (01-13, 15-17) runs unchanged from a scratch copy of
//! legacy_inputs/ and every channel is compared with FAST v7.00.01a's own output in
//! regression/fast-v7.00.01a/. Per test: the worst normalised error (RMS and maximum of the
//! difference over the reference channel's range) and its channel. The exit code is non-zero
//! when a test cannot run or some channel passes its tolerance: 1% RMS / 5% max, or 2% / 10%
//! for the channels of Tests 07-09 that the ensemble classification in
//! regression/chaotic-channels.tsv lists as chaotic (post::tolerance). Test14 (AnalMode 2) is
//! linearized instead and its MBC3 eigenanalysis scored against FAST's `Test14.eig`: the worst
//! relative natural-frequency error and its mode, pass at 0.5% (lin::score).
//!
//! `--ensemble N` runs each test N + 1 times instead, member k from an initial state perturbed
//! by k x 1e-6 rad of azimuth (sim::ensemble), and reports how the members score against the reference and
//! how far they land from each other: which channels are chaotic, and how close a faithful port
//! can be expected to get on them. The exit code is that of the unperturbed runs.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use curvefast::lin::score::{read_eig_reference, score_frequencies, FreqScore, FREQ_TOLERANCE};
use curvefast::output::out_file::OutFile;
use curvefast::post::compare::{compare, CompareOptions};
use curvefast::post::tolerance::{judge, Classification, CHAOTIC_THRESHOLD, LOOSENED_TESTS};
use curvefast::sim::driver::{run_deck, RunOptions};
use curvefast::sim::ensemble::{run_ensemble, Ensemble, EnsembleOptions, PerturbWhat, Spread, Worst};

#[derive(clap::Args)]
pub struct Args {
    /// Comma-separated test numbers (default: every time-domain test, 01-13 and 15-17).
    #[arg(long, value_delimiter = ',')]
    pub tests: Vec<String>,
    /// Print the scoreboard as JSON.
    #[arg(long)]
    pub json: bool,
    /// The project root holding legacy_inputs/ and regression/ (default: the current
    /// directory, then the source tree this program was built from).
    #[arg(long)]
    pub root: Option<PathBuf>,
    /// Run each test N + 1 times, member k = 1..N from an initial state perturbed by
    /// k x --scale, and report the spread (sim::ensemble).
    #[arg(long, value_name = "N")]
    pub ensemble: Option<usize>,
    /// What the ensemble members perturb: the initial azimuth (by k x --scale rad) or the
    /// initial rotor speed (by k x --scale relatively).
    #[arg(long, value_enum, default_value = "azimuth", requires = "ensemble")]
    pub perturb: Perturb,
    /// The ensemble's perturbation step.
    #[arg(long, default_value_t = 1e-6, requires = "ensemble")]
    pub scale: f64,
    /// Channels whose median member-vs-member RMS exceeds this fraction of range are listed as
    /// chaotic.
    #[arg(long, default_value_t = 1e-3, requires = "ensemble")]
    pub chaotic: f64,
    /// With --ensemble: write the chaotic channels (Tests 07-09 only) to this file, the
    /// classification the scoreboard reads (regression/chaotic-channels.tsv).
    #[arg(long, value_name = "FILE", requires = "ensemble")]
    pub write_classification: Option<PathBuf>,
    /// The chaotic-channel classification to apply (default: ROOT/regression/chaotic-channels.tsv).
    #[arg(long, value_name = "FILE")]
    pub classification: Option<PathBuf>,
}

/// Where the scoreboard's classification lives, relative to the project root.
const CLASSIFICATION: &str = "regression/chaotic-channels.tsv";

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum Perturb {
    RotSpeed,
    Azimuth,
}

const TIME_DOMAIN: [u32; 16] = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 15, 16, 17];
/// The linearization CertTest, scored on its eigenanalysis.
const LINEARIZATION: u32 = 14;
/// The scoreboard's default: every CertTest, in order.
const ALL_TESTS: [u32; 17] = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17];

#[derive(Debug, serde::Serialize)]
struct TestScore {
    test: String,
    status: String,
    message: Option<String>,
    rms: Option<f64>,
    rms_channel: Option<String>,
    max: Option<f64>,
    max_channel: Option<String>,
    channels: usize,
    wall_s: Option<f64>,
    /// Channels held to 2% RMS / 10% max (chaotic in the classification).
    loosened: Vec<String>,
    /// Channels beyond their tolerance.
    failing: Vec<String>,
    /// Test14: the eigenanalysis against FAST's `Test14.eig`.
    frequencies: Option<FreqScore>,
}

impl TestScore {
    fn new(test: &str) -> TestScore {
        TestScore { test: test.to_string(), status: String::new(), message: None, rms: None, rms_channel: None, max: None, max_channel: None, channels: 0, wall_s: None, loosened: Vec::new(), failing: Vec::new(), frequencies: None }
    }

    /// Takes a [`Scored`] comparison; returns whether it passed.
    fn take_score(&mut self, sc: Scored) -> bool {
        self.status = if sc.pass { "pass".into() } else { "fail".into() };
        (self.rms, self.rms_channel, self.max, self.max_channel, self.channels) = (Some(sc.rms), Some(sc.rms_channel), Some(sc.max), Some(sc.max_channel), sc.channels);
        (self.loosened, self.failing) = (sc.loosened, sc.failing);
        sc.pass
    }

    /// The scoreboard row (`label`: the test name as padded for the table), then the channels
    /// held to the chaotic rule and those beyond their tolerance.
    fn print(&self, label: &str) {
        if let Some(f) = &self.frequencies {
            outln!(
                "{label} {:<5}  freq {:>8.4}% (mode {} {}: {:.5} Hz vs {:.5})  {} modes, tolerance {}%",
                self.status,
                100.0 * f.worst,
                f.mode,
                f.mode_name,
                f.ours_hz,
                f.reference_hz,
                f.modes,
                100.0 * FREQ_TOLERANCE
            );
            return;
        }
        match (self.rms, self.max) {
            (Some(r), Some(m)) => outln!(
                "{label} {:<5}  RMS {:>8.4}% ({})  max {:>8.4}% ({})  {} channels",
                self.status,
                100.0 * r,
                self.rms_channel.as_deref().unwrap_or(""),
                100.0 * m,
                self.max_channel.as_deref().unwrap_or(""),
                self.channels
            ),
            _ => outln!("{}  {:<5}  {}", self.test, self.status, self.message.as_deref().unwrap_or("")),
        }
        if !self.loosened.is_empty() {
            outln!("        2% RMS / 10% max (chaotic): {}", self.loosened.join(", "));
        }
        if !self.failing.is_empty() {
            outln!("        beyond tolerance: {}", self.failing.join(", "));
        }
    }
}

/// A test's score with the tolerance rule applied.
struct Scored {
    rms: f64,
    rms_channel: String,
    max: f64,
    max_channel: String,
    channels: usize,
    pass: bool,
    loosened: Vec<String>,
    failing: Vec<String>,
}

/// Worst normalised RMS and maximum errors over the channels (post::compare, the default
/// range floors), judged channel by channel with the tolerance rule (post::tolerance).
fn score(reference: &Path, new: &Path, test: u32, rule: &Classification) -> Result<Scored, String> {
    score_with(reference, new, test, rule, &CompareOptions::default())
}

/// [`score`] with the comparison's options (e.g. a time tolerance for decimated references).
fn score_with(reference: &Path, new: &Path, test: u32, rule: &Classification, opts: &CompareOptions) -> Result<Scored, String> {
    let r = OutFile::read(reference).map_err(|e| e.to_string())?;
    let n = OutFile::read(new).map_err(|e| e.to_string())?;
    let c = compare(&r, &n, opts);
    let rows = r.columns.first().map_or(0, Vec::len);
    if opts.time_tol > CompareOptions::default().time_tol && c.time.samples != rows {
        // A decimated reference: every one of its rows must have found its sample.
        return Err(format!("{} of {rows} reference rows matched in {}", c.time.samples, new.display()));
    }
    if !c.problems.is_empty() || !c.missing.is_empty() {
        let mut why = c.problems.clone();
        if !c.missing.is_empty() {
            why.push(format!("missing channels: {}", c.missing.join(", ")));
        }
        return Err(why.join("; "));
    }
    let w = Worst::of(&c);
    let v = judge(&c, test, rule);
    Ok(Scored {
        rms: w.rms,
        rms_channel: w.rms_channel,
        max: w.max,
        max_channel: w.max_channel,
        channels: c.channels.len(),
        pass: v.pass,
        loosened: v.loosened.iter().map(|ch| ch.name.clone()).collect(),
        failing: v.failing.iter().map(|ch| ch.name.clone()).collect(),
    })
}

/// The classification to apply: --classification, else ROOT/regression/chaotic-channels.tsv;
/// without one every channel is held to 1% / 5% (with a warning).
fn load_rule(args: &Args, root: &Path) -> curvefast::Result<Classification> {
    let path = args.classification.clone().unwrap_or_else(|| root.join(CLASSIFICATION));
    if args.classification.is_none() && !path.exists() {
        log::warn!("{} not found: every channel is held to 1% RMS / 5% max", path.display());
        return Ok(Classification::default());
    }
    Classification::read(&path)
}

fn project_root(arg: &Option<PathBuf>) -> Result<PathBuf, String> {
    let candidates: Vec<PathBuf> = match arg {
        Some(r) => vec![r.clone()],
        None => vec![std::env::current_dir().unwrap_or_default(), PathBuf::from(env!("CARGO_MANIFEST_DIR"))],
    };
    candidates
        .into_iter()
        .find(|r| r.join("legacy_inputs/fast-v7.00.01a-certtest").is_dir() && r.join("regression/fast-v7.00.01a").is_dir())
        .ok_or_else(|| "cannot find legacy_inputs/fast-v7.00.01a-certtest and regression/fast-v7.00.01a (use --root)".to_string())
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    let root = project_root(&args.root).map_err(curvefast::Error::Unsupported)?;
    let decks = root.join("legacy_inputs/fast-v7.00.01a-certtest");
    let refs = root.join("regression/fast-v7.00.01a");
    let tests: Vec<u32> = if args.tests.is_empty() && args.ensemble.is_some() {
        TIME_DOMAIN.to_vec()
    } else if args.tests.is_empty() {
        ALL_TESTS.to_vec()
    } else {
        let mut v = Vec::new();
        for t in &args.tests {
            let n: u32 = t.trim().parse().map_err(|_| curvefast::Error::Unsupported(format!("--tests: \"{t}\" is not a test number")))?;
            if !(1..=17).contains(&n) {
                return Err(curvefast::Error::Unsupported(format!("--tests: there is no CertTest {n} (01-17)")));
            }
            v.push(n);
        }
        v
    };
    let scratch = std::env::temp_dir().join(format!("curvefast-regress-{}", std::process::id()));
    curvefast::input::paths::copy_tree(&decks, &scratch).map_err(|e| curvefast::Error::io(&scratch, e))?;
    if let Some(members) = args.ensemble {
        let what = match args.perturb {
            Perturb::RotSpeed => PerturbWhat::RotSpeed,
            Perturb::Azimuth => PerturbWhat::Azimuth,
        };
        if !(args.scale.is_finite() && args.scale > 0.0) || members == 0 {
            return Err(curvefast::Error::Unsupported(format!("--ensemble {members} --scale {}: need N >= 1 and a positive scale", args.scale)));
        }
        if tests.contains(&LINEARIZATION) {
            std::fs::remove_dir_all(&scratch).ok();
            return Err(curvefast::Error::Unsupported("--ensemble: Test14 is a linearization, not a time series; leave it out of --tests".to_string()));
        }
        if let Some(out) = &args.write_classification {
            if tests.iter().any(|t| !LOOSENED_TESTS.contains(t)) || args.chaotic != CHAOTIC_THRESHOLD {
                std::fs::remove_dir_all(&scratch).ok();
                return Err(curvefast::Error::Unsupported(format!(
                    "--write-classification {}: the classification is of Tests 07-09 at --chaotic 1e-3 (the scoreboard's rule); use --tests 07,08,09 or a subset",
                    out.display()
                )));
            }
        }
        let opts = EnsembleOptions { members, what, scale: args.scale, ..Default::default() };
        let result = ensembles(&tests, &scratch, &refs, &opts, args.chaotic, args.json, args.write_classification.as_deref());
        std::fs::remove_dir_all(&scratch).ok();
        return result;
    }

    let rule = load_rule(&args, &root)?;
    if !args.json {
        outln!("tolerance: 1% RMS / 5% max of range; 2% / 10% on the chaotic channels of Tests 07-09 listed in {}", rule.path.display());
        for p in rule.provenance.iter().filter(|p| p.starts_with("written by") || p.starts_with("ensemble")) {
            outln!("  ({p})");
        }
    }
    let mut scores = Vec::new();
    let mut failed = false;
    for n in tests {
        let name = format!("Test{n:02}");
        let deck = scratch.join(format!("{name}.fst"));
        let mut s = TestScore::new(&name);
        if n == LINEARIZATION {
            failed |= !linearization(&deck, &refs.join(format!("{name}.eig")), &scratch, &mut s);
            if !args.json {
                s.print(&format!("{name} "));
            }
            scores.push(s);
            continue;
        }
        match run_deck(&deck, &RunOptions::default()) {
            Err(e) => {
                failed = true;
                s.status = "error".into();
                s.message = Some(e.to_string());
            }
            Ok(outcome) => {
                s.wall_s = Some(outcome.report.wall.as_secs_f64());
                match score(&refs.join(format!("{name}.out")), &outcome.out_file, n, &rule) {
                    Ok(sc) => {
                        failed |= !s.take_score(sc);
                    }
                    Err(m) => {
                        failed = true;
                        s.status = "error".into();
                        s.message = Some(m);
                    }
                }
            }
        }
        if !args.json {
            s.print(&format!("{name} "));
        }
        scores.push(s);
    }
    std::fs::remove_dir_all(&scratch).ok();
    if args.tests.is_empty() {
        failed |= nrel5mw(&root, &scratch, args.json, &mut scores);
        std::fs::remove_dir_all(&scratch).ok();
        failed |= nrel5mw_discon(&root, &scratch, args.json, &mut scores);
        std::fs::remove_dir_all(&scratch).ok();
    }
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&scores).unwrap_or_default());
    }
    Ok(if failed { ExitCode::FAILURE } else { ExitCode::SUCCESS })
}

/// Test14: the deck linearized (lin::linearize_deck, files into `scratch`), its MBC3
/// eigenanalysis scored against FAST's `reference` frequencies; returns whether it passed.
fn linearization(deck: &Path, reference: &Path, scratch: &Path, s: &mut TestScore) -> bool {
    let t0 = std::time::Instant::now();
    let scored = read_eig_reference(reference).and_then(|f| {
        let o = curvefast::lin::linearize_deck(deck, Some(scratch))?;
        let e = curvefast::lin::mbc::eigenanalysis(&o.model)?;
        score_frequencies(&e, &f, FREQ_TOLERANCE).map_err(|m| curvefast::Error::Inconsistent(format!("{}: {m}", reference.display())))
    });
    s.wall_s = Some(t0.elapsed().as_secs_f64());
    match scored {
        Ok(f) => {
            s.status = if f.pass { "pass".into() } else { "fail".into() };
            s.channels = f.modes;
            let pass = f.pass;
            s.frequencies = Some(f);
            pass
        }
        Err(e) => {
            s.status = "error".into();
            s.message = Some(e.to_string());
            false
        }
    }
}

/// `--ensemble`: per test, the ensemble's scores (text or JSON); fails as the scoreboard does
/// on the unperturbed runs.
fn ensembles(tests: &[u32], scratch: &Path, refs: &Path, opts: &EnsembleOptions, chaotic: f64, json: bool, write: Option<&Path>) -> curvefast::Result<ExitCode> {
    #[derive(serde::Serialize)]
    struct Entry {
        test: String,
        ensemble: Option<Ensemble>,
        message: Option<String>,
    }
    let what = match opts.what {
        PerturbWhat::RotSpeed => format!("initial rotor speed x (1 + k {:e})", opts.scale),
        PerturbWhat::Azimuth => format!("initial azimuth + k {:e} rad", opts.scale),
    };
    let mut entries = Vec::new();
    let mut failed = false;
    for &n in tests {
        let name = format!("Test{n:02}");
        let deck = scratch.join(format!("{name}.fst"));
        let run = OutFile::read(&refs.join(format!("{name}.out"))).map_err(curvefast::Error::from).and_then(|r| run_ensemble(&deck, Some(&r), &scratch.join("ensemble"), opts));
        match run {
            Err(e) => {
                failed = true;
                if !json {
                    outln!("{name}  error  {e}");
                }
                entries.push(Entry { test: name, ensemble: None, message: Some(e.to_string()) });
            }
            Ok(en) => {
                failed |= !en.base.as_ref().is_some_and(|b| b.pass);
                if !json {
                    print_ensemble(&name, &what, &en, chaotic);
                }
                entries.push(Entry { test: name, ensemble: Some(en), message: None });
            }
        }
    }
    if json {
        outln!("{}", serde_json::to_string_pretty(&entries).unwrap_or_default());
    }
    if let Some(path) = write {
        let done: Vec<(u32, &Ensemble)> =
            tests.iter().zip(&entries).filter_map(|(&t, e)| e.ensemble.as_ref().map(|en| (t, en))).collect();
        if done.len() != tests.len() {
            return Err(curvefast::Error::Unsupported(format!("{} not written: some ensemble failed", path.display())));
        }
        let command: Vec<String> = std::env::args().skip(1).collect();
        let provenance = vec![
            "Chaotic channels of CertTests 07-09: median member-vs-member RMS above 0.1% of range; `curvefast regress` holds them to 2% RMS / 10% max, every other channel to 1% / 5%.".to_string(),
            format!("written by: curvefast {}", command.join(" ")),
            format!(
                "ensemble: {} members and the unperturbed run, {what}; curvefast {} ({}); tests {}",
                opts.members,
                env!("CARGO_PKG_VERSION"),
                chrono::Utc::now().format("%Y-%m-%d %H:%M UTC"),
                tests.iter().map(|t| format!("Test{t:02}")).collect::<Vec<_>>().join(" ")
            ),
        ];
        let c = Classification::from_ensembles(&done, provenance);
        std::fs::write(path, c.render()).map_err(|e| curvefast::Error::io(path, e))?;
        if !json {
            outln!("{} chaotic channels written to {}", c.channels.len(), path.display());
        }
    }
    Ok(if failed { ExitCode::FAILURE } else { ExitCode::SUCCESS })
}

/// A fraction as a percentage: 3 decimals, or 2 significant digits below 0.001%.
fn pc(x: f64) -> String {
    let p = 100.0 * x;
    if p != 0.0 && p.abs() < 1e-3 {
        format!("{p:.1e}%")
    } else {
        format!("{p:.3}%")
    }
}

fn spread(s: Option<Spread>) -> String {
    s.map(|s| format!("{} / {} / {}", pc(s.min), pc(s.median), pc(s.max))).unwrap_or_default()
}

fn print_ensemble(name: &str, what: &str, en: &Ensemble, chaotic: f64) {
    let n = en.members.len();
    outln!("{name}  the unperturbed run and {n} members, {what}, {} channels", en.channels.len());
    if let Some(b) = &en.base {
        outln!(
            "  unperturbed vs reference    RMS {} ({})  max {} ({})  {}",
            pc(b.rms),
            b.rms_channel,
            pc(b.max),
            b.max_channel,
            if b.pass { "pass" } else { "fail" }
        );
        outln!(
            "  members vs reference        worst RMS min/median/max {}  worst max {}  {} of {n} pass; {} below the unperturbed RMS",
            spread(en.member_rms()),
            spread(en.member_max()),
            en.members_passing(),
            en.members_below_base().unwrap_or(0)
        );
    }
    let runs = n + 1;
    outln!(
        "  member vs member ({} pairs)  worst RMS min/median/max {}  worst max {}",
        runs * (runs - 1) / 2,
        spread(Some(en.pair_rms)),
        spread(Some(en.pair_max))
    );
    match en.part_time() {
        (0, _) => outln!("  no member parted from the unperturbed run (by {} of range)", pc(en.options.part_at)),
        (p, t) => outln!(
            "  {p} of {n} members parted from the unperturbed run (by {} of range) at t = min/median/max {} s (rows from {:.3} s)",
            pc(en.options.part_at),
            t.map(|t| format!("{:.3} / {:.3} / {:.3}", t.min, t.median, t.max)).unwrap_or_default(),
            en.start
        ),
    }
    let ch = en.chaotic(chaotic);
    if ch.is_empty() {
        outln!("  no chaotic channel (median member-vs-member RMS above {})", pc(chaotic));
    } else {
        outln!("  chaotic channels (median member-vs-member RMS above {}): median RMS / largest max, member vs member | members vs reference, median RMS", pc(chaotic));
        for c in ch {
            outln!(
                "    {:<10} {:>9} / {:>9} | {:>9}",
                c.name,
                pc(c.pair_rms.median),
                pc(c.pair_max.max),
                c.ref_rms.map(|s| pc(s.median)).unwrap_or_default()
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_reference_scores_zero_against_itself() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("regression/fast-v7.00.01a/Test10.out");
        let s = score(&path, &path, 10, &Classification::default()).unwrap();
        assert_eq!((s.rms, s.max), (0.0, 0.0));
        assert!(s.channels > 10 && s.pass && s.loosened.is_empty());
    }
}

/// The NREL 5 MW cases (sim::nrel5mw) against FAST v7.02's outputs in
/// regression/fast-v7.02-nrel5mw/, when the deck is found in the shared data; said loudly when
/// it is not. Returns whether a case failed.
fn nrel5mw(root: &Path, scratch: &Path, json: bool, scores: &mut Vec<TestScore>) -> bool {
    use curvefast::sim::nrel5mw;
    let Some(deck) = nrel5mw::find_deck(root) else {
        let looked: Vec<String> = nrel5mw::deck_candidates(root).iter().map(|p| p.display().to_string()).collect();
        eprintln!(
            "*** NREL 5 MW deck ({}) not found in {}: its {} cases were NOT run ***",
            nrel5mw::PRIMARY,
            looked.join(", "),
            nrel5mw::CASES.len()
        );
        return false;
    };
    let refs = root.join("regression/fast-v7.02-nrel5mw");
    let mut failed = false;
    for (case, _) in nrel5mw::CASES {
        let name = format!("5MW_{case}");
        let mut s = TestScore::new(&name);
        let dir = scratch.join(&name);
        let run = nrel5mw::prepare(&deck, &refs.join("inputs"), case, &dir).and_then(|fst| run_deck(&fst, &RunOptions::default()));
        failed |= score_5mw_row(&mut s, run, &refs.join(format!("{name}.out")), &CompareOptions::default());
        if !json {
            s.print(&format!("{name:<13}"));
        }
        std::fs::remove_dir_all(&dir).ok();
        scores.push(s);
    }
    failed
}

/// Scores one NREL 5 MW run against its FAST v7.02 reference into `s` (every channel held to
/// 1% RMS / 5% max: these are not CertTest numbers). Returns whether the row failed.
fn score_5mw_row(s: &mut TestScore, run: curvefast::Result<curvefast::sim::driver::RunOutcome>, reference: &Path, opts: &CompareOptions) -> bool {
    match run.map_err(|e| e.to_string()).and_then(|o| {
        s.wall_s = Some(o.report.wall.as_secs_f64());
        score_with(reference, &o.out_file, 0, &Classification::default(), opts)
    }) {
        Ok(sc) => !s.take_score(sc),
        Err(m) => {
            s.status = "error".into();
            s.message = Some(m);
            true
        }
    }
}

/// The NREL 5 MW cases with the deck's own controller, its `DISCON.f90` compiled by gfortran
/// and loaded as a Bladed-style library (sim::nrel5mw::prepare_discon), against FAST v7.02 +
/// the same DISCON (regression/fast-v7.02-nrel5mw-discon/, every fourth row: FAST prints the
/// time to the millisecond, so rows match within 1.1 ms). Skipped loudly, naming what is
/// missing, without the deck, its DISCON.f90 or gfortran. Returns whether a case failed.
fn nrel5mw_discon(root: &Path, scratch: &Path, json: bool, scores: &mut Vec<TestScore>) -> bool {
    use curvefast::control::bladed::ControllerSpec;
    use curvefast::sim::nrel5mw;
    let n = nrel5mw::CASES.len();
    let Some(deck) = nrel5mw::find_deck(root) else {
        let looked: Vec<String> = nrel5mw::deck_candidates(root).iter().map(|p| p.display().to_string()).collect();
        eprintln!("*** NREL 5 MW deck ({}) not found in {}: its {n} DISCON cases were NOT run ***", nrel5mw::PRIMARY, looked.join(", "));
        return false;
    };
    let lib = match nrel5mw::compile_discon(&deck, &scratch.join("discon")) {
        Ok(lib) => lib,
        Err(why) => {
            eprintln!("*** the deck's DISCON controller cannot be built ({why}): the {n} NREL 5 MW DISCON cases were NOT run ***");
            return false;
        }
    };
    let refs = root.join("regression/fast-v7.02-nrel5mw-discon");
    let inputs = root.join("regression/fast-v7.02-nrel5mw/inputs");
    let opts = CompareOptions { time_tol: 1.1e-3, ..Default::default() };
    let mut failed = false;
    for (case, _) in nrel5mw::CASES {
        let name = format!("5MW_discon_{case}");
        let mut s = TestScore::new(&name);
        let dir = scratch.join(&name);
        let run_opts = RunOptions { controller: Some(ControllerSpec::from_arg(&lib.to_string_lossy())), ..Default::default() };
        let run = nrel5mw::prepare_discon(&deck, &inputs, case, &dir).and_then(|fst| run_deck(&fst, &run_opts));
        failed |= score_5mw_row(&mut s, run, &refs.join(format!("{case}.out")), &opts);
        if !json {
            s.print(&format!("{name:<20}"));
        }
        std::fs::remove_dir_all(&dir).ok();
        scores.push(s);
    }
    failed
}

#[cfg(test)]
mod scoreboard_tests {
    use super::*;

    #[test]
    fn the_default_scoreboard_lists_every_certtest_and_the_ensemble_only_time_domain_ones() {
        assert_eq!(ALL_TESTS.to_vec(), (1..=17).collect::<Vec<u32>>());
        assert!(ALL_TESTS.contains(&LINEARIZATION) && !TIME_DOMAIN.contains(&LINEARIZATION));
    }
}
