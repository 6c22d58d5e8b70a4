//! # Controller.fmu
//!
//! The neural controller of Stollenmaier, Ilg & Haeufle (2020), Figure 1, as an FMI 2.0
//! Co-Simulation FMU on the `fmi2-export` crate: the triphasic open loop (paper eq. 2)
//! plus the delayed muscle-spindle reflex (eq. 4), u = clip(u_open + u_closed, 0, 1)
//! (eq. 1), for the six muscles of Arm26. This crate is the `cdylib` that ships as
//! `binaries/<platform>/Controller.so` (cargo builds it as `libcontroller.so`); the
//! arithmetic is the model crate's ([`Triphasic`], [`SpindleReflex`], [`total`]), called
//! in the order of the master's co-simulation loop (`arm26::master::cosim::run`), so a
//! run through this FMU gives the master's stimulations bit for bit.
//!
//! ## Variables
//!
//! Muscles `<m>` are Arm26's, in its order: Shoulder_Anteversion, Shoulder_Retroversion,
//! Elbow_flexor, Elbow_extensor, biart_flexor, biart_extensor.
//!
//! - inputs: `<m>.l_CE` [m] and `<m>.v_CE` [m/s], the measured fibre lengths and
//!   velocities (connect Arm26's outputs of the same names); start values l_CE,opt and 0.
//! - outputs: `<m>.u` [1] = clip(u_open + u_closed, 0, 1) (connect Arm26's inputs
//!   `<m>.u`), and for analysis `<m>.u_open` and `<m>.u_closed` [1]. No output depends on
//!   the current inputs (no direct feedthrough): every output has `dependencies=""` in
//!   `<Outputs>`; in `<InitialUnknowns>` `<m>.u` and `<m>.u_open` depend on the parameter
//!   `<m>.u0` only, `<m>.u_closed` on nothing.
//! - parameters (fixed: settable before and in initialization mode), the open loop
//!   exactly as [`Triphasic`] holds it: per muscle `<m>.u0`, `<m>.u_dec`, `<m>.u_final`
//!   (Real in [0, 1]), `<m>.agonist`, `<m>.involved` (Boolean); `u_acc`, `u_min` [1],
//!   `t1`, `t2` [s]; the onset is the model crate's constant
//!   [`ONSET`](arm26_model::control::triphasic::ONSET) = 0.1 s. The reflex: `kp` [1], `kd`
//!   [s], `delay` [s] in [0, 1 s], `<m>.l_CE_opt` [m]; and the String `reference`, a CSV
//!   file inside the FMU's `resources/` folder (default `reference.csv`; format in
//!   [`reference`](mod@reference)).
//! - no `time` variable: it is implicit (FMI 2.0 §2.2.7); fmi2GetRealStatus gives t_k = k h.
//!
//! Defaults: the open loop of the model crate's reference flexion (`arm26::reference`:
//! u0 its hold phase, u_acc = 0.12 for the agonists Elbow_flexor and biart_flexor, u_min =
//! 0.005, t1 = 0.2 s, u_dec its braking phase, t2 = 0.7 s, u_final its final hold; the
//! shoulder's two muscles not involved), so Controller with its defaults drives Arm26 with
//! the reference flexion's stimulation (from Arm26's default start, its hold phase); kp = kd = 0 (pure open loop: no reference file needed), delay =
//! 50 ms (the paper's long delay), l_CE,opt the model's parameters (Arm26's defaults).
//!
//! ## Timing
//!
//! On a fixed grid with step h (fixed by the first fmi2DoStep; from t = 0:
//! fmi2SetupExperiment refuses another start time): at communication point k, after k
//! steps, t_k = k h (the step count times h, not an accumulated time) and
//!
//! ```text
//! u_open(t_k)   = Triphasic::open_loop(k as f64 * h)
//! u_closed(t_k) = (kp (l_CE − λ) + kd (v_CE − λ̇)) / l_CE,opt   of grid point k − δ/h,  0 while k < δ/h
//! u(t_k)        = total(u_open, u_closed)
//! ```
//!
//! The inputs set at point k enter the spindle error of point k in the fmi2DoStep that
//! starts at t_k, with λ, λ̇ of the reference's row k (past its last row: error 0, as the
//! master does, with one fmi2Warning). This is the master's loop, which at point k pushes
//! the error of point k and reads its reflex's feedback (the error of point k − δ/h): for
//! δ/h ≥ 1 both use the error of point k − δ/h. In initialization mode and at t = 0 the
//! outputs are u_open(0) = u0 and u_closed = 0, so an importer that sets Arm26's inputs
//! from them in initialization mode starts Arm26 in the right state.
//!
//! The delay is exact on the grid: the delay line is a ring buffer of δ/h errors built
//! at the first fmi2DoStep. With kp or kd ≠ 0, fmi2DoStep refuses (fmi2Error, a log line
//! with the values, the instance unchanged) a step h that does not divide the delay
//! (|δ/h rounded · h − δ| > 1e-9 s), a delay shorter than one step (δ/h = 0 would be
//! direct feedthrough), and a reference whose row k is not at k h. Always refused: a later
//! step of another size, a currentCommunicationPoint that is not the instance's time
//! (both within a relative 1e-9) and a step past the stop time.
//! `canHandleVariableCommunicationStepSize="false"`. Put t1 and t2 on the grid: the open
//! loop is sampled at the grid points only.
//!
//! With kp or kd ≠ 0, fmi2ExitInitializationMode reads the reference and returns
//! fmi2Error with a log line naming the file and the problem (line, column) when it is
//! missing, larger than 64 MiB or malformed (a wrong header, a short row, a number that
//! is not one or not finite, a first time other than 0, times not increasing).
//!
//! FMU states (get, set, serialize) hold everything, the delay line and the reference
//! included ([`snapshot`]); fmi2Reset returns to the defaults.
//!
//! ## Modules
//!
//! - [`variables`]: the one variable table (static data), its value references and the
//!   parameter and input types with their defaults;
//! - [`description`]: `modelDescription.xml` and the GUID from the table (committed at
//!   `crates/controller-fmu/fmu/modelDescription.xml`, checked by a drift test);
//! - [`reference`](mod@reference): the reference file;
//! - [`instance`]: the run on the grid;
//! - [`snapshot`]: the payload of a serialized FMU state.

pub mod description;
pub mod instance;
pub mod reference;
pub mod snapshot;
pub mod variables;

#[cfg(test)]
mod generated;

#[cfg(doc)]
use arm26_model::control::{reflex::total, SpindleReflex, Triphasic};

use fmi2_export::{Category, Context, FmiError, FmiResult, Slave, State, FMI2_OK, FMI2_WARNING};
use instance::{Core, Stepped};
use std::ffi::{CStr, CString};
use variables::{admissible, bool_slot, lookup, real_slot, Causality, Slot, Type, Variable};

pub use description::{guid, model_description_xml};

/// The model identifier: the binary is `binaries/<platform>/Controller.so`.
pub const MODEL_IDENTIFIER: &str = "Controller";

/// One instance: the saved state and the resource location of fmi2Instantiate.
pub struct Controller {
    core: Core,
    resources: Option<String>,
}

/// A refusal with `text`.
fn refuse<T>(text: impl Into<String>) -> Result<T, FmiError> {
    Err(FmiError::error(text))
}

/// The variable of type `ty` at `vr`.
fn variable(vr: u32, ty: Type) -> Result<Variable, FmiError> {
    lookup(vr, ty).map_or_else(
        || refuse(format!("unknown {ty:?} value reference {vr}")),
        Ok,
    )
}

/// Whether `v` may be set in `state`: inputs always (the state machine allows the call),
/// parameters before step mode.
fn settable(v: &Variable, state: State) -> Result<(), FmiError> {
    match v.group.causality {
        Causality::Input => Ok(()),
        Causality::Parameter
            if matches!(state, State::Instantiated | State::InitializationMode) =>
        {
            Ok(())
        }
        Causality::Parameter => refuse(format!(
            "{} is a fixed parameter: it can only be set before fmi2ExitInitializationMode (state {state:?})",
            v.name()
        )),
        _ => refuse(format!(
            "{} (value reference {}) is not an input or parameter and cannot be set",
            v.name(),
            v.vr()
        )),
    }
}

impl Slave for Controller {
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const STATE_MAGIC: [u8; 8] = snapshot::MAGIC;
    const STATE_VERSION: u32 = snapshot::VERSION;
    type Saved = Core;

    fn guid() -> &'static str {
        guid()
    }

    fn instantiate(_name: &str, resources: Option<&str>) -> Result<Self, String> {
        Ok(Controller {
            core: Core::default(),
            resources: resources.map(str::to_owned),
        })
    }

    fn reset(&mut self) {
        self.core = Core::default();
    }

    fn setup_experiment(
        &mut self,
        _cx: &Context,
        _tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> FmiResult {
        self.core.setup(start, stop).map_err(FmiError::error)?;
        Ok(FMI2_OK)
    }

    fn exit_initialization_mode(&mut self, _cx: &Context) -> FmiResult {
        self.core
            .initialize(self.resources.as_deref())
            .map_err(FmiError::error)?;
        Ok(FMI2_OK)
    }

    fn get_real(&mut self, _cx: &Context, vr: u32) -> Result<f64, FmiError> {
        let v = variable(vr, Type::Real)?;
        let i = v.index();
        let c = &mut self.core;
        Ok(match v.group.slot {
            Slot::U => c.u()[i],
            Slot::UOpen => c.open()[i],
            Slot::UClosed => c.closed()[i],
            _ => match real_slot(&mut c.params, &mut c.inputs, &v) {
                Some(x) => *x,
                None => return refuse(format!("{} cannot be read", v.name())),
            },
        })
    }

    fn set_real(&mut self, cx: &Context, vr: u32, value: f64) -> FmiResult {
        let v = variable(vr, Type::Real)?;
        settable(&v, cx.state)?;
        admissible(&v, value).map_err(FmiError::error)?;
        let c = &mut self.core;
        match real_slot(&mut c.params, &mut c.inputs, &v) {
            Some(x) => *x = value,
            None => return refuse(format!("{} cannot be set", v.name())),
        }
        Ok(FMI2_OK)
    }

    fn get_boolean(&mut self, _cx: &Context, vr: u32) -> Result<bool, FmiError> {
        let v = variable(vr, Type::Boolean)?;
        bool_slot(&mut self.core.params, &v)
            .map(|b| *b)
            .map_or_else(|| refuse(format!("{} cannot be read", v.name())), Ok)
    }

    fn set_boolean(&mut self, cx: &Context, vr: u32, value: bool) -> FmiResult {
        let v = variable(vr, Type::Boolean)?;
        settable(&v, cx.state)?;
        match bool_slot(&mut self.core.params, &v) {
            Some(b) => *b = value,
            None => return refuse(format!("{} cannot be set", v.name())),
        }
        Ok(FMI2_OK)
    }

    fn get_string(&mut self, _cx: &Context, vr: u32) -> Result<&CStr, FmiError> {
        variable(vr, Type::String)?;
        Ok(self.core.params.reference.as_c_str())
    }

    fn set_string(&mut self, cx: &Context, vr: u32, value: Option<&str>) -> FmiResult {
        let v = variable(vr, Type::String)?;
        settable(&v, cx.state)?;
        let Some(text) = value else {
            return refuse(format!("{}: the value is NULL or not UTF-8", v.name()));
        };
        reference::check_name(text).map_err(FmiError::error)?;
        self.core.params.reference = CString::new(text)
            .map_err(|_| FmiError::error(format!("{}: the value holds a NUL byte", v.name())))?;
        Ok(FMI2_OK)
    }

    fn do_step(&mut self, cx: &Context, t: f64, h: f64) -> FmiResult {
        match self.core.step(t, h).map_err(FmiError::error)? {
            Stepped::Ok => Ok(FMI2_OK),
            Stepped::PastReference(text) => {
                cx.logger.log(
                    FMI2_WARNING,
                    Category::Warning,
                    &format!("fmi2DoStep: {text}"),
                );
                Ok(FMI2_WARNING)
            }
        }
    }

    fn time(&self) -> f64 {
        self.core.time()
    }

    fn save(&self) -> Core {
        self.core.clone()
    }

    fn restore(&mut self, saved: &Core) {
        self.core = saved.clone();
    }

    fn serialize(saved: &Core, out: &mut Vec<u8>) {
        snapshot::serialize(saved, out);
    }

    fn deserialize(&self, payload: &[u8], state: State) -> Result<Core, FmiError> {
        snapshot::deserialize(payload, state).map_err(FmiError::error)
    }
}

fmi2_export::export_fmi2!(Controller);
