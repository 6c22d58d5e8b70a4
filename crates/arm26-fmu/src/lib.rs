//! # Arm26.fmu
//!
//! The Arm26 plant (the `arm26` crate's `Simulation`) behind the 34 functions of FMI 2.0
//! Co-Simulation, on the `fmi2-export` crate. This crate is the `cdylib` that ships as
//! `binaries/<platform>/Arm26.so` (and that C programs link as `libarm26.so`); it depends
//! on the model and the export crate only.
//!
//! - [`variables`]: the one variable table, static data (value references in [`vr`]),
//!   from which get/set, [`model_description`], [`documentation`] and the header
//!   constants come;
//! - [`dependencies`]: what the outputs depend on (`<ModelStructure>`);
//! - [`instance`]: one instance (configuration, inputs, simulation);
//! - [`snapshot`]: the payload of a serialized FMU state.
//!
//! The generated `modelDescription.xml`, `documentation/index.html` and
//! `include/arm26.h` are committed at the repository root (`fmu/`, `include/`), and this
//! crate's tests fail when they drift from the table.

pub mod dependencies;
pub mod documentation;
pub mod instance;
pub mod model_description;
pub mod snapshot;
pub mod variables;
pub mod vr;

use fmi2_export::{Context, FmiError, FmiResult, Slave, State};
use instance::{Core, Instance};
use variables::Type;

pub use model_description::{guid, model_description_xml};

/// The model identifier: the binary is `binaries/<platform>/Arm26.so`.
pub const MODEL_IDENTIFIER: &str = "Arm26";

impl Slave for Instance {
    const MODEL_IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const STATE_MAGIC: [u8; 8] = snapshot::MAGIC;
    const STATE_VERSION: u32 = snapshot::VERSION;
    type Saved = Core;

    fn guid() -> &'static str {
        guid()
    }

    fn instantiate(_name: &str, _resources: Option<&str>) -> Result<Self, String> {
        let panic_hook = std::env::var_os("ARM26_FMU_TEST_PANIC").is_some();
        Ok(Instance::new(panic_hook))
    }

    fn reset(&mut self) {
        Instance::reset(self);
    }

    fn setup_experiment(
        &mut self,
        cx: &Context,
        tolerance: Option<f64>,
        start: f64,
        stop: Option<f64>,
    ) -> FmiResult {
        Instance::setup_experiment(self, cx.logger, tolerance, start, stop)
    }

    fn exit_initialization_mode(&mut self, _cx: &Context) -> FmiResult {
        self.exit_initialization()
    }

    fn terminate(&mut self, cx: &Context) -> FmiResult {
        Instance::terminate(self, cx.logger)
    }

    fn get_real(&mut self, _cx: &Context, vr: u32) -> Result<f64, FmiError> {
        self.get(vr, Type::Real)
    }

    fn set_real(&mut self, cx: &Context, vr: u32, value: f64) -> FmiResult {
        self.set(cx.state, cx.logger, vr, Type::Real, value)
    }

    fn get_boolean(&mut self, _cx: &Context, vr: u32) -> Result<bool, FmiError> {
        Ok(self.get(vr, Type::Boolean)? != 0.0)
    }

    fn set_boolean(&mut self, cx: &Context, vr: u32, value: bool) -> FmiResult {
        self.set(
            cx.state,
            cx.logger,
            vr,
            Type::Boolean,
            f64::from(u8::from(value)),
        )
    }

    fn do_step(&mut self, _cx: &Context, t: f64, h: f64) -> FmiResult {
        Instance::do_step(self, t, h)
    }

    fn time(&self) -> f64 {
        self.core.time()
    }

    fn save(&self) -> Core {
        self.core.clone()
    }

    fn restore(&mut self, saved: &Core) {
        self.set_core(saved.clone());
    }

    fn serialize(saved: &Core, out: &mut Vec<u8>) {
        snapshot::serialize(saved, out);
    }

    fn deserialize(&self, payload: &[u8], _state: State) -> Result<Core, FmiError> {
        snapshot::deserialize(payload)
    }
}

fmi2_export::export_fmi2!(Instance);
#[cfg(test)]
mod generated;
