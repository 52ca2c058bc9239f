//! A fixed-step master's exchange between the track and the vehicle,
//! emulated on the physics, against the iterative vehicle–track reference
//! of [`Coupled`]. The master exchanges values once per communication step
//! of h and never rolls back; each side steps in solver.dt substeps and
//! treats the values as the FMUs do:
//!
//! - [`Coupling::Force`]: TrackSubgrade and VehicleCRH2C. The track holds
//!   the wheel forces over the step, the vehicle the rail top (rail
//!   displacement plus irregularity) under its wheels.
//! - [`Coupling::ComplianceCorrected`]: TrackSubgrade and a vehicle that
//!   reads the track's compliance and, at the end of each step, gives the
//!   track the forces of the next one, predicted against the rail
//!   linearized by it (built here only, not as an FMU: see
//!   docs/coupling.md).
//! - [`Coupling::ContactInside`]: TrackSubgradeContact and
//!   VehicleCRH2CForceIn. The track moves each wheel from its displacement
//!   with its velocity and acceleration and solves the contact with the
//!   rail in every substep; the vehicle takes forces of the step's start
//!   along the line through their last two values, forces of its end
//!   along the line from those of its start.
//!
//! [`Exchange::Jacobi`] steps both on the other's outputs at the start of
//! the step, as fixed-step SSP players do; [`Exchange::GaussSeidel`] steps
//! the track first and gives the vehicle the track's new outputs. The run:
//! the car with irregularity over a 100.8 m track, from 10 m before the
//! zone across it, from the joint static equilibrium.

use crate::coupled::Coupled;
use crate::error::ModelError;
use crate::model::{ContactWheel, TrackModel, WheelLoad};
use crate::params::TrackParams;
use crate::passage::centred_case;
use crate::vehicle::{VehicleParams, WHEELS};
use crate::vehicle_dynamics::{VehicleIntegrator, VehicleMotion};

/// Which side holds the wheel–rail contact.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Coupling {
    /// The vehicle: forces to the track, rail back.
    Force,
    /// The track: wheel motion to the track, forces back.
    ContactInside,
    /// The vehicle, solving its contact against the rail linearized by the
    /// track's compliance: forces to the track, rail and compliance back.
    ComplianceCorrected,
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
    TrackModel::new(TrackParams {
        irregularity_enabled: true,
        dt,
        ..centred_case(100.8, mud)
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
    /// Both sides of `case` in their joint static equilibrium.
    fn new(case: &Case, dt: f64) -> Result<Self, ModelError> {
        let (joint, speed, start_x) = start(case, dt)?;
        let vehicle = VehicleParams::default();
        let (rail, motion) = joint.into_parts();
        Ok(Sides {
            rail,
            car: VehicleIntegrator::new(vehicle.clone())?,
            hertz: vehicle.hertz_coefficient(),
            offsets: vehicle.wheel_offsets(),
            speed,
            start_x,
            forces: motion.forces,
            motion,
        })
    }

    fn x(&self, time: f64) -> [f64; WHEELS] {
        self.offsets.map(|d| self.start_x + self.speed * time + d)
    }

    /// One track substep of `dt` s ending at `time` s, the wheels carrying
    /// `forces` N.
    fn step_rail(&mut self, time: f64, dt: f64, forces: &[f64; WHEELS]) -> Result<(), ModelError> {
        let x = self.x(time);
        let loads: [WheelLoad; WHEELS] = std::array::from_fn(|w| WheelLoad {
            x: x[w],
            force: forces[w],
        });
        self.rail.step(dt, &loads)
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
    match coupling {
        Coupling::Force => held_or_contact(case, false, exchange, dt, h),
        Coupling::ContactInside => held_or_contact(case, true, exchange, dt, h),
        Coupling::ComplianceCorrected => compliance_corrected(case, exchange, dt, h),
    }
}

/// The force pair (the track holds the forces, the vehicle the rail top),
/// or with `contact` the contact pair.
fn held_or_contact(
    case: &Case,
    contact: bool,
    exchange: Exchange,
    dt: f64,
    h: f64,
) -> Result<Series, ModelError> {
    let mut s = Sides::new(case, dt)?;
    let substeps = (h / dt).round() as usize;
    let steps = (case.travel / s.speed / h).round() as usize;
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
            if !contact {
                s.step_rail(t0 + tau, dt, &given)?;
            } else {
                let x = s.x(t0 + tau);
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
            if exchange == Exchange::Jacobi {
                let inputs = VehicleInputs {
                    rail: &rail_given,
                    forces: &given,
                    previous: &previous,
                    at_end: false,
                };
                vehicle_substep(&mut s, contact, &inputs, tau, h, dt)?;
            }
        }
        if contact {
            s.forces = std::array::from_fn(|w| contact_forces[w]);
        }
        if exchange == Exchange::GaussSeidel {
            let new_given = if contact { s.forces } else { given };
            let rail_new = s.rail_top(t0 + h);
            let inputs = VehicleInputs {
                rail: &rail_new,
                forces: &new_given,
                previous: &given,
                at_end: true,
            };
            for m in 1..=substeps {
                vehicle_substep(&mut s, contact, &inputs, m as f64 * dt, h, dt)?;
            }
            previous = new_given;
        } else {
            previous = given;
        }
        if !contact {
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

/// What the vehicle has over a step: the rail top at its end (force
/// coupling), or the forces, of the step's start or, `at_end`, of its end
/// (the track stepped first), and the ones before (contact inside).
struct VehicleInputs<'a> {
    rail: &'a [f64; WHEELS],
    forces: &'a [f64; WHEELS],
    previous: &'a [f64; WHEELS],
    at_end: bool,
}

/// One vehicle substep ending `tau` s into a step of `h`: on the rail top
/// held (force coupling), or under the forces as the force-in vehicle
/// takes them: forces of the step's start along the line from the ones
/// before, forces of its end along the line from the ones of its start.
fn vehicle_substep(
    s: &mut Sides,
    contact: bool,
    inputs: &VehicleInputs,
    tau: f64,
    h: f64,
    dt: f64,
) -> Result<(), ModelError> {
    s.motion = if contact {
        let (f, p) = (inputs.forces, inputs.previous);
        let load: [f64; WHEELS] = if inputs.at_end {
            std::array::from_fn(|w| p[w] + (f[w] - p[w]) * tau / h)
        } else {
            std::array::from_fn(|w| f[w] + (f[w] - p[w]) * tau / h)
        };
        s.car.step_with_forces(&s.motion, dt, &load)?
    } else {
        s.car.step(&s.motion, dt, inputs.rail)?
    };
    Ok(())
}

/// What a vehicle reads from the force-in track at one time: the outputs
/// `wheel[i].z`, `wheel[i].v`, `wheel[i].eta` and `wheel[i].compliance[j]`
/// at the wheels' positions then.
#[derive(Clone, Copy)]
struct RailReading {
    time: f64,
    z: [f64; WHEELS],
    v: [f64; WHEELS],
    eta: [f64; WHEELS],
    compliance: [[f64; WHEELS]; WHEELS],
}

fn read_rail(
    s: &mut Sides,
    time: f64,
    dt: f64,
    substeps: usize,
) -> Result<RailReading, ModelError> {
    let x = s.x(time);
    let mut c = [0.0; WHEELS * WHEELS];
    s.rail.compliance(&x, dt, substeps, &mut c)?;
    Ok(RailReading {
        time,
        z: std::array::from_fn(|w| s.rail.rail_displacement(x[w])),
        v: std::array::from_fn(|w| s.rail.rail_velocity(x[w])),
        eta: std::array::from_fn(|w| s.rail.irregularity(x[w])),
        compliance: std::array::from_fn(|i| std::array::from_fn(|j| c[i * WHEELS + j])),
    })
}

/// The rail top under the wheels at `target` s as a vehicle predicts it
/// from `reading` and `eta_before` (the irregularity one step of `h` s
/// before it): displacement and irregularity along their lines, plus the
/// response to `held` N where it differs from `before` N, the forces the
/// rail carried up to the reading. That response grows as the square of
/// the time a held force has acted, as for a mass: the compliance over
/// `target - reading.time` is taken as (that / h)^2 times the compliance
/// over h.
fn predicted_rail_top(
    reading: &RailReading,
    eta_before: &[f64; WHEELS],
    held: &[f64; WHEELS],
    before: &[f64; WHEELS],
    target: f64,
    h: f64,
) -> [f64; WHEELS] {
    let span = target - reading.time;
    let ratio = span / h;
    std::array::from_fn(|w| {
        let response: f64 = (0..WHEELS)
            .map(|j| reading.compliance[w][j] * (held[j] - before[j]))
            .sum();
        reading.z[w]
            + reading.v[w] * span
            + ratio * ratio * response
            + reading.eta[w]
            + (reading.eta[w] - eta_before[w]) * ratio
    })
}

/// The force-in track and a vehicle that holds the contact and corrects it
/// with the track's compliance. The track holds the forces over a step, so
/// the vehicle gives it, at the end of each of its steps, the forces of the
/// next one: those that close the Hertz contact at that step's end on the
/// rail it predicts there from the track's latest outputs, linearized by
/// the compliance in the forces (`VehicleIntegrator::forces_for_next_step`).
/// Under Jacobi the latest outputs are of the step's start, two steps before
/// the predicted time; under Gauss–Seidel of its end, one step before.
fn compliance_corrected(
    case: &Case,
    exchange: Exchange,
    dt: f64,
    h: f64,
) -> Result<Series, ModelError> {
    let mut s = Sides::new(case, dt)?;
    let substeps = (h / dt).round() as usize;
    let steps = (case.travel / s.speed / h).round() as usize;
    let mut series = Series::default();
    let mut eta_before = read_rail(&mut s, -h, dt, substeps)?.eta;
    let mut latest = read_rail(&mut s, 0.0, dt, substeps)?;
    // The forces of the first step, predicted from the static state.
    let top = predicted_rail_top(&latest, &eta_before, &s.forces, &s.forces, h, h);
    let mut held =
        s.car
            .forces_for_next_step(&s.motion, dt, substeps, &top, &latest.compliance, &s.forces)?;
    let mut before = held;
    for k in 0..steps {
        let t0 = k as f64 * h;
        let at_start = latest;
        for m in 1..=substeps {
            s.step_rail(t0 + m as f64 * dt, dt, &held)?;
        }
        let at_end = read_rail(&mut s, t0 + h, dt, substeps)?;
        for _ in 0..substeps {
            s.motion = s.car.step_with_forces(&s.motion, dt, &held)?;
        }
        let (used, eta_used, carried) = match exchange {
            Exchange::Jacobi => (&at_start, &eta_before, &before),
            Exchange::GaussSeidel => (&at_end, &at_start.eta, &held),
        };
        let top = predicted_rail_top(used, eta_used, &held, carried, t0 + 2.0 * h, h);
        let next =
            s.car
                .forces_for_next_step(&s.motion, dt, substeps, &top, &used.compliance, &held)?;
        series.force.push(held);
        series.rail.push(s.rail_under(t0 + h));
        before = held;
        held = next;
        eta_before = at_start.eta;
        latest = at_end;
        if held.iter().any(|f| f.is_nan() || f.abs() >= DIVERGED) {
            series.diverged = true;
            break;
        }
    }
    Ok(series)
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

/// Largest force error, N, of the contact-inside exchange in `exchange`
/// order against the reference at the ends of the communication steps of
/// `h` s (a whole number of `dt`), the car at `kmh` km/h over a zone of
/// `mud` m, 20 m of travel.
pub fn worst_error(
    mud: f64,
    kmh: f64,
    exchange: Exchange,
    dt: f64,
    h: f64,
) -> Result<f64, ModelError> {
    let case = Case {
        mud,
        kmh,
        travel: 20.0,
    };
    let reference = reference(&case, dt)?;
    let run = exchanged(&case, Coupling::ContactInside, exchange, dt, h)?;
    let substeps = (h / dt).round() as usize;
    Ok(compare(&run, &reference, substeps).map_or(f64::INFINITY, |c| c.worst_force))
}
