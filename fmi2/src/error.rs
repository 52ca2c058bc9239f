//! The one error type of the FMI layer and its mapping to fmi2Status, in
//! one place ([`CallError::status`]).
//!
//! FMI 2.0 (section 2.1.3, 4.2.3) distinguishes a step that could not be
//! completed while the slave stays usable (fmi2Discard: the master may ask
//! for the last successful time, restore a state and retry) from a call
//! that failed (fmi2Error). Bad arguments are fmi2Error and leave the
//! instance unchanged; a failed computation is fmi2Error and leaves the
//! instance in the error state.

use std::fmt;

use crate::types::fmi2Status;

/// Why a call did not succeed.
#[derive(Debug, Clone, PartialEq)]
pub enum CallError {
    /// A bad argument, an unknown reference, an illegal value: nothing was
    /// changed and the instance stays where it was.
    Refused(String),
    /// A communication step that could not be completed: the model is back
    /// at the start of the step, its outputs those of the last good step,
    /// and the instance goes to stepFailed.
    Discarded(String),
    /// A computation that failed (the model could not be built, or a step
    /// met an input it cannot use): the instance goes to the error state,
    /// from which fmi2Reset or fmi2SetFMUstate return.
    Failed(String),
}

impl CallError {
    /// The status a function returns for this error.
    pub fn status(&self) -> fmi2Status {
        match self {
            CallError::Discarded(_) => fmi2Status::fmi2Discard,
            CallError::Refused(_) | CallError::Failed(_) => fmi2Status::fmi2Error,
        }
    }

    /// The message for the host's logger.
    pub fn message(&self) -> &str {
        match self {
            CallError::Refused(m) | CallError::Discarded(m) | CallError::Failed(m) => m,
        }
    }
}

impl From<String> for CallError {
    fn from(message: String) -> Self {
        CallError::Refused(message)
    }
}

impl From<&str> for CallError {
    fn from(message: &str) -> Self {
        CallError::Refused(message.to_owned())
    }
}

impl fmt::Display for CallError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message())
    }
}

/// Why a model could not do what the layer asked, as the model sees it.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelFailure {
    /// The model cannot use a value it was given (a parameter set that
    /// builds no model, an input outside its valid range).
    Invalid(String),
    /// The numerical solution failed (diverged, left its physical bounds):
    /// nothing is wrong with the values given, the step cannot be done.
    Diverged(String),
}

impl ModelFailure {
    /// A divergence when `diverged`, else a value the model cannot use.
    pub fn new(diverged: bool, message: String) -> Self {
        if diverged {
            ModelFailure::Diverged(message)
        } else {
            ModelFailure::Invalid(message)
        }
    }

    /// The message, whatever the kind.
    pub fn message(&self) -> &str {
        match self {
            ModelFailure::Invalid(m) | ModelFailure::Diverged(m) => m,
        }
    }
}

impl fmt::Display for ModelFailure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.message())
    }
}
