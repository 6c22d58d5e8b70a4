//! One controller instance: parameters, inputs, the reference, and the run on the fixed
//! communication grid (the step count k, the delay line). The arithmetic is the model
//! crate's: [`Triphasic::open_loop`], [`SpindleReflex`] and [`total`], called in the order
//! of the master's loop (`arm26::master::cosim::run`).
//!
//! Timing. The master's loop, at grid point k: reads l_CE, v_CE of point k, pushes the
//! spindle error of point k into a reflex with lag δ/h, reads its feedback (the error of
//! point k − δ/h) and sets u(t_k). Here the inputs of point k are pushed during the
//! fmi2DoStep that starts at t_k, so at point k the errors of points 0 … k − 1 are in; a
//! [`SpindleReflex`] with lag δ/h − 1 then gives the error of point k − δ/h, the master's,
//! for every δ/h ≥ 1 (δ/h = 0 would need the inputs of point k itself: direct
//! feedthrough, refused).

use crate::reference::{self, same_time, Reference};
use crate::variables::{Inputs, Params};
use arm26_model::control::reflex::total;
use arm26_model::control::{ReflexGains, SpindleReflex, Triphasic};
use arm26_model::model::N_MUSCLES;
use std::sync::Arc;

/// Largest delay line accepted, in steps (delay / h): 9.6 MB of errors.
pub const MAX_LAG: usize = 100_000;

/// Most steps of a run (2^53: k h stays exact in the step count).
pub const MAX_STEPS: u64 = 1 << 53;

/// The spindle errors (length, velocity) of the six muscles at one grid point [m, m/s].
pub type Errors = [[f64; 2]; N_MUSCLES];

/// The delay line: the model crate's reflex, and the errors it holds (its buffer is
/// private, so an FMU state keeps them here too, in the same ring layout).
#[derive(Debug, Clone)]
pub struct Reflex {
    /// The reflex with lag δ/h − 1 (see the module documentation).
    pub spindle: SpindleReflex,
    /// The errors of the last `lag` points: error j at `recent[j % lag]`.
    pub recent: Vec<Errors>,
}

/// The communication grid, fixed by the first fmi2DoStep.
#[derive(Debug, Clone)]
pub struct Grid {
    /// Communication step h [s].
    pub h: f64,
    /// δ/h (0 without a reflex).
    pub lag: usize,
    /// The delay line (when kp or kd is not 0).
    pub reflex: Option<Reflex>,
}

/// Everything an FMU state saves (default: a new instance's).
#[derive(Debug, Clone, Default)]
pub struct Core {
    /// Parameters.
    pub params: Params,
    /// Inputs.
    pub inputs: Inputs,
    /// Stop time of fmi2SetupExperiment [s].
    pub stop: Option<f64>,
    /// λ, λ̇ (read in fmi2ExitInitializationMode when the reflex is on).
    pub reference: Option<Arc<Reference>>,
    /// The grid (after the first fmi2DoStep).
    pub grid: Option<Grid>,
    /// Steps done, k.
    pub steps: u64,
    /// Whether the run went past the reference's last row (warned once).
    pub past_reference: bool,
}

/// What a successful step reports.
#[derive(Debug, Clone, PartialEq)]
pub enum Stepped {
    /// Nothing to say.
    Ok,
    /// The step used the first grid point past the reference's rows (text for the log).
    PastReference(String),
}

/// Whether the reflex is on (kp or kd not 0).
pub fn reflex_on(p: &Params) -> bool {
    p.gains.kp != 0.0 || p.gains.kd != 0.0
}

/// The grid for step `h` [s]: δ a whole number ≥ 1 of steps when the reflex is on, the
/// reference's rows at k h. Errors name the values.
pub fn grid_for(p: &Params, reference: Option<&Reference>, h: f64) -> Result<Grid, String> {
    if !(h > 0.0 && h.is_finite()) {
        return Err(format!(
            "communicationStepSize {h} s must be finite and > 0"
        ));
    }
    if !reflex_on(p) {
        return Ok(Grid {
            h,
            lag: 0,
            reflex: None,
        });
    }
    let delay = p.gains.delay;
    let steps = delay / h;
    // h > 0 and both finite: steps is a number
    if steps > MAX_LAG as f64 + 0.5 {
        return Err(format!(
            "delay {delay} s is {steps} steps of {h} s, more than the {MAX_LAG} the delay line holds"
        ));
    }
    let lag = steps.round() as usize;
    if ((lag as f64) * h - delay).abs() > 1e-9 {
        return Err(format!(
            "the communication step {h} s does not divide the delay {delay} s (delay/h = {steps}): the delay line is exact on the grid only (canHandleVariableCommunicationStepSize=\"false\")"
        ));
    }
    if lag == 0 {
        return Err(format!(
            "the delay {delay} s is shorter than one communication step {h} s: the outputs would depend on the inputs of the same communication point (direct feedthrough, which this FMU does not have); use a delay of at least one step, or kp = kd = 0"
        ));
    }
    let reference = reference.ok_or("the reference was not read")?;
    reference
        .check_grid(h)
        .map_err(|e| format!("reference {}: {e}", p.reference.to_string_lossy()))?;
    let gains = ReflexGains {
        delay: (lag - 1) as f64 * h,
        ..p.gains
    };
    let spindle = SpindleReflex::new(gains, p.l_opt, h).map_err(|e| e.to_string())?;
    Ok(Grid {
        h,
        lag,
        reflex: Some(Reflex {
            spindle,
            recent: vec![[[0.0; 2]; N_MUSCLES]; lag],
        }),
    })
}

impl Reflex {
    /// Records the error of grid point `k` (λ, λ̇ of row k; past the reference's rows the
    /// error is zero, λ = l_CE and λ̇ = v_CE, as in the master's loop).
    pub fn push(&mut self, k: u64, inputs: &Inputs, reference: &Reference) {
        let row = usize::try_from(k).ok();
        let lam = row
            .and_then(|r| reference.lambda.get(r))
            .unwrap_or(&inputs.l_ce);
        let lam_dot = row
            .and_then(|r| reference.lambda_dot.get(r))
            .unwrap_or(&inputs.v_ce);
        self.spindle.push(&inputs.l_ce, &inputs.v_ce, lam, lam_dot);
        let n = self.recent.len() as u64;
        if n > 0 {
            self.recent[(k % n) as usize] =
                core::array::from_fn(|i| [inputs.l_ce[i] - lam[i], inputs.v_ce[i] - lam_dot[i]]);
        }
    }

    /// The delay line after `k` pushes whose last `min(k, lag)` errors are `recent` (ring
    /// layout of [`Reflex::recent`]): replays them into a fresh reflex (x − 0 = x
    /// exactly), after `k mod lag` zero errors so that its ring position is the original's.
    pub fn rebuild(fresh: SpindleReflex, recent: Vec<Errors>, k: u64) -> Self {
        let mut spindle = fresh;
        let n = recent.len() as u64;
        let zero = [0.0; N_MUSCLES];
        let replay = |s: &mut SpindleReflex, e: &Errors| {
            let l: [f64; N_MUSCLES] = core::array::from_fn(|i| e[i][0]);
            let v: [f64; N_MUSCLES] = core::array::from_fn(|i| e[i][1]);
            s.push(&l, &v, &zero, &zero);
        };
        if n > 0 {
            if k >= n {
                for _ in 0..k % n {
                    spindle.push(&zero, &zero, &zero, &zero);
                }
                for j in 0..n {
                    replay(&mut spindle, &recent[((k - n + j) % n) as usize]);
                }
            } else {
                for e in &recent[..k as usize] {
                    replay(&mut spindle, e);
                }
            }
        }
        Self { spindle, recent }
    }
}

impl Core {
    /// The time of the current grid point, t_k = k h [s] (0 before the first step).
    pub fn time(&self) -> f64 {
        self.grid.as_ref().map_or(0.0, |g| self.steps as f64 * g.h)
    }

    /// u_open(t_k).
    pub fn open(&self) -> [f64; N_MUSCLES] {
        let p: &Triphasic = &self.params.open;
        p.open_loop(self.time())
    }

    /// u_closed at point k: the error of point k − δ/h (0 before it exists, and without
    /// a reflex).
    pub fn closed(&self) -> [f64; N_MUSCLES] {
        match self.grid.as_ref().and_then(|g| g.reflex.as_ref()) {
            Some(r) => r.spindle.feedback(),
            None => [0.0; N_MUSCLES],
        }
    }

    /// u = clip(u_open + u_closed, 0, 1).
    pub fn u(&self) -> [f64; N_MUSCLES] {
        total(&self.open(), &self.closed())
    }

    /// fmi2SetupExperiment: the grid starts at t = 0.
    pub fn setup(&mut self, start: f64, stop: Option<f64>) -> Result<(), String> {
        if start != 0.0 {
            return Err(format!(
                "startTime {start} s: the controller's grid starts at t = 0 (the open loop's onset is at 0.1 s, the reference's first row at 0)"
            ));
        }
        if let Some(s) = stop {
            if s.is_nan() || s < 0.0 {
                return Err(format!("stopTime {s} s must be >= the start time 0"));
            }
        }
        self.stop = stop;
        Ok(())
    }

    /// fmi2ExitInitializationMode: reads the reference when the reflex is on.
    pub fn initialize(&mut self, resources: Option<&str>) -> Result<(), String> {
        self.reference = None;
        if !reflex_on(&self.params) {
            return Ok(());
        }
        let name = self.params.reference.to_string_lossy().into_owned();
        let dir = reference::resources_dir(resources).map_err(|e| {
            format!(
                "kp = {} or kd = {} is not 0, so the reference {name} is needed, but {e}",
                self.params.gains.kp, self.params.gains.kd
            )
        })?;
        let path = dir.join(&name);
        let r = reference::load(&path)
            .map_err(|e| format!("reference file {}: {e}", path.display()))?;
        self.reference = Some(Arc::new(r));
        Ok(())
    }

    /// fmi2DoStep from `t` by `h`: checks the grid (fixing it at the first step), then
    /// records the spindle error of the current point and moves to the next. A refusal
    /// leaves the instance unchanged.
    pub fn step(&mut self, t: f64, h: f64) -> Result<Stepped, String> {
        if !(h > 0.0 && h.is_finite()) {
            return Err(format!(
                "communicationStepSize {h} s must be finite and > 0"
            ));
        }
        let fresh = match &self.grid {
            Some(g) if !same_time(h, g.h) => {
                return Err(format!(
                    "communicationStepSize {h} s differs from the first step's {} s: the grid t_k = k h and the delay line are fixed by the first fmi2DoStep (canHandleVariableCommunicationStepSize=\"false\")",
                    g.h
                ));
            }
            Some(_) => None,
            None => Some(grid_for(&self.params, self.reference.as_deref(), h)?),
        };
        let grid = fresh.as_ref().or(self.grid.as_ref()).ok_or("no grid")?;
        let (k, h0) = (self.steps, grid.h);
        if k >= MAX_STEPS {
            return Err(format!(
                "{k} steps: the step count of the grid is exhausted"
            ));
        }
        let now = k as f64 * h0;
        if !same_time(t, now) {
            return Err(format!(
                "currentCommunicationPoint {t} s is not the instance's time {now} s (k = {k} steps of {h0} s)"
            ));
        }
        let end = (k + 1) as f64 * h0;
        if let Some(stop) = self.stop {
            if end > stop && !same_time(end, stop) {
                return Err(format!(
                    "the step to {end} s goes beyond the stop time {stop} s"
                ));
            }
        }
        if let Some(g) = fresh {
            self.grid = Some(g);
        }
        let mut report = Stepped::Ok;
        if let (Some(g), Some(r)) = (self.grid.as_mut(), self.reference.as_deref()) {
            if let Some(reflex) = g.reflex.as_mut() {
                reflex.push(k, &self.inputs, r);
                if k as usize >= r.len() && !self.past_reference {
                    self.past_reference = true;
                    report = Stepped::PastReference(format!(
                        "grid point {k} (t = {now} s) is past the reference's last row ({} rows): from here on the spindle error is taken as 0 (lambda = l_CE, dlambda = v_CE), as the master does",
                        r.len()
                    ));
                }
            }
        }
        self.steps = k + 1;
        Ok(report)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reflex_params(kp: f64, delay: f64) -> Params {
        Params {
            gains: ReflexGains {
                kp,
                kd: 0.02,
                delay,
            },
            ..Params::default()
        }
    }

    fn grid_reference(rows: usize, h: f64) -> Reference {
        Reference::from_rows((0..rows).map(|k| {
            let t = k as f64 * h;
            (t, [0.1 + 0.01 * t; N_MUSCLES], [0.01; N_MUSCLES])
        }))
        .expect("reference")
    }

    #[test]
    fn the_grid_checks_refuse_with_the_values() {
        let r = grid_reference(100, 1e-3);
        let p = reflex_params(0.5, 0.05);
        assert_eq!(grid_for(&p, Some(&r), 1e-3).expect("1 ms").lag, 50);
        let e = grid_for(&p, Some(&r), 0.01).map(|_| ()).unwrap_err();
        assert!(e.contains("reference reference.csv: row 1"), "{e}");
        let e = grid_for(&p, Some(&r), 0.7e-3).map(|_| ()).unwrap_err();
        assert!(
            e.contains("0.0007 s does not divide the delay 0.05 s"),
            "{e}"
        );
        let e = grid_for(&reflex_params(0.5, 0.0), Some(&r), 1e-3)
            .map(|_| ())
            .unwrap_err();
        assert!(e.contains("shorter than one communication step"), "{e}");
        let e = grid_for(&reflex_params(0.5, 0.0004), Some(&r), 1e-3)
            .map(|_| ())
            .unwrap_err();
        assert!(e.contains("does not divide"), "{e}");
        let e = grid_for(&p, Some(&r), 1e-9).map(|_| ()).unwrap_err();
        assert!(e.contains("more than the 100000"), "{e}");
        for bad in [0.0, -1e-3, f64::NAN, f64::INFINITY] {
            assert!(grid_for(&p, Some(&r), bad).is_err(), "{bad}");
        }
        // pure open loop: no delay checks, no reference
        let open = Params::default();
        assert_eq!(grid_for(&open, None, 0.7e-3).expect("open loop").lag, 0);
    }

    #[test]
    fn steps_off_the_grid_or_of_another_size_are_refused_unchanged() {
        let mut c = Core::default();
        c.initialize(None).expect("open loop needs no resources");
        c.step(0.0, 1e-3).expect("first");
        c.step(1e-3 + 1e-17, 1e-3 * (1.0 + 1e-14))
            .expect("jitter is fine");
        let before = format!("{c:?}");
        let e = c.step(2e-3, 2e-3).unwrap_err();
        assert!(e.contains("differs from the first step's 0.001 s"), "{e}");
        let e = c.step(3e-3, 1e-3).unwrap_err();
        assert!(e.contains("is not the instance's time 0.002 s"), "{e}");
        assert_eq!(format!("{c:?}"), before, "refusals change nothing");
        c.stop = Some(0.003);
        c.step(2e-3, 1e-3).expect("to the stop time");
        assert!(c
            .step(3e-3, 1e-3)
            .unwrap_err()
            .contains("beyond the stop time"));
        assert!(Core::default()
            .setup(0.5, None)
            .unwrap_err()
            .contains("starts at t = 0"));
        assert!(Core::default().setup(0.0, Some(f64::NAN)).is_err());
    }

    #[test]
    fn outputs_follow_the_masters_loop_bit_for_bit() {
        let h = 1e-3;
        let r = grid_reference(400, h);
        let p = reflex_params(0.7, 0.025);
        let mut c = Core {
            params: p.clone(),
            reference: Some(Arc::new(r.clone())),
            ..Core::default()
        };
        let mut master = SpindleReflex::new(p.gains, p.l_opt, h).expect("reflex");
        let input = |k: usize| Inputs {
            l_ce: core::array::from_fn(|i| 0.1 + 1e-4 * ((k * (i + 3)) % 17) as f64),
            v_ce: core::array::from_fn(|i| 0.02 * ((k + i) % 5) as f64 - 0.04),
        };
        for k in 0..420 {
            let inputs = input(k);
            // the master at point k
            let lam = r.lambda.get(k).copied().unwrap_or(inputs.l_ce);
            let lam_dot = r.lambda_dot.get(k).copied().unwrap_or(inputs.v_ce);
            master.push(&inputs.l_ce, &inputs.v_ce, &lam, &lam_dot);
            let closed = master.feedback();
            let open = p.open.open_loop(k as f64 * h);
            assert_eq!(c.closed(), closed, "k = {k}");
            assert_eq!(c.u(), total(&open, &closed), "k = {k}");
            if k < 25 {
                assert_eq!(closed, [0.0; N_MUSCLES]);
            }
            c.inputs = inputs;
            let s = c.step(k as f64 * h, h).expect("step");
            assert_eq!(matches!(s, Stepped::PastReference(_)), k == 400, "k = {k}");
        }
    }

    #[test]
    fn a_rebuilt_delay_line_continues_identically() {
        let h = 1e-3;
        let r = Arc::new(grid_reference(200, h));
        let p = reflex_params(1.3, 0.007);
        let mut c = Core {
            params: p.clone(),
            reference: Some(r.clone()),
            ..Core::default()
        };
        for k in 0..60u64 {
            if [0, 3, 6, 7, 8, 13, 14, 50].contains(&k) {
                // rebuild from the saved errors and run both for 30 steps
                let mut copy = c.clone();
                if let Some(g) = copy.grid.as_mut() {
                    let fresh = grid_for(&p, Some(&r), h).expect("grid");
                    let recent = g
                        .reflex
                        .as_ref()
                        .map(|x| x.recent.clone())
                        .unwrap_or_default();
                    let spindle = fresh.reflex.map(|x| x.spindle).expect("reflex");
                    g.reflex = Some(Reflex::rebuild(spindle, recent, k));
                }
                let mut orig = c.clone();
                for j in 0..30 {
                    assert_eq!(copy.u(), orig.u(), "saved at {k}, +{j}");
                    let inputs = Inputs {
                        l_ce: [0.1 + 1e-3 * ((k + j) % 7) as f64; N_MUSCLES],
                        v_ce: [-0.01 * ((k + 2 * j) % 3) as f64; N_MUSCLES],
                    };
                    copy.inputs = inputs;
                    orig.inputs = inputs;
                    let t = (k + j) as f64 * h;
                    copy.step(t, h).expect("copy");
                    orig.step(t, h).expect("orig");
                }
            }
            c.inputs.l_ce = [0.1 + 1e-3 * (k % 5) as f64; N_MUSCLES];
            c.step(k as f64 * h, h).expect("step");
        }
    }
}
