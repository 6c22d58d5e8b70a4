//! The C ABI misused on purpose, through the real `Arm26.fmu` loaded by the project's
//! importer: every refusal is an FMI status plus a log line, the instance keeps its state,
//! and the host process survives.

mod common;
use arm26::master::fmu::importer::RawCall;
use arm26::master::{ImportError, Instance, Instantiate, Success};
use common::vr::*;

const ERROR: i32 = 3;

fn status(r: Result<Success, ImportError>) -> (i32, String) {
    match r {
        Ok(Success::Ok) => (0, String::new()),
        Ok(Success::Warning(log)) => (
            1,
            log.iter()
                .map(|m| m.text.clone())
                .collect::<Vec<_>>()
                .join("\n"),
        ),
        Err(ImportError::Call { status, log, .. }) => (
            status,
            log.iter()
                .map(|m| m.text.clone())
                .collect::<Vec<_>>()
                .join("\n"),
        ),
        Err(e) => panic!("unexpected error {e}"),
    }
}

#[track_caller]
fn expect_error(r: Result<Success, ImportError>, mentions: &str) {
    let (s, log) = status(r);
    assert_eq!(s, ERROR, "expected fmi2Error (log: {log})");
    assert!(
        log.contains(mentions),
        "log line should mention {mentions:?}: {log:?}"
    );
}

fn outputs(i: &mut Instance) -> Vec<f64> {
    let vrs: Vec<u32> = common::table()
        .iter()
        .filter(|v| v.ty == common::Type::Real)
        .map(|v| v.vr)
        .collect();
    let mut out = vec![0.0; vrs.len()];
    i.get_real(&vrs, &mut out).expect("get all reals");
    out
}

fn inst(
    fmu: &std::sync::Arc<arm26::master::Fmu>,
    a: Instantiate<'_>,
) -> Result<Instance, ImportError> {
    fmu.instantiate_with(&a)
}

fn args<'a>(guid: &'a str) -> Instantiate<'a> {
    Instantiate {
        name: Some("abi"),
        fmu_type: 1,
        guid: Some(guid),
        callbacks: true,
        logger: true,
        logging_on: false,
        echo: false,
    }
}

#[test]
fn instantiate_refuses_wrong_guid_type_and_null_arguments() {
    let fmu = common::load_fmu();
    let guid = fmu.description.guid.clone();
    let log_of = |r: Result<Instance, ImportError>| match r {
        Err(ImportError::Instantiate(log)) => log
            .iter()
            .map(|m| m.text.clone())
            .collect::<Vec<_>>()
            .join("\n"),
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("instantiation should fail"),
    };
    assert!(log_of(inst(
        &fmu,
        Instantiate {
            guid: Some("{00000000-0000-0000-0000-000000000000}"),
            ..args(&guid)
        }
    ))
    .contains("GUID"));
    assert!(log_of(inst(
        &fmu,
        Instantiate {
            guid: None,
            ..args(&guid)
        }
    ))
    .contains("fmuGUID"));
    assert!(log_of(inst(
        &fmu,
        Instantiate {
            fmu_type: 0,
            ..args(&guid)
        }
    ))
    .contains("Co-Simulation"));
    assert!(log_of(inst(
        &fmu,
        Instantiate {
            name: None,
            ..args(&guid)
        }
    ))
    .contains("instanceName"));
    // without callbacks or logger nothing can be reported: just NULL
    assert!(log_of(inst(
        &fmu,
        Instantiate {
            callbacks: false,
            ..args(&guid)
        }
    ))
    .is_empty());
    assert!(log_of(inst(
        &fmu,
        Instantiate {
            logger: false,
            ..args(&guid)
        }
    ))
    .is_empty());
    // and the right arguments still work afterwards
    assert!(inst(&fmu, args(&guid)).is_ok());
}

#[test]
fn calls_in_the_wrong_state_are_refused_and_named() {
    let fmu = common::load_fmu();
    let mut i = fmu.instantiate("sm", false, false).expect("instance");
    let mut v = [0.0];
    expect_error(
        i.get_real(&[ARM26_VR_ANGLE + 1], &mut v),
        "fmi2Get* is not allowed in state Instantiated",
    );
    expect_error(
        i.do_step(0.0, 0.01),
        "fmi2DoStep is not allowed in state Instantiated",
    );
    expect_error(
        i.exit_initialization_mode(),
        "fmi2ExitInitializationMode is not allowed",
    );
    expect_error(i.terminate(), "fmi2Terminate is not allowed");
    i.enter_initialization_mode().expect("enter");
    expect_error(
        i.setup_experiment(None, 0.0, None),
        "fmi2SetupExperiment is not allowed",
    );
    expect_error(
        i.enter_initialization_mode(),
        "fmi2EnterInitializationMode is not allowed",
    );
    i.exit_initialization_mode().expect("exit");
    i.terminate().expect("terminate");
    expect_error(
        i.do_step(0.0, 0.01),
        "fmi2DoStep is not allowed in state Terminated",
    );
    expect_error(
        i.set_real(&[ARM26_VR_STIMULATION], &[0.2]),
        "not allowed in state Terminated",
    );
    // outputs stay readable after terminate; reset brings it back
    i.get_real(&[ARM26_VR_ANGLE + 1], &mut v)
        .expect("get after terminate");
    i.reset().expect("reset");
    expect_error(
        i.get_real(&[ARM26_VR_ANGLE + 1], &mut v),
        "not allowed in state Instantiated",
    );
}

#[test]
fn null_pointers_unknown_references_and_unsettable_variables() {
    let fmu = common::load_fmu();
    let mut i = common::ready(&fmu, "nulls");
    assert_eq!(
        i.raw_call(RawCall::GetRealNull(0)),
        0,
        "nvr = 0 with NULL arrays is OK"
    );
    assert_eq!(i.raw_call(RawCall::SetRealNull(0)), 0);
    assert_eq!(i.raw_call(RawCall::GetRealNull(3)), ERROR);
    assert!(i.take_log().iter().any(|m| m.text.contains("NULL")));
    assert_eq!(i.raw_call(RawCall::SetRealNull(2)), ERROR);
    assert_eq!(i.raw_call(RawCall::NullInstance), ERROR);
    assert_eq!(i.raw_call(RawCall::GetFmuStateNull), ERROR);
    assert_eq!(i.raw_call(RawCall::SetFmuStateNull), ERROR);
    assert_eq!(i.raw_call(RawCall::DebugLoggingNullCategories(2)), ERROR);
    let mut v = [0.0];
    expect_error(
        i.get_real(&[424242], &mut v),
        "unknown Real value reference 424242",
    );
    expect_error(
        i.set_real(&[424242], &[1.0]),
        "unknown Real value reference 424242",
    );
    expect_error(
        i.set_real(&[ARM26_VR_ANGLE + 1], &[1.0]),
        "elbow.angle (Output) cannot be set",
    );
    // value reference 0 is declared by no variable (time is implicit, not a variable)
    expect_error(i.get_real(&[0], &mut v), "unknown Real value reference 0");
    expect_error(
        i.set_real(&[ARM26_VR_MUSCLE_PARAMS], &[900.0]),
        "fixed parameter",
    );
    expect_error(
        i.set_boolean(&[ARM26_VR_GRAVITY_ON], &[true]),
        "fixed parameter",
    );
    assert_eq!(i.raw_call(RawCall::GetString), ERROR);
    assert_eq!(i.raw_call(RawCall::SetString), ERROR);
    expect_error(i.set_integer(&[0], &[1]), "no Integer variables");
    assert!(matches!(i.set_integer(&[], &[]), Ok(Success::Ok)));
}

#[test]
fn non_finite_values_are_refused_and_the_state_is_unchanged() {
    let fmu = common::load_fmu();
    let mut i = common::ready(&fmu, "nan");
    i.do_step(0.0, 0.05).expect("step");
    let before = outputs(&mut i);
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        expect_error(
            i.set_real(&[ARM26_VR_EXTERNAL_TORQUE + 1], &[bad]),
            "not finite; not taken",
        );
        expect_error(
            i.set_real(&[ARM26_VR_EXTRA_DAMPING + 1], &[bad]),
            "not finite",
        );
        expect_error(
            i.set_real(&[ARM26_VR_EXTRA_INERTIA + 1], &[bad]),
            "not finite",
        );
    }
    expect_error(
        i.set_real(&[ARM26_VR_STIMULATION + 2], &[f64::NAN]),
        "not finite",
    );
    assert_eq!(
        outputs(&mut i),
        before,
        "a refused value changed the instance"
    );
    // total inertia must stay positive: refused, not taken
    expect_error(
        i.set_real(&[ARM26_VR_EXTRA_INERTIA + 1], &[-1.0]),
        "total inertia must stay positive",
    );
    assert_eq!(outputs(&mut i), before);
    // parameters: NaN and out-of-range are refused before initialization too
    let mut j = fmu.instantiate("params", false, false).expect("instance");
    expect_error(
        j.set_real(
            &[ARM26_VR_MUSCLE_PARAMS + 2 * ARM26_VR_MUSCLE_STRIDE],
            &[f64::NAN],
        ),
        "Elbow_flexor.F_max = NaN",
    );
    expect_error(
        j.set_real(
            &[ARM26_VR_MUSCLE_PARAMS + 2 * ARM26_VR_MUSCLE_STRIDE + 1],
            &[-0.1],
        ),
        "Elbow_flexor.l_CE_opt = -1e-1 is outside its declared range [1e-3, 1e0] m",
    );
    expect_error(
        j.set_real(&[ARM26_VR_TOLERANCE], &[0.5]),
        "tolerance = 5e-1 is outside its declared range [1e-12, 1e-2]",
    );
    // huge or tiny but finite values are outside the declared ranges too
    expect_error(
        j.set_real(
            &[ARM26_VR_MUSCLE_PARAMS + 2 * ARM26_VR_MUSCLE_STRIDE],
            &[5e-324],
        ),
        "Elbow_flexor.F_max = 5e-324 is outside its declared range [1e0, 1e5] N",
    );
    expect_error(
        j.set_real(&[ARM26_VR_FOREARM + 3], &[0.0]),
        "forearm.inertia",
    );
}

#[test]
fn out_of_range_stimulation_is_clamped_with_a_warning() {
    let fmu = common::load_fmu();
    let mut i = common::ready(&fmu, "clamp");
    let (s, log) = status(i.set_real(&[ARM26_VR_STIMULATION + 2], &[1.7]));
    assert_eq!(s, 1, "fmi2Warning");
    assert!(log.contains("clamped to 1"), "{log}");
    let mut v = [0.0, 0.0];
    let seen = ARM26_VR_MUSCLE_OUTPUTS + 2 * ARM26_VR_MUSCLE_STRIDE + ARM26_MUSCLE_U_SEEN;
    i.get_real(&[ARM26_VR_STIMULATION + 2, seen], &mut v)
        .expect("get");
    assert_eq!(v, [1.0, 1.0]);
    // with the warning category off the warning is still logged: a non-OK status always
    // comes with its message (FMI 2.0 §2.1.3); the categories filter debug messages only
    i.set_debug_logging(false, &["logStatusWarning"])
        .expect("categories");
    let (s, log) = status(i.set_real(&[ARM26_VR_STIMULATION + 3], &[-3.0]));
    assert_eq!(s, 1, "fmi2Warning");
    assert!(log.contains("clamped to 0"), "{log}");
    // only the first clamp of a stimulation in a run warns; fmi2Terminate counts them all
    let (s, log) = status(i.set_real(&[ARM26_VR_STIMULATION + 2], &[-3.0]));
    assert_eq!(
        (s, log.as_str()),
        (0, ""),
        "a later clamp is counted, not logged"
    );
    let (s, log) = status(i.terminate());
    assert_eq!(s, 1, "fmi2Warning with the counts");
    assert!(
        log.contains("Elbow_flexor.u 2 times, Elbow_extensor.u 1 time"),
        "{log}"
    );
    // a '%' in a message reaches the host intact (logged as "%s", text)
    expect_error(i.set_debug_logging(true, &["100%d%s%n"]), "100%d%s%n");
}

#[test]
fn bad_steps_are_refused() {
    let fmu = common::load_fmu();
    let mut i = fmu.instantiate("steps", false, false).expect("instance");
    i.setup_experiment(None, 0.0, Some(0.5)).expect("setup");
    i.enter_initialization_mode().expect("enter");
    i.exit_initialization_mode().expect("exit");
    expect_error(i.do_step(0.0, 0.0), "communicationStepSize = 0");
    expect_error(i.do_step(0.0, -0.1), "communicationStepSize = -0.1");
    expect_error(i.do_step(0.0, f64::NAN), "communicationStepSize = NaN");
    expect_error(i.do_step(0.1, 0.1), "differs from the FMU's time 0");
    expect_error(i.do_step(0.0, 0.6), "passes the stop time 0.5");
    // jitter in the last bits is accepted
    i.do_step(0.0, 0.1).expect("step");
    i.do_step(0.1 + 1e-17, 0.09999999999999998)
        .expect("jittered step");
    let t = i.last_successful_time().expect("fmi2LastSuccessfulTime");
    assert!((t - 0.2).abs() < 1e-15);
}

#[test]
fn unsupported_capabilities_exist_log_and_return_error() {
    let fmu = common::load_fmu();
    let mut i = common::ready(&fmu, "caps");
    for call in [
        RawCall::DirectionalDerivative,
        RawCall::SetInputDerivatives,
        RawCall::GetOutputDerivatives,
        RawCall::CancelStep,
        RawCall::GetStatus,
        RawCall::GetIntegerStatus,
        RawCall::GetStringStatus,
    ] {
        let s = i.raw_call(call);
        let log = i.take_log();
        // CancelStep is also not allowed in StepComplete: either way an error with a log line
        assert_eq!(s, ERROR, "{call:?}");
        assert!(!log.is_empty(), "{call:?} logged nothing");
    }
    i.do_step(0.0, 0.01).expect("step");
    assert_eq!(
        i.raw_call(RawCall::GetBooleanStatus),
        0,
        "fmi2Terminated is answered"
    );
    assert!((i.last_successful_time().expect("status") - 0.01).abs() < 1e-15);
    assert_eq!(fmu.version(), "2.0");
    assert_eq!(fmu.types_platform(), "default");
}

#[test]
fn an_integrator_failure_is_an_error_with_time_and_cause_and_keeps_the_state() {
    let fmu = common::load_fmu();
    let mut i = fmu.instantiate("fail", false, false).expect("instance");
    // the tightest tolerance and a 1000 s step exhaust the step budget of one call
    i.set_real(&[ARM26_VR_TOLERANCE], &[1e-12])
        .expect("tolerance");
    i.setup_experiment(None, 0.0, None).expect("setup");
    i.enter_initialization_mode().expect("enter");
    i.exit_initialization_mode().expect("exit");
    i.set_real(&[ARM26_VR_STIMULATION + 2], &[1.0]).expect("u");
    i.do_step(0.0, 0.01).expect("a short step works");
    let before = outputs(&mut i);
    let state = i.get_state().expect("state");
    let (s, log) = status(i.do_step(0.01, 1000.0));
    assert_eq!(s, ERROR, "{log}");
    assert!(
        log.contains("failed at t = ") && log.contains("steps in one call"),
        "time and cause in the log: {log}"
    );
    // the state before the failed step is still there and retrievable
    assert_eq!(outputs(&mut i), before);
    expect_error(i.do_step(0.01, 0.01), "not allowed in state StepFailed");
    i.set_state(&state).expect("restore");
    i.do_step(0.01, 0.01).expect("continue after restoring");
    i.free_state(state).expect("free");
}

/// fmi2SetupExperiment's tolerance becomes the `tolerance` parameter (which reads back the
/// tolerance in use); outside the parameter's declared range [1e-12, 1e-2] it is clamped
/// into it with fmi2Warning and a log line naming both values.
#[test]
fn a_setup_tolerance_outside_the_parameter_range_is_clamped_with_a_warning() {
    let fmu = common::load_fmu();
    let mut i = fmu.instantiate("tol", false, false).expect("instance");
    let mut v = [0.0];
    for (tol, want, warned) in [
        (1e-3, 1e-3, false),
        (0.5, 1e-2, true),
        (1e-300, 1e-12, true),
    ] {
        i.reset().expect("reset");
        let (s, log) = status(i.setup_experiment(Some(tol), 0.0, None));
        assert_eq!(s, i32::from(warned), "{tol:e}: {log}");
        if warned {
            assert!(
                log.contains(&format!("tolerance = {tol:e}")) && log.contains(&format!("{want:e}")),
                "{log}"
            );
        }
        i.enter_initialization_mode().expect("enter");
        i.get_real(&[ARM26_VR_TOLERANCE], &mut v).expect("get");
        assert_eq!(v[0], want, "{tol:e}");
        i.exit_initialization_mode().expect("exit");
        i.do_step(0.0, 0.01).expect("step");
    }
    // outside (0, 1) it is refused, as before
    i.reset().expect("reset");
    expect_error(i.setup_experiment(Some(0.0), 0.0, None), "tolerance = 0");
}
