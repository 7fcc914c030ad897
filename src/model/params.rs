//! The parameter structs of [`crate::model::Turbine`], one per FAST_Mods.f90 module, with the
//! module variables under their FAST names. Only parameters live here (values fixed once
//! Input() and Coeff have run); FAST's time-varying module variables (Q, QD, BlPitchCom,
//! GenTrq, ...) belong to the simulation state.
//!
//! Index conventions (0-based versions of FAST's arrays):
//! * blade `k` in `0..NumBl`, analysis node `j` in `0..BldNodes`, tower node `j` in
//!   `0..TwrNodes`;
//! * arrays FAST dimensions to `TipNode` / `TTopNode` have one more entry, at index
//!   `TipNode == BldNodes` (the blade tip) / `TTopNode == TwrNodes` (the tower top);
//! * small fixed FAST dimensions are fixed-size arrays: `KBF[k][i][l]` is FAST `KBF(K,I,L)`
//!   with every index lowered by one; derivative dimensions `(0:2)` keep their values
//!   (`[..][0]` = shape, `[1]` = slope, `[2]` = curvature).

#![allow(non_snake_case, non_upper_case_globals)]

use std::sync::Arc;

use super::modes::{BladeModeShapes, NCoef};

/// FAST module Blades: interpolated blade properties and the generalized blade quantities
/// of Coeff.
#[derive(Debug, Clone, Default)]
pub struct Blades {
    /// Number of blade analysis nodes (from the AeroDyn file).
    pub BldNodes: usize,
    /// 0-based index of the tip entry in tip-dimensioned arrays (`== BldNodes`).
    pub TipNode: usize,
    /// Number of input stations in the blade file(s) (blade 1's file).
    pub NBlInpSt: usize,
    /// Flexible blade length `TipRad - HubRad` (m).
    pub BldFlexL: f64,
    /// Radius of node j measured from the blade root (m), 0 < RNodes < BldFlexL.
    pub RNodes: Vec<f64>,
    /// `RNodes / BldFlexL`.
    pub RNodesNorm: Vec<f64>,
    /// Element lengths (m), rebuilt from RNodes as FAST's Set_FAST_Params does.
    pub DRNodes: Vec<f64>,
    /// Chord at node j (m).
    pub Chord: Vec<f64>,
    /// Aerodynamic twist at node j (rad), and its cosine and sine.
    pub AeroTwst: Vec<f64>,
    pub CAeroTwst: Vec<f64>,
    pub SAeroTwst: Vec<f64>,
    /// Interpolated aerodynamic centre (fraction of chord) `[k][j]`.
    pub AeroCent: Vec<Vec<f64>>,
    /// Structural twist (rad) `[k][j]`, and its cosine and sine.
    pub ThetaS: Vec<Vec<f64>>,
    pub CThetaS: Vec<Vec<f64>>,
    pub SThetaS: Vec<Vec<f64>>,
    /// Lineal mass density (kg/m) `[k][j]` (AdjBlMs applied).
    pub MassB: Vec<Vec<f64>>,
    /// Flap / edge stiffness (N m^2) `[k][j]` (AdjFlSt / AdjEdSt applied).
    pub StiffBF: Vec<Vec<f64>>,
    pub StiffBE: Vec<Vec<f64>>,
    /// Torsional and extensional stiffness `[k][j]` (filled whenever the blade file has them).
    pub StiffBGJ: Vec<Vec<f64>>,
    pub StiffBEA: Vec<Vec<f64>>,
    /// Flap/twist coupling `[k][j]`.
    pub BAlpha: Vec<Vec<f64>>,
    /// Flap / edge mass inertia per unit length (kg m) `[k][j]`.
    pub InerBFlp: Vec<Vec<f64>>,
    pub InerBEdg: Vec<Vec<f64>>,
    /// Reference-axis offsets (m) `[k][j]`, j in `0..=TipNode`.
    pub RefAxisxb: Vec<Vec<f64>>,
    pub RefAxisyb: Vec<Vec<f64>>,
    /// Mass-centre and elastic-axis offsets (m) `[k][j]`.
    pub cgOffBFlp: Vec<Vec<f64>>,
    pub cgOffBEdg: Vec<Vec<f64>>,
    pub EAOffBFlp: Vec<Vec<f64>>,
    pub EAOffBEdg: Vec<Vec<f64>>,
    /// Structural damping ratios (%) `BldFDamp[k][mode]`, `BldEDamp[k][0]`.
    pub BldFDamp: Vec<[f64; 2]>,
    pub BldEDamp: Vec<[f64; 1]>,
    /// Flap modal stiffness tuners `FStTunr[k][mode]`.
    pub FStTunr: Vec<[f64; 2]>,
    /// Element masses `MassB * DRNodes` (kg) `[k][j]`.
    pub BElmntMass: Vec<Vec<f64>>,
    /// Distance from point S to the aerodynamic centre along n1 / n2 (m) `[k][j]`.
    pub rSAerCenn1: Vec<Vec<f64>>,
    pub rSAerCenn2: Vec<Vec<f64>>,
    /// Generalized flap mass `MBF[k][i][l]` (diagonal only, tip mass included).
    pub MBF: Vec<[[f64; 2]; 2]>,
    /// Generalized edge mass `MBE[k][0][0]`.
    pub MBE: Vec<[[f64; 1]; 1]>,
    /// Generalized flap / edge stiffness `KBF[k][i][l]`, `KBE[k][0][0]` (tuners applied).
    pub KBF: Vec<[[f64; 2]; 2]>,
    pub KBE: Vec<[[f64; 1]; 1]>,
    /// Centrifugal parts of the generalized stiffness at the initial RotSpeed (diagonal).
    pub KBFCent: Vec<[[f64; 2]; 2]>,
    pub KBECent: Vec<[[f64; 1]; 1]>,
    /// Generalized flap / edge damping `CBF[k][i][l]`, `CBE[k][0][0]`.
    pub CBF: Vec<[[f64; 2]; 2]>,
    pub CBE: Vec<[[f64; 1]; 1]>,
    /// Twisted shape functions `TwistedSF[k][i][l][j][d]`: i = 0 Phi (along xb), 1 Psi
    /// (along yb); l = 0 flap 1, 1 flap 2, 2 edge 1 (FAST's order); j in `0..=TipNode`;
    /// d = derivative 0..=2.
    pub TwistedSF: Vec<[[Vec<[f64; 3]>; 3]; 2]>,
    /// Axial-reduction terms `AxRedBld[k][i][l][j]`, i, l over (flap 1, flap 2, edge 1),
    /// j in `0..=TipNode`.
    pub AxRedBld: Vec<[[Vec<f64>; 3]; 3]>,
    /// CurveFAST blade-file extension per blade (`None`: a FAST v7 blade file).
    pub CurveExt: Vec<Option<crate::fem::ext::CurveExt>>,
    /// The CurveFAST blade description built from it (see [`super::curve`]); `None` for
    /// FAST v7 blade files, which then run exactly as FAST v7 runs them.
    pub Curve: Vec<Option<super::curve::CurveBlade>>,
}

/// FAST module Tower.
#[derive(Debug, Clone, Default)]
pub struct Tower {
    /// Number of tower analysis nodes.
    pub TwrNodes: usize,
    /// 0-based index of the tower-top entry (`== TwrNodes`).
    pub TTopNode: usize,
    /// Number of input stations of the tower file.
    pub NTwInpSt: usize,
    /// Flexible tower length `TowerHt + TwrDraft - TwrRBHt` (m).
    pub TwrFlexL: f64,
    /// Node heights above the rigid base (m), their normalised values, element lengths.
    pub HNodes: Vec<f64>,
    pub HNodesNorm: Vec<f64>,
    pub DHNodes: Vec<f64>,
    /// Interpolated mass density (kg/m), AdjTwMa applied.
    pub MassT: Vec<f64>,
    /// Interpolated stiffnesses: fore-aft, side-to-side (Adj applied), torsion, extension.
    pub StiffTFA: Vec<f64>,
    pub StiffTSS: Vec<f64>,
    pub StiffTGJ: Vec<f64>,
    pub StiffTEA: Vec<f64>,
    /// Interpolated mass inertias per unit length and mass-centre offsets.
    pub InerTFA: Vec<f64>,
    pub InerTSS: Vec<f64>,
    pub cgOffTFA: Vec<f64>,
    pub cgOffTSS: Vec<f64>,
    /// Morison coefficients and diameter per node (monopile feature; zero onshore).
    pub DiamT: Vec<f64>,
    pub CAT: Vec<f64>,
    pub CDT: Vec<f64>,
    pub TwrDiam: f64,
    pub TwrCA: f64,
    pub TwrCD: f64,
    /// Tower loading model (0 none, 1 user, 2 monopile).
    pub TwrLdMod: i32,
    /// Structural damping ratios (%) and modal stiffness tuners, per mode.
    pub TwrFADmp: [f64; 2],
    pub TwrSSDmp: [f64; 2],
    pub FAStTunr: [f64; 2],
    pub SSStTunr: [f64; 2],
    /// Element masses `MassT * DHNodes` (kg).
    pub TElmntMass: Vec<f64>,
    /// Tower shape functions `TwrFASF[mode][j][d]`, j in `0..=TTopNode`, d derivative 0..=2.
    pub TwrFASF: [Vec<[f64; 3]>; 2],
    pub TwrSSSF: [Vec<[f64; 3]>; 2],
    /// Axial-reduction terms `AxRedTFA[i][l][j]`, j in `0..=TTopNode`.
    pub AxRedTFA: [[Vec<f64>; 2]; 2],
    pub AxRedTSS: [[Vec<f64>; 2]; 2],
    /// Generalized masses (diagonal, tower-top mass included) and gravitational stiffness
    /// (diagonal).
    pub MTFA: [[f64; 2]; 2],
    pub MTSS: [[f64; 2]; 2],
    pub KTFAGrav: [[f64; 2]; 2],
    pub KTSSGrav: [[f64; 2]; 2],
    /// Generalized stiffness (tuners applied) and damping.
    pub KTFA: [[f64; 2]; 2],
    pub KTSS: [[f64; 2]; 2],
    pub CTFA: [[f64; 2]; 2],
    pub CTSS: [[f64; 2]; 2],
}

/// FAST module TurbConf: geometry (m, rad) and its sines and cosines.
#[derive(Debug, Clone, Default)]
#[rustfmt::skip]
pub struct TurbConf {
    pub NumBl: usize,
    pub TipRad: f64, pub HubRad: f64,
    /// Precone per blade (rad) and its cosine / sine.
    pub PreCone: Vec<f64>, pub CosPreC: Vec<f64>, pub SinPreC: Vec<f64>,
    /// Average tip radius normal to the shaft and rotor swept area.
    pub AvgNrmTpRd: f64, pub ProjArea: f64,
    /// Azimuth of blade 1 when it points up (deg, kept in degrees as FAST does).
    pub AzimB1Up: f64,
    pub UndSling: f64, pub HubCM: f64, pub OverHang: f64,
    pub NacCMxn: f64, pub NacCMyn: f64, pub NacCMzn: f64,
    pub TowerHt: f64, pub Twr2Shft: f64, pub TwrRBHt: f64, pub TwrDraft: f64,
    pub PtfmCM: f64, pub PtfmRef: f64,
    /// Shaft tilt (rad) and its cosine / sine; shaft skew (rad, furling decks).
    pub ShftTilt: f64, pub CShftTilt: f64, pub SShftTilt: f64,
    pub ShftSkew: f64, pub CShftSkew: f64, pub SShftSkew: f64,
    /// Delta-3 (rad) and its cosine / sine (2-bladed).
    pub Delta3: f64, pub CosDel3: f64, pub SinDel3: f64,
    /// FAST hub height `TowerHt + Twr2Shft + OverHang*sin(ShftTilt)` (m).
    pub FASTHH: f64,
    /// `TowerHt + PtfmRef` and the zt-component of rZT0 `TwrRBHt + PtfmRef - TwrDraft`.
    pub RefTwrHt: f64, pub rZT0zt: f64, pub rZYzt: f64,
    /// Element of the blade used for `PSpnElN`-style outputs (0-based; FAST default 1).
    pub PSpnElN: usize,
    pub Yaw2Shft: f64,
    pub RFrlPntxn: f64, pub RFrlPntyn: f64, pub RFrlPntzn: f64,
    pub RFrlCMxn: f64, pub RFrlCMyn: f64, pub RFrlCMzn: f64,
    pub RFrlSkew: f64, pub RFrlTilt: f64,
    pub CRFrlSkew: f64, pub SRFrlSkew: f64, pub CRFrlTilt: f64, pub SRFrlTilt: f64,
    pub CRFrlSkw2: f64, pub SRFrlSkw2: f64, pub CSRFrlSkw: f64,
    pub CRFrlTlt2: f64, pub SRFrlTlt2: f64, pub CSRFrlTlt: f64,
    pub TFrlPntxn: f64, pub TFrlPntyn: f64, pub TFrlPntzn: f64,
    pub TFrlSkew: f64, pub TFrlTilt: f64,
    pub CTFrlSkew: f64, pub STFrlSkew: f64, pub CTFrlTilt: f64, pub STFrlTilt: f64,
    pub CTFrlSkw2: f64, pub STFrlSkw2: f64, pub CSTFrlSkw: f64,
    pub CTFrlTlt2: f64, pub STFrlTlt2: f64, pub CSTFrlTlt: f64,
    pub BoomCMxn: f64, pub BoomCMyn: f64, pub BoomCMzn: f64,
    pub TFinCMxn: f64, pub TFinCMyn: f64, pub TFinCMzn: f64,
    pub TFinCPxn: f64, pub TFinCPyn: f64, pub TFinCPzn: f64,
    pub TFinSkew: f64, pub TFinTilt: f64, pub TFinBank: f64,
    pub CTFinSkew: f64, pub STFinSkew: f64, pub CTFinTilt: f64, pub STFinTilt: f64,
    pub CTFinBank: f64, pub STFinBank: f64,
    /// Vectors between furl points and mass centres (m), in the nacelle system.
    pub rWIxn: f64, pub rWIyn: f64, pub rWIzn: f64,
    pub rWJxn: f64, pub rWJyn: f64, pub rWJzn: f64,
    pub rWKxn: f64, pub rWKyn: f64, pub rWKzn: f64,
    pub rVDxn: f64, pub rVDyn: f64, pub rVDzn: f64,
    pub rVPxn: f64, pub rVPyn: f64, pub rVPzn: f64,
    pub rVIMUxn: f64, pub rVIMUyn: f64, pub rVIMUzn: f64,
}

/// FAST module MassInert (kg, kg m^2, m).
#[derive(Debug, Clone, Default)]
#[rustfmt::skip]
pub struct MassInert {
    pub YawBrMass: f64, pub NacMass: f64, pub HubMass: f64,
    /// Tip-brake masses per blade.
    pub TipMass: Vec<f64>,
    pub NacYIner: f64, pub GenIner: f64, pub HubIner: f64,
    pub PtfmMass: f64, pub PtfmRIner: f64, pub PtfmPIner: f64, pub PtfmYIner: f64,
    pub RFrlMass: f64, pub BoomMass: f64, pub TFinMass: f64,
    pub RFrlIner: f64, pub TFrlIner: f64,
    /// Derived inertias (Coeff).
    pub Nacd2Iner: f64, pub Hubg1Iner: f64, pub Hubg2Iner: f64,
    pub RrfaIner: f64, pub AtfaIner: f64,
    /// Blade integrals per blade: mass, first / second mass moment about the root, CM radius.
    pub BldMass: Vec<f64>, pub FirstMom: Vec<f64>, pub SecondMom: Vec<f64>, pub BldCG: Vec<f64>,
    /// Rotor mass and inertia about the shaft, tower, tower-top, turbine and total masses.
    pub RotMass: f64, pub RotIner: f64,
    pub TwrMass: f64, pub TwrTpMass: f64, pub TurbMass: f64, pub TotalMass: f64,
}

/// FAST module DriveTrain (parameters only; SI units, speeds in rad/s).
#[derive(Debug, Clone, Default)]
#[rustfmt::skip]
pub struct DriveTrain {
    /// Gearbox efficiency and generator efficiency as fractions (FAST converts from %).
    pub GBoxEff: f64, pub GenEff: f64,
    pub GBRatio: f64, pub GBRevers: bool,
    /// -1 when the gearbox reverses, else +1 (Coeff).
    pub GenDir: i32,
    pub HSSBrTqF: f64, pub HSSBrDT: f64,
    pub DTTorSpr: f64, pub DTTorDmp: f64,
    pub SIG_SlPc: f64, pub SIG_SySp: f64, pub SIG_RtTq: f64, pub SIG_PORt: f64,
    pub SIG_RtSp: f64, pub SIG_POSl: f64, pub SIG_POTq: f64, pub SIG_Slop: f64,
    pub TEC_Freq: f64, pub TEC_NPol: i32,
    pub TEC_SRes: f64, pub TEC_RRes: f64, pub TEC_VLL: f64,
    pub TEC_SLR: f64, pub TEC_RLR: f64, pub TEC_MR: f64,
    pub TEC_Re1: f64, pub TEC_Xe1: f64, pub TEC_V1a: f64, pub TEC_SySp: f64,
    pub TEC_K1: f64, pub TEC_K2: f64, pub TEC_A0: f64,
    pub TEC_C0: f64, pub TEC_C1: f64, pub TEC_C2: f64,
}

/// FAST module Modes: shape coefficients (index p is the coefficient of `x^(p+2)`) and
/// natural frequencies (Hz).
#[derive(Debug, Clone)]
pub struct Modes {
    pub BldFl1Sh: Vec<[f64; NCoef]>,
    pub BldFl2Sh: Vec<[f64; NCoef]>,
    pub BldEdgSh: Vec<[f64; NCoef]>,
    pub TwFAM1Sh: [f64; NCoef],
    pub TwFAM2Sh: [f64; NCoef],
    pub TwSSM1Sh: [f64; NCoef],
    pub TwSSM2Sh: [f64; NCoef],
    pub CalcBModes: Vec<bool>,
    pub CalcTMode: bool,
    /// Blade flap frequencies `FreqBF[k][mode][c]`: c = 0 without centrifugal stiffening
    /// or tip mass, 1 with tip mass, 2 with both (at the initial RotSpeed).
    pub FreqBF: Vec<[[f64; 3]; 2]>,
    /// Blade edge frequencies `FreqBE[k][0][c]`, as FreqBF.
    pub FreqBE: Vec<[[f64; 3]; 1]>,
    /// Tower frequencies `FreqTFA[mode][c]`: c = 0 without gravity or tower-top mass,
    /// 1 with both.
    pub FreqTFA: [[f64; 2]; 2],
    pub FreqTSS: [[f64; 2]; 2],
    /// The blade mode shapes the model uses (FAST polynomials for FAST decks).
    pub BladeShapes: Arc<dyn BladeModeShapes>,
}

/// FAST module Features: DOF switches and computation switches.
#[derive(Debug, Clone, Default)]
#[rustfmt::skip]
pub struct Features {
    pub FlapDOF1: bool, pub FlapDOF2: bool, pub EdgeDOF: bool, pub TeetDOF: bool,
    pub DrTrDOF: bool, pub GenDOF: bool, pub YawDOF: bool,
    pub TwFADOF1: bool, pub TwFADOF2: bool, pub TwSSDOF1: bool, pub TwSSDOF2: bool,
    pub RFrlDOF: bool, pub TFrlDOF: bool,
    pub PtfmSgDOF: bool, pub PtfmSwDOF: bool, pub PtfmHvDOF: bool,
    pub PtfmRDOF: bool, pub PtfmPDOF: bool, pub PtfmYDOF: bool,
    /// CurveFAST blade torsion DOF; always false for FAST v7 decks.
    pub TorsDOF: bool,
    pub CompAero: bool, pub CompNoise: bool, pub CompHydro: bool,
}

/// FAST module TurbCont: controller and event parameters (rad, rad/s, s, N m).
#[derive(Debug, Clone, Default)]
#[rustfmt::skip]
pub struct TurbCont {
    pub YCMode: i32, pub TYCOn: f64, pub PCMode: i32, pub TPCOn: f64,
    pub VSContrl: i32,
    /// Simple VS control: rated generator speed (rad/s), rated torque, region-2 constant
    /// (N m/(rad/s)^2), slip (%), and the derived synchronous speed, slope and transition.
    pub VS_RtGnSp: f64, pub VS_RtTq: f64, pub VS_Rgn2K: f64, pub VS_SlPc: f64,
    pub VS_SySp: f64, pub VS_Slope: f64, pub VS_TrGnSp: f64,
    pub GenModel: i32, pub GenTiStr: bool, pub GenTiStp: bool,
    /// Generator-on speed (rad/s), on / off times.
    pub SpdGenOn: f64, pub TimGenOn: f64, pub TimGenOf: f64,
    pub HSSBrMode: i32, pub THSSBrDp: f64, pub THSSBrFl: f64, pub TiDynBrk: f64,
    /// Tip-brake deploy times and speeds (rad/s) per blade; full-deployment times.
    pub TTpBrDp: Vec<f64>, pub TBDepISp: Vec<f64>, pub TTpBrFl: Vec<f64>,
    pub TYawManS: f64, pub TYawManE: f64, pub NacYawF: f64,
    pub TPitManS: Vec<f64>, pub TPitManE: Vec<f64>,
    /// Initial pitch (rad) per blade (FAST `BlPitch` after Input()) and final pitch of the
    /// override maneuvers (rad).
    pub BlPitch: Vec<f64>, pub BlPitchF: Vec<f64>,
}

/// FAST module NacelleYaw.
#[derive(Debug, Clone, Default)]
pub struct NacelleYaw {
    pub YawSpr: f64,
    pub YawDamp: f64,
    /// Neutral yaw (rad) and yaw rate (rad/s).
    pub YawNeut: f64,
    pub YawRateNeut: f64,
}

/// FAST module RotorFurling (angles in rad).
#[derive(Debug, Clone, Default)]
#[rustfmt::skip]
pub struct RotorFurling {
    pub RFrlMod: i32,
    pub RFrlSpr: f64, pub RFrlDmp: f64, pub RFrlCDmp: f64,
    pub RFrlUSSP: f64, pub RFrlDSSP: f64, pub RFrlUSSpr: f64, pub RFrlDSSpr: f64,
    pub RFrlUSDP: f64, pub RFrlDSDP: f64, pub RFrlUSDmp: f64, pub RFrlDSDmp: f64,
}

/// FAST module TailFurling (angles in rad).
#[derive(Debug, Clone, Default)]
#[rustfmt::skip]
pub struct TailFurling {
    pub TFrlMod: i32,
    pub TFrlSpr: f64, pub TFrlDmp: f64, pub TFrlCDmp: f64,
    pub TFrlUSSP: f64, pub TFrlDSSP: f64, pub TFrlUSSpr: f64, pub TFrlDSSpr: f64,
    pub TFrlUSDP: f64, pub TFrlDSDP: f64, pub TFrlUSDmp: f64, pub TFrlDSDmp: f64,
}

/// FAST module TeeterVars (angles in rad; zero for 3-bladed rotors).
#[derive(Debug, Clone, Default)]
#[rustfmt::skip]
pub struct TeeterVars {
    pub TeetMod: i32,
    pub TeetDmpP: f64, pub TeetDmp: f64, pub TeetCDmp: f64,
    pub TeetSStP: f64, pub TeetHStP: f64, pub TeetSSSp: f64, pub TeetHSSp: f64,
}

/// FAST module TipBrakes.
#[derive(Debug, Clone, Default)]
pub struct TipBrakes {
    pub TBDrConN: f64,
    pub TBDrConD: f64,
    pub TpBrDT: f64,
}

/// FAST module Platform (the parameters an onshore / rigid model uses).
#[derive(Debug, Clone, Default)]
pub struct Platform {
    /// Platform loading model (0 none, 1 user-defined PtfmLoading).
    pub PtfmLdMod: i32,
}

/// FAST module EnvCond.
#[derive(Debug, Clone, Default)]
pub struct EnvCond {
    /// Gravitational acceleration (m/s^2).
    pub Gravity: f64,
    /// Air density (kg/m^3), from the AeroDyn file.
    pub AirDens: f64,
    pub WtrDens: f64,
    pub WtrDpth: f64,
}

/// FAST module InitCond: initial conditions as Input() leaves them.
#[derive(Debug, Clone, Default)]
#[rustfmt::skip]
pub struct InitCond {
    pub OoPDefl: f64, pub IPDefl: f64,
    /// Teeter (rad), blade-1 azimuth (deg, kept in degrees as FAST does), rotor speed (rad/s),
    /// nacelle yaw (rad).
    pub TeetDefl: f64, pub Azimuth: f64, pub RotSpeed: f64, pub NacYaw: f64,
    pub TTDspFA: f64, pub TTDspSS: f64,
    /// Rotor / tail furl (rad).
    pub RotFurl: f64, pub TailFurl: f64,
    /// Platform displacements (m, rad).
    pub PtfmSurge: f64, pub PtfmSway: f64, pub PtfmHeave: f64,
    pub PtfmRoll: f64, pub PtfmPitch: f64, pub PtfmYaw: f64,
    /// Initial pitch per blade (rad).
    pub BlPitchInit: Vec<f64>,
    /// Initial generator-azimuth DOF `(Azimuth - AzimB1Up + 270) mod 360` in rad.
    pub QAzimInit: f64,
}

/// FAST module SimCont (the parameters).
#[derive(Debug, Clone, Default)]
pub struct SimCont {
    pub TMax: f64,
    pub DT: f64,
    pub DT24: f64,
    /// AeroDyn's DTAero (s), which FAST reports in the summary.
    pub DTAero: f64,
}

/// FAST module TailAero (parameters).
#[derive(Debug, Clone, Default)]
pub struct TailAero {
    pub TFinMod: i32,
    /// Tail-fin airfoil number (1-based, as in the deck).
    pub TFinNFoil: usize,
    pub TFinArea: f64,
    pub SQRTTFinA: f64,
    pub SubAxInd: bool,
}

/// FAST module Constants (the non-parameter one).
#[derive(Debug, Clone, Default)]
pub struct Constants {
    /// `2 pi / NumBl`.
    pub TwoPiNB: f64,
}

/// FAST module General: analysis switches, title, file names.
#[derive(Debug, Clone, Default)]
pub struct General {
    pub ADAMSPrep: i32,
    pub AnalMode: i32,
    pub PtfmModel: i32,
    pub Furling: bool,
    pub SumPrint: bool,
    /// The deck title (line 2 of the primary file).
    pub FTitle: String,
}

/// FAST module Output: parameters CalcOuts and the writers read.
#[derive(Debug, Clone, Default)]
#[rustfmt::skip]
pub struct OutputParams {
    pub NcIMUxn: f64, pub NcIMUyn: f64, pub NcIMUzn: f64,
    pub ShftGagL: f64,
    /// Gauge nodes, 0-based analysis-node indices.
    pub TwrGagNd: Vec<usize>, pub BldGagNd: Vec<usize>,
    pub NTwGages: usize, pub NBlGages: usize,
    pub TStart: f64, pub DecFact: usize, pub SttsTime: f64,
    pub TabDelim: bool, pub OutFmt: String,
    /// Requested channels, as written in the deck (signs and case kept).
    pub OutList: Vec<String>,
}
