//! A generic FMI 2.0 Co-Simulation layer: the only place of the project
//! with C types and `unsafe`. It knows no model: a model implements
//! [`model::Fmu2Model`] and supplies a [`variables::VariableTable`], and
//! [`fmi2_functions!`] generates the 34 C functions for it.
//!
//! `calls` holds the 34 functions, which check their arguments and the
//! state mask and delegate; `instance` the Rust state behind an instance
//! pointer (state machine, clock, and the `inputs` with their
//! derivatives, and `input_history` for models that extrapolate inputs a
//! master passes without them); `error` the one error type and its mapping to fmi2Status;
//! `serialize` the frame of saved states and `bytes` its codec; `policy`
//! the substep bound every FMU shares.

// Every unsafe operation sits in an explicit block that states why it is sound.
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]
#![warn(missing_docs)]

pub mod arrays;
pub mod bytes;
pub mod calls;
pub mod error;
pub mod exports;
pub mod ffi;
pub mod hash;
pub mod input_history;
pub mod inputs;
pub mod instance;
pub mod logger;
pub mod model;
pub mod policy;
pub mod serialize;
pub mod state_machine;
pub mod types;
pub mod variables;

#[cfg(test)]
mod test_model;
