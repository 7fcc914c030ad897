//! CurveFEM (Larwood 2009, chapter 2 and appendices A-B): finite-element modes of rotating,
//! tapered, twisted, curved blades.
//!
//! | submodule | contents |
//! |---|---|
//! | [`elements`] | element matrices of appendix A, derived from eqs. 2.24-2.31 and 3.11-3.12 |
//! | [`geometry`] | nodes, elements, [Λ1]/[Λ2] of section 2.2.1, pitch/precone rotation vector |
//! | [`assembly`] | global matrices in the pitched j system, axial force, load vectors |
//! | [`solve`] | static deflection (eq. 2.38), real eigenproblem (eq. 2.63), Meirovitch 2n form (eqs. 2.60-2.62) |
//! | [`classify`] | strain-energy classification and CurveFAST normalisation of modes |

pub mod elements;
pub mod geometry;
pub mod assembly;
pub mod solve;
pub mod classify;

pub use classify::{modes, Mode, ModeKind};
pub use elements::Section;
pub use geometry::{rotation_vector, Element, Model, Node};
pub use solve::Formulation;
pub mod blade;
pub mod fit;
pub mod ext;
pub mod io;

/// AeroDyn's analysis-node radii (RNodes, from the rotor apex) for the FE nodes of table 2.1.
pub fn aerodyn_nodes(path: &std::path::Path) -> crate::Result<Vec<f64>> {
    Err(crate::Error::Unsupported(format!(
        "NElem = 0 needs the AeroDyn reader (crate::input::aerodyn) to read RNodes from {}; use NElem > 0",
        path.display()
    )))
}
