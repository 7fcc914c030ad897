//! The AeroDyn readers against AeroDyn's own record of what it read: the `.opt` summary files
//! AeroDyn v13.00.00a wrote for the CertTest decks (ADOut, BEDWRT).

use std::path::{Path, PathBuf};

use curvefast::input::aerodyn::{AeroDynInput, HubLoss, InfModel, IndModel, StallMod, TipLoss, TowerInfluence};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

fn opt_lines(n: usize) -> Vec<String> {
    let b = std::fs::read(root().join(format!("regression/fast-v7.00.01a/Test{n:02}.opt"))).unwrap();
    let t: String = b.iter().map(|&c| c as char).collect();
    t.lines().map(|l| l.trim_end_matches('\r').to_string()).collect()
}

/// The value before the TAB of the line whose text after the TAB starts with `label`.
fn opt_value<'a>(lines: &'a [String], label: &str) -> &'a str {
    lines
        .iter()
        .find_map(|l| l.split_once('\t').filter(|(_, r)| r.trim_start().starts_with(label)).map(|(v, _)| v))
        .unwrap_or_else(|| panic!("no {label}"))
}

fn num(s: &str) -> f64 {
    s.trim().parse::<f64>().unwrap_or_else(|_| panic!("not a number: {s:?}"))
}

/// Equal to the printed precision: relative 1e-5 of the larger or absolute 5e-5.
fn close(a: f64, printed: f64) -> bool {
    (a - printed).abs() <= 5e-5_f64.max(1e-5 * printed.abs().max(a.abs()))
}

#[test]
fn aerodyn_files_match_aerodyn_opt_echo() {
    for n in 1..=17 {
        let a = AeroDynInput::read(&root().join(format!("legacy_inputs/fast-v7.00.01a-certtest/Test{n:02}_AD.ipt")))
            .unwrap_or_else(|e| panic!("{e}"));
        let o = opt_lines(n);
        let ctx = format!("Test{n:02}");
        assert_eq!(o[4].trim_end(), a.Title, "{ctx}");
        let stall = match a.StallMod {
            StallMod::Beddoes => "BEDDOES",
            StallMod::Steady => "STEADY",
        };
        assert_eq!(opt_value(&o, "Dynamic stall model"), stall, "{ctx}");
        assert_eq!(opt_value(&o, "Aerodynamic pitching"), if a.UseCm { "USE_CM" } else { "NO_CM" }, "{ctx}");
        let inf = if a.InfModel == InfModel::Dynin { "DYNIN" } else { "EQUIL" };
        assert_eq!(opt_value(&o, "Inflow model"), inf, "{ctx}");
        let ind = match a.IndModel {
            IndModel::None => "NONE",
            IndModel::Wake => "WAKE",
            IndModel::Swirl => "SWIRL",
        };
        assert_eq!(opt_value(&o, "Induction factor model"), ind, "{ctx}");
        let (tl, hl) = if a.InfModel == InfModel::Dynin {
            ("[Not Used]", "[Not Used]")
        } else {
            (
                match a.TLModel {
                    TipLoss::None => "NONE",
                    TipLoss::Prandtl => "PRAND",
                    TipLoss::GTech => "GTECH",
                },
                match a.HLModel {
                    HubLoss::None => "NONE",
                    HubLoss::Prandtl => "PRAND",
                },
            )
        };
        assert_eq!(opt_value(&o, "Tip-loss model"), tl, "{ctx}");
        assert_eq!(opt_value(&o, "Hub-loss model"), hl, "{ctx}");
        assert_eq!(opt_value(&o, "Wind file name"), format!("\"{}\"", a.WindFile), "{ctx}");
        let TowerInfluence::Shadow { TwrShad, ShadHWid, T_Shad_Refpt } = a.Tower else { panic!("{ctx}") };
        for (label, v) in [
            ("Convergence tolerance", a.AToler),
            ("Wind reference (hub) height", a.HH),
            ("Tower shadow centerline velocity deficit", TwrShad),
            ("Tower shadow half width", ShadHWid),
            ("Tower shadow reference point", T_Shad_Refpt),
            ("Air density", a.AirDens),
            ("Kinematic air viscosity", a.KinVisc),
            ("Time interval for aerodynamic", a.DTAero),
            ("Number of airfoil files", a.NumFoil as f64),
            ("Number of blade elements", a.BldNodes as f64),
        ] {
            let p = num(opt_value(&o, label));
            // The .opt prints 3 decimals for some values (84.2876 -> 84.288).
            assert!((v - p).abs() <= 5e-4_f64.max(1e-5 * p.abs()), "{ctx} {label}: {v} vs {p}");
        }
        // Airfoil names follow the NumFoil line.
        let k = o.iter().position(|l| l.contains("Number of airfoil files")).unwrap();
        for (i, name) in a.FoilNm.iter().enumerate() {
            assert_eq!(o[k + 1 + i], format!("\"{name}\""), "{ctx}");
        }
        // Element table: RELM, Twist (deg), DR, Chord, NFoil, Print?.
        let h = o.iter().position(|l| l.contains("Element     RELM")).unwrap();
        for (i, e) in a.elements.iter().enumerate() {
            let f: Vec<&str> = o[h + 3 + i].split_whitespace().collect();
            assert_eq!(f[0].parse::<usize>().unwrap(), i + 1, "{ctx}");
            assert!(close(e.RNodes, num(f[1])), "{ctx} RELM {i}");
            assert!(close(e.AeroTwst.to_degrees(), num(f[2])), "{ctx} twist {i}");
            assert!(close(e.DRNodes, num(f[3])), "{ctx} DR {i}");
            assert!(close(e.Chord, num(f[4])), "{ctx} chord {i}");
            assert_eq!(f[5].parse::<usize>().unwrap(), e.NFoil, "{ctx}");
            assert_eq!(f[6] == "Yes", e.PrnElm, "{ctx} print {i}");
        }
        // Beddoes parameters (F8.4 per airfoil), one block per table of the first file.
        if a.StallMod == StallMod::Beddoes {
            let mut blocks = o.iter().enumerate().filter(|(_, l)| l.contains("BEDDOES DYNAMIC STALL PARAMETERS"));
            for t in 0..a.airfoils[0].NTables {
                let (b, _) = blocks.next().unwrap();
                let row = |label: &str| -> Vec<f64> {
                    let l = o[b..].iter().find(|l| l.trim_start().starts_with(label)).unwrap();
                    l.trim_start()[label.len()..].split_whitespace().map(num).collect()
                };
                for (label, get) in [
                    ("CN SLOPE", (|p: &curvefast::input::airfoil::BeddoesParams| p.CNA) as fn(&_) -> f64),
                    ("STALL CN (UPPER)", |p| p.CNS),
                    ("STALL CN (LOWER)", |p| p.CNSL),
                    ("ZERO LIFT AOA", |p| p.AOL.to_degrees()),
                    ("MIN DRAG AOA", |p| p.AOD.to_degrees()),
                    ("MIN DRAG COEFF", |p| p.CDO),
                ] {
                    let printed = row(label);
                    assert_eq!(printed.len(), a.NumFoil, "{ctx} {label}");
                    for (i, f) in a.airfoils.iter().enumerate() {
                        if t < f.NTables {
                            let v = get(f.tables[t].beddoes.as_ref().unwrap());
                            assert!((v - printed[i]).abs() <= 5.1e-5, "{ctx} {label} foil {}: {v} vs {}", i + 1, printed[i]);
                        }
                    }
                }
            }
        }
    }
}
