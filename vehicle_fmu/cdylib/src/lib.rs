//! `VehicleCRH2C.so`: the FMI 2.0 and FMI 3.0 Co-Simulation symbols of the vehicle FMU
//! (the paper's 10-DOF CRH2C half car), `vehicle_fmu::VehicleFmu`, or with
//! a `cars-N` feature of the train of N such cars,
//! `vehicle_fmu::RailInTrain<N>`. The functions are `fmi2`'s and
//! `fmi3`'s, and the FMUs of both versions carry this one binary.

#[cfg(not(any(
    feature = "cars-2",
    feature = "cars-4",
    feature = "cars-8",
    feature = "cars-16"
)))]
type Model = vehicle_fmu::VehicleFmu;
#[cfg(feature = "cars-2")]
type Model = vehicle_fmu::RailInTrain<2>;
#[cfg(feature = "cars-4")]
type Model = vehicle_fmu::RailInTrain<4>;
#[cfg(feature = "cars-8")]
type Model = vehicle_fmu::RailInTrain<8>;
#[cfg(feature = "cars-16")]
type Model = vehicle_fmu::RailInTrain<16>;

fmi2::fmi2_functions!(
    #[no_mangle]
    Model
);

fmi3::fmi3_functions!(
    #[no_mangle]
    Model
);
