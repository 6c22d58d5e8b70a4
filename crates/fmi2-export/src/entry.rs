//! The bodies of the 34 functions, generic over the [`Slave`]. [`export_fmi2!`] exports
//! each as the C function of the same FMI name; each is one call into the panic boundary
//! (`boundary.rs`) after the pointer checks of `ffi.rs`.
//!
//! Ownership for the C caller: an `fmi2Component` from fmi2Instantiate is owned by the
//! library until fmi2FreeInstance; an `fmi2FMUstate` from fmi2GetFMUstate or
//! fmi2DeSerializeFMUstate until fmi2FreeFMUstate (any instance of the same library may
//! restore, serialize or free it, and fmi2FreeInstance leaves it valid); strings returned
//! stay valid for the life of the library. Arrays passed in are only read (or written)
//! during the call.
//!
//! String variables are the slave's ([`Slave::get_string`], [`Slave::set_string`]; the
//! defaults refuse every value reference, as for Integer and Boolean).
//!
//! Capabilities this crate does not offer (directional derivatives, input and output
//! derivatives, asynchronous steps) exist, log a message and return
//! fmi2Error. This departs from FMI 2.0 §4.2.3, which lets a status query that cannot be
//! answered return fmi2Discard, in favour of what the Reference FMUs do: a master that asks
//! a synchronous FMU for an asynchronous status has a bug worth an error.
//! fmi2LastSuccessfulTime (fmi2GetRealStatus) and fmi2Terminated (fmi2GetBooleanStatus) are
//! answered.
//!
//! [`export_fmi2!`]: crate::export_fmi2

use crate::boundary::{
    panic_text, silence_panic_messages, with_instance, Instance, Snapshot, INSTANCE_MAGIC,
    SNAPSHOT_MAGIC,
};
use crate::ffi::*;
use crate::framing;
use crate::logger::{Category, Logger};
use crate::slave::{FmiError, FmiResult, Slave};
use crate::state_machine::{Call, State};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Returns "default".
pub fn get_types_platform<S: Slave>() -> *const c_char {
    c"default".as_ptr()
}

/// Returns "2.0".
pub fn get_version<S: Slave>() -> *const c_char {
    c"2.0".as_ptr()
}

/// Switches all log categories (nCategories = 0) or the named ones on or off. Messages with
/// a non-OK status are always sent.
///
/// # Safety
/// FMI 2.0 contract of fmi2SetDebugLogging.
pub unsafe fn set_debug_logging<S: Slave>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const NAME: &str = "fmi2SetDebugLogging";
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::SetDebugLogging, |inst| {
            // SAFETY: `categories` holds `n` pointers (the host's contract)
            let Some(cats) = slice(categories, n) else {
                return inst.refuse(NAME, "categories is NULL with nCategories > 0");
            };
            let mut names = Vec::with_capacity(cats.len());
            for &p in cats {
                // SAFETY: each is a zero-terminated string (the host's contract)
                match c_str(p) {
                    Some(s) => names.push(s),
                    None => return inst.refuse(NAME, "a category is NULL or not UTF-8"),
                }
            }
            let unknown = inst.logger.set_debug_logging(logging_on != 0, &names);
            if unknown.is_empty() {
                FMI2_OK
            } else {
                inst.refuse(NAME, &format!("unknown log categories {unknown:?}"))
            }
        })
    }
}

/// Creates an instance; NULL for a NULL callback struct or logger, a non-CS fmuType, a NULL
/// name or a GUID other than this binary's. Free it with fmi2FreeInstance.
///
/// # Safety
/// FMI 2.0 contract of fmi2Instantiate.
pub unsafe fn instantiate<S: Slave>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    // without callbacks nothing can be reported
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: non-null, provided by the host for the duration of the call; copied here
    let cb = unsafe { *functions };
    if cb.logger.is_none() {
        return std::ptr::null_mut();
    }
    silence_panic_messages();
    // SAFETY: zero-terminated strings or NULL (the host's contract)
    let (name, guid, resources) =
        unsafe { (c_str(instance_name), c_str(guid), c_str(resource_location)) };
    let logger = Logger::new(
        cb.logger,
        cb.componentEnvironment,
        name.unwrap_or(S::MODEL_IDENTIFIER),
        logging_on != 0,
    );
    let result = catch_unwind(AssertUnwindSafe(|| -> Result<S, String> {
        let name = name.ok_or("instanceName is NULL or not UTF-8")?;
        if fmu_type != FMI2_COSIMULATION {
            return Err(format!(
                "fmuType = {fmu_type}: {} is a Co-Simulation FMU (fmi2CoSimulation = 1)",
                S::MODEL_IDENTIFIER
            ));
        }
        let g = guid.ok_or("fmuGUID is NULL or not UTF-8")?;
        if g != S::guid() {
            return Err(format!(
                "GUID {g} does not match this binary's {} (stale or foreign modelDescription.xml?)",
                S::guid()
            ));
        }
        S::instantiate(name, resources)
    }));
    match result {
        Ok(Ok(slave)) => {
            if logger.calls_enabled() {
                logger.log(
                    FMI2_OK,
                    Category::Calls,
                    &format!("fmi2Instantiate: instance {} created", name.unwrap_or("")),
                );
            }
            let inst = Box::new(Instance {
                magic: INSTANCE_MAGIC,
                logger,
                state: State::Instantiated,
                slave,
            });
            Box::into_raw(inst) as fmi2Component
        }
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

/// Frees an instance (NULL is ignored); the pointer is invalid afterwards. FMU states are
/// not owned by the instance that made them and stay valid.
///
/// # Safety
/// FMI 2.0 contract of fmi2FreeInstance.
pub unsafe fn free_instance<S: Slave>(c: fmi2Component) {
    // SAFETY: forwarded contract
    let Some(inst) = (unsafe { crate::boundary::instance::<S>(c) }) else {
        return;
    };
    inst.magic = 0;
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: c came from fmi2Instantiate (Box::into_raw) and is freed exactly once
        // (its magic is cleared above)
        drop(unsafe { Box::from_raw(c as *mut Instance<S>) });
    }));
}

/// Sets the tolerance (if defined), start time and stop time (if defined).
///
/// # Safety
/// FMI 2.0 contract of fmi2SetupExperiment.
pub unsafe fn setup_experiment<S: Slave>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::SetupExperiment, |inst| {
            let r = inst.call(|s, cx| {
                s.setup_experiment(
                    cx,
                    (tolerance_defined != 0).then_some(tolerance),
                    start,
                    (stop_defined != 0).then_some(stop),
                )
            });
            inst.report("fmi2SetupExperiment", r)
        })
    }
}

/// Runs a slave method that may change the FMI state to `next` on success.
fn transition<S: Slave>(
    inst: &mut Instance<S>,
    name: &str,
    next: State,
    f: impl FnOnce(&mut S, &crate::slave::Context) -> FmiResult,
) -> fmi2Status {
    let r = inst.call(f);
    if r.is_ok() {
        inst.state = next;
    }
    inst.report(name, r)
}

/// Enters initialization mode.
///
/// # Safety
/// FMI 2.0 contract of fmi2EnterInitializationMode.
pub unsafe fn enter_initialization_mode<S: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::EnterInitializationMode, |inst| {
            transition(
                inst,
                "fmi2EnterInitializationMode",
                State::InitializationMode,
                |s, cx| s.enter_initialization_mode(cx),
            )
        })
    }
}

/// Computes the initial state and enters step mode.
///
/// # Safety
/// FMI 2.0 contract of fmi2ExitInitializationMode.
pub unsafe fn exit_initialization_mode<S: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::ExitInitializationMode, |inst| {
            transition(
                inst,
                "fmi2ExitInitializationMode",
                State::StepComplete,
                |s, cx| s.exit_initialization_mode(cx),
            )
        })
    }
}

/// Ends the simulation; outputs stay readable.
///
/// # Safety
/// FMI 2.0 contract of fmi2Terminate.
pub unsafe fn terminate<S: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::Terminate, |inst| {
            transition(inst, "fmi2Terminate", State::Terminated, |s, cx| {
                s.terminate(cx)
            })
        })
    }
}

/// Returns the instance to the state just after fmi2Instantiate.
///
/// # Safety
/// FMI 2.0 contract of fmi2Reset.
pub unsafe fn reset<S: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::Reset, |inst| {
            inst.slave.reset();
            inst.logger.reset();
            inst.state = State::Instantiated;
            FMI2_OK
        })
    }
}

/// The body of the eight getters and setters: `nvr` values, one by one; the first refusal
/// stops and is reported (the values before it are taken).
///
/// # Safety
/// `vr` and `value` hold `nvr` elements (or `nvr` is 0).
unsafe fn values<S: Slave, T: Copy>(
    c: fmi2Component,
    call: Call,
    name: &'static str,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    mut each: impl FnMut(&mut S, &crate::slave::Context, u32, &mut T) -> FmiResult,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, call, |inst| {
            // SAFETY: `vr` and `value` hold `nvr` elements (the host's contract)
            let (Some(vrs), Some(vals)) = (slice(vr, nvr), slice_mut(value, nvr)) else {
                return inst.refuse(name, "vr or value is NULL with nvr > 0");
            };
            let mut status = FMI2_OK;
            for (&r, v) in vrs.iter().zip(vals.iter_mut()) {
                match inst.call(|s, cx| each(s, cx, r, v)) {
                    Ok(st) => status = status.max(st),
                    Err(e) => return inst.report(name, Err(e)),
                }
            }
            status
        })
    }
}

/// Reads nvr Real variables into value.
///
/// # Safety
/// FMI 2.0 contract of fmi2GetReal.
pub unsafe fn get_real<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        values::<S, _>(
            c,
            Call::Get,
            "fmi2GetReal",
            vr,
            nvr,
            value,
            |s, cx, r, v| {
                *v = s.get_real(cx, r)?;
                Ok(FMI2_OK)
            },
        )
    }
}

/// Reads nvr Integer variables into value.
///
/// # Safety
/// FMI 2.0 contract of fmi2GetInteger.
pub unsafe fn get_integer<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        values::<S, _>(
            c,
            Call::Get,
            "fmi2GetInteger",
            vr,
            nvr,
            value,
            |s, cx, r, v| {
                *v = s.get_integer(cx, r)?;
                Ok(FMI2_OK)
            },
        )
    }
}

/// Reads nvr Boolean variables into value.
///
/// # Safety
/// FMI 2.0 contract of fmi2GetBoolean.
pub unsafe fn get_boolean<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        values::<S, _>(
            c,
            Call::Get,
            "fmi2GetBoolean",
            vr,
            nvr,
            value,
            |s, cx, r, v| {
                *v = fmi2Boolean::from(s.get_boolean(cx, r)?);
                Ok(FMI2_OK)
            },
        )
    }
}

/// Reads nvr String variables into value ([`Slave::get_string`]; a slave without String
/// variables gives OK for nvr = 0, fmi2Error otherwise). Each pointer written is the
/// slave's own text, valid until the next call on the instance (FMI 2.0 §2.1.7).
///
/// # Safety
/// FMI 2.0 contract of fmi2GetString.
pub unsafe fn get_string<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        values::<S, _>(
            c,
            Call::Get,
            "fmi2GetString",
            vr,
            nvr,
            value,
            |s, cx, r, v| {
                *v = s.get_string(cx, r)?.as_ptr();
                Ok(FMI2_OK)
            },
        )
    }
}

/// Sets nvr Real parameters or inputs.
///
/// # Safety
/// FMI 2.0 contract of fmi2SetReal.
pub unsafe fn set_real<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract; the values are only read
    unsafe {
        values::<S, _>(
            c,
            Call::Set,
            "fmi2SetReal",
            vr,
            nvr,
            value.cast_mut(),
            |s, cx, r, v| s.set_real(cx, r, *v),
        )
    }
}

/// Sets nvr Integer parameters or inputs.
///
/// # Safety
/// FMI 2.0 contract of fmi2SetInteger.
pub unsafe fn set_integer<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract; the values are only read
    unsafe {
        values::<S, _>(
            c,
            Call::Set,
            "fmi2SetInteger",
            vr,
            nvr,
            value.cast_mut(),
            |s, cx, r, v| s.set_integer(cx, r, *v),
        )
    }
}

/// Sets nvr Boolean parameters or inputs.
///
/// # Safety
/// FMI 2.0 contract of fmi2SetBoolean.
pub unsafe fn set_boolean<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract; the values are only read
    unsafe {
        values::<S, _>(
            c,
            Call::Set,
            "fmi2SetBoolean",
            vr,
            nvr,
            value.cast_mut(),
            |s, cx, r, v| s.set_boolean(cx, r, *v != 0),
        )
    }
}

/// Sets nvr String parameters or inputs ([`Slave::set_string`], which sees a NULL or
/// non-UTF-8 value as `None`; a slave without String variables gives OK for nvr = 0,
/// fmi2Error otherwise).
///
/// # Safety
/// FMI 2.0 contract of fmi2SetString.
pub unsafe fn set_string<S: Slave>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract; the values are only read
    unsafe {
        values::<S, _>(
            c,
            Call::Set,
            "fmi2SetString",
            vr,
            nvr,
            value.cast_mut(),
            // SAFETY: each value is NULL or a zero-terminated string valid for the call
            // (the host's contract), read here only, during the call
            |s, cx, r, v| s.set_string(cx, r, c_str(*v)),
        )
    }
}

/// The snapshot behind an FMU state pointer, if it is a live one of ours.
///
/// # Safety
/// `p` is null or an FMU state this library returned and has not freed.
unsafe fn snapshot<'a, S: Slave>(p: fmi2FMUstate) -> Option<&'a mut Snapshot<S>> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-null, and by the caller's contract a snapshot of this library
    let s = unsafe { &mut *(p as *mut Snapshot<S>) };
    (s.magic == SNAPSHOT_MAGIC).then_some(s)
}

/// Stores `state` and `saved` into `*out`: into the snapshot there if it is one of ours,
/// else into a new one.
///
/// # Safety
/// `out` is a valid, writable pointer; `*out` is null or an FMU state of this library.
unsafe fn store<S: Slave>(out: *mut fmi2FMUstate, state: State, saved: S::Saved) {
    // SAFETY: the caller's contract
    match unsafe { snapshot::<S>(*out) } {
        Some(s) => {
            s.state = state;
            s.saved = saved;
        }
        None => {
            let snap = Box::new(Snapshot::<S> {
                magic: SNAPSHOT_MAGIC,
                state,
                saved,
            });
            // SAFETY: `out` is valid and writable (the caller's contract)
            unsafe { *out = Box::into_raw(snap) as fmi2FMUstate };
        }
    }
}

/// Saves the complete instance state into *FMUstate (allocating it when *FMUstate is
/// NULL); free it with fmi2FreeFMUstate.
///
/// # Safety
/// FMI 2.0 contract of fmi2GetFMUstate.
pub unsafe fn get_fmu_state<S: Slave>(c: fmi2Component, out: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::FmuState, |inst| {
            if out.is_null() {
                return inst.refuse("fmi2GetFMUstate", "FMUstate is NULL");
            }
            // SAFETY: `out` is non-null and points to NULL or one of our states (FMI 2.0
            // §2.1.8: a non-NULL *FMUstate is overwritten)
            store::<S>(out, inst.state, inst.slave.save());
            FMI2_OK
        })
    }
}

/// Restores a state saved by fmi2GetFMUstate or fmi2DeSerializeFMUstate (of any instance
/// of this library).
///
/// # Safety
/// FMI 2.0 contract of fmi2SetFMUstate.
pub unsafe fn set_fmu_state<S: Slave>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::FmuState, |inst| match snapshot::<S>(state) {
            Some(s) => {
                inst.slave.restore(&s.saved);
                inst.state = s.state;
                FMI2_OK
            }
            None => inst.refuse(
                "fmi2SetFMUstate",
                &format!(
                    "FMUstate is NULL or not a {} FMU state",
                    S::MODEL_IDENTIFIER
                ),
            ),
        })
    }
}

/// Frees *FMUstate and sets it to NULL.
///
/// # Safety
/// FMI 2.0 contract of fmi2FreeFMUstate.
pub unsafe fn free_fmu_state<S: Slave>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::FmuState, |inst| {
            if state.is_null() || (*state).is_null() {
                return FMI2_OK;
            }
            match snapshot::<S>(*state) {
                Some(s) => {
                    s.magic = 0;
                    // SAFETY: one of our snapshots (Box::into_raw), freed exactly once
                    drop(Box::from_raw(*state as *mut Snapshot<S>));
                    *state = std::ptr::null_mut();
                    FMI2_OK
                }
                None => inst.refuse(
                    "fmi2FreeFMUstate",
                    &format!("not a {} FMU state", S::MODEL_IDENTIFIER),
                ),
            }
        })
    }
}

/// The framed bytes of a snapshot.
fn serialized<S: Slave>(s: &Snapshot<S>) -> Vec<u8> {
    let mut payload = Vec::new();
    S::serialize(&s.saved, &mut payload);
    framing::frame(&S::STATE_MAGIC, S::STATE_VERSION, s.state, &payload)
}

/// The number of bytes fmi2SerializeFMUstate needs.
///
/// # Safety
/// FMI 2.0 contract of fmi2SerializedFMUstateSize.
pub unsafe fn serialized_fmu_state_size<S: Slave>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::FmuState, |inst| {
            match (snapshot::<S>(state), size.is_null()) {
                (Some(s), false) => {
                    *size = serialized(s).len();
                    FMI2_OK
                }
                _ => inst.refuse(
                    "fmi2SerializedFMUstateSize",
                    &format!(
                        "FMUstate is not a {} FMU state, or size is NULL",
                        S::MODEL_IDENTIFIER
                    ),
                ),
            }
        })
    }
}

/// Writes the state as bytes (magic, version, length, state, payload, checksum); size must
/// be exactly fmi2SerializedFMUstateSize.
///
/// # Safety
/// FMI 2.0 contract of fmi2SerializeFMUstate.
pub unsafe fn serialize_fmu_state<S: Slave>(
    c: fmi2Component,
    state: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const NAME: &str = "fmi2SerializeFMUstate";
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::FmuState, |inst| {
            let Some(s) = snapshot::<S>(state) else {
                return inst.refuse(
                    NAME,
                    &format!("FMUstate is not a {} FMU state", S::MODEL_IDENTIFIER),
                );
            };
            let bytes = serialized(s);
            if bytes.len() != size {
                return inst.refuse(
                    NAME,
                    &format!(
                        "buffer size {size}, the state needs {} bytes (fmi2SerializedFMUstateSize)",
                        bytes.len()
                    ),
                );
            }
            // SAFETY: `out` holds `size` writable bytes (the host's contract)
            let Some(buf) = slice_mut(out as *mut u8, size) else {
                return inst.refuse(NAME, "serializedState is NULL");
            };
            buf.copy_from_slice(&bytes);
            FMI2_OK
        })
    }
}

/// Reads bytes written by fmi2SerializeFMUstate into a new (or the given) FMU state;
/// corrupt buffers give fmi2Error.
///
/// # Safety
/// FMI 2.0 contract of fmi2DeSerializeFMUstate.
pub unsafe fn deserialize_fmu_state<S: Slave>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    out: *mut fmi2FMUstate,
) -> fmi2Status {
    const NAME: &str = "fmi2DeSerializeFMUstate";
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::FmuState, |inst| {
            // SAFETY: `bytes` holds `size` bytes (the host's contract)
            let (Some(buf), false) = (slice(bytes as *const u8, size), out.is_null()) else {
                return inst.refuse(NAME, "serializedState or FMUstate is NULL");
            };
            let parsed = framing::unframe(&S::STATE_MAGIC, S::STATE_VERSION, buf)
                .map_err(FmiError::error)
                .and_then(|(state, payload)| Ok((state, inst.slave.deserialize(payload, state)?)));
            match parsed {
                Ok((state, saved)) => {
                    // SAFETY: `out` is non-null and points to NULL or one of our states
                    store::<S>(out, state, saved);
                    FMI2_OK
                }
                Err(e) => inst.report(
                    NAME,
                    Err(FmiError::error(format!(
                        "serialized FMU state rejected: {}",
                        e.message
                    ))),
                ),
            }
        })
    }
}

/// A capability this crate does not offer: log and refuse.
///
/// # Safety
/// As [`with_instance`].
unsafe fn unsupported<S: Slave>(c: fmi2Component, call: Call, what: &str) -> fmi2Status {
    let text = format!(
        "{} is not supported by {} ({what})",
        call.name(),
        S::MODEL_IDENTIFIER
    );
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, call, |inst| {
            inst.report(call.name(), Err(FmiError::error(text)))
        })
    }
}

/// Not supported: logs and returns fmi2Error.
///
/// # Safety
/// FMI 2.0 contract of fmi2GetDirectionalDerivative.
pub unsafe fn get_directional_derivative<S: Slave>(
    c: fmi2Component,
    _unknowns: *const fmi2ValueReference,
    _n_unknown: usize,
    _knowns: *const fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const fmi2Real,
    _dv_unknown: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        unsupported::<S>(
            c,
            Call::DirectionalDerivative,
            "providesDirectionalDerivative=\"false\"",
        )
    }
}

/// Not supported (inputs are held over a step): logs and returns fmi2Error.
///
/// # Safety
/// FMI 2.0 contract of fmi2SetRealInputDerivatives.
pub unsafe fn set_real_input_derivatives<S: Slave>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        unsupported::<S>(
            c,
            Call::SetInputDerivatives,
            "canInterpolateInputs=\"false\": inputs are held constant over a step",
        )
    }
}

/// Not supported: logs and returns fmi2Error.
///
/// # Safety
/// FMI 2.0 contract of fmi2GetRealOutputDerivatives.
pub unsafe fn get_real_output_derivatives<S: Slave>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        unsupported::<S>(
            c,
            Call::GetOutputDerivatives,
            "maxOutputDerivativeOrder=\"0\"",
        )
    }
}

/// Advances from currentCommunicationPoint by communicationStepSize with the inputs held.
///
/// # Safety
/// FMI 2.0 contract of fmi2DoStep.
pub unsafe fn do_step<S: Slave>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::DoStep, |inst| {
            let r = inst.call(|s, cx| s.do_step(cx, t, h));
            inst.report("fmi2DoStep", r)
        })
    }
}

/// Not supported (steps are synchronous): logs and returns fmi2Error.
///
/// # Safety
/// FMI 2.0 contract of fmi2CancelStep.
pub unsafe fn cancel_step<S: Slave>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        unsupported::<S>(
            c,
            Call::CancelStep,
            "steps are synchronous, there is never one to cancel",
        )
    }
}

/// Not supported (no asynchronous steps): logs and returns fmi2Error.
///
/// # Safety
/// FMI 2.0 contract of fmi2GetStatus.
pub unsafe fn get_status<S: Slave>(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        unsupported::<S>(
            c,
            Call::GetStatus,
            "canRunAsynchronuously=\"false\": fmi2DoStep never returns fmi2Pending",
        )
    }
}

/// fmi2LastSuccessfulTime: the instance's time; other kinds fmi2Error.
///
/// # Safety
/// FMI 2.0 contract of fmi2GetRealStatus.
pub unsafe fn get_real_status<S: Slave>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::GetStatus, |inst| {
            if s != FMI2_LAST_SUCCESSFUL_TIME || value.is_null() {
                return inst.refuse(
                    "fmi2GetRealStatus",
                    &format!("status kind {s} is not supported or value is NULL (only fmi2LastSuccessfulTime)"),
                );
            }
            *value = inst.slave.time();
            FMI2_OK
        })
    }
}

/// Not supported: logs and returns fmi2Error.
///
/// # Safety
/// FMI 2.0 contract of fmi2GetIntegerStatus.
pub unsafe fn get_integer_status<S: Slave>(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe { unsupported::<S>(c, Call::GetStatus, "no integer status kinds") }
}

/// fmi2Terminated: always false (the slave never asks to end); other kinds fmi2Error.
///
/// # Safety
/// FMI 2.0 contract of fmi2GetBooleanStatus.
pub unsafe fn get_boolean_status<S: Slave>(
    c: fmi2Component,
    s: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        with_instance::<S>(c, Call::GetStatus, |inst| {
            if s != FMI2_TERMINATED || value.is_null() {
                return inst.refuse(
                    "fmi2GetBooleanStatus",
                    &format!(
                        "status kind {s} is not supported or value is NULL (only fmi2Terminated)"
                    ),
                );
            }
            *value = FMI2_FALSE;
            FMI2_OK
        })
    }
}

/// Not supported (no asynchronous steps): logs and returns fmi2Error.
///
/// # Safety
/// FMI 2.0 contract of fmi2GetStringStatus.
pub unsafe fn get_string_status<S: Slave>(
    c: fmi2Component,
    _s: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract
    unsafe {
        unsupported::<S>(
            c,
            Call::GetStatus,
            "canRunAsynchronuously=\"false\": no pending status text",
        )
    }
}
