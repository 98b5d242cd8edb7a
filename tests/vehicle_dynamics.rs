//! Dynamic vehicle model (issue 5 "Must show"): tests that can fail.
use tankdyn::simulation::integrator::rk4_integrate;
use tankdyn::vehicle::cargo_link::{CargoState, FixedCargo};
use tankdyn::vehicle::equilibrium::initial_state;
use tankdyn::vehicle::model::{SpeedMode, VehicleInputs, VehicleModel};
use tankdyn::vehicle::params::VehicleParams;
use tankdyn::vehicle::tire_force::StandInTire;

const G: f64 = tankdyn::STANDARD_GRAVITY;

/// 20 t rigid cargo (a solid-cylinder inertia R 1 m, L 12.19 m) with its c.g. 1 m above the tank origin.
fn rigid_cargo(mass: f64) -> FixedCargo {
    let (r, l) = (1.0f64, 12.19f64);
    let ixx = 0.5 * mass * r * r;
    let iyy = mass * (3.0 * r * r + l * l) / 12.0;
    FixedCargo(CargoState { mass, cg: [0.0, 0.0, 1.0], inertia_cg: [[ixx, 0.0, 0.0], [0.0, iyy, 0.0], [0.0, 0.0, iyy]] })
}

fn model(mode: SpeedMode, cargo_mass: f64, mu: f64) -> VehicleModel<StandInTire> {
    let p = VehicleParams::default();
    let tire = p.tire.force_model.clone();
    VehicleModel::new(p, tire, Box::new(rigid_cargo(cargo_mass)), mu, mode).unwrap()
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

fn run(m: &VehicleModel<StandInTire>, x: &mut Vec<f64>, t_end: f64, h: f64, inputs: &dyn Fn(f64) -> VehicleInputs) {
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
