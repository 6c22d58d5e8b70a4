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
    /// When the description was generated (ISO 8601, `2009-12-08T14:33:22Z`); `None`
    /// leaves it out. An FMU whose GUID is a fingerprint of its description should give
    /// a fixed value, not the build time, or every build changes the GUID.
    #[serde(
        rename = "@generationDateAndTime",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub generation_date_and_time: Option<String>,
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
    /// Units it may be displayed in (none: left out).
    #[serde(rename = "DisplayUnit", skip_serializing_if = "Vec::is_empty", default)]
    pub display_units: Vec<DisplayUnit>,
}

/// `<DisplayUnit>`: a unit for display, value in it = factor · value in the unit + offset.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct DisplayUnit {
    /// Name (what a variable's `displayUnit` refers to).
    #[serde(rename = "@name")]
    pub name: String,
    /// Factor (absent: 1).
    #[serde(rename = "@factor", skip_serializing_if = "Option::is_none", default)]
    pub factor: Option<f64>,
    /// Offset (absent: 0).
    #[serde(rename = "@offset", skip_serializing_if = "Option::is_none", default)]
    pub offset: Option<f64>,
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
    /// String type.
    #[serde(rename = "String", skip_serializing_if = "Option::is_none", default)]
    pub string: Option<StringType>,
}

/// `<Real>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct RealType {
    /// Unit.
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none", default)]
    pub unit: Option<String>,
    /// Default display unit, one of the unit's `<DisplayUnit>`s.
    #[serde(
        rename = "@displayUnit",
        skip_serializing_if = "Option::is_none",
        default
    )]
    pub display_unit: Option<String>,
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

/// `<String>`.
#[derive(Debug, Serialize, Deserialize, PartialEq)]
pub struct StringType {
    /// Start.
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none", default)]
    pub start: Option<String>,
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

impl CoSimulation {
    /// The capabilities of an FMU of this crate: any communication step, FMU states
    /// (get, set, serialize), its own memory management, any number of instances, no
    /// directional derivatives.
    pub fn of(model_identifier: &str) -> Self {
        Self {
            model_identifier: model_identifier.into(),
            can_handle_variable_communication_step_size: true,
            can_get_and_set_fmu_state: true,
            can_serialize_fmu_state: true,
            can_not_use_memory_management_functions: true,
            can_be_instantiated_only_once_per_process: false,
            provides_directional_derivative: false,
        }
    }
}

impl UnitDefinitions {
    /// Units from (name, SI base-unit exponents of kg, m, s, mol, rad, factor).
    pub fn of(units: &[(&str, [i32; 5], f64)]) -> Self {
        let e = |x: i32| (x != 0).then_some(x);
        Self {
            units: units
                .iter()
                .map(|(name, x, f)| Unit {
                    name: (*name).into(),
                    base_unit: BaseUnit {
                        kg: e(x[0]),
                        m: e(x[1]),
                        s: e(x[2]),
                        mol: e(x[3]),
                        rad: e(x[4]),
                        factor: (*f != 1.0).then_some(*f),
                    },
                    display_units: Vec::new(),
                })
                .collect(),
        }
    }

    /// Adds the display unit `name` (value in it = `factor` · value in `unit`) to the unit
    /// `unit`, if it is one of these.
    pub fn with_display_unit(mut self, unit: &str, name: &str, factor: f64) -> Self {
        if let Some(u) = self.units.iter_mut().find(|u| u.name == unit) {
            u.display_units.push(DisplayUnit {
                name: name.into(),
                factor: (factor != 1.0).then_some(factor),
                offset: None,
            });
        }
        self
    }
}

impl LogCategories {
    /// The crate's categories ([`crate::logger::CATEGORIES`]) with the FMU's descriptions.
    pub fn of(descriptions: [&str; 4]) -> Self {
        Self {
            categories: crate::logger::CATEGORIES
                .iter()
                .zip(descriptions)
                .map(|(n, d)| LogCategory {
                    name: (*n).into(),
                    description: d.into(),
                })
                .collect(),
        }
    }
}

/// Characters of a GUID, `{8-4-4-4-12}` hex digits.
const GUID_LEN: usize = 38;

/// The GUID of an FMU binary's own description, computed once. It is kept as bytes in the
/// static, not as a `String`: a heap block owned by a static would leak at every dlclose
/// of the FMU binary.
pub struct GuidCell(std::sync::OnceLock<[u8; GUID_LEN]>);

impl GuidCell {
    /// An empty cell, for a `static`.
    pub const fn new() -> Self {
        Self(std::sync::OnceLock::new())
    }

    /// The GUID: [`guid_of`](crate::framing::guid_of) of `text()` (the description written
    /// with an empty GUID), computed at the first call.
    pub fn get(&'static self, text: impl FnOnce() -> String) -> &'static str {
        let bytes = self.0.get_or_init(|| {
            let mut g = [b'0'; GUID_LEN];
            let s = crate::framing::guid_of(&text());
            // every field of guid_of is masked to its width: always GUID_LEN characters
            if s.len() == GUID_LEN {
                g.copy_from_slice(s.as_bytes());
            }
            g
        });
        std::str::from_utf8(bytes).unwrap_or_default()
    }
}

impl Default for GuidCell {
    fn default() -> Self {
        Self::new()
    }
}

impl ScalarVariable {
    /// A Real variable. `causality` is one of `parameter` (variability `fixed`, initial
    /// `exact`), `input`, `output` (initial `calculated`) or `independent` (all
    /// `continuous`); infinite bounds are left out.
    pub fn real(
        name: &str,
        value_reference: u32,
        description: &str,
        causality: &str,
        unit: Option<&str>,
        (min, max): (f64, f64),
        start: Option<f64>,
    ) -> Self {
        let (variability, initial) = match causality {
            "parameter" => ("fixed", Some("exact")),
            "output" => ("continuous", Some("calculated")),
            _ => ("continuous", None),
        };
        let bound = |b: f64| b.is_finite().then_some(b);
        Self {
            name: name.into(),
            value_reference,
            description: description.into(),
            causality: causality.into(),
            variability: variability.into(),
            initial: initial.map(str::to_owned),
            real: Some(RealType {
                unit: unit.map(str::to_owned),
                display_unit: None,
                min: bound(min),
                max: bound(max),
                start,
            }),
            boolean: None,
            string: None,
        }
    }
}

impl Unknowns {
    /// `<Unknown>`s from (1-based index, the 1-based indices it depends on directly).
    pub fn of(entries: impl IntoIterator<Item = (usize, Vec<usize>)>) -> Self {
        Self {
            unknowns: entries
                .into_iter()
                .map(|(index, mut deps)| {
                    deps.sort_unstable();
                    let d: Vec<String> = deps.iter().map(usize::to_string).collect();
                    Unknown {
                        index,
                        dependencies: Some(d.join(" ")),
                    }
                })
                .collect(),
        }
    }
}
