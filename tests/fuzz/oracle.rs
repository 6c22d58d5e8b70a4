//! The harness's own model of the FMI 2.0 Co-Simulation calling sequence, written from the
//! standard (FMI 2.0.4 §4.2.4 "State Machine of Calling Sequence from Master to Slave",
//! §2.1.3 "Status Returned by Functions") and the project checklist
//! (`shared/spec/fmi2-checklist.md` §3, which reproduces the Reference-FMUs' masks). It
//! does not call the crate's table (`src/fmi2/state_machine.rs`).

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
    /// The project checklist (`shared/spec/fmi2-checklist.md`).
    Checklist,
    /// The crate's documented behaviour (README, doc comments of `src/fmi2/`), checked
    /// where the standard leaves the FMU free (e.g. after fmi2Error).
    Contract,
    /// A harness invariant: finite outputs, memory, no panic reaching the boundary.
    Invariant,
}

/// Known findings: differences between the crate and the standard (as read here) or the
/// project's requirements, found by this harness and reported rather than "fixed" in the
/// oracle. By default they are counted and listed; with `ARM26_FUZZ_STRICT=1` each
/// occurrence is a failure like any other violation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Deviation {
    /// fmi2Warning returned without a log message after the master switched the
    /// logStatusWarning category off (fmi2SetDebugLogging). FMI 2.0 §2.1.3: on fmi2Warning
    /// "function logger was called"; §2.1.5: fmi2SetDebugLogging controls *debug* logging.
    WarningNotLogged,
    /// A status query the FMU cannot answer returns fmi2Error. FMI 2.0 §4.2.3
    /// (fmi2Get*Status): "If a status is required which cannot be retrieved by the slave it
    /// returns fmi2Discard"; §2.1.3 lists fmiGetXXXStatus among the functions that may
    /// return fmi2Discard. (The project checklist §1 asks for fmi2Error instead.)
    StatusQueryError,
    /// fmi2SetupExperiment's tolerance is stored in the `tolerance` parameter: the
    /// parameter changes without fmi2SetReal, and can leave its declared range
    /// [1e-12, 0.01] (fmi2SetupExperiment accepts (0, 1)). FMI 2.0 §2.2.7 (min/max).
    ToleranceParameterAliased,
    /// An FMU state deserialized from a mutated buffer with a valid checksum is accepted
    /// although it holds values the setters refuse (a stimulation or parameter outside its
    /// declared range) or that make fmi2GetReal return fmi2OK with Inf/NaN (a start time,
    /// a state vector far from physical). `src/fmi2/snapshot.rs` promises such buffers are
    /// rejected; checklist §7.8 (reject bad buffers), §7.10 (never a NaN output).
    CraftedStateNotValidated,
    /// A huge but finite parameter or input (e.g. an external torque of -1.8e308 N m) is
    /// accepted, and fmi2GetReal then returns fmi2OK with Inf/NaN outputs. Checklist §7.10;
    /// issue 6 ("never a NaN output": bounded outputs or a clean fmi2Error).
    ExtremeValuesNotFinite,
    /// A run that runs away (e.g. negative damping with an inertia change near the
    /// admissible limit) is stepped with fmi2OK to astronomically large but finite states
    /// (an elbow velocity of -1.4e199 rad/s was seen), until the derived outputs (constraint
    /// forces) overflow and fmi2GetReal returns fmi2OK with Inf. Checklist §7.10 ("if the
    /// state becomes non-finite, return fmi2Error"); issue 6 (bounded outputs or fmi2Error).
    RunawayNotStopped,
}

impl Deviation {
    pub const ALL: [Deviation; 6] = [
        Deviation::WarningNotLogged,
        Deviation::StatusQueryError,
        Deviation::ToleranceParameterAliased,
        Deviation::CraftedStateNotValidated,
        Deviation::ExtremeValuesNotFinite,
        Deviation::RunawayNotStopped,
    ];

    pub fn describe(self) -> &'static str {
        match self {
            Deviation::WarningNotLogged => {
                "fmi2Warning without a log message once logStatusWarning is switched off (FMI 2.0 §2.1.3 vs §2.1.5)"
            }
            Deviation::StatusQueryError => {
                "unavailable fmi2Get*Status kinds return fmi2Error, not fmi2Discard (FMI 2.0 §4.2.3, §2.1.3)"
            }
            Deviation::ToleranceParameterAliased => {
                "fmi2SetupExperiment's tolerance overwrites the `tolerance` parameter, even outside its declared [min, max] (FMI 2.0 §2.2.7)"
            }
            Deviation::ExtremeValuesNotFinite => {
                "huge finite parameters/inputs are accepted and give Inf/NaN outputs with fmi2OK (checklist §7.10, issue 6)"
            }
            Deviation::RunawayNotStopped => {
                "a runaway is stepped with fmi2OK to |velocity| ~ 1e199 rad/s until outputs are Inf, still fmi2OK (checklist §7.10, issue 6)"
            }
            Deviation::CraftedStateNotValidated => {
                "a re-checksummed mutated FMU state with out-of-range settings or Inf/NaN outputs is accepted (snapshot.rs doc, checklist §7.8, §7.10)"
            }
        }
    }
}
