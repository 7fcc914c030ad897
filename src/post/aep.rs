//! Annual energy production with a Rayleigh wind distribution (Larwood 2009, eqs. 4.7-4.9).

/// Rayleigh cumulative distribution (eq. 4.7): the fraction of time the wind is at or below
/// `v`, for annual mean speed `v_ave`: `F(V) = 1 - exp(-π/4 (V/Vave)²)`.
pub fn rayleigh_cdf(v: f64, v_ave: f64) -> f64 {
    if v <= 0.0 {
        return 0.0;
    }
    1.0 - (-std::f64::consts::FRAC_PI_4 * (v / v_ave).powi(2)).exp()
}

/// Hours per year at each bin speed (eq. 4.8): `8760 (F(V_i) - F(V_{i-1}))`, where the first
/// bin starts 1 m/s below the first speed (eq. 4.9) and each later bin at the previous speed.
/// Speeds must be increasing.
pub fn bin_hours(speeds: &[f64], v_ave: f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(speeds.len());
    let mut prev = speeds.first().map(|v| v - 1.0).unwrap_or(0.0);
    for &v in speeds {
        out.push(8760.0 * (rayleigh_cdf(v, v_ave) - rayleigh_cdf(prev, v_ave)));
        prev = v;
    }
    out
}

/// One point of a power curve: the mean wind speed of the bin and the mean generator power.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerPoint {
    pub wind_speed: f64,
    /// Mean power in the unit the caller uses (kW gives kWh).
    pub power: f64,
}

/// The result of an AEP computation, bin by bin.
#[derive(Debug, Clone, PartialEq)]
pub struct Aep {
    pub hours: Vec<f64>,
    pub energy: Vec<f64>,
    /// Sum of `energy`, times availability: the AEP (power unit × h).
    pub total: f64,
}

/// AEP: the sum over bins of mean power times the bin's hours (eq. 4.8), times availability.
/// Points are sorted by wind speed first.
pub fn annual_energy(points: &[PowerPoint], v_ave: f64, availability: f64) -> Aep {
    let mut pts = points.to_vec();
    pts.sort_by(|a, b| a.wind_speed.total_cmp(&b.wind_speed));
    let speeds: Vec<f64> = pts.iter().map(|p| p.wind_speed).collect();
    let hours = bin_hours(&speeds, v_ave);
    let energy: Vec<f64> = pts.iter().zip(&hours).map(|(p, h)| p.power * h).collect();
    let total = energy.iter().sum::<f64>() * availability;
    Aep { hours, energy, total }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rayleigh_mean_is_v_ave() {
        // Mean of the distribution = ∫ (1 - F) dV = Vave.
        let v_ave = 8.5;
        let dv = 1e-3;
        let mean: f64 = (0..200_000).map(|i| (1.0 - rayleigh_cdf((i as f64 + 0.5) * dv, v_ave)) * dv).sum();
        assert!((mean - v_ave).abs() < 1e-6, "{mean}");
    }

    #[test]
    fn synthetic_power_curve_by_hand() {
        // Hand calculation of eqs. 4.7-4.9 for three bins at Vave = 8.5 m/s.
        let pts = [
            PowerPoint { wind_speed: 5.0, power: 100.0 },
            PowerPoint { wind_speed: 7.0, power: 300.0 },
            PowerPoint { wind_speed: 9.0, power: 600.0 },
        ];
        let f = |v: f64| 1.0 - (-std::f64::consts::PI / 4.0 * (v / 8.5) * (v / 8.5)).exp();
        let h = [8760.0 * (f(5.0) - f(4.0)), 8760.0 * (f(7.0) - f(5.0)), 8760.0 * (f(9.0) - f(7.0))];
        let expect = 0.95 * (100.0 * h[0] + 300.0 * h[1] + 600.0 * h[2]);
        let a = annual_energy(&pts, 8.5, 0.95);
        assert!((a.total - expect).abs() < 1e-9 * expect);
        assert!((a.hours[1] - h[1]).abs() < 1e-9);
    }
}
