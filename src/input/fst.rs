//! FAST v7 primary input file (`.fst`), read as FAST's `GetPrimary` reads it.
//!
//! Every variable of the file is a field named as FAST names it. Units are converted where
//! FAST converts them (in `Input()`): angles to radians, rpm to rad/s, efficiencies from percent
//! to fractions; each field's doc states the unit it holds. Lines FAST skips with `ReadCom`
//! (`PSpnElN`, `TiDynBrk`, `DynBrkFi`, the 3rd-blade lines of a 2-blader, the teeter lines of a
//! 3-blader) are skipped here too; where such a line carries a value it is kept as text or as an
//! `Option` for diagnostics only.
//!
//! The checks of `GetPrimary` that need only this file are applied by [`PrimaryFile::read`];
//! checks against other files (gage nodes against `BldNodes`, `PSpnElN`, platform and
//! linearization consistency) are in [`crate::input::deck`].
//!
//! CurveFAST extension: an optional line `True  TorsDOF - ...` right after `EdgeDOF` enables the
//! first torsional blade mode (absent means false).
//!
//! Revisions ([`DeckRevision`]), told from the layout: FAST v7.02 added one line, `OutFileFmt`
//! (an integer 1-3), between `SumPrint` and `TabDelim`, and dropped the 9999.999 s limit of
//! `TMax` unless text output is written. v7.01 read v7.00's layout unchanged (its new output
//! channels set it apart, see [`crate::input::deck`]). Every revision resolves file names
//! relative to the folder of the file that names them, the rule v7.01 introduced (v7.00 used
//! the working directory, which is the same folder when FAST is run there).
#![allow(non_snake_case)]

use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::input::grammar::{LineMap, SourceFile, Tracked};

mod sections;

pub use crate::consts::{D2R, RPM2RPS};
/// FAST's `MaxOutPts`: the most output channels a deck may list.
pub const MAX_OUT_PTS: usize = 200;

/// One name of the output list with the line it came from.
#[derive(Debug, Clone, PartialEq)]
pub struct OutChannel {
    /// The channel name as written (case and a leading `-`/`M` sign prefix kept).
    pub name: String,
    /// 1-based line of the primary file.
    pub line: usize,
}

/// The FAST v7 primary-file revision whose layout a deck follows.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, PartialOrd, Ord)]
pub enum DeckRevision {
    /// v7.00.x: no `OutFileFmt` line, only v7.00's output channels.
    #[default]
    V700,
    /// v7.01.x: v7.00's layout, with an output channel that v7.01 added.
    V701,
    /// v7.02.x: the `OutFileFmt` line after `SumPrint`.
    V702,
}

impl DeckRevision {
    /// How `check` names the revision.
    pub fn describe(self) -> &'static str {
        match self {
            DeckRevision::V700 => "FAST v7.00 layout (no OutFileFmt line; read alike by v7.01)",
            DeckRevision::V701 => "FAST v7.01 layout (no OutFileFmt line; output channels added in v7.01)",
            DeckRevision::V702 => "FAST v7.02 layout (OutFileFmt line after SumPrint)",
        }
    }
}

pub use crate::channels::is_v701_channel;

/// FAST v7.02's `OutFileFmt`: which tabular output files are written.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub enum OutFileFmt {
    /// 1: text `<RootName>.out` (also every deck without the line).
    #[default]
    Text,
    /// 2: binary `<RootName>.outb`.
    Binary,
    /// 3: both.
    Both,
}

impl OutFileFmt {
    /// Whether the text `.out` is written.
    pub fn text(self) -> bool {
        matches!(self, OutFileFmt::Text | OutFileFmt::Both)
    }
    /// Whether the binary `.outb` is written.
    pub fn binary(self) -> bool {
        matches!(self, OutFileFmt::Binary | OutFileFmt::Both)
    }
}

/// The FAST v7 primary input file.
/// `Default` is the empty file that [`PrimaryFile::parse`] fills section by section.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PrimaryFile {
    /// The file as read.
    pub path: PathBuf,
    /// Where each variable was read (1-based lines), for messages of later checks.
    pub lines: LineMap,
    /// The echo record (FAST's `.ech` layout), one entry per line of the echo file body.
    pub echo: Vec<String>,

    // ---------------- header ----------------
    /// Title of the deck (line 3), `FTitle`.
    pub FTitle: String,

    // ---------------- simulation control ----------------
    /// Echo input data to `<RootName>.ech` (flag).
    pub Echo: bool,
    /// ADAMS preprocessor mode {1: run FAST, 2: build an ADAMS model only, 3: both} (switch).
    pub ADAMSPrep: i32,
    /// Analysis mode {1: time-marching simulation, 2: periodic linearized model} (switch).
    pub AnalMode: i32,
    /// Number of blades, 2 or 3 (-).
    pub NumBl: usize,
    /// Total run time (s).
    pub TMax: f64,
    /// Integration time step (s).
    pub DT: f64,

    // ---------------- turbine control ----------------
    /// Yaw control mode {0: none, 1: user routine UserYawCont, 2: Simulink} (switch).
    pub YCMode: i32,
    /// Time to enable active yaw control (s).
    pub TYCOn: f64,
    /// Pitch control mode {0: none, 1: user routine PitchCntrl, 2: Simulink} (switch).
    pub PCMode: i32,
    /// Time to enable active pitch control (s).
    pub TPCOn: f64,
    /// Variable-speed control mode {0: none, 1: simple VS, 2: user routine UserVSCont, 3: Simulink} (switch).
    pub VSContrl: i32,
    /// Rated generator speed of the simple VS controller, HSS side (rad/s; the file gives rpm.
    /// FAST converts only when VSContrl = 1, the only case that uses it).
    pub VS_RtGnSp: f64,
    /// Rated generator torque / constant torque in region 3 of the simple VS controller, HSS side (N·m).
    pub VS_RtTq: f64,
    /// Region-2 torque constant of the simple VS controller, HSS side (N·m/(rad/s)²; the file
    /// gives N·m/rpm²).
    pub VS_Rgn2K: f64,
    /// Rated generator slip in region 2½ of the simple VS controller (%; FAST uses 0.01·VS_SlPc).
    pub VS_SlPc: f64,
    /// Generator model {1: simple induction, 2: Thevenin equivalent, 3: user routine UserGen} (switch).
    pub GenModel: i32,
    /// Start the generator by time (true, TimGenOn) or by generator speed (false, SpdGenOn) (flag).
    pub GenTiStr: bool,
    /// Stop the generator by time (true, TimGenOf) or when generator power = 0 (false) (flag).
    pub GenTiStp: bool,
    /// Generator speed at which the generator is switched on, HSS side (rad/s; file: rpm).
    pub SpdGenOn: f64,
    /// Time to switch the generator on (s).
    pub TimGenOn: f64,
    /// Time to switch the generator off (s).
    pub TimGenOf: f64,
    /// HSS brake model {1: simple, 2: user routine UserHSSBr} (switch).
    pub HSSBrMode: i32,
    /// Time to start deploying the HSS brake (s).
    pub THSSBrDp: f64,
    /// `TiDynBrk` line: skipped by FAST v7 ("currently ignored"); the value if it parses (s).
    pub TiDynBrk: Option<f64>,
    /// Time to start deploying each blade's tip brake, one per blade (s).
    pub TTpBrDp: Vec<f64>,
    /// Rotor speed at which each tip brake deploys, one per blade (rad/s; file: rpm).
    pub TBDepISp: Vec<f64>,
    /// Time to start the override yaw maneuver (s).
    pub TYawManS: f64,
    /// Time at which the override yaw maneuver reaches its final yaw (s).
    pub TYawManE: f64,
    /// Final nacelle yaw of the yaw maneuver (rad; file: degrees).
    pub NacYawF: f64,
    /// Time to start each blade's override pitch maneuver (s).
    pub TPitManS: Vec<f64>,
    /// Time at which each blade's pitch maneuver reaches its final pitch (s).
    pub TPitManE: Vec<f64>,
    /// Initial pitch of each blade (rad; file: degrees).
    pub BlPitch: Vec<f64>,
    /// Final pitch of each blade's pitch maneuver (rad; file: degrees).
    pub BlPitchF: Vec<f64>,

    /// Controller-library extension: the Bladed-style library (optional `DLL_FileName` line
    /// after `BlPitchF`), as the deck spells it; `None` when the line is absent.
    pub DLL_FileName: Option<String>,
    /// Its input file (optional `DLL_InFile` line right after `DLL_FileName`).
    pub DLL_InFile: Option<String>,
    // ---------------- environmental conditions ----------------
    /// Gravitational acceleration (m/s²).
    pub Gravity: f64,

    // ---------------- feature flags ----------------
    /// First flapwise blade mode DOF (flag).
    pub FlapDOF1: bool,
    /// Second flapwise blade mode DOF (flag).
    pub FlapDOF2: bool,
    /// First edgewise blade mode DOF (flag).
    pub EdgeDOF: bool,
    /// CurveFAST: first torsional blade mode DOF (flag); false when the optional line is absent.
    pub TorsDOF: bool,
    /// Rotor-teeter DOF (flag; 2-blader only, false for 3 blades as in FAST).
    pub TeetDOF: bool,
    /// Drivetrain rotational-flexibility DOF (flag).
    pub DrTrDOF: bool,
    /// Generator DOF (flag).
    pub GenDOF: bool,
    /// Nacelle-yaw DOF (flag).
    pub YawDOF: bool,
    /// First fore-aft tower bending-mode DOF (flag).
    pub TwFADOF1: bool,
    /// Second fore-aft tower bending-mode DOF (flag).
    pub TwFADOF2: bool,
    /// First side-to-side tower bending-mode DOF (flag).
    pub TwSSDOF1: bool,
    /// Second side-to-side tower bending-mode DOF (flag).
    pub TwSSDOF2: bool,
    /// Compute aerodynamic forces (flag).
    pub CompAero: bool,
    /// Compute aerodynamic noise (flag).
    pub CompNoise: bool,

    // ---------------- initial conditions ----------------
    /// Initial out-of-plane blade-tip displacement (m).
    pub OoPDefl: f64,
    /// Initial in-plane blade-tip displacement (m).
    pub IPDefl: f64,
    /// Initial or fixed teeter angle (rad; file: degrees; 0 for 3 blades).
    pub TeetDefl: f64,
    /// Initial azimuth of blade 1 (degrees, as FAST keeps it).
    pub Azimuth: f64,
    /// Initial or fixed rotor speed (rad/s; file: rpm).
    pub RotSpeed: f64,
    /// Initial or fixed nacelle-yaw angle (rad; file: degrees).
    pub NacYaw: f64,
    /// Initial fore-aft tower-top displacement (m).
    pub TTDspFA: f64,
    /// Initial side-to-side tower-top displacement (m).
    pub TTDspSS: f64,

    // ---------------- turbine configuration ----------------
    /// Distance from the rotor apex to the blade tip (m).
    pub TipRad: f64,
    /// Distance from the rotor apex to the blade root (m).
    pub HubRad: f64,
    /// `PSpnElN` line: skipped by FAST v7 ("currently ignored", FAST keeps 1); the value if it
    /// parses as an integer, for the range check against BldNodes (-).
    pub PSpnElN: Option<i64>,
    /// Undersling length, teeter pin to rotor apex (m; 0 for 3 blades).
    pub UndSling: f64,
    /// Distance from the rotor apex to the hub mass, positive downwind (m).
    pub HubCM: f64,
    /// Distance from the yaw axis to the rotor apex (3 blades) or teeter pin (2 blades) (m).
    pub OverHang: f64,
    /// Downwind distance from the tower top to the nacelle CM (m).
    pub NacCMxn: f64,
    /// Lateral distance from the tower top to the nacelle CM (m).
    pub NacCMyn: f64,
    /// Vertical distance from the tower top to the nacelle CM (m).
    pub NacCMzn: f64,
    /// Height of the tower above ground (onshore) or MSL (offshore) (m).
    pub TowerHt: f64,
    /// Vertical distance from the tower top to the rotor shaft (m).
    pub Twr2Shft: f64,
    /// Tower rigid base height (m).
    pub TwrRBHt: f64,
    /// Rotor shaft tilt (rad; file: degrees).
    pub ShftTilt: f64,
    /// Delta-3 angle of a teetering rotor (rad; file: degrees; 0 for 3 blades).
    pub Delta3: f64,
    /// Cone angle of each blade (rad; file: degrees).
    pub PreCone: Vec<f64>,
    /// Azimuth value used for I/O when blade 1 points up (degrees, as FAST keeps it).
    pub AzimB1Up: f64,

    // ---------------- mass and inertia ----------------
    /// Yaw bearing mass (kg).
    pub YawBrMass: f64,
    /// Nacelle mass (kg).
    pub NacMass: f64,
    /// Hub mass (kg).
    pub HubMass: f64,
    /// Tip-brake mass of each blade (kg).
    pub TipMass: Vec<f64>,
    /// Nacelle inertia about the yaw axis (kg·m²).
    pub NacYIner: f64,
    /// Generator inertia about the HSS (kg·m²).
    pub GenIner: f64,
    /// Hub inertia about the rotor axis (3 blades) or teeter axis (2 blades) (kg·m²).
    pub HubIner: f64,

    // ---------------- drivetrain ----------------
    /// Gearbox efficiency (fraction; file: %).
    pub GBoxEff: f64,
    /// Generator efficiency (fraction; file: %).
    pub GenEff: f64,
    /// Gearbox ratio (-).
    pub GBRatio: f64,
    /// Gearbox reversal: rotor and generator turn in opposite directions (flag).
    pub GBRevers: bool,
    /// Fully deployed HSS brake torque (N·m).
    pub HSSBrTqF: f64,
    /// Time for the HSS brake to reach full deployment (s).
    pub HSSBrDT: f64,
    /// `DynBrkFi` line: skipped by FAST v7 ("currently ignored"); its first item as text.
    pub DynBrkFi: String,
    /// Drivetrain torsional spring (N·m/rad).
    pub DTTorSpr: f64,
    /// Drivetrain torsional damper (N·m/(rad/s)).
    pub DTTorDmp: f64,

    // ---------------- simple induction generator ----------------
    /// Rated generator slip (%; FAST uses 0.01·SIG_SlPc).
    pub SIG_SlPc: f64,
    /// Synchronous (zero-torque) generator speed (rad/s; file: rpm).
    pub SIG_SySp: f64,
    /// Rated torque (N·m).
    pub SIG_RtTq: f64,
    /// Pull-out ratio, Tpullout/Trated (-).
    pub SIG_PORt: f64,

    // ---------------- Thevenin-equivalent induction generator ----------------
    /// Line frequency (Hz).
    pub TEC_Freq: f64,
    /// Number of poles (-).
    pub TEC_NPol: i32,
    /// Stator resistance (ohm).
    pub TEC_SRes: f64,
    /// Rotor resistance (ohm).
    pub TEC_RRes: f64,
    /// Line-to-line RMS voltage (V).
    pub TEC_VLL: f64,
    /// Stator leakage reactance (ohm).
    pub TEC_SLR: f64,
    /// Rotor leakage reactance (ohm).
    pub TEC_RLR: f64,
    /// Magnetizing reactance (ohm).
    pub TEC_MR: f64,

    // ---------------- platform ----------------
    /// Platform model {0: none, 1: onshore, 2: fixed-bottom offshore, 3: floating offshore} (switch).
    pub PtfmModel: i32,
    /// Platform file as written (read when PtfmModel != 0).
    pub PtfmFile: String,

    // ---------------- tower ----------------
    /// Number of tower analysis nodes (-).
    pub TwrNodes: usize,
    /// Tower file as written.
    pub TwrFile: String,

    // ---------------- nacelle yaw ----------------
    /// Nacelle-yaw spring constant (N·m/rad).
    pub YawSpr: f64,
    /// Nacelle-yaw damping constant (N·m/(rad/s)).
    pub YawDamp: f64,
    /// Neutral yaw position, where the yaw spring force is zero (rad; file: degrees).
    pub YawNeut: f64,

    // ---------------- furling ----------------
    /// Read the furling file: the turbine furls (flag).
    pub Furling: bool,
    /// Furling file as written (read when Furling).
    pub FurlFile: String,

    // ---------------- rotor teeter (2 blades; FAST's defaults, 0, for 3 blades) ----------------
    /// Teeter spring/damper model {0: none, 1: standard, 2: user routine UserTeet} (switch).
    pub TeetMod: i32,
    /// Teeter damper position (rad; file: degrees). Read but not used by FAST v7.
    pub TeetDmpP: f64,
    /// Teeter damping constant (N·m/(rad/s)).
    pub TeetDmp: f64,
    /// Teeter rate-independent Coulomb-damping moment (N·m).
    pub TeetCDmp: f64,
    /// Teeter soft-stop position (rad; file: degrees).
    pub TeetSStP: f64,
    /// Teeter hard-stop position (rad; file: degrees).
    pub TeetHStP: f64,
    /// Teeter soft-stop linear spring constant (N·m/rad).
    pub TeetSSSp: f64,
    /// Teeter hard-stop linear spring constant (N·m/rad).
    pub TeetHSSp: f64,

    // ---------------- tip brakes ----------------
    /// Tip-brake drag constant in normal operation, Cd·Area (m²).
    pub TBDrConN: f64,
    /// Tip-brake drag constant fully deployed, Cd·Area (m²).
    pub TBDrConD: f64,
    /// Time for a tip brake to reach full deployment once released (s).
    pub TpBrDT: f64,

    // ---------------- blades, AeroDyn, noise, ADAMS, linearization ----------------
    /// Blade file of each blade, as written.
    pub BldFile: Vec<String>,
    /// AeroDyn input file, as written.
    pub ADFile: String,
    /// Noise input file, as written (read when CompNoise).
    pub NoiseFile: String,
    /// ADAMS file, as written (FAST reads it only for ADAMSPrep 2/3; this program never does).
    pub ADAMSFile: String,
    /// Linearization file, as written (read when AnalMode = 2).
    pub LinFile: String,

    // ---------------- output ----------------
    /// Print summary data to `<RootName>.fsm` (flag).
    pub SumPrint: bool,
    /// Tabular output format (v7.02's line; `Text` where the deck has none).
    pub OutFileFmt: OutFileFmt,
    /// Tab-delimited tabular output (flag).
    pub TabDelim: bool,
    /// Fortran format of the tabular output except time (text, e.g. `ES10.3E2`).
    pub OutFmt: String,
    /// Time to begin tabular output (s).
    pub TStart: f64,
    /// Decimation factor of the tabular output (-).
    pub DecFact: usize,
    /// Time between screen status messages (s).
    pub SttsTime: f64,
    /// Downwind distance from the tower top to the nacelle IMU (m).
    pub NcIMUxn: f64,
    /// Lateral distance from the tower top to the nacelle IMU (m).
    pub NcIMUyn: f64,
    /// Vertical distance from the tower top to the nacelle IMU (m).
    pub NcIMUzn: f64,
    /// Distance from the rotor apex (3 blades) or teeter pin (2 blades) to the shaft strain gages (m).
    pub ShftGagL: f64,
    /// Number of tower strain-gage output stations, 0..9 (-).
    pub NTwGages: usize,
    /// Tower nodes with strain gages, 1-based (-).
    pub TwrGagNd: Vec<i64>,
    /// Number of blade strain-gage output stations, 0..9 (-).
    pub NBlGages: usize,
    /// Blade nodes with strain gages, 1-based (-).
    pub BldGagNd: Vec<i64>,
    /// The output channels requested, in order, with their lines.
    pub OutList: Vec<OutChannel>,
    /// The revision told from the layout: `V702` with the OutFileFmt line, else `V700`
    /// (the deck reader raises it to `V701` when the OutList names a v7.01 channel).
    pub revision: DeckRevision,
}

impl PrimaryFile {
    /// Reads and checks a primary file (`GetPrimary`), converting units as `Input()` does.
    pub fn read(path: &Path) -> Result<Self, InputError> {
        let src = SourceFile::read(path)?;
        Self::parse(&src)
    }

    /// Reads a primary file already in memory.
    pub fn parse(src: &SourceFile) -> Result<Self, InputError> {
        if src.lines.is_empty() {
            return Err(InputError::invalid(&src.path, None, "FTitle", "expected, found an empty file"));
        }
        let mut t = Tracked::new(src);
        let mut f = PrimaryFile { path: src.path.clone(), ..PrimaryFile::default() };
        let t = &mut t;
        sections::simulation_control(t, &mut f)?;
        sections::turbine_control(t, &mut f)?;
        sections::environmental_conditions(t, &mut f)?;
        sections::feature_flags(t, &mut f)?;
        sections::initial_conditions(t, &mut f)?;
        sections::turbine_configuration(t, &mut f)?;
        sections::mass_and_inertia(t, &mut f)?;
        sections::drivetrain(t, &mut f)?;
        sections::induction_generators(t, &mut f)?;
        sections::platform_tower_yaw(t, &mut f)?;
        sections::furling_teeter_tip_brakes(t, &mut f)?;
        sections::component_files(t, &mut f)?;
        sections::output(src, t, &mut f)?;
        f.echo = std::mem::take(&mut t.echo);
        f.lines = std::mem::take(&mut t.lines);
        Ok(f)
    }

    /// The line a variable was read from (`Name` or `Name(i)`), if it was.
    pub fn line_of(&self, name: &str) -> Option<usize> {
        self.lines.find(name)
    }

    /// An error about `name` of this file, at the line it was read from.
    pub fn error(&self, name: &str, message: impl Into<String>) -> InputError {
        InputError::invalid(&self.path, self.line_of(name), name, message)
    }

    /// FAST's hub height `FASTHH = TowerHt + Twr2Shft + OverHang·sin(ShftTilt)` (m).
    pub fn hub_height(&self) -> f64 {
        self.TowerHt + self.Twr2Shft + self.OverHang * self.ShftTilt.sin()
    }

    /// The header of FAST's echo file for this deck (the lines before the first echoed value).
    pub fn echo_header(&self) -> Vec<String> {
        vec![
            String::new(),
            format!(
                "This file of echoed input was generated by {} {} on {}.",
                crate::PROGRAM_NAME,
                crate::PROGRAM_VERSION,
                chrono::Local::now().format("%d-%b-%Y at %H:%M:%S")
            ),
            String::new(),
            format!("Turbine input data from file \"{}\":", self.path.display()),
            String::new(),
            format!("  {}", self.FTitle),
            String::new(),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn certtest(n: u32) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("legacy_inputs/fast-v7.00.01a-certtest/Test{n:02}.fst"))
    }

    #[test]
    fn reads_test01_values_and_units() {
        let p = PrimaryFile::read(&certtest(1)).unwrap();
        assert_eq!(p.FTitle, "FAST certification Test #01: AWT-27CR2 with many DOFs with fixed yaw error and steady wind.");
        assert_eq!(p.NumBl, 2);
        assert_eq!(p.ADAMSPrep, 3);
        assert_eq!(p.DT, 0.004);
        assert!((p.RotSpeed - 53.333 * RPM2RPS).abs() < 1e-12);
        assert!((p.NacYaw + 15.0 * D2R).abs() < 1e-12);
        assert!((p.PreCone[1] - 7.0 * D2R).abs() < 1e-12);
        assert_eq!(p.GBoxEff, 1.0);
        assert!(p.TeetDOF);
        assert!(!p.TorsDOF);
        assert_eq!(p.TwrNodes, 21);
        assert_eq!(p.BldFile, vec!["AWT_Blades.dat", "AWT_Blades.dat"]);
        assert_eq!(p.BldGagNd, vec![3, 5, 7]);
        assert_eq!(p.TwrGagNd, Vec::<i64>::new());
        assert_eq!(p.OutList.len(), 23);
        assert_eq!(p.OutList[0].name, "LSSGagPxa");
        assert_eq!(p.OutList[0].line, 184);
        assert_eq!(p.line_of("DT"), Some(11));
        assert_eq!(p.line_of("TTpBrDp(2)"), Some(32));
        assert_eq!(p.line_of("BldGagNd"), Some(182));
        assert_eq!(p.PSpnElN, Some(1));
        assert!((p.TeetHStP - std::f64::consts::PI).abs() < 1e-12);
    }

    #[test]
    fn three_blader_skips_teeter_lines() {
        let p = PrimaryFile::read(&certtest(13)).unwrap();
        assert_eq!(p.NumBl, 3);
        assert_eq!(p.TeetMod, 0);
        assert_eq!(p.UndSling, 0.0);
        assert!(!p.TeetDOF);
        assert_eq!(p.BldFile.len(), 3);
    }

    #[test]
    fn tors_dof_optional_line() {
        let text = std::fs::read_to_string(certtest(13)).unwrap();
        let with = text.replacen(
            "EdgeDOF     - First edgewise blade mode DOF (flag)\r\n",
            "EdgeDOF     - First edgewise blade mode DOF (flag)\r\nTrue        TorsDOF     - First torsional blade mode DOF (flag)\r\n",
            1,
        );
        assert_ne!(with, text);
        let src = SourceFile::from_str(&certtest(13), &with);
        let p = PrimaryFile::parse(&src).unwrap();
        assert!(p.TorsDOF);
        assert_eq!(p.OutList.len(), PrimaryFile::read(&certtest(13)).unwrap().OutList.len());
    }

    /// Test01 in v7.02's layout: the OutFileFmt line inserted after SumPrint.
    fn v702_text(fmt: &str) -> String {
        let text = std::fs::read_to_string(certtest(1)).unwrap();
        let i = text.find("SumPrint").unwrap();
        let eol = i + text[i..].find('\n').unwrap() + 1;
        format!("{}{fmt}           OutFileFmt  - Format for tabular output (switch)\r\n{}", &text[..eol], &text[eol..])
    }

    #[test]
    fn outfilefmt_line_tells_v702() {
        let old = PrimaryFile::read(&certtest(1)).unwrap();
        assert_eq!(old.revision, DeckRevision::V700);
        assert_eq!(old.OutFileFmt, OutFileFmt::Text);
        for (v, fmt) in [("1", OutFileFmt::Text), ("2", OutFileFmt::Binary), ("3", OutFileFmt::Both)] {
            let p = PrimaryFile::parse(&SourceFile::from_str(&certtest(1), &v702_text(v))).unwrap();
            assert_eq!(p.revision, DeckRevision::V702);
            assert_eq!(p.OutFileFmt, fmt);
            assert_eq!(p.TabDelim, old.TabDelim);
            assert_eq!(p.OutFmt, old.OutFmt);
            assert_eq!(p.OutList.iter().map(|c| &c.name).collect::<Vec<_>>(), old.OutList.iter().map(|c| &c.name).collect::<Vec<_>>());
            assert_eq!(p.line_of("OutFileFmt"), Some(old.line_of("SumPrint").unwrap() + 1));
            assert_eq!(p.line_of("TabDelim"), Some(old.line_of("TabDelim").unwrap() + 1));
        }
        let e = PrimaryFile::parse(&SourceFile::from_str(&certtest(1), &v702_text("4"))).unwrap_err().to_string();
        assert!(e.contains("Test01.fst:") && e.contains("OutFileFmt must be 1, 2, or 3, found 4"), "{e}");
    }

    #[test]
    fn tmax_limit_follows_the_revision() {
        let big = |t: String| t.replacen("  20.0      TMax", "20000.0   TMax", 1);
        let t = v702_text("2");
        assert!(big(t.clone()) != t, "TMax line not found");
        // Binary output only: v7.02 has no 9999.999 s limit.
        assert_eq!(PrimaryFile::parse(&SourceFile::from_str(&certtest(1), &big(v702_text("2")))).unwrap().TMax, 20000.0);
        let e = PrimaryFile::parse(&SourceFile::from_str(&certtest(1), &big(v702_text("3")))).unwrap_err().to_string();
        assert!(e.contains("TMax must not exceed 9999.999 seconds with text tabular output"), "{e}");
        let old = std::fs::read_to_string(certtest(1)).unwrap();
        let e = PrimaryFile::parse(&SourceFile::from_str(&certtest(1), &big(old))).unwrap_err().to_string();
        assert!(e.contains("TMax must be between 0.0 and 9999.999"), "{e}");
    }

    #[test]
    fn v701_channel_names() {
        for n in ["Spn1FLxb1", "spn9rdzb3", "-Spn4TDyb2", "TwHt1FLxt", "TwHt9TPzi", "TwHt3RPyi", "Q_B1E1", "QD_GeAz", "QD2_Y", "Q_TSS2", "mQD_DrTr"] {
            assert!(is_v701_channel(n), "{n}");
        }
        for n in ["Spn1MLxb1", "TwHt1MLxt", "TwHt1TPxt", "Spn0FLxb1", "Spn1FLxb4", "Q_BT1", "QD_BT1", "Q2_Yaw", "RootMzc1", "TwHt1FLxi"] {
            assert!(!is_v701_channel(n), "{n}");
        }
    }

    #[test]
    fn echo_record_has_fast_layout() {
        let p = PrimaryFile::read(&certtest(1)).unwrap();
        let dt = p.echo.iter().find(|l| l.contains("  DT  ")).unwrap();
        assert!(dt.starts_with("   4.0000E-03  DT"), "{dt}");
        assert_eq!(&dt[29..32], " - ");
    }

    #[test]
    fn es11_4() {
        assert_eq!(fortran_es(20.0), " 2.0000E+01");
        assert_eq!(fortran_es(-0.004), "-4.0000E-03");
        assert_eq!(fortran_es(0.0), " 0.0000E+00");
    }

    fn fortran_es(v: f64) -> String {
        crate::input::grammar::fortran_es11_4(v)
    }
}
