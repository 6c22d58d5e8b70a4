//! The step loop of the explicit embedded Runge–Kutta pairs (Hairer, Nørsett & Wanner,
//! Solving ODEs I, §II.4 and the DOPRI5 code): first same as last, PI step-size control
//! with β = 0.04, and Hairer's stiffness test (h ρ, ρ = ‖f(y₁) − f(ỹ)‖ / ‖y₁ − ỹ‖ for a
//! point ỹ near y₁ at the same time, above a pair's threshold just inside its stability
//! boundary on the negative real axis, on 15 tests; every 10th step, and every step while
//! suspicious), counted only for ρ above [`STIFF_RATE`]. Allocation-free; the pairs are
//! `dopri5.rs` and `bs3.rs`.
//!
//! Departure from Hairer's test: the rate bound. Without it, the third-order pair, which
//! sits at its stability boundary through the stiff part of the reference flexion, handed
//! that part to the Rosenbrock fallback at ten times the cost.

use super::{next_step, Control, Outcome, Rhs, Stats};

/// The stiffness test counts only where ρ is above this [1/s]. Held at its stability
/// boundary an explicit pair is still cheaper than the Rosenbrock fallback (a Jacobian of
/// N + 1 evaluations and two stages per step) unless its steps are much shorter than the
/// fallback's: the reference flexion's antagonist fibres relax at up to 1600 /s, which
/// holds the pair at about 2 ms steps, where Rosenbrock would take steps of the same order
/// at seven times the evaluations per step.
const STIFF_RATE: f64 = 1e4;

/// An embedded explicit Runge–Kutta pair whose last stage is f at the new point (first
/// same as last), with its stage storage.
pub trait Pair<const N: usize>: Default {
    /// The controller's exponent 1 / (q + 1), q the order of the error estimate.
    const EXPONENT: f64;
    /// Hairer's stiffness threshold on h ρ.
    const STIFF: f64;
    /// Right-hand sides per step (f at the start is the last of the step before).
    const EVALS: u64;
    /// One step of size `hs` from `y`, `k1` = f(y): the new point `y1` and `k_end` =
    /// f(y1); false if an evaluation refused its point (the later ones are skipped).
    fn step(
        &mut self,
        f: &mut impl Rhs<N>,
        y: &[f64; N],
        k1: &[f64; N],
        hs: f64,
        y1: &mut [f64; N],
        k_end: &mut [f64; N],
    ) -> bool;
    /// The local error estimate of component `i` of the last step.
    fn error(&self, i: usize, k1: &[f64; N], k_end: &[f64; N], hs: f64) -> f64;
    /// h ρ of the last step for the stiffness test (0 when it cannot be had), counting
    /// any evaluation it takes in `stats`.
    fn stiffness(
        &mut self,
        f: &mut impl Rhs<N>,
        k1: &[f64; N],
        y1: &[f64; N],
        k_end: &[f64; N],
        hs: f64,
        stats: &mut Stats,
    ) -> f64;
}

/// The stage storage of a pair: `K` stage derivatives and one stage point.
pub struct Stages<const N: usize, const K: usize> {
    /// Stage derivatives (the pair's own numbering).
    pub(super) k: [[f64; N]; K],
    /// A stage point.
    pub(super) ys: [f64; N],
}

impl<const N: usize, const K: usize> Default for Stages<N, K> {
    fn default() -> Self {
        Self {
            k: [[0.0; N]; K],
            ys: [0.0; N],
        }
    }
}

/// h ‖ka − kb‖ / ‖ya − yb‖, or 0 where ya = yb.
pub(super) fn stiffness_ratio<const N: usize>(
    ya: &[f64; N],
    ka: &[f64; N],
    yb: &[f64; N],
    kb: &[f64; N],
    hs: f64,
) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for i in 0..N {
        num += (ka[i] - kb[i]) * (ka[i] - kb[i]);
        den += (ya[i] - yb[i]) * (ya[i] - yb[i]);
    }
    if den > 0.0 {
        hs * (num / den).sqrt()
    } else {
        0.0
    }
}

/// Advances `y` from `*t` toward `t_end` with pair `P`. Returns how it stopped; `*t`, `y`
/// and `*h` (the next step proposal) always hold the last accepted point. `fsal`: f(y) at
/// the start if known (else it is evaluated); on return f(y) at the end if it reached
/// `t_end`, else `None` (see [`super::integrate_with`]).
#[allow(clippy::too_many_arguments)]
pub fn integrate<const N: usize, P: Pair<N>>(
    f: &mut impl Rhs<N>,
    y: &mut [f64; N],
    t: &mut f64,
    t_end: f64,
    h: &mut f64,
    ctl: &Control,
    stats: &mut Stats,
    fsal: &mut Option<[f64; N]>,
) -> Outcome {
    let mut k1 = [0.0; N];
    match fsal.take() {
        Some(known) => k1 = known,
        None => {
            if !f.eval(y, &mut k1) {
                return Outcome::NonFinite;
            }
            stats.rhs += 1;
        }
    }
    let mut pair = P::default();
    let (mut y1, mut k_end) = ([0.0; N], [0.0; N]);
    let mut facold: f64 = 1e-4;
    let mut reject = false;
    let (mut iasti, mut nonsti) = (0u32, 0u32);
    let mut steps = 0usize;
    let mut h_prop = (*h).min(ctl.h_max);
    loop {
        let (hs, last) = match next_step(*t, t_end, h_prop, &mut steps, ctl) {
            Ok(step) => step,
            Err(out) => {
                if out == Outcome::Done {
                    *fsal = Some(k1);
                }
                return out;
            }
        };
        let ok = pair.step(f, y, &k1, hs, &mut y1, &mut k_end);
        stats.rhs += P::EVALS;
        if !ok {
            // an unphysical trial state: retry smaller
            stats.rejected += 1;
            h_prop = hs * 0.25;
            reject = true;
            continue;
        }
        let mut err = 0.0;
        for i in 0..N {
            let e = pair.error(i, &k1, &k_end, hs);
            let sc = ctl.atol + ctl.rtol * y[i].abs().max(y1[i].abs());
            err += (e / sc) * (e / sc);
        }
        let err = (err / N as f64).sqrt();
        if !err.is_finite() {
            stats.rejected += 1;
            h_prop = hs * 0.25;
            reject = true;
            continue;
        }
        let fac11 = err.powf(P::EXPONENT - 0.04 * 0.75);
        if err <= 1.0 {
            // accepted
            let fac = (fac11 / facold.powf(0.04) / 0.9).clamp(0.1, 5.0);
            let mut hnew = hs / fac;
            facold = err.max(1e-4);
            stats.steps += 1;
            // stiffness detection (Hairer): every 10th step or while suspicious
            if stats.steps % 10 == 0 || iasti > 0 {
                // a step this long counts as not stiff without the test (and the evaluation
                // it may cost): h ρ above STIFF_RATE hs would be beyond the pair's stability
                // boundary, which accepted steps pass only while the mode is negligible
                let h_rho = if hs * STIFF_RATE < P::STIFF {
                    pair.stiffness(f, &k1, &y1, &k_end, hs, stats)
                } else {
                    0.0
                };
                if h_rho > P::STIFF && h_rho > STIFF_RATE * hs {
                    nonsti = 0;
                    iasti += 1;
                } else {
                    nonsti += 1;
                    if nonsti == 6 {
                        iasti = 0;
                    }
                }
            }
            *y = y1;
            k1 = k_end;
            *t = if last { t_end } else { *t + hs };
            if reject {
                hnew = hnew.min(hs);
            }
            reject = false;
            hnew = hnew.min(ctl.h_max);
            // keep the untruncated proposal across a shortened last step
            *h = if last {
                hnew.max(h_prop.min(ctl.h_max))
            } else {
                hnew
            };
            h_prop = hnew;
            if iasti >= 15 {
                return Outcome::Stiff;
            }
        } else {
            stats.rejected += 1;
            h_prop = hs / (1.0 / 0.2f64).min(fac11 / 0.9);
            reject = true;
        }
    }
}

/// One stage point `ys = y + hs Σ_j a_j k_j`, the sum taken from 0 in the order of `a`. The
/// number of terms is a constant, so the loop over the state is unrolled and vectorised.
#[inline(always)]
pub(super) fn stage<const N: usize, const M: usize>(
    ys: &mut [f64; N],
    y: &[f64; N],
    hs: f64,
    a: [f64; M],
    k: [&[f64; N]; M],
) {
    for i in 0..N {
        let mut acc = 0.0;
        for j in 0..M {
            acc += a[j] * k[j][i];
        }
        ys[i] = y[i] + hs * acc;
    }
}
