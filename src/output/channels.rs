//! FAST v7's output-channel catalogue and OutList resolution (`ChckOutLst`, FAST_IO.f90).
//!
//! Every quantity FAST v7.00.01a can write to the `.out` file is one [`Channel`]; its
//! discriminant is FAST's `AllOuts` index (the named parameters of module `Output` in
//! FAST_Mods.f90, `Time = 0` to `Wave9Azi = 533`, then CurveFAST's blade torsion DOF
//! `Q_BT1`, `QD_BT1`, `QD2_BT1`, ... `QD2_BT3` = 534-542). Each channel carries the units string that
//! ChckOutLst writes into the header, the aliases ChckOutLst accepts for it (upper case, as its
//! `SELECT CASE` spells them) and the rule by which ChckOutLst declares it invalid for a turbine
//! configuration.
//!
//! Primary names are FAST's parameter names (`LSSTipVxa`, `PtchPMzc1`, `HSShftV`); the familiar
//! spellings (`RotSpeed`, `BldPitch1`, `GenSpeed`) are aliases, also available as associated
//! constants (`Channel::RotSpeed == Channel::LSSTipVxa`). [`resolve`] turns a deck's OutList
//! into [`OutParam`]s; [`OutParam::value`] picks a channel's signed value out of FAST's
//! `AllOuts` array (see `output::calcouts`).
//!
//! Units use U+00B7 (`\u{B7}`, the middle dot of `kN·m`) as one char: files are latin-1, one
//! byte per char, so the `.out` writer turns it into the single byte 0xB7 FAST wrote.
//!
//! Invalid channels are not an error in FAST: the units become `INVALID` and `CalcOuts` leaves
//! the value at the zero it initialised `AllOuts` with. One channel differs (a slip in
//! ChckOutLst that a port must keep to reproduce FAST's headers): `Spn2ALzb3`, when invalid, has
//! its *name* replaced by `INVALID` and its units by `CHANNEL`.
//!
//! FAST v7's ChckOutLst tests only NumBl, NBlGages, NTwGages, CompAero, CompHydro, NWaveKin and
//! NumLines. Channels of absent features (furl, teeter on a three-blader aside, platform DOFs
//! switched off, ...) are valid and simply take the values CalcOuts computes (often zero).

use std::path::Path;

use crate::error::InputError;

/// FAST's `MaxOutPts`: the largest number of channels an OutList may name.
pub const MAX_OUT_PTS: usize = 200;

/// Length of FAST's `OutList` entries (`CHARACTER(10)`): longer names are cut to this length.
pub const OUT_NAME_LEN: usize = 10;

/// When ChckOutLst flags a channel invalid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// Always available.
    Always,
    /// Needs AeroDyn (`.NOT. CompAero`).
    Aero,
    /// Blade-3 quantity: invalid on a two-bladed rotor (`NumBl == 2`).
    Blade3,
    /// Teeter quantity: invalid on a three-bladed rotor (`NumBl == 3`).
    Teeter,
    /// Blade strain gage `n` of blade 1 or 2 (`NBlGages < n`).
    BlGage(u8),
    /// Blade strain gage `n` of blade 3 (`NumBl == 2 .OR. NBlGages < n`).
    Bl3Gage(u8),
    /// Tower strain gage `n` (`NTwGages < n`).
    TwGage(u8),
    /// Needs hydrodynamics (`.NOT. CompHydro`).
    Hydro,
    /// Wave kinematics at node `n` (`.NOT. CompHydro .OR. NWaveKin < n`).
    WaveKin(u8),
    /// Mooring line `n` (`.NOT. CompHydro .OR. NumLines < n`).
    MoorLine(u8),
}

impl Rule {
    /// True when ChckOutLst would write `INVALID` for a channel under this rule.
    pub fn invalid(self, spec: &OutChannelSpec) -> bool {
        match self {
            Rule::Always => false,
            Rule::Aero => !spec.CompAero,
            Rule::Blade3 => spec.NumBl == 2,
            Rule::Teeter => spec.NumBl == 3,
            Rule::BlGage(n) => spec.NBlGages < n as usize,
            Rule::Bl3Gage(n) => spec.NumBl == 2 || spec.NBlGages < n as usize,
            Rule::TwGage(n) => spec.NTwGages < n as usize,
            Rule::Hydro => !spec.CompHydro,
            Rule::WaveKin(n) => !spec.CompHydro || spec.NWaveKin < n as usize,
            Rule::MoorLine(n) => !spec.CompHydro || spec.NumLines < n as usize,
        }
    }
}

/// What ChckOutLst tests of the turbine configuration (FAST's variable names).
#[allow(non_snake_case)]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OutChannelSpec {
    /// Number of blades (2 or 3).
    pub NumBl: usize,
    /// Number of blade strain-gage nodes (0-9).
    pub NBlGages: usize,
    /// Number of tower strain-gage nodes (0-9).
    pub NTwGages: usize,
    /// AeroDyn loads computed (the primary file's `CompAero`).
    pub CompAero: bool,
    /// Hydrodynamic loads computed (FAST sets it from the platform/tower load models).
    pub CompHydro: bool,
    /// Number of wave-kinematics output nodes.
    pub NWaveKin: usize,
    /// Number of mooring lines.
    pub NumLines: usize,
}

impl Default for OutChannelSpec {
    /// A three-bladed land turbine with aerodynamics, no strain gages.
    fn default() -> Self {
        OutChannelSpec {
            NumBl: 3,
            NBlGages: 0,
            NTwGages: 0,
            CompAero: true,
            CompHydro: false,
            NWaveKin: 0,
            NumLines: 0,
        }
    }
}

/// Static facts about one channel.
#[derive(Debug, Clone, Copy)]
pub struct ChannelInfo {
    pub channel: Channel,
    /// FAST's primary name (as OutList.txt spells it).
    pub name: &'static str,
    /// Units as ChckOutLst writes them.
    pub units: &'static str,
    pub rule: Rule,
    /// Other names ChckOutLst accepts, upper case.
    pub aliases: &'static [&'static str],
}

macro_rules! channel_table {
    ($( $var:ident = $idx:literal, $units:literal, $rule:expr, [$($alias:literal),*]; )*) => {
        /// One FAST v7 output quantity; the discriminant is FAST's `AllOuts` index.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        #[repr(u16)]
        #[allow(non_camel_case_types)]
        pub enum Channel {
            $( $var = $idx, )*
        }

        /// The catalogue, in `AllOuts` order (entry `i` is the channel with index `i`).
        pub const CATALOGUE: &[ChannelInfo] = &[
            $( ChannelInfo {
                channel: Channel::$var,
                name: stringify!($var),
                units: $units,
                rule: { use Rule::*; $rule },
                aliases: &[$($alias),*],
            }, )*
        ];
    };
}

channel_table! {
    Time = 0, "(sec)", Always, [];
    TipDxc1 = 1, "(m)", Always, ["OOPDEFL1"];
    TipDyc1 = 2, "(m)", Always, ["IPDEFL1"];
    TipDzc1 = 3, "(m)", Always, ["TIPDZB1"];
    TipDxb1 = 4, "(m)", Always, [];
    TipDyb1 = 5, "(m)", Always, [];
    TipALxb1 = 6, "(m/sec^2)", Always, [];
    TipALyb1 = 7, "(m/sec^2)", Always, [];
    TipALzb1 = 8, "(m/sec^2)", Always, [];
    TipRDxb1 = 9, "(deg)", Always, ["ROLLDEFL1"];
    TipRDyb1 = 10, "(deg)", Always, ["PTCHDEFL1"];
    TipRDzc1 = 11, "(deg)", Always, ["TIPRDZB1", "TWSTDEFL1"];
    TipClrnc1 = 12, "(m)", Always, ["TWRCLRNC1", "TIP2TWR1"];
    Spn1ALxb1 = 13, "(m/sec^2)", BlGage(1), [];
    Spn1ALyb1 = 14, "(m/sec^2)", BlGage(1), [];
    Spn1ALzb1 = 15, "(m/sec^2)", BlGage(1), [];
    Spn2ALxb1 = 16, "(m/sec^2)", BlGage(2), [];
    Spn2ALyb1 = 17, "(m/sec^2)", BlGage(2), [];
    Spn2ALzb1 = 18, "(m/sec^2)", BlGage(2), [];
    Spn3ALxb1 = 19, "(m/sec^2)", BlGage(3), [];
    Spn3ALyb1 = 20, "(m/sec^2)", BlGage(3), [];
    Spn3ALzb1 = 21, "(m/sec^2)", BlGage(3), [];
    Spn4ALxb1 = 22, "(m/sec^2)", BlGage(4), [];
    Spn4ALyb1 = 23, "(m/sec^2)", BlGage(4), [];
    Spn4ALzb1 = 24, "(m/sec^2)", BlGage(4), [];
    Spn5ALxb1 = 25, "(m/sec^2)", BlGage(5), [];
    Spn5ALyb1 = 26, "(m/sec^2)", BlGage(5), [];
    Spn5ALzb1 = 27, "(m/sec^2)", BlGage(5), [];
    Spn6ALxb1 = 28, "(m/sec^2)", BlGage(6), [];
    Spn6ALyb1 = 29, "(m/sec^2)", BlGage(6), [];
    Spn6ALzb1 = 30, "(m/sec^2)", BlGage(6), [];
    Spn7ALxb1 = 31, "(m/sec^2)", BlGage(7), [];
    Spn7ALyb1 = 32, "(m/sec^2)", BlGage(7), [];
    Spn7ALzb1 = 33, "(m/sec^2)", BlGage(7), [];
    Spn8ALxb1 = 34, "(m/sec^2)", BlGage(8), [];
    Spn8ALyb1 = 35, "(m/sec^2)", BlGage(8), [];
    Spn8ALzb1 = 36, "(m/sec^2)", BlGage(8), [];
    Spn9ALxb1 = 37, "(m/sec^2)", BlGage(9), [];
    Spn9ALyb1 = 38, "(m/sec^2)", BlGage(9), [];
    Spn9ALzb1 = 39, "(m/sec^2)", BlGage(9), [];
    TipDxc2 = 40, "(m)", Always, ["OOPDEFL2"];
    TipDyc2 = 41, "(m)", Always, ["IPDEFL2"];
    TipDzc2 = 42, "(m)", Always, ["TIPDZB2"];
    TipDxb2 = 43, "(m)", Always, [];
    TipDyb2 = 44, "(m)", Always, [];
    TipALxb2 = 45, "(m/sec^2)", Always, [];
    TipALyb2 = 46, "(m/sec^2)", Always, [];
    TipALzb2 = 47, "(m/sec^2)", Always, [];
    TipRDxb2 = 48, "(deg)", Always, ["ROLLDEFL2"];
    TipRDyb2 = 49, "(deg)", Always, ["PTCHDEFL2"];
    TipRDzc2 = 50, "(deg)", Always, ["TIPRDZB2", "TWSTDEFL2"];
    TipClrnc2 = 51, "(m)", Always, ["TWRCLRNC2", "TIP2TWR2"];
    Spn1ALxb2 = 52, "(m/sec^2)", BlGage(1), [];
    Spn1ALyb2 = 53, "(m/sec^2)", BlGage(1), [];
    Spn1ALzb2 = 54, "(m/sec^2)", BlGage(1), [];
    Spn2ALxb2 = 55, "(m/sec^2)", BlGage(2), [];
    Spn2ALyb2 = 56, "(m/sec^2)", BlGage(2), [];
    Spn2ALzb2 = 57, "(m/sec^2)", BlGage(2), [];
    Spn3ALxb2 = 58, "(m/sec^2)", BlGage(3), [];
    Spn3ALyb2 = 59, "(m/sec^2)", BlGage(3), [];
    Spn3ALzb2 = 60, "(m/sec^2)", BlGage(3), [];
    Spn4ALxb2 = 61, "(m/sec^2)", BlGage(4), [];
    Spn4ALyb2 = 62, "(m/sec^2)", BlGage(4), [];
    Spn4ALzb2 = 63, "(m/sec^2)", BlGage(4), [];
    Spn5ALxb2 = 64, "(m/sec^2)", BlGage(5), [];
    Spn5ALyb2 = 65, "(m/sec^2)", BlGage(5), [];
    Spn5ALzb2 = 66, "(m/sec^2)", BlGage(5), [];
    Spn6ALxb2 = 67, "(m/sec^2)", BlGage(6), [];
    Spn6ALyb2 = 68, "(m/sec^2)", BlGage(6), [];
    Spn6ALzb2 = 69, "(m/sec^2)", BlGage(6), [];
    Spn7ALxb2 = 70, "(m/sec^2)", BlGage(7), [];
    Spn7ALyb2 = 71, "(m/sec^2)", BlGage(7), [];
    Spn7ALzb2 = 72, "(m/sec^2)", BlGage(7), [];
    Spn8ALxb2 = 73, "(m/sec^2)", BlGage(8), [];
    Spn8ALyb2 = 74, "(m/sec^2)", BlGage(8), [];
    Spn8ALzb2 = 75, "(m/sec^2)", BlGage(8), [];
    Spn9ALxb2 = 76, "(m/sec^2)", BlGage(9), [];
    Spn9ALyb2 = 77, "(m/sec^2)", BlGage(9), [];
    Spn9ALzb2 = 78, "(m/sec^2)", BlGage(9), [];
    TipDxc3 = 79, "(m)", Blade3, ["OOPDEFL3"];
    TipDyc3 = 80, "(m)", Blade3, ["IPDEFL3"];
    TipDzc3 = 81, "(m)", Blade3, ["TIPDZB3"];
    TipDxb3 = 82, "(m)", Blade3, [];
    TipDyb3 = 83, "(m)", Blade3, [];
    TipALxb3 = 84, "(m/sec^2)", Blade3, [];
    TipALyb3 = 85, "(m/sec^2)", Blade3, [];
    TipALzb3 = 86, "(m/sec^2)", Blade3, [];
    TipRDxb3 = 87, "(deg)", Blade3, ["ROLLDEFL3"];
    TipRDyb3 = 88, "(deg)", Blade3, ["PTCHDEFL3"];
    TipRDzc3 = 89, "(deg)", Blade3, ["TIPRDZB3", "TWSTDEFL3"];
    TipClrnc3 = 90, "(m)", Blade3, ["TWRCLRNC3", "TIP2TWR3"];
    Spn1ALxb3 = 91, "(m/sec^2)", Bl3Gage(1), [];
    Spn1ALyb3 = 92, "(m/sec^2)", Bl3Gage(1), [];
    Spn1ALzb3 = 93, "(m/sec^2)", Bl3Gage(1), [];
    Spn2ALxb3 = 94, "(m/sec^2)", Bl3Gage(2), [];
    Spn2ALyb3 = 95, "(m/sec^2)", Bl3Gage(2), [];
    Spn2ALzb3 = 96, "(m/sec^2)", Bl3Gage(2), [];
    Spn3ALxb3 = 97, "(m/sec^2)", Bl3Gage(3), [];
    Spn3ALyb3 = 98, "(m/sec^2)", Bl3Gage(3), [];
    Spn3ALzb3 = 99, "(m/sec^2)", Bl3Gage(3), [];
    Spn4ALxb3 = 100, "(m/sec^2)", Bl3Gage(4), [];
    Spn4ALyb3 = 101, "(m/sec^2)", Bl3Gage(4), [];
    Spn4ALzb3 = 102, "(m/sec^2)", Bl3Gage(4), [];
    Spn5ALxb3 = 103, "(m/sec^2)", Bl3Gage(5), [];
    Spn5ALyb3 = 104, "(m/sec^2)", Bl3Gage(5), [];
    Spn5ALzb3 = 105, "(m/sec^2)", Bl3Gage(5), [];
    Spn6ALxb3 = 106, "(m/sec^2)", Bl3Gage(6), [];
    Spn6ALyb3 = 107, "(m/sec^2)", Bl3Gage(6), [];
    Spn6ALzb3 = 108, "(m/sec^2)", Bl3Gage(6), [];
    Spn7ALxb3 = 109, "(m/sec^2)", Bl3Gage(7), [];
    Spn7ALyb3 = 110, "(m/sec^2)", Bl3Gage(7), [];
    Spn7ALzb3 = 111, "(m/sec^2)", Bl3Gage(7), [];
    Spn8ALxb3 = 112, "(m/sec^2)", Bl3Gage(8), [];
    Spn8ALyb3 = 113, "(m/sec^2)", Bl3Gage(8), [];
    Spn8ALzb3 = 114, "(m/sec^2)", Bl3Gage(8), [];
    Spn9ALxb3 = 115, "(m/sec^2)", Bl3Gage(9), [];
    Spn9ALyb3 = 116, "(m/sec^2)", Bl3Gage(9), [];
    Spn9ALzb3 = 117, "(m/sec^2)", Bl3Gage(9), [];
    PtchPMzc1 = 118, "(deg)", Always, ["PTCHPMZB1", "BLDPITCH1", "BLPITCH1"];
    PtchPMzc2 = 119, "(deg)", Always, ["PTCHPMZB2", "BLDPITCH2", "BLPITCH2"];
    PtchPMzc3 = 120, "(deg)", Blade3, ["PTCHPMZB3", "BLDPITCH3", "BLPITCH3"];
    TeetPya = 121, "(deg)", Teeter, ["ROTTEETP", "TEETDEFL"];
    TeetVya = 122, "(deg/sec)", Teeter, ["ROTTEETV"];
    TeetAya = 123, "(deg/sec2)", Teeter, ["ROTTEETA"];
    LSSTipPxa = 124, "(deg)", Always, ["LSSTIPPXS", "LSSTIPP", "AZIMUTH"];
    LSSTipVxa = 125, "(rpm)", Always, ["LSSTIPVXS", "LSSTIPV", "ROTSPEED"];
    LSSTipAxa = 126, "(deg/sec2)", Always, ["LSSTIPAXS", "LSSTIPA", "ROTACCEL"];
    LSSGagPxa = 127, "(deg)", Always, ["LSSGAGPXS", "LSSGAGP"];
    LSSGagVxa = 128, "(rpm)", Always, ["LSSGAGVXS", "LSSGAGV"];
    LSSGagAxa = 129, "(deg/sec2)", Always, ["LSSGAGAXS", "LSSGAGA"];
    HSShftV = 130, "(rpm)", Always, ["GENSPEED"];
    HSShftA = 131, "(deg/sec2)", Always, ["GENACCEL"];
    TipSpdRat = 132, "(-)", Aero, ["TSR"];
    NcIMUTVxs = 133, "(m/sec)", Always, [];
    NcIMUTVys = 134, "(m/sec)", Always, [];
    NcIMUTVzs = 135, "(m/sec)", Always, [];
    NcIMUTAxs = 136, "(m/sec^2)", Always, [];
    NcIMUTAys = 137, "(m/sec^2)", Always, [];
    NcIMUTAzs = 138, "(m/sec^2)", Always, [];
    NcIMURVxs = 139, "(deg/sec)", Always, [];
    NcIMURVys = 140, "(deg/sec)", Always, [];
    NcIMURVzs = 141, "(deg/sec)", Always, [];
    NcIMURAxs = 142, "(deg/sec2)", Always, [];
    NcIMURAys = 143, "(deg/sec2)", Always, [];
    NcIMURAzs = 144, "(deg/sec2)", Always, [];
    RotFurlP = 145, "(deg)", Always, ["ROTFURL"];
    RotFurlV = 146, "(deg/sec)", Always, [];
    RotFurlA = 147, "(deg/sec2)", Always, [];
    YawPzn = 148, "(deg)", Always, ["YAWPZP", "NACYAWP", "NACYAW", "YAWPOS"];
    YawVzn = 149, "(deg/sec)", Always, ["YAWVZP", "NACYAWV", "YAWRATE"];
    YawAzn = 150, "(deg/sec2)", Always, ["YAWAZP", "NACYAWA", "YAWACCEL"];
    NacYawErr = 151, "(deg)", Aero, [];
    YawBrTDxp = 152, "(m)", Always, [];
    YawBrTDyp = 153, "(m)", Always, [];
    YawBrTDzp = 154, "(m)", Always, [];
    YawBrTDxt = 155, "(m)", Always, ["TTDSPFA"];
    YawBrTDyt = 156, "(m)", Always, ["TTDSPSS"];
    YawBrTDzt = 157, "(m)", Always, ["TTDSPAX"];
    YawBrTAxp = 158, "(m/sec^2)", Always, [];
    YawBrTAyp = 159, "(m/sec^2)", Always, [];
    YawBrTAzp = 160, "(m/sec^2)", Always, [];
    YawBrRDxt = 161, "(deg)", Always, ["TTDSPROLL"];
    YawBrRDyt = 162, "(deg)", Always, ["TTDSPPTCH"];
    YawBrRDzt = 163, "(deg)", Always, ["TTDSPTWST"];
    YawBrRVxp = 164, "(deg/sec)", Always, [];
    YawBrRVyp = 165, "(deg/sec)", Always, [];
    YawBrRVzp = 166, "(deg/sec)", Always, [];
    YawBrRAxp = 167, "(deg/sec2)", Always, [];
    YawBrRAyp = 168, "(deg/sec2)", Always, [];
    YawBrRAzp = 169, "(deg/sec2)", Always, [];
    TailFurlP = 170, "(deg)", Always, ["TAILFURL"];
    TailFurlV = 171, "(deg/sec)", Always, [];
    TailFurlA = 172, "(deg/sec2)", Always, [];
    TwHt1ALxt = 173, "(m/sec^2)", TwGage(1), [];
    TwHt1ALyt = 174, "(m/sec^2)", TwGage(1), [];
    TwHt1ALzt = 175, "(m/sec^2)", TwGage(1), [];
    TwHt2ALxt = 176, "(m/sec^2)", TwGage(2), [];
    TwHt2ALyt = 177, "(m/sec^2)", TwGage(2), [];
    TwHt2ALzt = 178, "(m/sec^2)", TwGage(2), [];
    TwHt3ALxt = 179, "(m/sec^2)", TwGage(3), [];
    TwHt3ALyt = 180, "(m/sec^2)", TwGage(3), [];
    TwHt3ALzt = 181, "(m/sec^2)", TwGage(3), [];
    TwHt4ALxt = 182, "(m/sec^2)", TwGage(4), [];
    TwHt4ALyt = 183, "(m/sec^2)", TwGage(4), [];
    TwHt4ALzt = 184, "(m/sec^2)", TwGage(4), [];
    TwHt5ALxt = 185, "(m/sec^2)", TwGage(5), [];
    TwHt5ALyt = 186, "(m/sec^2)", TwGage(5), [];
    TwHt5ALzt = 187, "(m/sec^2)", TwGage(5), [];
    TwHt6ALxt = 188, "(m/sec^2)", TwGage(6), [];
    TwHt6ALyt = 189, "(m/sec^2)", TwGage(6), [];
    TwHt6ALzt = 190, "(m/sec^2)", TwGage(6), [];
    TwHt7ALxt = 191, "(m/sec^2)", TwGage(7), [];
    TwHt7ALyt = 192, "(m/sec^2)", TwGage(7), [];
    TwHt7ALzt = 193, "(m/sec^2)", TwGage(7), [];
    TwHt8ALxt = 194, "(m/sec^2)", TwGage(8), [];
    TwHt8ALyt = 195, "(m/sec^2)", TwGage(8), [];
    TwHt8ALzt = 196, "(m/sec^2)", TwGage(8), [];
    TwHt9ALxt = 197, "(m/sec^2)", TwGage(9), [];
    TwHt9ALyt = 198, "(m/sec^2)", TwGage(9), [];
    TwHt9ALzt = 199, "(m/sec^2)", TwGage(9), [];
    PtfmTDxt = 200, "(m)", Always, [];
    PtfmTDyt = 201, "(m)", Always, [];
    PtfmTDzt = 202, "(m)", Always, [];
    PtfmTDxi = 203, "(m)", Always, ["PTFMSURGE"];
    PtfmTDyi = 204, "(m)", Always, ["PTFMSWAY"];
    PtfmTDzi = 205, "(m)", Always, ["PTFMHEAVE"];
    PtfmTVxt = 206, "(m/sec)", Always, [];
    PtfmTVyt = 207, "(m/sec)", Always, [];
    PtfmTVzt = 208, "(m/sec)", Always, [];
    PtfmTVxi = 209, "(m/sec)", Always, [];
    PtfmTVyi = 210, "(m/sec)", Always, [];
    PtfmTVzi = 211, "(m/sec)", Always, [];
    PtfmTAxt = 212, "(m/sec^2)", Always, [];
    PtfmTAyt = 213, "(m/sec^2)", Always, [];
    PtfmTAzt = 214, "(m/sec^2)", Always, [];
    PtfmTAxi = 215, "(m/sec^2)", Always, [];
    PtfmTAyi = 216, "(m/sec^2)", Always, [];
    PtfmTAzi = 217, "(m/sec^2)", Always, [];
    PtfmRDxi = 218, "(deg)", Always, ["PTFMROLL"];
    PtfmRDyi = 219, "(deg)", Always, ["PTFMPITCH"];
    PtfmRDzi = 220, "(deg)", Always, ["PTFMYAW"];
    PtfmRVxt = 221, "(deg/sec)", Always, [];
    PtfmRVyt = 222, "(deg/sec)", Always, [];
    PtfmRVzt = 223, "(deg/sec)", Always, [];
    PtfmRVxi = 224, "(deg/sec)", Always, [];
    PtfmRVyi = 225, "(deg/sec)", Always, [];
    PtfmRVzi = 226, "(deg/sec)", Always, [];
    PtfmRAxt = 227, "(deg/sec2)", Always, [];
    PtfmRAyt = 228, "(deg/sec2)", Always, [];
    PtfmRAzt = 229, "(deg/sec2)", Always, [];
    PtfmRAxi = 230, "(deg/sec2)", Always, [];
    PtfmRAyi = 231, "(deg/sec2)", Always, [];
    PtfmRAzi = 232, "(deg/sec2)", Always, [];
    RootFxc1 = 233, "(kN)", Always, [];
    RootFyc1 = 234, "(kN)", Always, [];
    RootFzc1 = 235, "(kN)", Always, ["ROOTFZB1"];
    RootFxb1 = 236, "(kN)", Always, [];
    RootFyb1 = 237, "(kN)", Always, [];
    RootMxc1 = 238, "(kN\u{B7}m)", Always, ["ROOTMIP1"];
    RootMyc1 = 239, "(kN\u{B7}m)", Always, ["ROOTMOOP1"];
    RootMzc1 = 240, "(kN\u{B7}m)", Always, ["ROOTMZB1"];
    RootMxb1 = 241, "(kN\u{B7}m)", Always, ["ROOTMEDG1"];
    RootMyb1 = 242, "(kN\u{B7}m)", Always, ["ROOTMFLP1"];
    Spn1MLxb1 = 243, "(kN\u{B7}m)", BlGage(1), [];
    Spn1MLyb1 = 244, "(kN\u{B7}m)", BlGage(1), [];
    Spn1MLzb1 = 245, "(kN\u{B7}m)", BlGage(1), [];
    Spn2MLxb1 = 246, "(kN\u{B7}m)", BlGage(2), [];
    Spn2MLyb1 = 247, "(kN\u{B7}m)", BlGage(2), [];
    Spn2MLzb1 = 248, "(kN\u{B7}m)", BlGage(2), [];
    Spn3MLxb1 = 249, "(kN\u{B7}m)", BlGage(3), [];
    Spn3MLyb1 = 250, "(kN\u{B7}m)", BlGage(3), [];
    Spn3MLzb1 = 251, "(kN\u{B7}m)", BlGage(3), [];
    Spn4MLxb1 = 252, "(kN\u{B7}m)", BlGage(4), [];
    Spn4MLyb1 = 253, "(kN\u{B7}m)", BlGage(4), [];
    Spn4MLzb1 = 254, "(kN\u{B7}m)", BlGage(4), [];
    Spn5MLxb1 = 255, "(kN\u{B7}m)", BlGage(5), [];
    Spn5MLyb1 = 256, "(kN\u{B7}m)", BlGage(5), [];
    Spn5MLzb1 = 257, "(kN\u{B7}m)", BlGage(5), [];
    Spn6MLxb1 = 258, "(kN\u{B7}m)", BlGage(6), [];
    Spn6MLyb1 = 259, "(kN\u{B7}m)", BlGage(6), [];
    Spn6MLzb1 = 260, "(kN\u{B7}m)", BlGage(6), [];
    Spn7MLxb1 = 261, "(kN\u{B7}m)", BlGage(7), [];
    Spn7MLyb1 = 262, "(kN\u{B7}m)", BlGage(7), [];
    Spn7MLzb1 = 263, "(kN\u{B7}m)", BlGage(7), [];
    Spn8MLxb1 = 264, "(kN\u{B7}m)", BlGage(8), [];
    Spn8MLyb1 = 265, "(kN\u{B7}m)", BlGage(8), [];
    Spn8MLzb1 = 266, "(kN\u{B7}m)", BlGage(8), [];
    Spn9MLxb1 = 267, "(kN\u{B7}m)", BlGage(9), [];
    Spn9MLyb1 = 268, "(kN\u{B7}m)", BlGage(9), [];
    Spn9MLzb1 = 269, "(kN\u{B7}m)", BlGage(9), [];
    RootFxc2 = 270, "(kN)", Always, [];
    RootFyc2 = 271, "(kN)", Always, [];
    RootFzc2 = 272, "(kN)", Always, ["ROOTFZB2"];
    RootFxb2 = 273, "(kN)", Always, [];
    RootFyb2 = 274, "(kN)", Always, [];
    RootMxc2 = 275, "(kN\u{B7}m)", Always, ["ROOTMIP2"];
    RootMyc2 = 276, "(kN\u{B7}m)", Always, ["ROOTMOOP2"];
    RootMzc2 = 277, "(kN\u{B7}m)", Always, ["ROOTMZB2"];
    RootMxb2 = 278, "(kN\u{B7}m)", Always, ["ROOTMEDG2"];
    RootMyb2 = 279, "(kN\u{B7}m)", Always, ["ROOTMFLP2"];
    Spn1MLxb2 = 280, "(kN\u{B7}m)", BlGage(1), [];
    Spn1MLyb2 = 281, "(kN\u{B7}m)", BlGage(1), [];
    Spn1MLzb2 = 282, "(kN\u{B7}m)", BlGage(1), [];
    Spn2MLxb2 = 283, "(kN\u{B7}m)", BlGage(2), [];
    Spn2MLyb2 = 284, "(kN\u{B7}m)", BlGage(2), [];
    Spn2MLzb2 = 285, "(kN\u{B7}m)", BlGage(2), [];
    Spn3MLxb2 = 286, "(kN\u{B7}m)", BlGage(3), [];
    Spn3MLyb2 = 287, "(kN\u{B7}m)", BlGage(3), [];
    Spn3MLzb2 = 288, "(kN\u{B7}m)", BlGage(3), [];
    Spn4MLxb2 = 289, "(kN\u{B7}m)", BlGage(4), [];
    Spn4MLyb2 = 290, "(kN\u{B7}m)", BlGage(4), [];
    Spn4MLzb2 = 291, "(kN\u{B7}m)", BlGage(4), [];
    Spn5MLxb2 = 292, "(kN\u{B7}m)", BlGage(5), [];
    Spn5MLyb2 = 293, "(kN\u{B7}m)", BlGage(5), [];
    Spn5MLzb2 = 294, "(kN\u{B7}m)", BlGage(5), [];
    Spn6MLxb2 = 295, "(kN\u{B7}m)", BlGage(6), [];
    Spn6MLyb2 = 296, "(kN\u{B7}m)", BlGage(6), [];
    Spn6MLzb2 = 297, "(kN\u{B7}m)", BlGage(6), [];
    Spn7MLxb2 = 298, "(kN\u{B7}m)", BlGage(7), [];
    Spn7MLyb2 = 299, "(kN\u{B7}m)", BlGage(7), [];
    Spn7MLzb2 = 300, "(kN\u{B7}m)", BlGage(7), [];
    Spn8MLxb2 = 301, "(kN\u{B7}m)", BlGage(8), [];
    Spn8MLyb2 = 302, "(kN\u{B7}m)", BlGage(8), [];
    Spn8MLzb2 = 303, "(kN\u{B7}m)", BlGage(8), [];
    Spn9MLxb2 = 304, "(kN\u{B7}m)", BlGage(9), [];
    Spn9MLyb2 = 305, "(kN\u{B7}m)", BlGage(9), [];
    Spn9MLzb2 = 306, "(kN\u{B7}m)", BlGage(9), [];
    RootFxc3 = 307, "(kN)", Blade3, [];
    RootFyc3 = 308, "(kN)", Blade3, [];
    RootFzc3 = 309, "(kN)", Blade3, ["ROOTFZB3"];
    RootFxb3 = 310, "(kN)", Blade3, [];
    RootFyb3 = 311, "(kN)", Blade3, [];
    RootMxc3 = 312, "(kN\u{B7}m)", Blade3, ["ROOTMIP3"];
    RootMyc3 = 313, "(kN\u{B7}m)", Blade3, ["ROOTMOOP3"];
    RootMzc3 = 314, "(kN\u{B7}m)", Blade3, ["ROOTMZB3"];
    RootMxb3 = 315, "(kN\u{B7}m)", Blade3, ["ROOTMEDG3"];
    RootMyb3 = 316, "(kN\u{B7}m)", Blade3, ["ROOTMFLP3"];
    Spn1MLxb3 = 317, "(kN\u{B7}m)", Bl3Gage(1), [];
    Spn1MLyb3 = 318, "(kN\u{B7}m)", Bl3Gage(1), [];
    Spn1MLzb3 = 319, "(kN\u{B7}m)", Bl3Gage(1), [];
    Spn2MLxb3 = 320, "(kN\u{B7}m)", Bl3Gage(2), [];
    Spn2MLyb3 = 321, "(kN\u{B7}m)", Bl3Gage(2), [];
    Spn2MLzb3 = 322, "(kN\u{B7}m)", Bl3Gage(2), [];
    Spn3MLxb3 = 323, "(kN\u{B7}m)", Bl3Gage(3), [];
    Spn3MLyb3 = 324, "(kN\u{B7}m)", Bl3Gage(3), [];
    Spn3MLzb3 = 325, "(kN\u{B7}m)", Bl3Gage(3), [];
    Spn4MLxb3 = 326, "(kN\u{B7}m)", Bl3Gage(4), [];
    Spn4MLyb3 = 327, "(kN\u{B7}m)", Bl3Gage(4), [];
    Spn4MLzb3 = 328, "(kN\u{B7}m)", Bl3Gage(4), [];
    Spn5MLxb3 = 329, "(kN\u{B7}m)", Bl3Gage(5), [];
    Spn5MLyb3 = 330, "(kN\u{B7}m)", Bl3Gage(5), [];
    Spn5MLzb3 = 331, "(kN\u{B7}m)", Bl3Gage(5), [];
    Spn6MLxb3 = 332, "(kN\u{B7}m)", Bl3Gage(6), [];
    Spn6MLyb3 = 333, "(kN\u{B7}m)", Bl3Gage(6), [];
    Spn6MLzb3 = 334, "(kN\u{B7}m)", Bl3Gage(6), [];
    Spn7MLxb3 = 335, "(kN\u{B7}m)", Bl3Gage(7), [];
    Spn7MLyb3 = 336, "(kN\u{B7}m)", Bl3Gage(7), [];
    Spn7MLzb3 = 337, "(kN\u{B7}m)", Bl3Gage(7), [];
    Spn8MLxb3 = 338, "(kN\u{B7}m)", Bl3Gage(8), [];
    Spn8MLyb3 = 339, "(kN\u{B7}m)", Bl3Gage(8), [];
    Spn8MLzb3 = 340, "(kN\u{B7}m)", Bl3Gage(8), [];
    Spn9MLxb3 = 341, "(kN\u{B7}m)", Bl3Gage(9), [];
    Spn9MLyb3 = 342, "(kN\u{B7}m)", Bl3Gage(9), [];
    Spn9MLzb3 = 343, "(kN\u{B7}m)", Bl3Gage(9), [];
    LSShftFxa = 344, "(kN)", Always, ["LSSHFTFXS", "LSSGAGFXA", "LSSGAGFXS", "ROTTHRUST"];
    LSShftFya = 345, "(kN)", Always, ["LSSGAGFYA"];
    LSShftFza = 346, "(kN)", Always, ["LSSGAGFZA"];
    LSShftFys = 347, "(kN)", Always, ["LSSGAGFYS"];
    LSShftFzs = 348, "(kN)", Always, ["LSSGAGFZS"];
    LSShftMxa = 349, "(kN\u{B7}m)", Always, ["LSSHFTMXS", "LSSGAGMXA", "LSSGAGMXS", "ROTTORQ", "LSSHFTTQ"];
    LSSTipMya = 350, "(kN\u{B7}m)", Always, [];
    LSSTipMza = 351, "(kN\u{B7}m)", Always, [];
    LSSTipMys = 352, "(kN\u{B7}m)", Always, [];
    LSSTipMzs = 353, "(kN\u{B7}m)", Always, [];
    CThrstAzm = 354, "(deg)", Always, [];
    CThrstRad = 355, "(-)", Always, ["CTHRSTARM"];
    RotPwr = 356, "(kW)", Always, ["LSSHFTPWR"];
    RotCq = 357, "(-)", Aero, ["LSSHFTCQ"];
    RotCp = 358, "(-)", Aero, ["LSSHFTCP"];
    RotCt = 359, "(-)", Aero, ["LSSHFTCT"];
    LSSGagMya = 360, "(kN\u{B7}m)", Always, [];
    LSSGagMza = 361, "(kN\u{B7}m)", Always, [];
    LSSGagMys = 362, "(kN\u{B7}m)", Always, [];
    LSSGagMzs = 363, "(kN\u{B7}m)", Always, [];
    HSShftTq = 364, "(kN\u{B7}m)", Always, [];
    HSShftPwr = 365, "(kW)", Always, [];
    HSShftCq = 366, "(-)", Aero, [];
    HSShftCp = 367, "(-)", Aero, [];
    HSSBrTq = 368, "(kN\u{B7}m)", Always, [];
    GenTq = 369, "(kN\u{B7}m)", Always, [];
    GenPwr = 370, "(kW)", Always, [];
    GenCq = 371, "(-)", Aero, [];
    GenCp = 372, "(-)", Aero, [];
    RFrlBrM = 373, "(kN\u{B7}m)", Always, [];
    YawBrFxn = 374, "(kN)", Always, [];
    YawBrFyn = 375, "(kN)", Always, [];
    YawBrFzn = 376, "(kN)", Always, ["YAWBRFZP"];
    YawBrFxp = 377, "(kN)", Always, [];
    YawBrFyp = 378, "(kN)", Always, [];
    YawBrMxn = 379, "(kN\u{B7}m)", Always, [];
    YawBrMyn = 380, "(kN\u{B7}m)", Always, [];
    YawBrMzn = 381, "(kN\u{B7}m)", Always, ["YAWBRMZP", "YAWMOM"];
    YawBrMxp = 382, "(kN\u{B7}m)", Always, [];
    YawBrMyp = 383, "(kN\u{B7}m)", Always, [];
    TwrBsFxt = 384, "(kN)", Always, [];
    TwrBsFyt = 385, "(kN)", Always, [];
    TwrBsFzt = 386, "(kN)", Always, [];
    TwrBsMxt = 387, "(kN\u{B7}m)", Always, [];
    TwrBsMyt = 388, "(kN\u{B7}m)", Always, [];
    TwrBsMzt = 389, "(kN\u{B7}m)", Always, [];
    TFrlBrM = 390, "(kN\u{B7}m)", Always, [];
    TwHt1MLxt = 391, "(kN\u{B7}m)", TwGage(1), [];
    TwHt1MLyt = 392, "(kN\u{B7}m)", TwGage(1), [];
    TwHt1MLzt = 393, "(kN\u{B7}m)", TwGage(1), [];
    TwHt2MLxt = 394, "(kN\u{B7}m)", TwGage(2), [];
    TwHt2MLyt = 395, "(kN\u{B7}m)", TwGage(2), [];
    TwHt2MLzt = 396, "(kN\u{B7}m)", TwGage(2), [];
    TwHt3MLxt = 397, "(kN\u{B7}m)", TwGage(3), [];
    TwHt3MLyt = 398, "(kN\u{B7}m)", TwGage(3), [];
    TwHt3MLzt = 399, "(kN\u{B7}m)", TwGage(3), [];
    TwHt4MLxt = 400, "(kN\u{B7}m)", TwGage(4), [];
    TwHt4MLyt = 401, "(kN\u{B7}m)", TwGage(4), [];
    TwHt4MLzt = 402, "(kN\u{B7}m)", TwGage(4), [];
    TwHt5MLxt = 403, "(kN\u{B7}m)", TwGage(5), [];
    TwHt5MLyt = 404, "(kN\u{B7}m)", TwGage(5), [];
    TwHt5MLzt = 405, "(kN\u{B7}m)", TwGage(5), [];
    TwHt6MLxt = 406, "(kN\u{B7}m)", TwGage(6), [];
    TwHt6MLyt = 407, "(kN\u{B7}m)", TwGage(6), [];
    TwHt6MLzt = 408, "(kN\u{B7}m)", TwGage(6), [];
    TwHt7MLxt = 409, "(kN\u{B7}m)", TwGage(7), [];
    TwHt7MLyt = 410, "(kN\u{B7}m)", TwGage(7), [];
    TwHt7MLzt = 411, "(kN\u{B7}m)", TwGage(7), [];
    TwHt8MLxt = 412, "(kN\u{B7}m)", TwGage(8), [];
    TwHt8MLyt = 413, "(kN\u{B7}m)", TwGage(8), [];
    TwHt8MLzt = 414, "(kN\u{B7}m)", TwGage(8), [];
    TwHt9MLxt = 415, "(kN\u{B7}m)", TwGage(9), [];
    TwHt9MLyt = 416, "(kN\u{B7}m)", TwGage(9), [];
    TwHt9MLzt = 417, "(kN\u{B7}m)", TwGage(9), [];
    PtfmFxt = 418, "(kN)", Always, [];
    PtfmFyt = 419, "(kN)", Always, [];
    PtfmFzt = 420, "(kN)", Always, [];
    PtfmFxi = 421, "(kN)", Always, [];
    PtfmFyi = 422, "(kN)", Always, [];
    PtfmFzi = 423, "(kN)", Always, [];
    PtfmMxt = 424, "(kN\u{B7}m)", Always, [];
    PtfmMyt = 425, "(kN\u{B7}m)", Always, [];
    PtfmMzt = 426, "(kN\u{B7}m)", Always, [];
    PtfmMxi = 427, "(kN\u{B7}m)", Always, [];
    PtfmMyi = 428, "(kN\u{B7}m)", Always, [];
    PtfmMzi = 429, "(kN\u{B7}m)", Always, [];
    Fair1Ten = 430, "(kN)", MoorLine(1), [];
    Fair1Ang = 431, "(deg)", MoorLine(1), [];
    Anch1Ten = 432, "(kN)", MoorLine(1), [];
    Anch1Ang = 433, "(deg)", MoorLine(1), [];
    Fair2Ten = 434, "(kN)", MoorLine(2), [];
    Fair2Ang = 435, "(deg)", MoorLine(2), [];
    Anch2Ten = 436, "(kN)", MoorLine(2), [];
    Anch2Ang = 437, "(deg)", MoorLine(2), [];
    Fair3Ten = 438, "(kN)", MoorLine(3), [];
    Fair3Ang = 439, "(deg)", MoorLine(3), [];
    Anch3Ten = 440, "(kN)", MoorLine(3), [];
    Anch3Ang = 441, "(deg)", MoorLine(3), [];
    Fair4Ten = 442, "(kN)", MoorLine(4), [];
    Fair4Ang = 443, "(deg)", MoorLine(4), [];
    Anch4Ten = 444, "(kN)", MoorLine(4), [];
    Anch4Ang = 445, "(deg)", MoorLine(4), [];
    Fair5Ten = 446, "(kN)", MoorLine(5), [];
    Fair5Ang = 447, "(deg)", MoorLine(5), [];
    Anch5Ten = 448, "(kN)", MoorLine(5), [];
    Anch5Ang = 449, "(deg)", MoorLine(5), [];
    Fair6Ten = 450, "(kN)", MoorLine(6), [];
    Fair6Ang = 451, "(deg)", MoorLine(6), [];
    Anch6Ten = 452, "(kN)", MoorLine(6), [];
    Anch6Ang = 453, "(deg)", MoorLine(6), [];
    Fair7Ten = 454, "(kN)", MoorLine(7), [];
    Fair7Ang = 455, "(deg)", MoorLine(7), [];
    Anch7Ten = 456, "(kN)", MoorLine(7), [];
    Anch7Ang = 457, "(deg)", MoorLine(7), [];
    Fair8Ten = 458, "(kN)", MoorLine(8), [];
    Fair8Ang = 459, "(deg)", MoorLine(8), [];
    Anch8Ten = 460, "(kN)", MoorLine(8), [];
    Anch8Ang = 461, "(deg)", MoorLine(8), [];
    Fair9Ten = 462, "(kN)", MoorLine(9), [];
    Fair9Ang = 463, "(deg)", MoorLine(9), [];
    Anch9Ten = 464, "(kN)", MoorLine(9), [];
    Anch9Ang = 465, "(deg)", MoorLine(9), [];
    WindVxi = 466, "(m/sec)", Aero, ["UWIND"];
    WindVyi = 467, "(m/sec)", Aero, ["VWIND"];
    WindVzi = 468, "(m/sec)", Aero, ["WWIND"];
    TotWindV = 469, "(m/sec)", Aero, [];
    HorWindV = 470, "(m/sec)", Aero, [];
    HorWndDir = 471, "(deg)", Aero, [];
    VerWndDir = 472, "(deg)", Aero, [];
    TFinAlpha = 473, "(deg)", Aero, [];
    TFinCLift = 474, "(-)", Aero, [];
    TFinCDrag = 475, "(-)", Aero, [];
    TFinDnPrs = 476, "(Pa)", Aero, [];
    TFinCPFx = 477, "(kN)", Aero, [];
    TFinCPFy = 478, "(kN)", Aero, [];
    WaveElev = 479, "(m)", Hydro, [];
    Wave1Vxi = 480, "(m/sec)", WaveKin(1), [];
    Wave1Vyi = 481, "(m/sec)", WaveKin(1), [];
    Wave1Vzi = 482, "(m/sec)", WaveKin(1), [];
    Wave1Axi = 483, "(m/sec^2)", WaveKin(1), [];
    Wave1Ayi = 484, "(m/sec^2)", WaveKin(1), [];
    Wave1Azi = 485, "(m/sec^2)", WaveKin(1), [];
    Wave2Vxi = 486, "(m/sec)", WaveKin(2), [];
    Wave2Vyi = 487, "(m/sec)", WaveKin(2), [];
    Wave2Vzi = 488, "(m/sec)", WaveKin(2), [];
    Wave2Axi = 489, "(m/sec^2)", WaveKin(2), [];
    Wave2Ayi = 490, "(m/sec^2)", WaveKin(2), [];
    Wave2Azi = 491, "(m/sec^2)", WaveKin(2), [];
    Wave3Vxi = 492, "(m/sec)", WaveKin(3), [];
    Wave3Vyi = 493, "(m/sec)", WaveKin(3), [];
    Wave3Vzi = 494, "(m/sec)", WaveKin(3), [];
    Wave3Axi = 495, "(m/sec^2)", WaveKin(3), [];
    Wave3Ayi = 496, "(m/sec^2)", WaveKin(3), [];
    Wave3Azi = 497, "(m/sec^2)", WaveKin(3), [];
    Wave4Vxi = 498, "(m/sec)", WaveKin(4), [];
    Wave4Vyi = 499, "(m/sec)", WaveKin(4), [];
    Wave4Vzi = 500, "(m/sec)", WaveKin(4), [];
    Wave4Axi = 501, "(m/sec^2)", WaveKin(4), [];
    Wave4Ayi = 502, "(m/sec^2)", WaveKin(4), [];
    Wave4Azi = 503, "(m/sec^2)", WaveKin(4), [];
    Wave5Vxi = 504, "(m/sec)", WaveKin(5), [];
    Wave5Vyi = 505, "(m/sec)", WaveKin(5), [];
    Wave5Vzi = 506, "(m/sec)", WaveKin(5), [];
    Wave5Axi = 507, "(m/sec^2)", WaveKin(5), [];
    Wave5Ayi = 508, "(m/sec^2)", WaveKin(5), [];
    Wave5Azi = 509, "(m/sec^2)", WaveKin(5), [];
    Wave6Vxi = 510, "(m/sec)", WaveKin(6), [];
    Wave6Vyi = 511, "(m/sec)", WaveKin(6), [];
    Wave6Vzi = 512, "(m/sec)", WaveKin(6), [];
    Wave6Axi = 513, "(m/sec^2)", WaveKin(6), [];
    Wave6Ayi = 514, "(m/sec^2)", WaveKin(6), [];
    Wave6Azi = 515, "(m/sec^2)", WaveKin(6), [];
    Wave7Vxi = 516, "(m/sec)", WaveKin(7), [];
    Wave7Vyi = 517, "(m/sec)", WaveKin(7), [];
    Wave7Vzi = 518, "(m/sec)", WaveKin(7), [];
    Wave7Axi = 519, "(m/sec^2)", WaveKin(7), [];
    Wave7Ayi = 520, "(m/sec^2)", WaveKin(7), [];
    Wave7Azi = 521, "(m/sec^2)", WaveKin(7), [];
    Wave8Vxi = 522, "(m/sec)", WaveKin(8), [];
    Wave8Vyi = 523, "(m/sec)", WaveKin(8), [];
    Wave8Vzi = 524, "(m/sec)", WaveKin(8), [];
    Wave8Axi = 525, "(m/sec^2)", WaveKin(8), [];
    Wave8Ayi = 526, "(m/sec^2)", WaveKin(8), [];
    Wave8Azi = 527, "(m/sec^2)", WaveKin(8), [];
    Wave9Vxi = 528, "(m/sec)", WaveKin(9), [];
    Wave9Vyi = 529, "(m/sec)", WaveKin(9), [];
    Wave9Vzi = 530, "(m/sec)", WaveKin(9), [];
    Wave9Axi = 531, "(m/sec^2)", WaveKin(9), [];
    Wave9Ayi = 532, "(m/sec^2)", WaveKin(9), [];
    Wave9Azi = 533, "(m/sec^2)", WaveKin(9), [];
    Q_BT1 = 534, "(rad)", Always, [];
    QD_BT1 = 535, "(rad/s)", Always, [];
    QD2_BT1 = 536, "(rad/s^2)", Always, [];
    Q_BT2 = 537, "(rad)", Always, [];
    QD_BT2 = 538, "(rad/s)", Always, [];
    QD2_BT2 = 539, "(rad/s^2)", Always, [];
    Q_BT3 = 540, "(rad)", Blade3, [];
    QD_BT3 = 541, "(rad/s)", Blade3, [];
    QD2_BT3 = 542, "(rad/s^2)", Blade3, [];
}

/// FAST's other names for channels, spelled as OutList.txt spells them, so that code can say
/// `Channel::RotSpeed` for `LSSTipVxa` or `Channel::BldPitch1` for `PtchPMzc1`.
#[allow(non_upper_case_globals)]
impl Channel {
    pub const OoPDefl1: Channel = Channel::TipDxc1;
    pub const IPDefl1: Channel = Channel::TipDyc1;
    pub const TipDzb1: Channel = Channel::TipDzc1;
    pub const RollDefl1: Channel = Channel::TipRDxb1;
    pub const PtchDefl1: Channel = Channel::TipRDyb1;
    pub const TipRDzb1: Channel = Channel::TipRDzc1;
    pub const TwstDefl1: Channel = Channel::TipRDzc1;
    pub const TwrClrnc1: Channel = Channel::TipClrnc1;
    pub const Tip2Twr1: Channel = Channel::TipClrnc1;
    pub const OoPDefl2: Channel = Channel::TipDxc2;
    pub const IPDefl2: Channel = Channel::TipDyc2;
    pub const TipDzb2: Channel = Channel::TipDzc2;
    pub const RollDefl2: Channel = Channel::TipRDxb2;
    pub const PtchDefl2: Channel = Channel::TipRDyb2;
    pub const TipRDzb2: Channel = Channel::TipRDzc2;
    pub const TwstDefl2: Channel = Channel::TipRDzc2;
    pub const TwrClrnc2: Channel = Channel::TipClrnc2;
    pub const Tip2Twr2: Channel = Channel::TipClrnc2;
    pub const OoPDefl3: Channel = Channel::TipDxc3;
    pub const IPDefl3: Channel = Channel::TipDyc3;
    pub const TipDzb3: Channel = Channel::TipDzc3;
    pub const RollDefl3: Channel = Channel::TipRDxb3;
    pub const PtchDefl3: Channel = Channel::TipRDyb3;
    pub const TipRDzb3: Channel = Channel::TipRDzc3;
    pub const TwstDefl3: Channel = Channel::TipRDzc3;
    pub const TwrClrnc3: Channel = Channel::TipClrnc3;
    pub const Tip2Twr3: Channel = Channel::TipClrnc3;
    pub const PtchPMzb1: Channel = Channel::PtchPMzc1;
    pub const BldPitch1: Channel = Channel::PtchPMzc1;
    pub const BlPitch1: Channel = Channel::PtchPMzc1;
    pub const PtchPMzb2: Channel = Channel::PtchPMzc2;
    pub const BldPitch2: Channel = Channel::PtchPMzc2;
    pub const BlPitch2: Channel = Channel::PtchPMzc2;
    pub const PtchPMzb3: Channel = Channel::PtchPMzc3;
    pub const BldPitch3: Channel = Channel::PtchPMzc3;
    pub const BlPitch3: Channel = Channel::PtchPMzc3;
    pub const RotTeetP: Channel = Channel::TeetPya;
    pub const TeetDefl: Channel = Channel::TeetPya;
    pub const RotTeetV: Channel = Channel::TeetVya;
    pub const RotTeetA: Channel = Channel::TeetAya;
    pub const LSSTipPxs: Channel = Channel::LSSTipPxa;
    pub const LSSTipP: Channel = Channel::LSSTipPxa;
    pub const Azimuth: Channel = Channel::LSSTipPxa;
    pub const LSSTipVxs: Channel = Channel::LSSTipVxa;
    pub const LSSTipV: Channel = Channel::LSSTipVxa;
    pub const RotSpeed: Channel = Channel::LSSTipVxa;
    pub const LSSTipAxs: Channel = Channel::LSSTipAxa;
    pub const LSSTipA: Channel = Channel::LSSTipAxa;
    pub const RotAccel: Channel = Channel::LSSTipAxa;
    pub const LSSGagPxs: Channel = Channel::LSSGagPxa;
    pub const LSSGagP: Channel = Channel::LSSGagPxa;
    pub const LSSGagVxs: Channel = Channel::LSSGagVxa;
    pub const LSSGagV: Channel = Channel::LSSGagVxa;
    pub const LSSGagAxs: Channel = Channel::LSSGagAxa;
    pub const LSSGagA: Channel = Channel::LSSGagAxa;
    pub const GenSpeed: Channel = Channel::HSShftV;
    pub const GenAccel: Channel = Channel::HSShftA;
    pub const TSR: Channel = Channel::TipSpdRat;
    pub const RotFurl: Channel = Channel::RotFurlP;
    pub const YawPzp: Channel = Channel::YawPzn;
    pub const NacYawP: Channel = Channel::YawPzn;
    pub const NacYaw: Channel = Channel::YawPzn;
    pub const YawPos: Channel = Channel::YawPzn;
    pub const YawVzp: Channel = Channel::YawVzn;
    pub const NacYawV: Channel = Channel::YawVzn;
    pub const YawRate: Channel = Channel::YawVzn;
    pub const YawAzp: Channel = Channel::YawAzn;
    pub const NacYawA: Channel = Channel::YawAzn;
    pub const YawAccel: Channel = Channel::YawAzn;
    pub const TTDspFA: Channel = Channel::YawBrTDxt;
    pub const TTDspSS: Channel = Channel::YawBrTDyt;
    pub const TTDspAx: Channel = Channel::YawBrTDzt;
    pub const TTDspRoll: Channel = Channel::YawBrRDxt;
    pub const TTDspPtch: Channel = Channel::YawBrRDyt;
    pub const TTDspTwst: Channel = Channel::YawBrRDzt;
    pub const TailFurl: Channel = Channel::TailFurlP;
    pub const PtfmSurge: Channel = Channel::PtfmTDxi;
    pub const PtfmSway: Channel = Channel::PtfmTDyi;
    pub const PtfmHeave: Channel = Channel::PtfmTDzi;
    pub const PtfmRoll: Channel = Channel::PtfmRDxi;
    pub const PtfmPitch: Channel = Channel::PtfmRDyi;
    pub const PtfmYaw: Channel = Channel::PtfmRDzi;
    pub const RootFzb1: Channel = Channel::RootFzc1;
    pub const RootMIP1: Channel = Channel::RootMxc1;
    pub const RootMOoP1: Channel = Channel::RootMyc1;
    pub const RootMzb1: Channel = Channel::RootMzc1;
    pub const RootMEdg1: Channel = Channel::RootMxb1;
    pub const RootMFlp1: Channel = Channel::RootMyb1;
    pub const RootFzb2: Channel = Channel::RootFzc2;
    pub const RootMIP2: Channel = Channel::RootMxc2;
    pub const RootMOoP2: Channel = Channel::RootMyc2;
    pub const RootMzb2: Channel = Channel::RootMzc2;
    pub const RootMEdg2: Channel = Channel::RootMxb2;
    pub const RootMFlp2: Channel = Channel::RootMyb2;
    pub const RootFzb3: Channel = Channel::RootFzc3;
    pub const RootMIP3: Channel = Channel::RootMxc3;
    pub const RootMOoP3: Channel = Channel::RootMyc3;
    pub const RootMzb3: Channel = Channel::RootMzc3;
    pub const RootMEdg3: Channel = Channel::RootMxb3;
    pub const RootMFlp3: Channel = Channel::RootMyb3;
    pub const LSShftFxs: Channel = Channel::LSShftFxa;
    pub const LSSGagFxa: Channel = Channel::LSShftFxa;
    pub const LSSGagFxs: Channel = Channel::LSShftFxa;
    pub const RotThrust: Channel = Channel::LSShftFxa;
    pub const LSSGagFya: Channel = Channel::LSShftFya;
    pub const LSSGagFza: Channel = Channel::LSShftFza;
    pub const LSSGagFys: Channel = Channel::LSShftFys;
    pub const LSSGagFzs: Channel = Channel::LSShftFzs;
    pub const LSShftMxs: Channel = Channel::LSShftMxa;
    pub const LSSGagMxa: Channel = Channel::LSShftMxa;
    pub const LSSGagMxs: Channel = Channel::LSShftMxa;
    pub const RotTorq: Channel = Channel::LSShftMxa;
    pub const LSShftTq: Channel = Channel::LSShftMxa;
    pub const CThrstArm: Channel = Channel::CThrstRad;
    pub const LSShftPwr: Channel = Channel::RotPwr;
    pub const LSShftCq: Channel = Channel::RotCq;
    pub const LSShftCp: Channel = Channel::RotCp;
    pub const LSShftCt: Channel = Channel::RotCt;
    pub const YawBrFzp: Channel = Channel::YawBrFzn;
    pub const YawBrMzp: Channel = Channel::YawBrMzn;
    pub const YawMom: Channel = Channel::YawBrMzn;
    pub const uWind: Channel = Channel::WindVxi;
    pub const vWind: Channel = Channel::WindVyi;
    pub const wWind: Channel = Channel::WindVzi;
}

impl Channel {
    /// Number of channels, `Time` included: FAST's `AllOuts(0:533)` and CurveFAST's
    /// torsion-DOF displacement, velocity and acceleration per blade (534-542).
    pub const COUNT: usize = 543;

    /// FAST's `AllOuts` index.
    pub fn index(self) -> usize {
        self as usize
    }

    /// The channel with `AllOuts` index `i`.
    pub fn from_index(i: usize) -> Option<Channel> {
        CATALOGUE.get(i).map(|c| c.channel)
    }

    /// Every channel in index order.
    pub fn all() -> impl Iterator<Item = Channel> {
        CATALOGUE.iter().map(|c| c.channel)
    }

    pub fn info(self) -> &'static ChannelInfo {
        &CATALOGUE[self as usize]
    }

    /// FAST's primary name, e.g. `RootMyc1`.
    pub fn name(self) -> &'static str {
        self.info().name
    }

    /// Units as FAST writes them in the header, e.g. `(kN\u{B7}m)`.
    pub fn units(self) -> &'static str {
        self.info().units
    }

    /// The other names FAST accepts (upper case).
    pub fn aliases(self) -> &'static [&'static str] {
        self.info().aliases
    }

    pub fn rule(self) -> Rule {
        self.info().rule
    }

    /// The channel a name selects, ignoring case, without sign prefix (ChckOutLst's
    /// `SELECT CASE`). `Time` is not selectable: FAST always writes it first by itself.
    pub fn lookup(name: &str) -> Option<Channel> {
        CATALOGUE[1..]
            .iter()
            .find(|c| c.name.eq_ignore_ascii_case(name) || c.aliases.iter().any(|a| a.eq_ignore_ascii_case(name)))
            .map(|c| c.channel)
    }
}

/// One selected output channel (FAST's `OutParam(I)`, `OutInd(I)` and `OutSign(I)`).
#[derive(Debug, Clone, PartialEq)]
pub struct OutParam {
    /// The name as the deck wrote it, cut to FAST's 10 characters, sign prefix included; this is
    /// what the header shows (`INVALID` for the one quirk described in the module docs).
    pub name: String,
    pub channel: Channel,
    /// `-1` when the name had a `-`, `_`, `m` or `M` prefix, else `1`.
    pub sign: f64,
    /// The header's units: the channel's, or `INVALID` (`CHANNEL`) when invalid.
    pub units: String,
    /// ChckOutLst flagged it invalid for this turbine: its value is written as zero.
    pub invalid: bool,
}

impl OutParam {
    /// The value to write from FAST's `AllOuts` array (indexed by [`Channel::index`]):
    /// `OutSign * AllOuts(OutInd)`, and zero for invalid channels, which CalcOuts never fills.
    pub fn value(&self, all_outs: &[f64]) -> f64 {
        if self.invalid {
            0.0
        } else {
            self.sign * all_outs[self.channel.index()]
        }
    }
}

impl OutChannelSpec {
    /// What the primary file tells: NumBl, NBlGages, NTwGages and CompAero. FAST turns on
    /// CompHydro only through undocumented tower/platform-file features (a `TOWER (CONT)`
    /// section, `PtfmLdMod = 9999`); a caller that models those sets CompHydro, NWaveKin and
    /// NumLines itself.
    pub fn from_primary(p: &crate::input::fst::PrimaryFile) -> Self {
        OutChannelSpec {
            NumBl: p.NumBl,
            NBlGages: p.NBlGages,
            NTwGages: p.NTwGages,
            CompAero: p.CompAero,
            ..OutChannelSpec::default()
        }
    }
}

/// The deck's OutList resolved against the deck's configuration (see [`resolve`]).
pub fn resolve_primary(p: &crate::input::fst::PrimaryFile) -> Result<Vec<OutParam>, InputError> {
    let names: Vec<(String, usize)> = p.OutList.iter().map(|c| (c.name.clone(), c.line)).collect();
    resolve(&names, &OutChannelSpec::from_primary(p), &p.path)
}

/// Resolves an OutList (names with their 1-based deck lines) as FAST's ChckOutLst does:
/// names cut to 10 characters, a leading `-`, `_`, `m` or `M` negates (tested before the name
/// is looked up, on the first character only), the rest is matched ignoring case against the
/// names and aliases; an unknown name is an error at its line; invalid channels are flagged.
/// More than [`MAX_OUT_PTS`] names is an error, as in GetPrimary.
pub fn resolve(names: &[(String, usize)], spec: &OutChannelSpec, file: &Path) -> Result<Vec<OutParam>, InputError> {
    if let Some((_, line)) = names.get(MAX_OUT_PTS) {
        return Err(InputError::invalid(
            file,
            Some(*line),
            "OutList",
            format!("has {} channels; the maximum number of output channels allowed is {MAX_OUT_PTS}", names.len()),
        ));
    }
    names
        .iter()
        .map(|(raw, line)| {
            let name: String = raw.chars().take(OUT_NAME_LEN).collect();
            let (sign, bare) = match name.chars().next() {
                Some('-' | '_' | 'm' | 'M') => (-1.0, &name[1..]),
                _ => (1.0, name.as_str()),
            };
            let channel = Channel::lookup(bare).ok_or_else(|| {
                InputError::invalid(file, Some(*line), "OutList", format!("{raw} is not an available output channel"))
            })?;
            let invalid = channel.rule().invalid(spec);
            let (name, units) = match (invalid, channel) {
                (true, Channel::Spn2ALzb3) => ("INVALID".to_string(), "CHANNEL".to_string()),
                (true, _) => (name, "INVALID".to_string()),
                (false, _) => (name, channel.units().to_string()),
            };
            Ok(OutParam { name, channel, sign, units, invalid })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(list: &[&str]) -> Vec<(String, usize)> {
        list.iter().enumerate().map(|(i, n)| (n.to_string(), 100 + i)).collect()
    }

    #[test]
    fn catalogue_is_indexed_by_allouts() {
        assert_eq!(CATALOGUE.len(), Channel::COUNT);
        for (i, c) in CATALOGUE.iter().enumerate() {
            assert_eq!(c.channel.index(), i);
            assert_eq!(Channel::from_index(i), Some(c.channel));
        }
        assert_eq!(Channel::Wave9Azi.index(), 533);
        assert_eq!(Channel::RootMyc1.units(), "(kN\u{B7}m)");
        assert_eq!(Channel::LSSTipAxa.units(), "(deg/sec2)");
    }

    #[test]
    fn names_and_aliases_are_unique() {
        let mut all: Vec<String> = Vec::new();
        for c in CATALOGUE {
            all.push(c.name.to_ascii_uppercase());
            all.extend(c.aliases.iter().map(|a| a.to_string()));
        }
        let n = all.len();
        all.sort();
        all.dedup();
        assert_eq!(all.len(), n);
    }

    #[test]
    fn alias_consts_agree_with_lookup() {
        assert_eq!(Channel::RotSpeed, Channel::LSSTipVxa);
        assert_eq!(Channel::lookup("BldPitch1"), Some(Channel::BldPitch1));
        assert_eq!(Channel::RotTorq, Channel::LSShftMxa);
        assert_eq!(Channel::YawPos, Channel::YawPzn);
    }

    #[test]
    fn no_name_begins_with_a_sign_character() {
        // ChckOutLst strips a leading -, _, m or M before the look-up; that is exact only
        // because no FAST v7 channel name or alias begins with one of them.
        for c in CATALOGUE {
            for n in std::iter::once(c.name).chain(c.aliases.iter().copied()) {
                assert!(!n.starts_with(['-', '_', 'm', 'M']), "{n}");
            }
        }
    }

    #[test]
    fn aliases_and_case() {
        assert_eq!(Channel::lookup("rotthrust"), Some(Channel::LSShftFxa));
        assert_eq!(Channel::lookup("NACYAW"), Some(Channel::YawPzn));
        assert_eq!(Channel::lookup("YawPos"), Some(Channel::YawPzn));
        assert_eq!(Channel::lookup("GenPwr"), Some(Channel::GenPwr));
        assert_eq!(Channel::lookup("Time"), None);
    }

    #[test]
    fn sign_prefixes_negate() {
        let p = resolve(&names(&["-TipDxc1", "_RotSpeed", "mGenPwr", "MYawPzn", "RotPwr"]), &OutChannelSpec::default(), Path::new("d.fst")).unwrap();
        assert_eq!(p.iter().map(|p| p.sign).collect::<Vec<_>>(), vec![-1.0, -1.0, -1.0, -1.0, 1.0]);
        assert_eq!(p[0].channel, Channel::TipDxc1);
        assert_eq!(p[0].name, "-TipDxc1");
        assert_eq!(p[3].channel, Channel::YawPzn);
        let mut all = vec![0.0; Channel::COUNT];
        all[Channel::TipDxc1.index()] = 2.5;
        assert_eq!(p[0].value(&all), -2.5);
        // Only one prefix is removed.
        assert!(resolve(&names(&["--TipDxc1"]), &OutChannelSpec::default(), Path::new("d.fst")).is_err());
    }

    #[test]
    fn unknown_name_is_an_error_at_its_line() {
        let e = resolve(&names(&["RotSpeed", "Bogus"]), &OutChannelSpec::default(), Path::new("d.fst")).unwrap_err();
        assert_eq!(e.line, Some(101));
        assert_eq!(e.to_string(), "d.fst:101: OutList Bogus is not an available output channel");
        // Names are cut to FAST's 10 characters before the look-up.
        let p = resolve(&names(&["-HorWndDirXYZ"]), &OutChannelSpec::default(), Path::new("d.fst")).unwrap();
        assert_eq!((p[0].name.as_str(), p[0].channel), ("-HorWndDir", Channel::HorWndDir));
        assert!(resolve(&names(&["RotSpeedABC"]), &OutChannelSpec::default(), Path::new("d.fst")).is_err());
    }

    #[test]
    fn too_many_channels() {
        let list: Vec<&str> = std::iter::repeat("RotSpeed").take(201).collect();
        let e = resolve(&names(&list), &OutChannelSpec::default(), Path::new("d.fst")).unwrap_err();
        assert_eq!(e.line, Some(300));
        assert!(resolve(&names(&list[..200]), &OutChannelSpec::default(), Path::new("d.fst")).is_ok());
    }

    #[test]
    fn invalid_rules() {
        let two = OutChannelSpec { NumBl: 2, NBlGages: 2, NTwGages: 1, CompAero: false, ..OutChannelSpec::default() };
        let list = names(&[
            "TipDxc3", "TeetPya", "Spn2ALxb1", "Spn3ALxb1", "TwHt1ALxt", "TwHt2ALxt", "WindVxi", "RotCp", "WaveElev",
            "Fair1Ten", "Spn1ALxb3", "Spn2ALzb3", "RotSpeed",
        ]);
        let p = resolve(&list, &two, Path::new("d.fst")).unwrap();
        let inv: Vec<bool> = p.iter().map(|p| p.invalid).collect();
        assert_eq!(inv, vec![true, false, false, true, false, true, true, true, true, true, true, true, false]);
        assert_eq!(p[0].units, "INVALID");
        assert_eq!((p[11].name.as_str(), p[11].units.as_str()), ("INVALID", "CHANNEL"));
        assert_eq!(p[12].units, "(rpm)");
        let mut all = vec![1.0; Channel::COUNT];
        all[0] = 0.0;
        assert_eq!(p[0].value(&all), 0.0);
        assert_eq!(p[12].value(&all), 1.0);

        let three = OutChannelSpec { NumBl: 3, NBlGages: 9, NTwGages: 9, CompHydro: true, NWaveKin: 1, NumLines: 3, ..OutChannelSpec::default() };
        let list = names(&["TipDxc3", "TeetPya", "Spn9ALxb3", "Wave1Vxi", "Wave2Vxi", "Fair3Ten", "Anch4Ang", "WaveElev"]);
        let inv: Vec<bool> = resolve(&list, &three, Path::new("d.fst")).unwrap().iter().map(|p| p.invalid).collect();
        assert_eq!(inv, vec![false, true, false, false, true, false, true, false]);
    }
}
