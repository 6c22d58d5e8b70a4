//! Writes what `reproduce` computed: one CSV per run, and a summary (Markdown, and the same
//! table for the terminal) of the open loops, the criteria, the static deltas, the velocity
//! quotients and the findings.

use crate::master::paper::experiments::Report;
use crate::master::paper::targets::{Targets, CASES};
use std::fmt::Write as _;
use std::path::Path;

/// The summary as Markdown.
pub fn summary_markdown(r: &Report) -> String {
    let mut s = String::from("# Arm26: the paper's experiments through Arm26.fmu\n\n");
    s.push_str("## Findings (model-spec §8.1)\n\n| finding | holds | detail |\n|---|---|---|\n");
    for f in &r.findings {
        let _ = writeln!(
            s,
            "| {} | {} | {} |",
            f.name,
            if f.holds { "yes" } else { "**no**" },
            f.detail
        );
    }
    let n_ok = r.findings.iter().filter(|f| f.holds).count();
    let _ = writeln!(
        s,
        "\n{n_ok} of {} findings hold with these parameters.\n",
        r.findings.len()
    );
    s.push_str("## Open loops\n\n| movement | u_acc | t1 [s] | t2 [s] | RMS to minimum jerk [°] |\n|---|---|---|---|---|\n");
    for (name, p, rms) in &r.open_loops {
        let _ = writeln!(
            s,
            "| {name} | {:.4} | {:.4} | {:.3} | {rms:.3} |",
            p.u_acc, p.t1, p.t2
        );
    }
    if !r.static_deltas.is_empty() {
        s.push_str("\n## Static perturbations (Bhanpuri 2014): perturbed minus reference\n\n| case | variant | Δ early velocity [°/s] | Δ dysmetria [°] |\n|---|---|---|---|\n");
        for (c, v, dv, dd) in &r.static_deltas {
            let _ = writeln!(s, "| {c} | {v} | {dv:+.3} | {dd:+.3} |");
        }
        s.push_str("\nThe paper's Table 1 (eq. 5 per case) needs the experimental means and SDs of Bhanpuri 2014, which are not available here: pass them with `--targets FILE` (format in src/master/targets.rs).\n");
    }
    if !r.quotients.is_empty() {
        s.push_str("\n## Torque pulses (Kalveram 2005): velocity quotient θ̇(t_p)/θ̇(t_p + Δt)\n\n| case | variant | Δt = 37.5 ms | Δt = 100 ms |\n|---|---|---|---|\n");
        for (c, v, q1, q2) in &r.quotients {
            let _ = writeln!(s, "| {c} | {v} | {q1:.3} | {q2:.3} |");
        }
    }
    s.push_str("\n## Criteria of every run\n\n| run | early velocity [°/s] | dysmetria [°] | final angle [°] | feedback share [%] | peak F_MTU flexor [N] | peak contact [N] | peak elbow constraint [N] |\n|---|---|---|---|---|---|---|---|\n");
    for run in &r.runs {
        let c = &run.criteria;
        let _ = writeln!(
            s,
            "| {} | {:.2} | {:.3} | {:.2} | {:.2} | {:.1} | {:.1} | {:.1} |",
            run.name,
            c.early_velocity,
            c.dysmetria,
            c.final_angle,
            100.0 * c.feedback_share,
            c.peak_muscle_force,
            c.peak_contact_force,
            c.peak_constraint_force
        );
    }
    s
}

/// The paper's Table 1: eq. 5 per static case, closed loop (50 ms) and open loop, and the
/// sum; NaN where a run is missing.
pub fn table1(r: &Report, t: &Targets) -> String {
    let cost = |case: &str, variant: &str, k: usize| {
        r.static_deltas
            .iter()
            .find(|d| d.0 == case && d.1 == variant)
            .map_or(f64::NAN, |d| t.0[k].cost(d.2, d.3))
    };
    let mut s = String::from("## Table 1: eq. 5 per case (targets: ");
    s.push_str(&t.0[0].provenance);
    s.push_str(")\n\n| case | closed loop (50 ms) | open loop |\n|---|---|---|\n");
    let (mut sc, mut so) = (0.0, 0.0);
    for (k, case) in CASES.iter().enumerate() {
        let (c, o) = (cost(case, "closed_50ms", k), cost(case, "open", k));
        sc += c;
        so += o;
        let _ = writeln!(s, "| {case} | {c:.2} | {o:.2} |");
    }
    let _ = writeln!(s, "| sum of all cases | {sc:.2} | {so:.2} |");
    s
}

/// A compact terminal table: findings and the criteria of every run.
pub fn summary_terminal(r: &Report) -> String {
    let mut s = String::new();
    let _ = writeln!(
        s,
        "{:<28} {:>9} {:>9} {:>8} {:>7}",
        "run", "v0 [°/s]", "d [°]", "end [°]", "fb [%]"
    );
    for run in &r.runs {
        let c = &run.criteria;
        let _ = writeln!(
            s,
            "{:<28.28} {:>9.2} {:>9.3} {:>8.2} {:>7.2}",
            run.name,
            c.early_velocity,
            c.dysmetria,
            c.final_angle,
            100.0 * c.feedback_share
        );
    }
    s.push('\n');
    for f in &r.findings {
        let _ = writeln!(
            s,
            "[{}] {}\n      {}",
            if f.holds { "holds" } else { "FAILS" },
            f.name,
            f.detail
        );
    }
    let n_ok = r.findings.iter().filter(|f| f.holds).count();
    let _ = writeln!(s, "\n{n_ok} of {} findings hold.", r.findings.len());
    s
}

/// Writes `runs/<name>.csv` for every run and `summary.md` into `dir`.
pub fn write(r: &Report, dir: &Path) -> Result<(), String> {
    let runs = dir.join("runs");
    std::fs::create_dir_all(&runs).map_err(|e| format!("cannot create {}: {e}", runs.display()))?;
    for run in &r.runs {
        let p = runs.join(format!("{}.csv", run.name));
        std::fs::write(&p, run.trace.to_csv())
            .map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    let p = dir.join("summary.md");
    std::fs::write(&p, summary_markdown(r))
        .map_err(|e| format!("cannot write {}: {e}", p.display()))
}
