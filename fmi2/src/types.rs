//! The C types of the FMI 2.0 interface (fmi2TypesPlatform.h,
//! fmi2FunctionTypes.h), spelled as in the standard so that a reader can
//! match them against the headers.
//!
//! Enumerations that the host passes in (`fmi2Type`, `fmi2StatusKind`) are
//! plain integers here: a Rust enum receiving a value outside its variants
//! would be undefined behaviour, an integer is merely checked.

#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use libc::{c_char, c_double, c_int, c_uint, c_void};

/// Opaque instance pointer handed to the host.
pub type fmi2Component = *mut c_void;
/// Host pointer passed back unchanged to the logger.
pub type fmi2ComponentEnvironment = *mut c_void;
/// Opaque FMU state pointer handed to the host.
pub type fmi2FMUstate = *mut c_void;
/// Value reference of a variable.
pub type fmi2ValueReference = c_uint;
/// FMI Real.
pub type fmi2Real = c_double;
/// FMI Integer.
pub type fmi2Integer = c_int;
/// FMI Boolean: 0 is false, anything else true.
pub type fmi2Boolean = c_int;
/// FMI character.
pub type fmi2Char = c_char;
/// NUL-terminated C string.
pub type fmi2String = *const fmi2Char;
/// Byte of a serialized FMU state.
pub type fmi2Byte = c_char;

/// `fmi2True`.
pub const fmi2True: fmi2Boolean = 1;
/// `fmi2False`.
pub const fmi2False: fmi2Boolean = 0;

/// `fmi2Type` value for Model Exchange.
pub const fmi2ModelExchange: c_int = 0;
/// `fmi2Type` value for Co-Simulation.
pub const fmi2CoSimulation: c_int = 1;

/// `fmi2StatusKind`: status of an asynchronous `fmi2DoStep`.
pub const fmi2DoStepStatus: c_int = 0;
/// `fmi2StatusKind`: description of a pending step.
pub const fmi2PendingStatus: c_int = 1;
/// `fmi2StatusKind`: end time of the last successful step.
pub const fmi2LastSuccessfulTime: c_int = 2;
/// `fmi2StatusKind`: whether the slave asks to terminate.
pub const fmi2Terminated: c_int = 3;

/// Return status of every FMI function, ordered by severity.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi2Status {
    /// All well.
    fmi2OK = 0,
    /// Things are not quite right, computation can continue.
    fmi2Warning = 1,
    /// The call was refused, the instance is unchanged.
    fmi2Discard = 2,
    /// The call failed; the instance may need a reset.
    fmi2Error = 3,
    /// The instance is unusable.
    fmi2Fatal = 4,
    /// Asynchronous step still running (never returned here).
    fmi2Pending = 5,
}

/// The host's logger: `format` is a printf format for the trailing arguments.
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);
/// The host's allocator (unused: `canNotUseMemoryManagementFunctions`).
pub type fmi2CallbackAllocateMemory = unsafe extern "C" fn(usize, usize) -> *mut c_void;
/// The host's deallocator (unused).
pub type fmi2CallbackFreeMemory = unsafe extern "C" fn(*mut c_void);
/// Completion callback of asynchronous steps (unused).
pub type fmi2StepFinished = unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status);

/// `fmi2CallbackFunctions`; nullable function pointers are `Option`s, which
/// have the same layout as a C function pointer.
#[repr(C)]
#[derive(Clone, Copy)]
pub struct fmi2CallbackFunctions {
    /// Logger, may be NULL (then nothing is logged).
    pub logger: Option<fmi2CallbackLogger>,
    /// Allocator.
    pub allocateMemory: Option<fmi2CallbackAllocateMemory>,
    /// Deallocator.
    pub freeMemory: Option<fmi2CallbackFreeMemory>,
    /// Asynchronous step callback.
    pub stepFinished: Option<fmi2StepFinished>,
    /// Passed back to the logger.
    pub componentEnvironment: fmi2ComponentEnvironment,
}

impl fmi2CallbackFunctions {
    /// No callbacks at all: a host that wants to hear nothing (tests,
    /// benchmarks).
    pub const fn silent() -> Self {
        Self {
            logger: None,
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        }
    }
}

/// The platform string of `fmi2GetTypesPlatform`, NUL-terminated.
pub const TYPES_PLATFORM: &[u8] = b"default\0";
/// The version string of `fmi2GetVersion`, NUL-terminated.
pub const VERSION: &[u8] = b"2.0\0";
