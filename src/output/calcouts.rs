//! FAST v7's CalcOuts: every output channel from the state of the last RtHS evaluation.
//!
//! Values go into [`AllOuts`], one slot per FAST output parameter (the primary names of FAST's
//! ChckOutLst, [`CHANNELS`]); aliases (OoPDefl1, RootMOoP1, ...) resolve to their primary
//! channel, a leading `-` or `M` negates, as FAST reads OutList.
//! Units follow FAST: loads in kN and kN m, angles in degrees, speeds in rpm.

#![allow(non_snake_case)]

use std::collections::HashMap;

use crate::structure::coords::V3;
use crate::structure::params::*;
use crate::structure::rths::RtHS;

const R2D: f64 = 180.0 / std::f64::consts::PI;
const RPS2RPM: f64 = 60.0 / std::f64::consts::TAU;

/// Every FAST v7 output parameter: primary name, the (upper-case) names that select it in
/// OutList, and its units as FAST writes them.
pub static CHANNELS: &[(&str, &[&str], &str)] = &[
    ("TipDxc1", &["TIPDXC1", "OOPDEFL1"], "(m)"),
    ("TipDyc1", &["TIPDYC1", "IPDEFL1"], "(m)"),
    ("TipDzc1", &["TIPDZC1", "TIPDZB1"], "(m)"),
    ("TipDxb1", &["TIPDXB1"], "(m)"),
    ("TipDyb1", &["TIPDYB1"], "(m)"),
    ("TipALxb1", &["TIPALXB1"], "(m/sec^2)"),
    ("TipALyb1", &["TIPALYB1"], "(m/sec^2)"),
    ("TipALzb1", &["TIPALZB1"], "(m/sec^2)"),
    ("TipRDxb1", &["TIPRDXB1", "ROLLDEFL1"], "(deg)"),
    ("TipRDyb1", &["TIPRDYB1", "PTCHDEFL1"], "(deg)"),
    ("TipRDzc1", &["TIPRDZC1", "TIPRDZB1", "TWSTDEFL1"], "(deg)"),
    ("TipClrnc1", &["TIPCLRNC1", "TWRCLRNC1", "TIP2TWR1"], "(m)"),
    ("Spn1ALxb1", &["SPN1ALXB1"], "(m/sec^2)"),
    ("Spn1ALyb1", &["SPN1ALYB1"], "(m/sec^2)"),
    ("Spn1ALzb1", &["SPN1ALZB1"], "(m/sec^2)"),
    ("Spn2ALxb1", &["SPN2ALXB1"], "(m/sec^2)"),
    ("Spn2ALyb1", &["SPN2ALYB1"], "(m/sec^2)"),
    ("Spn2ALzb1", &["SPN2ALZB1"], "(m/sec^2)"),
    ("Spn3ALxb1", &["SPN3ALXB1"], "(m/sec^2)"),
    ("Spn3ALyb1", &["SPN3ALYB1"], "(m/sec^2)"),
    ("Spn3ALzb1", &["SPN3ALZB1"], "(m/sec^2)"),
    ("Spn4ALxb1", &["SPN4ALXB1"], "(m/sec^2)"),
    ("Spn4ALyb1", &["SPN4ALYB1"], "(m/sec^2)"),
    ("Spn4ALzb1", &["SPN4ALZB1"], "(m/sec^2)"),
    ("Spn5ALxb1", &["SPN5ALXB1"], "(m/sec^2)"),
    ("Spn5ALyb1", &["SPN5ALYB1"], "(m/sec^2)"),
    ("Spn5ALzb1", &["SPN5ALZB1"], "(m/sec^2)"),
    ("Spn6ALxb1", &["SPN6ALXB1"], "(m/sec^2)"),
    ("Spn6ALyb1", &["SPN6ALYB1"], "(m/sec^2)"),
    ("Spn6ALzb1", &["SPN6ALZB1"], "(m/sec^2)"),
    ("Spn7ALxb1", &["SPN7ALXB1"], "(m/sec^2)"),
    ("Spn7ALyb1", &["SPN7ALYB1"], "(m/sec^2)"),
    ("Spn7ALzb1", &["SPN7ALZB1"], "(m/sec^2)"),
    ("Spn8ALxb1", &["SPN8ALXB1"], "(m/sec^2)"),
    ("Spn8ALyb1", &["SPN8ALYB1"], "(m/sec^2)"),
    ("Spn8ALzb1", &["SPN8ALZB1"], "(m/sec^2)"),
    ("Spn9ALxb1", &["SPN9ALXB1"], "(m/sec^2)"),
    ("Spn9ALyb1", &["SPN9ALYB1"], "(m/sec^2)"),
    ("Spn9ALzb1", &["SPN9ALZB1"], "(m/sec^2)"),
    ("TipDxc2", &["TIPDXC2", "OOPDEFL2"], "(m)"),
    ("TipDyc2", &["TIPDYC2", "IPDEFL2"], "(m)"),
    ("TipDzc2", &["TIPDZC2", "TIPDZB2"], "(m)"),
    ("TipDxb2", &["TIPDXB2"], "(m)"),
    ("TipDyb2", &["TIPDYB2"], "(m)"),
    ("TipALxb2", &["TIPALXB2"], "(m/sec^2)"),
    ("TipALyb2", &["TIPALYB2"], "(m/sec^2)"),
    ("TipALzb2", &["TIPALZB2"], "(m/sec^2)"),
    ("TipRDxb2", &["TIPRDXB2", "ROLLDEFL2"], "(deg)"),
    ("TipRDyb2", &["TIPRDYB2", "PTCHDEFL2"], "(deg)"),
    ("TipRDzc2", &["TIPRDZC2", "TIPRDZB2", "TWSTDEFL2"], "(deg)"),
    ("TipClrnc2", &["TIPCLRNC2", "TWRCLRNC2", "TIP2TWR2"], "(m)"),
    ("Spn1ALxb2", &["SPN1ALXB2"], "(m/sec^2)"),
    ("Spn1ALyb2", &["SPN1ALYB2"], "(m/sec^2)"),
    ("Spn1ALzb2", &["SPN1ALZB2"], "(m/sec^2)"),
    ("Spn2ALxb2", &["SPN2ALXB2"], "(m/sec^2)"),
    ("Spn2ALyb2", &["SPN2ALYB2"], "(m/sec^2)"),
    ("Spn2ALzb2", &["SPN2ALZB2"], "(m/sec^2)"),
    ("Spn3ALxb2", &["SPN3ALXB2"], "(m/sec^2)"),
    ("Spn3ALyb2", &["SPN3ALYB2"], "(m/sec^2)"),
    ("Spn3ALzb2", &["SPN3ALZB2"], "(m/sec^2)"),
    ("Spn4ALxb2", &["SPN4ALXB2"], "(m/sec^2)"),
    ("Spn4ALyb2", &["SPN4ALYB2"], "(m/sec^2)"),
    ("Spn4ALzb2", &["SPN4ALZB2"], "(m/sec^2)"),
    ("Spn5ALxb2", &["SPN5ALXB2"], "(m/sec^2)"),
    ("Spn5ALyb2", &["SPN5ALYB2"], "(m/sec^2)"),
    ("Spn5ALzb2", &["SPN5ALZB2"], "(m/sec^2)"),
    ("Spn6ALxb2", &["SPN6ALXB2"], "(m/sec^2)"),
    ("Spn6ALyb2", &["SPN6ALYB2"], "(m/sec^2)"),
    ("Spn6ALzb2", &["SPN6ALZB2"], "(m/sec^2)"),
    ("Spn7ALxb2", &["SPN7ALXB2"], "(m/sec^2)"),
    ("Spn7ALyb2", &["SPN7ALYB2"], "(m/sec^2)"),
    ("Spn7ALzb2", &["SPN7ALZB2"], "(m/sec^2)"),
    ("Spn8ALxb2", &["SPN8ALXB2"], "(m/sec^2)"),
    ("Spn8ALyb2", &["SPN8ALYB2"], "(m/sec^2)"),
    ("Spn8ALzb2", &["SPN8ALZB2"], "(m/sec^2)"),
    ("Spn9ALxb2", &["SPN9ALXB2"], "(m/sec^2)"),
    ("Spn9ALyb2", &["SPN9ALYB2"], "(m/sec^2)"),
    ("Spn9ALzb2", &["SPN9ALZB2"], "(m/sec^2)"),
    ("TipDxc3", &["TIPDXC3", "OOPDEFL3"], "(m)"),
    ("TipDyc3", &["TIPDYC3", "IPDEFL3"], "(m)"),
    ("TipDzc3", &["TIPDZC3", "TIPDZB3"], "(m)"),
    ("TipDxb3", &["TIPDXB3"], "(m)"),
    ("TipDyb3", &["TIPDYB3"], "(m)"),
    ("TipALxb3", &["TIPALXB3"], "(m/sec^2)"),
    ("TipALyb3", &["TIPALYB3"], "(m/sec^2)"),
    ("TipALzb3", &["TIPALZB3"], "(m/sec^2)"),
    ("TipRDxb3", &["TIPRDXB3", "ROLLDEFL3"], "(deg)"),
    ("TipRDyb3", &["TIPRDYB3", "PTCHDEFL3"], "(deg)"),
    ("TipRDzc3", &["TIPRDZC3", "TIPRDZB3", "TWSTDEFL3"], "(deg)"),
    ("TipClrnc3", &["TIPCLRNC3", "TWRCLRNC3", "TIP2TWR3"], "(m)"),
    ("Spn1ALxb3", &["SPN1ALXB3"], "(m/sec^2)"),
    ("Spn1ALyb3", &["SPN1ALYB3"], "(m/sec^2)"),
    ("Spn1ALzb3", &["SPN1ALZB3"], "(m/sec^2)"),
    ("Spn2ALxb3", &["SPN2ALXB3"], "(m/sec^2)"),
    ("Spn2ALyb3", &["SPN2ALYB3"], "(m/sec^2)"),
    ("Spn2ALzb3", &["SPN2ALZB3"], "(m/sec^2)"),
    ("Spn3ALxb3", &["SPN3ALXB3"], "(m/sec^2)"),
    ("Spn3ALyb3", &["SPN3ALYB3"], "(m/sec^2)"),
    ("Spn3ALzb3", &["SPN3ALZB3"], "(m/sec^2)"),
    ("Spn4ALxb3", &["SPN4ALXB3"], "(m/sec^2)"),
    ("Spn4ALyb3", &["SPN4ALYB3"], "(m/sec^2)"),
    ("Spn4ALzb3", &["SPN4ALZB3"], "(m/sec^2)"),
    ("Spn5ALxb3", &["SPN5ALXB3"], "(m/sec^2)"),
    ("Spn5ALyb3", &["SPN5ALYB3"], "(m/sec^2)"),
    ("Spn5ALzb3", &["SPN5ALZB3"], "(m/sec^2)"),
    ("Spn6ALxb3", &["SPN6ALXB3"], "(m/sec^2)"),
    ("Spn6ALyb3", &["SPN6ALYB3"], "(m/sec^2)"),
    ("Spn6ALzb3", &["SPN6ALZB3"], "(m/sec^2)"),
    ("Spn7ALxb3", &["SPN7ALXB3"], "(m/sec^2)"),
    ("Spn7ALyb3", &["SPN7ALYB3"], "(m/sec^2)"),
    ("Spn7ALzb3", &["SPN7ALZB3"], "(m/sec^2)"),
    ("Spn8ALxb3", &["SPN8ALXB3"], "(m/sec^2)"),
    ("Spn8ALyb3", &["SPN8ALYB3"], "(m/sec^2)"),
    ("Spn8ALzb3", &["SPN8ALZB3"], "(m/sec^2)"),
    ("Spn9ALxb3", &["SPN9ALXB3"], "(m/sec^2)"),
    ("Spn9ALyb3", &["SPN9ALYB3"], "(m/sec^2)"),
    ("Spn9ALzb3", &["SPN9ALZB3"], "(m/sec^2)"),
    ("PtchPMzc1", &["PTCHPMZC1", "PTCHPMZB1", "BLDPITCH1", "BLPITCH1"], "(deg)"),
    ("PtchPMzc2", &["PTCHPMZC2", "PTCHPMZB2", "BLDPITCH2", "BLPITCH2"], "(deg)"),
    ("PtchPMzc3", &["PTCHPMZC3", "PTCHPMZB3", "BLDPITCH3", "BLPITCH3"], "(deg)"),
    ("TeetPya", &["TEETPYA", "ROTTEETP", "TEETDEFL"], "(deg)"),
    ("TeetVya", &["TEETVYA", "ROTTEETV"], "(deg/sec)"),
    ("TeetAya", &["TEETAYA", "ROTTEETA"], "(deg/sec2)"),
    ("LSSTipPxa", &["LSSTIPPXA", "LSSTIPPXS", "LSSTIPP", "AZIMUTH"], "(deg)"),
    ("LSSTipVxa", &["LSSTIPVXA", "LSSTIPVXS", "LSSTIPV", "ROTSPEED"], "(rpm)"),
    ("LSSTipAxa", &["LSSTIPAXA", "LSSTIPAXS", "LSSTIPA", "ROTACCEL"], "(deg/sec2)"),
    ("LSSGagPxa", &["LSSGAGPXA", "LSSGAGPXS", "LSSGAGP"], "(deg)"),
    ("LSSGagVxa", &["LSSGAGVXA", "LSSGAGVXS", "LSSGAGV"], "(rpm)"),
    ("LSSGagAxa", &["LSSGAGAXA", "LSSGAGAXS", "LSSGAGA"], "(deg/sec2)"),
    ("HSShftV", &["HSSHFTV", "GENSPEED"], "(rpm)"),
    ("HSShftA", &["HSSHFTA", "GENACCEL"], "(deg/sec2)"),
    ("TipSpdRat", &["TIPSPDRAT", "TSR"], "(-)"),
    ("NcIMUTVxs", &["NCIMUTVXS"], "(m/sec)"),
    ("NcIMUTVys", &["NCIMUTVYS"], "(m/sec)"),
    ("NcIMUTVzs", &["NCIMUTVZS"], "(m/sec)"),
    ("NcIMUTAxs", &["NCIMUTAXS"], "(m/sec^2)"),
    ("NcIMUTAys", &["NCIMUTAYS"], "(m/sec^2)"),
    ("NcIMUTAzs", &["NCIMUTAZS"], "(m/sec^2)"),
    ("NcIMURVxs", &["NCIMURVXS"], "(deg/sec)"),
    ("NcIMURVys", &["NCIMURVYS"], "(deg/sec)"),
    ("NcIMURVzs", &["NCIMURVZS"], "(deg/sec)"),
    ("NcIMURAxs", &["NCIMURAXS"], "(deg/sec2)"),
    ("NcIMURAys", &["NCIMURAYS"], "(deg/sec2)"),
    ("NcIMURAzs", &["NCIMURAZS"], "(deg/sec2)"),
    ("RotFurlP", &["ROTFURLP", "ROTFURL"], "(deg)"),
    ("RotFurlV", &["ROTFURLV"], "(deg/sec)"),
    ("RotFurlA", &["ROTFURLA"], "(deg/sec2)"),
    ("YawPzn", &["YAWPZN", "YAWPZP", "NACYAWP", "NACYAW", "YAWPOS"], "(deg)"),
    ("YawVzn", &["YAWVZN", "YAWVZP", "NACYAWV", "YAWRATE"], "(deg/sec)"),
    ("YawAzn", &["YAWAZN", "YAWAZP", "NACYAWA", "YAWACCEL"], "(deg/sec2)"),
    ("NacYawErr", &["NACYAWERR"], "(deg)"),
    ("YawBrTDxp", &["YAWBRTDXP"], "(m)"),
    ("YawBrTDyp", &["YAWBRTDYP"], "(m)"),
    ("YawBrTDzp", &["YAWBRTDZP"], "(m)"),
    ("YawBrTDxt", &["YAWBRTDXT", "TTDSPFA"], "(m)"),
    ("YawBrTDyt", &["YAWBRTDYT", "TTDSPSS"], "(m)"),
    ("YawBrTDzt", &["YAWBRTDZT", "TTDSPAX"], "(m)"),
    ("YawBrTAxp", &["YAWBRTAXP"], "(m/sec^2)"),
    ("YawBrTAyp", &["YAWBRTAYP"], "(m/sec^2)"),
    ("YawBrTAzp", &["YAWBRTAZP"], "(m/sec^2)"),
    ("YawBrRDxt", &["YAWBRRDXT", "TTDSPROLL"], "(deg)"),
    ("YawBrRDyt", &["YAWBRRDYT", "TTDSPPTCH"], "(deg)"),
    ("YawBrRDzt", &["YAWBRRDZT", "TTDSPTWST"], "(deg)"),
    ("YawBrRVxp", &["YAWBRRVXP"], "(deg/sec)"),
    ("YawBrRVyp", &["YAWBRRVYP"], "(deg/sec)"),
    ("YawBrRVzp", &["YAWBRRVZP"], "(deg/sec)"),
    ("YawBrRAxp", &["YAWBRRAXP"], "(deg/sec2)"),
    ("YawBrRAyp", &["YAWBRRAYP"], "(deg/sec2)"),
    ("YawBrRAzp", &["YAWBRRAZP"], "(deg/sec2)"),
    ("TailFurlP", &["TAILFURLP", "TAILFURL"], "(deg)"),
    ("TailFurlV", &["TAILFURLV"], "(deg/sec)"),
    ("TailFurlA", &["TAILFURLA"], "(deg/sec2)"),
    ("TwHt1ALxt", &["TWHT1ALXT"], "(m/sec^2)"),
    ("TwHt1ALyt", &["TWHT1ALYT"], "(m/sec^2)"),
    ("TwHt1ALzt", &["TWHT1ALZT"], "(m/sec^2)"),
    ("TwHt2ALxt", &["TWHT2ALXT"], "(m/sec^2)"),
    ("TwHt2ALyt", &["TWHT2ALYT"], "(m/sec^2)"),
    ("TwHt2ALzt", &["TWHT2ALZT"], "(m/sec^2)"),
    ("TwHt3ALxt", &["TWHT3ALXT"], "(m/sec^2)"),
    ("TwHt3ALyt", &["TWHT3ALYT"], "(m/sec^2)"),
    ("TwHt3ALzt", &["TWHT3ALZT"], "(m/sec^2)"),
    ("TwHt4ALxt", &["TWHT4ALXT"], "(m/sec^2)"),
    ("TwHt4ALyt", &["TWHT4ALYT"], "(m/sec^2)"),
    ("TwHt4ALzt", &["TWHT4ALZT"], "(m/sec^2)"),
    ("TwHt5ALxt", &["TWHT5ALXT"], "(m/sec^2)"),
    ("TwHt5ALyt", &["TWHT5ALYT"], "(m/sec^2)"),
    ("TwHt5ALzt", &["TWHT5ALZT"], "(m/sec^2)"),
    ("TwHt6ALxt", &["TWHT6ALXT"], "(m/sec^2)"),
    ("TwHt6ALyt", &["TWHT6ALYT"], "(m/sec^2)"),
    ("TwHt6ALzt", &["TWHT6ALZT"], "(m/sec^2)"),
    ("TwHt7ALxt", &["TWHT7ALXT"], "(m/sec^2)"),
    ("TwHt7ALyt", &["TWHT7ALYT"], "(m/sec^2)"),
    ("TwHt7ALzt", &["TWHT7ALZT"], "(m/sec^2)"),
    ("TwHt8ALxt", &["TWHT8ALXT"], "(m/sec^2)"),
    ("TwHt8ALyt", &["TWHT8ALYT"], "(m/sec^2)"),
    ("TwHt8ALzt", &["TWHT8ALZT"], "(m/sec^2)"),
    ("TwHt9ALxt", &["TWHT9ALXT"], "(m/sec^2)"),
    ("TwHt9ALyt", &["TWHT9ALYT"], "(m/sec^2)"),
    ("TwHt9ALzt", &["TWHT9ALZT"], "(m/sec^2)"),
    ("PtfmTDxt", &["PTFMTDXT"], "(m)"),
    ("PtfmTDyt", &["PTFMTDYT"], "(m)"),
    ("PtfmTDzt", &["PTFMTDZT"], "(m)"),
    ("PtfmTDxi", &["PTFMTDXI", "PTFMSURGE"], "(m)"),
    ("PtfmTDyi", &["PTFMTDYI", "PTFMSWAY"], "(m)"),
    ("PtfmTDzi", &["PTFMTDZI", "PTFMHEAVE"], "(m)"),
    ("PtfmTVxt", &["PTFMTVXT"], "(m/sec)"),
    ("PtfmTVyt", &["PTFMTVYT"], "(m/sec)"),
    ("PtfmTVzt", &["PTFMTVZT"], "(m/sec)"),
    ("PtfmTVxi", &["PTFMTVXI"], "(m/sec)"),
    ("PtfmTVyi", &["PTFMTVYI"], "(m/sec)"),
    ("PtfmTVzi", &["PTFMTVZI"], "(m/sec)"),
    ("PtfmTAxt", &["PTFMTAXT"], "(m/sec^2)"),
    ("PtfmTAyt", &["PTFMTAYT"], "(m/sec^2)"),
    ("PtfmTAzt", &["PTFMTAZT"], "(m/sec^2)"),
    ("PtfmTAxi", &["PTFMTAXI"], "(m/sec^2)"),
    ("PtfmTAyi", &["PTFMTAYI"], "(m/sec^2)"),
    ("PtfmTAzi", &["PTFMTAZI"], "(m/sec^2)"),
    ("PtfmRDxi", &["PTFMRDXI", "PTFMROLL"], "(deg)"),
    ("PtfmRDyi", &["PTFMRDYI", "PTFMPITCH"], "(deg)"),
    ("PtfmRDzi", &["PTFMRDZI", "PTFMYAW"], "(deg)"),
    ("PtfmRVxt", &["PTFMRVXT"], "(deg/sec)"),
    ("PtfmRVyt", &["PTFMRVYT"], "(deg/sec)"),
    ("PtfmRVzt", &["PTFMRVZT"], "(deg/sec)"),
    ("PtfmRVxi", &["PTFMRVXI"], "(deg/sec)"),
    ("PtfmRVyi", &["PTFMRVYI"], "(deg/sec)"),
    ("PtfmRVzi", &["PTFMRVZI"], "(deg/sec)"),
    ("PtfmRAxt", &["PTFMRAXT"], "(deg/sec2)"),
    ("PtfmRAyt", &["PTFMRAYT"], "(deg/sec2)"),
    ("PtfmRAzt", &["PTFMRAZT"], "(deg/sec2)"),
    ("PtfmRAxi", &["PTFMRAXI"], "(deg/sec2)"),
    ("PtfmRAyi", &["PTFMRAYI"], "(deg/sec2)"),
    ("PtfmRAzi", &["PTFMRAZI"], "(deg/sec2)"),
    ("RootFxc1", &["ROOTFXC1"], "(kN)"),
    ("RootFyc1", &["ROOTFYC1"], "(kN)"),
    ("RootFzc1", &["ROOTFZC1", "ROOTFZB1"], "(kN)"),
    ("RootFxb1", &["ROOTFXB1"], "(kN)"),
    ("RootFyb1", &["ROOTFYB1"], "(kN)"),
    ("RootMxc1", &["ROOTMXC1", "ROOTMIP1"], "(kN\u{b7}m)"),
    ("RootMyc1", &["ROOTMYC1", "ROOTMOOP1"], "(kN\u{b7}m)"),
    ("RootMzc1", &["ROOTMZC1", "ROOTMZB1"], "(kN\u{b7}m)"),
    ("RootMxb1", &["ROOTMXB1", "ROOTMEDG1"], "(kN\u{b7}m)"),
    ("RootMyb1", &["ROOTMYB1", "ROOTMFLP1"], "(kN\u{b7}m)"),
    ("Spn1MLxb1", &["SPN1MLXB1"], "(kN\u{b7}m)"),
    ("Spn1MLyb1", &["SPN1MLYB1"], "(kN\u{b7}m)"),
    ("Spn1MLzb1", &["SPN1MLZB1"], "(kN\u{b7}m)"),
    ("Spn2MLxb1", &["SPN2MLXB1"], "(kN\u{b7}m)"),
    ("Spn2MLyb1", &["SPN2MLYB1"], "(kN\u{b7}m)"),
    ("Spn2MLzb1", &["SPN2MLZB1"], "(kN\u{b7}m)"),
    ("Spn3MLxb1", &["SPN3MLXB1"], "(kN\u{b7}m)"),
    ("Spn3MLyb1", &["SPN3MLYB1"], "(kN\u{b7}m)"),
    ("Spn3MLzb1", &["SPN3MLZB1"], "(kN\u{b7}m)"),
    ("Spn4MLxb1", &["SPN4MLXB1"], "(kN\u{b7}m)"),
    ("Spn4MLyb1", &["SPN4MLYB1"], "(kN\u{b7}m)"),
    ("Spn4MLzb1", &["SPN4MLZB1"], "(kN\u{b7}m)"),
    ("Spn5MLxb1", &["SPN5MLXB1"], "(kN\u{b7}m)"),
    ("Spn5MLyb1", &["SPN5MLYB1"], "(kN\u{b7}m)"),
    ("Spn5MLzb1", &["SPN5MLZB1"], "(kN\u{b7}m)"),
    ("Spn6MLxb1", &["SPN6MLXB1"], "(kN\u{b7}m)"),
    ("Spn6MLyb1", &["SPN6MLYB1"], "(kN\u{b7}m)"),
    ("Spn6MLzb1", &["SPN6MLZB1"], "(kN\u{b7}m)"),
    ("Spn7MLxb1", &["SPN7MLXB1"], "(kN\u{b7}m)"),
    ("Spn7MLyb1", &["SPN7MLYB1"], "(kN\u{b7}m)"),
    ("Spn7MLzb1", &["SPN7MLZB1"], "(kN\u{b7}m)"),
    ("Spn8MLxb1", &["SPN8MLXB1"], "(kN\u{b7}m)"),
    ("Spn8MLyb1", &["SPN8MLYB1"], "(kN\u{b7}m)"),
    ("Spn8MLzb1", &["SPN8MLZB1"], "(kN\u{b7}m)"),
    ("Spn9MLxb1", &["SPN9MLXB1"], "(kN\u{b7}m)"),
    ("Spn9MLyb1", &["SPN9MLYB1"], "(kN\u{b7}m)"),
    ("Spn9MLzb1", &["SPN9MLZB1"], "(kN\u{b7}m)"),
    ("RootFxc2", &["ROOTFXC2"], "(kN)"),
    ("RootFyc2", &["ROOTFYC2"], "(kN)"),
    ("RootFzc2", &["ROOTFZC2", "ROOTFZB2"], "(kN)"),
    ("RootFxb2", &["ROOTFXB2"], "(kN)"),
    ("RootFyb2", &["ROOTFYB2"], "(kN)"),
    ("RootMxc2", &["ROOTMXC2", "ROOTMIP2"], "(kN\u{b7}m)"),
    ("RootMyc2", &["ROOTMYC2", "ROOTMOOP2"], "(kN\u{b7}m)"),
    ("RootMzc2", &["ROOTMZC2", "ROOTMZB2"], "(kN\u{b7}m)"),
    ("RootMxb2", &["ROOTMXB2", "ROOTMEDG2"], "(kN\u{b7}m)"),
    ("RootMyb2", &["ROOTMYB2", "ROOTMFLP2"], "(kN\u{b7}m)"),
    ("Spn1MLxb2", &["SPN1MLXB2"], "(kN\u{b7}m)"),
    ("Spn1MLyb2", &["SPN1MLYB2"], "(kN\u{b7}m)"),
    ("Spn1MLzb2", &["SPN1MLZB2"], "(kN\u{b7}m)"),
    ("Spn2MLxb2", &["SPN2MLXB2"], "(kN\u{b7}m)"),
    ("Spn2MLyb2", &["SPN2MLYB2"], "(kN\u{b7}m)"),
    ("Spn2MLzb2", &["SPN2MLZB2"], "(kN\u{b7}m)"),
    ("Spn3MLxb2", &["SPN3MLXB2"], "(kN\u{b7}m)"),
    ("Spn3MLyb2", &["SPN3MLYB2"], "(kN\u{b7}m)"),
    ("Spn3MLzb2", &["SPN3MLZB2"], "(kN\u{b7}m)"),
    ("Spn4MLxb2", &["SPN4MLXB2"], "(kN\u{b7}m)"),
    ("Spn4MLyb2", &["SPN4MLYB2"], "(kN\u{b7}m)"),
    ("Spn4MLzb2", &["SPN4MLZB2"], "(kN\u{b7}m)"),
    ("Spn5MLxb2", &["SPN5MLXB2"], "(kN\u{b7}m)"),
    ("Spn5MLyb2", &["SPN5MLYB2"], "(kN\u{b7}m)"),
    ("Spn5MLzb2", &["SPN5MLZB2"], "(kN\u{b7}m)"),
    ("Spn6MLxb2", &["SPN6MLXB2"], "(kN\u{b7}m)"),
    ("Spn6MLyb2", &["SPN6MLYB2"], "(kN\u{b7}m)"),
    ("Spn6MLzb2", &["SPN6MLZB2"], "(kN\u{b7}m)"),
    ("Spn7MLxb2", &["SPN7MLXB2"], "(kN\u{b7}m)"),
    ("Spn7MLyb2", &["SPN7MLYB2"], "(kN\u{b7}m)"),
    ("Spn7MLzb2", &["SPN7MLZB2"], "(kN\u{b7}m)"),
    ("Spn8MLxb2", &["SPN8MLXB2"], "(kN\u{b7}m)"),
    ("Spn8MLyb2", &["SPN8MLYB2"], "(kN\u{b7}m)"),
    ("Spn8MLzb2", &["SPN8MLZB2"], "(kN\u{b7}m)"),
    ("Spn9MLxb2", &["SPN9MLXB2"], "(kN\u{b7}m)"),
    ("Spn9MLyb2", &["SPN9MLYB2"], "(kN\u{b7}m)"),
    ("Spn9MLzb2", &["SPN9MLZB2"], "(kN\u{b7}m)"),
    ("RootFxc3", &["ROOTFXC3"], "(kN)"),
    ("RootFyc3", &["ROOTFYC3"], "(kN)"),
    ("RootFzc3", &["ROOTFZC3", "ROOTFZB3"], "(kN)"),
    ("RootFxb3", &["ROOTFXB3"], "(kN)"),
    ("RootFyb3", &["ROOTFYB3"], "(kN)"),
    ("RootMxc3", &["ROOTMXC3", "ROOTMIP3"], "(kN\u{b7}m)"),
    ("RootMyc3", &["ROOTMYC3", "ROOTMOOP3"], "(kN\u{b7}m)"),
    ("RootMzc3", &["ROOTMZC3", "ROOTMZB3"], "(kN\u{b7}m)"),
    ("RootMxb3", &["ROOTMXB3", "ROOTMEDG3"], "(kN\u{b7}m)"),
    ("RootMyb3", &["ROOTMYB3", "ROOTMFLP3"], "(kN\u{b7}m)"),
    ("Spn1MLxb3", &["SPN1MLXB3"], "(kN\u{b7}m)"),
    ("Spn1MLyb3", &["SPN1MLYB3"], "(kN\u{b7}m)"),
    ("Spn1MLzb3", &["SPN1MLZB3"], "(kN\u{b7}m)"),
    ("Spn2MLxb3", &["SPN2MLXB3"], "(kN\u{b7}m)"),
    ("Spn2MLyb3", &["SPN2MLYB3"], "(kN\u{b7}m)"),
    ("Spn2MLzb3", &["SPN2MLZB3"], "(kN\u{b7}m)"),
    ("Spn3MLxb3", &["SPN3MLXB3"], "(kN\u{b7}m)"),
    ("Spn3MLyb3", &["SPN3MLYB3"], "(kN\u{b7}m)"),
    ("Spn3MLzb3", &["SPN3MLZB3"], "(kN\u{b7}m)"),
    ("Spn4MLxb3", &["SPN4MLXB3"], "(kN\u{b7}m)"),
    ("Spn4MLyb3", &["SPN4MLYB3"], "(kN\u{b7}m)"),
    ("Spn4MLzb3", &["SPN4MLZB3"], "(kN\u{b7}m)"),
    ("Spn5MLxb3", &["SPN5MLXB3"], "(kN\u{b7}m)"),
    ("Spn5MLyb3", &["SPN5MLYB3"], "(kN\u{b7}m)"),
    ("Spn5MLzb3", &["SPN5MLZB3"], "(kN\u{b7}m)"),
    ("Spn6MLxb3", &["SPN6MLXB3"], "(kN\u{b7}m)"),
    ("Spn6MLyb3", &["SPN6MLYB3"], "(kN\u{b7}m)"),
    ("Spn6MLzb3", &["SPN6MLZB3"], "(kN\u{b7}m)"),
    ("Spn7MLxb3", &["SPN7MLXB3"], "(kN\u{b7}m)"),
    ("Spn7MLyb3", &["SPN7MLYB3"], "(kN\u{b7}m)"),
    ("Spn7MLzb3", &["SPN7MLZB3"], "(kN\u{b7}m)"),
    ("Spn8MLxb3", &["SPN8MLXB3"], "(kN\u{b7}m)"),
    ("Spn8MLyb3", &["SPN8MLYB3"], "(kN\u{b7}m)"),
    ("Spn8MLzb3", &["SPN8MLZB3"], "(kN\u{b7}m)"),
    ("Spn9MLxb3", &["SPN9MLXB3"], "(kN\u{b7}m)"),
    ("Spn9MLyb3", &["SPN9MLYB3"], "(kN\u{b7}m)"),
    ("Spn9MLzb3", &["SPN9MLZB3"], "(kN\u{b7}m)"),
    ("LSShftFxa", &["LSSHFTFXA", "LSSHFTFXS", "LSSGAGFXA", "LSSGAGFXS", "ROTTHRUST"], "(kN)"),
    ("LSShftFya", &["LSSHFTFYA", "LSSGAGFYA"], "(kN)"),
    ("LSShftFza", &["LSSHFTFZA", "LSSGAGFZA"], "(kN)"),
    ("LSShftFys", &["LSSHFTFYS", "LSSGAGFYS"], "(kN)"),
    ("LSShftFzs", &["LSSHFTFZS", "LSSGAGFZS"], "(kN)"),
    ("LSShftMxa", &["LSSHFTMXA", "LSSHFTMXS", "LSSGAGMXA", "LSSGAGMXS", "ROTTORQ", "LSSHFTTQ"], "(kN\u{b7}m)"),
    ("LSSTipMya", &["LSSTIPMYA"], "(kN\u{b7}m)"),
    ("LSSTipMza", &["LSSTIPMZA"], "(kN\u{b7}m)"),
    ("LSSTipMys", &["LSSTIPMYS"], "(kN\u{b7}m)"),
    ("LSSTipMzs", &["LSSTIPMZS"], "(kN\u{b7}m)"),
    ("CThrstAzm", &["CTHRSTAZM"], "(deg)"),
    ("CThrstRad", &["CTHRSTRAD", "CTHRSTARM"], "(-)"),
    ("RotPwr", &["ROTPWR", "LSSHFTPWR"], "(kW)"),
    ("RotCq", &["ROTCQ", "LSSHFTCQ"], "(-)"),
    ("RotCp", &["ROTCP", "LSSHFTCP"], "(-)"),
    ("RotCt", &["ROTCT", "LSSHFTCT"], "(-)"),
    ("LSSGagMya", &["LSSGAGMYA"], "(kN\u{b7}m)"),
    ("LSSGagMza", &["LSSGAGMZA"], "(kN\u{b7}m)"),
    ("LSSGagMys", &["LSSGAGMYS"], "(kN\u{b7}m)"),
    ("LSSGagMzs", &["LSSGAGMZS"], "(kN\u{b7}m)"),
    ("HSShftTq", &["HSSHFTTQ"], "(kN\u{b7}m)"),
    ("HSShftPwr", &["HSSHFTPWR"], "(kW)"),
    ("HSShftCq", &["HSSHFTCQ"], "(-)"),
    ("HSShftCp", &["HSSHFTCP"], "(-)"),
    ("HSSBrTq", &["HSSBRTQ"], "(kN\u{b7}m)"),
    ("GenTq", &["GENTQ"], "(kN\u{b7}m)"),
    ("GenPwr", &["GENPWR"], "(kW)"),
    ("GenCq", &["GENCQ"], "(-)"),
    ("GenCp", &["GENCP"], "(-)"),
    ("RFrlBrM", &["RFRLBRM"], "(kN\u{b7}m)"),
    ("YawBrFxn", &["YAWBRFXN"], "(kN)"),
    ("YawBrFyn", &["YAWBRFYN"], "(kN)"),
    ("YawBrFzn", &["YAWBRFZN", "YAWBRFZP"], "(kN)"),
    ("YawBrFxp", &["YAWBRFXP"], "(kN)"),
    ("YawBrFyp", &["YAWBRFYP"], "(kN)"),
    ("YawBrMxn", &["YAWBRMXN"], "(kN\u{b7}m)"),
    ("YawBrMyn", &["YAWBRMYN"], "(kN\u{b7}m)"),
    ("YawBrMzn", &["YAWBRMZN", "YAWBRMZP", "YAWMOM"], "(kN\u{b7}m)"),
    ("YawBrMxp", &["YAWBRMXP"], "(kN\u{b7}m)"),
    ("YawBrMyp", &["YAWBRMYP"], "(kN\u{b7}m)"),
    ("TwrBsFxt", &["TWRBSFXT"], "(kN)"),
    ("TwrBsFyt", &["TWRBSFYT"], "(kN)"),
    ("TwrBsFzt", &["TWRBSFZT"], "(kN)"),
    ("TwrBsMxt", &["TWRBSMXT"], "(kN\u{b7}m)"),
    ("TwrBsMyt", &["TWRBSMYT"], "(kN\u{b7}m)"),
    ("TwrBsMzt", &["TWRBSMZT"], "(kN\u{b7}m)"),
    ("TFrlBrM", &["TFRLBRM"], "(kN\u{b7}m)"),
    ("TwHt1MLxt", &["TWHT1MLXT"], "(kN\u{b7}m)"),
    ("TwHt1MLyt", &["TWHT1MLYT"], "(kN\u{b7}m)"),
    ("TwHt1MLzt", &["TWHT1MLZT"], "(kN\u{b7}m)"),
    ("TwHt2MLxt", &["TWHT2MLXT"], "(kN\u{b7}m)"),
    ("TwHt2MLyt", &["TWHT2MLYT"], "(kN\u{b7}m)"),
    ("TwHt2MLzt", &["TWHT2MLZT"], "(kN\u{b7}m)"),
    ("TwHt3MLxt", &["TWHT3MLXT"], "(kN\u{b7}m)"),
    ("TwHt3MLyt", &["TWHT3MLYT"], "(kN\u{b7}m)"),
    ("TwHt3MLzt", &["TWHT3MLZT"], "(kN\u{b7}m)"),
    ("TwHt4MLxt", &["TWHT4MLXT"], "(kN\u{b7}m)"),
    ("TwHt4MLyt", &["TWHT4MLYT"], "(kN\u{b7}m)"),
    ("TwHt4MLzt", &["TWHT4MLZT"], "(kN\u{b7}m)"),
    ("TwHt5MLxt", &["TWHT5MLXT"], "(kN\u{b7}m)"),
    ("TwHt5MLyt", &["TWHT5MLYT"], "(kN\u{b7}m)"),
    ("TwHt5MLzt", &["TWHT5MLZT"], "(kN\u{b7}m)"),
    ("TwHt6MLxt", &["TWHT6MLXT"], "(kN\u{b7}m)"),
    ("TwHt6MLyt", &["TWHT6MLYT"], "(kN\u{b7}m)"),
    ("TwHt6MLzt", &["TWHT6MLZT"], "(kN\u{b7}m)"),
    ("TwHt7MLxt", &["TWHT7MLXT"], "(kN\u{b7}m)"),
    ("TwHt7MLyt", &["TWHT7MLYT"], "(kN\u{b7}m)"),
    ("TwHt7MLzt", &["TWHT7MLZT"], "(kN\u{b7}m)"),
    ("TwHt8MLxt", &["TWHT8MLXT"], "(kN\u{b7}m)"),
    ("TwHt8MLyt", &["TWHT8MLYT"], "(kN\u{b7}m)"),
    ("TwHt8MLzt", &["TWHT8MLZT"], "(kN\u{b7}m)"),
    ("TwHt9MLxt", &["TWHT9MLXT"], "(kN\u{b7}m)"),
    ("TwHt9MLyt", &["TWHT9MLYT"], "(kN\u{b7}m)"),
    ("TwHt9MLzt", &["TWHT9MLZT"], "(kN\u{b7}m)"),
    ("PtfmFxt", &["PTFMFXT"], "(kN)"),
    ("PtfmFyt", &["PTFMFYT"], "(kN)"),
    ("PtfmFzt", &["PTFMFZT"], "(kN)"),
    ("PtfmFxi", &["PTFMFXI"], "(kN)"),
    ("PtfmFyi", &["PTFMFYI"], "(kN)"),
    ("PtfmFzi", &["PTFMFZI"], "(kN)"),
    ("PtfmMxt", &["PTFMMXT"], "(kN\u{b7}m)"),
    ("PtfmMyt", &["PTFMMYT"], "(kN\u{b7}m)"),
    ("PtfmMzt", &["PTFMMZT"], "(kN\u{b7}m)"),
    ("PtfmMxi", &["PTFMMXI"], "(kN\u{b7}m)"),
    ("PtfmMyi", &["PTFMMYI"], "(kN\u{b7}m)"),
    ("PtfmMzi", &["PTFMMZI"], "(kN\u{b7}m)"),
    ("Fair1Ten", &["FAIR1TEN"], "(kN)"),
    ("Fair1Ang", &["FAIR1ANG"], "(deg)"),
    ("Anch1Ten", &["ANCH1TEN"], "(kN)"),
    ("Anch1Ang", &["ANCH1ANG"], "(deg)"),
    ("Fair2Ten", &["FAIR2TEN"], "(kN)"),
    ("Fair2Ang", &["FAIR2ANG"], "(deg)"),
    ("Anch2Ten", &["ANCH2TEN"], "(kN)"),
    ("Anch2Ang", &["ANCH2ANG"], "(deg)"),
    ("Fair3Ten", &["FAIR3TEN"], "(kN)"),
    ("Fair3Ang", &["FAIR3ANG"], "(deg)"),
    ("Anch3Ten", &["ANCH3TEN"], "(kN)"),
    ("Anch3Ang", &["ANCH3ANG"], "(deg)"),
    ("Fair4Ten", &["FAIR4TEN"], "(kN)"),
    ("Fair4Ang", &["FAIR4ANG"], "(deg)"),
    ("Anch4Ten", &["ANCH4TEN"], "(kN)"),
    ("Anch4Ang", &["ANCH4ANG"], "(deg)"),
    ("Fair5Ten", &["FAIR5TEN"], "(kN)"),
    ("Fair5Ang", &["FAIR5ANG"], "(deg)"),
    ("Anch5Ten", &["ANCH5TEN"], "(kN)"),
    ("Anch5Ang", &["ANCH5ANG"], "(deg)"),
    ("Fair6Ten", &["FAIR6TEN"], "(kN)"),
    ("Fair6Ang", &["FAIR6ANG"], "(deg)"),
    ("Anch6Ten", &["ANCH6TEN"], "(kN)"),
    ("Anch6Ang", &["ANCH6ANG"], "(deg)"),
    ("Fair7Ten", &["FAIR7TEN"], "(kN)"),
    ("Fair7Ang", &["FAIR7ANG"], "(deg)"),
    ("Anch7Ten", &["ANCH7TEN"], "(kN)"),
    ("Anch7Ang", &["ANCH7ANG"], "(deg)"),
    ("Fair8Ten", &["FAIR8TEN"], "(kN)"),
    ("Fair8Ang", &["FAIR8ANG"], "(deg)"),
    ("Anch8Ten", &["ANCH8TEN"], "(kN)"),
    ("Anch8Ang", &["ANCH8ANG"], "(deg)"),
    ("Fair9Ten", &["FAIR9TEN"], "(kN)"),
    ("Fair9Ang", &["FAIR9ANG"], "(deg)"),
    ("Anch9Ten", &["ANCH9TEN"], "(kN)"),
    ("Anch9Ang", &["ANCH9ANG"], "(deg)"),
    ("WindVxi", &["WINDVXI", "UWIND"], "(m/sec)"),
    ("WindVyi", &["WINDVYI", "VWIND"], "(m/sec)"),
    ("WindVzi", &["WINDVZI", "WWIND"], "(m/sec)"),
    ("TotWindV", &["TOTWINDV"], "(m/sec)"),
    ("HorWindV", &["HORWINDV"], "(m/sec)"),
    ("HorWndDir", &["HORWNDDIR"], "(deg)"),
    ("VerWndDir", &["VERWNDDIR"], "(deg)"),
    ("TFinAlpha", &["TFINALPHA"], "(deg)"),
    ("TFinCLift", &["TFINCLIFT"], "(-)"),
    ("TFinCDrag", &["TFINCDRAG"], "(-)"),
    ("TFinDnPrs", &["TFINDNPRS"], "(Pa)"),
    ("TFinCPFx", &["TFINCPFX"], "(kN)"),
    ("TFinCPFy", &["TFINCPFY"], "(kN)"),
    ("WaveElev", &["WAVEELEV"], "(m)"),
    ("Wave1Vxi", &["WAVE1VXI"], "(m/sec)"),
    ("Wave1Vyi", &["WAVE1VYI"], "(m/sec)"),
    ("Wave1Vzi", &["WAVE1VZI"], "(m/sec)"),
    ("Wave1Axi", &["WAVE1AXI"], "(m/sec^2)"),
    ("Wave1Ayi", &["WAVE1AYI"], "(m/sec^2)"),
    ("Wave1Azi", &["WAVE1AZI"], "(m/sec^2)"),
    ("Wave2Vxi", &["WAVE2VXI"], "(m/sec)"),
    ("Wave2Vyi", &["WAVE2VYI"], "(m/sec)"),
    ("Wave2Vzi", &["WAVE2VZI"], "(m/sec)"),
    ("Wave2Axi", &["WAVE2AXI"], "(m/sec^2)"),
    ("Wave2Ayi", &["WAVE2AYI"], "(m/sec^2)"),
    ("Wave2Azi", &["WAVE2AZI"], "(m/sec^2)"),
    ("Wave3Vxi", &["WAVE3VXI"], "(m/sec)"),
    ("Wave3Vyi", &["WAVE3VYI"], "(m/sec)"),
    ("Wave3Vzi", &["WAVE3VZI"], "(m/sec)"),
    ("Wave3Axi", &["WAVE3AXI"], "(m/sec^2)"),
    ("Wave3Ayi", &["WAVE3AYI"], "(m/sec^2)"),
    ("Wave3Azi", &["WAVE3AZI"], "(m/sec^2)"),
    ("Wave4Vxi", &["WAVE4VXI"], "(m/sec)"),
    ("Wave4Vyi", &["WAVE4VYI"], "(m/sec)"),
    ("Wave4Vzi", &["WAVE4VZI"], "(m/sec)"),
    ("Wave4Axi", &["WAVE4AXI"], "(m/sec^2)"),
    ("Wave4Ayi", &["WAVE4AYI"], "(m/sec^2)"),
    ("Wave4Azi", &["WAVE4AZI"], "(m/sec^2)"),
    ("Wave5Vxi", &["WAVE5VXI"], "(m/sec)"),
    ("Wave5Vyi", &["WAVE5VYI"], "(m/sec)"),
    ("Wave5Vzi", &["WAVE5VZI"], "(m/sec)"),
    ("Wave5Axi", &["WAVE5AXI"], "(m/sec^2)"),
    ("Wave5Ayi", &["WAVE5AYI"], "(m/sec^2)"),
    ("Wave5Azi", &["WAVE5AZI"], "(m/sec^2)"),
    ("Wave6Vxi", &["WAVE6VXI"], "(m/sec)"),
    ("Wave6Vyi", &["WAVE6VYI"], "(m/sec)"),
    ("Wave6Vzi", &["WAVE6VZI"], "(m/sec)"),
    ("Wave6Axi", &["WAVE6AXI"], "(m/sec^2)"),
    ("Wave6Ayi", &["WAVE6AYI"], "(m/sec^2)"),
    ("Wave6Azi", &["WAVE6AZI"], "(m/sec^2)"),
    ("Wave7Vxi", &["WAVE7VXI"], "(m/sec)"),
    ("Wave7Vyi", &["WAVE7VYI"], "(m/sec)"),
    ("Wave7Vzi", &["WAVE7VZI"], "(m/sec)"),
    ("Wave7Axi", &["WAVE7AXI"], "(m/sec^2)"),
    ("Wave7Ayi", &["WAVE7AYI"], "(m/sec^2)"),
    ("Wave7Azi", &["WAVE7AZI"], "(m/sec^2)"),
    ("Wave8Vxi", &["WAVE8VXI"], "(m/sec)"),
    ("Wave8Vyi", &["WAVE8VYI"], "(m/sec)"),
    ("Wave8Vzi", &["WAVE8VZI"], "(m/sec)"),
    ("Wave8Axi", &["WAVE8AXI"], "(m/sec^2)"),
    ("Wave8Ayi", &["WAVE8AYI"], "(m/sec^2)"),
    ("Wave8Azi", &["WAVE8AZI"], "(m/sec^2)"),
    ("Wave9Vxi", &["WAVE9VXI"], "(m/sec)"),
    ("Wave9Vyi", &["WAVE9VYI"], "(m/sec)"),
    ("Wave9Vzi", &["WAVE9VZI"], "(m/sec)"),
    ("Wave9Axi", &["WAVE9AXI"], "(m/sec^2)"),
    ("Wave9Ayi", &["WAVE9AYI"], "(m/sec^2)"),
    ("Wave9Azi", &["WAVE9AZI"], "(m/sec^2)"),
];

/// Output parameters CalcOuts needs beyond the structural ones (FAST's SetParameters).
#[derive(Debug, Clone, Default)]
pub struct OutputParams {
    /// Length of the flexible tower (TwrFlexL, m).
    pub TwrFlexL: f64,
    /// Azimuth of blade 1 pointing up, in the azimuth convention of the outputs (deg).
    pub AzimB1Up: f64,
    /// Tip radius normal to the shaft averaged over the blades, and the swept area.
    pub AvgNrmTpRd: f64,
    pub ProjArea: f64,
    pub TipRad: f64,
    /// Distance of the shaft strain gage from the teeter pin / apex (m).
    pub ShftGagL: f64,
    /// Blade and tower gage nodes (0-based analysis-node indices).
    pub BldGagNd: Vec<usize>,
    pub TwrGagNd: Vec<usize>,
}

/// Non-structural values CalcOuts reports: wind, tail-fin aerodynamics, drivetrain.
#[derive(Debug, Clone, Copy, Default)]
pub struct OutputInputs {
    /// Undisturbed hub-height wind (AeroDyn's AD_GetUndisturbedWind), when CompAero.
    pub HHWndVec: Option<[f64; 3]>,
    pub TFinAOA: f64,
    pub TFinCL: f64,
    pub TFinCD: f64,
    pub TFinQ: f64,
    pub TFinKFx: f64,
    pub TFinKFy: f64,
    /// HSS brake torque, generator torque (N m) and electrical power (W).
    pub HSSBrTrq: f64,
    pub GenTrq: f64,
    pub ElecPwr: f64,
}

/// The values of every channel at one time.
#[derive(Debug, Clone)]
pub struct AllOuts {
    pub time: f64,
    pub values: Vec<f64>,
    index: HashMap<&'static str, usize>,
}

impl Default for AllOuts {
    fn default() -> Self {
        Self::new()
    }
}

/// A channel selected by an OutList entry: which slot, and its sign.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Selected {
    pub slot: usize,
    pub sign: f64,
}

impl AllOuts {
    pub fn new() -> Self {
        let index = CHANNELS.iter().enumerate().map(|(i, c)| (c.0, i)).collect();
        AllOuts { time: 0.0, values: vec![0.0; CHANNELS.len()], index }
    }

    /// Slot of a primary channel name.
    pub fn slot(&self, name: &str) -> Option<usize> {
        self.index.get(name).copied()
    }

    /// The current value of a primary channel ("Time" gives the time).
    pub fn get(&self, name: &str) -> Option<f64> {
        if name.eq_ignore_ascii_case("time") {
            return Some(self.time);
        }
        self.slot(name).map(|i| self.values[i])
    }

    #[inline]
    fn set(&mut self, name: &'static str, v: f64) {
        // A misspelt name is a programming error caught by the unit tests (every name set
        // here must be in CHANNELS); at run time it is ignored rather than panicking.
        if let Some(&i) = self.index.get(name) {
            self.values[i] = v;
        } else {
            debug_assert!(false, "CalcOuts sets unknown channel {name}");
        }
    }

    #[inline]
    fn val(&self, name: &'static str) -> f64 {
        self.index.get(name).map(|&i| self.values[i]).unwrap_or(0.0)
    }
}

/// Resolves an OutList entry as FAST's ChckOutLst does: case-insensitive, aliases allowed,
/// a leading `-`, `_`, `m` or `M` negates (`_` and `m` as FAST v7 accepts them). Returns the
/// primary name, its units, and the selection.
pub fn select(entry: &str) -> Option<(&'static str, &'static str, Selected)> {
    let up = entry.trim().to_ascii_uppercase();
    let find = |n: &str| CHANNELS.iter().enumerate().find(|(_, c)| c.1.contains(&n));
    if let Some((i, c)) = find(&up) {
        return Some((c.0, c.2, Selected { slot: i, sign: 1.0 }));
    }
    let rest = up.strip_prefix('-').or_else(|| up.strip_prefix('_')).or_else(|| up.strip_prefix('M'))?;
    find(rest).map(|(i, c)| (c.0, c.2, Selected { slot: i, sign: -1.0 }))
}

macro_rules! bl {
    ($base:literal, $k:expr) => {
        [concat!($base, "1"), concat!($base, "2"), concat!($base, "3")][$k]
    };
}

macro_rules! gage {
    ($pre:literal, $post:literal, $g:expr) => {
        [
            concat!($pre, "1", $post),
            concat!($pre, "2", $post),
            concat!($pre, "3", $post),
            concat!($pre, "4", $post),
            concat!($pre, "5", $post),
            concat!($pre, "6", $post),
            concat!($pre, "7", $post),
            concat!($pre, "8", $post),
            concat!($pre, "9", $post),
        ][$g]
    };
}

/// FAST's CalcOuts: fills `out` from the RtHS workspace `r` (its last evaluation, at the
/// state `QT`, `QDT`), the structural parameters `p`, the output parameters `op` and the
/// aerodynamic and drivetrain values `oi`.
#[allow(clippy::too_many_arguments)]
pub fn calc_outs(
    out: &mut AllOuts,
    time: f64,
    p: &StructParams,
    op: &OutputParams,
    r: &RtHS,
    QT: &[f64; MAXDOF],
    QDT: &[f64; MAXDOF],
    oi: &OutputInputs,
) {
    for v in out.values.iter_mut() {
        *v = 0.0;
    }
    out.time = time;
    let di = &r.di;
    let cs = &r.cs;
    let QD2T = &r.QD2T;
    let srt = r.sets.SrtPS.as_slice();
    let (z1, z2, z3) = (cs.z1, cs.z2, cs.z3);
    let (a1, a2, a3) = (cs.a1, cs.a2, cs.a3);
    let (b1, b2, b3) = (cs.b1, cs.b2, cs.b3);
    let (c1, c2, c3) = (cs.c1, cs.c2, cs.c3);
    let (d1, d2, d3) = (cs.d1, cs.d2, cs.d3);
    let (e1, e2, e3) = (cs.e1, cs.e2, cs.e3);
    let g = p.Gravity;

    // Accelerations and loads including the QD2T terms.
    let mut AngAccEB = r.AngAccEBt;
    let mut AngAccER = r.AngAccERt;
    let mut AngAccEX = r.AngAccEXt;
    let mut LinAccEIMU = r.LinAccEIMUt;
    let mut LinAccEO = r.LinAccEOt;
    let mut LinAccEZ = V3::zeros();
    let mut FrcONcRt = r.FrcONcRtt;
    let mut FrcPRot = r.FrcPRott;
    let mut FrcT0Trb = r.FrcT0Trbt;
    let mut MomBNcRt = r.MomBNcRtt;
    let mut MomLPRot = r.MomLPRott;
    let mut MomNGnRt = r.MomNGnRtt;
    let mut MomNTail = r.MomNTailt;
    let mut MomX0Trb = r.MomX0Trbt;
    for &i in srt {
        let a = QD2T[i];
        AngAccEB += r.PAngVelEB[i][0] * a;
        AngAccER += r.PAngVelER[i][0] * a;
        LinAccEIMU += r.PLinVelEIMU[i][0] * a;
        LinAccEO += r.PLinVelEO[i][0] * a;
        FrcONcRt += r.PFrcONcRt[i] * a;
        FrcPRot += r.PFrcPRot[i] * a;
        FrcT0Trb += r.PFrcT0Trb[i] * a;
        MomBNcRt += r.PMomBNcRt[i] * a;
        MomLPRot += r.PMomLPRot[i] * a;
        MomNGnRt += r.PMomNGnRt[i] * a;
        MomNTail += r.PMomNTail[i] * a;
        MomX0Trb += r.PMomX0Trb[i] * a;
    }
    for &i in r.sets.PYE.as_slice() {
        AngAccEX += r.PAngVelEX[i][0] * QD2T[i];
        LinAccEZ += r.PLinVelEZ[i][0] * QD2T[i];
    }
    let nb = p.NumBl;
    let tip = p.BldNodes;
    let mut LinAccES: [Vec<V3>; MAXBL] = [Vec::new(), Vec::new(), Vec::new()];
    let mut FrcS0B = [V3::zeros(); MAXBL];
    let mut MomH0B = [V3::zeros(); MAXBL];
    for k in 0..nb {
        let pse = r.sets.PSE[k].as_slice();
        FrcS0B[k] = r.FrcS0Bt[k];
        MomH0B[k] = r.MomH0Bt[k];
        for &i in pse {
            FrcS0B[k] += r.PFrcS0B[k][i] * QD2T[i];
            MomH0B[k] += r.PMomH0B[k][i] * QD2T[i];
        }
        LinAccES[k] = r.blade[k]
            .iter()
            .map(|n| {
                let mut a = n.LinAccESt;
                for &i in pse {
                    a += n.PLinVelES[i][0] * QD2T[i];
                }
                a
            })
            .collect();
    }
    let LinAccET: Vec<V3> = r
        .tower
        .iter()
        .map(|t| {
            let mut a = t.LinAccETt;
            for &i in r.sets.PTE.as_slice() {
                a += t.PLinVelET[i][0] * QD2T[i];
            }
            a
        })
        .collect();
    FrcONcRt *= 0.001;
    FrcPRot *= 0.001;
    FrcT0Trb *= 0.001;
    MomBNcRt *= 0.001;
    MomLPRot *= 0.001;
    MomNGnRt *= 0.001;
    MomNTail *= 0.001;
    MomX0Trb *= 0.001;
    for k in 0..nb {
        FrcS0B[k] *= 0.001;
        MomH0B[k] *= 0.001;
    }

    // Wind and tail fin.
    if let Some(w) = oi.HHWndVec {
        out.set("WindVxi", w[0]);
        out.set("WindVyi", w[1]);
        out.set("WindVzi", w[2]);
        out.set("TotWindV", (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt());
        let hor = (w[0] * w[0] + w[1] * w[1]).sqrt();
        out.set("HorWindV", hor);
        out.set("HorWndDir", w[1].atan2(w[0]) * R2D);
        out.set("VerWndDir", w[2].atan2(hor) * R2D);
        out.set("TFinAlpha", oi.TFinAOA * R2D);
        out.set("TFinCLift", oi.TFinCL);
        out.set("TFinCDrag", oi.TFinCD);
        out.set("TFinDnPrs", oi.TFinQ);
        out.set("TFinCPFx", oi.TFinKFx * 0.001);
        out.set("TFinCPFy", oi.TFinKFy * 0.001);
    }

    // Blade motions.
    for k in 0..nb {
        let bk = &r.blade[k];
        let (i1, i2, i3) = (cs.i1[k], cs.i2[k], cs.i3[k]);
        let (j1, j2, j3) = (cs.j1[k], cs.j2[k], cs.j3[k]);
        let rSTipPSTip = bk[tip].rS0S - j3 * p.BldFlexL;
        let rOSTip = bk[tip].rS - r.rO;
        let xn = rOSTip.dot(&d1);
        let yn = -rOSTip.dot(&d3);
        let zn = rOSTip.dot(&d2);
        out.set(bl!("TipDxc", k), rSTipPSTip.dot(&i1));
        out.set(bl!("TipDyc", k), rSTipPSTip.dot(&i2));
        out.set(bl!("TipDzc", k), rSTipPSTip.dot(&i3));
        out.set(bl!("TipDxb", k), rSTipPSTip.dot(&j1));
        out.set(bl!("TipDyb", k), rSTipPSTip.dot(&j2));
        let nl = &cs.nodes[k][tip - 1];
        out.set(bl!("TipALxb", k), LinAccES[k][tip].dot(&nl.n1));
        out.set(bl!("TipALyb", k), LinAccES[k][tip].dot(&nl.n2));
        out.set(bl!("TipALzb", k), LinAccES[k][tip].dot(&nl.n3));
        out.set(bl!("TipRDxb", k), bk[tip].AngPosHM.dot(&j1) * R2D);
        out.set(bl!("TipRDyb", k), bk[tip].AngPosHM.dot(&j2) * R2D);
        let clr = if zn > 0.0 { (xn * xn + yn * yn + zn * zn).sqrt() } else { (xn * xn + yn * yn).sqrt() };
        out.set(bl!("TipClrnc", k), clr);
        for (gi, &gn) in op.BldGagNd.iter().enumerate().take(9) {
            let n = &cs.nodes[k][gn];
            let a = LinAccES[k][gn];
            match k {
                0 => {
                    out.set(gage!("Spn", "ALxb1", gi), a.dot(&n.n1));
                    out.set(gage!("Spn", "ALyb1", gi), a.dot(&n.n2));
                    out.set(gage!("Spn", "ALzb1", gi), a.dot(&n.n3));
                }
                1 => {
                    out.set(gage!("Spn", "ALxb2", gi), a.dot(&n.n1));
                    out.set(gage!("Spn", "ALyb2", gi), a.dot(&n.n2));
                    out.set(gage!("Spn", "ALzb2", gi), a.dot(&n.n3));
                }
                _ => {
                    out.set(gage!("Spn", "ALxb3", gi), a.dot(&n.n1));
                    out.set(gage!("Spn", "ALyb3", gi), a.dot(&n.n2));
                    out.set(gage!("Spn", "ALzb3", gi), a.dot(&n.n3));
                }
            }
        }
        out.set(bl!("PtchPMzc", k), r.inputs.BlPitch[k] * R2D);
    }
    if nb == 2 {
        out.set("TeetPya", QT[di.DOF_Teet] * R2D);
        out.set("TeetVya", QDT[di.DOF_Teet] * R2D);
        out.set("TeetAya", QD2T[di.DOF_Teet] * R2D);
    }

    // Shaft motions.
    let fmod = |x: f64| x - 360.0 * (x / 360.0).trunc();
    out.set("LSSTipPxa", fmod((QT[DOF_GeAz] + QT[DOF_DrTr]) * R2D + op.AzimB1Up + 90.0));
    out.set("LSSGagPxa", fmod(QT[DOF_GeAz] * R2D + op.AzimB1Up + 90.0));
    out.set("LSSTipVxa", (QDT[DOF_GeAz] + QDT[DOF_DrTr]) * RPS2RPM);
    out.set("LSSTipAxa", (QD2T[DOF_GeAz] + QD2T[DOF_DrTr]) * R2D);
    out.set("LSSGagVxa", QDT[DOF_GeAz] * RPS2RPM);
    out.set("LSSGagAxa", QD2T[DOF_GeAz] * R2D);
    out.set("HSShftV", p.GBRatio * out.val("LSSGagVxa"));
    out.set("HSShftA", p.GBRatio * out.val("LSSGagAxa"));
    let wvx = out.val("WindVxi");
    if wvx != 0.0 {
        out.set("TipSpdRat", (QDT[DOF_GeAz] + QDT[DOF_DrTr]) * op.AvgNrmTpRd / wvx);
    }

    // Nacelle IMU.
    out.set("NcIMUTVxs", r.LinVelEIMU.dot(&c1));
    out.set("NcIMUTVys", -r.LinVelEIMU.dot(&c3));
    out.set("NcIMUTVzs", r.LinVelEIMU.dot(&c2));
    out.set("NcIMUTAxs", LinAccEIMU.dot(&c1));
    out.set("NcIMUTAys", -LinAccEIMU.dot(&c3));
    out.set("NcIMUTAzs", LinAccEIMU.dot(&c2));
    out.set("NcIMURVxs", r.AngVelER.dot(&c1) * R2D);
    out.set("NcIMURVys", -r.AngVelER.dot(&c3) * R2D);
    out.set("NcIMURVzs", r.AngVelER.dot(&c2) * R2D);
    out.set("NcIMURAxs", AngAccER.dot(&c1) * R2D);
    out.set("NcIMURAys", -AngAccER.dot(&c3) * R2D);
    out.set("NcIMURAzs", AngAccER.dot(&c2) * R2D);

    // Furl and yaw.
    out.set("RotFurlP", QT[DOF_RFrl] * R2D);
    out.set("RotFurlV", QDT[DOF_RFrl] * R2D);
    out.set("RotFurlA", QD2T[DOF_RFrl] * R2D);
    out.set("TailFurlP", QT[DOF_TFrl] * R2D);
    out.set("TailFurlV", QDT[DOF_TFrl] * R2D);
    out.set("TailFurlA", QD2T[DOF_TFrl] * R2D);
    out.set("YawPzn", QT[DOF_Yaw] * R2D);
    out.set("YawVzn", QDT[DOF_Yaw] * R2D);
    out.set("YawAzn", QD2T[DOF_Yaw] * R2D);

    // Tower top.
    let rOPO = r.rT0O - a2 * op.TwrFlexL;
    out.set("YawBrTDxp", rOPO.dot(&b1));
    out.set("YawBrTDyp", -rOPO.dot(&b3));
    out.set("YawBrTDzp", rOPO.dot(&b2));
    out.set("YawBrTDxt", rOPO.dot(&a1));
    out.set("YawBrTDyt", -rOPO.dot(&a3));
    out.set("YawBrTDzt", rOPO.dot(&a2));
    out.set("YawBrTAxp", LinAccEO.dot(&b1));
    out.set("YawBrTAyp", -LinAccEO.dot(&b3));
    out.set("YawBrTAzp", LinAccEO.dot(&b2));
    out.set("YawBrRDxt", r.AngPosXB.dot(&a1) * R2D);
    out.set("YawBrRDyt", -r.AngPosXB.dot(&a3) * R2D);
    out.set("YawBrRDzt", r.AngPosXB.dot(&a2) * R2D);
    out.set("YawBrRVxp", r.AngVelEB.dot(&b1) * R2D);
    out.set("YawBrRVyp", -r.AngVelEB.dot(&b3) * R2D);
    out.set("YawBrRVzp", r.AngVelEB.dot(&b2) * R2D);
    out.set("YawBrRAxp", AngAccEB.dot(&b1) * R2D);
    out.set("YawBrRAyp", -AngAccEB.dot(&b3) * R2D);
    out.set("YawBrRAzp", AngAccEB.dot(&b2) * R2D);

    // Tower gages.
    for (gi, &gn) in op.TwrGagNd.iter().enumerate().take(9) {
        let a = LinAccET[gn];
        out.set(gage!("TwHt", "ALxt", gi), a.dot(&cs.t1[gn]));
        out.set(gage!("TwHt", "ALyt", gi), -a.dot(&cs.t3[gn]));
        out.set(gage!("TwHt", "ALzt", gi), a.dot(&cs.t2[gn]));
    }

    // Platform motions.
    out.set("PtfmTDxt", r.rZ.dot(&a1));
    out.set("PtfmTDyt", -r.rZ.dot(&a3));
    out.set("PtfmTDzt", r.rZ.dot(&a2));
    out.set("PtfmTDxi", QT[DOF_Sg]);
    out.set("PtfmTDyi", QT[DOF_Sw]);
    out.set("PtfmTDzi", QT[DOF_Hv]);
    out.set("PtfmTVxt", r.LinVelEZ.dot(&a1));
    out.set("PtfmTVyt", -r.LinVelEZ.dot(&a3));
    out.set("PtfmTVzt", r.LinVelEZ.dot(&a2));
    out.set("PtfmTVxi", QDT[DOF_Sg]);
    out.set("PtfmTVyi", QDT[DOF_Sw]);
    out.set("PtfmTVzi", QDT[DOF_Hv]);
    out.set("PtfmTAxt", LinAccEZ.dot(&a1));
    out.set("PtfmTAyt", -LinAccEZ.dot(&a3));
    out.set("PtfmTAzt", LinAccEZ.dot(&a2));
    out.set("PtfmTAxi", QD2T[DOF_Sg]);
    out.set("PtfmTAyi", QD2T[DOF_Sw]);
    out.set("PtfmTAzi", QD2T[DOF_Hv]);
    out.set("PtfmRDxi", QT[DOF_R] * R2D);
    out.set("PtfmRDyi", QT[DOF_P] * R2D);
    out.set("PtfmRDzi", QT[DOF_Y] * R2D);
    out.set("PtfmRVxt", r.AngVelEX.dot(&a1) * R2D);
    out.set("PtfmRVyt", -r.AngVelEX.dot(&a3) * R2D);
    out.set("PtfmRVzt", r.AngVelEX.dot(&a2) * R2D);
    out.set("PtfmRVxi", QDT[DOF_R] * R2D);
    out.set("PtfmRVyi", QDT[DOF_P] * R2D);
    out.set("PtfmRVzi", QDT[DOF_Y] * R2D);
    out.set("PtfmRAxt", AngAccEX.dot(&a1) * R2D);
    out.set("PtfmRAyt", -AngAccEX.dot(&a3) * R2D);
    out.set("PtfmRAzt", AngAccEX.dot(&a2) * R2D);
    out.set("PtfmRAxi", QD2T[DOF_R] * R2D);
    out.set("PtfmRAyi", QD2T[DOF_P] * R2D);
    out.set("PtfmRAzi", QD2T[DOF_Y] * R2D);
    if oi.HHWndVec.is_some() {
        let e = out.val("HorWndDir") - out.val("YawPzn") - out.val("YawBrRDzt") - out.val("PtfmRDzi");
        out.set("NacYawErr", e);
    }

    // Blade root and span loads.
    for k in 0..nb {
        let bp = &p.blades[k];
        let (i1, i2, i3) = (cs.i1[k], cs.i2[k], cs.i3[k]);
        let (j1, j2, j3) = (cs.j1[k], cs.j2[k], cs.j3[k]);
        out.set(bl!("RootFxc", k), FrcS0B[k].dot(&i1));
        out.set(bl!("RootFyc", k), FrcS0B[k].dot(&i2));
        out.set(bl!("RootFzc", k), FrcS0B[k].dot(&i3));
        out.set(bl!("RootFxb", k), FrcS0B[k].dot(&j1));
        out.set(bl!("RootFyb", k), FrcS0B[k].dot(&j2));
        out.set(bl!("RootMxc", k), MomH0B[k].dot(&i1));
        out.set(bl!("RootMyc", k), MomH0B[k].dot(&i2));
        out.set(bl!("RootMzc", k), MomH0B[k].dot(&i3));
        out.set(bl!("RootMxb", k), MomH0B[k].dot(&j1));
        out.set(bl!("RootMyb", k), MomH0B[k].dot(&j2));
        let bk = &r.blade[k];
        for (gi, &gn) in op.BldGagNd.iter().enumerate().take(9) {
            let r0 = bk[gn].rS0S;
            let mut m = (bk[tip].rS0S - r0).cross(&(r.FSTipDrag[k] - (z2 * g + LinAccES[k][tip]) * bp.TipMass));
            for j in (gn + 1)..p.BldNodes {
                let t = (bk[j].rS0S - r0).cross(&(r.FSAero[k][j] - (z2 * g + LinAccES[k][j]) * bp.MassB[j]));
                m += (t + r.MMAero[k][j]) * p.DRNodes[j];
            }
            let t = (j3 * (0.25 * p.DRNodes[gn])).cross(&(r.FSAero[k][gn] - (z2 * g + LinAccES[k][gn]) * bp.MassB[gn]));
            m += (t + r.MMAero[k][gn]) * (0.5 * p.DRNodes[gn]);
            m *= 0.001;
            let n = &cs.nodes[k][gn];
            let (x, y, z) = (m.dot(&n.n1), m.dot(&n.n2), m.dot(&n.n3));
            match k {
                0 => {
                    out.set(gage!("Spn", "MLxb1", gi), x);
                    out.set(gage!("Spn", "MLyb1", gi), y);
                    out.set(gage!("Spn", "MLzb1", gi), z);
                }
                1 => {
                    out.set(gage!("Spn", "MLxb2", gi), x);
                    out.set(gage!("Spn", "MLyb2", gi), y);
                    out.set(gage!("Spn", "MLzb2", gi), z);
                }
                _ => {
                    out.set(gage!("Spn", "MLxb3", gi), x);
                    out.set(gage!("Spn", "MLyb3", gi), y);
                    out.set(gage!("Spn", "MLzb3", gi), z);
                }
            }
        }
    }

    // Shaft loads and rotor performance.
    let com_denom = 0.5 * p.AirDens * op.ProjArea * wvx * wvx;
    out.set("LSShftFxa", FrcPRot.dot(&e1));
    out.set("LSShftFya", FrcPRot.dot(&e2));
    out.set("LSShftFza", FrcPRot.dot(&e3));
    out.set("LSShftFys", -FrcPRot.dot(&c3));
    out.set("LSShftFzs", FrcPRot.dot(&c2));
    out.set("LSShftMxa", MomLPRot.dot(&e1));
    out.set("LSSTipMya", MomLPRot.dot(&e2));
    out.set("LSSTipMza", MomLPRot.dot(&e3));
    out.set("LSSTipMys", -MomLPRot.dot(&c3));
    out.set("LSSTipMzs", MomLPRot.dot(&c2));
    let fxa = out.val("LSShftFxa");
    if fxa != 0.0 {
        let ys = -out.val("LSSTipMzs") / fxa;
        let zs = out.val("LSSTipMys") / fxa;
        out.set("CThrstAzm", fmod((-zs).atan2(-ys) * R2D + 360.0 + op.AzimB1Up + 90.0));
        out.set("CThrstRad", ((ys * ys + zs * zs).sqrt() / op.AvgNrmTpRd).min(1.0));
    }
    let mxa = out.val("LSShftMxa");
    out.set("RotPwr", (QDT[DOF_GeAz] + QDT[DOF_DrTr]) * mxa);
    if com_denom != 0.0 {
        out.set("RotCq", 1000.0 * mxa / (com_denom * op.TipRad));
        out.set("RotCp", 1000.0 * out.val("RotPwr") / (com_denom * wvx));
        out.set("RotCt", 1000.0 * fxa / com_denom);
    }
    out.set("LSSGagMya", out.val("LSSTipMya") + op.ShftGagL * out.val("LSShftFza"));
    out.set("LSSGagMza", out.val("LSSTipMza") - op.ShftGagL * out.val("LSShftFya"));
    out.set("LSSGagMys", out.val("LSSTipMys") + op.ShftGagL * out.val("LSShftFzs"));
    out.set("LSSGagMzs", out.val("LSSTipMzs") - op.ShftGagL * out.val("LSShftFys"));
    out.set("HSShftTq", mxa * r.GBoxEffFac / p.GBRatio);
    out.set("HSShftPwr", out.val("HSShftTq") * p.GBRatio * QDT[DOF_GeAz]);
    out.set("HSSBrTq", 0.001 * oi.HSSBrTrq);
    out.set("GenTq", 0.001 * oi.GenTrq);
    out.set("GenPwr", 0.001 * oi.ElecPwr);
    if com_denom != 0.0 {
        out.set("HSShftCq", 1000.0 * out.val("HSShftTq") / (com_denom * op.TipRad));
        out.set("HSShftCp", 1000.0 * out.val("HSShftPwr") / (com_denom * wvx));
        out.set("GenCq", 1000.0 * out.val("GenTq") / (com_denom * op.TipRad));
        out.set("GenCp", 1000.0 * out.val("GenPwr") / (com_denom * wvx));
    }
    out.set("RFrlBrM", MomNGnRt.dot(&cs.rfa));
    out.set("TFrlBrM", MomNTail.dot(&cs.tfa));

    // Yaw bearing and tower base.
    out.set("YawBrFxn", FrcONcRt.dot(&d1));
    out.set("YawBrFyn", -FrcONcRt.dot(&d3));
    out.set("YawBrFzn", FrcONcRt.dot(&d2));
    out.set("YawBrFxp", FrcONcRt.dot(&b1));
    out.set("YawBrFyp", -FrcONcRt.dot(&b3));
    out.set("YawBrMxn", MomBNcRt.dot(&d1));
    out.set("YawBrMyn", -MomBNcRt.dot(&d3));
    out.set("YawBrMzn", MomBNcRt.dot(&d2));
    out.set("YawBrMxp", MomBNcRt.dot(&b1));
    out.set("YawBrMyp", -MomBNcRt.dot(&b3));
    out.set("TwrBsFxt", FrcT0Trb.dot(&a1));
    out.set("TwrBsFyt", -FrcT0Trb.dot(&a3));
    out.set("TwrBsFzt", FrcT0Trb.dot(&a2));
    out.set("TwrBsMxt", MomX0Trb.dot(&a1));
    out.set("TwrBsMyt", -MomX0Trb.dot(&a3));
    out.set("TwrBsMzt", MomX0Trb.dot(&a2));

    // Tower gage loads (tower aerodynamic and hydrodynamic loads are zero in FAST v7 on land).
    let FrcONcRtN = FrcONcRt * 1000.0;
    let MomBNcRtN = MomBNcRt * 1000.0;
    for (gi, &gn) in op.TwrGagNd.iter().enumerate().take(9) {
        let r0 = r.tower[gn].rZT;
        let mut m = (r.rZO - r0).cross(&(FrcONcRtN - (z2 * g + LinAccEO) * p.YawBrMass)) + MomBNcRtN;
        for j in (gn + 1)..p.TwrNodes {
            let t = (r.tower[j].rZT - r0).cross(&(-(z2 * g + LinAccET[j]) * p.MassT[j]));
            m += t * p.DHNodes[j];
        }
        let t = (a2 * (0.25 * p.DHNodes[gn])).cross(&(-(z2 * g + LinAccET[gn]) * p.MassT[gn]));
        m += t * (0.5 * p.DHNodes[gn]);
        m *= 0.001;
        out.set(gage!("TwHt", "MLxt", gi), m.dot(&cs.t1[gn]));
        out.set(gage!("TwHt", "MLyt", gi), -m.dot(&cs.t3[gn]));
        out.set(gage!("TwHt", "MLzt", gi), m.dot(&cs.t2[gn]));
    }
    // Platform loads (PtfmFxt ...) stay zero: no platform loading without PtfmModel 2/3.
    let _ = (z1, z3);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn aliases_and_signs_resolve() {
        let (n, u, s) = select("RootMOoP1").unwrap();
        assert_eq!((n, u, s.sign), ("RootMyc1", "(kN\u{b7}m)", 1.0));
        let (n, _, s) = select("-TipDxc2").unwrap();
        assert_eq!((n, s.sign), ("TipDxc2", -1.0));
        let (n, _, _) = select("oopdefl1").unwrap();
        assert_eq!(n, "TipDxc1");
        assert!(select("NoSuchChannel").is_none());
    }

    #[test]
    fn channel_table_is_consistent() {
        let outs = AllOuts::new();
        assert_eq!(CHANNELS.len(), 533);
        assert_eq!(outs.index.len(), CHANNELS.len(), "primary names are unique");
        for c in CHANNELS {
            assert!(c.1.contains(&c.0.to_ascii_uppercase().as_str()), "{} selects itself", c.0);
        }
    }

    fn loaded_turbine(nb: usize) -> StructParams {
        let mut p = StructParams::blank(nb, 5, 6);
        p.RefTwrHt = 30.0;
        p.HubRad = 1.0;
        p.BldFlexL = 10.0;
        p.OverHang = -2.0;
        p.NacMass = 2000.0;
        p.HubMass = 500.0;
        p.YawBrMass = 100.0;
        p.GBRatio = 30.0;
        for j in 0..6 {
            p.HNodes[j] = 2.5 + 5.0 * j as f64;
            p.DHNodes[j] = 5.0;
            p.MassT[j] = 200.0;
        }
        for j in 0..5 {
            p.RNodes[j] = 1.0 + 2.0 * j as f64;
            p.DRNodes[j] = 2.0;
        }
        for b in p.blades.iter_mut() {
            b.TipMass = 3.0;
            for j in 0..5 {
                b.MassB[j] = 20.0;
            }
        }
        p
    }

    #[test]
    fn every_channel_written_exists_and_weight_reaches_the_tower_base() {
        for nb in [2, 3] {
            let p = loaded_turbine(nb);
            p.validate().unwrap();
            let mut r = RtHS::new(&p);
            let mut dofs = Dofs::default();
            let q = [0.0; MAXDOF];
            let mut qd = [0.0; MAXDOF];
            qd[DOF_GeAz] = 2.0;
            r.evaluate(&p, &mut dofs, 0.0, &q, &qd, &mut crate::structure::NoForcing).unwrap();
            let op = OutputParams {
                TwrFlexL: 30.0,
                AvgNrmTpRd: 11.0,
                ProjArea: std::f64::consts::PI * 121.0,
                TipRad: 11.0,
                BldGagNd: (0..5).collect(),
                TwrGagNd: (0..6).collect(),
                ..Default::default()
            };
            let oi = OutputInputs { HHWndVec: Some([8.0, 0.0, 0.0]), ..Default::default() };
            let mut out = AllOuts::new();
            // Debug builds assert that every name set is a FAST channel.
            calc_outs(&mut out, 1.0, &p, &op, &r, &q, &qd, &oi);
            let m_total = p.NacMass + p.HubMass + p.YawBrMass + 6.0 * 1000.0 + nb as f64 * (3.0 + 5.0 * 40.0);
            let fz = out.get("TwrBsFzt").unwrap();
            assert!((fz + m_total * p.Gravity / 1000.0).abs() < 1e-9, "{fz} vs {}", -m_total * p.Gravity / 1000.0);
            assert!((out.get("LSSTipVxa").unwrap() - 2.0 * RPS2RPM).abs() < 1e-12);
            assert!((out.get("HSShftV").unwrap() - 60.0 * RPS2RPM).abs() < 1e-9);
            // The centrifugal root force of a spinning blade points outward along i3.
            let fc: f64 = 2.0f64 * 2.0 * (3.0 * 11.0 + (0..5).map(|j| 40.0 * (2.0 + 2.0 * j as f64)).sum::<f64>()) / 1000.0;
            let fzc = out.get("RootFzc1").unwrap();
            let grav = (3.0 + 200.0) * p.Gravity / 1000.0;
            assert!((fzc - fc).abs() <= grav + 1e-9, "RootFzc1 {fzc} vs centrifugal {fc}");
        }
    }
}
