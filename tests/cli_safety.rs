//! The command line as a careless or hostile user meets it: nothing of the user's is lost
//! and no folder mixes two runs. Each test runs the real `arm26` binary as a process:
//! output folders a run owns (a new run replaces an old one whole; a folder of the user's
//! is refused), a second concurrent run refused, SIGTERM during a run (the earlier result
//! kept, temporary folders removed), SIGKILL during a run (the earlier result kept, the
//! staging folder left marked incomplete and removed by the next run), bad parameter
//! files, options and grids refused naming the value, and a run from another directory
//! with the built-in control setting; `animate` on any run, never over a file of the user's.

mod common;
use common::cli::{arm26, text};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Output};
use std::time::{Duration, Instant};

/// A scratch folder of this test (`tag`), emptied.
fn scratch(tag: &str) -> PathBuf {
    common::cli::scratch(&format!("cli-{tag}"))
}

fn run(dir: &Path, args: &[&str]) -> Output {
    arm26(dir, args).output().expect("run arm26")
}

/// Every file below `d` with its size, sorted (relative names).
fn listing(d: &Path) -> Vec<(String, u64)> {
    fn walk(root: &Path, d: &Path, out: &mut Vec<(String, u64)>) {
        for e in std::fs::read_dir(d).into_iter().flatten().flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(root, &p, out);
            } else {
                let rel = p.strip_prefix(root).unwrap_or(&p).display().to_string();
                out.push((rel, e.metadata().map_or(0, |m| m.len())));
            }
        }
    }
    let mut v = Vec::new();
    walk(d, d, &mut v);
    v.sort();
    v
}

/// Names in `d` starting with `.` (staging folders, locks).
fn hidden(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .into_iter()
        .flatten()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.starts_with('.'))
        .collect();
    v.sort();
    v
}

/// Waits until `p` exists (the run took its lock), at most 60 s.
fn wait_for(p: &Path, child: &mut Child) {
    let start = Instant::now();
    while !p.exists() {
        if let Ok(Some(st)) = child.try_wait() {
            panic!("the run ended ({st}) before {} appeared", p.display());
        }
        assert!(
            start.elapsed() < Duration::from_secs(60),
            "{} never appeared",
            p.display()
        );
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// A parameter file whose runs last 5 s (so `reproduce` takes several seconds and a
/// signal sent soon after its start always lands mid-run).
fn long_params(d: &Path) -> String {
    let mut v: serde_json::Value =
        serde_json::from_str(include_str!("../params/control.json")).expect("control.json");
    v["duration"] = serde_json::json!(5.0);
    let p = d.join("long.json");
    std::fs::write(&p, serde_json::to_string(&v).expect("json")).expect("write");
    p.to_string_lossy().into_owned()
}

fn signal(child: &Child, sig: &str) {
    let st = Command::new("kill")
        .args([sig, &child.id().to_string()])
        .status()
        .expect("kill");
    assert!(st.success());
}

#[test]
fn a_new_run_replaces_an_old_one_whole_and_a_folder_of_yours_is_refused() {
    let d = scratch("replace");
    let out = d.join("out");
    let out_s = out.to_string_lossy().into_owned();
    let o = run(&d, &["run", "static", "--out", &out_s]);
    assert!(o.status.success(), "{}", text(&o));
    let statics = listing(&out);
    assert!(
        statics.iter().any(|(n, _)| n.contains("static_")),
        "{statics:?}"
    );
    assert!(out.join(".arm26-run").exists());
    let o = run(&d, &["run", "reference", "--out", &out_s]);
    assert!(o.status.success(), "{}", text(&o));
    let after = listing(&out);
    assert!(
        !after.iter().any(|(n, _)| n.contains("static_")),
        "files of the earlier run were left beside the new one: {after:?}"
    );
    assert!(hidden(&d).is_empty(), "{:?}", hidden(&d));
    // a folder holding a file of the user's is never a run's to replace
    let mine = d.join("params");
    std::fs::create_dir_all(&mine).expect("mine");
    std::fs::write(mine.join("control.json"), "{}").expect("json");
    let o = run(&d, &["calibrate", "--out", &mine.to_string_lossy()]);
    assert!(!o.status.success());
    assert!(text(&o).contains("no run of arm26 wrote"), "{}", text(&o));
    assert_eq!(
        std::fs::read(mine.join("control.json")).expect("kept"),
        b"{}"
    );
    // nor one that holds the parameter file given
    let p = out.join("control.json");
    std::fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/params/control.json"),
        &p,
    )
    .expect("copy");
    let o = run(
        &d,
        &[
            "run",
            "reference",
            "--params",
            &p.to_string_lossy(),
            "--out",
            &out_s,
        ],
    );
    assert!(!o.status.success());
    assert!(text(&o).contains("lies inside it"), "{}", text(&o));
}

/// An earlier complete result in `<d>/out`, then a long `reproduce` into it that `act`
/// gets to interfere with once it holds the lock; returns the earlier listing and the
/// long run's exit status and pid.
fn long_run_over_an_earlier_result(
    d: &Path,
    act: impl FnOnce(&Child),
) -> (Vec<(String, u64)>, std::process::ExitStatus, u32) {
    let out = d.join("out");
    let out_s = out.to_string_lossy().into_owned();
    let o = run(d, &["run", "reference", "--out", &out_s]);
    assert!(o.status.success(), "{}", text(&o));
    let earlier = listing(&out);
    let params = long_params(d);
    let mut long = arm26(d, &["reproduce", "--params", &params, "--out", &out_s])
        .spawn()
        .expect("spawn");
    wait_for(&d.join(".out.lock"), &mut long);
    act(&long);
    let st = long.wait().expect("wait");
    (earlier, st, long.id())
}

#[test]
fn a_second_run_is_refused_and_sigterm_keeps_the_earlier_result() {
    let d = scratch("sigterm");
    let (earlier, st, _) = long_run_over_an_earlier_result(&d, |long| {
        let out = d.join("out").to_string_lossy().into_owned();
        let second = run(&d, &["run", "reference", "--out", &out]);
        assert!(!second.status.success());
        let want = format!("another run (pid {})", long.id());
        assert!(text(&second).contains(&want), "{}", text(&second));
        // let it unpack its FMU and start running, then interrupt it
        std::thread::sleep(Duration::from_millis(300));
        signal(long, "-TERM");
    });
    assert_eq!(st.code(), Some(130), "{st}");
    assert_eq!(
        listing(&d.join("out")),
        earlier,
        "the earlier result changed"
    );
    assert!(hidden(&d).is_empty(), "left behind: {:?}", hidden(&d));
    let tmp = listing(&d.join("tmp"));
    assert!(tmp.is_empty(), "temporary files left: {tmp:?}");
}

#[test]
fn sigkill_leaves_the_earlier_result_and_a_folder_marked_incomplete() {
    let d = scratch("sigkill");
    let (earlier, st, pid) = long_run_over_an_earlier_result(&d, |long| {
        std::thread::sleep(Duration::from_millis(300));
        signal(long, "-KILL");
    });
    assert_eq!(st.code(), None, "not killed: {st}");
    assert_eq!(
        listing(&d.join("out")),
        earlier,
        "the earlier result changed"
    );
    let partial = format!(".out.partial-{pid}");
    assert!(
        hidden(&d).contains(&partial),
        "no folder marked incomplete: {:?}",
        hidden(&d)
    );
    // the next run takes over the stale lock and removes the dead run's staging folder
    let out = d.join("out").to_string_lossy().into_owned();
    let o = run(&d, &["run", "reference", "--out", &out]);
    assert!(o.status.success(), "{}", text(&o));
    assert!(hidden(&d).is_empty(), "left behind: {:?}", hidden(&d));
}

#[test]
fn bad_input_is_refused_naming_the_value() {
    let d = scratch("bad");
    let out = d.join("out").to_string_lossy().into_owned();
    let good: serde_json::Value =
        serde_json::from_str(include_str!("../params/control.json")).expect("control.json");
    let write = |name: &str, v: &serde_json::Value| {
        let p = d.join(name);
        std::fs::write(&p, serde_json::to_string(v).expect("json")).expect("write");
        p.to_string_lossy().into_owned()
    };
    let mut cases: Vec<(Vec<String>, &str)> = Vec::new();
    let mut v = good.clone();
    v["robot_dampng"] = serde_json::json!(1.0);
    cases.push((
        vec!["--params".into(), write("typo.json", &v)],
        "unknown field `robot_dampng`",
    ));
    let mut v = good.clone();
    v["duration"] = serde_json::json!(-1.0);
    cases.push((
        vec!["--params".into(), write("neg.json", &v)],
        "duration = -1 must be in",
    ));
    let mut v = good.clone();
    v["impulse_torque"] = serde_json::json!(1e308);
    cases.push((
        vec!["--params".into(), write("huge.json", &v)],
        "impulse_torque = 1e308",
    ));
    let mut v = good.clone();
    v["dt"] = serde_json::json!(1e-5);
    v["duration"] = serde_json::json!(10.0);
    cases.push((
        vec!["--params".into(), write("steps.json", &v)],
        "communication steps per run",
    ));
    cases.push((vec!["--params".into(), "/dev/zero".into()], "larger than"));
    for (extra, want) in &cases {
        let mut args = vec!["run", "reference", "--out", &out];
        args.extend(extra.iter().map(String::as_str));
        let o = run(&d, &args);
        assert!(!o.status.success(), "{extra:?} was accepted");
        assert!(text(&o).contains(want), "{extra:?}: {}", text(&o));
    }
    for (args, want) in [
        (vec!["explore", "--fit-dt", "1e-300"], "--fit-dt 1e-300"),
        (vec!["explore", "--bayes-evals", "18446744073709551615"], "--bayes-evals"),
        (
            vec![
                "explore",
                "--levels",
                "u_des=1,2,3,4,5,6,7,8,9,10 duration=1,2,3,4,5,6,7,8,9,10 start_deg=1,2,3,4,5,6,7,8,9,10 robot_inertia=1,2,3,4,5,6,7,8,9,10",
            ],
            "settings, more than",
        ),
        (vec!["calibrate", "--write"], "--write replaces the file given with --params"),
    ] {
        let mut a = args.clone();
        a.extend(["--out", &out]);
        let o = run(&d, &a);
        assert!(!o.status.success(), "{args:?} was accepted");
        assert!(text(&o).contains(want), "{args:?}: {}", text(&o));
    }
    assert!(
        !Path::new(&out).exists(),
        "a refused run created its folder"
    );
}

#[test]
fn a_copied_binary_runs_from_any_directory_with_its_built_in_setting_and_library() {
    let d = scratch("anywhere");
    // the program alone in a folder: no params/, no libarm26.so beside it
    let bin = d.join("bin");
    std::fs::create_dir_all(&bin).expect("bin");
    let exe = bin.join("arm26");
    std::fs::copy(env!("CARGO_BIN_EXE_arm26"), &exe).expect("copy the program");
    let out = d.join("out");
    let o = Command::new(&exe)
        .args(["run", "reference", "--out", &out.to_string_lossy()])
        .env("TMPDIR", d.join("tmp"))
        .current_dir("/")
        .output()
        .expect("run");
    assert!(o.status.success(), "{}", text(&o));
    assert!(out.join("summary.md").exists() && out.join("Arm26.fmu").exists());
}

#[test]
fn a_failing_run_is_named_and_leaves_no_folder() {
    let d = scratch("named");
    let mut v: serde_json::Value =
        serde_json::from_str(include_str!("../params/control.json")).expect("control.json");
    // over 10 s the open-loop run with negative damping runs away
    v["duration"] = serde_json::json!(10.0);
    let p = d.join("d10.json");
    std::fs::write(&p, serde_json::to_string(&v).expect("json")).expect("write");
    let out = d.join("out");
    let o = run(
        &d,
        &[
            "run",
            "static",
            "--params",
            &p.to_string_lossy(),
            "--out",
            &out.to_string_lossy(),
        ],
    );
    assert!(!o.status.success());
    assert!(
        text(&o).contains("run static_damping_minus_torque_open:") && text(&o).contains("runaway"),
        "{}",
        text(&o)
    );
    assert!(!out.exists() && hidden(&d).is_empty(), "{:?}", hidden(&d));
}

#[test]
fn animate_draws_any_run_and_never_replaces_a_file_of_yours() {
    let d = scratch("animate");
    let out = d.join("out");
    let o = run(&d, &["run", "reference", "--out", &out.to_string_lossy()]);
    assert!(o.status.success(), "{}", text(&o));
    // the run's group animation, embedded in the page
    let group = std::fs::read_to_string(out.join("figures/animation_reference.svg"))
        .expect("reproduce writes the group's animation");
    assert!(group.starts_with("<svg") && group.contains("<animate"));
    let page = std::fs::read_to_string(out.join("index.html")).expect("index.html");
    assert!(page.contains("<h2>The arm animated</h2>"));
    assert!(page.contains("src=\"data:image/svg+xml;base64,"));
    // any run CSV, beside it by default; a second time replaces its own animation
    let csv = out.join("runs/reference.csv");
    let csv_s = csv.to_string_lossy().into_owned();
    for _ in 0..2 {
        let o = run(&d, &["animate", &csv_s, "--title", "again"]);
        assert!(o.status.success(), "{}", text(&o));
    }
    let svg = std::fs::read_to_string(out.join("runs/reference.svg")).expect("beside the CSV");
    assert!(svg.contains("<animate") && svg.contains(">again</text>"));
    // a file of the user's, the CSV itself: refused by name, untouched
    let mine = d.join("mine.svg");
    std::fs::write(&mine, "<svg>my drawing</svg>").expect("mine");
    let before = std::fs::read(&csv).expect("csv");
    for target in [&mine, &csv] {
        let t = target.to_string_lossy().into_owned();
        let o = run(&d, &["animate", &csv_s, "--out", &t]);
        assert!(!o.status.success());
        assert!(text(&o).contains(&format!("{t} exists")), "{}", text(&o));
    }
    assert_eq!(
        std::fs::read_to_string(&mine).expect("mine"),
        "<svg>my drawing</svg>"
    );
    assert_eq!(std::fs::read(&csv).expect("csv"), before);
    // bad CSVs: the line and column, or the missing column, named; nothing written
    for (body, want) in [
        (
            "time [s],elbow.angle [rad]\n0,1\n0.1,abc\n",
            "line 3, column 2: \"abc\"",
        ),
        (
            "time [s],elbow.angle [rad]\n0,1\n0.1,2\n",
            "no column \"shoulder.position_x\"",
        ),
        ("angle\n1\n", "the first column must be `time`"),
    ] {
        let bad = d.join("bad.csv");
        std::fs::write(&bad, body).expect("bad");
        let o = run(&d, &["animate", &bad.to_string_lossy()]);
        assert!(!o.status.success());
        assert!(text(&o).contains(want), "{want}: {}", text(&o));
        assert!(!d.join("bad.svg").exists());
    }
    let o = run(&d, &["animate", &d.join("none.csv").to_string_lossy()]);
    assert!(
        !o.status.success() && text(&o).contains("none.csv"),
        "{}",
        text(&o)
    );
}
