//! The exoskeleton FMU of `examples/exoskeleton/`: a second, different FMU built from this
//! repository, loaded through the project's importer (`arm26::master::Fmu`) and coupled
//! with Arm26.fmu.
//!
//! The cdylib is built from the test with `cargo build --release --example exo_fmu` into
//! the target directory of this test run: `CARGO_TARGET_TMPDIR` (set by cargo at compile
//! time to `<target-dir>/tmp`) gives it, whatever `CARGO_TARGET_DIR` or `--target-dir` was
//! used, so the build reuses everything `cargo test` has just compiled (under
//! `cargo test --release` the example is already built and the call is a no-op). The
//! binary is then `<target-dir>/release/examples/libexo_fmu.so` (host layout; the inner
//! build is for the host even when the outer one cross-compiles, which the FMU, a
//! `linux64` binary, requires anyway).

#[path = "../examples/exoskeleton/package.rs"]
mod package;

use arm26::master::fmu::importer::ImportError;
use arm26::master::{Fmu, Instance, Instantiate};
use arm26::model::{MUSCLE_NAMES, N_MUSCLES};
use arm26::reference;
use package::description::{self, vr};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Arc, OnceLock};

/// The target directory of this test run.
fn target_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .expect("CARGO_TARGET_TMPDIR has a parent")
        .to_path_buf()
}

/// Builds the exoskeleton cdylib and packages `Exoskeleton.fmu` (once per test binary).
fn exo_fmu_path() -> PathBuf {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let dir =
            PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("exo-{}", std::process::id()));
        let fmu = dir.join("Exoskeleton.fmu");
        package::build_and_package(
            env!("CARGO"),
            Path::new(env!("CARGO_MANIFEST_DIR")),
            &target_dir(),
            &fmu,
        )
        .unwrap_or_else(|e| panic!("{e}"));
        fmu
    })
    .clone()
}

/// Arm26.fmu, packaged by the `arm26-fmu` program of this build.
fn arm_fmu_path() -> PathBuf {
    static FMU: OnceLock<PathBuf> = OnceLock::new();
    FMU.get_or_init(|| {
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
            .join(format!("exo-arm-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("tmp dir");
        let out = dir.join("Arm26.fmu");
        let status = Command::new(env!("CARGO_BIN_EXE_arm26-fmu"))
            .arg("--out")
            .arg(&out)
            .stdout(std::process::Stdio::null())
            .status()
            .expect("run arm26-fmu");
        assert!(status.success(), "packaging Arm26.fmu failed");
        out
    })
    .clone()
}

fn load_exo() -> Arc<Fmu> {
    Fmu::load(exo_fmu_path()).unwrap_or_else(|e| panic!("load Exoskeleton.fmu: {e}"))
}

/// An exoskeleton instance in step mode with the given parameters (k, b, θ_ref, T_m).
fn exo_ready(fmu: &Arc<Fmu>, name: &str, params: [f64; 4]) -> Instance {
    let mut i = fmu
        .instantiate(name, true, false)
        .unwrap_or_else(|e| panic!("{e}"));
    i.setup_experiment(None, 0.0, None).expect("setup");
    i.enter_initialization_mode().expect("enter");
    i.set_real(
        &[
            vr::STIFFNESS,
            vr::DAMPING,
            vr::REFERENCE_ANGLE,
            vr::MOTOR_TIME_CONSTANT,
        ],
        &params,
    )
    .expect("parameters");
    i.exit_initialization_mode().expect("exit");
    i
}

fn get(i: &mut Instance, r: u32) -> f64 {
    let mut v = [f64::NAN];
    i.get_real(&[r], &mut v)
        .unwrap_or_else(|e| panic!("get {r}: {e}"));
    v[0]
}

/// The fmi2Error of a failed call, with its log text.
#[track_caller]
fn expect_error<T: std::fmt::Debug>(r: Result<T, ImportError>, needle: &str) {
    match r {
        Err(ImportError::Call { status, log, .. }) => {
            assert_eq!(status, 3, "fmi2Error expected, log {log:?}");
            assert!(
                log.iter().any(|m| m.text.contains(needle)),
                "no log line containing {needle:?}: {log:?}"
            );
        }
        other => panic!("fmi2Error expected, got {other:?}"),
    }
}

#[test]
fn description_matches_binary_and_defaults() {
    let fmu = load_exo();
    let d = &fmu.description;
    assert_eq!(d.fmi_version, "2.0");
    assert_eq!(d.guid, description::guid());
    assert_eq!(
        d.co_simulation
            .as_ref()
            .map(|c| c.model_identifier.as_str()),
        Some(description::MODEL_IDENTIFIER)
    );
    assert!(d
        .co_simulation
        .as_ref()
        .is_some_and(|c| c.can_get_and_set_fmu_state && c.can_serialize_fmu_state));
    assert_eq!(fmu.version(), "2.0");
    assert_eq!(fmu.types_platform(), "default");
    for (name, r) in [
        ("arm.angle", vr::ARM_ANGLE),
        ("arm.velocity", vr::ARM_VELOCITY),
        ("motor.command", vr::MOTOR_COMMAND),
        ("interaction_torque", vr::INTERACTION_TORQUE),
        ("motor.delivered_torque", vr::MOTOR_DELIVERED),
        ("stiffness", vr::STIFFNESS),
        ("damping", vr::DAMPING),
        ("reference_angle", vr::REFERENCE_ANGLE),
        ("motor.time_constant", vr::MOTOR_TIME_CONSTANT),
    ] {
        assert_eq!(fmu.real(name).expect(name), r, "{name}");
    }
    // the start values in the XML are the ones the binary starts with
    let mut i = fmu
        .instantiate("defaults", false, false)
        .expect("instantiate");
    i.setup_experiment(None, 0.0, None).expect("setup");
    i.enter_initialization_mode().expect("enter");
    let xml = description::model_description_xml();
    for (r, want) in [
        (vr::STIFFNESS, description::DEFAULT_STIFFNESS),
        (vr::DAMPING, description::DEFAULT_DAMPING),
        (vr::REFERENCE_ANGLE, description::DEFAULT_REFERENCE_ANGLE),
        (
            vr::MOTOR_TIME_CONSTANT,
            description::DEFAULT_MOTOR_TIME_CONSTANT,
        ),
    ] {
        assert_eq!(get(&mut i, r), want);
        assert!(
            xml.contains(&format!("start=\"{want}\"")),
            "start value {want} missing from the XML"
        );
    }
}

#[test]
fn outputs_follow_the_equation() {
    let fmu = load_exo();
    let (k, b, theta_ref) = (3.0, 0.4, 1.2);
    let mut i = exo_ready(&fmu, "equation", [k, b, theta_ref, 0.0]);
    for (theta, omega, u_m) in [(0.9, 0.0, 0.0), (1.5, -2.0, 0.0), (1.0, 0.5, 1.5)] {
        i.set_real(
            &[vr::ARM_ANGLE, vr::ARM_VELOCITY, vr::MOTOR_COMMAND],
            &[theta, omega, u_m],
        )
        .expect("inputs");
        // T_m = 0: the motor torque passes through at the next step
        let now = i.last_successful_time().expect("time");
        i.do_step(now, 0.001).expect("step");
        let want = k * (theta_ref - theta) + b * (0.0 - omega) + u_m;
        let got = get(&mut i, vr::INTERACTION_TORQUE);
        assert!(
            (got - want).abs() < 1e-12,
            "tau({theta}, {omega}, {u_m}) = {got}, want {want}"
        );
    }

    // first-order motor lag: tau_m(h) = u (1 - exp(-h/T)) from rest
    let t_m = 0.01;
    let mut i = exo_ready(&fmu, "lag", [0.0, 0.0, 0.0, t_m]);
    i.set_real(&[vr::MOTOR_COMMAND], &[2.0]).expect("command");
    assert_eq!(
        get(&mut i, vr::INTERACTION_TORQUE),
        0.0,
        "no torque before a step"
    );
    let h = 0.001;
    for n in 1..=20 {
        i.do_step((n - 1) as f64 * h, h).expect("step");
        let want = 2.0 * (1.0 - (-(n as f64) * h / t_m).exp());
        let got = get(&mut i, vr::MOTOR_DELIVERED);
        assert!((got - want).abs() < 1e-12, "step {n}: {got} vs {want}");
        assert_eq!(get(&mut i, vr::INTERACTION_TORQUE), got);
    }
    assert!((i.last_successful_time().expect("time") - 0.02).abs() < 1e-15);
    i.terminate().expect("terminate");

    // a command set before step mode: the motor starts in steady state, already when the
    // initial outputs are read in Initialization Mode
    let mut i = fmu
        .instantiate("steady", false, false)
        .expect("instantiate");
    i.setup_experiment(None, 0.0, None).expect("setup");
    i.enter_initialization_mode().expect("enter");
    i.set_real(&[vr::MOTOR_COMMAND, vr::MOTOR_TIME_CONSTANT], &[2.0, t_m])
        .expect("command");
    assert_eq!(get(&mut i, vr::MOTOR_DELIVERED), 2.0);
    i.exit_initialization_mode().expect("exit");
    assert_eq!(get(&mut i, vr::MOTOR_DELIVERED), 2.0);
    i.do_step(0.0, h).expect("step");
    assert_eq!(get(&mut i, vr::MOTOR_DELIVERED), 2.0, "steady");
}

#[test]
fn refusals_are_errors_with_a_log_line() {
    let fmu = load_exo();
    let mut i = exo_ready(&fmu, "refusals", [1.0, 0.1, 1.0, 0.0]);
    let mut v = [0.0];
    expect_error(
        i.get_real(&[999], &mut v),
        "unknown Real value reference 999",
    );
    expect_error(
        i.set_real(&[999], &[1.0]),
        "unknown Real value reference 999",
    );
    expect_error(
        i.get_integer(&[0], &mut [0]),
        "unknown Integer value reference 0",
    );
    expect_error(
        i.get_boolean(&[7], &mut [false]),
        "unknown Boolean value reference 7",
    );
    expect_error(
        i.set_real(&[vr::INTERACTION_TORQUE], &[1.0]),
        "cannot be set",
    );
    expect_error(i.set_real(&[vr::STIFFNESS], &[5.0]), "fixed parameter");
    expect_error(i.set_real(&[vr::ARM_ANGLE], &[f64::NAN]), "not finite");
    expect_error(i.do_step(0.5, 0.001), "is not the instance's time");
    expect_error(i.do_step(0.0, 0.0), "must be > 0");
    expect_error(i.do_step(0.0, f64::NAN), "must be > 0");
    assert_eq!(i.last_successful_time().expect("status"), 0.0);
    i.reset().expect("reset");
    expect_error(i.do_step(0.0, 0.001), "not allowed in state Instantiated");
    // the instance still works after the refusals
    let mut i = exo_ready(&fmu, "after", [1.0, 0.1, 1.0, 0.0]);
    i.do_step(0.0, 0.001).expect("step");

    // a negative gain and a foreign GUID are refused
    let mut j = fmu
        .instantiate("negative", false, false)
        .expect("instantiate");
    expect_error(j.set_real(&[vr::DAMPING], &[-1.0]), "must be >= 0");
    let e = fmu
        .instantiate_with(&Instantiate {
            name: Some("wrong-guid"),
            fmu_type: 1,
            guid: Some("{00000000-0000-0000-0000-000000000000}"),
            callbacks: true,
            logger: true,
            logging_on: false,
            echo: false,
        })
        .expect_err("a foreign GUID must be refused");
    assert!(e.to_string().contains("does not match"), "{e}");
}

#[test]
fn fmu_state_round_trips_and_bad_payloads_are_refused() {
    let fmu = load_exo();
    let mut i = exo_ready(&fmu, "state", [3.0, 0.4, 1.2, 0.01]);
    i.set_real(&[vr::ARM_ANGLE, vr::MOTOR_COMMAND], &[0.9, 2.0])
        .expect("inputs");
    i.do_step(0.0, 0.001).expect("step");
    let all = [
        vr::ARM_ANGLE,
        vr::MOTOR_COMMAND,
        vr::INTERACTION_TORQUE,
        vr::MOTOR_DELIVERED,
    ];
    let read = |i: &mut Instance| {
        let t = i.last_successful_time().expect("time");
        (t, all.map(|r| get(i, r)))
    };
    let saved = i.get_state().expect("get state");
    let before = read(&mut i);
    i.do_step(0.001, 0.001).expect("step");
    assert_ne!(read(&mut i), before);
    i.set_state(&saved).expect("set state");
    assert_eq!(read(&mut i), before, "restored");

    // serialized, into another instance: the same values, and it steps on from there
    let bytes = i.serialize_state(&saved).expect("serialize");
    let mut j = exo_ready(&fmu, "other", [1.0, 1.0, 0.0, 0.0]);
    let copy = j.deserialize_state(&bytes).expect("deserialize");
    j.set_state(&copy).expect("set state");
    assert_eq!(read(&mut j), before, "deserialized");
    i.do_step(0.001, 0.001).expect("step");
    j.do_step(0.001, 0.001).expect("step");
    assert_eq!(read(&mut j), read(&mut i));

    // a flipped byte, a truncated buffer and a foreign buffer are refused
    let mut bad = bytes.clone();
    bad[bytes.len() / 2] ^= 1;
    expect_error(j.deserialize_state(&bad), "rejected");
    expect_error(j.deserialize_state(&bytes[..bytes.len() - 1]), "rejected");
    expect_error(j.deserialize_state(&[0; 64]), "rejected");
    i.free_state(saved).expect("free");
    j.free_state(copy).expect("free");
}

/// Runs the reference flexion open loop for `duration` with a −5 N m, 37.5 ms impulse at
/// 0.2 s, optionally with the exoskeleton (k, b) pulling toward 90°; returns the elbow
/// angle at every millisecond.
fn coupled(
    arm_fmu: &Arc<Fmu>,
    exo_fmu: &Arc<Fmu>,
    exo: Option<(f64, f64)>,
    duration: f64,
) -> Vec<f64> {
    let dt = 0.001;
    let u_vr: Vec<u32> = MUSCLE_NAMES
        .iter()
        .map(|m| arm_fmu.real(&format!("{m}.u")).expect("u"))
        .collect();
    let angle = arm_fmu.real("elbow.angle").expect("angle");
    let velocity = arm_fmu.real("elbow.velocity").expect("velocity");
    let torque = arm_fmu.real("elbow.external_torque").expect("torque");
    let mut arm = arm_fmu.instantiate("arm", false, false).expect("arm");
    arm.setup_experiment(None, 0.0, None).expect("setup");
    arm.enter_initialization_mode().expect("enter");
    arm.set_real(&u_vr, &reference::stimulation(0.0))
        .expect("u0");
    arm.exit_initialization_mode().expect("exit");
    let mut exo = exo.map(|(k, b)| exo_ready(exo_fmu, "exo", [k, b, 90f64.to_radians(), 0.005]));
    let n = (duration / dt).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    let mut y = [0.0; 2];
    for step in 0..=n {
        let t = step as f64 * dt;
        arm.get_real(&[angle, velocity], &mut y).expect("outputs");
        out.push(y[0]);
        if step == n {
            break;
        }
        let tau_exo = match &mut exo {
            Some(e) => {
                e.set_real(&[vr::ARM_ANGLE, vr::ARM_VELOCITY], &y)
                    .expect("exo inputs");
                get(e, vr::INTERACTION_TORQUE)
            }
            None => 0.0,
        };
        let tau_p = if (200..237).contains(&step) {
            -5.0
        } else {
            0.0
        };
        let u: [f64; N_MUSCLES] = reference::stimulation(t);
        arm.set_real(&u_vr, &u).expect("u");
        arm.set_real(&[torque], &[tau_exo + tau_p]).expect("torque");
        arm.do_step(t, dt).expect("arm step");
        if let Some(e) = &mut exo {
            e.do_step(t, dt).expect("exo step");
        }
    }
    out
}

#[test]
fn assistance_pulls_the_arm_toward_the_reference_angle() {
    let arm = Fmu::load(arm_fmu_path()).unwrap_or_else(|e| panic!("load Arm26.fmu: {e}"));
    let exo = load_exo();
    let theta_ref = 90f64.to_radians();
    let free = coupled(&arm, &exo, None, 0.5);
    let assisted = coupled(&arm, &exo, Some((2.0, 0.2)), 0.5);
    assert_eq!(free.len(), assisted.len());
    // the arm starts at 60° and flexes toward 90°: below the reference all the way, the
    // assisted arm is closer to it from the first effect on, and clearly after the impulse
    for (k, (f, a)) in free.iter().zip(&assisted).enumerate().skip(1) {
        assert!(
            *f < theta_ref && *a < theta_ref + 1e-3,
            "t = {k} ms: {f} {a}"
        );
        assert!(
            (a - theta_ref).abs() < (f - theta_ref).abs(),
            "t = {k} ms: assisted {:.3}° not closer to 90° than free {:.3}°",
            a.to_degrees(),
            f.to_degrees()
        );
    }
    let at = |v: &[f64], ms: usize| v[ms].to_degrees();
    assert!(
        at(&assisted, 300) - at(&free, 300) > 0.5,
        "at 0.3 s: assisted {:.3}°, free {:.3}°",
        at(&assisted, 300),
        at(&free, 300)
    );
}
