//! The FMI 2.0 Co-Simulation boundary: the only module with C types and
//! `unsafe`. `exports` holds the C functions, which check and delegate;
//! `instance` the Rust state behind an instance pointer; `variables` the one
//! variable table that drives Get/Set and the generated modelDescription.

// Every unsafe operation sits in an explicit block that states why it is sound.
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]
#![warn(missing_docs)]

pub mod exports;
mod ffi;
pub mod hash;
pub mod instance;
pub mod logger;
pub mod serialize;
pub mod state_machine;
pub mod types;
pub mod variables;

/// `modelIdentifier` and `modelName` of the FMU.
pub const MODEL_IDENTIFIER: &str = "TrackSubgrade";
