//! A point or vector in the roll plane: `y` lateral (positive left), `z` up.
#![forbid(unsafe_code)]
#![deny(missing_docs)]
use serde::{Deserialize, Serialize};
use std::ops::{Add, Mul, Neg, Sub};

/// A point or vector (y, z) in the roll plane, m.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Vec2 {
    /// Lateral coordinate, positive left, m.
    pub y: f64,
    /// Vertical coordinate, positive up, m.
    pub z: f64,
}

impl Vec2 {
    /// The vector (y, z).
    pub const fn new(y: f64, z: f64) -> Self {
        Self { y, z }
    }
    /// Dot product.
    pub fn dot(self, o: Vec2) -> f64 {
        self.y * o.y + self.z * o.z
    }
    /// z-component of the 3-D cross product (self × o).
    pub fn cross(self, o: Vec2) -> f64 {
        self.y * o.z - self.z * o.y
    }
    /// Euclidean length.
    pub fn norm(self) -> f64 {
        self.y.hypot(self.z)
    }
    /// True if both components are finite.
    pub fn is_finite(self) -> bool {
        self.y.is_finite() && self.z.is_finite()
    }
}

impl Add for Vec2 {
    type Output = Vec2;
    fn add(self, o: Vec2) -> Vec2 {
        Vec2::new(self.y + o.y, self.z + o.z)
    }
}
impl Sub for Vec2 {
    type Output = Vec2;
    fn sub(self, o: Vec2) -> Vec2 {
        Vec2::new(self.y - o.y, self.z - o.z)
    }
}
impl Mul<f64> for Vec2 {
    type Output = Vec2;
    fn mul(self, s: f64) -> Vec2 {
        Vec2::new(self.y * s, self.z * s)
    }
}
impl Neg for Vec2 {
    type Output = Vec2;
    fn neg(self) -> Vec2 {
        Vec2::new(-self.y, -self.z)
    }
}
