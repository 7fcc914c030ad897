//! Linearization (AnalMode = 2): FAST v7's FAST_Lin.f90 and the eigenanalysis FAST users ran
//! afterwards in MATLAB (GetMats.m, mbc3.m, Eigenanalysis.m).
//!
//! | FAST v7 / toolbox routine | here |
//! |---|---|
//! | FAST_Prog (AnalMode 2), Input's linearization adjustments | [`linearize_deck`], [`adjust_deck`] |
//! | CalcSteady | [`steady::calc_steady`], [`steady::initial_conditions`] |
//! | Linearize (perturbations, central differences, 2nd-order matrices) | [`linearize::linearize`] |
//! | Linearize's `.lin` output | [`write::write_lin`] |
//! | GetMats.m (the `.lin` reader) | [`read::read_lin`] |
//! | mbc3.m, Eigenanalysis.m | [`mbc::mbc3`], [`mbc::eigenanalysis`] |
//!
//! The equations of motion are reached only through [`eom`]. Where a CurveFAST blade has its
//! torsion DOF it is one more state, perturbed and transformed like the other blade DOFs.

#![allow(non_snake_case)]

pub mod eom;
pub mod campbell;
pub mod linearize;
pub mod mbc;
pub mod read;
pub mod score;
pub mod setup;
pub mod steady;
pub mod track;
pub mod write;

use std::path::{Path, PathBuf};

use nalgebra::DMatrix;

use crate::input::deck::Deck;
use crate::input::linear::LinearFile;
use crate::structure::params::*;

/// What kind of steady solution the operating point is (FAST's "Type of steady state
/// solution found").
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SteadyKind {
    /// CalcStdy = False.
    InitialConditions,
    /// RotSpeed = 0.
    StaticEquilibrium,
    /// GenDOF = False.
    ConstantSpeed,
    /// TrimCase 1, 2, 3.
    Trim(i32),
}

/// The operating point: the state at each of the NAzimStep azimuths, and how it was found.
#[derive(Debug, Clone)]
pub struct OperatingPoint {
    pub kind: SteadyKind,
    pub q: Vec<[f64; MAXDOF]>,
    pub qd: Vec<[f64; MAXDOF]>,
    pub qd2: Vec<[f64; MAXDOF]>,
    /// Iterations of CalcSteady (0 without it).
    pub iterations: usize,
    /// Displacement and velocity 2-norms of the last iteration.
    pub disp_norm: f64,
    pub vel_norm: f64,
    /// The time reached (FAST's ZTime; 0 without CalcSteady).
    pub time: f64,
}

/// One control input or wind disturbance column: its code in the linearization file, the
/// description FAST writes and its operating value.
#[derive(Debug, Clone, PartialEq)]
pub struct Column {
    pub code: i64,
    pub desc: String,
    pub op: f64,
}

/// The matrices at one azimuth.
#[derive(Debug, Clone)]
pub struct AzimuthModel {
    /// Rotor azimuth in the output convention (deg), as the `.lin` heading states it.
    pub azimuth_deg: f64,
    /// Operating point: displacements, velocities, accelerations of the active DOFs.
    pub q: Vec<f64>,
    pub qd: Vec<f64>,
    pub qd2: Vec<f64>,
    /// First-order state matrix (2N x 2N) and input matrices.
    pub A: DMatrix<f64>,
    pub B: DMatrix<f64>,
    pub Bd: DMatrix<f64>,
    /// Outputs at the operating point and their matrices.
    pub yop: Vec<f64>,
    pub C: DMatrix<f64>,
    pub D: DMatrix<f64>,
    pub Dd: DMatrix<f64>,
    /// Second-order matrices (MdlOrder 2): mass, damping, stiffness, inputs.
    pub M: Option<DMatrix<f64>>,
    pub Cdamp: Option<DMatrix<f64>>,
    pub K: Option<DMatrix<f64>>,
    pub F: Option<DMatrix<f64>>,
    pub Fd: Option<DMatrix<f64>>,
}

/// A periodic linearized model, as FAST's `.lin` file holds it.
#[derive(Debug, Clone)]
pub struct LinModel {
    pub title: String,
    pub kind: SteadyKind,
    /// The rotor speed the model is about (rad/s).
    pub rot_speed: f64,
    pub iterations: usize,
    pub disp_norm: f64,
    pub vel_norm: f64,
    pub mdl_order: i32,
    /// Descriptions of the active DOFs in FAST's order (`DOF_Desc(PS(I))`).
    pub states: Vec<String>,
    /// The active DOFs (indices into the state vector) in the same order.
    pub ps: Vec<usize>,
    pub inputs: Vec<Column>,
    pub disturbances: Vec<Column>,
    /// Output channel names and units.
    pub outputs: Vec<(String, String)>,
    pub azimuths: Vec<AzimuthModel>,
    pub AzimB1Up: f64,
    pub NumBl: usize,
}

impl LinModel {
    pub fn n_dof(&self) -> usize {
        self.states.len()
    }
}

/// What `curvefast DECK.fst` produced for an AnalMode 2 deck.
#[derive(Debug, Clone)]
pub struct LinOutcome {
    pub lin_file: PathBuf,
    pub model: LinModel,
    /// The eigenanalysis summary file (3-bladed rotors).
    pub eig_file: Option<PathBuf>,
}

/// FAST's order of the active DOFs (SetEnabledDOFIndexArrays' `PS`): platform, tower, yaw,
/// tail furl, rotor furl, generator, drivetrain, teeter, then every blade's 1st flap, every
/// blade's edge, every blade's 2nd flap, and (CurveFAST) every blade's torsion.
pub fn fast_dof_order(di: &DofIndex, num_bl: usize, flags: &[bool; MAXDOF]) -> Vec<usize> {
    let mut order = vec![DOF_Sg, DOF_Sw, DOF_Hv, DOF_R, DOF_P, DOF_Y, DOF_TFA1, DOF_TSS1, DOF_TFA2, DOF_TSS2, DOF_Yaw, DOF_TFrl, DOF_RFrl, DOF_GeAz, DOF_DrTr];
    if num_bl == 2 {
        order.push(di.DOF_Teet);
    }
    order.extend((0..num_bl).map(|k| di.DOF_BF[k][0]));
    order.extend((0..num_bl).map(|k| di.DOF_BE[k]));
    order.extend((0..num_bl).map(|k| di.DOF_BF[k][1]));
    order.extend((0..num_bl).map(|k| di.DOF_BT[k]));
    order.into_iter().filter(|&i| flags[i]).collect()
}

/// Input()'s changes to a deck that is linearized: AeroDyn's AToler tightened to 1E-6; with a
/// parked rotor (RotSpeed = 0) NAzimStep becomes 1 and GenDOF False; with a spinning rotor DT
/// shrinks so that a whole number of steps makes one rotor period. Then the deck is prepared
/// as a time-marching run would be (AnalMode set to 1 on this copy only), since CalcSteady
/// marches with FAST's Solver.
pub fn adjust_deck(deck: &mut Deck) -> crate::Result<LinearFile> {
    let lin = deck.linear.clone().ok_or_else(|| {
        crate::Error::Input(deck.primary.error("LinFile", "names no linearization file, and AnalMode = 2 needs one".to_string()))
    })?;
    let mut lin = lin;
    let p = &mut deck.primary;
    if let Some(ad) = deck.aerodyn.as_mut() {
        if ad.AToler > 1.0e-6 {
            ad.AToler = 1.0e-6;
        }
    }
    if p.RotSpeed == 0.0 {
        if lin.NAzimStep != 1 {
            log::warn!("NOTE: NAzimStep changed from {} to 1 since RotSpeed = 0 and the steady solution will not be periodic.", lin.NAzimStep);
        }
        lin.NAzimStep = 1;
        if p.GenDOF {
            log::warn!("NOTE: GenDOF changed from True to False since RotSpeed = 0 meaning the generator is locked in place.");
            if lin.TrimCase.is_some() {
                return Err(lin
                    .error("TrimCase", "a trim case needs the generator DOF, which a parked rotor (RotSpeed = 0) cannot have; set RotSpeed > 0 or CalcStdy to False")
                    .into());
            }
        }
        p.GenDOF = false;
    } else {
        let period = std::f64::consts::TAU / p.RotSpeed;
        let nstep = (period / p.DT).ceil();
        p.DT = period / nstep;
    }
    p.AnalMode = 1;
    Ok(lin)
}

/// `curvefast DECK.fst` for AnalMode = 2: reads the deck, finds the operating point
/// (CalcSteady or the initial conditions), linearizes about it, writes `ROOT.lin` beside the
/// deck (or in `out_dir`) and, for a 3-bladed rotor, the eigenanalysis summary `ROOT.eig.txt`.
pub fn linearize_deck(deck_path: &Path, out_dir: Option<&Path>) -> crate::Result<LinOutcome> {
    let deck = Deck::load(deck_path)?;
    deck.write_echo()?;
    let (model, eom) = linearize_loaded(deck, deck_path)?;

    let stem = deck_path.file_stem().map(|s| s.to_os_string()).unwrap_or_else(|| "fast".into());
    let dir = out_dir.map(Path::to_path_buf).unwrap_or_else(|| deck_path.parent().map(Path::to_path_buf).unwrap_or_default());
    let root = dir.join(stem);
    let fst = &eom.run().deck.primary;
    let fmt = eom.run().out_format.clone();
    let lin_file = root.with_extension("lin");
    write::write_lin(&lin_file, &model, &fmt, fst.TabDelim)?;
    let eig_file = if model.NumBl == 3 {
        let e = mbc::eigenanalysis(&model)?;
        let path = PathBuf::from(format!("{}.eig.txt", root.display()));
        std::fs::write(&path, e.summary()).map_err(|err| crate::Error::io(&path, err))?;
        Some(path)
    } else {
        log::info!("{}: no MBC3 eigenanalysis for a {}-bladed rotor (MBC3 needs 3 blades)", lin_file.display(), model.NumBl);
        None
    };
    Ok(LinOutcome { lin_file, model, eig_file })
}

/// A loaded deck linearized in memory (Input()'s adjustments, the operating point, the
/// matrices); `deck_path` names it in messages. Nothing is written.
pub fn linearize_loaded(mut deck: Deck, deck_path: &Path) -> crate::Result<(LinModel, eom::Eom)> {
    let lin = adjust_deck(&mut deck)?;
    let run = crate::sim::prepare::prepare_deck(deck, &Default::default(), None)?;
    let mut eom = eom::Eom::new(run)?;
    if eom.dofs().DOF_Flag.iter().all(|f| !f) {
        return Err(crate::Error::Unsupported(format!(
            "{}: FAST can't linearize a model with no DOFs; enable at least one DOF",
            deck_path.display()
        )));
    }
    let op = if lin.CalcStdy {
        steady::calc_steady(&mut eom, &lin)?
    } else {
        // FAST_Prog's DrvTrTrq at the fixed rotor speed: the generator torque of the operating point.
        let rot_speed = eom.run().deck.primary.RotSpeed;
        eom.drvtr_trq(0.0, rot_speed)?;
        steady::initial_conditions(&eom, lin.NAzimStep)
    };
    let model = linearize::linearize(&mut eom, &lin, &op)?;
    Ok((model, eom))
}

/// Whether the deck at `path` asks for a linearization (AnalMode = 2): its primary file is read
/// alone; a deck that cannot be read is left to the time-marching run to report.
pub fn is_linearization_deck(path: &Path) -> bool {
    crate::input::fst::PrimaryFile::read(path).map(|p| p.AnalMode == 2).unwrap_or(false)
}

/// `curvefast eig FILE.lin`: the `.lin` file read back and its MBC3 eigenanalysis. A rotor
/// that is not 3-bladed is refused at the line of its first blade-2 state.
pub fn eigen_of_file(path: &Path) -> crate::Result<mbc::Eigen> {
    // FAST's units may hold Latin-1 bytes (the `·` of N·m): read leniently.
    let bytes = std::fs::read(path).map_err(|e| crate::Error::io(path, e))?;
    let text = String::from_utf8_lossy(&bytes);
    let m = read::parse_lin(path, &text)?;
    if m.NumBl != 3 {
        let line = text.lines().position(|l| l.contains("Row/column") && l.contains("blade ")).map(|i| i + 1);
        return Err(crate::Error::Input(crate::error::InputError::invalid(
            path,
            line,
            "Row/column",
            format!("MBC3 needs the states of 3 blades; this model has {} (a 2-bladed rotor needs a different transformation)", m.NumBl),
        )));
    }
    mbc::eigenanalysis(&m)
}
