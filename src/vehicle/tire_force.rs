//! The tire interface the vehicle right-hand side uses.
//!
//! [`TireForceModel`] is the small interface the vehicle model needs: the forces of one tire
//! from its load and slips. The vehicle code depends on this trait only; the shipped
//! implementation is the Magic Formula of `vehicle::tire` (MF 5.x / Pacejka 2002, read from a
//! `.tir`), adapted below.
//!
//! Sign conventions (ISO 8855 wheel frame, Pacejka 2002 sec. 4.3.2): longitudinal slip
//! `kappa = (omega R - Vx) / |Vx|` (positive when driving), slip angle `alpha` with
//! `tan(alpha) = -Vy / |Vx|`; `Fx` positive forward, `Fy` positive to the left, and both have
//! the sign of their slip. `Mz` is the aligning moment about +z.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

/// Forces of one tire in its wheel frame: (Fx N, Fy N, Mz N m).
pub trait TireForceModel {
    /// `fz` normal load (N, >= 0), `kappa` longitudinal slip, `alpha` slip angle (rad),
    /// `mu_scale` road friction scale (1 = the tire's measured road).
    fn forces(&self, fz: f64, kappa: f64, alpha: f64, mu_scale: f64) -> (f64, f64, f64);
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
        // Central difference: the measured tire has a lateral offset at zero slip (ply steer, conicity).
        let c = (TireForceModel::forces(&mf, 20e3, 0.0, 1e-4, 1.0).1 - TireForceModel::forces(&mf, 20e3, 0.0, -1e-4, 1.0).1) / 2e-4;
        // vehicle.md: about 2530 N/deg at 20 kN
        assert!((c / (2530.0 * 180.0 / std::f64::consts::PI) - 1.0).abs() < 0.05, "{c}");
    }
}
