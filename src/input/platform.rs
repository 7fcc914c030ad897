//! FAST v7 platform file, read as FAST's `GetPtfm` reads it (PtfmModel 1, 2 or 3).
//!
//! The layout after `PLATFORM (CONT)` depends on PtfmModel: onshore (1) has PtfmLdMod only;
//! fixed-bottom offshore (2) may go on with FAST's undocumented monopile sections (a line
//! exactly equal to `TOWER (CONT)`'s header); floating (3) with PtfmLdMod `FltngPtfmLd` goes on
//! with the WAMIT, mooring-line, wave and current sections. All are read as FAST reads them;
//! the simulation itself refuses PtfmModel 2 and 3. Several checks compare with the primary
//! file (TwrDraft against TowerHt and TwrRBHt, WaveTMax against TMax, WaveKinNd against TwrNodes,
//! Gravity for floating platforms), so the reader takes a [`PtfmContext`].
//!
//! Units: PtfmRoll, PtfmPitch, PtfmYaw and the mooring-line azimuths are converted to radians
//! (as `Input()` and `GetPtfm` do); wave and current headings stay in degrees (converted by
//! FAST's hydrodynamics code, not by the reader).
#![allow(non_snake_case)]

use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::input::fst::{PrimaryFile, D2R};
use crate::input::grammar::{parse_real, LineMap, SourceFile, Tracked};

/// What `GetPtfm` needs to know of the primary file.
#[derive(Debug, Clone, PartialEq)]
pub struct PtfmContext {
    pub PtfmModel: i32,
    pub TowerHt: f64,
    pub TwrRBHt: f64,
    pub TMax: f64,
    pub TwrNodes: usize,
    pub Gravity: f64,
}

impl From<&PrimaryFile> for PtfmContext {
    fn from(p: &PrimaryFile) -> Self {
        PtfmContext {
            PtfmModel: p.PtfmModel,
            TowerHt: p.TowerHt,
            TwrRBHt: p.TwrRBHt,
            TMax: p.TMax,
            TwrNodes: p.TwrNodes,
            Gravity: p.Gravity,
        }
    }
}

/// A value that may be the keyword `DEFAULT` (WavePkShp, CurrSSDir).
#[derive(Debug, Clone, PartialEq)]
pub enum OrDefault {
    /// `DEFAULT`: FAST derives the value (WavePkShp from WaveHs and WaveTp; CurrSSDir = WaveDir).
    Default,
    Value(f64),
}

/// The incident-wave section.
#[derive(Debug, Clone, PartialEq)]
pub struct Waves {
    /// Water density (kg/m³).
    pub WtrDens: f64,
    /// Water depth (m).
    pub WtrDpth: f64,
    /// Wave kinematics model {0: none, 1: regular, 2: JONSWAP/Pierson-Moskowitz, 3: user
    /// spectrum, 4: GH Bladed data (fixed-bottom only)} (switch).
    pub WaveMod: i32,
    /// Stretching model {0: none, 1: vertical, 2: extrapolation, 3: Wheeler} (switch);
    /// fixed-bottom only, read when WaveMod > 0.
    pub WaveStMod: Option<i32>,
    /// Analysis time of the incident waves (s); read when WaveMod > 0.
    pub WaveTMax: Option<f64>,
    /// Time step of the incident waves (s); read when WaveMod > 0.
    pub WaveDT: Option<f64>,
    /// Significant wave height (m); WaveMod 1 or 2.
    pub WaveHs: Option<f64>,
    /// Peak spectral period (s); WaveMod 1 or 2.
    pub WaveTp: Option<f64>,
    /// Peak shape parameter (-); WaveMod 2.
    pub WavePkShp: Option<OrDefault>,
    /// Wave heading (degrees); WaveMod 1..3.
    pub WaveDir: Option<f64>,
    /// Random seeds (-); WaveMod 1..3.
    pub WaveSeed: Option<[i32; 2]>,
    /// Root name of GH Bladed wave files; WaveMod 4.
    pub GHWvFile: Option<String>,
}

/// The current section (values read when CurrMod = 1).
#[derive(Debug, Clone, PartialEq)]
pub struct Current {
    /// Current profile model {0: none, 1: standard, 2: user routine UserCurrent} (switch).
    pub CurrMod: i32,
    /// Sub-surface current speed at still water level (m/s).
    pub CurrSSV0: Option<f64>,
    /// Sub-surface current heading (degrees) or DEFAULT (= WaveDir).
    pub CurrSSDir: Option<OrDefault>,
    /// Near-surface current reference depth (m).
    pub CurrNSRef: Option<f64>,
    /// Near-surface current speed at still water level (m/s).
    pub CurrNSV0: Option<f64>,
    /// Near-surface current heading (degrees).
    pub CurrNSDir: Option<f64>,
    /// Depth-independent current speed (m/s).
    pub CurrDIV: Option<f64>,
    /// Depth-independent current heading (degrees).
    pub CurrDIDir: Option<f64>,
}

/// FAST's undocumented monopile sections of a fixed-bottom platform file.
#[derive(Debug, Clone, PartialEq)]
pub struct Monopile {
    /// Tower loading model {0: none, 1: Morison's equation, 2: user routine UserTwrLd} (switch).
    pub TwrLdMod: i32,
    /// Tower diameter in Morison's equation (m); TwrLdMod 1.
    pub TwrDiam: Option<f64>,
    /// Normalized added-mass coefficient in Morison's equation (-); TwrLdMod 1.
    pub TwrCA: Option<f64>,
    /// Normalized viscous-drag coefficient in Morison's equation (-); TwrLdMod 1.
    pub TwrCD: Option<f64>,
    pub waves: Waves,
    pub current: Current,
    /// Number of points where wave kinematics are output, 0..9 (-).
    pub NWaveKin: usize,
    /// Tower nodes of those points (-).
    pub WaveKinNd: Vec<i64>,
}

/// One quasi-static mooring line (LineMod 1).
#[derive(Debug, Clone, PartialEq)]
pub struct MooringLine {
    /// Radial distance of the anchor from the inertial-frame origin (m).
    pub LRadAnch: f64,
    /// Azimuth of the anchor from the xi axis (rad; file: degrees).
    pub LAngAnch: f64,
    /// Depth of the anchor below the origin (m).
    pub LDpthAnch: f64,
    /// Radial distance of the fairlead from the platform reference (m).
    pub LRadFair: f64,
    /// Azimuth of the fairlead from the xt axis (rad; file: degrees).
    pub LAngFair: f64,
    /// Draft of the fairlead below the platform reference (m).
    pub LDrftFair: f64,
    /// Unstretched length (m).
    pub LUnstrLen: f64,
    /// Diameter (m).
    pub LDiam: f64,
    /// Mass per unit length (kg/m).
    pub LMassDen: f64,
    /// Extensional stiffness (N).
    pub LEAStff: f64,
    /// Seabed drag coefficient; negative means no seabed interaction (-).
    pub LSeabedCD: f64,
    /// Fairlead tension tolerance (m).
    pub LTenTol: f64,
}

impl MooringLine {
    /// Anchor position in the inertial frame (FAST's LAnchxi, LAnchyi, LAnchzi) (m).
    pub fn anchor(&self) -> [f64; 3] {
        [self.LRadAnch * self.LAngAnch.cos(), self.LRadAnch * self.LAngAnch.sin(), -self.LDpthAnch]
    }

    /// Fairlead position in the platform frame (FAST's LFairxt, LFairyt, LFairzt) (m).
    pub fn fairlead(&self) -> [f64; 3] {
        [self.LRadFair * self.LAngFair.cos(), self.LRadFair * self.LAngFair.sin(), -self.LDrftFair]
    }
}

/// FAST's undocumented floating-platform sections (PtfmLdMod `FltngPtfmLd`).
#[derive(Debug, Clone, PartialEq)]
pub struct Floating {
    /// Root name of the WAMIT output files.
    pub WAMITFile: String,
    /// Displaced water volume of the undisplaced platform (m³).
    pub PtfmVol0: f64,
    /// Platform nodes of the Morison viscous-drag term (-).
    pub PtfmNodes: usize,
    /// Effective platform draft of the viscous-drag term (m).
    pub PtfmDraft: f64,
    /// Effective platform diameter of the viscous-drag term (m).
    pub PtfmDiam: f64,
    /// Effective viscous-drag coefficient (-).
    pub PtfmCD: f64,
    /// Analysis time of the wave-radiation kernel; 0 disables radiation damping (s).
    pub RdtnTMax: f64,
    /// Time step of the wave-radiation kernel (s).
    pub RdtnDT: f64,
    /// Number of mooring lines (-).
    pub NumLines: usize,
    /// Mooring line model {0: none (no lines), 1: quasi-static, 2: user routine UserLine} (switch).
    pub LineMod: i32,
    /// The quasi-static lines (LineMod 1).
    pub lines: Vec<MooringLine>,
    pub waves: Waves,
    pub current: Current,
    /// Number of points where wave kinematics are output, 0..9 (-).
    pub NWaveKin: usize,
    /// Platform nodes of those points (-).
    pub WaveKinNd: Vec<i64>,
}

/// The FAST v7 platform file.
#[derive(Debug, Clone, PartialEq)]
pub struct PlatformFile {
    pub path: PathBuf,
    /// 1-based lines of the variables.
    pub lines: LineMap,
    /// Echo record in FAST's layout.
    pub echo: Vec<String>,
    /// Title (line 3).
    pub title: String,
    /// The PtfmModel this file was read for (from the primary file).
    pub PtfmModel: i32,
    /// Platform surge DOF (flag).
    pub PtfmSgDOF: bool,
    /// Platform sway DOF (flag).
    pub PtfmSwDOF: bool,
    /// Platform heave DOF (flag).
    pub PtfmHvDOF: bool,
    /// Platform roll DOF (flag).
    pub PtfmRDOF: bool,
    /// Platform pitch DOF (flag).
    pub PtfmPDOF: bool,
    /// Platform yaw DOF (flag).
    pub PtfmYDOF: bool,
    /// Initial or fixed surge (m).
    pub PtfmSurge: f64,
    /// Initial or fixed sway (m).
    pub PtfmSway: f64,
    /// Initial or fixed heave (m).
    pub PtfmHeave: f64,
    /// Initial or fixed roll (rad; file: degrees).
    pub PtfmRoll: f64,
    /// Initial or fixed pitch (rad; file: degrees).
    pub PtfmPitch: f64,
    /// Initial or fixed yaw (rad; file: degrees).
    pub PtfmYaw: f64,
    /// Downward distance from ground (onshore) or MSL (offshore) to the tower base (m).
    pub TwrDraft: f64,
    /// Downward distance from ground or MSL to the platform CM (m).
    pub PtfmCM: f64,
    /// Downward distance from ground or MSL to the platform reference point (m).
    pub PtfmRef: f64,
    /// Platform mass (kg).
    pub PtfmMass: f64,
    /// Platform roll inertia about the platform CM (kg·m²).
    pub PtfmRIner: f64,
    /// Platform pitch inertia about the platform CM (kg·m²).
    pub PtfmPIner: f64,
    /// Platform yaw inertia about the platform CM (kg·m²).
    pub PtfmYIner: f64,
    /// Platform loading model {0: none, 1: user routine UserPtfmLd; 9999: FAST's undocumented
    /// floating-platform loading, `FltngPtfmLd`} (switch).
    pub PtfmLdMod: i32,
    /// FAST's CompHydro: the undocumented hydrodynamics sections were found.
    pub CompHydro: bool,
    /// Monopile sections (PtfmModel 2 with the `TOWER (CONT)` header).
    pub monopile: Option<Monopile>,
    /// Floating-platform sections (PtfmModel 3 with `FltngPtfmLd`).
    pub floating: Option<Floating>,
}

/// The exact header FAST compares (80 columns) to detect the monopile sections.
const TOWER_CONT: &str = "---------------------- TOWER (CONT) --------------------------------------------";

/// A number or the keyword DEFAULT (FAST reads the word, then the number from it).
fn or_default(t: &mut Tracked<'_>, name: &str) -> Result<OrDefault, InputError> {
    let (w, _) = t.token(name)?;
    if w.trim().eq_ignore_ascii_case("DEFAULT") {
        return Ok(OrDefault::Default);
    }
    parse_real(&w).map(OrDefault::Value).ok_or_else(|| {
        InputError::expected(t.path(), t.lines.get(name), name, "real or DEFAULT", &w)
    })
}

/// The wave section; `fixed` selects the fixed-bottom layout (with WaveStMod, WaveMod 4 and
/// GHWvFile) over the floating one.
fn waves(t: &mut Tracked<'_>, ctx: &PtfmContext, fixed: bool, wtr_dpth_min: f64) -> Result<Waves, InputError> {
    let WtrDens = t.real("WtrDens")?;
    t.check(WtrDens >= 0.0, "WtrDens", "must not be negative", WtrDens)?;
    let WtrDpth = t.real("WtrDpth")?;
    if fixed {
        t.check(WtrDpth > 0.0, "WtrDpth", "must be greater than zero", WtrDpth)?;
    } else {
        t.check(WtrDpth > wtr_dpth_min, "WtrDpth", &format!("must be greater than PtfmDraft ({wtr_dpth_min})"), WtrDpth)?;
    }
    let WaveMod = t.int32("WaveMod")?;
    let max_mod = if fixed { 4 } else { 3 };
    t.check((0..=max_mod).contains(&WaveMod),
        "WaveMod",
        if fixed { "must be 0, 1, 2, 3, or 4" } else { "must be 0, 1, 2, or 3" },
        WaveMod,
    )?;
    let mut w = Waves {
        WtrDens,
        WtrDpth,
        WaveMod,
        WaveStMod: None,
        WaveTMax: None,
        WaveDT: None,
        WaveHs: None,
        WaveTp: None,
        WavePkShp: None,
        WaveDir: None,
        WaveSeed: None,
        GHWvFile: None,
    };
    if WaveMod > 0 {
        if fixed {
            let s = t.int32("WaveStMod")?;
            t.check((0..=3).contains(&s), "WaveStMod", "must be 0, 1, 2, or 3", s)?;
            t.check(s == 3 || WaveMod != 4, "WaveStMod", "must be set to 3 when WaveMod is set to 4", s)?;
            w.WaveStMod = Some(s);
        }
        let tm = t.real("WaveTMax")?;
        t.check(tm >= ctx.TMax, "WaveTMax", &format!("must not be less than TMax ({})", ctx.TMax), tm)?;
        let dt = t.real("WaveDT")?;
        t.check(dt > 0.0, "WaveDT", "must be greater than zero", dt)?;
        w.WaveTMax = Some(tm);
        w.WaveDT = Some(dt);
    } else {
        let names: &[&str] = if fixed { &["WaveStMod", "WaveTMax", "WaveDT"] } else { &["WaveTMax", "WaveDT"] };
        for n in names {
            t.skip_var(n)?;
        }
    }
    if WaveMod > 0 && WaveMod != 4 {
        if WaveMod == 1 || WaveMod == 2 {
            let hs = t.real("WaveHs")?;
            t.check(hs > 0.0, "WaveHs", "must be greater than zero", hs)?;
            let tp = t.real("WaveTp")?;
            t.check(tp > 0.0, "WaveTp", "must be greater than zero", tp)?;
            w.WaveHs = Some(hs);
            w.WaveTp = Some(tp);
        } else {
            t.skip_var("WaveHs")?;
            t.skip_var("WaveTp")?;
        }
        if WaveMod == 2 {
            let p = or_default(t, "WavePkShp")?;
            if let OrDefault::Value(v) = p {
                t.check((1.0..=7.0).contains(&v), "WavePkShp", "must be greater than or equal to 1 and less than or equal to 7", v)?;
            }
            w.WavePkShp = Some(p);
        } else {
            t.skip_var("WavePkShp")?;
        }
        let dir = t.real("WaveDir")?;
        t.angle180(dir, "WaveDir")?;
        w.WaveDir = Some(dir);
        let s1 = t.int32("WaveSeed(1)")?;
        let s2 = t.int32("WaveSeed(2)")?;
        w.WaveSeed = Some([s1, s2]);
    } else {
        for n in ["WaveHs", "WaveTp", "WavePkShp", "WaveDir", "WaveSeed(1)", "WaveSeed(2)"] {
            t.skip_var(n)?;
        }
    }
    if fixed {
        if WaveMod == 4 {
            let f = t.string("GHWvFile")?;
            t.check(!f.trim().is_empty(), "GHWvFile", "must not be an empty string", "\"\"")?;
            w.GHWvFile = Some(f);
        } else {
            t.skip_var("GHWvFile")?;
        }
    }
    Ok(w)
}

fn current(t: &mut Tracked<'_>, wave_mod: i32, fixed: bool) -> Result<Current, InputError> {
    t.com("current")?;
    let CurrMod = t.int32("CurrMod")?;
    t.check((0..=2).contains(&CurrMod), "CurrMod", "must be 0, 1, or 2", CurrMod)?;
    if fixed {
        t.check(CurrMod == 0 || wave_mod != 4, "CurrMod", "must be set to 0 when WaveMod is set to 4", CurrMod)?;
    }
    let mut c = Current {
        CurrMod,
        CurrSSV0: None,
        CurrSSDir: None,
        CurrNSRef: None,
        CurrNSV0: None,
        CurrNSDir: None,
        CurrDIV: None,
        CurrDIDir: None,
    };
    if CurrMod == 1 {
        let v = t.real("CurrSSV0")?;
        t.check(v >= 0.0, "CurrSSV0", "must not be less than zero", v)?;
        c.CurrSSV0 = Some(v);
        let d = or_default(t, "CurrSSDir")?;
        match d {
            OrDefault::Default => {
                t.check(wave_mod != 0, "CurrSSDir", "must not be set to DEFAULT when WaveMod is set to 0", "DEFAULT")?
            }
            OrDefault::Value(v) => t.angle180(v, "CurrSSDir")?,
        }
        c.CurrSSDir = Some(d);
        let v = t.real("CurrNSRef")?;
        t.check(v > 0.0, "CurrNSRef", "must be greater than zero", v)?;
        c.CurrNSRef = Some(v);
        let v = t.real("CurrNSV0")?;
        t.check(v >= 0.0, "CurrNSV0", "must not be less than zero", v)?;
        c.CurrNSV0 = Some(v);
        let v = t.real("CurrNSDir")?;
        t.angle180(v, "CurrNSDir")?;
        c.CurrNSDir = Some(v);
        let v = t.real("CurrDIV")?;
        t.check(v >= 0.0, "CurrDIV", "must not be less than zero", v)?;
        c.CurrDIV = Some(v);
        let v = t.real("CurrDIDir")?;
        t.angle180(v, "CurrDIDir")?;
        c.CurrDIDir = Some(v);
    } else {
        for n in ["CurrSSV0", "CurrSSDir", "CurrNSRef", "CurrNSV0", "CurrNSDir", "CurrDIV", "CurrDIDir"] {
            t.skip_var(n)?;
        }
    }
    Ok(c)
}

/// The wave-kinematics output section: NWaveKin and its node list, each node in 1..=max_node.
fn wave_kin(t: &mut Tracked<'_>, max_node: usize, what: &str) -> Result<(usize, Vec<i64>), InputError> {
    t.com("output (cont)")?;
    let n = t.int("NWaveKin")?;
    t.check((0..=9).contains(&n), "NWaveKin", "must be between 0 and 9 (inclusive)", n)?;
    let nd = t.int_row("WaveKinNd", n as usize)?;
    for v in &nd {
        t.check(*v >= 1 && *v <= max_node as i64,
            "WaveKinNd",
            &format!("values must be between 1 and {max_node} ({what}, inclusive)"),
            v,
        )?;
    }
    Ok((n as usize, nd))
}

impl PlatformFile {
    /// Reads and checks a platform file (`GetPtfm`) for the deck described by `ctx`.
    pub fn read(path: &Path, ctx: &PtfmContext) -> Result<Self, InputError> {
        Self::parse(&SourceFile::read(path)?, ctx)
    }

    /// Reads a platform file in memory.
    pub fn parse(src: &SourceFile, ctx: &PtfmContext) -> Result<Self, InputError> {
        if src.lines.is_empty() {
            return Err(InputError::invalid(&src.path, None, "PtfmSgDOF", "expected, found an empty file"));
        }
        let mut t = Tracked::new(src);
        t.cur.skip(2, "platform-file header")?;
        let title = t.cur.line("platform-file header")?.1.trim().to_string();
        t.com("degree of freedom switches (cont)")?;
        let PtfmSgDOF = t.logical("PtfmSgDOF")?;
        let PtfmSwDOF = t.logical("PtfmSwDOF")?;
        let PtfmHvDOF = t.logical("PtfmHvDOF")?;
        let PtfmRDOF = t.logical("PtfmRDOF")?;
        let PtfmPDOF = t.logical("PtfmPDOF")?;
        let PtfmYDOF = t.logical("PtfmYDOF")?;

        t.com("initial conditions (cont)")?;
        let PtfmSurge = t.real("PtfmSurge")?;
        let PtfmSway = t.real("PtfmSway")?;
        let PtfmHeave = t.real("PtfmHeave")?;
        let mut rot = [0.0; 3];
        for (i, n) in ["PtfmRoll", "PtfmPitch", "PtfmYaw"].iter().enumerate() {
            rot[i] = t.real(n)?;
            t.check((-15.0..=15.0).contains(&rot[i]), n, "must be between -15 and 15 (inclusive)", rot[i])?;
        }

        t.com("turbine configuration (cont)")?;
        let TwrDraft = t.real("TwrDraft")?;
        t.check(TwrDraft > -ctx.TowerHt, "TwrDraft", &format!("must be greater than -TowerHt ({})", -ctx.TowerHt), TwrDraft)?;
        t.check(ctx.TwrRBHt < ctx.TowerHt + TwrDraft,
            "TwrDraft",
            &format!("TwrRBHt ({}) must be greater or equal to 0 and less than TowerHt + TwrDraft", ctx.TwrRBHt),
            TwrDraft,
        )?;
        let PtfmCM = t.real("PtfmCM")?;
        t.check(PtfmCM >= TwrDraft, "PtfmCM", "must not be less than TwrDraft", PtfmCM)?;
        let PtfmRef = t.real("PtfmRef")?;
        t.check(PtfmRef >= TwrDraft, "PtfmRef", "must not be less than TwrDraft", PtfmRef)?;

        t.com("mass and inertia (cont)")?;
        let mut mi = [0.0; 4];
        for (i, n) in ["PtfmMass", "PtfmRIner", "PtfmPIner", "PtfmYIner"].iter().enumerate() {
            mi[i] = t.real(n)?;
            t.check(mi[i] >= 0.0, n, "must not be negative", mi[i])?;
        }

        t.com("platform (cont)")?;
        let PtfmLdMod;
        let mut monopile = None;
        let mut floating = None;
        match ctx.PtfmModel {
            1 | 2 => {
                PtfmLdMod = t.int32("PtfmLdMod")?;
                t.check(PtfmLdMod == 0 || PtfmLdMod == 1, "PtfmLdMod", "must be 0 or 1", PtfmLdMod)?;
                if ctx.PtfmModel == 2 {
                    // FAST reads one more line and compares its first 80 columns with the header.
                    if let Some(l) = t.cur.peek_line() {
                        t.cur.line("TOWER (CONT)")?;
                        let first80: String = l.chars().take(80).collect();
                        if first80.trim_end() == TOWER_CONT {
                            monopile = Some(Self::monopile(&mut t, ctx)?);
                        }
                    }
                }
            }
            3 => {
                let (w, _) = t.token("PtfmLdMod")?;
                if w.trim().eq_ignore_ascii_case("FLTNGPTFMLD") {
                    PtfmLdMod = 9999;
                    t.check(ctx.Gravity > 0.0, "PtfmLdMod", &format!("\"{w}\" requires Gravity greater than zero"), ctx.Gravity)?;
                    t.check(TwrDraft <= 0.0, "TwrDraft", &format!("must be less than or equal to zero when PtfmLdMod is \"{w}\""), TwrDraft)?;
                    t.check(PtfmRef == 0.0, "PtfmRef", &format!("must be zero when PtfmLdMod is \"{w}\""), PtfmRef)?;
                    floating = Some(Self::floating(&mut t, ctx, TwrDraft)?);
                } else {
                    PtfmLdMod = crate::input::grammar::parse_int(&w)
                        .and_then(|v| i32::try_from(v).ok())
                        .ok_or_else(|| InputError::expected(t.path(), t.lines.get("PtfmLdMod"), "PtfmLdMod", "integer or FltngPtfmLd", &w))?;
                    t.check(PtfmLdMod == 0 || PtfmLdMod == 1, "PtfmLdMod", "must be 0 or 1", PtfmLdMod)?;
                }
            }
            m => {
                return Err(InputError::invalid(
                    &src.path,
                    None,
                    "PtfmModel",
                    format!("{m} has no platform file (the primary file's PtfmModel must be 1, 2, or 3)"),
                ))
            }
        }
        let CompHydro = monopile.is_some() || floating.is_some();

        Ok(PlatformFile {
            path: src.path.clone(),
            lines: t.lines,
            echo: t.echo,
            title,
            PtfmModel: ctx.PtfmModel,
            PtfmSgDOF,
            PtfmSwDOF,
            PtfmHvDOF,
            PtfmRDOF,
            PtfmPDOF,
            PtfmYDOF,
            PtfmSurge,
            PtfmSway,
            PtfmHeave,
            PtfmRoll: rot[0] * D2R,
            PtfmPitch: rot[1] * D2R,
            PtfmYaw: rot[2] * D2R,
            TwrDraft,
            PtfmCM,
            PtfmRef,
            PtfmMass: mi[0],
            PtfmRIner: mi[1],
            PtfmPIner: mi[2],
            PtfmYIner: mi[3],
            PtfmLdMod,
            CompHydro,
            monopile,
            floating,
        })
    }

    fn monopile(t: &mut Tracked<'_>, ctx: &PtfmContext) -> Result<Monopile, InputError> {
        let TwrLdMod = t.int32("TwrLdMod")?;
        t.check((0..=2).contains(&TwrLdMod), "TwrLdMod", "must be 0, 1, or 2", TwrLdMod)?;
        let (mut d, mut ca, mut cd) = (None, None, None);
        if TwrLdMod == 1 {
            let v = t.real("TwrDiam")?;
            t.check(v >= 0.0, "TwrDiam", "must not be negative", v)?;
            d = Some(v);
            let v = t.real("TwrCA")?;
            t.check(v >= 0.0, "TwrCA", "must not be negative", v)?;
            ca = Some(v);
            let v = t.real("TwrCD")?;
            t.check(v >= 0.0, "TwrCD", "must not be negative", v)?;
            cd = Some(v);
        } else {
            for n in ["TwrDiam", "TwrCA", "TwrCD"] {
                t.skip_var(n)?;
            }
        }
        t.com("waves")?;
        let waves = waves(t, ctx, true, 0.0)?;
        let current = current(t, waves.WaveMod, true)?;
        let (NWaveKin, WaveKinNd) = wave_kin(t, ctx.TwrNodes, "TwrNodes")?;
        Ok(Monopile { TwrLdMod, TwrDiam: d, TwrCA: ca, TwrCD: cd, waves, current, NWaveKin, WaveKinNd })
    }

    fn floating(t: &mut Tracked<'_>, ctx: &PtfmContext, twr_draft: f64) -> Result<Floating, InputError> {
        let WAMITFile = t.string("WAMITFile")?;
        t.check(!WAMITFile.trim().is_empty(), "WAMITFile", "must not be an empty string", "\"\"")?;
        let PtfmVol0 = t.real("PtfmVol0")?;
        t.check(PtfmVol0 >= 0.0, "PtfmVol0", "must not be negative", PtfmVol0)?;
        let pn = t.int("PtfmNodes")?;
        t.check(pn >= 0, "PtfmNodes", "must not be less than 0", pn)?;
        let PtfmDraft = t.real("PtfmDraft")?;
        t.check(PtfmDraft >= 0.0, "PtfmDraft", "must not be negative", PtfmDraft)?;
        let PtfmDiam = t.real("PtfmDiam")?;
        t.check(PtfmDiam >= 0.0, "PtfmDiam", "must not be negative", PtfmDiam)?;
        let PtfmCD = t.real("PtfmCD")?;
        t.check(PtfmCD >= 0.0, "PtfmCD", "must not be negative", PtfmCD)?;
        let RdtnTMax = t.real("RdtnTMax")?;
        t.check(RdtnTMax >= 0.0, "RdtnTMax", "must not be negative", RdtnTMax)?;
        let RdtnDT = t.real("RdtnDT")?;
        t.check(RdtnDT > 0.0, "RdtnDT", "must be greater than zero", RdtnDT)?;

        t.com("mooring lines")?;
        let nl = t.int("NumLines")?;
        t.check(nl >= 0, "NumLines", "must not be less than zero", nl)?;
        let NumLines = nl as usize;
        let mut LineMod = 0;
        let mut lines = Vec::new();
        if NumLines > 0 {
            LineMod = t.int32("LineMod")?;
            t.check(LineMod == 1 || LineMod == 2, "LineMod", "must be 1 or 2", LineMod)?;
            t.com("mooring line parameter names")?;
            t.com("mooring line parameter units")?;
            if LineMod == 1 {
                for i in 1..=NumLines {
                    let r = t.row("LRadAnch", i, 12)?;
                    // Column problems are reported at the row's line under the column's name.
                    let v = |c: &str| format!("{c}({i})");
                    let checks: [(bool, &str, String, f64); 9] = [
                        (r[0] >= 0.0, "LRadAnch", "must not be less than zero".into(), r[0]),
                        (r[3] >= 0.0, "LRadFair", "must not be less than zero".into(), r[3]),
                        (r[5] >= twr_draft, "LDrftFair", format!("must not be less than TwrDraft ({twr_draft})"), r[5]),
                        (r[2] >= r[5], "LDpthAnch", format!("must not be less than LDrftFair({i}) ({})", r[5]), r[2]),
                        (r[6] > 0.0, "LUnstrLen", "must be greater than zero".into(), r[6]),
                        (r[7] >= 0.0, "LDiam", "must not be less than zero".into(), r[7]),
                        (r[8] >= 0.0, "LMassDen", "must not be less than zero".into(), r[8]),
                        (r[9] > 0.0, "LEAStff", "must be greater than zero".into(), r[9]),
                        (r[11] > 0.0, "LTenTol", "must be greater than zero".into(), r[11]),
                    ];
                    for (ok, c, msg, x) in checks {
                        t.check(ok, &v(c), &msg, x)?;
                    }
                    lines.push(MooringLine {
                        LRadAnch: r[0],
                        LAngAnch: r[1] * D2R,
                        LDpthAnch: r[2],
                        LRadFair: r[3],
                        LAngFair: r[4] * D2R,
                        LDrftFair: r[5],
                        LUnstrLen: r[6],
                        LDiam: r[7],
                        LMassDen: r[8],
                        LEAStff: r[9],
                        LSeabedCD: r[10],
                        LTenTol: r[11],
                    });
                }
            }
        } else {
            t.skip_var("LineMod")?;
            t.com("mooring line parameter names")?;
            t.com("mooring line parameter units")?;
        }

        t.com("waves")?;
        let waves = waves(t, ctx, false, PtfmDraft)?;
        for (i, l) in lines.iter().enumerate() {
            t.check(waves.WtrDpth >= l.LDpthAnch,
                "WtrDpth",
                &format!("must not be less than LDpthAnch({}) ({})", i + 1, l.LDpthAnch),
                waves.WtrDpth,
            )?;
        }
        let current = current(t, waves.WaveMod, false)?;
        let (NWaveKin, WaveKinNd) = wave_kin(t, pn as usize, "PtfmNodes")?;
        Ok(Floating {
            WAMITFile,
            PtfmVol0,
            PtfmNodes: pn as usize,
            PtfmDraft,
            PtfmDiam,
            PtfmCD,
            RdtnTMax,
            RdtnDT,
            NumLines,
            LineMod,
            lines,
            waves,
            current,
            NWaveKin,
            WaveKinNd,
        })
    }

    /// An error about `name` of this file, at the line it was read from.
    pub fn error(&self, name: &str, message: impl Into<String>) -> InputError {
        InputError::invalid(&self.path, self.lines.find(name), name, message)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ctx(model: i32) -> PtfmContext {
        PtfmContext { PtfmModel: model, TowerHt: 80.0, TwrRBHt: 0.0, TMax: 60.0, TwrNodes: 20, Gravity: 9.80665 }
    }

    #[test]
    fn reads_onshore_example() {
        let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest/Platform.dat");
        let f = PlatformFile::read(&p, &ctx(1)).unwrap();
        assert_eq!(f.PtfmLdMod, 0);
        assert!(!f.PtfmSgDOF && !f.CompHydro);
        assert_eq!(f.lines.get("PtfmLdMod"), Some(28));
        // Fixed-bottom with nothing after PtfmLdMod: no monopile sections.
        let f = PlatformFile::read(&p, &ctx(2)).unwrap();
        assert!(f.monopile.is_none());
    }

    const HEAD: &str = "-\n- FAST PLATFORM FILE\ntitle\n- FEATURE FLAGS\nF a\nF a\nF a\nF a\nF a\nF a\n- IC\n0 a\n0 a\n0 a\n0 a\n1.0 PtfmPitch\n0 a\n- CONFIG\n20.0 TwrDraft\n20.0 PtfmCM\n20.0 PtfmRef\n- MASS\n1 a\n1 a\n1 a\n1 a\n- PLATFORM (CONT)\n";

    #[test]
    fn reads_monopile_sections() {
        let text = format!(
            "{HEAD}0 PtfmLdMod\n{TOWER_CONT}\n1 TwrLdMod\n6.0 TwrDiam\n1.0 TwrCA\n0.6 TwrCD\n- WAVES\n1025 WtrDens\n20 WtrDpth\n2 WaveMod\n1 WaveStMod\n630 WaveTMax\n0.25 WaveDT\n6.0 WaveHs\n10.0 WaveTp\nDEFAULT WavePkShp\n0 WaveDir\n123 WaveSeed(1)\n456 WaveSeed(2)\n\"\" GHWvFile\n- CURRENT\n0 CurrMod\n\n\n\n\n\n\n\n- OUTPUT\n2 NWaveKin\n3,7 WaveKinNd\n"
        );
        let f = PlatformFile::parse(&SourceFile::from_str(Path::new("p.dat"), &text), &ctx(2)).unwrap();
        let m = f.monopile.unwrap();
        assert_eq!(m.TwrDiam, Some(6.0));
        assert_eq!(m.waves.WavePkShp, Some(OrDefault::Default));
        assert_eq!(m.waves.WaveSeed, Some([123, 456]));
        assert_eq!(m.WaveKinNd, vec![3, 7]);
        assert!((f.PtfmPitch - D2R).abs() < 1e-15);
        let bad = text.replace("630 WaveTMax", "30 WaveTMax");
        let e = PlatformFile::parse(&SourceFile::from_str(Path::new("p.dat"), &bad), &ctx(2)).unwrap_err();
        assert!(e.to_string().starts_with("p.dat:39: WaveTMax must not be less than TMax (60)"), "{e}");
    }

    #[test]
    fn reads_floating_sections() {
        let text = HEAD.replace("20.0 TwrDraft\n20.0 PtfmCM\n20.0 PtfmRef", "-10.0 TwrDraft\n5.0 PtfmCM\n0.0 PtfmRef")
            + "FltngPtfmLd PtfmLdMod\n\"spar\" WAMITFile\n8000 PtfmVol0\n200 PtfmNodes\n120 PtfmDraft\n9.4 PtfmDiam\n0.6 PtfmCD\n60 RdtnTMax\n0.025 RdtnDT\n- MOORING\n1 NumLines\n1 LineMod\nnames\nunits\n850 0 320 5.2 0 70 902 0.09 77.7 384e6 -1 0.001\n- WAVES\n1025 WtrDens\n320 WtrDpth\n0 WaveMod\n\n\n\n\n\n\n\n\n- CURRENT\n0 CurrMod\n\n\n\n\n\n\n\n- OUTPUT\n1 NWaveKin\n1 WaveKinNd\n";
        let f = PlatformFile::parse(&SourceFile::from_str(Path::new("p.dat"), &text), &ctx(3)).unwrap();
        assert_eq!(f.PtfmLdMod, 9999);
        let fl = f.floating.unwrap();
        assert_eq!(fl.lines.len(), 1);
        assert_eq!(fl.lines[0].anchor(), [850.0, 0.0, -320.0]);
        assert_eq!(fl.waves.WaveMod, 0);
        assert!(f.CompHydro);
    }
}
