//! The paper's figures from a [`Report`]: 3 (the triphasic stimulation of each movement),
//! 5A/5B (static perturbations), 6A–D (open loop,
//! closed loop, torque-driven without and with feedback), 7A/7B (torque pulses), 8 (pulses: the
//! same four models) and 9A/9B (internal forces of the elbow flexor), each as PNG and SVG.

use crate::control::triphasic::ONSET;
use crate::control::Triphasic;
use crate::master::output::figures::{
    bar_figure, line_figure, scatter_figure, Band, Bar, FigureError, Panel, Point, Series, Style,
};
use crate::master::paper::experiments::Report;
use crate::master::trace::Trace;
use crate::model::MUSCLE_NAMES;
use std::path::Path;

const STATIC: [(&str, &str); 4] = [
    ("inertia_plus", "inertia +"),
    ("inertia_minus", "inertia −"),
    ("damping_plus", "damping +"),
    ("damping_minus", "damping −"),
];

fn series(t: &Trace, col: &str, label: &str, style: Style, degrees: bool) -> Series {
    let y = t
        .column(col)
        .unwrap_or(&[])
        .iter()
        .map(|v| if degrees { v.to_degrees() } else { *v })
        .collect();
    Series::new(label, t.time.clone(), y, style)
}

fn angle_panel(r: &Report, title: &str, reference: &str, runs: &[(String, String)]) -> Panel {
    let mut s = Vec::new();
    if let Some(x) = r.run(reference) {
        s.push(series(
            &x.trace,
            "elbow.angle",
            "reference",
            Style::dashed(0),
            true,
        ));
    }
    for (k, (name, label)) in runs.iter().enumerate() {
        if let Some(x) = r.run(name) {
            s.push(series(
                &x.trace,
                "elbow.angle",
                label,
                Style::solid(k + 1),
                true,
            ));
        }
    }
    Panel {
        title: title.into(),
        x_label: "time [s]".into(),
        y_label: "elbow angle [°]".into(),
        series: s,
        bands: Vec::new(),
    }
}

/// The interval during which the external torque of `t` departs from its initial value
/// (the pulse of a dynamic run): from the first communication point that has the pulse
/// to the first one after it that has not (or the end of the run).
fn pulse(t: &Trace) -> Option<(f64, f64)> {
    let torque = t.column("elbow.external_torque")?;
    let base = *torque.first()?;
    let off = |v: &f64| (v - base).abs() > 1e-9 * base.abs().max(1.0);
    let start = torque.iter().position(off)?;
    let end = torque[start..]
        .iter()
        .position(|v| !off(v))
        .map_or(t.time.len() - 1, |k| start + k);
    Some((t.time[start], t.time[end]))
}

/// The pulse of the dynamic runs of `movement` as a shaded band labelled `label`. Every
/// variant has its pulse at the same time (its onset comes from the reference run), but in
/// the torque-driven runs the external torque also carries the drive, so the interval is
/// read from a musculoskeletal run, where it is the constant torque plus the pulse alone.
fn pulse_band(r: &Report, movement: &str, label: &str, colour: usize) -> Option<Band> {
    let (from, to) = ["closed_50ms", "open", "closed_25ms"]
        .iter()
        .filter_map(|v| r.run(&format!("dynamic_{movement}_with_{v}")))
        .find_map(|x| pulse(&x.trace))?;
    Some(Band {
        label: label.into(),
        from,
        to,
        colour,
    })
}

/// Elbow angles of the four pulse runs of `variant` with both references (flexion dashed
/// blue, extension dashed grey) and both pulse intervals shaded.
fn pulse_panel(r: &Report, title: &str, variant: &str) -> Panel {
    let mut p = angle_panel(
        r,
        title,
        "dynamic_flexion_reference",
        &dynamic_runs(variant),
    );
    if let Some(x) = r.run("dynamic_flexion_reference") {
        p.series[0] = series(
            &x.trace,
            "elbow.angle",
            "reference (flexion)",
            Style::dashed(0),
            true,
        );
    }
    if let Some(x) = r.run("dynamic_extension_reference") {
        p.series.insert(
            1,
            series(
                &x.trace,
                "elbow.angle",
                "reference (extension)",
                Style::dashed(7),
                true,
            ),
        );
    }
    p.bands
        .extend(pulse_band(r, "flexion", "pulse (flexion)", 9));
    p.bands
        .extend(pulse_band(r, "extension", "pulse (extension)", 6));
    p
}

fn static_runs(variant: &str) -> Vec<(String, String)> {
    STATIC
        .iter()
        .map(|(c, l)| (format!("static_{c}_{variant}"), (*l).to_string()))
        .collect()
}

fn dynamic_runs(variant: &str) -> Vec<(String, String)> {
    [
        "flexion_with",
        "flexion_against",
        "extension_with",
        "extension_against",
    ]
    .iter()
    .map(|c| (format!("dynamic_{c}_{variant}"), c.replace('_', " ")))
    .collect()
}

/// One panel of Fig. 3: each involved muscle's open-loop stimulation over [0, `end`] as a
/// step line, its four levels in its legend entry as "u0 | u_acc (agonists) or u_min
/// (antagonists) | u_dec | u_final", and the acceleration and braking phases shaded.
pub fn stimulation_panel(title: &str, p: &Triphasic, end: f64) -> Panel {
    let mid = 0.5 * (ONSET + p.t1);
    let acc = p.open_loop(mid);
    let times = [0.0, ONSET, p.t1, p.t2, end];
    let mut series = Vec::new();
    for (k, i) in (0..MUSCLE_NAMES.len())
        .filter(|&i| p.involved[i])
        .enumerate()
    {
        let levels = [p.u0[i], acc[i], p.u_dec[i], p.u_final[i]];
        let (mut x, mut y) = (Vec::new(), Vec::new());
        for (j, v) in levels.iter().enumerate() {
            x.extend([times[j], times[j + 1]]);
            y.extend([*v, *v]);
        }
        let role = if p.agonists[i] {
            "agonist"
        } else {
            "antagonist"
        };
        series.push(Series::new(
            format!(
                "{} ({role}) {:.3} | {:.3} | {:.3} | {:.3}",
                MUSCLE_NAMES[i], levels[0], levels[1], levels[2], levels[3]
            ),
            x,
            y,
            if p.agonists[i] {
                Style::solid(k)
            } else {
                Style::dashed(k)
            },
        ));
    }
    Panel {
        title: title.into(),
        x_label: "time [s]".into(),
        y_label: "stimulation u_open [–]".into(),
        series,
        bands: vec![
            Band {
                label: format!("acceleration (0.1 s – t1 = {:.3} s)", p.t1),
                from: ONSET,
                to: p.t1,
                colour: 1,
            },
            Band {
                label: format!("braking (t1 – t2 = {:.2} s)", p.t2),
                from: p.t1,
                to: p.t2,
                colour: 0,
            },
        ],
    }
}

/// Writes every figure into `dir` (created if needed). Figures whose runs are missing (a
/// partial `arm26 run`) are skipped.
pub fn write_all(r: &Report, dir: &Path) -> Result<Vec<String>, FigureError> {
    let _ = std::fs::create_dir_all(dir);
    let mut written = Vec::new();
    let has = |name: &str| r.run(name).is_some();
    if !r.open_loops.is_empty() {
        let end = r
            .run("reference")
            .and_then(|x| x.trace.time.last().copied())
            .unwrap_or(1.0);
        let panels: Vec<Panel> = r
            .open_loops
            .iter()
            .zip(["A", "B", "C"])
            .map(|((name, p, _), letter)| {
                stimulation_panel(&format!("{letter}  {}", name.replace('_', ", ")), p, end)
            })
            .collect();
        line_figure(
            &dir.join("fig3_stimulation"),
            "Figure 3: triphasic open-loop stimulation (legend: u0 | u_acc or u_min | u_dec | u_final)",
            &panels,
            1,
        )?;
        written.push("fig3_stimulation".into());
    }
    if has("static_inertia_plus_closed_50ms") {
        line_figure(
            &dir.join("fig5b_static_closed_loop"),
            "Figure 5B: static perturbations, closed loop (50 ms)",
            &[angle_panel(
                r,
                "elbow angle",
                "reference",
                &static_runs("closed_50ms"),
            )],
            1,
        )?;
        written.push("fig5b_static_closed_loop".into());
        let points: Vec<Point> = STATIC
            .iter()
            .filter_map(|(c, l)| {
                r.static_deltas
                    .iter()
                    .find(|d| d.0 == *c && d.1 == "closed_50ms")
                    .map(|d| Point {
                        label: (*l).into(),
                        x: d.2,
                        y: d.3,
                        x_err: None,
                        y_err: None,
                    })
            })
            .collect();
        scatter_figure(
            &dir.join("fig5a_early_velocity_vs_dysmetria"),
            "Figure 5A: early velocity vs dysmetria (closed loop 50 ms)",
            "Δ early velocity [°/s]",
            "Δ dysmetria [°]",
            &points,
        )?;
        written.push("fig5a_early_velocity_vs_dysmetria".into());
        let panels = [
            angle_panel(
                r,
                "A  musculoskeletal, open loop",
                "reference",
                &static_runs("open"),
            ),
            angle_panel(
                r,
                "B  musculoskeletal, closed loop (50 ms)",
                "reference",
                &static_runs("closed_50ms"),
            ),
            angle_panel(
                r,
                "C  torque-driven, open loop",
                "torque_reference",
                &static_runs("torque_open"),
            ),
            angle_panel(
                r,
                "D  torque-driven, 100 ms feedback",
                "torque_reference",
                &static_runs("torque_feedback"),
            ),
        ];
        line_figure(
            &dir.join("fig6_comparison"),
            "Figure 6: open loop, closed loop and torque-driven model",
            &panels,
            2,
        )?;
        written.push("fig6_comparison".into());
    }
    if has("dynamic_flexion_with_closed_50ms") {
        let mut bars = Vec::new();
        for (case, variant, q1, q2) in r.quotients.iter().filter(|q| q.1 == "closed_50ms") {
            bars.push(Bar {
                group: case.replace('_', " "),
                label: "Δt = 37.5 ms".into(),
                value: *q1,
            });
            bars.push(Bar {
                group: case.replace('_', " "),
                label: "Δt = 100 ms".into(),
                value: *q2,
            });
            let _ = variant;
        }
        bar_figure(
            &dir.join("fig7a_velocity_quotients"),
            "Figure 7A: velocity quotient (closed loop 50 ms)",
            "θ̇(t_p) / θ̇(t_p + Δt)",
            &bars,
        )?;
        written.push("fig7a_velocity_quotients".into());
        let p = pulse_panel(r, "elbow angle", "closed_50ms");
        line_figure(
            &dir.join("fig7b_pulses"),
            "Figure 7B: torque pulses, closed loop (50 ms)",
            &[p],
            1,
        )?;
        written.push("fig7b_pulses".into());
        let panels: Vec<Panel> = [
            ("open", "A  musculoskeletal, open loop"),
            ("closed_50ms", "B  musculoskeletal, closed loop (50 ms)"),
            ("torque_open", "C  torque-driven, open loop"),
            ("torque_feedback", "D  torque-driven, 100 ms feedback"),
        ]
        .iter()
        .map(|(v, t)| pulse_panel(r, t, v))
        .collect();
        line_figure(
            &dir.join("fig8_pulses_comparison"),
            "Figure 8: torque pulses, open loop, closed loop and torque-driven model",
            &panels,
            2,
        )?;
        written.push("fig8_pulses_comparison".into());
    }
    for (file, title, run, reference) in [
        (
            "fig9a_internal_forces_inertia",
            "Figure 9A: elbow flexor, increased inertia",
            "static_inertia_plus_closed_50ms",
            "reference",
        ),
        (
            "fig9b_internal_forces_pulse",
            "Figure 9B: elbow flexor, flexion with a pulse against it",
            "dynamic_flexion_against_closed_50ms",
            "dynamic_flexion_reference",
        ),
    ] {
        let (Some(p), Some(q)) = (r.run(run), r.run(reference)) else {
            continue;
        };
        let pair = |col: &str, y: &str, title: &str, deg: bool| Panel {
            title: title.into(),
            x_label: "time [s]".into(),
            y_label: y.into(),
            series: vec![
                series(&q.trace, col, "unperturbed", Style::dashed(0), deg),
                series(&p.trace, col, "perturbed", Style::solid(1), deg),
            ],
            bands: pulse(&p.trace)
                .map(|(from, to)| Band {
                    label: "pulse".into(),
                    from,
                    to,
                    colour: 9,
                })
                .into_iter()
                .collect(),
        };
        let mut stim = pair(
            "Elbow_flexor.u_seen",
            "stimulation, activity [–]",
            "stimulation u and activity q",
            false,
        );
        stim.series[0].label = "u unperturbed".into();
        stim.series[1].label = "u perturbed".into();
        stim.series.push(series(
            &q.trace,
            "Elbow_flexor.activation",
            "q unperturbed",
            Style::dotted(0),
            false,
        ));
        stim.series.push(series(
            &p.trace,
            "Elbow_flexor.activation",
            "q perturbed",
            Style::dotted(1),
            false,
        ));
        let panels = [
            pair("elbow.angle", "elbow angle [°]", "elbow angle", true),
            stim,
            pair("Elbow_flexor.F_MTU", "F_MTU [N]", "muscle force", false),
            pair(
                "Elbow_flexor.ellipse1.contact_force",
                "contact force [N]",
                "contact force (ellipse 1)",
                false,
            ),
            pair(
                "elbow.constraint_force",
                "constraint force [N]",
                "elbow joint constraint force",
                false,
            ),
            pair(
                "elbow.muscle_torque",
                "torque [N m]",
                "active joint torque",
                false,
            ),
        ];
        line_figure(&dir.join(file), title, &panels, 2)?;
        written.push(file.into());
    }
    Ok(written)
}

/// The run animated for each experiment group: (run, title).
pub const ANIMATED: [(&str, &str); 3] = [
    ("reference", "reference flexion, open loop"),
    (
        "static_inertia_plus_closed_50ms",
        "inertia +, closed loop (50 ms)",
    ),
    (
        "dynamic_flexion_against_closed_50ms",
        "flexion, pulse against it, closed loop (50 ms)",
    ),
];

/// Writes `animation_<run>.svg` into `dir` for each run of [`ANIMATED`] the report has
/// (runs recorded with their geometry); returns the file names written with their titles.
pub fn write_animations(r: &Report, dir: &Path) -> Result<Vec<(String, String)>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    let mut written = Vec::new();
    for (run, title) in ANIMATED {
        let Some(x) = r.run(run) else { continue };
        let svg = crate::master::output::animation::svg(&x.trace, title)?;
        let name = format!("animation_{run}.svg");
        let path = dir.join(&name);
        std::fs::write(&path, svg).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        written.push((name, title.to_owned()));
    }
    Ok(written)
}
