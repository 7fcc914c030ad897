//! TurbSim primary input files (`.inp`), both layouts (TurbSim's `ReadInputFile`).
//!
//! * v1.50 (2009, the FAST v7 era): title, comment, then the runtime options starting at
//!   `RandSeed1`; the coherence parameters `IncDec1..3` and `CohExp` close the non-IEC section.
//! * v2.00 (2014-2016): a header line, the title, then `Echo` before `RandSeed1`; `UserFile`
//!   after `TurbModel`, `ProfileFile` after `WindProfileType`, and a "Spatial Coherence
//!   Parameters" section (`SCMod1..3`, `InCDec1..3`, `CohExp`).
//!
//! The layout is told by the label of line 4 (`Echo` in v2.00). Values that may be "default"
//! are `Option`s (`None` = default). The coherent-turbulence section is not read (nothing here
//! writes `.cts` files). Every value keeps its line in [`TurbSimInput::lines`] so that later
//! checks can name it.

use std::path::{Path, PathBuf};

use super::grammar::{items, parse_int, parse_logical, parse_real, Cursor, LineMap, SourceFile};
use crate::error::InputError;

/// Which TurbSim version's input layout the file follows.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    V150,
    V200,
}

/// RandSeed2: a second seed for the compiler's intrinsic generator, or an alternative pRNG.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RandSeed2 {
    /// An integer: TurbSim seeds the Fortran intrinsic generator with it.
    Seed(i64),
    /// "RANLUX": Lüscher's generator at luxury level 3.
    Ranlux,
    /// "RNSNLW": Sandia's SNLWIND-3D generator.
    Rnsnlw,
}

/// The variables of a TurbSim input file, by TurbSim's names.
#[allow(non_snake_case)]
#[derive(Debug, Clone, PartialEq)]
pub struct TurbSimInput {
    pub path: PathBuf,
    pub layout: Layout,
    /// The description line (the title).
    pub title: String,
    pub Echo: bool,
    pub RandSeed1: i64,
    pub RandSeed2: RandSeed2,
    pub WrBHHTP: bool,
    pub WrFHHTP: bool,
    pub WrADHH: bool,
    pub WrADFF: bool,
    pub WrBLFF: bool,
    pub WrADTWR: bool,
    pub WrFMTFF: bool,
    pub WrACT: bool,
    pub Clockwise: bool,
    pub ScaleIEC: i64,
    pub NumGrid_Z: i64,
    pub NumGrid_Y: i64,
    pub TimeStep: f64,
    pub AnalysisTime: f64,
    /// `None` for "ALL" (a periodic file).
    pub UsableTime: Option<f64>,
    pub HubHt: f64,
    pub GridHeight: f64,
    pub GridWidth: f64,
    pub VFlowAng: f64,
    pub HFlowAng: f64,
    /// Upper-cased.
    pub TurbModel: String,
    pub UserFile: Option<String>,
    /// As written (e.g. `1-ED3`), upper-cased.
    pub IECstandard: String,
    /// As written, upper-cased: `A`, `B`, `C` or a percentage.
    pub IECturbc: String,
    /// As written, upper-cased (`NTM`, `1ETM`, `2EWM50`, ...).
    pub IEC_WindType: String,
    pub ETMc: Option<f64>,
    /// Upper-cased.
    pub WindProfileType: Option<String>,
    pub ProfileFile: Option<String>,
    pub RefHt: f64,
    pub URef: Option<f64>,
    pub ZJetMax: Option<f64>,
    pub PLExp: Option<f64>,
    pub Z0: Option<f64>,
    pub Latitude: Option<f64>,
    pub RICH_NO: f64,
    pub UStar: Option<f64>,
    pub ZI: Option<f64>,
    /// Upper-cased text ("default", "none" or a number).
    pub PC_UW: String,
    pub PC_UV: String,
    pub PC_VW: String,
    /// Coherence models of u, v, w (v2.00 only), upper-cased.
    pub SCMod: [Option<String>; 3],
    /// Coherence decrement and offset parameter of u, v, w.
    pub InCDec: [Option<(f64, f64)>; 3],
    pub CohExp: Option<f64>,
    /// The line of each variable.
    pub lines: LineMap,
}

/// Is this item TurbSim's "default"?
fn is_default(text: &str) -> bool {
    text.trim().eq_ignore_ascii_case("default")
}

struct Reader<'a> {
    cur: Cursor<'a>,
    lines: LineMap,
}

impl<'a> Reader<'a> {
    fn first(&mut self, var: &str) -> Result<(usize, String), InputError> {
        let (n, l) = self.cur.line(var)?;
        self.lines.insert(var, n);
        match items(l).into_iter().next() {
            Some(it) => Ok((n, it.text.to_string())),
            None => Err(InputError::expected(self.cur.path(), Some(n), var, "value", l.trim())),
        }
    }
    fn err(&self, n: usize, var: &str, what: &str, found: &str) -> InputError {
        InputError::expected(self.cur.path(), Some(n), var, what, found)
    }
    fn logical(&mut self, var: &str) -> Result<bool, InputError> {
        let (n, t) = self.first(var)?;
        parse_logical(&t).ok_or_else(|| self.err(n, var, "logical", &t))
    }
    fn int(&mut self, var: &str) -> Result<i64, InputError> {
        let (n, t) = self.first(var)?;
        parse_int(&t).ok_or_else(|| self.err(n, var, "integer", &t))
    }
    fn real(&mut self, var: &str) -> Result<f64, InputError> {
        let (n, t) = self.first(var)?;
        parse_real(&t).ok_or_else(|| self.err(n, var, "real", &t))
    }
    fn real_or_default(&mut self, var: &str) -> Result<Option<f64>, InputError> {
        let (n, t) = self.first(var)?;
        if is_default(&t) {
            return Ok(None);
        }
        parse_real(&t).map(Some).ok_or_else(|| self.err(n, var, "real or \"default\"", &t))
    }
    fn string(&mut self, var: &str) -> Result<String, InputError> {
        Ok(self.first(var)?.1)
    }
    fn upper(&mut self, var: &str) -> Result<String, InputError> {
        Ok(self.first(var)?.1.trim().to_ascii_uppercase())
    }
    fn upper_or_default(&mut self, var: &str) -> Result<Option<String>, InputError> {
        let t = self.upper(var)?;
        Ok(if is_default(&t) { None } else { Some(t) })
    }
    /// Coherence parameters: "default", or two reals in one quoted item ("10.0 0.3e-3") or as
    /// two items.
    fn coh_pair(&mut self, var: &str) -> Result<Option<(f64, f64)>, InputError> {
        let (n, l) = self.cur.line(var)?;
        self.lines.insert(var, n);
        let its = items(l);
        let first = its.first().map(|i| i.text).unwrap_or("");
        if is_default(first) {
            return Ok(None);
        }
        let mut vals = Vec::new();
        for it in &its {
            for w in it.text.split([' ', ',', '\t']).filter(|w| !w.is_empty()) {
                match parse_real(w) {
                    Some(v) => vals.push(v),
                    None => break,
                }
            }
            if vals.len() >= 2 || !it.quoted && vals.is_empty() {
                break;
            }
        }
        if vals.len() < 2 {
            return Err(self.err(n, var, "two reals (decrement, offset) or \"default\"", l.trim()));
        }
        Ok(Some((vals[0], vals[1])))
    }
}

impl TurbSimInput {
    /// Reads a TurbSim input file (either layout).
    pub fn read(path: &Path) -> Result<TurbSimInput, InputError> {
        let src = SourceFile::read(path)?;
        Self::parse(&src)
    }

    /// Parses a TurbSim input file held in memory.
    #[allow(non_snake_case)]
    pub fn parse(src: &SourceFile) -> Result<TurbSimInput, InputError> {
        let layout = match src.lines.get(3).and_then(|l| items(l).get(1).map(|i| i.text.to_ascii_uppercase())) {
            Some(ref s) if s == "ECHO" => Layout::V200,
            _ => Layout::V150,
        };
        let mut r = Reader { cur: src.cursor(), lines: LineMap::default() };
        let title = match layout {
            Layout::V150 => {
                let t = r.cur.comment("title")?.trim().to_string();
                r.cur.skip(2, "Runtime Options header")?;
                t
            }
            Layout::V200 => {
                r.cur.skip(1, "TurbSim header")?;
                let t = r.cur.comment("title")?.trim().to_string();
                r.cur.skip(1, "Runtime Options header")?;
                t
            }
        };
        let Echo = if layout == Layout::V200 { r.logical("Echo")? } else { false };
        let RandSeed1 = r.int("RandSeed1")?;
        let (n, t) = r.first("RandSeed2")?;
        let RandSeed2 = match parse_int(&t) {
            Some(s) => RandSeed2::Seed(s),
            None => match t.trim().to_ascii_uppercase().as_str() {
                "RANLUX" => RandSeed2::Ranlux,
                "RNSNLW" => RandSeed2::Rnsnlw,
                _ => return Err(r.err(n, "RandSeed2", "integer, \"RANLUX\" or \"RNSNLW\"", &t)),
            },
        };
        if !(i32::MIN as i64..=i32::MAX as i64).contains(&RandSeed1) {
            return Err(InputError::invalid(src.path.as_path(), r.lines.get("RandSeed1"), "RandSeed1", format!("must be a 32-bit integer, found {RandSeed1}")));
        }
        let WrBHHTP = r.logical("WrBHHTP")?;
        let WrFHHTP = r.logical("WrFHHTP")?;
        let WrADHH = r.logical("WrADHH")?;
        let WrADFF = r.logical("WrADFF")?;
        let WrBLFF = r.logical("WrBLFF")?;
        let WrADTWR = r.logical("WrADTWR")?;
        let WrFMTFF = r.logical("WrFMTFF")?;
        let WrACT = r.logical("WrACT")?;
        let Clockwise = r.logical("Clockwise")?;
        let ScaleIEC = r.int("ScaleIEC")?;
        r.cur.skip(2, "Turbine/Model Specifications header")?;
        let NumGrid_Z = r.int("NumGrid_Z")?;
        let NumGrid_Y = r.int("NumGrid_Y")?;
        let TimeStep = r.real("TimeStep")?;
        let AnalysisTime = r.real("AnalysisTime")?;
        let (n, t) = r.first("UsableTime")?;
        let UsableTime = if t.trim().eq_ignore_ascii_case("ALL") {
            None
        } else {
            Some(parse_real(&t).ok_or_else(|| r.err(n, "UsableTime", "real or \"ALL\"", &t))?)
        };
        let HubHt = r.real("HubHt")?;
        let GridHeight = r.real("GridHeight")?;
        let GridWidth = r.real("GridWidth")?;
        let VFlowAng = r.real("VFlowAng")?;
        let HFlowAng = r.real("HFlowAng")?;
        r.cur.skip(2, "Meteorological Boundary Conditions header")?;
        let TurbModel = r.upper("TurbModel")?;
        let UserFile = if layout == Layout::V200 { Some(r.string("UserFile")?) } else { None };
        let IECstandard = r.upper("IECstandard")?;
        let IECturbc = r.upper("IECturbc")?;
        let IEC_WindType = r.upper("IEC_WindType")?;
        let ETMc = r.real_or_default("ETMc")?;
        let WindProfileType = r.upper_or_default("WindProfileType")?;
        let ProfileFile = if layout == Layout::V200 { Some(r.string("ProfileFile")?) } else { None };
        let RefHt = r.real("RefHt")?;
        let URef = r.real_or_default("URef")?;
        let ZJetMax = r.real_or_default("ZJetMax")?;
        let PLExp = r.real_or_default("PLExp")?;
        let Z0 = r.real_or_default("Z0")?;
        r.cur.skip(2, "Non-IEC Meteorological Boundary Conditions header")?;
        let Latitude = r.real_or_default("Latitude")?;
        let RICH_NO = r.real("RICH_NO")?;
        let UStar = r.real_or_default("UStar")?;
        let ZI = r.real_or_default("ZI")?;
        let PC_UW = r.upper("PC_UW")?;
        let PC_UV = r.upper("PC_UV")?;
        let PC_VW = r.upper("PC_VW")?;
        let mut SCMod: [Option<String>; 3] = [None, None, None];
        let mut InCDec = [None; 3];
        match layout {
            Layout::V150 => {
                for (k, name) in ["IncDec1", "IncDec2", "IncDec3"].iter().enumerate() {
                    InCDec[k] = r.coh_pair(name)?;
                }
            }
            Layout::V200 => {
                r.cur.skip(2, "Spatial Coherence Parameters header")?;
                for (k, name) in ["SCMod1", "SCMod2", "SCMod3"].iter().enumerate() {
                    SCMod[k] = r.upper_or_default(name)?;
                }
                for (k, name) in ["InCDec1", "InCDec2", "InCDec3"].iter().enumerate() {
                    InCDec[k] = r.coh_pair(name)?;
                }
            }
        }
        let CohExp = r.real_or_default("CohExp")?;
        Ok(TurbSimInput {
            path: src.path.clone(),
            layout,
            title,
            Echo,
            RandSeed1,
            RandSeed2,
            WrBHHTP,
            WrFHHTP,
            WrADHH,
            WrADFF,
            WrBLFF,
            WrADTWR,
            WrFMTFF,
            WrACT,
            Clockwise,
            ScaleIEC,
            NumGrid_Z,
            NumGrid_Y,
            TimeStep,
            AnalysisTime,
            UsableTime,
            HubHt,
            GridHeight,
            GridWidth,
            VFlowAng,
            HFlowAng,
            TurbModel,
            UserFile,
            IECstandard,
            IECturbc,
            IEC_WindType,
            ETMc,
            WindProfileType,
            ProfileFile,
            RefHt,
            URef,
            ZJetMax,
            PLExp,
            Z0,
            Latitude,
            RICH_NO,
            UStar,
            ZI,
            PC_UW,
            PC_UV,
            PC_VW,
            SCMod,
            InCDec,
            CohExp,
            lines: r.lines,
        })
    }

    /// An error at the line of `variable`.
    pub fn error(&self, variable: &str, message: impl Into<String>) -> InputError {
        InputError::invalid(&self.path, self.lines.find(variable), variable, message)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const V150: &str = "TurbSim Input File. Valid for TurbSim v1.50\n\n---------Runtime Options---\n\
123456 RandSeed1 - x\n\"RanLux\" RandSeed2 - x\nFalse WrBHHTP\nFalse WrFHHTP\nTrue WrADHH\nFalse WrADFF\n\
True WrBLFF\nFalse WrADTWR\nFalse WrFMTFF\nFalse WrACT\nTrue Clockwise\n 0 ScaleIEC\n\n----Turbine----\n\
5 NumGrid_Z\n5 NumGrid_Y\n0.05 TimeStep\n600.0 AnalysisTime\n55.8 UsableTime\n37.00 HubHt\n30.00 GridHeight\n\
30.00 GridWidth\n5 VFlowAng\n10 HFlowAng\n\n----Met----\n\"IECKAI\" TurbModel\n\"1-ED3\" IECstandard\n\"C\" IECturbc\n\
NTM IEC_WindType\ndefault ETMc\ndefault WindProfileType\n10.00 RefHt\n6.0 URef\n350 ZJetMax\ndefault PLExp\ndefault Z0\n\n\
----Non-IEC----\ndefault Latitude\n0.05 RICH_NO\ndefault UStar\ndefault ZI\ndefault PC_UW\ndefault PC_UV\ndefault PC_VW\n\
\"10.0  0.3e-3\" IncDec1\ndefault IncDec2\ndefault IncDec3\ndefault CohExp\n";

    #[test]
    fn v150_layout() {
        let s = TurbSimInput::parse(&SourceFile::from_str(Path::new("k.inp"), V150)).unwrap();
        assert_eq!(s.layout, Layout::V150);
        assert_eq!(s.RandSeed2, RandSeed2::Ranlux);
        assert_eq!(s.NumGrid_Z, 5);
        assert_eq!(s.UsableTime, Some(55.8));
        assert_eq!(s.IECstandard, "1-ED3");
        assert_eq!(s.InCDec[0], Some((10.0, 0.3e-3)));
        assert_eq!(s.InCDec[1], None);
        assert_eq!(s.lines.get("HubHt"), Some(23));
        assert!(s.WrADHH && s.WrBLFF && s.Clockwise);
    }

    #[test]
    fn errors_name_file_line_variable() {
        let bad = V150.replace("0.05 TimeStep", "abc TimeStep");
        let e = TurbSimInput::parse(&SourceFile::from_str(Path::new("k.inp"), &bad)).unwrap_err();
        assert_eq!(e.to_string(), "k.inp:20: TimeStep (real) expected, found \"abc\"");
        let bad = V150.replace("\"RanLux\" RandSeed2", "Mersenne RandSeed2");
        let e = TurbSimInput::parse(&SourceFile::from_str(Path::new("k.inp"), &bad)).unwrap_err();
        assert!(e.to_string().starts_with("k.inp:5: RandSeed2"), "{e}");
        let short: String = V150.lines().take(29).map(|l| format!("{l}\n")).collect();
        let e = TurbSimInput::parse(&SourceFile::from_str(Path::new("k.inp"), &short)).unwrap_err();
        assert!(e.to_string().contains("k.inp:30: TurbModel"), "{e}");
    }
}
