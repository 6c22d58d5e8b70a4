//! Steps 1 and 2 of the paper's calibration (section 2.2.2; spec §6.2), through the FMU:
//!
//! 1. **Equilibria**: the stimulation holding a posture minimises Σ(u_i − u_des)² over the
//!    four elbow muscles subject to zero net static elbow torque (every MTU in internal force
//!    balance at steady-state activation, as the FMU computes it in initialization mode),
//!    bounds [u_min, 1]; the shoulder muscles stay at u_des.
//! 2. **Open loop**: u_acc and t1 of the triphasic pattern by Bayesian optimisation
//!    (`crate::optim::bayes_minimize`, a Gaussian-process surrogate with expected
//!    improvement, Brochu et al. 2010) of the summed squared difference between the
//!    simulated elbow angle and the minimum-jerk plan on the communication grid over
//!    [0, t2].
//!
//! Departures: the paper writes the equilibrium sum without the square (spec §9: the squared
//! reading); after the Bayesian optimisation short pattern searches polish the best point of
//! each of up to three distinct basins it found (the surrogate locates the basins, the local
//! searches their floors; both results are reported).

use crate::control::{MinJerk, Triphasic};
use crate::master::cosim::{self, MasterError, RunSpec, StaticProbe};
use crate::master::fmu::importer::Fmu;
use crate::master::paper::control_setting::{ControlParams, Movement};
use crate::master::paper::structure::BURST;
use crate::master::trace::Trace;
use crate::model::N_MUSCLES;
use crate::optim::{self, BayesOptions, OptimError, PatternOptions};
use std::sync::Arc;

/// Muscles the elbow movements use (the shoulder is locked).
pub const ELBOW: [usize; 4] = [2, 3, 4, 5];

/// Largest static-torque residual an equilibrium may keep [N m].
pub const RESIDUAL_LIMIT: f64 = 1e-9;

/// The stimulation minimising Σ(u_i − u_des)² over the four elbow muscles subject to zero
/// net static elbow torque (paper eq. 3; the squared reading of spec §6.2), bounds
/// [u_min, 1], with `external` [N m] acting on the elbow at `angle` [rad]. Returns the
/// stimulations and the residual torque [N m]; fails, naming the posture, when no
/// stimulation in the bounds balances the elbow.
pub fn equilibrium(
    fmu: &Arc<Fmu>,
    angle: f64,
    u_des: f64,
    u_min: f64,
    external: f64,
    inertia: f64,
) -> Result<([f64; N_MUSCLES], f64), MasterError> {
    if !(u_des.is_finite() && u_min.is_finite() && (0.0..=1.0).contains(&u_min)) {
        return Err(MasterError::Config(format!(
            "equilibrium: u_des = {u_des} and u_min = {u_min} must be finite, u_min in [0, 1]"
        )));
    }
    let mut probe = StaticProbe::new(fmu, inertia)?;
    let mut torque = |u: &[f64; N_MUSCLES]| probe.torque(angle, u, external);
    // KKT: u = clamp(u_des − μ ∇τ(u)). For a fixed direction g the constraint
    // τ(clamp(u_des − μ g)) = 0 is monotone in μ and solved by regula falsi (Illinois);
    // then g is updated at the new point until it stops turning.
    let at = |g: &[f64; 4], mu: f64| -> [f64; N_MUSCLES] {
        let mut u = [u_des.clamp(u_min, 1.0); N_MUSCLES];
        for (k, &i) in ELBOW.iter().enumerate() {
            u[i] = (u_des - mu * g[k]).clamp(u_min, 1.0);
        }
        u
    };
    let gradient = |u: &[f64; N_MUSCLES],
                    torque: &mut dyn FnMut(&[f64; N_MUSCLES]) -> Result<f64, MasterError>|
     -> Result<[f64; 4], MasterError> {
        let mut g = [0.0; 4];
        for (k, &i) in ELBOW.iter().enumerate() {
            let h = 1e-6;
            let (mut a, mut b) = (*u, *u);
            a[i] += h;
            b[i] -= h;
            g[k] = (torque(&a)? - torque(&b)?) / (2.0 * h);
        }
        Ok(g)
    };
    let mut u = at(&[0.0; 4], 0.0);
    let mut g = gradient(&u, &mut torque)?;
    let mut tau = torque(&u)?;
    for _ in 0..30 {
        let norm = g.iter().map(|x| x * x).sum::<f64>().sqrt();
        if !(norm > 0.0) {
            break;
        }
        let dir = g.map(|x| x / norm);
        // bracket μ: all stimulations saturate within |μ| ≤ 2/min|dir| (or at 1e3)
        let reach = dir
            .iter()
            .filter(|x| x.abs() > 1e-12)
            .map(|x| 2.0 / x.abs())
            .fold(0.0f64, f64::max)
            .min(1e3);
        let (mut lo, mut hi) = (-reach, reach);
        let (mut flo, mut fhi) = (torque(&at(&dir, lo))?, torque(&at(&dir, hi))?);
        if flo.signum() == fhi.signum() {
            return Err(MasterError::Config(format!(
                "no feasible equilibrium at {:.1}° with u_des = {u_des}: the elbow muscles cannot balance {external} N m (torque spans {fhi:.3} … {flo:.3} N m)",
                angle.to_degrees()
            )));
        }
        let mut mu = 0.5 * (lo + hi);
        let mut side = 0i8;
        for _ in 0..200 {
            mu = (lo * fhi - hi * flo) / (fhi - flo);
            if !(mu > lo && mu < hi) {
                mu = 0.5 * (lo + hi);
            }
            let f = torque(&at(&dir, mu))?;
            if f.abs() <= 0.01 * RESIDUAL_LIMIT || hi - lo <= 1e-15 * reach {
                break;
            }
            if f.signum() == flo.signum() {
                (lo, flo) = (mu, f);
                if side == -1 {
                    fhi *= 0.5;
                }
                side = -1;
            } else {
                (hi, fhi) = (mu, f);
                if side == 1 {
                    flo *= 0.5;
                }
                side = 1;
            }
        }
        let next = at(&dir, mu);
        tau = torque(&next)?;
        let g_next = gradient(&next, &mut torque)?;
        let n2 = g_next.iter().map(|x| x * x).sum::<f64>().sqrt();
        let turn = (0..4)
            .map(|k| (g_next[k] / n2 - dir[k]).abs())
            .fold(0.0, f64::max);
        u = next;
        g = g_next;
        if turn < 1e-9 {
            break;
        }
    }
    if !(tau.abs() <= RESIDUAL_LIMIT) {
        return Err(MasterError::Config(format!(
            "no equilibrium found at {:.1}° with u_des = {u_des}: residual torque {tau:e} N m (stimulations {u:?})",
            angle.to_degrees()
        )));
    }
    Ok((u, tau))
}

/// The planned trajectory of a movement.
pub fn plan(m: &Movement) -> MinJerk {
    MinJerk {
        start: m.start_deg.to_radians(),
        end: m.end_deg.to_radians(),
        onset: crate::control::triphasic::ONSET,
        duration: m.duration,
    }
}

/// The three equilibria of a movement and their residual torques [N m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Equilibria {
    /// Holding the start posture with co-contraction u_des.
    pub u0: [f64; N_MUSCLES],
    /// Holding the final posture with co-contraction u_des.
    pub u_final: [f64; N_MUSCLES],
    /// Holding the final posture with co-contraction u_des,dec (the braking phase).
    pub u_dec: [f64; N_MUSCLES],
    /// |residual torque| of each, in that order [N m].
    pub residuals: [f64; 3],
}

/// Step 1 for one movement: its three equilibria, through the FMU.
pub fn equilibria(fmu: &Arc<Fmu>, m: &Movement, inertia: f64) -> Result<Equilibria, MasterError> {
    let start = m.start_deg.to_radians();
    let end = m.end_deg.to_radians();
    let (u0, r0) = equilibrium(fmu, start, m.u_des, m.u_min, m.constant_torque, inertia)?;
    let (u_final, r1) = equilibrium(fmu, end, m.u_des, m.u_min, m.constant_torque, inertia)?;
    let (u_dec, r2) = equilibrium(fmu, end, m.u_des_dec, m.u_min, m.constant_torque, inertia)?;
    Ok(Equilibria {
        u0,
        u_final,
        u_dec,
        residuals: [r0.abs(), r1.abs(), r2.abs()],
    })
}

/// The triphasic pattern of a movement from its equilibria and its u_acc, t1.
pub fn pattern(m: &Movement, e: &Equilibria) -> Triphasic {
    let flex = m.end_deg > m.start_deg;
    Triphasic {
        u0: e.u0,
        u_acc: m.u_acc,
        u_min: m.u_min,
        t1: m.t1,
        t2: m.t2,
        u_dec: e.u_dec,
        u_final: e.u_final,
        agonists: core::array::from_fn(|i| {
            if flex {
                i == 2 || i == 4
            } else {
                i == 3 || i == 5
            }
        }),
        involved: core::array::from_fn(|i| ELBOW.contains(&i)),
    }
}

/// The open loop of a movement: equilibria from the FMU, u_acc and t1 from the parameters.
pub fn open_loop(fmu: &Arc<Fmu>, m: &Movement, inertia: f64) -> Result<Triphasic, MasterError> {
    Ok(pattern(m, &equilibria(fmu, m, inertia)?))
}

/// (summed squared error [rad²], points) between a run's elbow angle and the plan on the
/// uniform communication grid (step `dt`) over [0, t2]; the extra points on switching
/// times are left out, so the count does not depend on t1.
fn tracking_error(trace: &Trace, plan: &MinJerk, t2: f64, dt: f64) -> (f64, usize) {
    let th = trace.column("elbow.angle").unwrap_or(&[]);
    let (mut s, mut n) = (0.0, 0usize);
    for (k, &t) in trace.time.iter().enumerate() {
        let on_grid = ((t / dt).round() * dt - t).abs() < 1e-9;
        if on_grid && t <= t2 + 1e-12 {
            let e = th.get(k).copied().unwrap_or(f64::NAN) - plan.angle(t);
            s += e * e;
            n += 1;
        }
    }
    (s, n)
}

/// RMS difference between a run's elbow angle and the plan on the grid of step `dt` over
/// [0, t2] [rad].
pub fn tracking_rms(trace: &Trace, plan: &MinJerk, t2: f64, dt: f64) -> f64 {
    match tracking_error(trace, plan, t2, dt) {
        (_, 0) => f64::NAN,
        (s, n) => (s / n as f64).sqrt(),
    }
}

/// The run specification of a movement with its open loop (no perturbation, no feedback;
/// the robot's inertia and damping, the movement's constant torque, the run's duration).
pub fn movement_spec(p: &ControlParams, m: &Movement, open: Triphasic, name: &str) -> RunSpec {
    RunSpec {
        name: name.into(),
        start_angle: m.start_deg.to_radians(),
        open_loop: Some(open),
        reflex: None,
        torque_drive: None,
        extra_inertia: p.robot_inertia,
        extra_damping: p.robot_damping,
        constant_torque: m.constant_torque,
        impulse: None,
        duration: p.duration,
        dt: p.dt,
        fixed_grid: false,
        record_geometry: false,
    }
}

/// Budget of the open-loop fit.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FitBudget {
    /// Simulations of the Bayesian optimisation (initial design included).
    pub bayes: usize,
    /// Simulations of each polishing pattern search afterwards (0: none); one from the
    /// best point of each of up to three distinct basins the BO found.
    pub polish: usize,
    /// Seed of the optimiser's random initial design and candidates.
    pub seed: u64,
    /// Communication step of the fit's simulations [s]; `None`: the parameters' `dt`. The
    /// tracking error is then summed on this coarser grid. The open loop is piecewise
    /// constant and its switching times are communication points anyway, so a coarser grid
    /// only lets the integrator take its own steps instead of stopping every `dt`
    /// (`arm26 explore` uses 0.01 s: about 3x cheaper simulations).
    pub grid: Option<f64>,
}

impl Default for FitBudget {
    fn default() -> Self {
        Self {
            bayes: 45,
            polish: 30,
            seed: 2020,
            grid: None,
        }
    }
}

/// The result of step 2 for one movement.
#[derive(Debug, Clone, PartialEq)]
pub struct OpenLoopFit {
    /// Agonist stimulation of the acceleration phase [–].
    pub u_acc: f64,
    /// End of the acceleration phase [s].
    pub t1: f64,
    /// RMS angle error to the minimum-jerk plan over [0, t2] [rad].
    pub rms: f64,
    /// RMS after the Bayesian optimisation alone [rad].
    pub rms_bayes: f64,
    /// Simulations made (Bayesian optimisation, polish: up to three pattern searches of the
    /// polish budget each).
    pub simulations: (usize, usize),
    /// Why the Bayesian optimisation stopped.
    pub stop: String,
}

/// Bounds of the open-loop search, derived from the equilibria so that every point inside
/// has the paper's structure: u_acc ∈ [(1 + [`BURST`]) · max over the agonists of (u0,
/// u_final), 1], t1 ∈ [0.1 s + dt, t2 − dt].
pub fn open_loop_bounds(pattern: &Triphasic, dt: f64) -> [(f64, f64); 2] {
    let hold = (0..N_MUSCLES)
        .filter(|&i| pattern.agonists[i] && pattern.involved[i])
        .map(|i| pattern.u0[i].max(pattern.u_final[i]))
        .fold(0.0f64, f64::max);
    [
        ((hold * (1.0 + BURST)).min(1.0), 1.0),
        (crate::control::triphasic::ONSET + dt, pattern.t2 - dt),
    ]
}

/// Step 2 for one movement: u_acc and t1 minimising the summed squared tracking error
/// (Bayesian optimisation, then a short pattern search from its best point). The
/// movement's own u_acc, t1 are the first point evaluated. A simulation that fails (a
/// runaway the integrator gives up on) counts as a failed point, not as an error.
pub fn fit_open_loop(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    m: &Movement,
    budget: &FitBudget,
) -> Result<OpenLoopFit, MasterError> {
    let dt = budget.grid.unwrap_or(p.dt);
    if !(dt.is_finite() && dt > 0.0 && dt <= m.t2) {
        return Err(MasterError::Config(format!(
            "open-loop fit: communication step {dt} s must be in (0, t2 = {} s]",
            m.t2
        )));
    }
    let e = equilibria(fmu, m, p.robot_inertia)?;
    let base = pattern(m, &e);
    let plan = plan(m);
    let cost = |x: &[f64]| -> Result<f64, MasterError> {
        let mut open = base;
        open.u_acc = x[0];
        open.t1 = x[1];
        let spec = RunSpec {
            duration: m.t2,
            dt,
            ..movement_spec(p, m, open, "fit")
        };
        match cosim::run(fmu, &spec) {
            Ok(r) => Ok(tracking_error(&r.trace, &plan, m.t2, dt).0),
            Err(MasterError::Fmu(_)) => Ok(f64::NAN),
            Err(e) => Err(e),
        }
    };
    let bounds = open_loop_bounds(&base, dt.min(p.dt));
    let inside = |v: f64, (lo, hi): (f64, f64)| v.clamp(lo, hi);
    let start = vec![inside(m.u_acc, bounds[0]), inside(m.t1, bounds[1])];
    let opts = BayesOptions {
        initial: 8,
        max_evals: budget.bayes.max(9),
        seed: budget.seed,
        start: vec![start],
        ..BayesOptions::default()
    };
    let unwrap = |e: OptimError<MasterError>| match e {
        OptimError::Callback(e) => e,
        other => MasterError::Config(format!("open-loop fit: {other}")),
    };
    let bo = optim::bayes_minimize(cost, &bounds, &opts).map_err(unwrap)?;
    let n_points = |s: f64| s / ((m.t2 / dt).round() + 1.0);
    let rms_bayes = n_points(bo.f).sqrt();
    // polish from the best BO point of each of up to three distinct basins (points at
    // least 0.1 apart in coordinates scaled to the bounds): the cost has several valleys
    let scaled = |x: &[f64]| -> Vec<f64> {
        x.iter()
            .zip(&bounds)
            .map(|(v, (lo, hi))| (v - lo) / (hi - lo))
            .collect()
    };
    let mut ranked: Vec<&(Vec<f64>, f64)> =
        bo.history.iter().filter(|(_, f)| f.is_finite()).collect();
    ranked.sort_by(|a, b| a.1.total_cmp(&b.1));
    let mut seeds: Vec<Vec<f64>> = Vec::new();
    for (x, _) in ranked {
        let u = scaled(x);
        let far = seeds.iter().all(|s| {
            let v = scaled(s);
            u.iter().zip(&v).map(|(a, b)| (a - b).powi(2)).sum::<f64>() > 0.01
        });
        if far {
            seeds.push(x.clone());
        }
        if seeds.len() == 3 {
            break;
        }
    }
    let (mut x, mut f, mut polish) = (bo.x.clone(), bo.f, 0);
    if budget.polish > 0 {
        let po = PatternOptions {
            initial_mesh: 0.02,
            min_mesh: 1e-4,
            max_evals: budget.polish,
            ..PatternOptions::default()
        };
        for s in &seeds {
            let r = optim::pattern_search(cost, s, &bounds, &po).map_err(unwrap)?;
            polish += r.evaluations;
            if r.f < f {
                (x, f) = (r.x, r.f);
            }
        }
    }
    Ok(OpenLoopFit {
        u_acc: x[0],
        t1: x[1],
        rms: n_points(f).sqrt(),
        rms_bayes,
        simulations: (bo.evaluations, polish),
        stop: bo.stop,
    })
}
