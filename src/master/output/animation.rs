//! The arm animated, for any run: an SVG with SMIL animation (plays in every browser, also
//! inside an `<img>`; the first frame is what a viewer without animation shows). Drawn from
//! the run's recorded outputs of `Arm26.fmu` only:
//!
//! - both segments, shoulder → elbow → wrist (`<joint>.position_x/z`, `wrist.position_x/z`);
//! - the six muscle paths, origin → via-ellipse 1 → via-ellipse 2 → insertion
//!   (`<muscle>.origin_x/z`, `.ellipse<k>.point_x/z`, `.insertion_x/z`), each coloured by
//!   its activation (`<muscle>.activation`: pale at 0, dark red at 1), with a dot where the
//!   path passes each via-ellipse;
//! - the external elbow torque (`elbow.external_torque`: the constant torque, the pulses,
//!   an exoskeleton's) as an arrow at the wrist, perpendicular to the forearm, pointing the
//!   way it turns the forearm, 4 cm per N m;
//! - the time.
//!
//! World x (anterior) points right and z (superior) up. Frames every 20 ms of the run,
//! played 4× slower than real time, looping.

use crate::master::files;
use crate::master::trace::Trace;
use crate::model::MUSCLE_NAMES;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// Time between frames, in run time [s].
pub const FRAME: f64 = 0.02;
/// How much slower than real time the animation plays.
pub const SLOWDOWN: f64 = 4.0;
/// Arrow length per N m of external torque [m].
pub const ARROW_PER_NM: f64 = 0.04;

const SIZE: f64 = 640.0;

/// The attribute on the root element that marks a file as one of these animations: an
/// existing file is replaced by [`write_file`] only if it carries it.
const MARK: &str = "data-arm26=\"animation\"";

/// Largest run CSV [`write_file`] reads [bytes] (a 10 s run at 1 ms with its geometry is
/// about 25 MB).
pub const CSV_CAP: u64 = 1 << 30;

/// `arm26 animate`: reads the run CSV `csv` (as `arm26 reproduce` writes it into `runs/`)
/// and writes its animation to `out` (default: beside it, `.svg` for `.csv`), atomically.
/// Refuses to replace a file that is not an animation of this program (the CSV itself
/// included); returns the path written.
pub fn write_file(csv: &Path, out: Option<&Path>, title: Option<&str>) -> Result<PathBuf, String> {
    let out = match out {
        Some(o) => o.to_path_buf(),
        None => csv.with_extension("svg"),
    };
    if out.exists() {
        let ours = std::fs::read(&out).is_ok_and(|b| {
            let head = &b[..b.len().min(512)];
            String::from_utf8_lossy(head).contains(MARK)
        });
        if !ours || out.canonicalize().ok() == csv.canonicalize().ok() {
            return Err(format!(
                "{} exists and is not an animation written by arm26; not replaced (give --out)",
                out.display()
            ));
        }
    }
    let text = files::read_capped(csv, CSV_CAP)?;
    let name = csv
        .file_stem()
        .map_or_else(|| "run".to_owned(), |s| s.to_string_lossy().into_owned());
    let trace = Trace::from_csv(&name, &text).map_err(|e| format!("{}: {e}", csv.display()))?;
    let svg = svg(&trace, title.unwrap_or(&name)).map_err(|e| format!("{}: {e}", csv.display()))?;
    files::write_atomic(&out, svg.as_bytes(), false)?;
    Ok(out)
}

/// The columns an animation needs (besides `time`).
pub fn required_columns() -> Vec<String> {
    let mut v = Vec::new();
    for j in ["shoulder", "elbow", "wrist"] {
        v.push(format!("{j}.position_x"));
        v.push(format!("{j}.position_z"));
    }
    for m in MUSCLE_NAMES {
        for p in ["origin", "ellipse1.point", "ellipse2.point", "insertion"] {
            v.push(format!("{m}.{p}_x"));
            v.push(format!("{m}.{p}_z"));
        }
        v.push(format!("{m}.activation"));
    }
    v.push("elbow.external_torque".into());
    v
}

/// Pale yellow at 0 to dark red at 1, for an activation in [0, 1].
fn colour(q: f64) -> String {
    let q = if q.is_finite() {
        q.clamp(0.0, 1.0)
    } else {
        0.0
    };
    let lerp = |a: f64, b: f64| (a + (b - a) * q).round() as u8;
    format!(
        "#{:02x}{:02x}{:02x}",
        lerp(255.0, 165.0),
        lerp(220.0, 0.0),
        lerp(140.0, 38.0)
    )
}

/// The animation of `trace` as SVG text; `title` is drawn at the top. Errors name the
/// first missing column.
pub fn svg(trace: &Trace, title: &str) -> Result<String, String> {
    for c in required_columns() {
        if trace.column(&c).is_none() {
            return Err(format!(
                "run {}: no column {c:?} (a run of `arm26 reproduce` records the geometry; the calibration's runs do not)",
                trace.name
            ));
        }
    }
    let (Some(&t0), Some(&t1)) = (trace.time.first(), trace.time.last()) else {
        return Err(format!("run {}: no rows", trace.name));
    };
    let n = ((t1 - t0) / FRAME).floor() as usize + 1;
    let times: Vec<f64> = (0..n).map(|k| t0 + k as f64 * FRAME).collect();
    let at = |c: &str, t: f64| trace.at(c, t).unwrap_or(f64::NAN);
    let point = |p: &str, t: f64| [at(&format!("{p}_x"), t), at(&format!("{p}_z"), t)];
    // the view: every point of every frame, with a margin for the arrow
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    let cols = required_columns();
    for pair in cols.chunks(2).filter(|c| c[0].ends_with("_x")) {
        for &t in &times {
            let (x, z) = (at(&pair[0], t), at(&pair[1], t));
            if x.is_finite() && z.is_finite() {
                lo = [lo[0].min(x), lo[1].min(z)];
                hi = [hi[0].max(x), hi[1].max(z)];
            }
        }
    }
    if !(lo[0].is_finite() && hi[0].is_finite()) {
        return Err(format!("run {}: no finite position", trace.name));
    }
    let pad = 0.12;
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]) + 2.0 * pad;
    let scale = (SIZE - 60.0) / span;
    let cx = 0.5 * (lo[0] + hi[0]);
    let cz = 0.5 * (lo[1] + hi[1]);
    let px = |p: [f64; 2]| -> (f64, f64) {
        (
            SIZE / 2.0 + (p[0] - cx) * scale,
            SIZE / 2.0 + 20.0 - (p[1] - cz) * scale,
        )
    };
    let pts = |ps: &[[f64; 2]]| -> String {
        ps.iter()
            .map(|p| {
                let (x, y) = px(*p);
                format!("{x:.1},{y:.1}")
            })
            .collect::<Vec<_>>()
            .join(" ")
    };
    let dur = (t1 - t0).max(FRAME) * SLOWDOWN;
    let animate = |attr: &str, values: &[String]| -> String {
        format!(
            "<animate attributeName=\"{attr}\" dur=\"{dur:.3}s\" repeatCount=\"indefinite\" calcMode=\"discrete\" values=\"{}\"/>",
            values.join(";")
        )
    };
    let mut s = String::new();
    let _ = write!(
        s,
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{SIZE}\" height=\"{SIZE}\" viewBox=\"0 0 {SIZE} {SIZE}\" {MARK} font-family=\"DejaVu Sans, Verdana, sans-serif\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n<text x=\"12\" y=\"24\" font-size=\"16\">{}</text>\n",
        crate::master::output::report_html::escape(title)
    );
    // the segments
    let arm: Vec<String> = times
        .iter()
        .map(|&t| {
            pts(&[
                point("shoulder.position", t),
                point("elbow.position", t),
                point("wrist.position", t),
            ])
        })
        .collect();
    let _ = writeln!(
        s,
        "<polyline fill=\"none\" stroke=\"#555\" stroke-width=\"9\" stroke-linecap=\"round\" stroke-linejoin=\"round\" points=\"{}\">{}</polyline>",
        arm[0],
        animate("points", &arm)
    );
    // the muscles, each with its activation colour and its via-ellipse dots
    for m in MUSCLE_NAMES {
        let path: Vec<String> = times
            .iter()
            .map(|&t| {
                pts(&[
                    point(&format!("{m}.origin"), t),
                    point(&format!("{m}.ellipse1.point"), t),
                    point(&format!("{m}.ellipse2.point"), t),
                    point(&format!("{m}.insertion"), t),
                ])
            })
            .collect();
        let colours: Vec<String> = times
            .iter()
            .map(|&t| colour(at(&format!("{m}.activation"), t)))
            .collect();
        let _ = writeln!(
            s,
            "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"3.5\" stroke-linejoin=\"round\" points=\"{}\"><title>{m}</title>{}{}</polyline>",
            colours[0],
            path[0],
            animate("points", &path),
            animate("stroke", &colours)
        );
        for k in [1, 2] {
            let (xs, ys): (Vec<String>, Vec<String>) = times
                .iter()
                .map(|&t| {
                    let (x, y) = px(point(&format!("{m}.ellipse{k}.point"), t));
                    (format!("{x:.1}"), format!("{y:.1}"))
                })
                .unzip();
            let _ = writeln!(
                s,
                "<circle r=\"3\" fill=\"#1f77b4\" cx=\"{}\" cy=\"{}\">{}{}</circle>",
                xs[0],
                ys[0],
                animate("cx", &xs),
                animate("cy", &ys)
            );
        }
    }
    // the joints
    for j in ["shoulder", "elbow"] {
        let (xs, ys): (Vec<String>, Vec<String>) = times
            .iter()
            .map(|&t| {
                let (x, y) = px(point(&format!("{j}.position"), t));
                (format!("{x:.1}"), format!("{y:.1}"))
            })
            .unzip();
        let _ = writeln!(
            s,
            "<circle r=\"7\" fill=\"white\" stroke=\"#222\" stroke-width=\"2\" cx=\"{}\" cy=\"{}\">{}{}</circle>",
            xs[0],
            ys[0],
            animate("cx", &xs),
            animate("cy", &ys)
        );
    }
    // the external torque: an arrow at the wrist, perpendicular to the forearm
    let arrow: Vec<String> = times
        .iter()
        .map(|&t| {
            let (e, w) = (point("elbow.position", t), point("wrist.position", t));
            let tau = at("elbow.external_torque", t);
            let (dx, dz) = (w[0] - e[0], w[1] - e[1]);
            let len = (dx * dx + dz * dz).sqrt().max(1e-9);
            // flexion positive: the forearm turns counter-clockwise in the x–z view
            let (nx, nz) = (-dz / len, dx / len);
            let a = if tau.is_finite() {
                tau * ARROW_PER_NM
            } else {
                0.0
            };
            let tip = [w[0] + nx * a, w[1] + nz * a];
            let h = 0.3 * a.abs().min(0.05) * a.signum();
            let (ux, uz) = (dx / len, dz / len);
            let back = [tip[0] - nx * h, tip[1] - nz * h];
            pts(&[
                w,
                tip,
                [back[0] + ux * h * 0.6, back[1] + uz * h * 0.6],
                tip,
                [back[0] - ux * h * 0.6, back[1] - uz * h * 0.6],
            ])
        })
        .collect();
    let _ = writeln!(
        s,
        "<polyline fill=\"none\" stroke=\"#2ca02c\" stroke-width=\"3\" stroke-linejoin=\"round\" points=\"{}\"><title>external elbow torque</title>{}</polyline>",
        arrow[0],
        animate("points", &arrow)
    );
    // the time, one label per frame, each visible in its own slot
    let _ = writeln!(s, "<g font-size=\"14\" fill=\"#222\">");
    for (k, t) in times.iter().enumerate() {
        let (a, b) = (k as f64 / n as f64, (k + 1) as f64 / n as f64);
        let values = if k == 0 {
            "visible;hidden".to_owned()
        } else if k + 1 == n {
            "hidden;visible".to_owned()
        } else {
            "hidden;visible;hidden".to_owned()
        };
        let key_times = if k == 0 {
            format!("0;{b:.6}")
        } else if k + 1 == n {
            format!("0;{a:.6}")
        } else {
            format!("0;{a:.6};{b:.6}")
        };
        let _ = writeln!(
            s,
            "<text x=\"12\" y=\"{:.0}\" visibility=\"{}\">t = {t:.2} s<animate attributeName=\"visibility\" dur=\"{dur:.3}s\" repeatCount=\"indefinite\" calcMode=\"discrete\" keyTimes=\"{key_times}\" values=\"{values}\"/></text>",
            SIZE - 14.0,
            if k == 0 { "visible" } else { "hidden" }
        );
    }
    let _ = writeln!(
        s,
        "</g>\n<text x=\"{:.0}\" y=\"{:.0}\" font-size=\"12\" fill=\"#555\" text-anchor=\"end\">{SLOWDOWN}× slower than real time · muscles by activation: pale 0, red 1 · green: external torque</text>\n</svg>",
        SIZE - 12.0,
        SIZE - 14.0
    );
    Ok(s)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A synthetic run: the forearm turning from 60° to 90° while the flexor activates.
    fn run() -> Trace {
        let mut t = Trace::new("r", required_columns());
        for k in 0..=100 {
            let x = k as f64 * 0.01;
            let th = (60.0 + 30.0 * x).to_radians();
            let e = [0.0, -0.3];
            let w = [e[0] + 0.25 * th.sin(), e[1] - 0.25 * th.cos()];
            let mut row = vec![0.0, 0.0, e[0], e[1], w[0], w[1]];
            for _ in MUSCLE_NAMES {
                row.extend([
                    0.0,
                    0.0,
                    0.0,
                    -0.1,
                    e[0],
                    e[1] + 0.02,
                    w[0] * 0.3,
                    w[1] * 0.3,
                ]);
                row.push(x);
            }
            row.push(if (0.3..0.35).contains(&x) { 5.0 } else { 0.0 });
            t.push(x, &row);
        }
        t
    }

    #[test]
    fn every_element_is_animated_over_the_run() {
        let s = svg(&run(), "reference flexion").expect("svg");
        assert!(s.starts_with("<svg") && s.trim_end().ends_with("</svg>"));
        // 51 frames at 20 ms, played over 4 s
        assert_eq!(s.matches("<text x=\"12\" y=\"626\"").count(), 51);
        assert!(s.contains("dur=\"4.000s\""));
        // two segments, six muscles, the arrow: 8 animated polylines
        assert_eq!(s.matches("<polyline").count(), 8);
        // the activation colours run from pale to dark red
        assert!(s.contains(&colour(0.0)) && s.contains(&colour(1.0)));
        assert_eq!(colour(0.0), "#ffdc8c");
        assert_eq!(colour(1.0), "#a50026");
        // the pulse draws the arrow away from the wrist in some frames only
        let arrow = s
            .lines()
            .find(|l| l.contains("external elbow torque"))
            .expect("arrow");
        let values = arrow.split("values=\"").nth(1).expect("values");
        let frames: Vec<&str> = values.split('"').next().unwrap_or("").split(';').collect();
        assert_eq!(frames.len(), 51);
        let moving = frames
            .iter()
            .filter(|f| {
                let p: Vec<&str> = f.split(' ').collect();
                p[0] != p[1]
            })
            .count();
        assert!((2..=4).contains(&moving), "{moving} frames with an arrow");
    }

    #[test]
    fn every_run_records_what_an_animation_needs() {
        let mut recorded = crate::master::cosim::recorded_outputs();
        recorded.extend(crate::master::cosim::geometry_outputs());
        recorded.push("elbow.external_torque".into());
        for c in required_columns() {
            assert!(recorded.contains(&c), "{c} is not recorded");
        }
    }

    #[test]
    fn a_run_without_the_positions_is_refused_by_name() {
        let mut t = Trace::new("old", vec!["elbow.angle".into()]);
        t.push(0.0, &[1.0]);
        let e = svg(&t, "x").unwrap_err();
        assert!(
            e.contains("run old: no column \"shoulder.position_x\""),
            "{e}"
        );
    }
}
