//! `curvefem FILE`: finite-element modes of rotating, tapered, twisted, curved blades
//! (Larwood 2009, chapter 2). Writes `<root>.fem.out`, optionally the CurveFAST blade file
//! (OutBlade), prints the FAST polynomial mode shapes of straight blades, or with `--json`
//! the frequency summary.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use clap::Parser;
use curvefast::fem::{self, io, Formulation, Model, Node, Section};

#[derive(Parser, Debug)]
#[command(name = "curvefem", version, about = "CurveFEM: finite-element modes of rotating, tapered, twisted, curved blades")]
struct Args {
    /// CurveFEM input file.
    file: Option<PathBuf>,
    /// Print {"cases":[{"rotor_speed_rpm":..,"modes":[{"frequency_hz":..,"kind":..}]}]} to stdout.
    #[arg(long)]
    json: bool,
    /// Report solve times for 50, 200, 300 and 500 elements (FILE's blade, or a built-in tapered blade).
    #[arg(long)]
    bench: bool,
}

fn main() -> ExitCode {
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    let args = Args::parse();
    match real_main(&args) {
        Ok(code) => code,
        Err(e) => {
            eprintln!("curvefem: {e}");
            ExitCode::from(1)
        }
    }
}

fn real_main(args: &Args) -> curvefast::Result<ExitCode> {
    if args.bench {
        return bench(args.file.as_deref());
    }
    let Some(file) = &args.file else {
        eprintln!("curvefem: no input file given (usage: curvefem FILE [--json] | curvefem --bench [FILE])");
        return Ok(ExitCode::from(2));
    };
    let input = io::read_input(file)?;
    let run = io::run(&input)?;
    let out = io::out_path(file);
    std::fs::write(&out, io::report(&run)).map_err(|e| curvefast::Error::io(&out, e))?;
    let blade = io::write_out_blade(&run)?;
    let mut text = String::new();
    if args.json {
        text.push_str(&io::json(&run));
        text.push('\n');
    } else {
        text.push_str(&format!("Wrote {}\n", out.display()));
        if let Some(b) = blade {
            text.push_str(&format!("Wrote {}\n", b.display()));
        }
        match &run.polynomials {
            Some(p) => text.push_str(&io::mode_shapes_block(p)),
            None => text.push_str("Curved blade: no polynomial mode shapes (use the eigenvector section of OutBlade).\n"),
        }
    }
    emit(&text);
    Ok(ExitCode::SUCCESS)
}

/// Writes to stdout; a closed pipe (`| head`) is not an error.
fn emit(text: &str) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    let _ = out.write_all(text.as_bytes()).and_then(|_| out.flush());
}

/// A 35 m tapered, twisted blade with hub radius 1.75 m (benchmark when no file is given).
fn builtin_blade(n: usize) -> Model {
    let nodes = (0..=n)
        .map(|i| {
            let f = i as f64 / n as f64;
            let taper = 1.0 - 0.9 * f;
            Node {
                pos: [0.0, 0.0, 1.75 + f * 33.25],
                section: Section {
                    mass: 200.0 * taper,
                    ei_flap: 1.0e9 * taper.powi(3),
                    ei_edge: 2.0e9 * taper.powi(3),
                    ea: 3.0e9 * taper,
                    gj: 5.0e8 * taper.powi(3),
                    polar: 60.0 * taper.powi(3),
                },
                twist: (11.0 * (1.0 - f)).to_radians(),
            }
        })
        .collect();
    Model::chain(nodes)
}

fn bench(file: Option<&std::path::Path>) -> curvefast::Result<ExitCode> {
    let (input, blade) = match file {
        Some(f) => {
            let i = io::read_input(f)?;
            let b = curvefast::input::blade::BladeFile::read(&i.BldFile)?;
            (Some(i), Some(b))
        }
        None => (None, None),
    };
    emit(&format!("{:>10} {:>8} {:>14} {:>14} {:>14}\n", "elements", "DOFs", "assemble (s)", "eigen (s)", "gyro 2n (s)"));
    for n in [50usize, 200, 300, 500] {
        let model = match (&input, &blade) {
            (Some(i), Some(b)) => fem::blade::blade_model(b, i.HubRad, i.TipRad, &fem::blade::Stations::Equal(n))?,
            _ => builtin_blade(n),
        };
        let (pitch, cone) = input.as_ref().map(|i| (i.BlPitch, i.PreCone)).unwrap_or((0.0, 0.0));
        let w = fem::rotation_vector(20.0, pitch, cone);
        let t0 = Instant::now();
        let sys = fem::assembly::assemble(&model, &w)?;
        let t1 = Instant::now();
        let modes = fem::solve::eigen(&model, &sys, Formulation::Real, 8)?;
        let t2 = Instant::now();
        let gyro = if n <= 50 {
            let t = Instant::now();
            fem::solve::eigen(&model, &sys, Formulation::Gyroscopic, 8)?;
            format!("{:>14.4}", t.elapsed().as_secs_f64())
        } else {
            format!("{:>14}", "-")
        };
        emit(&format!(
            "{:>10} {:>8} {:>14.4} {:>14.4} {}   (f1 = {:.4} Hz)\n",
            n,
            6 * n,
            (t1 - t0).as_secs_f64(),
            (t2 - t1).as_secs_f64(),
            gyro,
            modes[0].frequency_hz()
        ));
    }
    Ok(ExitCode::SUCCESS)
}
