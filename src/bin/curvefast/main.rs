//! `curvefast`: the command-line front end. `curvefast DECK.fst` runs a deck as `FAST.exe DECK.fst`
//! does; the subcommands check decks, compare outputs, run the CertTest scoreboard and more.

use std::process::ExitCode;

use clap::{Parser, Subcommand};

#[macro_use]
mod out;

mod aep;
mod bench;
mod campbell;
mod check;
mod compare;
mod crunch;
mod design;
mod eig;
mod plot;
mod regress;
mod run;
mod study;
mod turbsim;
mod wind;

#[derive(Parser)]
#[command(
    name = "curvefast",
    version,
    about = "FAST v7 / AeroDyn compatible aeroelastic simulator with swept-blade extensions",
    override_usage = "curvefast DECK.fst            (run a deck, as FAST.exe DECK.fst)\n       curvefast <COMMAND> [ARGS]    (check, compare, regress, crunch, ...)"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a deck (the same as `curvefast DECK.fst`).
    Run(run::Args),
    /// Build the deck's run as the run does and take its first step in memory; print a summary.
    Check(check::Args),
    /// Compare two FAST `.out` files channel by channel.
    Compare(compare::Args),
    /// Run every CertTest deck and compare with FAST's reference outputs (the scoreboard).
    Regress(regress::Args),
    /// Benchmarks: simulation speed, aerodynamic step cost.
    Bench(bench::Args),
    /// Statistics and damage-equivalent loads of `.out` files (as NREL's Crunch).
    Crunch(crunch::Args),
    /// Annual energy production from a power curve and a Rayleigh wind distribution.
    Aep(aep::Args),
    /// Parametric design studies: many runs, DEL/AEP summary.
    Study(study::Args),
    /// Plot time series of `.out` files to SVG/PNG.
    Plot(plot::Args),
    /// Derive the scaled swept rotor of Larwood (2009), section 4.3.1, from a baseline deck.
    DeriveScaled(design::DeriveArgs),
    /// Steady Cp/Ct/Cq surfaces over tip-speed ratio and pitch (WT_Perf step), ROSCO layout.
    Perf(design::PerfArgs),
    /// Generate turbulent wind files from a TurbSim input file (TurbSim-compatible).
    Turbsim(turbsim::Args),
    /// MBC3 eigenanalysis of a FAST `.lin` file: frequencies, damping, mode names.
    Eig(eig::Args),
    /// Campbell diagram of a linearization deck over rotor speed: CSV, JSON, SVG.
    Campbell(campbell::Args),
}

/// Subcommand names, so that `curvefast DECK.fst` can be told from `curvefast check ...`.
const SUBCOMMANDS: &[&str] =
    &["run", "check", "compare", "regress", "bench", "crunch", "aep", "study", "plot", "derive-scaled", "perf", "turbsim", "eig", "campbell", "help"];

fn main() -> ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("info"))
        .format_timestamp(None)
        .format_target(false)
        .init();
    let mut args: Vec<std::ffi::OsString> = std::env::args_os().collect();
    if let Some(first) = args.get(1).and_then(|a| a.to_str()) {
        if !first.starts_with('-') && !SUBCOMMANDS.contains(&first) {
            args.insert(1, "run".into());
        }
    }
    let cli = Cli::parse_from(args);
    let result = match cli.command {
        Command::Run(a) => run::main(a),
        Command::Check(a) => check::main(a),
        Command::Compare(a) => compare::main(a),
        Command::Regress(a) => regress::main(a),
        Command::Bench(a) => bench::main(a),
        Command::Crunch(a) => crunch::main(a),
        Command::Aep(a) => aep::main(a),
        Command::Study(a) => study::main(a),
        Command::Plot(a) => plot::main(a),
        Command::DeriveScaled(a) => design::derive(a),
        Command::Perf(a) => design::perf(a),
        Command::Turbsim(a) => turbsim::main(a),
        Command::Eig(a) => eig::main(a),
        Command::Campbell(a) => campbell::main(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("curvefast: error: {e}");
            ExitCode::from(2)
        }
    }
}
