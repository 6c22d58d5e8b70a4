//! `arm26 explore`: the paper's findings depend on numbers it does not print (spec §9): the
//! co-contraction levels u_des and u_des,dec, the inertia and damping the exoskeleton robot
//! adds to the forearm, the start angle of the 30° flexion and its minimum-jerk duration.
//! This module searches them instead of guessing: a parallel sweep over a grid of settings
//! (rayon), then a local refinement around the best ones, each setting running the whole
//! pipeline — equilibria, the open loop of every movement by Bayesian optimisation inside
//! the paper's structure ([`crate::master::paper::structure`]), and every static and dynamic
//! experiment of `reproduce` — scored by the findings of spec §8.1.
//!
//! A setting whose open loops break the structure does not count, whatever its findings:
//! its score is −∞. Otherwise score = (findings that hold above resolution) + ½ · mean
//! margin, each finding's margin in resolutions clipped to [−1, 1]
//! ([`Finding::scaled_margin`]), so the count decides and the margin breaks ties. The
//! reflex gains stay as in the parameters (eq. 5 needs experimental targets).
//!
//! One code path for one process and for a cluster ([`crate::master::calibration::sweep`]):
//! [`grid_plan`] (the grid's settings with stable ids), [`evaluate_item`] on every setting
//! (in one process: [`sweep::run_items`] over all; on a cluster: one shard per job),
//! [`refinement_plan`] from the grid's outcomes, the same again for the refinement, and
//! [`assemble`] (rank, influence). [`explore`] is these steps in memory; `arm26 explore
//! --plan`, `arm26 evaluate` and `arm26 explore --merge` the same steps through files
//! ([`OutcomeRow`]: an outcome, losslessly). Each setting's evaluation is deterministic (a
//! seeded optimiser, its own FMU instances), so neither the split into shards nor the
//! thread schedule changes a bit of the result.

use crate::master::calibration::open_loop_fit::{self, FitBudget, OpenLoopFit};
use crate::master::calibration::sweep::{self, Item, Plan, Real};
use crate::master::cosim::MasterError;
use crate::master::fmu::importer::Fmu;
use crate::master::paper::control_setting::ControlParams;
use crate::master::paper::experiments::{self, Report};
use crate::master::paper::findings::{Class, Finding, Margin};
use crate::master::paper::structure::{self, StructureCheck};
use serde::{Deserialize, Serialize};
use std::sync::Arc;

/// Number of assumptions searched.
pub const N_AXES: usize = 6;

/// The assumptions searched, in [`Setting::values`] order.
pub const AXES: [&str; N_AXES] = [
    "u_des",
    "dec_ratio",
    "robot_inertia",
    "robot_damping",
    "start_deg",
    "duration",
];

/// Units of [`AXES`], for tables and figures.
pub const UNITS: [&str; N_AXES] = ["–", "–", "kg m²", "N m s/rad", "°", "s"];

/// One setting of the unknown assumptions.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Setting {
    /// Co-contraction of the hold phases u_des [–].
    pub u_des: f64,
    /// Braking co-contraction relative to the hold phases', u_des,dec / u_des, in (0, 1)
    /// for the paper's structure [–].
    pub dec_ratio: f64,
    /// Forearm inertia of the exoskeleton robot [kg m²].
    pub robot_inertia: f64,
    /// Elbow damping of the exoskeleton robot [N m s/rad].
    pub robot_damping: f64,
    /// Start elbow angle of the flexion (the end is 30° further) [°].
    pub start_deg: f64,
    /// Minimum-jerk duration [s].
    pub duration: f64,
}

impl Setting {
    /// The values in [`AXES`] order.
    pub fn values(&self) -> [f64; N_AXES] {
        [
            self.u_des,
            self.dec_ratio,
            self.robot_inertia,
            self.robot_damping,
            self.start_deg,
            self.duration,
        ]
    }

    /// The setting of values in [`AXES`] order.
    pub fn from_values(v: [f64; N_AXES]) -> Self {
        Self {
            u_des: v[0],
            dec_ratio: v[1],
            robot_inertia: v[2],
            robot_damping: v[3],
            start_deg: v[4],
            duration: v[5],
        }
    }

    /// u_des,dec of this setting [–].
    pub fn u_des_dec(&self) -> f64 {
        self.dec_ratio * self.u_des
    }

    /// The setting read off parameters (the flexion's values).
    pub fn of(p: &ControlParams) -> Self {
        Self {
            u_des: p.flexion.u_des,
            dec_ratio: p.flexion.u_des_dec / p.flexion.u_des,
            robot_inertia: p.robot_inertia,
            robot_damping: p.robot_damping,
            start_deg: p.flexion.start_deg,
            duration: p.flexion.duration,
        }
    }

    /// `p` with this setting in every movement: the flexions from `start_deg` to
    /// `start_deg` + 30°, the extension back; the other values unchanged.
    pub fn apply(&self, p: &ControlParams) -> ControlParams {
        let mut q = p.clone();
        q.robot_inertia = self.robot_inertia;
        q.robot_damping = self.robot_damping;
        let span = (p.flexion.end_deg - p.flexion.start_deg).abs();
        for (m, flex) in [
            (&mut q.flexion, true),
            (&mut q.flexion_dynamic, true),
            (&mut q.extension_dynamic, false),
        ] {
            m.u_des = self.u_des;
            m.u_des_dec = self.u_des_dec();
            m.duration = self.duration;
            let (a, b) = (self.start_deg, self.start_deg + span);
            (m.start_deg, m.end_deg) = if flex { (a, b) } else { (b, a) };
        }
        q
    }
}

/// The levels of each assumption; the sweep is their full product.
#[derive(Debug, Clone, PartialEq)]
pub struct Grid {
    /// Levels per axis, in [`AXES`] order.
    pub levels: [Vec<f64>; N_AXES],
}

/// Most settings of one `explore` grid: 10 000 settings are about an hour and a half of
/// CPU on two cores; larger sweeps belong on a cluster.
pub const MAX_SETTINGS: usize = 10_000;

/// Most settings of an `explore --plan` grid (a cluster's sweep, 2.3 · 10^7 simulations):
/// the merge holds every row in memory (about 12 KB each).
pub const MAX_PLAN_SETTINGS: usize = 100_000;

impl Grid {
    /// The default sweep: 3 × 4 × 3 × 2 × 2 × 4 = 576 settings, where the paper leaves room:
    /// u_des 0.05–0.2; the braking co-contraction at ¼, ½, ¾ and 0.9 of it (the paper's
    /// "lower level"); the robot's inertia 0–0.15 kg m² and damping 0 or 0.1 N m s/rad
    /// (Bhanpuri's KINARM, numbers unknown); the spec's start angles 60° and 45°;
    /// minimum-jerk durations 0.3–0.6 s (fast movements, as the triphasic EMG pattern
    /// describes). The refinement adds the half-way levels around the best. About 8 minutes
    /// on two cores.
    pub fn standard() -> Self {
        Self {
            levels: [
                vec![0.05, 0.1, 0.2],
                vec![0.25, 0.5, 0.75, 0.9],
                vec![0.0, 0.075, 0.15],
                vec![0.0, 0.1],
                vec![45.0, 60.0],
                vec![0.3, 0.4, 0.5, 0.6],
            ],
        }
    }

    /// A 16-setting look (`arm26 explore --quick`, the calibration benchmark): u_des 0.15,
    /// 0.25; u_des,dec ½ u_des; robot inertia 0 and 0.1 kg m²; no robot damping; 60°;
    /// 0.3 and 0.4 s; and the braking ratio ¼ at 0.25 only through the refinement.
    pub fn quick() -> Self {
        Self {
            levels: [
                vec![0.15, 0.25],
                vec![0.25, 0.5],
                vec![0.0, 0.1],
                vec![0.0],
                vec![60.0],
                vec![0.3, 0.4],
            ],
        }
    }

    /// The standard grid with some axes replaced: `spec` is a space-separated list of
    /// `axis=v1,v2,…` (axes as in [`AXES`]; at most [`MAX_SETTINGS`] settings in all;
    /// dec_ratio in (0, 1)). Errors name the bad item.
    pub fn with_levels(spec: &str) -> Result<Self, String> {
        Self::with_levels_max(spec, MAX_SETTINGS)
    }

    /// [`Grid::with_levels`] with at most `max` settings (a plan for a cluster:
    /// [`MAX_PLAN_SETTINGS`]).
    pub fn with_levels_max(spec: &str, max: usize) -> Result<Self, String> {
        let mut g = Self::standard();
        for item in spec.split_whitespace() {
            let (axis, values) = item
                .split_once('=')
                .ok_or_else(|| format!("--levels {item:?}: expected axis=v1,v2,…"))?;
            let k = AXES.iter().position(|a| *a == axis).ok_or_else(|| {
                format!("--levels {item:?}: unknown axis {axis:?}, one of {AXES:?}")
            })?;
            let v = values
                .split(',')
                .map(|x| {
                    let v = x
                        .trim()
                        .parse::<f64>()
                        .ok()
                        .filter(|v| v.is_finite() && *v >= 0.0)
                        .ok_or_else(|| {
                            format!("--levels {item:?}: {x:?} is not a finite number ≥ 0")
                        })?;
                    if k == 1 && !(v > 0.0 && v < 1.0) {
                        return Err(format!("--levels {item:?}: dec_ratio {v} must be in (0, 1): the paper's braking co-contraction lies below the final one"));
                    }
                    Ok(v)
                })
                .collect::<Result<Vec<f64>, String>>()?;
            g.levels[k] = v;
        }
        let n: u128 = g.levels.iter().map(|l| l.len() as u128).product();
        if n > max as u128 {
            let sizes: Vec<String> = g.levels.iter().map(|l| l.len().to_string()).collect();
            let why = if max > MAX_SETTINGS {
                "a merge holds every setting's row in memory, about 12 KB each"
            } else {
                "each costs an open-loop fit of three movements and 45 simulations, about 0.5 s of CPU; larger sweeps: --plan, on a cluster"
            };
            return Err(format!(
                "--levels {spec:?}: {} = {n} settings, more than {max} ({why})",
                sizes.join(" × ")
            ));
        }
        Ok(g)
    }

    /// Number of settings.
    pub fn len(&self) -> usize {
        self.levels.iter().map(Vec::len).product()
    }

    /// Whether the grid is empty.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Every setting, with its level index on each axis (the last axis varies fastest).
    pub fn settings(&self) -> Vec<([usize; N_AXES], Setting)> {
        let l = &self.levels;
        (0..self.len())
            .map(|mut n| {
                let mut i = [0usize; N_AXES];
                for k in (0..N_AXES).rev() {
                    i[k] = n % l[k].len();
                    n /= l[k].len();
                }
                let v: [f64; N_AXES] = core::array::from_fn(|k| l[k][i[k]]);
                (i, Setting::from_values(v))
            })
            .collect()
    }
}

/// What one setting gave.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The setting.
    pub setting: Setting,
    /// Level index on each axis (None for refinement points off the grid).
    pub index: Option<[usize; N_AXES]>,
    /// Score (see the module documentation); −∞ when the pipeline failed or the structure
    /// is broken.
    pub score: f64,
    /// Findings that hold above resolution.
    pub holds: usize,
    /// The findings.
    pub findings: Vec<Finding>,
    /// The structure checks of its three open loops.
    pub structure: Vec<StructureCheck>,
    /// The fitted open loops: flexion, flexion with the constant torque, extension.
    pub fits: Vec<OpenLoopFit>,
    /// The parameters with the fitted open loops.
    pub params: ControlParams,
    /// Why the pipeline failed, if it did.
    pub error: Option<String>,
    /// Simulations run.
    pub simulations: usize,
}

impl Outcome {
    /// Whether the setting ran and its open loops have the paper's structure: only such
    /// settings count.
    pub fn counts(&self) -> bool {
        self.error.is_none() && structure::all_hold(&self.structure)
    }
}

/// Runs the whole pipeline for one setting. Never fails: a failure is an outcome with the
/// error and score −∞.
pub fn evaluate(
    fmu: &Arc<Fmu>,
    base: &ControlParams,
    setting: Setting,
    index: Option<[usize; N_AXES]>,
    budget: &FitBudget,
) -> Outcome {
    evaluate_keeping(fmu, base, setting, index, budget, false).0
}

/// [`evaluate`], with the report of the 45 runs (their traces) when `keep` is set and the
/// pipeline got that far.
pub fn evaluate_keeping(
    fmu: &Arc<Fmu>,
    base: &ControlParams,
    setting: Setting,
    index: Option<[usize; N_AXES]>,
    budget: &FitBudget,
    keep: bool,
) -> (Outcome, Option<Report>) {
    let mut q = setting.apply(base);
    let mut out = Outcome {
        setting,
        index,
        score: f64::NEG_INFINITY,
        holds: 0,
        findings: Vec::new(),
        structure: Vec::new(),
        fits: Vec::new(),
        params: q.clone(),
        error: None,
        simulations: 0,
    };
    let mut kept = None;
    let result = (|| -> Result<(), MasterError> {
        let fixed = q.clone();
        for m in [
            &mut q.flexion,
            &mut q.flexion_dynamic,
            &mut q.extension_dynamic,
        ] {
            let fit = open_loop_fit::fit_open_loop(fmu, &fixed, m, budget)?;
            out.simulations += fit.simulations.0 + fit.simulations.1;
            m.u_acc = fit.u_acc;
            m.t1 = fit.t1;
            out.fits.push(fit);
        }
        let mut report = experiments::reproduce(fmu, &q, "all", &mut |_| {})?;
        out.simulations += report.runs.len();
        out.findings = std::mem::take(&mut report.findings);
        out.structure = std::mem::take(&mut report.structure);
        if keep {
            kept = Some(report);
        }
        Ok(())
    })();
    out.params = q;
    match result {
        Ok(()) => {
            out.holds = out.findings.iter().filter(|f| f.holds()).count();
            if out.counts() {
                let mean = out.findings.iter().map(Finding::scaled_margin).sum::<f64>()
                    / out.findings.len().max(1) as f64;
                out.score = out.holds as f64 + 0.5 * mean;
            }
        }
        Err(e) => out.error = Some(e.to_string()),
    }
    (out, kept)
}

/// The influence of each axis on the score: the spread (max − min) of the mean score over
/// each of its levels (main effects), failed settings counted at the lowest score seen.
pub fn influence(grid: &Grid, outcomes: &[Outcome]) -> [f64; N_AXES] {
    let floor = outcomes
        .iter()
        .map(|o| o.score)
        .filter(|s| s.is_finite())
        .fold(f64::INFINITY, f64::min);
    core::array::from_fn(|axis| {
        let means: Vec<f64> = (0..grid.levels[axis].len())
            .filter_map(|l| {
                let s: Vec<f64> = outcomes
                    .iter()
                    .filter(|o| o.index.is_some_and(|i| i[axis] == l))
                    .map(|o| if o.score.is_finite() { o.score } else { floor })
                    .collect();
                (!s.is_empty()).then(|| s.iter().sum::<f64>() / s.len() as f64)
            })
            .collect();
        let (lo, hi) = means
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &m| {
                (a.min(m), b.max(m))
            });
        if means.is_empty() {
            0.0
        } else {
            hi - lo
        }
    })
}

/// The best score over the other axes for each pair of levels of axes `a` (rows) and `b`
/// (columns); NaN where every setting failed.
pub fn best_over(grid: &Grid, outcomes: &[Outcome], a: usize, b: usize) -> Vec<Vec<f64>> {
    (0..grid.levels[a].len())
        .map(|i| {
            (0..grid.levels[b].len())
                .map(|j| {
                    outcomes
                        .iter()
                        .filter(|o| o.index.is_some_and(|x| x[a] == i && x[b] == j))
                        .map(|o| o.score)
                        .filter(|s| s.is_finite())
                        .fold(f64::NAN, f64::max)
                })
                .collect()
        })
        .collect()
}

/// Robustness of a grid point: of its neighbours one level away on one axis, how many hold
/// as many findings as it does, and how many there are.
pub fn robustness(outcomes: &[Outcome], best: &Outcome) -> (usize, usize) {
    let Some(bi) = best.index else {
        return (0, 0);
    };
    let near: Vec<&Outcome> = outcomes
        .iter()
        .filter(|o| {
            o.index.is_some_and(|i| {
                let d: Vec<usize> = (0..N_AXES).map(|k| i[k].abs_diff(bi[k])).collect();
                d.iter().sum::<usize>() == 1
            })
        })
        .collect();
    (
        near.iter()
            .filter(|o| o.counts() && o.holds >= best.holds)
            .count(),
        near.len(),
    )
}

/// The findings held by each grid neighbour of `o` (one level away on one axis), most
/// first; empty for a refinement point.
pub fn neighbour_holds(outcomes: &[Outcome], o: &Outcome) -> Vec<usize> {
    let Some(bi) = o.index else {
        return Vec::new();
    };
    let mut v: Vec<usize> = outcomes
        .iter()
        .filter(|x| {
            x.index
                .is_some_and(|i| (0..N_AXES).map(|k| i[k].abs_diff(bi[k])).sum::<usize>() == 1)
        })
        .map(|x| if x.counts() { x.holds } else { 0 })
        .collect();
    v.sort_by(|a, b| b.cmp(a));
    v
}

/// The most robust setting: of the grid settings that count and hold the most findings,
/// the one with the most grid neighbours holding as many (ties: the higher score). The
/// defaults are chosen by this, not by the top score alone, so that they do not sit on a
/// lucky point.
pub fn most_robust(outcomes: &[Outcome]) -> Option<&Outcome> {
    let top = outcomes
        .iter()
        .filter(|o| o.counts() && o.index.is_some())
        .map(|o| o.holds)
        .max()?;
    outcomes
        .iter()
        .filter(|o| o.counts() && o.index.is_some() && o.holds == top)
        .max_by(|a, b| {
            let (ra, rb) = (robustness(outcomes, a).0, robustness(outcomes, b).0);
            ra.cmp(&rb).then(a.score.total_cmp(&b.score))
        })
}

/// Per finding (in report order): its name, and the fractions of the settings that count
/// where it is `holds`, and where it is at least `holds, below resolution`.
pub fn finding_fractions(outcomes: &[Outcome]) -> Vec<(String, f64, f64)> {
    let counted: Vec<&Outcome> = outcomes.iter().filter(|o| o.counts()).collect();
    let Some(first) = counted.first() else {
        return Vec::new();
    };
    let n = counted.len() as f64;
    (0..first.findings.len())
        .map(|k| {
            let class = |o: &&Outcome| o.findings.get(k).map_or(Class::Fails, Finding::class);
            let holds = counted.iter().filter(|o| class(o) == Class::Holds).count();
            let any = counted.iter().filter(|o| class(o) != Class::Fails).count();
            (
                first.findings[k].name.clone(),
                holds as f64 / n,
                any as f64 / n,
            )
        })
        .collect()
}

/// Settings around `s` at half the grid spacing on each axis (two per axis, inside the
/// grid's range).
pub fn neighbours(grid: &Grid, s: &Setting, index: [usize; N_AXES]) -> Vec<Setting> {
    let mut out = Vec::new();
    for axis in 0..N_AXES {
        let l = &grid.levels[axis];
        let here = l[index[axis]];
        for next in [index[axis].checked_sub(1), Some(index[axis] + 1)] {
            if let Some(&other) = next.and_then(|k| l.get(k)) {
                let mut v = s.values();
                v[axis] = 0.5 * (here + other);
                out.push(Setting::from_values(v));
            }
        }
    }
    out
}

/// The sweep and its refinement, best first.
#[derive(Debug, Clone)]
pub struct Exploration {
    /// The grid swept.
    pub grid: Grid,
    /// Every outcome (grid and refinement), sorted by score, best first.
    pub ranked: Vec<Outcome>,
    /// Influence of each axis ([`influence`]).
    pub influence: [f64; N_AXES],
    /// Settings swept on the grid and in the refinement.
    pub counts: (usize, usize),
}

/// Plan kind of a grid.
pub const GRID_KIND: &str = "explore-grid";
/// Plan kind of a refinement.
pub const REFINE_KIND: &str = "explore-refine";

/// What generates an `explore` plan: the grid, the fit's budget, the refinement.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepOptions {
    /// The grid's levels, in [`AXES`] order.
    pub levels: [Vec<f64>; N_AXES],
    /// Simulations of each open-loop Bayesian optimisation.
    pub bayes_evals: usize,
    /// Simulations of each polishing pattern search.
    pub polish: usize,
    /// The optimiser's seed.
    pub seed: u64,
    /// Communication step of the fits [s] (None: the parameters' dt).
    pub fit_dt: Option<f64>,
    /// Best grid settings refined around.
    pub refine: usize,
}

impl SweepOptions {
    /// The options of a sweep of `grid` with `budget`, refining around `refine` settings.
    pub fn new(grid: &Grid, budget: &FitBudget, refine: usize) -> Self {
        Self {
            levels: grid.levels.clone(),
            bayes_evals: budget.bayes,
            polish: budget.polish,
            seed: budget.seed,
            fit_dt: budget.grid,
            refine,
        }
    }

    /// The grid.
    pub fn grid(&self) -> Grid {
        Grid {
            levels: self.levels.clone(),
        }
    }

    /// The fit's budget.
    pub fn budget(&self) -> FitBudget {
        FitBudget {
            bayes: self.bayes_evals,
            polish: self.polish,
            seed: self.seed,
            grid: self.fit_dt,
        }
    }
}

/// One setting of an `explore` plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SettingItem {
    /// Stable id (grid: 0, 1, …; refinement: from the grid's count on).
    pub id: u64,
    /// The setting's values in [`AXES`] order.
    pub values: [f64; N_AXES],
    /// Level index on each axis (None for a refinement setting).
    pub index: Option<[usize; N_AXES]>,
}

impl Item for SettingItem {
    fn id(&self) -> u64 {
        self.id
    }
}

/// An `explore` plan (grid or refinement).
pub type ExplorePlan = Plan<SweepOptions, SettingItem>;

/// The grid's plan: every setting of the grid, ids in [`Grid::settings`] order. Refuses an
/// empty grid.
pub fn grid_plan(options: &SweepOptions, control_hash: &str) -> Result<ExplorePlan, String> {
    let grid = options.grid();
    if grid.is_empty() {
        return Err("explore: the grid has no setting".into());
    }
    let items = grid
        .settings()
        .into_iter()
        .enumerate()
        .map(|(k, (i, s))| SettingItem {
            id: k as u64,
            values: s.values(),
            index: Some(i),
        })
        .collect();
    Plan::new(GRID_KIND, options.clone(), control_hash, None, 0, items)
}

/// The refinement's plan from the grid's outcomes (in the grid plan's order): the settings
/// half-way to the neighbouring levels around the `refine` best grid points, each once and
/// none on the grid; ids from the grid's count on.
pub fn refinement_plan(grid: &ExplorePlan, outcomes: &[Outcome]) -> Result<ExplorePlan, String> {
    let options = &grid.header.options;
    let g = options.grid();
    let mut order: Vec<usize> = (0..outcomes.len()).collect();
    order.sort_by(|&a, &b| outcomes[b].score.total_cmp(&outcomes[a].score));
    let seeds: Vec<(Setting, [usize; N_AXES])> = order
        .iter()
        .take(options.refine)
        .filter_map(|&k| outcomes[k].index.map(|i| (outcomes[k].setting, i)))
        .collect();
    // neighbours of different seeds can coincide, or fall on the grid: each runs once
    let mut extra: Vec<Setting> = Vec::new();
    for s in seeds.iter().flat_map(|(s, i)| neighbours(&g, s, *i)) {
        let known = |o: &Setting| o.values() == s.values();
        if !extra.iter().any(known) && !outcomes.iter().any(|o| known(&o.setting)) {
            extra.push(s);
        }
    }
    let first = grid.header.count;
    let items = extra
        .iter()
        .enumerate()
        .map(|(k, s)| SettingItem {
            id: first + k as u64,
            values: s.values(),
            index: None,
        })
        .collect();
    Plan::new(
        REFINE_KIND,
        options.clone(),
        &grid.header.control_hash,
        Some(grid.header.hash.clone()),
        first,
        items,
    )
}

/// Runs the whole pipeline for one setting of a plan ([`evaluate_keeping`]).
pub fn evaluate_item(
    fmu: &Arc<Fmu>,
    base: &ControlParams,
    item: &SettingItem,
    budget: &FitBudget,
    keep: bool,
) -> (Outcome, Option<Report>) {
    evaluate_keeping(
        fmu,
        base,
        Setting::from_values(item.values),
        item.index,
        budget,
        keep,
    )
}

/// The grid's and the refinement's outcomes (each in its plan's order), ranked best first
/// (a stable sort: ties keep the plan order), with the influence of each axis on the grid.
pub fn assemble(grid: &Grid, grid_outcomes: Vec<Outcome>, refined: Vec<Outcome>) -> Exploration {
    let influence = influence(grid, &grid_outcomes);
    let counts = (grid_outcomes.len(), refined.len());
    let mut outcomes = grid_outcomes;
    outcomes.extend(refined);
    outcomes.sort_by(|a, b| b.score.total_cmp(&a.score));
    Exploration {
        grid: grid.clone(),
        ranked: outcomes,
        influence,
        counts,
    }
}

/// Sweeps `grid` in parallel, then refines around the `refine` best grid points;
/// `progress` is called after every setting with (done, total). The plan, every setting
/// of it, the merge: what `arm26 explore --plan`, `arm26 evaluate` and `arm26 explore
/// --merge` do through files.
pub fn explore(
    fmu: &Arc<Fmu>,
    base: &ControlParams,
    grid: &Grid,
    budget: &FitBudget,
    refine: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Exploration, MasterError> {
    base.check().map_err(MasterError::Config)?;
    let options = SweepOptions::new(grid, budget, refine);
    let hash = sweep::hash_of(base).map_err(MasterError::Config)?;
    let plan = grid_plan(&options, &hash).map_err(MasterError::Config)?;
    let run = |plan: &ExplorePlan| -> Vec<Outcome> {
        let done = std::sync::atomic::AtomicUsize::new(0);
        let total = plan.items.len();
        sweep::run_items(
            &plan.items,
            &|it: &SettingItem| evaluate_item(fmu, base, it, budget, false).0,
            &|_, _| {
                let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
                progress(n, total);
            },
        )
    };
    let on_grid = run(&plan);
    let refinement = refinement_plan(&plan, &on_grid).map_err(MasterError::Config)?;
    let refined = run(&refinement);
    Ok(assemble(grid, on_grid, refined))
}

/// An [`Outcome`] as a shard stores it: every field, floats losslessly ([`Real`]).
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OutcomeRow {
    /// The setting's id.
    pub id: u64,
    /// The setting's values in [`AXES`] order.
    pub values: [Real; N_AXES],
    /// Level index on each axis.
    pub index: Option<[usize; N_AXES]>,
    /// Score.
    pub score: Real,
    /// Findings that hold above resolution.
    pub holds: usize,
    /// The findings.
    pub findings: Vec<FindingRow>,
    /// The structure checks.
    pub structure: Vec<CheckRow>,
    /// The fitted open loops.
    pub fits: Vec<FitRow>,
    /// The parameters with the fitted open loops.
    pub params: ControlParams,
    /// Why the pipeline failed, if it did.
    pub error: Option<String>,
    /// Simulations run.
    pub simulations: usize,
}

/// A [`Finding`] in a row; `class` is checked against the margins on decoding.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FindingRow {
    /// What the paper reports.
    pub name: String,
    /// Its class as the shard computed it.
    pub class: String,
    /// The numbers behind the verdict.
    pub detail: String,
    /// Its margins.
    pub margins: Vec<MarginRow>,
    /// Its condition.
    pub condition: Option<(bool, String)>,
}

/// A [`Margin`] in a row.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MarginRow {
    /// What is measured.
    pub quantity: String,
    /// The margin.
    pub value: Real,
    /// Its unit.
    pub unit: String,
    /// Its resolution.
    pub resolution: Real,
}

/// A [`StructureCheck`] in a row.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CheckRow {
    /// The movement.
    pub movement: String,
    /// What is required.
    pub requirement: String,
    /// Whether it is met.
    pub holds: bool,
    /// The numbers behind the verdict.
    pub detail: String,
}

/// An [`OpenLoopFit`] in a row.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FitRow {
    /// u_acc.
    pub u_acc: Real,
    /// t1 [s].
    pub t1: Real,
    /// RMS to minimum jerk [rad].
    pub rms: Real,
    /// RMS after the Bayesian optimisation alone [rad].
    pub rms_bayes: Real,
    /// Simulations (optimisation, polish).
    pub simulations: (usize, usize),
    /// Why it stopped.
    pub stop: String,
}

impl sweep::Row for OutcomeRow {
    fn id(&self) -> u64 {
        self.id
    }
}

impl OutcomeRow {
    /// The row of `o`, the outcome of setting `id`.
    pub fn of(id: u64, o: &Outcome) -> Self {
        Self {
            id,
            values: sweep::reals(o.setting.values()),
            index: o.index,
            score: Real(o.score),
            holds: o.holds,
            findings: o
                .findings
                .iter()
                .map(|f| FindingRow {
                    name: f.name.clone(),
                    class: f.class().to_string(),
                    detail: f.detail.clone(),
                    margins: f
                        .margins
                        .iter()
                        .map(|m| MarginRow {
                            quantity: m.quantity.clone(),
                            value: Real(m.value),
                            unit: m.unit.to_owned(),
                            resolution: Real(m.resolution),
                        })
                        .collect(),
                    condition: f.condition.clone(),
                })
                .collect(),
            structure: o
                .structure
                .iter()
                .map(|c| CheckRow {
                    movement: c.movement.clone(),
                    requirement: c.requirement.to_owned(),
                    holds: c.holds,
                    detail: c.detail.clone(),
                })
                .collect(),
            fits: o
                .fits
                .iter()
                .map(|f| FitRow {
                    u_acc: Real(f.u_acc),
                    t1: Real(f.t1),
                    rms: Real(f.rms),
                    rms_bayes: Real(f.rms_bayes),
                    simulations: f.simulations,
                    stop: f.stop.clone(),
                })
                .collect(),
            params: o.params.clone(),
            error: o.error.clone(),
            simulations: o.simulations,
        }
    }

    /// The outcome again; refuses a row whose classes do not follow from its margins (a
    /// shard of another version of the findings).
    pub fn outcome(&self) -> Result<Outcome, String> {
        let mut findings = Vec::with_capacity(self.findings.len());
        for f in &self.findings {
            let margins = f
                .margins
                .iter()
                .map(|m| {
                    Ok(Margin {
                        quantity: m.quantity.clone(),
                        value: m.value.0,
                        unit: sweep::intern(&m.unit)?,
                        resolution: m.resolution.0,
                    })
                })
                .collect::<Result<Vec<_>, String>>()?;
            let finding = Finding {
                name: f.name.clone(),
                detail: f.detail.clone(),
                margins,
                condition: f.condition.clone(),
            };
            if finding.class().to_string() != f.class {
                return Err(format!(
                    "setting {}: finding {:?} is classed {:?}, its margins give {:?}",
                    self.id,
                    f.name,
                    f.class,
                    finding.class().to_string()
                ));
            }
            findings.push(finding);
        }
        let structure = self
            .structure
            .iter()
            .map(|c| {
                Ok(StructureCheck {
                    movement: c.movement.clone(),
                    requirement: sweep::intern(&c.requirement)?,
                    holds: c.holds,
                    detail: c.detail.clone(),
                })
            })
            .collect::<Result<Vec<_>, String>>()?;
        Ok(Outcome {
            setting: Setting::from_values(sweep::floats(self.values)),
            index: self.index,
            score: self.score.0,
            holds: self.holds,
            findings,
            structure,
            fits: self
                .fits
                .iter()
                .map(|f| OpenLoopFit {
                    u_acc: f.u_acc.0,
                    t1: f.t1.0,
                    rms: f.rms.0,
                    rms_bayes: f.rms_bayes.0,
                    simulations: f.simulations,
                    stop: f.stop.clone(),
                })
                .collect(),
            params: self.params.clone(),
            error: self.error.clone(),
            simulations: self.simulations,
        })
    }
}

/// The outcomes of `plan`'s settings from its rows (in plan order): each row's setting
/// must be the plan's.
pub fn outcomes_of(plan: &ExplorePlan, rows: &[OutcomeRow]) -> Result<Vec<Outcome>, String> {
    plan.items
        .iter()
        .zip(rows)
        .map(|(it, r)| {
            let o = r.outcome()?;
            if o.setting.values().map(f64::to_bits) != it.values.map(f64::to_bits)
                || o.index != it.index
            {
                return Err(format!(
                    "setting {}: the row's setting {:?} is not the plan's {:?}",
                    it.id,
                    o.setting.values(),
                    it.values
                ));
            }
            Ok(o)
        })
        .collect()
}

/// The ranked table as CSV: rank, the assumptions, score, whether the structure holds,
/// findings held, the fitted open loop of the flexion, and each finding's class and margin
/// in resolutions.
pub fn ranked_csv(x: &Exploration) -> String {
    let mut s = String::from("rank");
    for a in AXES {
        s.push(',');
        s.push_str(a);
    }
    s.push_str(
        ",score,structure,holds,of,flexion_u_acc,flexion_t1,flexion_rms_deg,simulations,error",
    );
    let names: Vec<String> = x
        .ranked
        .iter()
        .find(|o| !o.findings.is_empty())
        .map(|o| o.findings.iter().map(|f| f.name.clone()).collect())
        .unwrap_or_default();
    for k in 0..names.len() {
        s.push_str(&format!(",class_{0},margin_{0}", k + 1));
    }
    s.push('\n');
    for (r, o) in x.ranked.iter().enumerate() {
        s.push_str(&format!("{}", r + 1));
        for v in o.setting.values() {
            s.push_str(&format!(",{v}"));
        }
        let f = o.fits.first();
        let why = match (&o.error, structure::failures(&o.structure)) {
            (Some(e), _) => e.clone(),
            (None, f) if !f.is_empty() => format!("structure: {}", f.join("; ")),
            _ => String::new(),
        };
        s.push_str(&format!(
            ",{},{},{},{},{},{},{},{},\"{}\"",
            o.score,
            if o.counts() { "holds" } else { "broken" },
            o.holds,
            o.findings.len(),
            f.map_or(f64::NAN, |f| f.u_acc),
            f.map_or(f64::NAN, |f| f.t1),
            f.map_or(f64::NAN, |f| f.rms.to_degrees()),
            o.simulations,
            why.replace('"', "'")
        ));
        for k in 0..names.len() {
            match o.findings.get(k) {
                Some(f) => s.push_str(&format!(",{},{}", f.class(), f.scaled_margin())),
                None => s.push_str(",,NaN"),
            }
        }
        s.push('\n');
    }
    s
}

/// The two most influential axes, most influential first.
pub fn top_axes(influence: &[f64; N_AXES]) -> (usize, usize) {
    let mut order: [usize; N_AXES] = core::array::from_fn(|k| k);
    order.sort_by(|&a, &b| influence[b].total_cmp(&influence[a]));
    (order[0], order[1])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_standard_grid_has_576_settings_each_once() {
        let g = Grid::standard();
        assert_eq!(g.len(), 576);
        let s = g.settings();
        assert_eq!(s.len(), 576);
        assert!(s.iter().all(|(i, x)| x
            .values()
            .iter()
            .enumerate()
            .all(|(k, v)| *v == g.levels[k][i[k]])));
        // every braking ratio below 1: the paper's structure
        assert!(s
            .iter()
            .all(|(_, x)| x.dec_ratio > 0.0 && x.dec_ratio < 1.0));
        let mut idx: Vec<[usize; N_AXES]> = s.iter().map(|(i, _)| *i).collect();
        idx.sort();
        idx.dedup();
        assert_eq!(idx.len(), 576);
    }

    #[test]
    fn levels_replace_axes_and_bad_items_are_named() {
        let g = Grid::with_levels("u_des=0.1,0.2 duration=0.5").expect("levels");
        assert_eq!(g.levels[0], vec![0.1, 0.2]);
        assert_eq!(g.levels[5], vec![0.5]);
        assert_eq!(g.levels[2], Grid::standard().levels[2]);
        assert!(Grid::with_levels("u_dse=0.1")
            .unwrap_err()
            .contains("unknown axis \"u_dse\""));
        assert!(Grid::with_levels("u_des=0.1,x")
            .unwrap_err()
            .contains("\"x\" is not"));
        assert!(Grid::with_levels("u_des")
            .unwrap_err()
            .contains("expected axis="));
        assert!(Grid::with_levels("dec_ratio=0.5,1")
            .unwrap_err()
            .contains("dec_ratio 1 must be in (0, 1)"));
    }

    fn synthetic(k: usize, score: f64) -> Outcome {
        let p = ControlParams::builtin().expect("params");
        let g = Grid::quick();
        let (i, s) = g.settings()[k];
        let margin = |v: f64| Margin::new("Δd along ↑", v, "°", 0.5);
        Outcome {
            setting: s,
            index: Some(i),
            score,
            holds: 1,
            findings: vec![
                Finding::new(
                    "a",
                    "detail \"quoted\", ok",
                    vec![margin(0.1 * k as f64 + 0.7)],
                ),
                Finding::new("b", "", vec![margin(f64::NAN), margin(-0.0)])
                    .with_condition(false, "movement not reversed"),
            ],
            structure: structure::check(
                "flexion",
                &crate::control::Triphasic {
                    u0: [0.1; 6],
                    u_acc: 0.2,
                    u_min: 0.005,
                    t1: 0.2,
                    t2: 0.7,
                    u_dec: [0.05; 6],
                    u_final: [0.1; 6],
                    agonists: [true, false, true, false, false, false],
                    involved: [true; 6],
                },
                0.1,
                0.05,
            ),
            fits: vec![OpenLoopFit {
                u_acc: 1.0 / 3.0 + k as f64,
                t1: 0.2,
                rms: f64::INFINITY,
                rms_bayes: 1e-300,
                simulations: (30, 12),
                stop: "budget".into(),
            }],
            params: s.apply(&p),
            error: (k == 3).then(|| "a \"failure\"".to_owned()),
            simulations: 200 + k,
        }
    }

    #[test]
    fn rows_carry_outcomes_losslessly_and_the_merge_ranks_as_one_process() {
        let g = Grid::quick();
        let scores = [1.5, f64::NEG_INFINITY, 1.5, 2.25, 0.1 + 0.2, 1.5];
        let outcomes: Vec<Outcome> = scores
            .iter()
            .enumerate()
            .map(|(k, &sc)| synthetic(k, sc))
            .collect();
        let x = assemble(&g, outcomes.clone(), Vec::new());
        let back: Vec<Outcome> = outcomes
            .iter()
            .enumerate()
            .map(|(k, o)| {
                let text = sweep::encode_checked(&OutcomeRow::of(k as u64, o)).expect("encode");
                let row: OutcomeRow = serde_json::from_str(&text).expect("decode");
                row.outcome().expect("outcome")
            })
            .collect();
        let y = assemble(&g, back.clone(), Vec::new());
        assert_eq!(ranked_csv(&x), ranked_csv(&y));
        for (a, b) in outcomes.iter().zip(&back) {
            assert_eq!(format!("{a:?}"), format!("{b:?}"));
            assert_eq!(a.fits[0].u_acc.to_bits(), b.fits[0].u_acc.to_bits());
            assert_eq!(a.structure[0].requirement, b.structure[0].requirement);
        }
        // ties keep the plan order (a stable sort), as the one-process run does
        let order: Vec<f64> = y.ranked.iter().map(|o| o.fits[0].u_acc).collect();
        assert_eq!(
            order[..4],
            [3.0 + 1.0 / 3.0, 1.0 / 3.0, 2.0 + 1.0 / 3.0, 5.0 + 1.0 / 3.0]
        );
        // a row whose class does not follow from its margins is refused
        let mut row = OutcomeRow::of(0, &outcomes[0]);
        row.findings[0].class = "fails".into();
        assert!(row.outcome().unwrap_err().contains("is classed \"fails\""));
    }

    #[test]
    fn the_grid_plan_is_stable_and_the_refinement_follows_from_the_outcomes() {
        let g = Grid::quick();
        let budget = FitBudget {
            bayes: 30,
            polish: 10,
            grid: Some(0.01),
            ..FitBudget::default()
        };
        let o = SweepOptions::new(&g, &budget, 2);
        let plan = grid_plan(&o, "abc").expect("plan");
        assert_eq!(plan.items.len(), 16);
        assert_eq!(plan.header.options.budget(), budget);
        assert_eq!(
            grid_plan(&o, "abc").expect("again").header.hash,
            plan.header.hash
        );
        assert_ne!(
            grid_plan(&o, "abd").expect("other").header.hash,
            plan.header.hash
        );
        let outcomes: Vec<Outcome> = (0..16).map(|k| synthetic(k, k as f64)).collect();
        let r = refinement_plan(&plan, &outcomes).expect("refinement");
        assert_eq!(r.header.first_id, 16);
        assert_eq!(r.header.parent.as_deref(), Some(plan.header.hash.as_str()));
        assert!(!r.items.is_empty() && r.items.iter().all(|i| i.index.is_none()));
        // around the two best (15 and 14): each neighbour once, none on the grid
        let mut v: Vec<[u64; N_AXES]> =
            r.items.iter().map(|i| i.values.map(f64::to_bits)).collect();
        v.sort();
        v.dedup();
        assert_eq!(v.len(), r.items.len());
        let empty = grid_plan(
            &SweepOptions {
                refine: 0,
                ..o.clone()
            },
            "abc",
        )
        .expect("plan");
        assert!(refinement_plan(&empty, &outcomes)
            .expect("none")
            .items
            .is_empty());
        let none = SweepOptions {
            levels: core::array::from_fn(|_| Vec::new()),
            ..o
        };
        assert!(grid_plan(&none, "abc").unwrap_err().contains("no setting"));
    }

    #[test]
    fn neighbours_lie_halfway_to_the_next_levels() {
        let g = Grid::standard();
        let (i, s) = g.settings()[0];
        let n = neighbours(&g, &s, i);
        // at the lowest corner only the upward neighbours exist: one per axis
        assert_eq!(n.len(), N_AXES);
        assert!((n[0].u_des - 0.075).abs() < 1e-12);
        assert!((n[1].dec_ratio - 0.375).abs() < 1e-12);
        assert!((n[1].u_des_dec() - 0.375 * s.u_des).abs() < 1e-12);
    }
}
