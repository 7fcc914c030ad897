//! Published figures a study's variant is set beside (`[reference]`): Larwood (2009), table 4.5
//! gives the Curve1500's AEP, flap and edge DEL changes from the WP1500 (m = 10), and the text
//! of section 4.2 the baseline's seed scatter (AEP 0.4 %, flap DEL 1.4 %, edge DEL 0.15 %, the
//! standard deviation over 5 repeated 60-case runs). The summary prints them row by row beside
//! this study's change, its standard error and the baseline's seed scatter here.
//!
//! ```toml
//! [reference]
//! source = "Larwood (2009), table 4.5"
//! deck = "Curve1500"                 # a [[deck]] name, or variant = "v1_..." (a variant id)
//! change = { AEP = 5.0, RootMyc1_m10 = -6.6, RootMxc1_m10 = 3.7 }   # percent
//! scatter = { AEP = 0.4, RootMyc1_m10 = 1.4, RootMxc1_m10 = 0.15 }  # percent
//! ```
//!
//! The labels are the summary's: `AEP`, each channel's label (as in summary.csv's
//! `DEL_LABEL_change_pct`) and `max_tip` (change only: the summary has no seed scatter of it).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

use serde::Deserialize;
use toml::Spanned;

use super::file::{line_of, Study};
use crate::error::InputError;

/// The `[reference]` section, checked.
#[derive(Debug, Clone, PartialEq)]
pub struct Reference {
    pub source: String,
    /// The id of the variant the figures are for (`deck_NAME` for a `[[deck]]`).
    pub variant: String,
    /// Percent change from the baseline, by summary label, in the summary's order.
    pub change: Vec<(String, f64)>,
    /// The reference's own seed scatter of the baseline's figure, percent, by label.
    pub scatter: Vec<(String, f64)>,
    pub line: usize,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawReference {
    source: Option<String>,
    deck: Option<Spanned<String>>,
    variant: Option<Spanned<String>>,
    #[serde(default)]
    change: BTreeMap<String, Spanned<toml::Value>>,
    #[serde(default)]
    scatter: BTreeMap<String, Spanned<toml::Value>>,
}

/// Checks `[reference]` against the study it sits in (the table 4.5 comparison): the variant
/// must exist and every label must be one of the summary's, each error at its file:line: key.
pub(crate) fn parse_reference(path: &Path, text: &str, raw: &Spanned<RawReference>, study: &Study) -> Result<Reference, InputError> {
    let line = line_of(text, raw.span().start);
    let at = |span: std::ops::Range<usize>, key: &str, m: String| InputError::invalid(path, Some(line_of(text, span.start)), key, m);
    let r = raw.get_ref();
    let variant = match (&r.deck, &r.variant) {
        (Some(_), Some(v)) => return Err(at(v.span(), "variant", "and deck both name the variant the figures are for: give one".into())),
        (None, None) => {
            return Err(InputError::invalid(path, Some(line), "deck", "is missing: [reference] needs deck = \"NAME\" (a [[deck]] entry) or variant = \"ID\" (a summary row)"));
        }
        (Some(d), None) => {
            let names: Vec<&str> = study.decks.iter().map(|e| e.name.as_str()).collect();
            if !names.contains(&d.get_ref().as_str()) {
                let have = if names.is_empty() { "the study has no [[deck]] entries".to_string() } else { format!("the decks are {}", names.join(", ")) };
                return Err(at(d.span(), "deck", format!("\"{}\" is not a [[deck]] name: {have}", d.get_ref())));
            }
            format!("deck_{}", d.get_ref())
        }
        (None, Some(v)) => {
            let plan = super::case::Plan::new(study);
            let ids: Vec<&str> = plan.variants.iter().skip(1).map(|x| x.id.as_str()).collect();
            if !ids.contains(&v.get_ref().as_str()) {
                let have = if ids.is_empty() { "the study has only the baseline".to_string() } else { format!("the variants are {}", ids.join(", ")) };
                return Err(at(v.span(), "variant", format!("\"{}\" is not a summary row other than the baseline: {have}", v.get_ref())));
            }
            v.get_ref().clone()
        }
    };
    let labels = summary_labels(study);
    let figures = |table: &BTreeMap<String, Spanned<toml::Value>>, section: &str| -> Result<Vec<(String, f64)>, InputError> {
        let mut out = Vec::new();
        for (k, v) in table {
            let key = format!("{section}.{k}");
            if !labels.contains(k) {
                return Err(at(v.span(), &key, format!("is not one of the summary's labels: {}", labels.join(", "))));
            }
            if section == "scatter" && k == "max_tip" {
                return Err(at(v.span(), &key, "has no seed scatter in the summary (AEP and the DEL channels have)".into()));
            }
            let x = match v.get_ref() {
                toml::Value::Integer(i) => *i as f64,
                toml::Value::Float(f) if f.is_finite() => *f,
                other => return Err(at(v.span(), &key, format!("must be a number (percent), found {other}"))),
            };
            if section == "scatter" && x < 0.0 {
                return Err(at(v.span(), &key, format!("must be >= 0 (a standard deviation in percent), found {x}")));
            }
            out.push((k.clone(), x));
        }
        // The summary's order, not the file's.
        out.sort_by_key(|(k, _)| labels.iter().position(|l| l == k));
        Ok(out)
    };
    let change = figures(&r.change, "change")?;
    let scatter = figures(&r.scatter, "scatter")?;
    if change.is_empty() && scatter.is_empty() {
        return Err(InputError::invalid(path, Some(line), "reference", "gives no figures: add change = { LABEL = percent, ... } and/or scatter = { ... }"));
    }
    Ok(Reference { source: r.source.clone().unwrap_or_else(|| "reference".into()), variant, change, scatter, line })
}

/// The summary's labels in its column order: AEP, each channel's, max_tip.
fn summary_labels(study: &Study) -> Vec<String> {
    let names: Vec<String> = study.channels.iter().map(|c| c.name.clone()).collect();
    let m: Vec<f64> = study.channels.iter().map(|c| c.m).collect();
    let mut v = vec!["AEP".to_string()];
    v.extend(super::summary::channel_labels(&names, &m));
    v.push("max_tip".into());
    v
}

/// One row of the table 4.5 block: this study's figure beside the reference's.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceRow {
    /// The summary label (`AEP`, a channel label, `max_tip`).
    pub label: String,
    /// This study's change from the baseline (percent) and its standard error over the seed sets.
    pub change: Option<f64>,
    pub change_se: Option<f64>,
    /// The reference's change (percent).
    pub reference: Option<f64>,
    /// The baseline's own seed scatter here (standard error over the seed sets, percent of
    /// its figure) and the reference's.
    pub scatter: Option<f64>,
    pub reference_scatter: Option<f64>,
}

/// The block: the reference's figures against one variant's.
#[derive(Debug, Clone, PartialEq)]
pub struct ReferenceBlock {
    pub source: String,
    pub variant: String,
    pub rows: Vec<ReferenceRow>,
}

/// The table 4.5 rows from the summary's rows (`rows[0]` the baseline) for `r`'s variant.
pub fn block(r: &Reference, summary: &super::summary::Summary) -> ReferenceBlock {
    let rows = &summary.rows;
    let v = rows.iter().find(|x| x.id == r.variant);
    let b = &rows[0];
    let labels = summary.labels();
    let mut out = Vec::new();
    let mut seen: Vec<&str> = Vec::new();
    for (label, _) in r.change.iter().chain(&r.scatter) {
        if seen.contains(&label.as_str()) {
            continue;
        }
        seen.push(label);
        let (change, change_se, scatter) = match (label.as_str(), v) {
            (_, None) => (None, None, None),
            ("AEP", Some(v)) => (pct(v.aep, b.aep), v.aep_sd, b.aep_scatter),
            ("max_tip", Some(v)) => (pct(v.max_tip, b.max_tip), None, None),
            (c, Some(v)) => match labels.iter().position(|l| l == c) {
                Some(k) => (pct(v.del[k], b.del[k]), v.del_sd[k], b.del_scatter[k]),
                None => (None, None, None),
            },
        };
        let find = |t: &[(String, f64)]| t.iter().find(|(k, _)| k == label).map(|(_, x)| *x);
        out.push(ReferenceRow { label: label.clone(), change, change_se, reference: find(&r.change), scatter, reference_scatter: find(&r.scatter) });
    }
    // Same order as the summary's columns.
    out.sort_by_key(|row| if row.label == "AEP" { 0 } else { labels.iter().position(|l| *l == row.label).map_or(usize::MAX, |k| k + 1) });
    ReferenceBlock { source: r.source.clone(), variant: r.variant.clone(), rows: out }
}

fn pct(v: Option<f64>, base: Option<f64>) -> Option<f64> {
    match (v, base) {
        (Some(v), Some(b)) if b != 0.0 => Some(100.0 * (v / b - 1.0)),
        _ => None,
    }
}

/// A figure as written in the study file: at least one decimal (5.0, -6.6, 0.15).
fn given(x: f64, sign: bool) -> String {
    let s = if x.fract() == 0.0 && x.abs() < 1e15 { format!("{x:.1}") } else { format!("{x}") };
    if sign && x >= 0.0 {
        format!("+{s}")
    } else {
        s
    }
}

impl ReferenceBlock {
    /// The block as the summary prints it (table 4.5's layout): one row per figure, this
    /// study's change ± its standard error | the reference | the baseline's seed scatter here /
    /// the reference's; only what exists (one seed: no ± and no scatter here).
    pub fn text(&self) -> String {
        let mut s = format!("{}: {} against the baseline\n", self.source, self.variant);
        let _ = writeln!(s, "  {:<22} {:>16} {:>10}   {}", "figure", "this study", "reference", "baseline seed scatter: here / reference");
        let dash = || "-".to_string();
        for r in &self.rows {
            let name = if r.label == "AEP" || r.label == "max_tip" { r.label.clone() } else { format!("DEL {}", r.label) };
            let here = match (r.change, r.change_se) {
                (Some(c), Some(e)) => format!("{c:+.2} ±{e:.2} %"),
                (Some(c), None) => format!("{c:+.2} %"),
                _ => dash(),
            };
            let refc = r.reference.map(|x| format!("{} %", given(x, true))).unwrap_or_else(dash);
            let scatter = match (r.scatter, r.reference_scatter) {
                (Some(a), Some(b)) => format!("{a:.2} % / {} %", given(b, false)),
                (Some(a), None) => format!("{a:.2} % / -"),
                (None, Some(b)) => format!("- / {} %", given(b, false)),
                (None, None) => String::new(),
            };
            let _ = writeln!(s, "{}", format!("  {name:<22} {here:>16} {refc:>10}   {scatter}").trim_end());
        }
        if self.rows.iter().any(|r| r.change_se.is_some() || r.scatter.is_some()) {
            s.push_str("  ±: standard error of the change over the seed sets; scatter here: the baseline's standard error over the seed sets, % of its figure\n");
        } else if self.rows.iter().any(|r| r.reference_scatter.is_some()) {
            s.push_str("  one seed per speed: no seed scatter here\n");
        }
        s
    }
}
