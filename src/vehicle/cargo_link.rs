//! How the vehicle model sees its cargo: mass, c.g. and inertia as functions of the tank's
//! kinematic acceleration, roll and pitch (the contract of `slosh::loads::Cargo::evaluate`).
//!
//! The vehicle treats the cargo, at each evaluation, as a rigid body at its instantaneous
//! c.g. with its instantaneous inertia, added to the trailer's mass matrix. Its inertia force
//! and the gravity on it then reproduce the contract's `force = m (g_tank - a_tank)` and
//! `moment = cg x force` exactly, while the acceleration-dependent c.g. (the algebraic loop)
//! is closed by a first-order filter state (docs/vehicle-model.md, "cargo loop").
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use crate::slosh::SloshError;

/// Cargo mass properties in the tank frame (origin: lowest point of the section at mid-length).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CargoState {
    /// kg
    pub mass: f64,
    /// c.g., m, tank frame
    pub cg: [f64; 3],
    /// inertia about the c.g., kg m2, tank axes (off-diagonals = -products)
    pub inertia_cg: [[f64; 3]; 3],
}

/// Anything that gives the cargo state for the tank's kinematic acceleration (m/s2, tank
/// frame), roll and pitch (rad, ISO 8855).
pub trait CargoSource: Send + Sync {
    /// Mass properties at the tank acceleration `accel` (m/s2, tank frame), `roll`, `pitch` (rad).
    fn state(&self, accel: [f64; 3], roll: f64, pitch: f64) -> Result<CargoState, SloshError>;
    /// Cargo mass, kg (constant).
    fn mass(&self) -> f64;
}

/// Rigid cargo with a fixed c.g. and inertia (also used with mass 0 for the empty trailer).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedCargo(pub CargoState);

impl CargoSource for FixedCargo {
    fn state(&self, _accel: [f64; 3], _roll: f64, _pitch: f64) -> Result<CargoState, SloshError> {
        Ok(self.0)
    }
    fn mass(&self) -> f64 {
        self.0.mass
    }
}

/// The 3-D quasi-static (or equivalent rigid) cargo of the slosh layer.
impl CargoSource for crate::slosh::loads::Cargo {
    fn state(&self, accel: [f64; 3], roll: f64, pitch: f64) -> Result<CargoState, SloshError> {
        let l = self.evaluate(&crate::slosh::loads::CargoInput { accel, roll, pitch })?;
        Ok(CargoState { mass: l.mass, cg: l.cg, inertia_cg: l.inertia_cg })
    }
    fn mass(&self) -> f64 {
        crate::slosh::loads::Cargo::mass(self)
    }
}
