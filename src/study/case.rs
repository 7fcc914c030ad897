//! Cases of a study: expansion into variants × wind speeds × seeds, each case's deck written
//! into its own folder, the run, and the status file that lets an interrupted study restart.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use super::edit;
use super::file::{Change, Study, WindSource};
use crate::error::{Error, InputError, Result};

/// A variant: the baseline (no change) or one factor of one variation.
#[derive(Debug, Clone, PartialEq)]
pub struct Variant {
    /// Folder name.
    pub id: String,
    /// Index into `Study::variations`; None for the baseline.
    pub variation: Option<usize>,
    pub factor: f64,
    /// Index into `Study::decks` for a whole-deck variant (then `variation` is None).
    pub deck: Option<usize>,
}

/// One run: a variant at a wind speed with one wind file (seed).
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    /// 0-based, the Slurm / AWS Batch array index.
    pub index: usize,
    pub variant: usize,
    pub speed: f64,
    /// Index into `Study::speeds`.
    pub speed_index: usize,
    pub seed: String,
    pub dir: PathBuf,
}

/// All variants and cases of a study, in a fixed order (variants, then speeds, then seeds).
#[derive(Debug, Clone)]
pub struct Plan {
    pub variants: Vec<Variant>,
    pub cases: Vec<Case>,
}

fn slug(s: &str) -> String {
    let mut out: String = s.chars().map(|c| if c.is_ascii_alphanumeric() { c.to_ascii_lowercase() } else { '_' }).collect();
    while out.contains("__") {
        out = out.replace("__", "_");
    }
    out.trim_matches('_').to_string()
}

/// A number for file names: `12` for 12.0, `12.5` otherwise.
pub fn label(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e9 {
        format!("{}", v as i64)
    } else {
        format!("{v}")
    }
}

impl Plan {
    /// Expands a study. A factor of exactly 1 is the baseline itself, run once.
    pub fn new(study: &Study) -> Plan {
        let mut variants = vec![Variant { id: "baseline".into(), variation: None, factor: 1.0, deck: None }];
        variants.extend(super::decks::variants(study));
        for (k, v) in study.variations.iter().enumerate() {
            for &f in &v.factors {
                if f != 1.0 {
                    variants.push(Variant { id: format!("v{}_{}_x{}", k + 1, slug(&v.name), label(f)), variation: Some(k), factor: f, deck: None });
                }
            }
        }
        let seeds: Vec<String> = match &study.wind {
            WindSource::Files { seeds, .. } | WindSource::Turbulence { seeds, .. } => seeds.clone(),
            _ => vec![String::new()],
        };
        let mut cases = Vec::new();
        for (vi, v) in variants.iter().enumerate() {
            for (si, &speed) in study.speeds.iter().enumerate() {
                for seed in &seeds {
                    let name = if seed.is_empty() { format!("ws{}", label(speed)) } else { format!("ws{}_s{}", label(speed), slug(seed)) };
                    cases.push(Case {
                        index: cases.len(),
                        variant: vi,
                        speed,
                        speed_index: si,
                        seed: seed.clone(),
                        dir: study.out_dir.join("cases").join(&v.id).join(name),
                    });
                }
            }
        }
        Plan { variants, cases }
    }

    /// The variant index of a variation's factor (the baseline for factor 1).
    pub fn variant_of(&self, variation: usize, factor: f64) -> usize {
        if factor == 1.0 {
            return 0;
        }
        self.variants.iter().position(|v| v.variation == Some(variation) && v.factor == factor).unwrap_or(0)
    }
}

/// What a case's folder records about its last run.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct Status {
    pub ok: bool,
    pub reason: Option<String>,
    /// Everything the case's inputs depend on; a different fingerprint means "run again".
    pub fingerprint: String,
    /// The `.out` file, relative to the case folder.
    pub out_file: Option<String>,
    pub seconds: f64,
    /// Why a finished run's loads are suspect (its structural model left its small-angle
    /// range); the case still counts in the summary, which lists it.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub warning: Option<String>,
}

pub const STATUS_FILE: &str = "case.json";

/// The inputs a case depends on, as text.
pub fn fingerprint(study: &Study, plan: &Plan, case: &Case) -> String {
    let v = &plan.variants[case.variant];
    let change = v.variation.map(|k| format!("{:?}", study.variations[k].change));
    let deck = v.deck.map(|k| format!("|deck={}:{:?}", study.decks[k].fst(study).display(), study.decks[k].source)).unwrap_or_default();
    // A turbulent case depends on its field's TurbSim input, not on where the table sits.
    let wind = match &study.wind {
        WindSource::Turbulence { spec, .. } => format!("Turbulence({:?})", spec.input_text(case.speed, &case.seed)),
        w => format!("{w:?}"),
    };
    deck + &format!(
        "v2|base={}|blade={:?}|fem={:?}/{}/{}|wind={}|set={:?}|set_ad={:?}|change={:?}x{}|speed={}|seed={}",
        study.base.display(),
        study.blade,
        study.fem,
        study.fem_polynomials,
        study.track_modes,
        wind,
        study.set.iter().map(|s| (&s.variable, &s.value)).collect::<Vec<_>>(),
        study.set_aerodyn.iter().map(|s| (&s.variable, &s.value)).collect::<Vec<_>>(),
        change,
        v.factor,
        case.speed,
        case.seed
    )
}

/// The case's recorded status, if any.
pub fn read_status(case: &Case) -> Option<Status> {
    let text = std::fs::read_to_string(case.dir.join(STATUS_FILE)).ok()?;
    serde_json::from_str(&text).ok()
}

/// True when the case ran to the end with the inputs it would have now, and its output exists.
pub fn is_finished(study: &Study, plan: &Plan, case: &Case) -> bool {
    read_status(case).is_some_and(|s| {
        s.ok && s.fingerprint == fingerprint(study, plan, case) && s.out_file.as_ref().is_some_and(|o| case.dir.join(o).exists())
    })
}

fn read_text(path: &Path) -> Result<String> {
    // Legacy decks are ASCII or Latin-1: bytes map to chars one to one.
    Ok(crate::input::grammar::read_text_limited(path, crate::input::grammar::MAX_INPUT_FILE)?)
}

fn write_text(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|e| Error::io(path, e))
}

fn file_name(p: &Path) -> String {
    p.file_name().map(|s| s.to_string_lossy().to_string()).unwrap_or_else(|| "file".into())
}

fn study_err(study: &Study, line: usize, key: &str, msg: String) -> Error {
    Error::Input(InputError::invalid(&study.path, (line > 0).then_some(line), key, msg))
}

/// The file a column variation edits: "blade", "tower", "aerodyn", or a file name of the deck.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Target {
    Blades,
    Tower,
    AeroDyn,
}

fn target_of(study: &Study, line: usize, file: &str, blades: &[PathBuf], tower: &Path, ad: &Path) -> Result<Target> {
    let f = file.to_ascii_lowercase();
    match f.as_str() {
        "blade" | "blades" => return Ok(Target::Blades),
        "tower" => return Ok(Target::Tower),
        "aerodyn" => return Ok(Target::AeroDyn),
        _ => {}
    }
    let same = |p: &Path| file_name(p).eq_ignore_ascii_case(file.rsplit(['/', '\\']).next().unwrap_or(file));
    if blades.iter().any(|b| same(b)) {
        Ok(Target::Blades)
    } else if same(tower) {
        Ok(Target::Tower)
    } else if same(ad) {
        Ok(Target::AeroDyn)
    } else {
        Err(study_err(study, line, "file", format!("\"{file}\" is none of blade, tower, aerodyn or the deck's blade, tower and AeroDyn files")))
    }
}

/// Writes the case's deck into its folder: the `.fst` with the study's settings and its file
/// names pointing at the case's blade, tower and AeroDyn files (or, for files the case leaves
/// alone, at the originals by absolute path); the edited blade files, regenerated through
/// CurveFEM when the study names a CurveFEM input; the AeroDyn file with the case's wind file;
/// a steady hub-height wind file when the study asks for one; the base deck's `pitch.ipt`.
/// Returns the path of the case's `.fst`.
pub fn write_case_deck(study: &Study, plan: &Plan, case: &Case) -> Result<PathBuf> {
    let dir = &case.dir;
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let variant = &plan.variants[case.variant];
    // A whole-deck variant runs its own deck, blades as they are (no CurveFEM pass, no edits).
    let (base_owned, blade_override, fem) = match variant.deck {
        Some(k) => (study.decks[k].fst(study), None, None),
        None => (study.base.clone(), study.blade.clone(), study.fem.clone()),
    };
    let base = &base_owned;
    let deck = crate::input::deck::Deck::load(base)?;
    let variation = variant.variation.map(|k| &study.variations[k]);
    let ad_path = deck.paths.aerodyn.clone();
    let tower_path = deck.paths.tower.clone();
    let blade_paths: Vec<PathBuf> = match &blade_override {
        Some(b) => vec![b.clone(); deck.paths.blades.len()],
        None => deck.paths.blades.clone(),
    };
    let target = match variation.map(|v| (&v.change, v.line)) {
        Some((Change::Column { file, .. }, line)) => Some(target_of(study, line, file, &blade_paths, &tower_path, &ad_path)?),
        Some(_) => Some(Target::Blades),
        None => None,
    };

    // Blades: one file per distinct source.
    let mut blade_names: Vec<String> = Vec::new();
    let mut written: Vec<(PathBuf, String)> = Vec::new();
    for (k, src) in blade_paths.iter().enumerate() {
        if let Some((_, name)) = written.iter().find(|(p, _)| p == src) {
            blade_names.push(name.clone());
            continue;
        }
        let name = if written.is_empty() { file_name(src) } else { format!("B{}_{}", k + 1, file_name(src)) };
        let mut text = read_text(src)?;
        let mut edited = false;
        if let (Some(v), Some(Target::Blades)) = (variation, target) {
            let f = variant.factor;
            let r = match &v.change {
                Change::BladeGj => edit::multiply_column(&text, "GJStff", f).map(|x| x.0),
                Change::TipSweep => edit::scale_tip_sweep(&text, f),
                Change::SweepExponent => edit::scale_sweep_exponent(&text, f),
                Change::Column { column, .. } => edit::multiply_column(&text, column, f).map(|x| x.0),
            };
            text = r.map_err(|m| study_err(study, v.line, "vary", format!("{}: {m}", src.display())))?;
            edited = true;
        }
        let out = dir.join(&name);
        match &fem {
            Some(fem) => {
                let raw = dir.join(format!("edited_{name}"));
                write_text(&raw, &text)?;
                let reference = (edited && study.track_modes).then_some(src.as_path());
                text = regenerate_blade(fem, &raw, &out, study.fem_polynomials, reference)?;
            }
            None => {
                let blade = crate::input::blade::BladeFile::read(src)?;
                if edited && blade.curve_ext.is_some() {
                    return Err(study_err(
                        study,
                        variation.map(|v| v.line).unwrap_or(0),
                        "vary",
                        format!("edits {}, whose CurveFAST section would then be stale: name the blade's CurveFEM input with fem = \"...\"", src.display()),
                    ));
                }
            }
        }
        write_text(&out, &text)?;
        written.push((src.clone(), name.clone()));
        blade_names.push(name);
    }

    // Tower.
    let tower_name = if target == Some(Target::Tower) {
        let v = variation.expect("tower target implies a variation");
        let Change::Column { column, .. } = &v.change else { unreachable!("tower target comes from a column change") };
        let (t, _) = edit::multiply_column(&read_text(&tower_path)?, column, variant.factor)
            .map_err(|m| study_err(study, v.line, "column", format!("{}: {m}", tower_path.display())))?;
        let name = file_name(&tower_path);
        write_text(&dir.join(&name), &t)?;
        Some(name)
    } else {
        None
    };

    // AeroDyn file and wind.
    let mut ad = read_text(&ad_path)?;
    if target == Some(Target::AeroDyn) {
        let v = variation.expect("aerodyn target implies a variation");
        let Change::Column { column, .. } = &v.change else { unreachable!("aerodyn target comes from a column change") };
        ad = edit::multiply_column(&ad, column, variant.factor)
            .map_err(|m| study_err(study, v.line, "column", format!("{}: {m}", ad_path.display())))?
            .0;
    }
    for s in &study.set_aerodyn {
        ad = edit::set_value(&ad, &s.variable, &s.value).map_err(|m| study_err(study, s.line, &s.variable, format!("{m} in {}", ad_path.display())))?;
    }
    let wind: Option<String> = match &study.wind {
        WindSource::Steady { shear } => {
            let name = format!("steady_{}mps.hh", label(case.speed));
            let text = format!(
                "! Steady wind written by curvefast study: {} m/s, power-law shear exponent {}\n! Time  Wind   Wind  Vert.  Horiz.  Vert.  LinV   Gust\n! (s)   Speed  Dir    Speed  Shear   Shear  Shear  Speed\n  0.0   {}  0.0  0.0  0.0  {}  0.0  0.0\n  99999.0   {}  0.0  0.0  0.0  {}  0.0  0.0\n",
                case.speed, shear, case.speed, shear, case.speed, shear
            );
            write_text(&dir.join(&name), &text)?;
            Some(name)
        }
        WindSource::Files { template, .. } => {
            let name = template.replace("{speed}", &label(case.speed)).replace("{seed}", &case.seed);
            let p = crate::input::paths::joined(&study.path, &name);
            Some(std::path::absolute(&p).unwrap_or(p).display().to_string())
        }
        WindSource::Turbulence { spec, .. } => {
            let (bts, _) = super::turbulence::ensure(study, spec, case.speed, &case.seed)?;
            Some(std::path::absolute(&bts).unwrap_or(bts).display().to_string())
        }
        WindSource::Base => None,
    };
    let keep: &[&str] = if wind.is_some() { &["WindFile"] } else { &[] };
    ad = edit::absolute_file_names(&ad, &ad_path, keep);
    if let Some(w) = &wind {
        ad = edit::set_value(&ad, "WindFile", w).map_err(|m| Error::Unsupported(format!("{}: {m}", ad_path.display())))?;
    }
    let ad_name = file_name(&ad_path);
    write_text(&dir.join(&ad_name), &ad)?;

    // The primary file.
    let mut keep: Vec<String> = vec!["ADFile".into()];
    keep.extend((1..=blade_names.len()).map(|k| format!("BldFile({k})")));
    if tower_name.is_some() {
        keep.push("TwrFile".into());
    }
    let keep_ref: Vec<&str> = keep.iter().map(String::as_str).collect();
    let mut fst = edit::absolute_file_names(&read_text(base)?, base, &keep_ref);
    let set = |t: &str, var: &str, val: &str| edit::set_value(t, var, val).map_err(|m| Error::Unsupported(format!("{}: {m}", base.display())));
    fst = set(&fst, "ADFile", &ad_name)?;
    for (k, n) in blade_names.iter().enumerate() {
        fst = set(&fst, &format!("BldFile({})", k + 1), n)?;
    }
    if let Some(t) = &tower_name {
        fst = set(&fst, "TwrFile", t)?;
    }
    for s in &study.set {
        fst = match edit::set_value(&fst, &s.variable, &s.value) {
            Ok(t) => t,
            // CurveFAST's optional line: a FAST deck has none, so it goes after EdgeDOF.
            Err(_) if s.variable.eq_ignore_ascii_case("TorsDOF") => edit::insert_after(
                &fst,
                "EdgeDOF",
                &format!("{:<11} TorsDOF     - First torsional blade mode DOF (flag) [CurveFAST; added by curvefast study]", s.value),
            )
            .map_err(|m| study_err(study, s.line, &s.variable, format!("{m} in {}", base.display())))?,
            Err(m) => return Err(study_err(study, s.line, &s.variable, format!("{m} in {}", base.display()))),
        };
    }
    fst = add_outputs(&fst, &deck, study).map_err(|m| Error::Unsupported(format!("{}: {m}", base.display())))?;
    let fst_path = dir.join(file_name(base));
    write_text(&fst_path, &fst)?;

    // PitchCntrl reads pitch.ipt from the deck's folder.
    if let Some(p) = crate::input::paths::find_existing(&base.with_file_name("pitch.ipt")) {
        std::fs::copy(&p, dir.join(file_name(&p))).map_err(|e| Error::io(&p, e))?;
    }
    Ok(fst_path)
}

/// Adds the channels the summary needs (power, tip deflection, judged channels) to the
/// OutList when the deck does not write them: one line after the `OutList` heading.
fn add_outputs(fst: &str, deck: &crate::input::deck::Deck, study: &Study) -> std::result::Result<String, String> {
    let present: Vec<String> = deck.out_list().map(|(n, _)| n.to_ascii_lowercase()).collect();
    let mut missing: Vec<&str> = Vec::new();
    for n in std::iter::once(&study.power).chain(&study.tip).chain(study.channels.iter().map(|c| &c.name)) {
        if !present.contains(&n.to_ascii_lowercase()) && !missing.iter().any(|m| m.eq_ignore_ascii_case(n)) {
            missing.push(n);
        }
    }
    if missing.is_empty() {
        return Ok(fst.to_string());
    }
    let crlf = fst.contains("\r\n");
    let end = if crlf { "\r\n" } else { "\n" };
    let mut out = String::with_capacity(fst.len() + 80);
    let mut done = false;
    for line in fst.split_inclusive('\n') {
        out.push_str(line);
        if !done && crate::input::grammar::items(line).first().is_some_and(|i| !i.quoted && i.text.eq_ignore_ascii_case("OutList")) {
            out.push_str(&format!("\"{}\"    - channels the study summary needs (added by curvefast study){end}", missing.join(",")));
            done = true;
        }
    }
    if done {
        Ok(out)
    } else {
        Err("no OutList line to add the study's channels to".into())
    }
}

/// Runs CurveFEM (input `fem`) on the blade file `edited` and returns the CurveFAST blade file
/// text for `out`: the edited file with a fresh extension section, and with CurveFEM's fitted
/// polynomial mode shapes when `polynomials` (straight blades only). With a `reference` blade
/// (the unedited one), the four CurveFAST modes are those most like the reference's
/// ([`track_modes`]), so that every variant carries the same mode families.
pub fn regenerate_blade(fem: &Path, edited: &Path, out: &Path, polynomials: bool, reference: Option<&Path>) -> Result<String> {
    let mut input = crate::fem::io::read_input(fem)?;
    input.BldFile = edited.to_path_buf();
    input.OutBlade = Some(out.to_path_buf());
    let mut run = crate::fem::io::run(&input)?;
    if let Some(r) = reference {
        let mut ri = input.clone();
        ri.BldFile = r.to_path_buf();
        ri.OutBlade = None;
        let base = crate::fem::io::run(&ri)?;
        track_modes(&mut run, &base)?;
    }
    let mut text = crate::fem::io::out_blade_text(&run)?;
    if polynomials {
        let Some(p) = &run.polynomials else {
            return Err(Error::Unsupported(format!("{}: fem_polynomials needs a straight blade (this one is curved)", edited.display())));
        };
        text = replace_mode_shapes(&text, p).map_err(|m| Error::Unsupported(format!("{}: {m}", edited.display())))?;
    }
    Ok(text)
}

/// Modal assurance criterion of two node-shape vectors: |a·b|² / (a·a b·b), 1 for the same shape.
pub fn mac(a: &[[f64; 6]], b: &[[f64; 6]]) -> f64 {
    let dot = |x: &[[f64; 6]], y: &[[f64; 6]]| x.iter().zip(y).map(|(p, q)| p.iter().zip(q).map(|(u, v)| u * v).sum::<f64>()).sum::<f64>();
    let (ab, aa, bb) = (dot(a, b), dot(a, a), dot(b, b));
    if aa > 0.0 && bb > 0.0 {
        ab * ab / (aa * bb)
    } else {
        0.0
    }
}

/// Re-chooses the F1, F2, E1, T1 modes of `run` as the modes (each used once) with the largest
/// MAC against the modes `reference` chose. CurveFEM picks each mode by its strain-energy shares
/// alone, so on a strongly coupled swept blade a variation can reorder nearly equal modes;
/// tracking keeps each variant on the baseline's mode families.
/// Each chosen mode is then scaled for its role, as CurveFEM scales its own picks (tip twist
/// +1 rad for T1, tip translation +1 m for the bending modes): a mode CurveFEM did not pick for
/// that role still carries the scale of its own classification.
/// Nothing changes when the two models have different node counts.
pub fn track_modes(run: &mut crate::fem::io::FemRun, reference: &crate::fem::io::FemRun) -> Result<()> {
    use crate::fem::classify::{normalised_as, ModeKind};
    if run.model.nodes.len() != reference.model.nodes.len() {
        return Ok(());
    }
    let mut used: Vec<usize> = Vec::new();
    let mut chosen = run.selection;
    for (slot, &k) in reference.selection.iter().enumerate() {
        let r = &reference.selection_modes[k].shape;
        let best = (0..run.selection_modes.len())
            .filter(|i| !used.contains(i))
            .max_by(|&a, &b| mac(&run.selection_modes[a].shape, r).total_cmp(&mac(&run.selection_modes[b].shape, r)));
        if let Some(b) = best {
            chosen[slot] = b;
            used.push(b);
        }
    }
    let frames = crate::fem::assembly::frames(&run.model)?;
    for (role, &k) in chosen.iter().enumerate() {
        let kind = [ModeKind::Flap, ModeKind::Flap, ModeKind::Edge, ModeKind::Torsion][role];
        run.selection_modes[k] = normalised_as(&run.model, &frames, &run.selection_modes[k], kind);
    }
    run.selection = chosen;
    Ok(())
}

/// Replaces the BLADE MODE SHAPES section (heading and 15 coefficient lines) by CurveFEM's fit.
pub fn replace_mode_shapes(text: &str, p: &[[f64; 5]; 3]) -> std::result::Result<String, String> {
    let crlf = text.contains("\r\n");
    let lines: Vec<&str> = text.lines().collect();
    let h = lines.iter().position(|l| l.contains("BLADE MODE SHAPES")).ok_or("no BLADE MODE SHAPES section")?;
    if lines.len() < h + 16 {
        return Err("the BLADE MODE SHAPES section has fewer than 15 lines".into());
    }
    let block = crate::fem::io::mode_shapes_block(p);
    let mut out: Vec<&str> = lines[..h].to_vec();
    out.extend(block.lines());
    out.extend(&lines[h + 16..]);
    let end = if crlf { "\r\n" } else { "\n" };
    Ok(out.join(end) + end)
}

/// The warning a case gets when its run's small-angle violations (`steps` steps from `first`
/// to `last` s) reach past the discarded start-up: in the WindPACT's turbulent 9 m/s case that is AeroDyn's dynamic inflow (DYNIN)
/// running away, which FAST v7 does too (README, "It is what FAST v7 does"). Violations only
/// inside the start-up (several WindPACT runs at about 5 s) do not mark a case.
pub fn large_rotation_warning(first: f64, last: f64, steps: u64) -> String {
    format!("small-angle assumption violated in {steps} steps at t = {first:.2}..{last:.2} s (large deflection): loads suspect; e.g. AeroDyn DYNIN blow-up")
}

/// Writes the case's deck and runs it, recording the outcome in the case's status file. A
/// panic inside the run is caught and recorded as a failure like an error.
pub fn run_case(study: &Study, plan: &Plan, case: &Case) -> Status {
    run_case_until(study, plan, case, None)
}

/// [`run_case`] with a stop flag the time loop polls (set to a signal's number by SIGINT or
/// SIGTERM): a stopped case keeps its whole rows, renamed into place, and is recorded as not
/// finished with the reason, so that the next run of the study runs it again.
pub fn run_case_until(study: &Study, plan: &Plan, case: &Case, stop: Option<std::sync::Arc<std::sync::atomic::AtomicUsize>>) -> Status {
    let t0 = std::time::Instant::now();
    let fp = fingerprint(study, plan, case);
    let _ = std::fs::remove_file(case.dir.join(STATUS_FILE));
    let result = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| -> Result<(PathBuf, Option<(f64, f64, u64)>)> {
        let fst = write_case_deck(study, plan, case)?;
        let out = crate::sim::driver::run_deck(&fst, &crate::sim::driver::RunOptions { stop: stop.clone(), ..Default::default() })?;
        Ok((out.out_file, out.report.large_rotation))
    }));
    let result = match result {
        Ok(r) => r.map_err(|e| e.to_string()),
        Err(p) => Err(format!(
            "panicked: {}",
            p.downcast_ref::<String>().cloned().or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string())).unwrap_or_default()
        )),
    };
    let status = match result {
        Ok((out, large)) => Status {
            ok: true,
            reason: None,
            fingerprint: fp,
            out_file: Some(file_name(&out)),
            seconds: t0.elapsed().as_secs_f64(),
            warning: large.filter(|&(_, last, _)| last >= study.discard).map(|(first, last, n)| large_rotation_warning(first, last, n)),
        },
        Err(reason) => Status { ok: false, reason: Some(reason), fingerprint: fp, out_file: None, seconds: t0.elapsed().as_secs_f64(), warning: None },
    };
    if std::fs::create_dir_all(&case.dir).is_ok() {
        let _ = std::fs::write(case.dir.join(STATUS_FILE), serde_json::to_string_pretty(&status).unwrap_or_default());
    }
    status
}
