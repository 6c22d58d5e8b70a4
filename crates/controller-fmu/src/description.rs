//! `modelDescription.xml`, generated from the variable table, and the GUID: an FNV-1a
//! fingerprint of the description itself (as Arm26's), so it changes whenever the
//! interface does and the binary always knows the GUID of its own XML.
//!
//! The types and the writer are the export crate's (`fmi2_export::description`).

use crate::variables::{self, Causality, Inputs, Params, Slot, Type, Variable};
use arm26_model::model::N_MUSCLES;
use fmi2_export::description::{
    to_xml, BooleanType, CoSimulation, DefaultExperiment, GuidCell, LogCategories,
    ModelDescription, ModelStructure, ModelVariables, RealType, ScalarVariable, StringType,
    UnitDefinitions, Unknowns,
};

/// `generationDateAndTime`: the date of this interface version, a fixed constant (a build
/// time would change the GUID, a fingerprint of the XML, at every build).
pub const GENERATION_DATE_AND_TIME: &str = "2026-12-22T00:00:00Z";

/// Units: name and SI exponents of kg, m, s, mol, rad.
pub const UNITS: [(&str, [i32; 5], f64); 4] = [
    ("1", [0, 0, 0, 0, 0], 1.0),
    ("s", [0, 0, 1, 0, 0], 1.0),
    ("m", [0, 1, 0, 0, 0], 1.0),
    ("m/s", [0, 1, -1, 0, 0], 1.0),
];

/// Descriptions of the log categories (`fmi2_export::logger::CATEGORIES`, in that order).
const CATEGORY_DESCRIPTIONS: [&str; 4] = [
    "warnings: the run went past the reference's last row",
    "errors: refused values, steps off the grid, a missing or malformed reference file, calls in the wrong state",
    "fatal: a caught panic; the instance is unusable",
    "debug: instantiation",
];

/// The start value of a Real parameter or input (from the defaults), as fmi2GetReal
/// would read it from a new instance.
fn start_real(v: &Variable) -> Option<f64> {
    let (mut p, mut i) = (Params::default(), Inputs::default());
    variables::real_slot(&mut p, &mut i, v).map(|x| *x)
}

fn scalar(v: Variable) -> ScalarVariable {
    let g = v.group;
    let (causality, variability, initial) = match g.causality {
        Causality::Input => ("input", "continuous", None),
        Causality::Output => ("output", "continuous", Some("calculated")),
        Causality::Parameter => ("parameter", "fixed", Some("exact")),
    };
    let bound = |b: f64| b.is_finite().then_some(b);
    let mut s = ScalarVariable {
        name: v.name(),
        value_reference: v.vr(),
        description: g.about.to_owned(),
        causality: causality.into(),
        variability: variability.into(),
        initial: initial.map(str::to_owned),
        real: None,
        boolean: None,
        string: None,
    };
    match g.ty {
        Type::Real => {
            s.real = Some(RealType {
                unit: g.unit.map(str::to_owned),
                display_unit: None,
                min: bound(g.range.0),
                max: bound(g.range.1),
                start: start_real(&v),
            })
        }
        Type::Boolean => {
            let mut p = Params::default();
            s.boolean = Some(BooleanType {
                start: variables::bool_slot(&mut p, &v).map(|b| *b),
            })
        }
        Type::String => {
            s.string = Some(StringType {
                start: Some(Params::default().reference.to_string_lossy().into_owned()),
            })
        }
    }
    s
}

/// The 1-based index of the variable with value reference `r` and type `ty`.
fn index_of(r: u32, ty: Type) -> Option<usize> {
    variables::table()
        .position(|v| v.vr() == r && v.group.ty == ty)
        .map(|k| k + 1)
}

/// The outputs with their dependencies: none in step mode (no direct feedthrough); at
/// initialization u and u_open of a muscle are its u0 (a parameter with initial exact),
/// u_closed is 0.
fn unknowns(initial: bool) -> Unknowns {
    Unknowns::of(
        variables::table()
            .enumerate()
            .filter(|(_, v)| v.group.causality == Causality::Output)
            .map(|(k, v)| {
                let deps = match v.group.slot {
                    Slot::U | Slot::UOpen if initial => {
                        index_of(variables::vr::U0 + v.index() as u32, Type::Real)
                            .into_iter()
                            .collect()
                    }
                    _ => Vec::new(),
                };
                (k + 1, deps)
            }),
    )
}

/// The description with a given GUID.
pub fn describe(guid: &str) -> ModelDescription {
    ModelDescription {
        fmi_version: "2.0".into(),
        model_name: crate::MODEL_IDENTIFIER.into(),
        guid: guid.into(),
        description: format!(
            "Neural controller of Stollenmaier, Ilg & Haeufle (2020) for the {N_MUSCLES} muscles of Arm26: triphasic open loop (eq. 2, onset {} s) plus delayed muscle-spindle reflex (eq. 4) against a reference lambda(t), u = clip(u_open + u_closed, 0, 1) (eq. 1); fixed communication step, delay a whole number of steps, no direct feedthrough",
            arm26_model::control::triphasic::ONSET
        ),
        generation_tool: format!("arm26 controller-fmu {}", env!("CARGO_PKG_VERSION")),
        generation_date_and_time: Some(GENERATION_DATE_AND_TIME.into()),
        variable_naming_convention: "structured".into(),
        number_of_event_indicators: 0,
        co_simulation: CoSimulation {
            can_handle_variable_communication_step_size: false,
            ..CoSimulation::of(crate::MODEL_IDENTIFIER)
        },
        unit_definitions: UnitDefinitions::of(&UNITS),
        log_categories: LogCategories::of(CATEGORY_DESCRIPTIONS),
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            tolerance: 1e-6,
            step_size: 0.001,
        },
        model_variables: ModelVariables {
            variables: variables::table().map(scalar).collect(),
        },
        model_structure: ModelStructure {
            outputs: unknowns(false),
            initial_unknowns: unknowns(true),
        },
    }
}

/// The GUID of this build's interface (computed once; see `GuidCell` for why it is not
/// a `String`).
pub fn guid() -> &'static str {
    static GUID: GuidCell = GuidCell::new();
    GUID.get(|| to_xml(&describe("")))
}

/// The complete `modelDescription.xml`.
pub fn model_description_xml() -> String {
    to_xml(&describe(guid())) + "\n"
}
