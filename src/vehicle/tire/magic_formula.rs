//! Magic Formula 5.x / Pacejka-2002 (MF-Tyre 5.2) steady-state tire forces and aligning
//! moment, pure and combined slip.
//!
//! Equations: Pacejka, *Tire and Vehicle Dynamics*, 2nd ed. (2006) / 3rd ed. (2012),
//! section 4.3.2 "Full set of equations", in the MF-Tyre 5.2 form (no turn slip, all zeta
//! factors = 1). Equation numbers below are those of that section (4.E1 ...); where the
//! 3rd edition adds MF 6.1 terms (PDX3, PKY4..., PPX*) they are not used.
//!
//! Sign conventions: see the [module docs of `tire`](super). The coefficients are used as
//! the file gives them (ISO/TYDEX W-axis: the default file has PKY1 < 0 and PDY1 < 0, so
//! positive slip angle gives negative Fy).
//!
//! Road friction: `mu_road` multiplies the friction scaling factors LMUX and LMUY wherever
//! they appear (Pacejka 2012 notes after eq. 4.E7: lambda_mu may represent the road
//! friction relative to the test surface). It therefore scales the peaks Dx, Dy, the vertical
//! shifts and the residual torque, and leaves the slip stiffnesses Kx, Ky unchanged.
#![forbid(unsafe_code)]

use super::tir::TirProperties;
use super::{finite, TireError};
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_2_PI;

/// Small number that keeps denominators away from zero (Pacejka's epsilon, eq. 4.E?).
const EPSILON: f64 = 1e-9;

/// `x` with its magnitude raised to at least `EPSILON`, keeping its sign (+ for 0).
#[inline]
fn away_from_zero(x: f64) -> f64 {
    if x.abs() >= EPSILON {
        x
    } else if x < 0.0 {
        -EPSILON
    } else {
        EPSILON
    }
}

/// sign(x) with sign(0) = 0 (as in the MF equations).
#[inline]
fn sign0(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// The Magic Formula sine/cosine core `C atan(B x - E (B x - atan(B x)))` (eq. 4.E? "y = D sin(...)").
#[inline]
fn mf_argument(b: f64, c: f64, e: f64, x: f64) -> f64 {
    let bx = b * x;
    c * (bx - e * (bx - bx.atan())).atan()
}

/// How combined slip is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum CombinedSlipMethod {
    /// MF 5.2 weighting functions G_x,alpha and G_y,kappa plus the kappa-induced side force
    /// SV_y,kappa (Pacejka eqs. 4.E50-4.E67).
    WeightingFunctions,
    /// Similarity / slip-vector combination, used when the file sets `FE_METHOD = 'YES'`
    /// (its R coefficients are not fitted). With the practical slip vector
    /// s = (kappa, tan alpha), |s| = sigma: Fx = Fx0(0) + (|kappa|/sigma)(Fx0(sgn(kappa) sigma)
    /// - Fx0(0)), Fy = Fy0(0) + (|tan alpha|/sigma)(Fy0(sgn(alpha) atan sigma) - Fy0(0)):
    /// each pure curve is read at the combined slip magnitude and the force is directed
    /// along the slip vector (after Bakker, Nyborg & Pacejka 1987, SAE 870421; this is not
    /// TNO's proprietary friction-ellipse code). Exact pure-slip limits; a locked wheel
    /// (kappa = -1) keeps little side force.
    FrictionEllipse,
}

/// Inputs of one tire evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct SlipInput {
    /// Normal load Fz, N (positive = compression; <= 0 means the wheel is airborne: zero forces).
    pub fz: f64,
    /// Longitudinal slip ratio kappa = (omega r_e - v_x)/|v_x|, -; positive driving, negative braking.
    pub kappa: f64,
    /// Slip angle alpha = atan(v_y/|v_x|), rad; positive when the contact point slides to the left.
    pub alpha: f64,
    /// Inclination (camber) angle gamma, rad; positive = top of the wheel towards -y (ISO 8855).
    pub gamma: f64,
    /// Road friction relative to the test surface (1 = the surface the file was measured on), -.
    pub mu_road: f64,
}

/// Forces and aligning moment at the contact point, in the wheel (W-axis, ISO 8855) frame.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct TireForces {
    /// Longitudinal force, N; positive forward (driving).
    pub fx: f64,
    /// Lateral force, N; positive to the left (+y).
    pub fy: f64,
    /// Aligning moment about +z (up), N m; positive turns the wheel to the left.
    pub mz: f64,
}

/// Load-dependent quantities shared by all force components.
#[derive(Debug, Clone, Copy)]
struct Operating {
    fz: f64,
    /// Fz0' = FNOMIN * LFZO (eq. 4.E1).
    fz0: f64,
    /// dfz = (Fz - Fz0')/Fz0' (eq. 4.E2a).
    dfz: f64,
    gamma: f64,
    /// LMUX * mu_road.
    lmux: f64,
    /// LMUY * mu_road.
    lmuy: f64,
}

/// Pure longitudinal slip quantities (eqs. 4.E9-4.E18).
#[derive(Debug, Clone, Copy)]
struct LongitudinalPure {
    fx0: f64,
    /// Longitudinal slip stiffness Kx = dFx0/dkappa at kappa = -SHx, N.
    kx: f64,
}

/// Pure lateral slip quantities (eqs. 4.E19-4.E30).
#[derive(Debug, Clone, Copy)]
struct LateralPure {
    fy0: f64,
    mu_y: f64,
    by: f64,
    cy: f64,
    /// Cornering stiffness Ky = dFy0/dalpha at alpha = -SHy, N/rad (negative for ISO files).
    ky: f64,
    shy: f64,
    svy: f64,
}

/// The Magic Formula tire: coefficients from a `.tir` file and the combined-slip method.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MagicFormula {
    pub props: TirProperties,
    pub combined: CombinedSlipMethod,
}

impl MagicFormula {
    /// Model of a property set; the combined-slip method follows the file's `FE_METHOD`.
    pub fn new(props: TirProperties) -> Self {
        let combined =
            if props.model.friction_ellipse { CombinedSlipMethod::FrictionEllipse } else { CombinedSlipMethod::WeightingFunctions };
        Self { props, combined }
    }

    /// The default tire (Goodyear 335/65R22.5 G275 MSA, 95 psi).
    pub fn default_tire() -> Self {
        Self::new(TirProperties::default_tire())
    }

    fn operating(&self, fz: f64, gamma: f64, mu_road: f64) -> Operating {
        let fz0 = self.props.nominal_load();
        let fz = fz.max(0.0);
        let s = &self.props.scaling;
        Operating { fz, fz0, dfz: (fz - fz0) / fz0, gamma, lmux: s.lmux * mu_road, lmuy: s.lmuy * mu_road }
    }

    /// Pure longitudinal force (eqs. 4.E9-4.E18).
    fn longitudinal_pure(&self, op: &Operating, kappa: f64) -> LongitudinalPure {
        let p = &self.props.longitudinal;
        let s = &self.props.scaling;
        let dfz = op.dfz;
        let shx = (p.phx1 + p.phx2 * dfz) * s.lhx; // 4.E17
        let kappa_x = kappa + shx; // 4.E10
        let cx = p.pcx1 * s.lcx; // 4.E11
        let mu_x = (p.pdx1 + p.pdx2 * dfz) * op.lmux; // 4.E13
        let dx = mu_x * op.fz; // 4.E12
        let ex = ((p.pex1 + p.pex2 * dfz + p.pex3 * dfz * dfz) * (1.0 - p.pex4 * sign0(kappa_x)) * s.lex).min(1.0); // 4.E14
        let kx = op.fz * (p.pkx1 + p.pkx2 * dfz) * (p.pkx3 * dfz).exp() * s.lkx; // 4.E15
        let bx = kx / away_from_zero(cx * dx); // 4.E16
        let svx = op.fz * (p.pvx1 + p.pvx2 * dfz) * s.lvx * op.lmux; // 4.E18
        let fx0 = dx * mf_argument(bx, cx, ex, kappa_x).sin() + svx; // 4.E9
        LongitudinalPure { fx0, kx }
    }

    /// Pure lateral force (eqs. 4.E19-4.E30).
    fn lateral_pure(&self, op: &Operating, alpha: f64) -> LateralPure {
        let p = &self.props.lateral;
        let s = &self.props.scaling;
        let dfz = op.dfz;
        let gamma_y = op.gamma * s.lgay; // 4.E4
        let shy = (p.phy1 + p.phy2 * dfz) * s.lhy + p.phy3 * gamma_y; // 4.E27
        let alpha_y = alpha + shy; // 4.E20
        let cy = p.pcy1 * s.lcy; // 4.E21
        let mu_y = (p.pdy1 + p.pdy2 * dfz) * (1.0 - p.pdy3 * gamma_y * gamma_y) * op.lmuy; // 4.E23
        let dy = mu_y * op.fz; // 4.E22
        let ey = ((p.pey1 + p.pey2 * dfz) * (1.0 - (p.pey3 + p.pey4 * gamma_y) * sign0(alpha_y)) * s.ley).min(1.0); // 4.E24
        let ky = p.pky1 * op.fz0 * (2.0 * (op.fz / (p.pky2 * op.fz0)).atan()).sin() * (1.0 - p.pky3 * gamma_y.abs()) * s.lky; // 4.E25
        let by = ky / away_from_zero(cy * dy); // 4.E26
        let svy = op.fz * ((p.pvy1 + p.pvy2 * dfz) * s.lvy + (p.pvy3 + p.pvy4 * dfz) * gamma_y) * op.lmuy; // 4.E29
        let fy0 = dy * mf_argument(by, cy, ey, alpha_y).sin() + svy; // 4.E19
        LateralPure { fy0, mu_y, by, cy, ky, shy, svy }
    }

    /// Combined-slip weighting G_x,alpha (eqs. 4.E50-4.E57).
    fn g_x_alpha(&self, op: &Operating, kappa: f64, alpha: f64) -> f64 {
        let p = &self.props.longitudinal;
        let s = &self.props.scaling;
        let shxa = p.rhx1; // 4.E57
        let alpha_s = alpha + shxa; // 4.E53
        let bxa = p.rbx1 * (p.rbx2 * kappa).atan().cos() * s.lxal; // 4.E54
        let cxa = p.rcx1; // 4.E55
        let exa = (p.rex1 + p.rex2 * op.dfz).min(1.0); // 4.E56
        let g0 = mf_argument(bxa, cxa, exa, shxa).cos(); // 4.E52
        mf_argument(bxa, cxa, exa, alpha_s).cos() / away_from_zero(g0) // 4.E51
    }

    /// Combined-slip weighting G_y,kappa and the kappa-induced side force SV_y,kappa
    /// (eqs. 4.E58-4.E67).
    fn g_y_kappa(&self, op: &Operating, lat: &LateralPure, kappa: f64, alpha: f64) -> (f64, f64) {
        let p = &self.props.lateral;
        let s = &self.props.scaling;
        let dfz = op.dfz;
        let dvyk = lat.mu_y * op.fz * (p.rvy1 + p.rvy2 * dfz + p.rvy3 * op.gamma) * (p.rvy4 * alpha).atan().cos(); // 4.E67
        let svyk = dvyk * (p.rvy5 * (p.rvy6 * kappa).atan()).sin() * s.lvyka; // 4.E66
        let shyk = p.rhy1 + p.rhy2 * dfz; // 4.E65
        let kappa_s = kappa + shyk; // 4.E61
        let byk = p.rby1 * (p.rby2 * (alpha - p.rby3)).atan().cos() * s.lyka; // 4.E62
        let cyk = p.rcy1; // 4.E63
        let eyk = (p.rey1 + p.rey2 * dfz).min(1.0); // 4.E64
        let g0 = mf_argument(byk, cyk, eyk, shyk).cos(); // 4.E60
        (mf_argument(byk, cyk, eyk, kappa_s).cos() / away_from_zero(g0), svyk) // 4.E59
    }

    /// Forces and aligning moment, combined slip (the method in [`Self::combined`]).
    /// Errors only for non-finite inputs or a negative road friction.
    pub fn forces(&self, input: &SlipInput) -> Result<TireForces, TireError> {
        finite("fz", input.fz)?;
        finite("kappa", input.kappa)?;
        finite("alpha", input.alpha)?;
        finite("gamma", input.gamma)?;
        if !(input.mu_road >= 0.0 && input.mu_road.is_finite()) {
            return Err(TireError::InvalidInput { name: "mu_road", value: input.mu_road, reason: "must be finite and >= 0" });
        }
        Ok(self.forces_unchecked(input))
    }

    /// [`Self::forces`] without the input checks (inputs must be finite); for inner loops.
    pub fn forces_unchecked(&self, input: &SlipInput) -> TireForces {
        if input.fz <= 0.0 {
            return TireForces::default();
        }
        let op = self.operating(input.fz, input.gamma, input.mu_road);
        let (kappa, alpha) = (input.kappa, input.alpha);
        let lon = self.longitudinal_pure(&op, kappa);
        let lat = self.lateral_pure(&op, alpha);
        let (fx, fy, svyk) = match self.combined {
            CombinedSlipMethod::WeightingFunctions => {
                let (gyk, svyk) = self.g_y_kappa(&op, &lat, kappa, alpha);
                (self.g_x_alpha(&op, kappa, alpha) * lon.fx0, gyk * lat.fy0 + svyk, svyk) // 4.E50, 4.E58
            }
            CombinedSlipMethod::FrictionEllipse => {
                let tan_alpha = alpha.tan();
                let sigma = kappa.hypot(tan_alpha);
                let fx_zero = self.longitudinal_pure(&op, 0.0).fx0;
                let fy_zero = self.lateral_pure(&op, 0.0).fy0;
                if sigma == 0.0 {
                    (fx_zero, fy_zero, 0.0)
                } else {
                    let fx_sigma = self.longitudinal_pure(&op, kappa.signum() * sigma).fx0;
                    let fy_sigma = self.lateral_pure(&op, alpha.signum() * sigma.atan()).fy0;
                    let fx = fx_zero + kappa.abs() / sigma * (fx_sigma - fx_zero);
                    let fy = fy_zero + tan_alpha.abs() / sigma * (fy_sigma - fy_zero);
                    (fx, fy, 0.0)
                }
            }
        };
        let mz = self.aligning_moment(&op, &lon, &lat, kappa, alpha, fx, fy - svyk);
        TireForces { fx, fy, mz }
    }

    /// Aligning moment, combined-slip form (eqs. 4.E31-4.E49 pure, 4.E71-4.E78 combined):
    /// Mz = -t Fy' + Mzr + s Fx with the pneumatic trail t and residual torque Mzr read at
    /// the equivalent slip angles alpha_eq = atan(sqrt(tan^2 alpha + (Kx/Ky)^2 kappa^2)) sgn(alpha).
    /// `fy_prime` is Fy without the kappa-induced side force (4.E74).
    #[allow(clippy::too_many_arguments)]
    fn aligning_moment(&self, op: &Operating, lon: &LongitudinalPure, lat: &LateralPure, kappa: f64, alpha: f64, fx: f64, fy_prime: f64) -> f64 {
        let q = &self.props.aligning;
        let s = &self.props.scaling;
        let r0 = self.props.dimension.unloaded_radius;
        let dfz = op.dfz;
        let gamma_z = op.gamma * s.lgaz; // 4.E4
        let lmuy = away_from_zero(op.lmuy);
        let sht = q.qhz1 + q.qhz2 * dfz + (q.qhz3 + q.qhz4 * dfz) * gamma_z; // 4.E35
        let alpha_t = alpha + sht; // 4.E34
        let ky_prime = away_from_zero(lat.ky); // 4.E39 (K'y = Ky + eps)
        let shf = lat.shy + lat.svy / ky_prime; // 4.E38
        let alpha_r = alpha + shf; // 4.E37
        let bt = (q.qbz1 + q.qbz2 * dfz + q.qbz3 * dfz * dfz) * (1.0 + q.qbz4 * gamma_z + q.qbz5 * gamma_z.abs()) * s.lky / lmuy; // 4.E40
        let ct = q.qcz1; // 4.E41
        let dt = op.fz * (q.qdz1 + q.qdz2 * dfz) * (1.0 + q.qdz3 * gamma_z + q.qdz4 * gamma_z * gamma_z) * (r0 / op.fz0) * s.ltr; // 4.E42
        let et = ((q.qez1 + q.qez2 * dfz + q.qez3 * dfz * dfz) * (1.0 + (q.qez4 + q.qez5 * gamma_z) * FRAC_2_PI * (bt * ct * alpha_t).atan())).min(1.0); // 4.E44
        let br = q.qbz9 * s.lky / lmuy + q.qbz10 * lat.by * lat.cy; // 4.E45
        let dr = op.fz * ((q.qdz6 + q.qdz7 * dfz) * s.lres + (q.qdz8 + q.qdz9 * dfz) * gamma_z) * r0 * op.lmuy; // 4.E47
        let stiffness_ratio_kappa = lon.kx / ky_prime * kappa;
        let alpha_t_eq = (alpha_t.tan().hypot(stiffness_ratio_kappa)).atan() * sign0(alpha_t); // 4.E77
        let alpha_r_eq = (alpha_r.tan().hypot(stiffness_ratio_kappa)).atan() * sign0(alpha_r); // 4.E78
        let cos_alpha = alpha.cos();
        let trail = dt * mf_argument(bt, ct, et, alpha_t_eq).cos() * cos_alpha; // 4.E73
        let mzr = dr * (br * alpha_r_eq).atan().cos() * cos_alpha; // 4.E75
        let arm = r0 * (q.ssz1 + q.ssz2 * (fy_prime / op.fz0) + (q.ssz3 + q.ssz4 * dfz) * gamma_z) * s.ls; // 4.E76
        -trail * fy_prime + mzr + arm * fx // 4.E71
    }

    /// Pure longitudinal force Fx0(kappa), N.
    pub fn fx_pure(&self, fz: f64, kappa: f64, mu_road: f64) -> f64 {
        if fz <= 0.0 {
            return 0.0;
        }
        self.longitudinal_pure(&self.operating(fz, 0.0, mu_road), kappa).fx0
    }

    /// Pure lateral force Fy0(alpha, gamma), N.
    pub fn fy_pure(&self, fz: f64, alpha: f64, gamma: f64, mu_road: f64) -> f64 {
        if fz <= 0.0 {
            return 0.0;
        }
        self.lateral_pure(&self.operating(fz, gamma, mu_road), alpha).fy0
    }

    /// Cornering stiffness Ky (eq. 4.E25), N/rad; negative for ISO-convention files.
    pub fn cornering_stiffness(&self, fz: f64, gamma: f64) -> f64 {
        self.lateral_pure(&self.operating(fz, gamma, 1.0), 0.0).ky
    }

    /// Longitudinal slip stiffness Kx (eq. 4.E15), N per unit slip.
    pub fn longitudinal_stiffness(&self, fz: f64) -> f64 {
        self.longitudinal_pure(&self.operating(fz, 0.0, 1.0), 0.0).kx
    }

    /// Lateral friction (peak) coefficient mu_y = Dy/Fz (eq. 4.E23), signed as in the file.
    pub fn lateral_friction(&self, fz: f64, gamma: f64, mu_road: f64) -> f64 {
        self.lateral_pure(&self.operating(fz, gamma, mu_road), 0.0).mu_y
    }

    /// Longitudinal friction (peak) coefficient mu_x = Dx/Fz (eq. 4.E13).
    pub fn longitudinal_friction(&self, fz: f64, mu_road: f64) -> f64 {
        let p = &self.props.longitudinal;
        let op = self.operating(fz, 0.0, mu_road);
        (p.pdx1 + p.pdx2 * op.dfz) * op.lmux
    }
}
