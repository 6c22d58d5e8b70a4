//! Every parameter of the Arm26 plant, by name, with its source and unit.
//!
//! Implements: model-spec §1.7 (MTU parameter sets), §2 (Hatze activation), §3.2–3.4
//! (segments, muscles), §4.3 (muscle paths with via-ellipses).
//!
//! Defaults are the Haeufle group's 2019 Arm26 set (model-spec source S4, machine-readable
//! in `tests/data/arm26-2019/parameters.json`; a test checks every number against it).
//! The Haeufle et al. 2014 ESM set (model-spec §1.7a) is kept as [`MtuParams::haeufle2014`].
//!
//! Units are SI throughout: m, N, s, kg, rad.
//!
//! Departures: none in the numbers. The plant works in flexion-positive joint angles
//! (θ = −q of the group's Simscape model); see `skeleton.rs`.

use super::error::ModelError;

/// Number of muscle–tendon units.
pub const N_MUSCLES: usize = 6;
/// Number of via-ellipses per muscle.
pub const N_ELLIPSES: usize = 2;
/// Number of joints (shoulder, elbow).
pub const N_JOINTS: usize = 2;

/// Muscle names as in the group's model, in the order used everywhere.
pub const MUSCLE_NAMES: [&str; N_MUSCLES] = [
    "Shoulder_Anteversion",
    "Shoulder_Retroversion",
    "Elbow_flexor",
    "Elbow_extensor",
    "biart_flexor",
    "biart_extensor",
];

/// Joint names, in the order used everywhere.
pub const JOINT_NAMES: [&str; N_JOINTS] = ["shoulder", "elbow"];

/// Index of each muscle in every per-muscle array.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Muscle {
    /// Shoulder anteversion ("pectoralis"), monoarticular.
    ShoulderAnteversion = 0,
    /// Shoulder retroversion ("deltoid"), monoarticular.
    ShoulderRetroversion = 1,
    /// Elbow flexor ("brachioradialis"), monoarticular.
    ElbowFlexor = 2,
    /// Elbow extensor ("triceps lateral head"), monoarticular.
    ElbowExtensor = 3,
    /// Biarticular flexor ("biceps").
    BiartFlexor = 4,
    /// Biarticular extensor ("triceps long head").
    BiartExtensor = 5,
}

impl Muscle {
    /// All muscles in index order.
    pub const ALL: [Muscle; N_MUSCLES] = [
        Muscle::ShoulderAnteversion,
        Muscle::ShoulderRetroversion,
        Muscle::ElbowFlexor,
        Muscle::ElbowExtensor,
        Muscle::BiartFlexor,
        Muscle::BiartExtensor,
    ];
    /// The index into per-muscle arrays.
    pub fn index(self) -> usize {
        self as usize
    }
    /// The group's model name.
    pub fn name(self) -> &'static str {
        MUSCLE_NAMES[self.index()]
    }
}

/// Parameters of one Haeufle et al. (2014) muscle–tendon unit (model-spec §1).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MtuParams {
    /// Maximum isometric CE force F_max [N].
    pub f_max: f64,
    /// Optimal CE length l_CE,opt [m].
    pub l_ce_opt: f64,
    /// Width of the descending limb of the force–length curve ΔW_des [–].
    pub delta_w_des: f64,
    /// Width of the ascending limb ΔW_asc [–].
    pub delta_w_asc: f64,
    /// Exponent of the descending limb ν_CE,des [–].
    pub nu_ce_des: f64,
    /// Exponent of the ascending limb ν_CE,asc [–].
    pub nu_ce_asc: f64,
    /// Hill constant A_rel,0 [–].
    pub a_rel0: f64,
    /// Hill constant B_rel,0 [1/s].
    pub b_rel0: f64,
    /// Ratio of eccentric to concentric slope of the force–velocity curve at v = 0, S_e [–].
    pub s_e: f64,
    /// Eccentric force asymptote factor F_e [–].
    pub f_e: f64,
    /// PEE rest length relative to l_CE,opt, L_PEE,0 [–].
    pub l_pee0_rel: f64,
    /// PEE exponent ν_PEE [–].
    pub nu_pee: f64,
    /// PEE force at l_CE = (1 + ΔW_des) l_CE,opt, relative to F_max, F_PEE [–].
    pub f_pee: f64,
    /// SEE rest length l_SEE,0 [m].
    pub l_see0: f64,
    /// Relative SEE stretch at the end of the nonlinear toe region ΔU_SEE,nll [–].
    pub delta_u_see_nll: f64,
    /// Relative SEE stretch of the linear region per ΔF_SEE,0, ΔU_SEE,l [–].
    pub delta_u_see_l: f64,
    /// SEE force at the end of the toe region ΔF_SEE,0 [N].
    pub delta_f_see0: f64,
    /// SDE damping scale D_SE [–].
    pub d_se: f64,
    /// SDE offset R_SE [–].
    pub r_se: f64,
}

impl MtuParams {
    /// The 2019 Arm26 "standard" shape parameters (model-spec §1.7b, sources S3/S4) with a
    /// muscle's own F_max [N], l_CE,opt [m] and l_SEE,0 [m] (model-spec §3.4).
    pub fn arm26_2019(f_max: f64, l_ce_opt: f64, l_see0: f64) -> Self {
        Self {
            f_max,
            l_ce_opt,
            // ΔW "adapted to match observed force-length curves in Kistemaker 2006" (S3)
            delta_w_des: 0.45,
            delta_w_asc: 0.45,
            // Mörl 2012
            nu_ce_des: 1.5,
            nu_ce_asc: 3.0,
            a_rel0: 0.2,
            b_rel0: 2.0,
            // van Soest & Bobbert 1993
            s_e: 2.0,
            f_e: 1.5,
            l_pee0_rel: 0.95,
            nu_pee: 2.5,
            f_pee: 2.0,
            l_see0,
            // Mörl 2012
            delta_u_see_nll: 0.0425,
            delta_u_see_l: 0.017,
            delta_f_see0: 0.4 * f_max,
            d_se: 0.3,
            r_se: 0.01,
        }
    }

    /// The Haeufle et al. (2014) ESM elbow example (`muscle_param_mus01.m`, model-spec §1.7a).
    pub fn haeufle2014() -> Self {
        Self {
            f_max: 1420.0,           // Kistemaker 2006
            l_ce_opt: 0.092,         // Kistemaker 2006
            delta_w_des: 0.35,       // Mörl 2012
            delta_w_asc: 0.35,       // Mörl 2012
            nu_ce_des: 1.5,          // Mörl 2012
            nu_ce_asc: 3.0,          // Mörl 2012
            a_rel0: 0.25,            // Günther 1997 p.82
            b_rel0: 2.25,            // Günther 1997 p.82
            s_e: 2.0,                // van Soest & Bobbert 1993
            f_e: 1.5,                // van Soest & Bobbert 1993
            l_pee0_rel: 0.9,         // Günther 2007
            nu_pee: 2.5,             // Mörl 2012
            f_pee: 2.0,              // Mörl 2012
            l_see0: 0.172,           // Kistemaker 2006
            delta_u_see_nll: 0.0425, // Mörl 2012
            delta_u_see_l: 0.017,    // Mörl 2012
            delta_f_see0: 568.0,
            d_se: 0.3,  // Mörl 2012
            r_se: 0.01, // Mörl 2012
        }
    }

    /// Checks every value for the range in which the equations are defined.
    pub fn validate(&self, muscle: &'static str) -> Result<(), ModelError> {
        let positive = [
            ("f_max", self.f_max),
            ("l_ce_opt", self.l_ce_opt),
            ("delta_w_des", self.delta_w_des),
            ("delta_w_asc", self.delta_w_asc),
            ("nu_ce_des", self.nu_ce_des),
            ("nu_ce_asc", self.nu_ce_asc),
            ("a_rel0", self.a_rel0),
            ("b_rel0", self.b_rel0),
            ("s_e", self.s_e),
            ("f_e", self.f_e),
            ("l_pee0_rel", self.l_pee0_rel),
            ("nu_pee", self.nu_pee),
            ("l_see0", self.l_see0),
            ("delta_u_see_nll", self.delta_u_see_nll),
            ("delta_u_see_l", self.delta_u_see_l),
            ("delta_f_see0", self.delta_f_see0),
        ];
        for (name, v) in positive {
            if !(v.is_finite() && v > 0.0) {
                return Err(ModelError::parameter(
                    muscle,
                    name,
                    v,
                    "must be finite and > 0",
                ));
            }
        }
        let non_negative = [("f_pee", self.f_pee), ("d_se", self.d_se)];
        for (name, v) in non_negative {
            if !(v.is_finite() && v >= 0.0) {
                return Err(ModelError::parameter(
                    muscle,
                    name,
                    v,
                    "must be finite and >= 0",
                ));
            }
        }
        if !(self.r_se.is_finite() && (0.0..1.0).contains(&self.r_se)) {
            return Err(ModelError::parameter(
                muscle,
                "r_se",
                self.r_se,
                "must be in [0, 1)",
            ));
        }
        if self.f_e <= 1.0 {
            return Err(ModelError::parameter(
                muscle,
                "f_e",
                self.f_e,
                "must be > 1",
            ));
        }
        if self.l_pee0_rel >= 1.0 + self.delta_w_des {
            return Err(ModelError::parameter(
                muscle,
                "l_pee0_rel",
                self.l_pee0_rel,
                "must be < 1 + delta_w_des",
            ));
        }
        Ok(())
    }
}

/// Parameters of Hatze's activation dynamics (model-spec §2; Kistemaker 2006 p.2908).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ActivationParams {
    /// Rate constant m of γ̇ = m (u − γ) [1/s]. Kistemaker 2006 (Hatze: 3.67 … 11.25).
    pub m: f64,
    /// Hatze constant c [mol/l]. Kistemaker 2006 p.2908.
    pub c: f64,
    /// Hatze constant η [l/mol]. Kistemaker 2006 p.2908.
    pub eta: f64,
    /// Hatze length constant k (= l_ρ) [–]. Kistemaker 2006 p.2908.
    pub k: f64,
    /// Minimum activity q0 [–]. Günther 1997 / Kistemaker 2006.
    pub q0: f64,
    /// Exponent ν [–]. Kistemaker 2006, Rockenfeller 2015.
    pub nu: f64,
}

impl Default for ActivationParams {
    fn default() -> Self {
        Self {
            m: 11.3,
            c: 1.37e-4,
            eta: 5.27e4,
            k: 2.9,
            q0: 0.005,
            nu: 3.0,
        }
    }
}

impl ActivationParams {
    /// Checks every value for the range in which the equations are defined.
    pub fn validate(&self, muscle: &'static str) -> Result<(), ModelError> {
        for (name, v) in [
            ("m", self.m),
            ("c", self.c),
            ("eta", self.eta),
            ("nu", self.nu),
        ] {
            if !(v.is_finite() && v > 0.0) {
                return Err(ModelError::parameter(
                    muscle,
                    name,
                    v,
                    "must be finite and > 0",
                ));
            }
        }
        if !(self.k.is_finite() && self.k > 1.0) {
            return Err(ModelError::parameter(
                muscle,
                "k",
                self.k,
                "must be finite and > 1",
            ));
        }
        if !(self.q0.is_finite() && self.q0 > 0.0 && self.q0 < 1.0) {
            return Err(ModelError::parameter(
                muscle,
                "q0",
                self.q0,
                "must be in (0, 1)",
            ));
        }
        Ok(())
    }
}

/// The body a path point is fixed to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Body {
    /// Thorax (ground); points in world coordinates.
    Thorax,
    /// Upper arm; points in its CoM frame.
    UpperArm,
    /// Forearm (hand lumped in); points in its CoM frame.
    Forearm,
}

/// A point in the movement plane (x anterior, z superior) fixed to a body [m].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BodyPoint {
    /// Body the point is fixed to.
    pub body: Body,
    /// Coordinates (x, z) in the body's frame [m].
    pub p: [f64; 2],
}

/// A via-ellipse of Hammer et al. (2019) as it acts in the plane (model-spec §4.2): a slot
/// from `r` to `r + 2·R_y(α)·(0, 0, h)` in its body's frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViaEllipse {
    /// Body the ellipse is fixed to.
    pub body: Body,
    /// Attachment point r on the rim, (x, z) in the body frame [m].
    pub r: [f64; 2],
    /// Semi-axis |H| in the movement plane [m].
    pub h: f64,
    /// Euler angle α about y [rad].
    pub angle: f64,
}

impl ViaEllipse {
    /// The slot vector 2·R_y(α)·(0, 0, h) in the body frame [m].
    pub fn slot(&self) -> [f64; 2] {
        [
            2.0 * self.h * self.angle.sin(),
            2.0 * self.h * self.angle.cos(),
        ]
    }
}

/// Path of one muscle: origin → ellipse 1 → ellipse 2 → insertion (model-spec §4.3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathParams {
    /// Origin.
    pub origin: BodyPoint,
    /// The two via-ellipses in path order.
    pub ellipses: [ViaEllipse; N_ELLIPSES],
    /// Insertion.
    pub insertion: BodyPoint,
}

/// Everything about one muscle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MuscleParams {
    /// Contraction dynamics.
    pub mtu: MtuParams,
    /// Activation dynamics.
    pub activation: ActivationParams,
    /// Path geometry.
    pub path: PathParams,
}

/// One rigid segment (model-spec §3.2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SegmentParams {
    /// Mass [kg].
    pub mass: f64,
    /// Distance of the CoM from the proximal joint [m].
    pub com: f64,
    /// Distance from the proximal to the distal joint (wrist for the forearm) [m].
    pub length: f64,
    /// Moment of inertia about the CoM, about the joint axis [kg m²].
    pub inertia: f64,
}

/// The skeleton (model-spec §3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SkeletonParams {
    /// Shoulder joint centre J_s, (x, z) in the thorax frame [m].
    pub shoulder: [f64; 2],
    /// Upper arm.
    pub upper_arm: SegmentParams,
    /// Forearm with the hand lumped in.
    pub forearm: SegmentParams,
    /// Magnitude of gravity, acting along −z when enabled [m/s²].
    pub gravity: f64,
    /// Passive viscous damping of each joint (shoulder, elbow) [N m s/rad]. The group's
    /// model has none; the exoskeleton's own damping belongs here.
    pub joint_damping: [f64; N_JOINTS],
    /// Inertia added to each segment by attached hardware, e.g. the KINARM exoskeleton of
    /// Bhanpuri et al. 2014 (upper arm, forearm) [kg m²]. Unknown in the paper
    /// (model-spec §5, [U]); default 0.
    pub added_inertia: [f64; N_JOINTS],
}

/// How the plant is configured for an experiment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlantOptions {
    /// Lock the shoulder at `shoulder_angle` (the paper's experiments) or leave it free
    /// (the 2019 run).
    pub shoulder_locked: bool,
    /// Fixed shoulder anteversion angle when locked [rad] (paper: 30°).
    pub shoulder_angle: f64,
    /// Apply gravity (false for the horizontal-plane experiments).
    pub gravity: bool,
    /// Muscles produce force; false gives the torque-driven comparison model.
    pub muscles: bool,
}

impl Default for PlantOptions {
    fn default() -> Self {
        Self {
            shoulder_locked: true,
            shoulder_angle: 30f64.to_radians(),
            gravity: false,
            muscles: true,
        }
    }
}

/// All parameters of the plant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmParams {
    /// The six muscles in [`MUSCLE_NAMES`] order.
    pub muscles: [MuscleParams; N_MUSCLES],
    /// The skeleton.
    pub skeleton: SkeletonParams,
    /// Experiment configuration.
    pub options: PlantOptions,
}

const fn thorax(x: f64, z: f64) -> BodyPoint {
    BodyPoint {
        body: Body::Thorax,
        p: [x, z],
    }
}
const fn upper(x: f64, z: f64) -> BodyPoint {
    BodyPoint {
        body: Body::UpperArm,
        p: [x, z],
    }
}
const fn fore(x: f64, z: f64) -> BodyPoint {
    BodyPoint {
        body: Body::Forearm,
        p: [x, z],
    }
}
fn ellipse(body: Body, x: f64, z: f64, h: f64, angle_deg: f64) -> ViaEllipse {
    ViaEllipse {
        body,
        r: [x, z],
        h,
        angle: angle_deg.to_radians(),
    }
}

impl ArmParams {
    /// The group's 2019 Arm26 model (source S4) with the paper's experiment options
    /// (shoulder locked at 30°, no gravity, muscles on).
    pub fn arm26_2019() -> Self {
        use Body::{Forearm as F, Thorax as T, UpperArm as U};
        // F_max [N], l_CE,opt [m], l_SEE,0 [m]: model-spec §3.4 (S4).
        let mtu = [
            MtuParams::arm26_2019(838.0, 0.134, 0.039),
            MtuParams::arm26_2019(1207.0, 0.140, 0.066),
            MtuParams::arm26_2019(1420.0, 0.092, 0.182),
            MtuParams::arm26_2019(1550.0, 0.093, 0.187),
            MtuParams::arm26_2019(414.0, 0.151, 0.245),
            MtuParams::arm26_2019(603.0, 0.152, 0.260),
        ];
        // Paths: model-spec §4.3 (S4 `PM.Deflection`); thorax points are absolute.
        let paths = [
            PathParams {
                origin: thorax(0.0, 0.05),
                ellipses: [
                    ellipse(T, 0.025, 0.04, 1e-4, 0.0),
                    ellipse(U, 0.02, 0.1, 1e-4, 90.0),
                ],
                insertion: upper(0.01, 0.045),
            },
            PathParams {
                origin: thorax(-0.035, 0.045),
                ellipses: [
                    ellipse(T, -0.04, -0.01, 1e-4, 0.0),
                    ellipse(U, -0.02, 0.1, 1e-4, 90.0),
                ],
                insertion: upper(-0.01, 0.045),
            },
            PathParams {
                origin: upper(0.01, 0.038),
                ellipses: [
                    ellipse(U, 0.0, -0.132, 0.005, 90.0),
                    ellipse(F, 0.01, 0.135, 0.003, 90.0),
                ],
                insertion: fore(0.01, 0.12),
            },
            PathParams {
                origin: upper(-0.022, 0.0605),
                ellipses: [
                    ellipse(U, -0.0225, -0.165, 5e-5, -90.0),
                    ellipse(F, 0.0, 0.1975, 0.03, -60.0),
                ],
                insertion: fore(-0.0225, 0.1925),
            },
            PathParams {
                origin: thorax(0.03, 0.02),
                ellipses: [
                    ellipse(U, 0.018, -0.1425, 1e-4, 90.0),
                    ellipse(F, 0.012, 0.125, 1e-4, 0.0),
                ],
                insertion: fore(0.012, 0.12),
            },
            PathParams {
                origin: thorax(-0.02, -0.03),
                ellipses: [
                    ellipse(U, -0.0225, -0.165, 1e-5, -90.0),
                    ellipse(F, 0.0, 0.1975, 0.03, -60.0),
                ],
                insertion: fore(-0.0225, 0.1925),
            },
        ];
        let muscles = core::array::from_fn(|i| MuscleParams {
            mtu: mtu[i],
            activation: ActivationParams::default(),
            path: paths[i],
        });
        Self {
            muscles,
            skeleton: SkeletonParams {
                // `PM.SegShoulder.p_joint_distal` = (0, −0.1816, 0): the plane y = −0.1816.
                shoulder: [0.0, 0.0],
                upper_arm: SegmentParams {
                    mass: 2.10,
                    com: 0.146,
                    length: 0.335,
                    inertia: 0.024,
                },
                forearm: SegmentParams {
                    mass: 1.65,
                    com: 0.179,
                    length: 0.263,
                    inertia: 0.025,
                },
                gravity: 9.80665,
                joint_damping: [0.0, 0.0],
                added_inertia: [0.0, 0.0],
            },
            options: PlantOptions::default(),
        }
    }

    /// Checks every parameter; the error names the muscle or segment and the field.
    pub fn validate(&self) -> Result<(), ModelError> {
        for (m, name) in self.muscles.iter().zip(MUSCLE_NAMES) {
            m.mtu.validate(name)?;
            m.activation.validate(name)?;
            for (k, e) in m.path.ellipses.iter().enumerate() {
                let field = if k == 0 { "ellipse1.h" } else { "ellipse2.h" };
                if !(e.h.is_finite() && e.h >= 0.0) {
                    return Err(ModelError::parameter(
                        name,
                        field,
                        e.h,
                        "must be finite and >= 0",
                    ));
                }
                if !(e.angle.is_finite() && e.r.iter().all(|v| v.is_finite())) {
                    return Err(ModelError::parameter(
                        name,
                        field,
                        e.angle,
                        "must be finite",
                    ));
                }
            }
        }
        let sk = &self.skeleton;
        for (seg, s) in [("upper_arm", &sk.upper_arm), ("forearm", &sk.forearm)] {
            for (field, v) in [("mass", s.mass), ("com", s.com), ("length", s.length)] {
                if !(v.is_finite() && v >= 0.0) {
                    return Err(ModelError::parameter(
                        seg,
                        field,
                        v,
                        "must be finite and >= 0",
                    ));
                }
            }
            if !(s.inertia.is_finite() && s.inertia > 0.0) {
                return Err(ModelError::parameter(
                    seg,
                    "inertia",
                    s.inertia,
                    "must be > 0",
                ));
            }
        }
        if !(sk.gravity.is_finite() && sk.gravity >= 0.0) {
            return Err(ModelError::parameter(
                "skeleton",
                "gravity",
                sk.gravity,
                "must be >= 0",
            ));
        }
        for (j, name) in JOINT_NAMES.iter().enumerate() {
            if !sk.joint_damping[j].is_finite() {
                return Err(ModelError::parameter(
                    name,
                    "joint_damping",
                    sk.joint_damping[j],
                    "must be finite",
                ));
            }
            if !sk.added_inertia[j].is_finite() {
                return Err(ModelError::parameter(
                    name,
                    "added_inertia",
                    sk.added_inertia[j],
                    "must be finite",
                ));
            }
        }
        if !self.options.shoulder_angle.is_finite() {
            return Err(ModelError::parameter(
                "shoulder",
                "locked_angle",
                self.options.shoulder_angle,
                "must be finite",
            ));
        }
        Ok(())
    }
}

impl Default for ArmParams {
    fn default() -> Self {
        Self::arm26_2019()
    }
}
