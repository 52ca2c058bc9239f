//! Quasi-static passage of a car over the monitoring section: a sequence of
//! static solutions with every wheel carrying the car's static wheel load,
//! the car centre moving in 0.5 m steps from 15 m before to 15 m past the
//! section. The calibration of `subgrade.width` against the paper's normal
//! state and the boundary study read their peaks from it. Also the case
//! the dynamic convergence checks run: a track with its section and zone
//! in the middle.

use crate::error::ModelError;
use crate::model::{SectionResponse, TrackModel, WheelLoad};
use crate::params::{MudPumping, TrackParams};
use crate::vehicle::{VehicleParams, WHEELS};

/// The defaults on a fixed track of `length` m, with the monitoring
/// section at the centre of the slab nearest its middle (slabs of the
/// default 5.04 m period), `mud` m of mud pumping centred on it, and the
/// default absorbing layer, or a quarter of the track where that is
/// shorter (the longest a track takes).
pub fn centred_case(length: f64, mud: f64) -> TrackParams {
    let section = 5.04 * (length / 10.08).floor() + 2.52;
    TrackParams {
        track_length: length,
        absorbing_length: crate::params::DEFAULT_ABSORBING_LENGTH.min(0.25 * length),
        monitor_x: section,
        mud_pumping: MudPumping {
            start: section - 0.5 * mud,
            length: mud,
            ..TrackParams::default().mud_pumping
        },
        ..TrackParams::default()
    }
}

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

/// Names of the six peaks a dynamic passage is judged by at a section, in
/// the order of [`raise_peaks`].
pub const PASSAGE_PEAKS: [&str; 6] = [
    "rail z",
    "slab z",
    "base z",
    "slab a",
    "base a",
    "subgrade a",
];

/// Raises `peaks` to |rail, slab, base displacement| (m) and |slab, base,
/// subgrade acceleration| (m/s^2) at the section `s` where they are larger.
pub fn raise_peaks(peaks: &mut [f64; 6], s: &SectionResponse) {
    let values = [
        s.rail_z,
        s.slab_z,
        s.base_z,
        s.slab_a,
        s.base_a,
        s.subgrade_a,
    ];
    for (p, v) in peaks.iter_mut().zip(values) {
        *p = p.max(v.abs());
    }
}
