//! Bayesian optimisation with a Gaussian-process surrogate and expected improvement, after
//! Brochu, Cora & de Freitas (2010), "A tutorial on Bayesian optimization of expensive
//! cost functions, with application to active user modeling and hierarchical reinforcement
//! learning" (arXiv:1012.2599), §2; EI as Jones, Schonlau & Welch (1998).
//!
//! Design (all deterministic given [`BayesOptions::seed`]):
//! - Inputs scaled to the unit box. Initial design: the caller's start points
//!   ([`BayesOptions::start`]) first, then a maximin Latin hypercube of
//!   [`BayesOptions::initial`] points (0: `2d + 2`, clamped to 4 … 10).
//! - Outputs: failed points (non-finite values) get the worst finite value seen so far in
//!   the model (the history keeps the value returned); points evaluated before any finite
//!   value are left out of the model until one exists. With
//!   [`BayesOptions::log_transform`] the model is of `ln(f − c)`, `c = 0` when every value
//!   is positive, else `c = min f − 1e-9·(range of f)` (costs spanning decades, a narrow
//!   valley). The modelled values are standardised (zero mean, unit variance).
//! - Surrogate: [`super::gp`], Matérn-5/2 ARD, σf² profiled, length scales and noise ratio
//!   by maximum marginal likelihood (quasi-Newton on the analytic gradient, in log space),
//!   refitted after every evaluation: the full multi-start search ([`super::gp::fit_ml`])
//!   on the first model and every [`HyperSearch::full_every`]-th iteration (default 8),
//!   in between a local search from the previous iteration's optimum
//!   ([`super::gp::refit_ml`]; one point more moves the optimum little).
//! - Acquisition: expected improvement over the best value seen with margin
//!   [`BayesOptions::xi`] (Brochu's ξ, 0.01 by default), both ξ and EI in units of the
//!   modelled quantity: of `f`, or of `ln f` with the log transform, where ξ = 0.01 asks
//!   for a 1 % improvement (ξ in units of the data's standard deviation, as first tried,
//!   asks for far too much on a cost like Branin's and stops the search short). Closed
//!   form, stable in the far tail ([`expected_improvement`]). It is
//!   maximised over [`BayesOptions::candidates`] points (default 250), half from a
//!   randomly shifted low-discrepancy sequence over the box, half Gaussian perturbations
//!   (scales log-uniform in 0.001 … 0.2 of the box) around the three best points,
//!   predicted in batches; the [`BayesOptions::refine`] best distinct candidates are then
//!   refined by quasi-Newton on `ln EI` (on the posterior mean for the greedy step) with
//!   the analytic gradient, at most [`BayesOptions::refine_evals`] evaluations each.
//!   `ln EI` rather than EI: EI's tails are flat to the last digits, where the logarithm
//!   is smooth and well scaled.
//! - Duplicates: a candidate closer than [`BayesOptions::min_distance`] (unit-box
//!   Euclidean) to an evaluated point is discarded, a start point too close to an earlier
//!   one is skipped; if every candidate is discarded the most isolated of a few hundred
//!   random points is taken. Ill-conditioning: the Cholesky jitter of [`super::gp`].
//! - Exploitation: every [`BayesOptions::exploit_every`]-th iteration (default 5) the
//!   minimiser of the posterior mean is evaluated instead (same candidate search; skipped
//!   for EI when it lies within 1e-4 of an evaluated point). Pure EI locates the basin but
//!   polishes slowly; measured on Branin (40 evaluations), the tracking-like cost of the
//!   tests (60) and Rosenbrock + 1e-4 (80), seeds 1–4: final error 2e-4 … 8e-4, 9e-6 …
//!   1.4e-5 (relative) and 1e-4 … 2e-4 with pure EI; 5e-7 … 1e-5, 1e-7 … 4e-6 and
//!   1e-5 … 2e-4 with every fifth step greedy.
//! - The log transform is an option, not the default: on those three smooth costs the
//!   model of `ln f` is worse than the model of `f` (Branin 1e-5 … 2e-2, tracking 9e-5 …
//!   3e-2, Rosenbrock 5e-5 … 0.1, same budgets): `ln` turns a smooth bowl with a small
//!   minimum into a sharp crease that the stationary kernel fits only with short length
//!   scales. It may still help a cost whose failures or blow-ups give huge values.
//! - Stop: after [`BayesOptions::max_evals`] evaluations, or when the largest EI stayed
//!   below [`BayesOptions::ei_tol`] (units of the modelled quantity) for
//!   [`BayesOptions::ei_patience`] consecutive iterations (the point is still evaluated
//!   while the patience lasts).
//! - Errors: bad bounds/options/start points before any evaluation, a callback error at
//!   once (see [`super::OptimError`]).
//!
//! Cost per iteration (the optimiser's own time; it runs thousands of times in
//! `arm26 explore`, 30–60 evaluations of ~10 ms simulations each). `cargo bench --bench
//! optim` measures it on the tracking-like cost as `fit_open_loop` calls it (a start point
//! and 8 initial points, seeds 1–10, wall and thread CPU time outside the callback). On
//! this 2-core machine, shared, the defaults were measured at 0.90–0.94 ms per iteration
//! (CPU 0.59–0.73 ms), 0.032–0.034 s per fit of 45 evaluations, and 1.3–1.6 ms (CPU
//! 1.04–1.14 ms), 0.067–0.081 s per fit of 60 (two runs; wall time per iteration at
//! n = 44: 1.7 ms, at n = 59: 2.7–3.6 ms).
//!
//! The earlier settings (the multi-start pattern search of the likelihood at every
//! iteration, 2000 candidates, 4 refinements by pattern search of up to 100 evaluations)
//! were measured at 6.7–8.3 ms per iteration (CPU 5.5–6.4 ms), 0.24–0.30 s per fit of 45
//! evaluations, and 10.3–13.0 ms (CPU 8.6–9.8 ms), 0.52–0.66 s per fit of 60; the
//! `nalgebra` version before them at 11.0 ms CPU per iteration, 0.40 s and 0.79 s per fit.
//! That time went into the pattern search of the likelihood (4 starts, some 450 likelihood
//! evaluations), then into the EI of 2000 candidates (the far-tail Mills ratio alone, a
//! chain of 120 divisions per candidate, took a third of the time once the likelihood was
//! fast: now forward recurrences, [`expected_improvement`]) and the refinements. What each
//! change bought (same machine):
//!
//! | change (cumulative; CPU per iteration, 45 evaluations, seeds 1–5)            |         |
//! |------------------------------------------------------------------------------|---------|
//! | the `nalgebra` version                                                       | 11.0 ms |
//! | flat storage, hand-written Cholesky, no allocation in the likelihood         | 10.0 ms |
//! | quasi-Newton likelihood search; local, full only every 8 iterations          | 5.4 ms  |
//! | the Mills ratio by forward recurrences                                       | 4.2 ms  |
//! | branch-free `exp`, points by coordinate, candidates predicted in batches     | 2.1 ms  |
//! | 500 candidates, refinement by quasi-Newton on `ln EI` (30 evaluations)       | 0.80 ms |
//! | 250 candidates                                                               | 0.73 ms |
//!
//! What is left: about half in the likelihood searches (the full one, some 75 gradient
//! evaluations every 8 iterations, costs more than the 7 local ones of about 7 in
//! between), a sixth each in the candidates and in the refinements.
//!
//! Accuracy: `cargo bench --bench optim` also runs the four test problems over seeds 1–24
//! (`ARM26_BENCH_OPTIM_SEEDS` for another number; error of the best value, relative for
//! the tracking cost; evaluations until within the tests' tolerance; seeds that never got
//! there). The defaults against the earlier settings (same seeds):
//!
//! | problem (budget, tolerance)   | settings | error: median, geometric mean, largest | evaluations: median, largest (never) |
//! |-------------------------------|----------|----------------------------------------|--------------------------------------|
//! | Branin (40, 0.01)             | earlier  | 9.1e-6, 8.6e-6, 2.3e-4                 | 26, 30                               |
//! |                               | default  | 1.9e-5, 1.3e-5, 1.6e-4                 | 24, 31                               |
//! | tracking (60, 1e-4 relative)  | earlier  | 9.5e-7, 1.1e-6, 1.1e-5                 | 36, 41                               |
//! |                               | default  | 1.6e-6, 1.3e-6, 7.2e-6                 | 36, 46                               |
//! | tracking, log (60, 5e-2)      | earlier  | 2.0e-2, 1.1e-2, 2.1e-1                 | 41, 57 (4)                           |
//! |                               | default  | 3.5e-3, 1.9e-3, 5.7e-2                 | 41, 58 (1)                           |
//! | Rosenbrock + 1e-4 (80, 1e-3)  | earlier  | 4.6e-5, 4.5e-5, 1.3e-3                 | 51, 66 (1)                           |
//! |                               | default  | 4.5e-5, 3.3e-5, 3.6e-4                 | 51, 75                               |
//!
//! The `nalgebra` version gave the same as the earlier settings within the seeds' noise
//! (it differs in rounding only): medians within a factor 1.5, geometric means within
//! 15 %, as many seeds failing. Differences of this size change with the seeds drawn (on
//! Branin and the tracking cost over 60 seeds: geometric mean error 8.7e-6 vs 1.0e-5 and
//! 1.3e-6 vs 1.6e-6, evaluations to tolerance median 26 vs 25 and 31 vs 31). Candidates
//! 250, 500 and 2000, 2 to 8 refined, and the full search every 4 or 16 iterations instead
//! of 8 measured alike within that noise; the full search every iteration was no better.

use super::gp::{fit_ml, quasi_newton, refit_ml, Gp, GpHyper, HyperSearch};
use super::rng::{distance2, latin_hypercube, RSequence, SplitMix64};
use super::{best_finite, from_unit, to_unit, validate_bounds, validate_point};
use super::{OptimError, OptimResult};

/// Options of [`bayes_minimize`].
#[derive(Clone, Debug, PartialEq)]
pub struct BayesOptions {
    /// Points of the initial Latin hypercube (0: `2d + 2` clamped to 4 … 10).
    pub initial: usize,
    /// Budget of evaluations, start points and initial design included (default 60).
    pub max_evals: usize,
    /// Seed of every random choice (design, candidates, hyperparameter starts).
    pub seed: u64,
    /// Exploration margin ξ of the expected improvement, in units of the modelled
    /// quantity (`f`, or `ln f` with `log_transform`; default 0.01).
    pub xi: f64,
    /// Model `ln(f − c)` instead of `f` (see the module documentation; default false).
    pub log_transform: bool,
    /// Points known to the caller, evaluated first (projected into the box).
    pub start: Vec<Vec<f64>>,
    /// EI below this (units of the modelled quantity) counts as "nothing left to gain"
    /// (default 1e-10).
    pub ei_tol: f64,
    /// Consecutive iterations with EI below `ei_tol` before stopping (default 3).
    pub ei_patience: usize,
    /// Random candidates per acquisition search (default 250).
    pub candidates: usize,
    /// Every `exploit_every`-th iteration evaluates the minimiser of the posterior mean
    /// instead of the EI maximiser (0: never; default 5).
    pub exploit_every: usize,
    /// Best candidates refined by a local search on EI (default 4).
    pub refine: usize,
    /// Evaluations of EI (or of the mean) per refinement (default 30).
    pub refine_evals: usize,
    /// Smallest distance (unit box) of a new point to the evaluated ones (default 1e-6).
    pub min_distance: f64,
    /// Box and effort of the hyperparameter fit.
    pub hyper: HyperSearch,
}

impl Default for BayesOptions {
    fn default() -> Self {
        BayesOptions {
            initial: 0,
            max_evals: 60,
            seed: 0x5EED_0A12_6000_0005,
            xi: 0.01,
            log_transform: false,
            start: Vec::new(),
            ei_tol: 1e-10,
            ei_patience: 3,
            candidates: 250,
            refine: 4,
            refine_evals: 30,
            exploit_every: 5,
            min_distance: 1e-6,
            hyper: HyperSearch::default(),
        }
    }
}

impl BayesOptions {
    fn validate(&self) -> Result<(), String> {
        if self.max_evals == 0 {
            return Err("max_evals must be at least 1".into());
        }
        if !(self.xi >= 0.0 && self.xi.is_finite()) {
            return Err(format!("xi {} must be finite and ≥ 0", self.xi));
        }
        if !(self.ei_tol >= 0.0 && self.ei_tol.is_finite()) {
            return Err(format!("ei_tol {} must be finite and ≥ 0", self.ei_tol));
        }
        if !(self.min_distance >= 0.0 && self.min_distance < 1.0) {
            return Err(format!(
                "min_distance {} must be in [0, 1)",
                self.min_distance
            ));
        }
        if self.candidates == 0 {
            return Err("candidates must be at least 1".into());
        }
        self.hyper.validate()
    }
}

/// Standard normal density.
fn norm_pdf(u: f64) -> f64 {
    (-0.5 * u * u).exp() / (2.0 * std::f64::consts::PI).sqrt()
}

/// Mills ratio R(t) = Φ(−t)/φ(t) and `1 − t R(t)` for t ≥ 3, from the continued fraction
/// `R = 1/(t + 1/(t + 2/(t + 3/(t + …))))` cut after K = 10 + ⌈400/t²⌉ partial
/// numerators (55 at t = 3, 11 from t = 20: 1e-15 relative against 400 of them; a fixed
/// 120, evaluated backwards, cost a chain of 120 divisions). Evaluated forwards by the
/// Wallis recurrences `A_i = t A_{i−1} + i A_{i−2}` for the numerator A, the denominator
/// B and `D = A − t B` (so `1 − t R = D/A`): every term positive, no cancellation and no
/// division but the last two. Beyond t = 1e20 (where A would overflow) the asymptotes
/// 1/t, 1/t².
fn mills(t: f64) -> (f64, f64) {
    if t > 1e20 {
        return (1.0 / t, 1.0 / (t * t));
    }
    let k_max = 10 + (400.0 / (t * t)).ceil().min(110.0) as usize;
    let (mut a0, mut a1) = (1.0, t);
    let (mut b0, mut b1) = (0.0, 1.0);
    let (mut d0, mut d1) = (1.0, 0.0);
    for i in 1..=k_max {
        let k = i as f64;
        (a0, a1) = (a1, t * a1 + k * a0);
        (b0, b1) = (b1, t * b1 + k * b0);
        (d0, d1) = (d1, t * d1 + k * d0);
    }
    (b1 / a1, d1 / a1)
}

/// Standard normal distribution function Φ(u), to about 1e-15 relative.
pub fn norm_cdf(u: f64) -> f64 {
    if u.is_nan() {
        return f64::NAN;
    }
    if u < -3.0 {
        norm_pdf(u) * mills(-u).0
    } else if u > 3.0 {
        1.0 - norm_pdf(u) * mills(u).0
    } else {
        // Φ(u) = ½ + φ(u) Σ u^(2k+1)/(2k+1)!!, all terms of one sign.
        let (mut term, mut sum) = (u, u);
        let u2 = u * u;
        for k in 1..200 {
            term *= u2 / (2 * k + 1) as f64;
            sum += term;
            if term.abs() < 1e-17 * sum.abs() {
                break;
            }
        }
        0.5 + norm_pdf(u) * sum
    }
}

/// Expected improvement of a normal prediction `N(mean, sigma²)` below `best` with margin
/// `xi`: `E[max(best − xi − Y, 0)] = σ (u Φ(u) + φ(u))`, `u = (best − xi − mean)/σ`.
/// For σ → 0 (≤ 1e-300 or not finite) it is `max(best − xi − mean, 0)`. Far in the lower
/// tail (u < −3) `u Φ(u) + φ(u) = φ(u)(1 − t R(t))`, t = −u, with the Mills ratio R, so
/// tiny improvements stay positive instead of cancelling to 0.
pub fn expected_improvement(mean: f64, sigma: f64, best: f64, xi: f64) -> f64 {
    let imp = best - xi - mean;
    if !imp.is_finite() {
        return 0.0;
    }
    if !(sigma > 1e-300) || !sigma.is_finite() {
        return imp.max(0.0);
    }
    let u = imp / sigma;
    let h = if u < -3.0 {
        let t = -u;
        norm_pdf(t) * mills(t).1
    } else {
        u * norm_cdf(u) + norm_pdf(u)
    };
    (sigma * h).max(0.0)
}

/// [`expected_improvement`] and its partial derivatives with respect to the mean and
/// the standard deviation: `∂EI/∂μ = −Φ(u)`, `∂EI/∂σ = φ(u)` (for σ → 0: −1 and 0 where
/// there is an improvement, else 0).
fn ei_partials(mean: f64, sigma: f64, best: f64, xi: f64) -> (f64, f64, f64) {
    let imp = best - xi - mean;
    if !imp.is_finite() {
        return (0.0, 0.0, 0.0);
    }
    if !(sigma > 1e-300) || !sigma.is_finite() {
        return if imp > 0.0 {
            (imp, -1.0, 0.0)
        } else {
            (0.0, 0.0, 0.0)
        };
    }
    let u = imp / sigma;
    (
        expected_improvement(mean, sigma, best, xi),
        -norm_cdf(u),
        norm_pdf(u),
    )
}

/// The model's view of the data: transformed, failed points filled, standardised.
/// Also returns the standard deviation used (1 when the values are all equal).
fn model_values(raw: &[f64], log_transform: bool) -> Option<(Vec<f64>, f64)> {
    let finite: Vec<f64> = raw.iter().copied().filter(|v| v.is_finite()).collect();
    let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if finite.is_empty() {
        return None;
    }
    let filled = raw.iter().map(|&v| if v.is_finite() { v } else { hi });
    let z: Vec<f64> = if log_transform {
        let c = if lo > 0.0 {
            0.0
        } else {
            let span = hi - lo;
            lo - if span > 0.0 { 1e-9 * span } else { 1.0 }
        };
        filled.map(|v| (v - c).ln()).collect()
    } else {
        filled.collect()
    };
    let n = z.len() as f64;
    let mean = z.iter().sum::<f64>() / n;
    let var = z.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / n;
    let sd = if var > 0.0 && var.is_finite() {
        var.sqrt()
    } else {
        1.0
    };
    let out: Vec<f64> = z.iter().map(|v| (v - mean) / sd).collect();
    out.iter().all(|v| v.is_finite()).then_some((out, sd))
}

fn too_close(u: &[f64], data: &[Vec<f64>], tol2: f64) -> bool {
    data.iter().any(|p| distance2(p, u) < tol2)
}

/// The most isolated of 256 random points (fallback when nothing else is usable).
fn isolated_point(data: &[Vec<f64>], d: usize, rng: &mut SplitMix64) -> Vec<f64> {
    let mut best = rng.unit_point(d);
    let mut best_dist = f64::NEG_INFINITY;
    for _ in 0..256 {
        let p = rng.unit_point(d);
        let m = data
            .iter()
            .map(|q| distance2(q, &p))
            .fold(f64::INFINITY, f64::min);
        if m > best_dist {
            best_dist = m;
            best = p;
        }
    }
    best
}

/// Maximises EI over the unit box; returns the point and its EI, both in standardised
/// units (`xi` too).
fn maximise_ei(
    gp: &Gp,
    data: &[Vec<f64>],
    z: &[f64],
    xi: f64,
    exploit: bool,
    opts: &BayesOptions,
    rng: &mut SplitMix64,
) -> Option<(Vec<f64>, f64)> {
    let d = data[0].len();
    let best = z.iter().copied().fold(f64::INFINITY, f64::min);
    let tol = if exploit {
        opts.min_distance.max(1e-4)
    } else {
        opts.min_distance
    };
    let tol2 = tol * tol;
    let mut k: Vec<f64> = Vec::with_capacity(gp.len());
    // The three best points as centres of the local candidates.
    let mut order: Vec<usize> = (0..z.len()).collect();
    order.sort_by(|&a, &b| z[a].total_cmp(&z[b]));
    let centres: Vec<&Vec<f64>> = order.iter().take(3).map(|&i| &data[i]).collect();

    // Candidates, flat (the same random streams as one point at a time).
    let n_global = opts.candidates.div_ceil(2);
    let mut seq = RSequence::new(d, rng);
    let mut cand: Vec<f64> = Vec::with_capacity(opts.candidates.min(1 << 16) * d);
    for kc in 0..opts.candidates {
        if kc < n_global {
            cand.extend(seq.next_point());
        } else {
            // Half of the local candidates around the best point, the rest around the others.
            let c = if rng.uniform() < 0.5 {
                centres[0]
            } else {
                centres[rng.below(centres.len())]
            };
            let scale = (1e-3f64.ln() + rng.uniform() * (0.2f64 / 1e-3).ln()).exp();
            cand.extend(
                c.iter()
                    .map(|&v| (v + scale * rng.normal()).clamp(0.0, 1.0)),
            );
        }
    }
    // Scores: the posterior mean alone for the greedy step, EI from batched predictions
    // otherwise.
    let point = |c: usize| &cand[c * d..(c + 1) * d];
    let mut scored: Vec<(f64, usize)> = Vec::with_capacity(opts.candidates);
    if exploit {
        for (c, u) in cand.chunks_exact(d).enumerate() {
            scored.push((-gp.cross(u, &mut k), c));
        }
    } else {
        let mut pred = Vec::with_capacity(opts.candidates);
        gp.predict_many(&cand, &mut pred, &mut k);
        for (c, &(mean, v)) in pred.iter().enumerate() {
            scored.push((expected_improvement(mean, v.sqrt(), best, xi), c));
        }
    }
    scored.sort_by(|a, b| b.0.total_cmp(&a.0));
    // Best first, skipping candidates too close to the data (checked only as far down the
    // list as needed): the best one, and the best few distinct ones (squared distance
    // > 1e-4) as seeds of the refinement.
    let mut best_pt: Option<(Vec<f64>, f64)> = None;
    let mut seeds: Vec<usize> = Vec::new();
    for &(e, c) in &scored {
        if best_pt.is_some() && seeds.len() >= opts.refine {
            break;
        }
        let u = point(c);
        if too_close(u, data, tol2) {
            continue;
        }
        if best_pt.is_none() {
            best_pt = Some((u.to_vec(), e));
        }
        if seeds.len() < opts.refine && seeds.iter().all(|&s| distance2(point(s), u) > 1e-4) {
            seeds.push(c);
        }
    }
    let unit = vec![(0.0, 1.0); d];
    for c in seeds {
        let u0 = point(c);
        // quasi-Newton on the analytic gradient: of the mean, or of ln EI (smoother than
        // EI, whose tails are flat to the last digit, and scale-free)
        let found = {
            let (mut dm, mut dv) = (vec![0.0; d], vec![0.0; d]);
            let phi = |u: &[f64], g: &mut [f64]| {
                if too_close(u, data, tol2) {
                    return None;
                }
                let (mean, var) = gp.predict_grad(u, &mut k, &mut dm, &mut dv);
                if exploit {
                    g.copy_from_slice(&dm);
                    return Some(mean);
                }
                let sigma = var.sqrt();
                let (e, de_dm, de_ds) = ei_partials(mean, sigma, best, xi);
                if !(e > 0.0 && e.is_finite()) {
                    return None;
                }
                let ds = if sigma > 1e-300 { 0.5 / sigma } else { 0.0 };
                for ((gi, &a), &b) in g.iter_mut().zip(&dm).zip(&dv) {
                    *gi = -(de_dm * a + de_ds * ds * b) / e;
                }
                Some(-e.ln())
            };
            quasi_newton(phi, u0, &unit, opts.refine_evals.max(1), 1e-9, 1e-12, 0.1).map(
                |(u, f, _)| {
                    let e = if exploit { -f } else { (-f).exp() };
                    (u, e)
                },
            )
        };
        if let Some((u, e)) = found {
            if best_pt.as_ref().map_or(true, |b| e > b.1) {
                best_pt = Some((u, e));
            }
        }
    }
    best_pt
}

/// Minimises `f` over the box `bounds` by Bayesian optimisation (see the module
/// documentation for the algorithm and every design choice).
///
/// Returns the best point evaluated. Errors: [`OptimError::InvalidBounds`] (empty,
/// non-finite, lower ≥ upper) and [`OptimError::InvalidArgument`] (bad options or start
/// points) before any evaluation; [`OptimError::Callback`] as soon as `f` fails;
/// [`OptimError::NoFiniteValue`] when `f` never returned a finite value.
pub fn bayes_minimize<E>(
    mut f: impl FnMut(&[f64]) -> Result<f64, E>,
    bounds: &[(f64, f64)],
    opts: &BayesOptions,
) -> Result<OptimResult, OptimError<E>> {
    validate_bounds(bounds).map_err(OptimError::InvalidBounds)?;
    opts.validate().map_err(OptimError::InvalidArgument)?;
    let starts = opts
        .start
        .iter()
        .enumerate()
        .map(|(i, s)| validate_point(&format!("start point {i}"), s, bounds))
        .collect::<Result<Vec<_>, _>>()
        .map_err(OptimError::InvalidArgument)?;
    let d = bounds.len();
    let mut rng = SplitMix64::new(opts.seed);
    let tol2 = opts.min_distance * opts.min_distance;

    let mut units: Vec<Vec<f64>> = Vec::new();
    let mut history: Vec<(Vec<f64>, f64)> = Vec::new();
    let mut evaluate = |x: Vec<f64>,
                        u: Vec<f64>,
                        units: &mut Vec<Vec<f64>>,
                        history: &mut Vec<(Vec<f64>, f64)>|
     -> Result<(), OptimError<E>> {
        let v = f(&x).map_err(OptimError::Callback)?;
        units.push(u);
        history.push((x, v));
        Ok(())
    };

    // Initial design: the caller's points, then the Latin hypercube.
    let n0 = if opts.initial == 0 {
        (2 * d + 2).clamp(4, 10)
    } else {
        opts.initial
    }
    .min(opts.max_evals);
    for x in starts {
        if history.len() >= opts.max_evals {
            break;
        }
        let u = to_unit(&x, bounds);
        if !too_close(&u, &units, tol2) {
            evaluate(x, u, &mut units, &mut history)?;
        }
    }
    for u in latin_hypercube(n0, d, 20, &mut rng) {
        if history.len() >= opts.max_evals {
            break;
        }
        if !too_close(&u, &units, tol2) {
            evaluate(from_unit(&u, bounds), u, &mut units, &mut history)?;
        }
    }

    let mut low_ei = 0usize;
    let mut last_ei = f64::NAN;
    let mut warm: Option<GpHyper> = None;
    let mut stop = format!("max_evals {} reached", opts.max_evals);
    let mut iteration = 0usize;
    while history.len() < opts.max_evals {
        iteration += 1;
        let exploit = opts.exploit_every > 0 && iteration % opts.exploit_every == 0;
        let raw: Vec<f64> = history.iter().map(|h| h.1).collect();
        // Model only the points from the first finite value on (earlier failures have no
        // value to stand in for them yet); with none, explore.
        let first = raw.iter().position(|v| v.is_finite());
        let modelled = first
            .and_then(|i| model_values(&raw[i..], opts.log_transform).map(|(z, sd)| (i, z, sd)));
        let next = modelled.and_then(|(i, z, sd)| {
            let data = &units[i..];
            // The full multi-start search on the first model and every `full_every`-th
            // iteration, the local one from the previous hyperparameters in between.
            let full = opts.hyper.full_every <= 1 || iteration % opts.hyper.full_every == 1;
            let local = if full {
                None
            } else {
                refit_ml(data, &z, &opts.hyper, warm.as_ref(), &mut rng).ok()
            };
            // A failed local refit: the full search.
            let gp = match local {
                Some(g) => g,
                None => fit_ml(data, &z, &opts.hyper, warm.as_ref(), &mut rng).ok()?,
            };
            warm = Some(gp.hyper().clone());
            let greedy = if exploit {
                maximise_ei(&gp, data, &z, 0.0, true, opts, &mut rng)
            } else {
                None
            };
            match greedy {
                Some((u, _)) => Some((u, None)),
                // ξ and the EI in the modelled quantity's units (f, or ln f).
                None => maximise_ei(&gp, data, &z, opts.xi / sd, false, opts, &mut rng)
                    .map(|(u, e)| (u, Some(e * sd))),
            }
        });
        let u = match next {
            Some((u, ei)) => {
                if let Some(ei) = ei {
                    last_ei = ei;
                    if ei < opts.ei_tol {
                        low_ei += 1;
                        if low_ei >= opts.ei_patience.max(1) {
                            stop = format!(
                                "expected improvement {ei:.3e} below ei_tol {:.3e} for {low_ei} iterations",
                                opts.ei_tol
                            );
                            break;
                        }
                    } else {
                        low_ei = 0;
                    }
                }
                if too_close(&u, &units, tol2) {
                    isolated_point(&units, d, &mut rng)
                } else {
                    u
                }
            }
            None => isolated_point(&units, d, &mut rng),
        };
        evaluate(from_unit(&u, bounds), u, &mut units, &mut history)?;
    }

    let evaluations = history.len();
    let Some((ib, fb)) = best_finite(&history) else {
        return Err(OptimError::NoFiniteValue { evaluations });
    };
    Ok(OptimResult {
        x: history[ib].0.clone(),
        f: fb,
        evaluations,
        stop: format!("{stop} after {evaluations} evaluations (last max EI {last_ei:.3e})"),
        history,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::convert::Infallible;

    fn ok(v: f64) -> Result<f64, Infallible> {
        Ok(v)
    }

    use crate::optim::problems::{branin, rosenbrock, tracking, tracking_minimum};

    /// Evaluations until the best value first came within `tol` of `target`.
    fn evals_to(r: &OptimResult, target: f64, tol: f64) -> Option<usize> {
        r.history
            .iter()
            .position(|h| h.1 - target <= tol)
            .map(|i| i + 1)
    }

    #[test]
    fn normal_cdf_matches_reference_values() {
        let cases = [
            (0.0, 0.5),
            (1.0, 0.841_344_746_068_542_9),
            (-2.0, 0.022_750_131_948_179_195),
            (2.5, 0.993_790_334_674_223_8),
            (-5.0, 2.866_515_718_791_939e-7),
            (-10.0, 7.619_853_024_160_527e-24),
        ];
        for (u, want) in cases {
            let got = norm_cdf(u);
            assert!(
                (got - want).abs() <= 1e-14 * want,
                "Φ({u}) = {got}, want {want}"
            );
        }
        // Continuity across the switch at ±3.
        assert!((norm_cdf(-3.0 - 1e-12) - norm_cdf(-3.0 + 1e-12)).abs() < 1e-14);
        assert!((norm_cdf(3.0 - 1e-12) - norm_cdf(3.0 + 1e-12)).abs() < 1e-14);
    }

    #[test]
    fn mills_ratio_matches_a_long_continued_fraction() {
        // Reference: 400 partial numerators evaluated backwards; 1 − tR as 1/(c c₁) with
        // c₁ the fraction's tail (no cancellation).
        let reference = |t: f64| {
            let mut c1 = t;
            for k in (2..=400).rev() {
                c1 = t + k as f64 / c1;
            }
            let c = t + 1.0 / c1;
            (1.0 / c, 1.0 / (c * c1))
        };
        let mut t = 3.0;
        while t < 100.0 {
            let (r, h) = mills(t);
            let (rr, hr) = reference(t);
            assert!((r - rr).abs() <= 1e-15 * rr, "R({t}) = {r} vs {rr}");
            assert!((h - hr).abs() <= 1e-14 * hr, "1 − tR({t}) = {h} vs {hr}");
            t *= 1.07;
        }
    }

    #[test]
    fn expected_improvement_matches_hand_computed_values() {
        // u = 1: 0.5 (Φ(1) + φ(1)) = 0.5 (0.841344746 + 0.241970725)
        let e = expected_improvement(0.5, 0.5, 1.0, 0.0);
        assert!((e - 0.541_657_735_293_838_3).abs() < 1e-14, "{e}");
        // u = −2: 0.5 (−2 Φ(−2) + φ(2)) = 0.5 (−0.045500264 + 0.053990967)
        let e = expected_improvement(1.0, 0.5, 0.0, 0.0);
        assert!((e - 0.004_245_351_308_414_835).abs() < 1e-15, "{e}");
        // ξ shifts the target: best 1, mean 0.3, ξ 0.2, σ 0.5 → u = 1.
        let e = expected_improvement(0.3, 0.5, 1.0, 0.2);
        assert!((e - 0.5 * 1.083_315_470_587_686_4).abs() < 1e-14, "{e}");
        // σ → 0: the plain improvement, or nothing.
        assert!((expected_improvement(0.3, 0.0, 1.0, 0.1) - 0.6).abs() < 1e-15);
        assert_eq!(expected_improvement(1.2, 0.0, 1.0, 0.1), 0.0);
        assert!((expected_improvement(0.3, 1e-12, 1.0, 0.1) - 0.6).abs() < 1e-12);
        assert!((expected_improvement(0.3, f64::NAN, 1.0, 0.1) - 0.6).abs() < 1e-15);
        // Far tail (u = −10): φ(10)(1/t² − 3/t⁴ + 15/t⁶ − 105/t⁸ + 945/t¹⁰ …), positive.
        let t: f64 = 10.0;
        let series = 1.0 / t.powi(2) - 3.0 / t.powi(4) + 15.0 / t.powi(6) - 105.0 / t.powi(8)
            + 945.0 / t.powi(10)
            - 10395.0 / t.powi(12);
        let want = norm_pdf(t) * series;
        let e = expected_improvement(10.0, 1.0, 0.0, 0.0);
        assert!(e > 0.0 && ((e - want) / want).abs() < 2e-6, "{e} vs {want}");
        // Monotone in the mean.
        assert!(
            expected_improvement(0.0, 1.0, 0.0, 0.0) > expected_improvement(0.1, 1.0, 0.0, 0.0)
        );
    }

    #[test]
    fn finds_the_global_minimum_of_branin_within_40_evaluations() {
        let opts = BayesOptions {
            max_evals: 40,
            seed: 1,
            ..Default::default()
        };
        let r = bayes_minimize(
            |x: &[f64]| ok(branin(x)),
            &[(-5.0, 10.0), (0.0, 15.0)],
            &opts,
        )
        .unwrap();
        let at = evals_to(&r, 0.397_887, 0.01);
        println!(
            "branin: f {:.6} at {:?}, within 0.01 after {at:?} evaluations; {}",
            r.f, r.x, r.stop
        );
        assert!(r.f - 0.397_887 < 0.01, "{r:?}");
        assert!(r.evaluations <= 40);
        let minima = [
            (-std::f64::consts::PI, 12.275),
            (std::f64::consts::PI, 2.275),
            (9.424_78, 2.475),
        ];
        assert!(minima
            .iter()
            .any(|m| (r.x[0] - m.0).abs() < 0.1 && (r.x[1] - m.1).abs() < 0.2));
    }

    #[test]
    fn branin_over_several_seeds() {
        // Robustness, not luck: every one of 5 seeds within 0.01 in 40 evaluations.
        for seed in 2..7 {
            let opts = BayesOptions {
                max_evals: 40,
                seed,
                ..Default::default()
            };
            let r = bayes_minimize(
                |x: &[f64]| ok(branin(x)),
                &[(-5.0, 10.0), (0.0, 15.0)],
                &opts,
            )
            .unwrap();
            println!(
                "branin seed {seed}: f {:.6}, within 0.01 after {:?}",
                r.f,
                evals_to(&r, 0.397_887, 0.01)
            );
            assert!(r.f - 0.397_887 < 0.01, "seed {seed}: {}", r.f);
        }
    }

    #[test]
    fn finds_the_bottom_of_rosenbrocks_narrow_curved_valley() {
        // Rosenbrock on a box, positive (+1e-4) and spanning seven decades.
        let cost = |x: &[f64]| ok(rosenbrock(x) + 1e-4);
        let opts = BayesOptions {
            max_evals: 80,
            seed: 3,
            ..Default::default()
        };
        let r = bayes_minimize(cost, &[(-2.0, 2.0), (-1.0, 3.0)], &opts).unwrap();
        println!(
            "rosenbrock: f − 1e-4 = {:.3e} at {:?}; below 1e-2 after {:?}, below 1e-3 after {:?}; {}",
            r.f - 1e-4,
            r.x,
            evals_to(&r, 1e-4, 1e-2),
            evals_to(&r, 1e-4, 1e-3),
            r.stop
        );
        assert!(r.f - 1e-4 < 1e-3, "{}", r.f);
        assert!(
            (r.x[0] - 1.0).abs() < 0.05 && (r.x[1] - 1.0).abs() < 0.1,
            "{:?}",
            r.x
        );
    }

    #[test]
    fn finds_the_minimum_of_a_tracking_cost_like_ours_raw_and_in_log_transform() {
        let f_star = tracking_minimum();
        // The valley: interior minimum, values over 3.5 decades.
        assert!(f_star > 100.0 && f_star < 200.0, "{f_star}");
        let bounds = [(0.005, 1.0), (0.1, 0.7)];
        for (log, tol) in [(false, 1e-4), (true, 5e-2)] {
            for seed in 1..4 {
                let opts = BayesOptions {
                    max_evals: 60,
                    seed,
                    log_transform: log,
                    ..Default::default()
                };
                let t = std::time::Instant::now();
                let r = bayes_minimize(|x: &[f64]| ok(tracking(x)), &bounds, &opts).unwrap();
                println!(
                    "tracking (log {log}, seed {seed}): f/f* − 1 = {:.2e} at {:?}; within {tol:e} after {:?}; {:.2} s",
                    r.f / f_star - 1.0,
                    r.x,
                    evals_to(&r, f_star, tol * f_star),
                    t.elapsed().as_secs_f64()
                );
                assert!(
                    r.f <= f_star * (1.0 + tol),
                    "log {log}: {} vs {f_star}",
                    r.f
                );
            }
        }
    }

    #[test]
    fn same_seed_same_history_other_seed_other_history() {
        let run = |seed| {
            let opts = BayesOptions {
                max_evals: 15,
                seed,
                ..Default::default()
            };
            bayes_minimize(
                |x: &[f64]| ok(branin(x)),
                &[(-5.0, 10.0), (0.0, 15.0)],
                &opts,
            )
            .unwrap()
        };
        let (a, b, c) = (run(9), run(9), run(10));
        assert_eq!(a.history, b.history);
        assert_eq!(a, b);
        assert_ne!(a.history, c.history);
    }

    #[test]
    fn nan_points_are_survived_and_never_returned() {
        // NaN on a third of the box (and +∞ on a strip), the minimum elsewhere.
        let mut nan_calls = 0;
        let cost = |x: &[f64]| {
            if x[0] < -1.0 {
                nan_calls += 1;
                ok(f64::NAN)
            } else if x[1] > 2.5 {
                ok(f64::INFINITY)
            } else {
                ok((x[0] - 0.5).powi(2) + (x[1] - 0.2).powi(2) + 1.0)
            }
        };
        let opts = BayesOptions {
            max_evals: 30,
            seed: 4,
            ..Default::default()
        };
        let r = bayes_minimize(cost, &[(-2.0, 2.0), (-1.0, 3.0)], &opts).unwrap();
        assert!(nan_calls >= 1, "the design never hit the NaN region");
        assert!(r.f.is_finite() && r.f < 1.01, "{}", r.f);
        assert!(r.history.iter().any(|h| h.1.is_nan()));
        // All NaN: a clear error, not a panic.
        let e = bayes_minimize(
            |_: &[f64]| ok(f64::NAN),
            &[(0.0, 1.0)],
            &BayesOptions {
                max_evals: 8,
                ..Default::default()
            },
        )
        .unwrap_err();
        assert_eq!(e, OptimError::NoFiniteValue { evaluations: 8 });
    }

    #[test]
    fn start_points_come_first_and_duplicates_are_skipped() {
        let opts = BayesOptions {
            max_evals: 12,
            ei_tol: 0.0,
            start: vec![vec![0.2, 0.3], vec![0.2, 0.3], vec![5.0, 0.5]],
            ..Default::default()
        };
        let r = bayes_minimize(
            |x: &[f64]| ok(x[0] + x[1]),
            &[(0.0, 1.0), (0.0, 1.0)],
            &opts,
        )
        .unwrap();
        assert_eq!(r.history[0].0, vec![0.2, 0.3]);
        assert_eq!(r.history[1].0, vec![1.0, 0.5]); // projected, duplicate skipped
        assert_eq!(r.evaluations, 12);
        for i in 0..r.history.len() {
            for j in 0..i {
                assert!(distance2(&r.history[i].0, &r.history[j].0) > 1e-12);
            }
        }
        assert!(r.f < 0.1, "{}", r.f);
    }

    #[test]
    fn refuses_bad_bounds_and_options_and_passes_callback_errors() {
        let mut calls = 0;
        let mut cost = |x: &[f64]| {
            calls += 1;
            ok(x[0])
        };
        let d = BayesOptions::default();
        for b in [
            vec![],
            vec![(1.0, 0.0)],
            vec![(0.0, 0.0)],
            vec![(0.0, f64::NAN)],
            vec![(f64::NEG_INFINITY, 1.0)],
        ] {
            assert!(
                matches!(
                    bayes_minimize(&mut cost, &b, &d),
                    Err(OptimError::InvalidBounds(_))
                ),
                "{b:?}"
            );
        }
        let bad = [
            BayesOptions {
                max_evals: 0,
                ..Default::default()
            },
            BayesOptions {
                xi: f64::NAN,
                ..Default::default()
            },
            BayesOptions {
                start: vec![vec![0.1, 0.2]],
                ..Default::default()
            },
            BayesOptions {
                start: vec![vec![f64::NAN]],
                ..Default::default()
            },
        ];
        for o in &bad {
            assert!(matches!(
                bayes_minimize(&mut cost, &[(0.0, 1.0)], o),
                Err(OptimError::InvalidArgument(_))
            ));
        }
        assert_eq!(calls, 0);
        let mut n = 0;
        let e = bayes_minimize(
            |_: &[f64]| {
                n += 1;
                if n == 9 {
                    Err("diverged")
                } else {
                    Ok(n as f64)
                }
            },
            &[(0.0, 1.0)],
            &d,
        )
        .unwrap_err();
        assert_eq!(e, OptimError::Callback("diverged"));
        let shown = format!(
            "{}",
            OptimError::<&str>::InvalidBounds("parameter 0".into())
        );
        assert!(shown.contains("parameter 0"));
    }

    #[test]
    fn stops_early_when_nothing_is_left_to_gain() {
        // A constant: EI is zero everywhere once the design is in.
        let opts = BayesOptions {
            max_evals: 50,
            ei_tol: 1e-6,
            ..Default::default()
        };
        let r = bayes_minimize(|_: &[f64]| ok(2.0), &[(0.0, 1.0), (0.0, 1.0)], &opts).unwrap();
        assert!(r.stop.contains("ei_tol"), "{}", r.stop);
        assert!(r.evaluations < 15, "{}", r.evaluations);
    }
}
