//! The sections of the primary file, each read as FAST's `GetPrimary` reads it, in file
//! order; [`PrimaryFile::parse`] calls them one after another on one cursor. Each section
//! fills its fields of the [`PrimaryFile`] and applies the checks that need only the values
//! read so far, in FAST's order (so that the first error of a bad deck is FAST's first).
#![allow(non_snake_case)]

use super::{is_v701_channel, DeckRevision, OutChannel, OutFileFmt, PrimaryFile, D2R, MAX_OUT_PTS, RPM2RPS};
use crate::error::InputError;
use crate::input::grammar::{SourceFile, Tracked};

/// Degrees to radians, element by element.
fn deg(v: &[f64]) -> Vec<f64> {
    v.iter().map(|x| x * D2R).collect()
}

/// One value per blade on consecutive lines (FAST `ReadAryLines` with NumBl), then, for a
/// 2-blader, the unused 3rd-blade line skipped.
fn blade_reals(t: &mut Tracked<'_>, name: &str, num_bl: usize) -> Result<Vec<f64>, InputError> {
    let v = t.real_lines(name, num_bl)?;
    if num_bl == 2 {
        t.skip_var(&format!("{name}(3)"))?;
    }
    Ok(v)
}

/// FAST `GetPrimary`, the header (title) and the "Simulation Control" section.
pub(super) fn simulation_control(t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Header: two lines skipped, the title, one line skipped (`READ (UnIn,'(//,A,/)')`).
    t.cur.skip(2, "FTitle")?;
    let (_, title) = t.cur.line("FTitle")?;
    f.FTitle = title.trim().to_string();
    t.lines.insert("FTitle", t.cur.last_line_no());
    t.cur.skip(1, "FTitle")?;

    // Simulation control (FAST echoes this comment indented, in the echo header).
    let c = t.com("simulation control parameters")?;
    if let Some(last) = t.echo.last_mut() {
        *last = format!("  {}", c.trim_end());
    }
    f.Echo = t.logical("Echo")?;
    f.ADAMSPrep = t.int32("ADAMSPrep")?;
    let c = &*t;
    c.check((1..=3).contains(&f.ADAMSPrep), "ADAMSPrep", "must be 1, 2, or 3", f.ADAMSPrep)?;
    f.AnalMode = t.int32("AnalMode")?;
    t.check((1..=2).contains(&f.AnalMode), "AnalMode", "must be 1 or 2", f.AnalMode)?;
    let nb = t.int("NumBl")?;
    t.check((2..=3).contains(&nb), "NumBl", "must be either 2 or 3", nb)?;
    f.NumBl = nb as usize;
    f.TMax = t.real("TMax")?;
    // v7.00's range; v7.02 (told further down) allows more without text output.
    t.check(f.TMax >= 0.0, "TMax", "must be between 0.0 and 9999.999 (inclusive)", f.TMax)?;
    f.DT = t.real("DT")?;
    t.check(f.DT > 0.0, "DT", "must be greater than 0", f.DT)?;
    // FAST tests DT against TMax*EPSILON of its 4-byte reals.
    let eps_limit = f.TMax * f32::EPSILON as f64;
    t.check(f.DT > eps_limit, "DT", &format!("must be greater than {eps_limit:e} seconds"), f.DT)?;
    Ok(())
}

/// FAST `GetPrimary`, "Turbine Control": yaw, pitch and variable-speed control, generator start-up and stop, brakes, manual overrides, initial pitch (units converted as `Input()` does).
pub(super) fn turbine_control(t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Turbine control.
    t.com("turbine control parameters")?;
    f.YCMode = t.int32("YCMode")?;
    t.check(
        (0..=1).contains(&f.YCMode),
        "YCMode",
        "must be 0 or 1 (2, Simulink, needs FAST interfaced with Simulink)",
        f.YCMode,
    )?;
    f.TYCOn = t.real("TYCOn")?;
    t.nonneg(f.TYCOn, "TYCOn")?;
    f.PCMode = t.int32("PCMode")?;
    t.check(
        (0..=1).contains(&f.PCMode),
        "PCMode",
        "must be 0 or 1 (2, Simulink, needs FAST interfaced with Simulink)",
        f.PCMode,
    )?;
    f.TPCOn = t.real("TPCOn")?;
    t.nonneg(f.TPCOn, "TPCOn")?;
    f.VSContrl = t.int32("VSContrl")?;
    t.check(
        (0..=2).contains(&f.VSContrl),
        "VSContrl",
        "must be 0, 1, or 2 (3, Simulink, needs FAST interfaced with Simulink)",
        f.VSContrl,
    )?;
    let vs_rtgnsp = t.real("VS_RtGnSp")?;
    if f.VSContrl == 1 {
        t.positive(vs_rtgnsp, "VS_RtGnSp")?;
    }
    f.VS_RtTq = t.real("VS_RtTq")?;
    if f.VSContrl == 1 {
        t.nonneg(f.VS_RtTq, "VS_RtTq")?;
    }
    let vs_rgn2k = t.real("VS_Rgn2K")?;
    if f.VSContrl == 1 {
        let c = &*t;
        c.nonneg(vs_rgn2k, "VS_Rgn2K")?;
        c.check(
            vs_rgn2k * vs_rtgnsp * vs_rtgnsp <= f.VS_RtTq,
            "VS_Rgn2K",
            "VS_Rgn2K*VS_RtGnSp^2 must not be greater than VS_RtTq",
            vs_rgn2k * vs_rtgnsp * vs_rtgnsp,
        )?;
    }
    f.VS_SlPc = t.real("VS_SlPc")?;
    if f.VSContrl == 1 {
        t.positive(f.VS_SlPc, "VS_SlPc")?;
    }
    f.GenModel = t.int32("GenModel")?;
    t.check((1..=3).contains(&f.GenModel), "GenModel", "must be either 1, 2, or 3", f.GenModel)?;
    f.GenTiStr = t.logical("GenTiStr")?;
    f.GenTiStp = t.logical("GenTiStp")?;
    let spd_gen_on = t.real("SpdGenOn")?;
    t.nonneg(spd_gen_on, "SpdGenOn")?;
    f.TimGenOn = t.real("TimGenOn")?;
    t.nonneg(f.TimGenOn, "TimGenOn")?;
    f.TimGenOf = t.real("TimGenOf")?;
    t.nonneg(f.TimGenOf, "TimGenOf")?;
    f.HSSBrMode = t.int32("HSSBrMode")?;
    t.check((1..=2).contains(&f.HSSBrMode), "HSSBrMode", "must be 1 or 2", f.HSSBrMode)?;
    f.THSSBrDp = t.real("THSSBrDp")?;
    t.nonneg(f.THSSBrDp, "THSSBrDp")?;
    let l = t.skip_var("TiDynBrk")?;
    f.TiDynBrk = crate::input::grammar::items(l).first().and_then(|i| crate::input::grammar::parse_real(i.text));

    f.TTpBrDp = blade_reals(t, "TTpBrDp", f.NumBl)?;
    for (k, v) in f.TTpBrDp.iter().enumerate() {
        t.nonneg(*v, &format!("TTpBrDp({})", k + 1))?;
    }
    let tbdepisp = blade_reals(t, "TBDepISp", f.NumBl)?;
    for (k, v) in tbdepisp.iter().enumerate() {
        t.nonneg(*v, &format!("TBDepISp({})", k + 1))?;
    }
    f.TYawManS = t.real("TYawManS")?;
    t.nonneg(f.TYawManS, "TYawManS")?;
    f.TYawManE = t.real("TYawManE")?;
    t.check(f.TYawManE >= f.TYawManS, "TYawManE", "must not be less than TYawManS", f.TYawManE)?;
    let nacyawf = t.real("NacYawF")?;
    f.TPitManS = blade_reals(t, "TPitManS", f.NumBl)?;
    for (k, v) in f.TPitManS.iter().enumerate() {
        t.nonneg(*v, &format!("TPitManS({})", k + 1))?;
    }
    f.TPitManE = blade_reals(t, "TPitManE", f.NumBl)?;
    for (k, v) in f.TPitManE.iter().enumerate() {
        t.check(
            *v >= f.TPitManS[k],
            &format!("TPitManE({})", k + 1),
            &format!("must not be less than TPitManS({})", k + 1),
            v,
        )?;
    }
    let blpitch = blade_reals(t, "BlPitch", f.NumBl)?;
    for (k, v) in blpitch.iter().enumerate() {
        t.angle180(*v, &format!("BlPitch({})", k + 1))?;
    }
    let blpitchf = blade_reals(t, "BlPitchF", f.NumBl)?;
    // Optional controller-library lines (names as OpenFAST's ServoDyn), which FAST v7 lacks.
    f.DLL_FileName = if t.cur.peek_label().is_some_and(|l| l.eq_ignore_ascii_case("DLL_FileName")) { Some(t.string("DLL_FileName")?) } else { None };
    f.DLL_InFile = if f.DLL_FileName.is_some() && t.cur.peek_label().is_some_and(|l| l.eq_ignore_ascii_case("DLL_InFile")) { Some(t.string("DLL_InFile")?) } else { None };
    f.VS_RtGnSp = vs_rtgnsp * RPM2RPS;
    f.VS_Rgn2K = vs_rgn2k / (RPM2RPS * RPM2RPS);
    f.SpdGenOn = spd_gen_on * RPM2RPS;
    f.TBDepISp = tbdepisp.iter().map(|x| x * RPM2RPS).collect();
    f.NacYawF = nacyawf * D2R;
    f.BlPitch = deg(&blpitch);
    f.BlPitchF = deg(&blpitchf);
    Ok(())
}

/// FAST `GetPrimary`, "Environmental Conditions".
pub(super) fn environmental_conditions(t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Environmental conditions.
    t.com("environmental conditions")?;
    f.Gravity = t.real("Gravity")?;
    t.nonneg(f.Gravity, "Gravity")?;
    Ok(())
}

/// FAST `GetPrimary`, "Feature Flags": the DOF switches (with CurveFAST's optional `TorsDOF`) and the aero and noise switches.
pub(super) fn feature_flags(t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Feature flags.
    t.com("degree of freedom switches")?;
    f.FlapDOF1 = t.logical("FlapDOF1")?;
    f.FlapDOF2 = t.logical("FlapDOF2")?;
    if f.FlapDOF2 && !f.FlapDOF1 {
        log::warn!("{}: 2nd blade flap mode is enabled without the 1st (recommended only for debugging)", f.path.display());
    }
    f.EdgeDOF = t.logical("EdgeDOF")?;
    f.TorsDOF = if t.cur.peek_label().is_some_and(|l| l.eq_ignore_ascii_case("TorsDOF")) {
        t.logical("TorsDOF")?
    } else {
        false
    };
    f.TeetDOF = if f.NumBl == 2 { t.logical("TeetDOF")? } else { t.skip_var("TeetDOF").map(|_| false)? };
    f.DrTrDOF = t.logical("DrTrDOF")?;
    f.GenDOF = t.logical("GenDOF")?;
    f.YawDOF = t.logical("YawDOF")?;
    f.TwFADOF1 = t.logical("TwFADOF1")?;
    f.TwFADOF2 = t.logical("TwFADOF2")?;
    if f.TwFADOF2 && !f.TwFADOF1 {
        log::warn!("{}: 2nd tower fore-aft mode is enabled without the 1st (recommended only for debugging)", f.path.display());
    }
    f.TwSSDOF1 = t.logical("TwSSDOF1")?;
    f.TwSSDOF2 = t.logical("TwSSDOF2")?;
    if f.TwSSDOF2 && !f.TwSSDOF1 {
        log::warn!(
            "{}: 2nd tower side-to-side mode is enabled without the 1st (recommended only for debugging)",
            f.path.display()
        );
    }
    f.CompAero = t.logical("CompAero")?;
    f.CompNoise = t.logical("CompNoise")?;
    t.check(!f.CompNoise || f.CompAero, "CompNoise", "requires CompAero to be True", f.CompNoise)?;
    if f.CompNoise && f.AnalMode == 2 {
        log::info!("{}: noise is not computed during linearization, even though CompNoise is enabled", f.path.display());
    }
    Ok(())
}

/// FAST `GetPrimary`, "Initial Conditions" (units converted as `Input()` does).
pub(super) fn initial_conditions(t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Initial conditions.
    t.com("initial conditions")?;
    f.OoPDefl = t.real("OoPDefl")?;
    f.IPDefl = t.real("IPDefl")?;
    let teetdefl = if f.NumBl == 2 {
        let v = t.real("TeetDefl")?;
        t.angle180(v, "TeetDefl")?;
        v
    } else {
        t.skip_var("TeetDefl")?;
        0.0
    };
    f.Azimuth = t.real("Azimuth")?;
    t.check(
        (0.0..360.0).contains(&f.Azimuth),
        "Azimuth",
        "must be greater or equal to 0 and less than 360",
        f.Azimuth,
    )?;
    let rotspeed = t.real("RotSpeed")?;
    t.nonneg(rotspeed, "RotSpeed")?;
    let nacyaw = t.real("NacYaw")?;
    t.angle180(nacyaw, "NacYaw")?;
    f.TTDspFA = t.real("TTDspFA")?;
    f.TTDspSS = t.real("TTDspSS")?;
    f.TeetDefl = teetdefl * D2R;
    f.RotSpeed = rotspeed * RPM2RPS;
    f.NacYaw = nacyaw * D2R;
    Ok(())
}

/// FAST `GetPrimary`, "Turbine Configuration" (units converted as `Input()` does).
pub(super) fn turbine_configuration(t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Turbine configuration.
    t.com("turbine configuration")?;
    f.TipRad = t.real("TipRad")?;
    t.check(f.TipRad >= 0.0, "TipRad", "must be greater than 0", f.TipRad)?;
    f.HubRad = t.real("HubRad")?;
    t.check(
        f.HubRad >= 0.0 && f.HubRad < f.TipRad,
        "HubRad",
        "must be between 0 (inclusive) and TipRad (exclusive)",
        f.HubRad,
    )?;
    let l = t.skip_var("PSpnElN")?;
    f.PSpnElN = crate::input::grammar::items(l).first().and_then(|i| crate::input::grammar::parse_int(i.text));
    f.UndSling = if f.NumBl == 2 { t.real("UndSling")? } else { t.skip_var("UndSling").map(|_| 0.0)? };
    f.HubCM = t.real("HubCM")?;
    f.OverHang = t.real("OverHang")?;
    f.NacCMxn = t.real("NacCMxn")?;
    f.NacCMyn = t.real("NacCMyn")?;
    f.NacCMzn = t.real("NacCMzn")?;
    f.TowerHt = t.real("TowerHt")?;
    t.positive(f.TowerHt, "TowerHt")?;
    f.Twr2Shft = t.real("Twr2Shft")?;
    t.check(f.Twr2Shft >= 0.0, "Twr2Shft", "cannot be negative", f.Twr2Shft)?;
    f.TwrRBHt = t.real("TwrRBHt")?;
    t.check(
        f.TwrRBHt >= 0.0,
        "TwrRBHt",
        "must be greater or equal to 0 and less than TowerHt + TwrDraft",
        f.TwrRBHt,
    )?;
    let shfttilt = t.real("ShftTilt")?;
    t.check((-90.0..=90.0).contains(&shfttilt), "ShftTilt", "must be between -90 and 90 (inclusive)", shfttilt)?;
    let hh = f.TowerHt + f.Twr2Shft + f.OverHang * (shfttilt * D2R).sin();
    t.check(
        hh > f.TipRad,
        "ShftTilt",
        "TowerHt + Twr2Shft + OverHang*SIN(ShftTilt) must be greater than TipRad",
        hh,
    )?;
    let delta3 = if f.NumBl == 2 {
        let v = t.real("Delta3")?;
        t.check(v > -90.0 && v < 90.0, "Delta3", "must be between -90 and 90 (exclusive)", v)?;
        v
    } else {
        t.skip_var("Delta3")?;
        0.0
    };
    let precone = blade_reals(t, "PreCone", f.NumBl)?;
    for (k, v) in precone.iter().enumerate() {
        t.check(
            *v > -90.0 && *v < 90.0,
            &format!("PreCone({})", k + 1),
            "must be between -90 and 90 degrees (exclusive)",
            v,
        )?;
    }
    f.AzimB1Up = t.real("AzimB1Up")?;
    t.check((0.0..=360.0).contains(&f.AzimB1Up), "AzimB1Up", "must be between 0 and 360 (inclusive)", f.AzimB1Up)?;
    f.ShftTilt = shfttilt * D2R;
    f.Delta3 = delta3 * D2R;
    f.PreCone = deg(&precone);
    Ok(())
}

/// FAST `GetPrimary`, "Mass and Inertia".
pub(super) fn mass_and_inertia(t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Mass and inertia.
    t.com("mass and inertia")?;
    f.YawBrMass = t.real("YawBrMass")?;
    t.nonneg(f.YawBrMass, "YawBrMass")?;
    f.NacMass = t.real("NacMass")?;
    t.nonneg(f.NacMass, "NacMass")?;
    f.HubMass = t.real("HubMass")?;
    t.nonneg(f.HubMass, "HubMass")?;
    f.TipMass = blade_reals(t, "TipMass", f.NumBl)?;
    for (k, v) in f.TipMass.iter().enumerate() {
        t.nonneg(*v, &format!("TipMass({})", k + 1))?;
    }
    f.NacYIner = t.real("NacYIner")?;
    t.nonneg(f.NacYIner, "NacYIner")?;
    f.GenIner = t.real("GenIner")?;
    t.nonneg(f.GenIner, "GenIner")?;
    f.HubIner = t.real("HubIner")?;
    t.nonneg(f.HubIner, "HubIner")?;
    Ok(())
}

/// FAST `GetPrimary`, "Drivetrain" (units converted as `Input()` does).
pub(super) fn drivetrain(t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Drivetrain.
    t.com("drivetrain parameters")?;
    let gboxeff = t.real("GBoxEff")?;
    t.check(
        gboxeff > 0.0 && gboxeff <= 100.0,
        "GBoxEff",
        "must be greater than 0 and less than or equal to 100",
        gboxeff,
    )?;
    let geneff = t.real("GenEff")?;
    t.check((0.0..=100.0).contains(&geneff), "GenEff", "must be between 0 and 100 (inclusive)", geneff)?;
    f.GBRatio = t.real("GBRatio")?;
    t.positive(f.GBRatio, "GBRatio")?;
    f.GBRevers = t.logical("GBRevers")?;
    f.HSSBrTqF = t.real("HSSBrTqF")?;
    t.nonneg(f.HSSBrTqF, "HSSBrTqF")?;
    f.HSSBrDT = t.real("HSSBrDT")?;
    t.nonneg(f.HSSBrDT, "HSSBrDT")?;
    let l = t.skip_var("DynBrkFi")?;
    f.DynBrkFi = crate::input::grammar::items(l).first().map(|i| i.text.to_string()).unwrap_or_default();
    f.DTTorSpr = t.real("DTTorSpr")?;
    t.nonneg(f.DTTorSpr, "DTTorSpr")?;
    f.DTTorDmp = t.real("DTTorDmp")?;
    t.nonneg(f.DTTorDmp, "DTTorDmp")?;
    f.GBoxEff = gboxeff * 0.01;
    f.GenEff = geneff * 0.01;
    Ok(())
}

/// FAST `GetPrimary`, "Simple Induction Generator" and "Thevenin-Equivalent Induction Generator" (units converted as `Input()` does).
pub(super) fn induction_generators(t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Simple induction generator.
    t.com("simple-induction-generator parameters")?;
    f.SIG_SlPc = t.real("SIG_SlPc")?;
    if f.GenModel == 1 {
        t.positive(f.SIG_SlPc, "SIG_SlPc")?;
    }
    let sig_sysp = t.real("SIG_SySp")?;
    if f.GenModel == 1 {
        t.positive(sig_sysp, "SIG_SySp")?;
    }
    f.SIG_RtTq = t.real("SIG_RtTq")?;
    if f.GenModel == 1 {
        t.positive(f.SIG_RtTq, "SIG_RtTq")?;
    }
    f.SIG_PORt = t.real("SIG_PORt")?;
    if f.GenModel == 1 {
        t.check(f.SIG_PORt >= 1.0, "SIG_PORt", "must not be less than 1", f.SIG_PORt)?;
    }

    // Thevenin-equivalent induction generator.
    t.com("Thevenin-equivalent induction-generator parameters")?;
    let tec = f.GenModel == 2;
    f.TEC_Freq = t.real("TEC_Freq")?;
    if tec {
        t.positive(f.TEC_Freq, "TEC_Freq")?;
    }
    f.TEC_NPol = t.int32("TEC_NPol")?;
    if tec {
        t.check(
            f.TEC_NPol > 0 && f.TEC_NPol % 2 == 0,
            "TEC_NPol",
            "must be an even number greater than zero",
            f.TEC_NPol,
        )?;
    }
    let mut tec_vals = [0.0; 6];
    for (i, name) in ["TEC_SRes", "TEC_RRes", "TEC_VLL", "TEC_SLR", "TEC_RLR", "TEC_MR"].iter().enumerate() {
        tec_vals[i] = t.real(name)?;
        if tec {
            t.positive(tec_vals[i], name)?;
        }
    }
    [f.TEC_SRes, f.TEC_RRes, f.TEC_VLL, f.TEC_SLR, f.TEC_RLR, f.TEC_MR] = tec_vals;
    f.SIG_SySp = sig_sysp * RPM2RPS;
    Ok(())
}

/// FAST `GetPrimary`, "Platform", "Tower" and "Nacelle Yaw" (units converted as `Input()` does).
pub(super) fn platform_tower_yaw(t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Platform.
    t.com("platform parameters")?;
    f.PtfmModel = t.int32("PtfmModel")?;
    t.check((0..=3).contains(&f.PtfmModel), "PtfmModel", "must be either 0, 1, 2, or 3", f.PtfmModel)?;
    f.PtfmFile = t.string("PtfmFile")?;
    t.check(!f.PtfmFile.trim().is_empty() || f.PtfmModel == 0, "PtfmFile", "must not be an empty string", "\"\"")?;

    // Tower.
    t.com("tower parameters")?;
    let tn = t.int("TwrNodes")?;
    t.check(tn >= 1, "TwrNodes", "must not be less than 1", tn)?;
    f.TwrNodes = tn as usize;
    f.TwrFile = t.string("TwrFile")?;
    t.check(!f.TwrFile.trim().is_empty(), "TwrFile", "must not be an empty string", "\"\"")?;

    // Nacelle yaw.
    t.com("nacelle-yaw parameters")?;
    f.YawSpr = t.real("YawSpr")?;
    t.nonneg(f.YawSpr, "YawSpr")?;
    f.YawDamp = t.real("YawDamp")?;
    t.nonneg(f.YawDamp, "YawDamp")?;
    let yawneut = t.real("YawNeut")?;
    t.angle180(yawneut, "YawNeut")?;
    f.YawNeut = yawneut * D2R;
    Ok(())
}

/// FAST `GetPrimary`, "Furling", "Rotor-Teeter" and "Tip-Brake" (units converted as `Input()` does).
pub(super) fn furling_teeter_tip_brakes(t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Furling.
    t.com("furling parameters")?;
    f.Furling = t.logical("Furling")?;
    if f.Furling && f.OverHang > 0.0 {
        log::warn!(
            "{}: Furling = True with a downwind rotor (OverHang > 0); check for possible errors in the input files",
            f.path.display()
        );
    }
    f.FurlFile = t.string("FurlFile")?;
    t.check(!f.FurlFile.trim().is_empty() || !f.Furling, "FurlFile", "must not be an empty string", "\"\"")?;

    // Rotor teeter.
    t.com("rotor-teeter parameters")?;
    let mut teet = [0.0f64; 7];
    f.TeetMod = 0;
    let teet_names = ["TeetDmpP", "TeetDmp", "TeetCDmp", "TeetSStP", "TeetHStP", "TeetSSSp", "TeetHSSp"];
    if f.NumBl == 2 {
        f.TeetMod = t.int32("TeetMod")?;
        t.check((0..=2).contains(&f.TeetMod), "TeetMod", "must be 0, 1, or 2", f.TeetMod)?;
        for (i, name) in teet_names.iter().enumerate() {
            teet[i] = t.real(name)?;
            let c = &*t;
            let v = teet[i];
            match *name {
                "TeetDmpP" | "TeetSStP" => c.check((0.0..=180.0).contains(&v), name, "must be between 0 and 180 (inclusive)", v)?,
                "TeetHStP" => c.check(
                    v >= teet[3] && v <= 180.0,
                    name,
                    "must be between TeetSStP and 180 (inclusive)",
                    v,
                )?,
                _ => c.nonneg(v, name)?,
            }
        }
    } else {
        t.skip_var("TeetMod")?;
        for name in teet_names {
            t.skip_var(name)?;
        }
    }
    let [teetdmpp, teet_dmp, teet_c_dmp, teetsstp, teethstp, teet_sssp, teet_hssp] = teet;
    (f.TeetDmp, f.TeetCDmp, f.TeetSSSp, f.TeetHSSp) = (teet_dmp, teet_c_dmp, teet_sssp, teet_hssp);

    // Tip brakes.
    t.com("tip-brake parameters")?;
    f.TBDrConN = t.real("TBDrConN")?;
    t.nonneg(f.TBDrConN, "TBDrConN")?;
    f.TBDrConD = t.real("TBDrConD")?;
    t.check(f.TBDrConD >= f.TBDrConN, "TBDrConD", "must not be less than TBDrConN", f.TBDrConD)?;
    f.TpBrDT = t.real("TpBrDT")?;
    t.nonneg(f.TpBrDT, "TpBrDT")?;
    f.TeetDmpP = teetdmpp * D2R;
    f.TeetSStP = teetsstp * D2R;
    f.TeetHStP = teethstp * D2R;
    Ok(())
}

/// FAST `GetPrimary`, the file names: "Blade", "AeroDyn", "Noise", "ADAMS" and "Linearization".
pub(super) fn component_files(t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Blades.
    t.com("blade parameters")?;
    f.BldFile = t.string_lines("BldFile", f.NumBl)?;
    if f.NumBl == 2 {
        t.skip_var("BldFile(3)")?;
    }
    for (k, f) in f.BldFile.iter().enumerate() {
        t.check(!f.trim().is_empty(), &format!("BldFile({})", k + 1), "must not be an empty string", "\"\"")?;
    }

    // AeroDyn.
    t.com("AeroDyn parameters")?;
    f.ADFile = t.string("ADFile")?;
    t.check(!f.ADFile.trim().is_empty(), "ADFile", "must not be an empty string", "\"\"")?;

    // Noise.
    t.com("Noise parameters")?;
    f.NoiseFile = t.string("NoiseFile")?;
    t.check(!f.NoiseFile.trim().is_empty() || !f.CompNoise, "NoiseFile", "must not be an empty string", "\"\"")?;

    // ADAMS.
    t.com("ADAMS parameters")?;
    f.ADAMSFile = t.string("ADAMSFile")?;
    t.check(!f.ADAMSFile.trim().is_empty() || f.ADAMSPrep == 1, "ADAMSFile", "must not be an empty string", "\"\"")?;

    // Linearization.
    t.com("Linearization parameters")?;
    f.LinFile = t.string("LinFile")?;
    t.check(!f.LinFile.trim().is_empty() || f.AnalMode == 1, "LinFile", "must not be an empty string", "\"\"")?;
    Ok(())
}

/// FAST `GetPrimary`, "Output" and the OutList (FAST's `ChckOutLst` checks come later, in the deck reader).
pub(super) fn output(src: &SourceFile, t: &mut Tracked<'_>, f: &mut PrimaryFile) -> Result<(), InputError> {
    // Output.
    t.com("output parameters")?;
    f.SumPrint = t.logical("SumPrint")?;
    // v7.02's OutFileFmt: an integer where v7.00 has the TabDelim logical.
    let v702 = t.cur.peek_line().and_then(|l| crate::input::grammar::items(l).into_iter().next())
        .is_some_and(|i| !i.quoted && crate::input::grammar::parse_int(i.text).is_some());
    (f.revision, f.OutFileFmt) = if v702 {
        let n = t.int("OutFileFmt")?;
        let fmt = match n {
            1 => OutFileFmt::Text,
            2 => OutFileFmt::Binary,
            3 => OutFileFmt::Both,
            _ => return Err(t.invalid("OutFileFmt", format!("must be 1, 2, or 3, found {n}"))),
        };
        (DeckRevision::V702, fmt)
    } else {
        (DeckRevision::V700, OutFileFmt::Text)
    };
    if f.revision == DeckRevision::V700 || f.OutFileFmt.text() {
        let (name, msg) = if f.revision == DeckRevision::V700 {
            ("TMax", "must be between 0.0 and 9999.999 (inclusive)")
        } else {
            ("TMax", "must not exceed 9999.999 seconds with text tabular output files (OutFileFmt 1 or 3)")
        };
        if f.TMax > 9999.999 {
            return Err(InputError::invalid(&f.path, t.lines.get(name), name, format!("{msg}, found {}", f.TMax)));
        }
    }
    f.TabDelim = t.logical("TabDelim")?;
    f.OutFmt = t.string("OutFmt")?;
    t.check(!f.OutFmt.trim().is_empty(), "OutFmt", "must not be an empty string", "\"\"")?;
    f.TStart = t.real("TStart")?;
    t.check(f.TStart >= 0.0, "TStart", "must not be less than 0", f.TStart)?;
    t.check(f.TMax >= f.TStart, "TStart", &format!("must not be greater than TMax ({})", f.TMax), f.TStart)?;
    let df = t.int("DecFact")?;
    t.check(df >= 1, "DecFact", "must be greater than 0", df)?;
    f.DecFact = df as usize;
    f.SttsTime = t.real("SttsTime")?;
    t.positive(f.SttsTime, "SttsTime")?;
    f.NcIMUxn = t.real("NcIMUxn")?;
    f.NcIMUyn = t.real("NcIMUyn")?;
    f.NcIMUzn = t.real("NcIMUzn")?;
    f.ShftGagL = t.real("ShftGagL")?;
    let ntg = t.int("NTwGages")?;
    t.check((0..=9).contains(&ntg), "NTwGages", "must be between 0 and 9 (inclusive)", ntg)?;
    f.NTwGages = ntg as usize;
    f.TwrGagNd = t.int_row("TwrGagNd", f.NTwGages)?;
    for v in &f.TwrGagNd {
        t.check(
            *v >= 1 && *v <= f.TwrNodes as i64,
            "TwrGagNd",
            &format!("values must be between 1 and {} (TwrNodes, inclusive)", f.TwrNodes),
            v,
        )?;
    }
    let nbg = t.int("NBlGages")?;
    t.check((0..=9).contains(&nbg), "NBlGages", "must be between 0 and 9 (inclusive)", nbg)?;
    f.NBlGages = nbg as usize;
    f.BldGagNd = t.int_row("BldGagNd", f.NBlGages)?;
    t.com("output-parameters list")?;
    let list_start = t.cur.line_no();
    let list = t.cur.out_list("OutList")?;
    // FAST echoes each OutList line it reads (ReadCVar), the END line included.
    for l in &src.lines[list_start - 1..t.cur.line_no() - 1] {
        if let Some(first) = crate::input::grammar::items(l).first() {
            t.echo.push(format!("{:15}OutList        - Output list", ""));
            t.echo.push(format!("  \"{}\"", first.text));
        }
    }
    f.OutList = list.into_iter().map(|(name, line)| OutChannel { name, line }).collect();
    if let Some(first) = f.OutList.first() {
        t.lines.insert("OutList", first.line);
    }
    if f.OutList.len() > MAX_OUT_PTS {
        let ch = &f.OutList[MAX_OUT_PTS];
        return Err(InputError::invalid(
            &f.path,
            Some(ch.line),
            "OutList",
            format!("the maximum number of output channels allowed is {MAX_OUT_PTS}, found {}", f.OutList.len()),
        ));
    }
    f.revision = if f.revision == DeckRevision::V700 && f.OutList.iter().any(|c| is_v701_channel(&c.name)) {
        DeckRevision::V701
    } else {
        f.revision
    };
    if f.OutList.is_empty() && f.AnalMode == 1 {
        return Err(InputError::invalid(
            &f.path,
            Some(t.cur.last_line_no().max(1)),
            "OutList",
            "must list at least one output channel for a time-marching simulation (none specified)",
        ));
    }
    Ok(())
}
