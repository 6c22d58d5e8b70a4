//! Fuzzing the C ABI of the real `Arm26.fmu`: seeded random sequences of the 34
//! FMI 2.0 CS functions with random arguments (NULL and valid buffers, unknown value
//! references, NaN/Inf/huge values, random step sizes, random and corrupted serialized
//! states), several instances interleaved, every status checked against an independent
//! model of the standard's state machine (see `fuzz/driver.rs` for what is checked).
//!
//! Short run (part of `cargo test --release`): a fixed seed, 60 000 generated calls, capped
//! at 15 s. Long runs choose with the environment:
//!
//! ```sh
//! ARM26_FUZZ_CALLS=1000000 ARM26_FUZZ_SEED=0x5eed ARM26_FUZZ_THREADS=2 \
//!   cargo test --release --test fuzz_abi seeded_run -- --nocapture
//! ```
//!
//! - `ARM26_FUZZ_CALLS` generated calls (per thread), `ARM26_FUZZ_SEED` (decimal or 0x…),
//!   `ARM26_FUZZ_THREADS` (each thread its own instances, seed + thread index; the panic
//!   hook only with one thread), `ARM26_FUZZ_INSTANCES` alive at once (default 4),
//!   `ARM26_FUZZ_SECONDS` a wall-time cap (the short run: 15 s), `ARM26_FUZZ_MAX_STEP` the
//!   longest communication step [s] (default 10 in a long run, 0.5 in the short runs; 0.01
//!   keeps valgrind/ASan runs fast);
//! - `ARM26_FUZZ_STRICT=1`: the known deviations from the standard (`oracle::Deviation`)
//!   fail too, except the deliberate, documented ones (fmi2Error for an unavailable
//!   status kind); `ARM26_FUZZ_TRACE=1`: every call on stderr; `ARM26_FUZZ_REPORT=FILE`.
//!
//! A failure prints the seed, the call number and the calls before it: rerun with that seed,
//! `ARM26_FUZZ_CALLS` = the call number and `ARM26_FUZZ_TRACE=1` (and `-- --nocapture`) to
//! replay it; a thread of a threaded run (seed + thread index) replays alone with
//! `ARM26_FUZZ_PANIC_HOOK=0` (threads run without the panic hook).
//! `tests/data/fuzz/` holds the corpus: serialized-state byte strings that must be refused
//! (`reject-*.bin`, also fed to the random runs) and seeds worth replaying (`seeds.txt`).

mod common;
mod fuzz;

use fmi2_export::ffi::*;
use fuzz::api::{CallbackChoice, Host, Loaded};
use fuzz::driver::{Config, Fuzzer, Stats};
use fuzz::model::Model;
use fuzz::oracle::{Func, St};
use fuzz::{env_u64, FMU_LOCK};
use std::path::PathBuf;

struct Target {
    loaded: Loaded,
    model: Model,
    resources: PathBuf,
    // keeps the unpacked FMU (and its .so) alive
    _fmu: std::sync::Arc<arm26::master::Fmu>,
}

fn target() -> Target {
    let fmu = common::load_fmu();
    let dir = fmu.dir().to_path_buf();
    let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).expect("description");
    let model = Model::parse(&xml);
    let loaded = Loaded::new(&dir, &model.model_identifier);
    Target {
        loaded,
        model,
        resources: dir.join("resources"),
        _fmu: fmu,
    }
}

fn corpus_dir() -> PathBuf {
    common::data_path("fuzz")
}

/// The corpus files, by name.
fn corpus() -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(corpus_dir())
        .map(|rd| {
            rd.filter_map(Result::ok)
                .filter(|e| e.path().extension().is_some_and(|x| x == "bin"))
                .map(|e| {
                    let name = e.file_name().to_string_lossy().into_owned();
                    (name, std::fs::read(e.path()).expect("corpus file"))
                })
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    files
}

fn config(t: &Target, seed: u64, calls: u64, panic_hook: bool) -> Config {
    Config {
        seed,
        calls,
        max_instances: env_u64("ARM26_FUZZ_INSTANCES", 4) as usize,
        // ARM26_FUZZ_PANIC_HOOK=0 replays one thread of a threaded run in a single thread
        panic_hook: panic_hook && env_u64("ARM26_FUZZ_PANIC_HOOK", 1) != 0,
        strict: env_u64("ARM26_FUZZ_STRICT", 0) != 0,
        trace: env_u64("ARM26_FUZZ_TRACE", 0) != 0,
        max_violations: 20,
        max_step: std::env::var("ARM26_FUZZ_MAX_STEP")
            .ok()
            .and_then(|s| s.parse().ok())
            // the short runs keep steps short: a long step that fails costs seconds
            .unwrap_or(if std::env::var("ARM26_FUZZ_CALLS").is_ok() {
                10.0
            } else {
                0.5
            }),
        max_seconds: std::env::var("ARM26_FUZZ_SECONDS")
            .ok()
            .and_then(|s| s.parse().ok()),
        resources: t.resources.clone(),
    }
}

/// Runs `threads` fuzzers (seed, seed + 1, …) and merges their counts.
fn run(t: &Target, seed: u64, calls: u64, threads: u64, max_seconds: Option<f64>) -> Stats {
    let corpus = corpus();
    if threads <= 1 {
        let cfg = Config {
            max_seconds,
            ..config(t, seed, calls, true)
        };
        return Fuzzer::new(&t.loaded.api, &t.model, cfg, &corpus).run();
    }
    let mut all: Option<Stats> = None;
    std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|i| {
                let cfg = Config {
                    max_seconds,
                    ..config(t, seed.wrapping_add(i), calls, false)
                };
                let (api, model, corpus) = (&t.loaded.api, &t.model, &corpus);
                s.spawn(move || Fuzzer::new(api, model, cfg, corpus).run())
            })
            .collect();
        for h in handles {
            let st = h.join().expect("fuzzer thread");
            match all.as_mut() {
                Some(a) => a.merge(&st),
                None => all = Some(st),
            }
        }
    });
    all.expect("at least one thread")
}

fn assert_clean(what: &str, st: &Stats) {
    let report = st.report();
    println!("{what}\n{report}");
    if let Ok(path) = std::env::var("ARM26_FUZZ_REPORT") {
        std::fs::write(&path, &report).unwrap_or_else(|e| panic!("{path}: {e}"));
    }
    assert!(
        st.violations.is_empty(),
        "{what}: {} violation(s):\n{}",
        st.violations.len(),
        st.violations
            .iter()
            .map(ToString::to_string)
            .collect::<String>()
    );
    // a layout the grey-box mutations no longer understand would silently weaken them
    let off: Vec<&String> = st
        .notes
        .iter()
        .filter(|n| n.contains("grey-box mutations off"))
        .collect();
    assert!(off.is_empty(), "{what}: {off:?}");
}

/// The run of `cargo test` (a fixed seed, 60 000 calls, at most 15 s of calls), or a long
/// run chosen with ARM26_FUZZ_CALLS / _SEED / _THREADS / _SECONDS.
#[test]
fn seeded_run() {
    let _guard = FMU_LOCK.lock().unwrap_or_else(|p| p.into_inner());
    let t = target();
    let seed = env_u64("ARM26_FUZZ_SEED", 0xa4_26f0);
    let calls = env_u64("ARM26_FUZZ_CALLS", 60_000);
    let threads = env_u64("ARM26_FUZZ_THREADS", 1);
    // the short run is bounded in time too (a slow-failing step costs seconds); a long
    // run only if ARM26_FUZZ_SECONDS says so
    let limit = std::env::var("ARM26_FUZZ_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .or_else(|| std::env::var("ARM26_FUZZ_CALLS").is_err().then_some(15.0));
    let st = run(&t, seed, calls, threads, limit);
    assert_clean(&format!("seed {seed:#x}, {threads} thread(s)"), &st);
    // the run reached what it is meant to reach
    for f in Func::ALL {
        let n: u64 = st.per_func[f.index()].iter().sum();
        assert!(n > 0, "{} never called", f.name());
    }
    for s in St::ALL {
        assert!(st.per_state[s as usize] > 0, "no call made in state {s:?}");
    }
    assert!(
        st.successful_steps > 100 && st.failed_steps > 0,
        "steps: {st:?}"
    );
    assert!(st.deserialized_ok > 0 && st.deserialized_refused > 0);
    assert!(st.states_restored > 0 && st.after_error_beyond > 0);
}

/// Every seed in `tests/data/fuzz/seeds.txt` (`seed calls  # why`), replayed.
#[test]
fn regression_seeds() {
    let _guard = FMU_LOCK.lock().unwrap_or_else(|p| p.into_inner());
    let t = target();
    let text = std::fs::read_to_string(corpus_dir().join("seeds.txt")).expect("seeds.txt");
    for line in text.lines() {
        let line = line.split('#').next().unwrap_or("").trim();
        if line.is_empty() {
            continue;
        }
        let mut it = line.split_whitespace();
        let parse = |s: Option<&str>| {
            let s = s.unwrap_or_else(|| panic!("seeds.txt: {line:?}"));
            s.strip_prefix("0x")
                .map_or_else(|| s.parse().ok(), |h| u64::from_str_radix(h, 16).ok())
                .unwrap_or_else(|| panic!("seeds.txt: {s:?} is not a number"))
        };
        let (seed, calls) = (parse(it.next()), parse(it.next()));
        let st = Fuzzer::new(
            &t.loaded.api,
            &t.model,
            config(&t, seed, calls, true),
            &corpus(),
        )
        .run();
        assert_clean(&format!("regression seed {seed:#x}"), &st);
    }
}

/// Each `reject-*.bin` must be refused by fmi2DeSerializeFMUstate, with a log line and
/// *FMUstate left NULL, in every state of an instance; every `*.bin` must at least be
/// survived.
#[test]
fn corpus_is_refused() {
    let _guard = FMU_LOCK.lock().unwrap_or_else(|p| p.into_inner());
    let t = target();
    let api = &t.loaded.api;
    let files = corpus();
    assert!(
        files
            .iter()
            .filter(|(n, _)| n.starts_with("reject-"))
            .count()
            >= 8,
        "the corpus is missing"
    );
    let total: usize = files.iter().map(|(_, b)| b.len()).sum();
    assert!(total < 50_000, "keep the corpus small ({total} bytes)");
    let host = Host::new(CallbackChoice::FULL);
    let name = c"corpus";
    let guid = std::ffi::CString::new(t.model.guid.clone()).expect("guid");
    // SAFETY: valid strings and callbacks that outlive the instance
    let c = unsafe {
        (api.fmi2Instantiate)(
            name.as_ptr(),
            FMI2_COSIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            host.functions(),
            FMI2_FALSE,
            FMI2_FALSE,
        )
    };
    assert!(!c.is_null());
    let steps: [(&str, unsafe extern "C" fn(fmi2Component) -> fmi2Status); 3] = [
        ("Instantiated", api.fmi2Reset),
        ("InitializationMode", api.fmi2EnterInitializationMode),
        ("StepComplete", api.fmi2ExitInitializationMode),
    ];
    for (state, step) in steps {
        // SAFETY: a live instance
        assert_eq!(unsafe { step(c) }, FMI2_OK, "{state}");
        host.take();
        for (file, bytes) in &files {
            let mut s: fmi2FMUstate = std::ptr::null_mut();
            let bytes = bytes.clone().into_boxed_slice();
            // SAFETY: exactly bytes.len() readable bytes, a valid out-pointer
            let status = unsafe {
                (api.fmi2DeSerializeFMUstate)(
                    c,
                    bytes.as_ptr() as *const fmi2Byte,
                    bytes.len(),
                    &mut s,
                )
            };
            let log = host.take();
            if file.starts_with("reject-") {
                assert_eq!(status, FMI2_ERROR, "{file} accepted in {state}");
                assert!(s.is_null(), "{file}: *FMUstate set although refused");
                assert!(
                    log.iter()
                        .any(|m| m.status == FMI2_ERROR
                            && m.text.contains("fmi2DeSerializeFMUstate")),
                    "{file}: no log line naming the function: {log:?}"
                );
            } else if status == FMI2_OK {
                // SAFETY: a state just returned, freed once
                unsafe { (api.fmi2FreeFMUstate)(c, &mut s) };
            }
        }
    }
    // SAFETY: freed once
    unsafe { (api.fmi2FreeInstance)(c) };
}

/// With ARM26_FUZZ_STRICT the known deviations are failures, but the deliberate ones: the
/// same seed gives one violation per counted non-deliberate deviation, and the deliberate
/// ones are still detected and counted (so the detection is live, not switched off).
/// It also checks that a seed replays the same calls: nothing the generator decides may
/// depend on wall time (an earlier heuristic did, and diverged on a loaded CI machine).
#[test]
fn strict_mode_turns_deviations_into_failures() {
    let _guard = FMU_LOCK.lock().unwrap_or_else(|p| p.into_inner());
    let t = target();
    let corpus = corpus();
    let mut cfg = config(&t, 0x51c7, 3_000, false);
    cfg.strict = false;
    cfg.max_seconds = None;
    let lenient = Fuzzer::new(&t.loaded.api, &t.model, cfg.clone(), &corpus).run();
    cfg.strict = true;
    cfg.max_violations = usize::MAX;
    let strict = Fuzzer::new(&t.loaded.api, &t.model, cfg, &corpus).run();
    let counted: u64 = lenient
        .deviations
        .iter()
        .filter(|(d, _)| !d.deliberate())
        .map(|(_, n)| n)
        .sum();
    let deliberate: u64 = lenient.deviations.values().sum::<u64>() - counted;
    assert!(
        deliberate > 0,
        "no deliberate deviation detected: {}",
        lenient.report()
    );
    assert!(lenient.violations.is_empty(), "{}", lenient.report());
    assert_eq!(
        lenient.per_func, strict.per_func,
        "one seed, two different call streams"
    );
    assert_eq!(lenient.deviations, strict.deviations);
    assert_eq!(
        strict.violations.len() as u64,
        counted,
        "{}",
        strict.report()
    );
}

/// Rewrites the corpus from a real serialized state (run by hand after a change of the
/// serialization format: `cargo test --release --test fuzz_abi -- --ignored regenerate`).
#[test]
#[ignore = "rewrites the corpus in tests/data/fuzz: cargo test --release --test fuzz_abi regenerate_corpus -- --ignored"]
fn regenerate_corpus() {
    let _guard = FMU_LOCK.lock().unwrap_or_else(|p| p.into_inner());
    let t = target();
    let api = &t.loaded.api;
    let host = Host::new(CallbackChoice::FULL);
    let guid = std::ffi::CString::new(t.model.guid.clone()).expect("guid");
    // SAFETY: as in corpus_is_refused
    let c = unsafe {
        (api.fmi2Instantiate)(
            c"corpus".as_ptr(),
            FMI2_COSIMULATION,
            guid.as_ptr(),
            std::ptr::null(),
            host.functions(),
            FMI2_FALSE,
            FMI2_FALSE,
        )
    };
    assert!(!c.is_null());
    let mut s: fmi2FMUstate = std::ptr::null_mut();
    let mut size = 0usize;
    // SAFETY: a live instance, valid out-pointers, a buffer of `size` bytes
    let valid = unsafe {
        assert_eq!((api.fmi2EnterInitializationMode)(c), FMI2_OK);
        assert_eq!((api.fmi2ExitInitializationMode)(c), FMI2_OK);
        assert_eq!((api.fmi2DoStep)(c, 0.0, 0.01, FMI2_TRUE), FMI2_OK);
        assert_eq!((api.fmi2GetFMUstate)(c, &mut s), FMI2_OK);
        assert_eq!((api.fmi2SerializedFMUstateSize)(c, s, &mut size), FMI2_OK);
        let mut buf = vec![0u8; size];
        assert_eq!(
            (api.fmi2SerializeFMUstate)(c, s, buf.as_mut_ptr() as *mut fmi2Byte, size),
            FMI2_OK
        );
        (api.fmi2FreeFMUstate)(c, &mut s);
        (api.fmi2FreeInstance)(c);
        buf
    };
    let fnv = |b: &[u8]| {
        b.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, x| {
            (h ^ u64::from(*x)).wrapping_mul(0x0100_0000_01b3)
        })
    };
    let reseal = |version: u32, p: &[u8]| {
        let mut out = b"ARM26FMS".to_vec();
        out.extend_from_slice(&version.to_le_bytes());
        out.extend_from_slice(&(p.len() as u64).to_le_bytes());
        out.extend_from_slice(p);
        out.extend_from_slice(&fnv(p).to_le_bytes());
        out
    };
    let payload = valid[20..valid.len() - 8].to_vec();
    let n_settings = t.model.n_settings();
    let flag_at = 18 + 8 * n_settings;
    assert_eq!(
        payload[flag_at], 1,
        "layout as in crates/arm26-fmu/src/snapshot.rs and crates/fmi2-export/src/framing.rs"
    );
    let with = |f: &dyn Fn(&mut Vec<u8>)| {
        let mut p = payload.clone();
        f(&mut p);
        reseal(1, &p)
    };
    let mut header_huge = b"ARM26FMS".to_vec();
    header_huge.extend_from_slice(&1u32.to_le_bytes());
    header_huge.extend_from_slice(&u64::MAX.to_le_bytes());
    header_huge.extend_from_slice(&[0u8; 8]);
    let mut length_short = valid.clone();
    length_short[12..20].copy_from_slice(&((payload.len() - 1) as u64).to_le_bytes());
    let mut checksum = valid.clone();
    let last = checksum.len() - 1;
    checksum[last] ^= 1;
    let files: Vec<(&str, Vec<u8>)> = vec![
        ("reject-empty.bin", Vec::new()),
        ("reject-magic-only.bin", b"ARM26FMS".to_vec()),
        ("reject-length-overflow.bin", header_huge),
        ("reject-length-short.bin", length_short),
        ("reject-checksum.bin", checksum),
        ("reject-version-0.bin", reseal(0, &payload)),
        ("reject-state-code-fatal.bin", with(&|p| p[0] = 5)),
        (
            "reject-nan-parameter.bin",
            with(&|p| p[18..26].copy_from_slice(&f64::NAN.to_le_bytes())),
        ),
        (
            "reject-inf-state-vector.bin",
            with(&|p| p[flag_at + 9..flag_at + 17].copy_from_slice(&f64::INFINITY.to_le_bytes())),
        ),
        ("reject-trailing-byte.bin", with(&|p| p.push(0))),
        (
            "reject-truncated-payload.bin",
            with(&|p| p.truncate(p.len() - 3)),
        ),
        (
            "reject-no-simulation-but-data.bin",
            with(&|p| p[flag_at] = 0),
        ),
        // finite values the setters or every fmi2DoStep would refuse (settings in
        // variable-table order: the six stimulations, then the external torques)
        (
            "reject-stimulation-out-of-range.bin",
            with(&|p| p[18..26].copy_from_slice(&1.5f64.to_le_bytes())),
        ),
        (
            "reject-torque-out-of-range.bin",
            with(&|p| p[18 + 8 * 7..18 + 8 * 8].copy_from_slice(&1e200f64.to_le_bytes())),
        ),
        (
            "reject-runaway-velocity.bin",
            with(&|p| {
                let at = flag_at + 9 + 8 * 3; // x[3]: the elbow velocity
                p[at..at + 8].copy_from_slice(&1e199f64.to_le_bytes())
            }),
        ),
        (
            "reject-time-before-start.bin",
            with(&|p| p[flag_at + 1..flag_at + 9].copy_from_slice(&(-1.0f64).to_le_bytes())),
        ),
    ];
    for (name, bytes) in files {
        std::fs::write(corpus_dir().join(name), bytes).expect("write corpus");
    }
}
