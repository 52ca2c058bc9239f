//! The 34 functions of FMI 2.0 (common and Co-Simulation), generic over the
//! model: instance life cycle and variable access here, FMU states in
//! `fmu_state`, stepping and status queries in `cosim`. Each converts its
//! arguments, checks pointers and the state mask (through `with_instance`)
//! and delegates to [`Instance`]; nothing here computes anything.
//! `fmi2_functions!` turns them into `extern "C"` functions for one model.
//!
//! The functions whose C signature and meaning FMI 3.0 keeps (Strings,
//! FMU states, the life cycle after instantiation) have plain names and
//! take the [`Call`] they serve, which names them in messages and gives
//! the states they are legal in: the `fmi3` crate serves its functions
//! with the same bodies.
//!
//! # Safety
//! Every function has the contract of the FMI 2.0 standard: `c` is NULL or an
//! instance from `fmi2Instantiate` not yet freed and not used concurrently;
//! arrays hold at least the announced number of elements; strings are
//! NUL-terminated; FMU states come from this FMU's `fmi2GetFMUstate` or
//! `fmi2DeSerializeFMUstate` and are not yet freed. Within that contract no
//! input, however wrong, causes undefined behaviour or a panic in the host.

#![allow(non_snake_case, clippy::missing_safety_doc)]

use std::ptr;

use libc::c_int;

use crate::error::CallError;
use crate::ffi::{c_str, guard, slice, slice_mut, with_instance};
use crate::instance::{resource_path, Instance};
use crate::logger::Logger;
use crate::model::Fmu2Model;
use crate::state_machine::{self as sm, Call, State};
use crate::types::*;

use fmi2Status::fmi2OK;

mod cosim;
mod fmu_state;

pub use cosim::*;
pub use fmu_state::*;

/// Returns "default".
pub unsafe fn fmi2GetTypesPlatform() -> *const fmi2Char {
    TYPES_PLATFORM.as_ptr().cast()
}

/// Returns "2.0".
pub unsafe fn fmi2GetVersion() -> *const fmi2Char {
    VERSION.as_ptr().cast()
}

/// Creates a Co-Simulation instance; NULL (with a logged reason) on any
/// mismatch. Model Exchange is not offered.
pub unsafe fn fmi2Instantiate<M: Fmu2Model>(
    instanceName: fmi2String,
    fmuType: c_int,
    fmuGUID: fmi2String,
    fmuResourceLocation: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    loggingOn: fmi2Boolean,
) -> fmi2Component {
    guard(ptr::null_mut(), || {
        // SAFETY: the host passes NULL or a valid callback struct, copied here.
        let Some(callbacks) = (unsafe { functions.as_ref() }).copied() else {
            return ptr::null_mut();
        };
        // SAFETY: NULL or NUL-terminated strings by the FMI contract.
        let (name, guid, location) = unsafe {
            (
                c_str(instanceName),
                c_str(fmuGUID),
                c_str(fmuResourceLocation),
            )
        };
        let logger = Logger::new(
            callbacks,
            name.as_deref().unwrap_or(""),
            loggingOn != fmi2False,
        );
        let fail = |message: String| {
            logger.error(&format!("fmi2Instantiate: {message}"));
            ptr::null_mut()
        };
        if name.as_deref().is_none_or(str::is_empty) {
            return fail("instanceName is NULL or empty".to_owned());
        }
        if fmuType != fmi2CoSimulation {
            return fail(format!(
                "fmuType = {fmuType}: only Co-Simulation (1) is offered, Model Exchange is not"
            ));
        }
        let expected = M::table().guid();
        if guid.as_deref() != Some(expected.as_str()) {
            return fail(format!(
                "fmuGUID = {} does not match this binary's {expected}: modelDescription.xml and binary differ",
                guid.as_deref().unwrap_or("NULL")
            ));
        }
        let resource_dir = location.as_deref().and_then(resource_path);
        if let (Some(uri), None) = (&location, &resource_dir) {
            logger.warning(&format!(
                "fmi2Instantiate: fmuResourceLocation = {uri} is not a local file URI; resources are unavailable"
            ));
        }
        Box::into_raw(Box::new(Instance::<M>::new(logger, resource_dir))).cast()
    })
}

/// Frees the instance and everything it owns (not the FMU states, which
/// belong to the host until fmi2FreeFMUstate).
pub unsafe fn free_instance<M: Fmu2Model>(c: fmi2Component) {
    guard((), || {
        if !c.is_null() {
            // SAFETY: `c` came from `Box::into_raw` in fmi2Instantiate and the
            // host frees it once.
            drop(unsafe { Box::from_raw(c.cast::<Instance<M>>()) });
        }
    })
}

/// Switches log categories.
pub unsafe fn set_debug_logging<M: Fmu2Model>(
    call: Call,
    c: fmi2Component,
    loggingOn: fmi2Boolean,
    nCategories: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: `categories` holds `nCategories` strings by the FMI contract.
        let pointers = unsafe { slice(categories, nCategories, "categories[]")? };
        let mut names = Vec::with_capacity(pointers.len());
        for &p in pointers {
            // SAFETY: each entry is NULL or a NUL-terminated string.
            names.push(unsafe { c_str(p) }.ok_or("a category name is NULL")?);
        }
        let unknown = inst
            .logger
            .set_debug_logging(loggingOn != fmi2False, &names);
        if unknown.is_empty() {
            Ok(fmi2OK)
        } else {
            Err(format!("unknown log categories: {}", unknown.join(", ")).into())
        }
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, call, body) }
}

/// Sets the start time; tolerance and stop time are not used.
pub unsafe fn fmi2SetupExperiment<M: Fmu2Model>(
    c: fmi2Component,
    _toleranceDefined: fmi2Boolean,
    _tolerance: fmi2Real,
    startTime: fmi2Real,
    _stopTimeDefined: fmi2Boolean,
    _stopTime: fmi2Real,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        inst.setup_experiment(startTime).map(|()| fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::SETUP_EXPERIMENT, body) }
}

/// Enters initialization mode.
pub unsafe fn fmi2EnterInitializationMode<M: Fmu2Model>(c: fmi2Component) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        inst.state = State::InitializationMode;
        Ok(fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::ENTER_INITIALIZATION_MODE, body) }
}

/// Validates the parameters, builds the model and solves the static
/// equilibrium under the wheel inputs.
pub unsafe fn exit_initialization_mode<M: Fmu2Model>(call: Call, c: fmi2Component) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        inst.exit_initialization().map(|()| fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, call, body) }
}

/// Ends the simulation; values stay readable.
pub unsafe fn terminate<M: Fmu2Model>(call: Call, c: fmi2Component) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        inst.state = State::Terminated;
        Ok(fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, call, body) }
}

/// Returns to the freshly instantiated state with default parameters.
pub unsafe fn reset<M: Fmu2Model>(call: Call, c: fmi2Component) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        inst.reset();
        Ok(fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, call, body) }
}

/// Reads Real variables.
pub unsafe fn fmi2GetReal<M: Fmu2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: both arrays hold `nvr` elements by the FMI contract.
        let (vr, value) = unsafe { (slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?) };
        let status = inst.refresh_before_reading(vr, sm::GET_REAL.name);
        for (v, &r) in value.iter_mut().zip(vr) {
            *v = inst.get_real(r)?;
        }
        Ok(status)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::GET_REAL, body) }
}

/// Reads Integer variables.
pub unsafe fn fmi2GetInteger<M: Fmu2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: both arrays hold `nvr` elements by the FMI contract.
        let (vr, value) = unsafe { (slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?) };
        for (v, &r) in value.iter_mut().zip(vr) {
            *v = inst.get_integer(r)?;
        }
        Ok(fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::GET_INTEGER, body) }
}

/// Reads Boolean variables.
pub unsafe fn fmi2GetBoolean<M: Fmu2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: both arrays hold `nvr` elements by the FMI contract.
        let (vr, value) = unsafe { (slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?) };
        for (v, &r) in value.iter_mut().zip(vr) {
            *v = if inst.get_boolean(r)? {
                fmi2True
            } else {
                fmi2False
            };
        }
        Ok(fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::GET_BOOLEAN, body) }
}

/// Reads String variables. The strings stay valid until the next call
/// to this instance.
pub unsafe fn get_string<M: Fmu2Model>(
    call: Call,
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: both arrays hold `nvr` elements by the FMI contract.
        let (vr, value) = unsafe { (slice(vr, nvr, "vr[]")?, slice_mut(value, nvr, "value[]")?) };
        let mut strings = Vec::with_capacity(vr.len());
        for &r in vr {
            let text = inst.get_string(r)?;
            let c_text = std::ffi::CString::new(text)
                .map_err(|_| format!("String value reference {r} holds a NUL byte"))?;
            strings.push(c_text);
        }
        for (slot, text) in value.iter_mut().zip(&strings) {
            *slot = text.as_ptr();
        }
        inst.returned_strings = strings;
        Ok(fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, call, body) }
}

/// Sets Real parameters (before the end of initialization) and inputs;
/// non-finite values are rejected. All or nothing.
pub unsafe fn fmi2SetReal<M: Fmu2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: both arrays hold `nvr` elements by the FMI contract.
        let (vr, value) = unsafe { (slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?) };
        inst.set_reals(vr, value).map(|()| fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::SET_REAL, body) }
}

/// Sets Integer parameters. All or nothing.
pub unsafe fn fmi2SetInteger<M: Fmu2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: both arrays hold `nvr` elements by the FMI contract.
        let (vr, value) = unsafe { (slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?) };
        inst.set_integers(vr, value).map(|()| fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::SET_INTEGER, body) }
}

/// Sets Boolean parameters. All or nothing.
pub unsafe fn fmi2SetBoolean<M: Fmu2Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: both arrays hold `nvr` elements by the FMI contract.
        let (vr, value) = unsafe { (slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?) };
        inst.set_booleans(vr, value.iter().map(|&b| b != fmi2False))
            .map(|()| fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, sm::SET_BOOLEAN, body) }
}

/// Sets String parameters, all or nothing: each value must be a non-NULL
/// UTF-8 C string.
pub unsafe fn set_string<M: Fmu2Model>(
    call: Call,
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    nvr: usize,
    value: *const fmi2String,
) -> fmi2Status {
    let body = |inst: &mut Instance<M>| -> Result<fmi2Status, CallError> {
        // SAFETY: both arrays hold `nvr` elements by the FMI contract.
        let (vr, value) = unsafe { (slice(vr, nvr, "vr[]")?, slice(value, nvr, "value[]")?) };
        let mut texts = Vec::with_capacity(value.len());
        for (&r, &text) in vr.iter().zip(value) {
            if text.is_null() {
                return Err(format!("value[] for String value reference {r} is NULL").into());
            }
            // SAFETY: non-NULL, and a NUL-terminated C string by the FMI
            // contract; it is copied before the call returns.
            let bytes = unsafe { std::ffi::CStr::from_ptr(text) };
            let text = bytes
                .to_str()
                .map_err(|_| format!("value[] for String value reference {r} is not UTF-8"))?;
            texts.push(text.to_owned());
        }
        inst.set_strings(vr, &texts).map(|()| fmi2OK)
    };
    // SAFETY: `c` is NULL or a live instance of this FMU (FMI contract).
    unsafe { with_instance(c, call, body) }
}
