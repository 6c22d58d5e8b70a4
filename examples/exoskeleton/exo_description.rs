//! The interface of the `Exoskeleton` FMU: its one variable table, and the
//! `modelDescription.xml` and GUID built from it with the `fmi2-export` crate's types.
//!
//! - inputs: `arm.angle` θ_arm [rad], `arm.velocity` θ̇_arm [rad/s], `motor.command` u_m
//!   [N m] (the commanded motor torque)
//! - outputs: `interaction_torque` τ [N m], `motor.delivered_torque` τ_m [N m] (what the
//!   lagging motor delivers)
//! - parameters: `stiffness` k [N m/rad], `damping` b [N m s/rad], `reference_angle`
//!   θ_ref [rad], `motor.time_constant` T_m [s]; independent: `time` [s]
//!
//! Shared by the FMU binary (`exo_fmu.rs`: get/set, start values, FMU-state payload) and
//! the packaging code (`package.rs`: the XML) through `#[path]` modules, so the GUID
//! compiled into the binary and the GUID in the packaged `modelDescription.xml` can never
//! disagree. The GUID is `fmi2_export::framing::guid_of` of the XML written with an empty
//! GUID: it changes whenever the interface does.

use fmi2_export::description::*;

/// The model identifier: the binary is `binaries/linux64/Exoskeleton.so`.
pub const MODEL_IDENTIFIER: &str = "Exoskeleton";

/// Value references, each given to its variable in [`VARIABLES`].
pub mod vr {
    /// `arm.angle` θ_arm [rad].
    pub const ARM_ANGLE: u32 = 1;
    /// `arm.velocity` θ̇_arm [rad/s].
    pub const ARM_VELOCITY: u32 = 2;
    /// `motor.command`: the commanded motor torque u_m [N m].
    pub const MOTOR_COMMAND: u32 = 3;
    /// `interaction_torque` τ [N m].
    pub const INTERACTION_TORQUE: u32 = 4;
    /// `motor.delivered_torque`: the torque the motor delivers, τ_m, the lag state [N m].
    pub const MOTOR_DELIVERED: u32 = 5;
    /// `stiffness` k [N m/rad].
    pub const STIFFNESS: u32 = 100;
    /// `damping` b [N m s/rad].
    pub const DAMPING: u32 = 101;
    /// `reference_angle` θ_ref [rad].
    pub const REFERENCE_ANGLE: u32 = 102;
    /// `motor.time_constant` T_m [s] (0: no lag).
    pub const MOTOR_TIME_CONSTANT: u32 = 103;
}

/// Start value of `stiffness` [N m/rad].
pub const DEFAULT_STIFFNESS: f64 = 20.0;
/// Start value of `damping` [N m s/rad].
pub const DEFAULT_DAMPING: f64 = 1.0;
/// Start value of `reference_angle` [rad] (90°, the end of the reference flexion).
pub const DEFAULT_REFERENCE_ANGLE: f64 = std::f64::consts::FRAC_PI_2;
/// Start value of `motor.time_constant` [s].
pub const DEFAULT_MOTOR_TIME_CONSTANT: f64 = 0.005;

/// What a variable is to the master.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Causality {
    /// Set by the master at any communication point.
    Input,
    /// Computed; the value references it depends on directly in step mode, and those its
    /// value after fmi2ExitInitializationMode depends on.
    Output(&'static [u32], &'static [u32]),
    /// Fixed: set only before fmi2ExitInitializationMode.
    Parameter,
}

/// One row of the variable table.
#[derive(Debug)]
pub struct Variable {
    /// Name in the description.
    pub name: &'static str,
    /// Value reference.
    pub vr: u32,
    /// Causality (with an output's dependencies).
    pub causality: Causality,
    /// Unit, one of [`UNITS`].
    pub unit: &'static str,
    /// Start value (inputs and parameters).
    pub start: Option<f64>,
    /// The values a setter accepts, [min, max] (infinite: no bound in the description).
    pub range: (f64, f64),
    /// Description.
    pub description: &'static str,
}

const ANY: (f64, f64) = (f64::NEG_INFINITY, f64::INFINITY);
const NON_NEGATIVE: (f64, f64) = (0.0, f64::INFINITY);

use vr::*;
use Causality::{Input, Output, Parameter};

/// The variables, in description order (index = position + 1); one row per line.
///
/// Dependencies in step mode: `interaction_torque` on the arm's angle and velocity only; τ_m
/// is a state, so a new u_m reaches τ_m and τ at the next step, also for T_m = 0 (the
/// command is sampled at the communication points), and `motor.delivered_torque` depends
/// on no input directly. At initialization the motor starts in steady state, τ_m = u_m:
/// both depend on `motor.command`, τ also on the parameters k, b and θ_ref (not on T_m).
/// `tests/fmu_dependencies.rs` derives all of them through the FMU.
#[rustfmt::skip]
pub static VARIABLES: [Variable; 9] = [
    // no independent variable: `time` [s] is implicit (FMI 2.0 §2.2.7); see the same note
    // in crates/arm26-fmu/src/variables.rs (libcosim's FMI Library and a declared `time`)
    Variable { name: "arm.angle", vr: ARM_ANGLE, causality: Input, unit: "rad", start: Some(0.0), range: ANY,
        description: "arm elbow angle theta_arm, flexion positive" },
    Variable { name: "arm.velocity", vr: ARM_VELOCITY, causality: Input, unit: "rad/s", start: Some(0.0), range: ANY,
        description: "arm elbow angular velocity dtheta_arm, flexion positive" },
    Variable { name: "motor.command", vr: MOTOR_COMMAND, causality: Input, unit: "N.m", start: Some(0.0), range: ANY,
        description: "commanded motor torque u_m, flexion positive; sampled at the communication points, it reaches the delivered torque from the next step on (set before step mode, it is delivered from the start)" },
    Variable { name: "interaction_torque", vr: INTERACTION_TORQUE,
        causality: Output(&[ARM_ANGLE, ARM_VELOCITY],
                          &[ARM_ANGLE, ARM_VELOCITY, MOTOR_COMMAND, STIFFNESS, DAMPING, REFERENCE_ANGLE]),
        unit: "N.m", start: None, range: ANY,
        description: "torque of the exoskeleton on the arm, flexion positive: k (theta_ref - theta_arm) - b dtheta_arm + tau_m" },
    Variable { name: "motor.delivered_torque", vr: MOTOR_DELIVERED, causality: Output(&[], &[MOTOR_COMMAND]), unit: "N.m", start: None, range: ANY,
        description: "torque the motor delivers, tau_m: T_m dtau_m/dt = u_m - tau_m (tau_m = u_m at initialization, and after each step when T_m = 0)" },
    Variable { name: "stiffness", vr: STIFFNESS, causality: Parameter, unit: "N.m/rad", start: Some(DEFAULT_STIFFNESS), range: NON_NEGATIVE,
        description: "spring stiffness k between reference and arm" },
    Variable { name: "damping", vr: DAMPING, causality: Parameter, unit: "N.m.s/rad", start: Some(DEFAULT_DAMPING), range: NON_NEGATIVE,
        description: "damping b between reference and arm" },
    Variable { name: "reference_angle", vr: REFERENCE_ANGLE, causality: Parameter, unit: "rad", start: Some(DEFAULT_REFERENCE_ANGLE), range: ANY,
        description: "fixed reference angle theta_ref of the exoskeleton, flexion positive" },
    Variable { name: "motor.time_constant", vr: MOTOR_TIME_CONSTANT, causality: Parameter, unit: "s", start: Some(DEFAULT_MOTOR_TIME_CONSTANT), range: NON_NEGATIVE,
        description: "time constant T_m of the first-order motor lag (0: no lag)" },
];

/// The units of the table: name and SI exponents of kg, m, s, rad.
pub const UNITS: [(&str, [i32; 5], f64); 6] = [
    ("s", [0, 0, 1, 0, 0], 1.0),
    ("rad", [0, 0, 0, 0, 1], 1.0),
    ("rad/s", [0, 0, -1, 0, 1], 1.0),
    ("N.m", [1, 2, -2, 0, 0], 1.0),
    ("N.m/rad", [1, 2, -2, 0, -1], 1.0),
    ("N.m.s/rad", [1, 2, -1, 0, -1], 1.0),
];

const CATEGORY_DESCRIPTIONS: [&str; 4] = [
    "warnings",
    "errors: refused values, unknown value references, calls in the wrong state",
    "fatal: a caught panic; the instance is unusable",
    "debug: instantiation and state transitions",
];

/// The `<ScalarVariable>` of a table row.
fn scalar(v: &Variable) -> ScalarVariable {
    let causality = match v.causality {
        Input => "input",
        Output(..) => "output",
        Parameter => "parameter",
    };
    ScalarVariable::real(
        v.name,
        v.vr,
        v.description,
        causality,
        Some(v.unit),
        v.range,
        v.start,
    )
}

/// The outputs with their direct dependencies within a step, or at initialization.
fn unknowns(initial: bool) -> Unknowns {
    let index = |r: &u32| VARIABLES.iter().position(|v| v.vr == *r).map(|i| i + 1);
    Unknowns::of(
        VARIABLES
            .iter()
            .enumerate()
            .filter_map(|(k, v)| match v.causality {
                Output(step, init) => {
                    let deps = if initial { init } else { step };
                    Some((k + 1, deps.iter().filter_map(index).collect()))
                }
                _ => None,
            }),
    )
}

/// The description with a given GUID.
pub fn describe(guid: &str) -> ModelDescription {
    ModelDescription {
        fmi_version: "2.0".into(),
        model_name: MODEL_IDENTIFIER.into(),
        guid: guid.into(),
        description: "1-DOF elbow exoskeleton: spring-damper to a fixed reference angle plus a first-order-lag motor torque; tau = k (theta_ref - theta_arm) + b (0 - dtheta_arm) + tau_m, flexion positive (as Arm26)".into(),
        generation_tool: "arm26 examples/exoskeleton".into(),
        // the date of this interface, fixed: a build time would change the GUID (a
        // fingerprint of the XML) at every build
        generation_date_and_time: Some("2026-12-22T00:00:00Z".into()),
        variable_naming_convention: "structured".into(),
        number_of_event_indicators: 0,
        co_simulation: CoSimulation::of(MODEL_IDENTIFIER),
        unit_definitions: UnitDefinitions::of(&UNITS),
        log_categories: LogCategories::of(CATEGORY_DESCRIPTIONS),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            tolerance: 1e-6,
            step_size: 0.001,
        },
        model_variables: ModelVariables {
            variables: VARIABLES.iter().map(scalar).collect(),
        },
        model_structure: ModelStructure {
            outputs: unknowns(false),
            initial_unknowns: unknowns(true),
        },
    }
}

/// The GUID of this interface (cached: see [`GuidCell`]).
pub fn guid() -> &'static str {
    static GUID: GuidCell = GuidCell::new();
    GUID.get(|| to_xml(&describe("")))
}

/// The complete `modelDescription.xml`.
pub fn model_description_xml() -> String {
    to_xml(&describe(guid())) + "\n"
}
