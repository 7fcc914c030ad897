//! Solutions of the assembled system (section 2.2.7): the static deflection of eq. 2.38, the
//! real eigenproblem of eq. 2.63 (gyroscopic terms neglected, CurveFEM's default) and
//! Meirovitch's symmetric 2n formulation of eqs. 2.60-2.62 (gyroscopic terms kept).
//!
//! Both eigenproblems are symmetric-definite, `A x = λ B x` with B positive definite; they are
//! reduced to standard form with the Cholesky factor B = L Lᵀ (C = L⁻¹ A L⁻ᵀ) and solved
//! with nalgebra's symmetric QR eigensolver (the role of CurveFEM's decomp/gauss/jacobi).

use nalgebra::{Cholesky, DMatrix, DVector, Dyn, SymmetricEigen};

use super::assembly::System;
use super::geometry::Model;
use crate::error::{Error, Result};

/// Which eigenproblem to solve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Formulation {
    /// K x = λ M x, eq. 2.63 (the gyroscopic matrix is neglected).
    Real,
    /// Meirovitch's 2n-state form, eqs. 2.60-2.62 (gyroscopic terms kept).
    Gyroscopic,
}

/// One eigen-solution: ω² and the node motions (six j-system components per node, zeros at
/// clamped nodes), not yet normalised.
#[derive(Debug, Clone)]
pub struct Eigen {
    /// λ = ω² (rad²/s²); negative when the spinning structure has diverged.
    pub eigenvalue: f64,
    pub shape: DVector<f64>,
}

impl Eigen {
    /// Frequency in Hz, negative for a negative eigenvalue (a divergent "mode").
    pub fn frequency_hz(&self) -> f64 {
        self.eigenvalue.signum() * self.eigenvalue.abs().sqrt() / (2.0 * std::f64::consts::PI)
    }
}

/// The DOFs left once the clamped nodes are removed.
pub fn free_dofs(model: &Model) -> Vec<usize> {
    (0..model.n_dof()).filter(|d| !model.clamped.contains(&(d / 6))).collect()
}

fn reduce(a: &DMatrix<f64>, free: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(free.len(), free.len(), |i, j| a[(free[i], free[j])])
}

fn expand(x: &DVector<f64>, free: &[usize], n: usize) -> DVector<f64> {
    let mut out = DVector::zeros(n);
    for (i, &d) in free.iter().enumerate() {
        out[d] = x[i];
    }
    out
}

fn cholesky(a: DMatrix<f64>, what: &str) -> Result<Cholesky<f64, Dyn>> {
    a.cholesky().ok_or_else(|| Error::Unsupported(format!("{what} is not positive definite")))
}

/// Solves A x = λ B x for symmetric A and symmetric positive-definite B; eigenpairs sorted by λ.
pub fn symmetric_generalized(a: &DMatrix<f64>, b: &DMatrix<f64>, what: &str) -> Result<Vec<(f64, DVector<f64>)>> {
    let chol = cholesky(b.clone(), what)?;
    let l = chol.l();
    let x = l.solve_lower_triangular(a).ok_or_else(|| Error::Unsupported(format!("{what}: singular factor")))?;
    let c = l.solve_lower_triangular(&x.transpose()).ok_or_else(|| Error::Unsupported(format!("{what}: singular factor")))?;
    let c = (&c + c.transpose()) * 0.5;
    let eig = SymmetricEigen::new(c);
    let lt = l.transpose();
    let mut pairs: Vec<(f64, DVector<f64>)> = (0..eig.eigenvalues.len())
        .map(|i| {
            let v = eig.eigenvectors.column(i).into_owned();
            let x = lt.solve_upper_triangular(&v).unwrap_or(v);
            (eig.eigenvalues[i], x)
        })
        .collect();
    pairs.sort_by(|p, q| p.0.total_cmp(&q.0));
    Ok(pairs)
}

/// Free DOF counts up to this are solved densely (the dense solve is exact and quick there,
/// and the examples' outputs stay as they were).
pub const DENSE_LIMIT: usize = 240;

/// Which path [`lowest_modes`] took.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Path {
    /// The dense [`symmetric_generalized`] solve of every mode.
    Dense,
    /// Subspace iteration ([`super::subspace`]); the number of iterations it took.
    Subspace(usize),
}

fn lowest_real(k: &DMatrix<f64>, m: &DMatrix<f64>, p: usize) -> Result<Vec<(f64, DVector<f64>)>> {
    Ok(lowest_modes(k, m, p)?.0)
}

/// The `p` lowest eigenpairs of K x = λ M x (K, M symmetric, M positive definite), sorted by
/// λ and M-normalised like [`symmetric_generalized`]'s. Above [`DENSE_LIMIT`] free DOFs a
/// banded K that is positive definite goes to the subspace iteration of [`super::subspace`]
/// (Sturm-checked); an indefinite K (a spinning blade past divergence), a wide band or a
/// block too large for the model use the dense solve. A subspace iteration that fails (NaN,
/// no convergence, a skipped mode it cannot recover) is an error, never a silent answer.
pub fn lowest_modes(k: &DMatrix<f64>, m: &DMatrix<f64>, p: usize) -> Result<(Vec<(f64, DVector<f64>)>, Path)> {
    use super::subspace::{subspace, Failure, Options};
    let n = k.nrows();
    let p = p.min(n);
    if n > DENSE_LIMIT && p >= 1 {
        match subspace(k, m, p, &Options::default()) {
            Ok(sol) => return Ok((sol.pairs, Path::Subspace(sol.iterations))),
            Err(Failure::Declined(why)) => log::debug!("dense eigen-solve of {n} DOFs: {why}"),
            Err(Failure::Failed(why)) => {
                return Err(Error::Unsupported(format!(
                    "the eigen-solution of {n} degrees of freedom for the lowest {p} modes failed: {why}"
                )))
            }
        }
    }
    let mut pairs = symmetric_generalized(k, m, "the mass matrix")?;
    pairs.truncate(p);
    Ok((pairs, Path::Dense))
}

/// Static deflection under centrifugal load plus `load` (eq. 2.38):
/// (K_e + K_g - K_Ω) q_s = F_Ω + F. Returns the full DOF vector (zeros at the clamps).
pub fn static_deflection(model: &Model, sys: &System, load: &DVector<f64>, with_centrifugal: bool) -> Result<DVector<f64>> {
    let free = free_dofs(model);
    if free.is_empty() {
        return Err(Error::Unsupported("every node is clamped".into()));
    }
    let k = reduce(&sys.stiffness(), &free);
    let mut f = load.clone();
    if with_centrifugal {
        f += &sys.f_centrifugal;
    }
    let fr = DVector::from_fn(free.len(), |i, _| f[free[i]]);
    let q = k
        .lu()
        .solve(&fr)
        .ok_or_else(|| Error::Unsupported("the stiffness matrix is singular (is the model clamped?)".into()))?;
    Ok(expand(&q, &free, model.n_dof()))
}

/// The `n_modes` lowest modes (all if `n_modes` is larger than the free DOF count).
pub fn eigen(model: &Model, sys: &System, formulation: Formulation, n_modes: usize) -> Result<Vec<Eigen>> {
    let free = free_dofs(model);
    if free.is_empty() {
        return Err(Error::Unsupported("every node is clamped".into()));
    }
    let n = free.len();
    let m = reduce(&sys.m, &free);
    let k = reduce(&sys.stiffness(), &free);
    let out: Vec<Eigen> = match formulation {
        Formulation::Real => lowest_real(&k, &m, n_modes.min(n))?
            .into_iter()
            .take(n_modes)
            .map(|(l, x)| Eigen { eigenvalue: l, shape: expand(&x, &free, model.n_dof()) })
            .collect(),
        Formulation::Gyroscopic => {
            let g = reduce(&sys.g, &free) * 2.0;
            let cm = cholesky(m.clone(), "the mass matrix")?;
            let mik = cm.solve(&k);
            let mig = cm.solve(&g);
            // Eqs. 2.60-2.61 for the state x = [q; q̇] of M q̈ + 2G q̇ + K q = 0.
            let mut ks = DMatrix::zeros(2 * n, 2 * n);
            ks.view_mut((0, 0), (n, n)).copy_from(&(&k * &mik));
            let kmg = &k * &mig;
            ks.view_mut((0, n), (n, n)).copy_from(&kmg);
            ks.view_mut((n, 0), (n, n)).copy_from(&kmg.transpose());
            ks.view_mut((n, n), (n, n)).copy_from(&(&k + g.transpose() * &mig));
            let mut ms = DMatrix::zeros(2 * n, 2 * n);
            ms.view_mut((0, 0), (n, n)).copy_from(&k);
            ms.view_mut((n, n), (n, n)).copy_from(&m);
            let ks = (&ks + ks.transpose()) * 0.5;
            let pairs = symmetric_generalized(
                &ks,
                &ms,
                "the stiffness matrix (Meirovitch's formulation needs K positive definite)",
            )?;
            // Eigenvalues come in equal pairs whose vectors are the real and imaginary parts
            // of one complex mode; the displacement is the first half of the state.
            pairs
                .chunks(2)
                .take(n_modes)
                .map(|pr| {
                    let y = pr[0].1.rows(0, n).into_owned();
                    let z = pr.get(1).map(|p| p.1.rows(0, n).into_owned()).unwrap_or_else(|| DVector::zeros(n));
                    let lam = pr.iter().map(|p| p.0).sum::<f64>() / pr.len() as f64;
                    let lam = refine_gyroscopic(&m, &k, &g, &y, &z, lam);
                    Eigen { eigenvalue: lam, shape: expand(&real_phase(&y, &z), &free, model.n_dof()) }
                })
                .collect()
        }
    };
    Ok(out)
}

/// Rayleigh quotient of the quadratic eigenproblem for the complex mode q = y + i z:
/// m ω² + γ ω - k = 0 with m = q̄ᵀMq, k = q̄ᵀKq, iγ = q̄ᵀ(2G)q. The 2n form squares the
/// condition number (K M⁻¹ K); this quotient, accurate to second order in the eigenvector
/// error, restores the frequencies of stiff models (large EA/EI) to near machine precision.
/// The root nearer the 2n eigenvalue is kept (the pair may come as the conjugate mode).
fn refine_gyroscopic(m: &DMatrix<f64>, k: &DMatrix<f64>, g: &DMatrix<f64>, y: &DVector<f64>, z: &DVector<f64>, lam: f64) -> f64 {
    let mq = (y.transpose() * m * y)[0] + (z.transpose() * m * z)[0];
    let kq = (y.transpose() * k * y)[0] + (z.transpose() * k * z)[0];
    let gamma = 2.0 * (y.transpose() * g * z)[0];
    let disc = gamma * gamma + 4.0 * mq * kq;
    if !(mq > 0.0) || !(disc >= 0.0) || !(lam > 0.0) {
        return lam;
    }
    let root = disc.sqrt();
    let w0 = lam.sqrt();
    let candidates = [(-gamma + root) / (2.0 * mq), (gamma + root) / (2.0 * mq)];
    let w = if (candidates[0] - w0).abs() <= (candidates[1] - w0).abs() { candidates[0] } else { candidates[1] };
    if (w - w0).abs() <= 1e-3 * w0 {
        w * w
    } else {
        lam
    }
}

/// The real shape of the complex mode y + i z, with its phase turned so that the largest
/// component is real (the imaginary remainder is the Coriolis-induced phase lag).
fn real_phase(y: &DVector<f64>, z: &DVector<f64>) -> DVector<f64> {
    let (mut best, mut idx) = (0.0, 0);
    for i in 0..y.len() {
        let m = y[i] * y[i] + z[i] * z[i];
        if m > best {
            best = m;
            idx = i;
        }
    }
    if best == 0.0 {
        return y.clone();
    }
    let phase = z[idx].atan2(y[idx]);
    let (c, s) = (phase.cos(), phase.sin());
    // Re{(y + i z) e^{-iφ}} = y cos φ + z sin φ.
    y * c + z * s
}
