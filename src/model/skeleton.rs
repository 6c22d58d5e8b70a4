//! The Arm26 skeleton: two rigid segments in the sagittal plane joined by revolute joints
//! (shoulder, elbow). Model-spec §3.
//!
//! Coordinates: the movement plane of the thorax frame, x anterior, z superior [m].
//! Joint angles θ = (θ_s, θ_e) [rad] are **flexion positive**, the paper's convention:
//! θ_s > 0 is shoulder anteversion, θ_e > 0 elbow flexion, θ = 0 the arm hanging down.
//! The group's Simscape model uses q = −θ (rotations about +y); R_y(q) acts on (x, z)
//! as the counter-clockwise rotation by θ, so every equation keeps its form.
//!
//! Equations of motion (spec §3.3): M(θ) θ̈ + C(θ, θ̇) + G(θ) = τ_mus + τ_ext + τ_damp with
//! - M11 = I1 + m1 l1² + I2 + m2 (L1² + l2² + 2 L1 l2 cos θ_e) (+ added inertias),
//!   M12 = I2 + m2 (l2² + L1 l2 cos θ_e) (+ forearm added), M22 = I2 + m2 l2² (+ forearm added)
//! - C = (−h (2 θ̇_s θ̇_e + θ̇_e²), h θ̇_s²), h = m2 L1 l2 sin θ_e
//! - G = (m1 g l1 sin θ_s + m2 g (L1 sin θ_s + l2 sin(θ_s + θ_e)), m2 g l2 sin(θ_s + θ_e))
//! - τ_damp,j = −b_j θ̇_j.
//!
//! With the shoulder locked only the elbow row remains (θ̇_s = θ̈_s = 0).
//!
//! Joint constraint forces (spec §4.5), from Newton's law for each segment:
//! - elbow, on the forearm from the upper arm: F_J = m2 a_CoM,FA − m2 g − ΣF_muscles on FA
//! - shoulder, on the upper arm from the thorax: F_S = m1 a_CoM,UA − m1 g − ΣF_muscles on UA + F_J
//!
//! Departures:
//! - Added inertia (the exoskeleton of Bhanpuri 2014, and the paper's inertia perturbation)
//!   is pure rotational inertia carried by a segment: forearm inertia enters M11, M12 and
//!   M22, upper-arm inertia M11. It carries no mass, so it changes no constraint force.
//! - External joint torques are pure couples: they enter the equations of motion but no
//!   constraint force.

use super::params::{Body, SkeletonParams, N_JOINTS};

/// A vector in the movement plane, (x, z).
pub type Vec2 = [f64; 2];

#[inline]
pub(crate) fn add(a: Vec2, b: Vec2) -> Vec2 {
    [a[0] + b[0], a[1] + b[1]]
}
#[inline]
pub(crate) fn sub(a: Vec2, b: Vec2) -> Vec2 {
    [a[0] - b[0], a[1] - b[1]]
}
#[inline]
pub(crate) fn scale(a: Vec2, k: f64) -> Vec2 {
    [a[0] * k, a[1] * k]
}
#[inline]
pub(crate) fn dot(a: Vec2, b: Vec2) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}
#[inline]
/// Euclidean length (sqrt, not hypot: keeps the binary at glibc 2.34).
pub fn norm(a: Vec2) -> f64 {
    (a[0] * a[0] + a[1] * a[1]).sqrt()
}
/// Rotation of `a` by +90° in the (x, z) plane: the derivative of Rot(θ)·v with respect to θ.
#[inline]
pub(crate) fn perp(a: Vec2) -> Vec2 {
    [-a[1], a[0]]
}

/// Where the bodies are for given joint angles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// (cos, sin) of each body's absolute angle: thorax, upper arm, forearm.
    rot: [Vec2; 3],
    /// Origin of each body frame in the world: thorax 0, the two CoMs [m].
    origin: [Vec2; 3],
    /// Shoulder joint centre [m].
    pub shoulder: Vec2,
    /// Elbow joint centre [m].
    pub elbow: Vec2,
}

#[inline]
fn rotate(cs: Vec2, v: Vec2) -> Vec2 {
    [cs[0] * v[0] - cs[1] * v[1], cs[1] * v[0] + cs[0] * v[1]]
}

#[inline]
fn body_index(b: Body) -> usize {
    match b {
        Body::Thorax => 0,
        Body::UpperArm => 1,
        Body::Forearm => 2,
    }
}

impl Pose {
    /// The pose for joint angles `theta` (flexion positive) [rad].
    pub fn new(sk: &SkeletonParams, theta: [f64; N_JOINTS]) -> Self {
        Self::with_shoulder_sin_cos(sk, theta, theta[0].sin_cos())
    }

    /// [`Pose::new`] with `theta[0].sin_cos()` given (bit-identical; for a locked
    /// shoulder, whose angle never changes).
    #[inline]
    pub fn with_shoulder_sin_cos(
        sk: &SkeletonParams,
        theta: [f64; N_JOINTS],
        (ss, cs): (f64, f64),
    ) -> Self {
        let (sf, cf) = (theta[0] + theta[1]).sin_cos();
        let ua = [cs, ss];
        let fa = [cf, sf];
        let shoulder = sk.shoulder;
        let com_ua = add(shoulder, rotate(ua, [0.0, -sk.upper_arm.com]));
        let elbow = add(shoulder, rotate(ua, [0.0, -sk.upper_arm.length]));
        let com_fa = add(elbow, rotate(fa, [0.0, -sk.forearm.com]));
        Self {
            rot: [[1.0, 0.0], ua, fa],
            origin: [[0.0, 0.0], com_ua, com_fa],
            shoulder,
            elbow,
        }
    }

    /// World position of a point given in `body`'s frame [m].
    #[inline]
    pub fn world(&self, body: Body, p: Vec2) -> Vec2 {
        let i = body_index(body);
        add(self.origin[i], rotate(self.rot[i], p))
    }

    /// (cos, sin) of the elbow angle θ_e, from the absolute angles.
    #[inline]
    pub fn elbow_cos_sin(&self) -> Vec2 {
        let ([cu, su], [cf, sf]) = (self.rot[1], self.rot[2]);
        [cf * cu + sf * su, sf * cu - cf * su]
    }

    /// (sin θ_s, sin(θ_s + θ_e)): the gravity arms.
    #[inline]
    pub fn absolute_sines(&self) -> Vec2 {
        [self.rot[1][1], self.rot[2][1]]
    }

    /// World direction of a vector given in `body`'s frame.
    #[inline]
    pub fn direction(&self, body: Body, v: Vec2) -> Vec2 {
        rotate(self.rot[body_index(body)], v)
    }

    /// ∂x/∂θ_s and ∂x/∂θ_e of the world position `x` of a point fixed to `body` [m/rad].
    #[inline]
    pub fn jacobian(&self, body: Body, x: Vec2) -> [Vec2; N_JOINTS] {
        [
            self.jacobian_column(body, x, 0),
            self.jacobian_column(body, x, 1),
        ]
    }

    /// Column `j` of [`Pose::jacobian`]: ∂x/∂θ_j of a point fixed to `body` [m/rad].
    #[inline]
    pub fn jacobian_column(&self, body: Body, x: Vec2, j: usize) -> Vec2 {
        match (body, j) {
            (Body::UpperArm, 0) | (Body::Forearm, 0) => perp(sub(x, self.shoulder)),
            (Body::Forearm, _) => perp(sub(x, self.elbow)),
            _ => [0.0; 2],
        }
    }
}

/// The skeleton with the constants of its equations of motion.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Skeleton {
    /// Parameters it was built from.
    pub params: SkeletonParams,
    /// I1 + m1 l1² + I2 + m2 (L1² + l2²) [kg m²].
    m11_0: f64,
    /// m2 L1 l2 [kg m²].
    b: f64,
    /// I2 + m2 l2²: forearm inertia about the elbow [kg m²].
    m22_0: f64,
}

/// Joint-level dynamics at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct JointDynamics {
    /// Angular accelerations θ̈ [rad/s²].
    pub acceleration: [f64; N_JOINTS],
    /// Net torque of all muscles on each joint [N m].
    pub muscle_torque: [f64; N_JOINTS],
}

impl Skeleton {
    /// Derives the constants of the mass matrix.
    pub fn new(params: SkeletonParams) -> Self {
        let (u, f) = (&params.upper_arm, &params.forearm);
        let m11_0 = u.inertia
            + u.mass * u.com * u.com
            + f.inertia
            + f.mass * (u.length * u.length + f.com * f.com);
        let b = f.mass * u.length * f.com;
        let m22_0 = f.inertia + f.mass * f.com * f.com;
        Self {
            params,
            m11_0,
            b,
            m22_0,
        }
    }

    /// Forearm moment of inertia about the elbow, without additions [kg m²].
    pub fn forearm_inertia_about_elbow(&self) -> f64 {
        self.m22_0
    }

    /// Whether the total inertia stays positive with the given inertia additions on the
    /// upper arm and forearm [kg m²]: the forearm's about the elbow, and with a free
    /// shoulder the whole mass matrix for every elbow angle.
    pub fn inertia_is_positive(&self, added: [f64; N_JOINTS], shoulder_locked: bool) -> bool {
        let e = self.m22_0 + added[1];
        // det M = e (M11_0 − M22_0 + added_s) − b² cos² θ_e, smallest at cos² = 1
        e > 0.0
            && (shoulder_locked || e * (self.m11_0 - self.m22_0 + added[0]) - self.b * self.b > 0.0)
    }

    /// Mass matrix for elbow angle `theta_e` [rad] with added inertias [kg m²].
    #[inline]
    pub fn mass_matrix(&self, theta_e: f64, added: [f64; N_JOINTS]) -> [[f64; 2]; 2] {
        self.mass_matrix_cos(theta_e.cos(), added)
    }

    #[inline]
    fn mass_matrix_cos(&self, c: f64, added: [f64; N_JOINTS]) -> [[f64; 2]; 2] {
        let m22 = self.m22_0 + added[1];
        let m12 = m22 + self.b * c;
        let m11 = self.m11_0 + 2.0 * self.b * c + added[0] + added[1];
        [[m11, m12], [m12, m22]]
    }

    /// Coriolis/centrifugal plus gravity terms C + G [N m].
    #[inline]
    pub fn bias(&self, theta: [f64; 2], omega: [f64; 2], gravity: bool) -> [f64; 2] {
        self.bias_pose(&Pose::new(&self.params, theta), omega, gravity)
    }

    #[inline]
    fn bias_pose(&self, pose: &Pose, omega: [f64; 2], gravity: bool) -> [f64; 2] {
        let h = self.b * pose.elbow_cos_sin()[1];
        let mut c = [
            -h * (2.0 * omega[0] * omega[1] + omega[1] * omega[1]),
            h * omega[0] * omega[0],
        ];
        if gravity {
            let g = self.params.gravity;
            let (u, f) = (&self.params.upper_arm, &self.params.forearm);
            let [s1, s12] = pose.absolute_sines();
            c[0] += u.mass * g * u.com * s1 + f.mass * g * (u.length * s1 + f.com * s12);
            c[1] += f.mass * g * f.com * s12;
        }
        c
    }

    /// Joint accelerations from the net applied torque `tau` (muscles + external + damping)
    /// [N m]. With `shoulder_locked` the shoulder acceleration is 0.
    #[inline]
    pub fn accelerations(
        &self,
        pose: &Pose,
        omega: [f64; 2],
        tau: [f64; 2],
        added: [f64; 2],
        gravity: bool,
        shoulder_locked: bool,
    ) -> [f64; 2] {
        let bias = self.bias_pose(pose, omega, gravity);
        let r = [tau[0] - bias[0], tau[1] - bias[1]];
        if shoulder_locked {
            [0.0, r[1] / (self.m22_0 + added[1])]
        } else {
            let m = self.mass_matrix_cos(pose.elbow_cos_sin()[0], added);
            let det = m[0][0] * m[1][1] - m[0][1] * m[1][0];
            [
                (m[1][1] * r[0] - m[0][1] * r[1]) / det,
                (m[0][0] * r[1] - m[1][0] * r[0]) / det,
            ]
        }
    }

    /// Accelerations of the two segment CoMs [m/s²] (upper arm, forearm).
    pub fn com_accelerations(&self, pose: &Pose, omega: [f64; 2], alpha: [f64; 2]) -> [Vec2; 2] {
        let w_ua = sub(pose.world(Body::UpperArm, [0.0, 0.0]), pose.shoulder);
        let w_upper = sub(pose.elbow, pose.shoulder);
        let w_fa = sub(pose.world(Body::Forearm, [0.0, 0.0]), pose.elbow);
        let omega_fa = omega[0] + omega[1];
        let alpha_fa = alpha[0] + alpha[1];
        let point = |w: Vec2, om: f64, al: f64| sub(scale(perp(w), al), scale(w, om * om));
        let a_ua = point(w_ua, omega[0], alpha[0]);
        let a_fa = add(
            point(w_upper, omega[0], alpha[0]),
            point(w_fa, omega_fa, alpha_fa),
        );
        [a_ua, a_fa]
    }

    /// Joint constraint forces [N]: (shoulder on the upper arm from the thorax, elbow on the
    /// forearm from the upper arm), from the CoM accelerations and the muscle forces acting
    /// on each segment.
    pub fn constraint_forces(
        &self,
        com_acc: [Vec2; 2],
        muscle_force_on: [Vec2; 2],
        gravity: bool,
    ) -> [Vec2; 2] {
        let g = if gravity {
            [0.0, -self.params.gravity]
        } else {
            [0.0, 0.0]
        };
        let (m1, m2) = (self.params.upper_arm.mass, self.params.forearm.mass);
        let f_elbow = sub(sub(scale(com_acc[1], m2), scale(g, m2)), muscle_force_on[1]);
        let f_shoulder = add(
            sub(sub(scale(com_acc[0], m1), scale(g, m1)), muscle_force_on[0]),
            f_elbow,
        );
        [f_shoulder, f_elbow]
    }
}
