//! The one panic boundary: every exported function with an instance runs its body through
//! [`with_instance`]. A null or foreign instance pointer gives fmi2Error without touching
//! it; a call the state machine does not allow is logged and refused; a panic is caught,
//! logged, poisons the instance (every later call but fmi2FreeInstance returns fmi2Fatal)
//! and returns fmi2Fatal; the host stays alive.

use crate::ffi::*;
use crate::logger::{Category, Logger};
use crate::slave::{Context, FmiResult, Slave};
use crate::state_machine::{allowed, Call, State};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// `Instance::magic` of a live instance ("FMI2INST").
pub const INSTANCE_MAGIC: u64 = 0x464d_4932_494e_5354;

/// `Snapshot::magic` of a live FMU state ("FMI2SNAP").
pub const SNAPSHOT_MAGIC: u64 = 0x464d_4932_534e_4150;

/// An instance as the host holds it: the slave with its FMI state and logger.
pub struct Instance<S: Slave> {
    /// Guard against foreign pointers; 0 once freed.
    pub magic: u64,
    /// The host's logger with this instance's category filter.
    pub logger: Logger,
    /// The FMI state.
    pub state: State,
    /// The model.
    pub slave: S,
}

impl<S: Slave> Instance<S> {
    /// Runs a slave method with its context.
    pub fn call<R>(&mut self, f: impl FnOnce(&mut S, &Context) -> R) -> R {
        let cx = Context {
            state: self.state,
            logger: &self.logger,
        };
        f(&mut self.slave, &cx)
    }

    /// The status of `r`; a refusal is logged as `"<call>: <message>"` and moves the
    /// instance to the state it names, if any.
    pub fn report(&mut self, call: &str, r: FmiResult) -> fmi2Status {
        match r {
            Ok(s) => s,
            Err(e) => {
                if let Some(next) = e.next_state {
                    self.state = next;
                }
                self.logger
                    .log(e.status, Category::Error, &format!("{call}: {}", e.message));
                e.status
            }
        }
    }

    /// Logs `message` as an error of `call` and returns fmi2Error.
    pub fn refuse(&self, call: &str, message: &str) -> fmi2Status {
        self.logger
            .log(FMI2_ERROR, Category::Error, &format!("{call}: {message}"));
        FMI2_ERROR
    }
}

/// A saved FMU state, behind an `fmi2FMUstate` pointer.
pub struct Snapshot<S: Slave> {
    /// Guard against foreign pointers; 0 once freed.
    pub magic: u64,
    /// The FMI state it was saved in.
    pub state: State,
    /// The slave's part.
    pub saved: S::Saved,
}

/// The text of a panic payload.
pub fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_owned()
    }
}

/// Panics are caught at the boundary and reported through the host's logger; the default
/// hook would also print them to stderr, which an FMU must not do. The hook belongs to the
/// FMU binary's copy of std, so the host's own panic handling is untouched.
pub fn silence_panic_messages() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| std::panic::set_hook(Box::new(|_| {})));
}

/// The instance behind `c`, if it is a live one of ours.
///
/// # Safety
/// `c` must be null or a pointer this library returned from fmi2Instantiate (the FMI
/// contract); the magic guards mistakes but cannot make a wild pointer safe.
pub unsafe fn instance<'a, S: Slave>(c: fmi2Component) -> Option<&'a mut Instance<S>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: non-null, and by the caller's contract an instance of this library
    let inst = unsafe { &mut *(c as *mut Instance<S>) };
    (inst.magic == INSTANCE_MAGIC).then_some(inst)
}

/// Runs `f` on the instance behind `c` if `call` is allowed in its state.
///
/// # Safety
/// As [`instance`].
pub unsafe fn with_instance<S: Slave>(
    c: fmi2Component,
    call: Call,
    f: impl FnOnce(&mut Instance<S>) -> fmi2Status,
) -> fmi2Status {
    // SAFETY: forwarded contract
    let Some(inst) = (unsafe { instance::<S>(c) }) else {
        return FMI2_ERROR;
    };
    if inst.state == State::Fatal {
        inst.logger.log(
            FMI2_FATAL,
            Category::Fatal,
            &format!(
                "{}: the instance is unusable after an earlier fatal error; free it",
                call.name()
            ),
        );
        return FMI2_FATAL;
    }
    if !allowed(call, inst.state) {
        let msg = format!("{} is not allowed in state {:?}", call.name(), inst.state);
        inst.logger.log(FMI2_ERROR, Category::Error, &msg);
        return FMI2_ERROR;
    }
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(status) => status,
        Err(payload) => {
            inst.state = State::Fatal;
            let msg = format!(
                "{}: internal error (panic: {}); the instance is now unusable",
                call.name(),
                panic_text(payload.as_ref())
            );
            inst.logger.log(FMI2_FATAL, Category::Fatal, &msg);
            FMI2_FATAL
        }
    }
}
