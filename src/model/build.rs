//! Building the [`Turbine`]: the derived quantities of FAST_IO.f90 Input() (after the
//! reads), Set_FAST_Params (AeroCalc.f90: the blade nodes from AeroDyn), InterpBld /
//! InterpTwr, the DOF flags of Initialize, and Coeff.
//!
//! [`Turbine::from_deck`] copies the deck's inputs into a blank turbine, converting units
//! where Input() converts them (degrees to radians, rpm to rad/s, % to fractions), then
//! [`Turbine::complete`] computes everything FAST derives from them.

#![allow(non_snake_case, non_upper_case_globals)]

use std::f64::consts::PI;
use std::sync::Arc;

use super::coeff::coeff;
use super::dofs::*;
use super::interp::{InterpBld, InterpTwr, BladeStations, TowerStations};
use super::modes::{PolynomialModeShapes, NCoef};
use super::params::*;
use super::Turbine;

/// What the AeroDyn input file contributes to the structural model (Set_FAST_Params).
#[derive(Debug, Clone, Default)]
pub struct AeroNodes {
    /// Element radii measured from the rotor centre (AeroDyn RElm / the `RNodes` column), m.
    pub RElm: Vec<f64>,
    /// Aerodynamic twist per element (rad).
    pub Twist: Vec<f64>,
    /// Chord per element (m).
    pub Chord: Vec<f64>,
    /// Air density (kg/m^3).
    pub AirDens: f64,
    /// Aerodynamic time step (s).
    pub DTAero: f64,
}

impl Turbine {
    /// A turbine with `num_bl` blades and every parameter zero (FAST's module defaults where
    /// they are not zero: the furl/tail cosines 1, PSpnElN the first element).
    pub fn blank(num_bl: usize) -> Turbine {
        let conf = TurbConf {
            NumBl: num_bl,
            CosDel3: 1.0,
            CRFrlSkew: 1.0,
            CRFrlSkw2: 1.0,
            CRFrlTilt: 1.0,
            CRFrlTlt2: 1.0,
            CShftSkew: 1.0,
            CTFinBank: 1.0,
            CTFinSkew: 1.0,
            CTFinTilt: 1.0,
            CTFrlSkew: 1.0,
            CTFrlSkw2: 1.0,
            CTFrlTilt: 1.0,
            CTFrlTlt2: 1.0,
            ..Default::default()
        };
        let modes = Modes {
            BldFl1Sh: vec![[0.0; NCoef]; num_bl],
            BldFl2Sh: vec![[0.0; NCoef]; num_bl],
            BldEdgSh: vec![[0.0; NCoef]; num_bl],
            TwFAM1Sh: [0.0; NCoef],
            TwFAM2Sh: [0.0; NCoef],
            TwSSM1Sh: [0.0; NCoef],
            TwSSM2Sh: [0.0; NCoef],
            CalcBModes: vec![false; num_bl],
            CalcTMode: false,
            FreqBF: Vec::new(),
            FreqBE: Vec::new(),
            FreqTFA: [[0.0; 2]; 2],
            FreqTSS: [[0.0; 2]; 2],
            BladeShapes: Arc::new(PolynomialModeShapes {
                BldFlexL: 0.0,
                BldFl1Sh: Vec::new(),
                BldFl2Sh: Vec::new(),
                BldEdgSh: Vec::new(),
            }),
        };
        Turbine {
            general: General::default(),
            features: Features::default(),
            conf,
            mass: MassInert { TipMass: vec![0.0; num_bl], ..Default::default() },
            drivetrain: DriveTrain::default(),
            blades: Blades::default(),
            tower: Tower::default(),
            modes,
            dofs: DOFs::new(num_bl),
            cont: TurbCont::default(),
            yaw: NacelleYaw::default(),
            rfurl: RotorFurling::default(),
            tfurl: TailFurling::default(),
            teeter: TeeterVars::default(),
            tipbrakes: TipBrakes::default(),
            platform: Platform::default(),
            env: EnvCond::default(),
            init: InitCond::default(),
            sim: SimCont::default(),
            tailaero: TailAero::default(),
            constants: Constants::default(),
            output: OutputParams::default(),
            aerodyn: None,
        }
    }

    /// Computes everything Input() and Coeff derive from the inputs already stored in `self`
    /// (in FAST's post-Input units): `blades[k]` are the station tables of blade k's file,
    /// `tower` the tower file's, `aero` the AeroDyn blade discretisation.
    pub fn complete(
        &mut self,
        blades: &[BladeStations],
        tower: &TowerStations,
        aero: &AeroNodes,
    ) -> crate::Result<()> {
        let nb = self.conf.NumBl;
        if nb != 2 && nb != 3 {
            return Err(crate::Error::Unsupported(format!("NumBl = {nb} (FAST models 2 or 3 blades)")));
        }
        if blades.len() != nb {
            return Err(crate::Error::Unsupported(format!(
                "{} blade property tables for {nb} blades",
                blades.len()
            )));
        }
        if self.features.TorsDOF {
            if let Some(k) = (0..nb).find(|&k| self.blades.CurveExt.get(k).is_none_or(|e| e.is_none())) {
                return Err(crate::Error::Unsupported(format!(
                    "TorsDOF = True needs the torsion mode of a CurveFAST blade file (section BLADE TORSION AND \
                     FINITE-ELEMENT MODE SHAPES, written by curvefem); the file of blade {} has none",
                    k + 1
                )));
            }
        }
        self.derive_input();

        // --- tower at its analysis nodes
        let tw = &mut self.tower;
        tw.TTopNode = tw.TwrNodes;
        tw.NTwInpSt = tower.HtFract.len();
        let it = InterpTwr(tw.TwrNodes, tw.TwrFlexL, tower);
        tw.DHNodes = it.DHNodes;
        tw.HNodes = it.HNodes;
        tw.HNodesNorm = it.HNodesNorm;
        tw.MassT = it.MassT;
        tw.StiffTFA = it.StiffTFA;
        tw.StiffTSS = it.StiffTSS;
        tw.StiffTGJ = it.StiffTGJ;
        tw.StiffTEA = it.StiffTEA;
        tw.InerTFA = it.InerTFA;
        tw.InerTSS = it.InerTSS;
        tw.cgOffTFA = it.cgOffTFA;
        tw.cgOffTSS = it.cgOffTSS;
        tw.DiamT = vec![tw.TwrDiam; tw.TwrNodes];
        tw.CAT = vec![tw.TwrCA; tw.TwrNodes];
        tw.CDT = vec![tw.TwrCD; tw.TwrNodes];

        // --- blade nodes from AeroDyn (Set_FAST_Params): FAST rebuilds the element lengths
        // from the node radii (ignoring AeroDyn's DR) and makes the radii relative to the root
        let HubRad = self.conf.HubRad;
        let b = &mut self.blades;
        b.BldNodes = aero.RElm.len();
        b.TipNode = b.BldNodes;
        let nn = b.BldNodes;
        let rnodes: Vec<f64> = aero.RElm.clone();
        let mut dr = vec![0.0; nn];
        for j in 0..nn {
            dr[j] = if j == 0 {
                2.0 * (rnodes[0] - HubRad)
            } else {
                2.0 * (rnodes[j] - rnodes[j - 1]) - dr[j - 1]
            };
        }
        b.DRNodes = dr;
        b.Chord = aero.Chord.clone();
        b.CAeroTwst = aero.Twist.iter().map(|a| a.cos()).collect();
        b.SAeroTwst = aero.Twist.iter().map(|a| a.sin()).collect();
        b.AeroTwst = b.SAeroTwst.iter().zip(&b.CAeroTwst).map(|(s, c)| s.atan2(*c)).collect();
        b.RNodes = rnodes.iter().map(|r| r - HubRad).collect();
        b.RNodesNorm = b.RNodes.iter().map(|r| r / b.BldFlexL).collect();
        self.env.AirDens = aero.AirDens;
        self.sim.DTAero = aero.DTAero;

        // --- blade properties at the nodes
        b.NBlInpSt = blades[0].BlFract.len();
        let z = || vec![Vec::<f64>::new(); nb];
        (b.AeroCent, b.ThetaS, b.CThetaS, b.SThetaS) = (z(), z(), z(), z());
        (b.MassB, b.StiffBF, b.StiffBE, b.StiffBGJ, b.StiffBEA) = (z(), z(), z(), z(), z());
        (b.BAlpha, b.InerBFlp, b.InerBEdg, b.RefAxisxb, b.RefAxisyb) = (z(), z(), z(), z(), z());
        (b.cgOffBFlp, b.cgOffBEdg, b.EAOffBFlp, b.EAOffBEdg) = (z(), z(), z(), z());
        for (k, st) in blades.iter().enumerate() {
            let ib = InterpBld(&b.RNodesNorm, st);
            b.ThetaS[k] = ib.ThetaS;
            b.CThetaS[k] = b.ThetaS[k].iter().map(|a| a.cos()).collect();
            b.SThetaS[k] = b.ThetaS[k].iter().map(|a| a.sin()).collect();
            b.AeroCent[k] = ib.AeroCent;
            b.MassB[k] = ib.MassB;
            b.StiffBF[k] = ib.StiffBF;
            b.StiffBE[k] = ib.StiffBE;
            b.StiffBGJ[k] = ib.StiffBGJ;
            b.StiffBEA[k] = ib.StiffBEA;
            b.BAlpha[k] = ib.BAlpha;
            b.InerBFlp[k] = ib.InerBFlp;
            b.InerBEdg[k] = ib.InerBEdg;
            b.RefAxisxb[k] = ib.RefAxisxb;
            b.RefAxisyb[k] = ib.RefAxisyb;
            b.cgOffBFlp[k] = ib.cgOffBFlp;
            b.cgOffBEdg[k] = ib.cgOffBEdg;
            b.EAOffBFlp[k] = ib.EAOffBFlp;
            b.EAOffBEdg[k] = ib.EAOffBEdg;
        }
        // CurveFAST SwpMassCor (remark under eq. 3.24): the node mass carries the length of
        // the swept or curved reference axis over the element, not just DRNodes
        for k in 0..nb {
            if self.blades.CurveExt.get(k).is_some_and(|e| e.as_ref().is_some_and(|e| e.SwpMassCor)) {
                let root = [blades[k].PrecrvRef.first().copied().unwrap_or(0.0), blades[k].PreswpRef.first().copied().unwrap_or(0.0)];
                let (_, slope) = self.ref_axis(k, root);
                let b = &mut self.blades;
                for j in 0..b.BldNodes {
                    b.MassB[k][j] *= super::curve::swept_length_factor(slope[j]);
                }
            }
        }
        let b = &mut self.blades;
        self.modes.BladeShapes = Arc::new(PolynomialModeShapes {
            BldFlexL: b.BldFlexL,
            BldFl1Sh: self.modes.BldFl1Sh.clone(),
            BldFl2Sh: self.modes.BldFl2Sh.clone(),
            BldEdgSh: self.modes.BldEdgSh.clone(),
        });

        self.set_dof_flags();
        coeff(self)
    }

    /// The scalar derivations of Input() (after unit conversion).
    fn derive_input(&mut self) {
        let c = &mut self.conf;
        let nb = c.NumBl;
        self.sim.DT24 = self.sim.DT / 24.0;
        c.rZT0zt = c.TwrRBHt + c.PtfmRef - c.TwrDraft;
        c.RefTwrHt = c.TowerHt + c.PtfmRef;
        c.rZYzt = c.PtfmRef - c.PtfmCM;
        self.tower.TwrFlexL = c.TowerHt + c.TwrDraft - c.TwrRBHt;
        self.blades.BldFlexL = c.TipRad - c.HubRad;
        self.constants.TwoPiNB = 2.0 * PI / nb as f64;
        c.CShftTilt = c.ShftTilt.cos();
        c.SShftTilt = c.ShftTilt.sin();
        c.FASTHH = c.TowerHt + c.Twr2Shft + c.OverHang * c.SShftTilt;

        if self.general.Furling {
            c.CShftSkew = c.ShftSkew.cos();
            c.SShftSkew = c.ShftSkew.sin();
            c.CTFinSkew = c.TFinSkew.cos();
            c.STFinSkew = c.TFinSkew.sin();
            c.CTFinTilt = c.TFinTilt.cos();
            c.STFinTilt = c.TFinTilt.sin();
            c.CTFinBank = c.TFinBank.cos();
            c.STFinBank = c.TFinBank.sin();
            c.CRFrlSkew = c.RFrlSkew.cos();
            c.SRFrlSkew = c.RFrlSkew.sin();
            c.CRFrlTilt = c.RFrlTilt.cos();
            c.SRFrlTilt = c.RFrlTilt.sin();
            c.CTFrlSkew = c.TFrlSkew.cos();
            c.STFrlSkew = c.TFrlSkew.sin();
            c.CTFrlTilt = c.TFrlTilt.cos();
            c.STFrlTilt = c.TFrlTilt.sin();
            c.CRFrlSkw2 = c.CRFrlSkew * c.CRFrlSkew;
            c.SRFrlSkw2 = c.SRFrlSkew * c.SRFrlSkew;
            c.CSRFrlSkw = c.CRFrlSkew * c.SRFrlSkew;
            c.CRFrlTlt2 = c.CRFrlTilt * c.CRFrlTilt;
            c.SRFrlTlt2 = c.SRFrlTilt * c.SRFrlTilt;
            c.CSRFrlTlt = c.CRFrlTilt * c.SRFrlTilt;
            c.CTFrlSkw2 = c.CTFrlSkew * c.CTFrlSkew;
            c.STFrlSkw2 = c.STFrlSkew * c.STFrlSkew;
            c.CSTFrlSkw = c.CTFrlSkew * c.STFrlSkew;
            c.CTFrlTlt2 = c.CTFrlTilt * c.CTFrlTilt;
            c.STFrlTlt2 = c.STFrlTilt * c.STFrlTilt;
            c.CSTFrlTlt = c.CTFrlTilt * c.STFrlTilt;
            c.rWIxn = c.BoomCMxn - c.TFrlPntxn;
            c.rWIyn = c.BoomCMyn - c.TFrlPntyn;
            c.rWIzn = c.BoomCMzn - c.TFrlPntzn;
            c.rWJxn = c.TFinCMxn - c.TFrlPntxn;
            c.rWJyn = c.TFinCMyn - c.TFrlPntyn;
            c.rWJzn = c.TFinCMzn - c.TFrlPntzn;
            c.rWKxn = c.TFinCPxn - c.TFrlPntxn;
            c.rWKyn = c.TFinCPyn - c.TFrlPntyn;
            c.rWKzn = c.TFinCPzn - c.TFrlPntzn;
            c.rVDxn = c.RFrlCMxn - c.RFrlPntxn;
            c.rVDyn = c.RFrlCMyn - c.RFrlPntyn;
            c.rVDzn = c.RFrlCMzn - c.RFrlPntzn;
            c.rVPxn = -c.RFrlPntxn;
            c.rVPyn = c.Yaw2Shft - c.RFrlPntyn;
            self.tailaero.SQRTTFinA = self.tailaero.TFinArea.sqrt();
        }
        // these hold for non-furling machines too (furl points are then zero)
        c.rVPzn = c.Twr2Shft - c.RFrlPntzn;
        let o = &self.output;
        c.rVIMUxn = o.NcIMUxn - c.RFrlPntxn;
        c.rVIMUyn = o.NcIMUyn - c.RFrlPntyn;
        c.rVIMUzn = o.NcIMUzn - c.RFrlPntzn;

        let tc = &mut self.cont;
        tc.THSSBrFl = tc.THSSBrDp + self.drivetrain.HSSBrDT;
        if tc.VSContrl == 1 {
            (tc.VS_SySp, tc.VS_Slope, tc.VS_TrGnSp) = vs_constants(tc.VS_RtGnSp, tc.VS_RtTq, tc.VS_Rgn2K, tc.VS_SlPc);
        } else if tc.GenModel == 1 {
            let d = &mut self.drivetrain;
            d.SIG_RtSp = d.SIG_SySp * (1.0 + 0.01 * d.SIG_SlPc);
            d.SIG_POSl = d.SIG_PORt * (d.SIG_RtSp - d.SIG_SySp);
            d.SIG_POTq = d.SIG_RtTq * d.SIG_PORt;
            d.SIG_Slop = d.SIG_RtTq / (d.SIG_RtSp - d.SIG_SySp);
        } else if tc.GenModel == 2 {
            self.drivetrain.derive_thevenin();
        }

        if nb == 2 {
            c.CosDel3 = c.Delta3.cos();
            c.SinDel3 = c.Delta3.sin();
        }
        self.init.BlPitchInit = tc.BlPitch.clone();
        tc.TTpBrFl = tc.TTpBrDp.iter().map(|t| t + self.tipbrakes.TpBrDT).collect();
        c.CosPreC = c.PreCone.iter().map(|p| p.cos()).collect();
        c.SinPreC = c.PreCone.iter().map(|p| p.sin()).collect();
        c.AvgNrmTpRd = c.TipRad * c.CosPreC.iter().sum::<f64>() / nb as f64;
        c.ProjArea = PI * c.AvgNrmTpRd.powi(2);

        // FAST's internal generator-azimuth DOF, zero when blade 1 is 270 deg past AzimB1Up
        // (FAST computes it in degrees, from the deck's degrees)
        let az = (self.init.Azimuth - c.AzimB1Up + 270.0 + 360.0) % 360.0;
        self.init.QAzimInit = az.to_radians();
    }

    /// The DOF switches of Initialize (`DOF_Flag` at start-up).
    fn set_dof_flags(&mut self) {
        let f = &self.features;
        let d = &mut self.dofs;
        let nb = self.conf.NumBl;
        let mut flag = vec![false; d.NDOF];
        for k in 0..nb {
            flag[d.DOF_BF[k][0]] = f.FlapDOF1;
            flag[d.DOF_BF[k][1]] = f.FlapDOF2;
            flag[d.DOF_BE[k][0]] = f.EdgeDOF;
            flag[d.DOF_BT[k][0]] = f.TorsDOF && self.blades.CurveExt.get(k).is_some_and(|e| e.is_some());
        }
        if nb == 2 {
            flag[DOF_Teet] = f.TeetDOF;
        }
        flag[DOF_DrTr] = f.DrTrDOF;
        flag[DOF_GeAz] = f.GenDOF;
        flag[DOF_RFrl] = f.RFrlDOF;
        flag[DOF_TFrl] = f.TFrlDOF;
        flag[DOF_Yaw] = f.YawDOF;
        flag[DOF_TFA1] = f.TwFADOF1;
        flag[DOF_TSS1] = f.TwSSDOF1;
        flag[DOF_TFA2] = f.TwFADOF2;
        flag[DOF_TSS2] = f.TwSSDOF2;
        flag[DOF_Sg] = f.PtfmSgDOF;
        flag[DOF_Sw] = f.PtfmSwDOF;
        flag[DOF_Hv] = f.PtfmHvDOF;
        flag[DOF_R] = f.PtfmRDOF;
        flag[DOF_P] = f.PtfmPDOF;
        flag[DOF_Y] = f.PtfmYDOF;
        d.DOF_Flag = flag;
    }
}

/// The simple variable-speed controller's derived constants (FAST_IO.f90 GetPrimary):
/// `(VS_SySp, VS_Slope, VS_TrGnSp)` from the rated speed and torque, the region-2 constant and
/// the slip percentage, in any consistent units. The one derivation: `control::params::SimpleVs`
/// uses it too.
#[allow(non_snake_case)]
pub fn vs_constants(VS_RtGnSp: f64, VS_RtTq: f64, VS_Rgn2K: f64, VS_SlPc: f64) -> (f64, f64, f64) {
    let VS_SySp = VS_RtGnSp / (1.0 + 0.01 * VS_SlPc);
    // FAST tests against the EPSILON of its REAL(4); the CertTest decks rely on it
    // (VS_SlPc = 9999.9E-9 means "no region 2 1/2"), so keep single precision's
    let eps = f32::EPSILON as f64;
    if VS_SlPc < eps.sqrt() {
        // no region 2 1/2: jump straight to rated
        return (VS_SySp, 9999.9, VS_RtGnSp);
    }
    let slope = VS_RtTq / (VS_RtGnSp - VS_SySp);
    let tr = if VS_Rgn2K.abs() < eps { VS_SySp } else { (slope - (slope * (slope - 4.0 * VS_Rgn2K * VS_SySp)).sqrt()) / (2.0 * VS_Rgn2K) };
    (VS_SySp, slope, tr)
}

impl super::params::DriveTrain {
    /// FAST_IO.f90 SetParameters: the Thevenin-equivalent constants of the induction generator
    /// (GenModel = 2) from the deck's TEC_* values. FAST writes `TEC_SRes*(TEC_MR**2)` for
    /// TEC_Re1; here it is `(TEC_SRes*TEC_MR)*TEC_MR`, the order the runs held by the byte guard
    /// were made with: the two roundings differ in the last bit of TEC_Re1 on Test06's values
    /// (Test02's and Test05's agree).
    pub fn derive_thevenin(&mut self) {
        let com = self.TEC_SRes * self.TEC_SRes + (self.TEC_SLR + self.TEC_MR).powi(2);
        self.TEC_Re1 = self.TEC_SRes * self.TEC_MR * self.TEC_MR / com;
        self.TEC_Xe1 = self.TEC_MR * (self.TEC_SRes * self.TEC_SRes + self.TEC_SLR * (self.TEC_SLR + self.TEC_MR)) / com;
        self.TEC_V1a = self.TEC_MR * self.TEC_VLL / (3.0 * com).sqrt();
        self.TEC_SySp = 4.0 * PI * self.TEC_Freq / self.TEC_NPol as f64;
        self.TEC_K1 = (self.TEC_Xe1 + self.TEC_RLR).powi(2);
        self.TEC_K2 = self.TEC_MR * self.TEC_MR / com;
        self.TEC_A0 = self.TEC_RRes * self.TEC_K2 / self.TEC_SySp;
        self.TEC_C0 = self.TEC_RRes * self.TEC_RRes;
        self.TEC_C1 = -2.0 * self.TEC_Re1 * self.TEC_RRes;
        self.TEC_C2 = self.TEC_Re1 * self.TEC_Re1 + self.TEC_K1;
    }
}
