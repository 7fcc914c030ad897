//! FAST platform file reader.
