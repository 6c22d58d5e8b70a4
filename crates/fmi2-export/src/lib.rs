//! # fmi2-export
//!
//! Export a Rust model as an FMI 2.0 Co-Simulation FMU. The crate is everything that is the
//! same for every FMU: the C types of the standard ([`ffi`]), the 34 functions written once
//! ([`functions`]: their `fmi2…TYPE` types, the [`Fmi2Functions`] an importer resolves, and
//! the exports), one panic boundary over a trait ([`Slave`], [`boundary`]), the state
//! machine in one table ([`state_machine`]), the host's logger ([`logger`]), FMU-state
//! framing with one checksum ([`framing`]) and the `modelDescription.xml` types
//! ([`description`]). It knows no model.
//!
//! No maintained crate exports FMI 2.0 (`fmi-export` is FMI 3.0 only).
//!
//! ## Exporting a model
//!
//! A model is a type that implements [`Slave`]; [`export_fmi2!`] then defines the 34
//! `extern "C"` functions of a `cdylib` for it. The crate checks every pointer, the state
//! of every call and catches every panic before a method runs; a method returns
//! `Ok(status)` or an [`FmiError`], which the crate logs through the host and turns into
//! the status.
//!
//! ```
//! use fmi2_export::{Context, FmiError, FmiResult, Slave, State, FMI2_OK};
//!
//! /// dx/dt = -k x, with x as output and k as parameter.
//! #[derive(Clone)]
//! struct Decay { t: f64, x: f64, k: f64 }
//!
//! impl Slave for Decay {
//!     const MODEL_IDENTIFIER: &'static str = "Decay";
//!     const STATE_MAGIC: [u8; 8] = *b"DECAYSTA";
//!     const STATE_VERSION: u32 = 1;
//!     type Saved = Decay;
//!     fn guid() -> &'static str { "{decay-1}" }
//!     fn instantiate(_: &str, _: Option<&str>) -> Result<Self, String> {
//!         Ok(Decay { t: 0.0, x: 1.0, k: 1.0 })
//!     }
//!     fn reset(&mut self) { *self = Decay { t: 0.0, x: 1.0, k: 1.0 }; }
//!     fn setup_experiment(&mut self, _: &Context, _: Option<f64>, t0: f64, _: Option<f64>) -> FmiResult {
//!         self.t = t0;
//!         Ok(FMI2_OK)
//!     }
//!     fn exit_initialization_mode(&mut self, _: &Context) -> FmiResult { Ok(FMI2_OK) }
//!     fn get_real(&mut self, _: &Context, vr: u32) -> Result<f64, FmiError> {
//!         match vr { 0 => Ok(self.x), 1 => Ok(self.k), _ => Err(FmiError::error(format!("unknown vr {vr}"))) }
//!     }
//!     fn set_real(&mut self, cx: &Context, vr: u32, v: f64) -> FmiResult {
//!         match (vr, cx.state) {
//!             (1, State::Instantiated | State::InitializationMode) if v >= 0.0 => { self.k = v; Ok(FMI2_OK) }
//!             _ => Err(FmiError::error(format!("vr {vr} = {v} cannot be set now"))),
//!         }
//!     }
//!     fn do_step(&mut self, _: &Context, t: f64, h: f64) -> FmiResult {
//!         if t != self.t || !(h > 0.0) { return Err(FmiError::error("bad step")); }
//!         self.x *= (-self.k * h).exp();
//!         self.t += h;
//!         Ok(FMI2_OK)
//!     }
//!     fn time(&self) -> f64 { self.t }
//!     fn save(&self) -> Decay { self.clone() }
//!     fn restore(&mut self, s: &Decay) { *self = s.clone(); }
//!     fn serialize(s: &Decay, out: &mut Vec<u8>) {
//!         for v in [s.t, s.x, s.k] { out.extend_from_slice(&v.to_le_bytes()); }
//!     }
//!     fn deserialize(&self, p: &[u8], _: State) -> Result<Decay, FmiError> {
//!         let v = |k: usize| p.get(8 * k..8 * k + 8).and_then(|b| b.try_into().ok()).map(f64::from_le_bytes);
//!         match (p.len(), v(0), v(1), v(2)) {
//!             (24, Some(t), Some(x), Some(k)) => Ok(Decay { t, x, k }),
//!             _ => Err(FmiError::error("not 24 bytes")),
//!         }
//!     }
//! }
//!
//! fmi2_export::export_fmi2!(Decay);
//! # fn main() {}
//! ```
//!
//! In the model's `Cargo.toml`, `crate-type = ["cdylib"]` (and `panic = "unwind"`, the
//! default, in every profile: the boundary catches panics). The `modelDescription.xml` is
//! the model's to write: build a [`description::ModelDescription`] from its variable table
//! and take the GUID from [`framing::guid_of`] of its text.
#![warn(missing_docs)]
#![deny(clippy::undocumented_unsafe_blocks)]

pub mod boundary;
pub mod description;
pub mod entry;
pub mod ffi;
pub mod framing;
pub mod functions;
pub mod logger;
pub mod slave;
pub mod state_machine;

pub use ffi::*;
pub use functions::Fmi2Functions;
pub use logger::{Category, Logger};
pub use slave::{Context, FmiError, FmiResult, Slave};
pub use state_machine::{Call, State};

/// Exports the 34 FMI 2.0 Co-Simulation functions of a `cdylib` for the [`Slave`] `$slave`.
/// Use it once per binary.
#[macro_export]
macro_rules! export_fmi2 {
    ($slave:ty) => {
        $crate::fmi2_functions!(export $slave);
    };
}
