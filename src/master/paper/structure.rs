//! The structure of the paper's triphasic open loop (§2.2.2, Figure 3), as a requirement a
//! control setting must meet before any of its findings count. The paper draws the pattern
//! from the three EMG phases of fast movements: "during the acceleration phase, mainly the
//! agonist muscles are active", then a braking phase whose stimulation u_dec is found
//! "analogously to u_final but with a lower level of co-contraction", then the final hold
//! from t2 = 0.7 s. For every movement of a setting:
//!
//! 1. every agonist's u_acc lies above both its u0 and its u_final, by at least [`BURST`]
//!    (10 %) of the higher of the two: an agonist burst, not an unloading of the
//!    antagonists. "Above" alone let the search settle 1 % over the final hold, a burst no
//!    EMG would show; the 10 % is our reading of "mainly the agonist muscles are active";
//! 2. the antagonists are at u_min during the acceleration phase;
//! 3. the braking co-contraction lies strictly below the final one (u_des,dec < u_des), so
//!    u_dec differs from u_final;
//! 4. t1 < t2 = 0.7 s.
//!
//! `arm26 calibrate` searches u_acc and t1 only inside this region
//! ([`crate::master::calibration::open_loop_fit::open_loop_bounds`]) and reports the checks,
//! `arm26 explore` discards a setting that breaks one, and `summary.md` lists them.

use crate::control::triphasic::ONSET;
use crate::control::Triphasic;
use crate::model::{MUSCLE_NAMES, N_MUSCLES};

/// The paper's start of the final phase [s].
pub const PAPER_T2: f64 = 0.7;

/// Smallest agonist burst, relative to the agonist's higher holding level (u0 or u_final)
/// [–]: u_acc ≥ (1 + BURST) · max(u0, u_final).
pub const BURST: f64 = 0.1;

/// One structure check of one movement.
#[derive(Debug, Clone, PartialEq)]
pub struct StructureCheck {
    /// The movement (flexion, flexion_dynamic, extension_dynamic).
    pub movement: String,
    /// What is required.
    pub requirement: &'static str,
    /// Whether it is met.
    pub holds: bool,
    /// The numbers behind the verdict.
    pub detail: String,
}

/// The four checks of one movement's open loop, `u_des` and `u_des_dec` being the
/// co-contraction targets its u_final and u_dec were computed with.
pub fn check(movement: &str, p: &Triphasic, u_des: f64, u_des_dec: f64) -> Vec<StructureCheck> {
    let agonists: Vec<usize> = (0..N_MUSCLES)
        .filter(|&i| p.involved[i] && p.agonists[i])
        .collect();
    let antagonists: Vec<usize> = (0..N_MUSCLES)
        .filter(|&i| p.involved[i] && !p.agonists[i])
        .collect();
    let mut out = Vec::with_capacity(4);
    let mut push = |requirement, holds, detail: String| {
        out.push(StructureCheck {
            movement: movement.into(),
            requirement,
            holds,
            detail,
        });
    };
    // 1. the agonist burst, muscle by muscle (the bound itself passes: 1e-12 relative)
    let mut burst = !agonists.is_empty();
    let mut parts = Vec::new();
    for &i in &agonists {
        let hold = p.u0[i].max(p.u_final[i]);
        burst &= p.u_acc >= hold * (1.0 + BURST) * (1.0 - 1e-12);
        parts.push(format!(
            "{}: u0 {:.4}, u_final {:.4} (burst {:+.0} % over the higher)",
            MUSCLE_NAMES[i],
            p.u0[i],
            p.u_final[i],
            100.0 * (p.u_acc / hold - 1.0)
        ));
    }
    push(
        "every agonist's u_acc at least 10 % above its u0 and its u_final",
        burst,
        format!("u_acc {:.4} vs {}", p.u_acc, parts.join("; ")),
    );
    // 2. the antagonists at u_min, read off the pattern itself in the acceleration phase
    let mid = 0.5 * (ONSET + p.t1);
    let u = p.open_loop(mid);
    let quiet = !antagonists.is_empty()
        && p.t1 > ONSET
        && antagonists.iter().all(|&i| u[i] == p.u_min)
        && antagonists.iter().all(|&i| p.u_min <= p.u0[i]);
    push(
        "the antagonists at u_min during the acceleration phase",
        quiet,
        format!(
            "u_min {:.4}; antagonists {} at {}",
            p.u_min,
            antagonists
                .iter()
                .map(|&i| MUSCLE_NAMES[i])
                .collect::<Vec<_>>()
                .join(", "),
            antagonists
                .iter()
                .map(|&i| format!("{:.4}", u[i]))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    );
    // 3. braking co-contraction below the final one
    let differs = (0..N_MUSCLES)
        .filter(|&i| p.involved[i])
        .map(|i| (p.u_dec[i] - p.u_final[i]).abs())
        .fold(0.0f64, f64::max);
    push(
        "a braking co-contraction strictly below the final one (u_des,dec < u_des, u_dec ≠ u_final)",
        u_des_dec < u_des && differs > 0.0,
        format!(
            "u_des,dec {u_des_dec:.4} vs u_des {u_des:.4} (ratio {:.3}); largest |u_dec − u_final| {differs:.4}",
            u_des_dec / u_des
        ),
    );
    // 4. the phase times
    push(
        "t1 < t2 = 0.7 s",
        p.t1 < p.t2 && (p.t2 - PAPER_T2).abs() < 1e-12 && p.t1 > ONSET,
        format!("t1 {:.4} s, t2 {:.4} s", p.t1, p.t2),
    );
    out
}

/// Whether every check holds.
pub fn all_hold(checks: &[StructureCheck]) -> bool {
    !checks.is_empty() && checks.iter().all(|c| c.holds)
}

/// The checks that fail, one line each (empty when all hold).
pub fn failures(checks: &[StructureCheck]) -> Vec<String> {
    checks
        .iter()
        .filter(|c| !c.holds)
        .map(|c| format!("{}: {} ({})", c.movement, c.requirement, c.detail))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pattern(u_acc: f64, t1: f64) -> Triphasic {
        Triphasic {
            u0: [0.15, 0.15, 0.10, 0.18, 0.14, 0.15],
            u_acc,
            u_min: 0.005,
            t1,
            t2: 0.7,
            u_dec: [0.15, 0.15, 0.08, 0.06, 0.08, 0.07],
            u_final: [0.15, 0.15, 0.17, 0.12, 0.16, 0.15],
            agonists: [false, false, true, false, true, false],
            involved: [false, false, true, true, true, true],
        }
    }

    #[test]
    fn a_burst_above_both_holding_levels_with_a_lower_braking_level_passes() {
        let c = check("flexion", &pattern(0.25, 0.2), 0.15, 0.075);
        assert_eq!(c.len(), 4);
        assert!(all_hold(&c), "{:?}", failures(&c));
    }

    #[test]
    fn each_breach_of_the_structure_is_reported() {
        // u_acc below the agonists' holding level: the unloading pattern, not a burst
        let c = check("flexion", &pattern(0.066, 0.38), 0.15, 0.075);
        assert!(!c[0].holds && c[1].holds && c[2].holds && c[3].holds);
        assert!(
            failures(&c)[0].contains("u_acc 0.0660"),
            "{:?}",
            failures(&c)
        );
        // u_acc between u0 and u_final of Elbow_flexor (0.10 and 0.17)
        assert!(!check("flexion", &pattern(0.16, 0.2), 0.15, 0.075)[0].holds);
        // above both, but by less than the burst: 0.18 is 6 % over 0.17
        assert!(!check("flexion", &pattern(0.18, 0.2), 0.15, 0.075)[0].holds);
        // exactly at the bound of the search
        let at = 0.17 * (1.0 + BURST);
        assert!(check("flexion", &pattern(at, 0.2), 0.15, 0.075)[0].holds);
        // braking equal to the final co-contraction
        let mut p = pattern(0.25, 0.2);
        p.u_dec = p.u_final;
        let c = check("flexion", &p, 0.15, 0.15);
        assert!(!c[2].holds && !all_hold(&c));
        // t1 at t2, and a t2 other than the paper's
        assert!(!check("flexion", &pattern(0.25, 0.7), 0.15, 0.075)[3].holds);
        let mut p = pattern(0.25, 0.2);
        p.t2 = 0.8;
        assert!(!check("flexion", &p, 0.15, 0.075)[3].holds);
        // antagonists not at u_min
        let mut p = pattern(0.25, 0.2);
        p.u_min = 0.2;
        assert!(!check("flexion", &p, 0.15, 0.075)[1].holds);
    }
}
