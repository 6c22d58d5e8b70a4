//! Pure neural control of the paper's Figure 1: minimum-jerk planning, the triphasic open
//! loop, delayed muscle-spindle feedback, and the joint PD controller of the torque-driven
//! comparison. No I/O, no FMI: the master feeds these with what it reads from the FMU.

pub mod joint_pd;
pub mod min_jerk;
pub mod reflex;
pub mod triphasic;

pub use joint_pd::{JointFeedback, JointPd};
pub use min_jerk::MinJerk;
pub use reflex::{ReflexGains, SpindleReflex};
pub use triphasic::Triphasic;
