//! The generalized dynamic wake (GDW) of AeroDyn (Peters-He inflow with 6 cosine and 4 sine
//! states): Infinit, Infupdt, GetPhiLq, Infdist with its Adams-Bashforth-Moulton integrator
//! ABPRECOR, the L matrices LMATRIX, the shape functions xphi, and the element induction VINDINF.

use nalgebra::{Matrix4, Matrix6};
use std::f64::consts::{FRAC_PI_2, PI};

/// Number of inflow states (cosine), and of those with zero harmonic (no sine partner).
pub const MAX_INFL: usize = 6;
pub const MAX_INFL0: usize = 2;
const MR: [i32; MAX_INFL] = [0, 0, 1, 1, 2, 3];
const NJ: [i32; MAX_INFL] = [1, 3, 2, 4, 3, 4];

/// Errors AeroDyn aborts on in the GDW routines.
#[derive(Debug, Clone, PartialEq)]
pub enum DyninError {
    /// xphi: an element beyond the rotor radius or at negative radius.
    RadiusOutside { rzero: f64 },
    /// gaussj: singular L matrix.
    Singular,
    /// LMATRIX: the wake skew parameter outside [-1, 1].
    SkewOutside { x: f64 },
}

impl std::fmt::Display for DyninError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            DyninError::RadiusOutside { rzero } if rzero.is_nan() => write!(
                f,
                "the element's radius over the rotor radius is not a number: the element positions (RElm, PreCone, the blade deflections) are no longer finite"
            ),
            DyninError::RadiusOutside { rzero } => write!(
                f,
                "the element lies at {rzero:.4e} of the rotor radius, outside the rotor (0 to 1) that dynamic inflow (DYNIN) models: check RElm against TipRad and HubRad"
            ),
            DyninError::Singular => write!(f, "the dynamic-inflow L matrix is singular (the wake skew or the inflow has become degenerate)"),
            DyninError::SkewOutside { x } => write!(
                f,
                "the wake skew parameter {x:.4e} is outside [-1, 1] (the rotor-plane inflow is not finite or the rotor has turned edgewise to the wind)"
            ),
        }
    }
}

impl std::error::Error for DyninError {}

fn idubfact(i: i32) -> f64 {
    if i >= 1 {
        let mut f = 1i64;
        let mut k = i as i64;
        while k >= 1 {
            f *= k;
            k -= 2;
        }
        f as f64
    } else if i == 0 || i == -1 {
        1.0
    } else {
        // i == -3 (the only other case the GDW uses)
        -1.0
    }
}

/// HFUNC.
fn hfunc(m: i32, n: i32) -> f64 {
    let npm = n + m;
    let nmm = n - m;
    (idubfact(npm - 1) / idubfact(npm)) * (idubfact(nmm - 1) / idubfact(nmm))
}

/// FGAMMA.
fn fgamma(r: i32, j: i32, m: i32, n: i32) -> f64 {
    if (r + m) % 2 == 0 {
        let e = (n + j - 2 * r) / 2;
        let sign = if e % 2 == 0 { 1.0 } else { -1.0 };
        sign * 2.0 * (((2 * n + 1) * (2 * j + 1)) as f64).sqrt()
            / (hfunc(m, n) * hfunc(r, j)).sqrt()
            / ((j + n) * (j + n + 2) * ((j - n) * (j - n) - 1)) as f64
    } else if (j - n).abs() == 1 {
        // AeroDyn's literal 3.14159265 here
        3.14159265 * (1.0f64).copysign((r - m) as f64) * 0.5
            / (hfunc(m, n) * hfunc(r, j)).sqrt()
            / (((2 * n + 1) * (2 * j + 1)) as f64).sqrt()
    } else {
        0.0
    }
}

/// xphi: the radial shape function of inflow mode `mode` (0-based) at r/R.
pub fn xphi(rzero: f64, mode: usize) -> Result<f64, DyninError> {
    if !(0.0..=1.0).contains(&rzero) {
        return Err(DyninError::RadiusOutside { rzero });
    }
    let r2 = rzero * rzero;
    Ok(match mode {
        0 => 1.732051,
        1 => 2.645751 - 6.6143783 * r2,
        2 => 2.738613 * rzero,
        3 => (6.708204 - 11.73936 * r2) * rzero,
        4 => 3.622844 * r2,
        _ => 4.437060 * r2 * rzero,
    })
}

/// The rotor-level inputs of the GDW at one aerodynamic step.
#[derive(Debug, Clone, Copy)]
pub struct RotorFlow {
    /// Rotor radius R (m), rotor speed (rad/s), air density, aerodynamic step (s).
    pub r: f64,
    pub revs: f64,
    pub rho: f64,
    pub dt: f64,
    /// DiskVel's VROTORX (normal), VROTORY (in-plane right), VROTORZ (in-plane up).
    pub vrotor: [f64; 3],
}

/// The GDW states and scratch (AeroDyn MODULE DynInflow), sized for `nb` blades x `nelm` elements.
#[derive(Debug, Clone, PartialEq)]
pub struct DynInflow {
    gamma: [[f64; MAX_INFL]; MAX_INFL],
    xminv: [f64; MAX_INFL],
    pub x_alpha: [f64; MAX_INFL],
    pub x_beta: [f64; MAX_INFL],
    pub old_alpha: [f64; MAX_INFL],
    pub old_beta: [f64; MAX_INFL],
    dalph_dt: [[f64; 4]; MAX_INFL],
    dbeta_dt: [[f64; 4]; MAX_INFL],
    pub lambda_m: f64,
    pub old_lambda_m: f64,
    pub kai: f64,
    pub old_kai: f64,
    pub tip_speed: f64,
    pub p_zero: f64,
    pub v_total: f64,
    pub v_param: f64,
    pub total_inf: f64,
    phi_lq_c: [f64; MAX_INFL],
    phi_lq_s: [f64; MAX_INFL],
    /// RMC_SAVE / RMS_SAVE: element load projections on the modes, [blade][element][mode].
    rmc: Vec<Vec<[f64; MAX_INFL]>>,
    rms: Vec<Vec<[f64; MAX_INFL]>>,
    lcos: Matrix6<f64>,
    lsin: Matrix4<f64>,
}

impl DynInflow {
    pub fn new(nb: usize, nelm: usize) -> Self {
        let mut gamma = [[0.0; MAX_INFL]; MAX_INFL];
        let mut xminv = [0.0; MAX_INFL];
        for i in 0..MAX_INFL {
            xminv[i] = FRAC_PI_2 / hfunc(MR[i], NJ[i]);
            for j in 0..MAX_INFL {
                gamma[i][j] = fgamma(MR[i], NJ[i], MR[j], NJ[j]);
            }
        }
        DynInflow {
            gamma,
            xminv,
            x_alpha: [0.0; MAX_INFL],
            x_beta: [0.0; MAX_INFL],
            old_alpha: [0.0; MAX_INFL],
            old_beta: [0.0; MAX_INFL],
            dalph_dt: [[0.0; 4]; MAX_INFL],
            dbeta_dt: [[0.0; 4]; MAX_INFL],
            lambda_m: 0.0,
            old_lambda_m: 0.0,
            kai: 0.0,
            old_kai: 0.0,
            tip_speed: 0.0,
            p_zero: 0.0,
            v_total: 0.0,
            v_param: 0.0,
            total_inf: 0.0,
            phi_lq_c: [0.0; MAX_INFL],
            phi_lq_s: [0.0; MAX_INFL],
            rmc: vec![vec![[0.0; MAX_INFL]; nelm]; nb],
            rms: vec![vec![[0.0; MAX_INFL]; nelm]; nb],
            lcos: Matrix6::zeros(),
            lsin: Matrix4::zeros(),
        }
    }

    /// LMATRIX modes 1 and 2.
    fn lmatrix(&mut self, x: f64) -> Result<(), DyninError> {
        if !(-1.0..=1.0).contains(&x) {
            return Err(DyninError::SkewOutside { x });
        }
        for jcol in 0..MAX_INFL {
            let xm = x.powi(MR[jcol]);
            for irow in 0..MAX_INFL0 {
                self.lcos[(irow, jcol)] = self.gamma[irow][jcol] * xm;
            }
        }
        for irow in MAX_INFL0..MAX_INFL {
            for jcol in 0..MAX_INFL {
                let (mmin, mplus, mminus) = (MR[jcol].min(MR[irow]), MR[jcol] + MR[irow], (MR[jcol] - MR[irow]).abs());
                let sgn = if mmin % 2 == 0 { 1.0 } else { -1.0 };
                self.lcos[(irow, jcol)] = self.gamma[irow][jcol] * (x.powi(mminus) + x.powi(mplus) * sgn);
            }
        }
        for irow in MAX_INFL0..MAX_INFL {
            for jcol in MAX_INFL0..MAX_INFL {
                let (mmin, mplus, mminus) = (MR[jcol].min(MR[irow]), MR[jcol] + MR[irow], (MR[jcol] - MR[irow]).abs());
                let sgn = if mmin % 2 == 0 { 1.0 } else { -1.0 };
                self.lsin[(irow - MAX_INFL0, jcol - MAX_INFL0)] =
                    self.gamma[irow][jcol] * (x.powi(mminus) - x.powi(mplus) * sgn);
            }
        }
        Ok(())
    }

    fn invert(&mut self) -> Result<(), DyninError> {
        self.lcos = self.lcos.try_inverse().ok_or(DyninError::Singular)?;
        self.lsin = self.lsin.try_inverse().ok_or(DyninError::Singular)?;
        Ok(())
    }

    #[inline]
    fn lsin_at(&self, i: usize, k: usize) -> f64 {
        self.lsin[(i - MAX_INFL0, k - MAX_INFL0)]
    }

    fn forcing(&self) -> ([f64; MAX_INFL], [f64; MAX_INFL]) {
        let mut tc = [0.0; MAX_INFL];
        let mut ts = [0.0; MAX_INFL];
        for m in 0..MAX_INFL0 {
            tc[m] = -self.phi_lq_c[m] / self.p_zero * 0.5;
        }
        for m in MAX_INFL0..MAX_INFL {
            tc[m] = -self.phi_lq_c[m] / self.p_zero;
            ts[m] = -self.phi_lq_s[m] / self.p_zero;
        }
        (tc, ts)
    }

    /// Infinit: start the states from the current loads and the mean axial induction
    /// `mean_a` (the average of all elements' axial induction factors).
    pub fn infinit(&mut self, flow: &RotorFlow, mean_a: f64) -> Result<(), DyninError> {
        self.dalph_dt = [[0.0; 4]; MAX_INFL];
        self.dbeta_dt = [[0.0; 4]; MAX_INFL];
        self.tip_speed = (flow.r * flow.revs).max(1.0e-6);
        self.p_zero = PI * flow.rho * self.tip_speed * self.tip_speed * flow.r;
        let v1 = flow.vrotor[2] / self.tip_speed;
        let v2 = flow.vrotor[1] / self.tip_speed;
        let v3 = -flow.vrotor[0] / self.tip_speed;
        self.lambda_m = mean_a * v3;
        self.total_inf = -v3 + self.lambda_m;
        let vplane2 = v1 * v1 + v2 * v2;
        self.v_total = (self.total_inf * self.total_inf + vplane2).sqrt();
        self.v_param = (vplane2 + (self.total_inf + self.old_lambda_m) * self.total_inf) / self.v_total;
        self.kai = (0.5 * (vplane2.sqrt() / self.total_inf).atan()).tan();
        self.lmatrix(self.kai)?;
        let (tc, ts) = self.forcing();
        let mut a0 = 0.0;
        for k in 0..MAX_INFL {
            a0 += self.lcos[(0, k)] * tc[k];
        }
        self.x_alpha[0] = 0.5 * a0 / self.v_total;
        for i in 1..MAX_INFL0 {
            let mut s = 0.0;
            for k in 0..MAX_INFL {
                s += self.lcos[(i, k)] * tc[k];
            }
            self.x_alpha[i] = 0.5 * s / self.v_param;
        }
        for i in MAX_INFL0..MAX_INFL {
            let mut s = 0.0;
            for k in MAX_INFL0..MAX_INFL {
                s += self.lcos[(i, k)] * tc[k];
            }
            self.x_alpha[i] = 0.5 * s / self.v_param;
            let mut b = 0.0;
            for k in MAX_INFL0..MAX_INFL {
                b += self.lsin_at(i, k) * ts[k];
            }
            self.x_beta[i] = 0.5 * b / self.v_param;
        }
        self.invert()
    }

    /// Infupdt: shift the state history.
    pub fn infupdt(&mut self) {
        self.old_kai = self.kai;
        self.old_lambda_m = self.lambda_m;
        for i in 0..MAX_INFL {
            self.old_alpha[i] = self.x_alpha[i];
            let d = &mut self.dalph_dt[i];
            d[3] = d[2];
            d[2] = d[1];
            d[1] = d[0];
        }
        for i in MAX_INFL0..MAX_INFL {
            self.old_beta[i] = self.x_beta[i];
            let d = &mut self.dbeta_dt[i];
            d[3] = d[2];
            d[2] = d[1];
            d[1] = d[0];
        }
    }

    /// Zero the old states (Inflow() after Infinit).
    pub fn reset_old(&mut self) {
        self.old_alpha = [0.0; MAX_INFL];
        self.old_beta = [0.0; MAX_INFL];
    }

    /// GetPhiLq: sum the saved element projections.
    pub fn get_phi_lq(&mut self) {
        self.phi_lq_c = [0.0; MAX_INFL];
        self.phi_lq_s = [0.0; MAX_INFL];
        for (bc, bs) in self.rmc.iter().zip(&self.rms) {
            for (ec, es) in bc.iter().zip(bs) {
                for m in 0..MAX_INFL {
                    self.phi_lq_c[m] += ec[m];
                    if m >= MAX_INFL0 {
                        self.phi_lq_s[m] += es[m];
                    }
                }
            }
        }
    }

    /// Infdist: one Adams-Bashforth-Moulton step of the inflow states.
    pub fn infdist(&mut self, flow: &RotorFlow) -> Result<(), DyninError> {
        self.tip_speed = (flow.r * flow.revs).max(1.0e-6);
        self.p_zero = PI * flow.rho * self.tip_speed * self.tip_speed * flow.r;
        let dt0 = flow.dt * flow.revs;
        let v1 = flow.vrotor[2] / self.tip_speed;
        let v2 = flow.vrotor[1] / self.tip_speed;
        let v3 = -flow.vrotor[0] / self.tip_speed;
        let vplane2 = v1 * v1 + v2 * v2;
        self.total_inf = -v3 + self.old_lambda_m;
        self.v_total = (self.total_inf * self.total_inf + vplane2).sqrt();
        if self.v_total <= 1.0e-6 {
            self.v_total = 1.0e-6;
        }
        self.v_param = (vplane2 + (self.total_inf + self.old_lambda_m) * self.total_inf) / self.v_total;
        self.kai = if self.total_inf == 0.0 {
            0.0
        } else {
            (0.5 * (vplane2.sqrt() / self.total_inf).atan()).tan()
        };
        self.lmatrix(self.kai)?;
        self.invert()?;
        let (tc, ts) = self.forcing();
        let mut rc = [0.0; MAX_INFL];
        let mut rs = [0.0; MAX_INFL];
        for i in 0..MAX_INFL {
            let mut s = 0.0;
            for k in 0..MAX_INFL {
                s += self.lcos[(i, k)] * self.old_alpha[k];
            }
            let v = if i == 0 { self.v_total } else { self.v_param };
            rc[i] = 0.5 * tc[i] - v * s;
        }
        for i in MAX_INFL0..MAX_INFL {
            let mut s = 0.0;
            for k in MAX_INFL0..MAX_INFL {
                s += self.lsin_at(i, k) * self.old_beta[k];
            }
            rs[i] = 0.5 * ts[i] - self.v_param * s;
        }
        for i in 0..MAX_INFL {
            self.dalph_dt[i][0] = self.xminv[i] * rc[i];
            if i >= MAX_INFL0 {
                self.dbeta_dt[i][0] = self.xminv[i] * rs[i];
            }
        }
        abprecor(&mut self.x_alpha, &self.old_alpha, &self.dalph_dt, dt0, 0);
        abprecor(&mut self.x_beta, &self.old_beta, &self.dbeta_dt, dt0, MAX_INFL0);
        let mut lm = 0.0;
        for k in 0..MAX_INFL {
            lm += self.lcos[(0, k)] * self.x_alpha[k];
        }
        self.lambda_m = 1.1547005 * lm;
        Ok(())
    }

    /// WindAzimuthZero: the azimuth measured from the in-plane wind direction.
    #[inline]
    pub fn wind_psi(psi: f64, vrotor: &[f64; 3]) -> f64 {
        psi - Self::wind_azimuth_zero(vrotor)
    }

    /// The in-plane wind direction WindAzimuthZero subtracts from the azimuth; fixed over one
    /// aerodynamic step, so the caller computes it once per step.
    #[inline]
    pub fn wind_azimuth_zero(vrotor: &[f64; 3]) -> f64 {
        vrotor[1].atan2(-vrotor[2])
    }

    /// GetRM: save element (blade `ib`, element `j`) load projections for the next step.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub fn get_rm(&mut self, ib: usize, j: usize, r: f64, dfn: f64, dft: f64, swirl: bool, shape: &ModeShape) {
        let felem = if swirl { (dfn * dfn + dft * dft).sqrt() } else { dfn } / r;
        let rmc = &mut self.rmc[ib][j];
        let rms = &mut self.rms[ib][j];
        for mode in 0..MAX_INFL0 {
            rmc[mode] = felem * shape.phi[mode];
        }
        for mode in MAX_INFL0..MAX_INFL {
            let p = felem * shape.phi[mode];
            rmc[mode] = p * shape.cos[mode];
            rms[mode] = p * shape.sin[mode];
        }
    }

    /// VINDINF: the axial induction factor of an element from the inflow states, and the
    /// swirl-corrected tangential velocity. Returns (a, vt).
    #[inline(always)]
    pub fn vindinf(&self, vnw: f64, vnb: f64, vt: f64, swirl: bool, shape: &ModeShape) -> (f64, f64) {
        let mut a = 0.0;
        for mode in 0..MAX_INFL0 {
            a += shape.phi[mode] * self.x_alpha[mode];
        }
        for mode in MAX_INFL0..MAX_INFL {
            a += shape.phi[mode] * (self.x_alpha[mode] * shape.cos[mode] + self.x_beta[mode] * shape.sin[mode]);
        }
        a = -a * self.tip_speed / vnw;
        let mut vt = vt;
        if swirl {
            let arg = 1.0 + 4.0 * a * vnw * ((1.0 - a) * vnw + vnb) / vt / vt;
            if arg > 0.0 {
                let a2p = 0.5 * (-1.0 + arg.sqrt());
                vt *= 1.0 + a2p;
            }
        }
        (a, vt)
    }
}

/// What VINDINF and GetRM need of one element at one step: the radial shape functions xphi at
/// r/R and cos/sin(MRTrm * psi') of the wind-relative azimuth psi' (WindAzimuthZero). Both
/// routines see the same element position, so it is computed once.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct ModeShape {
    pub phi: [f64; MAX_INFL],
    pub cos: [f64; MAX_INFL],
    pub sin: [f64; MAX_INFL],
}

impl ModeShape {
    /// `rlocal / r` must lie in [0, 1] (xphi's check). `wind_zero` is
    /// [`DynInflow::wind_azimuth_zero`] of this step.
    pub fn new(rlocal: f64, r: f64, psi: f64, wind_zero: f64) -> Result<Self, DyninError> {
        ModeShape::harmonics(psi, wind_zero).at_radius(rlocal, r)
    }

    /// The azimuthal part alone (`phi` zero): it depends on the blade's azimuth `psi` only, so
    /// one per blade serves all its elements through [`ModeShape::at_radius`].
    #[inline(always)]
    pub fn harmonics(psi: f64, wind_zero: f64) -> ModeShape {
        let wpsi = psi - wind_zero;
        let mut m = ModeShape::default();
        // MRTrm is 1, 1, 2, 3 for the harmonic modes: one sin/cos per distinct harmonic.
        let mut last: Option<(i32, f64, f64)> = None;
        for mode in MAX_INFL0..MAX_INFL {
            let (s, c) = match last {
                Some((mr, s, c)) if mr == MR[mode] => (s, c),
                _ => (MR[mode] as f64 * wpsi).sin_cos(),
            };
            last = Some((MR[mode], s, c));
            m.sin[mode] = s;
            m.cos[mode] = c;
        }
        m
    }

    /// These harmonics with the radial shape functions of an element at `rlocal`.
    #[inline]
    pub fn at_radius(mut self, rlocal: f64, r: f64) -> Result<Self, DyninError> {
        let rzero = rlocal / r;
        for mode in 0..MAX_INFL {
            self.phi[mode] = xphi(rzero, mode)?;
        }
        Ok(self)
    }
}

/// ABPRECOR: 4th-order Adams-Bashforth predictor and Adams-Moulton corrector for entries
/// `n0..MAX_INFL`.
fn abprecor(f: &mut [f64; MAX_INFL], oldf: &[f64; MAX_INFL], dfdt: &[[f64; 4]; MAX_INFL], dt: f64, n0: usize) {
    for i in n0..MAX_INFL {
        let d = &dfdt[i];
        f[i] = oldf[i] + (55.0 * d[0] - 59.0 * d[1] + 37.0 * d[2] - 9.0 * d[3]) * dt / 24.0;
        let dfdt0 = (f[i] - oldf[i]) / dt;
        f[i] = oldf[i] + (9.0 * dfdt0 + 19.0 * d[0] - 5.0 * d[1] + d[2]) * dt / 24.0;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn double_factorials_and_h() {
        assert_eq!(idubfact(5), 15.0);
        assert_eq!(idubfact(6), 48.0);
        assert_eq!(idubfact(0), 1.0);
        assert_eq!(idubfact(-1), 1.0);
        // H(0,1) = (0!!/1!!)(0!!/1!!) = 1
        assert_eq!(hfunc(0, 1), 1.0);
        // H(1,2) = (2!!/3!!)(0!!/1!!) = 2/3
        assert!((hfunc(1, 2) - 2.0 / 3.0).abs() < 1e-15);
    }

    #[test]
    fn shape_functions_guarded() {
        assert!(xphi(1.01, 0).is_err());
        assert!(xphi(-0.1, 0).is_err());
        assert!((xphi(1.0, 1).unwrap() - (2.645751 - 6.6143783)).abs() < 1e-12);
    }

    #[test]
    fn mode_shapes_are_the_xphi_and_harmonics_of_the_wind_azimuth() {
        let vrotor = [8.0, 1.5, -0.7];
        let (rlocal, r, psi) = (12.0, 20.0, 2.3);
        let zero = DynInflow::wind_azimuth_zero(&vrotor);
        let m = ModeShape::new(rlocal, r, psi, zero).unwrap();
        let wpsi = DynInflow::wind_psi(psi, &vrotor);
        for mode in 0..MAX_INFL {
            assert_eq!(m.phi[mode], xphi(rlocal / r, mode).unwrap());
        }
        for mode in MAX_INFL0..MAX_INFL {
            let (s, c) = (MR[mode] as f64 * wpsi).sin_cos();
            assert_eq!((m.sin[mode], m.cos[mode]), (s, c), "mode {mode}");
        }
        assert!(ModeShape::new(21.0, r, psi, zero).is_err());
    }

    #[test]
    fn abm_integrates_constant_rate_exactly() {
        let mut f = [0.0; MAX_INFL];
        let old = [1.0; MAX_INFL];
        let d = [[2.0; 4]; MAX_INFL];
        abprecor(&mut f, &old, &d, 0.1, 0);
        for v in f {
            assert!((v - 1.2).abs() < 1e-14);
        }
    }
}

#[cfg(test)]
mod message_tests {
    use super::DyninError;

    /// Users see sentences naming the inputs, not the variant's debug text.
    #[test]
    fn dynin_errors_read_as_sentences() {
        for (e, want) in [
            (DyninError::RadiusOutside { rzero: 6.26e49 }, "RElm"),
            (DyninError::RadiusOutside { rzero: f64::NAN }, "not a number"),
            (DyninError::Singular, "singular"),
            (DyninError::SkewOutside { x: 2.0 }, "skew"),
        ] {
            let m = e.to_string();
            assert!(m.contains(want) && !m.contains('{') && !m.contains("RadiusOutside") && !m.contains("SkewOutside"), "{m}");
        }
    }
}
