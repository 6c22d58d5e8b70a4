//! The 34 FMI 2.0 Co-Simulation functions of the real `Arm26.so`, resolved with libloading
//! as raw function pointers (the harness passes NULLs and lengths the typed importer never
//! would), and the host side of the callbacks: the importer's variadic C logger shim
//! (`src/master/logger.c`) collecting messages per instance, counting allocators, and a
//! stepFinished callback that must never be called (steps are synchronous).

use arm26::master::fmu::log::{arm26_master_logger, LogEnv, LogMessage};
use fmi2_export::ffi::*;
use std::ffi::c_void;
use std::path::Path;
use std::sync::atomic::{AtomicUsize, Ordering};

/// The 34 FMI 2.0 CS functions of a loaded binary (the export crate's one table).
pub type Api = fmi2_export::Fmi2Functions;

/// Number of functions resolved.
pub const N_FUNCTIONS: usize = fmi2_export::functions::NAMES.len();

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
        // SAFETY: each symbol is looked up by its FMI 2.0 name and used with the signature
        // of the export crate's table; the pointers stay valid while `lib` is loaded
        // (Loaded keeps it)
        let api = unsafe {
            Api::load(|name| {
                lib.get::<*const c_void>(name.to_bytes_with_nul())
                    .ok()
                    .map(|s| *s)
            })
        }
        .unwrap_or_else(|missing| panic!("{missing} missing from {}", so.display()));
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
