//! Damage-equivalent loads (Larwood 2009, eqs. 4.1-4.6), from rainflow cycles.
//!
//! Miner's rule (4.1) with the Wöhler curve N = (Mu/Ma)^m (4.3-4.4) gives, for the damage of
//! `n_eq` equivalent cycles, the equivalent load (4.6): `Meq = (Σ n_i Ma_i^m / n_eq)^(1/m)`.
//! The ultimate load Mu cancels unless the Goodman mean correction is used.

use super::rainflow::Cycle;

/// Goodman correction of cycle ranges to a fixed mean: `S' = S (Lult - |Lmf|) / (Lult - |Lm|)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Goodman {
    /// Ultimate load of the channel (same units as the channel), > 0.
    pub ultimate: f64,
    /// The fixed mean every cycle is corrected to (commonly the channel's mean).
    pub fixed_mean: f64,
}

/// The range of a cycle after the optional Goodman correction. A cycle whose mean reaches the
/// ultimate load makes the correction infinite, as the formula says.
pub fn corrected_range(c: &Cycle, goodman: Option<&Goodman>) -> f64 {
    match goodman {
        None => c.range,
        Some(g) => c.range * (g.ultimate - g.fixed_mean.abs()) / (g.ultimate - c.mean.abs()),
    }
}

/// Equivalent load (eq. 4.6) for `n_eq` cycles at Wöhler exponent `m`, from cycles with counts.
pub fn damage_equivalent_load(cycles: &[Cycle], m: f64, n_eq: f64, goodman: Option<&Goodman>) -> f64 {
    if n_eq <= 0.0 || m <= 0.0 {
        return f64::NAN;
    }
    let damage: f64 = cycles.iter().map(|c| c.count * corrected_range(c, goodman).powf(m)).sum();
    (damage / n_eq).powf(1.0 / m)
}

/// Short-term DEL of one record: the equivalent number of cycles is `f_eq * duration`.
pub fn short_term_del(cycles: &[Cycle], m: f64, f_eq: f64, duration: f64, goodman: Option<&Goodman>) -> f64 {
    damage_equivalent_load(cycles, m, f_eq * duration, goodman)
}

/// The runs at one mean wind speed and the hours per year (or lifetime) they stand for.
#[derive(Debug, Clone)]
pub struct WeightedRuns<'a> {
    /// Cycles of each run at this wind speed.
    pub runs: Vec<&'a [Cycle]>,
    /// Total simulated seconds over those runs.
    pub simulated_seconds: f64,
    /// Hours the wind speed stands for (e.g. eq. 4.8).
    pub hours: f64,
}

/// Lifetime (or annual) DEL of eq. 4.6 over wind-speed groups: each group's counts are scaled
/// from its simulated time to its hours (the dissertation's 6/5 for five 10-minute runs, times
/// the hours per year), then summed, and referred to `n_eq` cycles (1e6 in the dissertation).
pub fn lifetime_del(groups: &[WeightedRuns<'_>], m: f64, n_eq: f64, goodman: Option<&Goodman>) -> f64 {
    let mut damage = 0.0;
    for g in groups {
        if g.simulated_seconds <= 0.0 {
            continue;
        }
        let scale = g.hours * 3600.0 / g.simulated_seconds;
        for run in &g.runs {
            damage += scale * run.iter().map(|c| c.count * corrected_range(c, goodman).powf(m)).sum::<f64>();
        }
    }
    (damage / n_eq).powf(1.0 / m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::post::rainflow::rainflow;

    #[test]
    fn del_of_constant_amplitude_is_the_range() {
        // 100 full cycles of range 2 in 100 s: at 1 Hz the DEL is the range for any m.
        let x: Vec<f64> = (0..=200).map(|i| if i % 2 == 0 { -1.0 } else { 1.0 }).collect();
        let c = rainflow(&x);
        for m in [3.0, 4.0, 10.0] {
            let d = short_term_del(&c, m, 1.0, 100.0, None);
            assert!((d - 2.0).abs() < 1e-2 * 2.0, "m={m}: {d}");
        }
    }

    #[test]
    fn hand_computed_mix() {
        let c = [
            Cycle { range: 1.0, mean: 0.0, count: 10.0 },
            Cycle { range: 3.0, mean: 0.0, count: 0.5 },
        ];
        let d = damage_equivalent_load(&c, 4.0, 5.0, None);
        let expect: f64 = ((10.0 + 0.5 * 81.0) / 5.0f64).powf(0.25);
        assert!((d - expect).abs() < 1e-12);
    }

    #[test]
    fn goodman_raises_cycles_with_larger_means() {
        let c = [Cycle { range: 1.0, mean: 50.0, count: 1.0 }];
        let g = Goodman { ultimate: 100.0, fixed_mean: 0.0 };
        assert!((corrected_range(&c[0], Some(&g)) - 2.0).abs() < 1e-12);
    }

    #[test]
    fn lifetime_scaling() {
        let c = [Cycle { range: 2.0, mean: 0.0, count: 600.0 }];
        // One 600-s run standing for 1 hour: 3600 cycles of range 2; n_eq = 3600 -> DEL = 2.
        let g = [WeightedRuns { runs: vec![&c[..]], simulated_seconds: 600.0, hours: 1.0 }];
        assert!((lifetime_del(&g, 4.0, 3600.0, None) - 2.0).abs() < 1e-12);
    }
}
