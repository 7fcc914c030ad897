//! The turbulence itself: target spectra (`CalcTargetPSD`), random phases (`RndPhases`),
//! Veers' method with the packed Cholesky factor of the coherence matrix
//! (`CalcFourierCoeffs_IEC`, `Coh2H`, `EyeCoh2H`, `H2Coeffs`), the inverse FFT
//! (`Coeffs2TimeSeries`), IEC scaling (`TimeSeriesScaling_IEC`) and the mean flow
//! (`AddMeanAndRotate`).
//!
//! Veers (1988): at each frequency f_k the Fourier coefficients of the n points are
//! X = H·e^{iφ}, with H the lower Cholesky factor of the cross-spectral matrix
//! S_ij = Coh_ij(f) sqrt(S_i S_j) (times Δf/2) and φ independent uniform phases. TurbSim factors
//! the coherence matrix and scales rows and columns by sqrt(S) afterwards, which is the same
//! factor. Frequencies are independent, so they are factored in parallel (rayon), each with
//! the blocked, envelope-aware factorisation of [`super::cholesky`].

use rayon::prelude::*;
use realfft::RealFftPlanner;

use super::params::{CohMod, Params, RngKind, SpecModel};
use super::cholesky::{pptrf_envelope, CoherencePlan, Workspace};
use super::rng::{FastRng, Ranlux};

/// A generated field: velocities (m/s) along the mean flow without the mean, then with the
/// mean added and rotated by the flow angles ([`Field::add_mean_and_rotate`]).
#[derive(Debug, Clone)]
pub struct Field {
    pub npoints: usize,
    pub nsteps: usize,
    /// `v[(c * npoints + p) * nsteps + t]`, component c = 0, 1, 2 (u, v, w).
    pub v: Vec<f64>,
}

impl Field {
    pub fn series(&self, c: usize, p: usize) -> &[f64] {
        let k = (c * self.npoints + p) * self.nsteps;
        &self.v[k..k + self.nsteps]
    }
    pub fn series_mut(&mut self, c: usize, p: usize) -> &mut [f64] {
        let k = (c * self.npoints + p) * self.nsteps;
        &mut self.v[k..k + self.nsteps]
    }
    pub fn at(&self, c: usize, p: usize, t: usize) -> f64 {
        self.v[(c * self.npoints + p) * self.nsteps + t]
    }
}

/// What the random-number stage reports for the summary (TurbSim's "harvested seeds").
#[derive(Debug, Clone)]
pub enum Harvest {
    Ranlux { k1: i64, k2: i64 },
    Fast,
}

/// One-sided target spectra (m²/s²/Hz) of u, v, w at each frequency (`Spec_IECKAI`,
/// `Spec_IECVKM`); the IEC models are uniform over the grid.
pub fn target_spectra(p: &Params) -> [Vec<f64>; 3] {
    let f = &p.grid.freq;
    let u = p.uhub;
    match p.model {
        SpecModel::IecKai => {
            let mut out: [Vec<f64>; 3] = Default::default();
            for c in 0..3 {
                let lu = p.integral_scale[c] / u;
                let num = 4.0 * p.sigma_iec[c].powi(2) * lu;
                out[c] = f.iter().map(|&fi| num / (1.0 + 6.0 * lu * fi).powf(5.0 / 3.0)).collect();
            }
            out
        }
        SpecModel::IecVkm => {
            let l1u = p.integral_scale[0] / u;
            let s = 2.0 * p.sigma_iec[0].powi(2) * l1u;
            let su: Vec<f64> = f.iter().map(|&fi| 2.0 * s / (1.0 + 71.0 * (fi * l1u).powi(2)).powf(5.0 / 6.0)).collect();
            let sv: Vec<f64> = f
                .iter()
                .map(|&fi| {
                    let x = (fi * l1u).powi(2);
                    s * (1.0 + 189.0 * x) / (1.0 + 71.0 * x).powf(11.0 / 6.0)
                })
                .collect();
            [su, sv.clone(), sv]
        }
        SpecModel::None => [vec![0.0; f.len()], vec![0.0; f.len()], vec![0.0; f.len()]],
    }
}

/// Phases (radians) `phase[(c * npoints + j) * nfreq + k]`, drawn in TurbSim's order: one
/// array of 3·n·nf uniform numbers, element `k + j·nf + c·n·nf` for frequency k, point j,
/// component c; the phase at the last (Nyquist) frequency is zeroed (`SetPhaseAngles`).
pub fn phases(p: &Params) -> (Vec<f64>, Harvest) {
    let n = p.grid.npoints();
    let nf = p.grid.num_freq;
    let total = 3 * n * nf;
    let two_pi = std::f32::consts::TAU;
    let (mut ph, harvest): (Vec<f64>, Harvest) = match p.rng {
        RngKind::Ranlux => {
            let mut r = Ranlux::new(3, p.seed1.abs());
            let mut u = vec![0f32; total];
            r.fill(&mut u);
            let (k1, k2) = r.counters();
            // TurbSim forms TwoPi*RandNum in single precision.
            (u.iter().map(|&x| (two_pi * x) as f64).collect(), Harvest::Ranlux { k1, k2 })
        }
        RngKind::Fast(_) => {
            let mut r = FastRng::new(p.seed1, p.seed2);
            ((0..total).map(|_| std::f64::consts::TAU * r.uniform()).collect(), Harvest::Fast)
        }
    };
    for c in 0..3 {
        for j in 0..n {
            ph[(c * n + j) * nf + nf - 1] = 0.0;
        }
    }
    (ph, harvest)
}

pub use super::cholesky::pptrf_lower;

/// Fourier coefficients of component `c` at frequency index `k` for all points: Veers' H·e^{iφ}.
/// `buf` is an all-zero packed buffer of the coherence matrix, left all zero again.
fn coefficients(p: &Params, c: usize, k: usize, s: f64, plan: &CoherencePlan, ph: &[f64], buf: &mut [f64], ws: &mut Workspace) -> Result<Vec<(f64, f64)>, String> {
    let n = p.grid.npoints();
    let nf = p.grid.num_freq;
    let sq = s.abs().sqrt();
    let phase = |j: usize| ph[(c * n + j) * nf + k];
    let mut out = vec![(0.0, 0.0); n];
    match p.scmod[c] {
        CohMod::None => {
            // Identity coherence: H = diag(sqrt(S)).
            for (j, o) in out.iter_mut().enumerate() {
                let a = phase(j);
                *o = (sq * a.cos(), sq * a.sin());
            }
        }
        CohMod::Iec => {
            let f = p.grid.freq[k];
            let (first, last) = plan.fill(buf, f, p.uhub, p.incdec[c], p.incohb[c]);
            let res = pptrf_envelope(buf, n, &first, &last, ws);
            if let Err(col) = res {
                plan.clear(buf, &last);
                return Err(format!(
                    "Cholesky factorization failed at column {col} of the {}-component coherence matrix at frequency {} ({} Hz)",
                    ["u", "v", "w"][c],
                    k + 1,
                    f
                ));
            }
            // Uniform spectra: H·sqrt(S_i S_j)^(1/2) = H·sqrt(S); H is zero below each
            // column's envelope.
            let mut idx = 0;
            for j in 0..n {
                let (cp, sp) = (phase(j).cos(), phase(j).sin());
                for (o, &h) in out[j..=last[j]].iter_mut().zip(&buf[idx..]) {
                    let hij = h * sq;
                    o.0 += hij * cp;
                    o.1 += hij * sp;
                }
                idx += n - j;
            }
            plan.clear(buf, &last);
        }
    }
    Ok(out)
}

/// Wall times (s) of the stages of [`generate_timed`].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Timing {
    /// Random phases.
    pub phases_s: f64,
    /// Coherence matrices, their Cholesky factors and the Fourier coefficients (all frequencies).
    pub cholesky_s: f64,
    /// Inverse FFTs of all points.
    pub fft_s: f64,
}

/// Generates the zero-mean turbulence along the mean flow (TurbSim up to `ScaleTimeSeries`).
pub fn generate(p: &Params) -> Result<(Field, Harvest), String> {
    generate_timed(p).map(|(f, h, _)| (f, h))
}

/// [`generate`], also reporting the wall time of its stages.
pub fn generate_timed(p: &Params) -> Result<(Field, Harvest, Timing), String> {
    let mut timing = Timing::default();
    let g = &p.grid;
    let n = g.npoints();
    let nf = g.num_freq;
    let nt = g.num_steps;
    let spectra = target_spectra(p);
    let half_df = 0.5 * g.freq[0];
    let t0 = std::time::Instant::now();
    let (ph, harvest) = phases(p);
    timing.phases_s = t0.elapsed().as_secs_f64();
    // What every frequency's coherence matrix shares (distances, envelopes' bisection).
    let plan = if p.scmod.contains(&CohMod::Iec) && p.model != SpecModel::None {
        CoherencePlan::new(&g.y, &g.z)
    } else {
        CoherencePlan::new(&[], &[])
    };
    let mut field = Field { npoints: n, nsteps: nt, v: vec![0.0; 3 * n * nt] };
    if p.model == SpecModel::None {
        return Ok((field, harvest, timing));
    }
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_inverse(nt);
    for c in 0..3 {
        let t0 = std::time::Instant::now();
        // Per frequency (in parallel): the coefficients of all points.
        // The Nyquist term is dropped below, so its factorisation is skipped.
        let coeffs: Vec<Vec<(f64, f64)>> = (0..nf - 1)
            .into_par_iter()
            .map_init(
                || (if p.scmod[c] == CohMod::Iec { vec![0.0; n * (n + 1) / 2] } else { Vec::new() }, Workspace::default()),
                |(buf, ws), k| coefficients(p, c, k, spectra[c][k] * half_df, &plan, &ph, buf, ws),
            )
            .collect::<Result<_, _>>()?;
        timing.cholesky_s += t0.elapsed().as_secs_f64();
        let t0 = std::time::Instant::now();
        // Per point: FFTPACK RFFTB of [0, Re1, Im1, ..., Re_{nf-1}, Im_{nf-1}, 0] (the Nyquist
        // term zeroed as TurbSim does), i.e. x_t = 2 Σ (Re_k cos - Im_k sin)(2π k t / N).
        let chunks: Vec<Vec<f64>> = (0..n)
            .into_par_iter()
            .map_init(
                || (fft.make_input_vec(), fft.make_output_vec(), fft.make_scratch_vec()),
                |(spec, out, scratch), j| {
                    spec[0] = realfft::num_complex::Complex::new(0.0, 0.0);
                    for k in 1..nf {
                        let (re, im) = coeffs[k - 1][j];
                        spec[k] = realfft::num_complex::Complex::new(re, im);
                    }
                    spec[nf] = realfft::num_complex::Complex::new(0.0, 0.0);
                    fft.process_with_scratch(spec, out, scratch).expect("FFT sizes");
                    out.clone()
                },
            )
            .collect();
        for (j, x) in chunks.into_iter().enumerate() {
            field.series_mut(c, j).copy_from_slice(&x);
        }
        timing.fft_s += t0.elapsed().as_secs_f64();
    }
    Ok((field, harvest, timing))
}

/// Sigma statistics for `TimeSeriesScaling_IEC` (mean-removed, over all FFT steps).
fn sigma(x: &[f64]) -> f64 {
    let n = x.len() as f64;
    let s: f64 = x.iter().sum();
    let s2: f64 = x.iter().map(|v| v * v).sum();
    let m = s / n;
    (s2 / n - m * m).abs().sqrt()
}

/// `TimeSeriesScaling_IEC`: ScaleIEC 1 scales every point by the hub factor, 2 scales each point
/// of u to the target (v and w by the hub factor). Returns (target, simulated, factor) per
/// component, `None` when ScaleIEC is 0.
pub fn scale_iec(p: &Params, field: &mut Field) -> Option<[(f64, f64, f64); 3]> {
    if p.scale_iec < 1 || p.model == SpecModel::None {
        return None;
    }
    let n = field.npoints;
    let mut rep = [(0.0, 0.0, 0.0); 3];
    for c in 0..3 {
        let actual = sigma(field.series(c, p.grid.hub_index));
        let factor = p.sigma_iec[c] / actual;
        rep[c] = (p.sigma_iec[c], actual, factor);
        for j in 0..n {
            let f = if p.scale_iec == 1 || c > 0 { factor } else { p.sigma_iec[c] / sigma(field.series(c, j)) };
            for x in field.series_mut(c, j) {
                *x *= f;
            }
        }
    }
    Some(rep)
}

/// `CalculateWindComponents`: (u', v', w') along the flow plus the mean `ubar`, rotated by the
/// horizontal and vertical flow angles (degrees) into the inertial frame.
pub fn rotate(v: [f64; 3], ubar: f64, hflow: f64, vflow: f64) -> [f64; 3] {
    let (sh, ch) = hflow.to_radians().sin_cos();
    let (sv, cv) = vflow.to_radians().sin_cos();
    let u = v[0] + ubar;
    [u * ch * cv - v[1] * sh - v[2] * ch * sv, u * sh * cv + v[1] * ch - v[2] * sh * sv, u * sv + v[2] * cv]
}

impl Field {
    /// `AddMeanAndRotate`: adds the mean profile and rotates by the flow angles (uniform with
    /// height for the IEC models).
    pub fn add_mean_and_rotate(&mut self, p: &Params, mean: &[f64]) {
        let (n, nt) = (self.npoints, self.nsteps);
        for j in 0..n {
            for t in 0..nt {
                let v = [self.at(0, j, t), self.at(1, j, t), self.at(2, j, t)];
                let r = rotate(v, mean[j], p.hflow_ang, p.vflow_ang);
                for (c, rc) in r.iter().enumerate() {
                    self.v[(c * n + j) * nt + t] = *rc;
                }
            }
        }
    }
}
