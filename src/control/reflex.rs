//! Delayed muscle-spindle feedback (paper eq. 4; spec §6.3):
//! u_closed,i(t) = k_p/l_opt,i (l_CE,i(t−δ) − λ_i(t−δ)) + k_d/l_opt,i (l̇_CE,i(t−δ) − λ̇_i(t−δ)),
//! with λ, λ̇ recorded from the unperturbed run at the same communication points. The delay
//! line is a ring buffer of the errors at the communication step, so δ must be a whole
//! number of steps (checked when it is built).

use crate::model::N_MUSCLES;

/// Feedback gains and delay.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ReflexGains {
    /// Length gain k_p [–] (per l_opt of stretch).
    pub kp: f64,
    /// Velocity gain k_d [s].
    pub kd: f64,
    /// Neural delay δ [s] (25 or 50 ms in the paper).
    pub delay: f64,
}

/// The delay line of one run.
#[derive(Debug, Clone)]
pub struct SpindleReflex {
    gains: ReflexGains,
    inv_l_opt: [f64; N_MUSCLES],
    /// Delayed errors (length, velocity) per muscle; `buffer[k % len]`.
    buffer: Vec<[[f64; 2]; N_MUSCLES]>,
    pushed: usize,
    lag: usize,
}

/// Why a reflex could not be built.
#[derive(Debug, Clone, PartialEq)]
pub struct ReflexError(pub String);

impl std::fmt::Display for ReflexError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}
impl std::error::Error for ReflexError {}

impl SpindleReflex {
    /// A reflex for communication step `dt` [s] and optimal fibre lengths `l_opt` [m].
    pub fn new(gains: ReflexGains, l_opt: [f64; N_MUSCLES], dt: f64) -> Result<Self, ReflexError> {
        if !(gains.kp.is_finite() && gains.kd.is_finite()) {
            return Err(ReflexError(format!(
                "gains kp = {}, kd = {} must be finite",
                gains.kp, gains.kd
            )));
        }
        if !(dt > 0.0 && gains.delay >= 0.0) {
            return Err(ReflexError(format!(
                "delay {} s and step {dt} s must be >= 0 and > 0",
                gains.delay
            )));
        }
        let lag = (gains.delay / dt).round() as usize;
        if ((lag as f64) * dt - gains.delay).abs() > 1e-9 {
            return Err(ReflexError(format!(
                "delay {} s is not a whole number of {dt} s steps",
                gains.delay
            )));
        }
        if l_opt.iter().any(|l| !(*l > 0.0)) {
            return Err(ReflexError("optimal fibre lengths must be > 0".into()));
        }
        Ok(Self {
            gains,
            inv_l_opt: l_opt.map(|l| 1.0 / l),
            buffer: vec![[[0.0; 2]; N_MUSCLES]; lag + 1],
            pushed: 0,
            lag,
        })
    }

    /// Records the spindle error at the current communication point: the measured fibre
    /// lengths and velocities minus the reference ones [m, m/s].
    pub fn push(
        &mut self,
        l_ce: &[f64; N_MUSCLES],
        v_ce: &[f64; N_MUSCLES],
        lambda: &[f64; N_MUSCLES],
        lambda_dot: &[f64; N_MUSCLES],
    ) {
        let n = self.buffer.len();
        self.buffer[self.pushed % n] =
            core::array::from_fn(|i| [l_ce[i] - lambda[i], v_ce[i] - lambda_dot[i]]);
        self.pushed += 1;
    }

    /// u_closed from the error pushed δ ago (zero before anything that old exists) [–].
    pub fn feedback(&self) -> [f64; N_MUSCLES] {
        if self.pushed <= self.lag {
            return [0.0; N_MUSCLES];
        }
        let n = self.buffer.len();
        let e = &self.buffer[(self.pushed - 1 - self.lag) % n];
        core::array::from_fn(|i| {
            (self.gains.kp * e[i][0] + self.gains.kd * e[i][1]) * self.inv_l_opt[i]
        })
    }
}

/// u = clip(u_open + u_closed, 0, 1) (paper eq. 1).
pub fn total(open: &[f64; N_MUSCLES], closed: &[f64; N_MUSCLES]) -> [f64; N_MUSCLES] {
    core::array::from_fn(|i| (open[i] + closed[i]).clamp(0.0, 1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zero_error_gives_exactly_zero_feedback() {
        let mut r = SpindleReflex::new(
            ReflexGains {
                kp: 0.3,
                kd: 0.03,
                delay: 0.05,
            },
            [0.1; 6],
            0.001,
        )
        .expect("reflex");
        for k in 0..200 {
            let l = [0.07 + k as f64 * 1e-4; 6];
            let v = [0.01; 6];
            r.push(&l, &v, &l, &v);
            assert_eq!(r.feedback(), [0.0; 6]);
        }
    }

    #[test]
    fn feedback_appears_exactly_one_delay_later() {
        let mut r = SpindleReflex::new(
            ReflexGains {
                kp: 0.5,
                kd: 0.0,
                delay: 0.025,
            },
            [0.1; 6],
            0.001,
        )
        .expect("reflex");
        let zero = [0.0; 6];
        // a 1 mm stretch from step 10 on
        for k in 0..60 {
            let l = if k >= 10 { [0.001; 6] } else { zero };
            r.push(&l, &zero, &zero, &zero);
            let u = r.feedback()[0];
            if k < 35 {
                assert_eq!(u, 0.0, "step {k}");
            } else {
                assert!((u - 0.5 * 0.001 / 0.1).abs() < 1e-15, "step {k}: {u}");
            }
        }
        assert!(SpindleReflex::new(
            ReflexGains {
                kp: 0.5,
                kd: 0.0,
                delay: 0.0255
            },
            [0.1; 6],
            0.001
        )
        .is_err());
        assert_eq!(
            total(
                &[0.9, 0.1, 0.0, 0.5, 0.5, 0.5],
                &[0.2, -0.3, 0.1, 0.0, 0.0, 0.0]
            ),
            [1.0, 0.0, 0.1, 0.5, 0.5, 0.5]
        );
    }
}
