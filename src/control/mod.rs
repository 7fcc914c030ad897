//! Controls and drivetrain: yaw, pitch (incl. the WindPACT controller of PitchCntrl_ACH),
//! variable-speed torque (incl. UserVSCont_KP), generator models, HSS brake, tip brakes.
