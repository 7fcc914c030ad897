//! Parameters of the controls, drivetrain and spring/damper models, with FAST's variable
//! names, in the units FAST uses internally after its input conversions (FAST_IO.f90, end of
//! the primary-file input: degrees to radians, rpm to rad/s, percentages to fractions). The
//! derived constants FAST computes there (VS_SySp, SIG_POSl, TEC_A0, THSSBrFl, ...) are
//! computed by the constructors here, with the same formulas.
#![allow(non_snake_case)]


pub use crate::consts::{D2R, R2D, RPM2RPS, RPS2RPM};

/// Yaw control and the override yaw maneuver (primary file, TURBINE CONTROL and NACELLE-YAW).
#[derive(Debug, Clone, PartialEq)]
pub struct YawParams {
    /// 0 none, 1 UserYawCont, 2 Simulink.
    pub YCMode: i32,
    /// Time to enable active yaw control (s).
    pub TYCOn: f64,
    /// Initial or fixed nacelle-yaw angle (rad).
    pub NacYaw: f64,
    /// Yaw spring constant (N·m/rad) of FAST's built-in yaw actuator.
    pub YawSpr: f64,
    /// Yaw damping constant (N·m/(rad/s)).
    pub YawDamp: f64,
    /// Neutral yaw (rad): the initial value of the actuator's commanded yaw.
    pub YawNeut: f64,
    /// Override yaw maneuver start and end times (s) and final yaw (rad).
    pub TYawManS: f64,
    pub TYawManE: f64,
    pub NacYawF: f64,
}

/// Pitch control and override pitch maneuvers (per blade, NumBl entries).
#[derive(Debug, Clone, PartialEq)]
pub struct PitchParams {
    /// 0 none, 1 PitchCntrl, 2 Simulink.
    pub PCMode: i32,
    /// Time to enable active pitch control (s).
    pub TPCOn: f64,
    /// Initial blade pitch angles (rad), FAST's BlPitchInit.
    pub BlPitchInit: Vec<f64>,
    /// Override pitch maneuver start and end times (s) and final pitch angles (rad).
    pub TPitManS: Vec<f64>,
    pub TPitManE: Vec<f64>,
    pub BlPitchF: Vec<f64>,
}

/// Simple variable-speed control (VSContrl = 1), converted and with FAST's derived constants.
#[derive(Debug, Clone, PartialEq)]
pub struct SimpleVs {
    /// Rated generator speed (rad/s).
    pub VS_RtGnSp: f64,
    /// Region 3 torque (N·m).
    pub VS_RtTq: f64,
    /// Region 2 torque constant (N·m/(rad/s)^2).
    pub VS_Rgn2K: f64,
    /// Rated slip of region 2½ (%).
    pub VS_SlPc: f64,
    /// Synchronous speed of the region-2½ induction line (rad/s).
    pub VS_SySp: f64,
    /// Slope of the region-2½ line (N·m/(rad/s)).
    pub VS_Slope: f64,
    /// Transition speed between regions 2 and 2½ (rad/s).
    pub VS_TrGnSp: f64,
}

impl SimpleVs {
    /// From the deck values (VS_RtGnSp in rpm, VS_Rgn2K in N·m/rpm², VS_SlPc in %), as FAST_IO.f90
    /// derives VS_SySp, VS_Slope and VS_TrGnSp (including the v7 guard for a vanishing slip,
    /// which makes region 2½ a vertical step with slope 9999.9 at the rated speed).
    pub fn from_deck(VS_RtGnSp_rpm: f64, VS_RtTq: f64, VS_Rgn2K_rpm: f64, VS_SlPc: f64) -> Self {
        Self::new(VS_RtGnSp_rpm * RPM2RPS, VS_RtTq, VS_Rgn2K_rpm / (RPM2RPS * RPM2RPS), VS_SlPc)
    }

    /// From SI values (VS_RtGnSp in rad/s, VS_Rgn2K in N·m/(rad/s)², VS_SlPc in %).
    pub fn new(VS_RtGnSp: f64, VS_RtTq: f64, VS_Rgn2K: f64, VS_SlPc: f64) -> Self {
        let (VS_SySp, VS_Slope, VS_TrGnSp) = crate::model::build::vs_constants(VS_RtGnSp, VS_RtTq, VS_Rgn2K, VS_SlPc);
        SimpleVs { VS_RtGnSp, VS_RtTq, VS_Rgn2K, VS_SlPc, VS_SySp, VS_Slope, VS_TrGnSp }
    }
}

/// Simple induction generator (GenModel = 1), converted, with FAST's derived constants.
#[derive(Debug, Clone, PartialEq)]
pub struct SimpleInductionGen {
    pub SIG_SlPc: f64,
    /// Synchronous speed (rad/s).
    pub SIG_SySp: f64,
    pub SIG_RtTq: f64,
    pub SIG_PORt: f64,
    /// Rated speed (rad/s).
    pub SIG_RtSp: f64,
    /// Pull-out slip (rad/s).
    pub SIG_POSl: f64,
    /// Pull-out torque (N·m).
    pub SIG_POTq: f64,
    /// Torque/slip slope (N·m/(rad/s)).
    pub SIG_Slop: f64,
}

impl SimpleInductionGen {
    /// From the deck values (SIG_SySp in rpm), as FAST_IO.f90.
    pub fn from_deck(SIG_SlPc: f64, SIG_SySp_rpm: f64, SIG_RtTq: f64, SIG_PORt: f64) -> Self {
        Self::new(SIG_SlPc, SIG_SySp_rpm * RPM2RPS, SIG_RtTq, SIG_PORt)
    }

    /// From SI values (SIG_SySp in rad/s, SIG_SlPc in %).
    pub fn new(SIG_SlPc: f64, SIG_SySp: f64, SIG_RtTq: f64, SIG_PORt: f64) -> Self {
        let SIG_RtSp = SIG_SySp * (1.0 + 0.01 * SIG_SlPc);
        SimpleInductionGen {
            SIG_SlPc,
            SIG_SySp,
            SIG_RtTq,
            SIG_PORt,
            SIG_RtSp,
            SIG_POSl: SIG_PORt * (SIG_RtSp - SIG_SySp),
            SIG_POTq: SIG_RtTq * SIG_PORt,
            SIG_Slop: SIG_RtTq / (SIG_RtSp - SIG_SySp),
        }
    }
}

/// Thevenin-equivalent induction generator (GenModel = 2), with FAST's derived constants.
#[derive(Debug, Clone, PartialEq)]
pub struct TheveninGen {
    pub TEC_Freq: f64,
    pub TEC_NPol: i32,
    pub TEC_SRes: f64,
    pub TEC_RRes: f64,
    pub TEC_VLL: f64,
    pub TEC_SLR: f64,
    pub TEC_RLR: f64,
    pub TEC_MR: f64,
    /// Thevenin stator resistance and leakage reactance (ohm), source voltage (V).
    pub TEC_Re1: f64,
    pub TEC_Xe1: f64,
    pub TEC_V1a: f64,
    /// Synchronous speed (rad/s).
    pub TEC_SySp: f64,
    pub TEC_K1: f64,
    pub TEC_K2: f64,
    pub TEC_A0: f64,
    pub TEC_C0: f64,
    pub TEC_C1: f64,
    pub TEC_C2: f64,
}

impl TheveninGen {
    /// The generator of the validated model, whose constants `model::build` derived once
    /// ([`crate::model::params::DriveTrain::derive_thevenin`]).
    pub fn from_drivetrain(d: &crate::model::params::DriveTrain) -> Self {
        TheveninGen {
            TEC_Freq: d.TEC_Freq,
            TEC_NPol: d.TEC_NPol,
            TEC_SRes: d.TEC_SRes,
            TEC_RRes: d.TEC_RRes,
            TEC_VLL: d.TEC_VLL,
            TEC_SLR: d.TEC_SLR,
            TEC_RLR: d.TEC_RLR,
            TEC_MR: d.TEC_MR,
            TEC_Re1: d.TEC_Re1,
            TEC_Xe1: d.TEC_Xe1,
            TEC_V1a: d.TEC_V1a,
            TEC_SySp: d.TEC_SySp,
            TEC_K1: d.TEC_K1,
            TEC_K2: d.TEC_K2,
            TEC_A0: d.TEC_A0,
            TEC_C0: d.TEC_C0,
            TEC_C1: d.TEC_C1,
            TEC_C2: d.TEC_C2,
        }
    }

    /// From the deck values (tests, drivers without a turbine): the model's derivation
    /// (FAST_IO.f90 SetParameters) on a drivetrain holding them.
    #[allow(clippy::too_many_arguments)]
    pub fn from_deck(
        TEC_Freq: f64,
        TEC_NPol: i32,
        TEC_SRes: f64,
        TEC_RRes: f64,
        TEC_VLL: f64,
        TEC_SLR: f64,
        TEC_RLR: f64,
        TEC_MR: f64,
    ) -> Self {
        let mut d = crate::model::params::DriveTrain {
            TEC_Freq,
            TEC_NPol,
            TEC_SRes,
            TEC_RRes,
            TEC_VLL,
            TEC_SLR,
            TEC_RLR,
            TEC_MR,
            ..Default::default()
        };
        d.derive_thevenin();
        TheveninGen::from_drivetrain(&d)
    }
}

/// Generator, gearbox and the start-up / shut-down logic.
#[derive(Debug, Clone, PartialEq)]
pub struct GeneratorParams {
    /// 0 generator model, 1 simple VS, 2 UserVSCont, 3 Simulink.
    pub VSContrl: i32,
    /// 1 simple induction, 2 Thevenin, 3 UserGen (used when VSContrl = 0).
    pub GenModel: i32,
    /// Start by time (TimGenOn) rather than speed (SpdGenOn).
    pub GenTiStr: bool,
    /// Stop by time (TimGenOf) rather than at non-positive power.
    pub GenTiStp: bool,
    /// Generator (HSS) speed to turn the generator on (rad/s).
    pub SpdGenOn: f64,
    pub TimGenOn: f64,
    pub TimGenOf: f64,
    /// Generator efficiency (fraction).
    pub GenEff: f64,
    /// Gearbox efficiency (fraction).
    pub GBoxEff: f64,
    pub GBRatio: f64,
    pub GBRevers: bool,
    /// Present when VSContrl = 1.
    pub vs: Option<SimpleVs>,
    /// Present when VSContrl = 0 and GenModel = 1.
    pub sig: Option<SimpleInductionGen>,
    /// Present when VSContrl = 0 and GenModel = 2.
    pub tec: Option<TheveninGen>,
}

/// HSS brake and tip brakes.
#[derive(Debug, Clone, PartialEq)]
pub struct BrakeParams {
    /// 1 simple ramp, 2 UserHSSBr.
    pub HSSBrMode: i32,
    /// Time to start deploying the HSS brake (s).
    pub THSSBrDp: f64,
    /// Time for the HSS brake to reach full deployment (s).
    pub HSSBrDT: f64,
    /// Fully deployed HSS-brake torque (N·m).
    pub HSSBrTqF: f64,
    /// Dynamic-brake time: read but ignored by FAST v7 (and here).
    pub TiDynBrk: f64,
    /// Per blade: time to deploy the tip brake (s) and deployment-initiation rotor speed (rad/s).
    pub TTpBrDp: Vec<f64>,
    pub TBDepISp: Vec<f64>,
    /// Tip-brake drag constants, normal and fully deployed (m^2), and deployment time (s).
    pub TBDrConN: f64,
    pub TBDrConD: f64,
    pub TpBrDT: f64,
}

impl BrakeParams {
    /// Time at which the HSS brake is fully deployed (FAST's THSSBrFl).
    pub fn THSSBrFl(&self) -> f64 {
        self.THSSBrDp + self.HSSBrDT
    }
}

/// Rotor-teeter spring/damper/stops (angles in rad); the default is no teeter model (3 blades).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TeeterParams {
    /// 0 none, 1 standard, 2 UserTeet (3-bladers: 0).
    pub TeetMod: i32,
    /// Read but never used by FAST v7: the damper acts at every teeter angle.
    pub TeetDmpP: f64,
    pub TeetDmp: f64,
    pub TeetCDmp: f64,
    pub TeetSStP: f64,
    pub TeetHStP: f64,
    pub TeetSSSp: f64,
    pub TeetHSSp: f64,
}

/// A furl spring/damper with up- and down-stops (angles in rad): the common shape of the
/// rotor-furl (RFrl*) and tail-furl (TFrl*) inputs of the furl file.
#[derive(Debug, Clone, PartialEq)]
pub struct FurlSpring {
    /// 0 none, 1 standard, 2 user routine.
    pub Mod: i32,
    pub Spr: f64,
    pub Dmp: f64,
    pub CDmp: f64,
    pub USSP: f64,
    pub DSSP: f64,
    pub USSpr: f64,
    pub DSSpr: f64,
    pub USDP: f64,
    pub DSDP: f64,
    pub USDmp: f64,
    pub DSDmp: f64,
}

impl FurlSpring {
    /// A furl hinge without any model (non-furling turbines).
    pub fn none() -> Self {
        FurlSpring {
            Mod: 0,
            Spr: 0.0,
            Dmp: 0.0,
            CDmp: 0.0,
            USSP: 0.0,
            DSSP: 0.0,
            USSpr: 0.0,
            DSSpr: 0.0,
            USDP: 0.0,
            DSDP: 0.0,
            USDmp: 0.0,
            DSDmp: 0.0,
        }
    }
}

/// Tail-fin aerodynamics (furl file).
#[derive(Debug, Clone, PartialEq)]
pub struct TailFinParams {
    /// 0 none, 1 standard, 2 UserTFin.
    pub TFinMod: i32,
    /// Airfoil number (1-based, into AeroDyn's airfoil list).
    pub TFinNFoil: i32,
    /// Planform area (m^2).
    pub TFinArea: f64,
    /// Subtract the average rotor axial induction from the fin's inflow.
    pub SubAxInd: bool,
}

impl TailFinParams {
    pub fn none() -> Self {
        TailFinParams { TFinMod: 0, TFinNFoil: 1, TFinArea: 0.0, SubAxInd: false }
    }
}

/// Everything the control module needs from the deck.
#[derive(Debug, Clone, PartialEq)]
pub struct ServoParams {
    pub NumBl: usize,
    /// Integration time step (s).
    pub DT: f64,
    pub yaw: YawParams,
    pub pitch: PitchParams,
    pub gen: GeneratorParams,
    pub brake: BrakeParams,
    pub teeter: TeeterParams,
    /// Rotor-furl (RFrlMod, RFrlSpr, ...).
    pub rfrl: FurlSpring,
    /// Tail-furl (TFrlMod, TFrlSpr, ...).
    pub tfrl: FurlSpring,
    pub tfin: TailFinParams,
}

/// Furl-file spring/damper and tail-fin inputs (angles in rad). The
/// rotor-furl values are in `rfrl`, the tail-furl values in `tfrl`, with the RFrl/TFrl prefix
/// dropped (`rfrl.USSP` is RFrlUSSP).
#[derive(Debug, Clone, PartialEq)]
pub struct DeckFurl {
    pub rfrl: FurlSpring,
    pub tfrl: FurlSpring,
    pub TFinMod: i32,
    pub TFinNFoil: i32,
    pub TFinArea: f64,
    pub SubAxInd: bool,
}

impl ServoParams {
    /// FAST_IO.f90's derived constants for the control inputs of the validated turbine `t`
    /// (the variable-speed and induction-generator constants as the model derived them), with
    /// the checks that guard this module's divisions; messages name the lines of the primary
    /// file `d` the turbine was built from.
    pub fn from_turbine(t: &crate::model::Turbine, d: &crate::input::fst::PrimaryFile) -> Result<Self, crate::error::InputError> {
        let furl = t.general.Furling.then(|| DeckFurl::from_turbine(t));
        use crate::error::InputError;
        let (deck, line_of) = (&d.path, |v: &str| d.line_of(v));
        let bad = |var: &str, msg: String| Err(InputError::invalid(deck, line_of(var), var, msg));
        let nb = t.conf.NumBl;
        for (name, v) in [
            ("TTpBrDp", &t.cont.TTpBrDp),
            ("TBDepISp", &t.cont.TBDepISp),
            ("TPitManS", &t.cont.TPitManS),
            ("TPitManE", &t.cont.TPitManE),
            ("BlPitch", &t.cont.BlPitch),
            ("BlPitchF", &t.cont.BlPitchF),
        ] {
            if v.len() < nb {
                return bad(name, format!("has {} values for NumBl = {nb}", v.len()));
            }
        }
        if t.cont.TYawManE < t.cont.TYawManS {
            return bad("TYawManE", format!("({}) must not be less than TYawManS ({})", t.cont.TYawManE, t.cont.TYawManS));
        }
        for k in 0..nb {
            if t.cont.TPitManE[k] < t.cont.TPitManS[k] {
                return bad(&format!("TPitManE({})", k + 1), format!("must not be less than TPitManS({})", k + 1));
            }
        }
        let vs = if t.cont.VSContrl == 1 {
            if t.cont.VS_RtGnSp <= 0.0 {
                return bad("VS_RtGnSp", format!("must be greater than zero, found {}", t.cont.VS_RtGnSp));
            }
            if t.cont.VS_SlPc <= 0.0 {
                return bad("VS_SlPc", format!("must be greater than zero, found {}", t.cont.VS_SlPc));
            }
            if t.cont.VS_Rgn2K * t.cont.VS_RtGnSp * t.cont.VS_RtGnSp > t.cont.VS_RtTq {
                return bad("VS_Rgn2K", "VS_Rgn2K*VS_RtGnSp^2 must not be greater than VS_RtTq".into());
            }
            {
                let c = &t.cont;
                Some(SimpleVs { VS_RtGnSp: c.VS_RtGnSp, VS_RtTq: c.VS_RtTq, VS_Rgn2K: c.VS_Rgn2K, VS_SlPc: c.VS_SlPc, VS_SySp: c.VS_SySp, VS_Slope: c.VS_Slope, VS_TrGnSp: c.VS_TrGnSp })
            }
        } else {
            None
        };
        let sig = if t.cont.VSContrl != 1 && t.cont.GenModel == 1 {
            if t.drivetrain.SIG_SlPc <= 0.0 {
                return bad("SIG_SlPc", format!("must be greater than zero, found {}", t.drivetrain.SIG_SlPc));
            }
            if t.drivetrain.SIG_SySp <= 0.0 {
                return bad("SIG_SySp", format!("must be greater than zero, found {}", t.drivetrain.SIG_SySp));
            }
            {
                let g = &t.drivetrain;
                Some(SimpleInductionGen {
                    SIG_SlPc: g.SIG_SlPc,
                    SIG_SySp: g.SIG_SySp,
                    SIG_RtTq: g.SIG_RtTq,
                    SIG_PORt: g.SIG_PORt,
                    SIG_RtSp: g.SIG_RtSp,
                    SIG_POSl: g.SIG_POSl,
                    SIG_POTq: g.SIG_POTq,
                    SIG_Slop: g.SIG_Slop,
                })
            }
        } else {
            None
        };
        let tec = if t.cont.VSContrl != 1 && t.cont.GenModel == 2 {
            if t.drivetrain.TEC_NPol <= 0 || t.drivetrain.TEC_NPol % 2 != 0 {
                return bad("TEC_NPol", format!("must be an even number greater than zero, found {}", t.drivetrain.TEC_NPol));
            }
            if t.drivetrain.TEC_Freq <= 0.0 || t.drivetrain.TEC_RRes <= 0.0 || t.drivetrain.TEC_MR <= 0.0 {
                return bad("TEC_Freq", "TEC_Freq, TEC_RRes and TEC_MR must be greater than zero".into());
            }
            Some(TheveninGen::from_drivetrain(&t.drivetrain))
        } else {
            None
        };
        if (t.cont.VSContrl == 0 || t.cont.VSContrl == 2) && t.drivetrain.GenEff <= 0.0 && !(t.cont.VSContrl == 0 && t.cont.GenModel == 2) {
            return bad("GenEff", format!("must be greater than zero, found {}", t.drivetrain.GenEff));
        }
        let teeter = if nb == 2 {
            TeeterParams {
                TeetMod: t.teeter.TeetMod,
                TeetDmpP: t.teeter.TeetDmpP,
                TeetDmp: t.teeter.TeetDmp,
                TeetCDmp: t.teeter.TeetCDmp,
                TeetSStP: t.teeter.TeetSStP,
                TeetHStP: t.teeter.TeetHStP,
                TeetSSSp: t.teeter.TeetSSSp,
                TeetHSSp: t.teeter.TeetHSSp,
            }
        } else {
            TeeterParams::default()
        };
        let (rfrl, tfrl, tfin) = match &furl {
            Some(f) => (
                f.rfrl.clone(),
                f.tfrl.clone(),
                TailFinParams { TFinMod: f.TFinMod, TFinNFoil: f.TFinNFoil, TFinArea: f.TFinArea, SubAxInd: f.SubAxInd },
            ),
            None => (FurlSpring::none(), FurlSpring::none(), TailFinParams::none()),
        };
        
        Ok(ServoParams {
            NumBl: nb,
            DT: t.sim.DT,
            yaw: YawParams {
                YCMode: t.cont.YCMode,
                TYCOn: t.cont.TYCOn,
                NacYaw: t.init.NacYaw,
                YawSpr: t.yaw.YawSpr,
                YawDamp: t.yaw.YawDamp,
                YawNeut: t.yaw.YawNeut,
                TYawManS: t.cont.TYawManS,
                TYawManE: t.cont.TYawManE,
                NacYawF: t.cont.NacYawF,
            },
            pitch: PitchParams {
                PCMode: t.cont.PCMode,
                TPCOn: t.cont.TPCOn,
                BlPitchInit: t.cont.BlPitch[..nb].to_vec(),
                TPitManS: t.cont.TPitManS[..nb].to_vec(),
                TPitManE: t.cont.TPitManE[..nb].to_vec(),
                BlPitchF: t.cont.BlPitchF[..nb].to_vec(),
            },
            gen: GeneratorParams {
                VSContrl: t.cont.VSContrl,
                GenModel: t.cont.GenModel,
                GenTiStr: t.cont.GenTiStr,
                GenTiStp: t.cont.GenTiStp,
                SpdGenOn: t.cont.SpdGenOn,
                TimGenOn: t.cont.TimGenOn,
                TimGenOf: t.cont.TimGenOf,
                GenEff: t.drivetrain.GenEff,
                GBoxEff: t.drivetrain.GBoxEff,
                GBRatio: t.drivetrain.GBRatio,
                GBRevers: t.drivetrain.GBRevers,
                vs,
                sig,
                tec,
            },
            brake: BrakeParams {
                HSSBrMode: t.cont.HSSBrMode,
                THSSBrDp: t.cont.THSSBrDp,
                HSSBrDT: t.drivetrain.HSSBrDT,
                HSSBrTqF: t.drivetrain.HSSBrTqF,
                TiDynBrk: t.cont.TiDynBrk,
                TTpBrDp: t.cont.TTpBrDp[..nb].to_vec(),
                TBDepISp: t.cont.TBDepISp[..nb].to_vec(),
                TBDrConN: t.tipbrakes.TBDrConN,
                TBDrConD: t.tipbrakes.TBDrConD,
                TpBrDT: t.tipbrakes.TpBrDT,
            },
            teeter,
            rfrl,
            tfrl,
            tfin,
        })
    }
}

impl DeckFurl {
    /// The spring/damper and tail-fin parameters of a furling turbine.
    pub fn from_turbine(t: &crate::model::Turbine) -> Self {
        let (r, f, a) = (&t.rfurl, &t.tfurl, &t.tailaero);
        DeckFurl {
            rfrl: FurlSpring {
                Mod: r.RFrlMod,
                Spr: r.RFrlSpr,
                Dmp: r.RFrlDmp,
                CDmp: r.RFrlCDmp,
                USSP: r.RFrlUSSP,
                DSSP: r.RFrlDSSP,
                USSpr: r.RFrlUSSpr,
                DSSpr: r.RFrlDSSpr,
                USDP: r.RFrlUSDP,
                DSDP: r.RFrlDSDP,
                USDmp: r.RFrlUSDmp,
                DSDmp: r.RFrlDSDmp,
            },
            tfrl: FurlSpring {
                Mod: f.TFrlMod,
                Spr: f.TFrlSpr,
                Dmp: f.TFrlDmp,
                CDmp: f.TFrlCDmp,
                USSP: f.TFrlUSSP,
                DSSP: f.TFrlDSSP,
                USSpr: f.TFrlUSSpr,
                DSSpr: f.TFrlDSSpr,
                USDP: f.TFrlUSDP,
                DSDP: f.TFrlDSDP,
                USDmp: f.TFrlUSDmp,
                DSDmp: f.TFrlDSDmp,
            },
            TFinMod: a.TFinMod,
            TFinNFoil: i32::try_from(a.TFinNFoil).unwrap_or(i32::MAX),
            TFinArea: a.TFinArea,
            SubAxInd: a.SubAxInd,
        }
    }
}
