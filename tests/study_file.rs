//! Study files: parsing, errors naming file:line: key, and case expansion.

use std::path::{Path, PathBuf};

use curvefast::study::{Change, Plan, Study, WindSource};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn path() -> PathBuf {
    Path::new(ROOT).join("examples/study/t.toml")
}

const HEAD: &str = "base = \"../../legacy_inputs/fast-v7.00.01a-certtest/Test13.fst\"\n";

fn parse(t: &str) -> Result<Study, String> {
    Study::parse(&path(), t).map_err(|e| e.to_string())
}

#[test]
fn the_example_study_reads() {
    let s = Study::read(&Path::new(ROOT).join("examples/study/windpact_gj.toml")).unwrap();
    assert_eq!(s.speeds.len(), 12);
    assert_eq!(s.speeds[0], 3.0);
    assert_eq!(s.speeds[11], 25.0);
    assert_eq!(s.variations.len(), 2);
    assert_eq!(s.variations[0].change, Change::BladeGj);
    assert_eq!(s.variations[1].change, Change::Column { file: "blade".into(), column: "FlpStff".into() });
    assert_eq!(s.wind, WindSource::Steady { shear: 0.2 });
    assert_eq!(s.channels.iter().map(|c| c.name.as_str()).collect::<Vec<_>>(), ["RootMyc1", "RootMxc1"]);
    assert!(s.fem.is_some() && s.blade.is_none());
    assert!(s.set.iter().any(|x| x.variable == "TorsDOF" && x.value == "True"));
    let p = Plan::new(&s);
    // Baseline plus two factors != 1 per variation, times 12 speeds.
    assert_eq!(p.variants.len(), 5);
    assert_eq!(p.cases.len(), 60);
    assert_eq!(p.variant_of(0, 1.0), 0);
    assert_eq!(p.variants[p.variant_of(1, 1.1)].id, "v2_flap_stiffness_x1.1");
}

#[test]
fn expansion_over_variants_speeds_and_seeds() {
    let t = format!(
        "{HEAD}[wind]\nspeeds = [8, 12]\nfiles = \"wind/{{speed}}mps_{{seed}}.wnd\"\nseeds = [1, 2, 3]\n[[vary]]\nwhat = \"column\"\nfile = \"tower\"\ncolumn = \"TMassDen\"\nfactors = [0.5, 1.0, 2.0]\n"
    );
    let s = parse(&t).unwrap();
    let p = Plan::new(&s);
    assert_eq!(p.variants.len(), 3);
    assert_eq!(p.cases.len(), 3 * 2 * 3);
    for (i, c) in p.cases.iter().enumerate() {
        assert_eq!(c.index, i);
    }
    let c = &p.cases[7];
    assert_eq!((c.variant, c.speed, c.seed.as_str()), (1, 8.0, "2"));
    assert!(c.dir.ends_with("cases/v1_tmassden_of_tower_x0.5/ws8_s2"), "{}", c.dir.display());
}

#[test]
fn errors_name_file_line_and_key() {
    let cases: &[(&str, &str)] = &[
        ("base = 3\n", "t.toml:1: base"),
        ("base = \"nope.fst\"\n[wind]\nspeeds = [8]\n", "t.toml:1: base names \"nope.fst\", which does not exist"),
        (&format!("{HEAD}[wind]\nspeeds = [8, 7]\n"), "t.toml:3: speeds must increase"),
        (&format!("{HEAD}[wind]\nspeeds = [8]\nsteady = true\nseedz = [1]\n"), "t.toml:5: seedz"),
        (&format!("{HEAD}[wind]\nspeeds = [8]\n[[vary]]\nwhat = \"bogus\"\nfactors = [1.1]\n"), "t.toml:4: what must be gj"),
        (&format!("{HEAD}[wind]\nspeeds = [8]\n[[vary]]\nwhat = \"gj\"\nfactors = [0.0]\n"), "t.toml:4: factors must be"),
        (&format!("{HEAD}[wind]\nspeeds = [8]\n[[channel]]\nname = \"RootMyc1\"\nm = -1\n"), "t.toml:4: m "),
        (&format!("{HEAD}vave = 0\n[wind]\nspeeds = [8]\n"), "t.toml:2: vave must be > 0"),
        (&format!("{HEAD}[wind]\nspeeds = [8, 9]\nfiles = \"a.wnd\"\n"), "has no {speed}"),
    ];
    for (text, want) in cases {
        let e = parse(text).unwrap_err();
        assert!(e.contains(want), "{text:?}: got {e:?}, want {want:?}");
    }
}

/// A study with one channel at two Wöhler exponents, a `[[deck]]` and a variation, and the
/// `[reference]` body given (table 4.5's figures).
fn with_reference(body: &str) -> String {
    format!(
        "{HEAD}[wind]\nspeeds = [8]\nsteady = true\n[[channel]]\nname = \"RootMyc1\"\nm = 10\n[[channel]]\nname = \"RootMyc1\"\nm = 4\n[[channel]]\nname = \"RootMxc1\"\nm = 10\n\
[[deck]]\nname = \"B\"\nfile = \"../../legacy_inputs/fast-v7.00.01a-certtest/Test13.fst\"\n\
[[vary]]\nwhat = \"gj\"\nfactors = [1.1]\n[reference]\n{body}\n"
    )
}

/// The 1-based line of the first line of `text` containing `needle`.
fn line(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn reference_section_reads_in_the_summarys_order() {
    let t = with_reference("source = \"Larwood (2009), table 4.5\"\ndeck = \"B\"\nchange = { max_tip = -1, RootMxc1 = 3.7, AEP = 5, RootMyc1_m10 = -6.6 }\nscatter = { RootMyc1_m10 = 1.4, AEP = 0.4 }");
    let r = parse(&t).unwrap().reference.unwrap();
    assert_eq!((r.source.as_str(), r.variant.as_str(), r.line), ("Larwood (2009), table 4.5", "deck_B", line(&t, "[reference]")));
    let want = [("AEP", 5.0), ("RootMyc1_m10", -6.6), ("RootMxc1", 3.7), ("max_tip", -1.0)];
    assert_eq!(r.change, want.iter().map(|(k, x)| (k.to_string(), *x)).collect::<Vec<_>>());
    assert_eq!(r.scatter, vec![("AEP".to_string(), 0.4), ("RootMyc1_m10".to_string(), 1.4)]);
    // A variation's row, and the sub-table form.
    let t = with_reference("variant = \"v1_torsional_stiffness_x1.1\"\n[reference.change]\nRootMyc1_m4 = 2");
    let r = parse(&t).unwrap().reference.unwrap();
    assert_eq!((r.variant.as_str(), r.change.clone(), r.source.as_str()), ("v1_torsional_stiffness_x1.1", vec![("RootMyc1_m4".to_string(), 2.0)], "reference"));
    assert!(parse(&format!("{HEAD}[wind]\nspeeds = [8]\nsteady = true\n")).unwrap().reference.is_none());
}

#[test]
fn bad_reference_sections_name_file_line_and_key() {
    let cases: &[(&str, &str, &str)] = &[
        ("deck = \"C\"\nchange = { AEP = 5 }", "deck = \"C\"", "deck \"C\" is not a [[deck]] name: the decks are B"),
        ("variant = \"v9\"\nchange = { AEP = 5 }", "variant =", "variant \"v9\" is not a summary row other than the baseline: the variants are deck_B, v1_torsional_stiffness_x1.1"),
        ("variant = \"baseline\"\nchange = { AEP = 5 }", "variant =", "variant \"baseline\" is not a summary row"),
        ("deck = \"B\"\nvariant = \"deck_B\"\nchange = { AEP = 5 }", "variant =", "variant and deck both name"),
        ("change = { AEP = 5 }", "[reference]", "deck is missing: [reference] needs deck"),
        ("deck = \"B\"\nchange = { AEP = 5, RootMyc1 = -6.6 }", "change =", "change.RootMyc1 is not one of the summary's labels: AEP, RootMyc1_m10, RootMyc1_m4, RootMxc1, max_tip"),
        ("deck = \"B\"\n[reference.scatter]\nAEP = 0.4\nFlap = 1.4", "Flap =", "scatter.Flap is not one of the summary's labels"),
        ("deck = \"B\"\nscatter = { max_tip = 1 }", "scatter =", "scatter.max_tip has no seed scatter in the summary"),
        ("deck = \"B\"\nscatter = { AEP = -0.4 }", "scatter =", "scatter.AEP must be >= 0"),
        ("deck = \"B\"\nchange = { AEP = \"five\" }", "change =", "change.AEP must be a number (percent), found \"five\""),
        ("deck = \"B\"\nchange = { AEP = nan }", "change =", "change.AEP must be a number"),
        ("deck = \"B\"", "[reference]", "reference gives no figures"),
        ("deck = \"B\"\nsorce = \"x\"", "sorce", "sorce unknown field"),
        ("deck = \"B\"\nchange = 5", "change = 5", "change invalid type"),
    ];
    for (body, at, want) in cases {
        let t = with_reference(body);
        let e = parse(&t).unwrap_err();
        let want = format!("t.toml:{}: {want}", line(&t, at));
        assert!(e.contains(&want), "{body:?}: got {e:?}, want {want:?}");
    }
    // Without any [[deck]] the message says so.
    let t = format!("{HEAD}[wind]\nspeeds = [8]\nsteady = true\n[reference]\ndeck = \"Curve1500\"\nchange = {{ AEP = 5 }}\n");
    let e = parse(&t).unwrap_err();
    assert!(e.contains("t.toml:6: deck \"Curve1500\" is not a [[deck]] name: the study has no [[deck]] entries"), "{e}");
}

#[test]
fn the_scaling_studies_carry_table_4_5() {
    for (f, flap, edge) in [("curve1500_turbulent.toml", "RootMyc1_m10", "RootMxc1_m10"), ("curve1500.toml", "RootMyc1", "RootMxc1")] {
        let s = Study::read(&Path::new(ROOT).join("examples/scaling").join(f)).unwrap();
        let r = s.reference.unwrap();
        assert_eq!((r.source.as_str(), r.variant.as_str()), ("Larwood (2009), table 4.5", "deck_Curve1500"), "{f}");
        let v = |t: &[(String, f64)]| t.iter().map(|(k, x)| (k.clone(), *x)).collect::<Vec<_>>();
        assert_eq!(v(&r.change), [("AEP".into(), 5.0), (flap.into(), -6.6), (edge.into(), 3.7)], "{f}");
        assert_eq!(v(&r.scatter), [("AEP".into(), 0.4), (flap.into(), 1.4), (edge.into(), 0.15)], "{f}");
    }
}
