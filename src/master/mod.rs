//! The master side: an FMI 2.0 Co-Simulation importer and everything that drives the plant
//! through it. It talks to the plant only through an `.fmu`, like any other importer.
//!
//! - [`fmu`]: the importer (unpack, load, typed calls), the lenient description reader, the
//!   log shim, and the packaging of `Arm26.fmu`; the only `unsafe` of the crate.
//! - [`cosim`]: the co-simulation loop of the paper's Figure 1 (open loop + delayed spindle
//!   reflex from [`crate::control`]); [`trace`]: what a run records.
//! - [`paper`]: the paper's experiments, criteria, control setting and experimental targets.
//! - [`calibration`]: the calibration (equilibria, open-loop fit, feedback gains), the
//!   robustness search (`explore`) and the sensitivity analysis.
//! - [`files`]: atomic writes, output folders a run owns, capped reads, clean-up on
//!   signals.
//! - [`output`]: figures, the paper's figures, heat maps, the summary and the reports.

pub mod calibration;
pub mod cosim;
pub mod files;
pub mod fmu;
pub mod output;
pub mod paper;
pub mod ssp;
pub mod trace;

pub use fmu::importer::{Fmu, ImportError, Instance, Instantiate, Success};
pub use trace::Trace;
