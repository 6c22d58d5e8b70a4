//! SSP 1.0 packages (System Structure and Parameterization, Modelica Association): the
//! paper's controlled arm as a system of FMUs that other tools load, and the control
//! setting it is generated from.
//!
//! - **The writer**: [`ParameterSet`] writes an SSV file (`ssv:ParameterSet`), [`System`]
//!   an SSD file (`ssd:SystemStructureDescription`, version 1.0, the SSP 1 namespaces) and
//!   [`write_ssp`] the `.ssp` archive (`SystemStructure.ssd` at its root, FMUs and
//!   parameter sets under `resources/`). Every connector is taken from the FMU's own
//!   `modelDescription.xml` ([`Component::from_fmu`]: its causality gives the kind, its type
//!   the `ssc:` element) and every connection and parameter is checked against them, so a
//!   misspelled name is an error naming it, not a package a tool refuses.
//! - **The setting** ([`Setting::compute`]): the control setting's reference flexion (the
//!   equilibria and the triphasic open loop of `params/control.json`, through Arm26.fmu),
//!   run by the master on the fixed 1 ms grid ([`RunSpec::fixed_grid`]); its fibre lengths
//!   and velocities are the spindle reference λ, λ̇ that `Controller.fmu` ships as
//!   `resources/reference.csv` ([`Setting::reference_csv`]), and its open loop, gains and
//!   l_CE,opt the controller's parameter values ([`Setting::controller_parameters`]).
//! - **The systems**: [`arm_controller`] (Arm26 + Controller: the reference flexion with
//!   the 50 ms spindle reflex) and [`arm_controller_exoskeleton`] (+ the elbow exoskeleton
//!   of `examples/exoskeleton`, with the torque pulse of its `couple.rs`). The pulse is not
//!   part of the SSD (SSP 1.0 has no signal sources): it ships as a libcosim scenario,
//!   `resources/pulse_scenario.json` ([`pulse_scenario`]), a bias on the arm's
//!   `elbow.external_torque`.
//!
//! Both systems step on a fixed grid (`DefaultExperiment` with libcosim's
//! `osp:FixedStepAlgorithm` annotation, which other tools ignore); the master's run of the
//! same experiment is [`Setting::run_spec`].

use crate::control::{ReflexGains, Triphasic};
use crate::master::calibration::open_loop_fit::{movement_spec, open_loop};
use crate::master::cosim::{self, Impulse, MasterError, RunSpec, SpindleReference};
use crate::master::fmu::description::{self, Description, VarType};
use crate::master::fmu::importer::Fmu;
use crate::master::paper::control_setting::ControlParams;
use crate::master::trace::csv_number;
use crate::model::{MUSCLE_NAMES, N_MUSCLES};
use std::fmt::Write as _;
use std::io::Read as _;
use std::path::Path;
use std::sync::Arc;

/// The SSD namespace of SSP 1.0.
pub const NS_SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
/// The common namespace of SSP 1.0.
pub const NS_SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
/// The parameter-values namespace of SSP 1.0.
pub const NS_SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
/// libcosim's annotation namespace (its fixed-step algorithm).
pub const NS_OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

/// The generation tool named in the files.
const TOOL: &str = "arm26 (src/master/ssp.rs)";

/// `s` with the five XML special characters escaped (for attribute values and text).
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c => out.push(c),
        }
    }
    out
}

/// A parameter value of an SSV file.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// `ssv:Real` (written with the shortest representation that reads back exactly).
    Real(f64),
    /// `ssv:Boolean`.
    Boolean(bool),
    /// `ssv:String`.
    String(String),
}

impl Value {
    /// The FMI type of the value.
    pub fn var_type(&self) -> VarType {
        match self {
            Value::Real(_) => VarType::Real,
            Value::Boolean(_) => VarType::Boolean,
            Value::String(_) => VarType::String,
        }
    }
}

/// An SSV parameter set: named values for one component.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParameterSet {
    /// Its name (`ssv:ParameterSet name`).
    pub name: String,
    /// (variable name, value), in order.
    pub parameters: Vec<(String, Value)>,
}

impl ParameterSet {
    /// An empty set called `name`.
    pub fn new(name: &str) -> Self {
        Self {
            name: name.into(),
            parameters: Vec::new(),
        }
    }

    /// Adds a Real.
    pub fn real(&mut self, name: impl Into<String>, v: f64) -> &mut Self {
        self.parameters.push((name.into(), Value::Real(v)));
        self
    }

    /// Adds a Boolean.
    pub fn boolean(&mut self, name: impl Into<String>, v: bool) -> &mut Self {
        self.parameters.push((name.into(), Value::Boolean(v)));
        self
    }

    /// Adds a String.
    pub fn string(&mut self, name: impl Into<String>, v: &str) -> &mut Self {
        self.parameters.push((name.into(), Value::String(v.into())));
        self
    }

    /// The value of `name`, if the set has it.
    pub fn get(&self, name: &str) -> Option<&Value> {
        self.parameters
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v)
    }

    /// The SSV file (`ssv:ParameterSet`, version 1.0). Refuses a duplicate name and a
    /// non-finite number, naming them.
    pub fn to_xml(&self) -> Result<String, String> {
        let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        let _ = writeln!(
            x,
            "<ssv:ParameterSet xmlns:ssv=\"{NS_SSV}\" xmlns:ssc=\"{NS_SSC}\" version=\"1.0\" name=\"{}\">",
            escape(&self.name)
        );
        x.push_str("  <ssv:Parameters>\n");
        for (k, (name, value)) in self.parameters.iter().enumerate() {
            if self.parameters[..k].iter().any(|(n, _)| n == name) {
                return Err(format!(
                    "parameter set {}: {name:?} is given twice",
                    self.name
                ));
            }
            let element = match value {
                Value::Real(v) if !v.is_finite() => {
                    return Err(format!(
                        "parameter set {}: {name} = {v} is not a finite number",
                        self.name
                    ))
                }
                Value::Real(v) => format!("<ssv:Real value=\"{}\"/>", csv_number(*v)),
                Value::Boolean(b) => format!("<ssv:Boolean value=\"{b}\"/>"),
                Value::String(s) => format!("<ssv:String value=\"{}\"/>", escape(s)),
            };
            let _ = writeln!(
                x,
                "    <ssv:Parameter name=\"{}\">{element}</ssv:Parameter>",
                escape(name)
            );
        }
        x.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
        Ok(x)
    }
}

/// The kind of a connector (SSP 1.0 `kind`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// `input`.
    Input,
    /// `output`.
    Output,
    /// `parameter`.
    Parameter,
}

impl Kind {
    fn as_str(self) -> &'static str {
        match self {
            Kind::Input => "input",
            Kind::Output => "output",
            Kind::Parameter => "parameter",
        }
    }
}

/// A connector of a component: an FMU variable named in the SSD.
#[derive(Debug, Clone, PartialEq)]
pub struct Connector {
    /// The FMU variable's name.
    pub name: String,
    /// Its kind (from the variable's causality).
    pub kind: Kind,
    /// Its type.
    pub ty: VarType,
}

/// A component: one FMU of the system, its connectors and its parameter set.
#[derive(Debug, Clone)]
pub struct Component {
    /// The element name (unique in the system).
    pub name: String,
    /// The FMU's file name inside `resources/`.
    pub fmu_file: String,
    /// The FMU archive.
    pub fmu: Vec<u8>,
    /// Its connectors.
    pub connectors: Vec<Connector>,
    /// Its parameter values (written as `resources/<name>.ssv`).
    pub parameters: ParameterSet,
}

/// The `modelDescription.xml` of an FMU archive, parsed.
pub fn fmu_description(fmu: &[u8], what: &str) -> Result<Description, String> {
    let mut zip = zip::ZipArchive::new(std::io::Cursor::new(fmu))
        .map_err(|e| format!("{what}: not an FMU archive: {e}"))?;
    let mut entry = zip
        .by_name("modelDescription.xml")
        .map_err(|e| format!("{what}: no modelDescription.xml: {e}"))?;
    if entry.size() > 64 << 20 {
        return Err(format!(
            "{what}: modelDescription.xml has {} bytes, more than 64 MiB",
            entry.size()
        ));
    }
    let mut xml = String::new();
    entry
        .read_to_string(&mut xml)
        .map_err(|e| format!("{what}: modelDescription.xml: {e}"))?;
    description::parse(&xml).map_err(|e| format!("{what}: modelDescription.xml: {e}"))
}

impl Component {
    /// A component for the FMU archive `fmu` (file `fmu_file` under `resources/`), with a
    /// connector for each of `connectors` and for each parameter of `parameters`, kinds and
    /// types read from the FMU's description. Refuses a name the FMU does not have, a
    /// parameter value of the wrong type and a value for an output.
    pub fn from_fmu(
        name: &str,
        fmu_file: &str,
        fmu: Vec<u8>,
        connectors: &[String],
        parameters: ParameterSet,
    ) -> Result<Self, String> {
        let what = format!("component {name} ({fmu_file})");
        let d = fmu_description(&fmu, &what)?;
        let lookup = |n: &str| -> Result<Connector, String> {
            let v = d
                .model_variables
                .variables
                .iter()
                .find(|v| v.name == n)
                .ok_or_else(|| format!("{what}: the FMU has no variable {n:?}"))?;
            let kind = match v.causality.as_deref() {
                Some("input") => Kind::Input,
                Some("output") => Kind::Output,
                Some("parameter") => Kind::Parameter,
                other => {
                    return Err(format!(
                        "{what}: {n} has causality {} and cannot be a connector",
                        other.unwrap_or("local")
                    ))
                }
            };
            let ty = v
                .var_type()
                .ok_or_else(|| format!("{what}: {n} has no type"))?;
            Ok(Connector {
                name: n.to_owned(),
                kind,
                ty,
            })
        };
        let mut list: Vec<Connector> = Vec::new();
        for n in connectors {
            let c = lookup(n)?;
            if !list.iter().any(|x| x.name == c.name) {
                list.push(c);
            }
        }
        for (n, value) in &parameters.parameters {
            let c = lookup(n)?;
            if c.kind == Kind::Output {
                return Err(format!(
                    "{what}: {n} is an output: the parameter set cannot give it a value"
                ));
            }
            if c.ty != value.var_type() {
                return Err(format!(
                    "{what}: {n} is of type {:?}, the parameter set gives a {:?}",
                    c.ty,
                    value.var_type()
                ));
            }
            if !list.iter().any(|x| x.name == c.name) {
                list.push(c);
            }
        }
        Ok(Self {
            name: name.into(),
            fmu_file: fmu_file.into(),
            fmu,
            connectors: list,
            parameters,
        })
    }

    fn connector(&self, name: &str) -> Option<&Connector> {
        self.connectors.iter().find(|c| c.name == name)
    }
}

/// A connection from an output of one component to an input of another.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    /// (element, connector) the value comes from.
    pub start: (String, String),
    /// (element, connector) it goes to.
    pub end: (String, String),
}

impl Connection {
    /// `from_element.from` → `to_element.to`.
    pub fn new(from_element: &str, from: &str, to_element: &str, to: &str) -> Self {
        Self {
            start: (from_element.into(), from.into()),
            end: (to_element.into(), to.into()),
        }
    }
}

/// A system: its components, their connections and the default experiment.
#[derive(Debug, Clone)]
pub struct System {
    /// Name of the SSD and its system.
    pub name: String,
    /// What it is (the SSD's `description`).
    pub description: String,
    /// The components.
    pub components: Vec<Component>,
    /// The connections.
    pub connections: Vec<Connection>,
    /// Stop time of the default experiment [s].
    pub stop_time: f64,
    /// Fixed communication step [s] (libcosim's `osp:FixedStepAlgorithm`).
    pub step: f64,
    /// Further files under `resources/` (name, bytes), e.g. a libcosim scenario.
    pub extra_resources: Vec<(String, Vec<u8>)>,
}

fn ssc_type(t: VarType) -> &'static str {
    match t {
        VarType::Real => "ssc:Real",
        VarType::Integer => "ssc:Integer",
        VarType::Boolean => "ssc:Boolean",
        VarType::String => "ssc:String",
    }
}

impl System {
    /// Checks the system: unique component names and resource files, every connection from
    /// an output to an input of the same type of two components, no input fed twice.
    pub fn check(&self) -> Result<(), String> {
        if !(self.stop_time.is_finite() && self.stop_time > 0.0) {
            return Err(format!(
                "system {}: stop time {} s must be > 0",
                self.name, self.stop_time
            ));
        }
        if !(self.step.is_finite() && self.step > 0.0 && self.step <= self.stop_time) {
            return Err(format!(
                "system {}: step {} s must be in (0, stop time {} s]",
                self.name, self.step, self.stop_time
            ));
        }
        let mut files: Vec<String> = Vec::new();
        for (k, c) in self.components.iter().enumerate() {
            if c.name.is_empty() || self.components[..k].iter().any(|o| o.name == c.name) {
                return Err(format!(
                    "system {}: component name {:?} is empty or not unique",
                    self.name, c.name
                ));
            }
            files.push(c.fmu_file.clone());
            files.push(format!("{}.ssv", c.name));
        }
        files.extend(self.extra_resources.iter().map(|(n, _)| n.clone()));
        for (k, f) in files.iter().enumerate() {
            let plain = !f.is_empty() && f != "." && f != ".." && !f.contains(['/', '\\']);
            if !plain || files[..k].contains(f) {
                return Err(format!(
                    "system {}: resource {f:?} is not a plain file name or not unique",
                    self.name
                ));
            }
        }
        for (k, c) in self.connections.iter().enumerate() {
            let end = |(e, n): &(String, String), want: Kind| -> Result<VarType, String> {
                let comp = self
                    .components
                    .iter()
                    .find(|x| &x.name == e)
                    .ok_or_else(|| format!("system {}: no component {e:?}", self.name))?;
                let con = comp.connector(n).ok_or_else(|| {
                    format!("system {}: component {e} has no connector {n:?}", self.name)
                })?;
                if con.kind != want {
                    return Err(format!(
                        "system {}: {e}.{n} is a {} connector, a connection needs an {}",
                        self.name,
                        con.kind.as_str(),
                        want.as_str()
                    ));
                }
                Ok(con.ty)
            };
            let (a, b) = (end(&c.start, Kind::Output)?, end(&c.end, Kind::Input)?);
            if a != b {
                return Err(format!(
                    "system {}: {}.{} ({a:?}) → {}.{} ({b:?}): the types differ",
                    self.name, c.start.0, c.start.1, c.end.0, c.end.1
                ));
            }
            if c.start.0 == c.end.0 {
                return Err(format!(
                    "system {}: {}.{} → {}: a component connected to itself",
                    self.name, c.start.0, c.start.1, c.end.1
                ));
            }
            if self.connections[..k].iter().any(|o| o.end == c.end) {
                return Err(format!(
                    "system {}: input {}.{} is connected twice",
                    self.name, c.end.0, c.end.1
                ));
            }
        }
        Ok(())
    }

    /// The SSD file (`SystemStructure.ssd`), after [`System::check`].
    pub fn to_ssd(&self) -> Result<String, String> {
        self.check()?;
        let mut x = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        let _ = writeln!(
            x,
            "<ssd:SystemStructureDescription xmlns:ssd=\"{NS_SSD}\" xmlns:ssc=\"{NS_SSC}\" xmlns:ssv=\"{NS_SSV}\" xmlns:osp=\"{NS_OSP}\" version=\"1.0\" name=\"{}\" description=\"{}\" generationTool=\"{}\">",
            escape(&self.name),
            escape(&self.description),
            escape(TOOL)
        );
        let _ = writeln!(x, "  <ssd:System name=\"{}\">", escape(&self.name));
        x.push_str("    <ssd:Elements>\n");
        for c in &self.components {
            let _ = writeln!(
                x,
                "      <ssd:Component name=\"{}\" type=\"application/x-fmu-sharedlibrary\" source=\"resources/{}\">",
                escape(&c.name),
                escape(&c.fmu_file)
            );
            x.push_str("        <ssd:Connectors>\n");
            for k in &c.connectors {
                let _ = writeln!(
                    x,
                    "          <ssd:Connector name=\"{}\" kind=\"{}\"><{}/></ssd:Connector>",
                    escape(&k.name),
                    k.kind.as_str(),
                    ssc_type(k.ty)
                );
            }
            x.push_str("        </ssd:Connectors>\n");
            if !c.parameters.parameters.is_empty() {
                let _ = writeln!(
                    x,
                    "        <ssd:ParameterBindings>\n          <ssd:ParameterBinding type=\"application/x-ssp-parameter-set\" source=\"resources/{}.ssv\"/>\n        </ssd:ParameterBindings>",
                    escape(&c.name)
                );
            }
            x.push_str("      </ssd:Component>\n");
        }
        x.push_str("    </ssd:Elements>\n    <ssd:Connections>\n");
        for c in &self.connections {
            let _ = writeln!(
                x,
                "      <ssd:Connection startElement=\"{}\" startConnector=\"{}\" endElement=\"{}\" endConnector=\"{}\"/>",
                escape(&c.start.0),
                escape(&c.start.1),
                escape(&c.end.0),
                escape(&c.end.1)
            );
        }
        x.push_str("    </ssd:Connections>\n  </ssd:System>\n");
        let _ = writeln!(
            x,
            "  <ssd:DefaultExperiment startTime=\"0\" stopTime=\"{}\">\n    <ssd:Annotations>\n      <ssc:Annotation type=\"com.opensimulationplatform\">\n        <osp:Algorithm><osp:FixedStepAlgorithm baseStepSize=\"{}\"/></osp:Algorithm>\n      </ssc:Annotation>\n    </ssd:Annotations>\n  </ssd:DefaultExperiment>",
            self.stop_time, self.step
        );
        x.push_str("</ssd:SystemStructureDescription>\n");
        Ok(x)
    }

    /// The archive entries of the `.ssp`: `SystemStructure.ssd`, then per component its FMU
    /// and (if it has parameters) `<name>.ssv` under `resources/`, then the extra resources.
    pub fn entries(&self) -> Result<Vec<(String, Vec<u8>)>, String> {
        let mut e = vec![(
            "SystemStructure.ssd".to_owned(),
            self.to_ssd()?.into_bytes(),
        )];
        for c in &self.components {
            e.push((format!("resources/{}", c.fmu_file), c.fmu.clone()));
            if !c.parameters.parameters.is_empty() {
                e.push((
                    format!("resources/{}.ssv", c.name),
                    c.parameters.to_xml()?.into_bytes(),
                ));
            }
        }
        for (n, b) in &self.extra_resources {
            e.push((format!("resources/{n}"), b.clone()));
        }
        Ok(e)
    }
}

/// Writes the `.ssp` archive of `system` to `out` (atomically, creating its folder).
pub fn write_ssp(system: &System, out: &Path) -> Result<(), String> {
    let entries = system.entries()?;
    let refs: Vec<(&str, &[u8])> = entries
        .iter()
        .map(|(n, b)| (n.as_str(), b.as_slice()))
        .collect();
    crate::master::fmu::package::write_archive(out, &refs)
}

/// The elbow exoskeleton of `examples/exoskeleton/couple.rs`: stiffness k [N m/rad].
pub const EXO_STIFFNESS: f64 = 2.0;
/// Its damping b [N m s/rad].
pub const EXO_DAMPING: f64 = 0.2;
/// The torque pulse of `examples/exoskeleton/couple.rs`: −5 N m for 37.5 ms from 0.2 s.
pub const EXO_PULSE: Impulse = Impulse {
    start: 0.2,
    duration: 0.0375,
    torque: -5.0,
};

/// The control setting as the FMUs of the SSPs run it: the reference flexion of
/// `params/control.json`, its open loop, the 50 ms reflex and the spindle reference of
/// the master's fixed-grid run.
#[derive(Debug, Clone)]
pub struct Setting {
    /// The control setting.
    pub params: ControlParams,
    /// The flexion's triphasic open loop (equilibria through Arm26.fmu).
    pub open: Triphasic,
    /// kp, kd and the long delay of the control setting.
    pub gains: ReflexGains,
    /// l_CE,opt of Arm26.fmu's muscles [m].
    pub l_opt: [f64; N_MUSCLES],
    /// λ, λ̇ on the grid: the master's open-loop run of the flexion on the fixed grid.
    pub reference: Arc<SpindleReference>,
}

/// The l_CE,opt parameters of an Arm26 instance with its defaults [m].
pub fn optimal_lengths(arm: &Arc<Fmu>) -> Result<[f64; N_MUSCLES], MasterError> {
    let vrs = MUSCLE_NAMES
        .iter()
        .map(|m| arm.real(&format!("{m}.l_CE_opt")))
        .collect::<Result<Vec<_>, _>>()?;
    let mut inst = arm.instantiate("l_CE_opt", false, false)?;
    inst.setup_experiment(None, 0.0, None)?;
    inst.enter_initialization_mode()?;
    inst.exit_initialization_mode()?;
    let mut l = [0.0; N_MUSCLES];
    inst.get_real(&vrs, &mut l)?;
    inst.terminate()?;
    Ok(l)
}

impl Setting {
    /// Computes the setting through `arm` (Arm26.fmu): the flexion's equilibria and open
    /// loop, then the master's open-loop run of it on the fixed grid, whose fibre lengths
    /// and velocities are the reference.
    pub fn compute(arm: &Arc<Fmu>, params: &ControlParams) -> Result<Self, MasterError> {
        params.check().map_err(MasterError::Config)?;
        let open = open_loop(arm, &params.flexion, params.robot_inertia)?;
        let gains = ReflexGains {
            kp: params.reflex.kp,
            kd: params.reflex.kd,
            delay: params.reflex.long_delay,
        };
        let mut s = Self {
            params: params.clone(),
            open,
            gains,
            l_opt: optimal_lengths(arm)?,
            reference: Arc::new(SpindleReference::default()),
        };
        let r = cosim::run(arm, &s.run_spec("reference", false))?;
        s.reference = Arc::new(r.spindle);
        Ok(s)
    }

    /// The master's run of the flexion on the fixed grid: `closed` with the 50 ms reflex
    /// against [`Setting::reference`] (the experiment of [`arm_controller`]), else the
    /// open loop alone.
    pub fn run_spec(&self, name: &str, closed: bool) -> RunSpec {
        let p = &self.params;
        RunSpec {
            fixed_grid: true,
            record_geometry: false,
            reflex: closed.then(|| (self.gains, self.reference.clone())),
            ..movement_spec(p, &p.flexion, self.open, name)
        }
    }

    /// The direction of the flexion (+1 flexion, −1 extension), for the criteria.
    pub fn sign(&self) -> f64 {
        (self.params.flexion.end_deg - self.params.flexion.start_deg).signum()
    }

    /// `resources/reference.csv` of Controller.fmu: `time`, the six l_CE and the six v_CE
    /// (SI units), one row per grid point k at k·dt, every number written so that it reads
    /// back exactly.
    pub fn reference_csv(&self) -> String {
        let mut s = String::from("time");
        for f in ["l_CE", "v_CE"] {
            for m in MUSCLE_NAMES {
                let _ = write!(s, ",{m}.{f}");
            }
        }
        s.push('\n');
        let r = &self.reference;
        for (k, (l, v)) in r.lambda.iter().zip(&r.lambda_dot).enumerate() {
            s.push_str(&csv_number(k as f64 * self.params.dt));
            for x in l.iter().chain(v) {
                let _ = write!(s, ",{}", csv_number(*x));
            }
            s.push('\n');
        }
        s
    }

    /// Controller.fmu's parameter values: the open loop, the reflex (kp, kd, 50 ms),
    /// l_CE,opt and the reference file.
    pub fn controller_parameters(&self) -> ParameterSet {
        let o = &self.open;
        let mut p = ParameterSet::new("controller");
        for (i, m) in MUSCLE_NAMES.iter().enumerate() {
            p.real(format!("{m}.u0"), o.u0[i])
                .real(format!("{m}.u_dec"), o.u_dec[i])
                .real(format!("{m}.u_final"), o.u_final[i])
                .boolean(format!("{m}.agonist"), o.agonists[i])
                .boolean(format!("{m}.involved"), o.involved[i])
                .real(format!("{m}.l_CE_opt"), self.l_opt[i]);
        }
        p.real("u_acc", o.u_acc)
            .real("u_min", o.u_min)
            .real("t1", o.t1)
            .real("t2", o.t2)
            .real("kp", self.gains.kp)
            .real("kd", self.gains.kd)
            .real("delay", self.gains.delay)
            .string("reference", "reference.csv");
        p
    }

    /// Arm26.fmu's values for the run: the start angle, the integrator tolerance of the
    /// master's runs, the robot's inertia (plus `extra_inertia`) and damping, the constant
    /// elbow torque, and the start stimulations u0 (so the arm starts in its equilibrium
    /// also in a tool that does not pass the controller's outputs in initialization mode).
    pub fn arm_parameters(&self, extra_inertia: f64) -> ParameterSet {
        let p = &self.params;
        let mut s = ParameterSet::new("arm");
        s.real("elbow.initial_angle", p.flexion.start_deg.to_radians())
            .real("tolerance", cosim::EXPERIMENT_TOLERANCE)
            .boolean("muscles_active", true)
            .real("elbow.extra_inertia", p.robot_inertia + extra_inertia)
            .real("elbow.extra_damping", p.robot_damping)
            .real("elbow.external_torque", p.flexion.constant_torque);
        for (m, u) in MUSCLE_NAMES.iter().zip(self.open.u0) {
            s.real(format!("{m}.u"), u);
        }
        s
    }
}

/// The arm's and the controller's connectors and connections: the controller's `<m>.u` →
/// the arm's `<m>.u`, the arm's `<m>.l_CE`, `<m>.v_CE` → the controller's.
fn controller_links() -> (Vec<String>, Vec<String>, Vec<Connection>) {
    let mut arm = vec![
        "elbow.angle".to_owned(),
        "elbow.velocity".to_owned(),
        "elbow.acceleration".to_owned(),
    ];
    let mut ctrl = Vec::new();
    let mut links = Vec::new();
    for m in MUSCLE_NAMES {
        for f in ["u_open", "u_closed"] {
            ctrl.push(format!("{m}.{f}"));
        }
        let u = format!("{m}.u");
        links.push(Connection::new("controller", &u, "arm", &u));
        for f in ["l_CE", "v_CE"] {
            let n = format!("{m}.{f}");
            links.push(Connection::new("arm", &n, "controller", &n));
        }
    }
    for c in &links {
        let (own, theirs) = if c.start.0 == "arm" {
            (&mut arm, &mut ctrl)
        } else {
            (&mut ctrl, &mut arm)
        };
        own.push(c.start.1.clone());
        theirs.push(c.end.1.clone());
    }
    (arm, ctrl, links)
}

/// The FMU archives of a system: Arm26.fmu, Controller.fmu (with the setting's reference)
/// and, for [`arm_controller_exoskeleton`], Exoskeleton.fmu.
#[derive(Debug, Clone)]
pub struct Fmus {
    /// Arm26.fmu.
    pub arm: Vec<u8>,
    /// Controller.fmu, whose `resources/reference.csv` is [`Setting::reference_csv`].
    pub controller: Vec<u8>,
    /// Exoskeleton.fmu.
    pub exoskeleton: Option<Vec<u8>>,
}

/// Arm26 + Controller: the control setting's reference flexion with the 50 ms spindle
/// reflex on the fixed grid (the master's [`Setting::run_spec`] `closed`).
pub fn arm_controller(s: &Setting, fmus: &Fmus) -> Result<System, String> {
    let (arm_c, ctrl_c, links) = controller_links();
    let p = &s.params;
    Ok(System {
        name: "Arm26_Controller".into(),
        description: format!(
            "Arm26 driven by the neural controller of Stollenmaier, Ilg & Haeufle (2020): the reference flexion {} -> {} deg of the control setting, triphasic open loop plus the {} ms spindle reflex (kp {}, kd {} s) against the reference of the master's fixed-grid run, communication step {} s",
            p.flexion.start_deg, p.flexion.end_deg, s.gains.delay * 1e3, s.gains.kp, s.gains.kd, p.dt
        ),
        components: vec![
            Component::from_fmu("arm", "Arm26.fmu", fmus.arm.clone(), &arm_c, s.arm_parameters(0.0))?,
            Component::from_fmu(
                "controller",
                "Controller.fmu",
                fmus.controller.clone(),
                &ctrl_c,
                s.controller_parameters(),
            )?,
        ],
        connections: links,
        stop_time: p.duration,
        step: p.dt,
        extra_resources: Vec::new(),
    })
}

/// The grid times [s] at which a pulse sampled at the grid points (as the master's fixed
/// grid does: on at t_k ∈ [start, start + duration)) switches on and off, rounded to whole
/// nanoseconds (libcosim's clock).
pub fn pulse_grid_times(pulse: &Impulse, dt: f64) -> (f64, f64) {
    let first = |t: f64| (((t - 1e-12) / dt).ceil() * dt * 1e9).round() / 1e9;
    (first(pulse.start), first(pulse.start + pulse.duration))
}

/// A libcosim scenario adding `pulse` to the `model`'s `elbow.external_torque` (action
/// `bias`) from its first grid point on and removing it (`reset`) at the first grid point
/// after it, for a run of `duration`.
pub fn pulse_scenario(model: &str, pulse: &Impulse, dt: f64, duration: f64) -> String {
    let (on, off) = pulse_grid_times(pulse, dt);
    let v = serde_json::json!({
        "description": format!(
            "torque pulse of {} N m on {model}'s elbow.external_torque, on the {} s grid from {on} s to {off} s (the pulse of examples/exoskeleton/couple.rs, {} ms from {} s)",
            pulse.torque, dt, pulse.duration * 1e3, pulse.start
        ),
        "events": [
            {"time": on, "model": model, "variable": "elbow.external_torque", "action": "bias", "value": pulse.torque},
            {"time": off, "model": model, "variable": "elbow.external_torque", "action": "reset"}
        ],
        "end": duration
    });
    serde_json::to_string_pretty(&v).unwrap_or_default() + "\n"
}

/// Arm26 + Controller + Exoskeleton: [`arm_controller`] with the elbow exoskeleton of
/// `examples/exoskeleton` attached (stiffness [`EXO_STIFFNESS`], damping [`EXO_DAMPING`],
/// reference angle the flexion's final angle; the arm's `elbow.angle`, `elbow.velocity` →
/// the exoskeleton's `arm.angle`, `arm.velocity`, its `interaction_torque` → the arm's
/// `elbow.external_torque`) and the pulse [`EXO_PULSE`] as a libcosim scenario.
pub fn arm_controller_exoskeleton(s: &Setting, fmus: &Fmus) -> Result<System, String> {
    let exo_fmu = fmus
        .exoskeleton
        .clone()
        .ok_or("the exoskeleton system needs Exoskeleton.fmu")?;
    let mut sys = arm_controller(s, fmus)?;
    let p = &s.params;
    sys.name = "Arm26_Controller_Exoskeleton".into();
    sys.description = format!(
        "{}; with the elbow exoskeleton (stiffness {EXO_STIFFNESS} N m/rad, damping {EXO_DAMPING} N m s/rad, reference angle {} deg) and a {} N m pulse for {} ms from {} s (resources/pulse_scenario.json, a libcosim scenario: SSP has no signal sources)",
        sys.description,
        p.flexion.end_deg,
        EXO_PULSE.torque,
        EXO_PULSE.duration * 1e3,
        EXO_PULSE.start
    );
    let links = [
        ("arm", "elbow.angle", "exoskeleton", "arm.angle"),
        ("arm", "elbow.velocity", "exoskeleton", "arm.velocity"),
        (
            "exoskeleton",
            "interaction_torque",
            "arm",
            "elbow.external_torque",
        ),
    ];
    let mut exo_params = ParameterSet::new("exoskeleton");
    exo_params
        .real("stiffness", EXO_STIFFNESS)
        .real("damping", EXO_DAMPING)
        .real("reference_angle", p.flexion.end_deg.to_radians());
    let exo_connectors: Vec<String> = links
        .iter()
        .flat_map(|(a, x, b, y)| [(*a, *x), (*b, *y)])
        .filter(|(e, _)| *e == "exoskeleton")
        .map(|(_, n)| n.to_owned())
        .collect();
    sys.components.push(Component::from_fmu(
        "exoskeleton",
        "Exoskeleton.fmu",
        exo_fmu,
        &exo_connectors,
        exo_params,
    )?);
    sys.connections
        .extend(links.iter().map(|(a, x, b, y)| Connection::new(a, x, b, y)));
    sys.extra_resources.push((
        "pulse_scenario.json".into(),
        pulse_scenario("arm", &EXO_PULSE, p.dt, p.duration).into_bytes(),
    ));
    Ok(sys)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::master::fmu::package;

    /// A fake FMU archive holding only `xml` as its description.
    fn fmu_with(xml: &str) -> Vec<u8> {
        package::archive_bytes(
            Path::new("test.fmu"),
            &[("modelDescription.xml", xml.as_bytes())],
        )
        .expect("archive")
    }

    /// The well-formed document's elements (qualified names), in order, with their
    /// attributes, read by an independent XML parser.
    fn elements(xml: &str) -> Vec<(String, Vec<(String, String)>)> {
        let mut out = Vec::new();
        for e in xml::reader::EventReader::new(xml.as_bytes()) {
            match e.expect("well-formed XML") {
                xml::reader::XmlEvent::StartElement {
                    name, attributes, ..
                } => out.push((
                    format!("{}:{}", name.prefix.unwrap_or_default(), name.local_name),
                    attributes
                        .into_iter()
                        .map(|a| (a.name.local_name, a.value))
                        .collect(),
                )),
                _ => continue,
            }
        }
        out
    }

    fn attr<'a>(e: &'a (String, Vec<(String, String)>), k: &str) -> Option<&'a str> {
        e.1.iter().find(|(n, _)| n == k).map(|(_, v)| v.as_str())
    }

    #[test]
    fn parameter_sets_are_well_formed_and_exact() {
        let mut p = ParameterSet::new("a <&> \"b\"");
        p.real("x", 0.1 + 0.2)
            .real("tiny", 1e-300)
            .boolean("flag", false)
            .string("file", "r&d.csv");
        let x = p.to_xml().expect("xml");
        let e = elements(&x);
        assert_eq!(e[0].0, "ssv:ParameterSet");
        assert_eq!(attr(&e[0], "name"), Some("a <&> \"b\""));
        assert_eq!(attr(&e[0], "version"), Some("1.0"));
        let reals: Vec<f64> = e
            .iter()
            .filter(|x| x.0 == "ssv:Real")
            .map(|x| attr(x, "value").expect("value").parse().expect("number"))
            .collect();
        assert_eq!(reals, [0.1 + 0.2, 1e-300]);
        assert!(e
            .iter()
            .any(|x| x.0 == "ssv:Boolean" && attr(x, "value") == Some("false")));
        assert!(e
            .iter()
            .any(|x| x.0 == "ssv:String" && attr(x, "value") == Some("r&d.csv")));
        p.real("x", 2.0);
        assert!(p
            .to_xml()
            .expect_err("duplicate")
            .contains("\"x\" is given twice"));
        let mut bad = ParameterSet::new("n");
        bad.real("y", f64::NAN);
        assert!(bad.to_xml().expect_err("NaN").contains("y = NaN"));
    }

    #[test]
    fn ssd_connectors_come_from_the_fmus_and_connections_are_checked() {
        let arm = fmu_with(package::MODEL_DESCRIPTION);
        let ctrl = fmu_with(package::CONTROLLER_MODEL_DESCRIPTION);
        let (arm_c, ctrl_c, links) = controller_links();
        let mut arm_p = ParameterSet::new("arm");
        arm_p
            .real("elbow.initial_angle", 1.0)
            .boolean("muscles_active", true);
        let mut ctrl_p = ParameterSet::new("controller");
        ctrl_p.real("kp", 0.3).string("reference", "reference.csv");
        let sys = System {
            name: "S".into(),
            description: "test".into(),
            components: vec![
                Component::from_fmu("arm", "Arm26.fmu", arm.clone(), &arm_c, arm_p.clone())
                    .expect("arm"),
                Component::from_fmu(
                    "controller",
                    "Controller.fmu",
                    ctrl.clone(),
                    &ctrl_c,
                    ctrl_p,
                )
                .expect("controller"),
            ],
            connections: links.clone(),
            stop_time: 1.0,
            step: 0.001,
            extra_resources: vec![],
        };
        let ssd = sys.to_ssd().expect("ssd");
        let e = elements(&ssd);
        assert_eq!(e[0].0, "ssd:SystemStructureDescription");
        assert_eq!(attr(&e[0], "version"), Some("1.0"));
        let comps: Vec<_> = e.iter().filter(|x| x.0 == "ssd:Component").collect();
        assert_eq!(comps.len(), 2);
        assert_eq!(attr(comps[0], "source"), Some("resources/Arm26.fmu"));
        let conns = e.iter().filter(|x| x.0 == "ssd:Connection").count();
        assert_eq!(conns, 3 * N_MUSCLES);
        // kinds from the descriptions: the arm's l_CE is an output, the controller's an input
        let kind = |comp: &str, name: &str| {
            let c = sys
                .components
                .iter()
                .find(|c| c.name == comp)
                .expect("comp");
            c.connector(name).map(|k| (k.kind, k.ty))
        };
        assert_eq!(
            kind("arm", "Elbow_flexor.l_CE"),
            Some((Kind::Output, VarType::Real))
        );
        assert_eq!(
            kind("controller", "Elbow_flexor.l_CE"),
            Some((Kind::Input, VarType::Real))
        );
        assert_eq!(
            kind("arm", "muscles_active"),
            Some((Kind::Parameter, VarType::Boolean))
        );
        assert_eq!(
            kind("controller", "reference"),
            Some((Kind::Parameter, VarType::String))
        );
        assert!(e
            .iter()
            .any(|x| x.0 == "osp:FixedStepAlgorithm" && attr(x, "baseStepSize") == Some("0.001")));
        let names: Vec<String> = sys
            .entries()
            .expect("entries")
            .into_iter()
            .map(|(n, _)| n)
            .collect();
        assert_eq!(
            names,
            [
                "SystemStructure.ssd",
                "resources/Arm26.fmu",
                "resources/arm.ssv",
                "resources/Controller.fmu",
                "resources/controller.ssv"
            ]
        );

        // a wrong name, a wrong type, an output given a value, a miswired connection
        let no = Component::from_fmu(
            "arm",
            "Arm26.fmu",
            arm.clone(),
            &["elbow.angel".into()],
            ParameterSet::new("a"),
        );
        assert!(no
            .expect_err("misspelled")
            .contains("no variable \"elbow.angel\""));
        let mut wrong = ParameterSet::new("a");
        wrong.real("muscles_active", 1.0);
        let w = Component::from_fmu("arm", "Arm26.fmu", arm.clone(), &[], wrong);
        assert!(w
            .expect_err("type")
            .contains("muscles_active is of type Boolean"));
        let mut out = ParameterSet::new("a");
        out.real("elbow.angle", 1.0);
        let o = Component::from_fmu("arm", "Arm26.fmu", arm.clone(), &[], out);
        assert!(o.expect_err("output").contains("elbow.angle is an output"));
        let mut twisted = sys.clone();
        twisted.connections[0] =
            Connection::new("arm", "Elbow_flexor.u", "controller", "Elbow_flexor.u");
        let t = twisted.check().expect_err("input as start");
        assert!(t.contains("arm.Elbow_flexor.u is a input connector"), "{t}");
        let mut twice = sys.clone();
        twice.connections.push(links[0].clone());
        assert!(twice
            .check()
            .expect_err("twice")
            .contains("connected twice"));
        let mut same = sys.clone();
        same.components[1].name = "arm".into();
        assert!(same.check().expect_err("names").contains("not unique"));
    }

    #[test]
    fn the_pulse_switches_on_the_grid_points_the_master_samples() {
        let dt = 0.001;
        let (on, off) = pulse_grid_times(&EXO_PULSE, dt);
        assert_eq!((on, off), (0.2, 0.238));
        // the master's test at the grid points (cosim::run)
        let live = |t: f64| {
            (EXO_PULSE.start - 1e-12..EXO_PULSE.start + EXO_PULSE.duration - 1e-12).contains(&t)
        };
        for k in 0..1000 {
            let t = k as f64 * dt;
            assert_eq!(live(t), t >= on - 1e-12 && t < off - 1e-12, "t = {t}");
        }
        let j: serde_json::Value =
            serde_json::from_str(&pulse_scenario("arm", &EXO_PULSE, dt, 1.0)).expect("json");
        assert_eq!(j["events"][0]["action"], "bias");
        assert_eq!(j["events"][0]["value"], -5.0);
        assert_eq!(j["events"][1]["action"], "reset");
        assert_eq!(j["events"][1]["time"], off);
    }
}
