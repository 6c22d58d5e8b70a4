//! What `arm26 explore` writes: the ranked table (`explore.csv`), a summary
//! (`explore.md`: how many settings satisfy the paper's structure, the influence of each
//! assumption, the best settings, the fraction of settings where each finding holds, the
//! best and the most robust setting with every finding's class and margins), and the heat
//! map of the score over the
//! two most influential assumptions (`explore_heatmap.png/.svg`).

use crate::master::calibration::explore::{self, Exploration, AXES, UNITS};
use crate::master::calibration::sweep::Timing;
use crate::master::output::heatmap::{heatmap_figure, HeatMap};
use crate::master::paper::control_setting::ControlParams;
use std::fmt::Write as _;
use std::path::Path;

/// One setting's findings as a Markdown table (class, margins, detail).
fn findings_table(s: &mut String, o: &explore::Outcome) {
    s.push_str("| finding | class | margins | detail |\n|---|---|---|---|\n");
    for f in &o.findings {
        let _ = writeln!(
            s,
            "| {} | {} | {} | {} |",
            f.name,
            f.class(),
            f.margin_text(),
            f.detail
        );
    }
}

/// The summary as Markdown; `timing` says how long the sweep took (one process, or the
/// sum over the merged shards).
pub fn markdown(x: &Exploration, timing: &Timing) -> String {
    let mut s = String::from("# arm26 explore: the unknown assumptions, searched\n\n");
    let sims: usize = x.ranked.iter().map(|o| o.simulations).sum();
    let per = 1e3 * timing.seconds() / sims.max(1) as f64;
    let _ = match timing {
        Timing::Wall(w) => writeln!(
            s,
            "{} grid settings + {} refinement settings, {sims} simulations, {w:.0} s wall ({per:.1} ms per simulation, both cores).\n",
            x.counts.0,
            x.counts.1,
        ),
        Timing::Shards { wall, shards } => writeln!(
            s,
            "{} grid settings + {} refinement settings, {sims} simulations, {wall:.0} s wall summed over {shards} shard runs ({per:.1} ms per simulation and shard process).\n",
            x.counts.0,
            x.counts.1,
        ),
    };
    let counted = x.ranked.iter().filter(|o| o.counts()).count();
    let failed = x.ranked.iter().filter(|o| o.error.is_some()).count();
    let _ = writeln!(
        s,
        "{counted} of {} settings satisfy the paper's structure of the triphasic open loop (every agonist's u_acc at least 10 % above its u0 and u_final, the antagonists at u_min while accelerating, u_des,dec < u_des, t1 < t2 = 0.7 s) and count; {failed} failed to run; the others break the structure.\n",
        x.ranked.len()
    );
    s.push_str("Score = findings that hold above resolution + ½ · mean margin (each in resolutions, clipped to [−1, 1]); −∞ for a setting that does not count.\n\n## Influence (spread of the mean score over each axis's levels)\n\n| assumption | levels | influence |\n|---|---|---|\n");
    for k in 0..explore::N_AXES {
        let levels: Vec<String> = x.grid.levels[k].iter().map(|v| format!("{v}")).collect();
        let _ = writeln!(
            s,
            "| {} [{}] | {} | {:.3} |",
            AXES[k],
            UNITS[k],
            levels.join(", "),
            x.influence[k]
        );
    }
    s.push_str("\n## Best settings\n\n| rank | u_des | dec_ratio | robot inertia [kg m²] | robot damping [N m s/rad] | start [°] | duration [s] | score | holds | flexion u_acc | flexion t1 [s] | flexion RMS [°] |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    for (r, o) in x.ranked.iter().take(15).enumerate() {
        let v = o.setting.values();
        let f = o.fits.first();
        let _ = writeln!(
            s,
            "| {} | {:.3} | {:.3} | {:.3} | {:.2} | {:.0} | {:.2} | {:.3} | {}/{} | {:.3} | {:.3} | {:.3} |",
            r + 1,
            v[0],
            v[1],
            v[2],
            v[3],
            v[4],
            v[5],
            o.score,
            o.holds,
            o.findings.len(),
            f.map_or(f64::NAN, |f| f.u_acc),
            f.map_or(f64::NAN, |f| f.t1),
            f.map_or(f64::NAN, |f| f.rms.to_degrees())
        );
    }
    let fractions = explore::finding_fractions(&x.ranked);
    if !fractions.is_empty() {
        let _ = writeln!(
            s,
            "\n## Each finding over the {counted} settings that count\n\n| finding | holds | holds, at least below resolution |\n|---|---|---|"
        );
        for (name, h, any) in &fractions {
            let _ = writeln!(s, "| {name} | {:.0} % | {:.0} % |", 100.0 * h, 100.0 * any);
        }
    }
    if let Some(best) = x.ranked.first().filter(|o| o.counts()) {
        let (same, near) = explore::robustness(&x.ranked, best);
        let _ = writeln!(
            s,
            "\n## The best setting: {} of {} findings hold\n\nRobustness: {same} of its {near} grid neighbours (one level away on one axis) hold as many findings.\n",
            best.holds,
            best.findings.len()
        );
        findings_table(&mut s, best);
    }
    if let Some(robust) = explore::most_robust(&x.ranked) {
        let (same, near) = explore::robustness(&x.ranked, robust);
        let v = robust.setting.values();
        let _ = writeln!(
            s,
            "\n## The most robust setting (the defaults): {} of {} findings hold\n\nu_des {}, dec_ratio {}, robot inertia {} kg m², robot damping {} N m s/rad, start {}°, duration {} s; {same} of its {near} grid neighbours hold as many findings (they hold {}).\n",
            robust.holds,
            robust.findings.len(),
            v[0], v[1], v[2], v[3], v[4], v[5],
            explore::neighbour_holds(&x.ranked, robust)
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>()
                .join(", ")
        );
        findings_table(&mut s, robust);
        let all = robust.findings.len();
        let full = x
            .ranked
            .iter()
            .filter(|o| o.counts() && o.holds == all)
            .count();
        if full == 0 {
            s.push_str("\nNo setting makes every finding hold above resolution; the table above says which do at the defaults.\n");
        } else if robust.holds < all {
            let _ = writeln!(
                s,
                "\n{full} settings make every finding hold above resolution, none of them as robust as this one (see the best settings above)."
            );
        }
    }
    if failed > 0 {
        let _ = writeln!(
            s,
            "\n{failed} settings failed (their error is in explore.csv)."
        );
    }
    s
}

/// `explore_best.json`: the most robust setting's parameters, with a provenance saying how
/// they were found (`base`: the parameters swept around; `bayes_evals`: the fit's budget).
/// None when no setting counts.
pub fn best_json(
    x: &Exploration,
    base: &ControlParams,
    bayes_evals: usize,
) -> Result<Option<String>, String> {
    let Some(best) = explore::most_robust(&x.ranked) else {
        return Ok(None);
    };
    let (same, near) = explore::robustness(&x.ranked, best);
    let mut p = best.params.clone();
    let s = best.setting;
    p.provenance = format!(
        "Assumptions chosen by `arm26 explore` ({} + {} settings, {} with the paper's structure of the open loop): the most robust of the settings holding the most findings above resolution: u_des {}, u_des_dec {} ({} u_des), robot inertia {} kg m2, robot damping {} N m s/rad, start {} deg, duration {} s; {} of {} findings hold, score {:.3}; {same} of {near} grid neighbours hold as many. u_acc and t1: Bayesian optimisation inside the structure ({} simulations each). Everything else from: {}",
        x.counts.0,
        x.counts.1,
        x.ranked.iter().filter(|o| o.counts()).count(),
        s.u_des,
        s.u_des_dec(),
        s.dec_ratio,
        s.robot_inertia,
        s.robot_damping,
        s.start_deg,
        s.duration,
        best.holds,
        best.findings.len(),
        best.score,
        bayes_evals,
        base.provenance
    );
    Ok(Some(
        serde_json::to_string_pretty(&p).map_err(|e| e.to_string())? + "\n",
    ))
}

/// Writes `explore.csv`, `explore.md` and the heat map into `dir`.
pub fn write(x: &Exploration, dir: &Path, timing: &Timing) -> Result<String, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let md = markdown(x, timing);
    for (name, body) in [
        ("explore.csv", explore::ranked_csv(x)),
        ("explore.md", md.clone()),
    ] {
        let p = dir.join(name);
        std::fs::write(&p, body).map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    let grid_only: Vec<_> = x
        .ranked
        .iter()
        .filter(|o| o.index.is_some())
        .cloned()
        .collect();
    let (a, b) = explore::top_axes(&x.influence);
    let values = explore::best_over(&x.grid, &grid_only, a, b);
    let label =
        |k: usize| -> Vec<String> { x.grid.levels[k].iter().map(|v| format!("{v}")).collect() };
    let (rows, columns) = (label(a), label(b));
    let title = format!("Best score by {} and {}", AXES[a], AXES[b]);
    let (xl, yl) = (
        format!("{} [{}]", AXES[b], UNITS[b]),
        format!("{} [{}]", AXES[a], UNITS[a]),
    );
    heatmap_figure(
        &dir.join("explore_heatmap"),
        &HeatMap {
            title: &title,
            x_label: &xl,
            y_label: &yl,
            columns: &columns,
            rows: &rows,
            values: &values,
        },
    )
    .map_err(|e| e.to_string())?;
    Ok(md)
}
