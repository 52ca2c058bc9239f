//! What a coupled vehicle-track solver needs of a track: a fixed track
//! model, or a line computed on a window that follows the wheels.

use crate::error::ModelError;
use crate::line::{LineState, LineTrack};
use crate::model::{SectionResponse, TrackModel, TrackState, WheelLoad};

/// A track the vehicle runs on. Positions are along the track (or line),
/// m; z is downward positive.
pub trait Track {
    /// A saved dynamic state.
    type State;

    /// The internal time step the track was built with, s.
    fn dt(&self) -> f64;

    /// Simulation time, s.
    fn time(&self) -> f64;

    /// Makes the track ready for loads at `wheels` (a moving window moves
    /// for them), so that states saved after it can be stepped from
    /// repeatedly without moving again.
    fn place(&mut self, wheels: &[WheelLoad]) -> Result<(), ModelError>;

    /// Static equilibrium under `wheels`, made the current state.
    fn equilibrate(&mut self, wheels: &[WheelLoad]) -> Result<(), ModelError>;

    /// Advances one step of `dt` s under `wheels` (loads at the step's end).
    fn step(&mut self, dt: f64, wheels: &[WheelLoad]) -> Result<(), ModelError>;

    /// A copy of the dynamic state.
    fn state(&self) -> Self::State;

    /// Restores a state taken from this track.
    fn restore(&mut self, state: &Self::State) -> Result<(), ModelError>;

    /// Rail displacement at `x` m, m.
    fn rail_displacement(&self, x: f64) -> f64;

    /// Vertical irregularity at `x` m, m.
    fn irregularity(&self, x: f64) -> f64;

    /// Responses at the monitoring section.
    fn section(&self) -> SectionResponse;
}

impl Track for TrackModel {
    type State = TrackState;

    fn dt(&self) -> f64 {
        self.params().dt
    }

    fn time(&self) -> f64 {
        TrackModel::time(self)
    }

    fn place(&mut self, _wheels: &[WheelLoad]) -> Result<(), ModelError> {
        Ok(())
    }

    fn equilibrate(&mut self, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        TrackModel::equilibrate(self, wheels)
    }

    fn step(&mut self, dt: f64, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        TrackModel::step(self, dt, wheels)
    }

    fn state(&self) -> TrackState {
        TrackModel::state(self)
    }

    fn restore(&mut self, state: &TrackState) -> Result<(), ModelError> {
        TrackModel::restore(self, state)
    }

    fn rail_displacement(&self, x: f64) -> f64 {
        TrackModel::rail_displacement(self, x)
    }

    fn irregularity(&self, x: f64) -> f64 {
        TrackModel::irregularity(self, x)
    }

    fn section(&self) -> SectionResponse {
        TrackModel::section(self)
    }
}

impl Track for LineTrack {
    type State = LineState;

    fn dt(&self) -> f64 {
        self.line().dt
    }

    fn time(&self) -> f64 {
        LineTrack::time(self)
    }

    fn place(&mut self, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        LineTrack::place(self, wheels)
    }

    fn equilibrate(&mut self, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        LineTrack::equilibrate(self, wheels)
    }

    fn step(&mut self, dt: f64, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        LineTrack::step(self, dt, wheels)
    }

    fn state(&self) -> LineState {
        LineTrack::state(self)
    }

    fn restore(&mut self, state: &LineState) -> Result<(), ModelError> {
        LineTrack::restore(self, state)
    }

    fn rail_displacement(&self, x: f64) -> f64 {
        LineTrack::rail_displacement(self, x)
    }

    fn irregularity(&self, x: f64) -> f64 {
        LineTrack::irregularity(self, x)
    }

    fn section(&self) -> SectionResponse {
        LineTrack::section(self)
    }
}
