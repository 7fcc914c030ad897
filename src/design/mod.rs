//! Rotor design tools of Larwood (2009), section 4.3.1: the scaled, swept Curve1500 derived
//! from a baseline deck, the steady performance surfaces WT_Perf gave the dissertation, and the
//! controller constants derived from them.
//!
//! | module | what |
//! |---|---|
//! | [`betz`] | Betz-optimum chord and inflow angle (Gasch and Twele), the airfoil's maximum L/D |
//! | [`scaling`] | the stretched blade by the dissertation's recipe, and its deck (CurveFEM modes) |
//! | [`perf`] | steady BEM Cp, Ct, Cq surfaces over tip-speed ratio and pitch (ROSCO's text layout) |
//! | [`controller`] | simple variable-speed law (VS_Rgn2K, region 2½, rated torque) and the pitch-gain rule |

pub mod betz;
pub mod controller;
pub mod perf;
pub mod scaling;
pub mod scaled_deck;
