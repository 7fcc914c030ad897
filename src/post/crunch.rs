//! Statistics and short-term damage-equivalent loads of `.out` files, as NREL's Crunch made
//! them for the dissertation's chapter 4, and Crunch's `.sts` layout for old scripts.

use std::collections::BTreeMap;
use std::io::Write;

use indexmap::IndexMap;

use super::fatigue::{short_term_del, Goodman};
use super::rainflow::{bin_cycles, rainflow};
use super::stats::{stats, Stats};
use crate::output::out_file::OutFile;

/// What to compute.
#[derive(Debug, Clone, PartialEq)]
pub struct CrunchOptions {
    /// Wöhler exponents m for the DEL; empty for statistics only.
    pub wohler: Vec<f64>,
    /// Equivalent frequency of the DEL (Hz): `n_eq = f_eq * duration`.
    pub f_eq: f64,
    /// Bin the rainflow ranges into this many load levels (Crunch's option); `None` uses the
    /// exact ranges.
    pub bins: Option<usize>,
    /// Channels to report (case-insensitive); empty for all but time.
    pub channels: Vec<String>,
    /// Ultimate loads per channel for the Goodman correction (to the channel's mean).
    pub ultimate: BTreeMap<String, f64>,
}

impl Default for CrunchOptions {
    fn default() -> Self {
        CrunchOptions { wohler: Vec::new(), f_eq: 1.0, bins: None, channels: Vec::new(), ultimate: BTreeMap::new() }
    }
}

/// One channel's results.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelReport {
    pub units: String,
    pub stats: Stats,
    /// DEL per Wöhler exponent, in the order of `CrunchOptions::wohler`.
    pub del: Vec<(f64, f64)>,
}

/// One file's results.
#[derive(Debug, Clone, PartialEq)]
pub struct FileReport {
    pub file: String,
    pub records: usize,
    /// Record length: last time minus first time (s).
    pub duration_s: f64,
    pub channels: IndexMap<String, ChannelReport>,
}

/// Crunches one file. Unknown channel names in `opts.channels` are an error listing them.
pub fn crunch(out: &OutFile, opts: &CrunchOptions) -> Result<FileReport, String> {
    let time = out.time();
    let duration_s = match (time.first(), time.last()) {
        (Some(a), Some(b)) => b - a,
        _ => return Err(format!("{}: no data rows", out.path.display())),
    };
    let wanted: Vec<usize> = if opts.channels.is_empty() {
        (1..out.names.len()).collect()
    } else {
        let mut idx = Vec::new();
        let mut missing = Vec::new();
        for c in &opts.channels {
            match out.names.iter().position(|n| n.eq_ignore_ascii_case(c)) {
                Some(i) => idx.push(i),
                None => missing.push(c.as_str()),
            }
        }
        if !missing.is_empty() {
            return Err(format!("{}: no channel named {}", out.path.display(), missing.join(", ")));
        }
        idx
    };
    let mut channels = IndexMap::new();
    for i in wanted {
        let x = &out.columns[i];
        let Some(st) = stats(time, x) else { continue };
        let mut cycles = rainflow(x);
        if let Some(n) = opts.bins {
            cycles = bin_cycles(&cycles, n);
        }
        let goodman = opts
            .ultimate
            .iter()
            .find(|(k, _)| k.eq_ignore_ascii_case(&out.names[i]))
            .map(|(_, &u)| Goodman { ultimate: u, fixed_mean: st.mean });
        let del = opts
            .wohler
            .iter()
            .map(|&m| (m, short_term_del(&cycles, m, opts.f_eq, duration_s, goodman.as_ref())))
            .collect();
        channels.insert(out.names[i].clone(), ChannelReport { units: out.units[i].clone(), stats: st, del });
    }
    Ok(FileReport { file: out.path.display().to_string(), records: out.rows(), duration_s, channels })
}

/// Formats a number as `1.234E+05` (ES10.3-like, without padding) for JSON keys and tables.
fn key_of(m: f64) -> String {
    if m.fract() == 0.0 {
        format!("{}", m as i64)
    } else {
        format!("{m}")
    }
}

/// The JSON document of `curvefast crunch --json`:
/// `{"files":[{"file":..,"duration_s":..,"channels":{"X":{"mean","std","min","max","del":{"4":..}}}}]}`.
pub fn to_json(reports: &[FileReport]) -> serde_json::Value {
    use serde_json::{json, Map, Value};
    let files: Vec<Value> = reports
        .iter()
        .map(|r| {
            let mut chans = Map::new();
            for (name, c) in &r.channels {
                let mut del = Map::new();
                for (m, d) in &c.del {
                    del.insert(key_of(*m), json!(d));
                }
                chans.insert(
                    name.clone(),
                    json!({
                        "units": c.units,
                        "mean": c.stats.mean, "std": c.stats.std,
                        "min": c.stats.min, "time_of_min": c.stats.time_of_min,
                        "max": c.stats.max, "time_of_max": c.stats.time_of_max,
                        "skewness": c.stats.skewness, "kurtosis": c.stats.kurtosis,
                        "del": Value::Object(del),
                    }),
                );
            }
            json!({"file": r.file, "records": r.records, "duration_s": r.duration_s, "channels": Value::Object(chans)})
        })
        .collect();
    json!({ "files": files })
}

/// Writes Crunch's fixed-width `.sts` statistics table (the layout of the CertTest references:
/// name A10, blank AA field, units A10, then ES10.3 columns), latin-1 bytes, CRLF line ends.
pub fn write_sts<W: Write>(mut w: W, out: &OutFile, program: &str, now: &str) -> std::io::Result<()> {
    let es = crate::output::fortran_fmt::FortranFormat::parse("ES10.3").expect("valid format");
    let mut text = String::new();
    text.push_str("\r\n");
    text.push_str(&format!("Statistics generated by {program} on {now}.\r\n\r\n"));
    let fname = out.path.file_name().map(|f| f.to_string_lossy().to_string()).unwrap_or_default();
    text.push_str(&format!("These statistics for \"{fname}\" were based upon {} records.\r\n", out.rows()));
    text.push_str("The peak-finding algorithm was not used.\r\n\r\n");
    text.push_str("Parameter  AA  Units         Minimum       Mean    Maximum   MaxRange   StandDev   Skewness   Kurtosis  MeanXFreq\r\n");
    text.push_str("---------  --  -----         -------       ----    -------   --------   --------   --------   --------  ---------\r\n");
    let time = out.time();
    for (i, name) in out.names.iter().enumerate() {
        let Some(s) = stats(time, &out.columns[i]) else { continue };
        text.push_str(&format!("{:<10}     {:<10}", name, out.units[i]));
        for v in [s.min, s.mean, s.max, s.max_range, s.std, s.skewness, s.kurtosis, s.mean_cross_freq] {
            text.push(' ');
            es.write(v, &mut text);
        }
        text.push_str("\r\n");
    }
    let bytes: Vec<u8> = text.chars().map(|c| if (c as u32) < 256 { c as u8 } else { b'?' }).collect();
    w.write_all(&bytes)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    fn sample() -> OutFile {
        let text = "\r\nThese predictions were generated by X\r\n\r\n T\r\n\r\nTime\tA\tB\r\n(s)\t(kN)\t(-)\r\n0.0\t1.0\t0.0\r\n1.0\t-1.0\t0.0\r\n2.0\t1.0\t0.0\r\n3.0\t-1.0\t0.0\r\n4.0\t1.0\t0.0\r\n";
        OutFile::from_bytes(Path::new("s.out"), text.as_bytes()).unwrap()
    }

    #[test]
    fn dels_and_selection() {
        let out = sample();
        let opts = CrunchOptions { wohler: vec![4.0], channels: vec!["a".into()], ..Default::default() };
        let r = crunch(&out, &opts).unwrap();
        assert_eq!(r.channels.len(), 1);
        let a = &r.channels["A"];
        // Ranges of 2: two full cycles, two half cycles ... = 2 full cycles of 2 in 4 s at 1 Hz.
        let expect = ((2.0f64 * 16.0) / 4.0).powf(0.25);
        assert!((a.del[0].1 - expect).abs() < 1e-12, "{:?}", a.del);
        assert!(crunch(&out, &CrunchOptions { channels: vec!["Z".into()], ..Default::default() }).is_err());
        let j = to_json(&[r]);
        assert!(j["files"][0]["channels"]["A"]["del"]["4"].is_number());
    }
}
