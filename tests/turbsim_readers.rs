//! The generator's wind files read by other tools' readers (issue #17): a small field written by
//! `curvefast turbsim` is read by the TurbSim `.bts` readers of openfast_io and welib (PyPI,
//! through python3) and by the project's own reader, and the arrays are compared value for
//! value; the `.hh` hub-height file goes through welib's FAST wind-file reader likewise.
//! welib has no reader of Bladed-style `.wnd` full fields (its `FASTWndFile` is the hub-height
//! text format), so the `.wnd` is checked by the project's readers only (tests/turbsim.rs).
//!
//! In CI (CI=true) both packages must be there (.ci/run installs them); elsewhere a missing
//! package is reported as SKIPPED and only the project's side is checked.

use std::path::{Path, PathBuf};

use curvefast::input::ff_wind::FullFieldWind;
use curvefast::input::grammar::SourceFile;
use curvefast::input::hh_wind::HubHeightWind;
use curvefast::input::turbsim::TurbSimInput;

/// Reads a `.bts` (and for welib the `.hh`) with the package's readers, printing JSON: the
/// header values and `u` flattened as `[it][iz][iy][c]`, the project's `FullFieldWind::data`.
const READER: &str = r#"
import sys, json, importlib
mod, bts, hh = sys.argv[1], sys.argv[2], sys.argv[3]
TS = importlib.import_module(mod + ('.weio' if mod == 'welib' else '') + '.turbsim_file').TurbSimFile
ts = TS(bts)
u = ts['u']  # (3, nt, ny, nz)
out = {'ID': int(ts['ID']), 'shape': list(u.shape), 'y': ts['y'].tolist(), 'z': ts['z'].tolist(),
       'dt': float(ts['dt']), 'zRef': float(ts['zRef']), 'uRef': float(ts['uRef']),
       'u': u.transpose(1, 3, 2, 0).ravel().tolist()}
if mod == 'welib':
    from welib.weio.fast_wind_file import FASTWndFile
    df = FASTWndFile(hh).toDataFrame()
    out['hh'] = [df[c].tolist() for c in df.columns]
json.dump(out, sys.stdout)
"#;

/// Writes a 7 x 6-point, 30 s field (even NumGrid_Y: the hub is off the grid) with `.bts` and
/// `.hh`, from the generation benchmark's input with its outputs switched on.
fn write_field(dir: &Path) -> PathBuf {
    let bench = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("benches/turbsim/small.inp")).unwrap();
    let text = bench
        .replace("11          NumGrid_Z", "7          NumGrid_Z")
        .replace("11          NumGrid_Y", "6          NumGrid_Y")
        .replace("120       AnalysisTime", "30       AnalysisTime")
        .replace("120        UsableTime", "30        UsableTime")
        .replace("False          WrADHH", "True          WrADHH")
        .replace("False          WrADFF", "True          WrADFF");
    let inp = TurbSimInput::parse(&SourceFile::from_str(&dir.join("w.inp"), &text)).unwrap();
    let root = dir.join("w");
    curvefast::turbsim::run(&inp, &root).unwrap();
    root
}

/// The package's JSON, or None (with the reason printed loudly) when python3 or the package is
/// missing outside CI.
fn read_with(module: &str, bts: &Path, hh: &Path) -> Option<serde_json::Value> {
    let out = std::process::Command::new("python3").arg("-c").arg(READER).arg(module).arg(bts).arg(hh).output();
    let why = match out {
        Ok(o) if o.status.success() => return Some(serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{module}: bad JSON: {e}"))),
        Ok(o) => String::from_utf8_lossy(&o.stderr).into_owned(),
        Err(e) => format!("python3: {e}"),
    };
    assert!(std::env::var("CI").is_err(), "{module} could not read the generated .bts in CI: {why}");
    eprintln!("\n*** {module} is not installed here (pip install {module}): its check of the .bts was SKIPPED ***\n{why}");
    None
}

fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// Compares the package's view of the `.bts` with the project's reader.
fn compare_bts(module: &str, j: &serde_json::Value, ff: &FullFieldWind) {
    assert_eq!(j["ID"].as_i64(), Some(7), "{module}: file ID");
    let shape: Vec<usize> = j["shape"].as_array().unwrap().iter().map(|x| x.as_u64().unwrap() as usize).collect();
    assert_eq!(shape, vec![3, ff.NFFSteps, ff.NYGrids, ff.NZGrids], "{module}: u's shape (3, nt, ny, nz)");
    let (y, z) = (floats(&j["y"]), floats(&j["z"]));
    for (k, y) in y.iter().enumerate() {
        let want = -ff.FFYHWid + k as f64 * ff.FFDY;
        assert!((y - want).abs() < 1e-4, "{module}: y[{k}] {y} vs {want}");
    }
    for (k, z) in z.iter().enumerate() {
        let want = ff.GridBase + k as f64 * ff.FFDZ;
        assert!((z - want).abs() < 1e-4, "{module}: z[{k}] {z} vs {want}");
    }
    assert!((j["dt"].as_f64().unwrap() - ff.FFDTime).abs() < 1e-7, "{module}: dt");
    assert!((j["zRef"].as_f64().unwrap() - ff.RefHt).abs() < 1e-4, "{module}: zRef");
    assert!((j["uRef"].as_f64().unwrap() - ff.MeanFFWS).abs() < 1e-5, "{module}: uRef");
    let u = floats(&j["u"]);
    assert_eq!(u.len(), ff.data.len(), "{module}: number of values");
    // Both decode the same int16 with the same single-precision slope and offset: they agree
    // far inside one quantization step (about 1e-4 of the component's range).
    let mut worst: f64 = 0.0;
    for (k, (a, b)) in u.iter().zip(&ff.data).enumerate() {
        let d = (a - b).abs();
        assert!(d <= 1e-5 * (1.0 + b.abs()), "{module}: value {k} ([it][iz][iy][c]) {a} vs curvefast's {b}");
        worst = worst.max(d);
    }
    eprintln!("{module}: {} values of the .bts agree with curvefast's reader (largest difference {worst:.2e} m/s)", u.len());
}

#[test]
fn generated_bts_and_hh_read_by_openfast_io_and_welib() {
    let dir = std::env::temp_dir().join(format!("cf_turbsim_readers_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let root = write_field(&dir);
    let (bts, hh) = (root.with_extension("bts"), root.with_extension("hh"));
    let ff = FullFieldWind::read(&bts).unwrap();
    assert_eq!((ff.NYGrids, ff.NZGrids), (6, 7));
    let hw = HubHeightWind::read(&hh).unwrap();
    for module in ["openfast_io", "welib"] {
        let Some(j) = read_with(module, &bts, &hh) else { continue };
        compare_bts(module, &j, &ff);
        if module == "welib" {
            // FASTWndFile's columns: time, speed, direction (deg), vertical speed, shears, gust.
            let cols: Vec<Vec<f64>> = j["hh"].as_array().unwrap().iter().map(floats).collect();
            assert_eq!(cols.len(), 8, "welib: .hh columns");
            let ours = [&hw.Tdata, &hw.V, &hw.Delta, &hw.VZ, &hw.HShr, &hw.VShr, &hw.VLinShr, &hw.VGust];
            for (c, (theirs, ours)) in cols.iter().zip(ours).enumerate() {
                assert_eq!(theirs.len(), ours.len(), "welib: .hh rows");
                for (r, (a, b)) in theirs.iter().zip(ours.iter()).enumerate() {
                    let b = if c == 2 { b.to_degrees() } else { *b };
                    assert!((a - b).abs() <= 1e-9 * (1.0 + b.abs()), "welib: .hh row {r} column {c}: {a} vs curvefast's {b}");
                }
            }
            eprintln!("welib: the {} rows of the .hh agree with curvefast's hub-height reader", hw.V.len());
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
