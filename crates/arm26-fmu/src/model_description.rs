//! `modelDescription.xml`, generated from the variable table with serde_xml_rs, and the
//! GUID: an FNV-1a fingerprint of the description itself, so it changes whenever the
//! interface does and the binary always knows the GUID of its own XML.

use crate::variables::{self, Causality, Type, Variable, DISPLAY_UNITS, UNITS};
use fmi2_export::description::*;

/// `generationDateAndTime`: the date of this interface version, a fixed constant. Not the
/// build time: the GUID is a fingerprint of the XML text, and the committed
/// `fmu/modelDescription.xml` is checked against the generated one, so a date that changed
/// per build would change the GUID and fail the drift test at every build.
pub const GENERATION_DATE_AND_TIME: &str = "2026-12-22T00:00:00Z";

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
    };
    let (real, boolean) = match v.ty() {
        Type::Real => (
            Some(RealType {
                unit: v.unit().map(str::to_owned),
                display_unit: DISPLAY_UNITS
                    .iter()
                    .find(|d| v.unit() == Some(d.0))
                    .map(|d| d.1.to_owned()),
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
        string: None,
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
    // the same outputs (all are calculated), with what their initial values depend on
    let initial_unknowns = Unknowns::of(
        variables::table()
            .filter(|v| v.causality() == Causality::Output)
            .map(|v| {
                let deps = crate::dependencies::initial(&v);
                (
                    v.position() + 1,
                    deps.iter().map(|k| k.position() + 1).collect(),
                )
            }),
    );
    ModelDescription {
        fmi_version: "2.0".into(),
        model_name: "Arm26".into(),
        guid: guid.into(),
        description: "Neuro-musculoskeletal arm of Stollenmaier, Ilg & Haeufle (2020): 2 joints, 6 Hill-type muscles (Haeufle 2014), Hatze activation, via-ellipse paths (Hammer 2019)".into(),
        generation_tool: format!("arm26 {}", env!("CARGO_PKG_VERSION")),
        generation_date_and_time: Some(GENERATION_DATE_AND_TIME.into()),
        // every name follows FMI 2.0's structured grammar (checked by `generated.rs`)
        variable_naming_convention: "structured".into(),
        number_of_event_indicators: 0,
        co_simulation: CoSimulation::of(crate::MODEL_IDENTIFIER),
        unit_definitions: DISPLAY_UNITS.iter().fold(UnitDefinitions::of(&UNITS), |u, d| {
            u.with_display_unit(d.0, d.1, d.2)
        }),
        log_categories: LogCategories::of(CATEGORY_DESCRIPTIONS),
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, tolerance: arm26_model::solver::Control::default().rtol, step_size: 0.001 },
        model_variables: ModelVariables { variables: variables::table().map(scalar).collect() },
        model_structure: ModelStructure { outputs: Unknowns { unknowns: outputs }, initial_unknowns },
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
