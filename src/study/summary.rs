//! The study summary: per variant, lifetime DEL of each judged channel (eq. 4.6 over the wind
//! speeds weighted by Rayleigh hours, eq. 4.8), AEP (eqs. 4.7-4.9) and maximum tip deflection,
//! each also relative to the baseline, as Larwood's figures 4.1-4.3; written as CSV and plots.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::case::{read_status, Case, Plan};
use super::file::Study;
use crate::error::{Error, Result};
use crate::output::out_file::OutFile;
use crate::post::fatigue::{lifetime_del, WeightedRuns};
use crate::post::plot::{Chart, Series};
use crate::post::rainflow::{rainflow, Cycle};

/// What one finished case contributes.
#[derive(Debug, Clone)]
pub struct CaseResult {
    pub index: usize,
    /// Seconds of the record used (after the discarded transient).
    pub duration: f64,
    pub mean_power: f64,
    pub max_tip: f64,
    /// Rainflow cycles of each judged channel.
    pub cycles: Vec<Vec<Cycle>>,
}

/// A case that did not produce a result, and why.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    pub index: usize,
    pub dir: PathBuf,
    pub reason: String,
}

/// The metrics of one variant; None where some of its cases are missing.
#[derive(Debug, Clone)]
pub struct VariantRow {
    pub id: String,
    pub parameter: String,
    pub factor: f64,
    pub cases_ok: usize,
    pub cases: usize,
    pub aep: Option<f64>,
    pub del: Vec<Option<f64>>,
    pub max_tip: Option<f64>,
    /// Seed scatter of the change from the baseline (percentage points), with several seeds:
    /// the standard deviation over the seed sets (seed k at every speed, against the
    /// baseline's seed k) divided by sqrt(number of sets), the standard error of the figure.
    pub aep_sd: Option<f64>,
    pub del_sd: Vec<Option<f64>>,
    /// With several seeds, the variant's own seed scatter: the standard error over the seed
    /// sets of its AEP and of each DEL, in percent of their mean over the sets (for the
    /// baseline, the dissertation's figure from repeated runs, section 4.2).
    pub aep_scatter: Option<f64>,
    pub del_scatter: Vec<Option<f64>>,
}

/// The whole summary.
#[derive(Debug, Clone)]
pub struct Summary {
    pub channels: Vec<String>,
    /// Wöhler exponent of each channel.
    pub wohler: Vec<f64>,
    pub rows: Vec<VariantRow>,
    pub failures: Vec<Failure>,
    /// Finished cases whose run warned that its loads are suspect (counted in the rows).
    pub suspects: Vec<Failure>,
    pub results: Vec<Option<CaseResult>>,
    /// With several seeds, the baseline's own seed scatter (the dissertation's figure, from
    /// repeated runs): the standard error over the seed sets of its AEP and of each DEL, in
    /// percent of their mean over the sets.
    pub base_scatter: Option<(f64, Vec<f64>)>,
    /// The study's `[reference]` figures beside its own (table 4.5), if it has them.
    pub reference: Option<super::reference::ReferenceBlock>,
}

/// Reads a case's `.out` and reduces it, dropping the first `study.discard` seconds.
pub fn case_result(study: &Study, case: &Case, out: &Path) -> std::result::Result<CaseResult, String> {
    let f = OutFile::read(out).map_err(|e| e.to_string())?;
    let t = f.time();
    let Some(&t0) = t.first() else { return Err(format!("{}: no rows", out.display())) };
    let first = t.iter().position(|&x| x >= t0 + study.discard - 1e-9).unwrap_or(t.len());
    if t.len() - first < 2 {
        return Err(format!("{}: fewer than two rows after the discarded {} s", out.display(), study.discard));
    }
    let duration = t[t.len() - 1] - t[first];
    let col = |name: &str| -> std::result::Result<&[f64], String> {
        f.column(name).map(|c| &c[first..]).ok_or_else(|| format!("{}: no channel {name} (the deck's OutList must include it)", out.display()))
    };
    let p = col(&study.power)?;
    let mean_power = p.iter().sum::<f64>() / p.len() as f64;
    let mut max_tip = 0.0f64;
    for name in &study.tip {
        max_tip = col(name)?.iter().fold(max_tip, |m, v| m.max(v.abs()));
    }
    let mut cycles = Vec::new();
    for ch in &study.channels {
        cycles.push(rainflow(col(&ch.name)?));
    }
    Ok(CaseResult { index: case.index, duration, mean_power, max_tip, cycles })
}

/// Collects every case's status and output into the summary.
pub fn collect(study: &Study, plan: &Plan) -> Summary {
    let mut failures = Vec::new();
    let mut suspects = Vec::new();
    let mut results: Vec<Option<CaseResult>> = Vec::with_capacity(plan.cases.len());
    for case in &plan.cases {
        let fail = |reason: String| Failure { index: case.index, dir: case.dir.clone(), reason };
        match read_status(case) {
            None => {
                failures.push(fail("not run".into()));
                results.push(None);
            }
            Some(s) if !s.ok => {
                failures.push(fail(s.reason.unwrap_or_else(|| "failed".into())));
                results.push(None);
            }
            Some(s) if s.fingerprint != super::case::fingerprint(study, plan, case) => {
                failures.push(fail("ran with other inputs than the study file's now; run the study again".into()));
                results.push(None);
            }
            Some(s) => {
                if let Some(w) = &s.warning {
                    suspects.push(fail(w.clone()));
                }
                let out = case.dir.join(s.out_file.unwrap_or_default());
                match case_result(study, case, &out) {
                    Ok(r) => results.push(Some(r)),
                    Err(m) => {
                        failures.push(fail(m));
                        results.push(None);
                    }
                }
            }
        }
    }
    let hours = crate::post::aep::bin_hours(&study.speeds, study.vave);
    // AEP, DEL per channel and maximum tip of the cases of variant `vi` that `keep` selects;
    // None unless all of them have results.
    let metrics = |vi: usize, keep: &dyn Fn(&Case) -> bool| -> Option<(f64, Vec<f64>, f64)> {
        let cases: Vec<&Case> = plan.cases.iter().filter(|c| c.variant == vi && keep(c)).collect();
        let ok: Vec<&CaseResult> = cases.iter().filter_map(|c| results[c.index].as_ref()).collect();
        if ok.len() != cases.len() || cases.is_empty() {
            return None;
        }
        let by_speed = |si: usize| -> Vec<&CaseResult> { cases.iter().filter(|c| c.speed_index == si).filter_map(|c| results[c.index].as_ref()).collect() };
        let points: Vec<crate::post::aep::PowerPoint> = (0..study.speeds.len())
            .map(|si| {
                let r = by_speed(si);
                crate::post::aep::PowerPoint { wind_speed: study.speeds[si], power: r.iter().map(|x| x.mean_power).sum::<f64>() / r.len() as f64 }
            })
            .collect();
        let aep = crate::post::aep::annual_energy(&points, study.vave, study.availability).total;
        let del = (0..study.channels.len())
            .map(|k| {
                let groups: Vec<WeightedRuns<'_>> = (0..study.speeds.len())
                    .map(|si| {
                        let r = by_speed(si);
                        WeightedRuns { runs: r.iter().map(|x| x.cycles[k].as_slice()).collect(), simulated_seconds: r.iter().map(|x| x.duration).sum(), hours: hours[si] }
                    })
                    .collect();
                lifetime_del(&groups, study.channels[k].m, study.n_eq, None)
            })
            .collect();
        Some((aep, del, ok.iter().map(|r| r.max_tip).fold(0.0, f64::max)))
    };
    let mut seeds: Vec<&String> = Vec::new();
    for c in &plan.cases {
        if !seeds.contains(&&c.seed) {
            seeds.push(&c.seed);
        }
    }
    let per_seed: Vec<Vec<Option<(f64, Vec<f64>, f64)>>> = if seeds.len() > 1 {
        (0..plan.variants.len()).map(|vi| seeds.iter().map(|sd| metrics(vi, &|c: &Case| &c.seed == *sd)).collect()).collect()
    } else {
        Vec::new()
    };
    // Standard error over the seed sets of the change from the baseline.
    let scatter = |vi: usize, get: &dyn Fn(&(f64, Vec<f64>, f64)) -> f64| -> Option<f64> {
        let sets = per_seed.get(vi)?;
        let changes: Vec<f64> = sets
            .iter()
            .zip(&per_seed[0])
            .map(|(v, b)| match (v, b) {
                (Some(v), Some(b)) if get(b) != 0.0 => Some(100.0 * (get(v) / get(b) - 1.0)),
                _ => None,
            })
            .collect::<Option<_>>()?;
        let k = changes.len() as f64;
        let mean = changes.iter().sum::<f64>() / k;
        let var = changes.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (k - 1.0);
        Some((var / k).sqrt())
    };
    // Standard error in percent of the mean of one figure over the seed sets.
    let own = |xs: Vec<f64>| -> f64 {
        let k = xs.len() as f64;
        let mean = xs.iter().sum::<f64>() / k;
        100.0 * (xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (k - 1.0) / k).sqrt() / mean
    };
    let own_scatter = |vi: usize| -> Option<(f64, Vec<f64>)> {
        let sets = per_seed.get(vi)?.iter().cloned().collect::<Option<Vec<_>>>()?;
        Some((own(sets.iter().map(|m| m.0).collect()), (0..study.channels.len()).map(|k| own(sets.iter().map(|m| m.1[k]).collect())).collect()))
    };
    let base_scatter = own_scatter(0);
    let mut rows = Vec::new();
    for (vi, v) in plan.variants.iter().enumerate() {
        let cases: Vec<&Case> = plan.cases.iter().filter(|c| c.variant == vi).collect();
        let cases_ok = cases.iter().filter(|c| results[c.index].is_some()).count();
        let (aep, del, max_tip) = match metrics(vi, &|_| true) {
            Some((a, d, t)) => (Some(a), d.into_iter().map(Some).collect(), Some(t)),
            None => (None, vec![None; study.channels.len()], None),
        };
        let parameter = match v.deck {
            Some(k) => format!("deck {}", study.decks[k].name),
            None => v.variation.map(|k| study.variations[k].name.clone()).unwrap_or_else(|| "baseline".into()),
        };
        let aep_sd = scatter(vi, &|m| m.0);
        let del_sd = (0..study.channels.len()).map(|k| scatter(vi, &|m: &(f64, Vec<f64>, f64)| m.1[k])).collect();
        let (aep_scatter, del_scatter) = match own_scatter(vi) {
            Some((a, d)) => (Some(a), d.into_iter().map(Some).collect()),
            None => (None, vec![None; study.channels.len()]),
        };
        rows.push(VariantRow { id: v.id.clone(), parameter, factor: v.factor, cases_ok, cases: cases.len(), aep, del, max_tip, aep_sd, del_sd, aep_scatter, del_scatter });
    }
    let channels = study.channels.iter().map(|c| c.name.clone()).collect();
    let mut s = Summary { channels, wohler: study.channels.iter().map(|c| c.m).collect(), rows, failures, suspects, results, base_scatter, reference: None };
    s.reference = study.reference.as_ref().map(|r| super::reference::block(r, &s));
    s
}

/// The summary's label of each channel: its name, or `NAME_mM` where the same channel is
/// judged with several Wöhler exponents (eq. 4.6's m).
pub fn channel_labels(names: &[String], m: &[f64]) -> Vec<String> {
    names
        .iter()
        .enumerate()
        .map(|(k, c)| if names.iter().filter(|d| *d == c).count() > 1 { format!("{c}_m{}", m.get(k).copied().unwrap_or(f64::NAN)) } else { c.clone() })
        .collect()
}

fn rel(v: Option<f64>, base: Option<f64>) -> Option<f64> {
    match (v, base) {
        (Some(v), Some(b)) if b != 0.0 => Some(100.0 * (v / b - 1.0)),
        _ => None,
    }
}

fn cell(v: Option<f64>) -> String {
    v.map(|x| format!("{x:.6e}")).unwrap_or_default()
}

fn pct(v: Option<f64>) -> String {
    v.map(|x| format!("{x:.4}")).unwrap_or_default()
}

impl Summary {
    /// summary.csv: one row per variant, values and percentage changes from the baseline.
    pub fn csv(&self) -> String {
        let mut s = String::from("variant,parameter,factor,cases_ok,cases,AEP_kWh,AEP_change_pct");
        for c in &self.labels() {
            let _ = write!(s, ",DEL_{c},DEL_{c}_change_pct");
        }
        s.push_str(",max_tip,max_tip_change_pct");
        if self.has_scatter() {
            s.push_str(",AEP_change_se");
            for c in &self.labels() {
                let _ = write!(s, ",DEL_{c}_change_se");
            }
            s.push_str(",AEP_scatter_pct");
            for c in &self.labels() {
                let _ = write!(s, ",DEL_{c}_scatter_pct");
            }
        }
        s.push('\n');
        let b = &self.rows[0];
        for r in &self.rows {
            let _ = write!(s, "{},{},{},{},{},{},{}", r.id, r.parameter.replace(',', ";"), r.factor, r.cases_ok, r.cases, cell(r.aep), pct(rel(r.aep, b.aep)));
            for (k, d) in r.del.iter().enumerate() {
                let _ = write!(s, ",{},{}", cell(*d), pct(rel(*d, b.del[k])));
            }
            let _ = write!(s, ",{},{}", cell(r.max_tip), pct(rel(r.max_tip, b.max_tip)));
            if self.has_scatter() {
                let _ = write!(s, ",{}", pct(r.aep_sd));
                for d in &r.del_sd {
                    let _ = write!(s, ",{}", pct(*d));
                }
                let _ = write!(s, ",{}", pct(r.aep_scatter));
                for d in &r.del_scatter {
                    let _ = write!(s, ",{}", pct(*d));
                }
            }
            s.push('\n');
        }
        s
    }

    /// True when the study ran several seeds (the rows carry their seed scatter).
    pub fn has_scatter(&self) -> bool {
        self.rows.iter().any(|r| r.aep_sd.is_some())
    }

    /// cases.csv: one row per case.
    pub fn cases_csv(&self, plan: &Plan) -> String {
        let mut s = String::from("case,variant,speed,seed,status,mean_power,max_tip");
        for c in &self.labels() {
            let _ = write!(s, ",DEL1Hz_{c}");
        }
        s.push_str(",reason\n");
        for c in &plan.cases {
            let fail = self.failures.iter().find(|f| f.index == c.index);
            let suspect = self.suspects.iter().find(|f| f.index == c.index);
            let status = if fail.is_some() { "failed" } else if suspect.is_some() { "suspect" } else { "ok" };
            let _ = write!(s, "{},{},{},{},{}", c.index, plan.variants[c.variant].id, c.speed, c.seed, status);
            match &self.results[c.index] {
                Some(r) => {
                    let _ = write!(s, ",{},{}", cell(Some(r.mean_power)), cell(Some(r.max_tip)));
                    for (k, cy) in r.cycles.iter().enumerate() {
                        let _ = write!(s, ",{}", cell(Some(crate::post::fatigue::short_term_del(cy, self.m_of(k), 1.0, r.duration, None))));
                    }
                }
                None => {
                    s.push_str(",,");
                    for _ in &self.channels {
                        s.push(',');
                    }
                }
            }
            let reason = fail.or(suspect).map(|f| f.reason.replace(['\n', '\r'], " ").replace(',', ";")).unwrap_or_default();
            let _ = writeln!(s, ",{reason}");
        }
        s
    }

    /// The channels' labels: the name, or `NAME_mM` where a channel is judged with several
    /// Wöhler exponents.
    pub fn labels(&self) -> Vec<String> {
        channel_labels(&self.channels, &self.wohler)
    }

    /// Short-term DEL at 1 Hz of each judged channel against the wind speed, one line per
    /// variant: Larwood's figure 4.4. The cycles of all seeds at a speed are pooled (their
    /// simulated times added), so each point is the DEL of that speed's whole record.
    pub fn speed_charts(&self, study: &Study, plan: &Plan) -> Vec<(String, Chart)> {
        let mut out = Vec::new();
        for (k, label) in self.labels().iter().enumerate() {
            let mut series = Vec::new();
            for (vi, v) in plan.variants.iter().enumerate() {
                let (mut x, mut y) = (Vec::new(), Vec::new());
                for (si, &speed) in study.speeds.iter().enumerate() {
                    let runs: Vec<&CaseResult> = plan.cases.iter().filter(|c| c.variant == vi && c.speed_index == si).filter_map(|c| self.results[c.index].as_ref()).collect();
                    if runs.is_empty() {
                        continue;
                    }
                    let cycles: Vec<Cycle> = runs.iter().flat_map(|r| r.cycles[k].iter().cloned()).collect();
                    let seconds: f64 = runs.iter().map(|r| r.duration).sum();
                    x.push(speed);
                    y.push(crate::post::fatigue::short_term_del(&cycles, self.m_of(k), 1.0, seconds, None));
                }
                series.push(Series { name: v.id.clone(), x, y });
            }
            let title = format!("Short-term DEL of {} at 1 Hz (m = {}), all seeds of each speed", self.channels[k], self.m_of(k));
            out.push((format!("del_speed_{label}"), Chart { title, x_label: "Mean wind speed (m/s)".into(), y_label: format!("DEL {}", self.channels[k]), series, markers: true }));
        }
        out
    }

    fn m_of(&self, k: usize) -> f64 {
        self.wohler.get(k).copied().unwrap_or(f64::NAN)
    }

    /// A plain-text table for the terminal.
    pub fn table(&self) -> String {
        let b = &self.rows[0];
        let mut s = format!("{:<34} {:>7} {:>10}", "variant", "factor", "AEP %");
        for c in &self.labels() {
            let _ = write!(s, " {:>12}", format!("DEL {c} %"));
        }
        let _ = writeln!(s, " {:>10}", "tip %");
        let f = |v: Option<f64>| v.map(|x| format!("{x:+.2}")).unwrap_or_else(|| "-".into());
        // With several seeds: "change ± standard error over the seed sets".
        let g = |v: Option<f64>, sd: Option<f64>| match sd {
            Some(e) if v.is_some() => format!("{} ±{e:.2}", f(v)),
            _ => f(v),
        };
        for r in &self.rows {
            let _ = write!(s, "{:<34} {:>7} {:>10}", r.id, format!("{}", r.factor), g(rel(r.aep, b.aep), r.aep_sd));
            for (k, d) in r.del.iter().enumerate() {
                let _ = write!(s, " {:>12}", g(rel(*d, b.del[k]), r.del_sd[k]));
            }
            let _ = writeln!(s, " {:>10}", f(rel(r.max_tip, b.max_tip)));
        }
        let _ = writeln!(
            s,
            "baseline: AEP {} kWh, max tip {}{}",
            b.aep.map(|x| format!("{x:.0}")).unwrap_or_else(|| "-".into()),
            b.max_tip.map(|x| format!("{x:.3}")).unwrap_or_else(|| "-".into()),
            self.labels().iter().zip(&b.del).map(|(c, d)| format!(", DEL {c} {}", d.map(|x| format!("{x:.4e}")).unwrap_or_else(|| "-".into()))).collect::<String>()
        );
        for f in &self.suspects {
            let _ = writeln!(s, "suspect (counted above): case {} ({}): {}", f.index, f.dir.display(), f.reason);
        }
        if let Some((aep, del)) = &self.base_scatter {
            let dels: String = self.labels().iter().zip(del).map(|(c, d)| format!(", DEL {c} ±{d:.2}%")).collect();
            let _ = writeln!(s, "baseline seed scatter (standard error over the seed sets, % of the figure): AEP ±{aep:.2}%{dels}");
        }
        if self.has_scatter() {
            let _ = writeln!(s, "±: standard error of the change over the seed sets (seed k at every speed against the baseline's seed k), percentage points");
        }
        if let Some(b) = &self.reference {
            s.push('\n');
            s.push_str(&b.text());
        }
        s
    }

    /// Charts of percentage change from the baseline against the factor in percent, one line
    /// per varied parameter through (100 %, 0 %): figures 4.1 (DEL, one per channel), 4.2 (AEP)
    /// and 4.3 (maximum tip deflection). Returns (file stem, chart).
    pub fn charts(&self, study: &Study, plan: &Plan) -> Vec<(String, Chart)> {
        let b = &self.rows[0];
        let metric = |name: &str, title: &str, get: &dyn Fn(&VariantRow) -> Option<f64>| -> (String, Chart) {
            let mut series = Vec::new();
            for (k, v) in study.variations.iter().enumerate() {
                let mut pts: Vec<(f64, f64)> = Vec::new();
                let mut factors = v.factors.clone();
                if !factors.contains(&1.0) {
                    factors.push(1.0);
                }
                for f in factors {
                    let r = &self.rows[plan.variant_of(k, f)];
                    if let Some(y) = rel(get(r), get(b)) {
                        pts.push((100.0 * f, y));
                    }
                }
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                series.push(Series { name: v.name.clone(), x: pts.iter().map(|p| p.0).collect(), y: pts.iter().map(|p| p.1).collect() });
            }
            (
                name.to_string(),
                Chart { title: title.to_string(), x_label: "Percentage of baseline (%)".into(), y_label: "Change from baseline (%)".into(), series, markers: true },
            )
        };
        let mut out = Vec::new();
        for (k, c) in self.labels().iter().enumerate() {
            out.push(metric(&format!("del_{c}"), &format!("Damage-equivalent load of {c} (m = {})", self.m_of(k)), &|r: &VariantRow| r.del[k]));
        }
        out.push(metric("aep", "Annual energy production", &|r: &VariantRow| r.aep));
        out.push(metric("max_tip", &format!("Maximum tip deflection ({})", study.tip.join(", ")), &|r: &VariantRow| r.max_tip));
        out
    }

    /// Writes summary.csv, summary.txt (the printed table, with the `[reference]` block), cases.csv and the charts (SVG and PNG) into the study's folder.
    /// Returns the files written.
    pub fn write(&self, study: &Study, plan: &Plan) -> Result<Vec<PathBuf>> {
        let dir = &study.out_dir;
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        let mut files = Vec::new();
        let mut put = |name: String, bytes: Vec<u8>| -> Result<()> {
            let p = dir.join(name);
            std::fs::write(&p, bytes).map_err(|e| Error::io(&p, e))?;
            files.push(p);
            Ok(())
        };
        put("summary.csv".into(), self.csv().into_bytes())?;
        put("summary.txt".into(), self.table().into_bytes())?;
        put("cases.csv".into(), self.cases_csv(plan).into_bytes())?;
        let mut charts = self.speed_charts(study, plan);
        if !study.variations.is_empty() {
            charts.extend(self.charts(study, plan));
        }
        for (stem, chart) in charts {
            let fig = crate::post::plot::Figure { panels: vec![chart], width: 720, panel_height: 440 };
            put(format!("{stem}.svg"), fig.svg().into_bytes())?;
            put(format!("{stem}.png"), fig.png())?;
        }
        Ok(files)
    }
}
