//! A thin FMI 2.0 Co-Simulation importer on libloading: unpack an `.fmu` into its own
//! temporary directory (refusing entries that would land outside it), read the model
//! description leniently, resolve all FMI 2.0 CS symbols, and drive instances with typed
//! errors. It loads any valid FMI 2.0 CS FMU for linux64, not only Arm26.
//!
//! Instances are `Send` (FMI allows an instance to be used from any one thread at a time),
//! so calibrations can run one instance per worker thread.

use crate::master::fmu::description::{self, Description, VarType};
use crate::master::fmu::log::{arm26_master_logger, LogEnv, LogMessage};
use fmi2_export::ffi::*;
use fmi2_export::Fmi2Functions;
use std::ffi::{c_void, CString};
use std::fmt;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// What can go wrong when importing or running an FMU.
#[derive(Debug)]
pub enum ImportError {
    /// Reading a file failed.
    Io(PathBuf, std::io::Error),
    /// The archive is not a readable zip.
    Zip(PathBuf, String),
    /// An archive entry would land outside the unpack directory (absolute, `..`, link).
    UnsafeEntry(String),
    /// The archive is beyond a [`Limits`] bound (entries, unpacked size, description size).
    TooLarge(String),
    /// `modelIdentifier` is not a C identifier (FMI 2.0 §2.2.1), so it could name a file
    /// outside the FMU.
    BadIdentifier(String),
    /// `modelDescription.xml` is missing or unreadable.
    Description(String),
    /// The FMU is not an FMI 2.0 Co-Simulation FMU.
    NotCoSimulation(String),
    /// The binary could not be loaded.
    Library(PathBuf, String),
    /// A required FMI function is missing from the binary.
    MissingSymbol(&'static str),
    /// No variable of that name.
    UnknownVariable(String),
    /// The variable has another type.
    WrongType(String, &'static str),
    /// fmi2Instantiate returned NULL.
    Instantiate(Vec<LogMessage>),
    /// A call returned Discard, Error, Fatal (or an unknown status).
    Call {
        /// The FMI function.
        call: &'static str,
        /// What it returned.
        status: i32,
        /// The FMU's messages during the call.
        log: Vec<LogMessage>,
    },
}

impl fmt::Display for ImportError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Io(p, e) => write!(f, "{}: {e}", p.display()),
            Self::Zip(p, e) => write!(f, "{}: not a valid FMU archive: {e}", p.display()),
            Self::UnsafeEntry(n) => write!(
                f,
                "archive entry {n:?} would be unpacked outside the FMU directory; refused"
            ),
            Self::Description(e) => write!(f, "modelDescription.xml: {e}"),
            Self::TooLarge(e) => write!(f, "refused before unpacking: {e}"),
            Self::BadIdentifier(id) => write!(
                f,
                "modelIdentifier {id:?} is not a C identifier (FMI 2.0: letters, digits, _; not starting with a digit); refused"
            ),
            Self::NotCoSimulation(e) => write!(f, "not an FMI 2.0 Co-Simulation FMU: {e}"),
            Self::Library(p, e) => write!(f, "cannot load {}: {e}", p.display()),
            Self::MissingSymbol(s) => write!(f, "the FMU binary does not export {s}"),
            Self::UnknownVariable(n) => write!(f, "the FMU has no variable named {n:?}"),
            Self::WrongType(n, t) => write!(f, "variable {n:?} is not of type {t}"),
            Self::Instantiate(log) => write!(f, "fmi2Instantiate failed{}", last(log)),
            Self::Call { call, status, log } => {
                write!(f, "{call} returned {}{}", status_name(*status), last(log))
            }
        }
    }
}

impl std::error::Error for ImportError {}

fn last(log: &[LogMessage]) -> String {
    log.iter()
        .rev()
        .find(|m| m.status >= FMI2_WARNING)
        .or(log.last())
        .map(|m| format!(": {}", m.text))
        .unwrap_or_default()
}

/// Name of an fmi2Status value.
pub fn status_name(s: i32) -> String {
    match s {
        FMI2_OK => "fmi2OK".into(),
        FMI2_WARNING => "fmi2Warning".into(),
        FMI2_DISCARD => "fmi2Discard".into(),
        FMI2_ERROR => "fmi2Error".into(),
        FMI2_FATAL => "fmi2Fatal".into(),
        5 => "fmi2Pending".into(),
        other => format!("unknown status {other}"),
    }
}

/// A successful call: OK, or Warning (with the messages).
#[derive(Debug, Clone, PartialEq)]
pub enum Success {
    /// fmi2OK.
    Ok,
    /// fmi2Warning, with the FMU's messages.
    Warning(Vec<LogMessage>),
}

/// A loaded FMU: its unpacked directory, description and binary.
pub struct Fmu {
    api: Fmi2Functions,
    // dropped after `api`, before `dir`
    _lib: libloading::Library,
    /// The parsed description.
    pub description: Description,
    /// Position of each variable in `description` by name (the first, if a name repeats).
    by_name: std::collections::HashMap<String, usize>,
    dir: tempfile::TempDir,
    // unregisters the directory from the signal clean-up when the Fmu goes
    _guard: TemporaryGuard,
}

/// Registers a temporary directory for removal on signals while it lives.
struct TemporaryGuard(PathBuf);

impl TemporaryGuard {
    fn new(p: &Path) -> Self {
        crate::master::files::register_temporary(p);
        Self(p.to_path_buf())
    }
}

impl Drop for TemporaryGuard {
    fn drop(&mut self) {
        crate::master::files::unregister_temporary(&self.0);
    }
}

impl fmt::Debug for Fmu {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Fmu")
            .field("model", &self.description.model_name)
            .field("dir", &self.dir.path())
            .finish()
    }
}

/// Bounds on an FMU archive, checked before anything is extracted (and while extracting,
/// against entries whose header understates their size). The defaults are far above any
/// real FMU (Arm26.fmu is under 2 MB with 3 entries) and far below what fills a disk.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Most archive entries (default 10 000).
    pub max_entries: usize,
    /// Most bytes unpacked in all (default 1 GiB).
    pub max_unpacked_bytes: u64,
    /// Largest `modelDescription.xml` (default 64 MiB).
    pub max_description_bytes: u64,
}

impl Default for Limits {
    fn default() -> Self {
        Self {
            max_entries: 10_000,
            max_unpacked_bytes: 1 << 30,
            max_description_bytes: 64 << 20,
        }
    }
}

/// Whether `id` is a C identifier (the FMI 2.0 rule for `modelIdentifier`).
pub fn is_c_identifier(id: &str) -> bool {
    let mut chars = id.chars();
    matches!(chars.next(), Some(c) if c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Unpacks `archive` into `dir`, refusing entries outside it, links, and archives beyond
/// `limits` (checked on the declared sizes before extracting, and on the real ones while
/// extracting).
fn unpack(archive: &Path, dir: &Path, limits: &Limits) -> Result<(), ImportError> {
    let file = std::fs::File::open(archive).map_err(|e| ImportError::Io(archive.into(), e))?;
    let mut zip =
        zip::ZipArchive::new(file).map_err(|e| ImportError::Zip(archive.into(), e.to_string()))?;
    if zip.len() > limits.max_entries {
        return Err(ImportError::TooLarge(format!(
            "{} entries, more than {}",
            zip.len(),
            limits.max_entries
        )));
    }
    let mut declared: u64 = 0;
    for i in 0..zip.len() {
        let entry = zip
            .by_index_raw(i)
            .map_err(|e| ImportError::Zip(archive.into(), e.to_string()))?;
        declared = declared.saturating_add(entry.size());
        if entry.name() == "modelDescription.xml" && entry.size() > limits.max_description_bytes {
            return Err(ImportError::TooLarge(format!(
                "modelDescription.xml of {} bytes, more than {}",
                entry.size(),
                limits.max_description_bytes
            )));
        }
    }
    if declared > limits.max_unpacked_bytes {
        return Err(ImportError::TooLarge(format!(
            "{declared} bytes unpacked, more than {}",
            limits.max_unpacked_bytes
        )));
    }
    let mut written: u64 = 0;
    for i in 0..zip.len() {
        let mut entry = zip
            .by_index(i)
            .map_err(|e| ImportError::Zip(archive.into(), e.to_string()))?;
        let name = entry.name().to_owned();
        // refuse absolute names outright (zip would quietly make them relative), `..`
        // components and links
        let absolute = name.starts_with('/')
            || name.starts_with('\\')
            || name.as_bytes().get(1) == Some(&b':');
        let Some(rel) = entry.enclosed_name().filter(|_| !absolute) else {
            return Err(ImportError::UnsafeEntry(name));
        };
        if entry.is_symlink() {
            return Err(ImportError::UnsafeEntry(name));
        }
        let target = dir.join(rel);
        if entry.is_dir() {
            std::fs::create_dir_all(&target).map_err(|e| ImportError::Io(target.clone(), e))?;
            continue;
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(|e| ImportError::Io(parent.into(), e))?;
        }
        let mut out =
            std::fs::File::create(&target).map_err(|e| ImportError::Io(target.clone(), e))?;
        // never more than the entry declared, nor than the total allows
        let room = entry
            .size()
            .min(limits.max_unpacked_bytes.saturating_sub(written));
        let n = std::io::copy(&mut std::io::Read::take(&mut entry, room + 1), &mut out)
            .map_err(|e| ImportError::Io(target.clone(), e))?;
        if n > room {
            return Err(ImportError::TooLarge(format!(
                "entry {name:?} unpacks to more than its declared {} bytes or the {} allowed in all",
                entry.size(),
                limits.max_unpacked_bytes
            )));
        }
        written += n;
    }
    Ok(())
}

impl Fmu {
    /// Loads an `.fmu` archive: unpacks it into a fresh temporary directory (so a changed
    /// binary is never confused with one already loaded), reads the description, loads
    /// `binaries/linux64/<modelIdentifier>.so` and resolves every FMI 2.0 CS function.
    pub fn load(path: impl AsRef<Path>) -> Result<Arc<Self>, ImportError> {
        Self::load_with(path, &Limits::default())
    }

    /// [`Fmu::load`] with other [`Limits`]. The temporary directory is removed on any
    /// error, when the `Fmu` is dropped, and on SIGINT/SIGTERM/SIGHUP (when the program
    /// installed [`crate::master::files::on_signals_clean_up`]).
    pub fn load_with(path: impl AsRef<Path>, limits: &Limits) -> Result<Arc<Self>, ImportError> {
        let path = path.as_ref();
        let dir = tempfile::Builder::new()
            .prefix("arm26-fmu-")
            .tempdir()
            .map_err(|e| ImportError::Io(std::env::temp_dir(), e))?;
        let guard = TemporaryGuard::new(dir.path());
        unpack(path, dir.path(), limits)?;
        let md_path = dir.path().join("modelDescription.xml");
        let xml = std::fs::read(&md_path)
            .map_err(|e| ImportError::Io(md_path.clone(), e))
            .and_then(|b| {
                String::from_utf8(b).map_err(|e| ImportError::Description(e.to_string()))
            })?;
        let description =
            description::parse(&xml).map_err(|e| ImportError::Description(e.to_string()))?;
        if description.fmi_version != "2.0" {
            return Err(ImportError::NotCoSimulation(format!(
                "fmiVersion = {:?}",
                description.fmi_version
            )));
        }
        let Some(cs) = &description.co_simulation else {
            return Err(ImportError::NotCoSimulation(
                "no <CoSimulation> element".into(),
            ));
        };
        if !is_c_identifier(&cs.model_identifier) {
            return Err(ImportError::BadIdentifier(cs.model_identifier.clone()));
        }
        let so = dir
            .path()
            .join("binaries")
            .join("linux64")
            .join(format!("{}.so", cs.model_identifier));
        // the binary lies inside the unpacked FMU (no entry is a link, and the identifier
        // has no separator; checked again on the real path)
        let inside = std::fs::canonicalize(&so)
            .ok()
            .zip(std::fs::canonicalize(dir.path()).ok())
            .is_some_and(|(b, d)| b.starts_with(d));
        if !inside {
            return Err(ImportError::Library(
                so.clone(),
                "not found inside the unpacked FMU".into(),
            ));
        }
        // SAFETY: loading a shared object runs its initialisers; an FMU binary is trusted
        // code by the nature of co-simulation
        let lib = unsafe { libloading::Library::new(&so) }
            .map_err(|e| ImportError::Library(so.clone(), e.to_string()))?;
        // SAFETY: each symbol is looked up by its FMI 2.0 name and used with the signature
        // the standard gives it (the export crate's table); the pointers stay valid while
        // `lib` is loaded (Fmu keeps it, and drops it after `api`)
        let api = unsafe {
            Fmi2Functions::load(|name| {
                lib.get::<*const std::ffi::c_void>(name.to_bytes_with_nul())
                    .ok()
                    .map(|s| *s)
            })
        }
        .map_err(ImportError::MissingSymbol)?;
        let mut by_name = std::collections::HashMap::new();
        for (k, v) in description.model_variables.variables.iter().enumerate() {
            by_name.entry(v.name.clone()).or_insert(k);
        }
        Ok(Arc::new(Self {
            api,
            _lib: lib,
            by_name,
            description,
            dir,
            _guard: guard,
        }))
    }

    /// The directory the FMU was unpacked into.
    pub fn dir(&self) -> &Path {
        self.dir.path()
    }

    /// `fmi2GetVersion` of the binary.
    pub fn version(&self) -> String {
        // SAFETY: the function takes no arguments and returns a static string
        let p = unsafe { (self.api.fmi2GetVersion)() };
        // SAFETY: p is NULL or the static, zero-terminated string the FMU returned
        unsafe { c_str(p) }.unwrap_or("").to_owned()
    }

    /// `fmi2GetTypesPlatform` of the binary.
    pub fn types_platform(&self) -> String {
        // SAFETY: as for version
        let p = unsafe { (self.api.fmi2GetTypesPlatform)() };
        // SAFETY: p is NULL or the static, zero-terminated string the FMU returned
        unsafe { c_str(p) }.unwrap_or("").to_owned()
    }

    /// The value reference of a variable of the given type by name.
    pub fn vr(&self, name: &str, ty: VarType) -> Result<u32, ImportError> {
        let v = self
            .variable(name)
            .ok_or_else(|| ImportError::UnknownVariable(name.into()))?;
        if v.var_type() != Some(ty) {
            return Err(ImportError::WrongType(
                name.into(),
                match ty {
                    VarType::Real => "Real",
                    VarType::Integer => "Integer",
                    VarType::Boolean => "Boolean",
                    VarType::String => "String",
                },
            ));
        }
        Ok(v.value_reference)
    }

    /// The value reference of a Real variable by name.
    pub fn real(&self, name: &str) -> Result<u32, ImportError> {
        self.vr(name, VarType::Real)
    }

    /// The unit the description declares for a Real variable (`None` when it has none or
    /// there is no such variable).
    pub fn unit(&self, name: &str) -> Option<&str> {
        self.variable(name)
            .and_then(|v| v.real.as_ref())
            .and_then(|r| r.unit.as_deref())
    }

    /// The variable of that name (through the index built at load: a run resolves about
    /// 180 names, and `explore` makes 10⁵ runs).
    fn variable(&self, name: &str) -> Option<&description::ScalarVariable> {
        let k = *self.by_name.get(name)?;
        self.description.model_variables.variables.get(k)
    }

    /// Creates a Co-Simulation instance (`echo` prints the FMU's messages to stderr too).
    pub fn instantiate(
        self: &Arc<Self>,
        name: &str,
        logging_on: bool,
        echo: bool,
    ) -> Result<Instance, ImportError> {
        let guid = self.description.guid.clone();
        self.instantiate_with(&Instantiate {
            name: Some(name),
            fmu_type: FMI2_COSIMULATION,
            guid: Some(&guid),
            callbacks: true,
            logger: true,
            logging_on,
            echo,
        })
    }

    /// fmi2Instantiate with every argument chosen, including wrong ones (conformance tests).
    pub fn instantiate_with(
        self: &Arc<Self>,
        a: &Instantiate<'_>,
    ) -> Result<Instance, ImportError> {
        let log = LogEnv::new(a.echo);
        // the variadic C logger of logger.c has exactly the FMI logger signature
        let logger: fmi2CallbackLogger = a.logger.then_some(arm26_master_logger as _);
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger,
            allocateMemory: Some(calloc_cb),
            freeMemory: Some(free_cb),
            stepFinished: None,
            componentEnvironment: (&*log as *const LogEnv) as *mut c_void,
        });
        let name_c = a.name.map(|n| CString::new(n).unwrap_or_default());
        let guid = a.guid.map(|g| CString::new(g).unwrap_or_default());
        let resources = self.dir.path().join("resources");
        let uri = CString::new(format!("file://{}", resources.display())).unwrap_or_default();
        let cb_ptr: *const fmi2CallbackFunctions = if a.callbacks {
            &*callbacks
        } else {
            std::ptr::null()
        };
        // SAFETY: all strings are valid and zero-terminated (or NULL on purpose); callbacks
        // and log live as long as the returned Instance, which frees the component first
        let comp = unsafe {
            (self.api.fmi2Instantiate)(
                name_c.as_ref().map_or(std::ptr::null(), |c| c.as_ptr()),
                a.fmu_type,
                guid.as_ref().map_or(std::ptr::null(), |c| c.as_ptr()),
                uri.as_ptr(),
                cb_ptr,
                FMI2_FALSE,
                fmi2Boolean::from(a.logging_on),
            )
        };
        if comp.is_null() {
            return Err(ImportError::Instantiate(log.take()));
        }
        Ok(Instance {
            fmu: Arc::clone(self),
            comp,
            log,
            _callbacks: callbacks,
        })
    }
}

/// The arguments of fmi2Instantiate.
#[derive(Debug, Clone)]
pub struct Instantiate<'a> {
    /// Instance name (None: NULL).
    pub name: Option<&'a str>,
    /// fmuType (1 = Co-Simulation).
    pub fmu_type: i32,
    /// GUID (None: NULL).
    pub guid: Option<&'a str>,
    /// Pass the callback struct (false: NULL).
    pub callbacks: bool,
    /// Pass a logger in it (false: NULL logger).
    pub logger: bool,
    /// loggingOn.
    pub logging_on: bool,
    /// Echo messages to stderr.
    pub echo: bool,
}

unsafe extern "C" fn calloc_cb(n: usize, size: usize) -> *mut c_void {
    unsafe extern "C" {
        fn calloc(n: usize, size: usize) -> *mut c_void;
    }
    // SAFETY: calloc has no preconditions; the FMU frees the block with free_cb
    unsafe { calloc(n, size) }
}

unsafe extern "C" fn free_cb(p: *mut c_void) {
    unsafe extern "C" {
        fn free(p: *mut c_void);
    }
    // SAFETY: p is NULL or a block from calloc_cb (the FMU gives back what it got)
    unsafe { free(p) }
}

/// A saved FMU state, owned by its instance's FMU (freed with [`Instance::free_state`]).
#[derive(Debug)]
pub struct FmuState(fmi2FMUstate);

/// A Co-Simulation instance.
pub struct Instance {
    fmu: Arc<Fmu>,
    comp: fmi2Component,
    log: Box<LogEnv>,
    _callbacks: Box<fmi2CallbackFunctions>,
}

// SAFETY: FMI 2.0 lets an instance be called from any thread as long as calls do not
// overlap; `&mut self` on every call guarantees that.
unsafe impl Send for Instance {}

impl fmt::Debug for Instance {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Instance").field("fmu", &self.fmu).finish()
    }
}

impl Instance {
    fn check(&self, call: &'static str, status: fmi2Status) -> Result<Success, ImportError> {
        match status {
            FMI2_OK => {
                self.log.take();
                Ok(Success::Ok)
            }
            FMI2_WARNING => Ok(Success::Warning(self.log.take())),
            s => Err(ImportError::Call {
                call,
                status: s,
                log: self.log.take(),
            }),
        }
    }

    /// The FMU this instance belongs to.
    pub fn fmu(&self) -> &Arc<Fmu> {
        &self.fmu
    }

    /// The messages received since the last call that returned.
    pub fn take_log(&self) -> Vec<LogMessage> {
        self.log.take()
    }

    /// fmi2SetDebugLogging.
    pub fn set_debug_logging(
        &mut self,
        on: bool,
        categories: &[&str],
    ) -> Result<Success, ImportError> {
        let c: Vec<CString> = categories
            .iter()
            .map(|s| CString::new(*s).unwrap_or_default())
            .collect();
        let p: Vec<fmi2String> = c.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe {
            (self.fmu.api.fmi2SetDebugLogging)(
                self.comp,
                fmi2Boolean::from(on),
                p.len(),
                p.as_ptr(),
            )
        };
        self.check("fmi2SetDebugLogging", s)
    }

    /// fmi2SetupExperiment.
    pub fn setup_experiment(
        &mut self,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> Result<Success, ImportError> {
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe {
            (self.fmu.api.fmi2SetupExperiment)(
                self.comp,
                fmi2Boolean::from(tolerance.is_some()),
                tolerance.unwrap_or(0.0),
                start,
                fmi2Boolean::from(stop.is_some()),
                stop.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s)
    }

    /// fmi2EnterInitializationMode.
    pub fn enter_initialization_mode(&mut self) -> Result<Success, ImportError> {
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2EnterInitializationMode)(self.comp) };
        self.check("fmi2EnterInitializationMode", s)
    }

    /// fmi2ExitInitializationMode.
    pub fn exit_initialization_mode(&mut self) -> Result<Success, ImportError> {
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2ExitInitializationMode)(self.comp) };
        self.check("fmi2ExitInitializationMode", s)
    }

    /// fmi2Terminate.
    pub fn terminate(&mut self) -> Result<Success, ImportError> {
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2Terminate)(self.comp) };
        self.check("fmi2Terminate", s)
    }

    /// fmi2Reset.
    pub fn reset(&mut self) -> Result<Success, ImportError> {
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2Reset)(self.comp) };
        self.check("fmi2Reset", s)
    }

    /// fmi2GetReal.
    pub fn get_real(&mut self, vr: &[u32], out: &mut [f64]) -> Result<Success, ImportError> {
        let n = vr.len().min(out.len());
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2GetReal)(self.comp, vr.as_ptr(), n, out.as_mut_ptr()) };
        self.check("fmi2GetReal", s)
    }

    /// fmi2SetReal.
    pub fn set_real(&mut self, vr: &[u32], values: &[f64]) -> Result<Success, ImportError> {
        let n = vr.len().min(values.len());
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2SetReal)(self.comp, vr.as_ptr(), n, values.as_ptr()) };
        self.check("fmi2SetReal", s)
    }

    /// fmi2GetBoolean.
    pub fn get_boolean(&mut self, vr: &[u32], out: &mut [bool]) -> Result<Success, ImportError> {
        let mut raw = vec![0; vr.len().min(out.len())];
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe {
            (self.fmu.api.fmi2GetBoolean)(self.comp, vr.as_ptr(), raw.len(), raw.as_mut_ptr())
        };
        let r = self.check("fmi2GetBoolean", s)?;
        for (o, v) in out.iter_mut().zip(raw) {
            *o = v != 0;
        }
        Ok(r)
    }

    /// fmi2SetBoolean.
    pub fn set_boolean(&mut self, vr: &[u32], values: &[bool]) -> Result<Success, ImportError> {
        let raw: Vec<fmi2Boolean> = values.iter().map(|&b| fmi2Boolean::from(b)).collect();
        let n = vr.len().min(raw.len());
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2SetBoolean)(self.comp, vr.as_ptr(), n, raw.as_ptr()) };
        self.check("fmi2SetBoolean", s)
    }

    /// fmi2GetInteger.
    pub fn get_integer(&mut self, vr: &[u32], out: &mut [i32]) -> Result<Success, ImportError> {
        let n = vr.len().min(out.len());
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s =
            unsafe { (self.fmu.api.fmi2GetInteger)(self.comp, vr.as_ptr(), n, out.as_mut_ptr()) };
        self.check("fmi2GetInteger", s)
    }

    /// fmi2SetInteger.
    pub fn set_integer(&mut self, vr: &[u32], values: &[i32]) -> Result<Success, ImportError> {
        let n = vr.len().min(values.len());
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s =
            unsafe { (self.fmu.api.fmi2SetInteger)(self.comp, vr.as_ptr(), n, values.as_ptr()) };
        self.check("fmi2SetInteger", s)
    }

    /// fmi2DoStep.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<Success, ImportError> {
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2DoStep)(self.comp, t, h, FMI2_TRUE) };
        self.check("fmi2DoStep", s)
    }

    /// fmi2GetFMUstate into a new state.
    pub fn get_state(&mut self) -> Result<FmuState, ImportError> {
        let mut p: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2GetFMUstate)(self.comp, &mut p) };
        self.check("fmi2GetFMUstate", s)?;
        Ok(FmuState(p))
    }

    /// fmi2SetFMUstate.
    pub fn set_state(&mut self, state: &FmuState) -> Result<Success, ImportError> {
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2SetFMUstate)(self.comp, state.0) };
        self.check("fmi2SetFMUstate", s)
    }

    /// fmi2FreeFMUstate.
    pub fn free_state(&mut self, mut state: FmuState) -> Result<Success, ImportError> {
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2FreeFMUstate)(self.comp, &mut state.0) };
        self.check("fmi2FreeFMUstate", s)
    }

    /// fmi2SerializedFMUstateSize + fmi2SerializeFMUstate.
    pub fn serialize_state(&mut self, state: &FmuState) -> Result<Vec<u8>, ImportError> {
        let mut size = 0usize;
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2SerializedFMUstateSize)(self.comp, state.0, &mut size) };
        self.check("fmi2SerializedFMUstateSize", s)?;
        let mut buf = vec![0u8; size];
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe {
            (self.fmu.api.fmi2SerializeFMUstate)(
                self.comp,
                state.0,
                buf.as_mut_ptr() as *mut fmi2Byte,
                size,
            )
        };
        self.check("fmi2SerializeFMUstate", s)?;
        Ok(buf)
    }

    /// fmi2DeSerializeFMUstate into a new state.
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<FmuState, ImportError> {
        let mut p: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe {
            (self.fmu.api.fmi2DeSerializeFMUstate)(
                self.comp,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut p,
            )
        };
        self.check("fmi2DeSerializeFMUstate", s)?;
        Ok(FmuState(p))
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&mut self) -> Result<f64, ImportError> {
        let mut t = f64::NAN;
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        let s = unsafe { (self.fmu.api.fmi2GetRealStatus)(self.comp, 2, &mut t) };
        self.check("fmi2GetRealStatus", s)?;
        Ok(t)
    }

    /// Raw access for ABI tests: the component pointer and the resolved functions are
    /// deliberately not exposed; misuse goes through [`Instance::raw_call`].
    pub fn raw_call(&mut self, call: RawCall) -> i32 {
        let a = &self.fmu.api;
        let c = self.comp;
        let vr = [0u32];
        let mut r = [0.0f64];
        let mut i = [0i32];
        let mut sp: fmi2String = std::ptr::null();
        let mut st: fmi2Status = 0;
        // SAFETY: comp is a live instance of this FMU (freed only in Drop); every array passed holds the length passed with it and outlives the call
        unsafe {
            match call {
                RawCall::GetRealNull(n) => {
                    (a.fmi2GetReal)(c, std::ptr::null(), n, std::ptr::null_mut())
                }
                RawCall::SetRealNull(n) => {
                    (a.fmi2SetReal)(c, std::ptr::null(), n, std::ptr::null())
                }
                RawCall::GetString => (a.fmi2GetString)(c, vr.as_ptr(), 1, &mut sp),
                RawCall::SetString => (a.fmi2SetString)(c, vr.as_ptr(), 1, &sp),
                RawCall::DirectionalDerivative => (a.fmi2GetDirectionalDerivative)(
                    c,
                    vr.as_ptr(),
                    1,
                    vr.as_ptr(),
                    1,
                    r.as_ptr(),
                    r.as_mut_ptr(),
                ),
                RawCall::SetInputDerivatives => {
                    (a.fmi2SetRealInputDerivatives)(c, vr.as_ptr(), 1, i.as_ptr(), r.as_ptr())
                }
                RawCall::GetOutputDerivatives => {
                    (a.fmi2GetRealOutputDerivatives)(c, vr.as_ptr(), 1, i.as_ptr(), r.as_mut_ptr())
                }
                RawCall::CancelStep => (a.fmi2CancelStep)(c),
                RawCall::GetStatus => (a.fmi2GetStatus)(c, 0, &mut st),
                RawCall::GetIntegerStatus => (a.fmi2GetIntegerStatus)(c, 0, i.as_mut_ptr()),
                RawCall::GetBooleanStatus => (a.fmi2GetBooleanStatus)(c, 3, i.as_mut_ptr()),
                RawCall::GetStringStatus => (a.fmi2GetStringStatus)(c, 1, &mut sp),
                RawCall::DoStep(t, h) => (a.fmi2DoStep)(c, t, h, FMI2_TRUE),
                RawCall::SetFmuStateNull => (a.fmi2SetFMUstate)(c, std::ptr::null_mut()),
                RawCall::GetFmuStateNull => (a.fmi2GetFMUstate)(c, std::ptr::null_mut()),
                RawCall::NullInstance => (a.fmi2DoStep)(std::ptr::null_mut(), 0.0, 0.1, FMI2_TRUE),
                RawCall::DebugLoggingNullCategories(n) => {
                    (a.fmi2SetDebugLogging)(c, FMI2_TRUE, n, std::ptr::null())
                }
            }
        }
    }
}

/// Deliberate misuse for the ABI tests.
#[derive(Debug, Clone, Copy)]
pub enum RawCall {
    /// fmi2GetReal with NULL arrays and this nvr.
    GetRealNull(usize),
    /// fmi2SetReal with NULL arrays and this nvr.
    SetRealNull(usize),
    /// fmi2GetString of vr 0.
    GetString,
    /// fmi2SetString of vr 0.
    SetString,
    /// fmi2GetDirectionalDerivative.
    DirectionalDerivative,
    /// fmi2SetRealInputDerivatives.
    SetInputDerivatives,
    /// fmi2GetRealOutputDerivatives.
    GetOutputDerivatives,
    /// fmi2CancelStep.
    CancelStep,
    /// fmi2GetStatus.
    GetStatus,
    /// fmi2GetIntegerStatus.
    GetIntegerStatus,
    /// fmi2GetBooleanStatus(fmi2Terminated).
    GetBooleanStatus,
    /// fmi2GetStringStatus.
    GetStringStatus,
    /// fmi2DoStep with these arguments.
    DoStep(f64, f64),
    /// fmi2SetFMUstate(NULL).
    SetFmuStateNull,
    /// fmi2GetFMUstate with a NULL out pointer.
    GetFmuStateNull,
    /// fmi2DoStep on a NULL instance.
    NullInstance,
    /// fmi2SetDebugLogging with NULL categories and this count.
    DebugLoggingNullCategories(usize),
}

impl Drop for Instance {
    fn drop(&mut self) {
        // SAFETY: comp came from fmi2Instantiate of this FMU and is freed exactly once
        unsafe { (self.fmu.api.fmi2FreeInstance)(self.comp) };
    }
}
