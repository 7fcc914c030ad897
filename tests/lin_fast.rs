//! Linearization (AnalMode 2) against FAST v7: CertTest 14 and variants of it, the `.lin`
//! files read back by a reader that follows GetMats.m (NREL's MATLAB toolbox, FAST v7 era)
//! line by line and column by column, every matrix entry compared with what FAST v7.02 built
//! from public source wrote for the same deck (`regression/fast-v7.02-lin/`, README there)
//! within 1% of that matrix's largest entry, and the MBC3 eigenanalysis of Test14 against the
//! frequencies of FAST's CertTest reference `Test14.eig`.

use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

// ---------------------------------------------------------------- GetMats.m, line by line

/// What GetMats.m takes from a `.lin` file (matrices per azimuth step, row-major).
#[derive(Debug, Default)]
struct GetMats {
    rot_speed: f64,
    n_azim: usize,
    mdl_order: usize,
    n_dof: usize,
    n_inputs: usize,
    n_disturbs: usize,
    n_outs: usize,
    desc_states: Vec<String>,
    azimuth: Vec<f64>,
    azimb1up: f64,
    /// Matrices by name ("A", "B", "Bd", "C", "D", "Dd", "M", "Damp", "K", "F", "Fd", "VelC",
    /// "DspC") per azimuth step.
    mats: Vec<std::collections::BTreeMap<&'static str, Vec<Vec<f64>>>>,
}

struct Fgetl<'a> {
    lines: Vec<&'a [u8]>,
    at: usize,
}

impl<'a> Fgetl<'a> {
    fn fgetl(&mut self) -> &'a [u8] {
        let l = self.lines.get(self.at).copied().unwrap_or_else(|| panic!("GetMats: end of file at line {}", self.at + 1));
        self.at += 1;
        l
    }
    fn skip(&mut self, n: usize) {
        for _ in 0..n {
            self.fgetl();
        }
    }
}

/// MATLAB's `str2num(line(a:b))` with 1-based inclusive columns.
fn cols(line: &[u8], a: usize, b: usize) -> f64 {
    let s = String::from_utf8_lossy(&line[(a - 1).min(line.len())..b.min(line.len())]).to_string();
    s.trim().parse::<f64>().unwrap_or_else(|_| panic!("GetMats: no number in columns {a}:{b} of {:?}", String::from_utf8_lossy(line)))
}

/// GetMats.m's reading of a `.lin` file.
fn getmats(bytes: &[u8]) -> GetMats {
    let mut f = Fgetl { lines: bytes.split(|&b| b == b'\n').map(|l| l.strip_suffix(b"\r").unwrap_or(l)).collect(), at: 0 };
    let mut g = GetMats::default();
    f.skip(10);
    g.rot_speed = cols(f.fgetl(), 55, 68);
    f.skip(1); // the period (read only when spinning)
    f.skip(3);
    g.n_azim = cols(f.fgetl(), 55, 58) as usize;
    g.mdl_order = cols(f.fgetl(), 55, 58) as usize;
    g.n_dof = cols(f.fgetl(), 55, 58) as usize;
    g.n_inputs = cols(f.fgetl(), 55, 58) as usize;
    g.n_disturbs = cols(f.fgetl(), 55, 58) as usize;
    g.n_outs = cols(f.fgetl(), 55, 58) as usize;
    f.skip(4);
    let n = g.n_dof;
    let ns = 2 * n;
    for _ in 0..n {
        g.desc_states.push(String::from_utf8_lossy(f.fgetl()).trim().to_string());
    }
    if g.mdl_order == 1 {
        f.fgetl();
    }
    f.skip(4);
    f.skip(g.n_inputs.max(1));
    f.skip(4);
    f.skip(g.n_disturbs.max(1));
    f.skip(4);
    f.skip(g.n_outs.max(1));
    f.skip(4);
    let (ni, nd, no) = (g.n_inputs, g.n_disturbs, g.n_outs);
    let z = |r: usize, c: usize| vec![vec![0.0; c]; r];
    for _ in 0..g.n_azim {
        let l = f.fgetl();
        g.azimuth.push(cols(l, 21, 26));
        g.azimb1up = cols(l, 60, 65);
        f.skip(2);
        let mut m = std::collections::BTreeMap::new();
        // Column of entry `col` (1-based) after `shift` extra characters and `before` cells.
        let at = |l: &[u8], start: usize, shift: usize, before: usize, col: usize| cols(l, start + shift + 11 * (before + col - 1), start + 9 + shift + 11 * (before + col - 1));
        let bd_shift = if ni > 0 { 4 } else { 2 };
        if g.mdl_order == 1 {
            let (mut a, mut b, mut bd) = (z(ns, ns), z(ns, ni), z(ns, nd));
            for r in 0..ns {
                let l = f.fgetl();
                for c in 1..=ns {
                    a[r][c - 1] = at(l, 27, 0, 0, c);
                }
                for c in 1..=ni {
                    b[r][c - 1] = at(l, 27, 2, ns, c);
                }
                for c in 1..=nd {
                    bd[r][c - 1] = at(l, 27, bd_shift, ni + ns, c);
                }
            }
            let (mut cm, mut d, mut dd) = (z(no, ns), z(no, ni), z(no, nd));
            if no > 0 {
                f.skip(3);
                for r in 0..no {
                    let l = f.fgetl();
                    for c in 1..=ns {
                        cm[r][c - 1] = at(l, 27, 0, 0, c);
                    }
                    for c in 1..=ni {
                        d[r][c - 1] = at(l, 27, 2, ns, c);
                    }
                    for c in 1..=nd {
                        dd[r][c - 1] = at(l, 27, bd_shift, ni + ns, c);
                    }
                }
            }
            m.extend([("A", a), ("B", b), ("Bd", bd), ("C", cm), ("D", d), ("Dd", dd)]);
        } else {
            let (mut mm, mut dm, mut k, mut fm, mut fd) = (z(n, n), z(n, n), z(n, n), z(n, ni), z(n, nd));
            let fd_shift = if ni > 0 { 8 } else { 6 };
            for r in 0..n {
                let l = f.fgetl();
                for c in 1..=n {
                    mm[r][c - 1] = at(l, 40, 0, 0, c);
                    dm[r][c - 1] = at(l, 40, 2, n, c);
                    k[r][c - 1] = at(l, 40, 4, 2 * n, c);
                }
                for c in 1..=ni {
                    fm[r][c - 1] = at(l, 40, 6, 3 * n, c);
                }
                for c in 1..=nd {
                    fd[r][c - 1] = at(l, 40, fd_shift, ni + 3 * n, c);
                }
            }
            let (mut vc, mut dc, mut d, mut dd) = (z(no, n), z(no, n), z(no, ni), z(no, nd));
            if no > 0 {
                f.skip(3);
                for r in 0..no {
                    let l = f.fgetl();
                    for c in 1..=n {
                        vc[r][c - 1] = at(l, 40, 2, n, c);
                        dc[r][c - 1] = at(l, 40, 4, 2 * n, c);
                    }
                    for c in 1..=ni {
                        d[r][c - 1] = at(l, 40, 6, 3 * n, c);
                    }
                    for c in 1..=nd {
                        dd[r][c - 1] = at(l, 40, fd_shift, ni + 3 * n, c);
                    }
                }
            }
            m.extend([("M", mm), ("Damp", dm), ("K", k), ("F", fm), ("Fd", fd), ("VelC", vc), ("DspC", dc), ("D", d), ("Dd", dd)]);
        }
        f.skip(2);
        g.mats.push(m);
    }
    g
}

// ---------------------------------------------------------------- the decks

/// The CertTest folder copied into a scratch directory.
fn scratch() -> tempfile::TempDir {
    let d = tempfile::tempdir().unwrap();
    copy_dir(&root().join("legacy_inputs/fast-v7.00.01a-certtest"), d.path());
    d
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).unwrap();
    for e in std::fs::read_dir(from).unwrap() {
        let e = e.unwrap();
        let p = e.path();
        if p.is_dir() {
            copy_dir(&p, &to.join(e.file_name()));
        } else {
            std::fs::copy(&p, to.join(e.file_name())).unwrap();
        }
    }
}

/// Sets variable `var` of a FAST input (the value before its name; a blank value line gets
/// one) as the README of regression/fast-v7.02-lin says.
fn set(lines: &mut [String], var: &str, val: &str) {
    for l in lines.iter_mut() {
        let t: Vec<&str> = l.split_whitespace().collect();
        if t.len() >= 2 && t[1] == var {
            let rest = l.trim_start();
            let rest = &rest[t[0].len()..];
            *l = format!("   {val}{rest}");
            return;
        }
        if !t.is_empty() && t[0] == var {
            *l = format!("   {val}   {}", l.trim_start());
            return;
        }
    }
    panic!("no {var}");
}

const STEADY: &[(&str, &str)] = &[
    ("TwrFile", "\"Baseline_Tower.dat\""),
    ("BldFile(1)", "\"Baseline_Blade.dat\""),
    ("BldFile(2)", "\"Baseline_Blade.dat\""),
    ("BldFile(3)", "\"Baseline_Blade.dat\""),
    ("ADFile", "\"T14_steady_AD.ipt\""),
];

/// The variants of Test14: (name, primary-file changes, linearization-file changes, outputs).
fn variant(name: &str) -> (Vec<(&'static str, &'static str)>, Vec<(&'static str, &'static str)>, bool) {
    let spin = vec![("RotSpeed", "20.0"), ("Gravity", "9.80665")];
    let inputs = vec![("NAzimStep", "3"), ("NInputs", "6"), ("CntrlInpt", "1,2,4,5,6,7")];
    let mut steady = vec![("Gravity", "9.80665")];
    steady.extend_from_slice(STEADY);
    match name {
        "spin" => (spin, vec![("NAzimStep", "4")], false),
        "mdl2" => (spin, [inputs, vec![("MdlOrder", "2")]].concat(), true),
        "mdl1sp" => ([spin, vec![("TabDelim", "False")]].concat(), inputs, true),
        "static" => ([steady, vec![("TMax", "60.0")]].concat(), vec![("CalcStdy", "True"), ("DispTol", "1.0E-5"), ("VelTol", "1.0E-4")], false),
        "static2" => ([steady, vec![("TMax", "100.0")]].concat(), vec![("CalcStdy", "True"), ("DispTol", "1.0E-3"), ("VelTol", "1.0E-2"), ("MdlOrder", "2")], true),
        "aero" => (
            [steady, vec![("RotSpeed", "20.0"), ("CompAero", "True")]].concat(),
            vec![("NAzimStep", "2"), ("NInputs", "1"), ("CntrlInpt", "4")],
            true,
        ),
        "const" => (
            [steady, vec![("RotSpeed", "20.0"), ("TMax", "200.0")]].concat(),
            vec![("CalcStdy", "True"), ("DispTol", "1.0E-4"), ("VelTol", "1.0E-3"), ("NAzimStep", "36")],
            false,
        ),
        _ => unreachable!(),
    }
}

/// Writes variant `name` of Test14 into `dir` as `T14_NAME.fst` with `Lin_NAME.dat`.
fn make_variant(dir: &Path, name: &str) -> PathBuf {
    let (fst, lin, outs) = variant(name);
    let read = |f: &str| std::fs::read_to_string(dir.join(f)).unwrap().lines().map(String::from).collect::<Vec<_>>();
    let mut l = read("Test14.fst");
    for (k, v) in &fst {
        set(&mut l, k, v);
    }
    let lin_name = format!("\"Lin_{name}.dat\"");
    set(&mut l, "LinFile", &lin_name);
    if outs {
        let i = l.iter().position(|x| x.split_whitespace().next() == Some("OutList")).unwrap();
        for (j, o) in ["\"TipDxc1, TipDyc1, RootMyc1, RootMxc1\"", "\"LSSTipPxa, YawBrTDxp, YawBrTDyp, TwrBsMyt\"", "\"LSSGagPxa, RotTorq\""].iter().enumerate() {
            l.insert(i + 1 + j, o.to_string());
        }
    }
    if fst.iter().any(|(k, _)| *k == "ADFile") {
        let ad = std::fs::read_to_string(dir.join("Test14_AD.ipt")).unwrap().replace('\\', "/").replace("\"Wind/WP_Baseline/84m_12mps\"", "\"Wind/AOC/NoShr_12.wnd\"");
        std::fs::write(dir.join("T14_steady_AD.ipt"), ad).unwrap();
    }
    let deck = dir.join(format!("T14_{name}.fst"));
    std::fs::write(&deck, l.join("\n")).unwrap();
    let mut m = read("Baseline_Linear.dat");
    for (k, v) in &lin {
        set(&mut m, k, v);
    }
    std::fs::write(dir.join(format!("Lin_{name}.dat")), m.join("\n")).unwrap();
    deck
}

// ---------------------------------------------------------------- comparisons

/// Every entry of every matrix within 1% of that matrix's largest entry (FAST's reference
/// written with 4 significant digits).
fn assert_matrices_agree(ours: &GetMats, fast: &GetMats, what: &str) {
    assert_eq!(
        (ours.n_azim, ours.mdl_order, ours.n_dof, ours.n_inputs, ours.n_disturbs, ours.n_outs),
        (fast.n_azim, fast.mdl_order, fast.n_dof, fast.n_inputs, fast.n_disturbs, fast.n_outs),
        "{what}: sizes"
    );
    assert_eq!(ours.desc_states, fast.desc_states, "{what}: state order");
    assert!((ours.rot_speed - fast.rot_speed).abs() <= 1e-5 * fast.rot_speed.abs().max(1.0), "{what}: RotSpeed");
    for (l, (a, b)) in ours.mats.iter().zip(&fast.mats).enumerate() {
        // 360.00 and 0.00 are one azimuth (FAST's single precision loses a tiny drivetrain twist).
        let daz = (ours.azimuth[l] - fast.azimuth[l] + 180.0).rem_euclid(360.0) - 180.0;
        assert!(daz.abs() < 0.011, "{what}: azimuth {l}: {} vs {}", ours.azimuth[l], fast.azimuth[l]);
        for (name, mb) in b {
            let ma = &a[name];
            let big = mb.iter().flatten().fold(0.0f64, |m, v| m.max(v.abs()));
            for (r, (ra, rb)) in ma.iter().zip(mb).enumerate() {
                for (c, (x, y)) in ra.iter().zip(rb).enumerate() {
                    assert!((x - y).abs() <= 0.01 * big + 1e-12, "{what}: azimuth step {} {name}({}, {}) = {x} vs FAST {y} (largest |entry| {big})", l + 1, r + 1, c + 1);
                }
            }
        }
    }
}

fn linearize(deck: &Path) -> (curvefast::lin::LinOutcome, GetMats) {
    let o = curvefast::lin::linearize_deck(deck, None).unwrap_or_else(|e| panic!("{}: {e}", deck.display()));
    let g = getmats(&std::fs::read(&o.lin_file).unwrap());
    (o, g)
}

fn reference(name: &str) -> GetMats {
    getmats(&std::fs::read(root().join("regression/fast-v7.02-lin").join(name)).unwrap())
}

/// The frequencies of FAST's CertTest reference Test14.eig (the `ans =` column).
fn eig_reference() -> Vec<f64> {
    let t = std::fs::read_to_string(root().join("regression/fast-v7.00.01a/Test14.eig")).unwrap();
    let after = t.split("ans =").nth(1).unwrap();
    after.split_whitespace().filter_map(|w| w.parse::<f64>().ok()).collect()
}

#[test]
fn test14_lin_matches_fast_and_eigenanalysis_gives_test14_eig() {
    let d = scratch();
    let (o, ours) = linearize(&d.path().join("Test14.fst"));
    assert_matrices_agree(&ours, &reference("Test14.lin"), "Test14");
    assert_eq!(ours.n_dof, 14);
    // The built-in eigenanalysis (MBC3, azimuth average) against FAST's CertTest reference.
    let e = curvefast::lin::mbc::eigenanalysis(&o.model).unwrap();
    let reference = eig_reference();
    assert_eq!(reference.len(), 14);
    assert_eq!(e.modes.len(), 14);
    for (m, f) in e.modes.iter().zip(&reference) {
        assert!((m.natural_hz - f).abs() <= 0.005 * f, "{} Hz vs Test14.eig {f} Hz ({})", m.natural_hz, m.name);
        assert!(m.damping_ratio.abs() < 1e-6, "undamped model: {}", m.damping_ratio);
    }
    // The same from the file, read back by the project's reader, and by `curvefast eig`.
    let e2 = curvefast::lin::eigen_of_file(&o.lin_file).unwrap();
    for (a, b) in e.modes.iter().zip(&e2.modes) {
        assert!((a.natural_hz - b.natural_hz).abs() <= 2e-3 * b.natural_hz, "{} vs {}", a.natural_hz, b.natural_hz);
    }
    assert_eq!(e.modes[0].name, "1st tower side-to-side");
    assert!(e.modes.iter().any(|m| m.name == "rotor collective 1st flapwise"), "{:?}", e.modes.iter().map(|m| &m.name).collect::<Vec<_>>());
    assert!(o.eig_file.as_ref().is_some_and(|p| p.exists()));
}

fn check_variant(name: &str) {
    let d = scratch();
    let deck = make_variant(d.path(), name);
    let (_, ours) = linearize(&deck);
    assert_matrices_agree(&ours, &reference(&format!("T14_{name}.lin")), name);
}

#[test]
fn spinning_rotor_four_azimuths() {
    check_variant("spin");
}

#[test]
fn second_order_model_with_control_inputs_and_outputs() {
    check_variant("mdl2");
}

#[test]
fn first_order_space_delimited_with_control_inputs_and_outputs() {
    check_variant("mdl1sp");
}

#[test]
fn calc_steady_static_equilibrium_second_order() {
    check_variant("static2");
}

#[test]
fn calc_steady_constant_speed_36_azimuths() {
    check_variant("const");
}

#[test]
fn aerodynamics_on_with_pitch_input_and_outputs_and_its_damping() {
    check_variant("aero");
    // Frequencies within 0.5%, damping ratios within 0.5 percentage points of the
    // eigenanalysis of FAST's own file.
    let d = scratch();
    let (o, _) = linearize(&make_variant(d.path(), "aero"));
    let ours = curvefast::lin::mbc::eigenanalysis(&o.model).unwrap();
    let fast = curvefast::lin::eigen_of_file(&root().join("regression/fast-v7.02-lin/T14_aero.lin")).unwrap();
    assert_eq!(ours.modes.len(), fast.modes.len());
    for (a, b) in ours.modes.iter().zip(&fast.modes) {
        assert!((a.natural_hz - b.natural_hz).abs() <= 0.005 * b.natural_hz, "{} vs {} Hz", a.natural_hz, b.natural_hz);
        assert!((a.damping_ratio - b.damping_ratio).abs() <= 0.005, "{}: damping {} vs {}", a.name, a.damping_ratio, b.damping_ratio);
    }
    assert!(ours.modes.iter().any(|m| m.damping_ratio > 0.2), "aerodynamic flap damping");
}

#[test]
fn calc_steady_that_does_not_converge_says_so() {
    let d = scratch();
    let deck = make_variant(d.path(), "static");
    let e = curvefast::lin::linearize_deck(&deck, None).unwrap_err().to_string();
    // FAST v7.02 stops the same way, after iteration 59 (its last line: 0.0003687, 0.0005047).
    assert!(e.contains("does not appear to converge after TMax = 60 s") && e.contains("3.687e-4") && e.contains("5.047e-4"), "{e}");
    assert!(e.contains("T14_static.fst:10") && e.contains("not formed"), "{e}");
    assert!(!d.path().join("T14_static.lin").exists());
}

// ---------------------------------------------------------------- trims, torque input, wind disturbances

/// A deck FAST v7.02 ran for the trim, torque-input and disturbance references, copied from
/// `regression/fast-v7.02-lin/decks/` beside the CertTest files (README there).
fn stored_deck(dir: &Path, name: &str) -> PathBuf {
    let src = root().join("regression/fast-v7.02-lin/decks");
    for f in [format!("T14_{name}.fst"), format!("Lin_{name}.dat"), "T14_steady_AD.ipt".to_string()] {
        std::fs::copy(src.join(&f), dir.join(&f)).unwrap_or_else(|e| panic!("{f}: {e}"));
    }
    dir.join(format!("T14_{name}.fst"))
}

/// The steady-state iterations and the control inputs' operating values ("Column ... op") of a `.lin` file.
fn operating_point(bytes: &[u8]) -> (usize, Vec<f64>) {
    let t = String::from_utf8_lossy(bytes);
    let it = t.lines().find(|l| l.contains("Iterations needed")).and_then(|l| l.split_whitespace().last()?.parse().ok()).expect("iterations");
    let ops = t
        .lines()
        .filter(|l| l.trim_start().starts_with("Column ") && l.trim_end().ends_with(" op") && !l.contains("See selected wind file"))
        .map(|l| {
            let w: Vec<&str> = l.split_whitespace().collect();
            w[w.len() - 2].parse().unwrap()
        })
        .collect();
    (it, ops)
}

/// A stored deck linearized and compared with FAST v7.02's file: every matrix entry within 1%
/// of its matrix's largest entry, the same steady-state iterations, the trimmed operating
/// values of the control inputs within 0.1%, frequencies within 0.5% and damping ratios within
/// 0.5 points. Returns the steady-state kind curvefast reports.
fn check_stored(name: &str) -> curvefast::lin::SteadyKind {
    let d = scratch();
    let (o, ours) = linearize(&stored_deck(d.path(), name));
    let file = format!("T14_{name}.lin");
    let fast_bytes = std::fs::read(root().join("regression/fast-v7.02-lin").join(&file)).unwrap();
    assert_matrices_agree(&ours, &getmats(&fast_bytes), name);
    let (it, ops) = operating_point(&std::fs::read(&o.lin_file).unwrap());
    let (fit, fops) = operating_point(&fast_bytes);
    assert_eq!(it, fit, "{name}: steady-state iterations");
    assert_eq!(ops.len(), fops.len(), "{name}: control inputs");
    for (a, b) in ops.iter().zip(&fops) {
        assert!((a - b).abs() <= 1e-3 * b.abs() + 1e-9, "{name}: operating value {a} vs FAST {b}");
    }
    let e = curvefast::lin::mbc::eigenanalysis(&o.model).unwrap();
    let f = curvefast::lin::eigen_of_file(&root().join("regression/fast-v7.02-lin").join(&file)).unwrap();
    assert_eq!(e.modes.len(), f.modes.len(), "{name}: modes");
    for (a, b) in e.modes.iter().zip(&f.modes) {
        // The generator's rigid-body rotation (GenDOF) is a mode at about 1 mHz in both: below
        // 0.01 Hz only its smallness is compared.
        if b.natural_hz < 0.01 {
            assert!(a.natural_hz < 0.01, "{name}: {} Hz vs FAST {} Hz ({})", a.natural_hz, b.natural_hz, b.name);
            continue;
        }
        assert!((a.natural_hz - b.natural_hz).abs() <= 0.005 * b.natural_hz, "{name}: {} vs {} Hz ({})", a.natural_hz, b.natural_hz, b.name);
        assert!((a.damping_ratio - b.damping_ratio).abs() <= 0.005, "{name}: {} damping {} vs {}", b.name, a.damping_ratio, b.damping_ratio);
    }
    o.model.kind
}

#[test]
fn trim_case_1_nacelle_yaw_with_yaw_inputs() {
    // From 0 deg the yaw is trimmed to 25.03 deg in 113 iterations, as in FAST.
    assert_eq!(check_stored("trim1"), curvefast::lin::SteadyKind::Trim(1));
}

#[test]
fn trim_case_2_generator_torque_second_order_with_torque_input_and_disturbances() {
    // The torque models give way to the trimmed torque (10.18 kN m at 20 rpm, 52 iterations);
    // the torque input perturbs it (with collective pitch as the second input), F and Fd come
    // from the mass matrix.
    assert_eq!(check_stored("trim2"), curvefast::lin::SteadyKind::Trim(2));
}

#[test]
fn trim_case_3_collective_pitch_36_azimuths_with_torque_and_pitch_inputs() {
    // 2.6 deg trimmed to 8.27 deg in 38 iterations; the simple variable-speed torque (8.0 kN m)
    // takes FAST's DelGenTrq.
    assert_eq!(check_stored("trim3"), curvefast::lin::SteadyKind::Trim(3));
}

#[test]
fn all_seven_wind_disturbances_about_initial_conditions() {
    // With torque and collective pitch as inputs (the torque alone moves the outputs only at
    // AeroDyn's induction noise, so its D column is compared beside the pitch column).
    assert_eq!(check_stored("dist"), curvefast::lin::SteadyKind::InitialConditions);
}

// ---------------------------------------------------------------- bad inputs

fn lin_error(edit_fst: &[(&str, &str)], edit_lin: &[(&str, &str)]) -> String {
    let d = scratch();
    let p = d.path();
    let mut l: Vec<String> = std::fs::read_to_string(p.join("Test14.fst")).unwrap().lines().map(String::from).collect();
    for (k, v) in edit_fst {
        set(&mut l, k, v);
    }
    std::fs::write(p.join("Test14.fst"), l.join("\n")).unwrap();
    let mut m: Vec<String> = std::fs::read_to_string(p.join("Baseline_Linear.dat")).unwrap().lines().map(String::from).collect();
    for (k, v) in edit_lin {
        set(&mut m, k, v);
    }
    std::fs::write(p.join("Baseline_Linear.dat"), m.join("\n")).unwrap();
    curvefast::lin::linearize_deck(&p.join("Test14.fst"), None).unwrap_err().to_string()
}

#[test]
fn bad_linearization_inputs_name_file_line_and_variable() {
    let e = lin_error(&[], &[("NInputs", "8")]);
    assert!(e.contains("Baseline_Linear.dat:13") && e.contains("NInputs") && e.contains("between 0 and 7"), "{e}");
    // Generator torque as an input with neither GenDOF nor DrTrDOF: no state feels it.
    let e = lin_error(&[("DrTrDOF", "False")], &[("NInputs", "1"), ("CntrlInpt", "3")]);
    assert!(e.contains("Baseline_Linear.dat:14") && e.contains("CntrlInpt") && e.contains("GenDOF nor DrTrDOF"), "{e}");
    // A trim case needs the generator DOF, which a parked rotor cannot have.
    let e = lin_error(&[("GenDOF", "True")], &[("CalcStdy", "True"), ("TrimCase", "3"), ("DispTol", "1E-4"), ("VelTol", "1E-3")]);
    assert!(e.contains("Baseline_Linear.dat:6") && e.contains("TrimCase") && e.contains("generator DOF"), "{e}");
    let e = lin_error(&[], &[("NInputs", "-1")]);
    assert!(e.contains("Baseline_Linear.dat:13") && e.contains("NInputs") && e.contains("between 0 and 7"), "{e}");
    // A 2-blader has no blade-3 pitch: NInputs at most 6, CntrlInpt at most 6 (FAST's GetLin).
    let two = [("NumBl", "2")];
    let e = lin_error(&two, &[("NInputs", "7")]);
    assert!(e.contains("Baseline_Linear.dat:13") && e.contains("NInputs") && e.contains("between 0 and 6") && e.contains("2-blader"), "{e}");
    let e = lin_error(&two, &[("NInputs", "1"), ("CntrlInpt", "7")]);
    assert!(e.contains("Baseline_Linear.dat:14") && e.contains("CntrlInpt") && e.contains("between 1 and 6"), "{e}");
    // Collective pitch as an input, or trimmed, needs equal initial pitch angles.
    let e = lin_error(&[("BlPitch(2)", "3.0")], &[("NInputs", "1"), ("CntrlInpt", "4")]);
    assert!(e.contains("Baseline_Linear.dat:14") && e.contains("CntrlInpt") && e.contains("identical"), "{e}");
    let spinning = [("GenDOF", "True"), ("RotSpeed", "20.0"), ("BlPitch(3)", "3.0")];
    let e = lin_error(&spinning, &[("CalcStdy", "True"), ("TrimCase", "3"), ("DispTol", "1E-4"), ("VelTol", "1E-3")]);
    assert!(e.contains("Baseline_Linear.dat:6") && e.contains("TrimCase") && e.contains("identical"), "{e}");
    let e = lin_error(&spinning[..2], &[("CalcStdy", "True"), ("TrimCase", "4"), ("DispTol", "1E-4"), ("VelTol", "1E-3")]);
    assert!(e.contains("Baseline_Linear.dat:6") && e.contains("TrimCase") && e.contains("must be 1, 2, or 3"), "{e}");
    // Wind disturbances need the aerodynamics.
    let e = lin_error(&[], &[("NDisturbs", "1"), ("Disturbnc", "1")]);
    assert!(e.contains("Baseline_Linear.dat:15") && e.contains("NDisturbs") && e.contains("CompAero"), "{e}");
}

#[test]
fn mbc_of_a_two_bladed_model_is_refused_at_its_line() {
    let d = scratch();
    let (o, _) = linearize(&d.path().join("Test14.fst"));
    let text = std::fs::read_to_string(&o.lin_file).unwrap().replace("blade 3", "blade 2");
    let two = d.path().join("two.lin");
    std::fs::write(&two, text).unwrap();
    let e = curvefast::lin::eigen_of_file(&two).unwrap_err().to_string();
    assert!(e.contains("two.lin:31") && e.contains("Row/column") && e.contains("3 blades"), "{e}");
}

// ---------------------------------------------------------------- the scoreboard's Test14 row

/// `curvefast regress --tests 14 --root ROOT`: exit code and stdout.
fn regress14(root: &Path) -> (Option<i32>, String) {
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_curvefast"))
        .args(["regress", "--tests", "14", "--root"])
        .arg(root)
        .env("RUST_LOG", "error")
        .output()
        .unwrap();
    (o.status.code(), String::from_utf8_lossy(&o.stdout).to_string())
}

/// A project root whose `Test14.eig` has mode `mode` (1-based) scaled by `factor`.
fn root_with_eig(mode: usize, factor: f64) -> tempfile::TempDir {
    let d = tempfile::tempdir().unwrap();
    copy_dir(&root().join("legacy_inputs/fast-v7.00.01a-certtest"), &d.path().join("legacy_inputs/fast-v7.00.01a-certtest"));
    let refs = d.path().join("regression/fast-v7.00.01a");
    std::fs::create_dir_all(&refs).unwrap();
    let t = std::fs::read_to_string(root().join("regression/fast-v7.00.01a/Test14.eig")).unwrap();
    let at = t.find("ans =").unwrap();
    let mut out = t[..at].to_string();
    let mut k = 0;
    for l in t[at..].lines() {
        match l.trim().parse::<f64>() {
            Ok(f) => {
                k += 1;
                out.push_str(&format!("      {}\n", if k == mode { f * factor } else { f }));
            }
            Err(_) => out.push_str(&format!("{l}\n")),
        }
    }
    std::fs::write(refs.join("Test14.eig"), out).unwrap();
    d
}

#[test]
fn regress_scores_test14_frequencies_at_half_a_percent() {
    // The project's own references: a passing row in the scoreboard's format.
    let (code, out) = regress14(&root());
    let row = out.lines().find(|l| l.starts_with("Test14 ")).unwrap_or_else(|| panic!("no Test14 row:\n{out}"));
    assert!(row.starts_with("Test14  pass   freq ") && row.contains("14 modes, tolerance 0.5%"), "{row}");
    assert_eq!(code, Some(0), "{out}");
    // Mode 5 of the reference moved by 0.3%: still inside, and named as the worst mode.
    let (code, out) = regress14(root_with_eig(5, 1.003).path());
    assert_eq!(code, Some(0), "{out}");
    assert!(out.contains("Test14  pass ") && out.contains("(mode 5 "), "{out}");
    // By 0.7%: past 0.5%, the row fails and so does the exit code.
    let (code, out) = regress14(root_with_eig(5, 1.007).path());
    assert!(out.contains("Test14  fail ") && out.contains("(mode 5 "), "{out}");
    assert_eq!(code, Some(1), "{out}");
}

// ---------------------------------------------------------------- curvefast campbell

fn campbell(dir: &Path, rpm: &str, json: bool) -> std::process::Output {
    let mut c = std::process::Command::new(env!("CARGO_BIN_EXE_curvefast"));
    c.arg("campbell").arg(dir.join("Test14.fst")).args(["--rpm", rpm]).env("RUST_LOG", "error");
    if json {
        c.arg("--json");
    }
    c.output().unwrap()
}

#[test]
fn campbell_of_test14_tracks_tower_and_stiffening_collective_flap() {
    let d = scratch();
    let o = campbell(d.path(), "0:10:20", true);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let j: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let rpm: Vec<f64> = j["rpm"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(rpm, vec![0.0, 10.0, 20.0]);
    let modes = j["modes"].as_array().unwrap();
    let track = |name: &str| -> Vec<f64> {
        let m = modes.iter().find(|m| m["name"] == name).unwrap_or_else(|| panic!("no mode {name}: {modes:?}"));
        assert_eq!(m["damping_ratio"].as_array().unwrap().len(), 3);
        m["frequency_hz"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap_or_else(|| panic!("{name} lost: {m}"))).collect()
    };
    // At 0 rpm, the CertTest frequencies.
    let fa = track("1st tower fore-aft");
    let ss = track("1st tower side-to-side");
    for f in fa.iter().chain(&ss) {
        assert!((f / 0.4094 - 1.0).abs() < 0.03, "1st tower mode moved: {fa:?} {ss:?}");
    }
    let flap = track("rotor collective 1st flapwise");
    assert!((flap[0] - 1.2582).abs() < 0.005 * 1.2582, "{flap:?}");
    assert!(flap[1] > flap[0] * 1.005 && flap[2] > flap[1] * 1.01, "no centrifugal stiffening: {flap:?}");
    assert!(flap[2] < 1.6, "{flap:?}");
    // The CSV and the SVG beside the deck; the SVG with the per-rev lines.
    let csv = std::fs::read_to_string(d.path().join("Test14.campbell.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 4);
    let head: Vec<&str> = lines[0].split(',').collect();
    assert_eq!(head[0], "rpm");
    assert_eq!(head.len(), 1 + 2 * modes.len());
    assert!(head.contains(&"rotor collective 1st flapwise (Hz)") && head.contains(&"rotor collective 1st flapwise damping ratio (-)"));
    assert!(lines[1..].iter().all(|l| l.split(',').count() == head.len()));
    let svg = std::fs::read_to_string(d.path().join("Test14.campbell.svg")).unwrap();
    assert!(svg.starts_with("<svg") || svg.starts_with("<?xml"));
    assert!(svg.contains("1P") && svg.contains("3P") && svg.contains("6P"));
    // Deterministic: the same again, byte for byte.
    let again = campbell(d.path(), "0:10:20", true);
    assert_eq!(again.stdout, o.stdout);
    // Bad --rpm input.
    for (bad, why) in [("0:5", "2 field(s)"), ("0:0:10", "STEP must be positive"), ("20:5:10", "TO must be at least FROM"), ("x:1:2", "is not a number")] {
        let o = campbell(d.path(), bad, false);
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(e.contains("--rpm") && e.contains(why) && e.contains("FROM:STEP:TO"), "{bad}: {e}");
    }
}

#[test]
fn bench_lin_times_a_stored_deck_and_names_a_missing_one() {
    // `curvefast bench --lin` (the hook of tools/fast-v7/bench_lin.sh) linearizes each deck once.
    let d = scratch();
    let deck = stored_deck(d.path(), "dist");
    let missing = d.path().join("none.fst");
    let arg = format!("{},{}", deck.display(), missing.display());
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_curvefast")).args(["bench", "--lin", &arg]).output().unwrap();
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(1), "{out}");
    assert!(out.contains("T14_dist.fst: wall ") && out.contains(", CPU ") && out.contains("15 DOFs, 2 azimuth steps"), "{out}");
    assert!(out.lines().any(|l| l.contains("none.fst") && !l.contains("wall")), "{out}");
    assert!(!d.path().join("T14_dist.lin").exists(), "files go to a scratch folder");
}
