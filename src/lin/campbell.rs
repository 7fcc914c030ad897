//! Campbell diagrams: the deck linearized about a range of rotor speeds (an AnalMode 2 deck with
//! its own linearization settings, a time-marching deck with the set-up of [`super::setup`]),
//! the MBC3 eigenanalysis at each (Bir, NREL/TP-500-42553), the modes tracked from speed to
//! speed by an optimal assignment on the complex MAC of their MBC eigenvectors and frequency
//! continuity ([`super::track`]), and the speeds where a mode's damping changes sign.

use std::path::Path;

use rayon::prelude::*;
use serde::Serialize;

use super::mbc::{eigenanalysis, Eigen};
pub use super::setup::Setup;
use crate::input::deck::Deck;

/// The most operating points one `--rpm` range may ask for.
pub const MAX_POINTS: usize = 1000;

/// Parses `FROM:STEP:TO` (rpm): FROM >= 0, STEP > 0, TO >= FROM; the points FROM, FROM + STEP,
/// ... up to TO (TO included when the steps reach it).
pub fn parse_rpm(spec: &str) -> Result<Vec<f64>, String> {
    let bad = |why: &str| format!("--rpm \"{spec}\": {why} (expected FROM:STEP:TO in rpm, e.g. 0:2:24)");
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

/// Where a tracked mode's damping ratio changes sign from one rotor speed to the next: the
/// speed of the zero by linear interpolation (a stability boundary; downward: the mode goes
/// unstable with rising speed).
#[derive(Debug, Clone, Serialize)]
pub struct Crossing {
    pub mode: String,
    pub rpm: f64,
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
    pub rpm: Vec<f64>,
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

/// The Campbell diagram of the deck over `rpm`, the operating points in parallel (rayon); the
/// result does not depend on the order they finish in. The first failing point stops it.
/// An AnalMode 2 deck is linearized with its own linearization file and `setup` must be
/// `None`; a time-marching deck (AnalMode 1) with `setup` (default [`Setup::default`]), whose
/// files go into `dir` under `stem`.
pub fn campbell(deck_path: &Path, rpm: &[f64], setup: Option<&Setup>, dir: &Path, stem: &str) -> crate::Result<Campbell> {
    let mut deck = Deck::load(deck_path)?;
    let lines = if deck.primary.AnalMode == 2 {
        if setup.is_some() {
            return Err(crate::Error::Inconsistent(format!(
                "{}: AnalMode = 2: the deck's own linearization file ({}) sets the linearization; the time-marching options (--wind-speed, --pitch, --steady, --azimuths, --gj) are for AnalMode 1 decks",
                deck_path.display(),
                deck.primary.LinFile
            )));
        }
        Vec::new()
    } else {
        let s = setup.cloned().unwrap_or_default();
        let w = super::setup::apply(&mut deck, &s, dir, stem)?;
        let mut l = s.describe(&deck);
        l.push(format!("linearization file written: {}", w.linear.display()));
        if let Some(b) = w.blade {
            l.push(format!("blade variant written: {}", b.display()));
        }
        l
    };
    let points: Vec<crate::Result<Eigen>> = rpm.par_iter().map(|&r| eigen_of_deck(deck.clone(), deck_path, r)).collect();
    let points: Vec<Eigen> = points.into_iter().collect::<crate::Result<_>>()?;
    let modes = super::track::track(rpm, &points);
    let crossings = crossings(rpm, &modes);
    Ok(Campbell { deck: deck_path.display().to_string(), setup: lines, rpm: rpm.to_vec(), modes, crossings })
}

/// The sign changes of every tracked mode's damping ratio between neighbouring points.
pub fn crossings(rpm: &[f64], modes: &[TrackedMode]) -> Vec<Crossing> {
    let mut out = Vec::new();
    for m in modes {
        for i in 1..rpm.len() {
            let (Some(z0), Some(z1), Some(f0), Some(f1)) = (m.damping_ratio[i - 1], m.damping_ratio[i], m.frequency_hz[i - 1], m.frequency_hz[i]) else { continue };
            if (z0 >= 0.0) != (z1 >= 0.0) {
                let t = z0 / (z0 - z1);
                out.push(Crossing { mode: m.name.clone(), rpm: rpm[i - 1] + t * (rpm[i] - rpm[i - 1]), frequency_hz: f0 + t * (f1 - f0), downward: z1 < z0 });
            }
        }
    }
    out.sort_by(|a, b| a.rpm.total_cmp(&b.rpm));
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
    /// The CSV: one row per rotor speed; per mode its frequency (Hz) and damping ratio (-)
    /// columns, empty where the mode was not found.
    pub fn csv(&self) -> String {
        let mut s = String::from("rpm");
        for m in &self.modes {
            s.push_str(&format!(",{},{}", csv_field(&format!("{} (Hz)", m.name)), csv_field(&format!("{} damping ratio (-)", m.name))));
        }
        s.push('\n');
        let cell = |v: Option<f64>| v.map(|x| format!("{x:.6e}")).unwrap_or_default();
        for (i, r) in self.rpm.iter().enumerate() {
            s.push_str(&format!("{r}"));
            for m in &self.modes {
                s.push_str(&format!(",{},{}", cell(m.frequency_hz[i]), cell(m.damping_ratio[i])));
            }
            s.push('\n');
        }
        s
    }

    /// The plot: frequency against rotor speed per mode with the 1P, 3P and 6P lines, and below
    /// it the damping ratio (%) per mode.
    pub fn figure(&self) -> crate::post::plot::Figure {
        use crate::post::plot::{Chart, Figure, Series};
        let mut series: Vec<Series> = self
            .modes
            .iter()
            .map(|m| Series { name: m.name.clone(), x: self.rpm.clone(), y: m.frequency_hz.iter().map(|f| f.unwrap_or(f64::NAN)).collect() })
            .collect();
        for k in [1.0, 3.0, 6.0] {
            series.push(Series { name: format!("{k}P"), x: self.rpm.clone(), y: self.rpm.iter().map(|r| k * r / 60.0).collect() });
        }
        let title = format!("Campbell diagram: {}", Path::new(&self.deck).file_name().map(|f| f.to_string_lossy().to_string()).unwrap_or_default());
        let damping: Vec<Series> = self
            .modes
            .iter()
            .map(|m| Series { name: m.name.clone(), x: self.rpm.clone(), y: m.damping_ratio.iter().map(|z| z.map_or(f64::NAN, |z| 100.0 * z)).collect() })
            .collect();
        Figure {
            panels: vec![
                Chart { title, x_label: "rotor speed (rpm)".into(), y_label: "natural frequency (Hz)".into(), series, markers: true },
                Chart { title: "damping".into(), x_label: "rotor speed (rpm)".into(), y_label: "damping ratio (%)".into(), series: damping, markers: true },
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
    }
}
