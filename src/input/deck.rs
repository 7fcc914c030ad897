//! The whole deck: the primary file and every file it names, read in the order of FAST's
//! `Input()` and checked as `Input()` checks them.
//!
//! Each named file is resolved relative to the file that names it ([`paths::resolve`]: back
//! slashes, case-insensitive fallback). Files are read only when FAST reads them: the platform
//! file when PtfmModel != 0, the furling file when Furling, the linearization file when
//! AnalMode = 2 (and ADAMSPrep != 2), never the ADAMS file (this program builds no ADAMS
//! datasets; ADAMSPrep 2/3 is reported at run time). The same blade file named for several
//! blades is read once and shared, as FAST does.
//!
//! The AeroDyn file is read whatever CompAero says, as FAST's `AeroInput` is: the structural
//! model is discretized at AeroDyn's blade elements (BldNodes, RNodes) even without
//! aerodynamic loads, so [`Deck::aerodyn`] is always `Some` after [`Deck::load`].
//!
//! Not read here: the noise file (CompNoise; no noise model in this program, its path is only
//! resolved so that a missing file is reported).
#![allow(non_snake_case)]

use std::path::{Path, PathBuf};

use crate::error::InputError;
use crate::input::aerodyn::{AeroDynInput, InfModel, StallMod};
use crate::input::blade::BladeFile;
use crate::input::fst::PrimaryFile;
use crate::input::furl::FurlFile;
use crate::input::linear::{LinContext, LinearFile};
use crate::input::paths;
use crate::input::platform::{PlatformFile, PtfmContext};
use crate::input::tower::TowerFile;
use crate::channels::{self, OutChannelSpec, OutParam};

/// The resolved paths of every file the deck names and this program reads (or checks).
#[derive(Debug, Clone, PartialEq)]
pub struct DeckPaths {
    pub tower: PathBuf,
    /// One per blade (the same path may appear several times).
    pub blades: Vec<PathBuf>,
    pub aerodyn: PathBuf,
    pub furl: Option<PathBuf>,
    pub platform: Option<PathBuf>,
    pub linear: Option<PathBuf>,
    /// Resolved only when CompNoise (the file itself is not read).
    pub noise: Option<PathBuf>,
}

/// A FAST v7 deck read and checked.
#[derive(Debug, Clone)]
pub struct Deck {
    /// The primary file as given.
    pub fst_path: PathBuf,
    pub primary: PrimaryFile,
    pub tower: TowerFile,
    /// One per blade, NumBl entries (equal when the deck names the same file).
    pub blades: Vec<BladeFile>,
    /// Present when Furling.
    pub furl: Option<FurlFile>,
    /// Present when PtfmModel != 0.
    pub platform: Option<PlatformFile>,
    /// Present when AnalMode = 2.
    pub linear: Option<LinearFile>,
    /// The AeroDyn input and the files it names; always read (see the module doc).
    pub aerodyn: Option<AeroDynInput>,
    pub paths: DeckPaths,
}

/// Resolves a file name read from the primary file at its recorded line.
fn resolve(p: &PrimaryFile, variable: &str, name: &str) -> Result<PathBuf, InputError> {
    let line = p.line_of(variable).unwrap_or(0);
    paths::resolve(&p.path, line, variable, name)
}

impl Deck {
    /// Reads the primary file at `fst_path` and every file it names, and checks the deck as
    /// FAST's `Input()` does. The first problem found is returned.
    pub fn load(fst_path: &Path) -> Result<Deck, InputError> {
        let primary = PrimaryFile::read(fst_path)?;
        let adams_prep = primary.ADAMSPrep;

        // GetPtfm, then GetFurl, then GetTower, as in Input().
        let (platform, platform_path) = if primary.PtfmModel != 0 {
            let path = resolve(&primary, "PtfmFile", &primary.PtfmFile)?;
            (Some(PlatformFile::read(&path, &PtfmContext::from(&primary))?), Some(path))
        } else {
            (None, None)
        };
        let (furl, furl_path) = if primary.Furling {
            let path = resolve(&primary, "FurlFile", &primary.FurlFile)?;
            (Some(FurlFile::read(&path)?), Some(path))
        } else {
            (None, None)
        };
        let tower_path = resolve(&primary, "TwrFile", &primary.TwrFile)?;
        let tower = TowerFile::read_for(&tower_path, adams_prep)?;

        let aerodyn_path = resolve(&primary, "ADFile", &primary.ADFile)?;
        let aerodyn = AeroDynInput::read(&aerodyn_path)?;

        // Blades: a file named again for the next blade is not read again.
        let mut blades: Vec<BladeFile> = Vec::with_capacity(primary.NumBl);
        let mut blade_paths = Vec::with_capacity(primary.NumBl);
        for k in 0..primary.NumBl {
            let var = format!("BldFile({})", k + 1);
            let path = resolve(&primary, &var, &primary.BldFile[k])?;
            let b = match blade_paths.iter().position(|q| q == &path) {
                Some(j) => blades[j].clone(),
                None => BladeFile::read_for(&path, adams_prep)?,
            };
            blades.push(b);
            blade_paths.push(path);
        }

        let noise_path =
            if primary.CompNoise { Some(resolve(&primary, "NoiseFile", &primary.NoiseFile)?) } else { None };

        let (linear, linear_path) = if primary.AnalMode == 2 && adams_prep != 2 {
            let path = resolve(&primary, "LinFile", &primary.LinFile)?;
            (Some(LinearFile::read(&path, &LinContext::from(&primary))?), Some(path))
        } else {
            (None, None)
        };

        let deck = Deck {
            fst_path: fst_path.to_path_buf(),
            primary,
            tower,
            blades,
            furl,
            platform,
            linear,
            aerodyn: Some(aerodyn),
            paths: DeckPaths {
                tower: tower_path,
                blades: blade_paths,
                aerodyn: aerodyn_path,
                furl: furl_path,
                platform: platform_path,
                linear: linear_path,
                noise: noise_path,
            },
        };
        deck.validate()?;
        Ok(deck)
    }

    /// The cross-file checks of FAST's `Input()` (those within one file are made by its reader).
    pub fn validate(&self) -> Result<(), InputError> {
        let p = &self.primary;

        // Without a platform file TwrDraft is 0: FAST only checks TwrRBHt >= 0 then, but a rigid
        // base at or above the tower top leaves no flexible tower (TwrFlexL <= 0).
        if self.platform.is_none() && p.TwrRBHt >= p.TowerHt {
            return Err(p.error(
                "TwrRBHt",
                format!("must be less than TowerHt + TwrDraft ({} with no platform file), found {}", p.TowerHt, p.TwrRBHt),
            ));
        }

        if let Some(ad) = &self.aerodyn {
            // Input(): the tail-fin airfoil must exist (TFinNFoil is 1 when there is no furling file).
            if let Some(f) = &self.furl {
                if f.TFinNFoil < 1 || f.TFinNFoil as usize > ad.NumFoil {
                    return Err(f.error(
                        "TFinNFoil",
                        format!("must be between 1 and NumFoil ({}, inclusive), found {}", ad.NumFoil, f.TFinNFoil),
                    ));
                }
            }
            for v in &p.BldGagNd {
                if *v < 1 || *v as usize > ad.BldNodes {
                    return Err(p.error(
                        "BldGagNd",
                        format!("values must be between 1 and {} (BldNodes, inclusive), found {v}", ad.BldNodes),
                    ));
                }
            }
            // FAST v7 skips the PSpnElN line and checks its default, 1; a value written there is
            // checked the same way so that a deck meant for a later FAST is not silently accepted.
            if let Some(v) = p.PSpnElN {
                if v < 1 || v as usize > ad.BldNodes {
                    return Err(p.error(
                        "PSpnElN",
                        format!("must be between 1 and {} (BldNodes, inclusive), found {v}", ad.BldNodes),
                    ));
                }
            }
        }

        if p.AnalMode == 2 && p.ADAMSPrep != 2 {
            self.check_linearization()?;
        }

        // ChckOutLst: every name must be a channel of FAST's catalogue.
        self.resolve_outputs()?;
        Ok(())
    }

    /// What FAST's ChckOutLst needs to know of the turbine to flag invalid channels.
    pub fn out_channel_spec(&self) -> OutChannelSpec {
        let p = &self.primary;
        let (hydro, nwk, nlines) = match &self.platform {
            Some(pf) => (
                pf.CompHydro,
                pf.monopile.as_ref().map(|m| m.NWaveKin).or(pf.floating.as_ref().map(|f| f.NWaveKin)).unwrap_or(0),
                pf.floating.as_ref().map(|f| f.NumLines).unwrap_or(0),
            ),
            None => (false, 0, 0),
        };
        OutChannelSpec { CompHydro: hydro, NWaveKin: nwk, NumLines: nlines, ..OutChannelSpec::from_primary(p) }
    }

    /// The output list resolved against FAST's channel catalogue (ChckOutLst), with the
    /// header units of the deck's revision (v7.02 spells `sec` as `s`).
    pub fn resolve_outputs(&self) -> Result<Vec<OutParam>, InputError> {
        let names: Vec<(String, usize)> = self.primary.OutList.iter().map(|c| (c.name.clone(), c.line)).collect();
        let params = channels::resolve(&names, &self.out_channel_spec(), &self.primary.path)?;
        Ok(if self.primary.revision == crate::input::fst::DeckRevision::V702 { channels::with_v702_units(params) } else { params })
    }

    /// The conditions FAST's `Input()` puts on a deck to be linearized (AnalMode = 2).
    fn check_linearization(&self) -> Result<(), InputError> {
        let p = &self.primary;
        let fail = |var: &str, msg: &str| Err(p.error(var, format!("FAST can't linearize {msg}")));
        if p.YCMode != 0 {
            return fail("YCMode", "a model with yaw control enabled; set YCMode to 0");
        }
        if p.TYawManS <= p.TMax {
            return fail("TYawManS", "a model with time-varying controls; set TYawManS > TMax");
        }
        if p.PCMode != 0 {
            return fail("PCMode", "a model with pitch control enabled; set PCMode to 0");
        }
        if !p.GenTiStr {
            return fail("GenTiStr", "a model with time-varying controls; set GenTiStr to True and TimGenOn to 0.0");
        }
        if p.TimGenOn != 0.0 {
            return fail("TimGenOn", "a model with time-varying controls; set GenTiStr to True and TimGenOn to 0.0");
        }
        if !p.GenTiStp {
            return fail("GenTiStp", "a model with time-varying controls; set GenTiStp to True and TimGenOf > TMax");
        }
        if p.TimGenOf <= p.TMax {
            return fail("TimGenOf", "a model with time-varying controls; set GenTiStp to True and TimGenOf > TMax");
        }
        if p.THSSBrDp <= p.TMax {
            return fail("THSSBrDp", "a model during a high-speed shaft brake shutdown event; set THSSBrDp > TMax");
        }
        for k in 0..p.NumBl {
            let n = k + 1;
            if p.TTpBrDp[k] <= p.TMax {
                return Err(p.error(
                    &format!("TTpBrDp({n})"),
                    format!("FAST can't linearize a model with time-varying controls; set TTpBrDp({n}) > TMax"),
                ));
            }
            if p.TBDepISp[k] <= 10.0 * p.RotSpeed {
                return Err(p.error(
                    &format!("TBDepISp({n})"),
                    format!("FAST can't linearize a model with time-varying controls; set TBDepISp({n}) >> RotSpeed"),
                ));
            }
            if p.TPitManS[k] <= p.TMax {
                return Err(p.error(
                    &format!("TPitManS({n})"),
                    format!("FAST can't linearize a model with time-varying controls; set TPitManS({n}) > TMax"),
                ));
            }
        }
        if p.CompNoise {
            return fail("CompNoise", "a model and compute noise at the same time; set CompNoise to False");
        }
        if let Some(pf) = &self.platform {
            let hydro = pf.monopile.as_ref().map(|m| &m.waves).or(pf.floating.as_ref().map(|f| &f.waves));
            if pf.CompHydro && hydro.is_some_and(|w| w.WaveMod != 0) {
                return Err(pf.error("WaveMod", "FAST can't linearize a model with incident wave kinematics; set WaveMod to 0"));
            }
            if let Some(f) = &pf.floating {
                if f.RdtnTMax != 0.0 {
                    return Err(pf.error(
                        "RdtnTMax",
                        "FAST can't linearize a model with wave radiation damping; set RdtnTMax to 0.0",
                    ));
                }
            }
        }
        if let (Some(ad), true) = (&self.aerodyn, p.CompAero) {
            if ad.StallMod == StallMod::Beddoes {
                return Err(InputError::invalid(
                    &ad.path,
                    ad.line_of("StallMod"),
                    "StallMod",
                    "FAST can't linearize the model when dynamic stall is engaged; set StallMod to STEADY",
                ));
            }
            if ad.InfModel == InfModel::Dynin {
                return Err(InputError::invalid(
                    &ad.path,
                    ad.line_of("InfModel"),
                    "InfModel",
                    "FAST can't linearize the model when DYNamic INflow is engaged; set InfModel to EQUIL",
                ));
            }
        }
        if let Some(ad) = &self.aerodyn {
            if ad.AToler > 1.0e-6 {
                // FAST tightens AToler itself (the model must use Deck::effective_atoler).
                log::info!(
                    "{}: AToler changed from {} to 1E-6 in order to reduce numerical errors during FAST linearization",
                    ad.path.display(),
                    ad.AToler
                );
            }
        }
        Ok(())
    }

    /// The AeroDyn induction tolerance FAST uses: with AnalMode 2 `Input()` lowers AToler to
    /// 1E-6 when it is larger; otherwise AeroDyn's own value.
    pub fn effective_atoler(&self) -> Option<f64> {
        self.aerodyn.as_ref().map(|ad| if self.primary.AnalMode == 2 { ad.AToler.min(1.0e-6) } else { ad.AToler })
    }

    /// Output channel names with their lines in the primary file.
    pub fn out_list(&self) -> impl Iterator<Item = (&str, usize)> {
        self.primary.OutList.iter().map(|c| (c.name.as_str(), c.line))
    }

    /// The text of FAST's echo file `<RootName>.ech` for this deck: the primary file's values,
    /// then those of each file read, in FAST's layout (descriptions are the deck's own).
    pub fn echo_text(&self) -> String {
        let mut out: Vec<String> = self.primary.echo_header();
        out.extend(self.primary.echo.iter().cloned());
        let mut section = |title: String, lines: &[String]| {
            out.push(String::new());
            out.push(String::new());
            out.push(title);
            out.push(String::new());
            out.extend(lines.iter().cloned());
        };
        if let Some(pf) = &self.platform {
            section(format!("Platform input data from file \"{}\":", pf.path.display()), &pf.echo);
        }
        if let Some(f) = &self.furl {
            section(format!("Furling input data from file \"{}\":", f.path.display()), &f.echo);
        }
        section(format!("Tower input data from file \"{}\":", self.tower.path.display()), &self.tower.echo);
        for (k, b) in self.blades.iter().enumerate() {
            if k > 0 && self.paths.blades[k] == self.paths.blades[k - 1] {
                continue;
            }
            section(format!("Blade {} input data from file \"{}\":", k + 1, b.path.display()), &b.echo);
        }
        if let Some(l) = &self.linear {
            section(format!("FAST linearization input data from file \"{}\":", l.path.display()), &l.echo);
        }
        let mut s = out.join("\r\n");
        s.push_str("\r\n");
        s
    }

    /// Writes the echo file `<RootName>.ech` when the primary file's Echo is true (as FAST does
    /// while reading); returns the path written, or `None` when Echo is false.
    pub fn write_echo(&self) -> crate::Result<Option<PathBuf>> {
        if !self.primary.Echo {
            return Ok(None);
        }
        let path = self.echo_path();
        self.write_echo_to(&path)?;
        Ok(Some(path))
    }

    /// Writes the echo text to `path` (a run passes its staged `NAME.partial`).
    pub fn write_echo_to(&self, path: &Path) -> crate::Result<()> {
        let bytes: Vec<u8> = self.echo_text().chars().map(|c| if (c as u32) < 256 { c as u8 } else { b'?' }).collect();
        std::fs::write(path, bytes).map_err(|e| crate::Error::io(path, e))
    }

    /// `<RootName>.ech`, where FAST writes the echo file (RootName is the primary file's path
    /// without its extension).
    pub fn echo_path(&self) -> PathBuf {
        self.fst_path.with_extension("ech")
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
    channels::resolve(&names, &OutChannelSpec::from_primary(p), &p.path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn deck(n: u32) -> PathBuf {
        Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("legacy_inputs/fast-v7.00.01a-certtest/Test{n:02}.fst"))
    }

    #[test]
    fn loads_furling_deck() {
        let d = Deck::load(&deck(15)).unwrap();
        assert!(d.furl.is_some());
        assert_eq!(d.blades.len(), d.primary.NumBl);
        assert!(d.linear.is_none() && d.platform.is_none());
    }

    #[test]
    fn loads_linearization_deck() {
        let d = Deck::load(&deck(14)).unwrap();
        assert_eq!(d.primary.AnalMode, 2);
        assert!(d.linear.is_some());
    }

    #[test]
    fn echo_text_lists_files() {
        let d = Deck::load(&deck(1)).unwrap();
        let e = d.echo_text();
        assert!(e.contains("Tower input data from file"));
        assert_eq!(e.matches("Blade 1 input data from file").count(), 1);
        assert!(!e.contains("Blade 2 input data"), "the shared blade file is echoed once");
        assert!(e.contains("  DT"));
        assert_eq!(d.echo_path().extension().unwrap(), "ech");
    }
}
