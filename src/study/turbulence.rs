//! A study's turbulent winds (the `[turbulence]` table): one full-field `.bts` per (wind speed,
//! seed), made by the built-in TurbSim generator ([`crate::turbsim`]) from a TurbSim v2.00
//! input the study writes, cached on disk under `OUT_DIR/wind/wsSPEED_sSEED/`.
//!
//! The cache is keyed by the whole input: `key.txt`, written last, holds the generator's
//! program line and the input text; a folder whose key differs (another class, grid, duration,
//! seed, or another generator version) is made again, one whose key matches is reused. A field
//! is written into a private folder and renamed into place, so two processes (Slurm tasks) that
//! make the same field at once leave one whole folder.

use std::path::{Path, PathBuf};

use rayon::prelude::*;

use super::case::label;
use super::file::Study;
use crate::error::{Error, InputError, Result};
use crate::input::grammar::SourceFile;
use crate::input::turbsim::TurbSimInput;

/// What the study asks of the generator; each (speed, seed) fills in URef and RandSeed1.
#[derive(Debug, Clone, PartialEq)]
pub struct Turbulence {
    /// TurbModel: "IECKAI" or "IECVKM".
    pub model: String,
    /// IECstandard, e.g. "1-ED3", "1-ED2".
    pub standard: String,
    /// IECturbc: "A", "B", "C" or the turbulence intensity in percent.
    pub class: String,
    /// IEC_WindType: "NTM", "1ETM", "1EWM1", ...
    pub wind_type: String,
    /// NumGrid_Z, NumGrid_Y.
    pub grid: [usize; 2],
    /// GridHeight, GridWidth (m).
    pub size: [f64; 2],
    /// HubHt = RefHt (m): the speeds are the mean wind at this height.
    pub hub_height: f64,
    /// TimeStep (s).
    pub time_step: f64,
    /// AnalysisTime = UsableTime (s).
    pub duration: f64,
    /// RandSeed2: "RNSNLW" (the fast generator) or "RANLUX".
    pub rng: String,
    /// The 1-based line of the `[turbulence]` table in the study file.
    pub line: usize,
}

/// The TurbSim variable of each `[turbulence]` key (for errors found in the generated input).
pub const KEYS: &[(&str, &[&str])] = &[
    ("model", &["TurbModel"]),
    ("standard", &["IECstandard"]),
    ("class", &["IECturbc"]),
    ("wind_type", &["IEC_WindType", "ETMc"]),
    ("grid", &["NumGrid_Z", "NumGrid_Y"]),
    ("size", &["GridHeight", "GridWidth"]),
    ("hub_height", &["HubHt", "RefHt"]),
    ("time_step", &["TimeStep"]),
    ("duration", &["AnalysisTime", "UsableTime"]),
    ("rng", &["RandSeed2"]),
];

/// The study key a TurbSim input variable comes from (`[wind] seeds`/`speeds` for the seed and
/// URef).
pub fn key_of(variable: &str) -> &'static str {
    match variable {
        "RandSeed1" => "seeds",
        "URef" => "speeds",
        v => KEYS.iter().find(|(_, vars)| vars.iter().any(|x| x.eq_ignore_ascii_case(v))).map(|(k, _)| *k).unwrap_or("turbulence"),
    }
}

impl Turbulence {
    /// The TurbSim v2.00 input of one field: only the `.bts` (and TurbSim's `.sum`) is written.
    pub fn input_text(&self, speed: f64, seed: &str) -> String {
        let [nz, ny] = self.grid;
        let [gh, gw] = self.size;
        let (hub, dt, t) = (self.hub_height, self.time_step, self.duration);
        let q = |s: &str| format!("\"{s}\"");
        format!(
            "---------TurbSim v2.00.* Input File------------------------\n\
written by curvefast study: {speed} m/s, seed {seed}\n\
---------Runtime Options-----------------------------------\n\
False         Echo            - Echo input data (flag)\n\
{seed}        RandSeed1       - First random seed\n\
{rng}         RandSeed2       - Second random seed or pRNG (RANLUX or RNSNLW)\n\
False         WrBHHTP         - Hub-height binary file (flag)\n\
False         WrFHHTP         - Hub-height formatted file (flag)\n\
False         WrADHH          - AeroDyn hub-height file (flag)\n\
True          WrADFF          - Full-field TurbSim binary .bts (flag)\n\
False         WrBLFF          - Bladed-style .wnd (flag)\n\
False         WrADTWR         - Tower points (flag)\n\
False         WrFMTFF         - Formatted .u/.v/.w (flag)\n\
False         WrACT           - Coherent turbulence .cts (flag)\n\
True          Clockwise       - Clockwise rotation looking downwind (flag)\n\
0             ScaleIEC        - Scale IEC turbulence (0 no, 1 hub, 2 all points)\n\
\n\
--------Turbine/Model Specifications-----------------------\n\
{nz}          NumGrid_Z       - Vertical grid-point matrix dimension\n\
{ny}          NumGrid_Y       - Horizontal grid-point matrix dimension\n\
{dt}          TimeStep        - Time step [seconds]\n\
{t}           AnalysisTime    - Length of analysis time series [seconds]\n\
{t}           UsableTime      - Usable length of output time series [seconds]\n\
{hub}         HubHt           - Hub height [m]\n\
{gh}          GridHeight      - Grid height [m]\n\
{gw}          GridWidth       - Grid width [m]\n\
0             VFlowAng        - Vertical mean flow (uptilt) angle [degrees]\n\
0             HFlowAng        - Horizontal mean flow (skew) angle [degrees]\n\
\n\
--------Meteorological Boundary Conditions-------------------\n\
{model}       TurbModel       - Turbulence model\n\
\"unused\"    UserFile        - User file\n\
{std}         IECstandard     - IEC standard\n\
{class}       IECturbc        - IEC turbulence characteristic\n\
{wtype}       IEC_WindType    - IEC turbulence type\n\
\"default\"   ETMc            - ETM c parameter\n\
\"default\"   WindProfileType - Wind profile type\n\
\"unused\"    ProfileFile     - Profile file\n\
{hub}         RefHt           - Height of the reference velocity (URef) [m]\n\
{speed}       URef            - Mean (total) velocity at the reference height [m/s]\n\
\"default\"   ZJetMax         - Jet height [m]\n\
\"default\"   PLExp           - Power law exponent [-]\n\
\"default\"   Z0              - Surface roughness length [m]\n\
\n\
--------Non-IEC Meteorological Boundary Conditions------------\n\
\"default\"   Latitude        - Site latitude [degrees]\n\
0.05          RICH_NO         - Gradient Richardson number [-]\n\
\"default\"   UStar           - Friction or shear velocity [m/s]\n\
\"default\"   ZI              - Mixing layer depth [m]\n\
\"default\"   PC_UW           - u'w'\n\
\"default\"   PC_UV           - u'v'\n\
\"default\"   PC_VW           - v'w'\n\
\n\
--------Spatial Coherence Parameters----------------------------\n\
\"default\"   SCMod1          - u coherence model\n\
\"default\"   SCMod2          - v coherence model\n\
\"default\"   SCMod3          - w coherence model\n\
\"default\"   InCDec1         - u coherence parameters\n\
\"default\"   InCDec2         - v coherence parameters\n\
\"default\"   InCDec3         - w coherence parameters\n\
\"default\"   CohExp          - Coherence exponent\n",
            rng = q(&self.rng),
            model = q(&self.model),
            std = q(&self.standard),
            class = q(&self.class),
            wtype = q(&self.wind_type),
        )
    }

    /// The generator's reading of one field's input (errors name the generated file's line).
    pub fn input(&self, dir: &Path, speed: f64, seed: &str) -> std::result::Result<TurbSimInput, InputError> {
        let text = self.input_text(speed, seed);
        TurbSimInput::parse(&SourceFile::from_str(&dir.join("turbsim.inp"), &text))
    }
}

/// The cache folder of one field.
pub fn wind_dir(study: &Study, speed: f64, seed: &str) -> PathBuf {
    study.out_dir.join("wind").join(format!("ws{}_s{seed}", label(speed)))
}

/// The `.bts` a case at `speed`, `seed` reads.
pub fn bts_path(study: &Study, speed: f64, seed: &str) -> PathBuf {
    wind_dir(study, speed, seed).join("turbsim.bts")
}

const KEY_FILE: &str = "key.txt";

fn key(spec: &Turbulence, speed: f64, seed: &str) -> String {
    format!("{}\n{}", crate::turbsim::program_id(), spec.input_text(speed, seed))
}

/// True when the cached field was made from exactly this input by this generator.
pub fn is_cached(study: &Study, spec: &Turbulence, speed: f64, seed: &str) -> bool {
    let dir = wind_dir(study, speed, seed);
    dir.join("turbsim.bts").is_file() && std::fs::read_to_string(dir.join(KEY_FILE)).is_ok_and(|k| k == key(spec, speed, seed))
}

/// Makes the field of (`speed`, `seed`) unless the cache holds it; returns its `.bts` and
/// whether it was made now.
pub fn ensure(study: &Study, spec: &Turbulence, speed: f64, seed: &str) -> Result<(PathBuf, bool)> {
    let dir = wind_dir(study, speed, seed);
    let bts = dir.join("turbsim.bts");
    if is_cached(study, spec, speed, seed) {
        return Ok((bts, false));
    }
    let parent = dir.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, e))?;
    let tmp = tempfile::Builder::new().prefix(".making-").tempdir_in(parent).map_err(|e| Error::io(parent, e))?;
    let text = spec.input_text(speed, seed);
    let inp_path = tmp.path().join("turbsim.inp");
    std::fs::write(&inp_path, &text).map_err(|e| Error::io(&inp_path, e))?;
    let inp = TurbSimInput::parse(&SourceFile::from_str(&inp_path, &text))?;
    crate::turbsim::run(&inp, &tmp.path().join("turbsim"))?;
    let kp = tmp.path().join(KEY_FILE);
    std::fs::write(&kp, key(spec, speed, seed)).map_err(|e| Error::io(&kp, e))?;
    if dir.exists() && !is_cached(study, spec, speed, seed) {
        std::fs::remove_dir_all(&dir).map_err(|e| Error::io(&dir, e))?;
    }
    let made = tmp.keep();
    if std::fs::rename(&made, &dir).is_err() {
        // Another process put the same field in place meanwhile.
        let _ = std::fs::remove_dir_all(&made);
        if !is_cached(study, spec, speed, seed) {
            return Err(Error::Unsupported(format!("{}: could not put the generated wind in place", dir.display())));
        }
        return Ok((bts, false));
    }
    Ok((bts, true))
}

/// Makes every field the study needs that the cache lacks, in parallel; returns how many were
/// made and how many reused.
pub fn prepare(study: &Study, spec: &Turbulence, seeds: &[String]) -> Result<(usize, usize)> {
    let pairs: Vec<(f64, &String)> = study.speeds.iter().flat_map(|&v| seeds.iter().map(move |s| (v, s))).collect();
    let made: Vec<bool> = pairs.par_iter().map(|(v, s)| ensure(study, spec, *v, s).map(|(_, m)| m)).collect::<Result<_>>()?;
    let n = made.iter().filter(|&&m| m).count();
    Ok((n, made.len() - n))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> Turbulence {
        Turbulence {
            model: "IECKAI".into(),
            standard: "1-ED3".into(),
            class: "A".into(),
            wind_type: "NTM".into(),
            grid: [5, 5],
            size: [80.0, 80.0],
            hub_height: 84.0,
            time_step: 0.1,
            duration: 30.0,
            rng: "RNSNLW".into(),
            line: 1,
        }
    }

    #[test]
    fn input_is_read_by_the_generator() {
        let inp = spec().input(Path::new("/tmp"), 12.0, "7").unwrap();
        assert_eq!((inp.NumGrid_Z, inp.NumGrid_Y, inp.RandSeed1), (5, 5, 7));
        assert_eq!((inp.HubHt, inp.URef), (84.0, Some(12.0)));
        let p = crate::turbsim::params::Params::from_input(&inp).unwrap();
        assert_eq!(p.turbc, Some('A'));
        let mut bad = spec();
        bad.model = "SMOOTH".into();
        let e = crate::turbsim::params::Params::from_input(&bad.input(Path::new("/tmp"), 12.0, "7").unwrap()).unwrap_err();
        assert_eq!(key_of(&e.variable), "model", "{e}");
    }
}
