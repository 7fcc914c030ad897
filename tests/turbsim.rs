//! The built-in TurbSim-compatible generator (issue #17): input layouts, the RANLUX CertTest
//! case, statistics over many seeds, and the wind files read back by the project's readers.

use std::path::{Path, PathBuf};

use curvefast::input::ff_wind::FullFieldWind;
use curvefast::input::grammar::SourceFile;
use curvefast::input::turbsim::{Layout, TurbSimInput};
use curvefast::turbsim::generate::{generate, target_spectra, Field};
use curvefast::turbsim::params::{Params, SpecModel};
use realfft::RealFftPlanner;

/// A v2.00-layout input written for these tests (not a TurbSim CertTest file).
#[allow(clippy::too_many_arguments)]
fn v200(seed: &str, seed2: &str, nz: usize, ny: usize, dt: f64, tanal: f64, tuse: &str, hub: f64, grid: f64, model: &str, std: &str, turbc: &str, wtype: &str, uref: f64, writes: [bool; 4], scale: i64) -> String {
    let b = |x: bool| if x { "True" } else { "False" };
    format!(
        "---------TurbSim v2.00.* Input File------------------------\n\
test deck written for curvefast's tests\n\
---------Runtime Options-----------------------------------\n\
False         Echo            - Echo input data\n\
{seed}       RandSeed1       - First random seed\n\
{seed2}      RandSeed2       - Second random seed or pRNG\n\
False         WrBHHTP         - bin\n\
False         WrFHHTP         - dat\n\
{}          WrADHH          - hh\n\
{}          WrADFF          - bts\n\
{}          WrBLFF          - wnd\n\
False         WrADTWR         - twr\n\
{}          WrFMTFF         - u v w\n\
False         WrACT           - cts\n\
True          Clockwise       - Clockwise\n\
{scale}       ScaleIEC        - scaling\n\
\n\
--------Turbine/Model Specifications-----------------------\n\
{nz}          NumGrid_Z       - Vertical grid-point matrix dimension\n\
{ny}          NumGrid_Y       - Horizontal grid-point matrix dimension\n\
{dt}          TimeStep        - Time step [seconds]\n\
{tanal}       AnalysisTime    - Length of analysis time series [seconds]\n\
{tuse}        UsableTime      - Usable length of output time series [seconds]\n\
{hub}         HubHt           - Hub height [m]\n\
{grid}        GridHeight      - Grid height [m]\n\
{grid}        GridWidth       - Grid width [m]\n\
0             VFlowAng        - Vertical mean flow (uptilt) angle [degrees]\n\
0             HFlowAng        - Horizontal mean flow (skew) angle [degrees]\n\
\n\
--------Meteorological Boundary Conditions-------------------\n\
\"{model}\"   TurbModel       - Turbulence model\n\
\"unused\"    UserFile        - user file\n\
\"{std}\"     IECstandard     - IEC standard\n\
\"{turbc}\"   IECturbc        - IEC turbulence characteristic\n\
\"{wtype}\"   IEC_WindType    - IEC turbulence type\n\
\"default\"   ETMc            - ETM c\n\
\"default\"   WindProfileType - profile\n\
\"unused\"    ProfileFile     - profile file\n\
{hub}         RefHt           - Height of the reference velocity (URef) [m]\n\
{uref}        URef            - Mean (total) velocity at the reference height [m/s]\n\
350           ZJetMax         - Jet height [m]\n\
\"default\"   PLExp           - Power law exponent [-]\n\
\"default\"   Z0              - Surface roughness length [m]\n\
\n\
--------Non-IEC Meteorological Boundary Conditions------------\n\
\"default\"   Latitude        - Site latitude [degrees]\n\
0.05          RICH_NO         - Gradient Richardson number [-]\n\
\"default\"   UStar           - Friction or shear velocity [m/s]\n\
\"default\"   ZI              - Mixing layer depth [m]\n\
\"default\"   PC_UW           - u'w'\n\
\"default\"   PC_UV           - u'v'\n\
\"default\"   PC_VW           - v'w'\n\
\n\
--------Spatial Coherence Parameters----------------------------\n\
\"default\"   SCMod1          - u coherence model\n\
\"default\"   SCMod2          - v coherence model\n\
\"default\"   SCMod3          - w coherence model\n\
\"default\"   InCDec1         - u coherence parameters\n\
\"default\"   InCDec2         - v coherence parameters\n\
\"default\"   InCDec3         - w coherence parameters\n\
\"default\"   CohExp          - Coherence exponent\n",
        b(writes[0]),
        b(writes[1]),
        b(writes[2]),
        b(writes[3])
    )
}

fn parse(text: &str) -> TurbSimInput {
    TurbSimInput::parse(&SourceFile::from_str(Path::new("test.inp"), text)).unwrap()
}

/// A small-grid deck for the statistics tests (fast RNG, 5x5, 409.6 s at 0.2 s).
fn small(model: &str, std: &str, turbc: &str, wtype: &str, uref: f64, seed: i64) -> Params {
    let t = v200(&seed.to_string(), "7", 5, 5, 0.2, 409.6, "ALL", 80.0, 60.0, model, std, turbc, wtype, uref, [false; 4], 0);
    Params::from_input(&parse(&t)).unwrap()
}

/// The shared data folder holding `rel` (curvefast::shared_data), or the first place looked.
fn shared(rel: &str) -> PathBuf {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    curvefast::shared_data::find(root, rel).unwrap_or_else(|| curvefast::shared_data::looked_for(root, rel).remove(0))
}

// ------------------------------------------------------------------------------------------
// Input files

#[test]
fn reads_the_windpact_v150_deck() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("legacy_inputs/fast-v7.00.01a-certtest/Wind/WP_Baseline/84m_12mps.inp");
    let inp = TurbSimInput::read(&path).unwrap();
    assert_eq!(inp.layout, Layout::V150);
    assert_eq!((inp.NumGrid_Z, inp.NumGrid_Y, inp.RandSeed1), (7, 7, 238573));
    assert_eq!((inp.HubHt, inp.GridHeight, inp.URef), (84.2876, 84.0, Some(12.0)));
    assert_eq!(inp.IECstandard, "1-ED3");
    let p = Params::from_input(&inp).unwrap();
    assert_eq!((p.iec_standard, p.iec_edition, p.turbc), (1, 3, Some('A')));
    // IEC 61400-1 ed. 3 NTM, class A: sigma1 = 0.16 (0.75 V + 5.6).
    assert!((p.sigma_iec[0] - 0.16 * (0.75 * 12.0 + 5.6)).abs() < 1e-12);
    assert!(p.grid.hub_on_grid);
    assert_eq!(p.grid.num_out_steps, (40.0f32 / 0.05 + 84.0 / 12.0 / 0.05).ceil() as usize);
}

#[test]
fn v200_layout_and_errors() {
    let t = v200("2318573", "\"RANLUX\"", 13, 13, 0.05, 600.0, "5", 84.2876, 80.0, "IECKAI", "2", "a", "NTM", 15.0, [false, false, true, true], 0);
    let inp = parse(&t);
    assert_eq!(inp.layout, Layout::V200);
    let p = Params::from_input(&inp).unwrap();
    assert_eq!((p.grid.num_steps, p.grid.num_out_steps, p.grid.npoints()), (12000, 207, 169));
    assert!((p.sigma_iec[0] - 2.7).abs() < 1e-12 && (p.lc - 73.5).abs() < 1e-12);
    // Refusals name the file, the line and the variable.
    let bad = t.replace("\"IECKAI\"   TurbModel", "\"SMOOTH\"   TurbModel");
    let e = Params::from_input(&parse(&bad)).unwrap_err().to_string();
    assert!(e.starts_with("test.inp:31: TurbModel spectral model \"SMOOTH\" is not supported"), "{e}");
    let bad = t.replace("\"a\"   IECturbc", "\"C\"   IECturbc");
    let e = Params::from_input(&parse(&bad)).unwrap_err().to_string();
    assert!(e.starts_with("test.inp:34: IECturbc"), "{e}");
    let bad = t.replace("\"NTM\"   IEC_WindType", "\"1ETM\"   IEC_WindType");
    let e = Params::from_input(&parse(&bad)).unwrap_err().to_string();
    assert!(e.starts_with("test.inp:35: IEC_WindType") && e.contains("Ed. 3"), "{e}");
    let bad = t.replace("False         WrACT", "True          WrACT");
    let e = Params::from_input(&parse(&bad)).unwrap_err().to_string();
    assert!(e.starts_with("test.inp:14: WrACT"), "{e}");
}

// ------------------------------------------------------------------------------------------
// The RANLUX CertTest case (TurbSim v2.00 CertTest IECKAI_Large) against TurbSim's outputs

/// The block of a summary file from `from` up to the line starting with `to` (CR removed).
fn block(text: &str, from: &str, to: &str) -> Vec<String> {
    let t = text.replace('\r', "");
    let start = t.find(from).unwrap_or_else(|| panic!("no {from:?}"));
    let rest = &t[start..];
    let end = rest.find(to).unwrap_or(rest.len());
    rest[..end].lines().map(|l| l.trim_end().to_string()).collect()
}

/// The TurbSim commit whose CertTest IECKAI_Large files the test compares with: old-NWTC/TurbSim's
/// master HEAD (the v2.00.08a-bjj source the README benchmarks). Its IECKAI_Large.inp and
/// TstFiles/IECKAI_Large.{sum,u,v,w} last changed in cea5855 and were written by v2.00.06a-bjj.
const CERTTEST_COMMIT: &str = "873c7a70c07280374e6e76c243ed928455240c6c (master HEAD; the IECKAI_Large files are unchanged since cea5855)";
/// The TurbSim version the reference `.sum` names in its first line.
const CERTTEST_VERSION: &str = "v2.00.06a-bjj, 6-Jun-2016";

#[test]
fn ranlux_certtest_ieckai_large_reproduced() {
    let dir = shared("turbsim-certtest");
    let inp_path = dir.join("IECKAI_Large.inp");
    if !inp_path.exists() {
        eprintln!(
            "\n*** SKIPPED: {} not found. Add TurbSim's CertTest from old-NWTC/TurbSim at {CERTTEST_COMMIT} \
             (CertTest/IECKAI_Large.inp and CertTest/TstFiles/IECKAI_Large.{{sum,u,v,w}}) to shared/turbsim-certtest/ \
             (TstFiles/ below it) to check the RANLUX reproduction. ***\n",
            inp_path.display()
        );
        return;
    }
    let theirs = String::from_utf8_lossy(&std::fs::read(dir.join("TstFiles/IECKAI_Large.sum")).unwrap()).into_owned();
    assert!(
        theirs.contains(CERTTEST_VERSION),
        "{}: not written by TurbSim {CERTTEST_VERSION}; the expected files are old-NWTC/TurbSim's at {CERTTEST_COMMIT}",
        dir.join("TstFiles/IECKAI_Large.sum").display()
    );
    let tmp = std::env::temp_dir().join(format!("cf_turbsim_{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let inp = TurbSimInput::read(&inp_path).unwrap();
    let root = tmp.join("IECKAI_Large");
    let out = curvefast::turbsim::run(&inp, &root).unwrap();
    assert!(out.files.iter().any(|f| f.extension().unwrap() == "wnd"));
    let ours = std::fs::read_to_string(root.with_extension("sum")).unwrap();
    // The statistics tables, the harvested seeds, the interpolated hub point and the
    // normalizing parameters: identical to the printed digits.
    let a = block(&ours, "Harvested Random Seeds", "Creating a PERIODIC");
    let b = block(&theirs, "Harvested Random Seeds", "Creating a PERIODIC");
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(&b) {
        assert_eq!(x, y);
    }
    let a = block(&ours, "Turbulence Simulation Scaling", "Mean Flow Angles");
    let b = block(&theirs, "Turbulence Simulation Scaling", "Mean Flow Angles");
    assert_eq!(a, b);
    // .u/.v/.w: every value within one unit of the last printed digit (TurbSim works in single
    // precision; f64 here), and at least 99.5 % of them identical.
    for c in ["u", "v", "w"] {
        let x = std::fs::read_to_string(root.with_extension(c)).unwrap();
        let y = String::from_utf8_lossy(&std::fs::read(dir.join(format!("TstFiles/IECKAI_Large.{c}"))).unwrap()).replace('\r', "");
        let (xl, yl): (Vec<&str>, Vec<&str>) = (x.lines().skip(3).collect(), y.lines().skip(3).collect());
        assert_eq!(xl.len(), yl.len(), "{c}: line count");
        let (mut n, mut same) = (0usize, 0usize);
        for (lx, ly) in xl.iter().zip(&yl) {
            let (tx, ty): (Vec<&str>, Vec<&str>) = (lx.split_whitespace().collect(), ly.split_whitespace().collect());
            assert_eq!(tx.len(), ty.len(), "{c}: {lx} / {ly}");
            for (p, q) in tx.iter().zip(&ty) {
                if let (Ok(fp), Ok(fq)) = (p.parse::<f64>(), q.parse::<f64>()) {
                    n += 1;
                    same += (p == q) as usize;
                    assert!((fp - fq).abs() < 1.5e-3, "{c}: {p} vs {q}");
                }
            }
        }
        eprintln!("IECKAI_Large.{c}: {same} of {n} values identical, the rest differ by 0.001");
        assert!(same as f64 >= 0.995 * n as f64, "{c}: {same} of {n}");
        assert!(n > 35_000);
    }
    let _ = std::fs::remove_dir_all(&tmp);
}

// ------------------------------------------------------------------------------------------
// Statistics over many seeds (fast RNG)

fn psd_hub(field: &Field, p: &Params, c: usize) -> Vec<f64> {
    // One-sided periodogram of the hub series: 2 |X_k|^2 dt / N with X the forward DFT.
    let x = field.series(c, p.grid.hub_index);
    let n = x.len();
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(n);
    let mut inp = x.to_vec();
    let mut out = fft.make_output_vec();
    fft.process(&mut inp, &mut out).unwrap();
    out[1..n / 2].iter().map(|z| 2.0 * z.norm_sqr() * p.grid.dt / n as f64).collect()
}

fn var(x: &[f64]) -> f64 {
    let m = x.iter().sum::<f64>() / x.len() as f64;
    x.iter().map(|v| (v - m).powi(2)).sum::<f64>() / x.len() as f64
}

#[test]
fn v_w_sigmas_are_the_parseval_value_and_psds_the_target() {
    for model in ["IECKAI", "IECVKM"] {
        for seed in [1, 99, -12345] {
            let p = small(model, "1-ED2", "B", "NTM", 11.0, seed);
            let (f, _) = generate(&p).unwrap();
            let s = target_spectra(&p);
            let df = p.grid.freq[0];
            for c in 1..3 {
                // Nyquist term dropped as TurbSim does.
                let parseval: f64 = s[c][..p.grid.num_freq - 1].iter().sum::<f64>() * df;
                for j in 0..p.grid.npoints() {
                    let ms = f.series(c, j).iter().map(|v| v * v).sum::<f64>() / p.grid.num_steps as f64;
                    assert!((ms / parseval - 1.0).abs() < 1e-9, "{model} c{c} point {j}: {ms} vs {parseval}");
                }
                // Identity coherence: the periodogram equals the target at every frequency.
                let per = psd_hub(&f, &p, c);
                for k in 0..per.len() {
                    assert!((per[k] / s[c][k] - 1.0).abs() < 1e-6, "{model} c{c} f{k}");
                }
            }
        }
    }
}

#[test]
fn u_statistics_over_seeds() {
    let nseeds = 24;
    for model in ["IECKAI", "IECVKM"] {
        let mut sig2 = Vec::new();
        let mut pooled: Vec<f64> = Vec::new();
        let mut per_sum: Vec<f64> = Vec::new();
        let mut cross = vec![0.0; 0];
        let mut auto = (vec![0.0; 0], vec![0.0; 0]);
        let mut p0 = None;
        for seed in 0..nseeds {
            let p = small(model, "1-ED3", "A", "NTM", 10.0, 1000 + seed);
            let (f, _) = generate(&p).unwrap();
            let h = p.grid.hub_index;
            sig2.push(var(f.series(0, h)));
            pooled.extend_from_slice(f.series(0, h));
            let per = psd_hub(&f, &p, 0);
            if per_sum.is_empty() {
                per_sum = vec![0.0; per.len()];
                cross = vec![0.0; per.len()];
                auto = (vec![0.0; per.len()], vec![0.0; per.len()]);
            }
            for (a, b) in per_sum.iter_mut().zip(&per) {
                *a += b;
            }
            // Cross-spectrum of two points one grid step apart on the hub row.
            let (i, j) = (h, h + 1);
            let n = p.grid.num_steps;
            let mut planner = RealFftPlanner::<f64>::new();
            let fft = planner.plan_fft_forward(n);
            let spec = |x: &[f64]| {
                let mut a = x.to_vec();
                let mut o = fft.make_output_vec();
                fft.process(&mut a, &mut o).unwrap();
                o
            };
            let (xi, xj) = (spec(f.series(0, i)), spec(f.series(0, j)));
            for k in 1..n / 2 {
                cross[k - 1] += (xi[k] * xj[k].conj()).re;
                auto.0[k - 1] += xi[k].norm_sqr();
                auto.1[k - 1] += xj[k].norm_sqr();
            }
            p0 = Some(p);
        }
        let p = p0.unwrap();
        let s = target_spectra(&p);
        let df = p.grid.freq[0];
        let target_var: f64 = s[0][..p.grid.num_freq - 1].iter().sum::<f64>() * df;
        // Mean variance over seeds within 4 standard errors of the Parseval value.
        let m = sig2.iter().sum::<f64>() / nseeds as f64;
        let se = (var(&sig2) / nseeds as f64).sqrt();
        assert!((m - target_var).abs() < 4.0 * se + 1e-12, "{model}: mean var {m}, target {target_var}, se {se}");
        // TI at the hub: IEC 61400-1 ed. 3, class A: sigma = 0.16 (0.75 V + 5.6).
        let sig_iec = 0.16 * (0.75 * 10.0 + 5.6);
        assert!((p.sigma_iec[0] - sig_iec).abs() < 1e-12);
        assert!((m.sqrt() / sig_iec - 1.0).abs() < 0.1, "{model}: sigma {} vs IEC {sig_iec}", m.sqrt());
        // Gaussian: skewness ~0, kurtosis ~3.
        let pm = pooled.iter().sum::<f64>() / pooled.len() as f64;
        let pv = var(&pooled);
        let skew = pooled.iter().map(|v| (v - pm).powi(3)).sum::<f64>() / pooled.len() as f64 / pv.powf(1.5);
        let kurt = pooled.iter().map(|v| (v - pm).powi(4)).sum::<f64>() / pooled.len() as f64 / pv.powi(2);
        assert!(skew.abs() < 0.1, "{model}: skewness {skew}");
        assert!((kurt - 3.0).abs() < 0.2, "{model}: kurtosis {kurt}");
        // PSD in bands of 16 frequencies: the mean periodogram over seeds and the band is a
        // chi-square variable with 2*16*nseeds degrees of freedom (/dof); 99.99 % band.
        let band = 16;
        let dof = (2 * band * nseeds as usize) as f64;
        let z = 3.9; // two-sided 1e-4
        let (lo, hi) = (1.0 - z * (2.0 / dof).sqrt() - 0.02, 1.0 + z * (2.0 / dof).sqrt() + 0.02);
        let mut checked = 0;
        for b0 in (0..per_sum.len() - band).step_by(band) {
            let est: f64 = per_sum[b0..b0 + band].iter().sum::<f64>() / (nseeds as f64 * band as f64);
            let tgt: f64 = s[0][b0..b0 + band].iter().sum::<f64>() / band as f64;
            assert!((lo..hi).contains(&(est / tgt)), "{model}: band at {} Hz: {} ({lo}..{hi})", p.grid.freq[b0], est / tgt);
            checked += 1;
        }
        assert!(checked > 50);
        // Coherence against the IEC curve exp(-a sqrt((f r/U)^2 + (b r)^2)) in the same bands.
        let r = p.grid.res_y;
        for b0 in (0..per_sum.len() / 4).step_by(band) {
            let c: f64 = cross[b0..b0 + band].iter().sum();
            let a0: f64 = auto.0[b0..b0 + band].iter().sum();
            let a1: f64 = auto.1[b0..b0 + band].iter().sum();
            let est = c / (a0 * a1).sqrt();
            let fm = p.grid.freq[b0 + band / 2];
            // The estimate weighs each frequency by its spectrum: compare with the weighted curve.
            let coh = |k: usize| (-p.incdec[0] * ((p.grid.freq[k] * r / p.uhub).powi(2) + (p.incohb[0] * r).powi(2)).sqrt()).exp();
            let iec = (b0..b0 + band).map(|k| s[0][k] * coh(k)).sum::<f64>() / s[0][b0..b0 + band].iter().sum::<f64>();
            let tol = 4.0 * (1.0 - iec * iec) / (2.0 * (band * nseeds as usize) as f64).sqrt() + 0.02;
            assert!((est - iec).abs() < tol, "{model}: coherence at {fm} Hz: {est} vs IEC {iec}");
        }
    }
}

#[test]
fn ti_by_class_and_edition() {
    // IEC 61400-1 ed. 2 (1999): sigma1 = I15 (15 + a V)/(a + 1); A: I15 = 0.18, a = 2; B: 0.16, 3.
    for (c, i15, a) in [("A", 0.18, 2.0), ("B", 0.16, 3.0)] {
        let p = small("IECKAI", "1-ED2", c, "NTM", 14.0, 1);
        assert!((p.sigma_iec[0] - i15 * (15.0 + a * 14.0) / (a + 1.0)).abs() < 1e-12);
        assert!((p.lambda - 21.0).abs() < 1e-12 && (p.incdec[0] - 8.8).abs() < 1e-12);
    }
    // Ed. 3 (2005): NTM sigma1 = Iref (0.75 V + 5.6); Iref A/B/C = 0.16/0.14/0.12; Lambda1 = 42 m.
    for (c, iref) in [("A", 0.16), ("B", 0.14), ("C", 0.12)] {
        let p = small("IECKAI", "1-ED3", c, "NTM", 14.0, 1);
        assert!((p.sigma_iec[0] - iref * (0.75 * 14.0 + 5.6)).abs() < 1e-12);
        assert!((p.sigma_iec[1] / p.sigma_iec[0] - 0.8).abs() < 1e-12 && (p.sigma_iec[2] / p.sigma_iec[0] - 0.5).abs() < 1e-12);
        assert!((p.lambda - 42.0).abs() < 1e-12 && (p.integral_scale[0] - 8.1 * 42.0).abs() < 1e-9);
        // ETM, class 1 (Vref 50, Vave 10), c = 2: sigma1 = c Iref (0.072 (Vave/c + 3)(V/c - 4) + 10).
        let p = small("IECKAI", "1-ED3", c, "1ETM", 14.0, 1);
        assert!((p.sigma_iec[0] - 2.0 * iref * (0.072 * (10.0 / 2.0 + 3.0) * (14.0 / 2.0 - 4.0) + 10.0)).abs() < 1e-12);
        // EWM50: hub speed Vref, sigma = 0.11 V, power law 0.11.
        let p = small("IECKAI", "1-ED3", c, "2EWM50", 14.0, 1);
        assert!((p.uhub - 42.5).abs() < 1e-12 && (p.sigma_iec[0] - 0.11 * 42.5).abs() < 1e-12 && p.pl_exp == 0.11);
        let p = small("IECKAI", "1-ED3", c, "3EWM1", 14.0, 1);
        assert!((p.uhub - 0.8 * 37.5).abs() < 1e-12);
    }
    // A given TI in percent; 0 % gives steady wind.
    let p = small("IECKAI", "1-ED3", "12.5", "NTM", 8.0, 1);
    assert!((p.sigma_iec[0] - 1.0).abs() < 1e-12);
    let p = small("IECVKM", "1", "0", "NTM", 8.0, 1);
    assert_eq!(p.model, SpecModel::None);
    // IECVKM: isotropic, L = 3.5 Lambda, default edition 2.
    let p = small("IECVKM", "1", "A", "NTM", 8.0, 1);
    assert!(p.iec_edition == 2 && p.sigma_iec[1] == p.sigma_iec[0] && (p.integral_scale[2] - 73.5).abs() < 1e-12);
}

// ------------------------------------------------------------------------------------------
// Files: written, read back by the project's full-field readers, reproducible

#[test]
fn wind_files_read_back_and_rerun_bit_for_bit() {
    let tmp = std::env::temp_dir().join(format!("cf_turbsim_files_{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let t = v200("4242", "1234", 7, 6, 0.1, 100.0, "30", 60.0, 40.0, "IECKAI", "1-ED3", "B", "NTM", 12.0, [true, true, true, true], 1);
    let inp = parse(&t);
    let root = tmp.join("case");
    let out = curvefast::turbsim::run(&inp, &root).unwrap();
    let p = &out.params;
    assert!(!p.grid.hub_on_grid, "even NumGrid_Y puts the hub off the grid");
    let bytes: Vec<Vec<u8>> = ["bts", "wnd", "hh", "u", "sum"].iter().map(|e| std::fs::read(root.with_extension(e)).unwrap()).collect();
    // Rerun: byte-identical files.
    curvefast::turbsim::run(&inp, &root).unwrap();
    for (k, e) in ["bts", "wnd", "hh", "u", "sum"].iter().enumerate() {
        assert_eq!(std::fs::read(root.with_extension(e)).unwrap(), bytes[k], "{e} differs on rerun");
    }
    let g = &p.grid;
    // .bts
    let ff = FullFieldWind::read(&root.with_extension("bts")).unwrap();
    assert_eq!((ff.NYGrids, ff.NZGrids, ff.NFFSteps), (g.ny, g.nz, g.num_out_steps));
    assert!((ff.GridBase - g.zbottom).abs() < 1e-4 && (ff.MeanFFWS - p.uhub).abs() < 1e-5);
    let mut maxerr: f64 = 0.0;
    for t in 0..g.num_out_steps {
        for iz in 0..g.nz {
            for iy in 0..g.ny {
                let v = ff.velocity(t, iz, iy);
                for c in 0..3 {
                    maxerr = maxerr.max((v[c] - out.field.at(c, g.index(iz, iy), t)).abs());
                }
            }
        }
    }
    assert!(maxerr < 1e-3, ".bts quantization error {maxerr}");
    // .wnd + .sum (Bladed style, AeroDyn's reader): clockwise columns, normalized values.
    let ff = FullFieldWind::read(&root.with_extension("wnd")).unwrap();
    assert_eq!((ff.NYGrids, ff.NZGrids), (g.ny, g.nz));
    let mut maxerr: f64 = 0.0;
    for t in 0..g.num_out_steps.min(ff.NFFSteps) {
        for iz in 0..g.nz {
            for iy in 0..g.ny {
                let v = ff.velocity(t, iz, iy);
                for c in 0..3 {
                    maxerr = maxerr.max((v[c] - out.field.at(c, g.index(iz, iy), t)).abs());
                }
            }
        }
    }
    assert!(maxerr < 0.01, ".wnd error {maxerr}");
    // .hh: one row per output step.
    let hh = std::fs::read_to_string(root.with_extension("hh")).unwrap();
    let rows: Vec<&str> = hh.lines().filter(|l| !l.starts_with('!')).collect();
    assert_eq!(rows.len(), g.num_out_steps);
    let _ = std::fs::remove_dir_all(&tmp);
}

#[test]
fn generated_12mps_field_runs_test13() {
    // The WindPACT deck's own TurbSim v1.50 input, generated here, then Test13 run in it.
    let root_dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("turbsim_test13");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let inp = TurbSimInput::read(&root_dir.join("legacy_inputs/fast-v7.00.01a-certtest/Wind/WP_Baseline/84m_12mps.inp")).unwrap();
    let out = curvefast::turbsim::run(&inp, &dir.join("84m_12mps")).unwrap();
    // IEC 61400-1 ed. 3 class A at 12 m/s: TI 19.47 %; the hub TI of the field is near it.
    let p = &out.params;
    assert!((p.turb_int - 0.16 * (0.75 * 12.0 + 5.6) / 12.0).abs() < 1e-12);
    let sum = std::fs::read_to_string(dir.join("84m_12mps.sum")).unwrap();
    let ti: f64 = sum.lines().find(|l| l.trim_start().starts_with("TI(u)")).unwrap().split('=').nth(1).unwrap().trim().trim_end_matches('%').trim().parse().unwrap();
    assert!((ti - 19.47).abs() < 3.0, "TI(u) {ti}");
    // The Bladed file + summary read by the project's reader as AeroDyn 13 reads them.
    let ff = FullFieldWind::read(&dir.join("84m_12mps.wnd")).unwrap();
    assert_eq!((ff.NYGrids, ff.NZGrids), (7, 7));
    let study = format!(
        "base = \"{}/legacy_inputs/fast-v7.00.01a-certtest/Test13.fst\"\n[set]\nADAMSPrep = 1\nTMax = 4.0\nTStart = 0.0\n[wind]\nspeeds = [12]\nfiles = \"{}/84m_{{speed}}mps\"\n",
        root_dir.display(),
        dir.display()
    );
    let file = dir.join("s.toml");
    std::fs::write(&file, study).unwrap();
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_curvefast")).args(["study", file.to_str().unwrap(), "-q"]).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let outs: Vec<PathBuf> = walk(&dir.join("s-runs/cases")).into_iter().filter(|p| p.extension().is_some_and(|e| e == "out")).collect();
    assert_eq!(outs.len(), 1);
    let text = String::from_utf8_lossy(&std::fs::read(&outs[0]).unwrap()).into_owned();
    let rows = text.lines().filter(|l| l.split_whitespace().next().is_some_and(|t| t.parse::<f64>().is_ok())).count();
    assert!(rows > 10, "{rows} output rows");
}

fn walk(d: &Path) -> Vec<PathBuf> {
    let mut v = Vec::new();
    if let Ok(rd) = std::fs::read_dir(d) {
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                v.extend(walk(&p));
            } else {
                v.push(p);
            }
        }
    }
    v
}

/// `curvefast crunch` and `plot` on generated wind files (.bts, .wnd + .sum, .hh): hub
/// statistics agree between the three, the plot draws the PSDs with the target from the `.inp`
/// beside the files, and the hub-point u PSD lies on the Kaimal target (Welch, 15 segments).
#[test]
fn wind_files_crunch_and_plot() {
    let tmp = std::env::temp_dir().join(format!("cf_turbsim_wind_{}", std::process::id()));
    std::fs::create_dir_all(&tmp).unwrap();
    let text = v200("4711", "7", 5, 5, 0.1, 250.0, "240", 80.0, 60.0, "IECKAI", "1-ED3", "B", "NTM", 12.0, [true, true, true, false], 0);
    let inp = tmp.join("w.inp");
    std::fs::write(&inp, &text).unwrap();
    let exe = env!("CARGO_BIN_EXE_curvefast");
    let ok = |args: &[&str]| {
        let o = std::process::Command::new(exe).args(args).output().unwrap();
        assert!(o.status.success(), "{args:?}: {}", String::from_utf8_lossy(&o.stderr));
        String::from_utf8(o.stdout).unwrap()
    };
    ok(&["turbsim", inp.to_str().unwrap()]);
    let files: Vec<String> = ["bts", "wnd", "hh"].iter().map(|e| tmp.join(format!("w.{e}")).display().to_string()).collect();
    let js: serde_json::Value = serde_json::from_str(&ok(&["crunch", "--json", &files[0], &files[1], &files[2]])).unwrap();
    let (b, w, h) = (&js[0]["components"], &js[1]["components"], &js[2]["components"]);
    for c in ["u", "v", "w"] {
        for k in ["mean", "std", "skewness", "kurtosis"] {
            let (x, y) = (b[c][k].as_f64().unwrap(), w[c][k].as_f64().unwrap());
            assert!((x - y).abs() < 2e-3 * (1.0 + x.abs()), "{c} {k}: bts {x} wnd {y}");
        }
    }
    let u = b["u"]["mean"].as_f64().unwrap();
    assert!((u - 12.0).abs() < 0.5, "hub mean u {u}");
    assert!((h["HorSpd"]["mean"].as_f64().unwrap() - u).abs() < 0.5);
    assert!((h["VZ"]["std"].as_f64().unwrap() - b["w"]["std"].as_f64().unwrap()).abs() < 1e-2);
    let svg = tmp.join("w.svg");
    ok(&["plot", &files[0], "-o", svg.to_str().unwrap()]);
    let s = std::fs::read_to_string(&svg).unwrap();
    assert!(s.contains("target IEC Kaimal") && s.contains("u coherence") && s.contains("IEC r = "), "plot lacks the targets");
    // The PSD estimate itself against the target, through the library.
    let p = Params::from_input(&TurbSimInput::read(&inp).unwrap()).unwrap();
    let ff = FullFieldWind::read(&tmp.join("w.bts")).unwrap();
    let x: Vec<f64> = (0..ff.NFFSteps).map(|it| ff.velocity(it, ff.NZGrids / 2, ff.NYGrids / 2)[0]).collect();
    let l = curvefast::post::spectra::segment_length(x.len(), 8);
    let est = curvefast::post::spectra::psd(&x, ff.FFDTime, l, curvefast::post::spectra::Window::Hann);
    let mut q = p.clone();
    q.grid.freq = est.f[1..].to_vec();
    let t = &target_spectra(&q)[0];
    // Log-averaged ratio over the band 0.1 Hz - 2 Hz: within 20 % (15 segments per bin).
    let r: Vec<f64> = est.f[1..].iter().zip(&est.s[1..]).zip(t).filter(|((f, _), _)| (0.1..2.0).contains(*f)).map(|((_, s), t)| (s / t).ln()).collect();
    let m = (r.iter().sum::<f64>() / r.len() as f64).exp();
    assert!((m - 1.0).abs() < 0.2, "PSD / Kaimal = {m}");
    let _ = std::fs::remove_dir_all(&tmp);
}
