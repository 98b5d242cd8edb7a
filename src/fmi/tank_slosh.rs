//! TankSlosh: the quasi-static cargo loads of a partly-filled cleanbore tank as an FMU model.
//!
//! Wraps [`crate::slosh::loads::Cargo`]: given the tank's kinematic acceleration in its own
//! frame and its roll and pitch, it returns the cargo mass, c.g., inertia about the c.g.
//! and the force and moment the liquid applies to the tank. The model has no state: the
//! outputs are a function of the parameters and the current inputs (direct feedthrough),
//! evaluated on demand, so they are valid in initialization mode and after every step.
//!
//! Axes (ISO 8855, tank frame): x forward, y left, z up; origin at the lowest point of the
//! cross-section, on its centre line, at mid-length of the tank. Roll positive right side
//! down (about +x), pitch positive nose down (about +y).
#![forbid(unsafe_code)]
#![deny(missing_docs)]

use super::model::{Capabilities, DefaultExperiment, Model, ModelError, ModelInfo, StepOutcome, LOG_CATEGORIES};
use super::state::{StateReader, StateWriter};
use super::table::{self, field, Binding, Row, TableModel};
use super::variables::{
    Causality, Initial, Kind, Value, Variability, Variable, KILOGRAM, KILOGRAM_PER_CUBIC_METRE, KILOGRAM_SQUARE_METRE,
    METRE, METRE_PER_SECOND_SQUARED, NEWTON, NEWTON_METRE, RADIAN,
};
use crate::geometry::{catalog, Section};
use crate::slosh::loads::{Cargo, CargoInput, CargoLoad, CargoMode};
use crate::slosh::tank3d::Tank;

/// Fixed GUID of TankSlosh (changes only when the interface changes incompatibly).
pub const GUID: &str = "{6f0d3b8e-2a41-4c7e-9d15-7b3a90c2e5f1}";

/// Value references (the table below is the only place they are paired with names).
pub mod vr {
    /// `tank.shape`.
    pub const TANK_SHAPE: u32 = 0;
    /// `tank.length`.
    pub const TANK_LENGTH: u32 = 1;
    /// `cargo.fill`.
    pub const CARGO_FILL: u32 = 2;
    /// `cargo.density`.
    pub const CARGO_DENSITY: u32 = 3;
    /// `cargo.mode`.
    pub const CARGO_MODE: u32 = 4;
    /// `accel.x`.
    pub const ACCEL_X: u32 = 10;
    /// `accel.y`.
    pub const ACCEL_Y: u32 = 11;
    /// `accel.z`.
    pub const ACCEL_Z: u32 = 12;
    /// `tank.roll`.
    pub const TANK_ROLL: u32 = 13;
    /// `tank.pitch`.
    pub const TANK_PITCH: u32 = 14;
    /// `cargo.cg.x`.
    pub const CG_X: u32 = 20;
    /// `cargo.cg.y`.
    pub const CG_Y: u32 = 21;
    /// `cargo.cg.z`.
    pub const CG_Z: u32 = 22;
    /// `cargo.mass`.
    pub const MASS: u32 = 23;
    /// `cargo.Ixx`.
    pub const IXX: u32 = 24;
    /// `cargo.Iyy`.
    pub const IYY: u32 = 25;
    /// `cargo.Izz`.
    pub const IZZ: u32 = 26;
    /// `cargo.force.x`.
    pub const FORCE_X: u32 = 27;
    /// `cargo.force.y`.
    pub const FORCE_Y: u32 = 28;
    /// `cargo.force.z`.
    pub const FORCE_Z: u32 = 29;
    /// `cargo.moment.x`.
    pub const MOMENT_X: u32 = 30;
    /// `cargo.moment.y`.
    pub const MOMENT_Y: u32 = 31;
    /// `cargo.moment.z`.
    pub const MOMENT_Z: u32 = 32;
}

/// Default shape: the MC306 modified oval of thesis Table 2.2 (data/tank_catalog.csv).
pub const DEFAULT_SHAPE: &str = "modified_oval";
/// Tank length, m: thesis Table 3.1 (12.19 m, 40 ft).
pub const DEFAULT_LENGTH: f64 = 12.19;
/// Volume fill ratio: half full, the middle of the thesis' range of fill ratios.
pub const DEFAULT_FILL: f64 = 0.5;
/// Liquid density, kg/m3: water at about 4 degC (1000 kg/m3).
pub const DEFAULT_DENSITY: f64 = 1000.0;

/// A row bound to an output of the cargo load.
const fn output(variable: Variable, slot: fn(&CargoLoad) -> f64) -> Row<TankSlosh> {
    Row { variable, binding: Binding::Output(slot) }
}

/// A Real input row.
const fn input(variable: Variable, binding: Binding<TankSlosh>) -> Row<TankSlosh> {
    Row { variable, binding }
}

fn check_shape(v: &Value) -> Result<(), ModelError> {
    match v {
        Value::String(name) => shape_section(name).map(|_| ()),
        _ => Ok(()),
    }
}

/// The TankSlosh table: every variable with its binding.
const TABLE: [Row<TankSlosh>; 23] = [
    Row {
        variable: Variable {
            name: "tank.shape",
            value_reference: vr::TANK_SHAPE,
            description: "cross-section: a name of data/tank_catalog.csv (e.g. circular, modified_oval, elliptic, modified_square, OPT1)",
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::String { start: Some(DEFAULT_SHAPE) },
        },
        binding: field!(String, parameters.shape, check_shape),
    },
    Row {
        variable: Variable::real_parameter("tank.length", vr::TANK_LENGTH, &METRE, DEFAULT_LENGTH, Some(0.0), None, "length of the cleanbore tank (flat heads), m"),
        binding: field!(Real, parameters.length),
    },
    Row {
        variable: Variable {
            name: "cargo.fill",
            value_reference: vr::CARGO_FILL,
            description: "volume fill ratio (wetted cross-section area / total area), in (0, 1]",
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::Real { start: Some(DEFAULT_FILL), unit: None, display_unit: None, min: Some(0.0), max: Some(1.0) },
        },
        binding: field!(Real, parameters.fill),
    },
    Row {
        variable: Variable::real_parameter("cargo.density", vr::CARGO_DENSITY, &KILOGRAM_PER_CUBIC_METRE, DEFAULT_DENSITY, Some(0.0), None, "liquid density"),
        binding: field!(Real, parameters.density),
    },
    Row {
        variable: Variable {
            name: "cargo.mode",
            value_reference: vr::CARGO_MODE,
            description: "0 = quasi_static (free surface follows the specific force), 1 = rigid (cargo frozen at its static position)",
            causality: Causality::Parameter,
            variability: Variability::Fixed,
            initial: Some(Initial::Exact),
            kind: Kind::Integer { start: Some(0), min: Some(0), max: Some(1) },
        },
        binding: Binding::Field {
            get: |m| Value::Integer(mode_code(m.parameters.mode)),
            set: |m, v| {
                m.parameters.mode = mode_of_code(v.integer()?)?;
                Ok(())
            },
            check: None,
        },
    },
    input(Variable::real_input("accel.x", vr::ACCEL_X, &METRE_PER_SECOND_SQUARED, Some("g"), 0.0, "kinematic acceleration of the tank along its x axis (forward; braking is negative)"), table::element!(Real, accel[0])),
    input(Variable::real_input("accel.y", vr::ACCEL_Y, &METRE_PER_SECOND_SQUARED, Some("g"), 0.0, "kinematic acceleration of the tank along its y axis (left; a left turn is positive)"), table::element!(Real, accel[1])),
    input(Variable::real_input("accel.z", vr::ACCEL_Z, &METRE_PER_SECOND_SQUARED, Some("g"), 0.0, "kinematic acceleration of the tank along its z axis (up), 0 on a level road"), table::element!(Real, accel[2])),
    input(Variable::real_input("tank.roll", vr::TANK_ROLL, &RADIAN, Some("deg"), 0.0, "roll angle of the tank, positive right side down"), field!(Real, roll)),
    input(Variable::real_input("tank.pitch", vr::TANK_PITCH, &RADIAN, Some("deg"), 0.0, "pitch angle of the tank, positive nose down"), field!(Real, pitch)),
    output(Variable::real_output("cargo.cg.x", vr::CG_X, &METRE, None, "cargo centre of gravity, x (tank frame)"), |l| l.cg[0]),
    output(Variable::real_output("cargo.cg.y", vr::CG_Y, &METRE, None, "cargo centre of gravity, y (tank frame)"), |l| l.cg[1]),
    output(Variable::real_output("cargo.cg.z", vr::CG_Z, &METRE, None, "cargo centre of gravity, z above the lowest point of the section"), |l| l.cg[2]),
    output(Variable::real_output("cargo.mass", vr::MASS, &KILOGRAM, None, "cargo mass"), |l| l.mass),
    output(Variable::real_output("cargo.Ixx", vr::IXX, &KILOGRAM_SQUARE_METRE, None, "cargo moment of inertia about the x axis through the cargo c.g. (tank axes)"), |l| l.inertia_cg[0][0]),
    output(Variable::real_output("cargo.Iyy", vr::IYY, &KILOGRAM_SQUARE_METRE, None, "cargo moment of inertia about the y axis through the cargo c.g. (tank axes)"), |l| l.inertia_cg[1][1]),
    output(Variable::real_output("cargo.Izz", vr::IZZ, &KILOGRAM_SQUARE_METRE, None, "cargo moment of inertia about the z axis through the cargo c.g. (tank axes)"), |l| l.inertia_cg[2][2]),
    output(Variable::real_output("cargo.force.x", vr::FORCE_X, &NEWTON, None, "force of the liquid on the tank, x: m (g_tank - a_tank)"), |l| l.force[0]),
    output(Variable::real_output("cargo.force.y", vr::FORCE_Y, &NEWTON, None, "force of the liquid on the tank, y"), |l| l.force[1]),
    output(Variable::real_output("cargo.force.z", vr::FORCE_Z, &NEWTON, None, "force of the liquid on the tank, z (negative: weight)"), |l| l.force[2]),
    output(Variable::real_output("cargo.moment.x", vr::MOMENT_X, &NEWTON_METRE, None, "moment of the liquid on the tank about the tank origin, x (cg x force)"), |l| l.moment[0]),
    output(Variable::real_output("cargo.moment.y", vr::MOMENT_Y, &NEWTON_METRE, None, "moment about the tank origin, y"), |l| l.moment[1]),
    output(Variable::real_output("cargo.moment.z", vr::MOMENT_Z, &NEWTON_METRE, None, "moment about the tank origin, z"), |l| l.moment[2]),
];

static ROWS: [Row<TankSlosh>; 23] = TABLE;
static POSITIONS: [u16; table::value_reference_bound(&TABLE)] = table::positions_of(&TABLE);

/// The TankSlosh variables (drive modelDescription.xml; derived from the table).
pub static VARIABLES: [Variable; 23] = table::variables_of(&TABLE);

/// The TankSlosh model description.
pub static INFO: ModelInfo = ModelInfo {
    model_name: "TankSlosh",
    model_identifier: "TankSlosh",
    guid: GUID,
    description: "Quasi-static liquid cargo loads of a partly-filled cleanbore tank (Kang 2001)",
    variables: &VARIABLES,
    positions: &POSITIONS,
    default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 10.0, step_size: 0.01 },
    log_categories: LOG_CATEGORIES,
    create: || Box::new(TankSlosh::new()),
    documentation: include_str!("../../docs/TankSlosh.html"),
    picture: super::model::Picture::TankSection,
    has_reference: true,
};

/// The parameters of the model (what builds the [`Cargo`]).
#[derive(Debug, Clone, PartialEq)]
pub struct TankSloshParameters {
    /// `tank.shape`: a catalogue name.
    pub shape: String,
    /// `tank.length`, m.
    pub length: f64,
    /// `cargo.fill`.
    pub fill: f64,
    /// `cargo.density`, kg/m3.
    pub density: f64,
    /// `cargo.mode`.
    pub mode: CargoMode,
}

impl Default for TankSloshParameters {
    fn default() -> Self {
        TankSloshParameters {
            shape: DEFAULT_SHAPE.to_string(),
            length: DEFAULT_LENGTH,
            fill: DEFAULT_FILL,
            density: DEFAULT_DENSITY,
            mode: CargoMode::QuasiStatic,
        }
    }
}

/// Integer code of `cargo.mode`.
pub(crate) fn mode_code(mode: CargoMode) -> i32 {
    match mode {
        CargoMode::QuasiStatic => 0,
        CargoMode::Rigid => 1,
    }
}

fn mode_of_code(code: i32) -> Result<CargoMode, ModelError> {
    match code {
        0 => Ok(CargoMode::QuasiStatic),
        1 => Ok(CargoMode::Rigid),
        other => Err(ModelError::InvalidValue { name: "cargo.mode", value: other.to_string(), reason: "0 = quasi_static, 1 = rigid".into() }),
    }
}

fn shape_section(name: &str) -> Result<Section, ModelError> {
    catalog::section(name).map_err(|e| ModelError::InvalidValue { name: "tank.shape", value: name.to_string(), reason: e.to_string() })
}

/// The library call the FMU makes: the cargo of these parameters (also what tests use as
/// the reference, so FMU and library are compared through the same path).
pub fn build_cargo(p: &TankSloshParameters) -> Result<Cargo, ModelError> {
    let section = shape_section(&p.shape)?;
    let physics = |context: &'static str| move |e: crate::slosh::SloshError| ModelError::Physics { context, reason: e.to_string() };
    let tank = Tank::cleanbore(section, p.length, p.fill).map_err(physics("tank"))?;
    Cargo::new(tank, p.density, p.mode).map_err(physics("cargo"))
}

/// The FMU's input vector as the library's input: accel (m/s2), roll, pitch (rad).
pub fn cargo_input(accel: [f64; 3], roll: f64, pitch: f64) -> CargoInput {
    CargoInput { accel, roll, pitch }
}

/// The value of output `value_reference` in a load (None for a non-output), from the table.
pub fn output_value(load: &CargoLoad, value_reference: u32) -> Option<f64> {
    table::position(&POSITIONS, value_reference).and_then(|p| match ROWS[p].binding {
        Binding::Output(slot) => Some(slot(load)),
        Binding::Field { .. } => None,
    })
}

/// The TankSlosh FMU model: parameters and inputs (the table's fields) and the caches.
struct TankSlosh {
    parameters: TankSloshParameters,
    accel: [f64; 3],
    roll: f64,
    pitch: f64,
    /// Built from the parameters; `None` after a parameter changed.
    cargo: Option<Cargo>,
    /// Evaluated at the current inputs; `None` after an input or parameter changed.
    load: Option<CargoLoad>,
}

impl TankSlosh {
    fn new() -> TankSlosh {
        TankSlosh { parameters: TankSloshParameters::default(), accel: [0.0; 3], roll: 0.0, pitch: 0.0, cargo: None, load: None }
    }

    fn load(&mut self) -> Result<&CargoLoad, ModelError> {
        if self.cargo.is_none() {
            self.cargo = Some(build_cargo(&self.parameters)?);
        }
        if self.load.is_none() {
            let input = cargo_input(self.accel, self.roll, self.pitch);
            let cargo = self.cargo.as_ref().ok_or_else(|| ModelError::Physics { context: "cargo", reason: "not built".into() })?;
            let load = cargo
                .evaluate(&input)
                .map_err(|e| ModelError::Physics { context: "cargo loads", reason: e.to_string() })?;
            self.load = Some(load);
        }
        self.load.as_ref().ok_or_else(|| ModelError::Physics { context: "cargo loads", reason: "not evaluated".into() })
    }
}

impl TableModel for TankSlosh {
    type Slot = fn(&CargoLoad) -> f64;

    fn rows() -> &'static [Row<Self>] {
        &ROWS
    }
    fn positions() -> &'static [u16] {
        &POSITIONS
    }

    fn output(&mut self, slot: Self::Slot) -> Result<Value, ModelError> {
        Ok(Value::Real(slot(self.load()?)))
    }

    /// An input invalidates the loads; a parameter also the cargo.
    fn changed(&mut self, variable: &Variable) -> Result<(), ModelError> {
        if variable.causality == Causality::Parameter {
            self.cargo = None;
        }
        self.load = None;
        Ok(())
    }
}

impl Model for TankSlosh {
    fn info(&self) -> &'static ModelInfo {
        &INFO
    }

    fn get(&mut self, value_reference: u32) -> Result<Value, ModelError> {
        table::get(self, value_reference)
    }

    fn set(&mut self, value_reference: u32, value: Value) -> Result<(), ModelError> {
        table::set(self, value_reference, value)
    }

    fn enter_initialization(&mut self, _start_time: f64) -> Result<(), ModelError> {
        Ok(())
    }

    /// Parameters are final: build the cargo now so a bad combination fails here.
    fn exit_initialization(&mut self) -> Result<(), ModelError> {
        if self.cargo.is_none() {
            self.cargo = Some(build_cargo(&self.parameters)?);
        }
        Ok(())
    }

    /// No internal state: the step only re-evaluates the loads at the held inputs. If they
    /// cannot be evaluated (no apparent gravity: the free surface is undefined), the model
    /// cannot go on: fmi2Discard at the start of the step.
    fn do_step(&mut self, time: f64, _step: f64) -> Result<StepOutcome, ModelError> {
        match self.load() {
            Ok(_) => Ok(StepOutcome::Completed),
            Err(e) => Ok(StepOutcome::Discard { last_successful_time: time, reason: e.to_string() }),
        }
    }

    /// FMU state, input interpolation (no dynamics: one sub-step; the extrapolated end
    /// value is what the outputs after the step see) and output derivatives (finite
    /// difference in the glue; the outputs are cached, so reading them is cheap).
    fn capabilities(&self) -> Capabilities {
        Capabilities { fmu_state: true, interpolation_step: Some(f64::INFINITY), output_derivatives: true }
    }

    /// The table's parameters and held inputs: the model has no other state (the cargo and
    /// the loads are caches, rebuilt deterministically from these).
    fn save_state(&self) -> Result<Vec<u8>, ModelError> {
        let mut w = StateWriter::new();
        table::write_fields(self, &mut w);
        Ok(w.into_bytes())
    }

    fn restore_state(&mut self, bytes: &[u8]) -> Result<(), ModelError> {
        let mut r = StateReader::new(bytes);
        let mut m = TankSlosh::new();
        table::read_fields(&mut m, &mut r)?;
        r.finish()?;
        shape_section(&m.parameters.shape)?;
        *self = m;
        Ok(())
    }
}
