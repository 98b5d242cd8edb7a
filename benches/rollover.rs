//! Static rollover threshold: one threshold point (build the model + incremental solve to
//! relative rollover) for the liquid cargo. Target: <= 10 ms per point.
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use tankdyn::geometry::catalog;
use tankdyn::rollover::{threshold, CargoModel, Loading, LoadMode, RollPlaneVehicle};
use tankdyn::vehicle::params::VehicleParams;

fn bench(c: &mut Criterion) {
    let p = RollPlaneVehicle::from_vehicle(&VehicleParams::default()).unwrap();
    for name in ["circular", "modified_oval", "OPT1"] {
        let s = catalog::section(name).unwrap();
        c.bench_function(&format!("rollover_threshold_{name}_fill0.6_constant_load"), |b| {
            b.iter(|| threshold(&p, &s, black_box(0.6), LoadMode::ConstantLoad, CargoModel::Liquid, Loading::SteadyTurn).unwrap().threshold_g)
        });
    }
}

criterion_group!(benches, bench);
criterion_main!(benches);
