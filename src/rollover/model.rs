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
#![deny(missing_docs)]

use super::cargo::Compartment;
use super::hysteresis::{HysteresisState, Hysteretic};
use super::composite::{CompositeAxle, RollPlaneVehicle};
use super::RolloverError;
use crate::geometry::Vec2;

/// Number of unknowns per increment, and their indices (module docs).
pub(crate) const N_UNKNOWNS: usize = 12;
pub(crate) const IDX_THETA_S1: usize = 0;
pub(crate) const IDX_THETA_S2: usize = 1;
pub(crate) const IDX_ACCEL: usize = 2;
pub(crate) const IDX_THETA_U: usize = 3;
pub(crate) const IDX_SPRING: usize = 6;
pub(crate) const IDX_TIRE: usize = 9;

/// A weight fixed on a sprung body at body-frame position (y, e) relative to the roll centre.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Piece {
    /// N; negative for a load carried away through a joint.
    pub(crate) weight: f64,
    /// Lateral body-frame position, m.
    pub(crate) y: f64,
    /// Height above the roll centre in the body frame, m.
    pub(crate) e: f64,
}

/// Roll moment about the roll centre of a weight at body position (y, e) on a body rolled by
/// `roll`, under lateral acceleration `a` (g) and gravity scale `gravity` (1 in a turn,
/// cos α on the tilt table).
#[inline]
pub(crate) fn weight_moment(weight: f64, y: f64, e: f64, roll: f64, a: f64, gravity: f64) -> f64 {
    let (s, c) = roll.sin_cos();
    gravity * weight * (-y * (c - a * s) + e * (s + a * c))
}

/// One tire of a composite axle.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tire {
    /// Lateral position on the unsprung weight, m (+ left = inside of the turn).
    pub(crate) position: f64,
}

/// One composite axle with its sprung weight.
#[derive(Debug, Clone)]
pub(crate) struct AxleModel {
    pub(crate) spring_half_spread: f64,
    /// Roll centre above the unsprung c.g. (thesis Z_ui), m.
    pub(crate) roll_centre_above_unsprung: f64,
    pub(crate) unsprung_height: f64,
    pub(crate) tire_radius: f64,
    pub(crate) tire_vertical: f64,
    pub(crate) tire_lateral: f64,
    pub(crate) tire_camber: f64,
    /// Tires left to right (decreasing position).
    pub(crate) tires: Vec<Tire>,
    pub(crate) spring: Hysteretic,
    /// Vertical load the composite axle's suspension carries (thesis W_si, eq. 3.4), N.
    pub(crate) sprung_load: f64,
    pub(crate) unsprung_weight: f64,
    /// Fixed weights on the sprung body (including the joint shear loads).
    pub(crate) pieces: Vec<Piece>,
}

impl AxleModel {
    pub(crate) fn outside_tires(&self) -> impl Iterator<Item = &Tire> {
        self.tires.iter().filter(|t| t.position < 0.0)
    }
}

/// Pitch-plane statics of the upright vehicle (eq. 3.4): the vertical loads of the roll planes.
#[derive(Debug, Clone, Copy)]
struct PitchPlaneLoads {
    /// Tractor sprung weight on the front and rear roll planes (lever rule), N.
    tractor_front: f64,
    tractor_rear: f64,
    /// Fifth-wheel load W_f (trailer lever rule about kingpin and axle group), N.
    fifth_wheel: f64,
    /// Shear force W_v carried forward through the frame (fifth wheel ahead of the rear group), N.
    frame_shear: f64,
    /// Trailer sprung weight and cargo on the trailer axle group, N.
    trailer_axles: f64,
}

impl PitchPlaneLoads {
    fn new(vehicle: &RollPlaneVehicle, compartments: &[Compartment], cargo_weight: f64) -> Result<Self, RolloverError> {
        let t = &vehicle.tractor;
        let r = &vehicle.trailer;
        let l = r.kingpin_to_axle_group_m;
        let fifth_wheel = (r.empty_sprung_weight_n * (l - r.structure_cg_behind_kingpin_m)
            + compartments.iter().map(|c| c.weight_n * (l - c.x_behind_kingpin_m)).sum::<f64>())
            / l;
        let trailer_axles = r.empty_sprung_weight_n + cargo_weight - fifth_wheel;
        if !(fifth_wheel > 0.0) || !(trailer_axles > 0.0) {
            return Err(RolloverError::InvalidParameter { what: "fifth-wheel load (N)", value: fifth_wheel, reason: "the trailer c.g. must lie between kingpin and axle group" });
        }
        let wb = t.wheel_base_m;
        let tractor_front = t.sprung_weight_n * (wb - t.sprung_cg_behind_front_axle_m) / wb;
        let tractor_rear = t.sprung_weight_n - tractor_front;
        let frame_shear = fifth_wheel * t.fifth_wheel_ahead_of_tandem_m / wb;
        Ok(Self { tractor_front, tractor_rear, fifth_wheel, frame_shear, trailer_axles })
    }

    /// Vertical load each composite axle's suspension carries (thesis W_si), N.
    fn sprung_loads(&self) -> [f64; 3] {
        [self.tractor_front + self.frame_shear, self.tractor_rear + self.fifth_wheel - self.frame_shear, self.trailer_axles]
    }
}

/// The composite axle's tires left to right: duals at b + d and b, or single tires at b.
fn composite_tires(a: &CompositeAxle) -> Vec<Tire> {
    let b = a.inner_half_track_m;
    let positions: Vec<f64> = if a.dual_spacing_m > 0.0 { vec![b + a.dual_spacing_m, b, -b, -b - a.dual_spacing_m] } else { vec![b, -b] };
    positions.into_iter().map(|position| Tire { position }).collect()
}

/// Heights above ground of the upright static equilibrium, m: the description's heights (at
/// free spring length) lowered by the spring and tire compressions under the load. Each
/// sprung body is rigid in pitch: a point sinks by the linear interpolation, along x, of the
/// sinkage at its supports (the tractor's front and rear composite axles; the trailer's
/// kingpin, which sinks with the tractor, and its axle group). The roll centre is fixed to the
/// sprung body (thesis 3.2: "located at a fixed distance beneath the sprung weight centre"),
/// so it sinks with the springs and the tires; the unsprung c.g. is the wheel centre and sinks
/// with the tires only (H_ui = R_i), and Z_ui = H_ri - H_ui shortens by the spring
/// compression (eq. 3.12 counts ΔZ_ui among the responses).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SettledHeights {
    /// Tractor sprung c.g.
    pub tractor_cg: f64,
    /// Frame at which the shear force acts (taken at the tractor c.g.).
    pub frame: f64,
    /// Fifth wheel / kingpin.
    pub fifth_wheel: f64,
    /// Empty trailer structure's c.g.
    pub trailer_cg: f64,
    /// Tank-frame origin (lowest point of the section) at the tank's mid-length.
    pub tank_bottom: f64,
    /// Roll centre H_ri per composite axle.
    pub roll_centre: [f64; 3],
    /// Unsprung c.g. H_ui per composite axle: the wheel centre, at the loaded tire radius.
    pub unsprung_cg: [f64; 3],
    /// Loaded tire radius R_i (axle-centre height) per composite axle.
    pub tire_radius: [f64; 3],
}

impl SettledHeights {
    /// Height of the whole upright vehicle's c.g. (sprung weights, cargo, unsprung weights)
    /// and its weight, N, with `cargo_weight` (N) whose c.g. is `cargo_cg_z` above the tank-frame
    /// origin: the h of the rigid-vehicle limit t / h.
    pub fn vehicle_cg_height(&self, vehicle: &RollPlaneVehicle, cargo_weight: f64, cargo_cg_z: f64) -> (f64, f64) {
        let mut wh = vehicle.tractor.sprung_weight_n * self.tractor_cg
            + vehicle.trailer.empty_sprung_weight_n * self.trailer_cg
            + cargo_weight * (self.tank_bottom + cargo_cg_z);
        let mut w = vehicle.tractor.sprung_weight_n + vehicle.trailer.empty_sprung_weight_n + cargo_weight;
        for (a, z) in vehicle.axles.iter().zip(self.unsprung_cg) {
            wh += a.unsprung_weight_n * z;
            w += a.unsprung_weight_n;
        }
        (wh / w, w)
    }

    fn new(vehicle: &RollPlaneVehicle, springs: &[Hysteretic], tires: &[Vec<Tire>], sprung_loads: &[f64; 3]) -> Result<Self, RolloverError> {
        let mut tire_compression = [0.0; 3];
        let mut sinkage = [0.0; 3];
        for (i, a) in vehicle.axles.iter().enumerate() {
            let spring = springs[i].backbone.inverse(0.5 * sprung_loads[i]).ok_or(RolloverError::InvalidParameter {
                what: "spring_table (cannot carry half the sprung load per side, N)",
                value: 0.5 * sprung_loads[i],
                reason: "the backbone never reaches this force",
            })?;
            tire_compression[i] = (sprung_loads[i] + a.unsprung_weight_n) / (a.tire_vertical_n_per_m * tires[i].len() as f64);
            sinkage[i] = spring + tire_compression[i];
        }
        let t = &vehicle.tractor;
        let r = &vehicle.trailer;
        let tractor_at = |behind_front: f64| sinkage[0] + (sinkage[1] - sinkage[0]) * behind_front / t.wheel_base_m;
        let kingpin = tractor_at(t.wheel_base_m - t.fifth_wheel_ahead_of_tandem_m);
        let trailer_at = |behind_kingpin: f64| kingpin + (sinkage[2] - kingpin) * behind_kingpin / r.kingpin_to_axle_group_m;
        let tractor_cg = tractor_at(t.sprung_cg_behind_front_axle_m);
        let roll_centre: [f64; 3] = std::array::from_fn(|i| vehicle.axles[i].roll_centre_height_m - sinkage[i]);
        let tire_radius: [f64; 3] = std::array::from_fn(|i| vehicle.axles[i].free_tire_radius_m - tire_compression[i]);
        Ok(Self {
            tractor_cg: t.sprung_cg_height_m - tractor_cg,
            frame: t.frame_height_m - tractor_cg,
            fifth_wheel: t.fifth_wheel_height_m - kingpin,
            trailer_cg: r.sprung_cg_height_m - trailer_at(r.structure_cg_behind_kingpin_m),
            tank_bottom: r.tank_bottom_height_m - trailer_at(0.5 * r.tank_length_m - r.tank_front_ahead_of_kingpin_m),
            roll_centre,
            unsprung_cg: tire_radius,
            tire_radius,
        })
    }
}

/// The assembled roll-plane model.
#[derive(Debug)]
pub struct RollPlaneModel {
    pub(crate) axles: [AxleModel; 3],
    pub(crate) frame: Hysteretic,
    pub(crate) fifth_wheel: Hysteretic,
    pub(crate) compartments: Vec<Compartment>,
    /// Height of the tank-frame origin above roll centre 3 in the trailer body frame, m.
    pub(crate) tank_origin_above_roll_centre: f64,
    /// Fifth-wheel load W_f (eq. 3.4), N.
    pub fifth_wheel_load: f64,
    /// Frame shear force W_v (eq. 3.4), N.
    pub frame_shear: f64,
    /// Total weight, N (residual scale).
    pub total_weight: f64,
    /// Heights of the upright static equilibrium.
    pub heights: SettledHeights,
}

/// Path-dependent element states at the last converged increment.
#[derive(Debug, Clone, Copy)]
pub(crate) struct ElementStates {
    /// [axle][left, right]
    pub(crate) springs: [[HysteresisState; 2]; 3],
    pub(crate) frame: HysteresisState,
    pub(crate) fifth_wheel: HysteresisState,
}

/// Everything computed at one (θ₃, x).
#[derive(Debug, Clone)]
pub(crate) struct Evaluation {
    pub(crate) residual: [f64; N_UNKNOWNS],
    /// [axle] tire loads, N, same order as `AxleModel::tires`.
    pub(crate) tire_loads: [Vec<f64>; 3],
    /// [axle] tire compressions, m (negative = lifted off).
    pub(crate) tire_compressions: [Vec<f64>; 3],
    /// [axle][left, right] spring compressions (m) and forces (N).
    pub(crate) spring_compressions: [[f64; 2]; 3],
    pub(crate) spring_forces: [[f64; 2]; 3],
    /// Torque of the frame and of the fifth wheel, N m.
    pub(crate) frame_torque: f64,
    pub(crate) fifth_wheel_torque: f64,
    /// Lateral deflection of the outside tires y_i, m (eq. 3.10).
    pub(crate) lateral_deflection: [f64; 3],
}

impl RollPlaneModel {
    /// Assemble the model of `vehicle` carrying `compartments`: the pitch-plane load split
    /// (eq. 3.4), the composite axles' springs and tires, and the heights settled under the
    /// load ([`SettledHeights`]).
    pub fn new(vehicle: &RollPlaneVehicle, compartments: Vec<Compartment>) -> Result<Self, RolloverError> {
        vehicle.validate()?;
        let t = &vehicle.tractor;
        let r = &vehicle.trailer;
        for c in &compartments {
            if !c.weight_n.is_finite() || c.weight_n < 0.0 {
                return Err(RolloverError::InvalidParameter { what: "compartment weight (N)", value: c.weight_n, reason: "must be finite and >= 0" });
            }
        }
        let cargo_weight: f64 = compartments.iter().map(|c| c.weight_n).sum();
        let loads = PitchPlaneLoads::new(vehicle, &compartments, cargo_weight)?;
        let springs = vehicle.axles.iter().map(|a| Hysteretic::spring(&a.spring_table, a.spring_friction_n, a.spring_decay_m)).collect::<Result<Vec<_>, _>>()?;
        let tires: Vec<Vec<Tire>> = vehicle.axles.iter().map(composite_tires).collect();
        let sprung_loads = loads.sprung_loads();
        let heights = SettledHeights::new(vehicle, &springs, &tires, &sprung_loads)?;
        let (w1, w2) = (loads.tractor_front, loads.tractor_rear);
        let (fifth_wheel_load, frame_shear) = (loads.fifth_wheel, loads.frame_shear);
        let mut axles: Vec<AxleModel> = Vec::with_capacity(3);
        for (i, ((a, spring), tires)) in vehicle.axles.iter().zip(springs).zip(tires).enumerate() {
            let rc = heights.roll_centre[i];
            let pieces = match i {
                0 => vec![
                    Piece { weight: w1, y: 0.0, e: heights.tractor_cg - rc },
                    Piece { weight: frame_shear, y: 0.0, e: heights.frame - rc },
                ],
                1 => vec![
                    Piece { weight: w2, y: 0.0, e: heights.tractor_cg - rc },
                    Piece { weight: fifth_wheel_load, y: 0.0, e: heights.fifth_wheel - rc },
                    Piece { weight: -frame_shear, y: 0.0, e: heights.frame - rc },
                ],
                _ => vec![
                    Piece { weight: r.empty_sprung_weight_n, y: 0.0, e: heights.trailer_cg - rc },
                    Piece { weight: -fifth_wheel_load, y: 0.0, e: heights.fifth_wheel - rc },
                ],
            };
            axles.push(AxleModel {
                spring_half_spread: a.spring_half_spread_m,
                roll_centre_above_unsprung: rc - heights.unsprung_cg[i],
                unsprung_height: heights.unsprung_cg[i],
                tire_radius: heights.tire_radius[i],
                tire_vertical: a.tire_vertical_n_per_m,
                tire_lateral: a.tire_lateral_n_per_m,
                tire_camber: a.tire_camber_moment_nm_per_rad,
                tires,
                spring,
                sprung_load: sprung_loads[i],
                unsprung_weight: a.unsprung_weight_n,
                pieces,
            });
        }
        let axles: [AxleModel; 3] = axles.try_into().map_err(|_| RolloverError::InvalidParameter { what: "axles (count)", value: vehicle.axles.len() as f64, reason: "need exactly 3" })?;
        let ft = &t.frame_torsion;
        let fw = &r.fifth_wheel_torsion;
        let total_weight = t.sprung_weight_n + r.empty_sprung_weight_n + cargo_weight + axles.iter().map(|a| a.unsprung_weight).sum::<f64>();
        Ok(Self {
            frame: Hysteretic::torsion(ft.stiffness, ft.lash, ft.friction, ft.friction_decay),
            fifth_wheel: Hysteretic::torsion(fw.stiffness, fw.lash, fw.friction, fw.friction_decay),
            tank_origin_above_roll_centre: heights.tank_bottom - heights.roll_centre[2],
            axles,
            compartments,
            fifth_wheel_load,
            frame_shear,
            total_weight,
            heights,
        })
    }

    /// Upright static equilibrium (a = 0, all rolls 0) and the settled element states.
    pub(crate) fn upright(&self) -> Result<([f64; N_UNKNOWNS], ElementStates), RolloverError> {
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
    pub(crate) fn cargo_cgs(&self, a: f64, theta3: f64, out: &mut Vec<Vec2>) -> Result<(), RolloverError> {
        out.clear();
        for c in &self.compartments {
            out.push(c.cargo.cg(a, theta3)?);
        }
        Ok(())
    }

    /// Residuals of eqs. 3.1, 3.6, 3.7, 3.8 (scaled by the total weight) and the details.
    /// `tilt`: SAE J2180 tilt table (gravity scale cos α = 1/√(1+a²), a = tan α).
    pub(crate) fn evaluate(&self, theta3: f64, x: &[f64; N_UNKNOWNS], states: &ElementStates, cargo_cg: &[Vec2], tilt: bool) -> Evaluation {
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
            frame_torque,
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
    pub(crate) fn advance_states(&self, theta3: f64, x: &[f64; N_UNKNOWNS], states: &ElementStates) -> ElementStates {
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::catalog;
    use crate::rollover::{build_compartments, cleanbore, CargoModel, LoadMode};
    use crate::vehicle::params::VehicleParams;

    fn default_model(vehicle: &RollPlaneVehicle) -> RollPlaneModel {
        let section = catalog::section("circular").unwrap();
        let comps = build_compartments(vehicle, &section, &cleanbore(vehicle, 0.6), LoadMode::VariableLoad, CargoModel::EquivalentRigid).unwrap();
        RollPlaneModel::new(vehicle, comps).unwrap()
    }

    #[test]
    fn settled_roll_centre_sinks_with_the_body_and_the_unsprung_cg_with_the_tires() {
        let v = RollPlaneVehicle::from_vehicle(&VehicleParams::default()).unwrap();
        let m = default_model(&v);
        let h = &m.heights;
        for (i, (a, ax)) in v.axles.iter().zip(&m.axles).enumerate() {
            let tire_sinkage = a.free_tire_radius_m - h.tire_radius[i];
            let body_sinkage = a.roll_centre_height_m - h.roll_centre[i];
            // lash plus the static spring compression: several cm on every axle
            assert!(tire_sinkage > 0.005 && body_sinkage > tire_sinkage + 0.02, "axle {i}: {tire_sinkage} {body_sinkage}");
            assert_eq!(h.unsprung_cg[i], h.tire_radius[i]);
            assert_eq!(ax.unsprung_height, h.tire_radius[i]);
            assert!((ax.roll_centre_above_unsprung + ax.unsprung_height - h.roll_centre[i]).abs() < 1e-15);
        }
    }
}
