//! A study checked whole before any case runs (and for `--list` and `--slurm`): every `[set]`
//! and `[set_aerodyn]` variable and value, every varied file and column, every wind file, every
//! channel, `discard` against TMax, and each variant's first case deck built and prepared as its
//! run would be ([`crate::sim::prepare`]). Errors name the study file, the line and the key.

use std::path::{Path, PathBuf};

use super::case::{write_case_deck, Plan};
use super::file::{Study, WindSource};
use crate::error::{Error, InputError, Result};

fn err(study: &Study, line: Option<usize>, key: &str, msg: String) -> Error {
    Error::Input(InputError::invalid(&study.path, line, key, msg))
}

/// The 1-based line of the first line of `text` whose key (before `=`) is `key`, within
/// `[section]` when given, or holding `needle` anywhere when `key` is empty.
fn line_of_key(text: &str, section: Option<&str>, key: &str) -> Option<usize> {
    let mut inside = section.is_none();
    for (i, l) in text.lines().enumerate() {
        let t = l.trim();
        if t.starts_with('[') {
            let name = t.trim_matches(['[', ']']).trim();
            inside = section.is_none_or(|s| s == name);
            continue;
        }
        if inside && t.split_once('=').is_some_and(|(k, _)| k.trim().trim_matches('"') == key) {
            return Some(i + 1);
        }
    }
    None
}

fn line_holding(text: &str, needle: &str) -> Option<usize> {
    text.lines().position(|l| l.contains(needle)).map(|i| i + 1)
}

/// Checks the whole study (see the module doc). Case decks are built in a scratch folder under
/// the study's output folder and removed again.
pub fn validate(study: &Study, plan: &Plan) -> Result<()> {
    let text = std::fs::read_to_string(&study.path).unwrap_or_default();
    let deck = crate::input::deck::Deck::load(&study.base)
        .map_err(|e| err(study, line_of_key(&text, None, "base"), "base", format!("names a deck that does not load: {e}")))?;
    let fst_text = std::fs::read_to_string(&study.base).map_err(|e| Error::io(&study.base, e))?;
    let ad_text = std::fs::read_to_string(&deck.paths.aerodyn).map_err(|e| Error::io(&deck.paths.aerodyn, e))?;

    // [set] and [set_aerodyn]: every variable is a line of the file it sets.
    for s in &study.set {
        if super::edit::set_value(&fst_text, &s.variable, &s.value).is_err() && !s.variable.eq_ignore_ascii_case("TorsDOF") {
            return Err(err(study, Some(s.line).filter(|&l| l > 0), &s.variable, format!("is not a variable of the base deck {}", study.base.display())));
        }
    }
    for s in &study.set_aerodyn {
        if super::edit::set_value(&ad_text, &s.variable, &s.value).is_err() {
            return Err(err(study, Some(s.line).filter(|&l| l > 0), &s.variable, format!("is not a variable of the AeroDyn file {}", deck.paths.aerodyn.display())));
        }
    }

    // Channels: each must be an output channel of this turbine.
    let spec = deck.out_channel_spec();
    let names = std::iter::once(("power", &study.power))
        .chain(study.tip.iter().map(|t| ("tip", t)))
        .chain(study.channels.iter().map(|c| ("name", &c.name)));
    for (key, name) in names {
        if let Err(e) = crate::output::channels::resolve(&[(name.clone(), 1)], &spec, &study.base) {
            let line = line_holding(&text, &format!("\"{name}\""));
            return Err(err(study, line, key, format!("\"{name}\" is not an output channel FAST can write for this deck ({})", e.message)));
        }
    }

    // Wind files named by the study.
    if let WindSource::Files { template, seeds } = &study.wind {
        for &speed in &study.speeds {
            for seed in seeds {
                let name = template.replace("{speed}", &super::case::label(speed)).replace("{seed}", seed);
                let p = crate::input::paths::joined(&study.path, &name);
                // As AeroDyn resolves WindFile: a full-field root name stands for ROOT.wnd or ROOT.bts.
                if let Err(e) = crate::input::ff_wind::wind_kind(&p) {
                    return Err(err(
                        study,
                        line_of_key(&text, Some("wind"), "files"),
                        "files",
                        format!("gives \"{name}\" for {speed} m/s{}, which is not a wind file AeroDyn can read ({})", if seed.is_empty() { String::new() } else { format!(" seed {seed}") }, e.message),
                    ));
                }
            }
        }
    }

    // Turbulence: each speed's TurbSim input as the generator reads it, then every field made
    // (or found in the cache) before any case deck names it.
    if let WindSource::Turbulence { spec, seeds } = &study.wind {
        let tline = |key: &str| line_of_key(&text, Some("turbulence"), key).or(Some(spec.line));
        for &speed in &study.speeds {
            let dir = super::turbulence::wind_dir(study, speed, &seeds[0]);
            let checked = spec.input(&dir, speed, &seeds[0]).and_then(|inp| crate::turbsim::params::Params::from_input(&inp).map(|_| ()));
            if let Err(e) = checked {
                let key = super::turbulence::key_of(&e.variable);
                let line = match key {
                    "seeds" | "speeds" => line_of_key(&text, Some("wind"), key),
                    k => tline(k),
                };
                return Err(err(study, line, key, format!("makes a TurbSim input the generator refuses at {speed} m/s: {}: {}", e.variable, e.message)));
            }
        }
        let (made, reused) = super::turbulence::prepare(study, spec, seeds)?;
        log::info!("{}: {made} turbulent wind fields made, {reused} reused from the cache", study.path.display());
    }

    // Each variant's first case, built and prepared as its run would be.
    let scratch = study.out_dir.join(".check");
    let result = check_cases(study, plan, &text, &scratch);
    let _ = std::fs::remove_dir_all(&scratch);
    result
}

fn check_cases(study: &Study, plan: &Plan, text: &str, scratch: &Path) -> Result<()> {
    let mut seen = Vec::new();
    for case in &plan.cases {
        // Every variant once, and every wind file once (with the baseline).
        let wind_key = (case.speed_index, case.seed.clone());
        let first_of_variant = !seen.iter().any(|(v, _)| *v == case.variant);
        let new_wind = case.variant == 0;
        if !first_of_variant && !new_wind {
            continue;
        }
        seen.push((case.variant, wind_key));
        let mut c = case.clone();
        c.dir = scratch.join(format!("case{}", case.index));
        let variant = &plan.variants[case.variant];
        let what = format!("case {} ({}, {} m/s{})", case.index, variant.id, case.speed, if case.seed.is_empty() { String::new() } else { format!(", seed {}", case.seed) });
        let fst = write_case_deck(study, plan, &c)?;
        let run = crate::sim::prepare::prepare(&fst, None).map_err(|e| blame(study, plan, text, case.variant, &what, e))?;
        let tmax = run.deck.primary.TMax;
        if let WindSource::Turbulence { spec, .. } = &study.wind {
            let tline = |key: &str| line_of_key(text, Some("turbulence"), key).or(Some(spec.line));
            let r = run.deck.primary.TipRad;
            if 2.0 * r > spec.size[0].min(spec.size[1]) {
                return Err(err(study, tline("size"), "size", format!("{} x {} m does not cover the rotor of {what} (tip radius {r} m)", spec.size[0], spec.size[1])));
            }
            if spec.duration < tmax {
                return Err(err(study, tline("duration"), "duration", format!("= {} s is shorter than the runs of {what} (TMax = {tmax} s)", spec.duration)));
            }
        }
        if study.discard >= tmax {
            return Err(err(
                study,
                line_of_key(text, None, "discard"),
                "discard",
                format!("= {} s leaves nothing of the runs, which end at TMax = {tmax} s", study.discard),
            ));
        }
    }
    Ok(())
}

/// An error of a case deck, put on the study line that caused it: the `[set]` or
/// `[set_aerodyn]` entry of the variable, the variation, or else `base`.
fn blame(study: &Study, plan: &Plan, text: &str, variant: usize, what: &str, e: Error) -> Error {
    if let Error::Input(ie) = &e {
        let setting = study.set.iter().chain(&study.set_aerodyn).find(|s| s.variable.eq_ignore_ascii_case(&ie.variable));
        if let Some(s) = setting {
            return err(study, Some(s.line).filter(|&l| l > 0), &s.variable, format!("= \"{}\": {} (in the deck of {what})", s.value, ie.message));
        }
    }
    if let Some(k) = plan.variants[variant].variation {
        let v = &study.variations[k];
        return err(study, Some(v.line), "vary", format!("{} x {} makes a deck the run refuses, {what}: {e}", v.name, plan.variants[variant].factor));
    }
    err(study, line_of_key(text, None, "base"), "base", format!("{what}: {e}"))
}

/// The folder of the scratch decks (for tests).
pub fn scratch_dir(study: &Study) -> PathBuf {
    study.out_dir.join(".check")
}
