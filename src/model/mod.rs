//! The validated turbine model built from the decks: FAST v7's parameter set-up before time
//! marching (FAST_IO.f90 Input() after the reads, InterpBld / InterpTwr; FAST.f90 Coeff,
//! InitBlDefl and the parameter part of Initialize / SetEnabledDOFIndexArrays).
//!
//! # Layout
//! [`Turbine`] is split by FAST_Mods.f90 module; inside each part the fields carry the FAST
//! module variables' names verbatim:
//!
//! | field | FAST module | e.g. |
//! |---|---|---|
//! | `general` | General | PtfmModel, AnalMode, ADAMSPrep, FTitle |
//! | `features` | Features | FlapDOF1, GenDOF, CompAero, (CurveFAST) TorsDOF |
//! | `conf` | TurbConf | NumBl, TipRad, HubRad, CosPreC, CShftTilt, rZT0zt, RefTwrHt, FASTHH |
//! | `mass` | MassInert | HubMass, TipMass, RotMass, RotIner, TwrTpMass, TurbMass |
//! | `drivetrain` | DriveTrain | GBRatio, GBoxEff, DTTorSpr, GenDir, SIG_*, TEC_* |
//! | `blades` | Blades | BldFlexL, RNodes, DRNodes, MassB, KBF, CBF, TwistedSF, AxRedBld |
//! | `tower` | Tower | TwrFlexL, HNodes, MassT, KTFA, CTSS, TwrFASF, AxRedTFA |
//! | `modes` | Modes | BldFl1Sh, FreqBF, FreqTFA, and the [`BladeModeShapes`] in use |
//! | `dofs` | DOFs | NDOF, DOF_BF, DOF_BE, DOF_Flag, PH, PM (+ constants in [`dofs`]) |
//! | `cont` | TurbCont | PCMode, VSContrl, VS_RtGnSp, BlPitch, TPitManS |
//! | `yaw`, `rfurl`, `tfurl`, `teeter`, `tipbrakes` | NacelleYaw, RotorFurling, TailFurling, TeeterVars, TipBrakes | |
//! | `platform`, `env`, `init`, `sim`, `tailaero`, `constants` | Platform, EnvCond, InitCond, SimCont, TailAero, Constants | Gravity, AirDens, RotSpeed, DT, TwoPiNB |
//! | `output` | Output | NcIMUxn, ShftGagL, BldGagNd, OutList |
//! | `aerodyn` | AeroDyn's modules as AD_GetInput fills them ([`aerodyn`]) | element table, airfoil sets, StallMod, TLModel, TwrShad |
//!
//! Units are FAST's after Input(): SI, angles in radians and speeds in rad/s, efficiencies as
//! fractions. Two angles stay in degrees because FAST keeps them so: `conf.AzimB1Up` and
//! `init.Azimuth`. Arrays follow FAST's shapes 0-based (see [`params`] for the index
//! conventions); per-blade arrays are `Vec`s of length NumBl.
//!
//! The DOF layout is CurveFAST's (Larwood 2009, table 3.2): 27 DOFs for 3 blades, 24 for 2,
//! with a torsion DOF per blade that is disabled for FAST decks; [`dofs`] documents the
//! mapping from FAST v7's indices.

#![allow(non_snake_case, non_upper_case_globals)]

pub mod aerodyn;
pub mod build;
pub mod coeff;
pub mod curve;
pub mod from_deck;
pub mod dofs;
pub mod init;
pub mod interp;
pub mod modes;
pub mod params;

pub use build::AeroNodes;
pub use dofs::{DOFs, EnabledDofs};
pub use init::{InitBladeDefl, InitialConditions};
pub use interp::{BladeStations, TowerStations};
pub use modes::{BladeMode, BladeModeShapes, PolynomialModeShapes};
pub use params::*;

/// The turbine: every parameter FAST v7 holds in its modules once Input() and Coeff have run.
#[derive(Debug, Clone)]
pub struct Turbine {
    pub general: General,
    pub features: Features,
    pub conf: TurbConf,
    pub mass: MassInert,
    pub drivetrain: DriveTrain,
    pub blades: Blades,
    pub tower: Tower,
    pub modes: Modes,
    pub dofs: DOFs,
    pub cont: TurbCont,
    pub yaw: NacelleYaw,
    pub rfurl: RotorFurling,
    pub tfurl: TailFurling,
    pub teeter: TeeterVars,
    pub tipbrakes: TipBrakes,
    pub platform: Platform,
    pub env: EnvCond,
    pub init: InitCond,
    pub sim: SimCont,
    pub tailaero: TailAero,
    pub constants: Constants,
    pub output: OutputParams,
    /// The validated AeroDyn inputs; `None` when CompAero = False (FAST then runs no AD_Init).
    pub aerodyn: Option<aerodyn::AeroDynModel>,
}
