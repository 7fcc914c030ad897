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
    /// AD_GetInput's order, one function per group of lines (the errors name file, line and
    /// variable as each line is read).
    pub fn parse(src: &SourceFile) -> Result<AeroDynInput, InputError> {
        let path = src.path.as_path();
        if src.lines.is_empty() {
            return Err(InputError::invalid(path, None, "Title", "expected, found an empty file"));
        }
        let mut r = Sections { c: src.cursor(), lines: LineMap::default(), path };
        let Title = r.title_and_units()?;
        let m = r.models()?;
        let (TLModel, HLModel) = r.loss_models(m.InfModel)?;
        let WindFile = r.c.string("WindFile")?.trim_end().to_string();
        r.at("WindFile");
        let wind_line = r.c.last_line_no();
        let HH = real(&mut r.c, "HH")?;
        r.at("HH");
        if !(HH > 0.0) {
            return Err(r.c.error("HH", format!("must be positive, found {HH}")));
        }
        let Tower = r.tower()?;
        let mut InfModel = m.InfModel;
        let (AirDens, KinVisc, DTAero) = r.air_and_step(&mut InfModel)?;
        let (FoilNm, foil_lines) = r.foil_names()?;
        let NumFoil = FoilNm.len();
        let elements = r.element_table(NumFoil)?;
        let BldNodes = elements.len();
        let multitab_word = r.multitab_word()?;
        let opts = AirfoilOptions { use_cm: m.UseCm, dstall: m.StallMod == StallMod::Beddoes };
        let airfoils = read_airfoils(path, &FoilNm, &foil_lines, opts)?;
        let MultiTab = multi_tab(path, multitab_word, &airfoils)?;
        let Wind = wind_kind_named(path, wind_line, "WindFile", &WindFile)?;

        Ok(AeroDynInput {
            path: path.to_path_buf(),
            Title,
            SysUnits: "SI".to_string(),
            StallMod: m.StallMod,
            UseCm: m.UseCm,
            InfModel,
            IndModel: m.IndModel,
            AToler: m.AToler,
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
            lines: r.lines,
        })
    }
}

/// The model lines AD_GetInput reads after SysUnits (StallMod .. AToler).
struct Models {
    StallMod: StallMod,
    UseCm: bool,
    InfModel: InfModel,
    IndModel: IndModel,
    AToler: f64,
}

/// The AeroDyn file being read: its cursor and the line of each variable read so far.
struct Sections<'a> {
    c: Cursor<'a>,
    lines: LineMap,
    path: &'a Path,
}

impl<'a> Sections<'a> {
    /// Records that `name` was read from the line just consumed.
    fn at(&mut self, name: &str) {
        self.lines.insert(name, self.c.last_line_no());
    }

    /// AD_GetInput: the title line and SysUnits.
    fn title_and_units(&mut self) -> Result<String, InputError> {
        let Title = self.c.line("Title")?.1.trim_end().to_string();
        self.at("Title");
        // SysUnits: AeroDyn compares only the first two characters with "SI".
        let (ln, tok, _) = self.c.token("SysUnits")?;
        self.at("SysUnits");
        if !tok.to_ascii_uppercase().starts_with("SI") {
            return Err(InputError::expected(self.path, Some(ln), "SysUnits", "one of SI; English units are not allowed", &tok));
        }
        Ok(Title)
    }

    /// AD_GetInput: StallMod, UseCm, InfModel, IndModel and AToler.
    fn models(&mut self) -> Result<Models, InputError> {
        let path = self.path;
        let StallMod = match self.c.keyword("StallMod", &["BEDDOES", "STEADY"])?.as_str() {
            "BEDDOES" => StallMod::Beddoes,
            _ => StallMod::Steady,
        };
        self.at("StallMod");
        let UseCm = self.c.keyword("UseCm", &["USE_CM", "NO_CM"])? == "USE_CM";
        self.at("UseCm");

        // InfModel: the first five characters choose, characters 6-7 qualify EQUIL.
        let (ln, tok, _) = self.c.token("InfModel")?;
        self.at("InfModel");
        let up = tok.to_ascii_uppercase();
        let InfModel = if up.starts_with("DYNIN") {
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

        let IndModel = match self.c.keyword("IndModel", &["NONE", "WAKE", "SWIRL"])?.as_str() {
            "NONE" => IndModel::None,
            "WAKE" => IndModel::Wake,
            _ => IndModel::Swirl,
        };
        self.at("IndModel");
        if IndModel == IndModel::None {
            log::warn!("{}:{}: IndModel NONE turns off all wake calculations", path.display(), self.c.last_line_no());
        }

        let AToler = real(&mut self.c, "AToler")?;
        self.at("AToler");
        if !(AToler > 0.0) {
            return Err(self.c.error("AToler", format!("must be positive, found {AToler}")));
        }
        Ok(Models { StallMod, UseCm, InfModel, IndModel, AToler })
    }

    /// AD_GetInput: the tip- and hub-loss lines, decoded only for EQUIL, as AeroDyn does.
    fn loss_models(&mut self, inf: InfModel) -> Result<(TipLoss, HubLoss), InputError> {
        let path = self.path;
        let (ln, tok, _) = self.c.token("TLModel")?;
        self.at("TLModel");
        let up = tok.to_ascii_uppercase();
        let mut TLModel = TipLoss::None;
        if !inf.DynInfl() {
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
        let (ln, tok, _) = self.c.token("HLModel")?;
        self.at("HLModel");
        let up = tok.to_ascii_uppercase();
        let mut HLModel = HubLoss::None;
        if !inf.DynInfl() {
            HLModel = if up == "NONE" {
                HubLoss::None
            } else if up.starts_with("PRAND") {
                HubLoss::Prandtl
            } else {
                return Err(InputError::expected(path, Some(ln), "HLModel", "one of PRANDtl, NONE", &tok));
            };
        }
        Ok((TLModel, HLModel))
    }

    /// AD_GetInput: the tower lines. The whole line is searched for NEWTOWER (AeroDyn 13's
    /// tower file, READTwr); otherwise it holds TwrShad, then ShadHWid and T_Shad_Refpt.
    fn tower(&mut self) -> Result<TowerInfluence, InputError> {
        let path = self.path;
        let (ln, tline) = self.c.line("TwrShad")?;
        if tline.to_ascii_uppercase().contains("NEWTOWER") {
            self.at("NEWTOWER");
            let TwrPotent = self.c.logical("TwrPotent")?;
            self.at("TwrPotent");
            let TwrShadow = self.c.logical("TwrShadow")?;
            self.at("TwrShadow");
            let TwrFile = self.c.string("TwrFile")?.trim_end().to_string();
            self.at("TwrFile");
            let tln = self.c.last_line_no();
            // Read after the airfoils in AeroDyn; the order does not matter for the result.
            let tower = if TwrPotent || TwrShadow {
                let p = paths::resolve(path, tln, "TwrFile", &TwrFile)?;
                Some(AeroTowerFile::read(&p).map_err(|e| named_at(e, path, tln, "TwrFile"))?)
            } else {
                None
            };
            return Ok(TowerInfluence::NewTower { TwrPotent, TwrShadow, TwrFile, tower });
        }
        self.at("TwrShad");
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
            log::warn!("{}:{ln}: TwrShad {TwrShad} >= 1 is not allowed; using 0.3 as AeroDyn does", path.display());
            TwrShad = 0.3;
        }
        let mut ShadHWid = real(&mut self.c, "ShadHWid")?;
        self.at("ShadHWid");
        if ShadHWid <= 0.0 {
            log::warn!(
                "{}:{}: ShadHWid {ShadHWid} <= 0 is not allowed; using 1.0 as AeroDyn does",
                path.display(),
                self.c.last_line_no()
            );
            ShadHWid = 1.0;
        }
        let T_Shad_Refpt = real(&mut self.c, "T_Shad_Refpt")?;
        self.at("T_Shad_Refpt");
        // TShadC2 = TwrShad sqrt(|T_Shad_Refpt|) vanishes with T_Shad_Refpt, and AeroDyn then
        // skips the shadow altogether (TShadC1 becomes infinite but is never used).
        if T_Shad_Refpt == 0.0 && TwrShad > 0.0 {
            log::warn!(
                "{}:{}: T_Shad_Refpt = 0 turns the tower shadow off (AeroDyn's wake strength is TwrShad*sqrt(|T_Shad_Refpt|))",
                path.display(),
                self.c.last_line_no()
            );
        }
        Ok(TowerInfluence::Shadow { TwrShad, ShadHWid, T_Shad_Refpt })
    }

    /// AD_GetInput: AirDens (zero turns DYNIN into EQUIL, as AeroDyn does), KinVisc, DTAero.
    fn air_and_step(&mut self, inf: &mut InfModel) -> Result<(f64, f64, f64), InputError> {
        let AirDens = real(&mut self.c, "AirDens")?;
        self.at("AirDens");
        if AirDens < 0.0 {
            return Err(self.c.error("AirDens", format!("must not be negative, found {AirDens}")));
        }
        if AirDens == 0.0 && inf.DynInfl() {
            log::warn!(
                "{}:{}: AirDens is zero; dynamic inflow turned off as AeroDyn does",
                self.path.display(),
                self.c.last_line_no()
            );
            *inf = InfModel::Equil;
        }
        let KinVisc = real(&mut self.c, "KinVisc")?;
        self.at("KinVisc");
        if !(KinVisc > 0.0) {
            return Err(self.c.error("KinVisc", format!("must be positive, found {KinVisc}")));
        }
        let DTAero = real(&mut self.c, "DTAero")?;
        self.at("DTAero");
        if !(DTAero > 0.0) {
            return Err(self.c.error("DTAero", format!("must be positive, found {DTAero}")));
        }
        Ok((AirDens, KinVisc, DTAero))
    }

    /// AD_GetInput: NumFoil and the airfoil file names, with the line of each name.
    fn foil_names(&mut self) -> Result<(Vec<String>, Vec<usize>), InputError> {
        let nf = self.c.int("NumFoil")?;
        self.at("NumFoil");
        if nf < 1 {
            return Err(self.c.error("NumFoil", format!("must be a positive integer, found {nf}")));
        }
        if nf > 10_000 {
            return Err(self.c.error("NumFoil", format!("{nf} airfoil files is not plausible")));
        }
        let NumFoil = nf as usize;
        let mut FoilNm = Vec::with_capacity(NumFoil);
        let mut foil_lines = Vec::with_capacity(NumFoil);
        for i in 0..NumFoil {
            let var = format!("FoilNm({})", i + 1);
            // Fortran character variables cannot keep trailing blanks.
            FoilNm.push(self.c.string(&var)?.trim_end().to_string());
            foil_lines.push(self.c.last_line_no());
            self.at(&var);
        }
        Ok((FoilNm, foil_lines))
    }

    /// AD_GetInput: BldNodes, the table header and the element rows.
    fn element_table(&mut self, num_foil: usize) -> Result<Vec<BladeElement>, InputError> {
        let path = self.path;
        let ne = self.c.int("BldNodes")?;
        self.at("BldNodes");
        if ne < 1 {
            return Err(self.c.error("BldNodes", format!("must be at least 1, found {ne}")));
        }
        if ne > 100_000 {
            return Err(self.c.error("BldNodes", format!("{ne} blade elements is not plausible")));
        }
        let BldNodes = ne as usize;
        self.c.comment("element table header")?;

        let mut elements = Vec::with_capacity(BldNodes);
        for i in 0..BldNodes {
            let var = format!("RNodes({})", i + 1);
            let (ln, row) = match self.c.line(&var) {
                Ok(l) => l,
                Err(_) => {
                    return Err(InputError::invalid(
                        path,
                        Some(self.c.line_no()),
                        "RNodes, AeroTwst, DRNodes, Chord, NFoil",
                        format!("row {} of {BldNodes} (BldNodes) expected, found end of file", i + 1),
                    ))
                }
            };
            self.at(&var);
            elements.push(parse_element(path, ln, row, num_foil)?);
        }
        Ok(elements)
    }

    /// The optional MultiTab word: the first word of the next non-blank line, with its line.
    fn multitab_word(&mut self) -> Result<Option<(usize, String)>, InputError> {
        while let Some(l) = self.c.peek_line() {
            let n = self.c.line_no();
            self.c.line("MultiTab")?;
            if let Some(it) = items(l).into_iter().next() {
                return Ok(Some((n, it.text.to_string())));
            }
        }
        Ok(None)
    }
}

/// READFL for every airfoil file, resolved relative to the AeroDyn file.
fn read_airfoils(path: &Path, names: &[String], lines: &[usize], opts: AirfoilOptions) -> Result<Vec<AirfoilFile>, InputError> {
    let mut airfoils = Vec::with_capacity(names.len());
    for (i, (name, &ln)) in names.iter().zip(lines).enumerate() {
        let var = format!("FoilNm({})", i + 1);
        let p = paths::resolve(path, ln, &var, name)?;
        airfoils.push(AirfoilFile::read_with(&p, opts).map_err(|e| named_at(e, path, ln, &var))?);
    }
    Ok(airfoils)
}

/// The multiple-table option AeroDyn applies: `Single` unless some airfoil file has several
/// tables; then the word after the element table (a missing word is `Single`, with a warning).
fn multi_tab(path: &Path, word: Option<(usize, String)>, airfoils: &[AirfoilFile]) -> Result<MultiTab, InputError> {
    let multi = airfoils.iter().any(|a| a.NTables > 1);
    Ok(match (&word, multi) {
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
    })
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
