//! FAST v7's output-channel catalogue and OutList resolution (`ChckOutLst`, FAST_IO.f90).
//!
//! Every quantity FAST v7 can write to the `.out` file is one [`Channel`]; its discriminant is
//! FAST v7.00.01a's `AllOuts` index (the named parameters of module `Output` in FAST_Mods.f90,
//! `Time = 0` to `Wave9Azi = 533`), then CurveFAST's blade torsion DOF `Q_BT1`, `QD_BT1`,
//! `QD2_BT1`, ... `QD2_BT3` = 534-542, then the 453 channels FAST v7.01 added (543-995). Each channel carries the units string that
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

mod table;
pub use table::*;

/// Whether `name` (sign prefix allowed) is one of the 453 output channels FAST v7.01 added
/// (indices 543-995 of the catalogue; a deck naming one is at least a v7.01 deck)
/// against v7.00 (FAST_Mods.f90): `Spn<1-9>{FL,TD,RD}<x,y,z>b<1-3>`,
/// `TwHt<1-9>{FL,TD,RD}<x,y,z>t`, `TwHt<1-9>{TP,RP}<x,y,z>i` and `Q_`/`QD_`/`QD2_` of FAST's DOFs.
pub fn is_v701_channel(name: &str) -> bool {
    let u = name.to_ascii_uppercase();
    let b = u.as_bytes();
    let digit = |c: u8| (b'1'..=b'9').contains(&c);
    let xyz = |c: u8| matches!(c, b'X' | b'Y' | b'Z');
    let spn_twht = |u: &str, b: &[u8]| {
        if u.len() == 9 && u.starts_with("SPN") {
            digit(b[3]) && matches!(&u[4..6], "FL" | "TD" | "RD") && xyz(b[6]) && b[7] == b'B' && (b'1'..=b'3').contains(&b[8])
        } else if u.len() == 9 && u.starts_with("TWHT") {
            digit(b[4])
                && xyz(b[7])
                && ((matches!(&u[5..7], "FL" | "TD" | "RD") && b[8] == b'T') || (matches!(&u[5..7], "TP" | "RP") && b[8] == b'I'))
        } else {
            false
        }
    };
    let dof = |d: &str| {
        matches!(d, "TEET" | "DRTR" | "GEAZ" | "RFRL" | "TFRL" | "YAW" | "TFA1" | "TSS1" | "TFA2" | "TSS2" | "SG" | "SW" | "HV" | "R" | "P" | "Y")
            || (d.len() == 4 && d.starts_with('B') && (b'1'..=b'3').contains(&d.as_bytes()[1]) && matches!(&d[2..], "E1" | "F1" | "F2"))
    };
    let q = |u: &str| ["QD2_", "QD_", "Q_"].iter().any(|p| u.strip_prefix(p).is_some_and(dof));
    let bare = |u: &str| spn_twht(u, u.as_bytes()) || q(u);
    bare(&u) || (matches!(b.first(), Some(b'-' | b'_' | b'M')) && bare(&u[1..]))
}

pub mod groups;

/// The short name CalcOuts and the writers use: `outs[Ch::RotSpeed]`.
pub use Channel as Ch;

impl Channel {
    /// Number of channels, `Time` included: FAST's `AllOuts(0:533)` and CurveFAST's
    /// torsion-DOF displacement, velocity and acceleration per blade (534-542) and the
    /// channels of FAST v7.01 (543-995).
    pub const COUNT: usize = CATALOGUE.len();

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

    /// Units as FAST v7.02's ChckOutLst writes them: v7.00's with `s` for `sec` (`(s)`,
    /// `(m/s)`, `(m/s^2)`, `(deg/s)`, `(deg/s^2)`); the v7.01 channels have v7.02's already.
    pub fn units_v702(self) -> String {
        units_v702(self.units())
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

/// A v7.00 units string spelled as FAST v7.02 writes it (see [`Channel::units_v702`]).
pub fn units_v702(units: &str) -> String {
    units.replace("(sec)", "(s)").replace("/sec^2)", "/s^2)").replace("/sec2)", "/s^2)").replace("/sec)", "/s)")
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

/// The OutParams of a FAST v7.02 deck: its header units as v7.02 spells them (INVALID as it was).
pub fn with_v702_units(params: Vec<OutParam>) -> Vec<OutParam> {
    params.into_iter().map(|p| OutParam { units: if p.invalid { p.units } else { p.channel.units_v702() }, ..p }).collect()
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
    }

    #[test]
    fn v702_units_spell_seconds_s() {
        let u = |c: Channel| c.units_v702();
        assert_eq!((u(Channel::Time), u(Channel::TipALxb1), u(Channel::TeetVya)), ("(s)".into(), "(m/s^2)".into(), "(deg/s)".into()));
        assert_eq!((u(Channel::LSSTipAxa), u(Channel::PtfmTVxt), u(Channel::LSSTipVxa)), ("(deg/s^2)".into(), "(m/s)".into(), "(rpm)".into()));
        assert_eq!((u(Channel::RootMzc1), u(Channel::QD2_B1F1), u(Channel::Spn1FLxb1)), ("(kN\u{B7}m)".into(), "(m/s^2)".into(), "(kN)".into()));
    }

    #[test]
    fn a_v701_channel_is_named_as_such() {
        assert!(is_v701_channel("TwHt1TPxi") && is_v701_channel("-Spn2FLyb3") && !is_v701_channel("TipDxb1"));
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
