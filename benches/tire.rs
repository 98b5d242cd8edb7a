//! Cost of one tire evaluation: Magic Formula combined Fx/Fy/Mz (both combined-slip
//! methods), pure Fy, and the full transient-slip right-hand side.
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use tankdyn::vehicle::tire::{CombinedSlipMethod, ContactVelocity, MagicFormula, SlipInput, TransientSlip, TransientSlipState};

fn bench(c: &mut Criterion) {
    let fe = MagicFormula::default_tire();
    let wf = MagicFormula { combined: CombinedSlipMethod::WeightingFunctions, ..fe.clone() };
    let input = SlipInput { fz: 27e3, kappa: -0.07, alpha: 0.03, gamma: 0.01, mu_road: 0.9 };
    // Machine calibration: one atan + one sin (the pure-slip curve costs about 3 such pairs).
    c.bench_function("calibration_sin_atan", |b| b.iter(|| black_box(black_box(0.37_f64).atan()).sin()));
    c.bench_function("mf_combined_friction_ellipse", |b| b.iter(|| fe.forces_unchecked(black_box(&input))));
    c.bench_function("mf_combined_weighting_functions", |b| b.iter(|| wf.forces_unchecked(black_box(&input))));
    c.bench_function("mf_checked_friction_ellipse", |b| b.iter(|| fe.forces(black_box(&input)).unwrap()));
    c.bench_function("mf_pure_fy", |b| b.iter(|| fe.fy_pure(black_box(27e3), black_box(0.03), 0.0, 1.0)));
    let model = TransientSlip::default();
    let state = TransientSlipState { kappa: -0.07, lateral: 0.03 };
    let v = ContactVelocity { vx: 25.0, vy: 0.75, omega: 50.0 };
    c.bench_function("transient_slip_rhs_and_forces", |b| {
        b.iter(|| model.evaluate(&fe, black_box(&state), black_box(&v), 27e3, 0.01, 0.9).unwrap())
    });
    let v_low = ContactVelocity { vx: 0.3, vy: 0.01, omega: 0.7 };
    c.bench_function("transient_slip_rhs_low_speed", |b| {
        b.iter(|| model.evaluate(&fe, black_box(&state), black_box(&v_low), 27e3, 0.01, 0.9).unwrap())
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
