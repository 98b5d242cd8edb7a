//! FMI 2.0 co-simulation layer.
//!
//! * [`variables`]: the static variables table type (one source of truth).
//! * [`model`]: the [`model::Model`] trait a model implements (no C types).
//! * [`instance`]: the glue in safe Rust (state machine, dispatch, checks, logging).
//! * [`ffi`]: the exported `fmi2*` C functions (the crate's only `unsafe` code).
//! * [`model_description`]: `modelDescription.xml` generated from the table.
//! * [`tank_slosh`]: the TankSlosh model (quasi-static cargo loads).
//! * [`abs_controller`]: the AbsController model (wheel-slip ABS, [`crate::control::abs`]).
//! * [`state`]: the serialized FMU-state format.
//! * [`tank_vehicle`]: the TankVehicle model (the dynamic tractor-tank-semitrailer).
//!
//! One binary serves every model: `fmi2Instantiate` picks the model by the GUID it is
//! passed, from [`models`].
#![deny(unsafe_code)]

pub mod variables;
pub mod model;
pub mod instance;
#[allow(unsafe_code)]
pub mod ffi;
pub mod model_description;
pub mod state;
pub mod tank_slosh;
pub mod abs_controller;
pub mod tank_vehicle;
#[cfg(test)]
mod test_model;

use model::ModelInfo;

#[cfg(not(test))]
static MODELS: &[&ModelInfo] = &[&tank_slosh::INFO, &tank_vehicle::INFO, &abs_controller::INFO];
/// Unit tests of the glue also see a small internal model (never packaged).
#[cfg(test)]
static MODELS: &[&ModelInfo] = &[&tank_slosh::INFO, &tank_vehicle::INFO, &abs_controller::INFO, &test_model::INFO, &test_model::PLAIN_INFO];

/// Every model this binary serves (one FMU each).
pub fn models() -> &'static [&'static ModelInfo] {
    MODELS
}

/// The product models, by model identifier (what `package` writes as FMUs).
pub fn product_models() -> Vec<&'static ModelInfo> {
    vec![&tank_slosh::INFO, &tank_vehicle::INFO, &abs_controller::INFO]
}
