//! FMU states: an in-memory copy of an instance's [`Core`], and its serialized form.
//!
//! Layout (little endian): magic `b"ARM26FMS"`, format version (u32), payload length (u64),
//! payload, FNV-1a 64 checksum of the payload (u64). The payload holds values only: the
//! FMI state, start/stop time, every parameter and input in variable-table order, and the
//! simulation's time, state vector, step proposal and counters. A buffer with a wrong
//! magic, version, length or checksum is rejected, and so is one whose values the setters
//! would refuse (the same checks: `Core::write_setting`, `check_times`, the model's
//! parameter and inertia checks) or whose simulation fails the checks of every
//! fmi2DoStep (`check_physical`: finite state and outputs, bounded joint speeds and
//! angles; the time between the start and the stop time).

use super::instance::{check_physical, check_times, Core, FmiError};
use super::state_machine::State;
use super::variables::{self, Causality, Tables};
use crate::model::{state, Arm26};
use crate::simulation::SavedState;
use crate::solver::Stats;

const MAGIC: &[u8; 8] = b"ARM26FMS";
const VERSION: u32 = 1;

/// A saved FMU state, behind an `fmi2FMUstate` pointer.
pub struct Snapshot {
    /// Guard against foreign pointers.
    pub magic: u64,
    /// The saved part of the instance.
    pub core: Core,
}

/// `Snapshot::magic` of a live snapshot.
pub const SNAPSHOT_MAGIC: u64 = 0x4152_4d32_3653_5441; // "ARM26STA"

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

fn state_code(s: State) -> u8 {
    match s {
        State::Instantiated => 0,
        State::InitializationMode => 1,
        State::StepComplete => 2,
        State::StepFailed => 3,
        State::Terminated => 4,
        State::Fatal => 5,
    }
}

fn state_from(c: u8) -> Option<State> {
    Some(match c {
        0 => State::Instantiated,
        1 => State::InitializationMode,
        2 => State::StepComplete,
        3 => State::StepFailed,
        4 => State::Terminated,
        _ => return None,
    })
}

/// Serializes a core.
pub fn serialize(core: &Core, tables: &Tables) -> Vec<u8> {
    let mut p = Vec::new();
    let f = |p: &mut Vec<u8>, v: f64| p.extend_from_slice(&v.to_le_bytes());
    p.push(state_code(core.state));
    f(&mut p, core.start_time);
    p.push(u8::from(core.stop_time.is_some()));
    f(&mut p, core.stop_time.unwrap_or(0.0));
    let mut cfg = core.config.clone();
    for var in settings(tables) {
        f(
            &mut p,
            variables::read_setting(var, &mut cfg, &core.inputs).unwrap_or(f64::NAN),
        );
    }
    match &core.sim {
        None => p.push(0),
        Some(sim) => {
            p.push(1);
            let s = sim.save();
            f(&mut p, s.t);
            for v in s.x {
                f(&mut p, v);
            }
            f(&mut p, s.h);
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
    let mut out = Vec::with_capacity(p.len() + 28);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&(p.len() as u64).to_le_bytes());
    out.extend_from_slice(&p);
    out.extend_from_slice(&fnv1a(&p).to_le_bytes());
    out
}

/// Parameters and inputs, the variables a snapshot stores.
fn settings(tables: &Tables) -> impl Iterator<Item = &variables::Variable> {
    tables
        .vars()
        .iter()
        .filter(|v| matches!(v.causality, Causality::Parameter | Causality::Input))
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
            .ok_or_else(|| FmiError::error("serialized FMU state is truncated"))?;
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

/// Rebuilds a core from serialized bytes.
pub fn deserialize(bytes: &[u8], tables: &Tables) -> Result<Core, FmiError> {
    let bad = |what: &str| FmiError::error(format!("serialized FMU state rejected: {what}"));
    if bytes.len() < 28 || &bytes[..8] != MAGIC {
        return Err(bad("not an Arm26 FMU state (magic)"));
    }
    let version = u32::from_le_bytes([bytes[8], bytes[9], bytes[10], bytes[11]]);
    if version != VERSION {
        return Err(bad(&format!(
            "format version {version}, expected {VERSION}"
        )));
    }
    let mut len = [0u8; 8];
    len.copy_from_slice(&bytes[12..20]);
    let len = u64::from_le_bytes(len);
    if len != (bytes.len() - 28) as u64 {
        return Err(bad(&format!(
            "payload length {len} does not match the buffer ({} bytes)",
            bytes.len()
        )));
    }
    let payload = &bytes[20..bytes.len() - 8];
    let mut sum = [0u8; 8];
    sum.copy_from_slice(&bytes[bytes.len() - 8..]);
    if u64::from_le_bytes(sum) != fnv1a(payload) {
        return Err(bad("checksum mismatch (corrupt buffer)"));
    }
    let mut r = Reader { b: payload, at: 0 };
    let mut core = Core::new(tables);
    core.state = state_from(r.u8()?).ok_or_else(|| bad("unknown FMI state"))?;
    core.start_time = r.f64()?;
    let has_stop = r.u8()? != 0;
    let stop = r.f64()?;
    core.stop_time = has_stop.then_some(stop);
    check_times(core.start_time, core.stop_time).map_err(|e| bad(&e.message))?;
    // every parameter and input through the setters' checks (finite, in its declared
    // range; a stimulation outside [0, 1] refused, not clamped), then the model's
    for var in settings(tables) {
        let v = r.f64()?;
        if !v.is_finite() {
            return Err(bad(&format!("{} = {v}", var.name)));
        }
        Core::write_setting(var, v, &mut core.config, &mut core.inputs, false)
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
        check_physical(&sim, &ev, tables).map_err(|e| bad(&format!("at t = {t} s {e}")))?;
        core.sim = Some(sim);
    }
    if r.at != payload.len() {
        return Err(bad("trailing bytes"));
    }
    Ok(core)
}
