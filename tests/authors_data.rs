//! The plant against the Haeufle group's own 2019 Arm26 run (`tests/data/arm26-2019/`).

mod common;
use arm26::model::{path, Arm26, ArmParams, Body, Mtu, Pose, Skeleton};
use common::{assert_close, muscle_index, read_csv};

/// The 2019 run: both joints free, gravity on.
fn params_2019() -> ArmParams {
    let mut p = ArmParams::arm26_2019();
    p.options.shoulder_locked = false;
    p.options.gravity = true;
    p
}

/// Flexion-positive angles from the model-frame q of the logged files.
fn theta(row: &common::Row) -> [f64; 2] {
    [-row.f("q_shoulder"), -row.f("q_elbow")]
}

#[test]
fn mtu_samples_reproduce_v_ce_and_every_element_force() {
    let p = params_2019();
    let rows = read_csv("arm26-2019/mtu_samples.csv");
    assert_eq!(rows.len(), 564);
    let mut eccentric = 0;
    for r in &rows {
        let i = muscle_index(r.s("muscle"));
        let mtu = Mtu::new(p.muscles[i].mtu);
        let f = mtu.evaluate(
            r.f("l_MTU"),
            r.f("dot_l_MTU"),
            r.f("l_CE"),
            r.f("activation"),
        );
        let what = |q: &str| format!("{} t={} {q}", r.s("muscle"), r.s("time"));
        // 1e-9 relative: to the value, or to the natural scale l_opt·B_rel0 [m/s], F_max [N]
        let v_scale = mtu.params.l_ce_opt * mtu.params.b_rel0;
        let fm = mtu.params.f_max;
        assert_close(&what("v_CE"), f.v_ce, r.f("v_CE"), 1e-9, v_scale);
        assert_close(&what("F_isom"), f.f_isom, r.f("F_isom"), 1e-9, 1.0);
        assert_close(&what("F_CE"), f.f_ce, r.f("F_CE"), 1e-9, fm);
        assert_close(&what("F_PEE"), f.f_pee, r.f("F_PEE"), 1e-9, fm);
        assert_close(&what("F_SEE"), f.f_see, r.f("F_SEE"), 1e-9, fm);
        assert_close(&what("F_SDE"), f.f_sde, r.f("F_SDE"), 1e-9, fm);
        assert_close(&what("F_MTU"), f.f_mtu, r.f("F_MTU"), 1e-9, fm);
        eccentric += usize::from(r.f("v_CE") > 0.0);
    }
    assert!(
        eccentric > 200,
        "the eccentric branch must be exercised ({eccentric} rows)"
    );
}

#[test]
fn geometry_samples_reproduce_lengths_slot_points_and_contact_force() {
    let p = params_2019();
    let rows = read_csv("arm26-2019/geometry_samples.csv");
    let mtu_rows = read_csv("arm26-2019/mtu_samples.csv");
    assert_eq!(rows.len(), 94);
    let flexor = muscle_index("Elbow_flexor");
    for r in &rows {
        let pose = Pose::new(&p.skeleton, theta(r));
        for (i, name) in arm26::model::MUSCLE_NAMES.iter().enumerate() {
            let st = path::solve(&p.muscles[i].path, &pose);
            let want = r.f(&format!("l_MTU_{name}"));
            assert!(
                (st.length - want).abs() <= 1e-12,
                "{name} t={}: l_MTU {} vs {want} ({:e})",
                r.s("time"),
                st.length,
                st.length - want
            );
            // deflection points on the four real slots (h ≥ 3 mm)
            for k in 0..2 {
                let e = &p.muscles[i].path.ellipses[k];
                if e.h >= 3e-3 {
                    let z = st.s[k] * 2.0 * e.h;
                    let logged = r.f(&format!("ell_{name}_{}_z", k + 1));
                    assert!(
                        (z - logged).abs() <= 1e-7,
                        "{name} ellipse {} t={}: {z} vs {logged}",
                        k + 1,
                        r.s("time")
                    );
                }
            }
        }
        // contact force at the flexor's first ellipse, from the logged F_MTU
        let t = r.s("time");
        let f_mtu = mtu_rows
            .iter()
            .find(|m| m.s("time") == t && m.s("muscle") == "Elbow_flexor")
            .map(|m| m.f("F_MTU"))
            .unwrap_or(f64::NAN);
        let st = path::solve(&p.muscles[flexor].path, &pose);
        let fc = st.contact_forces(f_mtu)[0];
        let want = [r.f("F_Ell1_Elb_flex_x"), r.f("F_Ell1_Elb_flex_z")];
        let mag = want[0].hypot(want[1]);
        for c in 0..2 {
            assert_close(
                &format!("contact force t={t} [{c}]"),
                fc[c],
                want[c],
                1e-6,
                mag,
            );
        }
    }
}

#[test]
fn equilibrium_at_t0_reproduces_fibre_lengths_and_forces() {
    let p = params_2019();
    let model = Arm26::new(p).expect("valid parameters");
    let rows = read_csv("arm26-2019/equilibrium_t0.csv");
    assert_eq!(rows.len(), 6);
    let pose = Pose::new(&p.skeleton, theta(&rows[0]));
    for r in &rows {
        let i = muscle_index(r.s("muscle"));
        let l_mtu = path::solve(&p.muscles[i].path, &pose).length;
        assert_close("l_MTU", l_mtu, r.f("l_MTU"), 1e-12, 0.0);
        let l_ce = model
            .static_fibre_length(i, r.f("l_MTU"), r.f("u0"))
            .expect("root");
        assert_close(
            &format!("{} l_CE", r.s("muscle")),
            l_ce,
            r.f("l_CE"),
            1e-9,
            0.0,
        );
        let mtu = model.mtu(i);
        let f = mtu.evaluate(r.f("l_MTU"), 0.0, l_ce, r.f("activation"));
        assert_close(
            &format!("{} F_MTU", r.s("muscle")),
            f.f_mtu,
            r.f("F_MTU"),
            1e-9,
            0.0,
        );
        assert_close("F_isom", f.f_isom, r.f("F_isom"), 1e-9, 0.0);
    }
    // the whole initial state from angles and u0
    let u0: [f64; 6] = core::array::from_fn(|i| rows[i].f("u0"));
    let x = model
        .initial_state(theta(&rows[0]), [0.0; 2], u0)
        .expect("state");
    for (i, r) in rows.iter().enumerate() {
        assert_close("l_CE from angles", x[4 + i], r.f("l_CE"), 1e-9, 0.0);
    }
    // the logged state is in static torque balance to ~1e-4 N m (data README, check 4)
    let tau = model.static_torque(theta(&rows[0]), u0).expect("torque");
    assert!(
        tau[0].abs() < 5e-4 && tau[1].abs() < 5e-4,
        "static residual {tau:?}"
    );
}

/// World vector → logged components (x_UA, −z_UA) of the upper-arm frame.
fn to_ua(v: [f64; 2], theta_s: f64) -> [f64; 2] {
    let (s, c) = theta_s.sin_cos();
    let x = c * v[0] + s * v[1];
    let z = -s * v[0] + c * v[1];
    [x, -z]
}

/// Elbow constraint force on every logged sample. The log lacks joint velocities and the
/// shoulder acceleration, so they are reconstructed: θ̇ by least squares from the six
/// logged l̇_MTU = Σ_j (∂l/∂θ_j) θ̇_j, θ̈ from the equations of motion with the logged
/// F_MTU. Then F_J = m2 a_CoM,FA − m2 g − ΣF_muscles,FA.
#[test]
fn elbow_constraint_force_matches_on_every_sample() {
    let p = params_2019();
    let sk = Skeleton::new(p.skeleton);
    let rows = read_csv("arm26-2019/geometry_samples.csv");
    let mtu_rows = read_csv("arm26-2019/mtu_samples.csv");
    let mut worst: f64 = 0.0;
    for r in &rows {
        let t = r.s("time");
        let th = theta(r);
        let pose = Pose::new(&p.skeleton, th);
        let mut paths = Vec::new();
        let mut forces = [0.0; 6];
        let mut dl = [0.0; 6];
        for (i, name) in arm26::model::MUSCLE_NAMES.iter().enumerate() {
            paths.push(path::solve(&p.muscles[i].path, &pose));
            let m = mtu_rows
                .iter()
                .find(|m| m.s("time") == t && m.s("muscle") == *name)
                .expect("row");
            forces[i] = m.f("F_MTU");
            dl[i] = m.f("dot_l_MTU");
        }
        // least squares θ̇: (JᵀJ) ω = Jᵀ l̇
        let (mut a, mut b) = ([[0.0; 2]; 2], [0.0; 2]);
        for i in 0..6 {
            let j = paths[i].dlength;
            for r_ in 0..2 {
                b[r_] += j[r_] * dl[i];
                for c in 0..2 {
                    a[r_][c] += j[r_] * j[c];
                }
            }
        }
        let det = a[0][0] * a[1][1] - a[0][1] * a[1][0];
        let omega = [
            (a[1][1] * b[0] - a[0][1] * b[1]) / det,
            (a[0][0] * b[1] - a[1][0] * b[0]) / det,
        ];
        let mut tau = [0.0; 2];
        let mut on_fa = [0.0; 2];
        for i in 0..6 {
            tau[0] -= forces[i] * paths[i].dlength[0];
            tau[1] -= forces[i] * paths[i].dlength[1];
            let bodies = [
                p.muscles[i].path.origin.body,
                p.muscles[i].path.ellipses[0].body,
                p.muscles[i].path.ellipses[1].body,
                p.muscles[i].path.insertion.body,
            ];
            for (k, body) in bodies.iter().enumerate() {
                if *body == Body::Forearm {
                    let f = paths[i].point_force(k, forces[i]);
                    on_fa[0] += f[0];
                    on_fa[1] += f[1];
                }
            }
        }
        let alpha = sk.accelerations(&pose, omega, tau, [0.0; 2], true, false);
        let acc = sk.com_accelerations(&pose, omega, alpha);
        let fj = sk.constraint_forces(acc, [[0.0; 2], on_fa], true)[1];
        let got = to_ua(fj, th[0]);
        let want = [r.f("F_elbow_constraint_1"), r.f("F_elbow_constraint_2")];
        let mag = want[0].hypot(want[1]);
        let err = (got[0] - want[0]).hypot(got[1] - want[1]) / mag;
        worst = worst.max(err);
        assert!(
            err <= 1e-3,
            "t={t}: elbow constraint {got:?} vs {want:?} (rel {err:e})"
        );
    }
    eprintln!("worst relative error of the elbow constraint force: {worst:e}");
}
