//! Tabular nonlinear springs with lash and hysteresis (thesis 3.2: "backlash and interleaf
//! friction incorporated through tabular load-deflection input", linearised about the
//! operating point at every increment; Fig. 3.4 "ideal hysteretic" structure compliance).
//!
//! The element is a piecewise-linear elastic backbone `F_b(x)` (the lash is a zero-force
//! stretch of the table) inside a friction band `F_b(x) ± F_c`. After any reversal the force
//! approaches the envelope of the current direction exponentially with decay length `β`
//! (the leaf-spring representation of Fancher et al., SAE 800905):
//! `F(x) = E(x) + (F₀ - E(x₀)) exp(-|x - x₀| / β)`, `E = F_b + F_c` when loading
//! (`x > x₀`), `F_b - F_c` when unloading, with `(x₀, F₀)` the state at the last converged
//! increment. Under monotone motion the law is path independent (the exponents add), so the
//! response does not depend on the increment size; a reversal traces a hysteresis loop.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::RolloverError;

/// Piecewise-linear table y(x), strictly increasing x, linear extrapolation with the end slopes.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    x: Vec<f64>,
    y: Vec<f64>,
}

impl Table {
    /// The table through `points` (x, y); `what` names it in errors.
    pub fn new(points: &[[f64; 2]], what: &'static str) -> Result<Self, RolloverError> {
        if points.len() < 2 {
            return Err(RolloverError::InvalidParameter { what, value: points.len() as f64, reason: "a table needs at least 2 points" });
        }
        for (i, p) in points.iter().enumerate() {
            if !p[0].is_finite() {
                return Err(RolloverError::NonFinite { what, value: p[0] });
            }
            if !p[1].is_finite() {
                return Err(RolloverError::NonFinite { what, value: p[1] });
            }
            if i > 0 && !(p[0] > points[i - 1][0]) {
                return Err(RolloverError::InvalidParameter { what, value: p[0], reason: "table abscissae must increase strictly" });
            }
            if i > 0 && p[1] < points[i - 1][1] {
                return Err(RolloverError::InvalidParameter { what, value: p[1], reason: "table forces must not decrease" });
            }
        }
        Ok(Self { x: points.iter().map(|p| p[0]).collect(), y: points.iter().map(|p| p[1]).collect() })
    }

    /// Value and slope at `x`.
    pub fn eval(&self, x: f64) -> (f64, f64) {
        let n = self.x.len();
        let i = match self.x.iter().position(|&xi| xi > x) {
            Some(0) => 0,
            Some(i) => i - 1,
            None => n - 2,
        }
        .min(n - 2);
        let slope = (self.y[i + 1] - self.y[i]) / (self.x[i + 1] - self.x[i]);
        (self.y[i] + slope * (x - self.x[i]), slope)
    }

    /// Smallest x with y(x) = target on the rising part (bisection on the monotone table).
    pub fn inverse(&self, target: f64) -> Option<f64> {
        let (mut lo, mut hi) = (self.x[0], *self.x.last()?);
        if self.eval(lo).0 >= target {
            return None;
        }
        while self.eval(hi).0 < target {
            let (_, s) = self.eval(hi);
            if s <= 0.0 {
                return None;
            }
            hi += (target - self.eval(hi).0) / s + 1e-9;
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if self.eval(mid).0 < target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        Some(0.5 * (lo + hi))
    }
}

/// State of a hysteretic element at the last converged increment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HysteresisState {
    /// Deflection (m or rad).
    pub x: f64,
    /// Force (N or N m).
    pub force: f64,
}

/// Backbone + friction band + exponential approach (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Hysteretic {
    /// Elastic backbone force(deflection).
    pub backbone: Table,
    /// Half-width of the friction band (same unit as the force).
    pub friction: f64,
    /// Decay length β (same unit as x), > 0.
    pub decay: f64,
}

impl Hysteretic {
    /// Torsional element: odd backbone with lash (zero torque for |x| < lash) and linear
    /// stiffness beyond (thesis Fig. 3.4).
    pub fn torsion(stiffness: f64, lash: f64, friction: f64, decay: f64) -> Self {
        let pts = if lash > 0.0 {
            vec![[-lash - 1.0, -stiffness], [-lash, 0.0], [lash, 0.0], [lash + 1.0, stiffness]]
        } else {
            vec![[-1.0, -stiffness], [1.0, stiffness]]
        };
        let backbone = Table::new(&pts, "torsion backbone").expect("generated torsion table is valid");
        Self { backbone, friction, decay }
    }

    /// Suspension spring per side: tabular backbone (compression m, force N; negative =
    /// tension: the springs transmit compressive and tensile forces, thesis 3.2), friction band.
    pub fn spring(table: &[[f64; 2]], friction: f64, decay: f64) -> Result<Self, RolloverError> {
        Ok(Self { backbone: Table::new(table, "spring_table")?, friction, decay })
    }

    /// A state on the backbone (the middle of the friction band) at `x`.
    pub fn settled(&self, x: f64) -> HysteresisState {
        HysteresisState { x, force: self.backbone.eval(x).0 }
    }

    /// Force at `x` reached monotonically from `state`.
    pub fn force(&self, state: &HysteresisState, x: f64) -> f64 {
        let dx = x - state.x;
        if dx == 0.0 {
            return state.force;
        }
        let band = if dx > 0.0 { self.friction } else { -self.friction };
        let envelope = |v: f64| self.backbone.eval(v).0 + band;
        envelope(x) + (state.force - envelope(state.x)) * (-dx.abs() / self.decay).exp()
    }

    /// State after moving to `x`.
    pub fn advance(&self, state: &HysteresisState, x: f64) -> HysteresisState {
        HysteresisState { x, force: self.force(state, x) }
    }
}
