//! A fixed-step master's exchange between the track and the vehicle,
//! emulated on the physics, against the iterative vehicle–track reference
//! of [`Coupled`]. The master exchanges values once per communication step
//! of h and never rolls back; each side steps in solver.dt substeps and
//! treats the values as the FMUs do:
//!
//! - [`Coupling::Force`]: TrackSubgrade and VehicleCRH2C. The track holds
//!   the wheel forces over the step, the vehicle the rail top (rail
//!   displacement plus irregularity) under its wheels.
//! - [`Coupling::ContactInside`]: TrackSubgradeContact and
//!   VehicleCRH2CForceIn. The track moves each wheel from its displacement
//!   with its velocity and acceleration and solves the contact with the
//!   rail in every substep; the vehicle takes the forces along the line
//!   through their last two values.
//!
//! [`Exchange::Jacobi`] steps both on the other's outputs at the start of
//! the step, as fixed-step SSP players do; [`Exchange::GaussSeidel`] steps
//! the track first and gives the vehicle the track's new outputs. The run:
//! the car with irregularity over a 100.8 m track, from 10 m before the
//! zone across it, from the joint static equilibrium.

use crate::coupled::Coupled;
use crate::error::ModelError;
use crate::model::{ContactWheel, TrackModel, WheelLoad};
use crate::params::{MudPumping, TrackParams};
use crate::vehicle::{VehicleParams, WHEELS};
use crate::vehicle_dynamics::{VehicleIntegrator, VehicleMotion};

/// Which side holds the wheel–rail contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coupling {
    /// The vehicle: forces to the track, rail back.
    Force,
    /// The track: wheel motion to the track, forces back.
    ContactInside,
}

/// When each side sees the other's outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Exchange {
    /// Both step at once on the outputs at the start of the step.
    Jacobi,
    /// The track steps first; the vehicle gets its new outputs.
    GaussSeidel,
}

/// One case: the car at `kmh` km/h over a zone of `mud` m, with
/// irregularity, for `travel` m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    /// Mud-pumping length, m.
    pub mud: f64,
    /// Speed, km/h.
    pub kmh: f64,
    /// Travel of the car, m.
    pub travel: f64,
}

/// Wheel forces (N) and rail displacements under the wheels (m) at the
/// end of each step of a run.
#[derive(Debug, Clone, Default)]
pub struct Series {
    /// Wheel–rail forces.
    pub force: Vec<[f64; WHEELS]>,
    /// Rail displacement under each wheel.
    pub rail: Vec<[f64; WHEELS]>,
    /// Whether the run left physical bounds and was stopped there.
    pub diverged: bool,
}

/// How an exchanged run compares with the reference at its communication
/// points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Comparison {
    /// Peak wheel force error, relative to the reference's peak.
    pub peak_force: f64,
    /// Peak rail displacement error, relative to the reference's peak.
    pub peak_rail: f64,
    /// Largest force error at any communication point, N.
    pub worst_force: f64,
}

/// Force error beyond which a run counts as diverged and is stopped, N:
/// several times the static wheel load.
const DIVERGED: f64 = 1e6;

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

/// The coupled system of `case` in its joint static equilibrium, and its
/// car's speed, m/s, and start, m.
fn start(case: &Case, dt: f64) -> Result<(Coupled, f64, f64), ModelError> {
    let speed = case.kmh / 3.6;
    let first = track(case.mud, dt)?;
    let start_x = first.params().monitor_x - 0.5 * case.mud - 10.0;
    let coupled = Coupled::new(first, VehicleParams::default(), speed, start_x)?;
    Ok((coupled, speed, start_x))
}

/// The iterative reference of `case` at the internal step `dt` s, every
/// step.
pub fn reference(case: &Case, dt: f64) -> Result<Series, ModelError> {
    let (mut coupled, speed, _) = start(case, dt)?;
    let steps = (case.travel / speed / dt).round() as usize;
    let mut series = Series::default();
    for _ in 0..steps {
        let s = coupled.step()?;
        series.force.push(s.force);
        series.rail.push(s.rail_z);
    }
    Ok(series)
}

/// The two sides of an exchanged run.
struct Sides {
    rail: TrackModel,
    car: VehicleIntegrator,
    motion: VehicleMotion,
    hertz: f64,
    offsets: [f64; WHEELS],
    speed: f64,
    start_x: f64,
    /// Forces on the rail as of the last track step, N.
    forces: [f64; WHEELS],
}

impl Sides {
    fn x(&self, time: f64) -> [f64; WHEELS] {
        self.offsets.map(|d| self.start_x + self.speed * time + d)
    }

    fn rail_top(&self, time: f64) -> [f64; WHEELS] {
        let x = self.x(time);
        std::array::from_fn(|w| self.rail.rail_displacement(x[w]) + self.rail.irregularity(x[w]))
    }

    fn rail_under(&self, time: f64) -> [f64; WHEELS] {
        let x = self.x(time);
        std::array::from_fn(|w| self.rail.rail_displacement(x[w]))
    }
}

/// `case` exchanged with `coupling` and `exchange` every `h` s (a whole
/// number of `dt`), at the ends of the communication steps.
pub fn exchanged(
    case: &Case,
    coupling: Coupling,
    exchange: Exchange,
    dt: f64,
    h: f64,
) -> Result<Series, ModelError> {
    let (joint, speed, start_x) = start(case, dt)?;
    let vehicle = VehicleParams::default();
    let (rail, motion) = joint.into_parts();
    let mut s = Sides {
        rail,
        car: VehicleIntegrator::new(vehicle.clone())?,
        hertz: vehicle.hertz_coefficient(),
        offsets: vehicle.wheel_offsets(),
        speed,
        start_x,
        forces: motion.forces,
        motion,
    };
    let substeps = (h / dt).round() as usize;
    let steps = (case.travel / speed / h).round() as usize;
    let mut previous = s.forces;
    let mut series = Series::default();
    let mut wheels = vec![
        ContactWheel {
            x: 0.0,
            wheel_z: 0.0
        };
        WHEELS
    ];
    let mut contact_forces = s.forces.to_vec();
    for k in 0..steps {
        let t0 = k as f64 * h;
        // What each side has at the start of the step: the other's outputs.
        let (wheel_state, given, rail_given) = (s.motion, s.forces, s.rail_top(t0));
        for m in 1..=substeps {
            let tau = m as f64 * dt;
            let x = s.x(t0 + tau);
            match coupling {
                Coupling::Force => {
                    let loads: [WheelLoad; WHEELS] = std::array::from_fn(|w| WheelLoad {
                        x: x[w],
                        force: given[w],
                    });
                    s.rail.step(dt, &loads)?;
                }
                Coupling::ContactInside => {
                    for (w, wheel) in wheels.iter_mut().enumerate() {
                        let (z, v, a) = (
                            wheel_state.q[6 + w],
                            wheel_state.v[6 + w],
                            wheel_state.a[6 + w],
                        );
                        *wheel = ContactWheel {
                            x: x[w],
                            wheel_z: z + (v + 0.5 * a * tau) * tau,
                        };
                    }
                    s.rail
                        .step_with_contact(dt, &wheels, s.hertz, &mut contact_forces)?;
                }
            }
            if exchange == Exchange::Jacobi {
                vehicle_substep(&mut s, coupling, &given, &previous, &rail_given, tau, h, dt)?;
            }
        }
        if coupling == Coupling::ContactInside {
            s.forces = std::array::from_fn(|w| contact_forces[w]);
        }
        if exchange == Exchange::GaussSeidel {
            let new_given = match coupling {
                Coupling::Force => given,
                Coupling::ContactInside => s.forces,
            };
            let rail_new = s.rail_top(t0 + h);
            for m in 1..=substeps {
                let tau = m as f64 * dt;
                vehicle_substep(&mut s, coupling, &new_given, &given, &rail_new, tau, h, dt)?;
            }
            previous = new_given;
        } else {
            previous = given;
        }
        if coupling == Coupling::Force {
            s.forces = s.motion.forces;
        }
        if s.forces.iter().any(|f| f.is_nan() || f.abs() >= DIVERGED) {
            series.diverged = true;
            break;
        }
        series.force.push(s.forces);
        series.rail.push(s.rail_under(t0 + h));
    }
    Ok(series)
}

/// One vehicle substep ending `tau` s into a step of `h`: on the rail top
/// `rail` held (force coupling), or under the forces along the line from
/// `previous` to `given` (contact inside).
#[allow(clippy::too_many_arguments)]
fn vehicle_substep(
    s: &mut Sides,
    coupling: Coupling,
    given: &[f64; WHEELS],
    previous: &[f64; WHEELS],
    rail: &[f64; WHEELS],
    tau: f64,
    h: f64,
    dt: f64,
) -> Result<(), ModelError> {
    s.motion = match coupling {
        Coupling::Force => s.car.step(&s.motion, dt, rail)?,
        Coupling::ContactInside => {
            let load: [f64; WHEELS] =
                std::array::from_fn(|w| given[w] + (given[w] - previous[w]) * tau / h);
            s.car.step_with_forces(&s.motion, dt, &load)?
        }
    };
    Ok(())
}

fn peak(values: &[[f64; WHEELS]]) -> f64 {
    values
        .iter()
        .flatten()
        .fold(f64::NEG_INFINITY, |m, &v| m.max(v))
}

/// `run` (at communication steps of `substeps` reference steps) against
/// `reference` at the same times; `None` when the run diverged.
pub fn compare(run: &Series, reference: &Series, substeps: usize) -> Option<Comparison> {
    if run.diverged {
        return None;
    }
    let steps = (reference.force.len() / substeps).min(run.force.len());
    let at = |k: usize| (k + 1) * substeps - 1;
    let sampled = |series: &[[f64; WHEELS]]| -> Vec<[f64; WHEELS]> {
        (0..steps).map(|k| series[at(k)]).collect()
    };
    let (force, rail) = (sampled(&reference.force), sampled(&reference.rail));
    let worst_force = (0..steps)
        .flat_map(|k| (0..WHEELS).map(move |w| (k, w)))
        .map(|(k, w)| (run.force[k][w] - force[k][w]).abs())
        .fold(0.0f64, f64::max);
    let relative = |a: f64, b: f64| (a - b).abs() / b.abs();
    Some(Comparison {
        peak_force: relative(peak(&run.force[..steps]), peak(&force)),
        peak_rail: relative(peak(&run.rail[..steps]), peak(&rail)),
        worst_force,
    })
}

/// Largest force error, N, of the contact-inside Jacobi exchange against
/// the reference at the ends of the communication steps of `h` s (a whole
/// number of `dt`), the car at `kmh` km/h over a zone of `mud` m, 20 m of
/// travel.
pub fn worst_error(mud: f64, kmh: f64, dt: f64, h: f64) -> Result<f64, ModelError> {
    let case = Case {
        mud,
        kmh,
        travel: 20.0,
    };
    let reference = reference(&case, dt)?;
    let run = exchanged(&case, Coupling::ContactInside, Exchange::Jacobi, dt, h)?;
    let substeps = (h / dt).round() as usize;
    Ok(compare(&run, &reference, substeps).map_or(f64::INFINITY, |c| c.worst_force))
}
