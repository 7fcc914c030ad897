//! RtHS's kinematics (FAST v7 RtHS, from the coordinate systems to the load calculation):
//! positions, angular velocities and their partials, linear velocities and their partials,
//! and the parts of the accelerations that do not depend on QD2T, stage by stage.
//!
//! Partial velocities are written only where they can be nonzero (a body's or point's own
//! DOFs; the other entries stay zero from [`RtHS::new`]), and of those only the live ones
//! ([`Live`]) are refreshed: the entries of a DOF that is off and not moving are left as
//! they were, since nothing reads them.

#![allow(non_snake_case)]

use super::*;

/// The DOFs that move each body (FAST's PX, PN, PR, PH, PA lists over all DOFs): a DOF's
/// partial angular velocity is the same in every body it moves (except the generator's
/// GeAz), so each body copies its parent's entries and adds its own DOF.
struct BodyDofs {
    PX: [usize; 3],
    TWR: [usize; 4],
    PN: [usize; 8],
    PR: [usize; 9],
    /// The hub's: PR, GeAz, DrTr, and Teet on a two-blader (`nh` entries).
    PHa: [usize; 12],
    nh: usize,
    PA: [usize; 9],
}

impl BodyDofs {
    fn new(p: &StructParams, di: &DofIndex) -> Self {
        let PX = [DOF_R, DOF_P, DOF_Y];
        let TWR = [DOF_TFA1, DOF_TSS1, DOF_TFA2, DOF_TSS2];
        let mut PN = [0usize; 8];
        PN[..3].copy_from_slice(&PX);
        PN[3..7].copy_from_slice(&TWR);
        PN[7] = DOF_Yaw;
        let mut PR = [0usize; 9];
        PR[..8].copy_from_slice(&PN);
        PR[8] = DOF_RFrl;
        let mut PHa = [0usize; 12];
        PHa[..9].copy_from_slice(&PR);
        PHa[9] = DOF_GeAz;
        PHa[10] = DOF_DrTr;
        PHa[11] = di.DOF_Teet;
        let mut PA = [0usize; 9];
        PA[..8].copy_from_slice(&PN);
        PA[8] = DOF_TFrl;

        BodyDofs { PX, TWR, PN, PR, PHa, nh: if p.NumBl == 2 { 12 } else { 11 }, PA }
    }

    fn PH(&self) -> &[usize] {
        &self.PHa[..self.nh]
    }

    /// The low-speed shaft's (PH without the teeter DOF).
    fn PL(&self) -> &[usize] {
        &self.PHa[..11]
    }
}

/// The live part of each body's DOF list: enabled, or moving at a set rate (QDT not 0).
pub(super) struct Live {
    PZ: DofList,
    PX: DofList,
    PN: DofList,
    PR: DofList,
    PH: DofList,
    PA: DofList,
    /// The enabled DOFs.
    on: [bool; MAXDOF],
}

    /// Points carried by a body: P(point) = P(base) + Pw x r, d/dt adds Pw x (w x r) + Pw' x r.
    // `out` takes the base's entries of the live translational DOFs and of `list` (every
    // other entry of the base is zero or not live).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn carry(base: &Partials, pw: &Partials, lz: &[usize], list: &[usize], r: &V3, wxr: &V3, QDT: &[f64; MAXDOF], out: &mut Partials, acc: &mut V3, vel: Option<&mut V3>) {
        for &i in lz {
            out[i] = base[i];
        }
        *acc = Z3;
        let mut v = Z3;
        for &i in list {
            out[i][0] = base[i][0] + cross(&pw[i][0], r);
            out[i][1] = base[i][1] + (cross(&pw[i][0], wxr) + cross(&pw[i][1], r));
            v += out[i][0] * QDT[i];
            *acc += out[i][1] * QDT[i];
        }
        if let Some(vel) = vel {
            *vel += v;
        }
    }

impl RtHS {
    /// Positions, angular and linear velocities, partial velocities and the QD2T-independent
    /// accelerations of every body and point (RtHS up to the load calculation).
    ///
    /// Partial velocities are written only where they can be nonzero (a body's or point's own
    /// DOFs; the other entries stay zero from [`RtHS::new`]), and of those only the live ones
    /// (see below) are refreshed: the entries of a DOF that is off and not moving are left as
    /// they were, since nothing reads them.
    pub fn kinematics(&mut self, p: &StructParams, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], BlPitch: &[f64; MAXBL]) {
        #[cfg(target_arch = "x86_64")]
        if crate::structure::avx2_fma() {
            // SAFETY: the CPU has AVX2 and FMA, checked just above.
            unsafe { self.kinematics_avx2(p, QT, QDT, BlPitch) };
            return;
        }
        self.kinematics_stages(p, QT, QDT, BlPitch);
    }

    /// FAST's RtHS kinematics ([`RtHS::kinematics`]) compiled for AVX2 + FMA (see
    /// [`crate::structure::avx2_fma`]).
    #[cfg(target_arch = "x86_64")]
    #[target_feature(enable = "avx2,fma")]
    unsafe fn kinematics_avx2(&mut self, p: &StructParams, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], BlPitch: &[f64; MAXBL]) {
        self.kinematics_stages(p, QT, QDT, BlPitch);
    }

    /// The stages of FAST's RtHS kinematics in FAST's order (SetCoordSy, positions, angular
    /// and linear velocities; inlined into each compiled copy of [`RtHS::kinematics`]).
    #[inline(always)]
    fn kinematics_stages(&mut self, p: &StructParams, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], BlPitch: &[f64; MAXBL]) {
        self.kin_key = None;
        self.positions(p, QT, BlPitch);
        let b = BodyDofs::new(p, &self.di);
        self.angular_velocities(p, QT, QDT, &b);
        let live = self.live(QDT, &b);
        let LinVelEQ = self.linear_velocities(p, QT, QDT, &live);
        self.blade_node_kinematics(p, QT, QDT, &live, LinVelEQ);
        self.tail_and_tower_kinematics(p, QT, QDT, &live);
    }

    /// FAST's SetCoordSy and RtHS's position vectors of the points (the teeter angle first).
    #[inline(always)]
    fn positions(&mut self, p: &StructParams, QT: &[f64; MAXDOF], BlPitch: &[f64; MAXBL]) {
        let di = &self.di;
        if p.NumBl == 2 {
            self.TeetAng = QT[di.DOF_Teet];
        } else {
            self.TeetAng = 0.0;
        }
        self.cs.set(p, di, QT, BlPitch, self.TeetAng);
        let cs = &self.cs;
        let (z1, z2, z3) = (cs.z1, cs.z2, cs.z3);
        let (a1, a2, a3) = (cs.a1, cs.a2, cs.a3);
        let (d1, d2, d3) = (cs.d1, cs.d2, cs.d3);
        let (rf1, rf2, rf3) = (cs.rf1, cs.rf2, cs.rf3);
        let (tf1, tf2, tf3) = (cs.tf1, cs.tf2, cs.tf3);
        let c1 = cs.c1;
        let g1 = cs.g1;
        let top = p.TwrNodes;

        // Positions.
        self.rZ = z1 * QT[DOF_Sg] + z2 * QT[DOF_Hv] - z3 * QT[DOF_Sw];
        self.rZY = a2 * p.rZYzt;
        self.rZT0 = a2 * p.rZT0zt;
        let afa = &p.AxRedTFA[top];
        let ass = &p.AxRedTSS[top];
        self.rZO = a1 * (QT[DOF_TFA1] + QT[DOF_TFA2])
            + a2 * (p.RefTwrHt
                - 0.5
                    * (afa[0][0] * QT[DOF_TFA1] * QT[DOF_TFA1]
                        + afa[1][1] * QT[DOF_TFA2] * QT[DOF_TFA2]
                        + 2.0 * afa[0][1] * QT[DOF_TFA1] * QT[DOF_TFA2]
                        + ass[0][0] * QT[DOF_TSS1] * QT[DOF_TSS1]
                        + ass[1][1] * QT[DOF_TSS2] * QT[DOF_TSS2]
                        + 2.0 * ass[0][1] * QT[DOF_TSS1] * QT[DOF_TSS2]))
            + a3 * (QT[DOF_TSS1] + QT[DOF_TSS2]);
        self.rOU = d1 * p.NacCMxn + d2 * p.NacCMzn - d3 * p.NacCMyn;
        self.rOV = d1 * p.RFrlPntxn + d2 * p.RFrlPntzn - d3 * p.RFrlPntyn;
        self.rVIMU = rf1 * p.rVIMUxn + rf2 * p.rVIMUzn - rf3 * p.rVIMUyn;
        self.rVD = rf1 * p.rVDxn + rf2 * p.rVDzn - rf3 * p.rVDyn;
        self.rVP = rf1 * p.rVPxn + rf2 * p.rVPzn - rf3 * p.rVPyn + c1 * p.OverHang;
        self.rPQ = g1 * (-p.UndSling);
        self.rQC = g1 * p.HubCM;
        self.rOW = d1 * p.TFrlPntxn + d2 * p.TFrlPntzn - d3 * p.TFrlPntyn;
        self.rWI = tf1 * p.rWIxn + tf2 * p.rWIzn - tf3 * p.rWIyn;
        self.rWJ = tf1 * p.rWJxn + tf2 * p.rWJzn - tf3 * p.rWJyn;
        self.rWK = tf1 * p.rWKxn + tf2 * p.rWKzn - tf3 * p.rWKyn;
        self.rPC = self.rPQ + self.rQC;
        self.rT0O = self.rZO - self.rZT0;
        self.rO = self.rZ + self.rZO;
        self.rV = self.rO + self.rOV;
        self.rP = self.rV + self.rVP;
        self.rQ = self.rP + self.rPQ;
        self.rK = self.rO + self.rOW + self.rWK;
    }

    /// RtHS's angular velocities of the bodies, their partial angular velocities and the
    /// QD2T-independent angular accelerations (FAST's PAngVelE* and AngAccE*t).
    #[inline(always)]
    fn angular_velocities(&mut self, p: &StructParams, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], b: &BodyDofs) {
        let (di, cs, top) = (&self.di, &self.cs, p.TwrNodes);
        let (PX, TWR, PN, PR, PL) = (b.PX, b.TWR, b.PN, b.PR, b.PL());
        if p.NumBl == 2 {
            self.TeetAngVel = QDT[di.DOF_Teet];
        } else {
            self.TeetAngVel = 0.0;
        }
        let (z1, z2, z3) = (cs.z1, cs.z2, cs.z3);
        let (a1, a3) = (cs.a1, cs.a3);
        let (d2, c1) = (cs.d2, cs.c1);
        let pX = &mut self.PAngVelEX;
        pX[DOF_R][0] = z1;
        pX[DOF_P][0] = -z3;
        pX[DOF_Y][0] = z2;
        self.AngVelEX = pX[DOF_R][0] * QDT[DOF_R] + pX[DOF_P][0] * QDT[DOF_P] + pX[DOF_Y][0] * QDT[DOF_Y];
        self.AngPosEX = pX[DOF_R][0] * QT[DOF_R] + pX[DOF_P][0] * QT[DOF_P] + pX[DOF_Y][0] * QT[DOF_Y];
        self.AngAccEXt = Z3;
        let pB = &mut self.PAngVelEB;
        for &i in &PX {
            pB[i] = self.PAngVelEX[i];
        }
        pB[DOF_TFA1][0] = a3 * (-p.TwrFASF[top][0][1]);
        pB[DOF_TSS1][0] = a1 * p.TwrSSSF[top][0][1];
        pB[DOF_TFA2][0] = a3 * (-p.TwrFASF[top][1][1]);
        pB[DOF_TSS2][0] = a1 * p.TwrSSSF[top][1][1];
        self.AngVelEB = self.AngVelEX;
        self.AngPosXB = Z3;
        for &i in &TWR {
            self.AngVelEB += pB[i][0] * QDT[i];
            self.AngPosXB += pB[i][0] * QT[i];
        }
        for &i in &TWR {
            pB[i][1] = cross(&self.AngVelEX, &pB[i][0]);
        }
        self.AngAccEBt = self.AngAccEXt;
        for &i in &TWR {
            self.AngAccEBt += pB[i][1] * QDT[i];
        }
        let pN = &mut self.PAngVelEN;
        for &i in &PN[..7] {
            pN[i] = self.PAngVelEB[i];
        }
        pN[DOF_Yaw][0] = d2;
        self.AngVelEN = self.AngVelEB + pN[DOF_Yaw][0] * QDT[DOF_Yaw];
        pN[DOF_Yaw][1] = cross(&self.AngVelEB, &pN[DOF_Yaw][0]);
        self.AngAccENt = self.AngAccEBt + pN[DOF_Yaw][1] * QDT[DOF_Yaw];
        let pR = &mut self.PAngVelER;
        for &i in &PN {
            pR[i] = self.PAngVelEN[i];
        }
        pR[DOF_RFrl][0] = cs.rfa;
        self.AngVelER = self.AngVelEN + pR[DOF_RFrl][0] * QDT[DOF_RFrl];
        pR[DOF_RFrl][1] = cross(&self.AngVelEN, &pR[DOF_RFrl][0]);
        self.AngAccERt = self.AngAccENt + pR[DOF_RFrl][1] * QDT[DOF_RFrl];
        let pL = &mut self.PAngVelEL;
        for &i in &PR {
            pL[i] = self.PAngVelER[i];
        }
        pL[DOF_GeAz][0] = c1;
        pL[DOF_DrTr][0] = c1;
        self.AngVelEL = self.AngVelER + c1 * QDT[DOF_GeAz] + c1 * QDT[DOF_DrTr];
        pL[DOF_GeAz][1] = cross(&self.AngVelER, &pL[DOF_GeAz][0]);
        pL[DOF_DrTr][1] = cross(&self.AngVelER, &pL[DOF_DrTr][0]);
        self.AngAccELt = self.AngAccERt + pL[DOF_GeAz][1] * QDT[DOF_GeAz] + pL[DOF_DrTr][1] * QDT[DOF_DrTr];
        let pH = &mut self.PAngVelEH;
        for &i in PL {
            pH[i] = self.PAngVelEL[i];
        }
        self.AngVelEH = self.AngVelEL;
        self.AngAccEHt = self.AngAccELt;
        if p.NumBl == 2 {
            pH[di.DOF_Teet][0] = cs.f2;
            self.AngVelEH += cs.f2 * QDT[di.DOF_Teet];
            pH[di.DOF_Teet][1] = cross(&self.AngVelEH, &pH[di.DOF_Teet][0]);
            self.AngAccEHt += pH[di.DOF_Teet][1] * QDT[di.DOF_Teet];
        }
        let pG = &mut self.PAngVelEG;
        for &i in &PR {
            pG[i] = self.PAngVelER[i];
        }
        pG[DOF_GeAz][0] = c1 * (p.GenDir * p.GBRatio);
        self.AngVelEG = self.AngVelER + pG[DOF_GeAz][0] * QDT[DOF_GeAz];
        pG[DOF_GeAz][1] = cross(&self.AngVelER, &pG[DOF_GeAz][0]);
        self.AngAccEGt = self.AngAccERt + pG[DOF_GeAz][1] * QDT[DOF_GeAz];
        let pA = &mut self.PAngVelEA;
        for &i in &PN {
            pA[i] = self.PAngVelEN[i];
        }
        pA[DOF_TFrl][0] = cs.tfa;
        self.AngVelEA = self.AngVelEN + cs.tfa * QDT[DOF_TFrl];
        pA[DOF_TFrl][1] = cross(&self.AngVelEN, &pA[DOF_TFrl][0]);
        self.AngAccEAt = self.AngAccENt + pA[DOF_TFrl][1] * QDT[DOF_TFrl];
    }

    /// The live part of each list (see [`Live`]).
    #[inline(always)]
    fn live(&self, QDT: &[f64; MAXDOF], b: &BodyDofs) -> Live {
        // (all DOFs, enabled or not: a disabled DOF may still move
        // at a set rate): a DOF that is off and not moving (QDT exactly 0) adds only exact
        // zeros to the velocities and accelerations, and nothing reads its partials (the
        // assembly, the solve and CalcOuts use the enabled lists), so it is skipped.
        let mut on = [false; MAXDOF];
        for &i in self.sets.SrtPS.as_slice() {
            on[i] = true;
        }
        let pick = |list: &[usize]| {
            let mut l = DofList::default();
            for &i in list {
                if on[i] || QDT[i] != 0.0 {
                    l.push(i);
                }
            }
            l
        };
        Live { PZ: pick(&[DOF_Sg, DOF_Sw, DOF_Hv]), PX: pick(&b.PX), PN: pick(&b.PN), PR: pick(&b.PR), PH: pick(b.PH()), PA: pick(&b.PA), on }
    }

    /// RtHS's linear velocities of the platform, tower-top, nacelle, rotor-furl and hub
    /// points, their partial linear velocities and QD2T-independent accelerations (FAST's
    /// PLinVelE* and LinAccE*t); returns the apex velocity LinVelEQ for the blade nodes.
    #[inline(always)]
    fn linear_velocities(&mut self, p: &StructParams, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], live: &Live) -> V3 {
        let cs = &self.cs;
        let (z1, z2, z3) = (cs.z1, cs.z2, cs.z3);
        let (a1, a2, a3) = (cs.a1, cs.a2, cs.a3);
        let top = p.TwrNodes;
        let afa = &p.AxRedTFA[top];
        let ass = &p.AxRedTSS[top];
        let TWR = [DOF_TFA1, DOF_TSS1, DOF_TFA2, DOF_TSS2];
        let (PZl, PXl, PNl, PRl, PHl) = (live.PZ.as_slice(), live.PX.as_slice(), live.PN.as_slice(), live.PR.as_slice(), live.PH.as_slice());
        let EwXXrZY = cross(&self.AngVelEX, &self.rZY);
        let EwXXrZO = cross(&self.AngVelEX, &self.rZO);
        let EwNXrOU = cross(&self.AngVelEN, &self.rOU);
        let EwNXrOV = cross(&self.AngVelEN, &self.rOV);
        let EwRXrVD = cross(&self.AngVelER, &self.rVD);
        let EwRXrVIMU = cross(&self.AngVelER, &self.rVIMU);
        let EwRXrVP = cross(&self.AngVelER, &self.rVP);
        let EwHXrPQ = cross(&self.AngVelEH, &self.rPQ);
        let EwHXrQC = cross(&self.AngVelEH, &self.rQC);

        // Linear velocities of points (the translational DOFs' entries are z1, -z3, z2 at
        // every point; the rotational DOFs' entries start from zero).
        let pZ = &mut self.PLinVelEZ;
        pZ[DOF_Sg][0] = z1;
        pZ[DOF_Sw][0] = -z3;
        pZ[DOF_Hv][0] = z2;
        self.LinVelEZ = z1 * QDT[DOF_Sg] - z3 * QDT[DOF_Sw] + z2 * QDT[DOF_Hv];
        let pZ = &self.PLinVelEZ;
        let pX = &self.PAngVelEX;

        let pY = &mut self.PLinVelEY;
        for &i in PZl {
            pY[i] = pZ[i];
        }
        self.LinAccEYt = Z3;
        for &i in PXl {
            pY[i][0] = cross(&pX[i][0], &self.rZY) + Z3;
            pY[i][1] = cross(&pX[i][0], &EwXXrZY) + Z3;
            self.LinAccEYt += pY[i][1] * QDT[i];
        }

        let pO = &mut self.PLinVelEO;
        for &i in PZl {
            pO[i] = pZ[i];
        }
        pO[DOF_TFA1][0] = a1 - a2 * (afa[0][0] * QT[DOF_TFA1] + afa[0][1] * QT[DOF_TFA2]);
        pO[DOF_TSS1][0] = a3 - a2 * (ass[0][0] * QT[DOF_TSS1] + ass[0][1] * QT[DOF_TSS2]);
        pO[DOF_TFA2][0] = a1 - a2 * (afa[1][1] * QT[DOF_TFA2] + afa[0][1] * QT[DOF_TFA1]);
        pO[DOF_TSS2][0] = a3 - a2 * (ass[1][1] * QT[DOF_TSS2] + ass[0][1] * QT[DOF_TSS1]);
        pO[DOF_TFA1][1] = cross(&self.AngVelEX, &pO[DOF_TFA1][0]) - a2 * (afa[0][0] * QDT[DOF_TFA1] + afa[0][1] * QDT[DOF_TFA2]);
        pO[DOF_TSS1][1] = cross(&self.AngVelEX, &pO[DOF_TSS1][0]) - a2 * (ass[0][0] * QDT[DOF_TSS1] + ass[0][1] * QDT[DOF_TSS2]);
        pO[DOF_TFA2][1] = cross(&self.AngVelEX, &pO[DOF_TFA2][0]) - a2 * (afa[1][1] * QDT[DOF_TFA2] + afa[0][1] * QDT[DOF_TFA1]);
        pO[DOF_TSS2][1] = cross(&self.AngVelEX, &pO[DOF_TSS2][0]) - a2 * (ass[1][1] * QDT[DOF_TSS2] + ass[0][1] * QDT[DOF_TSS1]);
        self.LinVelXO = Z3;
        self.LinAccEOt = Z3;
        for &i in &TWR {
            self.LinVelXO += pO[i][0] * QDT[i];
            self.LinAccEOt += pO[i][1] * QDT[i];
        }
        let w = EwXXrZO + self.LinVelXO;
        for &i in PXl {
            pO[i][0] = cross(&pX[i][0], &self.rZO) + Z3;
            pO[i][1] = cross(&pX[i][0], &w) + Z3;
            self.LinAccEOt += pO[i][1] * QDT[i];
        }

        let (pO, pN, pR, pH) = (&self.PLinVelEO, &self.PAngVelEN, &self.PAngVelER, &self.PAngVelEH);
        carry(pO, pN, PZl, PNl, &self.rOU, &EwNXrOU, QDT, &mut self.PLinVelEU, &mut self.LinAccEUt, None);
        carry(pO, pN, PZl, PNl, &self.rOV, &EwNXrOV, QDT, &mut self.PLinVelEV, &mut self.LinAccEVt, None);
        carry(&self.PLinVelEV, pR, PZl, PRl, &self.rVD, &EwRXrVD, QDT, &mut self.PLinVelED, &mut self.LinAccEDt, None);
        // FAST's LinVelEIMU sums only the rotor-furl-body terms on top of the platform
        // velocity (as FAST v7 does; the tower-top contributions are in the partials).
        let mut v = self.LinVelEZ;
        carry(&self.PLinVelEV, pR, PZl, PRl, &self.rVIMU, &EwRXrVIMU, QDT, &mut self.PLinVelEIMU, &mut self.LinAccEIMUt, Some(&mut v));
        self.LinVelEIMU = v;
        carry(&self.PLinVelEV, pR, PZl, PRl, &self.rVP, &EwRXrVP, QDT, &mut self.PLinVelEP, &mut self.LinAccEPt, None);
        let mut LinVelEQ = self.LinVelEZ;
        carry(&self.PLinVelEP, pH, PZl, PHl, &self.rPQ, &EwHXrPQ, QDT, &mut self.PLinVelEQ, &mut self.LinAccEQt, Some(&mut LinVelEQ));
        carry(&self.PLinVelEQ, pH, PZl, PHl, &self.rQC, &EwHXrQC, QDT, &mut self.PLinVelEC, &mut self.LinAccECt, None);
        LinVelEQ
    }

    /// The blade nodes: positions (FAST's rS0S, rQS, rS; eqs. 3.4-3.5 and 3.13 for CurveFAST),
    /// the elements' partial angular velocities for their modes, the partial linear
    /// velocities (eqs. 3.14-3.21 for CurveFAST) and the QD2T-independent accelerations.
    #[inline(always)]
    fn blade_node_kinematics(&mut self, p: &StructParams, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], live: &Live, LinVelEQ: V3) {
        let di = &self.di;
        let (PZl, PHl) = (live.PZ.as_slice(), live.PH.as_slice());
        let pH = &self.PAngVelEH;
        let pQ = &self.PLinVelEQ;
        let (AngVelEH, AngAccEHt, LinAccEQt, rQ) = (self.AngVelEH, self.AngAccEHt, self.LinAccEQt, self.rQ);
        // the blades whose assembly reads the hub DOFs' node partials at every node
        let hub_at_nodes: [bool; MAXBL] = std::array::from_fn(|k| k < p.NumBl && !self.hub_by_moments(k));
        self.hub_at_nodes = hub_at_nodes;
        for k in 0..p.NumBl {
            let bp = &p.blades[k];
            let (j1, j2, j3) = (self.cs.j1[k], self.cs.j2[k], self.cs.j3[k]);
            let (f1, f2, e1) = (di.DOF_BF[k][0], di.DOF_BF[k][1], di.DOF_BE[k]);
            let (qf1, qf2, qe1) = (QT[f1], QT[f2], QT[e1]);
            let (vf1, vf2, ve1) = (QDT[f1], QDT[f2], QDT[e1]);
            // CurveFAST's four modes (unused on the FAST path, whose blades have no torsion mode)
            let dof4 = [f1, f2, e1, di.DOF_BT[k]];
            let q4 = [qf1, qf2, qe1, QT[dof4[3]]];
            let v4 = [vf1, vf2, ve1, QDT[dof4[3]]];
            let phl = if hub_at_nodes[k] { PHl } else { &PHl[..0] };
            for (j, n) in self.blade[k].iter_mut().enumerate() {
                let r = if j == p.BldNodes { p.BldFlexL } else { p.RNodes[j] };
                // position: eqs. 3.4-3.5 and 3.13 for CurveFAST (undeflected offsets h1, h2,
                // eigenvector translations, axial reduction along j3), FAST's otherwise; and
                // the element's partial angular velocities for its modes
                let rS0S = if bp.curve {
                    let (ph, ax, h) = (&bp.Phi[j], &bp.AxRed4[j], bp.RefAxis[j]);
                    let mut u = [h[0], h[1], r];
                    let mut red = 0.0;
                    for m in 0..4 {
                        for c in 0..3 {
                            u[c] += q4[m] * ph[m][c];
                        }
                        for l in 0..4 {
                            red += ax[m][l] * q4[m] * q4[l];
                        }
                    }
                    let m: [V3; 4] = std::array::from_fn(|m| j1 * ph[m][3] + j2 * ph[m][4] + j3 * ph[m][5]);
                    n.PAngVelEM = m;
                    if j == p.BldNodes {
                        n.AngPosHM = m[0] * q4[0] + m[1] * q4[1] + m[2] * q4[2] + m[3] * q4[3];
                    }
                    j1 * u[0] + j2 * u[1] + j3 * (u[2] - 0.5 * red)
                } else {
                    let sf = &bp.TwistedSF[j];
                    let ax = &bp.AxRedBld[j];
                    let m = [
                        -j1 * sf[1][0][1] + j2 * sf[0][0][1],
                        -j1 * sf[1][1][1] + j2 * sf[0][1][1],
                        -j1 * sf[1][2][1] + j2 * sf[0][2][1],
                        Z3,
                    ];
                    n.PAngVelEM = m;
                    if j == p.BldNodes {
                        n.AngPosHM = m[0] * qf1 + m[1] * qf2 + m[2] * qe1;
                    }
                    j1 * (sf[0][0][0] * qf1 + sf[0][1][0] * qf2 + sf[0][2][0] * qe1)
                        + j2 * (sf[1][0][0] * qf1 + sf[1][1][0] * qf2 + sf[1][2][0] * qe1)
                        + j3 * (r
                            - 0.5
                                * (ax[0][0] * qf1 * qf1
                                    + ax[1][1] * qf2 * qf2
                                    + ax[2][2] * qe1 * qe1
                                    + 2.0 * ax[0][1] * qf1 * qf2
                                    + 2.0 * ax[1][2] * qf2 * qe1
                                    + 2.0 * ax[0][2] * qf1 * qe1))
                };
                n.rS0S = rS0S;
                n.rQS = rS0S + j3 * p.HubRad;
                n.rS = n.rQS + rQ;

                let rQS = n.rQS;
                let EwHXrQS = cross(&AngVelEH, &rQS);
                let ps = &mut n.PLinVelES;
                for &i in PZl {
                    ps[i] = pQ[i];
                }
                // the blade modes' partial velocities, their velocity relative to the hub and the
                // QD2T-independent acceleration they contribute
                let (LinVelHS, acc) = if bp.curve {
                    // eqs. 3.14-3.21: partial velocities of the modes with the axial-reduction terms
                    let (ph, ax) = (&bp.Phi[j], &bp.AxRed4[j]);
                    let mut LinVelHS = Z3;
                    let mut acc = Z3;
                    let mut wM = AngVelEH;
                    let mut aM = AngAccEHt;
                    for m in 0..4 {
                        let (mut sq, mut sv) = (0.0, 0.0);
                        for l in 0..4 {
                            sq += ax[m][l] * q4[l];
                            sv += ax[m][l] * v4[l];
                        }
                        let d = dof4[m];
                        let v = j1 * ph[m][0] + j2 * ph[m][1] + j3 * (ph[m][2] - sq);
                        ps[d][0] = v;
                        LinVelHS += v * v4[m];
                        acc += (cross(&AngVelEH, &v) - j3 * sv) * v4[m];
                        wM += n.PAngVelEM[m] * v4[m];
                        aM += cross(&AngVelEH, &n.PAngVelEM[m]) * v4[m];
                    }
                    n.AngVelEM = wM;
                    n.AngAccEMt = aM;
                    (LinVelHS, acc)
                } else {
                    let sf = &bp.TwistedSF[j];
                    let ax = &bp.AxRedBld[j];
                    let pf1 = j1 * sf[0][0][0] + j2 * sf[1][0][0] - j3 * (ax[0][0] * qf1 + ax[0][1] * qf2 + ax[0][2] * qe1);
                    let pe1 = j1 * sf[0][2][0] + j2 * sf[1][2][0] - j3 * (ax[2][2] * qe1 + ax[1][2] * qf2 + ax[0][2] * qf1);
                    let pf2 = j1 * sf[0][1][0] + j2 * sf[1][1][0] - j3 * (ax[1][1] * qf2 + ax[0][1] * qf1 + ax[1][2] * qe1);
                    let af1 = cross(&AngVelEH, &pf1) - j3 * (ax[0][0] * vf1 + ax[0][1] * vf2 + ax[0][2] * ve1);
                    let ae1 = cross(&AngVelEH, &pe1) - j3 * (ax[2][2] * ve1 + ax[1][2] * vf2 + ax[0][2] * vf1);
                    let af2 = cross(&AngVelEH, &pf2) - j3 * (ax[1][1] * vf2 + ax[0][1] * vf1 + ax[1][2] * ve1);
                    ps[f1][0] = pf1;
                    ps[e1][0] = pe1;
                    ps[f2][0] = pf2;
                    (pf1 * vf1 + pe1 * ve1 + pf2 * vf2, af1 * vf1 + ae1 * ve1 + af2 * vf2)
                };
                // The hub DOFs move the node rigidly with point Q and the hub: summed over
                // them, their partials give v_Q + w_H x r_QS and a_Q + w_H x (w_H x r_QS +
                // v_HS) + alpha_H x r_QS, so their own QD2T-independent terms are not needed.
                // Stored only where the assembly reads them (the tip always, below); CalcOuts
                // takes them from RtHS::plinvel_es.
                for &i in phl {
                    ps[i][0] = pQ[i][0] + cross(&pH[i][0], &rQS);
                }
                n.LinVelES = LinVelEQ + EwHXrQS + LinVelHS;
                n.LinAccESt = LinAccEQt + cross(&AngVelEH, &(EwHXrQS + LinVelHS)) + cross(&AngAccEHt, &rQS) + acc;
            }
            if !hub_at_nodes[k] {
                let tip = &mut self.blade[k][p.BldNodes];
                for &i in PHl {
                    tip.PLinVelES[i][0] = pQ[i][0] + cross(&pH[i][0], &tip.rQS);
                }
            }
            // FAST evaluates the tip-brake velocity with the outermost analysis node's m2.
            let tip_vel = self.blade[k][p.BldNodes].LinVelES;
            self.LinVelESm2[k] = tip_vel.dot(&self.cs.nodes[k][p.BldNodes - 1].m2);
        }
    }

    /// The tail-furl points (W, I, J, K) and, when the platform or tower moved, the tower
    /// nodes.
    #[inline(always)]
    fn tail_and_tower_kinematics(&mut self, p: &StructParams, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], live: &Live) {
        let (PZl, PNl, PAl, PXl) = (live.PZ.as_slice(), live.PN.as_slice(), live.PA.as_slice(), live.PX.as_slice());
        let EwNXrOW = cross(&self.AngVelEN, &self.rOW);
        let EwAXrWI = cross(&self.AngVelEA, &self.rWI);
        let EwAXrWJ = cross(&self.AngVelEA, &self.rWJ);
        let EwAXrWK = cross(&self.AngVelEA, &self.rWK);
        let (pO, pN, pA) = (&self.PLinVelEO, &self.PAngVelEN, &self.PAngVelEA);
        carry(pO, pN, PZl, PNl, &self.rOW, &EwNXrOW, QDT, &mut self.PLinVelEW, &mut self.LinAccEWt, None);
        carry(&self.PLinVelEW, pA, PZl, PAl, &self.rWI, &EwAXrWI, QDT, &mut self.PLinVelEI, &mut self.LinAccEIt, None);
        carry(&self.PLinVelEW, pA, PZl, PAl, &self.rWJ, &EwAXrWJ, QDT, &mut self.PLinVelEJ, &mut self.LinAccEJt, None);
        let mut v = self.LinVelEZ;
        carry(&self.PLinVelEW, pA, PZl, PAl, &self.rWK, &EwAXrWK, QDT, &mut self.PLinVelEK, &mut self.LinAccEKt, Some(&mut v));
        self.LinVelEK = v;

        // Tower nodes: they depend only on the platform and tower DOFs (and which of those
        // are live), so they are recomputed only when one of those changed.
        let mut key = [0u64; 3 * DOF_Yaw];
        for i in 0..DOF_Yaw {
            key[i] = QT[i].to_bits();
            key[DOF_Yaw + i] = QDT[i].to_bits();
            key[2 * DOF_Yaw + i] = u64::from(live.on[i]);
        }
        if self.twr_key != Some(key) {
            self.twr_key = Some(key);
            self.tower_kinematics(p, QT, QDT, PXl);
        }
    }

    /// The tower-node part of [`RtHS::kinematics`] (`PXl`: the live platform rotations).
    #[inline(always)]
    fn tower_kinematics(&mut self, p: &StructParams, QT: &[f64; MAXDOF], QDT: &[f64; MAXDOF], PXl: &[usize]) {
        let (a1, a2, a3) = (self.cs.a1, self.cs.a2, self.cs.a3);
        let PX = [DOF_R, DOF_P, DOF_Y];
        let TWR = [DOF_TFA1, DOF_TSS1, DOF_TFA2, DOF_TSS2];
        let (pX, pZ) = (&self.PAngVelEX, &self.PLinVelEZ);
        for (j, t) in self.tower.iter_mut().enumerate() {
            let sfa = &p.TwrFASF[j];
            let sss = &p.TwrSSSF[j];
            let fa = &p.AxRedTFA[j];
            let ss = &p.AxRedTSS[j];
            t.rT0T = a1 * (sfa[0][0] * QT[DOF_TFA1] + sfa[1][0] * QT[DOF_TFA2])
                + a2 * (p.HNodes[j]
                    - 0.5
                        * (fa[0][0] * QT[DOF_TFA1] * QT[DOF_TFA1]
                            + fa[1][1] * QT[DOF_TFA2] * QT[DOF_TFA2]
                            + 2.0 * fa[0][1] * QT[DOF_TFA1] * QT[DOF_TFA2]
                            + ss[0][0] * QT[DOF_TSS1] * QT[DOF_TSS1]
                            + ss[1][1] * QT[DOF_TSS2] * QT[DOF_TSS2]
                            + 2.0 * ss[0][1] * QT[DOF_TSS1] * QT[DOF_TSS2]))
                + a3 * (sss[0][0] * QT[DOF_TSS1] + sss[1][0] * QT[DOF_TSS2]);
            t.rZT = self.rZT0 + t.rT0T;
            t.rT = self.rZ + t.rZT;
            // Only the platform and tower entries of a tower node's partials are ever nonzero
            // (the rest stay as RtHS::new left them), so only those are written.
            let pf = &mut t.PAngVelEF;
            for &i in &PX {
                pf[i] = pX[i];
            }
            pf[DOF_TFA1][0] = a3 * (-sfa[0][1]);
            pf[DOF_TSS1][0] = a1 * sss[0][1];
            pf[DOF_TFA2][0] = a3 * (-sfa[1][1]);
            pf[DOF_TSS2][0] = a1 * sss[1][1];
            t.AngVelEF = self.AngVelEX;
            t.AngPosEF = self.AngPosEX;
            t.AngAccEFt = self.AngAccEXt;
            for &i in &TWR {
                pf[i][1] = cross(&self.AngVelEX, &pf[i][0]);
                t.AngVelEF += pf[i][0] * QDT[i];
                t.AngPosEF += pf[i][0] * QT[i];
                t.AngAccEFt += pf[i][1] * QDT[i];
            }
            let EwXXrZT = cross(&self.AngVelEX, &t.rZT);
            let pt = &mut t.PLinVelET;
            for i in [DOF_Sg, DOF_Sw, DOF_Hv, DOF_R, DOF_P, DOF_Y] {
                pt[i] = pZ[i];
            }
            pt[DOF_TFA1][0] = a1 * sfa[0][0] - a2 * (fa[0][0] * QT[DOF_TFA1] + fa[0][1] * QT[DOF_TFA2]);
            pt[DOF_TSS1][0] = a3 * sss[0][0] - a2 * (ss[0][0] * QT[DOF_TSS1] + ss[0][1] * QT[DOF_TSS2]);
            pt[DOF_TFA2][0] = a1 * sfa[1][0] - a2 * (fa[1][1] * QT[DOF_TFA2] + fa[0][1] * QT[DOF_TFA1]);
            pt[DOF_TSS2][0] = a3 * sss[1][0] - a2 * (ss[1][1] * QT[DOF_TSS2] + ss[0][1] * QT[DOF_TSS1]);
            pt[DOF_TFA1][1] = cross(&self.AngVelEX, &pt[DOF_TFA1][0]) - a2 * (fa[0][0] * QDT[DOF_TFA1] + fa[0][1] * QDT[DOF_TFA2]);
            pt[DOF_TSS1][1] = cross(&self.AngVelEX, &pt[DOF_TSS1][0]) - a2 * (ss[0][0] * QDT[DOF_TSS1] + ss[0][1] * QDT[DOF_TSS2]);
            pt[DOF_TFA2][1] = cross(&self.AngVelEX, &pt[DOF_TFA2][0]) - a2 * (fa[1][1] * QDT[DOF_TFA2] + fa[0][1] * QDT[DOF_TFA1]);
            pt[DOF_TSS2][1] = cross(&self.AngVelEX, &pt[DOF_TSS2][0]) - a2 * (ss[1][1] * QDT[DOF_TSS2] + ss[0][1] * QDT[DOF_TSS1]);
            let mut LinVelXT = Z3;
            let mut acc = Z3;
            for &i in &TWR {
                LinVelXT += pt[i][0] * QDT[i];
                acc += pt[i][1] * QDT[i];
            }
            let mut vel = LinVelXT + self.LinVelEZ;
            let w = EwXXrZT + LinVelXT;
            for &i in PXl {
                pt[i][0] += cross(&pX[i][0], &t.rZT);
                pt[i][1] += cross(&pX[i][0], &w);
                vel += pt[i][0] * QDT[i];
                acc += pt[i][1] * QDT[i];
            }
            t.LinVelET = vel;
            t.LinAccETt = acc;
        }
    }
}
