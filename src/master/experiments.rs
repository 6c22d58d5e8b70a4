//! The paper's experiments (sections 2.2–2.4 and 3), run through `Arm26.fmu`:
//! equilibria and the open loop, the reference flexion, the four static perturbations
//! (Bhanpuri 2014), the four torque pulses on top of a constant gravity-like torque
//! (Kalveram 2005), each closed-loop (50 and 25 ms) and open-loop, and the torque-driven
//! comparison without and with joint feedback. The findings of model-spec §8.1 are checked
//! and reported, holding or not.

use super::cosim::{self, Impulse, MasterError, RunResult, RunSpec, SpindleReference, TorqueDrive};
use super::criteria::{self, Criteria};
use super::importer::Fmu;
use super::params::{ControlParams, Movement};
use super::trace::Trace;
use crate::control::{JointPd, MinJerk, ReflexGains, Triphasic};
use crate::model::N_MUSCLES;
use std::sync::Arc;

/// Muscles the elbow movements use (the shoulder is locked).
const ELBOW: [usize; 4] = [2, 3, 4, 5];

/// The stimulation minimising Σ(u_i − u_des)² over the four elbow muscles subject to zero
/// net static elbow torque (paper eq. 3; the squared reading of spec §6.2), bounds
/// [u_min, 1]; the shoulder muscles stay at u_des. Returns the stimulations and the
/// residual torque [N m].
pub fn equilibrium(
    fmu: &Arc<Fmu>,
    angle: f64,
    u_des: f64,
    u_min: f64,
    external: f64,
    inertia: f64,
) -> Result<([f64; N_MUSCLES], f64), MasterError> {
    let torque = |u: &[f64; N_MUSCLES]| cosim::static_torque(fmu, angle, u, external, inertia);
    // KKT: u = clamp(u_des − μ ∇τ(u)). For a fixed direction g the constraint
    // τ(clamp(u_des − μ g)) = 0 is monotone in μ and solved exactly by bisection; then g is
    // updated at the new point until it stops changing.
    let at = |g: &[f64; 4], mu: f64| -> [f64; N_MUSCLES] {
        let mut u = [u_des; N_MUSCLES];
        for (k, &i) in ELBOW.iter().enumerate() {
            u[i] = (u_des - mu * g[k]).clamp(u_min, 1.0);
        }
        u
    };
    let gradient = |u: &[f64; N_MUSCLES]| -> Result<[f64; 4], MasterError> {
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
    let mut u = [u_des; N_MUSCLES];
    let mut g = gradient(&u)?;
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
        let (flo, fhi) = (torque(&at(&dir, lo))?, torque(&at(&dir, hi))?);
        if flo.signum() == fhi.signum() {
            return Err(MasterError::Config(format!(
                "no feasible equilibrium at {:.1}° with u_des = {u_des}: the elbow muscles cannot balance {external} N m (torque spans {fhi:.3} … {flo:.3} N m)",
                angle.to_degrees()
            )));
        }
        for _ in 0..200 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            let f = torque(&at(&dir, mid))?;
            if f == 0.0 {
                (lo, hi) = (mid, mid);
                break;
            }
            if f.signum() == flo.signum() {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let next = at(&dir, 0.5 * (lo + hi));
        tau = torque(&next)?;
        let g_next = gradient(&next)?;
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
    if !(tau.abs() <= 1e-9) {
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

/// The open loop of a movement: equilibria from the FMU, u_acc and t1 from the parameters.
pub fn open_loop(fmu: &Arc<Fmu>, m: &Movement, inertia: f64) -> Result<Triphasic, MasterError> {
    let start = m.start_deg.to_radians();
    let end = m.end_deg.to_radians();
    let (u0, _) = equilibrium(fmu, start, m.u_des, m.u_min, m.constant_torque, inertia)?;
    let (u_final, _) = equilibrium(fmu, end, m.u_des, m.u_min, m.constant_torque, inertia)?;
    let (u_dec, _) = equilibrium(fmu, end, m.u_des_dec, m.u_min, m.constant_torque, inertia)?;
    let flex = end > start;
    let agonists = core::array::from_fn(|i| {
        if flex {
            i == 2 || i == 4
        } else {
            i == 3 || i == 5
        }
    });
    let involved = core::array::from_fn(|i| ELBOW.contains(&i));
    Ok(Triphasic {
        u0,
        u_acc: m.u_acc,
        u_min: m.u_min,
        t1: m.t1,
        t2: m.t2,
        u_dec,
        u_final,
        agonists,
        involved,
    })
}

/// RMS difference between a run's elbow angle and the plan over [0, t2] [rad].
pub fn tracking_rms(trace: &Trace, plan: &MinJerk, t2: f64) -> f64 {
    let th = trace.column("elbow.angle").unwrap_or(&[]);
    let (mut s, mut n) = (0.0, 0usize);
    for (k, &t) in trace.time.iter().enumerate() {
        if t <= t2 {
            let e = th[k] - plan.angle(t);
            s += e * e;
            n += 1;
        }
    }
    if n == 0 {
        f64::NAN
    } else {
        (s / n as f64).sqrt()
    }
}

/// One run with its criteria.
#[derive(Debug, Clone)]
pub struct Run {
    /// Name (also the CSV file).
    pub name: String,
    /// What it is.
    pub description: String,
    /// Recorded outputs.
    pub trace: Trace,
    /// Criteria.
    pub criteria: Criteria,
}

/// Everything `reproduce` computes.
#[derive(Debug, Clone, Default)]
pub struct Report {
    /// All runs in order.
    pub runs: Vec<Run>,
    /// Open loops used: (movement name, pattern, RMS tracking error [°]).
    pub open_loops: Vec<(String, Triphasic, f64)>,
    /// Static perturbations: (case, variant, Δ early velocity [°/s], Δ dysmetria [°]).
    pub static_deltas: Vec<(String, String, f64, f64)>,
    /// Dynamic perturbations: (case, variant, quotient 37.5 ms, quotient 100 ms).
    pub quotients: Vec<(String, String, f64, f64)>,
    /// Findings of spec §8.1: (finding, holds, detail).
    pub findings: Vec<(String, bool, String)>,
}

impl Report {
    /// The run of that name.
    pub fn run(&self, name: &str) -> Option<&Run> {
        self.runs.iter().find(|r| r.name == name)
    }
}

/// The experiments `arm26 run` knows, with a description.
pub fn catalogue() -> Vec<(&'static str, &'static str)> {
    vec![
        ("reference", "unperturbed flexion, open loop (= closed loop: the feedback is zero)"),
        ("static", "inertia +/−, damping +/− (Bhanpuri 2014): closed loop 50 and 25 ms, open loop, torque-driven"),
        ("dynamic", "±5 N m for 37.5 ms at 25 % of the movement on a −1.5 N m constant torque (Kalveram 2005), flexion and extension"),
        ("all", "everything above (what `reproduce` runs)"),
    ]
}

struct Ctx<'a> {
    fmu: &'a Arc<Fmu>,
    p: &'a ControlParams,
}

impl Ctx<'_> {
    fn spec(&self, name: &str, m: &Movement, open: Triphasic) -> RunSpec {
        RunSpec {
            name: name.into(),
            start_angle: m.start_deg.to_radians(),
            open_loop: Some(open),
            reflex: None,
            torque_drive: None,
            extra_inertia: self.p.robot_inertia,
            extra_damping: 0.0,
            constant_torque: m.constant_torque,
            impulse: None,
            duration: self.p.duration,
            dt: self.p.dt,
        }
    }

    fn joint_pd(&self) -> JointPd {
        let f = &self.p.torque_feedback;
        JointPd {
            kp: f.kp,
            kd: f.kd,
            delay: f.delay,
        }
    }

    fn gains(&self, delay: f64) -> ReflexGains {
        ReflexGains {
            kp: self.p.reflex.kp,
            kd: self.p.reflex.kd,
            delay,
        }
    }

    fn record(
        &self,
        report: &mut Report,
        spec: &RunSpec,
        description: &str,
        sign: f64,
    ) -> Result<RunResult, MasterError> {
        let r = cosim::run(self.fmu, spec)?;
        let c = criteria::evaluate(&r.trace, sign);
        report.runs.push(Run {
            name: spec.name.clone(),
            description: description.into(),
            trace: r.trace.clone(),
            criteria: c,
        });
        Ok(r)
    }
}

/// Runs `which` ("reference", "static", "dynamic" or "all"); `progress` gets each run's name.
pub fn reproduce(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    which: &str,
    progress: &mut dyn FnMut(&str),
) -> Result<Report, MasterError> {
    p.check().map_err(MasterError::Config)?;
    if !catalogue().iter().any(|(n, _)| *n == which) {
        return Err(MasterError::Config(format!(
            "unknown experiment {which:?}; `arm26 list` shows them"
        )));
    }
    let ctx = Ctx { fmu, p };
    let mut report = Report::default();
    let sign = (p.flexion.end_deg - p.flexion.start_deg).signum();
    // reference flexion: the open loop alone (its fibre lengths are the reflex reference)
    progress("equilibria (flexion)");
    let open = open_loop(fmu, &p.flexion, p.robot_inertia)?;
    let plan = plan(&p.flexion);
    progress("reference");
    let reference = ctx.record(
        &mut report,
        &ctx.spec("reference", &p.flexion, open),
        "unperturbed flexion, open loop",
        sign,
    )?;
    let rms = tracking_rms(&reference.trace, &plan, p.flexion.t2).to_degrees();
    report.open_loops.push(("flexion".into(), open, rms));
    let lam = Arc::new(reference.spindle.clone());
    // the closed loop without a perturbation reproduces the reference exactly
    let mut closed_ref = ctx.spec("reference_closed_50ms", &p.flexion, open);
    closed_ref.reflex = Some((ctx.gains(p.reflex.long_delay), lam.clone()));
    progress("reference_closed_50ms");
    let cr = ctx.record(
        &mut report,
        &closed_ref,
        "unperturbed flexion with the 50 ms reflex (feedback must be zero)",
        sign,
    )?;
    let fb_zero = cr
        .trace
        .names
        .iter()
        .enumerate()
        .filter(|(_, n)| n.starts_with("u_closed."))
        .all(|(k, _)| cr.trace.values[k].iter().all(|v| *v == 0.0));
    report.findings.push((
        "unperturbed: open loop tracks minimum jerk; feedback exactly zero".into(),
        fb_zero && rms <= 1.0,
        format!(
            "RMS to minimum jerk {rms:.2}° (goal ≤ 1°); feedback {}",
            if fb_zero { "exactly zero" } else { "NOT zero" }
        ),
    ));
    if which == "static" || which == "all" {
        run_static(&ctx, &mut report, open, &lam, &reference, sign, progress)?;
    }
    if which == "dynamic" || which == "all" {
        run_dynamic(&ctx, &mut report, progress)?;
    }
    Ok(report)
}

const STATIC_CASES: [&str; 4] = [
    "inertia_plus",
    "inertia_minus",
    "damping_plus",
    "damping_minus",
];

fn run_static(
    ctx: &Ctx<'_>,
    report: &mut Report,
    open: Triphasic,
    lam: &Arc<SpindleReference>,
    reference: &RunResult,
    sign: f64,
    progress: &mut dyn FnMut(&str),
) -> Result<(), MasterError> {
    let p = ctx.p;
    let base = criteria::evaluate(&reference.trace, sign);
    // torque-driven reference: the recorded net muscle torque, muscles off
    let drive = |fb: Option<JointPd>| torque_drive(reference, fb);
    let pd = ctx.joint_pd();
    let mut torque_base = ctx.spec("torque_reference", &p.flexion, open);
    torque_base.open_loop = None;
    torque_base.torque_drive = Some(drive(None));
    progress("torque_reference");
    let tb = ctx.record(
        report,
        &torque_base,
        "torque-driven model, unperturbed, driven by the reference muscle torque",
        sign,
    )?;
    let tb_c = criteria::evaluate(&tb.trace, sign);
    for (case, value) in STATIC_CASES.iter().zip(p.static_perturbations) {
        let variants: [(&str, Option<f64>, bool, bool); 5] = [
            ("closed_50ms", Some(p.reflex.long_delay), false, false),
            ("closed_25ms", Some(p.reflex.short_delay), false, false),
            ("open", None, false, false),
            ("torque_open", None, true, false),
            ("torque_feedback", None, true, true),
        ];
        for (variant, delay, torque, fb) in variants {
            let name = format!("static_{case}_{variant}");
            progress(&name);
            let mut s = ctx.spec(&name, &p.flexion, open);
            if case.starts_with("inertia") {
                s.extra_inertia += value;
            } else {
                s.extra_damping += value;
            }
            if let Some(d) = delay {
                s.reflex = Some((ctx.gains(d), lam.clone()));
            }
            if torque {
                s.open_loop = None;
                s.torque_drive = Some(drive(fb.then_some(pd)));
            }
            let r = ctx.record(report, &s, &format!("{case} ({value}), {variant}"), sign)?;
            let c = criteria::evaluate(&r.trace, sign);
            let b = if torque { &tb_c } else { &base };
            report.static_deltas.push((
                (*case).into(),
                variant.into(),
                c.early_velocity - b.early_velocity,
                c.dysmetria - b.dysmetria,
            ));
        }
    }
    static_findings(report, p);
    Ok(())
}

fn delta<'a>(
    report: &'a Report,
    case: &str,
    variant: &str,
) -> Option<&'a (String, String, f64, f64)> {
    report
        .static_deltas
        .iter()
        .find(|d| d.0 == case && d.1 == variant)
}

fn static_findings(report: &mut Report, p: &ControlParams) {
    let mut f = Vec::new();
    let get = |c: &str, v: &str| delta(report, c, v).map_or((f64::NAN, f64::NAN), |d| (d.2, d.3));
    let expect = [
        ("inertia_plus", -1.0, 1.0),
        ("inertia_minus", 1.0, -1.0),
        ("damping_plus", -1.0, -1.0),
        ("damping_minus", 1.0, 1.0),
    ];
    for (case, sv, sd) in expect {
        let (dv, dd) = get(case, "closed_50ms");
        let holds = dv * sv > 0.0 && dd * sd > 0.0;
        let word = |s: f64| if s > 0.0 { "↑" } else { "↓" };
        f.push((
            format!(
                "{case}: early velocity {} and dysmetria {} (closed loop 50 ms)",
                word(sv),
                word(sd)
            ),
            holds,
            format!("Δv0 = {dv:+.2} °/s, Δd = {dd:+.2}°"),
        ));
    }
    let (_, d_open) = get("inertia_plus", "open");
    let (_, d_torque) = get("inertia_plus", "torque_open");
    f.push((
        "inertia_plus overshoots with the open-loop muscle model, undershoots with the open-loop torque model".into(),
        d_open > 0.0 && d_torque < 0.0,
        format!("Δd open loop {d_open:+.2}°, torque model {d_torque:+.2}°"),
    ));
    let target = p.flexion.end_deg;
    let miss: Vec<f64> = STATIC_CASES
        .iter()
        .filter_map(|c| {
            report
                .run(&format!("static_{c}_torque_open"))
                .map(|r| (r.criteria.final_angle - target).abs())
        })
        .collect();
    let miss_min = miss.iter().copied().fold(f64::INFINITY, f64::min);
    f.push((
        "torque-driven model without feedback misses the target".into(),
        miss_min > 1.0,
        format!("smallest final error of the four cases {miss_min:.2}° (> 1° counts as missed)"),
    ));
    let osc = STATIC_CASES
        .iter()
        .filter(|c| {
            report
                .run(&format!("static_{c}_torque_feedback"))
                .is_some_and(|r| crossings(&r.trace, target.to_radians(), p.flexion.t2) >= 2)
        })
        .count();
    f.push((
        "torque-driven model with 100 ms feedback oscillates around the target".into(),
        osc >= 2,
        format!("{osc} of 4 cases cross the target at least twice after t2"),
    ));
    let share = |v: &str| {
        STATIC_CASES
            .iter()
            .filter_map(|c| {
                report
                    .run(&format!("static_{c}_{v}"))
                    .map(|r| r.criteria.feedback_share)
            })
            .fold(0.0f64, f64::max)
    };
    f.push(share_finding(
        "static",
        share("closed_50ms"),
        share("closed_25ms"),
    ));
    f.push(forces_finding(
        report,
        "static_inertia_plus_closed_50ms",
        "reference",
        "inertia_plus",
    ));
    report.findings.extend(f);
}

/// The paper's bound on the feedback share: below 34 % (50 ms) and 16 % (25 ms).
fn share_finding(kind: &str, s50: f64, s25: f64) -> (String, bool, String) {
    (
        format!("{kind}: feedback share below 34 % (50 ms) and 16 % (25 ms)"),
        s50 < 0.34 && s25 < 0.16,
        format!(
            "peak share {:.1} % (50 ms), {:.1} % (25 ms)",
            100.0 * s50,
            100.0 * s25
        ),
    )
}

/// The torque-driven model's drive: the reference run's muscle torque and trajectory.
fn torque_drive(r: &RunResult, feedback: Option<JointPd>) -> Arc<TorqueDrive> {
    Arc::new(TorqueDrive {
        torque: r.grid_torque.clone(),
        angle: r.grid_angle.clone(),
        velocity: r.grid_velocity.clone(),
        feedback,
    })
}

/// The largest rise of each force over the reference run, at the reference's times [N]:
/// (elbow-flexor F_MTU, its contact force at ellipse 1, the elbow constraint force).
fn force_rise(run: &Trace, reference: &Trace) -> [f64; 3] {
    let cols = [
        "Elbow_flexor.F_MTU",
        "Elbow_flexor.ellipse1.contact_force",
        "elbow.constraint_force",
    ];
    cols.map(|c| {
        let r = reference.column(c).unwrap_or(&[]);
        reference
            .time
            .iter()
            .zip(r)
            .filter_map(|(t, fr)| run.at(c, *t).map(|fp| fp - fr))
            .fold(f64::NEG_INFINITY, f64::max)
    })
}

/// The Fig. 9 finding: the perturbed run raises all three forces above the reference.
fn forces_finding(
    report: &Report,
    run: &str,
    reference: &str,
    what: &str,
) -> (String, bool, String) {
    let rise = match (report.run(run), report.run(reference)) {
        (Some(a), Some(b)) => force_rise(&a.trace, &b.trace),
        _ => [f64::NAN; 3],
    };
    (
        format!("{what} raises muscle, contact and joint constraint forces (Fig. 9)"),
        rise.iter().all(|r| *r > 0.0),
        format!("largest rise over the reference: F_MTU {:+.1} N, contact {:+.1} N, constraint {:+.1} N", rise[0], rise[1], rise[2]),
    )
}

/// Number of sign changes of (θ − target) after `t_from`.
fn crossings(t: &Trace, target: f64, t_from: f64) -> usize {
    let th = t.column("elbow.angle").unwrap_or(&[]);
    let mut last = 0.0f64;
    let mut n = 0;
    for (k, &x) in t.time.iter().enumerate() {
        if x < t_from {
            continue;
        }
        let e = th[k] - target;
        if e != 0.0 {
            if last != 0.0 && e.signum() != last.signum() {
                n += 1;
            }
            last = e;
        }
    }
    n
}

/// A run variant: name, reflex delay (closed loop), torque model (with its feedback).
type Variant<'a> = (&'a str, Option<f64>, Option<Option<JointPd>>);

fn run_dynamic(
    ctx: &Ctx<'_>,
    report: &mut Report,
    progress: &mut dyn FnMut(&str),
) -> Result<(), MasterError> {
    let p = ctx.p;
    let mut rows = Vec::new();
    for (mv_name, m) in [
        ("flexion", &p.flexion_dynamic),
        ("extension", &p.extension_dynamic),
    ] {
        progress(&format!("equilibria ({mv_name}, constant torque)"));
        let open = open_loop(ctx.fmu, m, p.robot_inertia)?;
        let sign = (m.end_deg - m.start_deg).signum();
        let name = format!("dynamic_{mv_name}_reference");
        progress(&name);
        let r = ctx.record(
            report,
            &ctx.spec(&name, m, open),
            &format!(
                "{mv_name} with the constant {} N m torque, unperturbed",
                m.constant_torque
            ),
            sign,
        )?;
        report.open_loops.push((
            format!("{mv_name}_dynamic"),
            open,
            tracking_rms(&r.trace, &plan(m), m.t2).to_degrees(),
        ));
        // pulse onset: 25 % of the movement done in the reference run
        let th = r.trace.column("elbow.angle").unwrap_or(&[]);
        let (a0, a1) = (m.start_deg.to_radians(), m.end_deg.to_radians());
        let goal = a0 + p.impulse_fraction * (a1 - a0);
        let k = th
            .iter()
            .position(|x| (x - goal) * sign >= 0.0)
            .unwrap_or(0);
        let onset = (r.trace.time[k] / p.dt).round() * p.dt;
        let lam = Arc::new(r.spindle.clone());
        let pd = ctx.joint_pd();
        let drive = |fb: Option<JointPd>| torque_drive(&r, fb);
        for (dir, torque) in [
            ("with", sign * p.impulse_torque),
            ("against", -sign * p.impulse_torque),
        ] {
            let variants: [Variant; 5] = [
                ("closed_50ms", Some(p.reflex.long_delay), None),
                ("closed_25ms", Some(p.reflex.short_delay), None),
                ("open", None, None),
                ("torque_open", None, Some(None)),
                ("torque_feedback", None, Some(Some(pd))),
            ];
            for (variant, delay, torque_model) in variants {
                let name = format!("dynamic_{mv_name}_{dir}_{variant}");
                progress(&name);
                let mut s = ctx.spec(&name, m, open);
                s.impulse = Some(Impulse {
                    start: onset,
                    duration: p.impulse_duration,
                    torque,
                });
                if let Some(d) = delay {
                    s.reflex = Some((ctx.gains(d), lam.clone()));
                }
                if let Some(fb) = torque_model {
                    s.open_loop = None;
                    s.torque_drive = Some(drive(fb));
                }
                let run = ctx.record(report, &s, &format!("{mv_name}, pulse {torque:+} N m {dir} the movement at {onset:.3} s, {variant}"), sign)?;
                let q1 = criteria::velocity_quotient(&run.trace, onset, 0.0375);
                let q2 = criteria::velocity_quotient(&run.trace, onset, 0.1);
                let reversed = run
                    .trace
                    .column("elbow.velocity")
                    .unwrap_or(&[])
                    .iter()
                    .zip(&run.trace.time)
                    .any(|(v, t)| *t > onset && *t < onset + 0.1 && v * sign < 0.0);
                report
                    .quotients
                    .push((format!("{mv_name}_{dir}"), variant.into(), q1, q2));
                rows.push((
                    format!("{mv_name}_{dir}"),
                    variant.to_string(),
                    q1,
                    reversed,
                    criteria::feedback_share(&run.trace),
                ));
            }
        }
    }
    let mut f = Vec::new();
    for (case, variant, q, reversed, _) in rows.iter().filter(|r| r.1 == "closed_50ms") {
        let with = case.ends_with("with");
        let holds = if with {
            *q < 1.0
        } else {
            *q > 1.0 && !reversed
        };
        f.push((
            format!(
                "{case}: the pulse {} the velocity after 37.5 ms ({variant}){}",
                if with { "raises" } else { "lowers" },
                if with {
                    ""
                } else {
                    " without reversing the movement"
                }
            ),
            holds,
            format!(
                "quotient {q:.2} (paper: ≈ {}){}",
                if with { "0.5" } else { "2" },
                if *reversed {
                    "; the movement reverses"
                } else {
                    ""
                }
            ),
        ));
    }
    let share = |v: &str| {
        rows.iter()
            .filter(|r| r.1 == v)
            .map(|r| r.4)
            .fold(0.0f64, f64::max)
    };
    f.push(share_finding(
        "dynamic",
        share("closed_50ms"),
        share("closed_25ms"),
    ));
    f.push(forces_finding(
        report,
        "dynamic_flexion_against_closed_50ms",
        "dynamic_flexion_reference",
        "flexion with a pulse against the movement",
    ));
    report.findings.extend(f);
    Ok(())
}

/// Fits u_acc and t1 of a movement so that the open loop tracks the minimum-jerk plan
/// (least RMS angle error over [0, t2]) by a compass search from the given values: a
/// deterministic, derivative-free local method (issue 5 replaces it with the paper's
/// Bayesian optimisation). Returns (u_acc, t1, RMS [rad], evaluations).
pub fn fit_open_loop(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    m: &Movement,
) -> Result<(f64, f64, f64, usize), MasterError> {
    let base = open_loop(fmu, m, p.robot_inertia)?;
    let plan = plan(m);
    let mut evals = 0usize;
    let mut cost = |u_acc: f64, t1: f64| -> Result<f64, MasterError> {
        evals += 1;
        let mut open = base;
        open.u_acc = u_acc;
        open.t1 = t1;
        let spec = RunSpec {
            name: "fit".into(),
            start_angle: m.start_deg.to_radians(),
            open_loop: Some(open),
            reflex: None,
            torque_drive: None,
            extra_inertia: p.robot_inertia,
            extra_damping: 0.0,
            constant_torque: m.constant_torque,
            impulse: None,
            duration: m.t2,
            dt: p.dt,
        };
        Ok(tracking_rms(&cosim::run(fmu, &spec)?.trace, &plan, m.t2))
    };
    let (mut x, mut y) = (m.u_acc, m.t1);
    let mut best = cost(x, y)?;
    let (mut sx, mut sy) = (0.05, 0.02);
    while sx > 1e-4 || sy > 1e-4 {
        let mut improved = false;
        for (dx, dy) in [(sx, 0.0), (-sx, 0.0), (0.0, sy), (0.0, -sy)] {
            let (nx, ny) = (
                (x + dx).clamp(m.u_min, 1.0),
                (y + dy).clamp(0.1 + p.dt, m.t2),
            );
            let c = cost(nx, ny)?;
            if c < best {
                (x, y, best, improved) = (nx, ny, c, true);
                break;
            }
        }
        if !improved {
            sx *= 0.5;
            sy *= 0.5;
        }
    }
    Ok((x, y, best, evals))
}
