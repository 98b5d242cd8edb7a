//! Native runner: static equilibrium, fixed-step RK4 at `internal_step`, outputs sampled at
//! `output_step`. Stops (with the message kept) when the model leaves its valid range.
#![forbid(unsafe_code)]

use crate::simulation::integrator::rk4_integrate;
use crate::simulation::maneuver::Maneuver;
use crate::vehicle::equilibrium::initial_state;
use crate::vehicle::model::{ModelError, VehicleInputs, VehicleModel};
use crate::vehicle::outputs::{output_names, output_values};
use crate::vehicle::tire_force::TireForceModel;
use crate::simulation::stepper::Stepper;

/// Internal RK4 step, s: justified by the convergence test (tests/vehicle_dynamics.rs).
pub const INTERNAL_STEP: f64 = 0.001;

#[derive(Debug, Clone)]
pub struct Trace {
    /// "time", "steer", "brake.treadle_pressure", then the model outputs.
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
    /// Why the run ended early (valid range left), if it did.
    pub stopped: Option<String>,
}

impl Trace {
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let k = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[k]).collect())
    }
    pub fn to_csv(&self) -> String {
        let mut s = self.columns.join(",");
        s.push('\n');
        for r in &self.rows {
            let line: Vec<String> = r.iter().map(|v| format!("{v:.9e}")).collect();
            s += &line.join(",");
            s.push('\n');
        }
        s
    }
}

/// Runs `maneuver` on `model` (whose road friction and speed mode the caller set to match).
pub fn run<T: TireForceModel>(model: &VehicleModel<T>, maneuver: &Maneuver, internal_step: f64, output_step: f64) -> Result<Trace, ModelError> {
    let mut x = initial_state(model, maneuver.speed)?;
    let inputs = |t: f64| {
        let (s, p) = maneuver.inputs(t);
        VehicleInputs::new(s, p)
    };
    let ev0 = model.evaluate(0.0, &x, &inputs(0.0))?;
    let static_fz = ev0.wheel_fz.clone();
    let mut columns = vec!["time".to_string(), "steer".to_string(), "brake.treadle_pressure".to_string()];
    columns.extend(output_names(static_fz.len()));
    let mut rows = Vec::new();
    let mut record = |t: f64, x: &[f64], ev: &crate::vehicle::model::Evaluation| {
        let (s, p) = maneuver.inputs(t);
        let mut r = vec![t, s, p];
        r.extend(output_values(model, x, ev, &static_fz));
        rows.push(r);
    };
    record(0.0, &x, &ev0);
    let n = (maneuver.duration / output_step).round() as usize;
    let mut f = |t: f64, s: &[f64]| model.derivatives(t, s, &inputs(t));
    let mut stopped = None;
    for k in 0..n {
        let (t0, t1) = (k as f64 * output_step, (k + 1) as f64 * output_step);
        let mut trial = x.clone();
        match rk4_integrate(&mut f, t0, t1, &mut trial, internal_step) {
            Ok(()) => {
                x = trial;
                match model.evaluate(t1, &x, &inputs(t1)) {
                    Ok(ev) => record(t1, &x, &ev),
                    Err(e) => {
                        stopped = Some(format!("t = {t1:.3} s: {e}"));
                        break;
                    }
                }
            }
            Err(e) => {
                stopped = Some(format!("t = {t0:.3}..{t1:.3} s: {e}"));
                break;
            }
        }
    }
    Ok(Trace { columns, rows, stopped })
}

/// Runs `maneuver` as a co-simulation master does: the inputs sampled at each communication
/// point `t_k = k comm_step` and held over the step ([`Stepper`], the FMU's own stepping).
/// Row k + 1 holds the outputs at `t_(k+1)` evaluated with the held inputs of step k (what
/// FMPy records right after `fmi2DoStep`), and those inputs in the `steer` and
/// `brake.treadle_pressure` columns; row 0 is the equilibrium with the inputs at 0.
pub fn run_held<T: TireForceModel>(model: &VehicleModel<T>, maneuver: &Maneuver, internal_step: f64, comm_step: f64) -> Result<Trace, ModelError> {
    let mut stepper = Stepper::new(model, maneuver.speed, 0.0, internal_step)?;
    let inputs = |t: f64| {
        let (s, p) = maneuver.inputs(t);
        VehicleInputs::new(s, p)
    };
    let mut columns = vec!["time".to_string(), "steer".to_string(), "brake.treadle_pressure".to_string()];
    columns.extend(output_names(stepper.static_fz.len()));
    let mut rows = Vec::new();
    let u0 = inputs(0.0);
    let ev0 = stepper.evaluate(model, &u0)?;
    let mut r = vec![0.0, u0.steer, u0.treadle_pressure];
    r.extend(output_values(model, &stepper.x, &ev0, &stepper.static_fz));
    rows.push(r);
    let n = (maneuver.duration / comm_step).round() as usize;
    let mut stopped = None;
    for k in 0..n {
        let t0 = k as f64 * comm_step;
        let u = inputs(t0);
        let h = (k + 1) as f64 * comm_step - stepper.t;
        match stepper.advance(model, &u, h) {
            Ok(ev) => {
                let mut r = vec![stepper.t, u.steer, u.treadle_pressure];
                r.extend(output_values(model, &stepper.x, &ev, &stepper.static_fz));
                rows.push(r);
            }
            Err(s) => {
                stopped = Some(format!("t = {:.3} s: {}", s.time, s.reason));
                break;
            }
        }
    }
    Ok(Trace { columns, rows, stopped })
}
