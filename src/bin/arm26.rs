//! `arm26`: the master. Loads `Arm26.fmu` like any importer and runs the paper's
//! experiments. `arm26 --help` explains each command.

use arm26::master::experiments::{self, Report};
use arm26::master::params::ControlParams;
use arm26::master::{report, Fmu};
use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::sync::Arc;

#[derive(Parser)]
#[command(
    name = "arm26",
    version,
    about = "Runs the experiments of Stollenmaier, Ilg & Haeufle (2020) through Arm26.fmu"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Args)]
struct Common {
    /// Control parameter file (JSON; see params/control.json for every field and its source).
    #[arg(long, default_value = "params/control.json")]
    params: PathBuf,
    /// The FMU to load; by default one is packaged from the library built with this program.
    #[arg(long)]
    fmu: Option<PathBuf>,
    /// Output directory for CSVs, the summary and the figures.
    #[arg(long, default_value = "target/arm26")]
    out: PathBuf,
    /// Experimental targets (CSV: case,dv0_mean,dv0_sd,dd_mean,dd_sd,provenance) for the
    /// paper's eq. 5 and Table 1; without them Table 1 is not computed.
    #[arg(long)]
    targets: Option<PathBuf>,
}

#[derive(Subcommand)]
enum Command {
    /// Runs every experiment of the paper and writes CSVs, summary.md and figures.
    Reproduce {
        #[command(flatten)]
        common: Common,
    },
    /// Runs one group of experiments (see `arm26 list`).
    Run {
        /// reference, static, dynamic or all.
        experiment: String,
        #[command(flatten)]
        common: Common,
    },
    /// Lists the experiments.
    List,
    /// Fits u_acc and t1 of each movement to the minimum-jerk plan (interim, until the
    /// Bayesian optimisation of the calibration lands) and prints them; --write stores
    /// them in the parameter file.
    TuneOpenLoop {
        #[command(flatten)]
        common: Common,
        /// Write the fitted values into the parameter file.
        #[arg(long)]
        write: bool,
    },
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::List => {
            for (name, what) in experiments::catalogue() {
                println!("{name:<10} {what}");
            }
            Ok(())
        }
        Command::Reproduce { common } => run_experiments("all", &common),
        Command::Run { experiment, common } => run_experiments(&experiment, &common),
        Command::TuneOpenLoop { common, write } => tune(&common, write),
    };
    if let Err(e) = result {
        eprintln!("arm26: {e}");
        std::process::exit(1);
    }
}

fn load(common: &Common) -> Result<(Arc<Fmu>, ControlParams), String> {
    let params = ControlParams::load(&common.params)?;
    let fmu_path = match &common.fmu {
        Some(p) => p.clone(),
        None => {
            let exe =
                std::env::current_exe().map_err(|e| format!("cannot locate this program: {e}"))?;
            let out = common.out.join("Arm26.fmu");
            arm26::fmi2::package::write_fmu(&arm26::fmi2::package::find_library(&exe), &out)?;
            out
        }
    };
    let fmu = Fmu::load(&fmu_path).map_err(|e| format!("{}: {e}", fmu_path.display()))?;
    Ok((fmu, params))
}

fn run_experiments(which: &str, common: &Common) -> Result<(), String> {
    if !experiments::catalogue().iter().any(|(n, _)| *n == which) {
        return Err(format!(
            "unknown experiment {which:?}; `arm26 list` shows them"
        ));
    }
    let start = std::time::Instant::now();
    let targets = common
        .targets
        .as_deref()
        .map(arm26::master::targets::Targets::load)
        .transpose()?;
    let (fmu, params) = load(common)?;
    let bar = indicatif::ProgressBar::new_spinner();
    bar.set_style(
        indicatif::ProgressStyle::with_template("{spinner} {elapsed:>4} {pos:>3} runs  {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    let mut progress = |name: &str| {
        bar.inc(1);
        bar.set_message(name.to_owned());
    };
    let rep: Report =
        experiments::reproduce(&fmu, &params, which, &mut progress).map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    report::write(&rep, &common.out)?;
    write_figures(&rep, &common.out)?;
    print!("{}", report::summary_terminal(&rep));
    if let Some(t) = &targets {
        let table = report::table1(&rep, t);
        let path = common.out.join("table1.md");
        std::fs::write(&path, &table)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        print!("\n{table}");
    }
    let simulated: f64 = rep
        .runs
        .iter()
        .map(|r| r.trace.time.last().copied().unwrap_or(0.0))
        .sum();
    let wall = start.elapsed().as_secs_f64();
    println!(
        "\n{} runs, {simulated:.1} s simulated in {wall:.2} s wall ({:.0} simulated s per s); wrote {}",
        rep.runs.len(),
        simulated / wall,
        Path::new(&common.out).join("summary.md").display()
    );
    Ok(())
}

fn write_figures(rep: &Report, dir: &Path) -> Result<(), String> {
    arm26::master::paper_figures::write_all(rep, &dir.join("figures"))
        .map(|_| ())
        .map_err(|e| e.to_string())
}

fn tune(common: &Common, write: bool) -> Result<(), String> {
    let (fmu, mut params) = load(common)?;
    let p0 = params.clone();
    for (name, m) in [
        ("flexion", &mut params.flexion),
        ("flexion_dynamic", &mut params.flexion_dynamic),
        ("extension_dynamic", &mut params.extension_dynamic),
    ] {
        let (u_acc, t1, rms, n) =
            experiments::fit_open_loop(&fmu, &p0, m).map_err(|e| format!("{name}: {e}"))?;
        println!(
            "{name:<18} u_acc {u_acc:.5}  t1 {t1:.5} s  RMS {:.3}°  ({n} simulations)",
            rms.to_degrees()
        );
        m.u_acc = u_acc;
        m.t1 = t1;
    }
    if write {
        let text = serde_json::to_string_pretty(&params).map_err(|e| e.to_string())?;
        std::fs::write(&common.params, text + "\n")
            .map_err(|e| format!("cannot write {}: {e}", common.params.display()))?;
        println!("wrote {}", common.params.display());
    }
    Ok(())
}
