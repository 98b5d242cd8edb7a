//! Test support for the 3-D load shift: test sections and an independent brute force
//! (slice the tank finely in x, clip a dense inscribed polygon of the section at every slice
//! with Sutherland-Hodgman, sum polygon moments). Shared by tests/slosh3d*.rs and
//! benches/slosh3d.rs (included there with `#[path]`).
#![allow(dead_code)]

use std::f64::consts::PI;
use tankdyn::geometry::{Section, Segment, Vec2};

pub fn circle(r: f64) -> Section {
    Section::from_segments(vec![Segment::circular_arc(Vec2::new(0.0, r), r, -PI / 2.0, 2.0 * PI)], true).unwrap()
}

pub fn rectangle(width: f64, height: f64) -> Section {
    let w = 0.5 * width;
    Section::polygon(&[Vec2::new(-w, 0.0), Vec2::new(w, 0.0), Vec2::new(w, height), Vec2::new(-w, height)]).unwrap()
}

pub fn ellipse(semi_y: f64, semi_z: f64) -> Section {
    Section::from_segments(
        vec![Segment::Arc { center: Vec2::new(0.0, semi_z), semi_y, semi_z, start_angle: -PI / 2.0, end_angle: 1.5 * PI }],
        true,
    )
    .unwrap()
}

/// A symmetric, tangent-continuous 8-arc section like the thesis' generic section: half
/// chain of circular arcs R1 (bottom) .. R4 (top) sweeping a1 .. a4 (sum pi); R4 is solved so
/// the chain closes on the centre line; arcs 5-8 mirror 4-1.
pub fn eight_arc_like() -> Section {
    let radii = [2.2, 0.55, 0.9];
    let angles = [0.45, 1.2, 0.9];
    let a4 = PI - angles.iter().sum::<f64>();
    let mut p = Vec2::new(0.0, 0.0);
    let mut tangent = 0.0f64; // direction of travel, rad from +y
    let mut half = Vec::new();
    for (r, a) in radii.iter().zip(angles) {
        let center = p + Vec2::new(-tangent.sin(), tangent.cos()) * *r;
        let start = tangent - PI / 2.0;
        let seg = Segment::circular_arc(center, *r, start, a);
        p = seg.end();
        tangent += a;
        half.push(seg);
    }
    // Top arc: ends on y = 0 with tangent pi. Its centre lies on the centre line.
    let r4 = p.y / tangent.sin();
    let center = p + Vec2::new(-tangent.sin(), tangent.cos()) * r4;
    half.push(Segment::circular_arc(center, r4, tangent - PI / 2.0, a4));
    let mut segs = half.clone();
    for s in half.iter().rev() {
        segs.push(s.mirrored());
    }
    Section::from_segments(segs, true).unwrap()
}

/// Moments of a polygon about the origin: (area, ∫y, ∫z, ∫y², ∫z², ∫yz).
fn polygon_moments(p: &[Vec2]) -> [f64; 6] {
    let mut m = [0.0; 6];
    let n = p.len();
    for i in 0..n {
        let (a, b) = (p[i], p[(i + 1) % n]);
        let cr = a.y * b.z - b.y * a.z;
        m[0] += cr / 2.0;
        m[1] += cr * (a.y + b.y) / 6.0;
        m[2] += cr * (a.z + b.z) / 6.0;
        m[3] += cr * (a.y * a.y + a.y * b.y + b.y * b.y) / 12.0;
        m[4] += cr * (a.z * a.z + a.z * b.z + b.z * b.z) / 12.0;
        m[5] += cr * (a.y * b.z + 2.0 * a.y * a.z + 2.0 * b.y * b.z + b.y * a.z) / 24.0;
    }
    m
}

/// Sutherland-Hodgman clip of a convex polygon by n·p <= offset; returns the polygon and
/// the chord length.
fn clip_polygon(poly: &[Vec2], n: Vec2, offset: f64, out: &mut Vec<Vec2>) -> f64 {
    out.clear();
    let k = poly.len();
    let mut cuts = [Vec2::new(0.0, 0.0); 2];
    let mut nc = 0;
    for i in 0..k {
        let (a, b) = (poly[i], poly[(i + 1) % k]);
        let (fa, fb) = (n.dot(a) - offset, n.dot(b) - offset);
        if fa <= 0.0 {
            out.push(a);
        }
        if (fa < 0.0 && fb > 0.0) || (fa > 0.0 && fb < 0.0) {
            let t = fa / (fa - fb);
            let q = a + (b - a) * t;
            out.push(q);
            if nc < 2 {
                cuts[nc] = q;
                nc += 1;
            }
        }
    }
    if nc == 2 { (cuts[1] - cuts[0]).norm() } else { 0.0 }
}

/// Brute-force liquid of one compartment [x0, x1]: volume, (X, Y, Z) and ∫ r_i r_j dV.
pub struct Brute {
    pub volume: f64,
    pub cg: [f64; 3],
    pub second: [[f64; 3]; 3],
}

/// `u` unit apparent-up; polygon of `per_segment` points per boundary segment, `slices`
/// midpoint slices; the fill is the polygon's own (volume = fill x polygon area x length).
pub fn brute_force(section: &Section, x0: f64, x1: f64, fill: f64, u: [f64; 3], per_segment: usize, slices: usize) -> Brute {
    let poly = section.sample_boundary(per_segment);
    let full = polygon_moments(&poly);
    let h = (x1 - x0) / slices as f64;
    let target = fill * full[0] * (x1 - x0);
    let rho = u[1].hypot(u[2]);
    let n = Vec2::new(u[1] / rho, u[2] / rho);
    let mut buf = Vec::with_capacity(poly.len() + 4);
    let eval = |c: f64, all: bool, buf: &mut Vec<Vec2>| {
        let mut vol = 0.0;
        let mut rate = 0.0;
        let mut first = [0.0; 3];
        let mut second = [[0.0; 3]; 3];
        for i in 0..slices {
            let x = x0 + (i as f64 + 0.5) * h;
            let d = (c - u[0] * x) / rho;
            let chord = clip_polygon(&poly, n, d, buf);
            rate += chord * h / rho;
            if buf.len() < 3 {
                continue;
            }
            let m = polygon_moments(buf);
            vol += m[0] * h;
            if all {
                // slice thickness h: ∫x² over the slice = h x² + h³/12
                first[0] += m[0] * x * h;
                first[1] += m[1] * h;
                first[2] += m[2] * h;
                second[0][0] += m[0] * (x * x * h + h * h * h / 12.0);
                second[0][1] += m[1] * x * h;
                second[0][2] += m[2] * x * h;
                second[1][1] += m[3] * h;
                second[2][2] += m[4] * h;
                second[1][2] += m[5] * h;
            }
        }
        (vol, rate, first, second)
    };
    // Bracket and safeguarded Newton on the brute-force volume.
    let supp = |p: &[Vec2]| p.iter().map(|q| n.dot(*q)).fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    let (lo_d, hi_d) = supp(&poly);
    let (mut lo, mut hi) = ((u[0] * x0).min(u[0] * x1) + rho * lo_d, (u[0] * x0).max(u[0] * x1) + rho * hi_d);
    let mut c = lo + fill * (hi - lo);
    for _ in 0..200 {
        let (v, rate, _, _) = eval(c, false, &mut buf);
        let f = v - target;
        if f.abs() < 1e-14 * target.max(1e-300) {
            break;
        }
        if f < 0.0 { lo = c } else { hi = c }
        if hi - lo < 1e-13 {
            break;
        }
        let newton = if rate > 0.0 { c - f / rate } else { f64::NAN };
        c = if newton > lo && newton < hi { newton } else { 0.5 * (lo + hi) };
    }
    let (volume, _, first, mut second) = eval(c, true, &mut buf);
    second[1][0] = second[0][1];
    second[2][0] = second[0][2];
    second[2][1] = second[1][2];
    Brute { volume, cg: first.map(|q| q / volume), second }
}
