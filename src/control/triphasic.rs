//! The triphasic open-loop stimulation of the paper (eq. 2, Figure 3; spec §6.2):
//! u0 before 0.1 s; agonists u_acc and antagonists u_min until t1; u_dec until t2;
//! u_final after t2. Piecewise constant, left-closed phases.

use crate::model::N_MUSCLES;

/// Time the movement starts [s] (paper eq. 2).
pub const ONSET: f64 = 0.1;

/// The open-loop stimulation pattern.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Triphasic {
    /// Stimulation holding the start posture [–].
    pub u0: [f64; N_MUSCLES],
    /// Agonist stimulation of the acceleration phase [–].
    pub u_acc: f64,
    /// Antagonist stimulation of the acceleration phase (paper: 0.005) [–].
    pub u_min: f64,
    /// End of the acceleration phase [s].
    pub t1: f64,
    /// Start of the final phase (paper: 0.7 s) [s].
    pub t2: f64,
    /// Stimulation of the braking phase [–].
    pub u_dec: [f64; N_MUSCLES],
    /// Stimulation holding the final posture [–].
    pub u_final: [f64; N_MUSCLES],
    /// Which muscles are agonists of the movement (for flexion: the two flexors).
    pub agonists: [bool; N_MUSCLES],
    /// Muscles outside the movement (the shoulder's, with the shoulder locked) keep u0.
    pub involved: [bool; N_MUSCLES],
}

impl Triphasic {
    /// u_open(t) [–].
    pub fn open_loop(&self, t: f64) -> [f64; N_MUSCLES] {
        if t < ONSET {
            self.u0
        } else if t < self.t1 {
            core::array::from_fn(|i| {
                if !self.involved[i] {
                    self.u0[i]
                } else if self.agonists[i] {
                    self.u_acc
                } else {
                    self.u_min
                }
            })
        } else if t < self.t2 {
            self.u_dec
        } else {
            self.u_final
        }
    }

    /// The switching times, in order [s].
    pub fn switch_times(&self) -> [f64; 3] {
        [ONSET, self.t1, self.t2]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phases_switch_at_their_times() {
        let p = Triphasic {
            u0: [0.1; 6],
            u_acc: 0.5,
            u_min: 0.005,
            t1: 0.25,
            t2: 0.7,
            u_dec: [0.2; 6],
            u_final: [0.3; 6],
            agonists: [false, false, true, false, true, false],
            involved: [false, false, true, true, true, true],
        };
        assert_eq!(p.open_loop(0.0999), [0.1; 6]);
        assert_eq!(p.open_loop(0.1), [0.1, 0.1, 0.5, 0.005, 0.5, 0.005]);
        assert_eq!(p.open_loop(0.25), [0.2; 6]);
        assert_eq!(p.open_loop(0.7), [0.3; 6]);
    }
}
