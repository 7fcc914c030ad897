//! `curvefast compare REF.out NEW.out`.

use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    pub reference: PathBuf,
    pub new: PathBuf,
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    Err(curvefast::Error::Unsupported(format!(
        "comparing {} with {} is not available yet",
        args.reference.display(),
        args.new.display()
    )))
}
