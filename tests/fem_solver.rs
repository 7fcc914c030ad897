//! The subspace-iteration eigen-solver of src/fem/solve.rs against the dense oracle
//! (`symmetric_generalized`) on the repository's CurveFEM examples and a 300-element model.

use std::path::Path;

use curvefast::fem::assembly::assemble;
use curvefast::fem::io;
use curvefast::fem::solve::{free_dofs, lowest_modes, subspace, symmetric_generalized, Path as SolvePath};
use curvefast::fem::{rotation_vector, Model};
use curvefast::input::blade::BladeFile;
use nalgebra::DMatrix;

fn reduced(model: &Model, rpm: f64, input: &io::FemInput) -> (DMatrix<f64>, DMatrix<f64>) {
    let w = rotation_vector(rpm, input.BlPitch, input.PreCone);
    let sys = assemble(model, &w).unwrap();
    let free = free_dofs(model);
    let r = |a: &DMatrix<f64>| DMatrix::from_fn(free.len(), free.len(), |i, j| a[(free[i], free[j])]);
    (r(&sys.stiffness()), r(&sys.m))
}

fn compare(k: &DMatrix<f64>, m: &DMatrix<f64>, new: &[(f64, nalgebra::DVector<f64>)], what: &str) {
    let old = symmetric_generalized(k, m, "the mass matrix").unwrap();
    for (j, (l, x)) in new.iter().enumerate() {
        let (lo, xo) = &old[j];
        assert!((l - lo).abs() <= 1e-10 * lo.abs(), "{what}: mode {j}: λ {l} vs dense {lo}");
        let sgn = if x.dot(xo) < 0.0 { -1.0 } else { 1.0 };
        let err = (x - xo * sgn).amax() / xo.amax();
        if std::env::var_os("FEMDBG").is_some() { eprintln!("shape err {err:e}"); }
        assert!(err <= 3e-8, "{what}: mode {j}: shape differs by {err:e}");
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

#[test]
fn subspace_equals_dense_on_the_examples() {
    for path in examples() {
        let input = io::read_input(&path).unwrap();
        let blade = BladeFile::read(&input.BldFile).unwrap();
        let model = io::build_model(&input, &blade).unwrap();
        for &rpm in &input.RotSpeed {
            let (k, m) = reduced(&model, rpm, &input);
            for p in [input.NModes, 3, 12] {
                let (new, path_taken) = subspace(&k, &m, p).unwrap_or_else(|| panic!("{}: subspace declined", path.display()));
                assert!(matches!(path_taken, SolvePath::Subspace(_)));
                assert_eq!(new.len(), p);
                compare(&k, &m, &new, &format!("{} at {rpm} rpm, p = {p}", path.display()));
            }
        }
    }
}

#[test]
fn three_hundred_elements_take_the_subspace_path() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/curvefem/WP_Swept.fem");
    let mut input = io::read_input(&path).unwrap();
    input.NElem = 300;
    let blade = BladeFile::read(&input.BldFile).unwrap();
    let model = io::build_model(&input, &blade).unwrap();
    let rpm = *input.RotSpeed.last().unwrap();
    let (k, m) = reduced(&model, rpm, &input);
    assert_eq!(k.nrows(), 1800);
    let (new, taken) = lowest_modes(&k, &m, input.NModes).unwrap();
    let SolvePath::Subspace(iterations) = taken else { panic!("300 elements took the dense path") };
    assert!(iterations <= 100, "{iterations} subspace iterations");
    compare(&k, &m, &new, "300 elements");
}
