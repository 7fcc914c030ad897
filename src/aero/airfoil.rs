//! Airfoil table look-up: AeroDyn's CLCD (linear in angle of attack, then linear between tables
//! by MulTabLoc) and the Beddoes f-tables of BEDDAT.

use super::params::AirfoilSet;

/// NWTC LocateBin: 0 when `x < xs[0]`, `n` when `x >= xs[n-1]`, else the 1-based `i` with
/// `xs[i-1] <= x < xs[i]`.
#[inline]
pub fn locate_bin(x: f64, xs: &[f64]) -> usize {
    let n = xs.len();
    if x < xs[0] {
        0
    } else if x >= xs[n - 1] {
        n
    } else {
        xs.partition_point(|&v| v <= x)
    }
}

/// [`locate_bin`] hunting from the bin `hint` of a previous call (then set to the result): the
/// hint and its two neighbours are tried before the binary search. Same result as
/// [`locate_bin`] for any hint on a strictly increasing `xs` (Beddoes' angles of attack move
/// little between steps, so the hint almost always hits).
#[inline(always)]
pub fn locate_bin_hinted(x: f64, xs: &[f64], hint: &mut usize) -> usize {
    let n = xs.len();
    let i = if x < xs[0] {
        0
    } else if x >= xs[n - 1] {
        n
    } else if x.is_nan() {
        // locate_bin: neither end test holds and no entry is <= NaN.
        0
    } else {
        // Here n >= 2 and xs[0] <= x < xs[n-1], so the answer lies in 1..n.
        let h = (*hint).clamp(1, n - 1);
        if xs[h - 1] <= x {
            if x < xs[h] {
                h
            } else if h + 1 < n && x < xs[h + 1] {
                h + 1
            } else {
                xs.partition_point(|&v| v <= x)
            }
        } else if h >= 2 && xs[h - 2] <= x {
            h - 1
        } else {
            xs.partition_point(|&v| v <= x)
        }
    };
    *hint = i;
    i
}

/// NWTC MPi2Pi: the angle brought into (-pi, pi].
#[inline]
pub fn mpi2pi(a: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    // fmod returns |a| < 2 pi unchanged, so rem_euclid is then one compare: skip the call.
    let m = if a.abs() < two_pi {
        if a < 0.0 {
            a + two_pi
        } else {
            a
        }
    } else {
        a.rem_euclid(two_pi)
    };
    if m > std::f64::consts::PI {
        m - two_pi
    } else {
        m
    }
}

/// The bracketing pair (0-based lower index, upper index, weight of the upper) for a clamped
/// value, as CLCD/SEPAR compute them after clamping to the table ends.
#[inline]
pub fn bracket(x: f64, xs: &[f64]) -> (usize, usize, f64) {
    bracket_at(x, xs, locate_bin(x, xs))
}

/// [`bracket`] from the LocateBin result `i` already found (e.g. by a hinted search).
#[inline]
pub fn bracket_at(x: f64, xs: &[f64], i: usize) -> (usize, usize, f64) {
    let n = xs.len();
    if i == 0 {
        (0, 1, 0.0)
    } else if i == n {
        (n - 2, n - 1, 1.0)
    } else {
        let lo = i - 1;
        (lo, lo + 1, (x - xs[lo]) / (xs[lo + 1] - xs[lo]))
    }
}

/// The between-tables pair for MulTabLoc. AeroDyn clamps its (module-global) MulTabLoc to the
/// file's table range *in place*; `multab_loc` is that state.
#[inline]
pub fn table_bracket(set: &AirfoilSet, multab_loc: &mut f64) -> (usize, usize, f64) {
    let nt = set.num_tables();
    if nt <= 1 {
        return (0, 0, 0.0);
    }
    *multab_loc = multab_loc.max(set.table_id[0]).min(set.table_id[nt - 1]);
    bracket(*multab_loc, &set.table_id)
}

/// The Beddoes per-table constants interpolated between tables (BEDDOES and BEDINIT:
/// LocateBin with N = 0 or N = NTables taking the end table).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BeddoesConsts {
    pub cna: f64,
    pub aol: f64,
    pub cns: f64,
    pub cnsl: f64,
    pub aod: f64,
    pub cdo: f64,
}

/// An angle of attack outside the airfoil table (AeroDyn aborts).
#[derive(Debug, Clone, PartialEq)]
pub struct OutsideTable {
    pub alpha_deg: f64,
    pub foil: usize,
}

/// CLCD: lift, drag and moment coefficients at `alpha` (rad). Errors when alpha lies outside the
/// table (AeroDyn's ProgAbort); tables are validated to cover -180..180 deg so this only happens
/// with a non-finite angle.
#[inline(always)]
pub fn clcd(
    set: &AirfoilSet,
    foil: usize,
    alpha: f64,
    multab_loc: &mut f64,
) -> Result<(f64, f64, f64), OutsideTable> {
    let al = &set.alpha;
    let n = al.len();
    if !(alpha >= al[0] && alpha <= al[n - 1]) {
        return Err(OutsideTable { alpha_deg: alpha.to_degrees(), foil });
    }
    let (i0, i1, p1) = bracket(alpha, al);
    let lerp = |t: &Vec<f64>| t[i0] + p1 * (t[i1] - t[i0]);
    if set.num_tables() > 1 {
        let (t0, t1, p2) = table_bracket(set, multab_loc);
        let cl1 = lerp(&set.cl[t0]);
        let cd1 = lerp(&set.cd[t0]);
        let cm1 = lerp(&set.cm[t0]);
        let cl2 = lerp(&set.cl[t1]);
        let cd2 = lerp(&set.cd[t1]);
        let cm2 = lerp(&set.cm[t1]);
        Ok((cl1 + p2 * (cl2 - cl1), cd1 + p2 * (cd2 - cd1), cm1 + p2 * (cm2 - cm1)))
    } else {
        Ok((lerp(&set.cl[0]), lerp(&set.cd[0]), lerp(&set.cm[0])))
    }
}

/// BEDDAT's f-tables of one airfoil set, laid out for SEPAR's look-ups: per table and angle the
/// pair (FTB, FTBC) = (Cn/CNA, Cc/CNA) with the drag above CDO (1 where CNA is ~0), next to each
/// other because SEPAR reads both at the same bins; the moment coefficients; and the per-table
/// Beddoes constants (CNA, AOL, CNS, CNSL, AOD, CDO as one record per table).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FTables {
    /// Angles per table.
    na: usize,
    /// (FTB, FTBC) at `[table * na + i]`.
    f: Vec<[f64; 2]>,
    /// CM at `[table * na + i]`.
    cm: Vec<f64>,
    consts: Vec<BeddoesConsts>,
}

impl FTables {
    /// FTB(i, table).
    pub fn ftb(&self, table: usize, i: usize) -> f64 {
        self.f[table * self.na + i][0]
    }

    /// FTBC(i, table).
    pub fn ftbc(&self, table: usize, i: usize) -> f64 {
        self.f[table * self.na + i][1]
    }

    /// BEDDOES' per-call set-up in one pass: MulTabLoc clamped in place, the Beddoes constants
    /// interpolated between tables (LocateBin with N = 0 or N = NTables taking the end table)
    /// and, with several tables, the pair of [`table_bracket`] (one LocateBin instead of two).
    #[inline(always)]
    pub fn consts_and_tables(&self, set: &AirfoilSet, multab_loc: &mut f64) -> (BeddoesConsts, Option<(usize, usize, f64)>) {
        let nt = set.num_tables();
        if nt <= 1 {
            return (self.consts[0], None);
        }
        let t = &set.table_id;
        *multab_loc = multab_loc.max(t[0]).min(t[nt - 1]);
        let m = *multab_loc;
        let n = locate_bin(m, t);
        if n == 0 {
            (self.consts[0], Some((0, 1, 0.0)))
        } else if n == nt {
            (self.consts[nt - 1], Some((nt - 2, nt - 1, 1.0)))
        } else {
            let (a, b) = (self.consts[n - 1], self.consts[n]);
            let p = (m - t[n - 1]) / (t[n] - t[n - 1]);
            let l = |x: f64, y: f64| x + p * (y - x);
            let k = BeddoesConsts {
                cna: l(a.cna, b.cna),
                aol: l(a.aol, b.aol),
                cns: l(a.cns, b.cns),
                cnsl: l(a.cnsl, b.cnsl),
                aod: l(a.aod, b.aod),
                cdo: l(a.cdo, b.cdo),
            };
            (k, Some((n - 1, n, p)))
        }
    }

    /// (FTB, FTBC) of table `t` between bins `i1` and `i1p1` (BEDINIT/SEPAR's angle
    /// interpolation; a method, not a closure, so that it is inlined into its callers).
    #[inline(always)]
    fn f_in_table(&self, t: usize, i1: usize, i1p1: usize, p1: f64) -> [f64; 2] {
        let (lo, hi) = (self.f[t * self.na + i1], self.f[t * self.na + i1p1]);
        [lo[0] - (lo[0] - hi[0]) * p1, lo[1] - (lo[1] - hi[1]) * p1]
    }

    /// CM of table `t` between bins `j1` and `j1p1` (SEPAR's angle interpolation).
    #[inline(always)]
    fn cm_in_table(&self, t: usize, j1: usize, j1p1: usize, q1: f64) -> f64 {
        let (lo, hi) = (self.cm[t * self.na + j1], self.cm[t * self.na + j1p1]);
        lo - (lo - hi) * q1
    }

    /// (FTB, FTBC) at the angle between bins `i1` and `i1p1` (`p1` measured from `i1`),
    /// interpolated between tables as BEDINIT/SEPAR do.
    #[inline(always)]
    pub fn f_at(&self, i1: usize, i1p1: usize, p1: f64, tabs: Option<(usize, usize, f64)>) -> (f64, f64) {
        match tabs {
            Some((t0, t1, p2)) => {
                let b = self.f_in_table(t1, i1, i1p1, p1);
                let a = self.f_in_table(t0, i1, i1p1, p1);
                (a[0] + p2 * (b[0] - a[0]), a[1] + p2 * (b[1] - a[1]))
            }
            None => {
                let a = self.f_in_table(0, i1, i1p1, p1);
                (a[0], a[1])
            }
        }
    }

    /// SEPAR's moment coefficient between bins `j1` and `j1p1` (`q1` from `j1`), between tables.
    #[inline(always)]
    pub fn cm_at(&self, j1: usize, j1p1: usize, q1: f64, tabs: Option<(usize, usize, f64)>) -> f64 {
        match tabs {
            Some((t0, t1, p2)) => {
                let b = self.cm_in_table(t1, j1, j1p1, q1);
                let a = self.cm_in_table(t0, j1, j1p1, q1);
                a + p2 * (b - a)
            }
            None => self.cm_in_table(0, j1, j1p1, q1),
        }
    }
}

/// BEDDAT: the f-tables, moment table and constants of a (validated) airfoil set.
pub fn beddoes_ftables(set: &AirfoilSet) -> FTables {
    let nt = set.num_tables();
    let na = set.alpha.len();
    let mut f = vec![[0.0; 2]; nt * na];
    let mut cm = vec![0.0; nt * na];
    for k in 0..nt {
        for (i, &a) in set.alpha.iter().enumerate() {
            let (sa, ca) = a.sin_cos();
            let cn = set.cl[k][i] * ca + (set.cd[k][i] - set.cdo[k]) * sa;
            let cc = set.cl[k][i] * sa - (set.cd[k][i] - set.cdo[k]) * ca;
            f[k * na + i] = if set.cna[k].abs() > 1e-6 { [cn / set.cna[k], cc / set.cna[k]] } else { [1.0, 1.0] };
            cm[k * na + i] = set.cm[k][i];
        }
    }
    let consts = (0..nt)
        .map(|k| BeddoesConsts {
            cna: set.cna[k],
            aol: set.aol[k],
            cns: set.cns[k],
            cnsl: set.cnsl[k],
            aod: set.aod[k],
            cdo: set.cdo[k],
        })
        .collect();
    FTables { na, f, cm, consts }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The oracle for FTables::consts_and_tables: BEDDOES's per-table constants read straight
    /// from the set, as the Fortran does on every call.
    fn beddoes_consts(set: &AirfoilSet, multab_loc: &mut f64) -> BeddoesConsts {
        let nt = set.num_tables();
        let at = |i: usize| BeddoesConsts {
            cna: set.cna[i],
            aol: set.aol[i],
            cns: set.cns[i],
            cnsl: set.cnsl[i],
            aod: set.aod[i],
            cdo: set.cdo[i],
        };
        if nt <= 1 {
            return at(0);
        }
        *multab_loc = multab_loc.max(set.table_id[0]).min(set.table_id[nt - 1]);
        let n = locate_bin(*multab_loc, &set.table_id);
        if n == 0 {
            at(0)
        } else if n == nt {
            at(nt - 1)
        } else {
            let (a, b) = (at(n - 1), at(n));
            let p = (*multab_loc - set.table_id[n - 1]) / (set.table_id[n] - set.table_id[n - 1]);
            let l = |x: f64, y: f64| x + p * (y - x);
            BeddoesConsts {
                cna: l(a.cna, b.cna),
                aol: l(a.aol, b.aol),
                cns: l(a.cns, b.cns),
                cnsl: l(a.cnsl, b.cnsl),
                aod: l(a.aod, b.aod),
                cdo: l(a.cdo, b.cdo),
            }
        }
    }


    pub(crate) fn flat_plate() -> AirfoilSet {
        // A thin-airfoil-like table: cl = 2 pi sin a cos a, cd = 0.01 + 2 sin^2 a, cm = -0.05 sin a.
        let alpha: Vec<f64> = (-180..=180).step_by(5).map(|d| (d as f64).to_radians()).collect();
        let cl = alpha.iter().map(|a| 2.0 * std::f64::consts::PI * a.sin() * a.cos()).collect();
        let cd = alpha.iter().map(|a| 0.01 + 2.0 * a.sin().powi(2)).collect();
        let cm = alpha.iter().map(|a| -0.05 * a.sin()).collect();
        AirfoilSet {
            name: "plate".into(),
            table_id: vec![0.0],
            alpha,
            cl: vec![cl],
            cd: vec![cd],
            cm: vec![cm],
            aol: vec![0.0],
            cna: vec![2.0 * std::f64::consts::PI],
            cns: vec![1.5],
            cnsl: vec![-1.5],
            aod: vec![0.0],
            cdo: vec![0.01],
        }
    }

    #[test]
    fn clcd_hits_table_points_and_interpolates() {
        let s = flat_plate();
        let mut m = 0.0;
        let a = 10f64.to_radians();
        let (cl, cd, cm) = clcd(&s, 0, a, &mut m).unwrap();
        let i = s.alpha.iter().position(|&x| (x - a).abs() < 1e-12).unwrap();
        assert!((cl - s.cl[0][i]).abs() < 1e-12 && (cd - s.cd[0][i]).abs() < 1e-12);
        assert!((cm - s.cm[0][i]).abs() < 1e-12);
        let (cl, _, _) = clcd(&s, 0, 12.5f64.to_radians(), &mut m).unwrap();
        assert!((cl - 0.5 * (s.cl[0][i] + s.cl[0][i + 1])).abs() < 1e-12);
        assert!(clcd(&s, 0, f64::NAN, &mut m).is_err());
    }

    #[test]
    fn clcd_between_tables() {
        let mut s = flat_plate();
        s.table_id = vec![1.0, 3.0];
        let cl2: Vec<f64> = s.cl[0].iter().map(|c| 2.0 * c).collect();
        s.cl.push(cl2);
        s.cd.push(s.cd[0].clone());
        s.cm.push(s.cm[0].clone());
        let a = 10f64.to_radians();
        let mut m = 2.5;
        let (cl, _, _) = clcd(&s, 0, a, &mut m).unwrap();
        let i = s.alpha.iter().position(|&x| (x - a).abs() < 1e-12).unwrap();
        assert!((cl - 1.75 * s.cl[0][i]).abs() < 1e-12);
        // MulTabLoc below the range is clamped in place, as AeroDyn's global is.
        let mut m = -4.0;
        let (cl, _, _) = clcd(&s, 0, a, &mut m).unwrap();
        assert_eq!(m, 1.0);
        assert!((cl - s.cl[0][i]).abs() < 1e-12);
    }

    /// A small LCG: uniform in [0, 1).
    fn lcg(s: &mut u64) -> f64 {
        *s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (*s >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn hinted_locate_equals_locate_bin() {
        let mut s = 7u64;
        for n in [2usize, 3, 5, 17, 64] {
            for _ in 0..40 {
                let mut xs = vec![-3.0 + lcg(&mut s)];
                for _ in 1..n {
                    let last = *xs.last().unwrap();
                    xs.push(last + 0.01 + lcg(&mut s));
                }
                let (lo, hi) = (xs[0], xs[n - 1]);
                let mut probes: Vec<f64> = xs.clone();
                probes.extend([lo - 1.0, hi + 1.0, f64::NAN, f64::INFINITY, f64::NEG_INFINITY, -0.0, 0.0]);
                probes.extend(xs.iter().map(|&x| x - 1e-12));
                probes.extend((0..200).map(|_| lo - 0.5 + (hi - lo + 1.0) * lcg(&mut s)));
                let mut hint = 0usize;
                for &x in &probes {
                    let want = locate_bin(x, &xs);
                    for mut h in [hint, 0, 1, want, want.saturating_sub(1), want + 1, n - 1, n, n + 3, usize::MAX] {
                        assert_eq!(locate_bin_hinted(x, &xs, &mut h), want, "x = {x}, xs = {xs:?}");
                        assert_eq!(h, want);
                    }
                    // The running hint, as an element uses it.
                    assert_eq!(locate_bin_hinted(x, &xs, &mut hint), want);
                }
            }
        }
    }

    #[test]
    fn mpi2pi_matches_rem_euclid() {
        let reference = |a: f64| {
            let two_pi = 2.0 * std::f64::consts::PI;
            let m = a.rem_euclid(two_pi);
            if m > std::f64::consts::PI {
                m - two_pi
            } else {
                m
            }
        };
        let two_pi = 2.0 * std::f64::consts::PI;
        let mut s = 11u64;
        let mut probes = vec![0.0, -0.0, two_pi, -two_pi, std::f64::consts::PI, -std::f64::consts::PI, 1e300, -1e-300];
        probes.extend([two_pi.next_down(), (-two_pi).next_up(), f64::INFINITY]);
        probes.extend((0..2000).map(|_| (lcg(&mut s) - 0.5) * 30.0));
        for a in probes {
            assert_eq!(mpi2pi(a).to_bits(), reference(a).to_bits(), "a = {a}");
        }
        assert!(mpi2pi(f64::NAN).is_nan());
    }

    #[test]
    fn ftables_match_beddoes_consts_and_table_bracket() {
        let mut set = flat_plate();
        set.table_id = vec![0.5, 1.0, 2.5];
        for k in 1..3 {
            let f = 1.0 + 0.3 * k as f64;
            set.cl.push(set.cl[0].iter().map(|c| f * c).collect());
            set.cd.push(set.cd[0].iter().map(|c| c + 0.01 * k as f64).collect());
            set.cm.push(set.cm[0].iter().map(|c| f * c).collect());
            set.aol.push(0.01 * k as f64);
            set.cna.push(set.cna[0] * f);
            set.cns.push(1.5 + 0.1 * k as f64);
            set.cnsl.push(-1.5 - 0.1 * k as f64);
            set.aod.push(0.0);
            set.cdo.push(0.01 + 0.002 * k as f64);
        }
        let ft = beddoes_ftables(&set);
        let na = set.alpha.len();
        let mut s = 3u64;
        let mut locs = vec![0.0, 0.5, 1.0, 2.5, 3.0, -1.0];
        locs.extend((0..100).map(|_| 3.0 * lcg(&mut s)));
        for m0 in locs {
            let (mut m1, mut m2) = (m0, m0);
            let (k, tabs) = ft.consts_and_tables(&set, &mut m1);
            assert_eq!(k, beddoes_consts(&set, &mut m2));
            assert_eq!(tabs, Some(table_bracket(&set, &mut m2)));
            assert_eq!(m1.to_bits(), m2.to_bits());
            let (t0, t1, p2) = tabs.unwrap();
            let i1 = (lcg(&mut s) * (na - 1) as f64) as usize;
            let p1 = lcg(&mut s);
            let (f, fc) = ft.f_at(i1, i1 + 1, p1, tabs);
            let ftb = |t: usize, i: usize| ft.ftb(t, i);
            let lin = |g: &dyn Fn(usize, usize) -> f64, t: usize| g(t, i1) - (g(t, i1) - g(t, i1 + 1)) * p1;
            let (a, b) = (lin(&ftb, t0), lin(&ftb, t1));
            assert_eq!(f.to_bits(), (a + p2 * (b - a)).to_bits());
            let ftbc = |t: usize, i: usize| ft.ftbc(t, i);
            let (a, b) = (lin(&ftbc, t0), lin(&ftbc, t1));
            assert_eq!(fc.to_bits(), (a + p2 * (b - a)).to_bits());
            let cm = |t: usize, i: usize| set.cm[t][i];
            let (a, b) = (lin(&cm, t0), lin(&cm, t1));
            assert_eq!(ft.cm_at(i1, i1 + 1, p1, tabs).to_bits(), (a + p2 * (b - a)).to_bits());
        }
        // One table: no MulTabLoc clamp, table 0 throughout.
        let one = beddoes_ftables(&flat_plate());
        let mut m = 7.0;
        assert_eq!(one.consts_and_tables(&flat_plate(), &mut m), (beddoes_consts(&flat_plate(), &mut 7.0), None));
        assert_eq!(m, 7.0);
        assert_eq!(one.cm_at(3, 4, 0.25, None), flat_plate().cm[0][3] - (flat_plate().cm[0][3] - flat_plate().cm[0][4]) * 0.25);
    }

    #[test]
    fn mpi2pi_and_locate() {
        assert!((mpi2pi(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((mpi2pi(-0.5) + 0.5).abs() < 1e-15);
        let xs = [0.0, 1.0, 2.0];
        assert_eq!(locate_bin(-1.0, &xs), 0);
        assert_eq!(locate_bin(0.0, &xs), 1);
        assert_eq!(locate_bin(1.5, &xs), 2);
        assert_eq!(locate_bin(2.0, &xs), 3);
    }
}
