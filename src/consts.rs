//! Unit conversions shared by every module (FAST's NWTC_Library `D2R`, `R2D`, `RPM2RPS`,
//! `RPS2RPM`), defined once in double precision.

use std::f64::consts::PI;

/// Degrees to radians.
pub const D2R: f64 = PI / 180.0;
/// Radians to degrees.
pub const R2D: f64 = 180.0 / PI;
/// Revolutions per minute to radians per second.
pub const RPM2RPS: f64 = PI / 30.0;
/// Radians per second to revolutions per minute.
pub const RPS2RPM: f64 = 30.0 / PI;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_are_the_expressions_the_modules_used() {
        // bit for bit what each module wrote before these were shared
        assert_eq!(RPS2RPM, 60.0 / std::f64::consts::TAU);
        assert_eq!(D2R, PI / 180.0);
        assert_eq!(45.0f64.to_radians(), 45.0 * D2R);
        assert_eq!(RPM2RPS * RPS2RPM, 1.0);
    }
}
