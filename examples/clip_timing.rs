use std::f64::consts::PI;
use tankdyn::geometry::{HalfPlane, Section, Segment, Vec2};
fn main() {
    // 8 circular arcs approximating an oval: use 4 arcs (two radii) tangent-continuous (ellipse-like)
    let r = 1.015;
    let s = Section::from_segments(vec![Segment::circular_arc(Vec2::new(0.0, r), r, -PI / 2.0, 2.0 * PI)], true).unwrap();
    let e = Section::from_segments(vec![
        Segment::Arc{center: Vec2::new(0.0, 0.8), semi_y: 1.2, semi_z: 0.8, start_angle: -PI/2.0, end_angle: 0.0},
        Segment::Arc{center: Vec2::new(0.0, 0.8), semi_y: 1.2, semi_z: 0.8, start_angle: 0.0, end_angle: PI/2.0},
        Segment::Arc{center: Vec2::new(0.0, 0.8), semi_y: 1.2, semi_z: 0.8, start_angle: PI/2.0, end_angle: PI},
        Segment::Arc{center: Vec2::new(0.0, 0.8), semi_y: 1.2, semi_z: 0.8, start_angle: PI, end_angle: 1.5*PI},
        ], true).unwrap();
    for sec in [&s, &e] {
        let n = Vec2::new(0.3f64.sin(), 0.3f64.cos());
        let t = std::time::Instant::now();
        let mut acc = 0.0;
        let k = 200000;
        for i in 0..k { acc += sec.clip(HalfPlane{normal: n, offset: 0.5 + 1e-7 * i as f64}).moments.area; }
        let dt = t.elapsed().as_secs_f64() / k as f64;
        let t = std::time::Instant::now();
        let k2 = 20000;
        for i in 0..k2 { acc += sec.offset_for_area(n, (0.3 + 1e-6 * i as f64) * sec.area()).unwrap().0; }
        let dt2 = t.elapsed().as_secs_f64() / k2 as f64;
        println!("clip {:.3} us, solve {:.3} us {acc}", dt * 1e6, dt2 * 1e6);
    }
}
