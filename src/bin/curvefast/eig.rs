//! `curvefast eig FILE.lin [--json]`: the MBC3 eigenanalysis of a FAST `.lin` file (GetMats.m,
//! mbc3.m and Eigenanalysis.m of NREL's MATLAB toolbox): natural and damped frequencies,
//! damping ratios and the largest DOF participation of each mode.

use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// The linearized model (`ROOT.lin`, as FAST v7 or curvefast writes it).
    pub lin: PathBuf,
    /// Print JSON instead of the table.
    #[arg(long)]
    pub json: bool,
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    let e = curvefast::lin::eigen_of_file(&args.lin)?;
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&e).map_err(|err| curvefast::Error::Unsupported(err.to_string()))?);
    } else {
        out!("{}", e.summary());
    }
    Ok(ExitCode::SUCCESS)
}
