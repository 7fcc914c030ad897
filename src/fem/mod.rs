//! CurveFEM (Larwood 2009, chapter 2 and appendices A-B): finite-element modes of rotating,
//! tapered, twisted, curved blades.
