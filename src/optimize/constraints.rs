//! Limit constraints of thesis section 2.5.2 (and the perimeter limit of 2.6.2).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::OptimizeError;
use crate::geometry::eight_arc::{EightArcParams, MC306_AREA};
use crate::geometry::Section;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// Design limits. Defaults are the thesis values (section 2.5.2 a-d) without the optional
/// perimeter and c.g. limits.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DesignLimits {
    /// Required cross-section area A_c, m² (2.5.2 a: the MC306 area, 3.2586).
    pub area: f64,
    /// Overall height limit H2, m (2.5.2 b: the MC307 circle diameter, 2.03).
    pub max_height: f64,
    /// Overall width limit H1, m (2.5.2 c: the MC306 width, 2.44).
    pub max_width: f64,
    /// Smallest arc radius, m (2.5.2 d: the MC306 blend radius, 0.39).
    pub min_radius: f64,
    /// Largest radii R1..R5, m. Not stated in the thesis; inferred from its printed optima,
    /// which stop at R1 = 25.00 and R3 = 50.00 (Table 2.2). Default [25, 50, 50, 50, 50].
    pub max_radius: [f64; 5],
    /// Perimeter limit L_p, m (section 2.6.2: the MC306 perimeter 6.63), if imposed.
    pub max_perimeter: Option<f64>,
    /// Cross-section c.g. height limit Z_cg0, m (eqs 2.20, 2.21), if imposed.
    pub max_cg_height: Option<f64>,
}

impl Default for DesignLimits {
    fn default() -> Self {
        Self {
            area: MC306_AREA,
            max_height: 2.03,
            max_width: 2.44,
            min_radius: 0.39,
            max_radius: [25.0, 50.0, 50.0, 50.0, 50.0],
            max_perimeter: None,
            max_cg_height: None,
        }
    }
}

/// Equality or one-sided limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum ConstraintKind {
    /// value = limit
    Equality,
    /// value <= limit
    Upper,
    /// value >= limit
    Lower,
}

/// One constraint evaluated on a shape.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ConstraintValue {
    /// Constraint name (as in section 2.5.2).
    pub name: String,
    /// Equality or one-sided.
    pub kind: ConstraintKind,
    /// Value of the constrained quantity.
    pub value: f64,
    pub(crate) limit: f64,
    /// Amount by which the constraint is violated (0 when satisfied), in the value's unit.
    pub(crate) violation: f64,
}

impl ConstraintValue {
    fn new(name: impl Into<String>, kind: ConstraintKind, value: f64, limit: f64) -> Self {
        let violation = match kind {
            ConstraintKind::Equality => (value - limit).abs(),
            ConstraintKind::Upper => (value - limit).max(0.0),
            ConstraintKind::Lower => (limit - value).max(0.0),
        };
        let violation = if violation.is_nan() { f64::INFINITY } else { violation };
        Self { name: name.into(), kind, value, limit, violation }
    }
}

/// Default tolerance for "satisfied": 1e-6 m (or m²), far below the tables' 0.01 m rounding.
pub const FEASIBILITY_TOLERANCE: f64 = 1e-6;

/// Largest violation and the constraint's name.
pub fn worst(values: &[ConstraintValue]) -> (f64, String) {
    values.iter().fold((0.0, String::from("none")), |acc, c| if c.violation > acc.0 { (c.violation, c.name.clone()) } else { acc })
}

/// True when every constraint holds within `tol`.
pub fn all_satisfied(values: &[ConstraintValue], tol: f64) -> bool {
    values.iter().all(|c| c.violation <= tol)
}

impl DesignLimits {
    /// Reject a constraint set that no convex section can satisfy (typed error naming the value).
    /// Necessary conditions: the isoperimetric bound L_p >= 2√(πA); the largest section inside
    /// H1 × H2 with every radius >= R_min is the rounded rectangle of area H1 H2 − (4 − π) R_min²;
    /// R_min <= min(H1, H2)/2; and the c.g. of any section of width <= H1 is at least A/(2 H1)
    /// high (a rectangle; rounding its corners only raises it).
    pub fn check(&self) -> Result<(), OptimizeError> {
        let pos = |what: &'static str, v: f64| {
            if v.is_finite() && v > 0.0 {
                Ok(())
            } else {
                Err(OptimizeError::InvalidParameter { what, value: v, reason: "must be finite and > 0" })
            }
        };
        pos("area (m2)", self.area)?;
        pos("maximum height (m)", self.max_height)?;
        pos("maximum width (m)", self.max_width)?;
        pos("minimum radius (m)", self.min_radius)?;
        for r in self.max_radius {
            pos("maximum radius (m)", r)?;
            if r < self.min_radius {
                return Err(OptimizeError::InfeasibleConstraints { constraint: "maximum radius (m)", value: r, reason: format!("below the minimum radius {}", self.min_radius) });
            }
        }
        if let Some(p) = self.max_perimeter {
            pos("maximum perimeter (m)", p)?;
            let bound = 2.0 * (PI * self.area).sqrt();
            if p < bound {
                return Err(OptimizeError::InfeasibleConstraints { constraint: "maximum perimeter (m)", value: p, reason: format!("below {bound:.4} m, the perimeter of the circle of area {} m2", self.area) });
            }
        }
        let half = 0.5 * self.max_width.min(self.max_height);
        if self.min_radius > half {
            return Err(OptimizeError::InfeasibleConstraints { constraint: "minimum radius (m)", value: self.min_radius, reason: format!("larger than half the smaller of the width and height limits ({half:.4} m)") });
        }
        let box_area = self.max_width * self.max_height - (4.0 - PI) * self.min_radius * self.min_radius;
        if self.area > box_area {
            return Err(OptimizeError::InfeasibleConstraints {
                constraint: "area (m2)",
                value: self.area,
                reason: format!("larger than {box_area:.4} m2, the largest section within {} x {} m with radii >= {} m", self.max_width, self.max_height, self.min_radius),
            });
        }
        if let Some(z) = self.max_cg_height {
            pos("c.g. height limit Z_cg0 (m)", z)?;
            let lowest = self.area / (2.0 * self.max_width);
            if z < lowest {
                return Err(OptimizeError::InfeasibleConstraints { constraint: "c.g. height limit Z_cg0 (m)", value: z, reason: format!("below {lowest:.4} m, the c.g. of a {} m wide rectangle of area {} m2", self.max_width, self.area) });
            }
        }
        Ok(())
    }

    /// All constraints on a section and its arc radii (R1..R5; None for non-arc sections).
    pub(crate) fn evaluate_section(&self, section: &Section, radii: Option<[f64; 5]>) -> Vec<ConstraintValue> {
        let mut v = vec![
            ConstraintValue::new("area A_c (m2)", ConstraintKind::Equality, section.area(), self.area),
            ConstraintValue::new("height H2 (m)", ConstraintKind::Upper, section.height(), self.max_height),
            ConstraintValue::new("width H1 (m)", ConstraintKind::Upper, section.width(), self.max_width),
        ];
        if let Some(r) = radii {
            for (i, &ri) in r.iter().enumerate() {
                v.push(ConstraintValue::new(format!("R{} (m)", i + 1), ConstraintKind::Lower, ri, self.min_radius));
                v.push(ConstraintValue::new(format!("R{} (m)", i + 1), ConstraintKind::Upper, ri, self.max_radius[i]));
            }
        }
        if let Some(p) = self.max_perimeter {
            v.push(ConstraintValue::new("perimeter L_p (m)", ConstraintKind::Upper, section.perimeter(), p));
        }
        if let Some(z) = self.max_cg_height {
            v.push(ConstraintValue::new("c.g. height Z_cg (m)", ConstraintKind::Upper, section.centroid().z, z));
        }
        v
    }

    /// All constraints on an 8-arc shape, from its closed-form characteristics (eq. 2.10-2.12).
    pub fn evaluate(&self, params: &EightArcParams) -> Vec<ConstraintValue> {
        let c = params.characteristics();
        let mut v = vec![
            ConstraintValue::new("area A_c (m2)", ConstraintKind::Equality, c.area, self.area),
            ConstraintValue::new("height H2 (m)", ConstraintKind::Upper, c.height, self.max_height),
            ConstraintValue::new("width H1 (m)", ConstraintKind::Upper, c.width, self.max_width),
        ];
        for (i, &ri) in params.radii.iter().enumerate() {
            v.push(ConstraintValue::new(format!("R{} (m)", i + 1), ConstraintKind::Lower, ri, self.min_radius));
            v.push(ConstraintValue::new(format!("R{} (m)", i + 1), ConstraintKind::Upper, ri, self.max_radius[i]));
        }
        if let Some(p) = self.max_perimeter {
            v.push(ConstraintValue::new("perimeter L_p (m)", ConstraintKind::Upper, c.perimeter, p));
        }
        if let Some(z) = self.max_cg_height {
            v.push(ConstraintValue::new("c.g. height Z_cg (m)", ConstraintKind::Upper, c.cg_height, z));
        }
        v
    }
}
