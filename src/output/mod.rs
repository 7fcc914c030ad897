//! Outputs: the FAST v7 channel catalogue, Fortran edit-descriptor formatting, the `.out` file
//! writer and reader, and the summary files.

pub mod channels;
pub mod fortran_fmt;
pub mod out_file;
pub mod outb;
pub mod guard;
pub mod summary;
pub mod calcouts;
