//! Running a deck end to end: load and check every input file, build the turbine, the
//! aerodynamics and the controllers, run the time loop and write `ROOT.out` (and the
//! summaries) beside the deck, as `FAST.exe DECK.fst` does.

use std::path::{Path, PathBuf};

use super::{MemorySink, OutFileSink, OutputSink, RunReport};
use crate::output::guard::{RunLock, Staged};
use crate::output::calcouts::AllOuts;
use crate::output::out_file::OutFile;

/// Where a run writes (the deck's directory and root name unless told otherwise) and what
/// else it does. The default runs the deck as FAST does.
#[derive(Debug, Clone, Default)]
pub struct RunOptions {
    /// Directory for the outputs (default: the deck's directory).
    pub out_dir: Option<PathBuf>,
    /// A tiny change of the initial state (ensembles, [`super::ensemble`]); none by default.
    pub perturbation: Perturbation,
    /// Also keep the output channels in memory at full f64 precision ([`RunOutcome::series`]).
    pub keep_series: bool,
    /// A Bladed-style controller library replacing the deck's `DLL_FileName` / `DLL_InFile`.
    pub controller: Option<crate::control::bladed::ControllerSpec>,
    /// Set (to the signal's number, e.g. by a SIGINT/SIGTERM handler) to stop the run after
    /// the current step; the outputs are closed with the rows written so far.
    pub stop: Option<std::sync::Arc<std::sync::atomic::AtomicUsize>>,
    /// Stop after this many time steps (the start of a run, for the mutated-deck corpus);
    /// `None`, the default, runs to TMax.
    pub max_steps: Option<u64>,
}

/// What a finished run produced.
#[derive(Debug, Clone)]
pub struct RunOutcome {
    /// The time-series file (`ROOT.out`).
    pub out_file: PathBuf,
    pub report: RunReport,
    /// With [`RunOptions::keep_series`]: the `.out` channels unrounded (path `ROOT.out`, no
    /// header lines), to compare runs closer than the file's four digits.
    pub series: Option<OutFile>,
}

/// A deterministic, physically meaningless change of a run's initial state, to tell the
/// chaotic channels of a deck from the rest: rounding-level causes (compiler, precision) move
/// a faithful run about this much. Zero, the default, leaves the run untouched.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Perturbation {
    /// Relative change of the initial (or fixed) rotor speed: QD(DOF_GeAz) x (1 + rot_speed_rel).
    pub rot_speed_rel: f64,
    /// Added to the initial azimuth Q(DOF_GeAz), rad.
    pub azimuth: f64,
}

impl Perturbation {
    pub fn is_zero(&self) -> bool {
        self.rot_speed_rel == 0.0 && self.azimuth == 0.0
    }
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

    /// Applies a [`Perturbation`] to the generator azimuth DOF's initial displacement and
    /// velocity. With GenDOF off the perturbed speed is the fixed speed of the whole run.
    pub fn perturb(&mut self, d: &Perturbation) {
        use crate::structure::params::DOF_GeAz;
        if d.is_zero() {
            return;
        }
        self.qd0[DOF_GeAz] *= 1.0 + d.rot_speed_rel;
        // Keep the azimuth in [0, 2pi) as the time loop does.
        self.q0[DOF_GeAz] = (self.q0[DOF_GeAz] + d.azimuth).rem_euclid(std::f64::consts::TAU);
    }
}

/// The `.out` writer, and with [`RunOptions::keep_series`] a copy of the rows in memory.
struct RunSink {
    /// The text `.out` (OutFileFmt 1 or 3).
    file: Option<OutFileSink>,
    memory: Option<MemorySink>,
    /// The rows of the `.outb` (OutFileFmt 2 or 3), written at the end as FAST does.
    binary: Option<BinarySink>,
}

impl OutputSink for RunSink {
    fn row(&mut self, time: f64, outs: &AllOuts) -> crate::Result<()> {
        if let Some(f) = self.file.as_mut() {
            f.row(time, outs)?;
        }
        if let Some(m) = self.memory.as_mut() {
            m.row(time, outs)?;
        }
        if let Some(b) = self.binary.as_mut() {
            b.row(time, outs);
        }
        Ok(())
    }
}

/// Collects the `.outb` rows in single precision, as FAST's AllOutData holds them.
struct BinarySink {
    channels: Vec<crate::output::channels::OutParam>,
    first_time: Option<f64>,
    rows: Vec<Vec<f32>>,
}

impl BinarySink {
    fn row(&mut self, time: f64, outs: &AllOuts) {
        self.first_time.get_or_insert(time);
        self.rows.push(self.channels.iter().map(|c| c.value(&outs.values) as f32).collect());
    }

    /// WrBinOutput, after the time loop (or after a failure, with the rows so far).
    fn write(&self, path: &Path, desc: &str, dt: f64) -> crate::Result<()> {
        let names: Vec<String> = self.channels.iter().map(|c| c.name.clone()).collect();
        let units: Vec<String> = self.channels.iter().map(|c| c.units.clone()).collect();
        crate::output::outb::write(path, desc, &names, &units, self.first_time.unwrap_or(0.0), dt, &self.rows)
    }
}

/// The rows of a [`MemorySink`] as an [`OutFile`] (columns, the time first), for
/// [`crate::post::compare`].
fn series_of(m: MemorySink, path: &Path, title: &str) -> OutFile {
    let mut names = vec!["Time".to_string()];
    let mut units = vec!["(s)".to_string()];
    names.extend(m.channels.iter().map(|c| c.name.clone()));
    units.extend(m.channels.iter().map(|c| c.units.clone()));
    let mut columns = vec![m.times];
    for i in 0..m.channels.len() {
        columns.push(m.rows.iter().map(|r| r[i]).collect());
    }
    OutFile { path: path.to_path_buf(), header_lines: Vec::new(), title: title.to_string(), names, units, columns, tab_delimited: true, crlf: false }
}

/// Runs a deck as FAST v7 does: reads and checks every file and builds the turbine, AeroDyn
/// and the controllers ([`super::prepare::prepare_deck`], the same function `check` calls),
/// writes the echo, the summary (`ROOT.fsm`) when SumPrint and AeroDyn's `.opt`, and marches in
/// time writing `ROOT.out`. A run that stops (SimError) keeps the rows written before it.
pub fn run_deck(deck_path: &Path, opts: &RunOptions) -> crate::Result<RunOutcome> {
    use crate::input::deck::Deck;
    use crate::output::out_file::{OutColumn, OutHeader, OutWriter};

    let deck = Deck::load(deck_path)?;
    let root = output_root(deck_path, opts);
    if let Some(dir) = root.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(|e| crate::Error::io(dir, e))?;
        }
    }
    // One run per output root at a time; every output goes to NAME.partial and is renamed
    // into place (output::guard). The lock comes first so that the echo is covered too.
    let _lock = RunLock::acquire(&root, deck_path)?;
    // FAST writes DECK.ech while it reads, so it exists even for a deck the run then refuses;
    // it is complete once read, so it is renamed into place at once.
    if deck.primary.Echo {
        let ech = Staged::new(&deck.echo_path());
        deck.write_echo_to(ech.partial())?;
        ech.commit()?;
    }
    let super::prepare::PreparedRun { deck, turbine: t, mut sim, mut forcing, channels: params, out_format: fmt } =
        super::prepare::prepare_deck(deck, &opts.perturbation, opts.controller.as_ref())?;
    let fst = &deck.primary;
    let mut staged: Vec<Staged> = Vec::new();
    if fst.SumPrint {
        let fsm = Staged::new(&root.with_extension("fsm"));
        crate::output::summary::write_summary(fsm.partial(), &t)?;
        staged.push(fsm);
    }
    if let Some(ad) = forcing.aero.as_ref() {
        let opt = Staged::new(&root.with_extension("opt"));
        write_opt(ad, opt.partial())?;
        staged.push(opt);
    }
    if let Some(ad) = forcing.aero.as_ref().filter(|ad| ad.writes_elm()) {
        let elm = Staged::new(&root.with_extension("elm"));
        forcing.elm = Some(open_elm(ad, elm.partial())?);
        staged.push(elm);
    }

    let out_file = root.with_extension("out");
    let v702 = fst.revision == crate::input::fst::DeckRevision::V702;
    let header = OutHeader { v702, ..OutHeader::new(&fst.FTitle, fst.TabDelim, fmt) };
    let columns: Vec<OutColumn> = params.iter().map(OutColumn::from).collect();
    let memory = opts.keep_series.then(|| MemorySink { channels: params.clone(), ..Default::default() });
    let binary = fst.OutFileFmt.binary().then(|| BinarySink { channels: params.clone(), first_time: None, rows: Vec::new() });
    let file = if fst.OutFileFmt.text() {
        let out = Staged::new(&out_file);
        let writer = OutWriter::create(out.partial(), &header, &columns)?;
        staged.push(out);
        Some(OutFileSink::new(params, writer))
    } else {
        None
    };
    let mut sink = RunSink { file, memory, binary };

    let result = match opts.max_steps {
        None => sim.run_until(&mut forcing, &mut sink, opts.stop.as_deref()),
        Some(n) => sim.run_steps(n, &mut forcing, &mut sink),
    };
    // Close every output and rename it into place, also after a stop: the final names then
    // hold this run's rows up to the stop. The `.outb` is written at the end, as FAST does.
    let RunSink { file, memory, binary } = sink;
    let closed = file.map_or(Ok(()), |f| f.writer.finish().map(drop));
    let written_binary = match &binary {
        Some(b) => {
            let outb = Staged::new(&root.with_extension("outb"));
            let desc = format!("{} {}", header.generated_line(), header.aero_line());
            let w = b.write(outb.partial(), &desc, fst.DT * fst.DecFact.max(1) as f64);
            staged.push(outb);
            w
        }
        None => Ok(()),
    };
    let induction = forcing.aero.as_ref().is_some_and(|a| a.params.wake != crate::aero::params::IndModel::None);
    drop(forcing);
    let committed: crate::Result<Vec<PathBuf>> = staged.into_iter().map(Staged::commit).collect();
    let out_file = if fst.OutFileFmt.text() { out_file } else { root.with_extension("outb") };
    let report = result
        .map_err(|e| match e {
            crate::Error::Sim(mut s) => {
                s.reason = format!("{}; {} rows kept in {}", s.reason, sim.rows_written(), out_file.display());
                crate::Error::Sim(s)
            }
            e => e,
        })
        .map_err(|e| super::prepare::cite_inputs(&deck, e))?;
    closed?;
    written_binary?;
    committed?;
    if induction && opts.max_steps.is_none() {
        let cp = sim.outs[crate::channels::Channel::RotCp];
        if let Some(w) = super::warnings::rotor_cp_warning(cp, sim.time()) {
            log::warn!("{}: {w}", deck_path.display());
        }
    }
    let series = memory.map(|m| series_of(m, &out_file, &fst.FTitle));
    Ok(RunOutcome { out_file, report, series })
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::structure::params::{DOF_GeAz, MAXDOF};

    fn state(az: f64, speed: f64) -> InitialState {
        let mut s = InitialState { q0: [0.0; MAXDOF], qd0: [0.0; MAXDOF], dofs: Default::default(), inputs: Default::default() };
        s.q0[DOF_GeAz] = az;
        s.qd0[DOF_GeAz] = speed;
        s.q0[0] = 0.25;
        s
    }

    #[test]
    fn perturbation_moves_only_the_rotor_and_zero_moves_nothing() {
        let mut s = state(1.5, 6.0);
        s.perturb(&Perturbation::default());
        assert_eq!((s.q0, s.qd0), (state(1.5, 6.0).q0, state(1.5, 6.0).qd0));
        s.perturb(&Perturbation { rot_speed_rel: 1e-9, azimuth: 2e-9 });
        assert_eq!(s.qd0[DOF_GeAz], 6.0 * (1.0 + 1e-9));
        assert_eq!(s.q0[DOF_GeAz], 1.5 + 2e-9);
        assert_eq!(s.q0[0], 0.25);
        assert_eq!(s.qd0.iter().filter(|v| **v != 0.0).count(), 1);
        // The azimuth stays in [0, 2pi), as the time loop keeps it.
        let mut s = state(std::f64::consts::TAU - 1e-10, 6.0);
        s.perturb(&Perturbation { azimuth: 1e-9, ..Default::default() });
        assert!(s.q0[DOF_GeAz] >= 0.0 && s.q0[DOF_GeAz] < 1e-9);
    }
}
