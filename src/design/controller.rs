//! Controller constants of a rotor from its steady performance surfaces (Larwood 2009, section
//! 4.3.1: "used these settings to determine the variable speed control parameters"):
//!
//! * FAST's simple variable-speed law (FAST_IO.f90 / `control::params::SimpleVs`): the optimal-mode
//!   gain k = ½ ρ π R⁵ Cp_max / λ_opt³ / N³ (VS_Rgn2K, generator side), the rated torque
//!   P_rated / (η_gen ω_rated) and region 2½. FAST's region 2½ is the line from the synchronous
//!   speed ω_s = ω_rated / (1 + VS_SlPc/100) to (ω_rated, T_rated); it leaves k ω² at the lower
//!   root of k ω² = slope (ω − ω_s). When k ω_rated² equals T_rated (within 0.1%, the WindPACT
//!   deck) the baseline's vertical line at rated speed serves. When it is lower, a vertical line
//!   would leave a torque step at rated speed that the speed-regulating pitch loop sits on (power
//!   short of rated), so the line from 10% slip (the NREL 5-MW's choice, Jonkman et al. 2009)
//!   bridges k ω² to T_rated. When it is higher, the highest transition FAST's formula admits is
//!   the line tangent to k ω², ω_s = (ω_r − sqrt(ω_r² − T_r / k)) / 2, tangent at 2 ω_s.
//! * the pitch loop: rotor-speed error to pitch, PI(D) with gain schedule (PitchCntrl_ACH). With
//!   the rotor inertia I and the aerodynamic sensitivities Q_θ = ∂Q/∂θ, Q_Ω = ∂Q/∂Ω at the trimmed
//!   above-rated point, the linear loop I Δω' = Q_θ Δθ + Q_Ω Δω with Δθ = Kp Δω + Ki ∫Δω + Kd Δω'
//!   has ω_n² = −Q_θ Ki / I_eff, ζ = (−Q_θ Kp − Q_Ω) / (2 I_eff ω_n), I_eff = I − Q_θ Kd. The rule
//!   for the new rotor: one factor F on the baseline's gains that keeps the baseline's ω_n at the
//!   same wind speeds (geometric mean over them), F(V) = (Q_θ,b gs_b / I_b) / (Q_θ,n gs_n / I_n).

use super::perf::Surfaces;

pub const RPM: f64 = std::f64::consts::PI / 30.0;

/// FAST's simple variable-speed law.
#[derive(Debug, Clone, PartialEq)]
pub struct TorqueLaw {
    pub cp_max: f64,
    pub tsr_opt: f64,
    pub pitch_opt_deg: f64,
    /// VS_Rgn2K (N·m/rpm², generator side).
    pub k_rpm2: f64,
    /// VS_RtTq (N·m).
    pub rated_torque: f64,
    /// VS_RtGnSp (rpm).
    pub rated_gen_rpm: f64,
    /// VS_SlPc (%).
    pub slip_pct: f64,
    /// Generator speed where region 2 ends (rpm).
    pub transition_rpm: f64,
}

/// Derives the simple-VS constants from the Cp surface, the gearbox ratio and the rated
/// generator speed (rpm) and torque (N·m) (the rating is kept from the baseline).
pub fn torque_law(s: &Surfaces, gb_ratio: f64, rated_gen_rpm: f64, rated_torque: f64) -> TorqueLaw {
    let (cp_max, tsr_opt, pitch_opt_deg) = s.cp_max();
    let r = s.tip_rad;
    let k_si = 0.5 * s.air_density * std::f64::consts::PI * r.powi(5) * cp_max / tsr_opt.powi(3) / gb_ratio.powi(3);
    let k_rpm2 = k_si * RPM * RPM;
    let wr = rated_gen_rpm;
    let at_rated = k_rpm2 * wr * wr;
    // 10% slip, the NREL 5-MW's choice (Jonkman et al. 2009): the line from wr / 1.1 to rated.
    let ws10 = wr / 1.1;
    let slope10 = rated_torque / (wr - ws10);
    let disc10 = slope10 * (slope10 - 4.0 * k_rpm2 * ws10);
    let (slip_pct, transition_rpm) = if (at_rated - rated_torque).abs() <= 1e-3 * rated_torque {
        // k wr^2 meets the rated torque at rated speed (the WindPACT deck): a vertical line there
        (9999.9e-9, wr)
    } else if at_rated < rated_torque && disc10 >= 0.0 {
        (10.0, (slope10 - disc10.sqrt()) / (2.0 * k_rpm2))
    } else {
        let ws = 0.5 * (wr - (wr * wr - rated_torque / k_rpm2).max(0.0).sqrt());
        (100.0 * (wr / ws - 1.0), 2.0 * ws)
    };
    TorqueLaw { cp_max, tsr_opt, pitch_opt_deg, k_rpm2, rated_torque, rated_gen_rpm, slip_pct, transition_rpm }
}

/// The pitch controller's gains at schedule gain 1 in SI (rad per rad/s): Kp, Ki (per s), Kd (s).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PitchGains {
    pub kp: f64,
    pub ki: f64,
    pub kd: f64,
}

/// The gain schedule of PitchCntrl_ACH: GSCoef · clamp(θ, GSPit1, GSPit2)^GSExp (θ in rad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Schedule {
    pub pit1: f64,
    pub pit2: f64,
    pub coef: f64,
    pub exp: f64,
}

impl Schedule {
    pub fn gain(&self, pitch_rad: f64) -> f64 {
        self.coef * pitch_rad.clamp(self.pit1, self.pit2).powf(self.exp)
    }
}

/// Trimmed above-rated operating point and its linear pitch loop.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoopPoint {
    pub wind: f64,
    pub pitch_deg: f64,
    /// ∂Q/∂θ (N·m/rad), ∂Q/∂Ω (N·m s/rad), aerodynamic, rotor side.
    pub dq_dpitch: f64,
    pub dq_dspeed: f64,
    pub schedule: f64,
    pub omega_n: f64,
    pub zeta: f64,
}

/// The pitch at which the rotor at speed `rot_speed` (rad/s) in wind `v` gives aerodynamic power
/// `power` (W), on the feathering side of the Cp surface's optimum; None below rated.
pub fn trim_pitch(s: &Surfaces, v: f64, rot_speed: f64, power: f64) -> Option<f64> {
    let l = rot_speed * s.tip_rad / v;
    let need = power / (0.5 * s.air_density * std::f64::consts::PI * s.tip_rad.powi(2) * v.powi(3));
    let (_, _, p_opt) = s.cp_max();
    let (mut lo, mut hi) = (p_opt, *s.pitch_deg.last()?);
    let cp = |p: f64| s.interp(&s.cp, l, p);
    if cp(lo) < need || cp(hi) > need {
        return None;
    }
    for _ in 0..60 {
        let m = 0.5 * (lo + hi);
        if cp(m) > need {
            lo = m;
        } else {
            hi = m;
        }
    }
    Some(0.5 * (lo + hi))
}

/// The linear pitch loop at wind `v`: trim, sensitivities by central differences on the Cq
/// surface, natural frequency and damping with gains `g` times the schedule times `factor`.
pub fn loop_point(s: &Surfaces, v: f64, rot_speed: f64, power: f64, inertia: f64, g: PitchGains, sch: Schedule, factor: f64) -> Option<LoopPoint> {
    let p = trim_pitch(s, v, rot_speed, power)?;
    let l = rot_speed * s.tip_rad / v;
    let qref = 0.5 * s.air_density * std::f64::consts::PI * s.tip_rad.powi(3) * v * v;
    let (dp, dl) = (0.25, 0.05);
    let dq_dpitch = qref * (s.interp(&s.cq, l, p + dp) - s.interp(&s.cq, l, p - dp)) / (2.0 * dp.to_radians());
    let dq_dspeed = qref * (s.interp(&s.cq, l + dl, p) - s.interp(&s.cq, l - dl, p)) / (2.0 * dl) * s.tip_rad / v;
    let gs = sch.gain(p.to_radians()) * factor;
    let ieff = inertia - dq_dpitch * g.kd * gs;
    let wn2 = -dq_dpitch * g.ki * gs / ieff;
    let omega_n = wn2.max(0.0).sqrt();
    let zeta = if omega_n > 0.0 { (-dq_dpitch * g.kp * gs - dq_dspeed) / (2.0 * ieff * omega_n) } else { f64::NAN };
    Some(LoopPoint { wind: v, pitch_deg: p, dq_dpitch, dq_dspeed, schedule: gs, omega_n, zeta })
}
