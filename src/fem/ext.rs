//! CurveFAST's blade-file extension: the optional section after BLADE MODE SHAPES headed
//! `---- BLADE TORSION AND FINITE-ELEMENT MODE SHAPES ----` (docs/curvefast-blade-extension.md).
//! CurveFEM writes it (OutBlade); [`parse_curve_ext`] reads the raw lines that the blade reader
//! keeps in `BladeFile::curve_ext`.
#![allow(non_snake_case)]

use std::path::Path;

use crate::error::InputError;
use crate::input::grammar::{items, parse_int, parse_logical, parse_real, RawSection};

/// The header line CurveFEM writes (the reader matches the text inside the dashes).
pub const HEADER: &str = "---------------------- BLADE TORSION AND FINITE-ELEMENT MODE SHAPES --------------";

/// Names of the four modes in the order of the table columns.
pub const MODE_NAMES: [&str; 4] = ["F1", "F2", "E1", "T1"];

/// One finite-element node of the table (root excluded).
#[derive(Debug, Clone, PartialEq)]
pub struct FeNodeRow {
    /// Distance of the node from the rotor apex along j3 (m), as AeroDyn's RNodes.
    pub RNodeFE: f64,
    /// For F1, F2, E1, T1: translations along j1, j2, j3 (m) then rotations about j1, j2, j3
    /// (rad), pitched j system, per unit modal coordinate.
    pub modes: [[f64; 6]; 4],
}

/// The parsed section.
#[derive(Debug, Clone, PartialEq)]
pub struct CurveExt {
    /// Torsion mode structural damping (% of critical).
    pub BldTrDmp: f64,
    /// Torsional modal stiffness tuner (-).
    pub TrStTunr: f64,
    /// Use the finite-element eigenvectors below for all four blade modes (flag).
    pub UseFEModes: bool,
    /// Sweep-corrected aerodynamics (flag).
    pub SweepAero: bool,
    /// Correct the node mass for the swept element length (eq. 3.24 remark) (flag).
    pub SwpMassCor: bool,
    /// Natural frequencies of F1, F2, E1, T1 (Hz).
    pub FreqBF1: f64,
    pub FreqBF2: f64,
    pub FreqBE1: f64,
    pub FreqBT1: f64,
    /// Number of finite-element nodes in the table (root excluded).
    pub NFENodes: usize,
    pub nodes: Vec<FeNodeRow>,
}

impl CurveExt {
    pub fn frequencies(&self) -> [f64; 4] {
        [self.FreqBF1, self.FreqBF2, self.FreqBE1, self.FreqBT1]
    }
}

/// Writes the section (header line included), one line per string, in the documented layout.
pub fn write_curve_ext(ext: &CurveExt) -> Vec<String> {
    let mut out = vec![HEADER.to_string()];
    let flag = |b: bool| if b { "True" } else { "False" };
    out.push(format!("{:>12.4}   BldTrDmp    - Blade torsion mode structural damping in percent of critical (%)", ext.BldTrDmp));
    out.push(format!("{:>12.4}   TrStTunr    - Blade torsional modal stiffness tuner (-)", ext.TrStTunr));
    out.push(format!("{:>12}   UseFEModes  - Use the finite-element eigenvectors below for all four blade modes (flag)", flag(ext.UseFEModes)));
    out.push(format!("{:>12}   SweepAero   - Sweep-corrected aerodynamics (flag)", flag(ext.SweepAero)));
    out.push(format!("{:>12}   SwpMassCor  - Correct the node mass for the swept element length (flag)", flag(ext.SwpMassCor)));
    out.push(format!("{:>12.6}   FreqBF1     - Natural frequency of flap mode 1 (Hz)", ext.FreqBF1));
    out.push(format!("{:>12.6}   FreqBF2     - Natural frequency of flap mode 2 (Hz)", ext.FreqBF2));
    out.push(format!("{:>12.6}   FreqBE1     - Natural frequency of edge mode 1 (Hz)", ext.FreqBE1));
    out.push(format!("{:>12.6}   FreqBT1     - Natural frequency of torsion mode 1 (Hz)", ext.FreqBT1));
    out.push(format!("{:>12}   NFENodes    - Number of finite-element nodes below, root excluded, tip last (-)", ext.NFENodes));
    let mut h1 = format!("{:>12}", "RNodeFE");
    let mut h2 = format!("{:>12}", "(m)");
    for m in MODE_NAMES {
        for (c, u) in ["ux", "uy", "uz", "rx", "ry", "rz"].iter().zip(["(m)", "(m)", "(m)", "(rad)", "(rad)", "(rad)"]) {
            h1.push_str(&format!(" {:>14}", format!("{m}_{c}")));
            h2.push_str(&format!(" {:>14}", u));
        }
    }
    out.push(h1);
    out.push(h2);
    for row in &ext.nodes {
        let mut l = format!("{:>12.5}", row.RNodeFE);
        for m in &row.modes {
            for v in m {
                l.push_str(&format!(" {:>14}", super::io::es(*v, 6)));
            }
        }
        out.push(l);
    }
    out
}

/// Parses the section kept raw by the blade reader. Errors name the blade file, the 1-based
/// line and the variable.
pub fn parse_curve_ext(path: &Path, section: &RawSection) -> Result<CurveExt, InputError> {
    let end_line = section.lines.last().map(|(n, _)| n + 1).unwrap_or(section.header_line + 1);
    Lines { path, lines: section.lines.iter().filter(|(_, l)| !l.trim().is_empty()).collect(), next: 0, end_line }.parse()
}

/// The section's non-blank lines with a read position.
struct Lines<'a> {
    path: &'a Path,
    lines: Vec<&'a (usize, String)>,
    next: usize,
    end_line: usize,
}

impl<'a> Lines<'a> {
    fn line(&mut self, var: &str) -> Result<(usize, &'a str), InputError> {
        let l = self
            .lines
            .get(self.next)
            .ok_or_else(|| InputError::invalid(self.path, Some(self.end_line), var, "expected, found end of file"))?;
        self.next += 1;
        Ok((l.0, l.1.as_str()))
    }

    fn first(&mut self, var: &str) -> Result<(usize, String), InputError> {
        let (n, l) = self.line(var)?;
        Ok((n, items(l).first().map(|i| i.text.to_string()).unwrap_or_default()))
    }

    fn real(&mut self, var: &str) -> Result<f64, InputError> {
        let (n, t) = self.first(var)?;
        parse_real(&t).ok_or_else(|| InputError::expected(self.path, Some(n), var, "real", &t))
    }

    fn logical(&mut self, var: &str) -> Result<bool, InputError> {
        let (n, t) = self.first(var)?;
        parse_logical(&t).ok_or_else(|| InputError::expected(self.path, Some(n), var, "logical", &t))
    }

    fn parse(&mut self) -> Result<CurveExt, InputError> {
        let path = self.path;
        let BldTrDmp = self.real("BldTrDmp")?;
        let TrStTunr = self.real("TrStTunr")?;
        let UseFEModes = self.logical("UseFEModes")?;
        let SweepAero = self.logical("SweepAero")?;
        let SwpMassCor = self.logical("SwpMassCor")?;
        let mut freqs = [0.0; 4];
        for (i, name) in ["FreqBF1", "FreqBF2", "FreqBE1", "FreqBT1"].iter().enumerate() {
            freqs[i] = self.real(name)?;
            if !(freqs[i] > 0.0) {
                let line = self.lines[self.next - 1].0;
                return Err(InputError::invalid(path, Some(line), name, format!("must be positive, found {}", freqs[i])));
            }
        }
        let (n, t) = self.first("NFENodes")?;
        let count = parse_int(&t).ok_or_else(|| InputError::expected(path, Some(n), "NFENodes", "integer", &t))?;
        if count < 1 {
            return Err(InputError::invalid(path, Some(n), "NFENodes", format!("must be at least 1, found {count}")));
        }
        self.line("RNodeFE column names")?;
        self.line("RNodeFE column units")?;
        let mut nodes = Vec::with_capacity(count as usize);
        let mut last_r = f64::NEG_INFINITY;
        for i in 0..count as usize {
            let var = format!("RNodeFE({})", i + 1);
            let (n, l) = self.line(&var)?;
            let vals = crate::input::grammar::parse_reals(path, n, l, &var, 25)?;
            if !(vals[0] > last_r) {
                return Err(InputError::invalid(path, Some(n), &var, format!("must increase down the table, found {}", vals[0])));
            }
            last_r = vals[0];
            let mut modes = [[0.0; 6]; 4];
            for m in 0..4 {
                modes[m].copy_from_slice(&vals[1 + 6 * m..7 + 6 * m]);
            }
            nodes.push(FeNodeRow { RNodeFE: vals[0], modes });
        }
        Ok(CurveExt {
            BldTrDmp,
            TrStTunr,
            UseFEModes,
            SweepAero,
            SwpMassCor,
            FreqBF1: freqs[0],
            FreqBF2: freqs[1],
            FreqBE1: freqs[2],
            FreqBT1: freqs[3],
            NFENodes: count as usize,
            nodes,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> CurveExt {
        CurveExt {
            BldTrDmp: 5.0,
            TrStTunr: 1.0,
            UseFEModes: true,
            SweepAero: false,
            SwpMassCor: true,
            FreqBF1: 0.88,
            FreqBF2: 2.5,
            FreqBE1: 1.3,
            FreqBT1: 7.7,
            NFENodes: 2,
            nodes: vec![
                FeNodeRow { RNodeFE: 10.0, modes: [[0.1, 0.0, -1e-3, 0.0, 0.02, 1e-4]; 4] },
                FeNodeRow { RNodeFE: 35.0, modes: [[1.0, 0.01, -2e-3, -0.001, 0.05, 2e-4]; 4] },
            ],
        }
    }

    fn raw(lines: &[String]) -> RawSection {
        RawSection {
            header_line: 40,
            header: lines[0].clone(),
            lines: lines[1..].iter().enumerate().map(|(i, l)| (41 + i, l.clone())).collect(),
        }
    }

    #[test]
    fn round_trip() {
        let ext = sample();
        let lines = write_curve_ext(&ext);
        assert!(lines[0].contains(crate::input::blade::CURVE_EXT_HEADER));
        let back = parse_curve_ext(Path::new("b.dat"), &raw(&lines)).unwrap();
        assert_eq!(back.NFENodes, 2);
        assert_eq!(back.UseFEModes, true);
        for (a, b) in back.nodes.iter().zip(&ext.nodes) {
            assert_eq!(a.RNodeFE, b.RNodeFE);
            for m in 0..4 {
                for c in 0..6 {
                    assert!((a.modes[m][c] - b.modes[m][c]).abs() <= 1e-6 * b.modes[m][c].abs().max(1e-12));
                }
            }
        }
    }

    #[test]
    fn errors_name_line_and_variable() {
        let mut lines = write_curve_ext(&sample());
        lines[3] = "  maybe   UseFEModes - flag".into();
        let e = parse_curve_ext(Path::new("b.dat"), &raw(&lines)).unwrap_err();
        assert_eq!(e.to_string(), "b.dat:43: UseFEModes (logical) expected, found \"maybe\"");
        let mut lines = write_curve_ext(&sample());
        lines.pop();
        let e = parse_curve_ext(Path::new("b.dat"), &raw(&lines)).unwrap_err();
        assert!(e.to_string().contains("RNodeFE(2) expected, found end of file"), "{e}");
        let mut lines = write_curve_ext(&sample());
        let last = lines.len() - 1;
        lines[last] = "35.0 1.0 2.0".into();
        let e = parse_curve_ext(Path::new("b.dat"), &raw(&lines)).unwrap_err();
        assert!(e.to_string().contains("RNodeFE(2) (25 values) expected, found 3"), "{e}");
    }
}
