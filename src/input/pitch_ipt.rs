//! Input file of the WindPACT pitch controller (PitchCntrl_ACH): `Pitch.ipt`.
