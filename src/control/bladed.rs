//! A Bladed-style controller library (`DISCON`), called as FAST v7.02's BladedDLLInterface.f90
//! calls it: one master controller serving the four user-routine slots PitchCntrl (PCMode = 1),
//! UserVSCont (VSContrl = 2), UserHSSBr (HSSBrMode = 2) and UserYawCont (YCMode = 1).
//!
//! # FAST v7.02's rules, kept here
//! * The measurements are the output channels of the last CalcOuts (`AllOuts`): during the step
//!   from `t_n` they are those of `t_n`, computed after the previous step. [`BladedInterface::measure`]
//!   takes them after every step; the time loop computes the outputs at every step for this.
//! * The library is called at most once per step: by the first of the four routines whose
//!   `AllOuts(Time)·(1 + ε) − LastTime ≥ DTCntrl` (single precision); every other evaluation of the
//!   step returns the demands held from that call. At t = 0 (no CalcOuts yet, `AllOuts(Time) = 0`)
//!   nothing is called and the held demands are FAST's initial ones: pitch 0, torque 0, brake off,
//!   contactor on, yaw rate 0.
//! * Record 1 is 0 on the first call and 1 afterwards (never −1: FAST has no final call); the
//!   swap array is zeroed before each call and filled as [`BladedInterface::fill_swap`] lists.
//! * Demands read back: contactor (35) and brake (36), which must be 0 or 1; pitch, collective
//!   (45) or individual (42-44) per [`BladedParams::Ptch_Cntrl`]; torque (47, times the contactor);
//!   yaw rate (48). A stop request (record 1 = −1) or aviFAIL < 0 stops the run with the
//!   controller's message; aviFAIL > 0 logs the message as a warning; a pitch or torque override
//!   (55, 56) or logging outputs (65) are refused as FAST refuses them.
//! * Stricter than FAST, never silently different: a controller that rewrites record 10 (pitch
//!   actuator type) or 29 (yaw control type), i.e. asks for the rate or torque actuators FAST
//!   lacks, and non-finite demands are refused (FAST ignores the former and runs on with the
//!   latter).
//!
//! # Strings and calling conventions
//! `DISCON(float *avrSWAP, int *aviFAIL, char *accINFILE, char *avcOUTNAME, char *avcMSG)` (C
//! binding, exported as `DISCON`, e.g. ROSCO) is preferred; otherwise gfortran's `discon_`
//! (by reference) is called with the hidden lengths of the three strings appended as `size_t`
//! (ignored by a DISCON that declares them as byte arrays, as FAST v7-era ones do). Strings are
//! NUL-terminated. Record 50/51 count the characters as FAST v7 counts them (LEN_TRIM) for
//! `discon_`; for the C binding they include the terminating NUL, as OpenFAST counts them and as
//! ROSCO, which drops the last counted character, expects.
//!
//! # One instance per run
//! A controller keeps its memory in the library's own static data; runs of the same library in
//! one process (ensembles, parallel tests) would share it. Each [`BladedInterface`] therefore loads
//! a private copy of the library file (the original is loaded first, so that the copy finds the
//! original's dependencies, e.g. `$ORIGIN`-relative ones).
#![allow(non_snake_case)]

use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::rc::Rc;

use crate::error::SimError;
use crate::output::calcouts::AllOuts;
use crate::output::channels::Channel;
use crate::Result;

use super::user::{GenInput, UserCtx, UserHSSBr, UserPitchCont, UserVSCont, UserYawCont};

/// Entries of the swap array handed to the library. FAST v7 used 84 (records 1-84 with no
/// torque-speed table); controllers written for later hosts (ROSCO) touch records beyond, so
/// the array is longer and the extra records are zero, as FAST's would read if it had them.
pub const SWAP_LEN: usize = 4096;
/// Record 49: characters allowed in the returned message.
pub const MSG_LEN: usize = 256;

/// The model-specific constants of FAST v7's `MODULE BladedDLLParameters` (compiled into FAST;
/// these defaults are the distributed ones). SI units.
#[derive(Debug, Clone, PartialEq)]
pub struct BladedParams {
    /// Communication interval (s); the library is called when the output time has moved on by
    /// at least this much.
    pub DTCntrl: f64,
    /// Pitch control: 0 collective (record 45), 1 individual (records 42-44).
    pub Ptch_Cntrl: i32,
    pub Gain_OM: f64,
    pub GenPwr_Dem: f64,
    pub GenSpd_Dem: f64,
    pub GenSpd_MaxOM: f64,
    pub GenSpd_MinOM: f64,
    pub GenTrq_Dem: f64,
    pub Ptch_Max: f64,
    pub Ptch_Min: f64,
    pub Ptch_SetPnt: f64,
    pub PtchRate_Max: f64,
    pub PtchRate_Min: f64,
    pub NacYaw_North: f64,
    /// Below-rated torque-speed table (generator speed rad/s, torque N·m), records 85 on.
    pub TLU: Vec<(f64, f64)>,
}

impl Default for BladedParams {
    fn default() -> Self {
        BladedParams {
            DTCntrl: 0.0001,
            Ptch_Cntrl: 0,
            Gain_OM: 0.0,
            GenPwr_Dem: 0.0,
            GenSpd_Dem: 0.0,
            GenSpd_MaxOM: 0.0,
            GenSpd_MinOM: 0.0,
            GenTrq_Dem: 0.0,
            Ptch_Max: 0.0,
            Ptch_Min: 0.0,
            Ptch_SetPnt: 0.0,
            PtchRate_Max: 0.0,
            PtchRate_Min: 0.0,
            NacYaw_North: 0.0,
            TLU: Vec::new(),
        }
    }
}

/// Which library a run uses, and where the choice came from (for messages).
#[derive(Debug, Clone, PartialEq)]
pub struct ControllerSpec {
    pub library: PathBuf,
    /// Handed to the controller as `accINFILE` (empty when none is given).
    pub in_file: String,
    /// Where the choice came from, for messages.
    pub origin: SpecOrigin,
}

/// The command line, or the deck's lines.
#[derive(Debug, Clone, PartialEq)]
pub enum SpecOrigin {
    CommandLine,
    Deck { file: PathBuf, lib_line: usize, in_line: usize },
}

impl ControllerSpec {
    /// An error about the library (`in_file` false) or its input file, naming the deck line or
    /// the command-line option it came from.
    pub fn error(&self, in_file: bool, message: impl Into<String>) -> crate::Error {
        use crate::error::InputError;
        let e = match &self.origin {
            SpecOrigin::CommandLine => InputError::invalid(Path::new("--controller"), None, if in_file { "INFILE" } else { "LIB" }, message),
            SpecOrigin::Deck { file, lib_line, in_line } => {
                let (line, var) = if in_file { (*in_line, "DLL_InFile") } else { (*lib_line, "DLL_FileName") };
                InputError::invalid(file, Some(line).filter(|&l| l > 0), var, message)
            }
        };
        e.into()
    }
}

impl ControllerSpec {
    /// From the command line's `LIB[:INFILE]` (split at the last `:` whose right-hand side is
    /// not empty; relative paths are relative to the working directory).
    pub fn from_arg(arg: &str) -> Self {
        let (lib, inf) = match arg.rsplit_once(':') {
            Some((l, i)) if !l.is_empty() && !i.is_empty() => (l, i),
            _ => (arg, ""),
        };
        ControllerSpec { library: PathBuf::from(lib), in_file: inf.to_string(), origin: SpecOrigin::CommandLine }
    }

    /// From the deck's optional `DLL_FileName` / `DLL_InFile` lines, relative to the deck's
    /// folder (Windows separators accepted).
    pub fn from_primary(pf: &crate::input::fst::PrimaryFile) -> Option<Self> {
        let lib = pf.DLL_FileName.as_ref()?;
        let dir = pf.path.parent().unwrap_or(Path::new(""));
        let rel = |s: &str| -> String {
            let p = s.replace('\\', "/");
            if p.is_empty() || Path::new(&p).is_absolute() {
                p
            } else {
                dir.join(p).to_string_lossy().into_owned()
            }
        };
        Some(ControllerSpec {
            library: PathBuf::from(rel(lib)),
            in_file: pf.DLL_InFile.as_deref().map(rel).unwrap_or_default(),
            origin: SpecOrigin::Deck {
                file: pf.path.clone(),
                lib_line: pf.line_of("DLL_FileName").unwrap_or(0),
                in_line: pf.line_of("DLL_InFile").unwrap_or(0),
            },
        })
    }
}

/// The loaded library and its entry point. The only unsafe code of the interface is here.
mod ffi {
    use std::ffi::c_char;
    use std::path::{Path, PathBuf};

    /// `DISCON` with C binding.
    type CDiscon = unsafe extern "C" fn(*mut f32, *mut i32, *const c_char, *const c_char, *mut c_char);
    /// gfortran's `discon_`: the same by-reference arguments plus the hidden lengths of the
    /// three character arguments.
    type FDiscon = unsafe extern "C" fn(*mut f32, *mut i32, *const c_char, *const c_char, *mut c_char, usize, usize, usize);

    #[derive(Debug, Clone, Copy, PartialEq, Eq)]
    pub enum Convention {
        C,
        Gfortran,
    }

    enum Entry {
        C(CDiscon),
        F(FDiscon),
    }

    pub struct Library {
        entry: Entry,
        // Drop order: the private copy's handle, then its file, then the original.
        _copy: libloading::Library,
        _copy_file: tempfile::TempPath,
        _original: libloading::Library,
        pub path: PathBuf,
    }

    impl std::fmt::Debug for Library {
        fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
            write!(f, "Library({}, {:?})", self.path.display(), self.convention())
        }
    }

    impl Library {
        /// Loads `path` and a private copy of it and finds `DISCON` or `discon_` in the copy.
        pub fn load(path: &Path) -> Result<Self, String> {
            let bytes = std::fs::read(path).map_err(|e| format!("names the controller library {}, which cannot be read: {e}", path.display()))?;
            // SAFETY: loading runs the library's initialisers; a controller library is code the
            // user chose to run, as FAST's LoadLibrary did.
            let original = unsafe { libloading::Library::new(path) }
                .map_err(|e| format!("names the controller library {}, which could not be loaded: {e}", path.display()))?;
            let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("so");
            let mut tmp = tempfile::Builder::new()
                .prefix("curvefast-controller-")
                .suffix(&format!(".{ext}"))
                .tempfile()
                .map_err(|e| format!("names the controller library {}, of which no private copy could be made: {e}", path.display()))?;
            std::io::Write::write_all(&mut tmp, &bytes).map_err(|e| format!("names the controller library {}, of which no private copy could be made: {e}", path.display()))?;
            let copy_file = tmp.into_temp_path();
            // SAFETY: as above, for the same code.
            let copy = unsafe { libloading::Library::new(copy_file.as_os_str()) }
                .map_err(|e| format!("names the controller library {}, whose private copy could not be loaded: {e}", path.display()))?;
            // SAFETY: the symbol types are the Bladed interface's signatures (module doc); the
            // function pointers are used only while `copy` is loaded (same struct).
            let entry = unsafe {
                if let Ok(s) = copy.get::<CDiscon>(b"DISCON\0") {
                    Entry::C(*s)
                } else if let Ok(s) = copy.get::<FDiscon>(b"discon_\0") {
                    Entry::F(*s)
                } else {
                    return Err(format!("names the controller library {}, which exports neither DISCON nor discon_", path.display()));
                }
            };
            Ok(Library { entry, _copy: copy, _copy_file: copy_file, _original: original, path: path.to_path_buf() })
        }

        pub fn convention(&self) -> Convention {
            match self.entry {
                Entry::C(_) => Convention::C,
                Entry::F(_) => Convention::Gfortran,
            }
        }

        /// One call. `in_file` and `out_name` must end with NUL; `msg` receives the message.
        /// Returns aviFAIL (initialised to 0 as FAST does).
        pub fn call(&self, swap: &mut [f32; super::SWAP_LEN], in_file: &[u8], out_name: &[u8], msg: &mut [u8; super::MSG_LEN + 1]) -> i32 {
            assert!(in_file.last() == Some(&0) && out_name.last() == Some(&0), "strings handed to DISCON must be NUL-terminated");
            let mut fail: i32 = 0;
            // SAFETY: every pointer is valid for the call: the swap array has SWAP_LEN entries
            // (the controller is told nothing larger), the strings are NUL-terminated and as long
            // as records 50/51 say, the message buffer holds record 49's 256 characters plus a NUL.
            unsafe {
                match self.entry {
                    Entry::C(f) => f(swap.as_mut_ptr(), &mut fail, in_file.as_ptr().cast(), out_name.as_ptr().cast(), msg.as_mut_ptr().cast()),
                    Entry::F(f) => f(
                        swap.as_mut_ptr(),
                        &mut fail,
                        in_file.as_ptr().cast(),
                        out_name.as_ptr().cast(),
                        msg.as_mut_ptr().cast(),
                        in_file.len() - 1,
                        out_name.len() - 1,
                        super::MSG_LEN,
                    ),
                }
            }
            fail
        }
    }
}

pub use ffi::Convention;

/// The measurements FAST copies from AllOuts into the swap array (SI units, as the records).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
struct Measured {
    time: f64,
    /// Record number (1-based) and value; records 2 and 3 (time, interval) are set at the call.
    rec: [(usize, f64); 29],
}

/// The demands held between calls (FAST's SAVEd variables of BladedDLLInterface).
#[derive(Debug, Clone, PartialEq)]
pub struct Demands {
    pub BlPitchCom: Vec<f64>,
    pub GenTrq: f64,
    pub YawRateCom: f64,
    /// Shaft brake status, 0 off or 1 on (full).
    pub BrkState: i32,
    /// Generator contactor, 0 off or 1 main generator.
    pub GenState: i32,
}

/// FAST v7.02's BladedDLLInterface for one run: the library, the swap array and the held
/// demands.
#[derive(Debug)]
pub struct BladedInterface {
    lib: ffi::Library,
    p: BladedParams,
    NumBl: usize,
    DT: f64,
    in_file: Vec<u8>,
    out_name: Vec<u8>,
    swap: Box<[f32; SWAP_LEN]>,
    msg: Box<[u8; MSG_LEN + 1]>,
    meas: Option<Measured>,
    first_pass: bool,
    last_time: f32,
    held: Demands,
    /// UserYawCont's own SAVEs: it integrates the yaw-rate demand.
    yaw_last: Option<(f64, f64)>,
    /// Calls made so far.
    pub calls: u64,
}

/// What the adapters share: the interface behind one handle (one run, one thread).
pub type SharedBladed = Rc<RefCell<BladedInterface>>;

impl BladedInterface {
    /// Loads the library of `spec` for a run with `NumBl` blades, time step DT and root name
    /// `out_name` (FAST's DirRoot, handed as avcOUTNAME).
    pub fn load(spec: &ControllerSpec, p: BladedParams, NumBl: usize, DT: f64, out_name: &Path) -> Result<Self> {
        if !(p.Ptch_Cntrl == 0 || p.Ptch_Cntrl == 1) {
            return Err(crate::Error::Unsupported(format!("Ptch_Cntrl = {} (must be 0, collective, or 1, individual)", p.Ptch_Cntrl)));
        }
        if 84 + 2 * p.TLU.len() >= SWAP_LEN {
            return Err(crate::Error::Unsupported(format!("a torque-speed table of {} points does not fit the swap array", p.TLU.len())));
        }
        if !spec.in_file.is_empty() && !Path::new(&spec.in_file).is_file() {
            return Err(spec.error(true, format!("names {}, which does not exist", spec.in_file)));
        }
        let lib = ffi::Library::load(&spec.library).map_err(|m| spec.error(false, m))?;
        let nul = |s: &[u8]| {
            let mut v = s.to_vec();
            v.push(0);
            v
        };
        let out_name = out_name.to_string_lossy().into_owned();
        Ok(BladedInterface {
            lib,
            NumBl,
            DT,
            in_file: nul(spec.in_file.as_bytes()),
            out_name: nul(out_name.as_bytes()),
            swap: Box::new([0.0; SWAP_LEN]),
            msg: Box::new([0; MSG_LEN + 1]),
            meas: None,
            first_pass: true,
            last_time: 0.0,
            held: Demands { BlPitchCom: vec![0.0; NumBl], GenTrq: 0.0, YawRateCom: 0.0, BrkState: 0, GenState: 1 },
            yaw_last: None,
            calls: 0,
            p,
        })
    }

    pub fn convention(&self) -> Convention {
        self.lib.convention()
    }

    pub fn library(&self) -> &Path {
        &self.lib.path
    }

    /// The input file handed to the controller as accINFILE (empty when none is given).
    pub fn in_file(&self) -> String {
        String::from_utf8_lossy(&self.in_file).trim_end_matches('\0').to_string()
    }

    /// The demands held now.
    pub fn demands(&self) -> &Demands {
        &self.held
    }

    /// The swap array as the last call left it (records 1.. at indices 0..).
    pub fn swap(&self) -> &[f32] {
        &self.swap[..]
    }

    /// Takes the measurements from the outputs of a step (FAST's CalcOuts at `outs.time`).
    pub fn measure(&mut self, outs: &AllOuts) {
        use Channel as C;
        let v = |c: C| outs.values[c.index()];
        let d2r = std::f64::consts::PI / 180.0;
        let rpm = std::f64::consts::PI / 30.0;
        let yaw_north = (v(C::YawPzn) + v(C::YawBrRDzt) + v(C::PtfmRDzi)) * d2r - self.p.NacYaw_North;
        self.meas = Some(Measured {
            time: outs.time,
            rec: [
                (4, v(C::PtchPMzc1) * d2r),
                (14, v(C::RotPwr) * 1000.0),
                (15, v(C::GenPwr) * 1000.0),
                (20, v(C::HSShftV) * rpm),
                (21, v(C::LSSTipVxa) * rpm),
                (23, v(C::GenTq) * 1000.0),
                (24, v(C::NacYawErr) * d2r),
                (27, v(C::HorWindV)),
                (30, v(C::RootMyc1) * 1000.0),
                (31, v(C::RootMyc2) * 1000.0),
                (32, v(C::RootMyc3) * 1000.0),
                (33, v(C::PtchPMzc2) * d2r),
                (34, v(C::PtchPMzc3) * d2r),
                (37, yaw_north),
                (53, v(C::YawBrTAxp)),
                (54, v(C::YawBrTAyp)),
                (60, v(C::LSSTipPxa) * d2r),
                (69, v(C::RootMxc1) * 1000.0),
                (70, v(C::RootMxc2) * 1000.0),
                (71, v(C::RootMxc3) * 1000.0),
                (73, v(C::LSSTipMya) * 1000.0),
                (74, v(C::LSSTipMza) * 1000.0),
                (75, v(C::LSSTipMys) * 1000.0),
                (76, v(C::LSSTipMzs) * 1000.0),
                (77, v(C::YawBrMyn) * 1000.0),
                (78, v(C::YawBrMzn) * 1000.0),
                (82, v(C::NcIMURAxs) * d2r),
                (83, v(C::NcIMURAys) * d2r),
                (84, v(C::NcIMURAzs) * d2r),
            ],
        });
    }

    /// The output time FAST's routines see (`AllOuts(Time)`): that of the last measurement,
    /// 0 before the first.
    fn out_time(&self) -> f32 {
        self.meas.map_or(0.0, |m| m.time as f32)
    }

    /// Zeroes the swap array and fills every record FAST fills before a call.
    fn fill_swap(&mut self) {
        let s = &mut self.swap[..];
        s.fill(0.0);
        let mut set = |rec: usize, v: f64| s[rec - 1] = v as f32;
        let p = &self.p;
        let t = self.meas.map_or(0.0, |m| m.time) as f32;
        set(1, if self.first_pass { 0.0 } else { 1.0 });
        set(2, t as f64);
        set(3, (t - self.last_time) as f64);
        set(5, p.Ptch_SetPnt);
        set(6, p.Ptch_Min);
        set(7, p.Ptch_Max);
        set(8, p.PtchRate_Min);
        set(9, p.PtchRate_Max);
        set(10, 0.0);
        set(11, self.held.BlPitchCom.first().copied().unwrap_or(0.0));
        set(12, 0.0);
        set(13, p.GenPwr_Dem);
        set(16, if p.TLU.is_empty() { p.Gain_OM } else { 0.0 });
        set(17, p.GenSpd_MinOM);
        set(18, p.GenSpd_MaxOM);
        set(19, p.GenSpd_Dem);
        set(22, p.GenTrq_Dem);
        const R: usize = 85;
        if !p.TLU.is_empty() {
            set(25, R as f64);
            set(26, p.TLU.len() as f64);
        }
        set(28, p.Ptch_Cntrl as f64);
        set(29, 0.0);
        set(35, self.held.GenState as f64);
        set(36, self.held.BrkState as f64);
        set(49, MSG_LEN as f64);
        // C binding: the counts include the NUL (OpenFAST's rule); gfortran: LEN_TRIM (FAST v7's).
        let nul = if self.lib.convention() == Convention::C { 0 } else { 1 };
        set(50, (self.in_file.len() - nul) as f64);
        set(51, (self.out_name.len() - nul) as f64);
        set(61, self.NumBl as f64);
        set(62, 0.0);
        set(63, 0.0);
        set(64, 0.0);
        for (i, &(spd, trq)) in p.TLU.iter().enumerate() {
            set(R + 2 * i, spd);
            set(R + 2 * i + 1, trq);
        }
        if let Some(m) = self.meas {
            for &(rec, v) in &m.rec {
                set(rec, v);
            }
        }
    }

    fn stop(&self, reason: String) -> crate::Error {
        let t = self.meas.map_or(0.0, |m| m.time);
        SimError { time: t, dof: format!("controller {}", self.lib.path.display()), reason }.into()
    }

    fn message(&self) -> String {
        let m = &self.msg[..MSG_LEN];
        let end = m.iter().position(|&b| b == 0).unwrap_or(MSG_LEN);
        String::from_utf8_lossy(&m[..end]).trim_end().to_string()
    }

    /// FAST's BladedDLLInterface: calls the library if the output time has moved on by DTCntrl
    /// since the last call and returns the held demands.
    pub fn update(&mut self) -> Result<&Demands> {
        let t = self.out_time();
        if t * (1.0 + f32::EPSILON) - self.last_time < self.p.DTCntrl as f32 {
            return Ok(&self.held);
        }
        self.fill_swap();
        self.msg.fill(0);
        let fail = self.lib.call(&mut self.swap, &self.in_file, &self.out_name, &mut self.msg);
        self.calls += 1;
        self.first_pass = false;
        self.read_demands(fail)?;
        self.last_time = t;
        Ok(&self.held)
    }

    /// Reads the demands back and refuses what FAST refuses (module doc).
    fn read_demands(&mut self, fail: i32) -> Result<()> {
        let rec = |r: usize| self.swap[r - 1];
        let nint = |r: usize| rec(r).round() as i64;
        if nint(1) == -1 {
            return Err(self.stop(format!("the controller requested the simulation to stop: {}", self.message())));
        }
        if fail < 0 {
            return Err(self.stop(format!("the controller failed (aviFAIL = {fail}): {}", self.message())));
        }
        if fail > 0 {
            let t = self.out_time();
            log::warn!("t = {t:.4} s: warning from the controller {}: {}", self.lib.path.display(), self.message());
        }
        let refuse = |r: usize, what: &str| -> Result<()> {
            if nint(r) != 0 {
                Err(self.stop(format!("record {r} = {} requests {what}, which FAST does not support (set avrSWAP({r}) to 0)", rec(r))))
            } else {
                Ok(())
            }
        };
        let GenState = nint(35);
        if GenState != 0 && GenState != 1 {
            return Err(self.stop(format!("record 35 (generator contactor) = {}: only 0 (off) and 1 (main generator) are supported", rec(35))));
        }
        let BrkState = nint(36);
        if BrkState != 0 && BrkState != 1 {
            return Err(self.stop(format!("record 36 (shaft brake status) = {}: must be 0 (off) or 1 (on)", rec(36))));
        }
        refuse(55, "a pitch override (built-in pitch control)")?;
        refuse(56, "a torque override (built-in torque control)")?;
        refuse(65, "logging outputs")?;
        refuse(10, "a pitch rate actuator")?;
        refuse(29, "yaw torque control")?;
        let pitch: Vec<f64> = if self.p.Ptch_Cntrl == 1 {
            (0..self.NumBl).map(|k| rec(42 + k) as f64).collect()
        } else {
            vec![rec(45) as f64; self.NumBl]
        };
        let (trq, yaw) = (rec(47) as f64, rec(48) as f64);
        for (r, v) in [(if self.p.Ptch_Cntrl == 1 { 42 } else { 45 }, pitch.iter().fold(0.0, |a, b| a + b)), (47, trq), (48, yaw)] {
            if !v.is_finite() {
                return Err(self.stop(format!("the demand of record {r} is not finite ({v})")));
            }
        }
        self.held = Demands { BlPitchCom: pitch, GenTrq: trq, YawRateCom: yaw, BrkState: BrkState as i32, GenState: GenState as i32 };
        Ok(())
    }
}

/// Installs the library in the four user-routine slots the deck selects (PCMode = 1,
/// VSContrl = 2, HSSBrMode = 2, YCMode = 1) and returns how many it serves.
pub fn install(shared: &SharedBladed, user: &mut super::UserRoutines, p: &super::ServoParams) -> usize {
    let mut n = 0;
    if p.pitch.PCMode == 1 {
        user.pitch_cntrl = Some(Box::new(DllRoutine(shared.clone())));
        n += 1;
    }
    if p.gen.VSContrl == 2 {
        user.user_vs_cont = Some(Box::new(DllRoutine(shared.clone())));
        n += 1;
    }
    if p.brake.HSSBrMode == 2 {
        user.user_hss_br = Some(Box::new(DllRoutine(shared.clone())));
        n += 1;
    }
    if p.yaw.YCMode == 1 {
        user.user_yaw_cont = Some(Box::new(DllRoutine(shared.clone())));
        n += 1;
    }
    n
}

/// One of the four example routines of BladedDLLInterface.f90 (PitchCntrl, UserVSCont,
/// UserHSSBr, UserYawCont), all calling the shared interface.
struct DllRoutine(SharedBladed);

impl UserPitchCont for DllRoutine {
    fn pitch_cntrl(&mut self, _: &UserCtx<'_>, _: &[f64], _: f64, _: f64, _: f64, _: f64, BlPitchCom: &mut [f64]) -> Result<()> {
        let mut b = self.0.borrow_mut();
        let d = b.update()?;
        BlPitchCom.copy_from_slice(&d.BlPitchCom[..BlPitchCom.len()]);
        Ok(())
    }
}

impl UserVSCont for DllRoutine {
    /// GenTrq = GenState·GenTrq_SAVE + DelGenTrq; ElecPwr with GenEff subtractive when
    /// generating and additive when motoring.
    fn user_vs_cont(&mut self, _: &UserCtx<'_>, u: &GenInput) -> Result<(f64, f64)> {
        let mut b = self.0.borrow_mut();
        let d = b.update()?;
        let trq = d.GenState as f64 * d.GenTrq + u.DelGenTrq;
        let pwr = if trq > 0.0 { trq * u.HSS_Spd * u.GenEff } else { trq * u.HSS_Spd / u.GenEff };
        Ok((trq, pwr))
    }
}

impl UserHSSBr for DllRoutine {
    fn user_hss_br(&mut self, _: &UserCtx<'_>, _: f64, _: f64, _: f64, _: f64) -> Result<f64> {
        let mut b = self.0.borrow_mut();
        Ok(b.update()?.BrkState as f64)
    }
}

impl UserYawCont for DllRoutine {
    /// Integrates the yaw-rate demand over the output time since the last call:
    /// `YawPosCom = LastYawPosCom + YawRateCom·(AllOuts(Time) − LastTime)`, starting from the
    /// yaw position one step before the first call.
    fn user_yaw_cont(&mut self, _: &UserCtx<'_>, YawPos: f64, _: f64, _: f64, _: f64) -> Result<(f64, f64)> {
        let mut b = self.0.borrow_mut();
        let now = b.out_time() as f64;
        let dt = b.DT;
        let (last_t, last_pos) = *b.yaw_last.get_or_insert((now - dt, YawPos));
        let rate = b.update()?.YawRateCom;
        let pos = last_pos + rate * (now - last_t);
        b.yaw_last = Some((now, pos));
        Ok((pos, rate))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn controller_argument_splits_at_the_last_colon() {
        let s = ControllerSpec::from_arg("lib/libdiscon.so:DISCON.IN");
        assert_eq!((s.library, s.in_file.as_str()), (PathBuf::from("lib/libdiscon.so"), "DISCON.IN"));
        let s = ControllerSpec::from_arg("./DISCON.so");
        assert_eq!((s.library, s.in_file.as_str()), (PathBuf::from("./DISCON.so"), ""));
        let s = ControllerSpec::from_arg("a:b:c.in");
        assert_eq!((s.library, s.in_file.as_str()), (PathBuf::from("a:b"), "c.in"));
    }

    #[test]
    fn a_missing_library_is_named() {
        let spec = ControllerSpec { library: "/nonexistent/libx.so".into(), in_file: String::new(), origin: SpecOrigin::CommandLine };
        let e = BladedInterface::load(&spec, BladedParams::default(), 3, 0.01, Path::new("root")).unwrap_err().to_string();
        assert!(e.contains("--controller") && e.contains("/nonexistent/libx.so"), "{e}");
    }
}
