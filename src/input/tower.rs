//! FAST tower file reader.
