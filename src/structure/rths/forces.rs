//! RtHS's forces and moments (FAST v7 RtHS after the load calculation, before the solve):
//! the partial forces and moments and their QD2T-independent parts body by body, from the
//! blades and hub inward to the platform, then the generalized active and inertia forces
//! that fill the augmented matrix `AugMat = [M | f]` of the enabled DOFs.
//!
//! The partial forces and moments are built in place for the enabled DOFs only (all that the
//! solve and CalcOuts read); the other entries are left as they were.

#![allow(non_snake_case)]

use super::*;

/// One blade node's terms in the generalized mass (lower triangle) and force of the blade's
/// `N` own modes (`dof`, with their `slot` in PAngVelEM), by position: `em` v_i.v_l and
/// v_i.t1 + w_i.t3 for the node's mass, force `t1` and moment `t3`.
#[inline(always)]
#[allow(clippy::type_complexity)]
fn node_mode_terms<const N: usize>(
    (gm, gf, ps, pam, dof, slot, em, t1, t3): (&mut [[f64; 4]; 4], &mut [f64; 4], &Partials, &[V3; 4], &[usize; 4], &[usize; 4], f64, &V3, &V3),
) {
    let v: [V3; N] = std::array::from_fn(|a| ps[dof[a]][0]);
    for l in 0..N {
        for i in l..N {
            gm[i][l] += em * v[i].dot(&v[l]);
        }
    }
    for i in 0..N {
        gf[i] += v[i].dot(t1) + pam[slot[i]].dot(t3);
    }
}

/// One blade node's terms in the partial forces and moments of the first `N` DOFs of `dof`,
/// by position: -em v and r x (-em v) for the node's mass `em` at `r`.
#[inline(always)]
fn node_partial_loads<const N: usize>((lf, lm, ps, dof, em, r): (&mut PerDof, &mut PerDof, &Partials, &[usize; MAXDOF], f64, &V3)) {
    for a in 0..N {
        let t1 = ps[dof[a]][0] * (-em);
        lf[a] += t1;
        lm[a] += cross(r, &t1);
    }
}

/// One blade's DOF lists for the node sums: the PAngVelEM slot of each DOF (0-3 the blade's
/// own F1, F2, E1, T1; 4 the hub's partial angular velocity, FAST's PAngVelEM), and PSE split
/// into the blade's own modes and the hub DOFs (which move every node rigidly with point Q
/// and the hub: their node sums follow from mass moments).
struct BladeLists {
    be_slot: [usize; 4],
    se_slot: [usize; MAXDOF],
    pse_m: DofList,
    pse_h: DofList,
}

impl BladeLists {
    #[inline(always)]
    fn new(di: &DofIndex, k: usize, pse: &[usize], psbe: &[usize]) -> Self {
        let slot = |i: usize| {
            if i == di.DOF_BF[k][0] {
                0
            } else if i == di.DOF_BF[k][1] {
                1
            } else if i == di.DOF_BE[k] {
                2
            } else if i == di.DOF_BT[k] {
                3
            } else {
                4
            }
        };
        let mut be_slot = [0usize; 4];
        for (s, &i) in be_slot.iter_mut().zip(psbe) {
            *s = slot(i);
        }
        let mut se_slot = [4usize; MAXDOF];
        for (s, &i) in se_slot.iter_mut().zip(pse) {
            *s = slot(i);
        }
        let (mut pse_m, mut pse_h) = (DofList::default(), DofList::default());
        for (&i, &s) in pse.iter().zip(&se_slot[..pse.len()]) {
            if s < 4 {
                pse_m.push(i);
            } else {
                pse_h.push(i);
            }
        }
        BladeLists { be_slot, se_slot, pse_m, pse_h }
    }

    /// (own modes, hub DOFs) of `pse`; all of `pse` node by node when fewer than three hub
    /// DOFs are live (the mass moments cost about two DOFs' worth of node work; the same
    /// test as [`RtHS::hub_by_moments`]).
    #[inline(always)]
    fn split<'a>(&'a self, pse: &'a [usize]) -> (&'a [usize], &'a [usize]) {
        if self.pse_h.n >= 3 {
            (self.pse_m.as_slice(), self.pse_h.as_slice())
        } else {
            (pse, &self.pse_h.v[..0])
        }
    }
}

impl RtHS {
    /// Whether [`RtHS::assemble`] sums blade `k`'s hub-DOF node loads from mass moments, so
    /// that it reads the hub DOFs' partial velocities of the blade's tip only (the kinematics
    /// then skip them at the other nodes; [`RtHS::plinvel_es`] gives them).
    #[inline(always)]
    pub(super) fn hub_by_moments(&self, k: usize) -> bool {
        // PSBE holds exactly the blade's own modes of PSE, so the rest are the hub DOFs
        let (pse, psbe) = (self.sets.PSE[k].as_slice(), self.sets.PSBE[k].as_slice());
        debug_assert_eq!(pse.len() - psbe.len(), BladeLists::new(&self.di, k, pse, psbe).pse_h.n);
        pse.len() - psbe.len() >= 3
    }

    /// Generalized active and inertia forces and the augmented matrix (RtHS after the
    /// kinematics), with the loads and yaw commands of `u` and the shaft-torque sign of the
    /// previous evaluation `SgnPrvLSTQ`: body by body, then DOF by DOF.
    pub(in crate::structure) fn assemble(&mut self, p: &StructParams, dofs: &Dofs, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], u: &Inputs, SgnPrvLSTQ: f64) {
        #[cfg(target_arch = "x86_64")]
        if crate::structure::avx2_fma() {
            // SAFETY: the CPU has AVX2 and FMA, checked just above.
            unsafe { self.assemble_avx2(p, dofs, QT, QDT, u, SgnPrvLSTQ) };
            return;
        }
        self.assemble_bodies(p, dofs, QT, QDT, u, SgnPrvLSTQ);
    }

    /// FAST's RtHS partial loads and AugMat ([`RtHS::assemble`]) compiled for AVX2 + FMA (see
    /// [`crate::structure::avx2_fma`]).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn assemble_avx2(&mut self, p: &StructParams, dofs: &Dofs, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], u: &Inputs, SgnPrvLSTQ: f64) {
        self.assemble_bodies(p, dofs, QT, QDT, u, SgnPrvLSTQ);
    }

    /// The body-by-body stages of FAST's RtHS after the load calculation (inlined into each
    /// compiled copy of [`RtHS::assemble`]).
    #[inline(always)]
    fn assemble_bodies(&mut self, p: &StructParams, dofs: &Dofs, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], u: &Inputs, SgnPrvLSTQ: f64) {
        self.hub_loads(p);
        for k in 0..p.NumBl {
            self.blade_loads(p, dofs, QT, QDT, &u.loads, k);
        }
        self.nacelle_loads(p, dofs, &u.loads);
        self.tower_platform_loads(p, dofs, QT, QDT);
        self.generalized_forces(p, dofs, QT, QDT, u, SgnPrvLSTQ);
    }

    /// Clears the enabled rows of AugMat and starts the rotor's partial forces and moments at
    /// the teeter pin with the hub's (RtHS's PFrcPRot, PMomLPRot, FrcPRott, MomLPRott).
    #[inline(always)]
    fn hub_loads(&mut self, p: &StructParams) {
        let (sets, cs) = (&self.sets, &self.cs);
        let (z2, g) = (cs.z2, p.Gravity);
        let (g1, g2) = (cs.g1, cs.g2);
        let srt = sets.SrtPS.as_slice();
        let am = &mut self.AugMat;
        // Only the enabled rows are filled and read (the generator-azimuth row also takes the
        // gearbox-friction terms), so only those are cleared.
        for &i in srt {
            am[i] = [0.0; MAXDOF + 1];
        }
        am[DOF_GeAz] = [0.0; MAXDOF + 1];
        let (PFrcPRot, PMomLPRot) = (&mut self.PFrcPRot, &mut self.PMomLPRot);
        for &i in srt {
            PFrcPRot[i] = Z3;
            PMomLPRot[i] = Z3;
        }
        for &i in sets.PCE.as_slice() {
            let t1 = self.PLinVelEC[i][0] * (-p.HubMass);
            PFrcPRot[i] = t1;
            PMomLPRot[i] = cross(&self.rPC, &t1)
                - g1 * (p.Hubg1Iner * g1.dot(&self.PAngVelEH[i][0]))
                - g2 * (p.Hubg2Iner * g2.dot(&self.PAngVelEH[i][0]));
        }
        let t1 = (z2 * g + self.LinAccECt) * (-p.HubMass);
        let t2 = cross(&self.rPC, &t1);
        let h = g1 * (p.Hubg1Iner * g1.dot(&self.AngVelEH)) + g2 * (p.Hubg2Iner * g2.dot(&self.AngVelEH));
        let t3 = cross(&(-self.AngVelEH), &h);
        self.FrcPRott = t1;
        self.MomLPRott = t2 + t3
            - g1 * (p.Hubg1Iner * g1.dot(&self.AngAccEHt))
            - g2 * (p.Hubg2Iner * g2.dot(&self.AngAccEHt));
    }

    /// One blade: tip-brake drag, the tip mass, the nodes' aerodynamic, gravity and inertia
    /// loads summed into PFrcS0B, PMomH0B, FrcS0Bt, MomH0Bt and onto the rotor's, the blade
    /// modes' generalized mass and force (eq. 3.24's twist inertia on CurveFAST blades), and
    /// the blade's elastic and damping terms.
    #[inline(always)]
    fn blade_loads(&mut self, p: &StructParams, dofs: &Dofs, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], loads: &Loads, k: usize) {
        let (di, sets, cs) = (&self.di, &self.sets, &self.cs);
        let f = &dofs.DOF_Flag;
        let (z2, g, naug) = (cs.z2, p.Gravity, MAXDOF);
        let am = &mut self.AugMat;
        let pH = &self.PAngVelEH;
        let (PFrcPRot, PMomLPRot) = (&mut self.PFrcPRot, &mut self.PMomLPRot);
        let bp = &p.blades[k];
        let j3 = cs.j3[k];
        let rPS0 = self.rPQ + j3 * p.HubRad;
        let bk = &self.blade[k];
        let tipn = &bk[p.BldNodes];
        self.FSTipDrag[k] = if loads.CompAero {
            let v = self.LinVelESm2[k];
            let mag = 0.5 * p.AirDens * v * v * loads.TBDrCon[k];
            cs.nodes[k][p.BldNodes - 1].m2 * if -v >= 0.0 { mag.abs() } else { -mag.abs() }
        } else {
            Z3
        };
        let pse = sets.PSE[k].as_slice();
        let psbe = sets.PSBE[k].as_slice();
        let bl = BladeLists::new(di, k, pse, psbe);
        let (be_slot4, be_slot, se_slot) = (bl.be_slot, &bl.be_slot[..psbe.len()], &bl.se_slot[..pse.len()]);
        let (pse_m, pse_h) = bl.split(pse);
        let (mut sm, mut smr, mut smrr) = (0.0, Z3, Matrix3::zeros());
        let (PFrcS0B, PMomH0B) = (&mut self.PFrcS0B[k], &mut self.PMomH0B[k]);
        for &i in pse {
            let t1 = tipn.PLinVelES[i][0] * (-bp.TipMass);
            PFrcS0B[i] = t1;
            PMomH0B[i] = cross(&tipn.rS0S, &t1);
        }
        let t1 = self.FSTipDrag[k] - (z2 * g + tipn.LinAccESt) * bp.TipMass;
        let mut FrcS0Bt = t1;
        let mut MomH0Bt = cross(&tipn.rS0S, &t1);
        // The own modes' generalized mass (lower triangle) and force, by position in
        // psbe, summed over the tip and the nodes here and stored in AugMat after them.
        let nbe = psbe.len();
        let mut be_dof = [0usize; 4];
        be_dof[..nbe].copy_from_slice(psbe);
        let (mut gm, mut gf) = ([[0.0; 4]; 4], [0.0; 4]);
        for l in 0..nbe {
            for i in l..nbe {
                gm[i][l] = bp.TipMass * tipn.PLinVelES[be_dof[i]][0].dot(&tipn.PLinVelES[be_dof[l]][0]);
            }
        }
        for i in 0..nbe {
            gf[i] = tipn.PLinVelES[be_dof[i]][0].dot(&t1);
        }
        // the node sums of the pse_m DOFs' partial forces and moments, by position,
        // from the tip's (stored back after the nodes)
        let nm = pse_m.len();
        let (mut m_dof, mut m_pos) = ([0usize; MAXDOF], [None; MAXDOF]);
        let (mut lf, mut lm) = (ZD, ZD);
        for (a, &i) in pse_m.iter().enumerate() {
            m_dof[a] = i;
            m_pos[i] = Some(a);
            lf[a] = PFrcS0B[i];
            lm[a] = PMomH0B[i];
        }
        let (FSAero, MMAero) = (&mut self.FSAero[k], &mut self.MMAero[k]);
        for (j, ((n, tr), (fsa, mma))) in bk[..p.BldNodes].iter().zip(&cs.nodes[k]).zip(FSAero.iter_mut().zip(MMAero.iter_mut())).enumerate() {
            let (fs, mm) = if loads.CompAero {
                let l = loads.blade[k][j];
                let rSAerCen = tr.n1 * bp.rSAerCenn1[j] + tr.n2 * bp.rSAerCenn2[j];
                let fs = tr.te1 * l[0] + tr.te2 * l[1];
                let mm = cross(&rSAerCen, &fs) + tr.te3 * l[2];
                (fs, mm)
            } else {
                (Z3, Z3)
            };
            *fsa = fs;
            *mma = mm;
            let dr = p.DRNodes[j];
            let em = bp.MassB[j] * dr;
            let ps = &n.PLinVelES;
            let args = (&mut lf, &mut lm, ps, &m_dof, em, &n.rS0S);
            match nm {
                0 => {}
                1 => node_partial_loads::<1>(args),
                2 => node_partial_loads::<2>(args),
                3 => node_partial_loads::<3>(args),
                4 => node_partial_loads::<4>(args),
                5 => node_partial_loads::<5>(args),
                6 => node_partial_loads::<6>(args),
                7 => node_partial_loads::<7>(args),
                8 => node_partial_loads::<8>(args),
                _ => {
                    for (a, &i) in pse_m.iter().enumerate() {
                        let t1 = ps[i][0] * (-em);
                        lf[a] += t1;
                        lm[a] += cross(&n.rS0S, &t1);
                    }
                }
            }
            if !pse_h.is_empty() {
                let mr = n.rS0S * em;
                sm += em;
                smr += mr;
                smrr += mr * n.rS0S.transpose();
            }
            let t1 = fs * dr - (z2 * g + n.LinAccESt) * em;
            let t3 = mm * dr;
            FrcS0Bt += t1;
            MomH0Bt += cross(&n.rS0S, &t1) + t3;
            let args = (&mut gm, &mut gf, ps, &n.PAngVelEM, &be_dof, &be_slot4, em, &t1, &t3);
            match nbe {
                0 => {}
                1 => node_mode_terms::<1>(args),
                2 => node_mode_terms::<2>(args),
                3 => node_mode_terms::<3>(args),
                _ => node_mode_terms::<4>(args),
            }
            if bp.curve {
                // eq. 3.24: the element twist inertia, dyadic ((InerBFlp + InerBEdg)
                // DRNodes + SmllNmbr) n3 n3 about the deflected element axis
                let (jc, n3) = (bp.InerBTor[j], tr.n3);
                let jdy = |v: &V3| n3 * (jc * n3.dot(v));
                let pw = |s: usize, i: usize| if s < 4 { n.PAngVelEM[s] } else { pH[i][0] };
                let trot = -jdy(&n.AngAccEMt) - cross(&n.AngVelEM, &jdy(&n.AngVelEM));
                for (&i, &s) in pse.iter().zip(se_slot) {
                    let v = jdy(&pw(s, i));
                    match m_pos[i] {
                        Some(a) => lm[a] -= v,
                        None => PMomH0B[i] -= v,
                    }
                }
                MomH0Bt += trot;
                for (li, (&l, &sl)) in psbe.iter().zip(be_slot).enumerate() {
                    let hl = jdy(&pw(sl, l));
                    for (ii, (&i, &si)) in psbe.iter().zip(be_slot).enumerate().skip(li) {
                        gm[ii][li] += pw(si, i).dot(&hl);
                    }
                }
                for (ii, (&i, &s)) in psbe.iter().zip(be_slot).enumerate() {
                    gf[ii] += pw(s, i).dot(&trot);
                }
            }
        }
        for (a, &i) in pse_m.iter().enumerate() {
            PFrcS0B[i] = lf[a];
            PMomH0B[i] = lm[a];
        }
        for (ii, &i) in psbe.iter().enumerate() {
            for (li, &l) in psbe[..=ii].iter().enumerate() {
                am[i][l] = gm[ii][li];
            }
            am[i][naug] = gf[ii];
        }
        // A hub DOF's node partial is v_Q + w x q (q = r + h, r = rS0S, h = j3 HubRad):
        // the sums of -em v and r x (-em v) over the nodes are -(m v_Q + w x Σ em q) and
        // -(Σ em r x v_Q + w Σ em r.q - Σ em q r^T w).
        let h = j3 * p.HubRad;
        let smq = smr + h * sm;
        let rq = smrr.trace() + smr.dot(&h);
        for &i in pse_h {
            let (vq, w) = (self.PLinVelEQ[i][0], pH[i][0]);
            PFrcS0B[i] -= vq * sm + cross(&w, &smq);
            PMomH0B[i] -= cross(&smr, &vq) + w * rq - (smrr * w + h * smr.dot(&w));
        }
        for &i in pse {
            PFrcPRot[i] += PFrcS0B[i];
            PMomLPRot[i] += PMomH0B[i] + cross(&rPS0, &PFrcS0B[i]);
        }
        self.FrcPRott += FrcS0Bt;
        self.MomLPRott += MomH0Bt + cross(&rPS0, &FrcS0Bt);
        self.FrcS0Bt[k] = FrcS0Bt;
        self.MomH0Bt[k] = MomH0Bt;
        if p.NumBl == 2 && f[di.DOF_Teet] {
            for &l in psbe {
                am[di.DOF_Teet][l] = -pH[di.DOF_Teet][0].dot(&PMomLPRot[l]);
            }
        }
        self.blade_elastic_terms(p, dofs, QT, QDT, k);
    }

    /// A blade's elastic and damping generalized forces: FAST's KBF, KBE, CBF, CBE; eqs.
    /// 3.28-3.29 and 3.35 over F1, F2, E1, T1 on CurveFAST blades.
    #[inline(always)]
    fn blade_elastic_terms(&mut self, p: &StructParams, dofs: &Dofs, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], k: usize) {
        let (di, f, naug) = (&self.di, &dofs.DOF_Flag, MAXDOF);
        let bp = &p.blades[k];
        let am = &mut self.AugMat;
        let (bf1, bf2, be1) = (di.DOF_BF[k][0], di.DOF_BF[k][1], di.DOF_BE[k]);
        if bp.curve {
            // eqs. 3.28-3.29 (elastic) and 3.35 (damping) over F1, F2, E1, T1
            let dof4 = [bf1, bf2, be1, di.DOF_BT[k]];
            for m in 0..4 {
                if f[dof4[m]] {
                    let mut s = 0.0;
                    for l in 0..4 {
                        s += -bp.KB4[m][l] * QT[dof4[l]] - bp.CB4[m][l] * QDT[dof4[l]];
                    }
                    am[dof4[m]][naug] += s;
                }
            }
            return;
        }
        if f[bf1] {
            am[bf1][naug] += -bp.KBF[0][0] * QT[bf1] - bp.KBF[0][1] * QT[bf2] - bp.CBF[0][0] * QDT[bf1] - bp.CBF[0][1] * QDT[bf2];
        }
        if f[bf2] {
            am[bf2][naug] += -bp.KBF[1][0] * QT[bf1] - bp.KBF[1][1] * QT[bf2] - bp.CBF[1][0] * QDT[bf1] - bp.CBF[1][1] * QDT[bf2];
        }
        if f[be1] {
            am[be1][naug] += -bp.KBE * QT[be1] - bp.CBE * QDT[be1];
        }
    }

    /// The rotor-furl structure and generator, the tail and the nacelle (RtHS's PFrcVGnRt,
    /// PMomNGnRt, PFrcWTail, PMomNTail, PFrcONcRt, PMomBNcRt and their QD2T-independent parts).
    #[inline(always)]
    fn nacelle_loads(&mut self, p: &StructParams, dofs: &Dofs, loads: &Loads) {
        let (sets, cs) = (&self.sets, &self.cs);
        let f = &dofs.DOF_Flag;
        let (z2, g) = (cs.z2, p.Gravity);
        let srt = sets.SrtPS.as_slice();
        let (PFrcPRot, PMomLPRot) = (&self.PFrcPRot, &self.PMomLPRot);
        let (FrcPRott, MomLPRott) = (self.FrcPRott, self.MomLPRott);
        // Rotor-furl structure and generator.
        let (PFrcVGnRt, PMomNGnRt) = (&mut self.PFrcVGnRt, &mut self.PMomNGnRt);
        for &i in srt {
            PFrcVGnRt[i] = PFrcPRot[i];
            PMomNGnRt[i] = PMomLPRot[i] + cross(&self.rVP, &PFrcPRot[i]);
        }
        let (c1, rfa) = (cs.c1, cs.rfa);
        for &i in sets.PDE.as_slice() {
            let t1 = self.PLinVelED[i][0] * (-p.RFrlMass);
            PFrcVGnRt[i] += t1;
            PMomNGnRt[i] += cross(&self.rVD, &t1)
                - rfa * (p.RrfaIner * rfa.dot(&self.PAngVelER[i][0]))
                - c1 * (p.GenIner * c1.dot(&self.PAngVelEG[i][0]));
        }
        if f[DOF_GeAz] {
            PMomNGnRt[DOF_GeAz] -= c1 * (p.GenIner * c1.dot(&self.PAngVelEG[DOF_GeAz][0]));
        }
        let t1 = (z2 * g + self.LinAccEDt) * (-p.RFrlMass);
        let t2 = cross(&self.rVD, &t1);
        let t3 = cross(&self.rVP, &FrcPRott);
        let t4 = cross(&(-self.AngVelER), &(rfa * (p.RrfaIner * rfa.dot(&self.AngVelER))));
        let t5 = cross(&(-self.AngVelEG), &(c1 * (p.GenIner * c1.dot(&self.AngVelEG))));
        let FrcVGnRtt = FrcPRott + t1;
        let MomNGnRtt = MomLPRott + t2 + t3 + t4 + t5
            - rfa * (p.RrfaIner * rfa.dot(&self.AngAccERt))
            - c1 * (p.GenIner * c1.dot(&self.AngAccEGt));
        let (PFrcVGnRt, PMomNGnRt) = (&self.PFrcVGnRt, &self.PMomNGnRt);

        // Tail.
        let (p1, p2, p3) = (cs.p1, cs.p2, cs.p3);
        if loads.CompAero {
            self.FKAero = p1 * loads.TFinKFx - p3 * loads.TFinKFy;
            self.MAAero = p2 * loads.TFinKMz;
        } else {
            self.FKAero = Z3;
            self.MAAero = Z3;
        }
        let tfa = cs.tfa;
        let (PFrcWTail, PMomNTail) = (&mut self.PFrcWTail, &mut self.PMomNTail);
        for &i in srt {
            PFrcWTail[i] = Z3;
            PMomNTail[i] = Z3;
        }
        for &i in sets.PIE.as_slice() {
            let t1 = self.PLinVelEI[i][0] * (-p.BoomMass);
            let t2 = self.PLinVelEJ[i][0] * (-p.TFinMass);
            PFrcWTail[i] = t1 + t2;
            PMomNTail[i] = cross(&self.rWI, &t1) + cross(&self.rWJ, &t2) - tfa * (p.AtfaIner * tfa.dot(&self.PAngVelEA[i][0]));
        }
        let t1 = (z2 * g + self.LinAccEIt) * (-p.BoomMass);
        let t2 = (z2 * g + self.LinAccEJt) * (-p.TFinMass);
        let t5 = cross(&(-self.AngVelEA), &(tfa * (p.AtfaIner * tfa.dot(&self.AngVelEA))));
        let FrcWTailt = self.FKAero + t1 + t2;
        let MomNTailt = self.MAAero + cross(&self.rWI, &t1) + cross(&self.rWJ, &t2) + t5 + cross(&self.rWK, &self.FKAero)
            - tfa * (p.AtfaIner * tfa.dot(&self.AngAccEAt));
        let (PFrcWTail, PMomNTail) = (&self.PFrcWTail, &self.PMomNTail);

        // Nacelle.
        let d2 = cs.d2;
        let (PFrcONcRt, PMomBNcRt) = (&mut self.PFrcONcRt, &mut self.PMomBNcRt);
        for &i in srt {
            PFrcONcRt[i] = PFrcVGnRt[i] + PFrcWTail[i];
            PMomBNcRt[i] = PMomNGnRt[i] + PMomNTail[i];
        }
        for &i in srt {
            PMomBNcRt[i] += cross(&self.rOV, &PFrcVGnRt[i]);
        }
        for &i in sets.PIE.as_slice() {
            PMomBNcRt[i] += cross(&self.rOW, &PFrcWTail[i]);
        }
        for &i in sets.PUE.as_slice() {
            let t1 = self.PLinVelEU[i][0] * (-p.NacMass);
            PFrcONcRt[i] += t1;
            PMomBNcRt[i] += cross(&self.rOU, &t1) - d2 * (p.Nacd2Iner * d2.dot(&self.PAngVelEN[i][0]));
        }
        let t1 = (z2 * g + self.LinAccEUt) * (-p.NacMass);
        let t5 = cross(&(-self.AngVelEN), &(d2 * (p.Nacd2Iner * d2.dot(&self.AngVelEN))));
        let FrcONcRtt = FrcVGnRtt + FrcWTailt + t1;
        let MomBNcRtt = MomNGnRtt + MomNTailt + cross(&self.rOU, &t1) + cross(&self.rOV, &FrcVGnRtt) + cross(&self.rOW, &FrcWTailt) + t5
            - d2 * (p.Nacd2Iner * d2.dot(&self.AngAccENt));
        (self.FrcVGnRtt, self.MomNGnRtt) = (FrcVGnRtt, MomNGnRtt);
        (self.FrcWTailt, self.MomNTailt) = (FrcWTailt, MomNTailt);
        (self.FrcONcRtt, self.MomBNcRtt) = (FrcONcRtt, MomBNcRtt);
    }

    /// The yaw bearing, the tower nodes (with the tower's generalized mass and force and its
    /// elastic and damping terms, FAST's KTFA, KTSS, CTFA, CTSS) and the platform (RtHS's
    /// PFrcT0Trb, PMomX0Trb, PFrcZAll, PMomXAll and their QD2T-independent parts).
    #[inline(always)]
    fn tower_platform_loads(&mut self, p: &StructParams, dofs: &Dofs, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF]) {
        let (sets, cs) = (&self.sets, &self.cs);
        let f = &dofs.DOF_Flag;
        let (z2, g, naug) = (cs.z2, p.Gravity, MAXDOF);
        let srt = sets.SrtPS.as_slice();
        let am = &mut self.AugMat;
        let (PFrcONcRt, PMomBNcRt) = (&self.PFrcONcRt, &self.PMomBNcRt);
        let (FrcONcRtt, MomBNcRtt) = (self.FrcONcRtt, self.MomBNcRtt);
        // Tower top (yaw bearing mass) and tower.
        let (PFrcT0Trb, PMomX0Trb) = (&mut self.PFrcT0Trb, &mut self.PMomX0Trb);
        for &i in srt {
            PFrcT0Trb[i] = PFrcONcRt[i];
            PMomX0Trb[i] = PMomBNcRt[i] + cross(&self.rT0O, &PFrcONcRt[i]);
        }
        let pte = sets.PTE.as_slice();
        for &i in pte {
            let t1 = self.PLinVelEO[i][0] * (-p.YawBrMass);
            PFrcT0Trb[i] += t1;
            PMomX0Trb[i] += cross(&self.rT0O, &t1);
        }
        let t1 = (z2 * g + self.LinAccEOt) * (-p.YawBrMass);
        let mut FrcT0Trbt = FrcONcRtt + t1;
        let mut MomX0Trbt = MomBNcRtt + cross(&self.rT0O, &t1) + cross(&self.rT0O, &FrcONcRtt);
        let ptte = sets.PTTE.as_slice();
        for (li, &l) in ptte.iter().enumerate() {
            for &i in &ptte[li..] {
                am[i][l] = p.YawBrMass * self.PLinVelEO[i][0].dot(&self.PLinVelEO[l][0]);
            }
        }
        for &i in ptte {
            am[i][naug] = self.PLinVelEO[i][0].dot(&t1);
        }
        for ((t, &mt), &dh) in self.tower.iter().zip(&p.MassT).zip(&p.DHNodes) {
            let em = mt * dh;
            for &i in pte {
                let t1 = t.PLinVelET[i][0] * (-em);
                PFrcT0Trb[i] += t1;
                PMomX0Trb[i] += cross(&t.rT0T, &t1);
            }
            // Tower aerodynamics are zero in FAST v7; hydrodynamics need PtfmModel 2 or 3.
            let t1 = (z2 * g + t.LinAccETt) * (-em);
            FrcT0Trbt += t1;
            MomX0Trbt += cross(&t.rT0T, &t1);
            for (li, &l) in ptte.iter().enumerate() {
                for &i in &ptte[li..] {
                    am[i][l] += em * t.PLinVelET[i][0].dot(&t.PLinVelET[l][0]);
                }
            }
            for &i in ptte {
                am[i][naug] += t.PLinVelET[i][0].dot(&t1);
            }
        }
        if f[DOF_TFA1] {
            am[DOF_TFA1][naug] += -p.KTFA[0][0] * QT[DOF_TFA1] - p.KTFA[0][1] * QT[DOF_TFA2] - p.CTFA[0][0] * QDT[DOF_TFA1] - p.CTFA[0][1] * QDT[DOF_TFA2];
        }
        if f[DOF_TSS1] {
            am[DOF_TSS1][naug] += -p.KTSS[0][0] * QT[DOF_TSS1] - p.KTSS[0][1] * QT[DOF_TSS2] - p.CTSS[0][0] * QDT[DOF_TSS1] - p.CTSS[0][1] * QDT[DOF_TSS2];
        }
        if f[DOF_TFA2] {
            am[DOF_TFA2][naug] += -p.KTFA[1][0] * QT[DOF_TFA1] - p.KTFA[1][1] * QT[DOF_TFA2] - p.CTFA[1][0] * QDT[DOF_TFA1] - p.CTFA[1][1] * QDT[DOF_TFA2];
        }
        if f[DOF_TSS2] {
            am[DOF_TSS2][naug] += -p.KTSS[1][0] * QT[DOF_TSS1] - p.KTSS[1][1] * QT[DOF_TSS2] - p.CTSS[1][0] * QDT[DOF_TSS1] - p.CTSS[1][1] * QDT[DOF_TSS2];
        }
        let (PFrcT0Trb, PMomX0Trb) = (&self.PFrcT0Trb, &self.PMomX0Trb);

        // Platform (no platform loading for PtfmModel 0 and 1 without user routines).
        let (a1, a2, a3) = (cs.a1, cs.a2, cs.a3);
        let (PFrcZAll, PMomXAll) = (&mut self.PFrcZAll, &mut self.PMomXAll);
        for &i in srt {
            PFrcZAll[i] = PFrcT0Trb[i];
            PMomXAll[i] = PMomX0Trb[i] + cross(&self.rZT0, &PFrcT0Trb[i]);
        }
        for &i in sets.PYE.as_slice() {
            let t1 = self.PLinVelEY[i][0] * (-p.PtfmMass);
            PFrcZAll[i] += t1;
            let w = self.PAngVelEX[i][0];
            PMomXAll[i] += cross(&self.rZY, &t1) - a1 * (p.PtfmRIner * a1.dot(&w)) - a2 * (p.PtfmYIner * a2.dot(&w)) - a3 * (p.PtfmPIner * a3.dot(&w));
        }
        let t1 = (z2 * g + self.LinAccEYt) * (-p.PtfmMass);
        let w = self.AngVelEX;
        let hx = a1 * (p.PtfmRIner * a1.dot(&w)) + a2 * (p.PtfmYIner * a2.dot(&w)) + a3 * (p.PtfmPIner * a3.dot(&w));
        let FrcZAllt = FrcT0Trbt + t1;
        let MomXAllt = MomX0Trbt + cross(&self.rZY, &t1) + cross(&self.rZT0, &FrcT0Trbt) + cross(&(-w), &hx);
        (self.FrcT0Trbt, self.MomX0Trbt) = (FrcT0Trbt, MomX0Trbt);
        (self.FrcZAllt, self.MomXAllt) = (FrcZAllt, MomXAllt);
    }

    /// The generalized active and inertia forces DOF by DOF (RtHS's AugMat rows: platform,
    /// tower, yaw, furl, drivetrain, teeter), the symmetric upper triangle and the gearbox
    /// friction on the generator-azimuth row (OgnlGeAzRo).
    #[inline(always)]
    fn generalized_forces(&mut self, p: &StructParams, dofs: &Dofs, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], u: &Inputs, SgnPrvLSTQ: f64) {
        let (di, sets, cs, loads) = (&self.di, &self.sets, &self.cs, &u.loads);
        let f = &dofs.DOF_Flag;
        let naug = MAXDOF;
        let srt = sets.SrtPS.as_slice();
        let am = &mut self.AugMat;
        let c1 = cs.c1;
        let (PFrcZAll, PMomXAll, FrcZAllt, MomXAllt) = (&self.PFrcZAll, &self.PMomXAll, self.FrcZAllt, self.MomXAllt);
        let (PFrcONcRt, PMomBNcRt, FrcONcRtt, MomBNcRtt) = (&self.PFrcONcRt, &self.PMomBNcRt, self.FrcONcRtt, self.MomBNcRtt);
        let (PMomNGnRt, MomNGnRtt) = (&self.PMomNGnRt, self.MomNGnRtt);
        let (PMomLPRot, MomLPRott) = (&self.PMomLPRot, self.MomLPRott);
        let (PMomNTail, MomNTailt) = (&self.PMomNTail, self.MomNTailt);
        // Generalized forces, DOF by DOF (lower triangle in sorted order).
        let lower = |dof: usize| &srt[sets.Diag[dof]..];
        for (dof, lin) in [(DOF_Sg, true), (DOF_Sw, true), (DOF_Hv, true), (DOF_R, false), (DOF_P, false), (DOF_Y, false)] {
            if f[dof] {
                if lin {
                    let pv = self.PLinVelEZ[dof][0];
                    for &i in lower(dof) {
                        am[i][dof] = -pv.dot(&PFrcZAll[i]);
                    }
                    am[dof][naug] = pv.dot(&FrcZAllt);
                } else {
                    let pw = self.PAngVelEX[dof][0];
                    for &i in lower(dof) {
                        am[i][dof] = -pw.dot(&PMomXAll[i]);
                    }
                    am[dof][naug] = pw.dot(&MomXAllt);
                }
            }
        }
        for dof in [DOF_TFA1, DOF_TSS1, DOF_TFA2, DOF_TSS2] {
            if f[dof] {
                let pv = self.PLinVelEO[dof][0];
                let pw = self.PAngVelEB[dof][0];
                for &i in lower(dof) {
                    am[i][dof] += -pv.dot(&PFrcONcRt[i]) - pw.dot(&PMomBNcRt[i]);
                }
                am[dof][naug] += pv.dot(&FrcONcRtt) + pw.dot(&MomBNcRtt);
            }
        }
        if f[DOF_Yaw] {
            let pw = self.PAngVelEN[DOF_Yaw][0];
            for &i in lower(DOF_Yaw) {
                am[i][DOF_Yaw] = -pw.dot(&PMomBNcRt[i]);
            }
            am[DOF_Yaw][naug] = pw.dot(&MomBNcRtt) - p.YawSpr * (QT[DOF_Yaw] - u.cmd.YawNeut) - p.YawDamp * (QDT[DOF_Yaw] - u.cmd.YawRateNeut);
        }
        if f[DOF_RFrl] {
            let pw = self.PAngVelER[DOF_RFrl][0];
            for &i in lower(DOF_RFrl) {
                am[i][DOF_RFrl] = -pw.dot(&PMomNGnRt[i]);
            }
            am[DOF_RFrl][naug] = pw.dot(&MomNGnRtt) + loads.RFrlMom;
        }
        let gen_h = c1 * (p.GenIner * c1.dot(&self.PAngVelEG[DOF_GeAz][0]));
        if f[DOF_GeAz] {
            let pw = self.PAngVelEL[DOF_GeAz][0];
            for &i in lower(DOF_GeAz) {
                am[i][DOF_GeAz] = -pw.dot(&PMomLPRot[i]);
            }
            am[DOF_GeAz][naug] = pw.dot(&MomLPRott) - loads.GBoxTrq;
            am[DOF_GeAz][DOF_GeAz] += self.PAngVelEG[DOF_GeAz][0].dot(&gen_h);
            am[DOF_GeAz][naug] -= self.AngAccEGt.dot(&gen_h);
        }
        if f[DOF_DrTr] {
            let pw = self.PAngVelEL[DOF_DrTr][0];
            for &i in lower(DOF_DrTr) {
                am[i][DOF_DrTr] = -pw.dot(&PMomLPRot[i]);
            }
            am[DOF_DrTr][naug] = pw.dot(&MomLPRott) - p.DTTorSpr * QT[DOF_DrTr] - p.DTTorDmp * QDT[DOF_DrTr];
        }
        if f[DOF_TFrl] {
            let pw = self.PAngVelEA[DOF_TFrl][0];
            am[DOF_TFrl][DOF_TFrl] = -pw.dot(&PMomNTail[DOF_TFrl]);
            am[DOF_TFrl][naug] = pw.dot(&MomNTailt) + loads.TFrlMom;
        }
        if p.NumBl == 2 && f[di.DOF_Teet] {
            let t = di.DOF_Teet;
            let pw = self.PAngVelEH[t][0];
            am[t][t] = -pw.dot(&PMomLPRot[t]);
            am[t][naug] = pw.dot(&MomLPRott) + loads.TeetMom;
        }
        // Symmetric fill of the upper triangle.
        for l in 1..srt.len() {
            for i in 0..l {
                am[srt[i]][srt[l]] = am[srt[l]][srt[i]];
            }
        }
        // Gearbox friction: the efficiency acts on the torque through the shaft, whose sign
        // is taken from the previous evaluation.
        if self.GBoxEffSgn != Some(SgnPrvLSTQ.to_bits()) {
            self.GBoxEffSgn = Some(SgnPrvLSTQ.to_bits());
            self.GBoxEffFac = p.GBoxEff.powf(SgnPrvLSTQ);
        }
        self.y.GBoxEffFac = self.GBoxEffFac;
        let fac2 = 1.0 / self.GBoxEffFac - 1.0;
        for &i in srt {
            am[DOF_GeAz][i] += fac2 * self.PAngVelEG[i][0].dot(&gen_h);
        }
        am[DOF_GeAz][naug] -= fac2 * (self.AngAccEGt.dot(&gen_h) + loads.GBoxTrq);
        self.OgnlGeAzRo = am[DOF_GeAz];
    }
}
