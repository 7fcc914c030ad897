//! AeroDyn 12.x/13 aerodynamics: blade-element momentum with tip/hub loss, generalized dynamic
//! wake, Beddoes-Leishman dynamic stall, tower shadow, and the `.opt`/`.elm` outputs.
//!
//! The glue calls [`AeroDyn::calculate_loads`] once per structural evaluation with the element
//! markers in AeroDyn's coordinates (see [`types`]); loads are recomputed every DTAero and held
//! in between, as AD_CalculateLoads does.

pub mod types;
pub mod params;
pub mod airfoil;

pub use params::AeroParams;
pub use types::{from_fast, orientation_from_fast, position_from_fast, AeroConfig, AeroLoads, AeroMarkers, Load, Marker};
pub mod bem;
pub mod beddoes;
pub mod fastexp;
pub mod dynin;
pub mod tower;
pub mod aerodyn;
pub mod rigid;
pub mod output;
pub mod bench;
pub mod sweep;

pub use aerodyn::{calculate_loads, AeroDerived, AeroDyn, AeroInputs, AeroOtherStates, AeroOutputs, AeroStates, AeroWorkspace, ElementOutput, RotorState};

#[cfg(test)]
mod tests;
