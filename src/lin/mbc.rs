//! The eigenanalysis FAST users ran on a `.lin` file: the multi-blade coordinate
//! transformation of a 3-bladed rotor (Bir's mbc3.m, NREL/TP-500-42553), the average of the
//! transformed state matrix over the azimuth steps, its eigenvalues and eigenvectors, and per
//! mode the natural and damped frequencies, the damping ratio and the DOF with the largest
//! participation (Eigenanalysis.m).
//!
//! Rotating-frame states are found as GetMats.m finds them: states whose description names
//! "blade 1", "blade 2" and "blade 3" with the same text before "blade" form a triplet; their
//! MBC coordinates are the collective, cosine and sine components, held in the positions of
//! the blade-1, blade-2 and blade-3 states.

#![allow(non_snake_case)]

use nalgebra::{Complex, DMatrix, DVector};
use serde::Serialize;

use super::LinModel;

/// The triplets of rotating states `[blade 1, blade 2, blade 3]` (GetMats.m's
/// RotTripletIndicesStates).
pub fn rotating_triplets(states: &[String]) -> Vec<[usize; 3]> {
    let key = |d: &str| -> Option<(String, usize)> {
        let b = d.find("blade ")?;
        let k = d[b + 6..].chars().next()?.to_digit(10)? as usize;
        // GetMats.m compares the text between "Row/column N =" and "blade"; the descriptions
        // here start after the "=".
        let eq = d.find('=').map(|e| e + 1).filter(|&e| e <= b).unwrap_or(0);
        Some((d[eq..b].trim().to_string(), k))
    };
    let mut out = Vec::new();
    for (i, d) in states.iter().enumerate() {
        let Some((ki, 1)) = key(d) else { continue };
        let mut t = [i, usize::MAX, usize::MAX];
        for (j, e) in states.iter().enumerate().skip(i + 1) {
            if let Some((kj, b)) = key(e) {
                if kj.eq_ignore_ascii_case(&ki) && (2..=3).contains(&b) {
                    t[b - 1] = j;
                }
            }
        }
        if t.iter().all(|&x| x != usize::MAX) {
            out.push(t);
        }
    }
    out
}

/// The rotor speed and acceleration at each azimuth as GetMats.m takes them: the header's
/// RotSpeed, replaced by the generator-azimuth state's velocity when it is a state, plus the
/// drivetrain state's.
fn omegas(m: &LinModel) -> Vec<(f64, f64)> {
    let find = |s: &str| m.states.iter().position(|d| d.contains(s));
    let (ge, dr) = (find("DOF_GeAz"), find("DOF_DrTr"));
    m.azimuths
        .iter()
        .map(|a| {
            let (mut w, mut wd) = (m.rot_speed, 0.0);
            if let Some(i) = ge {
                w = a.qd[i];
                wd = a.qd2[i];
            }
            if let Some(i) = dr {
                w += a.qd[i];
                wd += a.qd2[i];
            }
            (w, wd)
        })
        .collect()
}

/// mbc3.m: the state matrix of each azimuth step in multi-blade coordinates, averaged over
/// the steps. Needs a 3-bladed rotor with at least one rotating triplet.
pub fn mbc3(m: &LinModel) -> crate::Result<DMatrix<f64>> {
    if m.NumBl != 3 {
        return Err(crate::Error::Unsupported(format!("MBC3 needs a 3-bladed rotor; this model has {} blades", m.NumBl)));
    }
    let n = m.n_dof();
    let trip = rotating_triplets(&m.states);
    let om = omegas(m);
    let mut avg = DMatrix::zeros(2 * n, 2 * n);
    let third = std::f64::consts::TAU / 3.0;
    for (a, &(w, wdot)) in m.azimuths.iter().zip(&om) {
        let psi = a.azimuth_deg.to_radians();
        let mut T1 = DMatrix::<f64>::identity(n, n);
        let mut T1v = DMatrix::<f64>::identity(n, n);
        let mut T2 = DMatrix::<f64>::zeros(n, n);
        let mut T3 = DMatrix::<f64>::zeros(n, n);
        for t in &trip {
            for &i in t {
                T1[(i, i)] = 0.0;
                T1v[(i, i)] = 0.0;
            }
            for (k, &ik) in t.iter().enumerate() {
                let (s, c) = (psi + third * k as f64).sin_cos();
                // Rows: blades; columns: collective, cosine, sine (tt, tt2, tt3 of mbc3.m).
                T1[(ik, t[0])] = 1.0;
                T1[(ik, t[1])] = c;
                T1[(ik, t[2])] = s;
                T2[(ik, t[1])] = -s;
                T2[(ik, t[2])] = c;
                T3[(ik, t[1])] = -c;
                T3[(ik, t[2])] = -s;
                // The inverse of tt: (1/3, 1/3, 1/3; 2/3 cos, ...; 2/3 sin, ...).
                T1v[(t[0], ik)] = 1.0 / 3.0;
                T1v[(t[1], ik)] = 2.0 / 3.0 * c;
                T1v[(t[2], ik)] = 2.0 / 3.0 * s;
            }
        }
        let AK = a.A.view((n, 0), (n, n)).clone_owned();
        let AC = a.A.view((n, n), (n, n)).clone_owned();
        let lower_k = &T1v * (&AK * &T1 + &AC * &T2 * w - &T3 * (w * w) - &T2 * wdot);
        let lower_c = &T1v * (&AC * &T1 - &T2 * (2.0 * w));
        for i in 0..n {
            avg[(i, i + n)] += 1.0;
            for j in 0..n {
                avg[(i + n, j)] += lower_k[(i, j)];
                avg[(i + n, j + n)] += lower_c[(i, j)];
            }
        }
    }
    Ok(avg / m.azimuths.len() as f64)
}

/// One mode of the averaged MBC state matrix.
#[derive(Debug, Clone, Serialize)]
pub struct Mode {
    pub natural_hz: f64,
    pub damped_hz: f64,
    /// Damping ratio (-): -Re(lambda) / |lambda|.
    pub damping_ratio: f64,
    /// The state with the largest participation, named in multi-blade terms.
    pub name: String,
    /// Its share of the mode's displacement magnitudes (0..1).
    pub participation: f64,
    /// The magnitudes of the mode's displacement part, per MBC coordinate (the `coordinates`
    /// of its [`Eigen`]), for tracking modes across operating points (MAC).
    #[serde(skip)]
    pub shape: Vec<f64>,
    /// The displacement part of the mode's complex eigenvector in MBC coordinates (unit norm,
    /// arbitrary phase), for the complex MAC of [`super::track`].
    #[serde(skip)]
    pub shape_c: Vec<Complex<f64>>,
}

/// The eigenanalysis of a periodic linearized model.
#[derive(Debug, Clone, Serialize)]
pub struct Eigen {
    pub states: usize,
    pub azimuth_steps: usize,
    pub rot_speed: f64,
    /// The MBC coordinates in state order.
    pub coordinates: Vec<String>,
    pub modes: Vec<Mode>,
}

/// A short name of state `d` (a FAST DOF description).
fn short_name(d: &str) -> String {
    let d = d.split(" (internal").next().unwrap_or(d).trim();
    let d = d.trim_end_matches(" DOF").trim_end_matches(" DOF of blade 1").to_string();
    d.replace(" bending mode", "").replace(" bending-mode", "")
}

/// The names of the MBC coordinates: fixed states as they are, each triplet as its
/// collective, cosine and sine components.
pub fn coordinate_names(states: &[String]) -> Vec<String> {
    let mut names: Vec<String> = states.iter().map(|d| short_name(d)).collect();
    for t in rotating_triplets(states) {
        let base = states[t[0]].split(" (internal").next().unwrap_or("").replace(" of blade 1", "").replace(" DOF", "").replace(" bending-mode", "");
        for (k, part) in ["collective", "cosine", "sine"].iter().enumerate() {
            names[t[k]] = format!("rotor {part} {base}");
        }
    }
    names
}

/// Parlett-Reinsch balancing (LAPACK's DGEBAL without permutations): a diagonal similarity
/// by powers of 2 that evens out row and column norms, so that the QR iteration of a state
/// matrix mixing stiffnesses of 1e5 with unit entries finds accurate eigenvalues.
pub fn balance(a: &DMatrix<f64>) -> DMatrix<f64> {
    let n = a.nrows();
    let mut b = a.clone();
    let mut done = false;
    while !done {
        done = true;
        for i in 0..n {
            let (mut c, mut r) = (0.0, 0.0);
            for j in 0..n {
                if j != i {
                    c += b[(j, i)].abs();
                    r += b[(i, j)].abs();
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let s = c + r;
            let mut f = 1.0;
            let (mut cc, rr) = (c, r);
            while cc < rr / 2.0 {
                f *= 2.0;
                cc *= 4.0;
            }
            while cc >= rr * 2.0 {
                f /= 2.0;
                cc /= 4.0;
            }
            if (c * f + r / f) < 0.95 * s {
                done = false;
                for j in 0..n {
                    b[(i, j)] /= f;
                    b[(j, i)] *= f;
                }
            }
        }
    }
    b
}

/// An eigenvector of `a` for eigenvalue `lambda` by inverse iteration.
fn eigenvector(a: &DMatrix<f64>, lambda: Complex<f64>) -> DVector<Complex<f64>> {
    let n = a.nrows();
    let shift = lambda + Complex::new(1e-9 * lambda.norm().max(1e-6), 1e-9 * lambda.norm().max(1e-6));
    let mut m: DMatrix<Complex<f64>> = a.map(|x| Complex::new(x, 0.0));
    for i in 0..n {
        m[(i, i)] -= shift;
    }
    let lu = m.lu();
    let mut v = DVector::from_fn(n, |i, _| Complex::new(1.0 + 0.1 * i as f64, 0.0));
    for _ in 0..3 {
        if let Some(x) = lu.solve(&v) {
            let s = x.norm();
            if s > 0.0 && s.is_finite() {
                v = x / Complex::new(s, 0.0);
            }
        }
    }
    v
}

/// Eigenanalysis.m after mbc3: the eigenvalues of the averaged MBC state matrix; one mode per
/// complex-conjugate pair (and per real eigenvalue), sorted by natural frequency.
pub fn eigen_of(avg: &DMatrix<f64>, m: &LinModel) -> Eigen {
    let n = m.n_dof();
    let ev = balance(avg).complex_eigenvalues();
    let names = coordinate_names(&m.states);
    let mut modes = Vec::new();
    for &l in ev.iter() {
        let mag = l.norm();
        if l.im < -1e-9 * mag.max(1e-12) {
            continue;
        }
        let v = eigenvector(avg, l);
        let part: Vec<f64> = (0..n).map(|i| v[i].norm()).collect();
        let total: f64 = part.iter().sum();
        let (best, &pmax) = part.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).unwrap_or((0, &0.0));
        modes.push(Mode {
            natural_hz: mag / std::f64::consts::TAU,
            damped_hz: l.im.abs() / std::f64::consts::TAU,
            damping_ratio: if mag > 0.0 { -l.re / mag } else { 0.0 },
            name: names.get(best).cloned().unwrap_or_default(),
            participation: if total > 0.0 { pmax / total } else { 0.0 },
            shape: part,
            shape_c: (0..n).map(|i| v[i]).collect(),
        });
    }
    modes.sort_by(|a, b| a.natural_hz.total_cmp(&b.natural_hz));
    Eigen { states: 2 * n, azimuth_steps: m.azimuths.len(), rot_speed: m.rot_speed, coordinates: names, modes }
}

/// mbc3 then the eigenanalysis.
pub fn eigenanalysis(m: &LinModel) -> crate::Result<Eigen> {
    Ok(eigen_of(&mbc3(m)?, m))
}

impl Eigen {
    /// The summary table.
    pub fn summary(&self) -> String {
        let mut s = format!(
            "MBC3 eigenanalysis: {} states, {} azimuth step(s), rotor speed {:.5} rad/s\n\n Mode  Natural (Hz)  Damped (Hz)  Damping ratio (-)  Largest participation\n",
            self.states, self.azimuth_steps, self.rot_speed
        );
        for (i, m) in self.modes.iter().enumerate() {
            s.push_str(&format!(
                "{:>5}  {:>12.5}  {:>11.5}  {:>17.5}  {} ({:.0}%)\n",
                i + 1,
                m.natural_hz,
                m.damped_hz,
                m.damping_ratio,
                m.name,
                100.0 * m.participation
            ));
        }
        s
    }
}
