//! Everything a run builds before its first time step, in one place: `curvefast check` and the
//! run both go through [`prepare`], so that "deck OK" cannot disagree with whether the run
//! starts.
//!
//! FAST v7's order of initialisation: Input (the deck and every file it names), SetParameters,
//! Coeff and InitBlDefl (the turbine, [`crate::model::Turbine::from_deck`]), the controllers
//! (Pitch.ipt, Spd_Trq.dat and the other user files, [`ServoDyn`]), AD_Init (the AeroDyn
//! elements, airfoil tables and the hub-height or full-field wind with its `.sum`), the output
//! list and format, and the time loop's Initialize. Nothing here writes a file: the run writes
//! its `.ech`, `.fsm`, `.opt`, `.elm` and `.out` around it.

use std::path::Path;

use super::deck_forcing::DeckForcing;
use super::driver::{sweep_aero_flags, InitialState, Perturbation};
use super::{check_supported, MemorySink, RunConfig, Simulation};
use crate::aero::{AeroConfig, AeroDyn};
use crate::control::bladed::ControllerSpec;
use crate::control::ServoDyn;
use crate::input::deck::Deck;
use crate::model::Turbine;
use crate::output::calcouts::OutputParams;
use crate::output::channels::OutParam;
use crate::output::fortran_fmt::FortranFormat;
use crate::structure::params::StructParams;

/// A deck read, checked and built to the state of FAST at the top of its time loop.
pub struct PreparedRun {
    pub deck: Deck,
    pub turbine: Turbine,
    /// The time loop at t = 0 with its initial states.
    pub sim: Simulation,
    /// AeroDyn (when CompAero) and the controllers.
    pub forcing: DeckForcing,
    /// The resolved OutList.
    pub channels: Vec<OutParam>,
    /// OutFmt parsed.
    pub out_format: FortranFormat,
}

/// Reads the deck at `deck_path` and builds everything its run needs ([`prepare_deck`]).
pub fn prepare(deck_path: &Path, controller: Option<&ControllerSpec>) -> crate::Result<PreparedRun> {
    prepare_deck(Deck::load(deck_path)?, &Perturbation::default(), controller)
}

/// Builds the run of a loaded deck: the checks of every stage of FAST's initialisation, in its
/// order (see the module doc), with the initial state changed by `perturbation` (zero for a
/// plain run).
pub fn prepare_deck(deck: Deck, perturbation: &Perturbation, controller: Option<&ControllerSpec>) -> crate::Result<PreparedRun> {
    build(deck, perturbation, controller).map_err(|(deck, e)| cite_variables(&deck, e))
}

/// An error whose message names deck variables but not where they are, with the file and line
/// of each (primary and AeroDyn files), or else the files the inputs come from.
pub fn cite_variables(deck: &Deck, e: crate::Error) -> crate::Error {
    let cite = |m: &str| -> String {
        let fst = &deck.primary;
        if m.contains(&format!("{}:", fst.path.display())) {
            return m.to_string();
        }
        let mut seen = Vec::new();
        for w in m.split(|c: char| !(c.is_ascii_alphanumeric() || c == '_')) {
            if w.len() < 2 || seen.iter().any(|(s, _)| s == w) {
                continue;
            }
            if let Some(l) = fst.line_of(w) {
                seen.push((w.to_string(), format!("{w} at {}:{l}", fst.path.display())));
            } else if let Some((ad, l)) = deck.aerodyn.as_ref().and_then(|ad| ad.line_of(w).map(|l| (ad, l))) {
                seen.push((w.to_string(), format!("{w} at {}:{l}", ad.path.display())));
            }
        }
        if seen.is_empty() {
            let mut files = vec![fst.path.display().to_string(), deck.paths.tower.display().to_string()];
            for b in &deck.paths.blades {
                let b = b.display().to_string();
                if !files.contains(&b) {
                    files.push(b);
                }
            }
            files.extend(deck.paths.furl.iter().chain(&deck.paths.platform).map(|p| p.display().to_string()));
            files.push(deck.paths.aerodyn.display().to_string());
            format!("{m} (inputs of {})", files.join(", "))
        } else {
            format!("{m} ({})", seen.into_iter().map(|(_, c)| c).collect::<Vec<_>>().join("; "))
        }
    };
    match e {
        crate::Error::Unsupported(m) => crate::Error::Unsupported(cite(&m)),
        crate::Error::Inconsistent(m) => crate::Error::Inconsistent(cite(&m)),
        other => other,
    }
}

fn build(deck: Deck, perturbation: &Perturbation, controller: Option<&ControllerSpec>) -> Result<PreparedRun, (Deck, crate::Error)> {
    match build_parts(&deck, perturbation, controller) {
        Ok(parts) => Ok(parts.with_deck(deck)),
        Err(e) => Err((deck, e)),
    }
}

/// A [`PreparedRun`] before it owns its deck.
struct Parts {
    turbine: Turbine,
    sim: Simulation,
    forcing: DeckForcing,
    channels: Vec<OutParam>,
    out_format: FortranFormat,
}

impl Parts {
    fn with_deck(self, deck: Deck) -> PreparedRun {
        let Parts { turbine, sim, forcing, channels, out_format } = self;
        PreparedRun { deck, turbine, sim, forcing, channels, out_format }
    }
}

fn build_parts(deck: &Deck, perturbation: &Perturbation, controller: Option<&ControllerSpec>) -> crate::Result<Parts> {
    let fst = &deck.primary;
    check_supported(fst)?;
    let ad_in = deck.aerodyn.as_ref().ok_or_else(|| {
        crate::Error::Input(fst.error("ADFile", "names no AeroDyn input (the run needs one, whatever CompAero says)".to_string()))
    })?;
    let turbine = Turbine::from_deck(deck)?;
    super::warnings::warn_absurd(deck, &turbine);
    let p = StructParams::from_turbine(&turbine);
    let op = OutputParams {
        TwrFlexL: turbine.tower.TwrFlexL,
        AzimB1Up: turbine.conf.AzimB1Up,
        AvgNrmTpRd: turbine.conf.AvgNrmTpRd,
        ProjArea: turbine.conf.ProjArea,
        TipRad: turbine.conf.TipRad,
        ShftGagL: turbine.output.ShftGagL,
        BldGagNd: turbine.output.BldGagNd.clone(),
        TwrGagNd: turbine.output.TwrGagNd.clone(),
    };
    let mut init = InitialState::from_turbine(&turbine, p.NumBl);
    init.perturb(perturbation);
    let InitialState { q0, qd0, dofs, inputs } = init;

    if fst.Furling && deck.furl.is_none() {
        return Err(crate::Error::Input(fst.error("FurlFile", "names no furl file, and Furling = True needs one".to_string())));
    }
    let servo = ServoDyn::from_turbine_with(&turbine, fst, controller)?;
    let aero = if fst.CompAero {
        let mut cfg = AeroConfig::fast_initial(&turbine.conf.PreCone, turbine.conf.HubRad, turbine.conf.TipRad);
        cfg.sweep_aero = sweep_aero_flags(deck)?;
        let params = crate::aero::AeroParams::from_turbine(&turbine).ok_or_else(|| {
            crate::Error::Unsupported("CompAero = True but the turbine holds no AeroDyn inputs".into())
        })?;
        Some(AeroDyn::new(params, crate::inflow::Wind::read(&ad_in.Wind)?, &cfg)?)
    } else {
        None
    };
    let forcing = DeckForcing::new(aero, servo, &p, turbine.conf.FASTHH);

    let channels = deck.resolve_outputs()?;
    let out_format = FortranFormat::parse(&fst.OutFmt)
        .map_err(|e| crate::Error::Input(fst.error("OutFmt", format!("is not a Fortran format: {e}"))))?;
    let cfg = RunConfig { DT: fst.DT, TMax: fst.TMax, TStart: fst.TStart, DecFact: fst.DecFact.max(1) as u64, SttsTime: fst.SttsTime };
    if !(fst.DT > 0.0 && fst.DT.is_finite()) {
        return Err(fst.error("DT", format!("must be a positive time step, found {}", fst.DT)).into());
    }
    let sim = Simulation::new(p, op, dofs, &q0, &qd0, inputs, cfg)?;
    Ok(Parts { turbine, sim, forcing, channels, out_format })
}

/// What `curvefast check` runs: [`prepare`] and [`PreparedRun::start_up_step`]. Ok means the
/// run of this deck starts (whatever writing its output files may meet).
pub fn check(deck_path: &Path, controller: Option<&ControllerSpec>) -> crate::Result<PreparedRun> {
    let mut run = prepare(deck_path, controller)?;
    run.start_up_step()?;
    Ok(run)
}

impl PreparedRun {
    /// The first time step into memory, nothing written: what `check` runs so that the initial
    /// state's loads (wind at t = 0, every element's angle of attack in its airfoil table, the
    /// controllers' first call) are known to be computable. Returns the time reached.
    pub fn start_up_step(&mut self) -> crate::Result<f64> {
        let mut sink = MemorySink::default();
        let r = self.sim.step(&mut self.forcing, &mut sink);
        r.map_err(|e| cite_inputs(&self.deck, e))
    }
}

/// A simulation error in a structural DOF, with the deck inputs behind that DOF: its switch in
/// the primary file (file and line) and the file holding its mass and stiffness. Other errors
/// pass unchanged.
pub fn cite_inputs(deck: &Deck, e: crate::Error) -> crate::Error {
    let crate::Error::Sim(mut s) = e else { return e };
    let fst = &deck.primary;
    let file = |p: &Path| p.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
    let blade = |k: usize| deck.paths.blades.get(k).map(|p| file(p)).unwrap_or_default();
    let dof = s.dof.as_str();
    let (flag, props) = match dof {
        "DOF_TFA1" => ("TwFADOF1", file(&deck.paths.tower)),
        "DOF_TFA2" => ("TwFADOF2", file(&deck.paths.tower)),
        "DOF_TSS1" => ("TwSSDOF1", file(&deck.paths.tower)),
        "DOF_TSS2" => ("TwSSDOF2", file(&deck.paths.tower)),
        "DOF_Yaw" => ("YawDOF", "YawSpr, YawDamp, NacYIner".into()),
        "DOF_GeAz" => ("GenDOF", "GenIner, HubIner and the blade masses".into()),
        "DOF_DrTr" => ("DrTrDOF", "DTTorSpr, DTTorDmp".into()),
        "DOF_Teet" => ("TeetDOF", "the teeter spring and damper".into()),
        "DOF_RFrl" | "DOF_TFrl" => (if dof == "DOF_RFrl" { "RFrlDOF" } else { "TFrlDOF" }, deck.paths.furl.as_deref().map(file).unwrap_or_default()),
        "DOF_Sg" | "DOF_Sw" | "DOF_Hv" | "DOF_R" | "DOF_P" | "DOF_Y" => ("PtfmModel", deck.paths.platform.as_deref().map(file).unwrap_or_default()),
        d if d.starts_with("DOF_BF(") || d.starts_with("DOF_BE(") || d.starts_with("DOF_BT(") => {
            let k = d[7..].split(',').next().and_then(|n| n.parse::<usize>().ok()).unwrap_or(1);
            let flag = if d.starts_with("DOF_BE(") {
                "EdgeDOF"
            } else if d.starts_with("DOF_BT(") {
                "TorsDOF"
            } else if d.ends_with(",2)") {
                "FlapDOF2"
            } else {
                "FlapDOF1"
            };
            (flag, blade(k.saturating_sub(1)))
        }
        _ => return crate::Error::Sim(s),
    };
    let at = fst.line_of(flag).map(|l| format!("{}:{l}", fst.path.display())).unwrap_or_else(|| fst.path.display().to_string());
    s.dof = format!("{dof} (switched on by {flag}, {at}; its mass and stiffness from {props})");
    crate::Error::Sim(s)
}
