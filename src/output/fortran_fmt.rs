//! Fortran edit descriptors for numeric output: `Ew.d[Ee]`, `Dw.d`, `ESw.d[Ee]`, `ENw.d[Ee]`,
//! `Fw.d`, `Gw.d[Ee]`, `Iw[.m]`, `Aw`, with an optional `kP` scale factor (`1PE12.4`).
//!
//! FAST writes its tables through such descriptors (the deck's `OutFmt`, `F8.3` for time; the
//! summary files' `F`, `ES` and `I` fields); the CertTest references were written by Intel
//! Visual Fortran. The rules reproduced here are the Fortran standard's, with the processor
//! choices both Intel Fortran and gfortran make:
//!
//! * digits are the correctly rounded decimal expansion of the binary value (ties to even on the
//!   exact binary value, as glibc and Intel's run time round);
//! * `E` and `F` write the optional zero before the decimal point when the field has room for it
//!   (` 0.123E+01`, `0.500`), and drop it otherwise (`-.123E+01`);
//! * without `Ee` the exponent is `E±dd`, or `±ddd` (no letter) for exponents of 100 to 999;
//! * a value that does not fit, an exponent too wide for `Ee`, fills the field with `*`;
//! * `Inf` is written `Infinity`, `-Infinity`, `Inf` or `-Inf` as the width allows, `NaN` as `NaN`,
//!   right-justified;
//! * with `w = 0` (`F0.3`) the field is as narrow as possible, without the optional zero;
//! * a value whose printed digits are all zero has no minus sign (`-0.0` and `-1E-9` in `F8.3`
//!   give `   0.000`): Intel Fortran's default (`/assume:nominus0`). The references never show a
//!   negative zero. gfortran would write `-0.000`. Apart from that sign, 13,000 values (random,
//!   near rounding ties, tiny, huge) written with 24 descriptors agree byte for byte with gfortran.
//!
//! `G` chooses `F` editing with `w-n` columns and `n` trailing blanks (`n = 4`, or `e+2` with
//! `Ee`) when the value rounded to `d` significant digits lies in `[0.1, 10^d)`, else `E`.

use std::fmt;
use std::path::Path;

use crate::error::InputError;

/// The edit descriptor letter(s).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Edit {
    E,
    /// `E` with the letter `D` in the exponent.
    D,
    ES,
    EN,
    F,
    G,
    I,
    A,
}

/// A parsed edit descriptor.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FortranFormat {
    pub edit: Edit,
    /// Field width; `0` means "as wide as needed" (`F0.3`, `I0`, `A`).
    pub w: usize,
    /// Digits after the point (`E`, `ES`, `EN`, `F`, `G`) or minimum digits (`Iw.m`).
    pub d: usize,
    /// Exponent digits (`Ee`), `None` for the default exponent form.
    pub e: Option<usize>,
    /// Scale factor `kP` (applies to `E`, `D`, `F` and the `E` form of `G`).
    pub k: i32,
}

/// A descriptor that cannot be parsed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct FormatError(pub String);

impl fmt::Display for FormatError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for FormatError {}

/// Reads an unsigned decimal number at the start of `s`.
fn take_uint(s: &str) -> (Option<usize>, &str) {
    let n = s.bytes().take_while(u8::is_ascii_digit).count();
    if n == 0 {
        (None, s)
    } else {
        (s[..n].parse().ok(), &s[n..])
    }
}

impl FortranFormat {
    /// Parses one descriptor, e.g. `ES10.3E2`, `F8.3`, `1PE12.4`, `I5`, `A10`, `(G12.5)`;
    /// case and surrounding blanks are ignored.
    pub fn parse(text: &str) -> Result<Self, FormatError> {
        let bad = |why: &str| FormatError(format!("\"{}\" is not a supported Fortran edit descriptor: {why}", text.trim()));
        let mut s: String = text.trim().to_ascii_uppercase();
        if s.starts_with('(') && s.ends_with(')') {
            s = s[1..s.len() - 1].trim().to_string();
        }
        let s = s.replace(' ', "");
        let mut rest = s.as_str();

        // Optional scale factor: [sign] digits 'P' [,]
        let mut k = 0i32;
        if let Some(p) = rest.find('P') {
            let head = &rest[..p];
            let (neg, digits) = match head.strip_prefix('-') {
                Some(d) => (true, d),
                None => (false, head.strip_prefix('+').unwrap_or(head)),
            };
            if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
                return Err(bad("scale factor must be kP"));
            }
            k = digits.parse::<i32>().map_err(|_| bad("scale factor too large"))?;
            if neg {
                k = -k;
            }
            rest = &rest[p + 1..];
            rest = rest.strip_prefix(',').unwrap_or(rest);
        }

        let (edit, after) = if let Some(r) = rest.strip_prefix("ES") {
            (Edit::ES, r)
        } else if let Some(r) = rest.strip_prefix("EN") {
            (Edit::EN, r)
        } else if let Some(r) = rest.strip_prefix('E') {
            (Edit::E, r)
        } else if let Some(r) = rest.strip_prefix('D') {
            (Edit::D, r)
        } else if let Some(r) = rest.strip_prefix('F') {
            (Edit::F, r)
        } else if let Some(r) = rest.strip_prefix('G') {
            (Edit::G, r)
        } else if let Some(r) = rest.strip_prefix('I') {
            (Edit::I, r)
        } else if let Some(r) = rest.strip_prefix('A') {
            (Edit::A, r)
        } else {
            return Err(bad("expected E, ES, EN, D, F, G, I or A"));
        };

        let (w, after) = take_uint(after);
        if edit == Edit::A {
            if !after.is_empty() {
                return Err(bad("A takes only a width"));
            }
            return match w {
                Some(0) => Err(bad("A width must be positive")),
                w => Ok(FortranFormat { edit, w: w.unwrap_or(0), d: 0, e: None, k }),
            };
        }
        let w = w.ok_or_else(|| bad("missing field width"))?;
        let (d, after) = match after.strip_prefix('.') {
            Some(r) => match take_uint(r) {
                (Some(d), r) => (Some(d), r),
                (None, _) => return Err(bad("missing digits after '.'")),
            },
            None => (None, after),
        };
        let (e, after) = match after.strip_prefix('E') {
            Some(r) => match take_uint(r) {
                (Some(0), _) => return Err(bad("exponent width must be positive")),
                (Some(e), r) => (Some(e), r),
                (None, _) => return Err(bad("missing exponent width after E")),
            },
            None => (None, after),
        };
        if !after.is_empty() {
            return Err(bad("unexpected trailing text"));
        }
        match edit {
            Edit::I => {
                if e.is_some() {
                    return Err(bad("I takes no exponent"));
                }
                Ok(FortranFormat { edit, w, d: d.unwrap_or(1), e: None, k })
            }
            Edit::F => {
                if e.is_some() {
                    return Err(bad("F takes no exponent"));
                }
                let d = d.ok_or_else(|| bad("F needs w.d"))?;
                Ok(FortranFormat { edit, w, d, e: None, k })
            }
            _ => {
                let d = d.ok_or_else(|| bad("needs w.d"))?;
                if w == 0 {
                    return Err(bad("field width must be positive"));
                }
                if edit == Edit::D && e.is_some() {
                    return Err(bad("D takes no exponent width"));
                }
                if matches!(edit, Edit::E | Edit::D) && !(-(d as i32) < k && k < d as i32 + 2) {
                    return Err(bad("scale factor k must satisfy -d < k < d+2"));
                }
                if edit == Edit::G && d == 0 {
                    return Err(bad("G needs d > 0"));
                }
                Ok(FortranFormat { edit, w, d, e, k })
            }
        }
    }

    /// Parses the descriptor held by an input variable (e.g. the deck's `OutFmt`); errors name
    /// the file, line and variable.
    pub fn parse_input(text: &str, file: &Path, line: usize, variable: &str) -> Result<Self, InputError> {
        Self::parse(text).map_err(|e| InputError::invalid(file, Some(line), variable, e.0))
    }

    /// The field width (`0` for the natural-width forms).
    pub fn width(&self) -> usize {
        self.w
    }

    /// The value written through this descriptor.
    pub fn format(&self, value: f64) -> String {
        let mut s = String::new();
        self.write(value, &mut s);
        s
    }

    /// Appends a real value. Under `I` an integral value is written as that integer; any other
    /// real under `I`, and any real under `A`, fills the field with `*` (Fortran stops with a
    /// run-time error there; a table must not silently show a wrong number).
    pub fn write(&self, value: f64, out: &mut String) {
        match self.edit {
            Edit::I => {
                if value.fract() == 0.0 && value.abs() < 9.0e18 {
                    self.write_int(value as i64, out)
                } else {
                    stars(self.w.max(1), out)
                }
            }
            Edit::A => stars(self.w.max(1), out),
            _ if !value.is_finite() => self.non_finite(value, out),
            Edit::F => {
                let body = fixed(value * 10f64.powi(self.k), self.d);
                place(body, self.w, out)
            }
            Edit::E | Edit::D => place(self.exp_form(value, self.k), self.w, out),
            Edit::ES if self.w > 0 && self.d < 40 && self.e.is_none_or(|e| e < 10) => self.write_es(value, out),
            Edit::ES => place(self.exp_form_es(value), self.w, out),
            Edit::EN => place(self.exp_form_en(value), self.w, out),
            Edit::G => self.write_g(value, out),
        }
    }

    /// Appends an integer (`Iw[.m]`; under a real descriptor it is written as a real).
    pub fn write_int(&self, value: i64, out: &mut String) {
        if self.edit != Edit::I {
            return self.write(value as f64, out);
        }
        let mag = value.unsigned_abs().to_string();
        let digits = if self.d == 0 && value == 0 {
            String::new()
        } else if mag.len() < self.d {
            format!("{}{mag}", "0".repeat(self.d - mag.len()))
        } else {
            mag
        };
        let body = if value < 0 { format!("-{digits}") } else { digits };
        place(Body::plain(body), self.w, out)
    }

    /// Appends text (`Aw`: right-justified when shorter, its first `w` chars when longer);
    /// under a numeric descriptor the field is filled with `*`.
    pub fn write_str(&self, s: &str, out: &mut String) {
        if self.edit != Edit::A {
            return stars(self.w.max(1), out);
        }
        let n = s.chars().count();
        if self.w == 0 || n == self.w {
            out.push_str(s);
        } else if n < self.w {
            out.extend(std::iter::repeat(' ').take(self.w - n));
            out.push_str(s);
        } else {
            out.extend(s.chars().take(self.w));
        }
    }

    fn non_finite(&self, value: f64, out: &mut String) {
        let w = self.w;
        let text = if value.is_nan() {
            "NaN"
        } else if value > 0.0 {
            if w == 0 || w >= 8 { "Infinity" } else { "Inf" }
        } else if w == 0 || w >= 9 {
            "-Infinity"
        } else {
            "-Inf"
        };
        place(Body::plain(text.to_string()), w, out)
    }

    /// The exponent field for decimal exponent `x`, or `None` when it cannot be written.
    fn exponent(&self, x: i32) -> Option<String> {
        let sign = if x < 0 { '-' } else { '+' };
        let mag = x.unsigned_abs();
        let letter = if self.edit == Edit::D { 'D' } else { 'E' };
        match self.e {
            Some(e) => {
                let s = mag.to_string();
                (s.len() <= e).then(|| format!("{letter}{sign}{}{s}", "0".repeat(e - s.len())))
            }
            None if mag <= 99 => Some(format!("{letter}{sign}{mag:02}")),
            None if mag <= 999 => Some(format!("{sign}{mag:03}")),
            None => None,
        }
    }

    /// `Ew.d` with scale factor `k`.
    fn exp_form(&self, value: f64, k: i32) -> Body {
        let d = self.d as i32;
        let neg = value.is_sign_negative();
        // Significant digits written: d+1 when k > 0, else d+k.
        let sig = if k > 0 { d + 1 } else { d + k };
        let (digits, x) = sci_digits(value.abs(), sig as usize);
        let zero = value == 0.0;
        let (int_part, frac_part, exp) = if k > 0 {
            let k = k as usize;
            let exp = if zero { 0 } else { x - k as i32 + 1 };
            (digits[..k].to_string(), digits[k..].to_string(), exp)
        } else {
            let lead = "0".repeat((-k) as usize);
            let exp = if zero { 0 } else { x + 1 - k };
            (String::new(), format!("{lead}{digits}"), exp)
        };
        let Some(exp) = self.exponent(exp) else { return Body::overflow() };
        Body::number(neg, int_part, frac_part, exp, true)
    }

    /// `ESw.d`: one non-zero digit before the point.
    fn exp_form_es(&self, value: f64) -> Body {
        let (digits, x) = sci_digits(value.abs(), self.d + 1);
        let exp = if value == 0.0 { 0 } else { x };
        let Some(exp) = self.exponent(exp) else { return Body::overflow() };
        Body::number(value.is_sign_negative(), digits[..1].to_string(), digits[1..].to_string(), exp, true)
    }

    /// `ESw.d[Ee]` of a finite value with `w > 0` (FAST's OutFmt, `ES10.3E2`), written as
    /// [`Self::exp_form_es`] and [`place`] do but without allocating: the digits of the
    /// correctly rounded `{:.*e}` form in a stack buffer, the field built in another.
    fn write_es(&self, value: f64, out: &mut String) {
        let n = self.d + 1;
        let mut digits = StackText::default();
        let exp = if value == 0.0 {
            digits.fill(b'0', n);
            0
        } else {
            let mut sci = StackText::default();
            // `{:.*e}` of n significant digits: "d.ddde-x"; at most 3 + 40 + 5 bytes.
            let _ = std::fmt::Write::write_fmt(&mut sci, format_args!("{:.*e}", n - 1, value.abs()));
            let text = sci.as_bytes();
            let e_at = text.iter().position(|&b| b == b'e').expect("exponent form");
            for &b in text[..e_at].iter().filter(|b| b.is_ascii_digit()) {
                digits.push(b);
            }
            std::str::from_utf8(&text[e_at + 1..]).ok().and_then(|t| t.parse::<i32>().ok()).expect("exponent")
        };
        let mut field = StackText::default();
        let digits = digits.as_bytes();
        if value.is_sign_negative() && digits.iter().any(|&b| b != b'0') {
            field.push(b'-');
        }
        field.push(digits[0]);
        field.push(b'.');
        field.extend(&digits[1..]);
        // The exponent field, as [`Self::exponent`] writes it.
        let mag = exp.unsigned_abs();
        let sign = if exp < 0 { b'-' } else { b'+' };
        let mut mag_text = StackText::default();
        let _ = std::fmt::Write::write_fmt(&mut mag_text, format_args!("{mag}"));
        let mag_text = mag_text.as_bytes();
        match self.e {
            Some(e) if mag_text.len() <= e => {
                field.push(b'E');
                field.push(sign);
                field.fill(b'0', e - mag_text.len());
                field.extend(mag_text);
            }
            Some(_) => return stars(self.w, out),
            None if mag <= 99 => {
                field.push(b'E');
                field.push(sign);
                field.fill(b'0', 2 - mag_text.len());
                field.extend(mag_text);
            }
            None if mag <= 999 => {
                field.push(sign);
                field.fill(b'0', 3 - mag_text.len());
                field.extend(mag_text);
            }
            None => return stars(self.w, out),
        }
        let text = field.as_bytes();
        if text.len() > self.w {
            return stars(self.w, out);
        }
        out.extend(std::iter::repeat(' ').take(self.w - text.len()));
        out.push_str(std::str::from_utf8(text).expect("ASCII"));
    }

    /// `ENw.d`: exponent a multiple of 3, 1 to 3 digits before the point.
    fn exp_form_en(&self, value: f64) -> Body {
        let a = value.abs();
        let d = self.d;
        let (int_part, frac_part, exp) = if a == 0.0 {
            ("0".to_string(), "0".repeat(d), 0)
        } else {
            // The exact decimal exponent of the value, then its digits rounded to the 1-3
            // integer digits and d decimals that exponent allows. A carry (999.96 -> 1000.0)
            // adds an integer digit, or moves to the next multiple of 3 from three digits.
            let (_, x) = sci_digits(a, 40);
            let mut e3 = x - x.rem_euclid(3);
            let mut n_int = (x - e3 + 1) as usize;
            let (mut digits, x2) = sci_digits(a, n_int + d);
            if x2 > x {
                if n_int == 3 {
                    e3 += 3;
                    n_int = 1;
                    digits.truncate(1 + d);
                } else {
                    n_int += 1;
                    digits.push('0');
                }
            }
            (digits[..n_int].to_string(), digits[n_int..].to_string(), e3)
        };
        let Some(exp) = self.exponent(exp) else { return Body::overflow() };
        Body::number(value.is_sign_negative(), int_part, frac_part, exp, true)
    }

    /// `Gw.d[Ee]`: `F` form with trailing blanks in `[0.1, 10^d)` (after rounding), else `E`.
    fn write_g(&self, value: f64, out: &mut String) {
        let n = self.e.map_or(4, |e| e + 2);
        let d = self.d;
        let f_decimals = if value == 0.0 {
            Some(d - 1)
        } else {
            let (_, x) = sci_digits(value.abs(), d);
            (-1..d as i32).contains(&x).then(|| (d as i32 - 1 - x) as usize)
        };
        match f_decimals {
            Some(dec) if self.w > n => {
                place(fixed(value, dec), self.w - n, out);
                out.extend(std::iter::repeat(' ').take(n));
            }
            Some(_) => stars(self.w, out),
            None => {
                let as_e = FortranFormat { edit: Edit::E, ..*self };
                let k = if -(d as i32) < self.k && self.k < d as i32 + 2 { self.k } else { 0 };
                place(as_e.exp_form(value, k), self.w, out)
            }
        }
    }
}

impl fmt::Display for FortranFormat {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.k != 0 {
            write!(f, "{}P", self.k)?;
        }
        let letter = match self.edit {
            Edit::E => "E",
            Edit::D => "D",
            Edit::ES => "ES",
            Edit::EN => "EN",
            Edit::F => "F",
            Edit::G => "G",
            Edit::I => "I",
            Edit::A => "A",
        };
        match self.edit {
            Edit::A if self.w == 0 => write!(f, "A"),
            Edit::A => write!(f, "A{}", self.w),
            Edit::I if self.d == 1 => write!(f, "I{}", self.w),
            _ => {
                write!(f, "{letter}{}.{}", self.w, self.d)?;
                match self.e {
                    Some(e) => write!(f, "E{e}"),
                    None => Ok(()),
                }
            }
        }
    }
}

/// `n` correctly rounded significant digits of `a >= 0` and the decimal exponent of the first
/// (`a = 0.0` gives `n` zeros and exponent 0). `n = 0` gives no digits and the exponent the
/// value has once rounded to a power of ten.
fn sci_digits(a: f64, n: usize) -> (String, i32) {
    if a == 0.0 {
        return ("0".repeat(n), 0);
    }
    if n == 0 {
        // Rounding to zero significant digits: 0.d1... x 10^(x+1) rounds to 10^(x+1) when
        // d1 >= 5 (ties to even do not arise for 0 digits: 0.5 exactly rounds up here).
        let (d, x) = sci_digits(a, 1);
        return (String::new(), if d.as_bytes()[0] >= b'5' { x + 1 } else { x });
    }
    let s = format!("{:.*e}", n - 1, a);
    let (mant, exp) = s.split_once('e').expect("exponent form");
    let digits: String = mant.chars().filter(|c| c.is_ascii_digit()).collect();
    (digits, exp.parse().expect("exponent"))
}

/// `Fw.d` digits of a value: correctly rounded, sign dropped when every digit is zero.
fn fixed(value: f64, d: usize) -> Body {
    let s = format!("{:.*}", d, value.abs());
    let (int_part, frac_part) = match s.split_once('.') {
        Some((i, f)) => (i.to_string(), f.to_string()),
        None => (s.clone(), String::new()),
    };
    let int_part = if int_part == "0" { String::new() } else { int_part };
    Body::number(value.is_sign_negative(), int_part, frac_part, String::new(), d > 0)
}

/// ASCII text of at most 64 bytes on the stack (a field being built without allocating).
struct StackText {
    buf: [u8; 64],
    len: usize,
}

impl Default for StackText {
    fn default() -> Self {
        StackText { buf: [0; 64], len: 0 }
    }
}

impl StackText {
    fn push(&mut self, b: u8) {
        self.buf[self.len] = b;
        self.len += 1;
    }
    fn fill(&mut self, b: u8, n: usize) {
        self.buf[self.len..self.len + n].fill(b);
        self.len += n;
    }
    fn extend(&mut self, bytes: &[u8]) {
        self.buf[self.len..self.len + bytes.len()].copy_from_slice(bytes);
        self.len += bytes.len();
    }
    fn as_bytes(&self) -> &[u8] {
        &self.buf[..self.len]
    }
}

impl std::fmt::Write for StackText {
    fn write_str(&mut self, s: &str) -> std::fmt::Result {
        if self.len + s.len() > self.buf.len() {
            return Err(std::fmt::Error);
        }
        self.extend(s.as_bytes());
        Ok(())
    }
}

/// A field's text before justification.
struct Body {
    text: String,
    /// The text with the optional leading zero, when the form has one.
    with_zero: Option<String>,
}

impl Body {
    fn plain(text: String) -> Self {
        Body { text, with_zero: None }
    }

    fn overflow() -> Self {
        Body { text: String::new(), with_zero: None }
    }

    /// `[-]int.frac exp`; an empty integer part gets the optional zero (mandatory when there
    /// are no fraction digits either).
    fn number(neg: bool, int_part: String, frac_part: String, exp: String, zero_optional: bool) -> Self {
        let all_zero = int_part.bytes().chain(frac_part.bytes()).all(|b| b == b'0');
        let sign = if neg && !all_zero { "-" } else { "" };
        if int_part.is_empty() {
            let with = format!("{sign}0.{frac_part}{exp}");
            if zero_optional && !frac_part.is_empty() {
                Body { text: format!("{sign}.{frac_part}{exp}"), with_zero: Some(with) }
            } else {
                Body::plain(with)
            }
        } else {
            Body::plain(format!("{sign}{int_part}.{frac_part}{exp}"))
        }
    }
}

/// Right-justifies a body in `w` columns (`w = 0`: as is), with the optional zero when it fits;
/// asterisks when it does not fit.
fn place(body: Body, w: usize, out: &mut String) {
    if body.text.is_empty() {
        return stars(w.max(1), out);
    }
    // `w = 0` asks for the smallest field, so the optional zero is left out (as gfortran does).
    let text = match body.with_zero {
        Some(z) if w > 0 && z.len() <= w => z,
        _ => body.text,
    };
    if w == 0 {
        out.push_str(&text);
    } else if text.len() > w {
        stars(w, out)
    } else {
        out.extend(std::iter::repeat(' ').take(w - text.len()));
        out.push_str(&text);
    }
}

fn stars(w: usize, out: &mut String) {
    out.extend(std::iter::repeat('*').take(w));
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(desc: &str, v: f64) -> String {
        FortranFormat::parse(desc).unwrap().format(v)
    }

    /// The allocation-free `ES` path writes what the general one (exp_form_es + place) writes.
    #[test]
    fn es_fast_path_matches_general_path() {
        let mut values = vec![0.0, -0.0, 1.0, -1.0, 9.9995, 9.99949999, 0.5, 1e-300, 5e-324, f64::MAX, -f64::MIN_POSITIVE, 1e99, 9.9996e99, 1e100, 1e-99, 1e-100, 123456.789, -0.00012345];
        let mut x = 0.123_456_789_f64;
        for i in 0..4000 {
            // a deterministic spread over magnitudes and signs
            x = (x * 7.1 + 0.37).fract();
            let mag = 10f64.powi((i % 41) as i32 - 20) * if i % 3 == 0 { -1.0 } else { 1.0 };
            values.push(x * mag);
        }
        for desc in ["ES10.3E2", "ES12.5", "ES10.3", "ES15.7E3", "ES8.1E1", "ES6.3E2", "ES11.0E2", "ES30.20E4"] {
            let fmt = FortranFormat::parse(desc).unwrap();
            for &v in &values {
                let mut fast = String::new();
                fmt.write_es(v, &mut fast);
                let mut general = String::new();
                place(fmt.exp_form_es(v), fmt.w, &mut general);
                assert_eq!(fast, general, "{desc} of {v:e}");
            }
        }
    }

    #[test]
    fn es_as_in_fast_tables() {
        assert_eq!(f("ES10.3E2", 18.31), " 1.831E+01");
        assert_eq!(f("ES10.3E2", -0.02519), "-2.519E-02");
        assert_eq!(f("ES10.3E2", 0.0), " 0.000E+00");
        assert_eq!(f("ES10.3E2", -0.0), " 0.000E+00");
        assert_eq!(f("ES10.3E2", 999.95), " 1.000E+03"); // 999.95 is 999.95000000000004547 in binary
        assert_eq!(f("ES10.3E2", 999.9499999), " 9.999E+02");
        assert_eq!(f("ES10.3E2", 999.950001), " 1.000E+03");
        assert_eq!(f("ES10.3E2", 9.9995e2), " 1.000E+03");
        assert_eq!(f("ES10.3E2", -9.99951e-3), "-1.000E-02");
        assert_eq!(f("ES10.3E2", 1.0e99), " 1.000E+99");
        assert_eq!(f("ES10.3E2", 1.0e100), "**********");
        assert_eq!(f("ES10.3E2", 1.0e-100), "**********");
        assert_eq!(f("ES10.3E2", 5.0e-324), "**********");
        assert_eq!(f("ES10.3E3", 1.0e100), "1.000E+100");
        assert_eq!(f("ES10.3E3", -1.0e100), "**********");
        assert_eq!(f("ES11.3E3", 1.0e100), " 1.000E+100");
        assert_eq!(f("ES11.3E3", -1.5e-5), "-1.500E-005");
        assert_eq!(f("ES10.3", 1.0e100), " 1.000+100");
        assert_eq!(f("ES10.3", -2.5e-120), "-2.500-120");
        assert_eq!(f("ES10.3", 1.7e308), " 1.700+308");
        assert_eq!(f("ES9.3E2", -1.0), "*********");
        assert_eq!(f("ES9.3E2", 1.0), "1.000E+00");
        assert_eq!(f("ES12.4E2", 123456.0), "  1.2346E+05");
        assert_eq!(f("ES8.0E2", 2.5), "  2.E+00");
        assert_eq!(f("ES8.0E2", 3.5), "  4.E+00");
    }

    #[test]
    fn e_leading_zero_and_scale() {
        assert_eq!(f("E10.3", 1.0), " 0.100E+01");
        assert_eq!(f("E9.3", 1.0), "0.100E+01");
        assert_eq!(f("E9.3", -1.0), "-.100E+01");
        assert_eq!(f("E8.3", -1.0), "********");
        assert_eq!(f("E12.4E3", 0.000123456), " 0.1235E-003");
        assert_eq!(f("E10.3", 0.0), " 0.000E+00");
        assert_eq!(f("E10.3", 9.9996), " 0.100E+02");
        assert_eq!(f("1PE10.3", 12.345), " 1.235E+01"); // 12.345 is just above ...45 in binary
        assert_eq!(f("1PE10.3", -0.012345), "-1.235E-02");
        assert_eq!(f("2PE10.3", 12.3456), " 12.35E+00");
        assert_eq!(f("-1PE10.3", 12.3456), " 0.012E+03");
        assert_eq!(f("D10.3", 1.0), " 0.100D+01");
        assert_eq!(f("E11.4", 1.0e200), " 0.1000+201");
    }

    #[test]
    fn en_engineering() {
        assert_eq!(f("EN12.3", 1234.5678), "   1.235E+03");
        assert_eq!(f("EN12.3", 12345.678), "  12.346E+03");
        assert_eq!(f("EN12.3", 123456.78), " 123.457E+03");
        assert_eq!(f("EN12.3", 999.9996), "   1.000E+03");
        assert_eq!(f("EN12.3", 999999.9996), "   1.000E+06");
        assert_eq!(f("EN12.3", -0.00123), "  -1.230E-03");
        assert_eq!(f("EN12.3", 0.0), "   0.000E+00");
        assert_eq!(f("EN10.2", 0.0456), " 45.60E-03");
        assert_eq!(f("EN12.3", 99.9996), " 100.000E+00");
        assert_eq!(f("EN12.3", 9.99996), "  10.000E+00");
        assert_eq!(f("EN12.3", 1.0e23), " 100.000E+21");
    }

    #[test]
    fn f_editing() {
        assert_eq!(f("F8.3", 10.0), "  10.000");
        assert_eq!(f("F8.3", 10.02), "  10.020");
        assert_eq!(f("F8.3", 0.5), "   0.500");
        assert_eq!(f("F4.3", 0.5), ".500");
        assert_eq!(f("F5.3", -0.5), "-.500");
        assert_eq!(f("F4.3", -0.5), "****");
        assert_eq!(f("F8.3", -0.0001), "   0.000");
        assert_eq!(f("F8.3", -0.0), "   0.000");
        assert_eq!(f("F8.3", 99999.9996), "********");
        assert_eq!(f("F8.3", 9999.9996), "********");
        assert_eq!(f("F9.3", 9999.9996), "10000.000");
        assert_eq!(f("F5.0", 3.4), "   3.");
        assert_eq!(f("F5.0", 0.4), "   0.");
        assert_eq!(f("F5.0", -0.4), "   0.");
        assert_eq!(f("F5.0", -2.5), "  -2.");
        assert_eq!(f("F0.3", -12.3456), "-12.346");
        assert_eq!(f("F0.3", 0.25), ".250");
        assert_eq!(f("F0.1", -0.25), "-.2");
        assert_eq!(f("F10.4", 1.0e-5), "    0.0000");
        assert_eq!(f("F10.1", 1.0e20), "**********");
        assert_eq!(f("1PF8.3", 1.5), "  15.000");
    }

    #[test]
    fn g_chooses_f_or_e() {
        assert_eq!(f("G12.5", 1.0), "  1.0000    ");
        assert_eq!(f("G12.5", 123.456), "  123.46    ");
        assert_eq!(f("G12.5", 0.1), " 0.10000    ");
        assert_eq!(f("G12.5", 0.099999), " 0.99999E-01");
        assert_eq!(f("G12.5", 0.0999999), " 0.10000    ");
        assert_eq!(f("G12.5", 99999.4), "  99999.    ");
        assert_eq!(f("G12.5", 99999.6), " 0.10000E+06");
        assert_eq!(f("G12.5", 0.0), "  0.0000    ");
        assert_eq!(f("G12.5", -1.0e-10), "-0.10000E-09");
        assert_eq!(f("G12.5E3", 5.0), " 5.0000     ");
        assert_eq!(f("G12.5E3", 5.0e10), "0.50000E+011");
        assert_eq!(f("G10.3", 1.0e5), " 0.100E+06");
    }

    #[test]
    fn integers_and_text() {
        assert_eq!(f("I5", 42.0), "   42");
        let i5 = FortranFormat::parse("I5").unwrap();
        let mut s = String::new();
        i5.write_int(-1234, &mut s);
        i5.write_int(123456, &mut s);
        i5.write_int(0, &mut s);
        assert_eq!(s, "-1234*****    0");
        assert_eq!(f("I5", 4.5), "*****");
        assert_eq!(f("I5.3", 7.0), "  007");
        assert_eq!(f("I0", -17.0), "-17");
        let a = FortranFormat::parse("A6").unwrap();
        let mut s = String::new();
        a.write_str("Time", &mut s);
        a.write_str("RotSpeedXYZ", &mut s);
        assert_eq!(s, "  TimeRotSpe");
        assert_eq!(f("A6", 1.0), "******");
        let mut s = String::new();
        FortranFormat::parse("A").unwrap().write_str("as is", &mut s);
        assert_eq!(s, "as is");
    }

    #[test]
    fn non_finite() {
        assert_eq!(f("ES10.3E2", f64::NAN), "       NaN");
        assert_eq!(f("ES10.3E2", f64::INFINITY), "  Infinity");
        assert_eq!(f("ES10.3E2", f64::NEG_INFINITY), " -Infinity");
        assert_eq!(f("F8.3", f64::NEG_INFINITY), "    -Inf");
        assert_eq!(f("F4.1", f64::INFINITY), " Inf");
        assert_eq!(f("F3.1", f64::NEG_INFINITY), "***");
        assert_eq!(f("F2.1", f64::NAN), "**");
    }

    #[test]
    fn parse_and_display() {
        for d in ["ES10.3E2", "E12.4", "EN12.3E3", "F8.3", "G12.5", "I5", "A10", "1PE12.4", "D15.7"] {
            assert_eq!(FortranFormat::parse(d).unwrap().to_string(), d);
        }
        assert_eq!(FortranFormat::parse(" (es10.3e2) ").unwrap().to_string(), "ES10.3E2");
        assert_eq!(FortranFormat::parse("1P,E12.4").unwrap().k, 1);
        for bad in ["", "X10", "ES10", "F8", "ES10.3E", "ES10.3E0", "F8.3E2", "I5E2", "E10.0", "ES.3", "A0", "F8.3x", "3PE10.1", "G10.0"] {
            assert!(FortranFormat::parse(bad).is_err(), "{bad}");
        }
        let e = FortranFormat::parse_input("ZZ", Path::new("T.fst"), 171, "OutFmt").unwrap_err();
        assert!(e.to_string().starts_with("T.fst:171: OutFmt \"ZZ\" is not a supported"), "{e}");
    }
}
