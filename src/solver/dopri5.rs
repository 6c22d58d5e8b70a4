//! Explicit Dormand–Prince 5(4) (Hairer, Nørsett & Wanner, Solving ODEs I, §II.5 and the
//! DOPRI5 code): FSAL, PI step-size control with β = 0.04, and Hairer's stiffness test
//! (‖k7 − k6‖ / ‖y7 − y6‖ · h > 3.25 on 15 accepted steps). Allocation-free.

use super::{Control, Outcome, Rhs, Stats};

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// the time nodes are implicit: the system is autonomous over an interval (inputs held)
const _: [f64; 4] = [C2, C3, C4, C5];

/// Advances `y` from `*t` toward `t_end` with Dopri5. Returns how it stopped; `*t`, `y` and
/// `*h` (the next step proposal) always hold the last accepted point. `fsal`: f(y) at the
/// start if known (else it is evaluated); on return f(y) at the end if it reached `t_end`,
/// else `None` (see [`super::integrate_with`]).
#[allow(clippy::too_many_arguments)]
pub fn integrate<const N: usize>(
    f: &mut impl Rhs<N>,
    y: &mut [f64; N],
    t: &mut f64,
    t_end: f64,
    h: &mut f64,
    ctl: &Control,
    stats: &mut Stats,
    fsal: &mut Option<[f64; N]>,
) -> Outcome {
    let mut k1 = [0.0; N];
    match fsal.take() {
        Some(known) => k1 = known,
        None => {
            if !f.eval(y, &mut k1) {
                return Outcome::NonFinite;
            }
            stats.rhs += 1;
        }
    }
    let (mut k2, mut k3, mut k4, mut k5, mut k6, mut k7) =
        ([0.0; N], [0.0; N], [0.0; N], [0.0; N], [0.0; N], [0.0; N]);
    let (mut ys, mut y1) = ([0.0; N], [0.0; N]);
    let mut facold: f64 = 1e-4;
    let mut reject = false;
    let (mut iasti, mut nonsti) = (0u32, 0u32);
    let mut steps = 0usize;
    let mut h_prop = (*h).min(ctl.h_max);
    loop {
        let remaining = t_end - *t;
        if remaining <= 0.0 {
            *fsal = Some(k1);
            return Outcome::Done;
        }
        if steps >= ctl.max_steps {
            return Outcome::TooManySteps;
        }
        let last = h_prop * 1.01 >= remaining;
        let hs = if last { remaining } else { h_prop };
        if hs < ctl.h_min * t_end.abs().max(1.0) {
            return Outcome::Underflow(hs);
        }
        steps += 1;
        let mut ok = true;
        stage(&mut ys, y, hs, [A21], [&k1]);
        ok &= f.eval(&ys, &mut k2);
        stage(&mut ys, y, hs, [A31, A32], [&k1, &k2]);
        ok &= ok && f.eval(&ys, &mut k3);
        stage(&mut ys, y, hs, [A41, A42, A43], [&k1, &k2, &k3]);
        ok &= ok && f.eval(&ys, &mut k4);
        stage(&mut ys, y, hs, [A51, A52, A53, A54], [&k1, &k2, &k3, &k4]);
        ok &= ok && f.eval(&ys, &mut k5);
        let (a6, k6_in) = ([A61, A62, A63, A64, A65], [&k1, &k2, &k3, &k4, &k5]);
        stage(&mut ys, y, hs, a6, k6_in);
        ok &= ok && f.eval(&ys, &mut k6);
        let (a7, k7_in) = ([A71, A73, A74, A75, A76], [&k1, &k3, &k4, &k5, &k6]);
        stage(&mut y1, y, hs, a7, k7_in);
        ok &= ok && f.eval(&y1, &mut k7);
        stats.rhs += 6;
        if !ok {
            // an unphysical trial state: retry smaller
            stats.rejected += 1;
            h_prop = hs * 0.25;
            reject = true;
            continue;
        }
        let mut err = 0.0;
        for i in 0..N {
            let e =
                hs * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i]);
            let sc = ctl.atol + ctl.rtol * y[i].abs().max(y1[i].abs());
            err += (e / sc) * (e / sc);
        }
        let err = (err / N as f64).sqrt();
        if !err.is_finite() {
            stats.rejected += 1;
            h_prop = hs * 0.25;
            reject = true;
            continue;
        }
        let fac11 = err.powf(0.2 - 0.04 * 0.75);
        if err <= 1.0 {
            // accepted
            let fac = (fac11 / facold.powf(0.04) / 0.9).clamp(0.1, 5.0);
            let mut hnew = hs / fac;
            facold = err.max(1e-4);
            stats.steps += 1;
            // stiffness detection (Hairer): every 10th step or while suspicious
            if stats.steps % 10 == 0 || iasti > 0 {
                let (mut num, mut den) = (0.0, 0.0);
                for i in 0..N {
                    num += (k7[i] - k6[i]) * (k7[i] - k6[i]);
                    den += (y1[i] - ys[i]) * (y1[i] - ys[i]);
                }
                if den > 0.0 && hs * (num / den).sqrt() > 3.25 {
                    nonsti = 0;
                    iasti += 1;
                } else {
                    nonsti += 1;
                    if nonsti == 6 {
                        iasti = 0;
                    }
                }
            }
            *y = y1;
            k1 = k7;
            *t = if last { t_end } else { *t + hs };
            if reject {
                hnew = hnew.min(hs);
            }
            reject = false;
            hnew = hnew.min(ctl.h_max);
            // keep the untruncated proposal across a shortened last step
            *h = if last {
                hnew.max(h_prop.min(ctl.h_max))
            } else {
                hnew
            };
            h_prop = hnew;
            if iasti >= 15 {
                return Outcome::Stiff;
            }
        } else {
            stats.rejected += 1;
            h_prop = hs / (1.0 / 0.2f64).min(fac11 / 0.9);
            reject = true;
        }
    }
}

/// One stage point `ys = y + hs Σ_j a_j k_j`, the sum taken from 0 in the order of `a`. The
/// number of terms is a constant, so the loop over the state is unrolled and vectorised.
#[inline(always)]
fn stage<const N: usize, const M: usize>(
    ys: &mut [f64; N],
    y: &[f64; N],
    hs: f64,
    a: [f64; M],
    k: [&[f64; N]; M],
) {
    for i in 0..N {
        let mut acc = 0.0;
        for j in 0..M {
            acc += a[j] * k[j][i];
        }
        ys[i] = y[i] + hs * acc;
    }
}
