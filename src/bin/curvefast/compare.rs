//! `curvefast compare REF.out NEW.out`: channel-by-channel comparison of two `.out` files.
//!
//! Exit status 0 when every channel is within tolerance, 1 when not (or channels are missing),
//! 2 on an error reading the files.

use std::path::PathBuf;
use std::process::ExitCode;

use curvefast::output::out_file::OutFile;
use curvefast::post::compare::{compare, CompareOptions, Comparison};

#[derive(clap::Args)]
pub struct Args {
    /// The reference `.out` file.
    pub reference: PathBuf,
    /// The `.out` file to check against it.
    pub new: PathBuf,
    /// Largest RMS difference as a fraction of each reference channel's range (0.01 or 1%).
    #[arg(long, value_parser = parse_fraction, default_value = "0.01")]
    pub tol_rms: f64,
    /// Largest difference as a fraction of each reference channel's range (0.05 or 5%).
    #[arg(long, value_parser = parse_fraction, default_value = "0.05")]
    pub tol_max: f64,
    /// Pass even when the new file covers only part of the reference time span.
    #[arg(long)]
    pub allow_partial: bool,
    /// Print the comparison as JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Table rows to print (worst first); 0 prints every channel.
    #[arg(long, default_value_t = 0)]
    pub top: usize,
}

/// A tolerance as a fraction (`0.01`) or a percentage (`1%`).
fn parse_fraction(s: &str) -> Result<f64, String> {
    let (num, scale) = match s.trim().strip_suffix('%') {
        Some(n) => (n, 0.01),
        None => (s.trim(), 1.0),
    };
    match num.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v * scale),
        _ => Err(format!("\"{s}\" is not a tolerance (a non-negative fraction such as 0.01, or 1%)")),
    }
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    let reference = OutFile::read(&args.reference)?;
    let new = OutFile::read(&args.new)?;
    let opts = CompareOptions {
        tol_rms: args.tol_rms,
        tol_max: args.tol_max,
        allow_partial: args.allow_partial,
        ..CompareOptions::default()
    };
    let c = compare(&reference, &new, &opts);
    if args.json {
        let v = serde_json::json!({
            "reference": args.reference.display().to_string(),
            "new": args.new.display().to_string(),
            "passed": c.passed(),
            "summary": c.summary(),
            "comparison": &c,
            "worst": c.worst().iter().map(|s| s.name.clone()).collect::<Vec<_>>(),
        });
        outln!("{}", serde_json::to_string_pretty(&v).unwrap_or_default());
    } else {
        print_table(&args, &c);
    }
    Ok(if c.passed() { ExitCode::SUCCESS } else { ExitCode::from(1) })
}

fn print_table(args: &Args, c: &Comparison) {
    outln!("reference: {}", args.reference.display());
    outln!("new:       {}", args.new.display());
    let t = &c.time;
    if t.same_grid {
        outln!("time: same grid, {} samples, {:.3} to {:.3} s", t.samples, t.ref_span.0, t.ref_span.1);
    } else {
        outln!(
            "time: grids differ; new file ({:.3} to {:.3} s) interpolated linearly onto {} of the {} reference times ({:.3} to {:.3} s)",
            t.new_span.0,
            t.new_span.1,
            t.samples,
            t.samples + t.not_covered,
            t.ref_span.0,
            t.ref_span.1
        );
    }
    outln!();
    outln!(
        "{:<12} {:<11} {:>11} {:>11} {:>9} {:>9} {:>9}  status",
        "channel", "units", "range", "max |diff|", "at t (s)", "RMS/rng%", "max/rng%"
    );
    let worst = c.worst();
    let shown = if args.top == 0 { worst.len() } else { args.top.min(worst.len()) };
    for s in &worst[..shown] {
        let status = if s.nan_mismatches > 0 {
            format!("FAIL ({} NaN)", s.nan_mismatches)
        } else if s.pass {
            "ok".to_string()
        } else {
            "FAIL".to_string()
        };
        let units = match &s.new_units {
            Some(u) => format!("{} (new {u})", s.units),
            None => s.units.clone(),
        };
        outln!(
            "{:<12} {:<11} {:>11.4e} {:>11.4e} {:>9.3} {:>9.4} {:>9.4}  {status}",
            s.name,
            units,
            s.range,
            s.max_abs,
            s.max_time,
            100.0 * s.rms_rel,
            100.0 * s.max_rel
        );
    }
    if shown < worst.len() {
        outln!("... {} more channels", worst.len() - shown);
    }
    if !c.missing.is_empty() {
        outln!("missing in new file: {}", c.missing.join(", "));
    }
    if !c.extra.is_empty() {
        outln!("extra in new file: {}", c.extra.join(", "));
    }
    outln!();
    outln!("{}", c.summary());
}
