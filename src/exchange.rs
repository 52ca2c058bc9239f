//! A fixed-step master's exchange between a track with the wheel–rail
//! contact inside and a vehicle driven by the wheel forces, emulated on the
//! physics, against the iterative vehicle–track reference of [`Coupled`].
//!
//! Each communication step of h both sides start from the other's outputs
//! at the start of the step (Jacobi, as fixed-step SSP players exchange):
//! the track gets each wheel's displacement and velocity, extrapolates the
//! wheel linearly over the step and solves the contact with the rail in
//! every substep; the vehicle gets the forces of the ends of the last two
//! steps and extrapolates them linearly over the step. Both use
//! solver.dt substeps. The run: the car with irregularity over a 100.8 m
//! track, 20 m of travel across the zone from the joint static equilibrium.

use crate::coupled::Coupled;
use crate::error::ModelError;
use crate::model::{ContactWheel, TrackModel};
use crate::params::{MudPumping, TrackParams};
use crate::vehicle::{VehicleParams, WHEELS};
use crate::vehicle_dynamics::VehicleIntegrator;

/// The track of the runs: 100.8 m, irregularity on, a zone of `mud` m
/// centred on the monitoring section, internal step `dt` s.
fn track(mud: f64, dt: f64) -> Result<TrackModel, ModelError> {
    let centre = 5.04 * (100.8f64 / 10.08).floor() + 2.52;
    TrackModel::new(TrackParams {
        track_length: 100.8,
        monitor_x: centre,
        mud_pumping: MudPumping {
            start: centre - 0.5 * mud,
            length: mud,
            ..TrackParams::default().mud_pumping
        },
        irregularity_enabled: true,
        dt,
        ..TrackParams::default()
    })
}

/// Largest force error, N, against the reference at the ends of the
/// communication steps of `h` s (a whole number of `dt`), the car at `kmh`
/// km/h over a zone of `mud` m.
pub fn worst_error(mud: f64, kmh: f64, dt: f64, h: f64) -> Result<f64, ModelError> {
    let speed = kmh / 3.6;
    let vehicle = VehicleParams::default();
    let first = track(mud, dt)?;
    let start_x = first.params().monitor_x - 0.5 * mud - 10.0;
    let substeps = (h / dt).round() as usize;
    let steps = (20.0 / speed / h) as usize;
    let mut reference = Coupled::new(first, vehicle.clone(), speed, start_x)?;
    let reference = (0..steps * substeps)
        .map(|_| reference.step().map(|s| s.force))
        .collect::<Result<Vec<_>, _>>()?;
    let joint = Coupled::new(track(mud, dt)?, vehicle.clone(), speed, start_x)?;
    let (mut rail, mut motion) = joint.into_parts();
    let mut car = VehicleIntegrator::new(vehicle.clone())?;
    let hertz = vehicle.hertz_coefficient();
    let offsets = vehicle.wheel_offsets();
    let mut forces = motion.forces.to_vec();
    let mut previous = forces.clone();
    let mut wheels = vec![
        ContactWheel {
            x: 0.0,
            wheel_z: 0.0
        };
        WHEELS
    ];
    let mut worst = 0.0f64;
    for k in 0..steps {
        // What each side has at the start of the step: the other's outputs.
        let (start, given) = (motion, forces.clone());
        for m in 1..=substeps {
            let tau = m as f64 * dt;
            let time = k as f64 * h + tau;
            for (w, wheel) in wheels.iter_mut().enumerate() {
                *wheel = ContactWheel {
                    x: start_x + speed * time + offsets[w],
                    wheel_z: start.q[6 + w]
                        + start.v[6 + w] * tau
                        + 0.5 * start.a[6 + w] * tau * tau,
                };
            }
            rail.step_with_contact(dt, &wheels, hertz, &mut forces)?;
            // The forces extrapolated from the last two steps' ends.
            let load: [f64; WHEELS] =
                std::array::from_fn(|w| given[w] + (given[w] - previous[w]) * tau / h);
            motion = car.step_with_forces(&motion, dt, &load)?;
        }
        previous = given;
        let expected = &reference[(k + 1) * substeps - 1];
        for w in 0..WHEELS {
            worst = worst.max((forces[w] - expected[w]).abs());
        }
    }
    Ok(worst)
}
