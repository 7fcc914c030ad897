//! FAST fst file reader.
