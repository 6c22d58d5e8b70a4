//! Controller.fmu through its C ABI: the built `libcontroller.so`, loaded with libloading
//! and resolved with `fmi2_export::Fmi2Functions::load`, the value references and GUID
//! read from the committed `fmu/modelDescription.xml` (what a packager ships).
//!
//! The library is `target/<profile>/libcontroller.so` of this test run's profile, built
//! by the test itself ([`library_path`]).
//!
//! The host's logger is a C-variadic function, which stable Rust cannot define; the FMU
//! calls it as `logger(env, instance, status, category, "%s", text)`, always with exactly
//! one string after the format, so a non-variadic function with that sixth pointer
//! parameter receives the same arguments in the same registers under the x86-64 System V
//! and AArch64 procedure-call standards of Linux (variadic integer and pointer arguments
//! are passed as fixed ones). Hence the cfg.
#![cfg(all(
    target_os = "linux",
    any(target_arch = "x86_64", target_arch = "aarch64")
))]

use arm26_model::control::reflex::total;
use arm26_model::control::{ReflexGains, SpindleReflex, Triphasic};
use arm26_model::model::{MUSCLE_NAMES, N_MUSCLES};
use fmi2_export::ffi::*;
use fmi2_export::Fmi2Functions;
use std::collections::HashMap;
use std::ffi::{c_char, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, OnceLock};

const OK: fmi2Status = FMI2_OK;
const WARNING: fmi2Status = FMI2_WARNING;
const ERROR: fmi2Status = FMI2_ERROR;

/// `<target-dir>/<profile>/libcontroller.so`, built for the profile of this test
/// executable (`<target-dir>/<profile>/deps/`). `cargo test` does not build a package's
/// `cdylib` for its integration tests (nothing links it), so the test runs
/// `cargo build --lib` itself, once per test binary: a no-op when the library is fresh.
/// The target directory is the parent of `CARGO_TARGET_TMPDIR` (whatever
/// `CARGO_TARGET_DIR` or `--target-dir` chose), so the build reuses what `cargo test` has
/// just compiled.
fn library_path() -> PathBuf {
    let exe = std::env::current_exe().expect("test executable");
    let profile_dir = exe
        .parent()
        .and_then(Path::parent)
        .expect("<profile>/deps/");
    let profile = profile_dir
        .file_name()
        .and_then(|p| p.to_str())
        .expect("profile folder")
        .to_owned();
    let target_dir = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .expect("CARGO_TARGET_TMPDIR has a parent");
    let mut cargo = std::process::Command::new(env!("CARGO"));
    cargo
        .args(["build", "--lib", "-p", "controller-fmu", "--manifest-path"])
        .arg(Path::new(env!("CARGO_MANIFEST_DIR")).join("Cargo.toml"))
        .arg("--target-dir")
        .arg(target_dir);
    match profile.as_str() {
        "debug" => {}
        "release" => {
            cargo.arg("--release");
        }
        other => {
            cargo.args(["--profile", other]);
        }
    }
    let out = cargo.output().expect("run cargo build");
    assert!(
        out.status.success(),
        "cargo build --lib -p controller-fmu ({profile}) failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let lib = target_dir.join(&profile).join("libcontroller.so");
    assert!(lib.exists(), "{} missing after the build", lib.display());
    lib
}

/// The loaded library and its functions (loaded once per test binary, never unloaded).
fn api() -> &'static Fmi2Functions {
    static API: OnceLock<(libloading::Library, Fmi2Functions)> = OnceLock::new();
    &API.get_or_init(|| {
        let path = library_path();
        // SAFETY: the library is this crate's FMU binary; loading runs no initializers
        // beyond Rust's std
        let lib = unsafe { libloading::Library::new(&path) }
            .unwrap_or_else(|e| panic!("load {}: {e}", path.display()));
        // SAFETY: every symbol of that name in this library is the FMI 2.0 function with
        // the standard's signature (export_fmi2! checks them against the TYPE aliases),
        // and the library stays loaded in the static for the whole test run
        let f = unsafe {
            Fmi2Functions::load(|name| {
                lib.get::<*const c_void>(name.to_bytes_with_nul())
                    .ok()
                    .map(|s| *s)
            })
        }
        .unwrap_or_else(|missing| panic!("{missing} missing"));
        (lib, f)
    })
    .1
}

/// Name → (value reference, type) and the GUID, from the committed description.
struct Md {
    guid: CString,
    vrs: HashMap<String, u32>,
}

fn md() -> &'static Md {
    static MD: OnceLock<Md> = OnceLock::new();
    MD.get_or_init(|| {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("fmu/modelDescription.xml");
        let text = std::fs::read_to_string(&path).expect("committed modelDescription.xml");
        let d = fmi2_export::description::parse(&text).expect("parse");
        Md {
            guid: CString::new(d.guid).expect("guid"),
            vrs: d
                .model_variables
                .variables
                .into_iter()
                .map(|v| (v.name, v.value_reference))
                .collect(),
        }
    })
}

fn vr(name: &str) -> u32 {
    *md()
        .vrs
        .get(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

fn per(field: &str) -> Vec<u32> {
    MUSCLE_NAMES
        .iter()
        .map(|m| vr(&format!("{m}.{field}")))
        .collect()
}

/// What the FMU logged for one instance.
#[derive(Default)]
struct Log(Mutex<Vec<(fmi2Status, String)>>);

impl Log {
    fn text(&self) -> String {
        let m = self.0.lock().map(|m| m.clone()).unwrap_or_default();
        m.iter().map(|(s, t)| format!("[{s}] {t}\n")).collect()
    }
    fn clear(&self) {
        if let Ok(mut m) = self.0.lock() {
            m.clear();
        }
    }
}

/// The logger with the one argument the FMU passes after its "%s" format.
unsafe extern "C" fn sink(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    _category: fmi2String,
    _format: fmi2String,
    text: *const c_char,
) {
    if env.is_null() || text.is_null() {
        return;
    }
    // SAFETY: env is the Log of the instance (alive as long as it), text a C string the
    // FMU passes for the call
    let (log, text) = unsafe { (&*(env as *const Log), CStr::from_ptr(text)) };
    if let Ok(mut m) = log.0.lock() {
        m.push((status, text.to_string_lossy().into_owned()));
    }
}

type Sink = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    *const c_char,
);

/// One instance with its log; freed on drop.
struct Inst {
    c: fmi2Component,
    log: Box<Log>,
}

impl Inst {
    /// fmi2Instantiate with resources in `dir` (a `file://` URI), or NULL.
    fn new(name: &str, dir: Option<&Path>) -> Self {
        let log = Box::<Log>::default();
        // SAFETY: see the module documentation: `sink` receives the FMU's calls with the
        // same arguments as the variadic signature; both are function pointers of one size
        let logger = unsafe {
            std::mem::transmute::<
                Sink,
                unsafe extern "C" fn(
                    fmi2ComponentEnvironment,
                    fmi2String,
                    fmi2Status,
                    fmi2String,
                    fmi2String,
                    ...
                ),
            >(sink)
        };
        let cb = fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: (&*log as *const Log).cast_mut().cast(),
        };
        let name = CString::new(name).expect("name");
        let uri = dir.map(|d| CString::new(format!("file://{}", d.display())).expect("uri"));
        // SAFETY: valid strings and callbacks for the call (the FMU copies them); `log`
        // lives in the returned Inst, which frees the instance before it
        let c = unsafe {
            (api().fmi2Instantiate)(
                name.as_ptr(),
                FMI2_COSIMULATION,
                md().guid.as_ptr(),
                uri.as_ref().map_or(std::ptr::null(), |u| u.as_ptr()),
                &cb,
                FMI2_FALSE,
                FMI2_FALSE,
            )
        };
        assert!(!c.is_null(), "fmi2Instantiate failed: {}", log.text());
        Inst { c, log }
    }

    fn setup(&self) -> fmi2Status {
        // SAFETY: a live instance
        unsafe { (api().fmi2SetupExperiment)(self.c, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0) }
    }
    fn enter(&self) -> fmi2Status {
        // SAFETY: a live instance
        unsafe { (api().fmi2EnterInitializationMode)(self.c) }
    }
    fn exit(&self) -> fmi2Status {
        // SAFETY: a live instance
        unsafe { (api().fmi2ExitInitializationMode)(self.c) }
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance
        unsafe { (api().fmi2DoStep)(self.c, t, h, FMI2_TRUE) }
    }
    fn reset(&self) -> fmi2Status {
        // SAFETY: a live instance
        unsafe { (api().fmi2Reset)(self.c) }
    }
    fn set_real(&self, vrs: &[u32], values: &[f64]) -> fmi2Status {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both arrays hold vrs.len() elements
        unsafe { (api().fmi2SetReal)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }
    fn set_bool(&self, vrs: &[u32], values: &[bool]) -> fmi2Status {
        let v: Vec<fmi2Boolean> = values.iter().map(|b| fmi2Boolean::from(*b)).collect();
        // SAFETY: both arrays hold vrs.len() elements
        unsafe { (api().fmi2SetBoolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) }
    }
    /// fmi2GetRealStatus(fmi2LastSuccessfulTime): the instance's time (no `time` variable).
    fn time(&self) -> f64 {
        let mut t = f64::NAN;
        // SAFETY: a live instance, one value to write
        let s = unsafe { (api().fmi2GetRealStatus)(self.c, FMI2_LAST_SUCCESSFUL_TIME, &mut t) };
        assert_eq!(s, OK, "fmi2GetRealStatus: {}", self.log.text());
        t
    }
    fn get_real(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![f64::NAN; vrs.len()];
        // SAFETY: both arrays hold vrs.len() elements
        let s = unsafe { (api().fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        assert_eq!(s, OK, "fmi2GetReal: {}", self.log.text());
        out
    }
    fn set_string(&self, r: u32, value: &str) -> fmi2Status {
        let s = CString::new(value).expect("string");
        let p = [s.as_ptr()];
        // SAFETY: one value reference, one valid string for the call
        unsafe { (api().fmi2SetString)(self.c, &r, 1, p.as_ptr()) }
    }
    fn get_string(&self, r: u32) -> String {
        let mut p: fmi2String = std::ptr::null();
        // SAFETY: one value reference, one pointer to write
        let s = unsafe { (api().fmi2GetString)(self.c, &r, 1, &mut p) };
        assert_eq!(s, OK, "fmi2GetString: {}", self.log.text());
        assert!(!p.is_null());
        // SAFETY: the FMU's string, valid until the next call on the instance
        unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
    }
    fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: a live instance and a pointer to write
        assert_eq!(unsafe { (api().fmi2GetFMUstate)(self.c, &mut s) }, OK);
        s
    }
    fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        // SAFETY: a state of this library, not yet freed
        unsafe { (api().fmi2SetFMUstate)(self.c, s) }
    }
    fn free_state(&self, mut s: fmi2FMUstate) {
        // SAFETY: a state of this library, freed once
        assert_eq!(unsafe { (api().fmi2FreeFMUstate)(self.c, &mut s) }, OK);
    }
    fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        // SAFETY: a live state and a size to write
        let st = unsafe { (api().fmi2SerializedFMUstateSize)(self.c, s, &mut n) };
        assert_eq!(st, OK);
        let mut buf = vec![0u8; n];
        // SAFETY: the buffer holds n bytes
        let st = unsafe { (api().fmi2SerializeFMUstate)(self.c, s, buf.as_mut_ptr().cast(), n) };
        assert_eq!(st, OK);
        buf
    }
    fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: the buffer holds bytes.len() bytes; s receives a new state
        let st = unsafe {
            (api().fmi2DeSerializeFMUstate)(self.c, bytes.as_ptr().cast(), bytes.len(), &mut s)
        };
        if st == OK {
            Ok(s)
        } else {
            Err(st)
        }
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        // SAFETY: the instance is freed once, before its log
        unsafe { (api().fmi2FreeInstance)(self.c) };
    }
}

/// The test's controller settings.
#[derive(Clone)]
struct Setup {
    open: Triphasic,
    gains: ReflexGains,
    l_opt: [f64; N_MUSCLES],
}

fn setup() -> Setup {
    Setup {
        open: Triphasic {
            u0: [0.05, 0.05, 0.06, 0.1, 0.1, 0.1],
            u_acc: 0.3,
            u_min: 0.005,
            t1: 0.25,
            t2: 0.7,
            u_dec: [0.05, 0.05, 0.08, 0.05, 0.05, 0.05],
            u_final: [0.05, 0.05, 0.16, 0.1, 0.1, 0.1],
            agonists: [false, false, true, false, true, false],
            involved: [false, false, true, true, true, true],
        },
        gains: ReflexGains {
            kp: 1.7,
            kd: 0.09,
            delay: 0.05,
        },
        l_opt: [0.134, 0.140, 0.092, 0.093, 0.151, 0.152],
    }
}

/// Synthetic measurements at grid point k.
fn measured(k: usize, l_opt: &[f64; N_MUSCLES]) -> ([f64; N_MUSCLES], [f64; N_MUSCLES]) {
    let x = k as f64 * 1e-3;
    (
        core::array::from_fn(|i| l_opt[i] * (1.0 + 0.2 * (7.0 * x + i as f64).sin())),
        core::array::from_fn(|i| 0.3 * (5.0 * x - i as f64).cos()),
    )
}

/// Reference rows (time, λ, λ̇) for grid points 0 … rows − 1 of 1 ms.
fn reference_rows(rows: usize, l_opt: &[f64; N_MUSCLES]) -> Vec<(f64, [f64; 6], [f64; 6])> {
    (0..rows)
        .map(|k| {
            let x = k as f64 * 1e-3;
            (
                x,
                core::array::from_fn(|i| l_opt[i] * (1.0 + 0.1 * (6.0 * x + i as f64).sin())),
                core::array::from_fn(|i| 0.25 * (4.0 * x + i as f64).cos()),
            )
        })
        .collect()
}

/// A resources folder with `name` holding the rows (numbers written shortest-round-trip,
/// so the FMU reads back the same bits).
fn resources(rows: &[(f64, [f64; 6], [f64; 6])], name: &str) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("tmp");
    let mut s = String::from("time");
    for f in ["l_CE", "v_CE"] {
        for m in MUSCLE_NAMES {
            s += &format!(",{m}.{f}");
        }
    }
    s.push('\n');
    for (t, l, v) in rows {
        s += &t.to_string();
        for x in l.iter().chain(v) {
            s += &format!(",{x}");
        }
        s.push('\n');
    }
    let path = dir.path().join(name);
    std::fs::create_dir_all(path.parent().expect("parent")).expect("mkdir");
    std::fs::write(path, s).expect("write reference");
    dir
}

/// Sets every parameter of `s`.
fn configure(i: &Inst, s: &Setup) {
    let o = &s.open;
    let mut vrs = Vec::new();
    let mut vals = Vec::new();
    for (field, values) in [
        ("u0", o.u0),
        ("u_dec", o.u_dec),
        ("u_final", o.u_final),
        ("l_CE_opt", s.l_opt),
    ] {
        vrs.extend(per(field));
        vals.extend(values);
    }
    for (name, v) in [
        ("u_acc", o.u_acc),
        ("u_min", o.u_min),
        ("t1", o.t1),
        ("t2", o.t2),
        ("kp", s.gains.kp),
        ("kd", s.gains.kd),
        ("delay", s.gains.delay),
    ] {
        vrs.push(vr(name));
        vals.push(v);
    }
    assert_eq!(i.set_real(&vrs, &vals), OK, "{}", i.log.text());
    assert_eq!(i.set_bool(&per("agonist"), &o.agonists), OK);
    assert_eq!(i.set_bool(&per("involved"), &o.involved), OK);
}

/// The outputs (u, u_open, u_closed) as bits.
fn outputs(i: &Inst) -> Vec<u64> {
    let mut vrs = per("u");
    vrs.extend(per("u_open"));
    vrs.extend(per("u_closed"));
    i.get_real(&vrs).iter().map(|x| x.to_bits()).collect()
}

/// The master's values at point k, as bits in the order of [`outputs`].
fn bits(u: &[f64; 6], open: &[f64; 6], closed: &[f64; 6]) -> Vec<u64> {
    u.iter()
        .chain(open)
        .chain(closed)
        .map(|x| x.to_bits())
        .collect()
}

/// An instance in step mode with `s` and resources from `rows` (or none).
fn running(s: &Setup, dir: Option<&Path>) -> Inst {
    let i = Inst::new("controller", dir);
    assert_eq!(i.setup(), OK);
    configure(&i, s);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.exit(), OK, "{}", i.log.text());
    i
}

/// Sets the inputs of point k and steps from t_k as the master does (its step sizes
/// jitter in the last bits: points[k + 1] − points[k]).
fn advance(i: &Inst, k: usize, s: &Setup) -> fmi2Status {
    let (l, v) = measured(k, &s.l_opt);
    assert_eq!(i.set_real(&per("l_CE"), &l), OK);
    assert_eq!(i.set_real(&per("v_CE"), &v), OK);
    let t = k as f64 * 1e-3;
    i.step(t, (k + 1) as f64 * 1e-3 - t)
}

#[test]
fn a_thousand_steps_give_the_masters_stimulations_bit_for_bit() {
    let s = setup();
    let rows = reference_rows(1001, &s.l_opt);
    let dir = resources(&rows, "reference.csv");
    let i = Inst::new("controller", Some(dir.path()));
    assert_eq!(i.setup(), OK);
    configure(&i, &s);
    assert_eq!(i.enter(), OK);
    // initialization mode: u = u_open = u0, u_closed = 0
    let zero = [0.0; 6];
    assert_eq!(outputs(&i), bits(&s.open.u0, &s.open.u0, &zero));
    assert_eq!(i.exit(), OK, "{}", i.log.text());
    assert_eq!(i.get_string(vr("reference")), "reference.csv");
    // the master's loop (arm26::master::cosim::run) on the uniform grid
    let mut reflex = SpindleReflex::new(s.gains, s.l_opt, 1e-3).expect("reflex");
    let (mut clipped, mut fed_back) = (false, false);
    for (k, &(_, lam, lam_dot)) in rows.iter().enumerate() {
        let (l, v) = measured(k, &s.l_opt);
        reflex.push(&l, &v, &lam, &lam_dot);
        let closed = reflex.feedback();
        let open = s.open.open_loop(k as f64 * 1e-3);
        let u = total(&open, &closed);
        assert_eq!(outputs(&i), bits(&u, &open, &closed), "point {k}");
        let t = i.time();
        assert_eq!(t, k as f64 * 1e-3, "time at point {k}");
        clipped |= u.iter().any(|x| *x == 0.0 || *x == 1.0);
        fed_back |= closed.iter().any(|x| *x != 0.0);
        assert_eq!(
            k < 50,
            closed == [0.0; 6],
            "the feedback starts at point 50"
        );
        if k < 1000 {
            assert_eq!(advance(&i, k, &s), OK, "step {k}: {}", i.log.text());
        }
    }
    assert!(
        clipped && fed_back,
        "the run exercises the clip and the reflex"
    );
    assert!(i.log.text().is_empty(), "{}", i.log.text());
}

#[test]
fn past_the_references_last_row_the_error_is_zero_with_one_warning() {
    let s = setup();
    let rows = reference_rows(80, &s.l_opt);
    let dir = resources(&rows, "reference.csv");
    let i = running(&s, Some(dir.path()));
    let mut reflex = SpindleReflex::new(s.gains, s.l_opt, 1e-3).expect("reflex");
    for k in 0..=200 {
        let (l, v) = measured(k, &s.l_opt);
        let (lam, lam_dot) = rows.get(k).map_or((l, v), |r| (r.1, r.2));
        reflex.push(&l, &v, &lam, &lam_dot);
        let closed = reflex.feedback();
        let open = s.open.open_loop(k as f64 * 1e-3);
        assert_eq!(
            outputs(&i),
            bits(&total(&open, &closed), &open, &closed),
            "point {k}"
        );
        if k < 200 {
            let want = if k == 80 { WARNING } else { OK };
            assert_eq!(advance(&i, k, &s), want, "step {k}");
        }
    }
    let log = i.log.text();
    assert_eq!(log.matches("past the reference").count(), 1, "{log}");
}

#[test]
fn a_pure_open_loop_needs_no_reference_and_no_resources() {
    let mut s = setup();
    s.gains = ReflexGains {
        kp: 0.0,
        kd: 0.0,
        delay: 0.05,
    };
    let i = running(&s, None);
    // any step, not a divisor of the delay: the delay line is not used
    for k in 0..500 {
        let t = k as f64 * 0.7e-3;
        let open = s.open.open_loop(t);
        assert_eq!(outputs(&i), bits(&open, &open, &[0.0; 6]), "point {k}");
        assert_eq!(i.step(t, 0.7e-3), OK, "{}", i.log.text());
    }
}

#[test]
fn steps_that_break_the_grid_are_refused_with_fmi2_error() {
    let s = setup();
    let dir = resources(&reference_rows(300, &s.l_opt), "reference.csv");
    // 0.7 ms does not divide 50 ms
    let i = running(&s, Some(dir.path()));
    assert_eq!(i.step(0.0, 0.7e-3), ERROR);
    let log = i.log.text();
    assert!(
        log.contains("0.0007 s does not divide the delay 0.05 s"),
        "{log}"
    );
    // the instance is unchanged: a 1 ms step works
    i.log.clear();
    assert_eq!(i.time(), 0.0);
    assert_eq!(i.step(0.0, 1e-3), OK, "{}", i.log.text());
    // a changed step size
    assert_eq!(i.step(1e-3, 2e-3), ERROR);
    assert!(
        i.log
            .text()
            .contains("differs from the first step's 0.001 s"),
        "{}",
        i.log.text()
    );
    // a communication point that is not the instance's time
    i.log.clear();
    assert_eq!(i.step(5e-3, 1e-3), ERROR);
    assert!(
        i.log.text().contains("is not the instance's time 0.001 s"),
        "{}",
        i.log.text()
    );
    assert_eq!(i.step(1e-3, 1e-3), OK);
    // a delay shorter than one step (direct feedthrough)
    let mut short = setup();
    short.gains.delay = 0.0;
    let j = running(&short, Some(dir.path()));
    assert_eq!(j.step(0.0, 1e-3), ERROR);
    assert!(
        j.log.text().contains("shorter than one communication step"),
        "{}",
        j.log.text()
    );
    // parameters are fixed in step mode
    i.log.clear();
    assert_eq!(i.set_real(&[vr("kp")], &[2.0]), ERROR);
    assert!(i.log.text().contains("fixed parameter"), "{}", i.log.text());
    assert_eq!(i.set_real(&[vr("Elbow_flexor.l_CE")], &[f64::NAN]), ERROR);
    assert_eq!(i.set_real(&[vr("Elbow_flexor.u")], &[0.5]), ERROR);
}

#[test]
fn a_missing_or_malformed_reference_is_refused_at_exit_initialization_mode() {
    let s = setup();
    let empty = tempfile::tempdir().expect("tmp");
    let i = Inst::new("controller", Some(empty.path()));
    configure(&i, &s);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.exit(), ERROR);
    let log = i.log.text();
    let file = empty.path().join("reference.csv");
    assert!(
        log.contains(&format!("reference file {}", file.display())),
        "{log}"
    );
    assert!(log.contains("cannot open"), "{log}");
    // no resource location at all
    let j = Inst::new("controller", None);
    configure(&j, &s);
    assert_eq!(j.enter(), OK);
    assert_eq!(j.exit(), ERROR);
    assert!(
        j.log.text().contains("fmuResourceLocation was NULL"),
        "{}",
        j.log.text()
    );
    // a malformed file, named by line and column, under another name
    let dir = resources(&reference_rows(10, &s.l_opt), "runs/flexion.csv");
    let path = dir.path().join("runs/flexion.csv");
    let text = std::fs::read_to_string(&path).expect("read");
    let bad: Vec<String> = text
        .lines()
        .enumerate()
        .map(|(n, l)| {
            if n == 5 {
                l.replacen(',', ",x", 3)
            } else {
                l.to_owned()
            }
        })
        .collect();
    std::fs::write(&path, bad.join("\n")).expect("write");
    let k = Inst::new("controller", Some(dir.path()));
    configure(&k, &s);
    assert_eq!(k.set_string(vr("reference"), "../outside.csv"), ERROR);
    assert_eq!(k.set_string(vr("reference"), "runs/flexion.csv"), OK);
    assert_eq!(k.enter(), OK);
    assert_eq!(k.get_string(vr("reference")), "runs/flexion.csv");
    assert_eq!(k.exit(), ERROR);
    let log = k.log.text();
    assert!(
        log.contains("flexion.csv: line 6, column 2 (Shoulder_Anteversion.l_CE)"),
        "{log}"
    );
    assert!(log.contains("is not a number"), "{log}");
}

#[test]
fn fmu_states_round_trip_mid_run_and_continue_identically() {
    let s = setup();
    let rows = reference_rows(1001, &s.l_opt);
    let dir = resources(&rows, "reference.csv");
    let i = running(&s, Some(dir.path()));
    for k in 0..500 {
        assert_eq!(advance(&i, k, &s), OK);
    }
    let saved = i.get_state();
    let bytes = i.serialize(saved);
    let run = |inst: &Inst| -> Vec<Vec<u64>> {
        (500..700)
            .map(|k| {
                let o = outputs(inst);
                assert_eq!(advance(inst, k, &s), OK, "{}", inst.log.text());
                o
            })
            .collect()
    };
    let first = run(&i);
    assert_eq!(i.set_state(saved), OK);
    assert_eq!(run(&i), first, "set FMU state: identical continuation");
    // deserialized into a fresh instance (no resources: the state holds the reference)
    let other = Inst::new("other", None);
    let restored = other.deserialize(&bytes).expect("deserialize");
    assert_eq!(other.set_state(restored), OK);
    assert_eq!(
        run(&other),
        first,
        "serialized state: identical continuation"
    );
    assert_eq!(other.serialize(restored), bytes);
    let mut corrupt = bytes.clone();
    let mid = corrupt.len() / 2;
    corrupt[mid] ^= 1;
    assert_eq!(other.deserialize(&corrupt).map(|_| ()), Err(ERROR));
    other.free_state(restored);
    i.free_state(saved);
}

#[test]
fn reset_returns_to_the_defaults() {
    let s = setup();
    let dir = resources(&reference_rows(300, &s.l_opt), "reference.csv");
    let i = running(&s, Some(dir.path()));
    for k in 0..200 {
        assert_eq!(advance(&i, k, &s), OK);
    }
    let before = outputs(&i);
    assert_eq!(i.reset(), OK);
    assert_eq!(i.setup(), OK);
    assert_eq!(i.enter(), OK);
    let d = arm26_model::reference::PHASES[0];
    assert_eq!(
        i.get_real(&per("u")),
        d,
        "default u0: the reference flexion's hold"
    );
    assert_eq!(
        i.get_real(&[vr("kp"), vr("kd"), vr("delay")]),
        [0.0, 0.0, 0.05]
    );
    assert_eq!(i.exit(), OK, "kp = kd = 0: no reference read");
    // and the same run again after configuring
    assert_eq!(i.reset(), OK);
    assert_eq!(i.setup(), OK);
    configure(&i, &s);
    assert_eq!(i.enter(), OK);
    assert_eq!(i.exit(), OK);
    for k in 0..200 {
        assert_eq!(advance(&i, k, &s), OK);
    }
    assert_eq!(outputs(&i), before);
}
