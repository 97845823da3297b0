//! The FMI 2.0 Co-Simulation call-sequence state machine: the states an
//! instance can be in and, per function, the mask of states in which the
//! function may be called (FMI 2.0 section 4.2.4, and `MASK_fmi2*` of
//! modelica/Reference-FMUs). [`functions`](super::functions) checks the
//! instance's state against the mask before it checks any argument.

/// The call-sequence states of the FMI 2.0 Co-Simulation state machine
/// (section 4.2.4). `StepInProgress` and `StepCanceled` are never entered
/// (no asynchronous steps) but are kept so the masks read like the table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum State {
    /// After `fmi2Instantiate` / `fmi2Reset`.
    Instantiated = 0,
    /// Between `fmi2EnterInitializationMode` and `fmi2ExitInitializationMode`.
    InitializationMode = 1,
    /// Ready for `fmi2DoStep`.
    StepComplete = 2,
    /// Asynchronous step running (never entered).
    StepInProgress = 3,
    /// `fmi2DoStep` returned `fmi2Discard`.
    StepFailed = 4,
    /// Asynchronous step canceled (never entered).
    StepCanceled = 5,
    /// After `fmi2Terminate`.
    Terminated = 6,
    /// After any `fmi2Error`: only getters, FMU state, reset and free.
    Error = 7,
    /// After `fmi2Fatal` (a caught panic): only free.
    Fatal = 8,
}

impl State {
    const ALL: [State; 9] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepInProgress,
        State::StepFailed,
        State::StepCanceled,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    /// This state's bit in an allowed-state mask.
    pub fn bit(self) -> u32 {
        1 << (self as u32)
    }

    /// The state with this code (`self as u8`).
    pub fn from_code(code: u8) -> Option<State> {
        State::ALL.get(code as usize).copied()
    }

    /// Name as in the standard's state machine.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepInProgress => "stepInProgress",
            State::StepFailed => "stepFailed",
            State::StepCanceled => "stepCanceled",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }
}

/// Allowed-state masks, one per function, from the FMI 2.0 Co-Simulation
/// call-sequence table (and `MASK_fmi2*` of modelica/Reference-FMUs).
pub mod mask {
    use super::State::*;

    const fn b(s: super::State) -> u32 {
        1 << (s as u32)
    }

    /// Every state but fatal.
    pub const NOT_FATAL: u32 = b(Instantiated)
        | b(InitializationMode)
        | b(StepComplete)
        | b(StepInProgress)
        | b(StepFailed)
        | b(StepCanceled)
        | b(Terminated)
        | b(Error);
    /// Every state.
    pub const ANY: u32 = NOT_FATAL | b(Fatal);
    /// `fmi2SetDebugLogging`.
    pub const SET_DEBUG_LOGGING: u32 = NOT_FATAL;
    /// `fmi2FreeInstance`: the table omits `fatal`; we free anyway, since
    /// refusing would only leak the instance.
    pub const FREE_INSTANCE: u32 = ANY;
    /// `fmi2SetupExperiment`.
    pub const SETUP_EXPERIMENT: u32 = b(Instantiated);
    /// `fmi2EnterInitializationMode`.
    pub const ENTER_INITIALIZATION_MODE: u32 = b(Instantiated);
    /// `fmi2ExitInitializationMode`.
    pub const EXIT_INITIALIZATION_MODE: u32 = b(InitializationMode);
    /// `fmi2Terminate`.
    pub const TERMINATE: u32 = b(StepComplete) | b(StepFailed);
    /// `fmi2Reset`.
    pub const RESET: u32 = b(Instantiated)
        | b(InitializationMode)
        | b(StepComplete)
        | b(StepFailed)
        | b(StepCanceled)
        | b(Terminated)
        | b(Error);
    /// `fmi2GetReal/Integer/Boolean/String` (not in `instantiated` in FMI
    /// 2.0 Co-Simulation; in `error` and `stepCanceled` for diagnostics).
    pub const GET: u32 = b(InitializationMode)
        | b(StepComplete)
        | b(StepFailed)
        | b(StepCanceled)
        | b(Terminated)
        | b(Error);
    /// `fmi2SetReal/Integer/Boolean/String` (which variables: see
    /// `Instance::check_settable`).
    pub const SET: u32 = b(Instantiated) | b(InitializationMode) | b(StepComplete);
    /// `fmi2Get/Set/FreeFMUstate`, `fmi2(De)SerializeFMUstate`,
    /// `fmi2SerializedFMUstateSize`.
    pub const FMU_STATE: u32 = RESET;
    /// `fmi2GetDirectionalDerivative`.
    pub const GET_DIRECTIONAL_DERIVATIVE: u32 = GET;
    /// `fmi2SetRealInputDerivatives`.
    pub const SET_REAL_INPUT_DERIVATIVES: u32 = SET;
    /// `fmi2GetRealOutputDerivatives`.
    pub const GET_REAL_OUTPUT_DERIVATIVES: u32 =
        b(StepComplete) | b(StepFailed) | b(StepCanceled) | b(Terminated) | b(Error);
    /// `fmi2DoStep`.
    pub const DO_STEP: u32 = b(StepComplete);
    /// `fmi2CancelStep`.
    pub const CANCEL_STEP: u32 = b(StepInProgress);
    /// `fmi2GetStatus` and `fmi2Get*Status`.
    pub const GET_STATUS: u32 = b(StepComplete) | b(StepInProgress) | b(StepFailed) | b(Terminated);
    /// Model Exchange functions: this FMU is Co-Simulation only, so they
    /// answer "not supported" in every live state.
    pub const MODEL_EXCHANGE: u32 = NOT_FATAL;
}
