//! `arm26 sensitivity` (the paper's appendix): one-at-a-time relative sensitivities of the
//! criteria to each control parameter,
//!
//!   S = (c(p·(1+ε)) − c(p·(1−ε))) / (2 ε c(p)),   ε = 1 % and 10 %,
//!
//! i.e. the relative change of the criterion per relative change of the parameter (central
//! differences). The criteria, each from the run where it is defined and not near zero:
//! the early velocity of the unperturbed flexion, the dysmetria of the flexion with
//! increased inertia (closed loop, long delay; the unperturbed dysmetria is near zero, so a
//! relative measure of it would be meaningless), and the 37.5 ms velocity quotient of the
//! flexion with the pulse against the movement (closed loop, long delay). A movement
//! parameter (u_acc, t1, t2, u_des, u_des,dec) is changed in every movement alike; the
//! equilibria are recomputed for each change. All evaluations run in parallel (rayon).
//!
//! The reflex delay is a whole number of communication steps (the spindle's delay line);
//! ±1 % of 50 ms is not, so every row runs at a communication step of 1 % of the delay
//! (0.5 ms), the base included: the rows are then differences on one grid and comparable
//! with each other (a row on another grid would carry that grid's own error, which at 1 ms
//! is of the size of the reflex parameters' whole effect on the dysmetria). Four decimals
//! are printed: the reflex rows are small (the feedback is a few percent of the
//! stimulation), and at three two different small numbers can look the same.
//!
//! Like `explore`, the analysis is a plan ([`oat_plan`]: the base and the 32 perturbed
//! settings, with stable ids), the evaluation of every setting ([`evaluate_point`]) and a
//! merge ([`oat_assemble`]); [`sensitivity`] runs the three in memory, `arm26 sensitivity
//! --plan`, `arm26 evaluate` and `arm26 sensitivity --merge` through files. The global
//! analysis (Sobol indices) is [`crate::master::calibration::global`].

use crate::control::ReflexGains;
use crate::master::calibration::calibrate::movement_spec;
use crate::master::calibration::open_loop_fit;
use crate::master::calibration::sweep::{self, Item, Plan, Real};
use crate::master::cosim::{self, Impulse, MasterError};
use crate::master::fmu::importer::Fmu;
use crate::master::paper::control_setting::ControlParams;
use crate::master::paper::criteria;
use crate::master::paper::experiments::pulse_onset;
use crate::master::trace::Trace;
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// The control parameters varied, in table order.
pub const PARAMETERS: [&str; 8] = [
    "u_acc",
    "t1",
    "t2",
    "u_des",
    "u_des_dec",
    "kp",
    "kd",
    "delay",
];

/// The criteria, in table order.
pub const CRITERIA: [&str; 3] = [
    "early velocity (unperturbed)",
    "dysmetria (inertia +, closed loop)",
    "velocity quotient 37.5 ms (flexion, pulse against)",
];

/// The relative steps.
pub const STEPS: [f64; 2] = [0.01, 0.1];

fn scaled(p: &ControlParams, which: usize, factor: f64) -> ControlParams {
    let mut q = p.clone();
    for m in [
        &mut q.flexion,
        &mut q.flexion_dynamic,
        &mut q.extension_dynamic,
    ] {
        match which {
            0 => m.u_acc *= factor,
            1 => m.t1 *= factor,
            2 => m.t2 *= factor,
            3 => m.u_des *= factor,
            4 => m.u_des_dec *= factor,
            _ => {}
        }
    }
    match which {
        5 => q.reflex.kp *= factor,
        6 => q.reflex.kd *= factor,
        7 => q.reflex.long_delay *= factor,
        _ => {}
    }
    q
}

/// The three criteria of parameters `p` (NaN where undefined).
pub fn criteria_of(fmu: &Arc<Fmu>, p: &ControlParams) -> Result<[f64; 3], MasterError> {
    criteria_keeping(fmu, p, false).map(|(c, _)| c)
}

/// Simulations of one [`criteria_of`].
pub const SIMULATIONS_PER_POINT: usize = 5;

/// [`criteria_of`], with the traces of its four runs when `keep` is set.
pub fn criteria_keeping(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    keep: bool,
) -> Result<([f64; 3], Vec<Trace>), MasterError> {
    p.check().map_err(MasterError::Config)?;
    let mut traces = Vec::new();
    let mut kept = |t: &Trace| {
        if keep {
            traces.push(t.clone());
        }
    };
    let sign = (p.flexion.end_deg - p.flexion.start_deg).signum();
    let gains = ReflexGains {
        kp: p.reflex.kp,
        kd: p.reflex.kd,
        delay: p.reflex.long_delay,
    };
    let open = open_loop_fit::open_loop(fmu, &p.flexion, p.robot_inertia)?;
    let reference = cosim::run(fmu, &movement_spec(p, &p.flexion, open, "reference"))?;
    kept(&reference.trace);
    let v0 = criteria::early_velocity(&reference.trace);
    let mut s = movement_spec(p, &p.flexion, open, "inertia_plus");
    s.extra_inertia += p.static_perturbations[0];
    s.reflex = Some((gains, Arc::new(reference.spindle.clone())));
    let run = cosim::run(fmu, &s)?;
    kept(&run.trace);
    let d = criteria::dysmetria(&run.trace, sign).0;
    let m = &p.flexion_dynamic;
    let open = open_loop_fit::open_loop(fmu, m, p.robot_inertia)?;
    let r = cosim::run(fmu, &movement_spec(p, m, open, "dynamic_reference"))?;
    kept(&r.trace);
    let onset = pulse_onset(&r.trace, m, p.impulse_fraction);
    let mut s = movement_spec(p, m, open, "dynamic_against");
    s.reflex = Some((gains, Arc::new(r.spindle.clone())));
    s.impulse = Some(Impulse {
        start: onset,
        duration: p.impulse_duration,
        torque: -(m.end_deg - m.start_deg).signum() * p.impulse_torque,
    });
    let run = cosim::run(fmu, &s)?;
    kept(&run.trace);
    let q = criteria::velocity_quotient(&run.trace, onset, 0.0375);
    Ok(([v0, d, q], traces))
}

/// The criteria of one setting of a sensitivity plan, as a shard stores them.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CriteriaRow {
    /// The setting's id.
    pub id: u64,
    /// The criteria in [`CRITERIA`] order (NaN where undefined or failed).
    pub criteria: [Real; 3],
    /// Why the setting failed, if it did.
    pub error: Option<String>,
}

impl sweep::Row for CriteriaRow {
    fn id(&self) -> u64 {
        self.id
    }
}

/// The criteria of `p` as the row of setting `id` (a failure is a row with the error and
/// NaN criteria), and the traces when `keep` is set.
pub fn evaluate_point(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    id: u64,
    keep: bool,
) -> (CriteriaRow, Vec<Trace>) {
    match criteria_keeping(fmu, p, keep) {
        Ok((c, traces)) => (
            CriteriaRow {
                id,
                criteria: sweep::reals(c),
                error: None,
            },
            traces,
        ),
        Err(e) => (
            CriteriaRow {
                id,
                criteria: [Real(f64::NAN); 3],
                error: Some(e.to_string()),
            },
            Vec::new(),
        ),
    }
}

/// Plan kind of the one-at-a-time analysis.
pub const OAT_KIND: &str = "sensitivity-oat";

/// What generates the one-at-a-time plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OatOptions {
    /// The relative steps ([`STEPS`]).
    pub steps: [f64; 2],
    /// The communication step of every row [s] (1 % of the delay).
    pub dt: f64,
}

/// One setting of the one-at-a-time plan: the base, or one parameter scaled.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OatItem {
    /// Stable id (0: the base).
    pub id: u64,
    /// The parameter scaled ([`PARAMETERS`]); None for the base.
    pub parameter: Option<String>,
    /// The step ([`STEPS`] index); None for the base.
    pub step: Option<usize>,
    /// The factor (1 ± step).
    pub factor: f64,
}

impl Item for OatItem {
    fn id(&self) -> u64 {
        self.id
    }
}

/// The one-at-a-time plan.
pub type OatPlan = Plan<OatOptions, OatItem>;

/// The plan of [`sensitivity`] for parameters `p`: id 0 the base, then for each parameter
/// and step the factors 1 + step and 1 − step.
pub fn oat_plan(p: &ControlParams) -> Result<OatPlan, String> {
    let options = OatOptions {
        steps: STEPS,
        dt: p.reflex.long_delay * STEPS[0],
    };
    let mut items = vec![OatItem {
        id: 0,
        parameter: None,
        step: None,
        factor: 1.0,
    }];
    for name in PARAMETERS {
        for (e, step) in STEPS.iter().enumerate() {
            for sign in [1.0, -1.0] {
                items.push(OatItem {
                    id: items.len() as u64,
                    parameter: Some(name.to_owned()),
                    step: Some(e),
                    factor: 1.0 + sign * step,
                });
            }
        }
    }
    Plan::new(OAT_KIND, options, &sweep::hash_of(p)?, None, 0, items)
}

/// The parameters of one setting of the plan.
pub fn oat_point(
    p: &ControlParams,
    options: &OatOptions,
    item: &OatItem,
) -> Result<ControlParams, String> {
    let mut fine = p.clone();
    fine.dt = options.dt;
    match &item.parameter {
        None => Ok(fine),
        Some(name) => {
            let k = PARAMETERS
                .iter()
                .position(|x| x == name)
                .ok_or_else(|| format!("setting {}: unknown parameter {name:?}", item.id))?;
            Ok(scaled(&fine, k, item.factor))
        }
    }
}

/// The sensitivities from the rows of the plan's settings (in plan order). A failing base
/// is an error; a failing perturbed setting gives NaN for its entries.
pub fn oat_assemble(plan: &OatPlan, rows: &[CriteriaRow]) -> Result<Sensitivity, String> {
    let steps = plan.header.options.steps;
    let base_row = rows.first().ok_or("the plan has no base setting")?;
    if let Some(e) = &base_row.error {
        return Err(e.clone());
    }
    let base = sweep::floats(base_row.criteria);
    let mut s = vec![[[f64::NAN; 3]; 2]; PARAMETERS.len()];
    for (j, it) in plan.items.iter().enumerate().skip(1) {
        let (Some(name), Some(e)) = (&it.parameter, it.step) else {
            continue;
        };
        if it.factor < 1.0 {
            continue;
        }
        let k = PARAMETERS
            .iter()
            .position(|x| x == name)
            .ok_or_else(|| format!("setting {}: unknown parameter {name:?}", it.id))?;
        let down = plan.items.get(j + 1).zip(rows.get(j + 1));
        let Some((d, down)) =
            down.filter(|(d, _)| d.parameter == it.parameter && d.step == it.step)
        else {
            return Err(format!(
                "setting {}: its counterpart at 1 − step is missing",
                it.id
            ));
        };
        debug_assert!(d.factor < 1.0);
        let (up, down) = (
            sweep::floats(rows[j].criteria),
            sweep::floats(down.criteria),
        );
        let step = *steps
            .get(e)
            .ok_or_else(|| format!("setting {}: step {e}", it.id))?;
        for c in 0..3 {
            s[k][e][c] = (up[c] - down[c]) / (2.0 * step * base[c]);
        }
    }
    Ok(Sensitivity {
        base,
        s,
        simulations: SIMULATIONS_PER_POINT * plan.items.len(),
    })
}

/// The sensitivities: `s[parameter][step][criterion]`, with the criteria at `p`.
#[derive(Debug, Clone, PartialEq)]
pub struct Sensitivity {
    /// The criteria at the parameters themselves.
    pub base: [f64; 3],
    /// S for each parameter ([`PARAMETERS`]), step ([`STEPS`]) and criterion ([`CRITERIA`]).
    pub s: Vec<[[f64; 3]; 2]>,
    /// Simulations run.
    pub simulations: usize,
}

/// Computes every sensitivity, in parallel: the plan, every setting, the merge. A perturbed
/// setting that fails (a runaway, an infeasible equilibrium) gives NaN for its entries; a
/// failing base is an error.
pub fn sensitivity(fmu: &Arc<Fmu>, p: &ControlParams) -> Result<Sensitivity, MasterError> {
    let plan = oat_plan(p).map_err(MasterError::Config)?;
    let rows = sweep::run_items(
        &plan.items,
        &|it: &OatItem| match oat_point(p, &plan.header.options, it) {
            Ok(q) => evaluate_point(fmu, &q, it.id, false).0,
            Err(e) => CriteriaRow {
                id: it.id,
                criteria: [Real(f64::NAN); 3],
                error: Some(e),
            },
        },
        &|_, _| {},
    );
    oat_assemble(&plan, &rows).map_err(MasterError::Config)
}

/// The table as Markdown; `timing` says how long it took.
pub fn markdown(x: &Sensitivity, timing: &sweep::Timing) -> String {
    use std::fmt::Write as _;
    let mut s = String::from(
        "# Relative sensitivities S = (Δc/c)/(Δp/p), central differences at ±1 % and ±10 %\n\n",
    );
    let _ = writeln!(
        s,
        "Criteria at the parameters (communication step 0.5 ms): early velocity {:.3} °/s, dysmetria (inertia +) {:.3}°, velocity quotient {:.3}.\n",
        x.base[0], x.base[1], x.base[2]
    );
    s.push_str("| parameter |");
    for c in CRITERIA {
        let _ = write!(s, " {c} ±1 % | ±10 % |");
    }
    s.push_str("\n|---|---|---|---|---|---|---|\n");
    for (k, name) in PARAMETERS.iter().enumerate() {
        let _ = write!(s, "| {name} |");
        for c in 0..3 {
            let _ = write!(s, " {:+.4} | {:+.4} |", x.s[k][0][c], x.s[k][1][c]);
        }
        s.push('\n');
    }
    let _ = writeln!(s, "\n{} simulations in {}.", x.simulations, timing.text());
    s
}

/// The bar chart: one group per parameter, one bar per criterion and step.
pub fn bars(x: &Sensitivity) -> Vec<crate::master::output::figures::Bar> {
    let mut out = Vec::new();
    for (k, name) in PARAMETERS.iter().enumerate() {
        for (c, crit) in ["early velocity", "dysmetria", "quotient"]
            .iter()
            .enumerate()
        {
            for (e, step) in ["±1 %", "±10 %"].iter().enumerate() {
                out.push(crate::master::output::figures::Bar {
                    group: (*name).into(),
                    label: format!("{crit} {step}"),
                    value: x.s[k][e][c],
                });
            }
        }
    }
    out
}
