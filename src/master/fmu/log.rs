//! Messages an FMU sends to the importer: collected per instance, never a panic, whatever
//! the status value or a NULL instance name or category.

use std::ffi::{c_char, c_int, c_void, CStr};
use std::sync::Mutex;

/// One message from an FMU.
#[derive(Debug, Clone, PartialEq)]
pub struct LogMessage {
    /// fmi2Status as sent (0 OK … 4 Fatal; anything else is kept as sent).
    pub status: i32,
    /// Category (empty if NULL).
    pub category: String,
    /// The formatted text.
    pub text: String,
}

/// The per-instance log: what the C logger's environment points to.
#[repr(C)]
pub struct LogEnv {
    sink: unsafe extern "C" fn(*mut c_void, *const c_char, c_int, *const c_char, *const c_char),
    user: *mut c_void,
    messages: Mutex<Vec<LogMessage>>,
    echo: bool,
}

unsafe extern "C" {
    /// The variadic logger in logger.c.
    pub fn arm26_master_logger(
        env: *mut c_void,
        instance: *const c_char,
        status: c_int,
        category: *const c_char,
        format: *const c_char,
        ...
    );
}

unsafe fn text(p: *const c_char) -> String {
    if p.is_null() {
        String::new()
    } else {
        // SAFETY: p is non-null and zero-terminated (the caller's contract)
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
}

unsafe extern "C" fn sink(
    user: *mut c_void,
    _instance: *const c_char,
    status: c_int,
    category: *const c_char,
    message: *const c_char,
) {
    let _ = std::panic::catch_unwind(|| {
        if user.is_null() {
            return;
        }
        // SAFETY: user is the LogEnv this module allocated, alive while its instance is
        let env = unsafe { &*(user as *const LogEnv) };
        let msg = LogMessage {
            status,
            // SAFETY: the FMU passes zero-terminated strings or NULL (the FMI logger contract)
            category: unsafe { text(category) },
            // SAFETY: the FMU passes zero-terminated strings or NULL (the FMI logger contract)
            text: unsafe { text(message) },
        };
        if env.echo {
            eprintln!("[fmu {}] {}: {}", msg.status, msg.category, msg.text);
        }
        if let Ok(mut m) = env.messages.lock() {
            m.push(msg);
        }
    });
}

impl LogEnv {
    /// A new log; `echo` also prints each message to stderr.
    pub fn new(echo: bool) -> Box<Self> {
        let mut b = Box::new(Self {
            sink,
            user: std::ptr::null_mut(),
            messages: Mutex::new(Vec::new()),
            echo,
        });
        b.user = (&*b as *const LogEnv) as *mut c_void;
        b
    }

    /// Takes the messages received so far.
    pub fn take(&self) -> Vec<LogMessage> {
        self.messages
            .lock()
            .map(|mut m| std::mem::take(&mut *m))
            .unwrap_or_default()
    }
}
