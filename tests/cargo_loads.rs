//! Cargo loads: mass, force, moment, rigid equivalent, bad input.
mod slosh3d_support;

use slosh3d_support::{circle, eight_arc_like, rectangle};
use tankdyn::slosh::loads::{gravity_in_tank_frame, Cargo, CargoInput, CargoMode};
use tankdyn::slosh::tank3d::{Compartment, Tank};
use tankdyn::slosh::SloshError;
use tankdyn::STANDARD_GRAVITY as G;

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b} (diff {:e})", a - b);
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

#[test]
fn mass_force_and_moment() {
    let section = eight_arc_like();
    let tank = Tank::new(section.clone(), vec![Compartment { length: 4.0, fill: 0.6 }, Compartment { length: 8.19, fill: 0.8 }]).unwrap();
    let density = 850.0;
    let cargo = Cargo::new(tank, density, CargoMode::QuasiStatic).unwrap();
    let mass = density * section.area() * (4.0 * 0.6 + 8.19 * 0.8);
    close(cargo.mass(), mass, 1e-9 * mass, "mass = density x volume x fill");
    let input = CargoInput { accel: [-0.3 * G, 0.25 * G, 0.0], roll: 0.04, pitch: -0.02 };
    let load = cargo.evaluate(&input).unwrap();
    let g = gravity_in_tank_frame(input.roll, input.pitch);
    for i in 0..3 {
        close(load.force[i], mass * (g[i] - input.accel[i]), 1e-9 * mass, "force = m (g - a)");
    }
    let m = cross(load.cg, load.force);
    for i in 0..3 {
        close(load.moment[i], m[i], 1e-6, "moment = cg x force");
    }
    // Braking (a_x < 0) moves the liquid forward, a left turn (a_y > 0) to the right (-y).
    assert!(load.cg[0] > load.static_cg[0] && load.cg[1] < load.static_cg[1]);
    // The inertia about the origin = about the c.g. + parallel axis.
    let c = load.cg;
    let r2 = c[0] * c[0] + c[1] * c[1] + c[2] * c[2];
    for i in 0..3 {
        for j in 0..3 {
            let pa = mass * (if i == j { r2 } else { 0.0 } - c[i] * c[j]);
            close(load.inertia_origin[i][j], load.inertia_cg[i][j] + pa, 1e-9 * load.inertia_origin[0][0], "parallel axis");
        }
    }
}

#[test]
fn rigid_cargo_freezes_cg_and_inertia() {
    let tank = Tank::cleanbore(circle(1.0), 12.19, 0.5).unwrap();
    let liquid = Cargo::new(tank.clone(), 1000.0, CargoMode::QuasiStatic).unwrap();
    let rigid = Cargo::new(tank, 1000.0, CargoMode::Rigid).unwrap();
    let rest = CargoInput::default();
    let l0 = liquid.evaluate(&rest).unwrap();
    let input = CargoInput { accel: [0.0, 0.3 * G, 0.0], roll: 0.05, pitch: 0.0 };
    let l = liquid.evaluate(&input).unwrap();
    let r = rigid.evaluate(&input).unwrap();
    assert_eq!(r.cg, l0.cg);
    assert_eq!(r.static_cg, l.static_cg);
    assert_eq!(r.inertia_cg, l0.inertia_cg);
    assert_eq!(r.force, l.force);
    assert!((l.cg[1] - r.cg[1]).abs() > 0.05, "the liquid moves, the rigid cargo does not");
    // At rest both coincide; at 100 % fill both coincide under any input.
    let full = Tank::cleanbore(circle(1.0), 12.19, 1.0).unwrap();
    let a = Cargo::new(full.clone(), 1000.0, CargoMode::QuasiStatic).unwrap().evaluate(&input).unwrap();
    let b = Cargo::new(full, 1000.0, CargoMode::Rigid).unwrap().evaluate(&input).unwrap();
    for i in 0..3 {
        close(a.cg[i], b.cg[i], 1e-12, "full tank cg");
        close(a.moment[i], b.moment[i], 1e-6, "full tank moment");
    }
}

#[test]
fn static_cg_of_level_box() {
    let tank = Tank::cleanbore(rectangle(2.0, 1.8), 10.0, 0.5).unwrap();
    let cargo = Cargo::new(tank, 1000.0, CargoMode::QuasiStatic).unwrap();
    let load = cargo.evaluate(&CargoInput::default()).unwrap();
    close(load.static_cg[2], 0.45, 1e-12, "static Z");
    close(load.moment[0], 0.0, 1e-9, "no roll moment at rest");
    close(load.force[2], -cargo.mass() * G, 1e-6, "weight");
}

#[test]
fn bad_input_is_a_typed_error_naming_the_value() {
    let s = circle(1.0);
    assert_eq!(Tank::cleanbore(s.clone(), 10.0, 1.2).unwrap_err(), SloshError::FillOutOfRange(1.2));
    assert_eq!(Tank::cleanbore(s.clone(), 10.0, 0.0).unwrap_err(), SloshError::FillOutOfRange(0.0));
    assert_eq!(Tank::cleanbore(s.clone(), 10.0, -0.1).unwrap_err(), SloshError::FillOutOfRange(-0.1));
    assert!(matches!(Tank::cleanbore(s.clone(), 10.0, f64::NAN).unwrap_err(), SloshError::NonFinite { value, .. } if value.is_nan()));
    assert!(matches!(Tank::cleanbore(s.clone(), -3.0, 0.5).unwrap_err(), SloshError::InvalidParameter { value, .. } if value == -3.0));
    assert!(matches!(Tank::cleanbore(s.clone(), 0.0, 0.5).unwrap_err(), SloshError::InvalidParameter { value, .. } if value == 0.0));
    assert!(matches!(Tank::cleanbore(s.clone(), f64::INFINITY, 0.5).unwrap_err(), SloshError::NonFinite { .. }));
    assert!(matches!(Tank::new(s.clone(), vec![]).unwrap_err(), SloshError::InvalidParameter { .. }));
    let tank = Tank::cleanbore(s, 10.0, 0.5).unwrap();
    assert!(matches!(Cargo::new(tank.clone(), 0.0, CargoMode::Rigid).unwrap_err(), SloshError::InvalidParameter { value, .. } if value == 0.0));
    assert!(matches!(Cargo::new(tank.clone(), -800.0, CargoMode::Rigid).unwrap_err(), SloshError::InvalidParameter { value, .. } if value == -800.0));
    assert!(matches!(Cargo::new(tank.clone(), f64::NAN, CargoMode::Rigid).unwrap_err(), SloshError::NonFinite { .. }));
    for mode in [CargoMode::QuasiStatic, CargoMode::Rigid] {
        let cargo = Cargo::new(tank.clone(), 1000.0, mode).unwrap();
        // Free fall: no apparent gravity.
        let err = cargo.evaluate(&CargoInput { accel: [0.0, 0.0, -G], roll: 0.0, pitch: 0.0 }).unwrap_err();
        assert!(matches!(err, SloshError::NoApparentGravity { fz, .. } if fz.abs() < 1e-9), "{err:?}");
        let err = cargo.evaluate(&CargoInput { accel: [f64::NAN, 0.0, 0.0], roll: 0.0, pitch: 0.0 }).unwrap_err();
        assert!(matches!(err, SloshError::NonFinite { value, .. } if value.is_nan()));
        let err = cargo.evaluate(&CargoInput { accel: [0.0; 3], roll: f64::INFINITY, pitch: 0.0 }).unwrap_err();
        assert!(matches!(err, SloshError::NonFinite { value, .. } if value == f64::INFINITY));
        assert!(err.to_string().contains("inf"), "{err}");
    }
    assert!(matches!(tank.load_shift([0.0, 1e-9, 0.0]).unwrap_err(), SloshError::NoApparentGravity { .. }));
}
