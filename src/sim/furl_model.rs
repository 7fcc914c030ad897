//! A furling turbine's model: the primary, tower and blade files as
//! [`Turbine::from_files`] reads them, completed with the furl file's geometry, masses, DOF
//! switches, initial furl angles, spring/damper and tail-fin inputs (FAST_IO.f90 GetFurl and
//! Input()). A stop-gap until the model builder takes the furl file itself.

#![allow(non_snake_case)]

use crate::input::blade::BladeFile;
use crate::input::fst::PrimaryFile;
use crate::input::furl::FurlFile;
use crate::input::tower::TowerFile;
use crate::model::{AeroNodes, BladeStations, TowerStations, Turbine};

/// Builds the turbine of a furling deck (FAST's Input with Furling = True, then Coeff).
pub fn turbine_with_furl(p: &PrimaryFile, tower: &TowerFile, blades: &[&BladeFile], aero: &AeroNodes, f: &FurlFile) -> crate::Result<Turbine> {
    let mut plain = p.clone();
    plain.Furling = false;
    let mut t = Turbine::from_files(&plain, tower, blades, aero)?;
    t.general.Furling = true;
    let fe = &mut t.features;
    fe.RFrlDOF = f.RFrlDOF;
    fe.TFrlDOF = f.TFrlDOF;
    t.init.RotFurl = f.RotFurl;
    t.init.TailFurl = f.TailFurl;
    let c = &mut t.conf;
    c.Yaw2Shft = f.Yaw2Shft;
    c.ShftSkew = f.ShftSkew;
    c.RFrlCMxn = f.RFrlCMxn;
    c.RFrlCMyn = f.RFrlCMyn;
    c.RFrlCMzn = f.RFrlCMzn;
    c.BoomCMxn = f.BoomCMxn;
    c.BoomCMyn = f.BoomCMyn;
    c.BoomCMzn = f.BoomCMzn;
    c.TFinCMxn = f.TFinCMxn;
    c.TFinCMyn = f.TFinCMyn;
    c.TFinCMzn = f.TFinCMzn;
    c.TFinCPxn = f.TFinCPxn;
    c.TFinCPyn = f.TFinCPyn;
    c.TFinCPzn = f.TFinCPzn;
    c.TFinSkew = f.TFinSkew;
    c.TFinTilt = f.TFinTilt;
    c.TFinBank = f.TFinBank;
    c.RFrlPntxn = f.RFrlPntxn;
    c.RFrlPntyn = f.RFrlPntyn;
    c.RFrlPntzn = f.RFrlPntzn;
    c.RFrlSkew = f.RFrlSkew;
    c.RFrlTilt = f.RFrlTilt;
    c.TFrlPntxn = f.TFrlPntxn;
    c.TFrlPntyn = f.TFrlPntyn;
    c.TFrlPntzn = f.TFrlPntzn;
    c.TFrlSkew = f.TFrlSkew;
    c.TFrlTilt = f.TFrlTilt;
    let m = &mut t.mass;
    m.RFrlMass = f.RFrlMass;
    m.BoomMass = f.BoomMass;
    m.TFinMass = f.TFinMass;
    m.RFrlIner = f.RFrlIner;
    m.TFrlIner = f.TFrlIner;
    let r = &mut t.rfurl;
    r.RFrlMod = f.RFrlMod;
    r.RFrlSpr = f.RFrlSpr;
    r.RFrlDmp = f.RFrlDmp;
    r.RFrlCDmp = f.RFrlCDmp;
    r.RFrlUSSP = f.RFrlUSSP;
    r.RFrlDSSP = f.RFrlDSSP;
    r.RFrlUSSpr = f.RFrlUSSpr;
    r.RFrlDSSpr = f.RFrlDSSpr;
    r.RFrlUSDP = f.RFrlUSDP;
    r.RFrlDSDP = f.RFrlDSDP;
    r.RFrlUSDmp = f.RFrlUSDmp;
    r.RFrlDSDmp = f.RFrlDSDmp;
    let r = &mut t.tfurl;
    r.TFrlMod = f.TFrlMod;
    r.TFrlSpr = f.TFrlSpr;
    r.TFrlDmp = f.TFrlDmp;
    r.TFrlCDmp = f.TFrlCDmp;
    r.TFrlUSSP = f.TFrlUSSP;
    r.TFrlDSSP = f.TFrlDSSP;
    r.TFrlUSSpr = f.TFrlUSSpr;
    r.TFrlDSSpr = f.TFrlDSSpr;
    r.TFrlUSDP = f.TFrlUSDP;
    r.TFrlDSDP = f.TFrlDSDP;
    r.TFrlUSDmp = f.TFrlUSDmp;
    r.TFrlDSDmp = f.TFrlDSDmp;
    let a = &mut t.tailaero;
    a.TFinMod = f.TFinMod;
    a.TFinNFoil = f.TFinNFoil.max(1) as usize;
    a.TFinArea = f.TFinArea;
    a.SubAxInd = f.SubAxInd;
    let tables: Vec<BladeStations> = blades.iter().map(|b| blade_stations(b)).collect();
    t.complete(&tables, &tower_stations(tower), aero)?;
    Ok(t)
}

/// The station table of a blade file in InterpBld's form.
fn blade_stations(b: &BladeFile) -> BladeStations {
    let st = &b.stations;
    let col = |f: &dyn Fn(&crate::input::blade::BladeStation) -> f64| st.iter().map(f).collect();
    let adams = st.iter().all(|s| s.adams.is_some());
    let acol = |f: &dyn Fn(&crate::input::blade::BladeAdamsCols) -> f64| -> Vec<f64> {
        if adams {
            st.iter().map(|s| f(s.adams.as_ref().expect("checked"))).collect()
        } else {
            Vec::new()
        }
    };
    BladeStations {
        BlFract: col(&|s| s.BlFract),
        AerCen: col(&|s| s.AerCen),
        StrcTwst: col(&|s| s.StrcTwst),
        BMassDen: col(&|s| s.BMassDen),
        FlpStff: col(&|s| s.FlpStff),
        EdgStff: col(&|s| s.EdgStff),
        GJStff: acol(&|a| a.GJStff),
        EAStff: acol(&|a| a.EAStff),
        Alpha: acol(&|a| a.Alpha),
        FlpIner: acol(&|a| a.FlpIner),
        EdgIner: acol(&|a| a.EdgIner),
        PrecrvRef: acol(&|a| a.PrecrvRef),
        PreswpRef: acol(&|a| a.PreswpRef),
        FlpcgOf: acol(&|a| a.FlpcgOf),
        EdgcgOf: acol(&|a| a.EdgcgOf),
        FlpEAOf: acol(&|a| a.FlpEAOf),
        EdgEAOf: acol(&|a| a.EdgEAOf),
    }
}

/// The station table of the tower file in InterpTwr's form.
fn tower_stations(t: &TowerFile) -> TowerStations {
    let st = &t.stations;
    let col = |f: &dyn Fn(&crate::input::tower::TowerStation) -> f64| st.iter().map(f).collect();
    let adams = st.iter().all(|s| s.adams.is_some());
    let acol = |f: &dyn Fn(&crate::input::tower::TowerAdamsCols) -> f64| -> Vec<f64> {
        if adams {
            st.iter().map(|s| f(s.adams.as_ref().expect("checked"))).collect()
        } else {
            Vec::new()
        }
    };
    TowerStations {
        HtFract: col(&|s| s.HtFract),
        TMassDen: col(&|s| s.TMassDen),
        TwFAStif: col(&|s| s.TwFAStif),
        TwSSStif: col(&|s| s.TwSSStif),
        TwGJStif: acol(&|a| a.TwGJStif),
        TwEAStif: acol(&|a| a.TwEAStif),
        TwFAIner: acol(&|a| a.TwFAIner),
        TwSSIner: acol(&|a| a.TwSSIner),
        TwFAcgOf: acol(&|a| a.TwFAcgOf),
        TwSScgOf: acol(&|a| a.TwSScgOf),
    }
}

