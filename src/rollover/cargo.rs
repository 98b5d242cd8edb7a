//! The cargo of the tank: one sprung weight per compartment (thesis 3.2, last assumption),
//! each with its own roll-plane c.g. model, and the two load modes of the thesis' figures.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::composite::RollPlaneVehicle;
use super::RolloverError;
use crate::geometry::{Section, Vec2};
use crate::slosh::roll_plane::{roll_plane_shift, StaticLiquid};
use crate::slosh::SloshError;
use crate::STANDARD_GRAVITY;

/// Roll-plane c.g. of the cargo of one compartment.
pub trait RollPlaneCargo: std::fmt::Debug + Send + Sync {
    /// c.g. in the tank frame (origin at the lowest point of the section, y left, z up) under
    /// the horizontal lateral acceleration `lateral_accel_g` (in g, positive toward +y, a left
    /// turn) and the tank roll angle `roll` (rad, positive right side down).
    fn cg(&self, lateral_accel_g: f64, roll: f64) -> Result<Vec2, RolloverError>;
    /// c.g. at rest (level, no acceleration).
    fn static_cg(&self) -> Result<Vec2, RolloverError> {
        self.cg(0.0, 0.0)
    }
}

/// Quasi-static liquid in a cleanbore cross-section (thesis 2.4, eq. 2.18), the model of
/// [`roll_plane_shift`]: free surface normal to `u = (sin φ, cos φ)`, `φ = atan(a_y) + θ`,
/// wetted area β A. Only the c.g. is needed here, so [`RollPlaneCargo::cg`] solves the
/// wetted region directly ([`StaticLiquid::tilted`], the same solve `roll_plane_shift`
/// does, from the same start) without re-solving the static liquid at every call; the test
/// `quasi_static_cg_is_roll_plane_shift` checks the two agree.
#[derive(Debug, Clone)]
pub struct QuasiStaticLiquid {
    section: Section,
    /// The static liquid at fill ratio β (solved once; it starts every tilted-surface
    /// search).
    liquid: StaticLiquid,
}

impl QuasiStaticLiquid {
    /// The liquid filling `section` to the fill volume ratio `fill` (solves its static surface).
    pub fn new(section: Section, fill: f64) -> Result<Self, RolloverError> {
        let liquid = StaticLiquid::solve(&section, fill)?;
        Ok(Self { section, liquid })
    }
    /// The tank cross-section.
    pub fn section(&self) -> &Section {
        &self.section
    }
    /// Fill volume ratio β = wetted area / section area, in (0, 1].
    pub fn fill(&self) -> f64 {
        self.liquid.fill()
    }
}

impl RollPlaneCargo for QuasiStaticLiquid {
    fn cg(&self, lateral_accel_g: f64, roll: f64) -> Result<Vec2, RolloverError> {
        if !lateral_accel_g.is_finite() || !roll.is_finite() {
            // same typed error as the load-shift library
            return Ok(roll_plane_shift(&self.section, self.fill(), lateral_accel_g, roll)?.cg);
        }
        let (s, c) = (lateral_accel_g.atan() + roll).sin_cos();
        let (_, moments, _) = self.liquid.tilted(&self.section, Vec2::new(s, c))?;
        moments.centroid().ok_or(RolloverError::Slosh(SloshError::FillOutOfRange(self.fill())))
    }
}

/// A cargo whose c.g. is fixed in the tank frame: the equivalent rigid cargo (c.g. frozen
/// at the liquid's static position) or any point mass.
#[derive(Debug, Clone, Copy)]
pub struct FixedCg(pub Vec2);

impl RollPlaneCargo for FixedCg {
    fn cg(&self, _lateral_accel_g: f64, _roll: f64) -> Result<Vec2, RolloverError> {
        Ok(self.0)
    }
}

/// One compartment's sprung weight.
#[derive(Debug)]
pub struct Compartment {
    /// Cargo weight, N.
    pub weight_n: f64,
    /// Longitudinal position of the compartment's c.g. behind the kingpin, m (sets the
    /// fifth-wheel / trailer-axle split of its weight).
    pub x_behind_kingpin_m: f64,
    /// The c.g. model of the compartment's cargo.
    pub cargo: Box<dyn RollPlaneCargo>,
}

/// Mass of the cargo as a function of fill.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LoadMode {
    /// Fixed density (`roll_plane.cargo.variable_load_density`): mass proportional to fill.
    VariableLoad,
    /// Fixed mass (`roll_plane.cargo.constant_load_mass`): density = mass / (fill x volume).
    ConstantLoad,
}

/// How the cargo's c.g. responds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CargoModel {
    /// Quasi-static liquid.
    Liquid,
    /// Equivalent rigid cargo: same mass, c.g. frozen at the static liquid c.g.
    EquivalentRigid,
}

/// Compartment layout front to rear: (length m, fill ratio). The lengths must add up to the
/// tank length.
pub fn cleanbore(vehicle: &RollPlaneVehicle, fill: f64) -> Vec<(f64, f64)> {
    vec![(vehicle.trailer.tank_length_m, fill)]
}

/// Build the compartments' sprung weights for a tank of cross-section `section`.
pub fn build_compartments(
    vehicle: &RollPlaneVehicle,
    section: &Section,
    layout: &[(f64, f64)],
    mode: LoadMode,
    model: CargoModel,
) -> Result<Vec<Compartment>, RolloverError> {
    if layout.is_empty() {
        return Err(RolloverError::InvalidParameter { what: "compartment count", value: 0.0, reason: "need at least one compartment" });
    }
    let total_len: f64 = layout.iter().map(|c| c.0).sum();
    if !(total_len - vehicle.trailer.tank_length_m).abs().le(&1e-6) {
        return Err(RolloverError::InvalidParameter { what: "compartment lengths (sum, m)", value: total_len, reason: "must equal trailer.tank_length_m" });
    }
    let area = section.area();
    let filled_volume: f64 = layout.iter().map(|&(l, f)| l * f * area).sum();
    let density = match mode {
        LoadMode::VariableLoad => vehicle.cargo.variable_load_density,
        LoadMode::ConstantLoad => vehicle.cargo.constant_load_mass / filled_volume,
    };
    let mut front = -vehicle.trailer.tank_front_ahead_of_kingpin_m;
    let mut out = Vec::with_capacity(layout.len());
    for &(length, fill) in layout {
        if !length.is_finite() || length <= 0.0 {
            return Err(RolloverError::InvalidParameter { what: "compartment length (m)", value: length, reason: "must be > 0" });
        }
        let liquid = QuasiStaticLiquid::new(section.clone(), fill)?;
        let cargo: Box<dyn RollPlaneCargo> = match model {
            CargoModel::Liquid => Box::new(liquid),
            CargoModel::EquivalentRigid => Box::new(FixedCg(liquid.static_cg()?)),
        };
        out.push(Compartment {
            weight_n: density * fill * area * length * STANDARD_GRAVITY,
            x_behind_kingpin_m: front + 0.5 * length,
            cargo,
        });
        front += length;
    }
    Ok(out)
}
