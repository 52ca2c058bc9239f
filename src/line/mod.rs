//! A line computed on a window of track that follows the wheels.
//!
//! The line is described by track parameters whose `track.length` is the
//! line's length, with the mud-pumping zone and the monitoring section in
//! line coordinates. The model holds only a window of it: a track model
//! over a whole number of slab periods starting at a whole number of slab
//! periods, so that its slabs, fasteners and node columns fall where the
//! line's do, with the absorbing end boundaries of any track model at its
//! ends. Before each step the wheels' positions at the step's end are
//! checked against the window's margins; when the foremost loaded wheel
//! comes within the front margin of its end, the window moves forward by
//! whole slab periods, to where the rearmost loaded wheel is the rear
//! margin (rounded down to a slab period) from its start, and the state is
//! carried across (`transfer`), the track new to the window started
//! static (`static_start`). The cost of a step is that of the
//! window, whatever the line's length; windows over equal stretches of
//! features share their model, so a move over intact track costs only the
//! copy of the state.

mod static_start;
mod transfer;
mod window;

pub use crate::params::WindowSettings;
pub use window::Span;

use crate::error::{Input, InputValid, ModelError, Valid};
use crate::irregularity::Irregularity;
use crate::mesh::Mesh;
use crate::model::{
    check_wheels, ContactWheel, SectionResponse, TrackModel, TrackState, WheelLoad,
};
use crate::newmark::Kinematics;
use crate::param_keys::TrackParam;
use crate::params::features::refuse;
use crate::params::{MudPumping, TrackParams, MAX_TRACK_LENGTH};

/// The dynamic state of a line: its window and the window's state.
#[derive(Debug, Clone, PartialEq)]
pub struct LineState {
    /// Slab period the window starts at.
    pub window_start: usize,
    /// Slab periods the window spans (the line's end may cut the last);
    /// 0 for a track computed as a whole.
    pub window_periods: usize,
    /// The state of the window's model.
    pub track: TrackState,
}

/// A line computed on a window that follows the wheels.
pub struct LineTrack {
    line: TrackParams,
    /// The node columns of the line's fixed track, m.
    columns: Vec<f64>,
    settings: WindowSettings,
    /// Slab period the window starts at.
    start: usize,
    /// Slab periods the window spans: those of `settings.length`, or more
    /// where a mud-pumping zone near the wheels needs them.
    periods: usize,
    span: Span,
    model: TrackModel,
    irregularity: Irregularity,
    /// Window models built since the line was.
    builds: usize,
    /// Moves of the window since the line was built.
    moves: usize,
    /// Loaded wheels in window coordinates, kept to avoid allocating.
    local: Vec<WheelLoad>,
    /// Contact wheels: on the line (as loads for [`LineTrack::place`]),
    /// and in window coordinates.
    contact_loads: Vec<WheelLoad>,
    contact_local: Vec<ContactWheel>,
    /// Wheel positions in window coordinates, for the compliance.
    local_x: Vec<f64>,
    /// The state before the window's last move, while the step that moved
    /// it is the last one ([`LineTrack::undo_failed_step`]).
    before_move: Option<LineState>,
}

/// Slack on the window's length against [`MAX_TRACK_LENGTH`], m: a window
/// of whole slab periods that ends at the limit is built.
const WINDOW_ROUND_OFF: f64 = 1e-9;

/// Refuses a mud-pumping zone that no window the model builds can hold
/// whole with a loaded wheel's margins beside it (the scalar zone, else
/// the first such zone of the line file), at the start rather than when
/// the wheels reach it.
fn check_zones_fit_windows(line: &TrackParams) -> Result<(), ModelError> {
    let listed = (0..line.features.zones.len()).map(Some);
    for which in std::iter::once(None).chain(listed) {
        let zone = zone_of(line, which);
        if !zone.is_defect() {
            continue;
        }
        let window = window::longest_window_near(line, &line.window, &zone);
        if window.length <= MAX_TRACK_LENGTH + WINDOW_ROUND_OFF {
            continue;
        }
        // The window grows with the zone by whole slab periods: the
        // longest zone that fits, by bisection, to 1e-6 m.
        let (mut longest, mut over) = (0.0, zone.length);
        while over - longest > 1e-6 {
            let mid = 0.5 * (longest + over);
            if window_near_fits(line, which, mid) {
                longest = mid;
            } else {
                over = mid;
            }
        }
        let max = MAX_TRACK_LENGTH;
        return Err(match which {
            None => ModelError::track(
                TrackParam::MudPumpingLength,
                zone.length,
                Valid::ZoneFitsWindow { longest, max },
            ),
            Some(k) => refuse(
                &line.features.zones[k].origin,
                "length",
                zone.length,
                format!(
                    "[0, {longest:.6}] m: the window holds the zone whole with a wheel's \
                     margins beside it, and no window is longer than {max} m"
                ),
            ),
        });
    }
    Ok(())
}

/// The scalar mud-pumping zone of `line` (`None`), or its line file's
/// zone `k`.
fn zone_of(line: &TrackParams, which: Option<usize>) -> MudPumping {
    match which {
        None => line.mud_pumping,
        Some(k) => line.features.zones[k].item,
    }
}

/// Whether every window a single loaded wheel near the zone `which` of
/// `line`, made `length` m long, is given stays within
/// [`MAX_TRACK_LENGTH`]: the bisection's test, on a copy of the line.
fn window_near_fits(line: &TrackParams, which: Option<usize>, length: f64) -> bool {
    let mut line = line.clone();
    let zone = match which {
        None => &mut line.mud_pumping,
        Some(k) => &mut line.features.zones[k].item,
    };
    zone.length = length;
    let zone = *zone;
    window::longest_window_near(&line, &line.window, &zone).length
        <= MAX_TRACK_LENGTH + WINDOW_ROUND_OFF
}

impl LineTrack {
    /// Validates the line's parameters ([`TrackParams::validate_as_line`])
    /// and builds the window of `line.window` at the line's start.
    pub fn new(line: TrackParams) -> Result<Self, ModelError> {
        line.validate_as_line()?;
        check_zones_fit_windows(&line)?;
        let settings = line.window;
        let columns = Mesh::columns(&line)?;
        let periods = window::least_periods(&line, &settings).min(window::line_periods(&line));
        let span = window::span_at(&line, 0, periods);
        let model = TrackModel::on_columns(
            window::window_params(&line, &span),
            window::columns(&columns, &span),
        )?;
        let irregularity = Irregularity::of(&line);
        Ok(LineTrack {
            line,
            columns,
            settings,
            start: 0,
            periods,
            span,
            model,
            irregularity,
            builds: 1,
            moves: 0,
            local: Vec::new(),
            contact_loads: Vec::new(),
            contact_local: Vec::new(),
            local_x: Vec::new(),
            before_move: None,
        })
    }

    /// The line's parameters.
    pub fn line(&self) -> &TrackParams {
        &self.line
    }

    /// The window on the line now.
    pub fn span(&self) -> Span {
        self.span
    }

    /// The model of the window now.
    pub fn model(&self) -> &TrackModel {
        &self.model
    }

    /// Window models built since the line was (the first included).
    pub fn builds(&self) -> usize {
        self.builds
    }

    /// Moves of the window since the line was built.
    pub fn moves(&self) -> usize {
        self.moves
    }

    /// Simulation time, s.
    pub fn time(&self) -> f64 {
        self.model.time()
    }

    /// Checks `wheels` (line positions) against the line and moves the
    /// window, if needed, so that the loaded ones keep their margins, a
    /// monitoring section near them keeps its own, and every mud-pumping
    /// zone near them is modelled (`window::reach`); on error nothing
    /// changes.
    pub fn place(&mut self, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        check_wheels(wheels, self.line.track_length)?;
        let (lo, hi) = wheels
            .iter()
            .filter(|w| w.force != 0.0)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), w| {
                (lo.min(w.x), hi.max(w.x))
            });
        if lo > hi {
            return Ok(());
        }
        let s = &self.settings;
        let reach = window::reach(&self.line, s, lo, hi);
        let fits = |span: &Span| {
            window::covers(&self.line, span, reach)
                && window::models_zones_near(&self.line, span, reach.0, reach.1)
        };
        if fits(&self.span) {
            return Ok(());
        }
        let (start, periods) = window::window_for(&self.line, s, lo, hi);
        let span = window::span_at(&self.line, start, periods);
        let i = wheels
            .iter()
            .position(|w| w.force != 0.0 && w.x == hi)
            .unwrap_or(0);
        if span.length > MAX_TRACK_LENGTH + WINDOW_ROUND_OFF {
            return Err(ModelError::input(
                Input::WheelPosition(i),
                hi,
                InputValid::WindowAtMost {
                    start: span.start,
                    end: span.end(),
                    max: MAX_TRACK_LENGTH,
                },
            ));
        }
        if !fits(&span) {
            return Err(ModelError::input(
                Input::WheelPosition(i),
                hi,
                InputValid::WithinWindow {
                    start: span.start,
                    end: span.end(),
                    rear_margin: s.rear_margin,
                    front_margin: s.front_margin,
                },
            ));
        }
        self.move_to(start, periods, span)
    }

    /// The model of the window `span` with parameters `params`, ready for
    /// the step size in use; `None` when the model now is that model.
    fn window_model(
        &self,
        params: TrackParams,
        span: &Span,
    ) -> Result<Option<TrackModel>, ModelError> {
        let columns = window::columns(&self.columns, span);
        if params == *self.model.params() && window::same_columns(&columns, &self.model.mesh().x) {
            return Ok(None);
        }
        let mut model = TrackModel::on_columns(params, columns)?;
        model.prepare_step(self.model.step_size())?;
        Ok(Some(model))
    }

    /// Moves the window to start at slab period `start` and span `periods`
    /// of them, carrying the state; on error the window and its state are
    /// as they were.
    fn move_to(&mut self, start: usize, periods: usize, span: Span) -> Result<(), ModelError> {
        let params = window::window_params(&self.line, &span);
        let old = self.model.state();
        let from = Kinematics {
            u: old.displacement,
            v: old.velocity,
            a: old.acceleration,
        };
        let shift = span.start - self.span.start;
        let built = self.window_model(params, &span)?;
        let target = built.as_ref().unwrap_or(&self.model);
        let carried = transfer::carry(self.model.mesh(), &from, target.mesh(), shift);
        let mut state = TrackState {
            time: old.time,
            displacement: carried.state.u,
            velocity: carried.state.v,
            acceleration: carried.state.a,
        };
        static_start::settle_resting(target.system(), &mut state.displacement, &carried.resting)?;
        match built {
            Some(mut model) => {
                model.restore(&state)?;
                self.model = model;
                self.builds += 1;
            }
            None => self.model.restore(&state)?,
        }
        self.before_move = Some(LineState {
            window_start: self.start,
            window_periods: self.periods,
            track: TrackState {
                time: old.time,
                displacement: from.u,
                velocity: from.v,
                acceleration: from.a,
            },
        });
        self.start = start;
        self.periods = periods;
        self.span = span;
        self.moves += 1;
        Ok(())
    }

    /// Moves the window for `wheels` (line positions), then runs `act` on
    /// the window's model with the loaded ones in window coordinates.
    fn with_wheels(
        &mut self,
        wheels: &[WheelLoad],
        act: impl FnOnce(&mut TrackModel, &[WheelLoad]) -> Result<(), ModelError>,
    ) -> Result<(), ModelError> {
        self.place(wheels)?;
        let start = self.span.start;
        self.local.clear();
        self.local
            .extend(wheels.iter().filter(|w| w.force != 0.0).map(|w| WheelLoad {
                x: w.x - start,
                force: w.force,
            }));
        act(&mut self.model, &self.local)
    }

    /// Static equilibrium under `wheels` (line positions), with the window
    /// placed for them.
    pub fn equilibrate(&mut self, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        self.with_wheels(wheels, |model, local| model.equilibrate(local))
    }

    /// Advances one step of `dt` s under `wheels` (line positions, loads
    /// at the step's end), moving the window first if they need it.
    pub fn step(&mut self, dt: f64, wheels: &[WheelLoad]) -> Result<(), ModelError> {
        self.before_move = None;
        self.with_wheels(wheels, |model, local| model.step(dt, local))
    }

    /// Moves the window for contact `wheels` (line positions; every wheel
    /// on the line may touch the rail, so each keeps the margins), then
    /// runs `act` on the window's model with all of them in window
    /// coordinates (a wheel off the line is off the window too).
    fn with_contact_wheels(
        &mut self,
        wheels: &[ContactWheel],
        act: impl FnOnce(&mut TrackModel, &[ContactWheel]) -> Result<(), ModelError>,
    ) -> Result<(), ModelError> {
        let length = self.line.track_length;
        let mut loads = std::mem::take(&mut self.contact_loads);
        loads.clear();
        loads.extend(wheels.iter().map(|w| WheelLoad {
            x: w.x,
            force: if (0.0..=length).contains(&w.x) {
                1.0
            } else {
                0.0
            },
        }));
        let placed = self.place(&loads);
        self.contact_loads = loads;
        placed?;
        let start = self.span.start;
        let mut local = std::mem::take(&mut self.contact_local);
        local.clear();
        // The window's model has no irregularity of its own (it would be a
        // profile of the window, not of the line): the line's profile under
        // each wheel is taken off the wheel instead, which leaves the
        // compression z_wheel - eta - z_rail the same.
        local.extend(wheels.iter().map(|w| ContactWheel {
            x: w.x - start,
            wheel_z: w.wheel_z - self.irregularity(w.x),
        }));
        let result = act(&mut self.model, &local);
        self.contact_local = local;
        result
    }

    /// [`TrackModel::step_with_contact`] on the line: wheels at line
    /// positions, the window moved first if they need it.
    pub fn step_with_contact(
        &mut self,
        dt: f64,
        wheels: &[ContactWheel],
        hertz: f64,
        forces: &mut [f64],
    ) -> Result<(), ModelError> {
        self.before_move = None;
        self.with_contact_wheels(wheels, |model, local| {
            model.step_with_contact(dt, local, hertz, forces)
        })
    }

    /// After [`Self::step`] or [`Self::step_with_contact`] failed, puts
    /// the line back as it was before it: the window's model leaves its
    /// state as it was on error, so only a move of the window the step made
    /// is undone.
    pub fn undo_failed_step(&mut self) -> Result<(), ModelError> {
        match self.before_move.take() {
            Some(state) => self.restore(&state),
            None => Ok(()),
        }
    }

    /// [`TrackModel::equilibrate_with_contact`] on the line, with the
    /// window placed for the wheels.
    pub fn equilibrate_with_contact(
        &mut self,
        wheels: &[ContactWheel],
        hertz: f64,
        forces: &mut [f64],
    ) -> Result<(), ModelError> {
        self.with_contact_wheels(wheels, |model, local| {
            model.equilibrate_with_contact(local, hertz, forces)
        })
    }

    /// [`TrackModel::compliance`] of the window now, for wheels at line
    /// positions `x` m (0 for a wheel outside the window, which carries no
    /// force). A window that moves before the step changes it only through
    /// its ends, which the margins keep away from the wheels.
    pub fn compliance(
        &mut self,
        x: &[f64],
        dt: f64,
        substeps: usize,
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let start = self.span.start;
        let mut local = std::mem::take(&mut self.local_x);
        local.clear();
        local.extend(x.iter().map(|&x| x - start));
        let result = self.model.compliance(&local, dt, substeps, out);
        self.local_x = local;
        result
    }

    /// Rail displacement at line position `x` m, m (0 outside the window).
    pub fn rail_displacement(&self, x: f64) -> f64 {
        if !self.span.holds(x) {
            return 0.0;
        }
        self.model.rail_displacement(x - self.span.start)
    }

    /// Rail velocity at line position `x` m, m/s (0 outside the window).
    pub fn rail_velocity(&self, x: f64) -> f64 {
        if !self.span.holds(x) {
            return 0.0;
        }
        self.model.rail_velocity(x - self.span.start)
    }

    /// Vertical irregularity at line position `x` m, m: the random
    /// profile (when enabled) and the weld dips of the line file.
    pub fn irregularity(&self, x: f64) -> f64 {
        self.irregularity.at(x) + self.line.features.rail_top_at(x)
    }

    /// Responses at the line's monitoring section; all 0 while the window
    /// does not hold it.
    pub fn section(&self) -> SectionResponse {
        if !self.span.holds(self.line.monitor_x) {
            return SectionResponse::default();
        }
        self.model.section()
    }

    /// Responses at the `k`-th (0-based) monitoring section of the line
    /// file: all 0 while the window does not hold it, `None` when there is
    /// no such section.
    pub fn monitor_section(&self, k: usize) -> Option<SectionResponse> {
        let monitors = &self.line.features.monitors;
        let x = monitors.get(k)?.item;
        if !self.span.holds(x) {
            return Some(SectionResponse::default());
        }
        // The window holds the line's sections in its span, in order.
        let in_window = monitors[..k]
            .iter()
            .filter(|m| self.span.holds(m.item))
            .count();
        self.model.monitor_section(in_window)
    }

    /// Restores a state taken from a line with the same parameters and
    /// window settings, rebuilding the window it was taken on.
    pub fn restore(&mut self, state: &LineState) -> Result<(), ModelError> {
        if state.window_start > window::last_start(&self.line) {
            return Err(ModelError::InvalidState(format!(
                "window start {} is beyond the line's last one, {}",
                state.window_start,
                window::last_start(&self.line)
            )));
        }
        let least = window::least_periods(&self.line, &self.settings);
        let most = window::line_periods(&self.line) - state.window_start;
        if !(least.min(most)..=most).contains(&state.window_periods) {
            return Err(ModelError::InvalidState(format!(
                "a window of {} slab periods from slab period {}: this line's windows span {} to {most} there",
                state.window_periods,
                state.window_start,
                least.min(most)
            )));
        }
        if (state.window_start, state.window_periods) == (self.start, self.periods) {
            self.model.restore(&state.track)?;
            return Ok(());
        }
        let span = window::span_at(&self.line, state.window_start, state.window_periods);
        let params = window::window_params(&self.line, &span);
        match self.window_model(params, &span)? {
            None => self.model.restore(&state.track)?,
            Some(mut model) => {
                model.restore(&state.track)?;
                self.model = model;
                self.builds += 1;
            }
        }
        self.start = state.window_start;
        self.periods = state.window_periods;
        self.span = span;
        Ok(())
    }

    /// A copy of the dynamic state.
    pub fn state(&self) -> LineState {
        LineState {
            window_start: self.start,
            window_periods: self.periods,
            track: self.model.state(),
        }
    }
}
