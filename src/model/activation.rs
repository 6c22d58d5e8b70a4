//! Hatze (1977) activation dynamics with fibre-length dependence, in the form of
//! Kistemaker et al. (2006) and Rockenfeller et al. (2015). Model-spec §2.
//!
//! State γ [–] (relative free Ca²⁺ concentration), input the stimulation u ∈ [0, 1] [–]
//! (clamped by the caller, paper eq. 1), output the activity q ∈ [q0, 1] [–] that drives the
//! MTU model.
//!
//! - γ̇ = m (u − γ)
//! - ρ(ℓ) = c η (k − 1) ℓ / (k − ℓ), ℓ = l_CE / l_CE,opt
//! - q = (q0 + (ρ γ)^ν) / (1 + (ρ γ)^ν)
//!
//! Departures (guards at states the group's model never reaches):
//! - γ < 0 is read as 0 and q is bounded below by q0, as the issue requires.
//! - For ℓ ≥ k the length factor has its pole (ρ → ∞): q = 1 there, the limit from below.
//!
//! Order of evaluation (same equation, different rounding; for speed): with ν = 3 (both
//! standard sets) and ℓ < k, q = (q0 d³ + m³) / (d³ + m³) with ρ γ = m / d, one division
//! instead of two; it agrees with the two-division form to 1e-15 relative.

use super::params::ActivationParams;

/// Rate of change of γ for stimulation `u` [1/s].
#[inline]
pub fn gamma_dot(p: &ActivationParams, u: f64, gamma: f64) -> f64 {
    p.m * (u - gamma)
}

/// Length factor ρ(ℓ) of Hatze's model for ℓ = l_CE / l_CE,opt [–]; ∞ at and beyond ℓ = k.
#[inline]
pub fn rho(p: &ActivationParams, l_rel: f64) -> f64 {
    if l_rel >= p.k {
        f64::INFINITY
    } else {
        p.c * p.eta * (p.k - 1.0) * l_rel / (p.k - l_rel)
    }
}

/// Activity q(γ, ℓ) ∈ [q0, 1] [–].
#[inline]
pub fn activity(p: &ActivationParams, gamma: f64, l_rel: f64) -> f64 {
    if p.nu == 3.0 && l_rel < p.k {
        // the standard exponent, with ρ γ = m / d: q = (q0 d³ + m³) / (d³ + m³), one
        // division instead of two (d = k − ℓ ≥ ulp(k)/2 > 0, so d³ cannot underflow)
        let m = (p.c * p.eta * (p.k - 1.0) * l_rel * gamma.max(0.0)).max(0.0);
        let d = p.k - l_rel;
        let (m3, d3) = (m * m * m, d * d * d);
        let q = (p.q0 * d3 + m3) / (d3 + m3);
        return if q.is_finite() { q.max(p.q0) } else { 1.0 };
    }
    let r = rho(p, l_rel);
    if r.is_infinite() && gamma > 0.0 {
        return 1.0;
    }
    let x = super::muscle::pow_fast((r * gamma.max(0.0)).max(0.0), p.nu);
    let q = (p.q0 + x) / (1.0 + x);
    if q.is_finite() {
        q.max(p.q0)
    } else {
        1.0
    }
}

#[cfg(test)]
mod tests {
    use super::{activity, rho, ActivationParams};

    #[test]
    fn one_division_form_agrees_with_the_two_division_form() {
        let p = ActivationParams::default();
        assert_eq!(p.nu, 3.0);
        let mut worst: f64 = 0.0;
        for i in 0..=400 {
            // ℓ from −0.5 to just below k, γ from −0.1 to 1.1
            let l_rel = -0.5 + (p.k - 1e-9 + 0.5) * f64::from(i) / 400.0;
            for j in 0..=120 {
                let gamma = -0.1 + 1.2 * f64::from(j) / 120.0;
                let x = (rho(&p, l_rel) * gamma.max(0.0)).max(0.0).powi(3);
                let want = ((p.q0 + x) / (1.0 + x)).max(p.q0);
                let got = activity(&p, gamma, l_rel);
                worst = worst.max((got - want).abs() / want);
            }
        }
        assert!(worst <= 1e-15, "{worst:e}");
        // the pole and beyond, and a negative γ there
        assert_eq!(activity(&p, 0.5, p.k), 1.0);
        assert_eq!(activity(&p, 0.5, p.k + 1.0), 1.0);
        assert_eq!(activity(&p, -0.5, p.k + 1.0), p.q0);
    }
}
