//! Sweeps split into shards, as a cluster runs them: each test runs the real `arm26` binary
//! as separate processes. A tiny `explore` plan's shards run in shuffled order, one of them
//! killed (SIGKILL) after its first setting and run again (it resumes from its journal), the
//! grid merged, the refinement's shards run and merged: `explore.csv` and
//! `explore_best.json` are byte-identical to the one-process run. Then the refusals: a
//! missing or duplicated shard, shards of two plans, another control setting, bad `--shard`
//! values, damaged plans, missing folders. The same identity for `sensitivity` (one at a
//! time) and `sensitivity --sobol`.

mod common;
use common::cli::text;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// A scratch folder of this test (`tag`), emptied.
fn scratch(tag: &str) -> PathBuf {
    common::cli::scratch(&format!("sweeps-{tag}"))
}

/// `arm26 ARGS` run in `dir` (relative paths are inside it).
fn arm26(dir: &Path, args: &[&str]) -> Command {
    let mut c = common::cli::arm26(dir, args);
    c.current_dir(dir);
    c
}

fn run(dir: &Path, args: &[&str]) -> Output {
    arm26(dir, args).output().expect("run arm26")
}

/// Runs and requires success; returns the output text.
fn ok(dir: &Path, args: &[&str]) -> String {
    let o = run(dir, args);
    assert!(o.status.success(), "arm26 {args:?} failed:\n{}", text(&o));
    text(&o)
}

/// `arm26 evaluate --plan PLAN --shard K --out OUT` in `dir`, required to succeed.
fn evaluate(dir: &Path, plan: &str, shard: &str, out: &str) -> String {
    ok(
        dir,
        &["evaluate", "--plan", plan, "--shard", shard, "--out", out],
    )
}

/// Runs and requires a failure whose message contains every one of `want`.
fn refused(dir: &Path, args: &[&str], want: &[&str]) -> String {
    let o = run(dir, args);
    let t = text(&o);
    assert!(!o.status.success(), "arm26 {args:?} should fail:\n{t}");
    for w in want {
        assert!(t.contains(w), "arm26 {args:?}: {w:?} not in:\n{t}");
    }
    t
}

fn args(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

fn read(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

/// The shard outputs (`*.jsonl`) in `dir`, sorted.
fn shard_files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "jsonl"))
        .collect();
    v.sort();
    v
}

/// Copies the files of `from` whose names pass `keep` into a fresh folder `to`.
fn copy_dir(from: &Path, to: &Path, keep: impl Fn(&str) -> bool) {
    let _ = std::fs::remove_dir_all(to);
    std::fs::create_dir_all(to).expect("dir");
    for p in shard_files(from) {
        let name = p.file_name().expect("name").to_string_lossy().into_owned();
        if keep(&name) {
            std::fs::copy(&p, to.join(&name)).expect("copy");
        }
    }
}

const LEVELS: &str =
    "u_des=0.1 dec_ratio=0.5,0.75 robot_inertia=0.075 robot_damping=0.1 start_deg=60 duration=0.3,0.4,0.5";

#[test]
fn a_killed_and_resumed_sharded_explore_merges_byte_identical_to_one_process() {
    let d = scratch("explore");
    let grid = ["--levels", LEVELS, "--bayes-evals", "10", "--refine", "1"];
    let with = |extra: &[&str]| -> Vec<String> {
        extra
            .iter()
            .chain(grid.iter())
            .map(|s| s.to_string())
            .collect()
    };
    let one = with(&["explore", "--out", "one"]);
    ok(&d, &args(&one));
    let plan = with(&["explore", "--plan", "plan.jsonl"]);
    let t = ok(&d, &args(&plan));
    assert!(t.contains("6 settings"), "{t}");
    let lines = String::from_utf8(read(&d.join("plan.jsonl"))).expect("utf8");
    assert_eq!(lines.lines().count(), 7, "header + 6 settings");

    // the grid in two shards: 2/2 first, then 1/2 killed after its first setting
    evaluate(&d, "plan.jsonl", "2/2", "grid");
    let mut child = arm26(
        &d,
        &[
            "evaluate",
            "--plan",
            "plan.jsonl",
            "--shard",
            "1/2",
            "--out",
            "grid",
        ],
    )
    .env("RAYON_NUM_THREADS", "1")
    .spawn()
    .expect("spawn");
    let journal = || -> Option<PathBuf> {
        std::fs::read_dir(d.join("grid"))
            .ok()?
            .flatten()
            .map(|e| e.path())
            .find(|p| p.to_string_lossy().ends_with("-1-of-2.jsonl.journal"))
    };
    let start = Instant::now();
    loop {
        let rows = journal()
            .and_then(|j| std::fs::read_to_string(j).ok())
            .map_or(0, |t| t.matches('\n').count());
        if rows >= 2 {
            break; // the header and one finished setting
        }
        if let Ok(Some(st)) = child.try_wait() {
            panic!("shard 1/2 ended ({st}) before a setting was journaled");
        }
        assert!(start.elapsed() < Duration::from_secs(120), "no journal row");
        std::thread::sleep(Duration::from_millis(10));
    }
    child.kill().expect("SIGKILL");
    let _ = child.wait();
    let shards = shard_files(&d.join("grid"));
    assert_eq!(
        shards.len(),
        1,
        "the killed shard left an output: {shards:?}"
    );
    assert!(journal().is_some(), "the journal is gone");
    // the merge refuses the incomplete split, naming the missing shard and its settings
    refused(
        &d,
        &["explore", "--merge", "grid", "--out", "m1"],
        &["shard 1/2 is missing", "settings 0, 2, 4", "--shard 1/2"],
    );
    let t = evaluate(&d, "plan.jsonl", "1/2", "grid");
    assert!(t.contains("taken from the journal"), "did not resume: {t}");
    assert!(journal().is_none(), "the journal was left");
    let t = evaluate(&d, "plan.jsonl", "1/2", "grid");
    assert!(t.contains("already done"), "{t}");

    // the grid's merge: its report and the refinement's plan
    let t = ok(&d, &["explore", "--merge", "grid", "--out", "m1"]);
    assert!(t.contains("the refinement is pending"), "{t}");
    let refine = d.join("m1/explore_refine_plan.jsonl");
    let n_refine = String::from_utf8(read(&refine))
        .expect("utf8")
        .lines()
        .count()
        - 1;
    assert!(
        (1..=4).contains(&n_refine),
        "{n_refine} refinement settings"
    );
    let refine_s = refine.to_string_lossy().into_owned();
    for k in ["3/3", "1/3", "2/3"] {
        evaluate(&d, &refine_s, k, "refine");
    }
    ok(
        &d,
        &["explore", "--merge", "grid", "refine", "--out", "merged"],
    );
    for f in ["explore.csv", "explore_best.json"] {
        assert!(
            read(&d.join("one").join(f)) == read(&d.join("merged").join(f)),
            "{f} differs between the one-process run and the merged shards"
        );
    }
    let csv = String::from_utf8(read(&d.join("merged/explore.csv"))).expect("utf8");
    assert_eq!(csv.lines().count(), 1 + 6 + n_refine);
    // explore.md differs only in its timing line
    let (a, b) = (
        String::from_utf8(read(&d.join("one/explore.md"))).expect("utf8"),
        String::from_utf8(read(&d.join("merged/explore.md"))).expect("utf8"),
    );
    let differ: Vec<(&str, &str)> = a.lines().zip(b.lines()).filter(|(x, y)| x != y).collect();
    assert_eq!(differ.len(), 1, "{differ:?}");
    assert!(differ[0].1.contains("summed over"), "{differ:?}");

    // refusals
    copy_dir(&d.join("grid"), &d.join("dup"), |n| n.contains("-2-of-2"));
    refused(
        &d,
        &["explore", "--merge", "grid", "dup", "--out", "x"],
        &["shard 2/2 appears twice", "dup"],
    );
    // a plan made with other options, one (empty) shard of it among the grid's
    let other = with(&["explore", "--plan", "other.jsonl", "--fit-dt", "0.02"]);
    ok(&d, &args(&other));
    copy_dir(&d.join("grid"), &d.join("mixed"), |_| true);
    evaluate(&d, "other.jsonl", "7/7", "mixed");
    refused(
        &d,
        &["explore", "--merge", "mixed", "--out", "x"],
        &["shards of two different explore grid plans"],
    );
    // refinement shards without the grid's, and the grid's of another plan
    refused(
        &d,
        &["explore", "--merge", "refine", "--out", "x"],
        &["no shard of an explore grid"],
    );
    // another control setting
    let mut v: serde_json::Value =
        serde_json::from_str(include_str!("../params/control.json")).expect("json");
    v["reflex"]["kp"] = serde_json::json!(0.31);
    std::fs::write(d.join("kp.json"), v.to_string()).expect("write");
    refused(
        &d,
        &[
            "evaluate",
            "--plan",
            "plan.jsonl",
            "--shard",
            "1/2",
            "--out",
            "y",
            "--params",
            "kp.json",
        ],
        &["was made with the control setting of hash", "kp.json"],
    );
    refused(
        &d,
        &[
            "explore", "--merge", "grid", "--out", "x", "--params", "kp.json",
        ],
        &["was made with the control setting of hash"],
    );
    // bad shard specifications: refused before anything is written
    for (bad, why) in [
        ("0/4", "K = 0 must be in [1, 4]"),
        ("5/4", "K = 5 must be in [1, 4]"),
        ("2", "expected K/N"),
        ("a/4", "is not a whole number"),
    ] {
        refused(
            &d,
            &[
                "evaluate",
                "--plan",
                "plan.jsonl",
                "--shard",
                bad,
                "--out",
                "z",
            ],
            &[why, bad],
        );
    }
    assert!(!d.join("z").exists(), "a refused shard created its folder");
    // damaged plans
    let mut cut: Vec<&str> = lines.lines().collect();
    cut.pop();
    std::fs::write(d.join("cut.jsonl"), cut.join("\n")).expect("write");
    refused(
        &d,
        &[
            "evaluate",
            "--plan",
            "cut.jsonl",
            "--shard",
            "1/1",
            "--out",
            "z",
        ],
        &["5 settings, but its header says 6"],
    );
    std::fs::write(d.join("edited.jsonl"), lines.replacen("0.3]", "0.35]", 1)).expect("write");
    refused(
        &d,
        &[
            "evaluate",
            "--plan",
            "edited.jsonl",
            "--shard",
            "1/1",
            "--out",
            "z",
        ],
        &["hashes to", "edited or damaged"],
    );
    std::fs::write(d.join("junk.jsonl"), "{\"hello\": 1}\n").expect("write");
    refused(
        &d,
        &[
            "evaluate",
            "--plan",
            "junk.jsonl",
            "--shard",
            "1/1",
            "--out",
            "z",
        ],
        &["junk.jsonl", "not a plan of arm26"],
    );
    refused(
        &d,
        &[
            "evaluate",
            "--plan",
            "none.jsonl",
            "--shard",
            "1/1",
            "--out",
            "z",
        ],
        &["none.jsonl"],
    );
    assert!(
        !d.join("z").exists(),
        "a refused plan created the output folder"
    );
    refused(
        &d,
        &["explore", "--merge", "grid", "nowhere", "--out", "x"],
        &["--merge nowhere"],
    );
    refused(
        &d,
        &["explore", "--merge", "m1", "--out", "x"],
        &["no shard output"],
    );
    std::fs::create_dir_all(d.join("outer")).expect("outer");
    copy_dir(&d.join("grid"), &d.join("outer/grid"), |_| true);
    refused(
        &d,
        &["explore", "--merge", "outer/grid", "--out", "outer"],
        &["lies inside --out"],
    );
    assert!(!d.join("x").exists(), "a refused merge wrote its --out");
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn sharded_sensitivity_analyses_merge_byte_identical_to_one_process() {
    let d = scratch("sensitivity");
    // one at a time: the table of sensitivity.md (all but its timing line)
    ok(&d, &["sensitivity", "--out", "one"]);
    ok(&d, &["sensitivity", "--plan", "oat.jsonl"]);
    for k in ["2/3", "3/3", "1/3"] {
        evaluate(&d, "oat.jsonl", k, "oat");
    }
    ok(&d, &["sensitivity", "--merge", "oat", "--out", "merged"]);
    let table = |p: &Path| -> String {
        let t = String::from_utf8(read(p)).expect("utf8");
        t.lines()
            .filter(|l| !l.contains("simulations in"))
            .collect::<Vec<_>>()
            .join("\n")
    };
    assert_eq!(
        table(&d.join("one/sensitivity.md")),
        table(&d.join("merged/sensitivity.md"))
    );
    // Sobol: sobol.csv
    ok(
        &d,
        &[
            "sensitivity",
            "--sobol",
            "--samples",
            "8",
            "--out",
            "sobol-one",
        ],
    );
    ok(
        &d,
        &[
            "sensitivity",
            "--sobol",
            "--samples",
            "8",
            "--plan",
            "sobol.jsonl",
        ],
    );
    for k in ["4/4", "2/4", "1/4", "3/4"] {
        evaluate(&d, "sobol.jsonl", k, "sobol");
    }
    // explore's merge does not take sensitivity shards
    refused(
        &d,
        &["explore", "--merge", "sobol", "--out", "x"],
        &["sensitivity-sobol", "sensitivity --merge"],
    );
    ok(
        &d,
        &["sensitivity", "--merge", "sobol", "--out", "sobol-merged"],
    );
    let csv = read(&d.join("sobol-one/sobol.csv"));
    assert!(
        csv == read(&d.join("sobol-merged/sobol.csv")),
        "sobol.csv differs"
    );
    let t = String::from_utf8(csv).expect("utf8");
    assert_eq!(t.lines().count(), 1 + 3 * 11, "{t}");
    assert!(
        t.lines().skip(1).all(|l| l.ends_with(",8")),
        "rows used: {t}"
    );
    refused(
        &d,
        &["sensitivity", "--merge", "sobol", "oat", "--out", "x"],
        &["shards of two different sensitivity plans"],
    );
    refused(
        &d,
        &["sensitivity", "--sobol", "--samples", "3", "--out", "x"],
        &["--samples 3"],
    );
    let _ = std::fs::remove_dir_all(&d);
}
