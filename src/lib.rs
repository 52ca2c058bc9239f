//! Slab track on a layered subgrade with the mud-pumping defect: a 2D
//! finite-element model (rail, fasteners, CRTS I slabs, CA mortar, concrete
//! base, base-subgrade contact, three subgrade layers) integrated with the
//! Newmark average-acceleration scheme, and the CRH2C vehicle that runs on
//! it.
//!
//! This crate is the physics only: it knows nothing of FMI. Parameters and
//! inputs are identified by value ([`error::Param`], [`error::Input`]); the
//! FMU crates give them their public names.

pub mod assembly;
pub mod coupled;
pub mod cpu;
pub mod elements;
pub mod error;
pub mod exchange;
pub mod factor;
pub mod grading;
mod internal_forces;
pub mod irregularity;
pub mod line;
pub mod line_file;
pub mod mesh;
pub mod model;
pub mod newmark;
pub mod ordering;
pub mod param_keys;
pub mod parameter;
pub mod params;
pub mod partition;
pub mod passage;
mod quad_cache;
pub mod range;
pub mod sparse;
pub mod splitmix;
pub mod track;
pub mod track_or_line;
pub mod vehicle;
pub mod vehicle_dynamics;
pub mod vehicle_settings;
pub mod wheel_flat;

pub use error::ModelError;
pub use model::{SectionResponse, TrackModel, TrackState, WheelLoad};
pub use params::TrackParams;
