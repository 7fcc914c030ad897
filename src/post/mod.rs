//! Post-processing: output comparison, statistics, rainflow counting and damage-equivalent
//! loads, annual energy production, parametric studies.

pub mod compare;
