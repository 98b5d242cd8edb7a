//! The static model's vehicle, derived from the one vehicle description
//! ([`crate::vehicle::params::VehicleParams`], the real axles of the dynamic model): three
//! composite axles as the thesis forms them (sec. 3.2: "axles with similar suspensions are
//! grouped into a composite axle"), tractor front, tractor rear and trailer, with the weights
//! and rates of each group summed, and the roll-plane data of
//! [`crate::vehicle::params::RollPlaneParams`].
//!
//! Heights here are those of the description: springs at their free (top-of-lash) length.
//! [`crate::rollover::RollPlaneModel::new`] settles them under the load.
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::hysteresis::Table;
use super::RolloverError;
use crate::vehicle::params::{AxleParams, RollPlaneCargoParams, RollPlaneSolverParams, TorsionParams, Body, VehicleParams};
use crate::STANDARD_GRAVITY as G;

/// Tensile deflection at which the composite backbone's tension point is placed, m (the
/// table extrapolates linearly beyond it).
const TENSION_POINT: f64 = -0.1;

/// The tractor in the roll plane (thesis Fig. 3.1, sprung weights 1 and 2).
#[derive(Debug, Clone, PartialEq)]
pub struct TractorPlane {
    /// Tractor sprung weight, N, split between the two tractor roll planes by the lever rule
    /// about the front axle and the rear group's centre.
    pub sprung_weight_n: f64,
    /// Front axle to the rear group's centre, m.
    pub wheel_base_m: f64,
    /// Sprung c.g. behind the front axle, m.
    pub sprung_cg_behind_front_axle_m: f64,
    /// Sprung c.g. height above ground (both tractor sprung weights), m.
    pub sprung_cg_height_m: f64,
    /// Height of the frame at which the shear force W_v acts, m.
    pub frame_height_m: f64,
    /// Fifth wheel ahead of the rear group's centre, m.
    pub fifth_wheel_ahead_of_tandem_m: f64,
    /// Fifth-wheel (coupling) height above ground, m.
    pub fifth_wheel_height_m: f64,
    /// Frame torsion K_t between the two tractor roll planes.
    pub frame_torsion: TorsionParams,
}

/// The tank semitrailer in the roll plane (sprung weight 3).
#[derive(Debug, Clone, PartialEq)]
pub struct TrailerPlane {
    /// Empty tank-semitrailer sprung weight W_3, N.
    pub empty_sprung_weight_n: f64,
    /// Height of the empty structure's c.g. above ground, m.
    pub sprung_cg_height_m: f64,
    /// Empty structure's c.g. behind the kingpin, m.
    pub structure_cg_behind_kingpin_m: f64,
    /// Kingpin to the axle group's centre, m.
    pub kingpin_to_axle_group_m: f64,
    /// Tank front (start of the first compartment) ahead of the kingpin, m.
    pub tank_front_ahead_of_kingpin_m: f64,
    /// Tank length, m.
    pub tank_length_m: f64,
    /// Height of the lowest point of the tank cross-section (tank-frame origin), m.
    pub tank_bottom_height_m: f64,
    /// Fifth wheel + trailer structure torsion K_c.
    pub fifth_wheel_torsion: TorsionParams,
}

/// One composite axle (thesis Fig. 3.1): the tires, suspension and roll centre of a group of
/// real axles, rates and weights summed over the group.
#[derive(Debug, Clone, PartialEq)]
pub struct CompositeAxle {
    /// Names of the real axles, joined by " + ".
    pub name: String,
    /// Number of real axles in the group.
    pub axle_count: usize,
    /// Unsprung weight W_ui (sum over the group), N.
    pub unsprung_weight_n: f64,
    /// Free (unloaded) tire radius, m; the loaded one R_i follows from the tire compression.
    pub free_tire_radius_m: f64,
    /// Roll-centre height above ground H_ri, m.
    pub roll_centre_height_m: f64,
    /// Half the lateral spring spread s_i, m.
    pub spring_half_spread_m: f64,
    /// Half track of the inner tires b_i, m.
    pub inner_half_track_m: f64,
    /// Dual tire spacing d_i, m; 0 = one tire per side.
    pub dual_spacing_m: f64,
    /// Vertical spring rate KT per composite tire (the group's tires at that position), N/m.
    pub tire_vertical_n_per_m: f64,
    /// Lateral spring rate KY per composite tire, N/m.
    pub tire_lateral_n_per_m: f64,
    /// Camber roll-moment stiffness KOVT per composite outboard tire, N m/rad.
    pub tire_camber_moment_nm_per_rad: f64,
    /// Composite spring backbone per side: (compression from the free length m, force N;
    /// negative = tension), strictly increasing compression; the lash is a zero-force stretch.
    pub spring_table: Vec<[f64; 2]>,
    /// Half-width of the interleaf-friction band per side, N.
    pub spring_friction_n: f64,
    /// Deflection over which the force approaches the friction envelope, m.
    pub spring_decay_m: f64,
}

/// The static model's vehicle: the three composite axles and the roll-plane data.
#[derive(Debug, Clone, PartialEq)]
pub struct RollPlaneVehicle {
    /// Tractor sprung weights and frame.
    pub tractor: TractorPlane,
    /// Trailer sprung weight, tank and fifth wheel.
    pub trailer: TrailerPlane,
    /// Cargo of the load modes.
    pub cargo: RollPlaneCargoParams,
    /// Solver options.
    pub solver: RollPlaneSolverParams,
    /// Tractor front, tractor rear, trailer.
    pub axles: [CompositeAxle; 3],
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

fn group_error(axle: &AxleParams, reason: &'static str) -> RolloverError {
    RolloverError::AxleGroup { axle: axle.name.clone(), reason }
}

/// The three axle groups, indices into `p.axles`: the first tractor axle, the other tractor
/// axles (the tandem), every trailer axle.
fn axle_groups(p: &VehicleParams) -> Result<[Vec<usize>; 3], RolloverError> {
    let tractor: Vec<usize> = (0..p.axles.len()).filter(|&i| p.axles[i].unit == Body::Tractor).collect();
    let trailer: Vec<usize> = (0..p.axles.len()).filter(|&i| p.axles[i].unit == Body::Trailer).collect();
    let Some((&front, rear)) = tractor.split_first() else {
        return Err(RolloverError::InvalidParameter { what: "tractor axles (count)", value: 0.0, reason: "need a front and a rear tractor axle" });
    };
    if rear.is_empty() {
        return Err(group_error(&p.axles[front], "the tractor needs a rear axle behind the front one"));
    }
    if trailer.is_empty() {
        return Err(RolloverError::InvalidParameter { what: "trailer axles (count)", value: 0.0, reason: "need at least one trailer axle" });
    }
    if p.tandems.iter().any(|(f, _)| *f == front) {
        return Err(group_error(&p.axles[front], "the front tractor axle must not be part of a tandem (it is its own composite axle)"));
    }
    Ok([vec![front], rear.to_vec(), trailer])
}

/// Composite backbone of `n` identical springs (one side): tension at the rebound rate below
/// the free length, zero through the lash, the table beyond it.
fn composite_spring_table(a: &AxleParams, n: f64) -> Vec<[f64; 2]> {
    let sp = &a.spring;
    let mut table = vec![[TENSION_POINT, TENSION_POINT * n * sp.rebound_rate]];
    if sp.lash > 0.0 {
        table.push([0.0, 0.0]);
    }
    table.extend(sp.table.iter().map(|&(d, f)| [sp.lash + d, n * f]));
    table
}

fn composite_axle(p: &VehicleParams, group: &[usize]) -> Result<CompositeAxle, RolloverError> {
    let a0 = &p.axles[group[0]];
    for &i in &group[1..] {
        let a = &p.axles[i];
        let same = a.spring == a0.spring && a.track == a0.track && a.spring_spread == a0.spring_spread && a.roll_centre_height == a0.roll_centre_height && a.tires_per_wheel_end == a0.tires_per_wheel_end;
        if !same {
            return Err(group_error(a, "the axles of a composite group need the same spring, track, spring spread, roll centre and tires (thesis 3.2: similar suspensions)"));
        }
    }
    let n = group.len() as f64;
    let rp = &p.roll_plane;
    // duals resolved into two tires at +-d/2 about the wheel-end centre, or lumped there
    let (tires_per_position, dual_spacing) = match a0.tires_per_wheel_end {
        1 => (1.0, 0.0),
        2 if rp.dual_spacing > 0.0 => (1.0, rp.dual_spacing),
        2 => (2.0, 0.0),
        k => return Err(RolloverError::InvalidParameter { what: "tires_per_wheel_end", value: k as f64, reason: "the roll-plane model takes 1 (single) or 2 (duals)" }),
    };
    // Table 3.1 rates are per tire; a composite tire stands for the group's tires at its position
    let per_position = n * tires_per_position;
    Ok(CompositeAxle {
        name: group.iter().map(|&i| p.axles[i].name.as_str()).collect::<Vec<_>>().join(" + "),
        axle_count: group.len(),
        unsprung_weight_n: group.iter().map(|&i| p.axles[i].unsprung_mass * G).sum(),
        free_tire_radius_m: p.tire.free_radius,
        roll_centre_height_m: a0.roll_centre_height,
        spring_half_spread_m: 0.5 * a0.spring_spread,
        inner_half_track_m: 0.5 * (a0.track - dual_spacing),
        dual_spacing_m: dual_spacing,
        tire_vertical_n_per_m: p.tire.vertical_stiffness * per_position,
        tire_lateral_n_per_m: rp.tire_lateral_stiffness * per_position,
        tire_camber_moment_nm_per_rad: rp.tire_camber_stiffness * per_position,
        spring_table: composite_spring_table(a0, n),
        spring_friction_n: n * a0.spring.coulomb_friction,
        spring_decay_m: a0.spring.friction_decay,
    })
}

fn mean_x(p: &VehicleParams, group: &[usize]) -> f64 {
    group.iter().map(|&i| p.axles[i].x).sum::<f64>() / group.len() as f64
}

impl RollPlaneVehicle {
    /// The static model's vehicle of `p` (thesis 3.2): the first tractor axle is the tractor
    /// front composite axle, the other tractor axles the tractor rear, every trailer axle the
    /// trailer one. Errors name the offending axle or value.
    pub fn from_vehicle(p: &VehicleParams) -> Result<Self, RolloverError> {
        p.validate()?;
        let groups = axle_groups(p)?;
        let [front, rear, trailer] = &groups;
        let front_x = mean_x(p, front);
        let rear_x = mean_x(p, rear);
        let rp = &p.roll_plane;
        let tractor = TractorPlane {
            sprung_weight_n: p.tractor.mass * G,
            wheel_base_m: front_x - rear_x,
            sprung_cg_behind_front_axle_m: front_x - p.tractor.cg_x,
            sprung_cg_height_m: p.tractor.cg_height,
            frame_height_m: rp.frame_height,
            fifth_wheel_ahead_of_tandem_m: p.fifth_wheel.x - rear_x,
            fifth_wheel_height_m: p.fifth_wheel.height,
            frame_torsion: rp.frame_torsion.clone(),
        };
        let trailer_plane = TrailerPlane {
            empty_sprung_weight_n: p.trailer.mass * G,
            sprung_cg_height_m: p.trailer.cg_height,
            structure_cg_behind_kingpin_m: -p.trailer.cg_x,
            kingpin_to_axle_group_m: -mean_x(p, trailer),
            tank_front_ahead_of_kingpin_m: p.tank.x + 0.5 * rp.cargo.tank_length,
            tank_length_m: rp.cargo.tank_length,
            tank_bottom_height_m: p.tank.bottom_height,
            fifth_wheel_torsion: TorsionParams {
                stiffness: p.fifth_wheel.roll_stiffness,
                lash: rp.fifth_wheel_lash,
                friction: rp.fifth_wheel_friction,
                friction_decay: rp.fifth_wheel_friction_decay,
            },
        };
        let vehicle = Self {
            tractor,
            trailer: trailer_plane,
            cargo: rp.cargo.clone(),
            solver: rp.solver.clone(),
            axles: [composite_axle(p, front)?, composite_axle(p, rear)?, composite_axle(p, trailer)?],
        };
        vehicle.validate()?;
        Ok(vehicle)
    }

    /// Check the derived numbers for finiteness and physical range (the longitudinal layout
    /// the lever rules need, the spring backbones).
    pub fn validate(&self) -> Result<(), RolloverError> {
        let t = &self.tractor;
        check("tractor.sprung_weight_n", t.sprung_weight_n, t.sprung_weight_n > 0.0, "must be > 0")?;
        check("tractor.wheel_base_m", t.wheel_base_m, t.wheel_base_m > 0.0, "must be > 0 (rear axles behind the front one)")?;
        check("tractor.sprung_cg_behind_front_axle_m", t.sprung_cg_behind_front_axle_m,
            (0.0..=t.wheel_base_m).contains(&t.sprung_cg_behind_front_axle_m), "must lie between the axles")?;
        check("tractor.sprung_cg_height_m", t.sprung_cg_height_m, t.sprung_cg_height_m > 0.0, "must be > 0")?;
        check("tractor.frame_height_m", t.frame_height_m, t.frame_height_m > 0.0, "must be > 0")?;
        check("tractor.fifth_wheel_ahead_of_tandem_m", t.fifth_wheel_ahead_of_tandem_m,
            (0.0..t.wheel_base_m).contains(&t.fifth_wheel_ahead_of_tandem_m), "must lie between the axles")?;
        check("tractor.fifth_wheel_height_m", t.fifth_wheel_height_m, t.fifth_wheel_height_m > 0.0, "must be > 0")?;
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
        for a in &self.axles {
            check("axles.unsprung_weight_n", a.unsprung_weight_n, a.unsprung_weight_n >= 0.0, "must be >= 0")?;
            check("axles.free_tire_radius_m", a.free_tire_radius_m, a.free_tire_radius_m > 0.0, "must be > 0")?;
            check("axles.roll_centre_height_m", a.roll_centre_height_m, a.roll_centre_height_m > 0.0, "must be > 0")?;
            check("axles.spring_half_spread_m", a.spring_half_spread_m, a.spring_half_spread_m > 0.0, "must be > 0")?;
            check("axles.inner_half_track_m", a.inner_half_track_m, a.inner_half_track_m > 0.0, "must be > 0")?;
            check("axles.dual_spacing_m", a.dual_spacing_m, a.dual_spacing_m >= 0.0, "must be >= 0")?;
            check("axles.tire_vertical_n_per_m", a.tire_vertical_n_per_m, a.tire_vertical_n_per_m > 0.0, "must be > 0")?;
            check("axles.tire_lateral_n_per_m", a.tire_lateral_n_per_m, a.tire_lateral_n_per_m > 0.0, "must be > 0")?;
            check("axles.tire_camber_moment_nm_per_rad", a.tire_camber_moment_nm_per_rad, a.tire_camber_moment_nm_per_rad >= 0.0, "must be >= 0")?;
            check("axles.spring_friction_n", a.spring_friction_n, a.spring_friction_n >= 0.0, "must be >= 0")?;
            check("axles.spring_decay_m", a.spring_decay_m, a.spring_decay_m > 0.0, "must be > 0")?;
            Table::new(&a.spring_table, "axles.spring_table")?;
            let last = a.spring_table.last().map(|p| p[1]).unwrap_or(0.0);
            check("axles.spring_table (last force)", last, last > 0.0, "the backbone must reach a positive force")?;
        }
        Ok(())
    }

    /// Multiply every stiffness (springs, tire vertical and lateral, torsion) by `factor` and
    /// remove all lash and friction: the rigid limit used by the tests. The load split between
    /// the axles does not change with `factor`, so the threshold tends to t/h (1 - 2F/W), F the
    /// steer axle's inside-tire load at relative rollover (docs/rollover.md). The camber
    /// stiffness KOVT is left as is, so its moment KOVT θu vanishes with the roll (a scaled
    /// KOVT would model a rigid tire of finite width, which tips about its outer edge rather
    /// than its centre).
    pub fn stiffened(&self, factor: f64) -> Self {
        let mut p = self.clone();
        for t in [&mut p.tractor.frame_torsion, &mut p.trailer.fifth_wheel_torsion] {
            t.stiffness *= factor;
            t.lash = 0.0;
            t.friction = 0.0;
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn default_vehicle_gives_the_table_3_1_composite_axles_with_summed_rates() {
        let p = VehicleParams::default();
        let v = RollPlaneVehicle::from_vehicle(&p).unwrap();
        assert_eq!(v.axles.each_ref().map(|a| a.axle_count), [1, 2, 3]);
        assert_eq!(v.axles[1].name, "drive1 + drive2");
        assert!((v.axles[0].unsprung_weight_n - 9340.0).abs() < 1e-9 && (v.axles[1].unsprung_weight_n - 22240.0).abs() < 1e-9);
        assert_eq!(v.tractor.wheel_base_m, 4.37);
        assert_eq!(v.trailer.kingpin_to_axle_group_m, 9.5);
        // duals resolved: four composite tires per axle, each the group's tires at that position
        assert_eq!(v.axles[2].tire_vertical_n_per_m, 3.0 * 788e3);
        assert_eq!(v.axles[2].tire_lateral_n_per_m, 3.0 * 876e3);
        assert_eq!(v.axles[2].dual_spacing_m, 0.33528);
        assert_eq!(v.axles[0].dual_spacing_m, 0.0);
        // composite spring: three trailer springs per side, tension at the rebound rate
        let s = &p.axles[3].spring;
        assert_eq!(v.axles[2].spring_table[0], [TENSION_POINT, TENSION_POINT * 3.0 * s.rebound_rate]);
        assert_eq!(v.axles[2].spring_table[1], [0.0, 0.0]); // the lash: zero force from the free length
        assert_eq!(v.axles[2].spring_table[3], [s.lash + s.table[1].0, 3.0 * s.table[1].1]);
        assert_eq!(v.axles[2].spring_friction_n, 3.0 * s.coulomb_friction);
    }

    #[test]
    fn axle_groups_that_are_not_three_composite_axles_are_named() {
        let mut p = VehicleParams::default();
        p.axles[4].roll_centre_height = 0.9;
        let e = RollPlaneVehicle::from_vehicle(&p).unwrap_err();
        assert!(matches!(&e, RolloverError::AxleGroup { axle, .. } if axle == "trailer2"), "{e}");
        let mut p = VehicleParams::default();
        p.axles.retain(|a| a.unit == Body::Tractor);
        assert!(matches!(RollPlaneVehicle::from_vehicle(&p).unwrap_err(), RolloverError::InvalidParameter { .. }));
        let mut p = VehicleParams::default();
        p.axles[0].tires_per_wheel_end = 3;
        assert!(matches!(RollPlaneVehicle::from_vehicle(&p).unwrap_err(), RolloverError::InvalidParameter { what: "tires_per_wheel_end", .. }));
    }

    #[test]
    fn stiffened_threshold_tends_to_the_rigid_moment_balance_with_the_steer_inside_tire_load() {
        use crate::geometry::catalog;
        use crate::rollover::{build_compartments, cleanbore, options, solve, CargoModel, LoadMode, Loading, RollPlaneModel};
        let mut v = RollPlaneVehicle::from_vehicle(&VehicleParams::default()).unwrap();
        let t = v.axles[1].inner_half_track_m + 0.5 * v.axles[1].dual_spacing_m;
        for a in &mut v.axles {
            a.inner_half_track_m = t;
            a.dual_spacing_m = 0.0;
        }
        let section = catalog::section("circular").unwrap();
        let mut errors = Vec::new();
        for factor in [1e4, 1e5, 1e6] {
            let stiff = v.stiffened(factor);
            let comps = build_compartments(&stiff, &section, &cleanbore(&stiff, 0.6), LoadMode::VariableLoad, CargoModel::EquivalentRigid).unwrap();
            let cargo_weight: f64 = comps.iter().map(|c| c.weight_n).sum();
            let cargo_z = comps[0].cargo.static_cg().unwrap().z;
            let model = RollPlaneModel::new(&stiff, comps).unwrap();
            let (h, w) = model.heights.vehicle_cg_height(&stiff, cargo_weight, cargo_z);
            let r = solve(&model, &options(&stiff, Loading::SteadyTurn)).unwrap();
            let top = r.history.iter().max_by(|a, b| a.lateral_accel_g.total_cmp(&b.lateral_accel_g)).unwrap();
            // the steer axle still carries about 1 % of the weight on its inside tire
            let steer_inside = top.tire_loads[0][0] / w;
            assert!((0.005..0.02).contains(&steer_inside), "{steer_inside}");
            let rigid = t / h * (1.0 - 2.0 * steer_inside);
            errors.push((r.threshold_g / rigid - 1.0).abs());
        }
        // the error falls tenfold per decade: the lift-off location does not limit the precision
        assert!(errors[0] < 1e-4 && errors[1] < 0.2 * errors[0] && errors[2] < 0.2 * errors[1], "{errors:?}");
    }
}
