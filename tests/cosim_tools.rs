//! Controller.fmu, Arm26.fmu and Exoskeleton.fmu coupled outside the master, in real FMI
//! tools, against the master's runs of the same experiments on the fixed grid
//! (`RunSpec::fixed_grid`).
//!
//! Always (no tool needed):
//! - `arm26-fmu --controller` writes Controller.fmu with the committed description, the
//!   controller library and `resources/reference.csv` equal to the λ, λ̇ of the master's
//!   fixed-grid reference flexion; `arm26-fmu --ssp` writes both SSPs with those FMUs and
//!   parameter sets;
//! - Controller.fmu coupled with Arm26.fmu through the project's importer, values exchanged
//!   after every step as libcosim does, with the SSP's parameter sets, reproduces the
//!   master's fixed-grid runs of the reference flexion and of the inertia + perturbation
//!   (where the reflex acts) to 1e-9 rad.
//!
//! With `ARM26_COSIM_PYTHON` set to a Python that has libcosimpy and fmpy (`.ci/cosim`
//! installs one under `target/cosim-venv` and sets it; without it the test says why it
//! skips): `tests/cosim/validate_ssp.py` validates both SSPs against the SSP 1.0 schemas,
//! `tests/cosim/run_ssp_libcosim.py` runs them in libcosim and
//! `tests/cosim/couple_fmpy.py` couples the two FMUs in fmpy; both must match the master
//! to 1e-9 rad and the early velocity and dysmetria of the libcosim runs must equal the
//! master's. The exoskeleton system is compared with the same three FMUs coupled in Rust
//! in libcosim's order (the arm gets the exoskeleton's torque of the previous
//! communication point: its interaction torque is direct feedthrough of the arm's angle),
//! and the difference to the master's order (the torque of the same point) is measured.
//! The figures go to `<target>/tmp/cosim-tools/summary.md`.

#[path = "../examples/exoskeleton/package.rs"]
mod package;

use arm26::control::reflex::{self, SpindleReflex};
use arm26::master::cosim::{self, RunResult};
use arm26::master::fmu::description::VarType;
use arm26::master::fmu::package as fmu_package;
use arm26::master::paper::control_setting::ControlParams;
use arm26::master::paper::criteria;
use arm26::master::ssp::{self, ParameterSet, Setting, Value};
use arm26::master::{Fmu, Instance, Trace};
use arm26::model::{MUSCLE_NAMES, N_MUSCLES};
use std::io::Read as _;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::{Arc, OnceLock};

/// The largest |Δθ| accepted between a tool's run and the master's [rad].
const TOLERANCE: f64 = 1e-9;

/// The target directory of this test run.
fn target_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .expect("CARGO_TARGET_TMPDIR has a parent")
        .to_path_buf()
}

/// What the packaging produced, and the setting computed here.
struct Built {
    dir: PathBuf,
    arm: PathBuf,
    controller: PathBuf,
    exoskeleton: PathBuf,
    ssp: PathBuf,
    ssp_exo: PathBuf,
    controller_library: PathBuf,
    setting: Setting,
    arm_fmu: Arc<Fmu>,
}

fn run_ok(cmd: &mut Command) -> String {
    run_ok_with_stderr(cmd).0
}

/// [`run_ok`], also returning what the command wrote to stderr.
fn run_ok_with_stderr(cmd: &mut Command) -> (String, String) {
    let out = cmd
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cmd:?}: {e}"));
    assert!(
        out.status.success(),
        "{cmd:?} failed ({}):\n{}\n{}",
        out.status,
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// Builds the controller and exoskeleton libraries, runs `arm26-fmu` for the three FMUs
/// and the SSPs, and computes the setting (once per test binary).
fn built() -> &'static Built {
    static BUILT: OnceLock<Built> = OnceLock::new();
    BUILT.get_or_init(|| {
        let target = target_dir();
        let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cosim-tools");
        std::fs::create_dir_all(&dir).expect("output folder");
        run_ok(
            Command::new(env!("CARGO"))
                .args(["build", "--release", "-p", "controller-fmu", "--target-dir"])
                .arg(&target)
                .current_dir(env!("CARGO_MANIFEST_DIR")),
        );
        let controller_library = target.join("release").join("libcontroller.so");
        let exoskeleton = dir.join("Exoskeleton.fmu");
        package::build_and_package(
            env!("CARGO"),
            Path::new(env!("CARGO_MANIFEST_DIR")),
            &target,
            &exoskeleton,
        )
        .unwrap_or_else(|e| panic!("{e}"));
        let exo_library = package::cdylib_in(&target.join("release"));
        let bin = env!("CARGO_BIN_EXE_arm26-fmu");
        let arm = dir.join("Arm26.fmu");
        let controller = dir.join("Controller.fmu");
        run_ok(Command::new(bin).arg("--out").arg(&arm));
        run_ok(
            Command::new(bin)
                .args(["--controller", "--out"])
                .arg(&controller)
                .arg("--library")
                .arg(&controller_library),
        );
        run_ok(
            Command::new(bin)
                .args(["--ssp", "--out-dir"])
                .arg(&dir)
                .arg("--controller-library")
                .arg(&controller_library)
                .arg("--exoskeleton-library")
                .arg(&exo_library),
        );
        let arm_fmu = Fmu::load(&arm).unwrap_or_else(|e| panic!("{e}"));
        let params = ControlParams::builtin().unwrap_or_else(|e| panic!("{e}"));
        let setting = Setting::compute(&arm_fmu, &params).unwrap_or_else(|e| panic!("{e}"));
        Built {
            ssp: dir.join("Arm26_Controller.ssp"),
            ssp_exo: dir.join("Arm26_Controller_Exoskeleton.ssp"),
            dir,
            arm,
            controller,
            exoskeleton,
            controller_library,
            setting,
            arm_fmu,
        }
    })
}

/// The entries of a zip archive (name → bytes).
fn unzip(path: &Path) -> Vec<(String, Vec<u8>)> {
    let file = std::fs::File::open(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut zip = zip_archive(file, path);
    (0..zip.len())
        .map(|i| {
            let mut e = zip.by_index(i).expect("entry");
            let mut b = Vec::new();
            e.read_to_end(&mut b).expect("read entry");
            (e.name().to_owned(), b)
        })
        .collect()
}

fn zip_archive(file: std::fs::File, path: &Path) -> zip::ZipArchive<std::fs::File> {
    zip::ZipArchive::new(file).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

fn entry<'a>(entries: &'a [(String, Vec<u8>)], name: &str) -> &'a [u8] {
    entries
        .iter()
        .find(|(n, _)| n == name)
        .map(|(_, b)| b.as_slice())
        .unwrap_or_else(|| panic!("no entry {name}"))
}

/// The master's fixed-grid run of the flexion with the 50 ms reflex, `extra_inertia` added.
fn master(s: &Setting, arm: &Arc<Fmu>, extra_inertia: f64) -> RunResult {
    let mut spec = s.run_spec("master", true);
    spec.extra_inertia += extra_inertia;
    cosim::run(arm, &spec).unwrap_or_else(|e| panic!("{e}"))
}

/// Sets every value of `set` on `inst` (in initialization mode). The importer has no
/// fmi2SetString: a String must be the FMU's default (`reference.csv`).
fn apply(fmu: &Fmu, inst: &mut Instance, set: &ParameterSet) {
    for (name, v) in &set.parameters {
        match v {
            Value::Real(x) => {
                let vr = fmu.real(name).unwrap_or_else(|e| panic!("{e}"));
                inst.set_real(&[vr], &[*x])
                    .unwrap_or_else(|e| panic!("{name} = {x}: {e}"));
            }
            Value::Boolean(b) => {
                let vr = fmu
                    .vr(name, VarType::Boolean)
                    .unwrap_or_else(|e| panic!("{e}"));
                inst.set_boolean(&[vr], &[*b])
                    .unwrap_or_else(|e| panic!("{name} = {b}: {e}"));
            }
            Value::String(text) => assert_eq!(
                (name.as_str(), text.as_str()),
                ("reference", "reference.csv"),
                "only the default reference file can be used without fmi2SetString"
            ),
        }
    }
}

fn vrs(fmu: &Fmu, names: impl IntoIterator<Item = String>) -> Vec<u32> {
    names
        .into_iter()
        .map(|n| fmu.real(&n).unwrap_or_else(|e| panic!("{e}")))
        .collect()
}

fn per_muscle(f: &str) -> impl Iterator<Item = String> + '_ {
    MUSCLE_NAMES.iter().map(move |m| format!("{m}.{f}"))
}

/// A trace of the elbow's angle, velocity and acceleration.
fn elbow_trace(name: &str) -> Trace {
    Trace::new(
        name,
        ["elbow.angle", "elbow.velocity", "elbow.acceleration"]
            .map(String::from)
            .to_vec(),
    )
}

/// Controller.fmu and Arm26.fmu coupled in Rust as libcosim couples them: both step from
/// the same point, then the outputs go to the connected inputs (after an exchange in
/// initialization mode), with the setting's parameter sets (`extra_inertia` added).
fn couple_controller(b: &Built, extra_inertia: f64) -> (Trace, f64) {
    let s = &b.setting;
    let ctrl_fmu = Fmu::load(&b.controller).unwrap_or_else(|e| panic!("{e}"));
    let arm_fmu = &b.arm_fmu;
    let mut arm_set = s.arm_parameters(extra_inertia);
    arm_set.parameters.retain(|(n, _)| n != "tolerance");
    let (u_arm, u_ctrl) = (
        vrs(arm_fmu, per_muscle("u")),
        vrs(&ctrl_fmu, per_muscle("u")),
    );
    let sensed: Vec<String> = per_muscle("l_CE").chain(per_muscle("v_CE")).collect();
    let (sensed_arm, sensed_ctrl) = (vrs(arm_fmu, sensed.clone()), vrs(&ctrl_fmu, sensed));
    let closed = vrs(&ctrl_fmu, per_muscle("u_closed"));
    let out = vrs(
        arm_fmu,
        ["elbow.angle", "elbow.velocity", "elbow.acceleration"].map(String::from),
    );
    let mut arm = arm_fmu.instantiate("arm", false, false).expect("arm");
    let mut ctrl = ctrl_fmu
        .instantiate("controller", false, false)
        .expect("ctrl");
    let p = &s.params;
    arm.setup_experiment(Some(cosim::EXPERIMENT_TOLERANCE), 0.0, Some(p.duration))
        .expect("setup");
    ctrl.setup_experiment(None, 0.0, Some(p.duration))
        .expect("setup");
    arm.enter_initialization_mode().expect("init");
    ctrl.enter_initialization_mode().expect("init");
    apply(arm_fmu, &mut arm, &arm_set);
    apply(&ctrl_fmu, &mut ctrl, &s.controller_parameters());
    let (mut u, mut l) = ([0.0; N_MUSCLES], [0.0; 2 * N_MUSCLES]);
    let transfer = |arm: &mut Instance, ctrl: &mut Instance, u: &mut [f64], l: &mut [f64]| {
        ctrl.get_real(&u_ctrl, u).expect("u");
        arm.get_real(&sensed_arm, l).expect("l_CE");
        arm.set_real(&u_arm, u).expect("set u");
        ctrl.set_real(&sensed_ctrl, l).expect("set l_CE");
    };
    transfer(&mut arm, &mut ctrl, &mut u, &mut l);
    arm.exit_initialization_mode().expect("exit");
    ctrl.exit_initialization_mode().expect("exit");
    let n = (p.duration / p.dt).round() as usize;
    let mut trace = elbow_trace("rust-jacobi");
    let (mut y, mut c) = ([0.0; 3], [0.0; N_MUSCLES]);
    let mut peak_closed: f64 = 0.0;
    for k in 0..=n {
        let t = k as f64 * p.dt;
        arm.get_real(&out, &mut y).expect("outputs");
        ctrl.get_real(&closed, &mut c).expect("u_closed");
        peak_closed = c.iter().fold(peak_closed, |m, x| m.max(x.abs()));
        trace.push(t, &y);
        if k == n {
            break;
        }
        arm.do_step(t, p.dt).expect("arm step");
        ctrl.do_step(t, p.dt).expect("controller step");
        transfer(&mut arm, &mut ctrl, &mut u, &mut l);
    }
    (trace, peak_closed)
}

/// max |a − b| of a column over the communication points (the times must agree).
fn max_diff(a: &Trace, b: &Trace, column: &str) -> f64 {
    assert_eq!(
        a.time.len(),
        b.time.len(),
        "{} vs {}: lengths",
        a.name,
        b.name
    );
    for (ta, tb) in a.time.iter().zip(&b.time) {
        assert!(
            (ta - tb).abs() < 1e-12,
            "{} vs {}: times {ta} {tb}",
            a.name,
            b.name
        );
    }
    let (x, y) = (
        a.column(column).expect("column"),
        b.column(column).expect("column"),
    );
    x.iter()
        .zip(y)
        .map(|(p, q)| (p - q).abs())
        .fold(0.0, f64::max)
}

/// The elbow columns of a master run as a trace.
fn elbow_of(r: &RunResult, name: &str) -> Trace {
    let mut t = elbow_trace(name);
    let cols = ["elbow.angle", "elbow.velocity", "elbow.acceleration"]
        .map(|c| r.trace.column(c).expect("column"));
    for (k, &time) in r.trace.time.iter().enumerate() {
        t.push(time, &cols.map(|c| c[k]));
    }
    t
}

#[test]
fn controller_fmu_and_ssps_carry_the_master_setting() {
    let b = built();
    let s = &b.setting;
    let fmu = unzip(&b.controller);
    let mut names: Vec<&str> = fmu.iter().map(|(n, _)| n.as_str()).collect();
    names.sort_unstable();
    assert_eq!(
        names,
        [
            "binaries/linux64/Controller.so",
            "modelDescription.xml",
            "resources/reference.csv"
        ]
    );
    assert_eq!(
        entry(&fmu, "modelDescription.xml"),
        fmu_package::CONTROLLER_MODEL_DESCRIPTION.as_bytes()
    );
    let lib = std::fs::read(&b.controller_library).expect("library");
    assert!(entry(&fmu, "binaries/linux64/Controller.so") == lib.as_slice());
    let csv = String::from_utf8(entry(&fmu, "resources/reference.csv").to_vec()).expect("utf-8");
    assert_eq!(
        csv,
        s.reference_csv(),
        "the packaged reference is the master's"
    );
    // one row per grid point, λ of grid point k read back exactly
    let rows: Vec<&str> = csv.lines().collect();
    let n = (s.params.duration / s.params.dt).round() as usize;
    assert_eq!(rows.len(), n + 2, "header + {} grid points", n + 1);
    let row_500: Vec<f64> = rows[501]
        .split(',')
        .map(|x| x.parse().expect("number"))
        .collect();
    assert_eq!(row_500[0], 500.0 * s.params.dt);
    assert_eq!(row_500[1..7], s.reference.lambda[500]);
    assert_eq!(row_500[7..13], s.reference.lambda_dot[500]);
    // the open loop's t1 lies between grid points: the fixed grid matters here
    assert!(((s.open.t1 / s.params.dt).round() * s.params.dt - s.open.t1).abs() > 1e-9);

    for (ssp, count) in [(&b.ssp, 2), (&b.ssp_exo, 3)] {
        let e = unzip(ssp);
        let ssd = String::from_utf8(entry(&e, "SystemStructure.ssd").to_vec()).expect("utf-8");
        assert_eq!(ssd.matches("<ssd:Component ").count(), count);
        assert!(ssd.contains("version=\"1.0\""));
        assert!(
            entry(&e, "resources/Controller.fmu") == std::fs::read(&b.controller).expect("fmu")
        );
        assert!(entry(&e, "resources/Arm26.fmu") == std::fs::read(&b.arm).expect("fmu"));
        let ctrl_ssv =
            String::from_utf8(entry(&e, "resources/controller.ssv").to_vec()).expect("utf-8");
        assert_eq!(ctrl_ssv, s.controller_parameters().to_xml().expect("ssv"));
        assert!(ctrl_ssv.contains(&format!("name=\"t1\"><ssv:Real value=\"{}\"/>", s.open.t1)));
    }
    let e = unzip(&b.ssp_exo);
    assert!(entry(&e, "resources/Exoskeleton.fmu") == std::fs::read(&b.exoskeleton).expect("fmu"));
    let scenario =
        String::from_utf8(entry(&e, "resources/pulse_scenario.json").to_vec()).expect("utf-8");
    assert_eq!(
        scenario,
        ssp::pulse_scenario("arm", &ssp::EXO_PULSE, s.params.dt, s.params.duration)
    );
}

#[test]
fn controller_fmu_coupled_in_rust_reproduces_the_master_fixed_grid_runs() {
    let b = built();
    let s = &b.setting;
    let inertia_plus = s.params.static_perturbations[0];
    for (case, extra) in [("reference", 0.0), ("inertia+", inertia_plus)] {
        let m = master(s, &b.arm_fmu, extra);
        let (coupled, peak_closed) = couple_controller(b, extra);
        let d = max_diff(&coupled, &elbow_of(&m, "master"), "elbow.angle");
        eprintln!("{case}: Controller.fmu + Arm26.fmu in Rust vs master: max |dtheta| = {d:e} rad, peak |u_closed| = {peak_closed:e}");
        assert!(d <= TOLERANCE, "{case}: max |dtheta| = {d:e} rad");
        if extra == 0.0 {
            assert_eq!(peak_closed, 0.0, "unperturbed: the reflex is silent");
        } else {
            assert!(
                peak_closed > 1e-3,
                "inertia+: the reflex acts ({peak_closed:e})"
            );
        }
    }
    // the fixed grid changes the master's run only through the switching times
    let default_grid = cosim::run(
        &b.arm_fmu,
        &cosim::RunSpec {
            fixed_grid: false,
            ..s.run_spec("events", false)
        },
    )
    .expect("run");
    let fixed = master(s, &b.arm_fmu, 0.0);
    let on_grid: Vec<usize> = default_grid
        .trace
        .time
        .iter()
        .enumerate()
        .filter(|(_, t)| ((*t / s.params.dt).round() * s.params.dt - *t).abs() < 1e-9)
        .map(|(k, _)| k)
        .collect();
    assert_eq!(on_grid.len(), fixed.trace.time.len());
    assert!(default_grid.trace.time.len() > fixed.trace.time.len());
    let th = default_grid.trace.column("elbow.angle").expect("angle");
    let th_fixed = fixed.trace.column("elbow.angle").expect("angle");
    let before_t1 = on_grid
        .iter()
        .zip(th_fixed)
        .take_while(|(k, _)| default_grid.trace.time[**k] <= s.open.t1)
        .all(|(k, x)| th[*k] == *x);
    assert!(before_t1, "up to t1 the two grids give the same angles");
    let shift = on_grid
        .iter()
        .zip(th_fixed)
        .map(|(k, x)| (th[*k] - x).abs())
        .fold(0.0, f64::max);
    eprintln!(
        "open loop, fixed grid vs a point on every switching time (t1 = {} s): max |dtheta| = {shift:e} rad",
        s.open.t1
    );
    assert!(
        shift > 1e-9,
        "the open loop switching at t1 between grid points moves the run"
    );
}

// ---- the tools ----

/// Reads a CSV of `time,elbow.angle,elbow.velocity,elbow.acceleration`.
fn read_csv(path: &Path) -> Trace {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("time,elbow.angle,elbow.velocity,elbow.acceleration"),
        "{}: header",
        path.display()
    );
    let mut t = elbow_trace(&path.display().to_string());
    for (k, l) in lines.enumerate() {
        let v: Vec<f64> = l
            .split(',')
            .map(|x| {
                x.parse()
                    .unwrap_or_else(|e| panic!("{} line {}: {x:?}: {e}", path.display(), k + 2))
            })
            .collect();
        assert_eq!(v.len(), 4, "{} line {}", path.display(), k + 2);
        t.push(v[0], &v[1..]);
    }
    t
}

/// The exoskeleton pulse experiment with the master's control (open loop + reflex in
/// Rust) and Arm26.fmu + Exoskeleton.fmu: `lagged` as libcosim passes the interaction
/// torque (the exoskeleton's output after the step, computed from the angle at the start
/// of the step, reaches the arm at the next step), else as the master's own loops do
/// (`examples/exoskeleton/couple.rs`: the torque of the current angle within the step).
fn exo_master(b: &Built, lagged: bool) -> Trace {
    let s = &b.setting;
    let p = &s.params;
    let arm_fmu = &b.arm_fmu;
    let exo_fmu = Fmu::load(&b.exoskeleton).unwrap_or_else(|e| panic!("{e}"));
    let (u, sensed) = (
        vrs(arm_fmu, per_muscle("u")),
        vrs(arm_fmu, per_muscle("l_CE").chain(per_muscle("v_CE"))),
    );
    let out = vrs(
        arm_fmu,
        ["elbow.angle", "elbow.velocity", "elbow.acceleration"].map(String::from),
    );
    let torque_in = vrs(arm_fmu, ["elbow.external_torque".to_owned()])[0];
    let exo_in = vrs(&exo_fmu, ["arm.angle", "arm.velocity"].map(String::from));
    let exo_out = vrs(&exo_fmu, ["interaction_torque".to_owned()])[0];
    let mut arm = arm_fmu.instantiate("arm", false, false).expect("arm");
    let mut exo = exo_fmu.instantiate("exo", false, false).expect("exo");
    arm.setup_experiment(Some(cosim::EXPERIMENT_TOLERANCE), 0.0, Some(p.duration))
        .expect("setup");
    exo.setup_experiment(None, 0.0, Some(p.duration))
        .expect("setup");
    arm.enter_initialization_mode().expect("init");
    exo.enter_initialization_mode().expect("init");
    let mut arm_set = s.arm_parameters(0.0);
    arm_set.parameters.retain(|(n, _)| n != "tolerance");
    apply(arm_fmu, &mut arm, &arm_set);
    let mut exo_set = ParameterSet::new("exoskeleton");
    exo_set
        .real("stiffness", ssp::EXO_STIFFNESS)
        .real("damping", ssp::EXO_DAMPING)
        .real("reference_angle", p.flexion.end_deg.to_radians());
    apply(&exo_fmu, &mut exo, &exo_set);
    let mut y = [0.0; 3];
    let mut tau = [0.0];
    arm.get_real(&out, &mut y).expect("outputs");
    exo.set_real(&exo_in, &y[..2]).expect("exo inputs");
    exo.get_real(&[exo_out], &mut tau).expect("torque");
    arm.set_real(&[torque_in], &tau).expect("torque in");
    arm.exit_initialization_mode().expect("exit");
    exo.exit_initialization_mode().expect("exit");
    let mut reflex = SpindleReflex::new(s.gains, s.l_opt, p.dt).expect("reflex");
    let pulse = ssp::EXO_PULSE;
    let n = (p.duration / p.dt).round() as usize;
    let mut trace = elbow_trace(if lagged {
        "rust-jacobi"
    } else {
        "rust-within-step"
    });
    let mut l = [0.0; 2 * N_MUSCLES];
    for k in 0..=n {
        let t = k as f64 * p.dt;
        arm.get_real(&out, &mut y).expect("outputs");
        arm.get_real(&sensed, &mut l).expect("l_CE");
        trace.push(t, &y);
        if k == n {
            break;
        }
        let (lc, vc): ([f64; N_MUSCLES], [f64; N_MUSCLES]) = (
            core::array::from_fn(|i| l[i]),
            core::array::from_fn(|i| l[N_MUSCLES + i]),
        );
        reflex.push(&lc, &vc, &s.reference.lambda[k], &s.reference.lambda_dot[k]);
        let stim = reflex::total(&s.open.open_loop(t), &reflex.feedback());
        if !lagged {
            exo.set_real(&exo_in, &y[..2]).expect("exo inputs");
            exo.get_real(&[exo_out], &mut tau).expect("torque");
        }
        let live = (pulse.start - 1e-12..pulse.start + pulse.duration - 1e-12).contains(&t);
        let tau_arm = tau[0] + if live { pulse.torque } else { 0.0 };
        arm.set_real(&u, &stim).expect("u");
        arm.set_real(&[torque_in], &[tau_arm]).expect("torque");
        arm.do_step(t, p.dt).expect("arm step");
        exo.do_step(t, p.dt).expect("exo step");
        if lagged {
            // libcosim: the output after the step (inputs still those of t), then transfer
            exo.get_real(&[exo_out], &mut tau).expect("torque");
            arm.get_real(&out, &mut y).expect("outputs");
            exo.set_real(&exo_in, &y[..2]).expect("exo inputs");
        }
    }
    trace
}

/// The criteria the findings use, in degrees: (early velocity [°/s], dysmetria [°]).
fn findings_criteria(t: &Trace, sign: f64) -> (f64, f64) {
    (criteria::early_velocity(t), criteria::dysmetria(t, sign).0)
}

fn python(interpreter: &Path, script: &str, args: &[&dyn AsRef<std::ffi::OsStr>]) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/cosim")
        .join(script);
    let mut cmd = Command::new(interpreter);
    cmd.arg(&path);
    for a in args {
        cmd.arg(a);
    }
    let (stdout, stderr) = run_ok_with_stderr(&mut cmd);
    eprint!("{stdout}");
    // what the tool logged: no error of its own about the FMUs. libcosim logs to stdout
    // ("[error] [FMI Library: FMI2XML] Start attribute is required ..." for a declared
    // `time` variable); Python and fmpy to stderr.
    let errors: Vec<&str> = stdout
        .lines()
        .filter(|l| l.to_ascii_lowercase().contains("[error]"))
        .chain(
            stderr
                .lines()
                .filter(|l| l.to_ascii_lowercase().contains("error")),
        )
        .collect();
    assert!(
        errors.is_empty(),
        "{script} logged errors:\n{}",
        errors.join("\n")
    );
}

fn tool_version(interpreter: &Path, module: &str) -> String {
    let out = Command::new(interpreter)
        .args([
            "-c",
            &format!("import importlib.metadata as m; print(m.version('{module}'))"),
        ])
        .output();
    out.ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_owned())
        .unwrap_or_else(|| "?".into())
}

#[test]
fn libcosim_and_fmpy_reproduce_the_master() {
    let Some(interpreter) = std::env::var_os("ARM26_COSIM_PYTHON").map(PathBuf::from) else {
        eprintln!(
            "skipped: set ARM26_COSIM_PYTHON to a Python with libcosimpy and fmpy (.ci/cosim installs one into target/cosim-venv and runs this test)"
        );
        return;
    };
    let b = built();
    let s = &b.setting;
    let sign = s.sign();
    let inertia_plus = s.params.static_perturbations[0];
    let set_inertia = format!(
        "arm.elbow.extra_inertia={}",
        s.params.robot_inertia + inertia_plus
    );
    let out = |n: &str| b.dir.join(n);
    python(&interpreter, "validate_ssp.py", &[&b.ssp, &b.ssp_exo]);
    python(
        &interpreter,
        "run_ssp_libcosim.py",
        &[
            &b.ssp,
            &out("libcosim_reference.csv"),
            &b.ssp_exo,
            &out("libcosim_exoskeleton.csv"),
        ],
    );
    python(
        &interpreter,
        "run_ssp_libcosim.py",
        &[
            &b.ssp,
            &out("libcosim_inertia_plus.csv"),
            &"--set",
            &set_inertia,
        ],
    );
    python(
        &interpreter,
        "couple_fmpy.py",
        &[&b.arm, &b.controller, &b.ssp, &out("fmpy_reference.csv")],
    );
    python(
        &interpreter,
        "couple_fmpy.py",
        &[
            &b.arm,
            &b.controller,
            &b.ssp,
            &out("fmpy_inertia_plus.csv"),
            &"--set",
            &set_inertia,
        ],
    );

    let mut report = format!(
        "# Co-simulation tools against the master (fixed 1 ms grid)\n\nlibcosimpy {}, fmpy {}; max |Δθ| accepted: {TOLERANCE:e} rad\n\n| run | tool | max \\|Δθ\\| vs master [rad] | early velocity [°/s] tool / master | dysmetria [°] tool / master |\n|---|---|---|---|---|\n",
        tool_version(&interpreter, "libcosimpy"),
        tool_version(&interpreter, "fmpy")
    );
    let mut failures = Vec::new();
    let mut early = Vec::new();
    for (case, extra, lc, fp) in [
        (
            "reference",
            0.0,
            "libcosim_reference.csv",
            "fmpy_reference.csv",
        ),
        (
            "inertia+",
            inertia_plus,
            "libcosim_inertia_plus.csv",
            "fmpy_inertia_plus.csv",
        ),
    ] {
        let m = elbow_of(&master(s, &b.arm_fmu, extra), "master");
        let (mv, md) = findings_criteria(&m, sign);
        for (tool, file) in [("libcosim", lc), ("fmpy", fp)] {
            let t = read_csv(&out(file));
            let d = max_diff(&t, &m, "elbow.angle");
            let (v, dy) = findings_criteria(&t, sign);
            report.push_str(&format!(
                "| {case} | {tool} | {d:.3e} | {v:.9} / {mv:.9} | {dy:.9} / {md:.9} |\n"
            ));
            if d.is_nan() || d > TOLERANCE {
                failures.push(format!("{case} {tool}: max |dtheta| = {d:e} rad"));
            }
            // equal as the findings read them: to 1e-6 °/s and 1e-6 ° (the summary prints 2
            // decimals); both must be defined
            if tool == "libcosim" {
                if !((v - mv).abs() <= 1e-6 && (dy - md).abs() <= 1e-6) {
                    failures.push(format!(
                        "{case} libcosim: criteria {v} °/s, {dy} ° vs the master's {mv} °/s, {md} °"
                    ));
                }
                early.push((v, mv));
            }
        }
    }
    if let [(v0, m0), (v1, m1)] = early[..] {
        report.push_str(&format!(
            "\nΔ early velocity inertia+ − reference: libcosim {:.9} °/s, master {:.9} °/s\n",
            v1 - v0,
            m1 - m0
        ));
        if !((v1 - v0).signum() == (m1 - m0).signum() && ((v1 - v0) - (m1 - m0)).abs() <= 1e-6) {
            failures.push("the inertia+ early-velocity change differs".into());
        }
    }

    // the exoskeleton system: libcosim's order, and what the master's order changes
    let lc = read_csv(&out("libcosim_exoskeleton.csv"));
    let jacobi = exo_master(b, true);
    let within = exo_master(b, false);
    let d_jacobi = max_diff(&lc, &jacobi, "elbow.angle");
    let d_order = max_diff(&jacobi, &within, "elbow.angle");
    let unperturbed = elbow_of(&master(s, &b.arm_fmu, 0.0), "master");
    let d_pulse = max_diff(&lc, &unperturbed, "elbow.angle");
    report.push_str(&format!(
        "\nArm26 + Controller + Exoskeleton (pulse {} N m, {} ms from {} s):\n\n- libcosim vs the same FMUs coupled in Rust in libcosim's order: max |Δθ| = {d_jacobi:.3e} rad\n- libcosim's order vs the master's (interaction torque within the step): max |Δθ| = {d_order:.3e} rad\n- the pulse and the exoskeleton move the arm by up to {d_pulse:.3e} rad from the unperturbed run\n",
        ssp::EXO_PULSE.torque,
        ssp::EXO_PULSE.duration * 1e3,
        ssp::EXO_PULSE.start
    ));
    if d_jacobi.is_nan() || d_jacobi > TOLERANCE {
        failures.push(format!(
            "exoskeleton libcosim: max |dtheta| = {d_jacobi:e} rad"
        ));
    }
    if !(d_order > 1e-6 && d_pulse > 1e-2) {
        failures.push(format!(
            "exoskeleton: the order ({d_order:e} rad) or the pulse ({d_pulse:e} rad) changes nothing"
        ));
    }
    let summary = b.dir.join("summary.md");
    std::fs::write(&summary, &report).expect("summary");
    eprintln!("{report}\n(written to {})", summary.display());
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
