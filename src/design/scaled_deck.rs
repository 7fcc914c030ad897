//! The scaled rotor as a deck: [`derive_deck`] runs the recipe of [`super::scaling`] on a base
//! deck, writes the new blade (FAST table, CurveFEM input, CurveFAST blade file with the FE
//! modes), the AeroDyn file of the new planform, the steady performance surfaces of both rotors
//! ([`super::perf`]), the controller derived from them ([`super::controller`]) in the `.fst` and
//! `Pitch.ipt`, and two primary files: torsion DOF off (as the dissertation ran it: no Cm in the
//! airfoil tables) and on.

use super::controller::{self, LoopPoint, PitchGains, Schedule, TorqueLaw, RPM};
use super::perf::{self, Surfaces};
use super::scaling::{self, BaseRotor, Recipe, ScaledBlade};
use crate::error::{Error, InputError, Result};
use crate::study::edit;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// What [`derive_deck`] wrote and derived.
#[derive(Debug, Clone)]
pub struct DerivedDeck {
    pub blade: ScaledBlade,
    /// Torsion DOF off, and on.
    pub fst: PathBuf,
    pub fst_torsion: PathBuf,
    pub fem: PathBuf,
    pub base_law: TorqueLaw,
    pub new_law: TorqueLaw,
    /// Factor on the baseline's pitch-loop gains (None when the deck's pitch controller is not
    /// PitchCntrl_ACH's integral + PD form).
    pub pitch_factor: Option<f64>,
    /// The derivation as text (also written as `NAME_derivation.txt`).
    pub report: String,
}

/// Grids of the performance surfaces used for the derivation.
#[derive(Debug, Clone, PartialEq)]
pub struct PerfGrid {
    pub tsr: Vec<f64>,
    pub pitch_deg: Vec<f64>,
    pub wind: f64,
}

impl Default for PerfGrid {
    fn default() -> Self {
        PerfGrid { tsr: (0..=52).map(|k| 2.0 + 0.25 * k as f64).collect(), pitch_deg: (0..=64).map(|k| -4.0 + 0.5 * k as f64).collect(), wind: 8.0 }
    }
}

fn read_text(p: &Path) -> Result<String> {
    let b = std::fs::read(p).map_err(|e| Error::io(p, e))?;
    Ok(match String::from_utf8(b) {
        Ok(s) => s,
        Err(e) => e.into_bytes().iter().map(|&c| c as char).collect(),
    })
}

fn write_text(p: &Path, t: &str) -> Result<()> {
    std::fs::write(p, t).map_err(|e| Error::io(p, e))
}

fn bad(p: &Path, var: &str, msg: impl Into<String>) -> Error {
    Error::Input(InputError::invalid(p, None, var, msg))
}

/// Replaces line `index` (0-based) keeping its line end.
fn replace_line(text: &str, index: usize, new: &str) -> String {
    text.split_inclusive('\n')
        .enumerate()
        .map(|(k, l)| if k == index { format!("{new}{}", if l.ends_with("\r\n") { "\r\n" } else if l.ends_with('\n') { "\n" } else { "" }) } else { l.to_string() })
        .collect()
}

/// The blade table of the scaled blade in the base blade file's layout (`sweep` false: the
/// unswept twin used for CurveFEM's polynomial fit).
fn blade_text(base: &BaseRotor, s: &ScaledBlade, title: &str, sweep: bool) -> Result<String> {
    let p = &base.blade_file;
    let mut t = read_text(p)?;
    let e = |m: String| bad(p, "blade table", m);
    let k = s.mass_factor;
    for col in ["BMassDen", "FlpIner", "EdgIner"] {
        t = edit::multiply_column(&t, col, k).map_err(e)?.0;
    }
    t = edit::multiply_column(&t, "GJStff", s.recipe.gj_factor).map_err(e)?.0;
    t = edit::map_column(&t, "StrcTwst", |i, _| s.stations[i].twist_deg).map_err(e)?.0;
    t = edit::map_column(&t, "PreswpRef", |i, _| if sweep { s.stations[i].sweep } else { 0.0 }).map_err(e)?.0;
    Ok(replace_line(&t, 2, title))
}

fn ad_text(base: &BaseRotor, s: &ScaledBlade, title: &str) -> Result<String> {
    let p = &base.ad_file;
    let t = edit::absolute_file_names(&read_text(p)?, p, &[]);
    let lines: Vec<&str> = t.split_inclusive('\n').collect();
    let h = lines.iter().position(|l| l.trim_start().to_ascii_lowercase().starts_with("rnodes")).ok_or_else(|| bad(p, "RNodes", "no element table heading"))?;
    let n = s.elements.len();
    if lines.len() < h + 1 + n {
        return Err(bad(p, "RNodes", format!("fewer than {n} element rows")));
    }
    let mut o = String::new();
    for (k, l) in lines.iter().enumerate() {
        if k == 0 {
            o.push_str(&replace_line(l, 0, title));
        } else if k > h && k <= h + n {
            let e = &s.elements[k - h - 1];
            let old = crate::input::grammar::items(l.trim_end());
            let prn = old.get(5).map(|i| i.text).unwrap_or("NOPRINT");
            let end = if l.ends_with("\r\n") { "\r\n" } else { "\n" };
            o.push_str(&format!("{:>8.5}  {:>6.2}     {:.5}  {:.3}  {}      {}{end}", e.r, e.twist_deg, e.dr, e.chord, e.foil, prn));
        } else {
            o.push_str(l);
        }
    }
    Ok(o)
}

fn fem_text(name: &str, s: &ScaledBlade, rated_rpm: f64) -> String {
    format!(
        "------- CurveFEM INPUT FILE ---------------------------------------------------\n\
         {name}: scaled swept blade written by curvefast derive-scaled, at the AeroDyn nodes of {name}_AD.ipt\n\
         \"{name}_Blade.dat\"    BldFile   - FAST or CurveFAST blade file (quoted string)\n\
         {:>9.4}        TipRad    - Distance from the rotor apex to the blade tip (m)\n\
         {:>9.4}        HubRad    - Distance from the rotor apex to the blade root (m)\n\
         \x20  0           NElem     - Number of equal-length elements, or 0 to use the nodes of ADFile (-)\n\
         \"{name}_AD.ipt\"  ADFile    - AeroDyn file whose RNodes give the analysis nodes [used when NElem=0] (quoted string)\n\
         \"0 10 {rated_rpm:.3}\"  RotSpeed  - Rotor speed(s) (rpm)\n\
         \x20  0.0         BlPitch   - Blade pitch (deg)\n\
         \x20  0.0         PreCone   - Blade precone (deg)\n\
         \x20  8           NModes    - Number of modes to report (-)\n\
         False          Gyro      - Keep gyroscopic terms (Meirovitch formulation) (flag)\n\
         \"{name}_CurveFAST_Blade.dat\"  OutBlade  - CurveFAST blade file to write (quoted string)\n",
        s.tip_rad, s.hub_rad
    )
}

/// Pitch gains of PitchCntrl_ACH's `Pitch.ipt` in SI at schedule gain 1, with the schedule:
/// TF 1 integral (Num0 / s), TF 2 PD ((Num0 + Num1 s) / (Den0 + Den1 s)); CNST(1) the sign.
pub fn pitch_gains(ipt: &crate::input::pitch_ipt::PitchIpt) -> Option<(PitchGains, Schedule)> {
    let (t1, t2) = (ipt.TF.first()?, ipt.TF.get(1)?);
    if ipt.CNST.len() < 10 || t1.NORDER != 1 || t2.NORDER != 1 || t1.Den[0] != 0.0 || t2.Den[0] == 0.0 {
        return None;
    }
    // deg per rpm -> rad per rad/s; U1 = gs CNST(1) (set point - speed).
    let si = (1f64.to_radians()) / RPM * -ipt.CNST[0];
    let g = PitchGains { ki: si * t1.Num[0] / t1.Den[1], kp: si * t2.Num[0] / t2.Den[0], kd: si * t2.Num[1] / t2.Den[0] };
    let c = &ipt.CNST;
    Some((g, Schedule { pit1: c[6], pit2: c[7], coef: c[8], exp: c[9] }))
}

/// `Pitch.ipt` with CNST(4) (minimum pitch) set and the numerators of TF 1 and TF 2 times `factor`.
fn pitch_text(text: &str, min_pitch_deg: f64, factor: f64) -> std::result::Result<String, String> {
    let t = edit::set_value(text, "CNST(4)", &format!("{min_pitch_deg:.3}"))?;
    let mut seen = 0;
    let mut o = String::new();
    for l in t.split_inclusive('\n') {
        if seen < 2 && l.contains("Numerator coefficients") {
            seen += 1;
            let (nums, rest) = l.split_at(l.find("Numerator").unwrap_or(0));
            let v: Vec<String> = nums.split_whitespace().map(|x| x.parse::<f64>().map(|x| format!("{:.5}", x * factor)).unwrap_or_else(|_| x.to_string())).collect();
            o.push_str(&format!("{:<24}{rest}", v.join("  ")));
        } else {
            o.push_str(l);
        }
    }
    if seen < 2 {
        return Err("no Numerator coefficients lines for TF 1 and TF 2".into());
    }
    Ok(o)
}

/// Rotor inertia about the shaft (kg·m², rotor side): blades, hub and generator.
fn rotor_inertia(fst: &crate::input::fst::PrimaryFile, stations: &[scaling::Station], tip: f64) -> f64 {
    fst.NumBl as f64 * scaling::second_moment(stations, tip - fst.HubRad, fst.HubRad) + fst.HubIner + fst.GenIner * fst.GBRatio * fst.GBRatio
}

struct Rotor<'a> {
    surf: &'a Surfaces,
    inertia: f64,
}

/// The derivation of the scaled deck (see the module doc). `grid` sets the performance surfaces.
pub fn derive_deck(base_fst: &Path, recipe: &Recipe, dir: &Path, name: &str, grid: &PerfGrid) -> Result<DerivedDeck> {
    let base = BaseRotor::from_deck(base_fst)?;
    let s = scaling::derive(&base, recipe).map_err(|m| bad(base_fst, "derive-scaled", m))?;
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let fst = crate::input::fst::PrimaryFile::read(base_fst)?;
    let rated_rotor_rpm = fst.VS_RtGnSp / fst.GBRatio / RPM;
    let title = format!(
        "{name}: {} scaled for {:.0}% more swept area (R {:.3} m), Betz planform (lambda {:.3}), GJ x {}, mass x {:.5}, tip sweep {} m (eq. 3.27 from {} span, exponent {}). Written by curvefast derive-scaled.",
        base_fst.file_name().map(|f| f.to_string_lossy().to_string()).unwrap_or_default(),
        100.0 * (recipe.area_ratio - 1.0),
        s.tip_rad,
        s.design_tsr,
        recipe.gj_factor,
        s.mass_factor,
        recipe.tip_sweep,
        recipe.sweep_onset,
        recipe.sweep_exponent
    );
    // AeroDyn, then blades (CurveFEM reads the AeroDyn nodes).
    write_text(&dir.join(format!("{name}_AD.ipt")), &ad_text(&base, &s, &title)?)?;
    let straight = dir.join(format!("{name}_Straight_Blade.dat"));
    write_text(&straight, &blade_text(&base, &s, &title, false)?)?;
    let blade = dir.join(format!("{name}_Blade.dat"));
    let swept = blade_text(&base, &s, &title, true)?;
    // with the baseline's polynomial modes until CurveFEM has fitted the twin's
    write_text(&blade, &swept)?;
    let fem = dir.join(format!("{name}.fem"));
    write_text(&fem, &fem_text(name, &s, rated_rotor_rpm))?;
    let mut fin = crate::fem::io::read_input(&fem)?;
    let mut twin = fin.clone();
    twin.BldFile = straight.clone();
    twin.OutBlade = None;
    let polys = crate::fem::io::run(&twin)?.polynomials.ok_or_else(|| bad(&straight, "BldFile", "CurveFEM fitted no polynomial modes to the unswept twin"))?;
    let swept = crate::study::case::replace_mode_shapes(&swept, &polys).map_err(|m| bad(&blade, "BLADE MODE SHAPES", m))?;
    write_text(&blade, &swept)?;
    fin.BldFile = blade.clone();
    let out_blade = dir.join(format!("{name}_CurveFAST_Blade.dat"));
    fin.OutBlade = Some(out_blade.clone());
    let run = crate::fem::io::run(&fin)?;
    let mut cf = crate::fem::io::out_blade_text(&run)?;
    if recipe.tip_sweep != 0.0 {
        cf = edit::set_value(&cf, "SweepAero", "True").map_err(|m| bad(&out_blade, "SweepAero", m))?;
    }
    write_text(&out_blade, &cf)?;
    let freqs = crate::fem::io::report(&run);

    // Primary files with the baseline's controller first (perf needs the deck), then the derived one.
    let mut keep: Vec<String> = vec!["ADFile".into()];
    keep.extend((1..=fst.NumBl).map(|k| format!("BldFile({k})")));
    let keep_ref: Vec<&str> = keep.iter().map(String::as_str).collect();
    let mut t = edit::absolute_file_names(&read_text(base_fst)?, base_fst, &keep_ref);
    let set = |t: &str, v: &str, x: &str| edit::set_value(t, v, x).map_err(|m| bad(base_fst, v, m));
    t = replace_line(&t, 2, &title);
    t = set(&t, "TipRad", &format!("{:.6}", s.tip_rad))?;
    t = set(&t, "ADFile", &format!("{name}_AD.ipt"))?;
    for k in 1..=fst.NumBl {
        t = set(&t, &format!("BldFile({k})"), &format!("{name}_CurveFAST_Blade.dat"))?;
    }
    let fst_path = dir.join(format!("{name}.fst"));
    write_text(&fst_path, &t)?;
    let pitch_src = crate::input::paths::find_existing(&base_fst.with_file_name("pitch.ipt"));
    if let Some(p) = &pitch_src {
        write_text(&dir.join("Pitch.ipt"), &read_text(p)?)?;
    }

    // Performance surfaces and the controller.
    let sb = perf::surfaces(base_fst, &grid.tsr, &grid.pitch_deg, grid.wind)?;
    let sn = perf::surfaces(&fst_path, &grid.tsr, &grid.pitch_deg, grid.wind)?;
    write_text(&dir.join(format!("{name}_Cp_Ct_Cq.txt")), &sn.rosco_text(name))?;
    let rated_gen_rpm = fst.VS_RtGnSp / RPM;
    let base_law = TorqueLaw {
        k_rpm2: fst.VS_Rgn2K * RPM * RPM,
        rated_torque: fst.VS_RtTq,
        rated_gen_rpm,
        slip_pct: fst.VS_SlPc,
        transition_rpm: ((fst.VS_RtTq / (fst.VS_Rgn2K * RPM * RPM)).sqrt()).min(rated_gen_rpm),
        cp_max: sb.cp_max().0,
        tsr_opt: sb.cp_max().1,
        pitch_opt_deg: sb.cp_max().2,
    };
    let new_law = controller::torque_law(&sn, fst.GBRatio, rated_gen_rpm, fst.VS_RtTq);
    t = set(&t, "VS_Rgn2K", &format!("{:.6}", new_law.k_rpm2))?;
    let slip = if new_law.slip_pct < 0.01 { format!("{:.4E}", new_law.slip_pct) } else { format!("{:.4}", new_law.slip_pct) };
    t = set(&t, "VS_SlPc", &slip)?;
    write_text(&fst_path, &t)?;

    let mut rep = scaling::report(&base, &s);
    let _ = writeln!(rep, "\nCurveFEM ({}):\n{}", fem.display(), freqs.lines().take(40).collect::<Vec<_>>().join("\n"));
    let _ = writeln!(rep, "\nController (FAST simple VS; k = 0.5 rho pi R^5 Cp_max / lambda_opt^3 / N^3):");
    let _ = writeln!(rep, "{:<34} {:>14} {:>14}", "", "baseline deck", name);
    let row = |rep: &mut String, l: &str, a: String, b: String| {
        let _ = writeln!(rep, "{l:<34} {a:>14} {b:>14}");
    };
    row(&mut rep, "tip radius (m)", format!("{:.3}", sb.tip_rad), format!("{:.3}", sn.tip_rad));
    row(&mut rep, "Cp_max (steady BEM)", format!("{:.4}", base_law.cp_max), format!("{:.4}", new_law.cp_max));
    row(&mut rep, "lambda_opt", format!("{:.2}", base_law.tsr_opt), format!("{:.2}", new_law.tsr_opt));
    row(&mut rep, "pitch at Cp_max (deg)", format!("{:.2}", base_law.pitch_opt_deg), format!("{:.2}", new_law.pitch_opt_deg));
    let k_opt_base = controller::torque_law(&sb, fst.GBRatio, rated_gen_rpm, fst.VS_RtTq).k_rpm2;
    row(&mut rep, "VS_Rgn2K (N m/rpm^2)", format!("{:.6}", base_law.k_rpm2), format!("{:.6}", new_law.k_rpm2));
    row(&mut rep, "  optimal-mode k of the surface", format!("{k_opt_base:.6}"), format!("{:.6}", new_law.k_rpm2));
    row(&mut rep, "VS_RtTq (N m)", format!("{:.2}", base_law.rated_torque), format!("{:.2}", new_law.rated_torque));
    row(&mut rep, "VS_RtGnSp (rpm)", format!("{:.1}", rated_gen_rpm), format!("{:.1}", rated_gen_rpm));
    row(&mut rep, "VS_SlPc (%), region 2 1/2", format!("{:.3e}", base_law.slip_pct), slip.clone());
    row(&mut rep, "region 2 ends at (gen rpm)", format!("{:.1}", base_law.transition_rpm), format!("{:.1}", new_law.transition_rpm));
    let elec = fst.VS_RtTq * fst.VS_RtGnSp * fst.GenEff;
    let _ = writeln!(rep, "rated power kept: VS_RtTq x VS_RtGnSp x GenEff = {:.1} kW; rated rotor speed {:.3} rpm", elec / 1e3, rated_rotor_rpm);
    if let Some(tilt) = sn.tilt_ignored {
        let _ = writeln!(rep, "(the surfaces are for a level shaft; the deck's {tilt:.1} deg shaft tilt is not modelled)");
    }

    // Pitch loop.
    let mut pitch_factor = None;
    let ipt = pitch_src.as_ref().map(|p| crate::input::pitch_ipt::PitchIpt::read(p)).transpose()?;
    match ipt.as_ref().and_then(pitch_gains) {
        None => {
            let _ = writeln!(rep, "pitch-gain rule: not applied (the deck's pitch controller is not PitchCntrl_ACH's integral + PD Pitch.ipt)");
        }
        Some((g, sch)) => {
            let rb = Rotor { surf: &sb, inertia: rotor_inertia(&fst, &base.stations, base.tip_rad) };
            let rn = Rotor { surf: &sn, inertia: rotor_inertia(&fst, &s.stations, s.tip_rad) };
            let omega = rated_rotor_rpm * RPM;
            let power = fst.VS_RtTq * fst.VS_RtGnSp;
            let speeds: Vec<f64> = (0..7).map(|k| 13.0 + 2.0 * k as f64).collect();
            let pts = |r: &Rotor, f: f64| -> Vec<Option<LoopPoint>> { speeds.iter().map(|&v| controller::loop_point(r.surf, v, omega, power, r.inertia, g, sch, f)).collect() };
            let (pb, pn1) = (pts(&rb, 1.0), pts(&rn, 1.0));
            let fs: Vec<f64> = pb.iter().zip(&pn1).filter_map(|(a, b)| Some((a.as_ref()?, b.as_ref()?))).map(|(a, b)| (a.dq_dpitch * a.schedule / rb.inertia) / (b.dq_dpitch * b.schedule / rn.inertia)).collect();
            if fs.is_empty() {
                let _ = writeln!(rep, "pitch-gain rule: no above-rated speed trims on both surfaces; gains kept");
            } else {
                let f = (fs.iter().map(|x| x.ln()).sum::<f64>() / fs.len() as f64).exp();
                pitch_factor = Some(f);
                let pn = pts(&rn, f);
                let _ = writeln!(rep, "\nPitch loop (Pitch.ipt gains: Kp {:.4}, Ki {:.4} /s, Kd {:.4} s in rad per rad/s at schedule 1); rotor inertia {:.4e} / {:.4e} kg m^2", g.kp, g.ki, g.kd, rb.inertia, rn.inertia);
                let _ = writeln!(rep, "rule: gains x F keeping the baseline's loop frequency, F = geometric mean of (Q_theta gs / I)_base / (Q_theta gs / I)_new = {f:.4}");
                let _ = writeln!(rep, "{:>5} | {:>6} {:>10} {:>7} {:>6} | {:>6} {:>10} {:>7} {:>6} {:>6}", "V", "pitch", "dQ/dth", "w_n", "zeta", "pitch", "dQ/dth", "w_n", "zeta", "zeta1");
                for ((v, b), (n, n1)) in speeds.iter().zip(&pb).zip(pn.iter().zip(&pn1)) {
                    let c = |p: &Option<LoopPoint>| p.map(|p| format!("{:>6.2} {:>10.3e} {:>7.3} {:>6.3}", p.pitch_deg, p.dq_dpitch, p.omega_n, p.zeta)).unwrap_or_else(|| format!("{:>33}", "below rated"));
                    let z1 = n1.map(|p| format!("{:.3}", p.zeta)).unwrap_or_default();
                    let _ = writeln!(rep, "{v:>5.1} | {} | {} {z1:>6}", c(b), c(n));
                }
                let _ = writeln!(rep, "(w_n rad/s, zeta with F; zeta1 with the baseline's gains unchanged)");
            }
        }
    }
    if let (Some(p), Some(_)) = (&pitch_src, &ipt) {
        let txt = pitch_text(&read_text(p)?, new_law.pitch_opt_deg, pitch_factor.unwrap_or(1.0)).map_err(|m| bad(p, "Pitch.ipt", m))?;
        write_text(&dir.join("Pitch.ipt"), &txt)?;
        let _ = writeln!(rep, "Pitch.ipt: minimum pitch CNST(4) = {:.3} deg (pitch at Cp_max), TF 1 and TF 2 numerators x {:.4}", new_law.pitch_opt_deg, pitch_factor.unwrap_or(1.0));
    }

    // Torsion DOF off (the dissertation) and on.
    let with_tors = |flag: &str| edit::insert_after(&t, "EdgeDOF", &format!("{flag:<11} TorsDOF     - First torsional blade mode DOF (flag) [CurveFAST; written by curvefast derive-scaled]")).map_err(|m| bad(base_fst, "EdgeDOF", m));
    write_text(&fst_path, &with_tors("False")?)?;
    let fst_torsion = dir.join(format!("{name}_TorsDOF.fst"));
    write_text(&fst_torsion, &with_tors("True")?)?;
    write_text(&dir.join(format!("{name}_derivation.txt")), &rep)?;
    Ok(DerivedDeck { blade: s, fst: fst_path, fst_torsion, fem, base_law, new_law, pitch_factor, report: rep })
}
