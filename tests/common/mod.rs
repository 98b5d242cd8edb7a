//! Shared test helpers: an independent brute-force wetted-region solver (dense boundary
//! polygon, Sutherland-Hodgman half-plane clipping, polygon moments, bisection on the area)
//! and random convex sections. Also included by benches/slosh2d.rs.
#![allow(dead_code)]

use std::f64::consts::PI;
use tankdyn::geometry::eight_arc::EightArcParams;
use tankdyn::geometry::{shapes, Section, Vec2};

/// Dense polygon of the section boundary: every segment split into pieces of at most
/// `max_step` metres of arc length (vertices on the exact boundary).
pub fn dense_polygon(section: &Section, max_step: f64) -> Vec<(f64, f64)> {
    let mut pts = Vec::new();
    for s in section.segments() {
        let (t0, t1) = s.range();
        let n = ((s.length() / max_step).ceil() as usize).max(1);
        for i in 0..n {
            let p = s.point(t0 + (t1 - t0) * i as f64 / n as f64);
            pts.push((p.y, p.z));
        }
    }
    pts
}

/// Sutherland-Hodgman: keep the part of `poly` with ny*y + nz*z <= c.
pub fn clip_polygon(poly: &[(f64, f64)], ny: f64, nz: f64, c: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(poly.len() + 2);
    let n = poly.len();
    for i in 0..n {
        let p = poly[i];
        let q = poly[(i + 1) % n];
        let fp = ny * p.0 + nz * p.1 - c;
        let fq = ny * q.0 + nz * q.1 - c;
        if fp <= 0.0 {
            out.push(p);
        }
        if (fp < 0.0 && fq > 0.0) || (fp > 0.0 && fq < 0.0) {
            let t = fp / (fp - fq);
            out.push((p.0 + t * (q.0 - p.0), p.1 + t * (q.1 - p.1)));
        }
    }
    out
}

/// Polygon area and moments: (A, ∫y, ∫z, ∫y², ∫z², ∫yz) by the shoelace-type formulas.
pub fn polygon_moments(poly: &[(f64, f64)]) -> [f64; 6] {
    let mut m = [0.0; 6];
    let n = poly.len();
    for i in 0..n {
        let (y0, z0) = poly[i];
        let (y1, z1) = poly[(i + 1) % n];
        let cr = y0 * z1 - y1 * z0;
        m[0] += cr / 2.0;
        m[1] += (y0 + y1) * cr / 6.0;
        m[2] += (z0 + z1) * cr / 6.0;
        m[3] += (y0 * y0 + y0 * y1 + y1 * y1) * cr / 12.0;
        m[4] += (z0 * z0 + z0 * z1 + z1 * z1) * cr / 12.0;
        m[5] += (y0 * z1 + 2.0 * y0 * z0 + 2.0 * y1 * z1 + y1 * z0) * cr / 24.0;
    }
    m
}

/// Brute-force liquid c.g. for fill ratio `fill` and surface angle `phi` (normal
/// (sin φ, cos φ)): bisection on the clipped polygon area. Returns (cg y, cg z, moments).
pub fn brute_force_cg(poly: &[(f64, f64)], fill: f64, phi: f64) -> (f64, f64, [f64; 6]) {
    let (ny, nz) = (phi.sin(), phi.cos());
    let total = polygon_moments(poly)[0];
    let target = fill * total;
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for p in poly {
        let v = ny * p.0 + nz * p.1;
        lo = lo.min(v);
        hi = hi.max(v);
    }
    for _ in 0..64 {
        let mid = 0.5 * (lo + hi);
        let a = polygon_moments(&clip_polygon(poly, ny, nz, mid))[0];
        if a < target {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo < 1e-13 {
            break;
        }
    }
    let m = polygon_moments(&clip_polygon(poly, ny, nz, 0.5 * (lo + hi)));
    (m[1] / m[0], m[2] / m[0], m)
}

/// A random closing 8-arc section: random angles (sum π) and R1, R2, R4, R5; R3 solved from
/// closure (the end of arc 5 on the centre line is linear in R3). None if R3 <= 0.
pub fn random_eight_arc(u: &mut impl FnMut() -> f64) -> Option<Section> {
    let w: Vec<f64> = (0..5).map(|_| 0.2 + u()).collect();
    let s: f64 = w.iter().sum();
    let a: Vec<f64> = w.iter().map(|x| PI * x / s).collect();
    let mut r = [0.3 + 2.0 * u(), 0.2 + 0.6 * u(), 1.0, 0.2 + 0.6 * u(), 0.3 + 2.0 * u()];
    let mut theta = [0.0; 6];
    for i in 0..5 {
        theta[i + 1] = theta[i] + a[i];
    }
    let gap_other: f64 = (0..5).filter(|&i| i != 2).map(|i| r[i] * (theta[i + 1].sin() - theta[i].sin())).sum();
    let k3 = theta[3].sin() - theta[2].sin();
    if k3.abs() < 1e-6 {
        return None;
    }
    r[2] = -gap_other / k3;
    if !(r[2] > 0.05 && r[2] < 100.0) {
        return None;
    }
    EightArcParams::new(r, [a[0], a[1], a[2], a[3], a[4]]).section().ok()
}

/// A random convex polygon (points at sorted random angles on a random ellipse, rotated).
pub fn random_polygon(u: &mut impl FnMut() -> f64) -> Section {
    let n = 5 + (u() * 10.0) as usize;
    let mut ang: Vec<f64> = (0..n).map(|_| 2.0 * PI * u()).collect();
    ang.sort_by(f64::total_cmp);
    let (a, b, rot) = (0.6 + u(), 0.5 + u(), PI * u());
    let pts: Vec<Vec2> = ang
        .iter()
        .map(|t| {
            let (y, z) = (a * t.cos(), b * t.sin());
            Vec2::new(y * rot.cos() - z * rot.sin(), y * rot.sin() + z * rot.cos())
        })
        .collect();
    let s = Section::polygon(&pts).expect("convex by construction");
    let zmin = s.z_range().0;
    s.translated(Vec2::new(0.0, -zmin))
}

/// One random section of any kind: 8-arc, ellipse, rounded rectangle or polygon.
pub fn random_section(u: &mut impl FnMut() -> f64) -> Section {
    loop {
        let k = (u() * 4.0) as usize;
        let s = match k {
            0 => random_eight_arc(u),
            1 => shapes::ellipse(1.0 + 2.0 * u(), 1.0 + 2.0 * u()).ok(),
            2 => {
                let (w, h) = (1.0 + 2.0 * u(), 1.0 + 2.0 * u());
                shapes::rounded_rectangle(w, h, 0.05 + 0.4 * w.min(h) * u()).ok()
            }
            _ => Some(random_polygon(u)),
        };
        if let Some(s) = s {
            return s;
        }
    }
}
