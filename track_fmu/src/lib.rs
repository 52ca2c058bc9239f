//! The track model of `track_subgrade` as an FMI 2.0 Co-Simulation model:
//! its variable table, the public names of its parameters and inputs, and
//! its part of a saved state. `cdylib/` turns it into `TrackSubgrade.so`.

mod model;
pub mod names;
mod outputs;
pub mod parameter_names;
pub mod snapshot;
pub mod variables;

pub use model::TrackFmu;
pub use outputs::Outputs;
pub use variables::{Binding, Monitor, SUPPORTED_WHEELS, UNITS, WHEELS};

/// The track's 34 C functions with Rust-mangled names, for the tests; the
/// cdylib exports the same functions unmangled.
pub mod exports {
    #![allow(non_snake_case, clippy::missing_safety_doc)]
    fmi2::fmi2_functions!(crate::TrackFmu);
}
