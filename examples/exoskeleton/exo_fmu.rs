//! `Exoskeleton`: a 1-DOF elbow exoskeleton as an FMI 2.0 Co-Simulation FMU on the
//! `fmi2-export` crate (a `cdylib` example; packaged by `package.rs`, coupled to Arm26 by
//! `couple.rs`).
//!
//! It deliberately does not use the `arm26` crate, only `fmi2-export`: one binary exports
//! one set of `fmi2*` symbols.
//!
//! # Model
//!
//! Sign convention: flexion positive, as in Arm26 (`elbow.angle`, `elbow.velocity`,
//! `elbow.external_torque`). A positive interaction torque flexes the arm.
//!
//! A spring-damper couples the exoskeleton's fixed reference angle to the arm, in parallel
//! with a motor whose torque follows its command with a first-order lag:
//!
//! ```text
//! τ      = k (θ_ref − θ_arm) + b (θ̇_ref − θ̇_arm) + τ_m,   θ̇_ref = 0 (θ_ref fixed)
//! T_m τ̇_m = u_m − τ_m                                      (τ_m = u_m if T_m = 0)
//! ```
//!
//! - inputs: `arm.angle` θ_arm [rad], `arm.velocity` θ̇_arm [rad/s], `motor.command` u_m
//!   [N m]
//! - outputs: `interaction_torque` τ [N m] (to Arm26's `elbow.external_torque`),
//!   `motor.delivered_torque` τ_m [N m]
//! - parameters: `stiffness` k ≥ 0 [N m/rad], `damping` b ≥ 0 [N m s/rad],
//!   `reference_angle` θ_ref [rad], `motor.time_constant` T_m ≥ 0 [s]
//! - state: τ_m, equal to u_m until fmi2ExitInitializationMode (the motor starts in steady
//!   state: a command set before step mode sets τ_m too, so the initial outputs read in
//!   Initialization Mode are those at the start), advanced in fmi2DoStep with the exact
//!   solution for u_m held over the step:
//!   τ_m(t + h) = u_m + (τ_m(t) − u_m) e^(−h/T_m) (τ_m(t + h) = u_m for T_m = 0).
//!
//! τ is algebraic in the current `arm.angle`, `arm.velocity` and τ_m, so it is evaluated at
//! every fmi2GetReal; a new u_m reaches τ_m (and τ) at the next step, also for T_m = 0.
//!
//! # FMI
//!
//! The variables, their ranges and the description come from the one table of
//! `exo_description.rs`; the 34 functions, pointer and state checks, the panic boundary,
//! the logger and FMU-state framing from `fmi2-export`. Unknown value references, outputs
//! set, non-finite or out-of-range values, parameters set in step mode and steps off the
//! instance's time or past the stop time are refused with fmi2Error and a log line.

#[path = "exo_description.rs"]
#[allow(dead_code)]
mod description;

use description::{vr, Causality, Variable, VARIABLES};
use fmi2_export::{Context, FmiError, FmiResult, Slave, State, FMI2_OK};

/// The instance: everything fmi2Reset returns to its start value and an FMU state saves.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Exo {
    time: f64,
    /// +∞ when no stop time is defined.
    stop_time: f64,
    arm_angle: f64,
    arm_velocity: f64,
    motor_command: f64,
    /// τ_m, the lag state.
    motor_torque: f64,
    stiffness: f64,
    damping: f64,
    reference_angle: f64,
    motor_time_constant: f64,
}

impl Exo {
    /// Time 0, no stop time, the start values of the table.
    fn new() -> Self {
        let mut m = Exo {
            stop_time: f64::INFINITY,
            ..Exo::default()
        };
        for v in &VARIABLES {
            if let (Some(start), Some(x)) = (v.start, m.slot(v.vr)) {
                *x = start;
            }
        }
        m
    }

    /// The stored value of a variable; None for the computed interaction torque (and for
    /// value references not in the table).
    fn slot(&mut self, r: u32) -> Option<&mut f64> {
        Some(match r {
            vr::ARM_ANGLE => &mut self.arm_angle,
            vr::ARM_VELOCITY => &mut self.arm_velocity,
            vr::MOTOR_COMMAND => &mut self.motor_command,
            vr::MOTOR_DELIVERED => &mut self.motor_torque,
            vr::STIFFNESS => &mut self.stiffness,
            vr::DAMPING => &mut self.damping,
            vr::REFERENCE_ANGLE => &mut self.reference_angle,
            vr::MOTOR_TIME_CONSTANT => &mut self.motor_time_constant,
            _ => return None,
        })
    }

    /// τ = k (θ_ref − θ_arm) + b (0 − θ̇_arm) + τ_m [N m].
    fn interaction_torque(&self) -> f64 {
        self.stiffness * (self.reference_angle - self.arm_angle) - self.damping * self.arm_velocity
            + self.motor_torque
    }

    /// Advances τ_m by h [s] with u_m held (exact solution of the linear lag).
    fn step(&mut self, h: f64) {
        let t_m = self.motor_time_constant;
        // for T_m = 0, e^(−h/0) = 0: τ_m = u_m exactly
        self.motor_torque =
            self.motor_command + (self.motor_torque - self.motor_command) * (-h / t_m).exp();
        self.time += h;
    }
}

/// A refusal: fmi2Error with `text` for the log.
fn refuse<T>(text: String) -> Result<T, FmiError> {
    Err(FmiError::error(text))
}

/// The table row of `r`.
fn row(r: u32) -> Result<&'static Variable, FmiError> {
    let found = VARIABLES.iter().find(|v| v.vr == r);
    found.map_or_else(|| refuse(format!("unknown Real value reference {r}")), Ok)
}

/// Whether `x` is a value `v` may hold: finite and within its range.
fn admissible(v: &Variable, x: f64) -> Result<(), FmiError> {
    match v.range {
        _ if !x.is_finite() => refuse(format!("value reference {}: {x} is not finite", v.vr)),
        (lo, _) if x < lo => refuse(format!("{} = {x} must be >= {lo}", v.name)),
        (_, hi) if x > hi => refuse(format!("{} = {x} must be <= {hi}", v.name)),
        _ => Ok(()),
    }
}

/// Whether time `t` [s] is past `stop` [s] by more than the relative 1e-9 of the time grid.
fn beyond(t: f64, stop: f64) -> bool {
    t > stop + 1e-9 * stop.abs().max(1.0)
}

impl Slave for Exo {
    const MODEL_IDENTIFIER: &'static str = description::MODEL_IDENTIFIER;
    const STATE_MAGIC: [u8; 8] = *b"EXOSKEL1";
    const STATE_VERSION: u32 = 1;
    type Saved = Exo;

    fn guid() -> &'static str {
        description::guid()
    }

    fn instantiate(_name: &str, _resources: Option<&str>) -> Result<Self, String> {
        Ok(Exo::new())
    }

    fn reset(&mut self) {
        *self = Exo::new();
    }

    /// Records the start time (also the instance's time) and the stop time.
    fn setup_experiment(
        &mut self,
        _: &Context,
        _: Option<f64>,
        t0: f64,
        stop: Option<f64>,
    ) -> FmiResult {
        if !t0.is_finite() || stop.is_some_and(|s| s.is_nan() || s < t0) {
            return refuse(format!(
                "start time {t0} must be finite and <= stop time {stop:?}"
            ));
        }
        self.time = t0;
        self.stop_time = stop.unwrap_or(f64::INFINITY);
        Ok(FMI2_OK)
    }
    /// The motor is in steady state already (τ_m = u_m: see `set_real`).
    fn exit_initialization_mode(&mut self, _: &Context) -> FmiResult {
        Ok(FMI2_OK)
    }

    fn get_real(&mut self, _: &Context, r: u32) -> Result<f64, FmiError> {
        match self.slot(row(r)?.vr) {
            Some(x) => Ok(*x),
            None => Ok(self.interaction_torque()),
        }
    }

    /// Inputs at any time, parameters before step mode; finite values within the range.
    fn set_real(&mut self, cx: &Context, r: u32, value: f64) -> FmiResult {
        let v = row(r)?;
        let open = matches!(cx.state, State::Instantiated | State::InitializationMode);
        let refusal = match v.causality {
            Causality::Input => None,
            // a non-finite value is refused as such below
            Causality::Parameter if open || !value.is_finite() => None,
            Causality::Parameter => Some(format!(
                "{} is a fixed parameter: it can only be set before \
                 fmi2ExitInitializationMode (state {:?})",
                v.name, cx.state
            )),
            _ => Some(format!(
                "value reference {r} is not an input or parameter and cannot be set"
            )),
        };
        if let Some(text) = refusal {
            return refuse(text);
        }
        admissible(v, value)?;
        if let Some(x) = self.slot(r) {
            *x = value;
        }
        // the motor starts in steady state: before step mode, τ_m follows the command
        if open && r == vr::MOTOR_COMMAND {
            self.motor_torque = value;
        }
        Ok(FMI2_OK)
    }

    /// From `t` (the instance's time, to a relative 1e-9) by `h` > 0, not past the stop time.
    fn do_step(&mut self, _: &Context, t: f64, h: f64) -> FmiResult {
        let now = self.time;
        // NaN compares false: refused too
        let on_time = (t - now).abs() <= 1e-9 * now.abs().max(1.0);
        if !(h > 0.0 && h.is_finite()) {
            return refuse(format!("communicationStepSize {h} must be > 0"));
        } else if !on_time {
            return refuse(format!(
                "currentCommunicationPoint {t} is not the instance's time {now}"
            ));
        } else if beyond(t + h, self.stop_time) {
            let (end, stop) = (t + h, self.stop_time);
            return refuse(format!(
                "the step to {end} goes beyond the stop time {stop}"
            ));
        }
        self.time = t;
        self.step(h);
        Ok(FMI2_OK)
    }

    fn time(&self) -> f64 {
        self.time
    }

    fn save(&self) -> Exo {
        *self
    }

    fn restore(&mut self, saved: &Exo) {
        *self = *saved;
    }

    /// The stored variables in table order, then the time and the stop time (f64, little
    /// endian).
    fn serialize(saved: &Exo, out: &mut Vec<u8>) {
        let mut m = *saved;
        for v in &VARIABLES {
            if let Some(x) = m.slot(v.vr) {
                out.extend_from_slice(&x.to_le_bytes());
            }
        }
        out.extend_from_slice(&m.time.to_le_bytes());
        out.extend_from_slice(&m.stop_time.to_le_bytes());
    }

    /// Exactly as many bytes as [`Slave::serialize`] writes, every variable admissible, the
    /// stop time not NaN and not before the time.
    fn deserialize(&self, payload: &[u8], _: State) -> Result<Exo, FmiError> {
        let mut want = Vec::new();
        Self::serialize(self, &mut want);
        if payload.len() != want.len() {
            let (n, m) = (payload.len(), want.len());
            return refuse(format!(
                "payload of {n} bytes, an Exoskeleton state has {m}"
            ));
        }
        let mut words = payload.chunks_exact(8).filter_map(|w| w.try_into().ok());
        let mut next = || words.next().map_or(f64::NAN, f64::from_le_bytes);
        let mut m = Exo::new();
        for v in &VARIABLES {
            if let Some(x) = m.slot(v.vr) {
                *x = next();
                admissible(v, *x)?;
            }
        }
        m.time = next();
        m.stop_time = next();
        if !m.time.is_finite() {
            return refuse(format!("time {} is not finite", m.time));
        }
        if m.stop_time.is_nan() || beyond(m.time, m.stop_time) {
            let (stop, t) = (m.stop_time, m.time);
            return refuse(format!("stop time {stop} is NaN or before the time {t}"));
        }
        Ok(m)
    }
}

fmi2_export::export_fmi2!(Exo);
