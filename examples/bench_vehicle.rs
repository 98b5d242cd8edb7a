//! Real-time factor of the 10 s braking-in-a-turn (issue 5 "Performance"), natively, and the
//! cost breakdown of one right-hand side: tires (12 Magic Formula combined-slip calls),
//! cargo (the 3-D quasi-static load shift) and the rest. Run by scripts/bench_vehicle.sh
//! (pinned to one core there): `cargo run --release --example bench_vehicle`.
use std::hint::black_box;
use std::time::Instant;
use tankdyn::simulation::maneuver::by_name;
use tankdyn::simulation::runner::{run_held, INTERNAL_STEP};
use tankdyn::simulation::setup::build_model;
use tankdyn::slosh::loads::CargoMode;
use tankdyn::vehicle::equilibrium::initial_state;
use tankdyn::vehicle::model::VehicleInputs;
use tankdyn::vehicle::tire_force::TireForceModel;

/// Median seconds per call of `f` over `reps` batches of `n` calls.
fn per_call(n: usize, reps: usize, mut f: impl FnMut()) -> f64 {
    let mut t: Vec<f64> = (0..reps)
        .map(|_| {
            let s = Instant::now();
            for _ in 0..n {
                f();
            }
            s.elapsed().as_secs_f64() / n as f64
        })
        .collect();
    t.sort_by(f64::total_cmp);
    t[reps / 2]
}

fn main() {
    let man = by_name("braking_in_turn_0.8deg_dry").unwrap();
    println!("maneuver {}: {}", man.name, man.description);
    println!("internal RK4 step {} ms, outputs every 10 ms (the FMU's stepping, inputs held)", INTERNAL_STEP * 1e3);
    for (label, mode) in [("quasi_static", CargoMode::QuasiStatic), ("rigid", CargoMode::Rigid)] {
        let m = build_model(None, "circular", 0.5, 1000.0, mode, man.mu, man.speed_mode).unwrap();
        // whole run (equilibrium + 10 s), best of 5
        let mut best = f64::INFINITY;
        for _ in 0..5 {
            let s = Instant::now();
            let tr = black_box(run_held(&m, &man, INTERNAL_STEP, 0.01).unwrap());
            best = best.min(s.elapsed().as_secs_f64());
            assert!(tr.stopped.is_none());
        }
        let n_rhs = (man.duration / INTERNAL_STEP).round() * 4.0 + man.duration / 0.01;
        // one right-hand side at a turning, braking state
        let mut x = initial_state(&m, man.speed).unwrap();
        x[m.layout.body(0) + 11] = 0.05;
        let u = VehicleInputs::new(0.8f64.to_radians(), 68.95e3);
        let t_rhs = per_call(2000, 7, || {
            black_box(m.evaluate(0.0, black_box(&x), &u).unwrap());
        });
        let t_cargo = per_call(2000, 7, || {
            black_box(m.cargo.state(black_box([-0.5, 0.7, 0.0]), 0.01, 0.002).unwrap());
        });
        let t_tires = per_call(2000, 7, || {
            let mut s = 0.0;
            for k in 0..12 {
                let (fx, fy, mz) = TireForceModel::forces(&m.tire, black_box(20e3 + 500.0 * k as f64), -0.005, 0.004, 1.0);
                s += fx + fy + mz;
            }
            black_box(s);
        });
        let rhs_total = n_rhs * t_rhs;
        println!("[{label}] native 10 s run: {:.3} s wall -> real-time factor {:.0}x (one core)", best, man.duration / best);
        println!(
            "[{label}]   per right-hand side {:.2} us: tires (12 MF calls) {:.2} us ({:.0} %), cargo {:.2} us ({:.0} %), rest {:.2} us ({:.0} %); {} evaluations = {:.3} s of the run",
            t_rhs * 1e6,
            t_tires * 1e6,
            100.0 * t_tires / t_rhs,
            t_cargo * 1e6,
            100.0 * t_cargo / t_rhs,
            (t_rhs - t_tires - t_cargo) * 1e6,
            100.0 * (t_rhs - t_tires - t_cargo) / t_rhs,
            n_rhs,
            rhs_total
        );
    }
}
