//! Readers for the legacy FAST 6.x/7 and AeroDyn 12.x/13 input files.
//!
//! Every reader takes a path, returns a typed struct holding every variable of its file kind
//! (units converted where FAST converts them, documented per field) or an [`InputError`]
//! naming the file, line and variable. Readers know nothing of simulation.
//!
//! [`InputError`]: crate::error::InputError

pub mod grammar;
pub mod paths;

// FAST-side files.
pub mod fst;
pub mod tower;
pub mod blade;
pub mod furl;
pub mod platform;
pub mod linear;
/// The whole deck: the primary file and every file it names.
pub mod deck;

// AeroDyn-side files.
pub mod aerodyn;
pub mod airfoil;
pub mod hh_wind;
pub mod ff_wind;
// TurbSim (turbulence generator) input files.
pub mod turbsim;

// Controller input files read by FAST v7's user routines.
pub mod pitch_ipt;
pub mod spd_trq;
