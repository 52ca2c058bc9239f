//! Packaging of the TrackSubgrade and VehicleCRH2C FMUs: the
//! modelDescription.xml and the HTML documentation are generated from the
//! variable tables of `track_fmu` and `vehicle_fmu`, the same tables that drive
//! the binaries' Get/Set, so the description cannot drift from the code.
//! The SSP system file connecting the two is generated from the same tables.
//! Each FMU's `model.png` is a schematic drawn here.

#![warn(missing_docs)]

pub mod documentation;
pub mod model_description;
pub mod model_description_fmi3;
pub mod model_png;
pub mod picture;
pub mod ssp;
pub mod vehicle_documentation;
