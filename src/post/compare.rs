//! Channel-by-channel comparison of two `.out` files (the regression scoreboard's measure).
//!
//! Channels are matched by name ignoring case (the k-th occurrence of a name with the k-th);
//! samples by time. When the two time grids differ, the new file is interpolated linearly onto
//! the reference times that lie within its span (and the comparison says so); reference times
//! outside that span are counted as not covered, which fails the comparison unless
//! [`CompareOptions::allow_partial`] is set.
//!
//! `Azimuth` is compared modulo 360 deg and `Q_GeAz` (v7.01's generator azimuth DOF, rad)
//! modulo 2 pi: a run a hair ahead wraps a sample earlier.
//! Each channel's differences `new - ref` are reduced to their maximum magnitude and their RMS,
//! both divided by the reference channel's range `max - min`. A constant (or nearly constant)
//! reference channel has no meaningful range, so the divisor is floored:
//!
//! `norm = max(range, floor_rel * peak, floor_abs)`, `peak = max |ref|`,
//!
//! with `floor_rel = 0.01` (a constant channel is judged against 1% of its magnitude) and
//! `floor_abs = 1e-6` (an all-zero channel against one millionth of a unit).
//! A channel passes when `rms/norm <= tol_rms` and `max/norm <= tol_max` (defaults 1% and 5%,
//! the scoreboard's). A NaN where the other file has a number fails the channel. The whole
//! comparison passes when every channel passes, no reference channel is missing from the new
//! file, at least one sample was compared and (unless allowed) the new file covers the whole
//! reference time span. Extra channels in the new file are listed but do not fail.

use serde::Serialize;

use crate::output::out_file::OutFile;

/// Tolerances and floors, all as fractions of the normalising range.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CompareOptions {
    /// Largest passing RMS difference / range (default 0.01).
    pub tol_rms: f64,
    /// Largest passing maximum difference / range (default 0.05).
    pub tol_max: f64,
    /// Floor of the range relative to the channel's peak magnitude (default 0.01).
    pub floor_rel: f64,
    /// Absolute floor of the range, in the channel's units (default 1e-6).
    pub floor_abs: f64,
    /// Times closer than this (seconds) are the same sample (default 1e-6).
    pub time_tol: f64,
    /// Do not fail when the new file covers only part of the reference times.
    pub allow_partial: bool,
}

impl Default for CompareOptions {
    fn default() -> Self {
        CompareOptions { tol_rms: 0.01, tol_max: 0.05, floor_rel: 0.01, floor_abs: 1e-6, time_tol: 1e-6, allow_partial: false }
    }
}

/// The comparison of one channel.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelStats {
    /// The name as the reference file spells it.
    pub name: String,
    pub units: String,
    /// The new file's units, when they differ from the reference's.
    pub new_units: Option<String>,
    /// Reference minimum, maximum and range.
    pub ref_min: f64,
    pub ref_max: f64,
    pub range: f64,
    /// The divisor used: the range, floored.
    pub norm: f64,
    /// Largest |new - ref| and the reference time where it occurs.
    pub max_abs: f64,
    pub max_time: f64,
    /// RMS of new - ref.
    pub rms_abs: f64,
    /// `max_abs / norm` and `rms_abs / norm`.
    pub max_rel: f64,
    pub rms_rel: f64,
    /// Samples where exactly one of the files has NaN (or an asterisk overflow).
    pub nan_mismatches: usize,
    pub pass: bool,
}

impl ChannelStats {
    /// How far beyond tolerance: the larger of rms_rel/tol_rms and max_rel/tol_max (> 1 fails);
    /// infinite for NaN mismatches.
    pub fn score(&self, opts: &CompareOptions) -> f64 {
        if self.nan_mismatches > 0 {
            return f64::INFINITY;
        }
        (self.rms_rel / opts.tol_rms).max(self.max_rel / opts.tol_max)
    }
}

/// How the samples were matched.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TimeMatch {
    /// The two files have the same time grid (within `time_tol`).
    pub same_grid: bool,
    /// Reference samples compared.
    pub samples: usize,
    /// Reference samples outside the new file's time span (not compared).
    pub not_covered: usize,
    /// Reference and new time spans.
    pub ref_span: (f64, f64),
    pub new_span: (f64, f64),
}

/// The result of [`compare`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Comparison {
    pub options: CompareOptions,
    pub time: TimeMatch,
    /// One entry per reference channel found in the new file, in the reference's order.
    pub channels: Vec<ChannelStats>,
    /// Reference channels absent from the new file.
    pub missing: Vec<String>,
    /// New channels absent from the reference.
    pub extra: Vec<String>,
    /// Problems that stop a comparison (no common samples, non-monotonic time, ...).
    pub problems: Vec<String>,
}

impl Comparison {
    /// Channels, worst first (by [`ChannelStats::score`]; ties keep the reference's order).
    pub fn worst(&self) -> Vec<&ChannelStats> {
        let mut v: Vec<&ChannelStats> = self.channels.iter().collect();
        v.sort_by(|a, b| b.score(&self.options).total_cmp(&a.score(&self.options)));
        v
    }

    /// Channels beyond tolerance.
    pub fn failures(&self) -> usize {
        self.channels.iter().filter(|c| !c.pass).count()
    }

    /// Every channel within tolerance, none missing, the reference span covered (see module docs).
    pub fn passed(&self) -> bool {
        self.problems.is_empty()
            && self.missing.is_empty()
            && self.failures() == 0
            && self.time.samples > 0
            && (self.options.allow_partial || self.time.not_covered == 0)
    }

    /// One line: verdict, channel counts, worst channel, missing/extra counts.
    pub fn summary(&self) -> String {
        let verdict = if self.passed() { "PASS" } else { "FAIL" };
        let mut s = format!(
            "{verdict}: {} of {} channels within tolerance (RMS {}%, max {}% of range) over {} samples",
            self.channels.len() - self.failures(),
            self.channels.len(),
            pct(self.options.tol_rms),
            pct(self.options.tol_max),
            self.time.samples,
        );
        if !self.time.same_grid {
            s.push_str(" (new file interpolated onto the reference times)");
        }
        if let Some(w) = self.worst().first() {
            s.push_str(&format!("; worst {} RMS {}% max {}%", w.name, pct(w.rms_rel), pct(w.max_rel)));
            if w.nan_mismatches > 0 {
                s.push_str(&format!(" ({} NaN mismatches)", w.nan_mismatches));
            }
        }
        if !self.missing.is_empty() {
            s.push_str(&format!("; {} missing", self.missing.len()));
        }
        if !self.extra.is_empty() {
            s.push_str(&format!("; {} extra", self.extra.len()));
        }
        if self.time.not_covered > 0 {
            s.push_str(&format!("; {} reference samples outside the new file's time span", self.time.not_covered));
        }
        for p in &self.problems {
            s.push_str("; ");
            s.push_str(p);
        }
        s
    }
}

/// A fraction as a percentage with 3 significant digits.
fn pct(x: f64) -> String {
    let p = x * 100.0;
    if !p.is_finite() {
        return format!("{p}");
    }
    if p == 0.0 {
        "0".to_string()
    } else if p.abs() >= 100.0 {
        format!("{p:.0}")
    } else if p.abs() >= 10.0 {
        format!("{p:.1}")
    } else if p.abs() >= 0.01 {
        format!("{p:.2}")
    } else {
        format!("{p:.1e}")
    }
}

/// Where each reference sample is found in the new file: an index pair and weight for linear
/// interpolation (`new[i] * (1 - w) + new[i + 1] * w`), or `None` outside its span.
fn time_map(rt: &[f64], nt: &[f64], tol: f64) -> (bool, Vec<Option<(usize, f64)>>) {
    let same = rt.len() == nt.len() && rt.iter().zip(nt).all(|(a, b)| (a - b).abs() <= tol);
    if same {
        return (true, (0..rt.len()).map(|i| Some((i, 0.0))).collect());
    }
    let mut map = Vec::with_capacity(rt.len());
    let mut j = 0usize;
    for &t in rt {
        if nt.is_empty() || t < nt[0] - tol || t > nt[nt.len() - 1] + tol {
            map.push(None);
            continue;
        }
        while j + 1 < nt.len() && nt[j + 1] < t - tol {
            j += 1;
        }
        // nt[j] <= t (within tol) and either t <= nt[j+1] or j is the last sample.
        let hit = if (nt[j] - t).abs() <= tol {
            Some((j, 0.0))
        } else if j + 1 < nt.len() && (nt[j + 1] - t).abs() <= tol {
            Some((j + 1, 0.0))
        } else if j + 1 < nt.len() {
            Some((j, (t - nt[j]) / (nt[j + 1] - nt[j])))
        } else {
            None
        };
        map.push(hit);
    }
    (false, map)
}

/// An angle of `period` brought into [-period/2, period/2).
fn wrap(d: f64, period: f64) -> f64 {
    (d + 0.5 * period).rem_euclid(period) - 0.5 * period
}

/// The period at which a channel FAST writes wraps: `Azimuth` at 360 deg, `Q_GeAz` at 2 pi.
fn wrap_period(name: &str) -> Option<f64> {
    if name.eq_ignore_ascii_case("Azimuth") {
        Some(360.0)
    } else if name.eq_ignore_ascii_case("Q_GeAz") {
        Some(std::f64::consts::TAU)
    } else {
        None
    }
}

/// [`at`] for an angle that wraps at `period`: interpolated along the shorter way.
fn at_angle(col: &[f64], (i, w): (usize, f64), period: f64) -> f64 {
    if w == 0.0 {
        col[i]
    } else {
        col[i] + w * wrap(col[i + 1] - col[i], period)
    }
}

fn at(col: &[f64], (i, w): (usize, f64)) -> f64 {
    if w == 0.0 {
        col[i]
    } else {
        col[i] * (1.0 - w) + col[i + 1] * w
    }
}

/// Compares `new` with `reference` channel by channel (see the module docs for the rules).
pub fn compare(reference: &OutFile, new: &OutFile, opts: &CompareOptions) -> Comparison {
    let mut problems = Vec::new();
    let rt = reference.columns.first().map(Vec::as_slice).unwrap_or(&[]);
    let nt = new.columns.first().map(Vec::as_slice).unwrap_or(&[]);
    let span = |t: &[f64]| (t.first().copied().unwrap_or(f64::NAN), t.last().copied().unwrap_or(f64::NAN));
    if nt.windows(2).any(|w| !(w[1] >= w[0])) {
        problems.push("the new file's time column is not increasing".to_string());
    }
    let (same_grid, map) = if problems.is_empty() { time_map(rt, nt, opts.time_tol) } else { (false, vec![None; rt.len()]) };
    let samples = map.iter().filter(|m| m.is_some()).count();
    if samples == 0 && problems.is_empty() {
        problems.push("no common time samples".to_string());
    }

    // k-th occurrence of a name in the reference matches the k-th in the new file.
    let key = |names: &[String], i: usize| {
        let n = names[i].to_ascii_uppercase();
        let k = names[1..i].iter().filter(|m| m.eq_ignore_ascii_case(&n)).count();
        (n, k)
    };
    let new_keys: Vec<(String, usize)> = (1..new.names.len()).map(|i| key(&new.names, i)).collect();
    let ref_keys: Vec<(String, usize)> = (1..reference.names.len()).map(|i| key(&reference.names, i)).collect();

    let mut channels = Vec::new();
    let mut missing = Vec::new();
    for (ri, rk) in ref_keys.iter().enumerate() {
        let ci = ri + 1;
        let Some(ni) = new_keys.iter().position(|k| k == rk).map(|p| p + 1) else {
            missing.push(reference.names[ci].clone());
            continue;
        };
        let rc = &reference.columns[ci];
        let nc = &new.columns[ni];
        // FAST's Azimuth wraps at 360 deg (Q_GeAz at 2 pi): differences (and interpolation)
        // are taken modulo the period.
        let period = wrap_period(&reference.names[ci]);
        let (mut lo, mut hi, mut peak) = (f64::INFINITY, f64::NEG_INFINITY, 0.0f64);
        for &v in rc.iter().filter(|v| v.is_finite()) {
            lo = lo.min(v);
            hi = hi.max(v);
            peak = peak.max(v.abs());
        }
        let range = if hi >= lo { hi - lo } else { 0.0 };
        let norm = range.max(opts.floor_rel * peak).max(opts.floor_abs);
        let (mut max_abs, mut max_time, mut sum2, mut n, mut nan_mismatches) = (0.0f64, f64::NAN, 0.0, 0usize, 0usize);
        for (s, m) in map.iter().enumerate() {
            let Some(m) = *m else { continue };
            let (a, b) = match period {
                Some(p) => (rc[s], at_angle(nc, m, p)),
                None => (rc[s], at(nc, m)),
            };
            if a.is_nan() || b.is_nan() {
                if a.is_nan() != b.is_nan() {
                    nan_mismatches += 1;
                }
                continue;
            }
            let d = match period {
                _ if a == b => 0.0,
                Some(p) => wrap(b - a, p),
                None => b - a,
            };
            if d.abs() > max_abs || max_time.is_nan() {
                max_abs = d.abs();
                max_time = rt[s];
            }
            sum2 += d * d;
            n += 1;
        }
        let rms_abs = if n > 0 { (sum2 / n as f64).sqrt() } else { 0.0 };
        let (max_rel, rms_rel) = (max_abs / norm, rms_abs / norm);
        let pass = nan_mismatches == 0 && rms_rel <= opts.tol_rms && max_rel <= opts.tol_max;
        let new_units = (!new.units[ni].eq_ignore_ascii_case(&reference.units[ci])).then(|| new.units[ni].clone());
        channels.push(ChannelStats {
            name: reference.names[ci].clone(),
            units: reference.units[ci].clone(),
            new_units,
            ref_min: lo,
            ref_max: hi,
            range,
            norm,
            max_abs,
            max_time,
            rms_abs,
            max_rel,
            rms_rel,
            nan_mismatches,
            pass,
        });
    }
    let extra = new_keys
        .iter()
        .enumerate()
        .filter(|(_, k)| !ref_keys.contains(k))
        .map(|(i, _)| new.names[i + 1].clone())
        .collect();
    Comparison {
        options: *opts,
        time: TimeMatch {
            same_grid,
            samples,
            not_covered: map.len() - samples,
            ref_span: span(rt),
            new_span: span(nt),
        },
        channels,
        missing,
        extra,
        problems,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::PathBuf;

    fn file(names: &[&str], time: &[f64], cols: &[Vec<f64>]) -> OutFile {
        let mut columns = vec![time.to_vec()];
        columns.extend(cols.iter().cloned());
        OutFile {
            path: PathBuf::from("t.out"),
            header_lines: vec![],
            title: String::new(),
            names: std::iter::once("Time").chain(names.iter().copied()).map(String::from).collect(),
            units: std::iter::repeat("(m)").take(names.len() + 1).map(String::from).collect(),
            columns,
            tab_delimited: true,
            crlf: true,
        }
    }

    fn t(n: usize, dt: f64) -> Vec<f64> {
        (0..n).map(|i| i as f64 * dt).collect()
    }

    #[test]
    fn identical_is_zero() {
        let tm = t(101, 0.1);
        let a: Vec<f64> = tm.iter().map(|x| x.sin()).collect();
        let f = file(&["A", "B"], &tm, &[a.clone(), vec![3.0; 101]]);
        let c = compare(&f, &f, &CompareOptions::default());
        assert!(c.passed(), "{}", c.summary());
        assert!(c.time.same_grid);
        assert_eq!(c.time.samples, 101);
        for ch in &c.channels {
            assert_eq!((ch.max_abs, ch.rms_abs), (0.0, 0.0));
        }
        // The constant channel's norm is floored at 1% of its magnitude.
        assert_eq!(c.channels[1].range, 0.0);
        assert!((c.channels[1].norm - 0.03).abs() < 1e-12);
    }

    #[test]
    fn perturbed_channel_ranks_first() {
        let tm = t(101, 0.1);
        let a: Vec<f64> = tm.iter().map(|x| x.sin()).collect();
        let b: Vec<f64> = tm.iter().map(|x| 10.0 * x.cos()).collect();
        let r = file(&["A", "B", "C"], &tm, &[a.clone(), b.clone(), a.clone()]);
        let mut b2 = b.clone();
        b2[50] += 2.0; // 10% of B's range of 20
        let mut a2 = a.clone();
        a2[10] += 0.01;
        let n = file(&["a", "B", "C"], &tm, &[a2, b2, a.clone()]);
        let c = compare(&r, &n, &CompareOptions::default());
        assert!(!c.passed());
        let w = c.worst();
        assert_eq!(w[0].name, "B");
        assert!(!w[0].pass);
        assert!((w[0].max_abs - 2.0).abs() < 1e-12);
        assert_eq!(w[0].max_time, tm[50]);
        assert_eq!(w[1].name, "A");
        assert!(w[1].pass);
        assert_eq!(c.failures(), 1);
        assert!(c.summary().starts_with("FAIL: 2 of 3 channels"), "{}", c.summary());
    }

    #[test]
    fn missing_and_extra() {
        let tm = t(11, 0.1);
        let r = file(&["A", "B"], &tm, &[vec![1.0; 11], vec![2.0; 11]]);
        let n = file(&["A", "X"], &tm, &[vec![1.0; 11], vec![2.0; 11]]);
        let c = compare(&r, &n, &CompareOptions::default());
        assert_eq!(c.missing, vec!["B"]);
        assert_eq!(c.extra, vec!["X"]);
        assert!(!c.passed());
        // Extra channels alone do not fail.
        let c = compare(&file(&["A"], &tm, &[vec![1.0; 11]]), &n, &CompareOptions::default());
        assert!(c.passed(), "{}", c.summary());
    }

    #[test]
    fn azimuth_compared_modulo_360() {
        assert_eq!(wrap(359.0 - 1.0, 360.0), -2.0);
        assert_eq!(wrap(1.0 - 359.0, 360.0), 2.0);
        assert!((at_angle(&[359.0, 1.0], (0, 0.25), 360.0) - 359.5).abs() < 1e-12);
        let tau = std::f64::consts::TAU;
        assert!((wrap(0.0024 - 6.2858, tau) - (0.0024 + tau - 6.2858)).abs() < 1e-12);
        assert_eq!((wrap_period("q_geaz"), wrap_period("Q_DrTr")), (Some(tau), None));
        assert_eq!(at(&[359.0, 1.0], (0, 0.5)), 180.0);
    }

    #[test]
    fn different_grids_interpolate() {
        let rt = t(11, 0.2);
        let nt = t(41, 0.05); // finer, covering 0..2
        let f = |x: f64| 3.0 * x + 1.0;
        let r = file(&["A"], &rt, &[rt.iter().map(|&x| f(x)).collect()]);
        let n = file(&["A"], &nt, &[nt.iter().map(|&x| f(x)).collect()]);
        let c = compare(&r, &n, &CompareOptions::default());
        assert!(!c.time.same_grid);
        assert_eq!(c.time.samples, 11);
        assert!(c.channels[0].max_abs < 1e-12);
        assert!(c.passed());
        assert!(c.summary().contains("interpolated"));
        // Coarser new grid on a linear signal: still exact between its samples.
        let nt = vec![0.0, 0.7, 1.3, 2.0];
        let n = file(&["A"], &nt, &[nt.iter().map(|&x| f(x)).collect()]);
        let c = compare(&r, &n, &CompareOptions::default());
        assert!(c.channels[0].max_abs < 1e-12 && c.passed());
        // A new file that stops early covers only part of the reference.
        let nt = t(21, 0.05);
        let n = file(&["A"], &nt, &[nt.iter().map(|&x| f(x)).collect()]);
        let c = compare(&r, &n, &CompareOptions::default());
        assert_eq!((c.time.samples, c.time.not_covered), (6, 5));
        assert!(!c.passed());
        assert!(compare(&r, &n, &CompareOptions { allow_partial: true, ..Default::default() }).passed());
    }

    #[test]
    fn nan_and_time_problems() {
        let tm = t(5, 1.0);
        let r = file(&["A"], &tm, &[vec![1.0, 2.0, 3.0, 4.0, 5.0]]);
        let n = file(&["A"], &tm, &[vec![1.0, f64::NAN, 3.0, 4.0, 5.0]]);
        let c = compare(&r, &n, &CompareOptions::default());
        assert_eq!(c.channels[0].nan_mismatches, 1);
        assert!(!c.passed());
        let bad = file(&["A"], &[0.0, 2.0, 1.0, 3.0, 4.0], &[vec![1.0; 5]]);
        let c = compare(&r, &bad, &CompareOptions::default());
        assert!(!c.passed() && !c.problems.is_empty());
        let far = file(&["A"], &[10.0, 11.0], &[vec![1.0; 2]]);
        let c = compare(&r, &far, &CompareOptions::default());
        assert!(c.problems.iter().any(|p| p.contains("no common")));
    }

    #[test]
    fn repeated_names_match_in_order() {
        let tm = t(3, 1.0);
        let r = file(&["A", "A"], &tm, &[vec![1.0, 2.0, 3.0], vec![5.0, 6.0, 9.0]]);
        let c = compare(&r, &r, &CompareOptions::default());
        assert!(c.passed() && c.channels.len() == 2 && c.extra.is_empty());
    }
}
