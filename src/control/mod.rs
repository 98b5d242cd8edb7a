//! Control layer: controllers that act on the vehicle through its inputs, e.g.
//! the wheel-slip ABS of [`abs`]. Depends on nothing above it; the FMI wrappers live in
//! `crate::fmi`.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

pub mod abs;
pub mod rig;
