//! Gaussian-process regression: the surrogate of the Bayesian optimisation (Rasmussen &
//! Williams 2006, "Gaussian Processes for Machine Learning", Algorithm 2.1 and eq. 4.17).
//!
//! Design:
//! - Zero prior mean (the caller standardises the data), Matérn-5/2 kernel with automatic
//!   relevance determination: `k(x, x') = σf² (1 + √5 r + 5r²/3) exp(−√5 r)`,
//!   `r² = Σ_i ((x_i − x'_i)/ℓ_i)²`, plus a noise (nugget) variance σn² on the diagonal.
//!   Matérn-5/2 rather than the squared exponential: twice differentiable, not analytic,
//!   the usual choice for costs from simulations (Snoek et al. 2012).
//! - Cholesky of `K + σn² I` with `nalgebra`; when it fails (near-duplicate points, long
//!   length scales) a jitter of 1e-10·σf², then ×100 up to 1e-4·σf², is added and
//!   recorded ([`Gp::jitter`]); beyond that [`GpError::NotPositiveDefinite`].
//! - Posterior mean `k*ᵀ α`, latent variance `k** − vᵀv` with `L v = k*` (clamped ≥ 0);
//!   log marginal likelihood `−½ yᵀα − Σ ln L_ii − n/2 ln 2π`.
//! - Hyperparameters by maximum marginal likelihood ([`fit_ml`]): σf² is profiled out
//!   (for `K = σf² (R + g I)` its maximiser is `yᵀ(R + gI)⁻¹y / n`), so the search is over
//!   the log length scales and the log noise ratio `g = σn²/σf²` only, inside a box, by
//!   multi-start pattern search (warm start, a default start and seeded random starts).

use super::pattern::{pattern_search, PatternOptions};
use super::rng::SplitMix64;
use nalgebra::{DMatrix, DVector};
use std::convert::Infallible;

/// Hyperparameters of the Matérn-5/2 ARD kernel and the noise.
#[derive(Clone, Debug, PartialEq)]
pub struct GpHyper {
    /// Length scale per input dimension (> 0).
    pub length_scales: Vec<f64>,
    /// Signal variance σf² (> 0).
    pub signal_var: f64,
    /// Noise (nugget) variance σn² (≥ 0).
    pub noise_var: f64,
}

/// Why a Gaussian process could not be built.
#[derive(Clone, Debug, PartialEq)]
pub enum GpError {
    /// No training data.
    Empty,
    /// Points of different dimensions, or a dimension other than the length scales'.
    Dimension,
    /// A non-finite coordinate or value.
    NonFinite,
    /// A length scale or variance not positive and finite.
    InvalidHyper,
    /// The covariance matrix stayed indefinite with the largest jitter.
    NotPositiveDefinite,
}

impl std::fmt::Display for GpError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let s = match self {
            GpError::Empty => "no training data",
            GpError::Dimension => "inconsistent dimensions",
            GpError::NonFinite => "non-finite training data",
            GpError::InvalidHyper => "hyperparameters must be positive and finite",
            GpError::NotPositiveDefinite => "covariance not positive definite even with jitter",
        };
        f.write_str(s)
    }
}

impl std::error::Error for GpError {}

/// The Matérn-5/2 correlation at scaled distance `r` (1 at r = 0).
pub fn matern52(r: f64) -> f64 {
    let s = 5f64.sqrt() * r;
    (1.0 + s + s * s / 3.0) * (-s).exp()
}

/// A Gaussian process conditioned on training data.
#[derive(Clone, Debug)]
pub struct Gp {
    x: Vec<Vec<f64>>,
    hyper: GpHyper,
    /// Lower Cholesky factor of K + (σn² + jitter) I.
    l: DMatrix<f64>,
    alpha: DVector<f64>,
    jitter: f64,
    lml: f64,
}

fn kernel(a: &[f64], b: &[f64], h: &GpHyper) -> f64 {
    let r2: f64 = a
        .iter()
        .zip(b)
        .zip(&h.length_scales)
        .map(|((p, q), l)| ((p - q) / l).powi(2))
        .sum();
    h.signal_var * matern52(r2.sqrt())
}

const JITTERS: [f64; 5] = [0.0, 1e-10, 1e-8, 1e-6, 1e-4];

impl Gp {
    /// Conditions the process with hyperparameters `hyper` on points `x` and values `y`.
    pub fn fit(x: &[Vec<f64>], y: &[f64], hyper: &GpHyper) -> Result<Gp, GpError> {
        let n = x.len();
        if n == 0 {
            return Err(GpError::Empty);
        }
        let d = hyper.length_scales.len();
        if y.len() != n || x.iter().any(|p| p.len() != d) {
            return Err(GpError::Dimension);
        }
        if y.iter().any(|v| !v.is_finite()) || x.iter().flatten().any(|v| !v.is_finite()) {
            return Err(GpError::NonFinite);
        }
        let pos = |v: f64| v.is_finite() && v > 0.0;
        let valid = pos(hyper.signal_var)
            && hyper.noise_var >= 0.0
            && hyper.noise_var.is_finite()
            && hyper.length_scales.iter().all(|&l| pos(l));
        if !valid {
            return Err(GpError::InvalidHyper);
        }
        let mut k = DMatrix::<f64>::zeros(n, n);
        for i in 0..n {
            for j in 0..i {
                let v = kernel(&x[i], &x[j], hyper);
                k[(i, j)] = v;
                k[(j, i)] = v;
            }
        }
        let yv = DVector::from_column_slice(y);
        for &rel in &JITTERS {
            let jitter = rel * hyper.signal_var;
            let mut m = k.clone();
            for i in 0..n {
                m[(i, i)] = hyper.signal_var + hyper.noise_var + jitter;
            }
            let Some(chol) = m.cholesky() else { continue };
            let alpha = chol.solve(&yv);
            let l = chol.unpack();
            let logdet_half: f64 = (0..n).map(|i| l[(i, i)].ln()).sum();
            let lml = -0.5 * yv.dot(&alpha)
                - logdet_half
                - 0.5 * n as f64 * (2.0 * std::f64::consts::PI).ln();
            if !lml.is_finite() || alpha.iter().any(|v| !v.is_finite()) {
                continue;
            }
            return Ok(Gp {
                x: x.to_vec(),
                hyper: hyper.clone(),
                l,
                alpha,
                jitter,
                lml,
            });
        }
        Err(GpError::NotPositiveDefinite)
    }

    /// Posterior mean and latent variance (without the noise) at `x` (of the training
    /// dimension; extra coordinates are ignored, missing ones taken as 0).
    pub fn predict(&self, x: &[f64]) -> (f64, f64) {
        let n = self.x.len();
        let mut v: Vec<f64> = self.x.iter().map(|p| kernel(p, x, &self.hyper)).collect();
        let mean: f64 = v.iter().zip(self.alpha.iter()).map(|(a, b)| a * b).sum();
        // Forward substitution L v = k*, in place.
        for i in 0..n {
            let mut s = v[i];
            for j in 0..i {
                s -= self.l[(i, j)] * v[j];
            }
            v[i] = s / self.l[(i, i)];
        }
        let var = self.hyper.signal_var - v.iter().map(|a| a * a).sum::<f64>();
        (mean, var.max(0.0))
    }

    /// Log marginal likelihood of the training values (with the jitter actually used).
    pub fn log_marginal_likelihood(&self) -> f64 {
        self.lml
    }

    /// The hyperparameters.
    pub fn hyper(&self) -> &GpHyper {
        &self.hyper
    }

    /// The jitter added to the diagonal to make the Cholesky succeed (0 normally).
    pub fn jitter(&self) -> f64 {
        self.jitter
    }

    /// Number of training points.
    pub fn len(&self) -> usize {
        self.x.len()
    }

    /// Whether there are no training points (never, for a fitted process).
    pub fn is_empty(&self) -> bool {
        self.x.is_empty()
    }
}

/// The box and effort of the marginal-likelihood search of [`fit_ml`].
#[derive(Clone, Debug, PartialEq)]
pub struct HyperSearch {
    /// Bounds of every length scale (inputs in the unit box: default 0.005 … 20).
    pub length_scale: (f64, f64),
    /// Bounds of the noise ratio σn²/σf² (default 1e-10 … 1e-2).
    pub noise_ratio: (f64, f64),
    /// Random starts besides the warm and the default start (default 2).
    pub random_starts: usize,
    /// Likelihood evaluations per start (default 150).
    pub evals_per_start: usize,
}

impl Default for HyperSearch {
    fn default() -> Self {
        HyperSearch {
            length_scale: (0.005, 20.0),
            noise_ratio: (1e-10, 1e-2),
            random_starts: 2,
            evals_per_start: 150,
        }
    }
}

/// Squared coordinate differences of every pair, per dimension (i > j, packed).
struct Pairs {
    n: usize,
    d: usize,
    diff2: Vec<f64>,
}

impl Pairs {
    fn new(x: &[Vec<f64>], d: usize) -> Self {
        let n = x.len();
        let mut diff2 = Vec::with_capacity(n * (n - 1) / 2 * d);
        for i in 0..n {
            for j in 0..i {
                for k in 0..d {
                    diff2.push((x[i][k] - x[j][k]).powi(2));
                }
            }
        }
        Pairs { n, d, diff2 }
    }

    /// Concentrated log likelihood at log length scales `theta[..d]` and log noise ratio
    /// `theta[d]`, with σf² profiled out; also returns that σf².
    fn concentrated(&self, theta: &[f64], y: &DVector<f64>) -> Option<(f64, f64)> {
        let (n, d) = (self.n, self.d);
        let inv_l2: Vec<f64> = theta[..d].iter().map(|t| (-2.0 * t).exp()).collect();
        let g = theta[d].exp();
        let mut r = DMatrix::<f64>::zeros(n, n);
        let mut p = 0;
        for i in 0..n {
            r[(i, i)] = 1.0 + g;
            for j in 0..i {
                let mut r2 = 0.0;
                for k in 0..d {
                    r2 += self.diff2[p + k] * inv_l2[k];
                }
                p += d;
                let v = matern52(r2.sqrt());
                r[(i, j)] = v;
                r[(j, i)] = v;
            }
        }
        let chol = r.cholesky()?;
        let alpha = chol.solve(y);
        // Floor: data all equal (zero after standardisation) make the profiled σf² zero.
        let s2 = (y.dot(&alpha) / n as f64).max(1e-12);
        let l = chol.l_dirty();
        let logdet_half: f64 = (0..n).map(|i| l[(i, i)].ln()).sum();
        let lml =
            -0.5 * n as f64 * (s2.ln() + 1.0 + (2.0 * std::f64::consts::PI).ln()) - logdet_half;
        (lml.is_finite() && s2 > 0.0).then_some((lml, s2))
    }
}

/// Fits the hyperparameters to `(x, y)` by maximum marginal likelihood (see the module
/// documentation) and returns the conditioned process. `warm`, if given, is the first
/// start (the previous fit, typically); random starts are drawn from `rng`.
pub fn fit_ml(
    x: &[Vec<f64>],
    y: &[f64],
    search: &HyperSearch,
    warm: Option<&GpHyper>,
    rng: &mut SplitMix64,
) -> Result<Gp, GpError> {
    let n = x.len();
    if n == 0 {
        return Err(GpError::Empty);
    }
    let d = x[0].len();
    if y.len() != n || x.iter().any(|p| p.len() != d) {
        return Err(GpError::Dimension);
    }
    if y.iter().any(|v| !v.is_finite()) || x.iter().flatten().any(|v| !v.is_finite()) {
        return Err(GpError::NonFinite);
    }
    let (ll, lh) = search.length_scale;
    let (gl, gh) = search.noise_ratio;
    if !(ll > 0.0 && ll < lh && lh.is_finite() && gl > 0.0 && gl < gh && gh.is_finite()) {
        return Err(GpError::InvalidHyper);
    }
    let mut bounds = vec![(ll.ln(), lh.ln()); d];
    bounds.push((gl.ln(), gh.ln()));
    let pairs = Pairs::new(x, d);
    let yv = DVector::from_column_slice(y);

    let mut starts: Vec<Vec<f64>> = Vec::new();
    if let Some(h) = warm {
        if h.length_scales.len() == d && h.signal_var > 0.0 && h.noise_var > 0.0 {
            let mut s: Vec<f64> = h.length_scales.iter().map(|l| l.ln()).collect();
            s.push((h.noise_var / h.signal_var).ln());
            if s.iter().all(|v| v.is_finite()) {
                starts.push(s);
            }
        }
    }
    let mut default: Vec<f64> = vec![0.3f64.ln(); d];
    default.push(1e-6f64.ln());
    starts.push(default);
    for _ in 0..search.random_starts {
        starts.push(
            bounds
                .iter()
                .map(|&(lo, hi)| lo + rng.uniform() * (hi - lo))
                .collect(),
        );
    }
    let opts = PatternOptions {
        initial_mesh: 0.1,
        min_mesh: 1e-3,
        max_evals: search.evals_per_start.max(1),
        ..Default::default()
    };
    let mut best: Option<(Vec<f64>, f64)> = None;
    for s in &starts {
        let cost = |t: &[f64]| -> Result<f64, Infallible> {
            Ok(pairs.concentrated(t, &yv).map_or(f64::NAN, |(l, _)| -l))
        };
        if let Ok(r) = pattern_search(cost, s, &bounds, &opts) {
            if best.as_ref().map_or(true, |b| r.f < b.1) {
                best = Some((r.x, r.f));
            }
        }
    }
    let hyper = match best.and_then(|(t, _)| pairs.concentrated(&t, &yv).map(|(_, s2)| (t, s2))) {
        Some((t, s2)) => GpHyper {
            length_scales: t[..d].iter().map(|v| v.exp()).collect(),
            signal_var: s2,
            noise_var: t[d].exp() * s2,
        },
        // No start gave a positive-definite matrix: a safe default, with jitter if need be.
        None => GpHyper {
            length_scales: vec![0.3; d],
            signal_var: 1.0,
            noise_var: gh,
        },
    };
    Gp::fit(x, y, &hyper)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn h1(l: f64, sf2: f64, sn2: f64) -> GpHyper {
        GpHyper {
            length_scales: vec![l],
            signal_var: sf2,
            noise_var: sn2,
        }
    }

    #[test]
    fn interpolates_noise_free_data_and_reverts_to_the_prior_far_away() {
        let x: Vec<Vec<f64>> = (0..7)
            .map(|i| vec![i as f64 / 6.0, (i * i) as f64 / 36.0])
            .collect();
        let y: Vec<f64> = x.iter().map(|p| (6.0 * p[0]).sin() + p[1]).collect();
        let nugget = 1e-10;
        let h = GpHyper {
            length_scales: vec![0.4, 0.7],
            signal_var: 1.5,
            noise_var: nugget,
        };
        let gp = Gp::fit(&x, &y, &h).unwrap();
        assert_eq!(gp.jitter(), 0.0);
        for (p, v) in x.iter().zip(&y) {
            let (m, s2) = gp.predict(p);
            assert!((m - v).abs() < 1e-6, "mean {m} vs {v}");
            assert!(s2 <= 2.0 * nugget + 1e-12, "variance {s2} at a data point");
        }
        let (m, s2) = gp.predict(&[40.0, -30.0]);
        assert!(m.abs() < 1e-12, "mean far away {m}");
        assert!((s2 - 1.5).abs() < 1e-12, "variance far away {s2}");
    }

    #[test]
    fn one_point_posterior_matches_the_hand_formula() {
        let (l, sf2, sn2, x1, y1, xs) = (0.5, 2.0, 0.1, 0.2, 1.3, 0.45);
        let gp = Gp::fit(&[vec![x1]], &[y1], &h1(l, sf2, sn2)).unwrap();
        let (m, v) = gp.predict(&[xs]);
        // r = 0.5, √5 r = 1.118034: k* = 2 (1 + 1.118034 + 0.416667) e^−1.118034 = 2 · 2.534701 · 0.326922
        let s = 5f64.sqrt() * 0.5;
        let ks = sf2 * (1.0 + s + s * s / 3.0) * (-s).exp();
        assert!((ks - 2.0 * 2.534_700_655 * 0.326_921_895).abs() < 1e-6);
        assert!((m - ks * y1 / (sf2 + sn2)).abs() < 1e-14);
        assert!((v - (sf2 - ks * ks / (sf2 + sn2))).abs() < 1e-14);
    }

    #[test]
    fn log_marginal_likelihood_of_two_points_matches_the_hand_value() {
        let (l, sf2, sn2) = (0.3, 1.7, 0.05);
        let x = [vec![0.1], vec![0.4]];
        let y = [0.8, -0.4];
        let gp = Gp::fit(&x, &y, &h1(l, sf2, sn2)).unwrap();
        // K = [[a, b], [b, a]], a = σf² + σn², b = σf² m(|0.3|/0.3) = σf² m(1)
        let a = sf2 + sn2;
        let b = sf2 * (1.0 + 5f64.sqrt() + 5.0 / 3.0) * (-(5f64.sqrt())).exp();
        let det = a * a - b * b;
        let quad = (a * y[0] * y[0] - 2.0 * b * y[0] * y[1] + a * y[1] * y[1]) / det;
        let want = -0.5 * quad - 0.5 * det.ln() - (2.0 * std::f64::consts::PI).ln();
        assert!((gp.log_marginal_likelihood() - want).abs() < 1e-12);
        // The numbers themselves: b = 1.7 · 0.523994 = 0.890790, lml = −2.68168…
        assert!((b - 0.890_790).abs() < 1e-5, "{b}");
        assert!((want + 2.681_68).abs() < 1e-4, "{want}");
    }

    #[test]
    fn duplicate_points_need_jitter_and_bad_input_is_refused() {
        let x = [vec![0.5], vec![0.5], vec![0.5]];
        let gp = Gp::fit(&x, &[1.0, 1.0, 1.0], &h1(0.3, 1.0, 0.0)).unwrap();
        assert!(gp.jitter() > 0.0);
        assert!((gp.predict(&[0.5]).0 - 1.0).abs() < 1e-6);
        assert_eq!(
            Gp::fit(&[], &[], &h1(0.3, 1.0, 0.0)).unwrap_err(),
            GpError::Empty
        );
        assert_eq!(
            Gp::fit(&[vec![0.1]], &[f64::NAN], &h1(0.3, 1.0, 0.0)).unwrap_err(),
            GpError::NonFinite
        );
        assert_eq!(
            Gp::fit(&[vec![0.1]], &[1.0], &h1(-0.3, 1.0, 0.0)).unwrap_err(),
            GpError::InvalidHyper
        );
        assert_eq!(
            Gp::fit(&[vec![0.1, 0.2]], &[1.0], &h1(0.3, 1.0, 0.0)).unwrap_err(),
            GpError::Dimension
        );
    }

    #[test]
    fn maximum_likelihood_recovers_a_plausible_length_scale_and_beats_fixed_guesses() {
        let mut rng = SplitMix64::new(5);
        // A function varying on a scale ~0.1 in x0 and not at all in x1.
        let x: Vec<Vec<f64>> = (0..30).map(|_| rng.unit_point(2)).collect();
        let y: Vec<f64> = x.iter().map(|p| (10.0 * p[0]).sin()).collect();
        let gp = fit_ml(&x, &y, &HyperSearch::default(), None, &mut rng).unwrap();
        let h = gp.hyper().clone();
        assert!(
            h.length_scales[0] > 0.05 && h.length_scales[0] < 0.6,
            "{h:?}"
        );
        assert!(h.length_scales[1] > 3.0 * h.length_scales[0], "{h:?}");
        for guess in [0.05, 0.3, 2.0] {
            let g = GpHyper {
                length_scales: vec![guess, guess],
                signal_var: h.signal_var,
                noise_var: h.noise_var,
            };
            let other = Gp::fit(&x, &y, &g).unwrap();
            assert!(gp.log_marginal_likelihood() >= other.log_marginal_likelihood());
        }
        // Concentrated likelihood equals the full one at the profiled σf².
        let pairs = Pairs::new(&x, 2);
        let mut t: Vec<f64> = h.length_scales.iter().map(|l| l.ln()).collect();
        t.push((h.noise_var / h.signal_var).ln());
        let (c, s2) = pairs
            .concentrated(&t, &DVector::from_column_slice(&y))
            .unwrap();
        assert!((s2 - h.signal_var).abs() < 1e-9 * s2);
        assert!((c - gp.log_marginal_likelihood()).abs() < 1e-8);
    }
}
