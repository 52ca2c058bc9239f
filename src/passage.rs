//! Quasi-static passage of a car over the monitoring section: a sequence of
//! static solutions with every wheel carrying the car's static wheel load,
//! the car centre moving in 0.5 m steps from 15 m before to 15 m past the
//! section. The calibration of `subgrade.width` against the paper's normal
//! state and the boundary study read their peaks from it.

use crate::error::ModelError;
use crate::model::{TrackModel, WheelLoad};
use crate::vehicle::{VehicleParams, WHEELS};

/// Loads of `vehicle`'s wheels with the car centre at `centre` m, each
/// carrying a quarter of the weight, N.
pub fn static_wheels(vehicle: &VehicleParams, centre: f64) -> [WheelLoad; WHEELS] {
    let load = vehicle.weight() / WHEELS as f64;
    vehicle.wheel_offsets().map(|d| WheelLoad {
        x: centre + d,
        force: load,
    })
}

/// Peak rail, slab and base displacement at the monitoring section, m,
/// while `vehicle` passes it quasi-statically.
pub fn quasi_static_peaks(
    model: &mut TrackModel,
    vehicle: &VehicleParams,
) -> Result<[f64; 3], ModelError> {
    let section = model.params().monitor_x;
    let mut peak = [0.0f64; 3];
    for i in 0..=60 {
        model.equilibrate(&static_wheels(vehicle, section - 15.0 + 0.5 * i as f64))?;
        let s = model.section();
        for (k, v) in [s.rail_z, s.slab_z, s.base_z].into_iter().enumerate() {
            peak[k] = peak[k].max(v);
        }
    }
    Ok(peak)
}
