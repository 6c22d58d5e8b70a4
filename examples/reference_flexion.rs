//! Runs the reference flexion on the native plant and writes a CSV of the main outputs
//! every 10 ms to `target/reference_flexion.csv` (or the path given as first argument).
//!
//! `cargo run --release --example reference_flexion [OUT.csv]`

use arm26::model::{Arm26, ArmParams, MUSCLE_NAMES};
use arm26::reference;
use arm26::simulation::{InitialConditions, Simulation};
use std::fmt::Write as _;

fn main() {
    if let Err(e) = run() {
        eprintln!("reference_flexion: {e}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "target/reference_flexion.csv".into());
    let model = Arm26::new(ArmParams::default())?;
    let init = InitialConditions {
        angles: reference::initial_angles(),
        velocities: [0.0; 2],
        stimulation: reference::PHASES[0],
    };
    let mut sim = Simulation::new(model, &init)?;
    let mut csv = String::from("time,elbow_angle_deg,elbow_velocity_deg_s,elbow_muscle_torque");
    for m in MUSCLE_NAMES {
        write!(csv, ",{m}.activation,{m}.F_MTU")?;
    }
    csv.push_str(",elbow_flexor_contact_1,elbow_constraint\n");
    let dt = 0.01;
    let start = std::time::Instant::now();
    for k in 0..=100 {
        let t = k as f64 * dt;
        if k > 0 {
            sim.step_to(t)?;
        }
        let ev = sim.evaluate();
        write!(
            csv,
            "{t:.2},{:.6},{:.6},{:.6}",
            ev.angle[1].to_degrees(),
            ev.velocity[1].to_degrees(),
            ev.muscle_torque[1]
        )?;
        for m in &ev.muscles {
            write!(csv, ",{:.6},{:.6}", m.activation, m.forces.f_mtu)?;
        }
        let c = ev.muscles[2].contact_force[0];
        let j = ev.constraint_force[1];
        writeln!(csv, ",{:.6},{:.6}", c[0].hypot(c[1]), j[0].hypot(j[1]))?;
        for (i, u) in reference::stimulation(t).iter().enumerate() {
            sim.set_stimulation(i, *u)?;
        }
    }
    let wall = start.elapsed();
    std::fs::write(&out, csv).map_err(|e| format!("cannot write {out}: {e}"))?;
    let ev = sim.evaluate();
    println!(
        "reference flexion: elbow {:.2}° → {:.2}° in 1 s ({} RHS, {} steps, {:.2} ms wall); wrote {out}",
        reference::INITIAL_ANGLES_DEG[1],
        ev.angle[1].to_degrees(),
        sim.stats().rhs,
        sim.stats().steps,
        wall.as_secs_f64() * 1e3
    );
    Ok(())
}
