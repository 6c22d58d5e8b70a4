//! Soak and threads: `cargo bench --bench soak` (`ARM26_SOAK_RUNS=N` for fewer
//! than 1000 runs per phase).
//!
//! The reference flexion (src/reference.rs, 1 s, 1 ms communication steps) through the
//! real `Arm26.fmu` loaded once by the project's importer, every Real output read at
//! every communication point:
//!
//! 1. 1000 runs through one instance, `fmi2Reset` + setup + initialization between runs;
//! 2. 1000 runs through fresh instances (fmi2Instantiate … fmi2FreeInstance each);
//! 3. 8 threads × 8 instances each (stepped in turn, instance s of thread t on input
//!    variant (s + t) mod 8: the flexion plus an elbow torque pulse of (v − 4) N m over
//!    [200, 238) ms), against the same 64 runs one after the other on one thread.
//!
//! Every run is compared with its reference (the first run of phase 1; the serial run of
//! its variant) bit for bit (`f64::to_bits`) at every communication point. Printed: runs,
//! wall time, VmHWM (peak RSS, reset at the start of each phase through
//! /proc/self/clear_refs) and VmRSS from /proc/self/status after run 100 and after the
//! last run, the largest VmRSS over the first and the last 100 runs, the malloc heap in
//! use (glibc mallinfo2), an FNV-1a hash of all outputs at all steps, and the verdicts.

#[path = "../tests/common/mod.rs"]
mod common;

use arm26::master::{Fmu, Instance};
use arm26::reference;
use common::vr::*;
use common::{table, Causality, Type};
use std::sync::Arc;
use std::time::Instant;

const STEPS: usize = 1000;
const DT: f64 = 1e-3;
/// The plain reference flexion among the variants.
const REFERENCE: usize = 4;

fn outputs() -> Vec<u32> {
    table()
        .iter()
        .filter(|v| v.ty == Type::Real && v.causality == Causality::Output)
        .map(|v| v.vr)
        .collect()
}

fn pulse(v: usize, k: usize) -> f64 {
    if (200..238).contains(&k) {
        v as f64 - 4.0
    } else {
        0.0
    }
}

/// FNV-1a over the bits of every output at every step.
#[derive(Clone, Copy)]
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
    fn add(&mut self, bits: u64) {
        for b in bits.to_le_bytes() {
            self.0 = (self.0 ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

/// What one run leaves: every output at every step as bits (only when recording), the
/// hash, the outputs at the end, and the first mismatch against a reference.
struct Run {
    rows: Vec<Vec<u64>>,
    hash: u64,
    last: Vec<f64>,
    mismatch: Option<(usize, usize)>,
}

/// Runs variant `v` on a ready instance; records every row if `want` is None, otherwise
/// compares every row with `want`.
fn run(i: &mut Instance, v: usize, outs: &[u32], want: Option<&[Vec<u64>]>) -> Run {
    let stim: [u32; 6] = std::array::from_fn(|m| ARM26_VR_STIMULATION + m as u32);
    let mut row = vec![0.0; outs.len()];
    let mut r = Run {
        rows: Vec::new(),
        hash: 0,
        last: Vec::new(),
        mismatch: None,
    };
    let mut h = Fnv::new();
    for k in 0..STEPS {
        let t = k as f64 * DT;
        i.set_real(&stim, &reference::stimulation(t)).expect("u");
        i.set_real(&[ARM26_VR_EXTERNAL_TORQUE + 1], &[pulse(v, k)])
            .expect("tau");
        i.do_step(t, DT).expect("step");
        i.get_real(outs, &mut row).expect("get");
        let bits: Vec<u64> = row.iter().map(|x| x.to_bits()).collect();
        bits.iter().for_each(|b| h.add(*b));
        match want {
            None => r.rows.push(bits),
            Some(w) => {
                if r.mismatch.is_none() {
                    if let Some(n) = (0..bits.len()).find(|&n| bits[n] != w[k][n]) {
                        r.mismatch = Some((k, n));
                    }
                }
            }
        }
    }
    r.hash = h.0;
    r.last = row;
    r
}

fn restart(i: &mut Instance) {
    i.reset().expect("reset");
    i.setup_experiment(None, 0.0, None).expect("setup");
    i.enter_initialization_mode().expect("enter");
    i.exit_initialization_mode().expect("exit");
}

/// A field of /proc/self/status in KiB.
fn status_kib(field: &str) -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    s.lines()
        .find_map(|l| l.strip_prefix(field)?.strip_prefix(':'))
        .and_then(|v| v.split_whitespace().next()?.parse().ok())
        .unwrap_or(0)
}

/// Resets VmHWM to the current RSS (Linux ≥ 4.0).
fn reset_peak() {
    let _ = std::fs::write("/proc/self/clear_refs", "5");
}

#[repr(C)]
#[derive(Default)]
struct Mallinfo2 {
    arena: usize,
    ordblks: usize,
    smblks: usize,
    hblks: usize,
    hblkhd: usize,
    usmblks: usize,
    fsmblks: usize,
    uordblks: usize,
    fordblks: usize,
    keepcost: usize,
}

unsafe extern "C" {
    fn mallinfo2() -> Mallinfo2;
}

fn heap_kib() -> u64 {
    // SAFETY: glibc ≥ 2.33; takes nothing, returns a struct
    let m = unsafe { mallinfo2() };
    ((m.uordblks + m.hblkhd) / 1024) as u64
}

struct Memory {
    hwm: u64,
    rss: u64,
    heap: u64,
}

fn memory() -> Memory {
    Memory {
        hwm: status_kib("VmHWM"),
        rss: status_kib("VmRSS"),
        heap: heap_kib(),
    }
}

/// One soak phase of `n` runs; `next(k)` gives the instance for run k (0-based) and the
/// run is compared with `reference` (or recorded as the reference when it is None and
/// k = 0). Returns the reference rows.
fn phase(
    name: &str,
    n: usize,
    outs: &[u32],
    mut reference: Option<Vec<Vec<u64>>>,
    mut with_instance: impl FnMut(usize, &mut dyn FnMut(&mut Instance)),
) -> Vec<Vec<u64>> {
    reset_peak();
    let start = Instant::now();
    let (mut at100, mut rss_first, mut rss_last) = (None, 0u64, 0u64);
    let (mut identical, mut first_bad) = (0usize, None);
    let mut hashes = std::collections::BTreeSet::new();
    let mut last = Vec::new();
    for k in 0..n {
        with_instance(k, &mut |i| {
            let r = run(i, REFERENCE, outs, reference.as_deref());
            if reference.is_none() {
                reference = Some(r.rows);
                identical += 1;
            } else if r.mismatch.is_none() {
                identical += 1;
            } else if first_bad.is_none() {
                first_bad = Some((k + 1, r.mismatch.unwrap()));
            }
            hashes.insert(r.hash);
            last = r.last;
        });
        let rss = status_kib("VmRSS");
        if k < 100 {
            rss_first = rss_first.max(rss);
        }
        if k + 100 >= n {
            rss_last = rss_last.max(rss);
        }
        if k + 1 == 100.min(n) {
            at100 = Some(memory());
        }
    }
    let wall = start.elapsed().as_secs_f64();
    let end = memory();
    let at100 = at100.expect("at least one run");
    println!(
        "## {name}: {n} runs in {wall:.2} s wall ({:.1} ms per 1 s run)",
        wall * 1e3 / n as f64
    );
    println!(
        "   after run {:>4}: VmHWM {:>7} KiB  VmRSS {:>7} KiB  heap in use {:>6} KiB",
        100.min(n),
        at100.hwm,
        at100.rss,
        at100.heap
    );
    println!(
        "   after run {n:>4}: VmHWM {:>7} KiB  VmRSS {:>7} KiB  heap in use {:>6} KiB",
        end.hwm, end.rss, end.heap
    );
    println!(
        "   largest VmRSS over runs 1-100: {rss_first} KiB, over runs {}-{n}: {rss_last} KiB ({:+} KiB); peak RSS growth run 100 -> {n}: {:+} KiB; heap growth: {:+} KiB",
        n.saturating_sub(99).max(1),
        rss_last as i64 - rss_first as i64,
        end.hwm as i64 - at100.hwm as i64,
        end.heap as i64 - at100.heap as i64
    );
    let hashes: Vec<String> = hashes.iter().map(|h| format!("{h:016x}")).collect();
    println!(
        "   bit-identical to the reference run at every communication point: {identical}/{n} ({}); hash of all outputs at all steps: {}",
        if identical == n { "yes" } else { "NO" },
        hashes.join(", ")
    );
    if let Some((run, (k, o))) = first_bad {
        println!("   first difference: run {run}, step {k}, output {o}");
    }
    println!(
        "   final outputs ({} Real): elbow.angle = {:.17e} rad",
        last.len(),
        outs.iter()
            .position(|&vr| vr == ARM26_VR_ANGLE + ARM26_JOINT_ELBOW)
            .map_or(f64::NAN, |n| last[n])
    );
    reference.expect("reference")
}

fn main() {
    // `cargo bench` passes `--bench`; nothing else is taken
    let n: usize = std::env::var("ARM26_SOAK_RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1000)
        .max(1);
    let fmu: Arc<Fmu> = common::load_fmu();
    let outs = outputs();
    println!(
        "# soak: the reference flexion through Arm26.fmu, {STEPS} steps of {DT} s, {} Real outputs read per step",
        outs.len()
    );
    let start_rss = memory();
    println!(
        "   at start (FMU loaded): VmHWM {} KiB  VmRSS {} KiB  heap in use {} KiB",
        start_rss.hwm, start_rss.rss, start_rss.heap
    );

    let mut one = common::ready(&fmu, "soak-reset");
    let reference = phase(
        "one instance, fmi2Reset between runs",
        n,
        &outs,
        None,
        |k, f| {
            if k > 0 {
                restart(&mut one);
            }
            f(&mut one)
        },
    );
    drop(one);
    let reference = phase(
        "fresh instance per run",
        n,
        &outs,
        Some(reference),
        |k, f| f(&mut common::ready(&fmu, &format!("soak-fresh-{k}"))),
    );
    assert!(!reference.is_empty());

    // threads: serial references per variant, then 64 serial runs, then 8 × 8 in parallel
    let serial: Arc<Vec<Vec<Vec<u64>>>> = Arc::new(
        (0..8)
            .map(|v| run(&mut common::ready(&fmu, "serial"), v, &outs, None).rows)
            .collect(),
    );
    let start = Instant::now();
    let mut serial_ok = 0;
    for t in 0..8 {
        for s in 0..8 {
            let v = (s + t) % 8;
            let r = run(
                &mut common::ready(&fmu, "serial"),
                v,
                &outs,
                Some(&serial[v]),
            );
            serial_ok += usize::from(r.mismatch.is_none());
        }
    }
    let serial_wall = start.elapsed().as_secs_f64();
    let start = Instant::now();
    let handles: Vec<_> = (0..8)
        .map(|t| {
            let (fmu, serial, outs) = (fmu.clone(), serial.clone(), outs.clone());
            std::thread::spawn(move || {
                let stim: [u32; 6] = std::array::from_fn(|m| ARM26_VR_STIMULATION + m as u32);
                let mut row = vec![0.0; outs.len()];
                let mut inst: Vec<(usize, Instance, bool)> = (0..8)
                    .map(|s| {
                        (
                            (s + t) % 8,
                            common::ready(&fmu, &format!("t{t}-s{s}")),
                            true,
                        )
                    })
                    .collect();
                for k in 0..STEPS {
                    let tk = k as f64 * DT;
                    for (v, i, same) in inst.iter_mut() {
                        i.set_real(&stim, &reference::stimulation(tk)).expect("u");
                        i.set_real(&[ARM26_VR_EXTERNAL_TORQUE + 1], &[pulse(*v, k)])
                            .expect("tau");
                        i.do_step(tk, DT).expect("step");
                        i.get_real(&outs, &mut row).expect("get");
                        *same &= row
                            .iter()
                            .zip(&serial[*v][k])
                            .all(|(x, w)| x.to_bits() == *w);
                    }
                }
                inst.iter().filter(|x| x.2).count()
            })
        })
        .collect();
    let parallel_ok: usize = handles.into_iter().map(|h| h.join().expect("thread")).sum();
    let parallel_wall = start.elapsed().as_secs_f64();
    println!(
        "## 8 threads x 8 instances: 64 runs in {parallel_wall:.2} s wall; the same 64 runs serially: {serial_wall:.2} s ({:.2}x on {} cores)",
        serial_wall / parallel_wall,
        std::thread::available_parallelism().map_or(1, |n| n.get())
    );
    println!(
        "   serial runs bit-identical to the serial reference of their variant: {serial_ok}/64; parallel runs bit-identical to serial: {parallel_ok}/64 ({})",
        if parallel_ok == 64 && serial_ok == 64 { "yes" } else { "NO" }
    );
    let end = memory();
    println!(
        "   at the end: VmHWM {} KiB  VmRSS {} KiB  heap in use {} KiB",
        end.hwm, end.rss, end.heap
    );
}
