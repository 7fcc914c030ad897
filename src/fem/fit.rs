//! Polynomial mode shapes for plain FAST (the BLADE MODE SHAPES section: coefficients of
//! x²..x⁶ with tip value 1, as NREL's Modes and BModes produce them), and FAST's own natural
//! frequencies of such polynomials (FAST.f90 Coeff: Rayleigh quotients on the analysis nodes).

use nalgebra::{DMatrix, DVector};

use super::classify::{EnergyShares, Mode, ModeKind};
use super::geometry::Model;

/// Number of sample points along the span used by the fit.
pub const FIT_SAMPLES: usize = 200;

/// The displacement component `comp` (0 = j1, 1 = j2) of a straight blade's mode at span
/// fraction x, by Hermite interpolation of the nodal values and slopes (θY = du_X/dz,
/// θX = -du_Y/dz).
pub fn shape_at(model: &Model, mode: &Mode, comp: usize, x: f64) -> f64 {
    let z0 = model.nodes[0].pos[2];
    let len = model.nodes[model.tip].pos[2] - z0;
    let z = z0 + x * len;
    let k = model.elements.iter().position(|e| model.nodes[e.b].pos[2] >= z - 1e-12).unwrap_or(model.elements.len() - 1);
    let e = model.elements[k];
    let (za, zb) = (model.nodes[e.a].pos[2], model.nodes[e.b].pos[2]);
    let l = zb - za;
    let xi = ((z - za) / l).clamp(0.0, 1.0);
    let (sa, sb) = (&mode.shape[e.a], &mode.shape[e.b]);
    let (va, vb, ta, tb) = if comp == 0 { (sa[0], sb[0], sa[4], sb[4]) } else { (sa[1], sb[1], -sa[3], -sb[3]) };
    let (x2, x3) = (xi * xi, xi * xi * xi);
    va * (1.0 - 3.0 * x2 + 2.0 * x3) + ta * l * (xi - 2.0 * x2 + x3) + vb * (3.0 * x2 - 2.0 * x3) + tb * l * (x3 - x2)
}

/// Least-squares fit of c2 x² + ... + c6 x⁶ to samples (x, y) with the tip constraint
/// Σ c = 1 (Lagrange multiplier). The samples should be normalised to a tip value of 1.
pub fn fit_polynomial(xs: &[f64], ys: &[f64]) -> [f64; 5] {
    let mut a = DMatrix::zeros(6, 6);
    let mut b = DVector::zeros(6);
    for (&x, &y) in xs.iter().zip(ys) {
        let p: Vec<f64> = (2..=6).map(|k| x.powi(k)).collect();
        for i in 0..5 {
            for j in 0..5 {
                a[(i, j)] += 2.0 * p[i] * p[j];
            }
            b[i] += 2.0 * p[i] * y;
        }
    }
    for i in 0..5 {
        a[(i, 5)] = 1.0;
        a[(5, i)] = 1.0;
    }
    b[5] = 1.0;
    let c = a.lu().solve(&b).unwrap_or_else(|| DVector::from_element(6, 0.0));
    [c[0], c[1], c[2], c[3], c[4]]
}

/// Value of a FAST mode-shape polynomial (coefficients of x²..x⁶) and its derivatives with
/// respect to the span fraction (FAST's SHP without the 1/BldFlexL factors).
pub fn poly(c: &[f64; 5], x: f64, der: usize) -> f64 {
    let mut s = 0.0;
    for (i, &ci) in c.iter().enumerate() {
        let p = (i + 2) as i32;
        s += ci * match der {
            0 => x.powi(p),
            1 => p as f64 * x.powi(p - 1),
            _ => (p * (p - 1)) as f64 * x.powi(p - 2),
        };
    }
    s
}

/// Fits the j-system displacement `comp` (0 = flap/j1, 1 = edge/j2) of a straight blade's mode.
pub fn fit_mode(model: &Model, mode: &Mode, comp: usize) -> [f64; 5] {
    let tip = shape_at(model, mode, comp, 1.0);
    let xs: Vec<f64> = (1..=FIT_SAMPLES).map(|i| i as f64 / FIT_SAMPLES as f64).collect();
    let ys: Vec<f64> = xs.iter().map(|&x| shape_at(model, mode, comp, x) / tip).collect();
    fit_polynomial(&xs, &ys)
}

/// The family whose strain-energy share is the largest in the mode (flap, edge, axial or
/// torsion; ties go to the first in that order).
pub fn plurality(s: &EnergyShares) -> ModeKind {
    let list = [(s.flap, ModeKind::Flap), (s.edge, ModeKind::Edge), (s.axial, ModeKind::Axial), (s.torsion, ModeKind::Torsion)];
    list.iter().copied().fold((f64::NEG_INFINITY, ModeKind::Coupled), |a, b| if b.0 > a.0 { b } else { a }).1
}

/// The modes CurveFAST uses, F1, F2, E1, T1, picked in that order among the modes not yet
/// taken:
/// 1. the lowest mode whose largest strain-energy share is the family's (plurality), so that
///    a first torsion mode coupled with flap (torsion 0.58, flap 0.32 on a swept blade)
///    is T1 rather than a purer second torsion mode above it;
/// 2. else the lowest mode classified in the family (60% rule, [`super::classify::classify`]);
/// 3. else the mode with the largest share of that family's energy.
///
/// A mode classified in a family also has that family's plurality, so rule 2 only acts
/// through ties.
pub fn select_four(modes: &[Mode]) -> [usize; 4] {
    let mut used: Vec<usize> = Vec::new();
    let pick = |kind: ModeKind, share: &dyn Fn(&Mode) -> f64, used: &mut Vec<usize>| -> usize {
        let free = |i: &usize| !used.contains(i);
        let i = (0..modes.len())
            .filter(free)
            .find(|&i| plurality(&modes[i].energy) == kind)
            .or_else(|| (0..modes.len()).filter(free).find(|&i| modes[i].kind == kind))
            .unwrap_or_else(|| {
                (0..modes.len())
                    .filter(free)
                    .max_by(|&a, &b| share(&modes[a]).total_cmp(&share(&modes[b])))
                    .unwrap_or(0)
            });
        used.push(i);
        i
    };
    let f1 = pick(ModeKind::Flap, &|m| m.energy.flap, &mut used);
    let f2 = pick(ModeKind::Flap, &|m| m.energy.flap, &mut used);
    let e1 = pick(ModeKind::Edge, &|m| m.energy.edge, &mut used);
    let t1 = pick(ModeKind::Torsion, &|m| m.energy.torsion, &mut used);
    let mut fl = [f1, f2];
    fl.sort();
    [fl[0], fl[1], e1, t1]
}

/// Blade properties at FAST's analysis nodes for [`fast_coeff_frequencies`].
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisNodes {
    /// Node distance from the blade root (FAST's RNodes = AeroDyn RNodes - HubRad), m.
    pub r: Vec<f64>,
    /// Element lengths DRNodes, m.
    pub dr: Vec<f64>,
    /// MassB, StiffBF, StiffBE at the nodes (interpolated, adjustment factors applied).
    pub mass: Vec<f64>,
    pub stiff_flap: Vec<f64>,
    pub stiff_edge: Vec<f64>,
}

/// FAST's natural frequencies of the polynomial shapes (FAST.f90 Coeff, FreqBF(:,:,3) and
/// FreqBE(:,:,3): generalized stiffness with centrifugal stiffening over generalized mass,
/// midpoint sums over the analysis nodes, no tip mass): `[flap1, flap2, edge1]` in Hz.
pub fn fast_coeff_frequencies(
    nodes: &AnalysisNodes,
    hub_rad: f64,
    flex_len: f64,
    rpm: f64,
    tuners: [f64; 2],
    shapes: [&[f64; 5]; 3],
) -> [f64; 3] {
    let n = nodes.r.len();
    let w = rpm * std::f64::consts::PI / 30.0;
    // FMomAbvNd: first mass moment about the rotor axis of everything outboard of node J's
    // midpoint.
    let mut fmom = vec![0.0; n];
    let mut prev_mass = 0.0;
    for j in (0..n).rev() {
        let em = nodes.mass[j] * nodes.dr[j];
        fmom[j] = 0.5 * em * (hub_rad + nodes.r[j] + 0.5 * nodes.dr[j]);
        if j + 1 < n {
            fmom[j] += fmom[j + 1] + 0.5 * prev_mass * (hub_rad + nodes.r[j + 1] - 0.5 * nodes.dr[j + 1]);
        }
        prev_mass = em;
    }
    let mut out = [0.0; 3];
    for (m, c) in shapes.iter().enumerate() {
        let (mut mg, mut kg, mut kc) = (0.0, 0.0, 0.0);
        for j in 0..n {
            let x = nodes.r[j] / flex_len;
            let stiff = if m < 2 { nodes.stiff_flap[j] } else { nodes.stiff_edge[j] };
            mg += nodes.mass[j] * nodes.dr[j] * poly(c, x, 0).powi(2);
            kg += stiff * nodes.dr[j] * (poly(c, x, 2) / (flex_len * flex_len)).powi(2);
            kc += fmom[j] * nodes.dr[j] * w * w * (poly(c, x, 1) / flex_len).powi(2);
        }
        if m < 2 {
            kg *= tuners[m];
        }
        out[m] = ((kg + kc) / mg).sqrt() / (2.0 * std::f64::consts::PI);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mode(hz: f64, flap: f64, edge: f64, torsion: f64) -> Mode {
        let energy = EnergyShares { flap, edge, axial: 1.0 - flap - edge - torsion, torsion };
        let kind = super::super::classify::classify(&energy);
        Mode { frequency_hz: hz, eigenvalue: (2.0 * std::f64::consts::PI * hz).powi(2), kind, energy, shape: vec![] }
    }

    #[test]
    fn selection_takes_the_lowest_plurality_mode() {
        // The swept Curve1500 at 0 rpm: mode 4 is coupled (torsion 0.577) but torsion-led,
        // mode 7 is a second torsion mode classified "torsion".
        let list = [
            mode(1.03, 0.874, 0.002, 0.124),
            mode(1.66, 0.018, 0.979, 0.003),
            mode(2.92, 0.741, 0.020, 0.238),
            mode(5.43, 0.318, 0.104, 0.577),
            mode(5.62, 0.050, 0.874, 0.077),
            mode(6.70, 0.716, 0.018, 0.266),
            mode(8.86, 0.268, 0.003, 0.730),
        ];
        assert_eq!(list[3].kind, ModeKind::Coupled);
        assert_eq!(plurality(&list[3].energy), ModeKind::Torsion);
        assert_eq!(select_four(&list), [0, 2, 1, 3]);
        // A flap-led coupled mode below the second classified flap mode is F2; an edge-led one
        // below the first classified edge mode is E1.
        let list = [mode(1.0, 0.9, 0.05, 0.05), mode(2.0, 0.5, 0.1, 0.4), mode(2.5, 0.2, 0.45, 0.35), mode(3.0, 0.05, 0.9, 0.05), mode(4.0, 0.9, 0.05, 0.05), mode(5.0, 0.1, 0.1, 0.8)];
        assert_eq!(select_four(&list), [0, 1, 2, 5]);
        // No torsion-led mode: the largest torsion share among the modes left.
        let list = [mode(1.0, 0.9, 0.05, 0.05), mode(2.0, 0.1, 0.8, 0.1), mode(3.0, 0.8, 0.1, 0.1), mode(4.0, 0.5, 0.1, 0.4), mode(5.0, 0.7, 0.1, 0.2)];
        assert_eq!(select_four(&list), [0, 2, 1, 3]);
    }

    #[test]
    fn fit_recovers_a_polynomial() {
        let c = [0.3, 1.2, -0.9, 0.5, -0.1];
        let xs: Vec<f64> = (1..=50).map(|i| i as f64 / 50.0).collect();
        let ys: Vec<f64> = xs.iter().map(|&x| poly(&c, x, 0)).collect();
        let f = fit_polynomial(&xs, &ys);
        for k in 0..5 {
            assert!((f[k] - c[k]).abs() < 1e-7, "{f:?}");
        }
        assert!((f.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }
}
