//! The CurveFEM input file (FAST line grammar), the run over rotor speeds, and the outputs:
//! the `.fem.out` report (Campbell table, mode kinds, node eigenvectors, polynomial shapes),
//! the JSON summary and the CurveFAST blade file with the extension section.
#![allow(non_snake_case)]

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::error::{Error, InputError, Result};
use crate::input::blade::BladeFile;
use crate::input::grammar::{parse_real, SourceFile};
use crate::input::paths::resolve;

use super::assembly::assemble;
use super::blade::{blade_model, is_straight, Stations};
use super::classify::{finish, normalised_as, Mode};
use super::ext::{write_curve_ext, CurveExt, FeNodeRow};
use super::fit::{fit_mode, select_four};
use super::geometry::{rotation_vector, Model};
use super::solve::{eigen, Formulation};

/// The CurveFEM input file.
#[derive(Debug, Clone, PartialEq)]
pub struct FemInput {
    pub path: PathBuf,
    pub title: String,
    /// Blade file, resolved relative to the input file.
    pub BldFile: PathBuf,
    pub TipRad: f64,
    pub HubRad: f64,
    /// Number of equal elements; 0 uses the AeroDyn analysis nodes.
    pub NElem: usize,
    /// AeroDyn file (resolved), when NElem = 0.
    pub ADFile: Option<PathBuf>,
    /// Rotor speeds (rpm).
    pub RotSpeed: Vec<f64>,
    /// Blade pitch and precone (rad; file: degrees).
    pub BlPitch: f64,
    pub PreCone: f64,
    pub NModes: usize,
    pub Gyro: bool,
    /// CurveFAST blade file to write (resolved relative to the input file), if any.
    pub OutBlade: Option<PathBuf>,
    /// 1-based lines of BldFile and ADFile (for errors found later).
    pub bld_line: usize,
    pub ad_line: usize,
    /// 1-based lines of RotSpeed and NModes (for errors found once the model is built).
    pub rot_speed_line: usize,
    pub n_modes_line: usize,
}

/// The most elements CurveFEM takes (NElem). The eigen-solve is banded (500 elements take
/// about 4 s), but the matrices are assembled dense: 500 elements hold about 400 MB, 1000
/// would hold 1.5 GB, and the modes converge as h⁴, so finer meshes change nothing a user sees.
pub const MAX_NELEM: i64 = 500;
/// The largest rotor speed CurveFEM takes (rpm): past it centrifugal stiffening swamps the
/// blade's own stiffness and no turbine turns that fast.
pub const MAX_ROT_SPEED_RPM: f64 = 1.0e4;

/// Reads a CurveFEM input file; errors name the file, line and variable.
pub fn read_input(path: &Path) -> Result<FemInput, InputError> {
    let src = SourceFile::read(path)?;
    parse_input(&src)
}

/// Parses a CurveFEM input file held in memory.
pub fn parse_input(src: &SourceFile) -> Result<FemInput, InputError> {
    let path = src.path.clone();
    let mut c = src.cursor();
    c.comment("CurveFEM header")?;
    let title = c.comment("title")?.trim().to_string();
    let bld = c.string("BldFile")?;
    let bld_line = c.last_line_no();
    if bld.trim().is_empty() {
        return Err(c.error("BldFile", "must name a blade file"));
    }
    let BldFile = resolve(&path, bld_line, "BldFile", &bld)?;
    let TipRad = c.real("TipRad")?;
    let HubRad = c.real("HubRad")?;
    if !(HubRad >= 0.0) {
        return Err(c.error("HubRad", format!("must be 0 or more, found {HubRad}")));
    }
    if !(TipRad > HubRad) {
        c.back();
        c.back();
        c.line("TipRad")?;
        return Err(c.error("TipRad", format!("must exceed HubRad ({HubRad} m), found {TipRad}")));
    }
    let n = c.int("NElem")?;
    if !(0..=MAX_NELEM).contains(&n) {
        return Err(c.error("NElem", format!("must be 0 (AeroDyn nodes) or 1-{MAX_NELEM}, found {n}")));
    }
    let ad = c.string("ADFile")?;
    let ad_line = c.last_line_no();
    let ADFile = if n == 0 {
        if ad.trim().is_empty() {
            return Err(c.error("ADFile", "must name an AeroDyn file when NElem = 0"));
        }
        Some(resolve(&path, ad_line, "ADFile", &ad)?)
    } else {
        None
    };
    let rs = c.string("RotSpeed")?;
    let rot_speed_line = c.last_line_no();
    let mut RotSpeed = Vec::new();
    for tok in rs.split([' ', ',', '\t', ';']).filter(|t| !t.is_empty()) {
        match parse_real(tok) {
            Some(v) if v > MAX_ROT_SPEED_RPM => {
                return Err(c.error("RotSpeed", format!("{tok} rpm is beyond the {MAX_ROT_SPEED_RPM} rpm CurveFEM takes")));
            }
            Some(v) if v >= 0.0 => RotSpeed.push(v),
            _ => return Err(c.expected("RotSpeed", "list of rotor speeds >= 0 in rpm", tok)),
        }
    }
    if RotSpeed.is_empty() {
        return Err(c.expected("RotSpeed", "list of rotor speeds >= 0 in rpm", &rs));
    }
    let pitch = c.real("BlPitch")?;
    if !(pitch.abs() <= 180.0) {
        return Err(c.error("BlPitch", format!("must lie in [-180, 180] deg, found {pitch}")));
    }
    let cone = c.real("PreCone")?;
    if !(cone.abs() < 90.0) {
        return Err(c.error("PreCone", format!("must lie in (-90, 90) deg, found {cone}")));
    }
    let nm = c.int("NModes")?;
    let n_modes_line = c.last_line_no();
    if nm < 1 {
        return Err(c.error("NModes", format!("must be at least 1, found {nm}")));
    }
    if n > 0 && nm > 6 * n {
        return Err(c.error("NModes", format!("{nm} exceeds the {} degrees of freedom of {n} elements (6 per element)", 6 * n)));
    }
    let Gyro = c.logical("Gyro")?;
    let ob = c.string("OutBlade")?;
    let OutBlade = if ob.trim().is_empty() { None } else { Some(crate::input::paths::joined(&path, &ob)) };
    Ok(FemInput {
        path,
        title,
        BldFile,
        TipRad,
        HubRad,
        NElem: n as usize,
        ADFile,
        RotSpeed,
        BlPitch: pitch.to_radians(),
        PreCone: cone.to_radians(),
        NModes: nm as usize,
        Gyro,
        OutBlade,
        bld_line,
        ad_line,
        rot_speed_line,
        n_modes_line,
    })
}

/// The modes at one rotor speed.
#[derive(Debug, Clone)]
pub struct Case {
    pub rpm: f64,
    /// The NModes lowest modes, sorted by frequency.
    pub modes: Vec<Mode>,
}

/// Everything one CurveFEM run produces.
#[derive(Debug, Clone)]
pub struct FemRun {
    pub input: FemInput,
    pub blade: BladeFile,
    pub model: Model,
    pub cases: Vec<Case>,
    /// Modes of the first rotor speed from which F1, F2, E1, T1 are chosen (more than NModes
    /// when needed to find all four families), and their indices there ([`select_four`]).
    /// The four chosen modes are scaled for their role (tip twist +1 rad for T1).
    pub selection_modes: Vec<Mode>,
    pub selection: [usize; 4],
    /// Polynomial coefficients (x²..x⁶) of flap 1, flap 2 and edge 1, for straight blades.
    pub polynomials: Option<[[f64; 5]; 3]>,
}

/// AeroDyn's RNodes (distance of the analysis nodes from the rotor apex) for NElem = 0.
pub fn analysis_nodes(input: &FemInput) -> Result<Vec<f64>> {
    let Some(ad) = &input.ADFile else {
        return Err(Error::Unsupported("no AeroDyn file named".into()));
    };
    crate::fem::aerodyn_nodes(ad)
}

/// The model the input describes.
pub fn build_model(input: &FemInput, blade: &BladeFile) -> Result<Model> {
    let stations = if input.NElem > 0 { Stations::Equal(input.NElem) } else { Stations::AnalysisNodes(analysis_nodes(input)?) };
    Ok(blade_model(blade, input.HubRad, input.TipRad, &stations)?)
}

/// The modes at one rotor speed; matrices or modes that are not finite (absurd inputs) are
/// refused, naming the rotor speed's line.
fn solve_case(model: &Model, input: &FemInput, rpm: f64, n: usize) -> Result<Vec<Mode>> {
    let w = rotation_vector(rpm, input.BlPitch, input.PreCone);
    let sys = assemble(model, &w)?;
    let bad = |what: &str| {
        Error::Input(InputError::invalid(
            &input.path,
            Some(input.rot_speed_line),
            "RotSpeed",
            format!("at {rpm} rpm {what} (check the blade file's section properties and the rotor speed)"),
        ))
    };
    if sys.m.iter().chain(sys.stiffness().iter()).any(|v| !v.is_finite()) {
        return Err(bad("the mass or stiffness matrix is not finite"));
    }
    let form = if input.Gyro { Formulation::Gyroscopic } else { Formulation::Real };
    let raw = eigen(model, &sys, form, n)?;
    let modes = finish(model, &sys, raw);
    if modes.iter().any(|m| !m.frequency_hz.is_finite() || m.shape.iter().flatten().any(|v| !v.is_finite())) {
        return Err(bad("some mode's frequency or shape is not finite"));
    }
    Ok(modes)
}

/// Runs every rotor speed of the input.
pub fn run(input: &FemInput) -> Result<FemRun> {
    let blade = BladeFile::read(&input.BldFile)?;
    let model = build_model(input, &blade)?;
    let free = super::solve::free_dofs(&model).len();
    if input.NModes > free {
        return Err(Error::Input(InputError::invalid(
            &input.path,
            Some(input.n_modes_line),
            "NModes",
            format!("{} exceeds the {free} degrees of freedom of the model ({} elements)", input.NModes, model.elements.len()),
        )));
    }
    let mut cases = Vec::new();
    for &rpm in &input.RotSpeed {
        cases.push(Case { rpm, modes: solve_case(&model, input, rpm, input.NModes)? });
    }
    // F1, F2, E1, T1 at the first speed: widen the search until all four families appear.
    let dof = 6 * (model.nodes.len() - 1);
    let mut count = input.NModes.max(8);
    let selection_modes = loop {
        let list = if count == input.NModes { cases[0].modes.clone() } else { solve_case(&model, input, input.RotSpeed[0], count.min(dof))? };
        let kinds = |k: super::classify::ModeKind| list.iter().filter(|m| m.kind == k).count();
        use super::classify::ModeKind::*;
        if (kinds(Flap) >= 2 && kinds(Edge) >= 1 && kinds(Torsion) >= 1) || count >= dof.min(60) {
            break list;
        }
        count = (count * 2).min(dof.min(60));
    };
    let selection = select_four(&selection_modes);
    // A coupled mode chosen as T1 was scaled by its tip translation: give it the tip twist
    // of +1 rad the torsion role has (and a torsion mode taken by a bending role, +1 m).
    let mut selection_modes = selection_modes;
    let frames = super::assembly::frames(&model)?;
    for (role, &k) in selection.iter().enumerate() {
        use super::classify::ModeKind::*;
        let m = &selection_modes[k];
        let want = [Flap, Flap, Edge, Torsion][role];
        if (want == Torsion) != (m.kind == Torsion) {
            selection_modes[k] = normalised_as(&model, &frames, m, want);
        }
    }
    let polynomials = if is_straight(&model) {
        let [f1, f2, e1, _] = selection;
        Some([
            fit_mode(&model, &selection_modes[f1], 0),
            fit_mode(&model, &selection_modes[f2], 0),
            fit_mode(&model, &selection_modes[e1], 1),
        ])
    } else {
        None
    };
    Ok(FemRun { input: input.clone(), blade, model, cases, selection_modes, selection, polynomials })
}

/// The mode-shape polynomials in the layout of a FAST blade file's BLADE MODE SHAPES section.
pub fn mode_shapes_block(p: &[[f64; 5]; 3]) -> String {
    let mut s = String::from("---------------------- BLADE MODE SHAPES ---------------------------------------\n");
    let names = [("BldFl1Sh", "Flap mode 1"), ("BldFl2Sh", "Flap mode 2"), ("BldEdgSh", "Edge mode 1")];
    for (c, (name, what)) in p.iter().zip(names) {
        for (k, v) in c.iter().enumerate() {
            let label = if k == 0 { format!("{what}, coeff of x^{}", k + 2) } else { format!("           , coeff of x^{}", k + 2) };
            let _ = writeln!(s, "{:>9.4}   {name}({}) - {label}", v, k + 2);
        }
    }
    s
}

/// A real in Fortran ES form with a signed two-digit exponent: `-1.23456E-04`.
pub fn es(v: f64, digits: usize) -> String {
    // Normalised shapes divide exact zeros by negative references: print them unsigned.
    let v = if v == 0.0 { 0.0 } else { v };
    if !v.is_finite() {
        return format!("{v}");
    }
    let t = format!("{:.*E}", digits, v);
    match t.split_once('E') {
        Some((m, e)) => {
            let n: i32 = e.parse().unwrap_or(0);
            format!("{m}E{}{:02}", if n < 0 { '-' } else { '+' }, n.abs())
        }
        None => t,
    }
}

/// The `.fem.out` report.
pub fn report(run: &FemRun) -> String {
    let i = &run.input;
    let mut s = String::new();
    let _ = writeln!(s, "CurveFEM ({} v{}) finite-element blade modes", crate::PROGRAM_NAME, crate::PROGRAM_VERSION);
    let _ = writeln!(s, "{}", i.title);
    let _ = writeln!(s, "Input file:  {}", i.path.display());
    let _ = writeln!(s, "Blade file:  {}", i.BldFile.display());
    let _ = writeln!(
        s,
        "TipRad = {} m, HubRad = {} m, BlPitch = {} deg, PreCone = {} deg, {} nodes ({} elements), {}",
        i.TipRad,
        i.HubRad,
        i.BlPitch.to_degrees(),
        i.PreCone.to_degrees(),
        run.model.nodes.len(),
        run.model.elements.len(),
        if i.Gyro { "gyroscopic terms kept (Meirovitch 2n formulation, eqs. 2.60-2.62)" } else { "gyroscopic terms neglected (eq. 2.63)" }
    );
    let _ = writeln!(s);
    let _ = writeln!(s, "Campbell table: natural frequencies (Hz)");
    let mut h = format!("{:>10}", "RotSpeed");
    for k in 0..i.NModes {
        h.push_str(&format!(" {:>12}", format!("Mode{}", k + 1)));
    }
    let _ = writeln!(s, "{h}");
    let _ = writeln!(s, "{:>10}", "(rpm)");
    for c in &run.cases {
        let mut l = format!("{:>10.3}", c.rpm);
        for m in &c.modes {
            l.push_str(&format!(" {:>12.5}", m.frequency_hz));
        }
        let _ = writeln!(s, "{l}");
    }
    for c in &run.cases {
        let _ = writeln!(s);
        let _ = writeln!(s, "Rotor speed {} rpm: modes (strain-energy shares flap / edge / axial / torsion)", c.rpm);
        for (k, m) in c.modes.iter().enumerate() {
            let _ = writeln!(
                s,
                "  Mode {:>3}  {:>12.5} Hz  {:<8} {:6.3} {:6.3} {:6.3} {:6.3}",
                k + 1,
                m.frequency_hz,
                m.kind.as_str(),
                m.energy.flap,
                m.energy.edge,
                m.energy.axial,
                m.energy.torsion
            );
        }
        for (k, m) in c.modes.iter().enumerate() {
            let _ = writeln!(s);
            let _ = writeln!(s, "  Mode {} ({}, {:.5} Hz) node eigenvectors, pitched j system", k + 1, m.kind.as_str(), m.frequency_hz);
            let _ = writeln!(s, "  {:>5} {:>10} {:>13} {:>13} {:>13} {:>13} {:>13} {:>13}", "Node", "r (m)", "ux (m)", "uy (m)", "uz (m)", "rx (rad)", "ry (rad)", "rz (rad)");
            for (n, v) in m.shape.iter().enumerate() {
                let _ = writeln!(
                    s,
                    "  {:>5} {:>10.4} {:>13} {:>13} {:>13} {:>13} {:>13} {:>13}",
                    n + 1,
                    run.model.nodes[n].pos[2],
                    es(v[0], 5),
                    es(v[1], 5),
                    es(v[2], 5),
                    es(v[3], 5),
                    es(v[4], 5),
                    es(v[5], 5)
                );
            }
        }
    }
    let _ = writeln!(s);
    let names = ["F1", "F2", "E1", "T1"];
    let _ = writeln!(s, "CurveFAST modes at {} rpm:", i.RotSpeed[0]);
    for (name, &k) in names.iter().zip(&run.selection) {
        let m = &run.selection_modes[k];
        let _ = writeln!(s, "  {name}: {:.5} Hz ({})", m.frequency_hz, m.kind.as_str());
    }
    let _ = writeln!(s);
    match &run.polynomials {
        Some(p) => {
            let _ = writeln!(s, "Polynomial mode shapes for FAST (straight blade, tip = 1):");
            s.push_str(&mode_shapes_block(p));
        }
        None => {
            let _ = writeln!(s, "No polynomial mode shapes: the blade is curved (PrecrvRef/PreswpRef), use the eigenvector section.");
        }
    }
    s
}

#[derive(serde::Serialize)]
struct JsonMode {
    frequency_hz: f64,
    kind: &'static str,
}

#[derive(serde::Serialize)]
struct JsonCase {
    rotor_speed_rpm: f64,
    modes: Vec<JsonMode>,
}

#[derive(serde::Serialize)]
struct JsonSummary {
    cases: Vec<JsonCase>,
}

/// The JSON summary, `{"cases":[{"rotor_speed_rpm":r,"modes":[{"frequency_hz":f,"kind":k}]}]}`,
/// modes sorted by frequency (keys in this order).
pub fn json(run: &FemRun) -> String {
    let cases = run
        .cases
        .iter()
        .map(|c| {
            let mut modes: Vec<JsonMode> = c.modes.iter().map(|m| JsonMode { frequency_hz: m.frequency_hz, kind: m.kind.as_str() }).collect();
            modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
            JsonCase { rotor_speed_rpm: c.rpm, modes }
        })
        .collect();
    serde_json::to_string(&JsonSummary { cases }).unwrap_or_else(|_| "{}".into())
}

/// The extension section for the run (first rotor speed; root node excluded). Damping, tuner
/// and flags take the defaults documented in docs/curvefast-blade-extension.md.
pub fn curve_ext(run: &FemRun) -> CurveExt {
    let sel: Vec<&Mode> = run.selection.iter().map(|&k| &run.selection_modes[k]).collect();
    let nodes = (1..run.model.nodes.len())
        .map(|n| FeNodeRow { RNodeFE: run.model.nodes[n].pos[2], modes: [sel[0].shape[n], sel[1].shape[n], sel[2].shape[n], sel[3].shape[n]] })
        .collect::<Vec<_>>();
    CurveExt {
        BldTrDmp: DEFAULT_TORSION_DAMPING,
        TrStTunr: 1.0,
        UseFEModes: true,
        SweepAero: !is_straight(&run.model),
        SwpMassCor: !is_straight(&run.model),
        FreqBF1: sel[0].frequency_hz,
        FreqBF2: sel[1].frequency_hz,
        FreqBE1: sel[2].frequency_hz,
        FreqBT1: sel[3].frequency_hz,
        NFENodes: nodes.len(),
        nodes,
    }
}

/// Torsion damping written by CurveFEM (% of critical); the user edits it in the file.
pub const DEFAULT_TORSION_DAMPING: f64 = 5.0;

/// The text of the CurveFAST blade file: the input blade file up to its BLADE MODE SHAPES
/// section's end (any old extension section dropped), then the new extension section.
pub fn out_blade_text(run: &FemRun) -> Result<String> {
    let src = SourceFile::read(&run.input.BldFile)?;
    let keep = match &run.blade.curve_ext {
        Some(sec) => sec.header_line.saturating_sub(1),
        None => src.lines.len(),
    };
    let mut lines: Vec<String> = src.lines[..keep].to_vec();
    while lines.last().is_some_and(|l| l.trim().is_empty()) {
        lines.pop();
    }
    lines.extend(write_curve_ext(&curve_ext(run)));
    let mut text = lines.join("\r\n");
    text.push_str("\r\n");
    Ok(text)
}

/// Writes OutBlade when the input names one.
pub fn write_out_blade(run: &FemRun) -> Result<Option<PathBuf>> {
    let Some(p) = &run.input.OutBlade else { return Ok(None) };
    let text = out_blade_text(run)?;
    std::fs::write(p, text).map_err(|e| Error::io(p, e))?;
    Ok(Some(p.clone()))
}

/// `<root>.fem.out` next to the input file.
pub fn out_path(input: &Path) -> PathBuf {
    let stem = input.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_else(|| "curvefem".into());
    input.with_file_name(format!("{stem}.fem.out"))
}

#[cfg(test)]
mod tests {
    use super::*;

    const CASE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/legacy_inputs/fast-v7.00.01a-certtest/case.fem");

    fn src(text: &str) -> SourceFile {
        SourceFile::from_str(Path::new(CASE), text)
    }

    const GOOD: &str = "------- CurveFEM INPUT FILE ----\nTitle here\n\"Baseline_Blade.dat\"    BldFile   - blade\n  35.0  TipRad\n 1.75 HubRad\n 20 NElem\n\"\" ADFile\n\"0 10 20\" RotSpeed\n 2.0 BlPitch\n 0.0 PreCone\n 8 NModes\nFalse Gyro\n\"\" OutBlade\n";

    #[test]
    fn reads_the_documented_layout() {
        let i = parse_input(&src(GOOD)).unwrap();
        assert_eq!(i.title, "Title here");
        assert_eq!(i.RotSpeed, vec![0.0, 10.0, 20.0]);
        assert_eq!(i.NElem, 20);
        assert!((i.BlPitch - 2f64.to_radians()).abs() < 1e-15);
        assert!(i.OutBlade.is_none() && i.ADFile.is_none() && !i.Gyro);
        assert!(i.BldFile.ends_with("Baseline_Blade.dat"));
    }

    #[test]
    fn bad_values_name_file_line_variable() {
        let e = parse_input(&src(&GOOD.replace(" 20 NElem", " x NElem"))).unwrap_err();
        assert_eq!(e.to_string(), format!("{CASE}:6: NElem (integer) expected, found \"x\""));
        let e = parse_input(&src(&GOOD.replace("\"0 10 20\"", "\"0 ten\""))).unwrap_err();
        assert!(e.to_string().starts_with(&format!("{CASE}:8: RotSpeed")), "{e}");
        let e = parse_input(&src(&GOOD.replace("  35.0  TipRad", "  1.0  TipRad"))).unwrap_err();
        assert!(e.to_string().starts_with(&format!("{CASE}:4: TipRad must exceed HubRad")), "{e}");
        let e = parse_input(&src(&GOOD.replace(" 20 NElem", " 0 NElem"))).unwrap_err();
        assert!(e.to_string().starts_with(&format!("{CASE}:7: ADFile")), "{e}");
        let e = parse_input(&src(&GOOD.replace("False Gyro", "perhaps Gyro"))).unwrap_err();
        assert!(e.to_string().starts_with(&format!("{CASE}:12: Gyro (logical)")), "{e}");
        let e = parse_input(&src("------\ntitle\n")).unwrap_err();
        assert_eq!(e.to_string(), format!("{CASE}:3: BldFile expected, found end of file"));
    }
}
