//! Dynamic vehicle model (issue 5 "Must show"): tests that can fail.
use tankdyn::simulation::integrator::rk4_integrate;
use tankdyn::vehicle::cargo_link::{CargoState, FixedCargo};
use tankdyn::vehicle::equilibrium::initial_state;
use tankdyn::vehicle::model::{SpeedMode, VehicleInputs, VehicleModel};
use tankdyn::vehicle::params::{Unit, VehicleParams};
use tankdyn::vehicle::bodies::solve_in_place;
use tankdyn::vehicle::tire::magic_formula::MagicFormula;
use tankdyn::vehicle::tire_force::TireForceModel;

type Tire = MagicFormula;

const G: f64 = tankdyn::STANDARD_GRAVITY;

/// 20 t rigid cargo (a solid-cylinder inertia R 1 m, L 12.19 m) with its c.g. 1 m above the tank origin.
fn rigid_cargo(mass: f64) -> FixedCargo {
    let (r, l) = (1.0f64, 12.19f64);
    let ixx = 0.5 * mass * r * r;
    let iyy = mass * (3.0 * r * r + l * l) / 12.0;
    FixedCargo(CargoState { mass, cg: [0.0, 0.0, 1.0], inertia_cg: [[ixx, 0.0, 0.0], [0.0, iyy, 0.0], [0.0, 0.0, iyy]] })
}

fn model(mode: SpeedMode, cargo_mass: f64, mu: f64) -> VehicleModel<Tire> {
    let p = VehicleParams::default();
    VehicleModel::new(p, MagicFormula::default_tire(), Box::new(rigid_cargo(cargo_mass)), mu, mode).unwrap()
}

#[test]
fn static_equilibrium_wheel_loads_sum_to_weight() {
    for (speed, mode) in [(0.0, SpeedMode::Free), (25.0, SpeedMode::Constant { target: 25.0 })] {
        let m = model(mode, 20_000.0, 1.0);
        let x = initial_state(&m, speed).unwrap();
        let ev = m.evaluate(0.0, &x, &VehicleInputs::new(0.0, 0.0)).unwrap();
        let sum: f64 = ev.wheel_fz.iter().sum();
        let p = VehicleParams::default();
        let weight = (p.empty_mass() + 20_000.0) * G;
        let rel = (sum - weight).abs() / weight;
        println!("speed {speed}: sum Fz {sum:.3} N, weight {weight:.3} N, rel {rel:e}; loads {:?}", ev.wheel_fz);
        assert!(rel < 1e-6, "rel {rel}");
        for (k, fz) in ev.wheel_fz.iter().enumerate() {
            assert!(*fz > 0.0, "wheel {k} unloaded");
        }
    }
}

fn run(m: &VehicleModel<Tire>, x: &mut Vec<f64>, t_end: f64, h: f64, inputs: &dyn Fn(f64) -> VehicleInputs) {
    let mut f = |t: f64, s: &[f64]| m.derivatives(t, s, &inputs(t));
    rk4_integrate(&mut f, 0.0, t_end, x, h).unwrap();
}

#[test]
fn straight_running_at_constant_speed_stays_straight() {
    let m = model(SpeedMode::Constant { target: 25.0 }, 20_000.0, 1.0);
    let mut x = initial_state(&m, 25.0).unwrap();
    let lay = m.layout;
    run(&m, &mut x, 5.0, 0.002, &|_| VehicleInputs::new(0.0, 0.0));
    let ev = m.evaluate(5.0, &x, &VehicleInputs::new(0.0, 0.0)).unwrap();
    let d = &ev.state_dot;
    let lateral_rate = d[lay.body(0) + 1];
    let lateral_rate2 = d[lay.body(1) + 1];
    let u = x[lay.body(0) + 6];
    println!("after 5 s: Y {} m, dY/dt {lateral_rate} m/s, trailer dY/dt {lateral_rate2}, u {u}, X {}", x[1], x[0]);
    assert!(lateral_rate.abs() < 1e-3 && lateral_rate2.abs() < 1e-3);
    assert!(x[lay.body(0) + 1].abs() < 5e-3);
    assert!((u - 25.0).abs() < 0.01, "speed {u}");
}

/// Body-frame yaw rate of the tractor and trailer (rad/s) and articulation (tractor yaw - trailer yaw).
fn yaw_state(m: &VehicleModel<Tire>, x: &[f64]) -> (f64, f64, f64) {
    let lay = m.layout;
    let d = m.derivatives(0.0, x, &VehicleInputs::new(0.0, 0.0)).unwrap();
    (d[lay.body(0) + 5], d[lay.body(1) + 5], x[lay.body(0) + 5] - x[lay.body(1) + 5])
}

fn ramp(t: f64, t0: f64, dur: f64, value: f64) -> f64 {
    value * ((t - t0) / dur).clamp(0.0, 1.0)
}

/// Linear 3-DOF articulated yaw-plane model (tractor lateral velocity, common yaw rate,
/// articulation; constant forward speed), steady state. Written here from Newton's laws for
/// the two units joined at the kingpin, independent of the model code: each axle's lateral
/// force is C_axle * slip angle, C_axle the tire's cornering stiffness at the static wheel
/// loads of the nonlinear model, acting a pneumatic trail behind the axle.
/// Returns (yaw rate rad/s, articulation rad, tractor lateral velocity m/s).
fn linear_steady_state(m: &VehicleModel<Tire>, static_fz: &[f64], u: f64, delta: f64) -> (f64, f64, f64) {
    let p = &m.params;
    let tire = &m.tire;
    let cargo = m.cargo.state([0.0; 3], 0.0, 0.0).unwrap();
    let mut m1 = p.tractor.mass;
    let mut s1 = p.tractor.mass * p.tractor.cg_x;
    let mut m2 = p.trailer.mass + cargo.mass;
    let mut s2 = p.trailer.mass * p.trailer.cg_x + cargo.mass * (p.tank.x + cargo.cg[0]);
    for a in &p.axles {
        if a.unit == Unit::Tractor {
            m1 += a.unsprung_mass;
            s1 += a.unsprung_mass * a.x;
        } else {
            m2 += a.unsprung_mass;
            s2 += a.unsprung_mass * a.x;
        }
    }
    let (xc1, xc2) = (s1 / m1, s2 / m2);
    let k1 = p.fifth_wheel.x - xc1;
    let k2 = -xc2;
    // unknowns z = [v1, r, gamma, fc, v2]; rows: eq1..eq5, A z = b
    let mut a = [0.0; 25];
    let mut b = [0.0; 5];
    for (i, ax) in p.axles.iter().enumerate() {
        let n = ax.tires_per_wheel_end as f64;
        // cornering stiffness and pneumatic trail of the tire at its static load (central
        // differences at zero slip; the model mounts right tires mirrored, so the .tir's
        // ply-steer offsets cancel per axle)
        let a0 = 1e-4;
        let f = |fz: f64, a: f64| TireForceModel::forces(tire, fz, 0.0, a, 1.0);
        let c: f64 = (0..2).map(|s| { let fz = static_fz[2 * i + s] / n; n * (f(fz, a0).1 - f(fz, -a0).1) / (2.0 * a0) }).sum();
        let fz = static_fz[2 * i] / n;
        let trail = -(f(fz, a0).2 - f(fz, -a0).2) / (f(fz, a0).1 - f(fz, -a0).1);
        let d = if ax.steered { delta } else { 0.0 };
        if ax.unit == Unit::Tractor {
            let arm = ax.x - xc1 - trail;
            // force = c (d - (v1 + r arm)/u)
            for (row, w) in [(0usize, 1.0), (1usize, arm)] {
                a[row * 5] -= w * c / u;
                a[row * 5 + 1] -= w * c * arm / u;
                b[row] -= w * c * d;
            }
        } else {
            let arm = ax.x - xc2 - trail;
            for (row, w) in [(2usize, 1.0), (3usize, arm)] {
                a[row * 5 + 4] -= w * c / u;
                a[row * 5 + 1] -= w * c * arm / u;
            }
        }
    }
    // eq1: sum F1 + fc - m1 u r = 0 ; eq2: sum F1 a + fc k1 = 0
    a[3] += 1.0;
    a[1] -= m1 * u;
    a[5 + 3] += k1;
    // eq3: sum F2 - fc - m2 u r = 0 ; eq4: sum F2 b - fc k2 = 0
    a[10 + 3] -= 1.0;
    a[10 + 1] -= m2 * u;
    a[15 + 3] -= k2;
    // eq5: v2 + r k2 - v1 - r k1 - u gamma = 0
    a[20 + 4] = 1.0;
    a[20 + 1] = k2 - k1;
    a[20] = -1.0;
    a[20 + 2] = -u;
    let mut rhs: Vec<f64> = b.to_vec();
    assert!(solve_in_place(5, &mut a, &mut rhs));
    (rhs[1], rhs[2], rhs[0])
}

#[test]
fn low_speed_path_radius_matches_kinematics() {
    // 1.5 m/s, 3 deg road-wheel steer (lateral acceleration 0.003 g).
    // Kinematics: the u -> 0 limit of the linear yaw-plane model, in which the tandem and
    // tri-axle scrub forces fix the path (rolling without inertia). For reference the simple
    // tractor-only formula: zero-slip point at L_eff = L + d^2/L, radius L_eff / tan(delta).
    let speed = 1.5;
    let delta = 3.0f64.to_radians();
    let m = model(SpeedMode::Constant { target: speed }, 20_000.0, 1.0);
    let x0 = initial_state(&m, speed).unwrap();
    let fz0 = m.evaluate(0.0, &x0, &VehicleInputs::new(0.0, 0.0)).unwrap().wheel_fz;
    let mut x = x0.clone();
    run(&m, &mut x, 80.0, 0.002, &|t| VehicleInputs::new(ramp(t, 0.5, 1.0, delta), 0.0));
    let p = VehicleParams::default();
    let l = -0.5 * (p.axles[1].x + p.axles[2].x);
    let d = 0.5 * (p.axles[1].x - p.axles[2].x);
    let l_eff = l + d * d / l;
    let simple = l_eff / delta.tan();
    let u_kin = 1e-3;
    let (r_kin, gamma_kin, v_kin) = linear_steady_state(&m, &fz0, u_kin, delta);
    // radius of the tractor c.g. path in the kinematic limit
    let expected = (u_kin * u_kin + v_kin * v_kin).sqrt() / r_kin;
    let lay = m.layout;
    let o = lay.body(0);
    let (r1, _, gamma) = yaw_state(&m, &x);
    let radius = (x[o + 6].powi(2) + x[o + 7].powi(2)).sqrt() / r1;
    let rel = (radius - expected) / expected;
    println!("low speed: c.g. radius {radius:.3} m, kinematic {expected:.3} m (tractor-only L_eff/tan {simple:.3}), rel {rel:.5}; articulation {gamma:.5} vs {gamma_kin:.5} rad");
    assert!(rel.abs() < 0.01, "rel {rel}");
    assert!(((gamma - gamma_kin) / gamma_kin).abs() < 0.02);
}

#[test]
fn linear_range_steady_yaw_rate_and_articulation_match_linear_3dof() {
    for (speed, delta_deg) in [(15.0, 0.5), (25.0, 0.25)] {
        let delta = f64::to_radians(delta_deg);
        let m = model(SpeedMode::Constant { target: speed }, 20_000.0, 1.0);
        let x0 = initial_state(&m, speed).unwrap();
        let fz0 = m.evaluate(0.0, &x0, &VehicleInputs::new(0.0, 0.0)).unwrap().wheel_fz;
        let mut x = x0.clone();
        run(&m, &mut x, 12.0, 0.002, &|t| VehicleInputs::new(ramp(t, 0.5, 0.5, delta), 0.0));
        let (r1, r2, gamma) = yaw_state(&m, &x);
        let (r_lin, gamma_lin, _) = linear_steady_state(&m, &fz0, speed, delta);
        let er = (r1 - r_lin) / r_lin;
        let eg = (gamma - gamma_lin) / gamma_lin;
        println!("u {speed} delta {delta_deg} deg: yaw rate {r1:.6} (trailer {r2:.6}) vs linear {r_lin:.6} ({er:+.4}); articulation {gamma:.6} vs {gamma_lin:.6} ({eg:+.4}); ay {:.3} m/s2", r1 * speed);
        assert!((r1 - r2).abs() < 1e-3 * r1.abs(), "not steady");
        assert!(er.abs() < 0.03, "yaw rate rel {er}");
        assert!(eg.abs() < 0.05, "articulation rel {eg}");
    }
}
