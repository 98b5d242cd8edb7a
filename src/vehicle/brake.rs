//! Air brakes: treadle (foot-valve application) pressure -> chamber pressure per wheel end,
//! with a pneumatic transport delay per axle and a first-order lag, and brake torque
//! T = G (p_chamber - p_pushout), clamped at zero. See `docs/brakes.md`.
//!
//! Structure (the usual air-brake model of the heavy-vehicle literature: Fancher et al.,
//! UMTRI yaw/roll and PHASE-4 models, "time lag + first-order rise" per axle; Subramanian,
//! Darbha & Rajagopal, "A diagnostic system for air brakes in commercial vehicles" /
//! "Modeling the pneumatic subsystem of an S-cam air brake system", ASME J. Dyn. Sys. 2004,
//! who show a delay plus a lag fits measured chamber pressure; HVE Brake Assembly model:
//! torque = ratio x (p - push-out) with a time lag and a rise time, per wheel):
//!
//! ```text
//!   p_cmd,k(t) = override_k(t)                       if the ABS overrides wheel end k
//!              = min(p_treadle(t - T_d,axle(k)), p_supply)   otherwise
//!   tau_axle(k) dp_k/dt = p_cmd,k - p_k                       (state p_k, Pa)
//!   T_k = G_axle(k) * max(0, p_k - p_pushout,axle(k))          (N m, brake torque magnitude)
//! ```
//!
//! The override acts downstream of the transport delay (the ABS modulator valve sits at the
//! wheel end) but upstream of the chamber lag.
//!
//! The transport delay is an exact delay line over a bounded FIFO of treadle change points
//! (a ring buffer of `(time, pressure)` records, [`TreadleHistory::records`]): inputs are
//! held constant between records (zero-order hold, the FMI 2.0 co-simulation input
//! semantics), so `p_treadle(t - T_d)` is exact - no Pade approximation. The history is
//! serde-able (part of [`BrakeState`], and of the vehicle stepper's state, so it is saved in
//! an FMU state). Records older than the longest delay are folded into
//! [`TreadleHistory::before`].
//!
//! The dynamic vehicle (`vehicle::model`) keeps the chamber pressures in its state vector
//! and takes the delayed axle commands as inputs; the stepper (`simulation::stepper`) owns
//! the history and stops its RK4 sub-steps at the command jumps. Both use this module's
//! [`BrakeSystem::wheel_end_command`], [`BrakeSystem::chamber_rate`] and
//! [`BrakeSystem::torque`].
//!
//! The torque is the magnitude of the brake's torque capacity; the wheel-spin model applies
//! it against the spin direction (and handles the stick at standstill).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use serde::{Deserialize, Serialize};
use std::collections::VecDeque;

/// 1 kPa in Pa.
const KPA: f64 = 1.0e3;

/// Brake-model errors; each names the parameter or input and its value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum BrakeError {
    /// A parameter is out of range.
    #[error("invalid brake parameter {name} = {value}: {reason}")]
    InvalidParameter {
        /// Parameter name.
        name: String,
        /// Its value.
        value: f64,
        /// What is wrong.
        reason: &'static str,
    },
    /// An input is not finite or out of range.
    #[error("invalid brake input {name} = {value}: {reason}")]
    InvalidInput {
        /// Input name.
        name: &'static str,
        /// Its value.
        value: f64,
        /// What is wrong.
        reason: &'static str,
    },
    /// The treadle history was given a time before its last record.
    #[error("treadle record at t = {time} s is before the last record at {last} s")]
    TimeNotMonotonic {
        /// The new record's time, s.
        time: f64,
        /// The last record's time, s.
        last: f64,
    },
    /// A per-wheel-end vector has the wrong length.
    #[error("{what}: expected {expected} wheel ends, got {got}")]
    WheelEndCount {
        /// Which vector.
        what: &'static str,
        /// Wheel ends of the system.
        expected: usize,
        /// Entries given.
        got: usize,
    },
}

/// Brake parameters of one axle (every wheel end of the axle alike).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AxleBrakeParams {
    /// Axle name, e.g. "steer", "drive 1", "trailer 1".
    pub name: String,
    /// Wheel ends on the axle (duals lumped per wheel end), -.
    pub wheel_ends: usize,
    /// Pneumatic transport delay T_d from the treadle valve to this axle's chambers, s.
    pub transport_delay: f64,
    /// First-order time constant tau of the chamber pressure rise, s.
    pub time_constant: f64,
    /// Torque gain G per wheel end, N m/Pa (torque per chamber pressure above push-out).
    pub torque_gain: f64,
    /// Push-out (threshold) pressure: chamber pressure that just overcomes the return
    /// spring and brings the linings into contact, Pa.
    pub pushout_pressure: f64,
}

/// Brake system parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BrakeParams {
    /// Axles front to rear (wheel ends numbered axle by axle, left before right).
    pub axles: Vec<AxleBrakeParams>,
    /// Supply (reservoir) pressure: no chamber command exceeds it, Pa. Default 827 kPa
    /// (120 psi, top of the 100-120 psi governor range, ccjdigital "Air brake basics",
    /// vehicle_defaults.md 5a).
    pub supply_pressure: f64,
}

impl AxleBrakeParams {
    /// Tractor axle defaults: delay 0.075 s and tau 0.125 s, the middle of the suggested
    /// 0.05-0.10 s delay + 0.10-0.15 s lag (vehicle_defaults.md 5b, (unverified); consistent
    /// with the FMVSS 121 actuation limit of 0.45 s to 60 psi: 0.075 + 0.125 ln(1/0.4) = 0.19 s
    /// for a 100 psi application). Push-out 35 kPa (5 psi, vehicle_defaults.md 5a, (unverified)).
    fn tractor(name: &str, torque_gain_per_kpa: f64) -> Self {
        Self {
            name: name.to_string(),
            wheel_ends: 2,
            transport_delay: 0.075,
            time_constant: 0.125,
            torque_gain: torque_gain_per_kpa / KPA,
            pushout_pressure: 35.0 * KPA,
        }
    }

    /// Trailer axle defaults: delay 0.25 s and tau 0.25 s (middle of the suggested 0.2-0.3 s
    /// each, vehicle_defaults.md 5b (unverified); FMVSS 121 trailers: 0.50 s to 60 psi vs
    /// 0.25 + 0.25 ln(1/0.4) = 0.48 s). Gain 20 N m/kPa per wheel end (derived vehicle_defaults.md
    /// 5a: Chrono Kraz trailer 13 000 N m maximum over 689.5 - 34.5 kPa).
    fn trailer(name: &str) -> Self {
        Self { transport_delay: 0.25, time_constant: 0.25, ..Self::tractor(name, 20.0) }
    }
}

impl Default for BrakeParams {
    /// The six axles of reference/vehicle.md (steer, tandem drive, tri-axle trailer; the file
    /// calls the vehicle "5-axle" but lists 3 + 3 axles: configure as needed). Gains per wheel end (derived, vehicle_defaults.md
    /// 5a): steer 10 N m/kPa (drive gain x type 20 / type 30 chamber area), drive 15 N m/kPa
    /// (Chrono Kraz tractor 10 000 N m over 689.5 - 34.5 kPa), trailer 20 N m/kPa.
    fn default() -> Self {
        Self {
            axles: vec![
                AxleBrakeParams::tractor("steer", 10.0),
                AxleBrakeParams::tractor("drive 1", 15.0),
                AxleBrakeParams::tractor("drive 2", 15.0),
                AxleBrakeParams::trailer("trailer 1"),
                AxleBrakeParams::trailer("trailer 2"),
                AxleBrakeParams::trailer("trailer 3"),
            ],
            supply_pressure: 827.0 * KPA,
        }
    }
}

/// The treadle pressure's recent past: the delay line's state.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct TreadleHistory {
    /// Treadle pressure in force before the first record, Pa.
    pub before: f64,
    /// Treadle change points `(time s, pressure Pa)`, time increasing.
    pub records: VecDeque<(f64, f64)>,
}

impl TreadleHistory {
    /// A treadle held at `treadle` since t = -infinity.
    pub fn held(treadle: f64) -> Self {
        Self { before: treadle, records: VecDeque::new() }
    }
}

/// Saveable state of the brake system.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BrakeState {
    /// Chamber pressure per wheel end, Pa (gauge).
    pub chamber_pressure: Vec<f64>,
    /// The delay line.
    pub history: TreadleHistory,
}

/// The brake system model (parameters; the state is owned by the caller).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BrakeSystem {
    params: BrakeParams,
    /// Axle index of every wheel end.
    axle_of_wheel_end: Vec<usize>,
}

fn check_input(name: &'static str, value: f64) -> Result<f64, BrakeError> {
    if !value.is_finite() {
        Err(BrakeError::InvalidInput { name, value, reason: "must be finite" })
    } else if value < 0.0 {
        Err(BrakeError::InvalidInput { name, value, reason: "pressure must be >= 0 (gauge)" })
    } else {
        Ok(value)
    }
}

impl BrakeSystem {
    /// Check the parameters and build the model.
    pub fn new(params: BrakeParams) -> Result<Self, BrakeError> {
        let bad = |name: String, value: f64, reason| Err(BrakeError::InvalidParameter { name, value, reason });
        if !(params.supply_pressure > 0.0 && params.supply_pressure.is_finite()) {
            return bad("supply_pressure".into(), params.supply_pressure, "must be positive and finite");
        }
        let mut axle_of_wheel_end = Vec::new();
        for (i, a) in params.axles.iter().enumerate() {
            let field = |f: &str| format!("axles[{i}] ({}).{f}", a.name);
            if a.wheel_ends == 0 {
                return bad(field("wheel_ends"), 0.0, "must be at least 1");
            }
            if !(a.transport_delay >= 0.0 && a.transport_delay.is_finite()) {
                return bad(field("transport_delay"), a.transport_delay, "must be finite and >= 0");
            }
            if !(a.time_constant > 0.0 && a.time_constant.is_finite()) {
                return bad(field("time_constant"), a.time_constant, "must be positive and finite");
            }
            if !(a.torque_gain >= 0.0 && a.torque_gain.is_finite()) {
                return bad(field("torque_gain"), a.torque_gain, "must be finite and >= 0");
            }
            if !(a.pushout_pressure >= 0.0 && a.pushout_pressure.is_finite()) {
                return bad(field("pushout_pressure"), a.pushout_pressure, "must be finite and >= 0");
            }
            axle_of_wheel_end.extend(std::iter::repeat_n(i, a.wheel_ends));
        }
        Ok(Self { params, axle_of_wheel_end })
    }

    /// The parameters.
    pub fn params(&self) -> &BrakeParams {
        &self.params
    }

    /// Number of wheel ends.
    pub fn wheel_ends(&self) -> usize {
        self.axle_of_wheel_end.len()
    }

    /// Axle index of wheel end `k`.
    pub fn axle_of(&self, wheel_end: usize) -> Option<usize> {
        self.axle_of_wheel_end.get(wheel_end).copied()
    }

    fn max_delay(&self) -> f64 {
        self.params.axles.iter().map(|a| a.transport_delay).fold(0.0, f64::max)
    }

    /// Equilibrium state for a treadle pressure held since t = -infinity.
    pub fn steady_state(&self, treadle: f64) -> Result<BrakeState, BrakeError> {
        let treadle = check_input("treadle_pressure", treadle)?.min(self.params.supply_pressure);
        Ok(BrakeState { chamber_pressure: vec![treadle; self.wheel_ends()], history: TreadleHistory::held(treadle) })
    }

    /// Record the treadle pressure in force from time `t` on (call at every communication
    /// point or accepted step; times must not decrease). Only changes are stored; records
    /// no longer reachable by any delay are folded into `history.before`.
    pub fn record_treadle(&self, history: &mut TreadleHistory, t: f64, treadle: f64) -> Result<(), BrakeError> {
        if !t.is_finite() {
            return Err(BrakeError::InvalidInput { name: "time", value: t, reason: "must be finite" });
        }
        let treadle = check_input("treadle_pressure", treadle)?;
        let records = &mut history.records;
        if let Some(&(last_t, last_p)) = records.back() {
            if t < last_t {
                return Err(BrakeError::TimeNotMonotonic { time: t, last: last_t });
            }
            if t == last_t {
                records.pop_back();
                let previous = records.back().map_or(history.before, |r| r.1);
                if previous != treadle {
                    records.push_back((t, treadle));
                }
            } else if last_p != treadle {
                records.push_back((t, treadle));
            }
        } else if treadle != history.before {
            records.push_back((t, treadle));
        }
        // Prune: a record is needed while some axle can still read the time span before the
        // next record, i.e. while next.time > t - max_delay.
        let horizon = t - self.max_delay();
        while records.len() >= 2 && records[1].0 <= horizon {
            let (_, p) = records.pop_front().expect("len >= 2");
            history.before = p;
        }
        if records.len() == 1 && records[0].0 <= horizon {
            let (_, p) = records.pop_front().expect("len == 1");
            history.before = p;
        }
        Ok(())
    }

    /// Treadle pressure at time `t` as recorded (zero-order hold), Pa.
    pub fn treadle_at(&self, history: &TreadleHistory, t: f64) -> f64 {
        history.records.iter().rev().find(|r| r.0 <= t).map_or(history.before, |r| r.1)
    }

    /// Delayed, supply-limited command of an axle at time `t`, Pa.
    pub fn axle_command(&self, history: &TreadleHistory, axle: usize, t: f64) -> f64 {
        let delay = self.params.axles.get(axle).map_or(0.0, |a| a.transport_delay);
        self.treadle_at(history, t - delay).min(self.params.supply_pressure)
    }

    /// The first time after `t` at which a delayed axle command jumps (an integrator with a
    /// fixed step should stop there to keep its order).
    pub fn next_command_change(&self, history: &TreadleHistory, t: f64) -> Option<f64> {
        let mut next: Option<f64> = None;
        for a in &self.params.axles {
            for &(time, _) in &history.records {
                let arrival = time + a.transport_delay;
                if arrival > t {
                    next = Some(next.map_or(arrival, |n: f64| n.min(arrival)));
                    break;
                }
            }
        }
        next
    }

    /// A wheel end's chamber command: its ABS `pressure_override` where given (it acts
    /// downstream of the transport delay, at the wheel end's modulator), else its axle's
    /// delayed treadle `axle_command`; limited to the supply pressure, Pa.
    pub fn wheel_end_command(&self, axle_command: f64, pressure_override: Option<f64>) -> Result<f64, BrakeError> {
        Ok(match pressure_override {
            Some(p) => check_input("pressure override", p)?.min(self.params.supply_pressure),
            None => axle_command.min(self.params.supply_pressure),
        })
    }

    /// dp/dt of a chamber on axle `axle` at pressure `p` under `command`, Pa/s (the
    /// first-order fill / exhaust lag); NaN for an axle the system does not have.
    pub fn chamber_rate(&self, axle: usize, command: f64, p: f64) -> f64 {
        self.params.axles.get(axle).map_or(f64::NAN, |a| (command - p) / a.time_constant)
    }

    /// Chamber-pressure derivatives dp_k/dt (Pa/s) into `rates`, at time `t`.
    /// `overrides[k] = Some(p)` replaces wheel end k's command by `p` (ABS); `None` = treadle.
    pub fn pressure_rates(&self, state: &BrakeState, t: f64, overrides: &[Option<f64>], rates: &mut [f64]) -> Result<(), BrakeError> {
        let n = self.wheel_ends();
        if state.chamber_pressure.len() != n {
            return Err(BrakeError::WheelEndCount { what: "chamber pressure state", expected: n, got: state.chamber_pressure.len() });
        }
        if overrides.len() != n {
            return Err(BrakeError::WheelEndCount { what: "pressure overrides", expected: n, got: overrides.len() });
        }
        if rates.len() != n {
            return Err(BrakeError::WheelEndCount { what: "rate buffer", expected: n, got: rates.len() });
        }
        for (k, &axle) in self.axle_of_wheel_end.iter().enumerate() {
            let command = self.wheel_end_command(self.axle_command(&state.history, axle, t), overrides[k])?;
            let p = state.chamber_pressure[k];
            if !p.is_finite() {
                return Err(BrakeError::InvalidInput { name: "chamber pressure state", value: p, reason: "must be finite" });
            }
            rates[k] = self.chamber_rate(axle, command, p);
        }
        Ok(())
    }

    /// Brake torque magnitude of wheel end `k` at chamber pressure `p`: G (p - p_pushout), >= 0, N m.
    pub fn torque(&self, wheel_end: usize, chamber_pressure: f64) -> f64 {
        match self.axle_of(wheel_end) {
            Some(axle) => {
                let a = &self.params.axles[axle];
                a.torque_gain * (chamber_pressure - a.pushout_pressure).max(0.0)
            }
            None => 0.0,
        }
    }

    /// Brake torque of every wheel end, N m.
    pub fn torques(&self, state: &BrakeState) -> Vec<f64> {
        state.chamber_pressure.iter().enumerate().map(|(k, &p)| self.torque(k, p)).collect()
    }
}
