//! Running a deck end to end: load and check every input file, build the turbine, the
//! aerodynamics and the controllers, run the time loop and write `ROOT.out` (and the
//! summaries) beside the deck, as `FAST.exe DECK.fst` does.

use std::path::{Path, PathBuf};


use super::{check_supported, RunReport};

/// Where a run writes: the deck's directory and root name unless told otherwise.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Directory for the outputs (default: the deck's directory).
    pub out_dir: Option<PathBuf>,
}

/// What a finished run produced.
#[derive(Debug, Clone)]
pub struct RunOutcome {
    /// The time-series file (`ROOT.out`).
    pub out_file: PathBuf,
    pub report: RunReport,
}


/// The output root of a deck: `dir/Test01` for `dir/Test01.fst`.
pub fn output_root(deck: &Path, opts: &RunOptions) -> PathBuf {
    let stem = deck.file_stem().map(|s| s.to_os_string()).unwrap_or_else(|| "fast".into());
    let dir = opts.out_dir.clone().unwrap_or_else(|| deck.parent().map(Path::to_path_buf).unwrap_or_default());
    dir.join(stem)
}


/// CurveFAST: the SweepAero flag of each blade's CurveFAST section (fem::ext), false for a
/// FAST blade file without one, so FAST decks keep AeroDyn's numbers. Errors in the section
/// name the blade file and line.
pub fn sweep_aero_flags(deck: &crate::input::deck::Deck) -> crate::Result<Vec<bool>> {
    deck.blades
        .iter()
        .zip(&deck.paths.blades)
        .map(|(b, path)| match &b.curve_ext {
            Some(raw) => Ok(crate::fem::ext::parse_curve_ext(path, raw)?.SweepAero),
            None => Ok(false),
        })
        .collect()
}

/// A CurveFAST deck: some blade file carries the CurveFAST section. Such decks take CurveFAST's
/// AeroDyn changes (appendix C: dynamic inflow off below 9 m/s of mean wind instead of 8); FAST
/// decks keep AeroDyn's.
pub fn is_curvefast(deck: &crate::input::deck::Deck) -> bool {
    deck.blades.iter().any(|b| b.curve_ext.is_some())
}

/// The state a run starts from, as FAST's initialisation sets it: displacements, velocities
/// and DOF switches (InitBlDefl, tower-top displacements, azimuth, rotor speed, ...) and the
/// initial control inputs (blade pitch, neutral yaw).
#[derive(Debug, Clone)]
pub struct InitialState {
    pub q0: [f64; crate::structure::params::MAXDOF],
    pub qd0: [f64; crate::structure::params::MAXDOF],
    pub dofs: crate::structure::params::Dofs,
    pub inputs: crate::structure::rths::StructInputs,
}

impl InitialState {
    /// From the turbine's initial conditions, for its first `num_bl` blades.
    pub fn from_turbine(t: &crate::model::Turbine, num_bl: usize) -> Self {
        use crate::structure::params::MAXDOF;
        let ic = t.initial_conditions();
        let mut s = InitialState {
            q0: [0.0; MAXDOF],
            qd0: [0.0; MAXDOF],
            dofs: Default::default(),
            inputs: crate::structure::rths::StructInputs { YawNeut: t.yaw.YawNeut, YawRateNeut: t.yaw.YawRateNeut, ..Default::default() },
        };
        for i in 0..ic.Q.len().min(MAXDOF) {
            s.q0[i] = ic.Q[i];
            s.qd0[i] = ic.QD[i];
            s.dofs.DOF_Flag[i] = ic.DOF_FlagInit[i];
        }
        for (k, b) in t.cont.BlPitch.iter().enumerate().take(num_bl) {
            s.inputs.BlPitch[k] = *b;
        }
        s
    }
}

/// Runs a deck as FAST v7 does: reads and checks every file (Deck::load), builds the
/// turbine (SetParameters, Coeff, InitBlDefl), AeroDyn and the controllers, writes the
/// summary (`ROOT.fsm`) when SumPrint, and marches in time writing `ROOT.out`. A run that stops
/// (SimError) keeps the rows written before it.
pub fn run_deck(deck_path: &Path, opts: &RunOptions) -> crate::Result<RunOutcome> {
    use crate::aero::{AeroConfig, AeroDyn};
    use crate::control::ServoDyn;
    use crate::input::deck::Deck;
    use crate::model::Turbine;
    use crate::output::calcouts::OutputParams;
    use crate::output::fortran_fmt::FortranFormat;
    use crate::output::out_file::{OutColumn, OutHeader, OutWriter};
    use crate::structure::params::StructParams;

    let deck = Deck::load(deck_path)?;
    // FAST writes DECK.ech while it reads, so it exists even for a deck the run then refuses.
    deck.write_echo()?;
    let fst = &deck.primary;
    check_supported(fst)?;
    let ad_in = deck.aerodyn.as_ref().ok_or_else(|| crate::Error::Unsupported("the deck has no AeroDyn input".into()))?;
    let t = Turbine::from_deck(&deck)?;
    let root = output_root(deck_path, opts);
    if let Some(dir) = root.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(|e| crate::Error::io(dir, e))?;
        }
    }
    if fst.SumPrint {
        let fsm = root.with_extension("fsm");
        crate::output::summary::write_summary(&fsm, &t)?;
    }

    let p = StructParams::from_turbine(&t);
    let op = OutputParams {
        TwrFlexL: t.tower.TwrFlexL,
        AzimB1Up: t.conf.AzimB1Up,
        AvgNrmTpRd: t.conf.AvgNrmTpRd,
        ProjArea: t.conf.ProjArea,
        TipRad: t.conf.TipRad,
        ShftGagL: t.output.ShftGagL,
        BldGagNd: t.output.BldGagNd.clone(),
        TwrGagNd: t.output.TwrGagNd.clone(),
    };
    let InitialState { q0, qd0, dofs, inputs } = InitialState::from_turbine(&t, p.NumBl);

    let furl = if fst.Furling {
        let f = deck.furl.as_ref().ok_or_else(|| crate::Error::Unsupported("Furling = True but the deck has no furl file".into()))?;
        Some(crate::control::params::DeckFurl::from_furl_file(f))
    } else {
        None
    };
    let servo = ServoDyn::from_primary(fst, furl)?;
    let aero = if fst.CompAero {
        let mut cfg = AeroConfig::fast_initial(&t.conf.PreCone, t.conf.HubRad, t.conf.TipRad);
        cfg.sweep_aero = sweep_aero_flags(&deck)?;
        let mut params = crate::aero::AeroParams::from_input(ad_in)?;
        if is_curvefast(&deck) {
            // Larwood (2009) appendix C: CurveFAST raised AeroDyn's DYNIN switch from 8 to 9 m/s.
            params.dynin_min_mean_wind = crate::aero::params::DYNIN_MIN_MEAN_WIND_CURVEFAST;
        }
        let ad = AeroDyn::new(params, crate::inflow::Wind::read(&ad_in.Wind)?, &cfg)?;
        write_opt(&ad, &root.with_extension("opt"))?;
        Some(ad)
    } else {
        None
    };
    let mut forcing = super::deck_forcing::DeckForcing::new(aero, servo, &p, t.conf.FASTHH);
    if let Some(ad) = forcing.aero.as_ref().filter(|ad| ad.writes_elm()) {
        forcing.elm = Some(open_elm(ad, &root.with_extension("elm"))?);
    }

    let params = deck.resolve_outputs()?;
    let out_file = root.with_extension("out");
    let fmt = FortranFormat::parse(&fst.OutFmt)
        .map_err(|e| crate::Error::Input(fst.error("OutFmt", format!("is not a Fortran format: {e}"))))?;
    let header = OutHeader::new(&fst.FTitle, fst.TabDelim, fmt);
    let columns: Vec<OutColumn> = params.iter().map(OutColumn::from).collect();
    let writer = OutWriter::create(&out_file, &header, &columns)?;
    let mut sink = super::OutFileSink::new(params, writer);

    let cfg = super::RunConfig { DT: fst.DT, TMax: fst.TMax, TStart: fst.TStart, DecFact: fst.DecFact.max(1) as u64, SttsTime: fst.SttsTime };
    let mut sim = super::Simulation::new(p, op, dofs, &q0, &qd0, inputs, cfg)?;
    let result = sim.run(&mut forcing, &mut sink);
    let report = result?;
    Ok(RunOutcome { out_file, report })
}

/// AeroDyn's `.elm` element file with its header (ElemOpen); rows follow at each output time.
fn open_elm(ad: &crate::aero::AeroDyn, path: &Path) -> crate::Result<(PathBuf, std::io::BufWriter<std::fs::File>)> {
    let now = chrono::Local::now();
    let (date, time) = (now.format("%d-%b-%Y").to_string(), now.format("%H:%M:%S").to_string());
    let banner = format!("{}(v{})", crate::PROGRAM_NAME, crate::PROGRAM_VERSION);
    let mut w = std::io::BufWriter::new(std::fs::File::create(path).map_err(|e| crate::Error::io(path, e))?);
    ad.write_elm_header(&mut w, &banner, &date, &time, "\r\n").map_err(|e| crate::Error::io(path, e))?;
    Ok((path.to_path_buf(), w))
}

/// AeroDyn's `.opt` summary beside the `.out`, as AeroDyn writes it at initialisation.
fn write_opt(ad: &crate::aero::AeroDyn, path: &Path) -> crate::Result<()> {
    let now = chrono::Local::now();
    let (date, time) = (now.format("%d-%b-%Y").to_string(), now.format("%H:%M:%S").to_string());
    let mut w = std::io::BufWriter::new(std::fs::File::create(path).map_err(|e| crate::Error::io(path, e))?);
    ad.write_opt(&mut w, crate::aero::output::AERODYN_VERSION, &date, &time, "\r\n")
        .and_then(|_| std::io::Write::flush(&mut w))
        .map_err(|e| crate::Error::io(path, e))
}
