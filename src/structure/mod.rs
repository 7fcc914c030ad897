//! FAST v7 structural dynamics by Kane's method: coordinate systems (SetCoordSy), kinematics,
//! the mass matrix and forcing vector (RtHS), the Gauss solve and the integrator (Solver).
//!
//! [`params::StructParams`] holds the parameters under their FAST_Mods names; [`rths::RtHS`]
//! is the reusable workspace of one right-hand-side evaluation; [`solver::Integrator`] is
//! FAST's fourth-order Runge-Kutta start-up followed by the Adams-Bashforth-Moulton
//! predictor-corrector.

pub mod coords;
pub mod from_model;
pub mod params;
pub mod rths;
pub mod solver;

pub use coords::{smll_rot_trans, CoordSys, V3};
pub use params::{DofIndex, Dofs, StructParams, MAXBL, MAXDOF};
pub use rths::{Forcing, Loads, NoForcing, RtHS, StructInputs};
pub use solver::Integrator;
