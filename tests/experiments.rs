//! The master's experiments through the real `Arm26.fmu` with the committed parameters:
//! the findings of model-spec §8.1 (those that hold are asserted; the one that fails with
//! the committed parameters is asserted to be reported as failing, so a change in either
//! direction is noticed), the golden reference run, and the same experiment through the
//! FMU and through `Simulation`.

mod common;
use arm26::master::cosim;
use arm26::master::paper::control_setting::ControlParams;
use arm26::master::paper::experiments::{self, Report};
use std::sync::OnceLock;

fn params() -> ControlParams {
    ControlParams::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/params/control.json"
    )))
    .unwrap_or_else(|e| panic!("{e}"))
}

fn report() -> &'static Report {
    static R: OnceLock<Report> = OnceLock::new();
    R.get_or_init(|| {
        let fmu = common::load_fmu();
        experiments::reproduce(&fmu, &params(), "all", &mut |_| {})
            .unwrap_or_else(|e| panic!("{e}"))
    })
}

#[test]
fn every_experiment_runs_and_the_unperturbed_feedback_is_exactly_zero() {
    let r = report();
    assert_eq!(
        r.runs.len(),
        45,
        "runs: {:?}",
        r.runs.iter().map(|x| &x.name).collect::<Vec<_>>()
    );
    let closed = r.run("reference_closed_50ms").expect("closed reference");
    for (k, n) in closed.trace.names.iter().enumerate() {
        if n.starts_with("u_closed.") {
            assert!(
                closed.trace.values[k].iter().all(|v| *v == 0.0),
                "{n} not zero"
            );
        }
    }
    // and the closed loop without a perturbation is the reference, bit for bit
    let reference = r.run("reference").expect("reference");
    assert_eq!(
        closed.trace.column("elbow.angle"),
        reference.trace.column("elbow.angle")
    );
}

/// The class of each finding with the committed parameters.
const EXPECTED: &[(&str, arm26::master::paper::findings::Class)] = {
    use arm26::master::paper::findings::Class::Holds;
    &[
        ("open loop tracks minimum jerk", Holds),
        ("inertia_plus: early velocity ↓ and dysmetria ↑", Holds),
        ("inertia_minus: early velocity ↑ and dysmetria ↓", Holds),
        ("damping_plus: early velocity ↓ and dysmetria ↓", Holds),
        ("damping_minus: early velocity ↑ and dysmetria ↑", Holds),
        ("overshoots with the open-loop muscle model", Holds),
        ("without feedback misses the target", Holds),
        ("oscillates around the target", Holds),
        ("static: feedback share below", Holds),
        ("inertia_plus raises muscle, contact", Holds),
        ("flexion_with: the pulse raises", Holds),
        ("flexion_against: the pulse lowers", Holds),
        ("extension_with: the pulse raises", Holds),
        ("extension_against: the pulse lowers", Holds),
        ("dynamic: feedback share below", Holds),
        ("flexion with a pulse against the movement raises", Holds),
    ]
};

#[test]
fn the_papers_findings_are_classed_and_the_structure_is_the_papers() {
    use arm26::master::output::summary;
    use arm26::master::paper::findings::{Class, Margin, ANGLE};
    let r = report();
    assert_eq!(r.findings.len(), 16);
    // the committed setting is the paper's controller: every structure check is met
    assert_eq!(r.structure.len(), 12);
    assert!(
        arm26::master::paper::structure::all_hold(&r.structure),
        "{:?}",
        arm26::master::paper::structure::failures(&r.structure)
    );
    // the class of every finding with the committed parameters (params/control.json,
    // chosen by `arm26 explore`): a change in either direction is noticed
    for (needle, class) in EXPECTED {
        let f = r
            .findings
            .iter()
            .find(|f| f.name.contains(needle))
            .unwrap_or_else(|| panic!("finding {needle:?} missing"));
        assert_eq!(
            f.class(),
            *class,
            "{needle}: {}\n{}",
            f.margin_text(),
            summary::summary_terminal(r)
        );
    }
    let md = summary::summary_markdown(r);
    assert!(md.contains(&summary::tally_line(r)), "{md}");
    assert!(md.contains("every check met"), "{md}");
    // a finding pushed below its resolution is reported as such, and not counted
    let mut weak = r.clone();
    weak.findings[5].margins = vec![Margin::new("Δd muscle model", 0.06, "°", ANGLE)];
    assert_eq!(weak.findings[5].class(), Class::BelowResolution);
    let md = summary::summary_markdown(&weak);
    assert!(md.contains("**holds, below resolution**"), "{md}");
    let tally = arm26::master::paper::findings::tally;
    let ((h0, b0, f0), (h1, b1, f1)) = (tally(&r.findings), tally(&weak.findings));
    let want = match r.findings[5].class() {
        Class::Holds => (h0 - 1, b0 + 1, f0),
        Class::BelowResolution => (h0, b0, f0),
        Class::Fails => (h0, b0 + 1, f0 - 1),
    };
    assert_eq!((h1, b1, f1), want);
    // a broken structure is shouted, not hidden
    let mut broken = r.clone();
    broken.structure[0].holds = false;
    let md = summary::summary_markdown(&broken);
    assert!(
        md.contains("**BROKEN: this setting is not the paper's controller**"),
        "{md}"
    );
    assert!(summary::summary_terminal(&broken).contains("structure of the open loops BROKEN"));
}

/// The README quotes the findings of `reproduce` word for word: its block is the one the
/// summary writes.
#[test]
fn the_readme_quotes_the_findings_as_the_summary_states_them() {
    let r = report();
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("README.md");
    let block = arm26::master::output::summary::readme_findings(r);
    assert!(
        readme.contains(&block),
        "README.md must contain, verbatim:\n{block}"
    );
}

#[test]
fn the_reference_run_matches_the_golden_csv() {
    let r = report();
    let reference = &r.run("reference").expect("reference").trace;
    let cols = [
        "elbow.angle",
        "elbow.velocity",
        "Elbow_flexor.F_MTU",
        "Elbow_flexor.ellipse1.contact_force",
        "elbow.constraint_force",
    ];
    let mut csv = format!("time,{}\n", cols.join(","));
    for k in (0..=1000).step_by(10) {
        let t = k as f64 * 1e-3;
        csv.push_str(&format!("{t}"));
        for c in cols {
            csv.push_str(&format!(",{:e}", reference.at(c, t).unwrap_or(f64::NAN)));
        }
        csv.push('\n');
    }
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/golden/reference_flexion.csv"
    );
    if std::env::var_os("ARM26_UPDATE_GOLDEN").is_some() {
        std::fs::write(path, &csv).expect("write golden");
    }
    let golden =
        std::fs::read_to_string(path).expect("golden CSV (regenerate with ARM26_UPDATE_GOLDEN=1)");
    // tolerance: 1e-9 relative (or absolute on a scale of 1 for angles, 100 N for forces)
    for (a, b) in golden.lines().skip(1).zip(csv.lines().skip(1)) {
        for (k, (x, y)) in a.split(',').zip(b.split(',')).enumerate().skip(1) {
            let (x, y): (f64, f64) = (x.parse().unwrap_or(f64::NAN), y.parse().unwrap_or(f64::NAN));
            let scale = if k <= 2 { 1.0 } else { 100.0 };
            assert!(
                (x - y).abs() <= 1e-9 * x.abs().max(scale),
                "row {a}: column {} golden {x} vs {y}",
                cols[k - 1]
            );
        }
    }
}

#[test]
fn the_same_experiment_through_the_fmu_and_through_simulation_agrees() {
    let r = report();
    let via_fmu = &r.run("reference").expect("reference").trace;
    let open = r.open_loops[0].1;
    let p = params();
    let model = arm26::model::Arm26::new(arm26::model::ArmParams::default()).expect("model");
    let init = arm26::simulation::InitialConditions {
        angles: [30f64.to_radians(), p.flexion.start_deg.to_radians()],
        velocities: [0.0; 2],
        stimulation: open.u0,
    };
    let mut sim = arm26::simulation::Simulation::new(model, &init).expect("sim");
    // the tolerance the experiments ask of the FMU, as the FMU maps it (atol = 1e-3 rtol)
    let rtol = cosim::EXPERIMENT_TOLERANCE;
    sim.set_control(arm26::solver::Control {
        rtol,
        atol: 1e-3 * rtol,
        ..Default::default()
    })
    .expect("control");
    sim.set_extra_inertia(1, p.robot_inertia)
        .expect("robot inertia");
    sim.set_extra_damping(1, p.robot_damping)
        .expect("robot damping");
    let points = cosim::communication_points(p.duration, p.dt, &open.switch_times());
    assert_eq!(points, via_fmu.time, "same communication points");
    let angle = via_fmu.column("elbow.angle").expect("angle");
    for k in 0..points.len() {
        assert_eq!(sim.elbow_angle(), angle[k], "t = {}", points[k]);
        if k + 1 < points.len() {
            for (i, u) in open.open_loop(points[k]).iter().enumerate() {
                sim.set_stimulation(i, *u).expect("u");
            }
            sim.step_to(points[k + 1]).expect("step");
        }
    }
}

#[test]
fn table1_is_zero_when_the_targets_are_the_model_itself() {
    use arm26::master::paper::targets::{Targets, CASES};
    let r = report();
    let mut csv = String::from("case,dv0_mean,dv0_sd,dd_mean,dd_sd,provenance\n");
    for c in CASES {
        let d = r
            .static_deltas
            .iter()
            .find(|d| d.0 == c && d.1 == "closed_50ms")
            .expect("delta");
        // a case without a dysmetria (a runaway) gets a finite stand-in
        let (dv, dd) = (d.2, if d.3.is_finite() { d.3 } else { 0.0 });
        csv.push_str(&format!(
            "{c},{dv},1.0,{dd},1.0,the model's own closed-loop deltas\n"
        ));
    }
    let t = Targets::parse(&csv, "twin").expect("targets");
    let table = arm26::master::output::summary::table1(r, &t);
    assert!(
        table.contains("| inertia_plus | 0.00 |") && table.contains("| damping_plus | 0.00 |"),
        "{table}"
    );
    assert!(table.contains("| sum of all cases |"));
}

/// The geometry outputs agree with the angles and the segment lengths, and the animation
/// of a recorded run draws them.
#[test]
fn the_recorded_geometry_is_the_arm_and_animates() {
    let fmu = common::load_fmu();
    let r = experiments::reproduce_with_geometry(&fmu, &params(), "reference", &mut |_| {})
        .unwrap_or_else(|e| panic!("{e}"));
    let t = &r.run("reference").expect("reference").trace;
    let col = |n: &str| t.column(n).unwrap_or_else(|| panic!("{n}"));
    let (sx, sz) = (col("shoulder.position_x"), col("shoulder.position_z"));
    let (ex, ez) = (col("elbow.position_x"), col("elbow.position_z"));
    let (wx, wz) = (col("wrist.position_x"), col("wrist.position_z"));
    let theta = col("elbow.angle");
    let (l1, l2) = {
        let mut inst = fmu.instantiate("lengths", false, false).expect("instance");
        inst.setup_experiment(None, 0.0, None).expect("setup");
        inst.enter_initialization_mode().expect("init");
        let vrs = [
            fmu.real("upper_arm.length").expect("vr"),
            fmu.real("forearm.length").expect("vr"),
        ];
        let mut l = [0.0; 2];
        inst.get_real(&vrs, &mut l).expect("lengths");
        (l[0], l[1])
    };
    for k in (0..t.time.len()).step_by(50) {
        let upper = [ex[k] - sx[k], ez[k] - sz[k]];
        let fore = [wx[k] - ex[k], wz[k] - ez[k]];
        let len = |v: [f64; 2]| v[0].hypot(v[1]);
        assert!(
            (len(upper) - l1).abs() < 1e-12,
            "upper arm at {}",
            t.time[k]
        );
        assert!((len(fore) - l2).abs() < 1e-12, "forearm at {}", t.time[k]);
        // the elbow angle is the angle between the segments, flexion positive
        let cross = upper[0] * fore[1] - upper[1] * fore[0];
        let dot = upper[0] * fore[0] + upper[1] * fore[1];
        let angle = cross.atan2(dot);
        assert!(
            (angle - theta[k]).abs() < 1e-9,
            "t = {}: {angle} from the positions vs {} rad",
            t.time[k],
            theta[k]
        );
    }
    // the shoulder stays put; the flexor's insertion moves with the forearm
    assert!(sx.iter().all(|x| *x == sx[0]) && sz.iter().all(|z| *z == sz[0]));
    let ins = col("Elbow_flexor.insertion_x");
    assert!(ins.iter().any(|x| (x - ins[0]).abs() > 0.01));
    let svg = arm26::master::output::animation::svg(t, "reference").expect("animation");
    assert_eq!(svg.matches("<polyline").count(), 8);
    let out = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("animation_reference.svg");
    std::fs::write(&out, &svg).expect("write the animation");
    // the experiments without the geometry do not record it, and say so when animated
    let plain = &report().run("reference").expect("reference").trace;
    assert!(plain.column("wrist.position_x").is_none());
    let e = arm26::master::output::animation::svg(plain, "x").unwrap_err();
    assert!(e.contains("no column"), "{e}");
}
