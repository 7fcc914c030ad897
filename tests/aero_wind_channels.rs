//! The hub-height wind channels FAST's CalcOuts writes (WindVxi/yi/zi, HorWindV, TotWindV,
//! HorWndDir: AD_GetUndisturbedWind at (0, 0, FASTHH)) against FAST v7's own `.out` files, for
//! hub-height (Test12 ECD, Test16 EDC) and full-field (Test07, Test13, Test17) wind.

use curvefast::aero::AeroDyn;
use curvefast::input::aerodyn::AeroDynInput;
use curvefast::input::fst::PrimaryFile;
use curvefast::input::paths;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf()
}

/// (names, rows) of a FAST `.out` file.
fn read_out(name: &str) -> (Vec<String>, Vec<Vec<f64>>) {
    let bytes = std::fs::read(root().join("regression/fast-v7.00.01a").join(name)).unwrap();
    let text = String::from_utf8_lossy(&bytes).into_owned();
    let lines: Vec<&str> = text.lines().collect();
    let hdr = lines.iter().position(|l| l.trim_start().starts_with("Time")).unwrap();
    let names = lines[hdr].split('\t').map(|s| s.trim().to_string()).collect();
    let rows = lines[hdr + 2..]
        .iter()
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split('\t').map(|x| x.trim().parse().unwrap()).collect())
        .collect();
    (names, rows)
}

fn check(test: &str, channels: &[&str]) {
    let fst_path = root().join(format!("legacy_inputs/fast-v7.00.01a-certtest/{test}.fst"));
    let fst = PrimaryFile::read(&fst_path).unwrap();
    let ad_path = paths::resolve(&fst_path, 0, "ADFile", &fst.ADFile).unwrap();
    let input = AeroDynInput::read(&ad_path).unwrap();
    let config = curvefast::aero::AeroConfig::fast_initial(&fst.PreCone[..fst.NumBl], fst.HubRad, fst.TipRad);
    let ad = AeroDyn::init_reading_wind(&input, &config).unwrap_or_else(|e| panic!("{test}: {e}"));
    let fasthh = fst.TowerHt + fst.Twr2Shft + fst.OverHang * fst.ShftTilt.sin();
    let (names, rows) = read_out(&format!("{test}.out"));
    for ch in channels {
        let c = names.iter().position(|n| n == ch).unwrap_or_else(|| panic!("{test}: no {ch}"));
        let scale = rows.iter().map(|r| r[c].abs()).fold(0.0, f64::max).max(1.0);
        let mut worst: f64 = 0.0;
        for r in &rows {
            let v = ad.undisturbed_wind(r[0], &[0.0, 0.0, fasthh]).unwrap();
            let hor = (v[0] * v[0] + v[1] * v[1]).sqrt();
            let ours = match *ch {
                "WindVxi" => v[0],
                "WindVyi" => v[1],
                "WindVzi" => v[2],
                "HorWindV" => hor,
                "TotWindV" => (hor * hor + v[2] * v[2]).sqrt(),
                "HorWndDir" => v[1].atan2(v[0]).to_degrees(),
                _ => unreachable!(),
            };
            // ES10.3 keeps four significant digits.
            let tol = 6e-4 * r[c].abs() + 1e-4 * scale;
            worst = worst.max((ours - r[c]).abs() / tol);
            assert!((ours - r[c]).abs() <= tol, "{test} {ch} at t = {}: ours {ours}, FAST {}", r[0], r[c]);
        }
        assert!(worst <= 1.0);
    }
}

#[test]
fn hub_height_wind_channels_test12_ecd() {
    check("Test12", &["HorWindV", "HorWndDir"]);
}

#[test]
fn hub_height_wind_channels_test16_edc() {
    check("Test16", &["TotWindV", "HorWndDir"]);
}

#[test]
fn full_field_wind_channels_test13() {
    check("Test13", &["WindVxi", "WindVyi", "WindVzi", "HorWndDir"]);
}

#[test]
fn full_field_wind_channels_test07_test17() {
    check("Test07", &["TotWindV"]);
    check("Test17", &["TotWindV"]);
}
