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
    /// A_rel,0 / 4 and B_rel,0 / 7 [–].
    a_q: f64,
    b_q: f64,
    /// 1 − R_SE [–].
    one_minus_r: f64,
    /// l_CE,opt · d_SE,max [N s].
    l_d: f64,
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
        (-fast.nu[k].pow((x * fast.inv_w[k]).abs())).exp()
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
    pub fn evaluate(&self, l_mtu: f64, dl_mtu: f64, l_ce: f64, q: f64) -> MtuForces {
        let p = &self.params;
        let fast = &self.fast;
        let f_max = p.f_max;
        let l_opt = p.l_ce_opt;
        let f_isom = self.f_isom(l_ce);
        let f_pee = self.f_pee(l_ce);
        let f_see = self.f_see((l_mtu - l_ce).abs());
        let w = dl_mtu;
        let qf = q * f_isom;
        let pee_rel = f_pee * fast.inv_f_max;
        let omr = fast.one_minus_r;

        // concentric Hill constants (spec §1.4)
        let l_a = if l_ce < l_opt { 1.0 } else { f_isom };
        let a_rel = l_a * fast.a_q * (1.0 + 3.0 * q);
        let b_rel = fast.b_q * (3.0 + 4.0 * q);

        // coefficients of C2 v² + C1 v + C0 = 0 (spec §1.6)
        let coefficients = |a: f64, b: f64| {
            let d0 = b * fast.l_d * (p.r_se + omr * (qf + pee_rel));
            let c2 = self.d_se_max * (p.r_se - (a - pee_rel) * omr);
            let c1 = -c2 * w - d0 - f_see + f_pee - f_max * a;
            let c0 = d0 * w + l_opt * b * (f_see - f_pee - f_max * qf);
            (c2, c1, c0)
        };

        let (c2, c1, c0) = coefficients(a_rel, b_rel);
        let (mut a, mut b) = (a_rel, b_rel);
        let mut v = root(c2, c1, c0, false);
        if v > 0.0 {
            // eccentric branch: constants from the concentric ones (spec §1.4),
            // B_rel,e = B_rel (1 − F_e) / (S_e (1 + A_rel / (q F_isom)))
            let qfm = qf.max(1e-300);
            b = b_rel * fast.ecc * qfm / (qfm + a_rel);
            a = -p.f_e * qf;
            let (c2, c1, c0) = coefficients(a, b);
            v = root(c2, c1, c0, true);
        }
        // F_CE = F_max ((q F_isom + A) / (1 − v / (l_opt B)) − A)
        let lb = l_opt * b;
        let f_ce = f_max * ((qf + a) * lb / (lb - v) - a);
        let f_sde = self.d_se_max * (omr * (f_ce + f_pee) * fast.inv_f_max + p.r_se) * (w - v);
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

/// Root of c2 v² + c1 v + c0 = 0: `(−c1 − √D)/(2 c2)` (`plus = false`) or
/// `(−c1 + √D)/(2 c2)` (`plus = true`), in a form without cancellation; 0 when D < 0.
#[inline]
fn root(c2: f64, c1: f64, c0: f64, plus: bool) -> f64 {
    let disc = c1 * c1 - 4.0 * c2 * c0;
    if disc.is_nan() || disc < 0.0 {
        return 0.0;
    }
    // big = −(c1 + sign(c1)·√D)/2 never cancels. For c1 ≥ 0 it is the numerator of the
    // minus root (minus = big/c2, plus = c0/big); for c1 < 0 that of the plus root.
    let sq = disc.sqrt();
    let big = if c1 >= 0.0 {
        -0.5 * (c1 + sq)
    } else {
        -0.5 * (c1 - sq)
    };
    let over_c2 = plus != (c1 >= 0.0);
    let den = if over_c2 { c2 } else { big };
    if den == 0.0 {
        0.0
    } else if over_c2 {
        big / c2
    } else {
        c0 / big
    }
}

#[cfg(test)]
mod tests {
    use super::root;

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
}
