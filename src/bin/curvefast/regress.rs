//! `curvefast regress [--tests 01,10,..] [--json]`: the CertTest scoreboard. Every
//! time-domain CertTest deck (01-13, 15-17) runs unchanged from a scratch copy of
//! legacy_inputs/ and every channel is compared with FAST v7.00.01a's own output in
//! regression/fast-v7.00.01a/. Per test: the worst normalised error (RMS and maximum of the
//! difference over the reference channel's range) and its channel. The exit code is non-zero
//! when a test cannot run or passes 1% RMS / 5% max.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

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
const RMS_TOL: f64 = 0.01;
const MAX_TOL: f64 = 0.05;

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

/// A FAST `.out` time series: channel names and rows (time first).
struct OutTable {
    names: Vec<String>,
    rows: Vec<Vec<f64>>,
}

/// Reads a FAST text `.out` file: the header line starting with "Time", a units line, rows.
// Interim reader for the scoreboard; crate::post::compare supersedes it once it lands.
fn read_out(path: &Path) -> Result<OutTable, String> {
    let bytes = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let text = String::from_utf8_lossy(&bytes);
    let mut lines = text.lines();
    let names: Vec<String> = loop {
        match lines.next() {
            Some(l) if l.trim_start().starts_with("Time") => break l.split_whitespace().map(str::to_string).collect(),
            Some(_) => continue,
            None => return Err(format!("{}: no \"Time\" header line", path.display())),
        }
    };
    lines.next();
    let mut rows = Vec::new();
    for (i, l) in lines.enumerate() {
        if l.trim().is_empty() {
            continue;
        }
        let row: Result<Vec<f64>, _> = l.split_whitespace().map(|v| v.parse::<f64>()).collect();
        match row {
            Ok(r) if r.len() == names.len() => rows.push(r),
            _ => return Err(format!("{}: data row {} does not have {} numbers", path.display(), i + 1, names.len())),
        }
    }
    Ok(OutTable { names, rows })
}

/// Worst normalised RMS and maximum errors over the channels the two files share.
fn score(reference: &OutTable, new: &OutTable) -> Result<(f64, String, f64, String, usize), String> {
    let mut rows = Vec::new();
    let mut j = 0;
    for r in &reference.rows {
        while j < new.rows.len() && new.rows[j][0] < r[0] - 1e-6 {
            j += 1;
        }
        if j < new.rows.len() && (new.rows[j][0] - r[0]).abs() <= 1e-6 {
            rows.push((r, &new.rows[j]));
        }
    }
    if rows.len() < reference.rows.len() {
        return Err(format!("only {} of the {} reference rows have a row at the same time", rows.len(), reference.rows.len()));
    }
    let (mut worst_rms, mut rms_ch, mut worst_max, mut max_ch, mut n) = (0.0f64, String::new(), 0.0f64, String::new(), 0);
    for (c, name) in reference.names.iter().enumerate().skip(1) {
        let Some(cn) = new.names.iter().position(|m| m.eq_ignore_ascii_case(name)) else {
            return Err(format!("channel {name} is missing from the new output"));
        };
        n += 1;
        let (lo, hi) = rows.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), (r, _)| (lo.min(r[c]), hi.max(r[c])));
        let range = if hi - lo > 0.0 { hi - lo } else { hi.abs().max(lo.abs()).max(1e-6) };
        let mut sum = 0.0;
        let mut mx = 0.0f64;
        for (r, m) in &rows {
            let d = m[cn] - r[c];
            sum += d * d;
            mx = mx.max(d.abs());
        }
        let rms = (sum / rows.len() as f64).sqrt() / range;
        let mx = mx / range;
        if !(rms <= worst_rms) {
            worst_rms = rms;
            rms_ch = name.clone();
        }
        if !(mx <= worst_max) {
            worst_max = mx;
            max_ch = name.clone();
        }
    }
    Ok((worst_rms, rms_ch, worst_max, max_ch, n))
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

fn copy_tree(from: &Path, to: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(to)?;
    for e in std::fs::read_dir(from)? {
        let e = e?;
        let dest = to.join(e.file_name());
        if e.file_type()?.is_dir() {
            copy_tree(&e.path(), &dest)?;
        } else {
            std::fs::copy(e.path(), dest)?;
        }
    }
    Ok(())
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
    copy_tree(&decks, &scratch).map_err(|e| curvefast::Error::io(&scratch, e))?;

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
                match read_out(&refs.join(format!("{name}.out"))).and_then(|r| read_out(&outcome.out_file).and_then(|m| score(&r, &m))) {
                    Ok((rms, rc, mx, mc, ch)) => {
                        let pass = rms <= RMS_TOL && mx <= MAX_TOL;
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
    fn a_reference_scores_zero_against_itself_and_a_perturbation_is_found() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("regression/fast-v7.00.01a/Test10.out");
        let r = read_out(&path).unwrap();
        assert_eq!(r.names[0], "Time");
        assert!(r.rows.len() > 100);
        let (rms, _, mx, _, n) = score(&r, &read_out(&path).unwrap()).unwrap();
        assert_eq!((rms, mx), (0.0, 0.0));
        assert_eq!(n, r.names.len() - 1);
        let mut m = read_out(&path).unwrap();
        let c = m.names.iter().position(|x| x == "RotPwr").unwrap();
        for row in m.rows.iter_mut() {
            row[c] *= 1.5;
        }
        let (rms, rc, mx, mc, _) = score(&r, &m).unwrap();
        assert_eq!((rc.as_str(), mc.as_str()), ("RotPwr", "RotPwr"));
        assert!(rms > RMS_TOL && mx > MAX_TOL);
    }
}
