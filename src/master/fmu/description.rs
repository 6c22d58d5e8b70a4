//! A lenient reader of FMI 2.0 `modelDescription.xml` (serde_xml_rs): only what a
//! Co-Simulation master needs; unknown attributes and elements are ignored, so third-party
//! FMUs load.

use serde::Deserialize;

/// The parts of `<fmiModelDescription>` the importer uses.
#[derive(Debug, Clone, Deserialize)]
pub struct Description {
    /// Must be "2.0".
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    /// Model name.
    #[serde(rename = "@modelName", default)]
    pub model_name: String,
    /// GUID.
    #[serde(rename = "@guid")]
    pub guid: String,
    /// Present for a CS FMU.
    #[serde(rename = "CoSimulation", default)]
    pub co_simulation: Option<CoSimulation>,
    /// Default experiment.
    #[serde(rename = "DefaultExperiment", default)]
    pub default_experiment: Option<DefaultExperiment>,
    /// Variables.
    #[serde(rename = "ModelVariables", default)]
    pub model_variables: ModelVariables,
}

/// `<CoSimulation>`.
#[derive(Debug, Clone, Deserialize)]
pub struct CoSimulation {
    /// Binary base name.
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    /// Whether fmi2Get/SetFMUstate work.
    #[serde(rename = "@canGetAndSetFMUstate", default)]
    pub can_get_and_set_fmu_state: bool,
    /// Whether the state can be serialized.
    #[serde(rename = "@canSerializeFMUstate", default)]
    pub can_serialize_fmu_state: bool,
}

/// `<DefaultExperiment>`.
#[derive(Debug, Clone, Deserialize, Default)]
pub struct DefaultExperiment {
    /// Start [s].
    #[serde(rename = "@startTime", default)]
    pub start_time: Option<f64>,
    /// Stop [s].
    #[serde(rename = "@stopTime", default)]
    pub stop_time: Option<f64>,
    /// Tolerance.
    #[serde(rename = "@tolerance", default)]
    pub tolerance: Option<f64>,
    /// Step [s].
    #[serde(rename = "@stepSize", default)]
    pub step_size: Option<f64>,
}

/// `<ModelVariables>`.
#[derive(Debug, Clone, Deserialize, Default)]
pub struct ModelVariables {
    /// Variables.
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

/// `<ScalarVariable>`.
#[derive(Debug, Clone, Deserialize)]
pub struct ScalarVariable {
    /// Name.
    #[serde(rename = "@name")]
    pub name: String,
    /// Value reference.
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    /// Causality (default local).
    #[serde(rename = "@causality", default)]
    pub causality: Option<String>,
    /// Real type element.
    #[serde(rename = "Real", default)]
    pub real: Option<RealAttributes>,
    /// Integer type element.
    #[serde(rename = "Integer", default)]
    pub integer: Option<Ignored>,
    /// Boolean type element.
    #[serde(rename = "Boolean", default)]
    pub boolean: Option<Ignored>,
    /// String type element.
    #[serde(rename = "String", default)]
    pub string: Option<Ignored>,
    /// Enumeration type element.
    #[serde(rename = "Enumeration", default)]
    pub enumeration: Option<Ignored>,
}

/// The attributes of a `<Real>` element the master reads (the unit, for CSV headers).
#[derive(Debug, Clone, Deserialize, Default)]
pub struct RealAttributes {
    /// Unit (declared in `<UnitDefinitions>`), if any.
    #[serde(rename = "@unit", default)]
    pub unit: Option<String>,
}

/// A type element whose attributes the importer does not need.
#[derive(Debug, Clone, Deserialize, Default)]
pub struct Ignored {}

/// The base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    /// Real.
    Real,
    /// Integer or Enumeration.
    Integer,
    /// Boolean.
    Boolean,
    /// String.
    String,
}

impl ScalarVariable {
    /// The base type, if one is given.
    pub fn var_type(&self) -> Option<VarType> {
        if self.real.is_some() {
            Some(VarType::Real)
        } else if self.integer.is_some() || self.enumeration.is_some() {
            Some(VarType::Integer)
        } else if self.boolean.is_some() {
            Some(VarType::Boolean)
        } else if self.string.is_some() {
            Some(VarType::String)
        } else {
            None
        }
    }
}

/// Parses a description.
pub fn parse(xml: &str) -> Result<Description, serde_xml_rs::Error> {
    serde_xml_rs::from_str(xml)
}
