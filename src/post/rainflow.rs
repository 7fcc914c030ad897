//! Rainflow cycle counting (ASTM E1049-85, section 5.4.4), as NREL's Crunch used it for the
//! damage-equivalent loads of the dissertation's chapter 4.

/// One counted cycle: its range (peak to valley), its mean, and its count (1.0 or 0.5).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cycle {
    pub range: f64,
    pub mean: f64,
    pub count: f64,
}

/// Reduces a load history to its turning points (peaks and valleys). The first and last
/// points are kept; runs of equal values count once.
pub fn turning_points(x: &[f64]) -> Vec<f64> {
    let mut tp: Vec<f64> = Vec::with_capacity(x.len() / 2 + 2);
    for &v in x {
        if !v.is_finite() {
            continue;
        }
        match tp.len() {
            0 => tp.push(v),
            1 => {
                if v != tp[0] {
                    tp.push(v)
                }
            }
            n => {
                let (a, b) = (tp[n - 2], tp[n - 1]);
                if v == b {
                    continue;
                }
                // Still moving in the same direction: the last point was not a turning point.
                if (b - a) * (v - b) > 0.0 {
                    tp[n - 1] = v;
                } else {
                    tp.push(v);
                }
            }
        }
    }
    tp
}

/// Counts cycles by the ASTM E1049-85 rainflow procedure (5.4.4):
/// with X the most recent range and Y the one before it, while X >= Y, Y is counted as one
/// cycle and its two points removed, unless Y contains the starting point, in which case Y is
/// counted as a half cycle and its first point removed. Ranges left at the end are half cycles.
pub fn rainflow(x: &[f64]) -> Vec<Cycle> {
    let tp = turning_points(x);
    let mut cycles = Vec::new();
    let mut stack: Vec<f64> = Vec::with_capacity(tp.len());
    // Index in `stack` of the starting point S (always 0 while S is on the stack).
    for &p in &tp {
        stack.push(p);
        while stack.len() >= 3 {
            let n = stack.len();
            let x_range = (stack[n - 1] - stack[n - 2]).abs();
            let y_range = (stack[n - 2] - stack[n - 3]).abs();
            if x_range < y_range {
                break;
            }
            let (a, b) = (stack[n - 3], stack[n - 2]);
            if n == 3 {
                // Y contains the starting point.
                cycles.push(Cycle { range: y_range, mean: 0.5 * (a + b), count: 0.5 });
                stack.remove(0);
            } else {
                cycles.push(Cycle { range: y_range, mean: 0.5 * (a + b), count: 1.0 });
                let last = stack[n - 1];
                stack.truncate(n - 3);
                stack.push(last);
            }
        }
    }
    for w in stack.windows(2) {
        cycles.push(Cycle { range: (w[1] - w[0]).abs(), mean: 0.5 * (w[0] + w[1]), count: 0.5 });
    }
    cycles
}

/// Bins cycles into `n_bins` equal-width range bins from zero to the largest range, each
/// represented by its bin's mid-range (Crunch's load levels; the dissertation used 30).
/// Means are count-weighted per bin. Empty bins are dropped.
pub fn bin_cycles(cycles: &[Cycle], n_bins: usize) -> Vec<Cycle> {
    let max = cycles.iter().map(|c| c.range).fold(0.0, f64::max);
    if n_bins == 0 || max <= 0.0 {
        return cycles.iter().filter(|c| c.range > 0.0).copied().collect();
    }
    let width = max / n_bins as f64;
    let mut count = vec![0.0; n_bins];
    let mut mean_sum = vec![0.0; n_bins];
    for c in cycles {
        let i = ((c.range / width) as usize).min(n_bins - 1);
        count[i] += c.count;
        mean_sum[i] += c.count * c.mean;
    }
    (0..n_bins)
        .filter(|&i| count[i] > 0.0)
        .map(|i| Cycle { range: (i as f64 + 0.5) * width, mean: mean_sum[i] / count[i], count: count[i] })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// ASTM E1049-85 figure 6 / table 4: the textbook rainflow example.
    #[test]
    fn astm_e1049_example() {
        let x = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];
        let cycles = rainflow(&x);
        let mut by_range = std::collections::BTreeMap::new();
        for c in &cycles {
            *by_range.entry(c.range as i64).or_insert(0.0) += c.count;
        }
        let expected: std::collections::BTreeMap<i64, f64> =
            [(3, 0.5), (4, 1.5), (6, 0.5), (8, 1.0), (9, 0.5)].into_iter().collect();
        assert_eq!(by_range, expected);
        let total: f64 = cycles.iter().map(|c| c.count).sum();
        assert_eq!(total, 4.0);
    }

    #[test]
    fn turning_points_drop_monotone_runs_and_plateaus() {
        assert_eq!(turning_points(&[0.0, 1.0, 2.0, 2.0, 1.0, 1.0, 3.0]), vec![0.0, 2.0, 1.0, 3.0]);
        assert_eq!(turning_points(&[1.0, 1.0, 1.0]), vec![1.0]);
    }

    #[test]
    fn sine_gives_one_full_cycle_per_period() {
        let x: Vec<f64> = (0..=4000).map(|i| (i as f64 * 0.01 * std::f64::consts::PI).sin()).collect();
        let c = rainflow(&x);
        let full: f64 = c.iter().filter(|c| (c.range - 2.0).abs() < 1e-6).map(|c| c.count).sum();
        assert!((full - 20.0).abs() <= 0.5, "{full}");
    }

    #[test]
    fn binning_keeps_counts() {
        let x = [-2.0, 1.0, -3.0, 5.0, -1.0, 3.0, -4.0, 4.0, -2.0];
        let c = rainflow(&x);
        let b = bin_cycles(&c, 3);
        assert_eq!(b.iter().map(|c| c.count).sum::<f64>(), 4.0);
        assert!(b.iter().all(|c| c.range <= 9.0));
    }
}
