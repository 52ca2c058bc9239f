//! `VehicleCRH2C.so`: the FMI 2.0 Co-Simulation symbols of the vehicle FMU
//! (the paper's 10-DOF CRH2C half car). The model is
//! `vehicle_fmu::VehicleFmu`; the functions are `fmi2`'s.

fmi2::fmi2_functions!(
    #[no_mangle]
    vehicle_fmu::VehicleFmu
);
