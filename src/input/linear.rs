//! FAST linear file reader.
