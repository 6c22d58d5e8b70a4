//! Messages to the host, always as `logger(env, name, status, category, "%s", text)` so a
//! `%` in a text is never read as a format directive. Nothing is printed to stdout/stderr.

use super::ffi::*;
use std::ffi::CString;

/// The log categories every FMU of this crate declares in `modelDescription.xml`, in this
/// order (their descriptions are the FMU's own).
pub const CATEGORIES: [&str; 4] = [
    "logStatusWarning",
    "logStatusError",
    "logStatusFatal",
    "logCalls",
];

/// Index of a category in [`CATEGORIES`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Category {
    /// logStatusWarning.
    Warning = 0,
    /// logStatusError.
    Error = 1,
    /// logStatusFatal.
    Fatal = 2,
    /// logCalls.
    Calls = 3,
}

/// The host's logger with the instance's category filter.
#[derive(Clone)]
pub struct Logger {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    name: CString,
    enabled: [bool; CATEGORIES.len()],
    initial: [bool; CATEGORIES.len()],
}

// SAFETY: the environment pointer is only handed back to the host's logger, which the FMI
// standard lets the host call from the thread that uses the instance.
unsafe impl Send for Logger {}

impl Logger {
    /// A logger for `name`; every category is on except the debug one (logCalls), which
    /// follows `logging_on`.
    pub fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        name: &str,
        logging_on: bool,
    ) -> Self {
        let name = CString::new(name.replace('\0', " ")).unwrap_or_default();
        let enabled = [true, true, true, logging_on];
        Self {
            callback,
            env,
            name,
            enabled,
            initial: enabled,
        }
    }

    /// Back to the filter given at instantiation.
    pub fn reset(&mut self) {
        self.enabled = self.initial;
    }

    /// fmi2SetDebugLogging: switch all categories (none named) or the named ones. Returns
    /// the names that are not categories of this FMU.
    pub fn set_debug_logging(&mut self, on: bool, names: &[&str]) -> Vec<String> {
        if names.is_empty() {
            self.enabled = [on; CATEGORIES.len()];
            return Vec::new();
        }
        let mut unknown = Vec::new();
        for n in names {
            match CATEGORIES.iter().position(|c| c == n) {
                Some(k) => self.enabled[k] = on,
                None => unknown.push((*n).to_owned()),
            }
        }
        unknown
    }

    /// Sends `text` with `status` under `category`. A message that goes with a non-OK
    /// status (fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal) is always sent, whatever
    /// fmi2SetDebugLogging switched off: FMI 2.0 §2.1.3 says the logger "was called" for
    /// each of them, and §2.1.5 makes fmi2SetDebugLogging control *debug* logging. The
    /// category filter applies to the fmi2OK (debug) messages only.
    pub fn log(&self, status: fmi2Status, category: Category, text: &str) {
        let k = category as usize;
        let forced = status != FMI2_OK || matches!(category, Category::Error | Category::Fatal);
        if !(forced || self.enabled[k]) {
            return;
        }
        let Some(cb) = self.callback else { return };
        let cat = CString::new(CATEGORIES[k]).unwrap_or_default();
        let msg = CString::new(text.replace('\0', " ")).unwrap_or_default();
        // SAFETY: the callback was given by the host for this purpose; all strings are
        // valid, zero-terminated and outlive the call; the format is "%s" with one string.
        unsafe {
            cb(
                self.env,
                self.name.as_ptr(),
                status,
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            )
        };
    }

    /// Whether debug messages (logCalls) are on.
    pub fn calls_enabled(&self) -> bool {
        self.enabled[Category::Calls as usize]
    }
}
