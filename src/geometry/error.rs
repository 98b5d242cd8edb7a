//! Typed geometry errors; each names the offending value.
#![forbid(unsafe_code)]
use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum GeometryError {
    #[error("non-finite number in {what}: {value}")]
    NonFinite { what: &'static str, value: f64 },
    #[error("section boundary is empty or has fewer than {min} segments (got {got})")]
    TooFewSegments { min: usize, got: usize },
    #[error("section does not close: segment {index} ends at ({end_y:.6}, {end_z:.6}) but segment {next} starts at ({start_y:.6}, {start_z:.6}), gap {gap:.3e} m")]
    NotClosed { index: usize, next: usize, end_y: f64, end_z: f64, start_y: f64, start_z: f64, gap: f64 },
    #[error("section is not tangent-continuous at the joint after segment {index}: kink {kink_deg:.4} deg")]
    NotTangent { index: usize, kink_deg: f64 },
    #[error("arc angles sum to {sum:.9} rad, not pi (difference {diff:.3e})")]
    ArcAnglesDoNotSumToPi { sum: f64, diff: f64 },
    #[error("section is not convex: boundary turns clockwise by {turn_deg:.4} deg at segment {index}")]
    NotConvex { index: usize, turn_deg: f64 },
    #[error("section boundary is not counter-clockwise or encloses no area (signed area {area:.6e} m2)")]
    NotCounterClockwise { area: f64 },
    #[error("polygon edges {first} and {second} intersect: the polygon is self-intersecting")]
    SelfIntersecting { first: usize, second: usize },
    #[error("invalid {what}: {value} ({reason})")]
    InvalidParameter { what: &'static str, value: f64, reason: &'static str },
    #[error("target area {target:.9e} m2 is outside [0, {total:.9e}] m2")]
    AreaOutOfRange { target: f64, total: f64 },
    #[error("free-surface direction is degenerate: normal ({ny}, {nz})")]
    DegenerateNormal { ny: f64, nz: f64 },
    #[error("unknown section name {name:?}; known: {known}")]
    UnknownSection { name: String, known: String },
    #[error("cannot read section file {path}: {reason}")]
    File { path: String, reason: String },
    #[error("section reconstruction for {name} failed: {reason}")]
    Reconstruction { name: String, reason: String },
}
