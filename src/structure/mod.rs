//! FAST v7 structural dynamics by Kane's method: coordinate systems (SetCoordSy), kinematics,
//! the mass matrix and forcing vector (RtHS), blade and tower mode shapes, the integrator.
