//! Transient (relaxation-length) slip: slip ratio and slip angle from contact-patch
//! velocities, finite at and near standstill, written as an ODE right-hand side.
//!
//! Model: the first-order "stretched string / single contact point" transient tire of
//! Pacejka (2012) section 7.2 (single contact point transient model; Pacejka & Besselink 1997),
//! written for the transient slips themselves:
//!
//! ```text
//!   sigma_kappa * d(kappa')/dt + |v_x| * kappa' = v_sx      v_sx = omega r_e - v_x
//!   sigma_alpha * d(lat')/dt   + |v_x| * lat'   = v_sy      v_sy = v_y (contact point)
//! ```
//!
//! `kappa'` is the transient slip ratio and `lat'` the transient lateral slip (tan of the
//! transient slip angle, alpha' = atan(lat')). In steady state at |v_x| > 0 they equal the
//! ISO slips `kappa = v_sx/|v_x|` and `tan(alpha) = v_y/|v_x|`; there is no division by
//! |v_x|, so nothing is singular at v_x = 0: at standstill `sigma * kappa'` is the carcass
//! deflection and the force is the carcass spring force (Kx/sigma_kappa) * deflection.
//!
//! Low-speed damping: at standstill the carcass spring alone makes an undamped wheel-spin
//! oscillation. As proposed by Bernard & Clover (1995, SAE 950311, "Tire modeling for
//! low-speed and high-speed calculations") and done in MF-Tyre below `VXLOW` (Pacejka 2012
//! MF-Tyre/MF-Swift low-speed treatment, the `k_Vlow` term), a viscous term is added to the slip used for the forces
//! and faded out with speed:
//!
//! ```text
//!   c_low(v_x) = c_carcass * t_damp * 0.5 (1 + cos(pi |v_x| / VXLOW))   for |v_x| < VXLOW, else 0
//!   kappa_eff  = kappa' + c_low_x * v_sx / Kx
//!   alpha_eff  = atan(lat' + c_low_y * v_sy / |Ky|)
//! ```
//!
//! so the damping force is `c_low * v_s` against the sliding velocity in the linear range.
//!
//! Relaxation lengths: from the file (PTX1-3, PTY1-2, MF 5.2) when they are non-zero, else
//! sigma = slip stiffness / carcass stiffness (Pacejka 2012 section 7.2: sigma_alpha = C_Falpha /
//! C_Fy), with the lateral carcass stiffness of Kang's Table 3.1 (876 kN/m).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::magic_formula::{LoadCoefficients, MagicFormula, TireForces};
use super::{finite, TireError};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Parameters of the transient slip model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct TransientSlipParams {
    /// Lateral carcass (tire lateral spring) stiffness C_Fy, N/m, for sigma_alpha = |Ky|/C_Fy
    /// when the file has no PTY coefficients. Default 876 kN/m: Kang (2001) Table 3.1
    /// "tire lateral spring rate" (reference/vehicle.md).
    pub lateral_carcass_stiffness: f64,
    /// Longitudinal carcass stiffness C_Fx, N/m, for sigma_kappa = Kx/C_Fx when the file has
    /// no PTX coefficients. Default 876 kN/m: (unverified) assumption that it equals the
    /// lateral rate (no open value found for this tire).
    pub longitudinal_carcass_stiffness: f64,
    /// Floor of both relaxation lengths, m (keeps the ODE finite as Fz -> 0). Default 0.02 m
    /// (numerical choice, about a tenth of sigma_alpha at the nominal load).
    pub min_relaxation_length: f64,
    /// Low-speed damping time t_damp, s: at standstill the damping coefficient is
    /// c_carcass * t_damp (N s/m). Default 0.02 s (numerical choice: c = 17.5 kN s/m, which
    /// damps the carcass-spring/wheel-spin mode of a 20-40 kg m^2 wheel end near critical).
    pub low_speed_damping_time: f64,
    /// Speed below which the damping fades in, m/s; `None` = the file's VXLOW.
    pub low_speed: Option<f64>,
    /// |kappa'| and |lat'| stop growing beyond this value (the forces are saturated there;
    /// it bounds the carcass deflection of a spinning wheel at standstill). Default 2.
    pub slip_state_limit: f64,
}

impl Default for TransientSlipParams {
    fn default() -> Self {
        Self {
            lateral_carcass_stiffness: 876.0e3,
            longitudinal_carcass_stiffness: 876.0e3,
            min_relaxation_length: 0.02,
            low_speed_damping_time: 0.02,
            low_speed: None,
            slip_state_limit: 2.0,
        }
    }
}

/// Velocities of one wheel in its wheel (W-axis) frame.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct ContactVelocity {
    /// Longitudinal velocity of the wheel centre along the wheel heading, m/s (+ forward).
    pub vx: f64,
    /// Lateral velocity of the contact point, m/s (+ to the wheel's left, +y).
    pub vy: f64,
    /// Wheel spin rate, rad/s (+ = rolling forward).
    pub omega: f64,
}

/// The two transient slip states of one tire (dimensionless).
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct TransientSlipState {
    /// Transient slip ratio kappa' (+ driving, - braking).
    pub kappa: f64,
    /// Transient lateral slip lat' = tan(alpha') (+ when sliding to the left).
    pub lateral: f64,
}

/// Everything one evaluation gives: state derivatives, the slips used and the forces.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct TransientSlipOutput {
    /// d/dt of the state, 1/s.
    pub derivative: TransientSlipState,
    /// Slip ratio passed to the Magic Formula (transient + low-speed damping), -.
    pub kappa: f64,
    /// Slip angle passed to the Magic Formula, rad.
    pub alpha: f64,
    /// Relaxation lengths used, m.
    pub sigma_kappa: f64,
    /// Lateral relaxation length at this load, m.
    pub sigma_alpha: f64,
    /// Effective rolling radius used for v_sx, m.
    pub rolling_radius: f64,
    /// The tire forces and moments at the lagged slips.
    pub forces: TireForces,
}

/// Transient slip model (parameters only; the state is owned by the caller).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TransientSlip {
    /// The relaxation parameters.
    pub params: TransientSlipParams,
}

impl TransientSlip {
    /// The model with these parameters.
    pub fn new(params: TransientSlipParams) -> Self {
        Self { params }
    }

    /// Relaxation lengths (sigma_kappa, sigma_alpha), m, at load `fz` and camber `gamma`.
    /// File form (MF 5.2): sigma_kappa = Fz (PTX1 + PTX2 dfz) exp(-PTX3 dfz) R0/Fz0' LSGKP,
    /// sigma_alpha = PTY1 sin(2 atan(Fz/(PTY2 Fz0'))) (1 - PKY3 |gamma|) R0 LFZO LSGAL.
    pub fn relaxation_lengths(&self, tire: &MagicFormula, fz: f64, gamma: f64) -> (f64, f64) {
        let c = tire.coefficients(fz, gamma, 1.0);
        self.relaxation_lengths_with(tire, &c, gamma)
    }

    /// [`Self::relaxation_lengths`] with precomputed coefficients (for Kx, Ky).
    fn relaxation_lengths_with(&self, tire: &MagicFormula, c: &LoadCoefficients, gamma: f64) -> (f64, f64) {
        let fz = c.fz();
        let p = &tire.props;
        let s = &p.scaling;
        let fz0 = p.nominal_load();
        let dfz = (fz - fz0) / fz0;
        let r0 = p.dimension.unloaded_radius;
        let lon = &p.longitudinal;
        let sigma_kappa = if lon.ptx1 != 0.0 {
            fz * (lon.ptx1 + lon.ptx2 * dfz) * (-lon.ptx3 * dfz).exp() * r0 / fz0 * s.lsgkp
        } else {
            c.kx().abs() / self.params.longitudinal_carcass_stiffness * s.lsgkp
        };
        let lat = &p.lateral;
        let sigma_alpha = if lat.pty1 != 0.0 && lat.pty2 != 0.0 {
            lat.pty1 * (2.0 * (fz / (lat.pty2 * fz0)).atan()).sin() * (1.0 - lat.pky3 * (gamma * s.lgay).abs()) * r0 * s.lfzo * s.lsgal
        } else {
            c.ky().abs() / self.params.lateral_carcass_stiffness * s.lsgal
        };
        let floor = self.params.min_relaxation_length;
        (sigma_kappa.abs().max(floor), sigma_alpha.abs().max(floor))
    }

    /// Steady-state slips for a velocity (the ODE's equilibrium) to start a simulation:
    /// kappa = v_sx/|v_x|, lat = v_y/|v_x|; an undeflected tire (0, 0) at v_x = 0.
    pub fn steady_state(&self, tire: &MagicFormula, v: &ContactVelocity, fz: f64) -> TransientSlipState {
        let speed = v.vx.abs();
        if speed == 0.0 {
            return TransientSlipState::default();
        }
        let limit = self.params.slip_state_limit;
        let re = tire.props.effective_rolling_radius(fz);
        TransientSlipState {
            kappa: ((v.omega * re - v.vx) / speed).clamp(-limit, limit),
            lateral: (v.vy / speed).clamp(-limit, limit),
        }
    }

    /// Low-speed damping fade factor 0.5 (1 + cos(pi |v_x|/VXLOW)) below VXLOW, else 0.
    fn low_speed_weight(&self, tire: &MagicFormula, vx: f64) -> f64 {
        let v_low = self.params.low_speed.unwrap_or(tire.props.model.vxlow);
        let speed = vx.abs();
        if v_low > 0.0 && speed < v_low {
            0.5 * (1.0 + (PI * speed / v_low).cos())
        } else {
            0.0
        }
    }

    /// Right-hand side and forces. `fz` normal load (N, <= 0 airborne), `gamma` camber (rad),
    /// `mu_road` road friction scale. Errors for non-finite inputs only.
    pub fn evaluate(
        &self,
        tire: &MagicFormula,
        state: &TransientSlipState,
        v: &ContactVelocity,
        fz: f64,
        gamma: f64,
        mu_road: f64,
    ) -> Result<TransientSlipOutput, TireError> {
        finite("kappa state", state.kappa)?;
        finite("lateral slip state", state.lateral)?;
        finite("vx", v.vx)?;
        finite("vy", v.vy)?;
        finite("omega", v.omega)?;
        finite("fz", fz)?;
        finite("gamma", gamma)?;
        if !(mu_road >= 0.0 && mu_road.is_finite()) {
            return Err(TireError::InvalidInput { name: "mu_road", value: mu_road, reason: "must be finite and >= 0" });
        }
        let re = tire.props.effective_rolling_radius(fz);
        let coefficients = tire.coefficients(fz, gamma, mu_road);
        let (sigma_kappa, sigma_alpha) = self.relaxation_lengths_with(tire, &coefficients, gamma);
        let speed = v.vx.abs();
        let v_sx = v.omega * re - v.vx;
        let v_sy = v.vy;
        let limit = self.params.slip_state_limit;
        let bound = |x: f64, rate: f64| {
            if (x >= limit && rate > 0.0) || (x <= -limit && rate < 0.0) {
                0.0
            } else {
                rate
            }
        };
        let derivative = TransientSlipState {
            kappa: bound(state.kappa, (v_sx - speed * state.kappa) / sigma_kappa),
            lateral: bound(state.lateral, (v_sy - speed * state.lateral) / sigma_alpha),
        };
        let weight = self.low_speed_weight(tire, v.vx);
        let (mut kappa, mut lateral) = (state.kappa, state.lateral);
        if weight > 0.0 && fz > 0.0 {
            let t = self.params.low_speed_damping_time * weight;
            let kx = coefficients.kx().abs().max(1.0);
            let ky = coefficients.ky().abs().max(1.0);
            kappa += self.params.longitudinal_carcass_stiffness * t * v_sx / kx;
            lateral += self.params.lateral_carcass_stiffness * t * v_sy / ky;
        }
        let alpha = lateral.atan();
        let forces = tire.forces_with(&coefficients, kappa, alpha);
        Ok(TransientSlipOutput { derivative, kappa, alpha, sigma_kappa, sigma_alpha, rolling_radius: re, forces })
    }
}
