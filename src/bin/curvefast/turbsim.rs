//! `curvefast turbsim FILE.inp`: TurbSim-compatible turbulence generation.

use std::path::PathBuf;
use std::process::ExitCode;

use curvefast::input::turbsim::TurbSimInput;

#[derive(clap::Args)]
pub struct Args {
    /// TurbSim input file (v1.50 or v2.00 layout).
    pub input: PathBuf,
    /// Root of the output files (default: the input file without its extension).
    #[arg(long)]
    pub root: Option<PathBuf>,
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    let inp = TurbSimInput::read(&args.input)?;
    let root = args.root.unwrap_or_else(|| args.input.with_extension(""));
    let t0 = std::time::Instant::now();
    let out = curvefast::turbsim::run(&inp, &root)?;
    let g = &out.params.grid;
    eprintln!(
        "turbsim: {} x {} grid, {} points, {} FFT steps ({} written), {:.2} s",
        g.ny,
        g.nz,
        g.npoints(),
        g.num_steps,
        g.num_out_steps,
        t0.elapsed().as_secs_f64()
    );
    for f in &out.files {
        outln!("{}", f.display());
    }
    Ok(ExitCode::SUCCESS)
}
