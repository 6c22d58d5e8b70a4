//! The `Simulation` contract: bad input is refused with nothing changed, a failed step
//! leaves the state as it was, no heap allocation per step, `Send + Clone`.

use arm26::model::{Arm26, ArmParams, ModelError, StepFailure};
use arm26::reference;
use arm26::simulation::{InitialConditions, Simulation};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Counts the allocations made by threads that armed the counter (tests run in parallel).
struct Counting;
static ALLOCS: AtomicUsize = AtomicUsize::new(0);
thread_local! {
    static ARMED: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}
// SAFETY: every call is forwarded to the system allocator unchanged; only a counter is added
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        if ARMED.with(|a| a.get()) {
            ALLOCS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: forwarded from the caller, who upholds GlobalAlloc::alloc's contract
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        // SAFETY: p was allocated by System.alloc with layout l (alloc above)
        unsafe { System.dealloc(p, l) }
    }
}
#[global_allocator]
static GLOBAL: Counting = Counting;

fn sim() -> Simulation {
    let model = Arm26::new(ArmParams::default()).expect("model");
    let init = reference::initial_conditions();
    Simulation::new(model, &init).expect("sim")
}

#[test]
fn simulation_is_send_and_clone() {
    fn check<T: Send + Clone + 'static>() {}
    check::<Simulation>();
}

#[test]
fn stepping_allocates_nothing() {
    let mut s = sim();
    s.step_to(0.05).expect("warm-up");
    ARMED.with(|a| a.set(true));
    let before = ALLOCS.load(Ordering::SeqCst);
    for (k, t) in [0.1, 0.2, 0.7, 1.0].iter().enumerate() {
        for (i, u) in reference::PHASES[k].iter().enumerate() {
            s.set_stimulation(i, *u).expect("u");
        }
        s.step_to(*t).expect("step");
        let _ = s.evaluate();
    }
    let after = ALLOCS.load(Ordering::SeqCst);
    ARMED.with(|a| a.set(false));
    assert_eq!(after - before, 0, "heap allocations while stepping");
}

#[test]
fn stimulation_is_clamped_and_nan_refused() {
    let mut s = sim();
    assert_eq!(s.set_stimulation(2, 1.5), Ok(true));
    assert_eq!(s.inputs().stimulation[2], 1.0);
    assert_eq!(s.set_stimulation(2, -0.2), Ok(true));
    assert_eq!(s.inputs().stimulation[2], 0.0);
    assert_eq!(s.set_stimulation(2, 0.3), Ok(false));
    assert!(s.set_stimulation(2, f64::NAN).is_err());
    assert_eq!(s.inputs().stimulation[2], 0.3, "NaN must not be taken");
}

#[test]
fn non_finite_joint_inputs_are_refused() {
    let mut s = sim();
    for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert!(s.set_external_torque(1, v).is_err());
        assert!(s.set_extra_damping(1, v).is_err());
        assert!(s.set_extra_inertia(1, v).is_err());
    }
    assert_eq!(
        *s.inputs(),
        arm26::model::Inputs {
            stimulation: reference::PHASES[0],
            ..Default::default()
        }
    );
}

#[test]
fn inertia_that_makes_the_forearm_massless_is_refused() {
    let mut s = sim();
    let i_e = s.model().skeleton().forearm_inertia_about_elbow();
    assert!(
        s.set_extra_inertia(1, -0.032).is_ok(),
        "the paper's decreased inertia"
    );
    let err = s.set_extra_inertia(1, -i_e).expect_err("zero inertia");
    assert!(matches!(err, ModelError::InvalidInput { .. }), "{err}");
    assert!(
        err.to_string().contains("extra_inertia_elbow"),
        "error names the input: {err}"
    );
    assert_eq!(
        s.inputs().extra_inertia[1],
        -0.032,
        "refused value not taken"
    );
    assert!(s.set_extra_inertia(1, -0.99 * i_e).is_ok());
}

#[test]
fn bad_end_times_fail_and_change_nothing() {
    let mut s = sim();
    s.step_to(0.05).expect("step");
    let (x, t) = (*s.state(), s.time());
    for bad in [0.01, f64::NAN, f64::INFINITY] {
        let err = s.step_to(bad).expect_err("bad end time");
        assert!(
            matches!(
                err,
                ModelError::StepFailed {
                    cause: StepFailure::BadEndTime(_),
                    ..
                }
            ),
            "{err}"
        );
        assert_eq!((*s.state(), s.time()), (x, t));
    }
}

#[test]
fn a_failed_step_restores_the_state_before_the_call() {
    // a step budget of one cannot reach 1 s
    let mut s = sim();
    let mut ctl = *s.control();
    ctl.max_steps = 1;
    ctl.method = arm26::solver::Method::Explicit;
    s.set_control(ctl).expect("control");
    let (x, t) = (*s.state(), s.time());
    let err = s.step_to(1.0).expect_err("budget");
    assert!(matches!(err, ModelError::StepFailed { .. }));
    assert!(
        err.to_string().contains("t = "),
        "error names the time: {err}"
    );
    assert_eq!((*s.state(), s.time()), (x, t));
}

#[test]
fn invalid_parameters_are_named() {
    let mut p = ArmParams::default();
    p.muscles[4].mtu.l_ce_opt = -1.0;
    let err = Arm26::new(p).expect_err("negative length");
    assert!(err.to_string().contains("biart_flexor.l_ce_opt"), "{err}");
    let mut p = ArmParams::default();
    p.skeleton.added_inertia[1] = -1.0;
    assert!(Arm26::new(p).is_err());
}

#[test]
fn initial_state_errors_name_the_value() {
    let model = Arm26::new(ArmParams::default()).expect("model");
    let bad = InitialConditions {
        angles: [0.5, f64::NAN],
        velocities: [0.0; 2],
        stimulation: [0.1; 6],
    };
    let err = Simulation::new(model.clone(), &bad).expect_err("NaN angle");
    assert!(err.to_string().contains("elbow"), "{err}");
    let bad = InitialConditions {
        angles: [0.5, 1.0],
        velocities: [0.0; 2],
        stimulation: [0.1, 0.1, 2.0, 0.1, 0.1, 0.1],
    };
    let err = Simulation::new(model, &bad).expect_err("u > 1");
    assert!(err.to_string().contains("Elbow_flexor"), "{err}");
}

#[test]
fn the_output_screen_sees_a_bad_value_in_any_nested_field() {
    let ev = sim().evaluate();
    assert!(ev.all_below(1e150));
    assert!(!ev.all_below(1e-3), "some output exceeds 1e-3");
    let mut bad = ev;
    bad.muscles[3].path.units[1][0] = f64::NAN;
    assert!(!bad.all_below(1e150));
    let mut bad = ev;
    bad.muscles[5].contact_force[1][1] = f64::INFINITY;
    assert!(!bad.all_below(1e150));
    let mut bad = ev;
    bad.muscles[0].forces.f_sde = -2e150;
    assert!(!bad.all_below(1e150));
    let mut bad = ev;
    bad.muscle_force_on_segment[1][0] = f64::NAN;
    assert!(!bad.all_below(1e150));
}
