//! Set-up shared by the study tests (`study_run`, `study_validate`): scratch folders and the
//! small study of Test13's WindPACT turbine that they vary.
#![allow(dead_code)] // each test crate uses its part

use std::path::{Path, PathBuf};

pub const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// An empty folder `name` under Cargo's scratch folder for integration tests.
pub fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Two steady winds.
pub const WIND: &str = "speeds = [8, 14]\nsteady = true";
/// Blade mass through the blade file's BMassDen column.
pub const VARY: &str = "file = \"blade\"\ncolumn = \"BMassDen\"";

/// A small study of Test13 (6 s runs, one variation by 1.1): `extra` goes at the top, `set`
/// into `[set]` after TMax and TStart, `wind` is the wind table's body, `vary` the
/// variation's file/column lines, `channel` the one judged channel.
pub fn test13_study(extra: &str, set: &str, wind: &str, vary: &str, channel: &str) -> String {
    format!(
        "base = \"{ROOT}/legacy_inputs/fast-v7.00.01a-certtest/Test13.fst\"\n{extra}\n[set]\nTMax = 6.0\nTStart = 0.0\n{set}\n[wind]\n{wind}\n[[channel]]\nname = \"{channel}\"\nm = 10\n[[vary]]\nname = \"Blade mass\"\nwhat = \"column\"\n{vary}\nfactors = [1.1]\n"
    )
}

/// The study text written to `dir/s.toml`.
pub fn write_study(dir: &Path, text: &str) -> PathBuf {
    let p = dir.join("s.toml");
    std::fs::write(&p, text).unwrap();
    p
}
