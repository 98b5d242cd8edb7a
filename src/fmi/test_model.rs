//! A small internal model for the glue's unit tests (compiled only under `cfg(test)`,
//! never packaged): a first-order lag `dy/dt = (u - y) / tau` integrated with a fixed
//! internal step (independent of the communication step), that gives up (fmi2Discard) once
//! `y` exceeds `limit`.
#![forbid(unsafe_code)]

use super::model::{Capabilities, DefaultExperiment, Model, ModelError, ModelInfo, StepOutcome, LOG_CATEGORIES};
use super::state::{StateReader, StateWriter};
use super::variables::{Causality, Initial, Kind, Value, Variability, Variable, METRE, SECOND};

pub const GUID: &str = "{00000000-0000-4000-8000-00000000test}";
pub const VR_TAU: u32 = 0;
pub const VR_LIMIT: u32 = 1;
pub const VR_U: u32 = 2;
pub const VR_Y: u32 = 3;
pub const VR_LABEL: u32 = 4;
/// Internal integration step, s.
pub const INTERNAL_STEP: f64 = 1e-3;

static VARIABLES: [Variable; 5] = [
    Variable::real_parameter("tau", VR_TAU, &SECOND, 0.5, Some(1e-6), None, "time constant"),
    Variable {
        name: "limit",
        value_reference: VR_LIMIT,
        description: "output above which the model gives up",
        causality: Causality::Parameter,
        variability: Variability::Tunable,
        initial: Some(Initial::Exact),
        kind: Kind::Real { start: Some(10.0), unit: Some(&METRE), display_unit: None, min: None, max: None },
    },
    Variable::real_input("u", VR_U, &METRE, None, 0.0, "input"),
    Variable::real_output("y", VR_Y, &METRE, None, "lagged input"),
    Variable {
        name: "label",
        value_reference: VR_LABEL,
        description: "a string parameter",
        causality: Causality::Parameter,
        variability: Variability::Fixed,
        initial: Some(Initial::Exact),
        kind: Kind::String { start: Some("lag") },
    },
];

pub static INFO: ModelInfo = ModelInfo {
    model_name: "GlueTestLag",
    model_identifier: "GlueTestLag",
    guid: GUID,
    description: "internal test model",
    variables: &VARIABLES,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 },
    log_categories: LOG_CATEGORIES,
    create: || Box::new(Lag { tau: 0.5, limit: 10.0, u: 0.0, y: 0.0, label: "lag".into() }),
};

struct Lag {
    tau: f64,
    limit: f64,
    u: f64,
    y: f64,
    label: String,
}

impl Model for Lag {
    fn info(&self) -> &'static ModelInfo {
        &INFO
    }
    fn get(&mut self, vr: u32) -> Result<Value, ModelError> {
        Ok(match vr {
            VR_TAU => Value::Real(self.tau),
            VR_LIMIT => Value::Real(self.limit),
            VR_U => Value::Real(self.u),
            VR_Y => Value::Real(self.y),
            VR_LABEL => Value::String(self.label.clone()),
            other => return Err(ModelError::UnknownValueReference(other)),
        })
    }
    fn set(&mut self, vr: u32, value: Value) -> Result<(), ModelError> {
        match (vr, value) {
            (VR_TAU, Value::Real(x)) => self.tau = x,
            (VR_LIMIT, Value::Real(x)) => self.limit = x,
            (VR_U, Value::Real(x)) => self.u = x,
            (VR_LABEL, Value::String(s)) => {
                if s == "panic" {
                    panic!("label 'panic' asks the test model to panic");
                }
                self.label = s
            }
            (other, _) => return Err(ModelError::UnknownValueReference(other)),
        }
        Ok(())
    }
    fn enter_initialization(&mut self, _start_time: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, time: f64, step: f64) -> Result<StepOutcome, ModelError> {
        // Exact solution over each internal step (held input), so the result does not
        // depend on how [time, time + step] is cut into communication steps.
        let mut t = 0.0;
        while t < step {
            let dt = INTERNAL_STEP.min(step - t);
            self.y = self.u + (self.y - self.u) * (-dt / self.tau).exp();
            t += dt;
            if self.y > self.limit {
                return Ok(StepOutcome::Discard {
                    last_successful_time: time + t,
                    reason: format!("y = {} exceeds limit {}", self.y, self.limit),
                });
            }
        }
        Ok(StepOutcome::Completed)
    }

    fn capabilities(&self) -> Capabilities {
        Capabilities { fmu_state: true, interpolation_step: Some(INTERNAL_STEP), output_derivatives: true }
    }
    fn save_state(&self) -> Result<Vec<u8>, ModelError> {
        let mut w = StateWriter::new();
        w.f64(self.tau).f64(self.limit).f64(self.u).f64(self.y).str(&self.label);
        Ok(w.into_bytes())
    }
    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = StateReader::new(bytes);
        let (tau, limit, u, y) = (r.finite("tau")?, r.finite("limit")?, r.finite("u")?, r.finite("y")?);
        let label = r.string("label")?;
        r.finish()?;
        *self = Lag { tau, limit, u, y, label };
        Ok(())
    }
}

/// GUID of [`PLAIN_INFO`].
pub const PLAIN_GUID: &str = "{00000000-0000-4000-8000-0000000plain}";

/// The same lag without any optional capability (the trait's defaults): the glue must
/// refuse FMU state, input and output derivatives for it.
pub static PLAIN_INFO: ModelInfo = ModelInfo {
    model_name: "GlueTestPlainLag",
    model_identifier: "GlueTestPlainLag",
    guid: PLAIN_GUID,
    description: "internal test model without optional capabilities",
    variables: &VARIABLES,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, step_size: 0.1 },
    log_categories: LOG_CATEGORIES,
    create: || Box::new(PlainLag(Lag { tau: 0.5, limit: 10.0, u: 0.0, y: 0.0, label: "lag".into() })),
};

struct PlainLag(Lag);

impl Model for PlainLag {
    fn info(&self) -> &'static ModelInfo {
        &PLAIN_INFO
    }
    fn get(&mut self, vr: u32) -> Result<Value, ModelError> {
        self.0.get(vr)
    }
    fn set(&mut self, vr: u32, value: Value) -> Result<(), ModelError> {
        self.0.set(vr, value)
    }
    fn enter_initialization(&mut self, t: f64) -> Result<(), ModelError> {
        self.0.enter_initialization(t)
    }
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        self.0.exit_initialization()
    }
    fn do_step(&mut self, time: f64, step: f64) -> Result<StepOutcome, ModelError> {
        self.0.do_step(time, step)
    }
}
