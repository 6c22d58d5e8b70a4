//! # Arm26
//!
//! The neuro-musculoskeletal arm of Stollenmaier, Ilg & Haeufle (2020), "Predicting
//! perturbed human arm movements in a neuro-musculoskeletal model": two revolute joints
//! (the shoulder lockable), six Hill-type muscles after Haeufle et al. (2014) with serial
//! damping, Hatze activation dynamics with fibre-length dependence, via-ellipse muscle paths
//! after Hammer et al. (2019), muscle–bone contact forces and joint constraint forces.
//!
//! - [`model`]: pure physics (equations, parameters, derived quantities).
//! - [`simulation`]: the plant as one value that steps in time.
//! - [`control`]: the paper's controller (minimum jerk, triphasic open loop, delayed
//!   spindle reflex), pure.
//! - [`optim`]: derivative-free optimisers of the calibration (Bayesian optimisation,
//!   generalised pattern search).
//! - [`master`] (feature `master`, on by default): an FMI 2.0 importer and the paper's
//!   experiments, calibration, figures and reports, driving the plant through `Arm26.fmu`.
//!
//! The FMU itself is the `arm26-fmu` crate of this workspace (`crates/arm26-fmu`), on the
//! generic export layer `fmi2-export` (`crates/fmi2-export`).
#![deny(unsafe_code)]
#![warn(missing_docs)]
// NaN-aware checks read `!(x > 0.0)` on purpose; index loops mirror the equations.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)]

pub mod control;
#[cfg(feature = "master")]
pub mod master;
pub mod model;
pub mod optim;
pub mod reference;
pub mod simulation;
pub mod solver;

pub use model::{Arm26, ArmParams, Inputs, ModelError};
pub use simulation::Simulation;
