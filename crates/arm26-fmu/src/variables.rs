//! The variable table of `Arm26.fmu`: every variable with its value reference, name,
//! causality, type, unit, range, start value and how it is read or written.
//! fmi2Get*/fmi2Set*, `modelDescription.xml`, the documentation page and the FMU-state
//! serialization are all derived from it.
//!
//! The table is static data: [`GROUPS`] holds rows of `&'static str` field names,
//! descriptions and units, ranges and typed accessor function pointers (a parameter is read
//! through `fn(&T) -> &f64` and written through `fn(&mut T) -> &mut f64`, an output is read
//! from the [`Evaluation`]). A group repeats its rows once per joint, segment or muscle
//! (and the contact forces per via-ellipse and component) at value references computed
//! from the [`crate::vr`] constants. Two arrays computed at compile time list the variables
//! in table order (the order of `ModelVariables`) and index them by (type, value
//! reference), so [`lookup`] is one load without allocation; a value reference used twice
//! for one type, or a row outside its block, fails the build. Names and the per-member
//! descriptions ("Elbow_flexor: optimal CE length") are formatted on demand ([`Name`],
//! [`Description`]) by the XML, the documentation page and error messages, never by
//! get/set; start values are read through the getters from `Config::default()` and
//! [`start_inputs`].
//!
//! Why static: nothing on the heap is owned by a static, so nothing is left behind when
//! the host unloads the FMU binary (dlclose frees no static's heap blocks), and the
//! instances need no shared, reference-counted copy of the table.

use super::vr::*;
use arm26_model::model::{
    skeleton::norm, ActivationParams, ArmParams, Evaluation, Inputs, MtuParams, MuscleState,
    SegmentParams, JOINT_NAMES, MUSCLE_NAMES, N_ELLIPSES, N_JOINTS,
};
use std::fmt;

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

/// The inputs of a new instance (the start values of the inputs): the stimulation of the
/// reference flexion's hold phase, no external torque, damping or inertia.
pub fn start_inputs() -> Inputs {
    Inputs {
        stimulation: arm26_model::reference::PHASES[0],
        ..Default::default()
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
}

/// FMI base type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    /// fmi2Real.
    Real,
    /// fmi2Boolean.
    Boolean,
}

/// The typed accessors of one field of a `T`: read by reference, written through `&mut`.
pub struct Field<T, V = f64> {
    /// Reads the field.
    pub get: fn(&T) -> &V,
    /// Writes the field.
    pub set: fn(&mut T) -> &mut V,
}

// by hand: derived impls would require `T: Copy`, but function pointers copy anyway
impl<T, V> Clone for Field<T, V> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<T, V> Copy for Field<T, V> {}

/// The [`Field`] at a path below the accessed value (`field!(params.options.gravity)`).
macro_rules! field {
    ($($path:tt)+) => {
        Field {
            get: |x| &x.$($path)+,
            set: |x| &mut x.$($path)+,
        }
    };
}

/// Which input array; the variable's member (muscle or joint) indexes it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InputSlot {
    /// Muscle stimulations.
    Stimulation,
    /// External torques on the joints.
    ExternalTorque,
    /// Extra damping on the joints.
    ExtraDamping,
    /// Extra inertia on the segments.
    ExtraInertia,
}

impl InputSlot {
    /// The input array.
    pub fn values(self, inputs: &Inputs) -> &[f64] {
        match self {
            Self::Stimulation => &inputs.stimulation,
            Self::ExternalTorque => &inputs.external_torque,
            Self::ExtraDamping => &inputs.extra_damping,
            Self::ExtraInertia => &inputs.extra_inertia,
        }
    }

    /// The input array, to write.
    pub fn values_mut(self, inputs: &mut Inputs) -> &mut [f64] {
        match self {
            Self::Stimulation => &mut inputs.stimulation,
            Self::ExternalTorque => &mut inputs.external_torque,
            Self::ExtraDamping => &mut inputs.extra_damping,
            Self::ExtraInertia => &mut inputs.extra_inertia,
        }
    }
}

/// How the variables of a row are read or written; the member (joint, segment, muscle)
/// comes from the variable.
#[derive(Clone, Copy)]
pub enum Access {
    /// A Boolean field of the configuration.
    Flag(Field<Config, bool>),
    /// A Real field of the configuration.
    Config(Field<Config>),
    /// A Real field of the member segment's parameters.
    Segment(Field<SegmentParams>),
    /// A Real field of the member muscle's MTU parameters.
    Mtu(Field<MtuParams>),
    /// A Real field of the member muscle's activation parameters.
    Activation(Field<ActivationParams>),
    /// The member's element of an input array.
    Input(InputSlot),
    /// A joint output (evaluation, joint index).
    Joint(fn(&Evaluation, usize) -> f64),
    /// A muscle output.
    Muscle(fn(&MuscleState) -> f64),
    /// A contact-force output at the variable's via-ellipse: component 0 x, 1 z,
    /// 2 magnitude.
    Contact(usize),
}

/// Inputs an output depends on directly (declared in ModelStructure).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Feedthrough {
    /// None: the output depends on the state only.
    None,
    /// The six joint inputs (external torque, extra damping and inertia of both joints).
    JointInputs,
    /// The stimulation of the variable's muscle.
    OwnStimulation,
}

/// One row of the table: a variable, or the variables of a field repeated per member.
#[derive(Clone, Copy)]
pub struct Row {
    /// Value reference: of the variable of member 0 ([`Layout::RowMajor`]), or the offset
    /// inside a member's block ([`Layout::Blocks`]).
    pub vr: u32,
    /// The name, or the field after `<member>.` (per-ellipse rows: after
    /// `<member>.ellipse<k>.`).
    pub field: &'static str,
    /// What it is (see [`Group::describe`] for the per-member descriptions).
    pub description: &'static str,
    /// Unit (declared in the XML's UnitDefinitions), if any.
    pub unit: Option<&'static str>,
    /// Declared range (min, max): every Real parameter and input has one.
    pub range: Option<(f64, f64)>,
    /// How the variables are read or written.
    pub access: Access,
    /// Direct dependencies on inputs (outputs only).
    pub feedthrough: Feedthrough,
}

impl Row {
    /// A row without description (see [`Row::about`]), unit, range or feedthrough.
    const fn new(vr: u32, field: &'static str, access: Access) -> Self {
        Self {
            vr,
            field,
            description: "",
            unit: None,
            range: None,
            access,
            feedthrough: Feedthrough::None,
        }
    }
    const fn about(self, description: &'static str) -> Self {
        Self {
            description,
            ..self
        }
    }
    const fn unit(self, unit: &'static str) -> Self {
        Self {
            unit: Some(unit),
            ..self
        }
    }
    const fn range(self, range: (f64, f64)) -> Self {
        Self {
            range: Some(range),
            ..self
        }
    }
    const fn feeds(self, feedthrough: Feedthrough) -> Self {
        Self {
            feedthrough,
            ..self
        }
    }
}

/// What a group's rows are repeated for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Members {
    /// Once; the row's field is the whole name.
    One,
    /// Per joint ([`JOINT_NAMES`]).
    Joints,
    /// Per segment ([`SEGMENT_NAMES`]; segment j is the one distal to joint j).
    Segments,
    /// Per muscle ([`MUSCLE_NAMES`]).
    Muscles,
}

/// Names of the segments, upper arm then forearm.
pub const SEGMENT_NAMES: [&str; N_JOINTS] = ["upper_arm", "forearm"];

impl Members {
    /// The members' names, in index order.
    pub const fn names(self) -> &'static [&'static str] {
        match self {
            Self::One => &[""],
            Self::Joints => &JOINT_NAMES,
            Self::Segments => &SEGMENT_NAMES,
            Self::Muscles => &MUSCLE_NAMES,
        }
    }
}

/// Where the variables of a group lie, and in which order they are listed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Layout {
    /// Row by row, every member of a row in turn: value reference = row's + member index.
    RowMajor,
    /// Member by member, each member's rows then its per-ellipse rows: value reference =
    /// `base + member × stride + row's` (per-ellipse rows: `+ ellipse × number of
    /// per-ellipse rows` on top).
    Blocks {
        /// Block of member 0.
        base: u32,
        /// Distance between two members' blocks.
        stride: u32,
    },
}

/// Rows of one causality and type, repeated per member.
pub struct Group {
    /// Causality of the variables.
    pub causality: Causality,
    /// Type of the variables.
    pub ty: Type,
    /// What the rows are repeated for.
    pub members: Members,
    /// Value references and order.
    pub layout: Layout,
    /// The description of a member's variable: the row's (`None`) or
    /// `<member><separator><row's>` (`Some(separator)`).
    pub describe: Option<&'static str>,
    /// The rows.
    pub rows: &'static [Row],
    /// Rows repeated per via-ellipse after `rows` in a member's block (the contact forces,
    /// one row per component; [`Layout::Blocks`] only).
    pub per_ellipse: &'static [Row],
}

impl Group {
    /// Rows in [`Layout::RowMajor`], described as they are, nothing per ellipse.
    const fn new(causality: Causality, ty: Type, members: Members, rows: &'static [Row]) -> Self {
        Self {
            causality,
            ty,
            members,
            layout: Layout::RowMajor,
            describe: None,
            rows,
            per_ellipse: &[],
        }
    }
    const fn blocks(self, base: u32, stride: u32) -> Self {
        Self {
            layout: Layout::Blocks { base, stride },
            ..self
        }
    }
    const fn describe(self, separator: &'static str) -> Self {
        Self {
            describe: Some(separator),
            ..self
        }
    }
    const fn per_ellipse(self, rows: &'static [Row]) -> Self {
        Self {
            per_ellipse: rows,
            ..self
        }
    }
}

/// The units used by the table, with their SI base-unit exponents
/// (kg, m, s, mol, rad) and factor; "1" is a dimensionless quantity (no exponents).
pub const UNITS: [(&str, [i32; 5], f64); 16] = [
    ("1", [0, 0, 0, 0, 0], 1.0),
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

/// The display units (unit, display unit, factor: value in the display unit = factor ·
/// value in the unit): angles and angular velocities in degrees. Every variable in one of
/// these units is displayed in its display unit.
pub const DISPLAY_UNITS: [(&str, &str, f64); 2] = [
    ("rad", "deg", 180.0 / std::f64::consts::PI),
    ("rad/s", "deg/s", 180.0 / std::f64::consts::PI),
];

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

use Access as A;
use Causality::{Input, Output, Parameter};
use Feedthrough::{JointInputs, OwnStimulation};

/// The muscle outputs of a muscle's block, at the `ARM26_MUSCLE_*` offsets.
#[rustfmt::skip]
const MUSCLE_OUTPUTS: &[Row] = &[
    Row::new(ARM26_MUSCLE_U_SEEN, "u_seen", A::Muscle(|m| m.stimulation)).unit("1")
        .feeds(OwnStimulation).about("stimulation after clamping to [0, 1] (paper eq. 1)"),
    Row::new(ARM26_MUSCLE_GAMMA, "gamma", A::Muscle(|m| m.gamma)).unit("1")
        .about("Hatze gamma (relative free Ca2+ concentration)"),
    Row::new(ARM26_MUSCLE_ACTIVATION, "activation", A::Muscle(|m| m.activation)).unit("1")
        .about("activity q that drives the CE"),
    Row::new(ARM26_MUSCLE_L_CE, "l_CE", A::Muscle(|m| m.l_ce)).unit("m")
        .about("contractile element length"),
    Row::new(ARM26_MUSCLE_V_CE, "v_CE", A::Muscle(|m| m.forces.v_ce)).unit("m/s")
        .about("contractile element velocity (negative: shortening)"),
    Row::new(ARM26_MUSCLE_L_MTU, "l_MTU", A::Muscle(|m| m.l_mtu)).unit("m")
        .about("muscle-tendon unit length along the via-ellipse path"),
    Row::new(ARM26_MUSCLE_V_MTU, "v_MTU", A::Muscle(|m| m.v_mtu)).unit("m/s")
        .about("muscle-tendon unit lengthening velocity"),
    Row::new(ARM26_MUSCLE_F_MTU, "F_MTU", A::Muscle(|m| m.forces.f_mtu)).unit("N")
        .about("muscle-tendon unit force"),
    Row::new(ARM26_MUSCLE_F_CE, "F_CE", A::Muscle(|m| m.forces.f_ce)).unit("N")
        .about("contractile element force"),
    Row::new(ARM26_MUSCLE_F_PEE, "F_PEE", A::Muscle(|m| m.forces.f_pee)).unit("N")
        .about("parallel elastic element force"),
    Row::new(ARM26_MUSCLE_F_SEE, "F_SEE", A::Muscle(|m| m.forces.f_see)).unit("N")
        .about("serial elastic element force"),
    Row::new(ARM26_MUSCLE_F_SDE, "F_SDE", A::Muscle(|m| m.forces.f_sde)).unit("N")
        .about("serial damping element force"),
    Row::new(ARM26_MUSCLE_F_ISOM, "F_isom", A::Muscle(|m| m.forces.f_isom)).unit("1")
        .about("isometric force-length factor"),
    Row::new(ARM26_MUSCLE_MOMENT_ARM_SHOULDER, "moment_arm_shoulder",
             A::Muscle(|m| m.moment_arm[0]))
        .unit("m").about("moment arm about the shoulder, positive = anteverting"),
    Row::new(ARM26_MUSCLE_MOMENT_ARM_ELBOW, "moment_arm_elbow", A::Muscle(|m| m.moment_arm[1]))
        .unit("m").about("moment arm about the elbow, positive = flexing"),
    Row::new(ARM26_MUSCLE_PATH_POINTS, "origin_x", A::Muscle(|m| m.path.points[0][0]))
        .unit("m").about("path origin, world x (anterior)"),
    Row::new(ARM26_MUSCLE_PATH_POINTS + 1, "origin_z", A::Muscle(|m| m.path.points[0][1]))
        .unit("m").about("path origin, world z (superior)"),
    Row::new(ARM26_MUSCLE_PATH_POINTS + 2, "ellipse1.point_x", A::Muscle(|m| m.path.points[1][0]))
        .unit("m").about("where the path passes via-ellipse 1, world x"),
    Row::new(ARM26_MUSCLE_PATH_POINTS + 3, "ellipse1.point_z", A::Muscle(|m| m.path.points[1][1]))
        .unit("m").about("where the path passes via-ellipse 1, world z"),
    Row::new(ARM26_MUSCLE_PATH_POINTS + 4, "ellipse2.point_x", A::Muscle(|m| m.path.points[2][0]))
        .unit("m").about("where the path passes via-ellipse 2, world x"),
    Row::new(ARM26_MUSCLE_PATH_POINTS + 5, "ellipse2.point_z", A::Muscle(|m| m.path.points[2][1]))
        .unit("m").about("where the path passes via-ellipse 2, world z"),
    Row::new(ARM26_MUSCLE_PATH_POINTS + 6, "insertion_x", A::Muscle(|m| m.path.points[3][0]))
        .unit("m").about("path insertion, world x"),
    Row::new(ARM26_MUSCLE_PATH_POINTS + 7, "insertion_z", A::Muscle(|m| m.path.points[3][1]))
        .unit("m").about("path insertion, world z"),
];

/// The contact force at one via-ellipse, per component (the description is the
/// component's; see [`Description`]).
#[rustfmt::skip]
const CONTACT_FORCES: &[Row] = &[
    Row::new(ARM26_MUSCLE_CONTACT_FORCE, "contact_force_x", A::Contact(0)).unit("N")
        .about("world x component"),
    Row::new(ARM26_MUSCLE_CONTACT_FORCE + 1, "contact_force_z", A::Contact(1)).unit("N")
        .about("world z component"),
    Row::new(ARM26_MUSCLE_CONTACT_FORCE + 2, "contact_force", A::Contact(2)).unit("N")
        .about("magnitude"),
];

/// The parameters of a muscle's block: the MTU fields from offset 0, the activation fields
/// from `ARM26_MUSCLE_ACTIVATION_PARAMS`.
///
/// MTU ranges: a factor of ten to a hundred (and more for forces) around the published
/// values, inside the range where the equations are defined (some limits are exclusive in
/// the model: F_e > 1, R_SE < 1, L_PEE0 < 1 + delta_W_des, which `Arm26::new` checks on
/// top). Activation ranges (Hatze: m 3.67–11.25 1/s; Kistemaker 2006: c 1.37e-4 mol/l,
/// eta 5.27e4 l/mol, k 2.9, q0 0.005, nu 3); k > 1 and q0 < 1 are checked by `Arm26::new`
/// on top.
#[rustfmt::skip]
const MUSCLE_PARAMS: &[Row] = &[
    Row::new(0, "F_max", A::Mtu(field!(f_max))).unit("N").range((1.0, 1e5))
        .about("maximum isometric CE force"),
    Row::new(1, "l_CE_opt", A::Mtu(field!(l_ce_opt))).unit("m").range((1e-3, 1.0))
        .about("optimal CE length"),
    Row::new(2, "delta_W_des", A::Mtu(field!(delta_w_des))).unit("1").range((1e-2, 10.0))
        .about("width of the descending force-length limb"),
    Row::new(3, "delta_W_asc", A::Mtu(field!(delta_w_asc))).unit("1").range((1e-2, 10.0))
        .about("width of the ascending force-length limb"),
    Row::new(4, "nu_CE_des", A::Mtu(field!(nu_ce_des))).unit("1").range((0.1, 10.0))
        .about("exponent of the descending limb"),
    Row::new(5, "nu_CE_asc", A::Mtu(field!(nu_ce_asc))).unit("1").range((0.1, 10.0))
        .about("exponent of the ascending limb"),
    Row::new(6, "A_rel0", A::Mtu(field!(a_rel0))).unit("1").range((1e-3, 10.0))
        .about("Hill constant A_rel,0"),
    Row::new(7, "B_rel0", A::Mtu(field!(b_rel0))).unit("1/s").range((1e-3, 100.0))
        .about("Hill constant B_rel,0"),
    Row::new(8, "S_e", A::Mtu(field!(s_e))).unit("1").range((0.1, 100.0))
        .about("eccentric/concentric slope ratio at v = 0"),
    Row::new(9, "F_e", A::Mtu(field!(f_e))).unit("1").range((1.0, 10.0))
        .about("eccentric force asymptote factor"),
    Row::new(10, "L_PEE0", A::Mtu(field!(l_pee0_rel))).unit("1").range((0.1, 10.0))
        .about("PEE rest length relative to l_CE_opt"),
    Row::new(11, "nu_PEE", A::Mtu(field!(nu_pee))).unit("1").range((0.1, 10.0))
        .about("PEE exponent"),
    Row::new(12, "F_PEE_rel", A::Mtu(field!(f_pee))).unit("1").range((0.0, 100.0))
        .about("PEE force at (1 + delta_W_des) l_CE_opt, relative to F_max"),
    Row::new(13, "l_SEE0", A::Mtu(field!(l_see0))).unit("m").range((1e-3, 1.0))
        .about("SEE rest length"),
    Row::new(14, "delta_U_SEE_nll", A::Mtu(field!(delta_u_see_nll))).unit("1").range((1e-4, 1.0))
        .about("relative SEE stretch at the end of the toe region"),
    Row::new(15, "delta_U_SEE_l", A::Mtu(field!(delta_u_see_l))).unit("1").range((1e-4, 1.0))
        .about("relative SEE stretch of the linear region"),
    Row::new(16, "delta_F_SEE0", A::Mtu(field!(delta_f_see0))).unit("N").range((1e-2, 1e5))
        .about("SEE force at the end of the toe region"),
    Row::new(17, "D_SE", A::Mtu(field!(d_se))).unit("1").range((0.0, 10.0))
        .about("SDE damping scale"),
    Row::new(18, "R_SE", A::Mtu(field!(r_se))).unit("1").range((0.0, 1.0))
        .about("SDE offset"),
    Row::new(ARM26_MUSCLE_ACTIVATION_PARAMS, "hatze_m", A::Activation(field!(m)))
        .unit("1/s").range((0.1, 100.0)).about("Hatze rate constant m"),
    Row::new(ARM26_MUSCLE_ACTIVATION_PARAMS + 1, "hatze_c", A::Activation(field!(c)))
        .unit("mol/l").range((1e-7, 1e-2)).about("Hatze constant c"),
    Row::new(ARM26_MUSCLE_ACTIVATION_PARAMS + 2, "hatze_eta", A::Activation(field!(eta)))
        .unit("l/mol").range((1e2, 1e7)).about("Hatze constant eta"),
    Row::new(ARM26_MUSCLE_ACTIVATION_PARAMS + 3, "hatze_k", A::Activation(field!(k)))
        .unit("1").range((1.0, 10.0)).about("Hatze length constant k"),
    Row::new(ARM26_MUSCLE_ACTIVATION_PARAMS + 4, "q0", A::Activation(field!(q0)))
        .unit("1").range((1e-4, 0.5)).about("minimum activity q0"),
    Row::new(ARM26_MUSCLE_ACTIVATION_PARAMS + 5, "hatze_nu", A::Activation(field!(nu)))
        .unit("1").range((0.1, 10.0)).about("Hatze exponent nu"),
];

/// The table, in the order of `ModelVariables`.
#[rustfmt::skip]
const TABLE: [Group; 9] = [
    // No independent variable: FMI 2.0 §2.2.7 makes `time` [s] implicit when none is
    // declared. A declared one (a Real without `start`, as the standard asks) makes the FMI
    // Library of libcosim log "Start attribute is required for this causality, variability
    // and initial combination" on every load, the Reference FMUs' `time` too; the tools
    // know the time anyway (fmi2DoStep's arguments, fmi2GetRealStatus).
    Group::new(Input, Type::Real, Members::Muscles, &[
        Row::new(ARM26_VR_STIMULATION, "u", A::Input(InputSlot::Stimulation)).unit("1")
            .range((0.0, 1.0))
            .about("neural stimulation u; a value outside [0, 1] is clamped (paper eq. 1), with a warning at the first clamp of the variable in a run. Values set before fmi2ExitInitializationMode also set the initial state: gamma = u and the fibre length of the static equilibrium for u; values set later only drive the activation from there on"),
    ]),
    Group::new(Input, Type::Real, Members::Joints, &[
        Row::new(ARM26_VR_EXTERNAL_TORQUE, "external_torque", A::Input(InputSlot::ExternalTorque))
            .unit("N.m").range(INPUT_RANGES[0])
            .about("external torque on the joint (perturbation, exoskeleton), flexion positive"),
        Row::new(ARM26_VR_EXTRA_DAMPING, "extra_damping", A::Input(InputSlot::ExtraDamping))
            .unit("N.m.s/rad").range(INPUT_RANGES[1])
            .about("extra viscous damping on the joint, torque -b*velocity"),
        Row::new(ARM26_VR_EXTRA_INERTIA, "extra_inertia", A::Input(InputSlot::ExtraInertia))
            .unit("kg.m2").range(INPUT_RANGES[2])
            .about("extra rotational inertia carried by the distal segment (total must stay positive)"),
    ]),
    // accelerations and constraint forces feed the joint inputs straight through
    Group::new(Output, Type::Real, Members::Joints, &[
        Row::new(ARM26_VR_ANGLE, "angle", A::Joint(|e, j| e.angle[j])).unit("rad")
            .about("joint angle, flexion (anteversion) positive"),
        Row::new(ARM26_VR_VELOCITY, "velocity", A::Joint(|e, j| e.velocity[j])).unit("rad/s")
            .about("joint angular velocity"),
        Row::new(ARM26_VR_ACCELERATION, "acceleration", A::Joint(|e, j| e.acceleration[j]))
            .unit("rad/s2").feeds(JointInputs).about("joint angular acceleration"),
        Row::new(ARM26_VR_MUSCLE_TORQUE, "muscle_torque", A::Joint(|e, j| e.muscle_torque[j]))
            .unit("N.m").about("net torque of all muscles on the joint, flexion positive"),
        Row::new(ARM26_VR_CONSTRAINT_FORCE_X, "constraint_force_x",
                 A::Joint(|e, j| e.constraint_force[j][0]))
            .unit("N").feeds(JointInputs)
            .about("joint constraint force on the distal segment, world x (anterior)"),
        Row::new(ARM26_VR_CONSTRAINT_FORCE_Z, "constraint_force_z",
                 A::Joint(|e, j| e.constraint_force[j][1]))
            .unit("N").feeds(JointInputs)
            .about("joint constraint force on the distal segment, world z (superior)"),
        Row::new(ARM26_VR_CONSTRAINT_FORCE, "constraint_force",
                 A::Joint(|e, j| norm(e.constraint_force[j])))
            .unit("N").feeds(JointInputs).about("magnitude of the joint constraint force"),
        Row::new(ARM26_VR_POSITION_X, "position_x", A::Joint(|e, j| e.joint_position[j][0]))
            .unit("m").about("joint centre, world x (anterior; the shoulder is fixed)"),
        Row::new(ARM26_VR_POSITION_Z, "position_z", A::Joint(|e, j| e.joint_position[j][1]))
            .unit("m").about("joint centre, world z (superior)"),
    ]),
    Group::new(Output, Type::Real, Members::One, &[
        Row::new(ARM26_VR_WRIST_X, "wrist.position_x", A::Joint(|e, _| e.wrist[0])).unit("m")
            .about("the wrist (the forearm's distal end), world x"),
        Row::new(ARM26_VR_WRIST_Z, "wrist.position_z", A::Joint(|e, _| e.wrist[1])).unit("m")
            .about("the wrist, world z"),
    ]),
    Group::new(Output, Type::Real, Members::Muscles, MUSCLE_OUTPUTS)
        .blocks(ARM26_VR_MUSCLE_OUTPUTS, ARM26_VR_MUSCLE_STRIDE)
        .per_ellipse(CONTACT_FORCES),
    Group::new(Parameter, Type::Boolean, Members::One, &[
        Row::new(ARM26_VR_SHOULDER_LOCKED, "shoulder.locked",
                 A::Flag(field!(params.options.shoulder_locked)))
            .about("lock the shoulder at shoulder.locked_angle (the paper's experiments)"),
        Row::new(ARM26_VR_GRAVITY_ON, "gravity", A::Flag(field!(params.options.gravity)))
            .about("apply gravity along -z (false: horizontal plane)"),
        Row::new(ARM26_VR_MUSCLES_ACTIVE, "muscles_active", A::Flag(field!(params.options.muscles)))
            .about("muscles produce force (false: the torque-driven comparison model)"),
    ]),
    Group::new(Parameter, Type::Real, Members::One, &[
        Row::new(ARM26_VR_SHOULDER_LOCKED_ANGLE, "shoulder.locked_angle",
                 A::Config(field!(params.options.shoulder_angle)))
            .unit("rad").range((-TAU, TAU))
            .about("shoulder anteversion angle when locked (paper: 30 deg)"),
        Row::new(ARM26_VR_TOLERANCE, "tolerance", A::Config(field!(tolerance))).unit("1")
            .range((1e-12, 1e-2))
            .about("relative tolerance of the integrator (absolute: 1e-3 of it); reads back the tolerance in use: fmi2SetupExperiment's, clamped into this range with a warning, unless set later"),
        Row::new(ARM26_VR_GRAVITY_ACCELERATION, "gravity_acceleration",
                 A::Config(field!(params.skeleton.gravity)))
            .unit("m/s2").range((0.0, MAX_GRAVITY)).about("gravitational acceleration"),
        Row::new(ARM26_VR_INITIAL_ANGLE + ARM26_JOINT_SHOULDER, "shoulder.initial_angle",
                 A::Config(field!(initial_angles[0])))
            .unit("rad").range((-TAU, TAU)).about("initial shoulder angle (ignored when locked)"),
        Row::new(ARM26_VR_INITIAL_ANGLE + ARM26_JOINT_ELBOW, "elbow.initial_angle",
                 A::Config(field!(initial_angles[1])))
            .unit("rad").range((-TAU, TAU)).about("initial elbow flexion angle"),
        Row::new(ARM26_VR_INITIAL_VELOCITY + ARM26_JOINT_SHOULDER, "shoulder.initial_velocity",
                 A::Config(field!(initial_velocities[0])))
            .unit("rad/s").range((-MAX_INITIAL_SPEED, MAX_INITIAL_SPEED))
            .about("initial shoulder velocity (ignored when locked)"),
        Row::new(ARM26_VR_INITIAL_VELOCITY + ARM26_JOINT_ELBOW, "elbow.initial_velocity",
                 A::Config(field!(initial_velocities[1])))
            .unit("rad/s").range((-MAX_INITIAL_SPEED, MAX_INITIAL_SPEED))
            .about("initial elbow velocity"),
        Row::new(ARM26_VR_JOINT_DAMPING + ARM26_JOINT_SHOULDER, "shoulder.damping",
                 A::Config(field!(params.skeleton.joint_damping[0])))
            .unit("N.m.s/rad").range(INPUT_RANGES[1]).about("passive viscous shoulder damping"),
        Row::new(ARM26_VR_JOINT_DAMPING + ARM26_JOINT_ELBOW, "elbow.damping",
                 A::Config(field!(params.skeleton.joint_damping[1])))
            .unit("N.m.s/rad").range(INPUT_RANGES[1])
            .about("passive viscous elbow damping (e.g. the exoskeleton's)"),
        Row::new(ARM26_VR_ADDED_INERTIA + ARM26_JOINT_SHOULDER, "upper_arm.added_inertia",
                 A::Config(field!(params.skeleton.added_inertia[0])))
            .unit("kg.m2").range(INPUT_RANGES[2])
            .about("rotational inertia added to the upper arm (exoskeleton)"),
        Row::new(ARM26_VR_ADDED_INERTIA + ARM26_JOINT_ELBOW, "forearm.added_inertia",
                 A::Config(field!(params.skeleton.added_inertia[1])))
            .unit("kg.m2").range(INPUT_RANGES[2])
            .about("rotational inertia added to the forearm (exoskeleton, Bhanpuri 2014)"),
    ]),
    // segment blocks: + 0 mass, 1 CoM distance, 2 length, 3 inertia (vr.rs)
    Group::new(Parameter, Type::Real, Members::Segments, &[
        Row::new(0, "mass", A::Segment(field!(mass))).unit("kg").range((0.0, 100.0)).about("mass"),
        Row::new(1, "com", A::Segment(field!(com))).unit("m").range((0.0, 2.0))
            .about("distance of the CoM from the proximal joint"),
        Row::new(2, "length", A::Segment(field!(length))).unit("m").range((0.0, 2.0))
            .about("joint-to-joint length (forearm: to the wrist)"),
        Row::new(3, "inertia", A::Segment(field!(inertia))).unit("kg.m2").range((1e-6, 10.0))
            .about("moment of inertia about the CoM"),
    ])
    .blocks(ARM26_VR_UPPER_ARM, ARM26_VR_FOREARM - ARM26_VR_UPPER_ARM)
    .describe(" "),
    Group::new(Parameter, Type::Real, Members::Muscles, MUSCLE_PARAMS)
        .blocks(ARM26_VR_MUSCLE_PARAMS, ARM26_VR_MUSCLE_STRIDE)
        .describe(": "),
];

/// The table: groups of rows, in the order of `ModelVariables`.
pub static GROUPS: [Group; TABLE.len()] = TABLE;

/// One variable of the table: where its row and member are.
#[derive(Clone, Copy)]
struct Slot {
    vr: u32,
    group: u8,
    row: u8,
    member: u8,
    /// The via-ellipse, 1-based (0: a row of [`Group::rows`], else one of
    /// [`Group::per_ellipse`]).
    ellipse: u8,
}

/// Number of variables.
pub const N_VARIABLES: usize = count();

const fn count() -> usize {
    let mut n = 0;
    let mut g = 0;
    while g < TABLE.len() {
        let group = &TABLE[g];
        n +=
            group.members.names().len() * (group.rows.len() + N_ELLIPSES * group.per_ellipse.len());
        g += 1;
    }
    n
}

const fn slot(vr: u32, group: usize, row: usize, member: usize, ellipse: usize) -> Slot {
    Slot {
        vr,
        group: group as u8,
        row: row as u8,
        member: member as u8,
        ellipse: ellipse as u8,
    }
}

/// The variables in table order (computed at compile time; checks the layouts).
const fn order() -> [Slot; N_VARIABLES] {
    let mut out = [slot(0, 0, 0, 0, 0); N_VARIABLES];
    let mut n = 0;
    let mut g = 0;
    while g < TABLE.len() {
        let group = &TABLE[g];
        let (rows, per_ellipse) = (group.rows, group.per_ellipse);
        let members = group.members.names().len();
        assert!(rows.len() <= 255 && per_ellipse.len() <= 255 && members <= 255);
        match group.layout {
            Layout::RowMajor => {
                assert!(per_ellipse.is_empty(), "per-ellipse rows need blocks");
                let mut r = 0;
                while r < rows.len() {
                    let mut m = 0;
                    while m < members {
                        assert!(!rows[r].description.is_empty(), "a row without description");
                        out[n] = slot(rows[r].vr + m as u32, g, r, m, 0);
                        n += 1;
                        m += 1;
                    }
                    r += 1;
                }
            }
            Layout::Blocks { base, stride } => {
                let mut m = 0;
                while m < members {
                    let block = base + m as u32 * stride;
                    let mut r = 0;
                    while r < rows.len() {
                        assert!(rows[r].vr < stride, "a row lies outside its block");
                        assert!(!rows[r].description.is_empty(), "a row without description");
                        out[n] = slot(block + rows[r].vr, g, r, m, 0);
                        n += 1;
                        r += 1;
                    }
                    let mut k = 0;
                    while k < N_ELLIPSES {
                        let mut r = 0;
                        while r < per_ellipse.len() {
                            let offset = per_ellipse[r].vr + (k * per_ellipse.len()) as u32;
                            assert!(offset < stride, "a contact force lies outside its block");
                            assert!(
                                !per_ellipse[r].description.is_empty(),
                                "a row without description"
                            );
                            out[n] = slot(block + offset, g, r, m, k + 1);
                            n += 1;
                            r += 1;
                        }
                        k += 1;
                    }
                    m += 1;
                }
            }
        }
        g += 1;
    }
    assert!(n == N_VARIABLES);
    out
}

/// One more than the largest value reference: the length of the lookup index.
const VR_SPAN: usize = {
    let order = order();
    let mut max = 0;
    let mut p = 0;
    while p < N_VARIABLES {
        if order[p].vr > max {
            max = order[p].vr;
        }
        p += 1;
    }
    max as usize + 1
};

// the index stays small (see `by_vr`)
const _: () = assert!(
    VR_SPAN <= 8192,
    "value references beyond 8191: rethink the index"
);

/// Position in table order + 1 (0: no such variable) of the non-Boolean (`[0]`) and the
/// Boolean (`[1]`) variables, indexed by value reference (computed at compile time; fails
/// the build if two variables of one type share a value reference). A lookup is one load,
/// not a search: a master reads ~170 outputs a communication step (a hash took an eighth
/// of a 1 ms-stepped run). The value references lie below 7000: two 13 KB arrays of
/// read-only data.
const fn by_vr() -> [[u16; VR_SPAN]; 2] {
    assert!(N_VARIABLES < u16::MAX as usize);
    let order = order();
    let mut out = [[0; VR_SPAN]; 2];
    let mut p = 0;
    while p < N_VARIABLES {
        let s = order[p];
        let t = matches!(TABLE[s.group as usize].ty, Type::Boolean) as usize;
        assert!(
            out[t][s.vr as usize] == 0,
            "two variables of one type share a value reference"
        );
        out[t][s.vr as usize] = p as u16 + 1;
        p += 1;
    }
    out
}

/// The variables in table order.
static ORDER: [Slot; N_VARIABLES] = order();

/// The lookup index ([`by_vr`]).
static BY_VR: [[u16; VR_SPAN]; 2] = by_vr();

/// The variables, in the order of `ModelVariables` (1-based XML index = position + 1).
pub fn table() -> impl ExactSizeIterator<Item = Variable> + Clone {
    (0..N_VARIABLES).map(Variable::at)
}

/// The variable with value reference `vr` and type `ty`: an index, no allocation.
#[inline]
pub fn lookup(vr: u32, ty: Type) -> Option<Variable> {
    let index = &BY_VR[usize::from(ty == Type::Boolean)];
    let p = usize::try_from(vr).ok().and_then(|vr| index.get(vr))?;
    Some(Variable::at(usize::from(p.checked_sub(1)?)))
}

/// One scalar variable: a row of the table for one member (a small `Copy` value).
#[derive(Clone, Copy)]
pub struct Variable {
    /// Value reference.
    pub vr: u32,
    position: u16,
    member: u8,
    /// The via-ellipse, 1-based (0: none).
    ellipse: u8,
    group: &'static Group,
    row: &'static Row,
}

/// A parameter or input field to write (see [`Variable::setting_mut`]).
pub enum SettingMut<'a> {
    /// A Boolean parameter.
    Flag(&'a mut bool),
    /// A Real parameter or an input.
    Real(&'a mut f64),
}

impl Variable {
    fn at(position: usize) -> Self {
        let s = ORDER[position];
        let group = &GROUPS[usize::from(s.group)];
        let rows = if s.ellipse == 0 {
            group.rows
        } else {
            group.per_ellipse
        };
        Self {
            vr: s.vr,
            position: position as u16,
            member: s.member,
            ellipse: s.ellipse,
            group,
            row: &rows[usize::from(s.row)],
        }
    }

    /// Position in the table (1-based XML index = position + 1).
    pub fn position(&self) -> usize {
        usize::from(self.position)
    }

    /// Causality.
    pub fn causality(&self) -> Causality {
        self.group.causality
    }

    /// Type.
    pub fn ty(&self) -> Type {
        self.group.ty
    }

    /// Unit (declared in the XML's UnitDefinitions), if any.
    pub fn unit(&self) -> Option<&'static str> {
        self.row.unit
    }

    /// Lower bound.
    pub fn min(&self) -> Option<f64> {
        self.row.range.map(|r| r.0)
    }

    /// Upper bound.
    pub fn max(&self) -> Option<f64> {
        self.row.range.map(|r| r.1)
    }

    /// Index of the joint, segment or muscle (0 for a variable that is not repeated).
    pub fn member(&self) -> usize {
        usize::from(self.member)
    }

    /// The row's field: the name after `<member>.` (`<member>.ellipse<k>.` for a contact
    /// force), or the whole name of a variable that is not repeated.
    pub fn field(&self) -> &'static str {
        self.row.field
    }

    /// The via-ellipse of a contact force, 1-based (0: not a contact force).
    pub fn ellipse(&self) -> usize {
        usize::from(self.ellipse)
    }

    /// The unique name (formatted when displayed).
    pub fn name(&self) -> Name {
        Name(*self)
    }

    /// What it is (formatted when displayed).
    pub fn description(&self) -> Description {
        Description(*self)
    }

    /// Start value (parameters and inputs; Booleans as 0/1): read from `Config::default()`
    /// and [`start_inputs`].
    pub fn start(&self) -> Option<f64> {
        match self.causality() {
            Causality::Parameter | Causality::Input => {
                self.read_setting(&Config::default(), &start_inputs())
            }
            Causality::Output => None,
        }
    }

    /// Inputs this output depends on directly (value references).
    pub fn depends_on(&self) -> impl Iterator<Item = u32> {
        let (joints, own) = match self.row.feedthrough {
            Feedthrough::None => (0, None),
            Feedthrough::JointInputs => (N_JOINTS as u32, None),
            Feedthrough::OwnStimulation => (0, Some(ARM26_VR_STIMULATION + u32::from(self.member))),
        };
        (0..joints)
            .flat_map(|j| {
                [
                    ARM26_VR_EXTERNAL_TORQUE + j,
                    ARM26_VR_EXTRA_DAMPING + j,
                    ARM26_VR_EXTRA_INERTIA + j,
                ]
            })
            .chain(own)
    }

    /// The input array and index of an input.
    pub fn input(&self) -> Option<(InputSlot, usize)> {
        match self.row.access {
            Access::Input(slot) => Some((slot, self.member())),
            _ => None,
        }
    }

    /// Checks `value` against the declared range: finite and within [min, max]. The error
    /// text names the variable, the value and the range. fmi2SetReal (parameters and the
    /// joint inputs) and fmi2DeSerializeFMUstate both use it.
    pub fn check_range(&self, value: f64) -> Result<(), String> {
        let (min, max) = (self.min(), self.max());
        let below = min.is_some_and(|lo| value < lo);
        let above = max.is_some_and(|hi| value > hi);
        if value.is_finite() && !below && !above {
            return Ok(());
        }
        if !value.is_finite() {
            return Err(format!("{} = {value} is not finite", self.name()));
        }
        let bound = |b: Option<f64>, inf: &str| b.map_or(inf.to_owned(), |b| format!("{b:e}"));
        Err(format!(
            "{} = {value:e} is outside its declared range [{}, {}]{}",
            self.name(),
            bound(min, "-inf"),
            bound(max, "inf"),
            self.unit()
                .filter(|u| *u != "1")
                .map(|u| format!(" {u}"))
                .unwrap_or_default()
        ))
    }

    /// Reads a parameter or input value (Booleans as 0/1) from a configuration and input
    /// set; `None` for the others.
    #[inline]
    pub fn read_setting(&self, cfg: &Config, inputs: &Inputs) -> Option<f64> {
        let m = self.member();
        Some(match self.row.access {
            Access::Flag(f) => f64::from(u8::from(*(f.get)(cfg))),
            Access::Config(f) => *(f.get)(cfg),
            Access::Segment(f) => *(f.get)(segment(cfg, m)),
            Access::Mtu(f) => *(f.get)(&cfg.params.muscles.get(m)?.mtu),
            Access::Activation(f) => *(f.get)(&cfg.params.muscles.get(m)?.activation),
            Access::Input(slot) => *slot.values(inputs).get(m)?,
            Access::Joint(_) | Access::Muscle(_) | Access::Contact(_) => return None,
        })
    }

    /// The field a parameter or input value is written to; `None` for the others.
    pub fn setting_mut<'a>(
        &self,
        cfg: &'a mut Config,
        inputs: &'a mut Inputs,
    ) -> Option<SettingMut<'a>> {
        let m = self.member();
        Some(match self.row.access {
            Access::Flag(f) => SettingMut::Flag((f.set)(cfg)),
            Access::Config(f) => SettingMut::Real((f.set)(cfg)),
            Access::Segment(f) => SettingMut::Real((f.set)(segment_mut(cfg, m))),
            Access::Mtu(f) => SettingMut::Real((f.set)(&mut cfg.params.muscles.get_mut(m)?.mtu)),
            Access::Activation(f) => {
                SettingMut::Real((f.set)(&mut cfg.params.muscles.get_mut(m)?.activation))
            }
            Access::Input(slot) => SettingMut::Real(slot.values_mut(inputs).get_mut(m)?),
            Access::Joint(_) | Access::Muscle(_) | Access::Contact(_) => return None,
        })
    }

    /// Reads an output from an evaluation; `None` for the other variables.
    #[inline]
    pub fn read_output(&self, ev: &Evaluation) -> Option<f64> {
        let m = self.member();
        Some(match self.row.access {
            Access::Joint(f) => f(ev, m),
            Access::Muscle(f) => f(ev.muscles.get(m)?),
            Access::Contact(c) => {
                let k = usize::from(self.ellipse).checked_sub(1)?;
                let v = *ev.muscles.get(m)?.contact_force.get(k)?;
                match c {
                    0 => v[0],
                    1 => v[1],
                    _ => norm(v),
                }
            }
            _ => return None,
        })
    }
}

/// The parameters of segment `s` (0 upper arm, 1 forearm).
fn segment(cfg: &Config, s: usize) -> &SegmentParams {
    match s {
        0 => &cfg.params.skeleton.upper_arm,
        _ => &cfg.params.skeleton.forearm,
    }
}

/// The parameters of segment `s`, to write.
fn segment_mut(cfg: &mut Config, s: usize) -> &mut SegmentParams {
    match s {
        0 => &mut cfg.params.skeleton.upper_arm,
        _ => &mut cfg.params.skeleton.forearm,
    }
}

/// A variable's name: the row's field, `<member>.<field>`, or
/// `<muscle>.ellipse<k>.<field>` for a contact force.
#[derive(Clone, Copy)]
pub struct Name(Variable);

impl fmt::Display for Name {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = &self.0;
        let field = v.row.field;
        match (v.group.members, v.ellipse) {
            (Members::One, _) => f.write_str(field),
            (members, 0) => write!(f, "{}.{field}", members.names()[v.member()]),
            (members, k) => write!(f, "{}.ellipse{k}.{field}", members.names()[v.member()]),
        }
    }
}

/// A variable's description: the row's, prefixed by the member's name where the group
/// says so; a contact force's names its via-ellipse.
#[derive(Clone, Copy)]
pub struct Description(Variable);

impl fmt::Display for Description {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let v = &self.0;
        let what = v.row.description;
        match (v.ellipse, v.group.describe) {
            (0, None) => f.write_str(what),
            (0, Some(sep)) => write!(f, "{}{sep}{what}", v.group.members.names()[v.member()]),
            (k, _) => write!(
                f,
                "muscle-bone contact force at via-ellipse {k}, {what} (0 when the ellipse is inactive)"
            ),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn names_and_value_references_are_unique() {
        let names: HashSet<String> = table().map(|v| v.name().to_string()).collect();
        assert_eq!(names.len(), N_VARIABLES, "duplicate names");
        let vrs: HashSet<(u32, bool)> = table().map(|v| (v.vr, v.ty() == Type::Boolean)).collect();
        assert_eq!(vrs.len(), N_VARIABLES, "duplicate value references");
        for (k, v) in table().enumerate() {
            assert_eq!(v.position(), k);
            let found = lookup(v.vr, v.ty()).map(|x| (x.position(), x.name().to_string()));
            assert_eq!(found, Some((k, v.name().to_string())));
        }
        // every other value reference, of either kind, is unknown
        for vr in (0..8000).chain([u32::MAX - 1, u32::MAX]) {
            for ty in [Type::Real, Type::Boolean] {
                if !vrs.contains(&(vr, ty == Type::Boolean)) {
                    assert!(lookup(vr, ty).is_none(), "{vr} {ty:?}");
                }
            }
        }
    }

    #[test]
    fn names_and_descriptions_are_formatted_per_member() {
        let text = |vr, ty| {
            let v = lookup(vr, ty).expect("known");
            (v.name().to_string(), v.description().to_string())
        };
        let flexor = ARM26_MUSCLE_ELBOW_FLEXOR * ARM26_VR_MUSCLE_STRIDE;
        assert_eq!(
            text(ARM26_VR_MUSCLE_PARAMS + flexor + 1, Type::Real),
            (
                "Elbow_flexor.l_CE_opt".into(),
                "Elbow_flexor: optimal CE length".into()
            )
        );
        assert_eq!(
            text(ARM26_VR_MUSCLE_OUTPUTS + flexor + ARM26_MUSCLE_CONTACT_FORCE + 4, Type::Real),
            (
                "Elbow_flexor.ellipse2.contact_force_z".into(),
                "muscle-bone contact force at via-ellipse 2, world z component (0 when the ellipse is inactive)".into()
            )
        );
        assert_eq!(
            text(ARM26_VR_FOREARM + 3, Type::Real),
            (
                "forearm.inertia".into(),
                "forearm moment of inertia about the CoM".into()
            )
        );
        assert_eq!(
            text(ARM26_VR_ANGLE + ARM26_JOINT_ELBOW, Type::Real).0,
            "elbow.angle"
        );
        assert_eq!(text(ARM26_VR_GRAVITY_ON, Type::Boolean).0, "gravity");
        assert!(lookup(ARM26_VR_GRAVITY_ON, Type::Real).is_none());
    }

    #[test]
    fn every_setting_has_its_own_field() {
        // writing one parameter or input through its setter changes what its getter reads
        // and nothing any other getter reads
        let (cfg0, inputs0) = (Config::default(), start_inputs());
        let settings: Vec<Variable> = table()
            .filter(|v| matches!(v.causality(), Causality::Parameter | Causality::Input))
            .collect();
        for v in &settings {
            let (mut cfg, mut inputs) = (cfg0.clone(), inputs0);
            let old = v.read_setting(&cfg, &inputs).expect("readable");
            let new = match v.setting_mut(&mut cfg, &mut inputs).expect("writable") {
                SettingMut::Flag(b) => {
                    *b = !*b;
                    f64::from(u8::from(*b))
                }
                SettingMut::Real(x) => {
                    *x += 1.0;
                    *x
                }
            };
            assert_ne!(old, new, "{}", v.name());
            for w in &settings {
                let expect = if w.position() == v.position() {
                    new
                } else {
                    w.read_setting(&cfg0, &inputs0).expect("readable")
                };
                assert_eq!(
                    w.read_setting(&cfg, &inputs),
                    Some(expect),
                    "{} after {}",
                    w.name(),
                    v.name()
                );
            }
        }
        for v in table().filter(|v| matches!(v.causality(), Causality::Output)) {
            let (mut cfg, mut inputs) = (cfg0.clone(), inputs0);
            assert!(v.read_setting(&cfg, &inputs).is_none(), "{}", v.name());
            assert!(
                v.setting_mut(&mut cfg, &mut inputs).is_none(),
                "{}",
                v.name()
            );
        }
    }

    #[test]
    fn outputs_read_their_own_quantity() {
        let mut ev = Evaluation::default();
        ev.angle[1] = 0.5;
        ev.muscles[3].forces.f_mtu = 7.0;
        ev.muscles[5].contact_force[1] = [3.0, 4.0];
        let read = |vr| lookup(vr, Type::Real).and_then(|v| v.read_output(&ev));
        assert_eq!(read(ARM26_VR_ANGLE + 1), Some(0.5));
        assert_eq!(read(ARM26_VR_ANGLE), Some(0.0));
        let block = |i: u32| ARM26_VR_MUSCLE_OUTPUTS + i * ARM26_VR_MUSCLE_STRIDE;
        assert_eq!(read(block(3) + ARM26_MUSCLE_F_MTU), Some(7.0));
        let contact = block(5) + ARM26_MUSCLE_CONTACT_FORCE + 3;
        assert_eq!(read(contact), Some(3.0));
        assert_eq!(read(contact + 1), Some(4.0));
        assert_eq!(read(contact + 2), Some(5.0));
        assert_eq!(read(ARM26_VR_TOLERANCE), None);
    }

    #[test]
    fn real_parameters_and_inputs_have_a_range_holding_their_start() {
        for v in table() {
            if matches!(v.causality(), Causality::Parameter | Causality::Input)
                && v.ty() == Type::Real
            {
                let (Some(lo), Some(hi), Some(s)) = (v.min(), v.max(), v.start()) else {
                    panic!("{} has no min, max or start", v.name());
                };
                assert!(lo < hi && (lo..=hi).contains(&s), "{}", v.name());
                assert!(v.check_range(s).is_ok());
                let e = v.check_range(hi * 2.0 + 1.0).unwrap_err();
                assert!(
                    e.contains(&v.name().to_string()) && e.contains("declared range"),
                    "{e}"
                );
                let e = v.check_range(f64::NAN).unwrap_err();
                assert!(e.contains("not finite"), "{e}");
            }
        }
    }

    #[test]
    fn parameters_and_inputs_have_starts_outputs_none() {
        for v in table() {
            match v.causality() {
                Causality::Parameter | Causality::Input => {
                    assert!(v.start().is_some(), "{}", v.name())
                }
                Causality::Output => {
                    assert!(v.start().is_none(), "{}", v.name())
                }
            }
        }
    }
}
