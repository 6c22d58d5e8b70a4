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
