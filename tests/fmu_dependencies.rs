//! The direct dependencies that `modelDescription.xml` declares (`<ModelStructure>`),
//! derived through the real FMUs, Arm26.fmu and the exoskeleton FMU of
//! `examples/exoskeleton/`, loaded by the project's importer.
//!
//! - Step mode (`<Outputs>`): from one saved FMU state (fmi2GetFMUstate/SetFMUstate), each
//!   Real input is perturbed alone and every output read right after fmi2SetReal, without
//!   a step: an output that moves feeds the input through directly. The outputs are also
//!   read after a step of 1 ms and compared with the unperturbed step (what the input
//!   reaches through the state: something, for every input).
//! - Initialization (`<InitialUnknowns>`): in Initialization Mode, each known is perturbed
//!   alone and every output read. FMI 2.0 §2.2.8: the knowns of initialization are the
//!   inputs, the variables with `initial="exact"` (every parameter here) and the
//!   independent variable; the start time moves nothing (the models are autonomous) and is
//!   not perturbed. The outputs read in Initialization Mode must be those after
//!   fmi2ExitInitializationMode.
//!
//! In both, an output's declared `dependencies` must be exactly the knowns that move it in
//! some setting tried: none moves it undeclared, and every declared one moves it somewhere.
//! A known that moves an output only at some operating points is declared (the
//! declaration holds for every parameter setting), so the settings are chosen to reach
//! them (see [`settings`]); for Arm26 in step mode, the shoulder's joint inputs move
//! nothing while the shoulder is locked (the paper's setting) and all six move the
//! accelerations and constraint forces with it free.
//!
//! A perturbation moves a Real known by 5 % (by 0.01 from 0) and flips a Boolean; "moves"
//! is beyond rounding: a relative change above 1e-9 and an absolute one above 1e-12 (SI
//! units). Set `ARM26_DEPS_DUMP=1` (with `-- --nocapture`) to print the derived sets.

mod common;
#[path = "../examples/exoskeleton/package.rs"]
mod package;

use arm26::master::{Fmu, Instance};
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// One variable of a description.
#[derive(Debug, Clone)]
struct Var {
    /// 1-based index in ModelVariables.
    index: usize,
    name: String,
    vr: u32,
    causality: String,
    boolean: bool,
    min: Option<f64>,
    max: Option<f64>,
}

/// An output index → the indices of the knowns it depends on.
type Deps = BTreeMap<usize, BTreeSet<usize>>;

/// The variables and the declared dependencies of a description.
struct Declared {
    vars: Vec<Var>,
    outputs: Deps,
    initial: Deps,
}

impl Declared {
    fn of(fmu: &Fmu) -> Self {
        let path = fmu.dir().join("modelDescription.xml");
        let xml = std::fs::read_to_string(&path).expect("modelDescription.xml");
        let md = fmi2_export::description::parse(&xml).expect("parse modelDescription.xml");
        let vars = md
            .model_variables
            .variables
            .iter()
            .enumerate()
            .map(|(k, v)| Var {
                index: k + 1,
                name: v.name.clone(),
                vr: v.value_reference,
                causality: v.causality.clone(),
                boolean: v.boolean.is_some(),
                min: v.real.as_ref().and_then(|r| r.min),
                max: v.real.as_ref().and_then(|r| r.max),
            })
            .collect();
        let deps = |u: &fmi2_export::description::Unknowns| -> Deps {
            u.unknowns
                .iter()
                .map(|u| {
                    let d = u.dependencies.as_deref().unwrap_or_else(|| {
                        panic!("index {}: no dependencies declared (all)", u.index)
                    });
                    let set = d
                        .split_whitespace()
                        .map(|i| i.parse().expect("an index"))
                        .collect();
                    (u.index, set)
                })
                .collect()
        };
        Self {
            vars,
            outputs: deps(&md.model_structure.outputs),
            initial: deps(&md.model_structure.initial_unknowns),
        }
    }

    fn var(&self, index: usize) -> &Var {
        &self.vars[index - 1]
    }

    fn by_name(&self, name: &str) -> &Var {
        self.vars
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
    }

    fn with_causality<'a>(&'a self, c: &'a str) -> impl Iterator<Item = &'a Var> + 'a {
        self.vars.iter().filter(move |v| v.causality == c)
    }

    fn outputs(&self) -> Vec<Var> {
        self.with_causality("output").cloned().collect()
    }

    /// The names of a set of indices, for messages.
    fn names(&self, set: &BTreeSet<usize>) -> Vec<String> {
        set.iter().map(|&i| self.var(i).name.clone()).collect()
    }
}

/// Whether a reading moved beyond rounding.
fn moved(a: f64, b: f64) -> bool {
    let d = (a - b).abs();
    d > 1e-9 * a.abs().max(b.abs()) && d > 1e-12
}

/// Every Real output.
fn read(i: &mut Instance, outputs: &[Var]) -> Vec<f64> {
    let vrs: Vec<u32> = outputs.iter().map(|v| v.vr).collect();
    let mut y = vec![f64::NAN; vrs.len()];
    i.get_real(&vrs, &mut y).expect("read the outputs");
    y
}

/// Perturbs a known alone: a Boolean flips, a Real moves by 5 % (or by 0.01 from 0), up or
/// down, whichever the FMU takes. Returns false if it takes neither.
fn perturb(i: &mut Instance, v: &Var) -> bool {
    if v.boolean {
        let mut b = [false];
        i.get_boolean(&[v.vr], &mut b).expect("read a Boolean");
        return i.set_boolean(&[v.vr], &[!b[0]]).is_ok();
    }
    let mut x = [f64::NAN];
    i.get_real(&[v.vr], &mut x).expect("read a known");
    let x = x[0];
    let candidates = if x == 0.0 {
        [0.01, -0.01]
    } else {
        [x * 1.05, x * 0.95]
    };
    candidates.iter().any(|&c| {
        let inside = v.min.map_or(true, |lo| c >= lo) && v.max.map_or(true, |hi| c <= hi);
        inside && i.set_real(&[v.vr], &[c]).is_ok()
    })
}

/// The changed outputs (indices) between two readings.
fn changed(outputs: &[Var], a: &[f64], b: &[f64]) -> BTreeSet<usize> {
    outputs
        .iter()
        .zip(a.iter().zip(b))
        .filter(|(_, (x, y))| moved(**x, **y))
        .map(|(v, _)| v.index)
        .collect()
}

/// What perturbing each Real input does in step mode, from the instance's current state
/// at time `t`: (direct feedthrough, output → inputs; reached after a 1 ms step, input →
/// outputs).
fn step_derivation(i: &mut Instance, d: &Declared, t: f64) -> (Deps, Deps) {
    let h = 0.001;
    let outputs = d.outputs();
    let saved = i.get_state().expect("get the FMU state");
    let y0 = read(i, &outputs);
    i.do_step(t, h).expect("the unperturbed step");
    let y0_step = read(i, &outputs);
    let mut direct = Deps::new();
    let mut after_step = Deps::new();
    for o in &outputs {
        direct.insert(o.index, BTreeSet::new());
    }
    for input in d.with_causality("input").filter(|v| !v.boolean) {
        i.set_state(&saved).expect("set the FMU state");
        assert_eq!(read(i, &outputs), y0, "the restored state reads as saved");
        assert!(perturb(i, input), "{} takes no perturbation", input.name);
        let y1 = read(i, &outputs);
        for o in changed(&outputs, &y0, &y1) {
            direct.entry(o).or_default().insert(input.index);
        }
        i.do_step(t, h).expect("the perturbed step");
        let y1_step = read(i, &outputs);
        after_step.insert(input.index, changed(&outputs, &y0_step, &y1_step));
    }
    i.set_state(&saved).expect("set the FMU state");
    i.free_state(saved).expect("free the FMU state");
    (direct, after_step)
}

/// What perturbing each known (input or parameter) does to the outputs in Initialization
/// Mode: output → knowns. `configure` sets up the instance after
/// fmi2EnterInitializationMode.
fn initial_derivation(fmu: &Arc<Fmu>, d: &Declared, configure: &dyn Fn(&mut Instance)) -> Deps {
    let outputs = d.outputs();
    let mut i = fmu
        .instantiate("initial", false, false)
        .expect("instantiate");
    let start = |i: &mut Instance| {
        i.setup_experiment(None, 0.0, None).expect("setup");
        i.enter_initialization_mode().expect("enter");
        configure(i);
    };
    start(&mut i);
    let y0 = read(&mut i, &outputs);
    // the initial outputs read in Initialization Mode are the outputs at the start time
    i.exit_initialization_mode().expect("exit");
    let after = read(&mut i, &outputs);
    for (o, (a, b)) in outputs.iter().zip(y0.iter().zip(&after)) {
        assert_eq!(a, b, "{} differs after fmi2ExitInitializationMode", o.name);
    }
    let mut deps: Deps = outputs.iter().map(|o| (o.index, BTreeSet::new())).collect();
    let knowns: Vec<Var> = d
        .vars
        .iter()
        .filter(|v| v.causality == "input" || v.causality == "parameter")
        .cloned()
        .collect();
    for k in &knowns {
        i.reset().expect("reset");
        start(&mut i);
        assert!(perturb(&mut i, k), "{} takes no perturbation", k.name);
        let y1 = read(&mut i, &outputs);
        for o in changed(&outputs, &y0, &y1) {
            deps.entry(o).or_default().insert(k.index);
        }
    }
    deps
}

/// Sets Real variables by name.
fn set(i: &mut Instance, fmu: &Fmu, values: &[(&str, f64)]) {
    for (name, v) in values {
        let r = fmu.real(name).unwrap_or_else(|e| panic!("{name}: {e}"));
        i.set_real(&[r], &[*v])
            .unwrap_or_else(|e| panic!("{name} = {v}: {e}"));
    }
}

/// Prints a derived map when `ARM26_DEPS_DUMP` is set.
fn dump(what: &str, d: &Declared, deps: &Deps) {
    if std::env::var_os("ARM26_DEPS_DUMP").is_none() {
        return;
    }
    println!("== {what}");
    for (o, set) in deps {
        println!("{} <- {:?}", d.var(*o).name, d.names(set));
    }
}

/// The union of derived maps.
fn union(maps: &[Deps]) -> Deps {
    let mut out = Deps::new();
    for m in maps {
        for (o, set) in m {
            out.entry(*o).or_default().extend(set);
        }
    }
    out
}

/// The outputs whose declared dependencies may over-approximate (see [`assert_declared`]).
const SLIDING: [&str; 4] = [
    ".ellipse1.point_x",
    ".ellipse1.point_z",
    ".ellipse2.point_x",
    ".ellipse2.point_z",
];

/// Checks that the declared dependencies of every output are exactly the derived ones (the
/// union over the settings tried): none moves an output undeclared, and every declared one
/// moves it in some setting (the [`SLIDING`] outputs: may over-approximate).
#[track_caller]
fn assert_declared(d: &Declared, what: &str, declared: &Deps, derived: &[Deps]) {
    let all = union(derived);
    assert_eq!(
        declared.keys().collect::<Vec<_>>(),
        all.keys().collect::<Vec<_>>(),
        "{what}: the outputs listed"
    );
    let mut report = Vec::new();
    for (o, decl) in declared {
        let under: BTreeSet<usize> = all[o].difference(decl).copied().collect();
        let mut over: BTreeSet<usize> = decl.difference(&all[o]).copied().collect();
        // A path's deflection point slides along its slot with the whole path, or sits
        // pinned at a slot end: which of the path's knowns move it depends on postures and
        // parameters the settings cannot cover, so its declaration is the whole path's
        // geometry, an over-approximation. Only a missing dependency is a defect there.
        if SLIDING.iter().any(|f| d.var(*o).name.ends_with(f)) {
            over.clear();
        }
        if !under.is_empty() || !over.is_empty() {
            report.push(format!(
                "{}: moved by undeclared {:?}; declared, never moved {:?}",
                d.var(*o).name,
                d.names(&under),
                d.names(&over)
            ));
        }
    }
    assert!(report.is_empty(), "{what}:\n{}", report.join("\n"));
}

/// An Arm26 setting in Initialization Mode: the shoulder locked (the paper's setting:
/// locked at 30°, elbow at 60°, at rest, no gravity) or free (with gravity and the joint
/// inputs and joint damping set), a posture, joint velocities and the stimulations.
#[derive(Debug, Clone)]
struct Setting {
    name: String,
    free: bool,
    u: Option<f64>,
    reals: Vec<(&'static str, f64)>,
}

/// The joint inputs and joint damping of the settings with a free shoulder.
const JOINT_SETTINGS: [(&str, f64); 8] = [
    ("shoulder.damping", 0.02),
    ("elbow.damping", 0.03),
    ("shoulder.external_torque", 0.3),
    ("elbow.external_torque", -0.2),
    ("shoulder.extra_damping", 0.05),
    ("elbow.extra_damping", 0.04),
    ("shoulder.extra_inertia", 0.005),
    ("elbow.extra_inertia", 0.004),
];

/// A small deterministic generator (xorshift64*), uniform in [lo, hi).
struct Rng(u64);

impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64;
        lo + (hi - lo) * x
    }
}

/// The settings of the initial derivation: the paper's, the paper's with the elbow moving,
/// and random ones (a fixed seed), locked and free, over the physiological postures
/// (shoulder −1.5…2.5 rad, elbow 0…2.8 rad), with random joint velocities (±1 rad/s) and
/// stimulations (0, 0.05, 0.3 or 1, all six alike). What acts only at some operating points
/// then shows up: fibres beyond their optimal length (the descending force-length limb),
/// the PEE stretched while the fibre is still on the ascending limb, lengthening fibres
/// (the eccentric Hill constants), via-ellipses deflecting the path or not. A few postures
/// the random ones rarely hit were found with the model's static states over a grid: a
/// biarticular muscle off its upper-arm via-ellipse (its path straight from the thorax to
/// the forearm; a few postures only), `biart_extensor` beyond its optimal length with some
/// stimulation (at the end of the range only). And two settings shorten an optimal fibre
/// length: with the default parameters `Shoulder_Retroversion` never exceeds 0.97 l_CE_opt
/// at any posture, and `Elbow_flexor` stays below 0.93 l_CE_opt wherever its forearm
/// via-ellipse deflects its path.
fn settings() -> Vec<Setting> {
    let setting = |name: &str, free: bool, u: Option<f64>, reals: &[(&'static str, f64)]| Setting {
        name: name.into(),
        free,
        u,
        reals: reals.to_vec(),
    };
    let moving = |shoulder: &'static str, s: f64, e: f64| {
        [
            (shoulder, s),
            ("elbow.initial_angle", e),
            ("shoulder.initial_velocity", 0.5),
            ("elbow.initial_velocity", 0.8),
        ]
    };
    let (at, locked_at) = ("shoulder.initial_angle", "shoulder.locked_angle");
    let mut out = vec![
        setting("paper", false, None, &[]),
        setting(
            "paper, elbow moving",
            false,
            None,
            &[("elbow.initial_velocity", 0.8)],
        ),
        setting(
            "free, biart_flexor off its upper-arm ellipse",
            true,
            None,
            &moving(at, -0.65, 0.15),
        ),
        setting(
            "locked, biart_flexor off its upper-arm ellipse",
            false,
            None,
            &moving(locked_at, -0.65, 0.15),
        ),
        setting(
            "free, biart_extensor off its upper-arm ellipse",
            true,
            None,
            &moving(at, -1.2, 0.55),
        ),
        setting(
            "locked, biart_extensor off its upper-arm ellipse",
            false,
            None,
            &moving(locked_at, -1.2, 0.55),
        ),
        setting(
            "free, biart_extensor long",
            true,
            Some(0.02),
            &moving(at, 2.5, 2.8),
        ),
        setting(
            "free, the shoulder muscles stretched fast",
            true,
            Some(0.3),
            &[
                ("shoulder.initial_angle", 0.5),
                ("shoulder.initial_velocity", -1.0),
                ("elbow.initial_velocity", 1.0),
            ],
        ),
        setting(
            "free, Shoulder_Retroversion long (shorter optimum)",
            true,
            Some(0.02),
            &[
                ("shoulder.initial_angle", 1.75),
                ("shoulder.initial_velocity", 0.5),
                ("Shoulder_Retroversion.l_CE_opt", 0.11),
            ],
        ),
        setting(
            "free, Elbow_flexor long and deflected (shorter optimum)",
            true,
            Some(0.02),
            &[
                ("shoulder.initial_angle", -1.45),
                ("elbow.initial_angle", 0.8),
                ("elbow.initial_velocity", -0.8),
                ("Elbow_flexor.l_CE_opt", 0.07),
            ],
        ),
    ];
    let mut rng = Rng(0x5eed_dead_beef);
    for k in 0..40 {
        let free = k % 4 != 0;
        let shoulder = if free { at } else { locked_at };
        let stimulations = [0.0, 0.05, 0.3, 1.0];
        out.push(Setting {
            name: format!("random {k}"),
            free,
            u: Some(stimulations[(rng.uniform(0.0, 4.0) as usize).min(3)]),
            reals: vec![
                (shoulder, rng.uniform(-1.5, 2.5)),
                ("elbow.initial_angle", rng.uniform(0.0, 2.8)),
                ("shoulder.initial_velocity", rng.uniform(-1.0, 1.0)),
                ("elbow.initial_velocity", rng.uniform(-1.0, 1.0)),
            ],
        });
    }
    out
}

/// Applies a setting in Initialization Mode.
fn configure_arm<'a>(fmu: &'a Fmu, setting: &'a Setting) -> impl Fn(&mut Instance) + 'a {
    move |i: &mut Instance| {
        if let Some(u) = setting.u {
            let names = arm26::model::MUSCLE_NAMES.map(|m| format!("{m}.u"));
            let values: Vec<(&str, f64)> = names.iter().map(|n| (n.as_str(), u)).collect();
            set(i, fmu, &values);
        }
        if setting.free {
            let locked = fmu
                .vr("shoulder.locked", common::Type::Boolean)
                .expect("shoulder.locked");
            let gravity = fmu.vr("gravity", common::Type::Boolean).expect("gravity");
            i.set_boolean(&[locked, gravity], &[false, true])
                .expect("free shoulder, gravity");
            set(i, fmu, &JOINT_SETTINGS);
        }
        set(i, fmu, &setting.reals);
    }
}

/// Arm26 in step mode after `ms` steps of 1 ms in a setting.
fn arm_stepping(fmu: &Arc<Fmu>, setting: &Setting, ms: usize) -> Instance {
    let mut i = fmu.instantiate("steps", false, false).expect("instantiate");
    i.setup_experiment(None, 0.0, None).expect("setup");
    i.enter_initialization_mode().expect("enter");
    configure_arm(fmu, setting)(&mut i);
    i.exit_initialization_mode().expect("exit");
    for k in 0..ms {
        i.do_step(k as f64 * 1e-3, 1e-3).expect("step");
    }
    i
}

#[test]
fn arm26_step_dependencies_are_the_direct_feedthrough() {
    let fmu = common::load_fmu();
    let d = Declared::of(&fmu);
    // the paper's setting, and the shoulder free with both joints moving (the shoulder's
    // joint inputs move nothing while it is locked; the extra damping moves nothing at rest)
    let free = Setting {
        name: "free".into(),
        free: true,
        u: None,
        reals: vec![
            ("shoulder.initial_angle", 0.4),
            ("shoulder.initial_velocity", 0.5),
            ("elbow.initial_velocity", -0.8),
        ],
    };
    let mut derived = Vec::new();
    for setting in [&settings()[0], &free] {
        let mut i = arm_stepping(&fmu, setting, 20);
        let (direct, after) = step_derivation(&mut i, &d, 0.02);
        dump(&format!("Arm26 step, {}", setting.name), &d, &direct);
        if setting.free {
            // every input reaches the state: it moves outputs after the step
            for (input, outs) in &after {
                assert!(!outs.is_empty(), "{} moves nothing", d.var(*input).name);
            }
        }
        derived.push(direct);
    }
    assert_declared(&d, "Arm26 <Outputs>", &d.outputs, &derived);
}

#[test]
fn arm26_initial_dependencies_are_the_knowns_that_move_the_outputs() {
    let fmu = common::load_fmu();
    let d = Declared::of(&fmu);
    let derived: Vec<Deps> = settings()
        .iter()
        .map(|setting| {
            let deps = initial_derivation(&fmu, &d, &configure_arm(&fmu, setting));
            dump(&format!("Arm26 initial, {}", setting.name), &d, &deps);
            deps
        })
        .collect();
    assert_declared(&d, "Arm26 <InitialUnknowns>", &d.initial, &derived);
}

/// The target directory of this test run.
fn target_dir() -> PathBuf {
    Path::new(env!("CARGO_TARGET_TMPDIR"))
        .parent()
        .expect("CARGO_TARGET_TMPDIR has a parent")
        .to_path_buf()
}

fn exo_fmu() -> Arc<Fmu> {
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR"))
        .join(format!("deps-exo-{}", std::process::id()))
        .join("Exoskeleton.fmu");
    package::build_and_package(
        env!("CARGO"),
        Path::new(env!("CARGO_MANIFEST_DIR")),
        &target_dir(),
        &out,
    )
    .unwrap_or_else(|e| panic!("{e}"));
    Fmu::load(&out).unwrap_or_else(|e| panic!("load Exoskeleton.fmu: {e}"))
}

/// The exoskeleton in Initialization Mode: k, b, θ_ref, T_m, and the inputs away from the
/// reference and at rest.
fn configure_exo(fmu: &Fmu, t_m: f64) -> impl Fn(&mut Instance) + '_ {
    move |i: &mut Instance| {
        set(
            i,
            fmu,
            &[
                ("stiffness", 3.0),
                ("damping", 0.4),
                ("reference_angle", 1.2),
                ("motor.time_constant", t_m),
                ("arm.angle", 0.9),
                ("arm.velocity", 0.5),
                ("motor.command", 1.5),
            ],
        )
    }
}

#[test]
fn exoskeleton_dependencies_are_derived_through_the_fmu() {
    let fmu = exo_fmu();
    let d = Declared::of(&fmu);
    let (mut step, mut initial) = (Vec::new(), Vec::new());
    // with a motor lag and without: the command is sampled at the communication points,
    // so for T_m = 0 too it reaches the delivered torque (and the interaction torque) at
    // the next step, not directly
    for t_m in [0.0, 0.01] {
        let mut i = fmu.instantiate("steps", false, false).expect("instantiate");
        i.setup_experiment(None, 0.0, None).expect("setup");
        i.enter_initialization_mode().expect("enter");
        configure_exo(&fmu, t_m)(&mut i);
        i.exit_initialization_mode().expect("exit");
        for k in 0..5 {
            i.do_step(k as f64 * 1e-3, 1e-3).expect("step");
        }
        let (direct, after) = step_derivation(&mut i, &d, 0.005);
        dump(&format!("Exoskeleton step, T_m = {t_m}"), &d, &direct);
        for (input, outs) in &after {
            assert!(!outs.is_empty(), "{} moves nothing", d.var(*input).name);
        }
        let command = d.by_name("motor.command").index;
        assert!(
            after[&command].contains(&d.by_name("motor.delivered_torque").index),
            "the command reaches the delivered torque in a step"
        );
        step.push(direct);
        let deps = initial_derivation(&fmu, &d, &configure_exo(&fmu, t_m));
        dump(&format!("Exoskeleton initial, T_m = {t_m}"), &d, &deps);
        initial.push(deps);
    }
    assert_declared(&d, "Exoskeleton <Outputs>", &d.outputs, &step);
    assert_declared(&d, "Exoskeleton <InitialUnknowns>", &d.initial, &initial);
}
