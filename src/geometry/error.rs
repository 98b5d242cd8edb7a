//! Typed geometry errors; each names the offending value.
#![forbid(unsafe_code)]
#![deny(missing_docs)]
use thiserror::Error;

/// A geometry input or result that is invalid; each variant names the offending value.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum GeometryError {
    /// A NaN or infinite input.
    #[error("non-finite number in {what}: {value}")]
    NonFinite {
        /// Which input.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// Too few boundary segments to close a section.
    #[error("section boundary is empty or has fewer than {min} segments (got {got})")]
    TooFewSegments {
        /// Segments needed.
        min: usize,
        /// Segments given.
        got: usize,
    },
    /// Consecutive segments do not meet.
    #[error("section does not close: segment {index} ends at ({end_y:.6}, {end_z:.6}) but segment {next} starts at ({start_y:.6}, {start_z:.6}), gap {gap:.3e} m")]
    NotClosed {
        /// Index of the segment whose end is off.
        index: usize,
        /// Index of the following segment.
        next: usize,
        /// End point y of segment `index`, m.
        end_y: f64,
        /// End point z of segment `index`, m.
        end_z: f64,
        /// Start point y of segment `next`, m.
        start_y: f64,
        /// Start point z of segment `next`, m.
        start_z: f64,
        /// Distance between the two points, m.
        gap: f64,
    },
    /// The boundary has a kink where tangent continuity is required.
    #[error("section is not tangent-continuous at the joint after segment {index}: kink {kink_deg:.4} deg")]
    NotTangent {
        /// Segment before the joint.
        index: usize,
        /// Tangent change at the joint, degrees.
        kink_deg: f64,
    },
    /// The eight-arc half-angles do not sum to pi (thesis eq. 2.2).
    #[error("arc angles sum to {sum:.9} rad, not pi (difference {diff:.3e})")]
    ArcAnglesDoNotSumToPi {
        /// Sum of the angles, rad.
        sum: f64,
        /// `sum - pi`, rad.
        diff: f64,
    },
    /// The boundary turns clockwise somewhere.
    #[error("section is not convex: boundary turns clockwise by {turn_deg:.4} deg at segment {index}")]
    NotConvex {
        /// Segment where it turns.
        index: usize,
        /// Clockwise turn, degrees.
        turn_deg: f64,
    },
    /// The boundary runs clockwise or encloses nothing.
    #[error("section boundary is not counter-clockwise or encloses no area (signed area {area:.6e} m2)")]
    NotCounterClockwise {
        /// Signed enclosed area, m².
        area: f64,
    },
    /// Two polygon edges cross.
    #[error("polygon edges {first} and {second} intersect: the polygon is self-intersecting")]
    SelfIntersecting {
        /// Index of one edge.
        first: usize,
        /// Index of the other edge.
        second: usize,
    },
    /// A parameter outside its valid range.
    #[error("invalid {what}: {value} ({reason})")]
    InvalidParameter {
        /// Which parameter.
        what: &'static str,
        /// The value given.
        value: f64,
        /// Why it is invalid.
        reason: &'static str,
    },
    /// A wetted-area target outside the section's area.
    #[error("target area {target:.9e} m2 is outside [0, {total:.9e}] m2")]
    AreaOutOfRange {
        /// Requested area, m².
        target: f64,
        /// Section area, m².
        total: f64,
    },
    /// A free-surface normal of (near) zero length.
    #[error("free-surface direction is degenerate: normal ({ny}, {nz})")]
    DegenerateNormal {
        /// Normal y component.
        ny: f64,
        /// Normal z component.
        nz: f64,
    },
    /// A section name not in the catalog.
    #[error("unknown section name {name:?}; known: {known}")]
    UnknownSection {
        /// The name given.
        name: String,
        /// The known names, comma-separated.
        known: String,
    },
    /// A section file that cannot be read or parsed.
    #[error("cannot read section file {path}: {reason}")]
    File {
        /// The file.
        path: String,
        /// The I/O or parse error.
        reason: String,
    },
    /// A catalog shape whose eight-arc reconstruction failed.
    #[error("section reconstruction for {name} failed: {reason}")]
    Reconstruction {
        /// Catalog name of the shape.
        name: String,
        /// Why the reconstruction failed.
        reason: String,
    },
}
