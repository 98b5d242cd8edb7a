//! Simulation layer: integrators, maneuvers and the runner for the dynamic vehicle model.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod integrator;
pub mod maneuver;
pub mod runner;
pub mod setup;
pub mod stepper;
