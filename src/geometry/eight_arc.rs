//! The generic 8-arc tank cross-section (thesis section 2.3, eqs 2.4-2.13).
//!
//! Eight circular arcs, symmetric about the vertical centre line (the z-axis). Arcs 1 (bottom)
//! and 5 (top) straddle the centre line; arcs 2, 3, 4 lie on the +y side and arcs 8, 7, 6 are
//! their mirror images on the -y side. (The thesis draws arcs 2-4 on the right of its figure;
//! the section is symmetric, so which side is called which does not matter.) The origin is
//! the middle of arc 1, the lowest point (Figure 2.4).
//!
//! Parametrisation used here: `radii = [R1..R5]` (m), `angles = [a1..a5]` (rad) where a1 and
//! a5 are the HALF angles of arcs 1 and 5 (the part on the +y side) and a2..a4 the whole
//! angles of arcs 2-4, so the perimeter is `2 Σ R_i a_i` (eq. 2.11) and closure requires
//! `a1 + .. + a5 = π` (eq. 2.9). Walking the +y half from the origin, the tangent direction
//! (angle from +y towards +z) after arc i is `θ_i = a1 + .. + a_i`; arc i is traversed with
//! centre `P_{i-1} + R_i (-sin θ_{i-1}, cos θ_{i-1})`, which makes consecutive arcs tangent
//! and reproduces the joint points of eq. 2.5 and the centres of eq. 2.6.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::{AreaMoments, GeometryError, Section, Segment, Vec2};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Cross-section area of the MC306 tank, m² (thesis section 2.3.1/2.5, the design constraint
/// imposed on every generic section; reference/README.md).
pub const MC306_AREA: f64 = 3.2586;

/// Tolerance on `|a1+..+a5 - π|`, rad.
pub(crate) const ANGLE_SUM_TOLERANCE: f64 = 1e-9;
/// Tolerance on the lateral position of the end of arc 5 (it must end on the centre line), m.
pub(crate) const CENTRE_LINE_TOLERANCE: f64 = 1e-9;
/// Arcs 2-4 (and their mirrors) below this angle, rad, are left out of the section.
const NEGLIGIBLE_ARC_ANGLE: f64 = 1e-12;

/// Radii and arc angles of the generic section.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EightArcParams {
    /// R1..R5, m (R1 bottom, R5 top; arcs 6-8 mirror 4-2).
    pub radii: [f64; 5],
    /// a1..a5, rad (a1, a5: half angles of the bottom and top arcs on the +y side).
    pub angles: [f64; 5],
}

/// Characteristic points of the +y half (eqs 2.5-2.6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct CharacteristicPoints {
    /// Joint points P0..P5: P0 = origin, P_i = end of arc i (P5 = top of arc 5, on the
    /// centre line when the section closes), eq. 2.5.
    pub joints: [Vec2; 6],
    /// Arc centres (Y_ci, Z_ci), eq. 2.6.
    pub(crate) centres: [Vec2; 5],
    /// Tangent direction after arc i, θ_i = a1 + .. + a_i (θ_0 = 0), rad.
    pub(crate) tangent_angles: [f64; 6],
}

/// The characteristic parameters of section 2.3.2, computed from the +y half in closed form.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Characteristics {
    /// Overall width H1 = 2 Y_max (eq. 2.10), m.
    pub width: f64,
    /// Overall height H2 = Z_c5 + R5, m.
    pub height: f64,
    /// Perimeter L_p = 2 Σ R_i a_i (eq. 2.11), m.
    pub perimeter: f64,
    /// Cross-section area A_c (eq. 2.12), m², = 2 × the +y half (exact when the section closes).
    pub area: f64,
    /// Cross-section c.g. height Z_cg (eq. 2.12), m.
    pub cg_height: f64,
    /// Lateral position of the end of arc 5 (0 when the section closes), m.
    pub closure_gap: f64,
    /// a1 + .. + a5 - π, rad (0 when the section closes).
    pub angle_sum_error: f64,
}

impl EightArcParams {
    /// Parameters from the five radii R1..R5 (m) and half-angles a1..a5 (rad).
    pub fn new(radii: [f64; 5], angles: [f64; 5]) -> Self {
        Self { radii, angles }
    }

    /// Check finiteness, R_i > 0, a_i >= 0.
    pub(crate) fn validate_values(&self) -> Result<(), GeometryError> {
        const RN: [&str; 5] = ["R1", "R2", "R3", "R4", "R5"];
        const AN: [&str; 5] = ["a1", "a2", "a3", "a4", "a5"];
        for i in 0..5 {
            if !self.radii[i].is_finite() {
                return Err(GeometryError::NonFinite { what: RN[i], value: self.radii[i] });
            }
            if !self.angles[i].is_finite() {
                return Err(GeometryError::NonFinite { what: AN[i], value: self.angles[i] });
            }
            if !(self.radii[i] > 0.0) {
                return Err(GeometryError::InvalidParameter { what: RN[i], value: self.radii[i], reason: "arc radius must be > 0" });
            }
            if !(self.angles[i] >= 0.0) {
                return Err(GeometryError::InvalidParameter { what: AN[i], value: self.angles[i], reason: "arc angle must be >= 0" });
            }
        }
        Ok(())
    }

    /// Joint points, centres and tangent angles of the +y half (eqs 2.5-2.6), by walking the
    /// arcs from the origin (no closure assumed).
    pub fn characteristic_points(&self) -> CharacteristicPoints {
        let mut joints = [Vec2::default(); 6];
        let mut centres = [Vec2::default(); 5];
        let mut theta = [0.0f64; 6];
        for i in 0..5 {
            let (s0, c0) = theta[i].sin_cos();
            let r = self.radii[i];
            centres[i] = joints[i] + Vec2::new(-r * s0, r * c0);
            theta[i + 1] = theta[i] + self.angles[i];
            let (s1, c1) = theta[i + 1].sin_cos();
            joints[i + 1] = centres[i] + Vec2::new(r * s1, -r * c1);
        }
        CharacteristicPoints { joints, centres, tangent_angles: theta }
    }

    /// The five arcs of the +y half: arc 1 from the origin (its right half), arcs 2-4, and the
    /// right half of arc 5, as CCW segments (zero-angle arcs are skipped).
    pub(crate) fn half_segments(&self) -> Vec<Segment> {
        let cp = self.characteristic_points();
        (0..5)
            .filter(|&i| self.angles[i] > 0.0)
            .map(|i| Segment::circular_arc(cp.centres[i], self.radii[i], cp.tangent_angles[i] - PI / 2.0, self.angles[i]))
            .collect()
    }

    /// Closed-form characteristic parameters (section 2.3.2) from the +y half.
    pub fn characteristics(&self) -> Characteristics {
        let cp = self.characteristic_points();
        let theta = cp.tangent_angles;
        // Y_max (eq. 2.10): on the arc whose tangent turns through the vertical (θ = π/2).
        let mut y_max = cp.joints.iter().fold(f64::NEG_INFINITY, |m, p| m.max(p.y));
        for i in 0..5 {
            if theta[i] <= PI / 2.0 && theta[i + 1] >= PI / 2.0 {
                y_max = y_max.max(cp.centres[i].y + self.radii[i]);
            }
        }
        let half = self.half_segments().iter().fold(AreaMoments::default(), |acc, s| acc + s.green_full());
        // The closing chord along the centre line (y = 0) adds nothing to ∮ y dz and ∮ z² dy.
        let area = 2.0 * half.area;
        let first_z = 2.0 * half.first_z;
        Characteristics {
            width: 2.0 * y_max,
            height: cp.joints[5].z,
            perimeter: 2.0 * (0..5).map(|i| self.radii[i] * self.angles[i]).sum::<f64>(),
            area,
            cg_height: if area > 0.0 { first_z / area } else { f64::NAN },
            closure_gap: cp.joints[5].y,
            angle_sum_error: self.angles.iter().sum::<f64>() - PI,
        }
    }

    /// The closed, tangent-continuous 8-arc section. Refuses input that does not close:
    /// `a1+..+a5 ≠ π` (eq. 2.9) or arc 5 not ending on the centre line.
    pub fn section(&self) -> Result<Section, GeometryError> {
        self.validate_values()?;
        let sum: f64 = self.angles.iter().sum();
        if (sum - PI).abs() > ANGLE_SUM_TOLERANCE {
            return Err(GeometryError::ArcAnglesDoNotSumToPi { sum, diff: sum - PI });
        }
        if !(self.angles[0] > 0.0 && self.angles[4] > 0.0) {
            let (what, value) = if self.angles[0] > 0.0 { ("a5", self.angles[4]) } else { ("a1", self.angles[0]) };
            return Err(GeometryError::InvalidParameter { what, value, reason: "bottom and top arcs need a positive angle" });
        }
        let cp = self.characteristic_points();
        let end = cp.joints[5];
        if end.y.abs() > CENTRE_LINE_TOLERANCE {
            return Err(GeometryError::NotClosed { index: 4, next: 5, end_y: end.y, end_z: end.z, start_y: 0.0, start_z: end.z, gap: end.y.abs() });
        }
        let r = self.radii;
        let a = self.angles;
        let mut segs = Vec::with_capacity(8);
        // Arc 1, whole (both halves), centre (0, R1).
        segs.push(Segment::circular_arc(Vec2::new(0.0, r[0]), r[0], -PI / 2.0 - a[0], 2.0 * a[0]));
        let right: Vec<Segment> = (1..4)
            // an arc below 1e-12 rad (COBYLA ends on the bound a = 0 at 4e-27) is left out: it
            // adds nothing, and its end - start can round to a zero sweep, which a Section refuses
            .filter(|&i| a[i] > NEGLIGIBLE_ARC_ANGLE)
            .map(|i| Segment::circular_arc(cp.centres[i], r[i], cp.tangent_angles[i] - PI / 2.0, a[i]))
            .collect();
        segs.extend(right.iter().copied());
        // Arc 5, whole, centred on the centre line (its centre's y equals end.y - 0 within tolerance).
        segs.push(Segment::circular_arc(Vec2::new(0.0, cp.centres[4].z), r[4], PI / 2.0 - a[4], 2.0 * a[4]));
        // Arcs 6, 7, 8: mirror images of 4, 3, 2.
        segs.extend(right.iter().rev().map(|s| s.mirrored()));
        Section::from_segments(segs, true)
    }

    /// Thesis section 2.3.1 design vector (R1, a1, R2, R3, R4, R5, a5) with the cross-section
    /// area fixed at the MC306 value [`MC306_AREA`]; the remaining angles a2, a4 (and
    /// a3 = π - a1 - a2 - a4 - a5, eq. 2.9) are solved from closure (arc 5 ends on the centre
    /// line, eqs 2.7-2.8) and the area constraint. See [`Self::from_design_vector_with_area`].
    pub fn from_design_vector(r1: f64, a1: f64, r2: f64, r3: f64, r4: f64, r5: f64, a5: f64) -> Result<Self, GeometryError> {
        Self::from_design_vector_with_area(r1, a1, r2, r3, r4, r5, a5, MC306_AREA)
    }

    /// As [`Self::from_design_vector`] with a chosen cross-section area (m²). Multi-start
    /// Newton on (a2, a4); among converged solutions with all angles positive the one with the
    /// smallest |a2 - a4| (the most regular shape) is returned. Errors name the inputs.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn from_design_vector_with_area(r1: f64, a1: f64, r2: f64, r3: f64, r4: f64, r5: f64, a5: f64, area: f64) -> Result<Self, GeometryError> {
        let probe = EightArcParams::new([r1, r2, r3, r4, r5], [a1, 0.0, 0.0, 0.0, a5]);
        probe.validate_values()?;
        if !area.is_finite() {
            return Err(GeometryError::NonFinite { what: "design area", value: area });
        }
        if !(area > 0.0) {
            return Err(GeometryError::InvalidParameter { what: "design area", value: area, reason: "must be > 0" });
        }
        let free = PI - a1 - a5;
        if !(free > 0.0) {
            return Err(GeometryError::InvalidParameter { what: "a1 + a5 (rad)", value: a1 + a5, reason: "must be < pi" });
        }
        let build = |a2: f64, a4: f64| EightArcParams::new([r1, r2, r3, r4, r5], [a1, a2, free - a2 - a4, a4, a5]);
        let resid = |x: [f64; 2]| {
            let c = build(x[0], x[1]).characteristics();
            [c.closure_gap, c.area - area]
        };
        let mut best: Option<(f64, [f64; 2])> = None;
        let n = 12;
        for i in 0..n {
            for j in 0..n {
                let mut x = [free * (i as f64 + 0.5) / (n as f64 + 1.0), free * (j as f64 + 0.5) / (n as f64 + 1.0)];
                if x[0] + x[1] >= free {
                    continue;
                }
                let mut ok = false;
                for _ in 0..60 {
                    let f = resid(x);
                    if f[0].abs() < 1e-13 && f[1].abs() < 1e-12 {
                        ok = true;
                        break;
                    }
                    let h = 1e-7;
                    let fa = resid([x[0] + h, x[1]]);
                    let fb = resid([x[0], x[1] + h]);
                    let j11 = (fa[0] - f[0]) / h;
                    let j21 = (fa[1] - f[1]) / h;
                    let j12 = (fb[0] - f[0]) / h;
                    let j22 = (fb[1] - f[1]) / h;
                    let det = j11 * j22 - j12 * j21;
                    if !(det.abs() > 1e-300) {
                        break;
                    }
                    let dx = [(f[0] * j22 - f[1] * j12) / det, (j11 * f[1] - j21 * f[0]) / det];
                    // Damped step that keeps all angles positive.
                    let mut t = 1.0;
                    loop {
                        let y = [x[0] - t * dx[0], x[1] - t * dx[1]];
                        if y[0] > 0.0 && y[1] > 0.0 && y[0] + y[1] < free {
                            x = y;
                            break;
                        }
                        t *= 0.5;
                        if t < 1e-6 {
                            break;
                        }
                    }
                    if t < 1e-6 {
                        break;
                    }
                }
                if ok {
                    let score = (x[0] - x[1]).abs();
                    if best.map_or(true, |(s, _)| score < s) {
                        best = Some((score, x));
                    }
                }
            }
        }
        match best {
            Some((_, x)) => {
                let p = build(x[0], x[1]);
                p.section()?;
                Ok(p)
            }
            None => Err(GeometryError::Reconstruction {
                name: format!("design vector R1={r1} a1={a1} R2={r2} R3={r3} R4={r4} R5={r5} a5={a5}"),
                reason: format!("no closing section with area {area} m2 and positive angles"),
            }),
        }
    }
}
