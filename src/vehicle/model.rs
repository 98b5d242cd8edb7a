//! Right-hand side of the dynamic tractor-tank-semitrailer model (issue 5 items 1, 3, 5, 6).
//!
//! `VehicleModel::derivatives(t, state, inputs) -> state_dot` knows nothing of integrators or
//! FMI. Equations, their sources and the approximations are in docs/vehicle-model.md.
//!
//! Bodies: tractor and semitrailer sprung masses, each a 6-DOF rigid body (Newton-Euler about
//! its sprung c.g., body-frame velocities, Z-Y-X Euler angles), joined at the kingpin by an
//! exact translational constraint whose force is solved at every evaluation (a 3x3 system,
//! Baumgarte-stabilised); pitch and articulation are free, roll is coupled by the fifth-wheel +
//! trailer-structure torsional spring-damper. Axles: bounce and roll DOFs each (earth
//! vertical), following their body in the ground plane (their horizontal inertia is added to
//! the body's mass matrix at the roll centre). Wheel ends: spin. Brakes (`vehicle::brake`): a
//! chamber lag per wheel end fed by the delayed treadle (an input) or the ABS override. Cargo: `CargoSource` (rigid or quasi-static liquid) with a filtered tank
//! acceleration. Speed: free, or a PI drive-torque controller on the driven axles.
#![forbid(unsafe_code)]

use crate::slosh::SloshError;
use crate::vehicle::brake::BrakeSystem;
use crate::vehicle::bodies::*;
use crate::vehicle::cargo_link::{CargoSource, CargoState};
use crate::vehicle::params::{Unit, VehicleParams};
use crate::vehicle::suspension::{tandem_side_forces, TandemSharing};
use crate::vehicle::tire_force::TireForceModel;

const G: f64 = crate::STANDARD_GRAVITY;

/// Speed mode (issue 5 item 6).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SpeedMode {
    /// No drive torque: rolling and braking.
    Free,
    /// PI drive controller on the driven axles holding the tractor's forward speed (m/s).
    Constant { target: f64 },
}

/// Inputs at one instant.
#[derive(Debug, Clone, PartialEq)]
pub struct VehicleInputs {
    /// Road-wheel steer angle of the steered axle, rad, positive = left turn (about +z).
    pub steer: f64,
    /// Brake treadle (application) pressure, Pa (gauge).
    pub treadle_pressure: f64,
    /// Per-wheel-end pressure commands (Pa) that replace the delayed treadle where `Some`
    /// (ABS; they act at the wheel end's modulator, downstream of the transport delay).
    /// Wheel-end order: axle 0 left, axle 0 right, axle 1 left, ...
    pub pressure_override: Vec<Option<f64>>,
    /// The treadle pressure as it reaches each axle, `p_treadle(t - T_d,axle)`, Pa: the
    /// transport delay's output, which the caller computes from the treadle's history
    /// (`simulation::stepper` does, with `vehicle::brake`). Empty: the treadle has been held
    /// at `treadle_pressure` since t = -infinity (steady state; equilibrium, tests).
    pub delayed_treadle: Vec<f64>,
}

impl VehicleInputs {
    pub fn new(steer: f64, treadle_pressure: f64) -> Self {
        Self { steer, treadle_pressure, pressure_override: Vec::new(), delayed_treadle: Vec::new() }
    }
}

/// Errors of the right-hand side.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    #[error("state has {got} entries, the model needs {expected}")]
    StateLength { got: usize, expected: usize },
    #[error("non-finite {what} = {value}")]
    NonFinite { what: &'static str, value: f64 },
    #[error("{body} {angle} = {value} rad is outside the model's valid range (|angle| <= {limit} rad)")]
    OutOfValidRange { body: &'static str, angle: &'static str, value: f64, limit: f64 },
    #[error("singular {what} matrix")]
    Singular { what: &'static str },
    #[error("cargo: {0}")]
    Cargo(#[from] SloshError),
    #[error("static equilibrium did not converge: residual {residual} after {iterations} iterations")]
    NoEquilibrium { residual: f64, iterations: usize },
    #[error("parameters: {0}")]
    Params(#[from] crate::vehicle::params::ParamsError),
    #[error("brakes: {0}")]
    Brake(#[from] crate::vehicle::brake::BrakeError),
}

/// Index layout of the state vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Layout {
    pub axles: usize,
}

impl Layout {
    /// Body `b` (0 tractor, 1 trailer): X, Y, Z (earth, m, of the sprung c.g.), roll, pitch,
    /// yaw (rad), u, v, w (m/s body frame), p, q, r (rad/s body frame).
    pub fn body(&self, b: usize) -> usize {
        12 * b
    }
    /// Axle `i`: centre height above ground (m), roll (rad, absolute), their rates.
    pub fn axle(&self, i: usize) -> usize {
        24 + 4 * i
    }
    /// Wheel-end spin speed, rad/s (`k = 2 i` left, `2 i + 1` right).
    pub fn wheel(&self, k: usize) -> usize {
        24 + 4 * self.axles + k
    }
    /// Brake chamber pressure of wheel end `k`, Pa (gauge).
    pub fn brake(&self, k: usize) -> usize {
        24 + 6 * self.axles + k
    }
    /// Filtered tank kinematic acceleration (tank frame, m/s2), 3 entries.
    pub fn cargo_filter(&self) -> usize {
        24 + 8 * self.axles
    }
    /// Integral of the speed error (m), for the constant-speed controller.
    pub fn speed_integral(&self) -> usize {
        24 + 8 * self.axles + 3
    }
    /// Interleaf friction state (N) of the spring on side s of axle i, `k = 2 i + s` (s 0 left,
    /// 1 right; an equalised tandem uses its front axle's).
    pub fn friction(&self, k: usize) -> usize {
        24 + 8 * self.axles + 4 + k
    }
    pub fn len(&self) -> usize {
        24 + 10 * self.axles + 4
    }
}

/// Everything computed in one evaluation (state derivative plus the outputs' ingredients).
#[derive(Debug, Clone)]
pub struct Evaluation {
    pub state_dot: Vec<f64>,
    /// Tire normal load per wheel end, N.
    pub wheel_fz: Vec<f64>,
    /// Longitudinal slip per wheel end.
    pub wheel_slip: Vec<f64>,
    /// Slip angle per wheel end, rad.
    pub wheel_slip_angle: Vec<f64>,
    /// Effective rolling radius per wheel end, m: free radius - deflection / 3.
    pub wheel_rolling_radius: Vec<f64>,
    /// Tire forces per wheel end in the heading (yaw-only) frame, N.
    pub wheel_force: Vec<[f64; 2]>,
    /// Body-frame kinematic acceleration of each sprung c.g. (tractor, empty-trailer c.g.), m/s2.
    pub body_accel: [V3; 2],
    /// Kingpin force on the trailer (earth frame), N.
    pub kingpin_force: V3,
    /// Cargo state used in this evaluation.
    pub cargo: CargoState,
    /// Actual tank kinematic acceleration at the tank origin (tank frame), m/s2.
    pub tank_accel: V3,
    /// Total drive torque, N m.
    pub drive_torque: f64,
}

/// Body-frame geometry precomputed from the parameters.
#[derive(Debug, Clone)]
struct AxleGeom {
    body: usize,
    /// axle centre (free geometry) relative to the body origin, body frame
    x_rel: f64,
    z_centre_rel: f64,
    z_rc_rel: f64,
    z_ground_rel: f64,
}

/// The vehicle right-hand side.
pub struct VehicleModel<T: TireForceModel> {
    pub params: VehicleParams,
    pub tire: T,
    pub cargo: Box<dyn CargoSource>,
    /// Road friction scale.
    pub mu: f64,
    pub speed_mode: SpeedMode,
    pub layout: Layout,
    /// The air brakes (delay, chamber lag, torque) of `params`.
    pub brakes: BrakeSystem,
    geom: Vec<AxleGeom>,
    kingpin: [V3; 2],
    tank_origin: V3,
    tandem_of: Vec<Option<(usize, TandemSharing, usize)>>,
}

fn check_finite(what: &'static str, v: f64) -> Result<(), ModelError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(ModelError::NonFinite { what, value: v })
    }
}

impl<T: TireForceModel> VehicleModel<T> {
    pub fn new(params: VehicleParams, tire: T, cargo: Box<dyn CargoSource>, mu: f64, speed_mode: SpeedMode) -> Result<Self, ModelError> {
        params.validate()?;
        if !(mu > 0.0 && mu.is_finite()) {
            return Err(ModelError::NonFinite { what: "road.mu (must be > 0)", value: mu });
        }
        let body_ref = |u: Unit| match u {
            Unit::Tractor => &params.tractor,
            Unit::Trailer => &params.trailer,
        };
        let r0 = params.tire.free_radius;
        let geom = params
            .axles
            .iter()
            .map(|a| {
                let s = body_ref(a.unit);
                AxleGeom {
                    body: if a.unit == Unit::Tractor { 0 } else { 1 },
                    x_rel: a.x - s.cg_x,
                    z_centre_rel: r0 - s.cg_height,
                    z_rc_rel: a.roll_centre_height - s.cg_height,
                    z_ground_rel: -s.cg_height,
                }
            })
            .collect();
        let fw = &params.fifth_wheel;
        let kingpin = [
            [fw.x - params.tractor.cg_x, 0.0, fw.height - params.tractor.cg_height],
            [-params.trailer.cg_x, 0.0, fw.height - params.trailer.cg_height],
        ];
        let tank_origin = [params.tank.x - params.trailer.cg_x, 0.0, params.tank.bottom_height - params.trailer.cg_height];
        let mut tandem_of = vec![None; params.axles.len()];
        for (front, sharing) in &params.tandems {
            tandem_of[*front] = Some((*front, *sharing, 0));
            tandem_of[front + 1] = Some((*front, *sharing, 1));
        }
        if let SpeedMode::Constant { target } = speed_mode {
            check_finite("speed.initial", target)?;
        }
        let layout = Layout { axles: params.axles.len() };
        let brakes = BrakeSystem::new(params.brake_params())?;
        Ok(Self { params, tire, cargo, mu, speed_mode, layout, brakes, geom, kingpin, tank_origin, tandem_of })
    }

    /// Total mass including cargo, kg.
    pub fn total_mass(&self) -> f64 {
        self.params.empty_mass() + self.cargo.mass()
    }

    /// Kingpin positions in each body frame (tractor, trailer), m.
    pub fn kingpin_points(&self) -> [V3; 2] {
        self.kingpin
    }

    /// Tank origin in the trailer body frame, m.
    pub fn tank_origin(&self) -> V3 {
        self.tank_origin
    }

    /// `state_dot = f(t, state, inputs)`.
    pub fn derivatives(&self, t: f64, state: &[f64], inputs: &VehicleInputs) -> Result<Vec<f64>, ModelError> {
        Ok(self.evaluate(t, state, inputs)?.state_dot)
    }

    /// Full evaluation of the right-hand side.
    pub fn evaluate(&self, _t: f64, x: &[f64], inputs: &VehicleInputs) -> Result<Evaluation, ModelError> {
        let lay = self.layout;
        let p = &self.params;
        let na = p.axles.len();
        let nw = 2 * na;
        if x.len() != lay.len() {
            return Err(ModelError::StateLength { got: x.len(), expected: lay.len() });
        }
        for &v in x {
            check_finite("state entry", v)?;
        }
        check_finite("steer", inputs.steer)?;
        check_finite("brake.treadle_pressure", inputs.treadle_pressure)?;
        let names = ["tractor", "trailer"];
        for b in 0..2 {
            let o = lay.body(b);
            for (k, ang) in [(3, "roll"), (4, "pitch")] {
                if x[o + k].abs() > p.max_body_angle {
                    return Err(ModelError::OutOfValidRange { body: names[b], angle: ang, value: x[o + k], limit: p.max_body_angle });
                }
            }
        }
        let mut dx = vec![0.0; lay.len()];

        // --- body kinematics
        let mut rot = [[[0.0; 3]; 3]; 2];
        let mut vel = [[0.0; 3]; 2];
        let mut omg = [[0.0; 3]; 2];
        for b in 0..2 {
            let o = lay.body(b);
            rot[b] = rotation(x[o + 3], x[o + 4], x[o + 5]);
            vel[b] = [x[o + 6], x[o + 7], x[o + 8]];
            omg[b] = [x[o + 9], x[o + 10], x[o + 11]];
            let ve = mat_vec(&rot[b], vel[b]);
            dx[o] = ve[0];
            dx[o + 1] = ve[1];
            dx[o + 2] = ve[2];
            let er = euler_rates(x[o + 3], x[o + 4], omg[b]);
            dx[o + 3] = er[0];
            dx[o + 4] = er[1];
            dx[o + 5] = er[2];
        }
        // heading frame -> body frame rotation: R^T Rz(yaw) = (Ry Rx)^T (once per body)
        let rp = [
            rotation(x[lay.body(0) + 3], x[lay.body(0) + 4], 0.0),
            rotation(x[lay.body(1) + 3], x[lay.body(1) + 4], 0.0),
        ];
        let heading_to_body = |b: usize, f: V3| -> V3 { mat_t_vec(&rp[b], f) };
        let body_to_heading = |b: usize, v: V3| -> V3 { mat_vec(&rp[b], v) };

        // --- mass properties
        let cf = lay.cargo_filter();
        let trailer_roll = x[lay.body(1) + 3];
        let trailer_pitch = x[lay.body(1) + 4];
        let cargo = self.cargo.state([x[cf], x[cf + 1], x[cf + 2]], trailer_roll, trailer_pitch)?;
        let mut mp = [MassProperties::zero(), MassProperties::zero()];
        for (b, s) in [&p.tractor, &p.trailer].iter().enumerate() {
            let i = [[s.inertia[0], 0.0, s.inertia_xz], [0.0, s.inertia[1], 0.0], [s.inertia_xz, 0.0, s.inertia[2]]];
            mp[b].add_part(s.mass, [0.0; 3], &i);
        }
        let cargo_cg_body = add(self.tank_origin, cargo.cg);
        if cargo.mass > 0.0 {
            mp[1].add_part(cargo.mass, cargo_cg_body, &cargo.inertia_cg);
        }
        let mut mm = [mp[0].matrix(), mp[1].matrix()];
        let mut gen = [[0.0; 6]; 2];
        for b in 0..2 {
            let bias = mp[b].bias(vel[b], omg[b]);
            for k in 0..6 {
                gen[b][k] = -bias[k];
            }
            // gravity on the sprung mass (+ cargo) at its c.g.
            let g_body = mat_t_vec(&rot[b], [0.0, 0.0, -G]);
            add6(&mut gen[b], wrench(scale(mp[b].mass, g_body), mp[b].cg()));
        }
        for (i, a) in p.axles.iter().enumerate() {
            let gm = &self.geom[i];
            let r = [gm.x_rel, 0.0, gm.z_rc_rel];
            add_horizontal_point_mass(&mut mm[gm.body], a.unsprung_mass, r);
            let b = gm.body;
            let c = point_bias_accel(omg[b], vel[b], r);
            add6(&mut gen[b], wrench([-a.unsprung_mass * c[0], -a.unsprung_mass * c[1], 0.0], r));
        }

        // --- suspension compressions
        let mut comp = vec![[0.0; 2]; na]; // [left, right]
        let mut comp_rate = vec![[0.0; 2]; na];
        let mut top_pts = vec![[[0.0; 3]; 2]; na];
        for (i, a) in p.axles.iter().enumerate() {
            let gm = &self.geom[i];
            let b = gm.body;
            let ob = lay.body(b);
            let oa = lay.axle(i);
            let (za, phia, zad, phiad) = (x[oa], x[oa + 1], x[oa + 2], x[oa + 3]);
            for s in 0..2 {
                let ys = if s == 0 { 0.5 * a.spring_spread } else { -0.5 * a.spring_spread };
                let pt = [gm.x_rel, ys, gm.z_centre_rel];
                top_pts[i][s] = pt;
                let ztop = x[ob + 2] + mat_vec(&rot[b], pt)[2];
                let ztop_rate = mat_vec(&rot[b], add(vel[b], cross(omg[b], pt)))[2];
                let zbot = za + ys * phia.sin();
                let zbot_rate = zad + ys * phia.cos() * phiad;
                comp[i][s] = zbot - ztop;
                comp_rate[i][s] = zbot_rate - ztop_rate;
            }
        }
        let mut spring_force = vec![[0.0; 2]; na];
        for i in 0..na {
            match self.tandem_of[i] {
                Some((front, sharing, 0)) => {
                    for s in 0..2 {
                        let (kf, kr) = (lay.friction(2 * front + s), lay.friction(2 * (front + 1) + s));
                        let (f, df) = tandem_side_forces(
                            &p.axles[front].spring,
                            sharing,
                            [comp[front][s], comp[front + 1][s]],
                            [comp_rate[front][s], comp_rate[front + 1][s]],
                            [x[kf], x[kr]],
                        );
                        spring_force[front][s] = f[0];
                        spring_force[front + 1][s] = f[1];
                        dx[kf] = df[0];
                        dx[kr] = df[1];
                    }
                }
                Some(_) => {}
                None => {
                    for s in 0..2 {
                        let kf = lay.friction(2 * i + s);
                        let sp = &p.axles[i].spring;
                        spring_force[i][s] = sp.force(comp[i][s], comp_rate[i][s], x[kf]);
                        dx[kf] = sp.friction_rate(comp[i][s], comp_rate[i][s], x[kf]);
                    }
                }
            }
        }

        // --- drive torque
        let u_tractor = x[lay.body(0) + 6];
        let m_total = self.total_mass();
        let n_driven = p.axles.iter().filter(|a| a.driven).count() * 2;
        let r0 = p.tire.free_radius;
        let drive_torque = match self.speed_mode {
            SpeedMode::Free => 0.0,
            SpeedMode::Constant { target } => {
                let e = target - u_tractor;
                dx[lay.speed_integral()] = e;
                m_total * r0 * (p.speed_controller.kp * e + p.speed_controller.ki * x[lay.speed_integral()])
            }
        };

        // --- wheels, tires, axles
        let mut wheel_fz = vec![0.0; nw];
        let mut wheel_slip = vec![0.0; nw];
        let mut wheel_alpha = vec![0.0; nw];
        let mut wheel_r_eff = vec![0.0; nw];
        let mut wheel_force = vec![[0.0; 2]; nw];
        // per axle: roll-centre height above the axle centre (m), roll moment without the
        // axle's own lateral inertia (N m)
        let mut axle_link = vec![(0.0, 0.0); na];
        let kt = p.tire.vertical_stiffness;
        let ct = p.tire.vertical_damping;
        for (i, a) in p.axles.iter().enumerate() {
            let gm = &self.geom[i];
            let b = gm.body;
            let oa = lay.axle(i);
            let (za, phia, zad, phiad) = (x[oa], x[oa + 1], x[oa + 2], x[oa + 3]);
            let nt = a.tires_per_wheel_end as f64;
            let delta = if a.steered { inputs.steer } else { 0.0 };
            let (sd, cd) = delta.sin_cos();
            let mut fz_sum = 0.0;
            let mut roll_m = 0.0;
            let mut fy_sum = 0.0;
            for s in 0..2 {
                let k = 2 * i + s;
                let yw = if s == 0 { 0.5 * a.track } else { -0.5 * a.track };
                let zw = za + yw * phia.sin();
                let zw_rate = zad + yw * phia.cos() * phiad;
                let defl = r0 - zw;
                let fz = if defl > 0.0 { (nt * (kt * defl - ct * zw_rate)).max(0.0) } else { 0.0 };
                wheel_fz[k] = fz;
                fz_sum += fz;
                // the contact lies under the cambered wheel's lowest point: the wheel centre
                // plus its height times sin(roll) (rigid-disc kinematics, Kang 2001 eq. 3.6's
                // R_i theta_ui term)
                roll_m += (yw * phia.cos() + zw * phia.sin()) * fz;
                // wheel-centre velocity over ground in the heading frame
                let pw = [gm.x_rel, yw, gm.z_centre_rel];
                let vh = body_to_heading(b, add(vel[b], cross(omg[b], pw)));
                let vx = cd * vh[0] + sd * vh[1];
                let vy = -sd * vh[0] + cd * vh[1];
                let r_eff = r0 - defl.max(0.0) / 3.0;
                let omega = x[lay.wheel(k)];
                let vref = vx.abs().max(p.tire.low_speed);
                let kappa = (omega * r_eff - vx) / vref;
                let alpha = (-vy / vref).atan();
                // Right-side tires are mounted mirrored (MF-Tyre TYRESIDE = RIGHT): the tire
                // sees the mirrored slip angle and its Fy, Mz are mirrored back, so ply-steer
                // and conicity shifts of the .tir cancel between the sides.
                let (fx_t, fy_t, mz_t) = if s == 0 {
                    self.tire.forces(fz / nt, kappa, alpha, self.mu)
                } else {
                    let (fx_m, fy_m, mz_m) = self.tire.forces(fz / nt, kappa, -alpha, self.mu);
                    (fx_m, -fy_m, -mz_m)
                };
                let (fx, fy, mz) = (nt * fx_t, nt * fy_t, nt * mz_t);
                wheel_slip[k] = kappa;
                wheel_alpha[k] = alpha;
                wheel_r_eff[k] = r_eff;
                let fxh = cd * fx - sd * fy;
                let fyh = sd * fx + cd * fy;
                wheel_force[k] = [fxh, fyh];
                fy_sum += fyh;
                // forces on the body: Fx at the ground point, Mz; Fy reaches it through the
                // roll-centre link below
                add6(&mut gen[b], wrench(heading_to_body(b, [fxh, 0.0, 0.0]), [gm.x_rel, yw, gm.z_ground_rel]));
                let mzb = heading_to_body(b, [0.0, 0.0, mz]);
                add6(&mut gen[b], [0.0, 0.0, 0.0, mzb[0], mzb[1], mzb[2]]);
                // wheel spin
                let ob = lay.brake(k);
                let p_ch = x[ob];
                let t_brake = self.brakes.torque(k, p_ch);
                let spin_sign = (omega / 0.5).tanh();
                let t_rr = p.tire.rolling_resistance * fz * r_eff;
                let t_drive = if a.driven && n_driven > 0 { drive_torque / n_driven as f64 } else { 0.0 };
                dx[lay.wheel(k)] = (t_drive - (t_brake + t_rr) * spin_sign - fx * r_eff) / a.spin_inertia;
                // brake chamber: the delayed treadle (or the ABS override) through the lag
                let axle_command = inputs.delayed_treadle.get(i).copied().unwrap_or(inputs.treadle_pressure);
                // negative (gauge) commands act as 0
                let over = inputs.pressure_override.get(k).copied().flatten().map(|p| p.max(0.0));
                let cmd = self.brakes.wheel_end_command(axle_command.max(0.0), over)?;
                dx[ob] = self.brakes.chamber_rate(i, cmd, p_ch);
            }
            // Suspension forces in the axle frame, as the static roll model (Kang 2001 eqs.
            // 3.1, 3.6-3.7): each spring pushes along the axle normal n = (0, -sin, cos)
            // (heading frame) on the line through its body-fixed point; the roll-centre link
            // (a body-fixed point the axle follows horizontally) carries the rest of the
            // lateral force along the axle t = (0, cos, sin). The same lines act on body and
            // axle (action = reaction), so the suspension puts no net roll moment on the
            // vehicle. Moments on the axle are about its centre, lever arms from the body
            // points' heading-frame positions relative to the roll centre.
            let (sa, ca) = phia.sin_cos();
            let rc_pt = [gm.x_rel, 0.0, gm.z_rc_rel];
            let rc_h = body_to_heading(b, rc_pt);
            let rc_above_axle = x[lay.body(b) + 2] + mat_vec(&rot[b], rc_pt)[2] - za;
            let mut spring_lateral = 0.0;
            let mut spring_vertical = 0.0;
            for s in 0..2 {
                let f = spring_force[i][s];
                spring_lateral -= f * sa;
                spring_vertical += f * ca;
                add6(&mut gen[b], wrench(heading_to_body(b, [0.0, -f * sa, f * ca]), top_pts[i][s]));
                let pt = body_to_heading(b, top_pts[i][s]);
                let (y_rel, z_rel) = (pt[1] - rc_h[1], rc_above_axle + pt[2] - rc_h[2]);
                roll_m -= f * (y_rel * ca + z_rel * sa);
            }
            // roll-centre link force along the axle: the axle's lateral balance (its lateral
            // inertia is in the body's mass matrix; its moment is added once the body
            // accelerations are known, below)
            let link = (fy_sum - spring_lateral) / ca;
            add6(&mut gen[b], wrench(heading_to_body(b, [0.0, link * ca, link * sa]), rc_pt));
            roll_m += za * fy_sum + rc_above_axle * link * ca;
            axle_link[i] = (rc_above_axle, roll_m);
            dx[oa] = zad;
            dx[oa + 1] = phiad;
            dx[oa + 2] = (fz_sum - spring_vertical - link * sa) / a.unsprung_mass - G;
        }

        // --- aerodynamic drag on the tractor at its c.g.
        // (along the heading-frame forward velocity of the c.g.: still air, flat road)
        let vh0 = body_to_heading(0, vel[0]);
        let drag = 0.5 * p.aero.air_density * p.aero.drag_area * vh0[0] * vh0[0].abs();
        add6(&mut gen[0], wrench(heading_to_body(0, [-drag, 0.0, 0.0]), [0.0; 3]));

        // --- fifth-wheel roll coupling (torque about the trailer's x axis)
        let roll_rel = x[lay.body(1) + 3] - x[lay.body(0) + 3];
        let roll_rate_rel = omg[1][0] - omg[0][0];
        let m_fw = -p.fifth_wheel.roll_stiffness * roll_rel - p.fifth_wheel.roll_damping * roll_rate_rel;
        let tau_earth = scale(m_fw, [rot[1][0][0], rot[1][1][0], rot[1][2][0]]);
        gen[1][3] += m_fw;
        let tau1 = mat_t_vec(&rot[0], scale(-1.0, tau_earth));
        gen[0][3] += tau1[0];
        gen[0][4] += tau1[1];
        gen[0][5] += tau1[2];

        // --- kingpin constraint: solve for the force lambda (earth frame) on the trailer
        let lu = [
            Lu6::new(&mm[0]).ok_or(ModelError::Singular { what: "tractor mass" })?,
            Lu6::new(&mm[1]).ok_or(ModelError::Singular { what: "trailer mass" })?,
        ];
        let mut a_free = [[0.0; 3]; 2];
        let mut gmat = [[0.0; 9]; 2];
        let mut kp_pos = [[0.0; 3]; 2];
        let mut kp_vel = [[0.0; 3]; 2];
        let mut nudot_free = [[0.0; 6]; 2];
        for b in 0..2 {
            let r = self.kingpin[b];
            nudot_free[b] = lu[b].solve(&gen[b]);
            a_free[b] = mat_vec(&rot[b], point_accel(&nudot_free[b], omg[b], vel[b], r));
            let ob = lay.body(b);
            kp_pos[b] = add([x[ob], x[ob + 1], x[ob + 2]], mat_vec(&rot[b], r));
            kp_vel[b] = mat_vec(&rot[b], add(vel[b], cross(omg[b], r)));
            // G = R J M^-1 J^T R^T, column j from a unit earth force e_j
            for j in 0..3 {
                let mut e = [0.0; 3];
                e[j] = 1.0;
                let fb = mat_t_vec(&rot[b], e);
                let sol = lu[b].solve(&wrench(fb, r));
                let acc = add([sol[0], sol[1], sol[2]], cross([sol[3], sol[4], sol[5]], r));
                let ae = mat_vec(&rot[b], acc);
                for i in 0..3 {
                    gmat[b][i * 3 + j] = ae[i];
                }
            }
        }
        let wc = p.fifth_wheel.constraint_frequency;
        let err = sub(kp_pos[0], kp_pos[1]);
        let err_rate = sub(kp_vel[0], kp_vel[1]);
        let mut a3 = [0.0; 9];
        let mut rhs = [0.0; 3];
        for i in 0..3 {
            for j in 0..3 {
                a3[i * 3 + j] = gmat[0][i * 3 + j] + gmat[1][i * 3 + j];
            }
            rhs[i] = a_free[0][i] - a_free[1][i] + 2.0 * wc * err_rate[i] + wc * wc * err[i];
        }
        if !solve_in_place(3, &mut a3, &mut rhs) {
            return Err(ModelError::Singular { what: "kingpin constraint" });
        }
        let lambda = rhs;
        let mut body_accel = [[0.0; 3]; 2];
        let mut nudot = [[0.0; 6]; 2];
        for b in 0..2 {
            let sign = if b == 0 { -1.0 } else { 1.0 };
            let fb = mat_t_vec(&rot[b], scale(sign, lambda));
            let corr = lu[b].solve(&wrench(fb, self.kingpin[b]));
            let o = lay.body(b);
            for k in 0..6 {
                nudot[b][k] = nudot_free[b][k] + corr[k];
                dx[o + 6 + k] = nudot[b][k];
            }
            body_accel[b] = add([nudot[b][0], nudot[b][1], nudot[b][2]], cross(omg[b], vel[b]));
        }

        // --- axle roll: the axle's lateral inertia acts at its centre, `rc_above_axle` below
        // the roll-centre link that accelerates it (heading-frame lateral acceleration of the
        // roll-centre point)
        for (i, a) in p.axles.iter().enumerate() {
            let gm = &self.geom[i];
            let b = gm.body;
            let r = [gm.x_rel, 0.0, gm.z_rc_rel];
            let ay = body_to_heading(b, point_accel(&nudot[b], omg[b], vel[b], r))[1];
            let (rc_above_axle, roll_m) = axle_link[i];
            dx[lay.axle(i) + 3] = (roll_m - rc_above_axle * a.unsprung_mass * ay) / a.roll_inertia;
        }

        // --- cargo loop filter: actual tank-origin kinematic acceleration (tank frame)
        let tank_accel = point_accel(&nudot[1], omg[1], vel[1], self.tank_origin);
        let tau_f = p.tank.loop_filter_time_constant;
        for k in 0..3 {
            dx[cf + k] = (tank_accel[k] - x[cf + k]) / tau_f;
        }
        for &v in &dx {
            check_finite("state derivative", v)?;
        }
        Ok(Evaluation {
            state_dot: dx,
            wheel_fz,
            wheel_slip,
            wheel_slip_angle: wheel_alpha,
            wheel_rolling_radius: wheel_r_eff,
            wheel_force,
            body_accel,
            kingpin_force: lambda,
            cargo,
            tank_accel,
            drive_torque,
        })
    }
}
