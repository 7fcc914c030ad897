//! Rigid-rotor kinematics in AeroDyn's convention, for tests, benchmarks and stand-alone
//! aerodynamic runs: a rotor turning at constant speed about a horizontal shaft along +x (no yaw,
//! no tilt), blades coned by `precone` (positive downwind) and pitched by `pitch`. This is what
//! FAST's RtHS hands AeroDyn for a turbine with every structural DOF off.

use super::params::ElementDef;
use super::types::{AeroConfig, AeroMarkers, Marker};
use nalgebra::{Matrix3, Vector3};

/// A rigid rotor.
#[derive(Debug, Clone, PartialEq)]
pub struct RigidRotor {
    pub num_blades: usize,
    /// Precone (rad), positive tips downwind.
    pub precone: f64,
    pub hub_rad: f64,
    pub tip_rad: f64,
    /// Rotor apex (hub) position in AeroDyn coordinates (x negative upwind of the tower).
    pub hub_position: Vector3<f64>,
    /// Rotor speed (rad/s), positive clockwise looking downwind.
    pub rot_speed: f64,
    /// Blade pitch (rad) per blade.
    pub pitch: Vec<f64>,
}

fn rows(r0: Vector3<f64>, r1: Vector3<f64>, r2: Vector3<f64>) -> Matrix3<f64> {
    Matrix3::new(r0[0], r0[1], r0[2], r1[0], r1[1], r1[2], r2[0], r2[1], r2[2])
}

impl RigidRotor {
    /// The AD_Init configuration (FAST_IO.f90 sets it with the hub at the origin).
    pub fn config(&self) -> AeroConfig {
        AeroConfig::fast_initial(&vec![self.precone; self.num_blades], self.hub_rad, self.tip_rad)
    }

    /// Markers sized for `elements`, for use with [`RigidRotor::fill_markers`].
    pub fn new_markers(&self, nelm: usize) -> AeroMarkers {
        AeroMarkers::new(self.num_blades, nelm)
    }

    /// Fills `m` for blade-1 azimuth `azimuth` (rad, FAST's: 0 with blade 1 up, increasing
    /// clockwise looking downwind). Allocation-free.
    pub fn fill_markers(&self, azimuth: f64, elements: &[ElementDef], m: &mut AeroMarkers) {
        let x = Vector3::new(1.0, 0.0, 0.0);
        let (s, c) = azimuth.sin_cos();
        m.hub = Marker {
            position: self.hub_position,
            orientation: rows(x, Vector3::new(0.0, c, s), Vector3::new(0.0, -s, c)),
            translation_vel: Vector3::zeros(),
            rotation_vel: self.rot_speed * x,
        };
        m.rotor_furl = Marker { position: self.hub_position, ..Default::default() };
        m.nacelle = Marker { position: Vector3::new(0.0, 0.0, self.hub_position[2]), ..Default::default() };
        m.tower = Marker::default();
        let (sp, cp) = self.precone.sin_cos();
        let omega = self.rot_speed * x;
        for k in 0..self.num_blades {
            let th = azimuth + 2.0 * std::f64::consts::PI * k as f64 / self.num_blades as f64;
            let (st, ct) = th.sin_cos();
            let span0 = Vector3::new(0.0, -st, ct);
            let r2 = cp * span0 + sp * x;
            let r0 = cp * x - sp * span0;
            let r1 = r2.cross(&r0);
            m.blade_root[k] = Marker {
                position: self.hub_position + self.hub_rad * r2,
                orientation: rows(r0, r1, r2),
                translation_vel: omega.cross(&(self.hub_rad * r2)),
                rotation_vel: omega,
            };
            for (j, e) in elements.iter().enumerate() {
                let p = self.pitch[k] + e.twist;
                let (spp, cpp) = p.sin_cos();
                let e0 = cpp * r0 - spp * r1;
                let e1 = spp * r0 + cpp * r1;
                let arm = e.relm * r2;
                m.blade[k][j] = Marker {
                    position: self.hub_position + arm,
                    orientation: rows(e0, e1, r2),
                    translation_vel: omega.cross(&arm),
                    rotation_vel: omega,
                };
            }
        }
    }

    /// Rotor torque and thrust (N·m, N) from loads per unit length on `elements`: the sum over
    /// elements of r x F about the shaft and F along it.
    pub fn torque_thrust(&self, loads: &super::AeroLoads, m: &AeroMarkers, elements: &[ElementDef]) -> (f64, f64) {
        let x = Vector3::new(1.0, 0.0, 0.0);
        let (mut q, mut t) = (0.0, 0.0);
        for k in 0..self.num_blades {
            for (j, e) in elements.iter().enumerate() {
                let mk = &m.blade[k][j];
                let l = &loads.blade[k][j];
                let f = (l.force[0] * mk.axis(0) + l.force[1] * mk.axis(1)) * e.dr;
                let arm = mk.position - self.hub_position;
                q += arm.cross(&f).dot(&x);
                t += f.dot(&x);
            }
        }
        (q, t)
    }
}
