//! Campbell diagrams: the deck linearized about a range of rotor speeds (its own linearization
//! settings, the rotor speed set per point), the MBC3 eigenanalysis at each, and the modes
//! tracked from speed to speed by the modal assurance criterion (MAC) of their MBC
//! participations rather than by sort order, which crossing modes would swap.

use std::collections::HashMap;
use std::path::Path;

use rayon::prelude::*;
use serde::Serialize;

use super::mbc::{eigenanalysis, Eigen, Mode};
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

/// One tracked mode: its name (from the first point it appears at) and per rotor speed its
/// natural frequency (Hz) and damping ratio, `None` where it was not found.
#[derive(Debug, Clone, Serialize)]
pub struct TrackedMode {
    pub name: String,
    pub frequency_hz: Vec<Option<f64>>,
    pub damping_ratio: Vec<Option<f64>>,
}

/// A Campbell diagram.
#[derive(Debug, Clone, Serialize)]
pub struct Campbell {
    pub deck: String,
    pub rpm: Vec<f64>,
    pub modes: Vec<TrackedMode>,
}

/// The deck at `deck_path` linearized at rotor speed `rpm` (RotSpeed replaced; everything
/// else as the deck says) and its MBC3 eigenanalysis.
pub fn eigen_at(deck_path: &Path, rpm: f64) -> crate::Result<Eigen> {
    let mut deck = Deck::load(deck_path)?;
    // The reader keeps RotSpeed in rad/s.
    deck.primary.RotSpeed = rpm * std::f64::consts::PI / 30.0;
    let (model, _) = super::linearize_loaded(deck, deck_path)?;
    eigenanalysis(&model).map_err(|e| crate::Error::Inconsistent(format!("{} at {rpm} rpm: {e}", deck_path.display())))
}

/// The Campbell diagram of the deck over `rpm`, the operating points in parallel (rayon); the
/// result does not depend on the order they finish in. The first failing point stops it.
pub fn campbell(deck_path: &Path, rpm: &[f64]) -> crate::Result<Campbell> {
    if crate::input::fst::PrimaryFile::read(deck_path)?.AnalMode != 2 {
        return Err(crate::Error::Inconsistent(format!(
            "{}: AnalMode is not 2; a Campbell diagram takes the deck's linearization settings (AnalMode = 2 and its LinFile)",
            deck_path.display()
        )));
    }
    let points: Vec<crate::Result<Eigen>> = rpm.par_iter().map(|&r| eigen_at(deck_path, r)).collect();
    let points: Vec<Eigen> = points.into_iter().collect::<crate::Result<_>>()?;
    Ok(Campbell { deck: deck_path.display().to_string(), rpm: rpm.to_vec(), modes: track(&points) })
}

/// A mode's participation keyed by MBC coordinate name.
fn shape_of<'a>(e: &'a Eigen, m: &Mode) -> HashMap<&'a str, f64> {
    e.coordinates.iter().map(String::as_str).zip(m.shape.iter().copied()).collect()
}

/// The MAC of two participation vectors over their coordinate names: (a.b)^2 / (a.a b.b).
pub fn mac(a: &HashMap<&str, f64>, b: &HashMap<&str, f64>) -> f64 {
    let ab: f64 = a.iter().map(|(k, x)| x * b.get(k).copied().unwrap_or(0.0)).sum();
    let aa: f64 = a.values().map(|x| x * x).sum();
    let bb: f64 = b.values().map(|x| x * x).sum();
    if aa > 0.0 && bb > 0.0 {
        ab * ab / (aa * bb)
    } else {
        0.0
    }
}

/// Below this MAC a mode is not taken for the continuation of a track: it starts its own.
const MAC_MIN: f64 = 0.5;

/// Tracks the modes point by point: each point's modes are paired with the tracks seen last by
/// the largest MAC first (ties: the closer frequency), greedily; a mode left over starts a new
/// track, named by its largest participation (numbered when that name is taken).
fn track(points: &[Eigen]) -> Vec<TrackedMode> {
    let n = points.len();
    let mut tracks: Vec<TrackedMode> = Vec::new();
    // Per track: the point and mode it was last seen at.
    let mut last: Vec<(usize, usize)> = Vec::new();
    for (p, e) in points.iter().enumerate() {
        let mut pairs = Vec::new();
        for (t, &(lp, lm)) in last.iter().enumerate() {
            let prev = &points[lp];
            let a = shape_of(prev, &prev.modes[lm]);
            for (k, m) in e.modes.iter().enumerate() {
                let score = mac(&a, &shape_of(e, m));
                if score >= MAC_MIN {
                    let df = (m.natural_hz - prev.modes[lm].natural_hz).abs();
                    pairs.push((score, df, t, k));
                }
            }
        }
        pairs.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.total_cmp(&y.1)).then(x.2.cmp(&y.2)).then(x.3.cmp(&y.3)));
        let mut track_taken = vec![false; tracks.len()];
        let mut mode_of: Vec<Option<usize>> = vec![None; e.modes.len()];
        for &(_, _, t, k) in &pairs {
            if !track_taken[t] && mode_of[k].is_none() {
                track_taken[t] = true;
                mode_of[k] = Some(t);
            }
        }
        for (k, m) in e.modes.iter().enumerate() {
            let t = match mode_of[k] {
                Some(t) => t,
                None => {
                    let mut name = m.name.clone();
                    let mut i = 2;
                    while tracks.iter().any(|t| t.name == name) {
                        name = format!("{} ({i})", m.name);
                        i += 1;
                    }
                    tracks.push(TrackedMode { name, frequency_hz: vec![None; n], damping_ratio: vec![None; n] });
                    last.push((p, k));
                    tracks.len() - 1
                }
            };
            tracks[t].frequency_hz[p] = Some(m.natural_hz);
            tracks[t].damping_ratio[p] = Some(m.damping_ratio);
            last[t] = (p, k);
        }
    }
    tracks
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

    /// The plot: frequency against rotor speed per mode, and the 1P, 3P and 6P lines.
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
        Figure { panels: vec![Chart { title, x_label: "rotor speed (rpm)".into(), y_label: "natural frequency (Hz)".into(), series, markers: true }], width: 900, panel_height: 600 }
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
