//! Tires: a `.tir` (MF-Tyre 5.x) property-file reader ([`tir`]), the Magic Formula 5.x /
//! Pacejka-2002 force and moment model ([`magic_formula`]) and a first-order transient
//! (relaxation-length) slip model that stays finite at standstill ([`slip`]).
//!
//! See `docs/tire.md` for the equations, their sources and the sign conventions.
//!
//! Sign conventions (ISO 8855 / TYDEX W-axis, the convention of the default `.tir`):
//! - slip ratio `kappa = (omega * r_e - v_x) / |v_x|`: positive when driving (the tread moves
//!   backwards relative to the road), negative when braking, -1 for a locked wheel; positive
//!   `kappa` gives positive `Fx` (forward);
//! - slip angle `alpha = atan(v_y / |v_x|)` with `v_y` the lateral (+y, left) velocity of the
//!   contact point in the wheel frame: positive when the wheel slides to its left; with the
//!   default file's coefficients (PKY1 < 0, PDY1 < 0) positive `alpha` gives NEGATIVE `Fy`
//!   (the force opposes the lateral sliding) and positive `Mz` (it turns the wheel towards its
//!   direction of travel);
//! - camber (inclination) `gamma`: rotation of the wheel about its +x axis, positive when
//!   the wheel top leans to the right (-y), ISO 8855.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod magic_formula;
pub mod slip;
pub mod tir;

pub use magic_formula::{CombinedSlipMethod, LoadCoefficients, MagicFormula, SlipInput, TireForces};

pub use slip::{ContactVelocity, TransientSlip, TransientSlipOutput, TransientSlipParams, TransientSlipState};
pub use tir::TirProperties;

use std::path::PathBuf;

/// Errors of the tire model: every variant names the offending key, line or value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TireError {
    /// The property file could not be read.
    #[error("cannot read tire property file {path:?}: {message}")]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        message: String,
    },
    /// A line that is neither a comment, a `[SECTION]`, a `KEY = value` pair nor a table row.
    #[error("malformed line {line} of the tire property file ({reason}): {text:?}")]
    MalformedLine {
        /// The line (1-based).
        line: usize,
        /// The line's text.
        text: String,
        /// Why.
        reason: &'static str,
    },
    /// A numeric value that is NaN or infinite (or overflows f64).
    #[error("non-finite value {value:?} for {key} on line {line}")]
    NonFiniteValue {
        /// The key.
        key: String,
        /// The line (1-based).
        line: usize,
        /// The value as given.
        value: String,
    },
    /// A value of the wrong kind (text where a number is needed or the reverse).
    #[error("value {value:?} for {key} on line {line} is not {expected}")]
    WrongValueType {
        /// The key.
        key: String,
        /// The line (1-based).
        line: usize,
        /// The value as given.
        value: String,
        /// What was expected.
        expected: &'static str,
    },
    /// The same key twice in one section.
    #[error("duplicate key {key} on line {line} (first on line {first_line})")]
    DuplicateKey {
        /// The key.
        key: String,
        /// The line (1-based).
        line: usize,
        /// Line of the first occurrence.
        first_line: usize,
    },
    /// A coefficient the model needs is absent.
    #[error("missing required coefficient {key} in section [{section}]")]
    MissingCoefficient {
        /// The section.
        section: &'static str,
        /// The key.
        key: &'static str,
    },
    /// A `[UNITS]` entry other than the SI units the model uses.
    #[error("unsupported unit {value:?} for {key} (only meter, newton, radian(s), kg, second)")]
    UnsupportedUnit {
        /// The key.
        key: String,
        /// The value as given.
        value: String,
    },
    /// A coefficient whose value makes the model meaningless (e.g. a non-positive radius).
    #[error("invalid coefficient {key} = {value}: {reason}")]
    InvalidCoefficient {
        /// The key.
        key: &'static str,
        /// The value as given.
        value: f64,
        /// Why.
        reason: &'static str,
    },
    /// A run-time input (load, slip, speed, friction) that is NaN, infinite or out of range.
    #[error("invalid tire input {name} = {value}: {reason}")]
    InvalidInput {
        /// The name.
        name: &'static str,
        /// The value as given.
        value: f64,
        /// Why.
        reason: &'static str,
    },
}

/// Check a run-time input is finite.
pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, TireError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(TireError::InvalidInput { name, value, reason: "must be finite" })
    }
}
