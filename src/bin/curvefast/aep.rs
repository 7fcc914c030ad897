//! `curvefast aep`.

use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// Arguments (this subcommand is not available yet).
    #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
    pub rest: Vec<String>,
}

pub fn main(_args: Args) -> curvefast::Result<ExitCode> {
    Err(curvefast::Error::Unsupported("`curvefast aep` is not available yet".into()))
}
