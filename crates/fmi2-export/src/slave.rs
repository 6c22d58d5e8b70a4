//! What a model implements to become an FMU: the [`Slave`] trait, the [`FmiError`] its
//! methods return and the [`Context`] they are called with.
//!
//! The crate does everything that is the same for every FMU: pointer and state checks, the
//! panic boundary, logging, FMU-state boxes and their serialized framing. A slave only
//! sees safe Rust: value references, values, times, and its own saved state.

use crate::ffi::{fmi2Status, FMI2_DISCARD, FMI2_ERROR, FMI2_OK};
use crate::logger::Logger;
use crate::state_machine::State;
use std::ffi::CStr;

/// A refused call: the status to return and the text for the host's log.
#[derive(Debug, Clone, PartialEq)]
pub struct FmiError {
    /// fmi2Error or fmi2Discard.
    pub status: fmi2Status,
    /// Text for the log (the crate prefixes the FMI function's name).
    pub message: String,
    /// The FMI state the instance is left in, if the refusal changes it (a failed
    /// fmi2DoStep leaves it in `StepFailed`); `None` keeps the state.
    pub next_state: Option<State>,
}

impl FmiError {
    /// An fmi2Error with `message`.
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            status: FMI2_ERROR,
            message: message.into(),
            next_state: None,
        }
    }

    /// An fmi2Error of fmi2DoStep after which the instance is in `StepFailed` (the state
    /// before the step kept, fmi2GetFMUstate still possible).
    pub fn step_failed(message: impl Into<String>) -> Self {
        Self {
            next_state: Some(State::StepFailed),
            ..Self::error(message)
        }
    }

    /// An fmi2Discard with `message`.
    pub fn discard(message: impl Into<String>) -> Self {
        Self {
            status: FMI2_DISCARD,
            message: message.into(),
            next_state: None,
        }
    }
}

/// The result of a slave's method: fmi2OK or fmi2Warning (the slave logs the warning's
/// text itself), or a refusal.
pub type FmiResult = Result<fmi2Status, FmiError>;

/// What a slave's method may know of its instance besides itself.
pub struct Context<'a> {
    /// The FMI state the call is made in (already checked against the state machine).
    pub state: State,
    /// The host's logger, for warnings and debug messages.
    pub logger: &'a Logger,
}

/// A model instance behind the 34 FMI 2.0 Co-Simulation functions.
///
/// Every method runs inside the panic boundary, after the state machine allowed the call
/// and the pointers were checked. A method that refuses leaves the instance unchanged.
/// The defaults refuse: a slave without Integer variables need not implement
/// `get_integer`, and so on (String variables likewise: `get_string`, `set_string`).
pub trait Slave: Sized + 'static {
    /// The `modelIdentifier`: the binary is `binaries/<platform>/<MODEL_IDENTIFIER>.<ext>`.
    const MODEL_IDENTIFIER: &'static str;
    /// Eight bytes that open every serialized FMU state of this model.
    const STATE_MAGIC: [u8; 8];
    /// Format version of the serialized payload; a buffer of another version is refused.
    const STATE_VERSION: u32;

    /// The part of an instance that an FMU state saves (everything but the logger and
    /// the FMI state, which the crate saves itself).
    type Saved: Clone;

    /// The GUID of this build's `modelDescription.xml`; fmi2Instantiate refuses another.
    fn guid() -> &'static str;

    /// A new instance (start values, time 0). The error text goes to the host's log and
    /// fmi2Instantiate returns NULL.
    fn instantiate(instance_name: &str, resource_location: Option<&str>) -> Result<Self, String>;

    /// fmi2Reset: back to the state just after instantiation.
    fn reset(&mut self);

    /// fmi2SetupExperiment.
    fn setup_experiment(
        &mut self,
        cx: &Context,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> FmiResult;

    /// fmi2EnterInitializationMode.
    fn enter_initialization_mode(&mut self, _cx: &Context) -> FmiResult {
        Ok(FMI2_OK)
    }

    /// fmi2ExitInitializationMode: the initial state from parameters and inputs.
    fn exit_initialization_mode(&mut self, cx: &Context) -> FmiResult;

    /// fmi2Terminate.
    fn terminate(&mut self, _cx: &Context) -> FmiResult {
        Ok(FMI2_OK)
    }

    /// One Real value (fmi2GetReal).
    fn get_real(&mut self, cx: &Context, vr: u32) -> Result<f64, FmiError>;

    /// Takes one Real value (fmi2SetReal). A multi-value call stops at the first refusal
    /// (the values before it are taken).
    fn set_real(&mut self, cx: &Context, vr: u32, value: f64) -> FmiResult;

    /// One Boolean value (fmi2GetBoolean).
    fn get_boolean(&mut self, _cx: &Context, vr: u32) -> Result<bool, FmiError> {
        Err(no_variable::<Self>("Boolean", vr))
    }

    /// Takes one Boolean value (fmi2SetBoolean).
    fn set_boolean(&mut self, _cx: &Context, vr: u32, _value: bool) -> FmiResult {
        Err(no_variable::<Self>("Boolean", vr))
    }

    /// One Integer value (fmi2GetInteger).
    fn get_integer(&mut self, _cx: &Context, vr: u32) -> Result<i32, FmiError> {
        Err(no_variable::<Self>("Integer", vr))
    }

    /// Takes one Integer value (fmi2SetInteger).
    fn set_integer(&mut self, _cx: &Context, vr: u32, _value: i32) -> FmiResult {
        Err(no_variable::<Self>("Integer", vr))
    }

    /// One String value (fmi2GetString). The crate hands the host the pointer of the
    /// returned text, which FMI 2.0 (§2.1.7) lets the host use until its next call on the
    /// instance: return text the instance owns (a `CString` field), not a temporary.
    fn get_string(&mut self, _cx: &Context, vr: u32) -> Result<&CStr, FmiError> {
        Err(no_variable::<Self>("String", vr))
    }

    /// Takes one String value (fmi2SetString); `None` when the host passed NULL or text
    /// that is not UTF-8. The text is only valid during the call: copy it.
    fn set_string(&mut self, _cx: &Context, vr: u32, _value: Option<&str>) -> FmiResult {
        Err(no_variable::<Self>("String", vr))
    }

    /// fmi2DoStep from `t` (checked by the slave against its time) by `h`.
    fn do_step(&mut self, cx: &Context, t: f64, h: f64) -> FmiResult;

    /// The current time [s] (fmi2LastSuccessfulTime).
    fn time(&self) -> f64;

    /// What an FMU state keeps (fmi2GetFMUstate).
    fn save(&self) -> Self::Saved;

    /// Puts a saved state back (fmi2SetFMUstate).
    fn restore(&mut self, saved: &Self::Saved);

    /// The payload of a serialized state (the crate frames it with magic, version,
    /// length and checksum).
    fn serialize(saved: &Self::Saved, out: &mut Vec<u8>);

    /// Rebuilds a saved state from a payload that passed the framing checks. The FMI
    /// state it was saved in is given, for checks that depend on it. Refuse anything a
    /// setter would refuse.
    fn deserialize(&self, payload: &[u8], state: State) -> Result<Self::Saved, FmiError>;
}

/// The refusal of a value reference of a type the model has no variables of.
pub fn no_variable<S: Slave>(ty: &str, vr: u32) -> FmiError {
    FmiError::error(format!(
        "unknown {ty} value reference {vr} ({} has no {ty} variables)",
        S::MODEL_IDENTIFIER
    ))
}
