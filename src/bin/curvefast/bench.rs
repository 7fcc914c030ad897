//! `curvefast bench`: wall time, simulated-to-wall ratio and time per step of the CertTest
//! decks Test13 (WindPACT, turbulence), Test15 (SWRT, furl) and Test17 (SWRT, turbulence).
//! For reference, FAST v7 built with gfortran -O2 takes about 2.4 s for Test13 and 4.1 s for
//! Test15 on the project machine. `--lin` times linearizations instead (`tools/fast-v7/bench_lin.sh`
//! times them against FAST v7.02).
//!
//! Besides the wall time of the time loop each line reports the CPU time of the whole run
//! (reading the deck included) of the running thread (Linux
//! `/proc/thread-self/schedstat`): on a shared machine the wall time grows with the load, the
//! CPU time much less, so compare CPU times between runs made at different moments.

use std::path::PathBuf;
use std::process::ExitCode;

use curvefast::counters::Stage;
use curvefast::sim::driver::{run_deck, RunOptions};

#[derive(clap::Args)]
pub struct Args {
    /// Comma-separated test numbers (default 13,15,17).
    #[arg(long, value_delimiter = ',', default_values_t = vec![13u32, 15, 17])]
    pub tests: Vec<u32>,
    /// The project root holding legacy_inputs/ (default: the current directory, then the
    /// source tree this program was built from).
    #[arg(long)]
    pub root: Option<PathBuf>,
    /// Time the turbulence generator on TurbSim input files instead (comma separated), e.g.
    /// `benches/turbsim/small.inp,benches/turbsim/31x31_600s.inp`: wall time of generating the
    /// field (no files written), split into phases, coherence + Cholesky and FFT.
    #[arg(long, value_delimiter = ',')]
    pub turbsim: Vec<PathBuf>,
    /// Time linearizations (AnalMode 2 decks, comma separated) instead, e.g. the decks of
    /// `tools/fast-v7/bench_lin.sh`: wall and CPU time of the whole linearization (files
    /// written to a scratch folder), steady-state iterations and azimuth steps.
    #[arg(long, value_delimiter = ',')]
    pub lin: Vec<PathBuf>,
}

/// Times FAST_Lin.f90's `Linearize` (CalcSteady, the perturbed RtHS calls, the `.lin` file)
/// through `lin::linearize_deck` on each deck, with the MBC3 eigenanalysis that `run` adds.
fn bench_lin(files: &[PathBuf]) -> curvefast::Result<ExitCode> {
    let scratch = std::env::temp_dir().join(format!("curvefast-bench-lin-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).map_err(|e| curvefast::Error::io(&scratch, e))?;
    let mut code = ExitCode::SUCCESS;
    for f in files {
        let (t0, cpu0) = (std::time::Instant::now(), thread_cpu_ns());
        let run = curvefast::lin::linearize_deck(f, Some(&scratch));
        let wall = t0.elapsed().as_secs_f64();
        let cpu = match (cpu0, thread_cpu_ns()) {
            (Some(a), Some(b)) => format!(", CPU {:.3} s", (b.saturating_sub(a)) as f64 * 1e-9),
            _ => String::new(),
        };
        match run {
            Ok(o) => outln!("{}: wall {wall:.3} s{cpu}, {} DOFs, {} azimuth steps, steady state {:?} in {} iterations", f.display(), o.model.n_dof(), o.model.azimuths.len(), o.model.kind, o.model.iterations),
            Err(e) => {
                outln!("{e}");
                code = ExitCode::FAILURE;
            }
        }
    }
    std::fs::remove_dir_all(&scratch).ok();
    Ok(code)
}

fn bench_turbsim(files: &[PathBuf]) -> curvefast::Result<ExitCode> {
    use curvefast::turbsim::{generate, params::Params};
    outln!("threads: {}", rayon::current_num_threads());
    for f in files {
        let inp = curvefast::input::turbsim::TurbSimInput::read(f)?;
        let t0 = std::time::Instant::now();
        let p = Params::from_input(&inp)?;
        let (mut field, _, t) = generate::generate_timed(&p).map_err(curvefast::Error::Unsupported)?;
        generate::scale_iec(&p, &mut field);
        let total = t0.elapsed().as_secs_f64();
        let g = &p.grid;
        outln!(
            "{}: {}x{} grid, {} points, {} steps, {} frequencies: {:.3} s wall (phases {:.3} s, coherence+Cholesky {:.3} s, FFT {:.3} s)",
            f.display(),
            g.ny,
            g.nz,
            g.npoints(),
            g.num_steps,
            g.num_freq,
            total,
            t.phases_s,
            t.cholesky_s,
            t.fft_s
        );
    }
    Ok(ExitCode::SUCCESS)
}

/// CPU time consumed by the calling thread (ns), where the OS reports it.
fn thread_cpu_ns() -> Option<u64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    s.split_whitespace().next()?.parse().ok()
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    if !args.turbsim.is_empty() {
        return bench_turbsim(&args.turbsim);
    }
    if !args.lin.is_empty() {
        return bench_lin(&args.lin);
    }
    let root = [args.root.clone(), std::env::current_dir().ok(), Some(PathBuf::from(env!("CARGO_MANIFEST_DIR")))]
        .into_iter()
        .flatten()
        .find(|r| r.join("legacy_inputs/fast-v7.00.01a-certtest").is_dir())
        .ok_or_else(|| curvefast::Error::Unsupported("cannot find legacy_inputs/fast-v7.00.01a-certtest (use --root)".into()))?;
    let scratch = std::env::temp_dir().join(format!("curvefast-bench-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).map_err(|e| curvefast::Error::io(&scratch, e))?;
    let mut code = ExitCode::SUCCESS;
    for n in &args.tests {
        let deck = root.join(format!("legacy_inputs/fast-v7.00.01a-certtest/Test{n:02}.fst"));
        let cpu0 = thread_cpu_ns();
        let run = run_deck(&deck, &RunOptions { out_dir: Some(scratch.clone()), ..Default::default() });
        let cpu = match (cpu0, thread_cpu_ns()) {
            (Some(a), Some(b)) => format!(", CPU {:.3} s for the whole run", (b.saturating_sub(a)) as f64 * 1e-9),
            _ => String::new(),
        };
        match run {
            Ok(o) => {
                let r = o.report;
                let s = &r.stages;
                outln!(
                    "Test{n:02}: wall {:.3} s{cpu}, simulated {:.2} s, ratio {:.1}, {:.1} us/step ({} steps, {} RtHS calls)",
                    r.wall.as_secs_f64(),
                    r.simulated,
                    r.ratio(),
                    r.per_step().as_secs_f64() * 1e6,
                    r.steps,
                    s.rths_evaluations
                );
                let stages: Vec<String> = Stage::ALL.iter().map(|&st| format!("{} {:.3} s", st.name(), s.time(st).as_secs_f64())).collect();
                outln!("        {}", stages.join(", "));
            }
            Err(e) => {
                outln!("Test{n:02}: {e}");
                code = ExitCode::FAILURE;
            }
        }
    }
    std::fs::remove_dir_all(&scratch).ok();
    Ok(code)
}
