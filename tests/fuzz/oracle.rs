//! The harness's own model of the FMI 2.0 Co-Simulation calling sequence, written from the
//! standard (FMI 2.0.4 §4.2.4 "State Machine of Calling Sequence from Master to Slave",
//! §2.1.3 "Status Returned by Functions") and the project checklist
//! (`docs/fmi2-checklist.md` §3, which reproduces the Reference-FMUs' masks). It
//! does not call the crate's table (`crates/fmi2-export/src/state_machine.rs`).

/// The 34 functions, in header order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Func {
    GetTypesPlatform,
    GetVersion,
    SetDebugLogging,
    Instantiate,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFmuState,
    SetFmuState,
    FreeFmuState,
    SerializedFmuStateSize,
    SerializeFmuState,
    DeSerializeFmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl Func {
    pub const ALL: [Func; 34] = [
        Func::GetTypesPlatform,
        Func::GetVersion,
        Func::SetDebugLogging,
        Func::Instantiate,
        Func::FreeInstance,
        Func::SetupExperiment,
        Func::EnterInitializationMode,
        Func::ExitInitializationMode,
        Func::Terminate,
        Func::Reset,
        Func::GetReal,
        Func::GetInteger,
        Func::GetBoolean,
        Func::GetString,
        Func::SetReal,
        Func::SetInteger,
        Func::SetBoolean,
        Func::SetString,
        Func::GetFmuState,
        Func::SetFmuState,
        Func::FreeFmuState,
        Func::SerializedFmuStateSize,
        Func::SerializeFmuState,
        Func::DeSerializeFmuState,
        Func::GetDirectionalDerivative,
        Func::SetRealInputDerivatives,
        Func::GetRealOutputDerivatives,
        Func::DoStep,
        Func::CancelStep,
        Func::GetStatus,
        Func::GetRealStatus,
        Func::GetIntegerStatus,
        Func::GetBooleanStatus,
        Func::GetStringStatus,
    ];

    pub fn index(self) -> usize {
        self as usize
    }

    pub fn name(self) -> &'static str {
        match self {
            Func::GetTypesPlatform => "fmi2GetTypesPlatform",
            Func::GetVersion => "fmi2GetVersion",
            Func::SetDebugLogging => "fmi2SetDebugLogging",
            Func::Instantiate => "fmi2Instantiate",
            Func::FreeInstance => "fmi2FreeInstance",
            Func::SetupExperiment => "fmi2SetupExperiment",
            Func::EnterInitializationMode => "fmi2EnterInitializationMode",
            Func::ExitInitializationMode => "fmi2ExitInitializationMode",
            Func::Terminate => "fmi2Terminate",
            Func::Reset => "fmi2Reset",
            Func::GetReal => "fmi2GetReal",
            Func::GetInteger => "fmi2GetInteger",
            Func::GetBoolean => "fmi2GetBoolean",
            Func::GetString => "fmi2GetString",
            Func::SetReal => "fmi2SetReal",
            Func::SetInteger => "fmi2SetInteger",
            Func::SetBoolean => "fmi2SetBoolean",
            Func::SetString => "fmi2SetString",
            Func::GetFmuState => "fmi2GetFMUstate",
            Func::SetFmuState => "fmi2SetFMUstate",
            Func::FreeFmuState => "fmi2FreeFMUstate",
            Func::SerializedFmuStateSize => "fmi2SerializedFMUstateSize",
            Func::SerializeFmuState => "fmi2SerializeFMUstate",
            Func::DeSerializeFmuState => "fmi2DeSerializeFMUstate",
            Func::GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            Func::SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            Func::GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Func::DoStep => "fmi2DoStep",
            Func::CancelStep => "fmi2CancelStep",
            Func::GetStatus => "fmi2GetStatus",
            Func::GetRealStatus => "fmi2GetRealStatus",
            Func::GetIntegerStatus => "fmi2GetIntegerStatus",
            Func::GetBooleanStatus => "fmi2GetBooleanStatus",
            Func::GetStringStatus => "fmi2GetStringStatus",
        }
    }
}

/// The states of the CS state machine an instance of a synchronous FMU can be in
/// (StepInProgress and StepCanceled need fmi2Pending, which Arm26 never returns).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum St {
    Instantiated,
    InitializationMode,
    StepComplete,
    StepFailed,
    Terminated,
}

impl St {
    pub const ALL: [St; 5] = [
        St::Instantiated,
        St::InitializationMode,
        St::StepComplete,
        St::StepFailed,
        St::Terminated,
    ];
}

/// Whether the standard allows `f` in state `s` (§4.2.4 table; checklist §3).
pub fn allowed(f: Func, s: St) -> bool {
    use St::*;
    let states: &[St] = match f {
        // no instance involved
        Func::GetTypesPlatform | Func::GetVersion | Func::Instantiate => &St::ALL,
        Func::SetDebugLogging
        | Func::FreeInstance
        | Func::Reset
        | Func::GetFmuState
        | Func::SetFmuState
        | Func::FreeFmuState
        | Func::SerializedFmuStateSize
        | Func::SerializeFmuState
        | Func::DeSerializeFmuState => &St::ALL,
        Func::SetupExperiment | Func::EnterInitializationMode => &[Instantiated],
        Func::ExitInitializationMode => &[InitializationMode],
        Func::Terminate => &[StepComplete, StepFailed],
        Func::GetReal | Func::GetInteger | Func::GetBoolean | Func::GetString => {
            &[InitializationMode, StepComplete, StepFailed, Terminated]
        }
        Func::SetReal
        | Func::SetInteger
        | Func::SetBoolean
        | Func::SetString
        | Func::SetRealInputDerivatives => &[Instantiated, InitializationMode, StepComplete],
        Func::GetDirectionalDerivative => {
            &[InitializationMode, StepComplete, StepFailed, Terminated]
        }
        Func::GetRealOutputDerivatives => &[StepComplete, StepFailed, Terminated],
        Func::DoStep => &[StepComplete],
        // only in StepInProgress
        Func::CancelStep => &[],
        Func::GetStatus
        | Func::GetRealStatus
        | Func::GetIntegerStatus
        | Func::GetBooleanStatus
        | Func::GetStringStatus => &[StepComplete, StepFailed, Terminated],
    };
    states.contains(&s)
}

/// Whether the standard lets a master call `f` after an instance returned fmi2Error
/// (the "error" column of §4.2.4: diagnostics, FMU states, reset, free; §2.1.3: "it can be
/// tried to restart the simulation from a formerly stored FMU state by calling
/// fmi2SetFMUstate ... If not, ... fmi2FreeInstance or fmi2Reset must be called").
pub fn allowed_after_error(f: Func) -> bool {
    matches!(
        f,
        Func::GetTypesPlatform
            | Func::GetVersion
            | Func::Instantiate
            | Func::SetDebugLogging
            | Func::FreeInstance
            | Func::Reset
            | Func::GetReal
            | Func::GetInteger
            | Func::GetBoolean
            | Func::GetString
            | Func::GetFmuState
            | Func::SetFmuState
            | Func::FreeFmuState
            | Func::SerializedFmuStateSize
            | Func::SerializeFmuState
            | Func::DeSerializeFmuState
            | Func::GetDirectionalDerivative
            | Func::GetRealOutputDerivatives
    )
}

pub const OK: i32 = 0;
pub const WARNING: i32 = 1;
pub const DISCARD: i32 = 2;
pub const ERROR: i32 = 3;
pub const FATAL: i32 = 4;

pub fn status_name(s: i32) -> String {
    match s {
        OK => "OK".into(),
        WARNING => "Warning".into(),
        DISCARD => "Discard".into(),
        ERROR => "Error".into(),
        FATAL => "Fatal".into(),
        5 => "Pending".into(),
        x => format!("status {x}"),
    }
}

/// What a violated expectation rests on.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Basis {
    /// The FMI 2.0 standard itself.
    Standard,
    /// The project checklist (`docs/fmi2-checklist.md`).
    Checklist,
    /// The crate's documented behaviour (README, doc comments of `crates/fmi2-export/src` and `crates/arm26-fmu/src`), checked
    /// where the standard leaves the FMU free (e.g. after fmi2Error).
    Contract,
    /// A harness invariant: finite outputs, memory, no panic reaching the boundary.
    Invariant,
}

/// Known findings: differences between the crate and the standard (as read here) or the
/// project's requirements, found by this harness and reported rather than "fixed" in the
/// oracle. By default they are counted and listed; with `ARM26_FUZZ_STRICT=1` each
/// occurrence of a non-deliberate one is a failure like any other violation. A
/// *deliberate* deviation is a documented choice (see its doc and `crates/fmi2-export/src/entry.rs`):
/// counted and listed, also in strict mode, never a failure.
///
/// Fixed findings, now hard violations of the oracle (so a regression fails every run):
/// a runaway stepped with fmi2OK until the outputs were Inf (every step now checks the
/// state, the outputs and bounds of the joint speeds and angles), huge or tiny settings
/// that gave Inf/NaN outputs (every Real parameter and input has a declared range that
/// fmi2SetReal enforces), crafted FMU states with out-of-range settings or unphysical
/// state vectors (fmi2DeSerializeFMUstate runs the setters' checks and the step bounds),
/// fmi2SetupExperiment's tolerance leaving the range of the `tolerance` parameter (now
/// clamped with fmi2Warning), and fmi2Warning without a message once logStatusWarning was
/// switched off (non-OK statuses are now always logged).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Deviation {
    /// A status query the FMU cannot answer returns fmi2Error. FMI 2.0 §4.2.3
    /// (fmi2Get*Status): "If a status is required which cannot be retrieved by the slave it
    /// returns fmi2Discard"; §2.1.3 lists fmiGetXXXStatus among the functions that may
    /// return fmi2Discard. Deliberate: the project checklist §1 asks for fmi2Error
    /// ("Functions for unsupported capabilities (... asynchronous status) must exist, log
    /// a message, and return fmi2Error"), as the Reference FMUs do.
    StatusQueryError,
}

impl Deviation {
    pub const ALL: [Deviation; 1] = [Deviation::StatusQueryError];

    /// A documented choice rather than a defect: never a failure, also in strict mode.
    pub fn deliberate(self) -> bool {
        match self {
            Deviation::StatusQueryError => true,
        }
    }

    pub fn describe(self) -> &'static str {
        match self {
            Deviation::StatusQueryError => {
                "unavailable fmi2Get*Status kinds return fmi2Error, not fmi2Discard (FMI 2.0 §4.2.3, §2.1.3; deliberate: checklist §1)"
            }
        }
    }
}
