//! The FMI 3.0 Co-Simulation calling sequence (section 4.2.4 of the
//! standard) for an FMU without event mode, on the states of the generic
//! layer: `StepComplete` is FMI 3.0's Step Mode and `StepFailed` its Step
//! Discarded, which a discarded fmi3DoStep enters as fmi2DoStep's enters
//! stepFailed. Event, configuration, reconfiguration, clock activation and
//! intermediate update modes are never entered.

use fmi2::state_machine::{Call, ALIVE, COMPLETE as STEP, ERR, FAILED as DISCARDED, FATAL};
use fmi2::state_machine::{INIT, INST, READABLE, SETTABLE, TERM};

fmi2::call_table! {
    SET_DEBUG_LOGGING = "fmi3SetDebugLogging", ALIVE;
    ENTER_INITIALIZATION_MODE = "fmi3EnterInitializationMode", INST;
    EXIT_INITIALIZATION_MODE = "fmi3ExitInitializationMode", INIT;
    TERMINATE = "fmi3Terminate", STEP | DISCARDED;
    RESET = "fmi3Reset", ALIVE;
    GET_FLOAT64 = "fmi3GetFloat64", READABLE;
    GET_INT32 = "fmi3GetInt32", READABLE;
    GET_BOOLEAN = "fmi3GetBoolean", READABLE;
    GET_STRING = "fmi3GetString", READABLE;
    SET_FLOAT64 = "fmi3SetFloat64", SETTABLE;
    SET_INT32 = "fmi3SetInt32", SETTABLE;
    SET_BOOLEAN = "fmi3SetBoolean", SETTABLE;
    SET_STRING = "fmi3SetString", SETTABLE;
    GET_FMU_STATE = "fmi3GetFMUState", ALIVE;
    // Setting a saved state is how a master recovers from a failed step.
    SET_FMU_STATE = "fmi3SetFMUState", ALIVE;
    // States the host holds must stay freeable whatever became of the instance.
    FREE_FMU_STATE = "fmi3FreeFMUState", ALIVE | FATAL;
    SERIALIZED_FMU_STATE_SIZE = "fmi3SerializedFMUStateSize", ALIVE;
    SERIALIZE_FMU_STATE = "fmi3SerializeFMUState", ALIVE;
    DESERIALIZE_FMU_STATE = "fmi3DeserializeFMUState", ALIVE;
    GET_DIRECTIONAL_DERIVATIVE = "fmi3GetDirectionalDerivative", READABLE;
    // Only legal in event mode, which an FMU without it never enters.
    ENTER_STEP_MODE = "fmi3EnterStepMode", 0;
    GET_OUTPUT_DERIVATIVES = "fmi3GetOutputDerivatives", STEP | DISCARDED | TERM | ERR;
    DO_STEP = "fmi3DoStep", STEP;
}

/// A function this FMU exports only to decline: legal wherever the
/// instance lives, so that the host hears why it is declined rather than
/// of a calling sequence.
pub const fn declined(name: &'static str) -> Call {
    Call { name, mask: ALIVE }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2::state_machine::State;

    #[test]
    fn stepping_only_in_step_mode() {
        for state in State::ALL {
            assert_eq!(DO_STEP.allowed_in(state), state == State::StepComplete);
        }
    }

    #[test]
    fn fatal_allows_only_freeing_states() {
        for call in ALL_CALLS {
            assert_eq!(
                call.allowed_in(State::Fatal),
                call.name == "fmi3FreeFMUState",
                "{}",
                call.name
            );
        }
    }

    #[test]
    fn every_name_is_an_fmi3_name() {
        for call in ALL_CALLS {
            assert!(call.name.starts_with("fmi3"), "{}", call.name);
        }
    }
}
