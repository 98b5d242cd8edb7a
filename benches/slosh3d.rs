//! 3-D quasi-static load shift: the exact evaluation against the brute-force reference
//! (dense polygon, fine slices; tests/slosh3d_support) in the same run.
//! Run: `cargo bench --bench slosh3d -- --warm-up-time 1 --measurement-time 3`
use criterion::{black_box, criterion_group, Criterion};
use std::time::Instant;
use tankdyn::geometry::Section;
use tankdyn::slosh::loads::{Cargo, CargoInput, CargoMode};
use tankdyn::slosh::tank3d::Tank;
use tankdyn::STANDARD_GRAVITY as G;

#[path = "../tests/slosh3d_support/mod.rs"]
mod support;

/// Roll + pitch + longitudinal + lateral acceleration (braking in a turn).
const INPUT: CargoInput = CargoInput { accel: [-0.3 * G, 0.3 * G, 0.0], roll: 0.05, pitch: 0.02 };
const FILL: f64 = 0.6;
const LENGTH: f64 = 12.19;
/// Brute-force resolution giving ~1e-6 m c.g. accuracy (tests/slosh3d.rs brute_force_agrees).
const BRUTE_POINTS: usize = 4000;
const BRUTE_SLICES: usize = 3000;

fn sections() -> Vec<(&'static str, Section)> {
    vec![("circle", support::circle(1.015)), ("modified_oval", tankdyn::geometry::catalog::section("modified_oval").unwrap())]
}

fn cargo(section: &Section) -> Cargo {
    Cargo::new(Tank::cleanbore(section.clone(), LENGTH, FILL).unwrap(), 1000.0, CargoMode::QuasiStatic).unwrap()
}

fn brute(section: &Section, cargo: &Cargo) -> support::Brute {
    let u = cargo.load_shift(&INPUT).unwrap().apparent_up;
    support::brute_force(section, -LENGTH / 2.0, LENGTH / 2.0, FILL, u, BRUTE_POINTS / section.segments().len(), BRUTE_SLICES)
}

fn bench(c: &mut Criterion) {
    let mut group = c.benchmark_group("slosh3d");
    for (name, section) in sections() {
        let cargo = cargo(&section);
        group.bench_function(format!("evaluate_{name}"), |b| b.iter(|| cargo.evaluate(black_box(&INPUT)).unwrap()));
    }
    group.sample_size(10);
    let (name, section) = sections().remove(0);
    let cargo = cargo(&section);
    group.bench_function(format!("brute_force_{name}"), |b| b.iter(|| brute(black_box(&section), &cargo)));
    group.finish();
}

/// Direct timing of both in this run, with their c.g. difference: the speed ratio.
fn ratio() {
    for (name, section) in sections() {
        // Cost of one exact 2-D clip (the unit of work of the 3-D evaluation).
        let n_clips = 20_000;
        let normal = tankdyn::geometry::Vec2::new(0.3f64.sin(), 0.3f64.cos());
        let t = Instant::now();
        for k in 0..n_clips {
            let offset = 0.2 + 1.5 * (k as f64 / n_clips as f64);
            black_box(section.clip(tankdyn::geometry::HalfPlane { normal, offset: black_box(offset) }));
        }
        println!("slosh3d {name}: one Section::clip {:.3} us", t.elapsed().as_secs_f64() / n_clips as f64 * 1e6);
        let cargo = cargo(&section);
        let n = 20_000;
        let t0 = Instant::now();
        let mut load = cargo.evaluate(&INPUT).unwrap();
        for _ in 0..n {
            load = cargo.evaluate(black_box(&INPUT)).unwrap();
        }
        let fast = t0.elapsed().as_secs_f64() / n as f64;
        let runs = 3;
        let t1 = Instant::now();
        let mut b = brute(&section, &cargo);
        for _ in 1..runs {
            b = brute(black_box(&section), &cargo);
        }
        let slow = t1.elapsed().as_secs_f64() / runs as f64;
        let diff = (0..3).map(|i| (load.cg[i] - b.cg[i]).abs()).fold(0.0, f64::max);
        println!(
            "slosh3d {name}: exact evaluation {:.2} us, brute force ({BRUTE_POINTS} points x {BRUTE_SLICES} slices) {:.1} ms, ratio {:.0}x, max |cg difference| {:.2e} m",
            fast * 1e6,
            slow * 1e3,
            slow / fast,
            diff
        );
    }
}

criterion_group!(benches, bench);

fn main() {
    benches();
    ratio();
    Criterion::default().configure_from_args().final_summary();
}
