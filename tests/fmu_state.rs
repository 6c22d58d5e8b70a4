//! FMU states and instances: reset equals a fresh instance, saved states continue bit for
//! bit, serialized states restore in another instance, corrupt buffers are refused, eight
//! instances on eight threads equal the same runs in series, and the FMU reproduces the
//! native `Simulation` exactly.

mod common;
use arm26::master::Instance;
use arm26::model::{Arm26, ArmParams};
use arm26::reference;
use arm26::simulation::Simulation;
use common::vr::*;

/// The reference flexion with a 1 ms communication step, optionally with an elbow torque
/// impulse; returns the elbow angle and the flexor force after every step.
fn flexion(i: &mut Instance, from: usize, to: usize, impulse: f64) -> Vec<[f64; 2]> {
    let stim: Vec<u32> = (0..6).map(|k| ARM26_VR_STIMULATION + k).collect();
    let out = [
        ARM26_VR_ANGLE + 1,
        ARM26_VR_MUSCLE_OUTPUTS + 2 * ARM26_VR_MUSCLE_STRIDE + ARM26_MUSCLE_F_MTU,
    ];
    let mut rows = Vec::new();
    for k in from..to {
        let t = k as f64 * 1e-3;
        i.set_real(&stim, &reference::stimulation(t)).expect("u");
        let tau = if (200..238).contains(&k) {
            impulse
        } else {
            0.0
        };
        i.set_real(&[ARM26_VR_EXTERNAL_TORQUE + 1], &[tau])
            .expect("tau");
        i.do_step(t, 1e-3).expect("step");
        let mut v = [0.0; 2];
        i.get_real(&out, &mut v).expect("get");
        rows.push(v);
    }
    rows
}

#[test]
fn reset_gives_a_run_bit_identical_to_a_fresh_instance() {
    let fmu = common::load_fmu();
    let mut a = common::ready(&fmu, "a");
    let first = flexion(&mut a, 0, 300, 5.0);
    a.reset().expect("reset");
    a.setup_experiment(None, 0.0, None).expect("setup");
    a.enter_initialization_mode().expect("enter");
    a.exit_initialization_mode().expect("exit");
    let again = flexion(&mut a, 0, 300, 5.0);
    let mut fresh = common::ready(&fmu, "fresh");
    let f = flexion(&mut fresh, 0, 300, 5.0);
    assert_eq!(first, f, "first run differs from a fresh instance");
    assert_eq!(
        again, f,
        "run after fmi2Reset differs from a fresh instance"
    );
}

#[test]
fn a_saved_state_continues_bit_for_bit() {
    let fmu = common::load_fmu();
    let mut a = common::ready(&fmu, "save");
    flexion(&mut a, 0, 150, 0.0);
    let s = a.get_state().expect("get state");
    let straight = flexion(&mut a, 150, 400, -5.0);
    a.set_state(&s).expect("set state");
    let replay = flexion(&mut a, 150, 400, -5.0);
    assert_eq!(straight, replay);
    // overwrite the same state object, then free in any order
    let s2 = a.get_state().expect("second state");
    a.free_state(s).expect("free first");
    a.free_state(s2).expect("free second");
}

#[test]
fn a_serialized_state_restores_in_another_instance() {
    let fmu = common::load_fmu();
    let mut a = common::ready(&fmu, "src");
    a.set_real(&[ARM26_VR_EXTRA_DAMPING + 1], &[0.3])
        .expect("damping");
    flexion(&mut a, 0, 250, 0.0);
    let s = a.get_state().expect("state");
    let bytes = a.serialize_state(&s).expect("serialize");
    let expected = flexion(&mut a, 250, 500, 0.0);
    // another instance, never initialized: the state carries everything
    let mut b = fmu.instantiate("dst", false, false).expect("instance");
    let t = b.deserialize_state(&bytes).expect("deserialize");
    b.set_state(&t).expect("set");
    assert_eq!(flexion(&mut b, 250, 500, 0.0), expected);
    b.free_state(t).expect("free");
    a.free_state(s).expect("free");
}

#[test]
fn corrupt_serialized_states_are_refused() {
    let fmu = common::load_fmu();
    let mut a = common::ready(&fmu, "corrupt");
    flexion(&mut a, 0, 50, 0.0);
    let s = a.get_state().expect("state");
    let good = a.serialize_state(&s).expect("serialize");
    let mut cases: Vec<(&str, Vec<u8>)> = vec![
        ("empty", Vec::new()),
        ("truncated", good[..good.len() - 9].to_vec()),
        ("extended", [good.as_slice(), &[0u8; 8]].concat()),
    ];
    let mut magic = good.clone();
    magic[0] ^= 0xff;
    cases.push(("magic", magic));
    let mut version = good.clone();
    version[8] = 99;
    cases.push(("version", version));
    let mut flipped = good.clone();
    let mid = good.len() / 2;
    flipped[mid] ^= 0x10;
    cases.push(("flipped payload byte", flipped));
    for (what, bytes) in cases {
        match a.deserialize_state(&bytes) {
            Err(arm26::master::ImportError::Call { status: 3, log, .. }) => {
                assert!(
                    log.iter().any(|m| m.text.contains("rejected")),
                    "{what}: {log:?}"
                );
            }
            Err(e) => panic!("{what}: {e}"),
            Ok(_) => panic!("{what}: a corrupt buffer was accepted"),
        }
    }
    a.free_state(s).expect("free");
}

#[test]
fn eight_instances_on_eight_threads_equal_the_serial_runs() {
    let fmu = common::load_fmu();
    let impulses: Vec<f64> = (0..8).map(|k| -4.0 + k as f64).collect();
    let serial: Vec<Vec<[f64; 2]>> = impulses
        .iter()
        .map(|&m| {
            let mut i = common::ready(&fmu, "serial");
            flexion(&mut i, 0, 500, m)
        })
        .collect();
    let handles: Vec<_> = impulses
        .iter()
        .map(|&m| {
            let fmu = fmu.clone();
            std::thread::spawn(move || {
                let mut i = common::ready(&fmu, "thread");
                flexion(&mut i, 0, 500, m)
            })
        })
        .collect();
    let parallel: Vec<Vec<[f64; 2]>> = handles
        .into_iter()
        .map(|h| h.join().expect("thread"))
        .collect();
    assert_eq!(serial, parallel);
    // the impulses really differ
    assert_ne!(serial[0], serial[7]);
}

#[test]
fn the_fmu_reproduces_the_native_simulation_exactly() {
    let fmu = common::load_fmu();
    let mut i = common::ready(&fmu, "vs-native");
    let via_fmu = flexion(&mut i, 0, 1000, 5.0);
    let model = Arm26::new(ArmParams::default()).expect("model");
    let init = reference::initial_conditions();
    let mut sim = Simulation::new(model, &init).expect("sim");
    let mut native = Vec::new();
    for k in 0..1000 {
        let t = k as f64 * 1e-3;
        for (m, u) in reference::stimulation(t).iter().enumerate() {
            sim.set_stimulation(m, *u).expect("u");
        }
        sim.set_external_torque(1, if (200..238).contains(&k) { 5.0 } else { 0.0 })
            .expect("tau");
        sim.step_to(t + 1e-3).expect("step");
        let ev = sim.evaluate();
        native.push([ev.angle[1], ev.muscles[2].forces.f_mtu]);
    }
    assert_eq!(
        via_fmu, native,
        "FMU and native Simulation must agree bit for bit"
    );
}
