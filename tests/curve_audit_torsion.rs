//! Issue 6 audit: the aerodynamic pitching moment reaches the torsion DOF's generalised force
//! (section 3.4, `Loads::blade[k][j][2]` about te3). A constant pitching moment per unit length
//! on every element of a parked blade in vacuum, with only the torsion DOF free and heavy
//! torsion damping, settles at the static twist Q_T1 / K_T1. K_T1 is checked against the FE
//! torsion stiffness of the T1 eigenvector computed here from the blade file's GJStff alone
//! (exact for the straight blade, within 5% for the swept one, whose T1 also bends), and the
//! one-mode result against the exact static solution of the torsion bar (an energy bound: one
//! mode gives 10-30% less tip twist than the bar under a distributed torque; see
//! docs/curvefast-dynamics.md, Limits).

mod curve_dyn_support;
use curve_dyn_support::*;

use curvefast::input::blade::BladeFile;
use curvefast::output::calcouts::OutputInputs;
use curvefast::sim::{MemorySink, SimForcing};
use curvefast::structure::params::{Dofs, MAXDOF};
use curvefast::structure::rths::{Forcing, Loads, NoForcing, RtHS, StructInputs};

/// A constant pitching moment per unit length (N m/m) on every element of every blade, nothing else.
struct PitchingMoment(f64);
impl Forcing for PitchingMoment {
    fn control(&mut self, t: f64, q: &[f64; MAXDOF], qd: &[f64; MAXDOF], r: &curvefast::structure::OtherStates, i: &mut StructInputs, d: &mut Dofs) -> curvefast::Result<()> {
        NoForcing.control(t, q, qd, r, i, d)
    }
    fn loads(&mut self, t: f64, k: &RtHS, q: &[f64; MAXDOF], qd: &[f64; MAXDOF], l: &mut Loads) -> curvefast::Result<()> {
        NoForcing.loads(t, k, q, qd, l)?;
        l.CompAero = true;
        for b in l.blade.iter_mut() {
            for e in b.iter_mut() {
                *e = [0.0, 0.0, self.0];
            }
        }
        Ok(())
    }
}
impl SimForcing for PitchingMoment {
    fn output_inputs(&mut self, _: f64, _: &RtHS) -> OutputInputs {
        OutputInputs::default()
    }
}

/// The torsional stiffness of the T1 eigenvector from the blade file alone: the FE model's
/// straight elements between the root, the analysis nodes and the tip (positions from
/// PrecrvRef and PreswpRef), each with the mean GJ of its end nodes, and the twist rate of an
/// element the change of the rotation vector along its axis: K = Σ GJ (Δθ·e)² / ℓ.
/// Bending and axial strain energy of the eigenvector are left out (nil for a straight blade).
/// Also returns the nodes' distances from the root along the elements and the cumulative
/// torsional compliance Σ ℓ / GJ at each node, the exact static twist per unit torque.
fn fe_torsion(bf: &BladeFile, flex_l: f64, node_r: &[f64], phi: &[[[f64; 6]; 4]]) -> (f64, Vec<f64>) {
    let st = &bf.stations;
    let xs: Vec<f64> = st.iter().map(|s| s.BlFract).collect();
    let col = |f: &dyn Fn(&curvefast::input::blade::BladeStation) -> f64| -> Vec<f64> { st.iter().map(f).collect() };
    let gj = col(&|s| s.adams.as_ref().unwrap().GJStff);
    let h1 = col(&|s| s.adams.as_ref().unwrap().PrecrvRef);
    let h2 = col(&|s| s.adams.as_ref().unwrap().PreswpRef);
    let interp = |x: f64, ys: &[f64]| curvefast::fem::blade::interp(x, &xs, ys);
    // node 0 is the root; node j+1 is structural node j (analysis nodes then the tip)
    let frac: Vec<f64> = std::iter::once(0.0).chain(node_r.iter().map(|r| r / flex_l)).collect();
    let pos: Vec<[f64; 3]> = frac.iter().map(|&f| [interp(f, &h1), interp(f, &h2), f * flex_l]).collect();
    let g: Vec<f64> = frac.iter().map(|&f| interp(f, &gj)).collect();
    let rot = |i: usize| -> [f64; 3] { if i == 0 { [0.0; 3] } else { let p = &phi[i - 1][3]; [p[3], p[4], p[5]] } };
    let mut k = 0.0;
    let mut comp = vec![0.0];
    for i in 0..pos.len() - 1 {
        let d = [pos[i + 1][0] - pos[i][0], pos[i + 1][1] - pos[i][1], pos[i + 1][2] - pos[i][2]];
        let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let (a, b) = (rot(i), rot(i + 1));
        let tw = ((b[0] - a[0]) * d[0] + (b[1] - a[1]) * d[1] + (b[2] - a[2]) * d[2]) / l;
        let gje = 0.5 * (g[i] + g[i + 1]);
        k += gje * tw * tw / l;
        comp.push(comp[i] + l / gje);
    }
    (k, comp)
}

fn static_twist(file: &str, k_tol: f64) {
    let deck = test13();
    let mut bf = BladeFile::read(&data(file)).unwrap();
    // heavy damping so that the step load settles within a few torsion periods
    for (_, l) in bf.curve_ext.as_mut().unwrap().lines.iter_mut() {
        if l.contains("BldTrDmp") {
            *l = "  60.0   BldTrDmp    - heavy torsion damping for a static result (%)".into();
        }
    }
    let mut p = deck.primary.clone();
    vacuum(&mut p);
    p.FlapDOF1 = false;
    p.FlapDOF2 = false;
    p.EdgeDOF = false;
    p.TorsDOF = true;
    let t = turbine_with_blade(&deck, &bf, p).expect("turbine");
    let cb = t.blades.Curve[0].as_ref().expect("CurveFAST blade");
    let dof = t.dofs.DOF_BT[0][0];
    let nn = t.blades.BldNodes;
    let m0 = 1000.0; // N m per m of span

    // the FE torsion stiffness of T1, computed here from GJStff and the eigenvector
    let mut node_r = t.blades.RNodes.clone();
    node_r.push(t.blades.BldFlexL);
    let (k_fe, comp) = fe_torsion(&bf, t.blades.BldFlexL, &node_r, &cb.Phi);
    let k_t1 = cb.KB[3][3];
    eprintln!("{file}: K_T1 {k_t1:.6e} N m/rad, from GJStff {k_fe:.6e} ({:+.3}%)", 100.0 * (k_t1 / k_fe - 1.0));
    assert!((k_t1 / k_fe - 1.0).abs() < k_tol, "{file}: K_T1 = {k_t1} vs {k_fe} from GJStff");

    // generalised force for a moment along the element axis: Σ M_j DR_j ω_T1·te3, where
    // (undeflected, parked) te3 is the reference-axis tangent (h1', h2', 1)/|.|
    let mut q_t1 = 0.0;
    let mut work = 0.0; // Σ M_j θ_j of the exact static solution of the FE torsion bar
    for j in 0..nn {
        let s = cb.RefSlope[j];
        let n = (1.0 + s[0] * s[0] + s[1] * s[1]).sqrt();
        let ph = &cb.Phi[j][3];
        let w_axial = (ph[3] * s[0] + ph[4] * s[1] + ph[5]) / n;
        let mj = m0 * t.blades.DRNodes[j];
        q_t1 += mj * w_axial;
        // the moment at node j twists every node outboard of it by M_j × compliance(root..j)
        let theta_j: f64 = (0..nn).map(|i| m0 * t.blades.DRNodes[i] * comp[1 + i.min(j)]).sum();
        work += mj * theta_j;
    }
    let ritz = q_t1 / k_t1;

    let f = cb.Freq[3];
    let tmax = 8.0 / f;
    let mut sim = simulation(&t, 1.0 / (200.0 * f), tmax, &[]);
    let mut sink = MemorySink::default();
    let mut force = PitchingMoment(m0);
    while sim.time() < tmax - 1e-9 {
        sim.step(&mut force, &mut sink).expect("step");
    }
    let q = sim.integ.q()[dof];
    let qd = sim.integ.qd()[dof];
    let bar_tip: f64 = (0..nn).map(|i| m0 * t.blades.DRNodes[i] * comp[1 + i]).sum();
    eprintln!(
        "{file}: q_T1 {q:.6e} rad, Q/K_T1 {ritz:.6e} rad ({:+.3}%); torsion bar: tip twist {bar_tip:.4e} rad, work Σ Mθ {work:.4e} vs one-mode Q²/K {:.4e}",
        100.0 * (q / ritz - 1.0),
        q_t1 * q_t1 / k_fe
    );
    assert!(q > 0.0, "a positive moment about te3 twists the tip positively about the tip axis");
    assert!(qd.abs() * 2.0 * std::f64::consts::PI * f < 1e-3 * q.abs(), "not settled: q' = {qd}");
    assert!((q / ritz - 1.0).abs() < 1e-3, "{file}: {q} vs Q/K_T1 = {ritz}");
    assert!((q * k_fe / q_t1 - 1.0).abs() < k_tol, "{file}: {q} vs Q/K from GJStff = {}", q_t1 / k_fe);
    // minimum potential energy: the one-mode (Ritz) solution is stiffer than the exact
    // torsion bar, so its work Q²/K cannot exceed Σ M_j θ_j; it is 15-35% below it here,
    // since the free-vibration shape T1 is not the static shape of a distributed torque
    assert!(q_t1 * q_t1 / k_fe <= work * (1.0 + 1e-9), "Ritz work above the exact one");
}

#[test]
fn pitching_moment_gives_the_static_twist_straight() {
    static_twist("WP_Straight_CurveFAST_Blade.dat", 1e-6);
}

#[test]
fn pitching_moment_gives_the_static_twist_swept() {
    static_twist("WP_Swept0_CurveFAST_Blade.dat", 0.05);
}
