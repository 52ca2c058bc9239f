//! documentation/index.html of the vehicle FMUs: the prose of
//! docs/fmu-vehicle.md (the model, the assumed data, how to couple it with
//! the track FMU) or docs/fmu-vehicle-force-in.md, then every variable
//! from the variable table.

use crate::documentation::page_of;
use vehicle_fmu::variables::{table, table_for, Interface};

/// The prose of the vehicle FMU's page: the same text as docs/fmu-vehicle.md.
pub const VEHICLE_TEXT: &str = include_str!("../../docs/fmu-vehicle.md");

/// The HTML documentation of VehicleCRH2C.fmu.
pub fn generate() -> String {
    let t = table();
    let preface = format!(
        "<p>FMI 2.0 Co-Simulation, GUID <code>{}</code>.</p>",
        t.guid()
    );
    page_of("VehicleCRH2C FMU", VEHICLE_TEXT, &preface, &t)
}

/// The prose of the force-in vehicle's page: docs/fmu-vehicle-force-in.md.
pub const FORCE_IN_TEXT: &str = include_str!("../../docs/fmu-vehicle-force-in.md");

/// The HTML documentation of VehicleCRH2CForceIn.fmu.
pub fn generate_force_in() -> String {
    let t = table_for(Interface::ForceIn);
    let preface = format!(
        "<p>FMI 2.0 Co-Simulation, GUID <code>{}</code>.</p>",
        t.guid()
    );
    page_of("VehicleCRH2CForceIn FMU", FORCE_IN_TEXT, &preface, &t)
}
