//! `curvefast campbell DECK.fst --rpm FROM:STEP:TO [--out-dir DIR] [--json]`: the Campbell
//! diagram of a linearization deck (lin::campbell): `ROOT.campbell.csv` and
//! `ROOT.campbell.svg` (with the 1P, 3P, 6P lines) beside the deck or in DIR.

use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// The deck (AnalMode = 2, with its linearization file).
    pub deck: PathBuf,
    /// Rotor speeds FROM:STEP:TO (rpm), e.g. 0:2:24.
    #[arg(long, value_name = "FROM:STEP:TO")]
    pub rpm: String,
    /// Where the CSV and SVG go (default: the deck's folder).
    #[arg(long)]
    pub out_dir: Option<PathBuf>,
    /// Print the diagram as JSON instead of the table.
    #[arg(long)]
    pub json: bool,
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    let rpm = curvefast::lin::campbell::parse_rpm(&args.rpm).map_err(curvefast::Error::Inconsistent)?;
    let c = curvefast::lin::campbell::campbell(&args.deck, &rpm)?;
    let stem = args.deck.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_else(|| "fast".into());
    let dir = args.out_dir.clone().unwrap_or_else(|| args.deck.parent().map(PathBuf::from).unwrap_or_default());
    let csv = dir.join(format!("{stem}.campbell.csv"));
    let svg = dir.join(format!("{stem}.campbell.svg"));
    std::fs::write(&csv, c.csv()).map_err(|e| curvefast::Error::io(&csv, e))?;
    std::fs::write(&svg, c.figure().svg()).map_err(|e| curvefast::Error::io(&svg, e))?;
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&c).map_err(|e| curvefast::Error::Inconsistent(e.to_string()))?);
    } else {
        outln!("{}: {} modes at {} rotor speeds", args.deck.display(), c.modes.len(), c.rpm.len());
        out!("{}", c.csv());
        outln!("written: {} and {}", csv.display(), svg.display());
    }
    Ok(ExitCode::SUCCESS)
}
