//! Tapered space-frame element matrices in the element's principal axes (Larwood 2009,
//! eqs. 2.24-2.31, 2.45-2.58, 3.11-3.12; appendix A lists the closed forms).
//!
//! Every matrix is the integral of its defining integrand (eqs. 2.24, 2.31) evaluated with
//! 5-point Gauss-Legendre quadrature. The integrands are polynomials of degree at most 7
//! (a linear property times two cubic Hermite functions, or the cubic axial force of eq. 2.46
//! times two quadratic slopes), so the quadrature is exact; tests compare entries with the
//! closed forms of appendix A and check symmetry, rigid-body and patch properties.
//!
//! Local degrees of freedom, Fig. 2.5 order, per node: `u, v, w, θx, θy, θz` (node 1 then
//! node 2). `u` is along the principal flap axis x, `v` along the edge axis y, `w` along the
//! element axis z. Right-handed rotations give `θy = du/ds` and `θx = -dv/ds`.

use nalgebra::{SMatrix, SVector};

pub type Mat12 = SMatrix<f64, 12, 12>;
pub type Vec12 = SVector<f64, 12>;
pub type Mat3 = SMatrix<f64, 3, 3>;
pub type Vec3 = SVector<f64, 3>;

/// Distributed properties at one end of an element (SI or any consistent units).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Section {
    /// Lineal mass density ρA (kg/m): BMassDen.
    pub mass: f64,
    /// Bending stiffness about the principal y axis, displacement u (flap): FlpStff.
    pub ei_flap: f64,
    /// Bending stiffness about the principal x axis, displacement v (edge): EdgStff.
    pub ei_edge: f64,
    /// Extensional stiffness EA: EAStff.
    pub ea: f64,
    /// Torsional stiffness GJ: GJStff.
    pub gj: f64,
    /// Polar mass moment of inertia per unit length J' (kg m): FlpIner + EdgIner.
    pub polar: f64,
}

impl Section {
    /// Linear interpolation between two sections (eqs. 2.45, 2.52-2.55).
    pub fn lerp(a: &Section, b: &Section, t: f64) -> Section {
        let f = |x: f64, y: f64| x + (y - x) * t;
        Section {
            mass: f(a.mass, b.mass),
            ei_flap: f(a.ei_flap, b.ei_flap),
            ei_edge: f(a.ei_edge, b.ei_edge),
            ea: f(a.ea, b.ea),
            gj: f(a.gj, b.gj),
            polar: f(a.polar, b.polar),
        }
    }
}

/// 5-point Gauss-Legendre abscissae on [0, 1] and weights (summing to 1).
const GAUSS5: [(f64, f64); 5] = [
    (0.046_910_077_030_668_0, 0.118_463_442_528_094_5),
    (0.230_765_344_947_158_5, 0.239_314_335_249_683_2),
    (0.5, 0.284_444_444_444_444_4),
    (0.769_234_655_052_841_5, 0.239_314_335_249_683_2),
    (0.953_089_922_969_332_0, 0.118_463_442_528_094_5),
];

/// Cubic Hermite functions (eqs. 2.56-2.57) and their first two derivatives with respect to s,
/// at ξ = s/l: `[H1, H2, H3, H4]` for (value at 1, slope at 1, value at 2, slope at 2).
fn hermite(xi: f64, l: f64) -> ([f64; 4], [f64; 4], [f64; 4]) {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    let h = [1.0 - 3.0 * x2 + 2.0 * x3, l * (xi - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3, l * (x3 - x2)];
    let d1 = [
        (-6.0 * xi + 6.0 * x2) / l,
        1.0 - 4.0 * xi + 3.0 * x2,
        (6.0 * xi - 6.0 * x2) / l,
        3.0 * x2 - 2.0 * xi,
    ];
    let d2 = [
        (-6.0 + 12.0 * xi) / (l * l),
        (-4.0 + 6.0 * xi) / l,
        (6.0 - 12.0 * xi) / (l * l),
        (6.0 * xi - 2.0) / l,
    ];
    (h, d1, d2)
}

/// Interpolation rows at ξ: the displacement field `[u, v, w]` = N q (eq. 2.17), the twist
/// `θz` = Nθ q, and the derivatives needed by the strain energy (eq. 2.13).
struct Shape {
    /// Rows of [N] for u, v, w (eq. 2.18).
    n: [Vec12; 3],
    /// Twist interpolation (linear, as N3).
    n_twist: Vec12,
    /// du/ds, dv/ds.
    slope: [Vec12; 2],
    /// d²u/ds², d²v/ds².
    curv: [Vec12; 2],
    /// dw/ds and dθz/ds.
    d_axial: Vec12,
    d_twist: Vec12,
}

fn shape(xi: f64, l: f64) -> Shape {
    let (h, d1, d2) = hermite(xi, l);
    let mut s = Shape {
        n: [Vec12::zeros(); 3],
        n_twist: Vec12::zeros(),
        slope: [Vec12::zeros(); 2],
        curv: [Vec12::zeros(); 2],
        d_axial: Vec12::zeros(),
        d_twist: Vec12::zeros(),
    };
    // u-plane: [u1, θy1, u2, θy2] at DOFs 0, 4, 6, 10 with θy = +u'.
    // v-plane: [v1, θx1, v2, θx2] at DOFs 1, 3, 7, 9 with θx = -v'.
    let u_dofs = [0, 4, 6, 10];
    let v_dofs = [1, 3, 7, 9];
    let v_sign = [1.0, -1.0, 1.0, -1.0];
    for k in 0..4 {
        s.n[0][u_dofs[k]] = h[k];
        s.slope[0][u_dofs[k]] = d1[k];
        s.curv[0][u_dofs[k]] = d2[k];
        s.n[1][v_dofs[k]] = v_sign[k] * h[k];
        s.slope[1][v_dofs[k]] = v_sign[k] * d1[k];
        s.curv[1][v_dofs[k]] = v_sign[k] * d2[k];
    }
    // Axial w (eq. 2.58) and twist θz: linear.
    s.n[2][2] = 1.0 - xi;
    s.n[2][8] = xi;
    s.d_axial[2] = -1.0 / l;
    s.d_axial[8] = 1.0 / l;
    s.n_twist[5] = 1.0 - xi;
    s.n_twist[11] = xi;
    s.d_twist[5] = -1.0 / l;
    s.d_twist[11] = 1.0 / l;
    s
}

/// Σ_k N_i^T A_ik N_k for the 3x3 matrix A acting on the displacement rows.
fn sandwich(n: &[Vec12; 3], a: &Mat3) -> Mat12 {
    let mut out = Mat12::zeros();
    for i in 0..3 {
        for k in 0..3 {
            if a[(i, k)] != 0.0 {
                out += n[i] * n[k].transpose() * a[(i, k)];
            }
        }
    }
    out
}

/// Consistent mass matrix (eq. 2.24 [M_e] with [m] of eq. 2.25) plus the torsional inertia
/// J' (eq. 2.55) on the twist DOFs (appendix A.1, M6,6 ... M12,12).
pub fn mass(l: f64, a: &Section, b: &Section) -> Mat12 {
    let mut m = Mat12::zeros();
    for &(xi, w) in &GAUSS5 {
        let p = Section::lerp(a, b, xi);
        let s = shape(xi, l);
        let wl = w * l;
        for r in &s.n {
            m += r * r.transpose() * (p.mass * wl);
        }
        m += s.n_twist * s.n_twist.transpose() * (p.polar * wl);
    }
    m
}

/// The elastic stiffness (eqs. 2.29-2.31) split by the energy it stores:
/// `[flap (EIy, u''), edge (EIx, v''), axial (EA), torsion (GJ)]`. Their sum is [K_ee].
pub fn elastic_parts(l: f64, a: &Section, b: &Section) -> [Mat12; 4] {
    let mut k = [Mat12::zeros(); 4];
    for &(xi, w) in &GAUSS5 {
        let p = Section::lerp(a, b, xi);
        let s = shape(xi, l);
        let wl = w * l;
        k[0] += s.curv[0] * s.curv[0].transpose() * (p.ei_flap * wl);
        k[1] += s.curv[1] * s.curv[1].transpose() * (p.ei_edge * wl);
        k[2] += s.d_axial * s.d_axial.transpose() * (p.ea * wl);
        k[3] += s.d_twist * s.d_twist.transpose() * (p.gj * wl);
    }
    k
}

/// Elastic stiffness [K_ee] (eq. 2.30, appendix A.2).
pub fn elastic(l: f64, a: &Section, b: &Section) -> Mat12 {
    let [f, e, x, t] = elastic_parts(l, a, b);
    f + e + x + t
}

/// Axial force along the element, eq. 2.46: `F(s) = F0 - c s - d s²/2 - e s³/3`, with the
/// coefficients of eq. 2.47 from the centrifugal load per unit length `μ(s)(a + b s)`
/// (eqs. 2.40-2.42, 2.45).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AxialForce {
    pub f0: f64,
    pub c: f64,
    pub d: f64,
    pub e: f64,
}

impl AxialForce {
    /// Eq. 2.47 from the inboard axial force `f0`, the load coefficients `a`, `b`
    /// (eqs. 2.41-2.42) and the end densities μ0, μl over length l.
    pub fn new(f0: f64, a: f64, b: f64, mu0: f64, mul: f64, l: f64) -> Self {
        AxialForce {
            f0,
            c: mu0 * a,
            d: ((mul - mu0) * a + mu0 * b * l) / l,
            e: (mul - mu0) * b / l,
        }
    }

    /// A constant axial force (the axial-reduction matrix is the one for F = 1).
    pub fn constant(f0: f64) -> Self {
        AxialForce { f0, c: 0.0, d: 0.0, e: 0.0 }
    }

    /// F(s), eq. 2.46.
    pub fn at(&self, s: f64) -> f64 {
        self.f0 - self.c * s - self.d * s * s / 2.0 - self.e * s * s * s / 3.0
    }
}

/// Axial-force (centrifugal) stiffness [K_ge] (eqs. 2.30-2.31, appendix A.5):
/// ∫ F(s) (N1'^T N1' + N2'^T N2') ds.
pub fn axial_force_stiffness(l: f64, f: &AxialForce) -> Mat12 {
    let mut k = Mat12::zeros();
    for &(xi, w) in &GAUSS5 {
        let s = shape(xi, l);
        let fw = f.at(xi * l) * w * l;
        k += (s.slope[0] * s.slope[0].transpose() + s.slope[1] * s.slope[1].transpose()) * fw;
    }
    k
}

/// Axial-reduction matrix [K_AxRede] (eqs. 3.11-3.12, appendix A.6): the shortening of the
/// element projection is ½ qᵀ K q.
pub fn axial_reduction(l: f64) -> Mat12 {
    axial_force_stiffness(l, &AxialForce::constant(1.0))
}

/// Spin-stiffness (spin-softening) matrix [K_Ωe] (eqs. 2.24-2.26) for the matrix
/// `rs = [R][Ω]ᵀ[Ω][R]ᵀ` (the local image of Ω²I - ωωᵀ; entries Ω²a_ij of eq. 2.26).
pub fn spin_stiffness(l: f64, a: &Section, b: &Section, rs: &Mat3) -> Mat12 {
    let mut k = Mat12::zeros();
    for &(xi, w) in &GAUSS5 {
        let mu = a.mass + (b.mass - a.mass) * xi;
        let s = shape(xi, l);
        k += sandwich(&s.n, rs) * (mu * w * l);
    }
    k
}

/// Gyroscopic matrix [G_e] (eqs. 2.24-2.25, 2.27) for `rw = [R][Ω][R]ᵀ` (skew). The equation
/// of motion carries 2[G] (eq. 2.51).
pub fn gyroscopic(l: f64, a: &Section, b: &Section, rw: &Mat3) -> Mat12 {
    let mut g = Mat12::zeros();
    for &(xi, w) in &GAUSS5 {
        let mu = a.mass + (b.mass - a.mass) * xi;
        let s = shape(xi, l);
        g += sandwich(&s.n, rw) * (mu * w * l);
    }
    g
}

/// Consistent load vector of a distributed force per unit mass whose local components vary
/// linearly along the element: `acc(ξ) = acc0 + ξ·dacc` (local axes). Used for the
/// centrifugal load {F_e} of eq. 2.24 (the acceleration Ω²r_⊥ is linear in s) and gravity.
pub fn mass_load(l: f64, a: &Section, b: &Section, acc0: &Vec3, dacc: &Vec3) -> Vec12 {
    let mut f = Vec12::zeros();
    for &(xi, w) in &GAUSS5 {
        let mu = a.mass + (b.mass - a.mass) * xi;
        let s = shape(xi, l);
        let acc = acc0 + dacc * xi;
        for i in 0..3 {
            f += s.n[i] * (acc[i] * mu * w * l);
        }
    }
    f
}

/// Displacement field (u, v, w) and twist at ξ for element DOFs q (local).
pub fn interpolate(l: f64, q: &Vec12, xi: f64) -> [f64; 4] {
    let s = shape(xi, l);
    [s.n[0].dot(q), s.n[1].dot(q), s.n[2].dot(q), s.n_twist.dot(q)]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sec(mass: f64, ei: f64) -> Section {
        Section { mass, ei_flap: ei, ei_edge: 2.0 * ei, ea: 30.0 * ei, gj: 0.7 * ei, polar: 0.1 * mass }
    }

    fn close(a: f64, b: f64, tol: f64) -> bool {
        (a - b).abs() <= tol * (1.0 + b.abs())
    }

    #[test]
    fn mass_matches_appendix_a1() {
        let (l, r0, rl) = (1.7, 3.0, 1.2);
        let (a, b) = (sec(r0, 1.0), sec(rl, 1.0));
        let m = mass(l, &a, &b);
        // Appendix A.1 entries (signs from the Fig. 2.5 conventions: θx = -v').
        assert!(close(m[(0, 0)], l / 35.0 * (10.0 * r0 + 3.0 * rl), 1e-12));
        assert!(close(m[(0, 4)], l * l / 420.0 * (15.0 * r0 + 7.0 * rl), 1e-12));
        assert!(close(m[(0, 6)], 9.0 * l / 140.0 * (r0 + rl), 1e-12));
        assert!(close(m[(0, 10)], -l * l / 420.0 * (7.0 * r0 + 6.0 * rl), 1e-12));
        assert!(close(m[(1, 3)], -l * l / 420.0 * (15.0 * r0 + 7.0 * rl), 1e-12));
        assert!(close(m[(2, 2)], l / 12.0 * (3.0 * r0 + rl), 1e-12));
        assert!(close(m[(8, 8)], l / 4.0 * (r0 / 3.0 + rl), 1e-12));
        assert!(close(m[(4, 4)], l.powi(3) / 840.0 * (5.0 * r0 + 3.0 * rl), 1e-12));
        assert!(close(m[(4, 10)], -l.powi(3) / 280.0 * (r0 + rl), 1e-12));
        assert!(close(m[(6, 6)], l / 35.0 * (3.0 * r0 + 10.0 * rl), 1e-12));
        assert!(close(m[(5, 5)], l / 12.0 * (3.0 * 0.1 * r0 + 0.1 * rl), 1e-12));
        // Total mass from any translation direction.
        let mut t = Vec12::zeros();
        t[0] = 1.0;
        t[6] = 1.0;
        assert!(close((t.transpose() * m * t)[0], l * (r0 + rl) / 2.0, 1e-12));
    }

    #[test]
    fn elastic_matches_appendix_a2() {
        let l = 2.3;
        let (a, b) = (sec(1.0, 5.0), sec(1.0, 2.0));
        let k = elastic(l, &a, &b);
        let (e0, el) = (5.0, 2.0);
        assert!(close(k[(0, 0)], 6.0 / l.powi(3) * (e0 + el), 1e-12));
        assert!(close(k[(0, 4)], 2.0 / (l * l) * (2.0 * e0 + el), 1e-12));
        assert!(close(k[(0, 10)], 2.0 / (l * l) * (e0 + 2.0 * el), 1e-12));
        assert!(close(k[(4, 4)], (3.0 * e0 + el) / l, 1e-12));
        assert!(close(k[(4, 10)], (e0 + el) / l, 1e-12));
        assert!(close(k[(10, 10)], (e0 + 3.0 * el) / l, 1e-12));
        assert!(close(k[(1, 1)], 6.0 / l.powi(3) * 2.0 * (e0 + el), 1e-12));
        assert!(close(k[(2, 2)], 30.0 * (e0 + el) / (2.0 * l), 1e-12));
        assert!(close(k[(5, 11)], -0.7 * (e0 + el) / (2.0 * l), 1e-12));
    }

    #[test]
    fn axial_force_matches_appendix_a5() {
        let l = 1.9;
        let f = AxialForce { f0: 7.0, c: 1.3, d: 0.6, e: 0.25 };
        let k = axial_force_stiffness(l, &f);
        let entry = |c0: f64, cc: f64, cd: f64, ce: f64| {
            c0 * f.f0 / (30.0 * l) - cc * f.c / 60.0 - cd * f.d * l / 420.0 - ce * f.e * l * l / 2520.0
        };
        assert!(close(k[(0, 0)], entry(36.0, 36.0, 72.0, 180.0), 1e-12));
        assert!(close(k[(0, 4)], entry(3.0 * l, 6.0 * l, 15.0 * l, 42.0 * l), 1e-12));
        assert!(close(k[(0, 10)], entry(3.0 * l, 0.0, -6.0 * l, -30.0 * l), 1e-12));
        assert!(close(k[(4, 4)], entry(4.0 * l * l, 2.0 * l * l, 4.0 * l * l, 11.0 * l * l), 1e-12));
        assert!(close(k[(4, 10)], entry(-l * l, -l * l, -3.0 * l * l, -11.0 * l * l), 1e-12));
        assert!(close(k[(10, 10)], entry(4.0 * l * l, 6.0 * l * l, 18.0 * l * l, 65.0 * l * l), 1e-12));
        // Axial reduction = unit axial force (appendix A.6).
        let r = axial_reduction(l);
        assert!(close(r[(0, 0)], 36.0 / (30.0 * l), 1e-12));
        assert!(close(r[(4, 4)], 4.0 * l * l / (30.0 * l), 1e-12));
        assert!(close(r[(3, 9)], -l * l / (30.0 * l), 1e-12));
        assert_eq!(r[(2, 2)], 0.0);
    }

    #[test]
    fn symmetry_and_rigid_body() {
        let l = 1.3;
        let (a, b) = (sec(2.0, 3.0), sec(0.5, 1.0));
        let m = mass(l, &a, &b);
        let k = elastic(l, &a, &b);
        let kg = axial_force_stiffness(l, &AxialForce::new(5.0, 0.3, 0.2, 2.0, 0.5, l));
        let rs = Mat3::new(0.3, 0.1, -0.2, 0.1, 0.8, 0.05, -0.2, 0.05, 0.9);
        let rw = Mat3::new(0.0, -0.4, 0.2, 0.4, 0.0, -0.7, -0.2, 0.7, 0.0);
        let ks = spin_stiffness(l, &a, &b, &rs);
        let g = gyroscopic(l, &a, &b, &rw);
        for mat in [&m, &k, &kg, &ks] {
            assert!((mat - mat.transpose()).abs().max() < 1e-12 * mat.abs().max());
        }
        assert!((g + g.transpose()).abs().max() < 1e-12 * g.abs().max());
        assert!(m.cholesky().is_some(), "mass matrix must be positive definite");
        // Rigid motions of the local frame: translations and small rotations about the
        // first node: u = θy s, v = -θx s, w = 0 plus the rotation DOFs themselves.
        let rigid: Vec<Vec12> = vec![
            Vec12::from_fn(|i, _| if i % 6 == 0 { 1.0 } else { 0.0 }),
            Vec12::from_fn(|i, _| if i % 6 == 1 { 1.0 } else { 0.0 }),
            Vec12::from_fn(|i, _| if i % 6 == 2 { 1.0 } else { 0.0 }),
            Vec12::from_fn(|i, _| match i { 3 | 9 => 1.0, 7 => -l, _ => 0.0 }),
            Vec12::from_fn(|i, _| match i { 4 | 10 => 1.0, 6 => l, _ => 0.0 }),
            Vec12::from_fn(|i, _| if i % 6 == 5 { 1.0 } else { 0.0 }),
        ];
        for (i, r) in rigid.iter().enumerate() {
            assert!((k * r).abs().max() < 1e-9 * k.abs().max(), "elastic stiffness strains rigid motion {i}");
            if i < 3 || i == 5 {
                // Translations and twist do not rotate the axis: no axial-force work.
                assert!((kg * r).abs().max() < 1e-9 * kg.abs().max(), "axial-force stiffness, motion {i}");
            }
        }
        // Patch: a uniform curvature u = κ s²/2 stores ½ EI κ² per length when EI is uniform.
        let c = sec(1.0, 4.0);
        let ku = elastic(l, &c, &c);
        let kappa = 0.01;
        let mut q = Vec12::zeros();
        q[6] = kappa * l * l / 2.0;
        q[10] = kappa * l;
        let u = 0.5 * (q.transpose() * ku * q)[0];
        assert!(close(u, 0.5 * 4.0 * kappa * kappa * l, 1e-12));
        // Uniform axial strain and twist rate.
        let mut q = Vec12::zeros();
        q[8] = 1e-3 * l;
        q[11] = 2e-3 * l;
        let u = 0.5 * (q.transpose() * ku * q)[0];
        assert!(close(u, 0.5 * (120.0 * 1e-6 + 2.8 * 4e-6) * l, 1e-12));
    }

    #[test]
    fn mass_load_integrates_total_force() {
        let l = 2.0;
        let (a, b) = (sec(3.0, 1.0), sec(1.0, 1.0));
        let acc0 = Vec3::new(1.0, -2.0, 0.5);
        let dacc = Vec3::new(0.4, 0.0, 1.0);
        let f = mass_load(l, &a, &b, &acc0, &dacc);
        // Σ nodal forces = ∫ μ acc ds; μ = 3 - 2ξ: ∫μ = 2l, ∫μξ = (3/2 - 2/3) l.
        let (i0, i1) = (2.0 * l, (1.5 - 2.0 / 3.0) * l);
        for d in 0..3 {
            assert!(close(f[d] + f[6 + d], acc0[d] * i0 + dacc[d] * i1, 1e-12));
        }
    }
}
