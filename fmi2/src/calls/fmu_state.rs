//! FMU state functions: get, set, free, serialize, deserialize. A state is a
//! `Box<SavedState>` handed to the host as an opaque pointer; the host owns
//! it until fmi2FreeFMUstate.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use crate::error::CallError;
use crate::ffi::{out, slice, slice_mut, with_instance};
use crate::instance::Instance;
use crate::model::Fmu2Model;
use crate::serialize::SavedState;
use crate::state_machine::Call;
use crate::types::*;

use fmi2Status::fmi2OK;

/// Views a host-held FMU state.
///
/// # Safety
/// `state` must be NULL or a live pointer from this FMU's fmi2GetFMUstate or
/// fmi2DeSerializeFMUstate.
unsafe fn saved<'a, M: Fmu2Model>(state: fmi2FMUstate) -> Result<&'a SavedState<M>, String> {
    // SAFETY: NULL or a live `Box<SavedState>` pointer by the contract.
    unsafe { state.cast::<SavedState<M>>().as_ref() }.ok_or_else(|| "FMUstate is NULL".to_owned())
}

/// Stores `value` in `*slot`, reusing the state already there if any (the
/// standard lets the host pass a previous state to be overwritten).
///
/// # Safety
/// `*slot` must be NULL or a live pointer from this FMU.
unsafe fn store<M: Fmu2Model>(slot: &mut fmi2FMUstate, value: SavedState<M>) {
    // SAFETY: NULL or a live, exclusively used `Box<SavedState>` pointer.
    match unsafe { slot.cast::<SavedState<M>>().as_mut() } {
        Some(existing) => *existing = value,
        None => *slot = Box::into_raw(Box::new(value)).cast(),
    }
}

/// Saves the complete instance state.
pub unsafe fn get_fmu_state<M: Fmu2Model>(
    call: Call,
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: the host passes a writable slot holding NULL or a state of ours.
        unsafe { store(out(FMUstate, "FMUstate")?, inst.save()) };
        Ok(fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, call, body) }
}

/// Restores a saved state (all or nothing); from the error state too.
pub unsafe fn set_fmu_state<M: Fmu2Model>(
    call: Call,
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: NULL or a live state of ours by the FMI contract.
        let s = unsafe { saved::<M>(FMUstate)? };
        inst.load(s).map(|()| fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, call, body) }
}

/// Frees a saved state and sets `*FMUstate` to NULL; NULL is ignored.
pub unsafe fn free_fmu_state<M: Fmu2Model>(
    call: Call,
    c: fmi2Component,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let body = |_: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: the host passes a writable slot holding NULL or a state of ours.
        let slot = unsafe { out(FMUstate, "FMUstate")? };
        if !slot.is_null() {
            // SAFETY: a pointer from `Box::into_raw` in `store`, freed once:
            // the slot is cleared right after.
            drop(unsafe { Box::from_raw(slot.cast::<SavedState<M>>()) });
            *slot = std::ptr::null_mut();
        }
        Ok(fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, call, body) }
}

/// Size in bytes of the serialized form of a state.
pub unsafe fn serialized_fmu_state_size<M: Fmu2Model>(
    call: Call,
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    let body = |_: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: a live state of ours and a writable size, by the contract.
        let (s, size) = unsafe { (saved::<M>(FMUstate)?, out(size, "size")?) };
        *size = s.to_bytes().len();
        Ok(fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, call, body) }
}

/// Writes the serialized form of a state into the host's buffer.
pub unsafe fn serialize_fmu_state<M: Fmu2Model>(
    call: Call,
    c: fmi2Component,
    FMUstate: fmi2FMUstate,
    serializedState: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    let body = |_: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: a live state of ours and a buffer of `size` bytes.
        let (s, buffer) = unsafe {
            (
                saved::<M>(FMUstate)?,
                slice_mut(serializedState, size, "serializedState")?,
            )
        };
        let bytes = s.to_bytes();
        if buffer.len() < bytes.len() {
            return Err(format!(
                "the buffer holds {size} bytes, the state needs {} (ask for the serialized size first)",
                bytes.len()
            )
            .into());
        }
        for (b, &v) in buffer.iter_mut().zip(&bytes) {
            *b = v as fmi2Byte;
        }
        Ok(fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, call, body) }
}

/// Parses a serialized state into `*FMUstate` (allocated when NULL). Damaged
/// or foreign bytes are rejected with a message.
pub unsafe fn deserialize_fmu_state<M: Fmu2Model>(
    call: Call,
    c: fmi2Component,
    serializedState: *const fmi2Byte,
    size: usize,
    FMUstate: *mut fmi2FMUstate,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: a buffer of `size` bytes and a writable slot, by the contract.
        let (bytes, slot) = unsafe {
            (
                slice(serializedState, size, "serializedState")?,
                out(FMUstate, "FMUstate")?,
            )
        };
        let bytes: Vec<u8> = bytes.iter().map(|&b| b as u8).collect();
        let state = SavedState::<M>::from_bytes(&bytes, &inst.table)
            .map_err(|e| format!("rejected serialized state: {e}"))?;
        // SAFETY: the slot holds NULL or a state of ours.
        unsafe { store(slot, state) };
        Ok(fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, call, body) }
}
