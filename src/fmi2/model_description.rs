//! `modelDescription.xml`, generated from the variable table with serde_xml_rs, and the
//! GUID: an FNV-1a fingerprint of the description itself, so it changes whenever the
//! interface does and the binary always knows the GUID of its own XML.

use super::logger::CATEGORIES;
use super::variables::{self, Causality, Type, Variable, UNITS};
use serde::{Deserialize, Serialize};
use std::sync::OnceLock;

/// Root element.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
#[serde(rename = "fmiModelDescription")]
pub struct ModelDescription {
    /// "2.0".
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    /// Model name.
    #[serde(rename = "@modelName")]
    pub model_name: String,
    /// GUID.
    #[serde(rename = "@guid")]
    pub guid: String,
    /// Description.
    #[serde(rename = "@description", default)]
    pub description: String,
    /// Generator.
    #[serde(rename = "@generationTool", default)]
    pub generation_tool: String,
    /// "flat".
    #[serde(rename = "@variableNamingConvention", default)]
    pub variable_naming_convention: String,
    /// 0 for CS.
    #[serde(rename = "@numberOfEventIndicators", default)]
    pub number_of_event_indicators: u32,
    /// Capabilities.
    #[serde(rename = "CoSimulation")]
    pub co_simulation: CoSimulation,
    /// Units.
    #[serde(rename = "UnitDefinitions")]
    pub unit_definitions: UnitDefinitions,
    /// Log categories.
    #[serde(rename = "LogCategories")]
    pub log_categories: LogCategories,
    /// Default experiment.
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: DefaultExperiment,
    /// Variables.
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    /// Structure.
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

/// `<CoSimulation>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct CoSimulation {
    /// Binary name.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// Any step size works.
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub can_handle_variable_communication_step_size: bool,
    /// Get/SetFMUstate.
    #[serde(rename = "@canGetAndSetFMUstate")]
    pub can_get_and_set_fmu_state: bool,
    /// Serialize state.
    #[serde(rename = "@canSerializeFMUstate")]
    pub can_serialize_fmu_state: bool,
    /// Rust allocates itself.
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    pub can_not_use_memory_management_functions: bool,
    /// Several instances per process.
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub can_be_instantiated_only_once_per_process: bool,
    /// No directional derivatives.
    #[serde(rename = "@providesDirectionalDerivative")]
    pub provides_directional_derivative: bool,
}

/// `<UnitDefinitions>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct UnitDefinitions {
    /// Units.
    #[serde(rename = "Unit")]
    pub units: Vec<Unit>,
}

/// `<Unit>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Unit {
    /// Name.
    #[serde(rename = "@name")]
    pub name: String,
    /// SI exponents.
    #[serde(rename = "BaseUnit")]
    pub base_unit: BaseUnit,
}

/// `<BaseUnit>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct BaseUnit {
    /// kg exponent.
    #[serde(rename = "@kg", skip_serializing_if = "Option::is_none", default)]
    pub kg: Option<i32>,
    /// m exponent.
    #[serde(rename = "@m", skip_serializing_if = "Option::is_none", default)]
    pub m: Option<i32>,
    /// s exponent.
    #[serde(rename = "@s", skip_serializing_if = "Option::is_none", default)]
    pub s: Option<i32>,
    /// mol exponent.
    #[serde(rename = "@mol", skip_serializing_if = "Option::is_none", default)]
    pub mol: Option<i32>,
    /// rad exponent.
    #[serde(rename = "@rad", skip_serializing_if = "Option::is_none", default)]
    pub rad: Option<i32>,
    /// Factor.
    #[serde(rename = "@factor", skip_serializing_if = "Option::is_none", default)]
    pub factor: Option<f64>,
}

/// `<LogCategories>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct LogCategories {
    /// Categories.
    #[serde(rename = "Category")]
    pub categories: Vec<LogCategory>,
}

/// `<Category>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct LogCategory {
    /// Name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Description.
    #[serde(rename = "@description")]
    pub description: String,
}

/// `<DefaultExperiment>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct DefaultExperiment {
    /// Start [s].
    #[serde(rename = "@startTime")]
    pub start_time: f64,
    /// Stop [s].
    #[serde(rename = "@stopTime")]
    pub stop_time: f64,
    /// Relative tolerance.
    #[serde(rename = "@tolerance")]
    pub tolerance: f64,
    /// Communication step [s].
    #[serde(rename = "@stepSize")]
    pub step_size: f64,
}

/// `<ModelVariables>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct ModelVariables {
    /// Variables in index order.
    #[serde(rename = "ScalarVariable")]
    pub variables: Vec<ScalarVariable>,
}

/// `<ScalarVariable>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct ScalarVariable {
    /// Name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Value reference.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// Description.
    #[serde(rename = "@description", default)]
    pub description: String,
    /// Causality.
    #[serde(rename = "@causality", default)]
    pub causality: String,
    /// Variability.
    #[serde(rename = "@variability", default)]
    pub variability: String,
    /// Initial.
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none", default)]
    pub initial: Option<String>,
    /// Real type.
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none", default)]
    pub real: Option<RealType>,
    /// Boolean type.
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none", default)]
    pub boolean: Option<BooleanType>,
}

/// `<Real>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct RealType {
    /// Unit.
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none", default)]
    pub unit: Option<String>,
    /// Minimum.
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none", default)]
    pub min: Option<f64>,
    /// Maximum.
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none", default)]
    pub max: Option<f64>,
    /// Start.
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<f64>,
}

/// `<Boolean>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct BooleanType {
    /// Start.
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<bool>,
}

/// `<ModelStructure>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct ModelStructure {
    /// Outputs.
    #[serde(rename = "Outputs")]
    pub outputs: Unknowns,
    /// Initial unknowns.
    #[serde(rename = "InitialUnknowns")]
    pub initial_unknowns: Unknowns,
}

/// A list of `<Unknown>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Unknowns {
    /// Entries.
    #[serde(rename = "Unknown")]
    pub unknowns: Vec<Unknown>,
}

/// `<Unknown>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct Unknown {
    /// 1-based index into ModelVariables.
    #[serde(rename = "@index")]
    pub index: usize,
    /// Space-separated indices of the variables it depends on directly ("" = none;
    /// absent = all).
    #[serde(
        rename = "@dependencies",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub dependencies: Option<String>,
}

fn scalar(v: &Variable) -> ScalarVariable {
    let (causality, variability, initial) = match v.causality {
        Causality::Parameter => ("parameter", "fixed", Some("exact")),
        Causality::Input => ("input", "continuous", None),
        Causality::Output => ("output", "continuous", None),
        Causality::Independent => ("independent", "continuous", None),
    };
    let (real, boolean) = match v.ty {
        Type::Real => (
            Some(RealType {
                unit: v.unit.map(str::to_owned),
                min: v.min,
                max: v.max,
                start: v.start,
            }),
            None,
        ),
        Type::Boolean => (
            None,
            Some(BooleanType {
                start: v.start.map(|s| s != 0.0),
            }),
        ),
    };
    ScalarVariable {
        name: v.name.clone(),
        value_reference: v.vr,
        description: v.description.clone(),
        causality: causality.into(),
        variability: variability.into(),
        initial: initial.map(str::to_owned),
        real,
        boolean,
    }
}

/// The description with a given GUID (in-process: through [`variables::table`]).
pub fn description_with_guid(guid: &str) -> ModelDescription {
    describe(variables::table(), guid)
}

/// The description of `table` with a given GUID.
fn describe(table: &[Variable], guid: &str) -> ModelDescription {
    let index_of = |vr: u32| {
        table
            .iter()
            .position(|v| v.vr == vr && v.ty == Type::Real)
            .map(|k| k + 1)
    };
    let outputs: Vec<Unknown> = table
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(k, v)| Unknown {
            index: k + 1,
            dependencies: Some({
                let mut d: Vec<usize> = v.depends_on.iter().filter_map(|&d| index_of(d)).collect();
                d.sort_unstable();
                d.iter()
                    .map(|i| i.to_string())
                    .collect::<Vec<_>>()
                    .join(" ")
            }),
        })
        .collect();
    let initial_unknowns = outputs
        .iter()
        .map(|u| Unknown {
            index: u.index,
            dependencies: None,
        })
        .collect();
    let opt = |e: i32| (e != 0).then_some(e);
    ModelDescription {
        fmi_version: "2.0".into(),
        model_name: "Arm26".into(),
        guid: guid.into(),
        description: "Neuro-musculoskeletal arm of Stollenmaier, Ilg & Haeufle (2020): 2 joints, 6 Hill-type muscles (Haeufle 2014), Hatze activation, via-ellipse paths (Hammer 2019)".into(),
        generation_tool: format!("arm26 {}", env!("CARGO_PKG_VERSION")),
        variable_naming_convention: "flat".into(),
        number_of_event_indicators: 0,
        co_simulation: CoSimulation {
            model_identifier: super::exports::MODEL_IDENTIFIER.into(),
            can_handle_variable_communication_step_size: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            can_not_use_memory_management_functions: true,
            can_be_instantiated_only_once_per_process: false,
            provides_directional_derivative: false,
        },
        unit_definitions: UnitDefinitions {
            units: UNITS
                .iter()
                .map(|(name, e, f)| Unit {
                    name: (*name).into(),
                    base_unit: BaseUnit { kg: opt(e[0]), m: opt(e[1]), s: opt(e[2]), mol: opt(e[3]), rad: opt(e[4]), factor: (*f != 1.0).then_some(*f) },
                })
                .collect(),
        },
        log_categories: LogCategories { categories: CATEGORIES.iter().map(|(n, d)| LogCategory { name: (*n).into(), description: (*d).into() }).collect() },
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, tolerance: crate::solver::Control::default().rtol, step_size: 0.001 },
        model_variables: ModelVariables { variables: table.iter().map(scalar).collect() },
        model_structure: ModelStructure { outputs: Unknowns { unknowns: outputs }, initial_unknowns: Unknowns { unknowns: initial_unknowns } },
    }
}

fn to_xml(md: &ModelDescription) -> String {
    let cfg = serde_xml_rs::SerdeXml::new().emitter(xml::EmitterConfig::new().perform_indent(true));
    // serialization of these plain structs cannot fail; an empty string would fail the
    // drift test loudly
    cfg.to_string(md).unwrap_or_default()
}

fn fnv1a(bytes: &[u8], basis: u64) -> u64 {
    bytes.iter().fold(basis, |h, b| {
        (h ^ u64::from(*b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Characters of a GUID, `{8-4-4-4-12}` hex digits.
const GUID_LEN: usize = 38;

/// The GUID of this build's interface. fmi2Instantiate checks it, so it is cached as bytes
/// in the static, not as a `String`: a heap block owned by a static would leak at every
/// dlclose of the FMU binary. It is computed from the shared tables (freed with the last
/// instance), not from the pinned [`variables::table`].
pub fn guid() -> &'static str {
    static GUID: OnceLock<[u8; GUID_LEN]> = OnceLock::new();
    let bytes = GUID.get_or_init(|| {
        let body = to_xml(&describe(variables::Tables::shared().vars(), ""));
        let a = fnv1a(body.as_bytes(), 0xcbf2_9ce4_8422_2325);
        let b = fnv1a(body.as_bytes(), 0x8422_2325_cbf2_9ce4);
        let text = format!(
            "{{{:08x}-{:04x}-{:04x}-{:04x}-{:012x}}}",
            a >> 32,
            (a >> 16) & 0xffff,
            a & 0xffff,
            b >> 48,
            b & 0xffff_ffff_ffff
        );
        // every field is masked to its width: always GUID_LEN ASCII characters
        let mut g = [0; GUID_LEN];
        g.copy_from_slice(text.as_bytes());
        g
    });
    std::str::from_utf8(bytes).unwrap_or_default()
}

/// The complete `modelDescription.xml`.
pub fn model_description_xml() -> String {
    let mut s = to_xml(&description_with_guid(guid()));
    s.push('\n');
    s
}

/// Parses a `modelDescription.xml` (for tests and tools).
pub fn parse(xml: &str) -> Result<ModelDescription, serde_xml_rs::Error> {
    serde_xml_rs::from_str(xml)
}
