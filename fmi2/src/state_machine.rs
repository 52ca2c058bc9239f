//! The FMI 2.0 Co-Simulation instance states and, per function, the set of
//! states in which a call is legal (the calling-sequence table of the
//! standard, section 4.2.4). Each export checks its mask before doing
//! anything else; a call outside it is an "illegal call sequence".
//!
//! No asynchronous stepping is offered, so `stepInProgress` and
//! `stepCanceled` are never entered and `fmi2CancelStep` is never legal.

/// State of an instance.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum State {
    /// After fmi2Instantiate or fmi2Reset.
    Instantiated,
    /// Between fmi2EnterInitializationMode and fmi2ExitInitializationMode.
    InitializationMode,
    /// Ready for the next fmi2DoStep.
    StepComplete,
    /// A step was discarded (kept for the masks; this FMU reports step
    /// failures as fmi2Error and goes to `Error`).
    StepFailed,
    /// After fmi2Terminate.
    Terminated,
    /// After a function returned fmi2Error from a failed computation.
    Error,
    /// After an internal fault (a caught panic); only freeing is legal.
    Fatal,
}

impl State {
    /// Every state, for exhaustive tests.
    pub const ALL: [State; 7] = [
        State::Instantiated,
        State::InitializationMode,
        State::StepComplete,
        State::StepFailed,
        State::Terminated,
        State::Error,
        State::Fatal,
    ];

    /// The state's bit in a [`Call`] mask.
    pub const fn bit(self) -> u16 {
        1 << self as u16
    }

    /// The state's name as the standard writes it.
    pub fn name(self) -> &'static str {
        match self {
            State::Instantiated => "instantiated",
            State::InitializationMode => "initializationMode",
            State::StepComplete => "stepComplete",
            State::StepFailed => "stepFailed",
            State::Terminated => "terminated",
            State::Error => "error",
            State::Fatal => "fatal",
        }
    }
}

/// An exported function and the states in which it may be called.
#[derive(Debug, Clone, Copy)]
pub struct Call {
    /// C name of the function.
    pub name: &'static str,
    /// Bit set of [`State::bit`].
    pub mask: u16,
}

impl Call {
    /// Whether the function may be called in `state`.
    pub fn allowed_in(&self, state: State) -> bool {
        self.mask & state.bit() != 0
    }
}

/// Bit of `instantiated`.
pub const INST: u16 = State::Instantiated.bit();
/// Bit of `initializationMode`.
pub const INIT: u16 = State::InitializationMode.bit();
/// Bit of `stepComplete`.
pub const COMPLETE: u16 = State::StepComplete.bit();
/// Bit of `stepFailed`.
pub const FAILED: u16 = State::StepFailed.bit();
/// Bit of `terminated`.
pub const TERM: u16 = State::Terminated.bit();
/// Bit of `error`.
pub const ERR: u16 = State::Error.bit();
/// Bit of `fatal`.
pub const FATAL: u16 = State::Fatal.bit();

/// Every state but `Fatal`.
pub const ALIVE: u16 = INST | INIT | COMPLETE | FAILED | TERM | ERR;
/// Where values can be read: from initialization on, errors included, so
/// that the last good outputs stay readable after a failed step.
pub const READABLE: u16 = INIT | COMPLETE | FAILED | TERM | ERR;
/// Where inputs and (before the end of initialization) parameters are set.
pub const SETTABLE: u16 = INST | INIT | COMPLETE;

/// Defines a [`Call`] constant per `ID = "name", mask;` line and
/// `ALL_CALLS`, the list of them, for exhaustive tests.
#[macro_export]
macro_rules! call_table {
    ($($id:ident = $name:literal, $mask:expr;)+) => {
        $(
            #[doc = concat!("`", $name, "`.")]
            pub const $id: $crate::state_machine::Call =
                $crate::state_machine::Call { name: $name, mask: $mask };
        )+
        /// Every function of the table, for exhaustive tests.
        pub const ALL_CALLS: &[$crate::state_machine::Call] = &[$($id),+];
    };
}

crate::call_table! {
    SET_DEBUG_LOGGING = "fmi2SetDebugLogging", ALIVE;
    // Freeing must always be possible, even after a fault, or memory leaks.
    FREE_INSTANCE = "fmi2FreeInstance", ALIVE | FATAL;
    SETUP_EXPERIMENT = "fmi2SetupExperiment", INST;
    ENTER_INITIALIZATION_MODE = "fmi2EnterInitializationMode", INST;
    EXIT_INITIALIZATION_MODE = "fmi2ExitInitializationMode", INIT;
    TERMINATE = "fmi2Terminate", COMPLETE | FAILED;
    RESET = "fmi2Reset", ALIVE;
    GET_REAL = "fmi2GetReal", READABLE;
    GET_INTEGER = "fmi2GetInteger", READABLE;
    GET_BOOLEAN = "fmi2GetBoolean", READABLE;
    GET_STRING = "fmi2GetString", READABLE;
    SET_REAL = "fmi2SetReal", SETTABLE;
    SET_INTEGER = "fmi2SetInteger", SETTABLE;
    SET_BOOLEAN = "fmi2SetBoolean", SETTABLE;
    SET_STRING = "fmi2SetString", SETTABLE;
    GET_FMU_STATE = "fmi2GetFMUstate", ALIVE;
    // Setting a saved state is how a master recovers from a failed step.
    SET_FMU_STATE = "fmi2SetFMUstate", ALIVE;
    // States the host holds must stay freeable whatever became of the instance.
    FREE_FMU_STATE = "fmi2FreeFMUstate", ALIVE | FATAL;
    SERIALIZED_FMU_STATE_SIZE = "fmi2SerializedFMUstateSize", ALIVE;
    SERIALIZE_FMU_STATE = "fmi2SerializeFMUstate", ALIVE;
    DESERIALIZE_FMU_STATE = "fmi2DeSerializeFMUstate", ALIVE;
    GET_DIRECTIONAL_DERIVATIVE = "fmi2GetDirectionalDerivative", READABLE;
    SET_REAL_INPUT_DERIVATIVES = "fmi2SetRealInputDerivatives", SETTABLE;
    GET_REAL_OUTPUT_DERIVATIVES = "fmi2GetRealOutputDerivatives", COMPLETE | FAILED | TERM | ERR;
    DO_STEP = "fmi2DoStep", COMPLETE;
    // Only legal while an asynchronous step is pending, which never happens.
    CANCEL_STEP = "fmi2CancelStep", 0;
    // Error is included so that a master can ask for the last successful
    // time after a failed step.
    GET_STATUS = "fmi2GetStatus", COMPLETE | FAILED | TERM | ERR;
    GET_REAL_STATUS = "fmi2GetRealStatus", COMPLETE | FAILED | TERM | ERR;
    GET_INTEGER_STATUS = "fmi2GetIntegerStatus", COMPLETE | FAILED | TERM | ERR;
    GET_BOOLEAN_STATUS = "fmi2GetBooleanStatus", COMPLETE | FAILED | TERM | ERR;
    GET_STRING_STATUS = "fmi2GetStringStatus", COMPLETE | FAILED | TERM | ERR;
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fatal_allows_only_freeing() {
        for call in ALL_CALLS {
            assert_eq!(
                call.allowed_in(State::Fatal),
                call.name == "fmi2FreeInstance" || call.name == "fmi2FreeFMUstate",
                "{}",
                call.name
            );
        }
    }

    #[test]
    fn stepping_only_when_step_complete() {
        for state in State::ALL {
            assert_eq!(DO_STEP.allowed_in(state), state == State::StepComplete);
        }
    }

    #[test]
    fn parameters_phase_is_settable_but_not_readable_before_init() {
        assert!(SET_REAL.allowed_in(State::Instantiated));
        assert!(!GET_REAL.allowed_in(State::Instantiated));
        assert!(!SET_REAL.allowed_in(State::Error));
    }

    #[test]
    fn exported_function_count() {
        // 34 functions of FMI 2.0 CS minus the three that take no instance
        // (fmi2GetTypesPlatform, fmi2GetVersion, fmi2Instantiate).
        assert_eq!(ALL_CALLS.len(), 31);
    }
}
