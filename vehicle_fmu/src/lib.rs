//! The CRH2C half car of `track_subgrade` as an FMI 2.0 Co-Simulation
//! model: its variable table, parameters and part of a saved state.
//! `cdylib/` turns it into `VehicleCRH2C.so`.

mod model;
pub mod snapshot;
pub mod variables;

pub use model::VehicleFmu;

/// The vehicle's 34 C functions with Rust-mangled names, for the tests;
/// the cdylib exports the same functions unmangled.
pub mod exports {
    #![allow(non_snake_case, clippy::missing_safety_doc)]
    fmi2::fmi2_functions!(crate::VehicleFmu);
}
