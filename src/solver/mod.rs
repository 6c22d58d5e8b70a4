//! Integrators for the plant: an explicit embedded pair for the normal, mildly stiff
//! movement (Bogacki–Shampine 3(2) at the default and looser tolerances, Dormand–Prince
//! 5(4) at tight ones: [`LOW_ORDER_FROM`]), and a linearly implicit Rosenbrock 2(3)
//! (ode23s) to fall back on where the explicit pair detects stiffness or cannot advance.
//! All work on fixed-size arrays and allocate nothing per step; all integrate an autonomous
//! system over an interval on which the inputs are held, so a jump of an input at an
//! interval boundary is met exactly.

pub mod bs3;
pub mod dopri5;
pub mod explicit;
pub mod rosenbrock;

/// The explicit pair by tolerance: Bogacki–Shampine 3(2) at a relative tolerance of at
/// least this, Dormand–Prince 5(4) below (measured on the reference flexion, `bs3.rs`).
pub const LOW_ORDER_FROM: f64 = 1e-6;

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
    /// The explicit pair, falling back to Rosenbrock for the rest of an interval where it
    /// detects stiffness or fails.
    #[default]
    Auto,
    /// The explicit pair only (Bogacki–Shampine or Dormand–Prince by tolerance).
    Explicit,
    /// Rosenbrock 2(3) only.
    Implicit,
}

/// Error control and limits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Control {
    /// Relative tolerance [–] (default 1e-5, as the paper's ode15s).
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
            rtol: 1e-5,
            atol: 1e-8,
            h_max: f64::INFINITY,
            h_min: 1e-14,
            max_steps: 20_000,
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
    integrate_with(f, y, t, t_end, h, ctl, stats, &mut None)
}

/// [`integrate`], first same as last across calls: `fsal` holds f(y) at the start if the
/// caller knows it (the value the previous call left, for the same right-hand side at the
/// same point), and on return f(y) at the end when the explicit method reached it
/// (`None` otherwise). A known f(y) saves one evaluation; the result is bit-identical.
#[allow(clippy::too_many_arguments)]
pub fn integrate_with<const N: usize>(
    f: &mut impl Rhs<N>,
    y: &mut [f64; N],
    t: &mut f64,
    t_end: f64,
    h: &mut f64,
    ctl: &Control,
    stats: &mut Stats,
    fsal: &mut Option<[f64; N]>,
) -> Outcome {
    if !(*h > 0.0) || !h.is_finite() {
        *h = initial_step(t_end - *t, ctl);
    }
    let explicit = |f: &mut _, y: &mut _, t: &mut _, h: &mut _, stats: &mut _, fsal: &mut _| {
        if ctl.rtol >= LOW_ORDER_FROM {
            explicit::integrate::<N, bs3::Bs3<N>>(f, y, t, t_end, h, ctl, stats, fsal)
        } else {
            explicit::integrate::<N, dopri5::Dopri5<N>>(f, y, t, t_end, h, ctl, stats, fsal)
        }
    };
    match ctl.method {
        Method::Explicit => explicit(f, y, t, h, stats, fsal),
        Method::Implicit => {
            *fsal = None;
            rosenbrock::integrate(f, y, t, t_end, h, ctl, stats)
        }
        Method::Auto => match explicit(f, y, t, h, stats, fsal) {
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

/// The next step of a step loop at `t` toward `t_end` from the proposal `h_prop` [s]:
/// `Ok((hs, last))`, the step and whether it ends the interval (a proposal within 1 % of the
/// rest is stretched to it), counting it in `steps`; or how the loop ends.
fn next_step(
    t: f64,
    t_end: f64,
    h_prop: f64,
    steps: &mut usize,
    ctl: &Control,
) -> Result<(f64, bool), Outcome> {
    let remaining = t_end - t;
    if remaining <= 0.0 {
        return Err(Outcome::Done);
    }
    if *steps >= ctl.max_steps {
        return Err(Outcome::TooManySteps);
    }
    let last = h_prop * 1.01 >= remaining;
    let hs = if last { remaining } else { h_prop };
    if hs < ctl.h_min * t_end.abs().max(1.0) {
        return Err(Outcome::Underflow(hs));
    }
    *steps += 1;
    Ok((hs, last))
}

/// A first step: small against the interval and the tolerance.
fn initial_step(span: f64, ctl: &Control) -> f64 {
    (1e-4 * ctl.rtol.powf(0.2) / 1e-5f64.powf(0.2))
        .min(span.max(1e-12))
        .min(ctl.h_max)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// y' = diag(−1e5, −1) y: stiff; the explicit method must notice and hand over.
    fn stiff(y: &[f64; 2], dy: &mut [f64; 2]) -> bool {
        dy[0] = -1e5 * y[0];
        dy[1] = -y[1];
        true
    }

    /// The default control (Bogacki–Shampine) and a tight one (Dormand–Prince).
    fn both_pairs() -> [Control; 2] {
        let tight = Control {
            rtol: 1e-8,
            atol: 1e-11,
            ..Control::default()
        };
        assert!(Control::default().rtol >= LOW_ORDER_FROM && tight.rtol < LOW_ORDER_FROM);
        [Control::default(), tight]
    }

    #[test]
    fn auto_falls_back_to_rosenbrock_on_a_stiff_system() {
        for ctl in both_pairs() {
            let (mut y, mut t, mut h) = ([1.0, 1.0], 0.0, 0.0);
            let mut stats = Stats::default();
            let out = integrate(&mut stiff, &mut y, &mut t, 1.0, &mut h, &ctl, &mut stats);
            assert_eq!(out, Outcome::Done);
            assert_eq!(t, 1.0);
            assert_eq!(stats.fallbacks, 1, "{stats:?}");
            assert!(
                stats.steps < 5_000,
                "stiff system took {} steps at {}",
                stats.steps,
                ctl.rtol
            );
            let bound = 10.0 * ctl.rtol;
            assert!((y[1] - (-1f64).exp()).abs() < bound, "y2 = {}", y[1]);
            assert!(y[0].abs() < bound);
        }
    }

    #[test]
    fn explicit_alone_reports_stiffness() {
        for ctl in both_pairs() {
            let (mut y, mut t, mut h) = ([1.0, 1.0], 0.0, 0.0);
            let mut stats = Stats::default();
            let ctl = Control {
                method: Method::Explicit,
                ..ctl
            };
            let out = integrate(&mut stiff, &mut y, &mut t, 1.0, &mut h, &ctl, &mut stats);
            assert_eq!(out, Outcome::Stiff, "{}", ctl.rtol);
            assert!(t > 0.0 && t < 1.0 && y.iter().all(|v| v.is_finite()));
        }
    }

    #[test]
    fn both_methods_hit_the_end_time_exactly() {
        let [normal, tight] = both_pairs();
        let cases = [
            (Method::Explicit, normal),
            (Method::Explicit, tight),
            (Method::Implicit, normal),
        ];
        for (method, ctl) in cases {
            let (mut y, mut t, mut h) = ([1.0, 1.0], 0.0, 0.0);
            let mut stats = Stats::default();
            let ctl = Control { method, ..ctl };
            let mut decay = |y: &[f64; 2], dy: &mut [f64; 2]| {
                dy[0] = -2.0 * y[0];
                dy[1] = y[0];
                true
            };
            let out = integrate(&mut decay, &mut y, &mut t, 0.3, &mut h, &ctl, &mut stats);
            assert_eq!((out, t), (Outcome::Done, 0.3), "{method:?}");
            assert!(
                (y[0] - (-0.6f64).exp()).abs() < 10.0 * ctl.rtol,
                "{method:?} at {}: {}",
                ctl.rtol,
                y[0]
            );
        }
    }

    #[test]
    fn an_unphysical_region_is_stepped_around_or_reported() {
        // f refuses y < 0.5: the solution exp(−t) reaches it at t = ln 2
        let mut refuse = |y: &[f64; 1], dy: &mut [f64; 1]| {
            dy[0] = -y[0];
            y[0] >= 0.5
        };
        for ctl in both_pairs() {
            let (mut y, mut t, mut h) = ([1.0], 0.0, 0.0);
            let mut stats = Stats::default();
            let ctl = Control {
                method: Method::Explicit,
                ..ctl
            };
            let out = integrate(&mut refuse, &mut y, &mut t, 1.0, &mut h, &ctl, &mut stats);
            assert!(matches!(out, Outcome::Underflow(_)), "{out:?}");
            assert!(
                y[0] >= 0.5 && (t - 2f64.ln()).abs() < 10.0 * ctl.rtol,
                "stopped at t = {t}, y = {}",
                y[0]
            );
        }
    }
}
