//! The per-frequency Cholesky factor of the IEC coherence matrix, blocked and envelope-aware
//! (LAPACK `xPPTRF('L')` as TurbSim calls it in `Coh2H`, same packed storage).
//!
//! Why by hand: the factor must come out with the same rounding whatever the machine, the
//! thread count or the block size, so that a field is reproducible bit for bit; tuned LAPACKs
//! and `faer` reorder the sums by block and by the SIMD width they find at run time.
//!
//! The rounding: the unblocked right-looking code ([`pptrf_lower`]) forms every entry as
//! `((a - l_i0 l_j0) - l_i1 l_j1) - ...` with k ascending, then scales by `1 / l_jj`. The
//! blocked code ([`pptrf_envelope`]) applies the same products to each entry in the same order
//! (a left-looking panel update from the columns already factored, then a right-looking update
//! inside the panel), with separate multiplies and subtractions (Rust never fuses them), so the
//! two are equal bit for bit; the 8x4 micro-kernel only changes which entries are worked on
//! together, and the cache use: the rows of the block and the panel are packed contiguous.
//!
//! The envelope: row i of the matrix has its first kept entry in column `first[i]`; a Cholesky
//! factor has no fill to the left of it, so products with those exact zeros are skipped (the
//! result is unchanged). [`CoherencePlan`] drops coherences below [`COH_DROP`] (they decay as
//! exp(-a f r / U), so at the higher frequencies most of the 961x961 matrix of a 31x31 grid is
//! below it). The coefficient of a point sums at most n such terms, each below 1e-20 of its
//! diagonal term: under half an ulp of f64 for n < 10^4. That is the only change from factoring
//! the full matrix, and the only round-off this module documents.

/// Coherences below this are set to zero before the factorisation (module doc).
pub const COH_DROP: f64 = 1e-20;

/// Panel width (columns factored together), rows and columns of the micro-kernel.
const NB: usize = 32;
const MR: usize = 8;
const NR: usize = 4;

/// Start of column j in packed lower storage (columns stacked, column j holds rows j..n).
#[inline]
fn col_start(n: usize, j: usize) -> usize {
    j * (2 * n + 1 - j) / 2
}

/// LAPACK `xPPTRF('L')`: in-place Cholesky factor of a packed lower-triangular symmetric matrix
/// (columns stacked), right-looking as LAPACK's unblocked code. Returns the failing column.
/// The reference for [`pptrf_envelope`], which is equal to it bit for bit.
pub fn pptrf_lower(ap: &mut [f64], n: usize) -> Result<(), usize> {
    let mut jj = 0;
    for j in 0..n {
        let ajj = ap[jj];
        if !(ajj > 0.0) {
            return Err(j + 1);
        }
        let ajj = ajj.sqrt();
        ap[jj] = ajj;
        if j + 1 < n {
            let m = n - j - 1;
            let inv = 1.0 / ajj;
            for x in &mut ap[jj + 1..jj + 1 + m] {
                *x *= inv;
            }
            // SSPR: A(trailing) -= x x^T, packed lower.
            let (col, rest) = ap[jj + 1..].split_at_mut(m);
            let mut kk = 0;
            for c in 0..m {
                let xc = col[c];
                if xc != 0.0 {
                    for r in c..m {
                        rest[kk + r - c] -= col[r] * xc;
                    }
                }
                kk += m - c;
            }
            jj += n - j;
        }
    }
    Ok(())
}

/// The last row of each column's envelope: `last[j] = max { i : first[i] <= j }` (non-decreasing).
pub fn column_envelope(first: &[usize]) -> Vec<usize> {
    let n = first.len();
    let mut last: Vec<usize> = (0..n).collect();
    for (i, &f) in first.iter().enumerate() {
        last[f] = last[f].max(i);
    }
    for j in 1..n {
        last[j] = last[j].max(last[j - 1]);
    }
    last
}

/// 8x4 block of `acc[c][r] -= a[k][r] * b[k][c]`, k ascending (`a` packed MR per k, `b` with
/// row stride `bs`).
#[inline(always)]
fn kernel_body(a: &[f64], b: &[f64], bs: usize, k: usize, acc: &mut [[f64; MR]; NR]) {
    for kk in 0..k {
        let ar: &[f64; MR] = a[kk * MR..kk * MR + MR].try_into().unwrap();
        let br: &[f64; NR] = b[kk * bs..kk * bs + NR].try_into().unwrap();
        for c in 0..NR {
            let bc = br[c];
            for r in 0..MR {
                acc[c][r] -= ar[r] * bc;
            }
        }
    }
}

/// Makes `v` at least `len` long without clearing it: every entry the factorisation reads is
/// written first, except the rows past `mr` of a short row block, whose sums are discarded
/// (zeroing the buffers per block cost a tenth of the factorisation's instructions).
#[inline]
fn grow(v: &mut Vec<f64>, len: usize) {
    if v.len() < len {
        v.resize(len, 0.0);
    }
}

/// Reusable packing buffers of [`pptrf_envelope`].
#[derive(Default)]
pub struct Workspace {
    a: Vec<f64>,
    b: Vec<f64>,
}

/// Blocked `xPPTRF('L')` of a packed lower matrix whose row i is zero left of column
/// `first[i]` (`first[i] <= i`); `last` is [`column_envelope`] of `first`. Equal bit for bit
/// to [`pptrf_lower`] on the same matrix (module doc). Returns the failing column.
/// With 256-bit vectors where the CPU has them: the same operations in the same order either
/// way (no FMA), so the same bits.
pub fn pptrf_envelope(ap: &mut [f64], n: usize, first: &[usize], last: &[usize], ws: &mut Workspace) -> Result<(), usize> {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU supports AVX2 (checked just above).
        return unsafe { pptrf_avx2(ap, n, first, last, ws) };
    }
    pptrf_body(ap, n, first, last, ws)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn pptrf_avx2(ap: &mut [f64], n: usize, first: &[usize], last: &[usize], ws: &mut Workspace) -> Result<(), usize> {
    pptrf_body(ap, n, first, last, ws)
}

/// `dst[..mr] = src[..mr]`, a fixed-size move in the usual full case.
#[inline(always)]
fn copy_rows(dst: &mut [f64; MR], src: &[f64], mr: usize) {
    if mr == MR {
        let s: &[f64; MR] = src[..MR].try_into().unwrap();
        *dst = *s;
    } else {
        dst[..mr].copy_from_slice(&src[..mr]);
    }
}

#[inline(always)]
fn pptrf_body(ap: &mut [f64], n: usize, first: &[usize], last: &[usize], ws: &mut Workspace) -> Result<(), usize> {
    debug_assert!(ap.len() >= n * (n + 1) / 2 && first.len() == n && last.len() == n);
    let cs: Vec<usize> = (0..n).map(|j| col_start(n, j)).collect();
    let at = |i: usize, j: usize| cs[j] + i - j;
    let mut p0 = 0;
    while p0 < n {
        let p1 = (p0 + NB).min(n);
        let pw = p1 - p0;
        let rlast = last[p1 - 1];
        let ks0 = first[p0..p1].iter().copied().min().unwrap_or(p0);
        if ks0 < p0 {
            // Left-looking update of the panel's columns from columns ks0..p0.
            let kn = p0 - ks0;
            grow(&mut ws.b, kn * NB);
            for kk in 0..kn {
                let k = ks0 + kk;
                for jj in 0..pw {
                    ws.b[kk * NB + jj] = ap[at(p0 + jj, k)];
                }
            }
            // The panel's own triangle (rows p0..p1), from the packed panel rows, a column at a
            // time across its rows (k ascending for each entry; the products with the zeros
            // left of a row's envelope change nothing).
            let mut tmp = [0.0; NB];
            for jj in 0..pw {
                let j = p0 + jj;
                let ks = first[j].max(ks0);
                if ks >= p0 {
                    continue;
                }
                let base = at(j, j);
                tmp[jj..pw].copy_from_slice(&ap[base..base + pw - jj]);
                for kk in ks - ks0..kn {
                    let row = &ws.b[kk * NB..kk * NB + NB];
                    let bj = row[jj];
                    for (t, &l) in tmp[jj..pw].iter_mut().zip(&row[jj..pw]) {
                        *t -= l * bj;
                    }
                }
                ap[base..base + pw - jj].copy_from_slice(&tmp[jj..pw]);
            }
            // Rows below it, MR at a time.
            let mut i0 = p1;
            while i0 <= rlast {
                let mr = MR.min(rlast + 1 - i0);
                let ks = first[i0..i0 + mr].iter().copied().min().unwrap().max(ks0);
                if ks >= p0 {
                    i0 += mr;
                    continue;
                }
                let kn = p0 - ks;
                grow(&mut ws.a, kn * MR);
                for kk in 0..kn {
                    let base = at(i0, ks + kk);
                    copy_rows((&mut ws.a[kk * MR..kk * MR + MR]).try_into().unwrap(), &ap[base..], mr);
                }
                let boff = (ks - ks0) * NB;
                let mut jq = 0;
                while jq < pw {
                    let nr = NR.min(pw - jq);
                    let mut acc = [[0.0; MR]; NR];
                    for c in 0..nr {
                        let base = at(i0, p0 + jq + c);
                        copy_rows(&mut acc[c], &ap[base..], mr);
                    }
                    if nr == NR {
                        kernel_body(&ws.a, &ws.b[boff + jq..], NB, kn, &mut acc);
                    } else {
                        // Right edge of a short last panel: the same sums, scalar.
                        for kk in 0..kn {
                            for c in 0..nr {
                                let bc = ws.b[boff + kk * NB + jq + c];
                                for r in 0..MR {
                                    acc[c][r] -= ws.a[kk * MR + r] * bc;
                                }
                            }
                        }
                    }
                    for c in 0..nr {
                        let base = at(i0, p0 + jq + c);
                        ap[base..base + mr].copy_from_slice(&acc[c][..mr]);
                    }
                    jq += nr;
                }
                i0 += mr;
            }
        }
        // The panel's diagonal block, right-looking.
        let mut inv = [0.0; NB];
        for j in p0..p1 {
            let jj = cs[j];
            let ajj = ap[jj];
            if !(ajj > 0.0) {
                return Err(j + 1);
            }
            let d = ajj.sqrt();
            ap[jj] = d;
            let iv = 1.0 / d;
            inv[j - p0] = iv;
            let le = last[j].min(p1 - 1);
            for x in &mut ap[jj + 1..jj + 1 + (le - j)] {
                *x *= iv;
            }
            for j2 in j + 1..=le {
                let s = ap[at(j2, j)];
                if s != 0.0 {
                    let (src, dst) = ap.split_at_mut(cs[j2]);
                    let col = &src[at(j2, j)..at(le, j) + 1];
                    for (d, &l) in dst[..le - j2 + 1].iter_mut().zip(col) {
                        *d -= l * s;
                    }
                }
            }
        }
        // The rows below it, MR at a time: the same right-looking updates (k ascending, the
        // products with L(j2, k) = 0 skipped as above), then the scaling, per entry.
        // The panel's factored triangle, read once here rather than once per row block.
        let mut lp = [[0.0; NB]; NB];
        for c in 0..pw {
            for k in 0..c {
                lp[c][k] = ap[at(p0 + c, p0 + k)];
            }
        }
        let mut i0 = p1;
        while i0 <= rlast {
            let mr = MR.min(rlast + 1 - i0);
            let mut blk = [[0.0; MR]; NB];
            for c in 0..pw {
                let base = at(i0, p0 + c);
                copy_rows(&mut blk[c], &ap[base..], mr);
            }
            for c in 0..pw {
                for (k, &l) in lp[c][..c].iter().enumerate() {
                    if l != 0.0 {
                        let (done, rest) = blk.split_at_mut(c);
                        for (x, &y) in rest[0].iter_mut().zip(&done[k]) {
                            *x -= y * l;
                        }
                    }
                }
                for x in &mut blk[c] {
                    *x *= inv[c];
                }
            }
            for c in 0..pw {
                let base = at(i0, p0 + c);
                ap[base..base + mr].copy_from_slice(&blk[c][..mr]);
            }
            i0 += mr;
        }
        p0 = p1;
    }
    Ok(())
}

/// What the coherence matrices of all frequencies share: the packed point distances, their
/// distinct values (a regular grid has few), and per row the running minimum of its distances
/// (to find each row's envelope by bisection).
#[derive(Debug, Clone)]
pub struct CoherencePlan {
    pub n: usize,
    /// Distinct distances, ascending.
    uniq: Vec<f64>,
    /// Packed lower (columns stacked): the index into `uniq` of each entry's distance.
    idx: Vec<u32>,
    /// Row i (i + 1 values, rows stacked): min over j' <= j of |r_i - r_j'|, non-increasing.
    row_min: Vec<f64>,
}

impl CoherencePlan {
    /// From the point coordinates (m).
    pub fn new(y: &[f64], z: &[f64]) -> CoherencePlan {
        let n = y.len();
        let d = |i: usize, j: usize| ((y[i] - y[j]).powi(2) + (z[i] - z[j]).powi(2)).sqrt();
        let mut dist = Vec::with_capacity(n * (n + 1) / 2);
        for j in 0..n {
            for i in j..n {
                dist.push(d(i, j));
            }
        }
        let mut uniq = dist.clone();
        uniq.sort_by(f64::total_cmp);
        uniq.dedup();
        let idx = dist.iter().map(|r| uniq.binary_search_by(|u| u.total_cmp(r)).unwrap() as u32).collect();
        let mut row_min = Vec::with_capacity(n * (n + 1) / 2);
        for i in 0..n {
            let mut m = f64::INFINITY;
            for j in 0..=i {
                m = m.min(d(i, j));
                row_min.push(m);
            }
        }
        CoherencePlan { n, uniq, idx, row_min }
    }

    /// The packed distances (columns stacked), as the unblocked reference uses them.
    pub fn distances(&self) -> Vec<f64> {
        self.idx.iter().map(|&u| self.uniq[u as usize]).collect()
    }

    /// Fills `ap` (zeroed outside the envelope beforehand, see [`Self::clear`]) with the IEC
    /// coherence `exp(-a sqrt((f r / u)^2 + (b r)^2))` (`Coh2H`), coherences below [`COH_DROP`]
    /// set to zero, and returns the row envelope `first` and column envelope `last`.
    pub fn fill(&self, ap: &mut [f64], f: f64, u: f64, a: f64, b: f64) -> (Vec<usize>, Vec<usize>) {
        let n = self.n;
        // Beyond r_cut the coherence is below COH_DROP (it decreases with r); the margin keeps
        // every kept entry inside the envelope.
        let rate = a * ((f / u).powi(2) + b * b).sqrt();
        let r_cut = if rate > 0.0 { -COH_DROP.ln() / rate * (1.0 + 1e-9) } else { f64::INFINITY };
        let coh: Vec<f64> = self
            .uniq
            .iter()
            .map(|&r| {
                if r > r_cut {
                    0.0
                } else {
                    let c = (-a * ((f * r / u).powi(2) + (b * r).powi(2)).sqrt()).exp();
                    if c < COH_DROP { 0.0 } else { c }
                }
            })
            .collect();
        let mut first = Vec::with_capacity(n);
        let mut ro = 0;
        for i in 0..n {
            let row = &self.row_min[ro..ro + i + 1];
            first.push(row.partition_point(|&m| m > r_cut));
            ro += i + 1;
        }
        let last = column_envelope(&first);
        for j in 0..n {
            let s = col_start(n, j);
            for k in s..s + (last[j] - j) + 1 {
                ap[k] = coh[self.idx[k] as usize];
            }
        }
        (first, last)
    }

    /// Zeroes what [`Self::fill`] wrote for this `last`, so that the buffer can be reused.
    pub fn clear(&self, ap: &mut [f64], last: &[usize]) {
        for (j, &l) in last.iter().enumerate() {
            let s = col_start(self.n, j);
            ap[s..s + (l - j) + 1].fill(0.0);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(ny: usize, nz: usize, h: f64) -> (Vec<f64>, Vec<f64>) {
        let mut y = Vec::new();
        let mut z = Vec::new();
        for iz in 0..nz {
            for iy in 0..ny {
                y.push(iy as f64 * h);
                z.push(iz as f64 * h);
            }
        }
        // An off-grid hub point, as TurbSim appends.
        y.push(0.37 * h * ny as f64);
        z.push(0.61 * h * nz as f64);
        (y, z)
    }

    fn to_bits(v: &[f64]) -> Vec<u64> {
        v.iter().map(|x| x.to_bits()).collect()
    }

    #[test]
    fn pptrf_matches_dense_cholesky() {
        let n = 7;
        let pts: Vec<f64> = (0..n).map(|i| i as f64 * 3.0).collect();
        let mut ap = Vec::new();
        for j in 0..n {
            for i in j..n {
                ap.push((-0.3 * (pts[i] - pts[j]).abs()).exp());
            }
        }
        let full = nalgebra::DMatrix::from_fn(n, n, |i, j| (-0.3 * (pts[i] - pts[j]).abs()).exp());
        let l = full.cholesky().unwrap().l();
        pptrf_lower(&mut ap, n).unwrap();
        let mut k = 0;
        for j in 0..n {
            for i in j..n {
                assert!((ap[k] - l[(i, j)]).abs() < 1e-12);
                k += 1;
            }
        }
        let mut bad = vec![1.0, 2.0, 1.0];
        assert_eq!(pptrf_lower(&mut bad, 2), Err(2));
        let mut ws = Workspace::default();
        let mut bad = vec![1.0, 2.0, 1.0];
        assert_eq!(pptrf_envelope(&mut bad, 2, &[0, 0], &[1, 1], &mut ws), Err(2));
    }

    /// The blocked, envelope-aware factor equals the unblocked one bit for bit, on the same
    /// (dropped) matrix, at low frequencies (full envelope) and high ones (narrow).
    #[test]
    fn blocked_envelope_factor_is_the_unblocked_one_bit_for_bit() {
        for &(ny, nz, h) in &[(9usize, 11usize, 4.0), (13, 7, 2.5), (3, 2, 10.0)] {
            let (y, z) = grid(ny, nz, h);
            let plan = CoherencePlan::new(&y, &z);
            let n = plan.n;
            let mut ap = vec![0.0; n * (n + 1) / 2];
            let mut ws = Workspace::default();
            let mut narrow = false;
            for &f in &[0.001, 0.05, 0.3, 1.0, 3.0, 9.0] {
                let (first, last) = plan.fill(&mut ap, f, 12.0, 12.0, 0.12 / 340.2);
                narrow |= first.iter().enumerate().any(|(i, &fi)| fi > 0 && fi < i);
                let mut reference = ap.clone();
                pptrf_lower(&mut reference, n).unwrap();
                pptrf_envelope(&mut ap, n, &first, &last, &mut ws).unwrap();
                assert_eq!(to_bits(&ap), to_bits(&reference), "{ny}x{nz} at {f} Hz");
                // Nothing outside the envelope: clearing leaves an all-zero buffer.
                plan.clear(&mut ap, &last);
                assert!(ap.iter().all(|&x| x == 0.0));
            }
            assert!(narrow || n < 10);
        }
    }

    /// Dropping coherences below COH_DROP changes the factor by round-off only.
    #[test]
    fn dropping_tiny_coherences_is_round_off() {
        let (y, z) = grid(15, 15, 3.0);
        let plan = CoherencePlan::new(&y, &z);
        let n = plan.n;
        let dist = plan.distances();
        let (a, b, u) = (12.0, 0.12 / 340.2, 12.0);
        for &f in &[0.5, 2.0, 8.0] {
            let mut full: Vec<f64> = dist.iter().map(|&r| (-a * ((f * r / u).powi(2) + (b * r).powi(2)).sqrt()).exp()).collect();
            pptrf_lower(&mut full, n).unwrap();
            let mut ap = vec![0.0; n * (n + 1) / 2];
            let (first, last) = plan.fill(&mut ap, f, u, a, b);
            // At 0.5 Hz the envelope spans the 42 m grid; from 2 Hz it is narrow.
            assert!(f < 1.0 || first[n - 2] > 0, "{f} Hz: the envelope should be narrow");
            pptrf_envelope(&mut ap, n, &first, &last, &mut Workspace::default()).unwrap();
            let worst = full.iter().zip(&ap).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
            assert!(worst < 1e-17, "{f} Hz: {worst}");
        }
    }
}
