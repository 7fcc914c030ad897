//! Model builders shared by the CurveFEM verification tests.
#![allow(dead_code)]

use curvefast::fem::{Model, Node, Section};

/// A uniform section.
pub fn uniform(mass: f64, ei_flap: f64, ei_edge: f64, ea: f64, gj: f64, polar: f64) -> Section {
    Section { mass, ei_flap, ei_edge, ea, gj, polar }
}

/// A straight chain of `n` equal elements from `start` along the unit vector `dir`.
pub fn straight(n: usize, start: [f64; 3], dir: [f64; 3], len: f64, sec: impl Fn(f64) -> Section) -> Model {
    let nodes = (0..=n)
        .map(|i| {
            let t = i as f64 / n as f64;
            let r = len * t;
            Node { pos: [start[0] + dir[0] * r, start[1] + dir[1] * r, start[2] + dir[2] * r], section: sec(t), twist: 0.0 }
        })
        .collect();
    Model::chain(nodes)
}

/// A circular arc in the j2-j3 plane starting at `start` tangent to j3 and curving toward +j2:
/// P(φ) = start + (0, R(1 - cos φ), R sin φ), φ ∈ [0, α], arc length `len`; α = 0 is straight.
pub fn arc(n: usize, start: [f64; 3], len: f64, alpha: f64, sec: Section) -> Model {
    let nodes = (0..=n)
        .map(|i| {
            let t = i as f64 / n as f64;
            let pos = if alpha == 0.0 {
                [start[0], start[1], start[2] + len * t]
            } else {
                let r = len / alpha;
                let p = alpha * t;
                [start[0], start[1] + r * (1.0 - p.cos()), start[2] + r * p.sin()]
            };
            Node { pos, section: sec, twist: 0.0 }
        })
        .collect();
    Model::chain(nodes)
}

/// Composite Simpson rule on [a, b] with `n` (even) intervals.
pub fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
    let h = (b - a) / n as f64;
    let mut s = f(a) + f(b);
    for i in 1..n {
        s += f(a + h * i as f64) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    s * h / 3.0
}

pub fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Independent Rayleigh-Ritz reference for the flapwise (out-of-plane) bending of a rotating
/// cantilever along the rotor radius: basis ξ² P_k(2ξ - 1) (shifted Legendre), energy
/// ∫EI w''² + ∫T w'² - soft ∫m w² with T(x) = Ω² ∫_x^L m(ξ)(hub + ξ)·axial_share dξ.
/// Returns natural frequencies in rad/s.
pub struct RayleighRitz<'a> {
    pub length: f64,
    pub hub: f64,
    pub mass: &'a dyn Fn(f64) -> f64,
    pub ei: &'a dyn Fn(f64) -> f64,
    /// Fraction of Ω²·r along the beam (1 for a radial beam, sin²θ for an inclined one).
    pub axial_share: f64,
    /// Spin softening per unit mass as a multiple of Ω² (0 for flap, 1 for in-plane).
    pub softening: f64,
    pub terms: usize,
}

fn legendre_poly(k: usize) -> Vec<f64> {
    // Coefficients (in ξ) of ξ² P_k(2ξ - 1) via the shifted-Legendre recurrence.
    let mut p0 = vec![1.0];
    let mut p1 = vec![-1.0, 2.0];
    let pk = if k == 0 {
        p0.clone()
    } else {
        for n in 1..k {
            let n = n as f64;
            // (n+1) P_{n+1} = (2n+1)(2ξ-1) P_n - n P_{n-1}
            let mut next = vec![0.0; p1.len() + 1];
            for (i, c) in p1.iter().enumerate() {
                next[i] -= (2.0 * n + 1.0) * c;
                next[i + 1] += 2.0 * (2.0 * n + 1.0) * c;
            }
            for (i, c) in p0.iter().enumerate() {
                next[i] -= n * c;
            }
            for c in next.iter_mut() {
                *c /= n + 1.0;
            }
            p0 = p1;
            p1 = next;
        }
        p1
    };
    let mut out = vec![0.0, 0.0];
    out.extend(pk);
    out
}

fn eval(c: &[f64], x: f64, der: usize) -> f64 {
    let mut s = 0.0;
    for (i, &ci) in c.iter().enumerate() {
        if i < der {
            continue;
        }
        let mut f = 1.0;
        for j in 0..der {
            f *= (i - j) as f64;
        }
        s += ci * f * x.powi((i - der) as i32);
    }
    s
}

impl RayleighRitz<'_> {
    pub fn frequencies(&self, omega: f64) -> Vec<f64> {
        let n = self.terms;
        let l = self.length;
        let basis: Vec<Vec<f64>> = (0..n).map(legendre_poly).collect();
        let steps = 2000;
        // Axial tension on the grid by backward integration (trapezoid on a fine grid).
        let h = l / steps as f64;
        let mut tension = vec![0.0; steps + 1];
        for i in (0..steps).rev() {
            let (x0, x1) = (i as f64 * h, (i + 1) as f64 * h);
            let f0 = (self.mass)(x0) * (self.hub + x0);
            let f1 = (self.mass)(x1) * (self.hub + x1);
            tension[i] = tension[i + 1] + 0.5 * h * (f0 + f1) * omega * omega * self.axial_share;
        }
        let mut k = nalgebra::DMatrix::<f64>::zeros(n, n);
        let mut m = nalgebra::DMatrix::<f64>::zeros(n, n);
        for i in 0..=steps {
            let x = i as f64 * h;
            let xi = x / l;
            let w = h * if i == 0 || i == steps { 1.0 } else if i % 2 == 1 { 4.0 } else { 2.0 } / 3.0;
            let (mu, ei) = ((self.mass)(x), (self.ei)(x));
            let phi: Vec<[f64; 3]> = basis
                .iter()
                .map(|c| [eval(c, xi, 0), eval(c, xi, 1) / l, eval(c, xi, 2) / (l * l)])
                .collect();
            for a in 0..n {
                for b in 0..n {
                    k[(a, b)] += w
                        * (ei * phi[a][2] * phi[b][2] + tension[i] * phi[a][1] * phi[b][1]
                            - self.softening * omega * omega * mu * phi[a][0] * phi[b][0]);
                    m[(a, b)] += w * mu * phi[a][0] * phi[b][0];
                }
            }
        }
        let chol = m.cholesky().unwrap();
        let lo = chol.l();
        let x = lo.solve_lower_triangular(&k).unwrap();
        let c = lo.solve_lower_triangular(&x.transpose()).unwrap();
        let c = (&c + c.transpose()) * 0.5;
        let mut ev: Vec<f64> = nalgebra::SymmetricEigen::new(c).eigenvalues.iter().map(|v| v.sqrt()).collect();
        ev.sort_by(|a, b| a.total_cmp(b));
        ev
    }
}
