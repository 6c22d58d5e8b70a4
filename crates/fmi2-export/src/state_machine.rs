//! The FMI 2.0 Co-Simulation state machine in one table (after the masks of the
//! Reference-FMUs' `fmi2Functions.c`). Every exported function asks [`allowed`] first.

/// The state of an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Ready for fmi2DoStep.
    StepComplete,
    /// The last fmi2DoStep failed; the state before it is kept.
    StepFailed,
    /// After fmi2Terminate.
    Terminated,
    /// A panic was caught: nothing but fmi2FreeInstance works any more.
    Fatal,
}

/// The FMI calls that depend on the state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    /// fmi2SetDebugLogging.
    SetDebugLogging,
    /// fmi2SetupExperiment.
    SetupExperiment,
    /// fmi2EnterInitializationMode.
    EnterInitializationMode,
    /// fmi2ExitInitializationMode.
    ExitInitializationMode,
    /// fmi2Terminate.
    Terminate,
    /// fmi2Reset.
    Reset,
    /// fmi2GetReal/Integer/Boolean/String.
    Get,
    /// fmi2SetReal/Integer/Boolean/String.
    Set,
    /// fmi2Get/Set/Free/Serialize/DeSerialize FMUstate and SerializedFMUstateSize.
    FmuState,
    /// fmi2GetDirectionalDerivative.
    DirectionalDerivative,
    /// fmi2SetRealInputDerivatives.
    SetInputDerivatives,
    /// fmi2GetRealOutputDerivatives.
    GetOutputDerivatives,
    /// fmi2DoStep.
    DoStep,
    /// fmi2CancelStep.
    CancelStep,
    /// fmi2Get*Status.
    GetStatus,
}

impl Call {
    /// The FMI function name, for log lines.
    pub fn name(self) -> &'static str {
        match self {
            Call::SetDebugLogging => "fmi2SetDebugLogging",
            Call::SetupExperiment => "fmi2SetupExperiment",
            Call::EnterInitializationMode => "fmi2EnterInitializationMode",
            Call::ExitInitializationMode => "fmi2ExitInitializationMode",
            Call::Terminate => "fmi2Terminate",
            Call::Reset => "fmi2Reset",
            Call::Get => "fmi2Get*",
            Call::Set => "fmi2Set*",
            Call::FmuState => "fmi2*FMUstate",
            Call::DirectionalDerivative => "fmi2GetDirectionalDerivative",
            Call::SetInputDerivatives => "fmi2SetRealInputDerivatives",
            Call::GetOutputDerivatives => "fmi2GetRealOutputDerivatives",
            Call::DoStep => "fmi2DoStep",
            Call::CancelStep => "fmi2CancelStep",
            Call::GetStatus => "fmi2Get*Status",
        }
    }
}

/// Whether `call` may be made in `state` (FMI 2.0 §4.2.4 state machine).
pub fn allowed(call: Call, state: State) -> bool {
    use State::*;
    let states: &[State] = match call {
        Call::SetDebugLogging => &[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
        ],
        Call::SetupExperiment | Call::EnterInitializationMode => &[Instantiated],
        Call::ExitInitializationMode => &[InitializationMode],
        Call::Terminate => &[StepComplete, StepFailed],
        Call::Reset | Call::FmuState => &[
            Instantiated,
            InitializationMode,
            StepComplete,
            StepFailed,
            Terminated,
        ],
        Call::Get => &[InitializationMode, StepComplete, StepFailed, Terminated],
        Call::Set | Call::SetInputDerivatives => &[Instantiated, InitializationMode, StepComplete],
        Call::DirectionalDerivative => &[InitializationMode, StepComplete, StepFailed, Terminated],
        Call::GetOutputDerivatives => &[StepComplete, StepFailed, Terminated],
        Call::DoStep => &[StepComplete],
        // steps are synchronous: there is never a step in progress to cancel
        Call::CancelStep => &[],
        Call::GetStatus => &[StepComplete, StepFailed, Terminated],
    };
    states.contains(&state)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fatal_allows_nothing_and_do_step_only_when_complete() {
        for call in [
            Call::Get,
            Call::Set,
            Call::DoStep,
            Call::Reset,
            Call::FmuState,
            Call::Terminate,
        ] {
            assert!(!allowed(call, State::Fatal), "{call:?}");
        }
        assert!(allowed(Call::DoStep, State::StepComplete));
        for s in [
            State::Instantiated,
            State::InitializationMode,
            State::StepFailed,
            State::Terminated,
        ] {
            assert!(!allowed(Call::DoStep, s), "{s:?}");
        }
        assert!(
            !allowed(Call::Get, State::Instantiated),
            "FMI 2.0: no get before initialization"
        );
    }
}
