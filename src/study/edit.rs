//! Edits of FAST input files as text, so that everything not edited stays byte for byte:
//! set a variable's value, multiply a table column, make file names absolute, reshape the
//! blade's sweep curve. Lines keep their layout; a longer number pushes the rest right.

use std::path::Path;

use crate::input::grammar::{items, parse_real};

/// Byte range of an item of `line` (quotes included for a quoted one).
fn item_range(line: &str, text: &str, quoted: bool) -> std::ops::Range<usize> {
    let start = text.as_ptr() as usize - line.as_ptr() as usize;
    if quoted {
        start - 1..start + text.len() + 1
    } else {
        start..start + text.len()
    }
}

fn replace_range(line: &str, r: std::ops::Range<usize>, new: &str) -> String {
    let mut s = String::with_capacity(line.len() + new.len());
    s.push_str(&line[..r.start]);
    s.push_str(new);
    let rest = &line[r.end..];
    if !rest.is_empty() && !rest.starts_with([' ', '\t', ',']) {
        s.push(' ');
    }
    s.push_str(rest);
    s
}

/// Splits text into lines keeping the line end of each (so CRLF files stay CRLF).
fn lines_with_ends(text: &str) -> Vec<(&str, &str)> {
    let mut out = Vec::new();
    let mut rest = text;
    while !rest.is_empty() {
        let (line, end, next) = match rest.find('\n') {
            Some(i) if i > 0 && rest.as_bytes()[i - 1] == b'\r' => (&rest[..i - 1], "\r\n", &rest[i + 1..]),
            Some(i) => (&rest[..i], "\n", &rest[i + 1..]),
            None => (rest, "", ""),
        };
        out.push((line, end));
        rest = next;
    }
    out
}

fn join(lines: &[(String, &str)]) -> String {
    lines.iter().map(|(l, e)| format!("{l}{e}")).collect()
}

/// The label of a FAST "value  Label  - description" line: the item after the value.
fn label_of(line: &str) -> Option<String> {
    items(line).get(1).map(|i| i.text.to_string())
}

/// Sets the value of `variable` (matched case-insensitively on the label after the value) to
/// `value`; a quoted old value stays quoted. Err names what was not found.
pub fn set_value(text: &str, variable: &str, value: &str) -> Result<String, String> {
    let mut out: Vec<(String, &str)> = Vec::new();
    let mut done = false;
    for (line, end) in lines_with_ends(text) {
        let it = items(line);
        if !done && it.len() >= 2 && it[1].text.eq_ignore_ascii_case(variable) {
            let v = if it[0].quoted { format!("\"{}\"", value.trim_matches('"')) } else { value.to_string() };
            out.push((replace_range(line, item_range(line, it[0].text, it[0].quoted), &v), end));
            done = true;
        } else {
            out.push((line.to_string(), end));
        }
    }
    if done {
        Ok(join(&out))
    } else {
        Err(format!("no line sets {variable}"))
    }
}

/// Inserts `new_line` after the line that sets `variable`, with that line's line end.
pub fn insert_after(text: &str, variable: &str, new_line: &str) -> Result<String, String> {
    let mut out = String::with_capacity(text.len() + new_line.len() + 2);
    let mut done = false;
    for (line, end) in lines_with_ends(text) {
        out.push_str(line);
        out.push_str(end);
        let it = items(line);
        if !done && it.len() >= 2 && it[1].text.eq_ignore_ascii_case(variable) {
            out.push_str(new_line);
            out.push_str(if end.is_empty() { "\n" } else { end });
            done = true;
        }
    }
    if done {
        Ok(out)
    } else {
        Err(format!("no line sets {variable}"))
    }
}

/// The value token of `variable` (as written, quotes removed), if a line sets it.
pub fn get_value(text: &str, variable: &str) -> Option<String> {
    lines_with_ends(text).into_iter().find_map(|(line, _)| {
        let it = items(line);
        (it.len() >= 2 && it[1].text.eq_ignore_ascii_case(variable)).then(|| it[0].text.to_string())
    })
}

/// Formats `v` to replace the number `old`, keeping its style: E notation stays E notation,
/// fixed keeps at least its decimals and seven significant digits.
pub fn format_like(old: &str, v: f64) -> String {
    let has_exp = old.contains(['e', 'E', 'd', 'D']);
    if v == 0.0 {
        return if has_exp { "0.0E+00".into() } else { "0.0".into() };
    }
    if has_exp || v.abs() >= 1e7 || v.abs() < 1e-4 {
        return format!("{v:.6E}");
    }
    let decimals = old.split_once('.').map(|(_, d)| d.len()).unwrap_or(0);
    let int_digits = (v.abs().log10().floor() as i32 + 1).max(1);
    let need = (7 - int_digits).max(0) as usize;
    format!("{:.*}", decimals.max(need).min(10), v)
}

/// Applies `f` to every value of column `column` of the first table that names it in a
/// heading line (a line of words, one of them the column name, case-insensitive). A units line
/// of parenthesised words may follow the heading; the table's rows are the following lines with
/// as many items as the heading whose item in that column is a number. Returns the new text and
/// the number of rows changed.
pub fn map_column(text: &str, column: &str, mut f: impl FnMut(usize, f64) -> f64) -> Result<(String, usize), String> {
    let lines = lines_with_ends(text);
    let mut out: Vec<(String, &str)> = lines.iter().map(|(l, e)| (l.to_string(), *e)).collect();
    let heading = lines.iter().position(|(l, _)| {
        let it = items(l);
        it.len() >= 2 && it.iter().all(|i| parse_real(i.text).is_none()) && it.iter().any(|i| i.text.eq_ignore_ascii_case(column))
    });
    let Some(h) = heading else { return Err(format!("no table has a column {column}")) };
    let head = items(lines[h].0);
    let ncol = head.len();
    let col = head.iter().position(|i| i.text.eq_ignore_ascii_case(column)).unwrap_or(0);
    let mut r = h + 1;
    if lines.get(r).is_some_and(|(l, _)| {
        let it = items(l);
        !it.is_empty() && it.iter().all(|i| i.text.starts_with('('))
    }) {
        r += 1;
    }
    let mut rows = 0;
    while let Some((line, _)) = lines.get(r) {
        let it = items(line);
        if it.len() < ncol {
            break;
        }
        let Some(old) = parse_real(it[col].text) else { break };
        let new = format_like(it[col].text, f(rows, old));
        out[r].0 = replace_range(line, item_range(line, it[col].text, it[col].quoted), &new);
        rows += 1;
        r += 1;
    }
    if rows == 0 {
        return Err(format!("the table with column {column} (line {}) has no rows", h + 1));
    }
    Ok((join(&out), rows))
}

/// The values of column `column` (see [`map_column`]).
pub fn column_values(text: &str, column: &str) -> Result<Vec<f64>, String> {
    let mut v = Vec::new();
    map_column(text, column, |_, x| {
        v.push(x);
        x
    })?;
    Ok(v)
}

/// Multiplies column `column` by `factor`.
pub fn multiply_column(text: &str, column: &str, factor: f64) -> Result<(String, usize), String> {
    map_column(text, column, |_, x| x * factor)
}

/// Rewrites the file names in `text` (written in `referrer`) as absolute paths, so that the
/// file works from any directory: the first item of lines whose label ends in `File` (with an
/// optional `(k)`) or is `FoilNm`, and the label-less quoted lines that follow `FoilNm`.
/// `keep` names variables left as they are (the caller sets them itself).
pub fn absolute_file_names(text: &str, referrer: &Path, keep: &[&str]) -> String {
    let mut out: Vec<(String, &str)> = Vec::new();
    let mut in_foils = false;
    for (line, end) in lines_with_ends(text) {
        let it = items(line);
        let label = label_of(line).unwrap_or_default();
        let base = label.split('(').next().unwrap_or("").to_ascii_lowercase();
        let is_file_line = it.first().is_some_and(|i| i.quoted)
            && (base.ends_with("file") || base == "foilnm" || (in_foils && it.len() == 1))
            && !keep.iter().any(|k| k.eq_ignore_ascii_case(&label));
        if base == "foilnm" {
            in_foils = true;
        } else if !(in_foils && it.len() == 1 && it[0].quoted) {
            in_foils = false;
        }
        if is_file_line && !it[0].text.trim().is_empty() {
            let joined = crate::input::paths::joined(referrer, it[0].text);
            let found = crate::input::paths::find_existing(&joined).unwrap_or(joined);
            let abs = std::path::absolute(&found).unwrap_or(found);
            let new = format!("\"{}\"", abs.display());
            out.push((replace_range(line, item_range(line, it[0].text, true), &new), end));
        } else {
            out.push((line.to_string(), end));
        }
    }
    join(&out)
}

/// The sweep curve of a blade's PreswpRef column as Larwood's parameters: sweep starts at the
/// last station with zero offset before the tip (`x_s`, as a blade fraction) and follows
/// `S(x) = S_tip ((x - x_s)/(1 - x_s))^γ` outboard of it (the curve of table 4.1). γ is the
/// least-squares fit of `ln(S/S_tip)` on `ln u` over the stations between start and tip
/// (1 when there are none).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweepCurve {
    pub start: f64,
    pub tip: f64,
    pub exponent: f64,
}

impl SweepCurve {
    pub fn fit(fract: &[f64], sweep: &[f64]) -> Result<SweepCurve, String> {
        let n = fract.len().min(sweep.len());
        if n < 2 {
            return Err("the blade table has fewer than two stations".into());
        }
        let tip = sweep[n - 1];
        if tip == 0.0 {
            return Err("the blade has no tip sweep (PreswpRef at the tip is 0)".into());
        }
        let s0 = (0..n - 1).rev().find(|&i| sweep[i] == 0.0).ok_or("PreswpRef is not zero at any inboard station: no sweep start")?;
        let start = fract[s0];
        let (mut sxy, mut sxx) = (0.0, 0.0);
        for i in s0 + 1..n - 1 {
            let u = (fract[i] - start) / (1.0 - start);
            let r = sweep[i] / tip;
            if u > 0.0 && u < 1.0 && r > 0.0 {
                sxy += u.ln() * r.ln();
                sxx += u.ln() * u.ln();
            }
        }
        let exponent = if sxx > 0.0 { sxy / sxx } else { 1.0 };
        Ok(SweepCurve { start, tip, exponent })
    }

    pub fn at(&self, x: f64) -> f64 {
        if x <= self.start {
            0.0
        } else {
            self.tip * ((x - self.start) / (1.0 - self.start)).powf(self.exponent)
        }
    }
}

/// Multiplies the blade's PreswpRef column (tip sweep and the whole curve with it) by `factor`;
/// a blade without tip sweep is refused (the factor would change nothing).
pub fn scale_tip_sweep(text: &str, factor: f64) -> Result<String, String> {
    let sweep = column_values(text, "PreswpRef")?;
    if sweep.last().is_none_or(|&t| t == 0.0) {
        return Err("the blade has no tip sweep (PreswpRef at the tip is 0)".into());
    }
    Ok(multiply_column(text, "PreswpRef", factor)?.0)
}

/// Multiplies the sweep exponent of the blade file's PreswpRef curve by `factor`: the curve is
/// fitted ([`SweepCurve::fit`]) and PreswpRef rewritten from it with the new exponent, tip and
/// start kept.
pub fn scale_sweep_exponent(text: &str, factor: f64) -> Result<String, String> {
    let fract = column_values(text, "BlFract")?;
    let sweep = column_values(text, "PreswpRef")?;
    let mut c = SweepCurve::fit(&fract, &sweep)?;
    c.exponent *= factor;
    let (t, _) = map_column(text, "PreswpRef", |i, _| c.at(fract[i]))?;
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    const BLADE: &str = "---- header\r\n  21        NBlInpSt    - Number\r\nBlFract  BMassDen  GJStff       PreswpRef\r\n(-)      (kg/m)    (Nm^2)       (m)\r\n0.00000  1447.607  2655.23E+06  0.0\r\n0.50000   180.333   408.80E+06  0.0\r\n0.75000   100.000     4.40E+06  0.25\r\n1.00000    11.353     0.18E+06  1.0\r\n---------- BLADE MODE SHAPES\r\n";

    #[test]
    fn multiplies_a_column_and_keeps_the_rest() {
        let (t, n) = multiply_column(BLADE, "bmassden", 1.1).unwrap();
        assert_eq!(n, 4);
        let v = column_values(&t, "BMassDen").unwrap();
        for (a, b) in v.iter().zip([1447.607, 180.333, 100.0, 11.353]) {
            assert!((a / (b * 1.1) - 1.0).abs() < 1e-6, "{a} {b}");
        }
        assert_eq!(column_values(&t, "GJStff").unwrap(), column_values(BLADE, "GJStff").unwrap());
        assert!(t.contains("\r\n  21        NBlInpSt    - Number\r\n"));
        assert!(t.ends_with("MODE SHAPES\r\n"));
        assert!(multiply_column(BLADE, "Nope", 2.0).unwrap_err().contains("Nope"));
    }

    #[test]
    fn sets_values_keeping_quotes() {
        let t = "  40.0      TMax        - Total run time (s)\n\"a.dat\"    TwrFile - x\n";
        let u = set_value(t, "tmax", "12.5").unwrap();
        assert!(u.starts_with("  12.5      TMax"), "{u}");
        let u = set_value(&u, "TwrFile", "b.dat").unwrap();
        assert!(u.contains("\"b.dat\"    TwrFile"), "{u}");
        assert_eq!(get_value(&u, "TMAX").as_deref(), Some("12.5"));
        assert!(set_value(t, "DT", "1").is_err());
    }

    #[test]
    fn sweep_curve_round_trips() {
        let fract = [0.0, 0.5, 0.6, 0.8, 0.9, 1.0];
        let c0 = SweepCurve { start: 0.5, tip: 2.0, exponent: 2.0 };
        let sweep: Vec<f64> = fract.iter().map(|&x| c0.at(x)).collect();
        let c = SweepCurve::fit(&fract, &sweep).unwrap();
        assert!((c.exponent - 2.0).abs() < 1e-12 && c.start == 0.5 && c.tip == 2.0, "{c:?}");
        assert!(SweepCurve::fit(&fract, &[0.0; 6]).is_err());
    }

    #[test]
    fn scales_sweep_exponent() {
        let t = scale_sweep_exponent(BLADE, 2.0).unwrap();
        let s = column_values(&t, "PreswpRef").unwrap();
        // Fitted exponent: 0.25 at u = 0.5 gives 2; doubled to 4: 0.5^4 = 0.0625.
        assert!((s[2] - 0.0625).abs() < 1e-6 && s[3] == 1.0 && s[1] == 0.0, "{s:?}");
    }

    #[test]
    fn absolute_names_for_file_lines_and_foils() {
        let dir = Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/legacy_inputs/fast-v7.00.01a-certtest/Test13_AD.ipt"));
        let t = "\"Wind\\x\"   WindFile - w\n   4   NumFoil - n\n\"AeroData\\WP_Baseline\\cylinder.dat\"    FoilNm   - f\n\"AeroData\\WP_Baseline\\s818_2703.dat\"\n  15  BldNodes - n\n";
        let u = absolute_file_names(t, dir, &["WindFile"]);
        assert!(u.starts_with("\"Wind\\x\""), "{u}");
        let l: Vec<&str> = u.lines().collect();
        assert!(l[2].starts_with('"') && l[2].contains("/AeroData/WP_Baseline/cylinder.dat\""), "{u}");
        assert!(l[3].contains("/AeroData/WP_Baseline/s818_2703.dat\""), "{u}");
        assert!(Path::new(l[3].trim_matches('"')).is_absolute());
        assert_eq!(l[4], "  15  BldNodes - n");
    }
}
