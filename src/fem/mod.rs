//! CurveFEM (Larwood 2009, chapter 2 and appendices A-B): finite-element modes of rotating,
//! tapered, twisted, curved blades.
//!
//! | submodule | contents |
//! |---|---|
//! | [`elements`] | element matrices of appendix A, derived from eqs. 2.24-2.31 and 3.11-3.12 |
//! | [`geometry`] | nodes, elements, [Λ1]/[Λ2] of section 2.2.1, pitch/precone rotation vector |
//! | [`assembly`] | global matrices in the pitched j system, axial force, load vectors |
//! | [`solve`] | static deflection (eq. 2.38), real eigenproblem (eq. 2.63), Meirovitch 2n form (eqs. 2.60-2.62) |
//! | [`subspace`] | the lowest modes of large banded models: subspace iteration with a Sturm check |
//! | [`classify`] | strain-energy classification and CurveFAST normalisation of modes |

pub mod elements;
pub mod geometry;
pub mod assembly;
pub mod solve;
pub mod subspace;
pub mod classify;

pub use classify::{modes, Mode, ModeKind};
pub use elements::Section;
pub use geometry::{rotation_vector, Element, Model, Node};
pub use solve::Formulation;
pub mod blade;
pub mod fit;
pub mod ext;
pub mod io;

/// AeroDyn's analysis nodes (RNodes from the rotor apex, DRNodes) for the FE nodes of
/// table 2.1, read with the AeroDyn reader.
pub fn aerodyn_elements(path: &std::path::Path) -> crate::Result<(Vec<f64>, Vec<f64>)> {
    let ad = crate::input::aerodyn::AeroDynInput::read(path)?;
    Ok((ad.elements.iter().map(|e| e.RNodes).collect(), ad.elements.iter().map(|e| e.DRNodes).collect()))
}

/// AeroDyn's RNodes (distance of each analysis node from the rotor apex).
pub fn aerodyn_nodes(path: &std::path::Path) -> crate::Result<Vec<f64>> {
    Ok(aerodyn_elements(path)?.0)
}
