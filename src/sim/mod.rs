//! The glue: owns time stepping and calls inflow, aero, control and structure in order.
