//! Controls and drivetrain: yaw, pitch (incl. the WindPACT controller of PitchCntrl_ACH),
//! variable-speed torque (incl. UserVSCont_KP), generator models, HSS brake, tip brakes,
//! teeter and furl springs/dampers/stops, and the tail-fin aerodynamics of furling turbines.
//!
//! Organised in the style of OpenFAST's ServoDyn: [`ServoParams`] (from the deck, FAST's
//! variable names, SI units), discrete states in [`ServoState`] (controller memory, brake
//! deployment times, generator on/off), typed inputs and outputs per call, and the
//! user-routine slots of FAST v7 as traits ([`user`]). [`ServoDyn`] owns all three.
//!
//! # Where FAST v7 calls each routine (and where the time loop must call ours)
//!
//! FAST v7 advances time in `TimeMarch`: `Solver` integrates from `t_n` to `t_{n+1}`, then
//! `ZTime = Step*DT` is advanced and `CalcOuts` runs. **Within `Solver`, ZTime stays at `t_n`
//! for every evaluation of `RtHS`** (the four Runge-Kutta stages of the first three steps, or
//! the Adams-Bashforth predictor and Adams-Moulton corrector evaluations afterwards, and the
//! final evaluation at the new states), even though the states are those of the stage.
//!
//! | FAST v7 routine | called from | here |
//! |---|---|---|
//! | `Control` | start of every `RtHS` call, if `ZTime > 0` and `AnalMode == 1` | [`ServoDyn::control`] |
//! | `Teeter(TeetAng, TeetAngVel)` | `RtHS`, after the partial loads, every call | [`ServoDyn::teeter`] |
//! | `RFurling(QT(DOF_RFrl), QDT(DOF_RFrl))` | `RtHS`, same place | [`ServoDyn::rfurling`] |
//! | `TFurling(QT(DOF_TFrl), QDT(DOF_TFrl))` | `RtHS`, same place | [`ServoDyn::tfurling`] |
//! | `DrvTrTrq(QDT(DOF_GeAz))` | `RtHS`, same place, after the three above | [`ServoDyn::drvtr_trq`] |
//! | tip-brake drag (TBFract) | `RtHS`, per blade, blade-tip loads, if CompAero | [`ServoDyn::tip_brake_drcon`], [`models::tip_drag_m2`] |
//! | `TFinAero` | `RtHS`, tail loads, if CompAero | [`ServoDyn::tfin_aero`] |
//! | yaw spring/damper `-YawSpr(q-YawNeut) - YawDamp(qd-YawRateNeut)` | `RtHS`, yaw DOF row | [`ServoDyn::yaw_moment`] |
//! | gearbox friction `GBoxEff^SgnPrvLSTQ` | `RtHS`, generator-azimuth row | [`models::gearbox_factors`], [`models::sgn_lss_torque`] |
//! | `FixHSSBrTq('Corrector')` | `Solver`, after the corrector, if GenDOF and `ZTime > THSSBrDp` | [`ServoDyn::hss_brake_fix_needed`], [`fix_hss::rqd_qd2_geaz_corrector`], [`ServoDyn::fix_hss_br_trq`] |
//! | `FixHSSBrTq('Predictor')` | `Solver`, end, if GenDOF, `ZTime > THSSBrDp` and `Step >= 3` | [`fix_hss::rqd_qd2_geaz_predictor`], [`ServoDyn::fix_hss_br_trq`] |
//!
//! Because `Control` and `DrvTrTrq` run at every `RtHS` evaluation with the same ZTime, their
//! controllers see several calls per time step; the built-in and user controllers gate their
//! updates on time exactly as FAST v7 does (e.g. UserVSCont_KP's `ZTime > TTRQ`,
//! PitchCntrl_ACH's control interval), so calling them the same way reproduces FAST.
//!
//! The inputs of [`ServoDyn::control`] are what `Control` reads at that moment: the current
//! (stage) yaw angle and rate `QT(DOF_Yaw)`, `QDT(DOF_Yaw)`, the platform yaw `QT(DOF_Y)`, the
//! hub-height undisturbed wind at `(0, 0, FASTHH)`, the blade pitch in use, the generator
//! speed `QDT(DOF_GeAz)`, and the tower-top fore-aft acceleration `LinAccEO · b1` from the
//! previous `RtHS` accelerations. The electrical power it feeds to PitchCntrl is the one of
//! the last `DrvTrTrq` call, kept in the state. Its outputs replace `BlPitch` (FAST has no
//! pitch actuator), and for yaw: with the yaw DOF enabled the commands become the actuator's
//! neutral yaw and rate (kept here, used by [`ServoDyn::yaw_moment`]); with it disabled the
//! caller must write the commanded yaw and rate into `Q(DOF_Yaw, IC(NMX))`, `QD(DOF_Yaw,
//! IC(NMX))`, `QT(DOF_Yaw)` and `QDT(DOF_Yaw)`.
//!
//! [`ServoDyn::rths_loads`] makes the four hinge and drivetrain calls of `RtHS` in FAST's
//! order in one go.
//!
//! The one-step lag this implies is visible in FAST v7's own outputs and checked against them
//! (tests/control_regression.rs): the row printed at time `t` comes from calls with
//! `ZTime = t - DT`, so a generator switched on at TimGenOn first shows torque in the row after
//! TimGenOn (Tests 05, 06), and Test11's pitch ramp matches only with that call time.
//!
//! # Values for CalcOuts
//!
//! After a step, the state holds what FAST's output channels read: `GenTq = 0.001 GenTrq`,
//! `GenPwr = 0.001 ElecPwr`, `HSSBrTq = 0.001 HSSBrTrq` (after FixHSSBrTq), the tail-fin
//! channels from [`ServoState::tfin`] (`TFinAlpha = TFinAOA` in degrees, `TFinCLift`,
//! `TFinCDrag`, `TFinDnPrs = TFinQ`, `TFinCPFx = 0.001 TFinKFx`, `TFinCPFy = 0.001 TFinKFy`),
//! and the pitch and yaw commands ([`ServoState::BlPitchCom`], [`ServoState::YawPosCom`]).
//! `HSShftTq = LSShftMxa GBoxEffFac / GBRatio` uses the gearbox factor of
//! [`models::gearbox_factors`]; [`ServoDyn::GenDir`] gives the generator direction.
//!
//! # Decisions (see the module docs of [`pitch_ach`] and [`vs_kp`] for the controllers)
//! * The single-precision thresholds of FAST v7's build are kept where they decide a branch:
//!   the `VS_SlPc < sqrt(epsilon)` test of the simple VS controller (so the CertTest's
//!   `VS_SlPc = 9999.9E-9` gives a vertical region 2½ at rated speed, as in FAST v7) and the
//!   control-interval check of PitchCntrl_ACH.
//! * TiDynBrk is read and ignored, as in FAST v7. TeetDmpP is read and ignored: the teeter
//!   damper acts at every angle, as in FAST v7.
//! * Simulink modes (YCMode 2, PCMode 2, VSContrl 3) and user routines that are not linked
//!   in are [`crate::Error::Unsupported`], naming the input.
#![allow(non_snake_case)]

pub mod bladed;
pub mod fix_hss;
pub mod models;
pub mod params;
pub mod pitch_ach;
pub mod tailfin;
pub mod user;
pub mod vs_kp;

use std::path::{Path, PathBuf};

pub use params::{
    BrakeParams, FurlSpring, GeneratorParams, PitchParams, ServoParams, SimpleInductionGen, SimpleVs,
    TailFinParams, TeeterParams, TheveninGen, YawParams,
};
pub use tailfin::{TFinInput, TFinOutput};
pub use user::{ControllerFiles, UserCtx, UserRoutines};

use crate::error::{Error, SimError};
use crate::Result;
use models::fsign;

/// Discrete states: everything FAST v7 keeps in SAVEd or module variables between calls.
#[derive(Debug, Clone, PartialEq)]
pub struct ServoState {
    // Control: yaw.
    pub YawPosCom: f64,
    pub YawRateCom: f64,
    /// Neutral yaw and rate of the built-in yaw actuator (rad, rad/s).
    pub YawNeut: f64,
    pub YawRateNeut: f64,
    /// The override yaw maneuver has not started yet.
    pub BegYawMan: bool,
    pub NacYawI: f64,
    pub NacYawFrct: f64,
    // Control: pitch.
    /// Commanded pitch (rad), which becomes BlPitch.
    pub BlPitchCom: Vec<f64>,
    pub BegPitMan: Vec<bool>,
    pub BlPitchI: Vec<f64>,
    pub BlPitchFrct: Vec<f64>,
    // DrvTrTrq.
    pub GenOnLin: bool,
    pub Off4Good: bool,
    /// Generator torque (N·m, HSS side) and electrical power (W) of the last DrvTrTrq call.
    pub GenTrq: f64,
    pub ElecPwr: f64,
    /// HSS-brake torque (N·m), after any FixHSSBrTq correction, and its uncorrected value.
    pub HSSBrTrq: f64,
    pub HSSBrTrqC: f64,
    pub HSSBrFrac: f64,
    /// Generator-torque perturbation of a linearisation (zero otherwise).
    pub DelGenTrq: f64,
    /// Generator torque fixed by a trim analysis (FAST's VSContrl = 9999), if any.
    pub GenTrqTrim: Option<f64>,
    // Tip brakes: deployment start and full-deployment times per blade.
    pub TTpBrDp: Vec<f64>,
    pub TTpBrFl: Vec<f64>,
    // Tail fin.
    pub tfin: TFinOutput,
}

/// What [`ServoDyn::control`] reads (see the module doc for where each comes from).
#[derive(Debug, Clone, Copy)]
pub struct ControlInput<'a> {
    /// ZTime: the time at the start of the current step.
    pub ZTime: f64,
    /// `DOF_Flag(DOF_Yaw)` at this moment.
    pub YawDOF: bool,
    /// `QT(DOF_Yaw)`, `QDT(DOF_Yaw)` (rad, rad/s).
    pub QT_Yaw: f64,
    pub QDT_Yaw: f64,
    /// Platform yaw `QT(DOF_Y)` (rad).
    pub QT_PtfmYaw: f64,
    /// Undisturbed hub-height wind (AeroDyn frame), `None` when CompAero is off. Used by
    /// YCMode 1 only.
    pub HHWndVec: Option<[f64; 3]>,
    /// Blade pitch in use (rad), FAST's BlPitch.
    pub BlPitch: &'a [f64],
    /// Generator azimuth rate `QDT(DOF_GeAz)` (rad/s, LSS side).
    pub QDT_GeAz: f64,
    /// Tower-top fore-aft acceleration `LinAccEO · b1` (m/s²).
    pub TwrAccel: f64,
}

/// What [`ServoDyn::control`] commands.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlOutput {
    /// The new BlPitch (rad).
    pub BlPitch: Vec<f64>,
    pub YawPosCom: f64,
    pub YawRateCom: f64,
    /// True when the yaw DOF is disabled: the caller must write YawPosCom / YawRateCom into
    /// `Q`, `QD` (at IC(NMX)), `QT` and `QDT` of the yaw DOF. False: they became the
    /// actuator's neutral yaw and rate, see [`ServoDyn::yaw_moment`].
    pub SetYawStates: bool,
}

/// What [`ServoDyn::drvtr_trq`] returns.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DrvTrTrqOutput {
    /// Generator plus HSS-brake torque cast to the LSS side, `(GenTrq + HSSBrTrq) GBRatio`.
    pub GBoxTrq: f64,
    pub GenTrq: f64,
    pub ElecPwr: f64,
    pub HSSBrTrq: f64,
    pub HSS_Spd: f64,
}

/// The control/drivetrain module: parameters, states and user routines.
#[derive(Debug)]
pub struct ServoDyn {
    pub p: ServoParams,
    pub x: ServoState,
    pub user: UserRoutines,
    /// FAST's DirRoot, handed to user routines.
    pub DirRoot: PathBuf,
    /// The Bladed-style controller library serving some of the user slots, if any; the time
    /// loop hands it the outputs of every step ([`bladed::BladedInterface::measure`]).
    pub bladed: Option<bladed::SharedBladed>,
}

fn unsupported(msg: String) -> Error {
    Error::Unsupported(msg)
}

impl ServoDyn {
    /// Builds the module and checks that every mode the deck selects can be served: the
    /// model's derived parameters are present and selected user routines are linked in.
    pub fn new(p: ServoParams, user: UserRoutines, DirRoot: PathBuf) -> Result<Self> {
        let nb = p.NumBl;
        for (name, len) in [
            ("BlPitch", p.pitch.BlPitchInit.len()),
            ("TPitManS", p.pitch.TPitManS.len()),
            ("TPitManE", p.pitch.TPitManE.len()),
            ("BlPitchF", p.pitch.BlPitchF.len()),
            ("TTpBrDp", p.brake.TTpBrDp.len()),
            ("TBDepISp", p.brake.TBDepISp.len()),
        ] {
            if len != nb {
                return Err(unsupported(format!("{name} has {len} entries for NumBl = {nb}")));
            }
        }
        match p.yaw.YCMode {
            0 => {}
            1 if user.user_yaw_cont.is_some() => {}
            1 => return Err(unsupported("YCMode = 1 selects the user yaw controller UserYawCont, which is not linked in (FAST v7 shipped only a placeholder)".into())),
            2 => return Err(unsupported("YCMode = 2 (yaw control from Simulink)".into())),
            m => return Err(unsupported(format!("YCMode = {m} (must be 0, 1 or 2)"))),
        }
        match p.pitch.PCMode {
            0 => {}
            1 if user.pitch_cntrl.is_some() => {}
            1 => return Err(unsupported("PCMode = 1 selects the user pitch controller PitchCntrl, which is not linked in".into())),
            2 => return Err(unsupported("PCMode = 2 (pitch control from Simulink)".into())),
            m => return Err(unsupported(format!("PCMode = {m} (must be 0, 1 or 2)"))),
        }
        let g = &p.gen;
        match g.VSContrl {
            0 => match g.GenModel {
                1 if g.sig.is_some() => {}
                2 if g.tec.is_some() => {}
                3 if user.user_gen.is_some() => {}
                1 | 2 => return Err(unsupported(format!("GenModel = {} without its generator parameters", g.GenModel))),
                3 => return Err(unsupported("GenModel = 3 selects the user generator UserGen, which is not linked in".into())),
                m => return Err(unsupported(format!("GenModel = {m} (must be 1, 2 or 3)"))),
            },
            1 if g.vs.is_some() => {}
            1 => return Err(unsupported("VSContrl = 1 without its simple variable-speed parameters".into())),
            2 if user.user_vs_cont.is_some() => {}
            2 => return Err(unsupported("VSContrl = 2 selects the user torque controller UserVSCont, which is not linked in".into())),
            3 => return Err(unsupported("VSContrl = 3 (variable-speed control from Simulink)".into())),
            m => return Err(unsupported(format!("VSContrl = {m} (must be 0, 1, 2 or 3)"))),
        }
        match p.brake.HSSBrMode {
            1 => {}
            2 if user.user_hss_br.is_some() => {}
            2 => return Err(unsupported("HSSBrMode = 2 selects the user HSS brake UserHSSBr, which is not linked in (FAST v7 shipped only a placeholder)".into())),
            m => return Err(unsupported(format!("HSSBrMode = {m} (must be 1 or 2)"))),
        }
        let slot = |m: i32, var: &str, routine: &str, linked: bool, allowed: i32| -> Result<()> {
            match m {
                2 if !linked => Err(unsupported(format!(
                    "{var} = 2 selects the user routine {routine}, which is not linked in (FAST v7 shipped only a placeholder)"
                ))),
                m if m < 0 || m > allowed => Err(unsupported(format!("{var} = {m} (must be 0, 1 or 2)"))),
                _ => Ok(()),
            }
        };
        if nb == 2 {
            slot(p.teeter.TeetMod, "TeetMod", "UserTeet", user.user_teet.is_some(), 2)?;
        }
        slot(p.rfrl.Mod, "RFrlMod", "UserRFrl", user.user_rfrl.is_some(), 2)?;
        slot(p.tfrl.Mod, "TFrlMod", "UserTFrl", user.user_tfrl.is_some(), 2)?;
        slot(p.tfin.TFinMod, "TFinMod", "UserTFin", user.user_tfin.is_some(), 2)?;

        let TTpBrDp = p.brake.TTpBrDp.clone();
        let TTpBrFl = TTpBrDp.iter().map(|t| t + p.brake.TpBrDT).collect();
        let x = ServoState {
            YawPosCom: p.yaw.NacYaw,
            YawRateCom: 0.0,
            YawNeut: p.yaw.YawNeut,
            YawRateNeut: 0.0,
            BegYawMan: true,
            NacYawI: 0.0,
            NacYawFrct: 0.0,
            BlPitchCom: p.pitch.BlPitchInit.clone(),
            BegPitMan: vec![true; nb],
            BlPitchI: vec![0.0; nb],
            BlPitchFrct: vec![0.0; nb],
            GenOnLin: false,
            Off4Good: false,
            GenTrq: 0.0,
            ElecPwr: 0.0,
            HSSBrTrq: 0.0,
            HSSBrTrqC: 0.0,
            HSSBrFrac: 0.0,
            DelGenTrq: 0.0,
            GenTrqTrim: None,
            TTpBrDp,
            TTpBrFl,
            tfin: TFinOutput::default(),
        };
        Ok(ServoDyn { p, x, user, DirRoot, bladed: None })
    }

    /// Builds the module with the user routines of the distributed FAST v7 executable:
    /// PitchCntrl_ACH for PCMode = 1 (reading `pitch.ipt`), UserVSCont_KP for VSContrl = 2
    /// or GenModel = 3 (reading `spd_trq.dat`), both found next to the deck.
    pub fn for_deck(p: ServoParams, files: &ControllerFiles) -> Result<Self> {
        if let Some(spec) = &files.library {
            return Self::with_library(p, files, spec);
        }
        let mut user = UserRoutines::default();
        if p.pitch.PCMode == 1 {
            user.pitch_cntrl = Some(Box::new(pitch_ach::AchPitchCntrl::from_deck_dir(&files.deck, files.PCMode_line)?));
        }
        if p.gen.VSContrl == 2 {
            let kp = vs_kp::KpVsCont::from_deck_dir(&files.deck, files.VSContrl_line, "VSContrl", p.gen.GBRatio, p.DT)?;
            user.user_vs_cont = Some(Box::new(kp));
        } else if p.gen.VSContrl == 0 && p.gen.GenModel == 3 {
            let kp = vs_kp::KpVsCont::from_deck_dir(&files.deck, files.GenModel_line, "GenModel", p.gen.GBRatio, p.DT)?;
            user.user_gen = Some(Box::new(kp));
        }
        let root = files.deck.with_extension("");
        Self::new(p, user, root)
    }

    /// Builds the module with a Bladed-style controller library in the user slots the deck
    /// selects (PCMode = 1, VSContrl = 2, HSSBrMode = 2, YCMode = 1), as FAST v7.02 linked with
    /// BladedDLLInterface.f90 runs; a library that would serve none of them is refused.
    pub fn with_library(p: ServoParams, files: &ControllerFiles, spec: &bladed::ControllerSpec) -> Result<Self> {
        let root = files.deck.with_extension("");
        let b = bladed::BladedInterface::load(spec, bladed::BladedParams::default(), p.NumBl, p.DT, &root)?;
        let shared = std::rc::Rc::new(std::cell::RefCell::new(b));
        let mut user = UserRoutines::default();
        if bladed::install(&shared, &mut user, &p) == 0 {
            return Err(spec.error(
                false,
                format!(
                    "names the controller library {}, which would never be called: the deck selects none of PCMode = 1, VSContrl = 2, HSSBrMode = 2, YCMode = 1",
                    spec.library.display()
                ),
            ));
        }
        let mut s = Self::new(p, user, root)?;
        s.bladed = Some(shared);
        Ok(s)
    }

    /// Builds the module for the validated turbine `t` with the FAST v7 user routines, reading
    /// the controllers' files next to the deck's primary file `pf` (whose lines the messages
    /// name).
    pub fn from_turbine(t: &crate::model::Turbine, pf: &crate::input::fst::PrimaryFile) -> Result<Self> {
        Self::from_turbine_with(t, pf, None)
    }

    /// As [`Self::from_turbine`], with a controller library that replaces the deck's
    /// `DLL_FileName` / `DLL_InFile` lines (the command line's `--controller`).
    pub fn from_turbine_with(t: &crate::model::Turbine, pf: &crate::input::fst::PrimaryFile, controller: Option<&bladed::ControllerSpec>) -> Result<Self> {
        let p = ServoParams::from_turbine(t, pf)?;
        let mut files = ControllerFiles::from_primary(pf);
        if let Some(c) = controller {
            files.library = Some(c.clone());
        }
        Self::for_deck(p, &files)
    }

    /// Builds the module for a loaded deck (its validated turbine) with the FAST v7 user
    /// routines.
    pub fn from_loaded_deck(deck: &crate::input::deck::Deck) -> Result<Self> {
        Self::from_turbine(&crate::model::Turbine::from_deck(deck)?, &deck.primary)
    }

    /// FAST's `Control`: yaw control and the override yaw maneuver, pitch control and the
    /// override pitch maneuvers.
    pub fn control(&mut self, u: &ControlInput<'_>) -> Result<ControlOutput> {
        let (YawPosCom, YawRateCom, SetYawStates) = self.control_in_place(u)?;
        Ok(ControlOutput { BlPitch: self.x.BlPitchCom.clone(), YawPosCom, YawRateCom, SetYawStates })
    }

    /// FAST's `Control` as [`ServoDyn::control`], without allocating (the time loop's call):
    /// the commanded pitch is left in `self.x.BlPitchCom`; returns `(YawPosCom, YawRateCom,
    /// SetYawStates)` of [`ControlOutput`].
    pub fn control_in_place(&mut self, u: &ControlInput<'_>) -> Result<(f64, f64, bool)> {
        let ZTime = u.ZTime;
        let nb = self.p.NumBl;
        let ctx = UserCtx { ZTime, DT: self.p.DT, NumBl: nb, DirRoot: &self.DirRoot };
        let (y, x) = (&self.p.yaw, &mut self.x);

        // Yaw.
        let hold = |x: &mut ServoState| {
            if u.YawDOF {
                x.YawPosCom = x.YawNeut;
                x.YawRateCom = x.YawRateNeut;
            } else {
                x.YawPosCom = u.QT_Yaw;
                x.YawRateCom = 0.0;
            }
        };
        if ZTime >= y.TYCOn {
            match y.YCMode {
                1 => {
                    let (WindDir, YawError) = match u.HHWndVec {
                        Some(w) => {
                            let d = w[1].atan2(w[0]);
                            (d, d - u.QT_Yaw - u.QT_PtfmYaw)
                        }
                        None => (0.0, 0.0),
                    };
                    let r = self.user.user_yaw_cont.as_mut().expect("checked in ServoDyn::new");
                    let (pc, rc) = r.user_yaw_cont(&ctx, u.QT_Yaw, u.QDT_Yaw, WindDir, YawError)?;
                    x.YawPosCom = pc;
                    x.YawRateCom = rc;
                }
                _ => hold(x),
            }
        } else {
            hold(x);
        }
        if ZTime >= y.TYawManE {
            x.YawPosCom = y.NacYawF;
            x.YawRateCom = 0.0;
        } else if ZTime >= y.TYawManS {
            if x.BegYawMan {
                x.NacYawI = u.QT_Yaw;
                x.NacYawFrct = (y.NacYawF - x.NacYawI) / (y.TYawManE - y.TYawManS);
                x.BegYawMan = false;
            }
            x.YawPosCom = x.NacYawI + x.NacYawFrct * (ZTime - y.TYawManS);
            x.YawRateCom = x.NacYawFrct;
        }
        if u.YawDOF {
            x.YawNeut = x.YawPosCom;
            x.YawRateNeut = x.YawRateCom;
        }

        // Pitch.
        let pp = &self.p.pitch;
        if ZTime >= pp.TPCOn && pp.PCMode == 1 {
            let r = self.user.pitch_cntrl.as_mut().expect("checked in ServoDyn::new");
            let HSS_Spd = self.p.gen.GBRatio * u.QDT_GeAz;
            r.pitch_cntrl(&ctx, u.BlPitch, x.ElecPwr, HSS_Spd, self.p.gen.GBRatio, u.TwrAccel, &mut x.BlPitchCom)?;
        } else {
            x.BlPitchCom.clone_from(&pp.BlPitchInit);
        }
        for k in 0..nb {
            if ZTime >= pp.TPitManE[k] {
                x.BlPitchCom[k] = pp.BlPitchF[k];
            } else if ZTime >= pp.TPitManS[k] {
                if x.BegPitMan[k] {
                    x.BlPitchI[k] = u.BlPitch[k];
                    x.BlPitchFrct[k] = (pp.BlPitchF[k] - x.BlPitchI[k]) / (pp.TPitManE[k] - pp.TPitManS[k]);
                    x.BegPitMan[k] = false;
                }
                x.BlPitchCom[k] = x.BlPitchI[k] + x.BlPitchFrct[k] * (ZTime - pp.TPitManS[k]);
            }
        }
        Ok((x.YawPosCom, x.YawRateCom, !u.YawDOF))
    }

    /// Yaw-bearing spring/damper moment of FAST's built-in yaw actuator (RtHS, yaw DOF row):
    /// `-YawSpr (q - YawNeut) - YawDamp (qd - YawRateNeut)`.
    pub fn yaw_moment(&self, QT_Yaw: f64, QDT_Yaw: f64) -> f64 {
        -self.p.yaw.YawSpr * (QT_Yaw - self.x.YawNeut) - self.p.yaw.YawDamp * (QDT_Yaw - self.x.YawRateNeut)
    }

    /// FAST's `DrvTrTrq`: generator on/off logic, generator or variable-speed torque and
    /// electrical power, HSS brake; returns the torque cast to the LSS side (the gearbox
    /// efficiency is applied by RtHS through [`models::gearbox_factors`]).
    pub fn drvtr_trq(&mut self, ZTime: f64, LSS_Spd: f64) -> Result<DrvTrTrqOutput> {
        let g = &self.p.gen;
        let HSS_Spd = g.GBRatio * LSS_Spd;
        {
            let x = &mut self.x;
            if !x.Off4Good {
                if x.GenOnLin {
                    if g.GenTiStp && ZTime >= g.TimGenOf {
                        x.GenOnLin = false;
                        x.Off4Good = true;
                    }
                } else if g.GenTiStr {
                    if ZTime >= g.TimGenOn {
                        x.GenOnLin = true;
                    }
                } else if HSS_Spd >= g.SpdGenOn {
                    x.GenOnLin = true;
                }
            }
        }
        let ctx = UserCtx { ZTime, DT: self.p.DT, NumBl: self.p.NumBl, DirRoot: &self.DirRoot };
        let x = &mut self.x;
        if x.GenOnLin {
            let gin = user::GenInput { HSS_Spd, GBRatio: g.GBRatio, GenEff: g.GenEff, DelGenTrq: x.DelGenTrq };
            let (GenTrq, ElecPwr) = if let Some(t) = x.GenTrqTrim {
                (t, models::elec_pwr_with_eff(t, HSS_Spd, g.GenEff))
            } else {
                match g.VSContrl {
                    0 => match g.GenModel {
                        1 => {
                            let t = models::sig_torque(g.sig.as_ref().expect("checked"), HSS_Spd) + x.DelGenTrq;
                            (t, models::elec_pwr_with_eff(t, HSS_Spd, g.GenEff))
                        }
                        2 => {
                            let tec = g.tec.as_ref().expect("checked");
                            let t = models::thevenin_torque(tec, HSS_Spd) + x.DelGenTrq;
                            (t, models::thevenin_elec_pwr(tec, HSS_Spd, t))
                        }
                        _ => self.user.user_gen.as_mut().expect("checked").user_gen(&ctx, &gin)?,
                    },
                    1 => {
                        // No motoring with this scheme: the efficiency is always subtractive.
                        let t = models::simple_vs_torque(g.vs.as_ref().expect("checked"), HSS_Spd) + x.DelGenTrq;
                        (t, t * HSS_Spd * g.GenEff)
                    }
                    _ => self.user.user_vs_cont.as_mut().expect("checked").user_vs_cont(&ctx, &gin)?,
                }
            };
            x.GenTrq = GenTrq;
            x.ElecPwr = ElecPwr;
            if !g.GenTiStp && x.ElecPwr <= 0.0 {
                x.GenTrq = 0.0;
                x.ElecPwr = 0.0;
                x.GenOnLin = false;
                x.Off4Good = true;
            }
        } else {
            x.GenTrq = 0.0;
            x.ElecPwr = 0.0;
        }

        let b = &self.p.brake;
        let frac = if ZTime < b.THSSBrDp {
            0.0
        } else if b.HSSBrMode == 1 {
            models::hss_brake_frac_simple(ZTime, b.THSSBrDp, b.HSSBrDT)
        } else {
            let f = self.user.user_hss_br.as_mut().expect("checked").user_hss_br(&ctx, x.GenTrq, x.ElecPwr, HSS_Spd, g.GBRatio)?;
            if !(0.0..=1.0).contains(&f) {
                return Err(SimError {
                    time: ZTime,
                    dof: "HSS brake".into(),
                    reason: format!("UserHSSBr returned HSSBrFrac = {f}, which must lie between 0 (off) and 1 (full)"),
                }
                .into());
            }
            f
        };
        x.HSSBrFrac = frac;
        x.HSSBrTrq = fsign(frac * b.HSSBrTqF, HSS_Spd);
        x.HSSBrTrqC = x.HSSBrTrq;
        Ok(DrvTrTrqOutput {
            GBoxTrq: (x.GenTrq + x.HSSBrTrq) * g.GBRatio,
            GenTrq: x.GenTrq,
            ElecPwr: x.ElecPwr,
            HSSBrTrq: x.HSSBrTrq,
            HSS_Spd,
        })
    }

    /// Whether Solver must call FixHSSBrTq: the generator DOF is on and the HSS brake has
    /// started deploying (`ZTime > THSSBrDp`; the predictor call also needs `Step >= 3`).
    pub fn hss_brake_fix_needed(&self, ZTime: f64, GenDOF: bool) -> bool {
        GenDOF && ZTime > self.p.brake.THSSBrDp
    }

    /// The HSS-brake torque correction of FixHSSBrTq: the brake torque that produces the
    /// generator-azimuth force `RqdFrcGeAz` needed to stop the HSS, from the original row of
    /// the generator-azimuth equation (`OgnlGeAzRo(NAUG)`, its forcing term). Accepted (and
    /// stored, returning true) only if not larger in magnitude than the torque of the last
    /// DrvTrTrq call; otherwise the caller must restore its accelerations (returns false).
    pub fn fix_hss_br_trq(&mut self, OgnlGeAzRo_NAUG: f64, RqdFrcGeAz: f64, GBoxEffFac: f64) -> bool {
        let new = self.x.HSSBrTrqC + (OgnlGeAzRo_NAUG - RqdFrcGeAz) * GBoxEffFac / self.p.gen.GBRatio;
        if new.abs() > self.x.HSSBrTrqC.abs() {
            self.x.HSSBrTrq = self.x.HSSBrTrqC;
            false
        } else {
            self.x.HSSBrTrq = new;
            true
        }
    }

    /// The hinge and drivetrain loads of one `RtHS` evaluation, in FAST's order: Teeter,
    /// RFurling, TFurling, DrvTrTrq. Returns (TeetMom, RFrlMom, TFrlMom, drivetrain).
    #[allow(clippy::too_many_arguments)]
    pub fn rths_loads(
        &mut self,
        ZTime: f64,
        TeetAng: f64,
        TeetAngVel: f64,
        QT_RFrl: f64,
        QDT_RFrl: f64,
        QT_TFrl: f64,
        QDT_TFrl: f64,
        QDT_GeAz: f64,
    ) -> Result<(f64, f64, f64, DrvTrTrqOutput)> {
        let teet = self.teeter(ZTime, TeetAng, TeetAngVel)?;
        let rfrl = self.rfurling(ZTime, QT_RFrl, QDT_RFrl)?;
        let tfrl = self.tfurling(ZTime, QT_TFrl, QDT_TFrl)?;
        let dt = self.drvtr_trq(ZTime, QDT_GeAz)?;
        Ok((teet, rfrl, tfrl, dt))
    }

    /// FAST's `Teeter`: the teeter moment (N·m) for the teeter angle and rate.
    pub fn teeter(&mut self, ZTime: f64, TeetDef: f64, TeetRate: f64) -> Result<f64> {
        if self.p.NumBl != 2 {
            return Ok(0.0);
        }
        match self.p.teeter.TeetMod {
            1 => Ok(models::teeter_moment(&self.p.teeter, TeetDef, TeetRate)),
            2 => self.user.user_teet.as_mut().expect("checked").moment(ZTime, &self.DirRoot, TeetDef, TeetRate),
            _ => Ok(0.0),
        }
    }

    /// FAST's `RFurling`: the rotor-furl moment (N·m).
    pub fn rfurling(&mut self, ZTime: f64, RFrlDef: f64, RFrlRate: f64) -> Result<f64> {
        match self.p.rfrl.Mod {
            1 => Ok(models::furl_moment(&self.p.rfrl, RFrlDef, RFrlRate)),
            2 => self.user.user_rfrl.as_mut().expect("checked").moment(ZTime, &self.DirRoot, RFrlDef, RFrlRate),
            _ => Ok(0.0),
        }
    }

    /// FAST's `TFurling`: the tail-furl moment (N·m).
    pub fn tfurling(&mut self, ZTime: f64, TFrlDef: f64, TFrlRate: f64) -> Result<f64> {
        match self.p.tfrl.Mod {
            1 => Ok(models::furl_moment(&self.p.tfrl, TFrlDef, TFrlRate)),
            2 => self.user.user_tfrl.as_mut().expect("checked").moment(ZTime, &self.DirRoot, TFrlDef, TFrlRate),
            _ => Ok(0.0),
        }
    }

    /// Tip-brake drag constant TBDrCon of blade `k` (0-based) from RtHS: deployed by time
    /// (TTpBrDp) with the TBFract S-curve over TpBrDT, or triggered when the rotor speed
    /// `QDT(DOF_GeAz) + QDT(DOF_DrTr)` reaches TBDepISp, which sets the deployment time to now
    /// (so the S-curve starts at the next call with a later time).
    pub fn tip_brake_drcon(&mut self, k: usize, ZTime: f64, RotSpd: f64) -> f64 {
        let b = &self.p.brake;
        let x = &mut self.x;
        if ZTime >= x.TTpBrDp[k] {
            b.TBDrConN + (b.TBDrConD - b.TBDrConN) * models::tb_fract(ZTime, x.TTpBrDp[k], x.TTpBrFl[k])
        } else if RotSpd >= b.TBDepISp[k] {
            x.TTpBrDp[k] = ZTime;
            x.TTpBrFl[k] = ZTime + b.TpBrDT;
            b.TBDrConN
        } else {
            b.TBDrConN
        }
    }

    /// FAST's `TFinAero` (call only when CompAero): the tail-fin loads. See
    /// [`tailfin::tfin_aero_standard`] for `wind` and `clcd`.
    pub fn tfin_aero(
        &mut self,
        ZTime: f64,
        u: &TFinInput,
        wind: &mut dyn FnMut([f64; 3]) -> Result<[f64; 3]>,
        clcd: &mut dyn FnMut(f64, i32) -> Result<(f64, f64, f64)>,
    ) -> Result<TFinOutput> {
        let t = &self.p.tfin;
        match t.TFinMod {
            1 => {
                self.x.tfin = tailfin::tfin_aero_standard(t.TFinArea, t.SubAxInd, t.TFinNFoil, u, wind, clcd)?;
            }
            2 => {
                let ui = user::TFinUserInput {
                    TFrlDef: u.TFrlDef,
                    TFrlRate: u.TFrlRate,
                    TFinCPxi: u.TFinCPxi,
                    TFinCPyi: u.TFinCPyi,
                    TFinCPzi: u.TFinCPzi - u.PtfmRef,
                    TFinCPVx: u.TFinCPVx,
                    TFinCPVy: u.TFinCPVy,
                    TFinCPVz: u.TFinCPVz,
                };
                let o = self.user.user_tfin.as_mut().expect("checked").user_tfin(ZTime, &self.DirRoot, &ui)?;
                let f = &mut self.x.tfin;
                f.TFinAOA = o.TFinAOA;
                f.TFinQ = o.TFinQ;
                f.TFinCL = o.TFinCL;
                f.TFinCD = o.TFinCD;
                f.TFinKFx = o.TFinKFx;
                f.TFinKFy = o.TFinKFy;
            }
            _ => {}
        }
        Ok(self.x.tfin)
    }

    /// Generator direction for outputs: -1 when the gearbox reverses (GBRevers).
    pub fn GenDir(&self) -> i32 {
        if self.p.gen.GBRevers {
            -1
        } else {
            1
        }
    }

    /// The deck directory used for controller files (DirRoot's parent).
    pub fn deck_dir(&self) -> &Path {
        self.DirRoot.parent().unwrap_or(Path::new(""))
    }
}
