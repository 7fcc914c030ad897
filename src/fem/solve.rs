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

/// Free DOF counts up to this are solved densely (the dense solve is exact and quick there).
pub const DENSE_LIMIT: usize = 240;

/// Which path [`lowest_modes`] took.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Path {
    /// The dense [`symmetric_generalized`] solve of every mode.
    Dense,
    /// Subspace iteration; the number of iterations it took.
    Subspace(usize),
}

fn lowest_real(k: &DMatrix<f64>, m: &DMatrix<f64>, p: usize) -> Result<Vec<(f64, DVector<f64>)>> {
    Ok(lowest_modes(k, m, p)?.0)
}

/// The `p` lowest eigenpairs of K x = λ M x (K, M symmetric, M positive definite), sorted by
/// λ and M-normalised like [`symmetric_generalized`]'s. Large banded problems with K positive
/// definite use Bathe's subspace iteration (banded LDLᵀ of K factored once, a block of
/// q = min(2p, p + 8) vectors, Rayleigh-Ritz on the projected pair with the dense solver,
/// iterated until every wanted residual is at round-off), then a Sturm-sequence count on
/// K - σM between the p-th and the next Ritz value checks that no mode was missed. Small
/// problems, an indefinite K (a divergent spinning blade), or a failed check use the dense solve.
pub fn lowest_modes(k: &DMatrix<f64>, m: &DMatrix<f64>, p: usize) -> Result<(Vec<(f64, DVector<f64>)>, Path)> {
    let n = k.nrows();
    let p = p.min(n);
    if n > DENSE_LIMIT && p >= 1 && 2 * (p + 8) < n {
        if let Some(pairs) = subspace(k, m, p) {
            return Ok(pairs);
        }
    }
    let mut pairs = symmetric_generalized(k, m, "the mass matrix")?;
    pairs.truncate(p);
    Ok((pairs, Path::Dense))
}

/// Half bandwidth of the symmetric matrices (largest |i - j| with a non-zero entry).
fn half_bandwidth(mats: &[&DMatrix<f64>]) -> usize {
    let n = mats[0].nrows();
    let mut b = 0;
    for a in mats {
        for j in 0..n {
            for i in (j + b + 1)..n {
                if a[(i, j)] != 0.0 {
                    b = i - j;
                }
            }
        }
    }
    b
}

/// Banded LDLᵀ factor (no pivoting) of a symmetric matrix of half bandwidth `b`.
struct BandLdl {
    n: usize,
    b: usize,
    /// l[i * (b + 1) + (i - j)] = L_ij for i - b ≤ j < i.
    l: Vec<f64>,
    d: Vec<f64>,
}

impl BandLdl {
    fn new(a: &DMatrix<f64>, b: usize) -> Option<Self> {
        let n = a.nrows();
        let w = b + 1;
        let mut l = vec![0.0; n * w];
        let mut d = vec![0.0; n];
        let scale = (0..n).map(|i| a[(i, i)].abs()).fold(0.0, f64::max);
        for j in 0..n {
            let j0 = j.saturating_sub(b);
            let mut dj = a[(j, j)];
            for kk in j0..j {
                let ljk = l[j * w + (j - kk)];
                dj -= ljk * ljk * d[kk];
            }
            if !dj.is_finite() || dj.abs() <= 1e-14 * scale {
                return None;
            }
            d[j] = dj;
            for i in (j + 1)..n.min(j + b + 1) {
                let i0 = i.saturating_sub(b).max(j0);
                let mut s = a[(i, j)];
                for kk in i0..j {
                    s -= l[i * w + (i - kk)] * l[j * w + (j - kk)] * d[kk];
                }
                l[i * w + (i - j)] = s / dj;
            }
        }
        Some(BandLdl { n, b, l, d })
    }

    /// Negative pivots: by Sylvester's law, the eigenvalues of (K - σM, M) below zero.
    fn negatives(&self) -> usize {
        self.d.iter().filter(|&&x| x < 0.0).count()
    }

    fn solve_in_place(&self, x: &mut [f64]) {
        let (n, b, w) = (self.n, self.b, self.b + 1);
        for i in 0..n {
            let mut s = x[i];
            for kk in i.saturating_sub(b)..i {
                s -= self.l[i * w + (i - kk)] * x[kk];
            }
            x[i] = s;
        }
        for i in 0..n {
            x[i] /= self.d[i];
        }
        for i in (0..n).rev() {
            let mut s = x[i];
            for r in (i + 1)..n.min(i + b + 1) {
                s -= self.l[r * w + (r - i)] * x[r];
            }
            x[i] = s;
        }
    }
}

/// Deterministic starting block: the mass diagonal, then pseudo-random vectors.
fn start_block(m: &DMatrix<f64>, q: usize) -> DMatrix<f64> {
    let n = m.nrows();
    let mut seed: u64 = 0x2545_f491_4f6c_dd1d;
    DMatrix::from_fn(n, q, |i, j| {
        if j == 0 {
            m[(i, i)]
        } else {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    })
}

/// The subspace path alone (None where it declines or its checks fail); [`lowest_modes`] uses it
/// above [`DENSE_LIMIT`] free DOFs.
pub fn subspace(k: &DMatrix<f64>, m: &DMatrix<f64>, p: usize) -> Option<(Vec<(f64, DVector<f64>)>, Path)> {
    let n = k.nrows();
    let b = half_bandwidth(&[k, m]);
    if b * 4 > n {
        return None;
    }
    let fac = BandLdl::new(k, b)?;
    if fac.negatives() > 0 {
        return None; // K indefinite: leave it to the dense solve
    }
    let q = (2 * p).min(p + 8).max(p + 1).min(n);
    let mut x = start_block(m, q);
    let mut ritz: Vec<(f64, DVector<f64>)> = Vec::new();
    let mut converged_at = None;
    let mut prev_dx = f64::INFINITY;
    for it in 1..=300 {
        let mut xb = m * &x;
        for c in 0..q {
            fac.solve_in_place(xb.column_mut(c).as_mut_slice());
        }
        let kx = k * &xb;
        let mx = m * &xb;
        let kr = xb.transpose() * &kx;
        let mr = xb.transpose() * &mx;
        let kr = (&kr + kr.transpose()) * 0.5;
        let mr = (&mr + mr.transpose()) * 0.5;
        let small = symmetric_generalized(&kr, &mr, "the projected mass matrix").ok()?;
        let qm = DMatrix::from_fn(q, q, |i, j| small[j].1[i]);
        x = &xb * &qm;
        let x_old = std::mem::replace(&mut x, &xb * &qm);
        let new_ritz: Vec<(f64, DVector<f64>)> = small.iter().enumerate().map(|(j, s)| (s.0, x.column(j).into_owned())).collect();
        // Largest relative change of a wanted eigenvalue and of a wanted vector (up to sign).
        let (mut dl, mut dx) = (0.0f64, 0.0f64);
        if it > 1 {
            for j in 0..p {
                let (l_new, l_old) = (new_ritz[j].0, ritz[j].0);
                let xo = x_old.column(j);
                let xn = x.column(j);
                let sgn = if xn.dot(&xo) < 0.0 { -1.0 } else { 1.0 };
                dl = dl.max((l_new - l_old).abs() / l_new.abs());
                dx = dx.max((xn - xo * sgn).norm() / xn.norm());
            }
        }
        // Converged at 1e-12 in the vectors, or at the round-off floor (no longer shrinking).
        let done = it > 1 && dl <= 1e-13 && (dx <= 1e-12 || (it > 20 && dx <= 1e-9 && dx >= 0.7 * prev_dx));
        if std::env::var_os("FEMDBG").is_some() && it < 4 { eprintln!("it {it} dl {dl:e} dx {dx:e} l0 {:e} lp {:e}", new_ritz[0].0, new_ritz[p-1].0); }
        prev_dx = dx;
        ritz = new_ritz;
        if done {
            converged_at = Some(it);
            break;
        }
    }
    if std::env::var_os("FEMDBG").is_some() { eprintln!("subspace conv {converged_at:?} n {n} b {b} dx {prev_dx:e}"); }
    let it = converged_at?;
    // Sturm check: exactly the Ritz values below σ lie below σ.
    let (lp, lq) = (ritz[p - 1].0, ritz[p].0);
    let sigma = if lq > lp * (1.0 + 1e-9) { 0.5 * (lp + lq) } else { lp * (1.0 + 1e-9) };
    let below = ritz.iter().filter(|r| r.0 < sigma).count();
    let shifted = k - m * sigma;
    let sturm = BandLdl::new(&shifted, b)?;
    if std::env::var_os("FEMDBG").is_some() { eprintln!("sturm {} below {below}", sturm.negatives()); }
    if sturm.negatives() != below || below < p {
        return None;
    }
    ritz.truncate(p);
    Some((ritz, Path::Subspace(it)))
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
