//! A point or vector in the roll plane: `y` lateral (positive left), `z` up.
#![forbid(unsafe_code)]
use serde::{Deserialize, Serialize};
use std::ops::{Add, Mul, Neg, Sub};

#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct Vec2 {
    pub y: f64,
    pub z: f64,
}

impl Vec2 {
    pub const fn new(y: f64, z: f64) -> Self {
        Self { y, z }
    }
    pub fn dot(self, o: Vec2) -> f64 {
        self.y * o.y + self.z * o.z
    }
    /// z-component of the 3-D cross product (self × o).
    pub fn cross(self, o: Vec2) -> f64 {
        self.y * o.z - self.z * o.y
    }
    pub fn norm(self) -> f64 {
        self.y.hypot(self.z)
    }
    pub fn is_finite(self) -> bool {
        self.y.is_finite() && self.z.is_finite()
    }
    /// Unit vector at angle `a` from +y towards +z.
    pub fn from_angle(a: f64) -> Self {
        Self::new(a.cos(), a.sin())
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
