//! Variance-based global sensitivity: Sobol' indices from Saltelli sampling.
//!
//! - [`SobolSequence`]: the Sobol' low-discrepancy sequence in up to [`MAX_DIMS`]
//!   dimensions with Joe & Kuo's direction numbers (`new-joe-kuo-6.21201`, 2008), in the
//!   Gray-code order (point 0 is the origin; the first 2^m points of every dimension fall one
//!   in each interval of width 2^−m), as SciPy's unscrambled `Sobol` gives them.
//! - [`saltelli`]: the design of Saltelli (2002, 2010): matrices A and B of N points (points
//!   1…N of a 2d-dimensional sequence, its first d coordinates and its last d; the origin,
//!   a corner of the box, is left out), and for every factor i the matrix A_B^(i): A with
//!   column i from B. N (d + 2) evaluations give every first-order and total index.
//! - [`indices`]: the estimators of Saltelli et al. (2010, Comput. Phys. Commun. 181:259,
//!   Table 2): first order S_i = mean(f(B) (f(A_B^i) − f(A))) / V (their (b), with f
//!   centred on its mean), total
//!   S_Ti = mean((f(A) − f(A_B^i))²) / (2V) (Jansen 1999, their (f)), V the variance of
//!   f(A) and f(B) together; with percentile bootstrap confidence intervals (rows resampled
//!   with replacement, [`SplitMix64`] streams seeded per replicate so that the intervals do
//!   not depend on the thread schedule).

use crate::optim::rng::SplitMix64;
use rayon::prelude::*;

/// Most dimensions of [`SobolSequence`] (so at most 16 factors in [`saltelli`]).
pub const MAX_DIMS: usize = 32;

/// Bits of a coordinate: indexes below 2^32 give distinct points.
const BITS: usize = 32;

/// Joe & Kuo's primitive polynomials and initial direction numbers for dimensions 2 to 32:
/// (degree s, coefficients a, m_1 … m_s), from `new-joe-kuo-6.21201`.
const JOE_KUO: [(u32, u32, &[u32]); MAX_DIMS - 1] = [
    (1, 0, &[1]),
    (2, 1, &[1, 3]),
    (3, 1, &[1, 3, 1]),
    (3, 2, &[1, 1, 1]),
    (4, 1, &[1, 1, 3, 3]),
    (4, 4, &[1, 3, 5, 13]),
    (5, 2, &[1, 1, 5, 5, 17]),
    (5, 4, &[1, 1, 5, 5, 5]),
    (5, 7, &[1, 1, 7, 11, 19]),
    (5, 11, &[1, 1, 5, 1, 1]),
    (5, 13, &[1, 1, 1, 3, 11]),
    (5, 14, &[1, 3, 5, 5, 31]),
    (6, 1, &[1, 3, 3, 9, 7, 49]),
    (6, 13, &[1, 1, 1, 15, 21, 21]),
    (6, 16, &[1, 3, 1, 13, 27, 49]),
    (6, 19, &[1, 1, 1, 15, 7, 5]),
    (6, 22, &[1, 3, 1, 15, 13, 25]),
    (6, 25, &[1, 1, 5, 5, 19, 61]),
    (7, 1, &[1, 3, 7, 11, 23, 15, 103]),
    (7, 4, &[1, 3, 7, 13, 13, 15, 69]),
    (7, 7, &[1, 1, 3, 13, 7, 35, 63]),
    (7, 8, &[1, 3, 5, 9, 1, 25, 53]),
    (7, 14, &[1, 3, 1, 13, 9, 35, 107]),
    (7, 19, &[1, 3, 1, 5, 27, 61, 31]),
    (7, 21, &[1, 1, 5, 11, 19, 41, 61]),
    (7, 28, &[1, 3, 5, 3, 3, 13, 69]),
    (7, 31, &[1, 1, 7, 13, 1, 19, 1]),
    (7, 32, &[1, 3, 7, 5, 13, 19, 59]),
    (7, 37, &[1, 1, 3, 9, 25, 29, 41]),
    (7, 41, &[1, 3, 5, 13, 23, 1, 55]),
    (7, 42, &[1, 3, 7, 3, 13, 59, 17]),
];

/// The Sobol' sequence of some dimension (unscrambled).
#[derive(Debug, Clone)]
pub struct SobolSequence {
    /// Direction numbers per dimension, as 32-bit binary fractions.
    v: Vec<[u32; BITS]>,
}

impl SobolSequence {
    /// The sequence in `dims` dimensions (1 ≤ dims ≤ [`MAX_DIMS`]).
    pub fn new(dims: usize) -> Result<Self, String> {
        if !(1..=MAX_DIMS).contains(&dims) {
            return Err(format!(
                "Sobol sequence of {dims} dimensions: this one has 1 to {MAX_DIMS}"
            ));
        }
        let mut v = Vec::with_capacity(dims);
        let mut first = [0u32; BITS];
        for (c, x) in first.iter_mut().enumerate() {
            *x = 1 << (BITS - 1 - c);
        }
        v.push(first);
        for &(s, a, m) in JOE_KUO.iter().take(dims - 1) {
            let s = s as usize;
            let mut d = [0u32; BITS];
            for c in 0..BITS {
                d[c] = if c < s {
                    m[c] << (BITS - 1 - c)
                } else {
                    let mut x = d[c - s] ^ (d[c - s] >> s);
                    for k in 1..s {
                        if (a >> (s - 1 - k)) & 1 == 1 {
                            x ^= d[c - k];
                        }
                    }
                    x
                };
            }
            v.push(d);
        }
        Ok(Self { v })
    }

    /// Its dimension.
    pub fn dims(&self) -> usize {
        self.v.len()
    }

    /// Point `index` (< 2^32) in [0, 1)^dims, Gray-code order.
    pub fn point(&self, index: u64) -> Vec<f64> {
        let gray = index ^ (index >> 1);
        self.v
            .iter()
            .map(|d| {
                let mut x = 0u32;
                for (c, dc) in d.iter().enumerate() {
                    if (gray >> c) & 1 == 1 {
                        x ^= dc;
                    }
                }
                f64::from(x) / 4_294_967_296.0
            })
            .collect()
    }
}

/// Which matrix of the Saltelli design a point belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Matrix {
    /// A.
    A,
    /// B.
    B,
    /// A with column i from B.
    AB(usize),
}

impl Matrix {
    /// Position of the matrix in a row of the design: A 0, B 1, A_B^(i) 2 + i.
    pub fn position(self) -> usize {
        match self {
            Self::A => 0,
            Self::B => 1,
            Self::AB(i) => 2 + i,
        }
    }

    /// The matrix at a position of a row ([`Matrix::position`]).
    pub fn at(position: usize) -> Self {
        match position {
            0 => Self::A,
            1 => Self::B,
            p => Self::AB(p - 2),
        }
    }

    /// Its name ("A", "B", "AB3").
    pub fn name(self) -> String {
        match self {
            Self::A => "A".into(),
            Self::B => "B".into(),
            Self::AB(i) => format!("AB{i}"),
        }
    }
}

/// The Saltelli design in the unit box: for each of `n` rows, the d + 2 points A, B,
/// A_B^(0), …, A_B^(d−1) (in [`Matrix::position`] order). Uses points 1…n of the
/// 2d-dimensional Sobol' sequence.
pub fn saltelli(n: usize, d: usize) -> Result<Vec<Vec<Vec<f64>>>, String> {
    if 2 * d > MAX_DIMS || d == 0 {
        return Err(format!(
            "Saltelli sampling of {d} factors: 1 to {} factors",
            MAX_DIMS / 2
        ));
    }
    let seq = SobolSequence::new(2 * d)?;
    Ok((1..=n as u64)
        .map(|k| {
            let p = seq.point(k);
            let (a, b) = p.split_at(d);
            let mut row = vec![a.to_vec(), b.to_vec()];
            for i in 0..d {
                let mut ab = a.to_vec();
                ab[i] = b[i];
                row.push(ab);
            }
            row
        })
        .collect())
}

/// One factor's indices with their confidence intervals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// First-order index S_i.
    pub s1: f64,
    /// Its confidence interval (lower, upper).
    pub s1_ci: (f64, f64),
    /// Total index S_Ti.
    pub st: f64,
    /// Its confidence interval (lower, upper).
    pub st_ci: (f64, f64),
}

/// The indices of one output.
#[derive(Debug, Clone, PartialEq)]
pub struct Indices {
    /// Per factor.
    pub factors: Vec<Estimate>,
    /// Rows used (every evaluation of the row finite).
    pub rows: usize,
    /// The output's variance V.
    pub variance: f64,
}

/// S_i and S_Ti of every factor over the rows `r` (indices into the evaluations). The
/// outputs are centred on their mean first: the first-order estimator is unbiased for any
/// shift of the output, but its variance grows with the squared mean (as SALib does, by
/// standardising).
fn point_estimates(
    fa: &[f64],
    fb: &[f64],
    fab: &[Vec<f64>],
    r: &[usize],
) -> (Vec<f64>, Vec<f64>, f64) {
    let n = r.len() as f64;
    let mean = r.iter().map(|&j| fa[j] + fb[j]).sum::<f64>() / (2.0 * n);
    let var = r
        .iter()
        .map(|&j| (fa[j] - mean).powi(2) + (fb[j] - mean).powi(2))
        .sum::<f64>()
        / (2.0 * n);
    let s1 = fab
        .iter()
        .map(|f| {
            r.iter()
                .map(|&j| (fb[j] - mean) * (f[j] - fa[j]))
                .sum::<f64>()
                / n
                / var
        })
        .collect();
    let st = fab
        .iter()
        .map(|f| r.iter().map(|&j| (fa[j] - f[j]).powi(2)).sum::<f64>() / (2.0 * n) / var)
        .collect();
    (s1, st, var)
}

/// The `q` quantile of sorted values (linear interpolation between order statistics).
fn quantile(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let h = q * (sorted.len() - 1) as f64;
    let (lo, hi) = (h.floor() as usize, h.ceil() as usize);
    sorted[lo] + (h - lo as f64) * (sorted[hi] - sorted[lo])
}

/// The first-order and total indices of every factor from the evaluations of a Saltelli
/// design: `fa[j]`, `fb[j]` and `fab[i][j]` of row j. Rows with a non-finite evaluation are
/// left out. Confidence intervals at `level` (e.g. 0.95) from `bootstrap` resamples of the
/// rows (seeded with `seed`; 0 resamples: the intervals are NaN). Fewer than two usable
/// rows, or no variance: NaN indices.
pub fn indices(
    fa: &[f64],
    fb: &[f64],
    fab: &[Vec<f64>],
    bootstrap: usize,
    level: f64,
    seed: u64,
) -> Indices {
    let d = fab.len();
    let rows: Vec<usize> = (0..fa.len())
        .filter(|&j| {
            fa[j].is_finite()
                && fb.get(j).is_some_and(|v| v.is_finite())
                && fab.iter().all(|f| f.get(j).is_some_and(|v| v.is_finite()))
        })
        .collect();
    let nan = Estimate {
        s1: f64::NAN,
        s1_ci: (f64::NAN, f64::NAN),
        st: f64::NAN,
        st_ci: (f64::NAN, f64::NAN),
    };
    if rows.len() < 2 {
        return Indices {
            factors: vec![nan; d],
            rows: rows.len(),
            variance: f64::NAN,
        };
    }
    let (s1, st, variance) = point_estimates(fa, fb, fab, &rows);
    let replicates: Vec<(Vec<f64>, Vec<f64>)> = (0..bootstrap as u64)
        .into_par_iter()
        .map(|b| {
            let mut rng = SplitMix64::new(seed ^ b.wrapping_mul(0x9E37_79B9_7F4A_7C15));
            let pick: Vec<usize> = (0..rows.len())
                .map(|_| rows[rng.below(rows.len())])
                .collect();
            let (s1, st, _) = point_estimates(fa, fb, fab, &pick);
            (s1, st)
        })
        .collect();
    let alpha = 0.5 * (1.0 - level);
    let ci = |values: Vec<f64>| -> (f64, f64) {
        let mut v: Vec<f64> = values.into_iter().filter(|x| x.is_finite()).collect();
        v.sort_by(f64::total_cmp);
        (quantile(&v, alpha), quantile(&v, 1.0 - alpha))
    };
    let factors = (0..d)
        .map(|i| Estimate {
            s1: s1[i],
            st: st[i],
            s1_ci: ci(replicates.iter().map(|r| r.0[i]).collect()),
            st_ci: ci(replicates.iter().map(|r| r.1[i]).collect()),
        })
        .collect();
    Indices {
        factors,
        rows: rows.len(),
        variance,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_points_are_scipys_unscrambled_sobol() {
        let s = SobolSequence::new(3).expect("seq");
        // scipy.stats.qmc.Sobol(d=3, scramble=False).random(8)
        let want = [
            [0.0, 0.0, 0.0],
            [0.5, 0.5, 0.5],
            [0.75, 0.25, 0.25],
            [0.25, 0.75, 0.75],
            [0.375, 0.375, 0.625],
            [0.875, 0.875, 0.125],
            [0.625, 0.125, 0.875],
            [0.125, 0.625, 0.375],
        ];
        for (k, w) in want.iter().enumerate() {
            assert_eq!(s.point(k as u64), w.to_vec(), "point {k}");
        }
        assert!(SobolSequence::new(0).is_err());
        assert!(SobolSequence::new(MAX_DIMS + 1).is_err());
    }

    #[test]
    fn every_dimension_is_stratified_and_pairs_are_nets() {
        // the first 2^m points: one in each interval of width 2^-m, in all 32 dimensions
        let s = SobolSequence::new(MAX_DIMS).expect("seq");
        let m = 10;
        let pts: Vec<Vec<f64>> = (0..1u64 << m).map(|k| s.point(k)).collect();
        for j in 0..MAX_DIMS {
            let mut cells: Vec<usize> = pts.iter().map(|p| (p[j] * 1024.0) as usize).collect();
            cells.sort_unstable();
            assert_eq!(cells, (0..1024).collect::<Vec<_>>(), "dimension {j}");
        }
        // two dimensions together: every 2^-5 × 2^-5 square holds one point of 1024
        // (a (0, 10, 2)-net holds for the first two dimensions of Sobol's sequence)
        let mut grid = vec![0; 1024];
        for p in &pts {
            grid[(p[0] * 32.0) as usize * 32 + (p[1] * 32.0) as usize] += 1;
        }
        assert!(grid.iter().all(|&c| c == 1));
        // the 8 × 8 squares of a pair hold 16 points of 1024 (t ≤ 4 at m = 10) except for
        // the seven pairs where Joe & Kuo's numbers have a larger t (SciPy's have the same)
        let exceptions = [
            (5, 29),
            (7, 25),
            (8, 28),
            (14, 15),
            (18, 31),
            (20, 27),
            (24, 31),
        ];
        for a in 0..MAX_DIMS {
            for b in a + 1..MAX_DIMS {
                let mut g = [0usize; 64];
                for p in &pts {
                    g[(p[a] * 8.0) as usize * 8 + (p[b] * 8.0) as usize] += 1;
                }
                let even = g.iter().all(|&c| c == 16);
                assert_eq!(
                    even,
                    !exceptions.contains(&(a, b)),
                    "dimensions {a}, {b}: {g:?}"
                );
            }
        }
        // every coordinate of three points, exactly as scipy.stats.qmc.Sobol(d=32,
        // scramble=False) gives them (× 2^32)
        let want: [(u64, [u32; MAX_DIMS]); 3] = [
            (
                100,
                [
                    1778384896, 1107296256, 3321888768, 3120562176, 3791650816, 3187671040,
                    100663296, 2046820352, 2717908992, 2986344448, 1979711488, 2919235584,
                    2046820352, 3657433088, 1375731712, 2113929216, 2919235584, 3187671040,
                    3590324224, 1442840576, 3254779904, 1711276032, 33554432, 2113929216,
                    100663296, 33554432, 4060086272, 2852126720, 1040187392, 3120562176,
                    3053453312, 1778384896,
                ],
            ),
            (
                777,
                [
                    2973761536, 4022337536, 700448768, 1178599424, 2730491904, 1530920960,
                    817889280, 3275751424, 1497366528, 1388314624, 3200253952, 2990538752,
                    1648361472, 2034237440, 2445279232, 2210398208, 1732247552, 3711959040,
                    1589641216, 3233808384, 1019215872, 1170210816, 4064280576, 2067791872,
                    1480589312, 624951296, 255852544, 3351248896, 272629760, 473956352, 2327838720,
                    3862953984,
                ],
            ),
            (
                1023,
                [
                    4194304, 3233808384, 2629828608, 624951296, 801112064, 1883242496, 599785472,
                    2654994432, 1480589312, 3653238784, 2915041280, 155189248, 557842432,
                    2856321024, 1556086784, 1992294400, 1346371584, 3762290688, 2512388096,
                    1371537408, 3720347648, 79691776, 3409969152, 843055104, 1027604480,
                    1614807040, 2185232384, 3267362816, 3611295744, 1866465280, 3988783104,
                    2638217216,
                ],
            ),
        ];
        for (k, w) in want {
            let got: Vec<u32> = s
                .point(k)
                .iter()
                .map(|x| (x * 4_294_967_296.0) as u32)
                .collect();
            assert_eq!(got, w.to_vec(), "point {k}");
        }
    }

    fn ishigami(x: &[f64]) -> f64 {
        let (a, b) = (7.0, 0.1);
        x[0].sin() + a * x[1].sin().powi(2) + b * x[2].powi(4) * x[0].sin()
    }

    #[test]
    fn saltelli_indices_of_the_ishigami_function() {
        use std::f64::consts::PI;
        let (a, b) = (7.0f64, 0.1f64);
        let v1 = 0.5 * (1.0 + b * PI.powi(4) / 5.0).powi(2);
        let v2 = a * a / 8.0;
        let v13 = 8.0 * b * b * PI.powi(8) / 225.0;
        let v = a * a / 8.0 + b * PI.powi(4) / 5.0 + b * b * PI.powi(8) / 18.0 + 0.5;
        let s1 = [v1 / v, v2 / v, 0.0];
        let st = [(v1 + v13) / v, v2 / v, v13 / v];
        assert!((s1[0] - 0.3139).abs() < 1e-4 && (st[2] - 0.2437).abs() < 1e-4);
        let n = 1 << 13;
        let design = saltelli(n, 3).expect("design");
        let f = |u: &[f64]| ishigami(&u.iter().map(|x| -PI + 2.0 * PI * x).collect::<Vec<_>>());
        let fa: Vec<f64> = design.iter().map(|r| f(&r[0])).collect();
        let fb: Vec<f64> = design.iter().map(|r| f(&r[1])).collect();
        let fab: Vec<Vec<f64>> = (0..3)
            .map(|i| design.iter().map(|r| f(&r[2 + i])).collect())
            .collect();
        let x = indices(&fa, &fb, &fab, 500, 0.95, 7);
        assert_eq!(x.rows, n);
        assert!((x.variance - v).abs() / v < 0.01, "V {} vs {v}", x.variance);
        for i in 0..3 {
            let e = x.factors[i];
            assert!((e.s1 - s1[i]).abs() < 0.02, "S1[{i}] {} vs {}", e.s1, s1[i]);
            assert!((e.st - st[i]).abs() < 0.02, "ST[{i}] {} vs {}", e.st, st[i]);
            // the intervals are narrow and hold the truth
            assert!(
                e.s1_ci.0 <= s1[i] + 0.01 && s1[i] - 0.01 <= e.s1_ci.1,
                "{i}: {e:?}"
            );
            assert!(
                e.st_ci.0 <= st[i] + 0.01 && st[i] - 0.01 <= e.st_ci.1,
                "{i}: {e:?}"
            );
            assert!(
                e.s1_ci.1 - e.s1_ci.0 < 0.1 && e.st_ci.1 - e.st_ci.0 < 0.1,
                "{e:?}"
            );
        }
        // the same seed gives the same intervals; a failed row is left out
        assert_eq!(indices(&fa, &fb, &fab, 500, 0.95, 7), x);
        let mut fa2 = fa.clone();
        fa2[5] = f64::NAN;
        assert_eq!(indices(&fa2, &fb, &fab, 0, 0.95, 7).rows, n - 1);
    }

    #[test]
    fn an_additive_function_has_equal_first_order_and_total_indices() {
        let c = [1.0, 2.0, 0.0, 3.0];
        let sum: f64 = c.iter().map(|x| x * x).sum();
        let design = saltelli(4096, 4).expect("design");
        let f = |u: &[f64]| u.iter().zip(c).map(|(x, c)| c * x).sum::<f64>();
        let fa: Vec<f64> = design.iter().map(|r| f(&r[0])).collect();
        let fb: Vec<f64> = design.iter().map(|r| f(&r[1])).collect();
        let fab: Vec<Vec<f64>> = (0..4)
            .map(|i| design.iter().map(|r| f(&r[2 + i])).collect())
            .collect();
        let x = indices(&fa, &fb, &fab, 0, 0.95, 1);
        for i in 0..4 {
            let want = c[i] * c[i] / sum;
            let e = x.factors[i];
            assert!((e.s1 - want).abs() < 0.01, "S1[{i}] {} vs {want}", e.s1);
            assert!((e.st - want).abs() < 0.01, "ST[{i}] {} vs {want}", e.st);
        }
        assert!(saltelli(4, 17).is_err());
        assert_eq!(Matrix::at(Matrix::AB(3).position()), Matrix::AB(3));
        assert_eq!(Matrix::AB(3).name(), "AB3");
    }
}
