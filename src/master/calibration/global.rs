//! `arm26 sensitivity --sobol`: global sensitivity of the three criteria of
//! [`crate::master::calibration::sensitivity`] (early velocity, dysmetria with inertia +,
//! the 37.5 ms velocity quotient) to the control parameters and the unknown assumptions
//! varied together, by Sobol' indices from Saltelli sampling ([`crate::master::calibration::sobol`]).
//!
//! **Why Sobol' indices, not Morris screening.** Morris's elementary effects (μ*, σ) rank
//! the factors at r (d + 1) evaluations (10–50 trajectories), but σ lumps interactions and
//! non-linearity together and neither number is a share of anything. The first-order index
//! S_i is the share of the criterion's variance that factor i explains alone and the total
//! index S_Ti the share it takes part in, interactions included, so S_Ti − S_i is the
//! interaction share and Σ S_i says how additive the model is: the question of which
//! assumption matters, answered in the criterion's own variance. They cost N (d + 2)
//! evaluations: with d = 11 factors 13 per base row, i.e. about 0.6 N evaluations per
//! index (22 indices for 13 N), against r evaluations per Morris effect; the estimators
//! converge as N^−1/2 with Monte Carlo points, and faster with the Sobol' sequence used
//! here. One evaluation is five simulations at a 0.5 ms step (≈ 0.15 s of CPU), so
//! N = 40 (`--quick`, 520 evaluations) is a minute on two cores and N = 512 (the default)
//! about eight; a cluster buys the N at which the bootstrap intervals of the small indices
//! shrink below the indices themselves: N = 2^14 (213 000 evaluations, about 1.1 · 10^6
//! simulations, 9 CPU hours) is about 5 minutes on 100 cores.
//!
//! **Factors and ranges** (uniform; the base is the parameter file):
//!
//! | factor | range | why |
//! |---|---|---|
//! | u_acc, t1 (every movement alike) | × [0.9, 1.1] | the appendix's ±10 %; they are fitted to the minimum-jerk plan, so farther off is a badly tuned movement |
//! | k_p, k_d, the long reflex delay | × [0.9, 1.1] | the appendix's ±10 %; the delay is rounded to whole communication steps (0.5 ms: the spindle's delay line is a whole number of steps) |
//! | u_des | base ± 0.025 | half the standard grid's smallest spacing (0.05 → 0.1) |
//! | u_des,dec / u_des | base ± 0.075 | half the grid's spacing 0.75 → 0.9; the ratio rather than u_des,dec, so that the braking co-contraction stays below the final one whatever u_des is |
//! | robot inertia | base ± 0.0375 kg m² | half the grid's spacing (0.075) |
//! | robot damping | base ± 0.05 N m s/rad | half the grid's spacing (0.1) |
//! | start angle | base ± 7.5° | half the grid's spacing (15°) |
//! | minimum-jerk duration | base ± 0.05 s | half the grid's spacing (0.1 s) |
//!
//! The assumptions' ranges are the neighbourhood `explore` refines in, around the setting
//! it chose: there the fitted u_acc and t1 still fit, so the criteria are those of
//! reasonable movements (`explore` refits them per setting, at ~50 times the cost). The
//! minimum-jerk duration enters the movement only through that fit, so with u_acc and t1
//! held its indices are zero; likewise the reflex's for the unperturbed early velocity
//! (the feedback is exactly zero there). Ranges
//! are clipped to stay valid (inertia and damping ≥ 0, the ratio in [0.05, 0.95]). t2 is
//! not varied: the paper fixes it at 0.7 s.
//!
//! Like the other sweeps: [`plan`] (the N (d + 2) settings with stable ids), [`evaluate_item`]
//! on each, [`assemble`] (the indices with 95 % bootstrap intervals, 1000 resamples);
//! [`global`] runs them in memory.

use crate::master::calibration::explore::Setting;
use crate::master::calibration::sensitivity::{self, CriteriaRow, CRITERIA};
use crate::master::calibration::sobol::{self, Indices, Matrix};
use crate::master::calibration::sweep::{self, Item, Plan, Timing};
use crate::master::cosim::MasterError;
use crate::master::fmu::importer::Fmu;
use crate::master::paper::control_setting::ControlParams;
use crate::master::trace::Trace;
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::sync::Arc;

/// Plan kind of the global analysis.
pub const KIND: &str = "sensitivity-sobol";

/// Number of factors.
pub const N_FACTORS: usize = 11;

/// The factors, in table order.
pub const FACTORS: [&str; N_FACTORS] = [
    "u_acc",
    "t1",
    "u_des",
    "dec_ratio",
    "kp",
    "kd",
    "delay",
    "robot_inertia",
    "robot_damping",
    "start_deg",
    "duration",
];

/// What a factor's values are.
pub const UNITS: [&str; N_FACTORS] = [
    "× base",
    "× base",
    "–",
    "–",
    "× base",
    "× base",
    "× base",
    "kg m²",
    "N m s/rad",
    "°",
    "s",
];

/// Base rows N of `arm26 sensitivity --sobol`.
pub const SAMPLES: usize = 512;
/// Base rows of `--quick`.
pub const QUICK_SAMPLES: usize = 40;
/// Most base rows (13 evaluations each): the plan is held in memory when it is made and
/// merged (about 120 bytes a setting, 280 bytes a line of the file).
pub const MAX_SAMPLES: usize = 1 << 17;
/// Bootstrap resamples of the confidence intervals.
pub const BOOTSTRAP: usize = 1000;
/// Their level.
pub const LEVEL: f64 = 0.95;
/// The bootstrap's seed.
pub const SEED: u64 = 2020;

/// One factor's range.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FactorRange {
    /// Its name ([`FACTORS`]).
    pub name: String,
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

/// What generates the global plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SobolOptions {
    /// Base rows N.
    pub samples: usize,
    /// The factors' ranges, in [`FACTORS`] order.
    pub factors: Vec<FactorRange>,
    /// Communication step of every evaluation [s] (1 % of the base delay).
    pub dt: f64,
    /// Bootstrap resamples.
    pub bootstrap: usize,
    /// Confidence level.
    pub level: f64,
    /// The bootstrap's seed.
    pub seed: u64,
}

impl SobolOptions {
    /// The options for `samples` base rows around the parameters `base` (ranges as in the
    /// module documentation). Refuses a sample count outside [8, [`MAX_SAMPLES`]].
    pub fn new(base: &ControlParams, samples: usize) -> Result<Self, String> {
        if !(8..=MAX_SAMPLES).contains(&samples) {
            return Err(format!(
                "--samples {samples}: must be in [8, {MAX_SAMPLES}] ({} evaluations of 5 simulations each; larger designs do not fit one plan file in memory)",
                samples * (N_FACTORS + 2)
            ));
        }
        let s = Setting::of(base);
        // to 12 significant digits: 0.075, not 0.07500000000000001
        let tidy = |x: f64| -> f64 {
            if x == 0.0 || !x.is_finite() {
                return x;
            }
            let scale = 10f64.powi(11 - x.abs().log10().floor() as i32);
            (x * scale).round() / scale
        };
        let around =
            |v: f64, h: f64, lo: f64, hi: f64| (tidy((v - h).max(lo)), tidy((v + h).min(hi)));
        let span = (base.flexion.end_deg - base.flexion.start_deg).abs();
        let ranges = [
            (0.9, 1.1),
            (0.9, 1.1),
            around(s.u_des, 0.025, 0.005, 1.0),
            around(s.dec_ratio, 0.075, 0.05, 0.95),
            (0.9, 1.1),
            (0.9, 1.1),
            (0.9, 1.1),
            around(s.robot_inertia, 0.0375, 0.0, f64::INFINITY),
            around(s.robot_damping, 0.05, 0.0, f64::INFINITY),
            around(s.start_deg, 7.5, 20.0, 150.0 - span),
            around(s.duration, 0.05, 0.05, 2.0),
        ];
        Ok(Self {
            samples,
            factors: FACTORS
                .iter()
                .zip(ranges)
                .map(|(n, (lo, hi))| FactorRange {
                    name: (*n).to_owned(),
                    lo,
                    hi,
                })
                .collect(),
            dt: base.reflex.long_delay * sensitivity::STEPS[0],
            bootstrap: BOOTSTRAP,
            level: LEVEL,
            seed: SEED,
        })
    }
}

impl Serialize for Matrix {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.name())
    }
}

impl<'de> Deserialize<'de> for Matrix {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        match s.as_str() {
            "A" => Ok(Matrix::A),
            "B" => Ok(Matrix::B),
            _ => s
                .strip_prefix("AB")
                .and_then(|i| i.parse::<usize>().ok())
                .filter(|&i| i < N_FACTORS)
                .map(Matrix::AB)
                .ok_or_else(|| {
                    serde::de::Error::custom(format!("matrix {s:?}: expected A, B or AB0–AB10"))
                }),
        }
    }
}

/// One evaluation of the design.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SobolItem {
    /// Stable id: row · (d + 2) + the matrix's position.
    pub id: u64,
    /// Base row (0-based).
    pub row: u64,
    /// Which matrix.
    pub matrix: Matrix,
    /// The factors' values, in [`FACTORS`] order.
    pub x: [f64; N_FACTORS],
}

impl Item for SobolItem {
    fn id(&self) -> u64 {
        self.id
    }
}

/// The global plan.
pub type SobolPlan = Plan<SobolOptions, SobolItem>;

/// The plan: for each base row, A, B and A_B^(i) mapped onto the factors' ranges.
pub fn plan(options: &SobolOptions, control_hash: &str) -> Result<SobolPlan, String> {
    if options.factors.len() != N_FACTORS {
        return Err(format!(
            "{} factor ranges, expected {N_FACTORS}",
            options.factors.len()
        ));
    }
    let design = sobol::saltelli(options.samples, N_FACTORS)?;
    let mut items = Vec::with_capacity(design.len() * (N_FACTORS + 2));
    for (j, row) in design.iter().enumerate() {
        for (k, u) in row.iter().enumerate() {
            let x: [f64; N_FACTORS] = core::array::from_fn(|i| {
                let f = &options.factors[i];
                f.lo + u[i] * (f.hi - f.lo)
            });
            items.push(SobolItem {
                id: items.len() as u64,
                row: j as u64,
                matrix: Matrix::at(k),
                x,
            });
        }
    }
    Plan::new(KIND, options.clone(), control_hash, None, 0, items)
}

/// The parameters of a point `x` (in [`FACTORS`] order) around `base`.
pub fn point(base: &ControlParams, options: &SobolOptions, x: &[f64; N_FACTORS]) -> ControlParams {
    let mut q = base.clone();
    q.dt = options.dt;
    let s = Setting {
        u_des: x[2],
        dec_ratio: x[3],
        robot_inertia: x[7],
        robot_damping: x[8],
        start_deg: x[9],
        duration: x[10],
    };
    let mut q = s.apply(&q);
    for m in [
        &mut q.flexion,
        &mut q.flexion_dynamic,
        &mut q.extension_dynamic,
    ] {
        m.u_acc *= x[0];
        m.t1 *= x[1];
    }
    q.reflex.kp *= x[4];
    q.reflex.kd *= x[5];
    let steps = (base.reflex.long_delay * x[6] / options.dt).round();
    q.reflex.long_delay = steps * options.dt;
    q
}

/// The criteria of one evaluation of the plan.
pub fn evaluate_item(
    fmu: &Arc<Fmu>,
    base: &ControlParams,
    options: &SobolOptions,
    item: &SobolItem,
    keep: bool,
) -> (CriteriaRow, Vec<Trace>) {
    sensitivity::evaluate_point(fmu, &point(base, options, &item.x), item.id, keep)
}

/// The indices of the three criteria.
#[derive(Debug, Clone, PartialEq)]
pub struct GlobalSensitivity {
    /// The plan's options.
    pub options: SobolOptions,
    /// Per criterion ([`CRITERIA`]).
    pub indices: Vec<Indices>,
    /// Evaluations that failed (their rows are left out).
    pub failed: usize,
    /// Evaluations.
    pub evaluations: usize,
    /// Simulations run.
    pub simulations: usize,
}

/// The indices from the rows of the plan's evaluations (in plan order).
pub fn assemble(plan: &SobolPlan, rows: &[CriteriaRow]) -> Result<GlobalSensitivity, String> {
    let o = &plan.header.options;
    let width = N_FACTORS + 2;
    if rows.len() != o.samples * width {
        return Err(format!(
            "{} rows for a design of {} evaluations",
            rows.len(),
            o.samples * width
        ));
    }
    let indices = (0..CRITERIA.len())
        .map(|c| {
            let value = |j: usize, m: Matrix| rows[j * width + m.position()].criteria[c].0;
            let fa: Vec<f64> = (0..o.samples).map(|j| value(j, Matrix::A)).collect();
            let fb: Vec<f64> = (0..o.samples).map(|j| value(j, Matrix::B)).collect();
            let fab: Vec<Vec<f64>> = (0..N_FACTORS)
                .map(|i| (0..o.samples).map(|j| value(j, Matrix::AB(i))).collect())
                .collect();
            sobol::indices(&fa, &fb, &fab, o.bootstrap, o.level, o.seed ^ c as u64)
        })
        .collect();
    Ok(GlobalSensitivity {
        options: o.clone(),
        indices,
        failed: rows.iter().filter(|r| r.error.is_some()).count(),
        evaluations: rows.len(),
        simulations: sensitivity::SIMULATIONS_PER_POINT * rows.len(),
    })
}

/// The global analysis in one process: the plan, every evaluation (in parallel), the
/// indices. `progress` gets (done, total).
pub fn global(
    fmu: &Arc<Fmu>,
    base: &ControlParams,
    options: &SobolOptions,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<GlobalSensitivity, MasterError> {
    base.check().map_err(MasterError::Config)?;
    let hash = sweep::hash_of(base).map_err(MasterError::Config)?;
    let plan = plan(options, &hash).map_err(MasterError::Config)?;
    let done = std::sync::atomic::AtomicUsize::new(0);
    let total = plan.items.len();
    let rows = sweep::run_items(
        &plan.items,
        &|it: &SobolItem| evaluate_item(fmu, base, options, it, false).0,
        &|_, _| {
            let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
            progress(n, total);
        },
    );
    assemble(&plan, &rows).map_err(MasterError::Config)
}

fn ci(x: (f64, f64)) -> String {
    format!("[{:.3}, {:.3}]", x.0, x.1)
}

/// The indices as Markdown.
pub fn markdown(x: &GlobalSensitivity, timing: &Timing) -> String {
    use std::fmt::Write as _;
    let o = &x.options;
    let mut s = format!(
        "# Global sensitivity: Sobol indices (Saltelli sampling)\n\n{} base rows × {} = {} evaluations of {} factors ({} simulations), {} failed; {}. First-order S1 and total ST (Saltelli 2010, Jansen), {:.0} % bootstrap intervals from {} resamples. S1 is the share of the criterion's variance a factor explains alone, ST the share it takes part in (ST − S1: its interactions).\n\n",
        o.samples,
        N_FACTORS + 2,
        x.evaluations,
        N_FACTORS,
        x.simulations,
        x.failed,
        timing.text(),
        100.0 * o.level,
        o.bootstrap
    );
    s.push_str("## Factors (uniform)\n\n| factor | range | unit |\n|---|---|---|\n");
    for (f, u) in o.factors.iter().zip(UNITS) {
        let _ = writeln!(s, "| {} | {:.4} – {:.4} | {u} |", f.name, f.lo, f.hi);
    }
    for (c, name) in CRITERIA.iter().enumerate() {
        let ix = &x.indices[c];
        let _ = writeln!(
            s,
            "\n## {name}\n\n{} rows used, variance {:.4}.\n\n| factor | S1 | 95 % interval | ST | 95 % interval |\n|---|---|---|---|---|",
            ix.rows, ix.variance
        );
        for (f, e) in o.factors.iter().zip(&ix.factors) {
            let _ = writeln!(
                s,
                "| {} | {:.3} | {} | {:.3} | {} |",
                f.name,
                e.s1,
                ci(e.s1_ci),
                e.st,
                ci(e.st_ci)
            );
        }
        let sum: f64 = ix.factors.iter().map(|e| e.s1).sum();
        let _ = writeln!(s, "\nΣ S1 = {sum:.3} (1 for an additive model).");
    }
    s
}

/// The indices as CSV (criterion, factor, range, S1 and ST with their intervals, rows),
/// every number in full precision.
pub fn csv(x: &GlobalSensitivity) -> String {
    let mut s = String::from("criterion,factor,lo,hi,s1,s1_lo,s1_hi,st,st_lo,st_hi,rows\n");
    for (c, name) in CRITERIA.iter().enumerate() {
        let ix = &x.indices[c];
        for (f, e) in x.options.factors.iter().zip(&ix.factors) {
            s.push_str(&format!(
                "\"{name}\",{},{},{},{},{},{},{},{},{},{}\n",
                f.name, f.lo, f.hi, e.s1, e.s1_ci.0, e.s1_ci.1, e.st, e.st_ci.0, e.st_ci.1, ix.rows
            ));
        }
    }
    s
}

/// The bar chart: per factor, S1 and ST of each criterion.
pub fn bars(x: &GlobalSensitivity) -> Vec<crate::master::output::figures::Bar> {
    let short = ["early velocity", "dysmetria", "quotient"];
    let mut out = Vec::new();
    for (i, f) in FACTORS.iter().enumerate() {
        for (c, crit) in short.iter().enumerate() {
            let e = x.indices[c].factors[i];
            for (what, v) in [("S1", e.s1), ("ST", e.st)] {
                out.push(crate::master::output::figures::Bar {
                    group: (*f).into(),
                    label: format!("{crit} {what}"),
                    value: v,
                });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_plan_spans_the_ranges_and_keeps_the_structure_of_the_design() {
        let base = ControlParams::builtin().expect("params");
        let o = SobolOptions::new(&base, 16).expect("options");
        assert!(SobolOptions::new(&base, 4)
            .unwrap_err()
            .contains("--samples 4"));
        assert!((o.factors[2].lo - 0.075).abs() < 1e-12 && (o.factors[2].hi - 0.125).abs() < 1e-12);
        assert!((o.factors[9].lo - 52.5).abs() < 1e-12 && (o.factors[9].hi - 67.5).abs() < 1e-12);
        let p = plan(&o, "h").expect("plan");
        assert_eq!(p.items.len(), 16 * 13);
        for row in p.items.chunks(13) {
            let (a, b) = (&row[0].x, &row[1].x);
            assert_eq!(row[0].matrix, Matrix::A);
            for i in 0..N_FACTORS {
                let ab = &row[2 + i].x;
                for k in 0..N_FACTORS {
                    assert_eq!(ab[k], if k == i { b[k] } else { a[k] });
                }
            }
            for it in row {
                for (v, f) in it.x.iter().zip(&o.factors) {
                    assert!(*v >= f.lo && *v <= f.hi, "{v} not in {f:?}");
                }
            }
        }
        // the points keep the delay on whole communication steps, and the setting valid
        for it in &p.items {
            let q = point(&base, &o, &it.x);
            let steps = q.reflex.long_delay / o.dt;
            assert!((steps - steps.round()).abs() < 1e-9);
            assert!(q.check().is_ok(), "{:?}", q.check());
            assert!(q.flexion.u_des_dec < q.flexion.u_des);
        }
        // the matrices round-trip through their names
        let text = serde_json::to_string(&p.items[5]).expect("json");
        assert!(text.contains("\"matrix\":\"AB3\""), "{text}");
        let back: SobolItem = serde_json::from_str(&text).expect("back");
        assert_eq!(back, p.items[5]);
        assert!(serde_json::from_str::<Matrix>("\"AB11\"").is_err());
    }
}
