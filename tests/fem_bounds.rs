//! curvefem refuses counts and speeds it cannot honour, naming the file, line and variable
//! (issue 12, finding 4), instead of running without bound or printing NaN / `null`.

use std::path::PathBuf;
use std::process::Command;
use std::time::{Duration, Instant};

fn input(nelem: &str, rot_speed: &str, nmodes: &str) -> String {
    let blade = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest/Baseline_Blade.dat");
    format!(
        "------- CurveFEM INPUT FILE ------\nWindPACT test\n\"{}\"    BldFile\n  35.0  TipRad\n  1.75  HubRad\n  {nelem}  NElem\n\"\"  ADFile\n\"{rot_speed}\"  RotSpeed\n 0.0 BlPitch\n 0.0 PreCone\n {nmodes} NModes\nFalse Gyro\n\"\" OutBlade\n",
        blade.display()
    )
}

/// Runs curvefem --json on the input; (exit code, stdout, stderr).
fn curvefem(name: &str, text: &str) -> (Option<i32>, String, String) {
    let d = std::env::temp_dir().join(format!("curvefem-bounds-{name}-{}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    let f = d.join("wp.fem");
    std::fs::write(&f, text).unwrap();
    let t0 = Instant::now();
    let o = Command::new(env!("CARGO_BIN_EXE_curvefem")).arg(&f).arg("--json").output().unwrap();
    assert!(t0.elapsed() < Duration::from_secs(30), "{name}: took {:?}", t0.elapsed());
    std::fs::remove_dir_all(&d).ok();
    (o.status.code(), String::from_utf8_lossy(&o.stdout).to_string(), String::from_utf8_lossy(&o.stderr).to_string())
}

#[test]
fn nmodes_beyond_the_dof_count_is_refused() {
    let (code, _, e) = curvefem("nmodes", &input("10", "0", "2147483647"));
    assert_ne!(code, Some(0));
    assert!(e.contains("wp.fem:11") && e.contains("NModes") && e.contains("60 degrees of freedom"), "{e}");
    let (code, out, e) = curvefem("nmodes-ok", &input("10", "0", "60"));
    assert_eq!(code, Some(0), "{e}");
    assert!(!out.contains("null"));
}

#[test]
fn absurd_rotor_speed_is_refused_never_nan() {
    let (code, out, e) = curvefem("rpm", &input("10", "0 1e308", "6"));
    assert_ne!(code, Some(0), "{out}");
    assert!(e.contains("wp.fem:8") && e.contains("RotSpeed") && e.contains("1e308"), "{e}");
    assert!(!out.contains("null") && !out.contains("NaN"));
}

#[test]
fn element_count_is_bounded() {
    let (code, _, e) = curvefem("nelem", &input("100000", "0", "6"));
    assert_ne!(code, Some(0));
    assert!(e.contains("wp.fem:6") && e.contains("NElem") && e.contains("1-500"), "{e}");
}
