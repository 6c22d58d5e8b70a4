//! The interface of the `Exoskeleton` FMU, shared by the FMU binary (`exo_fmu.rs`) and the
//! packaging code (`package.rs`) through `#[path]` modules, so the GUID compiled into the
//! binary and the GUID in the packaged `modelDescription.xml` can never disagree.
//!
//! The GUID is an FNV-1a (128 bit) fingerprint of the description template, computed at
//! compile time: it changes whenever the interface does.
//!
//! | index | name | vr | causality | unit | start |
//! |---|---|---|---|---|---|
//! | 1 | `time` | 0 | independent | s | |
//! | 2 | `arm.angle` | 1 | input | rad | 0 |
//! | 3 | `arm.velocity` | 2 | input | rad/s | 0 |
//! | 4 | `motor_torque` | 3 | input | N.m | 0 |
//! | 5 | `interaction_torque` | 4 | output | N.m | |
//! | 6 | `motor.torque` | 5 | output | N.m | |
//! | 7 | `stiffness` | 100 | parameter | N.m/rad | 20 |
//! | 8 | `damping` | 101 | parameter | N.m.s/rad | 1 |
//! | 9 | `reference_angle` | 102 | parameter | rad | π/2 (90°) |
//! | 10 | `motor.time_constant` | 103 | parameter | s | 0.005 |

/// The model identifier: the binary is `binaries/linux64/Exoskeleton.so`.
pub const MODEL_IDENTIFIER: &str = "Exoskeleton";

/// Value references (see the module table).
pub mod vr {
    /// `time` (independent).
    pub const TIME: u32 = 0;
    /// `arm.angle` input θ_arm [rad].
    pub const ARM_ANGLE: u32 = 1;
    /// `arm.velocity` input θ̇_arm [rad/s].
    pub const ARM_VELOCITY: u32 = 2;
    /// `motor_torque` input: the commanded motor torque u_m [N m].
    pub const MOTOR_TORQUE: u32 = 3;
    /// `interaction_torque` output τ [N m].
    pub const INTERACTION_TORQUE: u32 = 4;
    /// `motor.torque` output: the delivered motor torque τ_m (lag state) [N m].
    pub const MOTOR_STATE: u32 = 5;
    /// `stiffness` parameter k [N m/rad].
    pub const STIFFNESS: u32 = 100;
    /// `damping` parameter b [N m s/rad].
    pub const DAMPING: u32 = 101;
    /// `reference_angle` parameter θ_ref [rad].
    pub const REFERENCE_ANGLE: u32 = 102;
    /// `motor.time_constant` parameter T_m [s] (0: no lag).
    pub const MOTOR_TIME_CONSTANT: u32 = 103;
}

/// Start value of `stiffness` [N m/rad].
pub const DEFAULT_STIFFNESS: f64 = 20.0;
/// Start value of `damping` [N m s/rad].
pub const DEFAULT_DAMPING: f64 = 1.0;
/// Start value of `reference_angle` [rad] (90°, the end of the reference flexion).
pub const DEFAULT_REFERENCE_ANGLE: f64 = std::f64::consts::FRAC_PI_2;
/// Start value of `motor.time_constant` [s].
pub const DEFAULT_MOTOR_TIME_CONSTANT: f64 = 0.005;

/// The log categories declared in the description, in this order.
pub const LOG_CATEGORIES: [&str; 3] = ["logStatusWarning", "logStatusError", "logCalls"];

/// The description with `@GUID@` in place of the GUID. Start values must match the
/// `DEFAULT_*` constants (checked by a test in `tests/exoskeleton.rs`).
const TEMPLATE: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Exoskeleton" guid="@GUID@" description="1-DOF elbow exoskeleton: spring-damper to a fixed reference angle plus a first-order-lag motor torque; tau = k (theta_ref - theta_arm) + b (0 - dtheta_arm) + tau_m, flexion positive (as Arm26)" generationTool="arm26 examples/exoskeleton" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Exoskeleton" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="false" canSerializeFMUstate="false" providesDirectionalDerivative="false" />
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1" />
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1" />
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1" />
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2" />
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1" />
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1" />
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusWarning" description="warnings" />
    <Category name="logStatusError" description="errors: refused values, unknown value references, calls in the wrong state" />
    <Category name="logCalls" description="debug: state transitions" />
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001" />
  <ModelVariables>
    <ScalarVariable name="time" valueReference="0" description="simulation time" causality="independent" variability="continuous">
      <Real unit="s" />
    </ScalarVariable>
    <ScalarVariable name="arm.angle" valueReference="1" description="arm elbow angle theta_arm, flexion positive" causality="input" variability="continuous">
      <Real unit="rad" start="0" />
    </ScalarVariable>
    <ScalarVariable name="arm.velocity" valueReference="2" description="arm elbow angular velocity dtheta_arm, flexion positive" causality="input" variability="continuous">
      <Real unit="rad/s" start="0" />
    </ScalarVariable>
    <ScalarVariable name="motor_torque" valueReference="3" description="commanded motor torque u_m, flexion positive" causality="input" variability="continuous">
      <Real unit="N.m" start="0" />
    </ScalarVariable>
    <ScalarVariable name="interaction_torque" valueReference="4" description="torque of the exoskeleton on the arm, flexion positive: k (theta_ref - theta_arm) - b dtheta_arm + tau_m" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="motor.torque" valueReference="5" description="delivered motor torque tau_m: T_m dtau_m/dt = u_m - tau_m (tau_m = u_m at initialization and when T_m = 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" />
    </ScalarVariable>
    <ScalarVariable name="stiffness" valueReference="100" description="spring stiffness k between reference and arm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m/rad" min="0" start="20" />
    </ScalarVariable>
    <ScalarVariable name="damping" valueReference="101" description="damping b between reference and arm" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" min="0" start="1" />
    </ScalarVariable>
    <ScalarVariable name="reference_angle" valueReference="102" description="fixed reference angle theta_ref of the exoskeleton, flexion positive" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" start="1.5707963267948966" />
    </ScalarVariable>
    <ScalarVariable name="motor.time_constant" valueReference="103" description="time constant T_m of the first-order motor lag (0: no lag)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" min="0" start="0.005" />
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies="2 3 4" />
      <Unknown index="6" dependencies="4" />
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5" />
      <Unknown index="6" />
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
"#;

/// FNV-1a, 128 bit, at compile time.
const fn fnv1a_128(bytes: &[u8]) -> u128 {
    const OFFSET: u128 = 0x6c62272e07bb014262b821756295c58d;
    const PRIME: u128 = 0x0000000001000000000000000000013B;
    let mut h = OFFSET;
    let mut i = 0;
    while i < bytes.len() {
        h ^= bytes[i] as u128;
        h = h.wrapping_mul(PRIME);
        i += 1;
    }
    h
}

/// The fingerprint of the template.
const FINGERPRINT: u128 = fnv1a_128(TEMPLATE.as_bytes());

/// The GUID, `{xxxxxxxx-xxxx-xxxx-xxxx-xxxxxxxxxxxx}`.
pub fn guid() -> String {
    let h = format!("{FINGERPRINT:032x}");
    format!(
        "{{{}-{}-{}-{}-{}}}",
        &h[0..8],
        &h[8..12],
        &h[12..16],
        &h[16..20],
        &h[20..32]
    )
}

/// The complete `modelDescription.xml`.
pub fn model_description_xml() -> String {
    TEMPLATE.replace("@GUID@", &guid())
}
