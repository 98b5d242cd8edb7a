//! A one-wheel-end braking rig ("quarter vehicle") that exercises a brake controller
//! independently of the full vehicle model: the unit tests of [`super::abs`] and the
//! AbsController drawing use it. It is deliberately simple and self-contained so that it
//! is an independent check of the controller, not a copy of it.
//!
//! * vehicle share: mass m decelerated by the tire force, `m dv/dt = -Fx`;
//! * wheel: spin inertia J, `J domega/dt = Fx r - T_b` (no negative spin);
//! * brake: `T_b = G max(0, p - p0)`, chamber pressure p behind two first-order lags of the
//!   command (the TankVehicle brake structure);
//! * tire: a piecewise-linear mu(brake slip) curve, rising to `mu_peak` at `s_peak` and
//!   falling to `mu_lock` at lock (the shape of measured wet-road curves, Burckhardt's
//!   model in Bosch's Automotive Handbook; the numbers are a wet road, engineering choice).
#![forbid(unsafe_code)]

use super::abs::ChannelPneumatics;

/// State and parameters of the rig (SI units).
#[derive(Debug, Clone, PartialEq)]
pub struct QuarterRig {
    /// Vehicle speed, m/s.
    pub v: f64,
    /// Wheel spin, rad/s.
    pub omega: f64,
    /// Pneumatic states: delay-lag stage and chamber pressure, Pa.
    pub p: [f64; 2],
    pub mass: f64,
    pub fz: f64,
    pub spin_inertia: f64,
    pub radius: f64,
    /// Brake gain, N m/Pa.
    pub gain: f64,
    /// Push-out pressure, Pa.
    pub pushout: f64,
    pub delay_lag: f64,
    pub chamber_lag: f64,
    pub mu_peak: f64,
    pub mu_lock: f64,
    pub s_peak: f64,
}

impl QuarterRig {
    /// One trailer wheel end of TankVehicle on a wet road: 3 t vehicle share, 30 kN load,
    /// duals (J = 43.2 kg m2), gain 20 N m/kPa, push-out 35 kPa, lags 0.25 s + 0.25 s
    /// (data/vehicle_dynamic.toml trailer axles); mu 0.5 peak at 15 % slip, 0.35 locked.
    pub fn wet(v: f64) -> QuarterRig {
        QuarterRig {
            v,
            omega: v / 0.49,
            p: [0.0; 2],
            mass: 3000.0,
            fz: 30e3,
            spin_inertia: 43.2,
            radius: 0.49,
            gain: 0.02,
            pushout: 35e3,
            delay_lag: 0.25,
            chamber_lag: 0.25,
            mu_peak: 0.5,
            mu_lock: 0.35,
            s_peak: 0.15,
        }
    }

    /// The rig's pneumatics, for a controller's observer.
    pub fn pneumatics(&self) -> ChannelPneumatics {
        ChannelPneumatics { delay_lag: self.delay_lag, chamber_lag: self.chamber_lag }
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

    /// Advance by `h` s with the chamber command `command` Pa (explicit Euler, 0.1 ms).
    pub fn step(&mut self, command: f64, h: f64) {
        let n = (h / 1e-4).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        for _ in 0..n {
            let fx = if self.v > 0.0 { self.mu(self.slip()) * self.fz } else { 0.0 };
            let torque = self.gain * (self.p[1] - self.pushout).max(0.0);
            let spinning = if self.omega > 0.0 { 1.0 } else { 0.0 };
            self.omega = (self.omega + dt * (fx * self.radius - torque * spinning) / self.spin_inertia).max(0.0);
            self.v = (self.v - dt * fx / self.mass).max(0.0);
            self.p[0] += dt * (command - self.p[0]) / self.delay_lag;
            self.p[1] += dt * (self.p[0] - self.p[1]) / self.chamber_lag;
        }
    }
}
