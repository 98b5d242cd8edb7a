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
#![deny(missing_docs)]

use super::tir::TirProperties;
use super::{finite, TireError};
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_2_PI;

/// Small number that keeps denominators away from zero (the epsilon_x, epsilon_y of 4.E16, 4.E26).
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

/// The Magic Formula sine/cosine core `C atan(B x - E (B x - atan(B x)))` (the basic Magic Formula y = D sin(...), Pacejka 2012 section 4.3.1).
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
    /// s = (kappa, tan alpha), |s| = sigma:
    ///
    /// ```text
    /// Fx = Fx0(0) + (|kappa|/sigma)     (Fx0(sgn(kappa) sigma)      - Fx0(0))
    /// Fy = Fy0(0) + (|tan alpha|/sigma) (Fy0(sgn(alpha) atan sigma) - Fy0(0))
    /// ```
    ///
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

/// Load-, camber- and friction-dependent Magic Formula coefficients of one tire at one
/// operating point: computed once by [`MagicFormula::coefficients`] and reused for any slip
/// (the transient slip model needs Kx and Ky before it evaluates the forces).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LoadCoefficients {
    fz: f64,
    fz0: f64,
    dfz: f64,
    gamma_z: f64,
    // Pure Fx (4.E9-4.E18).
    shx: f64,
    cx: f64,
    dx: f64,
    /// Ex for kappa_x >= 0 and < 0 (4.E14, the PEX4 sign term).
    ex_pos: f64,
    ex_neg: f64,
    kx: f64,
    bx: f64,
    svx: f64,
    // Pure Fy (4.E19-4.E30).
    shy: f64,
    cy: f64,
    mu_y: f64,
    dy: f64,
    ey_pos: f64,
    ey_neg: f64,
    ky: f64,
    by: f64,
    svy: f64,
    // Combined Fx (4.E50-4.E57), without the kappa-dependent B factor.
    rbx1_lxal: f64,
    rbx2: f64,
    cxa: f64,
    exa: f64,
    shxa: f64,
    // Combined Fy (4.E58-4.E67).
    dvyk_base: f64,
    rvy4: f64,
    rvy5: f64,
    rvy6: f64,
    lvyka: f64,
    shyk: f64,
    rby1_lyka: f64,
    rby2: f64,
    rby3: f64,
    cyk: f64,
    eyk: f64,
    // Mz (4.E31-4.E49).
    sht: f64,
    shf: f64,
    bt: f64,
    ct: f64,
    dt: f64,
    et_base: f64,
    et_sign: f64,
    br: f64,
    dr: f64,
    s_base: f64,
    s_fy: f64,
    /// Kx/K'y for the equivalent slip angles (4.E77-4.E78).
    kx_over_ky: f64,
}

impl LoadCoefficients {
    /// Normal load used (clamped at 0), N.
    pub fn fz(&self) -> f64 {
        self.fz
    }
    /// Longitudinal slip stiffness Kx (4.E15), N per unit slip.
    pub fn kx(&self) -> f64 {
        self.kx
    }
    /// Cornering stiffness Ky (4.E25), N/rad (negative for ISO-convention files).
    pub fn ky(&self) -> f64 {
        self.ky
    }
    /// Lateral friction coefficient mu_y (4.E23), signed as in the file.
    pub fn mu_y(&self) -> f64 {
        self.mu_y
    }
    /// Longitudinal friction coefficient mu_x = Dx/Fz (4.E13).
    pub fn mu_x(&self) -> f64 {
        if self.fz > 0.0 {
            self.dx / self.fz
        } else {
            0.0
        }
    }

    /// Pure longitudinal force Fx0(kappa) (4.E9), N.
    #[inline]
    pub fn fx0(&self, kappa: f64) -> f64 {
        let kappa_x = kappa + self.shx; // 4.E10
        let ex = if kappa_x >= 0.0 { self.ex_pos } else { self.ex_neg };
        self.dx * mf_argument(self.bx, self.cx, ex, kappa_x).sin() + self.svx
    }

    /// Pure lateral force Fy0(alpha) (4.E19), N.
    #[inline]
    pub fn fy0(&self, alpha: f64) -> f64 {
        let alpha_y = alpha + self.shy; // 4.E20
        let ey = if alpha_y >= 0.0 { self.ey_pos } else { self.ey_neg };
        self.dy * mf_argument(self.by, self.cy, ey, alpha_y).sin() + self.svy
    }

    /// G_x,alpha (4.E51).
    #[inline]
    fn g_x_alpha(&self, kappa: f64, alpha: f64) -> f64 {
        if self.rbx1_lxal == 0.0 || self.cxa == 0.0 {
            return 1.0;
        }
        let bxa = self.rbx1_lxal / (self.rbx2 * kappa).hypot(1.0); // 4.E54, cos(atan x) = 1/sqrt(1+x^2)
        let g0 = mf_argument(bxa, self.cxa, self.exa, self.shxa).cos(); // 4.E52
        mf_argument(bxa, self.cxa, self.exa, alpha + self.shxa).cos() / away_from_zero(g0)
    }

    /// (G_y,kappa, SV_y,kappa) (4.E59, 4.E66).
    #[inline]
    fn g_y_kappa(&self, kappa: f64, alpha: f64) -> (f64, f64) {
        let svyk = if self.dvyk_base == 0.0 {
            0.0
        } else {
            self.dvyk_base / (self.rvy4 * alpha).hypot(1.0) * (self.rvy5 * (self.rvy6 * kappa).atan()).sin() * self.lvyka
        };
        if self.rby1_lyka == 0.0 || self.cyk == 0.0 {
            return (1.0, svyk);
        }
        let byk = self.rby1_lyka / (self.rby2 * (alpha - self.rby3)).hypot(1.0); // 4.E62
        let g0 = mf_argument(byk, self.cyk, self.eyk, self.shyk).cos(); // 4.E60
        (mf_argument(byk, self.cyk, self.eyk, kappa + self.shyk).cos() / away_from_zero(g0), svyk)
    }

    /// Aligning moment, combined-slip form (4.E71-4.E78); `fy_prime` = Fy - SV_y,kappa.
    #[inline]
    fn aligning_moment(&self, kappa: f64, alpha: f64, fx: f64, fy_prime: f64) -> f64 {
        let alpha_t = alpha + self.sht; // 4.E34
        let alpha_r = alpha + self.shf; // 4.E37
        let et = (self.et_base * (1.0 + self.et_sign * (self.bt * self.ct * alpha_t).atan())).min(1.0); // 4.E44
        let r = self.kx_over_ky * kappa;
        // sgn(0) taken as +1 here (not 0): trail and residual torque are even in the equivalent
        // angle, so this keeps Mz continuous across alpha_t = 0 when kappa != 0.
        let alpha_t_eq = alpha_t.tan().hypot(r).atan().copysign(alpha_t); // 4.E77
        let alpha_r_eq = alpha_r.tan().hypot(r).atan().copysign(alpha_r); // 4.E78
        let cos_alpha = alpha.cos();
        let trail = self.dt * mf_argument(self.bt, self.ct, et, alpha_t_eq).cos() * cos_alpha; // 4.E73
        let mzr = self.dr / (self.br * alpha_r_eq).hypot(1.0) * cos_alpha; // 4.E75, cos(atan x) = 1/sqrt(1+x^2)
        let arm = self.s_base + self.s_fy * fy_prime; // 4.E76
        -trail * fy_prime + mzr + arm * fx // 4.E71
    }
}

/// The Magic Formula tire: coefficients from a `.tir` file and the combined-slip method.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MagicFormula {
    /// The `.tir` coefficients.
    pub props: TirProperties,
    /// How pure-slip forces combine.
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

    /// Coefficients at load `fz` (N, clamped at 0), camber `gamma` (rad) and road friction
    /// `mu_road` (inputs assumed finite).
    pub fn coefficients(&self, fz: f64, gamma: f64, mu_road: f64) -> LoadCoefficients {
        let pr = &self.props;
        let (l, y, q, s) = (&pr.longitudinal, &pr.lateral, &pr.aligning, &pr.scaling);
        let r0 = pr.dimension.unloaded_radius;
        let fz0 = pr.nominal_load(); // 4.E1
        let fz = fz.max(0.0);
        let dfz = (fz - fz0) / fz0; // 4.E2a
        let lmux = s.lmux * mu_road;
        let lmuy = s.lmuy * mu_road;
        // Pure Fx.
        let shx = (l.phx1 + l.phx2 * dfz) * s.lhx; // 4.E17
        let cx = l.pcx1 * s.lcx; // 4.E11
        let dx = (l.pdx1 + l.pdx2 * dfz) * lmux * fz; // 4.E12-13
        let ex_load = (l.pex1 + l.pex2 * dfz + l.pex3 * dfz * dfz) * s.lex; // 4.E14
        let kx = fz * (l.pkx1 + l.pkx2 * dfz) * (l.pkx3 * dfz).exp() * s.lkx; // 4.E15
        let bx = kx / away_from_zero(cx * dx); // 4.E16
        let svx = fz * (l.pvx1 + l.pvx2 * dfz) * s.lvx * lmux; // 4.E18
        // Pure Fy.
        let gamma_y = gamma * s.lgay; // 4.E4
        let shy = (y.phy1 + y.phy2 * dfz) * s.lhy + y.phy3 * gamma_y; // 4.E27
        let cy = y.pcy1 * s.lcy; // 4.E21
        let mu_y = (y.pdy1 + y.pdy2 * dfz) * (1.0 - y.pdy3 * gamma_y * gamma_y) * lmuy; // 4.E23
        let dy = mu_y * fz; // 4.E22
        let ey_load = (y.pey1 + y.pey2 * dfz) * s.ley;
        let ey_sign = y.pey3 + y.pey4 * gamma_y; // 4.E24
        let ky = y.pky1 * fz0 * (2.0 * (fz / (y.pky2 * fz0)).atan()).sin() * (1.0 - y.pky3 * gamma_y.abs()) * s.lky; // 4.E25
        let by = ky / away_from_zero(cy * dy); // 4.E26
        let svy = fz * ((y.pvy1 + y.pvy2 * dfz) * s.lvy + (y.pvy3 + y.pvy4 * dfz) * gamma_y) * lmuy; // 4.E29
        // Mz.
        let gamma_z = gamma * s.lgaz;
        let lmuy_safe = away_from_zero(lmuy);
        let ky_prime = away_from_zero(ky); // 4.E39
        let bt = (q.qbz1 + q.qbz2 * dfz + q.qbz3 * dfz * dfz) * (1.0 + q.qbz4 * gamma_z + q.qbz5 * gamma_z.abs()) * s.lky / lmuy_safe; // 4.E40
        LoadCoefficients {
            fz,
            fz0,
            dfz,
            gamma_z,
            shx,
            cx,
            dx,
            ex_pos: (ex_load * (1.0 - l.pex4)).min(1.0),
            ex_neg: (ex_load * (1.0 + l.pex4)).min(1.0),
            kx,
            bx,
            svx,
            shy,
            cy,
            mu_y,
            dy,
            ey_pos: (ey_load * (1.0 - ey_sign)).min(1.0),
            ey_neg: (ey_load * (1.0 + ey_sign)).min(1.0),
            ky,
            by,
            svy,
            rbx1_lxal: l.rbx1 * s.lxal,
            rbx2: l.rbx2,
            cxa: l.rcx1, // 4.E55
            exa: (l.rex1 + l.rex2 * dfz).min(1.0), // 4.E56
            shxa: l.rhx1, // 4.E57
            dvyk_base: mu_y * fz * (y.rvy1 + y.rvy2 * dfz + y.rvy3 * gamma), // 4.E67
            rvy4: y.rvy4,
            rvy5: y.rvy5,
            rvy6: y.rvy6,
            lvyka: s.lvyka,
            shyk: y.rhy1 + y.rhy2 * dfz, // 4.E65
            rby1_lyka: y.rby1 * s.lyka,
            rby2: y.rby2,
            rby3: y.rby3,
            cyk: y.rcy1, // 4.E63
            eyk: (y.rey1 + y.rey2 * dfz).min(1.0), // 4.E64
            sht: q.qhz1 + q.qhz2 * dfz + (q.qhz3 + q.qhz4 * dfz) * gamma_z, // 4.E35
            shf: shy + svy / ky_prime, // 4.E38
            bt,
            ct: q.qcz1, // 4.E41
            dt: fz * (q.qdz1 + q.qdz2 * dfz) * (1.0 + q.qdz3 * gamma_z + q.qdz4 * gamma_z * gamma_z) * (r0 / fz0) * s.ltr, // 4.E42
            et_base: q.qez1 + q.qez2 * dfz + q.qez3 * dfz * dfz, // 4.E44
            et_sign: (q.qez4 + q.qez5 * gamma_z) * FRAC_2_PI,
            br: q.qbz9 * s.lky / lmuy_safe + q.qbz10 * by * cy, // 4.E45
            dr: fz * ((q.qdz6 + q.qdz7 * dfz) * s.lres + (q.qdz8 + q.qdz9 * dfz) * gamma_z) * r0 * lmuy, // 4.E47
            s_base: r0 * (q.ssz1 + (q.ssz3 + q.ssz4 * dfz) * gamma_z) * s.ls, // 4.E76
            s_fy: r0 * q.ssz2 / fz0 * s.ls,
            kx_over_ky: kx / ky_prime,
        }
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
        let c = self.coefficients(input.fz, input.gamma, input.mu_road);
        self.forces_with(&c, input.kappa, input.alpha)
    }

    /// Forces at slip (kappa, alpha) with precomputed coefficients.
    pub fn forces_with(&self, c: &LoadCoefficients, kappa: f64, alpha: f64) -> TireForces {
        if c.fz <= 0.0 {
            return TireForces::default();
        }
        let (fx, fy, svyk) = match self.combined {
            CombinedSlipMethod::WeightingFunctions => {
                let (gyk, svyk) = c.g_y_kappa(kappa, alpha);
                (c.g_x_alpha(kappa, alpha) * c.fx0(kappa), gyk * c.fy0(alpha) + svyk, svyk) // 4.E50, 4.E58
            }
            CombinedSlipMethod::FrictionEllipse => {
                let tan_alpha = alpha.tan();
                let sigma = kappa.hypot(tan_alpha);
                let fx_zero = if c.shx == 0.0 { c.svx } else { c.fx0(0.0) };
                let fy_zero = if c.shy == 0.0 { c.svy } else { c.fy0(0.0) };
                if sigma == 0.0 {
                    (fx_zero, fy_zero, 0.0)
                } else {
                    let fx_sigma = c.fx0(kappa.signum() * sigma);
                    let fy_sigma = c.fy0(alpha.signum() * sigma.atan());
                    let fx = fx_zero + kappa.abs() / sigma * (fx_sigma - fx_zero);
                    let fy = fy_zero + tan_alpha.abs() / sigma * (fy_sigma - fy_zero);
                    (fx, fy, 0.0)
                }
            }
        };
        let mz = c.aligning_moment(kappa, alpha, fx, fy - svyk);
        TireForces { fx, fy, mz }
    }

    /// Pure longitudinal force Fx0(kappa), N.
    pub fn fx_pure(&self, fz: f64, kappa: f64, mu_road: f64) -> f64 {
        if fz <= 0.0 {
            return 0.0;
        }
        self.coefficients(fz, 0.0, mu_road).fx0(kappa)
    }

    /// Pure lateral force Fy0(alpha, gamma), N.
    pub fn fy_pure(&self, fz: f64, alpha: f64, gamma: f64, mu_road: f64) -> f64 {
        if fz <= 0.0 {
            return 0.0;
        }
        self.coefficients(fz, gamma, mu_road).fy0(alpha)
    }

    /// Cornering stiffness Ky (eq. 4.E25), N/rad; negative for ISO-convention files.
    pub fn cornering_stiffness(&self, fz: f64, gamma: f64) -> f64 {
        self.coefficients(fz, gamma, 1.0).ky
    }

    /// Longitudinal slip stiffness Kx (eq. 4.E15), N per unit slip.
    pub fn longitudinal_stiffness(&self, fz: f64) -> f64 {
        self.coefficients(fz, 0.0, 1.0).kx
    }

    /// Lateral friction (peak) coefficient mu_y = Dy/Fz (eq. 4.E23), signed as in the file.
    pub fn lateral_friction(&self, fz: f64, gamma: f64, mu_road: f64) -> f64 {
        self.coefficients(fz, gamma, mu_road).mu_y
    }

    /// Longitudinal friction (peak) coefficient mu_x = Dx/Fz (eq. 4.E13).
    pub fn longitudinal_friction(&self, fz: f64, mu_road: f64) -> f64 {
        let l = &self.props.longitudinal;
        let fz0 = self.props.nominal_load();
        (l.pdx1 + l.pdx2 * (fz.max(0.0) - fz0) / fz0) * self.props.scaling.lmux * mu_road
    }
}
