//! CurveFAST's blade description (Larwood 2009, chapter 3 and appendix C): the blade-file
//! extension (`fem::ext`) turned into what the structure needs for each blade: mode
//! eigenvectors at the analysis nodes and the tip (translations and small rotations in the
//! pitched j system, eqs. 3.3 and 3.5), the axial-reduction coefficients S_ij of eq. 3.13 from
//! the finite-element axial-reduction matrices, the modal stiffness of eq. 3.29 from the
//! internally assembled non-rotating FE stiffness, stiffness-proportional damping (eqs.
//! 3.30-3.35), the element twist inertia of eq. 3.24 and the undeflected reference axis
//! (PrecrvRef, PreswpRef: the offsets h1, h2 of eq. 3.4 and their slopes by central
//! differences, as CurveFAST's TransMat takes them).
//!
//! A blade file without the extension section gets no [`CurveBlade`] and runs exactly as in
//! FAST v7 (which ignored PrecrvRef and PreswpRef outside its ADAMS preprocessor).

#![allow(non_snake_case, non_upper_case_globals)]

use std::f64::consts::PI;
use std::path::Path;

use nalgebra::DVector;

use super::Turbine;
use crate::error::InputError;
use crate::fem::ext::CurveExt;
use crate::input::blade::BladeFile;
use crate::input::grammar::RawSection;

/// The small inertia added to the element twist dyadic (eq. 3.24) so that a blade element
/// without polar inertia does not give an infinite twist acceleration (kg m^2).
pub const SmllNmbr: f64 = 9.999e-4;

/// How far (m) an FE node row may sit from its AeroDyn analysis node (or the tip).
pub const FE_NODE_TOL: f64 = 1e-4;

/// Number of CurveFAST blade modes, in the order of the blade-file table: F1, F2, E1, T1.
pub const NMODE: usize = 4;

/// One blade's CurveFAST description. Node index `j` runs over the analysis nodes
/// `0..BldNodes` and the tip `BldNodes`; mode index `m` over F1, F2, E1, T1.
#[derive(Debug, Clone)]
pub struct CurveBlade {
    /// The eigenvectors of the extension are used for the bending modes too (else FAST's
    /// polynomial modes, and the eigenvector for the torsion mode only).
    pub UseFEModes: bool,
    pub SweepAero: bool,
    pub SwpMassCor: bool,
    /// `Phi[j][m]`: ux, uy, uz (m) then rx, ry, rz (rad) along/about j1, j2, j3 per unit
    /// modal coordinate (eqs. 3.3, 3.5).
    pub Phi: Vec<[[f64; 6]; NMODE]>,
    /// `AxRed[j][m][l]`: the S_ml of eq. 3.13, the shortening of node j along j3 being
    /// ½ Σ S_ml q_m q_l.
    pub AxRed: Vec<[[f64; NMODE]; NMODE]>,
    /// Generalized mass (FAST's lumped element masses, for the reported frequencies),
    /// stiffness (eq. 3.29, tuners applied) and damping (eq. 3.35).
    pub MB: [[f64; NMODE]; NMODE],
    pub KB: [[f64; NMODE]; NMODE],
    pub CB: [[f64; NMODE]; NMODE],
    /// The mode frequencies the damping uses (Hz): CurveFEM's for FE modes, FAST's
    /// FreqBF/FreqBE (without tip mass) for polynomial modes.
    pub Freq: [f64; NMODE],
    /// Damping ratios (fractions of critical).
    pub Zeta: [f64; NMODE],
    /// Twist inertia of element j about its axis (kg m^2): (InerBFlp + InerBEdg) DRNodes +
    /// SmllNmbr (eq. 3.24), `0..BldNodes`.
    pub InerBTor: Vec<f64>,
    /// Undeflected offsets of the reference axis h1 (PrecrvRef, along j1) and h2 (PreswpRef,
    /// along j2) (m), and their slopes dh/dr, `0..=BldNodes`.
    pub RefAxis: Vec<[f64; 2]>,
    pub RefSlope: Vec<[f64; 2]>,
}

/// Slopes of the reference-axis offsets at the nodes by central differences over the node
/// radii (the root, r = 0, carries `root`; the tip takes the backward difference).
/// `r` has the BldNodes node radii from the root then `flex_l`; `h` the matching offsets.
pub fn ref_slopes(r: &[f64], h: &[[f64; 2]], root: [f64; 2]) -> Vec<[f64; 2]> {
    let n = r.len();
    let at = |i: isize| -> (f64, [f64; 2]) { if i < 0 { (0.0, root) } else { (r[i as usize], h[i as usize]) } };
    (0..n)
        .map(|i| {
            let (lo, hi) = if i + 1 < n { (i as isize - 1, i as isize + 1) } else { (i as isize - 1, i as isize) };
            let (r0, h0) = at(lo);
            let (r1, h1) = at(hi);
            let d = r1 - r0;
            [(h1[0] - h0[0]) / d, (h1[1] - h0[1]) / d]
        })
        .collect()
}

/// The 1-based line of FE table row `i` (0-based) of a raw extension section: the rows follow
/// ten value lines and two column-header lines (blank lines skipped).
fn row_line(section: &RawSection, i: usize) -> Option<usize> {
    section.lines.iter().filter(|(_, l)| !l.trim().is_empty()).nth(12 + i).map(|(n, _)| *n)
}

/// Table 2.1: the FE node rows must sit at AeroDyn's analysis nodes (`relm`, from the apex)
/// and the last at the tip, within [`FE_NODE_TOL`].
pub fn check_fe_nodes(path: &Path, section: &RawSection, ext: &CurveExt, relm: &[f64], tip_rad: f64) -> Result<(), InputError> {
    let want = relm.len() + 1;
    if ext.nodes.len() != want {
        return Err(InputError::invalid(
            path,
            row_line(section, 0).map(|l| l.saturating_sub(3)),
            "NFENodes",
            format!(
                "the FE nodes must be the {} AeroDyn analysis nodes plus the tip ({want} rows; run CurveFEM with NElem = 0 on this AeroDyn file), found {}",
                relm.len(),
                ext.nodes.len()
            ),
        ));
    }
    for (i, row) in ext.nodes.iter().enumerate() {
        let (target, what) = if i < relm.len() { (relm[i], format!("AeroDyn's RNodes({}) = {}", i + 1, relm[i])) } else { (tip_rad, format!("TipRad = {tip_rad}")) };
        if (row.RNodeFE - target).abs() > FE_NODE_TOL {
            return Err(InputError::invalid(
                path,
                row_line(section, i),
                &format!("RNodeFE({})", i + 1),
                format!("the FE node at {} m does not sit at {what} m (tolerance {FE_NODE_TOL} m): regenerate the table with CurveFEM for this AeroDyn file", row.RNodeFE),
            ));
        }
    }
    Ok(())
}

/// Parses and checks the extension sections of the blade files (`None` for files without).
pub fn read_extensions(blades: &[&BladeFile], relm: &[f64], tip_rad: f64) -> Result<Vec<Option<CurveExt>>, InputError> {
    blades
        .iter()
        .map(|f| match &f.curve_ext {
            None => Ok(None),
            Some(sec) => {
                let ext = crate::fem::ext::parse_curve_ext(&f.path, sec)?;
                check_fe_nodes(&f.path, sec, &ext, relm, tip_rad)?;
                Ok(Some(ext))
            }
        })
        .collect()
}

/// The SwpMassCor factor of the remark under eq. 3.24: the length of the reference axis over
/// an element divided by DRNodes, sqrt(1 + h1'^2 + h2'^2).
pub fn swept_length_factor(slope: [f64; 2]) -> f64 {
    (1.0 + slope[0] * slope[0] + slope[1] * slope[1]).sqrt()
}

impl Turbine {
    /// The reference-axis offsets and slopes of blade k at the nodes and the tip.
    pub fn ref_axis(&self, k: usize, root: [f64; 2]) -> (Vec<[f64; 2]>, Vec<[f64; 2]>) {
        let b = &self.blades;
        let h: Vec<[f64; 2]> = (0..=b.BldNodes).map(|j| [b.RefAxisxb[k][j], b.RefAxisyb[k][j]]).collect();
        let mut r = b.RNodes.clone();
        r.push(b.BldFlexL);
        let s = ref_slopes(&r, &h, root);
        (h, s)
    }

    /// Builds [`CurveBlade`] for every blade whose file has the extension (after Coeff), and
    /// with UseFEModes replaces the polynomial-mode quantities Coeff left (TwistedSF,
    /// AxRedBld, MBF/MBE, KBF/KBE, CBF/CBE, FreqBF/FreqBE) by the eigenvector ones, so that
    /// InitBlDefl and the summary see the modes the dynamics use.
    pub fn build_curve(&mut self, blades: &[&BladeFile]) -> crate::Result<()> {
        use crate::fem::assembly::{assemble, axial_reduction_matrices};
        use crate::fem::blade::{blade_model, Stations};
        let nb = self.conf.NumBl;
        self.blades.Curve = vec![None; nb];
        for k in 0..nb {
            let Some(ext) = self.blades.CurveExt.get(k).cloned().flatten() else { continue };
            let file = blades[k];
            let HubRad = self.conf.HubRad;
            let TipRad = self.conf.TipRad;
            let relm: Vec<f64> = self.blades.RNodes.iter().map(|r| r + HubRad).collect();
            let model = blade_model(file, HubRad, TipRad, &Stations::AnalysisNodes(relm))?;
            let sys = assemble(&model, &[0.0; 3])?;
            let kax = axial_reduction_matrices(&model)?;
            let b = &self.blades;
            let nn = b.BldNodes;
            let tip = b.TipNode;

            // eigenvectors at the structural nodes (FE node j+1 is analysis node j)
            let mut Phi = vec![[[0.0; 6]; NMODE]; tip + 1];
            for j in 0..=tip {
                for m in 0..NMODE {
                    if ext.UseFEModes || m == 3 {
                        Phi[j][m] = ext.nodes[j].modes[m];
                    } else {
                        let sf = &b.TwistedSF[k];
                        // FAST's twisted polynomial modes: shapes along j1, j2; the slopes
                        // are the rotations about j2 (+du1/dr) and j1 (-du2/dr)
                        Phi[j][m] = [sf[0][m][j][0], sf[1][m][j][0], 0.0, -sf[1][m][j][1], sf[0][m][j][1], 0.0];
                    }
                }
            }
            let ndof = model.n_dof();
            let vecs: Vec<DVector<f64>> = (0..NMODE)
                .map(|m| {
                    let mut v = DVector::zeros(ndof);
                    for j in 0..=tip {
                        for c in 0..6 {
                            v[6 * (j + 1) + c] = Phi[j][m][c];
                        }
                    }
                    v
                })
                .collect();
            let quad = |a: &nalgebra::DMatrix<f64>, m: usize, l: usize| (vecs[m].transpose() * a * &vecs[l])[0];

            let mut AxRed = vec![[[0.0; NMODE]; NMODE]; tip + 1];
            for j in 0..=tip {
                for m in 0..NMODE {
                    for l in 0..NMODE {
                        AxRed[j][m][l] = if !ext.UseFEModes && m < 3 && l < 3 { b.AxRedBld[k][m][l][j] } else { quad(&kax[j + 1], m, l) };
                    }
                }
            }

            let zeta = [0.01 * b.BldFDamp[k][0], 0.01 * b.BldFDamp[k][1], 0.01 * b.BldEDamp[k][0], 0.01 * ext.BldTrDmp];
            let tuner = [b.FStTunr[k][0], b.FStTunr[k][1], 1.0, ext.TrStTunr];
            let mut KB = [[0.0; NMODE]; NMODE];
            let mut CB = [[0.0; NMODE]; NMODE];
            let mut Freq = ext.frequencies();
            let tipm = self.mass.TipMass[k];
            let mut MB = [[0.0; NMODE]; NMODE];
            let InerBTor: Vec<f64> = (0..nn).map(|j| (b.InerBFlp[k][j] + b.InerBEdg[k][j]) * b.DRNodes[j] + SmllNmbr).collect();
            for m in 0..NMODE {
                let t = &Phi[tip][m];
                MB[m][m] = tipm * (t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
                for j in 0..nn {
                    let p = &Phi[j][m];
                    MB[m][m] += b.MassB[k][j] * b.DRNodes[j] * (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]) + InerBTor[j] * p[5] * p[5];
                }
            }
            if ext.UseFEModes {
                for m in 0..NMODE {
                    // eq. 3.29: q_m {Φ_m}ᵀ[K_e]{Φ_m}; eq. 3.34: [D]_m = 2ζ_m/ω_m [K_e]
                    KB[m][m] = quad(&sys.ke, m, m) * tuner[m];
                    CB[m][m] = 2.0 * zeta[m] * KB[m][m] / (2.0 * PI * Freq[m]);
                }
            } else {
                let (kbf, cbf) = (b.KBF[k], b.CBF[k]);
                for i in 0..2 {
                    for l in 0..2 {
                        KB[i][l] = kbf[i][l];
                        CB[i][l] = cbf[i][l];
                    }
                }
                KB[2][2] = b.KBE[k][0][0];
                CB[2][2] = b.CBE[k][0][0];
                Freq[0] = self.modes.FreqBF[k][0][0];
                Freq[1] = self.modes.FreqBF[k][1][0];
                Freq[2] = self.modes.FreqBE[k][0][0];
                KB[3][3] = quad(&sys.ke, 3, 3) * tuner[3];
                CB[3][3] = 2.0 * zeta[3] * KB[3][3] / (2.0 * PI * Freq[3]);
            }
            let root = [file.stations.first().and_then(|s| s.adams.as_ref()).map_or(0.0, |a| a.PrecrvRef), file.stations.first().and_then(|s| s.adams.as_ref()).map_or(0.0, |a| a.PreswpRef)];
            let (RefAxis, RefSlope) = self.ref_axis(k, root);

            if ext.UseFEModes {
                let b = &mut self.blades;
                for j in 0..=tip {
                    for m in 0..3 {
                        let p = &Phi[j][m];
                        b.TwistedSF[k][0][m][j] = [p[0], p[4], 0.0];
                        b.TwistedSF[k][1][m][j] = [p[1], -p[3], 0.0];
                        for l in 0..3 {
                            b.AxRedBld[k][m][l][j] = AxRed[j][m][l];
                        }
                    }
                }
                for i in 0..2 {
                    for l in 0..2 {
                        b.KBF[k][i][l] = KB[i][l];
                        b.CBF[k][i][l] = CB[i][l];
                    }
                    b.MBF[k][i][i] = MB[i][i];
                }
                b.KBE[k][0][0] = KB[2][2];
                b.CBE[k][0][0] = CB[2][2];
                b.MBE[k][0][0] = MB[2][2];
                let inv = 1.0 / (2.0 * PI);
                let fr = &mut self.modes.FreqBF[k];
                for i in 0..2 {
                    fr[i][0] = inv * (KB[i][i] / (MB[i][i] - tipm)).sqrt();
                    fr[i][1] = inv * (KB[i][i] / MB[i][i]).sqrt();
                    fr[i][2] = fr[i][1];
                }
                let fe = &mut self.modes.FreqBE[k][0];
                fe[0] = inv * (KB[2][2] / (MB[2][2] - tipm)).sqrt();
                fe[1] = inv * (KB[2][2] / MB[2][2]).sqrt();
                fe[2] = fe[1];
            }
            self.blades.Curve[k] = Some(CurveBlade {
                UseFEModes: ext.UseFEModes,
                SweepAero: ext.SweepAero,
                SwpMassCor: ext.SwpMassCor,
                Phi,
                AxRed,
                MB,
                KB,
                CB,
                Freq,
                Zeta: zeta,
                InerBTor,
                RefAxis,
                RefSlope,
            });
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn central_difference_slopes() {
        // h = 0.1 r^2 on nodes 1, 2, 3 and tip 4: central differences are exact for a parabola
        let r = [1.0, 2.0, 3.0, 4.0];
        let h: Vec<[f64; 2]> = r.iter().map(|&x| [0.1 * x * x, -0.05 * x]).collect();
        let s = ref_slopes(&r, &h, [0.0, 0.0]);
        assert!((s[0][0] - 0.2).abs() < 1e-12);
        assert!((s[1][0] - 0.4).abs() < 1e-12);
        assert!((s[2][0] - 0.6).abs() < 1e-12);
        assert!((s[3][0] - 0.7).abs() < 1e-12); // backward difference at the tip
        assert!(s.iter().all(|v| (v[1] + 0.05).abs() < 1e-12));
        assert!((swept_length_factor([0.0, 0.75]) - 1.25).abs() < 1e-12);
    }
}
