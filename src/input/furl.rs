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

fn check(t: &Tracked<'_>, ok: bool, name: &str, msg: &str, v: impl std::fmt::Display) -> Result<(), InputError> {
    if ok {
        Ok(())
    } else {
        Err(t.invalid(name, format!("{msg}, found {v}")))
    }
}

fn angle180(t: &Tracked<'_>, v: f64, name: &str) -> Result<(), InputError> {
    check(
        t,
        v > -180.0 && v <= 180.0,
        name,
        "must be greater than -180 and less than or equal to 180",
        v,
    )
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
        angle180(&t, rotfurl, "RotFurl")?;
        let tailfurl = t.real("TailFurl")?;
        angle180(&t, tailfurl, "TailFurl")?;
        t.com("turbine configuration (cont)")?;
        let Yaw2Shft = t.real("Yaw2Shft")?;
        let shftskew = t.real("ShftSkew")?;
        check(&t, (-15.0..=15.0).contains(&shftskew), "ShftSkew", "must be between -15 and 15 (inclusive): it skews the shaft a few degrees from the zero-yaw position and must not replace the yaw angle", shftskew)?;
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
        angle180(&t, tfinskew, "TFinSkew")?;
        let tfintilt = t.real("TFinTilt")?;
        check(
            &t,
            (-90.0..=90.0).contains(&tfintilt),
            "TFinTilt",
            "must be between -90 and 90 (inclusive)",
            tfintilt,
        )?;
        let tfinbank = t.real("TFinBank")?;
        angle180(&t, tfinbank, "TFinBank")?;
        let RFrlPntxn = t.real("RFrlPntxn")?;
        let RFrlPntyn = t.real("RFrlPntyn")?;
        let RFrlPntzn = t.real("RFrlPntzn")?;
        let rfrlskew = t.real("RFrlSkew")?;
        angle180(&t, rfrlskew, "RFrlSkew")?;
        let rfrltilt = t.real("RFrlTilt")?;
        check(
            &t,
            (-90.0..=90.0).contains(&rfrltilt),
            "RFrlTilt",
            "must be between -90 and 90 (inclusive)",
            rfrltilt,
        )?;
        let TFrlPntxn = t.real("TFrlPntxn")?;
        let TFrlPntyn = t.real("TFrlPntyn")?;
        let TFrlPntzn = t.real("TFrlPntzn")?;
        let tfrlskew = t.real("TFrlSkew")?;
        angle180(&t, tfrlskew, "TFrlSkew")?;
        let tfrltilt = t.real("TFrlTilt")?;
        check(
            &t,
            (-90.0..=90.0).contains(&tfrltilt),
            "TFrlTilt",
            "must be between -90 and 90 (inclusive)",
            tfrltilt,
        )?;
        t.com("mass and inertia (cont)")?;
        let RFrlMass = t.real("RFrlMass")?;
        check(&t, RFrlMass >= 0.0, "RFrlMass", "must not be negative", RFrlMass)?;
        let BoomMass = t.real("BoomMass")?;
        check(&t, BoomMass >= 0.0, "BoomMass", "must not be negative", BoomMass)?;
        let TFinMass = t.real("TFinMass")?;
        check(&t, TFinMass >= 0.0, "TFinMass", "must not be negative", TFinMass)?;
        let RFrlIner = t.real("RFrlIner")?;
        check(&t, RFrlIner >= 0.0, "RFrlIner", "must not be negative", RFrlIner)?;
        let TFrlIner = t.real("TFrlIner")?;
        check(&t, TFrlIner >= 0.0, "TFrlIner", "must not be negative", TFrlIner)?;
        t.com("rotor-furl")?;
        let RFrlMod = t.int32("RFrlMod")?;
        check(&t, (0..=2).contains(&RFrlMod), "RFrlMod", "must be 0, 1, or 2", RFrlMod)?;
        let RFrlSpr = t.real("RFrlSpr")?;
        check(&t, RFrlSpr >= 0.0, "RFrlSpr", "must not be negative", RFrlSpr)?;
        let RFrlDmp = t.real("RFrlDmp")?;
        check(&t, RFrlDmp >= 0.0, "RFrlDmp", "must not be negative", RFrlDmp)?;
        let RFrlCDmp = t.real("RFrlCDmp")?;
        check(&t, RFrlCDmp >= 0.0, "RFrlCDmp", "must not be negative", RFrlCDmp)?;
        let rfrlussp = t.real("RFrlUSSP")?;
        angle180(&t, rfrlussp, "RFrlUSSP")?;
        let rfrldssp = t.real("RFrlDSSP")?;
        check(
            &t,
            rfrldssp > -180.0 && rfrldssp <= rfrlussp,
            "RFrlDSSP",
            "must be greater than -180 and less than or equal to RFrlUSSP",
            rfrldssp,
        )?;
        let RFrlUSSpr = t.real("RFrlUSSpr")?;
        check(&t, RFrlUSSpr >= 0.0, "RFrlUSSpr", "must not be negative", RFrlUSSpr)?;
        let RFrlDSSpr = t.real("RFrlDSSpr")?;
        check(&t, RFrlDSSpr >= 0.0, "RFrlDSSpr", "must not be negative", RFrlDSSpr)?;
        let rfrlusdp = t.real("RFrlUSDP")?;
        angle180(&t, rfrlusdp, "RFrlUSDP")?;
        let rfrldsdp = t.real("RFrlDSDP")?;
        check(
            &t,
            rfrldsdp > -180.0 && rfrldsdp <= rfrlusdp,
            "RFrlDSDP",
            "must be greater than -180 and less than or equal to RFrlUSDP",
            rfrldsdp,
        )?;
        let RFrlUSDmp = t.real("RFrlUSDmp")?;
        check(&t, RFrlUSDmp >= 0.0, "RFrlUSDmp", "must not be negative", RFrlUSDmp)?;
        let RFrlDSDmp = t.real("RFrlDSDmp")?;
        check(&t, RFrlDSDmp >= 0.0, "RFrlDSDmp", "must not be negative", RFrlDSDmp)?;
        t.com("tail-furl")?;
        let TFrlMod = t.int32("TFrlMod")?;
        check(&t, (0..=2).contains(&TFrlMod), "TFrlMod", "must be 0, 1, or 2", TFrlMod)?;
        let TFrlSpr = t.real("TFrlSpr")?;
        check(&t, TFrlSpr >= 0.0, "TFrlSpr", "must not be negative", TFrlSpr)?;
        let TFrlDmp = t.real("TFrlDmp")?;
        check(&t, TFrlDmp >= 0.0, "TFrlDmp", "must not be negative", TFrlDmp)?;
        let TFrlCDmp = t.real("TFrlCDmp")?;
        check(&t, TFrlCDmp >= 0.0, "TFrlCDmp", "must not be negative", TFrlCDmp)?;
        let tfrlussp = t.real("TFrlUSSP")?;
        angle180(&t, tfrlussp, "TFrlUSSP")?;
        let tfrldssp = t.real("TFrlDSSP")?;
        check(
            &t,
            tfrldssp > -180.0 && tfrldssp <= tfrlussp,
            "TFrlDSSP",
            "must be greater than -180 and less than or equal to TFrlUSSP",
            tfrldssp,
        )?;
        let TFrlUSSpr = t.real("TFrlUSSpr")?;
        check(&t, TFrlUSSpr >= 0.0, "TFrlUSSpr", "must not be negative", TFrlUSSpr)?;
        let TFrlDSSpr = t.real("TFrlDSSpr")?;
        check(&t, TFrlDSSpr >= 0.0, "TFrlDSSpr", "must not be negative", TFrlDSSpr)?;
        let tfrlusdp = t.real("TFrlUSDP")?;
        angle180(&t, tfrlusdp, "TFrlUSDP")?;
        let tfrldsdp = t.real("TFrlDSDP")?;
        check(
            &t,
            tfrldsdp > -180.0 && tfrldsdp <= tfrlusdp,
            "TFrlDSDP",
            "must be greater than -180 and less than or equal to TFrlUSDP",
            tfrldsdp,
        )?;
        let TFrlUSDmp = t.real("TFrlUSDmp")?;
        check(&t, TFrlUSDmp >= 0.0, "TFrlUSDmp", "must not be negative", TFrlUSDmp)?;
        let TFrlDSDmp = t.real("TFrlDSDmp")?;
        check(&t, TFrlDSDmp >= 0.0, "TFrlDSDmp", "must not be negative", TFrlDSDmp)?;
        t.com("tail fin aerodynamics")?;
        let TFinMod = t.int32("TFinMod")?;
        check(&t, (0..=2).contains(&TFinMod), "TFinMod", "must be 0, 1, or 2", TFinMod)?;
        let TFinNFoil = t.int32("TFinNFoil")?;
        let TFinArea = t.real("TFinArea")?;
        check(&t, TFinArea >= 0.0, "TFinArea", "must not be negative", TFinArea)?;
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
            RFrlMod,
            RFrlSpr,
            RFrlDmp,
            RFrlCDmp,
            RFrlUSSP: rfrlussp * D2R,
            RFrlDSSP: rfrldssp * D2R,
            RFrlUSSpr,
            RFrlDSSpr,
            RFrlUSDP: rfrlusdp * D2R,
            RFrlDSDP: rfrldsdp * D2R,
            RFrlUSDmp,
            RFrlDSDmp,
            TFrlMod,
            TFrlSpr,
            TFrlDmp,
            TFrlCDmp,
            TFrlUSSP: tfrlussp * D2R,
            TFrlDSSP: tfrldssp * D2R,
            TFrlUSSpr,
            TFrlDSSpr,
            TFrlUSDP: tfrlusdp * D2R,
            TFrlDSDP: tfrldsdp * D2R,
            TFrlUSDmp,
            TFrlDSDmp,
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
