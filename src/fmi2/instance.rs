//! One FMU instance: the configuration and inputs set by the master, the running
//! simulation, and the FMI state. Safe Rust; `exports.rs` calls in here after the state
//! machine and pointer checks. Every refusal leaves the instance unchanged and returns an
//! [`FmiError`] whose text goes to the host's log.

use super::ffi::{fmi2Status, FMI2_ERROR, FMI2_OK, FMI2_WARNING};
use super::logger::{Category, Logger};
use super::state_machine::State;
use super::variables::{self, Access, Causality, Config, InputSlot, Tables, Type, Variable};
use crate::model::{Arm26, Evaluation, Inputs};
use crate::simulation::{InitialConditions, SavedState, Simulation};
use crate::solver::Control;
use std::sync::Arc;

/// A refused call: the status to return and the log text.
#[derive(Debug, Clone, PartialEq)]
pub struct FmiError {
    /// fmi2Error or fmi2Discard.
    pub status: fmi2Status,
    /// Text for the log.
    pub message: String,
}

impl FmiError {
    pub(crate) fn error(message: impl Into<String>) -> Self {
        Self {
            status: FMI2_ERROR,
            message: message.into(),
        }
    }
}

/// The part of an instance that an FMU state saves.
#[derive(Debug, Clone)]
pub struct Core {
    /// The FMI state.
    pub state: State,
    /// Parameters.
    pub config: Config,
    /// Inputs as last set (stimulations clamped).
    pub inputs: Inputs,
    /// The running simulation (from fmi2ExitInitializationMode on; built on demand in
    /// initialization mode for the initial outputs).
    pub sim: Option<Simulation>,
    /// Start time [s].
    pub start_time: f64,
    /// Stop time, if the master defined one [s].
    pub stop_time: Option<f64>,
}

impl Core {
    /// As just instantiated (the start values of `tables`).
    pub fn new(tables: &Tables) -> Self {
        let stimulation = core::array::from_fn(|i| {
            tables
                .lookup(super::vr::ARM26_VR_STIMULATION + i as u32, Type::Real)
                .and_then(|v| v.start)
                .unwrap_or(0.0)
        });
        Self {
            state: State::Instantiated,
            config: Config::default(),
            inputs: Inputs {
                stimulation,
                ..Default::default()
            },
            sim: None,
            start_time: 0.0,
            stop_time: None,
        }
    }

    /// Current time [s].
    pub fn time(&self) -> f64 {
        self.sim.as_ref().map_or(self.start_time, Simulation::time)
    }

    /// A fresh simulation from the configuration and inputs, at the start time.
    pub fn build_sim(&self) -> Result<Simulation, FmiError> {
        let model = Arm26::new(self.config.params)
            .map_err(|e| FmiError::error(format!("invalid parameters: {e}")))?;
        let init = InitialConditions {
            angles: self.config.initial_angles,
            velocities: self.config.initial_velocities,
            stimulation: self.inputs.stimulation,
        };
        let mut sim = Simulation::new(model, &init)
            .map_err(|e| FmiError::error(format!("no initial state: {e}")))?;
        let control = Control {
            rtol: self.config.tolerance,
            atol: self.config.tolerance * 1e-3,
            ..Control::default()
        };
        sim.set_control(control)
            .map_err(|e| FmiError::error(format!("tolerance: {e}")))?;
        sim.set_inputs(&self.inputs)
            .map_err(|e| FmiError::error(format!("inputs: {e}")))?;
        let saved = SavedState {
            t: self.start_time,
            ..sim.save()
        };
        sim.restore(&saved)
            .map_err(|e| FmiError::error(format!("start time: {e}")))?;
        Ok(sim)
    }

    /// The simulation, built from the configuration if there is none yet.
    fn ensure_sim(&mut self) -> Result<&mut Simulation, FmiError> {
        if self.sim.is_none() {
            self.sim = Some(self.build_sim()?);
        }
        match self.sim.as_mut() {
            Some(s) => Ok(s),
            None => Err(FmiError::error("no simulation")),
        }
    }
}

/// An instance as the host sees it.
pub struct Instance {
    /// Guard against foreign pointers.
    pub magic: u64,
    /// The host's logger.
    pub logger: Logger,
    /// Saved by FMU states.
    pub core: Core,
    /// The evaluation of the current state and inputs, until either changes.
    cache: Option<Evaluation>,
    /// Test hook: panic inside fmi2DoStep (set from the environment at instantiation).
    pub panic_in_do_step: bool,
    /// The variable table, shared with the other live instances; the last instance to be
    /// freed frees it (nothing of it outlives the library: `variables.rs`).
    pub tables: Arc<Tables>,
}

/// `Instance::magic` of a live instance.
pub const MAGIC: u64 = 0x4152_4d32_3646_4d55; // "ARM26FMU"

impl Instance {
    /// A new instance.
    pub fn new(tables: Arc<Tables>, logger: Logger, panic_in_do_step: bool) -> Self {
        Self {
            magic: MAGIC,
            logger,
            core: Core::new(&tables),
            cache: None,
            panic_in_do_step,
            tables,
        }
    }

    /// Logs an error or warning returned by a call and gives its status.
    pub fn report(&self, call: &str, r: Result<fmi2Status, FmiError>) -> fmi2Status {
        match r {
            Ok(s) => s,
            Err(e) => {
                self.logger
                    .log(e.status, Category::Error, &format!("{call}: {}", e.message));
                e.status
            }
        }
    }

    /// Replaces the saved part (fmi2SetFMUstate, fmi2Reset).
    pub fn set_core(&mut self, core: Core) {
        self.core = core;
        self.cache = None;
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(
        &mut self,
        tol: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<fmi2Status, FmiError> {
        if !start.is_finite() {
            return Err(FmiError::error(format!(
                "startTime = {start} is not finite"
            )));
        }
        if let Some(s) = stop {
            if !(s.is_finite() && s >= start) {
                return Err(FmiError::error(format!(
                    "stopTime = {s} must be finite and >= startTime = {start}"
                )));
            }
        }
        if let Some(t) = tol {
            if !(t.is_finite() && t > 0.0 && t < 1.0) {
                return Err(FmiError::error(format!(
                    "tolerance = {t} must be in (0, 1)"
                )));
            }
            self.core.config.tolerance = t;
        }
        self.core.start_time = start;
        self.core.stop_time = stop;
        self.core.sim = None;
        self.cache = None;
        Ok(FMI2_OK)
    }

    /// fmi2ExitInitializationMode: the initial state from parameters and inputs.
    pub fn exit_initialization(&mut self) -> Result<fmi2Status, FmiError> {
        self.core.ensure_sim()?;
        self.core.state = State::StepComplete;
        Ok(FMI2_OK)
    }

    /// fmi2SetReal / fmi2SetBoolean for one variable.
    pub fn set(&mut self, vr: u32, ty: Type, value: f64) -> Result<fmi2Status, FmiError> {
        // `var` borrows `self.tables`: the setters get the fields they change
        let Some(var) = self.tables.lookup(vr, ty) else {
            return Err(FmiError::error(format!(
                "unknown {ty:?} value reference {vr}"
            )));
        };
        let state = self.core.state;
        let status = match var.causality {
            Causality::Parameter
                if matches!(state, State::Instantiated | State::InitializationMode) =>
            {
                self.core.set_parameter(var, value)
            }
            Causality::Input => self.core.set_input(var, value, &self.logger),
            Causality::Parameter => Err(FmiError::error(format!(
                "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode",
                var.name
            ))),
            _ => Err(FmiError::error(format!(
                "{} ({:?}) cannot be set",
                var.name, var.causality
            ))),
        }?;
        self.cache = None;
        Ok(status)
    }
}

impl Core {
    /// Takes a parameter value (the caller drops the cached evaluation).
    fn set_parameter(&mut self, var: &Variable, value: f64) -> Result<fmi2Status, FmiError> {
        if !value.is_finite() {
            return Err(FmiError::error(format!(
                "{} = {value} is not finite; not taken",
                var.name
            )));
        }
        let mut cfg = self.config.clone();
        match var.access {
            Access::Config(f) => *f(&mut cfg) = value,
            Access::Mtu(i, f) => *f(&mut cfg.params.muscles[i].mtu) = value,
            Access::Activation(i, f) => *f(&mut cfg.params.muscles[i].activation) = value,
            Access::Flag(f) => *f(&mut cfg) = value != 0.0,
            _ => return Err(FmiError::error(format!("{} is not a parameter", var.name))),
        }
        if let (Some(lo), true) = (var.min, value < var.min.unwrap_or(f64::NEG_INFINITY)) {
            return Err(FmiError::error(format!(
                "{} = {value} is below its minimum {lo}; not taken",
                var.name
            )));
        }
        if let (Some(hi), true) = (var.max, value > var.max.unwrap_or(f64::INFINITY)) {
            return Err(FmiError::error(format!(
                "{} = {value} is above its maximum {hi}; not taken",
                var.name
            )));
        }
        if let Err(e) = Arm26::new(cfg.params) {
            return Err(FmiError::error(format!(
                "{} = {value} refused: {e}",
                var.name
            )));
        }
        self.config = cfg;
        self.sim = None;
        Ok(FMI2_OK)
    }

    /// Takes an input value (the caller drops the cached evaluation); a clamped
    /// stimulation is a warning in `logger`.
    fn set_input(
        &mut self,
        var: &Variable,
        value: f64,
        logger: &Logger,
    ) -> Result<fmi2Status, FmiError> {
        let Access::Input(slot) = var.access else {
            return Err(FmiError::error(format!("{} is not an input", var.name)));
        };
        if value.is_nan() || (!value.is_finite() && !matches!(slot, InputSlot::Stimulation(_))) {
            return Err(FmiError::error(format!(
                "{} = {value} is not finite; not taken",
                var.name
            )));
        }
        let mut inputs = self.inputs;
        let mut status = FMI2_OK;
        match slot {
            InputSlot::Stimulation(i) => {
                let c = value.clamp(0.0, 1.0);
                if c != value {
                    logger.log(
                        FMI2_WARNING,
                        Category::Warning,
                        &format!(
                            "{} = {value} is outside [0, 1]: clamped to {c} (paper eq. 1)",
                            var.name
                        ),
                    );
                    status = FMI2_WARNING;
                }
                inputs.stimulation[i] = c;
            }
            InputSlot::ExternalTorque(j) => inputs.external_torque[j] = value,
            InputSlot::ExtraDamping(j) => inputs.extra_damping[j] = value,
            InputSlot::ExtraInertia(j) => inputs.extra_inertia[j] = value,
        }
        if let Some(sim) = self
            .sim
            .as_mut()
            .filter(|_| self.state == State::StepComplete)
        {
            sim.set_inputs(&inputs)
                .map_err(|e| FmiError::error(format!("{} = {value} refused: {e}", var.name)))?;
        } else {
            let model = Arm26::new(self.config.params)
                .map_err(|e| FmiError::error(format!("invalid parameters: {e}")))?;
            if !model.inputs_admissible(&inputs) {
                return Err(FmiError::error(format!(
                    "{} = {value} refused: total inertia must stay positive",
                    var.name
                )));
            }
            self.sim = None;
        }
        self.inputs = inputs;
        Ok(status)
    }
}

impl Instance {
    /// fmi2GetReal / fmi2GetBoolean for one variable.
    pub fn get(&mut self, vr: u32, ty: Type) -> Result<f64, FmiError> {
        let Some(var) = self.tables.lookup(vr, ty) else {
            return Err(FmiError::error(format!(
                "unknown {ty:?} value reference {vr}"
            )));
        };
        match var.causality {
            Causality::Independent => Ok(self.core.time()),
            Causality::Parameter | Causality::Input => {
                let mut cfg = self.core.config.clone();
                variables::read_setting(var, &mut cfg, &self.core.inputs)
                    .ok_or_else(|| FmiError::error(format!("{} cannot be read", var.name)))
            }
            Causality::Output => {
                if self.cache.is_none() {
                    let ev = self.core.ensure_sim()?.evaluate();
                    self.cache = Some(ev);
                }
                match &self.cache {
                    Some(ev) => variables::read_output(var, ev)
                        .ok_or_else(|| FmiError::error(format!("{} cannot be read", var.name))),
                    None => Err(FmiError::error("no evaluation")),
                }
            }
        }
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<fmi2Status, FmiError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(FmiError::error(format!(
                "communicationStepSize = {h} must be finite and > 0"
            )));
        }
        let now = self.core.time();
        if !t.is_finite() || (t - now).abs() > 1e-9 * now.abs().max(1.0) {
            return Err(FmiError::error(format!(
                "currentCommunicationPoint = {t} differs from the FMU's time {now}"
            )));
        }
        let end = (t + h).max(now);
        if let Some(stop) = self.core.stop_time {
            if end > stop + 1e-9 * stop.abs().max(1.0) {
                return Err(FmiError::error(format!(
                    "the step to {end} s passes the stop time {stop} s"
                )));
            }
        }
        if self.panic_in_do_step {
            panic!("test hook: ARM26_FMU_TEST_PANIC is set");
        }
        let sim = self.core.ensure_sim()?;
        self.cache = None;
        match sim.step_to(end) {
            Ok(()) => Ok(FMI2_OK),
            Err(e) => {
                self.core.state = State::StepFailed;
                Err(FmiError::error(format!("step from t = {now} s by {h} s failed: {e}; the state at t = {now} s is kept (fmi2GetFMUstate)")))
            }
        }
    }
}
