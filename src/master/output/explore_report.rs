//! What `arm26 explore` writes: the ranked table (`explore.csv`), a summary
//! (`explore.md`: the influence of each assumption, the best settings with the findings
//! that hold and fail, the robustness of the best), and the heat map of the score over the
//! two most influential assumptions (`explore_heatmap.png/.svg`).

use crate::master::calibration::explore::{self, Exploration, AXES, UNITS};
use crate::master::output::heatmap::{heatmap_figure, HeatMap};
use std::fmt::Write as _;
use std::path::Path;

/// The summary as Markdown.
pub fn markdown(x: &Exploration, wall_seconds: f64) -> String {
    let mut s = String::from("# arm26 explore: the unknown assumptions, searched\n\n");
    let sims: usize = x.ranked.iter().map(|o| o.simulations).sum();
    let _ = writeln!(
        s,
        "{} grid settings + {} refinement settings, {sims} simulations, {wall_seconds:.0} s wall ({:.1} ms per simulation, both cores).\n",
        x.counts.0,
        x.counts.1,
        1e3 * wall_seconds / sims.max(1) as f64
    );
    s.push_str("Score = findings that hold + ½ · mean margin (each in [−1, 1]).\n\n## Influence (spread of the mean score over each axis's levels)\n\n| assumption | levels | influence |\n|---|---|---|\n");
    for k in 0..5 {
        let levels: Vec<String> = x.grid.levels[k].iter().map(|v| format!("{v}")).collect();
        let what = if k == 1 { " (× u_des)" } else { "" };
        let _ = writeln!(
            s,
            "| {} [{}] | {}{what} | {:.3} |",
            AXES[k],
            UNITS[k],
            levels.join(", "),
            x.influence[k]
        );
    }
    s.push_str("\n## Best settings\n\n| rank | u_des | u_des_dec | robot inertia [kg m²] | start [°] | duration [s] | score | holds | flexion t1 [s] | flexion RMS [°] |\n|---|---|---|---|---|---|---|---|---|---|\n");
    for (r, o) in x.ranked.iter().take(15).enumerate() {
        let v = o.setting.values();
        let f = o.fits.first();
        let _ = writeln!(
            s,
            "| {} | {:.3} | {:.3} | {:.3} | {:.0} | {:.2} | {:.3} | {}/{} | {:.3} | {:.3} |",
            r + 1,
            v[0],
            v[1],
            v[2],
            v[3],
            v[4],
            o.score,
            o.holds,
            o.findings.len(),
            f.map_or(f64::NAN, |f| f.t1),
            f.map_or(f64::NAN, |f| f.rms.to_degrees())
        );
    }
    if let Some(best) = x.ranked.first() {
        let (same, near) = explore::robustness(&x.ranked, best);
        let _ = writeln!(
            s,
            "\n## The best setting's findings\n\nRobustness: {same} of its {near} grid neighbours (one level away on one axis) hold as many findings.\n\n| finding | holds | margin | detail |\n|---|---|---|---|"
        );
        for f in &best.findings {
            let _ = writeln!(
                s,
                "| {} | {} | {:+.2} | {} |",
                f.name,
                if f.holds { "yes" } else { "**no**" },
                f.margin,
                f.detail
            );
        }
        if best.holds < best.findings.len() {
            s.push_str(
                "\nNo setting makes every finding hold; the table above is the closest setting.\n",
            );
        }
    }
    let failed = x.ranked.iter().filter(|o| o.error.is_some()).count();
    if failed > 0 {
        let _ = writeln!(
            s,
            "\n{failed} settings failed (their error is in explore.csv)."
        );
    }
    s
}

/// Writes `explore.csv`, `explore.md` and the heat map into `dir`.
pub fn write(x: &Exploration, dir: &Path, wall_seconds: f64) -> Result<String, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let md = markdown(x, wall_seconds);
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
    let label = |k: usize| -> Vec<String> {
        x.grid.levels[k]
            .iter()
            .map(|v| {
                if k == 1 {
                    format!("{v} × u_des")
                } else {
                    format!("{v}")
                }
            })
            .collect()
    };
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
