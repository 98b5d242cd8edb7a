//! Static roll-plane model and rollover threshold of the partly-filled tank vehicle
//! (Kang 2001, chapter 3, sections 3.2-3.3, eqs. 3.1-3.12).
//!
//! * [`composite`]: the three composite axles derived from the one vehicle description
//!   ([`crate::vehicle::params::VehicleParams`], its `roll_plane` table for the static-only data).
//! * [`hysteresis`]: tabular springs with lash and hysteresis, torsional compliances.
//! * [`cargo`]: cargo sprung weights per compartment, load modes, equivalent rigid cargo.
//! * [`model`]: the equilibrium equations of the three composite axles.
//! * [`solve`]: the incremental solution in the trailer roll angle, lift-off detection.
//! * [`tilt`]: the SAE J2180 tilt-table mode.
//!
//! Sign conventions: ISO 8855 (y left, z up, roll positive right side down); the lateral
//! acceleration is positive toward +y (left turn), so the right tires are the outside ones.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod cargo;
pub mod composite;
pub mod hysteresis;
pub mod model;
pub mod solve;
pub mod tilt;

use crate::geometry::{GeometryError, Section};
use crate::slosh::SloshError;
use crate::vehicle::params::ParamsError;
use thiserror::Error;

pub use cargo::{build_compartments, cleanbore, CargoModel, Compartment, FixedCg, LoadMode, QuasiStaticLiquid, RollPlaneCargo};
pub use composite::{CompositeAxle, RollPlaneVehicle};
pub use model::{RollPlaneModel, SettledHeights};
pub use solve::{solve, Loading, ResponsePoint, RolloverResult, SolveOptions, Termination};

/// Typed errors of the rollover layer; each names the offending value.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum RolloverError {
    /// A number that must be finite is not.
    #[error("non-finite {what}: {value}")]
    NonFinite {
        /// The quantity.
        what: &'static str,
        /// Its value.
        value: f64,
    },
    /// A number outside its physical range.
    #[error("invalid {what}: {value} ({reason})")]
    InvalidParameter {
        /// The quantity.
        what: &'static str,
        /// Its value.
        value: f64,
        /// The range it must lie in.
        reason: &'static str,
    },
    /// The real axles do not form the three composite axles.
    #[error("axle {axle}: {reason}")]
    AxleGroup {
        /// Name of the offending real axle.
        axle: String,
        /// What is wrong with its group.
        reason: &'static str,
    },
    /// The vehicle description does not read or validate.
    #[error(transparent)]
    Vehicle(#[from] ParamsError),
    /// No static equilibrium was found at this trailer roll.
    #[error("no static equilibrium at trailer roll {trailer_roll} rad (residual {residual:.3e})")]
    NoEquilibrium {
        /// Trailer sprung roll, rad.
        trailer_roll: f64,
        /// Scaled residual norm reached.
        residual: f64,
    },
    /// A cross-section error.
    #[error(transparent)]
    Geometry(#[from] GeometryError),
    /// A liquid load-shift error.
    #[error(transparent)]
    Slosh(#[from] SloshError),
}

/// Solver options of the vehicle's `roll_plane.solver` table under `loading`.
pub fn options(vehicle: &RollPlaneVehicle, loading: Loading) -> SolveOptions {
    SolveOptions {
        loading,
        roll_increment: vehicle.solver.roll_increment,
        max_trailer_roll: vehicle.solver.max_trailer_roll,
        newton_tolerance: vehicle.solver.newton_tolerance,
    }
}

/// Rollover threshold of the vehicle with a cleanbore tank of `section` filled to `fill`.
pub fn threshold(
    vehicle: &RollPlaneVehicle,
    section: &Section,
    fill: f64,
    mode: LoadMode,
    cargo_model: CargoModel,
    loading: Loading,
) -> Result<RolloverResult, RolloverError> {
    let comps = build_compartments(vehicle, section, &cleanbore(vehicle, fill), mode, cargo_model)?;
    let model = RollPlaneModel::new(vehicle, comps)?;
    solve(&model, &options(vehicle, loading))
}
