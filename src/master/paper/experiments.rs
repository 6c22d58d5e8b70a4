//! The paper's experiments (sections 2.2–2.4 and 3), run through `Arm26.fmu`:
//! equilibria and the open loop, the reference flexion, the four static perturbations
//! (Bhanpuri 2014), the four torque pulses on top of a constant gravity-like torque
//! (Kalveram 2005), each closed-loop (50 and 25 ms) and open-loop, and the torque-driven
//! comparison without and with joint feedback. The findings of model-spec §8.1 are checked
//! and reported, holding or not.

use crate::control::{JointPd, ReflexGains, Triphasic};
use crate::master::calibration::open_loop_fit::{open_loop, plan, tracking_rms};
use crate::master::cosim::{
    self, Impulse, MasterError, RunResult, RunSpec, SpindleReference, TorqueDrive,
};
use crate::master::fmu::importer::Fmu;
use crate::master::paper::control_setting::{ControlParams, Movement};
use crate::master::paper::criteria::{self, Criteria};
use crate::master::paper::findings::{self as fd, Finding, Margin};
use crate::master::paper::structure::{self, StructureCheck};
use crate::master::trace::Trace;
use std::sync::Arc;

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
    /// Its reference run (the unperturbed run it is compared with), if it has one.
    pub reference: Option<String>,
    /// The largest rise of (flexor F_MTU, its contact force at ellipse 1, the elbow
    /// constraint force) over the reference run at the same times [N]; zeros for a
    /// reference itself.
    pub force_rise: [f64; 3],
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
    /// Findings of spec §8.1.
    pub findings: Vec<Finding>,
    /// The structure checks of every open loop used ([`structure`]).
    pub structure: Vec<StructureCheck>,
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
    geometry: bool,
}

impl Ctx<'_> {
    fn spec(&self, name: &str, m: &Movement, open: Triphasic) -> RunSpec {
        RunSpec {
            record_geometry: self.geometry,
            ..crate::master::calibration::open_loop_fit::movement_spec(self.p, m, open, name)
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

    /// Runs `spec`, computes its criteria (direction `sign`) and its force rise over the
    /// recorded run named `reference`, and keeps it in the report.
    fn record(
        &self,
        report: &mut Report,
        spec: &RunSpec,
        description: &str,
        sign: f64,
        reference: Option<&str>,
    ) -> Result<RunResult, MasterError> {
        let r = cosim::run(self.fmu, spec)
            .map_err(|e| MasterError::Run(spec.name.clone(), Box::new(e)))?;
        let c = criteria::evaluate(&r.trace, sign, spec.impulse.is_some());
        let force_rise = reference
            .and_then(|n| report.run(n))
            .map_or([0.0; 3], |b| force_rise(&r.trace, &b.trace));
        report.runs.push(Run {
            name: spec.name.clone(),
            description: description.into(),
            trace: r.trace.clone(),
            criteria: c,
            reference: reference.map(str::to_owned),
            force_rise,
        });
        Ok(r)
    }
}

/// The structure checks of a movement's open loop.
fn checks(name: &str, m: &Movement, open: &Triphasic) -> Vec<StructureCheck> {
    structure::check(name, open, m.u_des, m.u_des_dec)
}

/// Runs `which` ("reference", "static", "dynamic" or "all"); `progress` gets each run's name.
/// The runs do not record the geometry ([`reproduce_with_geometry`] does).
pub fn reproduce(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    which: &str,
    progress: &mut dyn FnMut(&str),
) -> Result<Report, MasterError> {
    run_all(fmu, p, which, false, progress)
}

/// [`reproduce`] with every run recording the arm's geometry too (for the animations).
pub fn reproduce_with_geometry(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    which: &str,
    progress: &mut dyn FnMut(&str),
) -> Result<Report, MasterError> {
    run_all(fmu, p, which, true, progress)
}

fn run_all(
    fmu: &Arc<Fmu>,
    p: &ControlParams,
    which: &str,
    geometry: bool,
    progress: &mut dyn FnMut(&str),
) -> Result<Report, MasterError> {
    p.check().map_err(MasterError::Config)?;
    if !catalogue().iter().any(|(n, _)| *n == which) {
        return Err(MasterError::Config(format!(
            "unknown experiment {which:?}; `arm26 list` shows them"
        )));
    }
    let ctx = Ctx { fmu, p, geometry };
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
        None,
    )?;
    report
        .structure
        .extend(checks("flexion", &p.flexion, &open));
    let rms = tracking_rms(&reference.trace, &plan, p.flexion.t2, p.dt).to_degrees();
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
        Some("reference"),
    )?;
    let fb_zero = cr
        .trace
        .names
        .iter()
        .enumerate()
        .filter(|(_, n)| n.starts_with("u_closed."))
        .all(|(k, _)| cr.trace.values[k].iter().all(|v| *v == 0.0));
    report.findings.push(
        Finding::new(
            "unperturbed: open loop tracks minimum jerk; feedback exactly zero",
            format!(
                "RMS to minimum jerk {rms:.2}° (goal ≤ 1°); feedback {}",
                if fb_zero { "exactly zero" } else { "NOT zero" }
            ),
            vec![Margin::new("1° − RMS", 1.0 - rms, "°", fd::TRACKING)],
        )
        .with_condition(fb_zero, "feedback exactly zero"),
    );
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
    let base = criteria::evaluate(&reference.trace, sign, false);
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
        Some("reference"),
    )?;
    let tb_c = criteria::evaluate(&tb.trace, sign, false);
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
            let own = if torque {
                "torque_reference"
            } else {
                "reference"
            };
            let r = ctx.record(
                report,
                &s,
                &format!("{case} ({value}), {variant}"),
                sign,
                Some(own),
            )?;
            let c = criteria::evaluate(&r.trace, sign, false);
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
    let word = |s: f64| if s > 0.0 { "↑" } else { "↓" };
    for (case, sv, sd) in expect {
        let (dv, dd) = get(case, "closed_50ms");
        f.push(Finding::new(
            format!(
                "{case}: early velocity {} and dysmetria {} (closed loop 50 ms)",
                word(sv),
                word(sd)
            ),
            format!("Δv0 = {dv:+.2} °/s, Δd = {dd:+.2}°"),
            vec![
                Margin::new(
                    format!("Δv0 along {}", word(sv)),
                    dv * sv,
                    "°/s",
                    fd::VELOCITY,
                ),
                Margin::new(format!("Δd along {}", word(sd)), dd * sd, "°", fd::ANGLE),
            ],
        ));
    }
    let (_, d_open) = get("inertia_plus", "open");
    let (_, d_torque) = get("inertia_plus", "torque_open");
    f.push(Finding::new(
        "inertia_plus overshoots with the open-loop muscle model, undershoots with the open-loop torque model",
        format!("Δd open loop {d_open:+.2}°, torque model {d_torque:+.2}°"),
        vec![
            Margin::new("Δd muscle model", d_open, "°", fd::ANGLE),
            Margin::new("−Δd torque model", -d_torque, "°", fd::ANGLE),
        ],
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
    f.push(Finding::new(
        "torque-driven model without feedback misses the target",
        format!("smallest final error of the four cases {miss_min:.2}° (> 1° counts as missed)"),
        vec![Margin::new(
            "smallest miss − 1°",
            miss_min - 1.0,
            "°",
            fd::ANGLE,
        )],
    ));
    let mut swings: Vec<f64> = STATIC_CASES
        .iter()
        .map(|c| {
            report
                .run(&format!("static_{c}_torque_feedback"))
                .map_or(f64::NAN, |r| {
                    swing(
                        &r.trace,
                        target.to_radians(),
                        (p.flexion.end_deg - p.flexion.start_deg).signum(),
                    )
                    .to_degrees()
                })
        })
        .collect();
    swings.sort_by(|a, b| b.total_cmp(a));
    // Our reading of "tend to oscillate around the final positions" (paper §4.2.3) in a
    // 1 s run: the angle goes past the target and comes back beyond it on the other side,
    // in at least two of the four cases; the margin is the second-largest swing (the
    // smaller of the overshoot and the swing back) over the four cases.
    let second = swings.get(1).copied().unwrap_or(f64::NAN);
    f.push(Finding::new(
        "torque-driven model with 100 ms feedback oscillates around the target",
        format!(
            "swings past the target and back, per case: {}",
            swings
                .iter()
                .map(|x| format!("{x:.2}°"))
                .collect::<Vec<_>>()
                .join(", ")
        ),
        vec![Margin::new("second-largest swing", second, "°", fd::ANGLE)],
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
        "inertia_plus",
    ));
    report.findings.extend(f);
}

/// The paper's bound on the feedback share: below 34 % (50 ms) and 16 % (25 ms).
fn share_finding(kind: &str, s50: f64, s25: f64) -> Finding {
    Finding::new(
        format!("{kind}: feedback share below 34 % (50 ms) and 16 % (25 ms)"),
        format!(
            "peak share {:.1} % (50 ms), {:.1} % (25 ms)",
            100.0 * s50,
            100.0 * s25
        ),
        vec![
            Margin::new("34 % − share (50 ms)", 34.0 - 100.0 * s50, "%", fd::SHARE),
            Margin::new("16 % − share (25 ms)", 16.0 - 100.0 * s25, "%", fd::SHARE),
        ],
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
pub fn force_rise(run: &Trace, reference: &Trace) -> [f64; 3] {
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

/// The Fig. 9 finding: the perturbed run raises all three forces above its reference.
fn forces_finding(report: &Report, run: &str, what: &str) -> Finding {
    let rise = report.run(run).map_or([f64::NAN; 3], |r| r.force_rise);
    Finding::new(
        format!("{what} raises muscle, contact and joint constraint forces (Fig. 9)"),
        format!("largest rise over the reference: F_MTU {:+.1} N, contact {:+.1} N, constraint {:+.1} N", rise[0], rise[1], rise[2]),
        vec![
            Margin::new("F_MTU rise", rise[0], "N", fd::FORCE),
            Margin::new("contact rise", rise[1], "N", fd::FORCE),
            Margin::new("constraint rise", rise[2], "N", fd::FORCE),
        ],
    )
}

/// The swing of a movement in direction `sign` around `target` [rad]: the largest
/// min(overshoot beyond the target, return beyond it on the other side afterwards); 0 when
/// the angle never goes past and back.
pub fn swing(t: &Trace, target: f64, sign: f64) -> f64 {
    let th = t.column("elbow.angle").unwrap_or(&[]);
    let mut over = 0.0f64;
    let mut best = 0.0f64;
    for (k, &x) in t.time.iter().enumerate() {
        if x < crate::control::triphasic::ONSET {
            continue;
        }
        let e = (th[k] - target) * sign;
        over = over.max(e);
        if e < 0.0 && over > 0.0 {
            best = best.max(over.min(-e));
        }
    }
    best
}

/// The time [s] at which the reference run of `m` has done `fraction` of the movement,
/// interpolated between communication points (the pulse of the dynamic experiments starts
/// there; the co-simulation puts a communication point on it). The end of the run if the
/// movement never gets that far.
pub fn pulse_onset(trace: &Trace, m: &Movement, fraction: f64) -> f64 {
    let th = trace.column("elbow.angle").unwrap_or(&[]);
    let (a0, a1) = (m.start_deg.to_radians(), m.end_deg.to_radians());
    let sign = (a1 - a0).signum();
    let goal = a0 + fraction * (a1 - a0);
    let last = trace.time.last().copied().unwrap_or(0.0);
    match th.iter().position(|x| (x - goal) * sign >= 0.0) {
        Some(0) => trace.time.first().copied().unwrap_or(0.0),
        Some(k) => {
            let w = ((goal - th[k - 1]) / (th[k] - th[k - 1])).clamp(0.0, 1.0);
            trace.time[k - 1] + w * (trace.time[k] - trace.time[k - 1])
        }
        None => last,
    }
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
            None,
        )?;
        report
            .structure
            .extend(checks(&format!("{mv_name}_dynamic"), m, &open));
        report.open_loops.push((
            format!("{mv_name}_dynamic"),
            open,
            tracking_rms(&r.trace, &plan(m), m.t2, p.dt).to_degrees(),
        ));
        let onset = pulse_onset(&r.trace, m, p.impulse_fraction);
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
                let own = torque_model.is_none().then_some(name.as_str());
                let own = own.map(|_| format!("dynamic_{mv_name}_reference"));
                let run = ctx.record(
                    report,
                    &s,
                    &format!("{mv_name}, pulse {torque:+} N m {dir} the movement at {onset:.3} s, {variant}"),
                    sign,
                    own.as_deref(),
                )?;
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
        let name = format!(
            "{case}: the pulse {} the velocity after 37.5 ms ({variant}){}",
            if with { "raises" } else { "lowers" },
            if with {
                ""
            } else {
                " without reversing the movement"
            }
        );
        let detail = format!(
            "quotient {q:.2} (paper: ≈ {}){}",
            if with { "0.5" } else { "2" },
            if *reversed {
                "; the movement reverses"
            } else {
                ""
            }
        );
        f.push(if with {
            Finding::new(
                name,
                detail,
                vec![Margin::new("1 − q", 1.0 - q, "–", fd::QUOTIENT)],
            )
        } else {
            Finding::new(
                name,
                detail,
                vec![Margin::new("q − 1", q - 1.0, "–", fd::QUOTIENT)],
            )
            .with_condition(!reversed, "movement not reversed")
        });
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
        "flexion with a pulse against the movement",
    ));
    report.findings.extend(f);
    Ok(())
}
