//! Whole decks in a study (`[[deck]]`): besides the factor variants of the base deck, a study
//! compares other decks with it, as table 4.5 compares the Curve1500 with the WP1500. A deck is
//! either a file (`file = "Other.fst"`) or derived from the base deck by the scaling recipe of
//! Larwood (2009), section 4.3.1 (`derive = { tip_sweep = 2.8, gj_factor = 0.26, torsion = false }`,
//! see [`crate::design::scaled_deck`]), written into `OUT_DIR/decks/NAME/` before the cases run.
//! Every deck runs at the study's speeds, winds and `[set]` values.

use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use super::file::{line_of, Study};
use crate::design::scaling::Recipe;
use crate::error::{Error, InputError, Result};

/// Where a deck comes from.
#[derive(Debug, Clone, PartialEq)]
pub enum DeckSource {
    File(PathBuf),
    /// The scaling recipe on the base deck; `torsion` picks the torsion-DOF variant.
    Derived { recipe: Recipe, torsion: bool },
}

/// One `[[deck]]` entry.
#[derive(Debug, Clone, PartialEq)]
pub struct DeckEntry {
    pub name: String,
    pub source: DeckSource,
    pub line: usize,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawDeck {
    name: String,
    file: Option<Spanned<String>>,
    derive: Option<RawDerive>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawDerive {
    area_ratio: Option<f64>,
    design_tsr: Option<f64>,
    tip_sweep: Option<f64>,
    sweep_onset: Option<f64>,
    sweep_exponent: Option<f64>,
    gj_factor: Option<f64>,
    #[serde(default)]
    torsion: bool,
}

/// The `[[deck]]` entries of a study file.
pub(crate) fn parse_decks(path: &Path, text: &str, raw: &[Spanned<RawDeck>]) -> std::result::Result<Vec<DeckEntry>, InputError> {
    let mut out: Vec<DeckEntry> = Vec::new();
    for d in raw {
        let line = line_of(text, d.span().start);
        let err = |key: &str, m: String| InputError::invalid(path, Some(line), key, m);
        let r = d.get_ref();
        let ok_name = !r.name.is_empty() && r.name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
        if !ok_name || r.name == "baseline" {
            return Err(err("name", format!("\"{}\" must be letters, digits, '_' or '-' (a folder name), and not \"baseline\"", r.name)));
        }
        if out.iter().any(|o| o.name == r.name) {
            return Err(err("name", format!("\"{}\" names two decks", r.name)));
        }
        let source = match (&r.file, &r.derive) {
            (Some(f), None) => {
                let p = crate::input::paths::joined(path, f.get_ref());
                let p = crate::input::paths::find_existing(&p)
                    .ok_or_else(|| InputError::invalid(path, Some(line_of(text, f.span().start)), "file", format!("names \"{}\", which does not exist", f.get_ref())))?;
                DeckSource::File(p)
            }
            (None, Some(g)) => {
                let dflt = Recipe::default();
                let recipe = Recipe {
                    area_ratio: g.area_ratio.unwrap_or(dflt.area_ratio),
                    design_tsr: g.design_tsr.unwrap_or(dflt.design_tsr),
                    tip_sweep: g.tip_sweep.unwrap_or(dflt.tip_sweep),
                    sweep_onset: g.sweep_onset.unwrap_or(dflt.sweep_onset),
                    sweep_exponent: g.sweep_exponent.unwrap_or(dflt.sweep_exponent),
                    gj_factor: g.gj_factor.unwrap_or(dflt.gj_factor),
                    ..dflt
                };
                recipe.validate().map_err(|m| err("derive", m))?;
                DeckSource::Derived { recipe, torsion: g.torsion }
            }
            _ => return Err(err("deck", format!("\"{}\" needs exactly one of file = \"...\" or derive = {{ ... }}", r.name))),
        };
        out.push(DeckEntry { name: r.name.clone(), source, line });
    }
    Ok(out)
}

impl DeckEntry {
    /// Folder of a derived deck.
    pub fn dir(&self, study: &Study) -> PathBuf {
        study.out_dir.join("decks").join(&self.name)
    }

    /// The deck's primary file (for a derived deck, where [`prepare`] writes it).
    pub fn fst(&self, study: &Study) -> PathBuf {
        match &self.source {
            DeckSource::File(p) => p.clone(),
            DeckSource::Derived { torsion, .. } => self.dir(study).join(if *torsion { format!("{}_TorsDOF.fst", self.name) } else { format!("{}.fst", self.name) }),
        }
    }

    fn stamp(&self, study: &Study) -> String {
        format!("v1|base={}|{:?}", study.base.display(), self.source)
    }
}

/// Writes every derived deck whose folder does not hold it for the same recipe and base deck;
/// returns (deck name, derivation text) for every derived deck.
pub fn prepare(study: &Study) -> Result<Vec<(String, String)>> {
    let mut out = Vec::new();
    for d in &study.decks {
        let DeckSource::Derived { recipe, .. } = &d.source else { continue };
        let dir = d.dir(study);
        let stamp_file = dir.join("derived.stamp");
        let report_file = dir.join(format!("{}_derivation.txt", d.name));
        let fresh = std::fs::read_to_string(&stamp_file).is_ok_and(|s| s == d.stamp(study)) && d.fst(study).exists();
        if !fresh {
            let _ = std::fs::remove_file(&stamp_file);
            crate::design::scaled_deck::derive_deck(&study.base, recipe, &dir, &d.name, &Default::default())
                .map_err(|e| Error::Input(InputError::invalid(&study.path, Some(d.line), "deck", format!("{}: {e}", d.name))))?;
            std::fs::write(&stamp_file, d.stamp(study)).map_err(|e| Error::io(&stamp_file, e))?;
        }
        let rep = std::fs::read_to_string(&report_file).map_err(|e| Error::io(&report_file, e))?;
        out.push((d.name.clone(), rep));
    }
    Ok(out)
}

/// The whole-deck variants, one per `[[deck]]`, in file order.
pub fn variants(study: &Study) -> Vec<super::case::Variant> {
    study.decks.iter().enumerate().map(|(k, d)| super::case::Variant { id: format!("deck_{}", d.name), variation: None, factor: 1.0, deck: Some(k) }).collect()
}

/// The derivation texts of the derived decks, as the summary's appendix (empty without any).
pub fn derivations_text(reports: &[(String, String)]) -> String {
    reports.iter().map(|(n, r)| format!("\n===== derivation of deck {n} =====\n{r}")).collect()
}

/// The derivation texts already written for the derived decks (for `--collect`); decks not
/// derived yet are left out.
pub fn reports(study: &Study) -> Vec<(String, String)> {
    study
        .decks
        .iter()
        .filter(|d| matches!(d.source, DeckSource::Derived { .. }))
        .filter_map(|d| std::fs::read_to_string(d.dir(study).join(format!("{}_derivation.txt", d.name))).ok().map(|r| (d.name.clone(), r)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> PathBuf {
        PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/scaling/x.toml"))
    }

    const MIN: &str = "base = \"../../legacy_inputs/fast-v7.00.01a-certtest/Test13.fst\"\n[wind]\nspeeds = [8, 12]\nsteady = true\n";

    #[test]
    fn decks_become_variants_after_the_baseline() {
        let t = format!("{MIN}[[deck]]\nname = \"Curve1500\"\nderive = {{ tip_sweep = 2.8, torsion = true }}\n[[deck]]\nname = \"Other\"\nfile = \"../curve1500/Curve1500.fst\"\n");
        let s = Study::parse(&p(), &t).unwrap();
        assert_eq!(s.decks.len(), 2);
        let DeckSource::Derived { recipe, torsion } = &s.decks[0].source else { panic!() };
        assert!(*torsion && recipe.tip_sweep == 2.8 && recipe.gj_factor == 0.26);
        assert!(s.decks[0].fst(&s).ends_with("x-runs/decks/Curve1500/Curve1500_TorsDOF.fst"));
        assert!(s.decks[1].fst(&s).ends_with("Curve1500.fst"));
        let plan = crate::study::Plan::new(&s);
        let ids: Vec<&str> = plan.variants.iter().map(|v| v.id.as_str()).collect();
        assert_eq!(ids, ["baseline", "deck_Curve1500", "deck_Other"]);
        assert_eq!(plan.cases.len(), 6);
        // a deck variant's fingerprint differs from the baseline's at the same speed
        let fp = |k: usize| crate::study::case::fingerprint(&s, &plan, &plan.cases[k]);
        assert_ne!(fp(0), fp(2));
    }

    #[test]
    fn deck_errors_name_line_and_key() {
        let t = format!("{MIN}[[deck]]\nname = \"A\"\n");
        let e = Study::parse(&p(), &t).unwrap_err().to_string();
        assert!(e.contains("x.toml:5") && e.contains("exactly one of file"), "{e}");
        let t = format!("{MIN}[[deck]]\nname = \"A\"\nderive = {{ gj_factor = -1 }}\n");
        let e = Study::parse(&p(), &t).unwrap_err().to_string();
        assert!(e.contains("gj_factor"), "{e}");
        let t = format!("{MIN}[[deck]]\nname = \"baseline\"\nfile = \"../curve1500/Curve1500.fst\"\n");
        assert!(Study::parse(&p(), &t).is_err());
    }
}
