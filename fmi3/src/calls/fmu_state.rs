//! FMU states: the same saved states as FMI 2.0 (a state of one version
//! restores in the other), under FMI 3.0's names and byte type.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use fmi2::calls as shared;
use fmi2::model::Fmu2Model;

use crate::state_machine as sm;
use crate::types::*;

/// Saves the complete instance state.
pub unsafe fn fmi3GetFMUState<M: Fmu2Model>(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the contract is the FMI 2.0 function's, with the same types.
    unsafe { shared::get_fmu_state::<M>(sm::GET_FMU_STATE, instance, FMUState) }.into()
}

/// Restores a saved state (all or nothing); from the error state too.
pub unsafe fn fmi3SetFMUState<M: Fmu2Model>(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the contract is the FMI 2.0 function's, with the same types.
    unsafe { shared::set_fmu_state::<M>(sm::SET_FMU_STATE, instance, FMUState) }.into()
}

/// Frees a saved state and sets `*FMUState` to NULL; NULL is ignored.
pub unsafe fn fmi3FreeFMUState<M: Fmu2Model>(
    instance: fmi3Instance,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: the contract is the FMI 2.0 function's, with the same types.
    unsafe { shared::free_fmu_state::<M>(sm::FREE_FMU_STATE, instance, FMUState) }.into()
}

/// Size in bytes of the serialized form of a state.
pub unsafe fn fmi3SerializedFMUStateSize<M: Fmu2Model>(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: the contract is the FMI 2.0 function's, with the same types.
    unsafe {
        shared::serialized_fmu_state_size::<M>(
            sm::SERIALIZED_FMU_STATE_SIZE,
            instance,
            FMUState,
            size,
        )
    }
    .into()
}

/// Writes the serialized form of a state into the host's buffer.
pub unsafe fn fmi3SerializeFMUState<M: Fmu2Model>(
    instance: fmi3Instance,
    FMUState: fmi3FMUState,
    serializedState: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: the contract is the FMI 2.0 function's; its bytes are C
    // chars, of the same size and alignment as fmi3Byte.
    unsafe {
        shared::serialize_fmu_state::<M>(
            sm::SERIALIZE_FMU_STATE,
            instance,
            FMUState,
            serializedState.cast(),
            size,
        )
    }
    .into()
}

/// Parses a serialized state into `*FMUState` (allocated when NULL).
/// Damaged or foreign bytes are rejected with a message.
pub unsafe fn fmi3DeserializeFMUState<M: Fmu2Model>(
    instance: fmi3Instance,
    serializedState: *const fmi3Byte,
    size: usize,
    FMUState: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: as in fmi3SerializeFMUState.
    unsafe {
        shared::deserialize_fmu_state::<M>(
            sm::DESERIALIZE_FMU_STATE,
            instance,
            serializedState.cast(),
            size,
            FMUState,
        )
    }
    .into()
}
