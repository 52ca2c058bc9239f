//! The track of an FMU: a fixed track computed as a whole, or a line
//! computed on a moving window, as `window.enabled` chooses. Positions are
//! along the track (or line), m; z is downward positive.

use crate::error::ModelError;
use crate::line::{LineState, LineTrack};
use crate::model::{ContactWheel, SectionResponse, TrackModel, WheelLoad};
use crate::params::TrackParams;

/// A fixed track or a line on a moving window (boxed: a model holds
/// kilobytes of caches inline).
pub enum TrackOrLine {
    /// The whole track, [`TrackModel`].
    Fixed(Box<TrackModel>),
    /// A line on a moving window, [`LineTrack`].
    Line(Box<LineTrack>),
}

impl TrackOrLine {
    /// Builds the line on its window when `params.window_enabled`, else
    /// the whole track.
    pub fn new(params: TrackParams) -> Result<Self, ModelError> {
        Ok(if params.window_enabled {
            Self::Line(Box::new(LineTrack::new(params)?))
        } else {
            Self::Fixed(Box::new(TrackModel::new(params)?))
        })
    }

    /// The parameters it was built with (the line's, for a line).
    pub fn params(&self) -> &TrackParams {
        match self {
            Self::Fixed(m) => m.params(),
            Self::Line(l) => l.line(),
        }
    }

    /// Where the window starts on the line, m (0 for a fixed track).
    pub fn window_start(&self) -> f64 {
        match self {
            Self::Fixed(_) => 0.0,
            Self::Line(l) => l.span().start,
        }
    }

    /// Static equilibrium under `wheels`, made the current state.
    pub fn equilibrate(&mut self, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        match self {
            Self::Fixed(m) => m.equilibrate(wheels),
            Self::Line(l) => l.equilibrate(wheels),
        }
    }

    /// Advances one step of `dt` s under `wheels` (loads at the step's end).
    pub fn step(&mut self, dt: f64, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        match self {
            Self::Fixed(m) => m.step(dt, wheels),
            Self::Line(l) => l.step(dt, wheels),
        }
    }

    /// [`TrackModel::step_with_contact`].
    pub fn step_with_contact(
        &mut self,
        dt: f64,
        wheels: &[ContactWheel],
        hertz: f64,
        forces: &mut [f64],
    ) -> Result<(), ModelError> {
        match self {
            Self::Fixed(m) => m.step_with_contact(dt, wheels, hertz, forces),
            Self::Line(l) => l.step_with_contact(dt, wheels, hertz, forces),
        }
    }

    /// [`TrackModel::equilibrate_with_contact`].
    pub fn equilibrate_with_contact(
        &mut self,
        wheels: &[ContactWheel],
        hertz: f64,
        forces: &mut [f64],
    ) -> Result<(), ModelError> {
        match self {
            Self::Fixed(m) => m.equilibrate_with_contact(wheels, hertz, forces),
            Self::Line(l) => l.equilibrate_with_contact(wheels, hertz, forces),
        }
    }

    /// [`TrackModel::compliance`], m/N, for wheels at `x` m.
    pub fn compliance(
        &mut self,
        x: &[f64],
        dt: f64,
        substeps: usize,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        match self {
            Self::Fixed(m) => m.compliance(x, dt, substeps, out),
            Self::Line(l) => l.compliance(x, dt, substeps, out),
        }
    }

    /// A copy of the dynamic state; a fixed track's window starts at 0.
    pub fn state(&self) -> LineState {
        match self {
            Self::Fixed(m) => LineState {
                window_start: 0,
                window_periods: 0,
                track: m.state(),
            },
            Self::Line(l) => l.state(),
        }
    }

    /// After a failed step, with the contact or under forces, puts the
    /// track or line back as it was before the step
    /// ([`LineTrack::undo_failed_step`]; a fixed track's step leaves its
    /// state as it was on error).
    pub fn undo_failed_step(&mut self) -> Result<(), ModelError> {
        match self {
            Self::Fixed(_) => Ok(()),
            Self::Line(l) => l.undo_failed_step(),
        }
    }

    /// Restores a state taken from a track or line with the same
    /// parameters.
    pub fn restore(&mut self, state: &LineState) -> Result<(), ModelError> {
        match self {
            Self::Fixed(_) if (state.window_start, state.window_periods) != (0, 0) => {
                Err(ModelError::InvalidState(format!(
                    "a window at slab period {} of {} periods on a track computed as a whole",
                    state.window_start, state.window_periods
                )))
            }
            Self::Fixed(m) => m.restore(&state.track),
            Self::Line(l) => l.restore(state),
        }
    }

    /// Rail displacement at `x` m, m (0 outside the window).
    pub fn rail_displacement(&self, x: f64) -> f64 {
        match self {
            Self::Fixed(m) => m.rail_displacement(x),
            Self::Line(l) => l.rail_displacement(x),
        }
    }

    /// Rail velocity at `x` m, m/s (0 outside the window).
    pub fn rail_velocity(&self, x: f64) -> f64 {
        match self {
            Self::Fixed(m) => m.rail_velocity(x),
            Self::Line(l) => l.rail_velocity(x),
        }
    }

    /// Vertical irregularity at `x` m, m.
    pub fn irregularity(&self, x: f64) -> f64 {
        match self {
            Self::Fixed(m) => m.irregularity(x),
            Self::Line(l) => l.irregularity(x),
        }
    }

    /// Responses at the monitoring section (all 0 while a window does not
    /// hold it).
    pub fn section(&self) -> SectionResponse {
        match self {
            Self::Fixed(m) => m.section(),
            Self::Line(l) => l.section(),
        }
    }

    /// Responses at the `k`-th (0-based) monitoring section of the line
    /// file; `None` when there is no such section.
    pub fn monitor_section(&self, k: usize) -> Option<SectionResponse> {
        match self {
            Self::Fixed(m) => m.monitor_section(k),
            Self::Line(l) => l.monitor_section(k),
        }
    }
}
