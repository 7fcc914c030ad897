//! RtHS's solve: the enabled rows of `AugMat` for the DOF accelerations QD2T (FAST's Gauss;
//! LDLᵀ where the mass matrix is symmetric), and what the next evaluation needs of them.

#![allow(non_snake_case)]

use super::*;

/// Gauss-Jordan elimination without pivoting (FAST's Gauss) of the `n x (n+1)` system in
/// `a`, overwriting it; the solution is left in column `n`.
pub fn gauss(a: &mut [[f64; MAXDOF + 1]; MAXDOF], n: usize) {
    let naug = n + 1;
    for l in 0..n {
        // Row by row rather than column by column: every element sees the same operations
        // in the same order as FAST's loop (column l is not touched while l is eliminated),
        // and the inner loop runs along a contiguous row.
        let piv = a[l][l];
        for i in (l + 1)..naug {
            a[l][i] /= piv;
        }
        let rl = a[l];
        for (j, row) in a[..n].iter_mut().enumerate() {
            if j != l {
                let ajl = row[l];
                for (x, &r) in row[(l + 1)..naug].iter_mut().zip(&rl[(l + 1)..naug]) {
                    *x -= ajl * r;
                }
            }
        }
    }
}

/// Solves the symmetric `n x n` system in `a` (right-hand side in column `n`) by LDL^T
/// factorisation without pivoting, reading the lower triangle and leaving the solution in
/// column `n` like [`gauss`] (a third of its work). Returns false, with `a` overwritten, if
/// a pivot is not positive and finite (the matrix is not positive definite).
pub fn ldlt(a: &mut [[f64; MAXDOF + 1]; MAXDOF], n: usize) -> bool {
    // One copy per system size, so that every loop bound is a constant (no loop or bounds
    // bookkeeping left to do at run time); each runs the same operations in the same order.
    macro_rules! by_size {
        ($($k:literal)*) => {
            match n {
                $($k => ldlt_sized::<$k>(a),)*
                _ => ldlt_body(a, n),
            }
        };
    }
    by_size!(1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27)
}

/// [`ldlt`] for `N` DOFs.
#[inline(never)]
fn ldlt_sized<const N: usize>(a: &mut [[f64; MAXDOF + 1]; MAXDOF]) -> bool {
    ldlt_body(a, N)
}

/// The LDL^T factorisation and solve of [`ldlt`] (inlined into each sized copy).
#[inline(always)]
fn ldlt_body(a: &mut [[f64; MAXDOF + 1]; MAXDOF], n: usize) -> bool {
    // L (unit, strictly below the diagonal) and D (on it) overwrite the lower triangle.
    let mut v = [0.0; MAXDOF];
    for j in 0..n {
        let (head, rest) = a.split_at_mut(j);
        let rj = &mut rest[0];
        let mut d = rj[j];
        for k in 0..j {
            v[k] = rj[k] * head[k][k];
            d -= rj[k] * v[k];
        }
        if !(d > 0.0 && d.is_finite()) {
            return false;
        }
        rj[j] = d;
        for ri in rest[1..(n - j)].iter_mut() {
            let mut s = ri[j];
            for k in 0..j {
                s -= ri[k] * v[k];
            }
            ri[j] = s / d;
        }
    }
    // L y = b, then L^T x = D^-1 y.
    for i in 0..n {
        let mut s = a[i][n];
        for k in 0..i {
            s -= a[i][k] * a[k][n];
        }
        a[i][n] = s;
    }
    for i in (0..n).rev() {
        let mut s = a[i][n] / a[i][i];
        for k in (i + 1)..n {
            s -= a[k][i] * a[k][n];
        }
        a[i][n] = s;
    }
    true
}

impl RtHS {
    /// Solves the enabled rows of `AugMat` for QD2T into `self.y`, with the shaft-torque
    /// sign and tower-top acceleration of the solution.
    pub(in crate::structure) fn solve(&mut self, p: &StructParams, time: f64) -> crate::Result<()> {
        let srt = self.sets.SrtPS;
        let n = srt.n;
        let sys = &mut self.sys;
        // LDL^T reads the lower triangle only (the Gauss fallback below copies whole rows).
        for (r, &i) in srt.as_slice().iter().enumerate() {
            let (row, arow) = (&mut sys[r], &self.AugMat[i]);
            for (c, &jj) in srt.as_slice()[..=r].iter().enumerate() {
                row[c] = arow[jj];
            }
            row[n] = arow[MAXDOF];
        }
        for (r, &i) in srt.as_slice().iter().enumerate() {
            if !(sys[r][r].is_finite() && sys[r][r] > 0.0) {
                return Err(SimError {
                    time,
                    dof: self.di.name(p.NumBl, i),
                    reason: format!("non-positive or non-finite generalized mass {:e}", sys[r][r]),
                }
                .into());
            }
        }
        // The mass matrix is symmetric unless gearbox losses add their row terms to the
        // generator-azimuth row: then (or if LDL^T meets a non-positive pivot) FAST's Gauss.
        let symmetric = self.y.GBoxEffFac == 1.0;
        if !(symmetric && ldlt(sys, n)) {
            for (r, &i) in srt.as_slice().iter().enumerate() {
                let (row, arow) = (&mut sys[r], &self.AugMat[i]);
                for (c, &jj) in srt.as_slice().iter().enumerate() {
                    row[c] = arow[jj];
                }
                row[n] = arow[MAXDOF];
            }
            gauss(sys, n);
        }
        let QD2T = &mut self.y.QD2T;
        *QD2T = [0.0; MAXDOF];
        for (r, &i) in srt.as_slice().iter().enumerate() {
            let a = sys[r][n];
            if !a.is_finite() {
                return Err(SimError {
                    time,
                    dof: self.di.name(p.NumBl, i),
                    reason: "the acceleration is not finite (the system diverged)".to_string(),
                }
                .into());
            }
            QD2T[i] = a;
        }
        let mut m = self.MomLPRott;
        for &i in srt.as_slice() {
            m += self.PMomLPRot[i] * QD2T[i];
        }
        self.MomLPRot = m;
        self.y.SgnLSTQ = if m.dot(&self.cs.e1) >= 0.0 { 1.0 } else { -1.0 };
        let mut a = self.LinAccEOt;
        for &i in self.sets.PTE.as_slice() {
            a += self.PLinVelEO[i][0] * self.y.QD2T[i];
        }
        self.y.TwrAccel = a.dot(&self.cs.b1);
        Ok(())
    }
}
