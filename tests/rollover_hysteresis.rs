//! Tabular springs with lash and the hysteresis law (thesis 3.2, Fig. 3.3-3.4).
use tankdyn::rollover::hysteresis::{Hysteretic, Table};

#[test]
fn table_interpolates_and_inverts() {
    let t = Table::new(&[[0.0, 0.0], [0.019, 0.0], [0.13, 65732.0], [0.23, 657908.0]], "t").unwrap();
    assert_eq!(t.eval(0.01), (0.0, 0.0));
    let (f, k) = t.eval(0.019 + 0.05);
    assert!((k - 65732.0 / 0.111).abs() < 1e-6 && (f - 0.05 * k).abs() < 1e-6);
    let x = t.inverse(30000.0).unwrap();
    assert!((t.eval(x).0 - 30000.0).abs() < 1e-6);
    assert!(t.eval(0.3).0 > 657908.0); // linear extrapolation
    assert!(Table::new(&[[0.0, 0.0], [0.0, 1.0]], "dup").is_err());
    assert!(Table::new(&[[0.0, 0.0], [f64::NAN, 1.0]], "nan").is_err());
}

#[test]
fn friction_band_is_path_independent_when_monotone_and_hysteretic_on_reversal() {
    let h = Hysteretic::spring(&[[0.0, 0.0], [0.02, 0.0], [0.2, 180000.0]], 5000.0, 0.006).unwrap();
    let s0 = h.settled(0.08);
    // one step vs many small steps to the same deflection
    let one = h.force(&s0, 0.11);
    let mut s = s0;
    for k in 1..=30 {
        s = h.advance(&s, 0.08 + 0.001 * k as f64);
    }
    assert!((one - s.force).abs() < 1e-6, "{one} {}", s.force);
    // far along the loading path the force reaches the upper envelope (backbone + friction)
    let far = h.force(&s0, 0.18);
    assert!((far - (h.backbone.eval(0.18).0 + 5000.0)).abs() < 1.0);
    // unloading back to the start gives less force than loading did: a hysteresis loop
    let up = h.advance(&s0, 0.14);
    let back = h.force(&up, 0.08);
    assert!(back < s0.force - 4000.0, "{back} {}", s0.force);
    // lash: no force change across the zero-force stretch, then tension at the same rate
    let free = Hysteretic::spring(&[[-0.1, -90000.0], [0.0, 0.0], [0.02, 0.0], [0.2, 180000.0]], 0.0, 0.006).unwrap();
    let st = free.settled(0.05);
    assert_eq!(free.force(&st, 0.01), 0.0);
    assert!((free.force(&st, -0.05) + 45000.0).abs() < 1e-9);
}

#[test]
fn torsion_lash_is_free_play() {
    let h = Hysteretic::torsion(3.5e6, 0.0175, 0.0, 0.005);
    let s0 = h.settled(0.0);
    assert_eq!(h.force(&s0, 0.01), 0.0);
    assert!((h.force(&s0, 0.0275) - 3.5e6 * 0.01).abs() < 1e-6);
    assert!((h.force(&s0, -0.0275) + 3.5e6 * 0.01).abs() < 1e-6);
}
