//! fmi2DeSerializeFMUstate on arbitrary and on mutated valid states.
#![no_main]

#[path = "../../track_fmu/tests/fuzz_cases/mod.rs"]
mod fuzz_cases;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    fuzz_cases::deserialize_state(data);
});
