//! Vehicle parameters of the static roll-plane model (thesis Table 3.1 plus cited open
//! defaults). The defaults live in `data/vehicle_static.toml`, where every value cites its
//! source; [`VehicleParams::default`] parses that file (embedded at compile time) and
//! [`VehicleParams::load`] reads a user's own file of the same layout.
#![forbid(unsafe_code)]

use super::RolloverError;
use serde::{Deserialize, Serialize};

/// The default vehicle file (sources cited per value inside).
pub const DEFAULT_VEHICLE_TOML: &str = include_str!("../../data/vehicle_static.toml");

/// Torsional compliance with lash and an ideal hysteresis band (thesis Fig. 3.4): tractor
/// frame (K_t) or fifth wheel + trailer structure (K_c).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TorsionParams {
    /// Linear torsional stiffness beyond the lash, N m/rad.
    pub stiffness_nm_per_rad: f64,
    /// Half-width of the free play (torque 0 for |twist| < lash), rad.
    pub lash_rad: f64,
    /// Half-width of the hysteresis (friction) band about the elastic backbone, N m.
    pub friction_nm: f64,
    /// Twist over which the torque approaches the band envelope after a reversal, rad.
    pub decay_rad: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TractorParams {
    /// Tractor sprung weight, N (Table 3.1), split between the two tractor roll planes by
    /// the lever rule about the front axle and tandem centre.
    pub sprung_weight_n: f64,
    /// Front axle to tandem centre, m (Table 3.1).
    pub wheel_base_m: f64,
    pub sprung_cg_behind_front_axle_m: f64,
    /// Sprung c.g. height above ground (both tractor sprung weights), m.
    pub sprung_cg_height_m: f64,
    /// Height of the frame at which the shear force W_v acts, m.
    pub frame_height_m: f64,
    pub fifth_wheel_ahead_of_tandem_m: f64,
    /// Fifth-wheel (coupling) height above ground, m.
    pub fifth_wheel_height_m: f64,
    pub frame_torsion: TorsionParams,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrailerParams {
    /// Empty tank-semitrailer sprung weight W_3, N (Table 3.1).
    pub empty_sprung_weight_n: f64,
    /// Height of the empty structure's c.g. above ground, m.
    pub sprung_cg_height_m: f64,
    pub structure_cg_behind_kingpin_m: f64,
    pub kingpin_to_axle_group_m: f64,
    /// Tank front (start of the first compartment) ahead of the kingpin, m.
    pub tank_front_ahead_of_kingpin_m: f64,
    /// Tank length, m (Table 3.1).
    pub tank_length_m: f64,
    /// Height of the lowest point of the tank cross-section (tank-frame origin) above ground, m.
    pub tank_bottom_height_m: f64,
    pub fifth_wheel_torsion: TorsionParams,
}

/// One composite axle (thesis Fig. 3.1): tires, suspension and roll centre of a group of
/// axles with similar suspensions.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AxleParams {
    pub name: String,
    /// Number of real axles lumped into this composite axle (documentation; the rates and
    /// weights given are already the composite ones).
    pub axle_count: u32,
    /// Unsprung weight W_ui, N.
    pub unsprung_weight_n: f64,
    /// Height of the unsprung c.g. above ground H_ui, m.
    pub unsprung_cg_height_m: f64,
    /// Effective tire radius R_i, m (eq. 3.6).
    pub tire_radius_m: f64,
    /// Roll-centre height above ground H_ri, m.
    pub roll_centre_height_m: f64,
    /// Half the lateral spring spread s_i, m.
    pub spring_half_spread_m: f64,
    /// Half track of the inner tires b_i, m.
    pub inner_half_track_m: f64,
    /// Dual tire spacing d_i, m; 0 = single tires (one per side).
    pub dual_spacing_m: f64,
    /// Vertical spring rate KT per tire, N/m (linear).
    pub tire_vertical_n_per_m: f64,
    /// Lateral spring rate KY per tire, N/m (linear).
    pub tire_lateral_n_per_m: f64,
    /// Camber roll-moment stiffness KOVT per outboard tire, N m/rad.
    pub tire_camber_moment_nm_per_rad: f64,
    /// Composite spring backbone per side: (compression m, force N; negative = tension),
    /// strictly increasing compression; linear between points and beyond the ends (end
    /// slopes). The lash is a zero-force stretch at the force reversal.
    pub spring_table: Vec<[f64; 2]>,
    /// Half-width of the interleaf-friction band per side, N.
    pub spring_friction_n: f64,
    /// Deflection over which the force approaches the friction envelope, m.
    pub spring_decay_m: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CargoParams {
    /// Density of the variable-load mode (mass proportional to fill), kg/m3.
    pub variable_load_density_kg_m3: f64,
    /// Cargo mass of the constant-load mode (density = mass / (fill x volume)), kg.
    pub constant_load_mass_kg: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SolverParams {
    /// Increment of the trailer sprung roll angle, rad (thesis 3.3).
    pub roll_increment_rad: f64,
    /// Give up (no lift-off found) beyond this trailer roll angle, rad.
    pub max_trailer_roll_rad: f64,
    /// Newton tolerance on the scaled residual.
    pub newton_tolerance: f64,
}

/// The whole vehicle of the static roll-plane model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct VehicleParams {
    pub tractor: TractorParams,
    pub trailer: TrailerParams,
    pub cargo: CargoParams,
    pub solver: SolverParams,
    /// Tractor front, tractor rear, trailer.
    pub axles: Vec<AxleParams>,
}

impl Default for VehicleParams {
    fn default() -> Self {
        // The embedded file is checked by the test `default_vehicle_file_is_valid`.
        Self::from_toml_str(DEFAULT_VEHICLE_TOML, "data/vehicle_static.toml (embedded)")
            .expect("embedded data/vehicle_static.toml must parse and validate")
    }
}

fn check(what: &'static str, value: f64, ok: bool, reason: &'static str) -> Result<(), RolloverError> {
    if !value.is_finite() {
        return Err(RolloverError::NonFinite { what, value });
    }
    if !ok {
        return Err(RolloverError::InvalidParameter { what, value, reason });
    }
    Ok(())
}

impl VehicleParams {
    /// Parse a TOML vehicle file; `origin` names it in errors.
    pub fn from_toml_str(text: &str, origin: &str) -> Result<Self, RolloverError> {
        let p: VehicleParams = toml::from_str(text)
            .map_err(|e| RolloverError::ParameterFile { path: origin.to_string(), reason: e.to_string() })?;
        p.validate()?;
        Ok(p)
    }

    /// Read a TOML vehicle file from disk.
    pub fn load(path: &std::path::Path) -> Result<Self, RolloverError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| RolloverError::ParameterFile { path: path.display().to_string(), reason: e.to_string() })?;
        Self::from_toml_str(&text, &path.display().to_string())
    }

    /// Check every number for finiteness and physical range.
    pub fn validate(&self) -> Result<(), RolloverError> {
        let t = &self.tractor;
        check("tractor.sprung_weight_n", t.sprung_weight_n, t.sprung_weight_n > 0.0, "must be > 0")?;
        check("tractor.wheel_base_m", t.wheel_base_m, t.wheel_base_m > 0.0, "must be > 0")?;
        check("tractor.sprung_cg_behind_front_axle_m", t.sprung_cg_behind_front_axle_m,
            (0.0..=t.wheel_base_m).contains(&t.sprung_cg_behind_front_axle_m), "must lie between the axles")?;
        check("tractor.sprung_cg_height_m", t.sprung_cg_height_m, t.sprung_cg_height_m > 0.0, "must be > 0")?;
        check("tractor.frame_height_m", t.frame_height_m, t.frame_height_m > 0.0, "must be > 0")?;
        check("tractor.fifth_wheel_ahead_of_tandem_m", t.fifth_wheel_ahead_of_tandem_m,
            (0.0..t.wheel_base_m).contains(&t.fifth_wheel_ahead_of_tandem_m), "must lie between the axles")?;
        check("tractor.fifth_wheel_height_m", t.fifth_wheel_height_m, t.fifth_wheel_height_m > 0.0, "must be > 0")?;
        check_torsion("tractor.frame_torsion", &t.frame_torsion)?;
        let r = &self.trailer;
        check("trailer.empty_sprung_weight_n", r.empty_sprung_weight_n, r.empty_sprung_weight_n > 0.0, "must be > 0")?;
        check("trailer.sprung_cg_height_m", r.sprung_cg_height_m, r.sprung_cg_height_m > 0.0, "must be > 0")?;
        check("trailer.kingpin_to_axle_group_m", r.kingpin_to_axle_group_m, r.kingpin_to_axle_group_m > 0.0, "must be > 0")?;
        check("trailer.structure_cg_behind_kingpin_m", r.structure_cg_behind_kingpin_m,
            (0.0..=r.kingpin_to_axle_group_m).contains(&r.structure_cg_behind_kingpin_m),
            "must lie between kingpin and axle group")?;
        check("trailer.tank_front_ahead_of_kingpin_m", r.tank_front_ahead_of_kingpin_m,
            r.tank_front_ahead_of_kingpin_m.is_finite(), "must be finite")?;
        check("trailer.tank_length_m", r.tank_length_m, r.tank_length_m > 0.0, "must be > 0")?;
        check("trailer.tank_bottom_height_m", r.tank_bottom_height_m, r.tank_bottom_height_m > 0.0, "must be > 0")?;
        check_torsion("trailer.fifth_wheel_torsion", &r.fifth_wheel_torsion)?;
        let c = &self.cargo;
        check("cargo.variable_load_density_kg_m3", c.variable_load_density_kg_m3, c.variable_load_density_kg_m3 > 0.0, "must be > 0")?;
        check("cargo.constant_load_mass_kg", c.constant_load_mass_kg, c.constant_load_mass_kg > 0.0, "must be > 0")?;
        let s = &self.solver;
        check("solver.roll_increment_rad", s.roll_increment_rad, s.roll_increment_rad > 0.0 && s.roll_increment_rad < 0.05, "must be in (0, 0.05)")?;
        check("solver.max_trailer_roll_rad", s.max_trailer_roll_rad, s.max_trailer_roll_rad > s.roll_increment_rad && s.max_trailer_roll_rad < 1.0, "must be in (increment, 1)")?;
        check("solver.newton_tolerance", s.newton_tolerance, s.newton_tolerance > 0.0 && s.newton_tolerance < 1e-3, "must be in (0, 1e-3)")?;
        if self.axles.len() != 3 {
            return Err(RolloverError::InvalidParameter { what: "axles (count)", value: self.axles.len() as f64, reason: "need exactly 3 composite axles: tractor front, tractor rear, trailer" });
        }
        for a in &self.axles {
            check("axles.unsprung_weight_n", a.unsprung_weight_n, a.unsprung_weight_n >= 0.0, "must be >= 0")?;
            check("axles.unsprung_cg_height_m", a.unsprung_cg_height_m, a.unsprung_cg_height_m > 0.0, "must be > 0")?;
            check("axles.tire_radius_m", a.tire_radius_m, a.tire_radius_m > 0.0, "must be > 0")?;
            check("axles.roll_centre_height_m", a.roll_centre_height_m, a.roll_centre_height_m > 0.0, "must be > 0")?;
            check("axles.spring_half_spread_m", a.spring_half_spread_m, a.spring_half_spread_m > 0.0, "must be > 0")?;
            check("axles.inner_half_track_m", a.inner_half_track_m, a.inner_half_track_m > 0.0, "must be > 0")?;
            check("axles.dual_spacing_m", a.dual_spacing_m, a.dual_spacing_m >= 0.0, "must be >= 0")?;
            check("axles.tire_vertical_n_per_m", a.tire_vertical_n_per_m, a.tire_vertical_n_per_m > 0.0, "must be > 0")?;
            check("axles.tire_lateral_n_per_m", a.tire_lateral_n_per_m, a.tire_lateral_n_per_m > 0.0, "must be > 0")?;
            check("axles.tire_camber_moment_nm_per_rad", a.tire_camber_moment_nm_per_rad, a.tire_camber_moment_nm_per_rad >= 0.0, "must be >= 0")?;
            check("axles.spring_friction_n", a.spring_friction_n, a.spring_friction_n >= 0.0, "must be >= 0")?;
            check("axles.spring_decay_m", a.spring_decay_m, a.spring_decay_m > 0.0, "must be > 0")?;
            super::hysteresis::Table::new(&a.spring_table, "axles.spring_table")?;
            let last = a.spring_table.last().map(|p| p[1]).unwrap_or(0.0);
            check("axles.spring_table (last force)", last, last > 0.0, "the backbone must reach a positive force")?;
        }
        Ok(())
    }

    /// Multiply every stiffness (springs, tire vertical and lateral, torsion) by `factor` and
    /// remove all lash and friction: the rigid limit used by the tests (threshold -> half
    /// track / c.g. height). The camber stiffness KOVT is left as is, so its moment KOVT θu
    /// vanishes with the roll (a scaled KOVT would model a rigid tire of finite width, which
    /// tips about its outer edge rather than its centre).
    pub fn stiffened(&self, factor: f64) -> Self {
        let mut p = self.clone();
        for t in [&mut p.tractor.frame_torsion, &mut p.trailer.fifth_wheel_torsion] {
            t.stiffness_nm_per_rad *= factor;
            t.lash_rad = 0.0;
            t.friction_nm = 0.0;
        }
        for a in &mut p.axles {
            a.tire_vertical_n_per_m *= factor;
            a.tire_lateral_n_per_m *= factor;
            a.spring_friction_n = 0.0;
            // keep the static force the same: scale the force axis, remove the lash stretch
            let k = a.spring_table.windows(2).map(|w| (w[1][1] - w[0][1]) / (w[1][0] - w[0][0])).fold(0.0, f64::max);
            a.spring_table = vec![[-1.0, -k * factor], [1.0, k * factor]];
        }
        p
    }
}

fn check_torsion(what: &'static str, t: &TorsionParams) -> Result<(), RolloverError> {
    check(what, t.stiffness_nm_per_rad, t.stiffness_nm_per_rad > 0.0, "stiffness must be > 0")?;
    check(what, t.lash_rad, t.lash_rad >= 0.0 && t.lash_rad < 0.2, "lash must be in [0, 0.2) rad")?;
    check(what, t.friction_nm, t.friction_nm >= 0.0, "friction must be >= 0")?;
    check(what, t.decay_rad, t.decay_rad > 0.0, "decay must be > 0")?;
    Ok(())
}
