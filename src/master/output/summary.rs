//! Writes what `reproduce` computed: one CSV per run, and a summary (Markdown, and the same
//! table for the terminal) of the open loops, the criteria, the static deltas, the velocity
//! quotients and the findings.

use crate::master::paper::criteria::Ending;
use crate::master::paper::experiments::Report;
use crate::master::paper::findings::{self, Class};
use crate::master::paper::structure;
use crate::master::paper::targets::{Targets, CASES};
use std::fmt::Write as _;
use std::path::Path;

/// The line that counts the findings by class (the same in `summary.md`, the terminal and
/// the README).
pub fn tally_line(r: &Report) -> String {
    let (h, b, f) = findings::tally(&r.findings);
    format!(
        "{h} of {} findings hold above resolution; {b} hold below resolution; {f} fail.",
        r.findings.len()
    )
}

/// The findings as the README quotes them: the tally line, then one table row per finding
/// with its class and margins, word for word as in `summary.md` (a test compares the
/// README with this).
pub fn readme_findings(r: &Report) -> String {
    let mut s = format!(
        "{}\n\n| finding | class | margins |\n|---|---|---|\n",
        tally_line(r)
    );
    for f in &r.findings {
        let _ = writeln!(s, "| {} | {} | {} |", f.name, f.class(), f.margin_text());
    }
    s
}

/// The summary as Markdown.
pub fn summary_markdown(r: &Report) -> String {
    let mut s = String::from("# Arm26: the paper's experiments through Arm26.fmu\n\n");
    s.push_str("## Findings (model-spec §8.1)\n\nEach finding is classed by its margins against resolutions an experiment could see (0.5° for angles, 2 °/s for early velocities, 0.1 for quotients, 2 percentage points for feedback shares, 5 N for forces, 0.1° for the tracking; src/master/paper/findings.rs says why): `holds` when every margin reaches its resolution, `holds, below resolution` when all are positive but one is smaller, `fails` otherwise.\n\n| finding | class | margins | detail |\n|---|---|---|---|\n");
    for f in &r.findings {
        let class = f.class();
        let shown = if class == Class::Holds {
            class.to_string()
        } else {
            format!("**{class}**")
        };
        let _ = writeln!(
            s,
            "| {} | {shown} | {} | {} |",
            f.name,
            f.margin_text(),
            f.detail
        );
    }
    let _ = writeln!(s, "\n{}\n", tally_line(r));
    if !r.structure.is_empty() {
        let ok = structure::all_hold(&r.structure);
        let _ = writeln!(
            s,
            "## Structure of the open loops (paper §2.2.2, Fig. 3): {}\n\n| movement | requirement | met | numbers |\n|---|---|---|---|",
            if ok { "every check met" } else { "**BROKEN: this setting is not the paper's controller**" }
        );
        for c in &r.structure {
            let _ = writeln!(
                s,
                "| {} | {} | {} | {} |",
                c.movement,
                c.requirement,
                if c.holds { "yes" } else { "**no**" },
                c.detail
            );
        }
        s.push('\n');
    }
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
            let shown = match r.run(&format!("static_{c}_{v}")).map(|x| x.criteria.ending) {
                Some(e @ (Ending::Runaway(..) | Ending::NoCorrection)) => e.show(f64::NAN, 0),
                _ => format!("{dd:+.3}"),
            };
            let _ = writeln!(s, "| {c} | {v} | {dv:+.3} | {shown} |");
        }
        s.push_str("\nThe paper's Table 1 (eq. 5 per case) needs the experimental means and SDs of Bhanpuri 2014, which are not available here: pass them with `--targets FILE` (format in src/master/targets.rs).\n");
    }
    if !r.quotients.is_empty() {
        s.push_str("\n## Torque pulses (Kalveram 2005): velocity quotient θ̇(t_p)/θ̇(t_p + Δt)\n\n| case | variant | Δt = 37.5 ms | Δt = 100 ms |\n|---|---|---|---|\n");
        for (c, v, q1, q2) in &r.quotients {
            let _ = writeln!(s, "| {c} | {v} | {q1:.3} | {q2:.3} |");
        }
    }
    s.push_str("\n## Criteria of every run\n\nPeaks are taken over the movement (from its onset at 0.1 s); a rise is the largest excess over the run's unperturbed reference at the same time (– for a reference itself). Dysmetria is not defined for the pulse runs (the paper judges them by velocity quotients).\n\n| run | early velocity [°/s] | dysmetria [°] | final angle [°] | feedback share [%] | peak F_MTU flexor [N] | rise [N] | peak contact [N] | rise [N] | peak elbow constraint [N] | rise [N] |\n|---|---|---|---|---|---|---|---|---|---|---|\n");
    for run in &r.runs {
        let c = &run.criteria;
        let rise = |k: usize| {
            if run.reference.is_some() {
                format!("{:+.1}", run.force_rise[k])
            } else {
                "–".into()
            }
        };
        let _ = writeln!(
            s,
            "| {} | {:.2} | {} | {:.2} | {:.2} | {:.1} | {} | {:.1} | {} | {:.1} | {} |",
            run.name,
            c.early_velocity,
            c.ending.show(c.dysmetria, 3),
            c.final_angle,
            100.0 * c.feedback_share,
            c.peak_muscle_force,
            rise(0),
            c.peak_contact_force,
            rise(1),
            c.peak_constraint_force,
            rise(2)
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
    let w = r
        .runs
        .iter()
        .map(|run| run.name.len())
        .max()
        .unwrap_or(3)
        .max(3);
    let _ = writeln!(
        s,
        "{:<w$} {:>9} {:>9} {:>8} {:>7}",
        "run", "v0 [°/s]", "d [°]", "end [°]", "fb [%]"
    );
    for run in &r.runs {
        let c = &run.criteria;
        let d = match c.ending {
            Ending::Corrected => format!("{:.3}", c.dysmetria),
            Ending::Pulse => "–".into(),
            Ending::Runaway(..) => "runaway".into(),
            Ending::NoCorrection => "none".into(),
        };
        let _ = writeln!(
            s,
            "{:<w$} {:>9.2} {:>9} {:>8.2} {:>7.2}",
            run.name,
            c.early_velocity,
            d,
            c.final_angle,
            100.0 * c.feedback_share
        );
    }
    s.push_str(
        "v0: early velocity, 155 ms after the elbow first exceeds 10 °/s; d: dysmetria, the angle at\n\
         the first correction minus the angle at 1 s, positive = overshoot (–: a pulse run, judged by\n\
         its velocity quotient; runaway: no correction, still moving at the end); end: the angle at\n\
         the end of the run; fb: the largest share of the reflex in the elbow muscles' stimulation.\n\n",
    );
    if !r.structure.is_empty() {
        let broken = structure::failures(&r.structure);
        if broken.is_empty() {
            let _ = writeln!(
                s,
                "structure of the open loops (paper Fig. 3): all {} checks met\n",
                r.structure.len()
            );
        } else {
            let _ = writeln!(
                s,
                "structure of the open loops BROKEN (not the paper's controller):\n  {}\n",
                broken.join("\n  ")
            );
        }
    }
    for f in &r.findings {
        let _ = writeln!(
            s,
            "[{}] {}\n      {}\n      {}",
            f.class(),
            f.name,
            f.detail,
            f.margin_text()
        );
    }
    let _ = writeln!(s, "\n{}", tally_line(r));
    s
}

/// What produced a result: printed at the top of `summary.md`.
#[derive(Debug, Clone, PartialEq)]
pub struct Provenance {
    /// The control setting's file, or that it was the built-in one.
    pub control: String,
    /// FNV-1a 64 of the setting as the program read it (its canonical JSON), in hex: the
    /// same setting gives the same hash whatever the file's layout.
    pub control_hash: String,
    /// GUID of the FMU the runs used.
    pub fmu_guid: String,
    /// Relative tolerance the master asked the FMU for.
    pub tolerance: f64,
    /// Version of this program.
    pub version: String,
    /// When the runs were made (UTC, ISO 8601).
    pub date: String,
    /// The command line.
    pub command: String,
}

impl Provenance {
    /// The provenance of a run of this program now: `control` names the setting's source.
    pub fn now(control: &str, setting: &impl serde::Serialize, fmu_guid: &str) -> Self {
        let json = serde_json::to_string(setting).unwrap_or_default();
        let hash = fmi2_export::framing::fnv1a(json.as_bytes(), fmi2_export::framing::FNV_BASIS);
        let command: Vec<String> = std::env::args().map(|a| shell_word(&a)).collect();
        Self {
            control: control.into(),
            control_hash: format!("{hash:016x}"),
            fmu_guid: fmu_guid.into(),
            tolerance: crate::master::cosim::EXPERIMENT_TOLERANCE,
            version: env!("CARGO_PKG_VERSION").into(),
            date: utc_now(),
            command: command.join(" "),
        }
    }

    /// The block at the top of `summary.md`.
    pub fn markdown(&self) -> String {
        format!(
            "## Provenance\n\n| | |\n|---|---|\n| control setting | {} |\n| setting hash (FNV-1a 64 of its JSON) | `{}` |\n| FMU GUID | `{}` |\n| tolerance asked of the FMU | {:e} |\n| arm26 version | {} |\n| date (UTC) | {} |\n| command | `{}` |\n\n",
            self.control,
            self.control_hash,
            self.fmu_guid,
            self.tolerance,
            self.version,
            self.date,
            self.command.replace('`', "'")
        )
    }
}

/// `a` as a shell would need it quoted to give it back.
fn shell_word(a: &str) -> String {
    let plain = !a.is_empty()
        && a.chars()
            .all(|c| c.is_ascii_alphanumeric() || "-_./=:,+@%".contains(c));
    if plain {
        a.to_owned()
    } else {
        format!("'{}'", a.replace('\'', "'\\''"))
    }
}

/// The current time, UTC, as `YYYY-MM-DDTHH:MM:SSZ`.
fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    civil(secs)
}

/// `secs` since 1970-01-01T00:00:00Z as ISO 8601 (days to a proleptic Gregorian date by
/// Howard Hinnant's `civil_from_days`).
fn civil(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let rem = secs % 86_400;
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z.rem_euclid(146_097);
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    format!(
        "{y:04}-{m:02}-{d:02}T{:02}:{:02}:{:02}Z",
        rem / 3600,
        rem % 3600 / 60,
        rem % 60
    )
}

/// Writes `runs/<name>.csv` for every run and `summary.md` (with `provenance` at its top)
/// into `dir`.
pub fn write(r: &Report, dir: &Path, provenance: &Provenance) -> Result<(), String> {
    let runs = dir.join("runs");
    std::fs::create_dir_all(&runs).map_err(|e| format!("cannot create {}: {e}", runs.display()))?;
    for run in &r.runs {
        let p = runs.join(format!("{}.csv", run.name));
        std::fs::write(&p, run.trace.to_csv())
            .map_err(|e| format!("cannot write {}: {e}", p.display()))?;
    }
    let p = dir.join("summary.md");
    let md = summary_markdown(r);
    let md = match md.split_once('\n') {
        Some((title, rest)) => format!("{title}\n\n{}{}", provenance.markdown(), rest.trim_start()),
        None => md,
    };
    std::fs::write(&p, md).map_err(|e| format!("cannot write {}: {e}", p.display()))
}

#[cfg(test)]
mod tests {
    use super::{civil, shell_word};

    #[test]
    fn dates_and_shell_words() {
        assert_eq!(civil(0), "1970-01-01T00:00:00Z");
        // 2000-02-29 12:34:56 UTC
        assert_eq!(civil(951_827_696), "2000-02-29T12:34:56Z");
        assert_eq!(civil(4_102_444_800), "2100-01-01T00:00:00Z");
        assert_eq!(shell_word("--out"), "--out");
        assert_eq!(shell_word("a b"), "'a b'");
        assert_eq!(shell_word("it's"), "'it'\\''s'");
    }
}
