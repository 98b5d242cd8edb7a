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
    Ok(ShapeSource::read(shape)?.1)
}

/// Where a tank section comes from, as read: a catalogue name, or a custom section file's
/// text, so the section can be built again without the file (FMU states).
#[derive(Debug, Clone, PartialEq)]
pub enum ShapeSource {
    Catalog(String),
    /// `path` as given (for messages), `ext` its lower-case extension (selects the format).
    File { path: String, ext: String, text: String },
}

impl ShapeSource {
    /// A catalogue name, else the file at `shape` read once; with the section it gives
    /// (built once: a catalogue row may need a reconstruction from printed dimensions).
    pub fn read(shape: &str) -> Result<(Self, Section), SetupError> {
        let e1 = match catalog::section(shape) {
            Ok(section) => return Ok((Self::Catalog(shape.to_string()), section)),
            Err(e) => e.to_string(),
        };
        let path = Path::new(shape);
        let text = std::fs::read_to_string(path).map_err(|e| SetupError::Shape(shape.into(), e1.clone(), format!("{}: {e}", path.display())))?;
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
        let source = Self::File { path: shape.to_string(), ext, text };
        let section = source.section().map_err(|e| match e {
            SetupError::Shape(_, _, e2) => SetupError::Shape(shape.into(), e1, e2),
            other => other,
        })?;
        Ok((source, section))
    }

    pub fn section(&self) -> Result<Section, SetupError> {
        match self {
            Self::Catalog(name) => catalog::section(name).map_err(|e| SetupError::Shape(name.clone(), e.to_string(), "(not read)".into())),
            Self::File { path, ext, text } => {
                let p = Path::new(path);
                custom::parse(text, ext, p)
                    .and_then(|f| custom::build(&f, p))
                    .map_err(|e| SetupError::Shape(path.clone(), "not a catalogue name".into(), e.to_string()))
            }
        }
    }
}

/// The external data a vehicle model is built from, read once: the vehicle parameter set,
/// the tank section's source and the section it gives.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelSources {
    pub vehicle: VehicleParams,
    pub shape: ShapeSource,
    pub section: Section,
}

impl ModelSources {
    /// Reads `vehicle_file` (None = the defaults) and the shape.
    pub fn read(vehicle_file: Option<&Path>, shape: &str) -> Result<Self, SetupError> {
        let vehicle = match vehicle_file {
            Some(p) => VehicleParams::from_toml_file(p)?,
            None => VehicleParams::default(),
        };
        let (shape, section) = ShapeSource::read(shape)?;
        Ok(Self { vehicle, shape, section })
    }

    /// From data already read (an FMU state): the section is built from its source.
    pub fn from_read(vehicle: VehicleParams, shape: ShapeSource) -> Result<Self, SetupError> {
        let section = shape.section()?;
        Ok(Self { vehicle, shape, section })
    }
}

pub fn cargo_mode(name: &str) -> Result<CargoMode, SetupError> {
    match name {
        "quasi_static" => Ok(CargoMode::QuasiStatic),
        "rigid" => Ok(CargoMode::Rigid),
        _ => Err(SetupError::CargoModel(name.into())),
    }
}

/// The model with a cleanbore tank of the `sources` shape, `fill`, `density` (kg/m3)
/// (`ModelSources::read` reads the files; an FMU state restores them).
pub fn build_model(
    sources: ModelSources,
    fill: f64,
    density: f64,
    mode: CargoMode,
    mu: f64,
    speed_mode: SpeedMode,
) -> Result<VehicleModel<MagicFormula>, SetupError> {
    let params = sources.vehicle;
    let tank = Tank::cleanbore(sources.section, TANK_LENGTH, fill)?;
    let cargo = Cargo::new(tank, density, mode)?;
    Ok(VehicleModel::new(params, MagicFormula::default_tire(), Box::new(cargo), mu, speed_mode)?)
}
