//! The channel catalogue moved to [`crate::channels`], a leaf module that the readers (OutList
//! validation) and the writers share; this re-export keeps the old path working.

pub use crate::channels::*;
