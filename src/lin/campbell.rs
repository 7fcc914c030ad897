//! Campbell diagrams: the deck linearized about a range of rotor speeds (an AnalMode 2 deck with
//! its own linearization settings, a time-marching deck with the set-up of [`super::setup`]) or,
//! for a time-marching deck, a range of steady wind speeds at one rotor speed, the MBC3
//! eigenanalysis at each (Bir, NREL/TP-500-42553), the modes tracked from point to point by an
//! optimal assignment on the complex MAC of their MBC eigenvectors and frequency continuity
//! ([`super::track`]), and the speeds where a mode's damping changes sign.

use std::path::Path;

use rayon::prelude::*;
use serde::Serialize;

use super::mbc::{eigenanalysis, Eigen};
pub use super::setup::{BladeVariant, Setup};
use crate::input::deck::Deck;

/// The most operating points one `--rpm` or `--wind` range may ask for.
pub const MAX_POINTS: usize = 1000;

/// Parses `FROM:STEP:TO` (rpm): FROM >= 0, STEP > 0, TO >= FROM; the points FROM, FROM + STEP,
/// ... up to TO (TO included when the steps reach it).
pub fn parse_rpm(spec: &str) -> Result<Vec<f64>, String> {
    parse_range(spec, "--rpm", "rpm, e.g. 0:2:24")
}

/// Parses a `--wind` range `FROM:STEP:TO` (m/s), as [`parse_rpm`].
pub fn parse_wind(spec: &str) -> Result<Vec<f64>, String> {
    parse_range(spec, "--wind", "m/s, e.g. 5:1:25")
}

/// `FROM:STEP:TO` of option `flag`; `unit` ends the message.
fn parse_range(spec: &str, flag: &str, unit: &str) -> Result<Vec<f64>, String> {
    let bad = |why: &str| format!("{flag} \"{spec}\": {why} (expected FROM:STEP:TO in {unit})");
    let parts: Vec<&str> = spec.split(':').collect();
    if parts.len() != 3 {
        return Err(bad(&format!("{} field(s), not 3", parts.len())));
    }
    let mut v = [0.0; 3];
    for (k, (p, what)) in parts.iter().zip(["FROM", "STEP", "TO"]).enumerate() {
        v[k] = p.trim().parse::<f64>().ok().filter(|x| x.is_finite()).ok_or_else(|| bad(&format!("{what} \"{p}\" is not a number")))?;
    }
    let [from, step, to] = v;
    if from < 0.0 {
        return Err(bad("FROM must be at least 0"));
    }
    if step <= 0.0 {
        return Err(bad("STEP must be positive"));
    }
    if to < from {
        return Err(bad("TO must be at least FROM"));
    }
    let n = ((to - from) / step + 1e-9).floor() as usize + 1;
    if n > MAX_POINTS {
        return Err(bad(&format!("{n} points, more than {MAX_POINTS}")));
    }
    Ok((0..n).map(|i| from + i as f64 * step).collect())
}

pub use super::track::TrackedMode;

/// What a diagram sweeps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Swept {
    /// Rotor speed (rpm), at one wind speed (or aerodynamics off).
    RotorSpeed,
    /// Steady hub-height wind speed (m/s), at one rotor speed.
    WindSpeed,
}

/// The operating points of a diagram.
#[derive(Debug, Clone, PartialEq)]
pub enum Sweep {
    /// These rotor speeds (rpm); the wind (if any) from the set-up.
    RotorSpeed(Vec<f64>),
    /// These steady wind speeds (m/s) at rotor speed `rpm` (time-marching decks only).
    WindSpeed { rpm: f64, wind: Vec<f64> },
}

/// Where a tracked mode's damping ratio changes sign from one point to the next: the rotor
/// speed and wind speed of the zero by linear interpolation (one of them fixed; a stability
/// boundary; downward: the mode goes unstable with rising speed).
#[derive(Debug, Clone, Serialize)]
pub struct Crossing {
    pub mode: String,
    pub rpm: f64,
    /// Wind speed at the zero (m/s); `None` with aerodynamics off or an AnalMode 2 deck.
    pub wind_speed: Option<f64>,
    /// Natural frequency at the zero (Hz), interpolated alike.
    pub frequency_hz: f64,
    /// True when damping falls through zero with rising rotor speed.
    pub downward: bool,
}

/// A Campbell diagram.
#[derive(Debug, Clone, Serialize)]
pub struct Campbell {
    pub deck: String,
    /// What the linearization set-up fixed (time-marching decks), one line each; empty for an
    /// AnalMode 2 deck, whose own linearization file rules.
    pub setup: Vec<String>,
    /// What the x axis is.
    pub swept: Swept,
    /// Rotor speed at each point (rpm).
    pub rpm: Vec<f64>,
    /// Steady wind speed at each point (m/s); `None` with aerodynamics off or an AnalMode 2 deck.
    pub wind_speed: Vec<Option<f64>>,
    pub modes: Vec<TrackedMode>,
    pub crossings: Vec<Crossing>,
}

/// The deck `deck` (loaded from `deck_path`, with its linearization file) linearized at rotor
/// speed `rpm` (RotSpeed replaced; everything else as the deck says) and its MBC3
/// eigenanalysis.
pub fn eigen_of_deck(mut deck: Deck, deck_path: &Path, rpm: f64) -> crate::Result<Eigen> {
    // The reader keeps RotSpeed in rad/s.
    deck.primary.RotSpeed = rpm * std::f64::consts::PI / 30.0;
    let (model, _) = super::linearize_loaded(deck, deck_path)?;
    eigenanalysis(&model).map_err(|e| crate::Error::Inconsistent(format!("{} at {rpm} rpm: {e}", deck_path.display())))
}

/// The deck at `deck_path` linearized at rotor speed `rpm` (an AnalMode 2 deck) and its MBC3
/// eigenanalysis.
pub fn eigen_at(deck_path: &Path, rpm: f64) -> crate::Result<Eigen> {
    eigen_of_deck(Deck::load(deck_path)?, deck_path, rpm)
}

/// The Campbell diagram of the deck over rotor speeds `rpm` ([`campbell_sweep`]).
pub fn campbell(deck_path: &Path, rpm: &[f64], setup: Option<&Setup>, dir: &Path, stem: &str) -> crate::Result<Campbell> {
    campbell_sweep(deck_path, &Sweep::RotorSpeed(rpm.to_vec()), setup, dir, stem)
}

/// The Campbell diagram of the deck over `sweep`, the operating points in parallel (rayon); the
/// result does not depend on the order they finish in. The first failing point stops it.
/// An AnalMode 2 deck is linearized with its own linearization file and `setup` must be
/// `None` (and the sweep over rotor speed); a time-marching deck (AnalMode 1) with `setup`
/// (default [`Setup::default`]), whose files go into `dir` under `stem`. A wind sweep gives
/// each point its own steady wind file (FAST_Lin.f90 CalcSteady needs a steady wind) and
/// ignores `setup.wind`.
pub fn campbell_sweep(deck_path: &Path, sweep: &Sweep, setup: Option<&Setup>, dir: &Path, stem: &str) -> crate::Result<Campbell> {
    let mut deck = Deck::load(deck_path)?;
    let wind_sweep = match sweep {
        Sweep::RotorSpeed(_) => None,
        Sweep::WindSpeed { wind, .. } => Some(wind.as_slice()),
    };
    let (lines, fixed_wind) = if deck.primary.AnalMode == 2 {
        if setup.is_some() || wind_sweep.is_some() {
            return Err(crate::Error::Inconsistent(format!(
                "{}: AnalMode = 2: the deck's own linearization file ({}) sets the linearization; the time-marching options (--wind, --wind-speed, --pitch, --steady, --azimuths, --gj, --tip-sweep) are for AnalMode 1 decks",
                deck_path.display(),
                deck.primary.LinFile
            )));
        }
        (Vec::new(), None)
    } else {
        let mut s = setup.cloned().unwrap_or_default();
        if let Some(w) = wind_sweep {
            // Aerodynamics on; each point's wind is written below.
            s.wind = Some(w.first().copied().unwrap_or(0.0));
        }
        let w = super::setup::apply(&mut deck, &s, dir, stem)?;
        let mut l = s.describe(&deck);
        if let (Some(w), Sweep::WindSpeed { rpm, .. }) = (wind_sweep, sweep) {
            let (lo, hi) = (w.first().copied().unwrap_or(0.0), w.last().copied().unwrap_or(0.0));
            for x in l.iter_mut().filter(|x| x.starts_with("aerodynamics on")) {
                *x = format!("aerodynamics on: steady uniform hub-height wind swept {lo} to {hi} m/s (no shear, one wind file per point), StallMod STEADY, InfModel EQUIL, AToler 1E-6");
            }
            l.push(format!("rotor speed fixed at {rpm} rpm (RotSpeed)"));
        }
        l.push(format!("linearization file written: {}", w.linear.display()));
        if let Some(b) = w.blade {
            l.push(format!("blade variant written: {}", b.display()));
        }
        (l, s.wind)
    };
    // Per point: (rotor speed, wind speed, the deck to linearize).
    let mut decks: Vec<(f64, Option<f64>, Deck)> = Vec::new();
    match sweep {
        Sweep::RotorSpeed(rpm) => decks.extend(rpm.iter().map(|&r| (r, fixed_wind, deck.clone()))),
        Sweep::WindSpeed { rpm, wind } => {
            for &v in wind {
                let mut d = deck.clone();
                super::setup::steady_wind(&mut d, v, &dir.join(format!("{stem}.campbell-wind-{v}.hh")))?;
                decks.push((*rpm, Some(v), d));
            }
        }
    }
    let points: Vec<crate::Result<Eigen>> = decks
        .par_iter()
        .map(|(r, v, d)| {
            eigen_of_deck(d.clone(), deck_path, *r).map_err(|e| match v {
                Some(v) if wind_sweep.is_some() => crate::Error::Inconsistent(format!("at wind speed {v} m/s: {e}")),
                _ => e,
            })
        })
        .collect();
    let points: Vec<Eigen> = points.into_iter().collect::<crate::Result<_>>()?;
    let rpm: Vec<f64> = decks.iter().map(|p| p.0).collect();
    let wind: Vec<Option<f64>> = decks.iter().map(|p| p.1).collect();
    let (swept, xs) = match sweep {
        Sweep::RotorSpeed(r) => (Swept::RotorSpeed, r.clone()),
        Sweep::WindSpeed { wind, .. } => (Swept::WindSpeed, wind.clone()),
    };
    let modes = super::track::track(&xs, &rpm, &points);
    let crossings = crossings(&rpm, &wind, &modes);
    Ok(Campbell { deck: deck_path.display().to_string(), setup: lines, swept, rpm, wind_speed: wind, modes, crossings })
}

/// The sign changes of every tracked mode's damping ratio between neighbouring points, rotor
/// speed `rpm`, wind speed `wind` and frequency interpolated linearly to the zero.
pub fn crossings(rpm: &[f64], wind: &[Option<f64>], modes: &[TrackedMode]) -> Vec<Crossing> {
    let mut out = Vec::new();
    for m in modes {
        for i in 1..rpm.len() {
            let (Some(z0), Some(z1), Some(f0), Some(f1)) = (m.damping_ratio[i - 1], m.damping_ratio[i], m.frequency_hz[i - 1], m.frequency_hz[i]) else { continue };
            if (z0 >= 0.0) != (z1 >= 0.0) {
                let t = z0 / (z0 - z1);
                let wind_speed = match (wind.get(i - 1).copied().flatten(), wind.get(i).copied().flatten()) {
                    (Some(a), Some(b)) => Some(a + t * (b - a)),
                    _ => None,
                };
                out.push(Crossing { mode: m.name.clone(), rpm: rpm[i - 1] + t * (rpm[i] - rpm[i - 1]), wind_speed, frequency_hz: f0 + t * (f1 - f0), downward: z1 < z0 });
            }
        }
    }
    out.sort_by(|a, b| a.rpm.total_cmp(&b.rpm).then(a.wind_speed.unwrap_or(0.0).total_cmp(&b.wind_speed.unwrap_or(0.0))));
    out
}

fn csv_field(s: &str) -> String {
    if s.contains([',', '"']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

impl Campbell {
    /// The swept values: rotor speeds (rpm) or wind speeds (m/s).
    pub fn x(&self) -> Vec<f64> {
        match self.swept {
            Swept::RotorSpeed => self.rpm.clone(),
            Swept::WindSpeed => self.wind_speed.iter().map(|v| v.unwrap_or(f64::NAN)).collect(),
        }
    }

    /// The x axis' label: the CSV's first column and the plot's axis.
    pub fn x_label(&self) -> &'static str {
        match self.swept {
            Swept::RotorSpeed => "rpm",
            Swept::WindSpeed => "wind speed (m/s)",
        }
    }

    /// The CSV: one row per point (rotor speed, or wind speed for a wind sweep); per mode its
    /// frequency (Hz) and damping ratio (-) columns, empty where the mode was not found.
    pub fn csv(&self) -> String {
        let mut s = String::from(self.x_label());
        for m in &self.modes {
            s.push_str(&format!(",{},{}", csv_field(&format!("{} (Hz)", m.name)), csv_field(&format!("{} damping ratio (-)", m.name))));
        }
        s.push('\n');
        let cell = |v: Option<f64>| v.map(|x| format!("{x:.6e}")).unwrap_or_default();
        for (i, r) in self.x().iter().enumerate() {
            s.push_str(&format!("{r}"));
            for m in &self.modes {
                s.push_str(&format!(",{},{}", cell(m.frequency_hz[i]), cell(m.damping_ratio[i])));
            }
            s.push('\n');
        }
        s
    }

    /// The plot: frequency against rotor speed (or wind speed) per mode with the 1P, 3P and 6P
    /// lines (horizontal in a wind sweep, the rotor speed being fixed), and below it the damping
    /// ratio (%) per mode.
    pub fn figure(&self) -> crate::post::plot::Figure {
        use crate::post::plot::{Chart, Figure, Series};
        let x = self.x();
        let mut series: Vec<Series> = self
            .modes
            .iter()
            .map(|m| Series { name: m.name.clone(), x: x.clone(), y: m.frequency_hz.iter().map(|f| f.unwrap_or(f64::NAN)).collect() })
            .collect();
        for k in [1.0, 3.0, 6.0] {
            series.push(Series { name: format!("{k}P"), x: x.clone(), y: self.rpm.iter().map(|r| k * r / 60.0).collect() });
        }
        let name = Path::new(&self.deck).file_name().map(|f| f.to_string_lossy().to_string()).unwrap_or_default();
        let (title, x_label) = match self.swept {
            Swept::RotorSpeed => (format!("Campbell diagram: {name}"), "rotor speed (rpm)"),
            Swept::WindSpeed => (format!("Campbell diagram: {name} at {} rpm", self.rpm.first().copied().unwrap_or(0.0)), "wind speed (m/s)"),
        };
        let damping: Vec<Series> = self
            .modes
            .iter()
            .map(|m| Series { name: m.name.clone(), x: x.clone(), y: m.damping_ratio.iter().map(|z| z.map_or(f64::NAN, |z| 100.0 * z)).collect() })
            .collect();
        Figure {
            panels: vec![
                Chart { title, x_label: x_label.into(), y_label: "natural frequency (Hz)".into(), series, markers: true },
                Chart { title: "damping".into(), x_label: x_label.into(), y_label: "damping ratio (%)".into(), series: damping, markers: true },
            ],
            width: 900,
            panel_height: 480,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rpm_ranges() {
        assert_eq!(parse_rpm("0:2:6").unwrap(), vec![0.0, 2.0, 4.0, 6.0]);
        assert_eq!(parse_rpm("0:0.1:0.3").unwrap().len(), 4);
        assert_eq!(parse_rpm("5:1:5").unwrap(), vec![5.0]);
        for (bad, why) in [("0:2", "2 field(s)"), ("a:1:2", "FROM \"a\""), ("0:0:5", "STEP must be positive"), ("5:1:2", "TO must be at least FROM"), ("-1:1:2", "FROM must be at least 0"), ("0:1e-6:10", "more than")] {
            let e = parse_rpm(bad).unwrap_err();
            assert!(e.contains(why) && e.contains("FROM:STEP:TO"), "{bad}: {e}");
        }
        assert_eq!(parse_wind("5:5:25").unwrap(), vec![5.0, 10.0, 15.0, 20.0, 25.0]);
        assert!(parse_wind("5:0:25").unwrap_err().starts_with("--wind \"5:0:25\""));
    }
}
