//! C-API tests of the glue against the internal test model (the product model TankSlosh is
//! tested through the packaged FMU in tests/fmi_*.rs and python/).
use super::*;
use crate::fmi::test_model::{GUID, INTERNAL_STEP, VR_LABEL, VR_LIMIT, VR_TAU, VR_U, VR_Y};
use std::sync::Mutex;

/// One logged message: (status, category, format, text).
type Logged = (i32, String, String, String);

struct Log(Mutex<Vec<Logged>>);

/// A non-variadic logger with the ABI of `logger(env, name, status, category, "%s", text)`
/// on x86-64 System V (this FMU always passes exactly one vararg, a `char*`).
unsafe extern "C" fn capture(env: *mut c_void, _name: Fmi2String, status: Fmi2Status, category: Fmi2String, format: Fmi2String, text: Fmi2String) {
    let log = &*(env as *const Log);
    let s = |p: *const c_char| CStr::from_ptr(p).to_string_lossy().into_owned();
    log.0.lock().unwrap().push((status, s(category), s(format), s(text)));
}

fn callbacks(log: &Log) -> Fmi2CallbackFunctions {
    type Plain = unsafe extern "C" fn(*mut c_void, Fmi2String, Fmi2Status, Fmi2String, Fmi2String, Fmi2String);
    // SAFETY: see `capture`: identical register assignment for the arguments passed.
    let logger: Fmi2CallbackLogger = unsafe { std::mem::transmute::<Plain, Fmi2CallbackLogger>(capture) };
    Fmi2CallbackFunctions {
        logger: Some(logger),
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: log as *const Log as *mut c_void,
    }
}

fn instantiate(log: &Log, guid: &CStr) -> Fmi2Component {
    let cb = callbacks(log);
    // callbacks live on the stack of this function only: the FMU must copy them.
    unsafe { fmi2Instantiate(c"lag".as_ptr(), 1, guid.as_ptr(), c"file:///tmp/x%20y/resources".as_ptr(), &cb, 0, 0) }
}

fn guid() -> CString {
    CString::new(GUID).unwrap()
}

fn last_error(log: &Log) -> Logged {
    log.0.lock().unwrap().last().cloned().expect("a log message")
}

fn to_step_complete(c: Fmi2Component) {
    unsafe {
        assert_eq!(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, 10.0), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
    }
}

#[test]
fn null_instance_is_harmless_everywhere() {
    let n = std::ptr::null_mut();
    let vr = [VR_Y];
    let mut x = [0.0];
    unsafe {
        fmi2FreeInstance(n);
        assert_eq!(fmi2SetupExperiment(n, 0, 0.0, 0.0, 0, 0.0), 3);
        assert_eq!(fmi2EnterInitializationMode(n), 3);
        assert_eq!(fmi2DoStep(n, 0.0, 0.1, 1), 3);
        assert_eq!(fmi2GetReal(n, vr.as_ptr(), 1, x.as_mut_ptr()), 3);
        assert_eq!(fmi2Terminate(n), 3);
        assert_eq!(fmi2Reset(n), 3);
        assert_eq!(fmi2GetFMUstate(n, std::ptr::null_mut()), 3);
    }
}

#[test]
fn wrong_guid_logs_and_returns_null() {
    let log = Log(Mutex::new(Vec::new()));
    let c = instantiate(&log, c"{not-a-guid}");
    assert!(c.is_null());
    let (status, category, format, text) = last_error(&log);
    assert_eq!((status, category.as_str(), format.as_str()), (3, "logStatusError", "%s"));
    assert!(text.contains("{not-a-guid}"), "{text}");
    // and a model-exchange request is refused too
    let cb = callbacks(&log);
    let g = guid();
    let me = unsafe { fmi2Instantiate(c"lag".as_ptr(), 0, g.as_ptr(), std::ptr::null(), &cb, 0, 0) };
    assert!(me.is_null());
    assert!(last_error(&log).3.contains("fmuType 0"));
}

#[test]
fn call_order_errors_are_logged_and_move_to_error_state() {
    let log = Log(Mutex::new(Vec::new()));
    let c = instantiate(&log, &guid());
    assert!(!c.is_null());
    let vr = [VR_Y];
    let mut y = [f64::NAN];
    unsafe {
        // GetReal while instantiated
        assert_eq!(fmi2GetReal(c, vr.as_ptr(), 1, y.as_mut_ptr()), 3);
        assert!(last_error(&log).3.contains("fmi2GetReal: illegal call sequence"));
        assert_eq!(component_state(c), Some(State::Error));
        // only Reset brings it back
        assert_eq!(fmi2EnterInitializationMode(c), 3);
        assert_eq!(fmi2Reset(c), 0);
        assert_eq!(component_state(c), Some(State::Instantiated));
        // DoStep before initialization
        assert_eq!(fmi2DoStep(c, 0.0, 0.1, 1), 3);
        assert!(last_error(&log).3.contains("fmi2DoStep: illegal call sequence"));
        fmi2FreeInstance(c);
    }
}

#[test]
fn bad_values_are_rejected_with_a_message() {
    let log = Log(Mutex::new(Vec::new()));
    let c = instantiate(&log, &guid());
    unsafe {
        to_step_complete(c);
        let unknown = [999u32];
        let x = [1.0];
        assert_eq!(fmi2SetReal(c, unknown.as_ptr(), 1, x.as_ptr()), 3);
        assert!(last_error(&log).3.contains("unknown value reference 999"));
        let u = [VR_U];
        assert_eq!(fmi2SetReal(c, u.as_ptr(), 1, [f64::NAN].as_ptr()), 3);
        assert!(last_error(&log).3.contains("u = NaN rejected"));
        assert_eq!(fmi2SetReal(c, u.as_ptr(), 1, [f64::INFINITY].as_ptr()), 3);
        // a fixed parameter after initialization
        let tau = [VR_TAU];
        assert_eq!(fmi2SetReal(c, tau.as_ptr(), 1, [1.0].as_ptr()), 3);
        assert!(last_error(&log).3.contains("tau (Parameter, Fixed) cannot be set in state StepComplete"));
        // a tunable one may be set
        let limit = [VR_LIMIT];
        assert_eq!(fmi2SetReal(c, limit.as_ptr(), 1, [5.0].as_ptr()), 0);
        // below min
        fmi2Reset(c);
        assert_eq!(fmi2SetReal(c, tau.as_ptr(), 1, [0.0].as_ptr()), 3);
        assert!(last_error(&log).3.contains("outside [0.000001, inf]"), "{}", last_error(&log).3);
        // wrong type
        assert_eq!(fmi2SetInteger(c, tau.as_ptr(), 1, [1].as_ptr()), 3);
        assert!(last_error(&log).3.contains("is of type Real, not Integer"));
        // NULL arrays: harmless for n = 0, an error otherwise
        assert_eq!(fmi2SetReal(c, std::ptr::null(), 0, std::ptr::null()), 0);
        assert_eq!(fmi2SetReal(c, std::ptr::null(), 1, std::ptr::null()), 3);
        assert!(last_error(&log).3.contains("vr is NULL"));
        // a rejected value does not change the state
        assert_eq!(component_state(c), Some(State::Instantiated));
        fmi2FreeInstance(c);
    }
}

#[test]
fn communication_points_are_checked_with_a_tolerance() {
    let log = Log(Mutex::new(Vec::new()));
    let c = instantiate(&log, &guid());
    unsafe {
        to_step_complete(c);
        let mut t = 0.0;
        for _ in 0..9 {
            assert_eq!(fmi2DoStep(c, t, 0.1, 1), 0);
            t += 0.1; // drifts: 0.8999999999999999 after 9 steps
        }
        assert_ne!(t, 0.9);
        assert_eq!(fmi2DoStep(c, 0.9, 0.05, 1), 0, "exact 0.9 accepted too");
        assert_eq!(fmi2DoStep(c, 0.9, 0.1, 1), 3, "a point that is not the FMU time");
        assert!(last_error(&log).3.contains("currentCommunicationPoint 0.9 is not the FMU's time 0.95"));
        fmi2Reset(c);
        to_step_complete(c);
        assert_eq!(fmi2DoStep(c, 0.0, 0.0, 1), 3);
        assert!(last_error(&log).3.contains("communicationStepSize = 0"));
        assert_eq!(fmi2DoStep(c, 0.0, 11.0, 1), 3);
        assert!(last_error(&log).3.contains("passes the stop time 10"));
        fmi2FreeInstance(c);
    }
}

#[test]
fn internal_steps_do_not_depend_on_the_communication_step() {
    let log = Log(Mutex::new(Vec::new()));
    let run = |h: f64, n: usize| -> f64 {
        let c = instantiate(&log, &guid());
        let u = [VR_U];
        let y = [VR_Y];
        let mut out = [0.0];
        unsafe {
            to_step_complete(c);
            assert_eq!(fmi2SetReal(c, u.as_ptr(), 1, [1.0].as_ptr()), 0);
            for k in 0..n {
                assert_eq!(fmi2DoStep(c, k as f64 * h, h, 1), 0);
            }
            assert_eq!(fmi2GetReal(c, y.as_ptr(), 1, out.as_mut_ptr()), 0);
            fmi2FreeInstance(c);
        }
        out[0]
    };
    let exact = 1.0 - (-1.0f64 / 0.5).exp();
    for (h, n) in [(1.0, 1), (0.1, 10), (0.0123, 81), (INTERNAL_STEP / 3.0, 3)] {
        let t = h * n as f64;
        let expected = 1.0 - (-t / 0.5).exp();
        assert!((run(h, n) - expected).abs() < 1e-12, "h = {h}");
    }
    assert!((run(1.0, 1) - exact).abs() < 1e-12);
}

#[test]
fn discard_answers_the_status_queries() {
    let log = Log(Mutex::new(Vec::new()));
    let c = instantiate(&log, &guid());
    unsafe {
        to_step_complete(c);
        assert_eq!(fmi2SetReal(c, [VR_LIMIT].as_ptr(), 1, [0.5].as_ptr()), 0);
        assert_eq!(fmi2SetReal(c, [VR_U].as_ptr(), 1, [1.0].as_ptr()), 0);
        // y = 1 - exp(-t/0.5) crosses 0.5 at t = 0.5 ln 2 = 0.3466 s, inside the step
        assert_eq!(fmi2DoStep(c, 0.0, 1.0, 1), 2);
        let (status, category, format, text) = last_error(&log);
        assert_eq!((status, category.as_str(), format.as_str()), (2, "logStatusDiscard", "%s"));
        assert!(text.contains("exceeds limit 0.5"), "{text}");
        let mut terminated = 0;
        assert_eq!(fmi2GetBooleanStatus(c, 3, &mut terminated), 0);
        assert_eq!(terminated, 1);
        let mut last = f64::NAN;
        assert_eq!(fmi2GetRealStatus(c, 2, &mut last), 0);
        let crossing = 0.5 * 2f64.ln();
        assert!(last >= crossing && last < crossing + 2.0 * INTERNAL_STEP, "{last}");
        // outputs may still be read, but no further step
        let mut y = [0.0];
        assert_eq!(fmi2GetReal(c, [VR_Y].as_ptr(), 1, y.as_mut_ptr()), 0);
        assert!(y[0] > 0.5);
        assert_eq!(fmi2DoStep(c, last, 0.1, 1), 3);
        fmi2FreeInstance(c);
    }
}

#[test]
fn a_panic_becomes_fatal_and_the_host_survives() {
    let log = Log(Mutex::new(Vec::new()));
    let c = instantiate(&log, &guid());
    unsafe {
        let value = [c"panic".as_ptr()];
        assert_eq!(fmi2SetString(c, [VR_LABEL].as_ptr(), 1, value.as_ptr()), 4);
        let (status, _, format, text) = last_error(&log);
        assert_eq!((status, format.as_str()), (4, "%s"));
        assert!(text.contains("panic"), "{text}");
        assert_eq!(fmi2Reset(c), 4, "fatal ends the instance");
        fmi2FreeInstance(c);
    }
}

#[test]
fn strings_round_trip_and_percent_signs_reach_the_log_verbatim() {
    let log = Log(Mutex::new(Vec::new()));
    let c = instantiate(&log, &guid());
    unsafe {
        let value = [c"100% lag %s %d".as_ptr()];
        assert_eq!(fmi2SetString(c, [VR_LABEL].as_ptr(), 1, value.as_ptr()), 0);
        assert_eq!(fmi2EnterInitializationMode(c), 0);
        let mut out = [std::ptr::null::<c_char>()];
        assert_eq!(fmi2GetString(c, [VR_LABEL].as_ptr(), 1, out.as_mut_ptr()), 0);
        assert_eq!(CStr::from_ptr(out[0]).to_str().unwrap(), "100% lag %s %d");
        // unknown log category
        let cat = [c"logNothing".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(c, 1, 1, cat.as_ptr()), 3);
        assert!(last_error(&log).3.contains("logNothing"));
        let calls = [c"logCalls".as_ptr()];
        assert_eq!(fmi2SetDebugLogging(c, 1, 1, calls.as_ptr()), 0);
        assert_eq!(fmi2ExitInitializationMode(c), 0);
        assert_eq!(last_error(&log).1, "logCalls");
        fmi2FreeInstance(c);
    }
}

#[test]
fn unsupported_functions_return_error_with_a_message() {
    let log = Log(Mutex::new(Vec::new()));
    let c = instantiate(&log, &guid());
    unsafe {
        let mut state: Fmi2FmuState = std::ptr::null_mut();
        assert_eq!(fmi2GetFMUstate(c, &mut state), 3);
        assert!(last_error(&log).3.contains("fmi2GetFMUstate is not supported"));
        assert_eq!(fmi2CancelStep(c), 3);
        assert_eq!(fmi2SetRealInputDerivatives(c, std::ptr::null(), 0, std::ptr::null(), std::ptr::null()), 3);
        assert_eq!(fmi2GetDirectionalDerivative(c, std::ptr::null(), 0, std::ptr::null(), 0, std::ptr::null(), std::ptr::null_mut()), 3);
        assert_eq!(component_state(c), Some(State::Instantiated), "unsupported calls change nothing");
        fmi2FreeInstance(c);
    }
}
