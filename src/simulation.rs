//! The plant as one value: the constant model, the state, the inputs held constant between
//! calls (zero-order hold), and the integrator. `step_to(t)` advances to `t` exactly;
//! outputs are derived from the state on demand, never cached.
//!
//! A call either reaches its end time or leaves the simulation exactly as it was before
//! the call and returns an error naming the time and the cause.
//!
//! With the shoulder locked, the muscles that do not reach the forearm form a subsystem of
//! their own (`model::Part`): a call longer than the step proposal integrates the coupled
//! part (the elbow and its muscles) and then the decoupled part over the same interval,
//! each with its own steps and error control at the same tolerances (a shorter call takes
//! one step of the whole state). The decoupled part starts from the step proposal the
//! coupled part started with, so a saved state still continues bit for bit.
//!
//! Each part's right-hand side where a call ended is kept with the values it was computed
//! from; the next call reuses it (first same as last) when it starts from the same values.

use crate::model::{
    state, Arm26, Evaluation, Inputs, ModelError, Part, State, StepFailure, MUSCLE_NAMES, N_JOINTS,
    N_MUSCLES,
};
use crate::solver::{self, Control, Outcome, Stats};

/// Where a simulation starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InitialConditions {
    /// Joint angles (shoulder, elbow), flexion positive [rad]. The shoulder entry is
    /// ignored when the shoulder is locked.
    pub angles: [f64; N_JOINTS],
    /// Joint velocities [rad/s].
    pub velocities: [f64; N_JOINTS],
    /// Stimulations at t = 0; each muscle starts at its static fibre length with γ = u [–].
    pub stimulation: [f64; N_MUSCLES],
}

/// Everything that changes while a simulation runs, for saving and restoring it exactly.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SavedState {
    /// Time [s].
    pub t: f64,
    /// State vector.
    pub x: State,
    /// Held inputs.
    pub inputs: Inputs,
    /// The integrator's next step proposal [s] (0: none yet).
    pub h: f64,
    /// Work counters.
    pub stats: Stats,
}

/// A running simulation of the plant. `Send + Clone`.
#[derive(Debug, Clone)]
pub struct Simulation {
    model: Arm26,
    x: State,
    t: f64,
    inputs: Inputs,
    control: Control,
    h: f64,
    stats: Stats,
    /// f(x) where the last call ended, per part integrated (first same as last).
    fsal: [Option<Fsal>; 2],
}

/// The right-hand side of one part at the point where a call ended, with what it was
/// computed from: a call that starts from the same values (bit for bit) reuses it, so the
/// result is the same as evaluating it again (a cache that needs no invalidation).
#[derive(Debug, Clone, Copy)]
struct Fsal {
    part: Part,
    x: State,
    inputs: Inputs,
    f: State,
}

/// Whether two slices hold the same values bit for bit.
fn same_bits(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// Whether two input sets are the same bit for bit.
fn same_inputs(a: &Inputs, b: &Inputs) -> bool {
    same_bits(&a.stimulation, &b.stimulation)
        && same_bits(&a.external_torque, &b.external_torque)
        && same_bits(&a.extra_damping, &b.extra_damping)
        && same_bits(&a.extra_inertia, &b.extra_inertia)
}

const JOINT_INPUTS: [[&str; 2]; 3] = [
    ["external_torque_shoulder", "external_torque_elbow"],
    ["extra_damping_shoulder", "extra_damping_elbow"],
    ["extra_inertia_shoulder", "extra_inertia_elbow"],
];

impl Simulation {
    /// Starts at rest in the fibre-length equilibrium of `init` at t = 0, with the
    /// stimulation of `init` as the held input.
    pub fn new(model: Arm26, init: &InitialConditions) -> Result<Self, ModelError> {
        let x = model.initial_state(init.angles, init.velocities, init.stimulation)?;
        let inputs = Inputs {
            stimulation: init.stimulation,
            ..Default::default()
        };
        Ok(Self {
            model,
            x,
            t: 0.0,
            inputs,
            control: Control::default(),
            h: 0.0,
            stats: Stats::default(),
            fsal: [None; 2],
        })
    }

    /// The constant model.
    pub fn model(&self) -> &Arm26 {
        &self.model
    }
    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.t
    }
    /// Current state vector (layout in [`crate::model::state`]).
    pub fn state(&self) -> &State {
        &self.x
    }
    /// The held inputs.
    pub fn inputs(&self) -> &Inputs {
        &self.inputs
    }
    /// Integrator settings.
    pub fn control(&self) -> &Control {
        &self.control
    }
    /// Work counters since construction.
    pub fn stats(&self) -> &Stats {
        &self.stats
    }

    /// Replaces the integrator settings after checking them.
    pub fn set_control(&mut self, control: Control) -> Result<(), ModelError> {
        if !(control.rtol.is_finite() && control.rtol > 0.0 && control.rtol < 1.0) {
            return Err(ModelError::input(
                "tolerance",
                control.rtol,
                "must be in (0, 1)",
            ));
        }
        if !(control.atol.is_finite() && control.atol > 0.0) {
            return Err(ModelError::input(
                "absolute_tolerance",
                control.atol,
                "must be > 0",
            ));
        }
        if !(control.h_max > 0.0) {
            return Err(ModelError::input("max_step", control.h_max, "must be > 0"));
        }
        self.control = control;
        Ok(())
    }

    /// Everything needed to continue this run bit for bit later.
    pub fn save(&self) -> SavedState {
        SavedState {
            t: self.t,
            x: self.x,
            inputs: self.inputs,
            h: self.h,
            stats: self.stats,
        }
    }

    /// Restores a [`SavedState`], after checking that it is finite and admissible.
    pub fn restore(&mut self, s: &SavedState) -> Result<(), ModelError> {
        if !(s.t.is_finite() && s.h.is_finite() && s.h >= 0.0) {
            return Err(ModelError::input("saved time", s.t, "must be finite"));
        }
        if let Some(v) = s.x.iter().find(|v| !v.is_finite()) {
            return Err(ModelError::input("saved state", *v, "must be finite"));
        }
        let mut trial = self.clone();
        trial.set_inputs(&s.inputs)?;
        trial.t = s.t;
        trial.x = s.x;
        trial.h = s.h;
        trial.stats = s.stats;
        trial.fsal = [None; 2];
        *self = trial;
        Ok(())
    }

    /// Sets the state directly (e.g. restoring a saved one) at time `t` [s].
    pub fn set_state(&mut self, t: f64, x: State) -> Result<(), ModelError> {
        if !t.is_finite() {
            return Err(ModelError::input("time", t, "must be finite"));
        }
        if let Some(v) = x.iter().find(|v| !v.is_finite()) {
            return Err(ModelError::input("state", *v, "must be finite"));
        }
        self.t = t;
        self.x = x;
        self.h = 0.0;
        Ok(())
    }

    /// Sets the stimulation of muscle `i`. Values outside [0, 1] are clamped (paper eq. 1);
    /// returns whether that happened. NaN is refused and nothing changes.
    pub fn set_stimulation(&mut self, i: usize, u: f64) -> Result<bool, ModelError> {
        let mut trial = self.inputs;
        trial.stimulation[i] = u;
        self.set_inputs(&trial)
    }

    /// Sets the external torque on joint `j` (0 shoulder, 1 elbow), flexion positive [N m].
    pub fn set_external_torque(&mut self, j: usize, tau: f64) -> Result<(), ModelError> {
        let mut trial = self.inputs;
        trial.external_torque[j] = tau;
        self.set_inputs(&trial).map(|_| ())
    }

    /// Sets the extra viscous damping on joint `j` [N m s/rad] (may be negative).
    pub fn set_extra_damping(&mut self, j: usize, b: f64) -> Result<(), ModelError> {
        let mut trial = self.inputs;
        trial.extra_damping[j] = b;
        self.set_inputs(&trial).map(|_| ())
    }

    /// Sets the extra inertia carried by segment `j` (0 upper arm, 1 forearm) [kg m²]. A
    /// value that would make the total inertia non-positive is refused and nothing changes.
    pub fn set_extra_inertia(&mut self, j: usize, di: f64) -> Result<(), ModelError> {
        let mut trial = self.inputs;
        trial.extra_inertia[j] = di;
        self.set_inputs(&trial).map(|_| ())
    }

    /// Sets all inputs at once: stimulations are clamped to [0, 1] (NaN refused), the joint
    /// inputs must be finite and the total inertia positive. On error nothing changes and
    /// the error names the input. Returns whether any stimulation was clamped.
    pub fn set_inputs(&mut self, inputs: &Inputs) -> Result<bool, ModelError> {
        let mut next = *inputs;
        let mut clamped = false;
        for (i, u) in next.stimulation.iter_mut().enumerate() {
            if u.is_nan() {
                return Err(ModelError::input(
                    MUSCLE_NAMES[i],
                    *u,
                    "stimulation must not be NaN",
                ));
            }
            let c = u.clamp(0.0, 1.0);
            clamped |= c != *u;
            *u = c;
        }
        for j in 0..N_JOINTS {
            let values = [
                next.external_torque[j],
                next.extra_damping[j],
                next.extra_inertia[j],
            ];
            for (names, v) in JOINT_INPUTS.iter().zip(values) {
                if !v.is_finite() {
                    return Err(ModelError::input(names[j], v, "must be finite"));
                }
            }
        }
        if !self.model.inputs_admissible(&next) {
            // name the segment whose inertia changed (the forearm if both or neither did)
            let upper_only = next.extra_inertia[0] != self.inputs.extra_inertia[0]
                && next.extra_inertia[1] == self.inputs.extra_inertia[1];
            let j = if upper_only { 0 } else { 1 };
            return Err(ModelError::input(
                JOINT_INPUTS[2][j],
                next.extra_inertia[j],
                "total inertia must stay positive",
            ));
        }
        self.inputs = next;
        Ok(clamped)
    }

    /// Advances to `t_end` [s] with the inputs held. On failure the simulation is left as
    /// it was before the call.
    pub fn step_to(&mut self, t_end: f64) -> Result<(), ModelError> {
        if !t_end.is_finite() || t_end < self.t {
            return Err(ModelError::StepFailed {
                time: self.t,
                cause: StepFailure::BadEndTime(t_end),
            });
        }
        if t_end == self.t {
            return Ok(());
        }
        let (x0, t0, h0) = (self.x, self.t, self.h);
        let (model, inputs, control) = (&self.model, &self.inputs, &self.control);
        // split only where the coupled part will take several steps: with one step per
        // call (a communication step shorter than the step size) the decoupled part would
        // take one step too, and evaluating its muscles in the stages of a step of the
        // whole state costs less than a step of its own
        let split = model.splits() && t_end - t0 > h0;
        let first = if split { Part::Coupled } else { Part::All };
        let (x, stats) = (&mut self.x, &mut self.stats);
        let [fsal_first, fsal_decoupled] = &mut self.fsal;
        let mut out = advance(
            model,
            first,
            inputs,
            x,
            (&mut self.t, t_end, &mut self.h),
            control,
            stats,
            fsal_first,
        );
        if out == Outcome::Done && split {
            // the decoupled muscles over the same interval, from the step proposal the
            // coupled part started with (so a restored state continues bit for bit)
            let (mut t, mut h) = (t0, h0);
            out = advance(
                model,
                Part::Decoupled,
                inputs,
                x,
                (&mut t, t_end, &mut h),
                control,
                stats,
                fsal_decoupled,
            );
            if out != Outcome::Done {
                self.t = t;
            }
        }
        let cause = match out {
            Outcome::Done => {
                self.t = t_end;
                return Ok(());
            }
            Outcome::Stiff | Outcome::NonFinite => StepFailure::NonFiniteState,
            Outcome::Underflow(h) => StepFailure::StepSizeUnderflow(h),
            Outcome::TooManySteps => StepFailure::TooManySteps(self.control.max_steps),
        };
        let failed_at = self.t;
        self.fsal = [None; 2];
        self.x = x0;
        self.t = t0;
        self.h = h0;
        Err(ModelError::StepFailed {
            time: failed_at,
            cause,
        })
    }

    /// Every derived quantity at the current state and inputs.
    pub fn evaluate(&self) -> Evaluation {
        self.model.evaluate(&self.x, &self.inputs)
    }

    /// Elbow flexion angle [rad] (shortcut for the common output).
    pub fn elbow_angle(&self) -> f64 {
        self.x[state::THETA + 1]
    }
}

/// Integrates one [`Part`] of the state over `(t, t_end, h)` with the inputs held,
/// starting from the part's right-hand side of the last call where it is still valid.
#[allow(clippy::too_many_arguments)]
fn advance(
    model: &Arm26,
    part: Part,
    inputs: &Inputs,
    x: &mut State,
    (t, t_end, h): (&mut f64, f64, &mut f64),
    control: &Control,
    stats: &mut Stats,
    cache: &mut Option<Fsal>,
) -> Outcome {
    let mut known = cache
        .filter(|c| c.part == part && model.reads_same(part, &c.x, x))
        .filter(|c| same_inputs(&c.inputs, inputs))
        .map(|c| c.f);
    let mut rhs = |y: &State, dy: &mut State| model.derivatives_of(part, y, inputs, dy);
    let out = solver::integrate_with(&mut rhs, x, t, t_end, h, control, stats, &mut known);
    *cache = known.map(|f| Fsal {
        part,
        x: *x,
        inputs: *inputs,
        f,
    });
    out
}
