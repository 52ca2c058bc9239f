//! The one error type of the physics. It carries what went wrong as data:
//! which parameter or input (by [`Param`] and [`Input`], never by a public
//! name), the rejected value and the valid range. Whoever shows the error to
//! a person names the quantities through [`Names`]: the FMI adapters with
//! the public variable names, the physics' own `Display` with Rust names.

use std::fmt;

pub use crate::param_keys::Param;

use crate::param_keys::TrackParam;
use crate::range::Range;

/// An input of the track model; wheel indices are 0-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Input {
    /// The position of a wheel along the track, m.
    WheelPosition(usize),
    /// The force of a wheel on the rail, N.
    WheelForce(usize),
    /// The vertical displacement of a wheel, m.
    WheelDisplacement(usize),
    /// The internal step, s.
    StepSize,
}

/// Turns [`Param`] and [`Input`] into the names a reader knows.
pub trait Names {
    /// The name of a parameter.
    fn parameter(&self, p: Param) -> String;
    /// The name of an input.
    fn input(&self, i: Input) -> String;
}

/// The physics' own names: the Rust identifiers of the keys.
pub struct RustNames;

impl Names for RustNames {
    fn parameter(&self, p: Param) -> String {
        match p {
            Param::Track(t) => format!("{t:?}"),
            Param::Vehicle(v) => format!("{v:?}"),
        }
    }

    fn input(&self, i: Input) -> String {
        format!("{i:?}")
    }
}

/// Where a parameter's valid values lie, with the numbers the check used.
#[derive(Debug, Clone, PartialEq)]
pub enum Valid {
    /// A range of its own, in `unit`.
    Range(Range, &'static str),
    /// (0, `other` = `bound`) or (0, `other` = `bound`], in `unit`.
    BelowOther {
        /// The parameter that bounds it.
        other: Param,
        /// That parameter's value.
        bound: f64,
        /// Whether `bound` itself is valid.
        inclusive: bool,
        /// Unit of both.
        unit: &'static str,
    },
    /// (`other` = `bound`, inf), in `unit`.
    AboveOther {
        /// The parameter that bounds it.
        other: Param,
        /// That parameter's value.
        bound: f64,
        /// Unit of both.
        unit: &'static str,
    },
    /// [0, `other` / `divisor` = `bound`], m.
    AtMostShareOf {
        /// The parameter that bounds it.
        other: Param,
        /// Its share: 1 for the whole of it, 4 for a quarter.
        divisor: f64,
        /// That share's value, m.
        bound: f64,
    },
    /// (0, half the slab length], m.
    HalfSlabLength(f64),
    /// [two slab periods, 5000], m.
    TwoSlabPeriods(f64),
    /// [0, track length], m.
    WithinTrack(f64),
    /// [0, room left after the zone start], m.
    ZoneWithinTrack(f64),
    /// [one slab period, track length - one slab period], m, when the zone
    /// keeps too little support to hold the base: the base must rest on the
    /// subgrade at both ends.
    ZoneStartClearOfEnds {
        /// One slab period, m.
        margin: f64,
        /// The last valid start, m.
        last: f64,
        /// The base's bending length on the zone's support, m.
        bending: f64,
        /// The residual support, -.
        residual: f64,
    },
    /// [0, room to one slab period before the track end], m, when the zone
    /// keeps too little support to hold the base.
    ZoneLengthClearOfEnds {
        /// The room, m.
        room: f64,
        /// The base's bending length on the zone's support, m.
        bending: f64,
        /// The residual support, -.
        residual: f64,
    },
    /// [0, track length], m, and on a slab.
    MonitorOnSlab(f64),
    /// Values that keep the model under `max` degrees of freedom.
    MeshTooLarge {
        /// Largest accepted count.
        max: f64,
        /// This mesh's estimate.
        dofs: f64,
    },
    /// Fastener spacings whose spans fit on a slab.
    FastenersFitOnSlab {
        /// Spans per slab for this spacing.
        spans: usize,
        /// Slab length, m.
        slab_length: f64,
    },
    /// A position on a slab, not in a gap between slabs.
    OnASlab,
    /// A track computed as a whole, [10, max] m; a longer line needs the
    /// moving window.
    WholeTrackLength(f64),
    /// [0, `longest`] m: a mud-pumping zone on a line whose window, which
    /// holds the zone whole with a wheel's margins beside it, stays within
    /// the `max` m of track the model builds.
    ZoneFitsWindow {
        /// The longest such zone here, m.
        longest: f64,
        /// The longest window, m.
        max: f64,
    },
}

/// Where an input's valid values lie.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InputValid {
    /// Any finite value.
    Finite,
    /// (0, inf).
    Positive,
    /// (0, `limit`] s, the explicit soil's stable step.
    ExplicitSoilStable {
        /// The stable step, s.
        limit: f64,
    },
    /// On the track, [0, `length`] m, while the wheel carries a force.
    OnTrackWhileLoaded {
        /// Track length, m.
        length: f64,
    },
    /// Within the moving window's reach: the loaded wheels, with the
    /// window's margins around them and any mud-pumping zone near them,
    /// fit in the window placed for the rearmost one.
    WithinWindow {
        /// Start of that window on the line, m.
        start: f64,
        /// End of that window on the line, m.
        end: f64,
        /// Track kept behind the rearmost loaded wheel, m.
        rear_margin: f64,
        /// Track kept ahead of the foremost loaded wheel, m.
        front_margin: f64,
    },
    /// Where the window for the loaded wheels, with their margins and the
    /// mud-pumping zones near them held whole, stays within `max` m of track.
    WindowAtMost {
        /// Start of the window those wheels would need on the line, m.
        start: f64,
        /// Its end on the line, m.
        end: f64,
        /// The longest window the model builds, m.
        max: f64,
    },
}

/// What a solution did that a physical one cannot.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Divergence {
    /// A displacement that is NaN or larger than the displacement limit.
    DisplacementBeyondLimit {
        /// The displacement seen, m.
        value: f64,
        /// The limit (parameter [`TrackParam::DisplacementLimit`]), m.
        limit: f64,
    },
    /// The iteration of a coupled solve did not converge.
    NoConvergence {
        /// Iterations made.
        iterations: usize,
    },
    /// The open and closed springs of the unilateral base-subgrade
    /// contact kept changing.
    ContactUnsettled {
        /// Active-set passes made.
        passes: usize,
    },
}

/// Why a model could not be built or advanced.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// A parameter is outside its valid range.
    InvalidParameter {
        /// Which parameter.
        param: Param,
        /// The rejected value, in the parameter's SI unit.
        value: f64,
        /// The valid values.
        valid: Valid,
    },
    /// A feature placed along the track (`crate::params::Features`) has a
    /// field outside its valid range.
    InvalidFeature {
        /// Where the feature was given.
        origin: crate::params::Origin,
        /// The field, as the line file names it.
        field: &'static str,
        /// The rejected value as given (a number in the field's SI unit, or
        /// the text that is not one).
        value: String,
        /// The valid values, with their unit.
        valid: String,
    },
    /// A wheel flat's value is outside its valid range.
    InvalidFlat {
        /// Which value.
        field: crate::wheel_flat::FlatField,
        /// The rejected value, m.
        value: f64,
        /// The valid values, with their unit.
        valid: String,
    },
    /// An input is outside its valid range or not finite.
    InvalidInput {
        /// Which input.
        input: Input,
        /// The rejected value, in the input's SI unit.
        value: f64,
        /// The valid values.
        valid: InputValid,
    },
    /// A saved state does not fit the model (length, non-finite value).
    InvalidState(String),
    /// The solution stopped being finite or grew past physical bounds.
    Diverged {
        /// Simulation time at which the fault was detected, s.
        time: f64,
        /// What was seen.
        cause: Divergence,
    },
    /// The static equilibrium under the initial forces is beyond physical
    /// bounds: the track is (nearly) unsupported or the forces are far too
    /// large.
    Unsupported {
        /// What was seen.
        cause: Divergence,
    },
    /// The matrix to factorize is not positive definite: the track is
    /// (nearly) unsupported, so rounding wins over its weakest spring.
    NotPositiveDefinite(String),
    /// The linear solver could not factorize or solve.
    Solver(String),
}

impl ModelError {
    /// Shorthand for [`ModelError::InvalidParameter`] of a track parameter.
    pub fn track(param: TrackParam, value: f64, valid: Valid) -> Self {
        Self::InvalidParameter {
            param: Param::Track(param),
            value,
            valid,
        }
    }

    /// Shorthand for [`ModelError::InvalidInput`].
    pub fn input(input: Input, value: f64, valid: InputValid) -> Self {
        Self::InvalidInput {
            input,
            value,
            valid,
        }
    }

    /// Whether the error is a numerical failure rather than a value the
    /// model cannot use.
    pub fn is_divergence(&self) -> bool {
        matches!(
            self,
            Self::Diverged { .. } | Self::NotPositiveDefinite(_) | Self::Solver(_)
        )
    }

    /// The message, with parameters and inputs named by `names`.
    pub fn describe(&self, names: &dyn Names) -> String {
        match self {
            Self::InvalidParameter {
                param,
                value,
                valid,
            } => format!(
                "parameter {} = {value:e} is outside its valid range {}",
                names.parameter(*param),
                describe_valid(valid, names)
            ),
            Self::InvalidInput {
                input,
                value,
                valid,
            } => {
                let range = match valid {
                    InputValid::Finite => "finite".to_owned(),
                    InputValid::Positive => "(0, inf) s".to_owned(),
                    InputValid::ExplicitSoilStable { limit } => format!(
                        "(0, {limit:e}] s, the stable step of the subgrade integrated explicitly \
                         ({} = true)",
                        names.parameter(Param::Track(TrackParam::ExplicitSoil))
                    ),
                    InputValid::OnTrackWhileLoaded { length } => {
                        let force = match input {
                            Input::WheelPosition(i) => names.input(Input::WheelForce(*i)),
                            other => names.input(*other),
                        };
                        format!(
                            "[0, {} = {length}] m while {force} is not 0",
                            names.parameter(Param::Track(TrackParam::TrackLength))
                        )
                    }
                    InputValid::WithinWindow {
                        start,
                        end,
                        rear_margin,
                        front_margin,
                    } => format!(
                        "(at most {} m): the window [{start}, {end}] m keeps {} = {rear_margin} m \
                         behind the rearmost and {} = {front_margin} m ahead of the foremost \
                         loaded wheel and holds any mud-pumping zone near them whole; the \
                         wheels need a longer {}",
                        end - front_margin,
                        names.parameter(Param::Track(TrackParam::WindowRearMargin)),
                        names.parameter(Param::Track(TrackParam::WindowFrontMargin)),
                        names.parameter(Param::Track(TrackParam::WindowLength)),
                    ),
                    InputValid::WindowAtMost { start, end, max } => format!(
                        "(a window of at most {max} m): the loaded wheels with their margins \
                         and the mud-pumping zones near them held whole would need the window \
                         [{start}, {end}] m, {} m long; the zones near a train must be shorter",
                        end - start
                    ),
                };
                format!(
                    "input {} = {value:e} is outside its valid range {range}",
                    names.input(*input)
                )
            }
            Self::InvalidFeature {
                origin,
                field,
                value,
                valid,
            } => format!("{origin}: {field} = {value} is outside its valid range {valid}"),
            Self::InvalidFlat {
                field,
                value,
                valid,
            } => format!(
                "parameter {} = {value:e} is outside its valid range {valid}",
                field.name()
            ),
            Self::InvalidState(detail) => format!("the state does not fit the model: {detail}"),
            Self::Diverged { time, cause } => format!(
                "the solution diverged at t = {time} s: {}",
                describe_divergence(cause, names)
            ),
            Self::Unsupported { cause } => format!(
                "the static equilibrium under the initial wheel forces is unphysical: {}; \
                 {} or the wheel forces are far too large",
                describe_divergence(cause, names),
                unsupported_hint(names)
            ),
            Self::NotPositiveDefinite(detail) => format!(
                "the matrix is not positive definite ({detail}): {}",
                unsupported_hint(names)
            ),
            Self::Solver(detail) => format!("linear solver failure: {detail}"),
        }
    }
}

/// The parameters that hold the track up, for messages about a track that
/// is (nearly) unsupported.
fn unsupported_hint(names: &dyn Names) -> String {
    let track = |p| names.parameter(Param::Track(p));
    format!(
        "the track is nearly unsupported (see {}, {}, {}, {}, {}, {})",
        track(TrackParam::FastenerK),
        track(TrackParam::CaK),
        track(TrackParam::ContactK),
        track(TrackParam::MudPumpingStart),
        track(TrackParam::MudPumpingLength),
        track(TrackParam::MudPumpingResidual),
    )
}

fn describe_divergence(cause: &Divergence, names: &dyn Names) -> String {
    match cause {
        Divergence::DisplacementBeyondLimit { value, limit } => format!(
            "a displacement of {value:e} m exceeds {} = {limit} m",
            names.parameter(Param::Track(TrackParam::DisplacementLimit))
        ),
        Divergence::NoConvergence { iterations } => {
            format!("the wheel-rail forces did not converge in {iterations} iterations")
        }
        Divergence::ContactUnsettled { passes } => format!(
            "the open and closed springs of the base-subgrade contact ({} = true) still \
             changed after {passes} passes",
            names.parameter(Param::Track(TrackParam::ContactUnilateral))
        ),
    }
}

fn describe_valid(valid: &Valid, names: &dyn Names) -> String {
    let track = |p| names.parameter(Param::Track(p));
    let why = |bending: f64, residual: f64| {
        format!(
            "when the base's bending length on the support left by {} = {residual:e} \
             ({bending:.3e} m) exceeds one slab period, so that the base rests on the subgrade \
             at both ends",
            track(TrackParam::MudPumpingResidual)
        )
    };
    let unit = |u: &str| {
        if u.is_empty() {
            String::new()
        } else {
            format!(" {u}")
        }
    };
    match valid {
        Valid::Range(range, u) => format!("{}{}", range.describe(), unit(u)),
        Valid::BelowOther {
            other,
            bound,
            inclusive,
            unit: u,
        } => format!(
            "(0, {} = {bound}{}{}",
            names.parameter(*other),
            if *inclusive { ']' } else { ')' },
            unit(u)
        ),
        Valid::AboveOther {
            other,
            bound,
            unit: u,
        } => format!("({} = {bound}, inf){}", names.parameter(*other), unit(u)),
        Valid::AtMostShareOf {
            other,
            divisor,
            bound,
        } => {
            let share = if *divisor == 1.0 {
                String::new()
            } else {
                format!(" / {divisor}")
            };
            format!("[0, {}{share} = {bound}] m", names.parameter(*other))
        }
        Valid::HalfSlabLength(half) => {
            format!("(0, {} / 2 = {half}] m", track(TrackParam::SlabLength))
        }
        Valid::TwoSlabPeriods(min) => format!("[2 slab periods = {min}, 5000] m"),
        Valid::WithinTrack(length) => {
            format!("[0, {} = {length}] m", track(TrackParam::TrackLength))
        }
        Valid::ZoneWithinTrack(room) => format!(
            "[0, {} - {} = {room}] m",
            track(TrackParam::TrackLength),
            track(TrackParam::MudPumpingStart)
        ),
        Valid::ZoneStartClearOfEnds {
            margin,
            last,
            bending,
            residual,
        } => format!(
            "[one slab period = {margin}, {} - one slab period = {last}] m {}",
            track(TrackParam::TrackLength),
            why(*bending, *residual)
        ),
        Valid::ZoneLengthClearOfEnds {
            room,
            bending,
            residual,
        } => format!(
            "[0, {} - one slab period - {} = {room}] m {}",
            track(TrackParam::TrackLength),
            track(TrackParam::MudPumpingStart),
            why(*bending, *residual)
        ),
        Valid::MonitorOnSlab(length) => format!(
            "[0, {} = {length}] m and on a slab, not in a gap between slabs",
            track(TrackParam::TrackLength)
        ),
        Valid::MeshTooLarge { max, dofs } => format!(
            "values that keep the model under {max:e} degrees of freedom (this mesh: about {dofs:.2e}; \
             {}, {}, {}, {} and {} count too)",
            track(TrackParam::SoilTopHeight),
            track(TrackParam::SoilGrowth),
            track(TrackParam::SoilMaxHeight),
            track(TrackParam::PlateRows),
            track(TrackParam::TrackLength)
        ),
        Valid::FastenersFitOnSlab { spans, slab_length } => format!(
            "spacings such that round(slab period / spacing) - 1 = {spans} spans fit on {} = {slab_length} m",
            track(TrackParam::SlabLength)
        ),
        Valid::OnASlab => "a position on a slab, not in a gap between slabs".to_owned(),
        Valid::ZoneFitsWindow { longest, max } => format!(
            "[0, {longest}] m while {} is true: the window holds the zone whole with a \
             wheel's margins beside it, and no window is longer than {max} m",
            track(TrackParam::WindowEnabled)
        ),
        Valid::WholeTrackLength(max) => format!(
            "[10, {max}] m while {} is false (the whole track is computed); a longer line \
             needs {} = true",
            track(TrackParam::WindowEnabled),
            track(TrackParam::WindowEnabled)
        ),
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.describe(&RustNames))
    }
}

impl std::error::Error for ModelError {}
