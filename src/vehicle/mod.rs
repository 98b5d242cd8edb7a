//! Vehicle layer: tires, brakes (and, from other work, bodies and suspension) of the
//! tractor-semitrailer. Sign conventions are ISO 8855 (x forward, y left, z up) unless a
//! variable's doc says otherwise.
#![forbid(unsafe_code)]

pub mod brake;
pub mod tire;
