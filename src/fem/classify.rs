//! Mode classification by where the elastic strain energy lies (flap = u-bending about the
//! principal y axis, edge = v-bending, axial, torsion), and the normalisation CurveFAST
//! expects: flap, edge, axial and coupled modes have their dominant tip translation equal to
//! +1 m; torsion modes have a tip twist (rotation about the tip element's axis) of +1 rad.

use nalgebra::DVector;

use super::assembly::{assemble, block_transform, System};
use super::elements::{elastic_parts, Vec12, Vec3};
use super::geometry::{Frame, Model};
use super::solve::{eigen, Eigen, Formulation};
use crate::error::Result;

/// The share of elastic strain energy at or above which a mode takes that family's name.
pub const DOMINANT_SHARE: f64 = 0.6;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ModeKind {
    Flap,
    Edge,
    Torsion,
    Axial,
    Coupled,
}

impl ModeKind {
    pub fn as_str(&self) -> &'static str {
        match self {
            ModeKind::Flap => "flap",
            ModeKind::Edge => "edge",
            ModeKind::Torsion => "torsion",
            ModeKind::Axial => "axial",
            ModeKind::Coupled => "coupled",
        }
    }
}

/// Fractions of the elastic strain energy of a mode (they sum to 1).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct EnergyShares {
    pub flap: f64,
    pub edge: f64,
    pub axial: f64,
    pub torsion: f64,
}

/// A classified, normalised mode.
#[derive(Debug, Clone)]
pub struct Mode {
    pub frequency_hz: f64,
    /// ω² (rad²/s²).
    pub eigenvalue: f64,
    pub kind: ModeKind,
    pub energy: EnergyShares,
    /// Per node: translations X, Y, Z then rotations about X, Y, Z (pitched j system).
    pub shape: Vec<[f64; 6]>,
}

fn element_dofs(q: &DVector<f64>, a: usize, b: usize) -> Vec12 {
    Vec12::from_fn(|i, _| if i < 6 { q[6 * a + i] } else { q[6 * b + i - 6] })
}

/// Elastic strain energy shares of the displacement `q` (all DOFs, j system).
pub fn energy_shares(model: &Model, sys: &System, q: &DVector<f64>) -> EnergyShares {
    let mut e = [0.0; 4];
    for (k, el) in model.elements.iter().enumerate() {
        let f = &sys.frames[k];
        let ql = block_transform(&f.r) * element_dofs(q, el.a, el.b);
        let parts = elastic_parts(f.length, &model.nodes[el.a].section, &model.nodes[el.b].section);
        for (i, p) in parts.iter().enumerate() {
            e[i] += 0.5 * (ql.transpose() * p * ql)[0];
        }
    }
    let total: f64 = e.iter().sum();
    if total <= 0.0 {
        return EnergyShares::default();
    }
    EnergyShares { flap: e[0] / total, edge: e[1] / total, axial: e[2] / total, torsion: e[3] / total }
}

/// The family holding at least [`DOMINANT_SHARE`] of the strain energy, else coupled.
pub fn classify(s: &EnergyShares) -> ModeKind {
    let list = [(s.flap, ModeKind::Flap), (s.edge, ModeKind::Edge), (s.axial, ModeKind::Axial), (s.torsion, ModeKind::Torsion)];
    let (share, kind) = list.iter().copied().fold((0.0, ModeKind::Coupled), |a, b| if b.0 > a.0 { b } else { a });
    if share >= DOMINANT_SHARE {
        kind
    } else {
        ModeKind::Coupled
    }
}

/// Scales `q` as CurveFAST expects (module docs). Falls back to the largest translation
/// anywhere when the tip is clamped or does not move.
pub fn normalise(model: &Model, sys: &System, q: &DVector<f64>, kind: ModeKind) -> DVector<f64> {
    normalise_in(model, &sys.frames, q, kind)
}

/// [`normalise`] with the element frames of the model.
fn normalise_in(model: &Model, frames: &[Frame], q: &DVector<f64>, kind: ModeKind) -> DVector<f64> {
    let t = model.tip;
    let max_all = q.abs().max();
    if max_all == 0.0 {
        return q.clone();
    }
    let tip_free = !model.clamped.contains(&t) && t < model.nodes.len();
    let reference = if kind == ModeKind::Torsion && tip_free {
        // Twist about the axis of the element ending at the tip.
        let axis = model
            .elements
            .iter()
            .position(|e| e.b == t)
            .map(|k| frames[k].axis())
            .unwrap_or(Vec3::new(0.0, 0.0, 1.0));
        let rot = Vec3::new(q[6 * t + 3], q[6 * t + 4], q[6 * t + 5]);
        Some(rot.dot(&axis))
    } else if tip_free {
        let (mut best, mut v) = (0.0f64, 0.0);
        for d in 0..3 {
            let x = q[6 * t + d];
            if x.abs() > best {
                best = x.abs();
                v = x;
            }
        }
        Some(v)
    } else {
        None
    };
    let scale = match reference {
        Some(r) if r.abs() > 1e-9 * max_all => r,
        _ => {
            // Largest translation of any node.
            let (mut best, mut v) = (0.0f64, 1.0);
            for i in 0..model.nodes.len() {
                for d in 0..3 {
                    let x = q[6 * i + d];
                    if x.abs() > best {
                        best = x.abs();
                        v = x;
                    }
                }
            }
            if best > 0.0 { v } else { max_all }
        }
    };
    q / scale
}

/// `mode` scaled as CurveFAST expects of the role `kind` it plays (module docs), whatever its
/// classification: a coupled mode chosen as T1 gets a tip twist of +1 rad. `frames` are the
/// model's element frames ([`super::assembly::frames`]).
pub fn normalised_as(model: &Model, frames: &[Frame], mode: &Mode, kind: ModeKind) -> Mode {
    let q = DVector::from_iterator(6 * mode.shape.len(), mode.shape.iter().flat_map(|v| v.iter().copied()));
    let q = normalise_in(model, frames, &q, kind);
    let shape = (0..mode.shape.len()).map(|i| std::array::from_fn(|c| q[6 * i + c])).collect();
    Mode { shape, ..mode.clone() }
}

/// Classifies and normalises raw eigen-solutions.
pub fn finish(model: &Model, sys: &System, raw: Vec<Eigen>) -> Vec<Mode> {
    raw.into_iter()
        .map(|e| {
            let energy = energy_shares(model, sys, &e.shape);
            let kind = classify(&energy);
            let q = normalise(model, sys, &e.shape, kind);
            let shape = (0..model.nodes.len())
                .map(|i| [q[6 * i], q[6 * i + 1], q[6 * i + 2], q[6 * i + 3], q[6 * i + 4], q[6 * i + 5]])
                .collect();
            Mode { frequency_hz: e.frequency_hz(), eigenvalue: e.eigenvalue, kind, energy, shape }
        })
        .collect()
}

/// Assembles, solves and classifies: the `n_modes` lowest modes at rotation vector `w`
/// (rad/s, j components), sorted by frequency.
pub fn modes(model: &Model, w: &[f64; 3], formulation: Formulation, n_modes: usize) -> Result<Vec<Mode>> {
    let sys = assemble(model, w)?;
    let raw = eigen(model, &sys, formulation, n_modes)?;
    Ok(finish(model, &sys, raw))
}
