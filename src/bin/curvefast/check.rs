//! `curvefast check DECK.fst`: reads and validates a deck and every file it names, then prints
//! a short summary. Exit status 0 when the deck is good; bad input is returned as an error
//! (main prints it and exits non-zero).

use std::path::PathBuf;
use std::process::ExitCode;

use curvefast::input::deck::Deck;
use curvefast::input::ff_wind::WindFileKind;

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

/// The summary lines printed for a good deck.
pub fn summary(d: &Deck) -> curvefast::Result<Vec<String>> {
    // Building the turbine runs the checks that span files (CurveFAST FE nodes against
    // AeroDyn's, TorsDOF against the blade files), which a run would otherwise refuse later.
    curvefast::model::Turbine::from_deck(d)?;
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
            let outs = d.resolve_outputs()?;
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
    let deck = Deck::load(&args.deck)?;
    let mut lines = summary(&deck)?;
    lines.extend(controller_line(&deck, args.controller.as_deref())?);
    for l in lines {
        println!("{l}");
    }
    Ok(ExitCode::SUCCESS)
}

/// With a controller library (deck lines or `--controller`): loads it as a run would, so that
/// a missing library, entry point or input file is reported here.
fn controller_line(d: &Deck, arg: Option<&str>) -> curvefast::Result<Option<String>> {
    use curvefast::control::bladed::ControllerSpec;
    let spec = arg.map(ControllerSpec::from_arg).or_else(|| ControllerSpec::from_primary(&d.primary));
    let Some(spec) = spec else { return Ok(None) };
    let furl = d.furl.as_ref().filter(|_| d.primary.Furling).map(curvefast::control::params::DeckFurl::from_furl_file);
    let servo = curvefast::control::ServoDyn::from_primary_with(&d.primary, furl, Some(&spec))?;
    let b = servo.bladed.as_ref().expect("a library was given").borrow();
    Ok(Some(format!(
        "  controller: {} ({}){}",
        b.library().display(),
        match b.convention() {
            curvefast::control::bladed::Convention::C => "DISCON, C binding",
            curvefast::control::bladed::Convention::Gfortran => "discon_, gfortran",
        },
        if spec.in_file.is_empty() { String::new() } else { format!(", input file {}", spec.in_file) }
    )))
}
