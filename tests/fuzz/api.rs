//! The 34 FMI 2.0 Co-Simulation functions of the real `Arm26.so`, resolved with libloading
//! as raw function pointers (the harness passes NULLs and lengths the typed importer never
//! would), and the host side of the callbacks: the importer's variadic C logger shim
//! (`src/master/logger.c`) collecting messages per instance, counting allocators, and a
//! stepFinished callback that must never be called (steps are synchronous).

use arm26::fmi2::ffi::*;
use arm26::master::log::{arm26_master_logger, LogEnv, LogMessage};
use std::ffi::{c_char, c_void};
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

type Vr = fmi2ValueReference;

macro_rules! api {
    ($($field:ident : $sym:literal => $ty:ty),* $(,)?) => {
        /// The FMI 2.0 CS functions of a loaded binary.
        pub struct Api { $(pub $field: $ty),* }
        impl Api {
            fn resolve(lib: &libloading::Library) -> Self {
                // SAFETY: each symbol has the signature of the official fmi2FunctionTypes.h
                // typedef; the pointers stay valid while the library is loaded (Loaded
                // keeps it)
                unsafe {
                    Self { $($field: *lib.get::<$ty>(concat!($sym, "\0").as_bytes())
                        .unwrap_or_else(|e| panic!("{} missing: {e}", $sym))),* }
                }
            }
        }
        /// Number of functions resolved.
        pub const N_FUNCTIONS: usize = [$($sym),*].len();
    };
}

api! {
    get_types_platform: "fmi2GetTypesPlatform" => unsafe extern "C" fn() -> *const c_char,
    get_version: "fmi2GetVersion" => unsafe extern "C" fn() -> *const c_char,
    set_debug_logging: "fmi2SetDebugLogging" => unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    instantiate: "fmi2Instantiate" => unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> fmi2Component,
    free_instance: "fmi2FreeInstance" => unsafe extern "C" fn(fmi2Component),
    setup_experiment: "fmi2SetupExperiment" => unsafe extern "C" fn(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) -> fmi2Status,
    enter_initialization_mode: "fmi2EnterInitializationMode" => unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    exit_initialization_mode: "fmi2ExitInitializationMode" => unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    terminate: "fmi2Terminate" => unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    reset: "fmi2Reset" => unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    get_real: "fmi2GetReal" => unsafe extern "C" fn(fmi2Component, *const Vr, usize, *mut fmi2Real) -> fmi2Status,
    get_integer: "fmi2GetInteger" => unsafe extern "C" fn(fmi2Component, *const Vr, usize, *mut fmi2Integer) -> fmi2Status,
    get_boolean: "fmi2GetBoolean" => unsafe extern "C" fn(fmi2Component, *const Vr, usize, *mut fmi2Boolean) -> fmi2Status,
    get_string: "fmi2GetString" => unsafe extern "C" fn(fmi2Component, *const Vr, usize, *mut fmi2String) -> fmi2Status,
    set_real: "fmi2SetReal" => unsafe extern "C" fn(fmi2Component, *const Vr, usize, *const fmi2Real) -> fmi2Status,
    set_integer: "fmi2SetInteger" => unsafe extern "C" fn(fmi2Component, *const Vr, usize, *const fmi2Integer) -> fmi2Status,
    set_boolean: "fmi2SetBoolean" => unsafe extern "C" fn(fmi2Component, *const Vr, usize, *const fmi2Boolean) -> fmi2Status,
    set_string: "fmi2SetString" => unsafe extern "C" fn(fmi2Component, *const Vr, usize, *const fmi2String) -> fmi2Status,
    get_fmu_state: "fmi2GetFMUstate" => unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    set_fmu_state: "fmi2SetFMUstate" => unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status,
    free_fmu_state: "fmi2FreeFMUstate" => unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status,
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status,
    serialize_fmu_state: "fmi2SerializeFMUstate" => unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" => unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status,
    get_directional_derivative: "fmi2GetDirectionalDerivative" => unsafe extern "C" fn(fmi2Component, *const Vr, usize, *const Vr, usize, *const fmi2Real, *mut fmi2Real) -> fmi2Status,
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" => unsafe extern "C" fn(fmi2Component, *const Vr, usize, *const fmi2Integer, *const fmi2Real) -> fmi2Status,
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives" => unsafe extern "C" fn(fmi2Component, *const Vr, usize, *const fmi2Integer, *mut fmi2Real) -> fmi2Status,
    do_step: "fmi2DoStep" => unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status,
    cancel_step: "fmi2CancelStep" => unsafe extern "C" fn(fmi2Component) -> fmi2Status,
    get_status: "fmi2GetStatus" => unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Status) -> fmi2Status,
    get_real_status: "fmi2GetRealStatus" => unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> fmi2Status,
    get_integer_status: "fmi2GetIntegerStatus" => unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Integer) -> fmi2Status,
    get_boolean_status: "fmi2GetBooleanStatus" => unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status,
    get_string_status: "fmi2GetStringStatus" => unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2String) -> fmi2Status,
}

/// The binary of an unpacked FMU, loaded once more by its path (same handle as the
/// importer's: dlopen counts references).
pub struct Loaded {
    pub api: Api,
    _lib: libloading::Library,
}

impl Loaded {
    /// Loads `binaries/linux64/<id>.so` of the FMU unpacked in `dir`.
    pub fn new(dir: &Path, model_identifier: &str) -> Self {
        let so = dir
            .join("binaries")
            .join("linux64")
            .join(format!("{model_identifier}.so"));
        // SAFETY: the FMU binary is the code under test, built from this repository
        let lib = unsafe { libloading::Library::new(&so) }
            .unwrap_or_else(|e| panic!("load {}: {e}", so.display()));
        let api = Api::resolve(&lib);
        Self { api, _lib: lib }
    }
}

/// How many times the FMU called back into the host, over the whole process.
pub static STEP_FINISHED_CALLS: AtomicUsize = AtomicUsize::new(0);
pub static ALLOCATE_CALLS: AtomicUsize = AtomicUsize::new(0);
pub static FREE_CALLS: AtomicUsize = AtomicUsize::new(0);

unsafe extern "C" fn step_finished(_env: fmi2ComponentEnvironment, _status: fmi2Status) {
    STEP_FINISHED_CALLS.fetch_add(1, Ordering::Relaxed);
}

unsafe extern "C" fn allocate(n: usize, size: usize) -> *mut c_void {
    unsafe extern "C" {
        fn calloc(n: usize, size: usize) -> *mut c_void;
    }
    ALLOCATE_CALLS.fetch_add(1, Ordering::Relaxed);
    // SAFETY: plain libc calloc
    unsafe { calloc(n, size) }
}

unsafe extern "C" fn free_memory(p: *mut c_void) {
    unsafe extern "C" {
        fn free(p: *mut c_void);
    }
    FREE_CALLS.fetch_add(1, Ordering::Relaxed);
    // SAFETY: p came from `allocate` (or is NULL)
    unsafe { free(p) }
}

/// Which callbacks an fmi2Instantiate call gets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CallbackChoice {
    /// Pass the struct at all (false: a NULL `functions` pointer).
    pub present: bool,
    /// A logger in it (false: NULL).
    pub logger: bool,
    /// allocateMemory/freeMemory (false: NULL; the FMU declares it does not use them).
    pub memory: bool,
    /// stepFinished (false: NULL).
    pub step_finished: bool,
    /// componentEnvironment = the log (false: NULL, so the shim drops every message).
    pub environment: bool,
}

impl CallbackChoice {
    /// Everything a well-behaved importer passes.
    pub const FULL: Self = Self {
        present: true,
        logger: true,
        memory: true,
        step_finished: true,
        environment: true,
    };

    /// Whether messages reach the log (so log checks apply).
    pub fn logs(&self) -> bool {
        self.present && self.logger && self.environment
    }
}

/// The host side of one instance: its log and the callback struct it was given. Both
/// outlive the instance (dropped only after fmi2FreeInstance).
pub struct Host {
    pub log: Box<LogEnv>,
    pub callbacks: Box<fmi2CallbackFunctions>,
    pub choice: CallbackChoice,
}

impl Host {
    pub fn new(choice: CallbackChoice) -> Self {
        let log = LogEnv::new(false);
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: choice.logger.then_some(arm26_master_logger as _),
            allocateMemory: choice.memory.then_some(allocate as _),
            freeMemory: choice.memory.then_some(free_memory as _),
            stepFinished: choice.step_finished.then_some(step_finished as _),
            componentEnvironment: if choice.environment {
                (&*log as *const LogEnv) as *mut c_void
            } else {
                std::ptr::null_mut()
            },
        });
        Self {
            log,
            callbacks,
            choice,
        }
    }

    /// The `functions` argument of fmi2Instantiate.
    pub fn functions(&self) -> *const fmi2CallbackFunctions {
        if self.choice.present {
            &*self.callbacks
        } else {
            std::ptr::null()
        }
    }

    /// The messages received since the last take.
    pub fn take(&self) -> Vec<LogMessage> {
        self.log.take()
    }
}
