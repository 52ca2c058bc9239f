//! `TrackSubgradeContact.so`: the FMI 2.0 Co-Simulation symbols of the
//! track with the wheel–rail contact inside. The model is
//! `track_fmu::ContactFmu`; the functions are `fmi2`'s.

fmi2::fmi2_functions!(
    #[no_mangle]
    track_fmu::ContactFmu
);
