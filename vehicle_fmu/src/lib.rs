//! The CRH2C half car of `track_subgrade` as FMI 2.0 Co-Simulation
//! models: their variable tables, parameters and parts of a saved state.
//! [`VehicleFmu`] takes the rail and holds the Hertz contact (`cdylib/`
//! makes it `VehicleCRH2C.so`); [`ForceInVehicle`] takes the wheel forces
//! of a track that holds the contact (`force_in_cdylib/`,
//! `VehicleCRH2CForceIn.so`); [`ForceInTrain`] and [`RailInTrain`] are
//! trains of those cars (either cdylib with a `cars-N` feature).

mod force_in_model;
mod model;
pub mod snapshot;
pub mod train;
pub mod variables;

pub use force_in_model::{ForceInSnapshot, ForceInVehicle};
pub use model::VehicleFmu;
pub use train::{ForceInTrain, RailInTrain};

/// The vehicle's 34 C functions with Rust-mangled names, for the tests;
/// the cdylib exports the same functions unmangled.
pub mod exports {
    #![allow(non_snake_case, clippy::missing_safety_doc)]
    fmi2::fmi2_functions!(crate::VehicleFmu);
}

/// The force-in vehicle's 34 C functions with Rust-mangled names, for the
/// tests.
pub mod force_in_exports {
    #![allow(non_snake_case, clippy::missing_safety_doc)]
    fmi2::fmi2_functions!(crate::ForceInVehicle);
}

/// A two-car train's 34 C functions with Rust-mangled names, for the
/// tests.
pub mod train_exports {
    #![allow(non_snake_case, clippy::missing_safety_doc)]
    fmi2::fmi2_functions!(crate::ForceInTrain<2>);
}

/// A two-car train of rail-in cars' 34 C functions with Rust-mangled
/// names, for the tests.
pub mod rail_in_train_exports {
    #![allow(non_snake_case, clippy::missing_safety_doc)]
    fmi2::fmi2_functions!(crate::RailInTrain<2>);
}
