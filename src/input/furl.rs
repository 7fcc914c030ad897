//! FAST v7 furling file, read as FAST's `GetFurl` reads it (when the primary file's Furling
//! is true). Angles are converted to radians as `Input()` converts them; lengths are in the
//! tower-top (nacelle) coordinate system of FAST. The one check against another file,
//! TFinNFoil against the AeroDyn airfoil count, is in [`crate::input::deck`].
#![allow(non_snake_case)]

use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::input::fst::D2R;
use crate::input::grammar::{LineMap, SourceFile, Tracked};

/// The FAST v7 furling file.
#[derive(Debug, Clone, PartialEq)]
pub struct FurlFile {
    pub path: PathBuf,
    /// 1-based lines of the variables.
    pub lines: LineMap,
    /// Echo record in FAST's layout.
    pub echo: Vec<String>,
    /// Title (line 3).
    pub title: String,
    /// Rotor-furl DOF (flag).
    pub RFrlDOF: bool,
    /// Tail-furl DOF (flag).
    pub TFrlDOF: bool,
    /// Initial or fixed rotor-furl angle (rad; file: degrees).
    pub RotFurl: f64,
    /// Initial or fixed tail-furl angle (rad; file: degrees).
    pub TailFurl: f64,
    /// Lateral distance from the yaw axis to the rotor shaft (m).
    pub Yaw2Shft: f64,
    /// Rotor shaft skew angle (rad; file: degrees).
    pub ShftSkew: f64,
    /// Downwind distance from the tower top to the CM of the structure that furls with the rotor (not including the rotor) (m).
    pub RFrlCMxn: f64,
    /// Lateral distance from the tower top to the rotor-furl CM (m).
    pub RFrlCMyn: f64,
    /// Vertical distance from the tower top to the rotor-furl CM (m).
    pub RFrlCMzn: f64,
    /// Downwind distance from the tower top to the tail boom CM (m).
    pub BoomCMxn: f64,
    /// Lateral distance from the tower top to the tail boom CM (m).
    pub BoomCMyn: f64,
    /// Vertical distance from the tower top to the tail boom CM (m).
    pub BoomCMzn: f64,
    /// Downwind distance from the tower top to the tail fin CM (m).
    pub TFinCMxn: f64,
    /// Lateral distance from the tower top to the tail fin CM (m).
    pub TFinCMyn: f64,
    /// Vertical distance from the tower top to the tail fin CM (m).
    pub TFinCMzn: f64,
    /// Downwind distance from the tower top to the tail fin centre of pressure (m).
    pub TFinCPxn: f64,
    /// Lateral distance from the tower top to the tail fin centre of pressure (m).
    pub TFinCPyn: f64,
    /// Vertical distance from the tower top to the tail fin centre of pressure (m).
    pub TFinCPzn: f64,
    /// Tail fin chordline skew angle (rad; file: degrees).
    pub TFinSkew: f64,
    /// Tail fin chordline tilt angle (rad; file: degrees).
    pub TFinTilt: f64,
    /// Tail fin planform bank angle (rad; file: degrees).
    pub TFinBank: f64,
    /// Downwind distance from the tower top to a point on the rotor-furl axis (m).
    pub RFrlPntxn: f64,
    /// Lateral distance from the tower top to a point on the rotor-furl axis (m).
    pub RFrlPntyn: f64,
    /// Vertical distance from the tower top to a point on the rotor-furl axis (m).
    pub RFrlPntzn: f64,
    /// Rotor-furl axis skew angle (rad; file: degrees).
    pub RFrlSkew: f64,
    /// Rotor-furl axis tilt angle (rad; file: degrees).
    pub RFrlTilt: f64,
    /// Downwind distance from the tower top to a point on the tail-furl axis (m).
    pub TFrlPntxn: f64,
    /// Lateral distance from the tower top to a point on the tail-furl axis (m).
    pub TFrlPntyn: f64,
    /// Vertical distance from the tower top to a point on the tail-furl axis (m).
    pub TFrlPntzn: f64,
    /// Tail-furl axis skew angle (rad; file: degrees).
    pub TFrlSkew: f64,
    /// Tail-furl axis tilt angle (rad; file: degrees).
    pub TFrlTilt: f64,
    /// Mass of the structure that furls with the rotor (not including the rotor) (kg).
    pub RFrlMass: f64,
    /// Tail boom mass (kg).
    pub BoomMass: f64,
    /// Tail fin mass (kg).
    pub TFinMass: f64,
    /// Inertia of the rotor-furl structure about the rotor-furl axis (not including the rotor) (kg·m²).
    pub RFrlIner: f64,
    /// Tail boom inertia about the tail-furl axis (kg·m²).
    pub TFrlIner: f64,
    /// Rotor-furl spring/damper model {0: none, 1: standard, 2: user routine UserRFrl} (switch).
    pub RFrlMod: i32,
    /// Rotor-furl spring constant (N·m/rad).
    pub RFrlSpr: f64,
    /// Rotor-furl damping constant (N·m/(rad/s)).
    pub RFrlDmp: f64,
    /// Rotor-furl rate-independent Coulomb-damping moment (N·m).
    pub RFrlCDmp: f64,
    /// Rotor-furl up-stop spring position (rad; file: degrees).
    pub RFrlUSSP: f64,
    /// Rotor-furl down-stop spring position (rad; file: degrees).
    pub RFrlDSSP: f64,
    /// Rotor-furl up-stop spring constant (N·m/rad).
    pub RFrlUSSpr: f64,
    /// Rotor-furl down-stop spring constant (N·m/rad).
    pub RFrlDSSpr: f64,
    /// Rotor-furl up-stop damper position (rad; file: degrees).
    pub RFrlUSDP: f64,
    /// Rotor-furl down-stop damper position (rad; file: degrees).
    pub RFrlDSDP: f64,
    /// Rotor-furl up-stop damping constant (N·m/(rad/s)).
    pub RFrlUSDmp: f64,
    /// Rotor-furl down-stop damping constant (N·m/(rad/s)).
    pub RFrlDSDmp: f64,
    /// Tail-furl spring/damper model {0: none, 1: standard, 2: user routine UserTFrl} (switch).
    pub TFrlMod: i32,
    /// Tail-furl spring constant (N·m/rad).
    pub TFrlSpr: f64,
    /// Tail-furl damping constant (N·m/(rad/s)).
    pub TFrlDmp: f64,
    /// Tail-furl rate-independent Coulomb-damping moment (N·m).
    pub TFrlCDmp: f64,
    /// Tail-furl up-stop spring position (rad; file: degrees).
    pub TFrlUSSP: f64,
    /// Tail-furl down-stop spring position (rad; file: degrees).
    pub TFrlDSSP: f64,
    /// Tail-furl up-stop spring constant (N·m/rad).
    pub TFrlUSSpr: f64,
    /// Tail-furl down-stop spring constant (N·m/rad).
    pub TFrlDSSpr: f64,
    /// Tail-furl up-stop damper position (rad; file: degrees).
    pub TFrlUSDP: f64,
    /// Tail-furl down-stop damper position (rad; file: degrees).
    pub TFrlDSDP: f64,
    /// Tail-furl up-stop damping constant (N·m/(rad/s)).
    pub TFrlUSDmp: f64,
    /// Tail-furl down-stop damping constant (N·m/(rad/s)).
    pub TFrlDSDmp: f64,
    /// Tail fin aerodynamics model {0: none, 1: standard, 2: user routine UserTFin} (switch).
    pub TFinMod: i32,
    /// Tail fin airfoil number, 1..NumFoil of the AeroDyn file (checked with the deck) (-).
    pub TFinNFoil: i32,
    /// Tail fin planform area (m²).
    pub TFinArea: f64,
    /// Subtract the average rotor axial induction from the inflow at the tail fin (flag).
    pub SubAxInd: bool,
}

impl FurlFile {
    /// Reads and checks a furling file (`GetFurl`).
    pub fn read(path: &Path) -> Result<Self, InputError> {
        Self::parse(&SourceFile::read(path)?)
    }

    /// Reads a furling file in memory.
    pub fn parse(src: &SourceFile) -> Result<Self, InputError> {
        if src.lines.is_empty() {
            return Err(InputError::invalid(
                &src.path,
                None,
                "RFrlDOF",
                "expected, found an empty file",
            ));
        }
        let mut t = Tracked::new(src);
        t.cur.skip(2, "furling-file header")?;
        let title = t.cur.line("furling-file header")?.1.trim().to_string();
        t.com("degree of freedom switches (cont)")?;
        let RFrlDOF = t.logical("RFrlDOF")?;
        let TFrlDOF = t.logical("TFrlDOF")?;
        t.com("initial conditions (cont)")?;
        let rotfurl = t.real("RotFurl")?;
        t.angle180(rotfurl, "RotFurl")?;
        let tailfurl = t.real("TailFurl")?;
        t.angle180(tailfurl, "TailFurl")?;
        t.com("turbine configuration (cont)")?;
        let Yaw2Shft = t.real("Yaw2Shft")?;
        let shftskew = t.real("ShftSkew")?;
        t.check((-15.0..=15.0).contains(&shftskew), "ShftSkew", "must be between -15 and 15 (inclusive): it skews the shaft a few degrees from the zero-yaw position and must not replace the yaw angle", shftskew)?;
        let RFrlCMxn = t.real("RFrlCMxn")?;
        let RFrlCMyn = t.real("RFrlCMyn")?;
        let RFrlCMzn = t.real("RFrlCMzn")?;
        let BoomCMxn = t.real("BoomCMxn")?;
        if BoomCMxn < 0.0 {
            log::warn!(
                "{}: BoomCMxn < 0 puts it upwind of the tower; check for possible errors in the file",
                src.path.display()
            );
        }
        let BoomCMyn = t.real("BoomCMyn")?;
        let BoomCMzn = t.real("BoomCMzn")?;
        let TFinCMxn = t.real("TFinCMxn")?;
        if TFinCMxn < 0.0 {
            log::warn!(
                "{}: TFinCMxn < 0 puts it upwind of the tower; check for possible errors in the file",
                src.path.display()
            );
        }
        let TFinCMyn = t.real("TFinCMyn")?;
        let TFinCMzn = t.real("TFinCMzn")?;
        let TFinCPxn = t.real("TFinCPxn")?;
        if TFinCPxn < 0.0 {
            log::warn!(
                "{}: TFinCPxn < 0 puts it upwind of the tower; check for possible errors in the file",
                src.path.display()
            );
        }
        let TFinCPyn = t.real("TFinCPyn")?;
        let TFinCPzn = t.real("TFinCPzn")?;
        let tfinskew = t.real("TFinSkew")?;
        t.angle180(tfinskew, "TFinSkew")?;
        let tfintilt = t.real("TFinTilt")?;
        t.check((-90.0..=90.0).contains(&tfintilt),
            "TFinTilt",
            "must be between -90 and 90 (inclusive)",
            tfintilt,
        )?;
        let tfinbank = t.real("TFinBank")?;
        t.angle180(tfinbank, "TFinBank")?;
        let RFrlPntxn = t.real("RFrlPntxn")?;
        let RFrlPntyn = t.real("RFrlPntyn")?;
        let RFrlPntzn = t.real("RFrlPntzn")?;
        let rfrlskew = t.real("RFrlSkew")?;
        t.angle180(rfrlskew, "RFrlSkew")?;
        let rfrltilt = t.real("RFrlTilt")?;
        t.check((-90.0..=90.0).contains(&rfrltilt),
            "RFrlTilt",
            "must be between -90 and 90 (inclusive)",
            rfrltilt,
        )?;
        let TFrlPntxn = t.real("TFrlPntxn")?;
        let TFrlPntyn = t.real("TFrlPntyn")?;
        let TFrlPntzn = t.real("TFrlPntzn")?;
        let tfrlskew = t.real("TFrlSkew")?;
        t.angle180(tfrlskew, "TFrlSkew")?;
        let tfrltilt = t.real("TFrlTilt")?;
        t.check((-90.0..=90.0).contains(&tfrltilt),
            "TFrlTilt",
            "must be between -90 and 90 (inclusive)",
            tfrltilt,
        )?;
        t.com("mass and inertia (cont)")?;
        let RFrlMass = t.real("RFrlMass")?;
        t.check(RFrlMass >= 0.0, "RFrlMass", "must not be negative", RFrlMass)?;
        let BoomMass = t.real("BoomMass")?;
        t.check(BoomMass >= 0.0, "BoomMass", "must not be negative", BoomMass)?;
        let TFinMass = t.real("TFinMass")?;
        t.check(TFinMass >= 0.0, "TFinMass", "must not be negative", TFinMass)?;
        let RFrlIner = t.real("RFrlIner")?;
        t.check(RFrlIner >= 0.0, "RFrlIner", "must not be negative", RFrlIner)?;
        let TFrlIner = t.real("TFrlIner")?;
        t.check(TFrlIner >= 0.0, "TFrlIner", "must not be negative", TFrlIner)?;
        t.com("rotor-furl")?;
        let r = furl_spring_damper(&mut t, "RFrl")?;
        t.com("tail-furl")?;
        let tf = furl_spring_damper(&mut t, "TFrl")?;
        t.com("tail fin aerodynamics")?;
        let TFinMod = t.int32("TFinMod")?;
        t.check((0..=2).contains(&TFinMod), "TFinMod", "must be 0, 1, or 2", TFinMod)?;
        let TFinNFoil = t.int32("TFinNFoil")?;
        let TFinArea = t.real("TFinArea")?;
        t.check(TFinArea >= 0.0, "TFinArea", "must not be negative", TFinArea)?;
        let SubAxInd = t.logical("SubAxInd")?;
        Ok(FurlFile {
            path: src.path.clone(),
            lines: t.lines,
            echo: t.echo,
            title,
            RFrlDOF,
            TFrlDOF,
            RotFurl: rotfurl * D2R,
            TailFurl: tailfurl * D2R,
            Yaw2Shft,
            ShftSkew: shftskew * D2R,
            RFrlCMxn,
            RFrlCMyn,
            RFrlCMzn,
            BoomCMxn,
            BoomCMyn,
            BoomCMzn,
            TFinCMxn,
            TFinCMyn,
            TFinCMzn,
            TFinCPxn,
            TFinCPyn,
            TFinCPzn,
            TFinSkew: tfinskew * D2R,
            TFinTilt: tfintilt * D2R,
            TFinBank: tfinbank * D2R,
            RFrlPntxn,
            RFrlPntyn,
            RFrlPntzn,
            RFrlSkew: rfrlskew * D2R,
            RFrlTilt: rfrltilt * D2R,
            TFrlPntxn,
            TFrlPntyn,
            TFrlPntzn,
            TFrlSkew: tfrlskew * D2R,
            TFrlTilt: tfrltilt * D2R,
            RFrlMass,
            BoomMass,
            TFinMass,
            RFrlIner,
            TFrlIner,
            RFrlMod: r.Mod,
            RFrlSpr: r.Spr,
            RFrlDmp: r.Dmp,
            RFrlCDmp: r.CDmp,
            RFrlUSSP: r.USSP * D2R,
            RFrlDSSP: r.DSSP * D2R,
            RFrlUSSpr: r.USSpr,
            RFrlDSSpr: r.DSSpr,
            RFrlUSDP: r.USDP * D2R,
            RFrlDSDP: r.DSDP * D2R,
            RFrlUSDmp: r.USDmp,
            RFrlDSDmp: r.DSDmp,
            TFrlMod: tf.Mod,
            TFrlSpr: tf.Spr,
            TFrlDmp: tf.Dmp,
            TFrlCDmp: tf.CDmp,
            TFrlUSSP: tf.USSP * D2R,
            TFrlDSSP: tf.DSSP * D2R,
            TFrlUSSpr: tf.USSpr,
            TFrlDSSpr: tf.DSSpr,
            TFrlUSDP: tf.USDP * D2R,
            TFrlDSDP: tf.DSDP * D2R,
            TFrlUSDmp: tf.USDmp,
            TFrlDSDmp: tf.DSDmp,
            TFinMod,
            TFinNFoil,
            TFinArea,
            SubAxInd,
        })
    }

    /// An error about `name` of this file, at the line it was read from.
    pub fn error(&self, name: &str, message: impl Into<String>) -> InputError {
        InputError::invalid(&self.path, self.lines.find(name), name, message)
    }
}

/// One furl spring/damper section of `GetFurl` ("Rotor-Furl" with `p` = `RFrl`, "Tail-Furl"
/// with `TFrl`: the same twelve lines); stop positions in degrees as read.
#[allow(non_snake_case)]
struct SpringDamper {
    Mod: i32,
    Spr: f64,
    Dmp: f64,
    CDmp: f64,
    USSP: f64,
    DSSP: f64,
    USSpr: f64,
    DSSpr: f64,
    USDP: f64,
    DSDP: f64,
    USDmp: f64,
    DSDmp: f64,
}

/// FAST `GetFurl`: the spring/damper lines `{p}Mod` .. `{p}DSDmp`, checked in FAST's order.
fn furl_spring_damper(t: &mut Tracked<'_>, p: &str) -> Result<SpringDamper, InputError> {
    let name = |v: &str| format!("{p}{v}");
    let md = t.int32(&name("Mod"))?;
    t.check((0..=2).contains(&md), &name("Mod"), "must be 0, 1, or 2", md)?;
    let nonneg = |t: &mut Tracked<'_>, v: &str| -> Result<f64, InputError> {
        let x = t.real(&name(v))?;
        t.check(x >= 0.0, &name(v), "must not be negative", x)?;
        Ok(x)
    };
    let Spr = nonneg(t, "Spr")?;
    let Dmp = nonneg(t, "Dmp")?;
    let CDmp = nonneg(t, "CDmp")?;
    let stop = |t: &mut Tracked<'_>, up: &str, down: &str| -> Result<(f64, f64), InputError> {
        let u = t.real(&name(up))?;
        t.angle180(u, &name(up))?;
        let d = t.real(&name(down))?;
        let msg = format!("must be greater than -180 and less than or equal to {}", name(up));
        t.check(d > -180.0 && d <= u, &name(down), &msg, d)?;
        Ok((u, d))
    };
    let (USSP, DSSP) = stop(t, "USSP", "DSSP")?;
    let USSpr = nonneg(t, "USSpr")?;
    let DSSpr = nonneg(t, "DSSpr")?;
    let (USDP, DSDP) = stop(t, "USDP", "DSDP")?;
    let USDmp = nonneg(t, "USDmp")?;
    let DSDmp = nonneg(t, "DSDmp")?;
    Ok(SpringDamper { Mod: md, Spr, Dmp, CDmp, USSP, DSSP, USSpr, DSSpr, USDP, DSDP, USDmp, DSDmp })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_swrt_furl() {
        let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest/SWRT_Furl.dat");
        let f = FurlFile::read(&p).unwrap();
        assert!(f.TFrlDOF && !f.RFrlDOF);
        assert_eq!(f.Yaw2Shft, 0.106);
        assert!((f.TFrlSkew + 45.2802 * D2R).abs() < 1e-12);
        assert!((f.TFinTilt + 8.0 * D2R).abs() < 1e-12);
        assert_eq!(f.TFrlDSDmp, 137.0);
        assert_eq!(f.TFinNFoil, 1);
        assert!(f.SubAxInd);
        assert_eq!(f.lines.get("TFinArea"), Some(73));
    }
}
