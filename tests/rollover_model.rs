//! Static roll-plane model (thesis 3.2-3.3): checks against closed forms, limits and
//! conservation laws (vehicle.md "Exact checks that follow from the physics").
use tankdyn::geometry::{catalog, Section, Vec2};
use tankdyn::rollover::*;
use tankdyn::vehicle::params::{ParamsError, VehicleParams};
use tankdyn::STANDARD_GRAVITY;

fn sec(name: &str) -> Section {
    catalog::section(name).unwrap()
}

/// The static model's vehicle of the default vehicle description.
fn vehicle() -> RollPlaneVehicle {
    RollPlaneVehicle::from_vehicle(&VehicleParams::default()).unwrap()
}

fn run(p: &RollPlaneVehicle, s: &Section, fill: f64, mode: LoadMode, cargo: CargoModel, loading: Loading) -> RolloverResult {
    threshold(p, s, fill, mode, cargo, loading).unwrap()
}

/// Same vehicle with the cargo replaced by a point mass at `cg` (tank frame).
fn point_mass(p: &RollPlaneVehicle, s: &Section, fill: f64, mode: LoadMode, cg: Vec2, loading: Loading) -> RolloverResult {
    let mut comps = build_compartments(p, s, &cleanbore(p, fill), mode, CargoModel::EquivalentRigid).unwrap();
    for c in &mut comps {
        c.cargo = Box::new(FixedCg(cg));
    }
    let model = RollPlaneModel::new(p, comps).unwrap();
    solve(&model, &options(p, loading)).unwrap()
}

/// Composite c.g. height of the whole vehicle, computed from the weights and the settled
/// heights of the upright vehicle alone.
#[test]
fn default_vehicle_file_is_valid_and_bad_input_is_typed() {
    let p = vehicle();
    assert_eq!(p.axles.len(), 3);
    assert!((p.tractor.sprung_weight_n - 46882.0).abs() < 1e-9); // Table 3.1
    assert_eq!(p.trailer.tank_length_m, 12.19);
    assert_eq!(p.axles.iter().map(|a| a.axle_count).collect::<Vec<_>>(), [1, 2, 3]); // Table 3.1: three-axle tractor, triaxle trailer
    let e = VehicleParams::from_toml_file(std::path::Path::new("/nonexistent/vehicle.toml")).unwrap_err();
    assert!(matches!(e, ParamsError::Io { .. }), "{e}");
    let e = VehicleParams::from_toml_str("[tractor]\nmass = 'x'", "broken").unwrap_err();
    assert!(matches!(e, ParamsError::Parse { .. }), "{e}");
    let text = VehicleParams::default().to_toml_string().unwrap();
    let bad = text.replace("roll_stiffness = 3550300.0", "roll_stiffness = -1.0");
    assert_ne!(bad, text);
    let e = VehicleParams::from_toml_str(&bad, "neg").unwrap_err();
    assert!(matches!(e, ParamsError::Invalid { value, .. } if value == -1.0), "{e}");
    let bad = text.replace("tire_lateral_stiffness = 876000.0", "tire_lateral_stiffness = nan");
    assert_ne!(bad, text);
    assert!(matches!(VehicleParams::from_toml_str(&bad, "nan").unwrap_err(), ParamsError::Invalid { value, .. } if value.is_nan()));
    // the same errors through the static model, typed as rollover errors
    let mut broken = VehicleParams::default();
    broken.roll_plane.tire_lateral_stiffness = f64::NAN;
    assert!(matches!(RollPlaneVehicle::from_vehicle(&broken).unwrap_err(), RolloverError::Vehicle(ParamsError::Invalid { .. })));
    let mut one_tractor_axle = VehicleParams::default();
    one_tractor_axle.axles.drain(1..3);
    one_tractor_axle.tandems.clear();
    assert!(matches!(RollPlaneVehicle::from_vehicle(&one_tractor_axle).unwrap_err(), RolloverError::AxleGroup { .. }));
    let s = sec("circular");
    for f in [f64::NAN, 0.0, 1.5, -0.2] {
        let e = threshold(&p, &s, f, LoadMode::VariableLoad, CargoModel::Liquid, Loading::SteadyTurn).unwrap_err();
        assert!(matches!(e, RolloverError::Slosh(_)), "fill {f}: {e}");
    }
}

#[test]
fn load_modes_mass() {
    let p = vehicle();
    let s = sec("modified_oval");
    let vol = s.area() * p.trailer.tank_length_m;
    for fill in [0.3, 0.55, 1.0] {
        let c = build_compartments(&p, &s, &cleanbore(&p, fill), LoadMode::ConstantLoad, CargoModel::Liquid).unwrap();
        let m: f64 = c.iter().map(|c| c.weight_n).sum::<f64>() / STANDARD_GRAVITY;
        assert!((m - p.cargo.constant_load_mass).abs() < 1e-6, "{m}");
        let c = build_compartments(&p, &s, &cleanbore(&p, fill), LoadMode::VariableLoad, CargoModel::Liquid).unwrap();
        let m: f64 = c.iter().map(|c| c.weight_n).sum::<f64>() / STANDARD_GRAVITY;
        assert!((m - p.cargo.variable_load_density * fill * vol).abs() < 1e-6 * m, "{m}");
    }
    // three compartments with identical fill carry the same total as the cleanbore tank
    let three = [(4.0, 0.6), (4.19, 0.6), (4.0, 0.6)];
    let c = build_compartments(&p, &s, &three, LoadMode::VariableLoad, CargoModel::Liquid).unwrap();
    let m: f64 = c.iter().map(|c| c.weight_n).sum::<f64>() / STANDARD_GRAVITY;
    assert!((m - p.cargo.variable_load_density * 0.6 * vol).abs() < 1e-6 * m);
    assert!(build_compartments(&p, &s, &[(5.0, 0.5)], LoadMode::VariableLoad, CargoModel::Liquid).is_err());
}

#[test]
fn rigid_limit_half_track_over_cg_height() {
    // single tires at the same half track t and the same tire rates on every composite axle
    // (with duals the stiff-limit pivot is not unique: the load split between the two
    // outside tires is scale invariant): the rigid vehicle tips at a = t / h_cg. Scaling every
    // stiffness keeps the axles' shares of the roll moment, and the thesis' termination
    // (tractor-rear and trailer inside tires lifted) reaches t / h_cg only if the steer axle's
    // inside tire is unloaded by then: with the tandem's and tri-axle's summed tire rates it
    // still carries 1 % of the weight there (t / h_cg (1 - 2 F / W), -2.03 %, see
    // rollover::composite), with equal composite tire rates it lifts first.
    let mut p = vehicle();
    let t = p.axles[1].inner_half_track_m + 0.5 * p.axles[1].dual_spacing_m; // dual-centre half track
    let (kt, ky) = (p.axles[0].tire_vertical_n_per_m, p.axles[0].tire_lateral_n_per_m);
    for a in &mut p.axles {
        a.inner_half_track_m = t;
        a.dual_spacing_m = 0.0;
        a.tire_vertical_n_per_m = kt;
        a.tire_lateral_n_per_m = ky;
    }
    let stiff = p.stiffened(1e4);
    let s = sec("circular");
    for (fill, mode) in [(0.6, LoadMode::VariableLoad), (0.9, LoadMode::ConstantLoad)] {
        let comps = build_compartments(&stiff, &s, &cleanbore(&stiff, fill), mode, CargoModel::EquivalentRigid).unwrap();
        let w_cargo: f64 = comps.iter().map(|c| c.weight_n).sum();
        let z_cargo = comps[0].cargo.static_cg().unwrap().z;
        let model = RollPlaneModel::new(&stiff, comps).unwrap();
        let (h, _) = model.heights.vehicle_cg_height(&stiff, w_cargo, z_cargo);
        for loading in [Loading::SteadyTurn, Loading::TiltTable] {
            let r = solve(&model, &options(&stiff, loading)).unwrap();
            let exact = t / h;
            let rel = (r.threshold_g - exact) / exact;
            println!("rigid limit fill {fill} {loading:?}: {:.5} g vs t/h = {:.5} g ({:+.4} %), {:?}", r.threshold_g, exact, 100.0 * rel, r.termination);
            assert!(rel.abs() < 0.005, "{rel}");
        }
        // the nominal (compliant) vehicle is well below the rigid limit
        let soft = threshold(&p, &s, fill, mode, CargoModel::EquivalentRigid, Loading::SteadyTurn).unwrap();
        assert!(soft.threshold_g < 0.9 * t / h);
    }
}

#[test]
fn circular_tank_liquid_equals_point_mass_at_centre() {
    let p = vehicle();
    let s = sec("circular");
    let centre = Vec2::new(0.0, 0.5 * s.height());
    let mut constant = Vec::new();
    for fill in [0.3, 0.5, 0.7, 0.9] {
        for mode in [LoadMode::VariableLoad, LoadMode::ConstantLoad] {
            let liq = run(&p, &s, fill, mode, CargoModel::Liquid, Loading::SteadyTurn);
            let pm = point_mass(&p, &s, fill, mode, centre, Loading::SteadyTurn);
            let rel = (liq.threshold_g - pm.threshold_g) / pm.threshold_g;
            println!("circular fill {fill} {mode:?}: liquid {:.6} point mass {:.6} ({rel:.1e})", liq.threshold_g, pm.threshold_g);
            assert!(rel.abs() < 1e-7, "{rel}");
            if mode == LoadMode::ConstantLoad {
                constant.push(liq.threshold_g);
            }
            // the rigid (frozen) cargo is safer than the liquid at partial fill
            let rigid = run(&p, &s, fill, mode, CargoModel::EquivalentRigid, Loading::SteadyTurn);
            assert!(rigid.threshold_g > liq.threshold_g, "{} {}", rigid.threshold_g, liq.threshold_g);
        }
    }
    // constant cargo load: same mass at the same point for every fill -> same threshold
    for c in &constant {
        assert!((c - constant[0]).abs() < 1e-7 * constant[0], "{constant:?}");
    }
    // full tank: liquid = equivalent rigid cargo
    for name in ["circular", "modified_oval"] {
        let s = sec(name);
        let liq = run(&p, &s, 1.0, LoadMode::VariableLoad, CargoModel::Liquid, Loading::SteadyTurn);
        let rig = run(&p, &s, 1.0, LoadMode::VariableLoad, CargoModel::EquivalentRigid, Loading::SteadyTurn);
        assert!(((liq.threshold_g - rig.threshold_g) / rig.threshold_g).abs() < 1e-9, "{name}: {} {}", liq.threshold_g, rig.threshold_g);
    }
}

#[test]
fn halving_the_roll_increment_changes_threshold_below_0_2_percent() {
    let p = vehicle();
    for name in ["modified_oval", "circular"] {
        let s = sec(name);
        for fill in [0.4, 0.8] {
            let comps = |p: &RollPlaneVehicle| build_compartments(p, &s, &cleanbore(p, fill), LoadMode::ConstantLoad, CargoModel::Liquid).unwrap();
            let model = RollPlaneModel::new(&p, comps(&p)).unwrap();
            let o = options(&p, Loading::SteadyTurn);
            let a = solve(&model, &o).unwrap().threshold_g;
            let b = solve(&model, &SolveOptions { roll_increment: 0.5 * o.roll_increment, ..o }).unwrap().threshold_g;
            let rel = (a - b) / b;
            println!("{name} fill {fill}: {a:.6} (dθ) vs {b:.6} (dθ/2): {:+.2e}", rel);
            assert!(rel.abs() < 0.002, "{rel}");
        }
    }
}

#[test]
fn loaded_tanker_plausible_and_history_conserves_load() {
    let p = vehicle();
    for name in ["circular", "modified_oval"] {
        let s = sec(name);
        for (fill, mode) in [(1.0, LoadMode::VariableLoad), (0.9, LoadMode::VariableLoad), (1.0, LoadMode::ConstantLoad)] {
            let r = run(&p, &s, fill, mode, CargoModel::Liquid, Loading::SteadyTurn);
            println!("{name} fill {fill} {mode:?}: {:.4} g ({:?}); Canada's minimum for tank trucks 0.40 g", r.threshold_g, r.termination);
            assert!((0.30..=0.50).contains(&r.threshold_g), "{}", r.threshold_g);
            // eq. 3.8: the tires carry the whole weight at every point of the history
            let comps = build_compartments(&p, &s, &cleanbore(&p, fill), mode, CargoModel::Liquid).unwrap();
            let model = RollPlaneModel::new(&p, comps).unwrap();
            for pt in &r.history {
                let sum: f64 = pt.tire_loads.iter().flatten().sum();
                assert!((sum - model.total_weight).abs() < 1e-6 * model.total_weight, "{sum} {}", model.total_weight);
                assert!(pt.tire_loads.iter().flatten().all(|&f| f >= 0.0));
            }
            // the first lift-off is an inside tire, and at every located lift-off that tire carries nothing
            assert!(!r.lift_offs.is_empty());
            for pt in r.history.iter().filter(|p| p.lift_off.is_some()) {
                let (i, j) = pt.lift_off.unwrap();
                assert!(pt.tire_positions[i][j] > 0.0);
                assert!(pt.tire_loads[i][j] < 1e-3, "{}", pt.tire_loads[i][j]);
            }
        }
    }
}

#[test]
fn tilt_table_mode() {
    let p = vehicle();
    let s = sec("modified_oval");
    let comps = build_compartments(&p, &s, &cleanbore(&p, 0.7), LoadMode::ConstantLoad, CargoModel::Liquid).unwrap();
    let model = RollPlaneModel::new(&p, comps).unwrap();
    let o = options(&p, Loading::SteadyTurn);
    let turn = solve(&model, &o).unwrap();
    let tilt = tilt::tilt_table(&model, &o).unwrap();
    println!("modified_oval 0.7 constant load: steady turn {:.4} g, tilt table {:.4} g (angle {:.2} deg)", turn.threshold_g, tilt.threshold_g, tilt.table_angle.to_degrees());
    assert!((tilt.table_angle.tan() - tilt.threshold_g).abs() < 1e-12);
    // the table's normal load is W cos(alpha) < W: smaller compliant roll, higher threshold
    assert!(tilt.threshold_g > turn.threshold_g);
    assert!(tilt.threshold_g < 1.1 * turn.threshold_g);
}

#[test]
fn full_tank_modified_oval_beats_circular_under_constant_load() {
    // same mass, same vehicle, rigid at fill 1.0: the lower section c.g. (0.825 vs 1.015 m) wins
    let p = vehicle();
    let c = run(&p, &sec("circular"), 1.0, LoadMode::ConstantLoad, CargoModel::Liquid, Loading::SteadyTurn);
    let o = run(&p, &sec("modified_oval"), 1.0, LoadMode::ConstantLoad, CargoModel::Liquid, Loading::SteadyTurn);
    assert!(o.threshold_g > c.threshold_g, "{} {}", o.threshold_g, c.threshold_g);
}

#[test]
fn quasi_static_cg_is_roll_plane_shift() {
    // the cargo's direct c.g. solve is the load-shift library's roll_plane_shift
    use tankdyn::slosh::roll_plane::roll_plane_shift;
    for name in ["circular", "modified_oval", "OPT1", "OPT2u"] {
        let s = sec(name);
        for fill in [0.3, 0.55, 0.9, 1.0] {
            let q = QuasiStaticLiquid::new(s.clone(), fill).unwrap();
            for (a, th) in [(0.0, 0.0), (0.35, 0.14), (-0.2, 0.05), (0.5, -0.1)] {
                let got = q.cg(a, th).unwrap();
                let want = roll_plane_shift(&s, fill, a, th).unwrap().cg;
                assert!((got - want).norm() < 1e-12, "{name} {fill} {a} {th}: {got:?} vs {want:?}");
            }
        }
    }
    assert!(QuasiStaticLiquid::new(sec("circular"), 1.2).is_err());
    assert!(QuasiStaticLiquid::new(sec("circular"), 0.5).unwrap().cg(f64::NAN, 0.0).is_err());
}
