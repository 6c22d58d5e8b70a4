//! Finding the control setting: the paper's calibration (equilibria, the open-loop fit of
//! u_acc and t1, the feedback gains), the robustness search over the assumptions the paper
//! leaves open (`explore`), and the one-at-a-time sensitivity analysis of its appendix.

pub mod calibrate;
pub mod explore;
pub mod open_loop_fit;
pub mod sensitivity;
