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
