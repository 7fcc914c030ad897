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

/// What InflowWind's GetWindType decides from a wind file name.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindFileKind {
    HubHeight,
    /// Bladed-style full field; the `.wnd` and `.sum` files share the root.
    BladedFullField,
    TurbSim,
    /// Coherent-turbulence (`.ctp`), four-dimensional (`.fdp`) or user wind: not supported.
    Other,
}

/// GetWindType: the kind of wind file and the file name to open. A name without a period is a
/// Bladed full-field root (".wnd" appended); ".wnd" is full field when a ".sum" with the same root
/// exists (`sum_exists` answers that), hub-height otherwise; ".bts" is TurbSim; ".ctp"/".fdp"
/// are other kinds; anything else is read as hub-height.
pub fn wind_file_kind(name: &str, sum_exists: impl Fn(&str) -> bool) -> (WindFileKind, String) {
    let upper = name.to_ascii_uppercase();
    if upper.len() >= 8 && &upper[..8] == "USERWIND" && upper.trim_end().len() == 8 {
        return (WindFileKind::Other, name.to_string());
    }
    match name.rfind('.') {
        None => (WindFileKind::BladedFullField, format!("{name}.wnd")),
        Some(ind) => {
            let ext: String = name[ind + 1..].chars().take(3).collect::<String>().to_ascii_uppercase();
            let kind = match ext.as_str() {
                "WND" => {
                    if sum_exists(&format!("{}sum", &name[..ind + 1])) {
                        WindFileKind::BladedFullField
                    } else {
                        WindFileKind::HubHeight
                    }
                }
                "BTS" => WindFileKind::TurbSim,
                "CTP" | "FDP" => WindFileKind::Other,
                _ => WindFileKind::HubHeight,
            };
            (kind, name.to_string())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_kinds() {
        let no = |_: &str| false;
        let yes = |_: &str| true;
        assert_eq!(wind_file_kind("Wind/AWT27/42m_12mps", no).0, WindFileKind::BladedFullField);
        assert_eq!(wind_file_kind("Wind/AWT27/42m_12mps", no).1, "Wind/AWT27/42m_12mps.wnd");
        assert_eq!(wind_file_kind("a/NoShr_12.wnd", no).0, WindFileKind::HubHeight);
        assert_eq!(wind_file_kind("a/b.wnd", yes).0, WindFileKind::BladedFullField);
        assert_eq!(wind_file_kind("a/b.bts", no).0, WindFileKind::TurbSim);
        assert_eq!(wind_file_kind("a/b.WND", no).0, WindFileKind::HubHeight);
        assert_eq!(wind_file_kind("a/b.ctp", no).0, WindFileKind::Other);
    }
}
