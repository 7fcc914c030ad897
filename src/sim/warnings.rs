//! Warnings for inputs FAST never bounded but no turbine has: a hub height, a mass or stiffness
//! scaling or a mass many orders of magnitude away from the turbine's size. Each is logged once
//! per prepared run, naming the file, the line, the variable and the value; results are never
//! changed.

use crate::input::deck::Deck;
use crate::model::Turbine;

/// How far (as a factor either way) an adjustment factor (AdjBlMs, AdjFlSt, ..., AdjSSSt) may
/// stray from 1 before it is called absurd.
const ADJ_FACTOR: f64 = 1e3;
/// Component masses over the size-scaled mass `TipRad^2.5` (kg): blades of CertTest and of the
/// NREL 5 MW turbine lie near 0.5-1.3, nacelles and towers at 1-10; this bound is three or more
/// orders of magnitude beyond.
const MASS_RATIO_LOW: f64 = 1e-3;
const MASS_RATIO_HIGH: f64 = 1e4;
/// Lengths past which no wind turbine lies (m).
const MAX_LENGTH: f64 = 1e4;

/// The warnings of [`warn_absurd`] as sentences (so tests can read them).
pub fn absurd_inputs(deck: &Deck, t: &Turbine) -> Vec<String> {
    let mut out = Vec::new();
    let fst = &deck.primary;
    let at = |path: &std::path::Path, line: Option<usize>| match line {
        Some(l) => format!("{}:{l}", path.display()),
        None => path.display().to_string(),
    };
    let hub = fst.hub_height();
    for (name, v) in [("TipRad", fst.TipRad), ("TowerHt", fst.TowerHt), ("HubRad", fst.HubRad), ("OverHang", fst.OverHang), ("Twr2Shft", fst.Twr2Shft)] {
        if v.abs() > MAX_LENGTH {
            out.push(format!("{}: {name} = {v:e} m is beyond any wind turbine ({MAX_LENGTH} m); results will be meaningless", at(&fst.path, fst.line_of(name))));
        }
    }
    if let Some(ad) = &deck.aerodyn {
        if hub > 0.0 && !(ad.HH > 0.1 * hub && ad.HH < 10.0 * hub) {
            out.push(format!(
                "{}: HH = {:e} m (the wind's reference height) is far from the hub height {hub:.2} m of {} (TowerHt + Twr2Shft + OverHang sin(ShftTilt)); the wind will be sheared to that height",
                at(&ad.path, ad.line_of("HH")),
                ad.HH,
                fst.path.display()
            ));
        }
    }
    let mut seen = Vec::new();
    for (b, path) in deck.blades.iter().zip(&deck.paths.blades) {
        if seen.contains(&path) {
            continue;
        }
        seen.push(path);
        for (name, v) in [("AdjBlMs", b.AdjBlMs), ("AdjFlSt", b.AdjFlSt), ("AdjEdSt", b.AdjEdSt)] {
            if !(v >= 1.0 / ADJ_FACTOR && v <= ADJ_FACTOR) {
                out.push(format!("{}: {name} = {v:e} scales the blade by more than {ADJ_FACTOR:e} either way", at(path, b.lines.find(name))));
            }
        }
    }
    let tw = &deck.tower;
    for (name, v) in [("AdjTwMa", tw.AdjTwMa), ("AdjFASt", tw.AdjFASt), ("AdjSSSt", tw.AdjSSSt)] {
        if !(v >= 1.0 / ADJ_FACTOR && v <= ADJ_FACTOR) {
            out.push(format!("{}: {name} = {v:e} scales the tower by more than {ADJ_FACTOR:e} either way", at(&deck.paths.tower, tw.lines.find(name))));
        }
    }
    let r = fst.TipRad.abs();
    if r > 0.0 && r.is_finite() {
        let scale = r.powf(2.5);
        let m = &t.mass;
        let cite_blades = deck.paths.blades.first().map(|p| p.display().to_string()).unwrap_or_default();
        for (k, bm) in m.BldMass.iter().enumerate() {
            let ratio = bm / scale;
            if !(ratio >= MASS_RATIO_LOW && ratio <= MASS_RATIO_HIGH) {
                out.push(format!(
                    "blade {} weighs {bm:.4e} kg (BMassDen x AdjBlMs of {cite_blades}, integrated), {ratio:.1e} times TipRad^2.5 = {scale:.3e} for TipRad = {r} m: off by orders of magnitude for a rotor of this size",
                    k + 1
                ));
                break;
            }
        }
        for (name, v) in [("HubMass", m.HubMass), ("NacMass", m.NacMass), ("YawBrMass", m.YawBrMass)] {
            if v / scale > MASS_RATIO_HIGH {
                out.push(format!(
                    "{}: {name} = {v:e} kg is {:.1e} times TipRad^2.5 = {scale:.3e}: off by orders of magnitude for a rotor of TipRad = {r} m",
                    at(&fst.path, fst.line_of(name)),
                    v / scale
                ));
            }
        }
        let ratio = m.TwrMass / scale;
        if m.TwrMass > 0.0 && !(ratio >= MASS_RATIO_LOW && ratio <= MASS_RATIO_HIGH) {
            out.push(format!(
                "the tower weighs {:.4e} kg (TMassDen x AdjTwMa of {}, integrated), {ratio:.1e} times TipRad^2.5 = {scale:.3e}: off by orders of magnitude for a rotor of TipRad = {r} m",
                m.TwrMass,
                deck.paths.tower.display()
            ));
        }
    }
    out
}

/// Logs [`absurd_inputs`] (once each: this runs once per prepared run).
pub fn warn_absurd(deck: &Deck, t: &Turbine) {
    for w in absurd_inputs(deck, t) {
        log::warn!("{w}");
    }
}

/// |RotCp| beyond this at the end of a run is warned about (Betz: 0.593).
#[allow(non_upper_case_globals)]
pub const RotCp_ABSURD: f64 = 5.0;

/// The rotor power coefficient at the end of a run with induction on (wake model not NONE),
/// warned about far past the Betz limit (HH = 1e30 gives RotCp 1.8e16), or when not finite.
pub fn rotor_cp_warning(rot_cp: f64, time: f64) -> Option<String> {
    // Transients (a gust, a direction change, a shut-down in low wind) can put the
    // instantaneous RotCp above 1 for real (the rotor gives up kinetic energy; CertTest 16 ends
    // at 1.35), so only a value no transient reaches is flagged.
    (rot_cp.abs() > RotCp_ABSURD || !rot_cp.is_finite()).then(|| {
        format!("the rotor power coefficient RotCp = {rot_cp:.4e} at the end of the run (t = {time:.3} s) is far beyond what any rotor reaches, even in a transient: check the wind (HH, WindFile), the air density (AirDens) and the rotor's inputs")
    })
}

#[cfg(test)]
mod rotor_cp_tests {
    use super::*;

    #[test]
    fn only_absurd_or_non_finite_rotcp_warns() {
        assert!(rotor_cp_warning(0.48, 10.0).is_none());
        // CertTest 16's last row (extreme direction change): a real transient, no warning.
        assert!(rotor_cp_warning(1.3497, 20.0).is_none());
        assert!(rotor_cp_warning(1.8e16, 20.0).unwrap().contains("RotCp = 1.8000e16"));
        assert!(rotor_cp_warning(f64::NAN, 20.0).is_some());
    }
}
