//! The payload of a serialized FMU state (an instance's [`Core`]); the export crate frames
//! it (magic `b"ARM26FMS"`, format version, length, FMI state, checksum) and refuses a
//! buffer with a wrong frame before this code sees it.
//!
//! Layout (little endian): start/stop time, every parameter and input in variable-table
//! order, and the simulation's time, state vector, step proposal and counters. A payload
//! is rejected when its values are ones the setters would refuse (the same checks: `Core::write_setting`, `check_times`, the model's
//! parameter and inertia checks) or whose simulation fails the checks of every
//! fmi2DoStep (`check_physical`: finite state and outputs, bounded joint speeds and
//! angles; the time between the start and the stop time).

use crate::instance::{check_physical, check_times, Core};
use crate::variables::{self, Causality, Variable};
use arm26_model::model::{state, Arm26};
use arm26_model::simulation::SavedState;
use arm26_model::solver::Stats;
use fmi2_export::FmiError;

/// Opens every serialized Arm26 FMU state.
pub const MAGIC: [u8; 8] = *b"ARM26FMS";
/// Format version of the payload.
pub const VERSION: u32 = 1;

/// Appends the payload of `core` to `p`.
pub fn serialize(core: &Core, p: &mut Vec<u8>) {
    let f = |p: &mut Vec<u8>, v: f64| p.extend_from_slice(&v.to_le_bytes());
    f(p, core.start_time);
    p.push(u8::from(core.stop_time.is_some()));
    f(p, core.stop_time.unwrap_or(0.0));
    for var in settings() {
        f(
            p,
            var.read_setting(&core.config, &core.inputs)
                .unwrap_or(f64::NAN),
        );
    }
    match &core.sim {
        None => p.push(0),
        Some(sim) => {
            p.push(1);
            let s = sim.save();
            f(p, s.t);
            for v in s.x {
                f(p, v);
            }
            f(p, s.h);
            for n in [
                s.stats.rhs,
                s.stats.steps,
                s.stats.rejected,
                s.stats.jacobians,
                s.stats.fallbacks,
            ] {
                p.extend_from_slice(&n.to_le_bytes());
            }
        }
    }
}

/// Parameters and inputs, the variables a snapshot stores.
fn settings() -> impl Iterator<Item = Variable> {
    variables::table().filter(|v| matches!(v.causality(), Causality::Parameter | Causality::Input))
}

struct Reader<'a> {
    b: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], FmiError> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.b.len())
            .ok_or_else(|| FmiError::error("truncated"))?;
        let s = &self.b[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u8(&mut self) -> Result<u8, FmiError> {
        Ok(self.take(1)?[0])
    }
    fn u64(&mut self) -> Result<u64, FmiError> {
        let mut a = [0u8; 8];
        a.copy_from_slice(self.take(8)?);
        Ok(u64::from_le_bytes(a))
    }
    fn f64(&mut self) -> Result<f64, FmiError> {
        Ok(f64::from_bits(self.u64()?))
    }
}

/// Rebuilds a core from a payload; the error says why it is refused.
pub fn deserialize(payload: &[u8]) -> Result<Core, FmiError> {
    let bad = |what: &str| FmiError::error(what.to_owned());
    let mut r = Reader { b: payload, at: 0 };
    let mut core = Core::new();
    core.start_time = r.f64()?;
    let has_stop = r.u8()? != 0;
    let stop = r.f64()?;
    core.stop_time = has_stop.then_some(stop);
    check_times(core.start_time, core.stop_time).map_err(|e| bad(&e.message))?;
    // every parameter and input through the setters' checks (finite, in its declared
    // range; a stimulation outside [0, 1] refused, not clamped), then the model's
    for var in settings() {
        let v = r.f64()?;
        if !v.is_finite() {
            return Err(bad(&format!("{} = {v}", var.name())));
        }
        Core::write_setting(&var, v, &mut core.config, &mut core.inputs, false)
            .map_err(|e| bad(&e.message))?;
    }
    let model = Arm26::new(core.config.params).map_err(|e| bad(&e.to_string()))?;
    if !model.inputs_admissible(&core.inputs) {
        return Err(bad("the extra inertias make a total inertia non-positive"));
    }
    if r.u8()? == 1 {
        let t = r.f64()?;
        let mut x = [0.0; state::N];
        for v in x.iter_mut() {
            *v = r.f64()?;
        }
        let h = r.f64()?;
        let stats = Stats {
            rhs: r.u64()?,
            steps: r.u64()?,
            rejected: r.u64()?,
            jacobians: r.u64()?,
            fallbacks: r.u64()?,
        };
        let saved = SavedState {
            t,
            x,
            inputs: core.inputs,
            h,
            stats,
        };
        // build the simulation from the restored configuration, then put the state back
        let mut probe = core.clone();
        probe.sim = None;
        let mut sim = probe.build_sim().map_err(|e| bad(&e.message))?;
        sim.restore(&saved).map_err(|e| bad(&e.to_string()))?;
        // the time lies where a run can have taken it, and the state passes the checks
        // of every fmi2DoStep (finite outputs, bounded speeds and angles)
        if t < core.start_time
            || core
                .stop_time
                .is_some_and(|s| t > s + 1e-9 * s.abs().max(1.0))
        {
            return Err(bad(&format!(
                "the simulation time {t} s lies before the start time {} s or after the stop time {:?} s",
                core.start_time, core.stop_time
            )));
        }
        let ev = sim.evaluate();
        check_physical(&sim, &ev).map_err(|e| bad(&format!("at t = {t} s {e}")))?;
        core.sim = Some(sim);
    }
    if r.at != payload.len() {
        return Err(bad("trailing bytes"));
    }
    Ok(core)
}
