//! Roll-plane quasi-static load shift (thesis 2.4): closed forms, conservation, symmetry,
//! an independent brute force, and bad input.
mod common;

use common::{brute_force_cg, dense_polygon, random_section};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::f64::consts::PI;
use tankdyn::geometry::{catalog, shapes, Section, Vec2};
use tankdyn::slosh::roll_plane::roll_plane_shift;
use tankdyn::slosh::SloshError;
use tankdyn::STANDARD_GRAVITY;

/// Circular segment (reference/vehicle.md): central angle a with a - sin a = 2πf, centroid at
/// distance 4R sin³(a/2) / (3(a - sin a)) from the centre.
fn segment_centroid_distance(radius: f64, fill: f64) -> f64 {
    let (mut lo, mut hi) = (0.0, 2.0 * PI);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid - mid.sin() < 2.0 * PI * fill {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let a = 0.5 * (lo + hi);
    4.0 * radius * (a / 2.0).sin().powi(3) / (3.0 * (a - a.sin()))
}

#[test]
fn circle_segment_closed_form_any_surface_angle() {
    let r = 1.015;
    let s = shapes::circle(r).unwrap();
    let centre = Vec2::new(0.0, r);
    let mut worst: f64 = 0.0;
    for k in 1..=19 {
        let fill = 0.05 * k as f64;
        let dist = segment_centroid_distance(r, fill);
        for deg in [-80.0f64, -60.0, -33.0, -10.0, 0.0, 5.0, 20.0, 45.0, 70.0, 80.0] {
            // Mix acceleration and roll so that atan(a_y) + roll = deg.
            let roll = 0.3 * deg.to_radians();
            let ay = (deg.to_radians() - roll).tan();
            let out = roll_plane_shift(&s, fill, ay, roll).unwrap();
            assert!((out.surface_angle - deg.to_radians()).abs() < 1e-14);
            let phi = out.surface_angle;
            let expected = centre - Vec2::new(phi.sin(), phi.cos()) * dist;
            let err = (out.cg - expected).norm();
            worst = worst.max(err);
            assert!(err < 1e-9, "fill {fill} angle {deg}: cg {:?} expected {:?}", out.cg, expected);
            // Static c.g. from the same closed form with a level surface.
            assert!((out.static_cg - Vec2::new(0.0, r - dist)).norm() < 1e-9);
            assert!((out.area / s.area() - fill).abs() < 1e-12);
        }
    }
    println!("circle: worst c.g. error vs closed form {worst:.2e} m");
}

#[test]
fn circle_resultant_of_weight_and_inertia_passes_through_centre() {
    let r = 1.2;
    let s = shapes::circle(r).unwrap();
    let centre = Vec2::new(0.0, r);
    let g = STANDARD_GRAVITY;
    for fill in [0.1, 0.35, 0.5, 0.8, 0.97] {
        for ay in [-0.6, -0.2, 0.0, 0.15, 0.45] {
            for roll_deg in [-8.0f64, 0.0, 3.0, 10.0] {
                let roll = roll_deg.to_radians();
                let out = roll_plane_shift(&s, fill, ay, roll).unwrap();
                // Specific force on the liquid in the tank frame, f = g_tank - a_tank, built
                // independently: gravity (0, -g) and horizontal acceleration (ay g, 0) in the
                // ground frame, rotated into the tank frame (tank y axis = (cos θ, sin θ)).
                let (sn, cs) = roll.sin_cos();
                let g_tank = Vec2::new(-g * sn, -g * cs);
                let a_tank = Vec2::new(ay * g * cs, -ay * g * sn);
                let f = g_tank - a_tank;
                // Moment of the resultant (applied at the c.g.) about the tank centre.
                let arm = out.cg - centre;
                let moment = arm.cross(f);
                assert!(moment.abs() < 1e-9 * g * r, "fill {fill} ay {ay} roll {roll_deg}: moment {moment}");
                // The liquid lies on the side the force points to.
                assert!(arm.dot(f) >= -1e-12);
            }
        }
    }
}

#[test]
fn left_turn_moves_liquid_to_minus_y() {
    let s = catalog::section("modified_oval").unwrap();
    let out = roll_plane_shift(&s, 0.5, 0.3, 0.0).unwrap();
    assert!(out.shift.y < -0.05, "{:?}", out.shift);
    assert!(out.shift.z > 0.0);
    let rolled = roll_plane_shift(&s, 0.5, 0.0, 5f64.to_radians()).unwrap();
    assert!(rolled.shift.y < 0.0);
}

#[test]
fn wetted_area_equals_fill_times_total_randomised() {
    let mut rng = ChaCha8Rng::seed_from_u64(20010601);
    let mut u = || rng.gen::<f64>();
    let mut worst: f64 = 0.0;
    for case in 0..400 {
        let s = random_section(&mut u);
        let fill = match case % 5 {
            0 => 1e-6 + 0.02 * u(),
            1 => 0.98 + 0.02 * u(),
            _ => u().max(1e-9),
        };
        let ay = -1.5 + 3.0 * u();
        let roll = (-30.0 + 60.0 * u()).to_radians();
        let out = roll_plane_shift(&s, fill, ay, roll).unwrap();
        // Relative to the wetted area for fills >= 1 %; below that the Green's-theorem sums
        // carry rounding of order 1e-16 x the section's own moments, so the bound is taken
        // relative to 1 % of the section area (still 1e-12 relative).
        let rel = (out.area - fill * s.area()).abs() / (fill.max(0.01) * s.area());
        worst = worst.max(rel);
        assert!(rel < 1e-12, "case {case}: fill {fill} rel err {rel:e}");
        assert!((out.wetted.area - out.area).abs() == 0.0);
    }
    println!("conservation: worst relative area error {worst:.2e}");
}

#[test]
fn extreme_surfaces_one_side_near_vertical_near_empty_full() {
    let s = catalog::section("OPT1").unwrap();
    let total = s.area();
    // Surface wholly on one side of the centre line (large angle, low and high fill),
    // nearly vertical (atan(a) + roll -> 90 deg), fills near 0 and 1.
    for (fill, ay, roll) in [(0.02, 3.0, 0.2), (0.97, 3.0, 0.2), (0.5, 1e8, 0.0), (0.5, -1e8, 0.0), (1e-9, 0.4, 0.0), (1.0 - 1e-9, 0.4, 0.0), (1.0, 0.7, 0.1), (0.3, 0.0, PI / 2.0)] {
        let out = roll_plane_shift(&s, fill, ay, roll).unwrap();
        assert!((out.area - fill * total).abs() <= 1e-12 * fill.max(0.01) * total, "fill {fill} ay {ay}: {}", out.area);
        assert!(out.cg.is_finite());
        if let Some((a, b)) = out.surface_points {
            assert!((out.surface.normal.dot(a) - out.surface.offset).abs() < 1e-9);
            assert!((out.surface.normal.dot(b) - out.surface.offset).abs() < 1e-9);
            if fill == 0.02 || fill == 0.97 {
                assert!(a.y.signum() == b.y.signum(), "expected surface on one side: {a:?} {b:?}");
            }
        }
    }
    let vertical = roll_plane_shift(&s, 0.3, 0.0, PI / 2.0).unwrap();
    assert!(vertical.free_surface_intercept.is_none());
    let full = roll_plane_shift(&s, 1.0, 0.7, 0.1).unwrap();
    assert!((full.cg - s.centroid()).norm() < 1e-12 && full.shift.norm() < 1e-12);
}

fn mirrored(s: &Section) -> Section {
    let segs = s.segments().iter().rev().map(|g| g.mirrored()).collect();
    Section::from_segments(segs, false).unwrap()
}

#[test]
fn mirror_symmetric_inputs_give_mirrored_outputs() {
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut u = || rng.gen::<f64>();
    for _ in 0..100 {
        let s = random_section(&mut u);
        let m = mirrored(&s);
        let fill = 0.01 + 0.98 * u();
        let ay = -1.0 + 2.0 * u();
        let roll = (-20.0 + 40.0 * u()).to_radians();
        let a = roll_plane_shift(&s, fill, ay, roll).unwrap();
        let b = roll_plane_shift(&m, fill, -ay, -roll).unwrap();
        assert!((a.cg.y + b.cg.y).abs() < 1e-10 && (a.cg.z - b.cg.z).abs() < 1e-10, "{:?} vs {:?}", a.cg, b.cg);
        assert!((a.shift.y + b.shift.y).abs() < 1e-10 && (a.shift.z - b.shift.z).abs() < 1e-10);
        let (ayy, azz, ayz) = a.central_second;
        let (byy, bzz, byz) = b.central_second;
        let scale = 1e-10 * ayy.abs().max(azz.abs()).max(1.0);
        assert!((ayy - byy).abs() < scale && (azz - bzz).abs() < scale && (ayz + byz).abs() < scale, "{:?} vs {:?}", a.central_second, b.central_second);
    }
    // A symmetric catalogue section is its own mirror.
    let s = catalog::section("OPT2").unwrap();
    let a = roll_plane_shift(&s, 0.6, 0.35, 0.05).unwrap();
    let b = roll_plane_shift(&s, 0.6, -0.35, -0.05).unwrap();
    assert!((a.cg.y + b.cg.y).abs() < 1e-10 && (a.cg.z - b.cg.z).abs() < 1e-10);
    assert!(a.static_cg.y.abs() < 1e-12);
}

#[test]
fn brute_force_polygon_clipping_agrees() {
    let mut rng = ChaCha8Rng::seed_from_u64(42);
    let mut u = || rng.gen::<f64>();
    let mut worst: f64 = 0.0;
    let mut worst_second: f64 = 0.0;
    for case in 0..60 {
        let s = random_section(&mut u);
        let fill = 0.03 + 0.94 * u();
        let ay = -1.0 + 2.0 * u();
        let roll = (-15.0 + 30.0 * u()).to_radians();
        let out = roll_plane_shift(&s, fill, ay, roll).unwrap();
        let poly = dense_polygon(&s, 2e-4);
        let (y, z, m) = brute_force_cg(&poly, fill, out.surface_angle);
        let err = (out.cg - Vec2::new(y, z)).norm();
        worst = worst.max(err);
        assert!(err < 1e-6, "case {case}: exact {:?} brute ({y}, {z}) err {err:e}", out.cg);
        let bz = m[4] - m[0] * z * z;
        worst_second = worst_second.max((out.central_second.1 - bz).abs() / out.central_second.1.abs().max(1e-12));
    }
    assert!(worst_second < 1e-5, "central second moment zz rel err {worst_second:e}");
    println!("brute force: worst c.g. difference {worst:.2e} m, zz second moment rel {worst_second:.2e}");
}

#[test]
fn bad_input_gives_typed_errors() {
    let s = shapes::circle(1.0).unwrap();
    for bad in [0.0, -0.1, 1.0 + 1e-12, 1.5, f64::NAN, f64::INFINITY] {
        match roll_plane_shift(&s, bad, 0.1, 0.0) {
            Err(SloshError::FillOutOfRange(v)) => assert!(v.to_bits() == bad.to_bits()),
            other => panic!("fill {bad}: {other:?}"),
        }
    }
    assert!(matches!(roll_plane_shift(&s, 0.5, f64::NAN, 0.0), Err(SloshError::NonFinite { value, .. }) if value.is_nan()));
    assert!(matches!(roll_plane_shift(&s, 0.5, 0.0, f64::INFINITY), Err(SloshError::NonFinite { value, .. }) if value == f64::INFINITY));
    let msg = roll_plane_shift(&s, 1.5, 0.0, 0.0).unwrap_err().to_string();
    assert!(msg.contains("1.5"), "{msg}");
}

#[test]
fn cached_static_solver_matches_one_shot() {
    use tankdyn::slosh::roll_plane::RollPlane;
    let s = catalog::section("modified_oval").unwrap();
    let rp = RollPlane::without_start_table(&s, 0.7).unwrap();
    for (ay, roll) in [(0.0, 0.0), (0.25, 0.02), (-0.4, -0.1)] {
        let a = rp.shift(ay, roll).unwrap();
        let b = roll_plane_shift(&s, 0.7, ay, roll).unwrap();
        assert_eq!(a, b);
    }
    assert!((rp.static_cg() - s.centroid()).norm() > 0.0 && rp.static_cg().y.abs() < 1e-12);
    assert!(matches!(RollPlane::new(&s, 0.0), Err(SloshError::FillOutOfRange(v)) if v == 0.0));
}

/// The free-surface search started from the crossing segments and offset of some other
/// surface (any pair of segment indices, any offset in the section) walks to the true
/// crossing segments or falls back to the full pass, and gives the same wetted region as the
/// unstarted search: area to 1e-12 relative, c.g. to 1e-10 m, on random sections (8-arc,
/// ellipse, rounded rectangle, polygon) and surfaces.
#[test]
fn search_from_wrong_crossing_segments_gives_the_same_region() {
    use tankdyn::geometry::SurfaceSearchStart;
    let mut rng = ChaCha8Rng::seed_from_u64(2026);
    let mut u = || rng.gen::<f64>();
    let mut hinted_cases = 0;
    for case in 0..300 {
        let s = random_section(&mut u);
        let n_segments = s.segments().len();
        let phi = PI * (2.0 * u() - 1.0);
        let normal = Vec2::new(phi.sin(), phi.cos());
        let fill = 0.005 + 0.99 * u();
        let target = fill * s.area();
        let (_, plain) = s.offset_for_area(normal, target).unwrap();
        let (lo, hi) = s.support(normal);
        let start = SurfaceSearchStart {
            offset: lo + (hi - lo) * u(),
            crossing_segments: Some(((u() * n_segments as f64) as usize % n_segments, (u() * n_segments as f64) as usize % n_segments)),
            close: case % 2 == 0,
        };
        let (_, started) = s.offset_for_area_near(normal, target, Some(start)).unwrap();
        assert!((started.moments.area - target).abs() < 1e-12 * target, "case {case}: area {} vs {target}", started.moments.area);
        let (a, b) = (plain.moments.centroid().unwrap(), started.moments.centroid().unwrap());
        assert!((a - b).norm() < 1e-10, "case {case}: c.g. {a:?} vs {b:?}");
        hinted_cases += started.crossing_segments.is_some() as usize;
    }
    assert!(hinted_cases > 250, "the one-pass clip resolved only {hinted_cases} of 300 cases");
}

/// The search finishes most solves by adding the thin strip between its last chord and the
/// final one (`Section::strip_shifted`) instead of clipping again: the result must equal a
/// fresh clip at the returned surface, on random sections, fills and angles, and on the
/// catalogue at fixed fill (RollPlane::shift), to far below the 1e-9 of the closed forms.
#[test]
fn strip_finished_search_equals_a_fresh_clip_at_the_final_surface() {
    let mut rng = ChaCha8Rng::seed_from_u64(77);
    let mut u = || rng.gen::<f64>();
    let (mut worst_area, mut worst_cg, mut worst_second) = (0.0f64, 0.0f64, 0.0f64);
    let mut check = |s: &Section, out: &tankdyn::slosh::roll_plane::RollPlaneShift| {
        let fresh = s.clip(out.surface).moments;
        let scale = s.area();
        worst_area = worst_area.max((fresh.area - out.wetted.area).abs() / scale);
        if let (Some(a), Some(b)) = (fresh.centroid(), out.wetted.centroid()) {
            worst_cg = worst_cg.max((a - b).norm());
        }
        for (x, y) in [(fresh.second_yy, out.wetted.second_yy), (fresh.second_zz, out.wetted.second_zz), (fresh.second_yz, out.wetted.second_yz)] {
            worst_second = worst_second.max((x - y).abs() / (scale * scale));
        }
    };
    for _ in 0..1000 {
        let s = random_section(&mut u);
        let out = roll_plane_shift(&s, 0.02 + 0.96 * u(), -1.0 + 2.0 * u(), (-20.0 + 40.0 * u()).to_radians()).unwrap();
        check(&s, &out);
    }
    for name in ["circular", "modified_oval", "OPT1", "modified_square", "elliptic"] {
        let s = catalog::section(name).unwrap();
        let rp = tankdyn::slosh::roll_plane::RollPlane::new(&s, 0.6).unwrap();
        for k in 0..20 {
            check(&s, &rp.shift(0.02 * k as f64, 0.05).unwrap());
        }
    }
    println!("strip-finished vs fresh clip: area {worst_area:.2e} of the section area, c.g. {worst_cg:.2e} m, second moments {worst_second:.2e} of area^2");
    // measured: area 7e-15, c.g. 3e-12 m (4e-13 m when every solve ends with a fresh clip),
    // second moments 5e-13
    assert!(worst_area < 1e-13 && worst_cg < 1e-11 && worst_second < 5e-12);
}

/// A start table (exact solves at 65 surface angles, interpolated as the search's start) only
/// changes where the search starts: the shifts equal the plain fixed-fill ones.
#[test]
fn start_table_gives_the_plain_results() {
    let mut worst = (0.0f64, 0.0f64);
    for name in ["circular", "modified_oval", "OPT1", "modified_square", "elliptic"] {
        let s = catalog::section(name).unwrap();
        for fill in [0.05, 0.3, 0.6, 0.95] {
            let plain = tankdyn::slosh::roll_plane::RollPlane::without_start_table(&s, fill).unwrap();
            let table = tankdyn::slosh::roll_plane::RollPlane::new(&s, fill).unwrap();
            for k in 0..41 {
                let (a, roll) = (-1.0 + 0.05 * k as f64, 0.1 * ((k % 5) as f64 - 2.0));
                let (p, t) = (plain.shift(a, roll).unwrap(), table.shift(a, roll).unwrap());
                worst.0 = worst.0.max((p.area - t.area).abs() / s.area());
                worst.1 = worst.1.max((p.cg - t.cg).norm());
            }
        }
    }
    println!("start table vs plain: area {:.2e} of the section area, c.g. {:.2e} m", worst.0, worst.1);
    assert!(worst.0 < 1e-13 && worst.1 < 1e-11);
}
