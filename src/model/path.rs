//! Muscle paths with via-ellipses after Hammer et al. (2019). Model-spec §4.
//!
//! Every Arm26 ellipse has an out-of-plane semi-axis G of ≤ 0.1 mm and its in-plane
//! semi-axis H in the movement plane, so in the plane each ring is a straight slot from
//! `r` to `r + 2 R_y(α) H` (spec §4.2). The muscle line runs origin → slot 1 → slot 2 →
//! insertion and takes the shortest such polyline: with one parameter s_k ∈ [0, 1] per
//! slot, l_MTU(θ) = min_s L(s, θ), a convex problem solved here to machine precision:
//! alternating closed-form one-slot minimisations, which end exactly once a slot parameter
//! sits at a bound (the usual case), and a projected Newton iteration where both stay in
//! the interior.
//!
//! Outputs for given joint angles: the four path points [m], l_MTU [m], its analytic
//! derivative ∂l_MTU/∂θ_j [m/rad] (by the envelope theorem, the partial derivative at the
//! optimal, body-fixed slot points), and the unit vectors of the three segments, from which
//! `Path::contact_forces` gives the muscle–bone contact force at each ellipse (spec §4.5):
//! F_c = F_MTU (ê_A + ê_B), the force the muscle presses onto the ellipse's bone.
//!
//! Departures:
//! - The 2-D slot replaces the 3-D ring; the spec (§4.2) shows it reproduces the group's
//!   logged l_MTU to < 4e-10 m, and to ≈3e-16 m on the shipped samples.
//! - An ellipse counts as active when its deflection point sits at an end of its slot;
//!   in the interior the path passes straight through and the contact force is exactly 0.
//! - ∂l_MTU/∂θ is evaluated at the rounded optimum. Where an interior deflection point lies
//!   within a few mm of a neighbour on the other side of the elbow, the rounding of the
//!   two points over their distance enters that segment's unit vector and the derivative
//!   loses digits: 4e-12 m/rad (2e-10 relative) for `biart_extensor` at θ_e = 12.31°,
//!   1e-7 m apart (`locked_path`, whose reduced polyline has no such segment, checks this
//!   against a 50-digit reference). With the shoulder locked, `Arm26::derivatives` takes
//!   l_MTU and ∂l_MTU/∂θ from `locked_path` where its tabulated guess verifies.

use super::params::{Body, PathParams, N_ELLIPSES, N_JOINTS};
use super::skeleton::{add, dot, norm, perp, scale, sub, Pose, Vec2};

/// Number of points of a path (origin, two deflection points, insertion).
pub const N_POINTS: usize = N_ELLIPSES + 2;

/// The geometry of one muscle path at one pose.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PathState {
    /// Slot parameters s_k ∈ [0, 1] of the deflection points [–].
    pub s: [f64; N_ELLIPSES],
    /// World positions of origin, deflection points and insertion [m].
    pub points: [Vec2; N_POINTS],
    /// Unit vectors of the three segments, each from its proximal to its distal point [–].
    pub units: [Vec2; N_POINTS - 1],
    /// MTU length l_MTU [m].
    pub length: f64,
    /// ∂l_MTU/∂θ_j for the shoulder and elbow [m/rad]; the moment arm is its negative.
    pub dlength: [f64; N_JOINTS],
}

impl PathState {
    /// Whether the deflection point of ellipse `k` lies at an end of its slot.
    pub fn is_active(&self, k: usize) -> bool {
        self.s[k] <= 0.0 || self.s[k] >= 1.0
    }

    /// Contact force of each ellipse on its bone for MTU force `f_mtu` [N] (zero when the
    /// ellipse is inactive).
    pub fn contact_forces(&self, f_mtu: f64) -> [Vec2; N_ELLIPSES] {
        core::array::from_fn(|k| {
            if self.is_active(k) {
                // ê toward the previous point is −units[k], toward the next units[k+1]
                scale(sub(self.units[k + 1], self.units[k]), f_mtu)
            } else {
                [0.0, 0.0]
            }
        })
    }

    /// Force the muscle exerts at path point `i` [N]: pulls toward its neighbours.
    pub fn point_force(&self, i: usize, f_mtu: f64) -> Vec2 {
        let toward_prev = if i > 0 {
            scale(self.units[i - 1], -1.0)
        } else {
            [0.0, 0.0]
        };
        let toward_next = if i + 1 < N_POINTS {
            self.units[i]
        } else {
            [0.0, 0.0]
        };
        scale(add(toward_prev, toward_next), f_mtu)
    }
}

/// Computes the shortest path of `path` at `pose`.
pub fn solve(path: &PathParams, pose: &Pose) -> PathState {
    solve_with_slots(path, &slots(path), pose)
}

/// The body-frame slot vectors of the two ellipses of `path` (constant: computed once by
/// a caller that solves the same path many times).
pub fn slots(path: &PathParams) -> [Vec2; N_ELLIPSES] {
    [path.ellipses[0].slot(), path.ellipses[1].slot()]
}

/// [`solve`] with the slot vectors `slot` = [`slots`]`(path)` given (bit-identical).
pub fn solve_with_slots(path: &PathParams, slot: &[Vec2; N_ELLIPSES], pose: &Pose) -> PathState {
    let a = pose.world(path.origin.body, path.origin.p);
    let b = pose.world(path.insertion.body, path.insertion.p);
    let e = &path.ellipses;
    let c = [pose.world(e[0].body, e[0].r), pose.world(e[1].body, e[1].r)];
    let d = [
        pose.direction(e[0].body, slot[0]),
        pose.direction(e[1].body, slot[1]),
    ];
    let s = shortest(a, c, d, b);
    let points = [
        a,
        add(c[0], scale(d[0], s[0])),
        add(c[1], scale(d[1], s[1])),
        b,
    ];
    let mut units = [[0.0; 2]; N_POINTS - 1];
    let mut length = 0.0;
    for k in 0..N_POINTS - 1 {
        let v = sub(points[k + 1], points[k]);
        let l = norm(v);
        length += l;
        units[k] = if l > 0.0 {
            scale(v, 1.0 / l)
        } else {
            [0.0, 0.0]
        };
    }
    let bodies = [path.origin.body, e[0].body, e[1].body, path.insertion.body];
    let dlength = envelope_derivative(pose, &bodies, &points, &units);
    PathState {
        s,
        points,
        units,
        length,
        dlength,
    }
}

/// ∂l/∂θ_j of the polyline through `points` (fixed to `bodies`, with segment unit vectors
/// `units`) by the envelope theorem: the derivative at fixed, body-fixed points [m/rad].
#[inline]
pub(crate) fn envelope_derivative(
    pose: &Pose,
    bodies: &[Body],
    points: &[Vec2],
    units: &[Vec2],
) -> [f64; N_JOINTS] {
    core::array::from_fn(|j| joint_derivative(pose, bodies, points, units, j))
}

/// Entry `j` of [`envelope_derivative`], alone (the same operations) [m/rad].
#[inline(always)]
pub(crate) fn joint_derivative(
    pose: &Pose,
    bodies: &[Body],
    points: &[Vec2],
    units: &[Vec2],
    j: usize,
) -> f64 {
    let mut jac = [[0.0; 2]; N_POINTS];
    for (c, (b, p)) in jac.iter_mut().zip(bodies.iter().zip(points)) {
        *c = pose.jacobian_column(*b, *p, j);
    }
    let mut dl = 0.0;
    for k in 0..points.len() - 1 {
        dl += dot(units[k], sub(jac[k + 1], jac[k]));
    }
    dl
}

/// Total length of the polyline a → c0 + s0 d0 → c1 + s1 d1 → b [m].
#[inline]
fn total_length(a: Vec2, c: [Vec2; 2], d: [Vec2; 2], b: Vec2, s: [f64; 2]) -> f64 {
    let p0 = add(c[0], scale(d[0], s[0]));
    let p1 = add(c[1], scale(d[1], s[1]));
    norm(sub(p0, a)) + norm(sub(p1, p0)) + norm(sub(b, p1))
}

/// The point of the slot c + s d, s ∈ [0, 1], on the shortest path from `a` to `b` through
/// it; `inv_dd` = 1 / |d|² (0.5 for a degenerate slot, `dd == 0`).
#[inline]
fn one_slot(a: Vec2, c: Vec2, d: Vec2, inv_dd: f64, b: Vec2) -> f64 {
    if !inv_dd.is_finite() {
        return 0.5;
    }
    let n = perp(d);
    let sa = dot(n, sub(a, c));
    // reflect b to the other side of the slot's line if it lies on a's side
    let sb = dot(n, sub(b, c));
    let sb2 = if sa * sb > 0.0 { -sb } else { sb };
    let b2 = if sa * sb > 0.0 {
        sub(b, scale(n, 2.0 * sb * inv_dd))
    } else {
        b
    };
    let den = sa - sb2;
    let x = if den != 0.0 {
        add(a, scale(sub(b2, a), sa / den))
    } else {
        a
    };
    (dot(d, sub(x, c)) * inv_dd).clamp(0.0, 1.0)
}

/// Alternating exact one-slot minimisations before Newton takes over.
const SWEEPS: usize = 3;

/// Slot parameters of the shortest path.
///
/// Alternating exact minimisation over one slot parameter with the other held (the closed
/// form of `one_slot`) until neither changes: then each coordinate is optimal given the
/// other, which for a convex, differentiable function on a box is the KKT condition, so the
/// optimum. That settles every case with a slot parameter at a bound in two or three
/// sweeps; with both in the interior the sweeps converge only linearly and the projected
/// Newton iteration finishes the job.
fn shortest(a: Vec2, c: [Vec2; 2], d: [Vec2; 2], b: Vec2) -> [f64; 2] {
    let at = |k: usize, sk: f64| add(c[k], scale(d[k], sk));
    let inv_dd = [1.0 / dot(d[0], d[0]), 1.0 / dot(d[1], d[1])];
    let mut s0 = one_slot(a, c[0], d[0], inv_dd[0], at(1, 0.5));
    let mut s1 = one_slot(at(0, s0), c[1], d[1], inv_dd[1], b);
    for _ in 0..SWEEPS {
        let t0 = one_slot(a, c[0], d[0], inv_dd[0], at(1, s1));
        if t0 == s0 {
            return [s0, s1];
        }
        s0 = t0;
        let t1 = one_slot(at(0, s0), c[1], d[1], inv_dd[1], b);
        if t1 == s1 {
            return [s0, s1];
        }
        s1 = t1;
    }
    newton(a, c, d, b, [s0, s1])
}

/// Projected Newton on the convex length function in the unit box, from `s`.
fn newton(a: Vec2, c: [Vec2; 2], d: [Vec2; 2], b: Vec2, mut s: [f64; 2]) -> [f64; 2] {
    let at = |k: usize, sk: f64| add(c[k], scale(d[k], sk));
    let mut len = f64::INFINITY;
    for _ in 0..50 {
        let p0 = at(0, s[0]);
        let p1 = at(1, s[1]);
        let v = [sub(p0, a), sub(p1, p0), sub(b, p1)];
        let l = [norm(v[0]), norm(v[1]), norm(v[2])];
        if l.contains(&0.0) {
            break;
        }
        len = len.min(l[0] + l[1] + l[2]);
        let u = [
            scale(v[0], 1.0 / l[0]),
            scale(v[1], 1.0 / l[1]),
            scale(v[2], 1.0 / l[2]),
        ];
        let g = [dot(d[0], sub(u[0], u[1])), dot(d[1], sub(u[1], u[2]))];
        // active bounds: at a bound with the gradient pushing outward
        let fixed = [
            (s[0] <= 0.0 && g[0] > 0.0) || (s[0] >= 1.0 && g[0] < 0.0),
            (s[1] <= 0.0 && g[1] > 0.0) || (s[1] >= 1.0 && g[1] < 0.0),
        ];
        if fixed == [true, true] {
            break;
        }
        // Hessian: (I − u uᵀ)/l = n nᵀ/l in the plane
        let dn = |k: usize, i: usize| dot(d[k], perp(u[i]));
        let (d00, d01, d11, d12) = (dn(0, 0), dn(0, 1), dn(1, 1), dn(1, 2));
        let h00 = d00 * d00 / l[0] + d01 * d01 / l[1];
        let h11 = d11 * d11 / l[1] + d12 * d12 / l[2];
        let h01 = -d01 * d11 / l[1];
        let newton1 = |gi: f64, hii: f64| {
            if hii > 0.0 {
                gi / hii
            } else {
                gi.signum() * 2.0
            }
        };
        let step = match fixed {
            [true, _] => [0.0, newton1(g[1], h11)],
            [false, true] => [newton1(g[0], h00), 0.0],
            [false, false] => {
                let det = h00 * h11 - h01 * h01;
                if det > 1e-12 * h00 * h11 && det > 0.0 {
                    [
                        (h11 * g[0] - h01 * g[1]) / det,
                        (h00 * g[1] - h01 * g[0]) / det,
                    ]
                } else {
                    [newton1(g[0], h00), newton1(g[1], h11)]
                }
            }
        };
        let size = step[0].abs().max(step[1].abs());
        let project = |t: f64| {
            [
                (s[0] - t * step[0]).clamp(0.0, 1.0),
                (s[1] - t * step[1]).clamp(0.0, 1.0),
            ]
        };
        if size <= 1e-6 {
            // close to the optimum the Newton step of this smooth convex function is safe,
            // and once it is below 1e-10 the remaining error is below rounding
            let trial = project(1.0);
            let moved = (trial[0] - s[0]).abs().max((trial[1] - s[1]).abs());
            s = trial;
            if size <= 1e-10 || moved == 0.0 {
                break;
            }
            continue;
        }
        // far from it: backtrack on the length
        let mut t = 1.0;
        let mut accepted = None;
        for _ in 0..40 {
            let trial = project(t);
            if total_length(a, c, d, b, trial) <= len {
                accepted = Some(trial);
                break;
            }
            t *= 0.5;
        }
        let Some(trial) = accepted else { break };
        if trial == s {
            break;
        }
        s = trial;
    }
    s
}

#[cfg(test)]
mod tests {
    use super::{newton, shortest, total_length, Vec2};

    /// A deterministic pseudo-random number in [-1, 1).
    fn next(seed: &mut u64) -> f64 {
        *seed = seed
            .wrapping_mul(6_364_136_223_846_793_005)
            .wrapping_add(1_442_695_040_888_963_407);
        ((*seed >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
    }

    /// The alternating one-slot minimisation reaches the optimum of the projected Newton
    /// iteration on random two-slot problems, whichever slot parameters end at a bound.
    #[test]
    fn sweeps_reach_the_newton_optimum() {
        let mut seed = 7u64;
        let mut cases = [0usize; 4];
        for _ in 0..20_000 {
            let mut p = |x0: f64, w: f64, h: f64| -> Vec2 {
                [x0 + w * next(&mut seed), h * next(&mut seed)]
            };
            // slots well apart (|x| ranges disjoint), so no segment of the optimal path
            // shrinks to zero length, where the length function has a kink
            let (a, b) = (p(0.0, 2.0, 2.0), p(0.0, 2.0, 2.0));
            let c = [p(-1.0, 0.3, 1.0), p(0.5, 0.3, 1.0)];
            let d = [p(0.0, 0.3, 1.0), p(0.0, 0.3, 1.0)];
            let s = shortest(a, c, d, b);
            let reference = newton(a, c, d, b, [0.5, 0.5]);
            let (l, l_ref) = (
                total_length(a, c, d, b, s),
                total_length(a, c, d, b, reference),
            );
            assert!(
                l <= l_ref * (1.0 + 1e-14),
                "{a:?} {c:?} {d:?} {b:?}: {s:?} gives {l}, Newton {reference:?} {l_ref}"
            );
            let interior = |x: f64| x > 0.0 && x < 1.0;
            cases[usize::from(interior(s[0])) + 2 * usize::from(interior(s[1]))] += 1;
        }
        // every active set occurs
        assert!(cases.iter().all(|&n| n > 100), "{cases:?}");
    }
}
