//! Global matrices in the pitched j system (eqs. 2.28, 2.32): element matrices rotated by
//! [R] and added at the shared nodes, as CurveFEM's taper_* routines do (appendix B).

use nalgebra::{DMatrix, DVector};

use super::elements::{self, AxialForce, Mat12, Mat3, Vec12, Vec3};
use super::geometry::{centrifugal, element_frame, skew, Frame, Model};
use crate::error::{Error, Result};

/// The assembled system for one rotor speed (all 6 DOFs of every node, clamps not removed).
#[derive(Debug, Clone)]
pub struct System {
    /// Consistent mass [M].
    pub m: DMatrix<f64>,
    /// Elastic stiffness [K_e].
    pub ke: DMatrix<f64>,
    /// Axial-force (centrifugal) stiffness [K_g].
    pub kg: DMatrix<f64>,
    /// Spin-softening matrix [K_Ω] (enters with a minus sign, eq. 2.59).
    pub k_spin: DMatrix<f64>,
    /// Gyroscopic matrix [G] (skew; the equation of motion carries 2[G], eq. 2.51).
    pub g: DMatrix<f64>,
    /// Centrifugal load {F_Ω} of eq. 2.38.
    pub f_centrifugal: DVector<f64>,
    /// Element frames, in the model's element order.
    pub frames: Vec<Frame>,
    /// Axial force of each element (eq. 2.46).
    pub axial: Vec<AxialForce>,
}

impl System {
    /// K = K_e + K_g - K_Ω (eq. 2.59).
    pub fn stiffness(&self) -> DMatrix<f64> {
        &self.ke + &self.kg - &self.k_spin
    }
}

/// 12x12 block-diagonal [R] taking the element's j-system DOFs to its local DOFs.
pub fn block_transform(r: &Mat3) -> Mat12 {
    let mut t = Mat12::zeros();
    for b in 0..4 {
        t.fixed_view_mut::<3, 3>(3 * b, 3 * b).copy_from(r);
    }
    t
}

fn dofs(a: usize, b: usize) -> [usize; 12] {
    let mut d = [0; 12];
    for k in 0..6 {
        d[k] = 6 * a + k;
        d[6 + k] = 6 * b + k;
    }
    d
}

fn add(global: &mut DMatrix<f64>, local: &Mat12, t: &Mat12, d: &[usize; 12]) {
    let g = t.transpose() * local * t;
    for i in 0..12 {
        for j in 0..12 {
            global[(d[i], d[j])] += g[(i, j)];
        }
    }
}

fn add_vec(global: &mut DVector<f64>, local: &Vec12, t: &Mat12, d: &[usize; 12]) {
    let g = t.transpose() * local;
    for i in 0..12 {
        global[d[i]] += g[i];
    }
}

/// The frames of every element ([Λ2][Λ1], section 2.2.1; twist = mean of the end twists).
pub fn frames(model: &Model) -> Result<Vec<Frame>> {
    let n = model.nodes.len();
    model
        .elements
        .iter()
        .enumerate()
        .map(|(k, e)| {
            if e.a >= n || e.b >= n || e.a == e.b {
                return Err(Error::Unsupported(format!("element {} names nodes {}-{} of {n}", k + 1, e.a + 1, e.b + 1)));
            }
            let (na, nb) = (&model.nodes[e.a], &model.nodes[e.b]);
            element_frame(&na.pos, &nb.pos, 0.5 * (na.twist + nb.twist), &format!("element {} (nodes {}-{})", k + 1, e.a + 1, e.b + 1))
        })
        .collect()
}

/// Axial force in every element from the centrifugal load (eqs. 2.39-2.47).
///
/// F0, the tension at the inboard node, is the component along the element of the resultant
/// centrifugal force on everything outboard of that node; for a straight blade this is the
/// running sum of eq. 2.43, and on a curved or bent frame it keeps the tension of each member
/// consistent with the loads of the members beyond it.
pub fn axial_forces(model: &Model, frames: &[Frame], w: &[f64; 3]) -> Result<Vec<AxialForce>> {
    let ne = model.elements.len();
    let spinning = w.iter().any(|x| *x != 0.0);
    if !spinning {
        return Ok(vec![AxialForce::constant(0.0); ne]);
    }
    if model.clamped.len() != 1 {
        return Err(Error::Unsupported(
            "a spinning model needs exactly one clamped node (the axial force of eq. 2.43 is \
             found by integrating from the free end)"
                .into(),
        ));
    }
    let s = centrifugal(w);
    // Children of each element: the elements that start where it ends.
    let children: Vec<Vec<usize>> = model
        .elements
        .iter()
        .map(|e| (0..ne).filter(|&c| model.elements[c].a == e.b).collect())
        .collect();
    // Resultant centrifugal force of each element's own mass.
    let own: Vec<Vec3> = model
        .elements
        .iter()
        .zip(frames)
        .map(|(e, f)| {
            let (ma, mb) = (model.nodes[e.a].section.mass, model.nodes[e.b].section.mass);
            let l = f.length;
            let ra = Vec3::from(model.nodes[e.a].pos);
            let m0 = l * (ma + mb) / 2.0;
            let m1 = l * l * (ma + 2.0 * mb) / 6.0;
            s * (ra * m0 + f.axis() * m1)
        })
        .collect();
    // Outboard resultant of each element: its own load plus its children's (memoised
    // recursion; a path longer than the element count means the connectivity loops).
    fn resultant(e: usize, depth: usize, children: &[Vec<usize>], own: &[Vec3], memo: &mut [Option<Vec3>]) -> Result<Vec3> {
        if let Some(v) = memo[e] {
            return Ok(v);
        }
        if depth > own.len() {
            return Err(Error::Unsupported("the element connectivity has a loop".into()));
        }
        let mut total = own[e];
        for &c in &children[e] {
            total += resultant(c, depth + 1, children, own, memo)?;
        }
        memo[e] = Some(total);
        Ok(total)
    }
    let mut sub: Vec<Option<Vec3>> = vec![None; ne];
    for e in 0..ne {
        resultant(e, 0, &children, &own, &mut sub)?;
    }
    Ok(model
        .elements
        .iter()
        .enumerate()
        .map(|(k, e)| {
            let f = &frames[k];
            let ax = f.axis();
            let ra = Vec3::from(model.nodes[e.a].pos);
            let a = ax.dot(&(s * ra));
            let b = ax.dot(&(s * ax));
            let f0 = ax.dot(&sub[k].unwrap());
            AxialForce::new(f0, a, b, model.nodes[e.a].section.mass, model.nodes[e.b].section.mass, f.length)
        })
        .collect())
}

/// Assembles every matrix of eqs. 2.24-2.32 for the rotation vector `w` (rad/s, j components).
pub fn assemble(model: &Model, w: &[f64; 3]) -> Result<System> {
    let n = model.n_dof();
    let frames = frames(model)?;
    let axial = axial_forces(model, &frames, w)?;
    let (s, om) = (centrifugal(w), skew(w));
    let mut sys = System {
        m: DMatrix::zeros(n, n),
        ke: DMatrix::zeros(n, n),
        kg: DMatrix::zeros(n, n),
        k_spin: DMatrix::zeros(n, n),
        g: DMatrix::zeros(n, n),
        f_centrifugal: DVector::zeros(n),
        frames: Vec::new(),
        axial: Vec::new(),
    };
    for (k, e) in model.elements.iter().enumerate() {
        let f = &frames[k];
        let (sa, sb) = (&model.nodes[e.a].section, &model.nodes[e.b].section);
        let l = f.length;
        let t = block_transform(&f.r);
        let d = dofs(e.a, e.b);
        add(&mut sys.m, &elements::mass(l, sa, sb), &t, &d);
        add(&mut sys.ke, &elements::elastic(l, sa, sb), &t, &d);
        add(&mut sys.kg, &elements::axial_force_stiffness(l, &axial[k]), &t, &d);
        let rs = f.r * s * f.r.transpose();
        let rw = f.r * om * f.r.transpose();
        add(&mut sys.k_spin, &elements::spin_stiffness(l, sa, sb, &rs), &t, &d);
        add(&mut sys.g, &elements::gyroscopic(l, sa, sb, &rw), &t, &d);
        // Centrifugal acceleration S r(s), r = r_a + s·axis: linear along the element.
        let ra = Vec3::from(model.nodes[e.a].pos);
        let acc0 = f.r * (s * ra);
        let dacc = f.r * (s * f.axis()) * l;
        add_vec(&mut sys.f_centrifugal, &elements::mass_load(l, sa, sb, &acc0, &dacc), &t, &d);
    }
    sys.frames = frames;
    sys.axial = axial;
    Ok(sys)
}

/// Consistent load vector of a uniform acceleration field (gravity, m/s², j components).
pub fn gravity_load(model: &Model, frames: &[Frame], g: &[f64; 3]) -> DVector<f64> {
    let mut out = DVector::zeros(model.n_dof());
    let gv = Vec3::from(*g);
    for (k, e) in model.elements.iter().enumerate() {
        let f = &frames[k];
        let t = block_transform(&f.r);
        let acc0 = f.r * gv;
        let fl = elements::mass_load(f.length, &model.nodes[e.a].section, &model.nodes[e.b].section, &acc0, &Vec3::zeros());
        add_vec(&mut out, &fl, &t, &dofs(e.a, e.b));
    }
    out
}

/// The global axial-reduction matrices of eqs. 3.11-3.13: for each node, the sum over the
/// elements between the clamp and that node of the element matrix of appendix A.6 in j
/// components, so that the shortening at node k is ½ qᵀ [K_AxRed(k)] q.
pub fn axial_reduction_matrices(model: &Model) -> Result<Vec<DMatrix<f64>>> {
    let frames = frames(model)?;
    let n = model.n_dof();
    let mut per_element = Vec::with_capacity(model.elements.len());
    for (k, e) in model.elements.iter().enumerate() {
        let mut m = DMatrix::zeros(n, n);
        let f = &frames[k];
        add(&mut m, &elements::axial_reduction(f.length), &block_transform(&f.r), &dofs(e.a, e.b));
        per_element.push(m);
    }
    let mut out = vec![DMatrix::zeros(n, n); model.nodes.len()];
    for (node, acc) in out.iter_mut().enumerate() {
        // Walk from the node back to a clamp along the inboard elements.
        let mut cur = node;
        let mut guard = 0;
        while !model.clamped.contains(&cur) {
            let Some(k) = model.elements.iter().position(|e| e.b == cur) else { break };
            *acc += &per_element[k];
            cur = model.elements[k].a;
            guard += 1;
            if guard > model.elements.len() {
                return Err(Error::Unsupported("the element connectivity has a loop".into()));
            }
        }
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::super::elements::Section;
    use super::super::geometry::Node;
    use super::*;

    fn beam(n: usize, hub: f64, len: f64, dir: [f64; 3]) -> Model {
        let sec = Section { mass: 2.0, ei_flap: 10.0, ei_edge: 20.0, ea: 1e4, gj: 5.0, polar: 0.01 };
        let nodes = (0..=n)
            .map(|i| {
                let r = len * i as f64 / n as f64;
                Node { pos: [dir[0] * r, dir[1] * r, hub + dir[2] * r], section: sec, twist: 0.0 }
            })
            .collect();
        Model::chain(nodes)
    }

    #[test]
    fn axial_force_of_uniform_rotating_beam() {
        // T(r) = μΩ²(R² - r²)/2 for a radial beam from the axis (hub 0).
        let m = beam(4, 0.0, 8.0, [0.0, 0.0, 1.0]);
        let w = [3.0, 0.0, 0.0];
        let fr = frames(&m).unwrap();
        let ax = axial_forces(&m, &fr, &w).unwrap();
        for (k, a) in ax.iter().enumerate() {
            let r0 = 2.0 * k as f64;
            for s in [0.0, 0.7, 2.0] {
                let r = r0 + s;
                let want = 2.0 * 9.0 * (64.0 - r * r) / 2.0;
                assert!((a.at(s) - want).abs() < 1e-9 * want.max(1.0), "{k} {s}");
            }
        }
    }

    #[test]
    fn global_matrices_symmetric_and_rigid() {
        let mut m = beam(5, 1.0, 5.0, [0.3, 0.2, 0.93]);
        m.nodes[2].pos[0] += 0.2;
        let sys = assemble(&m, &[1.1, 0.3, 0.2]).unwrap();
        for a in [&sys.m, &sys.ke, &sys.kg, &sys.k_spin] {
            assert!((a - a.transpose()).abs().max() < 1e-10 * a.abs().max());
        }
        assert!((&sys.g + sys.g.transpose()).abs().max() < 1e-12 * sys.g.abs().max());
        // Rigid translation and rotation of the whole frame store no elastic energy.
        let n = m.nodes.len();
        for mode in 0..6 {
            let mut q = DVector::zeros(6 * n);
            let th = Vec3::new(0.1, -0.2, 0.3);
            for (i, node) in m.nodes.iter().enumerate() {
                let p = Vec3::from(node.pos);
                if mode < 3 {
                    q[6 * i + mode] = 1.0;
                } else {
                    let mut axis = Vec3::zeros();
                    axis[mode - 3] = th[mode - 3];
                    let u = axis.cross(&p);
                    for k in 0..3 {
                        q[6 * i + k] = u[k];
                        q[6 * i + 3 + k] = axis[k];
                    }
                }
            }
            let f = &sys.ke * &q;
            assert!(f.abs().max() < 1e-9 * sys.ke.abs().max(), "rigid mode {mode}");
        }
        // Total centrifugal force equals Σ m S r_cg: check against the resultant of element 1..
        let s = centrifugal(&[1.1, 0.3, 0.2]);
        let mut total = Vec3::zeros();
        for (k, e) in m.elements.iter().enumerate() {
            let f = &sys.frames[k];
            let mass = f.length * 2.0;
            let mid = (Vec3::from(m.nodes[e.a].pos) + Vec3::from(m.nodes[e.b].pos)) / 2.0;
            total += s * mid * mass;
        }
        for d in 0..3 {
            let sum: f64 = (0..n).map(|i| sys.f_centrifugal[6 * i + d]).sum();
            assert!((sum - total[d]).abs() < 1e-10 * total.norm());
        }
    }
}
