//! Monolithic reference of the vehicle on the track: both in one Newmark
//! average-acceleration scheme with the same step, the Hertz forces at the
//! end of each step solved to a tight tolerance by fixed-point iteration
//! with Aitken relaxation (the track restored and re-stepped until the
//! forces agree). The vehicle is stepped by the same integrator as the
//! vehicle FMU; this is the yardstick for the co-simulation of the two
//! FMUs. Wheel flats ([`Coupled::with_flats`]) lower each wheel's contact
//! point as the two FMUs that solve the contact lower it.

use crate::error::{Divergence, ModelError};
use crate::model::{SectionResponse, TrackModel, WheelLoad};
use crate::track::Track;
use crate::vehicle::{VehicleParams, WHEELS};
use crate::vehicle_dynamics::{VehicleIntegrator, VehicleMotion};
use crate::wheel_flat::WheelFlats;

/// What one step produced.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CoupledSample {
    /// Time at the end of the step, s.
    pub time: f64,
    /// Wheel positions, m.
    pub wheel_x: [f64; WHEELS],
    /// Wheel-rail forces, N.
    pub force: [f64; WHEELS],
    /// Rail displacement under each wheel, m.
    pub rail_z: [f64; WHEELS],
    /// Wheelset displacements, downward positive, m.
    pub wheel_z: [f64; WHEELS],
    /// Car body vertical acceleration, m/s^2.
    pub body_acceleration: f64,
    /// Track responses at the monitoring section.
    pub section: SectionResponse,
    /// Fixed-point iterations the step took.
    pub iterations: usize,
}

/// The coupled vehicle-track system, on a fixed track or a line.
pub struct Coupled<T: Track = TrackModel> {
    track: T,
    vehicle: VehicleIntegrator,
    motion: VehicleMotion,
    dt: f64,
    speed: f64,
    start_x: f64,
    /// The wheels' flats.
    flats: WheelFlats,
    /// Relative force tolerance of the iteration.
    pub tolerance: f64,
}

impl<T: Track> Coupled<T> {
    /// Places the car centre at `start_x` m, running at `speed` m/s, in
    /// static equilibrium on the track.
    pub fn new(
        track: T,
        vehicle: VehicleParams,
        speed: f64,
        start_x: f64,
    ) -> Result<Self, ModelError> {
        let no_flats = (WheelFlats::DEFAULT_LENGTH, 0.0, [0.0; WHEELS]);
        Self::with_flats(track, vehicle, speed, start_x, no_flats)
    }

    /// [`Coupled::new`] with wheel flats of `length` m, each wheel's of
    /// `depths` m (0: none), each flat's centre on the rail where its wheel
    /// stands at `x` m (and a wheel circumference before and after), which
    /// the static equilibrium already stands on. A value out of its range
    /// is refused with [`ModelError::InvalidFlat`].
    pub fn with_flats(
        track: T,
        vehicle: VehicleParams,
        speed: f64,
        start_x: f64,
        (length, x, depths): (f64, f64, [f64; WHEELS]),
    ) -> Result<Self, ModelError> {
        let flats = WheelFlats {
            length,
            x,
            depths: depths.to_vec(),
        };
        if let Some(error) = flats.error() {
            return Err(error);
        }
        let vehicle = VehicleIntegrator::new(vehicle)?;
        let dt = track.dt();
        let motion = vehicle.equilibrium(&[0.0; WHEELS])?;
        let mut coupled = Coupled {
            track,
            vehicle,
            motion,
            dt,
            speed,
            start_x,
            flats,
            tolerance: 1e-9,
        };
        coupled.equilibrate()?;
        Ok(coupled)
    }

    /// The track and the vehicle's motion in their joint static
    /// equilibrium (or wherever the steps left them), for a run by another
    /// scheme from the same start.
    pub fn into_parts(self) -> (T, VehicleMotion) {
        (self.track, self.motion)
    }

    /// The track.
    pub fn track(&self) -> &T {
        &self.track
    }

    fn wheel_x(&self, time: f64) -> [f64; WHEELS] {
        let centre = self.start_x + self.speed * time;
        self.vehicle.params().wheel_offsets().map(|d| centre + d)
    }

    /// The rail top each wheel meets, m: the rail's displacement, the
    /// irregularity and the wheel's flat (a flat lowers the contact point
    /// as a dip in the rail would).
    fn rail_top(&self, x: &[f64; WHEELS]) -> [f64; WHEELS] {
        let radius = self.vehicle.params().wheel_radius;
        std::array::from_fn(|w| {
            self.track.rail_displacement(x[w])
                + self.track.irregularity(x[w])
                + self.flats.drop(w, x[w], radius)
        })
    }

    fn loads(x: &[f64; WHEELS], f: &[f64; WHEELS]) -> [WheelLoad; WHEELS] {
        std::array::from_fn(|w| WheelLoad {
            x: x[w],
            force: f[w],
        })
    }

    /// Static equilibrium of vehicle and track together: the track under
    /// the vehicle's static forces, the vehicle on the track's rail, until
    /// the forces agree.
    fn equilibrate(&mut self) -> Result<(), ModelError> {
        let x = self.wheel_x(0.0);
        let scale = self.vehicle.params().weight() / WHEELS as f64;
        for _ in 0..50 {
            let f = self.motion.forces;
            self.track.equilibrate(&Self::loads(&x, &f))?;
            self.motion = self.vehicle.equilibrium(&self.rail_top(&x))?;
            let change = (0..WHEELS)
                .map(|w| (self.motion.forces[w] - f[w]).abs())
                .fold(0.0, f64::max);
            if change < self.tolerance * scale {
                self.track
                    .equilibrate(&Self::loads(&x, &self.motion.forces))?;
                return Ok(());
            }
        }
        Err(ModelError::Solver(
            "coupled static equilibrium did not converge".into(),
        ))
    }

    /// Advances one step: the track steps under guessed end-of-step forces,
    /// the vehicle steps on the rail top that results (its Hertz forces
    /// solved implicitly), and the guess is corrected until the two agree.
    pub fn step(&mut self) -> Result<CoupledSample, ModelError> {
        let time = self.track.time() + self.dt;
        let x = self.wheel_x(time);
        let mut f = self.motion.forces;
        self.track.place(&Self::loads(&x, &f))?;
        let saved = self.track.state();
        let mut previous_residual: Option<[f64; WHEELS]> = None;
        let mut relaxation = 0.5;
        let scale = self.vehicle.params().weight() / WHEELS as f64;
        for iteration in 1..=100 {
            self.track.restore(&saved)?;
            self.track.step(self.dt, &Self::loads(&x, &f))?;
            let trial = self
                .vehicle
                .step(&self.motion, self.dt, &self.rail_top(&x))?;
            let residual: [f64; WHEELS] = std::array::from_fn(|w| trial.forces[w] - f[w]);
            let worst = residual.iter().fold(0.0f64, |m, r| m.max(r.abs()));
            if worst < self.tolerance * scale {
                self.motion = VehicleMotion { forces: f, ..trial };
                return Ok(CoupledSample {
                    time,
                    wheel_x: x,
                    force: f,
                    rail_z: std::array::from_fn(|w| self.track.rail_displacement(x[w])),
                    wheel_z: std::array::from_fn(|w| trial.q[6 + w]),
                    body_acceleration: trial.a[0],
                    section: self.track.section(),
                    iterations: iteration,
                });
            }
            // Aitken's update of the relaxation factor.
            if let Some(prev) = previous_residual {
                let diff: [f64; WHEELS] = std::array::from_fn(|w| residual[w] - prev[w]);
                let num: f64 = (0..WHEELS).map(|w| prev[w] * diff[w]).sum();
                let den: f64 = diff.iter().map(|d| d * d).sum();
                if den > 0.0 {
                    relaxation = (-relaxation * num / den).clamp(0.05, 1.0);
                }
            }
            for w in 0..WHEELS {
                f[w] += relaxation * residual[w];
            }
            previous_residual = Some(residual);
        }
        self.track.restore(&saved)?;
        Err(ModelError::Diverged {
            time,
            cause: Divergence::NoConvergence { iterations: 100 },
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::passage::centred_case;

    /// A flat out of its range is refused before the vehicle's
    /// equilibrium is sought, by the FMUs' parameter name, the value and
    /// the range.
    #[test]
    fn a_flat_out_of_range_is_refused_by_name() {
        let track = TrackModel::new(centred_case(60.48, 0.0)).expect("a track");
        let refused = Coupled::with_flats(
            track,
            VehicleParams::default(),
            69.4,
            20.0,
            (0.05, 30.0, [0.0, 0.01, 0.0, 0.0]),
        );
        match refused {
            Err(e @ ModelError::InvalidFlat { .. }) => {
                let message = e.to_string();
                assert!(
                    message.contains("wheel[2].flat.depth = 1e-2")
                        && message.contains("[0, 0.005] m"),
                    "{message}"
                );
            }
            Err(other) => panic!("refused for another reason: {other}"),
            Ok(_) => panic!("a 10 mm flat is accepted"),
        }
    }
}
