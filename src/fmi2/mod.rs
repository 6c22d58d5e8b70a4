//! The FMI 2.0 Co-Simulation interface of the plant: the only `unsafe` and `extern "C"` of
//! the crate. One panic boundary (`boundary.rs`), one state-machine table
//! (`state_machine.rs`), one variable table (`variables.rs`, value references in `vr.rs`)
//! from which get/set, `modelDescription.xml` (`model_description.rs`), the documentation
//! page and the header constants come.
#![allow(unsafe_code)]

pub mod boundary;
pub mod documentation;
pub mod exports;
pub mod ffi;
pub mod instance;
pub mod logger;
pub mod model_description;
pub mod package;
pub mod snapshot;
pub mod state_machine;
pub mod variables;
pub mod vr;

pub use model_description::{guid, model_description_xml};
