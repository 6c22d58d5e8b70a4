//! The optimisers' own cost and accuracy (`arm26::optim`), measured in one run and printed:
//! - the marginal-likelihood searches of the Gaussian process along a growing 2-D design
//!   (a point added at a time, n = 10 … 59, as in a Bayesian optimisation): per fit, the
//!   likelihood evaluations and the time of the local search from the previous optimum
//!   (`refit_ml`) and of the full multi-start search (`fit_ml`), and how far below the full
//!   search's log likelihood the local one ends;
//! - the per-iteration overhead of `bayes_minimize` (time outside the cost function) on a
//!   tracking-like cost, as `fit_open_loop` calls it (a start point, 8 initial points), 45
//!   and 60 evaluations, seeds 1–10: wall and thread CPU time per iteration and per fit,
//!   wall time at a few design sizes;
//! - accuracy on four test problems (Branin, the tracking-like cost raw and in log
//!   transform, Rosenbrock + 1e-4) over seeds 1–24: the final error (median, geometric mean,
//!   largest), the evaluations until within the unit tests' tolerance (median, largest)
//!   and the seeds that never got there.
//!
//! Run: `cargo bench --bench optim` (some 15 s); `ARM26_BENCH_OPTIM_SEEDS=60` (or any
//! number) for the accuracy over more seeds (60: some 20 s more).
//! Single-threaded. The figures quoted in the module documentation of `src/optim/gp.rs`
//! and `src/optim/bayes.rs` come from these measurements.

use arm26::optim::gp::{fit_ml, likelihood_evaluations, refit_ml, HyperSearch};
use arm26::optim::problems::{branin, rosenbrock, tracking, tracking_minimum};
use arm26::optim::rng::SplitMix64;
use arm26::optim::{bayes_minimize, BayesOptions, OptimResult};
use std::convert::Infallible;
use std::time::Instant;

fn ok(v: f64) -> Result<f64, Infallible> {
    Ok(v)
}

/// Evaluations until the best value first came within `tol` of `target`.
fn evals_to(r: &OptimResult, target: f64, tol: f64) -> Option<usize> {
    r.history
        .iter()
        .position(|h| h.1 - target <= tol)
        .map(|i| i + 1)
}

/// CPU time of this thread [s] from `/proc/thread-self/schedstat`, None where that is
/// unavailable. Updated at scheduler ticks only: good for totals of many milliseconds,
/// not for one iteration.
fn cpu_now() -> Option<f64> {
    let s = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    Some(s.split_whitespace().next()?.parse::<f64>().ok()? * 1e-9)
}

/// The likelihood searches along a growing design (n = 10 … 59).
fn likelihood_search_effort() {
    let f = |p: &[f64]| (6.0 * p[0]).sin() + (3.0 * p[1]).cos() * p[0];
    let standardise = |x: &[Vec<f64>]| -> Vec<f64> {
        let v: Vec<f64> = x.iter().map(|p| f(p)).collect();
        let m = v.iter().sum::<f64>() / v.len() as f64;
        let sd = (v.iter().map(|a| (a - m).powi(2)).sum::<f64>() / v.len() as f64).sqrt();
        v.iter().map(|a| (a - m) / sd).collect()
    };
    let mut rng = SplitMix64::new(5);
    let search = HyperSearch::default();
    let mut x: Vec<Vec<f64>> = (0..9).map(|_| rng.unit_point(2)).collect();
    let y = standardise(&x);
    let mut warm = fit_ml(&x, &y, &search, None, &mut rng)
        .expect("first fit")
        .hyper()
        .clone();
    let since = |from: (usize, usize)| {
        let now = likelihood_evaluations();
        (now.0 - from.0, now.1 - from.1)
    };
    let (mut local, mut full) = ((0, 0), (0, 0));
    let (mut t_local, mut t_full, mut deficit) = (0.0, 0.0, 0.0f64);
    let fits = 50;
    for _ in 0..fits {
        x.push(rng.unit_point(2));
        let y = standardise(&x);
        let (c0, t0) = (likelihood_evaluations(), Instant::now());
        let loc = refit_ml(&x, &y, &search, Some(&warm), &mut rng).expect("local refit");
        let (cl, tl) = (since(c0), t0.elapsed().as_secs_f64());
        let (c0, t0) = (likelihood_evaluations(), Instant::now());
        let all = fit_ml(&x, &y, &search, Some(&warm), &mut rng).expect("full fit");
        let (cf, tf) = (since(c0), t0.elapsed().as_secs_f64());
        local = (local.0 + cl.0, local.1 + cl.1);
        full = (full.0 + cf.0, full.1 + cf.1);
        t_local += tl;
        t_full += tf;
        deficit = deficit.max(all.log_marginal_likelihood() - loc.log_marginal_likelihood());
        warm = loc.hyper().clone();
    }
    let per = |c: usize| c as f64 / fits as f64;
    println!(
        "likelihood search, per fit (n = 10 … 59): local {:.1} evaluations with gradient ({:.1} without), {:.0} µs; full {:.1} with gradient ({:.1} without), {:.0} µs; local at most {deficit:.3} below full in log likelihood",
        per(local.1),
        per(local.0),
        t_local / fits as f64 * 1e6,
        per(full.1),
        per(full.0),
        t_full / fits as f64 * 1e6,
    );
}

/// One run on the tracking-like cost: the wall time before each evaluation (from the
/// return of the previous call to the start of this one; index = points already
/// evaluated), the total wall and CPU time spent outside the callback, and the best value.
fn timed_run(opts: &BayesOptions) -> (Vec<f64>, f64, Option<f64>, f64) {
    let bounds = [(0.005, 1.0), (0.1, 0.7)];
    let mut gaps = Vec::new();
    let mut inside = 0.0;
    let mut best = f64::INFINITY;
    let (c0, t0) = (cpu_now(), Instant::now());
    let mut last = Instant::now();
    let cost = |x: &[f64]| {
        let start = Instant::now();
        gaps.push((start - last).as_secs_f64());
        let v = tracking(x);
        best = best.min(v);
        last = Instant::now();
        inside += (last - start).as_secs_f64();
        ok(v)
    };
    bayes_minimize(cost, &bounds, opts).expect("bayes_minimize");
    let wall = t0.elapsed().as_secs_f64() - inside;
    let cpu = cpu_now().zip(c0).map(|(c1, c0)| c1 - c0 - inside);
    (gaps, wall, cpu, best)
}

/// Per-iteration overhead of `bayes_minimize` with the default options.
fn optim_overhead(f_star: f64) {
    for max_evals in [45usize, 60] {
        let seeds = 1..=10u64;
        let runs = seeds.clone().count() as f64;
        let (mut per_n, mut wall, mut cpu, mut worst) =
            (vec![0.0; max_evals], 0.0, Some(0.0), 0.0f64);
        for seed in seeds {
            let opts = BayesOptions {
                initial: 8,
                max_evals,
                seed,
                start: vec![vec![0.3, 0.4]],
                ..BayesOptions::default()
            };
            let (g, w, c, best) = timed_run(&opts);
            for (k, v) in g.iter().enumerate() {
                per_n[k] += v / runs;
            }
            wall += w / runs;
            cpu = cpu.zip(c).map(|(a, b)| a + b / runs);
            worst = worst.max(best / f_star - 1.0);
        }
        let iterations = (max_evals - 9) as f64;
        let at = |n: usize| per_n[n] * 1e3;
        let cpu_text = cpu.map_or("n/a".into(), |c| {
            format!("{:.3} ms/iteration, {:.4} s/fit", c / iterations * 1e3, c)
        });
        println!(
            "bayes_minimize overhead, {max_evals} evaluations, seeds 1–10: wall {:.3} ms/iteration, {:.4} s/fit; CPU {cpu_text}; wall at n = 10, 20, 30, 40, {}: {:.3} {:.3} {:.3} {:.3} {:.3} ms; worst f/f* − 1 {worst:.2e}",
            wall / iterations * 1e3,
            wall,
            max_evals - 1,
            at(10),
            at(20),
            at(30),
            at(40),
            at(max_evals - 1)
        );
    }
}

/// The test problems over `seeds` seeds with the default options.
fn optim_quality(f_star: f64, seeds: u64) {
    type Cost = fn(&[f64]) -> f64;
    // Name, cost, bounds, budget, minimum, tolerance, relative, log transform.
    type Problem = (
        &'static str,
        Cost,
        [(f64, f64); 2],
        usize,
        f64,
        f64,
        bool,
        bool,
    );
    let rosen: Cost = |x| rosenbrock(x) + 1e-4;
    let problems: [Problem; 4] = [
        (
            "branin",
            branin,
            [(-5.0, 10.0), (0.0, 15.0)],
            40,
            0.397_887,
            0.01,
            false,
            false,
        ),
        (
            "tracking",
            tracking,
            [(0.005, 1.0), (0.1, 0.7)],
            60,
            f_star,
            1e-4,
            true,
            false,
        ),
        (
            "tracking (log)",
            tracking,
            [(0.005, 1.0), (0.1, 0.7)],
            60,
            f_star,
            5e-2,
            true,
            true,
        ),
        (
            "rosenbrock",
            rosen,
            [(-2.0, 2.0), (-1.0, 3.0)],
            80,
            1e-4,
            1e-3,
            false,
            false,
        ),
    ];
    for (pname, f, b, budget, target, tol, relative, log) in problems {
        let scale = if relative { 1.0 / target } else { 1.0 };
        let (mut errs, mut at) = (Vec::new(), Vec::new());
        for seed in 1..=seeds {
            let opts = BayesOptions {
                max_evals: budget,
                seed,
                log_transform: log,
                ..BayesOptions::default()
            };
            let r = bayes_minimize(|x: &[f64]| ok(f(x)), &b, &opts).expect("bayes_minimize");
            errs.push((r.f - target) * scale);
            at.push(evals_to(&r, target, tol / scale));
        }
        errs.sort_by(f64::total_cmp);
        let geo = (errs.iter().map(|e| e.max(1e-12).ln()).sum::<f64>() / errs.len() as f64).exp();
        let mut reached: Vec<usize> = at.iter().flatten().copied().collect();
        reached.sort_unstable();
        let show = |v: Option<&usize>| v.map_or("-".to_string(), |n| n.to_string());
        println!(
            "bayes_minimize accuracy, {pname} ({budget} evaluations), {seeds} seeds: error median {:.1e}, geometric mean {geo:.1e}, largest {:.1e}; within {tol:e} after median {}, largest {} evaluations, never in {}",
            errs[errs.len() / 2],
            errs[errs.len() - 1],
            show(reached.get(reached.len() / 2)),
            show(reached.last()),
            at.iter().filter(|a| a.is_none()).count()
        );
    }
}

fn main() {
    if std::env::args().any(|a| a == "--list") {
        return; // `cargo test --benches` asks for the list; there is nothing to test
    }
    let seeds: u64 = match std::env::var("ARM26_BENCH_OPTIM_SEEDS") {
        Ok(v) => v
            .parse()
            .ok()
            .filter(|&n| n > 0)
            .unwrap_or_else(|| panic!("ARM26_BENCH_OPTIM_SEEDS={v}: not a positive integer")),
        Err(_) => 24,
    };
    let t0 = Instant::now();
    likelihood_search_effort();
    let f_star = tracking_minimum();
    optim_overhead(f_star);
    optim_quality(f_star, seeds);
    println!("(bench optim: {:.1} s)", t0.elapsed().as_secs_f64());
}
