//! Minimum-jerk planning (Flash & Hogan 1985; paper §2.2.1, spec §6.1): the desired joint
//! trajectory φ_des(t) = φ0 + (φ1 − φ0)(10τ³ − 15τ⁴ + 6τ⁵), τ = (t − onset)/T in [0, 1].

/// A minimum-jerk movement between two angles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MinJerk {
    /// Start angle [rad].
    pub start: f64,
    /// End angle [rad].
    pub end: f64,
    /// Movement onset [s] (paper: 0.1 s).
    pub onset: f64,
    /// Duration T [s].
    pub duration: f64,
}

impl MinJerk {
    fn tau(&self, t: f64) -> f64 {
        ((t - self.onset) / self.duration).clamp(0.0, 1.0)
    }

    /// Desired angle at `t` [rad].
    pub fn angle(&self, t: f64) -> f64 {
        let s = self.tau(t);
        self.start + (self.end - self.start) * s * s * s * (10.0 - 15.0 * s + 6.0 * s * s)
    }

    /// Desired angular velocity at `t` [rad/s].
    pub fn velocity(&self, t: f64) -> f64 {
        let s = self.tau(t);
        if s <= 0.0 || s >= 1.0 {
            return 0.0;
        }
        (self.end - self.start) / self.duration * 30.0 * s * s * (1.0 - s) * (1.0 - s)
    }

    /// The time at which the movement has covered `fraction` of its amplitude [s].
    pub fn time_at_fraction(&self, fraction: f64) -> f64 {
        let f = fraction.clamp(0.0, 1.0);
        // the normalised profile is monotone: bisection
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        for _ in 0..60 {
            let m = 0.5 * (lo + hi);
            if m * m * m * (10.0 - 15.0 * m + 6.0 * m * m) < f {
                lo = m;
            } else {
                hi = m;
            }
        }
        self.onset + 0.5 * (lo + hi) * self.duration
    }
}

#[cfg(test)]
mod tests {
    use super::MinJerk;

    #[test]
    fn endpoints_midpoint_and_peak_velocity() {
        let m = MinJerk {
            start: 1.0,
            end: 2.0,
            onset: 0.1,
            duration: 0.6,
        };
        assert_eq!(m.angle(0.0), 1.0);
        assert_eq!(m.angle(0.7), 2.0);
        assert!(
            (m.angle(0.4) - 1.5).abs() < 1e-15,
            "symmetric: half way at half time"
        );
        // peak velocity 1.875 (φ1 − φ0)/T at the middle
        assert!((m.velocity(0.4) - 1.875 / 0.6).abs() < 1e-12);
        assert_eq!(m.velocity(0.05), 0.0);
        assert!((m.time_at_fraction(0.5) - 0.4).abs() < 1e-12);
        assert!(m.time_at_fraction(0.25) < 0.4);
    }
}
