//! Post-processing: output comparison, statistics, rainflow counting and damage-equivalent
//! loads, annual energy production, parametric studies.

pub mod aep;
pub mod compare;
pub mod fatigue;
pub mod flutter;
pub mod rainflow;
pub mod stats;
pub mod crunch;
pub mod plot;
pub mod tolerance;
pub mod spectra;
