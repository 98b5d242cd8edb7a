//! Builds the dynamic model from user-level choices (shape, fill, density, cargo model, road,
//! speed mode, optional vehicle TOML): shared by the CLI and the FMI layer.
#![forbid(unsafe_code)]

use crate::geometry::{catalog, custom, Section};
use crate::slosh::loads::{Cargo, CargoMode};
use crate::slosh::tank3d::Tank;
use crate::vehicle::model::{ModelError, SpeedMode, VehicleModel};
use crate::vehicle::params::VehicleParams;
use crate::vehicle::tire::magic_formula::MagicFormula;
use std::path::Path;

/// Tank length, m: 12.19 m (Kang Table 3.1, vehicle.md).
pub const TANK_LENGTH: f64 = 12.19;

#[derive(Debug, thiserror::Error)]
pub enum SetupError {
    #[error("tank shape {0:?}: not a catalogue name ({1}) and not a readable section file: {2}")]
    Shape(String, String, String),
    #[error("cargo: {0}")]
    Cargo(#[from] crate::slosh::SloshError),
    #[error("cargo.model {0:?} is not \"quasi_static\" or \"rigid\"")]
    CargoModel(String),
    #[error("vehicle: {0}")]
    Model(#[from] ModelError),
    #[error("vehicle file: {0}")]
    Params(#[from] crate::vehicle::params::ParamsError),
}

/// Catalogue name (data/tank_catalog.csv) or a custom section file.
pub fn section(shape: &str) -> Result<Section, SetupError> {
    match catalog::section(shape) {
        Ok(s) => Ok(s),
        Err(e1) => custom::load(Path::new(shape)).map_err(|e2| SetupError::Shape(shape.into(), e1.to_string(), e2.to_string())),
    }
}

pub fn cargo_mode(name: &str) -> Result<CargoMode, SetupError> {
    match name {
        "quasi_static" => Ok(CargoMode::QuasiStatic),
        "rigid" => Ok(CargoMode::Rigid),
        _ => Err(SetupError::CargoModel(name.into())),
    }
}

/// The model with a cleanbore tank of `shape`, `fill`, `density` (kg/m3).
pub fn build_model(
    vehicle_file: Option<&Path>,
    shape: &str,
    fill: f64,
    density: f64,
    mode: CargoMode,
    mu: f64,
    speed_mode: SpeedMode,
) -> Result<VehicleModel<MagicFormula>, SetupError> {
    let params = match vehicle_file {
        Some(p) => VehicleParams::from_toml_file(p)?,
        None => VehicleParams::default(),
    };
    let tank = Tank::cleanbore(section(shape)?, TANK_LENGTH, fill)?;
    let cargo = Cargo::new(tank, density, mode)?;
    Ok(VehicleModel::new(params, MagicFormula::default_tire(), Box::new(cargo), mu, speed_mode)?)
}
