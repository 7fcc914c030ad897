//! Finite-element model of a FAST blade (section 2.2.1, table 2.1): nodes at the AeroDyn
//! analysis nodes plus the root and tip, or at N equal elements; the reference axis from
//! PrecrvRef (j1) and PreswpRef (j2); the principal axes from StrcTwst.
//!
//! Properties at a node are FAST's linear interpolation of the blade table at the node's
//! span fraction (FAST_IO's InterpStp, clamped at the ends). The blade table must carry the
//! 17 columns of an ADAMS-ready file: CurveFEM needs GJStff, EAStff, FlpIner and EdgIner.
#![allow(non_snake_case)]

use crate::error::InputError;
use crate::input::blade::{BladeFile, BladeStation};

use super::elements::Section;
use super::geometry::{Model, Node};

/// Where the finite-element nodes go.
#[derive(Debug, Clone, PartialEq)]
pub enum Stations {
    /// N equal-length elements along the pitch axis.
    Equal(usize),
    /// AeroDyn's RNodes (distance of each analysis node from the rotor apex, m): nodes at the
    /// root, at each RNodes value and at the tip (table 2.1).
    AnalysisNodes(Vec<f64>),
}

/// FAST's InterpStp: linear interpolation in a table sorted by `x`, clamped at both ends.
pub fn interp(x: f64, xs: &[f64], ys: &[f64]) -> f64 {
    let n = xs.len();
    if n == 0 {
        return 0.0;
    }
    if x <= xs[0] {
        return ys[0];
    }
    if x >= xs[n - 1] {
        return ys[n - 1];
    }
    let i = xs.partition_point(|v| *v <= x).clamp(1, n - 1);
    let (x0, x1) = (xs[i - 1], xs[i]);
    if x1 == x0 {
        return ys[i];
    }
    ys[i - 1] + (ys[i] - ys[i - 1]) * (x - x0) / (x1 - x0)
}

/// The span fractions of the finite-element nodes (0 = root, 1 = tip), checked.
pub fn node_fractions(blade: &BladeFile, hub_rad: f64, tip_rad: f64, stations: &Stations) -> Result<Vec<f64>, InputError> {
    let flex = tip_rad - hub_rad;
    match stations {
        Stations::Equal(n) => Ok((0..=*n).map(|i| i as f64 / *n as f64).collect()),
        Stations::AnalysisNodes(r) => {
            let mut f = vec![0.0];
            for (i, &ri) in r.iter().enumerate() {
                let x = (ri - hub_rad) / flex;
                if !(x > 1e-9 && x < 1.0 - 1e-9) || x <= *f.last().unwrap() {
                    return Err(InputError::invalid(
                        &blade.path,
                        None,
                        &format!("RNodes({})", i + 1),
                        format!(
                            "analysis node at {ri} m must lie strictly between HubRad ({hub_rad} m) and TipRad ({tip_rad} m) and increase"
                        ),
                    ));
                }
                f.push(x);
            }
            f.push(1.0);
            Ok(f)
        }
    }
}

fn row_line(blade: &BladeFile, i: usize) -> Option<usize> {
    blade.lines.get(&format!("BlFract({})", i + 1)).or_else(|| blade.lines.get("BlFract"))
}

/// Builds the model of a blade with root at HubRad and tip at TipRad along j3 (pitched j
/// system, apex at the origin), clamped at the root.
pub fn blade_model(blade: &BladeFile, hub_rad: f64, tip_rad: f64, stations: &Stations) -> Result<Model, InputError> {
    if !(tip_rad > hub_rad) || hub_rad < 0.0 {
        return Err(InputError::invalid(&blade.path, None, "TipRad", format!("TipRad ({tip_rad}) must exceed HubRad ({hub_rad}) >= 0")));
    }
    let st: &[BladeStation] = &blade.stations;
    let mut cols = Vec::with_capacity(st.len());
    for (i, s) in st.iter().enumerate() {
        let Some(a) = &s.adams else {
            return Err(InputError::invalid(
                &blade.path,
                row_line(blade, i),
                "GJStff",
                "CurveFEM needs the 17-column blade table (GJStff, EAStff, Alpha, FlpIner, EdgIner, PrecrvRef, PreswpRef, ...); this row has only the 6 FAST columns",
            ));
        };
        let checks = [("FlpStff", s.FlpStff), ("EdgStff", s.EdgStff), ("GJStff", a.GJStff), ("EAStff", a.EAStff), ("BMassDen", s.BMassDen)];
        for (name, v) in checks {
            if !(v > 0.0) {
                return Err(InputError::invalid(&blade.path, row_line(blade, i), name, format!("must be positive for CurveFEM, found {v}")));
            }
        }
        if !(a.FlpIner + a.EdgIner > 0.0) {
            return Err(InputError::invalid(
                &blade.path,
                row_line(blade, i),
                "FlpIner",
                "FlpIner + EdgIner (the polar inertia J' of the torsion DOF, eq. 2.55) must be positive",
            ));
        }
        cols.push(a.clone());
    }
    let bf: Vec<f64> = st.iter().map(|s| s.BlFract).collect();
    let col = |f: &dyn Fn(usize) -> f64| -> Vec<f64> { (0..st.len()).map(f).collect() };
    let mass = col(&|i| st[i].BMassDen);
    let flp = col(&|i| st[i].FlpStff);
    let edg = col(&|i| st[i].EdgStff);
    let twist = col(&|i| st[i].StrcTwst);
    let gj = col(&|i| cols[i].GJStff);
    let ea = col(&|i| cols[i].EAStff);
    let polar = col(&|i| cols[i].FlpIner + cols[i].EdgIner);
    let xr = col(&|i| cols[i].PrecrvRef);
    let yr = col(&|i| cols[i].PreswpRef);
    let flex = tip_rad - hub_rad;
    let fr = node_fractions(blade, hub_rad, tip_rad, stations)?;
    let nodes = fr
        .iter()
        .map(|&f| Node {
            pos: [interp(f, &bf, &xr), interp(f, &bf, &yr), hub_rad + f * flex],
            section: Section {
                mass: interp(f, &bf, &mass),
                ei_flap: interp(f, &bf, &flp),
                ei_edge: interp(f, &bf, &edg),
                ea: interp(f, &bf, &ea),
                gj: interp(f, &bf, &gj),
                polar: interp(f, &bf, &polar),
            },
            twist: interp(f, &bf, &twist),
        })
        .collect();
    Ok(Model::chain(nodes))
}

/// True when the blade has no precurve or presweep (the polynomial fit applies).
pub fn is_straight(model: &Model) -> bool {
    model.nodes.iter().all(|n| n.pos[0].abs() < 1e-12 && n.pos[1].abs() < 1e-12)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn interp_clamps_and_interpolates() {
        let xs = [0.0, 0.5, 1.0];
        let ys = [1.0, 3.0, 4.0];
        assert_eq!(interp(-1.0, &xs, &ys), 1.0);
        assert_eq!(interp(0.25, &xs, &ys), 2.0);
        assert_eq!(interp(0.75, &xs, &ys), 3.5);
        assert_eq!(interp(2.0, &xs, &ys), 4.0);
        assert_eq!(interp(0.5, &xs, &ys), 3.0);
    }
}
