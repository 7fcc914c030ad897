//! The run parameters TurbSim derives from its input file: IEC scaling (`CalcIECScalingParams`),
//! wind profile (`getVelocityProfile`), grid, frequencies and time steps (`CreateGrid`).
//!
//! TurbSim computes these in single precision (`ReKi`); the integer counts (time steps, hub
//! index) are derived here in `f32` as TurbSim does so that the same inputs give the same grid;
//! every value kept is `f64`.

use crate::error::InputError;
use crate::input::turbsim::{RandSeed2, TurbSimInput};

/// Spectral models ported.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SpecModel {
    /// IEC Kaimal (`IECKAI`).
    IecKai,
    /// IEC von Karman (`IECVKM`).
    IecVkm,
    /// Steady wind (`NONE`, or a given TI of 0 %).
    None,
}

/// IEC turbulence (wind) type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindType {
    Ntm,
    Etm,
    Ewm1,
    Ewm50,
}

/// Wind profile types ported.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Profile {
    /// Power law over the rotor disk, logarithmic elsewhere (TurbSim's default for IEC models).
    Iec,
    PowerLaw,
    Log,
}

/// Spatial coherence model of one component.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CohMod {
    Iec,
    None,
}

/// Random-number generator.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RngKind {
    Ranlux,
    /// [`super::rng::FastRng`] in place of the compiler's intrinsic generator or RNSNLW; the
    /// text is what the input asked for.
    Fast(&'static str),
}

/// Everything the generator needs.
#[derive(Debug, Clone)]
pub struct Params {
    pub model: SpecModel,
    pub model_name: &'static str,
    pub iec_standard: i64,
    pub iec_edition: i64,
    pub iec_edition_str: &'static str,
    /// "A", "B", "C", or `None` when the TI was given in percent.
    pub turbc: Option<char>,
    pub per_turb_int: f64,
    pub wind_type: WindType,
    /// Turbine class reference speed (m/s) for ETM/EWM.
    pub vref: Option<f64>,
    pub etmc: f64,
    pub profile: Profile,
    pub ref_ht: f64,
    pub uref: f64,
    pub pl_exp: f64,
    pub z0: f64,
    pub uhub: f64,
    pub hub_ht: f64,
    pub rotor_diameter: f64,
    pub vflow_ang: f64,
    pub hflow_ang: f64,
    pub scale_iec: i64,
    pub rng: RngKind,
    pub seed1: i64,
    pub seed2: i64,
    // IEC scaling
    pub turb_int15: f64,
    pub sigma_slope: f64,
    pub turb_int: f64,
    pub sigma_iec: [f64; 3],
    pub lambda: f64,
    pub lc: f64,
    pub integral_scale: [f64; 3],
    pub scmod: [CohMod; 3],
    pub incdec: [f64; 3],
    pub incohb: [f64; 3],
    pub grid: Grid,
}

/// TurbSim's grid: points, hub point, time steps and frequencies.
#[derive(Debug, Clone)]
pub struct Grid {
    pub ny: usize,
    pub nz: usize,
    pub dt: f64,
    pub periodic: bool,
    pub analysis_time: f64,
    pub usable_time: f64,
    pub grid_width: f64,
    pub grid_height: f64,
    pub hub_ht: f64,
    pub res_y: f64,
    pub res_z: f64,
    pub zbottom: f64,
    /// Steps in the FFT (even), and the steps written.
    pub num_steps: usize,
    pub num_out_steps: usize,
    pub num_freq: usize,
    pub freq: Vec<f64>,
    /// Point coordinates: the ny*nz grid points row by row from the bottom, then the extra hub
    /// point when the hub is not on the grid.
    pub y: Vec<f64>,
    pub z: Vec<f64>,
    pub hub_on_grid: bool,
    pub hub_index: usize,
}

impl Grid {
    pub fn npoints(&self) -> usize {
        self.y.len()
    }
    /// The point index of grid row `iz` (0 = bottom), column `iy` (0 = left looking downwind).
    pub fn index(&self, iz: usize, iy: usize) -> usize {
        iz * self.ny + iy
    }
}

/// NWTC Library `PSF`: the smallest n' >= n whose prime factors are all among the first
/// `nprimes` primes (<= 23).
pub fn psf(n: usize, nprimes: usize) -> usize {
    const P: [usize; 9] = [2, 3, 5, 7, 11, 13, 17, 19, 23];
    let mut m = n.max(1);
    loop {
        let mut r = m;
        for &p in P.iter().take(nprimes.min(9)) {
            while r % p == 0 {
                r /= p;
            }
        }
        if r == 1 {
            return m;
        }
        m += 1;
    }
}

fn unsupported(inp: &TurbSimInput, var: &str, what: &str) -> InputError {
    inp.error(var, format!("{what} is not supported by this generator (IECKAI, IECVKM and NONE with IEC, PL or LOG profiles are)"))
}

impl Params {
    /// Validates the input as TurbSim's `ReadInputFile`/`TS_ValidateInput` do and derives the
    /// run parameters. Features not ported are refused naming their line.
    pub fn from_input(inp: &TurbSimInput) -> Result<Params, InputError> {
        let (mut model, model_name) = spectral_model(inp)?;
        let is_iec = model != SpecModel::None;
        check_outputs_and_grid(inp)?;
        let rotor_diameter = inp.GridWidth.min(inp.GridHeight);
        let (iec_standard, iec_edition, iec_edition_str) = iec_standard(inp, model, is_iec)?;
        let (turbc, per_turb_int) = iec_turbc(inp, is_iec, iec_standard, iec_edition, iec_edition_str)?;
        if turbc.is_none() && is_iec && per_turb_int == 0.0 {
            model = SpecModel::None;
        }
        let (wind_type, vref) = iec_wind_type(inp, is_iec, iec_standard, iec_edition, turbc)?;
        let etmc = inp.ETMc.unwrap_or(2.0);
        if wind_type == WindType::Etm && etmc <= 0.0 {
            return Err(inp.error("ETMc", "the ETM \"c\" parameter must be a positive number".to_string()));
        }
        let ewm = matches!(wind_type, WindType::Ewm1 | WindType::Ewm50);
        let profile = wind_profile(inp, is_iec, model, wind_type)?;
        let (ref_ht, uref, pl_exp, z0) = reference_wind(inp, profile, ewm, vref, iec_standard)?;

        let mut p = Params {
            model,
            model_name,
            iec_standard,
            iec_edition,
            iec_edition_str,
            turbc,
            per_turb_int,
            wind_type,
            vref,
            etmc,
            profile,
            ref_ht,
            uref,
            pl_exp,
            z0,
            uhub: 0.0,
            hub_ht: inp.HubHt,
            rotor_diameter,
            vflow_ang: inp.VFlowAng,
            hflow_ang: inp.HFlowAng,
            scale_iec: inp.ScaleIEC,
            rng: match inp.RandSeed2 {
                RandSeed2::Ranlux => RngKind::Ranlux,
                RandSeed2::Seed(_) => RngKind::Fast("intrinsic"),
                RandSeed2::Rnsnlw => RngKind::Fast("RNSNLW"),
            },
            seed1: inp.RandSeed1,
            seed2: match inp.RandSeed2 {
                RandSeed2::Seed(s) => s,
                _ => 0,
            },
            turb_int15: 0.0,
            sigma_slope: 0.0,
            turb_int: 0.0,
            sigma_iec: [0.0; 3],
            lambda: 0.0,
            lc: 0.0,
            integral_scale: [0.0; 3],
            scmod: [CohMod::None; 3],
            incdec: [0.0; 3],
            incohb: [0.0; 3],
            grid: Grid {
                ny: 0,
                nz: 0,
                dt: 0.0,
                periodic: false,
                analysis_time: 0.0,
                usable_time: 0.0,
                grid_width: 0.0,
                grid_height: 0.0,
                hub_ht: 0.0,
                res_y: 0.0,
                res_z: 0.0,
                zbottom: 0.0,
                num_steps: 0,
                num_out_steps: 0,
                num_freq: 0,
                freq: vec![],
                y: vec![],
                z: vec![],
                hub_on_grid: false,
                hub_index: 0,
            },
        };
        p.uhub = p.velocity(inp.HubHt, p.uref, p.ref_ht);
        if is_iec {
            p.iec_scaling(inp)?;
        }
        p.coherence(inp)?;
        p.grid = Grid::new(inp, p.uhub, rotor_diameter)?;
        Ok(p)
    }

    /// TurbSim's ReadInputFile: the coherence models (SCMod) and decrements (InCDec) of the
    /// file, over the defaults (IEC for u, none for v and w).
    fn coherence(&mut self, inp: &TurbSimInput) -> Result<(), InputError> {
        let p = self;
        // Spatial coherence: IEC for u, none for v and w unless the file says otherwise.
        p.scmod = if p.model == SpecModel::None { [CohMod::None; 3] } else { [CohMod::Iec, CohMod::None, CohMod::None] };
        for k in 0..3 {
            let var = ["SCMod1", "SCMod2", "SCMod3"][k];
            match inp.SCMod[k].as_deref() {
                None => {}
                Some("IEC") => p.scmod[k] = CohMod::Iec,
                Some("NONE") => p.scmod[k] = CohMod::None,
                Some(m @ ("GENERAL" | "API")) => return Err(unsupported(inp, var, &format!("coherence model \"{m}\""))),
                Some(m) => return Err(inp.error(var, format!("unknown coherence model \"{m}\"; valid entries are \"GENERAL\", \"IEC\", \"API\", or \"NONE\""))),
            }
            if let Some((a, b)) = inp.InCDec[k] {
                let var = if inp.layout == crate::input::turbsim::Layout::V150 { ["IncDec1", "IncDec2", "IncDec3"][k] } else { ["InCDec1", "InCDec2", "InCDec3"][k] };
                if !(a > 0.0) {
                    return Err(inp.error(var, "the coherence decrement must be a positive number"));
                }
                p.incdec[k] = a;
                p.incohb[k] = b;
            }
        }
        Ok(())
    }

    /// `CalcIECScalingParams`.
    fn iec_scaling(&mut self, inp: &TurbSimInput) -> Result<(), InputError> {
        let uhub = self.uhub;
        match self.turbc {
            None => {
                self.turb_int = 0.01 * self.per_turb_int;
                self.sigma_iec[0] = self.turb_int * uhub;
            }
            Some(c) => {
                if self.iec_edition == 2 {
                    let (i15, a) = match c {
                        'A' => (0.18, 2.0),
                        'B' => (0.16, 3.0),
                        _ => return Err(inp.error("IECturbc", "invalid IEC turbulence characteristic for edition 2")),
                    };
                    self.turb_int15 = i15;
                    self.sigma_slope = a;
                    self.sigma_iec[0] = i15 * ((15.0 + a * uhub) / (a + 1.0));
                } else {
                    self.turb_int15 = match c {
                        'A' => 0.16,
                        'B' => 0.14,
                        _ => 0.12,
                    };
                    let i15 = self.turb_int15;
                    self.sigma_iec[0] = match self.wind_type {
                        WindType::Ntm => i15 * (0.75 * uhub + 5.6),
                        WindType::Etm => {
                            let c = self.etmc;
                            let vave = 0.2 * self.vref.unwrap_or(0.0);
                            c * i15 * (0.072 * (vave / c + 3.0) * (uhub / c - 4.0) + 10.0)
                        }
                        WindType::Ewm1 | WindType::Ewm50 => 0.11 * uhub,
                    };
                }
                self.turb_int = self.sigma_iec[0] / uhub;
            }
        }
        if self.iec_edition == 2 {
            self.lambda = if self.hub_ht < 30.0 { 0.7 * self.hub_ht } else { 21.0 };
            self.lc = 3.5 * self.lambda;
            self.incdec = [8.8, f64::MAX, f64::MAX];
        } else {
            self.lambda = if self.hub_ht < 60.0 { 0.7 * self.hub_ht } else { 42.0 };
            self.lc = 8.1 * self.lambda;
            self.incdec = [12.0, f64::MAX, f64::MAX];
        }
        self.incohb = [0.12 / self.lc, 0.0, 0.0];
        if self.model == SpecModel::IecVkm {
            self.sigma_iec[1] = self.sigma_iec[0];
            self.sigma_iec[2] = self.sigma_iec[0];
            self.integral_scale = [3.5 * self.lambda; 3];
        } else {
            self.sigma_iec[1] = 0.8 * self.sigma_iec[0];
            self.sigma_iec[2] = 0.5 * self.sigma_iec[0];
            self.integral_scale = [8.1 * self.lambda, 2.7 * self.lambda, 0.66 * self.lambda];
        }
        Ok(())
    }

    /// `getVelocity`/`getVelocityProfile`: the mean wind speed at height `ht` (neutral
    /// stability, z/L = 0, for the IEC models).
    pub fn velocity(&self, ht: f64, u_ref: f64, z_ref: f64) -> f64 {
        match self.wind_type {
            WindType::Ewm50 => return self.vref.unwrap_or(0.0) * (ht / self.hub_ht).powf(self.pl_exp),
            WindType::Ewm1 => return 0.8 * self.vref.unwrap_or(0.0) * (ht / self.hub_ht).powf(self.pl_exp),
            _ => {}
        }
        let log = |ht: f64| {
            if ht > 0.0 && z_ref > 0.0 && (z_ref - self.z0).abs() > 1e-6 * z_ref.abs().max(1e-30) {
                u_ref * (ht / self.z0).ln() / (z_ref / self.z0).ln()
            } else {
                0.0
            }
        };
        match self.profile {
            Profile::Log => log(ht),
            Profile::PowerLaw => {
                if z_ref > 0.0 && ht > 0.0 {
                    u_ref * (ht / z_ref).powf(self.pl_exp)
                } else {
                    0.0
                }
            }
            Profile::Iec => {
                if ht == z_ref {
                    u_ref
                } else if (ht - z_ref).abs() <= 0.5 * self.rotor_diameter {
                    u_ref * (ht / z_ref).powf(self.pl_exp)
                } else {
                    log(ht)
                }
            }
        }
    }

    /// The mean u-component speed at every point (`getVelocityProfile` from the hub speed).
    pub fn mean_profile(&self) -> Vec<f64> {
        self.grid.z.iter().map(|&z| self.velocity(z, self.uhub, self.hub_ht)).collect()
    }
}

/// TurbSim's ReadInputFile: TurbModel (the spectral models ported, others refused by name).
fn spectral_model(inp: &TurbSimInput) -> Result<(SpecModel, &'static str), InputError> {
    Ok(match inp.TurbModel.as_str() {
        "IECKAI" => (SpecModel::IecKai, "IEC Kaimal"),
        "IECVKM" => (SpecModel::IecVkm, "IEC von Karman"),
        "NONE" => (SpecModel::None, "Steady wind components"),
        "SMOOTH" | "WF_UPW" | "WF_07D" | "WF_14D" | "NWTCUP" | "GP_LLJ" | "TIDAL" | "RIVER" | "API" | "MODVKM"
        | "USRVKM" | "USRINP" | "TIMESR" => {
            return Err(unsupported(inp, "TurbModel", &format!("spectral model \"{}\"", inp.TurbModel)))
        }
        other => return Err(inp.error("TurbModel", format!("unknown turbulence model \"{other}\" (TurbSim's are IECKAI, IECVKM, GP_LLJ, NWTCUP, SMOOTH, WF_UPW, WF_07D, WF_14D, TIDAL, RIVER, API, USRINP, TIMESR, NONE)"))),
    })
}

/// TS_ValidateInput: the output switches not ported, and the grid, time and flow-angle checks.
fn check_outputs_and_grid(inp: &TurbSimInput) -> Result<(), InputError> {
    let e = |v: &str, m: &str| inp.error(v, m.to_string());
    for (v, on, what) in [
        ("WrACT", inp.WrACT, "coherent turbulence (.cts) output"),
        ("WrADTWR", inp.WrADTWR, "tower (.twr) output"),
        ("WrBHHTP", inp.WrBHHTP, "binary hub-height turbulence parameters (.bin)"),
        ("WrFHHTP", inp.WrFHHTP, "formatted hub-height turbulence parameters (.dat)"),
    ] {
        if on {
            return Err(inp.error(v, format!("{what} is not supported by this generator; set {v} to False")));
        }
    }
    if !(0..=2).contains(&inp.ScaleIEC) {
        return Err(e("ScaleIEC", "must be 0, 1, or 2"));
    }
    if inp.NumGrid_Z < 2 {
        return Err(e("NumGrid_Z", "the matrix must be >= 2x2"));
    }
    if inp.NumGrid_Y < 2 {
        return Err(e("NumGrid_Y", "the matrix must be >= 2x2"));
    }
    if inp.NumGrid_Z * inp.NumGrid_Y > 250_000 {
        return Err(e("NumGrid_Y", "more than 250000 grid points"));
    }
    if !(inp.TimeStep > 0.0) {
        return Err(e("TimeStep", "the time step must be greater than zero"));
    }
    if !(inp.AnalysisTime > 0.0) {
        return Err(e("AnalysisTime", "the analysis time must be greater than zero"));
    }
    if inp.AnalysisTime / inp.TimeStep > 5.0e7 {
        return Err(e("AnalysisTime", "more than 5e7 time steps"));
    }
    if let Some(u) = inp.UsableTime {
        if !(u > 0.0) {
            return Err(e("UsableTime", "the usable output time must be a number greater than zero or the string \"ALL\""));
        }
    }
    if !(inp.HubHt > 0.0) {
        return Err(e("HubHt", "the hub height must be greater than zero"));
    }
    if 0.5 * inp.GridHeight > inp.HubHt {
        return Err(e("GridHeight", "the hub must be higher than half of the grid height"));
    }
    if !(inp.GridWidth > 0.0) {
        return Err(e("GridWidth", "the grid width must be greater than zero"));
    }
    if !(inp.GridHeight > 0.0) {
        return Err(e("GridHeight", "the grid height must be greater than zero"));
    }
    if inp.VFlowAng.abs() > 45.0 {
        return Err(e("VFlowAng", "the vertical flow angle must not exceed +/- 45 degrees"));
    }
    Ok(())
}

/// ProcessLine_IECstandard: the IEC standard, its edition and the edition's name.
fn iec_standard(inp: &TurbSimInput, model: SpecModel, is_iec: bool) -> Result<(i64, i64, &'static str), InputError> {
    let e = |v: &str, m: &str| inp.error(v, m.to_string());
    let (iec_standard, iec_edition, iec_edition_str) = if is_iec {
        let s = inp.IECstandard.as_str();
        let msg = "must be \"1\", \"2\", or \"3\" with an optional IEC 61400-1 edition number (\"1-ED2\"); the edition must be 2 or 3";
        let (std_s, ed) = match s.find("-ED") {
            Some(k) => {
                let ed: i64 = s[k + 3..].trim().parse().map_err(|_| e("IECstandard", msg))?;
                if !(1..=3).contains(&ed) {
                    return Err(e("IECstandard", msg));
                }
                (&s[..k], Some(ed))
            }
            None => (s, None),
        };
        let std: i64 = std_s.trim().parse().map_err(|_| e("IECstandard", msg))?;
        match (std, ed) {
            (1, None) => (1, if model == SpecModel::IecVkm { 2 } else { 3 }, ""),
            (1, Some(ed)) if ed >= 2 => (1, ed, ""),
            (2, None) => (2, 2, "IEC 61400-2 Ed. 2: 2005"),
            (3, None) if model == SpecModel::IecKai => (3, 3, "IEC 61400-3 Ed. 1: 2006"),
            (3, None) => return Err(e("IECstandard", "the Kaimal model (IECKAI) is the only turbulence model valid for the 61400-3 standard")),
            _ => return Err(e("IECstandard", msg)),
        }
    } else {
        (0, 0, "")
    };
    let iec_edition_str = if iec_standard == 1 {
        ["IEC 61400-1 Ed. 1: 1993", "IEC 61400-1 Ed. 2: 1999", "IEC 61400-1 Ed. 3: 2005"][iec_edition as usize - 1]
    } else {
        iec_edition_str
    };
    Ok((iec_standard, iec_edition, iec_edition_str))
}

/// ProcessLine_IECturbc: the turbulence characteristic (A, B, C) or a percent intensity.
fn iec_turbc(
    inp: &TurbSimInput,
    is_iec: bool,
    iec_standard: i64,
    iec_edition: i64,
    iec_edition_str: &str,
) -> Result<(Option<char>, f64), InputError> {
    let e = |v: &str, m: &str| inp.error(v, m.to_string());
    let v = if is_iec {
        let t = inp.IECturbc.trim();
        if let Some(v) = crate::input::grammar::parse_real(t) {
            (None, v)
        } else {
            let c = match t {
                "A" => 'A',
                "B" | "C" if iec_standard == 2 => {
                    return Err(e("IECturbc", "the IEC 61400-2 turbulence characteristic must be either \"A\" or a real number"))
                }
                "B" => 'B',
                "C" if iec_edition < 3 => {
                    return Err(inp.error("IECturbc", format!("the turbulence characteristic for {iec_edition_str} must be either \"A\", \"B\", or a real number")))
                }
                "C" => 'C',
                _ => return Err(e("IECturbc", "the IEC turbulence characteristic must be either \"A\", \"B\", \"C\", or a real number")),
            };
            (Some(c), 0.0)
        }
    } else {
        (None, 0.0)
    };
    Ok(v)
}

/// ProcessLine_IEC_WindType: NTM, ETM, EWM1, EWM50 with the turbine class's reference speed.
fn iec_wind_type(
    inp: &TurbSimInput,
    is_iec: bool,
    iec_standard: i64,
    iec_edition: i64,
    turbc: Option<char>,
) -> Result<(WindType, Option<f64>), InputError> {
    let e = |v: &str, m: &str| inp.error(v, m.to_string());
    let v = if is_iec {
        let mut w = inp.IEC_WindType.trim();
        let vref = match w.chars().next() {
            Some('1') => Some(50.0),
            Some('2') => Some(42.5),
            Some('3') => Some(37.5),
            _ => None,
        };
        if vref.is_some() {
            w = &w[1..];
        }
        let wt = match w {
            "NTM" => WindType::Ntm,
            "ETM" => WindType::Etm,
            "EWM1" => WindType::Ewm1,
            "EWM50" => WindType::Ewm50,
            _ => return Err(e("IEC_WindType", "valid entries are \"NTM\", \"xETM\", \"xEWM1\", or \"xEWM50\", where x is the wind turbine class (1, 2, or 3)")),
        };
        if wt != WindType::Ntm {
            if iec_edition != 3 || iec_standard == 2 {
                return Err(e("IEC_WindType", "the extreme turbulence and extreme wind speed models are available with the IEC 61400-1 Ed. 3 or 61400-3 scaling only"));
            }
            if vref.is_none() {
                return Err(e("IEC_WindType", "a wind turbine class (1, 2, or 3) must be specified with the extreme turbulence and extreme wind types (i.e. \"1ETM\")"));
            }
            if turbc.is_none() {
                return Err(e("IEC_WindType", "when the turbulence intensity is entered as a percent, the IEC wind type must be \"NTM\""));
            }
        }
        (wt, if wt == WindType::Ntm { None } else { vref })
    } else {
        (WindType::Ntm, None)
    };
    Ok(v)
}

/// TS_ValidateInput: WindProfileType (the default by model; LOG needs NTM).
fn wind_profile(inp: &TurbSimInput, is_iec: bool, model: SpecModel, wind_type: WindType) -> Result<Profile, InputError> {
    let e = |v: &str, m: &str| inp.error(v, m.to_string());
    let v = match inp.WindProfileType.as_deref() {
        None => {
            if is_iec || model == SpecModel::None {
                Profile::Iec
            } else {
                Profile::PowerLaw
            }
        }
        Some("IEC") => Profile::Iec,
        Some("PL") => Profile::PowerLaw,
        Some("LOG") => {
            if wind_type != WindType::Ntm {
                return Err(e("WindProfileType", "the IEC turbulence type must be NTM for the logarithmic wind profile"));
            }
            Profile::Log
        }
        Some(p @ ("JET" | "H2L" | "USR" | "TS" | "API")) => {
            return Err(unsupported(inp, "WindProfileType", &format!("wind profile \"{p}\"")))
        }
        Some(p) => return Err(inp.error("WindProfileType", format!("the wind profile type must be \"JET\", \"LOG\", \"PL\", \"IEC\", \"USR\", \"H2L\", \"TS\", \"API\" or default, found \"{p}\""))),
    };
    Ok(v)
}

/// TS_ValidateInput: the reference height and speed (the hub and Vref under EWM), the
/// power-law exponent and the surface roughness, with their defaults.
fn reference_wind(
    inp: &TurbSimInput,
    profile: Profile,
    ewm: bool,
    vref: Option<f64>,
    iec_standard: i64,
) -> Result<(f64, f64, f64, f64), InputError> {
    let e = |v: &str, m: &str| inp.error(v, m.to_string());
    let (ref_ht, uref) = if ewm {
        (inp.HubHt, vref.unwrap_or(0.0))
    } else {
        let u = inp.URef.ok_or_else(|| e("URef", "URef can be \"default\" for only the \"JET\" WindProfileType"))?;
        (inp.RefHt, u)
    };
    if !(ref_ht > 0.0) {
        return Err(e("RefHt", "the reference height must be greater than zero"));
    }
    if !(uref > 0.0) {
        return Err(e("URef", "the reference wind speed must be greater than zero"));
    }
    let pl_exp = match inp.PLExp {
        Some(p) if matches!(profile, Profile::PowerLaw | Profile::Iec) && !ewm => p,
        _ => {
            if ewm {
                0.11
            } else if iec_standard == 3 {
                0.14
            } else {
                0.2
            }
        }
    };
    let z0 = inp.Z0.unwrap_or(0.03);
    if !(z0 > 0.0) {
        return Err(e("Z0", "the surface roughness length must be a positive number or \"default\""));
    }
    Ok((ref_ht, uref, pl_exp, z0))
}

impl Grid {
    /// `CreateGrid` without user-defined or tower points.
    fn new(inp: &TurbSimInput, uhub: f64, rotor_diameter: f64) -> Result<Grid, InputError> {
        let ny = inp.NumGrid_Y as usize;
        let nz = inp.NumGrid_Z as usize;
        let dt32 = inp.TimeStep as f32;
        let periodic = inp.UsableTime.is_none();
        let analysis = inp.AnalysisTime;
        let usable = inp.UsableTime.unwrap_or(analysis);
        let (num_steps, num_out_steps) = if periodic {
            let n = (analysis as f32 / dt32).ceil() as usize;
            let n2 = (n.max(1) - 1) / 2 + 1;
            let n = 2 * psf(n2, 9);
            (n, n)
        } else {
            let nout = ((usable as f32 + inp.GridWidth as f32 / uhub as f32) / dt32).ceil() as usize;
            let n = ((analysis as f32 / dt32).ceil() as usize).max(nout);
            let n2 = (n.max(1) - 1) / 2 + 1;
            (2 * psf(n2, 9), nout)
        };
        let num_freq = num_steps / 2;
        let delf = 1.0 / (num_steps as f64 * dt32 as f64);
        let freq: Vec<f64> = (1..=num_freq).map(|i| i as f64 * delf).collect();
        let res_y = inp.GridWidth / (ny - 1) as f64;
        let res_z = inp.GridHeight / (nz - 1) as f64;
        let zbottom = inp.HubHt + 0.5 * rotor_diameter - res_z * (nz - 1) as f64;
        if zbottom <= 0.0 {
            return Err(inp.error("GridHeight", format!("the lowest grid point ({zbottom} m) must be above the ground")));
        }
        let tol = 1.0e-4;
        let (hub_on_grid, hub_iz) = if ny % 2 == 0 {
            (false, 0)
        } else {
            let iz = (tol + (inp.HubHt - zbottom) / res_z) as usize;
            ((iz as f64 * res_z + zbottom - inp.HubHt).abs() <= tol, iz)
        };
        let mut y = Vec::with_capacity(ny * nz + 1);
        let mut z = Vec::with_capacity(ny * nz + 1);
        for iz in 0..nz {
            for iy in 0..ny {
                y.push(-0.5 * inp.GridWidth + res_y * iy as f64);
                z.push(zbottom + res_z * iz as f64);
            }
        }
        let hub_index = if hub_on_grid {
            hub_iz * ny + (ny + 1) / 2 - 1
        } else {
            y.push(0.0);
            z.push(inp.HubHt);
            ny * nz
        };
        Ok(Grid {
            ny,
            nz,
            dt: inp.TimeStep,
            periodic,
            analysis_time: analysis,
            usable_time: usable,
            grid_width: inp.GridWidth,
            grid_height: inp.GridHeight,
            hub_ht: inp.HubHt,
            res_y,
            res_z,
            zbottom,
            num_steps,
            num_out_steps,
            num_freq,
            freq,
            y,
            z,
            hub_on_grid,
            hub_index,
        })
    }
}
