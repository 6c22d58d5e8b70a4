//! The reference flexion: the 1 s movement every level of the project is checked on.
//!
//! Shoulder locked at 30° anteversion, no gravity (the horizontal plane of the paper's
//! static experiments), elbow from 60° flexion toward 90°, piecewise-constant stimulation
//! in the paper's triphasic shape (eq. 2) switching at 0.1 s, 0.2 s and 0.7 s:
//!
//! | phase | time [s] | Sh_Ant | Sh_Ret | El_flex | El_ext | bi_flex | bi_ext |
//! |---|---|---|---|---|---|---|---|
//! | hold 60° | [0, 0.1) | 0.05 | 0.05 | 0.0581938922 | 0.1 | 0.1 | 0.1 |
//! | accelerate | [0.1, 0.2) | 0.05 | 0.05 | 0.12 | 0.005 | 0.12 | 0.005 |
//! | brake | [0.2, 0.7) | 0.05 | 0.05 | 0.0756026199 | 0.05 | 0.05 | 0.05 |
//! | hold 90° | [0.7, 1] | 0.05 | 0.05 | 0.1573068077 | 0.1 | 0.1 | 0.1 |
//!
//! The elbow-flexor entries of the hold and brake phases balance the elbow statically at
//! 60° and 90° (to 1e-9 N m, a test) given the other stimulations; the values are chosen
//! by hand (not the paper's optimised ones) so that the arm moves about 30°.

use crate::model::{ModelError, N_JOINTS, N_MUSCLES};
use crate::simulation::{InitialConditions, Simulation};

/// Switching times of the stimulation [s].
pub const SWITCH_TIMES: [f64; 3] = [0.1, 0.2, 0.7];
/// Duration of the reference flexion [s].
pub const DURATION: f64 = 1.0;
/// Initial joint angles (shoulder, elbow), flexion positive [rad].
pub const INITIAL_ANGLES_DEG: [f64; N_JOINTS] = [30.0, 60.0];

/// The stimulation of each phase (rows as in the module table) [–].
pub const PHASES: [[f64; N_MUSCLES]; 4] = [
    [0.05, 0.05, 0.0581938922, 0.1, 0.1, 0.1],
    [0.05, 0.05, 0.12, 0.005, 0.12, 0.005],
    [0.05, 0.05, 0.0756026199, 0.05, 0.05, 0.05],
    [0.05, 0.05, 0.1573068077, 0.1, 0.1, 0.1],
];

/// Initial joint angles [rad].
pub fn initial_angles() -> [f64; N_JOINTS] {
    [
        INITIAL_ANGLES_DEG[0].to_radians(),
        INITIAL_ANGLES_DEG[1].to_radians(),
    ]
}

/// The stimulation held on the interval that starts at `t` [s] (left-closed phases).
pub fn stimulation(t: f64) -> [f64; N_MUSCLES] {
    let phase = SWITCH_TIMES.iter().filter(|&&s| t >= s).count();
    PHASES[phase]
}

/// Where the reference flexion starts: at rest at the initial angles with the hold phase's
/// stimulation.
pub fn initial_conditions() -> InitialConditions {
    InitialConditions {
        angles: initial_angles(),
        velocities: [0.0; N_JOINTS],
        stimulation: PHASES[0],
    }
}

/// Runs the reference flexion on `sim` to [`DURATION`] in one call per phase, the
/// stimulation set only at the phase boundaries (the plant benchmark's setting).
pub fn run_by_phase(sim: &mut Simulation) -> Result<(), ModelError> {
    let ends = [SWITCH_TIMES[0], SWITCH_TIMES[1], SWITCH_TIMES[2], DURATION];
    for (phase, t) in PHASES.iter().zip(ends) {
        for (i, u) in phase.iter().enumerate() {
            sim.set_stimulation(i, *u)?;
        }
        sim.step_to(t)?;
    }
    Ok(())
}
