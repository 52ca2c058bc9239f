//! Parameter sets through fmi2SetReal/Integer/Boolean and initialization.
#![no_main]

#[path = "../../track_fmu/tests/fuzz_cases/mod.rs"]
mod fuzz_cases;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    fuzz_cases::parameter_set(data);
});
