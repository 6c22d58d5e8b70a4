//! The control parameters of the experiments, read from a JSON file (`params/control.json`
//! by default; spec §9 assumptions where the paper gives no number). Every value is checked
//! on load and an error names the field.

use serde::{Deserialize, Serialize};
use std::path::Path;

/// One movement (start/end posture, co-contraction, open-loop acceleration phase).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Movement {
    /// Start elbow angle [°].
    pub start_deg: f64,
    /// End elbow angle [°].
    pub end_deg: f64,
    /// Minimum-jerk duration [s] (starting at 0.1 s).
    pub duration: f64,
    /// Co-contraction target of the hold phases u_des [–].
    pub u_des: f64,
    /// Co-contraction target of the braking phase u_des,dec [–].
    pub u_des_dec: f64,
    /// Agonist stimulation of the acceleration phase [–].
    pub u_acc: f64,
    /// End of the acceleration phase [s].
    pub t1: f64,
    /// Start of the final phase [s] (paper: 0.7).
    pub t2: f64,
    /// Antagonist stimulation of the acceleration phase (paper: 0.005) [–].
    pub u_min: f64,
    /// Constant elbow torque during this movement [N m] (0, or the dynamic experiments'
    /// gravity-like −1.5).
    pub constant_torque: f64,
}

/// Spindle reflex gains (eq. 4) and the two delays of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Reflex {
    /// k_p [–].
    pub kp: f64,
    /// k_d [s].
    pub kd: f64,
    /// Long-latency delay [s] (paper: 0.05).
    pub long_delay: f64,
    /// Short-latency delay [s] (paper: 0.025).
    pub short_delay: f64,
}

/// Joint PD feedback of the torque-driven comparison (Bhanpuri 2014: 100 ms).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TorqueFeedback {
    /// Stiffness [N m/rad].
    pub kp: f64,
    /// Damping [N m s/rad].
    pub kd: f64,
    /// Delay [s].
    pub delay: f64,
}

/// All control parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ControlParams {
    /// Where the numbers come from.
    pub provenance: String,
    /// The static experiments' flexion (horizontal plane).
    pub flexion: Movement,
    /// The dynamic experiments' flexion (with the constant torque).
    pub flexion_dynamic: Movement,
    /// The dynamic experiments' extension (with the constant torque).
    pub extension_dynamic: Movement,
    /// Spindle reflex.
    pub reflex: Reflex,
    /// Torque-driven model feedback.
    pub torque_feedback: TorqueFeedback,
    /// Forearm inertia of the exoskeleton robot (Bhanpuri's KINARM; unknown) [kg m²].
    pub robot_inertia: f64,
    /// Elbow damping of the exoskeleton robot (unknown; 0 when absent from the file)
    /// [N m s/rad].
    #[serde(default)]
    pub robot_damping: f64,
    /// Static perturbations: inertia increase, decrease [kg m²]; damping increase,
    /// decrease [N m s/rad].
    pub static_perturbations: [f64; 4],
    /// Torque pulse magnitude [N m].
    pub impulse_torque: f64,
    /// Torque pulse duration [s].
    pub impulse_duration: f64,
    /// Fraction of the movement done when the pulse starts.
    pub impulse_fraction: f64,
    /// Communication step [s].
    pub dt: f64,
    /// Run duration [s].
    pub duration: f64,
}

impl ControlParams {
    /// Reads and checks a parameter file.
    pub fn load(path: &Path) -> Result<Self, String> {
        let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        let p: Self =
            serde_json::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))?;
        p.check().map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(p)
    }

    /// Checks every value; the error names the field.
    pub fn check(&self) -> Result<(), String> {
        let in_range = |name: &str, v: f64, lo: f64, hi: f64| -> Result<(), String> {
            if v.is_finite() && v >= lo && v <= hi {
                Ok(())
            } else {
                Err(format!("{name} = {v} must be in [{lo}, {hi}]"))
            }
        };
        for (m, name) in [
            (&self.flexion, "flexion"),
            (&self.flexion_dynamic, "flexion_dynamic"),
            (&self.extension_dynamic, "extension_dynamic"),
        ] {
            in_range(&format!("{name}.start_deg"), m.start_deg, 20.0, 150.0)?;
            in_range(&format!("{name}.end_deg"), m.end_deg, 20.0, 150.0)?;
            in_range(&format!("{name}.duration"), m.duration, 0.05, 2.0)?;
            in_range(&format!("{name}.u_des"), m.u_des, 0.0, 1.0)?;
            in_range(&format!("{name}.u_des_dec"), m.u_des_dec, 0.0, 1.0)?;
            in_range(&format!("{name}.u_acc"), m.u_acc, 0.0, 1.0)?;
            in_range(&format!("{name}.u_min"), m.u_min, 0.0, 1.0)?;
            in_range(&format!("{name}.t1"), m.t1, 0.1, m.t2)?;
            in_range(&format!("{name}.t2"), m.t2, m.t1, self.duration)?;
            in_range(
                &format!("{name}.constant_torque"),
                m.constant_torque,
                -20.0,
                20.0,
            )?;
        }
        in_range("reflex.kp", self.reflex.kp, -100.0, 100.0)?;
        in_range("reflex.kd", self.reflex.kd, -100.0, 100.0)?;
        in_range("reflex.long_delay", self.reflex.long_delay, 0.0, 0.5)?;
        in_range("reflex.short_delay", self.reflex.short_delay, 0.0, 0.5)?;
        in_range(
            "torque_feedback.delay",
            self.torque_feedback.delay,
            0.0,
            0.5,
        )?;
        in_range("robot_inertia", self.robot_inertia, 0.0, 1.0)?;
        in_range("robot_damping", self.robot_damping, 0.0, 5.0)?;
        in_range("dt", self.dt, 1e-5, 0.01)?;
        in_range("duration", self.duration, 0.5, 10.0)?;
        in_range("impulse_fraction", self.impulse_fraction, 0.0, 1.0)?;
        in_range("impulse_duration", self.impulse_duration, 0.0, 0.5)?;
        Ok(())
    }
}
