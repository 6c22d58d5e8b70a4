//! Finding the control setting: the paper's calibration (equilibria, the open-loop fit of
//! u_acc and t1, the feedback gains), the robustness search over the assumptions the paper
//! leaves open (`explore`), the one-at-a-time sensitivity analysis of its appendix and a
//! global one (Sobol indices), and the plans, shards and merges that run the sweeps on a
//! cluster (`sweep`).

pub mod calibrate;
pub mod explore;
pub mod global;
pub mod open_loop_fit;
pub mod sensitivity;
pub mod sobol;
pub mod sweep;
