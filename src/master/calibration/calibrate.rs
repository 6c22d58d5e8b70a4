//! The paper's calibration (section 2.2.2–2.2.3), all three steps through the FMU:
//!
//! 1. equilibria of every movement ([`crate::master::calibration::open_loop_fit::equilibria`]);
//! 2. u_acc and t1 of every movement by Bayesian optimisation
//!    ([`crate::master::calibration::open_loop_fit::fit_open_loop`]);
//! 3. k_p, k_d and u_des,dec by a generalised pattern search (`crate::optim::pattern_search`,
//!    as Matlab's patternsearch) minimising eq. 5 over the four static perturbations
//!    (closed loop, 50 ms), each evaluation running the unperturbed reference and the four
//!    cases in parallel (rayon), each through its own FMU instance.
//!
//! The open-loop search stays inside the paper's structure of the triphasic pattern
//! ([`crate::master::paper::structure`]), and the report lists its checks for every
//! movement.
//!
//! Eq. 5 needs experimental targets ([`Targets`], a file the user supplies); without them
//! step 3 is not run and the parameters keep their k_p, k_d, u_des,dec.
//!
//! Departures and choices: the paper gives the order of the steps but not whether the open
//! loop is refitted once u_des,dec has changed. Here step 3 holds u_acc and t1 fixed (the
//! reference run, and with it λ(t), follows each u_des,dec tried), then step 2 is run once
//! more for every movement with the final u_des,dec, and eq. 5 is evaluated again on the
//! parameters that are written. The same u_des,dec, gains and delays serve every movement
//! (paper §2.3). A perturbed run the integrator gives up on (a runaway) costs
//! [`FAILED_CASE_COST`] for its case.

use crate::control::{ReflexGains, Triphasic};
use crate::master::calibration::open_loop_fit::{self, Equilibria, FitBudget, OpenLoopFit};
use crate::master::cosim::{self, MasterError, RunResult, SpindleReference};
use crate::master::fmu::importer::Fmu;
use crate::master::paper::control_setting::{ControlParams, Movement};
use crate::master::paper::criteria;
use crate::master::paper::targets::{Target, Targets, CASES};
use crate::optim::{self, OptimError, PatternOptions};
use rayon::prelude::*;
use std::sync::Arc;

/// Eq. 5 term of a case whose run fails or whose criteria are undefined.
pub const FAILED_CASE_COST: f64 = 1e4;

/// Δ early velocity [°/s] and Δ dysmetria [°] of the four static cases (in [`CASES`]
/// order), perturbed minus reference; NaN where a run failed or a criterion is undefined.
pub type Deltas = [(f64, f64); 4];

pub use crate::master::calibration::open_loop_fit::movement_spec;

/// The unperturbed reference run of the flexion with `open` and the four static cases
/// with the spindle reflex at `delay` (None: open loop), run in parallel. Returns the
/// reference run and the deltas.
pub fn static_deltas(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    open: Triphasic,
    delay: Option<f64>,
) -> Result<(RunResult, Deltas), MasterError> {
    let sign = (p.flexion.end_deg - p.flexion.start_deg).signum();
    let reference = cosim::run(fmu, &movement_spec(p, &p.flexion, open, "reference"))?;
    let base = criteria::evaluate(&reference.trace, sign, false);
    let lam: Arc<SpindleReference> = Arc::new(reference.spindle.clone());
    let deltas: Vec<Result<(f64, f64), MasterError>> = CASES
        .par_iter()
        .zip(p.static_perturbations)
        .map(|(case, value)| {
            let mut s = movement_spec(p, &p.flexion, open, case);
            if case.starts_with("inertia") {
                s.extra_inertia += value;
            } else {
                s.extra_damping += value;
            }
            if let Some(d) = delay {
                let g = ReflexGains {
                    kp: p.reflex.kp,
                    kd: p.reflex.kd,
                    delay: d,
                };
                s.reflex = Some((g, lam.clone()));
            }
            match cosim::run(fmu, &s) {
                Ok(r) => {
                    let c = criteria::evaluate(&r.trace, sign, false);
                    Ok((
                        c.early_velocity - base.early_velocity,
                        c.dysmetria - base.dysmetria,
                    ))
                }
                Err(MasterError::Fmu(_)) => Ok((f64::NAN, f64::NAN)),
                Err(e) => Err(e),
            }
        })
        .collect();
    let mut out = [(f64::NAN, f64::NAN); 4];
    for (o, d) in out.iter_mut().zip(deltas) {
        *o = d?;
    }
    Ok((reference, out))
}

/// Eq. 5 per case for the deltas ([`FAILED_CASE_COST`] where undefined).
pub fn eq5(targets: &Targets, d: &Deltas) -> [f64; 4] {
    core::array::from_fn(|k| {
        let c = targets.0[k].cost(d[k].0, d[k].1);
        if c.is_finite() {
            c
        } else {
            FAILED_CASE_COST
        }
    })
}

/// Bounds and budget of step 3.
#[derive(Debug, Clone, PartialEq)]
pub struct ReflexSearch {
    /// Bounds of k_p [–], k_d [s], u_des,dec [–].
    pub bounds: [(f64, f64); 3],
    /// Pattern-search options (mesh as a fraction of each bound's width).
    pub pattern: PatternOptions,
}

impl Default for ReflexSearch {
    fn default() -> Self {
        Self {
            bounds: [(0.0, 3.0), (0.0, 0.3), (0.01, 0.5)],
            pattern: PatternOptions {
                initial_mesh: 0.05,
                min_mesh: 1e-4,
                max_evals: 400,
                ..PatternOptions::default()
            },
        }
    }
}

/// The result of step 3.
#[derive(Debug, Clone, PartialEq)]
pub struct ReflexFit {
    /// k_p [–].
    pub kp: f64,
    /// k_d [s].
    pub kd: f64,
    /// u_des,dec [–].
    pub u_des_dec: f64,
    /// Eq. 5 at the optimum (the sum over the four cases).
    pub cost: f64,
    /// Cost evaluations made (each: one reference and four perturbed simulations).
    pub evaluations: usize,
    /// Why the search stopped.
    pub stop: String,
}

fn with_reflex(p: &ControlParams, x: &[f64]) -> ControlParams {
    let mut q = p.clone();
    q.reflex.kp = x[0];
    q.reflex.kd = x[1];
    for m in [
        &mut q.flexion,
        &mut q.flexion_dynamic,
        &mut q.extension_dynamic,
    ] {
        m.u_des_dec = x[2];
    }
    q
}

/// Eq. 5 (sum over the cases, closed loop at the long delay) of parameters `p`.
pub fn static_cost(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    targets: &Targets,
) -> Result<f64, MasterError> {
    let open = open_loop_fit::open_loop(fmu, &p.flexion, p.robot_inertia)?;
    let (_, d) = static_deltas(fmu, p, open, Some(p.reflex.long_delay))?;
    Ok(eq5(targets, &d).iter().sum())
}

/// Step 3: k_p, k_d, u_des,dec minimising eq. 5, by pattern search from the values in `p`
/// (projected into the bounds). u_acc and t1 stay as in `p`.
pub fn fit_reflex(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    targets: &Targets,
    search: &ReflexSearch,
) -> Result<ReflexFit, MasterError> {
    let e0 = open_loop_fit::equilibria(fmu, &p.flexion, p.robot_inertia)?;
    let cost = |x: &[f64]| -> Result<f64, MasterError> {
        let q = with_reflex(p, x);
        let e = match open_loop_fit::equilibrium(
            fmu,
            q.flexion.end_deg.to_radians(),
            x[2],
            q.flexion.u_min,
            q.flexion.constant_torque,
            q.robot_inertia,
        ) {
            // (field assignment, not `..e0`: rustc 1.95 hits an internal compiler error
            // on struct-update syntax with array fields inside a closure)
            Ok((u_dec, r)) => {
                let mut e = e0;
                e.u_dec = u_dec;
                e.residuals[2] = r.abs();
                e
            }
            // no braking posture at this co-contraction: not a candidate
            Err(MasterError::Config(_)) => return Ok(f64::INFINITY),
            Err(err) => return Err(err),
        };
        let open = open_loop_fit::pattern(&q.flexion, &e);
        let (_, d) = static_deltas(fmu, &q, open, Some(q.reflex.long_delay))?;
        Ok(eq5(targets, &d).iter().sum())
    };
    // u_des,dec stays below u_des: the paper's braking co-contraction is the lower one
    let mut b = search.bounds;
    b[2].1 = b[2].1.min(p.flexion.u_des * (1.0 - 1e-3));
    if !(b[2].1 > b[2].0) {
        return Err(MasterError::Config(format!(
            "reflex-gain search: u_des = {} leaves no room for u_des,dec in [{}, u_des)",
            p.flexion.u_des, b[2].0
        )));
    }
    let x0 = [
        p.reflex.kp.clamp(b[0].0, b[0].1),
        p.reflex.kd.clamp(b[1].0, b[1].1),
        p.flexion.u_des_dec.clamp(b[2].0, b[2].1),
    ];
    let r = optim::pattern_search(cost, &x0, &b, &search.pattern).map_err(|e| match e {
        OptimError::Callback(e) => e,
        other => MasterError::Config(format!("reflex-gain search: {other}")),
    })?;
    Ok(ReflexFit {
        kp: r.x[0],
        kd: r.x[1],
        u_des_dec: r.x[2],
        cost: r.f,
        evaluations: r.evaluations,
        stop: r.stop,
    })
}

/// Everything the calibration found.
#[derive(Debug, Clone)]
pub struct Calibration {
    /// The calibrated parameters (what `--write` stores).
    pub params: ControlParams,
    /// Step 1: (movement, equilibria) with the final parameters.
    pub equilibria: Vec<(String, Equilibria)>,
    /// Step 2 (after step 3, with the final u_des,dec): (movement, fit).
    pub open_loops: Vec<(String, OpenLoopFit)>,
    /// Step 2 before step 3, for the flexion.
    pub first_flexion_fit: OpenLoopFit,
    /// Step 3 (None without targets).
    pub reflex: Option<ReflexFit>,
    /// Eq. 5 per case with the final parameters: (closed loop 50 ms, open loop).
    pub table1: Option<([f64; 4], [f64; 4])>,
    /// The deltas behind it: (closed loop, open loop).
    pub deltas: Option<(Deltas, Deltas)>,
    /// Simulations made in all (equilibrium queries not counted).
    pub simulations: usize,
    /// The paper's structure checks of every calibrated open loop.
    pub structure: Vec<crate::master::paper::structure::StructureCheck>,
}

fn movements(p: &mut ControlParams) -> [(&'static str, &mut Movement); 3] {
    [
        ("flexion", &mut p.flexion),
        ("flexion_dynamic", &mut p.flexion_dynamic),
        ("extension_dynamic", &mut p.extension_dynamic),
    ]
}

/// Runs the three steps from `p` (its values are the start points) and returns the
/// calibrated parameters with the report. `progress` gets a line per stage.
pub fn calibrate(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    targets: Option<&Targets>,
    budget: &FitBudget,
    search: &ReflexSearch,
    progress: &mut dyn FnMut(&str),
) -> Result<Calibration, MasterError> {
    p.check().map_err(MasterError::Config)?;
    let mut q = p.clone();
    let mut simulations = 0usize;
    progress("step 1+2: equilibria and open loop of the flexion");
    let first = open_loop_fit::fit_open_loop(fmu, &q, &q.flexion, budget)?;
    simulations += first.simulations.0 + first.simulations.1;
    q.flexion.u_acc = first.u_acc;
    q.flexion.t1 = first.t1;
    let reflex = match targets {
        Some(t) => {
            progress("step 3: k_p, k_d, u_des,dec by pattern search on eq. 5");
            let r = fit_reflex(fmu, &q, t, search)?;
            simulations += 5 * r.evaluations;
            q = with_reflex(&q, &[r.kp, r.kd, r.u_des_dec]);
            Some(r)
        }
        None => None,
    };
    let mut open_loops = Vec::new();
    let mut equilibria = Vec::new();
    let mut structure = Vec::new();
    let p_fixed = q.clone();
    for (name, m) in movements(&mut q) {
        progress(&format!("step 1+2: equilibria and open loop of the {name}"));
        let fit = open_loop_fit::fit_open_loop(fmu, &p_fixed, m, budget)?;
        simulations += fit.simulations.0 + fit.simulations.1;
        m.u_acc = fit.u_acc;
        m.t1 = fit.t1;
        let e = open_loop_fit::equilibria(fmu, m, p_fixed.robot_inertia)?;
        structure.extend(crate::master::paper::structure::check(
            name,
            &open_loop_fit::pattern(m, &e),
            m.u_des,
            m.u_des_dec,
        ));
        equilibria.push((name.to_string(), e));
        open_loops.push((name.to_string(), fit));
    }
    let (table1, deltas) = match targets {
        Some(t) => {
            progress("eq. 5 with the calibrated parameters, closed and open loop");
            let open = open_loop_fit::pattern(&q.flexion, &equilibria[0].1);
            let (_, closed) = static_deltas(fmu, &q, open, Some(q.reflex.long_delay))?;
            let (_, open_d) = static_deltas(fmu, &q, open, None)?;
            simulations += 10;
            (
                Some((eq5(t, &closed), eq5(t, &open_d))),
                Some((closed, open_d)),
            )
        }
        None => (None, None),
    };
    q.provenance = provenance(p, targets, &reflex);
    Ok(Calibration {
        params: q,
        equilibria,
        open_loops,
        first_flexion_fit: first,
        reflex,
        table1,
        deltas,
        simulations,
        structure,
    })
}

fn provenance(p: &ControlParams, targets: Option<&Targets>, r: &Option<ReflexFit>) -> String {
    let step3 = match (targets, r) {
        (Some(t), Some(r)) => format!(
            "k_p, k_d, u_des_dec by pattern search on eq. 5 (sum {:.4}) against targets from: {}.",
            r.cost,
            t.0.iter()
                .map(|x: &Target| x.provenance.as_str())
                .collect::<Vec<_>>()
                .join("; ")
        ),
        _ => {
            "k_p, k_d, u_des_dec kept (no experimental targets given, eq. 5 not evaluated).".into()
        }
    };
    format!(
        "Calibrated with `arm26 calibrate` (equilibria; u_acc and t1 of every movement by Bayesian optimisation on the tracking error to minimum jerk). {step3} Started from: {}",
        p.provenance
    )
}

/// Targets generated from the model itself (the twin experiment): the closed-loop deltas
/// of `p` with each mean moved by a seeded uniform noise of ±`noise` relative, and SDs of
/// `sd_rel`·|mean| + `sd_floor` (°/s or °).
pub fn twin_targets(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    noise: f64,
    sd_rel: f64,
    sd_floor: f64,
    seed: u64,
) -> Result<Targets, MasterError> {
    let open = open_loop_fit::open_loop(fmu, &p.flexion, p.robot_inertia)?;
    let (_, d) = static_deltas(fmu, p, open, Some(p.reflex.long_delay))?;
    let mut rng = crate::optim::rng::SplitMix64::new(seed);
    let mut rows = Vec::new();
    for (k, (dv, dd)) in d.iter().enumerate() {
        if !(dv.is_finite() && dd.is_finite()) {
            return Err(MasterError::Config(format!(
                "twin targets: case {} has no finite criteria with these parameters",
                CASES[k]
            )));
        }
        let mut noisy = |x: f64| x * (1.0 + noise * (2.0 * rng.uniform() - 1.0));
        let (mv, md) = (noisy(*dv), noisy(*dd));
        rows.push(Target {
            dv0_mean: mv,
            dv0_sd: sd_rel * mv.abs() + sd_floor,
            dd_mean: md,
            dd_sd: sd_rel * md.abs() + sd_floor,
            provenance: format!(
                "twin experiment: the model at k_p {}, k_d {}, u_des_dec {}, noise ±{noise} relative (seed {seed})",
                p.reflex.kp, p.reflex.kd, p.flexion.u_des_dec
            ),
        });
    }
    let [a, b, c, e]: [Target; 4] = rows
        .try_into()
        .map_err(|_| MasterError::Config("twin targets: four cases expected".into()))?;
    Ok(Targets([a, b, c, e]))
}
