//! FAST blade file reader.
