//! The 34 functions of FMI 2.0 Co-Simulation, exported with C linkage. Each is one call
//! into the panic boundary (`boundary.rs`) after the pointer checks of `ffi.rs`.
//! Ownership for the C caller: an `fmi2Component` from fmi2Instantiate is owned by this
//! library until fmi2FreeInstance; an `fmi2FMUstate` from fmi2GetFMUstate or
//! fmi2DeSerializeFMUstate until fmi2FreeFMUstate; strings returned stay valid for the life
//! of the library. Arrays passed in are only read (or written) during the call.
#![allow(non_snake_case)]

use super::boundary::{panic_text, with_instance};
use super::ffi::*;
use super::instance::{Core, FmiError, Instance};
use super::logger::{Category, Logger};
use super::model_description::guid;
use super::snapshot::{self, Snapshot, SNAPSHOT_MAGIC};
use super::state_machine::{Call, State};
use super::variables::{Tables, Type};
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The model identifier: the binary is `binaries/<platform>/Arm26.so`.
pub const MODEL_IDENTIFIER: &str = "Arm26";

/// Returns "default".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

/// Returns "2.0".
#[unsafe(no_mangle)]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

/// Switches all log categories (nCategories = 0) or the named ones on or off. Errors are always logged.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    with_instance(c, Call::SetDebugLogging, |inst| {
        let Some(cats) = (unsafe { slice(categories, nCategories) }) else {
            return inst.report(
                "fmi2SetDebugLogging",
                Err(FmiError::error("categories is NULL with nCategories > 0")),
            );
        };
        let mut names = Vec::with_capacity(cats.len());
        for &p in cats {
            match unsafe { c_str(p) } {
                Some(s) => names.push(s),
                None => {
                    return inst.report(
                        "fmi2SetDebugLogging",
                        Err(FmiError::error("a category is NULL or not UTF-8")),
                    )
                }
            }
        }
        let unknown = inst.logger.set_debug_logging(loggingOn != 0, &names);
        if unknown.is_empty() {
            FMI2_OK
        } else {
            inst.report(
                "fmi2SetDebugLogging",
                Err(FmiError::error(format!(
                    "unknown log categories {unknown:?}"
                ))),
            )
        }
    })
}

/// Creates an instance; NULL for a NULL callback struct or logger, a non-CS fmuType, a NULL name or a GUID other than this binary's. Free it with fmi2FreeInstance.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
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
    // without callbacks nothing can be reported
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-null, provided by the host for the duration of the call; copied here.
    let cb = unsafe { *functions };
    if cb.logger.is_none() {
        return std::ptr::null_mut();
    }
    silence_panic_messages();
    let name = unsafe { c_str(instanceName) };
    let logger = Logger::new(
        cb.logger,
        cb.componentEnvironment,
        name.unwrap_or("Arm26"),
        loggingOn != 0,
    );
    let result = catch_unwind(AssertUnwindSafe(|| -> Result<Box<Instance>, String> {
        let name = name.ok_or("instanceName is NULL or not UTF-8")?;
        if fmuType != FMI2_COSIMULATION {
            return Err(format!(
                "fmuType = {fmuType}: Arm26 is a Co-Simulation FMU (fmi2CoSimulation = 1)"
            ));
        }
        let g = unsafe { c_str(fmuGUID) }.ok_or("fmuGUID is NULL or not UTF-8")?;
        // first, so that the GUID (computed once per load) reuses the shared tables
        let tables = Tables::shared();
        if g != guid() {
            return Err(format!(
                "GUID {g} does not match this binary's {} (stale or foreign modelDescription.xml?)",
                guid()
            ));
        }
        let panic_hook = std::env::var_os("ARM26_FMU_TEST_PANIC").is_some();
        let inst = Instance::new(tables, logger.clone(), panic_hook);
        if inst.logger.calls_enabled() {
            inst.logger.log(
                FMI2_OK,
                Category::Calls,
                &format!("fmi2Instantiate: instance {name} created"),
            );
        }
        Ok(Box::new(inst))
    }));
    match result {
        Ok(Ok(inst)) => Box::into_raw(inst) as fmi2Component,
        Ok(Err(msg)) => {
            logger.log(
                FMI2_ERROR,
                Category::Error,
                &format!("fmi2Instantiate: {msg}"),
            );
            std::ptr::null_mut()
        }
        Err(p) => {
            logger.log(
                FMI2_FATAL,
                Category::Fatal,
                &format!(
                    "fmi2Instantiate: internal error (panic: {})",
                    panic_text(p.as_ref())
                ),
            );
            std::ptr::null_mut()
        }
    }
}

/// Panics are caught at the boundary and reported through the host's logger; the default
/// hook would also print them to stderr, which an FMU must not do. The hook belongs to this
/// library's copy of std, so the host's own panic handling is untouched.
fn silence_panic_messages() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| std::panic::set_hook(Box::new(|_| {})));
}

/// Frees an instance (NULL is ignored); the pointer is invalid afterwards.
///
/// FMU states are not owned by the instance that made them: any Arm26 instance can
/// restore, serialize or free them (fmi2SetFMUstate), so fmi2FreeInstance leaves the
/// states alone and they stay valid. Each must be freed once with fmi2FreeFMUstate (with
/// any live instance); a state the master never frees is the master's leak (the fuzzer
/// frees every state it holds before its last instance, and valgrind finds no definite
/// leak).
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: c came from fmi2Instantiate (Box::into_raw) and is freed exactly once
        let inst = unsafe { &mut *(c as *mut Instance) };
        if inst.magic != super::instance::MAGIC {
            return;
        }
        inst.magic = 0;
        drop(unsafe { Box::from_raw(c as *mut Instance) });
    }));
}

/// Sets the tolerance (if defined), start time and stop time (if defined).
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    toleranceDefined: fmi2Boolean,
    tolerance: fmi2Real,
    startTime: fmi2Real,
    stopTimeDefined: fmi2Boolean,
    stopTime: fmi2Real,
) -> fmi2Status {
    with_instance(c, Call::SetupExperiment, |inst| {
        let r = inst.setup_experiment(
            (toleranceDefined != 0).then_some(tolerance),
            startTime,
            (stopTimeDefined != 0).then_some(stopTime),
        );
        inst.report("fmi2SetupExperiment", r)
    })
}

/// Enters initialization mode.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, Call::EnterInitializationMode, |inst| {
        inst.core.state = State::InitializationMode;
        FMI2_OK
    })
}

/// Computes the initial state (static fibre lengths for the current stimulations) and enters step mode.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    with_instance(c, Call::ExitInitializationMode, |inst| {
        let r = inst.exit_initialization();
        inst.report("fmi2ExitInitializationMode", r)
    })
}

/// Ends the simulation; outputs stay readable.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    with_instance(c, Call::Terminate, |inst| {
        inst.core.state = State::Terminated;
        FMI2_OK
    })
}

/// Returns the instance to the state just after fmi2Instantiate (start values, time 0).
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    with_instance(c, Call::Reset, |inst| {
        let core = Core::new(&inst.tables);
        inst.set_core(core);
        inst.logger.reset();
        FMI2_OK
    })
}

/// Shared body of fmi2GetReal and fmi2GetBoolean.
fn get_values<T: Copy>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    ty: Type,
    conv: fn(f64) -> T,
    name: &'static str,
) -> fmi2Status {
    with_instance(c, Call::Get, |inst| {
        let (Some(vrs), Some(out)) = (unsafe { slice(vr, nvr) }, unsafe { slice_mut(value, nvr) })
        else {
            return inst.report(
                name,
                Err(FmiError::error("vr or value is NULL with nvr > 0")),
            );
        };
        for (k, &r) in vrs.iter().enumerate() {
            match inst.get(r, ty) {
                Ok(v) => out[k] = conv(v),
                Err(e) => return inst.report(name, Err(e)),
            }
        }
        FMI2_OK
    })
}

/// Shared body of fmi2SetReal and fmi2SetBoolean: all values are checked and taken one by
/// one; the first refusal stops and is reported (the values before it are taken).
fn set_values<T: Copy>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const T,
    ty: Type,
    conv: fn(T) -> f64,
    name: &'static str,
) -> fmi2Status {
    with_instance(c, Call::Set, |inst| {
        let (Some(vrs), Some(vals)) = (unsafe { slice(vr, nvr) }, unsafe { slice(value, nvr) })
        else {
            return inst.report(
                name,
                Err(FmiError::error("vr or value is NULL with nvr > 0")),
            );
        };
        let mut status = FMI2_OK;
        for (&r, &v) in vrs.iter().zip(vals) {
            match inst.set(r, ty, conv(v)) {
                Ok(s) => status = status.max(s),
                Err(e) => return inst.report(name, Err(e)),
            }
        }
        status
    })
}

/// Reads nvr Real variables into value.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    get_values(c, vr, nvr, value, Type::Real, |v| v, "fmi2GetReal")
}

/// Reads nvr Boolean variables into value.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    get_values(
        c,
        vr,
        nvr,
        value,
        Type::Boolean,
        |v| fmi2Boolean::from(v != 0.0),
        "fmi2GetBoolean",
    )
}

/// Arm26 has no Integer variables: nvr = 0 gives OK, anything else fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    no_variables_of_type(
        c,
        Call::Get,
        vr,
        nvr,
        value.is_null(),
        "fmi2GetInteger",
        "Integer",
    )
}

/// Arm26 has no String variables: nvr = 0 gives OK, anything else fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    no_variables_of_type(
        c,
        Call::Get,
        vr,
        nvr,
        value.is_null(),
        "fmi2GetString",
        "String",
    )
}

/// Sets nvr Real parameters or inputs; NaN/Inf and out-of-range values are refused (stimulations are clamped to [0, 1] with a warning).
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    set_values(c, vr, nvr, value, Type::Real, |v| v, "fmi2SetReal")
}

/// Sets nvr Boolean parameters.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    set_values(
        c,
        vr,
        nvr,
        value,
        Type::Boolean,
        |v| f64::from(u8::from(v != 0)),
        "fmi2SetBoolean",
    )
}

/// Arm26 has no Integer variables: nvr = 0 gives OK, anything else fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    no_variables_of_type(
        c,
        Call::Set,
        vr,
        nvr,
        value.is_null(),
        "fmi2SetInteger",
        "Integer",
    )
}

/// Arm26 has no String variables: nvr = 0 gives OK, anything else fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    no_variables_of_type(
        c,
        Call::Set,
        vr,
        nvr,
        value.is_null(),
        "fmi2SetString",
        "String",
    )
}

/// Arm26 has no Integer or String variables: nvr = 0 is OK, any reference is unknown.
fn no_variables_of_type(
    c: fmi2Component,
    call: Call,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value_null: bool,
    name: &'static str,
    ty: &str,
) -> fmi2Status {
    with_instance(c, call, |inst| {
        if nvr == 0 {
            return FMI2_OK;
        }
        let first = unsafe { slice(vr, nvr) }.and_then(|v| v.first().copied());
        let msg = match (first, value_null) {
            (Some(r), false) => {
                format!("unknown {ty} value reference {r} (Arm26 has no {ty} variables)")
            }
            _ => "vr or value is NULL with nvr > 0".to_owned(),
        };
        inst.report(name, Err(FmiError::error(msg)))
    })
}

/// Saves the complete instance state into *FMUstate (allocating it when *FMUstate is NULL); free it with fmi2FreeFMUstate.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, Call::FmuState, |inst| {
        if FMUstate.is_null() {
            return inst.report("fmi2GetFMUstate", Err(FmiError::error("FMUstate is NULL")));
        }
        let core = inst.core.clone();
        // SAFETY: FMUstate points to a writable pointer (checked non-null); a non-null
        // *FMUstate is a snapshot of ours to be overwritten (FMI 2.0 §2.1.8)
        let existing = unsafe { *FMUstate } as *mut Snapshot;
        if !existing.is_null() && unsafe { (*existing).magic } == SNAPSHOT_MAGIC {
            unsafe { (*existing).core = core };
        } else {
            let snap = Box::new(Snapshot {
                magic: SNAPSHOT_MAGIC,
                core,
            });
            unsafe { *FMUstate = Box::into_raw(snap) as fmi2FMUstate };
        }
        FMI2_OK
    })
}

/// The snapshot behind an FMU state pointer, if it is one of ours.
fn snapshot<'a>(p: fmi2FMUstate) -> Option<&'a mut Snapshot> {
    if p.is_null() {
        return None;
    }
    // SAFETY: a non-null FMU state was returned by this library and not yet freed; the
    // magic guards mistakes
    let s = unsafe { &mut *(p as *mut Snapshot) };
    (s.magic == SNAPSHOT_MAGIC).then_some(s)
}

/// Restores a state saved by fmi2GetFMUstate or fmi2DeSerializeFMUstate (of any Arm26 instance).
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, FMUstate: fmi2FMUstate) -> fmi2Status {
    with_instance(c, Call::FmuState, |inst| match snapshot(FMUstate) {
        Some(s) => {
            let core = s.core.clone();
            inst.set_core(core);
            FMI2_OK
        }
        None => inst.report(
            "fmi2SetFMUstate",
            Err(FmiError::error(
                "FMUstate is NULL or not an Arm26 FMU state",
            )),
        ),
    })
}

/// Frees *FMUstate and sets it to NULL.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, Call::FmuState, |inst| {
        if FMUstate.is_null() {
            return FMI2_OK;
        }
        let p = unsafe { *FMUstate };
        if p.is_null() {
            return FMI2_OK;
        }
        match snapshot(p) {
            Some(s) => {
                s.magic = 0;
                drop(unsafe { Box::from_raw(p as *mut Snapshot) });
                unsafe { *FMUstate = std::ptr::null_mut() };
                FMI2_OK
            }
            None => inst.report(
                "fmi2FreeFMUstate",
                Err(FmiError::error("not an Arm26 FMU state")),
            ),
        }
    })
}

/// The number of bytes fmi2SerializeFMUstate needs.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    with_instance(c, Call::FmuState, |inst| {
        match (snapshot(FMUstate), size.is_null()) {
            (Some(s), false) => {
                unsafe { *size = snapshot::serialize(&s.core, &inst.tables).len() };
                FMI2_OK
            }
            _ => inst.report(
                "fmi2SerializedFMUstateSize",
                Err(FmiError::error(
                    "FMUstate is not an Arm26 FMU state, or size is NULL",
                )),
            ),
        }
    })
}

/// Writes the state as bytes (magic, version, length, checksum); size must be exactly fmi2SerializedFMUstateSize.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    with_instance(c, Call::FmuState, |inst| {
        let Some(s) = snapshot(FMUstate) else {
            return inst.report(
                "fmi2SerializeFMUstate",
                Err(FmiError::error("FMUstate is not an Arm26 FMU state")),
            );
        };
        let bytes = snapshot::serialize(&s.core, &inst.tables);
        if bytes.len() != size {
            return inst.report(
                "fmi2SerializeFMUstate",
                Err(FmiError::error(format!(
                    "buffer size {size}, the state needs {} bytes (fmi2SerializedFMUstateSize)",
                    bytes.len()
                ))),
            );
        }
        let Some(out) = (unsafe { slice_mut(serializedState as *mut u8, size) }) else {
            return inst.report(
                "fmi2SerializeFMUstate",
                Err(FmiError::error("serializedState is NULL")),
            );
        };
        out.copy_from_slice(&bytes);
        FMI2_OK
    })
}

/// Reads bytes written by fmi2SerializeFMUstate into a new (or the given) FMU state; corrupt buffers give fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    with_instance(c, Call::FmuState, |inst| {
        let (Some(bytes), false) = (
            unsafe { slice(serializedState as *const u8, size) },
            FMUstate.is_null(),
        ) else {
            return inst.report(
                "fmi2DeSerializeFMUstate",
                Err(FmiError::error("serializedState or FMUstate is NULL")),
            );
        };
        match snapshot::deserialize(bytes, &inst.tables) {
            Ok(core) => {
                let existing = unsafe { *FMUstate };
                match snapshot(existing) {
                    Some(s) => s.core = core,
                    None => unsafe {
                        *FMUstate = Box::into_raw(Box::new(Snapshot {
                            magic: SNAPSHOT_MAGIC,
                            core,
                        })) as fmi2FMUstate
                    },
                }
                FMI2_OK
            }
            Err(e) => inst.report("fmi2DeSerializeFMUstate", Err(e)),
        }
    })
}

/// A capability Arm26 does not declare: log and refuse.
///
/// The status queries (fmi2GetStatus, fmi2Get{Real,Integer,Boolean,String}Status) use it
/// for every kind they cannot answer. This is a deliberate deviation from FMI 2.0
/// §4.2.3 ("If a status is required which cannot be retrieved by the slave it returns
/// fmi2Discard"; §2.1.3 lists fmiGetXXXStatus among the functions that may return
/// fmi2Discard) in favour of the project checklist (`shared/spec/fmi2-checklist.md` §1:
/// "Functions for unsupported capabilities (... asynchronous status) must exist, log a
/// message, and return fmi2Error"), which is what the Reference FMUs and most exporters do
/// too: a master that asks a synchronous FMU for an asynchronous status has a bug worth an
/// error. fmi2LastSuccessfulTime (fmi2GetRealStatus) and fmi2Terminated
/// (fmi2GetBooleanStatus) are answered. `tests/fuzz/oracle.rs` counts it as the one
/// deliberate `Deviation`.
fn unsupported(c: fmi2Component, call: Call, what: &str) -> fmi2Status {
    let text = format!("{} is not supported by Arm26 ({what})", call.name());
    with_instance(c, call, |inst| {
        inst.report(call.name(), Err(FmiError::error(text)))
    })
}

/// Not supported: logs and returns fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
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
        Call::DirectionalDerivative,
        "providesDirectionalDerivative=\"false\"",
    )
}

/// Not supported (inputs are held over a step): logs and returns fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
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
        Call::SetInputDerivatives,
        "canInterpolateInputs=\"false\": inputs are held constant over a step",
    )
}

/// Not supported: logs and returns fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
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
        Call::GetOutputDerivatives,
        "maxOutputDerivativeOrder=\"0\"",
    )
}

/// Advances from currentCommunicationPoint (which must equal the instance's time to a relative 1e-9) by communicationStepSize > 0 with the inputs held; on an integrator failure returns fmi2Error and keeps the state before the step.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Call::DoStep, |inst| {
        let r = inst.do_step(currentCommunicationPoint, communicationStepSize);
        inst.report("fmi2DoStep", r)
    })
}

/// Not supported (steps are synchronous): logs and returns fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    unsupported(
        c,
        Call::CancelStep,
        "steps are synchronous, there is never one to cancel",
    )
}

/// Not supported (no asynchronous steps): logs and returns fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    unsupported(
        c,
        Call::GetStatus,
        "canRunAsynchronuously=\"false\": fmi2DoStep never returns fmi2Pending",
    )
}

/// fmi2LastSuccessfulTime: the instance's time; other kinds fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    with_instance(c, Call::GetStatus, |inst| {
        // fmi2LastSuccessfulTime = 2
        if s != 2 || value.is_null() {
            return inst.report("fmi2GetRealStatus", Err(FmiError::error(format!("status kind {s} is not supported or value is NULL (only fmi2LastSuccessfulTime)"))));
        }
        unsafe { *value = inst.core.time() };
        FMI2_OK
    })
}

/// Not supported: logs and returns fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    unsupported(c, Call::GetStatus, "no integer status kinds")
}

/// fmi2Terminated: always false; other kinds fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    with_instance(c, Call::GetStatus, |inst| {
        // fmi2Terminated = 3: the slave never asks to end the simulation
        if s != 3 || value.is_null() {
            return inst.report(
                "fmi2GetBooleanStatus",
                Err(FmiError::error(format!(
                    "status kind {s} is not supported or value is NULL (only fmi2Terminated)"
                ))),
            );
        }
        unsafe { *value = FMI2_FALSE };
        FMI2_OK
    })
}

/// Not supported (no asynchronous steps): logs and returns fmi2Error.
///
/// # Safety
/// Pointers must be NULL or valid as the FMI 2.0 standard describes for this function.
#[unsafe(no_mangle)]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    unsupported(
        c,
        Call::GetStatus,
        "canRunAsynchronuously=\"false\": no pending status text",
    )
}
