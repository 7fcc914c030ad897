//! `curvefast crunch FILE.out...`: statistics and damage-equivalent loads, as NREL's Crunch.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::process::ExitCode;

use curvefast::output::out_file::OutFile;
use curvefast::post::crunch::{crunch, to_json, write_sts, CrunchOptions};

#[derive(clap::Args)]
pub struct Args {
    /// FAST `.out` files, or wind files (`.bts`, `.wnd`, `.hh`: hub-point mean, std, TI,
    /// skewness, kurtosis per component).
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Wöhler exponents for the damage-equivalent loads, e.g. `4,10`.
    #[arg(long, value_delimiter = ',')]
    pub wohler: Vec<f64>,
    /// Equivalent frequency of the DEL (Hz).
    #[arg(long, default_value_t = 1.0)]
    pub feq: f64,
    /// Bin rainflow ranges into N load levels (Crunch used 30); exact ranges by default.
    #[arg(long)]
    pub bins: Option<usize>,
    /// Channels to report (comma separated); all by default.
    #[arg(long, value_delimiter = ',')]
    pub channels: Vec<String>,
    /// Goodman correction: ultimate loads as CHANNEL=VALUE (comma separated).
    #[arg(long, value_delimiter = ',')]
    pub ultimate: Vec<String>,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also write Crunch-style `.sts` files beside the inputs.
    #[arg(long)]
    pub sts: bool,
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    if args.files.iter().all(|f| crate::wind::is_wind_file(f)) {
        crate::wind::crunch(&args.files, args.json)?;
        return Ok(ExitCode::SUCCESS);
    }
    let mut ultimate = BTreeMap::new();
    for u in &args.ultimate {
        let parsed = u.split_once('=').and_then(|(k, v)| v.trim().parse::<f64>().ok().map(|v| (k.trim().to_string(), v)));
        match parsed {
            Some((k, v)) if v > 0.0 => {
                ultimate.insert(k, v);
            }
            _ => return Err(curvefast::Error::Unsupported(format!("--ultimate wants CHANNEL=VALUE with VALUE > 0, found \"{u}\""))),
        }
    }
    if args.wohler.iter().any(|&m| !(m > 0.0)) || !(args.feq > 0.0) || args.bins == Some(0) {
        return Err(curvefast::Error::Unsupported("--wohler, --feq and --bins must be positive".into()));
    }
    let opts = CrunchOptions { wohler: args.wohler.clone(), f_eq: args.feq, bins: args.bins, channels: args.channels.clone(), ultimate };
    let mut reports = Vec::new();
    for f in &args.files {
        let out = OutFile::read(f)?;
        let r = crunch(&out, &opts).map_err(curvefast::Error::Unsupported)?;
        if args.sts {
            let sts = f.with_extension("sts");
            let now = chrono::Local::now().format("%d-%b-%Y at %H:%M:%S").to_string();
            let program = format!("CurveFAST crunch (v{})", curvefast::PROGRAM_VERSION);
            let file = std::fs::File::create(&sts).map_err(|e| curvefast::Error::io(&sts, e))?;
            write_sts(std::io::BufWriter::new(file), &out, &program, &now).map_err(|e| curvefast::Error::io(&sts, e))?;
        }
        reports.push(r);
    }
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&to_json(&reports)).expect("JSON of numbers and strings"));
        return Ok(ExitCode::SUCCESS);
    }
    for r in &reports {
        outln!("{}: {} records, {:.3} s", r.file, r.records, r.duration_s);
        out!("{:<12} {:<10} {:>11} {:>11} {:>11} {:>9} {:>11} {:>9}", "Channel", "Units", "Mean", "StdDev", "Min", "at (s)", "Max", "at (s)");
        for m in &opts.wohler {
            out!(" {:>11}", format!("DEL m={m}"));
        }
        outln!();
        for (name, c) in &r.channels {
            let s = &c.stats;
            out!(
                "{:<12} {:<10} {:>11.4e} {:>11.4e} {:>11.4e} {:>9.3} {:>11.4e} {:>9.3}",
                name, c.units, s.mean, s.std, s.min, s.time_of_min, s.max, s.time_of_max
            );
            for (_, d) in &c.del {
                out!(" {:>11.4e}", d);
            }
            outln!();
        }
    }
    Ok(ExitCode::SUCCESS)
}
