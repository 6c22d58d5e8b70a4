//! The panic boundary: a panic inside fmi2DoStep (the test hook ARM26_FMU_TEST_PANIC, read
//! at instantiation) becomes fmi2Fatal with a log line; the instance is poisoned; the host
//! (this test process) lives on and other instances keep working.

mod common;
use arm26::master::ImportError;

#[test]
fn a_panic_in_do_step_is_fatal_for_the_instance_only() {
    let fmu = common::load_fmu();
    let mut healthy = common::ready(&fmu, "healthy");
    // SAFETY: the only test in this binary: no other thread reads the environment meanwhile
    unsafe { std::env::set_var("ARM26_FMU_TEST_PANIC", "1") };
    let mut doomed = common::ready(&fmu, "doomed");
    // SAFETY: as above
    unsafe { std::env::remove_var("ARM26_FMU_TEST_PANIC") };
    match doomed.do_step(0.0, 0.01) {
        Err(ImportError::Call { status: 4, log, .. }) => {
            assert!(
                log.iter()
                    .any(|m| m.text.contains("panic") && m.category == "logStatusFatal"),
                "{log:?}"
            );
        }
        other => panic!("expected fmi2Fatal, got {other:?}"),
    }
    let mut v = [0.0];
    match doomed.get_real(&[common::vr::ARM26_VR_ANGLE], &mut v) {
        Err(ImportError::Call { status: 4, .. }) => {}
        other => panic!("a poisoned instance must answer fmi2Fatal, got {other:?}"),
    }
    drop(doomed); // fmi2FreeInstance still works
    healthy
        .do_step(0.0, 0.01)
        .expect("other instances are unaffected");
}
