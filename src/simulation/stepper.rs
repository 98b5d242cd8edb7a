//! Co-simulation stepping of the dynamic vehicle: the state advanced over one communication
//! step with the inputs held (zero-order hold), by fixed internal RK4 sub-steps of at most
//! `internal_step`, independent of the communication step. Shared by the FMU
//! ([`crate::fmi::tank_vehicle`]) and the native held-input runner
//! ([`crate::simulation::runner::run_held`]), so both do the same arithmetic.
//!
//! When the model leaves its valid range (or any evaluation fails) inside a step, the state
//! is kept at the last sub-step boundary whose own evaluation succeeded, so the outputs there
//! are finite, and [`Stopped`] says when and why.
#![forbid(unsafe_code)]

use crate::simulation::integrator::rk4_step;
use crate::vehicle::equilibrium::initial_state;
use crate::vehicle::model::{Evaluation, ModelError, VehicleInputs, VehicleModel};
use crate::vehicle::tire_force::TireForceModel;

/// The model could not go on: the state is valid at `time`.
#[derive(Debug, Clone, PartialEq)]
pub struct Stopped {
    pub time: f64,
    pub reason: ModelError,
}

/// State, time and the static wheel loads (for the dynamic load factors).
#[derive(Debug, Clone)]
pub struct Stepper {
    pub x: Vec<f64>,
    pub t: f64,
    /// Largest internal RK4 step, s.
    pub internal_step: f64,
    /// Wheel loads of the static equilibrium at t = 0, N.
    pub static_fz: Vec<f64>,
}

impl Stepper {
    /// Static equilibrium at straight-line `speed` (m/s) at time `t0`.
    pub fn new<T: TireForceModel>(model: &VehicleModel<T>, speed: f64, t0: f64, internal_step: f64) -> Result<Self, ModelError> {
        if !(internal_step > 0.0 && internal_step.is_finite()) {
            return Err(ModelError::NonFinite { what: "internal step (must be > 0)", value: internal_step });
        }
        let x = initial_state(model, speed)?;
        let ev = model.evaluate(t0, &x, &VehicleInputs::new(0.0, 0.0))?;
        Ok(Self { x, t: t0, internal_step, static_fz: ev.wheel_fz })
    }

    /// Evaluation at the current state and `inputs`.
    pub fn evaluate<T: TireForceModel>(&self, model: &VehicleModel<T>, inputs: &VehicleInputs) -> Result<Evaluation, ModelError> {
        model.evaluate(self.t, &self.x, inputs)
    }

    /// Advances by `h` with `inputs` held; returns the evaluation at the new state.
    pub fn advance<T: TireForceModel>(&mut self, model: &VehicleModel<T>, inputs: &VehicleInputs, h: f64) -> Result<Evaluation, Stopped> {
        let t0 = self.t;
        let n = ((h / self.internal_step) - 1e-9).ceil().max(1.0) as usize;
        let hs = h / n as f64;
        let mut f = |t: f64, s: &[f64]| model.derivatives(t, s, inputs);
        let mut previous = (self.x.clone(), self.t);
        for j in 0..n {
            let tj = t0 + j as f64 * hs;
            previous.0.copy_from_slice(&self.x);
            previous.1 = tj;
            // rk4_step leaves the state untouched when a stage fails; the state at tj passed
            // its own evaluation (stage 1 of this step, or the end check of the last step).
            if let Err(reason) = rk4_step(&mut f, tj, &mut self.x, hs) {
                self.t = tj;
                return Err(Stopped { time: tj, reason });
            }
        }
        self.t = t0 + h;
        match model.evaluate(self.t, &self.x, inputs) {
            Ok(ev) => Ok(ev),
            Err(reason) => {
                self.x = previous.0;
                self.t = previous.1;
                Err(Stopped { time: self.t, reason })
            }
        }
    }
}
