//! The user-routine slots of FAST v7 (UserSubs.f90) as traits.
//!
//! FAST v7 is recompiled with user routines linked in; here a routine is a trait object handed
//! to [`UserRoutines`]. Each trait method takes FAST's argument list (inputs in a struct,
//! outputs returned). The distributed FAST v7 executable linked `PitchCntrl` from
//! PitchCntrl_ACH.f90 and `UserGen` / `UserVSCont` from UserVSCont_KP.f90; those are provided
//! ([`super::pitch_ach::AchPitchCntrl`], [`super::vs_kp::KpVsCont`]) and installed by
//! [`super::ServoDyn::for_deck`]. The other slots of UserSubs.f90 were dummy placeholders
//! returning zero; a deck that selects one of them gets [`crate::Error::Unsupported`] naming
//! the input, rather than a silent zero.
#![allow(non_snake_case)]

use std::path::{Path, PathBuf};

use crate::Result;

/// Arguments every user routine receives.
#[derive(Debug, Clone, Copy)]
pub struct UserCtx<'a> {
    /// Current simulation time (s), FAST's ZTime.
    pub ZTime: f64,
    /// Integration time step (s).
    pub DT: f64,
    pub NumBl: usize,
    /// Root name of the run (deck path without extension), FAST's DirRoot.
    pub DirRoot: &'a Path,
}

/// `PitchCntrl ( BlPitch, ElecPwr, HSS_Spd, GBRatio, TwrAccel, NumBl, ZTime, DT, DirRoot, BlPitchCom )`.
pub trait UserPitchCont {
    /// `BlPitchCom` holds the previous command on entry; a routine may leave it untouched
    /// (as PitchCntrl_ACH does on its initialisation call).
    #[allow(clippy::too_many_arguments)]
    fn pitch_cntrl(
        &mut self,
        ctx: &UserCtx<'_>,
        BlPitch: &[f64],
        ElecPwr: f64,
        HSS_Spd: f64,
        GBRatio: f64,
        TwrAccel: f64,
        BlPitchCom: &mut [f64],
    ) -> Result<()>;

    /// The controller itself, for inspecting its state (tests, diagnostics).
    fn as_any(&self) -> Option<&dyn std::any::Any> {
        None
    }
}

/// Inputs of `UserGen` and `UserVSCont` (same argument list).
#[derive(Debug, Clone, Copy)]
pub struct GenInput {
    /// HSS speed (rad/s).
    pub HSS_Spd: f64,
    pub GBRatio: f64,
    /// Generator efficiency (fraction).
    pub GenEff: f64,
    /// Linearisation perturbation of the generator torque (N·m), zero otherwise.
    pub DelGenTrq: f64,
}

/// `UserGen ( HSS_Spd, GBRatio, NumBl, ZTime, DT, GenEff, DelGenTrq, DirRoot, GenTrq, ElecPwr )`.
pub trait UserGen {
    /// Returns (GenTrq in N·m on the HSS side, ElecPwr in W).
    fn user_gen(&mut self, ctx: &UserCtx<'_>, u: &GenInput) -> Result<(f64, f64)>;
}

/// `UserVSCont`: same arguments as [`UserGen`].
pub trait UserVSCont {
    /// Returns (GenTrq in N·m on the HSS side, ElecPwr in W).
    fn user_vs_cont(&mut self, ctx: &UserCtx<'_>, u: &GenInput) -> Result<(f64, f64)>;
}

/// `UserHSSBr ( GenTrq, ElecPwr, HSS_Spd, GBRatio, NumBl, ZTime, DT, DirRoot, HSSBrFrac )`.
pub trait UserHSSBr {
    /// Returns the brake fraction, which must lie in [0, 1].
    fn user_hss_br(&mut self, ctx: &UserCtx<'_>, GenTrq: f64, ElecPwr: f64, HSS_Spd: f64, GBRatio: f64) -> Result<f64>;
}

/// `UserTeet`, `UserRFrl`, `UserTFrl ( Def, Rate, ZTime, DirRoot, Mom )`.
pub trait UserSpringDamper {
    /// Returns the restoring moment (N·m) for the deflection (rad) and rate (rad/s).
    fn moment(&mut self, ZTime: f64, DirRoot: &Path, Def: f64, Rate: f64) -> Result<f64>;
}

/// `UserYawCont ( YawPos, YawRate, WindDir, YawError, NumBl, ZTime, DT, DirRoot, YawPosCom, YawRateCom )`.
pub trait UserYawCont {
    /// Returns (YawPosCom in rad, YawRateCom in rad/s).
    fn user_yaw_cont(&mut self, ctx: &UserCtx<'_>, YawPos: f64, YawRate: f64, WindDir: f64, YawError: f64) -> Result<(f64, f64)>;
}

/// Inputs of `UserTFin`.
#[derive(Debug, Clone, Copy)]
pub struct TFinUserInput {
    pub TFrlDef: f64,
    pub TFrlRate: f64,
    /// Fin centre-of-pressure position: downwind, lateral, vertical from the inertial origin
    /// (the vertical already less PtfmRef, as FAST passes it).
    pub TFinCPxi: f64,
    pub TFinCPyi: f64,
    pub TFinCPzi: f64,
    /// Fin centre-of-pressure velocity along the chord, normal to the fin, and in-plane up.
    pub TFinCPVx: f64,
    pub TFinCPVy: f64,
    pub TFinCPVz: f64,
}

/// Outputs of `UserTFin`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct TFinUserOutput {
    pub TFinAOA: f64,
    pub TFinQ: f64,
    pub TFinCL: f64,
    pub TFinCD: f64,
    pub TFinKFx: f64,
    pub TFinKFy: f64,
}

/// `UserTFin ( TFrlDef, TFrlRate, ZTime, DirRoot, TFinCPxi.., TFinCPVx.., TFinAOA, TFinQ, TFinCL, TFinCD, TFinKFx, TFinKFy )`.
pub trait UserTFin {
    fn user_tfin(&mut self, ZTime: f64, DirRoot: &Path, u: &TFinUserInput) -> Result<TFinUserOutput>;
}

/// The routines linked into this "build". `None` is an empty slot.
#[derive(Default)]
pub struct UserRoutines {
    pub pitch_cntrl: Option<Box<dyn UserPitchCont>>,
    pub user_gen: Option<Box<dyn UserGen>>,
    pub user_vs_cont: Option<Box<dyn UserVSCont>>,
    pub user_hss_br: Option<Box<dyn UserHSSBr>>,
    pub user_teet: Option<Box<dyn UserSpringDamper>>,
    pub user_rfrl: Option<Box<dyn UserSpringDamper>>,
    pub user_tfrl: Option<Box<dyn UserSpringDamper>>,
    pub user_yaw_cont: Option<Box<dyn UserYawCont>>,
    pub user_tfin: Option<Box<dyn UserTFin>>,
}

impl std::fmt::Debug for UserRoutines {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("UserRoutines")
            .field("pitch_cntrl", &self.pitch_cntrl.is_some())
            .field("user_gen", &self.user_gen.is_some())
            .field("user_vs_cont", &self.user_vs_cont.is_some())
            .field("user_hss_br", &self.user_hss_br.is_some())
            .field("user_teet", &self.user_teet.is_some())
            .field("user_rfrl", &self.user_rfrl.is_some())
            .field("user_tfrl", &self.user_tfrl.is_some())
            .field("user_yaw_cont", &self.user_yaw_cont.is_some())
            .field("user_tfin", &self.user_tfin.is_some())
            .finish()
    }
}

/// Where the controllers of the distributed FAST v7 look for their input files.
#[derive(Debug, Clone)]
pub struct ControllerFiles {
    /// The primary deck (`TestNN.fst`): `pitch.ipt` and `spd_trq.dat` are looked up in its
    /// directory (FAST v7 opened them from the working directory, the deck's folder in the
    /// CertTest), with the case-insensitive fallback of [`crate::input::paths`].
    pub deck: PathBuf,
    /// 1-based lines of PCMode, VSContrl and GenModel in the deck, for messages.
    pub PCMode_line: usize,
    pub VSContrl_line: usize,
    pub GenModel_line: usize,
    /// A Bladed-style controller library (deck lines `DLL_FileName` / `DLL_InFile`, or the
    /// command line), which then serves the user slots instead of the routines above.
    pub library: Option<super::bladed::ControllerSpec>,
}

impl ControllerFiles {
    /// The deck and the lines of its control switches.
    pub fn from_primary(pf: &crate::input::fst::PrimaryFile) -> Self {
        ControllerFiles {
            deck: pf.path.clone(),
            PCMode_line: pf.line_of("PCMode").unwrap_or(0),
            VSContrl_line: pf.line_of("VSContrl").unwrap_or(0),
            GenModel_line: pf.line_of("GenModel").unwrap_or(0),
            library: super::bladed::ControllerSpec::from_primary(pf),
        }
    }
}

/// The dummy routines of FAST v7's UserSubs.f90, which return zero (UserYawCont: commanded
/// yaw and rate zero; UserHSSBr: no braking; UserTeet, UserRFrl, UserTFrl: no moment;
/// UserTFin: no loads). Not installed by default: a deck that selects one of these slots is
/// refused unless the caller opts in with [`UserRoutines::fill_fast_placeholders`], which
/// reproduces what the distributed FAST v7 executable would have run.
#[derive(Debug, Clone, Copy, Default)]
pub struct FastPlaceholder;

impl UserHSSBr for FastPlaceholder {
    fn user_hss_br(&mut self, _: &UserCtx<'_>, _: f64, _: f64, _: f64, _: f64) -> Result<f64> {
        Ok(0.0)
    }
}

impl UserSpringDamper for FastPlaceholder {
    fn moment(&mut self, _: f64, _: &Path, _: f64, _: f64) -> Result<f64> {
        Ok(0.0)
    }
}

impl UserYawCont for FastPlaceholder {
    fn user_yaw_cont(&mut self, _: &UserCtx<'_>, _: f64, _: f64, _: f64, _: f64) -> Result<(f64, f64)> {
        Ok((0.0, 0.0))
    }
}

impl UserTFin for FastPlaceholder {
    fn user_tfin(&mut self, _: f64, _: &Path, _: &TFinUserInput) -> Result<TFinUserOutput> {
        Ok(TFinUserOutput::default())
    }
}

impl UserRoutines {
    /// Fills the empty slots that FAST v7 shipped as zero-returning placeholders (yaw
    /// controller, HSS brake, teeter, rotor-furl, tail-furl, tail-fin). PitchCntrl, UserGen
    /// and UserVSCont stay as they are: FAST v7 linked real routines there.
    pub fn fill_fast_placeholders(&mut self) {
        self.user_yaw_cont.get_or_insert_with(|| Box::new(FastPlaceholder));
        self.user_hss_br.get_or_insert_with(|| Box::new(FastPlaceholder));
        self.user_teet.get_or_insert_with(|| Box::new(FastPlaceholder));
        self.user_rfrl.get_or_insert_with(|| Box::new(FastPlaceholder));
        self.user_tfrl.get_or_insert_with(|| Box::new(FastPlaceholder));
        self.user_tfin.get_or_insert_with(|| Box::new(FastPlaceholder));
    }
}
