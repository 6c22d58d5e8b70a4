//! One FMU instance: the configuration and inputs set by the master and the running
//! simulation. Safe Rust; the export crate calls in here (through the [`Slave`]
//! implementation in `lib.rs`) after the state machine and pointer checks. Every refusal
//! leaves the instance unchanged and returns an [`FmiError`] whose text goes to the host's
//! log.
//!
//! [`Slave`]: fmi2_export::Slave

use crate::variables::{self, Causality, Config, InputSlot, SettingMut, Type, Variable};
use crate::vr::ARM26_VR_TOLERANCE;
use arm26_model::model::{state, Arm26, Evaluation, Inputs, JOINT_NAMES, N_JOINTS, N_MUSCLES};
use arm26_model::simulation::{InitialConditions, SavedState, Simulation};
use arm26_model::solver::Control;
use fmi2_export::{Category, FmiError, FmiResult, Logger, State, FMI2_OK, FMI2_WARNING};

/// Bound of the joint speeds [rad/s] after every communication step (and in a restored FMU
/// state): 1000 rad/s is 160 turns per second, 20–50 times the fastest human arm
/// movements and above the ±100 N m spins of `tests/extreme_inputs.rs` (≤ 685 rad/s). A
/// faster joint is a runaway (negative damping, a total inertia near zero, …): the step
/// fails with fmi2Error instead of being continued until the outputs overflow.
pub const MAX_JOINT_SPEED: f64 = 1e3;

/// Bound of the joint angles [rad] (the model has no joint limits; 1e6 rad is about
/// 160 000 turns, beyond anything a bounded speed reaches in a realistic run).
pub const MAX_JOINT_ANGLE: f64 = 1e6;

/// Whether a simulation and its evaluation are physical: every state component and every
/// output finite, the joint speeds within ±[`MAX_JOINT_SPEED`] and the angles within
/// ±[`MAX_JOINT_ANGLE`]. The error names the quantity and its value.
pub fn check_physical(sim: &Simulation, ev: &Evaluation) -> Result<(), String> {
    let x = sim.state();
    if let Some((k, v)) = x.iter().enumerate().find(|(_, v)| !v.is_finite()) {
        return Err(format!("state component {k} = {v} is not finite"));
    }
    for (j, joint) in JOINT_NAMES.iter().enumerate().take(N_JOINTS) {
        let w = x[state::OMEGA + j];
        if w.abs() > MAX_JOINT_SPEED {
            return Err(format!(
                "{joint}.velocity = {w:e} rad/s is beyond the bound ±{MAX_JOINT_SPEED:e} rad/s (a runaway)"
            ));
        }
        let a = x[state::THETA + j];
        if a.abs() > MAX_JOINT_ANGLE {
            return Err(format!(
                "{joint}.angle = {a:e} rad is beyond the bound ±{MAX_JOINT_ANGLE:e} rad (a runaway)"
            ));
        }
    }
    // every output is finite when every quantity it derives from is below 1e150 (the
    // largest derived output, a norm, then stays below 1.5e150); only otherwise look for
    // the output to name (a walk over the variable table: 2.5 us a step, the screen 0.1)
    if ev.all_below(1e150) {
        return Ok(());
    }
    for var in variables::table() {
        if let Some(v) = var.read_output(ev).filter(|v| !v.is_finite()) {
            return Err(format!("{} = {v} is not finite", var.name()));
        }
    }
    Ok(())
}

/// The checks of fmi2SetupExperiment on the start and stop time (also applied to a
/// deserialized FMU state).
pub fn check_times(start: f64, stop: Option<f64>) -> Result<(), FmiError> {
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
    Ok(())
}

/// The part of an instance that an FMU state saves.
#[derive(Debug, Clone)]
pub struct Core {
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

impl Default for Core {
    fn default() -> Self {
        Self::new()
    }
}

impl Core {
    /// As just instantiated (the start values of the table).
    pub fn new() -> Self {
        Self {
            config: Config::default(),
            inputs: variables::start_inputs(),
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

/// How often each stimulation was clamped to [0, 1] in this run (since instantiation or
/// fmi2Reset). The first clamp of a stimulation is a warning in the log, the later ones
/// only count, and fmi2Terminate logs the counts: at a 1 ms step an out-of-range
/// stimulation would otherwise log a thousand lines per simulated second.
///
/// Log bookkeeping, not model state: an FMU state does not save it, so fmi2SetFMUstate
/// (going back to retry a step, say) neither repeats a warning nor forgets a clamp.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Clamps {
    /// Clamps per muscle ([`MUSCLE_NAMES`](arm26_model::model::MUSCLE_NAMES) order).
    counts: [u64; N_MUSCLES],
}

impl Clamps {
    /// Counts a clamp of the stimulation `var` from `value` to `to`; the text of the
    /// warning to log if it is the first of that stimulation in this run.
    pub fn record(&mut self, var: &Variable, value: f64, to: f64) -> Option<String> {
        let n = self.counts.get_mut(var.member())?;
        *n += 1;
        (*n == 1).then(|| {
            format!(
                "{} = {value} is outside [0, 1]: clamped to {to} (paper eq. 1); further clamps of {} in this run are counted, not logged, until fmi2Terminate",
                var.name(),
                var.name()
            )
        })
    }

    /// The warning for fmi2Terminate: every clamped stimulation with its count (`None`
    /// if none was clamped).
    pub fn summary(&self) -> Option<String> {
        let clamped: Vec<String> = variables::table()
            .filter(|v| matches!(v.input(), Some((InputSlot::Stimulation, _))))
            .filter_map(|v| {
                let n = self.counts[v.member()];
                (n > 0)
                    .then(|| format!("{} {n} {}", v.name(), if n == 1 { "time" } else { "times" }))
            })
            .collect();
        (!clamped.is_empty()).then(|| {
            format!(
                "stimulations clamped to [0, 1] in this run (paper eq. 1): {}",
                clamped.join(", ")
            )
        })
    }
}

/// An instance: what the export crate's instance box holds besides the FMI state and the
/// logger.
pub struct Instance {
    /// Saved by FMU states.
    pub core: Core,
    /// The evaluation of the current state and inputs, until either changes.
    cache: Option<Evaluation>,
    /// The clamped stimulations of this run (not saved by FMU states).
    pub clamps: Clamps,
    /// Test hook: panic inside fmi2DoStep (set from the environment at instantiation).
    pub panic_in_do_step: bool,
}

impl Instance {
    /// A new instance.
    pub fn new(panic_in_do_step: bool) -> Self {
        Self {
            core: Core::new(),
            cache: None,
            clamps: Clamps::default(),
            panic_in_do_step,
        }
    }

    /// Replaces the saved part (fmi2SetFMUstate; the clamp counts stay).
    pub fn set_core(&mut self, core: Core) {
        self.core = core;
        self.cache = None;
    }

    /// fmi2Reset: as just instantiated, the clamp counts cleared.
    pub fn reset(&mut self) {
        self.set_core(Core::new());
        self.clamps = Clamps::default();
    }

    /// fmi2Terminate: the clamp counts of the run, as a warning (fmi2Warning: the
    /// message goes with that status, FMI 2.0 §2.1.3), if any stimulation was clamped.
    pub fn terminate(&mut self, logger: &Logger) -> FmiResult {
        match self.clamps.summary() {
            Some(text) => {
                logger.log(
                    FMI2_WARNING,
                    Category::Warning,
                    &format!("fmi2Terminate: {text}"),
                );
                Ok(FMI2_WARNING)
            }
            None => Ok(FMI2_OK),
        }
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(
        &mut self,
        logger: &Logger,
        tol: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> FmiResult {
        check_times(start, stop)?;
        let mut warning = None;
        let mut tolerance = self.core.config.tolerance;
        if let Some(t) = tol {
            if !(t.is_finite() && t > 0.0 && t < 1.0) {
                return Err(FmiError::error(format!(
                    "tolerance = {t} must be in (0, 1)"
                )));
            }
            // the master's tolerance becomes the `tolerance` parameter (which reads back
            // the tolerance in use), clamped into that parameter's declared range
            let (lo, hi) = variables::lookup(ARM26_VR_TOLERANCE, Type::Real)
                .map_or((t, t), |v| (v.min().unwrap_or(t), v.max().unwrap_or(t)));
            tolerance = t.clamp(lo, hi);
            if tolerance != t {
                warning = Some(format!(
                    "fmi2SetupExperiment: tolerance = {t:e} is outside [{lo:e}, {hi:e}], the range of the `tolerance` parameter: the integrator uses {tolerance:e} (read back as `tolerance`)"
                ));
            }
        }
        self.core.config.tolerance = tolerance;
        self.core.start_time = start;
        self.core.stop_time = stop;
        self.core.sim = None;
        self.cache = None;
        match warning {
            Some(w) => {
                logger.log(FMI2_WARNING, Category::Warning, &w);
                Ok(FMI2_WARNING)
            }
            None => Ok(FMI2_OK),
        }
    }

    /// fmi2ExitInitializationMode: the initial state from parameters and inputs.
    pub fn exit_initialization(&mut self) -> FmiResult {
        let sim = self.core.ensure_sim()?;
        let ev = sim.evaluate();
        check_physical(sim, &ev).map_err(|e| {
            FmiError::error(format!("the initial state at t = {} s: {e}", sim.time()))
        })?;
        self.cache = Some(ev);
        Ok(FMI2_OK)
    }

    /// fmi2SetReal / fmi2SetBoolean for one variable.
    pub fn set(
        &mut self,
        state: State,
        logger: &Logger,
        vr: u32,
        ty: Type,
        value: f64,
    ) -> FmiResult {
        let Some(var) = variables::lookup(vr, ty) else {
            return Err(FmiError::error(format!(
                "unknown {ty:?} value reference {vr}"
            )));
        };
        let status = match var.causality() {
            Causality::Parameter
                if matches!(state, State::Instantiated | State::InitializationMode) =>
            {
                self.core.set_parameter(&var, value)
            }
            Causality::Input => match self.core.set_input(state, &var, value)? {
                // the first clamp of a stimulation in this run warns, later ones count
                Some(to) => match self.clamps.record(&var, value, to) {
                    Some(text) => {
                        logger.log(FMI2_WARNING, Category::Warning, &text);
                        Ok(FMI2_WARNING)
                    }
                    None => Ok(FMI2_OK),
                },
                None => Ok(FMI2_OK),
            },
            Causality::Parameter => Err(FmiError::error(format!(
                "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode",
                var.name()
            ))),
            c => Err(FmiError::error(format!(
                "{} ({c:?}) cannot be set",
                var.name()
            ))),
        }?;
        self.cache = None;
        Ok(status)
    }
}

impl Core {
    /// The value checks of the setters, shared with fmi2DeSerializeFMUstate: writes a
    /// parameter or input value into `cfg` / `inputs` after checking it is finite and in
    /// its declared range (a Boolean: any value, non-zero is true). A stimulation outside
    /// [0, 1] is clamped when `clamp` (fmi2SetReal, paper eq. 1) and refused otherwise (a
    /// serialized state only ever holds clamped ones); NaN is always refused. Returns
    /// whether it clamped. The checks that involve several values (the model's parameter
    /// checks, positive total inertia) are the caller's.
    pub(crate) fn write_setting(
        var: &Variable,
        value: f64,
        cfg: &mut Config,
        inputs: &mut Inputs,
        clamp: bool,
    ) -> Result<bool, FmiError> {
        let refused = |e: String| FmiError::error(format!("{e}; not taken"));
        let stimulation = matches!(var.input(), Some((InputSlot::Stimulation, _)));
        match var.setting_mut(cfg, inputs) {
            Some(SettingMut::Flag(b)) => *b = value != 0.0,
            Some(SettingMut::Real(x)) if stimulation && clamp && !value.is_nan() => {
                let c = value.clamp(0.0, 1.0);
                *x = c;
                return Ok(c != value);
            }
            Some(SettingMut::Real(x)) => {
                var.check_range(value).map_err(refused)?;
                *x = value;
            }
            None => {
                return Err(FmiError::error(format!(
                    "{} is not a parameter or input",
                    var.name()
                )))
            }
        }
        Ok(false)
    }

    /// Takes a parameter value (the caller drops the cached evaluation).
    fn set_parameter(&mut self, var: &Variable, value: f64) -> FmiResult {
        if var.causality() != Causality::Parameter {
            return Err(FmiError::error(format!(
                "{} is not a parameter",
                var.name()
            )));
        }
        let mut cfg = self.config.clone();
        let mut inputs = self.inputs;
        Self::write_setting(var, value, &mut cfg, &mut inputs, true)?;
        if let Err(e) = Arm26::new(cfg.params) {
            return Err(FmiError::error(format!(
                "{} = {value} refused: {e}",
                var.name()
            )));
        }
        self.config = cfg;
        self.sim = None;
        Ok(FMI2_OK)
    }

    /// Takes an input value (the caller drops the cached evaluation). Returns the value a
    /// stimulation was clamped to, if it was.
    fn set_input(
        &mut self,
        state: State,
        var: &Variable,
        value: f64,
    ) -> Result<Option<f64>, FmiError> {
        let Some((slot, i)) = var.input() else {
            return Err(FmiError::error(format!("{} is not an input", var.name())));
        };
        let mut inputs = self.inputs;
        // an input writes `inputs` only: the configuration is passed as it is
        let clamped = Self::write_setting(var, value, &mut self.config, &mut inputs, true)?
            .then(|| slot.values(&inputs)[i]);
        if let Some(sim) = self.sim.as_mut().filter(|_| state == State::StepComplete) {
            sim.set_inputs(&inputs)
                .map_err(|e| FmiError::error(format!("{} = {value} refused: {e}", var.name())))?;
        } else {
            let model = Arm26::new(self.config.params)
                .map_err(|e| FmiError::error(format!("invalid parameters: {e}")))?;
            if !model.inputs_admissible(&inputs) {
                return Err(FmiError::error(format!(
                    "{} = {value} refused: total inertia must stay positive",
                    var.name()
                )));
            }
            self.sim = None;
        }
        self.inputs = inputs;
        Ok(clamped)
    }
}

impl Instance {
    /// fmi2GetReal / fmi2GetBoolean for one variable.
    pub fn get(&mut self, vr: u32, ty: Type) -> Result<f64, FmiError> {
        let Some(var) = variables::lookup(vr, ty) else {
            return Err(FmiError::error(format!(
                "unknown {ty:?} value reference {vr}"
            )));
        };
        match var.causality() {
            Causality::Parameter | Causality::Input => var
                .read_setting(&self.core.config, &self.core.inputs)
                .ok_or_else(|| FmiError::error(format!("{} cannot be read", var.name()))),
            Causality::Output => {
                if self.cache.is_none() {
                    let ev = self.core.ensure_sim()?.evaluate();
                    self.cache = Some(ev);
                }
                let v = match &self.cache {
                    Some(ev) => var
                        .read_output(ev)
                        .ok_or_else(|| FmiError::error(format!("{} cannot be read", var.name())))?,
                    None => return Err(FmiError::error("no evaluation")),
                };
                // never a non-finite output with fmi2OK (the steps check, this is the net)
                if !v.is_finite() {
                    return Err(FmiError::error(format!(
                        "{} = {v} at t = {} s is not finite: the state or the inputs are outside the model's range",
                        var.name(),
                        self.core.time()
                    )));
                }
                Ok(v)
            }
        }
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, t: f64, h: f64) -> FmiResult {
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
        let before = sim.save();
        let cause = match sim.step_to(end) {
            Ok(()) => {
                let ev = sim.evaluate();
                match check_physical(sim, &ev) {
                    Ok(()) => {
                        self.cache = Some(ev);
                        return Ok(FMI2_OK);
                    }
                    Err(what) => {
                        let at = sim.time();
                        sim.restore(&before).map_err(|e| {
                            FmiError::step_failed(format!("the state before the step: {e}"))
                        })?;
                        format!("at t = {at} s {what}")
                    }
                }
            }
            Err(e) => e.to_string(),
        };
        Err(FmiError::step_failed(format!("step from t = {now} s by {h} s failed: {cause}; the state at t = {now} s is kept (fmi2GetFMUstate)")))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vr::*;

    fn stimulation(muscle: u32) -> Variable {
        variables::lookup(ARM26_VR_STIMULATION + muscle, Type::Real).expect("a stimulation")
    }

    #[test]
    fn a_stimulation_warns_at_its_first_clamp_only_and_the_summary_counts_all() {
        let mut c = Clamps::default();
        assert_eq!(c.summary(), None);
        let flexor = stimulation(ARM26_MUSCLE_ELBOW_FLEXOR);
        let first = c.record(&flexor, 1.7, 1.0).expect("the first clamp warns");
        assert!(
            first.contains("Elbow_flexor.u = 1.7 is outside [0, 1]: clamped to 1"),
            "{first}"
        );
        for _ in 0..999 {
            assert_eq!(
                c.record(&flexor, -3.0, 0.0),
                None,
                "later clamps only count"
            );
        }
        let extensor = stimulation(ARM26_MUSCLE_ELBOW_EXTENSOR);
        assert!(c.record(&extensor, 2.0, 1.0).is_some(), "per variable");
        assert_eq!(
            c.summary().as_deref(),
            Some("stimulations clamped to [0, 1] in this run (paper eq. 1): Elbow_flexor.u 1000 times, Elbow_extensor.u 1 time")
        );
    }

    #[test]
    fn clamp_counts_survive_fmu_states_and_reset_clears_them() {
        let logger = Logger::new(None, std::ptr::null_mut(), "clamps", false);
        let mut i = Instance::new(false);
        let u = ARM26_VR_STIMULATION + ARM26_MUSCLE_BIART_FLEXOR;
        let set = |i: &mut Instance, v: f64| {
            i.set(State::StepComplete, &logger, u, Type::Real, v)
                .expect("a stimulation is taken")
        };
        i.exit_initialization().expect("initial state");
        assert_eq!(set(&mut i, 0.5), FMI2_OK);
        let saved = i.core.clone();
        assert_eq!(set(&mut i, 1.5), FMI2_WARNING, "the first clamp");
        assert_eq!(set(&mut i, 1.5), FMI2_OK, "counted, not logged");
        // going back to a state saved before the clamps neither repeats the warning nor
        // forgets the clamps
        i.set_core(saved);
        assert_eq!(set(&mut i, -1.0), FMI2_OK);
        assert_eq!(i.clamps.counts[ARM26_MUSCLE_BIART_FLEXOR as usize], 3);
        assert_eq!(i.terminate(&logger), Ok(FMI2_WARNING));
        i.reset();
        assert_eq!(i.clamps, Clamps::default());
        assert_eq!(i.terminate(&logger), Ok(FMI2_OK), "nothing to report");
        i.exit_initialization().expect("initial state");
        assert_eq!(set(&mut i, 1.5), FMI2_WARNING, "a new run warns again");
    }
}
