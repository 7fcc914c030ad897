//! `curvefast study FILE`: run a parametric study (all unfinished cases in parallel, then the
//! summary), one case (`--case N`, for job arrays), only the summary (`--collect`), or write
//! Slurm scripts (`--slurm`).

use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use curvefast::study::{self, slurm, Plan, Study};

#[derive(clap::Args)]
pub struct Args {
    /// The study file (TOML).
    pub file: PathBuf,
    /// Cases run at once (default: the machine's cores).
    #[arg(long, short = 'j')]
    pub jobs: Option<usize>,
    /// Run only case N (0-based); without N, from SLURM_ARRAY_TASK_ID or AWS_BATCH_JOB_ARRAY_INDEX.
    #[arg(long, num_args = 0..=1, value_name = "N")]
    pub case: Option<Option<usize>>,
    /// Write the summary from the cases already run; run nothing.
    #[arg(long, conflicts_with_all = ["case", "slurm"])]
    pub collect: bool,
    /// Write Slurm scripts (job array of cases, collect job, submit.sh) instead of running.
    #[arg(long, conflicts_with = "case")]
    pub slurm: bool,
    /// Slurm partition for the scripts.
    #[arg(long, requires = "slurm")]
    pub partition: Option<String>,
    /// Slurm time limit per case, e.g. 01:00:00.
    #[arg(long, requires = "slurm")]
    pub time: Option<String>,
    /// Run cases again even when finished.
    #[arg(long)]
    pub force: bool,
    /// List the cases and exit.
    #[arg(long)]
    pub list: bool,
    /// No progress bar.
    #[arg(long, short = 'q')]
    pub quiet: bool,
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    let s = Study::read(&args.file)?;
    let plan = Plan::new(&s);
    // Derived decks are written before any case needs them (array tasks find them written).
    let derivations = if args.collect { study::decks::reports(&s) } else if args.case.is_none() { study::decks::prepare(&s)? } else { Vec::new() };
    // Everything a case needs, checked before any runs (a single --case checks itself, and
    // --collect runs nothing).
    if args.case.is_none() && !args.collect {
        study::validate::validate(&s, &plan)?;
    }
    if args.list {
        for c in &plan.cases {
            let done = if study::is_finished(&s, &plan, c) { "done" } else { "" };
            outln!("{:>5}  {:<40} {:>6}  {:<8} {done}", c.index, plan.variants[c.variant].id, c.speed, c.seed);
        }
        return Ok(ExitCode::SUCCESS);
    }
    if args.slurm {
        let exe = std::env::current_exe().map_err(|e| curvefast::Error::io(std::path::Path::new("curvefast"), e))?;
        let opts = slurm::SlurmOptions { exe, partition: args.partition.clone(), time: args.time.clone(), extra: Vec::new() };
        let submit = slurm::write_scripts(&s, plan.cases.len(), &opts)?;
        outln!("{} cases; Slurm scripts in {}", plan.cases.len(), submit.parent().map(|p| p.display().to_string()).unwrap_or_default());
        outln!("submit with: {}", submit.display());
        return Ok(ExitCode::SUCCESS);
    }
    if let Some(n) = args.case {
        let n = match n {
            Some(n) => n,
            None => match slurm::array_index_from_env() {
                Some(Ok(n)) => n,
                Some(Err(m)) => return Err(curvefast::Error::Unsupported(m)),
                None => return Err(curvefast::Error::Unsupported("--case without N needs SLURM_ARRAY_TASK_ID or AWS_BATCH_JOB_ARRAY_INDEX".into())),
            },
        };
        let Some(case) = plan.cases.get(n) else {
            return Err(curvefast::Error::Unsupported(format!("case {n} does not exist: the study has cases 0-{}", plan.cases.len().saturating_sub(1))));
        };
        quiet_logs();
        if !args.force && study::is_finished(&s, &plan, case) {
            outln!("case {n} ({}) already finished", case.dir.display());
            return Ok(ExitCode::SUCCESS);
        }
        let stop = crate::run::stop_on_signals();
        let st = study::run_case_until(&s, &plan, case, stop.clone());
        if let Some(sig) = signal_of(&stop) {
            eprintln!("case {n} stopped by {}: {}", signal_name(sig), st.reason.unwrap_or_default());
            return Ok(ExitCode::from((128 + sig).min(255) as u8));
        }
        return Ok(if st.ok {
            outln!("case {n} finished in {:.1} s: {}", st.seconds, case.dir.display());
            ExitCode::SUCCESS
        } else {
            eprintln!("case {n} failed: {}", st.reason.unwrap_or_default());
            ExitCode::FAILURE
        });
    }
    if !args.collect {
        if let Some(code) = run_all(&s, &plan, &args)? {
            return Ok(code);
        }
    }
    let summary = study::collect(&s, &plan);
    let files = summary.write(&s, &plan)?;
    out!("{}", summary.table());
    if !derivations.is_empty() {
        let text = study::decks::derivations_text(&derivations);
        let p = s.out_dir.join("derivations.txt");
        std::fs::write(&p, &text).map_err(|e| curvefast::Error::io(&p, e))?;
        out!("{text}");
        outln!("wrote {}", p.display());
    }
    for f in &files {
        outln!("wrote {}", f.display());
    }
    if summary.failures.is_empty() {
        Ok(ExitCode::SUCCESS)
    } else {
        eprintln!("{} of {} cases failed:", summary.failures.len(), plan.cases.len());
        for f in &summary.failures {
            eprintln!("  case {} ({}): {}", f.index, f.dir.display(), f.reason);
        }
        Ok(ExitCode::FAILURE)
    }
}

/// Per-run log lines (a line per simulated second) would bury the progress and the batch logs:
/// keep warnings and errors unless RUST_LOG asks for more.
fn quiet_logs() {
    if std::env::var_os("RUST_LOG").is_none() {
        log::set_max_level(log::LevelFilter::Warn);
    }
}

/// The signal that set the stop flag, if any.
fn signal_of(stop: &Option<Arc<AtomicUsize>>) -> Option<usize> {
    stop.as_ref().map(|s| s.load(Ordering::Relaxed)).filter(|&s| s != 0)
}

fn signal_name(sig: usize) -> &'static str {
    match sig as i32 {
        signal_hook::consts::SIGINT => "SIGINT",
        signal_hook::consts::SIGTERM => "SIGTERM",
        _ => "a signal",
    }
}

/// Runs every unfinished case on a pool of `--jobs` threads with a progress bar. SIGINT or
/// SIGTERM stops it as a single run stops: the running cases stop after their current step
/// (whole rows kept, recorded as not finished), no new case starts, and the exit status is
/// 130/143 (returned as `Some`); a second signal ends the program at once.
fn run_all(s: &Study, plan: &Plan, args: &Args) -> curvefast::Result<Option<ExitCode>> {
    use rayon::prelude::*;
    let pending: Vec<&study::Case> = plan.cases.iter().filter(|c| args.force || !study::is_finished(s, plan, c)).collect();
    let skipped = plan.cases.len() - pending.len();
    if skipped > 0 {
        eprintln!("{skipped} of {} cases already finished", plan.cases.len());
    }
    if pending.is_empty() {
        return Ok(None);
    }
    let stop = crate::run::stop_on_signals();
    let jobs = args.jobs.unwrap_or_else(|| std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1)).max(1);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        // A run's state lives on the stack as on the main thread (8 MiB there); give workers as much.
        .stack_size(8 << 20)
        .build()
        .map_err(|e| curvefast::Error::Unsupported(format!("cannot start {jobs} worker threads: {e}")))?;
    let bar = if args.quiet { indicatif::ProgressBar::hidden() } else { indicatif::ProgressBar::new(pending.len() as u64) };
    bar.set_style(
        indicatif::ProgressStyle::with_template("{elapsed_precise} [{bar:40}] {pos}/{len} cases, {msg} (eta {eta})")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar())
            .progress_chars("=> "),
    );
    quiet_logs();
    let failed = Mutex::new(0usize);
    let (finished, stopped) = (AtomicUsize::new(0), AtomicUsize::new(0));
    bar.set_message("0 failed");
    pool.install(|| {
        pending.par_iter().for_each(|c| {
            if signal_of(&stop).is_some() {
                return; // not started
            }
            let st = study::run_case_until(s, plan, c, stop.clone());
            if signal_of(&stop).is_some() && !st.ok {
                stopped.fetch_add(1, Ordering::Relaxed);
                bar.suspend(|| eprintln!("case {} stopped: {}", c.index, st.reason.as_deref().unwrap_or("")));
                return;
            }
            finished.fetch_add(1, Ordering::Relaxed);
            if !st.ok {
                let mut f = failed.lock().unwrap_or_else(|e| e.into_inner());
                *f += 1;
                bar.set_message(format!("{} failed", *f));
                bar.suspend(|| eprintln!("case {} failed: {}", c.index, st.reason.as_deref().unwrap_or("")));
            }
            bar.inc(1);
        })
    });
    bar.finish();
    if let Some(sig) = signal_of(&stop) {
        let (done, part) = (finished.load(Ordering::Relaxed), stopped.load(Ordering::Relaxed));
        eprintln!(
            "study stopped by {}: {done} of {} pending cases ended, {part} stopped part-way (their rows are kept), {} not started; run the study again to finish the {} unfinished cases (no summary written)",
            signal_name(sig),
            pending.len(),
            pending.len() - done - part,
            pending.len() - done
        );
        return Ok(Some(ExitCode::from((128 + sig).min(255) as u8)));
    }
    Ok(None)
}
