//! Input file of the SWRT variable-speed controller (UserVSCont_KP): `Spd_Trq.dat`.
