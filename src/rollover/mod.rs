//! Static roll-plane model and rollover threshold of the partly-filled tank vehicle
//! (Kang 2001, chapter 3, sections 3.2-3.3, eqs. 3.1-3.12).
//!
//! * [`params`]: vehicle parameters (Table 3.1 + cited open defaults, `data/vehicle_static.toml`).
//! * [`hysteresis`]: tabular springs with lash and hysteresis, torsional compliances.
//! * [`cargo`]: cargo sprung weights per compartment, load modes, equivalent rigid cargo.
//! * [`model`]: the equilibrium equations of the three composite axles.
//! * [`solve`]: the incremental solution in the trailer roll angle, lift-off detection.
//! * [`tilt`]: the SAE J2180 tilt-table mode.
//!
//! Sign conventions: ISO 8855 (y left, z up, roll positive right side down); the lateral
//! acceleration is positive toward +y (left turn), so the right tires are the outside ones.
#![forbid(unsafe_code)]

pub mod cargo;
pub mod hysteresis;
pub mod model;
pub mod params;
pub mod solve;
pub mod tilt;

use crate::geometry::{GeometryError, Section};
use crate::slosh::SloshError;
use thiserror::Error;

pub use cargo::{build_compartments, cleanbore, CargoModel, Compartment, FixedCg, LoadMode, QuasiStaticLiquid, RollPlaneCargo};
pub use model::RollPlaneModel;
pub use params::VehicleParams;
pub use solve::{solve, Loading, ResponsePoint, RolloverResult, SolveOptions, Termination};

/// Typed errors of the rollover layer; each names the offending value.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RolloverError {
    #[error("non-finite {what}: {value}")]
    NonFinite { what: &'static str, value: f64 },
    #[error("invalid {what}: {value} ({reason})")]
    InvalidParameter { what: &'static str, value: f64, reason: &'static str },
    #[error("cannot read vehicle parameter file {path}: {reason}")]
    ParameterFile { path: String, reason: String },
    #[error("no static equilibrium at trailer roll {trailer_roll} rad (residual {residual:.3e})")]
    NoEquilibrium { trailer_roll: f64, residual: f64 },
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    #[error(transparent)]
    Slosh(#[from] SloshError),
}

/// Solver options from the parameter file.
pub fn options(params: &VehicleParams, loading: Loading) -> SolveOptions {
    SolveOptions {
        loading,
        roll_increment: params.solver.roll_increment_rad,
        max_trailer_roll: params.solver.max_trailer_roll_rad,
        newton_tolerance: params.solver.newton_tolerance,
    }
}

/// Rollover threshold of the vehicle with a cleanbore tank of `section` filled to `fill`.
pub fn threshold(
    params: &VehicleParams,
    section: &Section,
    fill: f64,
    mode: LoadMode,
    cargo_model: CargoModel,
    loading: Loading,
) -> Result<RolloverResult, RolloverError> {
    let comps = build_compartments(params, section, &cleanbore(params, fill), mode, cargo_model)?;
    let model = RollPlaneModel::new(params, comps)?;
    solve(&model, &options(params, loading))
}
