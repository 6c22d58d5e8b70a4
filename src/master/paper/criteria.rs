//! The paper's criteria, computed from a recorded trace (elbow angle and velocity in rad,
//! rad/s; reported in degrees).
//!
//! - Early velocity (Bhanpuri 2014; paper §2.2.3): the elbow velocity 155 ms after the
//!   velocity first exceeds 10 °/s in magnitude [°/s].
//! - Both criteria below read their event times off the linear interpolant between
//!   communication points, not the nearest sample: on a 1 ms grid a sampled test
//!   `|θ̈| < 2 °/s²` misses a band crossed between two samples, and the criterion then
//!   jumps with the parameters (the calibration's pattern search stalls on such steps).
//! - Dysmetria: the paper's sentence is garbled (spec §6.4). Reading taken: the time of first
//!   correction is the first time after the peak speed at which |θ̇| < 2 °/s or
//!   |θ̈| < 2 °/s²; dysmetria is the position there minus the position at 1 s, signed along
//!   the movement (positive = overshoot) [°].
//! - Velocity quotient (eq. 6): θ̇(t_p) / θ̇(t_p + Δt), t_p the perturbation onset.
//! - Feedback share: the largest, over time, of Σ_i |u_closed,i| / Σ_i (u_open,i + |u_closed,i|)
//!   over the four elbow muscles [–] (our reading of "relative contribution of the feedback").
//! - Dysmetria is not defined for the torque-pulse runs (the paper judges them by velocity
//!   quotients): a pulse moves the first correction to the pulse itself, so the number would
//!   measure the pulse, not the movement's end. A run that never comes to a correction and
//!   is still moving at its end is a runaway, reported with its final angle and velocity.
//! - Peak forces: the elbow flexor's F_MTU and its contact force at ellipse 1, and the elbow
//!   constraint force, over the movement (from its onset at 0.1 s to the end of the run; the
//!   hold before the onset is the same in every run) [N].

use crate::master::trace::Trace;

/// Why a run's dysmetria is what it is.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Ending {
    /// A first correction was found: the dysmetria is defined.
    #[default]
    Corrected,
    /// A torque-pulse run: dysmetria not defined (velocity quotients instead).
    Pulse,
    /// No correction, still moving at the end of the run: angle [°] and velocity [°/s]
    /// there.
    Runaway(f64, f64),
    /// No correction found, but at rest at the end (the speed never left the band after its
    /// peak).
    NoCorrection,
}

impl Ending {
    /// The dysmetria as a table shows it: the number, or why there is none.
    pub fn show(&self, dysmetria: f64, digits: usize) -> String {
        match self {
            Self::Corrected => format!("{dysmetria:.digits$}"),
            Self::Pulse => "– (pulse)".into(),
            Self::Runaway(a, v) => format!("runaway ({a:.1}° at the end, {v:+.0} °/s)"),
            Self::NoCorrection => "no correction".into(),
        }
    }
}

/// The criteria of one run.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Criteria {
    /// Early velocity [°/s] (NaN if the movement never reaches 10 °/s).
    pub early_velocity: f64,
    /// Dysmetria [°] (NaN if not defined: see [`Criteria::ending`]).
    pub dysmetria: f64,
    /// Whether the dysmetria is defined, and why not.
    pub ending: Ending,
    /// Time of first correction [s].
    pub correction_time: f64,
    /// Final angle at the end of the run [°].
    pub final_angle: f64,
    /// Peak feedback share of the stimulation [–].
    pub feedback_share: f64,
    /// Peak elbow-flexor MTU force over the movement [N].
    pub peak_muscle_force: f64,
    /// Peak elbow-flexor contact force at ellipse 1 over the movement [N].
    pub peak_contact_force: f64,
    /// Peak elbow constraint force over the movement [N].
    pub peak_constraint_force: f64,
}

const ELBOW_MUSCLES: [&str; 4] = [
    "Elbow_flexor",
    "Elbow_extensor",
    "biart_flexor",
    "biart_extensor",
];

fn col<'a>(t: &'a Trace, name: &str) -> &'a [f64] {
    t.column(name).unwrap_or(&[])
}

/// Where, within the sample interval ending at index `k`, the linear interpolant of `x`
/// first reaches the band |x| ≤ `band` coming from outside it, as a fraction in [0, 1];
/// None when it does not reach it in that interval.
fn enters_band(x0: f64, x1: f64, band: f64) -> Option<f64> {
    if x0.abs() <= band {
        return Some(0.0);
    }
    let edge = band * x0.signum();
    // x(w) = x0 + w (x1 − x0) reaches the edge on x0's side
    let w = (x0 - edge) / (x0 - x1);
    (w.is_finite() && (0.0..=1.0).contains(&w)).then_some(w)
}

/// Early velocity [°/s]: the velocity 155 ms after |θ̇| first exceeds 10 °/s, both times
/// interpolated linearly between communication points (so the criterion varies
/// continuously with the parameters, not in steps of the grid).
pub fn early_velocity(t: &Trace) -> f64 {
    let v = col(t, "elbow.velocity");
    let thr = 10f64.to_radians();
    match v.iter().position(|x| x.abs() > thr) {
        Some(0) => t
            .at("elbow.velocity", t.time[0] + 0.155)
            .map_or(f64::NAN, f64::to_degrees),
        Some(k) => {
            let (a, b) = (v[k - 1].abs(), v[k].abs());
            let w = ((thr - a) / (b - a)).clamp(0.0, 1.0);
            let tc = t.time[k - 1] + w * (t.time[k] - t.time[k - 1]);
            t.at("elbow.velocity", tc + 0.155)
                .map_or(f64::NAN, f64::to_degrees)
        }
        None => f64::NAN,
    }
}

/// (dysmetria [°], time of first correction [s]) for a movement in direction `sign`: the
/// first time after the peak speed at which |θ̇| < 2 °/s or |θ̈| < 2 °/s² (the latter
/// once the deceleration has left that band: at the peak θ̈ = 0), found on the
/// linear interpolant between communication points (a band crossed between two samples
/// counts, at the time its edge is crossed), and the angle there minus the angle at the
/// end, along the movement.
pub fn dysmetria(t: &Trace, sign: f64) -> (f64, f64) {
    let v = col(t, "elbow.velocity");
    let a = col(t, "elbow.acceleration");
    let th = col(t, "elbow.angle");
    if v.is_empty() || a.len() != v.len() || th.len() != v.len() {
        return (f64::NAN, f64::NAN);
    }
    let peak = (0..v.len())
        .max_by(|&i, &j| (v[i] * sign).total_cmp(&(v[j] * sign)))
        .unwrap_or(0);
    let (vt, at) = (2f64.to_radians(), 2f64.to_radians());
    // At the peak speed θ̈ = 0 by definition: the acceleration test arms only once the
    // deceleration has left the band.
    let mut armed = false;
    for k in peak + 1..v.len() {
        let acc = if armed {
            enters_band(a[k - 1], a[k], at)
        } else {
            armed = a[k].abs() > at;
            None
        };
        let w = match (enters_band(v[k - 1], v[k], vt), acc) {
            (Some(x), Some(y)) => x.min(y),
            (Some(x), None) | (None, Some(x)) => x,
            (None, None) => continue,
        };
        let tc = t.time[k - 1] + w * (t.time[k] - t.time[k - 1]);
        let angle = th[k - 1] + w * (th[k] - th[k - 1]);
        let end = th[th.len() - 1];
        return (((angle - end) * sign).to_degrees(), tc);
    }
    (f64::NAN, f64::NAN)
}

/// Velocity quotient θ̇(t_p)/θ̇(t_p + Δt).
pub fn velocity_quotient(t: &Trace, onset: f64, dt: f64) -> f64 {
    match (
        t.at("elbow.velocity", onset),
        t.at("elbow.velocity", onset + dt),
    ) {
        (Some(a), Some(b)) => a / b,
        _ => f64::NAN,
    }
}

/// Peak feedback share of the stimulation over the elbow muscles.
pub fn feedback_share(t: &Trace) -> f64 {
    let n = t.time.len();
    let mut best: f64 = 0.0;
    for k in 0..n {
        let (mut closed, mut total) = (0.0, 0.0);
        for m in ELBOW_MUSCLES {
            let c = col(t, &format!("u_closed.{m}"))
                .get(k)
                .copied()
                .unwrap_or(0.0)
                .abs();
            let o = col(t, &format!("u_open.{m}"))
                .get(k)
                .copied()
                .unwrap_or(0.0);
            closed += c;
            total += o + c;
        }
        if total > 0.0 {
            best = best.max(closed / total);
        }
    }
    best
}

/// The largest |value| of a column from the movement's onset on.
fn peak(t: &Trace, name: &str) -> f64 {
    col(t, name)
        .iter()
        .zip(&t.time)
        .filter(|(_, x)| **x >= crate::control::triphasic::ONSET)
        .fold(0.0f64, |m, (v, _)| m.max(v.abs()))
}

/// All criteria of a run in direction `sign`; `pulse` is true for a torque-pulse run (its
/// dysmetria is not defined).
pub fn evaluate(t: &Trace, sign: f64, pulse: bool) -> Criteria {
    let (mut d, mut tc) = dysmetria(t, sign);
    let th = col(t, "elbow.angle");
    let v = col(t, "elbow.velocity");
    let ending = if pulse {
        (d, tc) = (f64::NAN, f64::NAN);
        Ending::Pulse
    } else if d.is_nan() {
        let end_v = v.last().copied().unwrap_or(f64::NAN);
        if end_v.abs() > 2f64.to_radians() {
            Ending::Runaway(
                th.last().copied().unwrap_or(f64::NAN).to_degrees(),
                end_v.to_degrees(),
            )
        } else {
            Ending::NoCorrection
        }
    } else {
        Ending::Corrected
    };
    Criteria {
        early_velocity: early_velocity(t),
        dysmetria: d,
        ending,
        correction_time: tc,
        final_angle: th.last().map_or(f64::NAN, |x| x.to_degrees()),
        feedback_share: feedback_share(t),
        peak_muscle_force: peak(t, "Elbow_flexor.F_MTU"),
        peak_contact_force: peak(t, "Elbow_flexor.ellipse1.contact_force"),
        peak_constraint_force: peak(t, "elbow.constraint_force"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A synthetic movement: a minimum-jerk flexion of 30° with an overshoot bump.
    fn synthetic(overshoot: f64) -> Trace {
        shifted(overshoot, 0.0)
    }

    /// The same, started `delay` later.
    fn shifted(overshoot: f64, delay: f64) -> Trace {
        let m = crate::control::MinJerk {
            start: 0.0,
            end: (30f64 + overshoot).to_radians(),
            onset: 0.1 + delay,
            duration: 0.5,
        };
        let back = crate::control::MinJerk {
            start: 0.0,
            end: -overshoot.to_radians(),
            onset: 0.6 + delay,
            duration: 0.3,
        };
        let mut t = Trace::new(
            "s",
            vec![
                "elbow.angle".into(),
                "elbow.velocity".into(),
                "elbow.acceleration".into(),
            ],
        );
        let h = 1e-3;
        for k in 0..=1000 {
            let x = k as f64 * h;
            let v = m.velocity(x) + back.velocity(x);
            let a = (m.velocity(x + h) + back.velocity(x + h)
                - m.velocity(x - h)
                - back.velocity(x - h))
                / (2.0 * h);
            t.push(x, &[m.angle(x) + back.angle(x), v, a]);
        }
        t
    }

    #[test]
    fn early_velocity_and_dysmetria_of_a_known_movement() {
        let t = synthetic(0.0);
        // threshold 10°/s is reached early; 155 ms later the velocity is well up
        let ev = early_velocity(&t);
        // independently: the first 1 ms grid point above 10 °/s, then 155 ms on
        let m = crate::control::MinJerk {
            start: 0.0,
            end: 30f64.to_radians(),
            onset: 0.1,
            duration: 0.5,
        };
        // independently: the exact crossing of 10 °/s by bisection, then 155 ms on
        let (mut lo, mut hi) = (0.1, 0.35);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if m.velocity(mid).to_degrees() > 10.0 {
                hi = mid;
            } else {
                lo = mid;
            }
        }
        let want = m.velocity(lo + 0.155).to_degrees();
        // linear interpolation on a 1 ms grid: within 0.01 °/s
        assert!((ev - want).abs() < 1e-2, "{ev} vs {want}");
        let (d, _) = dysmetria(&t, 1.0);
        assert!(d.abs() < 0.05, "no overshoot: {d}");
        let (d, tc) = dysmetria(&synthetic(3.0), 1.0);
        assert!(
            (d - 3.0).abs() < 0.1 && tc > 0.55 && tc < 0.65,
            "overshoot 3°: {d} at {tc}"
        );
        assert!(
            (velocity_quotient(&t, 0.35, 0.1)
                - t.at("elbow.velocity", 0.35).unwrap_or(0.0)
                    / t.at("elbow.velocity", 0.45).unwrap_or(1.0))
            .abs()
                < 1e-12
        );
    }

    #[test]
    fn a_runaway_and_a_pulse_run_say_why_they_have_no_dysmetria() {
        // a movement that accelerates on and on: no correction, still moving at 1 s
        let mut t = Trace::new(
            "runaway",
            vec![
                "elbow.angle".into(),
                "elbow.velocity".into(),
                "elbow.acceleration".into(),
            ],
        );
        for k in 0..=1000 {
            let x = k as f64 * 1e-3;
            let a = 20.0;
            t.push(x, &[1.0 + 0.5 * a * x * x, a * x, a]);
        }
        let c = evaluate(&t, 1.0, false);
        assert!(c.dysmetria.is_nan());
        match c.ending {
            Ending::Runaway(angle, v) => {
                assert!((angle - 11.0f64.to_degrees()).abs() < 1e-9, "{angle}");
                assert!((v - 20.0f64.to_degrees()).abs() < 1e-9, "{v}");
            }
            other => panic!("{other:?}"),
        }
        assert!(c
            .ending
            .show(c.dysmetria, 3)
            .starts_with("runaway (630.3° at the end"));
        // a settled movement with a pulse: defined, but not reported
        let p = evaluate(&synthetic(3.0), 1.0, true);
        assert_eq!(p.ending, Ending::Pulse);
        assert!(p.dysmetria.is_nan() && p.correction_time.is_nan());
        assert_eq!(
            evaluate(&synthetic(3.0), 1.0, false).ending,
            Ending::Corrected
        );
    }

    #[test]
    fn peaks_are_taken_over_the_movement_not_the_hold_before_it() {
        let mut t = Trace::new("p", vec!["Elbow_flexor.F_MTU".into()]);
        for k in 0..=1000 {
            let x = k as f64 * 1e-3;
            // a holding force of 200 N before the onset, then 150 N with a 180 N bump
            let f = if x < 0.1 {
                200.0
            } else if (0.3..0.31).contains(&x) {
                180.0
            } else {
                150.0
            };
            t.push(x, &[f]);
        }
        assert_eq!(evaluate(&t, 1.0, false).peak_muscle_force, 180.0);
    }

    #[test]
    fn criteria_vary_continuously_with_a_sub_grid_shift() {
        // shifting the movement by 0 … 1 ms in 0.1 ms steps moves the criteria smoothly:
        // no jump of a whole grid step (early velocity) or of a missed band (dysmetria)
        let c: Vec<(f64, f64)> = (0..=10)
            .map(|k| {
                let t = shifted(3.0, k as f64 * 1e-4);
                (early_velocity(&t), dysmetria(&t, 1.0).0)
            })
            .collect();
        for w in c.windows(2) {
            assert!(
                (w[1].0 - w[0].0).abs() < 0.05,
                "early velocity steps: {c:?}"
            );
            assert!((w[1].1 - w[0].1).abs() < 0.05, "dysmetria steps: {c:?}");
        }
    }
}
