//! `modelDescription.xml`, generated from the variable table with serde_xml_rs, and the
//! GUID: an FNV-1a fingerprint of the description itself, so it changes whenever the
//! interface does and the binary always knows the GUID of its own XML.

use crate::variables::{self, Causality, Type, Variable, UNITS};
use fmi2_export::description::*;
use fmi2_export::framing::guid_of;
use fmi2_export::logger::CATEGORIES;
use std::sync::OnceLock;

/// Descriptions of the log categories ([`CATEGORIES`], in that order).
const CATEGORY_DESCRIPTIONS: [&str; 4] = [
    "warnings: clamped stimulations and other accepted-but-odd input",
    "errors: refused values, calls in the wrong state, integrator failures",
    "fatal: a caught panic; the instance is unusable",
    "debug: every call with its arguments",
];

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
            model_identifier: crate::MODEL_IDENTIFIER.into(),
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
        log_categories: LogCategories { categories: CATEGORIES.iter().zip(CATEGORY_DESCRIPTIONS).map(|(n, d)| LogCategory { name: (*n).into(), description: d.into() }).collect() },
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 1.0, tolerance: arm26_model::solver::Control::default().rtol, step_size: 0.001 },
        model_variables: ModelVariables { variables: table.iter().map(scalar).collect() },
        model_structure: ModelStructure { outputs: Unknowns { unknowns: outputs }, initial_unknowns: Unknowns { unknowns: initial_unknowns } },
    }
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
        let text = guid_of(&to_xml(&describe(variables::Tables::shared().vars(), "")));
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

