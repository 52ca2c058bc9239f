//! `VehicleCRH2CForceIn.so`: the FMI 2.0 Co-Simulation symbols of the half
//! car driven by wheel forces. The model is `vehicle_fmu::ForceInVehicle`;
//! the functions are `fmi2`'s.

fmi2::fmi2_functions!(
    #[no_mangle]
    vehicle_fmu::ForceInVehicle
);
