//! The generic 8-arc section (eqs 2.4-2.13) and its construction.
use std::f64::consts::PI;
use tankdyn::geometry::eight_arc::{EightArcParams, MC306_AREA};
use tankdyn::geometry::reconstruct::{reconstruct, PrintedDimensions};
use tankdyn::geometry::GeometryError;

#[test]
fn equal_radii_give_a_circle() {
    let r = 1.1;
    let p = EightArcParams::new([r; 5], [0.5, 0.7, 0.4, 0.9, PI - 2.5]);
    let s = p.section().unwrap();
    assert_eq!(s.segments().len(), 8);
    assert!((s.area() - PI * r * r).abs() < 1e-12);
    assert!((s.centroid().z - r).abs() < 1e-12);
    assert!((s.perimeter() - 2.0 * PI * r).abs() < 1e-12);
    assert!((s.width() - 2.0 * r).abs() < 1e-12 && (s.height() - 2.0 * r).abs() < 1e-12);
    let c = p.characteristics();
    assert!((c.area - s.area()).abs() < 1e-12 && (c.cg_height - r).abs() < 1e-12);
}

#[test]
fn closed_form_characteristics_agree_with_section() {
    let p = tankdyn::geometry::catalog::entry("OPT2").unwrap().params.unwrap();
    let s = p.section().unwrap();
    let c = p.characteristics();
    assert!((c.width - s.width()).abs() < 1e-12, "{} {}", c.width, s.width());
    assert!((c.height - s.height()).abs() < 1e-12);
    assert!((c.perimeter - s.perimeter()).abs() < 1e-12);
    assert!((c.area - s.area()).abs() < 1e-9);
    assert!((c.cg_height - s.centroid().z).abs() < 1e-9);
    // Joints (eq. 2.5): P1 = (R1 sin a1, R1 (1 - cos a1)); P5 = (0, H2).
    let cp = p.characteristic_points();
    let (r1, a1) = (p.radii[0], p.angles[0]);
    assert!((cp.joints[1].y - r1 * a1.sin()).abs() < 1e-12 && (cp.joints[1].z - r1 * (1.0 - a1.cos())).abs() < 1e-12);
    assert!(cp.joints[5].y.abs() < 1e-9 && (cp.joints[5].z - s.height()).abs() < 1e-12);
    // Eq. 2.8: R3 = (Z3 - Z2) / (cos(a1 + a2) + cos(a4 + a5)).
    let a = p.angles;
    let r3 = (cp.joints[3].z - cp.joints[2].z) / ((a[0] + a[1]).cos() + (a[3] + a[4]).cos());
    assert!((r3 - p.radii[2]).abs() < 1e-9 * p.radii[2], "{r3} vs {}", p.radii[2]);
}

#[test]
fn refuses_non_closing_input() {
    // Angles not summing to pi.
    let p = EightArcParams::new([1.0; 5], [0.5, 0.5, 0.5, 0.5, 0.5]);
    match p.section() {
        Err(GeometryError::ArcAnglesDoNotSumToPi { sum, .. }) => assert!((sum - 2.5).abs() < 1e-12),
        other => panic!("{other:?}"),
    }
    // Sum pi but arc 5 does not end on the centre line.
    let p = EightArcParams::new([2.0, 0.4, 1.5, 0.4, 1.0], [0.6, 0.6, 0.6, 0.6, PI - 2.4]);
    match p.section() {
        Err(GeometryError::NotClosed { end_y, gap, .. }) => assert!(gap > 1e-3 && end_y.abs() == gap),
        other => panic!("{other:?}"),
    }
    let msg = p.section().unwrap_err().to_string();
    assert!(msg.contains("does not close"), "{msg}");
    // Non-finite and non-positive values are named.
    let p = EightArcParams::new([1.0, f64::NAN, 1.0, 1.0, 1.0], [0.6; 5]);
    assert!(matches!(p.section(), Err(GeometryError::NonFinite { what: "R2", .. })));
    let p = EightArcParams::new([1.0, -1.0, 1.0, 1.0, 1.0], [0.6; 5]);
    assert!(matches!(p.section(), Err(GeometryError::InvalidParameter { what: "R2", value, .. }) if value == -1.0));
}

#[test]
fn design_vector_keeps_the_mc306_area_and_closes() {
    let e = tankdyn::geometry::catalog::entry("OPT1").unwrap().params.unwrap();
    let (r, a) = (e.radii, e.angles);
    let p = EightArcParams::from_design_vector(r[0], a[0], r[1], r[2], r[3], r[4], a[4]).unwrap();
    let s = p.section().unwrap();
    assert!((s.area() - MC306_AREA).abs() < 1e-10, "{}", s.area());
    assert!((p.angles.iter().sum::<f64>() - PI).abs() < 1e-12);
    assert!(p.characteristics().closure_gap.abs() < 1e-12);
    // Impossible design: radii far too small for the area.
    assert!(matches!(
        EightArcParams::from_design_vector(0.2, 0.3, 0.1, 0.2, 0.1, 0.2, 0.3),
        Err(GeometryError::Reconstruction { .. })
    ));
}

#[test]
fn reconstruction_recovers_known_angles() {
    // Forward-build a closing section, print its dimensions, reconstruct the angles.
    let truth = EightArcParams::new([1.78, 0.39, 1.78, 0.39, 1.78], [0.63, 0.82, PI - 2.9, 0.82, 0.63]);
    let c = truth.characteristics();
    let rec = reconstruct(&PrintedDimensions::symmetric(c.width, c.height, truth.radii)).unwrap();
    for i in 0..5 {
        assert!((rec.params.angles[i] - truth.angles[i]).abs() < 1e-8, "{:?}", rec.params.angles);
    }
    assert!(rec.max_abs_residual < 1e-10);
    // Bad printed input is named.
    assert!(matches!(
        reconstruct(&PrintedDimensions::general(f64::NAN, 2.0, [1.0; 5], None)),
        Err(GeometryError::NonFinite { what: "width H1", .. })
    ));
}

#[test]
fn conventional_shapes_refuse_bad_dimensions() {
    use tankdyn::geometry::shapes;
    assert!(matches!(shapes::circle(f64::NAN), Err(GeometryError::NonFinite { value, .. }) if value.is_nan()));
    assert!(matches!(shapes::circle(-1.0), Err(GeometryError::InvalidParameter { value, .. }) if value == -1.0));
    assert!(matches!(shapes::ellipse(2.0, 0.0), Err(GeometryError::InvalidParameter { what: "ellipse height", .. })));
    assert!(matches!(shapes::rounded_rectangle(2.0, 1.0, 0.6), Err(GeometryError::InvalidParameter { what: "blend radius", value, .. }) if value == 0.6));
    // A rounded rectangle with the largest blend on its short side is a stadium.
    let s = shapes::rounded_rectangle(3.0, 1.0, 0.5).unwrap();
    assert!((s.area() - (2.0 * 1.0 + PI * 0.25)).abs() < 1e-12);
    // Rounded rectangle area and perimeter in closed form.
    let (w, h, r) = (2.26, 1.5, 0.39);
    let s = shapes::rounded_rectangle(w, h, r).unwrap();
    assert!((s.area() - (w * h - (4.0 - PI) * r * r)).abs() < 1e-12);
    assert!((s.perimeter() - (2.0 * (w + h) - 8.0 * r + 2.0 * PI * r)).abs() < 1e-12);
}

/// An arc angle on its bound 0 up to rounding (COBYLA returned a3 = 3.6e-27 rad) still gives
/// a section, the same as with the arc left out: its end - start rounds to a zero sweep,
/// which a Section refuses as a degenerate arc.
#[test]
fn a_vanishing_arc_angle_still_builds_the_section() {
    use tankdyn::optimize::solver::Family;
    let x = [1.0, 0.05496765878805965, 0.34160530275429357, 0.20852933290490017, 0.09316878204094121, 1.6139763942867322, 3.6350710512584224e-27, 0.7590234769478181];
    let p = Family::General.params(&x, 3.2586).unwrap();
    let s = p.section().unwrap();
    let mut x0 = x;
    x0[6] = 0.0;
    let s0 = Family::General.params(&x0, 3.2586).unwrap().section().unwrap();
    assert!((s.area() - s0.area()).abs() < 1e-12 && (s.centroid() - s0.centroid()).norm() < 1e-12);
    assert!((s.area() - 3.2586).abs() < 1e-9, "area {}", s.area());
}
