//! The C types of FMI 2.0 (`fmi2TypesPlatform.h`, `fmi2FunctionTypes.h`) and the named
//! helpers that turn raw pointers into Rust values. Enumerations that arrive from C are
//! kept as `c_int` so an out-of-range value is an error, not undefined behaviour.
//! The helpers are the only places where a pointer from the host becomes a reference.
#![allow(non_camel_case_types, non_snake_case)]

pub use std::ffi::{c_char, c_void};
use std::ffi::{c_int, c_uint, CStr};

/// Pointer to an FMU instance.
pub type fmi2Component = *mut c_void;
/// Pointer to the importer's environment.
pub type fmi2ComponentEnvironment = *mut c_void;
/// Pointer to a saved FMU state.
pub type fmi2FMUstate = *mut c_void;
/// Value reference.
pub type fmi2ValueReference = c_uint;
/// Real.
pub type fmi2Real = f64;
/// Integer.
pub type fmi2Integer = c_int;
/// Boolean (0 false, else true).
pub type fmi2Boolean = c_int;
/// Character.
pub type fmi2Char = c_char;
/// Zero-terminated string.
pub type fmi2String = *const fmi2Char;
/// Byte of a serialized state.
pub type fmi2Byte = c_char;
/// `fmi2Status` (an enum in C).
pub type fmi2Status = c_int;
/// `fmi2Type` (an enum in C).
pub type fmi2Type = c_int;
/// `fmi2StatusKind` (an enum in C).
pub type fmi2StatusKind = c_int;

/// fmi2OK.
pub const FMI2_OK: fmi2Status = 0;
/// fmi2Warning.
pub const FMI2_WARNING: fmi2Status = 1;
/// fmi2Discard.
pub const FMI2_DISCARD: fmi2Status = 2;
/// fmi2Error.
pub const FMI2_ERROR: fmi2Status = 3;
/// fmi2Fatal.
pub const FMI2_FATAL: fmi2Status = 4;
/// fmi2LastSuccessfulTime (an `fmi2StatusKind`).
pub const FMI2_LAST_SUCCESSFUL_TIME: fmi2StatusKind = 2;
/// fmi2Terminated (an `fmi2StatusKind`).
pub const FMI2_TERMINATED: fmi2StatusKind = 3;
/// fmi2CoSimulation.
pub const FMI2_COSIMULATION: fmi2Type = 1;
/// fmi2True.
pub const FMI2_TRUE: fmi2Boolean = 1;
/// fmi2False.
pub const FMI2_FALSE: fmi2Boolean = 0;

/// The host's variadic, printf-style logger.
pub type fmi2CallbackLogger = Option<
    unsafe extern "C" fn(
        env: fmi2ComponentEnvironment,
        instance_name: fmi2String,
        status: fmi2Status,
        category: fmi2String,
        message: fmi2String,
        ...
    ),
>;
/// The host's allocator (unused by FMUs of this crate: they allocate themselves).
pub type fmi2CallbackAllocateMemory =
    Option<unsafe extern "C" fn(nobj: usize, size: usize) -> *mut c_void>;
/// The host's deallocator (unused).
pub type fmi2CallbackFreeMemory = Option<unsafe extern "C" fn(obj: *mut c_void)>;
/// Asynchronous step notification (unused: steps of this crate's FMUs are synchronous).
pub type fmi2StepFinished =
    Option<unsafe extern "C" fn(env: fmi2ComponentEnvironment, status: fmi2Status)>;

/// `fmi2CallbackFunctions`.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Logger.
    pub logger: fmi2CallbackLogger,
    /// allocateMemory.
    pub allocateMemory: fmi2CallbackAllocateMemory,
    /// freeMemory.
    pub freeMemory: fmi2CallbackFreeMemory,
    /// stepFinished (may be NULL).
    pub stepFinished: fmi2StepFinished,
    /// Passed back to the logger.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

/// A C string as `&str`, if the pointer is non-null and the bytes are UTF-8.
///
/// # Safety
/// `p` must be null or point to a zero-terminated string valid for the call.
pub unsafe fn c_str<'a>(p: *const c_char) -> Option<&'a str> {
    if p.is_null() {
        None
    } else {
        // SAFETY: non-null and zero-terminated (the caller's contract)
        unsafe { CStr::from_ptr(p) }.to_str().ok()
    }
}

/// A slice from a C array; `None` for a null pointer with a non-zero length.
///
/// # Safety
/// `p` must point to `n` valid elements (or be anything when `n == 0`).
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-null with n valid elements (the caller's contract)
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// A mutable slice from a C array; `None` for a null pointer with a non-zero length.
///
/// # Safety
/// `p` must point to `n` valid, writable elements (or be anything when `n == 0`).
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() {
        None
    } else {
        // SAFETY: non-null with n valid, writable elements (the caller's contract)
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}
