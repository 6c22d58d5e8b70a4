//! Test problems of the optimisers, shared by their unit tests and `benches/optim.rs`:
//! two classics and a cost shaped like the calibration's open-loop fit.

/// The Branin–Hoo function on [−5, 10] × [0, 15]: three global minima of 0.397887.
pub fn branin(x: &[f64]) -> f64 {
    let pi = std::f64::consts::PI;
    let (b, c, t) = (5.1 / (4.0 * pi * pi), 5.0 / pi, 1.0 / (8.0 * pi));
    (x[1] - b * x[0] * x[0] + c * x[0] - 6.0).powi(2) + 10.0 * (1.0 - t) * x[0].cos() + 10.0
}

/// The Rosenbrock function: minimum 0 at (1, 1) in a curved valley.
pub fn rosenbrock(x: &[f64]) -> f64 {
    (1.0 - x[0]).powi(2) + 100.0 * (x[1] - x[0] * x[0]).powi(2)
}

/// A cost like the open loop's: a damped double integrator driven by `u_acc` until
/// `t1`, then braked, tracking a 30°, 0.6 s minimum-jerk movement; summed squared angle
/// error (deg²) at 10 ms samples over 1 s. Exact integration, so smooth in (u_acc, t1).
pub fn tracking(p: &[f64]) -> f64 {
    let (u_acc, t1) = (p[0], p[1]);
    let (b, big_t, theta_f) = (8.0f64, 0.6, 30.0f64);
    // Piecewise-constant drive, integrated exactly: accelerate, brake 0.25 s, hold.
    let segments = [
        (t1, 2000.0 * u_acc),
        (t1 + 0.25, -300.0),
        (f64::INFINITY, 0.0),
    ];
    let (mut th, mut om, mut t0, mut seg, mut cost) = (0.0f64, 0.0f64, 0.0f64, 0usize, 0.0);
    let advance = |th: f64, om: f64, a: f64, tau: f64| {
        let w = a / b;
        let e = (-b * tau).exp();
        (th + w * tau + (om - w) * (1.0 - e) / b, w + (om - w) * e)
    };
    for k in 0..=100 {
        let t = k as f64 * 0.01;
        while segments[seg].0 <= t {
            (th, om) = advance(th, om, segments[seg].1, segments[seg].0 - t0);
            t0 = segments[seg].0;
            seg += 1;
        }
        (th, om) = advance(th, om, segments[seg].1, t - t0);
        t0 = t;
        let s = (t / big_t).min(1.0);
        let mj = theta_f * (10.0 * s.powi(3) - 15.0 * s.powi(4) + 6.0 * s.powi(5));
        cost += (th - mj).powi(2);
    }
    cost
}

/// The tracking cost's minimum: best of a 101 × 101 grid over (u_acc, t1) in
/// [0.005, 1] × [0.1, 0.7], refined by pattern search.
pub fn tracking_minimum() -> f64 {
    use crate::optim::pattern::{pattern_search, PatternOptions};
    let mut best = (f64::INFINITY, vec![]);
    for i in 0..=100 {
        for j in 0..=100 {
            let x = vec![
                0.005 + 0.995 * i as f64 / 100.0,
                0.1 + 0.6 * j as f64 / 100.0,
            ];
            let v = tracking(&x);
            if v < best.0 {
                best = (v, x);
            }
        }
    }
    let opts = PatternOptions {
        initial_mesh: 0.01,
        min_mesh: 1e-9,
        ..Default::default()
    };
    let bounds = [(0.005, 1.0), (0.1, 0.7)];
    let cost = |x: &[f64]| Ok::<f64, std::convert::Infallible>(tracking(x));
    pattern_search(cost, &best.1, &bounds, &opts).map_or(best.0, |r| r.f)
}
