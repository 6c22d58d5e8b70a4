//! What the harness knows about the FMU, read the way any master would: from the
//! `modelDescription.xml` inside the `.fmu` (GUID, log categories, every variable with its
//! causality, variability, type, start, min and max), not from the crate's tables.

use std::collections::BTreeMap;
use xml::reader::{EventReader, XmlEvent};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
    Independent,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Ty {
    Real,
    Integer,
    Boolean,
    String,
}

#[derive(Debug, Clone)]
pub struct Var {
    pub name: String,
    pub vr: u32,
    pub causality: Causality,
    /// "fixed", "tunable", "continuous", ...
    pub variability: String,
    pub ty: Ty,
    pub start: Option<f64>,
    pub min: Option<f64>,
    pub max: Option<f64>,
}

impl Var {
    /// Settable at some point (parameter or input).
    pub fn is_setting(&self) -> bool {
        matches!(self.causality, Causality::Parameter | Causality::Input)
    }
}

#[derive(Debug, Clone)]
pub struct Model {
    pub guid: String,
    pub model_identifier: String,
    pub categories: Vec<String>,
    pub vars: Vec<Var>,
    /// (type, vr) → index in `vars`.
    pub index: BTreeMap<(u8, u32), usize>,
}

fn ty_code(t: Ty) -> u8 {
    t as u8
}

impl Model {
    pub fn parse(xml: &str) -> Self {
        let mut m = Model {
            guid: String::new(),
            model_identifier: String::new(),
            categories: Vec::new(),
            vars: Vec::new(),
            index: BTreeMap::new(),
        };
        let mut current: Option<Var> = None;
        for ev in EventReader::from_str(xml) {
            match ev.unwrap_or_else(|e| panic!("modelDescription.xml: {e}")) {
                XmlEvent::StartElement {
                    name, attributes, ..
                } => {
                    let attr = |k: &str| {
                        attributes
                            .iter()
                            .find(|a| a.name.local_name == k)
                            .map(|a| a.value.clone())
                    };
                    let num = |k: &str| {
                        attr(k).map(|v| match v.as_str() {
                            "true" => 1.0,
                            "false" => 0.0,
                            s => s.parse::<f64>().unwrap_or(f64::NAN),
                        })
                    };
                    match name.local_name.as_str() {
                        "fmiModelDescription" => m.guid = attr("guid").unwrap_or_default(),
                        "CoSimulation" => {
                            m.model_identifier = attr("modelIdentifier").unwrap_or_default()
                        }
                        "Category" => m.categories.extend(attr("name")),
                        "ScalarVariable" => {
                            let causality = match attr("causality").as_deref() {
                                Some("parameter") => Causality::Parameter,
                                Some("calculatedParameter") => Causality::CalculatedParameter,
                                Some("input") => Causality::Input,
                                Some("output") => Causality::Output,
                                Some("independent") => Causality::Independent,
                                _ => Causality::Local,
                            };
                            current = Some(Var {
                                name: attr("name").unwrap_or_default(),
                                vr: attr("valueReference")
                                    .and_then(|v| v.parse().ok())
                                    .unwrap_or(u32::MAX),
                                causality,
                                variability: attr("variability")
                                    .unwrap_or_else(|| "continuous".into()),
                                ty: Ty::Real,
                                start: None,
                                min: None,
                                max: None,
                            });
                        }
                        t @ ("Real" | "Integer" | "Boolean" | "String" | "Enumeration") => {
                            if let Some(v) = current.as_mut() {
                                v.ty = match t {
                                    "Real" => Ty::Real,
                                    "Boolean" => Ty::Boolean,
                                    "String" => Ty::String,
                                    _ => Ty::Integer,
                                };
                                v.start = num("start");
                                v.min = num("min");
                                v.max = num("max");
                            }
                        }
                        _ => {}
                    }
                }
                XmlEvent::EndElement { name } if name.local_name == "ScalarVariable" => {
                    if let Some(v) = current.take() {
                        m.index.insert((ty_code(v.ty), v.vr), m.vars.len());
                        m.vars.push(v);
                    }
                }
                _ => {}
            }
        }
        assert!(
            !m.guid.is_empty() && !m.vars.is_empty(),
            "empty description"
        );
        m
    }

    /// The variable of this type with this value reference.
    pub fn lookup(&self, ty: Ty, vr: u32) -> Option<&Var> {
        self.index.get(&(ty_code(ty), vr)).map(|&i| &self.vars[i])
    }

    pub fn of(&self, ty: Ty, f: impl Fn(&Var) -> bool) -> Vec<u32> {
        self.vars
            .iter()
            .filter(|v| v.ty == ty && f(v))
            .map(|v| v.vr)
            .collect()
    }

    /// The independent variable's value reference, if the model declares one.
    pub fn time_vr(&self) -> Option<u32> {
        self.vars
            .iter()
            .find(|v| v.causality == Causality::Independent)
            .map(|v| v.vr)
    }

    /// Number of parameters and inputs (all types): what an FMU state must carry besides
    /// the dynamic state.
    pub fn n_settings(&self) -> usize {
        self.vars.iter().filter(|v| v.is_setting()).count()
    }
}
