//! `Arm26::derivatives` and `Arm26::evaluate` compute the same physics on two code paths;
//! this test checks that they agree over a sweep of states.
//!
//! `derivatives` (the right-hand side the integrator calls) takes shortcuts for speed:
//! with the shoulder locked it reads l_MTU and ∂l_MTU/∂θ_e of the muscles that reach the
//! forearm from the verified active-set table of `locked_path` and keeps the constant
//! paths of the other muscles (l̇_MTU = 0 exactly); it forms ℓ = l_CE / l_CE,opt by the
//! stored reciprocal and sums the muscle torques inline. `evaluate` (every output) runs
//! the general path solver for every muscle and divides. Compared:
//!
//! - θ̇ and θ̈: the state derivative against `Evaluation::velocity` / `acceleration`;
//! - l̇_CE of every muscle: the state derivative against `forces.v_ce`;
//! - γ̇ of every muscle: `evaluate` does not report it, so the state derivative is
//!   compared with `activation::gamma_dot` of the u and γ that `evaluate` reports.
//!
//! `derivatives` exposes no force, moment arm or torque. Beyond θ̈ and l̇_CE, which depend
//! on all of them, what it used is recovered from what it exposes and compared with what
//! `evaluate` reports:
//! - the net muscle torque, from its θ̈ through the public mass matrix and bias terms:
//!   τ_mus = M θ̈ + C + G − τ_ext + (b + b_extra) θ̇, against `muscle_torque` (the elbow
//!   with the shoulder locked, where the shoulder torque moves nothing and `derivatives`
//!   does not form it; both joints with the shoulder free);
//! - per muscle, the forces its l̇_CE implies: l̇_CE is the root of the force balance
//!   F_CE(l̇_CE) + F_PEE = F_SEE + F_SDE = F_MTU, so F_CE follows from l̇_CE by the Hill
//!   relation (spec §1.4, at `evaluate`'s activity), F_MTU = F_CE + F_PEE, F_SDE by the SDE
//!   law at `evaluate`'s l̇_MTU, and F_SEE = F_MTU − F_SDE; against `forces.f_ce`, `f_mtu`,
//!   `f_sde`, `f_see`;
//! - F_isom and F_PEE depend on the state's l_CE alone: `evaluate`'s must be `Mtu::f_isom`
//!   and `Mtu::f_pee` of it, which is what `derivatives` computes; its F_SEE must be
//!   `Mtu::f_see` of its own l_MTU − l_CE, and its forces must balance;
//! - the l_MTU and moment arms `evaluate` reports must be those of `path::solve`, the
//!   general solver that `derivatives` runs with the shoulder free and falls back to where
//!   a table guess fails (the table against that solver is the subject of the unit tests
//!   in `locked_path.rs`; here it shows through l̇_CE, θ̈ and the recovered forces, which
//!   the stiff tendon makes sensitive to l_MTU), and `muscle_torque` must be Σ F_MTU r.
//!
//! The sweep (deterministic: a grid and a seeded LCG, 24 500 states): the shoulder locked
//! at 0°, 30° (with and without gravity) and 80° (gravity), and free (with and without
//! gravity, joint damping and added inertia in the parameters); the torque-driven model
//! (muscles off, locked and free) for the joints only. Elbow angles 10°–150° on a grid that
//! holds the reference flexion's 55°–95° and its edges, the 12.5° change of active set of
//! `Elbow_extensor` and `biart_extensor` (and 12.31°, in its table cell), the cell of
//! `biart_extensor`'s double change at 67.0°–67.5°, and 20 random angles per
//! configuration; shoulder angles −30°–90° when free; γ from 0 (q = q0) to 1; every l_CE
//! at the static equilibrium of the pose and γ (`Arm26::initial_state`), and at 0.9 …
//! 1.1 times it with a ±2 % jitter per muscle; joint velocities of both signs up to 5 and
//! 8 rad/s, and zero; stimulations 0 … 1 (exact 0 and 1 included); external torque, extra
//! damping, extra inertia, all three, or none. With the shoulder locked its state entries
//! hold arbitrary values, which both paths must ignore. The test asserts that the sweep
//! reaches both branches of the force–velocity relation, slack and taut tendons, and both
//! limbs of the force–length relation.
//!
//! Tolerances. Each difference is taken relative to the scale at which the quantity's
//! rounding lives rather than to the quantity, which may cancel to near zero:
//! - θ̈ relative to A = |M⁻¹| T with T_j = Σ_i |F_MTU,i r_ij| + |τ_ext,j| + |b_j θ̇_j| +
//!   |C_j + G_j|, the torques that cancel into θ̈; the recovered torque relative to
//!   T_j + Σ_k |M_jk θ̈_k|, at which the recovery itself rounds;
//! - l̇_CE relative to max(|l̇_CE|, l_CE,opt B_rel,0), the Hill curve's velocity scale;
//! - forces relative to max(|F|, F_max); F_isom absolute; l_MTU relative; moment arms
//!   relative to max(|r|, 1 mm); γ̇ relative to max(|γ̇|, m).
//!
//! The bounds (`BOUNDS`) sit 3–5 times above the worst disagreement measured on this sweep
//! (the test prints the worst per quantity), in three classes:
//! - shoulder free: both paths run the same path solver and the same MTU code; they
//!   differ only in the rounding of ℓ (stored reciprocal against division), one ulp of q:
//!   measured 7e-15 in l̇_CE, 3.4e-14 in θ̈, ≤ 4.5e-15 in the forces (evaluate's own
//!   force balance closes to 4.5e-15 of F_max);
//! - shoulder locked: the table's reduced polyline and the general solver round l_MTU and
//!   ∂l_MTU/∂θ_e differently (≤ 1e-14 relative; `locked_path.rs`), which the stiff tendon
//!   and the SDE amplify into l̇_CE: measured 1.8e-13 in l̇_CE (`biart_extensor` at 16°,
//!   7 rad/s, near its 12.5° change of active set), 5e-14 in θ̈, 1.0e-14 in the forces;
//! - shoulder locked, θ_e in 12°–13°: the general solver in `evaluate` itself loses digits
//!   in ∂l_MTU/∂θ_e of `biart_extensor` there (4e-12 m/rad at 12.31°, where the table's
//!   polyline agrees with a 50-digit reference; `path.rs`): measured 7.4e-12 in l̇_CE,
//!   2.4e-12 in θ̈, 1.7e-12 in the recovered torque, 2.9e-13 in the forces.
//!
//! Quantities both sides compute by the same operations from the same arguments (θ̇, γ̇,
//! F_isom, F_PEE, evaluate's F_SEE of its l_MTU, its l_MTU and moment arms against the
//! general solver, Σ F_MTU r) agree bit for bit; their bound of 1e-15 only allows a
//! reordering of a few ulp. A disagreement anywhere near 1e-9 would be a bug, not rounding.

use arm26::model::{
    activation, path, state, Arm26, ArmParams, Inputs, Mtu, Pose, State, N_MUSCLES,
};

/// A deterministic pseudo-random number in [0, 1) (64-bit LCG, top 53 bits).
fn next(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

/// Where a state falls for the tolerances (see the header).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Class {
    Free,
    Locked,
    /// Locked, θ_e in 12°–13°, where `evaluate`'s general solver loses digits.
    LockedNearChange,
}

const CLASSES: [Class; 3] = [Class::Free, Class::Locked, Class::LockedNearChange];

/// The bound of each quantity per class (free, locked, locked near the 12.5° change).
const BOUNDS: [(&str, [f64; 3]); 17] = [
    ("θ̇", [1e-15; 3]),
    ("θ̈", [1.5e-13, 2e-13, 8e-12]),
    ("τ_mus (from θ̈)", [1.5e-13, 2e-13, 8e-12]),
    ("l̇_CE", [3e-14, 6e-13, 2.5e-11]),
    ("l̇_CE (muscles off)", [0.0; 3]),
    ("γ̇", [1e-15; 3]),
    ("F_CE (from l̇_CE)", [2e-14, 4e-14, 1e-12]),
    ("F_MTU (from l̇_CE)", [2e-14, 4e-14, 1e-12]),
    ("F_SDE (from l̇_CE)", [2e-14, 4e-14, 1e-12]),
    ("F_SEE (from l̇_CE)", [2e-14, 4e-14, 1e-12]),
    ("F_isom", [1e-15; 3]),
    ("F_PEE", [1e-15; 3]),
    ("F_SEE = f_see(l_MTU − l_CE)", [1e-15; 3]),
    ("F_CE + F_PEE = F_SEE + F_SDE", [2e-14; 3]),
    ("l_MTU = general solver", [1e-15; 3]),
    ("moment arm = general solver", [1e-15; 3]),
    ("τ_mus = Σ F_MTU r", [1e-15; 3]),
];

/// Worst disagreement per class and quantity, with where it occurred.
#[derive(Default)]
struct Worst {
    rows: Vec<(Class, &'static str, f64, String)>,
}

impl Worst {
    fn note(&mut self, class: Class, what: &'static str, dev: f64, at: impl FnOnce() -> String) {
        match self.rows.iter_mut().find(|r| r.0 == class && r.1 == what) {
            Some(r) => {
                // a NaN (a non-finite value) is kept: no later value may hide it
                if !(dev <= r.2 || r.2.is_nan()) {
                    *r = (class, what, dev, at());
                }
            }
            None => self.rows.push((class, what, dev, at())),
        }
    }
}

/// How often the sweep reaches each regime of the muscle model.
#[derive(Default, Debug)]
struct Coverage {
    eccentric: usize,
    concentric: usize,
    slack: usize,
    taut: usize,
    descending: usize,
    ascending: usize,
}

/// |a − b| / scale (0 where a = b, also at a zero scale); NaN unless both are finite,
/// which no bound passes.
fn rel(a: f64, b: f64, scale: f64) -> f64 {
    if !(a.is_finite() && b.is_finite()) {
        f64::NAN
    } else if a == b {
        0.0
    } else {
        (a - b).abs() / scale
    }
}

/// F_CE [N] at CE velocity `v` [m/s] by the Hill relation of spec §1.4 (concentric
/// constants for v ≤ 0, eccentric for v > 0) at fibre length `l_ce` [m] and activity `q`.
fn hill_f_ce(m: &Mtu, l_ce: f64, q: f64, v: f64) -> f64 {
    let p = &m.params;
    let f_isom = m.f_isom(l_ce);
    let qf = q * f_isom;
    let l_a = if l_ce < p.l_ce_opt { 1.0 } else { f_isom };
    let a_rel = l_a * p.a_rel0 * (1.0 + 3.0 * q) / 4.0;
    let b_rel = p.b_rel0 * (3.0 + 4.0 * q) / 7.0;
    let (a, b) = if v > 0.0 {
        let b_e = b_rel * (1.0 - p.f_e) / (p.s_e * (1.0 + a_rel / qf.max(1e-300)));
        (-p.f_e * qf, b_e)
    } else {
        (a_rel, b_rel)
    };
    p.f_max * ((qf + a) / (1.0 - v / (p.l_ce_opt * b)) - a)
}

/// The plant configurations of the sweep.
fn configs() -> Vec<(&'static str, ArmParams)> {
    let with = |name, edit: &dyn Fn(&mut ArmParams)| {
        let mut p = ArmParams::default();
        edit(&mut p);
        (name, p)
    };
    vec![
        with("locked 30°", &|_| ()),
        with("locked 30°, gravity", &|p| p.options.gravity = true),
        with("locked 0°", &|p| p.options.shoulder_angle = 0.0),
        with("locked 80°, gravity", &|p| {
            p.options.shoulder_angle = 80f64.to_radians();
            p.options.gravity = true;
        }),
        with("free", &|p| p.options.shoulder_locked = false),
        with("free, gravity, damping, inertia", &|p| {
            p.options.shoulder_locked = false;
            p.options.gravity = true;
            p.skeleton.joint_damping = [0.3, 0.1];
            p.skeleton.added_inertia = [0.01, 0.005];
        }),
        with("locked 30°, muscles off", &|p| p.options.muscles = false),
        with("free, gravity, muscles off", &|p| {
            p.options.shoulder_locked = false;
            p.options.gravity = true;
            p.options.muscles = false;
        }),
    ]
}

/// Elbow angles of the grid [deg]: 10°–150°, the reference flexion's 55°–95° and its
/// edges, and the cells where the locked table's active sets change.
const ELBOW_DEG: [f64; 29] = [
    10.0, 12.31, 12.5, 20.0, 30.0, 40.0, 50.0, 54.75, 55.0, 55.25, 60.0, 65.0, 67.1, 67.25, 67.4,
    70.0, 75.0, 80.0, 85.0, 90.0, 94.75, 95.0, 95.25, 100.0, 110.0, 120.0, 130.0, 140.0, 150.0,
];
/// Random elbow angles added per configuration.
const RANDOM_ELBOW: usize = 20;
/// Shoulder angles with the shoulder free [deg].
const SHOULDER_DEG: [f64; 5] = [-30.0, 0.0, 30.0, 60.0, 90.0];
/// γ levels (0 gives q = q0).
const GAMMA: [f64; 5] = [0.0, 0.02, 0.2, 0.6, 1.0];
/// l_CE relative to the static equilibrium.
const STRETCH: [f64; 5] = [0.9, 0.96, 1.0, 1.04, 1.1];

/// The states and inputs of the sweep for `model`.
fn states(model: &Arm26, seed: &mut u64) -> Vec<(State, Inputs)> {
    let opts = model.params().options;
    let locked = opts.shoulder_locked;
    let mut elbow = ELBOW_DEG.to_vec();
    elbow.extend((0..RANDOM_ELBOW).map(|_| 10.0 + 140.0 * next(seed)));
    let shoulder: Vec<f64> = if locked {
        vec![opts.shoulder_angle]
    } else {
        SHOULDER_DEG.iter().map(|d| d.to_radians()).collect()
    };
    let mut out = Vec::new();
    for &th_e in &elbow {
        for &th_s in &shoulder {
            let theta = [th_s, th_e.to_radians()];
            for &g in &GAMMA {
                let eq = model
                    .initial_state(theta, [0.0; 2], [g; N_MUSCLES])
                    .expect("static equilibrium");
                for &stretch in &STRETCH {
                    let mut x = eq;
                    for i in 0..N_MUSCLES {
                        // ±2 % per muscle, except at the equilibrium itself
                        let jitter = if stretch == 1.0 {
                            1.0
                        } else {
                            1.0 + 0.04 * (next(seed) - 0.5)
                        };
                        x[state::L_CE + i] = eq[state::L_CE + i] * stretch * jitter;
                    }
                    // at rest one time in five, else both signs
                    let moving = next(seed) >= 0.2;
                    let mut speed = |max: f64| {
                        if moving {
                            max * (2.0 * next(seed) - 1.0)
                        } else {
                            0.0
                        }
                    };
                    x[state::OMEGA] = speed(5.0);
                    x[state::OMEGA + 1] = speed(8.0);
                    if locked {
                        // arbitrary: both paths must ignore them
                        x[state::THETA] = 2.0 * next(seed) - 1.0;
                        x[state::OMEGA] = 6.0 * next(seed) - 3.0;
                    }
                    let stimulation = core::array::from_fn(|_| match next(seed) {
                        r if r < 0.1 => 0.0,
                        r if r < 0.2 => 1.0,
                        _ => next(seed),
                    });
                    let mut u = Inputs {
                        stimulation,
                        ..Default::default()
                    };
                    let kind = out.len() % 5;
                    if kind == 1 || kind == 4 {
                        u.external_torque = [10.0 * next(seed) - 5.0, 10.0 * next(seed) - 5.0];
                    }
                    if kind == 2 || kind == 4 {
                        u.extra_damping = [1.5 * next(seed), 1.5 * next(seed)];
                    }
                    if kind == 3 || kind == 4 {
                        u.extra_inertia = [0.05 * next(seed), 0.05 * next(seed)];
                    }
                    assert!(model.inputs_admissible(&u));
                    out.push((x, u));
                }
            }
        }
    }
    out
}

/// Compares `derivatives` with `evaluate` at one state.
fn compare(
    name: &str,
    model: &Arm26,
    x: &State,
    u: &Inputs,
    worst: &mut Worst,
    cover: &mut Coverage,
) {
    let p = model.params();
    let opts = p.options;
    let locked = opts.shoulder_locked;
    let at = || format!("{name}: x = {x:?}, u = {u:?}");
    let mut dx = [0.0; state::N];
    assert!(
        model.derivatives(x, u, &mut dx),
        "derivatives failed, {}",
        at()
    );
    let ev = model.evaluate(x, u);
    let theta = ev.angle;
    let omega = ev.velocity;
    let class = match (locked, theta[1].to_degrees()) {
        (false, _) => Class::Free,
        (true, t) if (12.0..=13.0).contains(&t) => Class::LockedNearChange,
        (true, _) => Class::Locked,
    };
    let mut note =
        |what: &'static str, dev: f64, at: &dyn Fn() -> String| worst.note(class, what, dev, at);

    // the joints
    let sk = model.skeleton();
    let m = sk.mass_matrix(theta[1], model.total_added_inertia(u));
    let bias = sk.bias(theta, omega, opts.gravity);
    let damping: [f64; 2] =
        core::array::from_fn(|j| p.skeleton.joint_damping[j] + u.extra_damping[j]);
    let t_scale: [f64; 2] = core::array::from_fn(|j| {
        let muscles: f64 = ev
            .muscles
            .iter()
            .map(|ms| (ms.forces.f_mtu * ms.moment_arm[j]).abs())
            .sum();
        muscles + u.external_torque[j].abs() + (damping[j] * omega[j]).abs() + bias[j].abs()
    });
    let a_scale: [f64; 2] = if locked {
        [0.0, t_scale[1] / m[1][1]]
    } else {
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let inv = [[m[1][1], -m[0][1]], [-m[1][0], m[0][0]]];
        core::array::from_fn(|j| {
            (inv[j][0] * t_scale[0]).abs() / det + (inv[j][1] * t_scale[1]).abs() / det
        })
    };
    if locked {
        // the locked shoulder neither moves nor accelerates, on both paths
        assert_eq!(theta[0], opts.shoulder_angle, "{}", at());
        assert_eq!(
            [
                omega[0],
                dx[state::THETA],
                dx[state::OMEGA],
                ev.acceleration[0]
            ],
            [0.0; 4],
            "{}",
            at()
        );
    }
    let alpha = [dx[state::OMEGA], dx[state::OMEGA + 1]];
    let joints: &[usize] = if locked { &[1] } else { &[0, 1] };
    for &j in joints {
        note("θ̇", rel(dx[state::THETA + j], omega[j], 1.0), &at);
        let scale = a_scale[j].max(ev.acceleration[j].abs());
        note("θ̈", rel(alpha[j], ev.acceleration[j], scale), &at);
        // the muscle torque derivatives applied, recovered from its θ̈
        let (m_alpha, m_alpha_abs) = if locked {
            (m[1][1] * alpha[1], (m[1][1] * alpha[1]).abs())
        } else {
            let terms = [m[j][0] * alpha[0], m[j][1] * alpha[1]];
            (terms[0] + terms[1], terms[0].abs() + terms[1].abs())
        };
        let tau_mus = m_alpha + bias[j] - u.external_torque[j] + damping[j] * omega[j];
        let scale = t_scale[j] + m_alpha_abs;
        note(
            "τ_mus (from θ̈)",
            rel(tau_mus, ev.muscle_torque[j], scale),
            &at,
        );
        // evaluate's muscle torque is Σ F_MTU r of its own forces and moment arms
        let sum: f64 = ev
            .muscles
            .iter()
            .fold(0.0, |s, ms| s + ms.forces.f_mtu * ms.moment_arm[j]);
        note(
            "τ_mus = Σ F_MTU r",
            rel(sum, ev.muscle_torque[j], t_scale[j]),
            &at,
        );
    }

    let pose = Pose::new(&p.skeleton, theta);
    for i in 0..N_MUSCLES {
        let mp = &p.muscles[i];
        let mtu = model.mtu(i);
        let ms = &ev.muscles[i];
        let f = &ms.forces;
        let l_ce = x[state::L_CE + i];
        let v = dx[state::L_CE + i];
        let at = || format!("muscle {i}, {}", at());

        // evaluate's geometry is the general path solver's
        let general = path::solve(&mp.path, &pose);
        let length = general.length;
        note("l_MTU = general solver", rel(ms.l_mtu, length, length), &at);
        for &j in joints {
            let r = -general.dlength[j];
            let scale = r.abs().max(1e-3);
            note(
                "moment arm = general solver",
                rel(ms.moment_arm[j], r, scale),
                &at,
            );
        }

        if !opts.muscles {
            // the torque-driven model: no muscle dynamics on either path
            note("l̇_CE (muscles off)", v.abs().max(f.v_ce.abs()), &at);
            continue;
        }

        let g_dot = activation::gamma_dot(&mp.activation, ms.stimulation, ms.gamma);
        let scale = g_dot.abs().max(mp.activation.m);
        note("γ̇", rel(dx[state::GAMMA + i], g_dot, scale), &at);

        let v_scale = f.v_ce.abs().max(mp.mtu.l_ce_opt * mp.mtu.b_rel0);
        note("l̇_CE", rel(v, f.v_ce, v_scale), &at);

        // the forces that depend on l_CE alone, and the SEE at evaluate's own l_MTU
        let f_max = mp.mtu.f_max;
        let f_scale = |y: f64| y.abs().max(f_max);
        note("F_isom", rel(f.f_isom, mtu.f_isom(l_ce), 1.0), &at);
        let f_pee = mtu.f_pee(l_ce);
        note("F_PEE", rel(f.f_pee, f_pee, f_scale(f_pee)), &at);
        let f_see = mtu.f_see((ms.l_mtu - l_ce).abs());
        note(
            "F_SEE = f_see(l_MTU − l_CE)",
            rel(f.f_see, f_see, f_scale(f_see)),
            &at,
        );
        note(
            "F_CE + F_PEE = F_SEE + F_SDE",
            rel(f.f_ce + f.f_pee, f.f_see + f.f_sde, f_scale(f.f_mtu)),
            &at,
        );

        // the forces derivatives' l̇_CE implies, at evaluate's activity and l̇_MTU
        let f_ce = hill_f_ce(mtu, l_ce, ms.activation, v);
        let f_mtu = f_ce + f_pee;
        let r = mp.mtu.r_se;
        let f_sde = mtu.d_se_max * ((1.0 - r) * f_mtu / f_max + r) * (ms.v_mtu - v);
        let f_see = f_mtu - f_sde;
        note("F_CE (from l̇_CE)", rel(f_ce, f.f_ce, f_scale(f.f_ce)), &at);
        note(
            "F_MTU (from l̇_CE)",
            rel(f_mtu, f.f_mtu, f_scale(f.f_mtu)),
            &at,
        );
        note(
            "F_SDE (from l̇_CE)",
            rel(f_sde, f.f_sde, f_scale(f.f_sde)),
            &at,
        );
        note(
            "F_SEE (from l̇_CE)",
            rel(f_see, f.f_see, f_scale(f.f_see)),
            &at,
        );

        cover.eccentric += usize::from(f.v_ce > 0.0);
        cover.concentric += usize::from(f.v_ce < 0.0);
        cover.slack += usize::from(f.f_see == 0.0);
        cover.taut += usize::from(f.f_see > 0.0);
        cover.descending += usize::from(l_ce > mp.mtu.l_ce_opt);
        cover.ascending += usize::from(l_ce < mp.mtu.l_ce_opt);
    }
}

#[test]
fn derivatives_and_evaluate_agree() {
    let start = std::time::Instant::now();
    let mut seed = 0x5eed_0a26_u64;
    let mut worst = Worst::default();
    let mut cover = Coverage::default();
    let mut total = 0;
    for (name, params) in configs() {
        let model = Arm26::new(params).expect("model");
        let sweep = states(&model, &mut seed);
        for (x, u) in &sweep {
            compare(name, &model, x, u, &mut worst, &mut cover);
        }
        total += sweep.len();
    }
    let elapsed = start.elapsed().as_secs_f64();
    println!("{total} states in {elapsed:.3} s; {cover:?}");
    let mut failed = Vec::new();
    for (what, bounds) in BOUNDS {
        for (class, bound) in CLASSES.iter().zip(bounds) {
            let Some(row) = worst.rows.iter().find(|r| r.0 == *class && r.1 == what) else {
                continue;
            };
            println!(
                "{what:<30} {class:<16?} worst {:.3e} (bound {bound:.1e})",
                row.2
            );
            // (a NaN fails)
            if row.2.is_nan() || row.2 > bound {
                failed.push(format!(
                    "{what} ({class:?}): {:e} > {bound:e} at {}",
                    row.2, row.3
                ));
            }
        }
    }
    // every quantity compared has a bound, in every class it occurs in
    for r in &worst.rows {
        assert!(BOUNDS.iter().any(|b| b.0 == r.1), "no bound for {}", r.1);
    }
    assert!(failed.is_empty(), "{}", failed.join("\n"));
    assert!(total >= 20_000, "{total} states");
    assert!(
        [
            cover.eccentric,
            cover.concentric,
            cover.slack,
            cover.taut,
            cover.descending,
            cover.ascending
        ]
        .iter()
        .all(|&n| n >= 1_000),
        "{cover:?}"
    );
}
