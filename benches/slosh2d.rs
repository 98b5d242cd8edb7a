//! Roll-plane load shift: exact clipping (`roll_plane_shift`) against the brute-force
//! dense-polygon reference (tests/common), at equal accuracy (brute-force polygon density
//! chosen so that its c.g. error is below 1e-6 m), timed in the same run.
//!
//! Run: `cargo bench --bench slosh2d -- --warm-up-time 1 --measurement-time 3`
use criterion::{black_box, Criterion};
use std::time::Instant;
use tankdyn::geometry::{catalog, Section, Vec2};
use tankdyn::slosh::roll_plane::{roll_plane_shift, RollPlane};

#[path = "../tests/common/mod.rs"]
mod common;
use common::{brute_force_cg, dense_polygon};

const FILL: f64 = 0.6;
const ACCEL_G: f64 = 0.3;
const ROLL: f64 = 0.05;

/// Brute force with the same outputs as `roll_plane_shift`: dynamic and static c.g.
fn brute(poly: &[(f64, f64)], phi: f64) -> (Vec2, Vec2) {
    let (y, z, _) = brute_force_cg(poly, FILL, phi);
    let (ys, zs, _) = brute_force_cg(poly, FILL, 0.0);
    (Vec2::new(y, z), Vec2::new(ys, zs))
}

/// Coarsest polygon step (halving from 0.05 m) whose c.g. error is below 1e-6 m.
fn calibrate(s: &Section) -> (f64, Vec<(f64, f64)>, f64) {
    let exact = roll_plane_shift(s, FILL, ACCEL_G, ROLL).unwrap();
    let mut step = 0.05;
    loop {
        let poly = dense_polygon(s, step);
        let (cg, st) = brute(&poly, exact.surface_angle);
        let err = (cg - exact.cg).norm().max((st - exact.static_cg).norm());
        if err < 1e-6 || step < 1e-5 {
            return (step, poly, err);
        }
        step *= 0.5;
    }
}

fn time_per_call(mut f: impl FnMut(), min_secs: f64) -> f64 {
    let mut n = 1usize;
    loop {
        let t = Instant::now();
        for _ in 0..n {
            f();
        }
        let dt = t.elapsed().as_secs_f64();
        if dt > min_secs {
            return dt / n as f64;
        }
        n *= 2;
    }
}

fn main() {
    let shapes = ["circular", "modified_oval", "OPT1", "modified_square"];
    let mut c = Criterion::default().configure_from_args();
    println!("shape            polygon step   vertices  brute err (m)   exact (us)   brute (us)   ratio");
    println!("(exact: one-shot roll_plane_shift, static and tilted surfaces solved from scratch on a built");
    println!(" Section; the Section's construction, which includes its 33-node level table, is timed apart)");
    for name in shapes {
        let s = catalog::section(name).unwrap();
        let (step, poly, err) = calibrate(&s);
        let phi = ACCEL_G.atan() + ROLL;
        let te = time_per_call(|| { black_box(roll_plane_shift(black_box(&s), FILL, ACCEL_G, ROLL).unwrap()); }, 0.3);
        let tb = time_per_call(|| { black_box(brute(black_box(&poly), phi)); }, 0.3);
        // Fixed fill: static liquid solved once (RollPlane), one solve per evaluation; the
        // brute force likewise solves only the dynamic surface.
        let rp = RollPlane::without_start_table(&s, FILL).unwrap();
        let tw = time_per_call(|| { black_box(rp.shift(black_box(ACCEL_G), ROLL).unwrap()); }, 0.3);
        let tbw = time_per_call(|| { black_box(brute_force_cg(black_box(&poly), FILL, phi)); }, 0.3);
        // Fixed fill with a start table (exact solves at 65 surface angles, built once; the
        // searches start from their interpolation and end with the same exact solve).
        let rt = RollPlane::new(&s, FILL).unwrap();
        let tt = time_per_call(|| { black_box(rt.shift(black_box(ACCEL_G), ROLL).unwrap()); }, 0.3);
        let trc = time_per_call(|| { black_box(RollPlane::new(black_box(&s), FILL).unwrap()); }, 0.3);
        let tc = time_per_call(|| { black_box(Section::from_segments(black_box(s.segments().to_vec()), false).unwrap()); }, 0.3);
        println!("{name:<16} {step:>10.2e} m {:>9}  {err:>12.2e}  {:>11.3}  {:>11.1}  {:>7.0}x  | fixed fill, no start table: {:>7.3} us vs {:>8.1} us {:>6.0}x | RollPlane::new (start table): {:>7.3} us {:>6.0}x | Section construction {:.1} us, RollPlane::new {:.1} us", poly.len(), te * 1e6, tb * 1e6, tb / te, tw * 1e6, tbw * 1e6, tbw / tw, tt * 1e6, tbw / tt, tc * 1e6, trc * 1e6);
        // One-shot over a sweep (fills 0.1..0.9, a_y 0.1/0.3/0.5 g, roll 0.05 rad) against the
        // brute force at the same 27 cases (same polygon).
        let cases: Vec<(f64, f64)> = (1..=9).flat_map(|k| [0.1, 0.3, 0.5].map(|a| (0.1 * k as f64, a))).collect();
        let tse = time_per_call(|| { for &(f, a) in &cases { black_box(roll_plane_shift(black_box(&s), f, a, ROLL).unwrap()); } }, 0.3);
        let tsb = time_per_call(|| { for &(f, a) in &cases { let phi = f64::atan(a) + ROLL; black_box(brute_force_cg(black_box(&poly), f, phi)); black_box(brute_force_cg(black_box(&poly), f, 0.0)); } }, 1.0);
        println!("{name:<16} one-shot sweep of {} cases (fill 0.1-0.9, a_y 0.1-0.5 g): {:.3} us vs {:.1} us per case, {:.0}x", cases.len(), tse * 1e6 / cases.len() as f64, tsb * 1e6 / cases.len() as f64, tsb / tse);
        let mut g = c.benchmark_group(format!("slosh2d/{name}"));
        g.bench_function("roll_plane_shift", |b| b.iter(|| roll_plane_shift(black_box(&s), black_box(FILL), ACCEL_G, ROLL).unwrap()));
        g.bench_function("brute_force_polygon", |b| b.iter(|| brute(black_box(&poly), phi)));
        g.bench_function("RollPlane::shift (without start table)", |b| b.iter(|| rp.shift(black_box(ACCEL_G), ROLL).unwrap()));
        g.bench_function("RollPlane::shift (RollPlane::new, start table)", |b| b.iter(|| rt.shift(black_box(ACCEL_G), ROLL).unwrap()));
        g.finish();
    }
    c.final_summary();
}
