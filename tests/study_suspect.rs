//! A study case whose run leaves the structural model's small-angle range is marked suspect:
//! the WindPACT 1.5 MW (Test13 as it is) at 9 m/s, seed 1, in the same generated field as
//! `examples/study/windpact_turbulence.toml`, where AeroDyn's dynamic inflow (DYNIN) runs away at
//! about 265 s, as FAST v7.02 does on the same field (README, "It is what FAST v7 does").

use std::path::{Path, PathBuf};

use curvefast::study::{self, Plan, Study};

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn study(dir: &Path, inf_model: &str) -> Study {
    let t = format!(
        "base = \"{ROOT}/legacy_inputs/fast-v7.00.01a-certtest/Test13.fst\"\ndiscard = 30.0\n\
[set]\nADAMSPrep = 1\nTMax = 275.0\nTStart = 0.0\n[set_aerodyn]\nInfModel = \"{inf_model}\"\n\
[wind]\nspeeds = [9]\nseeds = [1]\n\
[turbulence]\nclass = \"A\"\ngrid = [15, 15]\nsize = 84.0\nhub_height = 84.2876\nduration = 630.0\n\
[[channel]]\nname = \"RootMyc1\"\nm = 10\n"
    );
    let p = dir.join("s.toml");
    std::fs::write(&p, t).unwrap();
    Study::read(&p).unwrap()
}

#[test]
fn dynin_blow_up_at_9_mps_is_marked_suspect_and_equil_is_not() {
    let dir = scratch("study_suspect");
    let s = study(&dir, "DYNIN");
    let plan = Plan::new(&s);
    study::validate::validate(&s, &plan).unwrap();
    let st = study::run_case(&s, &plan, &plan.cases[0]);
    assert!(st.ok, "{:?}", st.reason);
    let w = st.warning.clone().expect("the DYNIN run leaves the small-angle range");
    assert!(w.contains("small-angle") && w.contains("t = 265."), "{w}");
    let sum = study::collect(&s, &plan);
    assert!(sum.failures.is_empty(), "{:?}", sum.failures);
    assert_eq!(sum.suspects.len(), 1);
    assert!(sum.results[0].as_ref().unwrap().max_tip > 5.0);
    assert!(sum.cases_csv(&plan).contains(",suspect,"), "{}", sum.cases_csv(&plan));
    assert!(sum.table().contains("suspect (counted above): case 0"), "{}", sum.table());
    // The status file keeps the warning (and reads back without one when there is none).
    assert_eq!(study::case::read_status(&plan.cases[0]).unwrap().warning, Some(w));

    // The same field with equilibrium inflow: no blow-up, no mark.
    let dir = scratch("study_suspect_equil");
    let s = study(&dir, "EQUIL");
    let plan = Plan::new(&s);
    study::validate::validate(&s, &plan).unwrap();
    let st = study::run_case(&s, &plan, &plan.cases[0]);
    assert!(st.ok && st.warning.is_none(), "{st:?}");
    let sum = study::collect(&s, &plan);
    assert!(sum.suspects.is_empty());
    assert!(sum.results[0].as_ref().unwrap().max_tip < 3.0);
    assert!(!sum.cases_csv(&plan).contains("suspect"));
}
