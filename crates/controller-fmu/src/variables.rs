//! The variable table of `Controller.fmu`: every variable with its value reference, name,
//! causality, type, unit, range and description. fmi2Get*/fmi2Set*, the start values in
//! `modelDescription.xml` (read from [`Params::default`] and [`Inputs::default`] through
//! the same accessors as fmi2Get*) and the FMU-state checks all come from it.
//!
//! The table is static data, one [`Group`] per kind of variable; a per-muscle group stands
//! for six variables `<muscle>.<field>` at value references `base + i` (muscles in
//! [`MUSCLE_NAMES`] order). Nothing on the heap is owned by a static.

use arm26_model::control::{ReflexGains, Triphasic};
use arm26_model::model::{ArmParams, MUSCLE_NAMES, N_MUSCLES};
use arm26_model::reference::{PHASES, SWITCH_TIMES};
use std::ffi::CString;

/// Value references (a per-muscle group occupies `base .. base + 6`).
pub mod vr {
    /// `<m>.l_CE`, input: measured fibre length [m].
    pub const L_CE: u32 = 100;
    /// `<m>.v_CE`, input: measured fibre velocity [m/s].
    pub const V_CE: u32 = 110;
    /// `<m>.u`, output: total stimulation [1].
    pub const U: u32 = 200;
    /// `<m>.u_open`, output: open-loop stimulation [1].
    pub const U_OPEN: u32 = 210;
    /// `<m>.u_closed`, output: reflex stimulation [1].
    pub const U_CLOSED: u32 = 220;
    /// `<m>.u0`, parameter [1].
    pub const U0: u32 = 300;
    /// `<m>.u_dec`, parameter [1].
    pub const U_DEC: u32 = 310;
    /// `<m>.u_final`, parameter [1].
    pub const U_FINAL: u32 = 320;
    /// `<m>.l_CE_opt`, parameter [m].
    pub const L_CE_OPT: u32 = 330;
    /// `<m>.agonist`, Boolean parameter.
    pub const AGONIST: u32 = 340;
    /// `<m>.involved`, Boolean parameter.
    pub const INVOLVED: u32 = 350;
    /// `u_acc` [1].
    pub const U_ACC: u32 = 400;
    /// `u_min` [1].
    pub const U_MIN: u32 = 401;
    /// `t1` [s].
    pub const T1: u32 = 402;
    /// `t2` [s].
    pub const T2: u32 = 403;
    /// `kp` [1].
    pub const KP: u32 = 410;
    /// `kd` [s].
    pub const KD: u32 = 411;
    /// `delay` [s].
    pub const DELAY: u32 = 412;
    /// `reference`, String parameter.
    pub const REFERENCE: u32 = 500;
}

/// Upper bound of `delay` [s] (the paper's delays are 25 and 50 ms).
pub const MAX_DELAY: f64 = 1.0;

/// Default of `reference`.
pub const DEFAULT_REFERENCE: &str = "reference.csv";

/// The parameters of an instance: the open loop exactly as [`Triphasic`] holds it, the
/// reflex gains and delay, the optimal fibre lengths and the reference file's name.
#[derive(Debug, Clone, PartialEq)]
pub struct Params {
    /// The triphasic open loop.
    pub open: Triphasic,
    /// kp [1], kd [s], delay [s].
    pub gains: ReflexGains,
    /// l_CE,opt per muscle [m].
    pub l_opt: [f64; N_MUSCLES],
    /// File name inside `resources/`.
    pub reference: CString,
}

impl Default for Params {
    /// The open loop of the model crate's reference flexion (`arm26::reference`: hold
    /// 60°, accelerate with the two flexors from 0.1 s, brake from 0.2 s, hold 90° from
    /// 0.7 s; the shoulder muscles keep u0), no reflex (kp = kd = 0, so no reference file
    /// is needed) with the paper's long delay 50 ms, and the l_CE,opt of the model's
    /// parameters.
    fn default() -> Self {
        let arm = ArmParams::default();
        let [hold, accelerate, brake, final_hold] = PHASES;
        Self {
            open: Triphasic {
                u0: hold,
                u_acc: accelerate[2],
                u_min: accelerate[3],
                t1: SWITCH_TIMES[1],
                t2: SWITCH_TIMES[2],
                u_dec: brake,
                u_final: final_hold,
                // flexion: Elbow_flexor and biart_flexor (as `pattern` of the calibration)
                agonists: core::array::from_fn(|i| i == 2 || i == 4),
                // the elbow's four muscles; the shoulder's keep u0 (shoulder locked)
                involved: core::array::from_fn(|i| i >= 2),
            },
            gains: ReflexGains {
                kp: 0.0,
                kd: 0.0,
                delay: 0.05,
            },
            l_opt: core::array::from_fn(|i| arm.muscles[i].mtu.l_ce_opt),
            reference: CString::new(DEFAULT_REFERENCE).unwrap_or_default(),
        }
    }
}

/// The inputs: the measured fibre lengths and velocities.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// l_CE per muscle [m].
    pub l_ce: [f64; N_MUSCLES],
    /// v_CE per muscle [m/s].
    pub v_ce: [f64; N_MUSCLES],
}

impl Default for Inputs {
    /// l_CE = the default l_CE,opt, v_CE = 0.
    fn default() -> Self {
        Self {
            l_ce: Params::default().l_opt,
            v_ce: [0.0; N_MUSCLES],
        }
    }
}

/// FMI causality.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    /// Set by the master at communication points.
    Input,
    /// Computed.
    Output,
    /// Fixed: set before fmi2ExitInitializationMode only.
    Parameter,
}

/// FMI base type.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Type {
    /// fmi2Real.
    Real,
    /// fmi2Boolean.
    Boolean,
    /// fmi2String.
    String,
}

/// What a group's variables are (the muscle, for a per-muscle group, is the variable's).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Slot {
    /// `<m>.l_CE`.
    LCe,
    /// `<m>.v_CE`.
    VCe,
    /// `<m>.u`.
    U,
    /// `<m>.u_open`.
    UOpen,
    /// `<m>.u_closed`.
    UClosed,
    /// `<m>.u0`.
    U0,
    /// `<m>.u_dec`.
    UDec,
    /// `<m>.u_final`.
    UFinal,
    /// `<m>.agonist`.
    Agonist,
    /// `<m>.involved`.
    Involved,
    /// `u_acc`.
    UAcc,
    /// `u_min`.
    UMin,
    /// `t1`.
    T1,
    /// `t2`.
    T2,
    /// `kp`.
    Kp,
    /// `kd`.
    Kd,
    /// `delay`.
    Delay,
    /// `<m>.l_CE_opt`.
    LOpt,
    /// `reference`.
    Reference,
}

/// One row of the table: one variable, or six (one per muscle).
#[derive(Debug)]
pub struct Group {
    /// What the variables are.
    pub slot: Slot,
    /// Value reference (of the first muscle's, for a per-muscle group).
    pub base: u32,
    /// Six variables `<muscle>.<name>`, or one `<name>`.
    pub per_muscle: bool,
    /// Name (the field after the muscle's name, for a per-muscle group).
    pub name: &'static str,
    /// Base type.
    pub ty: Type,
    /// Causality.
    pub causality: Causality,
    /// Unit (Real variables).
    pub unit: Option<&'static str>,
    /// The values a setter accepts, [min, max] (infinite: no bound in the description).
    pub range: (f64, f64),
    /// Description.
    pub about: &'static str,
}

const ANY: (f64, f64) = (f64::NEG_INFINITY, f64::INFINITY);
const UNIT: (f64, f64) = (0.0, 1.0);
const TIME_RANGE: (f64, f64) = (0.0, f64::INFINITY);

use Causality::{Input, Output, Parameter};

#[allow(clippy::too_many_arguments)]
const fn g(
    slot: Slot,
    base: u32,
    per_muscle: bool,
    name: &'static str,
    ty: Type,
    causality: Causality,
    unit: Option<&'static str>,
    range: (f64, f64),
    about: &'static str,
) -> Group {
    Group {
        slot,
        base,
        per_muscle,
        name,
        ty,
        causality,
        unit,
        range,
        about,
    }
}

/// The table, in `ModelVariables` order (a per-muscle group lists its six muscles).
#[rustfmt::skip]
pub static GROUPS: [Group; 19] = [
    // no independent variable: `time` [s] is implicit (FMI 2.0 §2.2.7), as in Arm26.fmu
    g(Slot::LCe, vr::L_CE, true, "l_CE", Type::Real, Input, Some("m"), ANY,
        "measured contractile element length (connect Arm26's output of the same name); the value set at communication point k enters the spindle error l_CE - lambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough"),
    g(Slot::VCe, vr::V_CE, true, "v_CE", Type::Real, Input, Some("m/s"), ANY,
        "measured contractile element velocity (connect Arm26's output of the same name); the value set at communication point k enters the spindle error v_CE - dlambda_k of point k in the fmi2DoStep that starts there and reaches the outputs one delay later: no direct feedthrough"),
    g(Slot::U, vr::U, true, "u", Type::Real, Output, Some("1"), UNIT,
        "neural stimulation u = clip(u_open + u_closed, 0, 1) (paper eq. 1; connect to Arm26's input of the same name); no direct feedthrough: at point k it depends on the inputs of point k - delay/h only; in initialization mode and at t = 0 it is u0"),
    g(Slot::UOpen, vr::U_OPEN, true, "u_open", Type::Real, Output, Some("1"), UNIT,
        "triphasic open-loop stimulation at t_k = k h (paper eq. 2): u0 before the onset 0.1 s, then u_acc (agonists) or u_min (antagonists) until t1, u_dec until t2, u_final after; muscles not involved keep u0; depends on no input"),
    g(Slot::UClosed, vr::U_CLOSED, true, "u_closed", Type::Real, Output, Some("1"), ANY,
        "delayed spindle reflex (paper eq. 4): (kp (l_CE - lambda) + kd (v_CE - dlambda)) / l_CE_opt of the inputs and reference of grid point k - delay/h, 0 while k < delay/h and when kp = kd = 0; no direct feedthrough"),
    g(Slot::U0, vr::U0, true, "u0", Type::Real, Parameter, Some("1"), UNIT,
        "open loop: stimulation holding the start posture, before the onset 0.1 s (and of muscles not involved, throughout)"),
    g(Slot::UDec, vr::U_DEC, true, "u_dec", Type::Real, Parameter, Some("1"), UNIT,
        "open loop: stimulation of the braking phase [t1, t2)"),
    g(Slot::UFinal, vr::U_FINAL, true, "u_final", Type::Real, Parameter, Some("1"), UNIT,
        "open loop: stimulation holding the final posture, from t2 on"),
    g(Slot::Agonist, vr::AGONIST, true, "agonist", Type::Boolean, Parameter, None, ANY,
        "open loop: an agonist of the movement gets u_acc in the acceleration phase [0.1 s, t1), an antagonist u_min (if involved)"),
    g(Slot::Involved, vr::INVOLVED, true, "involved", Type::Boolean, Parameter, None, ANY,
        "open loop: false keeps u0 in the acceleration phase (the shoulder's muscles, shoulder locked)"),
    g(Slot::UAcc, vr::U_ACC, false, "u_acc", Type::Real, Parameter, Some("1"), UNIT,
        "open loop: agonist stimulation of the acceleration phase [0.1 s, t1)"),
    g(Slot::UMin, vr::U_MIN, false, "u_min", Type::Real, Parameter, Some("1"), UNIT,
        "open loop: antagonist stimulation of the acceleration phase [0.1 s, t1) (paper: 0.005)"),
    g(Slot::T1, vr::T1, false, "t1", Type::Real, Parameter, Some("s"), TIME_RANGE,
        "open loop: end of the acceleration phase, which starts at the fixed onset 0.1 s; put it on the communication grid"),
    g(Slot::T2, vr::T2, false, "t2", Type::Real, Parameter, Some("s"), TIME_RANGE,
        "open loop: start of the final phase (paper: 0.7 s); put it on the communication grid"),
    g(Slot::Kp, vr::KP, false, "kp", Type::Real, Parameter, Some("1"), ANY,
        "reflex: length gain k_p per l_CE_opt of stretch (kp = kd = 0: pure open loop, no reference file needed)"),
    g(Slot::Kd, vr::KD, false, "kd", Type::Real, Parameter, Some("s"), ANY,
        "reflex: velocity gain k_d per l_CE_opt of stretch velocity"),
    g(Slot::Delay, vr::DELAY, false, "delay", Type::Real, Parameter, Some("s"), (0.0, MAX_DELAY),
        "reflex: neural delay, a whole number (at least 1) of communication steps when kp or kd is not 0 (checked at the first fmi2DoStep)"),
    g(Slot::LOpt, vr::L_CE_OPT, true, "l_CE_opt", Type::Real, Parameter, Some("m"), (1e-3, 1.0),
        "reflex: optimal contractile element length that normalises the spindle error (default: the model's, as Arm26's parameter of the same name)"),
    g(Slot::Reference, vr::REFERENCE, false, "reference", Type::String, Parameter, None, ANY,
        "reflex: CSV file inside the FMU's resources folder with lambda, dlambda on the communication grid: header time,<m>.l_CE x 6,<m>.v_CE x 6 (muscles in Arm26's order), one row per grid point from t = 0, SI units; read in fmi2ExitInitializationMode when kp or kd is not 0"),
];

/// One variable: a group and, for a per-muscle group, the muscle.
#[derive(Debug, Clone, Copy)]
pub struct Variable {
    /// Its group.
    pub group: &'static Group,
    /// The muscle index (per-muscle groups).
    pub muscle: Option<usize>,
}

impl Variable {
    /// Value reference.
    pub fn vr(&self) -> u32 {
        self.group.base + self.muscle.unwrap_or(0) as u32
    }

    /// Name (`<muscle>.<field>` or `<name>`).
    pub fn name(&self) -> String {
        match self.muscle {
            Some(i) => format!("{}.{}", MUSCLE_NAMES[i], self.group.name),
            None => self.group.name.to_owned(),
        }
    }

    /// The muscle index, 0 for variables of no muscle.
    pub fn index(&self) -> usize {
        self.muscle.unwrap_or(0)
    }
}

/// Every variable, in `ModelVariables` order.
pub fn table() -> impl Iterator<Item = Variable> {
    GROUPS.iter().flat_map(|group| {
        let n = if group.per_muscle { N_MUSCLES } else { 1 };
        (0..n).map(move |i| Variable {
            group,
            muscle: group.per_muscle.then_some(i),
        })
    })
}

/// The number of variables.
pub fn count() -> usize {
    GROUPS
        .iter()
        .map(|g| if g.per_muscle { N_MUSCLES } else { 1 })
        .sum()
}

/// The variable of type `ty` with value reference `r`.
pub fn lookup(r: u32, ty: Type) -> Option<Variable> {
    GROUPS.iter().filter(|g| g.ty == ty).find_map(|group| {
        let n = if group.per_muscle {
            N_MUSCLES as u32
        } else {
            1
        };
        let k = r.checked_sub(group.base).filter(|k| *k < n)?;
        Some(Variable {
            group,
            muscle: group.per_muscle.then_some(k as usize),
        })
    })
}

/// Whether `x` is a value the Real variable `v` may take: finite and within its range.
pub fn admissible(v: &Variable, x: f64) -> Result<(), String> {
    let (lo, hi) = v.group.range;
    if !x.is_finite() {
        Err(format!("{} = {x} is not finite", v.name()))
    } else if x < lo {
        Err(format!("{} = {x} must be >= {lo}", v.name()))
    } else if x > hi {
        Err(format!("{} = {x} must be <= {hi}", v.name()))
    } else {
        Ok(())
    }
}

/// The stored Real value of a parameter or input; `None` for outputs and time.
pub fn real_slot<'a>(
    p: &'a mut Params,
    inputs: &'a mut Inputs,
    v: &Variable,
) -> Option<&'a mut f64> {
    let i = v.index();
    Some(match v.group.slot {
        Slot::LCe => &mut inputs.l_ce[i],
        Slot::VCe => &mut inputs.v_ce[i],
        Slot::U0 => &mut p.open.u0[i],
        Slot::UDec => &mut p.open.u_dec[i],
        Slot::UFinal => &mut p.open.u_final[i],
        Slot::UAcc => &mut p.open.u_acc,
        Slot::UMin => &mut p.open.u_min,
        Slot::T1 => &mut p.open.t1,
        Slot::T2 => &mut p.open.t2,
        Slot::Kp => &mut p.gains.kp,
        Slot::Kd => &mut p.gains.kd,
        Slot::Delay => &mut p.gains.delay,
        Slot::LOpt => &mut p.l_opt[i],
        _ => return None,
    })
}

/// The stored Boolean value of a parameter.
pub fn bool_slot<'a>(p: &'a mut Params, v: &Variable) -> Option<&'a mut bool> {
    let i = v.index();
    match v.group.slot {
        Slot::Agonist => Some(&mut p.open.agonists[i]),
        Slot::Involved => Some(&mut p.open.involved[i]),
        _ => None,
    }
}

/// Every Real parameter and input of `p` and `inputs` admissible (for a deserialized
/// state: what a setter would refuse is refused).
pub fn check_all(p: &Params, inputs: &Inputs) -> Result<(), String> {
    let (mut p, mut inputs) = (p.clone(), *inputs);
    for v in table().filter(|v| v.group.ty == Type::Real) {
        if let Some(x) = real_slot(&mut p, &mut inputs, &v) {
            admissible(&v, *x)?;
        }
    }
    crate::reference::check_name(&p.reference.to_string_lossy())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn value_references_are_unique_per_type_and_found_again() {
        let mut seen = std::collections::HashSet::new();
        for v in table() {
            assert!(seen.insert((v.vr(), v.group.ty as u8)), "{} twice", v.vr());
            let back = lookup(v.vr(), v.group.ty).expect("lookup");
            assert_eq!(back.name(), v.name());
        }
        assert_eq!(seen.len(), count());
        // 12 inputs, 18 outputs, 36 per-muscle parameters, 7 scalars, 1 string; no time
        assert_eq!(count(), 74);
        assert!(lookup(0, Type::Real).is_none(), "time is implicit");
        assert!(lookup(106, Type::Real).is_none(), "past the six l_CE");
        assert!(lookup(vr::AGONIST, Type::Real).is_none(), "a Boolean");
        assert!(lookup(vr::REFERENCE, Type::String).is_some());
        assert!(lookup(vr::U, Type::Boolean).is_none());
    }

    #[test]
    fn every_settable_variable_has_storage_and_every_output_none() {
        let (mut p, mut i) = (Params::default(), Inputs::default());
        for v in table() {
            let stored = match v.group.ty {
                Type::Real => real_slot(&mut p, &mut i, &v).is_some(),
                Type::Boolean => bool_slot(&mut p, &v).is_some(),
                Type::String => true,
            };
            let settable = matches!(v.group.causality, Causality::Input | Causality::Parameter);
            assert_eq!(stored, settable, "{}", v.name());
        }
    }

    #[test]
    fn the_default_open_loop_is_the_reference_flexion() {
        let p = Params::default();
        for k in 0..=1000 {
            let t = k as f64 * 1e-3;
            assert_eq!(
                p.open.open_loop(t),
                arm26_model::reference::stimulation(t),
                "t = {t}"
            );
        }
        assert_eq!(p.l_opt, [0.134, 0.140, 0.092, 0.093, 0.151, 0.152]);
        assert_eq!(p.reference.to_str(), Ok(DEFAULT_REFERENCE));
        check_all(&p, &Inputs::default()).expect("defaults admissible");
    }

    #[test]
    fn ranges_refuse_what_they_should() {
        let kp = lookup(vr::KP, Type::Real).expect("kp");
        assert!(admissible(&kp, -3.0).is_ok());
        assert!(admissible(&kp, f64::NAN).is_err());
        let u0 = lookup(vr::U0 + 2, Type::Real).expect("u0");
        assert_eq!(u0.name(), "Elbow_flexor.u0");
        assert!(admissible(&u0, 1.0).is_ok());
        assert!(admissible(&u0, 1.01).unwrap_err().contains("<= 1"));
        let delay = lookup(vr::DELAY, Type::Real).expect("delay");
        assert!(admissible(&delay, -1e-3).is_err());
        assert!(admissible(&delay, 2.0).is_err());
        let l = lookup(vr::L_CE, Type::Real).expect("l_CE");
        assert!(admissible(&l, f64::INFINITY).is_err());
    }
}
