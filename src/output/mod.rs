//! Outputs: the FAST v7 channel catalogue, Fortran edit-descriptor formatting, the `.out` file
//! writer and reader, and the summary files.
//!
//! * [`channels`]: every FAST v7 output channel ([`channels::Channel`], FAST's `AllOuts` index),
//!   names, aliases, units, ChckOutLst's invalid-channel rules and OutList resolution;
//! * [`fortran_fmt`]: `ES10.3E2`-style edit descriptors written as Intel Fortran writes them;
//! * [`out_file`]: the `.out` writer (WrOutHdr/WrOutput layout) and reader.

pub mod channels;
pub mod fortran_fmt;
pub mod out_file;
