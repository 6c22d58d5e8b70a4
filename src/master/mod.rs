//! The master side: an FMI 2.0 Co-Simulation importer. It talks to the plant only through
//! an `.fmu`, like any other importer. Loading and calling a foreign binary is `unsafe` by
//! nature; that code lives in `importer.rs` and `log.rs`, each block with its reason.
#![allow(unsafe_code)]

pub mod calibrate;
pub mod calibration_report;
pub mod cosim;
pub mod criteria;
pub mod description;
pub mod experiments;
pub mod explore;
pub mod explore_report;
pub mod figures;
pub mod heatmap;
pub mod importer;
pub mod log;
pub mod openloop;
pub mod package;
pub mod paper_figures;
pub mod params;
pub mod report;
pub mod sensitivity;
pub mod targets;
pub mod trace;

pub use importer::{Fmu, ImportError, Instance, Instantiate, Success};
pub use trace::Trace;
