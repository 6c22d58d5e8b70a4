//! The variable table of `Arm26.fmu`: every variable with its value reference, name,
//! causality, variability, unit, range, start value and how it is read or written.
//! fmi2Get*/fmi2Set*, `modelDescription.xml`, the documentation page and the FMU-state
//! serialization are all derived from it.
//!
//! Lifetime: the table is built on the heap (its names are `String`s), and a static that
//! owned it would leak it at every `dlclose` of the FMU binary (nothing frees a static of
//! an unloaded library: ≈ 140 KB per load/unload cycle). So the FMU entry points hold it
//! through [`Tables::shared`]: one `Arc` shared by the live instances, registered in a
//! `Weak` that gives the same table to every instance built while one lives; the last
//! `fmi2FreeInstance` drops it and resets the registry, so nothing of it is left when the
//! host unloads the library. [`table`] (`'static`) is for the in-process users that never
//! get unloaded (modelDescription.xml, the documentation page, the header, the tests): it
//! pins the shared table for the rest of the process, so no FMU entry point may call it.

use super::vr::*;
use arm26_model::model::{
    ActivationParams, ArmParams, Evaluation, MtuParams, MuscleState, JOINT_NAMES, MUSCLE_NAMES,
    N_ELLIPSES, N_JOINTS, N_MUSCLES,
};
use std::sync::{Arc, Mutex, OnceLock, PoisonError, Weak};

/// Configuration of an instance: everything a parameter can set.
#[derive(Debug, Clone, PartialEq)]
pub struct Config {
    /// Plant parameters and options.
    pub params: ArmParams,
    /// Relative integrator tolerance [–].
    pub tolerance: f64,
    /// Initial joint angles, flexion positive [rad].
    pub initial_angles: [f64; N_JOINTS],
    /// Initial joint velocities [rad/s].
    pub initial_velocities: [f64; N_JOINTS],
}

impl Default for Config {
    fn default() -> Self {
        Self {
            params: ArmParams::default(),
            tolerance: arm26_model::solver::Control::default().rtol,
            initial_angles: arm26_model::reference::initial_angles(),
            initial_velocities: [0.0; N_JOINTS],
        }
    }
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Fixed before initialization.
    Parameter,
    /// Set by the master at communication points.
    Input,
    /// Computed.
    Output,
    /// Time.
    Independent,
}

/// FMI base type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    /// fmi2Real.
    Real,
    /// fmi2Boolean.
    Boolean,
}

/// Which input slot.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputSlot {
    /// Stimulation of muscle i.
    Stimulation(usize),
    /// External torque on joint j.
    ExternalTorque(usize),
    /// Extra damping on joint j.
    ExtraDamping(usize),
    /// Extra inertia on segment j.
    ExtraInertia(usize),
}

/// How a variable is read or written.
#[derive(Clone, Copy)]
pub enum Access {
    /// The independent variable.
    Time,
    /// A Real field of the configuration.
    Config(fn(&mut Config) -> &mut f64),
    /// A Real field of one muscle's MTU parameters.
    Mtu(usize, fn(&mut MtuParams) -> &mut f64),
    /// A Real field of one muscle's activation parameters.
    Activation(usize, fn(&mut ActivationParams) -> &mut f64),
    /// A Boolean field of the configuration.
    Flag(fn(&mut Config) -> &mut bool),
    /// An input slot.
    Input(InputSlot),
    /// A joint output.
    Joint(usize, fn(&Evaluation, usize) -> f64),
    /// A muscle output.
    Muscle(usize, fn(&MuscleState) -> f64),
    /// A contact-force output: muscle, ellipse, component (0 x, 1 z, 2 magnitude).
    Contact(usize, usize, usize),
}

/// One scalar variable.
#[derive(Clone)]
pub struct Variable {
    /// Value reference.
    pub vr: u32,
    /// Unique name.
    pub name: String,
    /// What it is.
    pub description: String,
    /// Causality.
    pub causality: Causality,
    /// Type.
    pub ty: Type,
    /// Unit (declared in the XML's UnitDefinitions), if any.
    pub unit: Option<&'static str>,
    /// Lower bound.
    pub min: Option<f64>,
    /// Upper bound.
    pub max: Option<f64>,
    /// Start value (parameters and inputs; Booleans as 0/1).
    pub start: Option<f64>,
    /// Inputs this output depends on directly (value references).
    pub depends_on: Vec<u32>,
    /// Access path.
    pub access: Access,
}

impl Variable {
    fn new(
        vr: u32,
        name: String,
        description: String,
        causality: Causality,
        access: Access,
    ) -> Self {
        Self {
            vr,
            name,
            description,
            causality,
            ty: Type::Real,
            unit: None,
            min: None,
            max: None,
            start: None,
            depends_on: Vec::new(),
            access,
        }
    }
    fn unit(mut self, u: &'static str) -> Self {
        self.unit = Some(u);
        self
    }
    /// Checks `value` against the declared range: finite and within [min, max]. The error
    /// text names the variable, the value and the range. fmi2SetReal (parameters and the
    /// joint inputs) and fmi2DeSerializeFMUstate both use it.
    pub fn check_range(&self, value: f64) -> Result<(), String> {
        let below = self.min.is_some_and(|lo| value < lo);
        let above = self.max.is_some_and(|hi| value > hi);
        if value.is_finite() && !below && !above {
            return Ok(());
        }
        if !value.is_finite() {
            return Err(format!("{} = {value} is not finite", self.name));
        }
        let bound = |b: Option<f64>, inf: &str| b.map_or(inf.to_owned(), |b| format!("{b:e}"));
        Err(format!(
            "{} = {value:e} is outside its declared range [{}, {}]{}",
            self.name,
            bound(self.min, "-inf"),
            bound(self.max, "inf"),
            self.unit.map(|u| format!(" {u}")).unwrap_or_default()
        ))
    }
    fn range(mut self, min: Option<f64>, max: Option<f64>) -> Self {
        self.min = min;
        self.max = max;
        self
    }
}

/// The units used by the table, with their SI base-unit exponents
/// (kg, m, s, mol, rad) and factor.
pub const UNITS: [(&str, [i32; 5], f64); 15] = [
    ("s", [0, 0, 1, 0, 0], 1.0),
    ("1/s", [0, 0, -1, 0, 0], 1.0),
    ("rad", [0, 0, 0, 0, 1], 1.0),
    ("rad/s", [0, 0, -1, 0, 1], 1.0),
    ("rad/s2", [0, 0, -2, 0, 1], 1.0),
    ("m", [0, 1, 0, 0, 0], 1.0),
    ("m/s", [0, 1, -1, 0, 0], 1.0),
    ("m/s2", [0, 1, -2, 0, 0], 1.0),
    ("N", [1, 1, -2, 0, 0], 1.0),
    ("N.m", [1, 2, -2, 0, 0], 1.0),
    ("N.m.s/rad", [1, 2, -1, 0, -1], 1.0),
    ("kg", [1, 0, 0, 0, 0], 1.0),
    ("kg.m2", [1, 2, 0, 0, 0], 1.0),
    ("mol/l", [0, -3, 0, 1, 0], 1000.0),
    ("l/mol", [0, 3, 0, -1, 0], 0.001),
];

type MtuField = (
    &'static str,
    &'static str,
    Option<&'static str>,
    fn(&mut MtuParams) -> &mut f64,
);
type ActField = (
    &'static str,
    &'static str,
    Option<&'static str>,
    fn(&mut ActivationParams) -> &mut f64,
);

/// 2π [rad]: the range of the angle parameters is ±one turn.
const TAU: f64 = std::f64::consts::TAU;

/// Declared ranges (min, max) of the joint inputs, in the order external torque [N m],
/// extra damping [N m s/rad], extra inertia [kg m²]; the joint damping and added-inertia
/// parameters share the last two. Generous against the physics (a human elbow makes about
/// ±100 N m; the paper's damping and inertia perturbations are ±0.3 N m s/rad and
/// +0.039/−0.032 kg m²), so any experiment fits; values outside are refused by
/// fmi2SetReal. A total inertia must in addition stay positive (checked separately).
pub const INPUT_RANGES: [(f64, f64); 3] = [(-1e3, 1e3), (-100.0, 100.0), (-10.0, 10.0)];

/// Upper bound of `gravity_acceleration` [m/s²] (10 g).
const MAX_GRAVITY: f64 = 100.0;

/// Bound of the initial joint velocities [rad/s] (a tenth of the runaway bound
/// [`crate::instance::MAX_JOINT_SPEED`]).
const MAX_INITIAL_SPEED: f64 = 100.0;

/// Declared ranges (min, max) of the MTU parameters, in [`MTU_FIELDS`] order: a factor of
/// ten to a hundred (and more for forces) around the published values, inside the range
/// where the equations are defined (some limits are exclusive in the model: F_e > 1,
/// R_SE < 1, L_PEE0 < 1 + delta_W_des, which `Arm26::new` checks on top).
pub const MTU_RANGES: [(f64, f64); 19] = [
    (1.0, 1e5),    // F_max [N]
    (1e-3, 1.0),   // l_CE_opt [m]
    (1e-2, 10.0),  // delta_W_des
    (1e-2, 10.0),  // delta_W_asc
    (0.1, 10.0),   // nu_CE_des
    (0.1, 10.0),   // nu_CE_asc
    (1e-3, 10.0),  // A_rel0
    (1e-3, 100.0), // B_rel0 [1/s]
    (0.1, 100.0),  // S_e
    (1.0, 10.0),   // F_e
    (0.1, 10.0),   // L_PEE0
    (0.1, 10.0),   // nu_PEE
    (0.0, 100.0),  // F_PEE_rel
    (1e-3, 1.0),   // l_SEE0 [m]
    (1e-4, 1.0),   // delta_U_SEE_nll
    (1e-4, 1.0),   // delta_U_SEE_l
    (1e-2, 1e5),   // delta_F_SEE0 [N]
    (0.0, 10.0),   // D_SE
    (0.0, 1.0),    // R_SE
];

/// Declared ranges (min, max) of the activation parameters, in [`ACTIVATION_FIELDS`]
/// order (Hatze: m 3.67–11.25 1/s; Kistemaker 2006: c 1.37e-4 mol/l, eta 5.27e4 l/mol,
/// k 2.9, q0 0.005, nu 3); k > 1 and q0 < 1 are checked by `Arm26::new` on top.
pub const ACTIVATION_RANGES: [(f64, f64); 6] = [
    (0.1, 100.0), // hatze_m [1/s]
    (1e-7, 1e-2), // hatze_c [mol/l]
    (1e2, 1e7),   // hatze_eta [l/mol]
    (1.0, 10.0),  // hatze_k
    (1e-4, 0.5),  // q0
    (0.1, 10.0),  // hatze_nu
];

/// MTU parameter fields, in value-reference order.
pub const MTU_FIELDS: [MtuField; 19] = [
    ("F_max", "maximum isometric CE force", Some("N"), |p| {
        &mut p.f_max
    }),
    ("l_CE_opt", "optimal CE length", Some("m"), |p| {
        &mut p.l_ce_opt
    }),
    (
        "delta_W_des",
        "width of the descending force-length limb",
        None,
        |p| &mut p.delta_w_des,
    ),
    (
        "delta_W_asc",
        "width of the ascending force-length limb",
        None,
        |p| &mut p.delta_w_asc,
    ),
    ("nu_CE_des", "exponent of the descending limb", None, |p| {
        &mut p.nu_ce_des
    }),
    ("nu_CE_asc", "exponent of the ascending limb", None, |p| {
        &mut p.nu_ce_asc
    }),
    ("A_rel0", "Hill constant A_rel,0", None, |p| &mut p.a_rel0),
    ("B_rel0", "Hill constant B_rel,0", Some("1/s"), |p| {
        &mut p.b_rel0
    }),
    (
        "S_e",
        "eccentric/concentric slope ratio at v = 0",
        None,
        |p| &mut p.s_e,
    ),
    ("F_e", "eccentric force asymptote factor", None, |p| {
        &mut p.f_e
    }),
    (
        "L_PEE0",
        "PEE rest length relative to l_CE_opt",
        None,
        |p| &mut p.l_pee0_rel,
    ),
    ("nu_PEE", "PEE exponent", None, |p| &mut p.nu_pee),
    (
        "F_PEE_rel",
        "PEE force at (1 + delta_W_des) l_CE_opt, relative to F_max",
        None,
        |p| &mut p.f_pee,
    ),
    ("l_SEE0", "SEE rest length", Some("m"), |p| &mut p.l_see0),
    (
        "delta_U_SEE_nll",
        "relative SEE stretch at the end of the toe region",
        None,
        |p| &mut p.delta_u_see_nll,
    ),
    (
        "delta_U_SEE_l",
        "relative SEE stretch of the linear region",
        None,
        |p| &mut p.delta_u_see_l,
    ),
    (
        "delta_F_SEE0",
        "SEE force at the end of the toe region",
        Some("N"),
        |p| &mut p.delta_f_see0,
    ),
    ("D_SE", "SDE damping scale", None, |p| &mut p.d_se),
    ("R_SE", "SDE offset", None, |p| &mut p.r_se),
];

/// Activation parameter fields, in value-reference order.
pub const ACTIVATION_FIELDS: [ActField; 6] = [
    ("hatze_m", "Hatze rate constant m", Some("1/s"), |p| {
        &mut p.m
    }),
    ("hatze_c", "Hatze constant c", Some("mol/l"), |p| &mut p.c),
    ("hatze_eta", "Hatze constant eta", Some("l/mol"), |p| {
        &mut p.eta
    }),
    ("hatze_k", "Hatze length constant k", None, |p| &mut p.k),
    ("q0", "minimum activity q0", None, |p| &mut p.q0),
    ("hatze_nu", "Hatze exponent nu", None, |p| &mut p.nu),
];

type JointOut = (
    u32,
    &'static str,
    &'static str,
    &'static str,
    fn(&Evaluation, usize) -> f64,
);
const JOINT_OUTPUTS: [JointOut; 7] = [
    (
        ARM26_VR_ANGLE,
        "angle",
        "joint angle, flexion (anteversion) positive",
        "rad",
        |e, j| e.angle[j],
    ),
    (
        ARM26_VR_VELOCITY,
        "velocity",
        "joint angular velocity",
        "rad/s",
        |e, j| e.velocity[j],
    ),
    (
        ARM26_VR_ACCELERATION,
        "acceleration",
        "joint angular acceleration",
        "rad/s2",
        |e, j| e.acceleration[j],
    ),
    (
        ARM26_VR_MUSCLE_TORQUE,
        "muscle_torque",
        "net torque of all muscles on the joint, flexion positive",
        "N.m",
        |e, j| e.muscle_torque[j],
    ),
    (
        ARM26_VR_CONSTRAINT_FORCE_X,
        "constraint_force_x",
        "joint constraint force on the distal segment, world x (anterior)",
        "N",
        |e, j| e.constraint_force[j][0],
    ),
    (
        ARM26_VR_CONSTRAINT_FORCE_Z,
        "constraint_force_z",
        "joint constraint force on the distal segment, world z (superior)",
        "N",
        |e, j| e.constraint_force[j][1],
    ),
    (
        ARM26_VR_CONSTRAINT_FORCE,
        "constraint_force",
        "magnitude of the joint constraint force",
        "N",
        |e, j| arm26_model::model::skeleton::norm(e.constraint_force[j]),
    ),
];

type MuscleOut = (
    u32,
    &'static str,
    &'static str,
    Option<&'static str>,
    fn(&MuscleState) -> f64,
);
const MUSCLE_OUTPUTS: [MuscleOut; 15] = [
    (
        ARM26_MUSCLE_U_SEEN,
        "u_seen",
        "stimulation after clamping to [0, 1] (paper eq. 1)",
        None,
        |m| m.stimulation,
    ),
    (
        ARM26_MUSCLE_GAMMA,
        "gamma",
        "Hatze gamma (relative free Ca2+ concentration)",
        None,
        |m| m.gamma,
    ),
    (
        ARM26_MUSCLE_ACTIVATION,
        "activation",
        "activity q that drives the CE",
        None,
        |m| m.activation,
    ),
    (
        ARM26_MUSCLE_L_CE,
        "l_CE",
        "contractile element length",
        Some("m"),
        |m| m.l_ce,
    ),
    (
        ARM26_MUSCLE_V_CE,
        "v_CE",
        "contractile element velocity (negative: shortening)",
        Some("m/s"),
        |m| m.forces.v_ce,
    ),
    (
        ARM26_MUSCLE_L_MTU,
        "l_MTU",
        "muscle-tendon unit length along the via-ellipse path",
        Some("m"),
        |m| m.l_mtu,
    ),
    (
        ARM26_MUSCLE_V_MTU,
        "v_MTU",
        "muscle-tendon unit lengthening velocity",
        Some("m/s"),
        |m| m.v_mtu,
    ),
    (
        ARM26_MUSCLE_F_MTU,
        "F_MTU",
        "muscle-tendon unit force",
        Some("N"),
        |m| m.forces.f_mtu,
    ),
    (
        ARM26_MUSCLE_F_CE,
        "F_CE",
        "contractile element force",
        Some("N"),
        |m| m.forces.f_ce,
    ),
    (
        ARM26_MUSCLE_F_PEE,
        "F_PEE",
        "parallel elastic element force",
        Some("N"),
        |m| m.forces.f_pee,
    ),
    (
        ARM26_MUSCLE_F_SEE,
        "F_SEE",
        "serial elastic element force",
        Some("N"),
        |m| m.forces.f_see,
    ),
    (
        ARM26_MUSCLE_F_SDE,
        "F_SDE",
        "serial damping element force",
        Some("N"),
        |m| m.forces.f_sde,
    ),
    (
        ARM26_MUSCLE_F_ISOM,
        "F_isom",
        "isometric force-length factor",
        None,
        |m| m.forces.f_isom,
    ),
    (
        ARM26_MUSCLE_MOMENT_ARM_SHOULDER,
        "moment_arm_shoulder",
        "moment arm about the shoulder, positive = anteverting",
        Some("m"),
        |m| m.moment_arm[0],
    ),
    (
        ARM26_MUSCLE_MOMENT_ARM_ELBOW,
        "moment_arm_elbow",
        "moment arm about the elbow, positive = flexing",
        Some("m"),
        |m| m.moment_arm[1],
    ),
];

/// Accessor of a Real configuration field.
type RealField = fn(&mut Config) -> &mut f64;
/// Accessor of a Boolean configuration field.
type FlagField = fn(&mut Config) -> &mut bool;

fn build() -> Vec<Variable> {
    use Causality::*;
    let mut v = Vec::new();
    let mut time = Variable::new(
        ARM26_VR_TIME,
        "time".into(),
        "simulation time".into(),
        Independent,
        Access::Time,
    );
    time.unit = Some("s");
    v.push(time);
    let defaults = Config::default();
    let joint_inputs = [
        (
            ARM26_VR_EXTERNAL_TORQUE,
            "external_torque",
            "external torque on the joint (perturbation, exoskeleton), flexion positive",
            "N.m",
            INPUT_RANGES[0],
        ),
        (
            ARM26_VR_EXTRA_DAMPING,
            "extra_damping",
            "extra viscous damping on the joint, torque -b*velocity",
            "N.m.s/rad",
            INPUT_RANGES[1],
        ),
        (
            ARM26_VR_EXTRA_INERTIA,
            "extra_inertia",
            "extra rotational inertia carried by the distal segment (total must stay positive)",
            "kg.m2",
            INPUT_RANGES[2],
        ),
    ];
    // inputs
    for (i, m) in MUSCLE_NAMES.iter().enumerate() {
        let mut x = Variable::new(
            ARM26_VR_STIMULATION + i as u32,
            format!("{m}.u"),
            "neural stimulation u; values outside [0, 1] are clamped with a warning (paper eq. 1)"
                .into(),
            Input,
            Access::Input(InputSlot::Stimulation(i)),
        )
        .range(Some(0.0), Some(1.0));
        x.start = Some(arm26_model::reference::PHASES[0][i]);
        v.push(x);
    }
    for (base, field, desc, unit, (lo, hi)) in joint_inputs {
        for (j, joint) in JOINT_NAMES.iter().enumerate() {
            let slot = match field {
                "external_torque" => InputSlot::ExternalTorque(j),
                "extra_damping" => InputSlot::ExtraDamping(j),
                _ => InputSlot::ExtraInertia(j),
            };
            let mut x = Variable::new(
                base + j as u32,
                format!("{joint}.{field}"),
                desc.into(),
                Input,
                Access::Input(slot),
            )
            .unit(unit)
            .range(Some(lo), Some(hi));
            x.start = Some(0.0);
            v.push(x);
        }
    }
    let direct: Vec<u32> = (0..N_JOINTS as u32)
        .flat_map(|j| {
            [
                ARM26_VR_EXTERNAL_TORQUE + j,
                ARM26_VR_EXTRA_DAMPING + j,
                ARM26_VR_EXTRA_INERTIA + j,
            ]
        })
        .collect();
    // joint outputs
    for (base, field, desc, unit, f) in JOINT_OUTPUTS {
        for (j, joint) in JOINT_NAMES.iter().enumerate() {
            let mut x = Variable::new(
                base + j as u32,
                format!("{joint}.{field}"),
                desc.into(),
                Output,
                Access::Joint(j, f),
            )
            .unit(unit);
            // accelerations and constraint forces feed the joint inputs straight through
            if matches!(
                base,
                ARM26_VR_ACCELERATION
                    | ARM26_VR_CONSTRAINT_FORCE_X
                    | ARM26_VR_CONSTRAINT_FORCE_Z
                    | ARM26_VR_CONSTRAINT_FORCE
            ) {
                x.depends_on = direct.clone();
            }
            v.push(x);
        }
    }
    // muscle outputs
    for (i, m) in MUSCLE_NAMES.iter().enumerate() {
        let block = ARM26_VR_MUSCLE_OUTPUTS + i as u32 * ARM26_VR_MUSCLE_STRIDE;
        for (off, field, desc, unit, f) in MUSCLE_OUTPUTS {
            let mut x = Variable::new(
                block + off,
                format!("{m}.{field}"),
                desc.into(),
                Output,
                Access::Muscle(i, f),
            );
            x.unit = unit;
            if off == ARM26_MUSCLE_U_SEEN {
                x.depends_on = vec![ARM26_VR_STIMULATION + i as u32];
            }
            v.push(x);
        }
        for k in 0..N_ELLIPSES {
            for (c, suffix, what) in [
                (0, "_x", "world x component"),
                (1, "_z", "world z component"),
                (2, "", "magnitude"),
            ] {
                let vr = block + ARM26_MUSCLE_CONTACT_FORCE + 3 * k as u32 + c as u32;
                let desc = format!("muscle-bone contact force at via-ellipse {}, {what} (0 when the ellipse is inactive)", k + 1);
                v.push(
                    Variable::new(
                        vr,
                        format!("{m}.ellipse{}.contact_force{suffix}", k + 1),
                        desc,
                        Output,
                        Access::Contact(i, k, c),
                    )
                    .unit("N"),
                );
            }
        }
    }
    // parameters
    let flags: [(u32, &str, &str, FlagField); 3] = [
        (
            ARM26_VR_SHOULDER_LOCKED,
            "shoulder.locked",
            "lock the shoulder at shoulder.locked_angle (the paper's experiments)",
            |c| &mut c.params.options.shoulder_locked,
        ),
        (
            ARM26_VR_GRAVITY_ON,
            "gravity",
            "apply gravity along -z (false: horizontal plane)",
            |c| &mut c.params.options.gravity,
        ),
        (
            ARM26_VR_MUSCLES_ACTIVE,
            "muscles_active",
            "muscles produce force (false: the torque-driven comparison model)",
            |c| &mut c.params.options.muscles,
        ),
    ];
    for (vr, name, desc, f) in flags {
        let mut d = defaults.clone();
        let mut x = Variable::new(vr, name.into(), desc.into(), Parameter, Access::Flag(f));
        x.ty = Type::Boolean;
        x.start = Some(f64::from(u8::from(*f(&mut d))));
        v.push(x);
    }
    type ConfigField = (
        u32,
        String,
        String,
        Option<&'static str>,
        Option<f64>,
        Option<f64>,
        fn(&mut Config) -> &mut f64,
    );
    let mut cfg: Vec<ConfigField> = vec![
        (
            ARM26_VR_SHOULDER_LOCKED_ANGLE,
            "shoulder.locked_angle".into(),
            "shoulder anteversion angle when locked (paper: 30 deg)".into(),
            Some("rad"),
            Some(-TAU),
            Some(TAU),
            |c| &mut c.params.options.shoulder_angle,
        ),
        (
            ARM26_VR_TOLERANCE,
            "tolerance".into(),
            "relative tolerance of the integrator (absolute: 1e-3 of it); reads back the tolerance in use: fmi2SetupExperiment's, clamped into this range with a warning, unless set later".into(),
            None,
            Some(1e-12),
            Some(1e-2),
            |c| &mut c.tolerance,
        ),
        (
            ARM26_VR_GRAVITY_ACCELERATION,
            "gravity_acceleration".into(),
            "gravitational acceleration".into(),
            Some("m/s2"),
            Some(0.0),
            Some(MAX_GRAVITY),
            |c| &mut c.params.skeleton.gravity,
        ),
        (
            ARM26_VR_INITIAL_ANGLE,
            "shoulder.initial_angle".into(),
            "initial shoulder angle (ignored when locked)".into(),
            Some("rad"),
            Some(-TAU),
            Some(TAU),
            |c| &mut c.initial_angles[0],
        ),
        (
            ARM26_VR_INITIAL_ANGLE + 1,
            "elbow.initial_angle".into(),
            "initial elbow flexion angle".into(),
            Some("rad"),
            Some(-TAU),
            Some(TAU),
            |c| &mut c.initial_angles[1],
        ),
        (
            ARM26_VR_INITIAL_VELOCITY,
            "shoulder.initial_velocity".into(),
            "initial shoulder velocity (ignored when locked)".into(),
            Some("rad/s"),
            Some(-MAX_INITIAL_SPEED),
            Some(MAX_INITIAL_SPEED),
            |c| &mut c.initial_velocities[0],
        ),
        (
            ARM26_VR_INITIAL_VELOCITY + 1,
            "elbow.initial_velocity".into(),
            "initial elbow velocity".into(),
            Some("rad/s"),
            Some(-MAX_INITIAL_SPEED),
            Some(MAX_INITIAL_SPEED),
            |c| &mut c.initial_velocities[1],
        ),
        (
            ARM26_VR_JOINT_DAMPING,
            "shoulder.damping".into(),
            "passive viscous shoulder damping".into(),
            Some("N.m.s/rad"),
            Some(INPUT_RANGES[1].0),
            Some(INPUT_RANGES[1].1),
            |c| &mut c.params.skeleton.joint_damping[0],
        ),
        (
            ARM26_VR_JOINT_DAMPING + 1,
            "elbow.damping".into(),
            "passive viscous elbow damping (e.g. the exoskeleton's)".into(),
            Some("N.m.s/rad"),
            Some(INPUT_RANGES[1].0),
            Some(INPUT_RANGES[1].1),
            |c| &mut c.params.skeleton.joint_damping[1],
        ),
        (
            ARM26_VR_ADDED_INERTIA,
            "upper_arm.added_inertia".into(),
            "rotational inertia added to the upper arm (exoskeleton)".into(),
            Some("kg.m2"),
            Some(INPUT_RANGES[2].0),
            Some(INPUT_RANGES[2].1),
            |c| &mut c.params.skeleton.added_inertia[0],
        ),
        (
            ARM26_VR_ADDED_INERTIA + 1,
            "forearm.added_inertia".into(),
            "rotational inertia added to the forearm (exoskeleton, Bhanpuri 2014)".into(),
            Some("kg.m2"),
            Some(INPUT_RANGES[2].0),
            Some(INPUT_RANGES[2].1),
            |c| &mut c.params.skeleton.added_inertia[1],
        ),
    ];
    let segs: [(u32, &str, [RealField; 4]); 2] = [
        (
            ARM26_VR_UPPER_ARM,
            "upper_arm",
            [
                |c| &mut c.params.skeleton.upper_arm.mass,
                |c| &mut c.params.skeleton.upper_arm.com,
                |c| &mut c.params.skeleton.upper_arm.length,
                |c| &mut c.params.skeleton.upper_arm.inertia,
            ],
        ),
        (
            ARM26_VR_FOREARM,
            "forearm",
            [
                |c| &mut c.params.skeleton.forearm.mass,
                |c| &mut c.params.skeleton.forearm.com,
                |c| &mut c.params.skeleton.forearm.length,
                |c| &mut c.params.skeleton.forearm.inertia,
            ],
        ),
    ];
    for (base, seg, fs) in segs {
        let fields = [
            ("mass", "mass", "kg", (0.0, 100.0)),
            (
                "com",
                "distance of the CoM from the proximal joint",
                "m",
                (0.0, 2.0),
            ),
            (
                "length",
                "joint-to-joint length (forearm: to the wrist)",
                "m",
                (0.0, 2.0),
            ),
            (
                "inertia",
                "moment of inertia about the CoM",
                "kg.m2",
                (1e-6, 10.0),
            ),
        ];
        for (k, (field, desc, unit, (lo, hi))) in fields.iter().enumerate() {
            cfg.push((
                base + k as u32,
                format!("{seg}.{field}"),
                format!("{seg} {desc}"),
                Some(unit),
                Some(*lo),
                Some(*hi),
                fs[k],
            ));
        }
    }
    for (vr, name, desc, unit, min, max, f) in cfg {
        let mut d = defaults.clone();
        let mut x = Variable::new(vr, name, desc, Parameter, Access::Config(f)).range(min, max);
        x.unit = unit;
        x.start = Some(*f(&mut d));
        v.push(x);
    }
    for (i, m) in MUSCLE_NAMES.iter().enumerate() {
        let block = ARM26_VR_MUSCLE_PARAMS + i as u32 * ARM26_VR_MUSCLE_STRIDE;
        for (k, (field, desc, unit, f)) in MTU_FIELDS.iter().enumerate() {
            let mut p = defaults.params.muscles[i].mtu;
            let mut x = Variable::new(
                block + k as u32,
                format!("{m}.{field}"),
                format!("{m}: {desc}"),
                Parameter,
                Access::Mtu(i, *f),
            );
            x.unit = *unit;
            x.start = Some(*f(&mut p));
            let (lo, hi) = MTU_RANGES[k];
            v.push(x.range(Some(lo), Some(hi)));
        }
        for (k, (field, desc, unit, f)) in ACTIVATION_FIELDS.iter().enumerate() {
            let mut p = defaults.params.muscles[i].activation;
            let vr = block + ARM26_MUSCLE_ACTIVATION_PARAMS + k as u32;
            let mut x = Variable::new(
                vr,
                format!("{m}.{field}"),
                format!("{m}: {desc}"),
                Parameter,
                Access::Activation(i, *f),
            );
            x.unit = *unit;
            x.start = Some(*f(&mut p));
            let (lo, hi) = ACTIVATION_RANGES[k];
            v.push(x.range(Some(lo), Some(hi)));
        }
    }
    v
}

/// The variable table and its index by value reference.
pub struct Tables {
    /// The variables, in the order of `ModelVariables` (1-based XML index = position + 1).
    vars: Vec<Variable>,
    /// Position in `vars` + 1 (0: no such variable), indexed by value reference, for the
    /// non-Boolean ([0]) and the Boolean ([1]) variables: a lookup is an index, not a hash
    /// (a master reads ~170 outputs a communication step; hashing took an eighth of a
    /// 1 ms-stepped run). The value references lie below 7000, so each table holds a few
    /// thousand entries.
    index: [Vec<u32>; 2],
}

/// The tables of the live holders (instances, a pinned in-process copy); empty (no
/// allocation: `Weak::new`) when there are none.
static LIVE: Mutex<Weak<Tables>> = Mutex::new(Weak::new());

impl Tables {
    fn build() -> Self {
        let vars = build();
        let mut index = [Vec::new(), Vec::new()];
        for (k, v) in vars.iter().enumerate() {
            let t = &mut index[usize::from(v.ty == Type::Boolean)];
            let at = v.vr as usize;
            if t.len() <= at {
                t.resize(at + 1, 0);
            }
            t[at] = k as u32 + 1;
        }
        Self { vars, index }
    }

    /// The tables shared by every live holder, built if there is none. The last holder to
    /// drop its `Arc` frees them (see the `Drop` impl). Never drop an `Arc<Tables>` while
    /// holding `LIVE` (the drop locks it).
    pub fn shared() -> Arc<Self> {
        let mut live = LIVE.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some(t) = live.upgrade() {
            return t;
        }
        let t = Arc::new(Self::build());
        *live = Arc::downgrade(&t);
        t
    }

    /// The variables, in the order of `ModelVariables` (1-based XML index = position + 1).
    pub fn vars(&self) -> &[Variable] {
        &self.vars
    }

    /// The variable with value reference `vr` and type `ty`.
    #[inline]
    pub fn lookup(&self, vr: u32, ty: Type) -> Option<&Variable> {
        let k = *self.index[usize::from(ty == Type::Boolean)].get(vr as usize)?;
        self.vars.get((k as usize).checked_sub(1)?)
    }
}

impl Drop for Tables {
    /// Runs when the last `Arc` is dropped. The registry's `Weak` would keep the `Arc`'s
    /// allocation alive (a leak at dlclose), so it is reset if it refers to these tables
    /// (strong count 0: nobody can upgrade it any more); newer tables registered by another
    /// thread meanwhile are left alone.
    fn drop(&mut self) {
        let mut live = LIVE.lock().unwrap_or_else(PoisonError::into_inner);
        if live.strong_count() == 0 {
            *live = Weak::new();
        }
    }
}

/// The table, in the order of `ModelVariables` (1-based XML index = position + 1), for the
/// in-process users (modelDescription.xml, documentation, header, tests). It pins the
/// shared tables for the life of the process: never call it from an FMU entry point (it
/// would leak the table at every dlclose); they use the instance's [`Tables`].
pub fn table() -> &'static [Variable] {
    static PINNED: OnceLock<Arc<Tables>> = OnceLock::new();
    PINNED.get_or_init(Tables::shared).vars()
}

/// Reads a parameter or input value from a configuration and input set.
pub fn read_setting(
    var: &Variable,
    cfg: &mut Config,
    inputs: &arm26_model::model::Inputs,
) -> Option<f64> {
    Some(match var.access {
        Access::Config(f) => *f(cfg),
        Access::Mtu(i, f) => *f(&mut cfg.params.muscles[i].mtu),
        Access::Activation(i, f) => *f(&mut cfg.params.muscles[i].activation),
        Access::Flag(f) => f64::from(u8::from(*f(cfg))),
        Access::Input(slot) => match slot {
            InputSlot::Stimulation(i) => inputs.stimulation[i],
            InputSlot::ExternalTorque(j) => inputs.external_torque[j],
            InputSlot::ExtraDamping(j) => inputs.extra_damping[j],
            InputSlot::ExtraInertia(j) => inputs.extra_inertia[j],
        },
        _ => return None,
    })
}

/// Reads an output from an evaluation.
pub fn read_output(var: &Variable, ev: &Evaluation) -> Option<f64> {
    Some(match var.access {
        Access::Joint(j, f) => f(ev, j),
        Access::Muscle(i, f) => f(&ev.muscles[i]),
        Access::Contact(i, k, c) => {
            let v = ev.muscles[i].contact_force[k];
            match c {
                0 => v[0],
                1 => v[1],
                _ => arm26_model::model::skeleton::norm(v),
            }
        }
        _ => return None,
    })
}

const _: () = assert!(
    N_MUSCLES as u32 * ARM26_VR_MUSCLE_STRIDE + ARM26_VR_MUSCLE_OUTPUTS <= ARM26_VR_SHOULDER_LOCKED
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_value_references_are_unique() {
        let t = table();
        let mut names: Vec<&str> = t.iter().map(|v| v.name.as_str()).collect();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), t.len(), "duplicate names");
        let mut vrs: Vec<(u32, bool)> = t.iter().map(|v| (v.vr, v.ty == Type::Boolean)).collect();
        vrs.sort_unstable();
        vrs.dedup();
        assert_eq!(vrs.len(), t.len(), "duplicate value references");
        let tables = Tables::shared();
        for v in t {
            assert_eq!(
                tables.lookup(v.vr, v.ty).map(|x| x.name.as_str()),
                Some(v.name.as_str())
            );
        }
        // every other value reference, of either kind, is unknown
        let known: std::collections::HashSet<(u32, bool)> = vrs.iter().copied().collect();
        for vr in (0..8000).chain([u32::MAX - 1, u32::MAX]) {
            for ty in [Type::Real, Type::Boolean] {
                if !known.contains(&(vr, ty == Type::Boolean)) {
                    assert!(tables.lookup(vr, ty).is_none(), "{vr} {ty:?}");
                }
            }
        }
    }

    #[test]
    fn the_shared_tables_are_freed_with_their_last_holder() {
        let a = Tables::shared();
        let b = Tables::shared();
        assert!(Arc::ptr_eq(&a, &b), "live holders share one table");
        let probe = Arc::downgrade(&a);
        drop((a, b));
        match probe.upgrade() {
            // a concurrent test's table() pinned them (for the rest of the process)
            Some(t) => assert_eq!(t.vars().as_ptr(), table().as_ptr()),
            None => {
                // probe keeps the allocation, so its address cannot have been reused
                let live = LIVE.lock().unwrap_or_else(PoisonError::into_inner);
                assert!(!live.ptr_eq(&probe), "the registry still refers to them");
            }
        }
    }

    #[test]
    fn real_parameters_and_inputs_have_a_range_holding_their_start() {
        for v in table() {
            if matches!(v.causality, Causality::Parameter | Causality::Input) && v.ty == Type::Real
            {
                let (Some(lo), Some(hi), Some(s)) = (v.min, v.max, v.start) else {
                    panic!("{} has no min, max or start", v.name);
                };
                assert!(lo < hi && (lo..=hi).contains(&s), "{}", v.name);
                assert!(v.check_range(s).is_ok());
                let e = v.check_range(hi * 2.0 + 1.0).unwrap_err();
                assert!(e.contains(&v.name) && e.contains("declared range"), "{e}");
                let e = v.check_range(f64::NAN).unwrap_err();
                assert!(e.contains("not finite"), "{e}");
            }
        }
    }

    #[test]
    fn parameters_and_inputs_have_starts_outputs_none() {
        for v in table() {
            match v.causality {
                Causality::Parameter | Causality::Input => assert!(v.start.is_some(), "{}", v.name),
                Causality::Output | Causality::Independent => {
                    assert!(v.start.is_none(), "{}", v.name)
                }
            }
        }
    }
}
