//! The track model as the outside world sees it: build from parameters,
//! equilibrate under the initial wheel loads, advance by one internal step,
//! read responses, save and restore the dynamic state.

use crate::error::ModelError;
use crate::params::TrackParams;

/// A wheel acting on the rail.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct WheelLoad {
    /// Position along the track, m.
    pub x: f64,
    /// Wheel-rail force on the rail, N, downward positive.
    pub force: f64,
}

/// Responses at the monitoring section `monitor.x` (z downward positive).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SectionResponse {
    /// Rail displacement, m.
    pub rail_z: f64,
    /// Slab top displacement, m.
    pub slab_z: f64,
    /// Slab top acceleration, m/s^2.
    pub slab_a: f64,
    /// Base top displacement, m.
    pub base_z: f64,
    /// Base top acceleration, m/s^2.
    pub base_a: f64,
    /// Top of the upper subgrade bed: displacement, m.
    pub subgrade_z: f64,
    /// Top of the upper subgrade bed: velocity, m/s.
    pub subgrade_v: f64,
    /// Top of the upper subgrade bed: acceleration, m/s^2.
    pub subgrade_a: f64,
    /// Base-subgrade contact pressure, Pa, compression positive.
    pub contact_p: f64,
}

/// The dynamic state of a model: enough to continue a run exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackState {
    /// Simulation time, s.
    pub time: f64,
    /// Displacements of the free degrees of freedom, m or rad.
    pub displacement: Vec<f64>,
    /// Velocities, m/s or rad/s.
    pub velocity: Vec<f64>,
    /// Accelerations, m/s^2 or rad/s^2.
    pub acceleration: Vec<f64>,
}

/// A built track model.
pub struct TrackModel {
    params: TrackParams,
}

impl TrackModel {
    /// Validates the parameters, meshes, assembles and factorizes.
    pub fn new(params: TrackParams) -> Result<Self, ModelError> {
        params.validate()?;
        Ok(Self { params })
    }

    /// The parameters the model was built with.
    pub fn params(&self) -> &TrackParams {
        &self.params
    }

    /// Number of free degrees of freedom.
    pub fn dof_count(&self) -> usize {
        0
    }

    /// Simulation time, s.
    pub fn time(&self) -> f64 {
        0.0
    }

    /// Solves the static equilibrium under `wheels` and makes it the state at
    /// time zero, with zero velocity and acceleration.
    pub fn equilibrate(&mut self, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        let _ = wheels;
        Err(ModelError::Solver("not built yet".into()))
    }

    /// Advances one internal step of `dt` s; `wheels` are the loads at the end
    /// of the step. A wheel outside [0, track.length] must carry zero force.
    pub fn step(&mut self, dt: f64, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        let _ = (dt, wheels);
        Err(ModelError::Solver("not built yet".into()))
    }

    /// Rail displacement at `x` m, m (0 outside the track).
    pub fn rail_displacement(&self, x: f64) -> f64 {
        let _ = x;
        0.0
    }

    /// Rail velocity at `x` m, m/s (0 outside the track).
    pub fn rail_velocity(&self, x: f64) -> f64 {
        let _ = x;
        0.0
    }

    /// Vertical track irregularity at `x` m, m (0 when disabled).
    pub fn irregularity(&self, x: f64) -> f64 {
        let _ = x;
        0.0
    }

    /// Responses at the monitoring section.
    pub fn section(&self) -> SectionResponse {
        SectionResponse::default()
    }

    /// A copy of the dynamic state.
    pub fn state(&self) -> TrackState {
        TrackState {
            time: 0.0,
            displacement: vec![],
            velocity: vec![],
            acceleration: vec![],
        }
    }

    /// Restores a state taken from a model with the same parameters; fails
    /// when the vector lengths do not match or a value is not finite.
    pub fn restore(&mut self, state: &TrackState) -> Result<(), ModelError> {
        let _ = state;
        Err(ModelError::Solver("not built yet".into()))
    }
}
