//! The CertTest score of a linearization: the project's MBC3 eigenanalysis against the natural
//! frequencies FAST's CertTest reference lists (`Test14.eig`, the `ans =` column that
//! NREL's Eigenanalysis.m printed after mbc3), mode by mode in frequency order.

use std::path::Path;

use serde::Serialize;

use super::mbc::Eigen;
use crate::error::InputError;

/// The relative frequency tolerance of issue #15 (0.5%).
pub const FREQ_TOLERANCE: f64 = 0.005;

/// Reads the frequencies (Hz) of an Eigenanalysis.m transcript: the numbers after `ans =`.
pub fn read_eig_reference(path: &Path) -> crate::Result<Vec<f64>> {
    let bytes = std::fs::read(path).map_err(|e| crate::Error::io(path, e))?;
    let text = String::from_utf8_lossy(&bytes);
    let Some(at) = text.find("ans =") else {
        return Err(InputError::invalid(path, None, "ans =", "no `ans =` column of natural frequencies (an Eigenanalysis.m transcript)".to_string()).into());
    };
    // The line of `ans =` (1-based); the frequencies follow on the lines after it.
    let line0 = text[..at].lines().count() + 1;
    let mut f = Vec::new();
    for (k, w) in text[at + 5..].lines().enumerate() {
        let w = w.trim();
        if w.is_empty() {
            if f.is_empty() {
                continue;
            }
            break;
        }
        match w.parse::<f64>() {
            Ok(v) if v.is_finite() && v > 0.0 => f.push(v),
            _ => return Err(InputError::invalid(path, Some(line0 + k), "ans", format!("expected a natural frequency (Hz), found \"{w}\"")).into()),
        }
    }
    if f.is_empty() {
        return Err(InputError::invalid(path, Some(line0), "ans", "no frequency follows `ans =`".to_string()).into());
    }
    Ok(f)
}

/// The worst relative frequency error and where.
#[derive(Debug, Clone, Serialize)]
pub struct FreqScore {
    /// |ours - reference| / reference of the worst mode.
    pub worst: f64,
    /// That mode: 1-based, in frequency order, with the project's name for it.
    pub mode: usize,
    pub mode_name: String,
    pub ours_hz: f64,
    pub reference_hz: f64,
    pub modes: usize,
    pub pass: bool,
}

/// Scores `ours` against the reference frequencies (both in frequency order), pass at
/// `tolerance`; a different number of modes is an error.
pub fn score_frequencies(ours: &Eigen, reference: &[f64], tolerance: f64) -> Result<FreqScore, String> {
    if ours.modes.len() != reference.len() {
        return Err(format!("{} modes, the reference lists {}", ours.modes.len(), reference.len()));
    }
    let mut s = FreqScore { worst: -1.0, mode: 0, mode_name: String::new(), ours_hz: 0.0, reference_hz: 0.0, modes: reference.len(), pass: false };
    for (i, (m, &f)) in ours.modes.iter().zip(reference).enumerate() {
        let e = (m.natural_hz - f).abs() / f;
        if !(e <= s.worst) {
            (s.worst, s.mode, s.mode_name, s.ours_hz, s.reference_hz) = (e, i + 1, m.name.clone(), m.natural_hz, f);
        }
    }
    s.pass = s.worst <= tolerance;
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lin::mbc::Mode;

    fn eigen(f: &[f64]) -> Eigen {
        let modes = f.iter().map(|&h| Mode { natural_hz: h, damped_hz: h, damping_ratio: 0.0, name: format!("m{h}"), participation: 1.0, shape: Vec::new(), shape_c: Vec::new() }).collect();
        Eigen { states: 2 * f.len(), azimuth_steps: 1, rot_speed: 0.0, coordinates: Vec::new(), modes }
    }

    #[test]
    fn worst_mode_and_tolerance() {
        let s = score_frequencies(&eigen(&[1.0, 2.006, 3.0]), &[1.0, 2.0, 3.0], FREQ_TOLERANCE).unwrap();
        assert_eq!((s.mode, s.mode_name.as_str()), (2, "m2.006"));
        assert!((s.worst - 0.003).abs() < 1e-12 && s.pass);
        let s = score_frequencies(&eigen(&[1.0, 2.0, 3.02]), &[1.0, 2.0, 3.0], FREQ_TOLERANCE).unwrap();
        assert!(!s.pass && s.mode == 3);
        assert!(score_frequencies(&eigen(&[1.0]), &[1.0, 2.0], FREQ_TOLERANCE).is_err());
    }

    #[test]
    fn reads_the_certtest_transcript() {
        let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("regression/fast-v7.00.01a/Test14.eig");
        let f = read_eig_reference(&p).unwrap();
        assert_eq!(f.len(), 14);
        assert_eq!((f[0], f[13]), (0.40936, 18.458));
    }
}
