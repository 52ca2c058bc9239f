//! Co-Simulation: stepping, and the derivatives the FMU gives or declines.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use fmi2::error::CallError;
use fmi2::ffi::{out, slice, slice_mut, with_instance};
use fmi2::instance::Instance;
use fmi2::model::Fmu2Model;
use fmi2::types::fmi2Status;
use fmi2::variables::Kind;

use super::refuse;
use crate::state_machine as sm;
use crate::types::*;

/// Never legal: the FMU has no event mode to leave.
pub unsafe fn fmi3EnterStepMode<M: Fmu2Model>(instance: fmi3Instance) -> fmi3Status {
    let body = |_: &mut Instance<M>| -> Result<fmi2Status, CallError> { Ok(fmi2Status::fmi2OK) };
    // SAFETY: `instance` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(instance, sm::ENTER_STEP_MODE, body) }.into()
}

/// Advances from `currentCommunicationPoint` by `communicationStepSize`,
/// in substeps as fmi2DoStep. It never asks for event handling or to
/// terminate and never returns early; `lastSuccessfulTime` is the end of
/// the step, or after a discarded step the time the outputs hold for.
pub unsafe fn fmi3DoStep<M: Fmu2Model>(
    instance: fmi3Instance,
    currentCommunicationPoint: fmi3Float64,
    communicationStepSize: fmi3Float64,
    _noSetFMUStatePriorToCurrentPoint: fmi3Boolean,
    eventHandlingNeeded: *mut fmi3Boolean,
    terminateSimulation: *mut fmi3Boolean,
    earlyReturn: *mut fmi3Boolean,
    lastSuccessfulTime: *mut fmi3Float64,
) -> fmi3Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: four writable values by the FMI contract.
        let (event, terminate, early, last) = unsafe {
            (
                out(eventHandlingNeeded, "eventHandlingNeeded")?,
                out(terminateSimulation, "terminateSimulation")?,
                out(earlyReturn, "earlyReturn")?,
                out(lastSuccessfulTime, "lastSuccessfulTime")?,
            )
        };
        let result = inst.do_step(currentCommunicationPoint, communicationStepSize);
        *event = fmi3False;
        *terminate = fmi3False;
        *early = fmi3False;
        *last = inst.last_successful_time;
        match result? {
            Some(warning) => {
                inst.logger.warning(&format!("fmi3DoStep: {warning}"));
                Ok(fmi2Status::fmi2Warning)
            }
            None => Ok(fmi2Status::fmi2OK),
        }
    };
    // SAFETY: `instance` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(instance, sm::DO_STEP, body) }.into()
}

/// Declined: `maxOutputDerivativeOrder` is 0.
pub unsafe fn fmi3GetOutputDerivatives<M: Fmu2Model>(
    instance: fmi3Instance,
    _valueReferences: *const fmi3ValueReference,
    _nValueReferences: usize,
    _orders: *const fmi3Int32,
    _values: *mut fmi3Float64,
    _nValues: usize,
) -> fmi3Status {
    let message = "output derivatives are not provided (maxOutputDerivativeOrder = 0)".to_owned();
    // SAFETY: `instance` is NULL or a live instance of this FMU (FMI contract).
    unsafe { refuse::<M>(sm::GET_OUTPUT_DERIVATIVES, instance, message) }
}

/// Directional derivatives of outputs with respect to inputs, where the
/// model provides them: `sensitivity = d unknowns / d knowns * seed`,
/// arrays as their scalars in element order.
pub unsafe fn fmi3GetDirectionalDerivative<M: Fmu2Model>(
    instance: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    nUnknowns: usize,
    knowns: *const fmi3ValueReference,
    nKnowns: usize,
    seed: *const fmi3Float64,
    nSeed: usize,
    sensitivity: *mut fmi3Float64,
    nSensitivity: usize,
) -> fmi3Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: the four arrays hold the announced elements by the FMI contract.
        let (unknowns, knowns, seed, sensitivity) = unsafe {
            (
                slice(unknowns, nUnknowns, "unknowns[]")?,
                slice(knowns, nKnowns, "knowns[]")?,
                slice(seed, nSeed, "seed[]")?,
                slice_mut(sensitivity, nSensitivity, "sensitivity[]")?,
            )
        };
        let unknowns = inst.table.expand_arrays(unknowns, Kind::Real, "Float64")?;
        let knowns = inst.table.expand_arrays(knowns, Kind::Real, "Float64")?;
        if seed.len() != knowns.len() || sensitivity.len() != unknowns.len() {
            return Err(format!(
                "nSeed = {nSeed} and nSensitivity = {nSensitivity}, but the knowns hold {} values and the unknowns {}",
                knowns.len(),
                unknowns.len()
            )
            .into());
        }
        inst.directional_derivative(&unknowns, &knowns, seed, sensitivity)?;
        Ok(fmi2Status::fmi2OK)
    };
    // SAFETY: `instance` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(instance, sm::GET_DIRECTIONAL_DERIVATIVE, body) }.into()
}
