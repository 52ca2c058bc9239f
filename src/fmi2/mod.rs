//! The FMI 2.0 Co-Simulation boundary: the only module with C types and
//! `unsafe`. The layer is generic over an [`model::Fmu2Model`]: `calls`
//! holds the 34 functions, which check and delegate; `instance` the Rust
//! state behind an instance pointer; `variables` the variable table that
//! drives Get/Set and the generated modelDescription; `serialize` the saved
//! states. `track` and `vehicle` are the two models; `exports` the track's
//! C functions as the tests call them.

// Every unsafe operation sits in an explicit block that states why it is sound.
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]
#![warn(missing_docs)]

pub mod calls;
pub mod exports;
mod ffi;
pub mod hash;
pub mod instance;
pub mod logger;
pub mod model;
pub mod serialize;
pub mod state_machine;
pub mod track;
pub mod types;
pub mod variables;
pub mod vehicle;

/// `modelIdentifier` and `modelName` of the track FMU.
pub const MODEL_IDENTIFIER: &str = "TrackSubgrade";
