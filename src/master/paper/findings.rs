//! The findings of model-spec §8.1, each with its margin in its own unit and a class
//! against a resolution an experiment could see:
//!
//! - `holds`: every margin of the finding is at least its resolution;
//! - `holds, below resolution`: every margin is positive, but one is smaller than its
//!   resolution (no experiment could tell it from zero);
//! - `fails`: a margin is zero, negative or undefined, or a condition of the finding (the
//!   feedback exactly zero, the movement not reversed) is broken.
//!
//! "N of 16" counts only `holds`. The resolutions, and why:
//!
//! | quantity | resolution | why |
//! |---|---|---|
//! | angle difference (dysmetria, final error, oscillation amplitude) | 0.5° | goniometry and motion capture of the elbow resolve about 0.5°; Bhanpuri's dysmetria SDs are degrees |
//! | early-velocity difference | 2 °/s | velocities differentiated from such angles at 100–1000 Hz, and Bhanpuri's early-velocity SDs of several °/s |
//! | velocity quotient | 0.1 | Kalveram's quotients are read off velocity traces (≈ 0.5 and ≈ 2); 0.1 is one fifth of the smallest distance from 1 they report |
//! | feedback share | 2 percentage points | the paper states its bounds (34 %, 16 %) to whole percent of a model quantity |
//! | force rise | 5 N | 2–5 % of the elbow flexor's peak forces in these runs (100–250 N), the smallest difference Fig. 9's curves show |
//! | tracking RMS to minimum jerk | 0.1° | a comparison with the plan, not a measurement: the resolution of the figures |

use std::fmt;

/// Angle differences [°].
pub const ANGLE: f64 = 0.5;
/// Early-velocity differences [°/s].
pub const VELOCITY: f64 = 2.0;
/// Velocity quotients [–].
pub const QUOTIENT: f64 = 0.1;
/// Feedback shares [percentage points].
pub const SHARE: f64 = 2.0;
/// Force rises [N].
pub const FORCE: f64 = 5.0;
/// Tracking RMS to the minimum-jerk plan [°].
pub const TRACKING: f64 = 0.1;

/// How a finding stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Class {
    /// A margin is ≤ 0 or undefined, or a condition is broken.
    Fails,
    /// Every margin is positive, one below its resolution.
    BelowResolution,
    /// Every margin is at least its resolution.
    Holds,
}

impl fmt::Display for Class {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Fails => "fails",
            Self::BelowResolution => "holds, below resolution",
            Self::Holds => "holds",
        })
    }
}

/// One margin of a finding: by how much (> 0) a quantity is on the finding's side, in its
/// unit.
#[derive(Debug, Clone, PartialEq)]
pub struct Margin {
    /// What is measured (e.g. "Δ dysmetria along ↑").
    pub quantity: String,
    /// The margin [`unit`](Self::unit); NaN where undefined.
    pub value: f64,
    /// Its unit ("°", "°/s", "–", "%", "N").
    pub unit: &'static str,
    /// The smallest margin an experiment could see, in the same unit.
    pub resolution: f64,
}

impl Margin {
    /// A margin.
    pub fn new(
        quantity: impl Into<String>,
        value: f64,
        unit: &'static str,
        resolution: f64,
    ) -> Self {
        Self {
            quantity: quantity.into(),
            value,
            unit,
            resolution,
        }
    }

    /// Its class alone.
    pub fn class(&self) -> Class {
        if !(self.value > 0.0) {
            Class::Fails
        } else if self.value < self.resolution {
            Class::BelowResolution
        } else {
            Class::Holds
        }
    }

    /// The margin in resolutions, clipped to [−1, 1] (−1 where undefined).
    pub fn scaled(&self) -> f64 {
        let s = self.value / self.resolution;
        if s.is_nan() {
            -1.0
        } else {
            s.clamp(-1.0, 1.0)
        }
    }
}

impl fmt::Display for Margin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let unit = if self.unit == "–" {
            String::new()
        } else if self.unit == "°" {
            self.unit.to_owned()
        } else {
            format!(" {}", self.unit)
        };
        write!(
            f,
            "{} {:+.2}{unit} (resolution {}{unit})",
            self.quantity, self.value, self.resolution
        )
    }
}

/// One finding of spec §8.1, checked on the runs.
#[derive(Debug, Clone, PartialEq)]
pub struct Finding {
    /// What the paper reports.
    pub name: String,
    /// The numbers behind the verdict.
    pub detail: String,
    /// Its margins (all must hold).
    pub margins: Vec<Margin>,
    /// A condition that fails the finding whatever its margins: (met, what it is).
    pub condition: Option<(bool, String)>,
}

impl Finding {
    /// A finding from its margins.
    pub fn new(name: impl Into<String>, detail: impl Into<String>, margins: Vec<Margin>) -> Self {
        Self {
            name: name.into(),
            detail: detail.into(),
            margins,
            condition: None,
        }
    }

    /// The same with a condition.
    pub fn with_condition(mut self, met: bool, what: impl Into<String>) -> Self {
        self.condition = Some((met, what.into()));
        self
    }

    /// The class: the worst of its margins', `fails` if the condition is broken or there is
    /// no margin.
    pub fn class(&self) -> Class {
        if matches!(self.condition, Some((false, _))) {
            return Class::Fails;
        }
        self.margins
            .iter()
            .map(Margin::class)
            .min()
            .unwrap_or(Class::Fails)
    }

    /// Whether it holds above resolution (what "N of 16" counts).
    pub fn holds(&self) -> bool {
        self.class() == Class::Holds
    }

    /// The smallest margin in resolutions, clipped to [−1, 1] (−1 if the condition is
    /// broken): the score's tie-breaker in `arm26 explore`.
    pub fn scaled_margin(&self) -> f64 {
        if matches!(self.condition, Some((false, _))) {
            return -1.0;
        }
        self.margins
            .iter()
            .map(Margin::scaled)
            .fold(1.0f64, f64::min)
    }

    /// The margins as one line ("Δ dysmetria +0.61° (resolution 0.5°); …").
    pub fn margin_text(&self) -> String {
        let mut parts: Vec<String> = self.margins.iter().map(ToString::to_string).collect();
        if let Some((met, what)) = &self.condition {
            parts.push(format!("{what}: {}", if *met { "yes" } else { "NO" }));
        }
        parts.join("; ")
    }
}

/// How many findings are in each class: (holds, below resolution, fails).
pub fn tally(findings: &[Finding]) -> (usize, usize, usize) {
    findings
        .iter()
        .fold((0, 0, 0), |(h, b, f), x| match x.class() {
            Class::Holds => (h + 1, b, f),
            Class::BelowResolution => (h, b + 1, f),
            Class::Fails => (h, b, f + 1),
        })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_margin_below_resolution_is_its_own_class() {
        let f = Finding::new(
            "inertia_plus overshoots",
            "",
            vec![
                Margin::new("Δd open loop", 0.06, "°", ANGLE),
                Margin::new("−Δd torque model", 0.8, "°", ANGLE),
            ],
        );
        assert_eq!(f.class(), Class::BelowResolution);
        assert!(!f.holds());
        assert!((f.scaled_margin() - 0.12).abs() < 1e-12);
        assert_eq!(f.class().to_string(), "holds, below resolution");
        assert!(f
            .margin_text()
            .contains("Δd open loop +0.06° (resolution 0.5°)"));
        let g = Finding::new("q", "", vec![Margin::new("1 − q", 0.38, "–", QUOTIENT)]);
        assert!(g.holds());
        assert_eq!(tally(&[f.clone(), g.clone()]), (1, 1, 0));
        let h = g.with_condition(false, "movement not reversed");
        assert_eq!(h.class(), Class::Fails);
        assert_eq!(h.scaled_margin(), -1.0);
        let nan = Finding::new("n", "", vec![Margin::new("x", f64::NAN, "°", ANGLE)]);
        assert_eq!(nan.class(), Class::Fails);
        assert_eq!(nan.scaled_margin(), -1.0);
        assert_eq!(tally(&[f, nan]), (0, 1, 1));
    }
}
