//! `curvefast [run] DECK.fst`: runs a deck as `FAST.exe DECK.fst`, writing ROOT.out (and the
//! summaries) beside it.

use std::path::PathBuf;
use std::process::ExitCode;

use curvefast::control::bladed::ControllerSpec;
use curvefast::sim::driver::{run_deck, RunOptions};

#[derive(clap::Args)]
pub struct Args {
    /// The FAST primary input file (.fst).
    pub deck: PathBuf,
    /// Write the outputs into this directory instead of beside the deck.
    #[arg(long)]
    pub out_dir: Option<PathBuf>,
    /// A Bladed-style controller library (`DISCON`), and after a colon its input file: it serves
    /// PCMode = 1, VSContrl = 2, HSSBrMode = 2 and YCMode = 1 in place of FAST's user routines,
    /// as FAST v7.02 linked with BladedDLLInterface.f90. Replaces the deck's `DLL_FileName` line.
    #[arg(long, value_name = "LIB[:INFILE]")]
    pub controller: Option<String>,
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    let outcome = run_deck(&args.deck, &RunOptions { out_dir: args.out_dir, controller: args.controller.as_deref().map(ControllerSpec::from_arg), ..Default::default() })?;
    let r = &outcome.report;
    println!(
        "{}: {:.3} s simulated in {:.3} s ({:.1}x real time), {} rows written to {}",
        args.deck.display(),
        r.simulated,
        r.wall.as_secs_f64(),
        r.ratio(),
        r.rows,
        outcome.out_file.display()
    );
    Ok(ExitCode::SUCCESS)
}
