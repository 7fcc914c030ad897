//! Per-channel statistics of a time series, as NREL's Crunch reports them in `.sts` files.
//!
//! Crunch's conventions, confirmed against the CertTest `.sts` references: the standard
//! deviation divides by N - 1; skewness and kurtosis are the population third and fourth
//! central moments (divided by N) over that standard deviation cubed and to the fourth, the
//! kurtosis given as excess (minus 3); the mean-crossing frequency counts upward crossings of
//! the mean per second of record.

/// Statistics of one channel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stats {
    pub mean: f64,
    /// Sample standard deviation (divides by N - 1; 0 for a single sample).
    pub std: f64,
    pub min: f64,
    pub time_of_min: f64,
    pub max: f64,
    pub time_of_max: f64,
    /// `max - min`.
    pub max_range: f64,
    pub skewness: f64,
    /// Excess kurtosis.
    pub kurtosis: f64,
    /// Upward crossings of the mean per second.
    pub mean_cross_freq: f64,
}

/// Statistics of `values` sampled at `times` (same length, at least one sample). The first
/// occurrence of each extreme gives its time. A constant channel has zero skewness and kurtosis.
pub fn stats(times: &[f64], values: &[f64]) -> Option<Stats> {
    if values.is_empty() || times.len() != values.len() {
        return None;
    }
    let n = values.len() as f64;
    let mean = values.iter().sum::<f64>() / n;
    let (mut m2, mut m3, mut m4) = (0.0, 0.0, 0.0);
    for &v in values {
        let d = v - mean;
        m2 += d * d;
        m3 += d * d * d;
        m4 += d * d * d * d;
    }
    let std = if values.len() > 1 { (m2 / (n - 1.0)).sqrt() } else { 0.0 };
    let (skewness, kurtosis) = if std > 0.0 {
        (m3 / n / std.powi(3), m4 / n / std.powi(4) - 3.0)
    } else {
        (0.0, 0.0)
    };
    let (mut imin, mut imax) = (0, 0);
    for (i, &v) in values.iter().enumerate() {
        if v < values[imin] {
            imin = i;
        }
        if v > values[imax] {
            imax = i;
        }
    }
    let up_crossings = values.windows(2).filter(|w| w[0] < mean && w[1] >= mean).count();
    let duration = times[times.len() - 1] - times[0];
    let mean_cross_freq = if duration > 0.0 { up_crossings as f64 / duration } else { 0.0 };
    Some(Stats {
        mean,
        std,
        min: values[imin],
        time_of_min: times[imin],
        max: values[imax],
        time_of_max: times[imax],
        max_range: values[imax] - values[imin],
        skewness,
        kurtosis,
        mean_cross_freq,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn simple_series() {
        let s = stats(&[0.0, 1.0, 2.0, 3.0], &[1.0, 3.0, -1.0, 1.0]).unwrap();
        assert_eq!(s.mean, 1.0);
        assert!((s.std - (8.0f64 / 3.0).sqrt()).abs() < 1e-15);
        assert_eq!((s.min, s.time_of_min, s.max, s.time_of_max), (-1.0, 2.0, 3.0, 1.0));
        assert_eq!(s.max_range, 4.0);
        assert!(s.skewness.abs() < 1e-15);
        assert!(stats(&[], &[]).is_none());
    }

    #[test]
    fn uniform_ramp_matches_crunch() {
        // Test10.sts, Time row: 5..25 s in 0.1 s steps.
        let t: Vec<f64> = (0..=200).map(|i| 5.0 + 0.1 * i as f64).collect();
        let s = stats(&t, &t).unwrap();
        assert!((s.std - 5.817).abs() < 5e-4, "{}", s.std);
        assert!((s.kurtosis + 1.218).abs() < 5e-4, "{}", s.kurtosis);
        assert!((s.mean_cross_freq - 0.05).abs() < 1e-12);
    }
}
