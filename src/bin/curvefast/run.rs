//! `curvefast [run] DECK.fst`: runs a deck as `FAST.exe DECK.fst`, writing ROOT.out (and the
//! summaries) beside it. SIGINT or SIGTERM stops the run after the current step with a
//! message naming the time reached and the rows kept, the outputs closed (a second SIGINT or
//! SIGTERM ends the program at once).

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::Arc;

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

/// The flag the time loop polls: set to the number of the signal received.
pub(crate) fn stop_on_signals() -> Option<Arc<AtomicUsize>> {
    use signal_hook::consts::{SIGINT, SIGTERM, SIGXFSZ};
    let stop = Arc::new(AtomicUsize::new(0));
    let twice = Arc::new(AtomicBool::new(false));
    for sig in [SIGINT, SIGTERM] {
        // Order matters: the second signal finds the flag set and exits at once.
        let ok = signal_hook::flag::register_conditional_shutdown(sig, 128 + sig, Arc::clone(&twice)).is_ok()
            && signal_hook::flag::register(sig, Arc::clone(&twice)).is_ok()
            && signal_hook::flag::register_usize(sig, Arc::clone(&stop), sig as usize).is_ok();
        if !ok {
            log::warn!("cannot handle signal {sig}: an interrupted run stops without a message");
            return None;
        }
    }
    // A file-size limit (ulimit -f) then makes writes fail like a full disk instead of
    // killing the run mid-row.
    let _ = signal_hook::flag::register(SIGXFSZ, Arc::new(AtomicBool::new(false)));
    Some(stop)
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    if curvefast::lin::is_linearization_deck(&args.deck) {
        let o = curvefast::lin::linearize_deck(&args.deck, args.out_dir.as_deref())?;
        outln!("{}: linearized model ({} DOFs, {} azimuth steps) written to {}", args.deck.display(), o.model.n_dof(), o.model.azimuths.len(), o.lin_file.display());
        if let Some(e) = &o.eig_file {
            outln!("{}", std::fs::read_to_string(e).unwrap_or_default());
            outln!("eigenanalysis written to {}", e.display());
        }
        return Ok(ExitCode::SUCCESS);
    }
    let stop = stop_on_signals();
    let controller = args.controller.as_deref().map(ControllerSpec::from_arg);
    let result = run_deck(&args.deck, &RunOptions { out_dir: args.out_dir, stop: stop.clone(), controller, ..Default::default() });
    let signal = stop.as_ref().map_or(0, |s| s.load(Ordering::Relaxed));
    let outcome = match result {
        Err(e) if signal != 0 => {
            eprintln!("curvefast: {e}");
            return Ok(ExitCode::from((128 + signal).min(255) as u8));
        }
        r => r?,
    };
    let r = &outcome.report;
    outln!(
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
