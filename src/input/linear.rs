//! FAST v7 linearization control file, read as FAST's `GetLin` reads it (AnalMode = 2).
//!
//! Which lines are values depends on the primary file (TrimCase is read only when CalcStdy and
//! GenDOF; the control-input limits depend on NumBl; collective pitch needs equal BlPitch), so
//! the reader takes a [`LinContext`], built from the primary file with `LinContext::from`.
//! The conditions `Input()` puts on the rest of the deck for linearization (no yaw or pitch
//! control, no time-varying controls, ...) are checked in [`crate::input::deck`].
#![allow(non_snake_case)]

use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::input::fst::PrimaryFile;
use crate::input::grammar::{LineMap, SourceFile, Tracked};

/// What `GetLin` needs to know of the primary file.
#[derive(Debug, Clone, PartialEq)]
pub struct LinContext {
    pub NumBl: usize,
    pub GenDOF: bool,
    /// The drivetrain DOF (with GenDOF, what makes generator torque a meaningful input).
    pub DrTrDOF: bool,
    pub CompAero: bool,
    /// Initial blade pitch angles (any unit: only compared for equality).
    pub BlPitch: Vec<f64>,
}

impl From<&PrimaryFile> for LinContext {
    fn from(p: &PrimaryFile) -> Self {
        LinContext { NumBl: p.NumBl, GenDOF: p.GenDOF, DrTrDOF: p.DrTrDOF, CompAero: p.CompAero, BlPitch: p.BlPitch.clone() }
    }
}

/// The FAST v7 linearization control file.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearFile {
    pub path: PathBuf,
    /// 1-based lines of the variables.
    pub lines: LineMap,
    /// Echo record in FAST's layout.
    pub echo: Vec<String>,
    /// Title (line 3).
    pub title: String,
    /// Calculate a periodic steady state first; false linearizes about the initial conditions (flag).
    pub CalcStdy: bool,
    /// Trim case {1: find nacelle yaw, 2: find generator torque, 3: find collective pitch}
    /// (switch); read only when CalcStdy and GenDOF.
    pub TrimCase: Option<i32>,
    /// Convergence tolerance of the 2-norm of displacements (rad); read only when CalcStdy.
    pub DispTol: Option<f64>,
    /// Convergence tolerance of the 2-norm of velocities (rad/s); read only when CalcStdy.
    pub VelTol: Option<f64>,
    /// Number of equally spaced azimuth steps of the periodic linearized model (-).
    pub NAzimStep: usize,
    /// Order of the output model {1: first order A, B, ...; 2: second order M, C, K, ...} (switch).
    pub MdlOrder: i32,
    /// Number of control inputs (-).
    pub NInputs: usize,
    /// Control inputs {1: yaw angle, 2: yaw rate, 3: generator torque, 4: collective pitch,
    /// 5-7: individual pitch of blades 1-3} (-).
    pub CntrlInpt: Vec<i64>,
    /// Number of wind disturbances (-).
    pub NDisturbs: usize,
    /// Wind disturbances {1: hub-height speed, 2: direction, 3: vertical speed, 4: horizontal
    /// shear, 5: vertical power-law shear, 6: linear vertical shear, 7: gust} (-).
    pub Disturbnc: Vec<i64>,
}

impl LinearFile {
    /// Reads and checks a linearization file (`GetLin`) for the deck described by `ctx`.
    pub fn read(path: &Path, ctx: &LinContext) -> Result<Self, InputError> {
        Self::parse(&SourceFile::read(path)?, ctx)
    }

    /// Reads a linearization file in memory.
    pub fn parse(src: &SourceFile, ctx: &LinContext) -> Result<Self, InputError> {
        if src.lines.is_empty() {
            return Err(InputError::invalid(&src.path, None, "CalcStdy", "expected, found an empty file"));
        }
        let mut t = Tracked::new(src);
        t.cur.skip(2, "linearization-file header")?;
        let title = t.cur.line("linearization-file header")?.1.trim().to_string();
        t.com("Periodic steady state solution")?;
        let CalcStdy = t.logical("CalcStdy")?;
        let equal_pitch = ctx.BlPitch.windows(2).all(|w| w[0] == w[1]);
        let (mut TrimCase, mut DispTol, mut VelTol) = (None, None, None);
        if CalcStdy {
            if ctx.GenDOF {
                let v = t.int32("TrimCase")?;
                t.check((1..=3).contains(&v), "TrimCase", "must be 1, 2, or 3", v)?;
                if v == 3 && !equal_pitch {
                    return Err(t.invalid(
                        "TrimCase",
                        "all blade pitch angles (BlPitch) must be identical when trimming with collective blade pitch",
                    ));
                }
                TrimCase = Some(v);
            } else {
                t.skip_var("TrimCase")?;
            }
            let d = t.real("DispTol")?;
            t.check(d > 0.0, "DispTol", "must be greater than 0", d)?;
            let v = t.real("VelTol")?;
            t.check(v > 0.0, "VelTol", "must be greater than 0", v)?;
            DispTol = Some(d);
            VelTol = Some(v);
        } else {
            for n in ["TrimCase", "DispTol", "VelTol"] {
                t.skip_var(n)?;
            }
        }

        t.com("Model linearization")?;
        let na = t.int("NAzimStep")?;
        t.check(na > 0, "NAzimStep", "must be greater than 0", na)?;
        let MdlOrder = t.int32("MdlOrder")?;
        t.check((1..=2).contains(&MdlOrder), "MdlOrder", "must be 1 or 2", MdlOrder)?;

        t.com("Inputs and disturbances")?;
        let max_in: i64 = if ctx.NumBl == 3 { 7 } else { 6 };
        let ni = t.int("NInputs")?;
        t.check((0..=max_in).contains(&ni),
            "NInputs",
            &format!("must be between 0 and {max_in} (inclusive) for a {}-blader", ctx.NumBl),
            ni,
        )?;
        let CntrlInpt = t.int_row("CntrlInpt", ni as usize)?;
        for (i, &c) in CntrlInpt.iter().enumerate() {
            t.check((1..=max_in).contains(&c),
                "CntrlInpt",
                &format!("values must be between 1 and {max_in} (inclusive) for a {}-blader", ctx.NumBl),
                c,
            )?;
            if c == 4 && !equal_pitch {
                return Err(t.invalid(
                    "CntrlInpt",
                    "all blade pitch angles (BlPitch) must be identical when collective blade pitch is a control input",
                ));
            }
            if c == 3 && !ctx.GenDOF && !ctx.DrTrDOF {
                return Err(t.invalid(
                    "CntrlInpt",
                    "generator torque (3) is no control input when neither GenDOF nor DrTrDOF is enabled (no state would feel it); enable one of them or remove 3",
                ));
            }
            if CntrlInpt[..i].contains(&c) {
                return Err(t.invalid(
                    "CntrlInpt",
                    format!("value {c} is listed twice; change the value of CntrlInpt({})", i + 1),
                ));
            }
        }
        let nd = t.int("NDisturbs")?;
        t.check((0..=7).contains(&nd), "NDisturbs", "must be between 0 and 7 (inclusive)", nd)?;
        if nd > 0 && !ctx.CompAero {
            return Err(t.invalid(
                "NDisturbs",
                "there can be no wind disturbances if CompAero is False; set NDisturbs to 0 or CompAero to True",
            ));
        }
        let Disturbnc = t.int_row("Disturbnc", nd as usize)?;
        for (i, &d) in Disturbnc.iter().enumerate() {
            t.check((1..=7).contains(&d), "Disturbnc", "values must be between 1 and 7 (inclusive)", d)?;
            if Disturbnc[..i].contains(&d) {
                return Err(t.invalid(
                    "Disturbnc",
                    format!("value {d} is listed twice; change the value of Disturbnc({})", i + 1),
                ));
            }
        }

        Ok(LinearFile {
            path: src.path.clone(),
            lines: t.lines,
            echo: t.echo,
            title,
            CalcStdy,
            TrimCase,
            DispTol,
            VelTol,
            NAzimStep: na as usize,
            MdlOrder,
            NInputs: ni as usize,
            CntrlInpt,
            NDisturbs: nd as usize,
            Disturbnc,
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

    fn ctx(gen: bool) -> LinContext {
        LinContext { NumBl: 2, GenDOF: gen, DrTrDOF: true, CompAero: true, BlPitch: vec![0.0, 0.0] }
    }

    #[test]
    fn reads_awt_linear() {
        let l = LinearFile::read(&deckfile("AWT_Linear.dat"), &ctx(true)).unwrap();
        assert!(l.CalcStdy);
        assert_eq!(l.TrimCase, Some(1));
        assert_eq!(l.DispTol, Some(0.0001));
        assert_eq!(l.NAzimStep, 12);
        assert_eq!(l.CntrlInpt, vec![3, 5, 6]);
        assert_eq!(l.Disturbnc, vec![1, 2]);
        let l = LinearFile::read(&deckfile("AWT_Linear.dat"), &ctx(false)).unwrap();
        assert_eq!(l.TrimCase, None);
    }

    #[test]
    fn reads_baseline_linear_without_steady_state() {
        let c = LinContext { NumBl: 3, GenDOF: true, DrTrDOF: true, CompAero: true, BlPitch: vec![0.0; 3] };
        let l = LinearFile::read(&deckfile("Baseline_Linear.dat"), &c).unwrap();
        assert!(!l.CalcStdy);
        assert_eq!((l.TrimCase, l.DispTol), (None, None));
        assert!(l.CntrlInpt.is_empty() && l.Disturbnc.is_empty());
        assert_eq!(l.lines.get("NDisturbs"), Some(15));
    }

    #[test]
    fn duplicate_control_input() {
        let text = std::fs::read_to_string(deckfile("AWT_Linear.dat")).unwrap().replacen(" 3,5,6 ", " 3,5,5 ", 1);
        let e = LinearFile::parse(&SourceFile::from_str(Path::new("l.dat"), &text), &ctx(true)).unwrap_err();
        assert!(e.to_string().starts_with("l.dat:14: CntrlInpt value 5 is listed twice"), "{e}");
    }
}
