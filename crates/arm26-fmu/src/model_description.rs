//! `modelDescription.xml`, generated from the variable table with serde_xml_rs, and the
//! GUID: an FNV-1a fingerprint of the description itself, so it changes whenever the
//! interface does and the binary always knows the GUID of its own XML.

use crate::variables::{self, Causality, Type, Variable, UNITS};
use fmi2_export::description::*;

/// Descriptions of the log categories (`fmi2_export::logger::CATEGORIES`, in that order).
const CATEGORY_DESCRIPTIONS: [&str; 4] = [
    "warnings: clamped stimulations and other accepted-but-odd input",
    "errors: refused values, calls in the wrong state, integrator failures",
    "fatal: a caught panic; the instance is unusable",
    "debug: every call with its arguments",
];

fn scalar(v: Variable) -> ScalarVariable {
    let (causality, variability, initial) = match v.causality() {
        Causality::Parameter => ("parameter", "fixed", Some("exact")),
        Causality::Input => ("input", "continuous", None),
        Causality::Output => ("output", "continuous", None),
        Causality::Independent => ("independent", "continuous", None),
    };
    let (real, boolean) = match v.ty() {
        Type::Real => (
            Some(RealType {
                unit: v.unit().map(str::to_owned),
                min: v.min(),
                max: v.max(),
                start: v.start(),
            }),
            None,
        ),
        Type::Boolean => (
            None,
            Some(BooleanType {
                start: v.start().map(|s| s != 0.0),
            }),
        ),
    };
    ScalarVariable {
        name: v.name().to_string(),
        value_reference: v.vr,
        description: v.description().to_string(),
        causality: causality.into(),
        variability: variability.into(),
        initial: initial.map(str::to_owned),
        real,
        boolean,
    }
}

/// The description of the variable table with a given GUID.
pub fn description_with_guid(guid: &str) -> ModelDescription {
    let index_of = |vr: u32| variables::lookup(vr, Type::Real).map(|v| v.position() + 1);
    let outputs: Vec<Unknown> = variables::table()
        .filter(|v| v.causality() == Causality::Output)
        .map(|v| Unknown {
            index: v.position() + 1,
            dependencies: Some({
                let mut d: Vec<usize> = v.depends_on().filter_map(index_of).collect();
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
    ModelDescription {
        fmi_version: "2.0".into(),
        model_name: "Arm26".into(),
        guid: guid.into(),
        description: "Neuro-musculoskeletal arm of Stollenmaier, Ilg & Haeufle (2020): 2 joints, 6 Hill-type muscles (Haeufle 2014), Hatze activation, via-ellipse paths (Hammer 2019)".into(),
        generation_tool: format!("arm26 {}", env!("CARGO_PKG_VERSION")),
        variable_naming_convention: "flat".into(),
        number_of_event_indicators: 0,
        co_simulation: CoSimulation::of(crate::MODEL_IDENTIFIER),
        unit_definitions: UnitDefinitions::of(&UNITS),
        log_categories: LogCategories::of(CATEGORY_DESCRIPTIONS),
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, tolerance: arm26_model::solver::Control::default().rtol, step_size: 0.001 },
        model_variables: ModelVariables { variables: variables::table().map(scalar).collect() },
        model_structure: ModelStructure { outputs: Unknowns { unknowns: outputs }, initial_unknowns: Unknowns { unknowns: initial_unknowns } },
    }
}

/// The GUID of this build's interface (computed once; see [`GuidCell`] for why it is not
/// a `String`).
pub fn guid() -> &'static str {
    static GUID: GuidCell = GuidCell::new();
    GUID.get(|| to_xml(&description_with_guid("")))
}

/// The complete `modelDescription.xml`.
pub fn model_description_xml() -> String {
    let mut s = to_xml(&description_with_guid(guid()));
    s.push('\n');
    s
}
