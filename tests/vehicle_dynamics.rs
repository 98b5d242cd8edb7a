//! Dynamic vehicle model: tests that can fail.
use tankdyn::simulation::integrator::rk4_integrate;
use tankdyn::vehicle::cargo_link::{CargoState, FixedCargo};
use tankdyn::vehicle::equilibrium::initial_state;
use tankdyn::vehicle::model::{SpeedMode, VehicleInputs, VehicleModel};
use tankdyn::vehicle::params::{Body, VehicleParams};
use tankdyn::vehicle::state::StateView;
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
    run(&m, &mut x, 5.0, 0.002, &|_| VehicleInputs::new(0.0, 0.0));
    let ev = m.evaluate(5.0, &x, &VehicleInputs::new(0.0, 0.0)).unwrap();
    let d = StateView::new(m.layout(), &ev.state_dot);
    let lateral_rate = d.body(0).position[1];
    let lateral_rate2 = d.body(1).position[1];
    let tractor = StateView::new(m.layout(), &x).body(0);
    let u = tractor.velocity[0];
    println!("after 5 s: Y {} m, dY/dt {lateral_rate} m/s, trailer dY/dt {lateral_rate2}, u {u}, X {}", tractor.position[1], tractor.position[0]);
    assert!(lateral_rate.abs() < 1e-3 && lateral_rate2.abs() < 1e-3);
    assert!(tractor.position[1].abs() < 5e-3);
    assert!((u - 25.0).abs() < 0.01, "speed {u}");
}

/// Body-frame yaw rate of the tractor and trailer (rad/s) and articulation (tractor yaw - trailer yaw).
fn yaw_state(m: &VehicleModel<Tire>, x: &[f64]) -> (f64, f64, f64) {
    let d = m.derivatives(0.0, x, &VehicleInputs::new(0.0, 0.0)).unwrap();
    let (d, x) = (StateView::new(m.layout(), &d), StateView::new(m.layout(), x));
    (d.body(0).euler[2], d.body(1).euler[2], x.body(0).euler[2] - x.body(1).euler[2])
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
    let p = m.params();
    let tire = m.tire();
    let cargo = m.cargo().state([0.0; 3], 0.0, 0.0).unwrap();
    let mut m1 = p.tractor.mass;
    let mut s1 = p.tractor.mass * p.tractor.cg_x;
    let mut m2 = p.trailer.mass + cargo.mass;
    let mut s2 = p.trailer.mass * p.trailer.cg_x + cargo.mass * (p.tank.x + cargo.cg[0]);
    for a in &p.axles {
        if a.unit == Body::Tractor {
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
        if ax.unit == Body::Tractor {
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
    let (r1, _, gamma) = yaw_state(&m, &x);
    let velocity = StateView::new(m.layout(), &x).body(0).velocity;
    let radius = (velocity[0].powi(2) + velocity[1].powi(2)).sqrt() / r1;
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

/// Runs with `h` until `t_end` or until `stop(x)`, sampling every `dt` with `sample(t, x)`.
fn run_sampled(
    m: &VehicleModel<Tire>,
    x: &mut Vec<f64>,
    t_end: f64,
    h: f64,
    dt: f64,
    inputs: &dyn Fn(f64) -> VehicleInputs,
    sample: &mut dyn FnMut(f64, &[f64]) -> bool,
) {
    let mut f = |t: f64, s: &[f64]| m.derivatives(t, s, &inputs(t));
    let mut t = 0.0;
    while t < t_end - 1e-12 {
        rk4_integrate(&mut f, t, t + dt, x, h).unwrap();
        t += dt;
        if !sample(t, x) {
            break;
        }
    }
}

fn forward_speed(m: &VehicleModel<Tire>, x: &[f64]) -> f64 {
    let velocity = StateView::new(m.layout(), x).body(0).velocity;
    (velocity[0].powi(2) + velocity[1].powi(2)).sqrt()
}

/// Peak and sliding (kappa = -1) longitudinal friction coefficients of the tire at `fz`.
fn friction_coefficients(tire: &Tire, fz: f64, mu: f64) -> (f64, f64) {
    let peak = (1..=400).map(|i| -TireForceModel::forces(tire, fz, -(i as f64) * 0.0025, 0.0, mu).0).fold(0.0, f64::max);
    let slide = -TireForceModel::forces(tire, fz, -1.0, 0.0, mu).0;
    (peak / fz, slide / fz)
}

#[test]
fn straight_braking_is_consistent_with_friction_and_locks_on_wet_road() {
    let v0 = 20.0;
    // Dry road, moderate treadle: no lock; the deceleration equals the brake torques over the
    // rolling radius plus the resistances (over the mass plus the wheels' spin inertia), and
    // never exceeds the tires' peak friction.
    let m = model(SpeedMode::Free, 20_000.0, 1.0);
    let mut x = initial_state(&m, v0).unwrap();
    let treadle = 400e3;
    let mass = m.total_mass();
    let mut decel = Vec::new();
    let mut min_wheel_ratio = f64::INFINITY;
    run_sampled(&m, &mut x, 3.0, 0.002, 0.01, &|_| VehicleInputs::new(0.0, treadle), &mut |t, s| {
        let ev = m.evaluate(t, s, &VehicleInputs::new(0.0, treadle)).unwrap();
        if t > 2.0 {
            let (chambers, pushout) = (StateView::new(m.layout(), s), m.params().brake_pushout_pressure);
            let torque: f64 = (0..m.params().axles.len())
                .flat_map(|i| {
                    let a = &m.params().axles[i];
                    (0..2).map(move |k| a.brake_gain * (chambers.chamber_pressure(2 * i + k) - pushout).max(0.0))
                })
                .sum();
            let fz: f64 = ev.wheel_fz.iter().sum();
            let v = forward_speed(&m, s);
            let drag = 0.5 * m.params().aero.air_density * m.params().aero.drag_area * v * v;
            // the wheels' spin inertia decelerates with the vehicle (omega' = v'/r): it adds
            // sum J / r^2 (about 2 t, 5 % of the mass) to the mass the brake torques decelerate
            let r = m.params().tire.free_radius - 0.015;
            let spin_mass: f64 = m.params().axles.iter().map(|a| 2.0 * a.spin_inertia / (r * r)).sum();
            let expected = (torque / r + m.params().tire.rolling_resistance * fz + drag) / (mass + spin_mass);
            decel.push((-ev.body_accel[0][0], expected));
        }
        for k in 0..12 {
            min_wheel_ratio = min_wheel_ratio.min(StateView::new(m.layout(), s).wheel_spin(k) * m.params().tire.free_radius / forward_speed(&m, s));
        }
        true
    });
    let (a_sim, a_exp) = decel[decel.len() / 2];
    let (mu_peak, _) = friction_coefficients(m.tire(), 28e3, 1.0);
    println!("dry 400 kPa: decel {a_sim:.4} m/s2, torque-based {a_exp:.4}, min wheel speed ratio {min_wheel_ratio:.3}, peak mu {mu_peak:.3}");
    assert!(((a_sim - a_exp) / a_exp).abs() < 0.03);
    assert!(a_sim < mu_peak * G && min_wheel_ratio > 0.8);

    // Wet road (mu scale 0.35), over-braking: wheels lock; the deceleration lies between the
    // sliding and the peak friction; the stopping distance between the two friction bounds.
    let mu = 0.35;
    let m = model(SpeedMode::Free, 20_000.0, mu);
    let mut x = initial_state(&m, v0).unwrap();
    let treadle = 700e3;
    let mut locked_at_speed = false;
    let mut locked_decel = Vec::new();
    let mut stop_time = f64::NAN;
    run_sampled(&m, &mut x, 20.0, 0.002, 0.01, &|_| VehicleInputs::new(0.0, treadle), &mut |t, s| {
        let v = forward_speed(&m, s);
        let all_locked = (0..12).all(|k| StateView::new(m.layout(), s).wheel_spin(k).abs() * m.params().tire.free_radius < 0.05 * v);
        if all_locked && v > 5.0 {
            locked_at_speed = true;
            let ev = m.evaluate(t, s, &VehicleInputs::new(0.0, treadle)).unwrap();
            locked_decel.push(-ev.body_accel[0][0]);
        }
        if v < 0.05 {
            stop_time = t;
            return false;
        }
        true
    });
    let x0 = m.params().tractor.cg_x;
    let distance = StateView::new(m.layout(), &x).body(0).position[0] - x0;
    let (mu_peak_wet, mu_slide_wet) = friction_coefficients(m.tire(), 28e3, mu);
    let mean_locked = locked_decel.iter().sum::<f64>() / locked_decel.len().max(1) as f64;
    println!(
        "wet {mu}, 700 kPa: all wheels locked at speed {locked_at_speed}, locked decel {mean_locked:.4} m/s2 (sliding {:.4}, peak {:.4}), stop in {stop_time:.2} s over {distance:.2} m",
        mu_slide_wet * G,
        mu_peak_wet * G
    );
    assert!(locked_at_speed, "over-braking on the wet road must lock the wheels");
    assert!(mean_locked > 0.9 * mu_slide_wet * G && mean_locked < 1.05 * mu_peak_wet * G);
    let lower = v0 * v0 / (2.0 * mu_peak_wet * G);
    let upper = v0 * 0.6 + v0 * v0 / (2.0 * 0.9 * mu_slide_wet * G);
    assert!(distance > lower && distance < upper, "distance {distance} not in [{lower}, {upper}]");
}

#[test]
fn halving_the_step_changes_key_outputs_less_than_half_a_percent() {
    // ramp-step steer 1 deg at 90 km/h
    let speed = 25.0;
    let delta = 1.0f64.to_radians();
    let outputs = |h: f64| {
        let m = model(SpeedMode::Constant { target: speed }, 20_000.0, 1.0);
        let mut x = initial_state(&m, speed).unwrap();
        let mut peak = [0.0f64; 4];
        run_sampled(&m, &mut x, 6.0, h, 0.02, &|t| VehicleInputs::new(ramp(t, 0.5, 0.5, delta), 0.0), &mut |t, s| {
            let ev = m.evaluate(t, s, &VehicleInputs::new(ramp(t, 0.5, 0.5, delta), 0.0)).unwrap();
            let (d, s) = (StateView::new(m.layout(), &ev.state_dot), StateView::new(m.layout(), s));
            let vals = [d.body(0).euler[2], ev.body_accel[1][1], s.body(1).euler[0], s.body(0).euler[2] - s.body(1).euler[2]];
            for k in 0..4 {
                peak[k] = peak[k].max(vals[k].abs());
            }
            true
        });
        peak
    };
    // 10 ms is the runner's and the FMU's largest internal step (used above 15 m/s; this
    // maneuver runs at 25 m/s)
    let coarse = outputs(tankdyn::simulation::runner::INTERNAL_STEP);
    let fine = outputs(0.5 * tankdyn::simulation::runner::INTERNAL_STEP);
    let names = ["tractor yaw rate", "trailer ay", "trailer roll", "articulation"];
    for k in 0..4 {
        let rel = (coarse[k] - fine[k]) / fine[k];
        println!("{}: h 10 ms {:.6}, 5 ms {:.6}, rel {rel:.2e}", names[k], coarse[k], fine[k]);
        assert!(rel.abs() < 0.005);
    }
}
