//! The tire interface the vehicle right-hand side uses, and a stand-in tire.
//!
//! [`TireForceModel`] is the small interface the vehicle model needs. The full Magic Formula
//! (MF 5.x / Pacejka 2002, read from a `.tir`) is written on the `tire` branch in
//! `vehicle::tire`; until it is merged, [`StandInTire`] (below) is used. It is NOT the Magic
//! Formula of issue 5 item 2: it is a load-dependent "simplified Magic Formula"
//! `F = D sin(C atan(B s))` per direction, combined by a friction ellipse, with its cornering
//! stiffness and peak friction taken from the default `.tir` (values quoted at each field).
//!
//! Sign conventions (ISO 8855 wheel frame, Pacejka 2002 sec. 4.3.2): longitudinal slip
//! `kappa = (omega R - Vx) / |Vx|` (positive when driving), slip angle `alpha` with
//! `tan(alpha) = -Vy / |Vx|`; `Fx` positive forward, `Fy` positive to the left, and both have
//! the sign of their slip. `Mz` is the aligning moment about +z.
#![forbid(unsafe_code)]

use serde::{Deserialize, Serialize};

/// Forces of one tire in its wheel frame: (Fx N, Fy N, Mz N m).
pub trait TireForceModel {
    /// `fz` normal load (N, >= 0), `kappa` longitudinal slip, `alpha` slip angle (rad),
    /// `mu_scale` road friction scale (1 = the tire's measured road).
    fn forces(&self, fz: f64, kappa: f64, alpha: f64, mu_scale: f64) -> (f64, f64, f64);
}

/// Stand-in tire (see module docs). Defaults from `335_65R22_5_G275MSA_95psi.tir` as summarised
/// in ../shared/reference/vehicle.md (cornering stiffness per load; peak friction) and the
/// `.tir` coefficient PKX1 (longitudinal slip stiffness / Fz at FNOMIN).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StandInTire {
    /// (load N, cornering stiffness N/rad): vehicle.md, "about 1330 N/deg at 10 kN, 2530 at
    /// 20 kN, 3480 at 29.9 kN, 4190 at 40 kN" (x 180/pi).
    pub cornering_stiffness: Vec<(f64, f64)>,
    /// (load N, peak lateral friction): vehicle.md, "peak lateral friction 1.17 ... 1.09".
    pub peak_lateral_friction: Vec<(f64, f64)>,
    /// Peak longitudinal friction: vehicle.md "about 0.84" (= PDX1 0.84003 of the .tir).
    pub peak_longitudinal_friction: f64,
    /// Longitudinal slip stiffness / Fz: PKX1 = 6.3425 in the .tir (at FNOMIN 29 912 N).
    pub longitudinal_stiffness_per_load: f64,
    /// Shape factor C of the simplified formula, lateral (Pacejka 2002 typical 1.3 for Fy)
    /// [unverified placeholder].
    pub shape_lateral: f64,
    /// Shape factor C, longitudinal (Pacejka 2002 typical 1.65 for Fx) [unverified placeholder].
    pub shape_longitudinal: f64,
    /// Pneumatic trail at zero slip, m, for Mz = -t Fy (decays with slip) [unverified placeholder].
    pub pneumatic_trail: f64,
}

impl Default for StandInTire {
    fn default() -> Self {
        let d = 180.0 / std::f64::consts::PI;
        Self {
            cornering_stiffness: vec![(10e3, 1330.0 * d), (20e3, 2530.0 * d), (29.9e3, 3480.0 * d), (40e3, 4190.0 * d)],
            peak_lateral_friction: vec![(10e3, 1.17), (40e3, 1.09)],
            peak_longitudinal_friction: 0.84,
            longitudinal_stiffness_per_load: 6.3425,
            shape_lateral: 1.3,
            shape_longitudinal: 1.65,
            pneumatic_trail: 0.05,
        }
    }
}

/// Piecewise-linear interpolation with linear extrapolation; (0,0) prepended for stiffness.
fn interp(table: &[(f64, f64)], x: f64) -> f64 {
    let n = table.len();
    if n == 1 {
        return table[0].1;
    }
    let mut i = 0;
    while i + 2 < n && x > table[i + 1].0 {
        i += 1;
    }
    let (x0, y0) = table[i];
    let (x1, y1) = table[i + 1];
    y0 + (y1 - y0) * (x - x0) / (x1 - x0)
}

impl StandInTire {
    /// Cornering stiffness (N/rad) at load `fz`, proportional to load below the first point.
    pub fn cornering_stiffness_at(&self, fz: f64) -> f64 {
        let (f0, c0) = self.cornering_stiffness[0];
        if fz <= f0 {
            c0 * fz.max(0.0) / f0
        } else {
            interp(&self.cornering_stiffness, fz).max(0.0)
        }
    }
}

impl TireForceModel for StandInTire {
    fn forces(&self, fz: f64, kappa: f64, alpha: f64, mu_scale: f64) -> (f64, f64, f64) {
        if !(fz > 0.0) {
            return (0.0, 0.0, 0.0);
        }
        let mu_y = interp(&self.peak_lateral_friction, fz) * mu_scale;
        let mu_x = self.peak_longitudinal_friction * mu_scale;
        let dy = mu_y * fz;
        let dx = mu_x * fz;
        let ky = self.cornering_stiffness_at(fz);
        let kx = self.longitudinal_stiffness_per_load * fz;
        // Combined slip by the normalised-slip method (Pacejka 2002 sec. 4.3.3 "similarity"):
        // sx, sy are the slips scaled to their peaks, s the resultant.
        let sx = kx * kappa / dx;
        let sy = ky * alpha.tan() / dy;
        let s = (sx * sx + sy * sy).sqrt();
        if s < 1e-12 {
            return (0.0, 0.0, 0.0);
        }
        let fy_dir = sy / s;
        let fx_dir = sx / s;
        // B C D = slope: with D = 1 (normalised), B = 1/C so that dF/ds = 1 at s = 0.
        let cx = self.shape_longitudinal;
        let cy = self.shape_lateral;
        let gx = (cx * (s / cx).atan()).sin();
        let gy = (cy * (s / cy).atan()).sin();
        let fx = dx * gx * fx_dir;
        let fy = dy * gy * fy_dir;
        let trail = self.pneumatic_trail / (1.0 + s * s);
        (fx, fy, -trail * fy)
    }
}

/// The Magic Formula tire of `vehicle::tire` (MF 5.2 from the `.tir`). Its slip angle is
/// defined with the opposite sign (`atan(v_y/|v_x|)`), hence the negation; camber is zero.
impl TireForceModel for crate::vehicle::tire::magic_formula::MagicFormula {
    fn forces(&self, fz: f64, kappa: f64, alpha: f64, mu_scale: f64) -> (f64, f64, f64) {
        let f = self.forces_unchecked(&crate::vehicle::tire::magic_formula::SlipInput {
            fz,
            kappa,
            alpha: -alpha,
            gamma: 0.0,
            mu_road: mu_scale,
        });
        (f.fx, f.fy, f.mz)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn magic_formula_adapter_follows_this_module_sign_convention() {
        use crate::vehicle::tire::magic_formula::MagicFormula;
        let mf = MagicFormula::default_tire();
        let (fx, fy, _) = TireForceModel::forces(&mf, 20e3, 0.01, 0.01, 1.0);
        assert!(fy > 0.0 && fx > 0.0, "fx {fx} fy {fy}");
        // central difference: the .tir's ply-steer / conicity shifts give Fy != 0 at zero slip
        // angle, so Fy(a) / a is not the cornering stiffness
        let c = (TireForceModel::forces(&mf, 20e3, 0.0, 1e-4, 1.0).1 - TireForceModel::forces(&mf, 20e3, 0.0, -1e-4, 1.0).1) / 2e-4;
        // vehicle.md: about 2530 N/deg at 20 kN
        assert!((c / (2530.0 * 180.0 / std::f64::consts::PI) - 1.0).abs() < 0.05, "{c}");
    }
    #[test]
    fn small_slip_slopes_match_the_stiffness_data() {
        let t = StandInTire::default();
        let fz = 20e3;
        let a = 1e-5;
        let (_, fy, _) = t.forces(fz, 0.0, a, 1.0);
        let c = fy / a;
        assert!((c - 2530.0 * 180.0 / std::f64::consts::PI).abs() / c < 1e-4, "{c}");
        let (fx, _, _) = t.forces(fz, 1e-6, 0.0, 1.0);
        assert!((fx / 1e-6 - 6.3425 * fz).abs() / (6.3425 * fz) < 1e-4);
        // peaks bounded by friction, friction ellipse in combined slip
        for k in [-1.0, -0.2, 0.1, 0.5] {
            for al in [-0.3, 0.0, 0.05, 0.4] {
                let (fx, fy, _) = t.forces(fz, k, al, 0.5);
                let e = (fx / (0.84 * 0.5 * fz)).powi(2) + (fy / (interp(&t.peak_lateral_friction, fz) * 0.5 * fz)).powi(2);
                assert!(e <= 1.0 + 1e-12, "{e}");
            }
        }
    }
}
