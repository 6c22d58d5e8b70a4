//! Locked-shoulder fast path of the muscle paths (model-spec §4) for `Arm26::derivatives`.
//!
//! With the shoulder locked, a path is a function of the elbow angle θ_e alone, and so is
//! its active set: for each of the two slots of `path`, the deflection point sits at s = 0
//! ([`Slot::Low`]), at s = 1 ([`Slot::High`]), or in the interior with the path passing
//! straight through ([`Slot::Cross`]). [`LockedPath::new`] tabulates, for one muscle, the
//! active set that `path::solve_with_slots` finds on a 0.5° grid of θ_e over one turn
//! (θ_e is reduced mod 2π): sampled every 10°, and bisected down to single cells where the
//! active set differs between samples. A cell where it changes holds the sets at both its
//! ends, the one at its start tried first (a set it passes through in between, where it
//! changes twice in the cell, is not held); a cell where the set is none of the three (a
//! slot reflecting the path, both slots in the interior with a bend) holds no guess.
//!
//! At a call, the cell's guess gives the reduced polyline: a bound slot's deflection point
//! becomes a point fixed to the slot's body, a crossed slot is dropped (the straight
//! segment between its neighbours). Its length is l_MTU [m], and ∂l_MTU/∂θ_j [m/rad]
//! follows by the envelope theorem with the same formula as `path`. Then the guess is
//! verified by the KKT conditions of `path`'s convex problem min over s ∈ [0, 1]² of
//! L(s, θ), with `path::newton`'s gradient g_k = d_k·(u_in − u_out):
//! - a slot at s = 0 needs g ≥ 0, a slot at s = 1 needs g ≤ 0;
//! - a crossed slot needs its two neighbours on the reduced polyline strictly on opposite
//!   sides of the slot's line, and the segment between them crossing that line at a slot
//!   parameter in [0, 1] (then u_in = u_out, g = 0); two crossed slots must be crossed in
//!   path order.
//!
//! L is convex in s, so a guess that passes is the optimum and the result is the general
//! solver's up to rounding; with both slots bound the points, and so l_MTU and ∂l_MTU/∂θ,
//! are computed with the same operations as `path::solve_with_slots`, bit for bit. A guess
//! that fails, or no guess, leaves the call to `path::solve_with_slots`: correctness never
//! depends on the table, only the speed does.
//!
//! [`LockedPaths`] holds the fast paths of a plant. They are built on first use (the first
//! `Arm26::derivatives`), not in `Arm26::new`: the tables of the four muscles that reach
//! the forearm take ~30 µs, over ten times the 2.5 µs of the rest of `Arm26::new`, which
//! the FMU calls about twelve times a run to validate each parameter and input before it
//! builds the simulation. Clones share the built tables.
//!
//! Departures:
//! - None in the physics. Where a slot is crossed, the two collinear segments through it
//!   are summed as one, so l_MTU and ∂l_MTU/∂θ differ from `path::solve_with_slots` by
//!   rounding: ≤ 1e-14 relative or 1e-16 absolute, except where the general solver's own
//!   ∂l_MTU/∂θ loses digits: a crossed slot's point within a few mm of a neighbour on the
//!   other side of the elbow, where the unit vector of the short segment carries the
//!   rounding of its end points over its length. Next to the 12.5° change of
//!   `Elbow_extensor` and `biart_extensor` the general solver is off by up to 2e-15 m/rad
//!   away from the change, and by 4e-12 m/rad at 12.31° (in the cell of the change), where
//!   the reduced polyline agrees with a 50-digit reference to 4e-17.
//! - `Arm26::evaluate` keeps the general solver for every output.

use core::f64::consts::TAU;
use std::sync::{Arc, OnceLock};

use super::params::{ArmParams, Body, PathParams, SkeletonParams, N_ELLIPSES, N_MUSCLES};
use super::path::{self, PathState, N_POINTS};
use super::skeleton::{add, dot, norm, perp, scale, sub, Pose, Vec2};

/// Where the deflection point of one slot sits in an active set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Slot {
    /// At the start of the slot, s = 0.
    Low,
    /// At its end, s = 1.
    High,
    /// In the interior, on the straight segment between its neighbours.
    Cross,
}

/// The active set of both slots, in path order.
pub(crate) type ActiveSet = [Slot; N_ELLIPSES];

/// Cells of the θ_e table over one turn.
const CELLS: usize = 720;
/// Width of a cell [rad] (0.5°).
const CELL: f64 = TAU / CELLS as f64;
/// Cells between the samples of the first pass of the table's construction (10°).
const STRIDE: usize = 20;
/// A table entry without a guess.
const NO_GUESS: u8 = u8::MAX;
/// The elbow's index among the joints.
const ELBOW: usize = 1;

/// The table entry of an active set.
#[inline]
fn encode(set: ActiveSet) -> u8 {
    let code = |s: Slot| match s {
        Slot::Low => 0,
        Slot::High => 1,
        Slot::Cross => 2,
    };
    3 * code(set[0]) + code(set[1])
}

/// The active set of a table entry (`None` for [`NO_GUESS`]).
#[inline(always)]
fn decode(entry: u8) -> Option<ActiveSet> {
    use Slot::{Cross as C, High as H, Low as L};
    Some(match entry {
        0 => [L, L],
        1 => [L, H],
        2 => [L, C],
        3 => [H, L],
        4 => [H, H],
        5 => [H, C],
        6 => [C, L],
        7 => [C, H],
        8 => [C, C],
        _ => return None,
    })
}

/// A point fixed to a body: its world position [m] when the body does not move with the
/// elbow (thorax, upper arm at the locked shoulder), else its forearm-frame position [m].
#[derive(Debug, Clone, Copy, PartialEq)]
struct Point {
    body: Body,
    p: Vec2,
}

impl Point {
    fn new(pose: &Pose, body: Body, p: Vec2) -> Self {
        match body {
            Body::Forearm => Self { body, p },
            _ => Self {
                body,
                p: pose.world(body, p),
            },
        }
    }

    /// World position at `pose` [m] (as `Pose::world`, bit for bit).
    #[inline]
    fn world(&self, pose: &Pose) -> Vec2 {
        match self.body {
            Body::Forearm => pose.world(Body::Forearm, self.p),
            _ => self.p,
        }
    }
}

/// A slot c + s d, s ∈ [0, 1]: c and d in the world when its body does not move with the
/// elbow, else in the forearm frame [m].
#[derive(Debug, Clone, Copy, PartialEq)]
struct SlotLine {
    body: Body,
    c: Vec2,
    d: Vec2,
}

impl SlotLine {
    /// World c and d at `pose` [m] (as `path::solve_with_slots` computes them, bit for bit).
    #[inline]
    fn world(&self, pose: &Pose) -> (Vec2, Vec2) {
        match self.body {
            Body::Forearm => (
                pose.world(Body::Forearm, self.c),
                pose.direction(Body::Forearm, self.d),
            ),
            _ => (self.c, self.d),
        }
    }
}

/// Whether the segment p → q crosses the slot c + s d, s ∈ [0, 1], with p and q strictly on
/// opposite sides of its line; if so, where along p → q as (num, den), λ = num / den with
/// den > 0. False for NaN.
#[inline]
fn crossing(p: Vec2, q: Vec2, c: Vec2, d: Vec2) -> Option<(f64, f64)> {
    let n = perp(d);
    let (sa, sb) = (dot(n, sub(p, c)), dot(n, sub(q, c)));
    let (sa, sb) = if sa > 0.0 { (sa, sb) } else { (-sa, -sb) };
    if !(sa > 0.0 && sb < 0.0) {
        return None;
    }
    let den = sa - sb;
    // d·(x − c) at the crossing x = p + (q − p) sa/den, times den > 0: in [0, |d|²] den
    let num = dot(d, sub(p, c)) * den + dot(d, sub(q, p)) * sa;
    (num >= 0.0 && num <= dot(d, d) * den).then_some((sa, den))
}

/// The locked-shoulder path of one muscle: its geometry with the fixed bodies placed, and
/// the table of guessed active sets over θ_e.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct LockedPath {
    /// The path, for the general solver.
    path: PathParams,
    /// Its body-frame slot vectors (`path::slots`).
    slot: [Vec2; N_ELLIPSES],
    origin: Point,
    slots: [SlotLine; N_ELLIPSES],
    insertion: Point,
    /// Encoded active set per cell of θ_e (at its start), or [`NO_GUESS`].
    table: [u8; CELLS],
    /// The second guess of a cell where the active set changes (the set at its end), else
    /// [`NO_GUESS`].
    alt: [u8; CELLS],
}

impl LockedPath {
    /// The fast path of `path` with the shoulder locked at `shoulder_angle` [rad]. Its
    /// table takes 40–70 samples of the active set; each tries the neighbouring samples'
    /// sets by verification first and calls the general solver only when both fail (5–30
    /// calls for the default muscles; 5–10 µs a muscle).
    pub(crate) fn new(path: &PathParams, sk: &SkeletonParams, shoulder_angle: f64) -> Self {
        let sin_cos = shoulder_angle.sin_cos();
        let pose_at =
            |theta_e: f64| Pose::with_shoulder_sin_cos(sk, [shoulder_angle, theta_e], sin_cos);
        let pose = pose_at(0.0);
        let slot = path::slots(path);
        let slots = core::array::from_fn(|k| {
            let e = &path.ellipses[k];
            match e.body {
                Body::Forearm => SlotLine {
                    body: e.body,
                    c: e.r,
                    d: slot[k],
                },
                _ => SlotLine {
                    body: e.body,
                    c: pose.world(e.body, e.r),
                    d: pose.direction(e.body, slot[k]),
                },
            }
        });
        let mut lp = Self {
            path: *path,
            slot,
            origin: Point::new(&pose, path.origin.body, path.origin.p),
            slots,
            insertion: Point::new(&pose, path.insertion.body, path.insertion.p),
            table: [NO_GUESS; CELLS],
            alt: [NO_GUESS; CELLS],
        };
        // the class at the start of a cell: one of `hints` (the neighbours') if it passes
        // the verification there (then it is the optimum the general solver finds, so its
        // active set), else the general solver's
        let classify = |cell: usize, hints: [u8; 2]| {
            let pose = pose_at(cell as f64 * CELL);
            for hint in hints {
                if lp.reduced_entry(hint, &pose).is_some() {
                    return hint;
                }
            }
            lp.classify(&path::solve_with_slots(path, &slot, &pose), &pose)
        };
        let mut tables = ([NO_GUESS; CELLS], [NO_GUESS; CELLS]);
        let mut prev = classify(0, [NO_GUESS; 2]);
        for lo in (0..CELLS).step_by(STRIDE) {
            let hi = (lo + STRIDE).min(CELLS);
            let next = classify(hi, [prev, NO_GUESS]);
            fill(&mut tables, lo, hi, prev, next, &classify);
            prev = next;
        }
        (lp.table, lp.alt) = tables;
        lp
    }

    /// The table entry of the active set of the general solver's `state` at `pose`:
    /// [`NO_GUESS`] unless each slot is bound or crossed straight.
    fn classify(&self, state: &PathState, pose: &Pose) -> u8 {
        let mut set = [Slot::Low; N_ELLIPSES];
        for (k, s) in set.iter_mut().enumerate() {
            *s = if state.s[k] == 0.0 {
                Slot::Low
            } else if state.s[k] == 1.0 {
                Slot::High
            } else {
                let (c, d) = self.slots[k].world(pose);
                // interior: the neighbours on opposite sides, or a reflection
                let n = perp(d);
                let sa = dot(n, sub(state.points[k], c));
                let sb = dot(n, sub(state.points[k + 2], c));
                if (sa > 0.0 && sb < 0.0) || (sa < 0.0 && sb > 0.0) {
                    Slot::Cross
                } else {
                    return NO_GUESS;
                }
            };
        }
        encode(set)
    }

    /// The table entry at elbow angle `theta_e` [rad].
    #[inline]
    fn entry(&self, theta_e: f64) -> u8 {
        self.table
            .get(self.cell(theta_e))
            .copied()
            .unwrap_or(NO_GUESS)
    }

    /// The second guess at elbow angle `theta_e` [rad] ([`NO_GUESS`] for most cells).
    fn second_entry(&self, theta_e: f64) -> u8 {
        self.alt
            .get(self.cell(theta_e))
            .copied()
            .unwrap_or(NO_GUESS)
    }

    /// The table cell of elbow angle `theta_e` [rad].
    #[inline]
    fn cell(&self, theta_e: f64) -> usize {
        let t = theta_e * (1.0 / CELL);
        // floor (saturating; NaN gives 0, and then no verification passes)
        let mut k = t as i64;
        if k as f64 > t {
            k = k.saturating_sub(1);
        }
        k.rem_euclid(CELLS as i64) as usize
    }

    /// The guessed active set at elbow angle `theta_e` [rad], if the table has one.
    #[cfg(test)]
    fn guess(&self, theta_e: f64) -> Option<ActiveSet> {
        decode(self.entry(theta_e))
    }

    /// l_MTU [m] and ∂l_MTU/∂θ_e [m/rad] at `pose` (elbow angle `theta_e` [rad]): the fast
    /// path when one of the table's guesses passes verification, else the general solver.
    /// (With the shoulder locked its column ∂l_MTU/∂θ_s is not needed: the shoulder does
    /// not move, and its torque moves nothing.)
    #[inline]
    pub(crate) fn length(&self, theta_e: f64, pose: &Pose) -> (f64, f64) {
        match self.reduced_entry(self.entry(theta_e), pose) {
            Some(r) => r,
            None => self.second_guess(theta_e, pose),
        }
    }

    /// [`LockedPath::length`] where the first guess failed: the second guess, else the
    /// general solver. Out of line, so that the first guess's code stays inlined.
    #[inline(never)]
    fn second_guess(&self, theta_e: f64, pose: &Pose) -> (f64, f64) {
        if let Some(r) = self.reduced_entry(self.second_entry(theta_e), pose) {
            return r;
        }
        let p = path::solve_with_slots(&self.path, &self.slot, pose);
        (p.length, p.dlength[ELBOW])
    }

    /// l_MTU [m] and ∂l_MTU/∂θ_e [m/rad] of the reduced polyline of active set `set` at
    /// `pose`, if `set` passes the KKT conditions there (so is the optimum); `None` if it
    /// fails them, or a segment has zero length, or anything is NaN.
    #[cfg(test)]
    fn with_guess(&self, set: ActiveSet, pose: &Pose) -> Option<(f64, f64)> {
        self.reduced_entry(encode(set), pose)
    }

    /// [`LockedPath::with_guess`] of a table entry (`None` for [`NO_GUESS`]), with a copy
    /// of the code per active set so that each has its point count and indices constant.
    #[inline]
    fn reduced_entry(&self, entry: u8, pose: &Pose) -> Option<(f64, f64)> {
        match entry {
            0 => self.reduced::<0>(pose),
            1 => self.reduced::<1>(pose),
            2 => self.reduced::<2>(pose),
            3 => self.reduced::<3>(pose),
            4 => self.reduced::<4>(pose),
            5 => self.reduced::<5>(pose),
            6 => self.reduced::<6>(pose),
            7 => self.reduced::<7>(pose),
            8 => self.reduced::<8>(pose),
            _ => None,
        }
    }

    /// [`LockedPath::with_guess`] for the active set of table entry `E`.
    #[inline]
    fn reduced<const E: u8>(&self, pose: &Pose) -> Option<(f64, f64)> {
        let set = decode(E)?;
        let cd = [self.slots[0].world(pose), self.slots[1].world(pose)];
        let mut pts = [[0.0; 2]; N_POINTS];
        let mut bodies = [Body::Thorax; N_POINTS];
        pts[0] = self.origin.world(pose);
        bodies[0] = self.origin.body;
        let mut n = 1;
        // index of a bound slot's point, or of the point before a crossed slot
        let mut at = [0; N_ELLIPSES];
        for k in 0..N_ELLIPSES {
            let (c, d) = cd[k];
            let p = match set[k] {
                Slot::Low => c,
                // c + 1·d, as `path::solve_with_slots` forms it
                Slot::High => add(c, scale(d, 1.0)),
                Slot::Cross => {
                    at[k] = n - 1;
                    continue;
                }
            };
            at[k] = n;
            pts[n] = p;
            bodies[n] = self.path.ellipses[k].body;
            n += 1;
        }
        pts[n] = self.insertion.world(pose);
        bodies[n] = self.insertion.body;
        n += 1;
        let mut units = [[0.0; 2]; N_POINTS - 1];
        let mut length = 0.0;
        for i in 0..n - 1 {
            let v = sub(pts[i + 1], pts[i]);
            let l = norm(v);
            if !(l > 0.0) {
                return None;
            }
            length += l;
            units[i] = scale(v, 1.0 / l);
        }
        // KKT conditions of the guess
        let mut order = [(0.0, 1.0); N_ELLIPSES];
        for k in 0..N_ELLIPSES {
            let (c, d) = cd[k];
            let j = at[k];
            let ok = match set[k] {
                Slot::Low => j >= 1 && dot(d, sub(units[j - 1], units[j])) >= 0.0,
                Slot::High => j >= 1 && dot(d, sub(units[j - 1], units[j])) <= 0.0,
                Slot::Cross => match crossing(pts[j], pts[j + 1], c, d) {
                    Some(o) => {
                        order[k] = o;
                        true
                    }
                    None => false,
                },
            };
            if !ok {
                return None;
            }
        }
        // two crossed slots on the same segment: slot 1 not before slot 0
        if set == [Slot::Cross, Slot::Cross] && order[0].0 * order[1].1 > order[1].0 * order[0].1 {
            return None;
        }
        // envelope theorem, as `path::solve_with_slots` applies it (its elbow entry alone)
        let (b, p, u) = (&bodies[..n], &pts[..n], &units[..n - 1]);
        Some((length, path::joint_derivative(pose, b, p, u, ELBOW)))
    }
}

/// The inputs of the fast paths and, once built, the fast paths.
#[derive(Debug)]
struct Lazy {
    /// The path of each muscle that gets a fast path.
    paths: [Option<PathParams>; N_MUSCLES],
    skeleton: SkeletonParams,
    /// The locked shoulder angle [rad].
    shoulder_angle: f64,
    built: OnceLock<[Option<LockedPath>; N_MUSCLES]>,
}

/// The locked-shoulder fast paths of a plant, built on the first [`LockedPaths::get`] and
/// shared by clones.
#[derive(Clone)]
pub(crate) struct LockedPaths(Option<Arc<Lazy>>);

impl LockedPaths {
    /// Fast paths for the muscles of `params` marked in `moving` (none marked: nothing
    /// allocated, and [`LockedPaths::get`] gives `None`). `params.options.shoulder_angle`
    /// [rad] is the locked shoulder angle.
    pub(crate) fn new(params: &ArmParams, moving: [bool; N_MUSCLES]) -> Self {
        if !moving.contains(&true) {
            return Self(None);
        }
        Self(Some(Arc::new(Lazy {
            paths: core::array::from_fn(|i| moving[i].then_some(params.muscles[i].path)),
            skeleton: params.skeleton,
            shoulder_angle: params.options.shoulder_angle,
            built: OnceLock::new(),
        })))
    }

    /// The fast path of each muscle (`None`: the general solver), built on the first call.
    #[inline]
    pub(crate) fn get(&self) -> Option<&[Option<LockedPath>; N_MUSCLES]> {
        self.0.as_deref().map(|lazy| {
            lazy.built.get_or_init(|| {
                core::array::from_fn(|i| {
                    lazy.paths[i]
                        .as_ref()
                        .map(|p| LockedPath::new(p, &lazy.skeleton, lazy.shoulder_angle))
                })
            })
        })
    }

    /// Whether the fast paths have been built.
    #[cfg(test)]
    fn is_built(&self) -> bool {
        self.0
            .as_ref()
            .is_some_and(|lazy| lazy.built.get().is_some())
    }
}

/// Equal when built from the same inputs (the built tables are a function of them).
impl PartialEq for LockedPaths {
    fn eq(&self, other: &Self) -> bool {
        match (&self.0, &other.0) {
            (None, None) => true,
            (Some(a), Some(b)) => {
                a.paths == b.paths
                    && a.skeleton == b.skeleton
                    && a.shoulder_angle == b.shoulder_angle
            }
            _ => false,
        }
    }
}

impl core::fmt::Debug for LockedPaths {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        let (muscles, built) = match &self.0 {
            None => ([false; N_MUSCLES], false),
            Some(lazy) => (
                core::array::from_fn(|i| lazy.paths[i].is_some()),
                lazy.built.get().is_some(),
            ),
        };
        f.debug_struct("LockedPaths")
            .field("muscles", &muscles)
            .field("built", &built)
            .finish()
    }
}

/// Fills `tables.0[lo..hi]` from the classes `a` at cell `lo` and `b` at cell `hi`: the
/// class where they agree, else by bisection down to the cells where it changes, which
/// get the classes at both their ends (the second in `tables.1`).
fn fill(
    tables: &mut ([u8; CELLS], [u8; CELLS]),
    lo: usize,
    hi: usize,
    a: u8,
    b: u8,
    classify: &impl Fn(usize, [u8; 2]) -> u8,
) {
    if a == b {
        tables.0[lo..hi].fill(a);
    } else if hi - lo <= 1 {
        tables.0[lo..hi].fill(a);
        tables.1[lo..hi].fill(b);
    } else {
        let mid = (lo + hi) / 2;
        let m = classify(mid, [a, b]);
        fill(tables, lo, mid, a, m, classify);
        fill(tables, mid, hi, m, b, classify);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::params::N_JOINTS;
    use crate::model::{state, Arm26, Inputs};

    /// The general solver's state at `pose`.
    fn general(lp: &LockedPath, pose: &Pose) -> PathState {
        path::solve_with_slots(&lp.path, &lp.slot, pose)
    }

    /// A rounding-error bound of the general solver's ∂l_MTU/∂θ_j [m/rad] beyond the plain
    /// 1e-16: where its path passes from one body to another over a segment of length l,
    /// the segment's unit vector carries the rounding of its end points (≲ 1e-16 m at
    /// |x| < 0.5 m) over l, and enters with the Jacobian jump |ΔJ| across it. Only
    /// segments a few mm short (a crossed slot's point next to a bound neighbour) make this
    /// exceed 1e-16.
    fn general_error(lp: &LockedPath, st: &PathState, pose: &Pose) -> [f64; N_JOINTS] {
        let e = &lp.path.ellipses;
        let bodies = [
            lp.path.origin.body,
            e[0].body,
            e[1].body,
            lp.path.insertion.body,
        ];
        let jac: [[Vec2; N_JOINTS]; N_POINTS] =
            core::array::from_fn(|k| pose.jacobian(bodies[k], st.points[k]));
        let mut bound = [0.0; N_JOINTS];
        for k in 0..N_POINTS - 1 {
            if bodies[k] != bodies[k + 1] {
                let l = norm(sub(st.points[k + 1], st.points[k]));
                for (j, b) in bound.iter_mut().enumerate() {
                    *b += 1e-16 * norm(sub(jac[k + 1][j], jac[k][j])) / l;
                }
            }
        }
        bound
    }

    /// How the fast path compares with the general solver over a sweep.
    #[derive(Default)]
    struct Tally {
        /// Comparisons made.
        checked: usize,
        /// Of which within 1e-14 relative or 1e-16 absolute in every quantity.
        strict: usize,
        /// Largest deviation from the general solver in units of the strict tolerance.
        worst: f64,
    }

    impl Tally {
        /// Asserts that `fast` (l_MTU, ∂l_MTU/∂θ_e) equals the general solver's `st` to
        /// 1e-14 relative or 1e-16 absolute, widened for ∂l_MTU/∂θ_e by the general
        /// solver's own error bound.
        fn compare(&mut self, what: &str, fast: (f64, f64), st: &PathState, bound: f64) {
            let tol = |y: f64| (1e-14 * y.abs()).max(1e-16);
            let dev = |x: f64, y: f64| (x - y).abs() / tol(y);
            let d = st.dlength[ELBOW];
            let ok = (fast.0 - st.length).abs() <= tol(st.length)
                && (fast.1 - d).abs() <= tol(d) + bound;
            assert!(
                ok,
                "{what}: fast {fast:?}, general ({}, {d}) ± {bound}",
                st.length
            );
            let worst = dev(fast.0, st.length).max(dev(fast.1, d));
            self.checked += 1;
            self.strict += usize::from(worst <= 1.0);
            self.worst = self.worst.max(worst);
        }
    }

    const ALL_SETS: [u8; 9] = [0, 1, 2, 3, 4, 5, 6, 7, 8];

    /// The default parameters, and the fast path of each of the six muscles.
    fn paths() -> (ArmParams, Vec<LockedPath>) {
        let p = ArmParams::default();
        let lps = p
            .muscles
            .iter()
            .map(|m| LockedPath::new(&m.path, &p.skeleton, p.options.shoulder_angle))
            .collect();
        (p, lps)
    }

    fn pose_at(p: &ArmParams, theta_e: f64) -> Pose {
        Pose::new(&p.skeleton, [p.options.shoulder_angle, theta_e])
    }

    /// The general solver's class at `theta_e`.
    fn class_at(p: &ArmParams, lp: &LockedPath, theta_e: f64) -> u8 {
        let pose = pose_at(p, theta_e);
        lp.classify(&general(lp, &pose), &pose)
    }

    /// Compares the fast path, and every active set that passes verification, with the
    /// general solver at `theta_e`; returns whether the table's guess was taken.
    fn check_at(
        p: &ArmParams,
        lp: &LockedPath,
        i: usize,
        theta_e: f64,
        tally: &mut [Tally; 2],
    ) -> bool {
        let pose = pose_at(p, theta_e);
        let st = general(lp, &pose);
        let bound = general_error(lp, &st, &pose)[ELBOW];
        let what = format!("muscle {i} at θ_e = {theta_e:e}");
        tally[0].compare(&what, lp.length(theta_e, &pose), &st, bound);
        for e in ALL_SETS {
            if let Some(r) = lp.reduced_entry(e, &pose) {
                tally[1].compare(&format!("{what}, {:?} passes", decode(e)), r, &st, bound);
            }
        }
        lp.reduced_entry(lp.entry(theta_e), &pose).is_some()
    }

    /// On a dense sweep of θ_e over a turn (120 001 angles, and 2 000 over four turns on
    /// either side), and within 1e-12 rad of every change of the general solver's active
    /// set, the fast path's l_MTU and ∂l_MTU/∂θ equal the general solver's to 1e-14
    /// relative or 1e-16 absolute, for all six muscles, and so do those of every active set
    /// that passes verification there (tied sets at a change included). Where the general
    /// solver's ∂l_MTU/∂θ carries a larger rounding error (`general_error`) the tolerance
    /// includes it; that is needed at under 1 % of the angles.
    #[test]
    fn fast_path_equals_general_solver_over_a_turn() {
        let (p, lps) = paths();
        const N: usize = 120_000;
        for (i, lp) in lps.iter().enumerate() {
            let mut tally = [Tally::default(), Tally::default()];
            let mut taken = 0;
            let mut changes = 0;
            let mut prev = (0.0, class_at(&p, lp, 0.0));
            for k in 0..=N {
                let theta = k as f64 * TAU / N as f64;
                taken += usize::from(check_at(&p, lp, i, theta, &mut tally));
                let class = class_at(&p, lp, theta);
                if class != prev.1 {
                    // bisect the change to 1e-12 rad and check on both sides of it
                    let (mut lo, mut hi) = (prev.0, theta);
                    while hi - lo > 1e-12 {
                        let mid = 0.5 * (lo + hi);
                        if class_at(&p, lp, mid) == prev.1 {
                            lo = mid;
                        } else {
                            hi = mid;
                        }
                    }
                    let near = [
                        lo,
                        hi,
                        0.5 * (lo + hi),
                        lo - 1e-12,
                        hi + 1e-12,
                        lo - 1e-9,
                        hi + 1e-9,
                    ];
                    for t in near {
                        check_at(&p, lp, i, t, &mut tally);
                    }
                    changes += 1;
                }
                prev = (theta, class);
            }
            // angles outside [0, 2π) use the table mod 2π
            for k in 0..2_000 {
                let theta = -4.0 * TAU + 9.0 * TAU * k as f64 / 2_000.0;
                check_at(&p, lp, i, theta, &mut tally);
            }
            // the muscles that reach the forearm change active set, the others never
            let moving = p.muscles[i].path.insertion.body == Body::Forearm;
            assert_eq!(changes > 0, moving, "muscle {i}: {changes} changes");
            assert!(
                taken > N / 2,
                "muscle {i}: fast path at {taken} of {N} angles"
            );
            for (t, name) in tally.iter().zip(["fast path", "verified sets"]) {
                println!(
                    "muscle {i}: {changes} changes, fast path at {taken} of {} angles; {name}: \
                     {} of {} within 1e-14/1e-16, worst {:.3} x",
                    N + 1,
                    t.strict,
                    t.checked,
                    t.worst
                );
                assert!(
                    t.strict as f64 >= 0.99 * t.checked as f64,
                    "muscle {i}, {name}: {} of {} strict",
                    t.strict,
                    t.checked
                );
            }
        }
    }

    /// Where the general solver's ∂l_MTU/∂θ_e is off by 4e-12 m/rad (`biart_extensor` at
    /// θ_e = 12.31°, its crossed slot's point 1e-7 m from the bound one across the elbow),
    /// the fast path agrees with the 50-digit optimum of the same geometry (mpmath:
    /// ternary search per slot to convergence, envelope derivative at the optimum).
    #[test]
    fn fast_path_matches_a_high_precision_reference() {
        let (p, lps) = paths();
        let theta = 0.214_832_577_627_982_02;
        let pose = pose_at(&p, theta);
        let set = [Slot::High, Slot::Cross];
        assert_eq!(
            lps[5].classify(&general(&lps[5], &pose), &pose),
            encode(set)
        );
        let (l, dl) = lps[5]
            .with_guess(set, &pose)
            .expect("[High, Cross] is the optimum there");
        // (the reference's ∂l_MTU/∂θ_s is 0.032_833_275_540_945_6 m/rad)
        let reference = (0.310_963_510_886_755_18, 0.025_830_644_753_457_04);
        assert!((l - reference.0).abs() <= 2e-16, "{l}");
        assert!((dl - reference.1).abs() <= 1e-16, "{dl}");
    }

    /// A wrong guess fails verification, and the call falls back to the general solver,
    /// bit for bit.
    #[test]
    fn a_wrong_guess_is_caught() {
        let (p, lps) = paths();
        const N: usize = 20_000;
        for (i, lp) in lps.iter().enumerate() {
            let mut wrong = lp.clone();
            wrong.alt.fill(NO_GUESS);
            let (mut tried, mut caught) = (0, 0);
            for k in 0..N {
                let theta = k as f64 * TAU / N as f64;
                let pose = pose_at(&p, theta);
                let right = class_at(&p, lp, theta);
                let st = general(lp, &pose);
                // every other active set, forced into the table
                for e in ALL_SETS.into_iter().filter(|&e| e != right) {
                    wrong.table.fill(e);
                    assert_eq!(wrong.guess(theta), decode(e));
                    let fast = wrong.length(theta, &pose);
                    tried += 1;
                    // (one that passes is a tie at a change of the active set, compared
                    // in `fast_path_equals_general_solver_over_a_turn`)
                    if wrong.reduced_entry(e, &pose).is_none() {
                        assert_eq!(
                            fast,
                            (st.length, st.dlength[ELBOW]),
                            "muscle {i} at {theta}: {:?}",
                            decode(e)
                        );
                        caught += 1;
                    }
                }
            }
            assert!(
                caught as f64 >= 0.999 * tried as f64,
                "muscle {i}: {caught} of {tried} wrong guesses caught"
            );
        }
    }

    /// The plant builds fast paths, on its first right-hand side, for exactly the four
    /// muscles that reach the forearm; on the reference flexion's range θ_e ∈ [55°, 95°]
    /// the first guess is taken at ≥ 95 % of the angles and one of the two at ≥ 99.5 %
    /// (and on over half the turn, see above).
    #[test]
    fn fast_path_is_taken_on_the_reference_flexion() {
        let model = Arm26::new(ArmParams::default()).expect("model");
        assert!(!model.locked_path.is_built());
        let init = crate::reference::initial_conditions();
        let x = model
            .initial_state(init.angles, init.velocities, init.stimulation)
            .expect("initial state");
        let mut dx = [0.0; state::N];
        assert!(model.derivatives(&x, &Inputs::default(), &mut dx));
        assert!(model.locked_path.is_built());
        // a clone shares the built tables
        assert!(model.clone().locked_path.is_built());
        let fast = model.locked_path.get().expect("locked shoulder");
        let moving = fast.each_ref().map(Option::is_some);
        assert_eq!(moving, [false, false, true, true, true, true]);
        let p = model.params();
        const N: usize = 40_000;
        for (i, lp) in fast.iter().enumerate() {
            let Some(lp) = lp else { continue };
            let (mut first, mut either) = (0, 0);
            for k in 0..=N {
                let theta = (55.0 + 40.0 * k as f64 / N as f64).to_radians();
                let pose = pose_at(p, theta);
                let ok = [lp.entry(theta), lp.second_entry(theta)]
                    .map(|e| lp.reduced_entry(e, &pose).is_some());
                first += usize::from(ok[0]);
                either += usize::from(ok[0] || ok[1]);
            }
            println!(
                "muscle {i}: first guess taken at {first}, either at {either} of {} angles \
                 in 55°–95°",
                N + 1
            );
            assert!(first as f64 >= 0.95 * (N + 1) as f64, "muscle {i}: {first}");
            // the second guess covers the cells where the active set changes once; in a cell
            // where it changes twice (biart_extensor's 67.0°–67.5°: [High, Cross] to
            // [Cross, Cross] to [Low, Cross]) the middle keeps the general solver
            assert!(
                either as f64 >= 0.995 * (N + 1) as f64 && either >= first,
                "muscle {i}: {either}"
            );
        }
    }

    /// `Arm26::derivatives` with the fast paths gives the right-hand side of the general
    /// solver to rounding (≤ 1e-11 relative, amplified by the stiff MTU) on states over a turn.
    #[test]
    fn derivatives_match_the_general_solver() {
        let model = Arm26::new(ArmParams::default()).expect("model");
        let mut general = model.clone();
        general.locked_path = LockedPaths(None);
        let init = crate::reference::initial_conditions();
        let x0 = model
            .initial_state(init.angles, init.velocities, init.stimulation)
            .expect("initial state");
        let u = Inputs {
            stimulation: crate::reference::PHASES[1],
            ..Default::default()
        };
        let (mut a, mut b) = ([0.0; state::N], [0.0; state::N]);
        const N: usize = 7_200;
        let mut worst: f64 = 0.0;
        for k in 0..N {
            let mut x = x0;
            x[state::THETA + 1] = k as f64 * TAU / N as f64;
            x[state::OMEGA + 1] = 3.0 * (k as f64).sin();
            let ok = model.derivatives(&x, &u, &mut a);
            assert_eq!(ok, general.derivatives(&x, &u, &mut b));
            for (v, w) in a.iter().zip(&b) {
                let dev = (v - w).abs() / w.abs().max(1.0);
                worst = worst.max(dev);
                assert!(dev <= 1e-11, "at {k}: {a:?} vs {b:?}");
            }
        }
        println!("largest relative deviation {worst:e}");
    }

    /// A free shoulder keeps the general solver everywhere.
    #[test]
    fn free_shoulder_has_no_fast_path() {
        let mut p = ArmParams::default();
        p.options.shoulder_locked = false;
        let model = Arm26::new(p).expect("model");
        assert!(model.locked_path.get().is_none());
    }
}
