//! Typed errors of the plant. No panics: every failure the model can meet is a value here.

use core::fmt;

/// What can go wrong in the plant.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter outside the range in which the equations are defined.
    InvalidParameter {
        /// Muscle, segment or block the parameter belongs to.
        owner: &'static str,
        /// Field name.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// What the value must satisfy.
        requirement: &'static str,
    },
    /// An input value that cannot be taken (NaN, infinite, or making inertia non-positive).
    InvalidInput {
        /// Input name.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// What the value must satisfy.
        requirement: &'static str,
    },
    /// No root of a scalar equation in its bracket (initial fibre length, equilibrium).
    NoRoot {
        /// What was being solved for.
        what: &'static str,
        /// Muscle or joint concerned.
        owner: &'static str,
    },
    /// The integrator could not advance.
    StepFailed {
        /// Simulation time at which the step failed [s].
        time: f64,
        /// Why.
        cause: StepFailure,
    },
}

/// Cause of an integrator failure.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepFailure {
    /// The state or its derivative became NaN/∞, or a fibre length non-positive, and no
    /// smaller step helped.
    NonFiniteState,
    /// The step size fell below the smallest the integrator accepts [s].
    StepSizeUnderflow(f64),
    /// More steps than the budget for one call.
    TooManySteps(usize),
    /// The requested end time lies before the current time, or is not finite [s].
    BadEndTime(f64),
}

impl ModelError {
    pub(crate) fn parameter(
        owner: &'static str,
        name: &'static str,
        value: f64,
        requirement: &'static str,
    ) -> Self {
        Self::InvalidParameter {
            owner,
            name,
            value,
            requirement,
        }
    }
    pub(crate) fn input(name: &'static str, value: f64, requirement: &'static str) -> Self {
        Self::InvalidInput {
            name,
            value,
            requirement,
        }
    }
}

impl fmt::Display for StepFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::NonFiniteState => write!(f, "the state became non-finite or unphysical"),
            Self::StepSizeUnderflow(h) => write!(f, "step size underflow (h = {h:e} s)"),
            Self::TooManySteps(n) => write!(f, "more than {n} steps in one call"),
            Self::BadEndTime(t) => write!(f, "bad end time {t} s"),
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidParameter {
                owner,
                name,
                value,
                requirement,
            } => {
                write!(f, "parameter {owner}.{name} = {value}: {requirement}")
            }
            Self::InvalidInput {
                name,
                value,
                requirement,
            } => {
                write!(f, "input {name} = {value}: {requirement}")
            }
            Self::NoRoot { what, owner } => write!(f, "no solution for {what} of {owner}"),
            Self::StepFailed { time, cause } => {
                write!(f, "integration failed at t = {time} s: {cause}")
            }
        }
    }
}

impl std::error::Error for ModelError {}
