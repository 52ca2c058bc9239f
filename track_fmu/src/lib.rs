//! `TrackSubgrade.so`: the FMI 2.0 Co-Simulation symbols of the track FMU.
//! All logic lives in `track_subgrade::fmi2`; the tests exercise the same
//! functions through `track_subgrade::fmi2::exports`.

track_subgrade::fmi2_functions!(
    #[no_mangle]
    track_subgrade::fmi2::track::TrackFmu
);
