//! Coordinate systems of FAST v7 (SetCoordSy) and the small-rotation transformation of the
//! NWTC library (SmllRotTrans).
//!
//! Vectors are in FAST's internal inertial frame: z1 = downwind (IEC xi), z2 = up (IEC zi),
//! z3 = -IEC yi. Every triad below is expressed in that frame.

#![allow(non_snake_case)]

use nalgebra::{Matrix3, Vector3};

use super::params::*;

pub type V3 = Vector3<f64>;

/// Angle past which a "small" rotation is flagged (NWTC's LrgAngle, about 23 degrees).
pub const LRG_ANGLE: f64 = 0.4;

/// NWTC_Num's SmllRotTrans: the orthonormal transformation matrix for three small rotations
/// `theta1..3` about X1, X2, X3 (rad), built so that the result stays orthonormal for any
/// angle (the linearised matrix corrected by the closest orthonormal one). Returns the
/// matrix and whether any angle exceeds [`LRG_ANGLE`] (FAST warns once when it does).
#[inline(always)]
pub fn smll_rot_trans(theta1: f64, theta2: f64, theta3: f64) -> (Matrix3<f64>, bool) {
    let large = theta1.abs() > LRG_ANGLE || theta2.abs() > LRG_ANGLE || theta3.abs() > LRG_ANGLE;
    let t11 = theta1 * theta1;
    let t22 = theta2 * theta2;
    let t33 = theta3 * theta3;
    let sqrd_sum = t11 + t22 + t33;
    let sqrt1 = (1.0 + sqrd_sum).sqrt();
    let com_denom = sqrd_sum * sqrt1;
    if com_denom == 0.0 {
        return (Matrix3::identity(), large);
    }
    let t12s = theta1 * theta2 * (sqrt1 - 1.0);
    let t13s = theta1 * theta3 * (sqrt1 - 1.0);
    let t23s = theta2 * theta3 * (sqrt1 - 1.0);
    let m = Matrix3::new(
        (t11 * sqrt1 + t22 + t33) / com_denom,
        (theta3 * sqrd_sum + t12s) / com_denom,
        (-theta2 * sqrd_sum + t13s) / com_denom,
        (-theta3 * sqrd_sum + t12s) / com_denom,
        (t11 + t22 * sqrt1 + t33) / com_denom,
        (theta1 * sqrd_sum + t23s) / com_denom,
        (theta2 * sqrd_sum + t13s) / com_denom,
        (-theta1 * sqrd_sum + t23s) / com_denom,
        (t11 + t22 + t33 * sqrt1) / com_denom,
    );
    (m, large)
}

/// Applies row `r` of a transformation matrix to a triad: `T(r,1) x1 + T(r,2) x2 + T(r,3) x3`.
#[inline(always)]
fn row(t: &Matrix3<f64>, r: usize, x1: &V3, x2: &V3, x3: &V3) -> V3 {
    x1 * t[(r, 0)] + x2 * t[(r, 1)] + x3 * t[(r, 2)]
}

/// The deflected element system of a CurveFAST blade node in j components (section 3.2,
/// eqs. 3.2-3.3): the structurally twisted axes, turned onto the undeflected reference-axis
/// tangent (`RefRot`, TransMat), then by the small rotation of the eigenvector rotations
/// summed over the modes (SmllRotTrans of Σ q_m {rx, ry, rz}_m). Returns n1, n2, n3 and
/// whether the rotation was large.
#[inline(always)]
pub fn curve_element_frame(bp: &BladeParams, j: usize, cts: f64, sts: f64, q: &[f64; 4]) -> ([Vector3<f64>; 3], bool) {
    let ph = &bp.Phi[j];
    let mut th = [0.0; 3];
    for (m, qm) in q.iter().enumerate() {
        for c in 0..3 {
            th[c] += qm * ph[m][3 + c];
        }
    }
    let (a, large) = smll_rot_trans(th[0], th[1], th[2]);
    let r0 = &bp.RefRot[j];
    let at = a.transpose();
    let l = [Vector3::new(cts, -sts, 0.0), Vector3::new(sts, cts, 0.0), Vector3::new(0.0, 0.0, 1.0)];
    ([at * (r0 * l[0]), at * (r0 * l[1]), at * (r0 * l[2])], large)
}

/// Per blade-node triads.
#[derive(Debug, Clone, Copy, Default)]
pub struct NodeTriads {
    /// Element-fixed structural axes (deflected).
    pub n1: V3,
    pub n2: V3,
    pub n3: V3,
    /// The second structural axis rotated back by pitch + structural twist (FAST's m2, for
    /// the tip brake; m1 and m3 = n3 only give te1..te3, so they are not kept).
    pub m2: V3,
    /// Aerodynamic chord axes (pitch + aerodynamic twist).
    pub te1: V3,
    pub te2: V3,
    pub te3: V3,
}

/// The coordinate systems of FAST v7 (module CoordSys).
#[derive(Debug, Clone)]
pub struct CoordSys {
    pub z1: V3,
    pub z2: V3,
    pub z3: V3,
    /// Tower base / platform.
    pub a1: V3,
    pub a2: V3,
    pub a3: V3,
    /// Tower top / base plate.
    pub b1: V3,
    pub b2: V3,
    pub b3: V3,
    /// Nacelle.
    pub d1: V3,
    pub d2: V3,
    pub d3: V3,
    /// Rotor-furl and its axis.
    pub rf1: V3,
    pub rf2: V3,
    pub rf3: V3,
    pub rfa: V3,
    /// Shaft (non-rotating).
    pub c1: V3,
    pub c2: V3,
    pub c3: V3,
    /// Azimuth (rotating).
    pub e1: V3,
    pub e2: V3,
    pub e3: V3,
    /// Teeter.
    pub f1: V3,
    pub f2: V3,
    pub f3: V3,
    /// Hub (delta-3).
    pub g1: V3,
    pub g2: V3,
    pub g3: V3,
    /// Coned, per blade.
    pub i1: [V3; MAXBL],
    pub i2: [V3; MAXBL],
    pub i3: [V3; MAXBL],
    /// Pitched, per blade.
    pub j1: [V3; MAXBL],
    pub j2: [V3; MAXBL],
    pub j3: [V3; MAXBL],
    /// Tower element-fixed, per tower node.
    pub t1: Vec<V3>,
    pub t2: Vec<V3>,
    pub t3: Vec<V3>,
    /// Blade node triads, `nodes[k][j]`.
    pub nodes: Vec<Vec<NodeTriads>>,
    /// Tail-furl and its axis.
    pub tf1: V3,
    pub tf2: V3,
    pub tf3: V3,
    pub tfa: V3,
    /// Tail fin.
    pub p1: V3,
    pub p2: V3,
    pub p3: V3,
    /// Whether a small-angle rotation was large in the last evaluation (FAST warns once).
    pub large_rotation: Option<&'static str>,
    /// Cosine and sine of each blade's azimuth offset 2 pi k / NumBl (constant).
    grot: [(f64, f64); MAXBL],
    /// The platform-rotation and tower QT the a, t and b triads were last set from, and the
    /// large-rotation note they raised.
    twr_key: Option<[u64; 7]>,
    twr_large: Option<&'static str>,
    /// cos and sin of the yaw, teeter, pitch and furl angles (mostly unchanged between calls).
    trig_yaw: TrigMemo,
    trig_teet: TrigMemo,
    trig_pitch: [TrigMemo; MAXBL],
    trig_rfrl: TrigMemo,
    trig_tfrl: TrigMemo,
    /// Per blade: the pitch angle (bits) `pitch_twist` was computed for, and per node the cos
    /// and sin of pitch + structural twist and of pitch + aerodynamic twist.
    pitch_key: [Option<u64>; MAXBL],
    pitch_twist: Vec<Vec<[f64; 4]>>,
}

/// cos and sin of the last angle asked for.
#[derive(Debug, Clone, Copy, Default)]
struct TrigMemo(Option<(u64, f64, f64)>);

impl TrigMemo {
    #[inline(always)]
    fn cos_sin(&mut self, x: f64) -> (f64, f64) {
        match self.0 {
            Some((b, c, s)) if b == x.to_bits() => (c, s),
            _ => {
                let (c, s) = (x.cos(), x.sin());
                self.0 = Some((x.to_bits(), c, s));
                (c, s)
            }
        }
    }
}

impl CoordSys {
    /// Workspace sized for `p`.
    pub fn new(p: &StructParams) -> Self {
        let z = V3::zeros();
        CoordSys {
            z1: V3::x(),
            z2: V3::y(),
            z3: V3::z(),
            a1: z,
            a2: z,
            a3: z,
            b1: z,
            b2: z,
            b3: z,
            d1: z,
            d2: z,
            d3: z,
            rf1: z,
            rf2: z,
            rf3: z,
            rfa: z,
            c1: z,
            c2: z,
            c3: z,
            e1: z,
            e2: z,
            e3: z,
            f1: z,
            f2: z,
            f3: z,
            g1: z,
            g2: z,
            g3: z,
            i1: [z; MAXBL],
            i2: [z; MAXBL],
            i3: [z; MAXBL],
            j1: [z; MAXBL],
            j2: [z; MAXBL],
            j3: [z; MAXBL],
            t1: vec![z; p.TwrNodes],
            t2: vec![z; p.TwrNodes],
            t3: vec![z; p.TwrNodes],
            nodes: vec![vec![NodeTriads::default(); p.BldNodes]; p.NumBl],
            tf1: z,
            tf2: z,
            tf3: z,
            tfa: z,
            p1: z,
            p2: z,
            p3: z,
            large_rotation: None,
            grot: std::array::from_fn(|k| {
                let a = p.TwoPiNB * k as f64;
                (a.cos(), a.sin())
            }),
            twr_key: None,
            twr_large: None,
            trig_yaw: TrigMemo::default(),
            trig_teet: TrigMemo::default(),
            trig_pitch: [TrigMemo::default(); MAXBL],
            trig_rfrl: TrigMemo::default(),
            trig_tfrl: TrigMemo::default(),
            pitch_key: [None; MAXBL],
            pitch_twist: vec![vec![[0.0; 4]; p.BldNodes]; p.NumBl],
        }
    }

    /// FAST's SetCoordSy: every triad from the DOF displacements `QT`, the blade pitch
    /// angles `BlPitch` (rad) and the teeter angle (zero for 3 blades). A workspace serves
    /// the one `p` it was made for (it keeps the triads that did not change).
    #[inline(always)]
    pub fn set(&mut self, p: &StructParams, di: &DofIndex, QT: &[f64; MAXDOF], BlPitch: &[f64; MAXBL], TeetAng: f64) {
        let (z1, z2, z3) = (self.z1, self.z2, self.z3);
        // The platform and tower triads depend only on those DOFs (a parked or rigid tower
        // keeps them for the whole run).
        let key = [QT[DOF_R], QT[DOF_Y], QT[DOF_P], QT[DOF_TFA1], QT[DOF_TSS1], QT[DOF_TFA2], QT[DOF_TSS2]].map(f64::to_bits);
        if self.twr_key != Some(key) {
            self.twr_key = Some(key);
            self.large_rotation = None;

            let (tm, large) = smll_rot_trans(QT[DOF_R], QT[DOF_Y], -QT[DOF_P]);
            if large {
                self.large_rotation = Some("platform displacement");
            }
            self.a1 = row(&tm, 0, &z1, &z2, &z3);
            self.a2 = row(&tm, 1, &z1, &z2, &z3);
            self.a3 = row(&tm, 2, &z1, &z2, &z3);
            let (a1, a2, a3) = (self.a1, self.a2, self.a3);

            for j in 0..p.TwrNodes {
                let sf = &p.TwrFASF[j];
                let ss = &p.TwrSSSF[j];
                let theta_fa = -sf[0][1] * QT[DOF_TFA1] - sf[1][1] * QT[DOF_TFA2];
                let theta_ss = ss[0][1] * QT[DOF_TSS1] + ss[1][1] * QT[DOF_TSS2];
                let (tm, large) = smll_rot_trans(theta_ss, 0.0, theta_fa);
                if large {
                    self.large_rotation = Some("tower deflection");
                }
                self.t1[j] = row(&tm, 0, &a1, &a2, &a3);
                self.t2[j] = row(&tm, 1, &a1, &a2, &a3);
                self.t3[j] = row(&tm, 2, &a1, &a2, &a3);
            }

            let top = p.TwrNodes;
            let theta_fa = -p.TwrFASF[top][0][1] * QT[DOF_TFA1] - p.TwrFASF[top][1][1] * QT[DOF_TFA2];
            let theta_ss = p.TwrSSSF[top][0][1] * QT[DOF_TSS1] + p.TwrSSSF[top][1][1] * QT[DOF_TSS2];
            let (tm, large) = smll_rot_trans(theta_ss, 0.0, theta_fa);
            if large {
                self.large_rotation = Some("tower deflection");
            }
            self.b1 = row(&tm, 0, &a1, &a2, &a3);
            self.b2 = row(&tm, 1, &a1, &a2, &a3);
            self.b3 = row(&tm, 2, &a1, &a2, &a3);
            self.twr_large = self.large_rotation;
        }
        self.large_rotation = self.twr_large;
        let (b1, b2, b3) = (self.b1, self.b2, self.b3);

        let (cy, sy) = self.trig_yaw.cos_sin(QT[DOF_Yaw]);
        self.d1 = b1 * cy - b3 * sy;
        self.d2 = b2;
        self.d3 = b1 * sy + b3 * cy;
        let (d1, d2, d3) = (self.d1, self.d2, self.d3);

        // Rotor-furl: rotation of the nacelle triad about the skewed, tilted furl axis.
        let rfrl = FurlAxis {
            CSkew: p.CRFrlSkew, SSkew: p.SRFrlSkew, CTilt: p.CRFrlTilt, STilt: p.SRFrlTilt,
            CSkw2: p.CRFrlSkw2, SSkw2: p.SRFrlSkw2, CTlt2: p.CRFrlTlt2, STlt2: p.SRFrlTlt2,
            CSSkw: p.CSRFrlSkw, CSTlt: p.CSRFrlTlt,
        };
        (self.rf1, self.rf2, self.rf3, self.rfa) = rfrl.rotate(d1, d2, d3, self.trig_rfrl.cos_sin(QT[DOF_RFrl]));
        let (rf1, rf2, rf3) = (self.rf1, self.rf2, self.rf3);

        self.c1 = rf1 * (p.CShftSkew * p.CShftTilt) + rf2 * p.SShftTilt - rf3 * (p.SShftSkew * p.CShftTilt);
        self.c2 = -rf1 * (p.CShftSkew * p.SShftTilt) + rf2 * p.CShftTilt + rf3 * (p.SShftSkew * p.SShftTilt);
        self.c3 = rf1 * p.SShftSkew + rf3 * p.CShftSkew;
        let (c1, c2, c3) = (self.c1, self.c2, self.c3);

        let azim = QT[DOF_DrTr] + QT[DOF_GeAz];
        let (ca, sa) = (azim.cos(), azim.sin());
        self.e1 = c1;
        self.e2 = c2 * ca + c3 * sa;
        self.e3 = -c2 * sa + c3 * ca;
        let (e1, e2, e3) = (self.e1, self.e2, self.e3);

        let (ct, st) = self.trig_teet.cos_sin(TeetAng);
        self.f1 = e1 * ct - e3 * st;
        self.f2 = e2;
        self.f3 = e1 * st + e3 * ct;
        let (f1, f2, f3) = (self.f1, self.f2, self.f3);

        self.g1 = f1;
        self.g2 = f2 * p.CosDel3 + f3 * p.SinDel3;
        self.g3 = -f2 * p.SinDel3 + f3 * p.CosDel3;
        let (g1, g2, g3) = (self.g1, self.g2, self.g3);

        for k in 0..p.NumBl {
            let bp = &p.blades[k];
            let (cg, sg) = self.grot[k];
            let g1p = g1;
            let g2p = g2 * cg + g3 * sg;
            let g3p = -g2 * sg + g3 * cg;
            let i1 = g1p * bp.CosPreC - g3p * bp.SinPreC;
            let i2 = g2p;
            let i3 = g1p * bp.SinPreC + g3p * bp.CosPreC;
            let (cp, sp) = self.trig_pitch[k].cos_sin(BlPitch[k]);
            // the pitch + twist angles' cos and sin change only with the pitch
            if self.pitch_key[k] != Some(BlPitch[k].to_bits()) {
                self.pitch_key[k] = Some(BlPitch[k].to_bits());
                for (j, pt) in self.pitch_twist[k].iter_mut().enumerate() {
                    let (cts, sts) = (bp.CThetaS[j], bp.SThetaS[j]);
                    *pt = [
                        cp * cts - sp * sts,
                        cp * sts + sp * cts,
                        cp * p.CAeroTwst[j] - sp * p.SAeroTwst[j],
                        cp * p.SAeroTwst[j] + sp * p.CAeroTwst[j],
                    ];
                }
            }
            let pitch_twist = &self.pitch_twist[k];
            let j1 = i1 * cp - i2 * sp;
            let j2 = i1 * sp + i2 * cp;
            let j3 = i3;
            self.i1[k] = i1;
            self.i2[k] = i2;
            self.i3[k] = i3;
            self.j1[k] = j1;
            self.j2[k] = j2;
            self.j3[k] = j3;

            let f1 = di.DOF_BF[k][0];
            let f2 = di.DOF_BF[k][1];
            let e1 = di.DOF_BE[k];
            let q4 = [QT[f1], QT[f2], QT[e1], QT[di.DOF_BT[k]]];
            for j in 0..p.BldNodes {
                let (cts, sts) = (bp.CThetaS[j], bp.SThetaS[j]);
                let (n1, n2, n3) = if bp.curve {
                    let (n, large) = curve_element_frame(bp, j, cts, sts, &q4);
                    if large {
                        self.large_rotation = Some("blade deflection");
                    }
                    let jv = |v: &Vector3<f64>| j1 * v.x + j2 * v.y + j3 * v.z;
                    (jv(&n[0]), jv(&n[1]), jv(&n[2]))
                } else {
                    let lj1 = j1 * cts - j2 * sts;
                    let lj2 = j1 * sts + j2 * cts;
                    let lj3 = j3;
                    let sf = &bp.TwistedSF[j];
                    let theta_oop = sf[0][0][1] * QT[f1] + sf[0][1][1] * QT[f2] + sf[0][2][1] * QT[e1];
                    let theta_ip = -sf[1][0][1] * QT[f1] - sf[1][1][1] * QT[f2] - sf[1][2][1] * QT[e1];
                    let theta_lxb = cts * theta_ip - sts * theta_oop;
                    let theta_lyb = sts * theta_ip + cts * theta_oop;
                    let (tm, large) = smll_rot_trans(theta_lxb, theta_lyb, 0.0);
                    if large {
                        self.large_rotation = Some("blade deflection");
                    }
                    (row(&tm, 0, &lj1, &lj2, &lj3), row(&tm, 1, &lj1, &lj2, &lj3), row(&tm, 2, &lj1, &lj2, &lj3))
                };
                let [cpts, spts, cpta, spta] = pitch_twist[j];
                let m1 = n1 * cpts + n2 * spts;
                let m2 = -n1 * spts + n2 * cpts;
                let m3 = n3;
                self.nodes[k][j] = NodeTriads {
                    n1,
                    n2,
                    n3,
                    m2,
                    te1: m1 * cpta - m2 * spta,
                    te2: m1 * spta + m2 * cpta,
                    te3: m3,
                };
            }
        }

        let tfrl = FurlAxis {
            CSkew: p.CTFrlSkew, SSkew: p.STFrlSkew, CTilt: p.CTFrlTilt, STilt: p.STFrlTilt,
            CSkw2: p.CTFrlSkw2, SSkw2: p.STFrlSkw2, CTlt2: p.CTFrlTlt2, STlt2: p.STFrlTlt2,
            CSSkw: p.CSTFrlSkw, CSTlt: p.CSTFrlTlt,
        };
        (self.tf1, self.tf2, self.tf3, self.tfa) = tfrl.rotate(d1, d2, d3, self.trig_tfrl.cos_sin(QT[DOF_TFrl]));
        let (tf1, tf2, tf3) = (self.tf1, self.tf2, self.tf3);

        self.p1 = tf1 * (p.CTFinSkew * p.CTFinTilt) + tf2 * p.STFinTilt - tf3 * (p.STFinSkew * p.CTFinTilt);
        self.p2 = tf1 * (p.STFinSkew * p.STFinBank - p.CTFinSkew * p.STFinTilt * p.CTFinBank)
            + tf2 * (p.CTFinTilt * p.CTFinBank)
            + tf3 * (p.CTFinSkew * p.STFinBank + p.STFinSkew * p.STFinTilt * p.CTFinBank);
        self.p3 = tf1 * (p.STFinSkew * p.CTFinBank + p.CTFinSkew * p.STFinTilt * p.STFinBank)
            - tf2 * (p.CTFinTilt * p.STFinBank)
            + tf3 * (p.CTFinSkew * p.CTFinBank - p.STFinSkew * p.STFinTilt * p.STFinBank);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn orthonormal(m: &Matrix3<f64>) -> f64 {
        (m * m.transpose() - Matrix3::identity()).abs().max()
    }

    #[test]
    fn smll_rot_trans_is_orthonormal_and_first_order_exact() {
        let (m, large) = smll_rot_trans(0.01, -0.02, 0.03);
        assert!(!large);
        assert!(orthonormal(&m) < 1e-14);
        // To first order the matrix is I + skew: T(1,2) = theta3, T(1,3) = -theta2, T(2,3) = theta1.
        assert!((m[(0, 1)] - 0.03).abs() < 1e-3);
        assert!((m[(0, 2)] - 0.02).abs() < 1e-3);
        assert!((m[(1, 2)] - 0.01).abs() < 1e-3);
        let (m, large) = smll_rot_trans(0.5, 0.0, 0.0);
        assert!(large);
        assert!(orthonormal(&m) < 1e-14);
        assert_eq!(smll_rot_trans(0.0, 0.0, 0.0).0, Matrix3::identity());
    }

    #[test]
    fn triads_stay_orthonormal_under_motion() {
        let mut p = StructParams::blank(3, 4, 3);
        p.set_furl_axes(0.3, 0.2, -0.4, 0.1);
        p.CShftTilt = (-0.1f64).cos();
        p.SShftTilt = (-0.1f64).sin();
        for j in 0..=3 {
            p.TwrFASF[j][0][1] = 0.01 * j as f64;
            p.TwrSSSF[j][0][1] = 0.02 * j as f64;
        }
        for b in p.blades.iter_mut() {
            b.CosPreC = (0.05f64).cos();
            b.SinPreC = (0.05f64).sin();
            for n in b.TwistedSF.iter_mut() {
                n[0][0][1] = 0.1;
                n[1][2][1] = 0.05;
            }
        }
        let di = p.dof_index();
        let mut q = [0.0; MAXDOF];
        q[DOF_R] = 0.02;
        q[DOF_P] = -0.03;
        q[DOF_Y] = 0.01;
        q[DOF_TFA1] = 0.5;
        q[DOF_TSS1] = -0.3;
        q[DOF_Yaw] = 0.7;
        q[DOF_RFrl] = 0.2;
        q[DOF_GeAz] = 1.3;
        q[DOF_TFrl] = -0.4;
        q[di.DOF_BF[1][0]] = 0.8;
        q[di.DOF_BE[2]] = -0.4;
        let mut cs = CoordSys::new(&p);
        cs.set(&p, &di, &q, &[0.1, 0.2, 0.3], 0.0);
        let check = |a: V3, b: V3, c: V3| {
            assert!((a.norm() - 1.0).abs() < 1e-12);
            assert!((b.norm() - 1.0).abs() < 1e-12);
            assert!(a.dot(&b).abs() < 1e-12);
            assert!((a.cross(&b) - c).norm() < 1e-12, "right-handed");
        };
        check(cs.a1, cs.a2, cs.a3);
        check(cs.b1, cs.b2, cs.b3);
        check(cs.d1, cs.d2, cs.d3);
        check(cs.rf1, cs.rf2, cs.rf3);
        check(cs.c1, cs.c2, cs.c3);
        check(cs.e1, cs.e2, cs.e3);
        check(cs.g1, cs.g2, cs.g3);
        check(cs.tf1, cs.tf2, cs.tf3);
        check(cs.p1, cs.p2, cs.p3);
        for k in 0..3 {
            check(cs.j1[k], cs.j2[k], cs.j3[k]);
            for n in &cs.nodes[k] {
                check(n.n1, n.n2, n.n3);
                check(n.te1, n.te2, n.te3);
            }
        }
        // The furl axis is a fixed direction of the rotation it describes.
        assert!((cs.rfa.norm() - 1.0).abs() < 1e-12);
        // With zero furl the rotor-furl triad is the nacelle triad.
        let mut q0 = q;
        q0[DOF_RFrl] = 0.0;
        cs.set(&p, &di, &q0, &[0.0; 3], 0.0);
        assert!((cs.rf1 - cs.d1).norm() < 1e-14 && (cs.rf3 - cs.d3).norm() < 1e-14);
    }

    #[test]
    fn azimuth_rotates_the_rotor_about_the_shaft() {
        let p = StructParams::blank(3, 2, 2);
        let di = p.dof_index();
        let mut q = [0.0; MAXDOF];
        q[DOF_GeAz] = std::f64::consts::FRAC_PI_2;
        let mut cs = CoordSys::new(&p);
        cs.set(&p, &di, &q, &[0.0; 3], 0.0);
        // At 90 degrees azimuth e2 turns into c3 (FAST: blade 1 pointing sideways).
        assert!((cs.e2 - cs.c3).norm() < 1e-14);
        assert!((cs.j3[0] - cs.e3).norm() < 1e-14);
    }
}

/// The sines, cosines and their products of a furl axis's skew and tilt (SetCoordSy's rotor-furl
/// and tail-furl blocks share one rotation formula).
#[allow(non_snake_case)]
struct FurlAxis {
    CSkew: f64,
    SSkew: f64,
    CTilt: f64,
    STilt: f64,
    CSkw2: f64,
    SSkw2: f64,
    CTlt2: f64,
    STlt2: f64,
    CSSkw: f64,
    CSTlt: f64,
}

impl FurlAxis {
    /// The nacelle triad `d1, d2, d3` rotated by the angle of cosine and sine `(c, s)` about
    /// the skewed, tilted furl axis (Rodrigues' formula written out as FAST does), and the axis.
    #[inline(always)]
    fn rotate(&self, d1: V3, d2: V3, d3: V3, (c, s): (f64, f64)) -> (V3, V3, V3, V3) {
        let a = self;
        let e1 = d1 * ((1.0 - a.CSkw2 * a.CTlt2) * c + a.CSkw2 * a.CTlt2)
            + d2 * (a.CSkew * a.CSTlt * (1.0 - c) - a.SSkew * a.CTilt * s)
            + d3 * (a.CSSkw * a.CTlt2 * (c - 1.0) - a.STilt * s);
        let e2 = d1 * (a.CSkew * a.CSTlt * (1.0 - c) + a.SSkew * a.CTilt * s)
            + d2 * (a.CTlt2 * c + a.STlt2)
            + d3 * (a.SSkew * a.CSTlt * (c - 1.0) + a.CSkew * a.CTilt * s);
        let e3 = d1 * (a.CSSkw * a.CTlt2 * (c - 1.0) + a.STilt * s)
            + d2 * (a.SSkew * a.CSTlt * (c - 1.0) - a.CSkew * a.CTilt * s)
            + d3 * ((1.0 - a.SSkw2 * a.CTlt2) * c + a.SSkw2 * a.CTlt2);
        let axis = d1 * (a.CSkew * a.CTilt) + d2 * a.STilt - d3 * (a.SSkew * a.CTilt);
        (e1, e2, e3, axis)
    }
}
