//! The C types of the FMI 3.0 interface (fmi3PlatformTypes.h,
//! fmi3FunctionTypes.h) that differ from FMI 2.0's, spelled as in the
//! standard.
//!
//! `fmi3Boolean` is C's `bool`, one byte; a host's byte is read as a
//! `u8` and compared with 0, never taken for a Rust `bool`, whose other bit
//! patterns would be undefined behaviour. Enumerations the host passes in
//! are plain integers for the same reason.

#![allow(non_camel_case_types, non_snake_case, non_upper_case_globals)]

use libc::{c_char, c_void};

use fmi2::types::fmi2Status;

/// Opaque instance pointer handed to the host.
pub type fmi3Instance = *mut c_void;
/// Host pointer passed back unchanged to the logger.
pub type fmi3InstanceEnvironment = *mut c_void;
/// Opaque FMU state pointer handed to the host.
pub type fmi3FMUState = *mut c_void;
/// Value reference of a variable.
pub type fmi3ValueReference = u32;
/// FMI Float64.
pub type fmi3Float64 = f64;
/// FMI Int32.
pub type fmi3Int32 = i32;
/// FMI Boolean as it crosses the boundary: a byte, 0 false.
pub type fmi3Boolean = u8;
/// FMI character.
pub type fmi3Char = c_char;
/// NUL-terminated C string.
pub type fmi3String = *const fmi3Char;
/// Byte of a serialized FMU state.
pub type fmi3Byte = u8;

/// `fmi3True`.
pub const fmi3True: fmi3Boolean = 1;
/// `fmi3False`.
pub const fmi3False: fmi3Boolean = 0;

/// Return status of every FMI 3.0 function, ordered by severity.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum fmi3Status {
    /// All well.
    fmi3OK = 0,
    /// Things are not quite right, computation can continue.
    fmi3Warning = 1,
    /// The step was not completed; the instance is usable.
    fmi3Discard = 2,
    /// The call failed.
    fmi3Error = 3,
    /// The instance is unusable.
    fmi3Fatal = 4,
}

impl From<fmi2Status> for fmi3Status {
    /// The same severity: the generic layer never returns fmi2Pending
    /// (steps are synchronous), which would read as fatal here.
    fn from(s: fmi2Status) -> Self {
        match s {
            fmi2Status::fmi2OK => fmi3Status::fmi3OK,
            fmi2Status::fmi2Warning => fmi3Status::fmi3Warning,
            fmi2Status::fmi2Discard => fmi3Status::fmi3Discard,
            fmi2Status::fmi2Error => fmi3Status::fmi3Error,
            fmi2Status::fmi2Fatal | fmi2Status::fmi2Pending => fmi3Status::fmi3Fatal,
        }
    }
}

/// `fmi3IntermediateUpdateCallback` (never called: intermediate update is
/// not provided). Its arguments are passed as the standard declares them.
pub type fmi3IntermediateUpdateCallback = unsafe extern "C" fn(
    fmi3InstanceEnvironment,
    fmi3Float64,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
);

/// The version string of `fmi3GetVersion`, NUL-terminated.
pub const VERSION: &[u8] = b"3.0\0";
