//! Physical invariants of the plant (issue: energy, static hold, moment arms, spec §4.4).

use arm26::model::{path, state, Arm26, ArmParams, Pose, State, N_MUSCLES};
use arm26::reference;
use arm26::simulation::{InitialConditions, Simulation};
use arm26::solver::Control;

fn kinetic_energy(model: &Arm26, x: &State) -> f64 {
    let m = model.skeleton().mass_matrix(x[state::THETA + 1], [0.0; 2]);
    let w = [x[state::OMEGA], x[state::OMEGA + 1]];
    0.5 * (m[0][0] * w[0] * w[0] + 2.0 * m[0][1] * w[0] * w[1] + m[1][1] * w[1] * w[1])
}

#[test]
fn kinetic_energy_is_conserved_without_muscles_gravity_and_damping() {
    let mut p = ArmParams::default();
    p.options.muscles = false;
    p.options.gravity = false;
    p.options.shoulder_locked = false;
    let model = Arm26::new(p).expect("model");
    let init = InitialConditions {
        angles: [0.4, 1.0],
        velocities: [2.0, -3.0],
        stimulation: [0.0; 6],
    };
    let mut sim = Simulation::new(model.clone(), &init).expect("sim");
    sim.set_control(Control {
        rtol: 1e-10,
        atol: 1e-12,
        ..Control::default()
    })
    .expect("control");
    let e0 = kinetic_energy(&model, sim.state());
    let mut worst: f64 = 0.0;
    for k in 1..=100 {
        sim.step_to(k as f64 * 0.01).expect("step");
        worst = worst.max((kinetic_energy(&model, sim.state()) - e0).abs() / e0);
    }
    // the arm really moved through its configuration space
    assert!((sim.state()[1] - 1.0).abs() > 0.5, "elbow barely moved");
    assert!(worst <= 1e-6, "relative energy drift {worst:e}");
}

#[test]
fn arm_started_in_static_equilibrium_stays_put_for_one_second() {
    let model = Arm26::new(ArmParams::default()).expect("model");
    let d = std::f64::consts::PI / 180.0;
    let mut u = reference::PHASES[0];
    // balance the elbow exactly (the table's value is rounded to 10 digits)
    u[2] = model
        .balancing_stimulation([30.0 * d, 60.0 * d], u, 2)
        .expect("balance");
    let init = InitialConditions {
        angles: [30.0 * d, 60.0 * d],
        velocities: [0.0; 2],
        stimulation: u,
    };
    let mut sim = Simulation::new(model, &init).expect("sim");
    let theta0 = sim.elbow_angle();
    let mut worst: f64 = 0.0;
    for k in 1..=100 {
        sim.step_to(k as f64 * 0.01).expect("step");
        worst = worst.max((sim.elbow_angle() - theta0).abs());
    }
    assert!(worst <= 1e-6, "drift {worst:e} rad");
}

#[test]
fn moment_arms_equal_the_numerical_derivative_of_the_length() {
    let p = ArmParams::default();
    let h = 1e-6;
    for ts in [-0.3, 0.52, 1.2] {
        for te in [0.4, 1.0, 1.6, 2.2] {
            let pose = Pose::new(&p.skeleton, [ts, te]);
            for i in 0..N_MUSCLES {
                let st = path::solve(&p.muscles[i].path, &pose);
                for j in 0..2 {
                    let mut a = [ts, te];
                    let mut b = [ts, te];
                    a[j] += h;
                    b[j] -= h;
                    let la = path::solve(&p.muscles[i].path, &Pose::new(&p.skeleton, a)).length;
                    let lb = path::solve(&p.muscles[i].path, &Pose::new(&p.skeleton, b)).length;
                    let fd = (la - lb) / (2.0 * h);
                    assert!(
                        (st.dlength[j] - fd).abs() < 1e-7,
                        "muscle {i} joint {j} at ({ts}, {te}): {} vs {fd}",
                        st.dlength[j]
                    );
                }
            }
        }
    }
}

#[test]
fn lengths_and_moment_arms_match_the_spec_table() {
    // model-spec §4.4, shoulder at 30° anteversion: (θ_e, [l, r_e] for the four elbow muscles)
    let table: [(f64, [[f64; 2]; 4]); 6] = [
        (
            30.0,
            [
                [0.2769, 0.0247],
                [0.2493, -0.0260],
                [0.3857, 0.0278],
                [0.3190, -0.0260],
            ],
        ),
        (
            45.0,
            [
                [0.2695, 0.0314],
                [0.2560, -0.0247],
                [0.3777, 0.0333],
                [0.3257, -0.0247],
            ],
        ),
        (
            60.0,
            [
                [0.2606, 0.0364],
                [0.2622, -0.0228],
                [0.3683, 0.0383],
                [0.3319, -0.0228],
            ],
        ),
        (
            75.0,
            [
                [0.2505, 0.0407],
                [0.2679, -0.0204],
                [0.3577, 0.0426],
                [0.3376, -0.0204],
            ],
        ),
        (
            90.0,
            [
                [0.2394, 0.0441],
                [0.2729, -0.0182],
                [0.3461, 0.0461],
                [0.3426, -0.0182],
            ],
        ),
        (
            120.0,
            [
                [0.2153, 0.0465],
                [0.2824, -0.0175],
                [0.3207, 0.0499],
                [0.3521, -0.0175],
            ],
        ),
    ];
    let p = ArmParams::default();
    let d = std::f64::consts::PI / 180.0;
    for (te, rows) in table {
        let pose = Pose::new(&p.skeleton, [30.0 * d, te * d]);
        for (k, [l, r]) in rows.iter().enumerate() {
            let st = path::solve(&p.muscles[2 + k].path, &pose);
            assert!(
                (st.length - l).abs() <= 1e-4,
                "muscle {} at {te}°: l {} vs {l}",
                2 + k,
                st.length
            );
            assert!(
                (-st.dlength[1] - r).abs() <= 1e-4,
                "muscle {} at {te}°: r {} vs {r}",
                2 + k,
                -st.dlength[1]
            );
        }
    }
    // shoulder muscles at 30°: constant lengths and moment arms
    let pose = Pose::new(&p.skeleton, [30.0 * d, 60.0 * d]);
    for (i, l, r) in [(0, 0.1543, 0.0331), (1, 0.1717, -0.0337)] {
        let st = path::solve(&p.muscles[i].path, &pose);
        assert!(
            (st.length - l).abs() <= 1e-4 && (-st.dlength[0] - r).abs() <= 1e-4,
            "muscle {i}: {st:?}"
        );
    }
    let biart = [(4, 0.0358), (5, -0.0328)];
    for (i, r) in biart {
        let st = path::solve(&p.muscles[i].path, &pose);
        assert!(
            (-st.dlength[0] - r).abs() <= 1e-4,
            "muscle {i} shoulder arm {}",
            -st.dlength[0]
        );
    }
}

#[test]
fn muscle_torque_is_the_virtual_work_of_the_path_forces() {
    // Σ_points (X − J) × F over the forearm = muscle torque on the elbow (forces only act
    // through the path, so the two routes must agree)
    let model = Arm26::new(ArmParams::default()).expect("model");
    let init = InitialConditions {
        angles: reference::initial_angles(),
        velocities: [0.0, 1.0],
        stimulation: [0.3; 6],
    };
    let sim = Simulation::new(model, &init).expect("sim");
    let ev = sim.evaluate();
    let pose = Pose::new(&sim.model().params().skeleton, ev.angle);
    let mut torque = 0.0;
    for (i, m) in ev.muscles.iter().enumerate() {
        let bodies = [
            sim.model().params().muscles[i].path.origin.body,
            sim.model().params().muscles[i].path.ellipses[0].body,
            sim.model().params().muscles[i].path.ellipses[1].body,
            sim.model().params().muscles[i].path.insertion.body,
        ];
        for (k, b) in bodies.iter().enumerate() {
            if *b == arm26::model::Body::Forearm {
                let f = m.path.point_force(k, m.forces.f_mtu);
                let r = [
                    m.path.points[k][0] - pose.elbow[0],
                    m.path.points[k][1] - pose.elbow[1],
                ];
                // flexion positive = counter-clockwise in (x, z)
                torque += r[0] * f[1] - r[1] * f[0];
            }
        }
    }
    assert!(
        (torque - ev.muscle_torque[1]).abs() < 1e-9 * ev.muscle_torque[1].abs().max(1.0),
        "{torque} vs {}",
        ev.muscle_torque[1]
    );
}
