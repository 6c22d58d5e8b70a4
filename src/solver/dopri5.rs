//! Explicit Dormand–Prince 5(4) (Hairer, Nørsett & Wanner, Solving ODEs I, §II.5 and the
//! DOPRI5 code), the pair for tight tolerances; the step loop is `explicit.rs`.

use super::explicit::{stage, stiffness_ratio, Pair, Stages};
use super::{Rhs, Stats};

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

/// The Dormand–Prince 5(4) pair's stages.
#[derive(Default)]
pub struct Dopri5<const N: usize>(Stages<N, 5>);

impl<const N: usize> Pair<N> for Dopri5<N> {
    const EXPONENT: f64 = 0.2;
    // the stability boundary is at 3.31
    const STIFF: f64 = 3.25;
    const EVALS: u64 = 6;

    #[inline(always)]
    fn step(
        &mut self,
        f: &mut impl Rhs<N>,
        y: &[f64; N],
        k1: &[f64; N],
        hs: f64,
        y1: &mut [f64; N],
        k7: &mut [f64; N],
    ) -> bool {
        let [k2, k3, k4, k5, k6] = &mut self.0.k;
        let ys = &mut self.0.ys;
        let mut ok = true;
        stage(ys, y, hs, [A21], [k1]);
        ok &= f.eval(ys, k2);
        stage(ys, y, hs, [A31, A32], [k1, k2]);
        ok &= ok && f.eval(ys, k3);
        stage(ys, y, hs, [A41, A42, A43], [k1, k2, k3]);
        ok &= ok && f.eval(ys, k4);
        stage(ys, y, hs, [A51, A52, A53, A54], [k1, k2, k3, k4]);
        ok &= ok && f.eval(ys, k5);
        stage(ys, y, hs, [A61, A62, A63, A64, A65], [k1, k2, k3, k4, k5]);
        ok &= ok && f.eval(ys, k6);
        stage(y1, y, hs, [A71, A73, A74, A75, A76], [k1, k3, k4, k5, k6]);
        ok &= ok && f.eval(y1, k7);
        ok
    }

    #[inline(always)]
    fn error(&self, i: usize, k1: &[f64; N], k7: &[f64; N], hs: f64) -> f64 {
        let [_, k3, k4, k5, k6] = &self.0.k;
        hs * (E1 * k1[i] + E3 * k3[i] + E4 * k4[i] + E5 * k5[i] + E6 * k6[i] + E7 * k7[i])
    }

    /// From the last two stages, both at the step's end (no evaluation).
    fn stiffness(
        &mut self,
        _: &mut impl Rhs<N>,
        _: &[f64; N],
        y1: &[f64; N],
        k7: &[f64; N],
        hs: f64,
        _: &mut Stats,
    ) -> f64 {
        stiffness_ratio(y1, k7, &self.0.ys, &self.0.k[4], hs)
    }
}
