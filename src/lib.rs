//! CurveFAST: a Rust port of NREL's FAST v7 aeroelastic simulator with AeroDyn 12/13
//! aerodynamics, extended for swept and curved blades (CurveFAST), and the CurveFEM blade
//! finite-element modal code (Larwood 2009).
//!
//! The modules follow the physics pipeline; data flows forward through plain typed structs:
//!
//! | module | responsibility |
//! |---|---|
//! | [`channels`] | FAST's output-channel catalogue and OutList resolution (a leaf: readers and writers share it) |
//! | [`input`] | one reader per legacy file kind, on the shared FAST line grammar; knows nothing of simulation |
//! | [`model`] | the validated turbine built from the decks (FAST's SetParameters / Coeff) |
//! | [`inflow`] | wind: hub-height files, full-field Bladed and TurbSim fields |
//! | [`aero`] | AeroDyn: BEM, dynamic inflow, Beddoes-Leishman, tower shadow, tip brakes |
//! | [`structure`] | coordinate systems, kinematics, RtHS, mode shapes, the integrator |
//! | [`control`] | pitch, yaw, generator and torque controllers, brakes |
//! | [`output`] | CalcOuts, `.out` / `.fsm` writers and readers, Fortran formats |
//! | [`sim`] | the glue that owns time stepping and calls the others in order |
//! | [`fem`] | CurveFEM: rotating, tapered, twisted, curved beam elements and their modes |
//! | [`post`] | compare, statistics, rainflow/DEL, AEP, plots |
//! | [`study`] | parametric design studies: study files, case decks, runs, summaries, Slurm scripts |
//! | [`design`] | the scaled swept rotor of section 4.3.1 (Betz planform), steady Cp/Ct/Cq surfaces, controller constants |
//!
//! Structure and aero never call each other: the glue in [`sim`] passes kinematics one way and
//! loads the other. No module below the binaries parses command lines or prints to stdout.

pub mod error;
pub mod consts;
pub mod counters;
pub mod channels;
pub mod input;
pub mod model;
pub mod inflow;
pub mod aero;
pub mod structure;
pub mod control;
pub mod output;
pub mod sim;
pub mod fem;
pub mod post;
pub mod study;
pub mod design;
pub mod turbsim;
pub mod lin;
pub mod shared_data;

pub use error::{Error, InputError, Result, SimError};

/// The program name and version written into output headers.
pub const PROGRAM_NAME: &str = "CurveFAST";
pub const PROGRAM_VERSION: &str = env!("CARGO_PKG_VERSION");
