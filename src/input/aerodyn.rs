//! AeroDyn 12.x/13 primary input file reader.
