//! The static roll-plane model of the 5-axle tractor-tank-semitrailer (thesis 3.2-3.3,
//! eqs. 3.1-3.10): three composite axles, each a sprung weight rolling about its roll
//! centre on an unsprung weight on dual tires.
//!
//! Sign conventions (ISO 8855, stated once and used everywhere): y left, z up; roll angles
//! positive right side down (rotation about +x); the lateral acceleration `a` (in g) is
//! positive toward +y (a left turn), so the vehicle rolls positive and the right-side
//! (negative-y) tires are the outside ones. Moments are about +x. The thesis' own roll sign
//! is the opposite (its eq. 3.3 reads F = W(a - θ)); the equations below are the thesis'
//! with θ -> -θ.
//!
//! Unknowns for a given trailer roll θ₃ (the thesis' 17 minus the explicit ones):
//! `[θs1, θs2, a, θu1, θu2, θu3, c1, c2, c3, w1, w2, w3]`: tractor sprung rolls, lateral
//! acceleration, unsprung rolls, mean spring compressions and mean tire compressions. The
//! tire lateral deflections (eq. 3.9-3.10) and the cargo c.g. (eq. 2.18) follow explicitly.
//! Per axle i four equations: sprung roll moment about the roll centre (3.1), unsprung roll
//! moment about its c.g. (3.6), spring-force sum (3.7) and tire-force sum (3.8).
//!
//! Small angles in the suspension and tire kinematics, as the thesis; the moments of the
//! sprung weights use the exact rotation `M = W[-y(cos θ - a sin θ) + e(sin θ + a cos θ)]`
//! (body-frame position (y, e) above the roll centre), which keeps the circular-tank identity
//! (liquid resultant through the tank centre) exact.
#![forbid(unsafe_code)]

use super::cargo::Compartment;
use super::hysteresis::{HysteresisState, Hysteretic};
use super::params::VehicleParams;
use super::RolloverError;
use crate::geometry::Vec2;

pub const N_UNKNOWNS: usize = 12;
pub const IDX_THETA_S1: usize = 0;
pub const IDX_THETA_S2: usize = 1;
pub const IDX_ACCEL: usize = 2;
pub const IDX_THETA_U: usize = 3;
pub const IDX_SPRING: usize = 6;
pub const IDX_TIRE: usize = 9;

/// A weight fixed on a sprung body at body-frame position (y, e) relative to the roll centre.
#[derive(Debug, Clone, Copy)]
pub struct Piece {
    /// N; negative for a load carried away through a joint.
    pub weight: f64,
    pub y: f64,
    /// Height above the roll centre in the body frame, m.
    pub e: f64,
}

/// Roll moment about the roll centre of a weight at body position (y, e) on a body rolled by
/// `roll`, under lateral acceleration `a` (g) and gravity scale `gravity` (1 in a turn,
/// cos α on the tilt table).
#[inline]
pub fn weight_moment(weight: f64, y: f64, e: f64, roll: f64, a: f64, gravity: f64) -> f64 {
    let (s, c) = roll.sin_cos();
    gravity * weight * (-y * (c - a * s) + e * (s + a * c))
}

/// One tire of a composite axle.
#[derive(Debug, Clone, Copy)]
pub struct Tire {
    /// Lateral position on the unsprung weight, m (+ left = inside of the turn).
    pub position: f64,
}

/// One composite axle with its sprung weight.
#[derive(Debug, Clone)]
pub struct AxleModel {
    pub name: String,
    pub spring_half_spread: f64,
    /// Roll centre above the unsprung c.g. (thesis Z_ui), m.
    pub roll_centre_above_unsprung: f64,
    pub unsprung_height: f64,
    pub tire_radius: f64,
    pub tire_vertical: f64,
    pub tire_lateral: f64,
    pub tire_camber: f64,
    /// Tires left to right (decreasing position).
    pub tires: Vec<Tire>,
    pub spring: Hysteretic,
    /// Vertical load the composite axle's suspension carries (thesis W_si, eq. 3.4), N.
    pub sprung_load: f64,
    pub unsprung_weight: f64,
    /// Fixed weights on the sprung body (including the joint shear loads).
    pub pieces: Vec<Piece>,
}

impl AxleModel {
    pub fn outside_tires(&self) -> impl Iterator<Item = &Tire> {
        self.tires.iter().filter(|t| t.position < 0.0)
    }
    pub fn inside_tires(&self) -> impl Iterator<Item = (usize, &Tire)> {
        self.tires.iter().enumerate().filter(|(_, t)| t.position > 0.0)
    }
}

/// The assembled roll-plane model.
#[derive(Debug)]
pub struct RollPlaneModel {
    pub axles: [AxleModel; 3],
    pub frame: Hysteretic,
    pub fifth_wheel: Hysteretic,
    pub compartments: Vec<Compartment>,
    /// Height of the tank-frame origin above roll centre 3 in the trailer body frame, m.
    pub tank_origin_above_roll_centre: f64,
    /// Fifth-wheel load W_f and frame shear force W_v (eq. 3.4), N.
    pub fifth_wheel_load: f64,
    pub frame_shear: f64,
    /// Total weight, N (residual scale).
    pub total_weight: f64,
}

/// Path-dependent element states at the last converged increment.
#[derive(Debug, Clone, Copy)]
pub struct ElementStates {
    /// [axle][left, right]
    pub springs: [[HysteresisState; 2]; 3],
    pub frame: HysteresisState,
    pub fifth_wheel: HysteresisState,
}

/// Everything computed at one (θ₃, x).
#[derive(Debug, Clone)]
pub struct Evaluation {
    pub residual: [f64; N_UNKNOWNS],
    /// [axle] tire loads, N, same order as `AxleModel::tires`.
    pub tire_loads: [Vec<f64>; 3],
    /// [axle] tire compressions, m (negative = lifted off).
    pub tire_compressions: [Vec<f64>; 3],
    /// [axle][left, right] spring compressions (m) and forces (N).
    pub spring_compressions: [[f64; 2]; 3],
    pub spring_forces: [[f64; 2]; 3],
    /// Twist (rad) and torque (N m) of frame and fifth wheel.
    pub frame_twist: f64,
    pub frame_torque: f64,
    pub fifth_wheel_twist: f64,
    pub fifth_wheel_torque: f64,
    /// Lateral deflection of the outside tires y_i, m (eq. 3.10).
    pub lateral_deflection: [f64; 3],
}

impl RollPlaneModel {
    pub fn new(params: &VehicleParams, compartments: Vec<Compartment>) -> Result<Self, RolloverError> {
        params.validate()?;
        let t = &params.tractor;
        let r = &params.trailer;
        let cargo_weight: f64 = compartments.iter().map(|c| c.weight_n).sum();
        for c in &compartments {
            if !c.weight_n.is_finite() || c.weight_n < 0.0 {
                return Err(RolloverError::InvalidParameter { what: "compartment weight (N)", value: c.weight_n, reason: "must be finite and >= 0" });
            }
        }
        // Pitch-plane statics (eq. 3.4): fifth-wheel load from the trailer lever rule.
        let l = r.kingpin_to_axle_group_m;
        let fifth_wheel_load = (r.empty_sprung_weight_n * (l - r.structure_cg_behind_kingpin_m)
            + compartments.iter().map(|c| c.weight_n * (l - c.x_behind_kingpin_m)).sum::<f64>())
            / l;
        let trailer_axle_load = r.empty_sprung_weight_n + cargo_weight - fifth_wheel_load;
        if !(fifth_wheel_load > 0.0) || !(trailer_axle_load > 0.0) {
            return Err(RolloverError::InvalidParameter { what: "fifth-wheel load (N)", value: fifth_wheel_load, reason: "the trailer c.g. must lie between kingpin and axle group" });
        }
        let wb = t.wheel_base_m;
        let w1 = t.sprung_weight_n * (wb - t.sprung_cg_behind_front_axle_m) / wb;
        let w2 = t.sprung_weight_n - w1;
        // shear force carried forward through the frame (fifth wheel ahead of the tandem)
        let frame_shear = fifth_wheel_load * t.fifth_wheel_ahead_of_tandem_m / wb;

        let mut axles: Vec<AxleModel> = Vec::with_capacity(3);
        for (i, a) in params.axles.iter().enumerate() {
            let rc = a.roll_centre_height_m;
            let mut tires = Vec::new();
            let b = a.inner_half_track_m;
            if a.dual_spacing_m > 0.0 {
                for p in [b + a.dual_spacing_m, b, -b, -b - a.dual_spacing_m] {
                    tires.push(Tire { position: p });
                }
            } else {
                tires.push(Tire { position: b });
                tires.push(Tire { position: -b });
            }
            let (pieces, load) = match i {
                0 => (vec![
                    Piece { weight: w1, y: 0.0, e: t.sprung_cg_height_m - rc },
                    Piece { weight: frame_shear, y: 0.0, e: t.frame_height_m - rc },
                ], w1 + frame_shear),
                1 => (vec![
                    Piece { weight: w2, y: 0.0, e: t.sprung_cg_height_m - rc },
                    Piece { weight: fifth_wheel_load, y: 0.0, e: t.fifth_wheel_height_m - rc },
                    Piece { weight: -frame_shear, y: 0.0, e: t.frame_height_m - rc },
                ], w2 + fifth_wheel_load - frame_shear),
                _ => (vec![
                    Piece { weight: r.empty_sprung_weight_n, y: 0.0, e: r.sprung_cg_height_m - rc },
                    Piece { weight: -fifth_wheel_load, y: 0.0, e: t.fifth_wheel_height_m - rc },
                ], trailer_axle_load),
            };
            axles.push(AxleModel {
                name: a.name.clone(),
                spring_half_spread: a.spring_half_spread_m,
                roll_centre_above_unsprung: rc - a.unsprung_cg_height_m,
                unsprung_height: a.unsprung_cg_height_m,
                tire_radius: a.tire_radius_m,
                tire_vertical: a.tire_vertical_n_per_m,
                tire_lateral: a.tire_lateral_n_per_m,
                tire_camber: a.tire_camber_moment_nm_per_rad,
                tires,
                spring: Hysteretic::spring(&a.spring_table, a.spring_friction_n, a.spring_decay_m)?,
                sprung_load: load,
                unsprung_weight: a.unsprung_weight_n,
                pieces,
            });
        }
        let axles: [AxleModel; 3] = axles.try_into().map_err(|_| RolloverError::InvalidParameter { what: "axles (count)", value: params.axles.len() as f64, reason: "need exactly 3" })?;
        let ft = &t.frame_torsion;
        let fw = &r.fifth_wheel_torsion;
        let total_weight = t.sprung_weight_n + r.empty_sprung_weight_n + cargo_weight + axles.iter().map(|a| a.unsprung_weight).sum::<f64>();
        Ok(Self {
            frame: Hysteretic::torsion(ft.stiffness_nm_per_rad, ft.lash_rad, ft.friction_nm, ft.decay_rad),
            fifth_wheel: Hysteretic::torsion(fw.stiffness_nm_per_rad, fw.lash_rad, fw.friction_nm, fw.decay_rad),
            tank_origin_above_roll_centre: r.tank_bottom_height_m - axles[2].roll_centre_above_unsprung - axles[2].unsprung_height,
            axles,
            compartments,
            fifth_wheel_load,
            frame_shear,
            total_weight,
        })
    }

    /// Upright static equilibrium (a = 0, all rolls 0) and the settled element states.
    pub fn upright(&self) -> Result<([f64; N_UNKNOWNS], ElementStates), RolloverError> {
        let mut x = [0.0; N_UNKNOWNS];
        let mut springs = [[self.frame.settled(0.0); 2]; 3];
        for (i, ax) in self.axles.iter().enumerate() {
            let c = ax.spring.backbone.inverse(0.5 * ax.sprung_load).ok_or(RolloverError::InvalidParameter {
                what: "spring_table (cannot carry half the sprung load per side, N)",
                value: 0.5 * ax.sprung_load,
                reason: "the backbone never reaches this force",
            })?;
            x[IDX_SPRING + i] = c;
            x[IDX_TIRE + i] = (ax.sprung_load + ax.unsprung_weight) / (ax.tire_vertical * ax.tires.len() as f64);
            springs[i] = [ax.spring.settled(c), ax.spring.settled(c)];
        }
        Ok((x, ElementStates { springs, frame: self.frame.settled(0.0), fifth_wheel: self.fifth_wheel.settled(0.0) }))
    }

    /// Cargo c.g.s (tank frame) at lateral acceleration `a` and trailer roll `theta3`.
    pub fn cargo_cgs(&self, a: f64, theta3: f64, out: &mut Vec<Vec2>) -> Result<(), RolloverError> {
        out.clear();
        for c in &self.compartments {
            out.push(c.cargo.cg(a, theta3)?);
        }
        Ok(())
    }

    /// Residuals of eqs. 3.1, 3.6, 3.7, 3.8 (scaled by the total weight) and the details.
    /// `tilt`: SAE J2180 tilt table (gravity scale cos α = 1/√(1+a²), a = tan α).
    pub fn evaluate(&self, theta3: f64, x: &[f64; N_UNKNOWNS], states: &ElementStates, cargo_cg: &[Vec2], tilt: bool) -> Evaluation {
        let a = x[IDX_ACCEL];
        let gravity = if tilt { 1.0 / (1.0 + a * a).sqrt() } else { 1.0 };
        let theta_s = [x[IDX_THETA_S1], x[IDX_THETA_S2], theta3];
        let frame_twist = theta_s[1] - theta_s[0];
        let fifth_twist = theta_s[2] - theta_s[1];
        let frame_torque = self.frame.force(&states.frame, frame_twist);
        let fifth_torque = self.fifth_wheel.force(&states.fifth_wheel, fifth_twist);
        // coupling torques on each sprung body (positive twist pulls the front body positive)
        let coupling = [frame_torque, fifth_torque - frame_torque, -fifth_torque];
        let scale = 1.0 / self.total_weight;
        let mut ev = Evaluation {
            residual: [0.0; N_UNKNOWNS],
            tire_loads: Default::default(),
            tire_compressions: Default::default(),
            spring_compressions: [[0.0; 2]; 3],
            spring_forces: [[0.0; 2]; 3],
            frame_twist,
            frame_torque,
            fifth_wheel_twist: fifth_twist,
            fifth_wheel_torque: fifth_torque,
            lateral_deflection: [0.0; 3],
        };
        for (i, ax) in self.axles.iter().enumerate() {
            let ts = theta_s[i];
            let tu = x[IDX_THETA_U + i];
            let c = x[IDX_SPRING + i];
            let w = x[IDX_TIRE + i];
            let s = ax.spring_half_spread;
            let rel = ts - tu;
            // eq. 3.2: left (+y) spring extends, right compresses under positive relative roll
            let d_left = c - s * rel;
            let d_right = c + s * rel;
            let f_left = ax.spring.force(&states.springs[i][0], d_left);
            let f_right = ax.spring.force(&states.springs[i][1], d_right);
            let zu = ax.roll_centre_above_unsprung;
            let spring_moment = s * (f_left - f_right) + (f_left + f_right) * zu * rel;
            // sprung weights (eq. 3.1, 3.5 terms M_vi, M_fi, M_l)
            let mut m_sprung: f64 = ax.pieces.iter().map(|p| weight_moment(p.weight, p.y, p.e, ts, a, gravity)).sum();
            if i == 2 {
                for (comp, cg) in self.compartments.iter().zip(cargo_cg) {
                    m_sprung += weight_moment(comp.weight_n, cg.y, self.tank_origin_above_roll_centre + cg.z, ts, a, gravity);
                }
            }
            m_sprung += spring_moment + coupling[i];
            // tires: eq. 3.8-3.10
            let axle_load = gravity * (ax.sprung_load + ax.unsprung_weight);
            let lateral_force = axle_load * a;
            let n_out = ax.outside_tires().count() as f64;
            let y_dev = lateral_force / (n_out * ax.tire_lateral);
            let mut loads = Vec::with_capacity(ax.tires.len());
            let mut comps = Vec::with_capacity(ax.tires.len());
            let mut sum_ft = 0.0;
            let mut m_tires = 0.0;
            for tire in &ax.tires {
                let d = w - tire.position * tu;
                let f = ax.tire_vertical * d.max(0.0);
                // outside tires: pressure centroid shifted inward by the lateral deflection
                let arm = tire.position + ax.tire_radius * tu + if tire.position < 0.0 { y_dev } else { 0.0 };
                m_tires += f * arm;
                sum_ft += f;
                loads.push(f);
                comps.push(d);
            }
            let m_camber = -n_out * ax.tire_camber * tu;
            // eq. 3.6: unsprung roll moment about its c.g.
            let lateral_at_rc = gravity * ax.sprung_load * (a + tu);
            let m_unsprung = -spring_moment + zu * lateral_at_rc + ax.unsprung_height * lateral_force + m_tires + m_camber;
            ev.residual[4 * i] = m_sprung * scale;
            ev.residual[4 * i + 1] = m_unsprung * scale;
            // eq. 3.7 (our roll sign): F_L + F_R = W_s (1 - a θu)
            ev.residual[4 * i + 2] = (f_left + f_right - gravity * ax.sprung_load * (1.0 - a * tu)) * scale;
            ev.residual[4 * i + 3] = (sum_ft - axle_load) * scale;
            ev.tire_loads[i] = loads;
            ev.tire_compressions[i] = comps;
            ev.spring_compressions[i] = [d_left, d_right];
            ev.spring_forces[i] = [f_left, f_right];
            ev.lateral_deflection[i] = y_dev;
        }
        ev
    }

    /// Element states after converging at (θ₃, x).
    pub fn advance_states(&self, theta3: f64, x: &[f64; N_UNKNOWNS], states: &ElementStates) -> ElementStates {
        let theta_s = [x[IDX_THETA_S1], x[IDX_THETA_S2], theta3];
        let mut next = *states;
        for (i, ax) in self.axles.iter().enumerate() {
            let rel = theta_s[i] - x[IDX_THETA_U + i];
            let c = x[IDX_SPRING + i];
            let s = ax.spring_half_spread;
            next.springs[i][0] = ax.spring.advance(&states.springs[i][0], c - s * rel);
            next.springs[i][1] = ax.spring.advance(&states.springs[i][1], c + s * rel);
        }
        next.frame = self.frame.advance(&states.frame, theta_s[1] - theta_s[0]);
        next.fifth_wheel = self.fifth_wheel.advance(&states.fifth_wheel, theta_s[2] - theta_s[1]);
        next
    }
}
