//! The track's errors in the words of its FMU: parameters and inputs by
//! their public names, and the kind of failure the FMI layer reports.

use fmi2::error::ModelFailure;
use track_subgrade::error::{Input, Names, Param};
use track_subgrade::ModelError;

use crate::parameter_names;

/// The public names of the track FMU.
pub struct TrackNames;

impl Names for TrackNames {
    fn parameter(&self, p: Param) -> String {
        match p {
            Param::Track(t) => parameter_names::public(t).0.to_owned(),
            Param::Vehicle(v) => format!("{v:?}"),
        }
    }

    fn input(&self, i: Input) -> String {
        match i {
            Input::WheelPosition(w) => format!("wheel[{}].x", w + 1),
            Input::WheelForce(w) => format!("wheel[{}].F", w + 1),
            Input::WheelDisplacement(w) => format!("wheel[{}].zWheel", w + 1),
            Input::StepSize => "step size".to_owned(),
        }
    }
}

/// The message of `e` with the FMU's names.
pub fn message(e: &ModelError) -> String {
    e.describe(&TrackNames)
}

/// `e` as the FMI layer classifies it, with `context` before the message.
pub fn failure(context: &str, e: &ModelError) -> ModelFailure {
    ModelFailure::new(e.is_divergence(), format!("{context}{}", message(e)))
}
