//! Outputs: the FAST v7 channel catalogue, Fortran edit-descriptor formatting, the `.out`
//! writer and reader, and the summary files.
pub mod summary;
