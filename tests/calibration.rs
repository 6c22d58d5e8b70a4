//! The calibration through the real `Arm26.fmu`: the equilibria hold the arm
//! still, the Bayesian-optimised open loop tracks minimum jerk, the twin experiment
//! recovers known reflex gains, an impossible posture fails clearly, and one `explore`
//! setting scores its findings.

mod common;
use arm26::master::calibration::calibrate::{self, ReflexSearch};
use arm26::master::calibration::explore::{self, Setting};
use arm26::master::calibration::open_loop_fit::{self, FitBudget};
use arm26::master::cosim::{self, RunSpec};
use arm26::master::paper::control_setting::ControlParams;
use arm26::master::paper::findings::Class;
use arm26::master::paper::structure;

fn params() -> ControlParams {
    ControlParams::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/params/control.json"
    )))
    .unwrap_or_else(|e| panic!("{e}"))
}

/// The flexion with its open loop started far from the committed optimum.
fn far_start(p: &ControlParams) -> arm26::master::paper::control_setting::Movement {
    let mut m = p.flexion;
    m.u_acc = 0.3;
    m.t1 = 0.6;
    m
}

#[test]
fn the_equilibria_hold_the_arm_still_for_one_second() {
    let fmu = common::load_fmu();
    let p = params();
    for (name, m) in [
        ("flexion", &p.flexion),
        ("flexion_dynamic", &p.flexion_dynamic),
        ("extension_dynamic", &p.extension_dynamic),
    ] {
        let e =
            open_loop_fit::equilibria(&fmu, m, p.robot_inertia).unwrap_or_else(|e| panic!("{e}"));
        assert!(
            e.residuals.iter().all(|r| *r <= 1e-9),
            "{name}: residuals {:?}",
            e.residuals
        );
        for (posture, u, angle) in [
            ("start", e.u0, m.start_deg),
            ("final", e.u_final, m.end_deg),
        ] {
            // a pattern that holds u throughout: no muscle takes part in the movement
            let mut hold = open_loop_fit::pattern(m, &e);
            (hold.u0, hold.u_dec, hold.u_final) = (u, u, u);
            hold.involved = [false; 6];
            let spec = RunSpec {
                open_loop: Some(hold),
                start_angle: angle.to_radians(),
                ..calibrate::movement_spec(&p, m, hold, "hold")
            };
            let r = cosim::run(&fmu, &spec).unwrap_or_else(|e| panic!("{e}"));
            let th = r.trace.column("elbow.angle").expect("angle");
            let drift = th
                .iter()
                .map(|x| (x - angle.to_radians()).abs())
                .fold(0.0, f64::max);
            assert!(
                drift <= 1e-4,
                "{name} {posture}: drift {drift:e} rad over 1 s"
            );
        }
    }
}

#[test]
fn the_bayesian_optimised_open_loop_tracks_minimum_jerk() {
    let fmu = common::load_fmu();
    let p = params();
    let m = far_start(&p);
    let fit = open_loop_fit::fit_open_loop(&fmu, &p, &m, &FitBudget::default())
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        fit.rms.to_degrees() <= 1.0,
        "RMS {:.3}° (u_acc {}, t1 {})",
        fit.rms.to_degrees(),
        fit.u_acc,
        fit.t1
    );
    assert!(
        fit.t1 < m.t2 - 0.05,
        "no braking phase: t1 {} vs t2 {}",
        fit.t1,
        m.t2
    );
    // an agonist burst: u_acc above both holding levels of every agonist
    let e = open_loop_fit::equilibria(&fmu, &m, p.robot_inertia).unwrap_or_else(|e| panic!("{e}"));
    for i in [2, 4] {
        assert!(
            fit.u_acc > e.u0[i].max(e.u_final[i]),
            "u_acc {} vs muscle {i}: u0 {}, u_final {}",
            fit.u_acc,
            e.u0[i],
            e.u_final[i]
        );
    }
    assert!(fit.simulations.0 <= FitBudget::default().bayes);
}

#[test]
fn a_fit_on_the_explore_grid_tracks_minimum_jerk_on_the_fine_grid() {
    let fmu = common::load_fmu();
    let p = params();
    let mut m = far_start(&p);
    // the budget `arm26 explore` uses: simulations stop every 10 ms, not every 1 ms
    let budget = FitBudget {
        bayes: 30,
        polish: 10,
        grid: Some(0.01),
        ..FitBudget::default()
    };
    let fit = open_loop_fit::fit_open_loop(&fmu, &p, &m, &budget).unwrap_or_else(|e| panic!("{e}"));
    (m.u_acc, m.t1) = (fit.u_acc, fit.t1);
    let open =
        open_loop_fit::open_loop(&fmu, &m, p.robot_inertia).unwrap_or_else(|e| panic!("{e}"));
    let spec = RunSpec {
        duration: m.t2,
        ..calibrate::movement_spec(&p, &m, open, "fine")
    };
    let r = cosim::run(&fmu, &spec).unwrap_or_else(|e| panic!("{e}"));
    let fine = open_loop_fit::tracking_rms(&r.trace, &open_loop_fit::plan(&m), m.t2, p.dt);
    assert!(
        fine.to_degrees() <= 1.0,
        "RMS on the 1 ms grid {:.3}° (u_acc {}, t1 {})",
        fine.to_degrees(),
        fit.u_acc,
        fit.t1
    );
    // the coarse grid samples the same error curve
    assert!(
        (fine - fit.rms).abs() <= 0.1 * fine,
        "RMS {:.4}° on the 10 ms grid vs {:.4}° on the 1 ms grid",
        fit.rms.to_degrees(),
        fine.to_degrees()
    );
    let bad = FitBudget {
        grid: Some(0.0),
        ..budget
    };
    let e = open_loop_fit::fit_open_loop(&fmu, &p, &m, &bad).expect_err("a zero step");
    assert!(e.to_string().contains("communication step 0 s"), "{e}");
}

#[test]
fn the_twin_experiment_recovers_known_reflex_gains_within_5_percent() {
    let fmu = common::load_fmu();
    let mut truth = params();
    truth.reflex.kp = 0.5;
    truth.reflex.kd = 0.05;
    let udd = truth.flexion.u_des_dec;
    // targets: the model's own closed-loop deltas, each mean moved by up to ±1 % (seeded),
    // SD 10 % of the mean + 0.1
    let targets =
        calibrate::twin_targets(&fmu, &truth, 0.01, 0.1, 0.1, 7).unwrap_or_else(|e| panic!("{e}"));
    let mut start = truth.clone();
    start.reflex.kp = 0.3;
    start.reflex.kd = 0.03;
    for m in [
        &mut start.flexion,
        &mut start.flexion_dynamic,
        &mut start.extension_dynamic,
    ] {
        m.u_des_dec = 1.1 * udd;
    }
    let r = calibrate::fit_reflex(&fmu, &start, &targets, &ReflexSearch::default())
        .unwrap_or_else(|e| panic!("{e}"));
    for (what, got, want) in [
        ("kp", r.kp, 0.5),
        ("kd", r.kd, 0.05),
        ("u_des_dec", r.u_des_dec, udd),
    ] {
        assert!(
            (got - want).abs() <= 0.05 * want,
            "{what}: recovered {got}, truth {want} ({r:?})"
        );
    }
    assert!(r.cost < 0.1, "eq. 5 at the optimum {}", r.cost);
}

#[test]
fn an_impossible_posture_fails_clearly() {
    let fmu = common::load_fmu();
    let p = params();
    let e = open_loop_fit::equilibrium(&fmu, 60f64.to_radians(), p.flexion.u_des, 0.005, 80.0, 0.0)
        .expect_err("80 N m cannot be balanced");
    let text = e.to_string();
    assert!(
        text.contains("no feasible equilibrium at 60.0°") && text.contains("80 N m"),
        "{text}"
    );
}

#[test]
fn one_explore_setting_runs_the_whole_pipeline_and_scores_it() {
    let fmu = common::load_fmu();
    let p = params();
    let budget = FitBudget {
        bayes: 20,
        polish: 10,
        ..FitBudget::default()
    };
    let o = explore::evaluate(&fmu, &p, Setting::of(&p), None, &budget);
    assert!(o.error.is_none(), "{:?}", o.error);
    assert_eq!(o.findings.len(), 16);
    // the fitted open loops have the paper's structure: the search stays inside it
    assert_eq!(o.structure.len(), 12);
    assert!(o.counts(), "{:?}", structure::failures(&o.structure));
    assert_eq!(o.holds, o.findings.iter().filter(|f| f.holds()).count());
    let mean = o.findings.iter().map(|f| f.scaled_margin()).sum::<f64>() / 16.0;
    assert!((o.score - (o.holds as f64 + 0.5 * mean)).abs() < 1e-12);
    for f in &o.findings {
        let m = f.scaled_margin();
        assert!((-1.0..=1.0).contains(&m), "{}: {m}", f.name);
        // the class follows the margins: holds exactly when every margin reaches its
        // resolution
        let all = f.margins.iter().all(|x| x.value >= x.resolution);
        let cond = !matches!(f.condition, Some((false, _)));
        assert_eq!(f.class() == Class::Holds, all && cond, "{}", f.name);
        assert_eq!(f.holds(), m >= 1.0, "{}: {m}", f.name);
    }
    assert!(o.simulations > 45);
}

#[test]
fn a_setting_that_breaks_the_structure_does_not_count() {
    let fmu = common::load_fmu();
    let p = params();
    let budget = FitBudget {
        bayes: 12,
        polish: 0,
        ..FitBudget::default()
    };
    // braking co-contraction equal to the final one: u_dec = u_final, no braking phase of
    // its own (the grid refuses such a ratio; a hand-made setting is checked all the same)
    let mut s = Setting::of(&p);
    s.dec_ratio = 1.0;
    let o = explore::evaluate(&fmu, &p, s, None, &budget);
    assert!(o.error.is_none(), "{:?}", o.error);
    assert!(!o.counts());
    assert_eq!(o.score, f64::NEG_INFINITY);
    let broken = structure::failures(&o.structure);
    assert_eq!(broken.len(), 3, "{broken:?}");
    assert!(
        broken
            .iter()
            .all(|b| b.contains("braking co-contraction strictly below the final one")),
        "{broken:?}"
    );
    // and it is never the default
    assert!(explore::most_robust(std::slice::from_ref(&o)).is_none());
}
