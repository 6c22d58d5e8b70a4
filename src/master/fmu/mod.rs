//! The FMI side of the master: loading and calling a foreign binary is `unsafe` by nature;
//! that code lives in `importer.rs` and `log.rs` (the only modules allowed it), each block
//! with its reason.

pub mod description;
#[allow(unsafe_code)]
pub mod importer;
#[allow(unsafe_code)]
pub mod log;
pub mod package;
