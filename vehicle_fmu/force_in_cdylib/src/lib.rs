//! `VehicleCRH2CForceIn.so`: the FMI 2.0 and FMI 3.0 Co-Simulation symbols of the half
//! car driven by wheel forces. The model is `vehicle_fmu::ForceInVehicle`;
//! the functions are `fmi2`'s and `fmi3`'s,
//! and the FMUs of both versions carry this one binary.

fmi2::fmi2_functions!(
    #[no_mangle]
    vehicle_fmu::ForceInVehicle
);

fmi3::fmi3_functions!(
    #[no_mangle]
    vehicle_fmu::ForceInVehicle
);
