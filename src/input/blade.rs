//! FAST v7 blade file, read as FAST's `GetBlade` reads it.
//!
//! The distributed-property table has 6 columns for FAST (BlFract, AeroCent, StrcTwst,
//! BMassDen, FlpStff, EdgStff) and 17 when an ADAMS model is built (ADAMSPrep 2 or 3, as in
//! every CertTest deck), the extra 11 being GJStff, EAStff, Alpha, FlpIner, EdgIner,
//! PrecrvRef, PreswpRef, FlpcgOf, EdgcgOf, FlpEAOf, EdgEAOf. [`BladeFile::read_for`] follows
//! FAST's rule; [`BladeFile::read`] requires the 6 FAST columns and keeps the 11 others of a row
//! when all of them are there. Adjustment factors are applied as FAST applies them; the
//! structural twist is converted to radians (FAST converts after interpolating to the nodes,
//! which is the same linear map). Damping ratios stay in percent (FAST applies 0.01 in `Coeff`).
//!
//! CurveFAST extension: an optional section after the mode shapes whose header line contains
//! `BLADE TORSION AND FINITE-ELEMENT MODE SHAPES` is kept raw in [`BladeFile::curve_ext`] for the
//! CurveFAST reader; its presence never fails this reader.
#![allow(non_snake_case)]

use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::input::fst::D2R;
use crate::input::grammar::{LineMap, RawSection, SourceFile, Tracked};
use crate::input::tower::{check_fraction, mode_shape};

/// The header text that opens CurveFAST's blade-file extension section.
pub const CURVE_EXT_HEADER: &str = "BLADE TORSION AND FINITE-ELEMENT MODE SHAPES";

/// The columns of the blade table read only for an ADAMS model.
#[derive(Debug, Clone, PartialEq)]
pub struct BladeAdamsCols {
    /// Torsional stiffness (N·m²).
    pub GJStff: f64,
    /// Extensional stiffness (N).
    pub EAStff: f64,
    /// Flap/twist coupling coefficient (-).
    pub Alpha: f64,
    /// Flapwise mass inertia per unit length (kg·m).
    pub FlpIner: f64,
    /// Edgewise mass inertia per unit length (kg·m).
    pub EdgIner: f64,
    /// Out-of-plane offset of the reference axis from the pitch axis (precurve) (m).
    pub PrecrvRef: f64,
    /// In-plane offset of the reference axis from the pitch axis (presweep) (m).
    pub PreswpRef: f64,
    /// Flapwise mass-centre offset from the reference axis (m).
    pub FlpcgOf: f64,
    /// Edgewise mass-centre offset from the reference axis (m).
    pub EdgcgOf: f64,
    /// Flapwise elastic-axis offset from the reference axis (m).
    pub FlpEAOf: f64,
    /// Edgewise elastic-axis offset from the reference axis (m).
    pub EdgEAOf: f64,
}

/// One row of the distributed blade properties.
#[derive(Debug, Clone, PartialEq)]
pub struct BladeStation {
    /// Fractional distance along the flexible blade, 0 at the root to 1 at the tip (-).
    pub BlFract: f64,
    /// Aerodynamic centre as a fraction of chord from the leading edge (column `AeroCent`) (-).
    pub AerCen: f64,
    /// Structural twist (rad; file: degrees).
    pub StrcTwst: f64,
    /// Mass per unit length, AdjBlMs applied (kg/m).
    pub BMassDen: f64,
    /// Flapwise stiffness, AdjFlSt applied (N·m²).
    pub FlpStff: f64,
    /// Edgewise stiffness, AdjEdSt applied (N·m²).
    pub EdgStff: f64,
    /// The ADAMS-only columns, when read.
    pub adams: Option<BladeAdamsCols>,
}

/// The FAST v7 blade file.
#[derive(Debug, Clone, PartialEq)]
pub struct BladeFile {
    pub path: PathBuf,
    /// 1-based lines of the variables (`BlFract(i)` for table row i, `BldFl1Sh(2)`, ...).
    pub lines: LineMap,
    /// Echo record in FAST's layout.
    pub echo: Vec<String>,
    /// Title (line 3).
    pub title: String,
    /// Number of blade input stations (-).
    pub NBlInpSt: usize,
    /// `CalcBMode` line: skipped by FAST v7 ("currently ignored"); the flag if it parses.
    pub CalcBMode: Option<bool>,
    /// Flapwise structural damping ratios of modes 1 and 2 (% of critical).
    pub BldFlDmp: [f64; 2],
    /// Edgewise structural damping ratio of mode 1 (% of critical).
    pub BldEdDmp: [f64; 1],
    /// Flapwise modal stiffness tuners of modes 1 and 2 (-).
    pub FlStTunr: [f64; 2],
    /// Factor applied to the mass density (-).
    pub AdjBlMs: f64,
    /// Factor applied to the flap stiffness (-).
    pub AdjFlSt: f64,
    /// Factor applied to the edge stiffness (-).
    pub AdjEdSt: f64,
    /// Distributed properties, NBlInpSt rows.
    pub stations: Vec<BladeStation>,
    /// Flap mode-1 shape coefficients of x^2..x^6 (index 0 is x^2) (-).
    pub BldFl1Sh: [f64; 5],
    /// Flap mode-2 shape coefficients of x^2..x^6 (-).
    pub BldFl2Sh: [f64; 5],
    /// Edge mode-1 shape coefficients of x^2..x^6 (-).
    pub BldEdgSh: [f64; 5],
    /// CurveFAST's torsion / finite-element section, kept raw (parsed by the CurveFAST reader).
    pub curve_ext: Option<RawSection>,
}

impl BladeFile {
    /// Reads a blade file with the 6 FAST columns required (the ADAMS columns kept when present).
    pub fn read(path: &Path) -> Result<Self, InputError> {
        Self::parse(&SourceFile::read(path)?, false)
    }

    /// Reads a blade file as FAST does for the given ADAMSPrep: with 2 or 3 all 17 columns are
    /// required and checked.
    pub fn read_for(path: &Path, adams_prep: i32) -> Result<Self, InputError> {
        Self::parse(&SourceFile::read(path)?, adams_prep == 2 || adams_prep == 3)
    }

    /// Reads a blade file in memory; `adams` requires the ADAMS columns (`GetBlade`).
    pub fn parse(src: &SourceFile, adams: bool) -> Result<Self, InputError> {
        if src.lines.is_empty() {
            return Err(InputError::invalid(&src.path, None, "NBlInpSt", "expected, found an empty file"));
        }
        let mut t = Tracked::new(src);
        t.cur.skip(2, "blade-file header")?;
        let title = t.cur.line("blade-file header")?.1.trim().to_string();
        t.com("blade parameters")?;
        let n = t.int("NBlInpSt")?;
        if n < 1 {
            return Err(t.invalid("NBlInpSt", format!("must be at least 1, found {n}")));
        }
        let NBlInpSt = n as usize;
        let l = t.skip_var("CalcBMode")?;
        let CalcBMode = crate::input::grammar::items(l).first().and_then(|i| crate::input::grammar::parse_logical(i.text));
        let fl = t.real_lines("BldFlDmp", 2)?;
        for (i, v) in fl.iter().enumerate() {
            if *v < 0.0 {
                return Err(t.invalid(&format!("BldFlDmp({})", i + 1), format!("must not be negative, found {v}")));
            }
        }
        let ed = t.real_lines("BldEdDmp", 1)?;
        if ed[0] < 0.0 {
            return Err(t.invalid("BldEdDmp(1)", format!("must not be negative, found {}", ed[0])));
        }

        t.com("blade adjustment factors")?;
        let tu = t.real_lines("FlStTunr", 2)?;
        for (i, v) in tu.iter().enumerate() {
            if *v <= 0.0 {
                return Err(t.invalid(&format!("FlStTunr({})", i + 1), format!("must be greater than zero, found {v}")));
            }
        }
        let mut adj = [0.0; 3];
        for (i, name) in ["AdjBlMs", "AdjFlSt", "AdjEdSt"].iter().enumerate() {
            adj[i] = t.real(name)?;
            if adj[i] <= 0.0 {
                return Err(t.invalid(name, format!("must be greater than zero, found {}", adj[i])));
            }
        }
        let [AdjBlMs, AdjFlSt, AdjEdSt] = adj;

        t.com("distributed blade parameters")?;
        t.com("distributed-blade-parameter names")?;
        t.com("distributed-blade-parameter units")?;
        // Each station needs a line: the capacity is bounded by the file, whatever the count says.
        let remaining = src.lines.len().saturating_sub(t.cur.line_no() - 1);
        let mut stations = Vec::with_capacity(NBlInpSt.min(remaining));
        let mut prev = 0.0;
        for i in 1..=NBlInpSt {
            let ncols = if adams || t.peek_reals(17).len() >= 17 { 17 } else { 6 };
            let r = t.row("BlFract", i, ncols)?;
            let col = |c: &str| format!("{c}({i})");
            check_fraction(&t, "BlFract", i, NBlInpSt, r[0], prev)?;
            prev = r[0];
            // Column problems are reported at the row's line under the column's name.
            let bad = |c: &str, msg: String| t.invalid(&col(c), msg);
            if !(0.0..=1.0).contains(&r[1]) {
                return Err(bad("AeroCent", format!("must be between 0 and 1 (inclusive), found {}", r[1])));
            }
            if !(r[2] > -180.0 && r[2] <= 180.0) {
                return Err(bad("StrcTwst", format!("must be greater than -180 and less than or equal to 180, found {}", r[2])));
            }
            for (j, c) in ["BMassDen", "FlpStff", "EdgStff"].iter().enumerate() {
                if r[j + 3] <= 0.0 {
                    return Err(bad(c, format!("must be greater than zero, found {}", r[j + 3])));
                }
            }
            let adams_cols = if ncols == 17 {
                if adams {
                    for (j, c) in ["GJStff", "EAStff"].iter().enumerate() {
                        if r[j + 6] <= 0.0 {
                            return Err(bad(c, format!("must be greater than zero, found {}", r[j + 6])));
                        }
                    }
                    if !(r[8] > -1.0 && r[8] < 1.0) {
                        return Err(bad(
                            "Alpha",
                            format!("(the blade flap/twist coupling coefficient) must be between -1 and 1 (exclusive), found {}", r[8]),
                        ));
                    }
                    for (j, c) in ["FlpIner", "EdgIner"].iter().enumerate() {
                        if r[j + 9] < 0.0 {
                            return Err(bad(c, format!("must not be less than zero, found {}", r[j + 9])));
                        }
                    }
                    // The reference axis must start on the pitch axis (FAST tests row 1's
                    // offsets on every row; they can only fail at row 1).
                    if i == 1 && (r[11] != 0.0 || r[12] != 0.0) {
                        return Err(bad(
                            "PrecrvRef",
                            format!("and PreswpRef(1) must both be zero, found {} and {}", r[11], r[12]),
                        ));
                    }
                }
                Some(BladeAdamsCols {
                    GJStff: r[6],
                    EAStff: r[7],
                    Alpha: r[8],
                    FlpIner: r[9],
                    EdgIner: r[10],
                    PrecrvRef: r[11],
                    PreswpRef: r[12],
                    FlpcgOf: r[13],
                    EdgcgOf: r[14],
                    FlpEAOf: r[15],
                    EdgEAOf: r[16],
                })
            } else {
                None
            };
            stations.push(BladeStation {
                BlFract: r[0],
                AerCen: r[1],
                StrcTwst: r[2] * D2R,
                BMassDen: r[3] * AdjBlMs,
                FlpStff: r[4] * AdjFlSt,
                EdgStff: r[5] * AdjEdSt,
                adams: adams_cols,
            });
        }

        t.com("blade mode shapes")?;
        let BldFl1Sh = mode_shape(&mut t, "BldFl1Sh", "Blade-flap mode-1")?;
        let BldFl2Sh = mode_shape(&mut t, "BldFl2Sh", "Blade-flap mode-2")?;
        let BldEdgSh = mode_shape(&mut t, "BldEdgSh", "Blade-edge mode")?;

        // FAST stops reading here; CurveFAST may append its section.
        let mut curve_ext = None;
        let start = t.cur.line_no() - 1;
        if let Some(h) = src.lines[start.min(src.lines.len())..]
            .iter()
            .position(|l| l.to_ascii_uppercase().contains(CURVE_EXT_HEADER))
        {
            let hi = start + h;
            let mut lines: Vec<(usize, String)> =
                src.lines[hi + 1..].iter().enumerate().map(|(k, l)| (hi + 2 + k, l.clone())).collect();
            while lines.last().is_some_and(|(_, l)| l.trim().is_empty()) {
                lines.pop();
            }
            curve_ext = Some(RawSection { header_line: hi + 1, header: src.lines[hi].clone(), lines });
        }

        Ok(BladeFile {
            path: src.path.clone(),
            lines: t.lines,
            echo: t.echo,
            title,
            NBlInpSt,
            CalcBMode,
            BldFlDmp: [fl[0], fl[1]],
            BldEdDmp: [ed[0]],
            FlStTunr: [tu[0], tu[1]],
            AdjBlMs,
            AdjFlSt,
            AdjEdSt,
            stations,
            BldFl1Sh,
            BldFl2Sh,
            BldEdgSh,
            curve_ext,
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
    fn reads_awt_blade() {
        let b = BladeFile::read_for(&deckfile("AWT_Blades.dat"), 3).unwrap();
        assert_eq!(b.NBlInpSt, 21);
        assert_eq!(b.stations.len(), 21);
        assert!((b.stations[0].StrcTwst - 10.5 * D2R).abs() < 1e-15);
        assert_eq!(b.stations[20].BMassDen, 6.1);
        assert_eq!(b.stations[3].adams.as_ref().unwrap().EAStff, 1.00e9);
        assert_eq!(b.BldFl1Sh, [0.299, 1.223, -1.424, 1.593, -0.692]);
        assert_eq!(b.lines.get("BlFract(1)"), Some(19));
        assert!(b.curve_ext.is_none());
        assert_eq!(b.BldFlDmp, [3.9, 12.0]);
    }

    #[test]
    fn six_column_table_without_adams() {
        let text = std::fs::read_to_string(deckfile("AWT_Blades.dat")).unwrap();
        let cut: String = text
            .split_inclusive('\n')
            .enumerate()
            .map(|(i, l)| {
                if (18..39).contains(&i) {
                    let w: Vec<&str> = l.split_whitespace().take(6).collect();
                    format!("{}\r\n", w.join("  "))
                } else {
                    l.to_string()
                }
            })
            .collect();
        let src = SourceFile::from_str(Path::new("b.dat"), &cut);
        let b = BladeFile::parse(&src, false).unwrap();
        assert!(b.stations.iter().all(|s| s.adams.is_none()));
        let e = BladeFile::parse(&src, true).unwrap_err();
        assert!(e.to_string().starts_with("b.dat:19: BlFract(1) (17 values) expected, found 6"), "{e}");
    }

    #[test]
    fn curve_extension_kept_raw() {
        let mut text = std::fs::read_to_string(deckfile("AWT_Blades.dat")).unwrap();
        text.push_str("---------------------- BLADE TORSION AND FINITE-ELEMENT MODE SHAPES ------------\r\n");
        text.push_str("   1.0      TorFreq - whatever\r\n\r\n");
        let b = BladeFile::parse(&SourceFile::from_str(Path::new("b.dat"), &text), true).unwrap();
        let ext = b.curve_ext.unwrap();
        assert_eq!(ext.header_line, 58);
        assert_eq!(ext.lines, vec![(59, "   1.0      TorFreq - whatever".to_string())]);
    }
}
