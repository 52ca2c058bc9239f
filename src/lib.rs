//! Slab track on a layered subgrade with the mud-pumping defect: a 2D
//! finite-element model (rail, fasteners, CRTS I slabs, CA mortar, concrete
//! base, base-subgrade contact, three subgrade layers) integrated with the
//! Newmark average-acceleration scheme, wrapped as an FMI 2.0 Co-Simulation
//! FMU.
//!
//! The physics modules know nothing of FMI; `fmi2` is the only module with C
//! types and `unsafe`.

pub mod error;
pub mod fmi2;
pub mod model;
pub mod params;

pub use error::ModelError;
pub use model::{SectionResponse, TrackModel, TrackState, WheelLoad};
pub use params::TrackParams;
pub mod assembly;
pub mod elements;
pub mod factor;
pub mod irregularity;
pub mod mesh;
pub mod newmark;
pub mod sparse;
pub mod vehicle;
pub mod coupled;
