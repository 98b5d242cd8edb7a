//! Suspension spring per side: nonlinear force-deflection table with lash, smoothed Coulomb
//! (interleaf) friction and viscous damping; tandem load sharing (issue 5 item 3).
//!
//! Structure after the UMTRI yaw/roll model (Gillespie & MacAdam 1982) and the static roll
//! model of Kang (2001) sec. 3.2: the spring carries no load through its lash, then follows the
//! tabulated force-deflection curve; interleaf friction acts as a Coulomb force smoothed with
//! `tanh(v / v_smooth)` so the right-hand side stays Lipschitz (no stick-slip event handling).
//! Deflection is compression, positive when the sprung mass approaches the axle, measured
//! from the free (unloaded, top-of-lash) position. Forces are positive in compression
//! (pushing the sprung mass up and the axle down).
#![forbid(unsafe_code)]

use serde::{Deserialize, Serialize};

/// Per-side spring parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SpringParams {
    /// Free play before the spring picks up load, m. Compression inside the lash carries no
    /// force (the spring has separated from its seat or hanger).
    pub lash: f64,
    /// Force-deflection table: (compression beyond the lash in m, force in N), strictly
    /// increasing in compression, first point (0, 0). Linear extrapolation beyond the last point.
    pub table: Vec<(f64, f64)>,
    /// Coulomb (interleaf) friction force amplitude, N.
    pub coulomb_friction: f64,
    /// Velocity scale of the tanh-smoothed Coulomb friction, m/s.
    pub friction_smoothing_velocity: f64,
    /// Viscous damping, N s/m (compression rate positive).
    pub damping: f64,
}

/// Typed suspension parameter error naming the value.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SuspensionError {
    #[error("suspension table needs at least 2 points, got {0}")]
    TableTooShort(usize),
    #[error("suspension table point {index}: compression {compression} m is not increasing or force {force} N is not non-decreasing")]
    TableNotMonotonic { index: usize, compression: f64, force: f64 },
    #[error("suspension parameter {what} = {value} is invalid ({reason})")]
    Invalid { what: &'static str, value: f64, reason: &'static str },
}

impl SpringParams {
    /// A linear spring of rate `k` with a bump stop tripling the rate beyond `bump_travel`.
    pub fn linear_with_bump_stop(k: f64, lash: f64, bump_travel: f64, coulomb: f64, damping: f64) -> Self {
        let f_bump = k * bump_travel;
        Self {
            lash,
            table: vec![(0.0, 0.0), (bump_travel, f_bump), (bump_travel + 0.05, f_bump + 3.0 * k * 0.05)],
            coulomb_friction: coulomb,
            friction_smoothing_velocity: 0.02,
            damping,
        }
    }

    pub fn validate(&self) -> Result<(), SuspensionError> {
        if self.table.len() < 2 {
            return Err(SuspensionError::TableTooShort(self.table.len()));
        }
        for (i, w) in self.table.windows(2).enumerate() {
            if !(w[1].0 > w[0].0) || !(w[1].1 >= w[0].1) || !w[1].0.is_finite() || !w[1].1.is_finite() {
                return Err(SuspensionError::TableNotMonotonic { index: i + 1, compression: w[1].0, force: w[1].1 });
            }
        }
        for (what, v) in [
            ("lash", self.lash),
            ("coulomb_friction", self.coulomb_friction),
            ("damping", self.damping),
        ] {
            if !(v >= 0.0) || !v.is_finite() {
                return Err(SuspensionError::Invalid { what, value: v, reason: "must be finite and >= 0" });
            }
        }
        if !(self.friction_smoothing_velocity > 0.0) {
            return Err(SuspensionError::Invalid {
                what: "friction_smoothing_velocity",
                value: self.friction_smoothing_velocity,
                reason: "must be > 0",
            });
        }
        Ok(())
    }

    /// Elastic force of the table (N) at compression `c` (m), zero inside the lash.
    pub fn elastic_force(&self, compression: f64) -> f64 {
        let d = compression - self.lash;
        if d <= 0.0 {
            return 0.0;
        }
        let t = &self.table;
        let mut i = 0;
        while i + 2 < t.len() && d > t[i + 1].0 {
            i += 1;
        }
        let (x0, f0) = t[i];
        let (x1, f1) = t[i + 1];
        f0 + (f1 - f0) * (d - x0) / (x1 - x0)
    }

    /// Compression (beyond the free position, lash included) at which the elastic force is `f`.
    pub fn compression_for_force(&self, f: f64) -> f64 {
        if f <= 0.0 {
            return self.lash;
        }
        let t = &self.table;
        for w in t.windows(2) {
            if f <= w[1].1 && w[1].1 > w[0].1 {
                return self.lash + w[0].0 + (f - w[0].1) * (w[1].0 - w[0].0) / (w[1].1 - w[0].1);
            }
        }
        let (x0, f0) = t[t.len() - 2];
        let (x1, f1) = t[t.len() - 1];
        self.lash + x1 + (f - f1) * (x1 - x0) / (f1 - f0)
    }

    /// Total force (N, compression positive) at compression `c` and compression rate `c_dot`.
    /// Friction and damping only act while the spring is engaged (outside the lash), and the
    /// total never pulls (a leaf spring on its seat cannot carry tension).
    pub fn force(&self, compression: f64, compression_rate: f64) -> f64 {
        if compression <= self.lash {
            return 0.0;
        }
        let elastic = self.elastic_force(compression);
        let friction = self.coulomb_friction * (compression_rate / self.friction_smoothing_velocity).tanh();
        (elastic + friction + self.damping * compression_rate).max(0.0)
    }
}

/// How the two axles of a tandem share load.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum TandemSharing {
    /// Each axle has its own springs.
    Independent,
    /// Four-spring / walking-beam equaliser per side: both axles' springs act through an
    /// equaliser, so the side force is computed at the mean compression of the two axles and
    /// split `front_share : 1 - front_share` between the front and rear axle. The equaliser
    /// gives the tandem's inter-axle pitch mode no suspension stiffness (only the tires').
    Equalized { front_share: f64 },
}

/// Forces (front, rear) of one side of a tandem group, with the spring `params` describing
/// ONE axle's spring on that side.
pub fn tandem_side_forces(
    params: &SpringParams,
    sharing: TandemSharing,
    compression: [f64; 2],
    compression_rate: [f64; 2],
) -> [f64; 2] {
    match sharing {
        TandemSharing::Independent => [
            params.force(compression[0], compression_rate[0]),
            params.force(compression[1], compression_rate[1]),
        ],
        TandemSharing::Equalized { front_share } => {
            let c = 0.5 * (compression[0] + compression[1]);
            let r = 0.5 * (compression_rate[0] + compression_rate[1]);
            let total = 2.0 * params.force(c, r);
            [front_share * total, (1.0 - front_share) * total]
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    fn spring() -> SpringParams {
        SpringParams::linear_with_bump_stop(5e5, 0.01, 0.08, 2000.0, 1e4)
    }
    #[test]
    fn lash_table_and_inverse() {
        let s = spring();
        s.validate().unwrap();
        assert_eq!(s.elastic_force(0.005), 0.0);
        assert!((s.elastic_force(0.03) - 5e5 * 0.02).abs() < 1e-9);
        // bump stop: rate triples beyond 0.08 m past the lash
        let k2 = (s.elastic_force(0.01 + 0.1) - s.elastic_force(0.01 + 0.09)) / 0.01;
        assert!((k2 - 1.5e6).abs() < 1e-3);
        for f in [0.0, 1e3, 3e4, 4e4, 6e4, 1e5] {
            let c = s.compression_for_force(f);
            assert!((s.elastic_force(c) - f).abs() < 1e-6 * (1.0 + f), "f {f}");
        }
    }
    #[test]
    fn friction_is_odd_and_bounded_and_no_tension() {
        let s = spring();
        let c = 0.05;
        let e = s.elastic_force(c);
        let up = s.force(c, 1.0) - e - 1e4;
        let down = s.force(c, -1.0) - e + 1e4;
        assert!((up - 2000.0).abs() < 1e-6 && (down + 2000.0).abs() < 1e-6);
        assert_eq!(s.force(0.011, -10.0), 0.0);
    }
    #[test]
    fn equalizer_shares_load() {
        let s = spring();
        let f = tandem_side_forces(&s, TandemSharing::Equalized { front_share: 0.5 }, [0.03, 0.07], [0.0, 0.0]);
        assert!((f[0] - f[1]).abs() < 1e-9);
        assert!((f[0] + f[1] - 2.0 * s.force(0.05, 0.0)).abs() < 1e-9);
    }
}
