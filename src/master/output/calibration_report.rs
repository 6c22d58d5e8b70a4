//! The report of `arm26 calibrate`: the equilibria with their residuals, the open loops
//! with their tracking error, the reflex gains, and eq. 5 per case closed- and open-loop
//! side by side in the layout of the paper's Table 1.

use crate::master::calibration::calibrate::Calibration;
use crate::master::paper::targets::CASES;
use std::fmt::Write as _;

/// The calibration report as Markdown.
pub fn markdown(c: &Calibration, wall_seconds: f64) -> String {
    let mut s = String::from("# Arm26 calibration (paper §2.2.2–2.2.3), through Arm26.fmu\n\n");
    s.push_str("## Step 1: equilibria (min Σ(u_i − u_des)², zero net elbow torque)\n\n");
    s.push_str("| movement | posture | Elbow_flexor | Elbow_extensor | biart_flexor | biart_extensor | residual torque [N m] |\n|---|---|---|---|---|---|---|\n");
    for (name, e) in &c.equilibria {
        for (what, u, r) in [
            ("u0 (start)", e.u0, e.residuals[0]),
            ("u_final", e.u_final, e.residuals[1]),
            ("u_dec (braking)", e.u_dec, e.residuals[2]),
        ] {
            let _ = writeln!(
                s,
                "| {name} | {what} | {:.5} | {:.5} | {:.5} | {:.5} | {r:.1e} |",
                u[2], u[3], u[4], u[5]
            );
        }
    }
    s.push_str("\n## Step 2: open loop by Bayesian optimisation (GP, expected improvement) + pattern-search polish\n\n");
    s.push_str("| movement | u_acc | t1 [s] | RMS to minimum jerk [°] | RMS after BO alone [°] | simulations (BO + polish) | BO stopped |\n|---|---|---|---|---|---|---|\n");
    let first = &c.first_flexion_fit;
    let mut rows: Vec<(
        String,
        &crate::master::calibration::open_loop_fit::OpenLoopFit,
    )> = vec![("flexion (before step 3)".into(), first)];
    rows.extend(c.open_loops.iter().map(|(n, f)| (n.clone(), f)));
    for (name, f) in rows {
        let _ = writeln!(
            s,
            "| {name} | {:.5} | {:.4} | {:.3} | {:.3} | {} + {} | {} |",
            f.u_acc,
            f.t1,
            f.rms.to_degrees(),
            f.rms_bayes.to_degrees(),
            f.simulations.0,
            f.simulations.1,
            f.stop
        );
    }
    let _ = writeln!(
        s,
        "\nThe search of u_acc and t1 stays inside the paper's structure (u_acc above the agonists' u0 and u_final, t1 < t2). Structure checks of the calibrated open loops: {}\n\n| movement | requirement | met | numbers |\n|---|---|---|---|",
        if crate::master::paper::structure::all_hold(&c.structure) {
            "every check met"
        } else {
            "**BROKEN**"
        }
    );
    for k in &c.structure {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            k.movement,
            k.requirement,
            if k.holds { "yes" } else { "**no**" },
            k.detail
        );
    }
    s.push_str("\n## Step 3: reflex gains by generalised pattern search on eq. 5\n\n");
    match &c.reflex {
        Some(r) => {
            let _ = writeln!(
                s,
                "k_p = {:.5}, k_d = {:.5} s, u_des,dec = {:.5}; eq. 5 = {:.4} after {} evaluations ({} simulations); {}.\n",
                r.kp,
                r.kd,
                r.u_des_dec,
                r.cost,
                r.evaluations,
                5 * r.evaluations,
                r.stop
            );
        }
        None => s.push_str("Not run: no experimental targets were given (`--targets FILE`); k_p, k_d and u_des,dec are kept.\n\n"),
    }
    if let (Some((closed, open)), Some((dc, dopen))) = (&c.table1, &c.deltas) {
        s.push_str("## Table 1: eq. 5 per case with the calibrated parameters\n\n| case | closed loop (50 ms) | open loop | Δv0 closed [°/s] | Δd closed [°] | Δv0 open [°/s] | Δd open [°] |\n|---|---|---|---|---|---|---|\n");
        for k in 0..4 {
            let _ = writeln!(
                s,
                "| {} | {:.2} | {:.2} | {:+.2} | {:+.3} | {:+.2} | {:+.3} |",
                CASES[k], closed[k], open[k], dc[k].0, dc[k].1, dopen[k].0, dopen[k].1
            );
        }
        let _ = writeln!(
            s,
            "| sum of all cases | {:.2} | {:.2} | | | | |",
            closed.iter().sum::<f64>(),
            open.iter().sum::<f64>()
        );
    }
    let _ = writeln!(
        s,
        "\n{} simulations in {wall_seconds:.1} s wall.",
        c.simulations
    );
    s
}
