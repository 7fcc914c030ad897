//! Readers for the legacy FAST 6.x/7 and AeroDyn 12.x/13 input files.
//!
//! Every reader takes a path, returns a typed struct holding every variable of its file kind
//! (units converted where FAST converts them, documented per field) or an [`InputError`]
//! naming the file, line and variable. Readers know nothing of simulation.
//!
//! [`InputError`]: crate::error::InputError

pub mod grammar;
pub mod paths;
