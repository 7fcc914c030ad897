//! Spectral estimates of sampled signals: Welch's averaged, windowed periodogram (one-sided PSD)
//! and the coherence of two signals, FFTs through `realfft`. Used by `curvefast plot` and
//! `crunch` on wind files; the IEC coherence curve TurbSim's generator targets is here too.
//!
//! Conventions: the mean of each segment is removed; the one-sided PSD `S(f_k)` at
//! `f_k = k / (L dt)` satisfies `Σ_k S(f_k) df = variance` exactly for one rectangular
//! segment (Parseval), `df = 1 / (L dt)`; for a Hann window the scaling divides by the
//! window's mean square, so the level of white noise is `2 σ² dt` either way.

use realfft::RealFftPlanner;

/// Segment window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Window {
    Rect,
    Hann,
}

/// A one-sided spectral estimate at `f` (Hz, from 0 to Nyquist).
#[derive(Debug, Clone, PartialEq)]
pub struct Spectrum {
    pub f: Vec<f64>,
    pub s: Vec<f64>,
    /// Number of segments averaged.
    pub segments: usize,
}

fn window(w: Window, l: usize) -> Vec<f64> {
    match w {
        Window::Rect => vec![1.0; l],
        // Periodic Hann (the form whose 50 % overlaps sum to a constant).
        Window::Hann => (0..l).map(|i| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / l as f64).cos()).collect(),
    }
}

/// Start indices of segments of length `l` over `n` samples with 50 % overlap (Hann) or none.
fn starts(n: usize, l: usize, w: Window) -> Vec<usize> {
    let step = if w == Window::Hann { (l / 2).max(1) } else { l };
    (0..).map(|k| k * step).take_while(|&s| s + l <= n).collect()
}

/// Windowed FFTs of the segments of `x` (mean removed per segment).
fn segment_ffts(x: &[f64], l: usize, w: Window) -> Vec<Vec<realfft::num_complex::Complex<f64>>> {
    let win = window(w, l);
    let fft = RealFftPlanner::<f64>::new().plan_fft_forward(l);
    let mut buf = fft.make_input_vec();
    starts(x.len(), l, w)
        .into_iter()
        .map(|s| {
            let seg = &x[s..s + l];
            let m = seg.iter().sum::<f64>() / l as f64;
            for (b, (v, wi)) in buf.iter_mut().zip(seg.iter().zip(&win)) {
                *b = (v - m) * wi;
            }
            let mut out = fft.make_output_vec();
            fft.process(&mut buf, &mut out).expect("FFT sizes");
            out
        })
        .collect()
}

/// The segment length used for `n` samples split in about `nseg` non-overlapping lengths
/// (at least 2 samples, even).
pub fn segment_length(n: usize, nseg: usize) -> usize {
    let l = n / nseg.max(1);
    (l - l % 2).max(2)
}

/// One-sided cross-spectrum of `x` and `y` (same length, sample step `dt`) by Welch's method
/// with segments of `l` samples (`l` even, at most the length).
fn cross(x: &[f64], y: &[f64], dt: f64, l: usize, w: Window) -> (Vec<f64>, Vec<realfft::num_complex::Complex<f64>>, usize) {
    let win = window(w, l);
    let u = win.iter().map(|v| v * v).sum::<f64>() / l as f64;
    let fx = segment_ffts(x, l, w);
    let fy = if std::ptr::eq(x, y) { fx.clone() } else { segment_ffts(y, l, w) };
    let nf = l / 2 + 1;
    let mut s = vec![realfft::num_complex::Complex::new(0.0, 0.0); nf];
    for (a, b) in fx.iter().zip(&fy) {
        for k in 0..nf {
            s[k] += a[k] * b[k].conj();
        }
    }
    let nseg = fx.len();
    let scale = dt / (l as f64 * u * nseg.max(1) as f64);
    for (k, v) in s.iter_mut().enumerate() {
        let one_sided = if k == 0 || (l % 2 == 0 && k == nf - 1) { 1.0 } else { 2.0 };
        *v *= scale * one_sided;
    }
    let f = (0..nf).map(|k| k as f64 / (l as f64 * dt)).collect();
    (f, s, nseg)
}

/// Welch PSD of `x` (sample step `dt`) with segments of `l` samples.
pub fn psd(x: &[f64], dt: f64, l: usize, w: Window) -> Spectrum {
    let l = l.min(x.len() - x.len() % 2).max(2);
    let (f, s, segments) = cross(x, x, dt, l, w);
    Spectrum { f, s: s.iter().map(|c| c.re).collect(), segments }
}

/// Coherence of `x` and `y` with segments of `l` samples: the real part of the normalised
/// cross-spectrum, `Re S_xy / sqrt(S_xx S_yy)` (what Veers' method makes equal to the target
/// coherence, a real function), and its magnitude-squared form `|S_xy|² / (S_xx S_yy)`.
pub fn coherence(x: &[f64], y: &[f64], dt: f64, l: usize, w: Window) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let n = x.len().min(y.len());
    let l = l.min(n - n % 2).max(2);
    let (f, sxy, _) = cross(&x[..n], &y[..n], dt, l, w);
    let (_, sxx, _) = cross(&x[..n], &x[..n], dt, l, w);
    let (_, syy, _) = cross(&y[..n], &y[..n], dt, l, w);
    let mut re = Vec::with_capacity(f.len());
    let mut msc = Vec::with_capacity(f.len());
    for k in 0..f.len() {
        let d = (sxx[k].re * syy[k].re).sqrt();
        re.push(if d > 0.0 { sxy[k].re / d } else { 0.0 });
        msc.push(if d > 0.0 { sxy[k].norm_sqr() / (d * d) } else { 0.0 });
    }
    (f, re, msc)
}

/// IEC 61400-1 exponential coherence as TurbSim applies it:
/// `exp(-a sqrt((f r / U)² + (b r)²))` for separation `r` (m), mean speed `U` (m/s), decrement
/// `a` and offset `b` (1/m; 0.12/Lc in the standard).
pub fn iec_coherence(f: f64, r: f64, u: f64, a: f64, b: f64) -> f64 {
    (-a * ((f * r / u).powi(2) + (b * r).powi(2)).sqrt()).exp()
}

/// Sample moments: mean, standard deviation (N - 1), skewness, kurtosis (not excess: 3 for a
/// Gaussian), the population moments over the sample standard deviation, as Crunch does.
pub fn moments(x: &[f64]) -> [f64; 4] {
    let n = x.len() as f64;
    let m = x.iter().sum::<f64>() / n;
    let (mut m2, mut m3, mut m4) = (0.0, 0.0, 0.0);
    for v in x {
        let d = v - m;
        m2 += d * d;
        m3 += d * d * d;
        m4 += d * d * d * d;
    }
    let sd = if n > 1.0 { (m2 / (n - 1.0)).sqrt() } else { 0.0 };
    if sd == 0.0 {
        return [m, 0.0, 0.0, 0.0];
    }
    [m, sd, m3 / n / sd.powi(3), m4 / n / sd.powi(4)]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Deterministic standard normal numbers (splitmix64 + Box-Muller).
    fn normals(n: usize, seed: u64) -> Vec<f64> {
        let mut s = seed;
        let mut next = || {
            s = s.wrapping_add(0x9E3779B97F4A7C15);
            let mut z = s;
            z = (z ^ (z >> 30)).wrapping_mul(0xBF58476D1CE4E5B9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94D049BB133111EB);
            ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
        };
        (0..n).map(|_| (-2.0 * (1.0 - next()).ln()).sqrt() * (std::f64::consts::TAU * next()).cos()).collect()
    }

    #[test]
    fn parseval_single_rectangular_segment() {
        let x: Vec<f64> = normals(1024, 1).iter().map(|v| 3.0 + 2.0 * v).collect();
        let dt = 0.05;
        let p = psd(&x, dt, x.len(), Window::Rect);
        assert_eq!(p.segments, 1);
        let df = p.f[1];
        let total: f64 = p.s.iter().sum::<f64>() * df;
        let m = x.iter().sum::<f64>() / x.len() as f64;
        let var = x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len() as f64;
        assert!((total - var).abs() < 1e-12 * var, "{total} vs {var}");
        assert!(p.s[0].abs() < 1e-20, "mean removed");
    }

    #[test]
    fn sine_peak_at_its_frequency_with_its_power() {
        let dt = 0.01;
        let (a, f0) = (1.5, 2.5);
        let x: Vec<f64> = (0..4096).map(|i| a * (std::f64::consts::TAU * f0 * i as f64 * dt).sin()).collect();
        for w in [Window::Rect, Window::Hann] {
            let p = psd(&x, dt, 1024, w);
            let k = (0..p.s.len()).max_by(|&i, &j| p.s[i].total_cmp(&p.s[j])).unwrap();
            assert!((p.f[k] - f0).abs() <= p.f[1] / 2.0, "{w:?}: peak at {} Hz", p.f[k]);
            let power: f64 = p.s.iter().sum::<f64>() * p.f[1];
            assert!((power - a * a / 2.0).abs() < 0.01 * a * a / 2.0, "{w:?}: power {power}");
        }
    }

    #[test]
    fn white_noise_level() {
        let (dt, sigma) = (0.1, 0.7);
        let x: Vec<f64> = normals(1 << 16, 7).iter().map(|v| sigma * v).collect();
        let expect = 2.0 * sigma * sigma * dt;
        for w in [Window::Rect, Window::Hann] {
            let p = psd(&x, dt, 256, w);
            assert!(p.segments >= 256);
            let inner = &p.s[1..p.s.len() - 1];
            let mean = inner.iter().sum::<f64>() / inner.len() as f64;
            assert!((mean / expect - 1.0).abs() < 0.02, "{w:?}: level {mean} vs {expect}");
            // Each bin an average of >= 256 chi-square(2) estimates: within 30 %.
            assert!(inner.iter().all(|s| (s / expect - 1.0).abs() < 0.3), "{w:?}");
        }
    }

    #[test]
    fn coherence_of_mixed_signals() {
        let n = 1 << 15;
        let (a, b, c) = (normals(n, 11), normals(n, 12), normals(n, 13));
        let dt = 0.05;
        // x = a, y = rho a + sqrt(1 - rho^2) b: coherence rho at every frequency.
        let rho: f64 = 0.6;
        let y: Vec<f64> = a.iter().zip(&b).map(|(p, q)| rho * p + (1.0 - rho * rho).sqrt() * q).collect();
        let (_, re, msc) = coherence(&a, &y, dt, 256, Window::Hann);
        let inner = &re[1..re.len() - 1];
        let mean = inner.iter().sum::<f64>() / inner.len() as f64;
        assert!((mean - rho).abs() < 0.02, "{mean}");
        let (_, re0, _) = coherence(&a, &c, dt, 256, Window::Hann);
        assert!(re0[1..re0.len() - 1].iter().all(|v| v.abs() < 0.25));
        let (_, same, _) = coherence(&a, &a, dt, 256, Window::Hann);
        assert!(same[1..].iter().all(|v| (v - 1.0).abs() < 1e-12));
        assert!(msc.iter().all(|v| (0.0..=1.0 + 1e-12).contains(v)));
    }

    #[test]
    fn iec_curve_and_moments() {
        assert_eq!(iec_coherence(0.0, 0.0, 10.0, 12.0, 0.0034), 1.0);
        let v = iec_coherence(0.1, 10.0, 10.0, 12.0, 0.0);
        assert!((v - (-1.2f64).exp()).abs() < 1e-15);
        let x = normals(200_000, 3);
        let [m, sd, sk, ku] = moments(&x);
        assert!(m.abs() < 0.01 && (sd - 1.0).abs() < 0.01 && sk.abs() < 0.02 && (ku - 3.0).abs() < 0.05);
    }
}
