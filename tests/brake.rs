//! Air brakes: step response against the closed form (delay + first-order lag), push-out
//! threshold, per-wheel-end overrides, the delay line's pruning, errors, serde.
use tankdyn::vehicle::brake::{BrakeError, BrakeParams, BrakeState, BrakeSystem};

/// RK4 from `t0` to `t1`, stopping at every delayed command change.
fn integrate(sys: &BrakeSystem, state: &mut BrakeState, t0: f64, t1: f64, dt: f64, overrides: &[Option<f64>]) {
    let n = sys.wheel_ends();
    let mut t = t0;
    let rate = |s: &BrakeState, t: f64| {
        let mut r = vec![0.0; n];
        sys.pressure_rates(s, t, overrides, &mut r).unwrap();
        r
    };
    while t < t1 - 1e-12 {
        let mut h = dt.min(t1 - t);
        if let Some(event) = sys.next_command_change(&state.history, t) {
            if event < t + h {
                h = event - t;
            }
        }
        // Evaluate the stage rates just inside the step (the command is constant there).
        let tm = t + 1e-12;
        let k1 = rate(state, tm);
        let mut s = state.clone();
        let stage = |s: &mut BrakeState, base: &BrakeState, k: &[f64], c: f64| {
            for i in 0..n {
                s.chamber_pressure[i] = base.chamber_pressure[i] + c * k[i];
            }
        };
        stage(&mut s, state, &k1, 0.5 * h);
        let k2 = rate(&s, tm);
        stage(&mut s, state, &k2, 0.5 * h);
        let k3 = rate(&s, tm);
        stage(&mut s, state, &k3, h);
        let k4 = rate(&s, tm);
        for i in 0..n {
            state.chamber_pressure[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        t += h;
    }
}

const P_TREADLE: f64 = 68.95e3; // 10 psi, the thesis' braking-in-a-turn treadle pressure

#[test]
fn step_response_matches_delay_plus_lag_closed_form() {
    let sys = BrakeSystem::new(BrakeParams::default()).unwrap();
    let mut state = sys.steady_state(0.0).unwrap();
    let t_step = 0.1;
    sys.record_treadle(&mut state.history, 0.0, 0.0).unwrap();
    sys.record_treadle(&mut state.history, t_step, P_TREADLE).unwrap();
    let none = vec![None; sys.wheel_ends()];
    let mut t = 0.0;
    for t_next in [0.05, 0.17, 0.2, 0.3, 0.349, 0.36, 0.5, 0.8, 1.5] {
        integrate(&sys, &mut state, t, t_next, 1e-3, &none);
        t = t_next;
        for k in 0..sys.wheel_ends() {
            let a = &sys.params().axles[sys.axle_of(k).unwrap()];
            let elapsed = t - t_step - a.transport_delay;
            let expected = if elapsed <= 0.0 { 0.0 } else { P_TREADLE * (1.0 - (-elapsed / a.time_constant).exp()) };
            assert!((state.chamber_pressure[k] - expected).abs() < 1e-6 * P_TREADLE, "t {t} wheel end {k}: {} vs {expected}", state.chamber_pressure[k]);
        }
    }
}

#[test]
fn pushout_threshold() {
    let sys = BrakeSystem::new(BrakeParams::default()).unwrap();
    let a = &sys.params().axles[0];
    assert_eq!(sys.torque(0, 0.0), 0.0);
    assert_eq!(sys.torque(0, a.pushout_pressure), 0.0);
    assert_eq!(sys.torque(0, 0.9 * a.pushout_pressure), 0.0);
    let p = 100e3;
    assert!((sys.torque(0, p) - a.torque_gain * (p - a.pushout_pressure)).abs() < 1e-9);
    // Steer axle: 10 N m/kPa x (68.95 - 35) kPa = 339.5 N m per wheel end at the thesis' 10 psi.
    assert!((sys.torque(0, P_TREADLE) - 339.5).abs() < 1e-9);
    // A treadle below push-out never brakes.
    let steady = sys.steady_state(30e3).unwrap();
    assert!(sys.torques(&steady).iter().all(|&t| t == 0.0));
    // The torque starts when p reaches push-out: t_s + T_d + tau ln(P / (P - p_po)).
    let mut state = sys.steady_state(0.0).unwrap();
    sys.record_treadle(&mut state.history, 0.0, P_TREADLE).unwrap();
    let none = vec![None; sys.wheel_ends()];
    let onset = a.transport_delay + a.time_constant * (P_TREADLE / (P_TREADLE - a.pushout_pressure)).ln();
    integrate(&sys, &mut state, 0.0, onset - 1e-3, 1e-4, &none);
    assert_eq!(sys.torque(0, state.chamber_pressure[0]), 0.0);
    integrate(&sys, &mut state, onset - 1e-3, onset + 1e-3, 1e-4, &none);
    assert!(sys.torque(0, state.chamber_pressure[0]) > 0.0);
}

#[test]
fn overrides_replace_the_treadle_per_wheel_end() {
    let sys = BrakeSystem::new(BrakeParams::default()).unwrap();
    let mut state = sys.steady_state(400e3).unwrap();
    let mut overrides = vec![None; sys.wheel_ends()];
    overrides[3] = Some(0.0); // ABS dumps drive-1 right
    overrides[4] = Some(5e6); // above supply -> limited to supply
    integrate(&sys, &mut state, 0.0, 3.0, 1e-3, &overrides);
    assert!(state.chamber_pressure[3].abs() < 1e-3 * 400e3);
    assert!((state.chamber_pressure[4] - sys.params().supply_pressure).abs() < 1e-3 * 400e3);
    assert!((state.chamber_pressure[2] - 400e3).abs() < 1e-6);
    let mut r = vec![0.0; sys.wheel_ends()];
    overrides[0] = Some(f64::NAN);
    assert!(matches!(sys.pressure_rates(&state, 0.0, &overrides, &mut r), Err(BrakeError::InvalidInput { name: "pressure override", .. })));
    assert!(matches!(sys.pressure_rates(&state, 0.0, &overrides[..3], &mut r), Err(BrakeError::WheelEndCount { .. })));
}

#[test]
fn delay_line_is_exact_and_bounded() {
    let sys = BrakeSystem::new(BrakeParams::default()).unwrap();
    let mut state = sys.steady_state(0.0).unwrap();
    let mut full: Vec<(f64, f64)> = vec![(f64::NEG_INFINITY, 0.0)];
    let dt = 1e-3;
    let mut longest = 0;
    for i in 0..5000 {
        let t = i as f64 * dt;
        let p = 300e3 * (0.5 + 0.5 * (7.0 * t).sin()).max(0.0);
        sys.record_treadle(&mut state.history, t, p).unwrap();
        full.push((t, p));
        longest = longest.max(state.history.records.len());
        // Every axle's delayed command equals the brute-force lookup in the full history.
        for axle in 0..sys.params().axles.len() {
            let td = sys.params().axles[axle].transport_delay;
            for probe in [t - td, t - td + 0.3 * dt] {
                let brute = full.iter().rev().find(|r| r.0 <= probe).unwrap().1;
                assert_eq!(sys.axle_command(&state.history, axle, probe + td), brute.min(sys.params().supply_pressure));
            }
        }
    }
    // Bounded by the number of changes within the longest delay (0.25 s at 1 ms) + 1.
    assert!(longest <= 252, "{longest}");
    // Times must not decrease; inputs must be finite and >= 0.
    assert!(matches!(sys.record_treadle(&mut state.history, 1.0, 0.0), Err(BrakeError::TimeNotMonotonic { .. })));
    assert!(matches!(sys.record_treadle(&mut state.history, 10.0, -1.0), Err(BrakeError::InvalidInput { name: "treadle_pressure", .. })));
    assert!(matches!(sys.record_treadle(&mut state.history, 10.0, f64::NAN), Err(BrakeError::InvalidInput { .. })));
    // Re-recording at the same time replaces the value.
    sys.record_treadle(&mut state.history, 10.0, 1e3).unwrap();
    sys.record_treadle(&mut state.history, 10.0, 2e3).unwrap();
    assert_eq!(sys.treadle_at(&state.history, 10.0), 2e3);
}

#[test]
fn parameter_errors_and_serde() {
    let mut p = BrakeParams::default();
    p.axles[3].time_constant = 0.0;
    match BrakeSystem::new(p) {
        Err(BrakeError::InvalidParameter { name, value, .. }) => {
            assert!(name.contains("time_constant") && name.contains("trailer 1"), "{name}");
            assert_eq!(value, 0.0);
        }
        other => panic!("{other:?}"),
    }
    let p = BrakeParams::default();
    let text = toml::to_string(&p).unwrap();
    assert_eq!(toml::from_str::<BrakeParams>(&text).unwrap(), p);
    let sys = BrakeSystem::new(p).unwrap();
    let mut s = sys.steady_state(0.0).unwrap();
    sys.record_treadle(&mut s.history, 0.5, 7e4).unwrap();
    let json = serde_json::to_string(&s).unwrap();
    assert_eq!(serde_json::from_str::<BrakeState>(&json).unwrap(), s);
}
