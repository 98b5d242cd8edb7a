//! Area and first/second area moments of a plane region, about the tank-frame origin.
#![forbid(unsafe_code)]
#![deny(missing_docs)]
use super::Vec2;
use serde::{Deserialize, Serialize};
use std::ops::{Add, AddAssign, Mul, Sub};

/// `area = ∫dA`, `first_y = ∫y dA`, `first_z = ∫z dA`, `second_yy = ∫y² dA`,
/// `second_zz = ∫z² dA`, `second_yz = ∫yz dA`, all over the region, about the origin.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct AreaMoments {
    /// ∫dA, m².
    pub area: f64,
    /// ∫y dA, m³.
    pub first_y: f64,
    /// ∫z dA, m³.
    pub first_z: f64,
    /// ∫y² dA, m⁴.
    pub second_yy: f64,
    /// ∫z² dA, m⁴.
    pub second_zz: f64,
    /// ∫yz dA, m⁴.
    pub second_yz: f64,
}

impl AreaMoments {
    /// Centroid (y, z); `None` for an empty region.
    pub fn centroid(&self) -> Option<Vec2> {
        (self.area > 0.0).then(|| Vec2::new(self.first_y / self.area, self.first_z / self.area))
    }
    /// Second moments about the centroid: (∫(y-ȳ)² dA, ∫(z-z̄)² dA, ∫(y-ȳ)(z-z̄) dA).
    pub fn central_second(&self) -> (f64, f64, f64) {
        match self.centroid() {
            None => (0.0, 0.0, 0.0),
            Some(c) => (
                self.second_yy - self.area * c.y * c.y,
                self.second_zz - self.area * c.z * c.z,
                self.second_yz - self.area * c.y * c.z,
            ),
        }
    }
}

impl Add for AreaMoments {
    type Output = AreaMoments;
    fn add(self, o: AreaMoments) -> AreaMoments {
        AreaMoments {
            area: self.area + o.area,
            first_y: self.first_y + o.first_y,
            first_z: self.first_z + o.first_z,
            second_yy: self.second_yy + o.second_yy,
            second_zz: self.second_zz + o.second_zz,
            second_yz: self.second_yz + o.second_yz,
        }
    }
}
impl AddAssign for AreaMoments {
    fn add_assign(&mut self, o: AreaMoments) {
        *self = *self + o;
    }
}
impl Sub for AreaMoments {
    type Output = AreaMoments;
    fn sub(self, o: AreaMoments) -> AreaMoments {
        self + o * -1.0
    }
}
impl Mul<f64> for AreaMoments {
    type Output = AreaMoments;
    fn mul(self, s: f64) -> AreaMoments {
        AreaMoments {
            area: self.area * s,
            first_y: self.first_y * s,
            first_z: self.first_z * s,
            second_yy: self.second_yy * s,
            second_zz: self.second_zz * s,
            second_yz: self.second_yz * s,
        }
    }
}

/// Third area moments about the tank-frame origin: `yyy = ∫y³ dA`, `yyz = ∫y²z dA`,
/// `yzz = ∫yz² dA`, `zzz = ∫z³ dA`. They give the exact antiderivatives (in the surface
/// offset) of the second moments, which the 3-D load shift integrates along the tank.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
pub struct ThirdMoments {
    /// ∫y³ dA, m⁵.
    pub yyy: f64,
    /// ∫y²z dA, m⁵.
    pub yyz: f64,
    /// ∫yz² dA, m⁵.
    pub yzz: f64,
    /// ∫z³ dA, m⁵.
    pub zzz: f64,
}

impl Add for ThirdMoments {
    type Output = ThirdMoments;
    fn add(self, o: ThirdMoments) -> ThirdMoments {
        ThirdMoments { yyy: self.yyy + o.yyy, yyz: self.yyz + o.yyz, yzz: self.yzz + o.yzz, zzz: self.zzz + o.zzz }
    }
}
impl AddAssign for ThirdMoments {
    fn add_assign(&mut self, o: ThirdMoments) {
        *self = *self + o;
    }
}
