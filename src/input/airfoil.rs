//! AeroDyn airfoil file reader.
