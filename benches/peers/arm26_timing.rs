//! The Arm26 side of the peer benchmark (`benches/peers/`): times the 1 s reference
//! flexion (src/reference.rs) natively (`Simulation`) and through `Arm26.fmu` with the
//! project's own importer (`arm26::master`), at several relative tolerances, and reports for
//! each the accuracy reached against the same path's tight-tolerance run. Prints one JSON
//! line. With `--card FILE` it also writes the model card the Python peers build their arms
//! from (segments, muscle parameters, fixed via points replacing the slots, the excitations
//! equivalent to our stimulations, our own trajectory), so no number is copied by hand.
//!
//! `cargo run --release --example peer_timing -- [--fmu FILE] [--card FILE] [--grid S]
//!  [--repeats N] [--rtols LIST] [--tight RTOL] [--methods LIST]`
//!
//! - `--grid`: communication/output step (default 0.01 s); the stimulation is held over each
//!   step and the elbow angle compared at every grid point.
//! - `--rtols`: comma-separated relative tolerances to time
//!   (default 1e-3,…,1e-8); the absolute tolerance is always 1e-3·rtol (what the FMU uses).
//! - `--tight`: tolerance of the reference run of each path (default 1e-12); a run at ten
//!   times it is compared with it to show how accurate that reference is.
//! - `--repeats`: timed runs per setting, the median is reported (default 21).
//! - `--methods`: native integrators to time, of auto (the default: the explicit pair by
//!   tolerance, Bogacki–Shampine from 1e-6 up, Dormand–Prince below, falling back
//!   to Rosenbrock), explicit, implicit; the FMU always uses auto.
//! - `--fmu`: `Arm26.fmu` to time through `arm26::master` (left out without it).

use arm26::master::Fmu;
use arm26::model::{activation, Arm26, ArmParams, Body, MUSCLE_NAMES, N_MUSCLES};
use arm26::reference;
use arm26::simulation::Simulation;
use arm26::solver::{Control, Method};
use serde_json::{json, Value};
use std::time::Instant;

type Res<T> = Result<T, Box<dyn std::error::Error>>;

fn main() {
    if let Err(e) = run() {
        eprintln!("peer_timing: {e}");
        std::process::exit(1);
    }
}

struct Args {
    fmu: Option<String>,
    card: Option<String>,
    grid: f64,
    repeats: usize,
    rtols: Vec<f64>,
    tight: f64,
    methods: Vec<Method>,
}

fn parse_f64(flag: &str, v: &str) -> Res<f64> {
    v.trim()
        .parse::<f64>()
        .map_err(|_| format!("{flag} {v:?} is not a number").into())
}

fn parse_args() -> Res<Args> {
    let mut a = Args {
        fmu: None,
        card: None,
        grid: 0.01,
        repeats: 21,
        rtols: vec![1e-3, 1e-4, 1e-5, 1e-6, 1e-7, 1e-8],
        tight: 1e-12,
        methods: vec![Method::Auto],
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut value = || it.next().ok_or_else(|| format!("{flag} needs a value"));
        match flag.as_str() {
            "--fmu" => a.fmu = Some(value()?),
            "--card" => a.card = Some(value()?),
            "--grid" => a.grid = parse_f64("--grid", &value()?)?,
            "--tight" => a.tight = parse_f64("--tight", &value()?)?,
            "--repeats" => {
                let v = value()?;
                a.repeats = v
                    .parse()
                    .map_err(|_| format!("--repeats {v:?} is not a whole number"))?;
            }
            "--methods" => {
                a.methods = value()?
                    .split(',')
                    .map(|m| match m.trim() {
                        "auto" => Ok(Method::Auto),
                        "explicit" => Ok(Method::Explicit),
                        "implicit" => Ok(Method::Implicit),
                        other => Err(format!(
                            "--methods: {other:?} is not auto, explicit or implicit"
                        )),
                    })
                    .collect::<Result<_, _>>()?;
            }
            "--rtols" => {
                a.rtols = value()?
                    .split(',')
                    .map(|s| parse_f64("--rtols", s))
                    .collect::<Res<_>>()?;
            }
            "-h" | "--help" => {
                println!("usage: peer_timing [--fmu FILE] [--card FILE] [--grid S] [--repeats N] [--rtols LIST] [--tight RTOL] [--methods auto,explicit,implicit]");
                std::process::exit(0);
            }
            other => return Err(format!("unknown argument {other:?}").into()),
        }
    }
    let steps = reference::DURATION / a.grid;
    if !(a.grid > 0.0 && a.grid <= 0.1 && (steps - steps.round()).abs() < 1e-9) {
        return Err(format!(
            "--grid {}: must divide 1 s into whole steps, at most 0.1 s",
            a.grid
        )
        .into());
    }
    for &t in a.rtols.iter().chain([&a.tight]) {
        if !(t > 0.0 && t < 1.0) {
            return Err(format!("tolerance {t} must be in (0, 1)").into());
        }
    }
    if a.repeats == 0 {
        return Err("--repeats must be at least 1".into());
    }
    Ok(a)
}

/// Grid times t_0 = 0 … t_n = 1 s.
fn grid(dt: f64) -> Vec<f64> {
    let n = (reference::DURATION / dt).round() as usize;
    (0..=n).map(|k| k as f64 * dt).collect()
}

/// One native run: elbow angle at every grid point, and the work counters.
fn native_run(
    model: &Arm26,
    rtol: f64,
    method: Method,
    times: &[f64],
) -> Res<(Vec<f64>, u64, u64)> {
    let mut sim = Simulation::new(model.clone(), &reference::initial_conditions())?;
    sim.set_control(Control {
        rtol,
        atol: 1e-3 * rtol,
        method,
        ..Control::default()
    })?;
    let mut out = Vec::with_capacity(times.len());
    out.push(sim.elbow_angle());
    for w in times.windows(2) {
        for (i, u) in reference::stimulation(w[0]).iter().enumerate() {
            sim.set_stimulation(i, *u)?;
        }
        sim.step_to(w[1])?;
        out.push(sim.elbow_angle());
    }
    Ok((out, sim.stats().rhs, sim.stats().steps))
}

/// One run through the FMU: instantiate, initialise with the hold-phase stimulation, then
/// per grid step set the six stimulations, fmi2DoStep, read the elbow angle.
fn fmu_run(fmu: &std::sync::Arc<Fmu>, vr: &Vrs, rtol: f64, times: &[f64]) -> Res<Vec<f64>> {
    let mut inst = fmu.instantiate("peer_timing", false, false)?;
    inst.setup_experiment(Some(rtol), 0.0, Some(reference::DURATION))?;
    inst.enter_initialization_mode()?;
    inst.set_real(&vr.stim, &reference::stimulation(0.0))?;
    inst.exit_initialization_mode()?;
    let mut angle = [0.0];
    let mut out = Vec::with_capacity(times.len());
    inst.get_real(&[vr.elbow], &mut angle)?;
    out.push(angle[0]);
    for w in times.windows(2) {
        inst.set_real(&vr.stim, &reference::stimulation(w[0]))?;
        inst.do_step(w[0], w[1] - w[0])?;
        inst.get_real(&[vr.elbow], &mut angle)?;
        out.push(angle[0]);
    }
    inst.terminate()?;
    Ok(out)
}

struct Vrs {
    stim: Vec<u32>,
    elbow: u32,
}

fn method_name(m: Method) -> &'static str {
    match m {
        Method::Auto => "explicit pair by tolerance, Rosenbrock fallback",
        Method::Explicit => "explicit pair only",
        Method::Implicit => "Rosenbrock 2(3) only",
    }
}

fn max_abs_diff(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        0.5 * (v[n / 2 - 1] + v[n / 2])
    }
}

/// CPU time of this process [s] (Linux `clock_gettime(CLOCK_PROCESS_CPUTIME_ID)`, NaN
/// elsewhere): less sensitive than wall time to other jobs on a shared machine.
#[cfg(target_os = "linux")]
fn cpu_time() -> f64 {
    #[repr(C)]
    struct Timespec {
        tv_sec: i64,
        tv_nsec: i64,
    }
    extern "C" {
        fn clock_gettime(clock: i32, ts: *mut Timespec) -> i32;
    }
    const CLOCK_PROCESS_CPUTIME_ID: i32 = 2;
    let mut ts = Timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `ts` is a valid, writable timespec (64-bit Linux layout); the call only writes it
    let rc = unsafe { clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &mut ts) };
    if rc == 0 {
        ts.tv_sec as f64 + ts.tv_nsec as f64 * 1e-9
    } else {
        f64::NAN
    }
}
#[cfg(not(target_os = "linux"))]
fn cpu_time() -> f64 {
    f64::NAN
}

/// The timings of one setting.
struct Timing<T> {
    wall_median: f64,
    wall_min: f64,
    cpu_median: f64,
    last: T,
}

/// Times `f` `repeats` times after one warm-up run.
fn time_it<T>(repeats: usize, mut f: impl FnMut() -> Res<T>) -> Res<Timing<T>> {
    let mut last = f()?;
    let mut walls = Vec::with_capacity(repeats);
    let mut cpus = Vec::with_capacity(repeats);
    for _ in 0..repeats {
        let (c0, t0) = (cpu_time(), Instant::now());
        last = f()?;
        walls.push(t0.elapsed().as_secs_f64());
        cpus.push(cpu_time() - c0);
    }
    Ok(Timing {
        wall_median: median(walls.clone()),
        wall_min: walls.iter().cloned().fold(f64::INFINITY, f64::min),
        cpu_median: median(cpus),
        last,
    })
}

fn run() -> Res<()> {
    let args = parse_args()?;
    let model = Arm26::new(ArmParams::default())?;
    let times = grid(args.grid);
    let mut rows = Vec::new();

    let (tight_native, tight_rhs, tight_steps) =
        native_run(&model, args.tight, Method::Auto, &times)?;
    // how far a run at 10× the tight tolerance is from the tight run: bounds the tight
    // run's own error (the accuracy column is only meaningful above it)
    let looser = (10.0 * args.tight).min(0.1);
    let (check, _, _) = native_run(&model, looser, Method::Auto, &times)?;
    let tight_check = max_abs_diff(&check, &tight_native);
    for (&rtol, &method) in args
        .rtols
        .iter()
        .flat_map(|r| args.methods.iter().map(move |m| (r, m)))
    {
        let t = time_it(args.repeats, || native_run(&model, rtol, method, &times))?;
        let (angles, rhs, steps) = &t.last;
        rows.push(json!({
            "peer": "Arm26 native",
            "variant": "native",
            "method": method_name(method),
            "rtol": rtol,
            "atol": 1e-3 * rtol,
            "accuracy_rad": max_abs_diff(angles, &tight_native),
            "wall_median_s": t.wall_median,
            "wall_min_s": t.wall_min,
            "cpu_median_s": t.cpu_median,
            "sim_per_wall": reference::DURATION / t.wall_median,
            "sim_per_cpu": reference::DURATION / t.cpu_median,
            "rhs": rhs,
            "steps": steps,
            "final_angle_deg": angles.last().copied().unwrap_or(f64::NAN).to_degrees(),
        }));
    }

    let mut fmu_note = Value::Null;
    if let Some(path) = &args.fmu {
        let fmu = Fmu::load(path).map_err(|e| format!("cannot load {path}: {e}"))?;
        let vr = Vrs {
            stim: MUSCLE_NAMES
                .iter()
                .map(|m| fmu.real(&format!("{m}.u")))
                .collect::<Result<_, _>>()?,
            elbow: fmu.real("elbow.angle")?,
        };
        let tight_fmu = fmu_run(&fmu, &vr, args.tight, &times)?;
        fmu_note = json!({
            "tight_vs_native_tight_rad": max_abs_diff(&tight_fmu, &tight_native),
        });
        for &rtol in &args.rtols {
            let t = time_it(args.repeats, || fmu_run(&fmu, &vr, rtol, &times))?;
            rows.push(json!({
                "peer": "Arm26.fmu (Rust master)",
                "variant": "fmu-rust-master",
                "rtol": rtol,
                "atol": 1e-3 * rtol,
                "accuracy_rad": max_abs_diff(&t.last, &tight_fmu),
                "wall_median_s": t.wall_median,
                "wall_min_s": t.wall_min,
                "cpu_median_s": t.cpu_median,
                "sim_per_wall": reference::DURATION / t.wall_median,
                "sim_per_cpu": reference::DURATION / t.cpu_median,
                "final_angle_deg": t.last.last().copied().unwrap_or(f64::NAN).to_degrees(),
            }));
        }
    }

    if let Some(card) = &args.card {
        let c = model_card(&model, &times, &tight_native)?;
        let text = serde_json::to_string_pretty(&c)?;
        std::fs::write(card, text).map_err(|e| format!("cannot write {card}: {e}"))?;
    }

    let out = json!({
        "peer": "arm26",
        "grid_s": args.grid,
        "repeats": args.repeats,
        "tight_rtol": args.tight,
        "tight_check_rad": tight_check,
        "tight_native": {"rhs": tight_rhs, "steps": tight_steps,
                         "final_angle_deg": tight_native.last().copied().unwrap_or(f64::NAN).to_degrees()},
        "fmu": fmu_note,
        "rows": rows,
    });
    println!("{out}");
    Ok(())
}

/// A point given relative to its body's proximal joint, in OpenSim/MuJoCo axes: x anterior,
/// y along our z (superior), so a hanging segment points along −y.
fn joint_frame(model: &Arm26, body: Body, p: [f64; 2]) -> Value {
    let sk = &model.params().skeleton;
    let (name, dz) = match body {
        Body::Thorax => ("ground", 0.0),
        Body::UpperArm => ("upper_arm", sk.upper_arm.com),
        Body::Forearm => ("forearm", sk.forearm.com),
    };
    // thorax points are absolute; shift so that the shoulder centre is the origin
    let (x, z) = match body {
        Body::Thorax => (p[0] - sk.shoulder[0], p[1] - sk.shoulder[1]),
        _ => (p[0], p[1] - dz),
    };
    json!({"body": name, "p": [x, z]})
}

/// Everything the Python peers build their arms from.
fn model_card(model: &Arm26, times: &[f64], tight: &[f64]) -> Res<Value> {
    let p = model.params();
    let sk = &p.skeleton;
    let theta0 = reference::initial_angles();
    let x0 = model.initial_state(theta0, [0.0; 2], reference::PHASES[0])?;
    let deg = |d: f64| d.to_radians();
    // the posture at which the slots are frozen into via points: mid-movement
    let theta_via = [p.options.shoulder_angle, deg(75.0)];
    let pose_via = arm26::model::Pose::new(sk, theta_via);
    let mut muscles = Vec::new();
    for (i, name) in MUSCLE_NAMES.iter().enumerate() {
        let m = &p.muscles[i];
        let mtu = &m.mtu;
        let l_rel0 = x0[arm26::model::state::L_CE + i] / mtu.l_ce_opt;
        let sol = arm26::model::path::solve(&m.path, &pose_via);
        let mut points = vec![joint_frame(model, m.path.origin.body, m.path.origin.p)];
        for (k, e) in m.path.ellipses.iter().enumerate() {
            let slot = e.slot();
            let s = sol.s[k];
            let q = [e.r[0] + s * slot[0], e.r[1] + s * slot[1]];
            let mut v = joint_frame(model, e.body, q);
            // a slot whose point sits inside it at the via posture deflects nothing there:
            // the peers leave it out (the path runs straight), otherwise it becomes a via point
            let active = sol.is_active(k);
            v["from_ellipse"] =
                json!({"k": k + 1, "h": e.h, "s_at_via_posture": s, "active": active});
            points.push(v);
        }
        points.push(joint_frame(
            model,
            m.path.insertion.body,
            m.path.insertion.p,
        ));
        // our l_MTU and moment arms over the movement, for checking the peers' paths
        let mut check = Vec::new();
        for d in [60.0, 75.0, 90.0] {
            let pose = arm26::model::Pose::new(sk, [p.options.shoulder_angle, deg(d)]);
            let ps = arm26::model::path::solve(&m.path, &pose);
            check.push(json!({"elbow_deg": d, "l_mtu": ps.length, "slot_s": ps.s,
                              "moment_arm_elbow": -ps.dlength[1],
                              "moment_arm_shoulder": -ps.dlength[0]}));
        }
        // tendon strain at F_max (spec §1.3)
        let k_l = mtu.delta_f_see0 / (mtu.delta_u_see_l * mtu.l_see0);
        let strain_fmax = if mtu.f_max > mtu.delta_f_see0 {
            mtu.delta_u_see_nll + (mtu.f_max - mtu.delta_f_see0) / (k_l * mtu.l_see0)
        } else {
            let nu = mtu.delta_u_see_nll / mtu.delta_u_see_l;
            mtu.delta_u_see_nll * (mtu.f_max / mtu.delta_f_see0).powf(1.0 / nu)
        };
        let excitation: Vec<f64> = reference::PHASES
            .iter()
            .map(|u| activation::activity(&m.activation, u[i], l_rel0))
            .collect();
        muscles.push(json!({
            "name": name,
            "f_max": mtu.f_max,
            "l_ce_opt": mtu.l_ce_opt,
            "l_see0": mtu.l_see0,
            "tendon": {"strain_at_f_max": strain_fmax,
                       "toe_force_rel": mtu.delta_f_see0 / mtu.f_max,
                       "toe_strain": mtu.delta_u_see_nll,
                       "linear_stiffness_rel": k_l * mtu.l_see0 / mtu.f_max},
            "force_length": {"delta_w_asc": mtu.delta_w_asc, "delta_w_des": mtu.delta_w_des,
                             "nu_asc": mtu.nu_ce_asc, "nu_des": mtu.nu_ce_des},
            "pee": {"l_pee0_rel": mtu.l_pee0_rel, "nu_pee": mtu.nu_pee, "f_pee": mtu.f_pee},
            "hill": {"a_rel0": mtu.a_rel0, "b_rel0": mtu.b_rel0, "f_e": mtu.f_e, "s_e": mtu.s_e},
            "sde": {"d_se": mtu.d_se, "r_se": mtu.r_se},
            "activation": {"m": m.activation.m, "c": m.activation.c, "eta": m.activation.eta,
                           "k": m.activation.k, "q0": m.activation.q0, "nu": m.activation.nu},
            "l_ce0": x0[arm26::model::state::L_CE + i],
            "l_rel0": l_rel0,
            "excitation_per_phase": excitation,
            "path": points,
            "path_check": check,
        }));
    }
    let seg = |s: &arm26::model::SegmentParams| json!({"mass": s.mass, "com": s.com, "length": s.length, "inertia": s.inertia});
    Ok(json!({
        "source": "arm26::ArmParams::default() (the 2019 Arm26 set, tests/data/arm26-2019/parameters.json)",
        "frames": "points relative to the body's proximal joint; x anterior, y superior (our z); joint axes along +z; angles flexion positive, 0 = hanging down",
        "shoulder_locked_deg": p.options.shoulder_angle.to_degrees(),
        "gravity": p.options.gravity,
        "initial_angles_rad": theta0,
        "switch_times": reference::SWITCH_TIMES,
        "duration": reference::DURATION,
        "stimulation_per_phase": reference::PHASES,
        "n_muscles": N_MUSCLES,
        "via_posture_elbow_deg": 75.0,
        "segments": {"upper_arm": seg(&sk.upper_arm), "forearm": seg(&sk.forearm)},
        "muscles": muscles,
        "reference": {"time": times, "elbow_angle": tight},
    }))
}
