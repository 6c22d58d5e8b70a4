//! The C side: the example program and the ABI type check, built against
//! `include/arm26.h` and the official `fmi2Functions.h` with
//! `-std=c11 -Wall -Wextra -Wpedantic -Werror -fsanitize=address,undefined`, linked to the
//! binary of the real `Arm26.fmu`, and run.

mod common;
use common::c_build;
use std::process::Command;

/// ASan and UBSan on the C side.
const SANITIZED: &[&str] = &[
    "-fsanitize=address,undefined",
    "-fno-omit-frame-pointer",
    "-g",
];

#[test]
fn exported_signatures_match_the_official_fmi2_types() {
    let lib = c_build::lib_dir("c-abi");
    let exe = lib.join("abi_types");
    c_build::build("tests/c/abi_types.c", &lib, &exe, SANITIZED);
    let out = Command::new(&exe)
        .env("ASAN_OPTIONS", "detect_leaks=1")
        // the library under test first: cargo's LD_LIBRARY_PATH (target/release, which may
        // hold an older libarm26.so) would otherwise take precedence over the rpath
        .env("LD_LIBRARY_PATH", &lib)
        .output()
        .expect("run");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stdout).starts_with("34 functions match"));
}

#[test]
fn the_c_example_runs_the_reference_flexion_under_the_sanitizers() {
    let lib = c_build::lib_dir("c-example");
    let exe = lib.join("reference_flexion");
    c_build::build("examples/c/reference_flexion.c", &lib, &exe, SANITIZED);
    let csv = lib.join("flexion.csv");
    let out = Command::new(&exe)
        .arg(&csv)
        .env("ASAN_OPTIONS", "detect_leaks=1:halt_on_error=1")
        .env("UBSAN_OPTIONS", "halt_on_error=1")
        .env("LD_LIBRARY_PATH", &lib)
        .output()
        .expect("run");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "C example failed:\n{stderr}");
    assert!(!stderr.contains("Sanitizer"), "sanitizer report:\n{stderr}");
    let text = std::fs::read_to_string(&csv).expect("csv");
    let rows: Vec<Vec<f64>> = text
        .lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .map(|x| x.parse().unwrap_or(f64::NAN))
                .collect()
        })
        .collect();
    assert_eq!(rows.len(), 1000);
    let last = &rows[999];
    // the same run natively: the angle agrees to the last bit (printed with 17 digits)
    let model = arm26::model::Arm26::new(arm26::model::ArmParams::default()).expect("model");
    let init = arm26::reference::initial_conditions();
    let mut sim = arm26::simulation::Simulation::new(model, &init).expect("sim");
    for k in 0..1000 {
        for (i, u) in arm26::reference::stimulation(k as f64 * 1e-3)
            .iter()
            .enumerate()
        {
            sim.set_stimulation(i, *u).expect("u");
        }
        sim.step_to((k as f64) * 1e-3 + 1e-3).expect("step");
    }
    assert_eq!(last[1], sim.elbow_angle(), "C run and native run differ");
    assert!(
        (last[1].to_degrees() - 89.2).abs() < 1.0,
        "elbow at {}°",
        last[1].to_degrees()
    );
}
