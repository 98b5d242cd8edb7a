//! Conventional tank cross-sections of thesis section 2.2 (Figure 2.1), lowest point at the
//! origin, symmetric about the z-axis.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::{GeometryError, Section, Segment, Vec2};
use std::f64::consts::PI;

fn positive(what: &'static str, v: f64) -> Result<f64, GeometryError> {
    if !v.is_finite() {
        return Err(GeometryError::NonFinite { what, value: v });
    }
    if !(v > 0.0) {
        return Err(GeometryError::InvalidParameter { what, value: v, reason: "must be > 0" });
    }
    Ok(v)
}

/// Exact circle of `radius` (m): one arc about (0, radius).
pub fn circle(radius: f64) -> Result<Section, GeometryError> {
    let r = positive("circle radius", radius)?;
    Section::from_segments(vec![Segment::circular_arc(Vec2::new(0.0, r), r, -PI / 2.0, 2.0 * PI)], true)
}

/// True ellipse of overall `width` (H1) and `height` (H2), m.
pub fn ellipse(width: f64, height: f64) -> Result<Section, GeometryError> {
    let a = 0.5 * positive("ellipse width", width)?;
    let b = 0.5 * positive("ellipse height", height)?;
    Section::from_segments(
        vec![Segment::Arc { center: Vec2::new(0.0, b), semi_y: a, semi_z: b, start_angle: -PI / 2.0, end_angle: 1.5 * PI }],
        true,
    )
}

/// Rounded rectangle ("modified square") of overall `width` x `height` with quarter-circle
/// corners of `blend_radius` (m), 2 r <= min(width, height).
pub fn rounded_rectangle(width: f64, height: f64, blend_radius: f64) -> Result<Section, GeometryError> {
    let w = positive("rectangle width", width)?;
    let h = positive("rectangle height", height)?;
    let r = positive("blend radius", blend_radius)?;
    if 2.0 * r > w.min(h) {
        return Err(GeometryError::InvalidParameter { what: "blend radius", value: r, reason: "must be <= half the smaller of width and height" });
    }
    let (hw, top) = (0.5 * w, h);
    let mut segs = Vec::with_capacity(8);
    let corners = [
        (Vec2::new(hw - r, r), -PI / 2.0),      // bottom right
        (Vec2::new(hw - r, top - r), 0.0),      // top right
        (Vec2::new(-hw + r, top - r), PI / 2.0), // top left
        (Vec2::new(-hw + r, r), PI),            // bottom left
    ];
    for k in 0..4 {
        let (c, start) = corners[k];
        let arc = Segment::circular_arc(c, r, start, PI / 2.0);
        let (next_c, next_start) = corners[(k + 1) % 4];
        let next_arc = Segment::circular_arc(next_c, r, next_start, PI / 2.0);
        segs.push(arc);
        // Straight side to the next corner (omitted when its length is zero).
        if (next_arc.start() - arc.end()).norm() > 0.0 {
            segs.push(Segment::Line { start: arc.end(), end: next_arc.start() });
        }
    }
    // Start the chain at the bottom side's right end so the lowest point is on a whole segment.
    segs.rotate_right(1);
    Section::from_segments(segs, true)
}
