//! Core clipping checks against closed forms (circle segment, box).
use std::f64::consts::PI;
use tankdyn::geometry::{HalfPlane, Section, Segment, Vec2};

fn circle(r: f64) -> Section {
    Section::from_segments(vec![Segment::circular_arc(Vec2::new(0.0, r), r, -PI / 2.0, 2.0 * PI)], true).unwrap()
}

#[test]
fn circle_full_moments() {
    let r = 1.015;
    let s = circle(r);
    let m = s.full_moments();
    assert!((m.area - PI * r * r).abs() < 1e-12);
    assert!((s.centroid().z - r).abs() < 1e-12);
    assert!(s.centroid().y.abs() < 1e-12);
    let (iyy, izz, iyz) = m.central_second();
    assert!((iyy - PI * r.powi(4) / 4.0).abs() < 1e-12, "{iyy}");
    assert!((izz - PI * r.powi(4) / 4.0).abs() < 1e-12);
    assert!(iyz.abs() < 1e-12);
    assert!((s.perimeter() - 2.0 * PI * r).abs() < 1e-12);
    assert!((s.width() - 2.0 * r).abs() < 1e-12 && (s.height() - 2.0 * r).abs() < 1e-12);
}

#[test]
fn circle_segment_exact_any_angle() {
    let r = 1.2;
    let s = circle(r);
    for k in 1..20 {
        let fill = k as f64 / 20.0;
        // central angle a: a - sin a = 2 pi f
        let mut a = PI;
        for _ in 0..100 {
            a -= (a - a.sin() - 2.0 * PI * fill) / (1.0 - a.cos());
        }
        let dist = 4.0 * r * (a / 2.0).sin().powi(3) / (3.0 * (a - a.sin()));
        for deg in [-80.0f64, -45.0, 0.0, 10.0, 60.0, 80.0, 135.0] {
            let th = deg.to_radians();
            let n = Vec2::new(th.sin(), th.cos());
            let (_, clip) = s.offset_for_area(n, fill * s.area()).unwrap();
            assert!((clip.moments.area / s.area() - fill).abs() < 1e-12, "fill {fill} deg {deg}");
            let c = clip.moments.centroid().unwrap();
            let rel = c - Vec2::new(0.0, r);
            // centroid lies on the line through the centre along -n at the closed-form distance
            assert!((rel.norm() - dist).abs() < 1e-9, "fill {fill} deg {deg}: {} vs {dist}", rel.norm());
            assert!(rel.cross(n).abs() < 1e-9);
            assert!(rel.dot(n) < 0.0);
        }
    }
}

#[test]
fn box_clip_matches_polygon_formula() {
    let s = Section::polygon(&[Vec2::new(-1.0, 0.0), Vec2::new(1.0, 0.0), Vec2::new(1.0, 1.5), Vec2::new(-1.0, 1.5)]).unwrap();
    assert!((s.area() - 3.0).abs() < 1e-14);
    let clip = s.clip(HalfPlane { normal: Vec2::new(0.0, 1.0), offset: 0.5 });
    assert!((clip.moments.area - 1.0).abs() < 1e-14);
    assert!((clip.moments.centroid().unwrap().z - 0.25).abs() < 1e-14);
    assert!((clip.surface_length - 2.0).abs() < 1e-14);
}

/// The trigonometry-free support function agrees with a dense sampling of the boundary.
#[test]
fn support_matches_dense_sampling() {
    let e = Section::from_segments(
        vec![
            Segment::Arc { center: Vec2::new(0.0, 0.8), semi_y: 1.2, semi_z: 0.8, start_angle: -PI / 2.0, end_angle: 0.3 },
            Segment::Arc { center: Vec2::new(0.0, 0.8), semi_y: 1.2, semi_z: 0.8, start_angle: 0.3, end_angle: PI },
            Segment::Arc { center: Vec2::new(0.0, 0.8), semi_y: 1.2, semi_z: 0.8, start_angle: PI, end_angle: 1.5 * PI },
        ],
        true,
    )
    .unwrap();
    let pts = e.sample_boundary(20000);
    for k in 0..72 {
        let th = k as f64 * 5.0f64.to_radians() + 0.01;
        let n = Vec2::new(th.cos(), th.sin());
        let (lo, hi) = e.support(n);
        let (slo, shi) = pts.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| (a.min(n.dot(*p)), b.max(n.dot(*p))));
        assert!(lo <= slo + 1e-12 && hi >= shi - 1e-12, "angle {th}: ({lo}, {hi}) vs sampled ({slo}, {shi})");
        assert!((lo - slo).abs() < 1e-6 && (hi - shi).abs() < 1e-6, "angle {th}");
    }
}

/// Third moments: closed forms for a circle and a rectangle, and arcs (closed-form
/// trigonometric moments) against a dense inscribed polygon (lines, Gauss-Legendre) for clips
/// at random surface angles and offsets.
#[test]
fn third_moments_closed_forms_and_dense_polygon() {
    let r = 1.015;
    let q = circle(r).full_third_moments();
    let a = PI * r * r;
    // about the centre (0, r): odd moments in y vanish; ∫z³ = A (r³ + 3 r r²/4); ∫y²z = r ∫y².
    assert!(q.yyy.abs() < 1e-12 && q.yzz.abs() < 1e-12, "{q:?}");
    assert!((q.zzz - a * (r.powi(3) + 0.75 * r.powi(3))).abs() < 1e-12, "{q:?}");
    assert!((q.yyz - r * PI * r.powi(4) / 4.0).abs() < 1e-12, "{q:?}");
    // Rectangle [y0, y1] x [z0, z1].
    let (y0, y1, z0, z1) = (-0.7, 1.3, 0.2, 1.1);
    let rect = Section::polygon(&[Vec2::new(y0, z0), Vec2::new(y1, z0), Vec2::new(y1, z1), Vec2::new(y0, z1)]).unwrap();
    let q = rect.full_third_moments();
    let iy = |k: i32| (y1.powi(k + 1) - y0.powi(k + 1)) / (k + 1) as f64;
    let iz = |k: i32| (z1.powi(k + 1) - z0.powi(k + 1)) / (k + 1) as f64;
    for (got, want) in [(q.yyy, iy(3) * iz(0)), (q.yyz, iy(2) * iz(1)), (q.yzz, iy(1) * iz(2)), (q.zzz, iy(0) * iz(3))] {
        assert!((got - want).abs() < 1e-13, "{got} vs {want}");
    }
    // Clips of an ellipse-and-circle section against its dense polygon.
    let section = tankdyn::geometry::catalog::section("modified_oval").unwrap();
    let pts = section.sample_boundary(4000);
    let poly = Section::polygon(&pts).unwrap();
    let scale = section.full_third_moments().zzz.abs();
    for k in 0..24 {
        let th = -1.3 + 2.6 * k as f64 / 23.0;
        let n = Vec2::new(th.sin(), th.cos());
        let (lo, hi) = section.support(n);
        for f in [0.05, 0.3, 0.5, 0.77, 0.97] {
            let hp = HalfPlane { normal: n, offset: lo + f * (hi - lo) };
            let (c1, q1) = section.clip_with_third(hp);
            let (c2, q2) = poly.clip_with_third(hp);
            assert_eq!(c1.moments, section.clip(hp).moments, "clip_with_third changes the area moments");
            assert!((c1.moments.area - c2.moments.area).abs() < 1e-6 * section.area());
            for (g, w) in [(q1.yyy, q2.yyy), (q1.yyz, q2.yyz), (q1.yzz, q2.yzz), (q1.zzz, q2.zzz)] {
                assert!((g - w).abs() < 1e-7 * scale, "angle {th} fill-offset {f}: {g} vs {w}");
            }
        }
    }
}

/// Gauss-Legendre nodes and weights on [-1, 1] (Newton on P_n; Golub-Welsch-free).
fn gauss_legendre(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let mut x = (PI * (i as f64 + 0.75) / (n as f64 + 0.5)).cos();
            let mut dp = 0.0;
            for _ in 0..100 {
                let (mut p0, mut p1) = (1.0, x);
                for k in 2..=n {
                    let kf = k as f64;
                    (p0, p1) = (p1, ((2.0 * kf - 1.0) * x * p1 - (kf - 1.0) * p0) / kf);
                }
                dp = n as f64 * (x * p1 - p0) / (x * x - 1.0);
                let dx = p1 / dp;
                x -= dx;
                if dx.abs() < 1e-16 {
                    break;
                }
            }
            (x, 2.0 / ((1.0 - x * x) * dp * dp))
        })
        .collect()
}

/// The Green's-theorem path integrals of an arc (the forms whose sum round a closed boundary
/// gives the region's moments: area ∮y dz, ∫y dA = ∮y²/2 dz, ∫z dA = -∮z²/2 dy,
/// ∫y² dA = ∮y³/3 dz, ∫z² dA = -∮z³/3 dy, ∫yz dA = ∮y²z/2 dz) hold to 1e-13 of their scale
/// (arc length × the largest |coordinate| on the arc to the power of the integrand) against
/// 40-point Gauss-Legendre quadrature along the arc, for flat arcs far from their centre too
/// (radius 50 and 400 m, a few degrees, as the optimiser's shapes have). Expanded about the
/// centre, those integrals cancelled terms of order R³ (errors 1e-11 and more).
#[test]
fn arc_green_integrals_keep_full_precision_on_flat_arcs() {
    let gl = gauss_legendre(40);
    // (centre, radius, start angle, sweep): ordinary, flat bottom, flat side, near-full
    let arcs = [
        (Vec2::new(0.0, 1.0), 1.0, -2.0, 3.0),
        (Vec2::new(0.1, 50.0), 50.0, -PI / 2.0 - 0.02, 0.04),
        (Vec2::new(-48.9, 0.9), 50.0, -0.015, 0.03),
        (Vec2::new(0.0, 400.2), 400.0, -PI / 2.0 + 0.001, 0.003),
        (Vec2::new(0.3, 0.8), 0.39, 0.2, 6.0),
    ];
    for (c, r, t0, sweep) in arcs {
        let seg = Segment::circular_arc(c, r, t0, sweep);
        let got = seg.green(t0, t0 + sweep);
        let mut want = [0.0f64; 6];
        let mut largest = 0.0f64;
        for &(x, w) in &gl {
            let t = t0 + 0.5 * sweep * (x + 1.0);
            let (y, z) = (c.y + r * t.cos(), c.z + r * t.sin());
            let (dy, dz) = (-r * t.sin() * 0.5 * sweep, r * t.cos() * 0.5 * sweep);
            let terms = [y * dz, y * y / 2.0 * dz, -z * z / 2.0 * dy, y * y * y / 3.0 * dz, -z * z * z / 3.0 * dy, y * y * z / 2.0 * dz];
            for k in 0..6 {
                want[k] += w * terms[k];
            }
            largest = largest.max(y.abs()).max(z.abs());
        }
        let length = r * sweep;
        let size: Vec<f64> = [1, 2, 2, 3, 3, 3].iter().map(|&p| length * largest.powi(p)).collect();
        let got = [got.area, got.first_y, got.first_z, got.second_yy, got.second_zz, got.second_yz];
        for k in 0..6 {
            assert!((got[k] - want[k]).abs() <= 1e-13 * size[k], "arc R {r} sweep {sweep}: moment {k}: {} vs {} (size {})", got[k], want[k], size[k]);
        }
    }
}
