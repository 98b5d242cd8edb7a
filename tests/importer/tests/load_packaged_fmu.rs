//! An independent importer (the `fmi` crate, 0.8) loads the packaged fmu/TankSlosh.fmu,
//! looks the variables up by name in its own parse of modelDescription.xml, and steps two
//! instances side by side.
use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use std::path::PathBuf;

const G: f64 = 9.80665;

fn fmu_path() -> PathBuf {
    std::env::var_os("TANKDYN_FMU")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../fmu/TankSlosh.fmu"))
}

fn vr(import: &Fmi2Import, name: &str) -> u32 {
    import
        .model_description()
        .get_model_variables()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no variable {name} in modelDescription.xml"))
        .value_reference
}

#[test]
fn two_instances_of_the_packaged_fmu_step_independently() {
    let path = fmu_path();
    let import: Fmi2Import = fmi::import::from_path(&path)
        .unwrap_or_else(|e| panic!("cannot import {} (run `cargo run --release -- package`): {e:?}", path.display()));
    let md = import.model_description();
    assert_eq!(md.fmi_version, "2.0");
    assert_eq!(md.model_name, "TankSlosh");

    let fill = vr(&import, "cargo.fill");
    let accel = [vr(&import, "accel.x"), vr(&import, "accel.y")];
    let roll = vr(&import, "tank.roll");
    let mass = vr(&import, "cargo.mass");
    let force = [vr(&import, "cargo.force.x"), vr(&import, "cargo.force.y"), vr(&import, "cargo.force.z")];
    let cg_y = vr(&import, "cargo.cg.y");

    let mut a = import.instantiate_cs("a", false, false).expect("instance a");
    let mut b = import.instantiate_cs("b", false, false).expect("instance b");
    for (inst, f) in [(&mut a, 0.6), (&mut b, 0.3)] {
        inst.setup_experiment(None, 0.0, Some(1.0)).expect("setup");
        inst.set_real(&[fill], &[f]).expect("set fill");
        inst.enter_initialization_mode().expect("enter init");
        inst.exit_initialization_mode().expect("exit init");
    }
    let mut masses = [0.0; 2];
    let mut read = [0.0; 5];
    let h = 0.1;
    for k in 0..10 {
        let t = k as f64 * h;
        // a braking turn on instance a, at rest on instance b
        a.set_real(&accel, &[-0.2 * G, 0.25 * G]).expect("inputs a");
        a.set_real(&[roll], &[0.03]).expect("roll a");
        a.do_step(t, h, true).expect("step a");
        b.do_step(t, h, true).expect("step b");
        for (i, inst) in [&mut a, &mut b].into_iter().enumerate() {
            let vrs = [mass, force[0], force[1], force[2], cg_y];
            inst.get_real(&vrs, &mut read).expect("outputs");
            masses[i] = read[0];
            let m = read[0];
            if i == 0 {
                // specific force on the liquid: f = g_tank - a_tank, g_tank = g (0, -sin r, -cos r)
                let fx = -(-0.2 * G);
                let fy = -G * 0.03f64.sin() - 0.25 * G;
                let fz = -G * 0.03f64.cos();
                assert!((read[1] - m * fx).abs() < 1e-9 * m * G, "force.x {} vs {}", read[1], m * fx);
                assert!((read[2] - m * fy).abs() < 1e-9 * m * G, "force.y {} vs {}", read[2], m * fy);
                assert!((read[3] - m * fz).abs() < 1e-9 * m * G, "force.z {} vs {}", read[3], m * fz);
                assert!(read[4] < 0.0, "a left turn moves the liquid right (-y): cg.y = {}", read[4]);
            } else {
                assert!((read[3] + m * G).abs() < 1e-9 * m * G, "at rest the liquid weighs m g");
                assert!(read[4].abs() < 1e-9, "at rest the c.g. is on the centre line: {}", read[4]);
            }
        }
    }
    // mass = density * fill * area * length: the two instances keep their own fill
    assert!((masses[0] / masses[1] - 2.0).abs() < 1e-12, "mass ratio {}", masses[0] / masses[1]);
    a.terminate().expect("terminate a");
    b.terminate().expect("terminate b");
}
