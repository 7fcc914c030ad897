//! Wind inflow: hub-height (`.wnd`) files, full-field Bladed-style (`.wnd` + `.sum`) and
//! TurbSim (`.bts`) fields, as AeroDyn 13's InflowWind evaluates them.
