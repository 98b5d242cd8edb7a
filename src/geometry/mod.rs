//! Tank cross-sections and their exact half-plane clipping (thesis ch. 2).
//!
//! Every cross-section is a closed, convex, counter-clockwise chain of [`Segment`]s (straight
//! lines and elliptic/circular arcs) in the roll plane of the tank frame: `y` lateral (ISO 8855,
//! positive left), `z` up. A liquid free surface is a [`HalfPlane`]; the wetted region is the
//! intersection of the section with it. Its area and its first and second area moments are
//! computed exactly (closed-form Green's-theorem line integrals along each boundary piece and
//! the chord), for any surface orientation: no case table (the thesis' Table 2.1) is needed.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

mod error;
mod moments;
mod section;
mod segment;
mod vec2;

pub use error::GeometryError;
pub use moments::{AreaMoments, ThirdMoments};
pub use section::{Clip, HalfPlane, Section, SurfaceSearchStart};
pub use segment::Segment;
pub use vec2::Vec2;

pub mod catalog;
pub mod custom;
pub mod eight_arc;
pub mod reconstruct;
pub mod shapes;
