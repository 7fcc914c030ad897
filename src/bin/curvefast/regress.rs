//! `curvefast regress [--tests 01,10,..] [--json]`: the CertTest scoreboard. Every
//! time-domain CertTest deck (01-13, 15-17) runs unchanged from a scratch copy of
//! legacy_inputs/ and every channel is compared with FAST v7.00.01a's own output in
//! regression/fast-v7.00.01a/. Per test: the worst normalised error (RMS and maximum of the
//! difference over the reference channel's range) and its channel. The exit code is non-zero
//! when a test cannot run or passes 1% RMS / 5% max.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use curvefast::output::out_file::OutFile;
use curvefast::post::compare::{compare, CompareOptions};
use curvefast::sim::driver::{run_deck, RunOptions};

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
}

const TIME_DOMAIN: [u32; 16] = [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 15, 16, 17];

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
}

/// Worst normalised RMS and maximum errors over the channels (post::compare, the default
/// tolerances and range floors): (rms, its channel, max, its channel, channels, passed).
fn score(reference: &Path, new: &Path) -> Result<(f64, String, f64, String, usize, bool), String> {
    let r = OutFile::read(reference).map_err(|e| e.to_string())?;
    let n = OutFile::read(new).map_err(|e| e.to_string())?;
    let c = compare(&r, &n, &CompareOptions::default());
    if !c.problems.is_empty() || !c.missing.is_empty() {
        let mut why = c.problems.clone();
        if !c.missing.is_empty() {
            why.push(format!("missing channels: {}", c.missing.join(", ")));
        }
        return Err(why.join("; "));
    }
    let (mut rms, mut rc, mut mx, mut mc) = (0.0f64, String::new(), 0.0f64, String::new());
    for ch in &c.channels {
        if !(ch.rms_rel <= rms) {
            rms = ch.rms_rel;
            rc = ch.name.clone();
        }
        if !(ch.max_rel <= mx) {
            mx = ch.max_rel;
            mc = ch.name.clone();
        }
    }
    Ok((rms, rc, mx, mc, c.channels.len(), c.passed()))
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
    let tests: Vec<u32> = if args.tests.is_empty() {
        TIME_DOMAIN.to_vec()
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

    let mut scores = Vec::new();
    let mut failed = false;
    for n in tests {
        let name = format!("Test{n:02}");
        let deck = scratch.join(format!("{name}.fst"));
        let mut s = TestScore { test: name.clone(), status: String::new(), message: None, rms: None, rms_channel: None, max: None, max_channel: None, channels: 0, wall_s: None };
        match run_deck(&deck, &RunOptions::default()) {
            Err(e) => {
                // Linearization (Test14) is reported, not counted as a failure.
                let expected = n == 14 && matches!(e, curvefast::Error::Unsupported(_));
                s.status = if expected { "unsupported".into() } else { "error".into() };
                failed |= !expected;
                s.message = Some(e.to_string());
            }
            Ok(outcome) => {
                s.wall_s = Some(outcome.report.wall.as_secs_f64());
                match score(&refs.join(format!("{name}.out")), &outcome.out_file) {
                    Ok((rms, rc, mx, mc, ch, pass)) => {
                        failed |= !pass;
                        s.status = if pass { "pass".into() } else { "fail".into() };
                        (s.rms, s.rms_channel, s.max, s.max_channel, s.channels) = (Some(rms), Some(rc), Some(mx), Some(mc), ch);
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
            match (s.rms, s.max) {
                (Some(r), Some(m)) => println!(
                    "{name}  {:<5}  RMS {:>8.4}% ({})  max {:>8.4}% ({})  {} channels",
                    s.status,
                    100.0 * r,
                    s.rms_channel.as_deref().unwrap_or(""),
                    100.0 * m,
                    s.max_channel.as_deref().unwrap_or(""),
                    s.channels
                ),
                _ => println!("{name}  {:<5}  {}", s.status, s.message.as_deref().unwrap_or("")),
            }
        }
        scores.push(s);
    }
    std::fs::remove_dir_all(&scratch).ok();
    if args.json {
        println!("{}", serde_json::to_string_pretty(&scores).unwrap_or_default());
    }
    Ok(if failed { ExitCode::FAILURE } else { ExitCode::SUCCESS })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_reference_scores_zero_against_itself() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("regression/fast-v7.00.01a/Test10.out");
        let (rms, _, mx, _, n, pass) = score(&path, &path).unwrap();
        assert_eq!((rms, mx), (0.0, 0.0));
        assert!(n > 10 && pass);
    }
}
