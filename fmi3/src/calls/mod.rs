//! The FMI 3.0 functions, generic over the model: instance life cycle and
//! variable access here, FMU states in `fmu_state`, stepping and
//! derivatives in `cosim`, what these FMUs decline in `declined`. Where
//! FMI 3.0 kept FMI 2.0's C signature the body is the `fmi2` crate's,
//! served under this version's [`Call`]; the rest convert their arguments
//! (one-byte Booleans, arrays as their scalars, the count of values beside
//! the count of references) and delegate to the same [`Instance`].
//!
//! # Safety
//! Every function has the contract of the FMI 3.0 standard: `instance` is
//! NULL or an instance from `fmi3InstantiateCoSimulation` not yet freed and
//! not used concurrently; arrays hold at least the announced number of
//! elements; strings are NUL-terminated; FMU states come from this FMU and
//! are not yet freed. Within that contract no input, however wrong, causes
//! undefined behaviour or a panic in the host.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use std::path::PathBuf;
use std::ptr;

use libc::c_int;

use fmi2::calls as shared;
use fmi2::error::CallError;
use fmi2::ffi::{c_str, guard, slice, slice_mut, with_instance};
use fmi2::instance::Instance;
use fmi2::logger::{Fmi3LogMessage, Logger, Sink};
use fmi2::model::Fmu2Model;
use fmi2::state_machine::{Call, State};
use fmi2::types::{fmi2Status, fmi2String};
use fmi2::variables::Kind;

use crate::state_machine as sm;
use crate::types::*;
use crate::TIME_VR;

mod cosim;
mod declined;
mod fmu_state;

pub use cosim::*;
pub use declined::*;
pub use fmu_state::*;

/// Returns "3.0".
pub unsafe fn fmi3GetVersion() -> *const fmi3Char {
    VERSION.as_ptr().cast()
}

/// Fails `call` with `message`, logged through the instance; the
/// instance is unchanged.
///
/// # Safety
/// `instance` is NULL or a live instance of this FMU.
unsafe fn refuse<M: Fmu2Model>(call: Call, instance: fmi3Instance, message: String) -> fmi3Status {
    let body = |_: &mut Instance<M>| -> Result<fmi2Status, CallError> { Err(message.into()) };
    // SAFETY: `instance` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(instance, call, body) }.into()
}

/// Every String variable is a scalar: FMI 3.0's count of values must
/// equal the count of value references.
fn scalars(n_refs: usize, n_values: usize) -> Result<(), String> {
    if n_refs == n_values {
        Ok(())
    } else {
        Err(format!(
            "nValues = {n_values} differs from nValueReferences = {n_refs}: every String variable is a scalar"
        ))
    }
}

/// The scalars that `vrs` of `kind` name, arrays expanded in element
/// order; their count must be the host's `n_values`.
fn expanded<M: Fmu2Model>(
    inst: &Instance<M>,
    vrs: &[u32],
    kind: Kind,
    type_name: &str,
    n_values: usize,
) -> Result<Vec<u32>, CallError> {
    let scalars = inst.table.expand_arrays(vrs, kind, type_name)?;
    if scalars.len() != n_values {
        return Err(format!(
            "nValues = {n_values}, but valueReferences[] names {} values (an array counts as its elements)",
            scalars.len()
        )
        .into());
    }
    Ok(scalars)
}

/// Creates a Co-Simulation instance; NULL (with a logged reason) on any
/// mismatch. Event mode and intermediate update are not provided, early
/// return never happens, so `earlyReturnAllowed` changes nothing.
pub unsafe fn fmi3InstantiateCoSimulation<M: Fmu2Model>(
    instanceName: fmi3String,
    instantiationToken: fmi3String,
    resourcePath: fmi3String,
    _visible: fmi3Boolean,
    loggingOn: fmi3Boolean,
    eventModeUsed: fmi3Boolean,
    _earlyReturnAllowed: fmi3Boolean,
    _requiredIntermediateVariables: *const fmi3ValueReference,
    nRequiredIntermediateVariables: usize,
    instanceEnvironment: fmi3InstanceEnvironment,
    logMessage: Option<Fmi3LogMessage>,
    _intermediateUpdate: Option<fmi3IntermediateUpdateCallback>,
) -> fmi3Instance {
    guard(ptr::null_mut(), || {
        // SAFETY: NULL or NUL-terminated strings by the FMI contract.
        let (name, token, resources) = unsafe {
            (
                c_str(instanceName),
                c_str(instantiationToken),
                c_str(resourcePath),
            )
        };
        let sink = Sink::Fmi3 {
            log: logMessage,
            environment: instanceEnvironment,
        };
        let logger = Logger::to_sink(sink, name.as_deref().unwrap_or(""), loggingOn != 0);
        let fail = |message: String| {
            logger.error(&format!("fmi3InstantiateCoSimulation: {message}"));
            ptr::null_mut()
        };
        if name.as_deref().is_none_or(str::is_empty) {
            return fail("instanceName is NULL or empty".to_owned());
        }
        let expected = M::table().guid();
        if token.as_deref() != Some(expected.as_str()) {
            return fail(format!(
                "instantiationToken = {} does not match this binary's {expected}: modelDescription.xml and binary differ",
                token.as_deref().unwrap_or("NULL")
            ));
        }
        if eventModeUsed != 0 {
            return fail(
                "eventModeUsed = true, but this FMU has no event mode (hasEventMode = false)"
                    .to_owned(),
            );
        }
        if nRequiredIntermediateVariables > 0 {
            return fail(format!(
                "nRequiredIntermediateVariables = {nRequiredIntermediateVariables}, but this FMU provides no intermediate update (providesIntermediateUpdate = false)"
            ));
        }
        // FMI 3.0 passes the resources as a path (ending in a separator),
        // not as FMI 2.0's URI.
        let resource_dir = resources.filter(|r| !r.is_empty()).map(PathBuf::from);
        Box::into_raw(Box::new(Instance::<M>::new(logger, resource_dir))).cast()
    })
}

/// Frees the instance and everything it owns (not the FMU states, which
/// belong to the host until fmi3FreeFMUState).
pub unsafe fn fmi3FreeInstance<M: Fmu2Model>(instance: fmi3Instance) {
    // SAFETY: NULL or a live instance, freed once by the FMI contract.
    unsafe { shared::free_instance::<M>(instance) }
}

/// Switches log categories.
pub unsafe fn fmi3SetDebugLogging<M: Fmu2Model>(
    instance: fmi3Instance,
    loggingOn: fmi3Boolean,
    nCategories: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    let on = c_int::from(loggingOn != 0);
    // SAFETY: the contract is the FMI 2.0 function's, with the same types.
    unsafe {
        shared::set_debug_logging::<M>(sm::SET_DEBUG_LOGGING, instance, on, nCategories, categories)
    }
    .into()
}

/// Sets the start time and enters initialization mode; tolerance and stop
/// time are not used.
pub unsafe fn fmi3EnterInitializationMode<M: Fmu2Model>(
    instance: fmi3Instance,
    _toleranceDefined: fmi3Boolean,
    _tolerance: fmi3Float64,
    startTime: fmi3Float64,
    _stopTimeDefined: fmi3Boolean,
    _stopTime: fmi3Float64,
) -> fmi3Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        inst.setup_experiment(startTime)?;
        inst.state = State::InitializationMode;
        Ok(fmi2Status::fmi2OK)
    };
    // SAFETY: `instance` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(instance, sm::ENTER_INITIALIZATION_MODE, body) }.into()
}

/// Validates the parameters, builds the model and solves its initial
/// equilibrium; the instance goes to Step Mode.
pub unsafe fn fmi3ExitInitializationMode<M: Fmu2Model>(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the FMI contract of the shared body.
    unsafe { shared::exit_initialization_mode::<M>(sm::EXIT_INITIALIZATION_MODE, instance) }.into()
}

/// Ends the simulation; values stay readable.
pub unsafe fn fmi3Terminate<M: Fmu2Model>(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the FMI contract of the shared body.
    unsafe { shared::terminate::<M>(sm::TERMINATE, instance) }.into()
}

/// Returns to the freshly instantiated state with default parameters.
pub unsafe fn fmi3Reset<M: Fmu2Model>(instance: fmi3Instance) -> fmi3Status {
    // SAFETY: the FMI contract of the shared body.
    unsafe { shared::reset::<M>(sm::RESET, instance) }.into()
}

/// A Get of `kind` (`type_name` in messages): each scalar the references
/// name, arrays expanded, read by `read` after `before` (which returns the
/// call's status) into `values`; all or nothing.
unsafe fn get_values<M: Fmu2Model, T: Copy>(
    call: Call,
    instance: fmi3Instance,
    (refs, n_refs): (*const fmi3ValueReference, usize),
    (values, n_values): (*mut T, usize),
    (kind, type_name): (Kind, &str),
    before: impl FnOnce(&mut Instance<M>, &[u32]) -> fmi2Status,
    read: impl Fn(&mut Instance<M>, u32) -> Result<T, CallError>,
) -> fmi3Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: both arrays hold the announced elements by the FMI contract.
        let (vr, value) = unsafe {
            (
                slice(refs, n_refs, "valueReferences[]")?,
                slice_mut(values, n_values, "values[]")?,
            )
        };
        let scalars = expanded(inst, vr, kind, type_name, n_values)?;
        let status = before(inst, &scalars);
        let read = scalars
            .iter()
            .map(|&r| read(inst, r))
            .collect::<Result<Vec<T>, _>>()?;
        value.copy_from_slice(&read);
        Ok(status)
    };
    // SAFETY: `instance` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(instance, call, body) }.into()
}

/// A Set of `kind`: `write` of the scalars the references name, arrays
/// expanded, and the host's values, all checked first by `write`.
unsafe fn set_values<M: Fmu2Model, T: Copy>(
    call: Call,
    instance: fmi3Instance,
    (refs, n_refs): (*const fmi3ValueReference, usize),
    (values, n_values): (*const T, usize),
    (kind, type_name): (Kind, &str),
    write: impl FnOnce(&mut Instance<M>, &[u32], &[T]) -> Result<(), CallError>,
) -> fmi3Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: both arrays hold the announced elements by the FMI contract.
        let (vr, value) = unsafe {
            (
                slice(refs, n_refs, "valueReferences[]")?,
                slice(values, n_values, "values[]")?,
            )
        };
        let scalars = expanded(inst, vr, kind, type_name, n_values)?;
        write(inst, &scalars, value)?;
        Ok(fmi2Status::fmi2OK)
    };
    // SAFETY: `instance` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(instance, call, body) }.into()
}

/// Reads Float64 variables and arrays, the independent variable `time`
/// among them.
pub unsafe fn fmi3GetFloat64<M: Fmu2Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let refresh = |inst: &mut Instance<M>, refs: &[u32]| {
        inst.refresh_before_reading(refs, sm::GET_FLOAT64.name)
    };
    let read = |inst: &mut Instance<M>, r| match r {
        TIME_VR => Ok(inst.time),
        _ => inst.get_real(r),
    };
    let refs = (valueReferences, nValueReferences);
    let kind = (Kind::Real, "Float64");
    // SAFETY: the FMI contract on the arrays and the instance.
    unsafe {
        get_values(
            sm::GET_FLOAT64,
            instance,
            refs,
            (values, nValues),
            kind,
            refresh,
            read,
        )
    }
}

/// Sets Float64 parameters (before the end of initialization) and inputs,
/// scalars and arrays; non-finite values are rejected. All or nothing.
pub unsafe fn fmi3SetFloat64<M: Fmu2Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Float64,
    nValues: usize,
) -> fmi3Status {
    let write = |inst: &mut Instance<M>, refs: &[u32], values: &[f64]| {
        if refs.contains(&TIME_VR) {
            return Err("time is the independent variable: it cannot be set".into());
        }
        inst.set_reals(refs, values)
    };
    let refs = (valueReferences, nValueReferences);
    let kind = (Kind::Real, "Float64");
    // SAFETY: the FMI contract on the arrays and the instance.
    unsafe {
        set_values(
            sm::SET_FLOAT64,
            instance,
            refs,
            (values, nValues),
            kind,
            write,
        )
    }
}

/// Reads Int32 variables and arrays.
pub unsafe fn fmi3GetInt32<M: Fmu2Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    let ok = |_: &mut Instance<M>, _: &[u32]| fmi2Status::fmi2OK;
    let read = |inst: &mut Instance<M>, r| inst.get_integer(r);
    let refs = (valueReferences, nValueReferences);
    let kind = (Kind::Integer, "Int32");
    // SAFETY: the FMI contract on the arrays and the instance.
    unsafe {
        get_values(
            sm::GET_INT32,
            instance,
            refs,
            (values, nValues),
            kind,
            ok,
            read,
        )
    }
}

/// Sets Int32 parameters, scalars and arrays. All or nothing.
pub unsafe fn fmi3SetInt32<M: Fmu2Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Int32,
    nValues: usize,
) -> fmi3Status {
    let write =
        |inst: &mut Instance<M>, refs: &[u32], values: &[i32]| inst.set_integers(refs, values);
    let refs = (valueReferences, nValueReferences);
    let kind = (Kind::Integer, "Int32");
    // SAFETY: the FMI contract on the arrays and the instance.
    unsafe {
        set_values(
            sm::SET_INT32,
            instance,
            refs,
            (values, nValues),
            kind,
            write,
        )
    }
}

/// Reads Boolean variables and arrays as one-byte `bool`s.
pub unsafe fn fmi3GetBoolean<M: Fmu2Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    let ok = |_: &mut Instance<M>, _: &[u32]| fmi2Status::fmi2OK;
    let read = |inst: &mut Instance<M>, r| {
        Ok(if inst.get_boolean(r)? {
            fmi3True
        } else {
            fmi3False
        })
    };
    let refs = (valueReferences, nValueReferences);
    let kind = (Kind::Boolean, "Boolean");
    // SAFETY: the FMI contract on the arrays and the instance.
    unsafe {
        get_values(
            sm::GET_BOOLEAN,
            instance,
            refs,
            (values, nValues),
            kind,
            ok,
            read,
        )
    }
}

/// Sets Boolean parameters, scalars and arrays; any byte but 0 is true.
/// All or nothing.
pub unsafe fn fmi3SetBoolean<M: Fmu2Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3Boolean,
    nValues: usize,
) -> fmi3Status {
    let write = |inst: &mut Instance<M>, refs: &[u32], values: &[u8]| {
        inst.set_booleans(refs, values.iter().map(|&b| b != 0))
    };
    let refs = (valueReferences, nValueReferences);
    let kind = (Kind::Boolean, "Boolean");
    // SAFETY: the FMI contract on the arrays and the instance.
    unsafe {
        set_values(
            sm::SET_BOOLEAN,
            instance,
            refs,
            (values, nValues),
            kind,
            write,
        )
    }
}

/// Reads String variables. The strings stay valid until the next call to
/// this instance.
pub unsafe fn fmi3GetString<M: Fmu2Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *mut fmi3String,
    nValues: usize,
) -> fmi3Status {
    if let Err(e) = scalars(nValueReferences, nValues) {
        // SAFETY: `instance` is NULL or a live instance of this FMU.
        return unsafe { refuse::<M>(sm::GET_STRING, instance, e) };
    }
    let values: *mut fmi2String = values;
    // SAFETY: the contract is the FMI 2.0 function's, with the same types.
    unsafe {
        shared::get_string::<M>(
            sm::GET_STRING,
            instance,
            valueReferences,
            nValueReferences,
            values,
        )
    }
    .into()
}

/// Sets String parameters, all or nothing: each value must be a non-NULL
/// UTF-8 C string.
pub unsafe fn fmi3SetString<M: Fmu2Model>(
    instance: fmi3Instance,
    valueReferences: *const fmi3ValueReference,
    nValueReferences: usize,
    values: *const fmi3String,
    nValues: usize,
) -> fmi3Status {
    if let Err(e) = scalars(nValueReferences, nValues) {
        // SAFETY: `instance` is NULL or a live instance of this FMU.
        return unsafe { refuse::<M>(sm::SET_STRING, instance, e) };
    }
    // SAFETY: the contract is the FMI 2.0 function's, with the same types.
    unsafe {
        shared::set_string::<M>(
            sm::SET_STRING,
            instance,
            valueReferences,
            nValueReferences,
            values,
        )
    }
    .into()
}
