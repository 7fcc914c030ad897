//! Input file of the SWRT variable-speed controller (UserVSCont_KP): `Spd_Trq.dat`.
//!
//! Layout, as `UserVSCont` in UserVSCont_KP.f90 reads it: a title line (`TITLE`), then up to
//! 100 records `RPM  Torque` (generator speed in rpm, generator torque in N·m) until end of
//! file. Blank lines are skipped. As in FAST v7, the schedule stops (with a warning) at the
//! first speed that does not increase, and records after the 100th are not read. Unlike FAST
//! v7, which carried on with undefined values after a record it could not read, a record that
//! is not two numbers is an error naming its line.
#![allow(non_snake_case)]

use std::path::Path;

use crate::error::InputError;
use crate::input::grammar::{items, parse_reals, SourceFile};

/// Most table rows UserVSCont_KP reads.
pub const MAX_ROWS: usize = 100;

/// The contents of `Spd_Trq.dat`.
#[derive(Debug, Clone, PartialEq)]
pub struct SpdTrq {
    /// First line, shown by FAST when the controller starts.
    pub TITLE: String,
    /// Generator speeds of the schedule, rpm, strictly increasing.
    pub RPMSCH: Vec<f64>,
    /// Generator torques of the schedule, N·m.
    pub TRQSCH: Vec<f64>,
}

impl SpdTrq {
    /// Reads `Spd_Trq.dat` (FAST's `UserVSCont` initialisation pass).
    pub fn read(path: &Path) -> Result<Self, InputError> {
        let src = SourceFile::read(path)?;
        Self::parse(&src)
    }

    /// Parses an already loaded file.
    pub fn parse(src: &SourceFile) -> Result<Self, InputError> {
        let path = src.path.as_path();
        let mut c = src.cursor();
        let TITLE = c.comment("TITLE")?.trim_end().to_string();
        let mut RPMSCH: Vec<f64> = Vec::new();
        let mut TRQSCH = Vec::new();
        while let Some(l) = c.peek_line() {
            let n = c.line_no();
            c.line("RPMSCH")?;
            if items(l).is_empty() {
                continue;
            }
            if RPMSCH.len() == MAX_ROWS {
                log::warn!("{}:{n}: only the first {MAX_ROWS} rows of the speed-torque table are used", path.display());
                break;
            }
            let v = parse_reals(path, n, l, "RPMSCH, TRQSCH", 2)?;
            if let Some(&prev) = RPMSCH.last() {
                if v[0] <= prev {
                    log::warn!(
                        "{}:{n}: RPM schedule must be increasing; schedule stopped at {prev} rpm",
                        path.display()
                    );
                    break;
                }
            }
            RPMSCH.push(v[0]);
            TRQSCH.push(v[1]);
        }
        if RPMSCH.is_empty() {
            return Err(InputError::invalid(path, Some(c.line_no()), "RPMSCH, TRQSCH", "no rows: the speed-torque schedule needs at least one \"rpm torque\" row"));
        }
        Ok(SpdTrq { TITLE, RPMSCH, TRQSCH })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<SpdTrq, InputError> {
        SpdTrq::parse(&SourceFile::from_str(Path::new("Spd_Trq.dat"), text))
    }

    #[test]
    fn table_tabs_and_stop_at_decrease() {
        let t = parse("title\r\n0\t0.00\r\n10\t1.5\r\n\r\n20\t3.0\r\n15\t9.0\r\n30\t9.0\r\n").unwrap();
        assert_eq!(t.TITLE, "title");
        assert_eq!(t.RPMSCH, vec![0.0, 10.0, 20.0]);
        assert_eq!(t.TRQSCH, vec![0.0, 1.5, 3.0]);
    }

    #[test]
    fn bad_rows() {
        let e = parse("title\r\n0\t0.00\r\n10\tabc\r\n").unwrap_err();
        assert_eq!(e.to_string(), "Spd_Trq.dat:3: RPMSCH, TRQSCH (real) expected, found \"abc\"");
        let e = parse("title\r\n0\t0.00\r\n10\r\n").unwrap_err();
        assert!(e.to_string().starts_with("Spd_Trq.dat:3: RPMSCH, TRQSCH (2 values) expected, found 1"), "{e}");
        let e = parse("").unwrap_err();
        assert_eq!(e.to_string(), "Spd_Trq.dat:1: TITLE expected, found end of file");
    }

    #[test]
    fn at_most_100_rows() {
        let mut s = String::from("t\n");
        for i in 0..120 {
            s.push_str(&format!("{} {}\n", i, 2 * i));
        }
        let t = parse(&s).unwrap();
        assert_eq!(t.RPMSCH.len(), 100);
        assert_eq!(t.RPMSCH[99], 99.0);
    }
}
