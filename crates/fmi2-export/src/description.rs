//! The structure of an FMI 2.0 Co-Simulation `modelDescription.xml`, as serde types, and
//! its writer. An FMU builds a [`ModelDescription`] from its variable table and writes it
//! with [`to_xml`]; [`guid_of`](crate::framing::guid_of) of the text written with an empty
//! GUID gives a GUID that changes whenever the interface does.

use serde::{Deserialize, Serialize};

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


/// The XML text of `md`, indented, without a trailing newline.
pub fn to_xml(md: &ModelDescription) -> String {
    let cfg = serde_xml_rs::SerdeXml::new().emitter(xml::EmitterConfig::new().perform_indent(true));
    // serialization of these plain structs cannot fail; an empty string fails every
    // drift test loudly
    cfg.to_string(md).unwrap_or_default()
}

/// Parses a `modelDescription.xml` (for tests and tools).
pub fn parse(xml: &str) -> Result<ModelDescription, serde_xml_rs::Error> {
    serde_xml_rs::from_str(xml)
}
