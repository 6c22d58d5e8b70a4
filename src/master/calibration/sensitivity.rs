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

use crate::control::ReflexGains;
use crate::master::calibration::calibrate::movement_spec;
use crate::master::calibration::open_loop_fit;
use crate::master::cosim::{self, Impulse, MasterError};
use crate::master::fmu::importer::Fmu;
use crate::master::paper::control_setting::ControlParams;
use crate::master::paper::criteria;
use crate::master::paper::experiments::pulse_onset;
use rayon::prelude::*;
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
    p.check().map_err(MasterError::Config)?;
    let sign = (p.flexion.end_deg - p.flexion.start_deg).signum();
    let gains = ReflexGains {
        kp: p.reflex.kp,
        kd: p.reflex.kd,
        delay: p.reflex.long_delay,
    };
    let open = open_loop_fit::open_loop(fmu, &p.flexion, p.robot_inertia)?;
    let reference = cosim::run(fmu, &movement_spec(p, &p.flexion, open, "reference"))?;
    let v0 = criteria::early_velocity(&reference.trace);
    let mut s = movement_spec(p, &p.flexion, open, "inertia_plus");
    s.extra_inertia += p.static_perturbations[0];
    s.reflex = Some((gains, Arc::new(reference.spindle.clone())));
    let d = criteria::dysmetria(&cosim::run(fmu, &s)?.trace, sign).0;
    let m = &p.flexion_dynamic;
    let open = open_loop_fit::open_loop(fmu, m, p.robot_inertia)?;
    let r = cosim::run(fmu, &movement_spec(p, m, open, "dynamic_reference"))?;
    let onset = pulse_onset(&r.trace, m, p.impulse_fraction);
    let mut s = movement_spec(p, m, open, "dynamic_against");
    s.reflex = Some((gains, Arc::new(r.spindle.clone())));
    s.impulse = Some(Impulse {
        start: onset,
        duration: p.impulse_duration,
        torque: -(m.end_deg - m.start_deg).signum() * p.impulse_torque,
    });
    let q = criteria::velocity_quotient(&cosim::run(fmu, &s)?.trace, onset, 0.0375);
    Ok([v0, d, q])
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

/// Computes every sensitivity, in parallel. A perturbed setting that fails (a runaway, an
/// infeasible equilibrium) gives NaN for its entries; a failing base is an error.
pub fn sensitivity(fmu: &Arc<Fmu>, p: &ControlParams) -> Result<Sensitivity, MasterError> {
    let mut fine = p.clone();
    fine.dt = p.reflex.long_delay * STEPS[0];
    let base = criteria_of(fmu, &fine)?;
    let jobs: Vec<(usize, usize, f64)> = (0..PARAMETERS.len())
        .flat_map(|k| (0..STEPS.len()).flat_map(move |e| [(k, e, 1.0), (k, e, -1.0)]))
        .collect();
    let values: Vec<[f64; 3]> = jobs
        .par_iter()
        .map(|&(k, e, sign)| {
            criteria_of(fmu, &scaled(&fine, k, 1.0 + sign * STEPS[e])).unwrap_or([f64::NAN; 3])
        })
        .collect();
    let mut s = vec![[[f64::NAN; 3]; 2]; PARAMETERS.len()];
    for (j, &(k, e, sign)) in jobs.iter().enumerate() {
        if sign < 0.0 {
            continue;
        }
        let (up, down) = (values[j], values[j + 1]);
        for c in 0..3 {
            s[k][e][c] = (up[c] - down[c]) / (2.0 * STEPS[e] * base[c]);
        }
    }
    Ok(Sensitivity {
        base,
        s,
        simulations: 5 * (jobs.len() + 1),
    })
}

/// The table as Markdown.
pub fn markdown(x: &Sensitivity, wall_seconds: f64) -> String {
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
    let _ = writeln!(
        s,
        "\n{} simulations in {wall_seconds:.1} s wall.",
        x.simulations
    );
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
