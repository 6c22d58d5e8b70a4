//! Pure physics of the Arm26 plant: no `unsafe`, no I/O, no FMI types.
//!
//! Pipeline of one evaluation (what reads what):
//! 1. `skeleton::Pose` from the joint angles θ;
//! 2. `path::solve` per muscle: l_MTU, ∂l_MTU/∂θ, path points;
//! 3. `activation::activity` per muscle: q from γ and l_CE;
//! 4. `muscle::Mtu::evaluate` per muscle: l̇_CE and element forces from l_MTU, l̇_MTU, l_CE, q;
//! 5. `skeleton::Skeleton::accelerations`: θ̈ from the muscle, external and damping torques.
//!
//! The state vector (see [`state`]) holds θ, θ̇, l_CE and γ; everything else is derived.

pub mod activation;
pub mod equilibrium;
pub mod error;
mod locked_path;
pub mod muscle;
pub mod params;
pub mod path;
pub mod skeleton;

pub use error::{ModelError, StepFailure};
pub use muscle::{Mtu, MtuForces};
pub use params::*;
pub use path::PathState;
pub use skeleton::{Pose, Skeleton, Vec2};

/// Layout of the state vector.
pub mod state {
    use super::params::{N_JOINTS, N_MUSCLES};
    /// Number of states: θ (2), θ̇ (2), l_CE (6), γ (6).
    pub const N: usize = 2 * N_JOINTS + 2 * N_MUSCLES;
    /// Index of θ_s; θ_e follows [rad].
    pub const THETA: usize = 0;
    /// Index of θ̇_s; θ̇_e follows [rad/s].
    pub const OMEGA: usize = 2;
    /// Index of the first l_CE [m].
    pub const L_CE: usize = 4;
    /// Index of the first γ [–].
    pub const GAMMA: usize = 10;
}

/// A state vector (layout in [`state`]).
pub type State = [f64; state::N];

/// The inputs of the plant, held constant over an integration interval.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inputs {
    /// Muscle stimulations u ∈ [0, 1] (already clamped, paper eq. 1) [–].
    pub stimulation: [f64; N_MUSCLES],
    /// External torque on each joint, flexion positive [N m].
    pub external_torque: [f64; N_JOINTS],
    /// Extra viscous damping on each joint, τ = −b θ̇ [N m s/rad].
    pub extra_damping: [f64; N_JOINTS],
    /// Extra rotational inertia carried by the upper arm and the forearm [kg m²].
    pub extra_inertia: [f64; N_JOINTS],
}

/// Everything about one muscle at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MuscleState {
    /// Stimulation u [–].
    pub stimulation: f64,
    /// Hatze γ [–].
    pub gamma: f64,
    /// Activity q [–].
    pub activation: f64,
    /// CE length [m].
    pub l_ce: f64,
    /// MTU length [m].
    pub l_mtu: f64,
    /// MTU lengthening velocity l̇_MTU [m/s].
    pub v_mtu: f64,
    /// Element forces and l̇_CE.
    pub forces: MtuForces,
    /// Moment arms r_j = −∂l_MTU/∂θ_j, positive where the muscle flexes the joint [m].
    pub moment_arm: [f64; N_JOINTS],
    /// Path geometry.
    pub path: PathState,
    /// Contact force of the muscle on the bone at each ellipse, world (x, z) [N].
    pub contact_force: [Vec2; N_ELLIPSES],
}

/// Everything about the plant at one instant (derived from state and inputs).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Evaluation {
    /// Per muscle.
    pub muscles: [MuscleState; N_MUSCLES],
    /// Joint angles θ, flexion positive [rad].
    pub angle: [f64; N_JOINTS],
    /// Joint velocities [rad/s].
    pub velocity: [f64; N_JOINTS],
    /// Joint accelerations [rad/s²].
    pub acceleration: [f64; N_JOINTS],
    /// Net muscle torque on each joint, flexion positive [N m].
    pub muscle_torque: [f64; N_JOINTS],
    /// Net torque on each joint from muscles, external input and damping [N m].
    pub applied_torque: [f64; N_JOINTS],
    /// Joint constraint forces, world (x, z) [N]: on the upper arm from the thorax
    /// (shoulder), on the forearm from the upper arm (elbow).
    pub constraint_force: [Vec2; N_JOINTS],
    /// Net muscle force on the upper arm and on the forearm, world (x, z) [N].
    pub muscle_force_on_segment: [Vec2; N_JOINTS],
    /// World position of each joint centre (shoulder, elbow), (x, z) [m].
    pub joint_position: [Vec2; N_JOINTS],
    /// World position of the wrist, the forearm's distal end, (x, z) [m].
    pub wrist: Vec2,
}

/// Whether every value of `v` is below `bound` in magnitude (false for NaN and ±∞).
fn all_below(v: &[f64], bound: f64) -> bool {
    v.iter().fold(true, |ok, x| ok & (x.abs() < bound))
}

impl MuscleState {
    /// Whether every quantity of this muscle is below `bound` in magnitude (false for a
    /// NaN or an infinity). The fields are destructured without `..`, so a new field
    /// cannot be forgotten here.
    pub fn all_below(&self, bound: f64) -> bool {
        let MuscleState {
            stimulation,
            gamma,
            activation,
            l_ce,
            l_mtu,
            v_mtu,
            forces,
            moment_arm,
            path,
            contact_force,
        } = self;
        let MtuForces {
            v_ce,
            f_isom,
            f_ce,
            f_pee,
            f_see,
            f_sde,
            f_mtu,
        } = forces;
        let PathState {
            s,
            points,
            units,
            length,
            dlength,
        } = path;
        let scalars = [
            *stimulation,
            *gamma,
            *activation,
            *l_ce,
            *l_mtu,
            *v_mtu,
            *v_ce,
            *f_isom,
            *f_ce,
            *f_pee,
            *f_see,
            *f_sde,
            *f_mtu,
            *length,
        ];
        all_below(&scalars, bound)
            & all_below(moment_arm, bound)
            & all_below(s, bound)
            & all_below(dlength, bound)
            & points
                .iter()
                .chain(units)
                .chain(contact_force)
                .fold(true, |ok, p| ok & all_below(p, bound))
    }
}

impl Evaluation {
    /// Whether every quantity is below `bound` in magnitude (false for a NaN or an
    /// infinity): a cheap screen over all outputs (fields destructured without `..`).
    pub fn all_below(&self, bound: f64) -> bool {
        let Evaluation {
            muscles,
            angle,
            velocity,
            acceleration,
            muscle_torque,
            applied_torque,
            constraint_force,
            muscle_force_on_segment,
            joint_position,
            wrist,
        } = self;
        muscles.iter().fold(true, |ok, m| ok & m.all_below(bound))
            & [angle, velocity, acceleration, muscle_torque, applied_torque]
                .iter()
                .fold(true, |ok, a| ok & all_below(&a[..], bound))
            & constraint_force
                .iter()
                .chain(muscle_force_on_segment)
                .chain(joint_position)
                .chain(std::iter::once(wrist))
                .fold(true, |ok, v| ok & all_below(v, bound))
    }
}

/// The constant plant: validated parameters and derived constants.
#[derive(Debug, Clone, PartialEq)]
pub struct Arm26 {
    params: ArmParams,
    mtu: [Mtu; N_MUSCLES],
    skeleton: Skeleton,
    /// Paths that cannot change: with the shoulder locked, those of the muscles that do
    /// not reach the forearm (computed once by the same solver, so bit-identical).
    fixed_path: [Option<PathState>; N_MUSCLES],
    /// Body-frame slot vectors of each muscle's ellipses (`path::slots`, computed once).
    slots: [[Vec2; N_ELLIPSES]; N_MUSCLES],
    /// sin and cos of the locked shoulder angle (computed once, as `Pose::new` would).
    shoulder_sin_cos: (f64, f64),
    /// With the shoulder locked, the fast path of `derivatives` for each muscle that
    /// reaches the forearm (`locked_path`: a verified guess of the active set per θ_e;
    /// built on the first `derivatives`).
    locked_path: locked_path::LockedPaths,
    /// Muscles whose states form a subsystem of their own (see [`Part`]).
    decoupled: [bool; N_MUSCLES],
}

/// Which part of the state a right-hand-side evaluation covers.
///
/// With the shoulder locked, a muscle that does not reach the forearm has a constant path
/// (its l_MTU and moment arms never change), and its force acts only on the locked
/// shoulder, whose torque moves nothing: its fibre length and γ form a subsystem of their
/// own, which neither drives the elbow nor is driven by it. The simulation integrates the
/// two parts separately, each with its own steps and error control, so the muscles of the
/// moving elbow are not evaluated again at every stage of a quiet subsystem and back.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Part {
    /// The whole state.
    All,
    /// The joints and the muscles coupled to them; the decoupled muscles' derivatives are 0.
    Coupled,
    /// Only the decoupled muscles; every other derivative is 0.
    Decoupled,
}

impl Arm26 {
    /// Builds the plant after checking every parameter.
    pub fn new(params: ArmParams) -> Result<Self, ModelError> {
        params.validate()?;
        let skeleton = Skeleton::new(params.skeleton);
        if !skeleton.inertia_is_positive(
            params.skeleton.added_inertia,
            params.options.shoulder_locked,
        ) {
            return Err(ModelError::parameter(
                "skeleton",
                "added_inertia",
                params.skeleton.added_inertia[1],
                "total inertia must stay positive",
            ));
        }
        let mtu = core::array::from_fn(|i| Mtu::new(params.muscles[i].mtu));
        let locked = params.options.shoulder_locked;
        let pose = Pose::new(&params.skeleton, [params.options.shoulder_angle, 0.0]);
        let fixed_path = core::array::from_fn(|i| {
            let p = &params.muscles[i].path;
            let on_forearm = p.insertion.body == Body::Forearm
                || p.origin.body == Body::Forearm
                || p.ellipses.iter().any(|e| e.body == Body::Forearm);
            (locked && !on_forearm).then(|| path::solve(p, &pose))
        });
        let slots = core::array::from_fn(|i| path::slots(&params.muscles[i].path));
        let shoulder_sin_cos = params.options.shoulder_angle.sin_cos();
        let locked_path = locked_path::LockedPaths::new(
            &params,
            core::array::from_fn(|i| locked && fixed_path[i].is_none()),
        );
        // a fixed path exists only with the shoulder locked, for a muscle off the forearm
        let decoupled = core::array::from_fn(|i| fixed_path[i].is_some());
        Ok(Self {
            params,
            mtu,
            skeleton,
            fixed_path,
            slots,
            shoulder_sin_cos,
            locked_path,
            decoupled,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &ArmParams {
        &self.params
    }

    /// Whether the state splits into a coupled and a decoupled part ([`Part`]): the
    /// shoulder locked, the muscles on, and at least one muscle in each part.
    pub fn splits(&self) -> bool {
        self.params.options.muscles
            && self.decoupled.iter().any(|&d| d)
            && self.decoupled.iter().any(|&d| !d)
    }

    /// Whether the right-hand side of `part` reads the same values (bit for bit) from the
    /// states `a` and `b`, so that it has the same value at both for the same inputs.
    pub fn reads_same(&self, part: Part, a: &State, b: &State) -> bool {
        let muscle = |k: usize| match k {
            state::L_CE..state::GAMMA => Some(k - state::L_CE),
            state::GAMMA.. => Some(k - state::GAMMA),
            _ => None,
        };
        (0..state::N).all(|k| {
            let read = match (part, muscle(k)) {
                (Part::All, _) => true,
                (Part::Coupled, None) => true,
                (Part::Coupled, Some(i)) => !self.decoupled[i],
                (Part::Decoupled, None) => false,
                (Part::Decoupled, Some(i)) => self.decoupled[i],
            };
            !read || a[k].to_bits() == b[k].to_bits()
        })
    }

    /// The MTU of muscle `i` with its derived constants.
    pub fn mtu(&self, i: usize) -> &Mtu {
        &self.mtu[i]
    }

    /// The skeleton with its derived constants.
    pub fn skeleton(&self) -> &Skeleton {
        &self.skeleton
    }

    /// Total inertia additions (parameters + inputs) on upper arm and forearm [kg m²].
    #[inline]
    pub fn total_added_inertia(&self, u: &Inputs) -> [f64; N_JOINTS] {
        let a = self.params.skeleton.added_inertia;
        [a[0] + u.extra_inertia[0], a[1] + u.extra_inertia[1]]
    }

    /// Whether the inputs keep the total inertia positive.
    pub fn inputs_admissible(&self, u: &Inputs) -> bool {
        self.skeleton.inertia_is_positive(
            self.total_added_inertia(u),
            self.params.options.shoulder_locked,
        )
    }

    /// Joint angles of the state, with the shoulder held at its locked angle if locked.
    #[inline]
    fn angles(&self, x: &State) -> [f64; 2] {
        let theta_s = if self.params.options.shoulder_locked {
            self.params.options.shoulder_angle
        } else {
            x[0]
        };
        [theta_s, x[state::THETA + 1]]
    }

    #[inline]
    fn velocities(&self, x: &State) -> [f64; 2] {
        let w_s = if self.params.options.shoulder_locked {
            0.0
        } else {
            x[state::OMEGA]
        };
        [w_s, x[state::OMEGA + 1]]
    }

    /// The pose at joint angles `theta` (as `Pose::new`, with the locked shoulder's sin
    /// and cos computed once).
    #[inline]
    fn pose(&self, theta: [f64; 2]) -> Pose {
        if self.params.options.shoulder_locked {
            Pose::with_shoulder_sin_cos(&self.params.skeleton, theta, self.shoulder_sin_cos)
        } else {
            Pose::new(&self.params.skeleton, theta)
        }
    }

    /// The path of muscle `i` at `pose`.
    #[inline]
    fn path(&self, i: usize, pose: &Pose) -> PathState {
        match &self.fixed_path[i] {
            Some(p) => *p,
            None => path::solve_with_slots(&self.params.muscles[i].path, &self.slots[i], pose),
        }
    }

    /// Damping, external and muscle torques summed [N m].
    #[inline]
    fn applied(&self, u: &Inputs, omega: [f64; 2], muscle: [f64; 2]) -> [f64; 2] {
        let b = self.params.skeleton.joint_damping;
        core::array::from_fn(|j| {
            muscle[j] + u.external_torque[j] - (b[j] + u.extra_damping[j]) * omega[j]
        })
    }

    /// The right-hand side ẋ = f(x, u). Returns false when the state is unphysical
    /// (non-positive fibre length) or the result is not finite.
    pub fn derivatives(&self, x: &State, u: &Inputs, dx: &mut State) -> bool {
        self.derivatives_of(Part::All, x, u, dx)
    }

    /// The right-hand side of one [`Part`] of the state (as [`Arm26::derivatives`], with
    /// the derivatives outside the part set to 0). `Part::Coupled` and `Part::Decoupled`
    /// together give exactly `Part::All`.
    pub fn derivatives_of(&self, part: Part, x: &State, u: &Inputs, dx: &mut State) -> bool {
        let theta = self.angles(x);
        let omega = self.velocities(x);
        let opts = &self.params.options;
        let mut tau_mus = [0.0; 2];
        *dx = [0.0; state::N];
        // the decoupled muscles' paths are fixed: no pose needed (no sin/cos)
        let pose = (part != Part::Decoupled).then(|| self.pose(theta));
        if opts.muscles {
            let fast = self.locked_path.get();
            for i in 0..N_MUSCLES {
                let outside = match part {
                    Part::All => false,
                    Part::Coupled => self.decoupled[i],
                    Part::Decoupled => !self.decoupled[i],
                };
                if outside {
                    continue;
                }
                let mp = &self.params.muscles[i];
                let l_ce = x[state::L_CE + i];
                if !(l_ce > 0.0) {
                    return false;
                }
                let gamma = x[state::GAMMA + i];
                // only l_MTU and its derivative are needed here: no copy of a fixed path
                let (length, dlength) =
                    match (&self.fixed_path[i], fast.and_then(|f| f[i].as_ref()), &pose) {
                        (Some(p), _, _) => (p.length, p.dlength),
                        // locked shoulder: a verified guess, else the general solver;
                        // ∂l_MTU/∂θ_s is not needed (ω_s = 0, and the shoulder torque
                        // moves nothing)
                        (None, Some(lp), Some(pose)) => {
                            let (l, d_elbow) = lp.length(theta[1], pose);
                            (l, [0.0, d_elbow])
                        }
                        (None, None, Some(pose)) => {
                            let p = path::solve_with_slots(&mp.path, &self.slots[i], pose);
                            (p.length, p.dlength)
                        }
                        // a moving path is never in the decoupled part
                        (None, _, None) => return false,
                    };
                // a fixed path does not move: l̇_MTU = 0 exactly (so the decoupled part
                // reads no joint velocity)
                let v_mtu = if self.fixed_path[i].is_some() {
                    0.0
                } else {
                    dlength[0] * omega[0] + dlength[1] * omega[1]
                };
                let mtu = &self.mtu[i];
                let q = activation::activity(&mp.activation, gamma, mtu.relative_length(l_ce));
                let f = mtu.evaluate(length, v_mtu, l_ce, q);
                tau_mus[0] -= f.f_mtu * dlength[0];
                tau_mus[1] -= f.f_mtu * dlength[1];
                dx[state::L_CE + i] = f.v_ce;
                dx[state::GAMMA + i] =
                    activation::gamma_dot(&mp.activation, u.stimulation[i], gamma);
            }
        }
        if let Some(pose) = &pose {
            self.joint_rates(u, pose, omega, tau_mus, dx);
        }
        // every entry finite: one pass without a branch per entry, and without the serial
        // chain of floating-point additions of a sum
        dx.iter().fold(true, |ok, v| ok & v.is_finite())
    }

    /// Writes θ̇ and θ̈ into `dx` for muscle torques `tau_mus` [N m].
    #[inline]
    fn joint_rates(
        &self,
        u: &Inputs,
        pose: &Pose,
        omega: [f64; 2],
        tau_mus: [f64; 2],
        dx: &mut State,
    ) {
        let opts = &self.params.options;
        let tau = self.applied(u, omega, tau_mus);
        let alpha = self.skeleton.accelerations(
            pose,
            omega,
            tau,
            self.total_added_inertia(u),
            opts.gravity,
            opts.shoulder_locked,
        );
        dx[state::THETA] = omega[0];
        dx[state::THETA + 1] = omega[1];
        dx[state::OMEGA] = alpha[0];
        dx[state::OMEGA + 1] = alpha[1];
    }

    /// Every derived quantity at state `x` with inputs `u`.
    pub fn evaluate(&self, x: &State, u: &Inputs) -> Evaluation {
        let theta = self.angles(x);
        let omega = self.velocities(x);
        let opts = &self.params.options;
        let pose = self.pose(theta);
        let forearm = &self.params.skeleton.forearm;
        let mut ev = Evaluation {
            angle: theta,
            velocity: omega,
            joint_position: [pose.shoulder, pose.elbow],
            wrist: skeleton::add(
                pose.elbow,
                pose.direction(Body::Forearm, [0.0, -forearm.length]),
            ),
            ..Default::default()
        };
        let mut seg_force = [[0.0; 2]; 2];
        for i in 0..N_MUSCLES {
            let mp = &self.params.muscles[i];
            let l_ce = x[state::L_CE + i];
            let gamma = x[state::GAMMA + i];
            let path = self.path(i, &pose);
            let v_mtu = path.dlength[0] * omega[0] + path.dlength[1] * omega[1];
            let q = activation::activity(&mp.activation, gamma, l_ce / mp.mtu.l_ce_opt);
            let forces = if opts.muscles {
                self.mtu[i].evaluate(path.length, v_mtu, l_ce, q)
            } else {
                MtuForces {
                    f_isom: self.mtu[i].f_isom(l_ce),
                    ..Default::default()
                }
            };
            let f = forces.f_mtu;
            ev.muscle_torque[0] -= f * path.dlength[0];
            ev.muscle_torque[1] -= f * path.dlength[1];
            let bodies = [
                mp.path.origin.body,
                mp.path.ellipses[0].body,
                mp.path.ellipses[1].body,
                mp.path.insertion.body,
            ];
            for (k, body) in bodies.iter().enumerate() {
                let seg = match body {
                    Body::Thorax => continue,
                    Body::UpperArm => 0,
                    Body::Forearm => 1,
                };
                seg_force[seg] = skeleton::add(seg_force[seg], path.point_force(k, f));
            }
            ev.muscles[i] = MuscleState {
                stimulation: u.stimulation[i],
                gamma,
                activation: q,
                l_ce,
                l_mtu: path.length,
                v_mtu,
                forces,
                moment_arm: [-path.dlength[0], -path.dlength[1]],
                contact_force: path.contact_forces(f),
                path,
            };
        }
        ev.applied_torque = self.applied(u, omega, ev.muscle_torque);
        ev.acceleration = self.skeleton.accelerations(
            &pose,
            omega,
            ev.applied_torque,
            self.total_added_inertia(u),
            opts.gravity,
            opts.shoulder_locked,
        );
        let com_acc = self
            .skeleton
            .com_accelerations(&pose, omega, ev.acceleration);
        ev.constraint_force = self
            .skeleton
            .constraint_forces(com_acc, seg_force, opts.gravity);
        ev.muscle_force_on_segment = seg_force;
        ev
    }
}
