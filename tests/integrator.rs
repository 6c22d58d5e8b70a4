//! Integrator accuracy and robustness on the reference flexion and the stiff corners.

use arm26::model::{Arm26, ArmParams, N_MUSCLES};
use arm26::reference;
use arm26::simulation::Simulation;
use arm26::solver::{Control, Method};

fn start(params: ArmParams, control: Control) -> Simulation {
    let model = Arm26::new(params).expect("valid parameters");
    let init = reference::initial_conditions();
    let mut sim = Simulation::new(model, &init).expect("initial state");
    sim.set_control(control).expect("control");
    sim
}

/// Runs the reference schedule on a grid of `dt` [s]; returns the elbow angle at each point.
fn run(sim: &mut Simulation, dt: f64, schedule: impl Fn(f64) -> [f64; N_MUSCLES]) -> Vec<f64> {
    let n = (reference::DURATION / dt).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    out.push(sim.elbow_angle());
    for k in 0..n {
        let t = k as f64 * dt;
        let u = schedule(t);
        for (i, v) in u.iter().enumerate() {
            sim.set_stimulation(i, *v).expect("stimulation");
        }
        sim.step_to((k + 1) as f64 * dt).expect("step");
        out.push(sim.elbow_angle());
    }
    out
}

/// The default control 1e5 times tighter.
fn tight() -> Control {
    let d = Control::default();
    Control {
        rtol: d.rtol * 1e-5,
        atol: d.atol * 1e-5,
        ..d
    }
}

#[test]
fn reference_flexion_within_1e_5_rad_of_a_1e5_times_tighter_run() {
    let mut coarse = start(ArmParams::default(), Control::default());
    let mut fine = start(ArmParams::default(), tight());
    let a = run(&mut coarse, 0.01, reference::stimulation);
    let b = run(&mut fine, 0.01, reference::stimulation);
    let worst = a
        .iter()
        .zip(&b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    let moved = (b[b.len() - 1] - b[0]).to_degrees();
    eprintln!(
        "worst elbow error {worst:e} rad; moved {moved:.2}°; stats {:?}",
        coarse.stats()
    );
    assert!(worst <= 1e-5, "elbow angle error {worst:e} rad");
    assert!(
        (20.0..45.0).contains(&moved),
        "the reference flexion moves about 30°, got {moved}°"
    );
    assert_eq!(
        coarse.stats().fallbacks,
        0,
        "the reference movement is not stiff"
    );
}

/// The reference flexion in one call per phase (the benchmark's setting): the explicit
/// pair, held at its stability boundary through the stiff part, must not hand that part to
/// the Rosenbrock fallback, which costs about ten times as much there; and it stays as
/// accurate as on the 10 ms grid.
#[test]
fn the_reference_flexion_in_one_call_per_phase_needs_no_fallback() {
    let phases = |sim: &mut Simulation| {
        reference::run_by_phase(sim).expect("reference flexion");
        sim.elbow_angle()
    };
    let mut coarse = start(ArmParams::default(), Control::default());
    let mut fine = start(ArmParams::default(), tight());
    let (a, b) = (phases(&mut coarse), phases(&mut fine));
    eprintln!(
        "one call per phase: elbow error {:e} rad, {:?}",
        (a - b).abs(),
        coarse.stats()
    );
    assert_eq!(coarse.stats().fallbacks, 0, "{:?}", coarse.stats());
    assert!((a - b).abs() <= 1e-5, "elbow error {:e} rad", (a - b).abs());
    // the explicit pair's cost: well under two thousand evaluations for the second
    assert!(coarse.stats().rhs < 2000, "{:?}", coarse.stats());
}

#[test]
fn the_schedule_holds_its_start_and_end_postures() {
    let model = Arm26::new(ArmParams::default()).expect("model");
    let d = std::f64::consts::PI / 180.0;
    for (phase, angle) in [(0, 60.0), (2, 90.0), (3, 90.0)] {
        let tau = model
            .static_torque([30.0 * d, angle * d], reference::PHASES[phase])
            .expect("torque");
        assert!(
            tau[1].abs() < 1e-6,
            "phase {phase} at {angle}°: net elbow torque {} N m",
            tau[1]
        );
    }
}

/// A corner: compare the default-tolerance run against a tight one, for each method.
fn corner(
    name: &str,
    params: ArmParams,
    schedule: impl Fn(f64) -> [f64; N_MUSCLES] + Copy,
    torque: Option<(f64, f64, f64)>,
) {
    for method in [Method::Auto, Method::Implicit] {
        let ctl = Control {
            method,
            ..Control::default()
        };
        let mut a = start(params, ctl);
        let mut b = start(params, tight());
        let dt = 0.0125 / 4.0;
        let n = (reference::DURATION / dt).round() as usize;
        let mut worst: f64 = 0.0;
        for k in 0..n {
            let t = k as f64 * dt;
            for sim in [&mut a, &mut b] {
                let u = schedule(t);
                for (i, v) in u.iter().enumerate() {
                    sim.set_stimulation(i, *v).expect("stimulation");
                }
                let tau = match torque {
                    Some((t0, t1, m)) if t >= t0 - 1e-12 && t < t1 - 1e-12 => m,
                    _ => 0.0,
                };
                sim.set_external_torque(1, tau).expect("torque");
                sim.step_to((k + 1) as f64 * dt)
                    .unwrap_or_else(|e| panic!("{name} {method:?}: {e}"));
            }
            worst = worst.max((a.elbow_angle() - b.elbow_angle()).abs());
            assert!(a.state().iter().all(|v| v.is_finite()));
        }
        eprintln!("{name} {method:?}: worst {worst:e} rad, {:?}", a.stats());
        let bound = 1e-5;
        assert!(
            worst <= bound,
            "{name} {method:?}: elbow error {worst:e} rad"
        );
    }
}

#[test]
fn full_co_contraction_is_integrated_accurately() {
    corner(
        "co-contraction",
        ArmParams::default(),
        |t| {
            if t < 0.1 {
                reference::PHASES[0]
            } else {
                [1.0; 6]
            }
        },
        None,
    );
}

#[test]
fn torque_impulses_are_integrated_accurately() {
    // ±5 N m for 37.5 ms, as in Kalveram 2005 (paper §2.3.2), on the reference flexion
    corner(
        "impulse +5",
        ArmParams::default(),
        reference::stimulation,
        Some((0.2, 0.2375, 5.0)),
    );
    corner(
        "impulse -5",
        ArmParams::default(),
        reference::stimulation,
        Some((0.2, 0.2375, -5.0)),
    );
}

#[test]
fn a_slack_tendon_is_integrated_accurately() {
    // the extensor goes slack when the elbow is flexed hard with the extensors off
    let mut p = ArmParams::default();
    p.muscles[3].mtu.l_see0 = 0.25; // long tendon: slack over the whole movement
    let sched = |t: f64| {
        if t < 0.1 {
            reference::PHASES[0]
        } else {
            [0.05, 0.05, 0.5, 0.0, 0.5, 0.0]
        }
    };
    corner("slack tendon", p, sched, None);
}
