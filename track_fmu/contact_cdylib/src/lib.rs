//! `TrackSubgradeContact.so`: the FMI 2.0 and FMI 3.0 Co-Simulation symbols of the
//! track with the wheel–rail contact inside. The model is
//! `track_fmu::ContactFmu`; the functions are `fmi2`'s and `fmi3`'s,
//! and the FMUs of both versions carry this one binary.

fmi2::fmi2_functions!(
    #[no_mangle]
    track_fmu::ContactFmu
);

fmi3::fmi3_functions!(
    #[no_mangle]
    track_fmu::ContactFmu
);
