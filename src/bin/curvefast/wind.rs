//! `curvefast plot` and `crunch` on wind files (`.bts`, `.wnd` with its `.sum`, `.hh`): hub-point
//! statistics, PSDs of u, v, w against the target spectrum and u coherence against the IEC curve.
//!
//! The target comes from the TurbSim input file that made the field (`--inp FILE`, or the
//! wind file's name with `.inp` when it exists): its Kaimal or von Karman spectra and IEC
//! coherence parameters as the generator derives them (`curvefast::turbsim::params`).

use std::path::{Path, PathBuf};

use curvefast::input::ff_wind::FullFieldWind;
use curvefast::input::hh_wind::HubHeightWind;
use curvefast::input::turbsim::TurbSimInput;
use curvefast::post::plot::{Chart, Series};
use curvefast::post::spectra::{self, Window};
use curvefast::turbsim::generate::target_spectra;
use curvefast::turbsim::params::{CohMod, Params};

/// Whether `path` names a wind file by its extension.
pub fn is_wind_file(path: &Path) -> bool {
    let e = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    matches!(e.as_str(), "bts" | "wnd" | "hh")
}

/// The hub-point series of a wind file (and the full field when it is one).
pub struct HubSeries {
    pub dt: f64,
    /// (name, values) per component: u, v, w (full field) or HorSpd, VZ (hub-height file).
    pub comps: Vec<(String, Vec<f64>)>,
    /// Lateral and vertical position of the hub point (m), full fields only.
    pub point: Option<(f64, f64)>,
    pub ff: Option<FullFieldWind>,
    pub hub: (usize, usize),
}

pub fn read(path: &Path) -> curvefast::Result<HubSeries> {
    let e = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
    if e == "hh" {
        let h = HubHeightWind::read(path)?;
        let dt = if h.Tdata.len() > 1 { (h.Tdata[h.Tdata.len() - 1] - h.Tdata[0]) / (h.Tdata.len() - 1) as f64 } else { 0.0 };
        let comps = vec![("HorSpd".to_string(), h.V.clone()), ("VZ".to_string(), h.VZ.clone())];
        return Ok(HubSeries { dt, comps, point: None, ff: None, hub: (0, 0) });
    }
    let ff = FullFieldWind::read(path)?;
    let iy = ff.NYGrids / 2;
    let iz = (((ff.RefHt - ff.GridBase) / ff.FFDZ).round().max(0.0) as usize).min(ff.NZGrids - 1);
    let comps = ["u", "v", "w"].iter().enumerate().map(|(c, n)| (n.to_string(), series(&ff, iz, iy, c))).collect();
    let point = Some((-ff.FFYHWid + iy as f64 * ff.FFDY, ff.GridBase + iz as f64 * ff.FFDZ));
    Ok(HubSeries { dt: ff.FFDTime, comps, point, hub: (iz, iy), ff: Some(ff) })
}

fn series(ff: &FullFieldWind, iz: usize, iy: usize, c: usize) -> Vec<f64> {
    (0..ff.NFFSteps).map(|it| ff.velocity(it, iz, iy)[c]).collect()
}

/// The generator's parameters from `--inp` or the wind file's own `.inp`, if any.
pub fn target_params(wind: &Path, inp: Option<&Path>) -> curvefast::Result<Option<Params>> {
    let inp = match inp {
        Some(p) => p.to_path_buf(),
        None => {
            let p = wind.with_extension("inp");
            if !p.is_file() {
                return Ok(None);
            }
            p
        }
    };
    let i = TurbSimInput::read(&inp)?;
    Ok(Some(Params::from_input(&i)?))
}

/// One row of hub statistics.
pub struct CompStats {
    pub name: String,
    pub mean: f64,
    pub std: f64,
    pub ti: f64,
    pub skewness: f64,
    pub kurtosis: f64,
}

pub fn hub_stats(h: &HubSeries) -> Vec<CompStats> {
    let umean = spectra::moments(&h.comps[0].1)[0];
    h.comps
        .iter()
        .map(|(n, x)| {
            let [mean, std, skewness, kurtosis] = spectra::moments(x);
            CompStats { name: n.clone(), mean, std, ti: std / umean, skewness, kurtosis }
        })
        .collect()
}

pub fn crunch(files: &[PathBuf], json: bool) -> curvefast::Result<()> {
    let mut all = Vec::new();
    for f in files {
        let h = read(f)?;
        let st = hub_stats(&h);
        if json {
            let comps: serde_json::Map<String, serde_json::Value> = st
                .iter()
                .map(|s| {
                    (s.name.clone(), serde_json::json!({"mean": s.mean, "std": s.std, "ti": s.ti, "skewness": s.skewness, "kurtosis": s.kurtosis}))
                })
                .collect();
            all.push(serde_json::json!({
                "file": f.display().to_string(),
                "samples": h.comps[0].1.len(),
                "dt": h.dt,
                "hub_point": h.point.map(|(y, z)| serde_json::json!({"y": y, "z": z})),
                "components": comps,
            }));
            continue;
        }
        let at = h.point.map(|(y, z)| format!(", hub point y = {y:.2} m, z = {z:.2} m")).unwrap_or_default();
        outln!("{}: {} samples at {} s{at}", f.display(), h.comps[0].1.len(), h.dt);
        outln!("{:<10} {:>11} {:>11} {:>9} {:>9} {:>9}", "Component", "Mean", "StdDev", "TI (%)", "Skewness", "Kurtosis");
        for s in &st {
            outln!("{:<10} {:>11.4} {:>11.4} {:>9.3} {:>9.4} {:>9.4}", s.name, s.mean, s.std, 100.0 * s.ti, s.skewness, s.kurtosis);
        }
    }
    if json {
        outln!("{}", serde_json::to_string_pretty(&serde_json::Value::Array(all)).expect("JSON of numbers"));
    }
    Ok(())
}

/// Panels for one wind file: log10 PSD of each component against log10 f with the target,
/// and (full fields) u coherence of the hub point with points across the hub row.
pub fn panels(path: &Path, inp: Option<&Path>, segments: usize) -> curvefast::Result<Vec<Chart>> {
    let h = read(path)?;
    let p = target_params(path, inp)?;
    let n = h.comps[0].1.len();
    let l = spectra::segment_length(n, segments);
    let mut out = Vec::new();
    let log = |f: &[f64], s: &[f64]| -> (Vec<f64>, Vec<f64>) {
        f.iter().zip(s).skip(1).filter(|(_, &v)| v > 0.0).map(|(&a, &b)| (a.log10(), b.log10())).unzip()
    };
    let target = p.as_ref().map(|p| {
        let mut q = p.clone();
        q.grid.freq = (1..=l / 2).map(|k| k as f64 / (l as f64 * h.dt)).collect();
        (q.grid.freq.clone(), target_spectra(&q))
    });
    for (c, (name, x)) in h.comps.iter().enumerate() {
        let s = spectra::psd(x, h.dt, l, Window::Hann);
        let (lx, ly) = log(&s.f, &s.s);
        let mut series = vec![Series { name: format!("{name} ({} Hann segments)", s.segments), x: lx, y: ly }];
        if let (Some((f, t)), true) = (&target, h.ff.is_some()) {
            let (tx, ty) = log(&[&[0.0][..], f].concat(), &[&[0.0][..], &t[c]].concat());
            series.push(Series { name: format!("target {}", p.as_ref().map(|p| p.model_name).unwrap_or("")), x: tx, y: ty });
        }
        out.push(Chart {
            title: format!("{}: PSD of {name} at the hub", path.display()),
            x_label: "log10 f (Hz)".into(),
            y_label: format!("log10 S_{name} (m2/s2/Hz)"),
            series,
            markers: false,
        });
    }
    if let Some(ff) = &h.ff {
        let (iz, iy) = h.hub;
        let u0 = series(ff, iz, iy, 0);
        let mut series_v = Vec::new();
        let fmax = 0.5 / h.dt;
        let mut seps: Vec<usize> = vec![1, ff.NYGrids / 4, ff.NYGrids / 2];
        seps.retain(|&d| d > 0 && iy + d < ff.NYGrids || d > 0 && d <= iy);
        seps.dedup();
        for d in seps {
            let jy = if iy + d < ff.NYGrids { iy + d } else { iy - d };
            let r = (jy as f64 - iy as f64).abs() * ff.FFDY;
            let (f, re, _) = spectra::coherence(&u0, &series(ff, iz, jy, 0), h.dt, l, Window::Hann);
            let (x, y): (Vec<f64>, Vec<f64>) = f.iter().zip(&re).filter(|(&a, _)| a <= fmax.min(1.0)).map(|(&a, &b)| (a, b)).unzip();
            series_v.push(Series { name: format!("r = {r:.1} m"), x: x.clone(), y });
            if let Some(p) = &p {
                if p.scmod[0] == CohMod::Iec {
                    let y = x.iter().map(|&fi| spectra::iec_coherence(fi, r, p.uhub, p.incdec[0], p.incohb[0])).collect();
                    series_v.push(Series { name: format!("IEC r = {r:.1} m"), x, y });
                }
            }
        }
        out.push(Chart {
            title: format!("{}: u coherence, hub point with points across the hub row", path.display()),
            x_label: "f (Hz)".into(),
            y_label: "Re coherence (-)".into(),
            series: series_v,
            markers: false,
        });
    }
    Ok(out)
}
