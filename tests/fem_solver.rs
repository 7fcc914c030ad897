//! The subspace-iteration eigen-solver (src/fem/subspace.rs) against the dense oracle
//! (`symmetric_generalized`): the repository's CurveFEM examples, the dissertation's
//! verification models, random banded SPD pencils and a 150-element blade; frequencies to
//! 1e-8, mode shapes by MAC > 0.999999, modes in order. Then the safety nets: a start block
//! blind to the lowest mode is caught by the Sturm count, a NaN is an error, and so is an
//! iteration that cannot converge.

mod fem_support;

use std::f64::consts::FRAC_PI_2;
use std::path::Path;

use curvefast::fem::assembly::assemble;
use curvefast::fem::io;
use curvefast::fem::solve::{free_dofs, lowest_modes, symmetric_generalized, Path as SolvePath};
use curvefast::fem::subspace::{half_bandwidth, subspace, Band, BandLdl, Failure, Options};
use curvefast::fem::{rotation_vector, Model};
use curvefast::input::blade::BladeFile;
use fem_support::{arc, straight, uniform};
use nalgebra::{DMatrix, DVector};

fn reduced_at(model: &Model, w: [f64; 3]) -> (DMatrix<f64>, DMatrix<f64>) {
    let sys = assemble(model, &w).unwrap();
    let free = free_dofs(model);
    let r = |a: &DMatrix<f64>| DMatrix::from_fn(free.len(), free.len(), |i, j| a[(free[i], free[j])]);
    (r(&sys.stiffness()), r(&sys.m))
}

fn mac(a: &DVector<f64>, b: &DVector<f64>) -> f64 {
    a.dot(b).powi(2) / (a.dot(a) * b.dot(b))
}

/// The dense oracle: every eigenpair, lowest first, M-normalised. It solves the inverted pencil
/// M x = μ K x (μ = 1/λ) by the Cholesky factor of K: the dense solve's error is round-off of
/// the largest eigenvalue, which is here 1/λ of the lowest mode, so the low modes come with
/// full relative accuracy (solving K x = λ M x directly loses up to 1e-6 of the lowest λ of
/// a fine blade mesh to the stiff axial modes: λ_max/λ_min ~ 1e10).
fn dense_oracle(k: &DMatrix<f64>, m: &DMatrix<f64>) -> Vec<(f64, DVector<f64>)> {
    let mut inv = symmetric_generalized(m, k, "the stiffness matrix").unwrap();
    inv.reverse();
    inv.into_iter()
        .map(|(mu, x)| {
            let s = (x.transpose() * m * &x)[0].sqrt();
            (1.0 / mu, x / s)
        })
        .collect()
}

/// Frequencies (√λ) to 1e-8 relative, in order, M-normalised, and MAC > 0.999999 for every
/// mode whose eigenvalue is apart from its neighbours (a repeated pair may turn in its plane).
fn compare(k: &DMatrix<f64>, m: &DMatrix<f64>, new: &[(f64, DVector<f64>)], what: &str) {
    let dense = dense_oracle(k, m);
    assert!(new.windows(2).all(|w| w[0].0 <= w[1].0), "{what}: modes out of order");
    for (j, (l, x)) in new.iter().enumerate() {
        let (ld, xd) = &dense[j];
        let rel = (l.sqrt() - ld.sqrt()).abs() / ld.sqrt();
        assert!(rel <= 1e-8, "{what}: mode {j}: frequency differs by {rel:e} ({l} vs dense {ld})");
        let norm = (x.transpose() * m * x)[0];
        assert!((norm - 1.0).abs() < 1e-9, "{what}: mode {j}: xᵀMx = {norm}");
        let apart = |i: usize| dense.get(i).is_none_or(|d| (d.0 - ld).abs() > 1e-6 * ld.abs());
        if (j == 0 || apart(j - 1)) && apart(j + 1) {
            let c = mac(x, xd);
            assert!(c > 0.999999, "{what}: mode {j}: MAC {c}");
        }
    }
}

fn examples() -> Vec<std::path::PathBuf> {
    let mut v = Vec::new();
    for dir in ["examples/curvefem", "examples/curve1500"] {
        for e in std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join(dir)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "fem") {
                v.push(p);
            }
        }
    }
    v.sort();
    assert!(v.len() >= 4, "examples missing: {v:?}");
    v
}

fn blade_at(path: &Path, n_elem: Option<usize>) -> (io::FemInput, Model) {
    let mut input = io::read_input(path).unwrap();
    if let Some(n) = n_elem {
        input.NElem = n;
    }
    let blade = BladeFile::read(&input.BldFile).unwrap();
    let model = io::build_model(&input, &blade).unwrap();
    (input, model)
}

#[test]
fn subspace_equals_dense_on_the_examples() {
    for path in examples() {
        let (input, model) = blade_at(&path, None);
        for &rpm in &input.RotSpeed {
            let (k, m) = reduced_at(&model, rotation_vector(rpm, input.BlPitch, input.PreCone));
            for p in [input.NModes, 3, 12] {
                let what = format!("{} at {rpm} rpm, p = {p}", path.display());
                let sol = subspace(&k, &m, p, &Options::default()).unwrap_or_else(|e| panic!("{what}: {e:?}"));
                assert_eq!(sol.pairs.len(), p);
                assert!(sol.sturm_count >= p, "{what}");
                compare(&k, &m, &sol.pairs, &what);
            }
        }
    }
}

/// Section 2.3's models: the uniform and the rotating tapered cantilever, Kosmatka's 90° arc
/// clamped at both ends (table 2.2), Leung's L-beam; at rest and spinning.
#[test]
fn subspace_equals_dense_on_the_dissertation_models() {
    let sec = uniform(10.0, 2.0e6, 8.0e6, 4.0e8, 1.0e5, 0.4);
    let mut cases: Vec<(String, Model, [f64; 3])> = Vec::new();
    cases.push(("uniform cantilever".into(), straight(48, [0.0; 3], [0.0, 0.0, 1.0], 10.0, |_| sec), [0.0; 3]));
    cases.push(("spinning cantilever".into(), straight(48, [0.0, 0.0, 1.0], [0.0, 0.0, 1.0], 10.0, |_| sec), [6.0, 0.0, 0.0]));
    let taper = |t: f64| {
        let (b, h) = (4.0 - 2.0 * t, 2.0 - t);
        let (e, rho) = (1.0e7, 0.00305 / 12.0);
        uniform(rho * b * h, e * b * h.powi(3) / 12.0, e * h * b.powi(3) / 12.0, e * b * h, 0.3 * e * b * h * h, rho * b * h * (b * b + h * h) / 12.0)
    };
    cases.push(("rotating tapered beam, 900 rpm".into(), straight(60, [0.0; 3], [0.0, 0.0, 1.0], 20.0, taper), [94.2, 0.0, 0.0]));
    let (e, rho) = (10.0e6, 0.0975 / 386.088);
    let g = e / (2.0 * 1.33);
    let ksec = uniform(rho * 2.0, e * 2.0 / 12.0, e * 8.0 / 12.0, e * 2.0, g * 0.458, rho * (10.0 / 12.0));
    let mut kos = arc(48, [0.0, 0.0, 10.0], 20.0, FRAC_PI_2, ksec);
    let last = kos.nodes.len() - 1;
    kos.clamped = vec![0, last];
    kos.tip = last / 2;
    cases.push(("Kosmatka fixed-fixed arc".into(), kos, [0.0; 3]));
    cases.push(("curved cantilever, spinning".into(), arc(48, [0.0, 0.0, 2.0], 20.0, 0.6, ksec), [3.0, 0.0, 0.5]));
    for (name, model, w) in &cases {
        let (k, m) = reduced_at(model, *w);
        for p in [1, 6, 20] {
            let what = format!("{name}, p = {p}");
            let sol = subspace(&k, &m, p, &Options::default()).unwrap_or_else(|e| panic!("{what}: {e:?}"));
            compare(&k, &m, &sol.pairs, &what);
        }
    }
}

/// xorshift, for reproducible random pencils.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// B Bᵀ + shift·I for a random lower-banded B: symmetric positive definite of half bandwidth b.
fn random_spd(rng: &mut Rng, n: usize, b: usize, spread: f64, shift: f64) -> DMatrix<f64> {
    let mut l = DMatrix::zeros(n, n);
    for i in 0..n {
        // Row scales over `spread` decades, like translations against rotations.
        let s = 10f64.powf(spread * rng.next());
        for j in i.saturating_sub(b / 2)..=i {
            l[(i, j)] = s * (rng.next() - 0.5) + if i == j { s } else { 0.0 };
        }
    }
    &l * l.transpose() + DMatrix::identity(n, n) * shift
}

#[test]
fn subspace_equals_dense_on_random_banded_pencils() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for (case, &(n, b, p, spread)) in [(300, 6, 5, 0.0), (400, 10, 12, 2.0), (500, 12, 20, 3.0), (360, 8, 30, 1.0), (600, 4, 8, 4.0)].iter().enumerate() {
        let k = random_spd(&mut rng, n, b, spread, 1e-3);
        let m = random_spd(&mut rng, n, b, 0.5, 1.0);
        let sol = subspace(&k, &m, p, &Options::default()).unwrap_or_else(|e| panic!("pencil {case}: {e:?}"));
        assert!(sol.sturm_count >= p);
        compare(&k, &m, &sol.pairs, &format!("random pencil {case} (n {n}, b {b}, p {p})"));
    }
    // Exactly repeated eigenvalues (two uncoupled copies): every copy found, in order.
    let k1 = random_spd(&mut rng, 150, 6, 1.0, 1e-2);
    let m1 = random_spd(&mut rng, 150, 6, 0.5, 1.0);
    let mut k = DMatrix::zeros(300, 300);
    let mut m = DMatrix::zeros(300, 300);
    for off in [0, 150] {
        k.view_mut((off, off), (150, 150)).copy_from(&k1);
        m.view_mut((off, off), (150, 150)).copy_from(&m1);
    }
    let sol = subspace(&k, &m, 10, &Options::default()).unwrap();
    compare(&k, &m, &sol.pairs, "repeated pairs");
}

/// A 150-element blade (900 DOFs) through `lowest_modes` as curvefem calls it: the subspace
/// path, equal to the dense solve at every rotor speed of the swept example.
#[test]
fn fine_blade_takes_the_subspace_path_and_equals_dense() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/curvefem/WP_Swept.fem");
    let (input, model) = blade_at(&path, Some(150));
    for &rpm in &input.RotSpeed {
        let (k, m) = reduced_at(&model, rotation_vector(rpm, input.BlPitch, input.PreCone));
        assert_eq!(k.nrows(), 900);
        let (new, taken) = lowest_modes(&k, &m, 12).unwrap();
        assert!(matches!(taken, SolvePath::Subspace(_)), "{taken:?}");
        compare(&k, &m, &new, &format!("150 elements at {rpm} rpm"));
    }
}

/// 300 elements (1800 DOFs, the case of issue #12): converged with the Sturm count agreeing,
/// and each eigenvalue bracketed by Sturm counts: exactly j eigenvalues lie below
/// λ_j (1 - 1e-8) and j + 1 below λ_j (1 + 1e-8), i.e. each frequency to 5e-9 (a dense oracle
/// at this size takes a minute).
#[test]
fn three_hundred_elements_converge_and_sturm_counts_bracket_each_mode() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/curvefem/WP_Swept.fem");
    let (input, model) = blade_at(&path, Some(300));
    let rpm = *input.RotSpeed.last().unwrap();
    let (k, m) = reduced_at(&model, rotation_vector(rpm, input.BlPitch, input.PreCone));
    let sol = subspace(&k, &m, 20, &Options::default()).unwrap();
    assert!(sol.iterations < 100, "{} iterations", sol.iterations);
    assert!(sol.sturm_count >= 20 && sol.eigenvalue_change <= 1e-10 && sol.vector_change <= 1e-7, "{sol:?}");
    let b = half_bandwidth(&[&k, &m]);
    let (kb, mb) = (Band::from_dense(&k, b), Band::from_dense(&m, b));
    let count = |s: f64| BandLdl::new(&kb.shifted(&mb, s)).unwrap().negatives();
    for (j, (l, _)) in sol.pairs.iter().enumerate() {
        let apart = sol.pairs.get(j + 1).is_none_or(|n| n.0 > l * (1.0 + 1e-7)) && (j == 0 || sol.pairs[j - 1].0 < l * (1.0 - 1e-7));
        if apart {
            assert_eq!((count(l * (1.0 - 1e-8)), count(l * (1.0 + 1e-8))), (j, j + 1), "mode {j}: λ = {l}; counts at ±1e-9..1e-6: {:?}", [1e-9, 1e-8, 1e-7, 1e-6].map(|d| (count(l * (1.0 - d)), count(l * (1.0 + d)))));
        }
    }
}

/// A diagonal pencil and a start block without the lowest mode's direction: the iteration
/// converges to the next modes, and only the Sturm count sees that λ = 1 was skipped.
#[test]
fn sturm_count_catches_a_skipped_mode() {
    let n = 200;
    let k = DMatrix::from_diagonal(&DVector::from_fn(n, |i, _| (i + 1) as f64));
    let m = DMatrix::identity(n, n);
    let p = 4;
    let q = 8;
    let blind = DMatrix::from_fn(n, q, |i, j| if i == j + 1 { 1.0 } else { 0.0 });
    let once = Options { attempts: 1, start: Some(blind.clone()), ..Options::default() };
    match subspace(&k, &m, p, &once) {
        Err(Failure::Failed(msg)) => assert!(msg.contains("Sturm") && msg.contains("skipped"), "{msg}"),
        other => panic!("expected a Sturm failure, got {other:?}"),
    }
    // With a second attempt (a larger, fresh block) the lowest mode is found.
    let sol = subspace(&k, &m, p, &Options { start: Some(blind), ..Options::default() }).unwrap();
    assert_eq!(sol.attempts, 2);
    let l: Vec<f64> = sol.pairs.iter().map(|p| p.0).collect();
    for (got, want) in l.iter().zip([1.0, 2.0, 3.0, 4.0]) {
        assert!((got - want).abs() < 1e-12, "{l:?}");
    }
}

#[test]
fn nan_and_non_convergence_are_errors() {
    let mut rng = Rng(42);
    let k = random_spd(&mut rng, 300, 6, 1.0, 1e-3);
    let m = random_spd(&mut rng, 300, 6, 0.5, 1.0);
    let mut bad = m.clone();
    bad[(7, 7)] = f64::NAN;
    match subspace(&k, &bad, 5, &Options::default()) {
        Err(Failure::Failed(msg)) => assert!(msg.contains("not finite") || msg.contains("NaN"), "{msg}"),
        other => panic!("a NaN in M must fail, got {other:?}"),
    }
    match subspace(&k, &m, 5, &Options { max_iterations: 2, ..Options::default() }) {
        Err(Failure::Failed(msg)) => assert!(msg.contains("did not converge in 2 iterations"), "{msg}"),
        other => panic!("expected no convergence, got {other:?}"),
    }
    // An indefinite K (a blade spun past divergence) is left to the dense solve.
    let mut kneg = k.clone();
    kneg[(0, 0)] = -1e6;
    let (pairs, taken) = lowest_modes(&kneg, &m, 5).unwrap();
    assert_eq!(taken, SolvePath::Dense);
    assert!(pairs[0].0 < 0.0);
}
