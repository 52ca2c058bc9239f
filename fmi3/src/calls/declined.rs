//! What FMI 3.0 offers and these FMUs decline: other interface types,
//! event mode, clocks, configuration mode, adjoint derivatives and
//! variable dependencies at run time, and the types no variable has. Each
//! is exported with its C signature (in `exports`) and fails with a
//! message that says why; none changes the instance.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use fmi2::error::CallError;
use fmi2::ffi::{c_str, guard, slice, with_instance};
use fmi2::instance::Instance;
use fmi2::logger::{Fmi3LogMessage, Logger, Sink};
use fmi2::model::Fmu2Model;
use fmi2::types::fmi2Status;

use super::refuse;
use crate::state_machine as sm;
use crate::types::*;

/// `name` fails: the FMU does not provide it, because `why`.
pub unsafe fn declined<M: Fmu2Model>(
    instance: fmi3Instance,
    name: &'static str,
    why: &str,
) -> fmi3Status {
    let message = format!("not provided: {why}");
    // SAFETY: `instance` is NULL or a live instance of this FMU (FMI contract).
    unsafe { refuse::<M>(sm::declined(name), instance, message) }
}

/// Get or set `name` of a type no variable of the FMU has: nothing to do
/// for no references, an unknown reference otherwise.
pub unsafe fn absent_type<M: Fmu2Model>(
    instance: fmi3Instance,
    name: &'static str,
    type_name: &str,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
) -> fmi3Status {
    let body = |_: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: `valueReferences` holds nValueReferences elements (FMI contract).
        let vr = unsafe { slice(valueReferences, nValueReferences, "valueReferences[]")? };
        match vr.first() {
            None => Ok(fmi2Status::fmi2OK),
            Some(r) => Err(format!(
                "unknown {type_name} value reference {r}: this FMU's variables are Float64, Int32, Boolean and String"
            )
            .into()),
        }
    };
    // SAFETY: `instance` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(instance, sm::declined(name), body) }.into()
}

/// Logs through the host's callback why `name` creates no instance.
///
/// # Safety
/// `instanceName` is NULL or NUL-terminated; `logMessage` is NULL or the
/// host's valid callback.
unsafe fn no_instance(
    name: &str,
    instanceName: fmi3String,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<Fmi3LogMessage>,
) -> fmi3Instance {
    guard(std::ptr::null_mut(), || {
        // SAFETY: NULL or NUL-terminated by the contract.
        let instance_name = unsafe { c_str(instanceName) }.unwrap_or_default();
        let sink = Sink::Fmi3 {
            log: logMessage,
            environment: instanceEnvironment,
        };
        Logger::to_sink(sink, &instance_name, false).error(&format!(
            "{name}: this FMU is Co-Simulation only: use fmi3InstantiateCoSimulation"
        ));
        std::ptr::null_mut()
    })
}

/// Declined: no Model Exchange. Returns NULL.
pub unsafe fn fmi3InstantiateModelExchange(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<Fmi3LogMessage>,
) -> fmi3Instance {
    // SAFETY: the FMI contract on the strings and callback.
    unsafe {
        no_instance(
            "fmi3InstantiateModelExchange",
            instanceName,
            instanceEnvironment,
            logMessage,
        )
    }
}

/// Declined: no Scheduled Execution. Returns NULL; the clock and
/// preemption callbacks are never called.
pub unsafe fn fmi3InstantiateScheduledExecution(
    instanceName: fmi3String,
    _instantiationToken: fmi3String,
    _resourcePath: fmi3String,
    _visible: fmi3Boolean,
    _loggingOn: fmi3Boolean,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<Fmi3LogMessage>,
    _clockUpdate: *const libc::c_void,
    _lockPreemption: *const libc::c_void,
    _unlockPreemption: *const libc::c_void,
) -> fmi3Instance {
    // SAFETY: the FMI contract on the strings and callback.
    unsafe {
        no_instance(
            "fmi3InstantiateScheduledExecution",
            instanceName,
            instanceEnvironment,
            logMessage,
        )
    }
}
