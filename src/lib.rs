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
//! - [`optim`]: derivative-free optimisers of the calibration (Bayesian optimisation,
//!   generalised pattern search).
#![deny(unsafe_code)]
#![warn(missing_docs)]
// NaN-aware checks read `!(x > 0.0)` on purpose; index loops mirror the equations.
#![allow(clippy::neg_cmp_op_on_partial_ord, clippy::needless_range_loop)]

pub mod control;
pub mod fmi2;
pub mod master;
pub mod model;
pub mod optim;
pub mod reference;
pub mod simulation;
pub mod solver;

pub use model::{Arm26, ArmParams, Inputs, ModelError};
pub use simulation::Simulation;
