//! The lowest modes of a large banded pencil K x = λ M x (K, M symmetric positive definite):
//! Bathe's subspace iteration (Bathe, *Finite Element Procedures*, section 11.6), with a
//! Sturm-sequence count proving that no mode below the last one reported was skipped.
//!
//! Per iteration, with Y = M X carried along so that K is only ever factored, never
//! multiplied (a product with K loses the small eigenvalues' digits to the stiff axial and
//! torsion terms; the banded solve does not):
//!   X̄ = K⁻¹ Y,  K̄ = X̄ᵀ Y,  Ȳ = M X̄,  M̄ = X̄ᵀ Ȳ,  K̄ Q = M̄ Q Λ (dense),  X = X̄ Q,  Y = Ȳ Q.
//! Converged when every wanted eigenvalue and vector has stopped changing (relative change
//! 1e-12 and 1e-9, or the round-off floor the iteration stalls at, whichever is larger but at
//! most 1e-10 and 1e-7). Every comparison propagates NaN: a NaN anywhere is an error, never
//! a converged mode.

use nalgebra::{DMatrix, DVector};

use super::solve::symmetric_generalized;

/// A symmetric matrix of half bandwidth `b`, lower band stored row by row:
/// `a[i * (b + 1) + (i - j)]` = A_ij for i - b ≤ j ≤ i.
#[derive(Debug, Clone)]
pub struct Band {
    pub n: usize,
    pub b: usize,
    a: Vec<f64>,
}

impl Band {
    /// The band of a dense symmetric matrix (entries outside it must be zero: see
    /// [`half_bandwidth`]).
    pub fn from_dense(d: &DMatrix<f64>, b: usize) -> Band {
        let n = d.nrows();
        let w = b + 1;
        let mut a = vec![0.0; n * w];
        for i in 0..n {
            for j in i.saturating_sub(b)..=i {
                a[i * w + (i - j)] = 0.5 * (d[(i, j)] + d[(j, i)]);
            }
        }
        Band { n, b, a }
    }

    fn at(&self, i: usize, j: usize) -> f64 {
        self.a[i * (self.b + 1) + (i - j)]
    }

    /// A - σ B (same bandwidth).
    pub fn shifted(&self, other: &Band, sigma: f64) -> Band {
        Band { n: self.n, b: self.b, a: self.a.iter().zip(&other.a).map(|(x, y)| x - sigma * y).collect() }
    }

    /// A X for a block X.
    pub fn mul(&self, x: &DMatrix<f64>) -> DMatrix<f64> {
        let (n, b) = (self.n, self.b);
        let mut y = DMatrix::zeros(n, x.ncols());
        for c in 0..x.ncols() {
            let xc = x.column(c);
            let mut yc = y.column_mut(c);
            for i in 0..n {
                let mut s = self.at(i, i) * xc[i];
                for j in i.saturating_sub(b)..i {
                    let aij = self.at(i, j);
                    s += aij * xc[j];
                    yc[j] += aij * xc[i];
                }
                yc[i] += s;
            }
        }
        y
    }
}

/// Half bandwidth of symmetric matrices: the largest |i - j| with a non-zero entry.
pub fn half_bandwidth(mats: &[&DMatrix<f64>]) -> usize {
    let mut b = 0;
    for a in mats {
        let n = a.nrows();
        for j in 0..n {
            for i in ((j + b + 1)..n).rev() {
                if a[(i, j)] != 0.0 || a[(j, i)] != 0.0 {
                    b = i - j;
                    break;
                }
            }
        }
    }
    b
}

/// Banded LDLᵀ factor without pivoting (Bathe's COLSOL in band form).
#[derive(Debug)]
pub struct BandLdl {
    n: usize,
    b: usize,
    l: Vec<f64>,
    d: Vec<f64>,
}

impl BandLdl {
    /// None when a pivot is zero or not finite (the count of negative pivots would then be
    /// meaningless).
    pub fn new(a: &Band) -> Option<BandLdl> {
        let (n, b, w) = (a.n, a.b, a.b + 1);
        let mut l = vec![0.0; n * w];
        let mut d = vec![0.0; n];
        for j in 0..n {
            let j0 = j.saturating_sub(b);
            let mut dj = a.at(j, j);
            for k in j0..j {
                let ljk = l[j * w + (j - k)];
                dj -= ljk * ljk * d[k];
            }
            if !dj.is_finite() || dj == 0.0 {
                return None;
            }
            d[j] = dj;
            for i in (j + 1)..n.min(j + b + 1) {
                let mut s = a.at(i, j);
                for k in i.saturating_sub(b).max(j0)..j {
                    s -= l[i * w + (i - k)] * l[j * w + (j - k)] * d[k];
                }
                l[i * w + (i - j)] = s / dj;
            }
        }
        Some(BandLdl { n, b, l, d })
    }

    /// Negative pivots of A - σB: by Sylvester's law of inertia, the number of eigenvalues of
    /// the pencil (A, B) below σ (the Sturm-sequence property).
    pub fn negatives(&self) -> usize {
        self.d.iter().filter(|&&x| x < 0.0).count()
    }

    /// Overwrites each column of `x` with A⁻¹ x.
    pub fn solve(&self, x: &mut DMatrix<f64>) {
        let (n, b, w) = (self.n, self.b, self.b + 1);
        for c in 0..x.ncols() {
            let mut xc = x.column_mut(c);
            for i in 0..n {
                let mut s = xc[i];
                for k in i.saturating_sub(b)..i {
                    s -= self.l[i * w + (i - k)] * xc[k];
                }
                xc[i] = s;
            }
            for i in 0..n {
                xc[i] /= self.d[i];
            }
            for i in (0..n).rev() {
                let mut s = xc[i];
                for r in (i + 1)..n.min(i + b + 1) {
                    s -= self.l[r * w + (r - i)] * xc[r];
                }
                xc[i] = s;
            }
        }
    }
}

/// Settings of [`subspace`]; the defaults are what CurveFEM uses.
#[derive(Debug, Clone)]
pub struct Options {
    /// Iterations per attempt before giving up.
    pub max_iterations: usize,
    /// Attempts: each failed Sturm check doubles the block and starts again.
    pub attempts: usize,
    /// A starting block (tests); otherwise diag(M) and pseudo-random vectors.
    pub start: Option<DMatrix<f64>>,
}

impl Default for Options {
    fn default() -> Self {
        Options { max_iterations: 200, attempts: 3, start: None }
    }
}

/// The converged lowest modes and how they were found.
#[derive(Debug, Clone)]
pub struct Solution {
    /// (λ, x) sorted by λ, xᵀ M x = 1.
    pub pairs: Vec<(f64, DVector<f64>)>,
    /// Iterations of the successful attempt.
    pub iterations: usize,
    /// Vectors in the block of the successful attempt.
    pub block: usize,
    /// Attempts made (1 unless a Sturm check failed).
    pub attempts: usize,
    /// The Sturm shift σ and the number of eigenvalues below it (≥ the modes reported).
    pub sturm_shift: f64,
    pub sturm_count: usize,
    /// Largest relative change of a wanted eigenvalue and vector in the last iteration.
    pub eigenvalue_change: f64,
    pub vector_change: f64,
}

/// Why [`subspace`] did not return modes.
#[derive(Debug, Clone, PartialEq)]
pub enum Failure {
    /// Not a problem for this method: K not positive definite (a spinning blade past
    /// divergence), or a band too wide to gain over the dense solve.
    Declined(String),
    /// The iteration met a NaN, did not converge, or its Sturm check kept failing.
    Failed(String),
}

/// max that propagates NaN (f64::max drops it, which once hid a non-converged mode).
fn nan_max(a: f64, b: f64) -> f64 {
    if a.is_nan() || b.is_nan() {
        f64::NAN
    } else {
        a.max(b)
    }
}

/// Deterministic starting block: the mass diagonal, then pseudo-random vectors (xorshift).
fn start_block(m: &Band, q: usize, seed: u64) -> DMatrix<f64> {
    let mut s = 0x2545_f491_4f6c_dd1d_u64 ^ seed.wrapping_mul(0x9e37_79b9_7f4a_7c15);
    DMatrix::from_fn(m.n, q, |i, j| {
        if j == 0 {
            m.at(i, i)
        } else {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        }
    })
}

/// The `p` lowest eigenpairs of K x = λ M x by subspace iteration (module doc), each attempt
/// proved by a Sturm count; see [`Failure`] for when it returns none.
pub fn subspace(k: &DMatrix<f64>, m: &DMatrix<f64>, p: usize, opts: &Options) -> Result<Solution, Failure> {
    let n = k.nrows();
    if p == 0 || n == 0 {
        return Err(Failure::Declined("no modes asked for".into()));
    }
    let b = half_bandwidth(&[k, m]);
    if b * 4 > n {
        return Err(Failure::Declined(format!("half bandwidth {b} of {n} DOFs is too wide")));
    }
    let (kb, mb) = (Band::from_dense(k, b), Band::from_dense(m, b));
    let fac = match BandLdl::new(&kb) {
        Some(f) if f.negatives() == 0 => f,
        _ => return Err(Failure::Declined("the stiffness matrix is not positive definite".into())),
    };
    let mut q = (2 * p).min(p + 8).max(p + 1);
    let mut last = String::new();
    for attempt in 1..=opts.attempts.max(1) {
        if 2 * q > n {
            return Err(Failure::Declined(format!("a block of {q} vectors is too large for {n} DOFs")));
        }
        let start = match (&opts.start, attempt) {
            (Some(s), 1) => s.clone(),
            _ => start_block(&mb, q, attempt as u64),
        };
        match iterate(&fac, &kb, &mb, p, start, opts.max_iterations) {
            Ok(mut sol) => {
                sol.attempts = attempt;
                return Ok(sol);
            }
            Err(IterError::Sturm(msg)) => {
                last = msg;
                q = (2 * q).max(q + 8);
            }
            Err(IterError::Fatal(msg)) => return Err(Failure::Failed(msg)),
        }
    }
    Err(Failure::Failed(last))
}

enum IterError {
    /// A mode was skipped: worth another attempt with a larger block.
    Sturm(String),
    Fatal(String),
}

fn iterate(fac: &BandLdl, kb: &Band, mb: &Band, p: usize, mut x: DMatrix<f64>, max_it: usize) -> Result<Solution, IterError> {
    let q = x.ncols();
    let mut y = mb.mul(&x);
    let mut old: Option<(Vec<f64>, DMatrix<f64>, DMatrix<f64>)> = None;
    let mut prev_dx = f64::INFINITY;
    let (mut dl, mut dx) = (f64::INFINITY, f64::INFINITY);
    let mut lam: Vec<f64> = Vec::new();
    let mut converged = None;
    for it in 1..=max_it {
        let mut xb = y.clone();
        fac.solve(&mut xb);
        let kr = xb.transpose() * &y;
        let yb = mb.mul(&xb);
        let mr = xb.transpose() * &yb;
        let kr = (&kr + kr.transpose()) * 0.5;
        let mr = (&mr + mr.transpose()) * 0.5;
        if kr.iter().chain(mr.iter()).any(|v| !v.is_finite()) {
            return Err(IterError::Fatal(format!("iteration {it}: the projected matrices are not finite")));
        }
        let small = symmetric_generalized(&kr, &mr, "the projected mass matrix")
            .map_err(|e| IterError::Fatal(format!("iteration {it}: {e} (the block has become linearly dependent)")))?;
        let qm = DMatrix::from_fn(q, q, |i, j| small[j].1[i]);
        x = &xb * &qm;
        y = &yb * &qm;
        lam = small.iter().map(|s| s.0).collect();
        if lam.iter().any(|l| !l.is_finite()) || x.iter().any(|v| !v.is_finite()) {
            return Err(IterError::Fatal(format!("iteration {it}: a Ritz value or vector is not finite")));
        }
        if let Some((lo, xo, yo)) = &old {
            dl = 0.0;
            dx = 0.0;
            for j in 0..p {
                dl = nan_max(dl, (lam[j] - lo[j]).abs() / lam[j].abs());
                // The part of the new vector outside the old vectors of its cluster (equal
                // eigenvalues to 1e-8, whose vectors may turn within their span): sign-free.
                let (mut c0, mut c1) = (j, j + 1);
                while c0 > 0 && lam[c0] <= lam[c0 - 1] * (1.0 + 1e-8) {
                    c0 -= 1;
                }
                while c1 < q && lam[c1] <= lam[c1 - 1] * (1.0 + 1e-8) {
                    c1 += 1;
                }
                let xn = x.column(j);
                let mut r = xn.into_owned();
                for i in c0..c1 {
                    r -= xo.column(i) * yo.column(i).dot(&xn);
                }
                dx = nan_max(dx, r.norm() / xn.norm());
            }
            if dl.is_nan() || dx.is_nan() {
                return Err(IterError::Fatal(format!("iteration {it}: the convergence measure is NaN")));
            }
            let tight = dl <= 1e-12 && dx <= 1e-9;
            // The round-off floor: vectors no longer improving, and close enough to be it.
            let floor = it > 8 && dl <= 1e-10 && dx <= 1e-7 && dx >= 0.5 * prev_dx;
            if tight || floor {
                converged = Some(it);
                break;
            }
            prev_dx = dx;
        }
        old = Some((lam.clone(), x.clone(), y.clone()));
    }
    let Some(iterations) = converged else {
        return Err(IterError::Fatal(format!(
            "did not converge in {max_it} iterations of a {q}-vector block (last relative change: eigenvalues {dl:.1e}, vectors {dx:.1e})"
        )));
    };
    // Sturm check at a shift past the p-th Ritz value, in the first clear gap after it.
    let gap = (p..q).find(|&j| lam[j] > lam[j - 1] * (1.0 + 1e-6));
    let sigma = match gap {
        Some(j) => 0.5 * (lam[j - 1] + lam[j]),
        None => lam[p - 1] * (1.0 + 1e-9),
    };
    let below = lam.iter().filter(|&&l| l < sigma).count();
    let count = (0..4)
        .find_map(|t| BandLdl::new(&kb.shifted(mb, sigma * (1.0 + 1e-12 * t as f64))).map(|f| f.negatives()))
        .ok_or_else(|| IterError::Fatal(format!("the Sturm factorisation at σ = {sigma:e} has a zero pivot")))?;
    if count != below {
        return Err(IterError::Sturm(format!(
            "the Sturm count finds {count} eigenvalues below {sigma:e}, the {q}-vector block {below}: a mode was skipped"
        )));
    }
    let pairs = (0..p).map(|j| (lam[j], x.column(j).into_owned())).collect();
    Ok(Solution { pairs, iterations, block: q, attempts: 1, sturm_shift: sigma, sturm_count: count, eigenvalue_change: dl, vector_change: dx })
}
