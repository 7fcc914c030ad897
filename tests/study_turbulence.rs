//! A study in turbulent wind made by the built-in generator (`[turbulence]`): a 5x5 grid, two
//! seeds, short runs of Test13's WindPACT deck, end to end; the fields cached by their input
//! (reused when unchanged, made again when changed, byte-identical when remade); validation
//! errors on the study file's lines.

use std::path::{Path, PathBuf};

use curvefast::study::{self, turbulence, Plan, Study, WindSource};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn text(turb: &str) -> String {
    format!(
        "base = \"{ROOT}/legacy_inputs/fast-v7.00.01a-certtest/Test13.fst\"\ndiscard = 1.0\n[set]\nADAMSPrep = 1\nTMax = 5.0\nTStart = 0.0\n\
[wind]\nspeeds = [12]\nseeds = [1, 2]\n\
[turbulence]\n{turb}\n\
[[channel]]\nname = \"RootMyc1\"\nm = 10\n"
    )
}

const TURB: &str = "class = \"A\"\ngrid = [5, 5]\nsize = 84.0\nhub_height = 84.2876\ntime_step = 0.1\nduration = 20.0";

fn read(dir: &Path, t: &str) -> Study {
    let p = dir.join("s.toml");
    std::fs::write(&p, t).unwrap();
    Study::read(&p).unwrap()
}

fn validate_err(dir: &Path, turb: &str) -> String {
    let s = read(dir, &text(turb));
    let plan = Plan::new(&s);
    study::validate::validate(&s, &plan).unwrap_err().to_string()
}

#[test]
fn turbulent_study_end_to_end_with_cached_fields() {
    let dir = scratch("study_turbulence");
    let s = read(&dir, &text(TURB));
    let WindSource::Turbulence { spec, seeds } = &s.wind else { panic!("{:?}", s.wind) };
    assert_eq!((spec.grid, spec.size, spec.duration, seeds.clone()), ([5, 5], [84.0, 84.0], 20.0, vec!["1".to_string(), "2".to_string()]));
    let plan = Plan::new(&s);
    assert_eq!(plan.cases.len(), 2);
    // Validation makes both fields.
    study::validate::validate(&s, &plan).unwrap();
    let bts: Vec<PathBuf> = seeds.iter().map(|sd| turbulence::bts_path(&s, 12.0, sd)).collect();
    let first: Vec<Vec<u8>> = bts.iter().map(|p| std::fs::read(p).unwrap()).collect();
    assert_ne!(first[0], first[1], "two seeds, two fields");
    let key = std::fs::read_to_string(bts[0].with_file_name("key.txt")).unwrap();
    assert!(key.contains("12") && key.contains("RandSeed1") && key.contains("\"A\""), "{key}");
    // The cases run on them.
    for c in &plan.cases {
        let st = study::run_case(&s, &plan, c);
        assert!(st.ok && st.warning.is_none(), "{st:?}");
        let ad = std::fs::read_to_string(c.dir.join("Test13_AD.ipt")).unwrap();
        assert!(ad.contains(&format!("ws12_s{}/turbsim.bts", c.seed)), "{ad}");
    }
    let sum = study::collect(&s, &plan);
    assert!(sum.failures.is_empty(), "{:?}", sum.failures);
    let r = sum.results[0].as_ref().unwrap();
    assert!(r.mean_power > 0.0 && !r.cycles[0].is_empty());
    // Rerun: cached, nothing made.
    let mtime = std::fs::metadata(&bts[0]).unwrap().modified().unwrap();
    assert_eq!(turbulence::prepare(&s, spec, seeds).unwrap(), (0, 2));
    assert_eq!(std::fs::metadata(&bts[0]).unwrap().modified().unwrap(), mtime);
    assert!(study::is_finished(&s, &plan, &plan.cases[0]));
    // A field made again from the same input is byte-identical.
    std::fs::remove_dir_all(bts[0].parent().unwrap()).unwrap();
    assert_eq!(turbulence::prepare(&s, spec, seeds).unwrap(), (1, 1));
    assert_eq!(std::fs::read(&bts[0]).unwrap(), first[0]);
    // Moving the table in the file (the same input) keeps the cases finished.
    let s3 = read(&dir, &format!("# a comment line\n{}", text(TURB)));
    assert!(study::is_finished(&s3, &Plan::new(&s3), &plan.cases[0]));
    // A changed input makes both again, and the cases are no longer finished.
    let s2 = read(&dir, &text(&TURB.replace("\"A\"", "\"B\"")));
    let WindSource::Turbulence { spec: spec2, .. } = &s2.wind else { unreachable!() };
    assert!(!turbulence::is_cached(&s2, spec2, 12.0, "1"));
    assert!(!study::is_finished(&s2, &Plan::new(&s2), &plan.cases[0]));
    assert_eq!(turbulence::prepare(&s2, spec2, seeds).unwrap(), (2, 0));
    assert_ne!(std::fs::read(&bts[0]).unwrap(), first[0]);
}

#[test]
fn turbulence_errors_name_the_study_line() {
    let dir = scratch("study_turbulence_errors");
    // Lines: [turbulence] is line 10, its keys follow from 11.
    let e = validate_err(&dir, &TURB.replace("size = 84.0", "size = 60.0"));
    assert!(e.contains("s.toml:13: size") && e.contains("does not cover the rotor") && e.contains("35"), "{e}");
    let e = validate_err(&dir, &format!("model = \"SMOOTH\"\n{TURB}"));
    assert!(e.contains("s.toml:11: model") && e.contains("SMOOTH"), "{e}");
    let e = validate_err(&dir, &TURB.replace("duration = 20.0", "duration = 3.0"));
    assert!(e.contains("s.toml:16: duration") && e.contains("TMax = 5"), "{e}");
    let e = validate_err(&dir, &format!("{TURB}\nclass = \"Q\"").replace("class = \"A\"\n", ""));
    assert!(e.contains("s.toml:16: class") && e.contains("IECturbc"), "{e}");
    // Read errors.
    let p = dir.join("s.toml");
    let bad = |t: &str| {
        std::fs::write(&p, t).unwrap();
        Study::read(&p).unwrap_err().to_string()
    };
    let e = bad(&text(&TURB.replace("grid = [5, 5]", "grid = [1, 5]")));
    assert!(e.contains("s.toml:12: grid") && e.contains("2-200"), "{e}");
    let e = bad(&text(&TURB.replace("size = 84.0\n", "")));
    assert!(e.contains("size") && e.contains("is missing"), "{e}");
    let e = bad(&text(TURB).replace("seeds = [1, 2]", "seeds = [\"a\"]"));
    assert!(e.contains("seeds") && e.contains("integers"), "{e}");
    let e = bad(&text(TURB).replace("seeds = [1, 2]", "steady = true"));
    assert!(e.contains("turbulence") && e.contains("leave steady and files out"), "{e}");
    let e = bad(&text(&format!("{TURB}\nrng = \"MT\"")));
    assert!(e.contains("s.toml:17: rng"), "{e}");
    let e = bad(&text(&format!("{TURB}\nspeed = 3")));
    assert!(e.contains("s.toml:17") && e.contains("unknown field"), "{e}");
}
