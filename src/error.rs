//! The one error type of the physics: every message names the quantity, the
//! value and the valid range, so that the FMI layer can pass it on unchanged.

use std::fmt;

/// Why a model could not be built or advanced.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter is outside its valid range.
    InvalidParameter {
        /// Public (FMI) name of the parameter.
        name: String,
        /// The rejected value, in the parameter's SI unit.
        value: f64,
        /// The valid range, in words, e.g. "(0, inf) Pa".
        range: String,
    },
    /// An input (wheel position, force) is outside its valid range or not finite.
    InvalidInput {
        /// Public (FMI) name of the input.
        name: String,
        /// The rejected value, in the input's SI unit.
        value: f64,
        /// The valid range, in words.
        range: String,
    },
    /// The solution stopped being finite or grew past physical bounds.
    Diverged {
        /// Simulation time at which the fault was detected, s.
        time: f64,
        /// What was seen.
        detail: String,
    },
    /// The static equilibrium under the initial forces is beyond physical
    /// bounds: the track is (nearly) unsupported or the forces are far too
    /// large.
    Unsupported {
        /// What was seen.
        detail: String,
    },
    /// The linear solver could not factorize or solve.
    Solver(String),
}

impl ModelError {
    /// Shorthand for [`ModelError::InvalidParameter`].
    pub fn parameter(name: &str, value: f64, range: &str) -> Self {
        Self::InvalidParameter {
            name: name.to_owned(),
            value,
            range: range.to_owned(),
        }
    }

    /// Shorthand for [`ModelError::InvalidInput`].
    pub fn input(name: &str, value: f64, range: &str) -> Self {
        Self::InvalidInput {
            name: name.to_owned(),
            value,
            range: range.to_owned(),
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidParameter { name, value, range } => write!(
                f,
                "parameter {name} = {value:e} is outside its valid range {range}"
            ),
            Self::InvalidInput { name, value, range } => write!(
                f,
                "input {name} = {value:e} is outside its valid range {range}"
            ),
            Self::Diverged { time, detail } => {
                write!(f, "the solution diverged at t = {time} s: {detail}")
            }
            Self::Unsupported { detail } => write!(
                f,
                "the static equilibrium under the initial wheel forces is unphysical: {detail}; \
                 the track is nearly unsupported (see fastener.k, ca.k, contact.k, mudPumping.*) \
                 or the wheel forces are far too large"
            ),
            Self::Solver(detail) => write!(f, "linear solver failure: {detail}"),
        }
    }
}

impl std::error::Error for ModelError {}
