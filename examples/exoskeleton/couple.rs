//! Couples Arm26.fmu with the elbow exoskeleton FMU (`exo_fmu.rs`) through the project's
//! own importer (`arm26::master::Fmu`), at a 1 ms communication step, and runs the
//! reference flexion (`arm26::reference`, 60° → 90°) three times:
//!
//! - (a) `unperturbed`: open loop only, no exoskeleton. Every muscle's `l_CE`, `v_CE` at
//!   each communication point is recorded as the reflex reference λ, λ̇.
//! - (b) `reflex`: a perturbation torque impulse on the elbow (default −5 N m for 37.5 ms
//!   from 0.2 s) with the delayed spindle reflex (kp = 0.3, kd = 0.03, δ = 50 ms):
//!   u = clip(u_open + u_closed, 0, 1).
//! - (c) `reflex+exo`: as (b), with the exoskeleton attached: θ_ref = 90° (the final
//!   angle), stiffness k, damping b (defaults 2 N m/rad, 0.2 N m s/rad), no motor command
//!   (`motor.command` stays 0, so `motor.delivered_torque` is 0 too).
//!
//! Coupling (Jacobi, both FMUs step from the same communication point): the arm's
//! `elbow.angle`, `elbow.velocity` → the exoskeleton's `arm.angle`, `arm.velocity`; the
//! exoskeleton's `interaction_torque` + the perturbation → the arm's
//! `elbow.external_torque`. Flexion is positive in both FMUs.
//!
//! ```text
//! cargo build --release --bin arm26-fmu --example exo_fmu --example exoskeleton
//! target/release/examples/exoskeleton [--arm Arm26.fmu] [--exo Exoskeleton.fmu]
//!     [--out DIR] [--stiffness K] [--damping B] [--perturbation NM]
//! ```
//!
//! Without `--arm`, Arm26.fmu is packaged by the `arm26-fmu` program of the same build
//! (`target/release/arm26-fmu`); without `--exo`, Exoskeleton.fmu is packaged from
//! `libexo_fmu.so` next to this program. Both land in the output directory (default
//! `target/exoskeleton/`), with one CSV per run and a summary table on stdout.

#[path = "package.rs"]
mod package;

use arm26::control::reflex::{self, ReflexGains, SpindleReflex};
use arm26::master::trace::csv_number as num;
use arm26::master::{Fmu, Instance};
use arm26::model::{MUSCLE_NAMES, N_MUSCLES};
use arm26::reference;
use std::error::Error;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Communication step [s].
const DT: f64 = 0.001;

type Result<T> = std::result::Result<T, Box<dyn Error>>;

/// Adds context to an error.
trait Context<T> {
    fn context(self, what: impl FnOnce() -> String) -> Result<T>;
}

impl<T, E: std::fmt::Display> Context<T> for std::result::Result<T, E> {
    fn context(self, what: impl FnOnce() -> String) -> Result<T> {
        self.map_err(|e| format!("{}: {e}", what()).into())
    }
}

/// Command-line options.
#[derive(Debug, Clone)]
struct Options {
    arm: Option<PathBuf>,
    exo: Option<PathBuf>,
    out: PathBuf,
    stiffness: f64,
    damping: f64,
    perturbation: f64,
}

/// The perturbation impulse: onset [s] and duration [s].
const PERTURBATION_ONSET: f64 = 0.2;
const PERTURBATION_DURATION: f64 = 0.0375;

fn main() {
    if let Err(e) = run() {
        eprintln!("exoskeleton: {e}");
        std::process::exit(1);
    }
}

fn parse_args() -> Result<Option<Options>> {
    let mut o = Options {
        arm: None,
        exo: None,
        out: PathBuf::from("target/exoskeleton"),
        stiffness: 2.0,
        damping: 0.2,
        perturbation: -5.0,
    };
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or_else(|| format!("{a} needs a value"));
        let number = |v: String| -> Result<f64> {
            v.parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| format!("{a} {v:?} is not a finite number").into())
        };
        match a.as_str() {
            "--arm" => o.arm = Some(value()?.into()),
            "--exo" => o.exo = Some(value()?.into()),
            "--out" => o.out = value()?.into(),
            "--stiffness" => o.stiffness = number(value()?)?,
            "--damping" => o.damping = number(value()?)?,
            "--perturbation" => o.perturbation = number(value()?)?,
            "-h" | "--help" => {
                println!(
                    "usage: exoskeleton [--arm Arm26.fmu] [--exo Exoskeleton.fmu] [--out DIR] \
                     [--stiffness N.m/rad] [--damping N.m.s/rad] [--perturbation N.m]"
                );
                return Ok(None);
            }
            other => return Err(format!("unknown argument {other:?} (see --help)").into()),
        }
    }
    if o.stiffness < 0.0 || o.damping < 0.0 {
        return Err("--stiffness and --damping must be >= 0".into());
    }
    Ok(Some(o))
}

/// Arm26.fmu: the given file, or packaged by `arm26-fmu` of the same build.
fn arm_fmu(o: &Options) -> Result<PathBuf> {
    if let Some(p) = &o.arm {
        return Ok(p.clone());
    }
    let exe = std::env::current_exe().context(|| "cannot locate this program".into())?;
    let packager = exe
        .parent()
        .and_then(Path::parent)
        .map(|d| d.join("arm26-fmu"))
        .ok_or("cannot find the build directory of this program")?;
    if !packager.is_file() {
        return Err(format!(
            "{} not found: build it with `cargo build --release --bin arm26-fmu`, or pass --arm Arm26.fmu",
            packager.display()
        )
        .into());
    }
    let out = o.out.join("Arm26.fmu");
    let status = std::process::Command::new(&packager)
        .arg("--out")
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .status()
        .context(|| format!("cannot run {}", packager.display()))?;
    if !status.success() {
        return Err(format!("{} failed ({status})", packager.display()).into());
    }
    Ok(out)
}

/// Exoskeleton.fmu: the given file, or packaged from `libexo_fmu.so` next to this program.
fn exo_fmu(o: &Options) -> Result<PathBuf> {
    if let Some(p) = &o.exo {
        return Ok(p.clone());
    }
    let exe = std::env::current_exe().context(|| "cannot locate this program".into())?;
    let so = exe
        .parent()
        .and_then(Path::parent)
        .map(package::cdylib_in)
        .ok_or("cannot find the build directory of this program")?;
    let out = o.out.join("Exoskeleton.fmu");
    package::package(&so, &out)?;
    Ok(out)
}

/// Value references of the arm.
struct ArmVrs {
    u: [u32; N_MUSCLES],
    l_ce: [u32; N_MUSCLES],
    v_ce: [u32; N_MUSCLES],
    l_opt: [u32; N_MUSCLES],
    angle: u32,
    velocity: u32,
    external_torque: u32,
}

impl ArmVrs {
    fn new(fmu: &Fmu) -> Result<Self> {
        let per_muscle = |suffix: &str| -> Result<[u32; N_MUSCLES]> {
            let mut v = [0; N_MUSCLES];
            for (r, m) in v.iter_mut().zip(MUSCLE_NAMES) {
                *r = fmu
                    .real(&format!("{m}.{suffix}"))
                    .context(|| "Arm26.fmu".into())?;
            }
            Ok(v)
        };
        let one = |name: &str| fmu.real(name).context(|| "Arm26.fmu".into());
        Ok(Self {
            u: per_muscle("u")?,
            l_ce: per_muscle("l_CE")?,
            v_ce: per_muscle("v_CE")?,
            l_opt: per_muscle("l_CE_opt")?,
            angle: one("elbow.angle")?,
            velocity: one("elbow.velocity")?,
            external_torque: one("elbow.external_torque")?,
        })
    }
}

/// The exoskeleton attached to the arm.
struct Exo {
    inst: Instance,
    angle: u32,
    velocity: u32,
    torque: u32,
}

/// One run's settings.
struct Run<'a> {
    name: &'static str,
    perturbation: f64,
    /// The reflex reference λ, λ̇ per communication point (None: open loop only).
    reflex: Option<&'a Reference>,
    /// Exoskeleton (stiffness, damping), or None.
    exo: Option<(f64, f64)>,
}

/// λ, λ̇ of every muscle at every communication point of the unperturbed run.
struct Reference {
    lambda: Vec<[f64; N_MUSCLES]>,
    lambda_dot: Vec<[f64; N_MUSCLES]>,
}

/// What a run produced.
struct Outcome {
    angle: Vec<f64>,
    l_ce: Vec<[f64; N_MUSCLES]>,
    v_ce: Vec<[f64; N_MUSCLES]>,
    csv: String,
    peak_reflex: f64,
    peak_exo_torque: f64,
}

/// The perturbation torque at `t` [N m].
fn perturbation(amplitude: f64, t: f64) -> f64 {
    // communication points are k·DT; compare on the step grid to avoid rounding at the edges
    let k = (t / DT).round();
    let on = (PERTURBATION_ONSET / DT).round();
    let len = (PERTURBATION_DURATION / DT).round();
    if k >= on && k < on + len {
        amplitude
    } else {
        0.0
    }
}

fn simulate(arm_fmu: &Arc<Fmu>, exo_fmu: &Arc<Fmu>, run: &Run) -> Result<Outcome> {
    let ctx = |what: &str| format!("run {}: {what}", run.name);
    let vrs = ArmVrs::new(arm_fmu)?;
    let mut arm = arm_fmu
        .instantiate(&format!("arm-{}", run.name), false, false)
        .context(|| ctx("Arm26"))?;
    arm.setup_experiment(None, 0.0, Some(reference::DURATION))
        .context(|| ctx("Arm26"))?;
    arm.enter_initialization_mode().context(|| ctx("Arm26"))?;
    arm.set_real(&vrs.u, &reference::stimulation(0.0))
        .context(|| ctx("Arm26 initial stimulation"))?;
    arm.exit_initialization_mode().context(|| ctx("Arm26"))?;
    let mut l_opt = [0.0; N_MUSCLES];
    arm.get_real(&vrs.l_opt, &mut l_opt)
        .context(|| ctx("Arm26 l_CE_opt"))?;

    let mut exo = match run.exo {
        None => None,
        Some((k, b)) => {
            let f = exo_fmu;
            let r = |n: &str| f.real(n).context(|| "Exoskeleton.fmu".into());
            let (angle, velocity, torque) = (
                r("arm.angle")?,
                r("arm.velocity")?,
                r("interaction_torque")?,
            );
            let params = [r("stiffness")?, r("damping")?, r("reference_angle")?];
            let mut inst = f
                .instantiate(&format!("exo-{}", run.name), false, false)
                .context(|| ctx("Exoskeleton"))?;
            inst.setup_experiment(None, 0.0, Some(reference::DURATION))
                .context(|| ctx("Exoskeleton"))?;
            inst.enter_initialization_mode()
                .context(|| ctx("Exoskeleton"))?;
            inst.set_real(&params, &[k, b, 90f64.to_radians()])
                .context(|| ctx("Exoskeleton parameters"))?;
            inst.exit_initialization_mode()
                .context(|| ctx("Exoskeleton"))?;
            Some(Exo {
                inst,
                angle,
                velocity,
                torque,
            })
        }
    };
    let mut reflex = match run.reflex {
        Some(_) => Some(
            SpindleReflex::new(
                ReflexGains {
                    kp: 0.3,
                    kd: 0.03,
                    delay: 0.05,
                },
                l_opt,
                DT,
            )
            .context(|| ctx("reflex"))?,
        ),
        None => None,
    };

    let n = (reference::DURATION / DT).round() as usize;
    let mut out = Outcome {
        angle: Vec::with_capacity(n + 1),
        l_ce: Vec::with_capacity(n + 1),
        v_ce: Vec::with_capacity(n + 1),
        csv: String::new(),
        peak_reflex: 0.0,
        peak_exo_torque: 0.0,
    };
    // SI values, each header with its unit in brackets, as `arm26 reproduce`'s runs/*.csv
    out.csv.push_str(
        "time [s],elbow.angle [rad],elbow.velocity [rad/s],perturbation_torque [N.m],exoskeleton.interaction_torque [N.m]",
    );
    for (prefix, unit) in [
        ("u", "1"),
        ("u_closed", "1"),
        ("l_CE", "m"),
        ("v_CE", "m/s"),
    ] {
        for m in MUSCLE_NAMES {
            let _ = write!(out.csv, ",{prefix}.{m} [{unit}]");
        }
    }
    out.csv.push('\n');

    let mut y = [0.0; 2];
    let mut l_ce = [0.0; N_MUSCLES];
    let mut v_ce = [0.0; N_MUSCLES];
    for k in 0..=n {
        let t = k as f64 * DT;
        arm.get_real(&[vrs.angle, vrs.velocity], &mut y)
            .context(|| ctx(&format!("Arm26 outputs at t = {t}")))?;
        arm.get_real(&vrs.l_ce, &mut l_ce)
            .context(|| ctx("Arm26 l_CE"))?;
        arm.get_real(&vrs.v_ce, &mut v_ce)
            .context(|| ctx("Arm26 v_CE"))?;
        let open = reference::stimulation(t);
        let closed = match (&mut reflex, run.reflex) {
            (Some(r), Some(reference)) => {
                let (lambda, lambda_dot) = reference
                    .lambda
                    .get(k)
                    .zip(reference.lambda_dot.get(k))
                    .ok_or("the reflex reference is shorter than the run")?;
                r.push(&l_ce, &v_ce, lambda, lambda_dot);
                r.feedback()
            }
            _ => [0.0; N_MUSCLES],
        };
        let u = reflex::total(&open, &closed);
        let tau_exo = match &mut exo {
            Some(e) => {
                e.inst
                    .set_real(&[e.angle, e.velocity], &y)
                    .context(|| ctx("Exoskeleton inputs"))?;
                let mut tau = [0.0];
                e.inst
                    .get_real(&[e.torque], &mut tau)
                    .context(|| ctx("Exoskeleton interaction_torque"))?;
                tau[0]
            }
            None => 0.0,
        };
        let tau_p = perturbation(run.perturbation, t);

        out.angle.push(y[0]);
        out.l_ce.push(l_ce);
        out.v_ce.push(v_ce);
        out.peak_reflex = closed.iter().fold(out.peak_reflex, |m, c| m.max(c.abs()));
        out.peak_exo_torque = out.peak_exo_torque.max(tau_exo.abs());
        out.csv.push_str(&num(t));
        for v in [y[0], y[1], tau_p, tau_exo]
            .iter()
            .chain(&u)
            .chain(&closed)
            .chain(&l_ce)
            .chain(&v_ce)
        {
            let _ = write!(out.csv, ",{}", num(*v));
        }
        out.csv.push('\n');

        if k == n {
            break;
        }
        arm.set_real(&vrs.u, &u)
            .context(|| ctx("Arm26 stimulation"))?;
        arm.set_real(&[vrs.external_torque], &[tau_exo + tau_p])
            .context(|| ctx("Arm26 external torque"))?;
        arm.do_step(t, DT)
            .context(|| ctx(&format!("Arm26 step at t = {t}")))?;
        if let Some(e) = &mut exo {
            e.inst
                .do_step(t, DT)
                .context(|| ctx(&format!("Exoskeleton step at t = {t}")))?;
        }
    }
    arm.terminate().context(|| ctx("Arm26"))?;
    if let Some(e) = &mut exo {
        e.inst.terminate().context(|| ctx("Exoskeleton"))?;
    }
    Ok(out)
}

fn run() -> Result<()> {
    let Some(o) = parse_args()? else {
        return Ok(());
    };
    std::fs::create_dir_all(&o.out).context(|| format!("cannot create {}", o.out.display()))?;
    let arm_path = arm_fmu(&o)?;
    let exo_path = exo_fmu(&o)?;
    let arm = Fmu::load(&arm_path).context(|| format!("load {}", arm_path.display()))?;
    let exo = Fmu::load(&exo_path).context(|| format!("load {}", exo_path.display()))?;
    println!(
        "Arm26: {} (GUID {})\nExoskeleton: {} (GUID {}), k = {} N m/rad, b = {} N m s/rad, theta_ref = 90 deg",
        arm_path.display(),
        arm.description.guid,
        exo_path.display(),
        exo.description.guid,
        o.stiffness,
        o.damping
    );
    println!(
        "perturbation {} N m for {} ms at {} s; reflex kp = 0.3, kd = 0.03, delay 50 ms; step {} ms\n",
        o.perturbation,
        PERTURBATION_DURATION * 1e3,
        PERTURBATION_ONSET,
        DT * 1e3
    );

    let a = simulate(
        &arm,
        &exo,
        &Run {
            name: "unperturbed",
            perturbation: 0.0,
            reflex: None,
            exo: None,
        },
    )?;
    let reference = Reference {
        lambda: a.l_ce.clone(),
        lambda_dot: a.v_ce.clone(),
    };
    let b = simulate(
        &arm,
        &exo,
        &Run {
            name: "reflex",
            perturbation: o.perturbation,
            reflex: Some(&reference),
            exo: None,
        },
    )?;
    let c = simulate(
        &arm,
        &exo,
        &Run {
            name: "reflex+exo",
            perturbation: o.perturbation,
            reflex: Some(&reference),
            exo: Some((o.stiffness, o.damping)),
        },
    )?;

    println!(
        "{:<12} {:>18} {:>14} {:>20} {:>18}",
        "run",
        "peak |dtheta| [deg]",
        "theta(1 s) [deg]",
        "peak |u_closed| [-]",
        "peak |tau_exo| [N m]"
    );
    for (name, r) in [("unperturbed", &a), ("reflex", &b), ("reflex+exo", &c)] {
        let peak_dev = r
            .angle
            .iter()
            .zip(&a.angle)
            .map(|(x, x0)| (x - x0).abs())
            .fold(0.0, f64::max)
            .to_degrees();
        let last = r
            .angle
            .last()
            .copied()
            .ok_or("a run produced no samples")?
            .to_degrees();
        println!(
            "{name:<12} {peak_dev:>18.3} {last:>14.3} {:>20.4} {:>18.3}",
            r.peak_reflex, r.peak_exo_torque
        );
        let path = o.out.join(format!("{}.csv", name.replace('+', "_")));
        std::fs::write(&path, &r.csv).context(|| format!("cannot write {}", path.display()))?;
    }
    println!("\nCSV files in {}", o.out.display());
    Ok(())
}
