//! The calibration's speed targets, measured in one run and printed:
//! - one simulation through the FMU as the calibration runs it (the 1 s flexion with every
//!   output recorded, and the 0.7 s run of the open-loop fit): median of 30;
//! - the whole calibration (all three steps) against twin targets generated from the model
//!   (k_p 0.5, k_d 0.05 s), started from the committed parameters: target ≤ 60 s;
//! - `arm26 explore` on the 16-setting quick grid (or `ARM26_BENCH_EXPLORE_LEVELS`, the
//!   `--levels` syntax) with the default budget: settings per minute, and the time the
//!   540-setting standard grid takes at that rate (target ≤ 10 min), simulations per setting.
//!
//! Run: `cargo bench --bench calibration` (a few minutes). Uses both cores (rayon).

mod support;

use arm26::master::calibration::calibrate::{self, ReflexSearch};
use arm26::master::calibration::explore::{self, Grid};
use arm26::master::calibration::open_loop_fit::{self, FitBudget};
use arm26::master::paper::control_setting::ControlParams;
use arm26::master::{cosim, Fmu};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return; // `cargo test --benches` asks for the list; there is nothing to test
    }
    let fmu = Fmu::load(support::package("calbench")).unwrap_or_else(|e| panic!("{e}"));
    let p = ControlParams::load(std::path::Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/params/control.json"
    )))
    .unwrap_or_else(|e| panic!("{e}"));
    let open = open_loop_fit::open_loop(&fmu, &p.flexion, p.robot_inertia).expect("open loop");
    let mut full = Vec::new();
    let mut fit = Vec::new();
    for _ in 0..30 {
        let spec = calibrate::movement_spec(&p, &p.flexion, open, "bench");
        let t = Instant::now();
        cosim::run(&fmu, &spec).expect("run");
        full.push(t.elapsed().as_secs_f64());
        let mut short = spec;
        short.duration = p.flexion.t2;
        let t = Instant::now();
        cosim::run(&fmu, &short).expect("run");
        fit.push(t.elapsed().as_secs_f64());
    }
    println!(
        "one simulation through Arm26.fmu: 1 s flexion {:.2} ms, 0.7 s fit run {:.2} ms (median of 30)",
        1e3 * median(full),
        1e3 * median(fit)
    );

    let mut truth = p.clone();
    truth.reflex.kp = 0.5;
    truth.reflex.kd = 0.05;
    let targets = calibrate::twin_targets(&fmu, &truth, 0.01, 0.1, 0.1, 7).expect("targets");
    let t = Instant::now();
    let c = calibrate::calibrate(
        &fmu,
        &p,
        Some(&targets),
        &FitBudget::default(),
        &ReflexSearch::default(),
        &mut |_| {},
    )
    .expect("calibration");
    let wall = t.elapsed().as_secs_f64();
    let r = c.reflex.as_ref().expect("step 3 ran");
    println!(
        "whole calibration (3 steps, twin targets): {wall:.1} s wall (target ≤ 60 s), {} simulations; k_p {:.4}, k_d {:.4}, u_des,dec {:.4} (truth 0.5, 0.05, {})",
        c.simulations, r.kp, r.kd, r.u_des_dec, p.flexion.u_des_dec
    );

    let grid = match std::env::var("ARM26_BENCH_EXPLORE_LEVELS") {
        Ok(l) => Grid::with_levels(&l).unwrap_or_else(|e| panic!("{e}")),
        Err(_) => Grid::quick(),
    };
    // as `arm26 explore` runs it by default
    let budget = FitBudget {
        bayes: 30,
        polish: 10,
        grid: Some(0.01),
        ..FitBudget::default()
    };
    let t = Instant::now();
    let x = explore::explore(&fmu, &p, &grid, &budget, 0, &|_, _| {}).expect("explore");
    let wall = t.elapsed().as_secs_f64();
    let n = x.ranked.len();
    let sims: usize = x.ranked.iter().map(|o| o.simulations).sum();
    let per = wall / n as f64;
    println!(
        "explore: {n} settings in {wall:.1} s ({:.2} s per setting on both cores, {} simulations per setting, {:.1} ms per simulation); the 540-setting grid at this rate: {:.1} min (target ≤ 10 min)",
        per,
        sims / n,
        1e3 * wall / sims as f64,
        540.0 * per / 60.0
    );
}
