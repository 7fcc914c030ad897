//! FAST v7 tower file, read as FAST's `GetTower` reads it.
//!
//! The distributed-property table has 4 columns for FAST and 10 when an ADAMS model is built
//! (ADAMSPrep 2 or 3, as in every CertTest deck): [`TowerFile::read_for`] follows that rule;
//! [`TowerFile::read`] requires the 4 FAST columns and keeps the 6 ADAMS columns of a row when
//! all of them are there. As in FAST, the adjustment factors AdjTwMa, AdjFASt and AdjSSSt are
//! applied to the mass and stiffness columns as they are read. Damping ratios stay in percent
//! (FAST applies the 0.01 in `Coeff`).
#![allow(non_snake_case)]

use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::input::grammar::{LineMap, SourceFile, Tracked};

/// FAST's `PolyOrd`: mode shapes are polynomials of degree 6 with coefficients for x^2..x^6.
pub const POLY_ORD: usize = 6;

/// The columns of the tower table read only for an ADAMS model.
#[derive(Debug, Clone, PartialEq)]
pub struct TowerAdamsCols {
    /// Tower torsional stiffness (N·m²).
    pub TwGJStif: f64,
    /// Tower extensional stiffness (N).
    pub TwEAStif: f64,
    /// Tower fore-aft (about yt) mass inertia per unit length (kg·m).
    pub TwFAIner: f64,
    /// Tower side-to-side (about xt) mass inertia per unit length (kg·m).
    pub TwSSIner: f64,
    /// Tower fore-aft mass-centre offset (m).
    pub TwFAcgOf: f64,
    /// Tower side-to-side mass-centre offset (m).
    pub TwSScgOf: f64,
}

/// One row of the distributed tower properties.
#[derive(Debug, Clone, PartialEq)]
pub struct TowerStation {
    /// Fractional height along the flexible tower, 0 at the base to 1 at the top (-).
    pub HtFract: f64,
    /// Mass per unit length, AdjTwMa applied (kg/m).
    pub TMassDen: f64,
    /// Fore-aft bending stiffness, AdjFASt applied (N·m²).
    pub TwFAStif: f64,
    /// Side-to-side bending stiffness, AdjSSSt applied (N·m²).
    pub TwSSStif: f64,
    /// The ADAMS-only columns, when read.
    pub adams: Option<TowerAdamsCols>,
}

/// The FAST v7 tower file.
#[derive(Debug, Clone, PartialEq)]
pub struct TowerFile {
    pub path: PathBuf,
    /// 1-based lines of the variables (`TwFAM1Sh(2)`, `HtFract(3)` for table rows, ...).
    pub lines: LineMap,
    /// Echo record in FAST's layout.
    pub echo: Vec<String>,
    /// Title (line 3).
    pub title: String,
    /// Number of tower input stations (-).
    pub NTwInpSt: usize,
    /// `CalcTMode` line: skipped by FAST v7 ("currently ignored"); the flag if it parses.
    pub CalcTMode: Option<bool>,
    /// Fore-aft structural damping ratios of modes 1 and 2 (% of critical).
    pub TwrFADmp: [f64; 2],
    /// Side-to-side structural damping ratios of modes 1 and 2 (% of critical).
    pub TwrSSDmp: [f64; 2],
    /// Fore-aft modal stiffness tuners of modes 1 and 2 (-).
    pub FAStTunr: [f64; 2],
    /// Side-to-side modal stiffness tuners of modes 1 and 2 (-).
    pub SSStTunr: [f64; 2],
    /// Factor applied to the mass density (-).
    pub AdjTwMa: f64,
    /// Factor applied to the fore-aft stiffness (-).
    pub AdjFASt: f64,
    /// Factor applied to the side-to-side stiffness (-).
    pub AdjSSSt: f64,
    /// Distributed properties, NTwInpSt rows.
    pub stations: Vec<TowerStation>,
    /// Fore-aft mode-1 shape coefficients of x^2..x^6 (index 0 is x^2) (-).
    pub TwFAM1Sh: [f64; 5],
    /// Fore-aft mode-2 shape coefficients of x^2..x^6 (-).
    pub TwFAM2Sh: [f64; 5],
    /// Side-to-side mode-1 shape coefficients of x^2..x^6 (-).
    pub TwSSM1Sh: [f64; 5],
    /// Side-to-side mode-2 shape coefficients of x^2..x^6 (-).
    pub TwSSM2Sh: [f64; 5],
}

/// Reads `PolyOrd - 1` mode-shape coefficients, one per line, named `name(2)`..`name(6)`, and
/// checks that they sum to 1 within 0.001 (FAST's test).
pub(crate) fn mode_shape(t: &mut Tracked<'_>, name: &str, what: &str) -> Result<[f64; 5], InputError> {
    let mut c = [0.0; 5];
    for (i, ci) in c.iter_mut().enumerate() {
        *ci = t.real(&format!("{name}({})", i + 2))?;
        if i == 0 {
            t.lines.insert(name, t.cur.last_line_no());
        }
    }
    let sum: f64 = c.iter().sum();
    if (sum - 1.0).abs() > 0.001 {
        return Err(t.invalid(
            &format!("{name}(6)"),
            format!("{what} shape coefficients must add to 1.0, found a sum of {sum}"),
        ));
    }
    Ok(c)
}

/// Checks the fraction column of a table as FAST does: the first station at 0, the last at 1,
/// strictly increasing between.
pub(crate) fn check_fraction(t: &Tracked<'_>, name: &str, i: usize, n: usize, v: f64, prev: f64) -> Result<(), InputError> {
    let el = format!("{name}({i})");
    if i == 1 {
        if v != 0.0 {
            return Err(t.invalid(&el, format!("must be 0.0, found {v}")));
        }
    } else if i == n {
        if v != 1.0 {
            return Err(t.invalid(&el, format!("must be 1.0, found {v}")));
        }
    } else if v <= prev {
        return Err(t.invalid(&el, format!("must be greater than {prev}, found {v}")));
    }
    Ok(())
}

/// Two values on two lines with a check on each.
fn pair(t: &mut Tracked<'_>, name: &str, ok: impl Fn(f64) -> bool, msg: &str) -> Result<[f64; 2], InputError> {
    let v = t.real_lines(name, 2)?;
    for (i, x) in v.iter().enumerate() {
        if !ok(*x) {
            return Err(t.invalid(&format!("{name}({})", i + 1), format!("{msg}, found {x}")));
        }
    }
    Ok([v[0], v[1]])
}

/// A positive factor on one line.
fn factor(t: &mut Tracked<'_>, name: &str) -> Result<f64, InputError> {
    let v = t.real(name)?;
    if v <= 0.0 {
        return Err(t.invalid(name, format!("must be greater than zero, found {v}")));
    }
    Ok(v)
}

impl TowerFile {
    /// Reads a tower file with the 4 FAST columns required (the ADAMS columns kept when present).
    pub fn read(path: &Path) -> Result<Self, InputError> {
        Self::parse(&SourceFile::read(path)?, false)
    }

    /// Reads a tower file as FAST does for the given ADAMSPrep: with 2 or 3 all 10 columns are
    /// required and checked.
    pub fn read_for(path: &Path, adams_prep: i32) -> Result<Self, InputError> {
        Self::parse(&SourceFile::read(path)?, adams_prep == 2 || adams_prep == 3)
    }

    /// Reads a tower file in memory; `adams` requires the ADAMS columns (`GetTower`).
    pub fn parse(src: &SourceFile, adams: bool) -> Result<Self, InputError> {
        if src.lines.is_empty() {
            return Err(InputError::invalid(&src.path, None, "NTwInpSt", "expected, found an empty file"));
        }
        let mut t = Tracked::new(src);
        t.cur.skip(2, "tower-file header")?;
        let title = t.cur.line("tower-file header")?.1.trim().to_string();
        t.com("tower parameters")?;
        let n = t.int("NTwInpSt")?;
        if n < 1 {
            return Err(t.invalid("NTwInpSt", format!("must be at least 1, found {n}")));
        }
        let NTwInpSt = n as usize;
        let l = t.skip_var("CalcTMode")?;
        let CalcTMode = crate::input::grammar::items(l).first().and_then(|i| crate::input::grammar::parse_logical(i.text));
        let pct = |x: f64| (0.0..=100.0).contains(&x);
        let TwrFADmp = pair(&mut t, "TwrFADmp", pct, "must be between 0 and 100 (inclusive)")?;
        let TwrSSDmp = pair(&mut t, "TwrSSDmp", pct, "must be between 0 and 100 (inclusive)")?;

        t.com("tower adjustment factors")?;
        let FAStTunr = pair(&mut t, "FAStTunr", |x| x > 0.0, "must be greater than zero")?;
        let SSStTunr = pair(&mut t, "SSStTunr", |x| x > 0.0, "must be greater than zero")?;
        let AdjTwMa = factor(&mut t, "AdjTwMa")?;
        let AdjFASt = factor(&mut t, "AdjFASt")?;
        let AdjSSSt = factor(&mut t, "AdjSSSt")?;

        t.com("distributed tower parameters")?;
        t.com("distributed-tower-parameter names")?;
        t.com("distributed-tower-parameter units")?;
        // Guard the allocation against absurd counts: each station needs a line.
        // Each station needs a line: the capacity is bounded by the file, whatever the count says.
        let remaining = src.lines.len().saturating_sub(t.cur.line_no() - 1);
        let mut stations = Vec::with_capacity(NTwInpSt.min(remaining));
        let mut prev = 0.0;
        for i in 1..=NTwInpSt {
            let ncols = if adams || t.peek_reals(10).len() >= 10 { 10 } else { 4 };
            let r = t.row("HtFract", i, ncols)?;
            let row_name = |c: &str| format!("{c}({i})");
            check_fraction(&t, "HtFract", i, NTwInpSt, r[0], prev)?;
            prev = r[0];
            for (j, c) in ["TMassDen", "TwFAStif", "TwSSStif"].iter().enumerate() {
                if r[j + 1] <= 0.0 {
                    return Err(t.invalid(&row_name(c), format!("must be greater than zero, found {}", r[j + 1])));
                }
            }
            let adams_cols = if ncols == 10 {
                if adams {
                    for (j, c) in ["TwGJStif", "TwEAStif"].iter().enumerate() {
                        if r[j + 4] <= 0.0 {
                            return Err(t.invalid(&row_name(c), format!("must be greater than zero, found {}", r[j + 4])));
                        }
                    }
                    for (j, c) in ["TwFAIner", "TwSSIner"].iter().enumerate() {
                        if r[j + 6] < 0.0 {
                            return Err(t.invalid(&row_name(c), format!("must not be less than zero, found {}", r[j + 6])));
                        }
                    }
                }
                Some(TowerAdamsCols {
                    TwGJStif: r[4],
                    TwEAStif: r[5],
                    TwFAIner: r[6],
                    TwSSIner: r[7],
                    TwFAcgOf: r[8],
                    TwSScgOf: r[9],
                })
            } else {
                None
            };
            stations.push(TowerStation {
                HtFract: r[0],
                TMassDen: r[1] * AdjTwMa,
                TwFAStif: r[2] * AdjFASt,
                TwSSStif: r[3] * AdjSSSt,
                adams: adams_cols,
            });
        }

        t.com("tower fore-aft mode shapes")?;
        let TwFAM1Sh = mode_shape(&mut t, "TwFAM1Sh", "Tower fore-aft mode-1")?;
        let TwFAM2Sh = mode_shape(&mut t, "TwFAM2Sh", "Tower fore-aft mode-2")?;
        t.com("tower side-to-side mode shapes")?;
        let TwSSM1Sh = mode_shape(&mut t, "TwSSM1Sh", "Tower side-to-side mode-1")?;
        let TwSSM2Sh = mode_shape(&mut t, "TwSSM2Sh", "Tower side-to-side mode-2")?;

        Ok(TowerFile {
            path: src.path.clone(),
            lines: t.lines,
            echo: t.echo,
            title,
            NTwInpSt,
            CalcTMode,
            TwrFADmp,
            TwrSSDmp,
            FAStTunr,
            SSStTunr,
            AdjTwMa,
            AdjFASt,
            AdjSSSt,
            stations,
            TwFAM1Sh,
            TwFAM2Sh,
            TwSSM1Sh,
            TwSSM2Sh,
        })
    }

    /// An error about `name` of this file, at the line it was read from.
    pub fn error(&self, name: &str, message: impl Into<String>) -> InputError {
        InputError::invalid(&self.path, self.lines.find(name), name, message)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deckfile(name: &str) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest").join(name)
    }

    #[test]
    fn reads_awt_tower() {
        let t = TowerFile::read_for(&deckfile("AWT_Tower.dat"), 3).unwrap();
        assert_eq!(t.NTwInpSt, 1);
        assert_eq!(t.stations[0].TMassDen, 879.16);
        assert_eq!(t.stations[0].adams.as_ref().unwrap().TwEAStif, 2.02e9);
        assert_eq!(t.TwrFADmp, [5.0, 9.58]);
        assert_eq!(t.TwFAM2Sh[4], 9.05);
        assert_eq!(t.lines.get("TwSSM2Sh(6)"), Some(44));
    }

    #[test]
    fn adjustment_factors_applied() {
        let text = std::fs::read_to_string(deckfile("AWT_Tower.dat")).unwrap();
        let text = text.replacen("   1.0      AdjTwMa", "   2.0      AdjTwMa", 1);
        let t = TowerFile::parse(&SourceFile::from_str(Path::new("x.dat"), &text), true).unwrap();
        assert_eq!(t.stations[0].TMassDen, 2.0 * 879.16);
    }
}
