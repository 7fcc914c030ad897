//! `curvefast check DECK.fst`: builds the deck's run as the run does (`sim::prepare`), takes its
//! first step into memory (nothing written), then prints a short summary. Exit status 0 when the deck is good; bad input is returned as an error
//! (main prints it and exits non-zero).

use std::path::PathBuf;
use std::process::ExitCode;

use curvefast::input::deck::Deck;
use curvefast::input::ff_wind::WindFileKind;
use curvefast::sim::prepare::{check, PreparedRun};

#[derive(clap::Args)]
pub struct Args {
    /// The FAST primary input file (.fst).
    pub deck: PathBuf,
    /// Also load this controller library (as `curvefast DECK --controller`).
    #[arg(long, value_name = "LIB[:INFILE]")]
    pub controller: Option<String>,
}

/// The enabled degrees of freedom, by their FAST flag names.
fn dofs(d: &Deck) -> Vec<&'static str> {
    let p = &d.primary;
    let mut v = Vec::new();
    let mut add = |on: bool, name: &'static str| {
        if on {
            v.push(name)
        }
    };
    add(p.FlapDOF1, "FlapDOF1");
    add(p.FlapDOF2, "FlapDOF2");
    add(p.EdgeDOF, "EdgeDOF");
    add(p.TorsDOF, "TorsDOF");
    add(p.TeetDOF, "TeetDOF");
    add(p.DrTrDOF, "DrTrDOF");
    add(p.GenDOF, "GenDOF");
    add(p.YawDOF, "YawDOF");
    add(p.TwFADOF1, "TwFADOF1");
    add(p.TwFADOF2, "TwFADOF2");
    add(p.TwSSDOF1, "TwSSDOF1");
    add(p.TwSSDOF2, "TwSSDOF2");
    if let Some(f) = &d.furl {
        add(f.RFrlDOF, "RFrlDOF");
        add(f.TFrlDOF, "TFrlDOF");
    }
    if let Some(pf) = &d.platform {
        add(pf.PtfmSgDOF, "PtfmSgDOF");
        add(pf.PtfmSwDOF, "PtfmSwDOF");
        add(pf.PtfmHvDOF, "PtfmHvDOF");
        add(pf.PtfmRDOF, "PtfmRDOF");
        add(pf.PtfmPDOF, "PtfmPDOF");
        add(pf.PtfmYDOF, "PtfmYDOF");
    }
    v
}

fn wind_kind_name(k: &WindFileKind) -> &'static str {
    match k {
        WindFileKind::HubHeight { .. } => "hub-height",
        WindFileKind::Bladed { twr: Some(_), .. } => "full-field Bladed-style, with tower file",
        WindFileKind::Bladed { .. } => "full-field Bladed-style",
        WindFileKind::TurbSim { .. } => "full-field TurbSim",
    }
}

/// The summary lines printed for a good deck, from its prepared run.
pub fn summary(run: &PreparedRun) -> curvefast::Result<Vec<String>> {
    let d = &run.deck;
    let p = &d.primary;
    let dof = dofs(d);
    let mut out = vec![
        format!("{}: deck OK", d.fst_path.display()),
        format!("  title:      {}", p.FTitle),
        format!("  revision:   {}", p.revision.describe()),
        format!("  rotor:      NumBl {}, TipRad {} m, HubHt {:.4} m", p.NumBl, p.TipRad, p.hub_height()),
        format!(
            "  DOFs:       {} enabled{}{}",
            dof.len(),
            if dof.is_empty() { "" } else { ": " },
            dof.join(" ")
        ),
        match &d.aerodyn {
            Some(ad) => format!("  nodes:      BldNodes {}, TwrNodes {}", ad.BldNodes, p.TwrNodes),
            None => format!("  nodes:      TwrNodes {}", p.TwrNodes),
        },
        {
            let outs = &run.channels;
            let invalid = outs.iter().filter(|o| o.invalid).count();
            if invalid > 0 {
                format!("  outputs:    {} channels ({invalid} invalid for this turbine, written as zero)", outs.len())
            } else {
                format!("  outputs:    {} channels", outs.len())
            }
        },
        format!(
            "  analysis:   {}",
            if p.AnalMode == 2 { "linearization (AnalMode 2)" } else { "time-marching simulation (AnalMode 1)" }
        ),
    ];
    if let Some(ad) = &d.aerodyn {
        out.push(format!(
            "  wind:       {} ({}){}",
            ad.WindFile,
            wind_kind_name(&ad.Wind),
            if p.CompAero { "" } else { "; CompAero is False, no aerodynamic loads" }
        ));
    }
    if p.ADAMSPrep != 1 {
        out.push(format!("  note:       ADAMSPrep {} (no ADAMS dataset is built by this program)", p.ADAMSPrep));
    }
    Ok(out)
}

pub fn main(args: Args) -> curvefast::Result<ExitCode> {
    // The run's own preparation (every file, controller, AeroDyn element, airfoil table and
    // wind file, the turbine's consistency checks) and its first step into memory: a deck
    // this accepts is a deck whose run starts.
    use curvefast::control::bladed::ControllerSpec;
    let spec = args.controller.as_deref().map(ControllerSpec::from_arg);
    let run = check(&args.deck, spec.as_ref())?;
    let mut lines = summary(&run)?;
    lines.extend(controller_line(&run));
    for l in lines {
        outln!("{l}");
    }
    Ok(ExitCode::SUCCESS)
}

/// With a controller library (deck lines or `--controller`), loaded by the run's own
/// preparation: which library, which entry point, which input file.
fn controller_line(run: &PreparedRun) -> Option<String> {
    let b = run.forcing.servo.bladed.as_ref()?.borrow();
    Some(format!(
        "  controller: {} ({}){}",
        b.library().display(),
        match b.convention() {
            curvefast::control::bladed::Convention::C => "DISCON, C binding",
            curvefast::control::bladed::Convention::Gfortran => "discon_, gfortran",
        },
        if b.in_file().is_empty() { String::new() } else { format!(", input file {}", b.in_file()) }
    ))
}
