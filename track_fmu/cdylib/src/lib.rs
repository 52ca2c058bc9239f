//! `TrackSubgrade.so`: the FMI 2.0 and FMI 3.0 Co-Simulation symbols of the track FMU.
//! The model is `track_fmu::TrackFmu`; the functions are `fmi2`'s and `fmi3`'s,
//! and the FMUs of both versions carry this one binary.

fmi2::fmi2_functions!(
    #[no_mangle]
    track_fmu::TrackFmu
);

fmi3::fmi3_functions!(
    #[no_mangle]
    track_fmu::TrackFmu
);
