//! `TrackSubgrade.so`: the FMI 2.0 Co-Simulation symbols of the track FMU.
//! The model is `track_fmu::TrackFmu`; the functions are `fmi2`'s.

fmi2::fmi2_functions!(
    #[no_mangle]
    track_fmu::TrackFmu
);
