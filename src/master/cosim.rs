//! The co-simulation loop of the paper's Figure 1: neural control in the master, the
//! musculoskeletal plant inside `Arm26.fmu`. Communication every `dt` (1 ms), plus a
//! communication point exactly on every switching time (0.1 s, t1, t2, perturbation onset
//! and end), so the open loop switches where it should and criteria vary smoothly with t1.
//!
//! With [`RunSpec::fixed_grid`] the loop communicates on the uniform grid only, as an FMI
//! tool with a fixed communication step does (libcosim, fmpy's step loop, an SSP run of
//! `Controller.fmu` with `Arm26.fmu`): the open loop and the pulse are then evaluated at the
//! grid points only, so a switching time between two points takes effect at the next one.
//!
//! The spindle reflex samples the fibre lengths and velocities on the uniform grid only
//! (its delay line is a ring buffer of whole steps); between grid points its output is held.

use super::trace::Trace;
use crate::control::reflex::total;
use crate::control::{JointFeedback, JointPd, ReflexGains, SpindleReflex, Triphasic};
use crate::master::fmu::importer::{Fmu, ImportError, Instance};
use crate::model::{MUSCLE_NAMES, N_MUSCLES};
use std::fmt;
use std::sync::Arc;

/// What can go wrong in an experiment.
#[derive(Debug)]
pub enum MasterError {
    /// The FMU refused or failed.
    Fmu(ImportError),
    /// A bad setting, named.
    Config(String),
    /// A run of an experiment failed: its name, and why.
    Run(String, Box<MasterError>),
}

impl fmt::Display for MasterError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Fmu(e) => write!(f, "{e}"),
            Self::Config(s) => f.write_str(s),
            Self::Run(name, e) => write!(f, "run {name}: {e}"),
        }
    }
}
impl std::error::Error for MasterError {}
impl From<ImportError> for MasterError {
    fn from(e: ImportError) -> Self {
        Self::Fmu(e)
    }
}

/// The outputs every run records, in this order (after the master's own columns).
pub fn recorded_outputs() -> Vec<String> {
    let mut v: Vec<String> = [
        "angle",
        "velocity",
        "acceleration",
        "muscle_torque",
        "constraint_force_x",
        "constraint_force_z",
        "constraint_force",
    ]
    .iter()
    .map(|f| format!("elbow.{f}"))
    .collect();
    for m in MUSCLE_NAMES {
        for f in [
            "u_seen",
            "gamma",
            "activation",
            "l_CE",
            "v_CE",
            "l_MTU",
            "v_MTU",
            "F_MTU",
            "F_CE",
            "F_PEE",
            "F_SEE",
            "F_SDE",
            "moment_arm_elbow",
        ] {
            v.push(format!("{m}.{f}"));
        }
        for k in 1..=2 {
            for c in ["_x", "_z", ""] {
                v.push(format!("{m}.ellipse{k}.contact_force{c}"));
            }
        }
    }
    v
}

/// The geometry a run records with [`RunSpec::record_geometry`] (after the
/// [`recorded_outputs`]): the joint centres, the wrist and every muscle path's points, what
/// the animation draws (`crate::master::output::animation`).
pub fn geometry_outputs() -> Vec<String> {
    let mut v = Vec::new();
    for p in ["shoulder.position", "elbow.position", "wrist.position"] {
        v.extend([format!("{p}_x"), format!("{p}_z")]);
    }
    for m in MUSCLE_NAMES {
        for p in ["origin", "ellipse1.point", "ellipse2.point", "insertion"] {
            v.extend([format!("{m}.{p}_x"), format!("{m}.{p}_z")]);
        }
    }
    v
}

/// Reference fibre lengths and velocities λ, λ̇ on the uniform grid (from an unperturbed run).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SpindleReference {
    /// λ at grid point k [m].
    pub lambda: Vec<[f64; N_MUSCLES]>,
    /// λ̇ at grid point k [m/s].
    pub lambda_dot: Vec<[f64; N_MUSCLES]>,
}

/// The torque-driven comparison: the recorded net muscle torque of the reference run on the
/// uniform grid, optionally with joint-angle PD feedback toward the reference trajectory.
#[derive(Debug, Clone, PartialEq)]
pub struct TorqueDrive {
    /// Net muscle torque of the reference run at grid point k [N m].
    pub torque: Vec<f64>,
    /// Reference elbow angle at grid point k [rad].
    pub angle: Vec<f64>,
    /// Reference elbow velocity at grid point k [rad/s].
    pub velocity: Vec<f64>,
    /// Feedback, if any.
    pub feedback: Option<JointPd>,
}

/// A torque pulse on the elbow.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Impulse {
    /// Onset [s].
    pub start: f64,
    /// Duration [s].
    pub duration: f64,
    /// Torque, flexion positive [N m].
    pub torque: f64,
}

/// One run of the plant.
#[derive(Debug, Clone)]
pub struct RunSpec {
    /// Name (CSV file name).
    pub name: String,
    /// Initial elbow angle [rad].
    pub start_angle: f64,
    /// Open-loop stimulation (muscle model) — None for the torque-driven model.
    pub open_loop: Option<Triphasic>,
    /// Spindle reflex with its reference (None: open loop).
    pub reflex: Option<(ReflexGains, Arc<SpindleReference>)>,
    /// Torque-driven model (muscles off).
    pub torque_drive: Option<Arc<TorqueDrive>>,
    /// Inertia added to the forearm for the whole run (robot + perturbation) [kg m²].
    pub extra_inertia: f64,
    /// Extra elbow damping for the whole run [N m s/rad].
    pub extra_damping: f64,
    /// Constant elbow torque (the dynamic experiments' gravity-like −1.5 N m) [N m].
    pub constant_torque: f64,
    /// Torque pulse.
    pub impulse: Option<Impulse>,
    /// Duration [s].
    pub duration: f64,
    /// Uniform communication step [s].
    pub dt: f64,
    /// Communicate on the uniform grid only (no extra points on the switching times): the
    /// open loop and the pulse are sampled at the grid points t_k = k dt, and every step is
    /// fmi2DoStep(t_k, dt), as a fixed-step FMI tool calls it. `false` (the experiments): a
    /// communication point on every switching time too, steps between adjacent points.
    pub fixed_grid: bool,
    /// Record the [`geometry_outputs`] too (62 more columns; `reproduce` does, for the
    /// animations; the calibration's many runs do not).
    pub record_geometry: bool,
}

/// What a run produced.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// Every recorded output plus `u_open.<m>`, `u_closed.<m>` and `elbow.external_torque`.
    pub trace: Trace,
    /// Fibre lengths and velocities on the uniform grid (a reference for reflex runs).
    pub spindle: SpindleReference,
    /// Net muscle torque and elbow angle/velocity on the uniform grid.
    pub grid_torque: Vec<f64>,
    /// Elbow angle on the grid [rad].
    pub grid_angle: Vec<f64>,
    /// Elbow velocity on the grid [rad/s].
    pub grid_velocity: Vec<f64>,
}

/// Value references the loop needs, looked up once per FMU.
struct Vrs {
    stim: Vec<u32>,
    torque: u32,
    inertia: u32,
    damping: u32,
    muscles_active: u32,
    initial_angle: u32,
    outputs: Vec<u32>,
    geometry: Vec<u32>,
    l_ce: Vec<u32>,
    v_ce: Vec<u32>,
    l_opt: Vec<u32>,
}

impl Vrs {
    fn new(fmu: &Fmu) -> Result<Self, ImportError> {
        let per = |f: &str| {
            MUSCLE_NAMES
                .iter()
                .map(|m| fmu.real(&format!("{m}.{f}")))
                .collect::<Result<Vec<_>, _>>()
        };
        Ok(Self {
            stim: per("u")?,
            torque: fmu.real("elbow.external_torque")?,
            inertia: fmu.real("elbow.extra_inertia")?,
            damping: fmu.real("elbow.extra_damping")?,
            muscles_active: fmu.vr(
                "muscles_active",
                crate::master::fmu::description::VarType::Boolean,
            )?,
            initial_angle: fmu.real("elbow.initial_angle")?,
            outputs: recorded_outputs()
                .iter()
                .map(|n| fmu.real(n))
                .collect::<Result<Vec<_>, _>>()?,
            geometry: geometry_outputs()
                .iter()
                .map(|n| fmu.real(n))
                .collect::<Result<Vec<_>, _>>()?,
            l_ce: per("l_CE")?,
            v_ce: per("v_CE")?,
            l_opt: per("l_CE_opt")?,
        })
    }
}

/// The communication points: the uniform grid plus the given event times, sorted.
pub fn communication_points(duration: f64, dt: f64, events: &[f64]) -> Vec<f64> {
    let n = (duration / dt).round() as usize;
    let mut pts: Vec<f64> = (0..=n).map(|k| k as f64 * dt).collect();
    for &e in events {
        if e > 0.0 && e < duration && pts.iter().all(|p| (p - e).abs() > 1e-9) {
            pts.push(e);
        }
    }
    pts.sort_by(f64::total_cmp);
    pts
}

/// The relative tolerance the experiments ask of the FMU (fmi2SetupExperiment): tighter
/// than its default 1e-5, so that the tables are converged to the digits they print (at
/// 1e-7 every criterion of `arm26 reproduce` equals a 1e-9 run's; at the default, the
/// third-order pair's errors at 1 ms steps, up to 6.5e-5 rad in the closed-loop pulse
/// runs, move the third decimal of a dysmetria).
pub const EXPERIMENT_TOLERANCE: f64 = 1e-7;

/// Runs one experiment through a fresh instance of `fmu`.
pub fn run(fmu: &Arc<Fmu>, spec: &RunSpec) -> Result<RunResult, MasterError> {
    if !(spec.dt > 0.0 && spec.duration > 0.0) {
        return Err(MasterError::Config(format!(
            "{}: dt = {} and duration = {} must be > 0",
            spec.name, spec.dt, spec.duration
        )));
    }
    let v = Vrs::new(fmu)?;
    let mut inst = fmu.instantiate(&spec.name, false, false)?;
    inst.setup_experiment(Some(EXPERIMENT_TOLERANCE), 0.0, Some(spec.duration))?;
    let muscles = spec.torque_drive.is_none();
    inst.set_boolean(&[v.muscles_active], &[muscles])?;
    inst.set_real(&[v.initial_angle], &[spec.start_angle])?;
    inst.enter_initialization_mode()?;
    let u0 = spec.open_loop.map(|p| p.u0).unwrap_or([0.0; N_MUSCLES]);
    inst.set_real(&v.stim, &u0)?;
    inst.set_real(
        &[v.inertia, v.damping, v.torque],
        &[spec.extra_inertia, spec.extra_damping, spec.constant_torque],
    )?;
    inst.exit_initialization_mode()?;
    let mut l_opt = [0.0; N_MUSCLES];
    inst.get_real(&v.l_opt, &mut l_opt)?;
    let mut reflex = match &spec.reflex {
        Some((g, r)) => Some((
            SpindleReflex::new(*g, l_opt, spec.dt)
                .map_err(|e| MasterError::Config(format!("{}: {e}", spec.name)))?,
            r.clone(),
        )),
        None => None,
    };
    let mut joint_fb = spec
        .torque_drive
        .as_ref()
        .and_then(|d| d.feedback)
        .map(|g| JointFeedback::new(g, spec.dt));
    let mut events: Vec<f64> = spec
        .open_loop
        .map(|p| p.switch_times().to_vec())
        .unwrap_or_default();
    if let Some(i) = spec.impulse {
        events.extend([i.start, i.start + i.duration]);
    }
    if spec.fixed_grid {
        events.clear();
    }
    let points = communication_points(spec.duration, spec.dt, &events);
    let mut names: Vec<String> = recorded_outputs();
    if spec.record_geometry {
        names.extend(geometry_outputs());
    }
    names.push("elbow.external_torque".into());
    for m in MUSCLE_NAMES {
        names.push(format!("u_open.{m}"));
    }
    for m in MUSCLE_NAMES {
        names.push(format!("u_closed.{m}"));
    }
    let units: Vec<String> = names
        .iter()
        .map(|n| {
            if n.starts_with("u_open.") || n.starts_with("u_closed.") {
                "1".to_owned()
            } else {
                fmu.unit(n).unwrap_or_default().to_owned()
            }
        })
        .collect();
    let mut trace = Trace::new(&spec.name, names).with_units(units);
    let mut out = vec![0.0; v.outputs.len()];
    let mut geometry = vec![0.0; v.geometry.len()];
    let mut spindle = SpindleReference::default();
    let (mut grid_torque, mut grid_angle, mut grid_velocity) = (Vec::new(), Vec::new(), Vec::new());
    let mut closed = [0.0; N_MUSCLES];
    let mut tau_drive = 0.0;
    for (k, &t) in points.iter().enumerate() {
        inst.get_real(&v.outputs, &mut out)?;
        let grid_index = (t / spec.dt).round();
        let on_grid = (grid_index * spec.dt - t).abs() < 1e-9;
        if on_grid {
            let g = grid_index as usize;
            let (mut l, mut vel) = ([0.0; N_MUSCLES], [0.0; N_MUSCLES]);
            inst.get_real(&v.l_ce, &mut l)?;
            inst.get_real(&v.v_ce, &mut vel)?;
            spindle.lambda.push(l);
            spindle.lambda_dot.push(vel);
            grid_torque.push(out[3]);
            grid_angle.push(out[0]);
            grid_velocity.push(out[1]);
            if let Some((r, reference)) = reflex.as_mut() {
                let lam = reference.lambda.get(g).copied().unwrap_or(l);
                let lam_dot = reference.lambda_dot.get(g).copied().unwrap_or(vel);
                r.push(&l, &vel, &lam, &lam_dot);
                closed = r.feedback();
            }
            if let Some(d) = &spec.torque_drive {
                let i = g.min(d.torque.len().saturating_sub(1));
                if let Some(f) = joint_fb.as_mut() {
                    f.push(
                        d.angle.get(i).copied().unwrap_or(0.0) - out[0],
                        d.velocity.get(i).copied().unwrap_or(0.0) - out[1],
                    );
                }
                tau_drive = d.torque.get(i).copied().unwrap_or(0.0)
                    + joint_fb.as_ref().map_or(0.0, JointFeedback::torque);
            }
        }
        let open = spec
            .open_loop
            .map(|p| p.open_loop(t))
            .unwrap_or([0.0; N_MUSCLES]);
        let u = total(&open, &closed);
        let pulse = spec
            .impulse
            .filter(|i| t >= i.start - 1e-12 && t < i.start + i.duration - 1e-12)
            .map_or(0.0, |i| i.torque);
        let tau = spec.constant_torque + pulse + tau_drive;
        let mut row = out.clone();
        if spec.record_geometry {
            inst.get_real(&v.geometry, &mut geometry)?;
            row.extend_from_slice(&geometry);
        }
        row.push(tau);
        row.extend_from_slice(&open);
        row.extend_from_slice(&closed);
        trace.push(t, &row);
        if k + 1 == points.len() {
            break;
        }
        if muscles {
            inst.set_real(&v.stim, &u)?;
        }
        inst.set_real(&[v.torque], &[tau])?;
        // on the fixed grid every step is dt from t_k = k dt, as a fixed-step tool calls it
        let h = if spec.fixed_grid {
            spec.dt
        } else {
            points[k + 1] - t
        };
        inst.do_step(t, h)?;
    }
    inst.terminate()?;
    Ok(RunResult {
        trace,
        spindle,
        grid_torque,
        grid_angle,
        grid_velocity,
    })
}

/// Static net elbow torque [N m] (muscles + an external torque) at a given elbow angle with
/// stimulations held at steady state, read from one instance kept in initialization mode
/// (the elbow angle is a fixed parameter, settable there; each query rebuilds the
/// instance's initial state, so successive queries are independent).
pub struct StaticProbe {
    inst: Instance,
    initial_angle: u32,
    stim: Vec<u32>,
    torque: u32,
}

impl StaticProbe {
    /// A probe on a fresh instance of `fmu` with `extra_inertia` [kg m²] added.
    pub fn new(fmu: &Arc<Fmu>, extra_inertia: f64) -> Result<Self, MasterError> {
        let per = |f: &str| {
            MUSCLE_NAMES
                .iter()
                .map(|m| fmu.real(&format!("{m}.{f}")))
                .collect::<Result<Vec<_>, _>>()
        };
        let mut inst: Instance = fmu.instantiate("equilibrium", false, false)?;
        inst.setup_experiment(None, 0.0, None)?;
        inst.enter_initialization_mode()?;
        inst.set_real(&[fmu.real("elbow.extra_inertia")?], &[extra_inertia])?;
        Ok(Self {
            inst,
            initial_angle: fmu.real("elbow.initial_angle")?,
            stim: per("u")?,
            torque: fmu.real("elbow.muscle_torque")?,
        })
    }

    /// Net static elbow torque [N m] at `angle` [rad] with stimulations `u` plus
    /// `external` [N m].
    pub fn torque(
        &mut self,
        angle: f64,
        u: &[f64; N_MUSCLES],
        external: f64,
    ) -> Result<f64, MasterError> {
        self.inst.set_real(&[self.initial_angle], &[angle])?;
        self.inst.set_real(&self.stim, u)?;
        let mut tau = [0.0];
        self.inst.get_real(&[self.torque], &mut tau)?;
        Ok(tau[0] + external)
    }
}

/// [`StaticProbe::torque`] on a fresh instance (one query).
pub fn static_torque(
    fmu: &Arc<Fmu>,
    angle: f64,
    u: &[f64; N_MUSCLES],
    external: f64,
    extra_inertia: f64,
) -> Result<f64, MasterError> {
    StaticProbe::new(fmu, extra_inertia)?.torque(angle, u, external)
}
