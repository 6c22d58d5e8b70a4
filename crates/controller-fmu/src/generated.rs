//! The committed `crates/controller-fmu/fmu/modelDescription.xml` (what a packager puts
//! into Controller.fmu) against the one generated from the variable table; set
//! `ARM26_UPDATE_GENERATED=1` to rewrite it instead (the same variable as Arm26's
//! generated files: `ARM26_UPDATE_GENERATED=1 cargo test --release -p controller-fmu`).

use crate::description::{describe, model_description_xml};
use crate::guid;
use crate::variables::{count, table, Causality};
use fmi2_export::description::parse;

fn committed_path() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("fmu/modelDescription.xml")
}

#[test]
fn committed_model_description_matches_the_variable_table() {
    let path = committed_path();
    let generated = model_description_xml();
    if std::env::var_os("ARM26_UPDATE_GENERATED").is_some() {
        std::fs::write(&path, &generated).expect("write the generated file");
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "crates/controller-fmu/fmu/modelDescription.xml drifted from the variable table; regenerate with\n  ARM26_UPDATE_GENERATED=1 cargo test --release -p controller-fmu generated"
    );
}

#[test]
fn the_description_reads_back_and_declares_no_feedthrough() {
    let text = model_description_xml();
    let md = parse(&text).expect("parse");
    assert_eq!(md, describe(guid()));
    assert_eq!(md.guid, guid());
    assert_eq!(md.co_simulation.model_identifier, "Controller");
    assert!(!md.co_simulation.can_handle_variable_communication_step_size);
    assert!(md.co_simulation.can_get_and_set_fmu_state && md.co_simulation.can_serialize_fmu_state);
    let vars = &md.model_variables.variables;
    assert_eq!(vars.len(), count());
    for (v, x) in table().zip(vars) {
        assert_eq!((v.vr(), v.name()), (x.value_reference, x.name.clone()));
    }
    let outputs: Vec<usize> = vars
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == "output")
        .map(|(k, _)| k + 1)
        .collect();
    assert_eq!(outputs.len(), 18);
    let listed = |u: &fmi2_export::description::Unknowns| -> Vec<usize> {
        u.unknowns.iter().map(|x| x.index).collect()
    };
    assert_eq!(listed(&md.model_structure.outputs), outputs);
    assert_eq!(listed(&md.model_structure.initial_unknowns), outputs);
    for u in &md.model_structure.outputs.unknowns {
        assert_eq!(
            u.dependencies.as_deref(),
            Some(""),
            "{}",
            vars[u.index - 1].name
        );
    }
    for u in &md.model_structure.initial_unknowns.unknowns {
        let name = &vars[u.index - 1].name;
        let deps: Vec<&str> = u
            .dependencies
            .as_deref()
            .expect("declared")
            .split_whitespace()
            .map(|d| vars[d.parse::<usize>().expect("index") - 1].name.as_str())
            .collect();
        let muscle = name.split('.').next().unwrap_or_default();
        if name.ends_with(".u_closed") {
            assert!(deps.is_empty(), "{name}: {deps:?}");
        } else {
            assert_eq!(deps, [format!("{muscle}.u0")], "{name}");
        }
    }
    // every unit used is declared; parameters carry start values, outputs none
    let units: Vec<&str> = md
        .unit_definitions
        .units
        .iter()
        .map(|u| u.name.as_str())
        .collect();
    for (v, x) in table().zip(vars) {
        if let Some(r) = &x.real {
            if let Some(u) = &r.unit {
                assert!(units.contains(&u.as_str()), "{u}");
            }
            let has_start = r.start.is_some();
            let wants = matches!(v.group.causality, Causality::Input | Causality::Parameter);
            assert_eq!(has_start, wants, "{}", x.name);
        }
    }
    let reference = md
        .model_variables
        .variables
        .iter()
        .find(|v| v.name == "reference")
        .expect("reference");
    assert_eq!(
        reference.string.as_ref().and_then(|s| s.start.as_deref()),
        Some("reference.csv")
    );
    assert!(
        text.contains("<String start=\"reference.csv\" />"),
        "String element written"
    );
}

/// B-names (a letter or `_`, then letters, digits, `_`) joined by `.` (FMI 2.0 §2.2.9).
fn is_structured(name: &str) -> bool {
    name.split('.').all(|b| {
        let mut c = b.chars();
        c.next()
            .is_some_and(|f| f.is_ascii_alphabetic() || f == '_')
            && c.all(|x| x.is_ascii_alphanumeric() || x == '_')
    })
}

#[test]
fn every_name_follows_the_structured_naming_convention() {
    let names: std::collections::HashSet<String> = table().map(|v| v.name()).collect();
    assert_eq!(names.len(), count(), "names are unique");
    for n in &names {
        assert!(is_structured(n), "{n}");
        if let Some((head, _)) = n.rsplit_once('.') {
            assert!(
                !names.contains(head),
                "{head} is a variable and a prefix of {n}"
            );
        }
    }
}
