//! CurveFEM verification cases of Larwood (2009) section 2.3 and classical beam checks.

mod fem_support;

use std::f64::consts::{FRAC_PI_2, PI};

use curvefast::fem::assembly::{assemble, gravity_load};
use curvefast::fem::solve::{free_dofs, static_deflection};
use curvefast::fem::{modes, Formulation, ModeKind};
use fem_support::*;
use nalgebra::DVector;

const CANTILEVER: [f64; 3] = [1.875_104_068_711_961, 4.694_091_132_974_175, 7.854_757_438_237_613];

fn freqs_of(kind: ModeKind, list: &[curvefast::fem::Mode]) -> Vec<f64> {
    list.iter().filter(|m| m.kind == kind).map(|m| m.frequency_hz).collect()
}

#[test]
fn uniform_cantilever_bending_torsion_axial() {
    let (l, mu, eif, eie, ea, gj, jp) = (10.0, 3.0, 2.0e3, 8.0e3, 4.0e7, 1.5e3, 0.02);
    let m = straight(20, [0.0, 0.0, 0.0], [0.0, 0.0, 1.0], l, |_| uniform(mu, eif, eie, ea, gj, jp));
    let list = modes(&m, &[0.0; 3], Formulation::Real, 14).unwrap();
    let flap = freqs_of(ModeKind::Flap, &list);
    let edge = freqs_of(ModeKind::Edge, &list);
    let tors = freqs_of(ModeKind::Torsion, &list);
    for k in 0..3 {
        let f = |ei: f64| CANTILEVER[k].powi(2) / (2.0 * PI * l * l) * (ei / mu).sqrt();
        assert!(rel(flap[k], f(eif)) < 2e-4, "flap {k}: {} vs {}", flap[k], f(eif));
        assert!(rel(edge[k], f(eie)) < 2e-4, "edge {k}: {} vs {}", edge[k], f(eie));
    }
    for k in 0..2 {
        let want = (2 * k + 1) as f64 * PI / (2.0 * l) * (gj / jp).sqrt() / (2.0 * PI);
        assert!(rel(tors[k], want) < 3e-3, "torsion {k}: {} vs {want}", tors[k]);
    }
    // The first axial mode, from the full list of the stiffer model.
    let all = modes(&m, &[0.0; 3], Formulation::Real, 200).unwrap();
    let ax = freqs_of(ModeKind::Axial, &all);
    let want = PI / (2.0 * l) * (ea / mu).sqrt() / (2.0 * PI);
    assert!(rel(ax[0], want) < 1e-3, "axial {} vs {want}", ax[0]);
    // Normalisation: flap tip X = 1, edge tip Y = 1, torsion tip twist = 1.
    let tip = m.tip;
    for md in &list {
        match md.kind {
            ModeKind::Flap => assert!((md.shape[tip][0] - 1.0).abs() < 1e-12),
            ModeKind::Edge => assert!((md.shape[tip][1] - 1.0).abs() < 1e-12),
            ModeKind::Torsion => assert!((md.shape[tip][5] - 1.0).abs() < 1e-12),
            _ => {}
        }
    }
}

#[test]
fn mesh_convergence_is_fourth_order() {
    let err = |n: usize| {
        let m = straight(n, [0.0; 3], [0.0, 0.0, 1.0], 1.0, |_| uniform(1.0, 1.0, 4.0, 1e6, 1e3, 1e-3));
        let list = modes(&m, &[0.0; 3], Formulation::Real, 3).unwrap();
        let want = CANTILEVER[1].powi(2) / (2.0 * PI);
        rel(freqs_of(ModeKind::Flap, &list)[1], want)
    };
    let (e2, e4, e8) = (err(2), err(4), err(8));
    assert!(e2 > e4 && e4 > e8);
    // Hermite cubics converge as h^4 in frequency: halving the mesh divides the error ~16x.
    assert!(e4 / e8 > 10.0, "{e4} {e8}");
    assert!(e8 < 1e-4);
}

#[test]
fn global_matrices_symmetric_positive_definite() {
    let m = arc(8, [0.0, 0.0, 2.0], 5.0, 0.8, uniform(2.0, 3.0, 5.0, 100.0, 2.0, 0.1));
    let sys = assemble(&m, &[2.0, 0.3, 0.1]).unwrap();
    let free = free_dofs(&m);
    let red = |a: &nalgebra::DMatrix<f64>| nalgebra::DMatrix::from_fn(free.len(), free.len(), |i, j| a[(free[i], free[j])]);
    for a in [&sys.m, &sys.ke, &sys.kg, &sys.k_spin] {
        assert!((a - a.transpose()).abs().max() <= 1e-12 * a.abs().max());
    }
    assert!(red(&sys.m).cholesky().is_some());
    assert!(red(&sys.ke).cholesky().is_some());
    assert!(red(&sys.stiffness()).cholesky().is_some());
    // The full (unclamped) elastic stiffness is singular: six rigid-body modes.
    let ev = nalgebra::SymmetricEigen::new(sys.ke.clone()).eigenvalues;
    let scale = ev.abs().max();
    assert_eq!(ev.iter().filter(|v| v.abs() < 1e-10 * scale).count(), 6);
}

/// Kosmatka's curved cantilever (Fig. 2.6): aluminium 6061-T6, 1 in x 2 in section (2 in in
/// the plane of curvature), 20 in arc, 100 lb tip loads; references from Castigliano's
/// theorem on the exact arc (bending + extension in-plane, bending + torsion out-of-plane),
/// the curved-cantilever cases of Roark's tables.
#[test]
fn kosmatka_curved_cantilever_deflection() {
    let e = 10.0e6;
    let g = e / (2.0 * 1.33);
    let (area, i_in, i_out, j) = (2.0, 8.0 / 12.0, 2.0 / 12.0, 0.458);
    let sec = uniform(2.5e-4 * area, i_out * e, i_in * e, e * area, g * j, 2.5e-4 * (i_in + i_out));
    let len = 20.0;
    let p = 100.0;
    for deg in [0.0f64, 30.0, 60.0, 90.0] {
        let alpha = deg.to_radians();
        // Castigliano on the arc; Δ(φ) = tip - P(φ) in (Y, Z).
        let geom = |phi: f64| -> (f64, f64, f64) {
            if alpha == 0.0 {
                return (0.0, len * (1.0 - phi), 1.0); // φ is the span fraction for the straight beam
            }
            let r = len / alpha;
            let (yt, zt) = (r * (1.0 - alpha.cos()), r * alpha.sin());
            (yt - r * (1.0 - phi.cos()), zt - r * phi.sin(), r)
        };
        let tangent = |phi: f64| if alpha == 0.0 { (0.0, 1.0) } else { (phi.sin(), phi.cos()) };
        let range = if alpha == 0.0 { 1.0 } else { alpha };
        let ds = |phi: f64| if alpha == 0.0 { len } else { geom(phi).2 };
        let int = |f: &dyn Fn(f64) -> f64| simpson(f, 0.0, range, 4000);
        let _ = ds(0.0);
        // In-plane load FY: M = ΔY FZ - ΔZ FY, N = FY tY + FZ tZ.
        let ip = |fy: f64, fz: f64| {
            let dy = int(&|f| {
                let (ay, az, _) = geom(f);
                let (ty, tz) = tangent(f);
                let mm = ay * fz - az * fy;
                let n = fy * ty + fz * tz;
                (mm * -az / (e * i_in) + n * ty / (e * area)) * ds(f)
            });
            let dz = int(&|f| {
                let (ay, az, _) = geom(f);
                let (ty, tz) = tangent(f);
                let mm = ay * fz - az * fy;
                let n = fy * ty + fz * tz;
                (mm * ay / (e * i_in) + n * tz / (e * area)) * ds(f)
            });
            let rot = int(&|f| {
                let (ay, az, _) = geom(f);
                (ay * fz - az * fy) / (e * i_in) * ds(f)
            });
            (dy, dz, rot)
        };
        // Out-of-plane load FX: torque T = FX(ΔZ tY - ΔY tZ), bending Mb = FX(ΔZ tZ + ΔY tY).
        let dx_ref = int(&|f| {
            let (ay, az, _) = geom(f);
            let (ty, tz) = tangent(f);
            let t = az * ty - ay * tz;
            let mb = az * tz + ay * ty;
            (mb * mb / (e * i_out) + t * t / (g * j)) * p * ds(f)
        });
        for n in [6usize, 48] {
            let m = arc(n, [0.0, 0.0, 0.0], len, alpha, sec);
            let sys = assemble(&m, &[0.0; 3]).unwrap();
            let tip = m.tip;
            let tol = if n == 6 { 0.02 } else { 5e-4 };
            for (fy, fz) in [(p, 0.0), (0.0, p)] {
                let mut load = DVector::zeros(m.n_dof());
                load[6 * tip + 1] = fy;
                load[6 * tip + 2] = fz;
                let q = static_deflection(&m, &sys, &load, false).unwrap();
                let (dy, dz, rot) = ip(fy, fz);
                let scale = dy.abs().max(dz.abs());
                for (fe, an) in [(q[6 * tip + 1], dy), (q[6 * tip + 2], dz)] {
                    assert!((fe - an).abs() < tol * scale, "{deg} deg, n={n}, F=({fy},{fz}): {fe} vs {an}");
                }
                assert!((q[6 * tip + 3] - rot).abs() < tol * rot.abs().max(1e-5), "slope {deg} {n}: {} vs {rot}", q[6 * tip + 3]);
            }
            let mut load = DVector::zeros(m.n_dof());
            load[6 * tip] = p;
            let q = static_deflection(&m, &sys, &load, false).unwrap();
            assert!(rel(q[6 * tip], dx_ref) < tol, "out-of-plane {deg} deg n={n}: {} vs {dx_ref}", q[6 * tip]);
        }
        if deg == 0.0 {
            // Straight-beam closed forms: P L³ / 3EI and P L / EA.
            let (dy, dz, _) = ip(p, 0.0);
            assert!(rel(dy, p * len.powi(3) / (3.0 * e * i_in)) < 1e-9 && dz.abs() < 1e-12);
        }
    }
}

/// Table 2.2: the fixed-fixed 90° curved beam (Fig. 2.9), six elements: the dissertation's
/// finite-element frequencies 475, 1355 and 2231 Hz within 1%, and the converged mesh against
/// Kosmatka's 472.2 / 1343.8 / 2237.3 Hz.
#[test]
fn kosmatka_fixed_fixed_curved_beam_modes() {
    let e = 10.0e6;
    let g = e / (2.0 * 1.33);
    let rho = 0.0975 / 386.088; // 6061-T6: 0.0975 lb/in³
    let (area, i_in, i_out, j) = (2.0, 8.0 / 12.0, 2.0 / 12.0, 0.458);
    let sec = uniform(rho * area, i_out * e, i_in * e, e * area, g * j, rho * (i_in + i_out));
    let run = |n: usize| {
        let mut m = arc(n, [0.0, 0.0, 10.0], 20.0, FRAC_PI_2, sec);
        let last = m.nodes.len() - 1;
        m.clamped = vec![0, last];
        m.tip = last / 2;
        modes(&m, &[0.0; 3], Formulation::Real, 3).unwrap()
    };
    let six = run(6);
    for (md, want) in six.iter().zip([475.0, 1355.0, 2231.0]) {
        assert!(rel(md.frequency_hz, want) < 0.01, "{} vs {want}", md.frequency_hz);
    }
    // Out-of-plane modes store their energy in flap bending and torsion, the in-plane one not.
    assert!(six[0].energy.edge + six[0].energy.axial < 0.01);
    assert!(six[2].energy.flap + six[2].energy.torsion < 0.01);
    let fine = run(48);
    for (md, want) in fine.iter().zip([472.2, 1343.8, 2237.3]) {
        assert!(rel(md.frequency_hz, want) < 0.012, "{} vs Kosmatka {want}", md.frequency_hz);
    }
}

/// Section 2.3.3: the rotating tapered beam (Fig. 2.10; E = 1e7 psi, ρ = 0.00305 slug/in³,
/// 20 in long, width 4 -> 2 in, depth 2 -> 1 in), flapwise modes at 0-900 rpm against an
/// independent Rayleigh-Ritz solution.
#[test]
fn rotating_tapered_beam_against_rayleigh_ritz() {
    let (e, rho, l) = (1.0e7, 0.00305 / 12.0, 20.0);
    let width = |x: f64| 4.0 - 2.0 * x / l;
    let depth = |x: f64| 2.0 - x / l;
    let mass = |x: f64| rho * width(x) * depth(x);
    let ei = |x: f64| e * width(x) * depth(x).powi(3) / 12.0;
    let m = straight(40, [0.0; 3], [0.0, 0.0, 1.0], l, |t| {
        let x = t * l;
        let (b, h) = (width(x), depth(x));
        uniform(mass(x), ei(x), e * h * b.powi(3) / 12.0, e * b * h, 0.3 * e * b * h * h, rho * b * h * (b * b + h * h) / 12.0)
    });
    let rr = RayleighRitz { length: l, hub: 0.0, mass: &mass, ei: &ei, axial_share: 1.0, softening: 0.0, terms: 12 };
    let mut previous = [0.0; 3];
    for rpm in [0.0, 300.0, 600.0, 900.0] {
        let w = rpm * PI / 30.0;
        let fe = modes(&m, &[w, 0.0, 0.0], Formulation::Real, 10).unwrap();
        let flap = freqs_of(ModeKind::Flap, &fe);
        let reference = rr.frequencies(w);
        for k in 0..3 {
            let f = flap[k] * 2.0 * PI;
            assert!(rel(f, reference[k]) < 2e-3, "{rpm} rpm mode {k}: FE {f} rad/s vs RR {}", reference[k]);
            assert!(f > previous[k], "centrifugal stiffening");
            previous[k] = f;
        }
    }
}

/// Section 2.3.4, Leung and Fung's horizontal cantilever (four elements, as in Fig. 2.13):
/// zero-speed frequencies against the closed form; with spin, flap modes follow the
/// Rayleigh-Ritz solution, in-plane modes obey ω_edge² = ω_flap² - Ω² (real formulation) and
/// the Coriolis coupling of the Meirovitch formulation lowers them further.
#[test]
fn leung_horizontal_cantilever() {
    let sec = uniform(1.0, 1.0, 1.0, 1.0e4, 1.0, 1.0e-3);
    let m4 = straight(4, [0.0; 3], [0.0, 0.0, 1.0], 1.0, |_| sec);
    let zero = modes(&m4, &[0.0; 3], Formulation::Gyroscopic, 4).unwrap();
    for (k, md) in zero.iter().enumerate() {
        let want = CANTILEVER[k / 2].powi(2);
        assert!(rel(md.frequency_hz * 2.0 * PI, want) < 5e-3, "{k}: {} vs {want}", md.frequency_hz * 2.0 * PI);
    }
    let m = straight(20, [0.0; 3], [0.0, 0.0, 1.0], 1.0, |_| sec);
    let one = |_: f64| 1.0;
    let rr = RayleighRitz { length: 1.0, hub: 0.0, mass: &one, ei: &one, axial_share: 1.0, softening: 0.0, terms: 12 };
    for spin in [5.0, 10.0, 20.0] {
        let real = modes(&m, &[spin, 0.0, 0.0], Formulation::Real, 6).unwrap();
        let gyro = modes(&m, &[spin, 0.0, 0.0], Formulation::Gyroscopic, 6).unwrap();
        let flap = freqs_of(ModeKind::Flap, &real);
        let edge = freqs_of(ModeKind::Edge, &real);
        let reference = rr.frequencies(spin);
        for k in 0..2 {
            let (f, e) = (flap[k] * 2.0 * PI, edge[k] * 2.0 * PI);
            assert!(rel(f, reference[k]) < 1e-3, "spin {spin} flap {k}: {f} vs {}", reference[k]);
            assert!(rel(e * e, f * f - spin * spin) < 1e-6, "edge {k}");
        }
        // Out-of-plane (flap) motion has no Coriolis coupling for a radial beam.
        let gflap = freqs_of(ModeKind::Flap, &gyro);
        let gedge = freqs_of(ModeKind::Edge, &gyro);
        assert!(rel(gflap[0], flap[0]) < 1e-6, "{} {}", gflap[0], flap[0]);
        assert!(gedge[0] <= edge[0] * (1.0 + 1e-9));
    }
}

/// Section 2.3.4, the inclined cantilever at 45° to the rotor axis: zero-speed closed form,
/// real-formulation trends against Rayleigh-Ritz with the inclined centrifugal field, and the
/// Meirovitch formulation against the eigenvalues of the first-order state matrix.
#[test]
fn leung_inclined_cantilever() {
    let c = FRAC_PI_2.sin() / 2f64.sqrt(); // cos 45°
    let sec = uniform(1.0, 1.0, 1.0, 1.0e4, 1.0, 1.0e-3);
    let m = straight(20, [0.0; 3], [c, 0.0, c], 1.0, |_| sec);
    let zero = modes(&m, &[0.0; 3], Formulation::Real, 4).unwrap();
    for (k, md) in zero.iter().enumerate() {
        assert!(rel(md.frequency_hz * 2.0 * PI, CANTILEVER[k / 2].powi(2)) < 2e-4);
    }
    let one = |_: f64| 1.0;
    for spin in [1.0, 3.0, 5.0] {
        let real = modes(&m, &[spin, 0.0, 0.0], Formulation::Real, 4).unwrap();
        // In the plane of the rotor axis (flap, principal x): tension Ω²(L² - x²)/4, softening Ω²/2.
        let rr_in = RayleighRitz { length: 1.0, hub: 0.0, mass: &one, ei: &one, axial_share: 0.5, softening: 0.5, terms: 12 };
        // Normal to it (edge, principal y = j2): softening Ω².
        let rr_out = RayleighRitz { length: 1.0, hub: 0.0, mass: &one, ei: &one, axial_share: 0.5, softening: 1.0, terms: 12 };
        let flap = freqs_of(ModeKind::Flap, &real);
        let edge = freqs_of(ModeKind::Edge, &real);
        assert!(rel(flap[0] * 2.0 * PI, rr_in.frequencies(spin)[0]) < 1e-3);
        assert!(rel(edge[0] * 2.0 * PI, rr_out.frequencies(spin)[0]) < 1e-3);
    }
    // Meirovitch's 2n formulation against the first-order state matrix eigenvalues.
    let m4 = straight(4, [0.0; 3], [c, 0.0, c], 1.0, |_| sec);
    let w = [5.0, 0.0, 0.0];
    let sys = assemble(&m4, &w).unwrap();
    let free = free_dofs(&m4);
    let n = free.len();
    let red = |a: &nalgebra::DMatrix<f64>| nalgebra::DMatrix::from_fn(n, n, |i, j| a[(free[i], free[j])]);
    let (mm, kk, gg) = (red(&sys.m), red(&sys.stiffness()), red(&sys.g) * 2.0);
    let minv = mm.clone().try_inverse().unwrap();
    let mut a = nalgebra::DMatrix::zeros(2 * n, 2 * n);
    a.view_mut((0, n), (n, n)).copy_from(&nalgebra::DMatrix::identity(n, n));
    a.view_mut((n, 0), (n, n)).copy_from(&(-&minv * &kk));
    a.view_mut((n, n), (n, n)).copy_from(&(-&minv * &gg));
    let mut imag: Vec<f64> = a.complex_eigenvalues().iter().map(|z| z.im).filter(|v| *v > 0.0).collect();
    imag.sort_by(|x, y| x.total_cmp(y));
    let gyro = modes(&m4, &w, Formulation::Gyroscopic, 4).unwrap();
    for (k, md) in gyro.iter().enumerate() {
        assert!(rel(md.frequency_hz * 2.0 * PI, imag[k]) < 1e-6, "{k}: {} vs {}", md.frequency_hz * 2.0 * PI, imag[k]);
    }
    let real = modes(&m4, &w, Formulation::Real, 4).unwrap();
    assert!((gyro[1].frequency_hz - real[1].frequency_hz).abs() > 1e-4 * real[1].frequency_hz, "Coriolis must matter");
}

/// Section 2.3.4, Leung and Fung's L-beams (Fig. 2.16) with 90° and 30° bends in the plane
/// of rotation: zero-speed frequencies converge with the mesh (h⁴), the frequencies rise with
/// spin, and the Meirovitch and real formulations agree at zero speed.
#[test]
fn leung_l_beams() {
    use curvefast::fem::{Element, Model, Node};
    let sec = uniform(1.0, 1.0e3, 1.0e3, 1.0e6, 8.0e2, 1.0e-2);
    let build = |n: usize, bend_deg: f64| {
        let b = bend_deg.to_radians();
        let mut nodes = Vec::new();
        for i in 0..=n {
            nodes.push(Node { pos: [0.0, 0.0, i as f64 / n as f64], section: sec, twist: 0.0 });
        }
        // Second arm from B, turned by the bend angle toward +j2 in the plane of rotation.
        let dir = [0.0, b.sin(), b.cos()];
        for i in 1..=n {
            let t = i as f64 / n as f64;
            nodes.push(Node { pos: [0.0, dir[1] * t, 1.0 + dir[2] * t], section: sec, twist: 0.0 });
        }
        let elements = (1..nodes.len()).map(|i| Element { a: i - 1, b: i }).collect();
        let tip = nodes.len() - 1;
        Model { nodes, elements, clamped: vec![0], tip }
    };
    for bend in [90.0, 30.0] {
        let f = |n: usize| modes(&build(n, bend), &[0.0; 3], Formulation::Real, 3).unwrap();
        let (c, m, fine) = (f(2), f(4), f(16));
        for k in 0..3 {
            let (e2, e4) = (rel(c[k].frequency_hz, fine[k].frequency_hz), rel(m[k].frequency_hz, fine[k].frequency_hz));
            assert!(e4 < e2 && e4 < 2e-3, "bend {bend} mode {k}: {e2} {e4}");
        }
        let model = build(6, bend);
        let g0 = modes(&model, &[0.0; 3], Formulation::Gyroscopic, 3).unwrap();
        let r0 = modes(&model, &[0.0; 3], Formulation::Real, 3).unwrap();
        for k in 0..3 {
            assert!(rel(g0[k].frequency_hz, r0[k].frequency_hz) < 1e-8, "{} {}", g0[k].frequency_hz, r0[k].frequency_hz);
        }
        // Out-of-plane motion (flap bending and torsion) stiffens with spin; in-plane motion is
        // softened further by the Coriolis coupling that only the gyroscopic form keeps.
        let out_of_plane = |list: &[curvefast::fem::Mode]| {
            list.iter().find(|m| m.energy.flap + m.energy.torsion > 0.5).map(|m| m.frequency_hz).unwrap()
        };
        let in_plane = |list: &[curvefast::fem::Mode]| {
            list.iter().find(|m| m.energy.edge + m.energy.axial > 0.5).map(|m| m.frequency_hz).unwrap()
        };
        let mut prev = out_of_plane(&r0);
        for spin in [8.0, 16.0, 28.0] {
            let g = modes(&model, &[spin, 0.0, 0.0], Formulation::Gyroscopic, 3).unwrap();
            let r = modes(&model, &[spin, 0.0, 0.0], Formulation::Real, 3).unwrap();
            let f = out_of_plane(&g);
            assert!(f > prev, "bend {bend}: out-of-plane mode stiffens with spin");
            assert!(rel(f, out_of_plane(&r)) < 1e-6, "no Coriolis coupling out of the plane of rotation");
            assert!(in_plane(&g) < in_plane(&r));
            prev = f;
        }
    }
}

/// Section 2.3.5, Wang and Mahrenholtz's rotating curved beam: EI/(ρA L⁴) = 1, in-plane
/// curvature 0.6 (arc length / radius), 20 elements, other stiffnesses 1000x; out-of-plane
/// modes. The straight beam follows the Rayleigh-Ritz solution; curvature changes the first
/// mode little and lowers the second.
#[test]
fn wang_mahrenholtz_rotating_curved_beam() {
    let sec = uniform(1.0, 1.0, 1.0e3, 1.0e3, 1.0e3, 1.0e-3);
    let straight_m = arc(20, [0.0; 3], 1.0, 0.0, sec);
    let curved = arc(20, [0.0; 3], 1.0, 0.6, sec);
    let one = |_: f64| 1.0;
    let rr = RayleighRitz { length: 1.0, hub: 0.0, mass: &one, ei: &one, axial_share: 1.0, softening: 0.0, terms: 12 };
    for spin in [0.0, 2.0, 5.0, 10.0] {
        let w = [spin, 0.0, 0.0];
        let s = freqs_of(ModeKind::Flap, &modes(&straight_m, &w, Formulation::Real, 4).unwrap());
        let c = modes(&curved, &w, Formulation::Real, 4).unwrap();
        let cf: Vec<f64> = c.iter().filter(|m| m.energy.flap + m.energy.torsion > 0.9).map(|m| m.frequency_hz).collect();
        let reference = rr.frequencies(spin);
        for k in 0..2 {
            assert!(rel(s[k] * 2.0 * PI, reference[k]) < 1e-3, "straight {spin} {k}");
        }
        assert!(rel(cf[0], s[0]) < 0.03, "first mode: curved {} straight {}", cf[0], s[0]);
        assert!(cf[1] < s[1], "second mode lower for the curved beam at {spin} rad/s");
    }
}

#[test]
fn gravity_and_centrifugal_static_deflection() {
    // Uniform cantilever under its own weight: tip deflection q L⁴ / 8EI.
    let (l, mu, ei) = (5.0, 2.0, 300.0);
    let m = straight(10, [0.0; 3], [0.0, 0.0, 1.0], l, |_| uniform(mu, ei, ei, 1e6, 1e3, 0.01));
    let sys = assemble(&m, &[0.0; 3]).unwrap();
    let load = gravity_load(&m, &sys.frames, &[-9.81, 0.0, 0.0]);
    let q = static_deflection(&m, &sys, &load, false).unwrap();
    let want = -9.81 * mu * l.powi(4) / (8.0 * ei);
    assert!(rel(q[6 * m.tip], want) < 1e-9);
    // Spinning: the centrifugal load stretches the beam by ∫T/EA = μΩ²L³/(3EA).
    let w = [4.0, 0.0, 0.0];
    let sys = assemble(&m, &w).unwrap();
    let q = static_deflection(&m, &sys, &DVector::zeros(m.n_dof()), true).unwrap();
    let want = mu * 16.0 * l.powi(3) / (3.0 * 1e6);
    assert!(rel(q[6 * m.tip + 2], want) < 2e-3, "{} vs {want}", q[6 * m.tip + 2]);
}

/// Pitch and precone (future work in the dissertation): a 45° precone with the blade along j3
/// is the inclined cantilever of section 2.3.4, and a 90° pitch turns j2 onto the rotor axis
/// so that the edge and flap families trade their spin softening.
#[test]
fn pitch_and_precone() {
    use curvefast::fem::rotation_vector;
    let sec = uniform(1.0, 1.0, 1.0, 1.0e4, 1.0, 1.0e-3);
    let c = 0.5f64.sqrt();
    let rpm = 5.0 * 30.0 / PI; // Ω = 5 rad/s
    let inclined = straight(10, [0.0; 3], [c, 0.0, c], 1.0, |_| sec);
    let coned = straight(10, [0.0; 3], [0.0, 0.0, 1.0], 1.0, |_| sec);
    for form in [Formulation::Real, Formulation::Gyroscopic] {
        let a = modes(&inclined, &[5.0, 0.0, 0.0], form, 4).unwrap();
        let b = modes(&coned, &rotation_vector(rpm, 0.0, FRAC_PI_2 / 2.0), form, 4).unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert!(rel(x.frequency_hz, y.frequency_hz) < 1e-9, "{form:?}: {} vs {}", x.frequency_hz, y.frequency_hz);
        }
    }
    let radial = straight(10, [0.0, 0.0, 0.5], [0.0, 0.0, 1.0], 1.0, |_| uniform(1.0, 1.0, 3.0, 1.0e4, 1.0, 1.0e-3));
    let p0 = modes(&radial, &rotation_vector(rpm, 0.0, 0.0), Formulation::Real, 4).unwrap();
    let p90 = modes(&radial, &rotation_vector(rpm, FRAC_PI_2, 0.0), Formulation::Real, 4).unwrap();
    let (f0, e0) = (freqs_of(ModeKind::Flap, &p0)[0], freqs_of(ModeKind::Edge, &p0)[0]);
    let (f90, e90) = (freqs_of(ModeKind::Flap, &p90)[0], freqs_of(ModeKind::Edge, &p90)[0]);
    // ω² shifts by exactly Ω² between the softened and unsoftened direction.
    let w2 = |f: f64| (2.0 * PI * f).powi(2);
    assert!(rel(w2(f0) - w2(f90), 25.0) < 1e-6, "flap: {}", w2(f0) - w2(f90));
    assert!(rel(w2(e90) - w2(e0), 25.0) < 1e-6, "edge: {}", w2(e90) - w2(e0));
}
