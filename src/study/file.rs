//! The study file (TOML): the base deck, the wind speeds and their wind files, the channels to
//! judge and the parameter variations. Errors name the file, the 1-based line and the key.
//!
//! TOML rather than the FAST line grammar: a study is a set of lists (speeds, seeds, factors,
//! channels) and repeated tables (one per varied parameter) of varying length, which the
//! fixed-order FAST layout can only express with counts and positional lines.

use std::path::{Path, PathBuf};

use serde::Deserialize;
use toml::Spanned;

use crate::error::InputError;

/// What a variation changes.
#[derive(Debug, Clone, PartialEq)]
pub enum Change {
    /// Multiply the blade files' GJStff column (torsional stiffness).
    BladeGj,
    /// Multiply the sweep exponent of the blade's PreswpRef curve (Larwood 2009, table 4.1).
    SweepExponent,
    /// Multiply the blade's PreswpRef column (the tip sweep and every station with it).
    TipSweep,
    /// Multiply column `column` of the file `file` ("blade", "tower", "aerodyn" or a file name
    /// the deck uses).
    Column { file: String, column: String },
}

/// One varied parameter with the factors it takes.
#[derive(Debug, Clone, PartialEq)]
pub struct Variation {
    pub name: String,
    pub change: Change,
    pub factors: Vec<f64>,
    pub line: usize,
}

/// Wind files of one case: generated steady wind, or files named by the study.
#[derive(Debug, Clone, PartialEq)]
pub enum WindSource {
    /// A steady hub-height file at each speed, with this power-law shear exponent.
    Steady { shear: f64 },
    /// A file name template with `{speed}` and `{seed}` (relative to the study file), and the seeds.
    Files { template: String, seeds: Vec<String> },
    /// The base deck's own wind file at every speed (speeds then only label the runs).
    Base,
    /// Full-field turbulence made by the built-in generator per speed and seed (RandSeed1
    /// values), cached ([`super::turbulence`]).
    Turbulence { spec: super::turbulence::Turbulence, seeds: Vec<String> },
}

/// A judged channel and its Wöhler exponent.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    pub name: String,
    pub m: f64,
}

/// A value set in a deck file in every case (`[set]` for the `.fst`, `[set_aerodyn]`).
#[derive(Debug, Clone, PartialEq)]
pub struct Setting {
    pub variable: String,
    pub value: String,
    pub line: usize,
}

/// A study read from its file, paths resolved relative to it.
#[derive(Debug, Clone, PartialEq)]
pub struct Study {
    pub path: PathBuf,
    pub title: String,
    pub base: PathBuf,
    pub out_dir: PathBuf,
    /// Blade file to use for every blade instead of the deck's.
    pub blade: Option<PathBuf>,
    /// CurveFEM input; when set, every case's blade goes through CurveFEM.
    pub fem: Option<PathBuf>,
    /// Replace the blade file's polynomial mode shapes by CurveFEM's fit (straight blades).
    pub fem_polynomials: bool,
    /// Keep each edited blade's CurveFAST modes on the baseline blade's mode families (MAC).
    pub track_modes: bool,
    pub speeds: Vec<f64>,
    pub wind: WindSource,
    pub channels: Vec<Channel>,
    pub power: String,
    pub tip: Vec<String>,
    pub discard: f64,
    pub vave: f64,
    pub availability: f64,
    /// Equivalent cycles of the lifetime DEL.
    pub n_eq: f64,
    pub set: Vec<Setting>,
    pub set_aerodyn: Vec<Setting>,
    pub variations: Vec<Variation>,
    /// Whole decks compared with the base deck (`[[deck]]`, see [`super::decks`]).
    pub decks: Vec<super::decks::DeckEntry>,
    /// Published figures to print beside one variant's (`[reference]`, table 4.5).
    pub reference: Option<super::reference::Reference>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawStudy {
    title: Option<String>,
    base: Option<Spanned<String>>,
    out_dir: Option<String>,
    blade: Option<Spanned<String>>,
    fem: Option<Spanned<String>>,
    #[serde(default)]
    fem_polynomials: bool,
    track_modes: Option<bool>,
    wind: Option<Spanned<RawWind>>,
    #[serde(default)]
    channel: Vec<Spanned<RawChannel>>,
    power: Option<String>,
    tip: Option<Vec<String>>,
    discard: Option<Spanned<f64>>,
    vave: Option<Spanned<f64>>,
    availability: Option<Spanned<f64>>,
    n_eq: Option<Spanned<f64>>,
    #[serde(default)]
    set: toml::Table,
    #[serde(default)]
    set_aerodyn: toml::Table,
    #[serde(default)]
    vary: Vec<Spanned<RawVary>>,
    #[serde(default)]
    deck: Vec<Spanned<super::decks::RawDeck>>,
    turbulence: Option<Spanned<RawTurbulence>>,
    reference: Option<Spanned<super::reference::RawReference>>,
}

/// `[turbulence]`: what the generator makes for every speed and seed (defaults: IEC Kaimal,
/// edition 3, class A, NTM, 600 s at 0.05 s, the fast generator).
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTurbulence {
    model: Option<Spanned<String>>,
    standard: Option<Spanned<String>>,
    class: Option<Spanned<toml::Value>>,
    wind_type: Option<Spanned<String>>,
    grid: Option<Spanned<Vec<i64>>>,
    size: Option<Spanned<toml::Value>>,
    hub_height: Option<Spanned<f64>>,
    time_step: Option<Spanned<f64>>,
    duration: Option<Spanned<f64>>,
    rng: Option<Spanned<String>>,
}

/// `speeds`: a list of speeds or a `{ from, to, step }` range, decoded by hand so that a wrong
/// value gets a sentence rather than serde's "did not match any variant".
enum RawSpeeds {
    List(Vec<f64>),
    Range { from: f64, to: f64, step: f64 },
}

fn number(v: &toml::Value) -> Option<f64> {
    match v {
        toml::Value::Integer(i) => Some(*i as f64),
        toml::Value::Float(f) => Some(*f),
        _ => None,
    }
}

impl RawSpeeds {
    fn from_value(v: &toml::Value) -> Result<RawSpeeds, String> {
        const WANT: &str = "must be a list of wind speeds in m/s, such as [5, 11, 17], or a range such as { from = 3, to = 25, step = 2 }";
        match v {
            toml::Value::Array(a) => a
                .iter()
                .map(|x| number(x).ok_or_else(|| format!("{WANT}; found {x} in the list")))
                .collect::<Result<Vec<f64>, String>>()
                .map(RawSpeeds::List),
            toml::Value::Table(t) => {
                if let Some(k) = t.keys().find(|k| !["from", "to", "step"].contains(&k.as_str())) {
                    return Err(format!("{WANT}; found the unknown key \"{k}\""));
                }
                let get = |k: &str| t.get(k).and_then(number).ok_or_else(|| format!("{WANT}; the range needs a number for {k}"));
                Ok(RawSpeeds::Range { from: get("from")?, to: get("to")?, step: get("step")? })
            }
            other => Err(format!("{WANT}; found {other}")),
        }
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawWind {
    speeds: Spanned<toml::Value>,
    #[serde(default)]
    steady: bool,
    shear: Option<f64>,
    files: Option<String>,
    seeds: Option<Vec<toml::Value>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawChannel {
    name: String,
    m: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawVary {
    name: Option<String>,
    what: String,
    file: Option<String>,
    column: Option<String>,
    factors: Vec<f64>,
}

/// The 1-based line of a byte offset.
pub fn line_of(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())].iter().filter(|&&b| b == b'\n').count() + 1
}

/// The key written on `line` (the text before `=`), or the table header, for messages.
fn key_on_line(text: &str, line: usize) -> String {
    let l = text.lines().nth(line.saturating_sub(1)).unwrap_or("").trim();
    if let Some((k, _)) = l.split_once('=') {
        k.trim().to_string()
    } else {
        l.trim_matches(['[', ']']).trim().to_string()
    }
}

/// `[turbulence]` checked key by key (the generator checks the combination, see
/// [`super::validate`]).
fn turbulence(
    t: &Spanned<RawTurbulence>,
    line: usize,
    err: &dyn Fn(std::ops::Range<usize>, &str, String) -> InputError,
) -> Result<super::turbulence::Turbulence, InputError> {
    let r = t.get_ref();
    let text = |v: &Option<Spanned<String>>, default: &str| v.as_ref().map(|s| s.get_ref().clone()).unwrap_or_else(|| default.into());
    let pos = |v: &Option<Spanned<f64>>, key: &str, default: Option<f64>| -> Result<f64, InputError> {
        match (v, default) {
            (Some(s), _) if *s.get_ref() > 0.0 && s.get_ref().is_finite() => Ok(*s.get_ref()),
            (Some(s), _) => Err(err(s.span(), key, format!("must be > 0, found {}", s.get_ref()))),
            (None, Some(d)) => Ok(d),
            (None, None) => Err(err(t.span(), key, format!("is missing: [turbulence] needs {key} (m)"))),
        }
    };
    let class = match &r.class {
        None => "A".to_string(),
        Some(c) => match c.get_ref() {
            toml::Value::String(s) => s.clone(),
            toml::Value::Integer(i) => i.to_string(),
            toml::Value::Float(f) => f.to_string(),
            other => return Err(err(c.span(), "class", format!("must be \"A\", \"B\", \"C\" or a turbulence intensity in percent, found {other}"))),
        },
    };
    let grid = match &r.grid {
        None => [15, 15],
        Some(g) => match g.get_ref().as_slice() {
            &[z, y] if (2..=200).contains(&z) && (2..=200).contains(&y) => [z as usize, y as usize],
            other => return Err(err(g.span(), "grid", format!("must be [points vertically, points across], each 2-200, found {other:?}"))),
        },
    };
    let size = match &r.size {
        None => return Err(err(t.span(), "size", "is missing: [turbulence] needs size = the grid's height and width in m (one number or [height, width]), covering the rotor".into())),
        Some(s) => {
            let v: Option<Vec<f64>> = match s.get_ref() {
                toml::Value::Array(a) => a.iter().map(number).collect(),
                x => number(x).map(|v| vec![v, v]),
            };
            match v.as_deref() {
                Some(&[h, w]) if h > 0.0 && w > 0.0 && h.is_finite() && w.is_finite() => [h, w],
                _ => return Err(err(s.span(), "size", format!("must be one number or [height, width] in m, each > 0, found {}", s.get_ref()))),
            }
        }
    };
    let rng = text(&r.rng, "RNSNLW").to_ascii_uppercase();
    if rng != "RNSNLW" && rng != "RANLUX" {
        return Err(err(r.rng.as_ref().unwrap().span(), "rng", format!("must be \"RNSNLW\" (fast) or \"RANLUX\" (TurbSim's), found \"{rng}\"")));
    }
    let hub_height = pos(&r.hub_height, "hub_height", None)?;
    if hub_height <= size[0] / 2.0 {
        let s = r.size.as_ref().unwrap();
        return Err(err(s.span(), "size", format!("height {} m reaches below the ground at hub height {hub_height} m", size[0])));
    }
    Ok(super::turbulence::Turbulence {
        model: text(&r.model, "IECKAI"),
        standard: text(&r.standard, "1-ED3"),
        class,
        wind_type: text(&r.wind_type, "NTM"),
        grid,
        size,
        hub_height,
        time_step: pos(&r.time_step, "time_step", Some(0.05))?,
        duration: pos(&r.duration, "duration", Some(600.0))?,
        rng,
        line,
    })
}

impl Study {
    /// Reads a study file.
    pub fn read(path: &Path) -> Result<Study, InputError> {
        let text = crate::input::grammar::read_text_limited(path, crate::input::grammar::MAX_INPUT_FILE)?;
        Self::parse(path, &text)
    }

    /// Parses a study file held in memory; `path` places relative names and names the file in errors.
    pub fn parse(path: &Path, text: &str) -> Result<Study, InputError> {
        let raw: RawStudy = toml::from_str(text).map_err(|e| {
            let line = e.span().map(|s| line_of(text, s.start));
            let key = line.map(|l| key_on_line(text, l)).unwrap_or_else(|| "study".into());
            InputError::invalid(path, line, &key, e.message().trim().to_string())
        })?;
        let err = |span: std::ops::Range<usize>, key: &str, msg: String| InputError::invalid(path, Some(line_of(text, span.start)), key, msg);
        let rel = |s: &str| crate::input::paths::joined(path, s);
        let existing = |s: &Spanned<String>, key: &str| -> Result<PathBuf, InputError> {
            let p = rel(s.get_ref());
            crate::input::paths::find_existing(&p)
                .ok_or_else(|| err(s.span(), key, format!("names \"{}\", which does not exist (looked for {})", s.get_ref(), p.display())))
        };
        let missing = |key: &str, what: &str| InputError::invalid(path, None, key, format!("is missing: the study needs {what}"));
        let raw_base = raw.base.as_ref().ok_or_else(|| missing("base", "the base deck, base = \"DECK.fst\""))?;
        let raw_wind = raw.wind.as_ref().ok_or_else(|| missing("wind", "a [wind] table with speeds = [...]"))?;
        let base = existing(raw_base, "base")?;
        let blade = raw.blade.as_ref().map(|b| existing(b, "blade")).transpose()?;
        let fem = raw.fem.as_ref().map(|b| existing(b, "fem")).transpose()?;
        let stem = path.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_else(|| "study".into());
        let out_dir = rel(raw.out_dir.as_deref().unwrap_or(&format!("{stem}-runs")));

        let w = raw_wind.get_ref();
        let sp = &w.speeds;
        let speeds = match RawSpeeds::from_value(sp.get_ref()).map_err(|m| err(sp.span(), "speeds", m))? {
            RawSpeeds::List(v) => v,
            RawSpeeds::Range { from, to, step } => {
                if !(step > 0.0) || !(to >= from) || !from.is_finite() || !to.is_finite() || (to - from) / step > 1e6 {
                    return Err(err(sp.span(), "speeds", format!("range needs step > 0 and to >= from, found from = {from}, to = {to}, step = {step}")));
                }
                let n = ((to - from) / step + 1e-9).floor() as usize;
                (0..=n).map(|k| from + k as f64 * step).collect()
            }
        };
        if speeds.is_empty() || speeds.iter().any(|v| !(*v > 0.0) || !v.is_finite()) {
            return Err(err(sp.span(), "speeds", format!("must be one or more wind speeds > 0 m/s, found {speeds:?}")));
        }
        if speeds.windows(2).any(|p| p[1] <= p[0]) {
            return Err(err(sp.span(), "speeds", format!("must increase (each speed is an AEP bin), found {speeds:?}")));
        }
        let wind = match (w.steady, &w.files) {
            (true, Some(_)) => return Err(err(raw_wind.span(), "wind", "sets both steady = true and files; choose one".into())),
            (true, None) => {
                if w.seeds.is_some() {
                    return Err(err(raw_wind.span(), "seeds", "has no meaning for steady wind".into()));
                }
                WindSource::Steady { shear: w.shear.unwrap_or(0.0) }
            }
            (false, Some(t)) => {
                let seeds: Vec<String> = match &w.seeds {
                    None => vec![String::new()],
                    Some(v) => v
                        .iter()
                        .map(|s| match s {
                            toml::Value::String(s) => s.clone(),
                            other => other.to_string(),
                        })
                        .collect(),
                };
                if seeds.is_empty() {
                    return Err(err(raw_wind.span(), "seeds", "is empty".into()));
                }
                if seeds.len() > 1 && !t.contains("{seed}") {
                    return Err(err(raw_wind.span(), "files", format!("\"{t}\" has no {{seed}} but {} seeds are given", seeds.len())));
                }
                if speeds.len() > 1 && !t.contains("{speed}") {
                    return Err(err(raw_wind.span(), "files", format!("\"{t}\" has no {{speed}} but {} speeds are given", speeds.len())));
                }
                WindSource::Files { template: t.clone(), seeds }
            }
            (false, None) => WindSource::Base,
        };
        let wind = match (&raw.turbulence, wind) {
            (None, w) => w,
            (Some(t), WindSource::Base) => {
                let line = line_of(text, t.span().start);
                let seeds: Vec<String> = match &w.seeds {
                    None => {
                        return Err(InputError::invalid(path, Some(line), "seeds", String::from("is missing: [turbulence] needs [wind] seeds = [...], the RandSeed1 of each field")));
                    }
                    Some(v) => v
                        .iter()
                        .map(|s| match s {
                            toml::Value::Integer(i) if i.abs() < i32::MAX as i64 => Ok(i.to_string()),
                            other => Err(err(raw_wind.span(), "seeds", format!("must be integers (TurbSim's RandSeed1), found {other}"))),
                        })
                        .collect::<Result<_, _>>()?,
                };
                if seeds.is_empty() {
                    return Err(err(raw_wind.span(), "seeds", "is empty".into()));
                }
                WindSource::Turbulence { spec: turbulence(t, line, &err)?, seeds }
            }
            (Some(t), _) => {
                return Err(err(t.span(), "turbulence", "makes the wind itself: leave steady and files out of [wind]".into()));
            }
        };
        if w.shear.is_some() && !w.steady {
            return Err(err(raw_wind.span(), "shear", "applies to steady wind only".into()));
        }

        let mut channels = Vec::new();
        for c in &raw.channel {
            let r = c.get_ref();
            if !(r.m > 0.0) {
                return Err(err(c.span(), "m", format!("Wöhler exponent of {} must be > 0, found {}", r.name, r.m)));
            }
            channels.push(Channel { name: r.name.clone(), m: r.m });
        }
        let positive = |v: &Option<Spanned<f64>>, key: &str, default: f64, allow_zero: bool| -> Result<f64, InputError> {
            match v {
                None => Ok(default),
                Some(s) => {
                    let x = *s.get_ref();
                    if x > 0.0 || (allow_zero && x == 0.0) {
                        Ok(x)
                    } else {
                        Err(err(s.span(), key, format!("must be {}, found {x}", if allow_zero { ">= 0" } else { "> 0" })))
                    }
                }
            }
        };
        let discard = positive(&raw.discard, "discard", 0.0, true)?;
        let vave = positive(&raw.vave, "vave", 8.5, false)?;
        let availability = positive(&raw.availability, "availability", 1.0, false)?;
        let n_eq = positive(&raw.n_eq, "n_eq", 1e6, false)?;

        let settings = |t: &toml::Table, section: &str| -> Result<Vec<Setting>, InputError> {
            let mut out = Vec::new();
            for (k, v) in t {
                let value = match v {
                    toml::Value::String(s) => s.clone(),
                    toml::Value::Integer(i) => i.to_string(),
                    toml::Value::Float(f) => format!("{f:?}"),
                    toml::Value::Boolean(b) => if *b { "True".into() } else { "False".into() },
                    other => {
                        let line = find_key_line(text, section, k);
                        return Err(InputError::invalid(path, line, k, format!("must be a string, number or boolean, found {other}")));
                    }
                };
                out.push(Setting { variable: k.clone(), value, line: find_key_line(text, section, k).unwrap_or(0) });
            }
            Ok(out)
        };
        let set = settings(&raw.set, "set")?;
        let set_aerodyn = settings(&raw.set_aerodyn, "set_aerodyn")?;

        let variations = variations(path, text, &raw.vary)?;
        let mut study = Study {
            path: path.to_path_buf(),
            title: raw.title.unwrap_or_else(|| stem.clone()),
            base,
            out_dir,
            blade,
            fem,
            fem_polynomials: raw.fem_polynomials,
            track_modes: raw.track_modes.unwrap_or(true),
            speeds,
            wind,
            channels,
            power: raw.power.unwrap_or_else(|| "GenPwr".into()),
            tip: raw.tip.unwrap_or_else(|| vec!["OoPDefl1".into()]),
            discard,
            vave,
            availability,
            n_eq,
            set,
            set_aerodyn,
            variations,
            decks: super::decks::parse_decks(path, text, &raw.deck)?,
            reference: None,
        };
        // Checked against the decks and variants read above.
        study.reference = raw.reference.as_ref().map(|r| super::reference::parse_reference(path, text, r, &study)).transpose()?;
        Ok(study)
    }
}

/// The `[[vary]]` entries: each a blade or deck change and its factors.
fn variations(path: &Path, text: &str, vary: &[Spanned<RawVary>]) -> Result<Vec<Variation>, InputError> {
    let err = |span: std::ops::Range<usize>, key: &str, msg: String| InputError::invalid(path, Some(line_of(text, span.start)), key, msg);
    let mut variations = Vec::new();
    for v in vary {
        let r = v.get_ref();
        let change = match r.what.to_ascii_lowercase().as_str() {
            "gj" => Change::BladeGj,
            "sweep_exponent" => Change::SweepExponent,
            "tip_sweep" => Change::TipSweep,
            "column" => {
                let (Some(file), Some(column)) = (&r.file, &r.column) else {
                    return Err(err(v.span(), "vary", "what = \"column\" needs file and column".into()));
                };
                Change::Column { file: file.clone(), column: column.clone() }
            }
            other => {
                return Err(err(v.span(), "what", format!("must be gj, sweep_exponent, tip_sweep or column, found \"{other}\"")));
            }
        };
        if !matches!(change, Change::Column { .. }) && (r.file.is_some() || r.column.is_some()) {
            return Err(err(v.span(), "vary", format!("file and column apply to what = \"column\" only, not \"{}\"", r.what)));
        }
        if r.factors.is_empty() || r.factors.iter().any(|f| !(*f > 0.0) || !f.is_finite()) {
            return Err(err(v.span(), "factors", format!("must be one or more factors > 0, found {:?}", r.factors)));
        }
        let name = r.name.clone().unwrap_or_else(|| match &change {
            Change::BladeGj => "Torsional stiffness".into(),
            Change::SweepExponent => "Sweep exponent".into(),
            Change::TipSweep => "Tip sweep".into(),
            Change::Column { file, column } => format!("{column} of {file}"),
        });
        variations.push(Variation { name, change, factors: r.factors.clone(), line: line_of(text, v.span().start) });
    }
    Ok(variations)
}

/// The line of `key = ...` inside the `[section]` table (for values TOML's spans do not reach).
fn find_key_line(text: &str, section: &str, key: &str) -> Option<usize> {
    let mut inside = false;
    for (i, l) in text.lines().enumerate() {
        let t = l.trim();
        if t.starts_with('[') {
            inside = t.trim_matches(['[', ']']).trim() == section;
            continue;
        }
        if inside && t.split_once('=').is_some_and(|(k, _)| k.trim().trim_matches('"') == key) {
            return Some(i + 1);
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p() -> PathBuf {
        PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/examples/study/x.toml"))
    }

    const MIN: &str = "base = \"../../legacy_inputs/fast-v7.00.01a-certtest/Test13.fst\"\n[wind]\nspeeds = { from = 3, to = 25, step = 2 }\nsteady = true\n";

    #[test]
    fn range_of_speeds_and_defaults() {
        let s = Study::parse(&p(), MIN).unwrap();
        assert_eq!(s.speeds, vec![3.0, 5.0, 7.0, 9.0, 11.0, 13.0, 15.0, 17.0, 19.0, 21.0, 23.0, 25.0]);
        assert_eq!(s.wind, WindSource::Steady { shear: 0.0 });
        assert_eq!(s.power, "GenPwr");
        assert_eq!(s.vave, 8.5);
        assert!(s.out_dir.ends_with("x-runs"));
    }

    #[test]
    fn type_errors_name_line_and_key() {
        let t = format!("{MIN}discard = \"ten\"\n");
        let e = Study::parse(&p(), &t).unwrap_err().to_string();
        // TOML puts the top-level key after [wind] into the wind table.
        assert!(e.contains("x.toml:5: discard unknown field"), "{e}");
    }
}
