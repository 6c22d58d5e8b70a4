//! Static states of the plant (model-spec §4.6 and paper §2.2.2, eq. 3).
//!
//! - Fibre length at rest: with l̇_MTU = 0 and steady-state activation γ = u, each MTU is in
//!   internal force balance when F_SEE(l_MTU − l_CE) = q_ss(u, l_CE) F_isom(l_CE) F_max +
//!   F_PEE(l_CE); the root in (0, l_MTU) is found by bisection to machine precision.
//! - The static net joint torque of a posture and a set of stimulations, and the
//!   stimulation of one muscle that makes the net elbow torque vanish (the building block
//!   of the paper's equilibrium stimulations u0, u_final).
//!
//! Departures: none. The root is unique in the group's parameter range (data README); if
//! the tendon is slack over the whole bracket no static fibre length exists and an error
//! names the muscle.

use super::error::ModelError;
use super::params::{N_JOINTS, N_MUSCLES};
use super::{activation, path, state, Arm26, Inputs, Pose, State};

/// Bisection for the sign change of `f` in [lo, hi]; `None` without one.
fn bisect(mut lo: f64, mut hi: f64, f: impl Fn(f64) -> f64) -> Option<f64> {
    let (mut flo, fhi) = (f(lo), f(hi));
    if flo == 0.0 {
        return Some(lo);
    }
    if fhi == 0.0 {
        return Some(hi);
    }
    if !(flo.is_finite() && fhi.is_finite()) || flo.signum() == fhi.signum() {
        return None;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let fm = f(mid);
        if fm == 0.0 {
            return Some(mid);
        }
        if fm.signum() == flo.signum() {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi))
}

impl Arm26 {
    /// Fibre length l_CE [m] of muscle `i` at rest for MTU length `l_mtu` [m] and steady
    /// stimulation `u` [–].
    pub fn static_fibre_length(&self, i: usize, l_mtu: f64, u: f64) -> Result<f64, ModelError> {
        let mtu = self.mtu(i);
        let act = &self.params().muscles[i].activation;
        let l_opt = mtu.params.l_ce_opt;
        let residual = |l_ce: f64| {
            let q = activation::activity(act, u, l_ce / l_opt);
            mtu.f_see(l_mtu - l_ce) - q * mtu.f_isom(l_ce) * mtu.params.f_max - mtu.f_pee(l_ce)
        };
        bisect(0.0, l_mtu, residual).ok_or(ModelError::NoRoot {
            what: "the static fibre length (tendon slack?)",
            owner: super::params::MUSCLE_NAMES[i],
        })
    }

    /// The state at rest at joint angles `theta` [rad] with joint velocities `omega`
    /// [rad/s], each muscle at its static fibre length for stimulation `u` and γ = u.
    /// With the shoulder locked, θ_s is the locked angle and θ̇_s = 0 whatever is given.
    pub fn initial_state(
        &self,
        theta: [f64; N_JOINTS],
        omega: [f64; N_JOINTS],
        u: [f64; N_MUSCLES],
    ) -> Result<State, ModelError> {
        for (j, v) in theta.iter().chain(omega.iter()).enumerate() {
            if !v.is_finite() {
                let name = [
                    "initial shoulder angle",
                    "initial elbow angle",
                    "initial shoulder velocity",
                    "initial elbow velocity",
                ][j];
                return Err(ModelError::input(name, *v, "must be finite"));
            }
        }
        for (i, v) in u.iter().enumerate() {
            if !(v.is_finite() && (0.0..=1.0).contains(v)) {
                return Err(ModelError::input(
                    super::params::MUSCLE_NAMES[i],
                    *v,
                    "initial stimulation must be in [0, 1]",
                ));
            }
        }
        let opts = &self.params().options;
        let theta = if opts.shoulder_locked {
            [opts.shoulder_angle, theta[1]]
        } else {
            theta
        };
        let omega = if opts.shoulder_locked {
            [0.0, omega[1]]
        } else {
            omega
        };
        let pose = Pose::new(&self.params().skeleton, theta);
        let mut x = [0.0; state::N];
        x[state::THETA] = theta[0];
        x[state::THETA + 1] = theta[1];
        x[state::OMEGA] = omega[0];
        x[state::OMEGA + 1] = omega[1];
        for i in 0..N_MUSCLES {
            let l_mtu = path::solve(&self.params().muscles[i].path, &pose).length;
            x[state::L_CE + i] = self.static_fibre_length(i, l_mtu, u[i])?;
            x[state::GAMMA + i] = u[i];
        }
        Ok(x)
    }

    /// Net static torque on each joint [N m] (muscles at rest minus gravity, flexion
    /// positive) at angles `theta` [rad] with stimulations `u` held at steady state.
    pub fn static_torque(
        &self,
        theta: [f64; N_JOINTS],
        u: [f64; N_MUSCLES],
    ) -> Result<[f64; N_JOINTS], ModelError> {
        let x = self.initial_state(theta, [0.0; 2], u)?;
        let inputs = Inputs {
            stimulation: u,
            ..Default::default()
        };
        let ev = self.evaluate(&x, &inputs);
        let g = self
            .skeleton()
            .bias(ev.angle, [0.0; 2], self.params().options.gravity);
        Ok([ev.muscle_torque[0] - g[0], ev.muscle_torque[1] - g[1]])
    }

    /// The stimulation of muscle `i` ∈ [0, 1] that makes the net static elbow torque vanish
    /// with the other stimulations as in `u` (its entry in `u` is ignored).
    pub fn balancing_stimulation(
        &self,
        theta: [f64; N_JOINTS],
        u: [f64; N_MUSCLES],
        i: usize,
    ) -> Result<f64, ModelError> {
        let torque = |ui: f64| {
            let mut v = u;
            v[i] = ui;
            self.static_torque(theta, v)
                .map(|t| t[1])
                .unwrap_or(f64::NAN)
        };
        bisect(0.0, 1.0, torque).ok_or(ModelError::NoRoot {
            what: "the stimulation balancing the elbow",
            owner: super::params::MUSCLE_NAMES[i],
        })
    }
}
