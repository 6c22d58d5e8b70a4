//! Gaussian-process regression: the surrogate of the Bayesian optimisation (Rasmussen &
//! Williams 2006, "Gaussian Processes for Machine Learning", Algorithm 2.1 and eq. 4.17).
//!
//! Design:
//! - Zero prior mean (the caller standardises the data), Matérn-5/2 kernel with automatic
//!   relevance determination: `k(x, x') = σf² (1 + √5 r + 5r²/3) exp(−√5 r)`,
//!   `r² = Σ_i ((x_i − x'_i)/ℓ_i)²`, plus a noise (nugget) variance σn² on the diagonal.
//!   Matérn-5/2 rather than the squared exponential: twice differentiable, not analytic,
//!   the usual choice for costs from simulations (Snoek et al. 2012).
//! - Cholesky of `K + σn² I`, hand-written (row by row, every inner product over two
//!   contiguous rows) on flat row-major storage; when it fails (near-duplicate points,
//!   long length scales) a jitter of 1e-10·σf², then ×100 up to 1e-4·σf², is added and
//!   recorded ([`Gp::jitter`]); beyond that [`GpError::NotPositiveDefinite`].
//! - Posterior mean `k*ᵀ α`, latent variance `k** − vᵀv` with `L v = k*` (clamped ≥ 0);
//!   log marginal likelihood `−½ yᵀα − Σ ln L_ii − n/2 ln 2π`.
//! - Hyperparameters by maximum marginal likelihood: σf² is profiled out (for
//!   `K = σf² (R + g I)` its maximiser is `yᵀ(R + gI)⁻¹y / n`), so the search is over the
//!   log length scales and the log noise ratio `g = σn²/σf²` only, inside a box. [`fit_ml`]
//!   is the full search, from the warm start, a default start and seeded random starts;
//!   [`refit_ml`] the local one, from the warm start only (the cheap update after one
//!   more point). Each start is a projected quasi-Newton (BFGS) ascent on the analytic
//!   gradient (`∂ lml/∂θ = ½ Σ_ij (ααᵀ/σf² − R⁻¹)_ij ∂R_ij/∂θ`, about twice the cost of a
//!   likelihood: R⁻¹ from L⁻¹), stopped at a projected gradient below 1e-3 or a full
//!   step gaining below 1e-4.
//!
//! Cost (the Bayesian optimisation refits after every evaluation, thousands of times):
//! - Why quasi-Newton: measured along a growing 2-D design (n = 10 … 59, a point at a
//!   time; `cargo bench --bench optim` prints the quasi-Newton figures), the local
//!   quasi-Newton search takes 6.7 gradient evaluations per refit and ends at most 0.09
//!   below the full search's log likelihood, the full search 75 gradient evaluations
//!   (4 starts); a pattern search of the likelihood was measured at 37 evaluations per
//!   local refit (from a mesh of 0.02 of the box) ending up to 1.7 below, and 455 for the
//!   full search (mesh 0.1 down to 1e-3).
//! - The kernel's exponential is `exp_neg` (2 ulp, branch-free, so that the loops over
//!   pairs and points vectorise: the library `exp` took a quarter of the likelihood's time);
//!   the points are stored by coordinate, the pair differences by dimension, and the
//!   likelihood's workspace is reused (no allocation per evaluation). On this 2-core
//!   machine a likelihood costs 5, 25 and 50 µs at n = 20, 44 and 60 (the `nalgebra`
//!   version: 6–8, 29–35, 58–65 µs), with its gradient 10, 55, 105 µs. Most of the
//!   saving is in evaluating it 20 to 60 times less often, not in evaluating it faster.
//! - Predictions: `Gp::predict_many` for the acquisition's candidates (blocks of 32
//!   points, the forward substitution as updates of whole rows: 1.0 µs a point at
//!   n = 44), `predict_grad` with the gradients for its refinement (one forward and one
//!   back substitution).
//! - Not done: a rank-one update of the Cholesky factor when a point is added (the
//!   hyperparameters change at every refit, and the factorisation is a few per cent of an
//!   iteration); a cheap upper bound of the variance to skip candidates (the variance
//!   given the nearest point alone is far too loose with long length scales: three
//!   quarters of the candidates still needed the exact variance).

use super::rng::SplitMix64;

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
    (1.0 + s + s * s / 3.0) * exp_neg(s)
}

/// `e^(−s)` for `s ≥ 0` (NaN for NaN), to 2 ulp: `2^k e^ρ` with `k` the nearest integer
/// to `−s/ln 2`, ρ = −s − k ln 2 (ln 2 split in two parts, |ρ| ≤ 0.347) and e^ρ by its
/// Taylor polynomial to degree 12 (truncation below 2e-16); the scaling by 2^k built in
/// the exponent bits; 0 beyond s = 708 (e^(−s) < 3e-308). Branch-free, so the kernel's
/// loops vectorise (the library `exp` is a call per element).
#[inline]
pub(crate) fn exp_neg(s: f64) -> f64 {
    const LOG2E: f64 = std::f64::consts::LOG2_E;
    const LN2_HI: f64 = 0.693_147_180_369_123_8;
    const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
    // 1.5 · 2^52: adding it rounds to an integer held in the low mantissa bits.
    const MAGIC: f64 = 6_755_399_441_055_744.0;
    let under = s > 708.0;
    let x = -(if under { 708.0 } else { s });
    let shifted = x * LOG2E + MAGIC;
    let k = shifted - MAGIC;
    let rho = (x - k * LN2_HI) - k * LN2_LO;
    let mut p = 1.0 / 479_001_600.0;
    for c in [
        1.0 / 39_916_800.0,
        1.0 / 3_628_800.0,
        1.0 / 362_880.0,
        1.0 / 40_320.0,
        1.0 / 5_040.0,
        1.0 / 720.0,
        1.0 / 120.0,
        1.0 / 24.0,
        1.0 / 6.0,
        0.5,
        1.0,
        1.0,
    ] {
        p = p * rho + c;
    }
    let kb = shifted.to_bits().wrapping_sub(MAGIC.to_bits()) as i64;
    let v = p * f64::from_bits((kb.wrapping_add(1023) as u64) << 52);
    if under {
        0.0
    } else {
        v
    }
}

/// Dot product with four independent accumulators (lets the compiler pipeline and
/// vectorise what a single running sum serialises).
#[inline]
fn dot(a: &[f64], b: &[f64]) -> f64 {
    let n = a.len().min(b.len());
    let (a, b) = (&a[..n], &b[..n]);
    let (ca, cb) = (a.chunks_exact(4), b.chunks_exact(4));
    let (ra, rb) = (ca.remainder(), cb.remainder());
    let mut acc = [0.0f64; 4];
    for (x, y) in ca.zip(cb) {
        acc[0] += x[0] * y[0];
        acc[1] += x[1] * y[1];
        acc[2] += x[2] * y[2];
        acc[3] += x[3] * y[3];
    }
    let mut s = (acc[0] + acc[2]) + (acc[1] + acc[3]);
    for (x, y) in ra.iter().zip(rb) {
        s += x * y;
    }
    s
}

/// In-place Cholesky factorisation of the lower triangle of the row-major `n × n` matrix
/// `a` (row by row, Cholesky–Banachiewicz: every inner product runs over two contiguous
/// rows). The strict upper triangle is neither read nor written. False when a pivot is not
/// positive and finite.
fn cholesky_in_place(a: &mut [f64], n: usize) -> bool {
    for i in 0..n {
        let (done, rest) = a.split_at_mut(i * n);
        let row = &mut rest[..n];
        for j in 0..i {
            let lj = &done[j * n..j * n + j + 1];
            row[j] = (row[j] - dot(&row[..j], &lj[..j])) / lj[j];
        }
        let s = row[i] - dot(&row[..i], &row[..i]);
        if !(s > 0.0 && s.is_finite()) {
            return false;
        }
        row[i] = s.sqrt();
    }
    true
}

/// Forward substitution `L v = b` in place (`L` row-major lower, `n × n`).
#[inline]
fn forward_in_place(l: &[f64], n: usize, v: &mut [f64]) {
    for i in 0..n {
        let row = &l[i * n..i * n + i + 1];
        v[i] = (v[i] - dot(&row[..i], &v[..i])) / row[i];
    }
}

/// Back substitution `Lᵀ v = b` in place (`L` row-major lower: column sweeps over rows).
fn backward_in_place(l: &[f64], n: usize, v: &mut [f64]) {
    for i in (0..n).rev() {
        let row = &l[i * n..i * n + i + 1];
        let vi = v[i] / row[i];
        v[i] = vi;
        for (vj, lij) in v[..i].iter_mut().zip(&row[..i]) {
            *vj -= lij * vi;
        }
    }
}

/// A Gaussian process conditioned on training data.
///
/// Storage is flat: the points by coordinate (`d × n`, so a kernel row is a loop over
/// contiguous arrays) and the Cholesky factor `n × n` row-major (lower triangle).
#[derive(Clone, Debug)]
pub struct Gp {
    n: usize,
    d: usize,
    /// Coordinate k of point i at `xt[k n + i]`.
    xt: Vec<f64>,
    hyper: GpHyper,
    inv_l2: Vec<f64>,
    /// Lower Cholesky factor of K + (σn² + jitter) I, row-major, and its diagonal's
    /// reciprocals.
    l: Vec<f64>,
    inv_diag: Vec<f64>,
    alpha: Vec<f64>,
    jitter: f64,
    lml: f64,
}

const JITTERS: [f64; 5] = [0.0, 1e-10, 1e-8, 1e-6, 1e-4];

/// Points per block of `Gp::predict_many`.
pub(crate) const BATCH: usize = 32;

/// Validates the training data; returns the dimension.
fn check_data(x: &[Vec<f64>], y: &[f64], d: Option<usize>) -> Result<usize, GpError> {
    let n = x.len();
    if n == 0 {
        return Err(GpError::Empty);
    }
    let d = d.unwrap_or(x[0].len());
    if y.len() != n || x.iter().any(|p| p.len() != d) {
        return Err(GpError::Dimension);
    }
    if y.iter().any(|v| !v.is_finite()) || x.iter().flatten().any(|v| !v.is_finite()) {
        return Err(GpError::NonFinite);
    }
    Ok(d)
}

impl Gp {
    /// Conditions the process with hyperparameters `hyper` on points `x` and values `y`.
    pub fn fit(x: &[Vec<f64>], y: &[f64], hyper: &GpHyper) -> Result<Gp, GpError> {
        let d = check_data(x, y, Some(hyper.length_scales.len()))?;
        let n = x.len();
        let pos = |v: f64| v.is_finite() && v > 0.0;
        let valid = pos(hyper.signal_var)
            && hyper.noise_var >= 0.0
            && hyper.noise_var.is_finite()
            && hyper.length_scales.iter().all(|&l| pos(l));
        if !valid {
            return Err(GpError::InvalidHyper);
        }
        let xt: Vec<f64> = (0..d).flat_map(|k| x.iter().map(move |p| p[k])).collect();
        let inv_l2: Vec<f64> = hyper.length_scales.iter().map(|l| 1.0 / (l * l)).collect();
        let mut k = vec![0.0; n * n];
        for i in 0..n {
            let row = &mut k[i * n..i * n + i];
            for (kk, &w) in inv_l2.iter().enumerate() {
                let col = &xt[kk * n..kk * n + i];
                let q = xt[kk * n + i];
                for (r, &c) in row.iter_mut().zip(col) {
                    let t = c - q;
                    *r += t * t * w;
                }
            }
            for r in row.iter_mut() {
                *r = hyper.signal_var * matern52(r.sqrt());
            }
        }
        let mut l = vec![0.0; n * n];
        for &rel in &JITTERS {
            let jitter = rel * hyper.signal_var;
            for i in 0..n {
                l[i * n..i * n + i].copy_from_slice(&k[i * n..i * n + i]);
                l[i * n + i] = hyper.signal_var + hyper.noise_var + jitter;
            }
            if !cholesky_in_place(&mut l, n) {
                continue;
            }
            let mut alpha = y.to_vec();
            forward_in_place(&l, n, &mut alpha);
            let quad: f64 = alpha.iter().map(|v| v * v).sum();
            backward_in_place(&l, n, &mut alpha);
            let logdet_half: f64 = (0..n).map(|i| l[i * n + i].ln()).sum();
            let lml =
                -0.5 * quad - logdet_half - 0.5 * n as f64 * (2.0 * std::f64::consts::PI).ln();
            if !lml.is_finite() || alpha.iter().any(|v| !v.is_finite()) {
                continue;
            }
            let inv_diag = (0..n).map(|i| 1.0 / l[i * n + i]).collect();
            return Ok(Gp {
                n,
                d,
                xt,
                hyper: hyper.clone(),
                inv_l2,
                inv_diag,
                l,
                alpha,
                jitter,
                lml,
            });
        }
        Err(GpError::NotPositiveDefinite)
    }

    /// Cross-covariances `k(x_i, x)` into `k` (resized to n); returns the posterior mean.
    /// Coordinates of `x` beyond the training dimension are ignored, missing ones
    /// contribute no distance (as [`Gp::predict`]).
    #[inline]
    pub(crate) fn cross(&self, x: &[f64], k: &mut Vec<f64>) -> f64 {
        let n = self.n;
        k.clear();
        k.resize(n, 0.0);
        for (kk, (&w, &q)) in self.inv_l2.iter().zip(x).enumerate() {
            for (r, &c) in k.iter_mut().zip(&self.xt[kk * n..(kk + 1) * n]) {
                let t = c - q;
                *r += t * t * w;
            }
        }
        let sf2 = self.hyper.signal_var;
        for r in k.iter_mut() {
            *r = sf2 * matern52(r.sqrt());
        }
        dot(k, &self.alpha)
    }

    /// Latent posterior variance from the cross-covariances `k` of [`Gp::cross`]
    /// (overwritten by `L⁻¹ k`).
    #[inline]
    pub(crate) fn variance_from(&self, k: &mut [f64]) -> f64 {
        let n = self.n;
        for i in 0..n {
            let row = &self.l[i * n..i * n + i];
            k[i] = (k[i] - dot(row, &k[..i])) * self.inv_diag[i];
        }
        (self.hyper.signal_var - dot(k, k)).max(0.0)
    }

    /// Posterior mean and latent variance at `x` (of the training dimension) with their
    /// gradients with respect to `x` (into `dmean`, `dvar`); `work` is scratch. With
    /// `c_i = −σf² (5/3)(1 + s_i) e^(−s_i)` (s = √5 r), `∂k_i/∂x = c_i Λ⁻¹ (x − x_i)`;
    /// `∂μ = Σ α_i ∂k_i` and `∂σ² = −2 Σ β_i ∂k_i` with `β = K⁻¹ k*` (one forward and one
    /// back substitution).
    pub(crate) fn predict_grad(
        &self,
        x: &[f64],
        work: &mut Vec<f64>,
        dmean: &mut [f64],
        dvar: &mut [f64],
    ) -> (f64, f64) {
        let (n, d) = (self.n, self.d);
        work.clear();
        work.resize(3 * n, 0.0);
        let (k, rest) = work.split_at_mut(n);
        let (c, v) = rest.split_at_mut(n);
        for (kk, (&w, &q)) in self.inv_l2.iter().zip(x).enumerate() {
            for (r, &p) in k.iter_mut().zip(&self.xt[kk * n..(kk + 1) * n]) {
                let t = p - q;
                *r += t * t * w;
            }
        }
        let sf2 = self.hyper.signal_var;
        let sqrt5 = 5f64.sqrt();
        for (ki, ci) in k.iter_mut().zip(c.iter_mut()) {
            let s = sqrt5 * ki.sqrt();
            let e = exp_neg(s);
            *ki = sf2 * (1.0 + s + s * s / 3.0) * e;
            *ci = -sf2 * 5.0 / 3.0 * (1.0 + s) * e;
        }
        let mean = dot(k, &self.alpha);
        v.copy_from_slice(k);
        for i in 0..n {
            let row = &self.l[i * n..i * n + i];
            v[i] = (v[i] - dot(row, &v[..i])) * self.inv_diag[i];
        }
        let var = sf2 - dot(v, v);
        backward_in_place(&self.l, n, v);
        for kk in 0..d {
            let (w, q) = (self.inv_l2[kk], x.get(kk).copied().unwrap_or(0.0));
            let (mut gm, mut gv) = (0.0, 0.0);
            for i in 0..n {
                let t = c[i] * (q - self.xt[kk * n + i]) * w;
                gm += self.alpha[i] * t;
                gv += v[i] * t;
            }
            dmean[kk] = gm;
            dvar[kk] = if var > 0.0 { -2.0 * gv } else { 0.0 };
        }
        (mean, var.max(0.0))
    }

    /// Posterior means and latent variances at the `m` points `pts` (flat, `m × d`) into
    /// `out`, in blocks of [`BATCH`] points: the cross-covariances of a block as an
    /// `n × BATCH` matrix and the forward substitution `L V = K*` row by row, each row an
    /// update of all the block's columns at once (contiguous, no reductions: it
    /// vectorises, where one triangular solve per point is a chain of short dot
    /// products). `work` is scratch.
    pub(crate) fn predict_many(&self, pts: &[f64], out: &mut Vec<(f64, f64)>, work: &mut Vec<f64>) {
        let (n, d) = (self.n, self.d);
        let m = pts.len() / d;
        out.clear();
        work.clear();
        work.resize(n * BATCH + (2 + d) * BATCH, 0.0);
        let (v, acc) = work.split_at_mut(n * BATCH);
        let (mean, acc) = acc.split_at_mut(BATCH);
        let (var, pt) = acc.split_at_mut(BATCH);
        let sf2 = self.hyper.signal_var;
        for start in (0..m).step_by(BATCH) {
            let bs = BATCH.min(m - start);
            // The block by coordinate.
            for (b, p) in pts[start * d..(start + bs) * d].chunks_exact(d).enumerate() {
                for (kk, &c) in p.iter().enumerate() {
                    pt[kk * BATCH + b] = c;
                }
            }
            mean[..bs].fill(0.0);
            var[..bs].fill(0.0);
            for i in 0..n {
                let (done, rest) = v.split_at_mut(i * BATCH);
                let row = &mut rest[..bs];
                row.fill(0.0);
                for (kk, &w) in self.inv_l2.iter().enumerate() {
                    let q = self.xt[kk * n + i];
                    for (r, &c) in row.iter_mut().zip(&pt[kk * BATCH..kk * BATCH + bs]) {
                        let t = c - q;
                        *r += t * t * w;
                    }
                }
                for r in row.iter_mut() {
                    *r = sf2 * matern52(r.sqrt());
                }
                let a = self.alpha[i];
                for (mu, r) in mean[..bs].iter_mut().zip(row.iter()) {
                    *mu += a * r;
                }
                let li = &self.l[i * n..i * n + i];
                for (j, &lij) in li.iter().enumerate() {
                    let vj = &done[j * BATCH..j * BATCH + bs];
                    for (r, q) in row.iter_mut().zip(vj) {
                        *r -= lij * q;
                    }
                }
                let inv = self.inv_diag[i];
                for (s2, r) in var[..bs].iter_mut().zip(row.iter_mut()) {
                    *r *= inv;
                    *s2 += *r * *r;
                }
            }
            out.extend(
                mean[..bs]
                    .iter()
                    .zip(&var[..bs])
                    .map(|(&mu, &s2)| (mu, (sf2 - s2).max(0.0))),
            );
        }
    }

    /// Posterior mean and latent variance, with `k` as scratch (no allocation once it has
    /// grown to n).
    #[inline]
    pub(crate) fn predict_with(&self, x: &[f64], k: &mut Vec<f64>) -> (f64, f64) {
        let m = self.cross(x, k);
        (m, self.variance_from(k))
    }

    /// Posterior mean and latent variance (without the noise) at `x` (of the training
    /// dimension; extra coordinates are ignored, missing ones contribute no distance).
    pub fn predict(&self, x: &[f64]) -> (f64, f64) {
        let mut k = Vec::with_capacity(self.n);
        self.predict_with(x, &mut k)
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
        self.n
    }

    /// Whether there are no training points (never, for a fitted process).
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }
}

/// The box and effort of the marginal-likelihood search of [`fit_ml`] and [`refit_ml`].
#[derive(Clone, Debug, PartialEq)]
pub struct HyperSearch {
    /// Bounds of every length scale (inputs in the unit box: default 0.005 … 20).
    pub length_scale: (f64, f64),
    /// Bounds of the noise ratio σn²/σf² (default 1e-10 … 1e-2).
    pub noise_ratio: (f64, f64),
    /// Random starts of the full search besides the warm and the default start
    /// (default 2).
    pub random_starts: usize,
    /// Largest number of likelihood evaluations (each with the gradient) per start of the
    /// full search (default 150; a start typically converges in 5 to 30).
    pub evals_per_start: usize,
    /// Largest number of likelihood evaluations (each with the gradient) of the local
    /// search of [`refit_ml`] (default 40; it typically converges in 5 to 10).
    pub local_evals: usize,
    /// [`super::bayes_minimize`] runs the full multi-start search ([`fit_ml`]) on the
    /// first model and then every `full_every`-th iteration, the local search from the
    /// previous hyperparameters ([`refit_ml`]) in between (default 8; 0 or 1: the full
    /// search every iteration).
    pub full_every: usize,
}

impl Default for HyperSearch {
    fn default() -> Self {
        HyperSearch {
            length_scale: (0.005, 20.0),
            noise_ratio: (1e-10, 1e-2),
            random_starts: 2,
            evals_per_start: 150,
            local_evals: 40,
            full_every: 8,
        }
    }
}

impl HyperSearch {
    /// Checks the box.
    pub(crate) fn validate(&self) -> Result<(), String> {
        let (ll, lh) = self.length_scale;
        let (gl, gh) = self.noise_ratio;
        if !(ll > 0.0 && ll < lh && lh.is_finite() && gl > 0.0 && gl < gh && gh.is_finite()) {
            return Err(format!(
                "hyperparameter bounds: length scale {:?}, noise ratio {:?} must be positive, finite, increasing",
                self.length_scale, self.noise_ratio
            ));
        }
        Ok(())
    }

    /// The search box in log space: log length scales, then the log noise ratio.
    fn bounds(&self, d: usize) -> Vec<(f64, f64)> {
        let (ll, lh) = self.length_scale;
        let (gl, gh) = self.noise_ratio;
        let mut b = vec![(ll.ln(), lh.ln()); d];
        b.push((gl.ln(), gh.ln()));
        b
    }
}

/// Squared coordinate differences of every pair (i > j, packed row by row: pair (i, j) at
/// `i(i−1)/2 + j`), by dimension (`diff2[k np + p]`), and the workspace of the
/// concentrated likelihood and its gradient (no allocation per evaluation).
struct Pairs {
    n: usize,
    d: usize,
    np: usize,
    diff2: Vec<f64>,
    /// Per pair: the correlation, then (gradient) `fac` with
    /// `∂R_ij/∂θ_k = fac · diff2_k / ℓ_k²` (θ_k = ln ℓ_k), then `fac · W_ij`.
    packed: Vec<f64>,
    fac: Vec<f64>,
    /// The correlation matrix, then its Cholesky factor L (row-major, lower).
    r: Vec<f64>,
    /// L⁻¹, then R⁻¹ (lower triangles, row-major).
    inv: Vec<f64>,
    rinv: Vec<f64>,
    w: Vec<f64>,
    alpha: Vec<f64>,
}

// Likelihood evaluations (without, with the gradient) of this thread.
thread_local!(static EVALS: std::cell::Cell<(usize, usize)> = const { std::cell::Cell::new((0, 0)) });

/// Marginal-likelihood evaluations made on this thread so far (by [`fit_ml`],
/// [`refit_ml`] and so [`super::bayes_minimize`]): `(without, with the gradient)`. The
/// machine-independent measure of the hyperparameter searches' effort: read it before
/// and after a call (`cargo bench --bench optim` does).
pub fn likelihood_evaluations() -> (usize, usize) {
    EVALS.with(|c| c.get())
}

impl Pairs {
    fn new(x: &[Vec<f64>], d: usize) -> Self {
        let n = x.len();
        let np = n * n.saturating_sub(1) / 2;
        let mut diff2 = Vec::with_capacity(np * d);
        for k in 0..d {
            for i in 0..n {
                for j in 0..i {
                    diff2.push((x[i][k] - x[j][k]).powi(2));
                }
            }
        }
        Pairs {
            n,
            d,
            np,
            diff2,
            packed: vec![0.0; np],
            fac: Vec::new(),
            r: vec![0.0; n * n],
            inv: Vec::new(),
            rinv: Vec::new(),
            w: vec![0.0; n],
            alpha: vec![0.0; n],
        }
    }

    /// Builds R at `theta` (and the derivative factors with `grad`), factorises it and
    /// returns `(lml, σf²)` of the concentrated likelihood; `w = L⁻¹ y` is left in `self.w`.
    fn factor(&mut self, theta: &[f64], y: &[f64], grad: bool) -> Option<(f64, f64)> {
        EVALS.with(|c| {
            let (v, g) = c.get();
            c.set(if grad { (v, g + 1) } else { (v + 1, g) })
        });
        let (n, d, np) = (self.n, self.d, self.np);
        if theta.len() != d + 1 || theta.iter().any(|t| !t.is_finite()) {
            return None;
        }
        let g = theta[d].exp();
        let sqrt5 = 5f64.sqrt();
        // Scaled squared distances, then the correlations (and derivative factors): flat
        // loops over all pairs.
        let q = &mut self.packed;
        q.fill(0.0);
        for (k, t) in theta[..d].iter().enumerate() {
            let w = (-2.0 * t).exp();
            for (a, &v) in q.iter_mut().zip(&self.diff2[k * np..(k + 1) * np]) {
                *a += w * v;
            }
        }
        if grad {
            self.fac.resize(np, 0.0);
            for (a, f) in q.iter_mut().zip(self.fac.iter_mut()) {
                let s = sqrt5 * a.sqrt();
                let e = exp_neg(s);
                *a = (1.0 + s + s * s / 3.0) * e;
                *f = 5.0 / 3.0 * (1.0 + s) * e;
            }
        } else {
            for a in q.iter_mut() {
                *a = matern52(a.sqrt());
            }
        }
        let r = &mut self.r;
        for i in 0..n {
            let o = i * i.saturating_sub(1) / 2;
            r[i * n..i * n + i].copy_from_slice(&q[o..o + i]);
            r[i * n + i] = 1.0 + g;
        }
        if !cholesky_in_place(r, n) {
            return None;
        }
        let w = &mut self.w;
        w.copy_from_slice(y);
        forward_in_place(r, n, w);
        // Floor: data all equal (zero after standardisation) make the profiled σf² zero.
        let s2 = (dot(w, w) / n as f64).max(1e-12);
        let logdet_half: f64 = (0..n).map(|i| r[i * n + i].ln()).sum();
        let lml =
            -0.5 * n as f64 * (s2.ln() + 1.0 + (2.0 * std::f64::consts::PI).ln()) - logdet_half;
        (lml.is_finite() && s2 > 0.0).then_some((lml, s2))
    }

    /// Concentrated log likelihood at log length scales `theta[..d]` and log noise ratio
    /// `theta[d]`, with σf² profiled out; also returns that σf².
    fn concentrated(&mut self, theta: &[f64], y: &[f64]) -> Option<(f64, f64)> {
        self.factor(theta, y, false)
    }

    /// [`Pairs::concentrated`] and its gradient with respect to `theta` (into `grad`):
    /// `∂ lml/∂θ_k = ½ Σ_ij (α_i α_j/σf² − R⁻¹_ij) ∂R_ij/∂θ_k`, `α = R⁻¹ y`, with
    /// `∂R_ij/∂ ln ℓ_k = (5/3)(1 + s) e^(−s) (x_ik − x_jk)²/ℓ_k²` (s = √5 r) and
    /// `∂R/∂ ln g = g I`. Costs about three factorisations (R⁻¹ from L⁻¹).
    fn concentrated_grad(
        &mut self,
        theta: &[f64],
        y: &[f64],
        grad: &mut [f64],
    ) -> Option<(f64, f64)> {
        let (lml, s2) = self.factor(theta, y, true)?;
        let (n, d) = (self.n, self.d);
        let l = &self.r;
        // M = L⁻¹ row by row: M_ii = 1/L_ii, M_i,0..i = −(1/L_ii) Σ_k<i L_ik M_k,0..=k.
        let m = &mut self.inv;
        m.clear();
        m.resize(n * n, 0.0);
        for i in 0..n {
            let (done, rest) = m.split_at_mut(i * n);
            let row = &mut rest[..n];
            let li = &l[i * n..i * n + i + 1];
            let inv_d = 1.0 / li[i];
            for k in 0..i {
                let c = li[k];
                let mk = &done[k * n..k * n + k + 1];
                for (a, b) in row[..=k].iter_mut().zip(mk) {
                    *a += c * b;
                }
            }
            for a in row[..i].iter_mut() {
                *a *= -inv_d;
            }
            row[i] = inv_d;
        }
        // R⁻¹ = Mᵀ M = Σ_k m_kᵀ m_k (lower triangle), α = Mᵀ w.
        let ri = &mut self.rinv;
        ri.clear();
        ri.resize(n * n, 0.0);
        let alpha = &mut self.alpha;
        alpha.fill(0.0);
        for k in 0..n {
            let mk = &m[k * n..k * n + k + 1];
            let wk = self.w[k];
            for (a, b) in alpha[..=k].iter_mut().zip(mk) {
                *a += wk * b;
            }
            for (i, &mki) in mk.iter().enumerate() {
                let row = &mut ri[i * n..i * n + i + 1];
                for (a, b) in row.iter_mut().zip(&mk[..=i]) {
                    *a += mki * b;
                }
            }
        }
        let inv_s2 = 1.0 / s2;
        // fac · W per pair, then one dot product per length scale.
        let wf = &mut self.packed;
        let (mut diag_a, mut diag_r) = (0.0, 0.0);
        for i in 0..n {
            let o = i * i.saturating_sub(1) / 2;
            let ai = alpha[i] * inv_s2;
            let row = &ri[i * n..i * n + i + 1];
            for (((x, &rij), &aj), &f) in wf[o..o + i]
                .iter_mut()
                .zip(&row[..i])
                .zip(&alpha[..i])
                .zip(&self.fac[o..o + i])
            {
                *x = (ai * aj - rij) * f;
            }
            diag_a += ai * alpha[i];
            diag_r += row[i];
        }
        for k in 0..d {
            grad[k] =
                dot(wf, &self.diff2[k * self.np..(k + 1) * self.np]) * (-2.0 * theta[k]).exp();
        }
        grad[d] = 0.5 * theta[d].exp() * (diag_a - diag_r);
        grad[..=d]
            .iter()
            .all(|v| v.is_finite())
            .then_some((lml, s2))
    }
}

/// Minimises `phi` (value and gradient into its second argument; `None` where it is
/// undefined) over the box `bounds` from `x0` by projected quasi-Newton: BFGS on the
/// inverse Hessian restricted to the free variables (those not held at a bound by the
/// gradient), steps of at most `max_step` per coordinate, projection on the box and a
/// backtracking line search (Armijo, safeguarded quadratic interpolation). Stops when the
/// projected gradient is below `gtol` (max norm), a step gains no more than `ftol`,
/// the line search fails or after `max_evals` evaluations. Returns the last point, its
/// value and the evaluations made (None if `x0` failed).
pub(crate) fn quasi_newton(
    mut phi: impl FnMut(&[f64], &mut [f64]) -> Option<f64>,
    x0: &[f64],
    bounds: &[(f64, f64)],
    max_evals: usize,
    gtol: f64,
    ftol: f64,
    max_step: f64,
) -> Option<(Vec<f64>, f64, usize)> {
    let m = x0.len();
    let proj = |x: &mut [f64]| {
        for (v, &(lo, hi)) in x.iter_mut().zip(bounds) {
            *v = v.clamp(lo, hi);
        }
    };
    let mut x = x0.to_vec();
    proj(&mut x);
    let mut g = vec![0.0; m];
    let mut f = phi(&x, &mut g)?;
    let mut evals = 1;
    // Inverse Hessian approximation; `scale` is its initial multiple of I (None until the
    // first curvature pair is known).
    let mut h = vec![0.0; m * m];
    for i in 0..m {
        h[i * m + i] = 1.0;
    }
    let mut scale: Option<f64> = None;
    let (mut xn, mut gn, mut p) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
    let (mut sv, mut yv, mut hy) = (vec![0.0; m], vec![0.0; m], vec![0.0; m]);
    let mut free = vec![true; m];
    while evals < max_evals {
        let mut pg = 0.0f64;
        for i in 0..m {
            let (lo, hi) = bounds[i];
            let fi = !((x[i] <= lo && g[i] > 0.0) || (x[i] >= hi && g[i] < 0.0));
            if fi && !free[i] {
                // Released from a bound: no curvature known along it.
                for j in 0..m {
                    h[i * m + j] = 0.0;
                    h[j * m + i] = 0.0;
                }
                h[i * m + i] = scale.unwrap_or(1.0);
            }
            free[i] = fi;
            if fi {
                pg = pg.max(g[i].abs());
            }
        }
        if pg < gtol {
            break;
        }
        let direction = |h: &[f64], p: &mut [f64]| {
            for i in 0..m {
                p[i] = if free[i] {
                    -(0..m)
                        .filter(|&j| free[j])
                        .map(|j| h[i * m + j] * g[j])
                        .sum::<f64>()
                } else {
                    0.0
                };
            }
        };
        let mut accepted = None;
        let mut t = 1.0;
        for attempt in 0..2 {
            if attempt == 1 || {
                direction(&h, &mut p);
                dot(&p, &g) >= 0.0
            } {
                // Not a descent direction (rounding), or one that the box cuts down to an
                // ascent (the bound taking the variable that made it descend): restart
                // from the scaled identity.
                h.fill(0.0);
                for i in 0..m {
                    h[i * m + i] = scale.unwrap_or(1.0);
                }
                direction(&h, &mut p);
            }
            let big = p.iter().fold(0.0f64, |a, v| a.max(v.abs()));
            // Without curvature yet (H = I) the gradient's scale is arbitrary: a first
            // step of a tenth of `max_step` (measured on the likelihood from warm starts:
            // 5 % more evaluations with 0.05 or 0.3, 15 % more with 0.025).
            let limit = if scale.is_some() {
                max_step
            } else {
                0.1 * max_step
            };
            if big > limit {
                p.iter_mut().for_each(|v| *v *= limit / big);
            }
            t = 1.0;
            let mut cut = false;
            accepted = loop {
                for i in 0..m {
                    xn[i] = x[i] + t * p[i];
                }
                proj(&mut xn);
                let dec: f64 = (0..m).map(|i| g[i] * (xn[i] - x[i])).sum();
                if dec >= 0.0 {
                    cut = true;
                    break None;
                }
                let v = phi(&xn, &mut gn);
                evals += 1;
                if let Some(v) = v {
                    if v <= f + 1e-4 * dec {
                        break Some(v);
                    }
                }
                if evals >= max_evals || t < 1e-8 {
                    break None;
                }
                // Minimiser of the quadratic through f, the slope `dec/t` at 0 and v at t,
                // kept in [0.1 t, 0.5 t]; a tenth where phi is undefined.
                t *= match v {
                    Some(v) if v.is_finite() => {
                        let q = -dec / (2.0 * (v - f - dec));
                        if q.is_finite() {
                            q.clamp(0.1, 0.5)
                        } else {
                            0.5
                        }
                    }
                    _ => 0.1,
                };
            };
            if !(cut && attempt == 0) {
                break;
            }
        }
        let Some(fnew) = accepted else { break };
        let curved = scale.is_some();
        // BFGS update of the inverse Hessian (Nocedal & Wright eq. 6.17) on the free
        // variables only, the first one scaled by sᵀy/yᵀy (eq. 6.20).
        for i in 0..m {
            (sv[i], yv[i]) = if free[i] {
                (xn[i] - x[i], gn[i] - g[i])
            } else {
                (0.0, 0.0)
            };
        }
        let (sy, yy, ss) = (dot(&sv, &yv), dot(&yv, &yv), dot(&sv, &sv));
        if !(sy > 1e-12 * (yy * ss).sqrt() && sy > 0.0) && t == 1.0 {
            // No positive curvature along a full step (the function is concave there):
            // longer steps next time.
            h.iter_mut().for_each(|v| *v *= 4.0);
        } else if sy > 1e-12 * (yy * ss).sqrt() && sy > 0.0 {
            if scale.is_none() {
                let c = sy / yy;
                h.iter_mut().for_each(|v| *v *= c);
                scale = Some(c);
            }
            let rho = 1.0 / sy;
            for i in 0..m {
                hy[i] = (0..m).map(|j| h[i * m + j] * yv[j]).sum();
            }
            let yhy = dot(&yv, &hy);
            for i in 0..m {
                for j in 0..m {
                    h[i * m + j] += -rho * (hy[i] * sv[j] + sv[i] * hy[j])
                        + (rho * rho * yhy + rho) * sv[i] * sv[j];
                }
            }
        }
        // The gain test only for a full quasi-Newton step: a short or first step says
        // little about what is left.
        let newton_step = t == 1.0 && curved;
        let gain = f - fnew;
        x.copy_from_slice(&xn);
        g.copy_from_slice(&gn);
        f = fnew;
        if gain <= ftol && newton_step {
            break;
        }
    }
    Some((x, f, evals))
}

/// Log-space coordinates of valid hyperparameters of dimension `d` (None otherwise).
fn theta_of(h: &GpHyper, d: usize) -> Option<Vec<f64>> {
    if h.length_scales.len() != d || !(h.signal_var > 0.0 && h.noise_var > 0.0) {
        return None;
    }
    let mut s: Vec<f64> = h.length_scales.iter().map(|l| l.ln()).collect();
    s.push((h.noise_var / h.signal_var).ln());
    s.iter().all(|v| v.is_finite()).then_some(s)
}

/// Local maximisations of the concentrated likelihood from `starts` (quasi-Newton with
/// the analytic gradient), at most `max_evals` likelihood evaluations each; the process
/// at the best optimum found.
fn search_ml(
    x: &[Vec<f64>],
    y: &[f64],
    search: &HyperSearch,
    starts: &[Vec<f64>],
    max_evals: usize,
) -> Result<Gp, GpError> {
    let d = x[0].len();
    let bounds = search.bounds(d);
    let mut pairs = Pairs::new(x, d);
    let mut best: Option<(Vec<f64>, f64)> = None;
    for s in starts {
        let phi = |t: &[f64], g: &mut [f64]| {
            let (l, _) = pairs.concentrated_grad(t, y, g)?;
            g.iter_mut().for_each(|v| *v = -*v);
            Some(-l)
        };
        let found = quasi_newton(phi, s, &bounds, max_evals.max(1), GRAD_TOL, GAIN_TOL, 2.0)
            .map(|(t, f, _)| (t, f));
        if let Some((t, f)) = found {
            if best.as_ref().map_or(true, |b| f < b.1) {
                best = Some((t, f));
            }
        }
    }
    let hyper = match best.and_then(|(t, _)| pairs.concentrated(&t, y).map(|(_, s2)| (t, s2))) {
        Some((t, s2)) => GpHyper {
            length_scales: t[..d].iter().map(|v| v.exp()).collect(),
            signal_var: s2,
            noise_var: t[d].exp() * s2,
        },
        // No start gave a positive-definite matrix: a safe default, with jitter if need be.
        None => GpHyper {
            length_scales: vec![0.3; d],
            signal_var: 1.0,
            noise_var: search.noise_ratio.1,
        },
    };
    Gp::fit(x, y, &hyper)
}

/// Convergence of the quasi-Newton likelihood search: largest projected gradient of the
/// log likelihood per unit of log hyperparameter.
const GRAD_TOL: f64 = 1e-3;

/// ... or when a step gained at most this much log likelihood (a likelihood ratio of
/// 1.001: hyperparameters that close are equally plausible).
const GAIN_TOL: f64 = 1e-4;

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
    let d = check_data(x, y, None)?;
    search.validate().map_err(|_| GpError::InvalidHyper)?;
    let bounds = search.bounds(d);
    let mut starts: Vec<Vec<f64>> = Vec::new();
    if let Some(s) = warm.and_then(|h| theta_of(h, d)) {
        starts.push(s);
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
    search_ml(x, y, search, &starts, search.evals_per_start)
}

/// Refits the hyperparameters by a local search of the marginal likelihood from `warm`
/// only (at most [`HyperSearch::local_evals`] likelihood evaluations): the cheap update
/// after one more point. Without a usable `warm` (wrong dimension, zero
/// noise) it is [`fit_ml`].
pub fn refit_ml(
    x: &[Vec<f64>],
    y: &[f64],
    search: &HyperSearch,
    warm: Option<&GpHyper>,
    rng: &mut SplitMix64,
) -> Result<Gp, GpError> {
    let d = check_data(x, y, None)?;
    search.validate().map_err(|_| GpError::InvalidHyper)?;
    let Some(start) = warm.and_then(|h| theta_of(h, d)) else {
        return fit_ml(x, y, search, warm, rng);
    };
    search_ml(x, y, search, &[start], search.local_evals)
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
        let mut pairs = Pairs::new(&x, 2);
        let mut t: Vec<f64> = h.length_scales.iter().map(|l| l.ln()).collect();
        t.push((h.noise_var / h.signal_var).ln());
        let (c, s2) = pairs.concentrated(&t, &y).unwrap();
        assert!((s2 - h.signal_var).abs() < 1e-9 * s2);
        assert!((c - gp.log_marginal_likelihood()).abs() < 1e-8);
    }

    #[test]
    fn exp_neg_matches_the_library_exp_to_two_ulp() {
        let mut worst = 0.0f64;
        let mut s = 0.0;
        while s < 708.0 {
            for v in [s, s * 1.000_000_1 + 1e-9] {
                let (got, want) = (exp_neg(v), (-v).exp());
                worst = worst.max((got - want).abs() / want);
            }
            s = s * 1.001 + 1e-4;
        }
        assert!(worst < 4.5e-16, "largest relative error {worst:e}");
        assert_eq!(exp_neg(0.0), 1.0);
        assert_eq!(exp_neg(709.0), 0.0);
        assert_eq!(exp_neg(f64::INFINITY), 0.0);
        assert!(exp_neg(f64::NAN).is_nan());
    }

    #[test]
    fn prediction_gradients_match_central_differences() {
        let mut rng = SplitMix64::new(12);
        let x: Vec<Vec<f64>> = (0..15).map(|_| rng.unit_point(2)).collect();
        let y: Vec<f64> = x.iter().map(|p| (5.0 * p[0]).cos() * p[1]).collect();
        let h = GpHyper {
            length_scales: vec![0.3, 0.5],
            signal_var: 1.3,
            noise_var: 1e-6,
        };
        let gp = Gp::fit(&x, &y, &h).unwrap();
        let mut work = Vec::new();
        for _ in 0..10 {
            let u = rng.unit_point(2);
            let (mut dm, mut dv) = ([0.0; 2], [0.0; 2]);
            let (m, v) = gp.predict_grad(&u, &mut work, &mut dm, &mut dv);
            let (m0, v0) = gp.predict(&u);
            assert!((m - m0).abs() < 1e-12 && (v - v0).abs() < 1e-12);
            for k in 0..2 {
                let e = 1e-6;
                let (mut up, mut um) = (u.clone(), u.clone());
                up[k] += e;
                um[k] -= e;
                let (mp, vp) = gp.predict(&up);
                let (mm, vm) = gp.predict(&um);
                let (fm, fv) = ((mp - mm) / (2.0 * e), (vp - vm) / (2.0 * e));
                assert!(
                    (dm[k] - fm).abs() < 1e-6 * fm.abs().max(1.0),
                    "{} vs {fm}",
                    dm[k]
                );
                assert!(
                    (dv[k] - fv).abs() < 1e-6 * fv.abs().max(1.0),
                    "{} vs {fv}",
                    dv[k]
                );
            }
        }
    }

    #[test]
    fn likelihood_gradient_matches_central_differences() {
        let mut rng = SplitMix64::new(8);
        for d in [1usize, 2, 3] {
            let x: Vec<Vec<f64>> = (0..17).map(|_| rng.unit_point(d)).collect();
            let y: Vec<f64> = x
                .iter()
                .map(|p| (4.0 * p[0]).sin() + p.iter().sum::<f64>() + 0.01 * rng.normal())
                .collect();
            let mut pairs = Pairs::new(&x, d);
            for theta in [vec![-1.2, 0.3, -0.5, -4.0], vec![0.4, -2.0, -1.0, -12.0]] {
                let mut t: Vec<f64> = theta[..d].to_vec();
                t.push(theta[3]);
                let mut g = vec![0.0; d + 1];
                let (l, s2) = pairs.concentrated_grad(&t, &y, &mut g).unwrap();
                let (l0, s20) = pairs.concentrated(&t, &y).unwrap();
                assert!((l - l0).abs() < 1e-12 * l0.abs().max(1.0) && s2 == s20);
                for k in 0..=d {
                    let h = 1e-5;
                    let (mut tp, mut tm) = (t.clone(), t.clone());
                    tp[k] += h;
                    tm[k] -= h;
                    let fd = (pairs.concentrated(&tp, &y).unwrap().0
                        - pairs.concentrated(&tm, &y).unwrap().0)
                        / (2.0 * h);
                    assert!(
                        (g[k] - fd).abs() < 1e-5 * fd.abs().max(1.0),
                        "d {d}, θ {t:?}, k {k}: analytic {} vs differences {fd}",
                        g[k]
                    );
                }
            }
        }
    }
}
