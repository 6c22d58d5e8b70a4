//! The paper's side of the master: its experiments (sections 2.2–2.4 and 3), its criteria
//! (early velocity, dysmetria, velocity quotient), the control setting they run with, and
//! the experimental targets of its eq. 5.

pub mod control_setting;
pub mod criteria;
pub mod experiments;
pub mod findings;
pub mod structure;
pub mod targets;
