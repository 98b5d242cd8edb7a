//! Vehicle layer: tires, suspension, brakes and the bodies of the tractor-semitrailer
//! (issue 5). The dynamic model's right-hand side is [`model::VehicleModel::derivatives`];
//! equations and sources in docs/vehicle-model.md.
#![forbid(unsafe_code)]

pub mod bodies;
pub mod cargo_link;
pub mod equilibrium;
pub mod model;
pub mod params;
pub mod suspension;
pub mod tire_force;
