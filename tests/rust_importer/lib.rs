//! Nothing but the test in `tests/`, the shipped FMUs in the Rust
//! `fmu-runner` importer on the compatibility information that
//! `fmu_build` writes, and the benchmark in `examples/`, the contact pair
//! coupled by that importer with no threads of its own.
