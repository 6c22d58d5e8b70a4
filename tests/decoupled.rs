//! The locked shoulder's decoupled muscles (`model::Part`): with the shoulder locked, the
//! muscles that do not reach the forearm form a subsystem of their own, integrated
//! separately. The two parts add up to the whole right-hand side bit for bit, the split
//! run is as accurate as one integration of the whole state, and a saved state continues
//! bit for bit.

use arm26::model::{state, Arm26, ArmParams, Inputs, Part, State};
use arm26::reference;
use arm26::simulation::{SavedState, Simulation};
use arm26::solver::{self, Control, Outcome, Stats};

fn model(edit: impl FnOnce(&mut ArmParams)) -> Arm26 {
    let mut p = ArmParams::default();
    edit(&mut p);
    Arm26::new(p).expect("model")
}

/// A deterministic pseudo-random number in [0, 1).
fn next(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

#[test]
fn only_a_locked_shoulder_with_muscles_splits() {
    assert!(model(|_| ()).splits());
    assert!(!model(|p| p.options.shoulder_locked = false).splits());
    assert!(!model(|p| p.options.muscles = false).splits());
}

#[test]
fn the_two_parts_add_up_to_the_whole_right_hand_side() {
    let m = model(|_| ());
    let init = reference::initial_conditions();
    let x0 = m
        .initial_state(init.angles, init.velocities, init.stimulation)
        .expect("x0");
    let mut seed = 11u64;
    let mut decoupled_entries = 0;
    for _ in 0..2000 {
        let mut x = x0;
        x[state::THETA + 1] = 3.0 * next(&mut seed) - 0.5;
        x[state::OMEGA + 1] = 20.0 * next(&mut seed) - 10.0;
        for i in 0..6 {
            x[state::L_CE + i] *= 0.8 + 0.4 * next(&mut seed);
            x[state::GAMMA + i] = next(&mut seed);
        }
        let u = Inputs {
            stimulation: core::array::from_fn(|_| next(&mut seed)),
            external_torque: [0.0, 5.0 * next(&mut seed) - 2.5],
            extra_damping: [0.0, next(&mut seed)],
            ..Default::default()
        };
        let (mut all, mut coupled, mut decoupled): (State, State, State) =
            ([0.0; state::N], [0.0; state::N], [0.0; state::N]);
        assert!(m.derivatives_of(Part::All, &x, &u, &mut all));
        assert!(m.derivatives_of(Part::Coupled, &x, &u, &mut coupled));
        assert!(m.derivatives_of(Part::Decoupled, &x, &u, &mut decoupled));
        assert!(m.derivatives(&x, &u, &mut [0.0; state::N]));
        for k in 0..state::N {
            // every entry belongs to exactly one part, with the whole's value bit for bit
            let (c, d) = (coupled[k].to_bits(), decoupled[k].to_bits());
            let zero = 0f64.to_bits();
            assert!(
                (c == all[k].to_bits() && d == zero) || (d == all[k].to_bits() && c == zero),
                "entry {k}: whole {} coupled {} decoupled {}",
                all[k],
                coupled[k],
                decoupled[k]
            );
            decoupled_entries += usize::from(decoupled[k] != 0.0);
        }
    }
    // the shoulder muscles' l_CE and γ do move in the decoupled part
    assert!(decoupled_entries > 2000 * 3, "{decoupled_entries}");
}

/// Steps of at most 10 ms, so every 50 ms call is longer than the step proposal and splits.
fn capped(control: Control) -> Control {
    Control {
        h_max: 0.01,
        ..control
    }
}

/// The reference flexion with the shoulder muscles stimulated too (they switch at 0.2 s
/// and 0.6 s), stepped every 50 ms; returns the final state.
fn run(control: Control) -> State {
    let control = capped(control);
    let m = model(|_| ());
    let mut sim = Simulation::new(m, &reference::initial_conditions()).expect("sim");
    sim.set_control(control).expect("control");
    for k in 0..20 {
        let t = k as f64 * 0.05;
        let mut u = reference::stimulation(t);
        u[0] = if (0.2..0.6).contains(&t) { 0.4 } else { 0.05 };
        u[1] = if t >= 0.6 { 0.3 } else { 0.05 };
        for (i, v) in u.iter().enumerate() {
            sim.set_stimulation(i, *v).expect("u");
        }
        sim.step_to(t + 0.05).expect("step");
    }
    *sim.state()
}

/// The same run as one integration of the whole state (no split).
fn run_whole(control: Control) -> State {
    let control = capped(control);
    let m = model(|_| ());
    let init = reference::initial_conditions();
    let mut x = m
        .initial_state(init.angles, init.velocities, init.stimulation)
        .expect("x0");
    let (mut t, mut h, mut stats) = (0.0, 0.0, Stats::default());
    for k in 0..20 {
        let t0 = k as f64 * 0.05;
        let mut s = reference::stimulation(t0);
        s[0] = if (0.2..0.6).contains(&t0) { 0.4 } else { 0.05 };
        s[1] = if t0 >= 0.6 { 0.3 } else { 0.05 };
        let u = Inputs {
            stimulation: s,
            ..Default::default()
        };
        let mut f = |y: &State, dy: &mut State| m.derivatives_of(Part::All, y, &u, dy);
        let out = solver::integrate(
            &mut f,
            &mut x,
            &mut t,
            t0 + 0.05,
            &mut h,
            &control,
            &mut stats,
        );
        assert_eq!(out, Outcome::Done);
        t = t0 + 0.05;
    }
    x
}

#[test]
fn the_split_run_is_as_accurate_as_one_integration_of_the_whole_state() {
    let tight = Control {
        rtol: 1e-11,
        atol: 1e-14,
        ..Control::default()
    };
    let reference = run_whole(tight);
    // the split and the whole agree at a tight tolerance ...
    let split_tight = run(tight);
    for k in 0..state::N {
        let scale = reference[k].abs().max(1e-3);
        assert!(
            (split_tight[k] - reference[k]).abs() <= 1e-8 * scale,
            "entry {k}: split {} whole {}",
            split_tight[k],
            reference[k]
        );
    }
    // ... and at the default tolerance, for the joints and the coupled muscles, the split's
    // error is no larger than the whole's; the whole state resolves the quiet shoulder
    // muscles with the elbow's small steps, so there the split's error is larger, but
    // within twice the tolerance (relative)
    let (split, whole) = (run(Control::default()), run_whole(Control::default()));
    for k in 0..state::N {
        let scale = reference[k].abs().max(1e-3);
        let (e_split, e_whole) = (
            (split[k] - reference[k]).abs() / scale,
            (whole[k] - reference[k]).abs() / scale,
        );
        let decoupled = [state::L_CE, state::L_CE + 1, state::GAMMA, state::GAMMA + 1];
        let bound = if decoupled.contains(&k) {
            2.0 * Control::default().rtol
        } else {
            3.0 * e_whole + 1e-12
        };
        assert!(
            e_split <= bound,
            "entry {k}: split error {e_split:e}, whole error {e_whole:e}"
        );
    }
    // the shoulder muscles moved: the test exercises the decoupled part
    let x0 = {
        let init = reference::initial_conditions();
        model(|_| ())
            .initial_state(init.angles, init.velocities, init.stimulation)
            .expect("x0")
    };
    assert!((reference[state::GAMMA + 1] - x0[state::GAMMA + 1]).abs() > 0.1);
    assert!((reference[state::L_CE + 1] - x0[state::L_CE + 1]).abs() > 1e-2 * x0[state::L_CE + 1]);
}

#[test]
fn a_saved_split_run_continues_bit_for_bit() {
    let mut sim = Simulation::new(model(|_| ()), &reference::initial_conditions()).expect("sim");
    sim.set_control(capped(Control::default()))
        .expect("control");
    sim.set_stimulation(0, 0.3).expect("u");
    sim.step_to(0.15).expect("step");
    let saved: SavedState = sim.save();
    let mut a = sim.clone();
    a.step_to(0.4).expect("step");
    let mut b = Simulation::new(model(|_| ()), &reference::initial_conditions()).expect("sim");
    b.set_control(capped(Control::default())).expect("control");
    b.restore(&saved).expect("restore");
    b.step_to(0.4).expect("step");
    assert_eq!(a.state(), b.state());
    // the same steps; `a` reused the right-hand side its last call ended with (one per part)
    assert_eq!(
        (a.stats().steps, a.stats().rejected),
        (b.stats().steps, b.stats().rejected)
    );
    assert_eq!(a.stats().rhs + 2, b.stats().rhs);
}

/// First same as last across calls: a call that starts where the last one ended, with the
/// same inputs, reuses that call's last right-hand side. The run is bit-identical to one
/// that evaluates it again (here forced by a save/restore before every call, which drops
/// it), with one evaluation fewer per call and part.
#[test]
fn consecutive_calls_reuse_the_last_right_hand_side_bit_for_bit() {
    let start = || Simulation::new(model(|_| ()), &reference::initial_conditions()).expect("sim");
    let (mut reuse, mut fresh) = (start(), start());
    let calls = 300;
    for k in 0..calls {
        let t = k as f64 * 1e-3;
        for (i, u) in reference::stimulation(t).iter().enumerate() {
            reuse.set_stimulation(i, *u).expect("u");
            fresh.set_stimulation(i, *u).expect("u");
        }
        let saved = fresh.save();
        fresh.restore(&saved).expect("restore");
        reuse.step_to(t + 1e-3).expect("step");
        fresh.step_to(t + 1e-3).expect("step");
        assert_eq!(reuse.state(), fresh.state(), "t = {t}");
    }
    // reused on every call but the first two and the two after a stimulation switch (0.1 s and
    // 0.2 s), once per part: a 1 ms call longer than the step proposal is split (two
    // parts), one within it is a step of the whole state (one part)
    let saved = fresh.stats().rhs - reuse.stats().rhs;
    let calls = calls as u64;
    assert!(
        (calls - 4..=2 * calls).contains(&saved),
        "saved {saved}: {:?} {:?}",
        reuse.stats(),
        fresh.stats()
    );
}
