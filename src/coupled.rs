//! Monolithic reference of the vehicle on the track: both in one Newmark
//! average-acceleration scheme with the same step, the Hertz forces at the
//! end of each step solved to a tight tolerance by fixed-point iteration
//! with Aitken relaxation (track and vehicle restored and re-stepped until
//! the forces agree). It is the yardstick for the co-simulation through
//! the two FMUs.

use nalgebra::SMatrix;

use crate::error::ModelError;
use crate::model::{SectionResponse, TrackModel, WheelLoad};
use crate::vehicle::{self, Vector, VehicleParams, WHEELS};

const BETA: f64 = 0.25;
const GAMMA: f64 = 0.5;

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
    /// Car body vertical acceleration, m/s^2.
    pub body_acceleration: f64,
    /// Track responses at the monitoring section.
    pub section: SectionResponse,
    /// Fixed-point iterations the step took.
    pub iterations: usize,
}

/// Vehicle state (displacement, velocity, acceleration).
#[derive(Debug, Clone, Copy)]
struct VehicleState {
    q: Vector,
    v: Vector,
    a: Vector,
}

/// The coupled vehicle-track system.
pub struct Coupled {
    track: TrackModel,
    vehicle: VehicleParams,
    damping: SMatrix<f64, 10, 10>,
    stiffness: SMatrix<f64, 10, 10>,
    effective_inverse: SMatrix<f64, 10, 10>,
    state: VehicleState,
    dt: f64,
    speed: f64,
    start_x: f64,
    forces: [f64; WHEELS],
    /// Relative force tolerance of the iteration.
    pub tolerance: f64,
}

impl Coupled {
    /// Places the car centre at `start_x` m, running at `speed` m/s, in
    /// static equilibrium on the track.
    pub fn new(
        track: TrackModel,
        vehicle: VehicleParams,
        speed: f64,
        start_x: f64,
    ) -> Result<Self, ModelError> {
        vehicle.validate()?;
        let dt = track.params().dt;
        let (mass, damping, stiffness) = (vehicle.mass(), vehicle.damping(), vehicle.stiffness());
        let effective = mass + damping * (GAMMA * dt) + stiffness * (BETA * dt * dt);
        let effective_inverse = effective
            .try_inverse()
            .ok_or_else(|| ModelError::Solver("vehicle effective matrix is singular".into()))?;
        let mut coupled = Coupled {
            track,
            vehicle,
            damping,
            stiffness,
            effective_inverse,
            state: VehicleState {
                q: Vector::zeros(),
                v: Vector::zeros(),
                a: Vector::zeros(),
            },
            dt,
            speed,
            start_x,
            forces: [0.0; WHEELS],
            tolerance: 1e-9,
        };
        coupled.equilibrate()?;
        Ok(coupled)
    }

    /// The track model.
    pub fn track(&self) -> &TrackModel {
        &self.track
    }

    fn wheel_x(&self, time: f64) -> [f64; WHEELS] {
        let centre = self.start_x + self.speed * time;
        self.vehicle.wheel_offsets().map(|d| centre + d)
    }

    fn rail_top(&self, x: &[f64; WHEELS]) -> [f64; WHEELS] {
        std::array::from_fn(|w| self.track.rail_displacement(x[w]) + self.track.irregularity(x[w]))
    }

    fn loads(x: &[f64; WHEELS], f: &[f64; WHEELS]) -> [WheelLoad; WHEELS] {
        std::array::from_fn(|w| WheelLoad {
            x: x[w],
            force: f[w],
        })
    }

    /// Static equilibrium of vehicle and track together.
    fn equilibrate(&mut self) -> Result<(), ModelError> {
        let x = self.wheel_x(0.0);
        let mut f = [self.vehicle.weight() / WHEELS as f64; WHEELS];
        for _ in 0..50 {
            self.track.equilibrate(&Self::loads(&x, &f))?;
            let q = vehicle::static_state(&self.vehicle, &self.rail_top(&x))?;
            let next = vehicle::contact_forces(&self.vehicle, &q, &self.rail_top(&x));
            let change = (0..WHEELS)
                .map(|w| (next[w] - f[w]).abs())
                .fold(0.0, f64::max);
            f = next;
            self.state.q = q;
            if change < self.tolerance * self.vehicle.weight() {
                self.track.equilibrate(&Self::loads(&x, &f))?;
                self.forces = f;
                return Ok(());
            }
        }
        Err(ModelError::Solver(
            "coupled static equilibrium did not converge".into(),
        ))
    }

    /// Vehicle Newmark step under contact forces `f` at the step's end.
    fn vehicle_step(&self, f: &[f64; WHEELS]) -> VehicleState {
        let (s, dt) = (&self.state, self.dt);
        let q_pred = s.q + s.v * dt + s.a * ((0.5 - BETA) * dt * dt);
        let v_pred = s.v + s.a * ((1.0 - GAMMA) * dt);
        let mut load = self.vehicle.gravity();
        for w in 0..WHEELS {
            load[6 + w] -= f[w];
        }
        let a = self.effective_inverse * (load - self.damping * v_pred - self.stiffness * q_pred);
        VehicleState {
            q: q_pred + a * (BETA * dt * dt),
            v: v_pred + a * (GAMMA * dt),
            a,
        }
    }

    /// Advances one step.
    pub fn step(&mut self) -> Result<CoupledSample, ModelError> {
        let time = self.track.time() + self.dt;
        let x = self.wheel_x(time);
        let saved = self.track.state();
        let mut f = self.forces;
        let mut previous_residual: Option<[f64; WHEELS]> = None;
        let mut relaxation = 0.5;
        let scale = self.vehicle.weight() / WHEELS as f64;
        for iteration in 1..=100 {
            self.track.restore(&saved)?;
            self.track.step(self.dt, &Self::loads(&x, &f))?;
            let trial = self.vehicle_step(&f);
            let hertz = vehicle::contact_forces(&self.vehicle, &trial.q, &self.rail_top(&x));
            let residual: [f64; WHEELS] = std::array::from_fn(|w| hertz[w] - f[w]);
            let worst = residual.iter().fold(0.0f64, |m, r| m.max(r.abs()));
            if worst < self.tolerance * scale {
                self.state = trial;
                self.forces = f;
                return Ok(CoupledSample {
                    time,
                    wheel_x: x,
                    force: f,
                    rail_z: std::array::from_fn(|w| self.track.rail_displacement(x[w])),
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
            detail: "the wheel-rail forces did not converge in 100 iterations".into(),
        })
    }
}
