//! Runs the reference flexion (src/reference.rs) on the native plant and writes its main
//! outputs as CSV.
//!
//! `cargo run --release --example reference_flexion -- [--dt SECONDS] [--out FILE]
//!  [--fmpy-input FILE]`
//!
//! - `--dt`: communication step (default 0.01 s); the stimulation is held over each step.
//! - `--out`: the output CSV (default `target/reference_flexion.csv`), full precision.
//! - `--fmpy-input`: also write the stimulation as an fmpy input file (one row per step,
//!   the value held from that time on), so `fmpy simulate` can run the same experiment.

use arm26::model::{Arm26, ArmParams, MUSCLE_NAMES};
use arm26::reference;
use arm26::simulation::Simulation;
use std::fmt::Write as _;

fn main() {
    if let Err(e) = run() {
        eprintln!("reference_flexion: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let mut out = String::from("target/reference_flexion.csv");
    let mut fmpy_input: Option<String> = None;
    let mut dt: f64 = 0.01;
    let mut args = std::env::args().skip(1);
    while let Some(a) = args.next() {
        let mut value = || args.next().ok_or_else(|| format!("{a} needs a value"));
        match a.as_str() {
            "--out" => out = value()?,
            "--fmpy-input" => fmpy_input = Some(value()?),
            "--dt" => {
                let v = value()?;
                dt = v
                    .parse()
                    .map_err(|_| format!("--dt {v:?} is not a number"))?;
                if !(dt > 0.0 && dt <= 0.1 && (1.0 / dt - (1.0 / dt).round()).abs() < 1e-9) {
                    return Err(format!(
                        "--dt {v}: must divide 1 s into whole steps, at most 0.1 s"
                    )
                    .into());
                }
            }
            other => return Err(format!("unknown argument {other:?}").into()),
        }
    }
    let model = Arm26::new(ArmParams::default())?;
    let init = reference::initial_conditions();
    let mut sim = Simulation::new(model, &init)?;
    let mut csv = String::from("time,elbow.angle,elbow.velocity,elbow.muscle_torque");
    for m in MUSCLE_NAMES {
        write!(csv, ",{m}.activation,{m}.F_MTU")?;
    }
    csv.push_str(",Elbow_flexor.ellipse1.contact_force,elbow.constraint_force\n");
    let mut input = String::from("time");
    for m in MUSCLE_NAMES {
        write!(input, ",{m}.u")?;
    }
    input.push('\n');
    let n = (reference::DURATION / dt).round() as usize;
    let start = std::time::Instant::now();
    for k in 0..=n {
        let t = k as f64 * dt;
        if k > 0 {
            sim.step_to(t)?;
        }
        let ev = sim.evaluate();
        write!(
            csv,
            "{t},{:e},{:e},{:e}",
            ev.angle[1], ev.velocity[1], ev.muscle_torque[1]
        )?;
        for m in &ev.muscles {
            write!(csv, ",{:e},{:e}", m.activation, m.forces.f_mtu)?;
        }
        let c = ev.muscles[2].contact_force[0];
        let j = ev.constraint_force[1];
        writeln!(csv, ",{:e},{:e}", c[0].hypot(c[1]), j[0].hypot(j[1]))?;
        let u = reference::stimulation(t);
        write!(input, "{t}")?;
        for (i, v) in u.iter().enumerate() {
            sim.set_stimulation(i, *v)?;
            write!(input, ",{v}")?;
        }
        input.push('\n');
    }
    let wall = start.elapsed();
    std::fs::write(&out, csv).map_err(|e| format!("cannot write {out}: {e}"))?;
    if let Some(p) = &fmpy_input {
        std::fs::write(p, input).map_err(|e| format!("cannot write {p}: {e}"))?;
    }
    println!(
        "reference flexion: elbow {:.2}° → {:.2}° in 1 s with {dt} s steps ({} RHS, {} steps, {:.2} ms wall); wrote {out}",
        reference::INITIAL_ANGLES_DEG[1],
        sim.elbow_angle().to_degrees(),
        sim.stats().rhs,
        sim.stats().steps,
        wall.as_secs_f64() * 1e3
    );
    Ok(())
}
