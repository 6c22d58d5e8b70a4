//! Value references of `Arm26.fmu`, the one source of truth for the variable table
//! (`variables.rs`), `modelDescription.xml` and the constants of `include/arm26.h`.
//!
//! Per-joint blocks take the joint index (`ARM26_JOINT_*`) as offset; per-muscle blocks
//! take `muscle index × ARM26_VR_MUSCLE_STRIDE` plus a field offset.

/// Joint index of the shoulder.
pub const ARM26_JOINT_SHOULDER: u32 = 0;
/// Joint index of the elbow.
pub const ARM26_JOINT_ELBOW: u32 = 1;

/// Muscle index: Shoulder_Anteversion.
pub const ARM26_MUSCLE_SHOULDER_ANTEVERSION: u32 = 0;
/// Muscle index: Shoulder_Retroversion.
pub const ARM26_MUSCLE_SHOULDER_RETROVERSION: u32 = 1;
/// Muscle index: Elbow_flexor.
pub const ARM26_MUSCLE_ELBOW_FLEXOR: u32 = 2;
/// Muscle index: Elbow_extensor.
pub const ARM26_MUSCLE_ELBOW_EXTENSOR: u32 = 3;
/// Muscle index: biart_flexor.
pub const ARM26_MUSCLE_BIART_FLEXOR: u32 = 4;
/// Muscle index: biart_extensor.
pub const ARM26_MUSCLE_BIART_EXTENSOR: u32 = 5;

/// Input: stimulation of muscle i, + muscle index [–].
pub const ARM26_VR_STIMULATION: u32 = 1;
/// Input: external torque on a joint, + joint index [N m].
pub const ARM26_VR_EXTERNAL_TORQUE: u32 = 7;
/// Input: extra damping on a joint, + joint index [N m s/rad].
pub const ARM26_VR_EXTRA_DAMPING: u32 = 9;
/// Input: extra inertia on a segment, + joint index [kg m²].
pub const ARM26_VR_EXTRA_INERTIA: u32 = 11;

/// Output: joint angle, + joint index [rad].
pub const ARM26_VR_ANGLE: u32 = 100;
/// Output: joint velocity, + joint index [rad/s].
pub const ARM26_VR_VELOCITY: u32 = 102;
/// Output: joint acceleration, + joint index [rad/s²].
pub const ARM26_VR_ACCELERATION: u32 = 104;
/// Output: net muscle torque on a joint, + joint index [N m].
pub const ARM26_VR_MUSCLE_TORQUE: u32 = 106;
/// Output: joint constraint force, x component, + joint index [N].
pub const ARM26_VR_CONSTRAINT_FORCE_X: u32 = 108;
/// Output: joint constraint force, z component, + joint index [N].
pub const ARM26_VR_CONSTRAINT_FORCE_Z: u32 = 110;
/// Output: joint constraint force magnitude, + joint index [N].
pub const ARM26_VR_CONSTRAINT_FORCE: u32 = 112;
/// Output: world x of the joint centre, + joint index [m].
pub const ARM26_VR_POSITION_X: u32 = 114;
/// Output: world z of the joint centre, + joint index [m].
pub const ARM26_VR_POSITION_Z: u32 = 116;
/// Output: world x of the wrist (the forearm's distal end) [m].
pub const ARM26_VR_WRIST_X: u32 = 118;
/// Output: world z of the wrist [m].
pub const ARM26_VR_WRIST_Z: u32 = 119;

/// First per-muscle output; + muscle index × stride + field offset.
pub const ARM26_VR_MUSCLE_OUTPUTS: u32 = 1000;
/// Distance between the blocks of two muscles.
pub const ARM26_VR_MUSCLE_STRIDE: u32 = 100;
/// Muscle output offset: stimulation seen (after clamping to [0, 1]) [–].
pub const ARM26_MUSCLE_U_SEEN: u32 = 0;
/// Muscle output offset: Hatze γ [–].
pub const ARM26_MUSCLE_GAMMA: u32 = 1;
/// Muscle output offset: activity q [–].
pub const ARM26_MUSCLE_ACTIVATION: u32 = 2;
/// Muscle output offset: CE length [m].
pub const ARM26_MUSCLE_L_CE: u32 = 3;
/// Muscle output offset: CE velocity [m/s].
pub const ARM26_MUSCLE_V_CE: u32 = 4;
/// Muscle output offset: MTU length [m].
pub const ARM26_MUSCLE_L_MTU: u32 = 5;
/// Muscle output offset: MTU velocity [m/s].
pub const ARM26_MUSCLE_V_MTU: u32 = 6;
/// Muscle output offset: MTU force [N].
pub const ARM26_MUSCLE_F_MTU: u32 = 7;
/// Muscle output offset: CE force [N].
pub const ARM26_MUSCLE_F_CE: u32 = 8;
/// Muscle output offset: PEE force [N].
pub const ARM26_MUSCLE_F_PEE: u32 = 9;
/// Muscle output offset: SEE force [N].
pub const ARM26_MUSCLE_F_SEE: u32 = 10;
/// Muscle output offset: SDE force [N].
pub const ARM26_MUSCLE_F_SDE: u32 = 11;
/// Muscle output offset: isometric force–length factor [–].
pub const ARM26_MUSCLE_F_ISOM: u32 = 12;
/// Muscle output offset: moment arm about the shoulder [m].
pub const ARM26_MUSCLE_MOMENT_ARM_SHOULDER: u32 = 13;
/// Muscle output offset: moment arm about the elbow [m].
pub const ARM26_MUSCLE_MOMENT_ARM_ELBOW: u32 = 14;
/// Muscle output offset: contact force at ellipse 1, x [N]; z and magnitude follow; then
/// ellipse 2 at +3.
pub const ARM26_MUSCLE_CONTACT_FORCE: u32 = 15;
/// Muscle output offset: the path's points in the world, x then z of each: origin
/// (+0, +1), the deflection point at ellipse 1 (+2, +3) and at ellipse 2 (+4, +5), the
/// insertion (+6, +7) [m].
pub const ARM26_MUSCLE_PATH_POINTS: u32 = 30;

/// Parameter (Boolean): shoulder locked.
pub const ARM26_VR_SHOULDER_LOCKED: u32 = 5000;
/// Parameter (Boolean): gravity on.
pub const ARM26_VR_GRAVITY_ON: u32 = 5001;
/// Parameter (Boolean): muscles produce force (false: torque-driven model).
pub const ARM26_VR_MUSCLES_ACTIVE: u32 = 5002;
/// Parameter: locked shoulder angle [rad].
pub const ARM26_VR_SHOULDER_LOCKED_ANGLE: u32 = 5010;
/// Parameter: relative tolerance of the integrator [–].
pub const ARM26_VR_TOLERANCE: u32 = 5011;
/// Parameter: initial joint angle, + joint index [rad].
pub const ARM26_VR_INITIAL_ANGLE: u32 = 5012;
/// Parameter: initial joint velocity, + joint index [rad/s].
pub const ARM26_VR_INITIAL_VELOCITY: u32 = 5014;
/// Parameter: gravitational acceleration [m/s²].
pub const ARM26_VR_GRAVITY_ACCELERATION: u32 = 5016;
/// Parameter: passive joint damping, + joint index [N m s/rad].
pub const ARM26_VR_JOINT_DAMPING: u32 = 5017;
/// Parameter: inertia added to a segment (exoskeleton), + joint index [kg m²].
pub const ARM26_VR_ADDED_INERTIA: u32 = 5019;
/// Parameters of the upper arm: + 0 mass [kg], 1 CoM distance [m], 2 length [m],
/// 3 inertia about the CoM [kg m²].
pub const ARM26_VR_UPPER_ARM: u32 = 5030;
/// Parameters of the forearm, laid out as for the upper arm.
pub const ARM26_VR_FOREARM: u32 = 5040;
/// First per-muscle parameter; + muscle index × stride + field offset (MTU fields from 0,
/// activation fields from `ARM26_MUSCLE_ACTIVATION_PARAMS`).
pub const ARM26_VR_MUSCLE_PARAMS: u32 = 6000;
/// Offset of the activation parameters inside a muscle's parameter block.
pub const ARM26_MUSCLE_ACTIVATION_PARAMS: u32 = 50;
