//! Magic Formula: the reference figures of reference/vehicle.md for the default tire, pure-slip
//! limits of the combined formulas, symmetry, friction scaling, signs, closed-form trail.
use tankdyn::vehicle::tire::{CombinedSlipMethod, MagicFormula, SlipInput, TireError, TireForces};

const DEG: f64 = std::f64::consts::PI / 180.0;

fn input(fz: f64, kappa: f64, alpha: f64) -> SlipInput {
    SlipInput { fz, kappa, alpha, gamma: 0.0, mu_road: 1.0 }
}

fn with_method(method: CombinedSlipMethod) -> MagicFormula {
    MagicFormula { combined: method, ..MagicFormula::default_tire() }
}

const METHODS: [CombinedSlipMethod; 2] = [CombinedSlipMethod::WeightingFunctions, CombinedSlipMethod::FrictionEllipse];

/// The default tire with every asymmetric term (shifts, ply-steer/conicity, sign-dependent
/// curvature, residual torque) set to zero.
fn symmetric_tire(method: CombinedSlipMethod) -> MagicFormula {
    let mut t = with_method(method);
    let (l, y, z) = (&mut t.props.longitudinal, &mut t.props.lateral, &mut t.props.aligning);
    l.phx1 = 0.0; l.phx2 = 0.0; l.pvx1 = 0.0; l.pvx2 = 0.0; l.pex4 = 0.0; l.rhx1 = 0.0;
    y.phy1 = 0.0; y.phy2 = 0.0; y.phy3 = 0.0; y.pvy1 = 0.0; y.pvy2 = 0.0; y.pvy3 = 0.0; y.pvy4 = 0.0;
    y.pey3 = 0.0; y.pey4 = 0.0; y.rhy1 = 0.0; y.rhy2 = 0.0;
    z.qhz1 = 0.0; z.qhz2 = 0.0; z.qhz3 = 0.0; z.qhz4 = 0.0; z.qez4 = 0.0; z.qez5 = 0.0;
    z.qdz6 = 0.0; z.qdz7 = 0.0; z.qdz8 = 0.0; z.qdz9 = 0.0;
    t
}

#[test]
fn cornering_stiffness_matches_reference_table() {
    // reference/vehicle.md: about 1330 N/deg at 10 kN, 2530 at 20 kN, 3480 at 29.9 kN, 4190 at 40 kN.
    let tire = MagicFormula::default_tire();
    for (fz, reference) in [(10e3, 1330.0), (20e3, 2530.0), (29.9e3, 3480.0), (40e3, 4190.0)] {
        let ky = tire.cornering_stiffness(fz, 0.0);
        assert!(ky < 0.0, "ISO file: positive slip angle gives negative Fy");
        let per_deg = -ky * DEG;
        assert!((per_deg - reference).abs() / reference < 0.005, "Fz {fz}: {per_deg} N/deg vs {reference}");
        // The slope of the actual pure-slip curve at alpha = 0 (includes the small shift SHy).
        let h = 1e-5;
        let slope = -(tire.fy_pure(fz, h, 0.0, 1.0) - tire.fy_pure(fz, -h, 0.0, 1.0)) / (2.0 * h) * DEG;
        assert!((slope - reference).abs() / reference < 0.02, "Fz {fz}: curve slope {slope} N/deg vs {reference}");
        let mu_y = -tire.lateral_friction(fz, 0.0, 1.0);
        let mu_x = tire.longitudinal_friction(fz, 1.0);
        eprintln!("Fz {fz:8.0} N: Ky {per_deg:7.1} N/deg (curve slope {slope:7.1}), mu_y {mu_y:.4}, mu_x {mu_x:.4}");
    }
}

#[test]
fn peak_friction_matches_reference() {
    let tire = MagicFormula::default_tire();
    // Peak lateral friction mu_y = |Dy|/Fz: 1.17 at 10 kN ... 1.09 at 40 kN, decreasing.
    let mu10 = -tire.lateral_friction(10e3, 0.0, 1.0);
    let mu40 = -tire.lateral_friction(40e3, 0.0, 1.0);
    assert!((mu10 - 1.17).abs() < 0.005, "{mu10}");
    assert!((mu40 - 1.09).abs() < 0.005, "{mu40}");
    let mut last = f64::INFINITY;
    for fz in [10e3, 20e3, 29.9e3, 40e3] {
        let mu = -tire.lateral_friction(fz, 0.0, 1.0);
        assert!(mu < last);
        last = mu;
    }
    // Peak longitudinal friction about 0.84 at the nominal load: brute-force max of |Fx|/Fz.
    let fz = 29912.0;
    let (mut drive, mut brake) = (0.0_f64, 0.0_f64);
    for i in 0..=20000 {
        let kappa = -1.0 + 2.0 * i as f64 / 20000.0;
        let fx = tire.fx_pure(fz, kappa, 1.0) / fz;
        drive = drive.max(fx);
        brake = brake.max(-fx);
    }
    assert!((drive - 0.84).abs() < 0.005 && (brake - 0.84).abs() < 0.005, "drive {drive} brake {brake}");
}

#[test]
fn combined_formulas_reduce_to_pure_slip() {
    for method in METHODS {
        let tire = with_method(method);
        for fz in [5e3, 20e3, 29.912e3, 45e3] {
            for i in -20..=20 {
                let kappa = i as f64 * 0.05;
                let alpha = i as f64 * 0.6 * DEG;
                let f = tire.forces(&input(fz, kappa, 0.0)).unwrap();
                let pure = tire.fx_pure(fz, kappa, 1.0);
                assert!((f.fx - pure).abs() <= 1e-9 * fz, "{method:?} fx {} vs {}", f.fx, pure);
                let g = tire.forces(&input(fz, 0.0, alpha)).unwrap();
                let pure = tire.fy_pure(fz, alpha, 0.0, 1.0);
                assert!((g.fy - pure).abs() <= 1e-9 * fz, "{method:?} fy {} vs {}", g.fy, pure);
            }
        }
    }
}

#[test]
fn combined_slip_reduces_forces() {
    let fz = 29912.0;
    for method in METHODS {
        let tire = with_method(method);
        let f = tire.forces(&input(fz, -0.1, 4.0 * DEG)).unwrap();
        assert!(f.fx.abs() < tire.fx_pure(fz, -0.1, 1.0).abs(), "{method:?}");
    }
    // Locked wheel with the friction-ellipse method: most of the side force is lost.
    let tire = with_method(CombinedSlipMethod::FrictionEllipse);
    let locked = tire.forces(&input(fz, -1.0, 3.0 * DEG)).unwrap();
    let free = tire.fy_pure(fz, 3.0 * DEG, 0.0, 1.0);
    assert!(locked.fy.abs() < 0.25 * free.abs(), "{} vs {}", locked.fy, free);
    // The resultant never exceeds the larger friction peak.
    for i in 0..200 {
        let kappa = -1.0 + i as f64 / 100.0;
        for j in -10..=10 {
            let f = tire.forces(&input(fz, kappa, j as f64 * 2.0 * DEG)).unwrap();
            assert!(f.fx.hypot(f.fy) <= 1.17 * fz);
        }
    }
}

#[test]
fn sign_conventions() {
    let tire = MagicFormula::default_tire();
    let f = tire.forces(&input(29912.0, 0.0, 2.0 * DEG)).unwrap();
    assert!(f.fy < 0.0 && f.mz > 0.0, "{f:?}");
    assert!(tire.forces(&input(29912.0, 0.05, 0.0)).unwrap().fx > 0.0);
    assert!(tire.forces(&input(29912.0, -0.05, 0.0)).unwrap().fx < 0.0);
}

#[test]
fn symmetry_and_antisymmetry() {
    for method in METHODS {
        let tire = symmetric_tire(method);
        for fz in [10e3, 30e3] {
            for i in 0..15 {
                let alpha = i as f64 * 0.8 * DEG;
                for kappa in [-0.8, -0.2, -0.03, 0.0, 0.04, 0.3] {
                    let p = tire.forces(&input(fz, kappa, alpha)).unwrap();
                    let m = tire.forces(&input(fz, kappa, -alpha)).unwrap();
                    assert!((p.fy + m.fy).abs() < 1e-9 * fz, "{method:?} Fy odd in alpha");
                    assert!((p.mz + m.mz).abs() < 1e-9 * fz, "{method:?} Mz odd in alpha: {} {}", p.mz, m.mz);
                    assert!((p.fx - m.fx).abs() < 1e-9 * fz, "{method:?} Fx even in alpha");
                    let n = tire.forces(&input(fz, -kappa, alpha)).unwrap();
                    assert!((p.fx + n.fx).abs() < 1e-9 * fz, "{method:?} Fx odd in kappa");
                    assert!((p.fy - n.fy).abs() < 1e-9 * fz, "{method:?} Fy even in kappa");
                }
            }
        }
    }
    // The real file: Fx is even in alpha (no RHX1 shift), for both methods.
    for method in METHODS {
        let tire = with_method(method);
        let p = tire.forces(&input(25e3, -0.1, 3.0 * DEG)).unwrap();
        let m = tire.forces(&input(25e3, -0.1, -3.0 * DEG)).unwrap();
        assert!((p.fx - m.fx).abs() < 1e-9 * 25e3);
    }
}

#[test]
fn pneumatic_trail_closed_form() {
    // Symmetric tire, alpha -> 0, kappa = 0: Mz/(-Fy) -> Dt = QDZ1 R0 at Fz = Fz0 (eq. 4.E42).
    let tire = symmetric_tire(CombinedSlipMethod::WeightingFunctions);
    let f = tire.forces(&input(29912.0, 0.0, 1e-5)).unwrap();
    let trail = -f.mz / f.fy;
    let expected = 8.0379e-2 * 0.499;
    assert!((trail - expected).abs() < 1e-6, "{trail} vs {expected}");
    // At a load other than nominal: Dt = (QDZ1 + QDZ2 dfz) R0 Fz/Fz0 * ... per unit Fz -> trail.
    let fz = 15e3;
    let dfz = (fz - 29912.0) / 29912.0;
    let f = tire.forces(&input(fz, 0.0, 1e-5)).unwrap();
    let expected = fz * (8.0379e-2 - 2.9310e-2 * dfz) * 0.499 / 29912.0;
    assert!((-f.mz / f.fy - expected).abs() < 1e-6);
}

#[test]
fn road_friction_scaling() {
    let tire = MagicFormula::default_tire();
    let fz = 29912.0;
    for mu in [0.2, 0.5, 0.8] {
        assert!((tire.longitudinal_friction(fz, mu) - mu * tire.longitudinal_friction(fz, 1.0)).abs() < 1e-12);
        assert!((tire.lateral_friction(fz, 0.0, mu) - mu * tire.lateral_friction(fz, 0.0, 1.0)).abs() < 1e-12);
        // Brute-force peak of Fx scales with mu.
        let peak = |m: f64| (0..=4000).map(|i| tire.fx_pure(fz, -1.0 * i as f64 / 4000.0, m).abs()).fold(0.0, f64::max);
        assert!((peak(mu) / peak(1.0) - mu).abs() < 1e-3, "{mu}");
        // The slip stiffnesses (slopes at zero slip, shift-free tire: exactly B C D = K) are
        // unchanged by the road friction.
        let sym = symmetric_tire(CombinedSlipMethod::WeightingFunctions);
        let h = 1e-6;
        let slope_x = |m: f64| (sym.fx_pure(fz, h, m) - sym.fx_pure(fz, -h, m)) / (2.0 * h);
        let slope_y = |m: f64| (sym.fy_pure(fz, h, 0.0, m) - sym.fy_pure(fz, -h, 0.0, m)) / (2.0 * h);
        assert!((slope_x(mu) / sym.longitudinal_stiffness(fz) - 1.0).abs() < 1e-6);
        assert!((slope_y(mu) / sym.cornering_stiffness(fz, 0.0) - 1.0).abs() < 1e-6, "{} {}", slope_y(mu), slope_y(1.0));
    }
    let zero = tire.forces(&SlipInput { mu_road: 0.0, ..input(fz, -0.2, 0.1) }).unwrap();
    assert!(zero.fx.abs() < 1e-6 && zero.fy.abs() < 1e-6 && zero.mz.is_finite(), "{zero:?}");
}

#[test]
fn camber_changes_lateral_force() {
    let tire = MagicFormula::default_tire();
    let a = tire.forces(&SlipInput { gamma: 0.05, ..input(29912.0, 0.0, 0.0) }).unwrap();
    let b = tire.forces(&input(29912.0, 0.0, 0.0)).unwrap();
    assert!((a.fy - b.fy).abs() > 50.0 && a.mz.is_finite());
    // mu_y(gamma) = mu_y(0) (1 - PDY3 gamma^2) (eq. 4.E23); PDY3 = -1.7244 in this file.
    let ratio = tire.lateral_friction(29912.0, 0.1, 1.0) / tire.lateral_friction(29912.0, 0.0, 1.0);
    assert!((ratio - (1.0 + 1.7244 * 0.01)).abs() < 1e-12, "{ratio}");
}

#[test]
fn unloaded_and_bad_inputs() {
    let tire = MagicFormula::default_tire();
    assert_eq!(tire.forces(&input(0.0, -0.3, 0.1)).unwrap(), TireForces::default());
    assert_eq!(tire.forces(&input(-100.0, -0.3, 0.1)).unwrap(), TireForces::default());
    let tiny = tire.forces(&input(1e-9, -0.3, 0.1)).unwrap();
    assert!(tiny.fx.is_finite() && tiny.fy.is_finite() && tiny.mz.is_finite());
    match tire.forces(&input(10e3, 0.0, f64::NAN)) {
        Err(TireError::InvalidInput { name: "alpha", value, .. }) => assert!(value.is_nan()),
        other => panic!("{other:?}"),
    }
    assert!(matches!(tire.forces(&SlipInput { mu_road: -1.0, ..input(1e4, 0.0, 0.0) }), Err(TireError::InvalidInput { name: "mu_road", .. })));
    // Extreme but finite slips stay finite.
    for (k, a) in [(-1.0, 1.5), (50.0, -1.5), (-1e6, 1e3)] {
        let f = tire.forces(&input(60e3, k, a)).unwrap();
        assert!(f.fx.is_finite() && f.fy.is_finite() && f.mz.is_finite(), "{k} {a} {f:?}");
    }
}
