//! Generalised pattern search (GPS), as Matlab's `patternsearch` with its default
//! `GPSPositiveBasis2N` poll (Torczon 1997, "On the convergence of pattern search
//! algorithms"; Audet & Dennis 2003, "Analysis of generalized pattern searches").
//!
//! Design:
//! - The search runs in coordinates scaled to the bounds, `s = (x − lo)/(hi − lo)` in
//!   `[0, 1]^N`, so one mesh size fits parameters of very different magnitude; the mesh
//!   size Δ is a fraction of each bound's width ([`PatternOptions::initial_mesh`]).
//! - Poll: the 2N directions `+e_1 … +e_N, −e_1 … −e_N` times Δ around the incumbent.
//!   Opportunistic (default): move to the first point that improves; the successful
//!   direction is polled first next time (Matlab's `PollOrderAlgorithm = 'Success'`).
//!   Complete ([`PatternOptions::complete_poll`]): evaluate all 2N, move to the best.
//! - A successful poll multiplies Δ by `expansion` (2, capped at `max_mesh`), a failed
//!   one by `contraction` (0.5); the search stops when Δ < `min_mesh` or after
//!   `max_evals` evaluations. Improvement is simple decrease, as in Matlab.
//! - Bounds by projection: a poll point is clipped to the box; one that coincides with
//!   the incumbent after clipping is skipped. The start point is projected into the box.
//! - Cache: every evaluated point is kept, keyed by its scaled coordinates rounded to
//!   2^−40 (mesh points recur exactly up to rounding, e.g. the previous incumbent when
//!   polling back); a repeated point costs no evaluation and is not in the history.
//! - Non-finite values (NaN, ±∞) mark failed points: they never count as an improvement
//!   (a finite value is always better than a non-finite one, so a non-finite start value
//!   is left as soon as any finite point is found).

use super::{best_finite, from_unit, to_unit, validate_bounds, validate_point};
use super::{OptimError, OptimResult};
use std::collections::HashMap;

/// Options of [`pattern_search`].
#[derive(Clone, Debug, PartialEq)]
pub struct PatternOptions {
    /// Initial mesh size, as a fraction of each bound's width (default 0.1).
    pub initial_mesh: f64,
    /// Stop when the mesh size falls below this fraction of the widths (default 1e-6,
    /// Matlab's `MeshTolerance`).
    pub min_mesh: f64,
    /// Largest mesh size, fraction of the widths (default 1).
    pub max_mesh: f64,
    /// Stop after this many evaluations of the callback (default 2000).
    pub max_evals: usize,
    /// Evaluate the whole poll set and move to its best point (default false:
    /// opportunistic, move to the first improvement).
    pub complete_poll: bool,
    /// Mesh factor after a successful poll (default 2, ≥ 1).
    pub expansion: f64,
    /// Mesh factor after a failed poll (default 0.5, in (0, 1)).
    pub contraction: f64,
}

impl Default for PatternOptions {
    fn default() -> Self {
        PatternOptions {
            initial_mesh: 0.1,
            min_mesh: 1e-6,
            max_mesh: 1.0,
            max_evals: 2000,
            complete_poll: false,
            expansion: 2.0,
            contraction: 0.5,
        }
    }
}

impl PatternOptions {
    fn validate(&self) -> Result<(), String> {
        let fin = |v: f64| v.is_finite() && v > 0.0;
        if !fin(self.min_mesh) || !fin(self.initial_mesh) || !fin(self.max_mesh) {
            return Err(format!(
                "mesh sizes must be finite and positive (initial {}, min {}, max {})",
                self.initial_mesh, self.min_mesh, self.max_mesh
            ));
        }
        if !(self.min_mesh <= self.initial_mesh && self.initial_mesh <= self.max_mesh) {
            return Err(format!(
                "need min_mesh ≤ initial_mesh ≤ max_mesh, got {} ≤ {} ≤ {}",
                self.min_mesh, self.initial_mesh, self.max_mesh
            ));
        }
        if !(self.expansion >= 1.0 && self.expansion.is_finite()) {
            return Err(format!("expansion {} must be ≥ 1", self.expansion));
        }
        if !(self.contraction > 0.0 && self.contraction < 1.0) {
            return Err(format!(
                "contraction {} must be in (0, 1)",
                self.contraction
            ));
        }
        if self.max_evals == 0 {
            return Err("max_evals must be at least 1".into());
        }
        Ok(())
    }
}

/// Minimises `f` over the box `bounds` from `x0` by generalised pattern search (see the
/// module documentation for the algorithm and the treatment of bounds, cache and
/// non-finite values).
///
/// `x0` is projected into the box. Errors: [`OptimError::InvalidBounds`],
/// [`OptimError::InvalidArgument`] (wrong dimension or non-finite `x0`, bad options)
/// before any evaluation; [`OptimError::Callback`] as soon as `f` fails;
/// [`OptimError::NoFiniteValue`] when no evaluation gave a finite value.
pub fn pattern_search<E>(
    f: impl FnMut(&[f64]) -> Result<f64, E>,
    x0: &[f64],
    bounds: &[(f64, f64)],
    opts: &PatternOptions,
) -> Result<OptimResult, OptimError<E>> {
    search(f, x0, bounds, opts).map(|(r, _)| r)
}

/// Cache key: scaled coordinates rounded to 2^−40.
fn key(s: &[f64]) -> Vec<i64> {
    s.iter()
        .map(|v| (v * (1u64 << 40) as f64).round() as i64)
        .collect()
}

/// `a` is better than `b`: finite and lower (or `b` not finite).
fn better(a: f64, b: f64) -> bool {
    a.is_finite() && (!b.is_finite() || a < b)
}

/// The search; also returns the number of cache hits (for the tests and the stop text).
fn search<E>(
    mut f: impl FnMut(&[f64]) -> Result<f64, E>,
    x0: &[f64],
    bounds: &[(f64, f64)],
    opts: &PatternOptions,
) -> Result<(OptimResult, usize), OptimError<E>> {
    validate_bounds(bounds).map_err(OptimError::InvalidBounds)?;
    opts.validate().map_err(OptimError::InvalidArgument)?;
    let x0 = validate_point("x0", x0, bounds).map_err(OptimError::InvalidArgument)?;
    let n = bounds.len();

    let mut s = to_unit(&x0, bounds);
    let mut cache: HashMap<Vec<i64>, f64> = HashMap::new();
    let mut history: Vec<(Vec<f64>, f64)> = Vec::new();
    let mut hits = 0usize;
    // The start point exactly as given (projected), not round-tripped through the scaling.
    let mut fs = f(&x0).map_err(OptimError::Callback)?;
    cache.insert(key(&s), fs);
    history.push((x0, fs));
    // Evaluates a scaled point through the cache; None when the budget is spent.
    let mut eval = |s: &[f64],
                    history: &mut Vec<(Vec<f64>, f64)>,
                    hits: &mut usize|
     -> Result<Option<f64>, OptimError<E>> {
        let k = key(s);
        if let Some(&v) = cache.get(&k) {
            *hits += 1;
            return Ok(Some(v));
        }
        if history.len() >= opts.max_evals {
            return Ok(None);
        }
        let x = from_unit(s, bounds);
        let v = f(&x).map_err(OptimError::Callback)?;
        history.push((x, v));
        cache.insert(k, v);
        Ok(Some(v))
    };

    let mut mesh = opts.initial_mesh;
    // Poll directions as (coordinate, sign); reordered by success when opportunistic.
    let mut dirs: Vec<(usize, f64)> = (0..n)
        .map(|i| (i, 1.0))
        .chain((0..n).map(|i| (i, -1.0)))
        .collect();
    let stop;
    'outer: loop {
        if mesh < opts.min_mesh {
            stop = format!("mesh size {mesh:.3e} below min_mesh {:.3e}", opts.min_mesh);
            break;
        }
        let mut best: Option<(Vec<f64>, f64, usize)> = None;
        for (di, &(i, sign)) in dirs.iter().enumerate() {
            let mut t = s.clone();
            t[i] = (t[i] + sign * mesh).clamp(0.0, 1.0);
            if t[i] == s[i] {
                continue; // on the bound already
            }
            let Some(v) = eval(&t, &mut history, &mut hits)? else {
                stop = format!("max_evals {} reached", opts.max_evals);
                break 'outer;
            };
            let incumbent = best.as_ref().map_or(fs, |b| b.1);
            if better(v, incumbent) {
                best = Some((t, v, di));
                if !opts.complete_poll {
                    break;
                }
            }
        }
        match best {
            Some((t, v, di)) => {
                s = t;
                fs = v;
                if !opts.complete_poll && di != 0 {
                    let d = dirs.remove(di);
                    dirs.insert(0, d);
                }
                mesh = (mesh * opts.expansion).min(opts.max_mesh);
            }
            None => mesh *= opts.contraction,
        }
    }
    let evaluations = history.len();
    let Some((ib, fb)) = best_finite(&history) else {
        return Err(OptimError::NoFiniteValue { evaluations });
    };
    let result = OptimResult {
        x: history[ib].0.clone(),
        f: fb,
        evaluations,
        history,
        stop: format!("{stop} after {evaluations} evaluations ({hits} cache hits)"),
    };
    Ok((result, hits))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::convert::Infallible;

    fn ok(v: f64) -> Result<f64, Infallible> {
        Ok(v)
    }

    #[test]
    fn quadratic_with_very_different_scales_converges_to_1e4_relative() {
        let xs = [0.3, 0.03, 0.05];
        let bounds = [(0.0, 2.0), (0.0, 0.2), (0.001, 0.5)];
        let cost = |x: &[f64]| {
            let z: Vec<f64> = x.iter().zip(&xs).map(|(v, c)| (v - c) / c).collect();
            ok(z[0] * z[0] + z[1] * z[1] + z[2] * z[2] + 0.5 * z[0] * z[1] + 0.3 * z[1] * z[2])
        };
        for complete in [false, true] {
            let opts = PatternOptions {
                min_mesh: 1e-8,
                max_evals: 5000,
                complete_poll: complete,
                ..Default::default()
            };
            let r = pattern_search(cost, &[1.0, 0.1, 0.2], &bounds, &opts).unwrap();
            for i in 0..3 {
                let rel = (r.x[i] - xs[i]).abs() / xs[i];
                assert!(rel < 1e-4, "complete {complete}: x {:?} ({})", r.x, r.stop);
            }
            assert!(r.stop.contains("min_mesh"), "{}", r.stop);
            println!("quadratic (complete poll {complete}): {}", r.stop);
        }
    }

    #[test]
    fn minimum_outside_the_box_lands_on_the_boundary() {
        let bounds = [(0.0, 1.0), (0.0, 1.0), (-1.0, 1.0)];
        let cost = |x: &[f64]| ok((x[0] - 1.5).powi(2) + (x[1] + 0.3).powi(2) + x[2] * x[2]);
        let r =
            pattern_search(cost, &[0.5, 0.5, 0.5], &bounds, &PatternOptions::default()).unwrap();
        assert_eq!(r.x[0], 1.0);
        assert_eq!(r.x[1], 0.0);
        assert!(r.x[2].abs() < 1e-5, "{:?}", r.x);
        for (x, _) in &r.history {
            for (v, (lo, hi)) in x.iter().zip(&bounds) {
                assert!(lo <= v && v <= hi, "{x:?} outside the box");
            }
        }
    }

    #[test]
    fn rosenbrock_from_the_classic_start() {
        let cost = |x: &[f64]| ok((1.0 - x[0]).powi(2) + 100.0 * (x[1] - x[0] * x[0]).powi(2));
        let opts = PatternOptions {
            max_evals: 20000,
            min_mesh: 1e-9,
            ..Default::default()
        };
        let r = pattern_search(cost, &[-1.2, 1.0], &[(-2.0, 2.0), (-1.0, 3.0)], &opts).unwrap();
        println!("rosenbrock: x {:?} f {:.3e}: {}", r.x, r.f, r.stop);
        assert!(
            (r.x[0] - 1.0).abs() < 1e-3 && (r.x[1] - 1.0).abs() < 2e-3,
            "{:?}",
            r.x
        );
        assert!(r.f < 1e-6, "{}", r.f);
    }

    #[test]
    fn the_cache_prevents_re_evaluation() {
        let mut calls = 0usize;
        let cost = |x: &[f64]| {
            calls += 1;
            ok((x[0] - 0.37).powi(2) + 2.0 * (x[1] - 0.61).powi(2))
        };
        // Complete poll at constant mesh (expansion 1): after each move the old incumbent
        // is a poll point again.
        let opts = PatternOptions {
            complete_poll: true,
            expansion: 1.0,
            initial_mesh: 0.05,
            min_mesh: 1e-4,
            ..Default::default()
        };
        let (r, hits) = search(cost, &[0.0, 0.0], &[(0.0, 1.0), (0.0, 1.0)], &opts).unwrap();
        assert_eq!(calls, r.evaluations);
        assert_eq!(r.history.len(), r.evaluations);
        assert!(hits >= 10, "only {hits} cache hits");
        let mut keys: Vec<Vec<i64>> = r
            .history
            .iter()
            .map(|(x, _)| key(&to_unit(x, &[(0.0, 1.0), (0.0, 1.0)])))
            .collect();
        keys.sort();
        keys.dedup();
        assert_eq!(keys.len(), r.evaluations, "a point was evaluated twice");
        assert!((r.x[0] - 0.37).abs() < 1e-3 && (r.x[1] - 0.61).abs() < 1e-3);
        println!("cache: {}", r.stop);
    }

    #[test]
    fn budget_failures_and_bad_input() {
        // Budget respected exactly.
        let mut calls = 0;
        let opts = PatternOptions {
            max_evals: 7,
            ..Default::default()
        };
        let r = pattern_search(
            |x: &[f64]| {
                calls += 1;
                ok(x[0].sin() + x[1].cos())
            },
            &[0.3, 0.3],
            &[(-5.0, 5.0), (-5.0, 5.0)],
            &opts,
        )
        .unwrap();
        assert_eq!((calls, r.evaluations), (7, 7));
        assert!(r.stop.contains("max_evals"));
        // NaN at the start and in half the box: left, never accepted.
        let r = pattern_search(
            |x: &[f64]| {
                ok(if x[0] < 0.5 {
                    f64::NAN
                } else {
                    (x[0] - 0.8).powi(2)
                })
            },
            &[0.45],
            &[(0.0, 1.0)],
            &PatternOptions::default(),
        )
        .unwrap();
        assert!((r.x[0] - 0.8).abs() < 1e-5 && r.f.is_finite());
        assert!(r.history[0].1.is_nan());
        // All NaN.
        let e = pattern_search(
            |_: &[f64]| ok(f64::NAN),
            &[0.2],
            &[(0.0, 1.0)],
            &PatternOptions::default(),
        )
        .unwrap_err();
        assert!(matches!(e, OptimError::NoFiniteValue { .. }));
        // Callback error passed through at once.
        let mut n = 0;
        let e = pattern_search(
            |x: &[f64]| {
                n += 1;
                if n == 3 {
                    Err("simulation failed")
                } else {
                    Ok(x[0] * x[0])
                }
            },
            &[0.2],
            &[(-1.0, 1.0)],
            &PatternOptions::default(),
        )
        .unwrap_err();
        assert_eq!(e, OptimError::Callback("simulation failed"));
        assert_eq!(n, 3);
        // Bad bounds, start and options refused before any evaluation.
        let mut calls = 0;
        let mut cost = |_: &[f64]| {
            calls += 1;
            ok(0.0)
        };
        let d = PatternOptions::default();
        assert!(matches!(
            pattern_search(&mut cost, &[0.0], &[(1.0, 0.0)], &d),
            Err(OptimError::InvalidBounds(_))
        ));
        assert!(matches!(
            pattern_search(&mut cost, &[0.0, 1.0], &[(0.0, 1.0)], &d),
            Err(OptimError::InvalidArgument(_))
        ));
        assert!(matches!(
            pattern_search(&mut cost, &[f64::NAN], &[(0.0, 1.0)], &d),
            Err(OptimError::InvalidArgument(_))
        ));
        let bad = PatternOptions {
            min_mesh: 0.5,
            initial_mesh: 0.1,
            ..Default::default()
        };
        assert!(matches!(
            pattern_search(&mut cost, &[0.0], &[(0.0, 1.0)], &bad),
            Err(OptimError::InvalidArgument(_))
        ));
        assert_eq!(calls, 0);
    }
}
