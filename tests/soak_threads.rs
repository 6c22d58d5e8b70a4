//! Soak and threads, the short version that runs in `cargo test` (the long one is
//! `cargo bench --bench soak`): the reference flexion (src/reference.rs) through the real
//! `Arm26.fmu`, 1 ms communication steps, every Real output read at every communication
//! point and compared bit for bit (`f64::to_bits`):
//!
//! - 50 runs through one instance with `fmi2Reset` between them and 50 runs through fresh
//!   instances are bit-identical to the first run, and the malloc heap does not grow;
//! - 8 threads × 8 instances each (stepped in turn, every instance on its own input
//!   variant) are bit-identical to the same variants run one after the other.
//!
//! The memory bound: bytes in use in the malloc heap (glibc `mallinfo2`, all arenas, the
//! FMU binary and the importer share the one libc heap) after run 10 and after run 50 must
//! differ by less than 64 KiB. A run allocates and frees the same blocks every time, so a
//! steady state is reached after the first runs (measured: +0 B, in this test and over
//! 1000 runs in the bench); leaking 2 KiB per run (checked by a deliberate leak: +82 KB)
//! or one block per communication step (≥ 32 B × 1000 × 40) fails it. RSS is not used
//! here: it moves with page reuse and other tests' threads; the bench reports it.

mod common;
use arm26::master::{Fmu, Instance};
use arm26::reference;
use common::vr::*;
use common::{table, Causality, Type};
use std::sync::{Arc, Mutex};

/// Communication steps of the 1 s flexion (1 ms).
const STEPS: usize = 1000;
const DT: f64 = 1e-3;

/// The tests of this file measure the process's heap: one at a time.
static SERIAL: Mutex<()> = Mutex::new(());

fn lock() -> std::sync::MutexGuard<'static, ()> {
    SERIAL.lock().unwrap_or_else(|e| e.into_inner())
}

/// Value references of every Real output, in table order.
fn outputs() -> Vec<u32> {
    table()
        .iter()
        .filter(|v| v.ty == Type::Real && v.causality == Causality::Output)
        .map(|v| v.vr)
        .collect()
}

/// One run's outputs: `STEPS` rows of every Real output as bits.
type Trajectory = Vec<Vec<u64>>;

/// The inputs of variant `v`: the reference stimulation plus an elbow torque pulse of
/// (v − 4) N m over [200, 238) ms (variant 4 is the plain reference flexion).
fn pulse(v: usize, k: usize) -> f64 {
    if (200..238).contains(&k) {
        v as f64 - 4.0
    } else {
        0.0
    }
}

/// One communication step `k` of variant `v`: inputs, fmi2DoStep, all outputs as bits.
fn step(i: &mut Instance, v: usize, k: usize, outs: &[u32], row: &mut [f64]) -> Vec<u64> {
    let stim: [u32; 6] = std::array::from_fn(|m| ARM26_VR_STIMULATION + m as u32);
    let t = k as f64 * DT;
    i.set_real(&stim, &reference::stimulation(t)).expect("u");
    i.set_real(&[ARM26_VR_EXTERNAL_TORQUE + 1], &[pulse(v, k)])
        .expect("tau");
    i.do_step(t, DT)
        .unwrap_or_else(|e| panic!("variant {v}, step {k}: {e}"));
    i.get_real(outs, row).expect("get");
    row.iter().map(|x| x.to_bits()).collect()
}

/// A full run of variant `v`, recorded.
fn record(i: &mut Instance, v: usize) -> Trajectory {
    let outs = outputs();
    let mut row = vec![0.0; outs.len()];
    (0..STEPS).map(|k| step(i, v, k, &outs, &mut row)).collect()
}

/// A full run of variant `v` compared with `want` as it goes; the first differing
/// communication point and output, if any.
fn compare(i: &mut Instance, v: usize, want: &Trajectory) -> Option<String> {
    let outs = outputs();
    let mut row = vec![0.0; outs.len()];
    for (k, w) in want.iter().enumerate() {
        let got = step(i, v, k, &outs, &mut row);
        if let Some(n) = (0..got.len()).find(|&n| got[n] != w[n]) {
            return Some(format!(
                "step {k}, {}: {:e} instead of {:e}",
                table().iter().find(|x| x.vr == outs[n]).unwrap().name,
                f64::from_bits(got[n]),
                f64::from_bits(w[n])
            ));
        }
    }
    None
}

fn restart(i: &mut Instance) {
    i.reset().expect("reset");
    i.setup_experiment(None, 0.0, None).expect("setup");
    i.enter_initialization_mode().expect("enter");
    i.exit_initialization_mode().expect("exit");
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

/// Bytes in use in the malloc heap: small blocks in all arenas plus mmapped blocks.
fn heap_in_use() -> usize {
    // SAFETY: glibc ≥ 2.33 (this project needs 2.34); takes nothing, returns a struct
    let m = unsafe { mallinfo2() };
    m.uordblks + m.hblkhd
}

const RUNS: usize = 50;
const WARM: usize = 10;
const HEAP_BOUND: usize = 64 * 1024;

/// Runs `RUNS` more flexions with `run(k)` (k = 1..=RUNS; each compares itself with the
/// first run and returns the first difference) and checks the heap growth from run
/// `WARM` to run `RUNS`.
fn soak(what: &str, mut run: impl FnMut(usize) -> Option<String>) {
    let mut warm = 0;
    for k in 1..=RUNS {
        if let Some(diff) = run(k) {
            panic!("{what}: run {k} differs from the first run at {diff}");
        }
        if k == WARM {
            warm = heap_in_use();
        }
    }
    let end = heap_in_use();
    let growth = end as i64 - warm as i64;
    eprintln!(
        "{what}: heap in use {warm} B after run {WARM}, {end} B after run {RUNS} ({growth:+} B)"
    );
    assert!(
        growth < HEAP_BOUND as i64,
        "{what}: the heap grew by {growth} B from run {WARM} to run {RUNS} (bound {HEAP_BOUND} B): a leak"
    );
}

#[test]
fn fifty_runs_through_one_instance_with_reset_are_bit_identical_and_leak_nothing() {
    let _g = lock();
    let fmu = common::load_fmu();
    let mut i = common::ready(&fmu, "soak-reset");
    let first = record(&mut i, 4);
    soak("fmi2Reset", |_| {
        restart(&mut i);
        compare(&mut i, 4, &first)
    });
}

#[test]
fn fifty_runs_through_fresh_instances_are_bit_identical_and_leak_nothing() {
    let _g = lock();
    let fmu = common::load_fmu();
    let first = record(&mut common::ready(&fmu, "soak-fresh"), 4);
    soak("fresh instances", |k| {
        let mut i = common::ready(&fmu, &format!("soak-fresh-{k}"));
        compare(&mut i, 4, &first)
    });
}

/// Eight threads drive eight instances each, stepping them in turn; instance `s` of thread
/// `t` runs variant (s + t) mod 8, so neighbours in a thread and the same slot in other
/// threads always differ.
fn eight_by_eight(fmu: &Arc<Fmu>, serial: &Arc<Vec<Trajectory>>) -> Vec<String> {
    let handles: Vec<_> = (0..8)
        .map(|t| {
            let (fmu, serial) = (fmu.clone(), serial.clone());
            std::thread::spawn(move || {
                let outs = outputs();
                let mut row = vec![0.0; outs.len()];
                let mut inst: Vec<(usize, Instance)> = (0..8)
                    .map(|s| {
                        let v = (s + t) % 8;
                        (v, common::ready(&fmu, &format!("t{t}-s{s}")))
                    })
                    .collect();
                let mut diffs = Vec::new();
                for k in 0..STEPS {
                    for (s, (v, i)) in inst.iter_mut().enumerate() {
                        let got = step(i, *v, k, &outs, &mut row);
                        if got != serial[*v][k] && diffs.len() < 4 {
                            diffs.push(format!("thread {t}, instance {s} (variant {v}), step {k}"));
                        }
                    }
                }
                diffs
            })
        })
        .collect();
    handles
        .into_iter()
        .flat_map(|h| h.join().expect("thread panicked"))
        .collect()
}

#[test]
fn eight_threads_by_eight_instances_are_bit_identical_to_serial() {
    let _g = lock();
    let fmu = common::load_fmu();
    let serial: Arc<Vec<Trajectory>> = Arc::new(
        (0..8)
            .map(|v| record(&mut common::ready(&fmu, "serial"), v))
            .collect(),
    );
    // the variants really differ (after the pulse), so a mix-up would be seen
    for v in 1..8 {
        assert_ne!(serial[v][STEPS - 1], serial[0][STEPS - 1], "variant {v}");
    }
    let diffs = eight_by_eight(&fmu, &serial);
    assert!(
        diffs.is_empty(),
        "parallel runs differ from serial: {diffs:?}"
    );
}

/// Loading and unloading the FMU (`Fmu::load` … drop: unzip, dlopen and dlclose of a fresh
/// copy of the binary, one instance and one run per cycle) must not grow the heap either.
/// (A variable table built on the heap and owned by a static leaked ≈ 140 KB per cycle:
/// nothing frees a static of an unloaded library. The table is static data now.)
#[test]
fn loading_and_unloading_the_fmu_leaks_nothing() {
    let _g = lock();
    let path = common::fmu_path();
    let first = record(&mut common::ready(&common::load_fmu(), "unload"), 4);
    let mut warm = 0;
    for k in 1..=40 {
        let fmu = Fmu::load(&path).expect("load");
        let diff = compare(&mut common::ready(&fmu, "unload"), 4, &first);
        assert!(diff.is_none(), "cycle {k}: {diff:?}");
        drop(fmu);
        if k == WARM {
            warm = heap_in_use();
        }
    }
    let growth = heap_in_use() as i64 - warm as i64;
    assert!(
        growth < HEAP_BOUND as i64,
        "the heap grew by {growth} B over {} load/unload cycles ({} B per cycle)",
        40 - WARM,
        growth / (40 - WARM) as i64
    );
}
