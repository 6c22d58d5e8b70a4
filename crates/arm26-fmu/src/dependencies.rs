//! What the outputs depend on, as `<ModelStructure>` declares it.
//!
//! - Step mode (`<Outputs>`): the inputs an output depends on directly, within a
//!   communication point (the table's [`Feedthrough`](crate::variables::Feedthrough)). The
//!   angles, velocities and everything of the muscles are functions of the state: no input.
//!   The accelerations and the joint constraint forces (through the segments'
//!   accelerations) depend on the six joint inputs: the external torques and the extra
//!   damping enter the applied torque, the extra inertias the mass matrix (with the
//!   shoulder free all six reach both joints; locked, the shoulder's reach nothing). A
//!   muscle's `u_seen` is its stimulation. A stimulation reaches nothing else directly: it
//!   drives γ, a state.
//! - Initialization (`<InitialUnknowns>`): the knowns of Initialization Mode (FMI 2.0
//!   §2.2.8: inputs, variables with `initial="exact"` — every parameter here — and the
//!   independent variable) an output's value at the start time depends on. The initial
//!   state is built from them (`Core::build_sim`): the angles and velocities from the
//!   `initial_*` parameters (the shoulder at `shoulder.locked_angle` and at rest when
//!   locked), γ = u and each fibre length at the static equilibrium of its MTU for the
//!   stimulation set before fmi2ExitInitializationMode. So at initialization an output
//!   depends on the stimulations and on parameters besides the joint inputs: a muscle's
//!   quantities on its stimulation, its own parameters and the joints and segments its
//!   path spans, the joint quantities on every muscle crossing the joint, the dynamics
//!   (accelerations, constraint forces) on everything but the integrator tolerance. The
//!   start time does not enter (the model is autonomous), nor do `tolerance` or `hatze_m`
//!   (the rate of γ, not an output); `forearm.length` places the wrist only. The positions
//!   (joint centres, the wrist, the path points) depend on the angles that turn their
//!   bodies and the parameters that place the bodies' frames.
//!
//! The declaration is the union over every parameter setting (for the paths' deflection
//! points an over-approximation: the whole path's geometry): a known that moves an output
//! only at some operating point (a fibre longer than optimal for the descending limb, a
//! stretched PEE, a lengthening CE for the eccentric Hill constants, an active via-ellipse,
//! a free shoulder) is declared. `tests/fmu_dependencies.rs` derives both through the FMU.

use crate::variables::{Causality, Type, Variable};
use crate::vr::*;
use arm26_model::model::{ArmParams, Body, N_JOINTS, N_MUSCLES};

/// What a known of initialization can move (see [`tag`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Tag {
    /// The stimulation of a muscle.
    Stimulation(usize),
    /// External torque, extra damping or extra inertia of either joint.
    JointInput,
    /// `shoulder.locked`: the shoulder's angle and velocity and the dynamics.
    ShoulderLocked,
    /// `shoulder.locked_angle`.
    LockedAngle,
    /// `<joint>.initial_angle`.
    InitialAngle(usize),
    /// `<joint>.initial_velocity`.
    InitialVelocity(usize),
    /// `gravity`, `gravity_acceleration`, the joint damping, the added inertias, the
    /// segments' masses and inertias: the dynamics only.
    Dynamics,
    /// `upper_arm.com`: the upper arm's body frame (its points) and the dynamics.
    UpperArmCom,
    /// `upper_arm.length`: the elbow's position, the forearm's body frame and the dynamics.
    UpperArmLength,
    /// `forearm.com`: the forearm's body frame and the dynamics.
    ForearmCom,
    /// `forearm.length`: the wrist's position only.
    ForearmLength,
    /// `muscles_active`: every muscle force.
    MusclesActive,
    /// A muscle parameter of its static equilibrium (force-length, PEE, SEE, activity).
    Static(usize),
    /// A muscle parameter of its force-velocity and damping relation only.
    Rate(usize),
}

/// The muscle parameters that set a muscle's static equilibrium (every element force at
/// l̇_CE = 0, and the activity q(γ, l_CE)); the others of the MTU ([`RATE_FIELDS`]) enter
/// only the force-velocity relation and the serial damping.
const STATIC_FIELDS: [&str; 18] = [
    "F_max",
    "l_CE_opt",
    "delta_W_des",
    "delta_W_asc",
    "nu_CE_des",
    "nu_CE_asc",
    "L_PEE0",
    "nu_PEE",
    "F_PEE_rel",
    "l_SEE0",
    "delta_U_SEE_nll",
    "delta_U_SEE_l",
    "delta_F_SEE0",
    "hatze_c",
    "hatze_eta",
    "hatze_k",
    "q0",
    "hatze_nu",
];

/// The muscle parameters of the force-velocity relation and the serial damping.
const RATE_FIELDS: [&str; 6] = ["A_rel0", "B_rel0", "S_e", "F_e", "D_SE", "R_SE"];

/// What a known can move; `None` for a known that moves no initial output (`tolerance`,
/// `hatze_m`) and for the variables that are not knowns.
fn tag(k: &Variable) -> Option<Tag> {
    let m = k.member();
    match (k.causality(), k.ty()) {
        (Causality::Input, _) => Some(match k.vr {
            v if v < ARM26_VR_EXTERNAL_TORQUE => Tag::Stimulation(m),
            _ => Tag::JointInput,
        }),
        (Causality::Parameter, Type::Boolean) => match k.vr {
            ARM26_VR_SHOULDER_LOCKED => Some(Tag::ShoulderLocked),
            ARM26_VR_MUSCLES_ACTIVE => Some(Tag::MusclesActive),
            _ => Some(Tag::Dynamics), // gravity
        },
        (Causality::Parameter, Type::Real) => match k.vr {
            ARM26_VR_SHOULDER_LOCKED_ANGLE => Some(Tag::LockedAngle),
            ARM26_VR_TOLERANCE => None,
            v if (ARM26_VR_INITIAL_ANGLE..ARM26_VR_INITIAL_ANGLE + 2).contains(&v) => {
                Some(Tag::InitialAngle((v - ARM26_VR_INITIAL_ANGLE) as usize))
            }
            v if (ARM26_VR_INITIAL_VELOCITY..ARM26_VR_INITIAL_VELOCITY + 2).contains(&v) => Some(
                Tag::InitialVelocity((v - ARM26_VR_INITIAL_VELOCITY) as usize),
            ),
            v if v >= ARM26_VR_MUSCLE_PARAMS => match k.field() {
                f if STATIC_FIELDS.contains(&f) => Some(Tag::Static(m)),
                f if RATE_FIELDS.contains(&f) => Some(Tag::Rate(m)),
                _ => None, // hatze_m
            },
            v if v >= ARM26_VR_UPPER_ARM => match (m, k.field()) {
                (0, "com") => Some(Tag::UpperArmCom),
                (0, "length") => Some(Tag::UpperArmLength),
                (1, "com") => Some(Tag::ForearmCom),
                (1, "length") => Some(Tag::ForearmLength),
                _ => Some(Tag::Dynamics), // masses, inertias
            },
            // gravity_acceleration, joint damping, added inertias
            _ => Some(Tag::Dynamics),
        },
        _ => None,
    }
}

/// The bodies a muscle's path is fixed to (thorax, upper arm, forearm), from the
/// parameters (the paths are not FMU parameters).
fn bodies(m: usize) -> [bool; 3] {
    let p = ArmParams::default().muscles[m].path;
    let points = [
        p.origin.body,
        p.ellipses[0].body,
        p.ellipses[1].body,
        p.insertion.body,
    ];
    [Body::Thorax, Body::UpperArm, Body::Forearm].map(|b| points.contains(&b))
}

/// The joints a muscle crosses (shoulder, elbow).
fn crosses(m: usize) -> [bool; N_JOINTS] {
    let [thorax, upper, fore] = bodies(m);
    [thorax && (upper || fore), fore && (thorax || upper)]
}

/// What a muscle's path length and moment arms depend on: the angles of the joints it
/// crosses and the frames of the segments it is fixed to.
fn geometry(m: usize) -> Vec<Tag> {
    let [_, upper, fore] = bodies(m);
    let [shoulder, elbow] = crosses(m);
    let mut t = Vec::new();
    if shoulder {
        t.extend([Tag::ShoulderLocked, Tag::LockedAngle, Tag::InitialAngle(0)]);
    }
    if elbow {
        t.push(Tag::InitialAngle(1));
    }
    if upper {
        t.push(Tag::UpperArmCom);
    }
    if fore {
        t.extend([Tag::UpperArmLength, Tag::ForearmCom]);
    }
    t
}

/// What the world position of a point fixed to `body` depends on: the angles that turn
/// the body and the parameters that place its frame.
fn frame(body: Body) -> Vec<Tag> {
    let shoulder = [Tag::ShoulderLocked, Tag::LockedAngle, Tag::InitialAngle(0)];
    match body {
        Body::Thorax => Vec::new(),
        Body::UpperArm => [&shoulder[..], &[Tag::UpperArmCom]].concat(),
        Body::Forearm => [
            &shoulder[..],
            &[Tag::InitialAngle(1), Tag::UpperArmLength, Tag::ForearmCom],
        ]
        .concat(),
    }
}

/// What a muscle's lengthening velocity adds: the velocities of the joints it crosses.
fn rates(m: usize) -> Vec<Tag> {
    let [shoulder, elbow] = crosses(m);
    let mut t = Vec::new();
    if shoulder {
        t.extend([Tag::ShoulderLocked, Tag::InitialVelocity(0)]);
    }
    if elbow {
        t.push(Tag::InitialVelocity(1));
    }
    t
}

/// The static equilibrium of a muscle: its stimulation, its path, its static parameters.
fn fibre(m: usize) -> Vec<Tag> {
    let mut t = vec![Tag::Stimulation(m), Tag::Static(m)];
    t.extend(geometry(m));
    t
}

/// Everything a muscle's force depends on.
fn force(m: usize) -> Vec<Tag> {
    let mut t = fibre(m);
    t.extend(rates(m));
    t.extend([Tag::Rate(m), Tag::MusclesActive]);
    t
}

/// The rates of a muscle (v_MTU, v_CE, the SDE force): with the shoulder locked, one that
/// crosses the shoulder only does not move, whatever the locked angle (its path is fixed,
/// its fibre at rest); a muscle crossing the elbow moves with it at any locked angle.
fn moving(m: usize, mut t: Vec<Tag>) -> Vec<Tag> {
    if !crosses(m)[1] {
        t.retain(|x| *x != Tag::LockedAngle);
    }
    t
}

/// The tags an output's initial value depends on.
fn tags(out: &Variable) -> Vec<Tag> {
    let (m, field) = (out.member(), out.field());
    if out.vr >= ARM26_VR_MUSCLE_OUTPUTS {
        return match field {
            "u_seen" | "gamma" => vec![Tag::Stimulation(m)],
            "l_CE" | "activation" | "F_isom" => fibre(m),
            "F_PEE" | "F_SEE" => [fibre(m), vec![Tag::MusclesActive]].concat(),
            "l_MTU" => geometry(m),
            "moment_arm_shoulder" if crosses(m)[0] => geometry(m),
            "moment_arm_elbow" if crosses(m)[1] => geometry(m),
            "moment_arm_shoulder" | "moment_arm_elbow" => Vec::new(),
            "v_MTU" => moving(m, [geometry(m), rates(m)].concat()),
            "v_CE" | "F_SDE" => moving(m, force(m)),
            // world components: they turn with the arm, the shoulder angle turns it all
            "contact_force_x" | "contact_force_z" => [
                force(m),
                vec![Tag::ShoulderLocked, Tag::LockedAngle, Tag::InitialAngle(0)],
            ]
            .concat(),
            // the path in the world: the origin and insertion are fixed to their bodies,
            // the deflection points slide along their slots with the whole path
            "origin_x" | "origin_z" => frame(ArmParams::default().muscles[m].path.origin.body),
            "insertion_x" | "insertion_z" => {
                frame(ArmParams::default().muscles[m].path.insertion.body)
            }
            // a deflection point slides along its slot with the whole path: declared with
            // the path's geometry (where it sits pinned at a slot end for every reachable
            // posture, some of these do not move it: a sound over-approximation)
            "ellipse1.point_x" | "ellipse1.point_z" | "ellipse2.point_x" | "ellipse2.point_z" => {
                let k = usize::from(field.starts_with("ellipse2"));
                let body = ArmParams::default().muscles[m].path.ellipses[k].body;
                [frame(body), geometry(m)].concat()
            }
            // F_CE, F_MTU, the contact force magnitudes
            _ => force(m),
        };
    }
    let shoulder_angle = [Tag::ShoulderLocked, Tag::LockedAngle, Tag::InitialAngle(0)];
    match (field, m) {
        // the shoulder is fixed; the elbow hangs from it by the upper arm
        ("position_x" | "position_z", 0) => return Vec::new(),
        ("position_x" | "position_z", _) => {
            return [&shoulder_angle[..], &[Tag::UpperArmLength]].concat()
        }
        ("wrist.position_x" | "wrist.position_z", _) => {
            return [
                &shoulder_angle[..],
                &[
                    Tag::InitialAngle(1),
                    Tag::UpperArmLength,
                    Tag::ForearmLength,
                ],
            ]
            .concat()
        }
        _ => {}
    }
    let muscles = |joint: Option<usize>| -> Vec<Tag> {
        (0..N_MUSCLES)
            .filter(|&i| joint.is_none_or(|j| crosses(i)[j]))
            .flat_map(force)
            .collect()
    };
    match (field, m) {
        ("angle", 0) => vec![Tag::ShoulderLocked, Tag::LockedAngle, Tag::InitialAngle(0)],
        ("angle", j) => vec![Tag::InitialAngle(j)],
        ("velocity", 0) => vec![Tag::ShoulderLocked, Tag::InitialVelocity(0)],
        ("velocity", j) => vec![Tag::InitialVelocity(j)],
        ("muscle_torque", j) => muscles(Some(j)),
        // the accelerations and the constraint forces: the whole dynamics
        (_, j) => {
            let mut t = muscles(None);
            t.extend([
                Tag::JointInput,
                Tag::ShoulderLocked,
                Tag::InitialAngle(0),
                Tag::InitialAngle(1),
                Tag::InitialVelocity(0),
                Tag::InitialVelocity(1),
                Tag::Dynamics,
                Tag::UpperArmCom,
                Tag::UpperArmLength,
                Tag::ForearmCom,
            ]);
            t.push(Tag::LockedAngle);
            // a locked shoulder does not accelerate, whatever its angle
            if field == "acceleration" && j == 0 {
                t.retain(|x| *x != Tag::LockedAngle);
            }
            t
        }
    }
}

/// The knowns an output's value at the start time depends on, in table order (outputs
/// only; empty for the other variables).
pub fn initial(out: &Variable) -> Vec<Variable> {
    if out.causality() != Causality::Output {
        return Vec::new();
    }
    let t = tags(out);
    crate::variables::table()
        .filter(|k| tag(k).is_some_and(|x| t.contains(&x)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::variables::table;

    #[test]
    fn every_known_but_two_kinds_moves_an_initial_output() {
        let inert: Vec<String> = table()
            .filter(|k| matches!(k.causality(), Causality::Input | Causality::Parameter))
            .filter(|k| tag(k).is_none())
            .map(|k| k.name().to_string())
            .collect();
        let mut want = vec!["tolerance".to_string()];
        want.extend(
            arm26_model::model::MUSCLE_NAMES
                .iter()
                .map(|m| format!("{m}.hatze_m")),
        );
        assert_eq!(inert, want);
        // and every tagged known is in some output's dependencies
        let used: std::collections::HashSet<u32> = table()
            .flat_map(|o| initial(&o))
            .map(|k| k.vr + u32::from(k.ty() == Type::Boolean) * 100_000)
            .collect();
        for k in table().filter(|k| tag(k).is_some()) {
            let key = k.vr + u32::from(k.ty() == Type::Boolean) * 100_000;
            assert!(used.contains(&key), "{} moves nothing", k.name());
        }
    }

    #[test]
    fn the_paths_span_what_the_muscle_names_say() {
        // shoulder muscles, elbow muscles, biarticular muscles
        let c: Vec<[bool; 2]> = (0..6).map(crosses).collect();
        assert_eq!(
            c,
            [
                [true, false],
                [true, false],
                [false, true],
                [false, true],
                [true, true],
                [true, true]
            ]
        );
    }
}
