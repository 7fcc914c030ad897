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

/// NWTC MPi2Pi: the angle brought into (-pi, pi].
#[inline]
pub fn mpi2pi(a: f64) -> f64 {
    let two_pi = 2.0 * std::f64::consts::PI;
    let m = a.rem_euclid(two_pi);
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
    let n = xs.len();
    let i = locate_bin(x, xs);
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
#[derive(Debug, Clone, Copy, Default)]
pub struct BeddoesConsts {
    pub cna: f64,
    pub aol: f64,
    pub cns: f64,
    pub cnsl: f64,
    pub aod: f64,
    pub cdo: f64,
}

pub fn beddoes_consts(set: &AirfoilSet, multab_loc: &mut f64) -> BeddoesConsts {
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

/// An angle of attack outside the airfoil table (AeroDyn aborts).
#[derive(Debug, Clone, PartialEq)]
pub struct OutsideTable {
    pub alpha_deg: f64,
    pub foil: usize,
}

/// CLCD: lift, drag and moment coefficients at `alpha` (rad). Errors when alpha lies outside the
/// table (AeroDyn's ProgAbort); tables are validated to cover -180..180 deg so this only happens
/// with a non-finite angle.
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

/// BEDDAT's f-tables of one airfoil set: `ftb[table][i]` = Cn/CNA and `ftbc[table][i]` = Cc/CNA
/// with the drag above CDO (1 where CNA is ~0).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FTables {
    pub ftb: Vec<Vec<f64>>,
    pub ftbc: Vec<Vec<f64>>,
}

pub fn beddoes_ftables(set: &AirfoilSet) -> FTables {
    let nt = set.num_tables();
    let mut ftb = vec![vec![0.0; set.alpha.len()]; nt];
    let mut ftbc = ftb.clone();
    for k in 0..nt {
        for (i, &a) in set.alpha.iter().enumerate() {
            let (sa, ca) = a.sin_cos();
            let cn = set.cl[k][i] * ca + (set.cd[k][i] - set.cdo[k]) * sa;
            let cc = set.cl[k][i] * sa - (set.cd[k][i] - set.cdo[k]) * ca;
            if set.cna[k].abs() > 1e-6 {
                ftb[k][i] = cn / set.cna[k];
                ftbc[k][i] = cc / set.cna[k];
            } else {
                ftb[k][i] = 1.0;
                ftbc[k][i] = 1.0;
            }
        }
    }
    FTables { ftb, ftbc }
}

#[cfg(test)]
mod tests {
    use super::*;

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
