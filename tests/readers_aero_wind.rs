//! Wind-file readers: CertTest hub-height and Bladed-style files checked against their raw
//! contents, synthetic TurbSim, old-style Bladed and tower files, the wind-kind rules, and
//! truncated or corrupt files.

use std::path::{Path, PathBuf};

use curvefast::input::ff_wind::{
    wind_kind, BladedSummary, FullFieldFormat, FullFieldWind, WindFileKind,
};
use curvefast::input::hh_wind::HubHeightWind;

fn wind(rel: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest/Wind").join(rel)
}

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("cf_readers_aero_wind_{}_{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn le_i16(b: &[u8], at: usize) -> i16 {
    i16::from_le_bytes([b[at], b[at + 1]])
}
fn le_f32(b: &[u8], at: usize) -> f64 {
    f32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]]) as f64
}

#[test]
fn certtest_hub_height_files() {
    let w = HubHeightWind::read(&wind("WP_Baseline/ECD_00PR.wnd")).unwrap();
    assert_eq!(w.NumComments, 15);
    let last = w.NumDataLines() - 1;
    assert_eq!((w.Tdata[last], w.V[last], w.VShr[last], w.VGust[last]), (600.0, 11.8, 0.2, 15.0));
    assert!((w.Delta[last] - 61.017f64.to_radians()).abs() < 1e-12);
    let w = HubHeightWind::read(&wind("UAE_VI/PwrCrv.wnd")).unwrap();
    assert_eq!(w.Tdata, vec![0.0, 5.0, 25.0, 9999.9]);
    assert_eq!(w.V, vec![5.0, 5.0, 25.0, 25.0]);
    let w = HubHeightWind::read(&wind("AWT27/Shr12_30.wnd")).unwrap();
    assert_eq!(w.NumDataLines(), 3);
    assert_eq!(w.VShr, vec![0.2; 3]);
    let w = HubHeightWind::read(&wind("SWRT/EOG_01_R.WND")).unwrap();
    assert_eq!(w.Tdata[0], 0.0);
    assert_eq!(*w.Tdata.last().unwrap(), 600.0);
    assert_eq!(*w.VZ.last().unwrap(), 1.670);
    for f in ["AOC/NoShr_12.wnd", "AOC/Shr11_30.wnd", "AWT27/NoShr_12.wnd", "UAE_VI/Shr11_30.wnd", "SWRT/EDC_01NR.WND"] {
        let w = HubHeightWind::read(&wind(f)).unwrap_or_else(|e| panic!("{e}"));
        assert!(w.NumDataLines() >= 3, "{f}");
    }
}

/// Header of a new-style (-99, turbulence type 4) Bladed file is 104 bytes; the grid values
/// follow as 2-byte integers, columns right to left for clockwise files.
#[test]
fn certtest_bladed_files_against_raw_bytes() {
    for (f, ny, nz, steps, refht) in [
        ("AWT27/42m_12mps.wnd", 6, 6, 1455, 42.672),
        ("WP_Baseline/84m_12mps.wnd", 7, 7, 940, 84.288),
        ("AOC/25m_12mps.wnd", 6, 6, 1430, 25.0),
        ("SWRT/35m_16mps.wnd", 6, 6, 1410, 34.619),
    ] {
        let path = wind(f);
        let kind = wind_kind(&path).unwrap();
        assert!(matches!(kind, WindFileKind::Bladed { .. }), "{f}");
        let ff = FullFieldWind::read(&path).unwrap();
        let raw = std::fs::read(&path).unwrap();
        assert_eq!((ff.NYGrids, ff.NZGrids, ff.NFFSteps, ff.NFFComp, ff.NTGrids), (ny, nz, steps, 3, 0), "{f}");
        assert!(!ff.Periodic);
        assert_eq!(ff.RefHt, refht);
        let (dz, dy, dx, u) = (le_f32(&raw, 32), le_f32(&raw, 36), le_f32(&raw, 40), le_f32(&raw, 48));
        assert_eq!((ff.FFDZ, ff.FFDY, ff.MeanFFWS), (dz, dy, u));
        assert!((ff.FFDTime - dx / u).abs() < 1e-15 && (ff.FFRate * ff.FFDTime - 1.0).abs() < 1e-12);
        assert!((ff.GridBase - (refht - 0.5 * dz * (nz as f64 - 1.0))).abs() < 1e-12);
        assert!((ff.FFYHWid - 0.5 * dy * (ny as f64 - 1.0)).abs() < 1e-12);
        let ti = [le_f32(&raw, 20), le_f32(&raw, 24), le_f32(&raw, 28)];
        let FullFieldFormat::Bladed { CWise, TI, TurbType, .. } = &ff.format else { panic!() };
        assert!(*CWise);
        assert_eq!(*TurbType, Some(4));
        assert_eq!(*TI, ti);
        // Samples: (time step, row, file column, component).
        for &(it, iz, col, c) in &[(0, 0, 0, 0), (1, 2, 1, 1), (steps / 2, nz - 1, ny - 1, 2), (steps - 1, 3, 4, 0)] {
            let at = 104 + 2 * (((it * nz + iz) * ny + col) * 3 + c);
            let off = if c == 0 { 1.0 } else { 0.0 };
            let expect = u * (off + 0.00001 * ti[c] * le_i16(&raw, at) as f64);
            let got = ff.velocity(it, iz, ny - 1 - col)[c];
            assert!((got - expect).abs() < 1e-12, "{f} {it} {iz} {col} {c}: {got} vs {expect}");
        }
    }
}

fn push_i16(v: &mut Vec<u8>, x: i16) {
    v.extend_from_slice(&x.to_le_bytes());
}
fn push_i32(v: &mut Vec<u8>, x: i32) {
    v.extend_from_slice(&x.to_le_bytes());
}
fn push_f32(v: &mut Vec<u8>, x: f32) {
    v.extend_from_slice(&x.to_le_bytes());
}

/// A TurbSim file: 2 x 3 grid, 2 tower points, 4 steps.
fn turbsim_bytes() -> Vec<u8> {
    let mut b = Vec::new();
    push_i16(&mut b, 7);
    for n in [2, 3, 2, 4] {
        push_i32(&mut b, n); // nz, ny, ntwr, nt
    }
    for x in [5.0f32, 4.0, 0.05, 10.0, 80.0, 77.5] {
        push_f32(&mut b, x); // dz, dy, dt, uhub, zhub, gridbase
    }
    for (s, o) in [(1000.0f32, -10000.0f32), (2000.0, 0.0), (4000.0, 100.0)] {
        push_f32(&mut b, s);
        push_f32(&mut b, o);
    }
    let desc = b"Generated by a test.";
    push_i32(&mut b, desc.len() as i32);
    b.extend_from_slice(desc);
    let mut k: i16 = 0;
    for _it in 0..4 {
        for _ in 0..(2 * 3 + 2) * 3 {
            push_i16(&mut b, k.wrapping_mul(37));
            k += 1;
        }
    }
    b
}

#[test]
fn turbsim_synthetic() {
    let d = tmp("bts");
    let p = d.join("turb.bts");
    let bytes = turbsim_bytes();
    std::fs::write(&p, &bytes).unwrap();
    assert_eq!(wind_kind(&p).unwrap(), WindFileKind::TurbSim { bts: p.clone() });
    let ff = FullFieldWind::read(&p).unwrap();
    assert_eq!((ff.NZGrids, ff.NYGrids, ff.NTGrids, ff.NFFSteps), (2, 3, 2, 4));
    assert_eq!((ff.FFDZ, ff.FFDY, ff.MeanFFWS, ff.RefHt, ff.GridBase), (5.0, 4.0, 10.0, 80.0, 77.5));
    assert!((ff.FFDTime - 0.05f32 as f64).abs() < 1e-15);
    assert_eq!(ff.format, FullFieldFormat::TurbSim { description: "Generated by a test.".into() });
    // Values per step: grid (iz, iy, c), then tower (k, c); 24 per step.
    let raw = |n: usize| ((n as i16).wrapping_mul(37)) as f64;
    let scale = [(1000.0, -10000.0), (2000.0, 0.0), (4000.0, 100.0)];
    let (it, iz, iy, c) = (2, 1, 2, 2);
    let n = it * 24 + (iz * 3 + iy) * 3 + c;
    assert_eq!(ff.velocity(it, iz, iy)[c], (raw(n) - scale[c].1) / scale[c].0);
    let n = 3 * 24 + 18 + 3 + 0;
    assert_eq!(ff.tower_velocity(3, 1)[0], (raw(n) - scale[0].1) / scale[0].0);
    // Truncated anywhere: an error naming the file, never a panic.
    for cut in [1, 10, 40, 70, 90, bytes.len() - 1] {
        let e = FullFieldWind::parse_turbsim(&p, &bytes[..cut]).unwrap_err().to_string();
        assert!(e.contains("turb.bts") && (e.contains("truncated") || e.contains("end of file")), "{cut}: {e}");
    }
    // Periodic TurbSim (ID 8) is not an AeroDyn 13 file.
    let mut b8 = bytes.clone();
    b8[0] = 8;
    std::fs::write(&p, &b8).unwrap();
    let e = wind_kind(&p).unwrap_err().to_string();
    assert!(e.contains("periodic TurbSim files (ID 8)"), "{e}");
    std::fs::remove_dir_all(&d).ok();
}

const SUM: &str = "TurbSim summary\n\n     F  Clockwise rotation when looking downwind?\n    60.000  Hub height [m]\n\n   UBar  =  10.0000 m/s\n   TI(u) =  20.0000 %\n   TI(v) =  10.0000 %\n   TI(w) =   5.0000 %\n\n   Height Offset =   2.0000 m\n";

#[test]
fn bladed_old_style_with_tower_file() {
    let d = tmp("bladed");
    let wnd = d.join("old.wnd");
    // Old-style header (-3: three components): lengths in mm, speed in 0.1 m/s, 1000 nz/ny.
    let mut b = Vec::new();
    for x in [-3i16, 2000, 1500, 500, 2, 100, 0, 0, 0, 0, 0, 3000, 2000, 0, 0, 0, 0, 0, 0] {
        push_i16(&mut b, x);
    }
    // 2 x 3 steps... header says 2*2 = 4; provide 5 steps (odd count).
    let nvals = 5 * 3 * 2 * 3;
    for k in 0..nvals {
        push_i16(&mut b, (k as i16) * 100 - 2000);
    }
    std::fs::write(&wnd, &b).unwrap();
    std::fs::write(d.join("old.sum"), SUM).unwrap();
    // Tower file: dz, dx, zmax, nsteps, nz, uhub, TI x3, then data.
    let gridbase = 60.0 - 2.0 - 0.5 * 2.0 * 2.0;
    let mut t = Vec::new();
    for x in [2.0f32, 0.5, gridbase as f32] {
        push_f32(&mut t, x);
    }
    push_i32(&mut t, 5);
    push_i32(&mut t, 2);
    for x in [10.0f32, 20.0, 10.0, 5.0] {
        push_f32(&mut t, x);
    }
    for k in 0..5 * 2 * 3 {
        push_i16(&mut t, k as i16 * 10);
    }
    std::fs::write(d.join("old.twr"), &t).unwrap();

    let kind = wind_kind(&wnd).unwrap();
    let WindFileKind::Bladed { twr, .. } = &kind else { panic!("{kind:?}") };
    assert!(twr.is_some());
    let ff = FullFieldWind::read_kind(&kind).unwrap();
    assert_eq!((ff.NZGrids, ff.NYGrids, ff.NFFSteps, ff.NTGrids), (3, 2, 5, 2));
    assert_eq!((ff.FFDZ, ff.FFDY, ff.MeanFFWS), (2.0, 1.5, 10.0));
    assert!((ff.FFDTime - 0.05).abs() < 1e-15);
    assert!((ff.GridBase - gridbase).abs() < 1e-12);
    // Counter-clockwise: file column = iy.
    let (it, iz, iy, c) = (4, 2, 1, 1);
    let k = ((it * 3 + iz) * 2 + iy) * 3 + c;
    let expect = 10.0 * (0.00001 * 10.0 * ((k as i16) * 100 - 2000) as f64);
    assert!((ff.velocity(it, iz, iy)[c] - expect).abs() < 1e-12);
    let k = (3 * 2 + 1) * 3;
    assert!((ff.tower_velocity(3, 1)[0] - 10.0 * (1.0 + 0.00001 * 20.0 * (k as f64 * 10.0))).abs() < 1e-12);

    // The summary's UBar must match the binary speed within 0.1 m/s.
    let sum = BladedSummary::parse(&curvefast::input::grammar::SourceFile::from_str(
        &d.join("x.sum"),
        &SUM.replace("10.0000 m/s", "11.0000 m/s"),
    ))
    .unwrap();
    let e = FullFieldWind::parse_bladed(&wnd, &b, &sum, &d.join("x.sum")).unwrap_err().to_string();
    assert!(e.contains("old.wnd: mean wind speed") && e.contains("UBar = 11"), "{e}");
    // Truncated grids: an error naming the file.
    let sum = BladedSummary::read(&d.join("old.sum")).unwrap();
    let e = FullFieldWind::parse_bladed(&wnd, &b[..38 + 3 * 3 * 2 * 2], &sum, &d.join("old.sum")).unwrap_err().to_string();
    assert!(e.contains("old.wnd: grid data") && e.contains("truncated"), "{e}");
    // A tower file that does not match the grid.
    let mut t2 = t.clone();
    t2[12..16].copy_from_slice(&7i32.to_le_bytes());
    let mut ff2 = FullFieldWind::parse_bladed(&wnd, &b, &sum, &d.join("old.sum")).unwrap();
    let e = ff2.parse_bladed_tower(&d.join("old.twr"), &t2).unwrap_err().to_string();
    assert!(e.contains("old.twr: NumOutSteps 7 does not match"), "{e}");
    std::fs::remove_dir_all(&d).ok();
}

#[test]
fn wind_kind_rules() {
    let d = tmp("kind");
    std::fs::write(d.join("steady.hh"), "!c\n0 10 0 0 0 0 0 0\n").unwrap();
    std::fs::write(d.join("gust.wnd"), "!c\n0 10 0 0 0 0 0 0\n").unwrap();
    std::fs::write(d.join("x.ctp"), "").unwrap();
    assert!(matches!(wind_kind(&d.join("steady.hh")).unwrap(), WindFileKind::HubHeight { .. }));
    assert!(matches!(wind_kind(&d.join("gust.wnd")).unwrap(), WindFileKind::HubHeight { .. }));
    // Case-insensitive on disk, as on Windows.
    assert!(matches!(wind_kind(&d.join("GUST.WND")).unwrap(), WindFileKind::HubHeight { .. }));
    let e = wind_kind(&d.join("x.ctp")).unwrap_err().to_string();
    assert!(e.contains("x.ctp: WindFile coherent-turbulence (.ctp) wind files are not supported"), "{e}");
    let e = wind_kind(&d.join("UserWind")).unwrap_err().to_string();
    assert!(e.contains("user-defined wind (USERWIND) is not supported"), "{e}");
    let e = wind_kind(&d.join("nothere.wnd")).unwrap_err().to_string();
    assert!(e.contains("nothere.wnd") && e.contains("does not exist"), "{e}");
    // A .wnd with a .sum beside it is full-field; a text file there is not a binary file.
    std::fs::write(d.join("gust.sum"), SUM).unwrap();
    let e = wind_kind(&d.join("gust.wnd")).unwrap_err().to_string();
    assert!(e.contains("unrecognized binary wind file type"), "{e}");
    // No extension: ".wnd" appended, full field.
    let e = wind_kind(&d.join("turb")).unwrap_err().to_string();
    assert!(e.contains("turb.wnd does not exist"), "{e}");
    std::fs::remove_dir_all(&d).ok();
}

/// New-style header of turbulence type 1 (one component, TI from the summary file) or
/// 7 (three components, two extra coherence reals).
fn new_style(tt: i16, ncomp: usize, ny: i32, nz: i32, half_steps: i32, steps: usize) -> Vec<u8> {
    let mut b = Vec::new();
    push_i16(&mut b, -99);
    push_i16(&mut b, tt);
    if tt == 7 {
        push_i32(&mut b, 0);
        push_i32(&mut b, ncomp as i32);
    }
    for x in [3.0f32, 2.0, 1.0] {
        push_f32(&mut b, x); // dz, dy, dx
    }
    push_i32(&mut b, half_steps);
    push_f32(&mut b, 10.0);
    for _ in 0..3 {
        push_f32(&mut b, 50.0);
    }
    push_i32(&mut b, 0);
    push_i32(&mut b, 1234);
    push_i32(&mut b, nz);
    push_i32(&mut b, ny);
    if ncomp == 3 {
        for _ in 0..6 {
            push_f32(&mut b, 20.0);
        }
    }
    if tt == 7 {
        push_f32(&mut b, 12.0);
        push_f32(&mut b, 0.0035);
    }
    for k in 0..steps * ny as usize * nz as usize * ncomp {
        push_i16(&mut b, (k % 3000) as i16 - 1500);
    }
    b
}

#[test]
fn bladed_new_style_types_1_and_7() {
    let d = tmp("types");
    let sum_path = d.join("t.sum");
    std::fs::write(&sum_path, SUM.replace("     F  Clockwise", "     T  Clockwise")).unwrap();
    let sum = BladedSummary::read(&sum_path).unwrap();
    assert!(sum.CWise);
    // Type 1: u only, header says 2 steps and the file holds 2 (even count).
    let b = new_style(1, 1, 3, 2, 1, 2);
    let ff = FullFieldWind::parse_bladed(&d.join("t.wnd"), &b, &sum, &sum_path).unwrap();
    assert_eq!((ff.NFFComp, ff.NYGrids, ff.NZGrids, ff.NFFSteps), (1, 3, 2, 2));
    let FullFieldFormat::Bladed { TI, TurbType, .. } = &ff.format else { panic!() };
    assert_eq!((*TI, *TurbType), ([20.0, 10.0, 5.0], Some(1)));
    // Header is 2+2+12+4+4+12+8+8 = 52 bytes; clockwise: file column 0 is iy = ny - 1.
    let raw = |k: usize| ((k % 3000) as i16 - 1500) as f64;
    let (it, iz, col) = (1, 1, 0);
    let k = (it * 2 + iz) * 3 + col;
    let v = ff.velocity(it, iz, 3 - 1 - col);
    assert!((v[0] - 10.0 * (1.0 + 0.00001 * 20.0 * raw(k))).abs() < 1e-12);
    assert_eq!((v[1], v[2]), (0.0, 0.0));
    // Type 7: three components; odd step count (header 2, file 3).
    let b = new_style(7, 3, 2, 2, 1, 3);
    let ff = FullFieldWind::parse_bladed(&d.join("t.wnd"), &b, &sum, &sum_path).unwrap();
    assert_eq!((ff.NFFComp, ff.NFFSteps), (3, 3));
    let (it, iz, col, c) = (2, 0, 1, 2);
    let k = ((it * 2 + iz) * 2 + col) * 3 + c;
    assert!((ff.velocity(it, iz, 2 - 1 - col)[c] - 10.0 * 0.00001 * 5.0 * raw(k)).abs() < 1e-12);
    // Unknown turbulence type, absurd grid, fewer steps than the header says.
    let mut bad = new_style(1, 1, 3, 2, 1, 2);
    bad[2] = 9;
    let e = FullFieldWind::parse_bladed(&d.join("t.wnd"), &bad, &sum, &sum_path).unwrap_err().to_string();
    assert!(e.contains("t.wnd: turbulence type 9 is not a full-field turbulence type"), "{e}");
    let big = new_style(1, 1, 30000, 30000, 1, 0);
    let e = FullFieldWind::parse_bladed(&d.join("t.wnd"), &big, &sum, &sum_path).unwrap_err().to_string();
    assert!(e.contains("t.wnd: grid data") && e.contains("truncated"), "{e}");
    let short = new_style(1, 1, 3, 2, 2, 3);
    let e = FullFieldWind::parse_bladed(&d.join("t.wnd"), &short, &sum, &sum_path).unwrap_err().to_string();
    assert!(e.contains("t.wnd: grid data 4 time steps") && e.contains("truncated"), "{e}");
    std::fs::remove_dir_all(&d).ok();
}

/// FAST's own Test13 output holds the hub-height wind (WindVxi, WindVyi, WindVzi at y = 0,
/// z = HH) taken from the 7 x 7 Bladed grid. Interpolating the reader's grid as InflowWind
/// does (time shifted by FFYHWid / MeanFFWS, bilinear in z, linear in time; y = 0 is the centre
/// column) reproduces every printed row to its 4 significant digits (AeroDyn's single
/// precision aside).
#[test]
fn test13_hub_wind_matches_fast_output() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let a = curvefast::input::aerodyn::AeroDynInput::read(&root.join("legacy_inputs/fast-v7.00.01a-certtest/Test13_AD.ipt")).unwrap();
    let curvefast::input::ff_wind::WindData::FullField(ff) = curvefast::input::ff_wind::read_wind(&a.Wind).unwrap() else {
        panic!("Test13 wind is full-field")
    };
    assert_eq!(ff.NYGrids % 2, 1);
    let iy = ff.NYGrids / 2;
    assert!((-ff.FFYHWid + iy as f64 * ff.FFDY).abs() < 1e-9);
    let out = std::fs::read(root.join("regression/fast-v7.00.01a/Test13.out")).unwrap();
    let out: String = out.iter().map(|&c| c as char).collect();
    let mut rows = 0;
    for line in out.lines().skip(8) {
        let f: Vec<f64> = line.split('\t').filter_map(|s| s.trim().parse().ok()).collect();
        if f.len() < 4 {
            continue;
        }
        let t = f[0];
        let tg = (t + ff.FFYHWid / ff.MeanFFWS) * ff.FFRate;
        let (it, ft) = (tg.floor() as usize, tg - tg.floor());
        let zg = (a.HH - ff.GridBase) / ff.FFDZ;
        let (iz, fz) = (zg.floor() as usize, zg - zg.floor());
        for c in 0..3 {
            let at = |it: usize| {
                let lo = ff.velocity(it, iz, iy)[c];
                lo + (ff.velocity(it, iz + 1, iy)[c] - lo) * fz
            };
            let v = at(it) + (at(it + 1) - at(it)) * ft;
            let printed = f[1 + c];
            // Half a unit of the printed 4th digit, plus AeroDyn's single precision (about 1e-6
            // of the 12 m/s speed) for components near zero.
            assert!((v - printed).abs() <= 5.01e-4 * printed.abs() + 2e-5, "t = {t}, component {c}: {v} vs {printed}");
        }
        rows += 1;
    }
    assert!(rows > 500, "{rows}");
}

/// Hub-height wind at the hub, as HH_GetWindSpeed gives it at y = 0, z = RefHt: speed V + VGust
/// along the direction Delta, VZ up, every column interpolated linearly in time.
fn hh_at_hub(w: &HubHeightWind, t: f64) -> [f64; 3] {
    let n = w.NumDataLines();
    let col = |c: &Vec<f64>| -> f64 {
        if t <= w.Tdata[0] {
            return c[0];
        }
        if t >= w.Tdata[n - 1] {
            return c[n - 1];
        }
        let i = w.Tdata.iter().rposition(|&x| x <= t).unwrap();
        let p = (t - w.Tdata[i]) / (w.Tdata[i + 1] - w.Tdata[i]);
        c[i] + (c[i + 1] - c[i]) * p
    };
    let (v, d, vz, g) = (col(&w.V), col(&w.Delta), col(&w.VZ), col(&w.VGust));
    let v1 = v + g;
    [v1 * d.cos(), -v1 * d.sin(), vz]
}

/// FAST's Test15 (EOG, uWind/vWind/wWind) and Test16 (EDC with a direction change, TotWindV)
/// outputs against the hub-height files as read.
#[test]
fn test15_16_hub_wind_matches_fast_output() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for (n, file) in [(15, "SWRT/EOG_01_R.WND"), (16, "SWRT/EDC_01NR.WND")] {
        let w = HubHeightWind::read(&wind(file)).unwrap();
        let out = std::fs::read(root.join(format!("regression/fast-v7.00.01a/Test{n}.out"))).unwrap();
        let out: String = out.iter().map(|&c| c as char).collect();
        let mut rows = 0;
        for line in out.lines().skip(8) {
            let f: Vec<f64> = line.split('\t').filter_map(|s| s.trim().parse().ok()).collect();
            if f.len() < 4 {
                continue;
            }
            let u = hh_at_hub(&w, f[0]);
            let got: Vec<f64> = if n == 15 { u.to_vec() } else { vec![(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]).sqrt()] };
            for (c, g) in got.iter().enumerate() {
                let printed = f[1 + c];
                assert!((g - printed).abs() <= 5.01e-4 * printed.abs() + 2e-5, "Test{n} t = {}, column {c}: {g} vs {printed}", f[0]);
            }
            rows += 1;
        }
        assert!(rows > 500, "{rows}");
    }
}

/// A `.wnd` is read as far as its header's grid declares: a copy of a CertTest file followed by
/// 5 GiB of (sparse) trailing bytes reads as the original (the flat 4 GiB bound refused it),
/// and the declared length is the header plus one more step than declared.
#[test]
fn bladed_file_read_as_far_as_its_header_declares() {
    use curvefast::input::ff_wind::bladed_declared_len;
    let d = tmp("wnd_declared");
    for ext in ["wnd", "sum"] {
        std::fs::copy(wind(&format!("AWT27/42m_12mps.{ext}")), d.join(format!("big.{ext}"))).unwrap();
    }
    let raw = std::fs::read(wind("AWT27/42m_12mps.wnd")).unwrap();
    // 104 header bytes, 6 x 6 points of 3 components, 1454 steps declared (+1 read).
    assert_eq!(bladed_declared_len(&raw[..512]), Some(104 + 1455 * 6 * 6 * 3 * 2));
    assert_eq!(bladed_declared_len(&raw[..40]), None);
    let f = std::fs::OpenOptions::new().write(true).open(d.join("big.wnd")).unwrap();
    f.set_len(raw.len() as u64 + (5u64 << 30)).unwrap();
    drop(f);
    let big = FullFieldWind::read(&d.join("big.wnd"));
    std::fs::remove_dir_all(&d).ok();
    let big = big.unwrap_or_else(|e| panic!("{e}"));
    let orig = FullFieldWind::read(&wind("AWT27/42m_12mps.wnd")).unwrap();
    assert_eq!((big.NFFSteps, big.NYGrids, big.NZGrids), (orig.NFFSteps, orig.NYGrids, orig.NZGrids));
    assert_eq!(big.data, orig.data);
}
