//! Hub-height wind file reader (InflowWind in AeroDyn v13.00.00a, HHWind.f90 `HH_Init`).
//!
//! The file starts with comment lines: every leading line containing a `!` anywhere. The data
//! rows follow, 8 columns each (time s, horizontal speed m/s, direction deg, vertical speed
//! m/s, horizontal linear shear -, vertical power-law shear exponent -, vertical linear shear -,
//! gust speed m/s); further items on a row are ignored and blank lines are skipped.
//!
//! The shears are scaled at evaluation time by InflowWind's reference height and width, which
//! AeroDyn 13 sets to its `HH` and to the rotor diameter `2 R` (AeroDyn.f90, `AD_Init`); they are
//! not in the file.
//!
//! HH_Init reads rows until the first one that fails, silently dropping anything after it, and
//! lets a short row borrow values from the next line. This reader keeps the first rule for
//! trailing text (logged) but refuses a short row, and refuses data rows found after a row that
//! failed, since either would give wind other than the file intends.

#![allow(non_snake_case)]

use std::f64::consts::PI;
use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::input::grammar::{items, parse_real, parse_reals, SourceFile};

use crate::consts::D2R;
const NUM_COLS: usize = 8;
const COLUMNS: &str = "Time, V, Delta, VZ, HShr, VShr, VLinShr, VGust";

/// A hub-height wind file as HH_Init holds it.
#[derive(Debug, Clone, PartialEq)]
pub struct HubHeightWind {
    pub path: PathBuf,
    /// Number of leading comment lines.
    pub NumComments: usize,
    /// Times (s), non-decreasing.
    pub Tdata: Vec<f64>,
    /// Horizontal wind speed (m/s).
    pub V: Vec<f64>,
    /// Wind direction (rad; degrees in the file, converted as HH_Init does, then unwrapped so
    /// that consecutive values never differ by pi or more). HH_GetWindSpeed turns the
    /// horizontal wind by it clockwise seen from above: `(V cos Delta, -V sin Delta)`.
    pub Delta: Vec<f64>,
    /// Vertical wind speed (m/s).
    pub VZ: Vec<f64>,
    /// Horizontal linear shear (-), relative to the reference width.
    pub HShr: Vec<f64>,
    /// Vertical power-law shear exponent (-).
    pub VShr: Vec<f64>,
    /// Vertical linear shear (-), relative to the reference width.
    pub VLinShr: Vec<f64>,
    /// Gust (horizontal) speed (m/s).
    pub VGust: Vec<f64>,
    /// 1-based line of each row.
    pub row_lines: Vec<usize>,
}

impl HubHeightWind {
    /// Reads a hub-height wind file (HH_Init).
    pub fn read(path: &Path) -> Result<HubHeightWind, InputError> {
        let src = SourceFile::read(path)?;
        Self::parse(&src)
    }

    /// Number of data rows (HH_Init's `NumDataLines`).
    pub fn NumDataLines(&self) -> usize {
        self.Tdata.len()
    }

    /// Parses a hub-height wind file already in memory.
    pub fn parse(src: &SourceFile) -> Result<HubHeightWind, InputError> {
        let path = src.path.as_path();
        if src.lines.is_empty() {
            return Err(InputError::invalid(path, None, "wind data", "expected, found an empty file"));
        }
        let ncom = src.lines.iter().take_while(|l| l.contains('!')).count();
        if ncom == src.lines.len() {
            return Err(InputError::invalid(
                path,
                Some(ncom + 1),
                COLUMNS,
                "(8 values) expected after the comment lines, found end of file",
            ));
        }
        let mut w = HubHeightWind {
            path: path.to_path_buf(),
            NumComments: ncom,
            Tdata: Vec::new(),
            V: Vec::new(),
            Delta: Vec::new(),
            VZ: Vec::new(),
            HShr: Vec::new(),
            VShr: Vec::new(),
            VLinShr: Vec::new(),
            VGust: Vec::new(),
            row_lines: Vec::new(),
        };
        let mut stopped_at: Option<usize> = None;
        for (i, text) in src.lines.iter().enumerate().skip(ncom) {
            let ln = i + 1;
            let its = items(text);
            let is_first = w.Tdata.is_empty();
            if its.is_empty() {
                if is_first {
                    // HH_Init reads the first data line on its own: a blank one means no data.
                    return Err(InputError::invalid(path, Some(ln), COLUMNS, "(8 values) expected, found an empty line"));
                }
                continue;
            }
            let lead = its.iter().take_while(|it| !it.quoted && parse_real(it.text).is_some()).count();
            if let Some(stop) = stopped_at {
                if lead >= NUM_COLS {
                    return Err(InputError::invalid(
                        path,
                        Some(ln),
                        COLUMNS,
                        format!("data row after line {stop}, which is not a data row; AeroDyn would stop reading at line {stop}"),
                    ));
                }
                continue;
            }
            if lead < NUM_COLS && (lead == its.len() || is_first) {
                // A short row (or a first row that is not a full row): an error either way.
                return Err(parse_reals(path, ln, text, COLUMNS, NUM_COLS).err().unwrap_or_else(|| {
                    InputError::invalid(path, Some(ln), COLUMNS, "(8 values) expected")
                }));
            }
            if lead < NUM_COLS {
                stopped_at = Some(ln);
                continue;
            }
            let v = parse_reals(path, ln, text, COLUMNS, NUM_COLS)?;
            if let Some(k) = v.iter().position(|x| !x.is_finite()) {
                let names = ["Time", "V", "Delta", "VZ", "HShr", "VShr", "VLinShr", "VGust"];
                return Err(InputError::invalid(path, Some(ln), names[k], format!("must be a finite number, found {}", v[k])));
            }
            if let Some(&t0) = w.Tdata.last() {
                if v[0] < t0 {
                    return Err(InputError::invalid(
                        path,
                        Some(ln),
                        "Time",
                        format!("times must not decrease: {} s follows {t0} s", v[0]),
                    ));
                }
            }
            w.Tdata.push(v[0]);
            w.V.push(v[1]);
            w.Delta.push(v[2] * D2R);
            w.VZ.push(v[3]);
            w.HShr.push(v[4]);
            w.VShr.push(v[5]);
            w.VLinShr.push(v[6]);
            w.VGust.push(v[7]);
            w.row_lines.push(ln);
        }
        if let Some(stop) = stopped_at {
            log::warn!(
                "{}:{stop}: not a wind data row; the rest of the file is ignored, as AeroDyn does",
                path.display()
            );
        }
        // Unwrap the direction so that interpolation never crosses the +-pi cut.
        const MAX_TRIES: usize = 100;
        for i in 1..w.Delta.len() {
            let mut tries = 1;
            loop {
                let d = w.Delta[i] - w.Delta[i - 1];
                if d.abs() < PI {
                    break;
                }
                if tries >= MAX_TRIES {
                    return Err(InputError::invalid(
                        path,
                        Some(w.row_lines[i]),
                        "Delta",
                        format!(
                            "wind direction {} deg cannot be brought within 180 deg of the previous row's",
                            w.Delta[i] / D2R
                        ),
                    ));
                }
                w.Delta[i] -= 2.0 * PI * d.signum();
                tries += 1;
            }
        }
        if w.Tdata[0] > 0.0 {
            log::warn!(
                "{}: the hub-height wind starts at {} s, after zero; interpolation errors may result",
                path.display(),
                w.Tdata[0]
            );
        }
        Ok(w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(t: &str) -> Result<HubHeightWind, InputError> {
        HubHeightWind::parse(&SourceFile::from_str(Path::new("w.wnd"), t))
    }

    #[test]
    fn comments_rows_and_unwrap() {
        let w = parse("! a\n ! b\n0 10 170 0 0 0.2 0 0\n\n1 10 -170 0 0 0.2 0 0 extra\n2 11 190 0 0 0 0 1\n").unwrap();
        assert_eq!(w.NumComments, 2);
        assert_eq!(w.NumDataLines(), 3);
        assert_eq!(w.row_lines, vec![3, 5, 6]);
        assert!((w.Delta[1] - 190.0 * D2R).abs() < 1e-12);
        assert!((w.Delta[2] - 190.0 * D2R).abs() < 1e-12);
        assert_eq!(w.VGust[2], 1.0);
    }

    #[test]
    fn bad_inputs() {
        let e = parse("").unwrap_err().to_string();
        assert!(e.starts_with("w.wnd: wind data"), "{e}");
        let e = parse("! only\n").unwrap_err().to_string();
        assert!(e.starts_with("w.wnd:2: Time, V"), "{e}");
        let e = parse("!c\n0 10 0 0 0 0 0\n").unwrap_err().to_string();
        assert!(e.starts_with("w.wnd:2: Time, V, Delta, VZ, HShr, VShr, VLinShr, VGust (8 values) expected, found 7"), "{e}");
        let e = parse("!c\n0 10 0 0 0 0 0 0\n1 10 0 0\n").unwrap_err().to_string();
        assert!(e.starts_with("w.wnd:3: Time, V"), "{e}");
        let e = parse("!c\n1 10 0 0 0 0 0 0\n0 10 0 0 0 0 0 0\n").unwrap_err().to_string();
        assert_eq!(e, "w.wnd:3: Time times must not decrease: 0 s follows 1 s");
        let e = parse("!c\n0 10 0 0 0 0 0 0\n! late comment\n5 10 0 0 0 0 0 0\n").unwrap_err().to_string();
        assert!(e.starts_with("w.wnd:4: Time, V"), "{e}");
        let e = parse("!c\nabc\n").unwrap_err().to_string();
        assert!(e.starts_with("w.wnd:2: Time") && e.contains("abc"), "{e}");
        // Trailing text ends the data, as in AeroDyn.
        let w = parse("!c\n0 10 0 0 0 0 0 0\nend of data\n").unwrap();
        assert_eq!(w.NumDataLines(), 1);
    }
}
