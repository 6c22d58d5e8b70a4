//! Derivative-free optimisation for the calibration: pure Rust, deterministic given a seed,
//! no I/O.
//!
//! - [`bayes_minimize`] ([`bayes`]): Bayesian optimisation after Brochu, Cora & de Freitas
//!   (2010), "A tutorial on Bayesian optimization of expensive cost functions": a
//!   Gaussian-process surrogate ([`gp`], Matérn-5/2 ARD, hyperparameters by maximum
//!   marginal likelihood) and expected improvement as the acquisition function. For a few
//!   parameters and a budget of tens of evaluations (the open loop's u_acc and t1).
//! - [`pattern_search`] ([`pattern`]): generalised pattern search (GPS, positive basis 2N)
//!   as Matlab's `patternsearch`, with a cache of evaluated mesh points. For the reflex
//!   gains kp, kd and u_des,dec.
//! - [`rng`]: our own seeded generator (SplitMix64), Latin hypercube and a low-discrepancy
//!   sequence.
//!
//! Both optimisers work in coordinates scaled to the bounds (`[0, 1]` per parameter), so
//! parameters of very different magnitude are treated alike, and both return an
//! [`OptimResult`] with the full history of evaluations in order.
//!
//! Errors: a failing callback (`Err(e)`) stops the search at once and is returned as
//! [`OptimError::Callback`]`(e)`; invalid bounds, start points or options are refused
//! before any evaluation ([`OptimError::InvalidBounds`], [`OptimError::InvalidArgument`]);
//! a callback that never returned a finite value gives [`OptimError::NoFiniteValue`].
//! Non-finite values (NaN, ±∞) from the callback are not errors: they mark failed points
//! (each optimiser documents how it treats them) and stay in the history as returned.

pub mod bayes;
pub mod gp;
pub mod pattern;
pub mod problems;
pub mod rng;

pub use bayes::{bayes_minimize, expected_improvement, BayesOptions};
pub use pattern::{pattern_search, PatternOptions};

use std::fmt;

/// The outcome of a minimisation.
#[derive(Clone, Debug, PartialEq)]
pub struct OptimResult {
    /// The best point evaluated (lowest finite value), in the caller's coordinates.
    pub x: Vec<f64>,
    /// The value at `x`.
    pub f: f64,
    /// Number of calls of the callback actually made (cache hits not counted).
    pub evaluations: usize,
    /// Every evaluation in order: the point and the value the callback returned (a
    /// non-finite value is kept as returned).
    pub history: Vec<(Vec<f64>, f64)>,
    /// Why the search stopped, in words.
    pub stop: String,
}

/// Why a minimisation failed.
#[derive(Clone, Debug, PartialEq)]
pub enum OptimError<E> {
    /// The callback returned this error; the search stopped there.
    Callback(E),
    /// The bounds are unusable (empty, non-finite, or lower ≥ upper): which and why.
    InvalidBounds(String),
    /// A start point or an option is unusable: which and why.
    InvalidArgument(String),
    /// The callback never returned a finite value.
    NoFiniteValue {
        /// Number of evaluations made.
        evaluations: usize,
    },
}

impl<E: fmt::Display> fmt::Display for OptimError<E> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            OptimError::Callback(e) => write!(f, "cost function failed: {e}"),
            OptimError::InvalidBounds(s) => write!(f, "invalid bounds: {s}"),
            OptimError::InvalidArgument(s) => write!(f, "invalid argument: {s}"),
            OptimError::NoFiniteValue { evaluations } => write!(
                f,
                "the cost function returned no finite value in {evaluations} evaluations"
            ),
        }
    }
}

impl<E: std::error::Error + 'static> std::error::Error for OptimError<E> {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            OptimError::Callback(e) => Some(e),
            _ => None,
        }
    }
}

/// Checks bounds: at least one, each finite with lower < upper.
pub(crate) fn validate_bounds(bounds: &[(f64, f64)]) -> Result<(), String> {
    if bounds.is_empty() {
        return Err("no parameters (empty bounds)".into());
    }
    for (i, &(lo, hi)) in bounds.iter().enumerate() {
        if !lo.is_finite() || !hi.is_finite() {
            return Err(format!("parameter {i}: bounds ({lo}, {hi}) are not finite"));
        }
        if !(lo < hi) {
            return Err(format!(
                "parameter {i}: lower bound {lo} is not below upper bound {hi}"
            ));
        }
        if !(hi - lo).is_finite() {
            return Err(format!("parameter {i}: width of ({lo}, {hi}) overflows"));
        }
    }
    Ok(())
}

/// Checks a start point's dimension and finiteness; returns it projected into the box.
pub(crate) fn validate_point(
    what: &str,
    x: &[f64],
    bounds: &[(f64, f64)],
) -> Result<Vec<f64>, String> {
    if x.len() != bounds.len() {
        return Err(format!(
            "{what} has {} coordinates, the bounds {}",
            x.len(),
            bounds.len()
        ));
    }
    if let Some(i) = x.iter().position(|v| !v.is_finite()) {
        return Err(format!("{what}: coordinate {i} is {}", x[i]));
    }
    Ok(x.iter()
        .zip(bounds)
        .map(|(&v, &(lo, hi))| v.clamp(lo, hi))
        .collect())
}

/// Caller coordinates → unit box.
pub(crate) fn to_unit(x: &[f64], bounds: &[(f64, f64)]) -> Vec<f64> {
    x.iter()
        .zip(bounds)
        .map(|(&v, &(lo, hi))| ((v - lo) / (hi - lo)).clamp(0.0, 1.0))
        .collect()
}

/// Unit box → caller coordinates (exactly `lo` at 0 and `hi` at 1).
pub(crate) fn from_unit(u: &[f64], bounds: &[(f64, f64)]) -> Vec<f64> {
    u.iter()
        .zip(bounds)
        .map(|(&s, &(lo, hi))| {
            if s <= 0.0 {
                lo
            } else if s >= 1.0 {
                hi
            } else {
                (lo + s * (hi - lo)).clamp(lo, hi)
            }
        })
        .collect()
}

/// The finite minimum of a history: index and value.
pub(crate) fn best_finite(history: &[(Vec<f64>, f64)]) -> Option<(usize, f64)> {
    let mut best: Option<(usize, f64)> = None;
    for (i, (_, f)) in history.iter().enumerate() {
        if f.is_finite() && best.map_or(true, |(_, b)| *f < b) {
            best = Some((i, *f));
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bounds_validation_names_the_parameter() {
        assert!(validate_bounds(&[(0.0, 1.0), (-2.0, 3.0)]).is_ok());
        assert!(validate_bounds(&[]).is_err());
        let e = validate_bounds(&[(0.0, 1.0), (1.0, 1.0)]).unwrap_err();
        assert!(e.contains("parameter 1"), "{e}");
        assert!(validate_bounds(&[(f64::NAN, 1.0)]).is_err());
        assert!(validate_bounds(&[(0.0, f64::INFINITY)]).is_err());
        assert!(validate_bounds(&[(-f64::MAX, f64::MAX)]).is_err());
    }

    #[test]
    fn unit_scaling_round_trips_and_hits_the_bounds_exactly() {
        let b = [(0.1, 0.7), (-3.0, 5.0)];
        let x = [0.25, 1.0];
        let u = to_unit(&x, &b);
        let back = from_unit(&u, &b);
        assert!((back[0] - x[0]).abs() < 1e-15 && (back[1] - x[1]).abs() < 1e-15);
        assert_eq!(from_unit(&[0.0, 1.0], &b), vec![0.1, 5.0]);
        assert_eq!(
            validate_point("x0", &[2.0, -9.0], &b).unwrap(),
            vec![0.7, -3.0]
        );
        assert!(validate_point("x0", &[0.2], &b).is_err());
        assert!(validate_point("x0", &[0.2, f64::NAN], &b).is_err());
    }
}
