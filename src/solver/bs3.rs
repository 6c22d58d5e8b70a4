//! Explicit Bogacki–Shampine 3(2) (Bogacki & Shampine 1989, Appl. Math. Lett. 2:321; the
//! pair of MATLAB's ode23), first same as last: three right-hand sides per step. The pair
//! for the default and looser tolerances; the step loop is `explicit.rs`.
//!
//! Why it, and not Dopri5, at the default tolerance: the reference flexion is limited by
//! stability (weakly activated fibres relaxing at up to 1600 /s), where the step costs
//! what the real stability interval allows per evaluation, 2.51 / 3 against Dopri5's
//! 3.31 / 6. Measured on the reference flexion through `Simulation` (elbow error on a
//! 10 ms grid against a run at 1e-12): Bogacki–Shampine at 1e-5 is 2.7e-6 rad in 1778 RHS,
//! Dopri5 at 1e-6 2.6e-6 rad in 2118; in one call per phase 1088 RHS against 1537; with a
//! 1 ms communication step 3234 against 6036. Below an error of about 1e-6 rad Dopri5's
//! order wins (`super::LOW_ORDER_FROM`).

use super::explicit::{stage, stiffness_ratio, Pair, Stages};
use super::{Rhs, Stats};

const A21: f64 = 1.0 / 2.0;
const A32: f64 = 3.0 / 4.0;
const A41: f64 = 2.0 / 9.0;
const A42: f64 = 1.0 / 3.0;
const A43: f64 = 4.0 / 9.0;
// the error: the third-order weights (A4j) minus the second-order ones
// (7/24, 1/4, 1/3, 1/8)
const E1: f64 = -5.0 / 72.0;
const E2: f64 = 1.0 / 12.0;
const E3: f64 = 1.0 / 9.0;
const E4: f64 = -1.0 / 8.0;

/// The Bogacki–Shampine 3(2) pair's stages.
#[derive(Default)]
pub struct Bs3<const N: usize>(Stages<N, 2>);

impl<const N: usize> Pair<N> for Bs3<N> {
    const EXPONENT: f64 = 1.0 / 3.0;
    // the stability boundary is at 2.51 (1 + z + z²/2 + z³/6 = −1)
    const STIFF: f64 = 2.47;
    const EVALS: u64 = 3;

    #[inline(always)]
    fn step(
        &mut self,
        f: &mut impl Rhs<N>,
        y: &[f64; N],
        k1: &[f64; N],
        hs: f64,
        y1: &mut [f64; N],
        k4: &mut [f64; N],
    ) -> bool {
        let [k2, k3] = &mut self.0.k;
        let ys = &mut self.0.ys;
        let mut ok = true;
        stage(ys, y, hs, [A21], [k1]);
        ok &= f.eval(ys, k2);
        stage(ys, y, hs, [A32], [k2]);
        ok &= ok && f.eval(ys, k3);
        stage(y1, y, hs, [A41, A42, A43], [k1, k2, k3]);
        ok &= ok && f.eval(y1, k4);
        ok
    }

    #[inline(always)]
    fn error(&self, i: usize, k1: &[f64; N], k4: &[f64; N], hs: f64) -> f64 {
        let [k2, k3] = &self.0.k;
        hs * (E1 * k1[i] + E2 * k2[i] + E3 * k3[i] + E4 * k4[i])
    }

    /// From the embedded second-order point ŷ₁ = y₁ − e: no two stages share a time,
    /// and one at another time would measure the solution's drift, not the stiffness. It
    /// costs one evaluation per test (every 10th step while the movement is not stiff).
    fn stiffness(
        &mut self,
        f: &mut impl Rhs<N>,
        k1: &[f64; N],
        y1: &[f64; N],
        k4: &[f64; N],
        hs: f64,
        stats: &mut Stats,
    ) -> f64 {
        let mut y_hat = [0.0; N];
        for i in 0..N {
            y_hat[i] = y1[i] - self.error(i, k1, k4, hs);
        }
        stats.rhs += 1;
        let k_hat = &mut self.0.k[0];
        if !f.eval(&y_hat, k_hat) {
            return 0.0;
        }
        stiffness_ratio(y1, k4, &y_hat, k_hat, hs)
    }
}
