//! `curvefast plot FILE.out... -c CHANNELS [-o OUT.svg|OUT.png]`: time series of chosen
//! channels, one panel per channel, one line per file (e.g. a run against its reference).

use std::path::PathBuf;
use std::process::ExitCode;

use curvefast::output::out_file::OutFile;
use curvefast::post::plot::{Chart, Figure, Series};

#[derive(clap::Args)]
pub struct Args {
    /// `.out` files to draw, or wind files (`.bts`, `.wnd`, `.hh`): hub-point PSDs of u, v, w
    /// against the target spectrum and u coherence against the IEC curve.
    #[arg(required = true)]
    pub files: Vec<PathBuf>,
    /// Channels, comma separated or repeated (one panel each).
    #[arg(long, short = 'c', value_delimiter = ',')]
    pub channels: Vec<String>,
    /// Output file(s): .svg or .png by extension (default: the first file's name with .svg).
    #[arg(long, short = 'o')]
    pub output: Vec<PathBuf>,
    /// Start time (s).
    #[arg(long)]
    pub from: Option<f64>,
    /// End time (s).
    #[arg(long)]
    pub to: Option<f64>,
    /// Image width (pixels).
    #[arg(long, default_value_t = 900)]
    pub width: u32,
    /// Height of each panel (pixels).
    #[arg(long, default_value_t = 300)]
    pub height: u32,
    /// Wind files: the TurbSim input file that defines the target (default: the wind file's
    /// name with `.inp`, when it exists).
    #[arg(long)]
    pub inp: Option<PathBuf>,
    /// Wind files: number of Welch segment lengths in the record (Hann, 50 % overlap).
    #[arg(long, default_value_t = 8)]
    pub segments: usize,
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    if args.files.iter().all(|f| crate::wind::is_wind_file(f)) {
        let mut panels = Vec::new();
        for f in &args.files {
            panels.extend(crate::wind::panels(f, args.inp.as_deref(), args.segments.max(1))?);
        }
        return write(&args, Figure { panels, width: args.width.max(200), panel_height: args.height.max(120) });
    }
    if args.channels.is_empty() {
        return Err(curvefast::Error::Unsupported("plot: choose channels with -c".into()));
    }
    let outs: Vec<OutFile> = args.files.iter().map(|f| OutFile::read(f)).collect::<Result<_, _>>()?;
    let (t0, t1) = (args.from.unwrap_or(f64::NEG_INFINITY), args.to.unwrap_or(f64::INFINITY));
    let mut panels = Vec::new();
    for ch in &args.channels {
        let mut series = Vec::new();
        let mut unit = String::new();
        for (f, path) in outs.iter().zip(&args.files) {
            let Some(k) = f.names.iter().position(|n| n.eq_ignore_ascii_case(ch)) else {
                return Err(curvefast::Error::Unsupported(format!("{}: no channel {ch}", path.display())));
            };
            unit = f.units.get(k).cloned().unwrap_or_default();
            let (mut x, mut y) = (Vec::new(), Vec::new());
            for (&t, &v) in f.time().iter().zip(&f.columns[k]) {
                if t >= t0 && t <= t1 {
                    x.push(t);
                    y.push(v);
                }
            }
            series.push(Series { name: String::new(), x, y });
        }
        for (s, name) in series.iter_mut().zip(legend_names(&args.files)) {
            s.name = name;
        }
        panels.push(Chart { title: ch.clone(), x_label: "Time (s)".into(), y_label: format!("{ch} {unit}"), series, markers: false });
    }
    let fig = Figure { panels, width: args.width.max(200), panel_height: args.height.max(120) };
    write(&args, fig)
}

fn write(args: &Args, fig: Figure) -> curvefast::Result<ExitCode> {
    let outputs = if args.output.is_empty() { vec![args.files[0].with_extension("svg")] } else { args.output.clone() };
    for o in &outputs {
        let ext = o.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
        let bytes = match ext.as_str() {
            "svg" => fig.svg().into_bytes(),
            "png" => fig.png(),
            _ => return Err(curvefast::Error::Unsupported(format!("{}: the output must end in .svg or .png", o.display()))),
        };
        std::fs::write(o, bytes).map_err(|e| curvefast::Error::io(o, e))?;
        outln!("wrote {}", o.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// Legend names: the file names, or as many trailing path components as make them distinct
/// (a run and its reference are often both `DECK.out`).
fn legend_names(files: &[PathBuf]) -> Vec<String> {
    let parts: Vec<Vec<String>> =
        files.iter().map(|f| f.components().rev().map(|c| c.as_os_str().to_string_lossy().to_string()).collect()).collect();
    let max = parts.iter().map(Vec::len).max().unwrap_or(1);
    for n in 1..=max {
        let names: Vec<String> = parts.iter().map(|p| p.iter().take(n).rev().cloned().collect::<Vec<_>>().join("/")).collect();
        let distinct = names.iter().enumerate().all(|(i, a)| names.iter().skip(i + 1).all(|b| a != b));
        if distinct || n == max {
            return names;
        }
    }
    Vec::new()
}
