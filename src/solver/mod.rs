//! Integrators for the plant: an explicit Dormand–Prince 5(4) for the normal, mildly stiff
//! movement, and a linearly implicit Rosenbrock 2(3) (ode23s) to fall back on where the
//! explicit method detects stiffness or cannot advance. Both work on fixed-size arrays and
//! allocate nothing per step; both integrate an autonomous system over an interval on which
//! the inputs are held, so a jump of an input at an interval boundary is met exactly.

pub mod dopri5;
pub mod rosenbrock;

/// A right-hand side ẏ = f(y); returns false when `y` is unphysical or the result is not
/// finite, so the integrator retries with a smaller step.
pub trait Rhs<const N: usize> {
    /// Writes f(y) into `dy`.
    fn eval(&mut self, y: &[f64; N], dy: &mut [f64; N]) -> bool;
}

impl<const N: usize, F: FnMut(&[f64; N], &mut [f64; N]) -> bool> Rhs<N> for F {
    fn eval(&mut self, y: &[f64; N], dy: &mut [f64; N]) -> bool {
        self(y, dy)
    }
}

/// Which integrator to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Dopri5, falling back to Rosenbrock for the rest of an interval where Dopri5 detects
    /// stiffness or fails.
    #[default]
    Auto,
    /// Dopri5 only.
    Explicit,
    /// Rosenbrock 2(3) only.
    Implicit,
}

/// Error control and limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Control {
    /// Relative tolerance [–] (the paper: 1e-5 with ode15s).
    pub rtol: f64,
    /// Absolute tolerance, in the units of each state [rad, rad/s, m, –].
    pub atol: f64,
    /// Largest step [s].
    pub h_max: f64,
    /// Smallest step relative to max(|t_end|, 1 s) [–].
    pub h_min: f64,
    /// Step budget of one call.
    pub max_steps: usize,
    /// Which method.
    pub method: Method,
}

impl Default for Control {
    fn default() -> Self {
        Self {
            rtol: 1e-6,
            atol: 1e-9,
            h_max: f64::INFINITY,
            h_min: 1e-14,
            max_steps: 200_000,
            method: Method::Auto,
        }
    }
}

/// Counters of the work done.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Stats {
    /// Right-hand-side evaluations.
    pub rhs: u64,
    /// Accepted steps.
    pub steps: u64,
    /// Rejected steps.
    pub rejected: u64,
    /// Jacobian evaluations (Rosenbrock).
    pub jacobians: u64,
    /// Intervals on which Auto fell back to Rosenbrock.
    pub fallbacks: u64,
}

/// How an integration call ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    /// Reached the end time.
    Done,
    /// The explicit method detected stiffness (the state is valid where it stopped).
    Stiff,
    /// The step size fell below the minimum [s].
    Underflow(f64),
    /// The step budget ran out.
    TooManySteps,
    /// f(y) was not finite at an accepted point.
    NonFinite,
}

/// Integrates from `*t` to `t_end` with the chosen method; on return `y`, `*t` and `*h`
/// hold the last accepted point and the next step proposal.
pub fn integrate<const N: usize>(
    f: &mut impl Rhs<N>,
    y: &mut [f64; N],
    t: &mut f64,
    t_end: f64,
    h: &mut f64,
    ctl: &Control,
    stats: &mut Stats,
) -> Outcome {
    if !(*h > 0.0) || !h.is_finite() {
        *h = initial_step(t_end - *t, ctl);
    }
    match ctl.method {
        Method::Explicit => dopri5::integrate(f, y, t, t_end, h, ctl, stats),
        Method::Implicit => rosenbrock::integrate(f, y, t, t_end, h, ctl, stats),
        Method::Auto => match dopri5::integrate(f, y, t, t_end, h, ctl, stats) {
            Outcome::Done => Outcome::Done,
            _ => {
                stats.fallbacks += 1;
                let mut hr = (*h).max(1e-6).min(t_end - *t);
                let out = rosenbrock::integrate(f, y, t, t_end, &mut hr, ctl, stats);
                *h = hr;
                out
            }
        },
    }
}

/// A first step: small against the interval and the tolerance.
fn initial_step(span: f64, ctl: &Control) -> f64 {
    (1e-4 * ctl.rtol.powf(0.2) / 1e-5f64.powf(0.2)).min(span.max(1e-12)).min(ctl.h_max)
}
