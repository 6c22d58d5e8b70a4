//! Extreme inputs through the real `Arm26.fmu`: all stimulations 1, ±100 N m
//! external torque, extra inertia close to the limit that makes the total inertia zero,
//! extra damping ±10 N m s/rad, a 10 s hold, communication steps from 1e-6 s to 0.5 s.
//!
//! Every case runs in its own thread with a wall-clock deadline (`DEADLINE`: no hang), reads
//! every Real output at every communication point (never NaN or ±∞, also after a failed
//! call) and ends in one of these outcome classes, the one each test expects:
//!
//! - **Bounded**: every output finite and physically bounded at every communication point:
//!   per muscle 0 ≤ u ≤ 1, 0 ≤ γ ≤ 1, q0 ≤ q ≤ 1, 0 < l_CE ≤ 2 l_CE,opt and
//!   −0.05 F_max ≤ F_MTU ≤ 2 F_max (Hill-type eccentric forces stay below ≈ 1.8 F_max; the
//!   serial damper gives small negative forces); the elbow between 0 and π (straight to
//!   fully folded) and the shoulder, when free, within ±π; joint speeds ≤ 30 rad/s (well
//!   above human peak elbow speeds of ≈ 15–20 rad/s).
//! - **FiniteUnbounded**: every output finite, but outside those bounds. The model has no
//!   joint limits, so a large torque spins a joint through many turns; that is the model's
//!   physics, not a numerical failure.
//! - **StepError**: `fmi2DoStep` returns fmi2Error (not fmi2Fatal) with a log line that
//!   names the time and the cause, and the state before the step is kept.
//! - **InputRefused**: `fmi2SetReal` returns fmi2Error with a log line naming the cause and
//!   changes nothing: the run goes on with the previous input and stays bounded.
//!
//! The figures printed by each test (`--nocapture`) are those of the README's table.

mod common;
use arm26::master::{ImportError, Instance};
use arm26::model::{ArmParams, N_MUSCLES};
use arm26::reference;
use common::vr::*;
use common::{table, Causality, Type};
use std::f64::consts::PI;
use std::time::{Duration, Instant};

/// Wall-clock limit of one case (the slowest, damping −10, takes 2–20 s on this 2-core
/// machine, idle to loaded).
const DEADLINE: Duration = Duration::from_secs(120);
const ERROR: i32 = 3;

#[derive(Clone, Copy)]
enum Stim {
    /// The reference flexion's stimulation (src/reference.rs) at each step's start.
    Reference,
    /// One stimulation held throughout.
    Fixed([f64; N_MUSCLES]),
}

#[derive(Clone)]
struct Case {
    free_shoulder: bool,
    /// Joint inputs set once after initialization: (value reference, value).
    inputs: Vec<(u32, f64)>,
    stim: Stim,
    dt: f64,
    steps: usize,
}

impl Case {
    fn new(stim: Stim, dt: f64, steps: usize) -> Self {
        Self {
            free_shoulder: false,
            inputs: Vec::new(),
            stim,
            dt,
            steps,
        }
    }
    fn input(mut self, vr: u32, value: f64) -> Self {
        self.inputs.push((vr, value));
        self
    }
    fn free_shoulder(mut self) -> Self {
        self.free_shoulder = true;
        self
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Class {
    Bounded,
    FiniteUnbounded,
    StepError,
    InputRefused,
    NonFinite,
}

#[derive(Debug)]
struct Outcome {
    class: Class,
    /// Communication steps that succeeded and the time reached [s].
    steps: usize,
    time: f64,
    /// The refused fmi2SetReal or failed fmi2DoStep with its log.
    error: Option<String>,
    /// Outputs that were not finite (name and time), and bound violations (first few).
    nonfinite: Vec<String>,
    violations: Vec<String>,
    /// Range of the elbow angle and the largest |elbow velocity| over all points.
    elbow: (f64, f64),
    elbow_speed: f64,
    /// Largest F_MTU / F_max over all muscles and points.
    force_ratio: f64,
    /// Every output at the last communication point, by value reference.
    last: Vec<(u32, f64)>,
    wall: f64,
}

impl Outcome {
    fn out(&self, vr: u32) -> f64 {
        self.last.iter().find(|x| x.0 == vr).expect("output").1
    }

    fn elbow_turns(&self) -> f64 {
        (self.elbow.1 - self.elbow.0) / (2.0 * PI)
    }

    /// One line for the README's table.
    fn summary(&self, name: &str) -> String {
        format!(
            "{name}: {:?} after {} steps to t = {} s in {:.2} s wall; elbow {:.1}..{:.1}° ({:.1} turns), |ω| ≤ {:.3e} rad/s, F_MTU ≤ {:.2} F_max{}",
            self.class,
            self.steps,
            self.time,
            self.wall,
            self.elbow.0.to_degrees(),
            self.elbow.1.to_degrees(),
            self.elbow_turns(),
            self.elbow_speed,
            self.force_ratio,
            self.error
                .as_ref()
                .map(|e| format!("; error: {e}"))
                .unwrap_or_default()
        )
    }
}

fn output_table() -> Vec<(u32, String)> {
    table()
        .iter()
        .filter(|v| v.ty == Type::Real && v.causality == Causality::Output)
        .map(|v| (v.vr, v.name.clone()))
        .collect()
}

/// The status and the log of a failed call (panics on a non-call error).
fn failed_call(e: &ImportError) -> (i32, String) {
    match e {
        ImportError::Call { call, status, log } => (
            *status,
            format!(
                "{call}: {}",
                log.iter()
                    .map(|m| m.text.as_str())
                    .collect::<Vec<_>>()
                    .join(" | ")
            ),
        ),
        e => panic!("not an FMI call error: {e}"),
    }
}

fn muscle_vr(i: usize, field: u32) -> u32 {
    ARM26_VR_MUSCLE_OUTPUTS + i as u32 * ARM26_VR_MUSCLE_STRIDE + field
}

/// The physical bounds of the module doc; violations as text.
fn check_bounds(
    p: &ArmParams,
    free_shoulder: bool,
    get: impl Fn(u32) -> f64,
    out: &mut Vec<String>,
) {
    let mut check = |what: String, v: f64, lo: f64, hi: f64| {
        if !(lo..=hi).contains(&v) && out.len() < 8 {
            out.push(format!("{what} = {v:e} outside [{lo:e}, {hi:e}]"));
        }
    };
    for (i, m) in p.muscles.iter().enumerate() {
        let (mtu, act) = (&m.mtu, &m.activation);
        check(
            format!("muscle {i} u"),
            get(muscle_vr(i, ARM26_MUSCLE_U_SEEN)),
            0.0,
            1.0,
        );
        check(
            format!("muscle {i} γ"),
            get(muscle_vr(i, ARM26_MUSCLE_GAMMA)),
            0.0,
            1.0,
        );
        check(
            format!("muscle {i} q"),
            get(muscle_vr(i, ARM26_MUSCLE_ACTIVATION)),
            act.q0,
            1.0,
        );
        check(
            format!("muscle {i} l_CE"),
            get(muscle_vr(i, ARM26_MUSCLE_L_CE)),
            f64::MIN_POSITIVE,
            2.0 * mtu.l_ce_opt,
        );
        check(
            format!("muscle {i} F_MTU"),
            get(muscle_vr(i, ARM26_MUSCLE_F_MTU)),
            -0.05 * mtu.f_max,
            2.0 * mtu.f_max,
        );
    }
    let e = ARM26_JOINT_ELBOW;
    check("elbow angle".into(), get(ARM26_VR_ANGLE + e), 0.0, PI);
    check(
        "elbow velocity".into(),
        get(ARM26_VR_VELOCITY + e),
        -30.0,
        30.0,
    );
    if free_shoulder {
        let s = ARM26_JOINT_SHOULDER;
        check("shoulder angle".into(), get(ARM26_VR_ANGLE + s), -PI, PI);
        check(
            "shoulder velocity".into(),
            get(ARM26_VR_VELOCITY + s),
            -30.0,
            30.0,
        );
    }
}

fn run_case(case: Case) -> Outcome {
    let p = ArmParams::default();
    let fmu = common::load_fmu();
    let mut i: Instance = fmu.instantiate("extreme", false, false).expect("instance");
    if case.free_shoulder {
        i.set_boolean(&[ARM26_VR_SHOULDER_LOCKED], &[false])
            .expect("unlock the shoulder");
    }
    i.setup_experiment(None, 0.0, None).expect("setup");
    i.enter_initialization_mode().expect("enter");
    i.exit_initialization_mode().expect("exit");
    let outs = output_table();
    let vrs: Vec<u32> = outs.iter().map(|o| o.0).collect();
    let stim: Vec<u32> = (0..N_MUSCLES as u32)
        .map(|k| ARM26_VR_STIMULATION + k)
        .collect();
    let mut o = Outcome {
        class: Class::Bounded,
        steps: 0,
        time: 0.0,
        error: None,
        nonfinite: Vec::new(),
        violations: Vec::new(),
        elbow: (f64::INFINITY, f64::NEG_INFINITY),
        elbow_speed: 0.0,
        force_ratio: 0.0,
        last: Vec::new(),
        wall: 0.0,
    };
    let start = Instant::now();
    let mut refused = false;
    for (vr, v) in &case.inputs {
        if let Err(e) = i.set_real(&[*vr], &[*v]) {
            let (status, log) = failed_call(&e);
            assert_eq!(status, ERROR, "a refused input is fmi2Error: {log}");
            o.error = Some(log);
            refused = true;
        }
    }
    let mut values = vec![0.0; vrs.len()];
    let record = |o: &mut Outcome, values: &[f64], t: f64| {
        for (n, v) in values.iter().enumerate() {
            if !v.is_finite() && o.nonfinite.len() < 8 {
                o.nonfinite.push(format!("{} = {v} at t = {t}", outs[n].1));
            }
        }
        let get = |vr: u32| values[vrs.iter().position(|&x| x == vr).expect("vr")];
        check_bounds(&p, case.free_shoulder, get, &mut o.violations);
        let a = get(ARM26_VR_ANGLE + ARM26_JOINT_ELBOW);
        o.elbow = (o.elbow.0.min(a), o.elbow.1.max(a));
        o.elbow_speed = o
            .elbow_speed
            .max(get(ARM26_VR_VELOCITY + ARM26_JOINT_ELBOW).abs());
        for (m, mp) in p.muscles.iter().enumerate() {
            o.force_ratio = o
                .force_ratio
                .max(get(muscle_vr(m, ARM26_MUSCLE_F_MTU)) / mp.mtu.f_max);
        }
    };
    i.get_real(&vrs, &mut values).expect("get");
    record(&mut o, &values, 0.0);
    let mut step_failed = false;
    for k in 0..case.steps {
        let t = k as f64 * case.dt;
        let u = match case.stim {
            Stim::Reference => reference::stimulation(t),
            Stim::Fixed(u) => u,
        };
        i.set_real(&stim, &u).expect("stimulation");
        // the outputs with the new inputs, before the step (what a failed step must keep)
        let mut before = vec![0.0; vrs.len()];
        i.get_real(&vrs, &mut before).expect("get before the step");
        let r = i.do_step(t, case.dt);
        i.get_real(&vrs, &mut values).expect("get after the step");
        if let Err(e) = r {
            let (status, log) = failed_call(&e);
            assert_eq!(
                status, ERROR,
                "a failed step is fmi2Error, not fmi2Fatal: {log}"
            );
            // the state before the step is kept, bit for bit
            let kept = before
                .iter()
                .zip(&values)
                .all(|(a, b)| a.to_bits() == b.to_bits());
            assert!(
                kept,
                "the outputs changed across the failed step at t = {t}"
            );
            o.error = Some(log);
            step_failed = true;
            break;
        }
        o.steps += 1;
        o.time = t + case.dt;
        let t_end = o.time;
        record(&mut o, &values, t_end);
    }
    o.last = vrs.iter().copied().zip(values.iter().copied()).collect();
    o.wall = start.elapsed().as_secs_f64();
    o.class = if !o.nonfinite.is_empty() {
        Class::NonFinite
    } else if step_failed {
        Class::StepError
    } else if refused {
        Class::InputRefused
    } else if o.violations.is_empty() {
        Class::Bounded
    } else {
        Class::FiniteUnbounded
    };
    o
}

/// Runs a case in a thread with a deadline and checks its class.
#[track_caller]
fn expect(name: &str, case: Case, class: Class) -> Outcome {
    let (tx, rx) = std::sync::mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(std::panic::catch_unwind(|| run_case(case)));
    });
    let o = match rx.recv_timeout(DEADLINE) {
        Ok(Ok(o)) => o,
        Ok(Err(panic)) => std::panic::resume_unwind(panic),
        Err(_) => panic!("{name}: no outcome after {DEADLINE:?}: a hang"),
    };
    eprintln!("{}", o.summary(name));
    assert!(
        o.nonfinite.is_empty(),
        "{name}: non-finite outputs {:?}",
        o.nonfinite
    );
    assert_eq!(
        o.class, class,
        "{name}: expected {class:?}, got {:?}; bound violations {:?}; error {:?}",
        o.class, o.violations, o.error
    );
    if class == Class::Bounded || class == Class::InputRefused {
        assert!(o.violations.is_empty(), "{name}: {:?}", o.violations);
    }
    if matches!(class, Class::StepError | Class::InputRefused) {
        assert!(
            o.error.as_deref().is_some_and(|e| !e.is_empty()),
            "{name}: no log line"
        );
    }
    o
}

const ELBOW: u32 = ARM26_JOINT_ELBOW;
const SHOULDER: u32 = ARM26_JOINT_SHOULDER;

/// Forearm inertia about the elbow I₂ + m₂ l₂² [kg m²]: extra_inertia = −this makes the
/// total zero (with the shoulder locked).
fn forearm_inertia() -> f64 {
    let f = ArmParams::default().skeleton.forearm;
    f.inertia + f.mass * f.com * f.com
}

/// The upper-arm extra inertia at which det M reaches zero (elbow straight), shoulder free:
/// b²/M₂₂ − (I₁ + m₁ l₁² + m₂ L₁²), b = m₂ L₁ l₂ [kg m²].
fn upper_arm_limit() -> f64 {
    let sk = ArmParams::default().skeleton;
    let (u, f) = (sk.upper_arm, sk.forearm);
    let b = f.mass * u.length * f.com;
    b * b / forearm_inertia() - (u.inertia + u.mass * u.com * u.com + f.mass * u.length * u.length)
}

// ---------------------------------------------------------------------------------------
// All stimulations 1

/// Expectation: bounded. Full co-contraction for 2 s: γ → 1, q → ≈ 0.97–0.99, the elbow
/// settles where the flexors' and extensors' torques balance (≈ 92°), forces ≤ F_max.
#[test]
fn all_stimulations_one_stay_bounded() {
    let o = expect(
        "all u = 1, 2 s, 1 ms",
        Case::new(Stim::Fixed([1.0; N_MUSCLES]), 1e-3, 2000),
        Class::Bounded,
    );
    for m in 0..N_MUSCLES {
        assert!(o.out(muscle_vr(m, ARM26_MUSCLE_GAMMA)) > 0.999, "γ → 1");
    }
    assert!(o.out(ARM26_VR_VELOCITY + ELBOW).abs() < 1e-2, "settled");
}

/// Expectation: bounded, also with both joints free.
#[test]
fn all_stimulations_one_with_the_shoulder_free_stay_bounded() {
    expect(
        "all u = 1, shoulder free, 2 s, 1 ms",
        Case::new(Stim::Fixed([1.0; N_MUSCLES]), 1e-3, 2000).free_shoulder(),
        Class::Bounded,
    );
}

// ---------------------------------------------------------------------------------------
// ±100 N m external torque

/// Expectation: finite but unbounded motion. 100 N m against muscles of a few N m spins the
/// elbow through ≈ 60 turns in 1 s (no joint limits in the model); every output stays
/// finite, the serial dampers' forces reach ≈ 10 F_max.
#[test]
fn plus_100_nm_on_the_elbow_spins_it_finitely() {
    let o = expect(
        "+100 N m elbow, reference u, 1 s, 1 ms",
        Case::new(Stim::Reference, 1e-3, 1000).input(ARM26_VR_EXTERNAL_TORQUE + ELBOW, 100.0),
        Class::FiniteUnbounded,
    );
    assert!(o.elbow_turns() > 10.0, "{} turns", o.elbow_turns());
}

/// Expectation: as for +100 N m, the other way.
#[test]
fn minus_100_nm_on_the_elbow_spins_it_finitely() {
    let o = expect(
        "-100 N m elbow, reference u, 1 s, 1 ms",
        Case::new(Stim::Reference, 1e-3, 1000).input(ARM26_VR_EXTERNAL_TORQUE + ELBOW, -100.0),
        Class::FiniteUnbounded,
    );
    assert!(o.elbow_turns() > 10.0, "{} turns", o.elbow_turns());
    assert!(o.out(ARM26_VR_ANGLE + ELBOW) < 0.0, "spun backwards");
}

/// Expectation: finite but unbounded, with both joints free and ±100 N m on each.
#[test]
fn plus_and_minus_100_nm_on_both_free_joints_stay_finite() {
    for tau in [100.0, -100.0] {
        expect(
            &format!("{tau:+} N m on shoulder and elbow, shoulder free, 1 s, 1 ms"),
            Case::new(Stim::Reference, 1e-3, 1000)
                .free_shoulder()
                .input(ARM26_VR_EXTERNAL_TORQUE + SHOULDER, tau)
                .input(ARM26_VR_EXTERNAL_TORQUE + ELBOW, tau),
            Class::FiniteUnbounded,
        );
    }
}

// ---------------------------------------------------------------------------------------
// Inertia close to the limit that makes the total inertia zero

/// Expectation: bounded down to a total forearm inertia of 1e-6 of the nominal 0.0779
/// kg m²: the muscles' serial dampers carry the forearm, and the movement hardly changes
/// (within 0.5° of the 1e-3 run at 1 s).
#[test]
fn forearm_inertia_down_to_a_millionth_stays_bounded() {
    let i2 = forearm_inertia();
    let a = expect(
        "forearm inertia x 1e-3, reference flexion",
        Case::new(Stim::Reference, 1e-3, 1000)
            .input(ARM26_VR_EXTRA_INERTIA + ELBOW, -(1.0 - 1e-3) * i2),
        Class::Bounded,
    );
    let b = expect(
        "forearm inertia x 1e-6, reference flexion",
        Case::new(Stim::Reference, 1e-3, 1000)
            .input(ARM26_VR_EXTRA_INERTIA + ELBOW, -(1.0 - 1e-6) * i2),
        Class::Bounded,
    );
    let (ta, tb) = (a.out(ARM26_VR_ANGLE + ELBOW), b.out(ARM26_VR_ANGLE + ELBOW));
    assert!((ta - tb).abs() < 0.5f64.to_radians(), "{ta} vs {tb}");
}

/// Expectation: a clean step error. At 1e-12 of the nominal inertia the dynamics are too
/// stiff for the step budget of one call: fmi2Error naming the time and the cause.
#[test]
fn forearm_inertia_at_a_trillionth_fails_cleanly() {
    let o = expect(
        "forearm inertia x 1e-12, reference flexion",
        Case::new(Stim::Reference, 1e-3, 1000).input(
            ARM26_VR_EXTRA_INERTIA + ELBOW,
            -(1.0 - 1e-12) * forearm_inertia(),
        ),
        Class::StepError,
    );
    let e = o.error.unwrap();
    assert!(e.contains("integration failed at t = "), "{e}");
}

/// Expectation: refused. Total inertia zero or negative is refused by fmi2SetReal with a
/// log line naming the input; the run goes on with the nominal inertia.
#[test]
fn forearm_inertia_at_or_past_zero_is_refused() {
    for factor in [1.0, 1.5] {
        let o = expect(
            &format!("forearm extra inertia = -{factor} x nominal"),
            Case::new(Stim::Reference, 1e-3, 100)
                .input(ARM26_VR_EXTRA_INERTIA + ELBOW, -factor * forearm_inertia()),
            Class::InputRefused,
        );
        let e = o.error.unwrap();
        assert!(
            e.contains("elbow.extra_inertia") && e.contains("total inertia must stay positive"),
            "{e}"
        );
    }
}

/// Expectation: bounded at 0.1 % above the upper arm's limit (shoulder free), refused at
/// 0.01 % beyond it.
#[test]
fn upper_arm_inertia_near_its_limit_is_bounded_and_past_it_refused() {
    let lim = upper_arm_limit();
    expect(
        "upper-arm inertia 0.1 % inside its limit, shoulder free",
        Case::new(Stim::Reference, 1e-3, 1000)
            .free_shoulder()
            .input(ARM26_VR_EXTRA_INERTIA + SHOULDER, 0.999 * lim),
        Class::Bounded,
    );
    let o = expect(
        "upper-arm inertia 0.01 % past its limit, shoulder free",
        Case::new(Stim::Reference, 1e-3, 100)
            .free_shoulder()
            .input(ARM26_VR_EXTRA_INERTIA + SHOULDER, 1.0001 * lim),
        Class::InputRefused,
    );
    assert!(o.error.unwrap().contains("shoulder.extra_inertia"));
}

// ---------------------------------------------------------------------------------------
// Damping ±10 N m s/rad

/// Expectation: bounded, a slower flexion (≈ 75° at 1 s instead of 89°).
#[test]
fn damping_plus_10_stays_bounded() {
    let o = expect(
        "+10 N m s/rad elbow, reference flexion",
        Case::new(Stim::Reference, 1e-3, 1000).input(ARM26_VR_EXTRA_DAMPING + ELBOW, 10.0),
        Class::Bounded,
    );
    assert!(o.elbow.1 < 85f64.to_radians(), "slowed down");
}

/// Expectation: a clean step error. −10 N m s/rad grows any motion by e^(t · 10/0.078 s⁻¹);
/// the elbow runs away until the first step that ends beyond the joint-speed bound of
/// 1000 rad/s (`MAX_JOINT_SPEED`), within the first second: fmi2Error naming the time,
/// the quantity and its value. (Before the bound, the run went on with fmi2OK to 2.1e6
/// rad/s until a call exhausted its step budget.)
#[test]
fn damping_minus_10_fails_cleanly() {
    let o = expect(
        "-10 N m s/rad elbow, reference flexion, up to 5 s",
        Case::new(Stim::Reference, 1e-3, 5000).input(ARM26_VR_EXTRA_DAMPING + ELBOW, -10.0),
        Class::StepError,
    );
    assert!(o.time < 1.0, "failed at {}", o.time);
    let e = o.error.unwrap();
    assert!(
        e.contains("elbow.velocity = ") && e.contains("beyond the bound ±1e3 rad/s"),
        "{e}"
    );
}

/// Expectation: a clean step error in bounded wall time. A total forearm inertia of 1e-6
/// of nominal with ±100 N m used to spin the elbow to about 1e6 rad/s with fmi2OK, each
/// call inside its step budget, about a minute of wall time per simulated second; now the
/// first step beyond 1000 rad/s fails.
#[test]
fn near_zero_forearm_inertia_with_100_nm_fails_quickly() {
    for tau in [100.0, -100.0] {
        let started = Instant::now();
        let o = expect(
            &format!("forearm inertia x 1e-6, {tau:+} N m elbow, up to 1 s"),
            Case::new(Stim::Reference, 1e-3, 1000)
                .input(
                    ARM26_VR_EXTRA_INERTIA + ELBOW,
                    -(1.0 - 1e-6) * forearm_inertia(),
                )
                .input(ARM26_VR_EXTERNAL_TORQUE + ELBOW, tau),
            Class::StepError,
        );
        let e = o.error.unwrap();
        assert!(e.contains("beyond the bound"), "{e}");
        assert!(o.time < 0.01, "failed at {}", o.time);
        let wall = started.elapsed();
        assert!(wall < Duration::from_secs(10), "{wall:?}");
    }
}

/// Expectation: refused. Joint inputs outside their declared range (external torque
/// ±1000 N m, extra damping ±100 N m s/rad, extra inertia ±10 kg m²) are refused by
/// fmi2SetReal with a log line naming the variable, the value and the range; the run goes
/// on bounded with the previous value.
#[test]
fn joint_inputs_beyond_their_declared_range_are_refused() {
    for (vr, v, name) in [
        (
            ARM26_VR_EXTERNAL_TORQUE + ELBOW,
            1e200,
            "elbow.external_torque",
        ),
        (
            ARM26_VR_EXTERNAL_TORQUE + ELBOW,
            -1001.0,
            "elbow.external_torque",
        ),
        (ARM26_VR_EXTRA_DAMPING + ELBOW, -1e6, "elbow.extra_damping"),
        (ARM26_VR_EXTRA_INERTIA + ELBOW, 11.0, "elbow.extra_inertia"),
    ] {
        let o = expect(
            &format!("{name} = {v:e}"),
            Case::new(Stim::Reference, 1e-3, 100).input(vr, v),
            Class::InputRefused,
        );
        let e = o.error.unwrap();
        assert!(e.contains(name) && e.contains("declared range"), "{e}");
    }
}

// ---------------------------------------------------------------------------------------
// A 10 s hold

/// Expectation: bounded, and still. The reference flexion, then its final stimulation held
/// to 10 s (10 000 steps of 1 ms): the elbow settles at 90° (the hold stimulation balances
/// it there) and stays.
#[test]
fn the_flexion_then_a_10_s_hold_settles_and_stays() {
    let o = expect(
        "reference flexion + hold to 10 s, 1 ms",
        Case::new(Stim::Reference, 1e-3, 10_000),
        Class::Bounded,
    );
    let a = o.out(ARM26_VR_ANGLE + ELBOW);
    assert!(
        (a.to_degrees() - 90.0).abs() < 0.1,
        "elbow at {}°",
        a.to_degrees()
    );
    assert!(o.out(ARM26_VR_VELOCITY + ELBOW).abs() < 1e-6);
}

/// Expectation: bounded, one fmi2DoStep of 10 s at the 60° hold: nothing moves.
#[test]
fn a_single_10_s_step_at_the_hold_stays_put() {
    let o = expect(
        "hold at 60°, one 10 s step",
        Case::new(Stim::Fixed(reference::PHASES[0]), 10.0, 1),
        Class::Bounded,
    );
    let a = o.out(ARM26_VR_ANGLE + ELBOW);
    assert!(
        (a - reference::initial_angles()[1]).abs() < 1e-6,
        "moved to {a}"
    );
}

// ---------------------------------------------------------------------------------------
// Communication steps from 1e-6 s to 0.5 s

/// Expectation: bounded, and the same motion as 1 ms steps. 5000 steps of 1 µs with the
/// acceleration phase's stimulation from rest, against 5 steps of 1 ms.
#[test]
fn microsecond_steps_agree_with_millisecond_steps() {
    let accelerate = Stim::Fixed(reference::PHASES[1]);
    let fine = expect(
        "5000 steps of 1e-6 s",
        Case::new(accelerate, 1e-6, 5000),
        Class::Bounded,
    );
    let coarse = expect(
        "5 steps of 1e-3 s",
        Case::new(accelerate, 1e-3, 5),
        Class::Bounded,
    );
    assert!((fine.time - 5e-3).abs() < 1e-12, "{}", fine.time);
    for vr in [ARM26_VR_ANGLE + ELBOW, muscle_vr(2, ARM26_MUSCLE_GAMMA)] {
        let (f, c) = (fine.out(vr), coarse.out(vr));
        assert!(
            (f - c).abs() <= 1e-9 + 1e-6 * c.abs(),
            "vr {vr}: {f} vs {c}"
        );
    }
}

/// Expectation: bounded; the reference flexion with 1 ms steps.
#[test]
fn millisecond_steps_are_bounded() {
    expect(
        "reference flexion, 1e-3 s",
        Case::new(Stim::Reference, 1e-3, 1000),
        Class::Bounded,
    );
}

/// Expectation: bounded, and at 1 s within 1e-5 rad of the 1 ms run: the stimulation
/// switches at multiples of 0.1 s, so both see the same input; only the integrator's
/// error differs.
#[test]
fn tenth_of_a_second_steps_agree_with_millisecond_steps() {
    let coarse = expect(
        "reference flexion, 0.1 s",
        Case::new(Stim::Reference, 0.1, 10),
        Class::Bounded,
    );
    let fine = expect(
        "reference flexion, 1e-3 s",
        Case::new(Stim::Reference, 1e-3, 1000),
        Class::Bounded,
    );
    let (c, f) = (
        coarse.out(ARM26_VR_ANGLE + ELBOW),
        fine.out(ARM26_VR_ANGLE + ELBOW),
    );
    assert!((c - f).abs() < 1e-5, "{c} vs {f}");
}

/// Expectation: bounded; two steps of 0.5 s (the stimulation sampled at 0 and 0.5 s, so a
/// different, smaller movement).
#[test]
fn half_second_steps_are_bounded() {
    let o = expect(
        "reference u sampled at 0.5 s steps",
        Case::new(Stim::Reference, 0.5, 2),
        Class::Bounded,
    );
    assert!((o.time - 1.0).abs() < 1e-12);
}
