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
                explore(
                    &common,
                    write,
                    quick,
                    levels.as_deref(),
                    (bayes_evals, fit_dt),
                    refine,
                    plan.as_deref(),
                )
            } else {
                explore_merge(&common, write, &merge)
            }
        }
        Command::Evaluate {
            plan,
            shard,
            out,
            params,
            fmu,
            traces,
        } => evaluate(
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
                sensitivity_merge(&common, &merge)
            } else if sobol {
                let default = if quick {
                    global::QUICK_SAMPLES
                } else {
                    global::SAMPLES
                };
                sensitivity_sobol(&common, samples.unwrap_or(default), plan.as_deref())
            } else {
                sensitivity(&common, plan.as_deref())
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

/// The grid of `explore`'s options (`max`: the most settings `--levels` may give).
fn explore_grid(
    quick: bool,
    levels: Option<&str>,
    max: usize,
) -> Result<arm26::master::calibration::explore::Grid, String> {
    use arm26::master::calibration::explore::Grid;
    Ok(if let Some(l) = levels {
        Grid::with_levels_max(l, max)?
    } else if quick {
        Grid::quick()
    } else {
        Grid::standard()
    })
}

#[allow(clippy::too_many_arguments)]
fn explore(
    common: &Common,
    write: bool,
    quick: bool,
    levels: Option<&str>,
    (bayes_evals, fit_dt): (usize, f64),
    refine: usize,
    plan: Option<&Path>,
) -> Result<(), String> {
    use arm26::master::calibration::{explore, open_loop_fit, sweep};
    check_write(common, write)?;
    check_count("--bayes-evals", bayes_evals, 10, MAX_BAYES_EVALS)?;
    check_count("--refine", refine, 0, 100)?;
    if !(fit_dt.is_finite() && (1e-4..=0.1).contains(&fit_dt)) {
        return Err(format!("--fit-dt {fit_dt:e}: must be in [1e-4, 0.1] s"));
    }
    let start = std::time::Instant::now();
    let max = if plan.is_some() {
        explore::MAX_PLAN_SETTINGS
    } else {
        explore::MAX_SETTINGS
    };
    let grid = explore_grid(quick, levels, max)?;
    let budget = open_loop_fit::FitBudget {
        bayes: bayes_evals,
        polish: 10,
        grid: Some(fit_dt),
        ..open_loop_fit::FitBudget::default()
    };
    if let Some(file) = plan {
        let params = load_params(common.params.as_deref())?;
        let options = explore::SweepOptions::new(&grid, &budget, refine);
        let p = explore::grid_plan(&options, &sweep::hash_of(&params)?)?;
        p.write(file)?;
        println!(
            "wrote {}: {} settings (plan {}); run its shards with `arm26 evaluate --plan {} --shard K/N --out DIR`, then `arm26 explore --merge DIR`",
            file.display(),
            p.items.len(),
            p.header.hash,
            file.display()
        );
        return Ok(());
    }
    let run = begin_run(common)?;
    let (fmu, params) = load(common, run.path())?;
    let bar = indicatif::ProgressBar::new(grid.len() as u64);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{elapsed:>4} [{bar:30}] {pos}/{len} settings")
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
    );
    // without a terminal (a log file, CI) the bar is hidden: a line every tenth instead
    let hidden = bar.is_hidden();
    let progress = |done: usize, total: usize| {
        bar.set_length(total as u64);
        bar.set_position(done as u64);
        if hidden && (done % (total / 10).max(1) == 0 || done == total) {
            eprintln!(
                "arm26 explore: {done}/{total} settings, {:.0} s",
                start.elapsed().as_secs_f64()
            );
        }
    };
    let x = explore::explore(&fmu, &params, &grid, &budget, refine, &progress)
        .map_err(|e| e.to_string())?;
    bar.finish_and_clear();
    let timing = sweep::Timing::Wall(start.elapsed().as_secs_f64());
    finish_explore(common, write, run, &x, &params, bayes_evals, &timing, None)
}

/// Writes `explore`'s report (and, for a merge of the grid alone, the refinement's plan)
/// into the run folder and commits it: the one-process run and the merge alike.
#[allow(clippy::too_many_arguments)]
fn finish_explore(
    common: &Common,
    write: bool,
    run: RunDir,
    x: &arm26::master::calibration::explore::Exploration,
    params: &ControlParams,
    bayes_evals: usize,
    timing: &arm26::master::calibration::sweep::Timing,
    pending: Option<&arm26::master::calibration::explore::ExplorePlan>,
) -> Result<(), String> {
    use arm26::master::output::explore_report;
    let md = explore_report::write(x, run.path(), timing)?;
    let Some(text) = explore_report::best_json(x, params, bayes_evals)? else {
        return Err(
            "explore: no setting ran with the paper's structure of the open loop (see explore.csv)"
                .into(),
        );
    };
    let path = run.path().join("explore_best.json");
    std::fs::write(&path, &text).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    if let Some(p) = pending {
        p.write(&run.path().join(REFINE_PLAN))?;
    }
    let out = run.commit()?;
    print!("{md}");
    println!("wrote {}", out.display());
    if let Some(p) = pending {
        println!(
            "the grid's report; the refinement is pending: {} settings in {} (plan {}). Run its shards with `arm26 evaluate --plan {} --shard K/N --out DIR2` (DIR2 outside {}), then `arm26 explore --merge <grid shards' DIR> DIR2`",
            p.items.len(),
            out.join(REFINE_PLAN).display(),
            p.header.hash,
            out.join(REFINE_PLAN).display(),
            out.display()
        );
        return Ok(());
    }
    if write {
        write_parameter_file(common, &text)?;
    }
    Ok(())
}

/// The refinement's plan, written by a merge of the grid's shards.
const REFINE_PLAN: &str = "explore_refine_plan.jsonl";

/// The control setting of --params, or the built-in one.
fn load_params(path: Option<&Path>) -> Result<ControlParams, String> {
    match path {
        Some(p) => ControlParams::load(p),
        None => ControlParams::builtin(),
    }
}

/// Refuses a plan made with another control setting than `params`.
fn check_control(
    what: &str,
    plan_hash: &str,
    params: &ControlParams,
    given: Option<&Path>,
) -> Result<(), String> {
    let ours = arm26::master::calibration::sweep::hash_of(params)?;
    if ours != plan_hash {
        let which = given.map_or("the built-in setting".to_owned(), |p| {
            format!("--params {}", p.display())
        });
        return Err(format!(
            "{what} was made with the control setting of hash {plan_hash}, but {which} has hash {ours}; give the --params the plan was made with"
        ));
    }
    Ok(())
}

/// Refuses a merge whose shard folders lie inside --out (a merge replaces --out whole).
fn check_merge_dirs(common: &Common, dirs: &[PathBuf]) -> Result<(), String> {
    let abs = |x: &Path| std::fs::canonicalize(x).unwrap_or_else(|_| x.to_path_buf());
    let out = abs(&common.out);
    for d in dirs {
        if !d.is_dir() {
            return Err(format!("--merge {}: not a folder", d.display()));
        }
        if abs(d).starts_with(&out) {
            return Err(format!(
                "--merge {}: lies inside --out {}, which the merge replaces whole; choose another --out",
                d.display(),
                common.out.display()
            ));
        }
    }
    Ok(())
}

/// Reads shard outputs of one plan (`found`, all of `plan_hash`).
fn read_shards<O, R>(
    found: &[&arm26::master::calibration::sweep::Found],
) -> Result<Vec<arm26::master::calibration::sweep::ShardFile<O, R>>, String>
where
    O: serde::de::DeserializeOwned,
    R: arm26::master::calibration::sweep::Row,
{
    found
        .iter()
        .map(|f| arm26::master::calibration::sweep::read_shard_file(&f.path))
        .collect()
}

/// The one hash of `found` (every shard of one kind); an error names two that differ.
fn one_plan(
    found: &[&arm26::master::calibration::sweep::Found],
    what: &str,
) -> Result<Option<String>, String> {
    let Some(first) = found.first() else {
        return Ok(None);
    };
    if let Some(other) = found.iter().find(|f| f.hash != first.hash) {
        return Err(format!(
            "shards of two different {what} plans: {} ({}) and {} ({}); merge the shards of one plan",
            first.hash,
            first.path.display(),
            other.hash,
            other.path.display()
        ));
    }
    Ok(Some(first.hash.clone()))
}

/// The shards' FMU GUID and summed wall time; refuses shards of different FMUs.
fn shard_facts<'a, O: 'a, R: 'a>(
    files: impl IntoIterator<Item = &'a arm26::master::calibration::sweep::ShardFile<O, R>> + Clone,
) -> Result<(String, arm26::master::calibration::sweep::Timing), String> {
    use arm26::master::calibration::sweep;
    let guid = sweep::common_guid(
        files
            .clone()
            .into_iter()
            .map(|f| (f.path.as_path(), f.header.fmu_guid.as_str())),
    )?;
    let (mut wall, mut shards) = (0.0, 0);
    for f in files {
        wall += f.end.wall_seconds;
        shards += 1;
    }
    Ok((guid, sweep::Timing::Shards { wall, shards }))
}

fn explore_merge(common: &Common, write: bool, dirs: &[PathBuf]) -> Result<(), String> {
    use arm26::master::calibration::explore::{
        self, OutcomeRow, SweepOptions, GRID_KIND, REFINE_KIND,
    };
    use arm26::master::calibration::sweep;
    check_write(common, write)?;
    check_merge_dirs(common, dirs)?;
    let params = load_params(common.params.as_deref())?;
    let found = sweep::find_shards(dirs)?;
    if let Some(f) = found
        .iter()
        .find(|f| f.kind != GRID_KIND && f.kind != REFINE_KIND)
    {
        return Err(format!(
            "shard {}: of a {} plan, not of explore; `arm26 sensitivity --merge` merges it",
            f.path.display(),
            f.kind
        ));
    }
    let grid_found: Vec<&sweep::Found> = found.iter().filter(|f| f.kind == GRID_KIND).collect();
    let refine_found: Vec<&sweep::Found> = found.iter().filter(|f| f.kind == REFINE_KIND).collect();
    one_plan(&grid_found, "explore grid")?.ok_or_else(|| {
        format!(
            "--merge: no shard of an explore grid in {} (only refinement shards); give the grid's shard folder too",
            dirs.iter().map(|d| d.display().to_string()).collect::<Vec<_>>().join(", ")
        )
    })?;
    one_plan(&refine_found, "explore refinement")?;
    let grid_files: Vec<sweep::ShardFile<SweepOptions, OutcomeRow>> = read_shards(&grid_found)?;
    let refine_files: Vec<sweep::ShardFile<SweepOptions, OutcomeRow>> = read_shards(&refine_found)?;
    let header = grid_files[0].header.plan.clone();
    check_control(
        &format!("the grid plan {} of the shards", header.hash),
        &header.control_hash,
        &params,
        common.params.as_deref(),
    )?;
    let plan = explore::grid_plan(&header.options, &header.control_hash)?;
    if plan.header != header {
        return Err(format!(
            "the shards' grid plan {} is not the plan its options make ({}): made by another version of arm26",
            header.hash, plan.header.hash
        ));
    }
    let (guid, timing) = shard_facts(grid_files.iter().chain(refine_files.iter()))?;
    let grid_rows = sweep::rows_of_plan(
        &plan,
        grid_files,
        "arm26 evaluate --plan <the grid's plan> --out DIR",
    )?;
    let on_grid = explore::outcomes_of(&plan, &grid_rows)?;
    let refinement = explore::refinement_plan(&plan, &on_grid)?;
    if let Some(f) = refine_files.first() {
        let h = &f.header.plan;
        if h.parent.as_deref() != Some(plan.header.hash.as_str()) {
            return Err(format!(
                "shard {}: a refinement of plan {}, but the grid shards are of plan {}",
                f.path.display(),
                h.parent.as_deref().unwrap_or("(none)"),
                plan.header.hash
            ));
        }
        if *h != refinement.header {
            return Err(format!(
                "shard {}: of refinement plan {}, but the grid's outcomes give refinement plan {}",
                f.path.display(),
                h.hash,
                refinement.header.hash
            ));
        }
    }
    let pending = !refinement.items.is_empty() && refine_files.is_empty();
    let refined = if refinement.items.is_empty() {
        if let Some(f) = refine_files.first() {
            return Err(format!(
                "shard {}: the grid's outcomes give no refinement",
                f.path.display()
            ));
        }
        Vec::new()
    } else if pending {
        Vec::new()
    } else {
        let rows = sweep::rows_of_plan(
            &refinement,
            refine_files,
            &format!("arm26 evaluate --plan {REFINE_PLAN} --out DIR2"),
        )?;
        explore::outcomes_of(&refinement, &rows)?
    };
    if write && pending {
        return Err(
            "--write: the refinement is pending; merge it too before writing the best setting"
                .into(),
        );
    }
    let x = explore::assemble(&plan.header.options.grid(), on_grid, refined);
    let run = begin_run(common)?;
    eprintln!("arm26 explore --merge: shards of FMU {guid}");
    finish_explore(
        common,
        write,
        run,
        &x,
        &params,
        plan.header.options.bayes_evals,
        &timing,
        pending.then_some(&refinement),
    )
}

/// Loads the FMU of `--fmu`, or packages one into a temporary folder (kept alive by the
/// returned guard).
fn load_fmu_only(fmu: Option<&Path>) -> Result<(Arc<Fmu>, Option<tempfile::TempDir>), String> {
    let (path, guard) = match fmu {
        Some(p) => (p.to_path_buf(), None),
        None => {
            let exe =
                std::env::current_exe().map_err(|e| format!("cannot locate this program: {e}"))?;
            let dir = tempfile::Builder::new()
                .prefix("arm26-evaluate-")
                .tempdir()
                .map_err(|e| format!("cannot create a temporary folder: {e}"))?;
            let out = dir.path().join("Arm26.fmu");
            use arm26::master::fmu::package;
            package::write_fmu_bytes(&package::default_library(&exe)?, &out)?;
            (out, Some(dir))
        }
    };
    let fmu = Fmu::load(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok((fmu, guard))
}

/// Writes `traces` (CSV) into `dir` (atomically each).
fn write_traces(dir: &Path, traces: &[arm26::master::Trace]) -> Result<(), String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
    for t in traces {
        arm26::master::files::write_atomic(
            &dir.join(format!("{}.csv", t.name)),
            t.to_csv().as_bytes(),
            false,
        )?;
    }
    Ok(())
}

/// What a shard does with one of its settings (given the FMU and the plan's header): the
/// setting's row, encoded.
type EvalFn<'a, O, I> = dyn Fn(&Arc<Fmu>, &arm26::master::calibration::sweep::Header<O>, &I) -> Result<String, String>
    + Sync
    + 'a;

/// A merge's plan, its rows in plan order and the shards' timing.
type Merged<O, I, R> = (
    arm26::master::calibration::sweep::Plan<O, I>,
    Vec<R>,
    arm26::master::calibration::sweep::Timing,
);

/// Runs shard `shard` of the plan at `plan_path` (of one of `kinds`) into `out`: reads the
/// shard's settings, refuses a plan of another control setting, skips a finished shard,
/// and runs the rest through `eval` (the FMU, the plan's header, a setting → its row).
#[allow(clippy::too_many_arguments)]
fn run_plan_shard<O, I, R>(
    plan_path: &Path,
    kinds: &[&str],
    shard: arm26::master::calibration::sweep::Shard,
    out: &Path,
    (params, params_path): (&ControlParams, Option<&Path>),
    fmu_path: Option<&Path>,
    progress: &(dyn Fn(usize, usize) + Sync),
    eval: &EvalFn<'_, O, I>,
) -> Result<arm26::master::calibration::sweep::ShardRun, String>
where
    O: serde::Serialize + serde::de::DeserializeOwned + Clone + Sync,
    I: arm26::master::calibration::sweep::Item,
    R: arm26::master::calibration::sweep::Row,
{
    use arm26::master::calibration::sweep::{self, Plan, ShardRun};
    let plan: Plan<O, I> = Plan::read_shard(plan_path, kinds, shard)?;
    let h = &plan.header;
    let what = format!("plan {}", plan_path.display());
    check_control(&what, &h.control_hash, params, params_path)?;
    let done = out.join(sweep::shard_file_name(&h.kind, &h.hash, shard));
    if sweep::shard_done(&done, &h.hash, shard) {
        return Ok(ShardRun::AlreadyDone(done));
    }
    let (fmu, _guard) = load_fmu_only(fmu_path)?;
    sweep::run_shard::<O, I, R>(
        h,
        shard,
        &plan.items,
        out,
        &fmu.description.guid,
        &|it| eval(&fmu, h, it),
        progress,
    )
}

fn evaluate(
    plan_path: &Path,
    shard: &str,
    out: &Path,
    params_path: Option<&Path>,
    fmu_path: Option<&Path>,
    traces: bool,
) -> Result<(), String> {
    use arm26::master::calibration::explore::{self, OutcomeRow, SettingItem, SweepOptions};
    use arm26::master::calibration::global::{self, SobolItem, SobolOptions};
    use arm26::master::calibration::sensitivity::{self, CriteriaRow, OatItem, OatOptions};
    use arm26::master::calibration::sweep::{self, Shard, ShardRun};
    let start = std::time::Instant::now();
    let shard = Shard::parse(shard)?;
    if out.exists() && !out.is_dir() {
        return Err(format!(
            "--out {}: exists and is not a folder",
            out.display()
        ));
    }
    let kind = sweep::plan_kind(plan_path)?;
    let params = load_params(params_path)?;
    let label = format!("arm26 evaluate: shard {shard}");
    let progress = |done: usize, total: usize| {
        if done % (total / 10).max(1) == 0 || done == total {
            eprintln!(
                "{label}: {done}/{total} settings, {:.0} s",
                start.elapsed().as_secs_f64()
            );
        }
    };
    // every run's trace of setting `id`, with --traces
    let keep = |kind: &str, hash: &str, id: u64, t: &[arm26::master::Trace]| {
        let dir = out
            .join("traces")
            .join(format!("{kind}-{hash}"))
            .join(id.to_string());
        write_traces(&dir, t)
    };
    let given = (&params, params_path);
    let r = match kind.as_str() {
        explore::GRID_KIND | explore::REFINE_KIND => {
            run_plan_shard::<SweepOptions, SettingItem, OutcomeRow>(
                plan_path,
                &[explore::GRID_KIND, explore::REFINE_KIND],
                shard,
                out,
                given,
                fmu_path,
                &progress,
                &|fmu, h, it| {
                    let budget = h.options.budget();
                    let (o, rep) = explore::evaluate_item(fmu, &params, it, &budget, traces);
                    if let Some(rep) = rep {
                        let t: Vec<_> = rep.runs.into_iter().map(|r| r.trace).collect();
                        keep(&h.kind, &h.hash, it.id, &t)?;
                    }
                    sweep::encode_checked(&OutcomeRow::of(it.id, &o))
                },
            )?
        }
        sensitivity::OAT_KIND => run_plan_shard::<OatOptions, OatItem, CriteriaRow>(
            plan_path,
            &[sensitivity::OAT_KIND],
            shard,
            out,
            given,
            fmu_path,
            &progress,
            &|fmu, h, it| {
                let q = sensitivity::oat_point(&params, &h.options, it)?;
                let (row, t) = sensitivity::evaluate_point(fmu, &q, it.id, traces);
                if traces {
                    keep(&h.kind, &h.hash, it.id, &t)?;
                }
                sweep::encode_checked(&row)
            },
        )?,
        global::KIND => run_plan_shard::<SobolOptions, SobolItem, CriteriaRow>(
            plan_path,
            &[global::KIND],
            shard,
            out,
            given,
            fmu_path,
            &progress,
            &|fmu, h, it| {
                let (row, t) = global::evaluate_item(fmu, &params, &h.options, it, traces);
                if traces {
                    keep(&h.kind, &h.hash, it.id, &t)?;
                }
                sweep::encode_checked(&row)
            },
        )?,
        other => {
            return Err(format!(
                "plan {}: unknown kind {other:?} (this program evaluates {:?})",
                plan_path.display(),
                [
                    explore::GRID_KIND,
                    explore::REFINE_KIND,
                    sensitivity::OAT_KIND,
                    global::KIND
                ]
            ))
        }
    };
    match r {
        ShardRun::AlreadyDone(p) => println!("shard {shard} already done: {}", p.display()),
        ShardRun::Ran {
            path,
            evaluated,
            resumed,
        } => println!(
            "shard {shard}: {evaluated} settings evaluated{}; wrote {} in {:.1} s",
            if resumed > 0 {
                format!(", {resumed} taken from the journal of an interrupted run")
            } else {
                String::new()
            },
            path.display(),
            start.elapsed().as_secs_f64()
        ),
    }
    Ok(())
}

/// Writes the one-at-a-time report into the run folder and commits it.
fn finish_sensitivity(
    run: RunDir,
    x: &arm26::master::calibration::sensitivity::Sensitivity,
    timing: &arm26::master::calibration::sweep::Timing,
) -> Result<(), String> {
    use arm26::master::calibration::sensitivity;
    use arm26::master::output::figures;
    let md = sensitivity::markdown(x, timing);
    let path = run.path().join("sensitivity.md");
    std::fs::write(&path, &md).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    figures::bar_figure(
        &run.path().join("sensitivity"),
        "Relative sensitivity of the criteria to the control parameters",
        "S = (Δc/c) / (Δp/p)",
        &sensitivity::bars(x),
    )
    .map_err(|e| e.to_string())?;
    run.commit()?;
    print!("{md}");
    Ok(())
}

/// Writes the Sobol report into the run folder and commits it.
fn finish_sobol(
    run: RunDir,
    x: &arm26::master::calibration::global::GlobalSensitivity,
    timing: &arm26::master::calibration::sweep::Timing,
) -> Result<(), String> {
    use arm26::master::calibration::global;
    use arm26::master::output::figures;
    let md = global::markdown(x, timing);
    for (name, body) in [("sobol.md", md.clone()), ("sobol.csv", global::csv(x))] {
        let path = run.path().join(name);
        std::fs::write(&path, body).map_err(|e| format!("cannot write {}: {e}", path.display()))?;
    }
    figures::bar_figure(
        &run.path().join("sobol"),
        "Sobol indices of the criteria (first order S1, total ST)",
        "share of the criterion's variance",
        &global::bars(x),
    )
    .map_err(|e| e.to_string())?;
    let out = run.commit()?;
    print!("{md}");
    println!("wrote {}", out.display());
    Ok(())
}

fn sensitivity(common: &Common, plan: Option<&Path>) -> Result<(), String> {
    use arm26::master::calibration::sensitivity;
    let start = std::time::Instant::now();
    if let Some(file) = plan {
        let params = load_params(common.params.as_deref())?;
        let p = sensitivity::oat_plan(&params)?;
        p.write(file)?;
        println!(
            "wrote {}: {} settings (plan {}); run its shards with `arm26 evaluate --plan {} --shard K/N --out DIR`, then `arm26 sensitivity --merge DIR`",
            file.display(),
            p.items.len(),
            p.header.hash,
            file.display()
        );
        return Ok(());
    }
    let run = begin_run(common)?;
    let (fmu, params) = load(common, run.path())?;
    let x = sensitivity::sensitivity(&fmu, &params).map_err(|e| e.to_string())?;
    let timing = arm26::master::calibration::sweep::Timing::Wall(start.elapsed().as_secs_f64());
    finish_sensitivity(run, &x, &timing)
}

fn sensitivity_sobol(common: &Common, samples: usize, plan: Option<&Path>) -> Result<(), String> {
    use arm26::master::calibration::{global, sweep};
    let start = std::time::Instant::now();
    if let Some(file) = plan {
        let params = load_params(common.params.as_deref())?;
        let options = global::SobolOptions::new(&params, samples)?;
        let p = global::plan(&options, &sweep::hash_of(&params)?)?;
        p.write(file)?;
        println!(
            "wrote {}: {} evaluations (plan {}); run its shards with `arm26 evaluate --plan {} --shard K/N --out DIR`, then `arm26 sensitivity --merge DIR`",
            file.display(),
            p.items.len(),
            p.header.hash,
            file.display()
        );
        return Ok(());
    }
    let run = begin_run(common)?;
    let (fmu, params) = load(common, run.path())?;
    let options = global::SobolOptions::new(&params, samples)?;
    let progress = |done: usize, total: usize| {
        if done % (total / 10).max(1) == 0 || done == total {
            eprintln!(
                "arm26 sensitivity --sobol: {done}/{total} evaluations, {:.0} s",
                start.elapsed().as_secs_f64()
            );
        }
    };
    let x = global::global(&fmu, &params, &options, &progress).map_err(|e| e.to_string())?;
    finish_sobol(run, &x, &sweep::Timing::Wall(start.elapsed().as_secs_f64()))
}

/// The rows of the plan of `files` (the shards of one plan), in plan order, and the shards'
/// timing: refuses another control setting, and a plan other than the one `make` gives for
/// its header (made by another version of arm26).
fn merged_rows<O, I, R>(
    files: Vec<arm26::master::calibration::sweep::ShardFile<O, R>>,
    (params, params_path): (&ControlParams, Option<&Path>),
    make: impl Fn(
        &arm26::master::calibration::sweep::Header<O>,
    ) -> Result<arm26::master::calibration::sweep::Plan<O, I>, String>,
) -> Result<Merged<O, I, R>, String>
where
    O: serde::Serialize + serde::de::DeserializeOwned + Clone + PartialEq,
    I: arm26::master::calibration::sweep::Item,
    R: arm26::master::calibration::sweep::Row,
{
    use arm26::master::calibration::sweep;
    let header = files
        .first()
        .map(|f| f.header.plan.clone())
        .ok_or("--merge: no shard output")?;
    check_control(
        &format!("the plan {} of the shards", header.hash),
        &header.control_hash,
        params,
        params_path,
    )?;
    let plan = make(&header)?;
    if plan.header != header {
        return Err(format!(
            "the shards' plan {} is not the plan its options make ({}): made by another version of arm26",
            header.hash, plan.header.hash
        ));
    }
    let (_, timing) = shard_facts(files.iter())?;
    let rows = sweep::rows_of_plan(&plan, files, "arm26 evaluate --plan <the plan> --out DIR")?;
    Ok((plan, rows, timing))
}

fn sensitivity_merge(common: &Common, dirs: &[PathBuf]) -> Result<(), String> {
    use arm26::master::calibration::global::{self, SobolOptions};
    use arm26::master::calibration::sensitivity::{self, CriteriaRow, OatOptions};
    use arm26::master::calibration::sweep;
    check_merge_dirs(common, dirs)?;
    let params = load_params(common.params.as_deref())?;
    let given = (&params, common.params.as_deref());
    let found = sweep::find_shards(dirs)?;
    if let Some(f) = found
        .iter()
        .find(|f| f.kind != sensitivity::OAT_KIND && f.kind != global::KIND)
    {
        return Err(format!(
            "shard {}: of a {} plan, not of sensitivity; `arm26 explore --merge` merges it",
            f.path.display(),
            f.kind
        ));
    }
    let all: Vec<&sweep::Found> = found.iter().collect();
    one_plan(&all, "sensitivity")?;
    if all.first().is_some_and(|f| f.kind == sensitivity::OAT_KIND) {
        let files: Vec<sweep::ShardFile<OatOptions, CriteriaRow>> = read_shards(&all)?;
        let (plan, rows, timing) = merged_rows(files, given, |_| sensitivity::oat_plan(&params))?;
        let x = sensitivity::oat_assemble(&plan, &rows)?;
        finish_sensitivity(begin_run(common)?, &x, &timing)
    } else {
        let files: Vec<sweep::ShardFile<SobolOptions, CriteriaRow>> = read_shards(&all)?;
        let (plan, rows, timing) =
            merged_rows(files, given, |h| global::plan(&h.options, &h.control_hash))?;
        let x = global::assemble(&plan, &rows)?;
        finish_sobol(begin_run(common)?, &x, &timing)
    }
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
