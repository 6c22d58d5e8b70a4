//! Plant benchmarks: one right-hand-side evaluation, and the 1 s reference flexion at the
//! default tolerance (switching only at the phase boundaries, and with a 1 ms input hold).
//! Target: the 1 s movement in ≤ 0.5 ms median on one core (≥ 2000× real time).
//!
//! Run: `cargo bench --bench plant`. The RHS count is printed with the figures; the time
//! is mostly right-hand sides (a profile: path solves, MTU force balances, skeleton),
//! the integrator's own arithmetic about a tenth with the third-order pair's shorter steps.

use arm26::model::{state, Arm26, ArmParams, Inputs};
use arm26::reference;
use arm26::simulation::Simulation;
use criterion::{black_box, criterion_group, criterion_main, Criterion};

fn start() -> Simulation {
    let model = Arm26::new(ArmParams::default()).expect("model");
    let init = reference::initial_conditions();
    Simulation::new(model, &init).expect("sim")
}

/// The reference flexion with input switches at the phase boundaries only.
fn flexion(sim: &mut Simulation) {
    reference::run_by_phase(sim).expect("reference flexion");
}

/// The reference flexion with a 1 ms communication step (inputs re-set every step).
fn flexion_1ms(sim: &mut Simulation) {
    for k in 0..1000 {
        let u = reference::stimulation(k as f64 * 1e-3);
        for (i, v) in u.iter().enumerate() {
            let _ = sim.set_stimulation(i, *v);
        }
        sim.step_to((k + 1) as f64 * 1e-3).expect("step");
    }
}

fn benches(c: &mut Criterion) {
    let sim = start();
    let model = sim.model().clone();
    let x = *sim.state();
    let u = Inputs {
        stimulation: reference::PHASES[1],
        ..Default::default()
    };
    let mut dx = [0.0; state::N];
    c.bench_function("rhs", |b| {
        b.iter(|| model.derivatives(black_box(&x), black_box(&u), &mut dx))
    });

    let mut probe = start();
    flexion(&mut probe);
    let mut probe_1ms = start();
    flexion_1ms(&mut probe_1ms);
    println!(
        "reference flexion: {} RHS, {} steps ({} rejected); with 1 ms hold: {} RHS, {} steps",
        probe.stats().rhs,
        probe.stats().steps,
        probe.stats().rejected,
        probe_1ms.stats().rhs,
        probe_1ms.stats().steps
    );
    // a quick median outside criterion, to put the time per RHS next to the count
    let mut times: Vec<f64> = (0..101)
        .map(|_| {
            let t0 = std::time::Instant::now();
            let mut s = sim.clone();
            flexion(&mut s);
            black_box(s.elbow_angle());
            t0.elapsed().as_secs_f64()
        })
        .collect();
    times.sort_by(f64::total_cmp);
    let median = times[times.len() / 2];
    println!(
        "reference flexion: median of 101 runs {:.3} ms = {:.0}x real time, {:.3} us per RHS \
         (target <= 0.5 ms)",
        median * 1e3,
        reference::DURATION / median,
        median * 1e6 / probe.stats().rhs as f64
    );
    c.bench_function("reference_flexion_1s", |b| {
        b.iter(|| {
            let mut s = sim.clone();
            flexion(&mut s);
            black_box(s.elbow_angle())
        })
    });
    c.bench_function("reference_flexion_1s_1ms_hold", |b| {
        b.iter(|| {
            let mut s = sim.clone();
            flexion_1ms(&mut s);
            black_box(s.elbow_angle())
        })
    });
}

criterion_group!(plant, benches);
criterion_main!(plant);
