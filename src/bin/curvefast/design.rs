//! `curvefast derive-scaled BASE.fst`: the scaled swept rotor of Larwood (2009), section 4.3.1,
//! as a deck; `curvefast perf DECK.fst`: steady Cp/Ct/Cq surfaces (the WT_Perf step) and the
//! variable-speed constants they give.

use std::path::PathBuf;
use std::process::ExitCode;

use curvefast::design::{controller, perf, scaled_deck, scaling::Recipe};

#[derive(clap::Args)]
pub struct DeriveArgs {
    /// The baseline deck (e.g. CertTest Test13.fst, the WindPACT 1.5 MW).
    pub base: PathBuf,
    /// Output folder.
    #[arg(long, short = 'o')]
    pub out: PathBuf,
    /// Name of the new rotor's files.
    #[arg(long, default_value = "Curve1500")]
    pub name: String,
    /// Swept-area ratio new / baseline.
    #[arg(long, default_value_t = 1.25)]
    pub area_ratio: f64,
    /// The baseline's design tip-speed ratio (scaled by the radius ratio).
    #[arg(long, default_value_t = 7.0)]
    pub design_tsr: f64,
    /// Tip sweep of eq. 3.27 (m).
    #[arg(long, default_value_t = 2.8)]
    pub tip_sweep: f64,
    /// Blade fraction where the sweep starts.
    #[arg(long, default_value_t = 0.4)]
    pub sweep_onset: f64,
    /// Exponent of eq. 3.27.
    #[arg(long, default_value_t = 2.0)]
    pub sweep_exponent: f64,
    /// Factor on the torsional stiffness GJ (0.26 = 74% lower).
    #[arg(long, default_value_t = 0.26)]
    pub gj_factor: f64,
}

pub fn derive(a: DeriveArgs) -> curvefast::Result<ExitCode> {
    let recipe = Recipe {
        area_ratio: a.area_ratio,
        design_tsr: a.design_tsr,
        tip_sweep: a.tip_sweep,
        sweep_onset: a.sweep_onset,
        sweep_exponent: a.sweep_exponent,
        gj_factor: a.gj_factor,
        ..Recipe::default()
    };
    let d = scaled_deck::derive_deck(&a.base, &recipe, &a.out, &a.name, &scaled_deck::PerfGrid::default())?;
    out!("{}", d.report);
    outln!("\nwrote {} (torsion DOF off, as the dissertation) and {} (on)", d.fst.display(), d.fst_torsion.display());
    Ok(ExitCode::SUCCESS)
}

#[derive(clap::Args)]
pub struct PerfArgs {
    /// The deck.
    pub deck: PathBuf,
    /// Tip-speed ratios, a:step:end.
    #[arg(long, default_value = "2:0.25:15")]
    pub tsr: String,
    /// Pitch angles (deg), a:step:end.
    #[arg(long, default_value = "-4:0.5:28")]
    pub pitch: String,
    /// Wind speed of the runs (m/s).
    #[arg(long, default_value_t = 8.0)]
    pub wind: f64,
    /// Output file (ROSCO's Cp_Ct_Cq layout); default DECK_Cp_Ct_Cq.txt beside the deck.
    #[arg(long, short = 'o')]
    pub out: Option<PathBuf>,
}

pub fn perf(a: PerfArgs) -> curvefast::Result<ExitCode> {
    let bad = |m: String| curvefast::Error::Input(curvefast::InputError::invalid(std::path::Path::new("curvefast perf"), None, "--tsr/--pitch", m));
    let tsr = perf::parse_range(&a.tsr).map_err(bad)?;
    let pitch = perf::parse_range(&a.pitch).map_err(bad)?;
    if !(a.wind > 0.0) || tsr.iter().any(|t| !(*t > 0.0)) {
        return Err(bad("tip-speed ratios and the wind speed must be > 0".into()));
    }
    let s = perf::surfaces(&a.deck, &tsr, &pitch, a.wind)?;
    let stem = a.deck.file_stem().map(|x| x.to_string_lossy().to_string()).unwrap_or_else(|| "rotor".into());
    let out = a.out.unwrap_or_else(|| a.deck.with_file_name(format!("{stem}_Cp_Ct_Cq.txt")));
    std::fs::write(&out, s.rosco_text(&stem)).map_err(|e| curvefast::Error::io(&out, e))?;
    let (cp, l, p) = s.cp_max();
    outln!("{}: Cp_max {cp:.4} at tip-speed ratio {l:.2}, pitch {p:.2} deg (steady BEM, rigid rotor, {} m/s)", a.deck.display(), a.wind);
    if let Some(t) = s.tilt_ignored {
        outln!("  (level shaft: the deck's {t:.1} deg shaft tilt is not modelled)");
    }
    let fst = curvefast::input::fst::PrimaryFile::read(&a.deck)?;
    if fst.VSContrl == 1 {
        let rated = fst.VS_RtGnSp / controller::RPM;
        let law = controller::torque_law(&s, fst.GBRatio, rated, fst.VS_RtTq);
        outln!("  k = 0.5 rho pi R^5 Cp_max / lambda^3 / N^3 = {:.6} N m/rpm^2 (deck VS_Rgn2K {:.6})", law.k_rpm2, fst.VS_Rgn2K * controller::RPM * controller::RPM);
        outln!("  with the deck's VS_RtTq {:.2} N m at {:.1} rpm: VS_SlPc {:.4} %, region 2 ends at {:.1} rpm", law.rated_torque, rated, law.slip_pct, law.transition_rpm);
    }
    outln!("wrote {}", out.display());
    Ok(ExitCode::SUCCESS)
}
