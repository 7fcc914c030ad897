//! Input file of the WindPACT pitch controller (PitchCntrl_ACH): `Pitch.ipt`.
//!
//! Layout, as `PitchCntrl` in PitchCntrl_ACH.f90 reads it with list-directed `READ`s:
//!
//! 1. a description line (`DESCRIP`, kept verbatim);
//! 2. `CntrlRgn` (2 = power control on electrical power in kW, 3 = speed control on LSS rpm);
//! 3. `NCNST`, then `NCNST` lines each holding one constant `CNST(i)`;
//! 4. transfer functions until end of file, each as three records: the order `N`, then the
//!    `N+1` numerator coefficients, then the `N+1` denominator coefficients, both in ascending
//!    powers of s (`c0 c1 ... cN`).
//!
//! Blank lines are skipped (a list-directed read passes over empty records); values after the
//! ones a record needs are ignored (they are the labels and descriptions). FAST v7 insists on
//! exactly four transfer functions, a non-zero highest denominator coefficient and
//! `CntrlRgn` 2 or 3; so does this reader. It also refuses what FAST would silently run with
//! garbage: fewer than the eleven constants the controller uses, and orders that overflow the
//! controller's fixed arrays (12).
#![allow(non_snake_case)]

use std::path::Path;

use crate::error::InputError;
use crate::input::grammar::{items, parse_int, parse_reals, Cursor, SourceFile};

/// Size of the controller's fixed arrays in PitchCntrl_ACH (`MSZ`): largest order and number
/// of constants.
pub const MSZ: usize = 12;
/// Number of transfer functions the controller requires (`NSZ`).
pub const NSZ: usize = 4;
/// Number of constants CTRL4 reads (`CNST(1)` .. `CNST(11)`).
pub const NCNST_USED: usize = 11;

/// One transfer function as written in the file.
#[derive(Debug, Clone, PartialEq)]
pub struct TransferFunction {
    /// Order of the transfer function (highest power of s).
    pub NORDER: usize,
    /// Numerator coefficients, ascending powers of s (`NORDER+1` values).
    pub Num: Vec<f64>,
    /// Denominator coefficients, ascending powers of s (`NORDER+1` values).
    pub Den: Vec<f64>,
    /// 1-based line of the order record (for messages).
    pub line: usize,
}

/// The contents of `Pitch.ipt`.
#[derive(Debug, Clone, PartialEq)]
pub struct PitchIpt {
    /// First line, shown by FAST when the controller starts.
    pub DESCRIP: String,
    /// Control region: 2 = power control, 3 = speed control.
    pub CntrlRgn: i64,
    /// Number of constants read.
    pub NCNST: usize,
    /// The constants, `CNST[0]` is FAST's `CNST(1)`: gain on TF 1, rotor-speed set point (rpm),
    /// anti-windup gain, minimum and maximum pitch (deg), control interval (s), gain-schedule
    /// start and end pitch (rad), gain-schedule coefficient and exponent, debug-file flag.
    pub CNST: Vec<f64>,
    /// The transfer functions: 1 integral, 2 PD, 3 tower feedback, 4 actuator (order 0 = unused
    /// for 3 and 4).
    pub TF: Vec<TransferFunction>,
}

/// Takes the next non-blank line, or `None` at end of file.
fn next_record<'a>(c: &mut Cursor<'a>) -> Option<(usize, &'a str)> {
    while let Some(l) = c.peek_line() {
        let n = c.line_no();
        c.line("").ok()?;
        if !items(l).is_empty() {
            return Some((n, l));
        }
    }
    None
}

fn need_record<'a>(c: &mut Cursor<'a>, variable: &str) -> Result<(usize, &'a str), InputError> {
    let at = c.line_no();
    next_record(c).ok_or_else(|| InputError::invalid(c.path(), Some(at), variable, "expected, found end of file"))
}

fn int_record(c: &mut Cursor<'_>, variable: &str) -> Result<(usize, i64), InputError> {
    let (n, l) = need_record(c, variable)?;
    let first = items(l)[0].text;
    parse_int(first)
        .map(|v| (n, v))
        .ok_or_else(|| InputError::expected(c.path(), Some(n), variable, "integer", first))
}

impl PitchIpt {
    /// Reads `Pitch.ipt` (FAST's `PitchCntrl` initialisation pass).
    pub fn read(path: &Path) -> Result<Self, InputError> {
        let src = SourceFile::read(path)?;
        Self::parse(&src)
    }

    /// Parses an already loaded file.
    pub fn parse(src: &SourceFile) -> Result<Self, InputError> {
        let path = src.path.as_path();
        let mut c = src.cursor();
        let DESCRIP = c.comment("DESCRIP")?.trim_end().to_string();

        let (ln, CntrlRgn) = int_record(&mut c, "CntrlRgn")?;
        if CntrlRgn != 2 && CntrlRgn != 3 {
            return Err(InputError::invalid(
                path,
                Some(ln),
                "CntrlRgn",
                format!("must be 2 (power control) or 3 (speed control), found {CntrlRgn}"),
            ));
        }

        let (ln, ncnst) = int_record(&mut c, "NCNST")?;
        if ncnst < NCNST_USED as i64 || ncnst > MSZ as i64 {
            return Err(InputError::invalid(
                path,
                Some(ln),
                "NCNST",
                format!("must be between {NCNST_USED} (the constants the controller uses) and {MSZ}, found {ncnst}"),
            ));
        }
        let NCNST = ncnst as usize;
        let mut CNST = Vec::with_capacity(NCNST);
        for i in 1..=NCNST {
            let var = format!("CNST({i})");
            let Some((n, l)) = next_record(&mut c) else {
                return Err(InputError::invalid(
                    path,
                    Some(c.line_no()),
                    &var,
                    format!("expected, found end of file ({NCNST} constants expected, {} found)", i - 1),
                ));
            };
            CNST.push(parse_reals(path, n, l, &var, 1)?[0]);
        }

        let mut TF = Vec::new();
        while let Some((ln, l)) = next_record(&mut c) {
            let k = TF.len() + 1;
            let var = format!("NORDER({k})");
            let first = items(l)[0].text;
            let order = parse_int(first)
                .ok_or_else(|| InputError::expected(path, Some(ln), &var, "integer", first))?;
            if order < 0 || order > MSZ as i64 {
                return Err(InputError::invalid(
                    path,
                    Some(ln),
                    &var,
                    format!("(order of transfer function #{k}) must be between 0 and {MSZ}, found {order}"),
                ));
            }
            if k > NSZ {
                return Err(InputError::invalid(
                    path,
                    Some(ln),
                    &var,
                    format!("exactly {NSZ} transfer functions expected, found a #{k}"),
                ));
            }
            let n = order as usize;
            let numvar = format!("numerator of transfer function #{k}");
            let (nl, nline) = need_record(&mut c, &numvar)?;
            let Num = parse_reals(path, nl, nline, &numvar, n + 1)?;
            let denvar = format!("denominator of transfer function #{k}");
            let (dl, dline) = need_record(&mut c, &denvar)?;
            let Den = parse_reals(path, dl, dline, &denvar, n + 1)?;
            if Den[n].abs() <= 1.0e-7 {
                return Err(InputError::invalid(
                    path,
                    Some(dl),
                    &denvar,
                    format!("coefficient of s^{n} (the highest power) must not be zero, found {}", Den[n]),
                ));
            }
            TF.push(TransferFunction { NORDER: n, Num, Den, line: ln });
        }
        if TF.len() != NSZ {
            return Err(InputError::invalid(
                path,
                Some(src.lines.len().max(1)),
                "transfer functions",
                format!("exactly {NSZ} expected, found {} before end of file", TF.len()),
            ));
        }
        Ok(PitchIpt { DESCRIP, CntrlRgn, NCNST, CNST, TF })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GOOD: &str = " Speed controller\r\n   3  CntrlRgn\r\n  11 NCNST\r\n -1.0 c1\r\n 20.463 c2\r\n 0.3\r\n 2.6\r\n 90.0\r\n 0.025\r\n 0.0454\r\n 0.5\r\n 0.213\r\n -0.5\r\n 0\r\n\r\n 1 order\r\n 2.22 0.0 num\r\n 0.0 1.0 den\r\n\r\n 1\r\n 5.14 0.08\r\n 1.0 0.02\r\n\r\n 0\r\n 9.64 1.4\r\n 0.358 1.0\r\n\r\n 0\r\n 85.696 0 0\r\n 85.696 14.812 1.0\r\n";

    fn parse(text: &str) -> Result<PitchIpt, InputError> {
        PitchIpt::parse(&SourceFile::from_str(Path::new("Pitch.ipt"), text))
    }

    #[test]
    fn reads_the_certtest_layout() {
        let p = parse(GOOD).unwrap();
        assert_eq!(p.CntrlRgn, 3);
        assert_eq!(p.CNST.len(), 11);
        assert_eq!(p.CNST[1], 20.463);
        assert_eq!(p.TF.len(), 4);
        assert_eq!(p.TF[1].Num, vec![5.14, 0.08]);
        assert_eq!(p.TF[1].Den, vec![1.0, 0.02]);
        assert_eq!(p.TF[3].NORDER, 0);
        assert_eq!(p.TF[3].Den, vec![85.696]);
    }

    #[test]
    fn bad_inputs_name_line_and_variable() {
        let e = parse(&GOOD.replace("   3  CntrlRgn", "   x  CntrlRgn")).unwrap_err();
        assert_eq!(e.to_string(), "Pitch.ipt:2: CntrlRgn (integer) expected, found \"x\"");
        let e = parse(&GOOD.replace("   3  CntrlRgn", "   4  CntrlRgn")).unwrap_err();
        assert!(e.to_string().starts_with("Pitch.ipt:2: CntrlRgn must be 2"), "{e}");
        let e = parse(&GOOD.replace(" 0.025\r\n", " abc\r\n")).unwrap_err();
        assert_eq!(e.to_string(), "Pitch.ipt:9: CNST(6) (real) expected, found \"abc\"");
        let e = parse(&GOOD.replace("  11 NCNST", "  5 NCNST")).unwrap_err();
        assert!(e.to_string().starts_with("Pitch.ipt:3: NCNST must be between 11"), "{e}");
        let e = parse(&GOOD.replace(" 1.0 0.02\r\n", " 1.0 0.0\r\n")).unwrap_err();
        assert!(e.to_string().starts_with("Pitch.ipt:22: denominator of transfer function #2 coefficient of s^1"), "{e}");
        let e = parse(&GOOD.replace(" 5.14 0.08\r\n", " 5.14\r\n")).unwrap_err();
        assert!(e.to_string().starts_with("Pitch.ipt:21: numerator of transfer function #2 (2 values) expected, found 1"), "{e}");
        // Three transfer functions only.
        let cut = GOOD.rfind("\r\n 0\r\n 85.696").unwrap();
        let e = parse(&GOOD[..cut]).unwrap_err();
        assert!(e.to_string().contains("transfer functions exactly 4 expected, found 3"), "{e}");
        // Truncated inside a transfer function.
        let cut = GOOD.rfind(" 85.696 14.812").unwrap();
        let e = parse(&GOOD[..cut]).unwrap_err();
        assert!(e.to_string().contains("denominator of transfer function #4 expected, found end of file"), "{e}");
        let e = parse(&GOOD.replace(" 1 order", " 13 order")).unwrap_err();
        assert!(e.to_string().starts_with("Pitch.ipt:16: NORDER(1) (order of transfer function #1) must be between 0 and 12"), "{e}");
        let e = parse(" only a title\r\n").unwrap_err();
        assert_eq!(e.to_string(), "Pitch.ipt:2: CntrlRgn expected, found end of file");
    }
}
