//! `VehicleCRH2C.so`: the FMI 2.0 and FMI 3.0 Co-Simulation symbols of the vehicle FMU
//! (the paper's 10-DOF CRH2C half car). The model is
//! `vehicle_fmu::VehicleFmu`; the functions are `fmi2`'s and `fmi3`'s,
//! and the FMUs of both versions carry this one binary.

fmi2::fmi2_functions!(
    #[no_mangle]
    vehicle_fmu::VehicleFmu
);

fmi3::fmi3_functions!(
    #[no_mangle]
    vehicle_fmu::VehicleFmu
);
