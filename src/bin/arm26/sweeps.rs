//! The sweep commands of `arm26`: `explore` and `sensitivity` (one-at-a-time and
//! `--sobol`) in one process, as a plan (`--plan`), as one shard of a plan (`evaluate`)
//! and as a merge of shards (`--merge`). The plans, shards and merges themselves are
//! `arm26::master::calibration::sweep`; this is their command line.

use super::{
    begin_run, check_count, check_write, load, write_parameter_file, Common, MAX_BAYES_EVALS,
};
use arm26::master::files::RunDir;
use arm26::master::paper::control_setting::ControlParams;
use arm26::master::Fmu;
use std::path::{Path, PathBuf};
use std::sync::Arc;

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
pub(super) fn explore(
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
        return write_plan(&p, file, "settings", "explore");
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

/// Writes a sweep's plan to `file` and says how to run it (`what`: what its settings are;
/// `command`: the command that merges its shards).
fn write_plan<O, I>(
    p: &arm26::master::calibration::sweep::Plan<O, I>,
    file: &Path,
    what: &str,
    command: &str,
) -> Result<(), String>
where
    O: serde::Serialize + serde::de::DeserializeOwned + Clone,
    I: arm26::master::calibration::sweep::Item,
{
    p.write(file)?;
    println!(
        "wrote {}: {} {what} (plan {}); run its shards with `arm26 evaluate --plan {} --shard K/N --out DIR`, then `arm26 {command} --merge DIR`",
        file.display(),
        p.items.len(),
        p.header.hash,
        file.display()
    );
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

pub(super) fn explore_merge(common: &Common, write: bool, dirs: &[PathBuf]) -> Result<(), String> {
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

pub(super) fn evaluate(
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

pub(super) fn sensitivity(common: &Common, plan: Option<&Path>) -> Result<(), String> {
    use arm26::master::calibration::sensitivity;
    let start = std::time::Instant::now();
    if let Some(file) = plan {
        let params = load_params(common.params.as_deref())?;
        let p = sensitivity::oat_plan(&params)?;
        return write_plan(&p, file, "settings", "sensitivity");
    }
    let run = begin_run(common)?;
    let (fmu, params) = load(common, run.path())?;
    let x = sensitivity::sensitivity(&fmu, &params).map_err(|e| e.to_string())?;
    let timing = arm26::master::calibration::sweep::Timing::Wall(start.elapsed().as_secs_f64());
    finish_sensitivity(run, &x, &timing)
}

pub(super) fn sensitivity_sobol(
    common: &Common,
    samples: usize,
    plan: Option<&Path>,
) -> Result<(), String> {
    use arm26::master::calibration::{global, sweep};
    let start = std::time::Instant::now();
    if let Some(file) = plan {
        let params = load_params(common.params.as_deref())?;
        let options = global::SobolOptions::new(&params, samples)?;
        let p = global::plan(&options, &sweep::hash_of(&params)?)?;
        return write_plan(&p, file, "evaluations", "sensitivity");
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

pub(super) fn sensitivity_merge(common: &Common, dirs: &[PathBuf]) -> Result<(), String> {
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
