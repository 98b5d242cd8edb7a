//! Boundary segments of a cross-section and their exact Green's-theorem moment integrals.
//!
//! For a region Ω with counter-clockwise boundary ∂Ω, Green's theorem gives
//! `∫dA = ∮ y dz`, `∫y dA = ½∮ y² dz`, `∫z dA = -½∮ z² dy`, `∫y² dA = ⅓∮ y³ dz`,
//! `∫z² dA = -⅓∮ z³ dy`, `∫yz dA = ½∮ y² z dz`. Each segment contributes its line integral;
//! lines are integrated exactly by 2-point Gauss-Legendre (integrands are cubic in the
//! parameter), elliptic arcs exactly in closed form (trigonometric monomials `cosᵐ t sinⁿ t`,
//! m + n ≤ 4, by the standard reduction formulas).
use super::{AreaMoments, Vec2};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// One piece of a section boundary, traversed counter-clockwise.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case")]
pub enum Segment {
    /// Straight line from `start` to `end`; parameter s ∈ [0, 1].
    Line { start: Vec2, end: Vec2 },
    /// Elliptic arc `y = center.y + semi_y cos t`, `z = center.z + semi_z sin t` for
    /// t ∈ [start_angle, end_angle], end_angle > start_angle (counter-clockwise).
    /// A circular arc has `semi_y == semi_z == radius`.
    Arc { center: Vec2, semi_y: f64, semi_z: f64, start_angle: f64, end_angle: f64 },
}

const GAUSS2: [f64; 2] = [0.211_324_865_405_187_1, 0.788_675_134_594_812_9];

impl Segment {
    /// Circular arc of `radius` about `center` from angle `start` sweeping `sweep` > 0 radians CCW.
    pub fn circular_arc(center: Vec2, radius: f64, start: f64, sweep: f64) -> Self {
        Segment::Arc { center, semi_y: radius, semi_z: radius, start_angle: start, end_angle: start + sweep }
    }

    /// Parameter range (s ∈ [0,1] for a line, t ∈ [start_angle, end_angle] for an arc).
    pub fn range(&self) -> (f64, f64) {
        match *self {
            Segment::Line { .. } => (0.0, 1.0),
            Segment::Arc { start_angle, end_angle, .. } => (start_angle, end_angle),
        }
    }

    pub fn point(&self, t: f64) -> Vec2 {
        match *self {
            Segment::Line { start, end } => start + (end - start) * t,
            Segment::Arc { center, semi_y, semi_z, .. } => Vec2::new(center.y + semi_y * t.cos(), center.z + semi_z * t.sin()),
        }
    }

    pub fn start(&self) -> Vec2 {
        self.point(self.range().0)
    }
    pub fn end(&self) -> Vec2 {
        self.point(self.range().1)
    }

    /// Derivative dp/dt (not normalised).
    pub fn derivative(&self, t: f64) -> Vec2 {
        match *self {
            Segment::Line { start, end } => end - start,
            Segment::Arc { semi_y, semi_z, .. } => Vec2::new(-semi_y * t.sin(), semi_z * t.cos()),
        }
    }

    /// Tangent direction angle (atan2 of dp/dt) at parameter t.
    pub fn tangent_angle(&self, t: f64) -> f64 {
        let d = self.derivative(t);
        d.z.atan2(d.y)
    }

    /// Total counter-clockwise turning of the tangent along the segment (0 for a line).
    pub fn turning(&self) -> f64 {
        match *self {
            Segment::Line { .. } => 0.0,
            Segment::Arc { start_angle, end_angle, .. } => {
                let sweep = end_angle - start_angle;
                let raw = self.tangent_angle(end_angle) - self.tangent_angle(start_angle);
                // Choose the branch of the tangent turning closest to the parametric sweep.
                let k = ((sweep - raw) / (2.0 * PI)).round();
                raw + 2.0 * PI * k
            }
        }
    }

    /// Arc length (exact for lines and circular arcs; 64-point Gauss-Legendre per quarter for ellipses).
    pub fn length(&self) -> f64 {
        match *self {
            Segment::Line { start, end } => (end - start).norm(),
            Segment::Arc { semi_y, semi_z, start_angle, end_angle, .. } => {
                if semi_y == semi_z {
                    semi_y * (end_angle - start_angle)
                } else {
                    let n = ((end_angle - start_angle) / (PI / 2.0)).ceil().max(1.0) as usize * 16;
                    let h = (end_angle - start_angle) / n as f64;
                    // composite Simpson on a smooth periodic integrand, n even
                    let f = |t: f64| (semi_y * t.sin()).hypot(semi_z * t.cos());
                    let mut s = f(start_angle) + f(end_angle);
                    for i in 1..n {
                        let w = if i % 2 == 1 { 4.0 } else { 2.0 };
                        s += w * f(start_angle + h * i as f64);
                    }
                    s * h / 3.0
                }
            }
        }
    }

    /// Parameters strictly inside the range where the segment crosses the line `n·p = offset`,
    /// sorted ascending (at most two for a line or an arc of a convex boundary).
    pub fn crossings(&self, normal: Vec2, offset: f64) -> ([f64; 2], usize) {
        let mut out = [0.0; 2];
        let mut count = 0;
        match *self {
            Segment::Line { start, end } => {
                let f0 = normal.dot(start) - offset;
                let f1 = normal.dot(end) - offset;
                if (f0 < 0.0 && f1 > 0.0) || (f0 > 0.0 && f1 < 0.0) {
                    let s = f0 / (f0 - f1);
                    if s > 0.0 && s < 1.0 {
                        out[0] = s;
                        count = 1;
                    }
                }
            }
            Segment::Arc { center, semi_y, semi_z, start_angle, end_angle } => {
                let a = normal.y * semi_y;
                let b = normal.z * semi_z;
                let c = offset - normal.dot(center);
                let rho = a.hypot(b);
                if rho > 0.0 && c.abs() <= rho {
                    let phi = b.atan2(a);
                    let delta = (c / rho).clamp(-1.0, 1.0).acos();
                    for cand in [phi - delta, phi + delta] {
                        let t = start_angle + (cand - start_angle).rem_euclid(2.0 * PI);
                        if t > start_angle && t < end_angle && !(count == 1 && t == out[0]) {
                            out[count] = t;
                            count += 1;
                        }
                    }
                    if count == 2 && out[1] < out[0] {
                        out.swap(0, 1);
                    }
                }
            }
        }
        (out, count)
    }

    /// Minimum and maximum of `n·p` over the segment.
    pub fn support(&self, normal: Vec2) -> (f64, f64) {
        let (t0, t1) = self.range();
        let (mut lo, mut hi) = {
            let a = normal.dot(self.point(t0));
            let b = normal.dot(self.point(t1));
            (a.min(b), a.max(b))
        };
        if let Segment::Arc { semi_y, semi_z, start_angle, end_angle, .. } = *self {
            let phi = (normal.z * semi_z).atan2(normal.y * semi_y);
            for cand in [phi, phi + PI] {
                let t = start_angle + (cand - start_angle).rem_euclid(2.0 * PI);
                if t <= end_angle {
                    let v = normal.dot(self.point(t));
                    lo = lo.min(v);
                    hi = hi.max(v);
                }
            }
        }
        (lo, hi)
    }

    /// Green's-theorem contribution of the sub-piece t ∈ [ta, tb] to the area moments.
    pub fn green(&self, ta: f64, tb: f64) -> AreaMoments {
        match *self {
            Segment::Line { .. } => line_green(self.point(ta), self.point(tb)),
            Segment::Arc { center, semi_y, semi_z, .. } => arc_green(center, semi_y, semi_z, ta, tb),
        }
    }

    /// Contribution of the whole segment.
    pub fn green_full(&self) -> AreaMoments {
        let (a, b) = self.range();
        self.green(a, b)
    }

    /// Mirror image about the z-axis (y → -y), reversed so that it stays counter-clockwise.
    pub fn mirrored(&self) -> Segment {
        match *self {
            Segment::Line { start, end } => Segment::Line { start: Vec2::new(-end.y, end.z), end: Vec2::new(-start.y, start.z) },
            Segment::Arc { center, semi_y, semi_z, start_angle, end_angle } => Segment::Arc {
                center: Vec2::new(-center.y, center.z),
                semi_y,
                semi_z,
                start_angle: PI - end_angle,
                end_angle: PI - start_angle,
            },
        }
    }

    pub fn translated(&self, by: Vec2) -> Segment {
        match *self {
            Segment::Line { start, end } => Segment::Line { start: start + by, end: end + by },
            Segment::Arc { center, semi_y, semi_z, start_angle, end_angle } => {
                Segment::Arc { center: center + by, semi_y, semi_z, start_angle, end_angle }
            }
        }
    }

    pub fn is_finite(&self) -> bool {
        match *self {
            Segment::Line { start, end } => start.is_finite() && end.is_finite(),
            Segment::Arc { center, semi_y, semi_z, start_angle, end_angle } => {
                center.is_finite() && semi_y.is_finite() && semi_z.is_finite() && start_angle.is_finite() && end_angle.is_finite()
            }
        }
    }
}

/// Exact Green's integrals along the straight line p0 → p1.
pub(crate) fn line_green(p0: Vec2, p1: Vec2) -> AreaMoments {
    let d = p1 - p0;
    let mut m = AreaMoments::default();
    for s in GAUSS2 {
        let p = p0 + d * s;
        let (y, z) = (p.y, p.z);
        m.area += 0.5 * y * d.z;
        m.first_y += 0.5 * 0.5 * y * y * d.z;
        m.first_z -= 0.5 * 0.5 * z * z * d.y;
        m.second_yy += 0.5 * y * y * y * d.z / 3.0;
        m.second_zz -= 0.5 * z * z * z * d.y / 3.0;
        m.second_yz += 0.5 * 0.5 * y * y * z * d.z;
    }
    m
}

/// Polynomial in (cos t, sin t): `coef[m][n]` multiplies cosᵐ t sinⁿ t; total degree ≤ 4.
type TrigPoly = [[f64; 5]; 5];

fn tp_mul(a: &TrigPoly, b: &TrigPoly) -> TrigPoly {
    let mut r = [[0.0; 5]; 5];
    for i in 0..5 {
        for j in 0..5 - i {
            if a[i][j] == 0.0 {
                continue;
            }
            for k in 0..5 - i - j {
                for l in 0..5 - i - j - k {
                    if b[k][l] != 0.0 {
                        r[i + k][j + l] += a[i][j] * b[k][l];
                    }
                }
            }
        }
    }
    r
}

fn tp_dot(a: &TrigPoly, table: &TrigPoly) -> f64 {
    let mut s = 0.0;
    for i in 0..5 {
        for j in 0..5 - i {
            s += a[i][j] * table[i][j];
        }
    }
    s
}

/// `J[m][n] = ∫_{t0}^{t1} cosᵐ t sinⁿ t dt` for m + n ≤ 4 (reduction formulas).
fn monomial_integrals(t0: f64, t1: f64) -> TrigPoly {
    let (s0, c0) = t0.sin_cos();
    let (s1, c1) = t1.sin_cos();
    let pw = |x: f64, k: usize| x.powi(k as i32);
    // bracket [cᵖ sᵠ] = value at t1 - value at t0
    let br = |p: usize, q: usize| pw(c1, p) * pw(s1, q) - pw(c0, p) * pw(s0, q);
    let mut j = [[0.0; 5]; 5];
    for m in 0..5 {
        // n = 0
        j[m][0] = match m {
            0 => t1 - t0,
            1 => s1 - s0,
            _ => (br(m - 1, 1) + (m as f64 - 1.0) * j[m - 2][0]) / m as f64,
        };
        if m <= 3 {
            j[m][1] = -br(m + 1, 0) / (m as f64 + 1.0);
        }
        let mut n = 2;
        while m + n <= 4 {
            j[m][n] = ((n as f64 - 1.0) * j[m][n - 2] - br(m + 1, n - 1)) / (m + n) as f64;
            n += 1;
        }
    }
    j
}

/// Exact Green's integrals along an elliptic arc.
fn arc_green(center: Vec2, a: f64, b: f64, t0: f64, t1: f64) -> AreaMoments {
    let mut y: TrigPoly = [[0.0; 5]; 5];
    y[0][0] = center.y;
    y[1][0] = a;
    let mut z: TrigPoly = [[0.0; 5]; 5];
    z[0][0] = center.z;
    z[0][1] = b;
    let mut dy: TrigPoly = [[0.0; 5]; 5];
    dy[0][1] = -a;
    let mut dz: TrigPoly = [[0.0; 5]; 5];
    dz[1][0] = b;
    let y2 = tp_mul(&y, &y);
    let z2 = tp_mul(&z, &z);
    let j = monomial_integrals(t0, t1);
    AreaMoments {
        area: tp_dot(&tp_mul(&y, &dz), &j),
        first_y: 0.5 * tp_dot(&tp_mul(&y2, &dz), &j),
        first_z: -0.5 * tp_dot(&tp_mul(&z2, &dy), &j),
        second_yy: tp_dot(&tp_mul(&tp_mul(&y2, &y), &dz), &j) / 3.0,
        second_zz: -tp_dot(&tp_mul(&tp_mul(&z2, &z), &dy), &j) / 3.0,
        second_yz: 0.5 * tp_dot(&tp_mul(&tp_mul(&y2, &z), &dz), &j),
    }
}
