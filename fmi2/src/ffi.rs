//! Helpers for the exports: the panic boundary, the instance check with the
//! state mask, and checked views of C arrays and strings. Everything here
//! turns a bad pointer into an error message instead of undefined
//! behaviour, as far as a pointer can be checked at all (NULL, alignment,
//! size); a dangling pointer from the host remains the host's fault.

use std::any::Any;
use std::ffi::CStr;
use std::panic::{catch_unwind, AssertUnwindSafe};

use super::error::CallError;
use super::instance::Instance;
use super::logger::Category;
use super::model::Fmu2Model;
use super::state_machine::{Call, State};
use super::types::{fmi2Component, fmi2Status, fmi2String};

/// Runs `f`, turning a panic into `fallback`: no unwinding may cross into C.
pub fn guard<R>(fallback: R, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or(fallback)
}

fn panic_text(payload: &(dyn Any + Send)) -> &str {
    if let Some(s) = payload.downcast_ref::<&str>() {
        s
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s
    } else {
        "unknown panic"
    }
}

/// The body of an export that takes an instance: checks the pointer and the
/// state mask, runs `body` behind a panic boundary, logs its error message,
/// moves the state machine as the error asks and returns the status. A
/// panic moves the instance to the fatal state.
///
/// # Safety
/// `c` must be NULL or a pointer returned by fmi2Instantiate and not yet
/// freed, used by one thread at a time (as the standard requires).
pub unsafe fn with_instance<M: Fmu2Model>(
    c: fmi2Component,
    call: Call,
    body: impl FnOnce(&mut Instance<M>) -> Result<fmi2Status, CallError>,
) -> fmi2Status {
    guard(fmi2Status::fmi2Fatal, || {
        // SAFETY: by this function's contract `c` is NULL or a live
        // `Box<Instance>` pointer that nobody else uses during the call.
        let Some(instance) = (unsafe { c.cast::<Instance<M>>().as_mut() }) else {
            return fmi2Status::fmi2Error;
        };
        if !call.allowed_in(instance.state) {
            instance.logger.error(&format!(
                "{}: illegal call sequence: not allowed in state {}",
                call.name,
                instance.state.name()
            ));
            return fmi2Status::fmi2Error;
        }
        match catch_unwind(AssertUnwindSafe(|| body(&mut *instance))) {
            Ok(Ok(status)) => status,
            Ok(Err(error)) => {
                let status = error.status();
                match error {
                    CallError::Refused(_) => {}
                    CallError::Discarded(_) => instance.state = State::StepFailed,
                    CallError::Failed(_) => instance.state = State::Error,
                }
                let message = format!("{}: {}", call.name, error.message());
                instance.logger.log(status, Category::Error, &message);
                status
            }
            Err(payload) => {
                instance.state = State::Fatal;
                instance.logger.log(
                    fmi2Status::fmi2Fatal,
                    Category::Error,
                    &format!(
                        "{}: internal error, the instance is unusable: {}",
                        call.name,
                        panic_text(payload.as_ref())
                    ),
                );
                fmi2Status::fmi2Fatal
            }
        }
    })
}

/// Values one call may pass in one array: far more than any FMU of the
/// project has variables, far fewer than a count that is a host's bug.
pub const MAX_VALUES: usize = 1 << 24;

fn check_array<T>(ptr: *const T, n: usize, what: &str) -> Result<(), String> {
    if n > MAX_VALUES {
        return Err(format!(
            "{what}: {n} values announced, more than the {MAX_VALUES} one call may pass"
        ));
    }
    if ptr.is_null() {
        return Err(format!("{what} is NULL but {n} values were announced"));
    }
    if !ptr.is_aligned() {
        return Err(format!("{what} is not aligned"));
    }
    if n.checked_mul(size_of::<T>())
        .is_none_or(|b| b > isize::MAX as usize)
    {
        return Err(format!("{what}: {n} values is too many"));
    }
    Ok(())
}

/// A C array as a slice; an empty slice when `n == 0`, whatever `ptr` is.
///
/// # Safety
/// When `n > 0` and `ptr` is not NULL, `ptr` must point to `n` readable values
/// that stay valid and unchanged for `'a`.
pub unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    check_array(ptr, n, what)?;
    // SAFETY: non-NULL, aligned and not too long (checked above); readable
    // for n values by the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
}

/// A writable C array as a slice; an empty slice when `n == 0`.
///
/// # Safety
/// When `n > 0` and `ptr` is not NULL, `ptr` must point to `n` writable values
/// not otherwise accessed during `'a`.
pub unsafe fn slice_mut<'a, T>(ptr: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    check_array(ptr, n, what)?;
    // SAFETY: as in `slice`, plus exclusive access by the caller's contract.
    Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
}

/// A reference to one value the host wants written.
///
/// # Safety
/// `ptr` must be NULL or point to a writable `T` not otherwise accessed
/// during `'a`.
pub unsafe fn out<'a, T>(ptr: *mut T, what: &str) -> Result<&'a mut T, String> {
    // SAFETY: `slice_mut` checks NULL and alignment; validity is the caller's contract.
    let s = unsafe { slice_mut(ptr, 1, what)? };
    s.first_mut().ok_or_else(|| format!("{what} is NULL"))
}

/// A C string, `None` when NULL; invalid UTF-8 is replaced.
///
/// # Safety
/// `p` must be NULL or point to a NUL-terminated string valid during the call.
pub unsafe fn c_str(p: fmi2String) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: non-NULL and NUL-terminated by the caller's contract.
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::logger::Logger;
    use crate::state_machine::{GET_REAL, SET_REAL};
    use crate::test_model::Counter;
    use crate::types::fmi2CallbackFunctions;

    type Instance = super::Instance<Counter>;

    fn silent_instance() -> Box<Instance> {
        let callbacks = fmi2CallbackFunctions::silent();
        Box::new(Instance::new(Logger::new(callbacks, "t", false), None))
    }

    #[test]
    fn a_panic_becomes_fatal_and_only_freeing_is_left() {
        let mut instance = silent_instance();
        let c: fmi2Component = (&mut *instance as *mut Instance).cast();
        // SAFETY: `c` points to a live instance used by this thread only.
        let status = unsafe { with_instance(c, SET_REAL, |_: &mut Instance| panic!("boom")) };
        assert_eq!(status, fmi2Status::fmi2Fatal);
        assert_eq!(instance.state, State::Fatal);
        // SAFETY: as above.
        let next = unsafe { with_instance(c, GET_REAL, |_: &mut Instance| Ok(fmi2Status::fmi2OK)) };
        assert_eq!(next, fmi2Status::fmi2Error);
    }

    #[test]
    fn guard_returns_the_fallback_on_panic() {
        assert_eq!(guard(7, || panic!("inside")), 7);
        assert_eq!(guard(7, || 3), 3);
    }

    #[test]
    fn empty_arrays_ignore_their_pointer() {
        // SAFETY: n == 0 never dereferences.
        let s: &[f64] = unsafe { slice(std::ptr::null(), 0, "x") }.unwrap_or(&[1.0]);
        assert!(s.is_empty());
        // SAFETY: a NULL pointer with n > 0 is rejected before any access.
        let e = unsafe { slice::<f64>(std::ptr::null(), 2, "value[]") };
        assert_eq!(
            e,
            Err("value[] is NULL but 2 values were announced".to_owned())
        );
    }
}
