//! Running a deck end to end: load and check every input file, build the turbine, the
//! aerodynamics and the controllers, run the time loop and write `ROOT.out` (and the
//! summaries) beside the deck, as `FAST.exe DECK.fst` does.

use std::path::{Path, PathBuf};

use crate::input::blade::BladeFile;
use crate::input::fst::PrimaryFile;
use crate::input::paths;
use crate::input::tower::TowerFile;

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

/// The structural input files of a deck, read and checked.
#[derive(Debug, Clone)]
pub struct LoadedDeck {
    pub fst: PrimaryFile,
    pub tower: TowerFile,
    pub blades: Vec<BladeFile>,
}

/// The output root of a deck: `dir/Test01` for `dir/Test01.fst`.
pub fn output_root(deck: &Path, opts: &RunOptions) -> PathBuf {
    let stem = deck.file_stem().map(|s| s.to_os_string()).unwrap_or_else(|| "fast".into());
    let dir = opts.out_dir.clone().unwrap_or_else(|| deck.parent().map(Path::to_path_buf).unwrap_or_default());
    dir.join(stem)
}

/// Reads the primary file and the tower and blade files it names, with FAST's checks.
pub fn load_deck(deck: &Path) -> crate::Result<LoadedDeck> {
    let fst = PrimaryFile::read(deck)?;
    let line = |v: &str| fst.line_of(v).unwrap_or(0);
    let twr = paths::resolve(deck, line("TwrFile"), "TwrFile", &fst.TwrFile)?;
    let tower = TowerFile::read_for(&twr, fst.ADAMSPrep)?;
    let mut blades = Vec::with_capacity(fst.NumBl);
    for (k, name) in fst.BldFile.iter().enumerate().take(fst.NumBl) {
        let var = format!("BldFile({})", k + 1);
        let path = paths::resolve(deck, line(&var), &var, name)?;
        blades.push(BladeFile::read_for(&path, fst.ADAMSPrep)?);
    }
    Ok(LoadedDeck { fst, tower, blades })
}

/// Runs a deck as FAST v7 does. Until the turbine model (SetParameters, Coeff) and
/// AeroDyn are connected to the time loop, this loads and checks the deck and then returns
/// [`crate::Error::Unsupported`] saying that simulation is not available yet.
pub fn run_deck(deck: &Path, opts: &RunOptions) -> crate::Result<RunOutcome> {
    let loaded = load_deck(deck)?;
    check_supported(&loaded.fst)?;
    let root = output_root(deck, opts);
    log::info!(
        "{}: deck read and checked ({} blades, {} tower nodes); outputs would go to {}.out",
        deck.display(),
        loaded.fst.NumBl,
        loaded.fst.TwrNodes,
        root.display()
    );
    Err(crate::Error::Unsupported(format!(
        "{}: time-domain simulation is not available yet (the deck was read and checked; the turbine \
         model and the aerodynamics are not yet connected to the time loop)",
        deck.display()
    )))
}
