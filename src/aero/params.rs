//! AeroDyn parameters: everything AD_GetInput derives from the input files, validated and in SI
//! units and radians, plus the constants AeroDyn hard-codes.

use std::path::PathBuf;

/// Mean wind speed (m/s) under which FAST v7's AD_Init turns DYNIN off ("8 m/s is really just an
/// empirical guess"). For a full-field file the mean is the file's MeanFFWS; hub-height files
/// always pass the check.
pub const DYNIN_MIN_MEAN_WIND_FAST: f64 = 8.0;
/// The same threshold as CurveFAST (Larwood 2009, Appendix C) moved it.
pub const DYNIN_MIN_MEAN_WIND_CURVEFAST: f64 = 9.0;

/// Iteration cap of VIND's induction-factor loop.
pub const VIND_MAX_ITERATIONS: usize = 1000;

/// Beddoes time constants (BEDDAT): vortex transit time, pressure, vortex and f-parameter lags.
pub const BEDDOES_TVL: f64 = 11.0;
pub const BEDDOES_TP: f64 = 1.7;
pub const BEDDOES_TV: f64 = 6.0;
pub const BEDDOES_TF: f64 = 3.0;
/// Speed of sound used for the Beddoes Mach number (m/s, BEDDAT in SI units).
pub const SPEED_OF_SOUND: f64 = 335.0;

/// StallMod.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StallModel {
    Steady,
    Beddoes,
}

/// InfModel: EQUIL (with the DA/DB/DT drag variants AeroDyn accepts) or DYNIN.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InflowModel {
    /// `drag_axial`: EquilDA (drag term in the axial induction, EqAIDmult = 1);
    /// `drag_tangential`: EquilDT (PROP-PC tangential induction with drag).
    Equil { drag_axial: bool, drag_tangential: bool },
    Dynin,
}

/// IndModel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WakeModel {
    None,
    Wake,
    Swirl,
}

/// TLModel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TipLossModel {
    None,
    Prandtl,
    GTech,
}

/// HLModel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HubLossModel {
    None,
    Prandtl,
}

/// MultiTab option (the optional line after the element table).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MultiTab {
    Single,
    /// Interpolate between tables by the user-set MulTabLoc.
    User,
    /// Interpolate between tables by the element Reynolds number (millions).
    ReNum,
}

/// The tower drag file of AeroDyn's "NEWTOWER" influence model (READTwr).
#[derive(Debug, Clone, PartialEq)]
pub struct TowerDragTable {
    pub file: PathBuf,
    /// TwrHtFr: height fractions of the reference height, increasing.
    pub height_fraction: Vec<f64>,
    /// TwrWid: tower diameter at each height (m).
    pub width: Vec<f64>,
    /// NTwrCDCol: 1-based CD column per height (kept for the echo; AeroDyn's interpolation uses
    /// the first row of the CD table indexed by height, see [`crate::aero::tower`]).
    pub cd_column: Vec<usize>,
    /// TwrRe: Reynolds numbers (millions).
    pub reynolds: Vec<f64>,
    /// TwrCD[re][column].
    pub cd: Vec<Vec<f64>>,
    /// Tower_Wake_Constant (0: potential flow, 0.1: Bak et al.).
    pub wake_constant: f64,
}

/// Tower shadow / influence.
#[derive(Debug, Clone, PartialEq)]
pub enum TowerModel {
    /// The AeroDyn 12 shadow: TwrShad (centreline deficit), ShadHWid (half width, m),
    /// T_Shad_Refpt (reference distance, m).
    Shadow { twr_shad: f64, shad_hwid: f64, t_shad_refpt: f64 },
    /// The NEWTOWER model: potential flow and/or shadow from the tower drag file.
    Influence { potential: bool, shadow: bool, table: Option<TowerDragTable> },
}

/// One airfoil file: one angle-of-attack column shared by `tables`, the table IDs (MulTabMet) and
/// the Beddoes parameters of each table.
#[derive(Debug, Clone, PartialEq)]
pub struct AirfoilSet {
    pub name: String,
    /// Table metric per table (MulTabMet), increasing when there are several tables.
    pub table_id: Vec<f64>,
    /// Angles of attack (rad), increasing, covering -pi..pi.
    pub alpha: Vec<f64>,
    /// cl[table][i], cd[table][i], cm[table][i] (cm zero when NO_CM).
    pub cl: Vec<Vec<f64>>,
    pub cd: Vec<Vec<f64>>,
    pub cm: Vec<Vec<f64>>,
    /// Beddoes per-table constants: zero-lift angle (rad), Cn slope (1/rad), stall Cn upper and
    /// lower, minimum-drag angle (rad) and minimum drag.
    pub aol: Vec<f64>,
    pub cna: Vec<f64>,
    pub cns: Vec<f64>,
    pub cnsl: Vec<f64>,
    pub aod: Vec<f64>,
    pub cdo: Vec<f64>,
}

impl AirfoilSet {
    pub fn num_tables(&self) -> usize {
        self.table_id.len()
    }
}

/// One blade element of the AeroDyn element table.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementDef {
    /// RELM: element centre from the rotor centre along the (coned) span (m).
    pub relm: f64,
    /// Twist (rad).
    pub twist: f64,
    /// DR: element length (m).
    pub dr: f64,
    /// Chord (m), > 0.
    pub chord: f64,
    /// Airfoil set index, 0-based (NFoil - 1).
    pub foil: usize,
    /// PrnElm PRINT: element written to the `.elm` file.
    pub print: bool,
    /// WIND flag: element wind written to the `.elm.wind` file (not produced by this port).
    pub print_wind: bool,
}

/// Everything AeroDyn reads, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroParams {
    /// First line of the AeroDyn input file.
    pub title: String,
    pub stall: StallModel,
    /// USE_CM (true) / NO_CM.
    pub use_cm: bool,
    pub inflow: InflowModel,
    pub wake: WakeModel,
    /// AToler.
    pub atoler: f64,
    /// The tip- and hub-loss models as read (AeroDyn ignores them under DYNIN).
    pub tip_loss: TipLossModel,
    pub hub_loss: HubLossModel,
    /// WindFile as written in the input (for the `.opt` echo).
    pub wind_file: String,
    /// HH: wind reference height (m).
    pub ref_ht: f64,
    pub tower: TowerModel,
    /// Rho (kg/m^3).
    pub rho: f64,
    /// KinVisc (m^2/s).
    pub kin_visc: f64,
    /// DTAero (s).
    pub dt_aero: f64,
    /// Airfoil file names as written in the input (for the `.opt` echo).
    pub foil_names: Vec<String>,
    pub airfoils: Vec<AirfoilSet>,
    pub elements: Vec<ElementDef>,
    pub multi_tab: MultiTab,
    /// Mean wind speed under which DYNIN is turned off at init.
    pub dynin_min_mean_wind: f64,
    /// Where the parameters were read, for messages (empty for parameters built in code).
    pub source: AeroSource,
}

/// The AeroDyn file the parameters come from and the lines of its element rows, so that the
/// start-up checks of AD_Init (CheckRComp) name the file, the line and the variable.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AeroSource {
    pub path: PathBuf,
    /// 1-based line of each element row (RElm, Twist, DR, Chord, NFoil).
    pub element_lines: Vec<Option<usize>>,
    /// The structural inputs AD_Init checks the elements against, as messages cite them
    /// (`HubRad (Test01.fst:40)`).
    pub hub_rad: String,
    pub tip_rad: String,
}

impl AeroSource {
    /// Blade `ib`, element `j` (0-based) as messages name it, with the line it was read from:
    /// `AeroDyn blade 1 element 3 (Test01_AD.ipt:28)`.
    pub fn element_name(&self, ib: usize, j: usize) -> String {
        match (self.path.as_os_str().is_empty(), self.element_lines.get(j).copied().flatten()) {
            (false, Some(l)) => format!("AeroDyn blade {} element {} ({}:{l})", ib + 1, j + 1, self.path.display()),
            (false, None) => format!("AeroDyn blade {} element {} ({})", ib + 1, j + 1, self.path.display()),
            _ => format!("AeroDyn blade {} element {}", ib + 1, j + 1),
        }
    }

    /// An input error about element `i` (0-based) of the element table.
    pub fn element_error(&self, i: usize, variable: &str, message: String) -> crate::Error {
        crate::InputError::invalid(&self.path, self.element_lines.get(i).copied().flatten(), variable, message).into()
    }
}

impl AeroParams {
    /// Checks what AD_GetInput and READFL check, with messages naming the allowed values.
    /// `source` names the AeroDyn file for messages.
    pub fn validate(&self) -> crate::Result<()> {
        let bad = |m: String| Err(crate::Error::Unsupported(m));
        if self.airfoils.is_empty() {
            return bad("AeroDyn: NumFoil must be a positive integer".into());
        }
        if self.elements.is_empty() {
            return bad("AeroDyn: NElm must be a positive integer".into());
        }
        for (i, e) in self.elements.iter().enumerate() {
            if !(e.chord > 0.0) {
                return bad(format!(
                    "AeroDyn element {}: chord length must be larger than 0 (found {})",
                    i + 1,
                    e.chord
                ));
            }
            if e.foil >= self.airfoils.len() {
                return bad(format!(
                    "AeroDyn element {}: airfoil file ID must be a number between 1 and {} (found {})",
                    i + 1,
                    self.airfoils.len(),
                    e.foil + 1
                ));
            }
        }
        for (k, f) in self.airfoils.iter().enumerate() {
            let n = f.alpha.len();
            if n < 2 {
                return bad(format!("airfoil file #{} ({}): fewer than two table rows", k + 1, f.name));
            }
            if f.alpha.windows(2).any(|w| !(w[1] > w[0])) {
                return bad(format!(
                    "airfoil file #{} ({}): angles of attack must increase down the table",
                    k + 1,
                    f.name
                ));
            }
            let lo = f.alpha[0].to_degrees();
            let hi = f.alpha[n - 1].to_degrees();
            if lo > -180.0 + 1e-6 || hi < 180.0 - 1e-6 {
                return bad(format!(
                    "airfoil file #{} ({}): the table must cover -180 to 180 deg, it covers {:.4} to {:.4} deg",
                    k + 1,
                    f.name,
                    lo,
                    hi
                ));
            }
            let nt = f.num_tables();
            if nt == 0 {
                return bad(format!("airfoil file #{} ({}): no tables", k + 1, f.name));
            }
            for v in [&f.cl, &f.cd, &f.cm] {
                if v.len() != nt || v.iter().any(|t| t.len() != n) {
                    return bad(format!(
                        "airfoil file #{} ({}): every table needs one CL, CD and CM per angle",
                        k + 1,
                        f.name
                    ));
                }
            }
            if nt > 1 && f.table_id.windows(2).any(|w| !(w[1] > w[0])) {
                return bad(format!(
                    "airfoil file #{} ({}): table IDs (MulTabMet) must increase",
                    k + 1,
                    f.name
                ));
            }
            if self.stall == StallModel::Beddoes {
                for v in [&f.aol, &f.cna, &f.cns, &f.cnsl, &f.aod, &f.cdo] {
                    if v.len() != nt {
                        return bad(format!(
                            "airfoil file #{} ({}): BEDDOES needs AOL, CNA, CNS, CNSL, AOD and CDO for every table",
                            k + 1,
                            f.name
                        ));
                    }
                }
            }
        }
        if !(self.dt_aero > 0.0) {
            return bad(format!("AeroDyn: DTAero must be positive (found {})", self.dt_aero));
        }
        Ok(())
    }

    /// True when the tip-loss model is active (AeroDyn ignores TLModel under DYNIN).
    pub fn tip_loss_active(&self) -> TipLossModel {
        match self.inflow {
            InflowModel::Dynin => TipLossModel::None,
            _ => self.tip_loss,
        }
    }

    /// True when the hub-loss model is active (ignored under DYNIN).
    pub fn hub_loss_active(&self) -> bool {
        matches!(self.inflow, InflowModel::Equil { .. }) && self.hub_loss == HubLossModel::Prandtl
    }
}

impl AeroParams {
    /// The parameters AD_GetInput leaves in AeroDyn's modules, from the AeroDyn input file the
    /// readers loaded (with its airfoil and tower files).
    pub fn from_input(input: &crate::input::aerodyn::AeroDynInput) -> crate::Result<AeroParams> {
        use crate::input::aerodyn as ad;
        let stall = match input.StallMod {
            ad::StallMod::Beddoes => StallModel::Beddoes,
            ad::StallMod::Steady => StallModel::Steady,
        };
        let inflow = if input.InfModel.DynInfl() {
            InflowModel::Dynin
        } else {
            InflowModel::Equil { drag_axial: input.InfModel.EquilDA(), drag_tangential: input.InfModel.EquilDT() }
        };
        let wake = match input.IndModel {
            ad::IndModel::None => WakeModel::None,
            ad::IndModel::Wake => WakeModel::Wake,
            ad::IndModel::Swirl => WakeModel::Swirl,
        };
        let tip_loss = match input.TLModel {
            ad::TipLoss::None => TipLossModel::None,
            ad::TipLoss::Prandtl => TipLossModel::Prandtl,
            ad::TipLoss::GTech => TipLossModel::GTech,
        };
        let hub_loss = match input.HLModel {
            ad::HubLoss::None => HubLossModel::None,
            ad::HubLoss::Prandtl => HubLossModel::Prandtl,
        };
        let tower = match &input.Tower {
            ad::TowerInfluence::Shadow { TwrShad, ShadHWid, T_Shad_Refpt } => {
                TowerModel::Shadow { twr_shad: *TwrShad, shad_hwid: *ShadHWid, t_shad_refpt: *T_Shad_Refpt }
            }
            ad::TowerInfluence::NewTower { TwrPotent, TwrShadow, TwrFile, tower } => TowerModel::Influence {
                potential: *TwrPotent,
                shadow: *TwrShadow,
                table: tower.as_ref().map(|t| TowerDragTable {
                    file: if t.path.as_os_str().is_empty() { PathBuf::from(TwrFile) } else { t.path.clone() },
                    height_fraction: t.TwrHtFr.clone(),
                    width: t.TwrWid.clone(),
                    cd_column: t.NTwrCDCol.clone(),
                    reynolds: t.TwrRe.clone(),
                    cd: t.TwrCD.clone(),
                    wake_constant: t.Tower_Wake_Constant,
                }),
            },
        };
        let airfoils: Vec<AirfoilSet> = input
            .airfoils
            .iter()
            .map(|f| {
                let b = |g: fn(&crate::input::airfoil::BeddoesParams) -> f64| -> Vec<f64> {
                    f.tables.iter().map(|t| t.beddoes.as_ref().map_or(0.0, g)).collect()
                };
                AirfoilSet {
                    name: f.path.display().to_string(),
                    table_id: f.tables.iter().map(|t| t.MulTabMet).collect(),
                    alpha: f.AL.clone(),
                    cl: f.tables.iter().map(|t| t.CL.clone()).collect(),
                    cd: f.tables.iter().map(|t| t.CD.clone()).collect(),
                    cm: f.tables.iter().map(|t| t.CM.clone()).collect(),
                    aol: b(|p| p.AOL),
                    cna: b(|p| p.CNA),
                    cns: b(|p| p.CNS),
                    cnsl: b(|p| p.CNSL),
                    aod: b(|p| p.AOD),
                    cdo: b(|p| p.CDO),
                }
            })
            .collect();
        let multi_tab = match input.MultiTab {
            ad::MultiTab::Single => MultiTab::Single,
            ad::MultiTab::User => MultiTab::User,
            ad::MultiTab::ReNum => MultiTab::ReNum,
        };
        if multi_tab == MultiTab::User {
            for (k, f) in airfoils.iter().enumerate() {
                let nt = f.num_tables();
                if nt > 1 && (0.0 < f.table_id[0] || 0.0 > f.table_id[nt - 1]) {
                    return Err(crate::InputError::invalid(
                        &input.path,
                        input.line_of("MultiTab"),
                        "MultiTab",
                        format!(
                            "USER interpolation starts at MulTabLoc = 0, outside the table range {} to {} of airfoil file #{}",
                            f.table_id[0],
                            f.table_id[nt - 1],
                            k + 1
                        ),
                    )
                    .into());
                }
            }
        }
        let elements = input
            .elements
            .iter()
            .map(|e| ElementDef {
                relm: e.RNodes,
                twist: e.AeroTwst,
                dr: e.DRNodes,
                chord: e.Chord,
                foil: e.NFoil.saturating_sub(1),
                print: e.PrnElm,
                print_wind: e.PrnWnd,
            })
            .collect();
        let p = AeroParams {
            title: input.Title.clone(),
            stall,
            use_cm: input.UseCm,
            inflow,
            wake,
            atoler: input.AToler,
            tip_loss,
            hub_loss,
            wind_file: input.WindFile.clone(),
            ref_ht: input.HH,
            tower,
            rho: input.AirDens,
            kin_visc: input.KinVisc,
            dt_aero: input.DTAero,
            foil_names: input.FoilNm.clone(),
            airfoils,
            elements,
            multi_tab,
            dynin_min_mean_wind: DYNIN_MIN_MEAN_WIND_FAST,
            source: AeroSource {
                path: input.path.clone(),
                element_lines: (0..input.elements.len()).map(|i| input.line_of(&format!("RNodes({})", i + 1))).collect(),
                hub_rad: "HubRad of the primary file".into(),
                tip_rad: "TipRad of the primary file".into(),
            },
        };
        p.validate().map_err(|e| match e {
            crate::Error::Unsupported(m) => {
                crate::Error::Input(crate::InputError::invalid(&input.path, None, "AeroDyn input", m))
            }
            other => other,
        })?;
        Ok(p)
    }
}
