//! `arm26`: the master. Loads `Arm26.fmu` like any importer and runs the paper's
//! experiments. `arm26 --help` explains each command.

use arm26::master::files::RunDir;
use arm26::master::output::summary;
use arm26::master::paper::control_setting::ControlParams;
use arm26::master::paper::experiments::{self, Report};
use arm26::master::Fmu;
use clap::{Parser, Subcommand};
use std::path::{Path, PathBuf};
use std::sync::Arc;

// the sweep commands (a folder of its own: a file beside this one would be a binary)
#[path = "arm26/sweeps.rs"]
mod sweeps;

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
    /// Control parameter file (JSON; see params/control.json for every field and its
    /// source). Default: the setting built into this program (params/control.json at build
    /// time), so the program runs from any directory.
    #[arg(long)]
    params: Option<PathBuf>,
    /// The FMU to load; by default one is packaged from the library built into this
    /// program (else the libarm26.so beside it).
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
    /// Animates a run: writes an SVG of the arm moving (both segments, the six muscle paths
    /// through their via-ellipses coloured by activation, the external torque as an arrow,
    /// the time) from a run CSV of `reproduce` or `run` (`<out>/runs/NAME.csv`).
    Animate {
        /// The run CSV.
        csv: PathBuf,
        /// The SVG to write; default: beside the CSV, `.svg` for `.csv`. A file that is
        /// not an animation of this program is never replaced.
        #[arg(long)]
        out: Option<PathBuf>,
        /// The title drawn at the top; default: the CSV's file name.
        #[arg(long)]
        title: Option<String>,
    },
    /// Sweeps the unknown assumptions (u_des, u_des,dec / u_des, robot inertia and damping,
    /// start angle, duration) in parallel under the paper's structure of the open loop,
    /// refines around the best, and scores each setting by the paper's findings; writes <out>/explore.csv, explore.md, explore_heatmap.png/.svg and
    /// explore_best.json; --write puts the best setting into the parameter file.
    Explore {
        #[command(flatten)]
        common: Common,
        /// Replace the parameter file (--params) with the best setting.
        #[arg(long)]
        write: bool,
        /// A 16-setting grid instead of the full 576 (a quick look, or a test).
        #[arg(long)]
        quick: bool,
        /// Replace axes of the grid: "u_des=0.1,0.2 duration=0.5" (axes: u_des dec_ratio
        /// robot_inertia robot_damping start_deg duration; dec_ratio = u_des,dec / u_des in
        /// (0, 1)).
        #[arg(long)]
        levels: Option<String>,
        /// Simulations of each open-loop Bayesian optimisation.
        #[arg(long, default_value_t = 30)]
        bayes_evals: usize,
        /// Best grid settings to refine around.
        #[arg(long, default_value_t = 3)]
        refine: usize,
        /// Communication step of the open-loop fits' simulations [s] (the 45 runs that
        /// score a setting keep the parameter file's dt).
        #[arg(long, default_value_t = 0.01)]
        fit_dt: f64,
        /// Write the sweep's plan (one setting a line, stable ids) to FILE and stop; run its
        /// shards with `arm26 evaluate`, then `arm26 explore --merge`. With --levels up to
        /// 100 000 settings.
        #[arg(long, value_name = "FILE", conflicts_with_all = ["merge", "write"])]
        plan: Option<PathBuf>,
        /// Merge the shard outputs in these folders (written by `arm26 evaluate`) into the
        /// report of <out>; the grid and options come from the shards' plan. Grid shards
        /// alone: the grid's report and <out>/explore_refine_plan.jsonl, the refinement's
        /// plan; grid and refinement shards together: the final report.
        #[arg(long, value_name = "DIR", num_args = 1.., conflicts_with_all = ["quick", "levels", "bayes_evals", "refine", "fit_dt"])]
        merge: Vec<PathBuf>,
    },
    /// Runs one shard of a plan (`explore --plan`, `sensitivity --plan`): the settings at
    /// positions p with p mod N = K − 1, in parallel; writes their rows to
    /// <out>/<kind>-<plan hash>-<K>-of-<N>.jsonl (atomically). A shard run again after a
    /// kill skips the settings it finished; a finished shard is not run again.
    Evaluate {
        /// The plan file.
        #[arg(long, value_name = "FILE")]
        plan: PathBuf,
        /// Which shard: K/N, 1 ≤ K ≤ N (SLURM: --shard $SLURM_ARRAY_TASK_ID/N with
        /// --array=1-N).
        #[arg(long, value_name = "K/N")]
        shard: String,
        /// The folder of the shard outputs (shared by all shards of a plan).
        #[arg(long, value_name = "DIR")]
        out: PathBuf,
        /// Control parameter file; must be the one the plan was made with (its hash is in
        /// the plan). Default: the built-in setting.
        #[arg(long)]
        params: Option<PathBuf>,
        /// The FMU to load (default: packaged from the library built into this program).
        #[arg(long)]
        fmu: Option<PathBuf>,
        /// Also write every run's trace (CSV) to <out>/traces/<kind>-<hash>/<id>/ (large:
        /// about 60 MB per explore setting).
        #[arg(long)]
        traces: bool,
    },
    /// One-at-a-time relative sensitivities of the criteria (early velocity, dysmetria,
    /// velocity quotient) to each control parameter at ±1 % and ±10 %, in parallel; writes
    /// <out>/sensitivity.md and sensitivity.png/.svg. With --sobol: Sobol indices (first
    /// order and total, with bootstrap intervals) over the control parameters and the
    /// unknown assumptions from Saltelli sampling; writes sobol.md, sobol.csv and
    /// sobol.png/.svg.
    Sensitivity {
        #[command(flatten)]
        common: Common,
        /// The global analysis: Sobol indices from Saltelli sampling.
        #[arg(long)]
        sobol: bool,
        /// With --sobol: 40 base rows (520 evaluations, about a minute on two cores).
        #[arg(long, requires = "sobol", conflicts_with = "samples")]
        quick: bool,
        /// With --sobol: base rows N (N · 13 evaluations of 5 simulations; default 512).
        #[arg(long, requires = "sobol")]
        samples: Option<usize>,
        /// Write the analysis's plan to FILE and stop (see `arm26 evaluate`).
        #[arg(long, value_name = "FILE", conflicts_with = "merge")]
        plan: Option<PathBuf>,
        /// Merge the shard outputs in these folders into the report of <out>.
        #[arg(long, value_name = "DIR", num_args = 1.., conflicts_with_all = ["sobol", "quick", "samples"])]
        merge: Vec<PathBuf>,
    },
    /// Calibrates the control parameters (paper §2.2.2–2.2.3): equilibria, u_acc and t1 by
    /// Bayesian optimisation, and — with --targets — k_p, k_d, u_des,dec by pattern search
    /// on eq. 5. Writes <out>/calibration.md and <out>/control.json; --write also replaces
    /// the parameter file.
    Calibrate {
        #[command(flatten)]
        common: Common,
        /// Replace the parameter file (--params) with the calibrated parameters.
        #[arg(long)]
        write: bool,
        /// Simulations of each open-loop Bayesian optimisation.
        #[arg(long, default_value_t = 45)]
        bayes_evals: usize,
        /// Cost evaluations of the reflex-gain pattern search at most.
        #[arg(long, default_value_t = 400)]
        pattern_evals: usize,
    },
}

fn main() {
    let cli = Cli::parse();
    if let Err(e) = arm26::master::files::on_signals_clean_up() {
        eprintln!("arm26: {e}");
        std::process::exit(1);
    }
    let result = match cli.command {
        Command::List => {
            for (name, what) in experiments::catalogue() {
                println!("{name:<10} {what}");
            }
            Ok(())
        }
        Command::Animate { csv, out, title } => {
            arm26::master::output::animation::write_file(&csv, out.as_deref(), title.as_deref())
                .map(|p| println!("wrote {}", p.display()))
        }
        Command::Reproduce { common } => run_experiments("all", &common),
        Command::Run { experiment, common } => run_experiments(&experiment, &common),
        Command::Explore {
            common,
            write,
            quick,
            levels,
            bayes_evals,
            refine,
            fit_dt,
            plan,
            merge,
        } => {
            if merge.is_empty() {
                sweeps::explore(
                    &common,
                    write,
                    quick,
                    levels.as_deref(),
                    (bayes_evals, fit_dt),
                    refine,
                    plan.as_deref(),
                )
            } else {
                sweeps::explore_merge(&common, write, &merge)
            }
        }
        Command::Evaluate {
            plan,
            shard,
            out,
            params,
            fmu,
            traces,
        } => sweeps::evaluate(
            &plan,
            &shard,
            &out,
            params.as_deref(),
            fmu.as_deref(),
            traces,
        ),
        Command::Sensitivity {
            common,
            sobol,
            quick,
            samples,
            plan,
            merge,
        } => {
            use arm26::master::calibration::global;
            if !merge.is_empty() {
                sweeps::sensitivity_merge(&common, &merge)
            } else if sobol {
                let default = if quick {
                    global::QUICK_SAMPLES
                } else {
                    global::SAMPLES
                };
                sweeps::sensitivity_sobol(&common, samples.unwrap_or(default), plan.as_deref())
            } else {
                sweeps::sensitivity(&common, plan.as_deref())
            }
        }
        Command::Calibrate {
            common,
            write,
            bayes_evals,
            pattern_evals,
        } => calibrate(&common, write, bayes_evals, pattern_evals),
    };
    if let Err(e) = result {
        eprintln!("arm26: {e}");
        std::process::exit(1);
    }
}

/// Takes the output folder for this run (see [`RunDir`]): refused when it holds files of
/// the user's, when another run writes into it, or when the parameter file lies inside it
/// (a run replaces the whole folder).
fn begin_run(common: &Common) -> Result<RunDir, String> {
    let inside = |p: &Path, dir: &Path| {
        let abs = |x: &Path| std::fs::canonicalize(x).unwrap_or_else(|_| x.to_path_buf());
        abs(p).starts_with(abs(dir))
    };
    if let Some(params) = common.params.as_deref().filter(|_| common.out.exists()) {
        if inside(params, &common.out) {
            return Err(format!(
                "--out {}: the parameter file {} lies inside it, and a run replaces the whole folder; choose another --out",
                common.out.display(),
                params.display()
            ));
        }
    }
    RunDir::begin(&common.out)
}

/// The control setting and the FMU; without --fmu one is packaged into `dir` from the
/// library built with this program.
fn load(common: &Common, dir: &Path) -> Result<(Arc<Fmu>, ControlParams), String> {
    let params = match &common.params {
        Some(p) => ControlParams::load(p)?,
        None => ControlParams::builtin()?,
    };
    let fmu_path = match &common.fmu {
        Some(p) => p.clone(),
        None => {
            let exe =
                std::env::current_exe().map_err(|e| format!("cannot locate this program: {e}"))?;
            let out = dir.join("Arm26.fmu");
            use arm26::master::fmu::package;
            package::write_fmu_bytes(&package::default_library(&exe)?, &out)?;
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
        .map(arm26::master::paper::targets::Targets::load)
        .transpose()?;
    let run = begin_run(common)?;
    let (fmu, params) = load(common, run.path())?;
    let bar = indicatif::ProgressBar::new_spinner();
    bar.set_style(
        indicatif::ProgressStyle::with_template("{spinner} {elapsed:>4} {pos:>3} runs  {msg}")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_spinner()),
    );
    let mut progress = |name: &str| {
        bar.inc(1);
        bar.set_message(name.to_owned());
    };
    let rep: Report = experiments::reproduce_with_geometry(&fmu, &params, which, &mut progress)
        .map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    let control = match &common.params {
        Some(p) => p.display().to_string(),
        None => "built in (params/control.json at build time)".to_owned(),
    };
    let provenance = summary::Provenance::now(&control, &params, &fmu.description.guid);
    summary::write(&rep, run.path(), &provenance)?;
    let stems = write_figures(&rep, run.path())?;
    let animations =
        arm26::master::output::paper_figures::write_animations(&rep, &run.path().join("figures"))?;
    arm26::master::output::report_html::write(run.path(), &rep, &provenance, &stems, &animations)?;
    let mut table = None;
    if let Some(t) = &targets {
        let text = summary::table1(&rep, t);
        let path = run.path().join("table1.md");
        std::fs::write(&path, &text)
            .map_err(|e| format!("cannot write {}: {e}", path.display()))?;
        table = Some(text);
    }
    let out = run.commit()?;
    print!("{}", summary::summary_terminal(&rep));
    if let Some(t) = table {
        print!("\n{t}");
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
        out.join("summary.md").display()
    );
    Ok(())
}

/// Writes the paper's figures into `dir/figures`; returns their file stems.
fn write_figures(rep: &Report, dir: &Path) -> Result<Vec<String>, String> {
    arm26::master::output::paper_figures::write_all(rep, &dir.join("figures"))
        .map_err(|e| e.to_string())
}

fn calibrate(
    common: &Common,
    write: bool,
    bayes_evals: usize,
    pattern_evals: usize,
) -> Result<(), String> {
    use arm26::master::calibration::{calibrate, open_loop_fit};
    use arm26::master::output::calibration_report;
    check_write(common, write)?;
    check_count("--bayes-evals", bayes_evals, 10, MAX_BAYES_EVALS)?;
    check_count("--pattern-evals", pattern_evals, 1, 100_000)?;
    let targets = common
        .targets
        .as_deref()
        .map(arm26::master::paper::targets::Targets::load)
        .transpose()?;
    let start = std::time::Instant::now();
    let run = begin_run(common)?;
    let (fmu, params) = load(common, run.path())?;
    let budget = open_loop_fit::FitBudget {
        bayes: bayes_evals,
        ..open_loop_fit::FitBudget::default()
    };
    let mut search = calibrate::ReflexSearch::default();
    search.pattern.max_evals = pattern_evals;
    let mut progress = |s: &str| eprintln!("arm26 calibrate: {s}");
    let c = calibrate::calibrate(
        &fmu,
        &params,
        targets.as_ref(),
        &budget,
        &search,
        &mut progress,
    )
    .map_err(|e| e.to_string())?;
    let md = calibration_report::markdown(&c, start.elapsed().as_secs_f64());
    let text = serde_json::to_string_pretty(&c.params).map_err(|e| e.to_string())? + "\n";
    for (path, body) in [
        (run.path().join("calibration.md"), &md),
        (run.path().join("control.json"), &text),
    ] {
        std::fs::write(&path, body).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    let out = run.commit()?;
    print!("{md}");
    println!("wrote {}", out.display());
    if write {
        write_parameter_file(common, &text)?;
    }
    Ok(())
}

/// Most simulations of one open-loop Bayesian optimisation (`--bayes-evals`): its Gaussian
/// process costs O(n³) per step, and 1000 is already twenty times the default.
const MAX_BAYES_EVALS: usize = 1000;

/// Refuses a count option outside [lo, hi], naming it.
fn check_count(flag: &str, n: usize, lo: usize, hi: usize) -> Result<(), String> {
    if (lo..=hi).contains(&n) {
        Ok(())
    } else {
        Err(format!("{flag} {n}: must be in [{lo}, {hi}]"))
    }
}

/// `--write` needs a parameter file to replace: checked before any work.
fn check_write(common: &Common, write: bool) -> Result<(), String> {
    if write && common.params.is_none() {
        return Err(
            "--write replaces the file given with --params; give --params FILE (without it the built-in setting is used and the results go to --out only)"
                .into(),
        );
    }
    Ok(())
}

/// Replaces the parameter file (`--write`): atomically and durably, so a full disk or a
/// kill leaves the old file intact.
fn write_parameter_file(common: &Common, text: &str) -> Result<(), String> {
    let Some(path) = &common.params else {
        return Err(
            "--write replaces the file given with --params; without --params the built-in setting was used (the results are in --out)"
                .into(),
        );
    };
    arm26::master::files::write_atomic(path, text.as_bytes(), true)?;
    println!("wrote {}", path.display());
    Ok(())
}
