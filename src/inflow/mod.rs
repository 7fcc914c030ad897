//! Wind inflow as AeroDyn 13's InflowWind evaluates it: hub-height (`.wnd`) files and full-field
//! grids (Bladed-style `.wnd` + `.sum`, TurbSim `.bts`), in AeroDyn's coordinates (x downwind,
//! y to the left looking downwind, z up from the nominal tower base).
//!
//! [`Wind::velocity`] is InflowWind's WindInf_GetVelocity for any point; [`Wind::disk_velocity`]
//! and [`Wind::dynin_check_mean`] are the two "ADhack" helpers AeroDyn's DiskVel and AD_Init use.

pub mod ff;
pub mod hh;

pub use ff::FullField;
pub use hh::HubHeight;

use std::fmt;

/// Why the wind could not be evaluated (InflowWind's error returns; FAST aborts on them).
#[derive(Debug, Clone, PartialEq)]
pub enum WindError {
    /// The full-field time series is exhausted (FFWind "wind array was exhausted").
    Exhausted { time: f64, shifted_time: f64 },
    /// A point outside the full-field grid ("FF wind array boundaries violated").
    OutsideGrid { position: [f64; 3], reason: String },
}

impl fmt::Display for WindError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WindError::Exhausted { time, shifted_time } => write!(
                f,
                "FF wind array was exhausted at {time} seconds (trying to access data at {shifted_time} seconds)"
            ),
            WindError::OutsideGrid { position, reason } => write!(
                f,
                "FF wind array boundaries violated at (x, y, z) = ({:.4}, {:.4}, {:.4}) m: {reason}",
                position[0], position[1], position[2]
            ),
        }
    }
}

impl std::error::Error for WindError {}

impl From<WindError> for crate::Error {
    fn from(e: WindError) -> Self {
        crate::Error::Sim(crate::SimError { time: f64::NAN, dof: "wind inflow".into(), reason: e.to_string() })
    }
}

/// The wind field AeroDyn reads (WindInf_Init picks the kind from the file name).
#[derive(Debug, Clone, PartialEq)]
pub enum Wind {
    HubHeight(HubHeight),
    FullField(FullField),
}

impl Wind {
    /// Undisturbed wind velocity (U, V, W) at `position` and `time` (WindInf_GetVelocity).
    #[inline]
    pub fn velocity(&self, time: f64, position: &[f64; 3]) -> Result<[f64; 3], WindError> {
        match self {
            Wind::HubHeight(h) => Ok(h.velocity(time, position)),
            Wind::FullField(f) => f.velocity(time, position),
        }
    }

    /// The time-dependent part of [`Wind::velocity`] evaluated once, for many points at one
    /// time (AeroDyn's element loop).
    #[inline]
    pub fn at_time(&self, time: f64) -> WindAtTime {
        match self {
            Wind::HubHeight(h) => WindAtTime { time, hh: Some(h.at_time(time)) },
            Wind::FullField(_) => WindAtTime { time, hh: None },
        }
    }

    /// [`Wind::velocity`] at the time `t` was made for (identical values).
    #[inline]
    pub fn velocity_at(&self, t: &WindAtTime, position: &[f64; 3]) -> Result<[f64; 3], WindError> {
        match (self, &t.hh) {
            (Wind::HubHeight(h), Some(s)) => Ok(s.velocity(h, position)),
            _ => self.velocity(t.time, position),
        }
    }

    /// The rotor-disk "average" velocity of DiskVel (WindInf_ADhack_diskVel): for hub-height wind
    /// the interpolated speed, direction and vertical speed without shear or gust; for full-field
    /// wind (MeanFFWS, 0, 0).
    pub fn disk_velocity(&self, time: f64) -> [f64; 3] {
        match self {
            Wind::HubHeight(h) => h.disk_velocity(time),
            Wind::FullField(f) => [f.mean_ws, 0.0, 0.0],
        }
    }

    /// The mean wind speed AD_Init compares with the DYNIN threshold (WindInf_ADhack_DIcheck):
    /// hub-height files return 50 m/s so that they always pass, full-field files their MeanFFWS.
    pub fn dynin_check_mean(&self) -> f64 {
        match self {
            Wind::HubHeight(_) => 50.0,
            Wind::FullField(f) => f.mean_ws,
        }
    }
}

/// See [`Wind::at_time`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WindAtTime {
    pub time: f64,
    /// Hub-height parameters at `time` (None for full-field wind).
    pub hh: Option<hh::HhAtTime>,
}

impl Wind {
    /// WindInf_LinearizePerturbation: perturb the hub-height parameters (V, Delta, VZ, HShr,
    /// VShr, VLinShr, VGust) for linearization; full-field wind cannot be linearized.
    pub fn set_linearize_perturbation(&mut self, dels: [f64; 7]) -> crate::Result<()> {
        match self {
            Wind::HubHeight(h) => {
                h.linearize = Some(dels);
                Ok(())
            }
            Wind::FullField(_) => Err(crate::Error::Unsupported(
                "linearization needs hub-height wind; full-field wind cannot be perturbed".into(),
            )),
        }
    }

    /// The wind as InflowWind holds it after WindInf_Init, from the file the readers loaded.
    /// The hub-height reference height and width are placeholders until AD_Init sets them
    /// (HH and 2R).
    pub fn from_data(data: crate::input::ff_wind::WindData) -> crate::Result<Wind> {
        use crate::input::ff_wind::WindData;
        match data {
            WindData::HubHeight(h) => Ok(Wind::HubHeight(HubHeight::from_reader(h))),
            WindData::FullField(f) => FullField::from_reader(f).map(Wind::FullField),
        }
    }

    /// Reads the wind file of `kind` (see [`crate::input::ff_wind::wind_kind`]).
    pub fn read(kind: &crate::input::ff_wind::WindFileKind) -> crate::Result<Wind> {
        Wind::from_data(crate::input::ff_wind::read_wind(kind)?)
    }
}

