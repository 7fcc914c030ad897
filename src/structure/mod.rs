//! FAST v7 structural dynamics by Kane's method: coordinate systems (SetCoordSy), kinematics,
//! the mass matrix and forcing vector (RtHS), the Gauss solve and the integrator (Solver).
//!
//! [`params::StructParams`] holds the parameters under their FAST_Mods names; [`eom`] the
//! states, inputs and outputs and the one evaluation of the equations of motion,
//! [`eom::eval`]; [`rths::RtHS`] is its reusable workspace; [`solver::Integrator`] is FAST's
//! fourth-order Runge-Kutta start-up followed by the Adams-Bashforth-Moulton
//! predictor-corrector, which keeps the history of the continuous states.

pub mod coords;
pub mod eom;
pub mod from_model;
pub mod params;
pub mod rths;
pub mod solver;

pub use coords::{smll_rot_trans, CoordSys, V3};
pub use params::{DofIndex, Dofs, StructParams, MAXBL, MAXDOF};
pub use eom::{eval, motions, rths_call, ContStates, Inputs, OtherStates};
pub use rths::{Forcing, Loads, NoForcing, Outputs, RtHS, StructInputs};
pub use solver::Integrator;

/// Whether the CPU has AVX2 and FMA (no FAST counterpart: FAST is compiled for one CPU). The
/// hot stages (RtHS's kinematics and assembly, AD_CalculateLoads) then run a copy of
/// themselves compiled for those instructions: the same IEEE operations in the same order
/// (Rust never contracts a multiply and an add into an FMA), so the same bits, in fewer
/// instructions (three-operand forms, wider moves).
#[inline]
pub fn avx2_fma() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}
