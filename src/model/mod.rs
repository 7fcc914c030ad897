//! The validated turbine model built from the decks: FAST's parameter set-up (SetParameters,
//! InterpBld/InterpTwr, Coeff: generalized masses, stiffnesses and natural frequencies).
