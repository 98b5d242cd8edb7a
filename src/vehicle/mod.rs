//! Vehicle layer: tires, suspension, brakes and the bodies of the tractor-semitrailer.
//! The dynamic model's right-hand side is [`model::VehicleModel::derivatives`] over the state
//! of [`state`]; equations and sources in docs/vehicle-model.md. Sign conventions are ISO 8855
//! (x forward, y left, z up) unless a variable's doc says otherwise.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod bodies;
pub mod brake;
pub mod cargo_link;
pub mod equilibrium;
pub mod model;
pub mod outputs;
pub mod params;
pub mod state;
pub mod suspension;
pub mod tire;
pub mod tire_force;
