//! Packaging of the TrackSubgrade FMU: the modelDescription.xml and the
//! HTML documentation are generated from the variable table of
//! `track_subgrade::fmi2::variables`, the same table that drives the
//! binary's Get/Set, so the description cannot drift from the code.

#![warn(missing_docs)]

pub mod documentation;
pub mod model_description;
