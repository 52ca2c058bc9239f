//! documentation/index.html of the vehicle FMU: the prose of
//! docs/fmu-vehicle.md (the model, the assumed data, how to couple it with
//! the track FMU), then every variable from the variable table.

use crate::documentation::page_of;
use vehicle_fmu::variables::table;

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
