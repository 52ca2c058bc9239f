//! Slab track on a layered subgrade with the mud-pumping defect: a 2D
//! finite-element model (rail, fasteners, CRTS I slabs, CA mortar, concrete
//! base, base-subgrade contact, three subgrade layers) integrated with the
//! Newmark average-acceleration scheme, wrapped as an FMI 2.0 Co-Simulation
//! FMU.
//!
//! The physics modules know nothing of FMI; `fmi2` is the only module with C
//! types and `unsafe`.

pub mod assembly;
pub mod coupled;
pub mod elements;
pub mod error;
pub mod factor;
pub mod fmi2;
pub mod irregularity;
pub mod mesh;
pub mod model;
pub mod newmark;
pub mod params;
pub mod passage;
pub mod sparse;
pub mod splitmix;
pub mod vehicle;
pub mod vehicle_dynamics;

pub use error::ModelError;
pub use model::{SectionResponse, TrackModel, TrackState, WheelLoad};
pub use params::TrackParams;
