//! Hill-type muscle–tendon unit of Haeufle et al. (2014, J Biomech 47:1531), with serial
//! damping: contractile element (CE) ∥ parallel elastic element (PEE), in series with
//! [serial elastic element (SEE) ∥ serial damping element (SDE)]. Model-spec §1.
//!
//! Inputs: MTU length l_MTU [m], its rate l̇_MTU [m/s], the state l_CE [m] and the
//! activity q [–] from `activation.rs`. Outputs: l̇_CE [m/s] from the closed-form solution
//! of the force balance (spec §1.6), and every element force [N].
//!
//! Departures:
//! - The two roots of the quadratic in l̇_CE are evaluated in the cancellation-safe form
//!   (`2 C0 / (−C1 ± √D)` where `−C1 ∓ √D` would cancel); the reference MATLAB evaluates
//!   the textbook form. Both agree to rounding where the textbook form is accurate, and the
//!   safe form stays finite as C2 → 0.
//! - `q F_isom` in the eccentric constant B_rel,e is bounded below by 1e-300 so an
//!   underflowing F_isom at absurd lengths cannot divide by zero.
//! - A negative discriminant gives l̇_CE = 0, as in the reference code (spec §1.6 step 3).
//! - Order of evaluation (same equations, different rounding; for speed): C2, C1, C0 are
//!   formed as X + Y·F_isom; the eccentric quadratic is multiplied through by
//!   q F_isom + A_rel instead of forming B_rel,e; F_CE and F_SDE are computed from the
//!   root's numerator and denominator, F_SDE = (d_SE,max (1 − R_SE) h + C2)(l̇_MTU − l̇_CE)
//!   with h = F_CE/F_max + A; the branch (v > 0) is read from the signs of the concentric
//!   coefficients. On the authors' 564 logged samples the results move by at most
//!   3.1e-16 m/s in l̇_CE and 3.5e-13 N in the forces (≤ 1.2e-15 of l_opt·B_rel,0 and of
//!   F_max) against the order of the spec's equations.

use super::params::MtuParams;

/// `x^e` with the exponents of the standard sets done without `powf` (faster, and exact
/// for the integer ones). `x` must be ≥ 0.
#[inline]
pub(crate) fn pow_fast(x: f64, e: f64) -> f64 {
    if e == 1.5 {
        x * x.sqrt()
    } else if e == 2.5 {
        x * x * x.sqrt()
    } else if e == 3.0 {
        x * x * x
    } else if e == 2.0 {
        x * x
    } else {
        x.powf(e)
    }
}

/// An exponent of the force–length curves, classified once so that evaluating `x^e` is
/// a branch on an integer instead of a chain of float compares (same values as `pow_fast`).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Exponent {
    ThreeHalves,
    FiveHalves,
    Three,
    Two,
    Other(f64),
}

impl Exponent {
    fn new(e: f64) -> Self {
        if e == 1.5 {
            Self::ThreeHalves
        } else if e == 2.5 {
            Self::FiveHalves
        } else if e == 3.0 {
            Self::Three
        } else if e == 2.0 {
            Self::Two
        } else {
            Self::Other(e)
        }
    }

    /// `x^e` for `x` ≥ 0, as [`pow_fast`].
    #[inline]
    fn pow(self, x: f64) -> f64 {
        match self {
            Self::ThreeHalves => x * x.sqrt(),
            Self::FiveHalves => x * x * x.sqrt(),
            Self::Three => x * x * x,
            Self::Two => x * x,
            Self::Other(e) => x.powf(e),
        }
    }
}

/// A muscle–tendon unit: its parameters with the derived constants of spec §1.2–1.5.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mtu {
    /// The parameters it was built from.
    pub params: MtuParams,
    /// PEE rest length l_PEE,0 = L_PEE,0 · l_CE,opt [m].
    pub l_pee0: f64,
    /// PEE stiffness K_PEE [N/m^ν_PEE].
    pub k_pee: f64,
    /// End of the SEE toe region l_SEE,nll = (1 + ΔU_SEE,nll) l_SEE,0 [m].
    pub l_see_nll: f64,
    /// SEE toe exponent ν_SEE = ΔU_SEE,nll / ΔU_SEE,l [–].
    pub nu_see: f64,
    /// SEE toe stiffness K_SEE,nl [N/m^ν_SEE].
    pub k_see_nl: f64,
    /// SEE linear stiffness K_SEE,l [N/m].
    pub k_see_l: f64,
    /// Maximum SDE damping d_SE,max [N s/m].
    pub d_se_max: f64,
    /// Reciprocals and products of the parameters, so an evaluation divides twice.
    fast: Fast,
}

/// Derived constants of the hot path (reciprocals, products; each a rounding of the
/// quantity the spec writes).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Fast {
    /// 1 / l_CE,opt [1/m].
    inv_l_opt: f64,
    /// 1 / F_max [1/N].
    inv_f_max: f64,
    /// 1 / ΔW_des and 1 / ΔW_asc [–].
    inv_w: [f64; 2],
    /// ν_CE,des, ν_CE,asc, ν_PEE, ν_SEE.
    nu: [Exponent; 4],
    /// A_rel,0 / 4 [–] and B_rel,0 / 7 [1/s].
    a_q: f64,
    b_q: f64,
    /// 1 − R_SE [–].
    one_minus_r: f64,
    /// l_CE,opt · d_SE,max [N s].
    l_d: f64,
    /// d_SE,max · R_SE and d_SE,max · (1 − R_SE) [N s/m].
    d_r: f64,
    d_omr: f64,
    /// (1 − F_e) / S_e [–].
    ecc: f64,
}

/// Every quantity of one MTU evaluation.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MtuForces {
    /// CE contraction velocity l̇_CE (negative = shortening) [m/s].
    pub v_ce: f64,
    /// Isometric force–length factor F_isom [–].
    pub f_isom: f64,
    /// CE force [N].
    pub f_ce: f64,
    /// PEE force [N].
    pub f_pee: f64,
    /// SEE force [N].
    pub f_see: f64,
    /// SDE force [N].
    pub f_sde: f64,
    /// MTU force F_MTU = F_SEE + F_SDE [N].
    pub f_mtu: f64,
}

impl Mtu {
    /// Derives the constants of spec §1.2, §1.3 and §1.5 from the parameters.
    pub fn new(p: MtuParams) -> Self {
        let l_pee0 = p.l_pee0_rel * p.l_ce_opt;
        let k_pee =
            p.f_pee * p.f_max / (p.l_ce_opt * (p.delta_w_des + 1.0 - p.l_pee0_rel)).powf(p.nu_pee);
        let l_see_nll = (1.0 + p.delta_u_see_nll) * p.l_see0;
        let nu_see = p.delta_u_see_nll / p.delta_u_see_l;
        let k_see_nl = p.delta_f_see0 / (p.delta_u_see_nll * p.l_see0).powf(nu_see);
        let k_see_l = p.delta_f_see0 / (p.delta_u_see_l * p.l_see0);
        let d_se_max = p.d_se * p.f_max * p.a_rel0 / (p.l_ce_opt * p.b_rel0);
        let fast = Fast {
            inv_l_opt: 1.0 / p.l_ce_opt,
            inv_f_max: 1.0 / p.f_max,
            inv_w: [1.0 / p.delta_w_des, 1.0 / p.delta_w_asc],
            nu: [
                Exponent::new(p.nu_ce_des),
                Exponent::new(p.nu_ce_asc),
                Exponent::new(p.nu_pee),
                Exponent::new(nu_see),
            ],
            a_q: p.a_rel0 / 4.0,
            b_q: p.b_rel0 / 7.0,
            one_minus_r: 1.0 - p.r_se,
            l_d: p.l_ce_opt * d_se_max,
            d_r: d_se_max * p.r_se,
            d_omr: d_se_max * (1.0 - p.r_se),
            ecc: (1.0 - p.f_e) / p.s_e,
        };
        Self {
            params: p,
            l_pee0,
            k_pee,
            l_see_nll,
            nu_see,
            k_see_nl,
            k_see_l,
            d_se_max,
            fast,
        }
    }

    /// Relative fibre length ℓ = l_CE / l_CE,opt (by the stored reciprocal) [–].
    #[inline]
    pub fn relative_length(&self, l_ce: f64) -> f64 {
        l_ce * self.fast.inv_l_opt
    }

    /// Isometric force–length relation F_isom(l_CE) (spec §1.1) [–].
    #[inline]
    pub fn f_isom(&self, l_ce: f64) -> f64 {
        let fast = &self.fast;
        let x = l_ce * fast.inv_l_opt - 1.0;
        let k = usize::from(x < 0.0);
        // |x| / ΔW of the limb x is on, without waiting for the compare: the other limb's
        // product has the opposite sign (same value as `(x * fast.inv_w[k]).abs()`)
        let y = (x * fast.inv_w[0]).max(-x * fast.inv_w[1]);
        (-fast.nu[k].pow(y)).exp()
    }

    /// PEE force F_PEE(l_CE) (spec §1.2) [N].
    #[inline]
    pub fn f_pee(&self, l_ce: f64) -> f64 {
        if l_ce >= self.l_pee0 {
            self.k_pee * self.fast.nu[2].pow(l_ce - self.l_pee0)
        } else {
            0.0
        }
    }

    /// SEE force F_SEE(l_SEE) (spec §1.3) [N]; zero while the tendon is slack.
    #[inline]
    pub fn f_see(&self, l_see: f64) -> f64 {
        let l0 = self.params.l_see0;
        if l_see <= l0 {
            0.0
        } else if l_see < self.l_see_nll {
            self.k_see_nl * self.fast.nu[3].pow(l_see - l0)
        } else {
            self.params.delta_f_see0 + self.k_see_l * (l_see - self.l_see_nll)
        }
    }

    /// Solves the force balance for l̇_CE and returns every element force (spec §1.4–1.6).
    ///
    /// `l_mtu` [m], `dl_mtu` = l̇_MTU [m/s], `l_ce` [m], `q` = activity [–] (≥ q0 > 0).
    #[inline(always)]
    pub fn evaluate(&self, l_mtu: f64, dl_mtu: f64, l_ce: f64, q: f64) -> MtuForces {
        let p = &self.params;
        let fast = &self.fast;
        let f_max = p.f_max;
        let l_opt = p.l_ce_opt;
        let omr = fast.one_minus_r;
        let d_omr = fast.d_omr;
        let w = dl_mtu;
        // F_isom is the long chain (√ and exp): everything that does not need it is formed
        // while it runs, and it enters each coefficient through one multiply and one add.
        let f_isom = self.f_isom(l_ce);
        let f_pee = self.f_pee(l_ce);
        let f_see = self.f_see((l_mtu - l_ce).abs());
        let pee_rel = f_pee * fast.inv_f_max;
        let u = f_see - f_pee;
        let qf = q * f_isom;
        // (1 − R_SE) q: the F_isom coefficient of s = R_SE + (1 − R_SE)(q F_isom + F_PEE/F_max)
        let omr_q = omr * q;
        let s0 = p.r_se + omr * pee_rel;
        // C2 at A = 0: d_SE,max (R_SE + (1 − R_SE) F_PEE/F_max)
        let c2_0 = fast.d_r + d_omr * pee_rel;

        // concentric Hill constants (spec §1.4): A_rel = a0 + a1 F_isom (L_A = 1 or F_isom)
        let alpha = fast.a_q * (1.0 + 3.0 * q);
        let b_rel = fast.b_q * (3.0 + 4.0 * q);
        let (a0, a1) = if l_ce < l_opt {
            (alpha, 0.0)
        } else {
            (0.0, alpha)
        };
        let a_rel = a0 + a1 * f_isom;

        // coefficients of C2 v² + C1 v + C0 = 0 (spec §1.6), each as X + Y F_isom:
        // D0 = bl s with bl = l_opt B_rel d_SE,max; C2 = c2_0 − d_SE,max (1 − R_SE) A_rel;
        // C1 = −C2 w − D0 − F_SEE + F_PEE − F_max A_rel; C0 = D0 w + l_opt B_rel imbalance
        let bl = b_rel * fast.l_d;
        let lb_c = l_opt * b_rel;
        let k1 = d_omr * w - f_max;
        let c2_c = (c2_0 - d_omr * a0) - d_omr * a1 * f_isom;
        let c1 = (-c2_0 * w - bl * s0 - u + a0 * k1) + (a1 * k1 - bl * omr_q) * f_isom;
        let c0 = (bl * s0 * w + lb_c * u) + (bl * omr_q * w - lb_c * f_max * q) * f_isom;
        let disc = discriminant(c2_c, c1, c0);
        // on each branch: A, l_opt B = lb / g, C2, q F_isom + A, and v = num / den
        let (a, lb, g, c2, qa, num, den);
        if !concentric_root_is_positive(disc, c2_c, c1, c0) {
            (num, den) = root_with(disc, c2_c, c1, c0, false);
            (a, lb, g, qa) = (a_rel, lb_c, 1.0, qf + a_rel);
            c2 = c2_c;
        } else {
            // eccentric branch: constants from the concentric ones (spec §1.4),
            // B_rel,e = B_rel (1 − F_e) / (S_e (1 + A_rel / (q F_isom))) = b_num / g with
            // g = q F_isom + A_rel. The quadratic is multiplied through by g, so B_rel,e is
            // never formed; its roots are unchanged.
            let qfm = qf.max(1e-300);
            let mut b_num = b_rel * fast.ecc * qfm;
            let mut g_e = qfm + a_rel;
            if !(g_e >= 1e-100) {
                // F_isom underflowing at absurd lengths: divide, so that g² cannot
                // underflow in the discriminant
                b_num /= g_e;
                g_e = 1.0;
            }
            // A_rel,e = −F_e q F_isom
            let fe_q = p.f_e * q;
            a = -fe_q * f_isom;
            c2 = c2_0 + d_omr * fe_q * f_isom;
            // −C2 w − F_SEE + F_PEE − F_max A_rel,e, and C0 / b_num
            let e1 = (-c2_0 * w - u) + (f_max * fe_q - d_omr * fe_q * w) * f_isom;
            let e0 = (fast.l_d * s0 * w + l_opt * u)
                + (fast.l_d * omr_q * w - l_opt * f_max * q) * f_isom;
            let d0 = b_num * (fast.l_d * s0 + fast.l_d * omr_q * f_isom);
            let (c2_g, c1, c0) = (c2 * g_e, e1 * g_e - d0, b_num * e0);
            (num, den) = root_with(discriminant(c2_g, c1, c0), c2_g, c1, c0, true);
            lb = l_opt * b_num;
            g = g_e;
            qa = q * (1.0 - p.f_e) * f_isom;
        }
        let v = num / den;
        // F_CE = F_max ((q F_isom + A) / (1 − v / (l_opt B)) − A); with v = num / den,
        // 1 / (1 − v / (l_opt B)) = lb den / (lb den − num g): no wait for the division
        // that gives v. F_SDE = d_SE,max ((1 − R_SE)(F_CE + F_PEE)/F_max + R_SE)(w − v)
        // = (d_SE,max (1 − R_SE) h + C2)(w − v) with h = F_CE/F_max + A.
        let lbd = lb * den;
        let h = qa * lbd / (lbd - num * g);
        let f_ce = f_max * (h - a);
        let f_sde = (d_omr * h + c2) * (w - v);
        MtuForces {
            v_ce: v,
            f_isom,
            f_ce,
            f_pee,
            f_see,
            f_sde,
            f_mtu: f_see + f_sde,
        }
    }
}

/// Discriminant c1² − 4 c2 c0 of c2 v² + c1 v + c0 = 0.
#[inline]
fn discriminant(c2: f64, c1: f64, c0: f64) -> f64 {
    c1 * c1 - 4.0 * c2 * c0
}

/// Whether `root_with(disc, c2, c1, c0, false)` gives v > 0, from signs alone (no √, no
/// division): for c1 < 0 that root is −2 c0 / t with t < 0, for c1 ≥ 0 it is t / (−2 c2)
/// with t = c1 + √D ≥ 0, zero only when c1 = D = 0. (It differs from the quotient's sign
/// only where the quotient underflows to zero, |v| < 5e-324 m/s.)
#[inline]
fn concentric_root_is_positive(disc: f64, c2: f64, c1: f64, c0: f64) -> bool {
    disc >= 0.0
        && if c1 >= 0.0 {
            c2 < 0.0 && (c1 > 0.0 || disc > 0.0)
        } else {
            c0 > 0.0
        }
}

/// Root of c2 v² + c1 v + c0 = 0: `(−c1 − √D)/(2 c2)` (`plus = false`) or
/// `(−c1 + √D)/(2 c2)` (`plus = true`), in a form without cancellation, as the pair
/// (numerator, denominator) of the quotient that gives it; (0, 1) when D < 0 or the
/// denominator is 0. `disc` = [`discriminant`]`(c2, c1, c0)`.
#[inline]
fn root_with(disc: f64, c2: f64, c1: f64, c0: f64, plus: bool) -> (f64, f64) {
    if !(disc >= 0.0) {
        return (0.0, 1.0);
    }
    // t = c1 + sign(c1)·√D never cancels. For c1 ≥ 0, −t/2 is the numerator of the minus
    // root (minus = t/(−2 c2), plus = −2 c0/t); for c1 < 0 that of the plus root. The
    // factors 2 are exact, so each quotient is the one of the textbook form's rounding.
    let sq = disc.sqrt();
    let t = if c1 >= 0.0 { c1 + sq } else { c1 - sq };
    let (num, den) = if plus != (c1 >= 0.0) {
        (t, -2.0 * c2)
    } else {
        (-2.0 * c0, t)
    };
    if den == 0.0 {
        (0.0, 1.0)
    } else {
        (num, den)
    }
}

#[cfg(test)]
mod tests {
    use super::{concentric_root_is_positive, discriminant, Mtu, MtuForces};
    use crate::model::params::MtuParams;

    /// The root as the quotient `evaluate` takes.
    fn root(c2: f64, c1: f64, c0: f64, plus: bool) -> f64 {
        let (num, den) = super::root_with(super::discriminant(c2, c1, c0), c2, c1, c0, plus);
        num / den
    }

    #[test]
    fn negative_discriminant_gives_zero() {
        // v² + 1 = 0 has no real root: the reference code's fallback v = 0 (spec §1.6).
        // A scan of 2·10⁶ random physical MTU inputs, with R_SE, D_SE varied too, found no
        // negative discriminant, so this path is reached only by unphysical coefficients.
        assert_eq!(root(1.0, 0.0, 1.0, false), 0.0);
        assert_eq!(root(1.0, 0.0, 1.0, true), 0.0);
        assert_eq!(root(1.0, f64::NAN, 1.0, true), 0.0);
    }

    #[test]
    fn roots_are_cancellation_free() {
        // (v − 2)(v − 3) = v² − 5v + 6 with c2 = −1 scaling: −v² + 5v − 6
        assert_eq!(root(-1.0, 5.0, -6.0, false), 3.0);
        assert_eq!(root(-1.0, 5.0, -6.0, true), 2.0);
        // 1e-20 v² − v + 1: the small root is 1 + 1e-20; the textbook form gives 0
        let small = root(1e-20, -1.0, 1.0, false);
        assert!((small - 1.0).abs() < 1e-15, "{small}");
        // c2 → 0 keeps the finite root finite
        assert_eq!(root(0.0, -2.0, 1.0, false), 0.5);
    }

    /// Spec §1.4–1.6 as written (textbook order, divisions where the spec divides), with
    /// the cancellation-safe root and the fallbacks of the module header.
    fn spec_order(m: &Mtu, l_mtu: f64, w: f64, l_ce: f64, q: f64) -> MtuForces {
        let p = &m.params;
        let (f_max, l_opt, r) = (p.f_max, p.l_ce_opt, p.r_se);
        let f_isom = m.f_isom(l_ce);
        let f_pee = m.f_pee(l_ce);
        let f_see = m.f_see((l_mtu - l_ce).abs());
        let qf = q * f_isom;
        let l_a = if l_ce < l_opt { 1.0 } else { f_isom };
        let a_rel = l_a * p.a_rel0 * (1.0 + 3.0 * q) / 4.0;
        let b_rel = p.b_rel0 * (3.0 + 4.0 * q) / 7.0;
        let coefficients = |a: f64, b: f64| {
            let d0 = l_opt * b * m.d_se_max * (r + (1.0 - r) * (qf + f_pee / f_max));
            let c2 = m.d_se_max * (r - (a - f_pee / f_max) * (1.0 - r));
            let c1 = -c2 * w - d0 - f_see + f_pee - f_max * a;
            let c0 = d0 * w + l_opt * b * (f_see - f_pee - f_max * qf);
            (c2, c1, c0)
        };
        let quotient = |(c2, c1, c0): (f64, f64, f64), plus: bool| {
            let (num, den) = super::root_with(discriminant(c2, c1, c0), c2, c1, c0, plus);
            num / den
        };
        let (mut a, mut b) = (a_rel, b_rel);
        let mut v = quotient(coefficients(a, b), false);
        if v > 0.0 {
            let qfm = qf.max(1e-300);
            b = b_rel * (1.0 - p.f_e) / (p.s_e * (1.0 + a_rel / qfm));
            a = -p.f_e * qf;
            v = quotient(coefficients(a, b), true);
        }
        let f_ce = f_max * ((qf + a) / (1.0 - v / (l_opt * b)) - a);
        let f_sde = m.d_se_max * ((1.0 - r) * (f_ce + f_pee) / f_max + r) * (w - v);
        MtuForces {
            v_ce: v,
            f_isom,
            f_ce,
            f_pee,
            f_see,
            f_sde,
            f_mtu: f_see + f_sde,
        }
    }

    /// xorshift64*: deterministic uniform numbers in [0, 1).
    fn uniform(state: &mut u64) -> f64 {
        *state ^= *state >> 12;
        *state ^= *state << 25;
        *state ^= *state >> 27;
        (state.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }

    #[test]
    fn evaluation_order_agrees_with_the_spec_order() {
        // both parameter sets, both limbs, slack/toe/linear tendon, shortening and
        // lengthening MTU, q0 … 1; the tolerance is that of tests/authors_data.rs / 1000
        let sets = [
            MtuParams::haeufle2014(),
            MtuParams::arm26_2019(414.0, 0.137, 0.204),
        ];
        let mut state = 0x9e37_79b9_7f4a_7c15;
        let (mut eccentric, mut worst_v, mut worst_f) = (0, 0.0f64, 0.0f64);
        for p in sets {
            let m = Mtu::new(p);
            for _ in 0..100_000 {
                let l_ce = p.l_ce_opt * (0.3 + 1.5 * uniform(&mut state));
                let l_mtu = l_ce + p.l_see0 * (0.97 + 0.1 * uniform(&mut state));
                let w = 2.0 * uniform(&mut state) - 1.0;
                let q = 0.005 + 0.995 * uniform(&mut state);
                let f = m.evaluate(l_mtu, w, l_ce, q);
                let g = spec_order(&m, l_mtu, w, l_ce, q);
                eccentric += usize::from(g.v_ce > 0.0);
                assert_eq!(
                    f.v_ce > 0.0,
                    g.v_ce > 0.0,
                    "branch at {l_mtu} {w} {l_ce} {q}"
                );
                let v_scale = p.l_ce_opt * p.b_rel0;
                worst_v = worst_v.max((f.v_ce - g.v_ce).abs() / g.v_ce.abs().max(v_scale));
                for (x, y) in [(f.f_ce, g.f_ce), (f.f_sde, g.f_sde), (f.f_mtu, g.f_mtu)] {
                    worst_f = worst_f.max((x - y).abs() / y.abs().max(p.f_max));
                }
                assert_eq!((f.f_isom, f.f_pee, f.f_see), (g.f_isom, g.f_pee, g.f_see));
            }
        }
        assert!(
            eccentric > 20_000,
            "eccentric branch exercised {eccentric} times"
        );
        assert!(
            worst_v < 1e-12 && worst_f < 1e-12,
            "{worst_v:e} {worst_f:e}"
        );
    }

    #[test]
    fn absurd_lengths_keep_the_bounded_eccentric_constant() {
        // F_isom underflows to 0 at 60 l_opt, so q F_isom + A_rel = 0: the 1e-300 bound of
        // the header, as before. Without the PEE the stretched tendon lengthens the CE.
        let m = Mtu::new(MtuParams {
            f_pee: 0.0,
            ..MtuParams::haeufle2014()
        });
        let l_ce = 60.0 * 0.092;
        assert_eq!(m.f_isom(l_ce), 0.0);
        let mut eccentric = 0;
        for (l_mtu, w) in [(l_ce + 0.18, 0.5), (l_ce + 0.18, -0.5), (l_ce + 0.175, 0.0)] {
            let f = m.evaluate(l_mtu, w, l_ce, 0.5);
            let g = spec_order(&m, l_mtu, w, l_ce, 0.5);
            eccentric += usize::from(g.v_ce > 0.0);
            for (x, y) in [(f.v_ce, g.v_ce), (f.f_ce, g.f_ce), (f.f_mtu, g.f_mtu)] {
                assert!(
                    x.is_finite() && (x - y).abs() <= 1e-12 * y.abs().max(1.0),
                    "{x} {y}"
                );
            }
        }
        assert_eq!(eccentric, 3);
    }

    #[test]
    fn branch_from_signs_is_the_sign_of_the_quotient() {
        // random coefficient triples of every sign and of magnitudes 1e-6 … 1e6, plus zeros
        let mut state = 0x2545_f491_4f6c_dd1d;
        let pick = |state: &mut u64| {
            let u = uniform(state);
            if u < 0.05 {
                0.0
            } else {
                let mag = 10f64.powf(12.0 * uniform(state) - 6.0);
                if u < 0.525 {
                    mag
                } else {
                    -mag
                }
            }
        };
        for _ in 0..1_000_000 {
            let (c2, c1, c0) = (pick(&mut state), pick(&mut state), pick(&mut state));
            let disc = discriminant(c2, c1, c0);
            let (num, den) = super::root_with(disc, c2, c1, c0, false);
            assert_eq!(
                concentric_root_is_positive(disc, c2, c1, c0),
                num / den > 0.0,
                "{c2} {c1} {c0}"
            );
        }
    }
}
