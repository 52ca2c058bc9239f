//! `VehicleCRH2C.so`: the FMI 2.0 Co-Simulation symbols of the vehicle FMU
//! (the paper's 10-DOF CRH2C half car). All logic lives in
//! `track_subgrade::fmi2` (the generic layer) and
//! `track_subgrade::fmi2::vehicle` (the model).

#![allow(clippy::missing_safety_doc)]

track_subgrade::fmi2_functions!(
    #[no_mangle]
    track_subgrade::fmi2::vehicle::VehicleFmu
);
