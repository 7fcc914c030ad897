//! AeroDyn airfoil file reader (AeroDyn v13.00.00a `READFL`, AeroSubs.f90).
//!
//! Layout, one value list per line (list-directed, the rest of a line ignored):
//!
//! | line | content (one value per table unless noted) | AeroDyn 13 |
//! |---|---|---|
//! | 1-2 | title lines | kept |
//! | 3 | `NTables`, number of tables (one value) | read |
//! | 4 | `MulTabMet`, table IDs (Reynolds number in millions, or a user metric) | read |
//! | 5 | stall angle (deg) | **not read** (kept here when it parses) |
//! | 6-8 | "no longer used" | not read |
//! | 9 | `AOL`, zero-lift AoA of the linear Cn curve (deg, converted to rad) | read if BEDDOES |
//! | 10 | `CNA`, Cn slope at zero lift (1/rad) | read if BEDDOES |
//! | 11 | `CNS`, Cn extrapolated to the positive stall AoA (-) | read if BEDDOES |
//! | 12 | `CNSL`, Cn at stall for negative AoA (-) | read if BEDDOES |
//! | 13 | `AOD`, AoA of minimum CD (deg, converted to rad) | read if BEDDOES |
//! | 14 | `CDO`, minimum CD (-) | read if BEDDOES |
//! | 15.. | rows `AL, (CL, CD[, CM]) x NTables` to end of file | CM only with `USE_CM` |
//!
//! The table has no row count: AeroDyn reads rows until end of file. Blank lines are skipped
//! (list-directed reads pass over empty records); any other line that does not hold a full row is
//! an error here (AeroDyn 13 aborts on non-numeric text and, on a short row, silently takes the
//! missing values from the next line; a port refuses that instead).

#![allow(non_snake_case)]

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::input::grammar::{items, parse_real, parse_reals, SourceFile};

use crate::consts::D2R;

/// Number of header lines before the first table row (READFL reads exactly these).
const HEADER_LINES: usize = 14;

/// How the table rows are laid out, which AeroDyn decides from its primary input.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct AirfoilOptions {
    /// `UseCm = USE_CM`: each table has a CM column (rows are `AL, (CL, CD, CM) x NTables`).
    pub use_cm: bool,
    /// `StallMod = BEDDOES`: the Beddoes-Leishman lines 9-14 must hold `NTables` reals each.
    /// With STEADY, AeroDyn skips those lines; they are still parsed here when they can be.
    pub dstall: bool,
}

/// The Beddoes-Leishman parameters of one table (lines 9-14).
#[derive(Debug, Clone, PartialEq)]
pub struct BeddoesParams {
    /// Zero-lift angle of attack of the linear Cn curve (rad; degrees in the file, converted as
    /// AeroDyn does).
    pub AOL: f64,
    /// Cn slope at zero lift (1/rad).
    pub CNA: f64,
    /// Cn at the positive stall angle, extrapolated on the linear curve (-).
    pub CNS: f64,
    /// Cn at stall for negative angles of attack (-).
    pub CNSL: f64,
    /// Angle of attack of minimum drag (rad; degrees in the file).
    pub AOD: f64,
    /// Minimum drag coefficient (-).
    pub CDO: f64,
}

/// One airfoil table (one column group of the rows) with its header values.
#[derive(Debug, Clone, PartialEq)]
pub struct AirfoilTable {
    /// The table ID (`MulTabMet`): Reynolds number in millions for `RENUM`, or a user metric.
    pub MulTabMet: f64,
    /// Stall angle from line 5 (deg). AeroDyn 13 does not read it; `None` if it does not parse.
    pub StallAngle: Option<f64>,
    /// Beddoes-Leishman parameters; always `Some` when read with `dstall`, otherwise `Some`
    /// only if the lines parse.
    pub beddoes: Option<BeddoesParams>,
    /// Lift coefficients at [`AirfoilFile::AL`] (-).
    pub CL: Vec<f64>,
    /// Drag coefficients (-).
    pub CD: Vec<f64>,
    /// Pitching-moment coefficients (-); zeros when the file was read without CM columns,
    /// exactly as AeroDyn fills them under `NO_CM`.
    pub CM: Vec<f64>,
}

/// An AeroDyn airfoil file as AeroDyn 13 holds it after `READFL`.
#[derive(Debug, Clone, PartialEq)]
pub struct AirfoilFile {
    /// The file read.
    pub path: PathBuf,
    /// The two title lines (line ends removed).
    pub Title: [String; 2],
    /// Number of tables (`NTables`).
    pub NTables: usize,
    /// Angles of attack of the rows, shared by all tables (rad; degrees in the file, converted as
    /// AeroDyn does). Strictly increasing, from <= -pi to >= pi.
    pub AL: Vec<f64>,
    /// The tables, `NTables` of them, in file order.
    pub tables: Vec<AirfoilTable>,
    /// Whether CM columns were read (false: `CM` is all zeros).
    pub has_cm: bool,
    /// 1-based line number of each row (for messages by later checks).
    pub row_lines: Vec<usize>,
}

/// The header of an airfoil file as read ([`AirfoilFile::header`]).
struct Header {
    title: [String; 2],
    n: usize,
    met: Vec<f64>,
    stall: Option<Vec<f64>>,
    beddoes: Vec<Option<BeddoesParams>>,
}

/// The table rows as read ([`AirfoilFile::rows`]): angles (rad) and per table CL, CD, CM.
struct Rows {
    al: Vec<f64>,
    cl: Vec<Vec<f64>>,
    cd: Vec<Vec<f64>>,
    cm: Vec<Vec<f64>>,
    row_lines: Vec<usize>,
}

impl AirfoilFile {
    /// Reads an airfoil file on its own: the CM columns are taken as present when the first
    /// row holds at least `1 + 3 NTables` leading numbers, and the Beddoes lines are parsed
    /// where they can be. For the layout AeroDyn imposes, use [`AirfoilFile::read_with`].
    pub fn read(path: &Path) -> Result<AirfoilFile, InputError> {
        let src = SourceFile::read(path)?;
        let use_cm = detect_cm(&src);
        Self::parse(&src, AirfoilOptions { use_cm, dstall: false })
    }

    /// Reads an airfoil file as AeroDyn 13's `READFL` does under the given options.
    pub fn read_with(path: &Path, opts: AirfoilOptions) -> Result<AirfoilFile, InputError> {
        let src = SourceFile::read(path)?;
        Self::parse(&src, opts)
    }

    /// Parses an airfoil file already in memory (READFL).
    pub fn parse(src: &SourceFile, opts: AirfoilOptions) -> Result<AirfoilFile, InputError> {
        let path = src.path.as_path();
        let Header { title, n, met, stall, beddoes } = Self::header(src, opts)?;
        let Rows { al, mut cl, mut cd, mut cm, row_lines } = Self::rows(src, opts, n)?;
        let tables = (0..n)
            .map(|t| AirfoilTable {
                MulTabMet: met[t],
                StallAngle: stall.as_ref().map(|s| s[t]),
                beddoes: beddoes[t].clone(),
                CL: std::mem::take(&mut cl[t]),
                CD: std::mem::take(&mut cd[t]),
                CM: std::mem::take(&mut cm[t]),
            })
            .collect();
        Ok(AirfoilFile {
            path: path.to_path_buf(),
            Title: title,
            NTables: n,
            AL: al,
            tables,
            has_cm: opts.use_cm,
            row_lines,
        })
    }

    /// READFL's header, lines 1-14: title, NTables, MulTabMet, StallAngle and the
    /// Beddoes-Leishman constants (required only with DSTALL).
    fn header(src: &SourceFile, opts: AirfoilOptions) -> Result<Header, InputError> {
        let path = src.path.as_path();
        let line = |i: usize, var: &str| -> Result<&str, InputError> {
            src.lines.get(i).map(|s| s.as_str()).ok_or_else(|| {
                InputError::invalid(path, Some(i + 1), var, "expected, found end of file")
            })
        };
        if src.lines.is_empty() {
            return Err(InputError::invalid(path, None, "Title", "expected, found an empty file"));
        }
        let title = [line(0, "Title")?.to_string(), line(1, "Title")?.to_string()];

        // Line 3: NTables.
        let l3 = line(2, "NTables")?;
        let first = items(l3).into_iter().next();
        let ntab = match first {
            Some(ref it) if !it.quoted => crate::input::grammar::parse_int(it.text),
            _ => None,
        }
        .ok_or_else(|| {
            InputError::expected(path, Some(3), "NTables", "integer", first.map(|i| i.text).unwrap_or(""))
        })?;
        if ntab < 1 {
            return Err(InputError::invalid(
                path,
                Some(3),
                "NTables",
                format!("must be at least 1, found {ntab}"),
            ));
        }
        // A sane bound keeps a corrupt count from allocating absurdly.
        if ntab > 1000 {
            return Err(InputError::invalid(path, Some(3), "NTables", format!("{ntab} tables is not plausible")));
        }
        let n = ntab as usize;

        let met = parse_reals(path, 4, line(3, "MulTabMet")?, "MulTabMet", n)?;
        if let Some(v) = met.iter().find(|v| !v.is_finite()) {
            return Err(InputError::invalid(path, Some(4), "MulTabMet", format!("must be finite numbers, found {v}")));
        }
        let stall = parse_reals(path, 5, line(4, "StallAngle")?, "StallAngle", n).ok();
        for (i, name) in [(5, "line 6"), (6, "line 7"), (7, "line 8")] {
            line(i, name)?;
        }
        let names = ["AOL", "CNA", "CNS", "CNSL", "AOD", "CDO"];
        let mut bl: Vec<Option<Vec<f64>>> = Vec::with_capacity(6);
        for (k, name) in names.iter().enumerate() {
            let ln = 8 + k;
            let text = line(ln, name)?;
            let vals = parse_reals(path, ln + 1, text, name, n);
            let vals = vals.and_then(|v| match v.iter().find(|x| !x.is_finite()) {
                Some(x) => Err(InputError::invalid(path, Some(ln + 1), name, format!("must be finite numbers, found {x}"))),
                None => Ok(v),
            });
            match vals {
                Ok(v) => bl.push(Some(v)),
                Err(e) if opts.dstall => return Err(e),
                Err(_) => bl.push(None),
            }
        }
        let beddoes: Vec<Option<BeddoesParams>> = (0..n)
            .map(|t| {
                if bl.iter().all(|v| v.is_some()) {
                    let g = |k: usize| bl[k].as_ref().map(|v| v[t]).unwrap_or(0.0);
                    Some(BeddoesParams {
                        AOL: g(0) * D2R,
                        CNA: g(1),
                        CNS: g(2),
                        CNSL: g(3),
                        AOD: g(4) * D2R,
                        CDO: g(5),
                    })
                } else {
                    None
                }
            })
            .collect();
        Ok(Header { title, n, met, stall, beddoes })
    }

    /// READFL's table rows, to end of file: AL and each table's CL, CD (and CM), with
    /// AeroDyn's checks (coefficients within 3, increasing angles, +-180 deg equal, full
    /// coverage); an exactly repeated row is dropped.
    fn rows(src: &SourceFile, opts: AirfoilOptions, n: usize) -> Result<Rows, InputError> {
        let path = src.path.as_path();
        // The rows, to end of file.
        let per = if opts.use_cm { 3 } else { 2 };
        if !opts.use_cm && n > 1 && detect_cm(src) {
            // AeroDyn reads the first 2 NTables values after AL as CL, CD pairs, so the tables
            // of a file with CM columns are misaligned under NO_CM: as AeroDyn does, but said.
            log::warn!(
                "{}: the rows seem to hold CM columns, but NO_CM reads them as CL, CD pairs (as AeroDyn does); \
                 the tables after the first are then misread",
                path.display()
            );
        }
        let ncol = 1 + per * n;
        let var = if opts.use_cm { "AL, CL, CD, CM" } else { "AL, CL, CD" };
        let mut al = Vec::new();
        let mut cl = vec![Vec::new(); n];
        let mut cd = vec![Vec::new(); n];
        let mut cm = vec![Vec::new(); n];
        let mut row_lines = Vec::new();
        // Values at +-180 deg, compared at the end as READFL does.
        let mut pos_pi: Option<(usize, Vec<f64>)> = None;
        let mut neg_pi: Option<(usize, Vec<f64>)> = None;
        for (i, text) in src.lines.iter().enumerate().skip(HEADER_LINES) {
            let ln = i + 1;
            if items(text).is_empty() {
                continue;
            }
            let v = parse_reals(path, ln, text, var, ncol)?;
            let aoa = v[0];
            if !aoa.is_finite() || aoa.abs() > 185.0 {
                return Err(InputError::invalid(
                    path,
                    Some(ln),
                    "AL",
                    format!("angle of attack {aoa} deg exceeds 185 deg (probable error in the table)"),
                ));
            }
            for t in 0..n {
                let c = &v[1 + per * t..1 + per * (t + 1)];
                for (k, name) in ["CL", "CD", "CM"].iter().enumerate().take(per) {
                    if !c[k].is_finite() || c[k].abs() > 3.0 {
                        return Err(InputError::invalid(
                            path,
                            Some(ln),
                            name,
                            format!(
                                "{} of table {} is {}; AeroDyn refuses coefficients beyond 3 (probable error)",
                                name,
                                t + 1,
                                c[k]
                            ),
                        ));
                    }
                }
            }
            let coeffs: Vec<f64> = v[1..].to_vec();
            if let Some(&prev) = al.last() {
                // A repeated row (same angle, same coefficients): FAST runs it unchanged, since
                // LocateBin never lands in the zero-width bin it makes (it returns the last row
                // with AL <= alpha), so every interpolation is the same as without it. Dropped.
                let last_coeffs: Vec<f64> = (0..n)
                    .flat_map(|t| {
                        let (l, d, m) = (cl[t][al.len() - 1], cd[t][al.len() - 1], cm[t][al.len() - 1]);
                        if opts.use_cm { vec![l, d, m] } else { vec![l, d] }
                    })
                    .collect();
                if aoa * D2R == prev && coeffs == last_coeffs {
                    log::warn!(
                        "{}:{ln}: AL row {aoa} deg repeats the row of line {} exactly; dropped (AeroDyn's \
                         table look-up gives the same results with or without it)",
                        path.display(),
                        row_lines.last().copied().unwrap_or(0)
                    );
                    continue;
                }
                if aoa * D2R == prev {
                    return Err(InputError::invalid(
                        path,
                        Some(ln),
                        "AL",
                        format!(
                            "angle of attack {aoa} deg appears twice (line {}) with different coefficients: \
                             AeroDyn would jump between the two rows there; remove one",
                            row_lines.last().copied().unwrap_or(0)
                        ),
                    ));
                }
                if aoa * D2R < prev {
                    return Err(InputError::invalid(
                        path,
                        Some(ln),
                        "AL",
                        format!(
                            "angles of attack must increase row by row: {aoa} deg follows {} deg",
                            fmt_deg(prev)
                        ),
                    ));
                }
            }
            if aoa == 180.0 {
                pos_pi = Some((ln, coeffs.clone()));
            } else if aoa == -180.0 {
                neg_pi = Some((ln, coeffs.clone()));
            }
            al.push(aoa * D2R);
            row_lines.push(ln);
            for t in 0..n {
                cl[t].push(v[1 + per * t]);
                cd[t].push(v[2 + per * t]);
                cm[t].push(if opts.use_cm { v[3 + per * t] } else { 0.0 });
            }
        }
        if al.is_empty() {
            return Err(InputError::invalid(
                path,
                Some(src.lines.len().max(HEADER_LINES) + 1),
                var,
                "table rows expected after line 14, found end of file",
            ));
        }
        if let (Some((lp, p)), Some((_, m))) = (&pos_pi, &neg_pi) {
            if p != m {
                return Err(InputError::invalid(
                    path,
                    Some(*lp),
                    var,
                    "the coefficients at +180 deg differ from those at -180 deg",
                ));
            }
        }
        // Coverage: AeroDyn aborts the run when an angle of attack falls outside the table, and
        // angles of attack span -180..180 deg.
        let (a0, a1) = (al[0], *al.last().unwrap_or(&al[0]));
        if a0 > -PI + 1e-9 || a1 < PI - 1e-9 {
            let l = if a0 > -PI + 1e-9 { row_lines[0] } else { *row_lines.last().unwrap_or(&row_lines[0]) };
            return Err(InputError::invalid(
                path,
                Some(l),
                "AL",
                format!(
                    "the table covers {} to {} deg; AeroDyn needs -180 to 180 deg",
                    fmt_deg(a0),
                    fmt_deg(a1)
                ),
            ));
        }
        Ok(Rows { al, cl, cd, cm, row_lines })
    }

    /// Number of rows (AeroDyn's `NLIFT`).
    pub fn NLIFT(&self) -> usize {
        self.AL.len()
    }
}

fn fmt_deg(rad: f64) -> String {
    let d = rad / D2R;
    let r = (d * 1e6).round() / 1e6;
    format!("{r}")
}

/// Whether the first table row holds CM columns: it has at least `1 + 3 NTables` leading
/// numbers. Used only by the stand-alone [`AirfoilFile::read`].
fn detect_cm(src: &SourceFile) -> bool {
    let ntab = src
        .lines
        .get(2)
        .and_then(|l| items(l).into_iter().next().and_then(|i| crate::input::grammar::parse_int(i.text)))
        .unwrap_or(1)
        .clamp(1, 1000) as usize;
    let Some(row) = src.lines.iter().skip(HEADER_LINES).find(|l| !items(l).is_empty()) else {
        return false;
    };
    let lead = items(row).iter().take_while(|i| !i.quoted && parse_real(i.text).is_some()).count();
    lead >= 1 + 3 * ntab
}

#[cfg(test)]
mod tests {
    use super::*;

    fn header(ntab: &str, ids: &str, bl: &str) -> String {
        let mut s = format!("title 1\ntitle 2\n{ntab} NTables\n{ids} ids\n");
        s.push_str("10 stall\n0\n0\n0\n");
        for _ in 0..6 {
            s.push_str(bl);
            s.push('\n');
        }
        s
    }

    fn parse(text: &str, use_cm: bool, dstall: bool) -> Result<AirfoilFile, InputError> {
        let src = SourceFile::from_str(Path::new("foil.dat"), text);
        AirfoilFile::parse(&src, AirfoilOptions { use_cm, dstall })
    }

    #[test]
    fn one_table_no_cm() {
        let mut t = header("1", "0", "1.5");
        t.push_str("-180 0.1 0.02 angle of attack, Cl, Cd\n\n0 0.5 0.01\n180 0.1 0.02\n  \n");
        let f = parse(&t, false, true).unwrap();
        assert_eq!(f.NTables, 1);
        assert_eq!(f.NLIFT(), 3);
        assert!((f.AL[0] + PI).abs() < 1e-15);
        assert_eq!(f.tables[0].CL, vec![0.1, 0.5, 0.1]);
        assert_eq!(f.tables[0].CM, vec![0.0; 3]);
        assert_eq!(f.row_lines, vec![15, 17, 18]);
        let b = f.tables[0].beddoes.as_ref().unwrap();
        assert!((b.AOL - 1.5 * D2R).abs() < 1e-15 && b.CNA == 1.5);
    }

    #[test]
    fn three_tables_with_cm() {
        let mut t = header("3", "0.3 0.5 1.2", "1 2 3");
        t.push_str("-180 0 .1 0  0 .2 0  0 .3 0\n180 0 .1 0  0 .2 0  0 .3 0\n");
        let f = parse(&t, true, true).unwrap();
        assert_eq!(f.tables.len(), 3);
        assert_eq!(f.tables[2].MulTabMet, 1.2);
        assert_eq!(f.tables[1].CD, vec![0.2, 0.2]);
        assert_eq!(f.tables[2].beddoes.as_ref().unwrap().CNS, 3.0);
    }

    #[test]
    fn errors_name_line_and_variable() {
        let mut t = header("1", "0", "1");
        t.push_str("-180 0.1 0.02\n0 0.5\n180 0.1 0.02\n");
        let e = parse(&t, false, false).unwrap_err().to_string();
        assert!(e.starts_with("foil.dat:16: AL, CL, CD (3 values) expected, found 2"), "{e}");

        let mut t = header("1", "0", "1");
        t.push_str("-170 0.1 0.02\n180 0.1 0.02\n");
        let e = parse(&t, false, false).unwrap_err().to_string();
        assert!(e.starts_with("foil.dat:15: AL the table covers -170 to 180 deg"), "{e}");

        let mut t = header("1", "0", "x");
        t.push_str("-180 0.1 0.02\n180 0.1 0.02\n");
        let e = parse(&t, false, true).unwrap_err().to_string();
        assert_eq!(e, "foil.dat:9: AOL (real) expected, found \"x\"");
        // STEADY: AeroDyn does not read those lines.
        let f = parse(&t, false, false).unwrap();
        assert!(f.tables[0].beddoes.is_none());

        let mut t = header("1", "0", "1");
        t.push_str("-180 0.1 0.02\n180 0.2 0.02\n");
        let e = parse(&t, false, false).unwrap_err().to_string();
        assert!(e.contains("+180 deg differ"), "{e}");

        let mut t = header("1", "0", "1");
        t.push_str("-180 0.1 0.02\n0 3.5 0.02\n180 0.1 0.02\n");
        let e = parse(&t, false, false).unwrap_err().to_string();
        assert!(e.starts_with("foil.dat:16: CL"), "{e}");

        let e = parse("t\nt\nabc\n", false, false).unwrap_err().to_string();
        assert_eq!(e, "foil.dat:3: NTables (integer) expected, found \"abc\"");
        let e = parse("", false, false).unwrap_err().to_string();
        assert!(e.starts_with("foil.dat: Title"), "{e}");
        let e = parse(&header("1", "0", "1"), false, false).unwrap_err().to_string();
        assert!(e.starts_with("foil.dat:15: AL, CL, CD table rows expected"), "{e}");
    }

    #[test]
    fn repeated_row_is_dropped_differing_one_refused() {
        let mut t = header("1", "0", "1");
        t.push_str("-180 0.1 0.02 0.0\n-13 0.5 0.03 0.01\n-13 0.5 0.03 0.01\n0 0.4 0.01 0.0\n180 0.1 0.02 0.0\n");
        let f = parse(&t, true, false).unwrap();
        assert_eq!(f.NLIFT(), 4);
        assert_eq!(f.row_lines, vec![15, 16, 18, 19]);
        // NO_CM reads no CM column, so rows equal in AL, CL, CD repeat.
        let t2 = t.replace("-13 0.5 0.03 0.01\n-13 0.5 0.03 0.01", "-13 0.5 0.03 0.01\n-13 0.5 0.03 0.02");
        assert_eq!(parse(&t2, false, false).unwrap().NLIFT(), 4);
        let e = parse(&t2, true, false).unwrap_err().to_string();
        assert!(e.starts_with("foil.dat:17: AL angle of attack -13 deg appears twice (line 16) with different"), "{e}");
    }

    #[test]
    fn cm_detection() {
        let mut t = header("1", "0", "1");
        t.push_str("-180 0 .1 0\n180 0 .1 0\n");
        let src = SourceFile::from_str(Path::new("f"), &t);
        assert!(detect_cm(&src));
        let mut t = header("1", "0", "1");
        t.push_str("-180 0 .1 angle\n180 0 .1\n");
        let src = SourceFile::from_str(Path::new("f"), &t);
        assert!(!detect_cm(&src));
    }
}
