//! Thesis findings of chapter 3 reproduced with the static roll-plane model: the crossover of
//! circular and modified-oval tanks under constant cargo load, the gains of OPT1 / OPT2 in
//! their design fill ranges, the convergence sweep over every tank, fill and load mode, and
//! the rigid-limit error against the stiffness factor. Each test prints
//! its numbers; the assertions are the qualitative findings, the numbers go to the notes.
use tankdyn::geometry::{catalog, Section};
use tankdyn::rollover::*;
use tankdyn::vehicle::params::VehicleParams;

fn sec(name: &str) -> Section {
    catalog::section(name).unwrap()
}

/// The static model's vehicle of the default vehicle description.
fn vehicle() -> RollPlaneVehicle {
    RollPlaneVehicle::from_vehicle(&VehicleParams::default()).unwrap()
}

fn thr(p: &RollPlaneVehicle, s: &Section, fill: f64, mode: LoadMode) -> f64 {
    threshold(p, s, fill, mode, CargoModel::Liquid, Loading::SteadyTurn).unwrap().threshold_g
}

#[test]
fn circular_beats_modified_oval_at_low_fill_and_loses_at_high_fill_constant_load() {
    let p = vehicle();
    let (c, o) = (sec("circular"), sec("modified_oval"));
    let d = |f: f64| thr(&p, &c, f, LoadMode::ConstantLoad) - thr(&p, &o, f, LoadMode::ConstantLoad);
    for f in [0.3, 0.4, 0.5, 0.6] {
        assert!(d(f) > 0.0, "fill {f}: circular {} <= modified oval", d(f));
    }
    for f in [0.9, 1.0] {
        assert!(d(f) < 0.0, "fill {f}: modified oval {} <= circular", -d(f));
    }
    // bisection for the crossover fill (the sign change is unique on the 0.1 grid)
    let (mut lo, mut hi) = (0.6, 0.9);
    while hi - lo > 1e-4 {
        let m = 0.5 * (lo + hi);
        if d(m) > 0.0 { lo = m } else { hi = m }
    }
    let x = 0.5 * (lo + hi);
    println!("constant cargo load: circular = modified oval at fill {x:.4} (threshold {:.4} g)", thr(&p, &c, x, LoadMode::ConstantLoad));
    assert!(x > 0.6 && x < 0.9);
}

#[test]
fn opt1_and_opt2_beat_both_conventional_tanks_in_their_fill_ranges() {
    let p = vehicle();
    let conv = [("circular", sec("circular")), ("modified_oval", sec("modified_oval"))];
    for (opt, fills) in [("OPT1", [0.5, 0.6, 0.7]), ("OPT2", [0.7, 0.8, 0.9])] {
        let s = sec(opt);
        for mode in [LoadMode::ConstantLoad, LoadMode::VariableLoad] {
            for f in fills {
                let t = thr(&p, &s, f, mode);
                for (cn, cs) in &conv {
                    let tc = thr(&p, cs, f, mode);
                    let gain = 100.0 * (t - tc) / tc;
                    println!("{opt} vs {cn}, {mode:?}, fill {f}: {t:.4} vs {tc:.4} g, gain {gain:+.2} %");
                    assert!(gain > 0.0, "{opt} does not beat {cn} at fill {f} ({mode:?}): {gain:+.2} %");
                }
            }
        }
    }
}

/// 210 points x 3 solves: 2.5 s in the debug profile (measured), so not ignored.
#[test]
fn convergence_sweep_halving_the_roll_increment() {
    let p = vehicle();
    let mut worst: (f64, String) = (0.0, String::new());
    let mut n = 0;
    for name in ["circular", "modified_oval", "OPT1", "OPT2", "OPT1u", "OPT2u", "optimal_oval"] {
        let s = sec(name);
        for mode in [LoadMode::VariableLoad, LoadMode::ConstantLoad] {
            for k in 0..=14 {
                let fill = 0.3 + 0.05 * k as f64;
                let comps = build_compartments(&p, &s, &cleanbore(&p, fill), mode, CargoModel::Liquid).unwrap();
                let model = RollPlaneModel::new(&p, comps).unwrap();
                let o = options(&p, Loading::SteadyTurn);
                let a = solve(&model, &o).unwrap().threshold_g;
                let b = solve(&model, &SolveOptions { roll_increment: 0.5 * o.roll_increment, ..o }).unwrap().threshold_g;
                let rel = (a - b).abs() / b;
                n += 1;
                if rel > worst.0 {
                    worst = (rel, format!("{name} {mode:?} fill {fill:.2}: {a:.6} vs {b:.6}"));
                }
            }
        }
    }
    println!("halving the roll increment (0.1 -> 0.05 deg), {n} points: largest change {:.3e} ({})", worst.0, worst.1);
    assert!(worst.0 < 0.002, "{worst:?}");
}

#[test]
fn rigid_limit_error_against_stiffness_factor() {
    // the error falls about tenfold per decade of stiffness and is inside 0.5 % from x100 on
    // as rollover_model::rigid_limit_half_track_over_cg_height, for a range of factors
    let mut p = vehicle();
    let t = p.axles[1].inner_half_track_m + 0.5 * p.axles[1].dual_spacing_m;
    let (kt, ky) = (p.axles[0].tire_vertical_n_per_m, p.axles[0].tire_lateral_n_per_m);
    for a in &mut p.axles {
        a.inner_half_track_m = t;
        a.dual_spacing_m = 0.0;
        a.tire_vertical_n_per_m = kt;
        a.tire_lateral_n_per_m = ky;
    }
    let s = sec("circular");
    let mut errors = Vec::new();
    for factor in [1.0, 10.0, 100.0, 1e3, 1e4, 1e5] {
        let stiff = p.stiffened(factor);
        let comps = build_compartments(&stiff, &s, &cleanbore(&stiff, 0.6), LoadMode::VariableLoad, CargoModel::EquivalentRigid).unwrap();
        let w_cargo: f64 = comps.iter().map(|c| c.weight_n).sum();
        let z = comps[0].cargo.static_cg().unwrap().z;
        let model = RollPlaneModel::new(&stiff, comps).unwrap();
        let (h, _) = model.heights.vehicle_cg_height(&stiff, w_cargo, z);
        let r = solve(&model, &options(&stiff, Loading::SteadyTurn)).unwrap();
        let err = (r.threshold_g - t / h) / (t / h);
        println!("stiffness x {factor:>7}: threshold {:.5} g, t/h = {t:.4}/{h:.4} = {:.5} g, error {:+.4} %", r.threshold_g, t / h, 100.0 * err);
        errors.push(err.abs());
    }
    for w in errors.windows(2) {
        assert!(w[1] < w[0], "{errors:?}");
    }
    assert!(errors[2..].iter().all(|&e| e < 0.005), "{errors:?}");
}
