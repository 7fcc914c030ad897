//! `curvefast check DECK.fst`.

use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// The FAST primary input file (.fst).
    pub deck: PathBuf,
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    Err(curvefast::Error::Unsupported(format!("{}: deck checking is not available yet", args.deck.display())))
}
