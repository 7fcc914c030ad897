//! [`Turbine::from_deck`]: copying the readers' structs into the model (the readers already
//! convert units as FAST's Input() does: degrees to radians, rpm to rad/s, % to fractions;
//! the Adj* factors are applied to the tables).

#![allow(non_snake_case, non_upper_case_globals)]

use super::build::AeroNodes;
use super::interp::{BladeStations, TowerStations};
use super::Turbine;
use crate::error::Error;
use crate::input::aerodyn::AeroDynInput;
use crate::input::blade::BladeFile;
use crate::input::deck::Deck;
use crate::input::fst::PrimaryFile;
use crate::input::furl::FurlFile;
use crate::input::platform::PlatformFile;
use crate::input::tower::TowerFile;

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

/// A gauge node list (1-based in the deck) as 0-based indices, checked against `n`.
fn gauges(p: &PrimaryFile, name: &str, nodes: &[i64], n: usize) -> crate::Result<Vec<usize>> {
    nodes
        .iter()
        .map(|&g| {
            if g < 1 || g as usize > n {
                Err(Error::Input(crate::error::InputError::invalid(
                    &p.path,
                    p.lines.get(name),
                    name,
                    format!("must be between 1 and {n} (inclusive), found {g}"),
                )))
            } else {
                Ok(g as usize - 1)
            }
        })
        .collect()
}

impl AeroNodes {
    /// The blade discretisation of an AeroDyn input file.
    pub fn from_aerodyn(ad: &AeroDynInput) -> AeroNodes {
        AeroNodes {
            RElm: ad.elements.iter().map(|e| e.RNodes).collect(),
            Twist: ad.elements.iter().map(|e| e.AeroTwst).collect(),
            Chord: ad.elements.iter().map(|e| e.Chord).collect(),
            AirDens: ad.AirDens,
            DTAero: ad.DTAero,
        }
    }
}

impl Turbine {
    /// Builds the turbine from the primary, tower and blade files and the AeroDyn blade
    /// discretisation, for decks without furling or platform files (those give
    /// `Error::Unsupported`; use [`Turbine::from_deck`] or [`Turbine::from_files_with`]).
    pub fn from_files(
        p: &PrimaryFile,
        tower: &TowerFile,
        blades: &[&BladeFile],
        aero: &AeroNodes,
    ) -> crate::Result<Turbine> {
        Turbine::from_files_with(p, tower, blades, None, None, aero)
    }

    /// Builds the turbine from the deck's files (FAST Input() after the reads, then Coeff):
    /// the furling file is needed when `Furling`, the platform file when `PtfmModel = 1`.
    pub fn from_files_with(
        p: &PrimaryFile,
        tower: &TowerFile,
        blades: &[&BladeFile],
        furl: Option<&FurlFile>,
        platform: Option<&PlatformFile>,
        aero: &AeroNodes,
    ) -> crate::Result<Turbine> {
        if matches!(p.PtfmModel, 2 | 3) {
            return Err(Error::Unsupported(format!(
                "{}:{}: PtfmModel = {} (offshore platform models) is not supported",
                p.path.display(),
                p.lines.get("PtfmModel").unwrap_or(0),
                p.PtfmModel
            )));
        }
        let nb = p.NumBl;
        let mut t = Turbine::blank(nb);
        simulation_and_turbine_control(&mut t, p);
        features_and_initial_conditions(&mut t, p);
        configuration_and_mass(&mut t, p);
        drivetrain_to_teeter(&mut t, p);
        output_section(&mut t, p, aero)?;
        platform_file(&mut t, p, platform)?;
        furling_file(&mut t, p, furl)?;
        tower_file(&mut t, tower);
        blade_files(&mut t, p, blades)?;
        curve_extensions(&mut t, p, blades, aero)?;
        let tables: Vec<BladeStations> = blades.iter().map(|f| blade_stations(f)).collect();
        t.complete(&tables, &tower_stations(tower), aero)?;
        t.build_curve(blades)?;
        Ok(t)
    }


    /// FAST's Input() and Coeff on a whole deck: the turbine the simulation runs.
    pub fn from_deck(deck: &Deck) -> crate::Result<Turbine> {
        let read;
        let ad = match &deck.aerodyn {
            Some(ad) => ad,
            None => {
                read = AeroDynInput::read(&deck.paths.aerodyn)?;
                &read
            }
        };
        let blades: Vec<&BladeFile> = deck.blades.iter().collect();
        let mut t = Turbine::from_files_with(
            &deck.primary,
            &deck.tower,
            &blades,
            deck.furl.as_ref(),
            deck.platform.as_ref(),
            &AeroNodes::from_aerodyn(ad),
        )?;
        if t.features.CompAero {
            let mut a = super::aerodyn::AeroDynModel::from_input(ad, Some(&deck.primary))?;
            a.curvefast = deck.blades.iter().any(|b| b.curve_ext.is_some());
            t.aerodyn = Some(a);
        }
        Ok(t)
    }
}

/// FAST Input(), GetPrimary's "Simulation Control" and "Turbine Control" sections into the model.
fn simulation_and_turbine_control(t: &mut Turbine, p: &PrimaryFile) {
    let g = &mut t.general;
    g.ADAMSPrep = p.ADAMSPrep;
    g.AnalMode = p.AnalMode;
    g.PtfmModel = p.PtfmModel;
    g.Furling = p.Furling;
    g.SumPrint = p.SumPrint;
    g.FTitle = p.FTitle.clone();

    t.sim.TMax = p.TMax;
    t.sim.DT = p.DT;

    let c = &mut t.cont;
    c.YCMode = p.YCMode;
    c.TYCOn = p.TYCOn;
    c.PCMode = p.PCMode;
    c.TPCOn = p.TPCOn;
    c.VSContrl = p.VSContrl;
    c.VS_RtGnSp = p.VS_RtGnSp;
    c.VS_RtTq = p.VS_RtTq;
    c.VS_Rgn2K = p.VS_Rgn2K;
    c.VS_SlPc = p.VS_SlPc;
    c.GenModel = p.GenModel;
    c.GenTiStr = p.GenTiStr;
    c.GenTiStp = p.GenTiStp;
    c.SpdGenOn = p.SpdGenOn;
    c.TimGenOn = p.TimGenOn;
    c.TimGenOf = p.TimGenOf;
    c.HSSBrMode = p.HSSBrMode;
    c.THSSBrDp = p.THSSBrDp;
    c.TiDynBrk = p.TiDynBrk.unwrap_or(0.0);
    c.TTpBrDp = p.TTpBrDp.clone();
    c.TBDepISp = p.TBDepISp.clone();
    c.TYawManS = p.TYawManS;
    c.TYawManE = p.TYawManE;
    c.NacYawF = p.NacYawF;
    c.TPitManS = p.TPitManS.clone();
    c.TPitManE = p.TPitManE.clone();
    c.BlPitch = p.BlPitch.clone();
    c.BlPitchF = p.BlPitchF.clone();
}

/// GetPrimary's "Environmental Conditions", "Feature Flags" and "Initial Conditions".
fn features_and_initial_conditions(t: &mut Turbine, p: &PrimaryFile) {
    t.env.Gravity = p.Gravity;

    let f = &mut t.features;
    f.FlapDOF1 = p.FlapDOF1;
    f.FlapDOF2 = p.FlapDOF2;
    f.EdgeDOF = p.EdgeDOF;
    f.TorsDOF = p.TorsDOF;
    f.TeetDOF = p.TeetDOF;
    f.DrTrDOF = p.DrTrDOF;
    f.GenDOF = p.GenDOF;
    f.YawDOF = p.YawDOF;
    f.TwFADOF1 = p.TwFADOF1;
    f.TwFADOF2 = p.TwFADOF2;
    f.TwSSDOF1 = p.TwSSDOF1;
    f.TwSSDOF2 = p.TwSSDOF2;
    f.CompAero = p.CompAero;
    f.CompNoise = p.CompNoise;

    let i = &mut t.init;
    i.OoPDefl = p.OoPDefl;
    i.IPDefl = p.IPDefl;
    i.TeetDefl = p.TeetDefl;
    i.Azimuth = p.Azimuth;
    i.RotSpeed = p.RotSpeed;
    i.NacYaw = p.NacYaw;
    i.TTDspFA = p.TTDspFA;
    i.TTDspSS = p.TTDspSS;
}

/// GetPrimary's "Turbine Configuration" and "Mass and Inertia".
fn configuration_and_mass(t: &mut Turbine, p: &PrimaryFile) {
    let k = &mut t.conf;
    k.TipRad = p.TipRad;
    k.HubRad = p.HubRad;
    k.PSpnElN = 0;
    k.UndSling = p.UndSling;
    k.HubCM = p.HubCM;
    k.OverHang = p.OverHang;
    k.NacCMxn = p.NacCMxn;
    k.NacCMyn = p.NacCMyn;
    k.NacCMzn = p.NacCMzn;
    k.TowerHt = p.TowerHt;
    k.Twr2Shft = p.Twr2Shft;
    k.TwrRBHt = p.TwrRBHt;
    k.ShftTilt = p.ShftTilt;
    k.Delta3 = p.Delta3;
    k.PreCone = p.PreCone.clone();
    k.AzimB1Up = p.AzimB1Up;

    let m = &mut t.mass;
    m.YawBrMass = p.YawBrMass;
    m.NacMass = p.NacMass;
    m.HubMass = p.HubMass;
    m.TipMass = p.TipMass.clone();
    m.NacYIner = p.NacYIner;
    m.GenIner = p.GenIner;
    m.HubIner = p.HubIner;
}

/// GetPrimary's "Drivetrain", "Induction Generator", "Thevenin-Equivalent Induction
/// Generator", "Tower", "Nacelle Yaw", "Teeter" and "Tip-Brake" sections.
fn drivetrain_to_teeter(t: &mut Turbine, p: &PrimaryFile) {
    let d = &mut t.drivetrain;
    d.GBoxEff = p.GBoxEff;
    d.GenEff = p.GenEff;
    d.GBRatio = p.GBRatio;
    d.GBRevers = p.GBRevers;
    d.HSSBrTqF = p.HSSBrTqF;
    d.HSSBrDT = p.HSSBrDT;
    d.DTTorSpr = p.DTTorSpr;
    d.DTTorDmp = p.DTTorDmp;
    d.SIG_SlPc = p.SIG_SlPc;
    d.SIG_SySp = p.SIG_SySp;
    d.SIG_RtTq = p.SIG_RtTq;
    d.SIG_PORt = p.SIG_PORt;
    d.TEC_Freq = p.TEC_Freq;
    d.TEC_NPol = p.TEC_NPol;
    d.TEC_SRes = p.TEC_SRes;
    d.TEC_RRes = p.TEC_RRes;
    d.TEC_VLL = p.TEC_VLL;
    d.TEC_SLR = p.TEC_SLR;
    d.TEC_RLR = p.TEC_RLR;
    d.TEC_MR = p.TEC_MR;

    t.tower.TwrNodes = p.TwrNodes;
    t.yaw.YawSpr = p.YawSpr;
    t.yaw.YawDamp = p.YawDamp;
    t.yaw.YawNeut = p.YawNeut;

    let te = &mut t.teeter;
    te.TeetMod = p.TeetMod;
    te.TeetDmpP = p.TeetDmpP;
    te.TeetDmp = p.TeetDmp;
    te.TeetCDmp = p.TeetCDmp;
    te.TeetSStP = p.TeetSStP;
    te.TeetHStP = p.TeetHStP;
    te.TeetSSSp = p.TeetSSSp;
    te.TeetHSSp = p.TeetHSSp;

    t.tipbrakes.TBDrConN = p.TBDrConN;
    t.tipbrakes.TBDrConD = p.TBDrConD;
    t.tipbrakes.TpBrDT = p.TpBrDT;
}

/// GetPrimary's "Output" section; the gage nodes checked against the tower and AeroDyn nodes.
fn output_section(t: &mut Turbine, p: &PrimaryFile, aero: &AeroNodes) -> crate::Result<()> {
    let o = &mut t.output;
    o.TabDelim = p.TabDelim;
    o.OutFmt = p.OutFmt.clone();
    o.TStart = p.TStart;
    o.DecFact = p.DecFact;
    o.SttsTime = p.SttsTime;
    o.NcIMUxn = p.NcIMUxn;
    o.NcIMUyn = p.NcIMUyn;
    o.NcIMUzn = p.NcIMUzn;
    o.ShftGagL = p.ShftGagL;
    o.NTwGages = p.NTwGages;
    o.NBlGages = p.NBlGages;
    o.OutList = p.OutList.iter().map(|c| c.name.clone()).collect();
    o.TwrGagNd = gauges(p, "TwrGagNd", &p.TwrGagNd, p.TwrNodes)?;
    o.BldGagNd = gauges(p, "BldGagNd", &p.BldGagNd, aero.RElm.len())?;
    Ok(())
}

/// GetPtfm: the platform file, needed when `PtfmModel = 1`.
fn platform_file(t: &mut Turbine, p: &PrimaryFile, platform: Option<&PlatformFile>) -> crate::Result<()> {
    if p.PtfmModel == 1 {
        let pf = platform.ok_or_else(|| {
            Error::Unsupported(format!("{}: PtfmModel = 1 needs the platform file", p.path.display()))
        })?;
        if pf.PtfmLdMod != 0 && pf.PtfmLdMod != 1 {
            return Err(Error::Unsupported(format!(
                "{}: PtfmLdMod = {} (platform hydrodynamics) is not supported",
                pf.path.display(),
                pf.PtfmLdMod
            )));
        }
        let f = &mut t.features;
        f.PtfmSgDOF = pf.PtfmSgDOF;
        f.PtfmSwDOF = pf.PtfmSwDOF;
        f.PtfmHvDOF = pf.PtfmHvDOF;
        f.PtfmRDOF = pf.PtfmRDOF;
        f.PtfmPDOF = pf.PtfmPDOF;
        f.PtfmYDOF = pf.PtfmYDOF;
        f.CompHydro = pf.CompHydro;
        let i = &mut t.init;
        i.PtfmSurge = pf.PtfmSurge;
        i.PtfmSway = pf.PtfmSway;
        i.PtfmHeave = pf.PtfmHeave;
        i.PtfmRoll = pf.PtfmRoll;
        i.PtfmPitch = pf.PtfmPitch;
        i.PtfmYaw = pf.PtfmYaw;
        t.conf.TwrDraft = pf.TwrDraft;
        t.conf.PtfmCM = pf.PtfmCM;
        t.conf.PtfmRef = pf.PtfmRef;
        let m = &mut t.mass;
        m.PtfmMass = pf.PtfmMass;
        m.PtfmRIner = pf.PtfmRIner;
        m.PtfmPIner = pf.PtfmPIner;
        m.PtfmYIner = pf.PtfmYIner;
        t.platform.PtfmLdMod = pf.PtfmLdMod;
    }
    Ok(())
}

/// GetFurl: the furling file, needed when `Furling`.
fn furling_file(t: &mut Turbine, p: &PrimaryFile, furl: Option<&FurlFile>) -> crate::Result<()> {
    if p.Furling {
        let ff = furl.ok_or_else(|| {
            Error::Unsupported(format!("{}: Furling = True needs the furling file", p.path.display()))
        })?;
        t.features.RFrlDOF = ff.RFrlDOF;
        t.features.TFrlDOF = ff.TFrlDOF;
        t.init.RotFurl = ff.RotFurl;
        t.init.TailFurl = ff.TailFurl;
        let k = &mut t.conf;
        k.Yaw2Shft = ff.Yaw2Shft;
        k.ShftSkew = ff.ShftSkew;
        (k.RFrlCMxn, k.RFrlCMyn, k.RFrlCMzn) = (ff.RFrlCMxn, ff.RFrlCMyn, ff.RFrlCMzn);
        (k.BoomCMxn, k.BoomCMyn, k.BoomCMzn) = (ff.BoomCMxn, ff.BoomCMyn, ff.BoomCMzn);
        (k.TFinCMxn, k.TFinCMyn, k.TFinCMzn) = (ff.TFinCMxn, ff.TFinCMyn, ff.TFinCMzn);
        (k.TFinCPxn, k.TFinCPyn, k.TFinCPzn) = (ff.TFinCPxn, ff.TFinCPyn, ff.TFinCPzn);
        (k.TFinSkew, k.TFinTilt, k.TFinBank) = (ff.TFinSkew, ff.TFinTilt, ff.TFinBank);
        (k.RFrlPntxn, k.RFrlPntyn, k.RFrlPntzn) = (ff.RFrlPntxn, ff.RFrlPntyn, ff.RFrlPntzn);
        (k.RFrlSkew, k.RFrlTilt) = (ff.RFrlSkew, ff.RFrlTilt);
        (k.TFrlPntxn, k.TFrlPntyn, k.TFrlPntzn) = (ff.TFrlPntxn, ff.TFrlPntyn, ff.TFrlPntzn);
        (k.TFrlSkew, k.TFrlTilt) = (ff.TFrlSkew, ff.TFrlTilt);
        let m = &mut t.mass;
        (m.RFrlMass, m.BoomMass, m.TFinMass) = (ff.RFrlMass, ff.BoomMass, ff.TFinMass);
        (m.RFrlIner, m.TFrlIner) = (ff.RFrlIner, ff.TFrlIner);
        let r = &mut t.rfurl;
        (r.RFrlMod, r.RFrlSpr, r.RFrlDmp, r.RFrlCDmp) = (ff.RFrlMod, ff.RFrlSpr, ff.RFrlDmp, ff.RFrlCDmp);
        (r.RFrlUSSP, r.RFrlDSSP, r.RFrlUSSpr, r.RFrlDSSpr) = (ff.RFrlUSSP, ff.RFrlDSSP, ff.RFrlUSSpr, ff.RFrlDSSpr);
        (r.RFrlUSDP, r.RFrlDSDP, r.RFrlUSDmp, r.RFrlDSDmp) = (ff.RFrlUSDP, ff.RFrlDSDP, ff.RFrlUSDmp, ff.RFrlDSDmp);
        let tf = &mut t.tfurl;
        (tf.TFrlMod, tf.TFrlSpr, tf.TFrlDmp, tf.TFrlCDmp) = (ff.TFrlMod, ff.TFrlSpr, ff.TFrlDmp, ff.TFrlCDmp);
        (tf.TFrlUSSP, tf.TFrlDSSP, tf.TFrlUSSpr, tf.TFrlDSSpr) = (ff.TFrlUSSP, ff.TFrlDSSP, ff.TFrlUSSpr, ff.TFrlDSSpr);
        (tf.TFrlUSDP, tf.TFrlDSDP, tf.TFrlUSDmp, tf.TFrlDSDmp) = (ff.TFrlUSDP, ff.TFrlDSDP, ff.TFrlUSDmp, ff.TFrlDSDmp);
        let ta = &mut t.tailaero;
        ta.TFinMod = ff.TFinMod;
        ta.TFinNFoil = ff.TFinNFoil.max(0) as usize;
        ta.TFinArea = ff.TFinArea;
        ta.SubAxInd = ff.SubAxInd;
    }
    Ok(())
}

/// GetTower: the tower file's damping, tuners and mode shapes.
fn tower_file(t: &mut Turbine, tower: &TowerFile) {
    // tower file
    let tw = &mut t.tower;
    tw.TwrFADmp = tower.TwrFADmp;
    tw.TwrSSDmp = tower.TwrSSDmp;
    tw.FAStTunr = tower.FAStTunr;
    tw.SSStTunr = tower.SSStTunr;
    t.modes.TwFAM1Sh = tower.TwFAM1Sh;
    t.modes.TwFAM2Sh = tower.TwFAM2Sh;
    t.modes.TwSSM1Sh = tower.TwSSM1Sh;
    t.modes.TwSSM2Sh = tower.TwSSM2Sh;
    t.modes.CalcTMode = tower.CalcTMode.unwrap_or(false);
}

/// GetBladeStrucProp: the blade files' damping, tuner and mode shapes (one file per blade).
fn blade_files(t: &mut Turbine, p: &PrimaryFile, blades: &[&BladeFile]) -> crate::Result<()> {
    let nb = p.NumBl;
    // blade files
    if blades.len() != nb {
        return Err(Error::Unsupported(format!("{} blade files for NumBl = {nb}", blades.len())));
    }
    let b = &mut t.blades;
    b.BldFDamp = blades.iter().map(|f| f.BldFlDmp).collect();
    b.BldEDamp = blades.iter().map(|f| f.BldEdDmp).collect();
    b.FStTunr = blades.iter().map(|f| f.FlStTunr).collect();
    t.modes.BldFl1Sh = blades.iter().map(|f| f.BldFl1Sh).collect();
    t.modes.BldFl2Sh = blades.iter().map(|f| f.BldFl2Sh).collect();
    t.modes.BldEdgSh = blades.iter().map(|f| f.BldEdgSh).collect();
    t.modes.CalcBModes = blades.iter().map(|f| f.CalcBMode.unwrap_or(false)).collect();
    Ok(())
}

/// CurveFAST's blade-file extensions, checked against AeroDyn's nodes (Larwood 2009, table
/// 2.1); TorsDOF needs them on every blade.
fn curve_extensions(t: &mut Turbine, p: &PrimaryFile, blades: &[&BladeFile], aero: &AeroNodes) -> crate::Result<()> {
    let nb = p.NumBl;
    // CurveFAST blade-file extensions, checked against AeroDyn's nodes (table 2.1)
    t.blades.CurveExt = super::curve::read_extensions(blades, &aero.RElm, p.TipRad)?;
    if p.TorsDOF {
        if let Some(k) = (0..nb).find(|&k| t.blades.CurveExt.get(k).is_none_or(|e| e.is_none())) {
            return Err(Error::Input(crate::error::InputError {
                file: p.path.clone(),
                line: p.lines.get("TorsDOF"),
                variable: "TorsDOF".into(),
                message: format!(
                    "= True needs the torsion mode of a CurveFAST blade file (section BLADE TORSION \
                     AND FINITE-ELEMENT MODE SHAPES, written by curvefem), but blade {}'s file {} has none",
                    k + 1,
                    blades[k].path.display()
                ),
            }));
        }
    }
    Ok(())
}
