//! `index.html` of `arm26 reproduce`: one self-contained page — nothing is fetched, the
//! figures are embedded as `data:` URIs — with the provenance block, the structure checks
//! of the open loops, the findings with their classes and margins, every figure, the
//! animations of the arm (SVG, embedded as `data:` URIs too), and the criteria of every run (each run's CSV linked beside it, relative to the page).
//!
//! A few lines of inline script check the page itself once it has loaded: every image
//! decoded (non-zero natural size), and no script error or `console.error`. They write the
//! result into `<body data-images-ok=… data-images=… data-errors=…>`, which a headless
//! browser's `--dump-dom` shows (`.ci/report` runs Chromium on it).

use crate::master::output::summary::{tally_line, Provenance};
use crate::master::paper::criteria::Ending;
use crate::master::paper::experiments::Report;
use crate::master::paper::findings::Class;
use crate::master::paper::structure;
use std::fmt::Write as _;
use std::path::Path;

/// One embedded figure: file stem (e.g. `fig3_stimulation`) and its PNG bytes.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The figure's file stem in `figures/`.
    pub stem: String,
    /// The PNG file's bytes.
    pub png: Vec<u8>,
}

/// One embedded animation: its file name in `figures/` (e.g.
/// `animation_reference.svg`), its caption and the SVG's bytes.
#[derive(Debug, Clone, PartialEq)]
pub struct Animation {
    /// The file name in `figures/`.
    pub file: String,
    /// What it shows.
    pub caption: String,
    /// The SVG file's bytes.
    pub svg: Vec<u8>,
}

/// Writes `dir/index.html`, embedding the figures `dir/figures/<stem>.png` of `stems` and
/// the animations `dir/figures/<file>` of `animations` (file, caption).
pub fn write(
    dir: &Path,
    r: &Report,
    provenance: &Provenance,
    stems: &[String],
    animations: &[(String, String)],
) -> Result<(), String> {
    let read = |name: &str| {
        let path = dir.join("figures").join(name);
        std::fs::read(&path).map_err(|e| format!("cannot read {}: {e}", path.display()))
    };
    let figures = stems
        .iter()
        .map(|stem| {
            Ok(Figure {
                stem: stem.clone(),
                png: read(&format!("{stem}.png"))?,
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    let animations = animations
        .iter()
        .map(|(file, caption)| {
            Ok(Animation {
                file: file.clone(),
                caption: caption.clone(),
                svg: read(file)?,
            })
        })
        .collect::<Result<Vec<_>, String>>()?;
    let path = dir.join("index.html");
    std::fs::write(&path, page(r, provenance, &figures, &animations))
        .map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// `bytes` in standard base64 with padding (RFC 4648 §4).
pub fn base64(bytes: &[u8]) -> String {
    const A: &[u8; 64] = b"ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    let mut s = String::with_capacity(bytes.len().div_ceil(3) * 4);
    for c in bytes.chunks(3) {
        let n = (u32::from(c[0]) << 16)
            | (u32::from(*c.get(1).unwrap_or(&0)) << 8)
            | u32::from(*c.get(2).unwrap_or(&0));
        for (k, shift) in [18, 12, 6, 0].iter().enumerate() {
            if k <= c.len() {
                s.push(char::from(A[(n >> shift) as usize & 63]));
            } else {
                s.push('=');
            }
        }
    }
    s
}

/// `text` with the five HTML-special characters escaped.
pub fn escape(text: &str) -> String {
    let mut s = String::with_capacity(text.len());
    for ch in text.chars() {
        match ch {
            '&' => s.push_str("&amp;"),
            '<' => s.push_str("&lt;"),
            '>' => s.push_str("&gt;"),
            '"' => s.push_str("&quot;"),
            '\'' => s.push_str("&#39;"),
            c => s.push(c),
        }
    }
    s
}

const STYLE: &str = "body{font-family:'DejaVu Sans',Verdana,sans-serif;max-width:1250px;margin:2em auto;padding:0 1em;color:#222}\
table{border-collapse:collapse;margin:1em 0;font-size:0.9em}td,th{border:1px solid #ccc;padding:0.25em 0.5em;text-align:left;vertical-align:top}\
th{background:#f3f3f3}.holds{background:#e3f4e3}.below{background:#fff4d6}.fails{background:#fbe0e0}\
figure{margin:2em 0}figure img{max-width:100%;border:1px solid #ddd}figcaption{font-size:0.9em;color:#555}code{font-size:0.9em}";

/// The inline check: images decoded, no script error or console.error; the result goes
/// into attributes of `<body>`.
const CHECK: &str = "<script>(function(){var errors=0;var log=console.error;\
console.error=function(){errors++;document.body.dataset.errors=errors;log.apply(console,arguments);};\
window.addEventListener('error',function(){errors++;document.body.dataset.errors=errors;},true);\
window.addEventListener('load',function(){var imgs=document.images,ok=0;\
for(var i=0;i<imgs.length;i++){if(imgs[i].complete&&imgs[i].naturalWidth>0){ok++;}}\
document.body.dataset.images=imgs.length;document.body.dataset.imagesOk=ok;document.body.dataset.errors=errors;});})();</script>";

fn caption(stem: &str) -> &'static str {
    match stem {
        "fig3_stimulation" => "Figure 3: the triphasic open loop of each movement, with u0, u_acc (u_min for the antagonists), u_dec and u_final of every elbow muscle.",
        "fig5a_early_velocity_vs_dysmetria" => "Figure 5A: change of early velocity against change of dysmetria, the four static perturbations, closed loop (50 ms).",
        "fig5b_static_closed_loop" => "Figure 5B: elbow angle under the static perturbations, closed loop (50 ms).",
        "fig6_comparison" => "Figure 6: the static perturbations with the open loop, the closed loop and the torque-driven model without and with feedback.",
        "fig7a_velocity_quotients" => "Figure 7A: velocity quotients after the torque pulses (37.5 and 100 ms), closed loop (50 ms).",
        "fig7b_pulses" => "Figure 7B: elbow angle with the torque pulses, closed loop (50 ms).",
        "fig8_pulses_comparison" => "Figure 8: the torque pulses with the four models.",
        "fig9a_internal_forces_inertia" => "Figure 9A: elbow flexor stimulation, activity and internal forces with increased inertia.",
        "fig9b_internal_forces_pulse" => "Figure 9B: the same for the flexion with a pulse against it.",
        _ => "",
    }
}

/// The page.
pub fn page(
    r: &Report,
    provenance: &Provenance,
    figures: &[Figure],
    animations: &[Animation],
) -> String {
    let mut s = String::from("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>Arm26: the paper's experiments</title>\n");
    let _ = writeln!(s, "<style>{STYLE}</style>\n</head>\n<body>\n{CHECK}");
    s.push_str("<h1>Arm26: the paper's experiments through Arm26.fmu</h1>\n<p>Stollenmaier, Ilg &amp; Haeufle (2020), <em>Predicting perturbed human arm movements in a neuro-musculoskeletal model</em>, reproduced by <code>arm26 reproduce</code>.</p>\n");
    // provenance
    s.push_str("<h2>Provenance</h2>\n<table>\n");
    for (k, v) in [
        ("control setting", provenance.control.clone()),
        (
            "setting hash (FNV-1a 64 of its JSON)",
            provenance.control_hash.clone(),
        ),
        ("FMU GUID", provenance.fmu_guid.clone()),
        (
            "tolerance asked of the FMU",
            format!("{:e}", provenance.tolerance),
        ),
        ("arm26 version", provenance.version.clone()),
        ("date (UTC)", provenance.date.clone()),
        ("command", provenance.command.clone()),
    ] {
        let _ = writeln!(
            s,
            "<tr><th>{}</th><td><code>{}</code></td></tr>",
            escape(k),
            escape(&v)
        );
    }
    s.push_str("</table>\n");
    // findings
    let _ = writeln!(
        s,
        "<h2>Findings</h2>\n<p><strong>{}</strong> Each finding is classed by its margins against resolutions an experiment could see: 0.5° for angles, 2 °/s for early velocities, 0.1 for quotients, 2 percentage points for feedback shares, 5 N for forces, 0.1° for the tracking.</p>\n<table>\n<tr><th>finding</th><th>class</th><th>margins</th><th>detail</th></tr>",
        escape(&tally_line(r))
    );
    for f in &r.findings {
        let class = f.class();
        let css = match class {
            Class::Holds => "holds",
            Class::BelowResolution => "below",
            Class::Fails => "fails",
        };
        let _ = writeln!(
            s,
            "<tr class=\"{css}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
            escape(&f.name),
            escape(&class.to_string()),
            escape(&f.margin_text()),
            escape(&f.detail)
        );
    }
    s.push_str("</table>\n");
    // structure
    if !r.structure.is_empty() {
        let ok = structure::all_hold(&r.structure);
        let _ = writeln!(
            s,
            "<h2>Structure of the open loops (paper §2.2.2, Fig. 3)</h2>\n<p class=\"{}\">{}</p>\n<table>\n<tr><th>movement</th><th>requirement</th><th>met</th><th>numbers</th></tr>",
            if ok { "holds" } else { "fails" },
            if ok {
                "Every check is met: this is the paper's controller."
            } else {
                "BROKEN: this setting is not the paper's controller."
            }
        );
        for c in &r.structure {
            let _ = writeln!(
                s,
                "<tr class=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>",
                if c.holds { "holds" } else { "fails" },
                escape(&c.movement),
                escape(c.requirement),
                if c.holds { "yes" } else { "no" },
                escape(&c.detail)
            );
        }
        s.push_str("</table>\n");
    }
    // figures
    s.push_str("<h2>Figures</h2>\n");
    for f in figures {
        let _ = writeln!(
            s,
            "<figure id=\"{0}\"><img alt=\"{0}\" src=\"data:image/png;base64,{1}\"><figcaption>{2} (<a href=\"figures/{0}.svg\">SVG</a>)</figcaption></figure>",
            escape(&f.stem),
            base64(&f.png),
            escape(caption(&f.stem))
        );
    }
    // animations
    if !animations.is_empty() {
        let _ = writeln!(
            s,
            "<h2>The arm animated</h2>\n<p>Shoulder, elbow and wrist; the six muscle paths through their via-ellipses, coloured by activation (pale 0, dark red 1); the external elbow torque as an arrow at the wrist. Played {}× slower than real time. <code>arm26 animate runs/NAME.csv</code> animates any run.</p>",
            crate::master::output::animation::SLOWDOWN
        );
    }
    for a in animations {
        let _ = writeln!(
            s,
            "<figure id=\"{0}\"><img alt=\"{0}\" src=\"data:image/svg+xml;base64,{1}\"><figcaption>{2} (<a href=\"figures/{0}\">SVG</a>)</figcaption></figure>",
            escape(&a.file),
            base64(&a.svg),
            escape(&a.caption)
        );
    }
    // runs
    s.push_str("<h2>Criteria of every run</h2>\n<table>\n<tr><th>run</th><th>early velocity [°/s]</th><th>dysmetria [°]</th><th>final angle [°]</th><th>feedback share [%]</th><th>flexor F_MTU rise [N]</th><th>data</th></tr>\n");
    for run in &r.runs {
        let c = &run.criteria;
        let d = match c.ending {
            Ending::Corrected => format!("{:.3}", c.dysmetria),
            other => other.show(c.dysmetria, 3),
        };
        let rise = if run.reference.is_some() {
            format!("{:+.1}", run.force_rise[0])
        } else {
            "–".into()
        };
        let _ = writeln!(
            s,
            "<tr><td>{0}</td><td>{1:.2}</td><td>{2}</td><td>{3:.2}</td><td>{4:.2}</td><td>{5}</td><td><a href=\"runs/{0}.csv\">CSV</a></td></tr>",
            escape(&run.name),
            c.early_velocity,
            escape(&d),
            c.final_angle,
            100.0 * c.feedback_share,
            rise
        );
    }
    s.push_str("</table>\n</body>\n</html>\n");
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_matches_the_rfc_vectors_and_escaping_is_complete() {
        // RFC 4648 §10
        for (plain, coded) in [
            ("", ""),
            ("f", "Zg=="),
            ("fo", "Zm8="),
            ("foo", "Zm9v"),
            ("foob", "Zm9vYg=="),
            ("fooba", "Zm9vYmE="),
            ("foobar", "Zm9vYmFy"),
        ] {
            assert_eq!(base64(plain.as_bytes()), coded, "{plain:?}");
        }
        assert_eq!(base64(&[0xff, 0xfe, 0xfd]), "//79");
        assert_eq!(base64(&[0, 0, 0, 0]), "AAAAAA==");
        assert_eq!(
            escape("<a href=\"x\">'&'</a>"),
            "&lt;a href=&quot;x&quot;&gt;&#39;&amp;&#39;&lt;/a&gt;"
        );
    }

    #[test]
    fn the_page_embeds_its_figures_and_fetches_nothing() {
        let p = Provenance {
            control: "<built in>".into(),
            control_hash: "00ff".into(),
            fmu_guid: "{guid}".into(),
            tolerance: 1e-7,
            version: "0.1.0".into(),
            date: "2026-01-01T00:00:00Z".into(),
            command: "arm26 reproduce --out 'a b'".into(),
        };
        let png = vec![0x89, b'P', b'N', b'G', 1, 2, 3];
        let html = page(
            &Report::default(),
            &p,
            &[Figure {
                stem: "fig3_stimulation".into(),
                png: png.clone(),
            }],
            &[Animation {
                file: "animation_reference.svg".into(),
                caption: "reference <flexion>".into(),
                svg: b"<svg/>".to_vec(),
            }],
        );
        assert!(html.starts_with("<!DOCTYPE html>"));
        assert!(html.contains(&format!("src=\"data:image/png;base64,{}\"", base64(&png))));
        assert!(html.contains("Figure 3: the triphasic open loop"));
        assert!(html.contains(&format!(
            "src=\"data:image/svg+xml;base64,{}\"",
            base64(b"<svg/>")
        )));
        assert!(html.contains("reference &lt;flexion&gt;"));
        // the provenance is escaped, the check script is there, and nothing is fetched
        assert!(html.contains("&lt;built in&gt;") && html.contains("--out &#39;a b&#39;"));
        assert!(html.contains("dataset.imagesOk"));
        for remote in ["http://", "https://", "//cdn", "<link", "src=\"http"] {
            assert!(!html.contains(remote), "{remote}");
        }
        assert!(html.trim_end().ends_with("</html>"));
    }
}
