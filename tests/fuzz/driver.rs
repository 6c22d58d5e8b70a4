//! The generator and its checks. A `Fuzzer` keeps up to a few instances alive at once and,
//! call after call, picks one of them (or none, for the instance-free functions), one of
//! the 34 functions and its arguments, makes the raw call and checks the status, the log
//! and the values against a shadow model of each instance:
//!
//! - the state of the FMI 2.0 CS state machine (`oracle::allowed`): a call the standard
//!   does not allow in that state must return fmi2Error with a log line;
//! - whether an fmi2Error has been returned since the last recovery. The standard lets a
//!   master do little after fmi2Error (§2.1.3: restore a state, reset or free), so the
//!   harness mostly behaves like such a master; part of the time it carries on "beyond
//!   the standard", where the checks rest on the crate's documented contract instead
//!   (refusals leave the instance unchanged; a failed step keeps the state before it);
//! - the parameters, inputs and time it has set, the outputs recorded with each FMU state,
//!   and the finite-output, log and memory invariants.
//!
//! Arguments are valid most of the time (so the instances get deep into a simulation),
//! and otherwise NULL buffers with nvr > 0, nvr = 0, unknown value references, NaN/Inf/
//! huge values, zero/negative/NaN/huge step sizes, communication points off the FMU's
//! time, steps past the stop time, and serialized FMU states that are valid, truncated,
//! extended, bit-flipped, or mutated and re-checksummed (grey-box, after the layout
//! documented in `crates/arm26-fmu/src/snapshot.rs` (the frame: `crates/fmi2-export/src/framing.rs`)). No dangling pointers: the standard does not ask
//! an FMU to survive them.

use super::api::{Api, CallbackChoice, Host, ALLOCATE_CALLS, FREE_CALLS, STEP_FINISHED_CALLS};
use super::model::{Causality, Model, Ty, Var};
use super::oracle::{
    allowed, allowed_after_error, status_name, Basis, Deviation, Func, St, DISCARD, ERROR, FATAL,
    OK, WARNING,
};
use super::rng::Rng;
use arm26::master::fmu::log::LogMessage;
use fmi2_export::ffi::*;
use std::collections::{BTreeMap, VecDeque};
use std::ffi::{c_char, CStr, CString};
use std::fmt::Write as _;
use std::sync::atomic::Ordering;

/// How a run is set up.
#[derive(Debug, Clone)]
pub struct Config {
    pub seed: u64,
    /// Generated calls (the oracle's own probe calls come on top).
    pub calls: u64,
    /// Instances alive at once (at most).
    pub max_instances: usize,
    /// Let some instances be created with the panic test hook (ARM26_FMU_TEST_PANIC):
    /// only when no other thread can call fmi2Instantiate meanwhile.
    pub panic_hook: bool,
    /// Known deviations (but the deliberate ones) fail like violations.
    pub strict: bool,
    /// Print every call to stderr.
    pub trace: bool,
    /// Stop after this many violations.
    pub max_violations: usize,
    /// Stop after this much wall time even if calls remain [s].
    pub max_seconds: Option<f64>,
    /// Longest communication step generated [s] (memory-checker runs keep it short).
    pub max_step: f64,
    /// The `resources/` directory of the unpacked FMU (for fmuResourceLocation).
    pub resources: std::path::PathBuf,
}

/// One broken expectation.
#[derive(Debug, Clone)]
pub struct Violation {
    pub basis: Basis,
    pub seed: u64,
    pub call: u64,
    pub func: Func,
    pub text: String,
    pub trace: Vec<String>,
}

impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(
            f,
            "[{:?}] seed {:#x}, call #{}: {}: {}",
            self.basis,
            self.seed,
            self.call,
            self.func.name(),
            self.text
        )?;
        for t in &self.trace {
            writeln!(f, "      {t}")?;
        }
        Ok(())
    }
}

/// Counts of a run.
#[derive(Debug, Clone)]
pub struct Stats {
    /// Generated calls made.
    pub calls: u64,
    /// Calls the oracle made to check (state probes, size queries, restores).
    pub probes: u64,
    /// Per function, per status (0..=4 = OK..Fatal, 5 = no status: void, string or
    /// pointer results; fmi2Instantiate counts non-NULL as OK and NULL as Error).
    pub per_func: [[u64; 6]; 34],
    /// Generated calls by the state the instance was in (instance-free calls not counted).
    pub per_state: [u64; 5],
    /// Generated calls made while the instance had returned fmi2Error before: as a
    /// standard-conforming master would (diagnostics, restore, reset, free) or beyond.
    pub after_error_conforming: u64,
    pub after_error_beyond: u64,
    pub instances: u64,
    pub fatal_instances: u64,
    pub successful_steps: u64,
    pub failed_steps: u64,
    pub simulated_time: f64,
    pub states_saved: u64,
    pub states_restored: u64,
    pub serialized: u64,
    pub deserialized_ok: u64,
    pub deserialized_refused: u64,
    pub deviations: BTreeMap<Deviation, u64>,
    pub violations: Vec<Violation>,
    pub notes: Vec<String>,
    pub seconds: f64,
    /// Wall time per function [s].
    pub time_per_func: [f64; 34],
    /// The slowest calls: (seconds, description).
    pub slowest: Vec<(f64, String)>,
}

impl Stats {
    fn new() -> Self {
        Self {
            calls: 0,
            probes: 0,
            per_func: [[0; 6]; 34],
            per_state: [0; 5],
            after_error_conforming: 0,
            after_error_beyond: 0,
            instances: 0,
            fatal_instances: 0,
            successful_steps: 0,
            failed_steps: 0,
            simulated_time: 0.0,
            states_saved: 0,
            states_restored: 0,
            serialized: 0,
            deserialized_ok: 0,
            deserialized_refused: 0,
            deviations: BTreeMap::new(),
            violations: Vec::new(),
            notes: Vec::new(),
            seconds: 0.0,
            time_per_func: [0.0; 34],
            slowest: Vec::new(),
        }
    }

    /// Adds another run's counts (threads).
    pub fn merge(&mut self, o: &Stats) {
        self.calls += o.calls;
        self.probes += o.probes;
        for (a, b) in self.per_func.iter_mut().zip(&o.per_func) {
            for (x, y) in a.iter_mut().zip(b) {
                *x += y;
            }
        }
        for (a, b) in self.per_state.iter_mut().zip(&o.per_state) {
            *a += b;
        }
        self.after_error_conforming += o.after_error_conforming;
        self.after_error_beyond += o.after_error_beyond;
        self.instances += o.instances;
        self.fatal_instances += o.fatal_instances;
        self.successful_steps += o.successful_steps;
        self.failed_steps += o.failed_steps;
        self.simulated_time += o.simulated_time;
        self.states_saved += o.states_saved;
        self.states_restored += o.states_restored;
        self.serialized += o.serialized;
        self.deserialized_ok += o.deserialized_ok;
        self.deserialized_refused += o.deserialized_refused;
        for (d, n) in &o.deviations {
            *self.deviations.entry(*d).or_default() += n;
        }
        self.violations.extend(o.violations.iter().cloned());
        for n in &o.notes {
            if !self.notes.contains(n) {
                self.notes.push(n.clone());
            }
        }
        self.seconds = self.seconds.max(o.seconds);
        for (a, b) in self.time_per_func.iter_mut().zip(&o.time_per_func) {
            *a += b;
        }
        self.slowest.extend(o.slowest.iter().cloned());
        self.slowest.sort_by(|a, b| b.0.total_cmp(&a.0));
        self.slowest.truncate(8);
    }

    /// A plain-text report of the run.
    pub fn report(&self) -> String {
        let mut s = String::new();
        let total = self.calls + self.probes;
        let _ = writeln!(
            s,
            "{} FMI calls ({} generated + {} oracle probes) in {:.1} s wall = {:.0} calls/s",
            total,
            self.calls,
            self.probes,
            self.seconds,
            total as f64 / self.seconds.max(1e-9)
        );
        let _ = writeln!(
            s,
            "instances {} (panic-hook fatal {}), steps ok {} failed {}, simulated {:.2} s; \
             FMU states saved {} restored {}, serialized {}, deserialized ok {} refused {}",
            self.instances,
            self.fatal_instances,
            self.successful_steps,
            self.failed_steps,
            self.simulated_time,
            self.states_saved,
            self.states_restored,
            self.serialized,
            self.deserialized_ok,
            self.deserialized_refused
        );
        let _ = writeln!(
            s,
            "generated calls by state: {}; after an fmi2Error: {} as a conforming master, {} beyond the standard",
            St::ALL
                .iter()
                .zip(self.per_state)
                .map(|(st, n)| format!("{st:?} {n}"))
                .collect::<Vec<_>>()
                .join(", "),
            self.after_error_conforming,
            self.after_error_beyond
        );
        let _ = writeln!(
            s,
            "{:<30} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9}",
            "function", "calls", "OK", "Warning", "Discard", "Error", "Fatal", "n/a", "wall s"
        );
        for f in Func::ALL {
            let c = &self.per_func[f.index()];
            let _ = writeln!(
                s,
                "{:<30} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9} {:>9.2}",
                f.name(),
                c.iter().sum::<u64>(),
                c[0],
                c[1],
                c[2],
                c[3],
                c[4],
                c[5],
                self.time_per_func[f.index()]
            );
        }
        for (t, d) in &self.slowest {
            let _ = writeln!(s, "slow call {t:.3} s: {d}");
        }
        for d in Deviation::ALL {
            let _ = writeln!(
                s,
                "known deviation seen {:>7}x{}: {}",
                self.deviations.get(&d).copied().unwrap_or(0),
                if d.deliberate() { " (deliberate)" } else { "" },
                d.describe()
            );
        }
        for n in &self.notes {
            let _ = writeln!(s, "note: {n}");
        }
        let _ = writeln!(s, "violations: {}", self.violations.len());
        for v in &self.violations {
            let _ = write!(s, "{v}");
        }
        s
    }
}

/// What the oracle believes about one instance (or holds for an FMU state).
#[derive(Debug, Clone)]
struct Shadow {
    state: St,
    /// An fmi2Error was returned since the last Instantiate/Reset/restore of a clean
    /// state: the standard's "error" state.
    errored: bool,
    /// Current time, if known.
    time: Option<f64>,
    /// Stop time: Some(None) = none defined, None = unknown.
    stop: Option<Option<f64>>,
    /// Value of every parameter and input by index in `Model::vars` (None: unknown).
    values: Vec<Option<f64>>,
    /// Restored from a mutated (re-checksummed) serialization: anything may be refused.
    crafted: bool,
    /// A step with valid arguments from here failed (a stiff or runaway configuration,
    /// which costs seconds per try): the harness steps it rarely and briefly, for
    /// throughput only.
    hard: bool,
}

impl Shadow {
    fn initial(m: &Model) -> Self {
        Self {
            state: St::Instantiated,
            errored: false,
            time: Some(0.0),
            stop: Some(None),
            values: m
                .vars
                .iter()
                .map(|v| if v.is_setting() { v.start } else { None })
                .collect(),
            crafted: false,
            hard: false,
        }
    }
}

struct Slot {
    id: u64,
    comp: fmi2Component,
    host: Host,
    _name: Option<CString>,
    sh: Shadow,
    fatal: bool,
    hook: bool,
    /// Per variable (index in `Model::vars`): whether the FMU has warned of a clamp of it in
    /// this run (None: unknown). Only the first clamp of a stimulation after
    /// fmi2Instantiate or fmi2Reset warns; FMU states do not save it.
    clamp_warned: Vec<Option<bool>>,
}

/// An FMU state the harness holds.
struct Saved {
    ptr: fmi2FMUstate,
    /// Where it came from (fmi2GetFMUstate, or the kind of deserialized buffer).
    origin: &'static str,
    sh: Shadow,
    /// Bits of the probe outputs at the time it was saved.
    probe: Option<Vec<u64>>,
}

#[derive(Clone)]
enum Expect {
    /// Bytes fmi2SerializeFMUstate wrote: must be accepted.
    Valid(Shadow, Option<Vec<u64>>),
    /// Mutated and re-checksummed: accepted or refused; if accepted, this is what is known.
    Maybe(Shadow),
    /// Must be refused.
    Reject,
}

#[derive(Clone)]
struct Blob {
    bytes: Vec<u8>,
    expect: Expect,
    what: &'static str,
}

/// Where things are in a serialized state, as `crates/arm26-fmu/src/snapshot.rs` (the frame: `crates/fmi2-export/src/framing.rs`) documents it:
/// magic (8), version (u32), payload length (u64), payload, FNV-1a 64 of the payload; the
/// payload starts with the FMI state (u8), start time, has-stop (u8), stop time, then one
/// f64 per parameter and input, then a has-simulation flag and the simulation.
#[derive(Debug, Clone, Copy)]
struct Layout {
    n_settings: usize,
}

const HEADER: usize = 20;
const MAGIC: &[u8; 8] = b"ARM26FMS";

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

fn reseal(version: u32, payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(payload.len() + 28);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&version.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(payload);
    out.extend_from_slice(&fnv1a(payload).to_le_bytes());
    out
}

impl Layout {
    /// The payload of `b` if it follows the documented layout with `n` settings.
    fn payload(b: &[u8], n: usize) -> Option<&[u8]> {
        if b.len() < 28 || &b[..8] != MAGIC || b[8..12] != 1u32.to_le_bytes() {
            return None;
        }
        let len = u64::from_le_bytes(b[12..20].try_into().ok()?);
        if len != (b.len() - 28) as u64 {
            return None;
        }
        let p = &b[HEADER..b.len() - 8];
        if u64::from_le_bytes(b[b.len() - 8..].try_into().ok()?) != fnv1a(p) {
            return None;
        }
        let flag_at = 18 + 8 * n;
        let ok = match p.get(flag_at) {
            Some(0) => p.len() == flag_at + 1,
            // t, x[N], h, five u64 counters
            Some(1) => p.len() > flag_at + 1 + 56 && (p.len() - flag_at - 1 - 56) % 8 == 0,
            _ => false,
        };
        ok.then_some(p)
    }
    fn flag_at(&self) -> usize {
        18 + 8 * self.n_settings
    }
}

/// Values that break careless code.
const SPECIAL: [f64; 14] = [
    f64::NAN,
    f64::INFINITY,
    f64::NEG_INFINITY,
    1e300,
    -1e300,
    0.0,
    -0.0,
    5e-324,
    -5e-324,
    f64::MAX,
    f64::MIN,
    1e-300,
    -1.0,
    1e15,
];

/// Value sets of the model the generator draws from.
struct Sets {
    /// The independent variable, if the model declares one.
    time: Option<u32>,
    outputs: Vec<u32>,
    inputs: Vec<u32>,
    params: Vec<u32>,
    bools: Vec<u32>,
    /// The probe: joint angles and velocities, activations.
    probe: Vec<u32>,
    /// A stimulation input (for the state probe after a failed step).
    stim: u32,
}

/// What the pre-call state was, for the checks after the call.
#[derive(Debug, Clone, Copy)]
struct Pre {
    k: Option<usize>,
    f: Func,
    state: St,
    errored: bool,
    fatal: bool,
    allowed: bool,
    logs: bool,
    crafted: bool,
}

/// Outcome class of one value in a set call.
#[derive(Debug, Clone, Copy, PartialEq)]
enum SetClass {
    /// Must be accepted as is.
    Take,
    /// Must be accepted clamped with a warning, or refused.
    ClampOrRefuse(f64),
    /// Accepted or refused (model validation the harness does not replicate).
    Maybe,
    /// Must be refused.
    Refuse,
}

pub struct Fuzzer<'a> {
    api: &'a Api,
    m: &'a Model,
    cfg: Config,
    rng: Rng,
    sets: Sets,
    slots: Vec<Slot>,
    pool: Vec<Saved>,
    blobs: Vec<Blob>,
    layout: Option<Layout>,
    /// The serialized layout was not as documented: no grey-box mutations.
    layout_broken: bool,
    /// FMI state code in the payload → state, as learned from valid serializations.
    codes: [Option<St>; 256],
    stats: Stats,
    trace: VecDeque<String>,
    next_id: u64,
    /// This call gets valid arguments (for the state the oracle believes the instance in).
    valid: bool,
    resources: CString,
    guid: CString,
    started: std::time::Instant,
    step_finished_at_start: usize,
    /// When the call being made started (set by `pre`).
    call_started: std::cell::Cell<std::time::Instant>,
    /// Probe outputs of states a valid step from which failed (restored states come back).
    hard_probes: Vec<Vec<u64>>,
}

/// Marker for calls without a status (void, string and pointer results).
/// The documented bounds of every successful step (README "Extreme inputs",
/// `crates/arm26-fmu/src/instance.rs`), written out here so the oracle does not read the crate's.
const MAX_JOINT_SPEED: f64 = 1e3;
const MAX_JOINT_ANGLE: f64 = 1e6;

const NONE: i32 = i32::MIN;
const POOL_MAX: usize = 12;
const BLOBS_MAX: usize = 16;
const TRACE_LEN: usize = 24;
/// Share of the calls after an fmi2Error made beyond what the standard lets a master do.
const P_BEYOND: f64 = 0.4;

fn same(a: f64, b: f64) -> bool {
    a == b || (a.is_nan() && b.is_nan())
}

fn fmt_vals(v: &[f64]) -> String {
    if v.len() <= 4 {
        format!("{v:?}")
    } else {
        format!("[{:?}, {:?}, … {} values]", v[0], v[1], v.len())
    }
}

impl<'a> Fuzzer<'a> {
    pub fn new(api: &'a Api, m: &'a Model, cfg: Config, corpus: &[(String, Vec<u8>)]) -> Self {
        let by_name = |suffix: &str| {
            m.vars
                .iter()
                .filter(|v| v.ty == Ty::Real && v.name.ends_with(suffix))
                .map(|v| v.vr)
                .collect::<Vec<_>>()
        };
        // no time: the model declares none (it is implicit); [`Self::probe_bits`] adds
        // fmi2LastSuccessfulTime
        let mut probe = by_name(".angle");
        probe.extend(by_name(".velocity"));
        probe.extend(by_name(".activation"));
        let stim = m
            .vars
            .iter()
            .find(|v| v.causality == Causality::Input && v.min == Some(0.0) && v.max == Some(1.0))
            .map_or(1, |v| v.vr);
        let sets = Sets {
            time: m.time_vr(),
            outputs: m.of(Ty::Real, |v| v.causality == Causality::Output),
            inputs: m.of(Ty::Real, |v| v.causality == Causality::Input),
            params: m.of(Ty::Real, |v| v.causality == Causality::Parameter),
            bools: m.of(Ty::Boolean, |_| true),
            probe,
            stim,
        };
        let uri = format!("file://{}", cfg.resources.display());
        let blobs = corpus
            .iter()
            .filter(|(name, _)| name.starts_with("reject-"))
            .map(|(_, b)| Blob {
                bytes: b.clone(),
                expect: Expect::Reject,
                what: "corpus",
            })
            .collect();
        Self {
            api,
            m,
            rng: Rng::new(cfg.seed),
            sets,
            slots: Vec::new(),
            pool: Vec::new(),
            blobs,
            layout: None,
            layout_broken: false,
            codes: [None; 256],
            stats: Stats::new(),
            trace: VecDeque::new(),
            next_id: 0,
            valid: true,
            resources: CString::new(uri).unwrap_or_default(),
            guid: CString::new(m.guid.clone()).unwrap_or_default(),
            started: std::time::Instant::now(),
            step_finished_at_start: STEP_FINISHED_CALLS.load(Ordering::Relaxed),
            call_started: std::cell::Cell::new(std::time::Instant::now()),
            hard_probes: Vec::new(),
            cfg,
        }
    }

    /// Runs the configured number of calls, cleans up, and returns the counts.
    pub fn run(mut self) -> Stats {
        self.started = std::time::Instant::now();
        while self.stats.calls < self.cfg.calls
            && self.stats.violations.len() < self.cfg.max_violations
        {
            self.one();
            if let Some(limit) = self.cfg.max_seconds {
                if self.stats.calls % 256 == 0 && self.started.elapsed().as_secs_f64() > limit {
                    self.note(format!(
                        "stopped by the time limit of {limit} s after {} of {} generated calls",
                        self.stats.calls, self.cfg.calls
                    ));
                    break;
                }
            }
        }
        self.cleanup();
        self.stats.seconds = self.started.elapsed().as_secs_f64();
        self.stats
    }

    // ------------------------------------------------------------------ bookkeeping

    fn violate(&mut self, pre: &Pre, basis: Basis, text: String) {
        // after an fmi2Error the standard no longer binds the FMU: what is still checked
        // is the crate's own contract
        let basis = if pre.errored && matches!(basis, Basis::Standard | Basis::Checklist) {
            Basis::Contract
        } else {
            basis
        };
        let state = pre
            .k
            .map(|_| {
                format!(
                    "[{:?}{}] ",
                    pre.state,
                    if pre.errored { ", after Error" } else { "" }
                )
            })
            .unwrap_or_default();
        self.stats.violations.push(Violation {
            basis,
            seed: self.cfg.seed,
            call: self.stats.calls,
            func: pre.f,
            text: format!("{state}{text}"),
            trace: self.trace.iter().cloned().collect(),
        });
    }

    fn check(&mut self, pre: &Pre, ok: bool, basis: Basis, text: impl FnOnce() -> String) {
        if !ok {
            let t = text();
            self.violate(pre, basis, t);
        }
    }

    fn deviation(&mut self, pre: &Pre, d: Deviation) {
        *self.stats.deviations.entry(d).or_default() += 1;
        if self.cfg.strict && !d.deliberate() {
            self.violate(
                pre,
                Basis::Standard,
                format!("known deviation: {}", d.describe()),
            );
        }
    }

    fn note(&mut self, n: String) {
        if !self.stats.notes.contains(&n) {
            self.stats.notes.push(n);
        }
    }

    fn pre(&self, k: Option<usize>, f: Func) -> Pre {
        self.call_started.set(std::time::Instant::now());
        match k {
            Some(k) => {
                let s = &self.slots[k];
                Pre {
                    k: Some(k),
                    f,
                    state: s.sh.state,
                    errored: s.sh.errored,
                    fatal: s.fatal,
                    allowed: allowed(f, s.sh.state),
                    logs: s.host.choice.logs(),
                    crafted: s.sh.crafted,
                }
            }
            None => Pre {
                k: None,
                f,
                state: St::Instantiated,
                errored: false,
                fatal: false,
                allowed: true,
                logs: false,
                crafted: false,
            },
        }
    }

    /// Records a finished call; the generic checks: status range, fatal handling, the
    /// state table, the log. Returns the messages of the call.
    fn post(&mut self, pre: &Pre, status: i32, probe: bool, desc: String) -> Vec<LogMessage> {
        let col = match status {
            0..=4 => status as usize,
            _ => 5,
        };
        if probe {
            self.stats.probes += 1;
        } else {
            self.stats.calls += 1;
            if pre.k.is_some() {
                self.stats.per_state[pre.state as usize] += 1;
            }
        }
        self.stats.per_func[pre.f.index()][col] += 1;
        let dt = self.call_started.get().elapsed().as_secs_f64();
        self.stats.time_per_func[pre.f.index()] += dt;
        let slow = self.stats.slowest.len() < 8 || dt > self.stats.slowest[7].0;
        let line = format!(
            "{}{} {} -> {}",
            if probe { "  probe " } else { "" },
            pre.k
                .map(|k| format!("#{}", self.slots[k].id))
                .unwrap_or_else(|| "-".into()),
            desc,
            status_name(status)
        );
        if self.cfg.trace {
            eprintln!("{line}");
        }
        let msgs = pre.k.map(|k| self.slots[k].host.take()).unwrap_or_default();
        if slow {
            let why = msgs.first().map(|m| m.text.as_str()).unwrap_or("");
            self.stats.slowest.push((
                dt,
                format!(
                    "seed {:#x} call #{}: {line} {why}",
                    self.cfg.seed, self.stats.calls
                ),
            ));
            self.stats.slowest.sort_by(|a, b| b.0.total_cmp(&a.0));
            self.stats.slowest.truncate(8);
        }
        if self.trace.len() == TRACE_LEN {
            self.trace.pop_front();
        }
        self.trace.push_back(line);
        let Some(k) = pre.k else {
            return Vec::new();
        };
        if self.cfg.trace {
            for m in &msgs {
                eprintln!("        log [{}] {}: {}", m.status, m.category, m.text);
            }
        }
        if status != NONE {
            self.check(pre, (0..=4).contains(&status), Basis::Standard, || {
                format!("status {status} is not an fmi2Status a synchronous FMU may return")
            });
        }
        for m in &msgs {
            let cat_ok = self.m.categories.contains(&m.category);
            self.check(
                pre,
                cat_ok && (0..=4).contains(&m.status) && !m.text.is_empty(),
                Basis::Checklist,
                || format!("log message with undeclared category, bad status or no text: {m:?}"),
            );
        }
        let logged = |s: i32| msgs.iter().any(|m| m.status == s);
        if pre.fatal {
            let freeing = pre.f == Func::FreeInstance;
            self.check(pre, freeing || status == FATAL, Basis::Contract, || {
                "a poisoned instance must answer fmi2Fatal".into()
            });
        } else if status == FATAL {
            let hooked = self.slots[k].hook && pre.f == Func::DoStep;
            self.check(pre, hooked, Basis::Invariant, || {
                format!(
                    "fmi2Fatal: a panic reached the boundary: {:?}",
                    msgs.iter().map(|m| &m.text).collect::<Vec<_>>()
                )
            });
            self.slots[k].fatal = true;
            self.stats.fatal_instances += 1;
        } else if !pre.allowed && status != NONE {
            self.check(pre, status == ERROR, Basis::Checklist, || {
                format!(
                    "not allowed in {:?} (FMI 2.0 §4.2.4): must return fmi2Error",
                    pre.state
                )
            });
        }
        // whatever fmi2SetDebugLogging switched off: the categories filter debug messages
        // only (FMI 2.0 §2.1.5), a non-OK status always comes with its message (§2.1.3)
        if pre.logs && status >= WARNING && (0..=4).contains(&status) && !logged(status) {
            self.violate(
                pre,
                Basis::Standard,
                format!(
                    "returned {} without a log message of that status (FMI 2.0 §2.1.3)",
                    status_name(status)
                ),
            );
        }
        let worst = msgs.iter().map(|m| m.status).max().unwrap_or(OK);
        self.check(pre, worst <= status.max(OK), Basis::Invariant, || {
            format!(
                "logged a {} message but returned {}",
                status_name(worst),
                status_name(status)
            )
        });
        if status == ERROR && !pre.fatal {
            self.slots[k].sh.errored = true;
        }
        msgs
    }

    // ------------------------------------------------------------------ the main loop

    fn one(&mut self) {
        self.valid = self.rng.chance(0.8);
        let n = self.slots.len();
        if n == 0 || (n < self.cfg.max_instances && self.rng.chance(0.004)) {
            return self.instantiate();
        }
        if self.rng.chance(0.004) {
            let f = *self.rng.pick(&[
                Func::GetTypesPlatform,
                Func::GetVersion,
                Func::FreeInstance,
                Func::DoStep,
                Func::GetReal,
            ]);
            return self.null_instance(f);
        }
        let k = self.rng.below(n);
        if self.slots[k].fatal && self.rng.chance(0.4) {
            return self.free_instance(k);
        }
        let sh = &self.slots[k].sh;
        let conforming_only = sh.errored && !self.rng.chance(P_BEYOND);
        if sh.errored {
            if conforming_only {
                self.stats.after_error_conforming += 1;
            } else {
                self.stats.after_error_beyond += 1;
            }
        }
        let w = self.weights(k, conforming_only);
        let f = Func::ALL[self.rng.weighted(&w)];
        if f == Func::SetReal && self.slots[k].sh.state == St::StepComplete && self.rng.chance(0.03)
        {
            // a finite but enormous torque: the next step fails fast (StepFailed)
            let bomb = self.torque_bomb();
            return self.set_real_with(k, Some(bomb));
        }
        self.dispatch(k, f);
    }

    fn torque_bomb(&mut self) -> (Vec<u32>, Vec<f64>) {
        let m: &Model = self.m;
        let torques: Vec<u32> = m.of(Ty::Real, |v| v.name.ends_with("external_torque"));
        let vr = *self.rng.pick(&torques);
        (
            vec![vr],
            vec![if self.rng.chance(0.5) { 1e200 } else { -1e200 }],
        )
    }

    fn weights(&self, k: usize, conforming_only: bool) -> [u32; 34] {
        let s = &self.slots[k];
        let mut w = [0u32; 34];
        let base: [(Func, u32); 34] = [
            (Func::GetTypesPlatform, 3),
            (Func::GetVersion, 3),
            (Func::SetDebugLogging, 15),
            (Func::Instantiate, 0),
            (Func::FreeInstance, 4),
            (Func::SetupExperiment, 20),
            (Func::EnterInitializationMode, 20),
            (Func::ExitInitializationMode, 20),
            (Func::Terminate, 5),
            (Func::Reset, 6),
            (Func::GetReal, 120),
            (Func::GetInteger, 8),
            (Func::GetBoolean, 20),
            (Func::GetString, 8),
            (Func::SetReal, 110),
            (Func::SetInteger, 8),
            (Func::SetBoolean, 15),
            (Func::SetString, 8),
            (Func::GetFmuState, 30),
            (Func::SetFmuState, 25),
            (Func::FreeFmuState, 20),
            (Func::SerializedFmuStateSize, 12),
            (Func::SerializeFmuState, 25),
            (Func::DeSerializeFmuState, 40),
            (Func::GetDirectionalDerivative, 4),
            (Func::SetRealInputDerivatives, 4),
            (Func::GetRealOutputDerivatives, 4),
            (Func::DoStep, if s.sh.hard { 15 } else { 150 }),
            (Func::CancelStep, 4),
            (Func::GetStatus, 4),
            (Func::GetRealStatus, 8),
            (Func::GetIntegerStatus, 4),
            (Func::GetBooleanStatus, 6),
            (Func::GetStringStatus, 4),
        ];
        for (f, x) in base {
            w[f.index()] = x;
        }
        let boost = |w: &mut [u32; 34], f: Func, by: u32| w[f.index()] *= by;
        match s.sh.state {
            St::Instantiated => {
                boost(&mut w, Func::SetupExperiment, 2);
                boost(&mut w, Func::EnterInitializationMode, 3);
            }
            St::InitializationMode => boost(&mut w, Func::ExitInitializationMode, 4),
            St::StepComplete if s.sh.hard => {}
            St::StepComplete => boost(&mut w, Func::DoStep, 3),
            St::StepFailed => {
                boost(&mut w, Func::Reset, 4);
                boost(&mut w, Func::SetFmuState, 3);
                boost(&mut w, Func::Terminate, 3);
            }
            St::Terminated => {
                boost(&mut w, Func::Reset, 6);
                boost(&mut w, Func::FreeInstance, 3);
            }
        }
        // calls the state does not allow: still made, but rarer
        for f in Func::ALL {
            if !allowed(f, s.sh.state) {
                w[f.index()] = (w[f.index()] / 8).max(1);
            }
        }
        if s.sh.state != St::Instantiated && s.sh.state != St::InitializationMode {
            // every Boolean is a fixed parameter
            w[Func::SetBoolean.index()] = (w[Func::SetBoolean.index()] / 8).max(1);
        }
        if s.fatal {
            boost(&mut w, Func::FreeInstance, 20);
        }
        if conforming_only {
            for f in Func::ALL {
                if !allowed_after_error(f) {
                    w[f.index()] = 0;
                }
            }
            boost(&mut w, Func::Reset, 2);
            boost(&mut w, Func::SetFmuState, 6);
        }
        w
    }

    fn dispatch(&mut self, k: usize, f: Func) {
        match f {
            Func::GetTypesPlatform | Func::GetVersion => self.platform_strings(f),
            Func::SetDebugLogging => self.set_debug_logging(k),
            Func::Instantiate => self.instantiate(),
            Func::FreeInstance => self.free_instance(k),
            Func::SetupExperiment => self.setup_experiment(k),
            Func::EnterInitializationMode
            | Func::ExitInitializationMode
            | Func::Terminate
            | Func::Reset => self.transition(k, f),
            Func::GetReal => {
                self.get_real_of(k, None, false);
            }
            Func::GetBoolean => self.get_boolean(k),
            Func::GetInteger | Func::GetString => self.get_none(k, f),
            Func::SetReal => self.set_real(k),
            Func::SetBoolean => self.set_boolean(k),
            Func::SetInteger | Func::SetString => self.set_none(k, f),
            Func::GetFmuState => self.get_fmu_state(k),
            Func::SetFmuState => self.set_fmu_state(k),
            Func::FreeFmuState => self.free_fmu_state(k),
            Func::SerializedFmuStateSize => self.serialized_size(k),
            Func::SerializeFmuState => self.serialize(k),
            Func::DeSerializeFmuState => self.deserialize(k),
            Func::GetDirectionalDerivative
            | Func::SetRealInputDerivatives
            | Func::GetRealOutputDerivatives
            | Func::CancelStep => self.unsupported(k, f),
            Func::DoStep => self.do_step(k),
            Func::GetStatus
            | Func::GetRealStatus
            | Func::GetIntegerStatus
            | Func::GetBooleanStatus
            | Func::GetStringStatus => self.status_query(k, f),
        }
    }

    // ------------------------------------------------------------------ instances

    fn platform_strings(&mut self, f: Func) {
        let pre = self.pre(None, f);
        // SAFETY: no arguments; the result is a static string of the library
        let p = unsafe {
            if f == Func::GetVersion {
                (self.api.fmi2GetVersion)()
            } else {
                (self.api.fmi2GetTypesPlatform)()
            }
        };
        // SAFETY: p is non-null and the FMU's static, zero-terminated string
        let s = (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned());
        self.post(&pre, NONE, false, format!("{}()", f.name()));
        let want = if f == Func::GetVersion {
            "2.0"
        } else {
            "default"
        };
        self.check(&pre, s.as_deref() == Some(want), Basis::Standard, || {
            format!("returned {s:?}, the standard says {want:?} (FMI 2.0 §2.1.4)")
        });
    }

    fn null_instance(&mut self, f: Func) {
        let pre = self.pre(None, f);
        let null = std::ptr::null_mut();
        // SAFETY: a NULL instance must be refused without a dereference
        let status = unsafe {
            match f {
                Func::GetTypesPlatform | Func::GetVersion => return self.platform_strings(f),
                Func::FreeInstance => {
                    (self.api.fmi2FreeInstance)(null);
                    NONE
                }
                Func::DoStep => (self.api.fmi2DoStep)(null, 0.0, 1e-3, FMI2_TRUE),
                _ => {
                    let vr = [self.sets.time.unwrap_or(0)];
                    let mut out = [0.0];
                    (self.api.fmi2GetReal)(null, vr.as_ptr(), 1, out.as_mut_ptr())
                }
            }
        };
        self.post(&pre, status, false, format!("{}(NULL, …)", f.name()));
        if f != Func::FreeInstance {
            self.check(&pre, status == ERROR, Basis::Checklist, || {
                "a NULL instance must give fmi2Error (checklist §7.6)".into()
            });
        }
    }

    fn instantiate(&mut self) {
        let pre = self.pre(None, Func::Instantiate);
        let bad = if self.valid { 0 } else { 1 };
        let r = &mut self.rng;
        let choice = CallbackChoice {
            present: bad == 0 || r.chance(0.8),
            logger: bad == 0 || r.chance(0.8),
            memory: r.chance(0.8),
            step_finished: r.chance(0.5),
            environment: bad == 0 || r.chance(0.9),
        };
        let id = self.next_id;
        self.next_id += 1;
        // instance name: ordinary, with printf directives, empty, NULL, not UTF-8
        let name_kind = r.weighted(&[82, 6, 4, 20 * bad, 20 * bad]);
        let name: Option<CString> = match name_kind {
            0 => Some(CString::new(format!("fuzz{id}")).unwrap_or_default()),
            1 => Some(CString::new(format!("fz%s%n%d%p{id}")).unwrap_or_default()),
            2 => Some(CString::default()),
            3 => None,
            _ => Some(CString::new(vec![b'f', 0xff, 0xfe, b'z']).unwrap_or_default()),
        };
        let name_valid = matches!(name_kind, 0..=2);
        let ty = match r.weighted(&[90, 10 * bad, 10 * bad, 5 * bad]) {
            0 => FMI2_COSIMULATION,
            1 => 0,
            2 => 2,
            _ => r.u64() as i32,
        };
        let guid_kind = r.weighted(&[88, 10 * bad, 10 * bad, 5 * bad, 10 * bad]);
        let guid: Option<CString> = match guid_kind {
            0 => Some(self.guid.clone()),
            1 => {
                let mut g = self.m.guid.clone().into_bytes();
                let i = 1 + r.below(g.len().saturating_sub(2).max(1));
                g[i] = if g[i] == b'0' { b'1' } else { b'0' };
                Some(CString::new(g).unwrap_or_default())
            }
            2 => None,
            3 => Some(CString::default()),
            _ => Some(CString::new(self.m.guid.to_uppercase()).unwrap_or_default()),
        };
        let guid_valid =
            guid_kind == 0 || (guid_kind == 4 && self.m.guid.to_uppercase() == self.m.guid);
        let resource_kind = r.weighted(&[60, 20, 10, 10]);
        let bad_uri = c"file:///nonexistent dir%20/%s%n/";
        let junk_uri = c"\x01\x02 not a uri";
        let resource: *const c_char = match resource_kind {
            0 => self.resources.as_ptr(),
            1 => std::ptr::null(),
            2 => bad_uri.as_ptr(),
            _ => junk_uri.as_ptr(),
        };
        let visible = *r.pick(&[0, 1, 2, -1]);
        let logging_on = *r.pick(&[0, 1, 1, 7]);
        let everything_valid =
            choice.present && choice.logger && name_valid && ty == FMI2_COSIMULATION && guid_valid;
        // drawn either way, so that runs with and without the hook share their stream
        let hook_draw = self.rng.chance(0.03);
        let hook = self.cfg.panic_hook && everything_valid && hook_draw;
        let host = Host::new(choice);
        if hook {
            // SAFETY: FMU_LOCK is held by the test and no other thread runs the FMU
            unsafe { std::env::set_var("ARM26_FMU_TEST_PANIC", "1") };
        }
        // SAFETY: every pointer is NULL or valid for the call; host and name outlive the
        // instance (they are kept in its slot)
        let comp = unsafe {
            (self.api.fmi2Instantiate)(
                name.as_ref().map_or(std::ptr::null(), |c| c.as_ptr()),
                ty,
                guid.as_ref().map_or(std::ptr::null(), |c| c.as_ptr()),
                resource,
                host.functions(),
                visible,
                logging_on,
            )
        };
        if hook {
            // SAFETY: as above
            unsafe { std::env::remove_var("ARM26_FMU_TEST_PANIC") };
        }
        let status = if comp.is_null() { ERROR } else { OK };
        let desc = format!(
            "fmi2Instantiate(name {name_kind}, type {ty}, guid {guid_kind}, uri {resource_kind}, {choice:?}, visible {visible}, loggingOn {logging_on}{})",
            if hook { ", panic hook" } else { "" }
        );
        self.post(&pre, status, false, desc);
        let msgs = host.take();
        let must_fail = ty != FMI2_COSIMULATION || !guid_valid;
        if comp.is_null() {
            self.check(&pre, !everything_valid, Basis::Standard, || {
                format!(
                    "valid arguments, but NULL: {:?}",
                    msgs.iter().map(|m| &m.text).collect::<Vec<_>>()
                )
            });
            if choice.logs() {
                self.check(
                    &pre,
                    msgs.iter().any(|m| m.status == ERROR),
                    Basis::Checklist,
                    || "NULL without an error message (checklist §7.2)".into(),
                );
            }
            return;
        }
        self.check(&pre, !must_fail, Basis::Checklist, || {
            "a wrong fmuType or GUID must give NULL (checklist §7.2)".into()
        });
        self.stats.instances += 1;
        self.slots.push(Slot {
            id,
            comp,
            host,
            _name: name,
            sh: Shadow::initial(self.m),
            fatal: false,
            hook,
            clamp_warned: vec![Some(false); self.m.vars.len()],
        });
    }

    fn free_instance(&mut self, k: usize) {
        let pre = self.pre(Some(k), Func::FreeInstance);
        let comp = self.slots[k].comp;
        // SAFETY: comp is live and freed exactly once (the slot goes away below)
        unsafe { (self.api.fmi2FreeInstance)(comp) };
        self.post(&pre, NONE, false, "fmi2FreeInstance()".into());
        self.slots.swap_remove(k);
    }

    fn set_debug_logging(&mut self, k: usize) {
        let pre = self.pre(Some(k), Func::SetDebugLogging);
        let on: fmi2Boolean = *self.rng.pick(&[0, 1, 1, 2, -1]);
        let mut names: Vec<Option<CString>> = Vec::new();
        let bad = if self.valid { 0 } else { 8 };
        let kind = self.rng.weighted(&[25, 8, 40, 2 * bad, bad, bad, bad]);
        let mut null_array = false;
        let mut n = 0usize;
        match kind {
            0 => {}
            1 => n = 0,
            2 => {
                for _ in 0..1 + self.rng.below(4) {
                    let c = self.rng.pick(&self.m.categories).clone();
                    names.push(Some(CString::new(c).unwrap_or_default()));
                }
            }
            3 => {
                names.push(Some(
                    CString::new(self.rng.pick(&self.m.categories).clone()).unwrap_or_default(),
                ));
                let junk = *self
                    .rng
                    .pick(&["logAll", "%s%n%x", "", "logStatusError ", "LOGCALLS"]);
                names.push(Some(CString::new(junk).unwrap_or_default()));
            }
            4 => names.push(None),
            5 => names.push(Some(CString::new(vec![0xc3, 0x28]).unwrap_or_default())),
            _ => {
                null_array = true;
                n = 1 + self.rng.below(3);
            }
        }
        let ptrs: Vec<fmi2String> = names
            .iter()
            .map(|c| c.as_ref().map_or(std::ptr::null(), |c| c.as_ptr()))
            .collect();
        if !null_array && kind != 1 {
            n = ptrs.len();
        }
        let arr = if null_array || (kind == 0) {
            std::ptr::null()
        } else {
            ptrs.as_ptr()
        };
        let comp = self.slots[k].comp;
        // SAFETY: arr is NULL or points to n valid (possibly NULL) string pointers
        let status = unsafe { (self.api.fmi2SetDebugLogging)(comp, on, n, arr) };
        let shown: Vec<String> = names
            .iter()
            .map(|c| {
                c.as_ref()
                    .map_or("NULL".into(), |c| c.to_string_lossy().into_owned())
            })
            .collect();
        self.post(
            &pre,
            status,
            false,
            format!(
                "fmi2SetDebugLogging({on}, {n}, {}{shown:?})",
                if arr.is_null() { "NULL " } else { "" }
            ),
        );
        if !pre.allowed || pre.fatal {
            return;
        }
        let all_known = !null_array
            && names.iter().all(|c| {
                c.as_ref().is_some_and(|c| {
                    self.m
                        .categories
                        .iter()
                        .any(|k| k.as_bytes() == c.as_bytes())
                })
            });
        if null_array {
            self.check(&pre, status == ERROR, Basis::Checklist, || {
                "NULL categories with nCategories > 0 must give fmi2Error (checklist §7.6)".into()
            });
        } else if all_known {
            self.check(&pre, status == OK, Basis::Standard, || {
                "switching declared categories must succeed".into()
            });
        }
    }

    fn setup_experiment(&mut self, k: usize) {
        let pre = self.pre(Some(k), Func::SetupExperiment);
        let bad = if self.valid { 0 } else { 30 };
        let r = &mut self.rng;
        let tol_def: fmi2Boolean = *r.pick(&[0, 1, 1, 3]);
        let tol = match r.weighted(&[70, bad]) {
            0 => r.log_uniform(1e-9, 1e-3),
            _ => *r.pick(&[0.0, -1e-6, 1.0, 2.0, f64::NAN, f64::INFINITY, 1e-300, 0.5]),
        };
        let start = match r.weighted(&[70, 12, 2, bad]) {
            0 => 0.0,
            1 => r.uniform(0.0, 10.0),
            2 => *r.pick(&[1e6, 1e9, -1e3, 1e12]),
            _ => *r.pick(&SPECIAL),
        };
        let stop_def: fmi2Boolean = *r.pick(&[0, 0, 1, 1, 2]);
        let stop = match r.weighted(&[70, bad]) {
            0 => start + r.log_uniform(1e-4, 5.0),
            _ => *r.pick(&[start, start - 1.0, f64::NAN, f64::INFINITY, -1e300, 1e300]),
        };
        let comp = self.slots[k].comp;
        // SAFETY: scalars only
        let status =
            unsafe { (self.api.fmi2SetupExperiment)(comp, tol_def, tol, start, stop_def, stop) };
        let msgs = self.post(
            &pre,
            status,
            false,
            format!("fmi2SetupExperiment({tol_def}, {tol:e}, {start:e}, {stop_def}, {stop:e})"),
        );
        if !pre.allowed || pre.fatal {
            return;
        }
        let valid = start.is_finite()
            && (stop_def == 0 || (stop.is_finite() && stop >= start))
            && (tol_def == 0 || (tol.is_finite() && tol > 0.0 && tol < 1.0));
        // the contract (crates/arm26-fmu/src/instance.rs): the tolerance becomes the `tolerance`
        // parameter, clamped into its declared range with fmi2Warning and a log line
        // naming both values
        let m: &Model = self.m;
        let tol_var = m.vars.iter().position(|v| v.name == "tolerance");
        let (lo, hi) = tol_var.map_or((0.0, 1.0), |i| {
            (m.vars[i].min.unwrap_or(0.0), m.vars[i].max.unwrap_or(1.0))
        });
        let effective = (tol_def != 0).then(|| tol.clamp(lo, hi));
        let clamped = effective.is_some_and(|e| e != tol);
        if valid {
            let want = if clamped { WARNING } else { OK };
            self.check(&pre, status == want, Basis::Contract, || {
                format!(
                    "valid arguments: expected {} (a tolerance outside [{lo:e}, {hi:e}] is clamped with a warning)",
                    status_name(want)
                )
            });
            if clamped && status == WARNING && pre.logs {
                let named = msgs.iter().any(|m| {
                    m.status == WARNING
                        && m.text.contains(&format!("{tol:e}"))
                        && effective.is_some_and(|e| m.text.contains(&format!("{e:e}")))
                });
                self.check(&pre, named, Basis::Contract, || {
                    format!(
                        "the clamping warning does not name {tol:e} and {effective:?}: {msgs:?}"
                    )
                });
            }
        }
        if status == OK || status == WARNING {
            let sh = &mut self.slots[k].sh;
            sh.time = Some(start);
            sh.stop = Some((stop_def != 0).then_some(stop));
            if let (Some(i), Some(e)) = (tol_var, effective) {
                sh.values[i] = Some(e);
            }
        }
    }

    /// Enter/Exit initialization mode, Terminate, Reset.
    fn transition(&mut self, k: usize, f: Func) {
        let pre = self.pre(Some(k), f);
        let comp = self.slots[k].comp;
        // SAFETY: a live instance
        let status = unsafe {
            match f {
                Func::EnterInitializationMode => (self.api.fmi2EnterInitializationMode)(comp),
                Func::ExitInitializationMode => (self.api.fmi2ExitInitializationMode)(comp),
                Func::Terminate => (self.api.fmi2Terminate)(comp),
                _ => (self.api.fmi2Reset)(comp),
            }
        };
        self.post(&pre, status, false, format!("{}()", f.name()));
        if !pre.allowed || pre.fatal {
            return;
        }
        let succeeded = status == OK || status == WARNING;
        if f != Func::ExitInitializationMode || !pre.crafted {
            // ExitInitializationMode may fail on parameters the model refuses
            let may_fail = f == Func::ExitInitializationMode;
            self.check(&pre, succeeded || may_fail, Basis::Standard, || {
                "allowed transition refused".into()
            });
        }
        if !succeeded {
            return;
        }
        let sh = &mut self.slots[k].sh;
        match f {
            Func::EnterInitializationMode => sh.state = St::InitializationMode,
            Func::ExitInitializationMode => sh.state = St::StepComplete,
            Func::Terminate => sh.state = St::Terminated,
            _ => {
                *sh = Shadow::initial(self.m);
                self.slots[k].clamp_warned = vec![Some(false); self.m.vars.len()];
            }
        }
    }

    // ------------------------------------------------------------------ get / set

    /// Value references for a get/set of type `ty`: mostly known, some unknown.
    fn pick_vrs(&mut self, ty: Ty, for_set: bool, state: St) -> Vec<u32> {
        let n = match self.rng.weighted(&[5, 60, 25, 10]) {
            0 => 0,
            1 => 1 + self.rng.below(3),
            2 => 4 + self.rng.below(12),
            _ => 16 + self.rng.below(48),
        };
        let valid = self.valid;
        (0..n)
            .map(|_| {
                if ty == Ty::Boolean {
                    if valid || self.rng.chance(0.7) {
                        *self.rng.pick(&self.sets.bools)
                    } else {
                        self.unknown_vr(ty)
                    }
                } else {
                    // valid: what may be read or set in this state
                    let w: &[u32] = match (valid, for_set, state) {
                        (true, true, St::StepComplete) => &[0, 1, 0, 0, 0],
                        (true, true, _) => &[0, 55, 45, 0, 0],
                        (true, false, _) => &[60, 15, 15, 10, 0],
                        (false, true, _) => &[15, 35, 25, 10, 15],
                        (false, false, _) => &[55, 10, 10, 10, 15],
                    };
                    match self.rng.weighted(w) {
                        0 => *self.rng.pick(&self.sets.outputs),
                        1 => *self.rng.pick(&self.sets.inputs),
                        2 => *self.rng.pick(&self.sets.params),
                        3 => match self.sets.time {
                            Some(t) => t,
                            None => *self.rng.pick(&self.sets.outputs),
                        },
                        _ => self.unknown_vr(ty),
                    }
                }
            })
            .collect()
    }

    fn unknown_vr(&mut self, ty: Ty) -> u32 {
        for _ in 0..8 {
            let vr = match self.rng.weighted(&[3, 3, 2]) {
                0 => self.rng.u64() as u32,
                1 => self.rng.below(7000) as u32,
                // a value reference of another type
                _ => {
                    let v = self.rng.pick(&self.m.vars);
                    v.vr
                }
            };
            if self.m.lookup(ty, vr).is_none() {
                return vr;
            }
        }
        u32::MAX
    }

    fn var_index(&self, ty: Ty, vr: u32) -> Option<usize> {
        self.m.index.get(&(ty as u8, vr)).copied()
    }

    /// fmi2GetReal of random references, or (with `vrs`) the oracle's own read of these;
    /// the values on success.
    fn get_real_of(&mut self, k: usize, vrs: Option<Vec<u32>>, probe: bool) -> Option<Vec<f64>> {
        let pre = self.pre(Some(k), Func::GetReal);
        let fixed = vrs.is_some();
        let vrs = vrs.unwrap_or_else(|| self.pick_vrs(Ty::Real, false, pre.state));
        let (null_vr, null_val) = if fixed || self.valid {
            (false, false)
        } else {
            match self.rng.weighted(&[92, 4, 4]) {
                0 => (false, false),
                1 => (true, false),
                _ => (false, true),
            }
        };
        let mut out = vec![f64::from_bits(0x7ff8_dead_beef_0000); vrs.len()];
        let comp = self.slots[k].comp;
        // SAFETY: each array is NULL or has exactly nvr elements
        let status = unsafe {
            (self.api.fmi2GetReal)(
                comp,
                if null_vr {
                    std::ptr::null()
                } else {
                    vrs.as_ptr()
                },
                vrs.len(),
                if null_val {
                    std::ptr::null_mut()
                } else {
                    out.as_mut_ptr()
                },
            )
        };
        let desc = format!(
            "fmi2GetReal({}{}, {})",
            if null_vr { "NULL " } else { "" },
            if vrs.len() <= 6 {
                format!("{vrs:?}")
            } else {
                format!("[{} refs]", vrs.len())
            },
            if null_val { "NULL" } else { "out" }
        );
        self.post(&pre, status, probe, desc);
        if !pre.allowed || pre.fatal {
            return None;
        }
        let nulls = (null_vr || null_val) && !vrs.is_empty();
        let unknown = vrs.iter().any(|&vr| self.m.lookup(Ty::Real, vr).is_none());
        if nulls {
            self.check(&pre, status == ERROR, Basis::Checklist, || {
                "NULL array with nvr > 0 must give fmi2Error (checklist §7.6)".into()
            });
            return None;
        }
        if unknown {
            self.check(&pre, status == ERROR, Basis::Checklist, || {
                "an unknown value reference must give fmi2Error (checklist §7.6)".into()
            });
            return None;
        }
        let outputs_asked = vrs.iter().any(|&vr| {
            self.m
                .lookup(Ty::Real, vr)
                .is_some_and(|v| v.causality == Causality::Output)
        });
        let may_fail = pre.crafted || (outputs_asked && pre.state == St::InitializationMode);
        if status != OK {
            self.check(&pre, may_fail, Basis::Standard, || {
                "reading declared variables must succeed".into()
            });
            return None;
        }
        self.check_values(&pre, k, &vrs, &out, Ty::Real);
        Some(out)
    }

    /// After a successful get: finite, equal to what was set, learn what is unknown.
    fn check_values(&mut self, pre: &Pre, k: usize, vrs: &[u32], out: &[f64], ty: Ty) {
        for (&vr, &v) in vrs.iter().zip(out) {
            let Some(i) = self.var_index(ty, vr) else {
                continue;
            };
            let m: &Model = self.m;
            let var: &Var = &m.vars[i];
            let name = var.name.clone();
            let causality = var.causality;
            // never a non-finite value with fmi2OK: not after a runaway (stopped by the
            // bounds of every step), not with extreme settings (refused by their declared
            // ranges), not from a crafted FMU state (validated like the setters)
            if !v.is_finite() {
                let changed = self.changed_settings(k);
                let probe = self.peek(k);
                self.violate(
                    pre,
                    Basis::Invariant,
                    format!("{name} (vr {vr}) = {v} is not finite; crafted lineage: {}; angles, velocities, activations: {probe:?}; settings changed from their start values: {changed}", self.slots[k].sh.crafted),
                );
            }
            if ty == Ty::Boolean {
                self.check(pre, v == 0.0 || v == 1.0, Basis::Standard, || {
                    format!("{name} = {v}: an fmi2Boolean must be fmi2True (1) or fmi2False (0)")
                });
            }
            match causality {
                Causality::Independent => match self.slots[k].sh.time {
                    Some(t) => self.check(pre, same(t, v), Basis::Standard, || {
                        format!("time = {v:e}, expected {t:e} (FMI 2.0 §2.2.7: set by fmi2SetupExperiment and fmi2DoStep)")
                    }),
                    None => self.slots[k].sh.time = Some(v),
                },
                Causality::Parameter | Causality::Input => {
                    // also after fmi2SetupExperiment's tolerance (clamped into the range of
                    // `tolerance`) and in a deserialized state (checked like the setters)
                    let (lo, hi) = (var.min, var.max);
                    let in_range = !(lo.is_some_and(|lo| v < lo) || hi.is_some_and(|hi| v > hi));
                    self.check(pre, in_range, Basis::Standard, || {
                        format!("{name} = {v:e} is outside its declared range [{lo:?}, {hi:?}] (FMI 2.0 §2.2.7)")
                    });
                    match self.slots[k].sh.values[i] {
                        Some(want) => self.check(pre, same(want, v), Basis::Contract, || {
                            format!("{name} = {v:e}, but {want:e} was set (or is its start value)")
                        }),
                        None => self.slots[k].sh.values[i] = Some(v),
                    }
                }
                _ => {}
            }
        }
    }

    /// The probe outputs of instance `k`, read without any check or bookkeeping (for a
    /// violation's text only).
    fn peek(&self, k: usize) -> Vec<f64> {
        let vrs = &self.sets.probe;
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of nvr elements, a live instance
        unsafe {
            (self.api.fmi2GetReal)(
                self.slots[k].comp,
                vrs.as_ptr(),
                vrs.len(),
                out.as_mut_ptr(),
            )
        };
        self.slots[k].host.take();
        out
    }

    /// The bounds every successful fmi2DoStep keeps (`crates/arm26-fmu/src/instance.rs`:
    /// MAX_JOINT_SPEED, MAX_JOINT_ANGLE): what is beyond them in instance `k`, if anything.
    fn beyond_bounds(&self, k: usize) -> Option<String> {
        let p = self.peek(k);
        // the probe: 2 angles, 2 velocities, activations
        let angles = p.iter().take(2);
        let speeds = p.iter().skip(2).take(2);
        if let Some(a) = angles
            .clone()
            .find(|a| a.is_nan() || a.abs() > MAX_JOINT_ANGLE)
        {
            return Some(format!(
                "a joint angle is {a:e} rad (bound ±{MAX_JOINT_ANGLE:e})"
            ));
        }
        speeds
            .clone()
            .find(|w| w.is_nan() || w.abs() > MAX_JOINT_SPEED)
            .map(|w| format!("a joint speed is {w:e} rad/s (bound ±{MAX_JOINT_SPEED:e})"))
    }

    /// The parameters and inputs of instance `k` that differ from their start values.
    fn changed_settings(&self, k: usize) -> String {
        let m: &Model = self.m;
        let mut out = Vec::new();
        for (v, var) in self.slots[k].sh.values.iter().zip(&m.vars) {
            if var.is_setting() && *v != var.start {
                out.push(format!("{}={v:?}", var.name));
            }
        }
        out.join(", ")
    }

    fn get_boolean(&mut self, k: usize) {
        let pre = self.pre(Some(k), Func::GetBoolean);
        let vrs = self.pick_vrs(Ty::Boolean, false, pre.state);
        let null = !vrs.is_empty() && !self.valid && self.rng.chance(0.3);
        let mut out = vec![0x5a5a_i32; vrs.len()];
        let comp = self.slots[k].comp;
        // SAFETY: arrays are NULL or have nvr elements
        let status = unsafe {
            (self.api.fmi2GetBoolean)(
                comp,
                vrs.as_ptr(),
                vrs.len(),
                if null {
                    std::ptr::null_mut()
                } else {
                    out.as_mut_ptr()
                },
            )
        };
        self.post(
            &pre,
            status,
            false,
            format!(
                "fmi2GetBoolean({vrs:?}{})",
                if null { ", NULL" } else { "" }
            ),
        );
        if !pre.allowed || pre.fatal {
            return;
        }
        let unknown = vrs
            .iter()
            .any(|&vr| self.m.lookup(Ty::Boolean, vr).is_none());
        if null || unknown {
            self.check(&pre, status == ERROR, Basis::Checklist, || {
                "NULL value array or unknown reference must give fmi2Error".into()
            });
            return;
        }
        self.check(&pre, status == OK, Basis::Standard, || {
            "reading parameters must succeed".into()
        });
        if status == OK {
            let vals: Vec<f64> = out.iter().map(|&b| f64::from(b)).collect();
            self.check_values(&pre, k, &vrs, &vals, Ty::Boolean);
        }
    }

    /// fmi2GetInteger / fmi2GetString: Arm26 declares no such variables.
    fn get_none(&mut self, k: usize, f: Func) {
        let pre = self.pre(Some(k), f);
        let n = *self.rng.pick(&[0usize, 0, 1, 3]);
        let vrs: Vec<u32> = (0..n).map(|_| self.rng.below(7000) as u32).collect();
        let null = n > 0 && self.rng.chance(0.2);
        let comp = self.slots[k].comp;
        let mut ints = vec![0i32; n];
        let mut strs: Vec<fmi2String> = vec![std::ptr::null(); n];
        // SAFETY: arrays have n elements or are NULL
        let status = unsafe {
            if f == Func::GetInteger {
                (self.api.fmi2GetInteger)(
                    comp,
                    vrs.as_ptr(),
                    n,
                    if null {
                        std::ptr::null_mut()
                    } else {
                        ints.as_mut_ptr()
                    },
                )
            } else {
                (self.api.fmi2GetString)(
                    comp,
                    vrs.as_ptr(),
                    n,
                    if null {
                        std::ptr::null_mut()
                    } else {
                        strs.as_mut_ptr()
                    },
                )
            }
        };
        self.post(&pre, status, false, format!("{}({vrs:?})", f.name()));
        if pre.allowed && !pre.fatal {
            let want = if n == 0 { OK } else { ERROR };
            self.check(&pre, status == want, Basis::Checklist, || {
                format!(
                    "no variables of this type: nvr = {n} should give {}",
                    status_name(want)
                )
            });
        }
    }

    fn class_of(&self, state: St, var: &Var, v: f64) -> SetClass {
        let settable_now = match (var.causality, state) {
            (Causality::Parameter, St::Instantiated | St::InitializationMode) => true,
            (Causality::Parameter, St::StepComplete) => var.variability == "tunable",
            (Causality::Input, St::Instantiated | St::InitializationMode | St::StepComplete) => {
                true
            }
            _ => false,
        };
        if !settable_now {
            return SetClass::Refuse;
        }
        if var.ty == Ty::Boolean {
            return SetClass::Maybe;
        }
        if v.is_nan() {
            return SetClass::Refuse;
        }
        let below = var.min.is_some_and(|lo| v < lo);
        let above = var.max.is_some_and(|hi| v > hi);
        match var.causality {
            // joint inputs outside their declared range are refused (checklist §7.10,
            // crates/arm26-fmu/src/variables.rs INPUT_RANGES); only stimulations are clamped
            Causality::Input if (below || above) && !var.name.ends_with(".u") => SetClass::Refuse,
            Causality::Input if below || above => SetClass::ClampOrRefuse(v.clamp(
                var.min.unwrap_or(f64::NEG_INFINITY),
                var.max.unwrap_or(f64::INFINITY),
            )),
            _ if !v.is_finite() => SetClass::Refuse,
            Causality::Parameter if below || above => SetClass::Refuse,
            Causality::Parameter => SetClass::Maybe,
            // an inertia change can make the total inertia non-positive
            _ if var.name.contains("inertia") && v < 0.0 => SetClass::Maybe,
            _ if state == St::Instantiated => SetClass::Maybe,
            _ => SetClass::Take,
        }
    }

    fn real_value(&mut self, vr: u32) -> f64 {
        let Some(v) = self.m.lookup(Ty::Real, vr) else {
            return self.rng.uniform(-10.0, 10.0);
        };
        let (name, start, min, max) = (v.name.clone(), v.start.unwrap_or(0.0), v.min, v.max);
        let valid = self.valid;
        let r = &mut self.rng;
        if !valid && r.chance(0.4) {
            return *r.pick(&SPECIAL);
        }
        if name.ends_with(".u") {
            return match r.weighted(&[70, 15, if valid { 3 } else { 30 }]) {
                0 => r.unit(),
                1 => *r.pick(&[0.0, 1.0]),
                _ => *r.pick(&[-0.5, 1.5, -1e-300, 1.0 + f64::EPSILON, 7.0]),
            };
        }
        if name.ends_with("external_torque") {
            return r.uniform(-20.0, 20.0);
        }
        if name.ends_with("extra_damping") {
            return if r.chance(0.97) {
                r.uniform(-0.2, 1.0)
            } else {
                r.uniform(-10.0, 10.0)
            };
        }
        if name.ends_with("extra_inertia") {
            return if r.chance(0.95) {
                r.uniform(-0.005, 0.05)
            } else {
                r.uniform(-1.0, 1.0)
            };
        }
        match r.weighted(&[75, 15, if valid { 0 } else { 30 }]) {
            0 if start != 0.0 => start * (1.0 + 0.01 * r.uniform(-1.0, 1.0)),
            0 => 0.01 * r.uniform(-1.0, 1.0),
            1 => match (min, max) {
                (Some(lo), Some(hi)) => r.uniform(lo, hi),
                _ => start + r.uniform(-1.0, 1.0) * start.abs().max(1.0),
            },
            _ => match (min, max) {
                (Some(lo), _) if r.chance(0.5) => lo - lo.abs().max(1e-300),
                (_, Some(hi)) => hi + hi.abs().max(1.0),
                _ => start * 1e3,
            },
        }
    }

    fn set_real(&mut self, k: usize) {
        self.set_real_with(k, None)
    }

    /// fmi2SetReal of random references and values, or of these.
    fn set_real_with(&mut self, k: usize, these: Option<(Vec<u32>, Vec<f64>)>) {
        let pre = self.pre(Some(k), Func::SetReal);
        let (vrs, vals) = these.unwrap_or_else(|| {
            let vrs = self.pick_vrs(Ty::Real, true, pre.state);
            let vals: Vec<f64> = vrs.iter().map(|&vr| self.real_value(vr)).collect();
            (vrs, vals)
        });
        let (null_vr, null_val) =
            match self
                .rng
                .weighted(&[if self.valid { 100 } else { 70 }, 3, 3])
            {
                0 => (false, false),
                1 => (true, false),
                _ => (false, true),
            };
        let comp = self.slots[k].comp;
        // SAFETY: arrays are NULL or have nvr elements
        let status = unsafe {
            (self.api.fmi2SetReal)(
                comp,
                if null_vr {
                    std::ptr::null()
                } else {
                    vrs.as_ptr()
                },
                vrs.len(),
                if null_val {
                    std::ptr::null()
                } else {
                    vals.as_ptr()
                },
            )
        };
        let desc = format!(
            "fmi2SetReal({}{}, {}{})",
            if null_vr { "NULL " } else { "" },
            if vrs.len() <= 4 {
                format!("{vrs:?}")
            } else {
                format!("[{} refs]", vrs.len())
            },
            if null_val { "NULL " } else { "" },
            fmt_vals(&vals)
        );
        self.post(&pre, status, false, desc);
        self.after_set(&pre, k, Ty::Real, &vrs, &vals, null_vr || null_val, status);
    }

    fn set_boolean(&mut self, k: usize) {
        let pre = self.pre(Some(k), Func::SetBoolean);
        let vrs = self.pick_vrs(Ty::Boolean, true, pre.state);
        let vals: Vec<fmi2Boolean> = vrs
            .iter()
            .map(|_| *self.rng.pick(&[0, 1, 1, 0, 2, -1, i32::MIN]))
            .collect();
        let null = !vrs.is_empty() && !self.valid && self.rng.chance(0.2);
        let comp = self.slots[k].comp;
        // SAFETY: arrays are NULL or have nvr elements
        let status = unsafe {
            (self.api.fmi2SetBoolean)(
                comp,
                vrs.as_ptr(),
                vrs.len(),
                if null {
                    std::ptr::null()
                } else {
                    vals.as_ptr()
                },
            )
        };
        self.post(
            &pre,
            status,
            false,
            format!(
                "fmi2SetBoolean({vrs:?}, {vals:?}{})",
                if null { " NULL" } else { "" }
            ),
        );
        let as_real: Vec<f64> = vals.iter().map(|&b| f64::from(u8::from(b != 0))).collect();
        self.after_set(&pre, k, Ty::Boolean, &vrs, &as_real, null, status);
    }

    #[allow(clippy::too_many_arguments)]
    fn after_set(
        &mut self,
        pre: &Pre,
        k: usize,
        ty: Ty,
        vrs: &[u32],
        vals: &[f64],
        null: bool,
        status: i32,
    ) {
        if !pre.allowed || pre.fatal {
            return;
        }
        let succeeded = status == OK || status == WARNING;
        if null && !vrs.is_empty() {
            self.check(pre, status == ERROR, Basis::Checklist, || {
                "NULL array with nvr > 0 must give fmi2Error (checklist §7.6)".into()
            });
            return;
        }
        let mut refuse = None;
        let mut maybe = false;
        let mut must_warn = false;
        let (mut clamping, mut may_warn, mut clamped) = (false, false, Vec::new());
        let mut applied = Vec::new();
        let m: &Model = self.m;
        for (&vr, &v) in vrs.iter().zip(vals) {
            let Some(i) = self.var_index(ty, vr) else {
                refuse.get_or_insert(format!("unknown {ty:?} value reference {vr}"));
                continue;
            };
            let var = &m.vars[i];
            match self.class_of(pre.state, var, v) {
                SetClass::Take => applied.push((i, v)),
                SetClass::Maybe => {
                    maybe = true;
                    applied.push((i, v));
                }
                SetClass::ClampOrRefuse(c) => {
                    // the first clamp of a stimulation in a run warns, later ones count
                    match self.slots[k].clamp_warned[i] {
                        Some(false) => must_warn = true,
                        None => may_warn = true,
                        Some(true) => {}
                    }
                    clamping = true;
                    clamped.push(i);
                    applied.push((i, c));
                }
                SetClass::Refuse => {
                    refuse.get_or_insert(format!("{} = {v:e} in {:?}", var.name, pre.state));
                }
            }
        }
        if let Some(why) = refuse {
            self.check(pre, !succeeded, Basis::Checklist, || {
                format!("accepted {why}: unknown, unsettable, NaN/Inf or out-of-range values must be refused (checklist §7.6, §7.10)")
            });
        } else if succeeded {
            let want = if must_warn { WARNING } else { OK };
            self.check(
                pre,
                status == want || ((maybe || may_warn) && !must_warn && status == WARNING),
                Basis::Checklist,
                || {
                    format!(
                        "expected {} (clamped stimulations warn, checklist §7.10)",
                        status_name(want)
                    )
                },
            );
        } else if !maybe && !clamping && !pre.crafted {
            self.violate(pre, Basis::Standard, "valid values refused".into());
        }
        for i in clamped {
            let w = &mut self.slots[k].clamp_warned[i];
            // a refused call takes the values before the refused one: maybe warned
            *w = if succeeded {
                Some(true)
            } else {
                w.filter(|&b| b)
            };
        }
        let sh = &mut self.slots[k].sh;
        if succeeded {
            for (i, v) in applied {
                sh.values[i] = Some(v);
            }
            // a crafted state may hold a simulation in initialization mode, which a new
            // parameter or input value drops (back to the start time)
            if sh.crafted && matches!(pre.state, St::Instantiated | St::InitializationMode) {
                sh.time = None;
            }
        } else {
            // the crate takes the values before the first refused one: unknown now, and
            // read back where the state allows
            if sh.crafted {
                sh.time = None;
            }
            let mut settings = Vec::new();
            for &vr in vrs {
                if let Some(&i) = m.index.get(&(ty as u8, vr)) {
                    sh.values[i] = None;
                    if m.vars[i].is_setting() && !settings.contains(&vr) {
                        settings.push(vr);
                    }
                }
            }
            if ty == Ty::Real && !settings.is_empty() && allowed(Func::GetReal, pre.state) {
                self.get_real_of(k, Some(settings), true);
            }
        }
    }

    /// fmi2SetInteger / fmi2SetString: no such variables.
    fn set_none(&mut self, k: usize, f: Func) {
        let pre = self.pre(Some(k), f);
        let n = *self.rng.pick(&[0usize, 0, 1, 2]);
        let vrs: Vec<u32> = (0..n).map(|_| self.rng.below(7000) as u32).collect();
        let ints: Vec<i32> = (0..n).map(|_| self.rng.u64() as i32).collect();
        let s1 = c"%s%n";
        let strs: Vec<fmi2String> = (0..n)
            .map(|i| {
                if i % 2 == 0 {
                    s1.as_ptr()
                } else {
                    std::ptr::null()
                }
            })
            .collect();
        let comp = self.slots[k].comp;
        // SAFETY: arrays have n elements
        let status = unsafe {
            if f == Func::SetInteger {
                (self.api.fmi2SetInteger)(comp, vrs.as_ptr(), n, ints.as_ptr())
            } else {
                (self.api.fmi2SetString)(comp, vrs.as_ptr(), n, strs.as_ptr())
            }
        };
        self.post(&pre, status, false, format!("{}({vrs:?})", f.name()));
        if pre.allowed && !pre.fatal {
            let want = if n == 0 { OK } else { ERROR };
            self.check(&pre, status == want, Basis::Checklist, || {
                format!(
                    "no variables of this type: nvr = {n} should give {}",
                    status_name(want)
                )
            });
        }
    }

    // ------------------------------------------------------------------ FMU states

    /// The probe outputs of instance `k` if it can be read now, as bits.
    fn probe_bits(&mut self, k: usize) -> Option<Vec<u64>> {
        if !allowed(Func::GetReal, self.slots[k].sh.state) || self.slots[k].fatal {
            return None;
        }
        let vrs = self.sets.probe.clone();
        let mut bits: Vec<u64> = self
            .get_real_of(k, Some(vrs), true)?
            .iter()
            .map(|x| x.to_bits())
            .collect();
        // and the time, which no variable shows
        bits.push(self.last_successful_time(k).map_or(u64::MAX, f64::to_bits));
        Some(bits)
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime) of instance `k`, without checks or
    /// bookkeeping; `None` if it fails.
    fn last_successful_time(&self, k: usize) -> Option<f64> {
        let mut t = f64::NAN;
        // SAFETY: a live instance, one value to write
        let status = unsafe {
            (self.api.fmi2GetRealStatus)(self.slots[k].comp, FMI2_LAST_SUCCESSFUL_TIME, &mut t)
        };
        self.slots[k].host.take();
        (status == OK).then_some(t)
    }

    fn get_fmu_state(&mut self, k: usize) {
        let pre = self.pre(Some(k), Func::GetFmuState);
        let kind = if self.pool.len() >= POOL_MAX {
            self.rng.weighted(&[0, 9, 1])
        } else {
            self.rng.weighted(&[80, 16, 4])
        };
        let target = (kind == 1 && !self.pool.is_empty()).then(|| self.rng.below(self.pool.len()));
        let mut p: fmi2FMUstate = target.map_or(std::ptr::null_mut(), |i| self.pool[i].ptr);
        let comp = self.slots[k].comp;
        // SAFETY: &mut p is a valid out-pointer; a non-NULL *p is a live state of ours
        let status = unsafe {
            (self.api.fmi2GetFMUstate)(
                comp,
                if kind == 2 {
                    std::ptr::null_mut()
                } else {
                    &mut p
                },
            )
        };
        let desc = match (kind, target) {
            (2, _) => "fmi2GetFMUstate(NULL)".to_string(),
            (_, Some(i)) => format!("fmi2GetFMUstate(&state{i})"),
            _ => "fmi2GetFMUstate(&NULL)".to_string(),
        };
        self.post(&pre, status, false, desc);
        if pre.fatal || !pre.allowed {
            return;
        }
        if kind == 2 {
            self.check(&pre, status == ERROR, Basis::Checklist, || {
                "a NULL out-pointer must give fmi2Error".into()
            });
            return;
        }
        self.check(&pre, status == OK, Basis::Standard, || {
            "fmi2GetFMUstate failed".into()
        });
        if status != OK {
            return;
        }
        if p.is_null() {
            self.violate(&pre, Basis::Standard, "fmi2OK but *FMUstate is NULL".into());
            return;
        }
        let probe = self.probe_bits(k);
        let saved = Saved {
            ptr: p,
            origin: "fmi2GetFMUstate",
            sh: self.slots[k].sh.clone(),
            probe,
        };
        self.stats.states_saved += 1;
        match target {
            Some(i) if self.pool[i].ptr == p => self.pool[i] = saved,
            Some(i) => {
                self.note("fmi2GetFMUstate returned a new pointer for an existing state".into());
                self.pool[i] = saved;
            }
            None => self.pool.push(saved),
        }
    }

    fn set_fmu_state(&mut self, k: usize) {
        let pre = self.pre(Some(k), Func::SetFmuState);
        // prefer clean states deep in a run (a master recovering from an error)
        let w: Vec<u32> = self
            .pool
            .iter()
            .map(|s| if s.sh.errored { 1 } else { 3 } * if s.sh.state == St::StepComplete { 3 } else { 1 })
            .collect();
        let pick = (!self.pool.is_empty() && (self.valid || self.rng.chance(0.8)))
            .then(|| self.rng.weighted(&w));
        let p = pick.map_or(std::ptr::null_mut(), |i| self.pool[i].ptr);
        let comp = self.slots[k].comp;
        // SAFETY: p is NULL or a live state of ours
        let status = unsafe { (self.api.fmi2SetFMUstate)(comp, p) };
        self.post(
            &pre,
            status,
            false,
            pick.map_or("fmi2SetFMUstate(NULL)".into(), |i| {
                format!("fmi2SetFMUstate(state{i} from {})", self.pool[i].origin)
            }),
        );
        if pre.fatal || !pre.allowed {
            return;
        }
        let Some(i) = pick else {
            self.check(&pre, status == ERROR, Basis::Checklist, || {
                "fmi2SetFMUstate(NULL) must give fmi2Error".into()
            });
            return;
        };
        self.check(&pre, status == OK, Basis::Contract, || {
            "restoring a state of this FMU (any instance) must succeed".into()
        });
        if status != OK {
            return;
        }
        self.stats.states_restored += 1;
        let (sh, want) = (self.pool[i].sh.clone(), self.pool[i].probe.clone());
        self.slots[k].sh = sh;
        if let Some(want) = want {
            let pre2 = self.pre(Some(k), Func::SetFmuState);
            match self.probe_bits(k) {
                Some(got) => self.check(&pre2, got == want, Basis::Standard, || {
                    format!(
                        "after fmi2SetFMUstate the outputs differ from those at fmi2GetFMUstate: {:?} vs {:?}",
                        got.iter().map(|b| f64::from_bits(*b)).collect::<Vec<_>>(),
                        want.iter().map(|b| f64::from_bits(*b)).collect::<Vec<_>>()
                    )
                }),
                None => self.violate(&pre2, Basis::Standard, "outputs not readable after restoring a state where they were".into()),
            }
        }
    }

    fn free_fmu_state(&mut self, k: usize) {
        let pre = self.pre(Some(k), Func::FreeFmuState);
        let kind = if self.pool.is_empty() {
            self.rng.weighted(&[0, 3, 1])
        } else {
            self.rng.weighted(&[90, 7, 3])
        };
        let i = (kind == 0).then(|| self.rng.below(self.pool.len()));
        let mut p: fmi2FMUstate = i.map_or(std::ptr::null_mut(), |i| self.pool[i].ptr);
        let comp = self.slots[k].comp;
        // SAFETY: &mut p is valid; *p is NULL or a live state of ours
        let status = unsafe {
            (self.api.fmi2FreeFMUstate)(
                comp,
                if kind == 2 {
                    std::ptr::null_mut()
                } else {
                    &mut p
                },
            )
        };
        self.post(
            &pre,
            status,
            false,
            match (kind, i) {
                (0, Some(i)) => format!("fmi2FreeFMUstate(&state{i})"),
                (2, _) => "fmi2FreeFMUstate(NULL)".into(),
                _ => "fmi2FreeFMUstate(&NULL)".into(),
            },
        );
        if pre.fatal || !pre.allowed {
            return;
        }
        match (kind, i) {
            (0, Some(i)) => {
                self.check(&pre, status == OK && p.is_null(), Basis::Standard, || {
                    "freeing a state must succeed and set *FMUstate to NULL (FMI 2.0 §2.1.8)".into()
                });
                if status == OK {
                    self.pool.swap_remove(i);
                }
            }
            (1, _) => self.check(&pre, status == OK, Basis::Standard, || {
                "fmi2FreeFMUstate(&NULL) is to be ignored (FMI 2.0 §2.1.8)".into()
            }),
            _ => {}
        }
    }

    fn serialized_size(&mut self, k: usize) {
        let pre = self.pre(Some(k), Func::SerializedFmuStateSize);
        let kind = if self.pool.is_empty() {
            1
        } else {
            self.rng.weighted(&[85, 10, 5])
        };
        let i = (kind != 1).then(|| self.rng.below(self.pool.len()));
        let p = i.map_or(std::ptr::null_mut(), |i| self.pool[i].ptr);
        let mut size = usize::MAX;
        let comp = self.slots[k].comp;
        // SAFETY: p is NULL or live; &mut size is NULL or valid
        let status = unsafe {
            (self.api.fmi2SerializedFMUstateSize)(
                comp,
                p,
                if kind == 2 {
                    std::ptr::null_mut()
                } else {
                    &mut size
                },
            )
        };
        self.post(
            &pre,
            status,
            false,
            format!("fmi2SerializedFMUstateSize(kind {kind})"),
        );
        if pre.fatal || !pre.allowed {
            return;
        }
        if kind == 0 {
            self.check(
                &pre,
                status == OK && (28..1 << 24).contains(&size),
                Basis::Standard,
                || format!("size query of a live state failed or gave {size}"),
            );
        } else {
            self.check(&pre, status == ERROR, Basis::Checklist, || {
                "a NULL state or size pointer must give fmi2Error".into()
            });
        }
    }

    fn serialize(&mut self, k: usize) {
        if self.pool.is_empty() || self.rng.chance(0.04) {
            // no state: NULL
            let pre = self.pre(Some(k), Func::SerializeFmuState);
            let mut buf = vec![0u8; 64];
            let comp = self.slots[k].comp;
            // SAFETY: NULL state, valid buffer
            let status = unsafe {
                (self.api.fmi2SerializeFMUstate)(
                    comp,
                    std::ptr::null_mut(),
                    buf.as_mut_ptr() as *mut fmi2Byte,
                    buf.len(),
                )
            };
            self.post(
                &pre,
                status,
                false,
                "fmi2SerializeFMUstate(NULL state)".into(),
            );
            if pre.allowed && !pre.fatal {
                self.check(&pre, status == ERROR, Basis::Checklist, || {
                    "a NULL state must give fmi2Error".into()
                });
            }
            return;
        }
        let i = self.rng.below(self.pool.len());
        let p = self.pool[i].ptr;
        // the size, as a master asks it
        let size = {
            let pre = self.pre(Some(k), Func::SerializedFmuStateSize);
            let mut size = 0usize;
            let comp = self.slots[k].comp;
            // SAFETY: live state, valid out-pointer
            let status = unsafe { (self.api.fmi2SerializedFMUstateSize)(comp, p, &mut size) };
            self.post(
                &pre,
                status,
                true,
                format!("fmi2SerializedFMUstateSize(state{i})"),
            );
            if status != OK {
                return;
            }
            size
        };
        let pre = self.pre(Some(k), Func::SerializeFmuState);
        let kind = self.rng.weighted(&[85, 5, 5, 5]);
        let n = match kind {
            0 => size,
            1 => size.saturating_sub(1 + self.rng.below(size.max(1))),
            2 => size + 1 + self.rng.below(64),
            _ => size,
        };
        // exactly n bytes, so writing more is caught by ASan/valgrind
        let mut buf = vec![0u8; n];
        let ptr = if kind == 3 {
            std::ptr::null_mut()
        } else {
            buf.as_mut_ptr() as *mut fmi2Byte
        };
        let comp = self.slots[k].comp;
        // SAFETY: ptr is NULL or has n bytes
        let status = unsafe { (self.api.fmi2SerializeFMUstate)(comp, p, ptr, n) };
        self.post(
            &pre,
            status,
            false,
            format!(
                "fmi2SerializeFMUstate(state{i}, {} {n} bytes)",
                if kind == 3 { "NULL," } else { "" }
            ),
        );
        if pre.fatal || !pre.allowed {
            return;
        }
        if kind != 0 {
            self.check(&pre, status == ERROR, Basis::Contract, || {
                "a buffer of the wrong size (or NULL) must give fmi2Error".into()
            });
            return;
        }
        self.check(&pre, status == OK, Basis::Standard, || {
            "serializing a live state failed".into()
        });
        if status != OK {
            return;
        }
        self.stats.serialized += 1;
        let (sh, probe) = (self.pool[i].sh.clone(), self.pool[i].probe.clone());
        self.learn_layout(&buf, &sh);
        self.add_blob(Blob {
            bytes: buf,
            expect: Expect::Valid(sh, probe),
            what: "valid",
        });
    }

    fn learn_layout(&mut self, b: &[u8], sh: &Shadow) {
        if self.layout_broken {
            return;
        }
        let n = self.m.n_settings();
        let Some(p) = Layout::payload(b, n) else {
            self.note("a serialized state does not follow the layout documented in crates/arm26-fmu/src/snapshot.rs: grey-box mutations off".into());
            self.layout_broken = true;
            self.layout = None;
            return;
        };
        let code = p[0] as usize;
        match self.codes[code] {
            Some(s) if s != sh.state => {
                self.note(format!(
                    "state code {code} seen for {s:?} and {:?}: grey-box mutations off",
                    sh.state
                ));
                self.layout_broken = true;
                self.layout = None;
            }
            _ => {
                self.codes[code] = Some(sh.state);
                self.layout = Some(Layout { n_settings: n });
            }
        }
    }

    fn add_blob(&mut self, b: Blob) {
        if self.blobs.len() >= BLOBS_MAX {
            let i = self.rng.below(self.blobs.len());
            self.blobs[i] = b;
        } else {
            self.blobs.push(b);
        }
    }

    /// A buffer to deserialize: a valid one, a mutation of one, or junk.
    fn make_blob(&mut self) -> Blob {
        let valid: Vec<usize> = (0..self.blobs.len())
            .filter(|&i| matches!(self.blobs[i].expect, Expect::Valid(..)))
            .collect();
        if valid.is_empty() || self.rng.chance(0.05) {
            if !self.blobs.is_empty() && self.rng.chance(0.5) {
                return self.rng.pick(&self.blobs).clone();
            }
            let n = self.rng.below(200);
            let mut bytes: Vec<u8> = (0..n).map(|_| self.rng.u64() as u8).collect();
            if self.rng.chance(0.5) && n >= 8 {
                bytes[..8].copy_from_slice(MAGIC);
            }
            return Blob {
                bytes,
                expect: Expect::Reject,
                what: "junk",
            };
        }
        let src = self.blobs[*self.rng.pick(&valid)].clone();
        if self.rng.chance(if self.valid { 0.6 } else { 0.1 }) {
            return src;
        }
        let Expect::Valid(sh, _) = &src.expect else {
            return src;
        };
        let mut b = src.bytes.clone();
        let len = b.len();
        let grey = self.layout.filter(|_| self.rng.chance(0.6));
        let Some(layout) = grey else {
            // blind: all of these must be refused
            let what = match self.rng.below(4) {
                0 => {
                    for _ in 0..1 + self.rng.below(4) {
                        let bit = self.rng.below(len * 8);
                        b[bit / 8] ^= 1 << (bit % 8);
                    }
                    "bit-flipped"
                }
                1 => {
                    b.truncate(self.rng.below(len));
                    "truncated"
                }
                2 => {
                    for _ in 0..1 + self.rng.below(16) {
                        b.push(self.rng.u64() as u8);
                    }
                    "extended"
                }
                _ => {
                    let i = 8 + self.rng.below(12);
                    b[i] = b[i].wrapping_add(1 + self.rng.below(255) as u8);
                    "header field changed"
                }
            };
            return Blob {
                bytes: b,
                expect: Expect::Reject,
                what,
            };
        };
        // grey-box: change a field, fix length and checksum
        let mut payload = b[HEADER..len - 8].to_vec();
        let mut version = 1u32;
        let mut sh = sh.clone();
        let flag_at = layout.flag_at();
        let has_sim = payload[flag_at] == 1;
        let f64_at =
            |p: &mut Vec<u8>, at: usize, v: f64| p[at..at + 8].copy_from_slice(&v.to_le_bytes());
        let special = *self.rng.pick(&SPECIAL);
        let (what, expect_reject) = match self.rng.below(9) {
            0 => {
                // the FMI state byte: a known code, or one the FMU does not know
                let known: Vec<u8> = (0..=255u8)
                    .filter(|&c| self.codes[c as usize].is_some())
                    .collect();
                if self.rng.chance(0.5) && !known.is_empty() {
                    let c = *self.rng.pick(&known);
                    payload[0] = c;
                    sh.state = self.codes[c as usize].unwrap_or(sh.state);
                    ("state code", false)
                } else {
                    payload[0] = *self.rng.pick(&[5u8, 6, 7, 0x80, 0xff]);
                    ("unknown state code", true)
                }
            }
            1 => {
                f64_at(&mut payload, 1, special);
                sh.time = None;
                ("start time", false)
            }
            2 => {
                payload[9] = *self.rng.pick(&[0u8, 1, 2, 0xff]);
                f64_at(
                    &mut payload,
                    10,
                    if self.rng.chance(0.5) {
                        special
                    } else {
                        self.rng.uniform(-1.0, 5.0)
                    },
                );
                sh.stop = None;
                ("stop time", false)
            }
            3 => {
                let j = self.rng.below(layout.n_settings);
                let v = if self.rng.chance(0.5) {
                    special
                } else {
                    self.rng.uniform(-2.0, 2.0)
                };
                f64_at(&mut payload, 18 + 8 * j, v);
                sh.values.iter_mut().for_each(|x| *x = None);
                ("a parameter or input", !v.is_finite())
            }
            4 if has_sim => {
                // the simulation's time, state vector or step proposal (f64s before the
                // five u64 counters)
                let n_f64 = (payload.len() - flag_at - 1 - 40) / 8;
                let j = self.rng.below(n_f64);
                let v = if self.rng.chance(0.5) {
                    special
                } else {
                    self.rng.uniform(-1e3, 1e3)
                };
                f64_at(&mut payload, flag_at + 1 + 8 * j, v);
                sh.time = None;
                ("a simulation value", !v.is_finite())
            }
            5 if has_sim => {
                let at = payload.len() - 40 + 8 * self.rng.below(5);
                let v = self.rng.u64();
                payload[at..at + 8].copy_from_slice(&v.to_le_bytes());
                ("a counter", false)
            }
            6 => {
                payload.truncate(self.rng.below(payload.len()));
                ("payload truncated (length and checksum fixed)", true)
            }
            7 => {
                for _ in 0..1 + self.rng.below(9) {
                    payload.push(self.rng.u64() as u8);
                }
                ("payload extended (length and checksum fixed)", true)
            }
            _ => {
                version = *self.rng.pick(&[0u32, 2, 0xffff_ffff]);
                ("format version", true)
            }
        };
        sh.crafted = true;
        Blob {
            bytes: reseal(version, &payload),
            expect: if expect_reject {
                Expect::Reject
            } else {
                Expect::Maybe(sh)
            },
            what,
        }
    }

    fn deserialize(&mut self, k: usize) {
        let pre = self.pre(Some(k), Func::DeSerializeFmuState);
        let blob = self.make_blob();
        let kind = self.rng.weighted(&[80, 12, 4, 4]);
        let into = (kind == 1 && !self.pool.is_empty()).then(|| self.rng.below(self.pool.len()));
        let before: fmi2FMUstate = into.map_or(std::ptr::null_mut(), |i| self.pool[i].ptr);
        let mut p = before;
        // an exact-size copy, so reading past the end is caught by ASan/valgrind
        let bytes: Box<[u8]> = blob.bytes.clone().into_boxed_slice();
        let comp = self.slots[k].comp;
        // SAFETY: the buffer has exactly bytes.len() bytes (or NULL); &mut p is valid or NULL
        let status = unsafe {
            (self.api.fmi2DeSerializeFMUstate)(
                comp,
                if kind == 2 {
                    std::ptr::null()
                } else {
                    bytes.as_ptr() as *const fmi2Byte
                },
                bytes.len(),
                if kind == 3 {
                    std::ptr::null_mut()
                } else {
                    &mut p
                },
            )
        };
        self.post(
            &pre,
            status,
            false,
            format!(
                "fmi2DeSerializeFMUstate({} {} bytes, {})",
                blob.what,
                bytes.len(),
                match (kind, into) {
                    (2, _) => "NULL buffer".to_string(),
                    (3, _) => "NULL out".to_string(),
                    (_, Some(i)) => format!("into state{i}"),
                    _ => "&NULL".to_string(),
                }
            ),
        );
        if pre.fatal || !pre.allowed {
            return;
        }
        if kind >= 2 {
            self.check(&pre, status == ERROR, Basis::Checklist, || {
                "a NULL buffer or out-pointer must give fmi2Error".into()
            });
            return;
        }
        if status != OK {
            self.stats.deserialized_refused += 1;
            self.check(&pre, p == before, Basis::Contract, || {
                "a refused buffer changed *FMUstate".into()
            });
            self.check(
                &pre,
                !matches!(blob.expect, Expect::Valid(..)),
                Basis::Checklist,
                || "bytes from fmi2SerializeFMUstate refused (checklist §7.8)".into(),
            );
            return;
        }
        self.stats.deserialized_ok += 1;
        if p.is_null() {
            self.violate(&pre, Basis::Standard, "fmi2OK but *FMUstate is NULL".into());
            return;
        }
        let (sh, probe) = match blob.expect {
            Expect::Reject => {
                self.violate(
                    &pre,
                    Basis::Checklist,
                    format!(
                        "a corrupt buffer ({}) was accepted (checklist §7.8: reject bad buffers)",
                        blob.what
                    ),
                );
                let mut sh = self.slots[k].sh.clone();
                sh.crafted = true;
                sh.time = None;
                sh.stop = None;
                sh.values.iter_mut().for_each(|x| *x = None);
                (sh, None)
            }
            Expect::Valid(sh, probe) => (sh, probe),
            Expect::Maybe(sh) => (sh, None),
        };
        let saved = Saved {
            ptr: p,
            origin: blob.what,
            sh,
            probe,
        };
        match into {
            Some(i) => {
                if p != before {
                    self.note(
                        "fmi2DeSerializeFMUstate returned a new pointer for an existing state"
                            .into(),
                    );
                }
                self.pool[i] = saved;
            }
            None if self.pool.len() < POOL_MAX => self.pool.push(saved),
            None => {
                let i = self.rng.below(self.pool.len());
                // the old state is live and ours; freed exactly once
                self.free_state_probe(k, self.pool[i].ptr);
                self.pool[i] = saved;
            }
        }
    }

    /// Frees a state as part of the harness's housekeeping (counted as a probe).
    fn free_state_probe(&mut self, k: usize, mut p: fmi2FMUstate) {
        let pre = self.pre(Some(k), Func::FreeFmuState);
        let comp = self.slots[k].comp;
        // SAFETY: p is a live state of ours
        let status = unsafe { (self.api.fmi2FreeFMUstate)(comp, &mut p) };
        self.post(&pre, status, true, "fmi2FreeFMUstate(housekeeping)".into());
    }

    // ------------------------------------------------------------------ stepping

    fn do_step(&mut self, k: usize) {
        // the oracle reads the time and the probe first (both allowed in StepComplete)
        let in_step = self.slots[k].sh.state == St::StepComplete && !self.slots[k].fatal;
        if in_step && self.slots[k].sh.time.is_none() {
            match self.sets.time {
                Some(t) => {
                    self.get_real_of(k, Some(vec![t]), true);
                }
                None => self.slots[k].sh.time = self.last_successful_time(k),
            }
        }
        let before = if in_step { self.probe_bits(k) } else { None };
        let pre = self.pre(Some(k), Func::DoStep);
        let now = self.slots[k].sh.time;
        let stop = self.slots[k].sh.stop;
        let r = &mut self.rng;
        let base = now.unwrap_or(0.0);
        let scale = base.abs().max(1.0);
        let valid_call = self.valid;
        let t = match r.weighted(&[82, 8, if valid_call { 0 } else { 30 }]) {
            0 => base,
            1 => {
                let ulps = 1 + r.below(3) as u64;
                if r.chance(0.5) && base != 0.0 {
                    f64::from_bits(base.to_bits() + ulps)
                } else {
                    base + base.abs()
                        * f64::EPSILON
                        * (ulps as f64)
                        * if r.chance(0.5) { 1.0 } else { -1.0 }
                }
            }
            _ => match r.below(3) {
                0 => {
                    base + scale
                        * r.log_uniform(1e-5, 10.0)
                        * if r.chance(0.5) { 1.0 } else { -1.0 }
                }
                _ => *r.pick(&SPECIAL),
            },
        };
        let mut h = match r.weighted(&[62, 8, 16, 1, if valid_call { 0 } else { 30 }]) {
            0 => r.log_uniform(1e-6, 1e-2),
            1 => r.log_uniform(1e-9, 1e-6),
            2 => r.log_uniform(1e-2, 0.1),
            3 => r.log_uniform(0.1, 10.0),
            _ => *r.pick(&[
                0.0,
                -0.0,
                -1e-3,
                -1.0,
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                1e300,
                5e-324,
                f64::MIN,
            ]),
        };
        let no_set: fmi2Boolean = *r.pick(&[0, 1, 1, 2]);
        // throughput: a configuration that stepped slowly before, or a crafted state, gets
        // short steps
        if h.is_finite() && h > self.cfg.max_step {
            h = self.cfg.max_step;
        }
        let known_hard = before
            .as_ref()
            .is_some_and(|b| self.hard_probes.contains(b));
        let sh = &self.slots[k].sh;
        if h.is_finite() && h > 0.0 && (sh.hard || known_hard || sh.crafted) {
            h = h.min(1e-5);
        }
        // keep clear of the FMU's 1e-9 tolerance on the stop time: exactly at it instead;
        // a valid call steps to the stop time at most
        if let (Some(Some(s)), Some(now)) = (stop, now) {
            let end = (t + h).max(now);
            let band = 1e-6 * s.abs().max(1.0);
            if end > s && (end <= s + band || valid_call) && s - t > 0.0 {
                h = s - t;
            }
        }
        let comp = self.slots[k].comp;
        // SAFETY: scalars only
        let status = unsafe { (self.api.fmi2DoStep)(comp, t, h, no_set) };
        self.post(
            &pre,
            status,
            false,
            format!("fmi2DoStep({t:e}, {h:e}, {no_set})"),
        );
        if pre.fatal || !pre.allowed {
            return;
        }
        // classify the arguments (the checklist: h > 0 and finite; t equal to the FMU's
        // time within a relative tolerance; the standard: not past the stop time)
        let Some(now) = now else { return };
        let h_ok = h.is_finite() && h > 0.0;
        let dt = (t - now).abs();
        let t_ok = dt <= 1e-12 * now.abs().max(1.0);
        let t_bad = t.is_nan() || dt > 1e-6 * now.abs().max(1.0);
        let end = (t + h).max(now);
        let (stop_ok, stop_bad) = match stop {
            Some(None) => (true, false),
            Some(Some(s)) => (end <= s, end > s + 1e-6 * s.abs().max(1.0)),
            None => (false, false),
        };
        let invalid = !h_ok || t_bad || stop_bad;
        let valid = h_ok && t_ok && stop_ok;
        let hook = self.slots[k].hook;
        if status == FATAL {
            return;
        }
        if hook && valid && status != FATAL {
            self.violate(
                &pre,
                Basis::Contract,
                "the panic test hook did not fire".into(),
            );
        }
        if status == OK || status == WARNING {
            self.check(&pre, !invalid, if stop_bad && h_ok && !t_bad { Basis::Standard } else { Basis::Checklist }, || {
                format!(
                    "accepted an invalid step (h {h:e}, t {t:e} vs FMU time {now:e}, stop {stop:?}): checklist §7.9 / FMI 2.0 §2.1.6"
                )
            });
            self.stats.successful_steps += 1;
            self.stats.simulated_time += end - now;
            // a runaway must end in fmi2Error, not be stepped on (checklist §7.10)
            if let Some(what) = self.beyond_bounds(k) {
                self.violate(
                    &pre,
                    Basis::Contract,
                    format!("fmi2OK from fmi2DoStep but {what}: a runaway must give fmi2Error"),
                );
            }
            let sh = &mut self.slots[k].sh;
            sh.time = if valid { Some(end) } else { None };
            if self.rng.chance(0.3) {
                self.probe_bits(k);
            }
            return;
        }
        if status == DISCARD {
            // FMI 2.0 §4.2.4: a subinterval was computed; StepFailed, time unknown
            self.stats.failed_steps += 1;
            let sh = &mut self.slots[k].sh;
            sh.state = St::StepFailed;
            sh.time = None;
            return;
        }
        if status != ERROR {
            return;
        }
        self.stats.failed_steps += 1;
        if valid {
            // the integrator gave up (typically after its 20 000-step budget, seconds of
            // wall time): step this configuration briefly from now on. Decided on the
            // outcome, never on wall time, so that a seed replays the same calls.
            self.slots[k].sh.hard = true;
            if let Some(b) = &before {
                if self.hard_probes.len() < 64 && !self.hard_probes.contains(b) {
                    self.hard_probes.push(b.clone());
                }
            }
        }
        // which state is the instance in now? A refusal keeps StepComplete, a failed step
        // is StepFailed (the crate's contract); ask the FMU if in doubt or at random
        // (a crafted state may lack its simulation, which then fails to build: no StepFailed)
        let expected = if invalid {
            Some(St::StepComplete)
        } else if valid && !pre.crafted {
            Some(St::StepFailed)
        } else {
            None
        };
        let learned = if expected.is_none() || self.rng.chance(0.5) {
            self.which_state(k)
        } else {
            None
        };
        let state = match (expected, learned) {
            (Some(e), Some(l)) => {
                self.check(&pre, e == l, Basis::Contract, || {
                    format!("after fmi2Error from fmi2DoStep the instance is in {l:?}, expected {e:?} (refusal keeps the state; a failed step is StepFailed)")
                });
                l
            }
            (Some(e), None) => e,
            (None, Some(l)) => l,
            (None, None) => St::StepFailed,
        };
        self.slots[k].sh.state = state;
        // the state before the step is kept
        if let Some(before) = before {
            let pre2 = self.pre(Some(k), Func::DoStep);
            if let Some(after) = self.probe_bits(k) {
                self.check(&pre2, after == before, Basis::Contract, || {
                    "after a failed fmi2DoStep fmi2GetReal does not return the state before the step".into()
                });
            }
        }
    }

    /// Tells StepComplete from StepFailed after a failed step: an input set to its own
    /// value is taken in StepComplete and refused in StepFailed.
    fn which_state(&mut self, k: usize) -> Option<St> {
        let vr = self.sets.stim;
        let v = self.get_real_of(k, Some(vec![vr]), true)?[0];
        let pre = self.pre(Some(k), Func::SetReal);
        let comp = self.slots[k].comp;
        // SAFETY: one-element arrays
        let status = unsafe { (self.api.fmi2SetReal)(comp, &vr, 1, &v) };
        // this probe is checked only for the state it reveals
        let pre = Pre {
            allowed: true,
            ..pre
        };
        self.post(
            &pre,
            status,
            true,
            format!("fmi2SetReal([{vr}], [{v:e}]) (state probe)"),
        );
        match status {
            OK => Some(St::StepComplete),
            ERROR => Some(St::StepFailed),
            _ => None,
        }
    }

    // ------------------------------------------------------------------ the rest

    fn unsupported(&mut self, k: usize, f: Func) {
        let pre = self.pre(Some(k), f);
        let n = self.rng.below(4);
        let vrs: Vec<u32> = (0..n).map(|_| *self.rng.pick(&self.sets.outputs)).collect();
        let order: Vec<i32> = (0..n).map(|_| *self.rng.pick(&[1, 0, -1, 2])).collect();
        let vals: Vec<f64> = (0..n).map(|_| *self.rng.pick(&SPECIAL)).collect();
        let mut out = vec![0.0f64; n];
        let null = self.rng.chance(0.3);
        let comp = self.slots[k].comp;
        let vp = if null { std::ptr::null() } else { vrs.as_ptr() };
        // SAFETY: arrays have n elements or are NULL
        let status = unsafe {
            match f {
                Func::GetDirectionalDerivative => (self.api.fmi2GetDirectionalDerivative)(
                    comp,
                    vp,
                    n,
                    vp,
                    n,
                    vals.as_ptr(),
                    out.as_mut_ptr(),
                ),
                Func::SetRealInputDerivatives => (self.api.fmi2SetRealInputDerivatives)(
                    comp,
                    vp,
                    n,
                    order.as_ptr(),
                    vals.as_ptr(),
                ),
                Func::GetRealOutputDerivatives => (self.api.fmi2GetRealOutputDerivatives)(
                    comp,
                    vp,
                    n,
                    order.as_ptr(),
                    out.as_mut_ptr(),
                ),
                _ => (self.api.fmi2CancelStep)(comp),
            }
        };
        self.post(
            &pre,
            status,
            false,
            format!("{}({n} refs{})", f.name(), if null { ", NULL" } else { "" }),
        );
        if !pre.fatal {
            self.check(&pre, status == ERROR, Basis::Checklist, || {
                "unsupported capability (or no step in progress): fmi2Error with a log line (checklist §1)".into()
            });
        }
    }

    fn status_query(&mut self, k: usize, f: Func) {
        let pre = self.pre(Some(k), f);
        let kind: fmi2StatusKind = match self.rng.weighted(&[70, 30]) {
            0 => self.rng.below(4) as i32,
            _ => *self.rng.pick(&[-1, 4, 99, i32::MIN, i32::MAX]),
        };
        let null = self.rng.chance(0.08);
        let comp = self.slots[k].comp;
        let (mut st, mut re, mut int, mut b) = (-7i32, f64::NAN, -7i32, -7i32);
        let mut s: fmi2String = std::ptr::null();
        // SAFETY: out-pointers are valid or NULL
        let status = unsafe {
            match f {
                Func::GetStatus => (self.api.fmi2GetStatus)(
                    comp,
                    kind,
                    if null { std::ptr::null_mut() } else { &mut st },
                ),
                Func::GetRealStatus => (self.api.fmi2GetRealStatus)(
                    comp,
                    kind,
                    if null { std::ptr::null_mut() } else { &mut re },
                ),
                Func::GetIntegerStatus => (self.api.fmi2GetIntegerStatus)(
                    comp,
                    kind,
                    if null { std::ptr::null_mut() } else { &mut int },
                ),
                Func::GetBooleanStatus => (self.api.fmi2GetBooleanStatus)(
                    comp,
                    kind,
                    if null { std::ptr::null_mut() } else { &mut b },
                ),
                _ => (self.api.fmi2GetStringStatus)(
                    comp,
                    kind,
                    if null { std::ptr::null_mut() } else { &mut s },
                ),
            }
        };
        self.post(
            &pre,
            status,
            false,
            format!(
                "{}(kind {kind}{})",
                f.name(),
                if null { ", NULL" } else { "" }
            ),
        );
        if pre.fatal || !pre.allowed || null {
            return;
        }
        // which kinds have an answer for a synchronous FMU: fmi2LastSuccessfulTime (2) as
        // a Real, fmi2Terminated (3) as a Boolean
        let answerable = matches!(
            (f, kind),
            (Func::GetRealStatus, 2) | (Func::GetBooleanStatus, 3)
        );
        if answerable {
            self.check(
                &pre,
                status == OK || status == DISCARD,
                Basis::Standard,
                || "an answerable status query failed".into(),
            );
            if status == OK && f == Func::GetRealStatus {
                if let Some(t) = self.slots[k].sh.time {
                    self.check(&pre, same(re, t), Basis::Standard, || {
                        format!("fmi2LastSuccessfulTime = {re:e}, the FMU's time is {t:e}")
                    });
                }
            }
            if status == OK && f == Func::GetBooleanStatus {
                self.check(
                    &pre,
                    b == FMI2_FALSE || b == FMI2_TRUE,
                    Basis::Standard,
                    || format!("fmi2Terminated = {b}"),
                );
            }
        } else if status == ERROR {
            if (0..4).contains(&kind) {
                self.deviation(&pre, Deviation::StatusQueryError);
            }
        } else {
            self.check(&pre, status == DISCARD, Basis::Standard, || {
                "an unavailable status must give fmi2Discard (FMI 2.0 §4.2.3) or fmi2Error".into()
            });
        }
    }

    // ------------------------------------------------------------------ the end

    /// Frees every FMU state and instance, then checks the process-wide counters.
    fn cleanup(&mut self) {
        if !self.pool.is_empty() {
            // a live, healthy instance to free the states with
            while self.slots.iter().all(|s| s.fatal) {
                self.instantiate();
            }
            let k = self.slots.iter().position(|s| !s.fatal).unwrap_or(0);
            while let Some(s) = self.pool.pop() {
                self.free_state_probe(k, s.ptr);
            }
        }
        while !self.slots.is_empty() {
            let last = self.slots.len() - 1;
            self.free_instance(last);
        }
        let sf = STEP_FINISHED_CALLS.load(Ordering::Relaxed) - self.step_finished_at_start;
        if sf != 0 {
            let pre = self.pre(None, Func::DoStep);
            self.violate(
                &pre,
                Basis::Standard,
                format!("stepFinished called {sf} times by a synchronous FMU"),
            );
        }
        let (a, fr) = (
            ALLOCATE_CALLS.load(Ordering::Relaxed),
            FREE_CALLS.load(Ordering::Relaxed),
        );
        self.note(format!(
            "host allocateMemory called {a} times, freeMemory {fr} times"
        ));
    }
}
