//! The one panic boundary: every exported function with an instance runs its body through
//! [`with_instance`]. A null or foreign instance pointer gives fmi2Error without touching
//! it; a panic is caught, logged, poisons the instance (every later call but
//! fmi2FreeInstance returns fmi2Fatal) and returns fmi2Fatal; the host stays alive.

use super::ffi::*;
use super::instance::{Instance, MAGIC};
use super::logger::Category;
use super::state_machine::{allowed, Call, State};
use std::panic::{catch_unwind, AssertUnwindSafe};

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

/// Runs `f` on the instance behind `c` if `call` is allowed in its state.
pub fn with_instance(
    c: fmi2Component,
    call: Call,
    f: impl FnOnce(&mut Instance) -> fmi2Status,
) -> fmi2Status {
    if c.is_null() {
        return FMI2_ERROR;
    }
    // SAFETY: a non-null fmi2Component is a pointer this library returned from
    // fmi2Instantiate and has not freed (the FMI contract); the magic guards mistakes.
    let inst = unsafe { &mut *(c as *mut Instance) };
    if inst.magic != MAGIC {
        return FMI2_ERROR;
    }
    if inst.core.state == State::Fatal {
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
    if !allowed(call, inst.core.state) {
        let msg = format!(
            "{} is not allowed in state {:?}",
            call.name(),
            inst.core.state
        );
        inst.logger.log(FMI2_ERROR, Category::Error, &msg);
        return FMI2_ERROR;
    }
    match catch_unwind(AssertUnwindSafe(|| f(inst))) {
        Ok(status) => status,
        Err(payload) => {
            inst.core.state = State::Fatal;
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
