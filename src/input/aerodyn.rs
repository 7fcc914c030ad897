//! AeroDyn 12.x/13 primary input file reader (AeroDyn v13.00.00a `AD_GetInput`, AeroSubs.f90,
//! with `READFL` for the airfoil files and `READTwr` for the NEWTOWER tower file).
//!
//! Every file the AeroDyn file names (airfoils, wind, tower file) is resolved relative to the
//! AeroDyn file with [`paths::resolve`] (back slashes, case-insensitive
//! match), and the airfoil and tower files are read into the struct. The wind file is located
//! and classified ([`WindFileKind`]) but not read: [`crate::input::ff_wind::read_wind`] does that.
//!
//! Where AeroDyn 13 silently replaces a bad value (TwrShad >= 1, ShadHWid <= 0, zero air density
//! with DYNIN) this reader does the same and logs a warning naming the line; other bad values
//! are errors naming the file, line and variable.

#![allow(non_snake_case)]

use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::input::airfoil::{AirfoilFile, AirfoilOptions};
use crate::input::ff_wind::{wind_kind_named, WindFileKind};
use crate::input::grammar::{items, parse_int, parse_real, parse_reals, Cursor, LineMap, SourceFile};
use crate::input::paths;

use crate::consts::D2R;

/// `StallMod`: AeroDyn's `DStall` switch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StallMod {
    /// `BEDDOES`: Beddoes-Leishman dynamic stall (`DStall = .TRUE.`).
    Beddoes,
    /// `STEADY`: static airfoil data.
    Steady,
}

/// `InfModel`: AeroDyn's `DynInfl` switch and the EQUIL variants it decodes from characters 6-7.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InfModel {
    /// `DYNIN`: generalized dynamic wake (`DynInfl = DynInit = .TRUE.`).
    Dynin,
    /// `EQUIL`: equilibrium (BEM) inflow, no drag in the induction (`EqAIDmult = 0`).
    Equil,
    /// `EQUILDA`: drag in the axial induction (`EquilDA`, `EqAIDmult = 1`).
    EquilDA,
    /// `EQUILDB`: drag in axial and tangential induction (`EquilDA`, `EquilDT`, `EqAIDmult = 1`).
    EquilDB,
    /// `EQUILDT`: drag in the tangential induction only (`EquilDT`, `EqAIDmult = 0`).
    EquilDT,
}

impl InfModel {
    /// AeroDyn's `DynInfl`.
    pub fn DynInfl(self) -> bool {
        self == InfModel::Dynin
    }
    /// AeroDyn's `EqAIDmult` (multiplier of drag in the axial induction).
    pub fn EqAIDmult(self) -> f64 {
        match self {
            InfModel::EquilDA | InfModel::EquilDB => 1.0,
            _ => 0.0,
        }
    }
    /// AeroDyn's `EquilDA`.
    pub fn EquilDA(self) -> bool {
        matches!(self, InfModel::EquilDA | InfModel::EquilDB)
    }
    /// AeroDyn's `EquilDT`.
    pub fn EquilDT(self) -> bool {
        matches!(self, InfModel::EquilDT | InfModel::EquilDB)
    }
}

/// `IndModel`: AeroDyn's `Wake` and `Swirl` switches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IndModel {
    /// `NONE`: no induction at all (`Wake = Swirl = .FALSE.`).
    None,
    /// `WAKE`: axial induction only.
    Wake,
    /// `SWIRL`: axial and tangential induction.
    Swirl,
}

impl IndModel {
    pub fn Wake(self) -> bool {
        self != IndModel::None
    }
    pub fn Swirl(self) -> bool {
        self == IndModel::Swirl
    }
}

/// `TLModel`: AeroDyn's `TLoss` and `GTech` switches.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TipLoss {
    None,
    /// `PRANDtl` (any word starting with PRAND).
    Prandtl,
    /// `GTECH`: Georgia Tech correction of the Prandtl model.
    GTech,
}

/// `HLModel`: AeroDyn's `HLoss` switch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HubLoss {
    None,
    Prandtl,
}

/// The line after the element table (`MultiTab`): how AeroDyn picks among several airfoil
/// tables. Only meaningful when some airfoil file has more than one table; otherwise `Single`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MultiTab {
    /// `SINGLE`, a missing line, or no file with several tables: the first table only.
    Single,
    /// `USER`: interpolation on a user metric, `MulTabLoc` (starts at 0).
    User,
    /// `RENUM`: interpolation on the Reynolds number (table IDs in millions).
    ReNum,
}

/// The tower-influence lines.
#[derive(Debug, Clone, PartialEq)]
pub enum TowerInfluence {
    /// AeroDyn 12 tower wake (three lines).
    Shadow {
        /// Tower-shadow velocity deficit (-). AeroDyn replaces values >= 1 with 0.3.
        TwrShad: f64,
        /// Tower-shadow half width (m). AeroDyn replaces values <= 0 with 1.0.
        ShadHWid: f64,
        /// Tower-shadow reference point, distance from the yaw axis to the hub (m).
        T_Shad_Refpt: f64,
    },
    /// AeroDyn 13 `NEWTOWER` model (potential flow and/or shadow from a tower file).
    NewTower {
        /// Potential-flow tower influence.
        TwrPotent: bool,
        /// Tower shadow (wake) from the tower file's drag data.
        TwrShadow: bool,
        /// The tower file as written.
        TwrFile: String,
        /// The tower file, read when `TwrPotent` or `TwrShadow` (as AeroDyn reads it only then).
        tower: Option<AeroTowerFile>,
    },
}

impl TowerInfluence {
    /// AeroDyn's `TShadC1 = ShadHWid / sqrt(|T_Shad_Refpt|)` and `TShadC2 = TwrShad sqrt(|T_Shad_Refpt|)`
    /// for the AeroDyn 12 model (`None` for NEWTOWER). AeroDyn applies the shadow only when
    /// `TShadC2 > 0`; with `T_Shad_Refpt = 0`, `TShadC1` is infinite and `TShadC2` zero.
    pub fn shadow_constants(&self) -> Option<(f64, f64)> {
        match *self {
            TowerInfluence::Shadow { TwrShad, ShadHWid, T_Shad_Refpt } => {
                let r = T_Shad_Refpt.abs().sqrt();
                Some((ShadHWid / r, TwrShad * r))
            }
            TowerInfluence::NewTower { .. } => None,
        }
    }
}

/// The AeroDyn 13 tower file (`READTwr`).
#[derive(Debug, Clone, PartialEq)]
pub struct AeroTowerFile {
    pub path: PathBuf,
    /// Number of tower stations.
    pub NTwrHt: usize,
    /// Number of Reynolds-number rows.
    pub NTwrRe: usize,
    /// Number of drag-coefficient columns.
    pub NTwrCD: usize,
    /// Tower wake constant (0: full potential flow, 0.1: Bak et al.) (-).
    pub Tower_Wake_Constant: f64,
    /// Station heights as fractions of the tower height, increasing in 0..1 (-).
    pub TwrHtFr: Vec<f64>,
    /// Tower width (diameter) at each station (m).
    pub TwrWid: Vec<f64>,
    /// The CD column (1-based, 1..=NTwrCD) used at each station.
    pub NTwrCDCol: Vec<usize>,
    /// Reynolds numbers of the CD rows (-).
    pub TwrRe: Vec<f64>,
    /// Drag coefficients, `TwrCD[row][column]` (`NTwrRe` x `NTwrCD`).
    pub TwrCD: Vec<Vec<f64>>,
}

/// One row of the blade element table.
#[derive(Debug, Clone, PartialEq)]
pub struct BladeElement {
    /// Element centre, distance from the rotor apex along the blade (m).
    pub RNodes: f64,
    /// Aerodynamic twist (rad; degrees in the file, converted as AeroDyn does).
    pub AeroTwst: f64,
    /// Element length (m).
    pub DRNodes: f64,
    /// Chord (m), > 0.
    pub Chord: f64,
    /// Airfoil file number, 1-based into `FoilNm` (1..=NumFoil) as in the file.
    pub NFoil: usize,
    /// `PRINT` on the line (element data written to the .elm file).
    pub PrnElm: bool,
    /// `WIND` on the line (element wind written).
    pub PrnWnd: bool,
}

/// An AeroDyn 12.x/13 primary input file with the files it names.
#[derive(Debug, Clone, PartialEq)]
pub struct AeroDynInput {
    /// The AeroDyn file read.
    pub path: PathBuf,
    /// First line of the file.
    pub Title: String,
    /// `SysUnits`: always "SI" (AeroDyn 13 refuses English units).
    pub SysUnits: String,
    pub StallMod: StallMod,
    /// `UseCm = USE_CM` (AeroDyn's `PMoment`).
    pub UseCm: bool,
    /// Inflow model. AeroDyn turns DYNIN into EQUIL when `AirDens` is 0 (logged).
    pub InfModel: InfModel,
    pub IndModel: IndModel,
    /// Induction-factor convergence tolerance (-).
    pub AToler: f64,
    /// Tip-loss model. Under DYNIN AeroDyn does not decode the line and tip loss is off: `None`.
    pub TLModel: TipLoss,
    /// Hub-loss model. Under DYNIN AeroDyn does not decode the line: `None`.
    pub HLModel: HubLoss,
    /// The wind file name as written.
    pub WindFile: String,
    /// The wind file located and classified as InflowWind's `GetWindType` and `FF_Init` do.
    pub Wind: WindFileKind,
    /// Wind reference (hub) height (m).
    pub HH: f64,
    /// Tower influence (AeroDyn 12 shadow lines or AeroDyn 13 NEWTOWER).
    pub Tower: TowerInfluence,
    /// Air density (kg/m^3), AeroDyn's `Rho`.
    pub AirDens: f64,
    /// Kinematic viscosity (m^2/s).
    pub KinVisc: f64,
    /// Aerodynamic time step (s), > 0.
    pub DTAero: f64,
    /// Number of airfoil files.
    pub NumFoil: usize,
    /// Airfoil file names as written (trailing blanks dropped, as Fortran does).
    pub FoilNm: Vec<String>,
    /// The airfoil files, indexed like `FoilNm` (element `NFoil` n uses `airfoils[n - 1]`).
    pub airfoils: Vec<AirfoilFile>,
    /// Number of blade elements (AeroDyn's `NElm`).
    pub BldNodes: usize,
    /// The element table, `BldNodes` rows.
    pub elements: Vec<BladeElement>,
    /// Multiple-table option (the optional line after the element table).
    pub MultiTab: MultiTab,
    /// 1-based line of each variable (for later consistency checks by other modules), by name:
    /// `Title`, `SysUnits`, ..., `FoilNm(i)`, `BldNodes`, and `RNodes(i)` for element rows.
    pub lines: LineMap,
}

impl AeroDynInput {
    /// Reads an AeroDyn file and every file it names (AD_GetInput, READFL, READTwr).
    pub fn read(path: &Path) -> Result<AeroDynInput, InputError> {
        let src = SourceFile::read(path)?;
        Self::parse(&src)
    }

    /// The airfoil file an element uses.
    pub fn airfoil_of(&self, element: &BladeElement) -> &AirfoilFile {
        &self.airfoils[element.NFoil - 1]
    }

    /// The 1-based line a variable was read from, if recorded.
    pub fn line_of(&self, variable: &str) -> Option<usize> {
        self.lines.find(variable)
    }

    /// Parses an AeroDyn file already in memory; named files are resolved relative to `src.path`.
    pub fn parse(src: &SourceFile) -> Result<AeroDynInput, InputError> {
        let path = src.path.as_path();
        if src.lines.is_empty() {
            return Err(InputError::invalid(path, None, "Title", "expected, found an empty file"));
        }
        let mut c = src.cursor();
        let mut lines = LineMap::default();
        let mut at = |name: &str, c: &Cursor| lines.insert(name, c.last_line_no());

        let Title = c.line("Title")?.1.trim_end().to_string();
        at("Title", &c);

        // SysUnits: AeroDyn compares only the first two characters with "SI".
        let (ln, tok, _) = c.token("SysUnits")?;
        at("SysUnits", &c);
        if !tok.to_ascii_uppercase().starts_with("SI") {
            return Err(InputError::expected(path, Some(ln), "SysUnits", "one of SI; English units are not allowed", &tok));
        }

        let StallMod = match c.keyword("StallMod", &["BEDDOES", "STEADY"])?.as_str() {
            "BEDDOES" => StallMod::Beddoes,
            _ => StallMod::Steady,
        };
        at("StallMod", &c);
        let UseCm = c.keyword("UseCm", &["USE_CM", "NO_CM"])? == "USE_CM";
        at("UseCm", &c);

        // InfModel: the first five characters choose, characters 6-7 qualify EQUIL.
        let (ln, tok, _) = c.token("InfModel")?;
        at("InfModel", &c);
        let up = tok.to_ascii_uppercase();
        let mut InfModel = if up.starts_with("DYNIN") {
            InfModel::Dynin
        } else if let Some(rest) = up.strip_prefix("EQUIL") {
            match rest.get(..2.min(rest.len())).unwrap_or("") {
                "DA" => InfModel::EquilDA,
                "DB" => InfModel::EquilDB,
                "DT" => InfModel::EquilDT,
                _ => InfModel::Equil,
            }
        } else {
            return Err(InputError::expected(
                path,
                Some(ln),
                "InfModel",
                "one of DYNIN, EQUIL (EQUILDA, EQUILDB, EQUILDT)",
                &tok,
            ));
        };

        let IndModel = match c.keyword("IndModel", &["NONE", "WAKE", "SWIRL"])?.as_str() {
            "NONE" => IndModel::None,
            "WAKE" => IndModel::Wake,
            _ => IndModel::Swirl,
        };
        at("IndModel", &c);
        if IndModel == IndModel::None {
            log::warn!("{}:{}: IndModel NONE turns off all wake calculations", path.display(), c.last_line_no());
        }

        let AToler = real(&mut c, "AToler")?;
        at("AToler", &c);
        if !(AToler > 0.0) {
            return Err(c.error("AToler", format!("must be positive, found {AToler}")));
        }

        // Tip- and hub-loss lines: decoded only for EQUIL, as AeroDyn does.
        let (ln, tok, _) = c.token("TLModel")?;
        at("TLModel", &c);
        let up = tok.to_ascii_uppercase();
        let mut TLModel = TipLoss::None;
        if !InfModel.DynInfl() {
            TLModel = if up == "NONE" {
                TipLoss::None
            } else if up.starts_with("PRAND") {
                TipLoss::Prandtl
            } else if up.starts_with("GTECH") {
                TipLoss::GTech
            } else {
                return Err(InputError::expected(path, Some(ln), "TLModel", "one of PRANDtl, GTECH, NONE", &tok));
            };
        }
        let (ln, tok, _) = c.token("HLModel")?;
        at("HLModel", &c);
        let up = tok.to_ascii_uppercase();
        let mut HLModel = HubLoss::None;
        if !InfModel.DynInfl() {
            HLModel = if up == "NONE" {
                HubLoss::None
            } else if up.starts_with("PRAND") {
                HubLoss::Prandtl
            } else {
                return Err(InputError::expected(path, Some(ln), "HLModel", "one of PRANDtl, NONE", &tok));
            };
        }

        let WindFile = c.string("WindFile")?.trim_end().to_string();
        at("WindFile", &c);
        let wind_line = c.last_line_no();

        let HH = real(&mut c, "HH")?;
        at("HH", &c);
        if !(HH > 0.0) {
            return Err(c.error("HH", format!("must be positive, found {HH}")));
        }

        // Tower: the whole line is searched for NEWTOWER, otherwise it holds TwrShad.
        let (ln, tline) = c.line("TwrShad")?;
        let Tower = if tline.to_ascii_uppercase().contains("NEWTOWER") {
            at("NEWTOWER", &c);
            let TwrPotent = c.logical("TwrPotent")?;
            at("TwrPotent", &c);
            let TwrShadow = c.logical("TwrShadow")?;
            at("TwrShadow", &c);
            let TwrFile = c.string("TwrFile")?.trim_end().to_string();
            at("TwrFile", &c);
            let tln = c.last_line_no();
            // Read after the airfoils in AeroDyn; the order does not matter for the result.
            let tower = if TwrPotent || TwrShadow {
                let p = paths::resolve(path, tln, "TwrFile", &TwrFile)?;
                Some(AeroTowerFile::read(&p).map_err(|e| named_at(e, path, tln, "TwrFile"))?)
            } else {
                None
            };
            TowerInfluence::NewTower { TwrPotent, TwrShadow, TwrFile, tower }
        } else {
            at("TwrShad", &c);
            let first = items(tline).into_iter().next();
            let text = first.as_ref().map(|i| i.text).unwrap_or("");
            if text.starts_with(['F', 'T', 'f', 't']) {
                return Err(InputError::expected(path, Some(ln), "TwrShad", "real", text));
            }
            let mut TwrShad = match first {
                Some(ref it) if !it.quoted => parse_real(it.text),
                _ => None,
            }
            .ok_or_else(|| InputError::expected(path, Some(ln), "TwrShad", "real", text))?;
            if TwrShad >= 1.0 {
                log::warn!(
                    "{}:{ln}: TwrShad {TwrShad} >= 1 is not allowed; using 0.3 as AeroDyn does",
                    path.display()
                );
                TwrShad = 0.3;
            }
            let mut ShadHWid = real(&mut c, "ShadHWid")?;
            at("ShadHWid", &c);
            if ShadHWid <= 0.0 {
                log::warn!(
                    "{}:{}: ShadHWid {ShadHWid} <= 0 is not allowed; using 1.0 as AeroDyn does",
                    path.display(),
                    c.last_line_no()
                );
                ShadHWid = 1.0;
            }
            let T_Shad_Refpt = real(&mut c, "T_Shad_Refpt")?;
            at("T_Shad_Refpt", &c);
            // TShadC2 = TwrShad sqrt(|T_Shad_Refpt|) vanishes with T_Shad_Refpt, and AeroDyn then
            // skips the shadow altogether (TShadC1 becomes infinite but is never used).
            if T_Shad_Refpt == 0.0 && TwrShad > 0.0 {
                log::warn!(
                    "{}:{}: T_Shad_Refpt = 0 turns the tower shadow off (AeroDyn's wake strength is TwrShad*sqrt(|T_Shad_Refpt|))",
                    path.display(),
                    c.last_line_no()
                );
            }
            TowerInfluence::Shadow { TwrShad, ShadHWid, T_Shad_Refpt }
        };

        let AirDens = real(&mut c, "AirDens")?;
        at("AirDens", &c);
        if AirDens < 0.0 {
            return Err(c.error("AirDens", format!("must not be negative, found {AirDens}")));
        }
        if AirDens == 0.0 && InfModel.DynInfl() {
            log::warn!(
                "{}:{}: AirDens is zero; dynamic inflow turned off as AeroDyn does",
                path.display(),
                c.last_line_no()
            );
            InfModel = InfModel::Equil;
        }
        let KinVisc = real(&mut c, "KinVisc")?;
        at("KinVisc", &c);
        if !(KinVisc > 0.0) {
            return Err(c.error("KinVisc", format!("must be positive, found {KinVisc}")));
        }
        let DTAero = real(&mut c, "DTAero")?;
        at("DTAero", &c);
        if !(DTAero > 0.0) {
            return Err(c.error("DTAero", format!("must be positive, found {DTAero}")));
        }
        let nf = c.int("NumFoil")?;
        at("NumFoil", &c);
        if nf < 1 {
            return Err(c.error("NumFoil", format!("must be a positive integer, found {nf}")));
        }
        if nf > 10_000 {
            return Err(c.error("NumFoil", format!("{nf} airfoil files is not plausible")));
        }
        let NumFoil = nf as usize;
        let mut FoilNm = Vec::with_capacity(NumFoil);
        let mut foil_lines = Vec::with_capacity(NumFoil);
        for i in 0..NumFoil {
            let var = format!("FoilNm({})", i + 1);
            // Fortran character variables cannot keep trailing blanks.
            FoilNm.push(c.string(&var)?.trim_end().to_string());
            foil_lines.push(c.last_line_no());
            at(&var, &c);
        }

        let ne = c.int("BldNodes")?;
        at("BldNodes", &c);
        if ne < 1 {
            return Err(c.error("BldNodes", format!("must be at least 1, found {ne}")));
        }
        if ne > 100_000 {
            return Err(c.error("BldNodes", format!("{ne} blade elements is not plausible")));
        }
        let BldNodes = ne as usize;
        c.comment("element table header")?;

        let mut elements = Vec::with_capacity(BldNodes);
        for i in 0..BldNodes {
            let var = format!("RNodes({})", i + 1);
            let (ln, row) = c.line(&var).map_err(|_| {
                InputError::invalid(
                    path,
                    Some(c.line_no()),
                    "RNodes, AeroTwst, DRNodes, Chord, NFoil",
                    format!("row {} of {BldNodes} (BldNodes) expected, found end of file", i + 1),
                )
            })?;
            at(&var, &c);
            elements.push(parse_element(path, ln, row, NumFoil)?);
        }

        // The optional MultiTab word: the first word of the next non-blank line.
        let mut multitab_word: Option<(usize, String)> = None;
        while let Some(l) = c.peek_line() {
            let n = c.line_no();
            c.line("MultiTab")?;
            if let Some(it) = items(l).into_iter().next() {
                multitab_word = Some((n, it.text.to_string()));
                break;
            }
        }

        // Airfoils (READFL), relative to the AeroDyn file.
        let opts = AirfoilOptions { use_cm: UseCm, dstall: StallMod == StallMod::Beddoes };
        let mut airfoils = Vec::with_capacity(NumFoil);
        for (i, (name, &ln)) in FoilNm.iter().zip(&foil_lines).enumerate() {
            let var = format!("FoilNm({})", i + 1);
            let p = paths::resolve(path, ln, &var, name)?;
            airfoils.push(AirfoilFile::read_with(&p, opts).map_err(|e| named_at(e, path, ln, &var))?);
        }

        let multi = airfoils.iter().any(|a| a.NTables > 1);
        let MultiTab = match (&multitab_word, multi) {
            (_, false) => MultiTab::Single,
            (None, true) => {
                log::warn!(
                    "{}: no multiple-table option after the element table; only the first table of each airfoil file is used",
                    path.display()
                );
                MultiTab::Single
            }
            (Some((ln, w)), true) => match w.to_ascii_uppercase().as_str() {
                "USER" => {
                    // AeroDyn starts the user metric at 0: it must lie within every file's IDs.
                    for (k, a) in airfoils.iter().enumerate() {
                        if a.NTables > 1 {
                            let lo = a.tables[0].MulTabMet;
                            let hi = a.tables[a.NTables - 1].MulTabMet;
                            if !(lo <= 0.0 && 0.0 <= hi) {
                                return Err(InputError::invalid(
                                    path,
                                    Some(*ln),
                                    "MultiTab",
                                    format!(
                                        "USER interpolation starts at 0, outside the table IDs {lo} to {hi} of airfoil file {} ({})",
                                        k + 1,
                                        a.path.display()
                                    ),
                                ));
                            }
                        }
                    }
                    MultiTab::User
                }
                "RENUM" => MultiTab::ReNum,
                "SINGLE" => MultiTab::Single,
                _ => {
                    return Err(InputError::expected(path, Some(*ln), "MultiTab", "one of SINGLE, USER, RENUM", w));
                }
            },
        };

        let Wind = wind_kind_named(path, wind_line, "WindFile", &WindFile)?;

        Ok(AeroDynInput {
            path: path.to_path_buf(),
            Title,
            SysUnits: "SI".to_string(),
            StallMod,
            UseCm,
            InfModel,
            IndModel,
            AToler,
            TLModel,
            HLModel,
            WindFile,
            Wind,
            HH,
            Tower,
            AirDens,
            KinVisc,
            DTAero,
            NumFoil,
            FoilNm,
            airfoils,
            BldNodes,
            elements,
            MultiTab,
            lines,
        })
    }
}

/// A real that must be finite (an overflowing literal such as `1e400` reads as infinity).
fn real(c: &mut Cursor, name: &str) -> Result<f64, InputError> {
    let v = c.real(name)?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(c.error(name, format!("must be a finite number, found {v}")))
    }
}

/// Adds to an error from a named file the line of the AeroDyn file that named it.
fn named_at(mut e: InputError, referrer: &Path, line: usize, variable: &str) -> InputError {
    if e.file != referrer {
        e.message = format!("{} (file named by {variable} at {}:{line})", e.message, referrer.display());
    }
    e
}

/// One element row: `RNodes AeroTwst DRNodes Chord NFoil [PRINT|NOPRINT] [WIND|NOWIND]`.
fn parse_element(path: &Path, ln: usize, row: &str, num_foil: usize) -> Result<BladeElement, InputError> {
    let var = "RNodes, AeroTwst, DRNodes, Chord, NFoil";
    let toks = items(row);
    if toks.len() < 5 {
        return Err(InputError::invalid(
            path,
            Some(ln),
            var,
            format!(
                "(5 values) expected, found {}: \"{}\"",
                toks.len(),
                crate::error::truncate_for_message(row.trim(), 60)
            ),
        ));
    }
    let r = parse_reals(path, ln, row, var, 4)?;
    if let Some(k) = r.iter().position(|v| !v.is_finite()) {
        let names = ["RNodes", "AeroTwst", "DRNodes", "Chord"];
        return Err(InputError::invalid(path, Some(ln), names[k], format!("must be a finite number, found {}", r[k])));
    }
    let nf_text = toks[4].text;
    let nf = parse_int(nf_text).ok_or_else(|| InputError::expected(path, Some(ln), "NFoil", "integer", nf_text))?;
    if !(r[3] > 0.0) {
        return Err(InputError::invalid(path, Some(ln), "Chord", format!("must be larger than 0, found {}", r[3])));
    }
    if nf < 1 || nf as u64 > num_foil as u64 {
        return Err(InputError::invalid(
            path,
            Some(ln),
            "NFoil",
            format!("must be an airfoil file number between 1 and {num_foil} (NumFoil), found {nf}"),
        ));
    }
    if !(r[0] > 0.0) {
        return Err(InputError::invalid(path, Some(ln), "RNodes", format!("must be positive, found {}", r[0])));
    }
    if !(r[2] > 0.0) {
        return Err(InputError::invalid(path, Some(ln), "DRNodes", format!("must be positive, found {}", r[2])));
    }
    let up = row.to_ascii_uppercase();
    Ok(BladeElement {
        RNodes: r[0],
        AeroTwst: r[1] * D2R,
        DRNodes: r[2],
        Chord: r[3],
        NFoil: nf as usize,
        PrnElm: flag_word(&up, "PRINT"),
        PrnWnd: flag_word(&up, "WIND"),
    })
}

/// AeroDyn's print flags: the first occurrence of `word` in the upper-cased line counts, unless
/// the two characters before it are `NO`.
fn flag_word(up: &str, word: &str) -> bool {
    match up.find(word) {
        Some(i) => !(i >= 2 && &up.as_bytes()[i - 2..i] == b"NO"),
        None => false,
    }
}

impl AeroTowerFile {
    /// Reads an AeroDyn 13 tower file (`READTwr`).
    pub fn read(path: &Path) -> Result<AeroTowerFile, InputError> {
        let src = SourceFile::read(path)?;
        Self::parse(&src)
    }

    /// Parses a tower file already in memory (`READTwr`).
    pub fn parse(src: &SourceFile) -> Result<AeroTowerFile, InputError> {
        let path = src.path.as_path();
        if src.lines.is_empty() {
            return Err(InputError::invalid(path, None, "Title", "expected, found an empty file"));
        }
        let mut c = src.cursor();
        c.skip(2, "title line")?;
        let count = |c: &mut Cursor, name: &str| -> Result<usize, InputError> {
            let v = c.int(name)?;
            if v < 1 {
                return Err(c.error(name, format!("must be greater than zero, found {v}")));
            }
            if v > 100_000 {
                return Err(c.error(name, format!("{v} is not plausible")));
            }
            Ok(v as usize)
        };
        let NTwrHt = count(&mut c, "NTwrHt")?;
        let NTwrRe = count(&mut c, "NTwrRe")?;
        let NTwrCD = count(&mut c, "NTwrCD")?;
        let Tower_Wake_Constant = real(&mut c, "Tower_Wake_Constant")?;
        c.skip(2, "distributed tower properties header")?;
        let mut TwrHtFr = Vec::with_capacity(NTwrHt);
        let mut TwrWid = Vec::with_capacity(NTwrHt);
        let mut NTwrCDCol = Vec::with_capacity(NTwrHt);
        let var = "TwrHtFr, TwrWid, NTwrCDCol";
        for i in 0..NTwrHt {
            let (ln, row) = c.line(var)?;
            let v = parse_reals(path, ln, row, var, 2)?;
            if v.iter().any(|x| !x.is_finite()) {
                return Err(InputError::invalid(path, Some(ln), var, "values must be finite numbers"));
            }
            let toks = items(row);
            let col_text = toks.get(2).map(|t| t.text).unwrap_or("");
            let col = parse_int(col_text).ok_or_else(|| InputError::expected(path, Some(ln), "NTwrCDCol", "integer", col_text))?;
            if !(0.0..=1.0).contains(&v[0]) {
                return Err(InputError::invalid(path, Some(ln), "TwrHtFr", format!("must be between 0 and 1, found {}", v[0])));
            }
            if i > 0 && v[0] <= TwrHtFr[i - 1] {
                return Err(InputError::invalid(path, Some(ln), "TwrHtFr", "must increase from row to row"));
            }
            if !(v[1] > 0.0) {
                return Err(InputError::invalid(path, Some(ln), "TwrWid", format!("must be positive, found {}", v[1])));
            }
            if col < 1 || col as u64 > NTwrCD as u64 {
                return Err(InputError::invalid(
                    path,
                    Some(ln),
                    "NTwrCDCol",
                    format!("must be between 1 and {NTwrCD} (NTwrCD), found {col}"),
                ));
            }
            TwrHtFr.push(v[0]);
            TwrWid.push(v[1]);
            NTwrCDCol.push(col as usize);
        }
        c.skip(2, "Re vs CD properties header")?;
        let mut TwrRe = Vec::with_capacity(NTwrRe);
        let mut TwrCD = Vec::with_capacity(NTwrRe);
        for _ in 0..NTwrRe {
            let v = c.reals("TwrRe, TwrCD", NTwrCD + 1)?;
            if v.iter().any(|x| !x.is_finite()) {
                return Err(c.error("TwrRe, TwrCD", "values must be finite numbers"));
            }
            TwrRe.push(v[0]);
            TwrCD.push(v[1..].to_vec());
        }
        Ok(AeroTowerFile {
            path: path.to_path_buf(),
            NTwrHt,
            NTwrRe,
            NTwrCD,
            Tower_Wake_Constant,
            TwrHtFr,
            TwrWid,
            NTwrCDCol,
            TwrRe,
            TwrCD,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn print_flags() {
        assert!(flag_word("1 2 3 4 9   PRINT", "PRINT"));
        assert!(!flag_word("1 2 3 4 9 NOPRINT", "PRINT"));
        assert!(!flag_word("1 2 3 4 9", "PRINT"));
        assert!(flag_word("1 2 3 4 9 NOPRINT WIND", "WIND"));
        assert!(!flag_word("1 2 3 4 9 PRINT NOWIND", "WIND"));
    }

    #[test]
    fn element_rows() {
        let p = Path::new("ad.ipt");
        let e = parse_element(p, 30, "1.81265  5.80    1.2573  0.859   1   NOPRINT", 10).unwrap();
        assert_eq!(e.NFoil, 1);
        assert!((e.AeroTwst - 5.8 * D2R).abs() < 1e-15);
        assert!(!e.PrnElm);
        let err = parse_element(p, 31, "1.8 5.8 1.2 0.0 1", 10).unwrap_err().to_string();
        assert_eq!(err, "ad.ipt:31: Chord must be larger than 0, found 0");
        let err = parse_element(p, 32, "1.8 5.8 1.2 0.5 11", 10).unwrap_err().to_string();
        assert!(err.starts_with("ad.ipt:32: NFoil must be an airfoil file number between 1 and 10"), "{err}");
        let err = parse_element(p, 33, "1.8 5.8 1.2 0.5", 10).unwrap_err().to_string();
        assert!(err.starts_with("ad.ipt:33: RNodes, AeroTwst, DRNodes, Chord, NFoil (5 values) expected, found 4"), "{err}");
        let err = parse_element(p, 34, "1.8 5.8 1.2 0.5 1.0", 10).unwrap_err().to_string();
        assert_eq!(err, "ad.ipt:34: NFoil (integer) expected, found \"1.0\"");
    }

    #[test]
    fn tower_file() {
        let text = "t1\nt2\n3 NTwrHt\n2 NTwrRe\n2 NTwrCD\n0.1 Tower_Wake_Constant\nh1\nh2\n0.0 4.0 1\n0.5 3.5 2\n1.0 3.0 2\nh3\nh4\n1e5 1.2 0.8\n1e6 0.6 0.5\n";
        let src = SourceFile::from_str(Path::new("twr.dat"), text);
        let t = AeroTowerFile::parse(&src).unwrap();
        assert_eq!(t.NTwrHt, 3);
        assert_eq!(t.NTwrCDCol, vec![1, 2, 2]);
        assert_eq!(t.TwrCD[1], vec![0.6, 0.5]);
        let bad = text.replace("0.5 3.5 2", "0.5 3.5 3");
        let e = AeroTowerFile::parse(&SourceFile::from_str(Path::new("twr.dat"), &bad)).unwrap_err().to_string();
        assert_eq!(e, "twr.dat:10: NTwrCDCol must be between 1 and 2 (NTwrCD), found 3");
    }
}
