//! TankSlosh through the C API of the library (the same functions the .so exports): the
//! state-machine probes, outputs in initialization mode, two instances in two threads,
//! fmi2Discard and the status queries, the golden modelDescription.xml.
use tankdyn::fmi::ffi::*;
use tankdyn::fmi::tank_slosh::{vr, GUID, INFO};

const G: f64 = tankdyn::STANDARD_GRAVITY;

#[path = "fmi_common/mod.rs"]
mod fmi_common;
use fmi_common::{get, instantiate_raw as instantiate, Log};


const OUTPUTS: [u32; 13] = [
    vr::CG_X, vr::CG_Y, vr::CG_Z, vr::MASS, vr::IXX, vr::IYY, vr::IZZ,
    vr::FORCE_X, vr::FORCE_Y, vr::FORCE_Z, vr::MOMENT_X, vr::MOMENT_Y, vr::MOMENT_Z,
];

fn set(c: Fmi2Component, vrs: &[u32], values: &[f64]) -> i32 {
    unsafe { fmi2SetReal(c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
}

fn initialise(c: Fmi2Component, fill: f64) {
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(set(c, &[vr::CARGO_FILL], &[fill]), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
    }
}

#[test]
fn state_machine_probes_return_error_with_a_message() {
    let log = Log::new();
    unsafe {
        // wrong GUID
        assert!(instantiate(&log, "{00000000-0000-0000-0000-000000000000}").is_null());
        assert!(log.last().contains("matches no model"), "{}", log.last());
        // NULL instance (no logger exists without an instance: the message goes to stderr)
        assert_eq!(fmi2DoStep(std::ptr::null_mut(), 0.0, 0.1, 1), 3);
        assert_eq!(fmi2GetReal(std::ptr::null_mut(), [vr::MASS].as_ptr(), 1, [0.0].as_mut_ptr()), 3);
        fmi2FreeInstance(std::ptr::null_mut());

        let c = instantiate(&log, GUID);
        assert!(!c.is_null());
        // GetReal while instantiated
        let mut x = [0.0];
        assert_eq!(fmi2GetReal(c, [vr::MASS].as_ptr(), 1, x.as_mut_ptr()), 3);
        assert!(log.last().contains("fmi2GetReal: illegal call sequence"), "{}", log.last());
        assert_eq!(fmi2Reset(c), 0);
        // DoStep before initialization
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), 3);
        assert!(log.last().contains("fmi2DoStep: illegal call sequence"), "{}", log.last());
        assert_eq!(fmi2Reset(c), 0);
        // unknown tank shape, then a fill ratio outside [0, 1]
        let shape = [c"no_such_tank".as_ptr()];
        assert_eq!(fmi2SetString(c, [vr::TANK_SHAPE].as_ptr(), 1, shape.as_ptr()), 3);
        assert!(log.last().contains("tank.shape = no_such_tank rejected"), "{}", log.last());
        assert_eq!(set(c, &[vr::CARGO_FILL], &[1.5]), 3);
        assert!(log.last().contains("cargo.fill = 1.5 rejected"), "{}", log.last());
        initialise(c, 0.5);
        // wrong communication point
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), 0);
        assert_eq!(fmi2DoStep(c, 0.3, 0.1, 1), 3);
        assert!(log.last().contains("currentCommunicationPoint 0.3"), "{}", log.last());
        assert_eq!(fmi2Reset(c), 0);
        initialise(c, 0.5);
        // unknown value reference
        assert_eq!(set(c, &[4711], &[1.0]), 3);
        assert!(log.last().contains("unknown value reference 4711"), "{}", log.last());
        // NaN input
        assert_eq!(set(c, &[vr::ACCEL_Y], &[f64::NAN]), 3);
        assert!(log.last().contains("accel.y = NaN rejected"), "{}", log.last());
        // a fixed parameter after initialization
        assert_eq!(set(c, &[vr::TANK_LENGTH], &[10.0]), 3);
        assert!(log.last().contains("tank.length"), "{}", log.last());
        // an output cannot be set
        assert_eq!(set(c, &[vr::MASS], &[1.0]), 3);
        // the instance still works after rejected values
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), 0);
        assert_eq!(fmi2Terminate(c), 0);
        fmi2FreeInstance(c);
    }
    let messages = log.0.lock().unwrap();
    assert!(messages.iter().all(|(s, cat, _)| *s == 3 && cat == "logStatusError"));
}

#[test]
fn outputs_are_valid_in_initialization_mode() {
    let log = Log::new();
    let c = instantiate(&log, GUID);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        let shape = [c"circular".as_ptr()];
        assert_eq!(fmi2SetString(c, [vr::TANK_SHAPE].as_ptr(), 1, shape.as_ptr()), 0);
        assert_eq!(set(c, &[vr::CARGO_FILL, vr::CARGO_DENSITY, vr::TANK_LENGTH], &[0.6, 800.0, 10.0]), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        let out = get(c, &OUTPUTS);
        // mass = density * fill * cross-section area * length (circle R = 1.015 m, catalogue)
        let area = tankdyn::geometry::catalog::section("circular").unwrap().area();
        let mass = 800.0 * 0.6 * area * 10.0;
        assert!((out[3] - mass).abs() < 1e-9 * mass, "mass {} vs {}", out[3], mass);
        // at rest: on the centre line, at mid-length, weight straight down, no moment about z
        assert!(out[0].abs() < 1e-9 && out[1].abs() < 1e-9, "cg {:?}", &out[..3]);
        assert!((out[9] + mass * G).abs() < 1e-9 * mass * G);
        assert!(out[12].abs() < 1e-6);
        // a lateral input in initialization mode already moves the outputs
        assert_eq!(set(c, &[vr::ACCEL_Y], &[0.3 * G]), 0);
        let turned = get(c, &OUTPUTS);
        assert!(turned[1] < -0.01, "left turn: liquid to the right, cg.y = {}", turned[1]);
        assert!((turned[8] + 0.3 * G * mass).abs() < 1e-9 * mass * G, "force.y = -m a_y");
        fmi2FreeInstance(c);
    }
}

fn run_sequence(accel_y: f64, fill: f64, steps: usize) -> Vec<Vec<f64>> {
    let log = Log::new();
    let c = instantiate(&log, GUID);
    initialise(c, fill);
    let mut rows = Vec::new();
    let h = 0.01;
    for k in 0..steps {
        let t = k as f64 * h;
        let inputs = [-0.2 * G * (t * 3.0).sin(), accel_y * (t * 2.0).cos(), 0.05 * (t * 5.0).sin()];
        assert_eq!(set(c, &[vr::ACCEL_X, vr::ACCEL_Y, vr::TANK_ROLL], &inputs), 0);
        assert_eq!(unsafe { fmi2DoStep(c, t, h, 1) }, 0);
        rows.push(get(c, &OUTPUTS));
    }
    unsafe { fmi2FreeInstance(c) };
    rows
}

#[test]
fn two_instances_in_two_threads_equal_sequential_runs() {
    let steps = 300;
    let sequential = [run_sequence(0.3 * G, 0.5, steps), run_sequence(-0.25 * G, 0.8, steps)];
    let a = std::thread::spawn(move || run_sequence(0.3 * G, 0.5, steps));
    let b = std::thread::spawn(move || run_sequence(-0.25 * G, 0.8, steps));
    let parallel = [a.join().unwrap(), b.join().unwrap()];
    assert_eq!(sequential, parallel, "bit-identical results");
    assert_ne!(sequential[0], sequential[1]);
}

#[test]
fn no_apparent_gravity_discards_and_answers_the_status_queries() {
    let log = Log::new();
    let c = instantiate(&log, GUID);
    initialise(c, 0.5);
    unsafe {
        assert_eq!(fmi2DoStep(c, 0.0, 0.5, 1), 0);
        // tank on its side (roll 90 deg) accelerating at -g along y: f = g_tank - a = 0
        assert_eq!(set(c, &[vr::TANK_ROLL, vr::ACCEL_Y], &[std::f64::consts::FRAC_PI_2, -G]), 0);
        assert_eq!(fmi2DoStep(c, 0.5, 0.5, 1), 2);
        let m = log.0.lock().unwrap().last().cloned().unwrap();
        assert_eq!((m.0, m.1.as_str()), (2, "logStatusDiscard"));
        let mut terminated = 0;
        assert_eq!(fmi2GetBooleanStatus(c, 3, &mut terminated), 0);
        assert_eq!(terminated, 1);
        let mut last = f64::NAN;
        assert_eq!(fmi2GetRealStatus(c, 2, &mut last), 0);
        assert_eq!(last, 0.5);
        assert_eq!(fmi2DoStep(c, 0.5, 0.5, 1), 3, "no step after a discard");
        assert_eq!(fmi2Terminate(c), 0);
        fmi2FreeInstance(c);
    }
}

#[test]
fn golden_model_description_equals_the_generated_one() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    tankdyn::packaging::check_golden(root, &INFO).unwrap();
}

#[test]
fn variables_table_is_consistent() {
    let vars = INFO.variables;
    for (i, a) in vars.iter().enumerate() {
        for b in &vars[i + 1..] {
            assert_ne!(a.value_reference, b.value_reference, "{} and {}", a.name, b.name);
            assert_ne!(a.name, b.name);
        }
    }
    // the contract names of issue 3
    for name in [
        "tank.shape", "tank.length", "cargo.fill", "cargo.density", "accel.x", "accel.y", "tank.roll", "tank.pitch",
        "cargo.cg.x", "cargo.cg.y", "cargo.cg.z", "cargo.mass", "cargo.Ixx", "cargo.Iyy", "cargo.Izz",
        "cargo.force.x", "cargo.force.y", "cargo.force.z", "cargo.moment.x", "cargo.moment.y", "cargo.moment.z",
    ] {
        assert!(INFO.variable_by_name(name).is_some(), "{name} missing");
    }
    // every Real variable can be read in initialization mode through the table's references
    let log = Log::new();
    let c = instantiate(&log, GUID);
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
    }
    let reals: Vec<u32> = vars
        .iter()
        .filter(|v| matches!(v.kind, tankdyn::fmi::variables::Kind::Real { .. }))
        .map(|v| v.value_reference)
        .collect();
    let values = get(c, &reals);
    assert!(values.iter().all(|x| x.is_finite()));
    unsafe { fmi2FreeInstance(c) };
}
