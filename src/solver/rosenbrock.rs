//! Linearly implicit Rosenbrock 2(3) method of Shampine & Reichelt (1997), the method of
//! MATLAB's `ode23s`: L-stable, for the stiff corners where the explicit method gives up.
//! The Jacobian is formed by forward differences at every step; W = I − h d J is factored
//! by a stack-allocated LU (nalgebra), so a step allocates nothing.

use super::{next_step, Control, Outcome, Rhs, Stats};

/// The method is of order 2 and its error estimate optimistic on this plant: it runs at
/// this fraction of the requested tolerances so that its global error matches the explicit
/// pair's at the default tolerance (measured on the stiff corners in `tests/integrator.rs`).
const TIGHTER: f64 = 0.002;

/// Advances `y` from `*t` toward `t_end`. Same contract as [`super::explicit::integrate`].
pub fn integrate<const N: usize>(
    f: &mut impl Rhs<N>,
    y: &mut [f64; N],
    t: &mut f64,
    t_end: f64,
    h: &mut f64,
    ctl: &Control,
    stats: &mut Stats,
) -> Outcome {
    let d = 1.0 / (2.0 + std::f64::consts::SQRT_2);
    let e32 = 6.0 + std::f64::consts::SQRT_2;
    let mut f0 = [0.0; N];
    if !f.eval(y, &mut f0) {
        return Outcome::NonFinite;
    }
    stats.rhs += 1;
    let mut h_prop = (*h).min(ctl.h_max);
    let mut steps = 0usize;
    let mut jac = [[0.0; N]; N];
    let mut jac_valid = false;
    let mut fy = [0.0; N];
    loop {
        let (hs, last) = match next_step(*t, t_end, h_prop, &mut steps, ctl) {
            Ok(step) => step,
            Err(out) => return out,
        };
        if !jac_valid {
            // forward-difference Jacobian at y
            for j in 0..N {
                let delta = 1.5e-8 * y[j].abs().max(1e-3);
                let mut tmp = *y;
                tmp[j] += delta;
                if !f.eval(&tmp, &mut fy) {
                    return Outcome::NonFinite;
                }
                for i in 0..N {
                    jac[i][j] = (fy[i] - f0[i]) / delta;
                }
            }
            stats.rhs += N as u64;
            stats.jacobians += 1;
            jac_valid = true;
        }
        let mut w = [[0.0; N]; N];
        for i in 0..N {
            for j in 0..N {
                w[i][j] = if i == j { 1.0 } else { 0.0 } - hs * d * jac[i][j];
            }
        }
        let lu = Lu::new(w);
        let solve = |b: [f64; N]| lu.as_ref().map(|lu| lu.solve(b));
        let Some(k1) = solve(f0) else {
            stats.rejected += 1;
            h_prop = hs * 0.25;
            continue;
        };
        let y_half: [f64; N] = core::array::from_fn(|i| y[i] + 0.5 * hs * k1[i]);
        let mut f1 = [0.0; N];
        let ok1 = f.eval(&y_half, &mut f1);
        stats.rhs += 1;
        let k2: Option<[f64; N]> = if ok1 {
            solve(core::array::from_fn(|i| f1[i] - k1[i]))
                .map(|v| core::array::from_fn(|i| v[i] + k1[i]))
        } else {
            None
        };
        let Some(k2) = k2 else {
            stats.rejected += 1;
            h_prop = hs * 0.25;
            continue;
        };
        let y_new: [f64; N] = core::array::from_fn(|i| y[i] + hs * k2[i]);
        let mut f2 = [0.0; N];
        let ok2 = f.eval(&y_new, &mut f2);
        stats.rhs += 1;
        let k3: Option<[f64; N]> = if ok2 {
            solve(core::array::from_fn(|i| {
                f2[i] - e32 * (k2[i] - f1[i]) - 2.0 * (k1[i] - f0[i])
            }))
        } else {
            None
        };
        let Some(k3) = k3 else {
            stats.rejected += 1;
            h_prop = hs * 0.25;
            continue;
        };
        let mut err = 0.0;
        for i in 0..N {
            let e = hs / 6.0 * (k1[i] - 2.0 * k2[i] + k3[i]);
            let sc = TIGHTER * (ctl.atol + ctl.rtol * y[i].abs().max(y_new[i].abs()));
            err += (e / sc) * (e / sc);
        }
        let err = (err / N as f64).sqrt();
        let fac = if err > 0.0 {
            (0.8 * err.powf(-1.0 / 3.0)).clamp(0.2, 5.0)
        } else {
            5.0
        };
        if err.is_finite() && err <= 1.0 {
            stats.steps += 1;
            *y = y_new;
            f0 = f2;
            *t = if last { t_end } else { *t + hs };
            jac_valid = false;
            let hnew = (hs * fac).min(ctl.h_max);
            *h = if last {
                hnew.max(h_prop.min(ctl.h_max))
            } else {
                hnew
            };
            h_prop = hnew;
        } else {
            stats.rejected += 1;
            h_prop = if err.is_finite() {
                hs * fac.min(0.5)
            } else {
                hs * 0.25
            };
        }
    }
}

/// LU factorisation with partial pivoting of a small dense matrix, on the stack.
struct Lu<const N: usize> {
    a: [[f64; N]; N],
    piv: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// Factors `a`; `None` if it is singular or not finite.
    fn new(mut a: [[f64; N]; N]) -> Option<Self> {
        let mut piv = [0usize; N];
        for k in 0..N {
            let mut p = k;
            for i in k + 1..N {
                if a[i][k].abs() > a[p][k].abs() {
                    p = i;
                }
            }
            if !(a[p][k].abs() > 0.0) || !a[p][k].is_finite() {
                return None;
            }
            a.swap(k, p);
            piv[k] = p;
            for i in k + 1..N {
                let m = a[i][k] / a[k][k];
                a[i][k] = m;
                for j in k + 1..N {
                    a[i][j] -= m * a[k][j];
                }
            }
        }
        Some(Self { a, piv })
    }

    /// Solves A x = b.
    fn solve(&self, mut b: [f64; N]) -> [f64; N] {
        // the rows were swapped whole, so P is applied first, then L and U
        for k in 0..N {
            b.swap(k, self.piv[k]);
        }
        for k in 0..N {
            for i in k + 1..N {
                b[i] -= self.a[i][k] * b[k];
            }
        }
        for k in (0..N).rev() {
            for j in k + 1..N {
                b[k] -= self.a[k][j] * b[j];
            }
            b[k] /= self.a[k][k];
        }
        b
    }
}

#[cfg(test)]
mod tests {
    use super::Lu;

    #[test]
    fn lu_solves_a_pivoting_system() {
        // needs a row swap: the (0,0) entry is zero
        let a = [[0.0, 2.0, 1.0], [1.0, 1.0, 0.0], [3.0, 0.0, 1.0]];
        let x = [1.0, -2.0, 3.0];
        let b = core::array::from_fn(|i| (0..3).map(|j| a[i][j] * x[j]).sum());
        let got = Lu::new(a).map(|lu| lu.solve(b));
        let got = got.unwrap_or([f64::NAN; 3]);
        for i in 0..3 {
            assert!((got[i] - x[i]).abs() < 1e-14, "{got:?}");
        }
        assert!(
            Lu::new([[1.0, 2.0], [2.0, 4.0]]).is_none(),
            "singular accepted"
        );
    }
}
