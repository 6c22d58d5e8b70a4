//! The control parameters of the experiments, read from a JSON file (`params/control.json`
//! by default, built into the program as [`ControlParams::builtin`]; spec §9 assumptions
//! where the paper gives no number). The file is read with a size cap, unknown fields are
//! refused, and every value is checked on load against a range that keeps the runs inside
//! what the FMU accepts and what memory holds; an error names the field, its value and its
//! range.

use serde::{Deserialize, Serialize};
use std::path::Path;

/// One movement (start/end posture, co-contraction, open-loop acceleration phase).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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
#[serde(deny_unknown_fields)]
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

/// Largest parameter file read [bytes] (the committed one is about 3 KB).
pub const MAX_FILE_BYTES: u64 = 1 << 20;

/// Most communication steps of one run (`duration / dt`): a recorded step holds about
/// 180 columns of 8 bytes, so one run stays below 300 MB and the 45 runs of `reproduce`,
/// which are kept for the figures, within a few GB only at the cap's extreme.
pub const MAX_STEPS_PER_RUN: f64 = 200_000.0;

/// A number as an error shows it: plain for ordinary magnitudes, scientific otherwise (so
/// 1e308 is not printed with 300 digits).
pub fn show(v: f64) -> String {
    let a = v.abs();
    if v == 0.0 || (1e-4..1e6).contains(&a) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// The check of one field: finite and in [lo, hi]; the error names the field, its value
/// and its range.
fn in_range(name: &str, v: f64, lo: f64, hi: f64) -> Result<(), String> {
    if v.is_finite() && v >= lo && v <= hi {
        Ok(())
    } else {
        Err(format!(
            "{name} = {} must be in [{}, {}]",
            show(v),
            show(lo),
            show(hi)
        ))
    }
}

impl ControlParams {
    /// The committed `params/control.json`, built into the program: the default of every
    /// command, so a copied or installed binary runs from any directory.
    pub fn builtin() -> Result<Self, String> {
        Self::parse(include_str!("../../../params/control.json"))
            .map_err(|e| format!("the built-in control setting: {e}"))
    }

    /// Parses and checks the text of a parameter file (a UTF-8 byte-order mark is allowed).
    pub fn parse(text: &str) -> Result<Self, String> {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let p: Self = serde_json::from_str(text).map_err(|e| e.to_string())?;
        p.check()?;
        Ok(p)
    }

    /// Reads and checks a parameter file.
    pub fn load(path: &Path) -> Result<Self, String> {
        let text = crate::master::files::read_capped(path, MAX_FILE_BYTES)?;
        Self::parse(&text).map_err(|e| format!("{}: {e}", path.display()))
    }

    /// Checks every value; the error names the field.
    pub fn check(&self) -> Result<(), String> {
        // the run-wide fields first: the movements' ranges depend on them
        in_range("dt", self.dt, 1e-5, 0.01)?;
        in_range("duration", self.duration, 0.5, 10.0)?;
        let steps = (self.duration / self.dt).round();
        if steps > MAX_STEPS_PER_RUN {
            return Err(format!(
                "duration / dt = {} / {} = {steps} communication steps per run, more than the {MAX_STEPS_PER_RUN} that keep a run's recording in memory; take a larger dt or a shorter duration",
                show(self.duration),
                show(self.dt)
            ));
        }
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
        in_range("torque_feedback.kp", self.torque_feedback.kp, -1e3, 1e3)?;
        in_range("torque_feedback.kd", self.torque_feedback.kd, -1e3, 1e3)?;
        in_range("robot_inertia", self.robot_inertia, 0.0, 1.0)?;
        in_range("robot_damping", self.robot_damping, 0.0, 5.0)?;
        // the FMU's extra_inertia and extra_damping inputs accept ±10 kg m² and ±100 N m s/rad;
        // an inertia decrease may not take more than the robot and the forearm carry
        in_range(
            "static_perturbations[0] (inertia increase)",
            self.static_perturbations[0],
            0.0,
            1.0,
        )?;
        in_range(
            "static_perturbations[1] (inertia decrease)",
            self.static_perturbations[1],
            -self.robot_inertia - 0.05,
            0.0,
        )?;
        in_range(
            "static_perturbations[2] (damping increase)",
            self.static_perturbations[2],
            0.0,
            5.0,
        )?;
        in_range(
            "static_perturbations[3] (damping decrease)",
            self.static_perturbations[3],
            -5.0,
            0.0,
        )?;
        // the FMU's external_torque input accepts ±1000 N m; a human elbow makes about ±100
        in_range("impulse_torque", self.impulse_torque, -100.0, 100.0)?;
        in_range("impulse_fraction", self.impulse_fraction, 0.0, 1.0)?;
        in_range("impulse_duration", self.impulse_duration, 0.0, 0.5)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_built_in_setting_loads_and_a_byte_order_mark_is_accepted() {
        let text = include_str!("../../../params/control.json");
        let p = ControlParams::builtin().expect("built in");
        assert_eq!(ControlParams::parse(&format!("\u{feff}{text}")), Ok(p));
    }

    #[test]
    fn errors_name_the_field_its_value_and_range() {
        let text = include_str!("../../../params/control.json");
        let e = ControlParams::parse(&text.replace("\"duration\": 1.0", "\"duration\": -1.0"))
            .unwrap_err();
        assert!(e.starts_with("duration = -1 must be in [0.5, 10]"), "{e}");
        let e = ControlParams::parse(
            &text.replace("\"impulse_torque\": 5.0", "\"impulse_torque\": 1e308"),
        )
        .unwrap_err();
        assert!(e.contains("impulse_torque = 1e308"), "{e}");
        let e = ControlParams::parse(&text.replace("\"robot_damping\"", "\"robot_dampng\""))
            .unwrap_err();
        assert!(e.contains("unknown field `robot_dampng`"), "{e}");
        let e = ControlParams::parse(&text.replace("\"kp\": 4.0", "\"kp\": 1e9")).unwrap_err();
        assert!(e.contains("torque_feedback.kp = 1e9"), "{e}");
        let e = ControlParams::parse(&text.replace("-0.032", "-0.5")).unwrap_err();
        assert!(
            e.contains("static_perturbations[1] (inertia decrease) = -0.5"),
            "{e}"
        );
    }
}
