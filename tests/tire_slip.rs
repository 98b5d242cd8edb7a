//! Transient slip: finite at and near standstill, steady state = ISO slips, first-order
//! relaxation against its closed form, low-speed damping, a damped standstill wheel.
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use tankdyn::vehicle::tire::{ContactVelocity, MagicFormula, TireError, TransientSlip, TransientSlipState};

#[test]
fn no_nan_at_or_near_standstill() {
    let tire = MagicFormula::default_tire();
    let model = TransientSlip::default();
    let mut rng = ChaCha8Rng::seed_from_u64(5);
    for speed in [0.0, 1e-6, 0.01, 0.1] {
        for sign in [1.0, -1.0] {
            for _ in 0..2000 {
                let state = TransientSlipState { kappa: rng.gen_range(-2.0..2.0), lateral: rng.gen_range(-2.0..2.0) };
                let v = ContactVelocity { vx: sign * speed, vy: rng.gen_range(-0.5..0.5) * rng.gen::<f64>().powi(6), omega: rng.gen_range(-2.0..2.0) * rng.gen::<f64>().powi(6) };
                let fz = if rng.gen_bool(0.1) { 0.0 } else { rng.gen_range(0.0..60e3) };
                let out = model.evaluate(&tire, &state, &v, fz, rng.gen_range(-0.1..0.1), rng.gen_range(0.0..1.2)).unwrap();
                for x in [out.derivative.kappa, out.derivative.lateral, out.kappa, out.alpha, out.forces.fx, out.forces.fy, out.forces.mz] {
                    assert!(x.is_finite(), "V {speed}: {out:?}");
                }
            }
        }
    }
}

#[test]
fn steady_state_is_the_iso_slip() {
    let tire = MagicFormula::default_tire();
    let model = TransientSlip::default();
    let fz = 25e3;
    let re = tire.props.effective_rolling_radius(fz);
    let v = ContactVelocity { vx: 20.0, vy: 0.7, omega: 20.0 * 0.9 / re };
    let s = model.steady_state(&tire, &v, fz);
    assert!((s.kappa - (-0.1)).abs() < 1e-12 && (s.lateral - 0.035).abs() < 1e-12);
    let out = model.evaluate(&tire, &s, &v, fz, 0.0, 1.0).unwrap();
    assert!(out.derivative.kappa.abs() < 1e-9 && out.derivative.lateral.abs() < 1e-9);
    // Above VXLOW there is no low-speed damping: the MF sees exactly the ISO slips.
    assert!((out.kappa + 0.1).abs() < 1e-12 && (out.alpha - 0.035_f64.atan()).abs() < 1e-12);
    let direct = tire.forces(&tankdyn::vehicle::tire::SlipInput { fz, kappa: -0.1, alpha: 0.035_f64.atan(), gamma: 0.0, mu_road: 1.0 }).unwrap();
    for (a, b) in [(out.forces.fx, direct.fx), (out.forces.fy, direct.fy), (out.forces.mz, direct.mz)] {
        assert!((a - b).abs() <= 1e-9 * b.abs().max(1.0), "{a} vs {b}");
    }
}

#[test]
fn relaxation_follows_first_order_closed_form() {
    let tire = MagicFormula::default_tire();
    let model = TransientSlip::default();
    let fz = 29912.0;
    let (_, sigma) = model.relaxation_lengths(&tire, fz, 0.0);
    // sigma_alpha = |Ky| / 876 kN/m at the nominal load.
    assert!((sigma - tire.cornering_stiffness(fz, 0.0).abs() / 876e3).abs() < 1e-12);
    assert!((sigma - 0.2272).abs() < 1e-3, "{sigma}");
    let speed = 20.0;
    let re = tire.props.effective_rolling_radius(fz);
    let v = ContactVelocity { vx: speed, vy: 0.5, omega: speed / re };
    let mut state = TransientSlipState::default();
    let dt = 1e-4;
    let rhs = |s: &TransientSlipState| model.evaluate(&tire, s, &v, fz, 0.0, 1.0).unwrap().derivative;
    let steps = 500;
    for _ in 0..steps {
        // RK4
        let k1 = rhs(&state);
        let s2 = TransientSlipState { kappa: state.kappa + 0.5 * dt * k1.kappa, lateral: state.lateral + 0.5 * dt * k1.lateral };
        let k2 = rhs(&s2);
        let s3 = TransientSlipState { kappa: state.kappa + 0.5 * dt * k2.kappa, lateral: state.lateral + 0.5 * dt * k2.lateral };
        let k3 = rhs(&s3);
        let s4 = TransientSlipState { kappa: state.kappa + dt * k3.kappa, lateral: state.lateral + dt * k3.lateral };
        let k4 = rhs(&s4);
        state.kappa += dt / 6.0 * (k1.kappa + 2.0 * k2.kappa + 2.0 * k3.kappa + k4.kappa);
        state.lateral += dt / 6.0 * (k1.lateral + 2.0 * k2.lateral + 2.0 * k3.lateral + k4.lateral);
    }
    let t = steps as f64 * dt;
    let expected = 0.5 / speed * (1.0 - (-speed * t / sigma).exp());
    assert!((state.lateral - expected).abs() < 1e-9, "{} vs {expected}", state.lateral);
    assert!(state.kappa.abs() < 1e-12);
}

#[test]
fn standstill_damping_force_opposes_sliding() {
    let tire = MagicFormula::default_tire();
    let model = TransientSlip::default();
    let fz = 29912.0;
    let re = tire.props.effective_rolling_radius(fz);
    // Vehicle at rest, wheel turning forward slowly: v_sx = omega r_e = 1 mm/s.
    let v = ContactVelocity { vx: 0.0, vy: -1e-3, omega: 1e-3 / re };
    let out = model.evaluate(&tire, &TransientSlipState::default(), &v, fz, 0.0, 1.0).unwrap();
    let at_rest = model.evaluate(&tire, &TransientSlipState::default(), &ContactVelocity::default(), fz, 0.0, 1.0).unwrap();
    // Linear range: the damping force is c v_s with c = C_F t_damp = 876e3 * 0.02 N s/m, against
    // the sliding: Fx forward for a tread sliding backwards (v_sx > 0), Fy to the left (+) for
    // a contact point sliding to the right (v_sy < 0). (Fy at rest is the file's offset SVy.)
    let c = 876e3 * 0.02;
    let dfx = out.forces.fx - at_rest.forces.fx;
    let dfy = out.forces.fy - at_rest.forces.fy;
    assert!((dfx / (c * 1e-3) - 1.0).abs() < 0.01, "{dfx}");
    assert!((dfy / (c * 1e-3) - 1.0).abs() < 0.02, "{dfy}");
    // Deflection builds at standstill: d(kappa')/dt = v_sx / sigma_kappa.
    assert!((out.derivative.kappa - 1e-3 / out.sigma_kappa).abs() < 1e-12);
    // No damping at and above VXLOW = 1 m/s.
    let w = model.evaluate(&tire, &TransientSlipState::default(), &ContactVelocity { vx: 1.0, vy: 0.0, omega: 1.0 / re + 0.01 }, fz, 0.0, 1.0).unwrap();
    assert_eq!(w.kappa, 0.0);
}

#[test]
fn standstill_wheel_spin_mode_is_damped() {
    // A wheel end (J = 40 kg m^2) on a vehicle at rest, released with omega = 1 rad/s:
    // J d(omega)/dt = -Fx r_e. Without damping the carcass spring would make it ring forever.
    let tire = MagicFormula::default_tire();
    let model = TransientSlip::default();
    let fz = 29912.0;
    let j = 40.0;
    let f = |s: &[f64; 3]| {
        let state = TransientSlipState { kappa: s[0], lateral: s[1] };
        let out = model.evaluate(&tire, &state, &ContactVelocity { vx: 0.0, vy: 0.0, omega: s[2] }, fz, 0.0, 1.0).unwrap();
        [out.derivative.kappa, out.derivative.lateral, -out.forces.fx * out.rolling_radius / j]
    };
    let mut s = [0.0, 0.0, 1.0];
    let dt = 2e-5;
    let mut peak_late = 0.0_f64;
    for step in 0..25_000 {
        let k1 = f(&s);
        let a = |k: &[f64; 3], h: f64| [s[0] + h * k[0], s[1] + h * k[1], s[2] + h * k[2]];
        let k2 = f(&a(&k1, 0.5 * dt));
        let k3 = f(&a(&k2, 0.5 * dt));
        let k4 = f(&a(&k3, dt));
        for i in 0..3 {
            s[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        if step > 15_000 {
            peak_late = peak_late.max(s[2].abs());
        }
    }
    assert!(s.iter().all(|x| x.is_finite()));
    assert!(peak_late < 1e-3, "omega still {peak_late} rad/s after 0.3 s");
}

#[test]
fn bad_inputs_are_typed_errors() {
    let tire = MagicFormula::default_tire();
    let model = TransientSlip::default();
    let e = model.evaluate(&tire, &TransientSlipState::default(), &ContactVelocity { vx: f64::NAN, vy: 0.0, omega: 0.0 }, 1e4, 0.0, 1.0);
    assert!(matches!(e, Err(TireError::InvalidInput { name: "vx", .. })));
    let e = model.evaluate(&tire, &TransientSlipState { kappa: f64::INFINITY, lateral: 0.0 }, &ContactVelocity::default(), 1e4, 0.0, 1.0);
    assert!(matches!(e, Err(TireError::InvalidInput { name: "kappa state", .. })));
}
