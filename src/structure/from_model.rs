//! The structural parameters from the validated turbine model ([`crate::model::Turbine`]):
//! a one-time copy into the layout RtHS indexes (per node, fixed-size inner arrays).

#![allow(non_snake_case)]

use super::params::*;
use crate::model::Turbine;

impl StructParams {
    /// Copies the parameters RtHS and SetCoordSy read from the model.
    pub fn from_turbine(t: &Turbine) -> Self {
        let c = &t.conf;
        let m = &t.mass;
        let d = &t.drivetrain;
        let b = &t.blades;
        let w = &t.tower;
        let nb = c.NumBl;
        let bn = b.BldNodes;
        let tn = w.TwrNodes;
        let mut p = StructParams {
            NumBl: nb,
            BldNodes: bn,
            TwrNodes: tn,
            dof: Some(DofIndex::curvefast(nb)),
            Gravity: t.env.Gravity,
            AirDens: t.env.AirDens,
            GBoxEff: d.GBoxEff,
            GBRatio: d.GBRatio,
            GenDir: d.GenDir as f64,
            PtfmMass: m.PtfmMass,
            PtfmRIner: m.PtfmRIner,
            PtfmPIner: m.PtfmPIner,
            PtfmYIner: m.PtfmYIner,
            PtfmRef: c.PtfmRef,
            rZYzt: c.rZYzt,
            rZT0zt: c.rZT0zt,
            RefTwrHt: c.RefTwrHt,
            HNodes: w.HNodes.clone(),
            DHNodes: w.DHNodes.clone(),
            MassT: w.MassT.clone(),
            TwrFASF: (0..=tn).map(|j| [w.TwrFASF[0][j], w.TwrFASF[1][j]]).collect(),
            TwrSSSF: (0..=tn).map(|j| [w.TwrSSSF[0][j], w.TwrSSSF[1][j]]).collect(),
            AxRedTFA: (0..=tn)
                .map(|j| [[w.AxRedTFA[0][0][j], w.AxRedTFA[0][1][j]], [w.AxRedTFA[1][0][j], w.AxRedTFA[1][1][j]]])
                .collect(),
            AxRedTSS: (0..=tn)
                .map(|j| [[w.AxRedTSS[0][0][j], w.AxRedTSS[0][1][j]], [w.AxRedTSS[1][0][j], w.AxRedTSS[1][1][j]]])
                .collect(),
            KTFA: w.KTFA,
            CTFA: w.CTFA,
            KTSS: w.KTSS,
            CTSS: w.CTSS,
            YawBrMass: m.YawBrMass,
            NacMass: m.NacMass,
            Nacd2Iner: m.Nacd2Iner,
            NacCMxn: c.NacCMxn,
            NacCMyn: c.NacCMyn,
            NacCMzn: c.NacCMzn,
            YawSpr: t.yaw.YawSpr,
            YawDamp: t.yaw.YawDamp,
            RFrlPntxn: c.RFrlPntxn,
            RFrlPntyn: c.RFrlPntyn,
            RFrlPntzn: c.RFrlPntzn,
            RFrlMass: m.RFrlMass,
            RrfaIner: m.RrfaIner,
            rVDxn: c.rVDxn,
            rVDyn: c.rVDyn,
            rVDzn: c.rVDzn,
            rVIMUxn: c.rVIMUxn,
            rVIMUyn: c.rVIMUyn,
            rVIMUzn: c.rVIMUzn,
            rVPxn: c.rVPxn,
            rVPyn: c.rVPyn,
            rVPzn: c.rVPzn,
            CShftSkew: c.CShftSkew,
            SShftSkew: c.SShftSkew,
            CShftTilt: c.CShftTilt,
            SShftTilt: c.SShftTilt,
            OverHang: c.OverHang,
            GenIner: m.GenIner,
            DTTorSpr: d.DTTorSpr,
            DTTorDmp: d.DTTorDmp,
            UndSling: c.UndSling,
            HubCM: c.HubCM,
            HubMass: m.HubMass,
            Hubg1Iner: m.Hubg1Iner,
            Hubg2Iner: m.Hubg2Iner,
            HubRad: c.HubRad,
            CosDel3: c.CosDel3,
            SinDel3: c.SinDel3,
            TwoPiNB: t.constants.TwoPiNB,
            BldFlexL: b.BldFlexL,
            RNodes: b.RNodes.clone(),
            DRNodes: b.DRNodes.clone(),
            CAeroTwst: b.CAeroTwst.clone(),
            SAeroTwst: b.SAeroTwst.clone(),
            blades: Vec::with_capacity(nb),
            TFrlPntxn: c.TFrlPntxn,
            TFrlPntyn: c.TFrlPntyn,
            TFrlPntzn: c.TFrlPntzn,
            rWIxn: c.rWIxn,
            rWIyn: c.rWIyn,
            rWIzn: c.rWIzn,
            rWJxn: c.rWJxn,
            rWJyn: c.rWJyn,
            rWJzn: c.rWJzn,
            rWKxn: c.rWKxn,
            rWKyn: c.rWKyn,
            rWKzn: c.rWKzn,
            BoomMass: m.BoomMass,
            TFinMass: m.TFinMass,
            AtfaIner: m.AtfaIner,
            CTFinSkew: c.CTFinSkew,
            STFinSkew: c.STFinSkew,
            CTFinTilt: c.CTFinTilt,
            STFinTilt: c.STFinTilt,
            CTFinBank: c.CTFinBank,
            STFinBank: c.STFinBank,
            ..Default::default()
        };
        p.CRFrlSkew = c.CRFrlSkew;
        p.SRFrlSkew = c.SRFrlSkew;
        p.CRFrlTilt = c.CRFrlTilt;
        p.SRFrlTilt = c.SRFrlTilt;
        p.CRFrlSkw2 = c.CRFrlSkw2;
        p.SRFrlSkw2 = c.SRFrlSkw2;
        p.CRFrlTlt2 = c.CRFrlTlt2;
        p.SRFrlTlt2 = c.SRFrlTlt2;
        p.CSRFrlSkw = c.CSRFrlSkw;
        p.CSRFrlTlt = c.CSRFrlTlt;
        p.CTFrlSkew = c.CTFrlSkew;
        p.STFrlSkew = c.STFrlSkew;
        p.CTFrlTilt = c.CTFrlTilt;
        p.STFrlTilt = c.STFrlTilt;
        p.CTFrlSkw2 = c.CTFrlSkw2;
        p.STFrlSkw2 = c.STFrlSkw2;
        p.CTFrlTlt2 = c.CTFrlTlt2;
        p.STFrlTlt2 = c.STFrlTlt2;
        p.CSTFrlSkw = c.CSTFrlSkw;
        p.CSTFrlTlt = c.CSTFrlTlt;
        for k in 0..nb {
            let sf = &b.TwistedSF[k];
            let ax = &b.AxRedBld[k];
            p.blades.push(BladeParams {
                TwistedSF: (0..=bn)
                    .map(|j| {
                        let mut n = [[[0.0; 3]; 3]; 2];
                        for (i, row) in n.iter_mut().enumerate() {
                            for (l, v) in row.iter_mut().enumerate() {
                                *v = sf[i][l][j];
                            }
                        }
                        n
                    })
                    .collect(),
                AxRedBld: (0..=bn)
                    .map(|j| {
                        let mut n = [[0.0; 3]; 3];
                        for (i, row) in n.iter_mut().enumerate() {
                            for (l, v) in row.iter_mut().enumerate() {
                                *v = ax[i][l][j];
                            }
                        }
                        n
                    })
                    .collect(),
                MassB: b.MassB[k].clone(),
                CThetaS: b.CThetaS[k].clone(),
                SThetaS: b.SThetaS[k].clone(),
                rSAerCenn1: b.rSAerCenn1[k].clone(),
                rSAerCenn2: b.rSAerCenn2[k].clone(),
                KBF: b.KBF[k],
                CBF: b.CBF[k],
                KBE: b.KBE[k][0][0],
                CBE: b.CBE[k][0][0],
                TipMass: m.TipMass[k],
                CosPreC: c.CosPreC[k],
                SinPreC: c.SinPreC[k],
                ..Default::default()
            });
            if let Some(cb) = b.Curve.get(k).and_then(|c| c.as_ref()) {
                let bp = p.blades.last_mut().expect("just pushed");
                bp.curve = true;
                bp.Phi = cb.Phi.clone();
                bp.AxRed4 = cb.AxRed.clone();
                bp.KB4 = cb.KB;
                bp.CB4 = cb.CB;
                bp.InerBTor = cb.InerBTor.clone();
                bp.RefAxis = cb.RefAxis.clone();
                bp.RefRot = cb.RefSlope.iter().map(|s| tangent_rotation(s[0], s[1])).collect();
            }
        }
        p
    }
}

/// The rotation (j components) taking j3 onto the unit tangent of a reference axis with
/// slopes `s1 = dh1/dr`, `s2 = dh2/dr` about the axis j3 x tangent (Rodrigues): the
/// undeflected local element system of section 3.2 (CurveFAST's TransMat).
pub fn tangent_rotation(s1: f64, s2: f64) -> nalgebra::Matrix3<f64> {
    use nalgebra::{Matrix3, Vector3};
    let t = Vector3::new(s1, s2, 1.0).normalize();
    let k = Vector3::new(-t.y, t.x, 0.0); // j3 x t, |k| = sin(angle)
    let s2n = k.norm_squared();
    if s2n == 0.0 {
        return Matrix3::identity();
    }
    let kx = Matrix3::new(0.0, -k.z, k.y, k.z, 0.0, -k.x, -k.y, k.x, 0.0);
    Matrix3::identity() + kx + kx * kx * ((1.0 - t.z) / s2n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tangent_rotation_maps_j3_to_the_tangent() {
        let r = tangent_rotation(0.2, -0.3);
        let t = nalgebra::Vector3::new(0.2, -0.3, 1.0).normalize();
        assert!((r * nalgebra::Vector3::z() - t).norm() < 1e-14);
        assert!((r * r.transpose() - nalgebra::Matrix3::identity()).norm() < 1e-14);
        assert_eq!(tangent_rotation(0.0, 0.0), nalgebra::Matrix3::identity());
    }
}
