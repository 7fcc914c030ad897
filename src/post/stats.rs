//! Per-channel statistics of a time series, as NREL's Crunch reports them.

/// Mean, standard deviation, extremes and their times.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stats {
    pub mean: f64,
    /// Population standard deviation (divides by N), as Crunch computes it.
    pub std: f64,
    pub min: f64,
    pub time_of_min: f64,
    pub max: f64,
    pub time_of_max: f64,
}

/// Statistics of `values` sampled at `times` (same length, at least one sample). The first
/// occurrence of each extreme gives its time.
pub fn stats(times: &[f64], values: &[f64]) -> Option<Stats> {
    if values.is_empty() || times.len() != values.len() {
        return None;
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let var = values.iter().map(|v| (v - mean) * (v - mean)).sum::<f64>() / n;
    let (mut imin, mut imax) = (0, 0);
    for (i, &v) in values.iter().enumerate() {
        if v < values[imin] {
            imin = i;
        }
        if v > values[imax] {
            imax = i;
        }
    }
    Some(Stats {
        mean,
        std: var.sqrt(),
        min: values[imin],
        time_of_min: times[imin],
        max: values[imax],
        time_of_max: times[imax],
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simple_series() {
        let s = stats(&[0.0, 1.0, 2.0, 3.0], &[1.0, 3.0, -1.0, 1.0]).unwrap();
        assert_eq!(s.mean, 1.0);
        assert!((s.std - 2.0f64.sqrt()).abs() < 1e-15);
        assert_eq!((s.min, s.time_of_min, s.max, s.time_of_max), (-1.0, 2.0, 3.0, 1.0));
        assert!(stats(&[], &[]).is_none());
    }
}
