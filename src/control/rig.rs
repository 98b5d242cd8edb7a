//! A one-wheel-end braking rig ("quarter vehicle") that exercises a brake controller
//! independently of the full vehicle model: the unit tests of [`super::abs`] and the
//! AbsController drawing use it. It is deliberately simple and self-contained so that it
//! is an independent check of the controller, not a copy of it.
//!
//! * vehicle share: mass m decelerated by the tire force, `m dv/dt = -Fx`;
//! * wheel: spin inertia J, `J domega/dt = Fx r - T_b` (no negative spin);
//! * brake: `T_b = G max(0, p - p0)`, chamber pressure p behind a first-order lag of its
//!   command: the treadle after a pure transport delay, or the ABS override, which acts at
//!   the wheel end's modulator, after the delay (the TankVehicle brake structure); the delay
//!   line is the rig's own record of the treadle (independent of `vehicle::brake`);
//! * tire: a piecewise-linear mu(brake slip) curve, rising to `mu_peak` at `s_peak` and
//!   falling to `mu_lock` at lock (the shape of measured wet-road curves, Burckhardt's
//!   model in Bosch's Automotive Handbook; the numbers are a wet road, engineering choice).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::abs::ChannelPneumatics;
use std::collections::VecDeque;

/// State and parameters of the rig (SI units).
#[derive(Debug, Clone, PartialEq)]
pub struct QuarterRig {
    /// Vehicle speed, m/s.
    pub v: f64,
    /// Wheel spin, rad/s.
    pub omega: f64,
    /// Chamber pressure, Pa.
    pub(crate) chamber: f64,
    /// Rig time, s.
    pub time: f64,
    /// Treadle changes (time, Pa) of the last transport delay; 0 before the first.
    treadle_records: VecDeque<(f64, f64)>,
    /// Vehicle mass carried by the wheel end, kg.
    pub mass: f64,
    /// Wheel load, N.
    pub fz: f64,
    /// Wheel spin inertia J, kg m².
    pub spin_inertia: f64,
    /// Rolling radius r, m.
    pub radius: f64,
    /// Brake gain, N m/Pa.
    pub gain: f64,
    /// Push-out pressure, Pa.
    pub(crate) pushout: f64,
    /// Pneumatic transport delay of the treadle, s.
    pub transport_delay: f64,
    /// Chamber pressure lag time constant, s.
    pub chamber_lag: f64,
    /// Peak friction coefficient of the mu(slip) curve.
    pub mu_peak: f64,
    pub(crate) mu_lock: f64,
    pub(crate) s_peak: f64,
}

impl QuarterRig {
    /// One trailer wheel end of TankVehicle on a wet road: 3 t vehicle share, 30 kN load,
    /// duals (J = 43.2 kg m2), gain 20 N m/kPa, push-out 35 kPa, delay 0.25 s and lag 0.25 s
    /// (data/vehicle_dynamic.toml trailer axles); mu 0.5 peak at 15 % slip, 0.35 locked.
    pub fn wet(v: f64) -> QuarterRig {
        QuarterRig {
            v,
            omega: v / 0.49,
            chamber: 0.0,
            time: 0.0,
            treadle_records: VecDeque::new(),
            mass: 3000.0,
            fz: 30e3,
            spin_inertia: 43.2,
            radius: 0.49,
            gain: 0.02,
            pushout: 35e3,
            transport_delay: 0.25,
            chamber_lag: 0.25,
            mu_peak: 0.5,
            mu_lock: 0.35,
            s_peak: 0.15,
        }
    }

    /// The rig's pneumatics, for a controller's observer.
    pub(crate) fn pneumatics(&self) -> ChannelPneumatics {
        ChannelPneumatics { transport_delay: self.transport_delay, chamber_lag: self.chamber_lag }
    }

    /// Friction coefficient at brake slip `s`.
    pub fn mu(&self, s: f64) -> f64 {
        let s = s.clamp(0.0, 1.0);
        if s < self.s_peak {
            self.mu_peak * s / self.s_peak
        } else {
            self.mu_peak + (self.mu_lock - self.mu_peak) * (s - self.s_peak) / (1.0 - self.s_peak)
        }
    }

    /// Brake slip (v - omega r) / v, in [0, 1].
    pub fn slip(&self) -> f64 {
        ((self.v - self.omega * self.radius) / self.v.max(0.1)).clamp(0.0, 1.0)
    }

    /// Advance by `h` s with the treadle `treadle` Pa held and the ABS `pressure_override`
    /// (Pa, `None` = the modulator passes the delayed treadle); explicit Euler, 0.1 ms.
    pub fn step(&mut self, treadle: f64, pressure_override: Option<f64>, h: f64) {
        if self.treadle_records.back().map_or(treadle != 0.0, |r| r.1 != treadle) {
            self.treadle_records.push_back((self.time, treadle));
        }
        let n = (h / 1e-4).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        for _ in 0..n {
            let fx = if self.v > 0.0 { self.mu(self.slip()) * self.fz } else { 0.0 };
            let torque = self.gain * (self.chamber - self.pushout).max(0.0);
            let spinning = if self.omega > 0.0 { 1.0 } else { 0.0 };
            self.omega = (self.omega + dt * (fx * self.radius - torque * spinning) / self.spin_inertia).max(0.0);
            self.v = (self.v - dt * fx / self.mass).max(0.0);
            let arrived = self.time - self.transport_delay;
            let delayed = self.treadle_records.iter().rev().find(|r| r.0 <= arrived).map_or(0.0, |r| r.1);
            let command = pressure_override.unwrap_or(delayed);
            self.chamber += dt * (command - self.chamber) / self.chamber_lag;
            self.time += dt;
        }
        while self.treadle_records.len() >= 2 && self.treadle_records[1].0 <= self.time - self.transport_delay {
            self.treadle_records.pop_front();
        }
    }
}
