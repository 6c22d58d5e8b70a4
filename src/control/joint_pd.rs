//! The torque-driven comparison model's controller (paper §2.4, after Bhanpuri et al. 2014):
//! the recorded net muscle torque of the unperturbed run, plus optionally a joint-angle PD
//! feedback on the delayed error to the desired (reference) trajectory:
//! τ(t) = τ_ref(t) + K_p (θ_ref(t−δ) − θ(t−δ)) + K_d (θ̇_ref(t−δ) − θ̇(t−δ)).

/// Joint PD gains with delay.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointPd {
    /// Stiffness [N m/rad].
    pub kp: f64,
    /// Damping [N m s/rad].
    pub kd: f64,
    /// Delay [s] (paper: 100 ms).
    pub delay: f64,
}

/// Delay line for the joint error at a fixed communication step.
#[derive(Debug, Clone)]
pub struct JointFeedback {
    gains: JointPd,
    buffer: Vec<[f64; 2]>,
    pushed: usize,
    lag: usize,
}

impl JointFeedback {
    /// For communication step `dt` [s]; the delay is rounded to whole steps.
    pub fn new(gains: JointPd, dt: f64) -> Self {
        let lag = if dt > 0.0 {
            (gains.delay / dt).round().max(0.0) as usize
        } else {
            0
        };
        Self {
            gains,
            buffer: vec![[0.0; 2]; lag + 1],
            pushed: 0,
            lag,
        }
    }

    /// Records the error (reference − actual) of angle [rad] and velocity [rad/s].
    pub fn push(&mut self, angle_error: f64, velocity_error: f64) {
        let n = self.buffer.len();
        self.buffer[self.pushed % n] = [angle_error, velocity_error];
        self.pushed += 1;
    }

    /// The feedback torque from the delayed error [N m].
    pub fn torque(&self) -> f64 {
        if self.pushed <= self.lag {
            return 0.0;
        }
        let e = self.buffer[(self.pushed - 1 - self.lag) % self.buffer.len()];
        self.gains.kp * e[0] + self.gains.kd * e[1]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn torque_follows_the_error_one_delay_later() {
        let mut f = JointFeedback::new(
            JointPd {
                kp: 10.0,
                kd: 1.0,
                delay: 0.1,
            },
            0.001,
        );
        for k in 0..150 {
            f.push(if k >= 20 { 0.01 } else { 0.0 }, 0.0);
            let tau = f.torque();
            assert_eq!(tau, if k >= 120 { 0.1 } else { 0.0 }, "step {k}");
        }
    }
}
