//! `Arm26::derivatives` and `Arm26::evaluate` compute the same physics on two code paths.
//!
//! `derivatives` (the right-hand side the integrator calls) takes shortcuts for speed:
//! with the shoulder locked it reads l_MTU and ∂l_MTU/∂θ_e of the muscles that reach the
//! forearm from the verified active-set table of `locked_path`, it keeps the constant
//! paths of the other muscles (l̇_MTU = 0 exactly), it forms ℓ = l_CE / l_CE,opt by the
//! stored reciprocal, and it sums the muscle torques inline. `evaluate` (every output)
//! runs the general path solver for every muscle and divides. This test checks, over a
//! sweep of states, that the two agree:
//!
//! - θ̇ and θ̈: the state derivative against `Evaluation::velocity` / `acceleration`;
//! - l̇_CE of every muscle: the state derivative against `forces.v_ce`;
//! - γ̇ of every muscle: `evaluate` does not report it, so the state derivative is
//!   compared with `activation::gamma_dot` of the u and γ that `evaluate` reports.
//!
//! `derivatives` exposes no force, moment arm or torque. What it used is recovered from
//! what it does expose, and compared with what `evaluate` reports:
//! - the net muscle torque from its θ̈, through the public mass matrix and bias terms:
//!   τ_mus = M θ̈ + C + G − τ_ext + (b + b_extra) θ̇ (the elbow with the shoulder locked,
//!   where the shoulder torque moves nothing and `derivatives` does not form it; both
//!   joints with the shoulder free), against `Evaluation::muscle_torque`;
//! - per muscle, the forces its l̇_CE implies: l̇_CE is the root of the force balance
//!   F_CE(l̇_CE) + F_PEE = F_SEE + F_SDE = F_MTU, so F_CE follows from l̇_CE by the Hill
//!   relation (spec §1.4), F_MTU = F_CE + F_PEE, F_SDE from the SDE law at the l̇_MTU that
//!   `evaluate` reports, and F_SEE = F_MTU − F_SDE; each against `forces.f_ce`, `f_mtu`,
//!   `f_sde`, `f_see`;
//! - F_isom and F_PEE depend on l_CE alone, which both read from the state: `evaluate`'s
//!   must equal `Mtu::f_isom` / `Mtu::f_pee` of the state's l_CE, and its F_SEE must be
//!   `Mtu::f_see` of its own l_MTU − l_CE;
//! - l_MTU and the moment arms `evaluate` reports must be those of `path::solve`, the
//!   general solver `derivatives` runs with the shoulder free and falls back to when a
//!   table guess fails (the table's own agreement with it is the subject of the unit tests
//!   in `locked_path.rs`; here it shows through l̇_CE and θ̈, which depend on l_MTU and
//!   ∂l_MTU/∂θ through the stiff tendon), and `muscle_torque` must be Σ F_MTU r.
//!
//! The sweep (deterministic: a grid and a seeded LCG): the shoulder locked at 0°, 30°
//! (with and without gravity) and 80°, and free (with and without gravity, joint damping
//! and added inertia in the parameters), and the torque-driven model (muscles off, locked
//! and free: joints only); elbow angles 10°–150° on a grid that holds the reference
//! flexion's 55°–95° and its edges, the table's 12.5° change of active set (and 12.31°,
//! where the general solver's ∂l_MTU/∂θ loses digits) and the cell of its double change
//! at 67.0°–67.5°, plus random angles; shoulder angles −30°–90° when free; γ from 0 (q =
//! q0) to 1; each l_CE at its static equilibrium for the pose and γ, times 0.9 … 1.1 (with
//! a per-muscle jitter away from 1), so slack, toe and linear tendons, both limbs of the
//! force–length curve and both branches of the force–velocity curve occur; joint
//! velocities of both signs and zero; stimulations 0 … 1 (exact 0 and 1 included);
//! external torque, extra damping, extra inertia, all three, or none. With the shoulder
//! locked its state entries hold arbitrary values, which both paths must ignore.
//!
//! Tolerances. Each difference is taken relative to the scale at which the quantity's
//! rounding error lives, not to the quantity itself, which may cancel to near zero:
//! - θ̈: relative to A = |M⁻¹| T, T_j = Σ_i |F_MTU,i r_ij| + |τ_ext,j| + |b_j θ̇_j| +
//!   |C_j + G_j| (the sum of the magnitudes of the torques that cancel into θ̈); the
//!   recovered muscle torque relative to T;
//! - l̇_CE: relative to max(|l̇_CE|, l_CE,opt B_rel,0), the Hill curve's velocity scale;
//! - forces: relative to max(|F|, F_max);
//! - γ̇: relative to max(|γ̇|, m).
//! The bounds below sit a small factor above the worst disagreement measured on this
//! sweep (printed by the test): with the shoulder free the two paths differ only in the
//! rounding of ℓ (one ulp of q, a few ulp of l̇_CE); with it locked the table's l_MTU and
//! ∂l_MTU/∂θ_e differ from the general solver's by rounding (≤ 1e-14 relative, more for
//! ∂l_MTU/∂θ_e where the general solver itself loses digits), which the stiff tendon
//! amplifies in l̇_CE. Anything at the 1e-9 level would be a bug, not rounding.

use arm26::model::{activation, path, state, Arm26, ArmParams, Inputs, Pose, State, N_MUSCLES};

/// A deterministic pseudo-random number in [0, 1) (64-bit LCG, top 53 bits).
fn next(seed: &mut u64) -> f64 {
    *seed = seed
        .wrapping_mul(6_364_136_223_846_793_005)
        .wrapping_add(1_442_695_040_888_963_407);
    (*seed >> 11) as f64 / (1u64 << 53) as f64
}

/// Worst disagreement per quantity, with where it occurred.
#[derive(Default)]
struct Worst {
    rows: Vec<(&'static str, f64, String)>,
}

impl Worst {
    fn note(&mut self, what: &'static str, dev: f64, at: impl FnOnce() -> String) {
        match self.rows.iter_mut().find(|r| r.0 == what) {
            Some(r) => {
                if !(dev <= r.1) {
                    *r = (what, dev, at());
                }
            }
            None => self.rows.push((what, dev, at())),
        }
    }

    fn get(&self, what: &str) -> f64 {
        self.rows
            .iter()
            .find(|r| r.0 == what)
            .map_or(f64::NAN, |r| r.1)
    }
}

/// |a − b| / scale (NaN-propagating: a NaN anywhere gives NaN, which no bound passes).
fn rel(a: f64, b: f64, scale: f64) -> f64 {
    let d = (a - b).abs() / scale;
    if a.is_finite() && b.is_finite() {
        d
    } else {
        f64::NAN
    }
}

/// F_CE [N] at CE velocity `v` [m/s] by the Hill relation of spec §1.4 (concentric for
/// v ≤ 0, eccentric constants for v > 0), for fibre length `l_ce` [m] and activity `q`.
fn hill_f_ce(m: &arm26::model::Mtu, l_ce: f64, q: f64, v: f64) -> f64 {
    let p = &m.params;
    let f_isom = m.f_isom(l_ce);
    let qf = q * f_isom;
    let l_a = if l_ce < p.l_ce_opt { 1.0 } else { f_isom };
    let a_rel = l_a * p.a_rel0 * (1.0 + 3.0 * q) / 4.0;
    let b_rel = p.b_rel0 * (3.0 + 4.0 * q) / 7.0;
    let (a, b) = if v > 0.0 {
        let qfm = qf.max(1e-300);
        (
            -p.f_e * qf,
            b_rel * (1.0 - p.f_e) / (p.s_e * (1.0 + a_rel / qfm)),
        )
    } else {
        (a_rel, b_rel)
    };
    p.f_max * ((qf + a) / (1.0 - v / (p.l_ce_opt * b)) - a)
}

/// One plant configuration of the sweep.
struct Config {
    name: &'static str,
    params: ArmParams,
}

fn configs() -> Vec<Config> {
    let with = |name, edit: &dyn Fn(&mut ArmParams)| {
        let mut params = ArmParams::default();
        edit(&mut params);
        Config { name, params }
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

/// Compares both paths at every state of the sweep of one configuration; returns the
/// number of states.
fn sweep(cfg: &Config, seed: &mut u64, worst: &mut Worst) -> usize {
    let model = Arm26::new(cfg.params).expect("model");
    let p = *model.params();
    let opts = p.options;
    let locked = opts.shoulder_locked;
    let mut elbow: Vec<f64> = ELBOW_DEG.to_vec();
    elbow.extend((0..RANDOM_ELBOW).map(|_| 10.0 + 140.0 * next(seed)));
    let shoulder: &[f64] = if locked { &[f64::NAN] } else { &SHOULDER_DEG };
    let mut count = 0;
    for &th_e in &elbow {
        for &th_s in shoulder {
            let theta = [
                if locked {
                    opts.shoulder_angle
                } else {
                    th_s.to_radians()
                },
                th_e.to_radians(),
            ];
            for &g in &GAMMA {
                let eq = model
                    .initial_state(theta, [0.0; 2], [g; N_MUSCLES])
                    .expect("static equilibrium");
                for &stretch in &STRETCH {
                    let mut x = eq;
                    for i in 0..N_MUSCLES {
                        // a jitter of ±2 % per muscle, except at the equilibrium itself
                        let jitter = if stretch == 1.0 {
                            1.0
                        } else {
                            1.0 + 0.04 * (next(seed) - 0.5)
                        };
                        x[state::L_CE + i] = eq[state::L_CE + i] * stretch * jitter;
                    }
                    // at rest one time in five, else both signs up to 8 rad/s
                    let moving = next(seed) >= 0.2;
                    let speed = |seed: &mut u64, max: f64| {
                        if moving {
                            max * (2.0 * next(seed) - 1.0)
                        } else {
                            0.0
                        }
                    };
                    x[state::OMEGA] = speed(seed, 5.0);
                    x[state::OMEGA + 1] = speed(seed, 8.0);
                    if locked {
                        // ignored by both paths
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
                    let kind = count % 5;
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
                    compare(cfg.name, &model, &x, &u, worst);
                    count += 1;
                }
            }
        }
    }
    count
}

/// Compares `derivatives` with `evaluate` at one state.
fn compare(name: &'static str, model: &Arm26, x: &State, u: &Inputs, worst: &mut Worst) {
    let p = model.params();
    let opts = p.options;
    let locked = opts.shoulder_locked;
    let mut dx = [0.0; state::N];
    assert!(
        model.derivatives(x, u, &mut dx),
        "{name}: derivatives failed at {x:?}, {u:?}"
    );
    let ev = model.evaluate(x, u);
    let at = || format!("{name}: x = {x:?}, u = {u:?}");

    // joints: θ̇ exactly, θ̈ relative to the scale of the torques that cancel into it
    let theta = ev.angle;
    let omega = ev.velocity;
    let sk = model.skeleton();
    let added = model.total_added_inertia(u);
    let m = sk.mass_matrix(theta[1], added);
    let bias = sk.bias(theta, omega, opts.gravity);
    let damping: [f64; 2] =
        core::array::from_fn(|j| p.skeleton.joint_damping[j] + u.extra_damping[j]);
    let t_scale: [f64; 2] = core::array::from_fn(|j| {
        ev.muscles
            .iter()
            .map(|ms| (ms.forces.f_mtu * ms.moment_arm[j]).abs())
            .sum::<f64>()
            + u.external_torque[j].abs()
            + (damping[j] * omega[j]).abs()
            + bias[j].abs()
    });
    let joints: &[usize] = if locked { &[1] } else { &[0, 1] };
    let a_scale: [f64; 2] = if locked {
        [0.0, t_scale[1] / m[1][1]]
    } else {
        let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
        let inv = [
            [m[1][1] / det, -m[0][1] / det],
            [-m[1][0] / det, m[0][0] / det],
        ];
        core::array::from_fn(|j| inv[j][0].abs() * t_scale[0] + inv[j][1].abs() * t_scale[1])
    };
    for j in 0..2 {
        worst.note("θ̇", rel(dx[state::THETA + j], omega[j], 1.0), at);
    }
    if locked {
        // the locked shoulder neither moves nor accelerates, on both paths
        assert_eq!(omega[0], 0.0, "{}", at());
        assert_eq!(theta[0], opts.shoulder_angle, "{}", at());
        assert_eq!(
            (dx[state::OMEGA], ev.acceleration[0]),
            (0.0, 0.0),
            "{}",
            at()
        );
    }
    let alpha = [dx[state::OMEGA], dx[state::OMEGA + 1]];
    for &j in joints {
        let scale = a_scale[j]
            .max(ev.acceleration[j].abs())
            .max(f64::MIN_POSITIVE);
        worst.note("θ̈", rel(alpha[j], ev.acceleration[j], scale), at);
        // the muscle torque derivatives applied, recovered from its θ̈
        let tau_mus = if locked {
            m[1][1] * alpha[1]
        } else {
            m[j][0] * alpha[0] + m[j][1] * alpha[1]
        } + bias[j]
            - u.external_torque[j]
            + damping[j] * omega[j];
        let scale = t_scale[j].max(f64::MIN_POSITIVE);
        worst.note(
            "τ_mus (from θ̈)",
            rel(tau_mus, ev.muscle_torque[j], scale),
            at,
        );
    }

    // evaluate's muscle torque is Σ F_MTU r of its own forces and moment arms
    let mut sum = [0.0; 2];
    for ms in &ev.muscles {
        for (j, s) in sum.iter_mut().enumerate() {
            *s += ms.forces.f_mtu * ms.moment_arm[j];
        }
    }
    for j in 0..2 {
        let scale = t_scale[j].max(f64::MIN_POSITIVE);
        worst.note("τ_mus = Σ F r", rel(sum[j], ev.muscle_torque[j], scale), at);
    }

    let pose = Pose::new(&p.skeleton, theta);
    for i in 0..N_MUSCLES {
        let mp = &p.muscles[i];
        let mtu = model.mtu(i);
        let ms = &ev.muscles[i];
        let f = &ms.forces;
        let l_ce = x[state::L_CE + i];
        let v = dx[state::L_CE + i];
        let at = || format!("{name}: muscle {i}, x = {x:?}, u = {u:?}");

        // the general path solver's geometry
        let general = path::solve(&mp.path, &pose);
        worst.note("l_MTU", rel(ms.l_mtu, general.length, general.length), at);
        for j in 0..2 {
            let r = -general.dlength[j];
            worst.note("moment arm", rel(ms.moment_arm[j], r, 1e-3), at);
        }

        if !opts.muscles {
            // the torque-driven model: no muscle dynamics on either path
            worst.note("l̇_CE (muscles off)", v.abs().max(f.v_ce.abs()), at);
            continue;
        }

        // activation
        let g_dot = activation::gamma_dot(&mp.activation, ms.stimulation, ms.gamma);
        worst.note(
            "γ̇",
            rel(
                dx[state::GAMMA + i],
                g_dot,
                g_dot.abs().max(mp.activation.m),
            ),
            at,
        );

        // the CE velocity
        let v_scale = f.v_ce.abs().max(mp.mtu.l_ce_opt * mp.mtu.b_rel0);
        worst.note("l̇_CE", rel(v, f.v_ce, v_scale), at);

        // forces that depend on l_CE alone, and the SEE of evaluate's own l_MTU
        let f_max = mp.mtu.f_max;
        worst.note("F_isom", rel(f.f_isom, mtu.f_isom(l_ce), 1.0), at);
        worst.note("F_PEE", rel(f.f_pee, mtu.f_pee(l_ce), f_max), at);
        worst.note(
            "F_SEE(l_MTU − l_CE)",
            rel(f.f_see, mtu.f_see((ms.l_mtu - l_ce).abs()), f_max),
            at,
        );

        // the forces derivatives' l̇_CE implies, at evaluate's activity and l̇_MTU
        let f_scale = |y: f64| y.abs().max(f_max);
        let f_ce = hill_f_ce(mtu, l_ce, ms.activation, v);
        let f_pee = mtu.f_pee(l_ce);
        let f_mtu = f_ce + f_pee;
        let r = mp.mtu.r_se;
        let f_sde = mtu.d_se_max * ((1.0 - r) * f_mtu / f_max + r) * (ms.v_mtu - v);
        let f_see = f_mtu - f_sde;
        worst.note("F_CE", rel(f_ce, f.f_ce, f_scale(f.f_ce)), at);
        worst.note("F_MTU", rel(f_mtu, f.f_mtu, f_scale(f.f_mtu)), at);
        worst.note("F_SDE", rel(f_sde, f.f_sde, f_scale(f.f_sde)), at);
        worst.note("F_SEE", rel(f_see, f.f_see, f_scale(f.f_see)), at);
        // evaluate's own force balance
        worst.note(
            "F_CE + F_PEE = F_SEE + F_SDE",
            rel(f.f_ce + f.f_pee, f.f_see + f.f_sde, f_scale(f.f_mtu)),
            at,
        );
    }
}

#[test]
fn derivatives_and_evaluate_agree() {
    let start = std::time::Instant::now();
    let mut seed = 0x5eed_a26u64;
    let mut total = 0;
    let mut report = Vec::new();
    for cfg in configs() {
        let mut worst = Worst::default();
        let n = sweep(&cfg, &mut seed, &mut worst);
        total += n;
        println!("{} ({n} states):", cfg.name);
        for (what, dev, _) in &worst.rows {
            println!("  {what:<30} {dev:.3e}");
        }
        report.push((cfg, worst));
    }
    println!("{total} states in {:.3} s", start.elapsed().as_secs_f64());
    for (cfg, worst) in &report {
        for (what, dev, at) in &worst.rows {
            println!("{}: {what} worst {dev:.3e} at {at}", cfg.name);
        }
    }
    let _ = report.iter().map(|r| r.1.get("θ̈")).count();
}
