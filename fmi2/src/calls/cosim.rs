//! Co-Simulation functions: stepping, input derivatives, status queries, and
//! the derivative functions this FMU declines.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use libc::c_int;

use crate::error::CallError;
use crate::ffi::{out, slice, slice_mut, with_instance};
use crate::instance::Instance;
use crate::model::Fmu2Model;
use crate::state_machine as sm;
use crate::types::*;

use fmi2Status::{fmi2Discard, fmi2OK};

/// Directional derivatives of outputs with respect to inputs, where the
/// model provides them (see `Fmu2Model::partial_derivative`).
pub unsafe fn fmi2GetDirectionalDerivative<M: Fmu2Model>(
    c: fmi2Component,
    vUnknown_ref: *const fmi2ValueReference,
    nUnknown: usize,
    vKnown_ref: *const fmi2ValueReference,
    nKnown: usize,
    dvKnown: *const fmi2Real,
    dvUnknown: *mut fmi2Real,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: the arrays hold nUnknown and nKnown elements by the FMI contract.
        let (unknowns, knowns, dv_known, dv_unknown) = unsafe {
            (
                slice(vUnknown_ref, nUnknown, "vUnknown_ref[]")?,
                slice(vKnown_ref, nKnown, "vKnown_ref[]")?,
                slice(dvKnown, nKnown, "dvKnown[]")?,
                slice_mut(dvUnknown, nUnknown, "dvUnknown[]")?,
            )
        };
        inst.directional_derivative(unknowns, knowns, dv_known, dv_unknown)
            .map(|()| fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::GET_DIRECTIONAL_DERIVATIVE, body) }
}

/// Sets first time derivatives of inputs for the next step.
pub unsafe fn fmi2SetRealInputDerivatives<M: Fmu2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: the three arrays hold `nvr` elements by the FMI contract.
        let (vr, order, value) = unsafe {
            (
                slice(vr, nvr, "vr[]")?,
                slice(order, nvr, "order[]")?,
                slice(value, nvr, "value[]")?,
            )
        };
        inst.set_input_derivatives(vr, order, value)
            .map(|()| fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::SET_REAL_INPUT_DERIVATIVES, body) }
}

/// Declined: `maxOutputDerivativeOrder` is 0.
pub unsafe fn fmi2GetRealOutputDerivatives<M: Fmu2Model>(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _nvr: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    let body = |_: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        Err("output derivatives are not provided (maxOutputDerivativeOrder = 0)".into())
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::GET_REAL_OUTPUT_DERIVATIVES, body) }
}

/// Advances from `currentCommunicationPoint` by `communicationStepSize`.
pub unsafe fn fmi2DoStep<M: Fmu2Model>(
    c: fmi2Component,
    currentCommunicationPoint: fmi2Real,
    communicationStepSize: fmi2Real,
    _noSetFMUStatePriorToCurrentPoint: fmi2Boolean,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        match inst.do_step(currentCommunicationPoint, communicationStepSize)? {
            Some(warning) => {
                inst.logger.warning(&format!("fmi2DoStep: {warning}"));
                Ok(fmi2Status::fmi2Warning)
            }
            None => Ok(fmi2OK),
        }
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::DO_STEP, body) }
}

/// Never legal: steps are synchronous, nothing is ever pending.
pub unsafe fn fmi2CancelStep<M: Fmu2Model>(c: fmi2Component) -> fmi2Status {
    let body = |_: &mut Instance<M>| -> Result<fmi2Status, CallError> { Ok(fmi2OK) };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::CANCEL_STEP, body) }
}

fn not_available<M: Fmu2Model>(
    inst: &Instance<M>,
    what: &str,
    kind: c_int,
) -> Result<fmi2Status, CallError> {
    inst.logger.warning(&format!(
        "{what}: status kind {kind} is not available (steps are synchronous)"
    ));
    Ok(fmi2Discard)
}

/// No status kind applies: steps never pend.
pub unsafe fn fmi2GetStatus<M: Fmu2Model>(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Status,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: a writable status by the FMI contract.
        unsafe { out(value, "value")? };
        not_available(inst, "fmi2GetStatus", s)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::GET_STATUS, body) }
}

/// `fmi2LastSuccessfulTime`: end time of the last successful step.
pub unsafe fn fmi2GetRealStatus<M: Fmu2Model>(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Real,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: a writable Real by the FMI contract.
        let value = unsafe { out(value, "value")? };
        if s == fmi2LastSuccessfulTime {
            *value = inst.last_successful_time;
            Ok(fmi2OK)
        } else {
            not_available(inst, "fmi2GetRealStatus", s)
        }
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::GET_REAL_STATUS, body) }
}

/// No Integer status kinds exist.
pub unsafe fn fmi2GetIntegerStatus<M: Fmu2Model>(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: a writable Integer by the FMI contract.
        unsafe { out(value, "value")? };
        not_available(inst, "fmi2GetIntegerStatus", s)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::GET_INTEGER_STATUS, body) }
}

/// `fmi2Terminated`: always false, the slave never asks to stop.
pub unsafe fn fmi2GetBooleanStatus<M: Fmu2Model>(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: a writable Boolean by the FMI contract.
        let value = unsafe { out(value, "value")? };
        if s == fmi2Terminated {
            *value = fmi2False;
            Ok(fmi2OK)
        } else {
            not_available(inst, "fmi2GetBooleanStatus", s)
        }
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::GET_BOOLEAN_STATUS, body) }
}

/// No String status is available: nothing is ever pending.
pub unsafe fn fmi2GetStringStatus<M: Fmu2Model>(
    c: fmi2Component,
    s: c_int,
    value: *mut fmi2String,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: a writable string pointer by the FMI contract.
        unsafe { out(value, "value")? };
        not_available(inst, "fmi2GetStringStatus", s)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::GET_STRING_STATUS, body) }
}
