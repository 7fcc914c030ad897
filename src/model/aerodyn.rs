//! The AeroDyn part of the validated turbine: what AD_GetInput (AeroDyn 12.x/13 AeroSubs.f90)
//! and READFL read from the AeroDyn input, airfoil and tower-drag files, converted to SI units
//! and radians and checked once, with errors naming the file, the line and the variable.
//! [`crate::aero::AeroParams`] is this model (`AeroParams::from_turbine` takes it from the turbine).

use std::path::PathBuf;

use crate::input::aerodyn::AeroDynInput;

// AeroDyn's option switches are the reader's enums (one set; FAST's variable names).
pub use crate::input::aerodyn::{HubLoss, IndModel, InfModel, MultiTab, StallMod, TipLoss};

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

/// The AeroDyn inputs of a turbine, validated (the modules AD_GetInput fills).
#[derive(Debug, Clone, PartialEq)]
pub struct AeroDynModel {
    /// First line of the AeroDyn input file.
    pub title: String,
    pub stall: StallMod,
    /// USE_CM (true) / NO_CM.
    pub use_cm: bool,
    pub inflow: InfModel,
    pub wake: IndModel,
    /// AToler.
    pub atoler: f64,
    /// The tip- and hub-loss models as read (AeroDyn ignores them under DYNIN).
    pub tip_loss: TipLoss,
    pub hub_loss: HubLoss,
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
    /// CurveFAST decks (a blade file with the CurveFAST extension) move AD_Init's DYNIN
    /// mean-wind threshold (Larwood 2009, appendix C).
    pub curvefast: bool,
    /// Where the inputs were read, for messages.
    pub source: AeroSource,
}

/// A table fault [`check_tables`] finds: the element it concerns (0-based) if any, the variable
/// AeroDyn reads there and the message.
#[derive(Debug, Clone, PartialEq)]
pub struct TableFault {
    pub element: Option<usize>,
    pub variable: &'static str,
    pub message: String,
}

/// What AD_GetInput and READFL check of the element table, the airfoil tables and DTAero, with
/// messages naming the allowed values.
pub fn check_tables(stall: StallMod, airfoils: &[AirfoilSet], elements: &[ElementDef], dt_aero: f64) -> Result<(), TableFault> {
    let bad = |element: Option<usize>, variable: &'static str, message: String| Err(TableFault { element, variable, message });
    if airfoils.is_empty() {
        return bad(None, "NumFoil", "AeroDyn: NumFoil must be a positive integer".into());
    }
    if elements.is_empty() {
        return bad(None, "BldNodes", "AeroDyn: NElm must be a positive integer".into());
    }
    for (i, e) in elements.iter().enumerate() {
        if !(e.chord > 0.0) {
            return bad(Some(i), "Chord", format!("AeroDyn element {}: chord length must be larger than 0 (found {})", i + 1, e.chord));
        }
        if e.foil >= airfoils.len() {
            return bad(
                Some(i),
                "NFoil",
                format!(
                    "AeroDyn element {}: airfoil file ID must be a number between 1 and {} (found {})",
                    i + 1,
                    airfoils.len(),
                    e.foil + 1
                ),
            );
        }
    }
    for (k, f) in airfoils.iter().enumerate() {
        let foil = |m: String| bad(None, "FoilNm", format!("airfoil file #{} ({}): {m}", k + 1, f.name));
        let n = f.alpha.len();
        if n < 2 {
            return foil("fewer than two table rows".into());
        }
        if f.alpha.windows(2).any(|w| !(w[1] > w[0])) {
            return foil("angles of attack must increase down the table".into());
        }
        let lo = f.alpha[0].to_degrees();
        let hi = f.alpha[n - 1].to_degrees();
        if lo > -180.0 + 1e-6 || hi < 180.0 - 1e-6 {
            return foil(format!("the table must cover -180 to 180 deg, it covers {:.4} to {:.4} deg", lo, hi));
        }
        let nt = f.num_tables();
        if nt == 0 {
            return foil("no tables".into());
        }
        for v in [&f.cl, &f.cd, &f.cm] {
            if v.len() != nt || v.iter().any(|t| t.len() != n) {
                return foil("every table needs one CL, CD and CM per angle".into());
            }
        }
        if nt > 1 && f.table_id.windows(2).any(|w| !(w[1] > w[0])) {
            return foil("table IDs (MulTabMet) must increase".into());
        }
        if stall == StallMod::Beddoes {
            for v in [&f.aol, &f.cna, &f.cns, &f.cnsl, &f.aod, &f.cdo] {
                if v.len() != nt {
                    return foil("BEDDOES needs AOL, CNA, CNS, CNSL, AOD and CDO for every table".into());
                }
            }
        }
    }
    if !(dt_aero > 0.0) {
        return bad(None, "DTAero", format!("AeroDyn: DTAero must be positive (found {})", dt_aero));
    }
    Ok(())
}

impl AeroDynModel {
    /// The AeroDyn inputs AD_GetInput leaves in AeroDyn's modules, from the AeroDyn input file
    /// the readers loaded (with its airfoil and tower files), checked. `primary` (the `.fst`),
    /// when given, is cited for HubRad and TipRad in AD_Init's element checks.
    pub fn from_input(input: &AeroDynInput, primary: Option<&crate::input::fst::PrimaryFile>) -> crate::Result<AeroDynModel> {
        use crate::input::aerodyn as ad;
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
        let multi_tab = input.MultiTab;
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
        let elements: Vec<ElementDef> = input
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
        let cite = |name: &str| match primary {
            Some(fst) => match fst.line_of(name) {
                Some(l) => format!("{name}, {}:{l}", fst.path.display()),
                None => format!("{name} of {}", fst.path.display()),
            },
            None => format!("{name} of the primary file"),
        };
        let element_lines: Vec<Option<usize>> =
            (0..input.elements.len()).map(|i| input.line_of(&format!("RNodes({})", i + 1))).collect();
        check_tables(input.StallMod, &airfoils, &elements, input.DTAero).map_err(|f| {
            let line = f.element.and_then(|i| element_lines.get(i).copied().flatten());
            crate::Error::Input(crate::InputError::invalid(&input.path, line, f.variable, f.message))
        })?;
        Ok(AeroDynModel {
            title: input.Title.clone(),
            stall: input.StallMod,
            use_cm: input.UseCm,
            inflow: input.InfModel,
            wake: input.IndModel,
            atoler: input.AToler,
            tip_loss: input.TLModel,
            hub_loss: input.HLModel,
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
            curvefast: false,
            source: AeroSource { path: input.path.clone(), element_lines, hub_rad: cite("HubRad"), tip_rad: cite("TipRad") },
        })
    }
}
