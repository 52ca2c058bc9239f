//! Element matrices, one element kind per file. Each returns dense matrices
//! in the element's own degree-of-freedom order; `assembly` scatters them.

pub mod beam;
pub mod interface;
pub mod quad;
