//! `curvefast aep`: annual energy production from a power curve and a Rayleigh distribution
//! (Larwood 2009, eqs. 4.7-4.9).

use std::collections::BTreeMap;
use std::process::ExitCode;

use curvefast::output::out_file::OutFile;
use curvefast::post::aep::{annual_energy, PowerPoint};

#[derive(clap::Args)]
pub struct Args {
    /// Power-curve points, each `SPEED:POWER` (m/s : kW) or `SPEED=FILE.out` (the mean of the
    /// power channel over the file; several files at one speed are averaged).
    #[arg(required = true)]
    pub points: Vec<String>,
    /// Annual mean wind speed of the Rayleigh distribution (m/s); 8.5 is IEC class II.
    #[arg(long, default_value_t = 8.5)]
    pub vave: f64,
    /// Availability factor applied to the total.
    #[arg(long, default_value_t = 1.0)]
    pub availability: f64,
    /// Power channel read from `.out` files.
    #[arg(long, default_value = "GenPwr")]
    pub channel: String,
    /// Print JSON instead of a table.
    #[arg(long)]
    pub json: bool,
}

fn bad(msg: String) -> curvefast::Error {
    curvefast::Error::Unsupported(msg)
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    if !(args.vave > 0.0) || !(0.0..=1.0).contains(&args.availability) {
        return Err(bad("--vave must be > 0 and --availability within 0..1".into()));
    }
    // Speed (as text, to group exactly) -> powers.
    let mut by_speed: BTreeMap<String, (f64, Vec<f64>)> = BTreeMap::new();
    for p in &args.points {
        let (speed, power) = if let Some((v, file)) = p.split_once('=') {
            let out = OutFile::read(std::path::Path::new(file))?;
            let col = out
                .column(&args.channel)
                .ok_or_else(|| bad(format!("{file}: no channel named {}", args.channel)))?;
            if col.is_empty() {
                return Err(bad(format!("{file}: no data rows")));
            }
            (v, col.iter().sum::<f64>() / col.len() as f64)
        } else if let Some((v, pw)) = p.split_once(':') {
            (v, pw.trim().parse::<f64>().map_err(|_| bad(format!("power in \"{p}\" is not a number")))?)
        } else {
            return Err(bad(format!("point \"{p}\" is neither SPEED:POWER nor SPEED=FILE.out")));
        };
        let v: f64 = speed.trim().parse().map_err(|_| bad(format!("wind speed in \"{p}\" is not a number")))?;
        by_speed.entry(format!("{v}")).or_insert((v, Vec::new())).1.push(power);
    }
    let points: Vec<PowerPoint> = by_speed
        .values()
        .map(|(v, ps)| PowerPoint { wind_speed: *v, power: ps.iter().sum::<f64>() / ps.len() as f64 })
        .collect();
    let aep = annual_energy(&points, args.vave, args.availability);
    let mut pts = points.clone();
    pts.sort_by(|a, b| a.wind_speed.total_cmp(&b.wind_speed));
    if args.json {
        let bins: Vec<_> = pts
            .iter()
            .zip(aep.hours.iter().zip(&aep.energy))
            .map(|(p, (h, e))| serde_json::json!({"wind_speed": p.wind_speed, "power": p.power, "hours": h, "energy": e}))
            .collect();
        let doc = serde_json::json!({"vave": args.vave, "availability": args.availability, "bins": bins, "aep": aep.total});
        outln!("{}", serde_json::to_string_pretty(&doc).expect("JSON of numbers"));
    } else {
        outln!("{:>8} {:>12} {:>10} {:>14}", "V (m/s)", "P (kW)", "hours", "energy (kWh)");
        for (p, (h, e)) in pts.iter().zip(aep.hours.iter().zip(&aep.energy)) {
            outln!("{:>8.2} {:>12.3} {:>10.2} {:>14.1}", p.wind_speed, p.power, h, e);
        }
        outln!("AEP = {:.1} kWh (Vave {} m/s, availability {})", aep.total, args.vave, args.availability);
    }
    Ok(ExitCode::SUCCESS)
}
