//! Valgrind on the C example and on a Rust-side run ("valgrind (or ASan) clean on
//! the C example"; tests/c_programs.rs runs the same example under ASan/UBSan).
//!
//! - `examples/c/reference_flexion.c` is built as tests/c_programs.rs builds it (same
//!   warnings as errors, `include/arm26.h` and the official `fmi2Functions.h`, linked to the
//!   binary of the real `Arm26.fmu`) but without sanitizers, which cannot run under
//!   valgrind, and run under `valgrind --error-exitcode=99 --leak-check=full
//!   --errors-for-leak-kinds=definite`: no invalid read or write, no use of uninitialised
//!   values, no definite leak, and the same 1000 rows as the native run.
//! - The Rust side: this test binary runs itself under the same valgrind command with only
//!   `rust_side_payload` selected, which loads the FMU through the project's importer
//!   (unzip, dlopen, the C logger shim), runs 200 steps of the reference flexion through two
//!   instances (one of them reset and rerun), serializes and restores a state, and frees
//!   the instances. The binary stays loaded to the end (see the payload).
//!
//! Valgrind must be installed (Debian/Ubuntu package `valgrind`); without it the tests fail
//! and say so.

mod common;
use common::c_build;
use common::vr::*;
use std::path::PathBuf;
use std::process::{Command, Output};

const VALGRIND_ARGS: [&str; 5] = [
    "--error-exitcode=99",
    "--leak-check=full",
    "--errors-for-leak-kinds=definite",
    "--track-origins=yes",
    "--quiet",
];

/// Fails with an installation hint if valgrind cannot be run.
fn require_valgrind() {
    let ok = Command::new("valgrind")
        .arg("--version")
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    assert!(
        ok,
        "valgrind is not installed (or not on PATH): install it, e.g. `apt-get install -y valgrind`"
    );
}

fn valgrind(args: &[&std::ffi::OsStr]) -> Output {
    // the C program finds the library under test by its rpath; cargo's LD_LIBRARY_PATH
    // (target/release, which may hold an older libarm26.so) would take precedence
    Command::new("valgrind")
        .args(VALGRIND_ARGS)
        .args(args)
        .env_remove("LD_LIBRARY_PATH")
        .output()
        .expect("run valgrind")
}

#[track_caller]
fn assert_clean(what: &str, out: &Output) {
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.code() != Some(99),
        "valgrind found errors in {what}:\n{stderr}"
    );
    assert!(
        out.status.success(),
        "{what} failed under valgrind ({}):\n{stderr}",
        out.status
    );
    // --quiet prints nothing but errors (and the program's own messages)
    for marker in [
        "Invalid read",
        "Invalid write",
        "uninitialised",
        "definitely lost in",
    ] {
        assert!(
            !stderr.contains(marker),
            "valgrind: {marker} in {what}:\n{stderr}"
        );
    }
}

#[test]
fn the_c_example_is_valgrind_clean() {
    require_valgrind();
    let lib = c_build::lib_dir("valgrind-c");
    let exe = lib.join("reference_flexion");
    c_build::build("examples/c/reference_flexion.c", &lib, &exe, &["-g", "-O1"]);
    let csv = lib.join("flexion.csv");
    let out = valgrind(&[exe.as_os_str(), csv.as_os_str()]);
    assert_clean("examples/c/reference_flexion.c", &out);
    // it really ran: 1000 rows, ending near 89°
    let text = std::fs::read_to_string(&csv).expect("csv");
    let rows: Vec<&str> = text.lines().skip(1).collect();
    assert_eq!(rows.len(), 1000, "rows written");
    let angle: f64 = rows[999]
        .split(',')
        .nth(1)
        .and_then(|x| x.parse().ok())
        .expect("angle");
    assert!(
        (angle.to_degrees() - 89.2).abs() < 1.0,
        "elbow at {}°",
        angle.to_degrees()
    );
}

/// Environment variable naming the packaged FMU for the payload (so the payload does not
/// run the packager under valgrind).
const PAYLOAD_FMU: &str = "ARM26_VALGRIND_FMU";

#[test]
#[ignore = "payload of rust_side_run_is_valgrind_clean (runs under valgrind)"]
fn rust_side_payload() {
    let path = std::env::var_os(PAYLOAD_FMU).map_or_else(common::fmu_path, PathBuf::from);
    let fmu = arm26::master::Fmu::load(path).expect("load");
    let stim: Vec<u32> = (0..6).map(|k| ARM26_VR_STIMULATION + k).collect();
    let outs: Vec<u32> = common::table()
        .iter()
        .filter(|v| v.causality == common::Causality::Output && v.ty == common::Type::Real)
        .map(|v| v.vr)
        .collect();
    let mut values = vec![0.0; outs.len()];
    let mut run = |i: &mut arm26::master::Instance, steps: usize| {
        for k in 0..steps {
            let t = k as f64 * 1e-3;
            i.set_real(&stim, &arm26::reference::stimulation(t))
                .expect("u");
            i.do_step(t, 1e-3).expect("step");
            i.get_real(&outs, &mut values).expect("get");
            assert!(values.iter().all(|v| v.is_finite()));
        }
        values[1]
    };
    let mut a = common::ready(&fmu, "valgrind-a");
    let first = run(&mut a, 200);
    let state = a.get_state().expect("get state");
    let bytes = a.serialize_state(&state).expect("serialize");
    a.free_state(state).expect("free");
    a.reset().expect("reset");
    a.setup_experiment(None, 0.0, None).expect("setup");
    a.enter_initialization_mode().expect("enter");
    a.exit_initialization_mode().expect("exit");
    assert_eq!(run(&mut a, 200).to_bits(), first.to_bits());
    let mut b = common::ready(&fmu, "valgrind-b");
    let restored = b.deserialize_state(&bytes).expect("deserialize");
    b.set_state(&restored).expect("set state");
    b.free_state(restored).expect("free");
    // a refused input goes through the logger (the variadic C shim)
    assert!(b
        .set_real(&[ARM26_VR_EXTERNAL_TORQUE + 1], &[f64::NAN])
        .is_err());
    b.terminate().expect("terminate");
    drop((a, b));
    // and unload it: nothing the FMU allocated may outlive its last instance and dlclose
    drop(fmu);
}

#[test]
fn rust_side_run_is_valgrind_clean() {
    require_valgrind();
    let fmu = common::fmu_path();
    let me = std::env::current_exe().expect("test binary");
    let out = Command::new("valgrind")
        .args(VALGRIND_ARGS)
        .arg(&me)
        .args([
            "rust_side_payload",
            "--exact",
            "--ignored",
            "--test-threads=1",
        ])
        .env(PAYLOAD_FMU, &fmu)
        .output()
        .expect("run valgrind");
    assert_clean("the Rust-side payload", &out);
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("1 passed"),
        "the payload did not run:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
}
