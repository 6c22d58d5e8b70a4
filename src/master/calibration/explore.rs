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

use crate::master::calibration::open_loop_fit::{self, FitBudget, OpenLoopFit};
use crate::master::cosim::MasterError;
use crate::master::fmu::importer::Fmu;
use crate::master::paper::control_setting::ControlParams;
use crate::master::paper::experiments;
use crate::master::paper::findings::{Class, Finding};
use crate::master::paper::structure::{self, StructureCheck};
use rayon::prelude::*;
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

    fn from_values(v: [f64; N_AXES]) -> Self {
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
        if n > MAX_SETTINGS as u128 {
            let sizes: Vec<String> = g.levels.iter().map(|l| l.len().to_string()).collect();
            return Err(format!(
                "--levels {spec:?}: {} = {n} settings, more than {MAX_SETTINGS} (each costs an open-loop fit of three movements and 45 simulations, about 0.5 s of CPU)",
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
        let report = experiments::reproduce(fmu, &q, "all", &mut |_| {})?;
        out.simulations += report.runs.len();
        out.findings = report.findings;
        out.structure = report.structure;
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
    out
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

/// Sweeps `grid` in parallel, then refines around the `refine` best grid points;
/// `progress` is called after every setting with (done, total).
pub fn explore(
    fmu: &Arc<Fmu>,
    base: &ControlParams,
    grid: &Grid,
    budget: &FitBudget,
    refine: usize,
    progress: &(dyn Fn(usize, usize) + Sync),
) -> Result<Exploration, MasterError> {
    base.check().map_err(MasterError::Config)?;
    if grid.is_empty() {
        return Err(MasterError::Config(
            "explore: the grid has no setting".into(),
        ));
    }
    let done = std::sync::atomic::AtomicUsize::new(0);
    let total = grid.len();
    let tick = |t: usize| {
        let n = done.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1;
        progress(n, t);
    };
    let mut outcomes: Vec<Outcome> = grid
        .settings()
        .into_par_iter()
        .map(|(i, s)| {
            let o = evaluate(fmu, base, s, Some(i), budget);
            tick(total);
            o
        })
        .collect();
    let influence = influence(grid, &outcomes);
    let mut order: Vec<usize> = (0..outcomes.len()).collect();
    order.sort_by(|&a, &b| outcomes[b].score.total_cmp(&outcomes[a].score));
    let seeds: Vec<(Setting, [usize; N_AXES])> = order
        .iter()
        .take(refine)
        .filter_map(|&k| outcomes[k].index.map(|i| (outcomes[k].setting, i)))
        .collect();
    // neighbours of different seeds can coincide, or fall on the grid: each runs once
    let mut extra: Vec<Setting> = Vec::new();
    for s in seeds.iter().flat_map(|(s, i)| neighbours(grid, s, *i)) {
        let known = |o: &Setting| o.values() == s.values();
        if !extra.iter().any(known) && !outcomes.iter().any(|o| known(&o.setting)) {
            extra.push(s);
        }
    }
    done.store(0, std::sync::atomic::Ordering::Relaxed);
    let n_extra = extra.len();
    let refined: Vec<Outcome> = extra
        .into_par_iter()
        .map(|s| {
            let o = evaluate(fmu, base, s, None, budget);
            tick(n_extra);
            o
        })
        .collect();
    outcomes.extend(refined);
    outcomes.sort_by(|a, b| b.score.total_cmp(&a.score));
    Ok(Exploration {
        grid: grid.clone(),
        ranked: outcomes,
        influence,
        counts: (total, n_extra),
    })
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
