//! The parameters RtHS and SetCoordSy read, under their FAST_Mods names.
//!
//! This is the structural slice of FAST's parameter set: what `SetParameters`, `Coeff` and
//! `InitBlDefl` leave behind for the time loop. It is filled once, from the validated
//! [`crate::model`] turbine, and never changes during a run (FAST's `DOF_Flag` is the exception:
//! it lives in [`Dofs`] so that a controller may switch DOFs on and off).
//!
//! Index conventions (0-based throughout, unlike FAST):
//! - tower nodes `0..TwrNodes`, and `TwrNodes` itself is FAST's `TTopNode` (tower top);
//! - blade nodes `0..BldNodes`, and `BldNodes` itself is FAST's `TipNode`;
//! - blade mode shapes `TwistedSF[k][node][dir][mode][deriv]` with `dir` 0 = in the j1
//!   (flapwise, out of plane) direction, 1 = j2; `mode` 0 = 1st flap, 1 = 2nd flap, 2 = 1st edge
//!   (FAST's third index 1, 2, 3); `deriv` 0 = shape, 1 = slope, 2 = curvature;
//! - tower mode shapes `TwrFASF[node][mode][deriv]`.

#![allow(non_snake_case, non_upper_case_globals)]

/// The largest number of DOFs any layout uses: CurveFAST table 3.2 for 3 blades (27).
pub const MAXDOF: usize = 27;
/// The largest number of blades.
pub const MAXBL: usize = 3;

/// DOF indices (0-based) of the CurveFAST table 3.2 layout: platform, tower, yaw, furl,
/// generator, drivetrain, tail furl, then per blade F1, E1, F2, T1, then teeter for 2 blades.
#[derive(Debug, Clone, PartialEq)]
pub struct DofIndex {
    pub NDOF: usize,
    /// `DOF_BF[k][0]` 1st flap, `DOF_BF[k][1]` 2nd flap of blade k.
    pub DOF_BF: [[usize; 2]; MAXBL],
    /// `DOF_BE[k]` 1st edge of blade k.
    pub DOF_BE: [usize; MAXBL],
    /// `DOF_BT[k]` 1st torsion of blade k (CurveFAST; never enabled for FAST decks).
    pub DOF_BT: [usize; MAXBL],
    /// Teeter (2 blades); for 3 blades it points at a DOF that is never enabled as teeter.
    pub DOF_Teet: usize,
}

// The fixed DOF indices are the model's table 3.2 layout; one definition serves both.
pub use crate::model::dofs::{
    DOF_DrTr, DOF_GeAz, DOF_Hv, DOF_P, DOF_R, DOF_RFrl, DOF_Sg, DOF_Sw, DOF_TFA1, DOF_TFA2, DOF_TFrl, DOF_TSS1,
    DOF_TSS2, DOF_Y, DOF_Yaw,
};

impl DofIndex {
    /// The table 3.2 layout for `num_bl` blades (2 or 3).
    pub fn curvefast(num_bl: usize) -> Self {
        let mut DOF_BF = [[0; 2]; MAXBL];
        let mut DOF_BE = [0; MAXBL];
        let mut DOF_BT = [0; MAXBL];
        for k in 0..MAXBL {
            let base = 15 + 4 * k;
            DOF_BF[k] = [base, base + 2];
            DOF_BE[k] = base + 1;
            DOF_BT[k] = base + 3;
        }
        let (NDOF, DOF_Teet) = if num_bl == 2 { (24, 23) } else { (27, 23) };
        DofIndex { NDOF, DOF_BF, DOF_BE, DOF_BT, DOF_Teet }
    }

    /// A short FAST-style name of DOF `i` for messages ("DOF_TFA1", "DOF_BF(2,1)", ...).
    pub fn name(&self, num_bl: usize, i: usize) -> String {
        const FIXED: [&str; 15] = [
            "DOF_Sg", "DOF_Sw", "DOF_Hv", "DOF_R", "DOF_P", "DOF_Y", "DOF_TFA1", "DOF_TSS1",
            "DOF_TFA2", "DOF_TSS2", "DOF_Yaw", "DOF_RFrl", "DOF_GeAz", "DOF_DrTr", "DOF_TFrl",
        ];
        if i < 15 {
            return FIXED[i].to_string();
        }
        if num_bl == 2 && i == self.DOF_Teet {
            return "DOF_Teet".to_string();
        }
        for k in 0..num_bl {
            if self.DOF_BF[k][0] == i {
                return format!("DOF_BF({},1)", k + 1);
            }
            if self.DOF_BF[k][1] == i {
                return format!("DOF_BF({},2)", k + 1);
            }
            if self.DOF_BE[k] == i {
                return format!("DOF_BE({},1)", k + 1);
            }
            if self.DOF_BT[k] == i {
                return format!("DOF_BT({},1)", k + 1);
            }
        }
        format!("DOF {}", i + 1)
    }
}

/// Which DOFs are enabled (FAST's `DOF_Flag`), indexed like [`DofIndex`].
#[derive(Debug, Clone, PartialEq)]
pub struct Dofs {
    pub DOF_Flag: [bool; MAXDOF],
}

impl Default for Dofs {
    fn default() -> Self {
        Dofs { DOF_Flag: [false; MAXDOF] }
    }
}

/// Per-blade structural data, by node (`0..=BldNodes`, the last entry being the tip).
#[derive(Debug, Clone, Default)]
pub struct BladeParams {
    /// `TwistedSF[node][dir][mode][deriv]`.
    pub TwistedSF: Vec<[[[f64; 3]; 3]; 2]>,
    /// `AxRedBld[node][i][j]`, modes ordered F1, F2, E1 (FAST's 1, 2, 3).
    pub AxRedBld: Vec<[[f64; 3]; 3]>,
    /// Mass per unit length at the analysis nodes `0..BldNodes` (kg/m).
    pub MassB: Vec<f64>,
    /// cos / sin of the structural twist ThetaS at each node.
    pub CThetaS: Vec<f64>,
    pub SThetaS: Vec<f64>,
    /// Aerodynamic-centre offsets from the elastic axis along n1 and n2 (m).
    pub rSAerCenn1: Vec<f64>,
    pub rSAerCenn2: Vec<f64>,
    /// Generalized stiffness and damping: `KBF[i][j]` flap modes, `KBE` edge mode.
    pub KBF: [[f64; 2]; 2],
    pub CBF: [[f64; 2]; 2],
    pub KBE: f64,
    pub CBE: f64,
    pub TipMass: f64,
    pub CosPreC: f64,
    pub SinPreC: f64,
    /// CurveFAST blade (docs/curvefast-dynamics.md): the fields below drive the kinematics
    /// and kinetics instead of TwistedSF/AxRedBld/KBF/KBE. False for FAST v7 blade files.
    pub curve: bool,
    /// `Phi[node][m][c]`, m = F1, F2, E1, T1; c = ux, uy, uz, rx, ry, rz in the j system
    /// (eqs. 3.3, 3.5), nodes `0..=BldNodes`.
    pub Phi: Vec<[[f64; 6]; 4]>,
    /// `AxRed4[node][m][l]`: S_ml of eq. 3.13, nodes `0..=BldNodes`.
    pub AxRed4: Vec<[[f64; 4]; 4]>,
    /// Generalized stiffness (eq. 3.29) and damping (eq. 3.35) over F1, F2, E1, T1.
    pub KB4: [[f64; 4]; 4],
    pub CB4: [[f64; 4]; 4],
    /// Element twist inertia (InerBFlp + InerBEdg) DRNodes + SmllNmbr (kg m^2), eq. 3.24.
    pub InerBTor: Vec<f64>,
    /// Undeflected reference-axis offsets along j1, j2 (m), eq. 3.4, nodes `0..=BldNodes`.
    pub RefAxis: Vec<[f64; 2]>,
    /// Undeflected element rotation taking j3 onto the local reference-axis tangent (j
    /// components, applied to column vectors), nodes `0..=BldNodes`.
    pub RefRot: Vec<nalgebra::Matrix3<f64>>,
}

/// The structural parameters of the turbine, under FAST's names.
#[derive(Debug, Clone, Default)]
pub struct StructParams {
    pub NumBl: usize,
    pub BldNodes: usize,
    pub TwrNodes: usize,
    pub dof: Option<DofIndex>,

    pub Gravity: f64,
    pub AirDens: f64,
    pub GBoxEff: f64,
    pub GBRatio: f64,
    pub GenDir: f64,

    // Platform.
    pub PtfmMass: f64,
    pub PtfmRIner: f64,
    pub PtfmPIner: f64,
    pub PtfmYIner: f64,
    pub PtfmRef: f64,
    pub rZYzt: f64,
    pub rZT0zt: f64,

    // Tower.
    pub RefTwrHt: f64,
    pub HNodes: Vec<f64>,
    pub DHNodes: Vec<f64>,
    pub MassT: Vec<f64>,
    /// `TwrFASF[node][mode][deriv]`, nodes `0..=TwrNodes` (the last is the tower top).
    pub TwrFASF: Vec<[[f64; 3]; 2]>,
    pub TwrSSSF: Vec<[[f64; 3]; 2]>,
    /// `AxRedTFA[node][i][j]`.
    pub AxRedTFA: Vec<[[f64; 2]; 2]>,
    pub AxRedTSS: Vec<[[f64; 2]; 2]>,
    pub KTFA: [[f64; 2]; 2],
    pub CTFA: [[f64; 2]; 2],
    pub KTSS: [[f64; 2]; 2],
    pub CTSS: [[f64; 2]; 2],
    pub YawBrMass: f64,

    // Nacelle, yaw, rotor furl, drivetrain.
    pub NacMass: f64,
    pub Nacd2Iner: f64,
    pub NacCMxn: f64,
    pub NacCMyn: f64,
    pub NacCMzn: f64,
    pub YawSpr: f64,
    pub YawDamp: f64,
    pub RFrlPntxn: f64,
    pub RFrlPntyn: f64,
    pub RFrlPntzn: f64,
    pub RFrlMass: f64,
    pub RrfaIner: f64,
    pub rVDxn: f64,
    pub rVDyn: f64,
    pub rVDzn: f64,
    pub rVIMUxn: f64,
    pub rVIMUyn: f64,
    pub rVIMUzn: f64,
    pub rVPxn: f64,
    pub rVPyn: f64,
    pub rVPzn: f64,
    pub CRFrlSkew: f64,
    pub SRFrlSkew: f64,
    pub CRFrlTilt: f64,
    pub SRFrlTilt: f64,
    pub CRFrlSkw2: f64,
    pub SRFrlSkw2: f64,
    pub CRFrlTlt2: f64,
    pub SRFrlTlt2: f64,
    pub CSRFrlSkw: f64,
    pub CSRFrlTlt: f64,
    pub CShftSkew: f64,
    pub SShftSkew: f64,
    pub CShftTilt: f64,
    pub SShftTilt: f64,
    pub OverHang: f64,
    pub GenIner: f64,
    pub DTTorSpr: f64,
    pub DTTorDmp: f64,

    // Hub and rotor.
    pub UndSling: f64,
    pub HubCM: f64,
    pub HubMass: f64,
    pub Hubg1Iner: f64,
    pub Hubg2Iner: f64,
    pub HubRad: f64,
    pub CosDel3: f64,
    pub SinDel3: f64,
    pub TwoPiNB: f64,

    // Blades.
    pub BldFlexL: f64,
    /// Radial positions of the blade analysis nodes from the blade root (m), `0..BldNodes`.
    pub RNodes: Vec<f64>,
    pub DRNodes: Vec<f64>,
    pub CAeroTwst: Vec<f64>,
    pub SAeroTwst: Vec<f64>,
    pub blades: Vec<BladeParams>,

    // Tail.
    pub TFrlPntxn: f64,
    pub TFrlPntyn: f64,
    pub TFrlPntzn: f64,
    pub rWIxn: f64,
    pub rWIyn: f64,
    pub rWIzn: f64,
    pub rWJxn: f64,
    pub rWJyn: f64,
    pub rWJzn: f64,
    pub rWKxn: f64,
    pub rWKyn: f64,
    pub rWKzn: f64,
    pub BoomMass: f64,
    pub TFinMass: f64,
    pub AtfaIner: f64,
    pub CTFrlSkew: f64,
    pub STFrlSkew: f64,
    pub CTFrlTilt: f64,
    pub STFrlTilt: f64,
    pub CTFrlSkw2: f64,
    pub STFrlSkw2: f64,
    pub CTFrlTlt2: f64,
    pub STFrlTlt2: f64,
    pub CSTFrlSkw: f64,
    pub CSTFrlTlt: f64,
    pub CTFinSkew: f64,
    pub STFinSkew: f64,
    pub CTFinTilt: f64,
    pub STFinTilt: f64,
    pub CTFinBank: f64,
    pub STFinBank: f64,
}

impl StructParams {
    /// The DOF layout (always set by the constructors; `curvefast(NumBl)` otherwise).
    pub fn dof_index(&self) -> DofIndex {
        self.dof.clone().unwrap_or_else(|| DofIndex::curvefast(self.NumBl))
    }

    /// Fills the rotor-furl and tail-furl direction-cosine products FAST's SetParameters
    /// derives from the skew and tilt angles (radians), and the shaft skew/tilt cosines.
    pub fn set_furl_axes(&mut self, RFrlSkew: f64, RFrlTilt: f64, TFrlSkew: f64, TFrlTilt: f64) {
        self.CRFrlSkew = RFrlSkew.cos();
        self.SRFrlSkew = RFrlSkew.sin();
        self.CRFrlTilt = RFrlTilt.cos();
        self.SRFrlTilt = RFrlTilt.sin();
        self.CRFrlSkw2 = self.CRFrlSkew * self.CRFrlSkew;
        self.SRFrlSkw2 = self.SRFrlSkew * self.SRFrlSkew;
        self.CRFrlTlt2 = self.CRFrlTilt * self.CRFrlTilt;
        self.SRFrlTlt2 = self.SRFrlTilt * self.SRFrlTilt;
        self.CSRFrlSkw = self.CRFrlSkew * self.SRFrlSkew;
        self.CSRFrlTlt = self.CRFrlTilt * self.SRFrlTilt;
        self.CTFrlSkew = TFrlSkew.cos();
        self.STFrlSkew = TFrlSkew.sin();
        self.CTFrlTilt = TFrlTilt.cos();
        self.STFrlTilt = TFrlTilt.sin();
        self.CTFrlSkw2 = self.CTFrlSkew * self.CTFrlSkew;
        self.STFrlSkw2 = self.STFrlSkew * self.STFrlSkew;
        self.CTFrlTlt2 = self.CTFrlTilt * self.CTFrlTilt;
        self.STFrlTlt2 = self.STFrlTilt * self.STFrlTilt;
        self.CSTFrlSkw = self.CTFrlSkew * self.STFrlSkew;
        self.CSTFrlTlt = self.CTFrlTilt * self.STFrlTilt;
    }

    /// A minimal consistent parameter set with no tower, blade or tail flexibility data
    /// sized for `num_bl` blades, `bld_nodes` and `twr_nodes`: every mass zero, every angle
    /// zero, unit cosines. Tests and simple configurations start from it.
    pub fn blank(num_bl: usize, bld_nodes: usize, twr_nodes: usize) -> Self {
        let mut p = StructParams {
            NumBl: num_bl,
            BldNodes: bld_nodes,
            TwrNodes: twr_nodes,
            dof: Some(DofIndex::curvefast(num_bl)),
            Gravity: 9.80665,
            AirDens: 1.225,
            GBoxEff: 1.0,
            GBRatio: 1.0,
            GenDir: 1.0,
            HNodes: vec![0.0; twr_nodes],
            DHNodes: vec![0.0; twr_nodes],
            MassT: vec![0.0; twr_nodes],
            TwrFASF: vec![[[0.0; 3]; 2]; twr_nodes + 1],
            TwrSSSF: vec![[[0.0; 3]; 2]; twr_nodes + 1],
            AxRedTFA: vec![[[0.0; 2]; 2]; twr_nodes + 1],
            AxRedTSS: vec![[[0.0; 2]; 2]; twr_nodes + 1],
            CShftSkew: 1.0,
            CShftTilt: 1.0,
            CosDel3: 1.0,
            TwoPiNB: std::f64::consts::TAU / num_bl as f64,
            RNodes: vec![0.0; bld_nodes],
            DRNodes: vec![0.0; bld_nodes],
            CAeroTwst: vec![1.0; bld_nodes],
            SAeroTwst: vec![0.0; bld_nodes],
            CTFinSkew: 1.0,
            CTFinTilt: 1.0,
            CTFinBank: 1.0,
            ..Default::default()
        };
        p.set_furl_axes(0.0, 0.0, 0.0, 0.0);
        p.blades = (0..num_bl)
            .map(|_| BladeParams {
                TwistedSF: vec![[[[0.0; 3]; 3]; 2]; bld_nodes + 1],
                AxRedBld: vec![[[0.0; 3]; 3]; bld_nodes + 1],
                MassB: vec![0.0; bld_nodes],
                CThetaS: vec![1.0; bld_nodes],
                SThetaS: vec![0.0; bld_nodes],
                rSAerCenn1: vec![0.0; bld_nodes],
                rSAerCenn2: vec![0.0; bld_nodes],
                CosPreC: 1.0,
                ..Default::default()
            })
            .collect();
        p
    }

    /// Checks the array sizes against NumBl, BldNodes and TwrNodes, so that RtHS can index
    /// without further checks.
    pub fn validate(&self) -> Result<(), String> {
        let (nb, nt) = (self.BldNodes, self.TwrNodes);
        if !(self.NumBl == 2 || self.NumBl == 3) {
            return Err(format!("NumBl must be 2 or 3, found {}", self.NumBl));
        }
        let tower = [
            ("HNodes", self.HNodes.len(), nt),
            ("DHNodes", self.DHNodes.len(), nt),
            ("MassT", self.MassT.len(), nt),
            ("TwrFASF", self.TwrFASF.len(), nt + 1),
            ("TwrSSSF", self.TwrSSSF.len(), nt + 1),
            ("AxRedTFA", self.AxRedTFA.len(), nt + 1),
            ("AxRedTSS", self.AxRedTSS.len(), nt + 1),
            ("RNodes", self.RNodes.len(), nb),
            ("DRNodes", self.DRNodes.len(), nb),
            ("CAeroTwst", self.CAeroTwst.len(), nb),
            ("SAeroTwst", self.SAeroTwst.len(), nb),
            ("blades", self.blades.len(), self.NumBl),
        ];
        for (name, have, want) in tower {
            if have != want {
                return Err(format!("{name} has {have} entries, expected {want}"));
            }
        }
        for (k, b) in self.blades.iter().enumerate() {
            let arrays = [
                ("TwistedSF", b.TwistedSF.len(), nb + 1),
                ("AxRedBld", b.AxRedBld.len(), nb + 1),
                ("MassB", b.MassB.len(), nb),
                ("CThetaS", b.CThetaS.len(), nb),
                ("SThetaS", b.SThetaS.len(), nb),
                ("rSAerCenn1", b.rSAerCenn1.len(), nb),
                ("rSAerCenn2", b.rSAerCenn2.len(), nb),
            ];
            for (name, have, want) in arrays {
                if have != want {
                    return Err(format!("blade {}: {name} has {have} entries, expected {want}", k + 1));
                }
            }
            if b.curve {
                let curve = [
                    ("Phi", b.Phi.len(), nb + 1),
                    ("AxRed4", b.AxRed4.len(), nb + 1),
                    ("InerBTor", b.InerBTor.len(), nb),
                    ("RefAxis", b.RefAxis.len(), nb + 1),
                    ("RefRot", b.RefRot.len(), nb + 1),
                ];
                for (name, have, want) in curve {
                    if have != want {
                        return Err(format!("blade {}: {name} has {have} entries, expected {want}", k + 1));
                    }
                }
            }
        }
        Ok(())
    }
}
