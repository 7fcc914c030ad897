//! A FAST v7 `.lin` file read back into a [`LinModel`], in GetMats.m's order: the "Some
//! Useful Information" values, the state, input, disturbance and output descriptions, then
//! per azimuth step the heading and the matrix rows. Values are taken between the `|`
//! separators (TAB- or space-delimited files alike) rather than by column, so any OutFmt width
//! reads; errors name the file, the line and the quantity expected there.

use std::path::Path;

use nalgebra::DMatrix;

use super::{AzimuthModel, Column, LinModel, SteadyKind};
use crate::error::InputError;

struct Lines<'a> {
    path: &'a Path,
    lines: Vec<&'a str>,
    at: usize,
}

impl<'a> Lines<'a> {
    fn next(&mut self, what: &str) -> Result<&'a str, InputError> {
        let l = self.lines.get(self.at).copied().ok_or_else(|| InputError::invalid(self.path, Some(self.at + 1), what, "expected, found the end of the file"))?;
        self.at += 1;
        Ok(l.trim_end_matches('\r'))
    }
    fn err(&self, what: &str, msg: impl Into<String>) -> InputError {
        InputError::invalid(self.path, Some(self.at), what, msg)
    }
    /// The number after the 54th column of an information line.
    fn info(&mut self, what: &str) -> Result<f64, InputError> {
        let l = self.next(what)?;
        let v = l.get(53..).unwrap_or("").split_whitespace().next().unwrap_or("");
        v.parse::<f64>().map_err(|_| self.err(what, format!("(number) expected after column 54, found \"{}\"", v)))
    }
    fn skip_to(&mut self, heading: &str) -> Result<(), InputError> {
        while self.next(heading)?.trim() != heading {}
        self.next(heading)?;
        Ok(())
    }
}

fn numbers(t: &Lines<'_>, cell: &str, what: &str) -> Result<Vec<f64>, InputError> {
    cell.split_whitespace().map(|v| v.parse::<f64>().map_err(|_| t.err(what, format!("(number) expected, found \"{v}\"")))).collect()
}

/// Reads the `.lin` file at `path`.
pub fn read_lin(path: &Path) -> crate::Result<LinModel> {
    let bytes = std::fs::read(path).map_err(|e| crate::Error::io(path, e))?;
    Ok(parse_lin(path, &String::from_utf8_lossy(&bytes))?)
}

/// Reads a `.lin` file's text.
pub fn parse_lin(path: &Path, text: &str) -> Result<LinModel, InputError> {
    let mut t = Lines { path, lines: text.lines().collect(), at: 0 };
    for _ in 0..4 {
        t.next("header")?;
    }
    let title = t.next("title")?.trim().to_string();
    t.skip_to("Some Useful Information:")?;
    let kind_line = t.next("Type of steady state solution")?;
    let kind = if kind_line.contains("None") {
        SteadyKind::InitialConditions
    } else if kind_line.contains("Static") {
        SteadyKind::StaticEquilibrium
    } else if kind_line.contains("Constant") {
        SteadyKind::ConstantSpeed
    } else {
        let c = kind_line.rsplit("TrimCase = ").next().and_then(|s| s.trim_end_matches(')').trim().parse().ok()).unwrap_or(0);
        SteadyKind::Trim(c)
    };
    let rot_speed = t.info("RotSpeed")?;
    t.next("Period")?;
    let iterations = t.info("Iterations")? as usize;
    let disp_norm = t.info("Displacement 2-norm")?;
    let vel_norm = t.info("Velocity 2-norm")?;
    let naz = t.info("NAzimStep")? as usize;
    let mdl_order = t.info("MdlOrder")? as i32;
    let n = t.info("Number of active (enabled) DOFs")? as usize;
    let ni = t.info("NInputs")? as usize;
    let nd = t.info("NDisturbs")? as usize;
    let no = t.info("Number of output measurements")? as usize;
    t.skip_to("Order of States in Linearized State Matrices:")?;
    let mut states = Vec::with_capacity(n);
    for _ in 0..n {
        let l = t.next("Row/column")?;
        let d = l.split_once(" = ").map(|x| x.1).ok_or_else(|| t.err("Row/column", format!("\"Row/column N = description\" expected, found \"{l}\"")))?;
        states.push(d.trim().to_string());
    }
    let columns = |t: &mut Lines<'_>, heading: &str, count: usize| -> Result<Vec<Column>, InputError> {
        t.skip_to(heading)?;
        let mut v = Vec::new();
        for i in 0..count {
            let l = t.next("Column")?;
            let body = l.trim_start().strip_prefix("Column").unwrap_or(l).trim_start();
            let desc = body.trim_start_matches(|c: char| c.is_ascii_digit());
            // A wind disturbance has no operating value ("...: See selected wind file for op").
            if let Some(d) = desc.strip_suffix(": See selected wind file for op") {
                v.push(Column { code: i as i64 + 1, desc: d.to_string(), op: f64::NAN });
                continue;
            }
            let desc = desc.trim_end_matches(" op");
            let (d, op) = desc.rsplit_once(' ').unwrap_or((desc, "0"));
            v.push(Column { code: i as i64 + 1, desc: d.to_string(), op: op.trim().parse().unwrap_or(0.0) });
        }
        Ok(v)
    };
    let inputs = columns(&mut t, "Order of Control Inputs in Linearized State Matrices:", ni)?;
    let disturbances = columns(&mut t, "Order of Input Wind Disturbances in Linearized State Matrices:", nd)?;
    t.skip_to("Order of Output Measurements in Linearized State Matrices:")?;
    let mut outputs = Vec::new();
    for _ in 0..no {
        let l = t.next("Row")?;
        let rest = l.split_once(" = ").map(|x| x.1).unwrap_or("");
        let mut w = rest.split_whitespace();
        outputs.push((w.next().unwrap_or("").to_string(), w.next().unwrap_or("").to_string()));
    }
    t.skip_to("Linearized State Matrices:")?;
    let mut azimuths = Vec::with_capacity(naz);
    let mut azb1 = 0.0;
    for _ in 0..naz {
        let h = t.next("Azimuth")?;
        let num = |s: &str| s.split_whitespace().next().and_then(|v| v.parse::<f64>().ok());
        let az = h.split_once("Azimuth =").and_then(|x| num(x.1)).ok_or_else(|| t.err("Azimuth", format!("\"--------- Azimuth = ...\" expected, found \"{h}\"")))?;
        azb1 = h.split_once("AzimB1Up =").and_then(|x| num(x.1)).unwrap_or(0.0);
        t.next("matrix heading")?;
        t.next("matrix heading")?;
        let (nrows, nprefix, widths) = if mdl_order == 1 { (2 * n, 2, vec![2 * n, ni, nd]) } else { (n, 3, vec![n, n, n, ni, nd]) };
        let mut ops = vec![Vec::new(); nprefix];
        let mut mats: Vec<DMatrix<f64>> = widths.iter().map(|&w| DMatrix::zeros(nrows, w)).collect();
        for r in 0..nrows {
            let l = t.next("state matrix row")?;
            let cells: Vec<&str> = l.split('|').collect();
            let blocks: Vec<usize> = widths.iter().copied().enumerate().filter(|(_, w)| *w > 0).map(|(i, _)| i).collect();
            if cells.len() != nprefix + blocks.len() {
                return Err(t.err("state matrix row", format!("{} '|'-separated parts expected, found {}", nprefix + blocks.len(), cells.len())));
            }
            for (k, op) in ops.iter_mut().enumerate() {
                op.push(numbers(&t, cells[k], "operating point")?.first().copied().unwrap_or(0.0));
            }
            for (b, &mi) in blocks.iter().enumerate() {
                let v = numbers(&t, cells[nprefix + b], "matrix entries")?;
                if v.len() != widths[mi] {
                    return Err(t.err("matrix entries", format!("{} numbers expected in block {}, found {}", widths[mi], b + 1, v.len())));
                }
                for (c, x) in v.into_iter().enumerate() {
                    mats[mi][(r, c)] = x;
                }
            }
        }
        let mut yop = Vec::new();
        let (mut C, mut D, mut Dd) = (DMatrix::zeros(no, 2 * n), DMatrix::zeros(no, ni), DMatrix::zeros(no, nd));
        if no > 0 {
            for _ in 0..3 {
                t.next("output heading")?;
            }
            for r in 0..no {
                let l = t.next("output matrix row")?;
                let cells: Vec<&str> = l.split('|').collect();
                yop.push(numbers(&t, cells[0], "operating output")?.first().copied().unwrap_or(0.0));
                let rest: Vec<Vec<f64>> = cells[nprefix..].iter().map(|c| numbers(&t, c, "output matrix entries")).collect::<Result<_, _>>()?;
                let mut it = rest.into_iter();
                if mdl_order == 1 {
                    let c = it.next().unwrap_or_default();
                    for (j, x) in c.into_iter().enumerate().take(2 * n) {
                        C[(r, j)] = x;
                    }
                } else {
                    let _blank = it.next();
                    let velc = it.next().unwrap_or_default();
                    let dspc = it.next().unwrap_or_default();
                    for j in 0..n {
                        C[(r, j)] = dspc.get(j).copied().unwrap_or(0.0);
                        C[(r, j + n)] = velc.get(j).copied().unwrap_or(0.0);
                    }
                }
                if ni > 0 {
                    for (j, x) in it.next().unwrap_or_default().into_iter().enumerate().take(ni) {
                        D[(r, j)] = x;
                    }
                }
                if nd > 0 {
                    for (j, x) in it.next().unwrap_or_default().into_iter().enumerate().take(nd) {
                        Dd[(r, j)] = x;
                    }
                }
            }
        }
        t.next("blank line")?;
        t.next("blank line")?;
        let a = if mdl_order == 1 {
            let (q, qd) = (ops[1][..n].to_vec(), ops[1][n..].to_vec());
            let qd2 = ops[0][n..].to_vec();
            AzimuthModel { azimuth_deg: az, q, qd, qd2, A: mats[0].clone(), B: mats[1].clone(), Bd: mats[2].clone(), yop, C, D, Dd, M: None, Cdamp: None, K: None, F: None, Fd: None }
        } else {
            let (m, c, k, f, fd) = (mats[0].clone(), mats[1].clone(), mats[2].clone(), mats[3].clone(), mats[4].clone());
            let minv = m.clone().try_inverse().ok_or_else(|| t.err("M - Mass", "the mass matrix is singular"))?;
            let mut A = DMatrix::zeros(2 * n, 2 * n);
            A.view_mut((0, n), (n, n)).copy_from(&DMatrix::identity(n, n));
            A.view_mut((n, 0), (n, n)).copy_from(&(-(&minv * &k)));
            A.view_mut((n, n), (n, n)).copy_from(&(-(&minv * &c)));
            let mut B = DMatrix::zeros(2 * n, ni);
            B.view_mut((n, 0), (n, ni)).copy_from(&(&minv * &f));
            let mut Bd = DMatrix::zeros(2 * n, nd);
            Bd.view_mut((n, 0), (n, nd)).copy_from(&(&minv * &fd));
            AzimuthModel { azimuth_deg: az, q: ops[2].clone(), qd: ops[1].clone(), qd2: ops[0].clone(), A, B, Bd, yop, C, D, Dd, M: Some(m), Cdamp: Some(c), K: Some(k), F: Some(f), Fd: Some(fd) }
        };
        azimuths.push(a);
    }
    let nb = states.iter().filter_map(|d| d.find("blade ").and_then(|b| d[b + 6..].chars().next()?.to_digit(10))).max().unwrap_or(0) as usize;
    Ok(LinModel {
        title,
        kind,
        rot_speed,
        iterations,
        disp_norm,
        vel_norm,
        mdl_order,
        ps: Vec::new(),
        states,
        inputs,
        disturbances,
        outputs,
        azimuths,
        AzimB1Up: azb1,
        NumBl: nb,
    })
}
