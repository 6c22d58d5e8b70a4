//! `Exoskeleton`: a 1-DOF elbow exoskeleton as a standalone FMI 2.0 Co-Simulation FMU
//! (a `cdylib` example; packaged by `package.rs`, coupled to Arm26 by `couple.rs`).
//!
//! It deliberately does not use the `arm26` crate: linking it would also export Arm26's
//! `fmi2*` symbols and clash with these. Only `std` is used.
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
//! - inputs: `arm.angle` θ_arm [rad], `arm.velocity` θ̇_arm [rad/s], `motor_torque` u_m [N m]
//! - outputs: `interaction_torque` τ [N m] (to Arm26's `elbow.external_torque`),
//!   `motor.torque` τ_m [N m]
//! - parameters: `stiffness` k ≥ 0 [N m/rad], `damping` b ≥ 0 [N m s/rad],
//!   `reference_angle` θ_ref [rad], `motor.time_constant` T_m ≥ 0 [s]
//! - state: τ_m, set to u_m in fmi2ExitInitializationMode (the motor starts in steady
//!   state) and advanced in fmi2DoStep with the exact solution for u_m held over the step:
//!   τ_m(t + h) = u_m + (τ_m(t) − u_m) e^(−h/T_m).
//!
//! The outputs are algebraic in the current inputs and τ_m (direct feedthrough from
//! `arm.angle`, `arm.velocity`, and, for T_m = 0, `motor_torque`), so they are evaluated at
//! every fmi2GetReal.
//!
//! # FMI
//!
//! All 34 FMI 2.0 common and Co-Simulation functions are exported. Each body runs inside
//! `catch_unwind`; a panic makes the instance unusable (fmi2Fatal). NULL pointers are
//! checked; unknown value references, calls in the wrong state, invalid values and the
//! unsupported functions (FMU state, derivatives, asynchronous status) are logged through
//! the host's logger and return fmi2Error. The functions are `unsafe extern "C"` because
//! they dereference raw pointers from the caller (the C ABI is the same either way).
#![allow(non_snake_case, non_camel_case_types)]

#[path = "exo_description.rs"]
#[allow(dead_code)]
mod description;

use description::{vr, LOG_CATEGORIES};
use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

// ---------------------------------------------------------------------------------------
// FMI 2.0 C types (fmi2TypesPlatform.h, fmi2FunctionTypes.h)

/// Pointer to an instance.
pub type fmi2Component = *mut c_void;
/// The host's environment pointer.
pub type fmi2ComponentEnvironment = *mut c_void;
/// A saved FMU state (unsupported here).
pub type fmi2FMUstate = *mut c_void;
/// Value reference.
pub type fmi2ValueReference = c_uint;
/// Real.
pub type fmi2Real = f64;
/// Integer.
pub type fmi2Integer = c_int;
/// Boolean.
pub type fmi2Boolean = c_int;
/// Zero-terminated string.
pub type fmi2String = *const c_char;
/// Byte of a serialized state.
pub type fmi2Byte = c_char;
/// fmi2Status (a C enum).
pub type fmi2Status = c_int;
/// fmi2Type (a C enum).
pub type fmi2Type = c_int;
/// fmi2StatusKind (a C enum).
pub type fmi2StatusKind = c_int;

const FMI2_OK: fmi2Status = 0;
const FMI2_ERROR: fmi2Status = 3;
const FMI2_FATAL: fmi2Status = 4;
const FMI2_COSIMULATION: fmi2Type = 1;
const FMI2_FALSE: fmi2Boolean = 0;
/// fmi2LastSuccessfulTime.
const LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// fmi2Terminated.
const TERMINATED: fmi2StatusKind = 3;

/// The host's variadic printf-style logger.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        fmi2ComponentEnvironment,
        fmi2String,
        fmi2Status,
        fmi2String,
        fmi2String,
        ...
    ),
>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Logger (required).
    pub logger: fmi2CallbackLogger,
    /// allocateMemory (unused: canNotUseMemoryManagementFunctions).
    pub allocateMemory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    /// freeMemory (unused).
    pub freeMemory: Option<unsafe extern "C" fn(*mut c_void)>,
    /// stepFinished (unused: steps are synchronous).
    pub stepFinished: Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>,
    /// Handed back to the logger.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

// ---------------------------------------------------------------------------------------
// The model

/// Parameters (start values from the description).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Params {
    stiffness: f64,
    damping: f64,
    reference_angle: f64,
    motor_time_constant: f64,
}

impl Default for Params {
    fn default() -> Self {
        Self {
            stiffness: description::DEFAULT_STIFFNESS,
            damping: description::DEFAULT_DAMPING,
            reference_angle: description::DEFAULT_REFERENCE_ANGLE,
            motor_time_constant: description::DEFAULT_MOTOR_TIME_CONSTANT,
        }
    }
}

/// Everything fmi2Reset returns to its start value.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Model {
    params: Params,
    time: f64,
    arm_angle: f64,
    arm_velocity: f64,
    motor_command: f64,
    /// τ_m, the lag state.
    motor_torque: f64,
}

impl Model {
    /// τ = k (θ_ref − θ_arm) + b (0 − θ̇_arm) + τ_m.
    fn interaction_torque(&self) -> f64 {
        let p = &self.params;
        p.stiffness * (p.reference_angle - self.arm_angle) - p.damping * self.arm_velocity
            + self.motor_torque
    }

    /// Advances τ_m by h with u_m held (exact solution of the linear lag).
    fn step(&mut self, h: f64) {
        let t_m = self.params.motor_time_constant;
        self.motor_torque = if t_m > 0.0 {
            self.motor_command + (self.motor_torque - self.motor_command) * (-h / t_m).exp()
        } else {
            self.motor_command
        };
        self.time += h;
    }
}

// ---------------------------------------------------------------------------------------
// The instance and its state machine

/// FMI 2.0 Co-Simulation states (§4.2.4), reduced to what this FMU can be in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    /// A panic was caught; only fmi2FreeInstance works.
    Fatal,
}

/// Guards against foreign or freed pointers.
const MAGIC: u64 = 0x4558_4f53_4b45_4c31; // "EXOSKEL1"

struct Instance {
    magic: u64,
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: CString,
    /// logCalls enabled (warnings and errors are always sent).
    log_calls: bool,
    log_calls_initial: bool,
    state: State,
    stop_time: Option<f64>,
    model: Model,
}

/// A refused call: the message to log.
type Refusal = String;

impl Instance {
    /// Sends `text` as `logger(env, name, status, category, "%s", text)`.
    fn log(&self, status: fmi2Status, category: &str, text: &str) {
        if category == "logCalls" && !self.log_calls {
            return;
        }
        send(self.logger, self.env, &self.name, status, category, text);
    }

    /// Logs an error under logStatusError and returns fmi2Error.
    fn error(&self, call: &str, text: &str) -> fmi2Status {
        self.log(FMI2_ERROR, "logStatusError", &format!("{call}: {text}"));
        FMI2_ERROR
    }

    fn get(&self, r: fmi2ValueReference) -> Result<f64, Refusal> {
        let m = &self.model;
        Ok(match r {
            vr::TIME => m.time,
            vr::ARM_ANGLE => m.arm_angle,
            vr::ARM_VELOCITY => m.arm_velocity,
            vr::MOTOR_TORQUE => m.motor_command,
            vr::INTERACTION_TORQUE => m.interaction_torque(),
            vr::MOTOR_STATE => m.motor_torque,
            vr::STIFFNESS => m.params.stiffness,
            vr::DAMPING => m.params.damping,
            vr::REFERENCE_ANGLE => m.params.reference_angle,
            vr::MOTOR_TIME_CONSTANT => m.params.motor_time_constant,
            other => return Err(format!("unknown Real value reference {other}")),
        })
    }

    fn set(&mut self, r: fmi2ValueReference, v: f64) -> Result<(), Refusal> {
        let parameters_open = matches!(self.state, State::Instantiated | State::InitializationMode);
        let name = match r {
            vr::ARM_ANGLE | vr::ARM_VELOCITY | vr::MOTOR_TORQUE => None,
            vr::STIFFNESS => Some("stiffness"),
            vr::DAMPING => Some("damping"),
            vr::REFERENCE_ANGLE => Some("reference_angle"),
            vr::MOTOR_TIME_CONSTANT => Some("motor.time_constant"),
            vr::TIME | vr::INTERACTION_TORQUE | vr::MOTOR_STATE => {
                return Err(format!(
                    "value reference {r} is not an input or parameter and cannot be set"
                ))
            }
            other => return Err(format!("unknown Real value reference {other}")),
        };
        if !v.is_finite() {
            return Err(format!("value reference {r}: {v} is not finite"));
        }
        if let Some(name) = name {
            if !parameters_open {
                return Err(format!(
                    "{name} is a fixed parameter: it can only be set before \
                     fmi2ExitInitializationMode (state {:?})",
                    self.state
                ));
            }
            if r != vr::REFERENCE_ANGLE && v < 0.0 {
                return Err(format!("{name} = {v} must be >= 0"));
            }
        }
        let m = &mut self.model;
        match r {
            vr::ARM_ANGLE => m.arm_angle = v,
            vr::ARM_VELOCITY => m.arm_velocity = v,
            vr::MOTOR_TORQUE => m.motor_command = v,
            vr::STIFFNESS => m.params.stiffness = v,
            vr::DAMPING => m.params.damping = v,
            vr::REFERENCE_ANGLE => m.params.reference_angle = v,
            _ => m.params.motor_time_constant = v,
        }
        Ok(())
    }
}

/// Calls the host's logger, if any, with a "%s" format so `%` in `text` is harmless.
fn send(
    logger: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: &CStr,
    status: fmi2Status,
    category: &str,
    text: &str,
) {
    let Some(cb) = logger else { return };
    let cat = CString::new(category.replace('\0', " ")).unwrap_or_default();
    let msg = CString::new(text.replace('\0', " ")).unwrap_or_default();
    // SAFETY: the callback was given by the host for logging; every string is valid,
    // zero-terminated and outlives the call; "%s" consumes exactly the one string passed.
    unsafe {
        cb(
            env,
            name.as_ptr(),
            status,
            cat.as_ptr(),
            c"%s".as_ptr(),
            msg.as_ptr(),
        )
    };
}

/// The text of a panic payload.
fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_owned()
    }
}

/// Panics are reported through the logger; the default hook of this library's own copy of
/// std would print them to stderr, which an FMU must not do.
fn silence_panic_messages() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| std::panic::set_hook(Box::new(|_| {})));
}

/// Runs `f` on the instance behind `c` if it is valid and in one of `states`; catches
/// panics (the instance becomes unusable and the call returns fmi2Fatal).
fn with_instance(
    c: fmi2Component,
    call: &str,
    states: &[State],
    f: impl FnOnce(&mut Instance) -> fmi2Status,
) -> fmi2Status {
    if c.is_null() {
        return FMI2_ERROR;
    }
    // SAFETY: a non-null fmi2Component is a pointer fmi2Instantiate returned and that has
    // not been freed (the FMI contract); the magic number guards against mistakes.
    let inst = unsafe { &mut *(c as *mut Instance) };
    if inst.magic != MAGIC {
        return FMI2_ERROR;
    }
    if inst.state == State::Fatal {
        inst.log(
            FMI2_FATAL,
            "logStatusError",
            &format!("{call}: the instance is unusable after a fatal error; free it"),
        );
        return FMI2_FATAL;
    }
    if !states.contains(&inst.state) {
        return inst.error(call, &format!("not allowed in state {:?}", inst.state));
    }
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(s) => s,
        Err(p) => {
            inst.state = State::Fatal;
            inst.log(
                FMI2_FATAL,
                "logStatusError",
                &format!(
                    "{call}: internal error (panic: {}); the instance is unusable",
                    panic_text(p.as_ref())
                ),
            );
            FMI2_FATAL
        }
    }
}

use State::{InitializationMode, Instantiated, StepComplete, Terminated};
/// Every state but Fatal.
const ANY: &[State] = &[Instantiated, InitializationMode, StepComplete, Terminated];
/// Where fmi2Get* is allowed.
const GET: &[State] = &[InitializationMode, StepComplete, Terminated];
/// Where fmi2Set* is allowed (parameters only before step mode, checked per variable).
const SET: &[State] = &[Instantiated, InitializationMode, StepComplete];
/// Where status queries are allowed.
const STATUS: &[State] = &[StepComplete, Terminated];

/// A slice from a C array; None for NULL with n > 0.
///
/// # Safety
/// `p` must point to `n` valid elements when non-null.
unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// A mutable slice from a C array; None for NULL with n > 0.
///
/// # Safety
/// `p` must point to `n` valid, writable elements when non-null.
unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

/// A C string as &str (None for NULL or invalid UTF-8).
///
/// # Safety
/// `p` must be NULL or a valid zero-terminated string.
unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

// ---------------------------------------------------------------------------------------
// The 34 exported functions

/// Returns "default".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    catch_unwind(|| c"default".as_ptr()).unwrap_or(std::ptr::null())
}

/// Returns "2.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    catch_unwind(|| c"2.0".as_ptr()).unwrap_or(std::ptr::null())
}

/// Switches all (nCategories = 0) or the named log categories; only logCalls is
/// switchable, warnings and errors are always sent.
///
/// # Safety
/// Pointers must be NULL or valid as FMI 2.0 describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const CALL: &str = "fmi2SetDebugLogging";
    with_instance(c, CALL, ANY, |inst| {
        let Some(cats) = (unsafe { slice(categories, nCategories) }) else {
            return inst.error(CALL, "categories is NULL with nCategories > 0");
        };
        if cats.is_empty() {
            inst.log_calls = loggingOn != 0;
            return FMI2_OK;
        }
        for &p in cats {
            match unsafe { c_str(p) } {
                Some("logCalls") => inst.log_calls = loggingOn != 0,
                Some(n) if LOG_CATEGORIES.contains(&n) => {}
                Some(n) => return inst.error(CALL, &format!("unknown log category {n:?}")),
                None => return inst.error(CALL, "a category is NULL or not UTF-8"),
            }
        }
        FMI2_OK
    })
}

/// Creates an instance; NULL (with a log line when a logger exists) for NULL callbacks or
/// logger, a NULL name, a non-CS fmuType, or a GUID other than this binary's.
///
/// # Safety
/// Pointers must be NULL or valid as FMI 2.0 describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi2String,
    fmuType: fmi2Type,
    fmuGUID: fmi2String,
    _fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-null and valid for the call (FMI contract); copied
    let cb = unsafe { *functions };
    if cb.logger.is_none() {
        return std::ptr::null_mut();
    }
    let name_text = unsafe { c_str(instanceName) };
    let guid_text = unsafe { c_str(fmuGUID) };
    let result = catch_unwind(AssertUnwindSafe(|| {
        silence_panic_messages();
        let name = CString::new(name_text.unwrap_or("Exoskeleton")).unwrap_or_default();
        let fail = |text: String| {
            send(
                cb.logger,
                cb.componentEnvironment,
                &name,
                FMI2_ERROR,
                "logStatusError",
                &format!("fmi2Instantiate: {text}"),
            );
            std::ptr::null_mut()
        };
        if name_text.is_none() {
            return fail("instanceName is NULL or not UTF-8".into());
        }
        if fmuType != FMI2_COSIMULATION {
            return fail(format!(
                "fmuType = {fmuType}: Exoskeleton is a Co-Simulation FMU only"
            ));
        }
        let guid = description::guid();
        match guid_text {
            Some(g) if g == guid => {}
            Some(g) => {
                return fail(format!(
                    "GUID {g} does not match this binary's {guid} (stale modelDescription.xml?)"
                ))
            }
            None => return fail("fmuGUID is NULL or not UTF-8".into()),
        }
        let inst = Box::new(Instance {
            magic: MAGIC,
            logger: cb.logger,
            env: cb.componentEnvironment,
            name,
            log_calls: loggingOn != 0,
            log_calls_initial: loggingOn != 0,
            state: State::Instantiated,
            stop_time: None,
            model: Model::default(),
        });
        inst.log(FMI2_OK, "logCalls", "fmi2Instantiate: instance created");
        Box::into_raw(inst) as fmi2Component
    }));
    result.unwrap_or_else(|p| {
        send(
            cb.logger,
            cb.componentEnvironment,
            c"Exoskeleton",
            FMI2_FATAL,
            "logStatusError",
            &format!(
                "fmi2Instantiate: internal error (panic: {})",
                panic_text(p.as_ref())
            ),
        );
        std::ptr::null_mut()
    })
}

/// Frees an instance (NULL is ignored).
///
/// # Safety
/// `c` must be NULL or an instance from fmi2Instantiate, not yet freed.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: c came from Box::into_raw in fmi2Instantiate; the magic is cleared so a
        // double free of a still-mapped block is caught
        let inst = unsafe { &mut *(c as *mut Instance) };
        if inst.magic != MAGIC {
            return;
        }
        inst.magic = 0;
        drop(unsafe { Box::from_raw(c as *mut Instance) });
    }));
}

/// Records the start time (also the instance's time) and the stop time.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    const CALL: &str = "fmi2SetupExperiment";
    with_instance(c, CALL, &[Instantiated], |inst| {
        let stop = (stopTimeDefined != 0).then_some(stopTime);
        if !startTime.is_finite() || stop.is_some_and(|s| s.is_nan() || s < startTime) {
            return inst.error(
                CALL,
                &format!("start time {startTime} must be finite and <= stop time {stop:?}"),
            );
        }
        inst.model.time = startTime;
        inst.stop_time = stop;
        FMI2_OK
    })
}

/// Enters initialization mode.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2EnterInitializationMode", &[Instantiated], |inst| {
        inst.state = State::InitializationMode;
        inst.log(FMI2_OK, "logCalls", "entered initialization mode");
        FMI2_OK
    })
}

/// Sets τ_m = u_m (the motor starts in steady state) and enters step mode.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(
        c,
        "fmi2ExitInitializationMode",
        &[InitializationMode],
        |inst| {
            inst.model.motor_torque = inst.model.motor_command;
            inst.state = State::StepComplete;
            inst.log(FMI2_OK, "logCalls", "step mode");
            FMI2_OK
        },
    )
}

/// Ends the simulation; outputs stay readable.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Terminate", &[StepComplete], |inst| {
        inst.state = State::Terminated;
        FMI2_OK
    })
}

/// Back to the state after fmi2Instantiate (start values, time 0).
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, "fmi2Reset", ANY, |inst| {
        inst.model = Model::default();
        inst.stop_time = None;
        inst.log_calls = inst.log_calls_initial;
        inst.state = State::Instantiated;
        FMI2_OK
    })
}

/// Reads nvr Real variables; an unknown value reference gives fmi2Error.
///
/// # Safety
/// `vr` and `value` must point to nvr elements (or be anything when nvr = 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    const CALL: &str = "fmi2GetReal";
    with_instance(c, CALL, GET, |inst| {
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, nvr) }, unsafe { slice_mut(value, nvr) })
        else {
            return inst.error(CALL, "vr or value is NULL with nvr > 0");
        };
        for (o, &r) in out.iter_mut().zip(vrs) {
            match inst.get(r) {
                Ok(v) => *o = v,
                Err(e) => return inst.error(CALL, &e),
            }
        }
        FMI2_OK
    })
}

/// Sets nvr Real inputs or parameters (parameters only before step mode); the first
/// refusal (unknown reference, output, non-finite or negative gain) stops with fmi2Error.
///
/// # Safety
/// `vr` and `value` must point to nvr elements (or be anything when nvr = 0).
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    const CALL: &str = "fmi2SetReal";
    with_instance(c, CALL, SET, |inst| {
        let (Some(vrs), Some(vals)) = (unsafe { slice(vr, nvr) }, unsafe { slice(value, nvr) })
        else {
            return inst.error(CALL, "vr or value is NULL with nvr > 0");
        };
        for (&r, &v) in vrs.iter().zip(vals) {
            if let Err(e) = inst.set(r, v) {
                return inst.error(CALL, &e);
            }
        }
        FMI2_OK
    })
}

/// The shared body of the Integer, Boolean and String accessors: this FMU has no such
/// variables, so nvr = 0 is OK and any reference is unknown.
///
/// # Safety
/// `vr` must point to nvr elements (or be anything when nvr = 0).
unsafe fn no_variables(
    c: fmi2Component,
    call: &'static str,
    states: &[State],
    vr: *const fmi2ValueReference,
    nvr: usize,
    value_null: bool,
    ty: &str,
) -> fmi2Status {
    with_instance(c, call, states, |inst| {
        if nvr == 0 {
            return FMI2_OK;
        }
        match (unsafe { slice(vr, nvr) }, value_null) {
            (Some(v), false) => inst.error(
                call,
                &format!(
                    "unknown {ty} value reference {} (Exoskeleton has no {ty} variables)",
                    v[0]
                ),
            ),
            _ => inst.error(call, "vr or value is NULL with nvr > 0"),
        }
    })
}

/// No Integer variables: nvr = 0 is OK, any reference gives fmi2Error.
///
/// # Safety
/// As for fmi2GetReal.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    unsafe {
        no_variables(
            c,
            "fmi2GetInteger",
            GET,
            vr,
            nvr,
            value.is_null(),
            "Integer",
        )
    }
}

/// No Boolean variables: nvr = 0 is OK, any reference gives fmi2Error.
///
/// # Safety
/// As for fmi2GetReal.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    unsafe {
        no_variables(
            c,
            "fmi2GetBoolean",
            GET,
            vr,
            nvr,
            value.is_null(),
            "Boolean",
        )
    }
}

/// No String variables: nvr = 0 is OK, any reference gives fmi2Error.
///
/// # Safety
/// As for fmi2GetReal.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    unsafe { no_variables(c, "fmi2GetString", GET, vr, nvr, value.is_null(), "String") }
}

/// No Integer variables: nvr = 0 is OK, any reference gives fmi2Error.
///
/// # Safety
/// As for fmi2SetReal.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    unsafe {
        no_variables(
            c,
            "fmi2SetInteger",
            SET,
            vr,
            nvr,
            value.is_null(),
            "Integer",
        )
    }
}

/// No Boolean variables: nvr = 0 is OK, any reference gives fmi2Error.
///
/// # Safety
/// As for fmi2SetReal.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    unsafe {
        no_variables(
            c,
            "fmi2SetBoolean",
            SET,
            vr,
            nvr,
            value.is_null(),
            "Boolean",
        )
    }
}

/// No String variables: nvr = 0 is OK, any reference gives fmi2Error.
///
/// # Safety
/// As for fmi2SetReal.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    unsafe { no_variables(c, "fmi2SetString", SET, vr, nvr, value.is_null(), "String") }
}

/// Logs that `call` is not supported (`why`) and returns fmi2Error.
fn unsupported(c: fmi2Component, call: &'static str, why: &str) -> fmi2Status {
    with_instance(c, call, ANY, |inst| {
        inst.error(call, &format!("not supported by Exoskeleton ({why})"))
    })
}

/// Not supported (canGetAndSetFMUstate="false"): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    _FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsupported(c, "fmi2GetFMUstate", "canGetAndSetFMUstate=\"false\"")
}

/// Not supported (canGetAndSetFMUstate="false"): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, _FMUstate: fmi2FMUstate) -> fmi2Status {
    unsupported(c, "fmi2SetFMUstate", "canGetAndSetFMUstate=\"false\"")
}

/// Not supported (canGetAndSetFMUstate="false"): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    _FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsupported(c, "fmi2FreeFMUstate", "canGetAndSetFMUstate=\"false\"")
}

/// Not supported (canSerializeFMUstate="false"): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    _FMUstate: fmi2FMUstate,
    _size: *mut usize,
) -> fmi2Status {
    unsupported(
        c,
        "fmi2SerializedFMUstateSize",
        "canSerializeFMUstate=\"false\"",
    )
}

/// Not supported (canSerializeFMUstate="false"): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    _FMUstate: fmi2FMUstate,
    _serializedState: *mut fmi2Byte,
    _size: usize,
) -> fmi2Status {
    unsupported(c, "fmi2SerializeFMUstate", "canSerializeFMUstate=\"false\"")
}

/// Not supported (canSerializeFMUstate="false"): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    _serializedState: *const fmi2Byte,
    _size: usize,
    _FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    unsupported(
        c,
        "fmi2DeSerializeFMUstate",
        "canSerializeFMUstate=\"false\"",
    )
}

/// Not supported (providesDirectionalDerivative="false"): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _vUnknown_ref: *const fmi2ValueReference,
    _nUnknown: usize,
    _vKnown_ref: *const fmi2ValueReference,
    _nKnown: usize,
    _dvKnown: *const fmi2Real,
    _dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    unsupported(
        c,
        "fmi2GetDirectionalDerivative",
        "providesDirectionalDerivative=\"false\"",
    )
}

/// Not supported (canInterpolateInputs="false"): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    unsupported(
        c,
        "fmi2SetRealInputDerivatives",
        "canInterpolateInputs=\"false\": inputs are held over a step",
    )
}

/// Not supported (maxOutputDerivativeOrder="0"): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    unsupported(
        c,
        "fmi2GetRealOutputDerivatives",
        "maxOutputDerivativeOrder=\"0\"",
    )
}

/// Advances τ_m from currentCommunicationPoint (which must be the instance's time, to a
/// relative 1e-9) by communicationStepSize > 0 with the inputs held.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    const CALL: &str = "fmi2DoStep";
    with_instance(c, CALL, &[StepComplete], |inst| {
        let (t, h) = (currentCommunicationPoint, communicationStepSize);
        let now = inst.model.time;
        if !(h > 0.0 && h.is_finite()) {
            return inst.error(CALL, &format!("communicationStepSize {h} must be > 0"));
        }
        // NaN compares false: refused too
        let on_time = (t - now).abs() <= 1e-9 * now.abs().max(1.0);
        if !on_time {
            return inst.error(
                CALL,
                &format!("currentCommunicationPoint {t} is not the instance's time {now}"),
            );
        }
        if let Some(stop) = inst.stop_time {
            if t + h > stop + 1e-9 * stop.abs().max(1.0) {
                return inst.error(
                    CALL,
                    &format!("the step to {} goes beyond the stop time {stop}", t + h),
                );
            }
        }
        inst.model.time = t;
        inst.model.step(h);
        FMI2_OK
    })
}

/// Not supported (steps are synchronous): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsupported(c, "fmi2CancelStep", "steps are synchronous")
}

/// Not supported (canRunAsynchronuously="false"): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    unsupported(c, "fmi2GetStatus", "canRunAsynchronuously=\"false\"")
}

/// fmi2LastSuccessfulTime: the instance's time; other kinds give fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const CALL: &str = "fmi2GetRealStatus";
    with_instance(c, CALL, STATUS, |inst| {
        if s != LAST_SUCCESSFUL_TIME || value.is_null() {
            return inst.error(
                CALL,
                &format!(
                    "status kind {s} not supported (only fmi2LastSuccessfulTime) or value is NULL"
                ),
            );
        }
        // SAFETY: non-null and writable (caller contract)
        unsafe { *value = inst.model.time };
        FMI2_OK
    })
}

/// Not supported (no Integer status kinds): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    unsupported(c, "fmi2GetIntegerStatus", "no Integer status kinds")
}

/// fmi2Terminated: always false (the slave never ends the simulation); other kinds give
/// fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance; `value` NULL or writable.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const CALL: &str = "fmi2GetBooleanStatus";
    with_instance(c, CALL, STATUS, |inst| {
        if s != TERMINATED || value.is_null() {
            return inst.error(
                CALL,
                &format!("status kind {s} not supported (only fmi2Terminated) or value is NULL"),
            );
        }
        // SAFETY: non-null and writable (caller contract)
        unsafe { *value = FMI2_FALSE };
        FMI2_OK
    })
}

/// Not supported (canRunAsynchronuously="false"): logs and returns fmi2Error.
///
/// # Safety
/// `c` must be NULL or a live instance.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    unsupported(c, "fmi2GetStringStatus", "canRunAsynchronuously=\"false\"")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn equation_and_lag() {
        let mut m = Model {
            arm_angle: 1.0,
            arm_velocity: 0.5,
            motor_command: 2.0,
            ..Model::default()
        };
        let p = m.params;
        let want = p.stiffness * (p.reference_angle - 1.0) - p.damping * 0.5;
        assert!((m.interaction_torque() - want).abs() < 1e-12);
        m.step(p.motor_time_constant);
        assert!((m.motor_torque - 2.0 * (1.0 - (-1.0f64).exp())).abs() < 1e-12);
    }
}
