//! Shared helpers of the integration tests: the authors' 2019 data shipped in
//! `tests/data/arm26-2019/` (copied from `shared/data/arm26-2019`, MIT licence, see its
//! README) and a minimal CSV reader for it.
#![allow(dead_code)]

pub mod c_build;
pub mod cli;

use std::collections::HashMap;
use std::path::PathBuf;

/// Path of a file in `tests/data/`.
pub fn data_path(rel: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(rel)
}

/// One CSV row by column name.
pub struct Row(pub HashMap<String, String>);

impl Row {
    pub fn f(&self, col: &str) -> f64 {
        let v = self
            .0
            .get(col)
            .unwrap_or_else(|| panic!("column {col} missing"));
        v.parse()
            .unwrap_or_else(|e| panic!("column {col} = {v:?}: {e}"))
    }
    pub fn s(&self, col: &str) -> &str {
        self.0
            .get(col)
            .map(String::as_str)
            .unwrap_or_else(|| panic!("column {col} missing"))
    }
}

/// Reads a comma-separated file without quoting (the shipped data has none).
pub fn read_csv(rel: &str) -> Vec<Row> {
    let path = data_path(rel);
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header: Vec<String> = lines
        .next()
        .unwrap_or_default()
        .split(',')
        .map(str::to_owned)
        .collect();
    lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            Row(header
                .iter()
                .cloned()
                .zip(l.split(',').map(str::to_owned))
                .collect())
        })
        .collect()
}

/// Index of a muscle by the group's name.
pub fn muscle_index(name: &str) -> usize {
    arm26::model::MUSCLE_NAMES
        .iter()
        .position(|m| *m == name)
        .unwrap_or_else(|| panic!("unknown muscle {name}"))
}

/// |a − b| ≤ tol · max(|b|, scale).
#[track_caller]
pub fn assert_close(what: &str, got: f64, want: f64, tol: f64, scale: f64) {
    let bound = tol * want.abs().max(scale);
    assert!(
        (got - want).abs() <= bound,
        "{what}: got {got:e}, want {want:e} (|diff| {:e} > {bound:e})",
        (got - want).abs()
    );
}

/// The real `Arm26.fmu`, packaged once per test binary by the packaging command from the
/// library built for this test run; or, when `ARM26_TEST_FMU` names one, that FMU (so
/// `.ci/platforms` runs the FMU tests against the multi-platform package's glibc-2.17
/// linux64 binary).
pub fn fmu_path() -> PathBuf {
    static FMU: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    FMU.get_or_init(|| {
        if let Some(p) = std::env::var_os("ARM26_TEST_FMU") {
            return PathBuf::from(p);
        }
        let dir =
            PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("fmu-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("tmp dir");
        let out = dir.join("Arm26.fmu");
        let status = std::process::Command::new(env!("CARGO_BIN_EXE_arm26-fmu"))
            .arg("--out")
            .arg(&out)
            .stdout(std::process::Stdio::null())
            .status()
            .expect("run arm26-fmu");
        assert!(status.success(), "packaging failed");
        out
    })
    .clone()
}

/// The FMU loaded through the project's importer.
pub fn load_fmu() -> std::sync::Arc<arm26::master::Fmu> {
    arm26::master::Fmu::load(fmu_path()).unwrap_or_else(|e| panic!("load Arm26.fmu: {e}"))
}

/// An instance in step mode with the default parameters.
pub fn ready(fmu: &std::sync::Arc<arm26::master::Fmu>, name: &str) -> arm26::master::Instance {
    let mut i = fmu
        .instantiate(name, false, false)
        .unwrap_or_else(|e| panic!("{e}"));
    i.setup_experiment(None, 0.0, None).expect("setup");
    i.enter_initialization_mode().expect("enter");
    i.exit_initialization_mode().expect("exit");
    i
}

/// The value references of `Arm26.fmu`: the FMU crate's own table of constants (the one
/// source that `include/arm26.h` is generated from).
#[path = "../../crates/arm26-fmu/src/vr.rs"]
pub mod vr;

pub use arm26::master::fmu::description::VarType as Type;

/// The causality of a variable as `fmu/modelDescription.xml` declares it.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    Input,
    Output,
    Independent,
}

/// One variable of the committed `fmu/modelDescription.xml` (the one packaged in the FMU).
#[derive(Debug, Clone)]
pub struct Variable {
    pub name: String,
    pub vr: u32,
    pub causality: Causality,
    pub ty: Type,
}

/// The variables of the committed `fmu/modelDescription.xml`, in index order.
pub fn table() -> Vec<Variable> {
    let md = arm26::master::fmu::description::parse(arm26::master::fmu::package::MODEL_DESCRIPTION)
        .expect("fmu/modelDescription.xml parses");
    md.model_variables
        .variables
        .iter()
        .map(|v| Variable {
            name: v.name.clone(),
            vr: v.value_reference,
            causality: match v.causality.as_deref() {
                Some("parameter") => Causality::Parameter,
                Some("input") => Causality::Input,
                Some("independent") => Causality::Independent,
                Some("output") => Causality::Output,
                other => panic!("{}: causality {other:?}", v.name),
            },
            ty: v.var_type().expect("a typed variable"),
        })
        .collect()
}

/// The GUID of the committed `fmu/modelDescription.xml`.
pub fn guid() -> String {
    arm26::master::fmu::package::guid().expect("fmu/modelDescription.xml parses")
}

/// The 34 functions of the FMI 2.0 Co-Simulation interface, written out from the standard
/// (`fmi2Functions.h`) independently of the export crate's table, as the oracle of the
/// export checks.
pub const FMI2_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];
