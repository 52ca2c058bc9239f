//! FMI 3.0 Co-Simulation for the models of the generic FMI layer: the same
//! [`fmi2::model::Fmu2Model`], variable table, instance, state machine
//! states and saved states as FMI 2.0, behind the C functions of FMI 3.0.
//! [`fmi3_functions!`] generates them for one model; a cdylib that invokes
//! both it and `fmi2::fmi2_functions!` serves both versions from one
//! binary (the two sets of names do not overlap).
//!
//! What FMI 3.0 adds and these FMUs do not use (event mode, clocks,
//! intermediate update, configuration mode, the other integer and float
//! widths, binaries, Model Exchange, Scheduled Execution) is exported and
//! declined with a message, so that an importer that binds every function
//! at load time finds them all.
//!
//! `types` holds the C types, `state_machine` the calling sequence,
//! `calls` the generic functions, `exports` the macro.

// Every unsafe operation sits in an explicit block that states why it is sound.
#![deny(unsafe_op_in_unsafe_fn, clippy::undocumented_unsafe_blocks)]
#![warn(missing_docs)]
// The functions have the standard's C signatures, however many arguments.
#![allow(clippy::too_many_arguments)]

pub mod calls;
pub mod exports;
pub mod state_machine;
pub mod types;

/// Value reference of the independent variable `time` (s) that FMI 3.0
/// requires in every modelDescription.xml. The FMI 2.0 tables leave 0
/// unused; `fmu_build` refuses a table that takes it.
pub const TIME_VR: u32 = 0;
