//! A tiny seeded random number generator and the space-filling designs built on it.
//!
//! - [`SplitMix64`]: Vigna's SplitMix64 (the seeding generator of the xoshiro family,
//!   Steele, Lea & Flood 2014, "Fast splittable pseudorandom number generators"). One
//!   `u64` of state, passes BigCrush, more than good enough for designs of experiments and
//!   random restarts; ours so that a seed gives the same stream on every platform and
//!   every version (no `rand` crate).
//! - [`latin_hypercube`]: a Latin hypercube of `n` points in the unit box (McKay, Beckman &
//!   Conover 1979), each point uniform inside its cell; the best of a few independent
//!   hypercubes by the maximin criterion (largest smallest pairwise distance).
//! - [`RSequence`]: the additive recurrence of Roberts (2018, "The unreasonable
//!   effectiveness of quasirandom sequences"), `frac(shift + k·α)` with `α_i = φ_d^(−i)`
//!   and `φ_d` the positive root of `x^(d+1) = x + 1`: a low-discrepancy sequence for any
//!   dimension with a random Cranley–Patterson shift (so it is seeded too). Used for the
//!   global candidates of the acquisition search.

/// SplitMix64: a 64-bit seeded pseudo-random generator (deterministic across platforms).
#[derive(Clone, Debug)]
pub struct SplitMix64 {
    state: u64,
}

impl SplitMix64 {
    /// A generator seeded with `seed` (every seed, 0 included, is fine).
    pub fn new(seed: u64) -> Self {
        SplitMix64 { state: seed }
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        self.state = self.state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// A uniform number in [0, 1) with 53 random bits.
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// A uniform integer in `0..n` (`n` ≥ 1; returns 0 for `n` = 0).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            return 0;
        }
        // Lemire's multiply-shift; the bias (n / 2^64) is irrelevant here.
        ((self.next_u64() as u128 * n as u128) >> 64) as usize
    }

    /// A standard normal number (Box–Muller, one of the pair).
    pub fn normal(&mut self) -> f64 {
        let u1 = 1.0 - self.uniform(); // (0, 1]
        let u2 = self.uniform();
        (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos()
    }

    /// A point uniform in the unit box of dimension `d`.
    pub fn unit_point(&mut self, d: usize) -> Vec<f64> {
        (0..d).map(|_| self.uniform()).collect()
    }
}

/// A Latin hypercube of `n` points in `[0, 1)^d`: the best by maximin of `tries` (≥ 1)
/// independent hypercubes drawn from `rng`.
pub fn latin_hypercube(n: usize, d: usize, tries: usize, rng: &mut SplitMix64) -> Vec<Vec<f64>> {
    let mut best: Vec<Vec<f64>> = Vec::new();
    let mut best_score = f64::NEG_INFINITY;
    for _ in 0..tries.max(1) {
        let mut pts = vec![vec![0.0; d]; n];
        for j in 0..d {
            let mut perm: Vec<usize> = (0..n).collect();
            for i in (1..n).rev() {
                let k = rng.below(i + 1);
                perm.swap(i, k);
            }
            for i in 0..n {
                pts[i][j] = (perm[i] as f64 + rng.uniform()) / n as f64;
            }
        }
        let score = min_pairwise_distance2(&pts);
        if score > best_score || best.is_empty() {
            best_score = score;
            best = pts;
        }
    }
    best
}

fn min_pairwise_distance2(pts: &[Vec<f64>]) -> f64 {
    let mut m = f64::INFINITY;
    for i in 0..pts.len() {
        for j in 0..i {
            m = m.min(distance2(&pts[i], &pts[j]));
        }
    }
    m
}

/// Squared Euclidean distance of two points of the same dimension.
pub fn distance2(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

/// Roberts' R_d low-discrepancy sequence in `[0, 1)^d` with a random shift.
#[derive(Clone, Debug)]
pub struct RSequence {
    alpha: Vec<f64>,
    point: Vec<f64>,
}

impl RSequence {
    /// The sequence of dimension `d`, shifted by a uniform random vector from `rng`.
    pub fn new(d: usize, rng: &mut SplitMix64) -> Self {
        // φ_d: positive root of x^(d+1) = x + 1, by Newton from 2 (monotone convergence).
        let p = (d + 1) as i32;
        let mut phi = 2.0f64;
        for _ in 0..60 {
            let f = phi.powi(p) - phi - 1.0;
            let df = p as f64 * phi.powi(p - 1) - 1.0;
            phi -= f / df;
        }
        let alpha = (1..=d).map(|i| phi.powi(-(i as i32))).collect();
        let point = rng.unit_point(d);
        RSequence { alpha, point }
    }

    /// The next point of the sequence.
    pub fn next_point(&mut self) -> Vec<f64> {
        for (x, a) in self.point.iter_mut().zip(&self.alpha) {
            *x = (*x + a).fract();
        }
        self.point.clone()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn splitmix64_matches_the_reference_stream() {
        // Reference outputs of Vigna's splitmix64.c for seed 1234567.
        let mut r = SplitMix64::new(1234567);
        let want = [
            6457827717110365317u64,
            3203168211198807973,
            9817491932198370423,
            4593380528125082431,
            16408922859458223821,
        ];
        for w in want {
            assert_eq!(r.next_u64(), w);
        }
    }

    #[test]
    fn uniform_below_and_normal_are_in_range_with_plausible_moments() {
        let mut r = SplitMix64::new(7);
        let n = 20000;
        let (mut s, mut s2) = (0.0, 0.0);
        for _ in 0..n {
            let u = r.uniform();
            assert!((0.0..1.0).contains(&u));
            assert!(r.below(5) < 5);
            let z = r.normal();
            assert!(z.is_finite());
            s += z;
            s2 += z * z;
        }
        let mean = s / n as f64;
        let var = s2 / n as f64 - mean * mean;
        assert!(mean.abs() < 0.05, "mean {mean}");
        assert!((var - 1.0).abs() < 0.05, "var {var}");
        assert_eq!(r.below(0), 0);
    }

    #[test]
    fn latin_hypercube_has_one_point_per_stratum_in_every_dimension() {
        let mut r = SplitMix64::new(3);
        let n = 9;
        let pts = latin_hypercube(n, 3, 5, &mut r);
        assert_eq!(pts.len(), n);
        for j in 0..3 {
            let mut cells: Vec<usize> = pts.iter().map(|p| (p[j] * n as f64) as usize).collect();
            cells.sort_unstable();
            assert_eq!(cells, (0..n).collect::<Vec<_>>());
        }
        // Same seed, same design.
        let mut r2 = SplitMix64::new(3);
        assert_eq!(latin_hypercube(n, 3, 5, &mut r2), pts);
    }

    #[test]
    fn r_sequence_stays_in_the_unit_box_and_fills_it() {
        let mut r = SplitMix64::new(11);
        let mut s = RSequence::new(2, &mut r);
        // φ_2 is the plastic number 1.324717957244746…
        assert!((s.alpha[0] - 1.0 / 1.324_717_957_244_746).abs() < 1e-12);
        let mut counts = [0usize; 16];
        for _ in 0..1600 {
            let p = s.next_point();
            assert!(p.iter().all(|v| (0.0..1.0).contains(v)));
            counts[(p[0] * 4.0) as usize * 4 + (p[1] * 4.0) as usize] += 1;
        }
        // Low discrepancy: every 1/4 × 1/4 cell holds close to 100 points.
        assert!(
            counts.iter().all(|&c| (90..=110).contains(&c)),
            "{counts:?}"
        );
    }
}
