//! The 1 s reference flexion through `Arm26.fmu` loaded in-process (the project's importer,
//! 1 ms communication steps: set six stimulations, fmi2DoStep, get the elbow angle) against
//! the native `Simulation` with the same 1 ms input hold, in one run.
//! Target: FMU ≤ 1.5× native. The native loop is measured twice: reading the
//! output through `evaluate()` each step (what fmi2GetReal of any output costs) and reading
//! the elbow angle straight from the state.

mod support;

#[path = "../crates/arm26-fmu/src/vr.rs"]
#[allow(dead_code)]
mod vr;
use arm26::model::{Arm26, ArmParams};
use arm26::reference;
use arm26::simulation::Simulation;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use vr::*;

fn benches(c: &mut Criterion) {
    let fmu = arm26::master::Fmu::load(support::package("bench")).unwrap_or_else(|e| panic!("{e}"));
    let stim: Vec<u32> = (0..6).map(|k| ARM26_VR_STIMULATION + k).collect();
    let elbow = [ARM26_VR_ANGLE + 1];
    let schedule: Vec<[f64; 6]> = (0..1000)
        .map(|k| reference::stimulation(k as f64 * 1e-3))
        .collect();
    let mut group = c.benchmark_group("reference_flexion_1ms_steps");
    group.bench_function("fmu_in_process", |b| {
        b.iter(|| {
            let mut i = fmu.instantiate("bench", false, false).expect("instance");
            i.setup_experiment(None, 0.0, Some(1.0)).expect("setup");
            i.enter_initialization_mode().expect("enter");
            i.exit_initialization_mode().expect("exit");
            let mut out = [0.0];
            for (k, u) in schedule.iter().enumerate() {
                i.set_real(&stim, u).expect("u");
                i.do_step(k as f64 * 1e-3, 1e-3).expect("step");
                i.get_real(&elbow, &mut out).expect("get");
            }
            black_box(out[0])
        })
    });
    for (label, with_outputs) in [("native_with_outputs", true), ("native_state_only", false)] {
        group.bench_function(label, |b| {
            b.iter(|| {
                let model = Arm26::new(ArmParams::default()).expect("model");
                let init = reference::initial_conditions();
                let mut sim = Simulation::new(model, &init).expect("sim");
                let mut angle = 0.0;
                for (k, u) in schedule.iter().enumerate() {
                    for (m, v) in u.iter().enumerate() {
                        let _ = sim.set_stimulation(m, *v);
                    }
                    sim.step_to((k + 1) as f64 * 1e-3).expect("step");
                    // like fmi2GetReal: the outputs derived from the state, or the state alone
                    angle = if with_outputs {
                        sim.evaluate().angle[1]
                    } else {
                        sim.elbow_angle()
                    };
                }
                black_box(angle)
            })
        });
    }
    group.finish();
}

criterion_group!(fmu_bench, benches);
criterion_main!(fmu_bench);
