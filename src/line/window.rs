//! Where the window lies on the line, and the track parameters of a window.

use crate::params::{MudPumping, TrackParams, WindowSettings};

/// A window: its start on the line (a whole number of slab periods) and
/// its length, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Span {
    /// Start on the line, m.
    pub start: f64,
    /// Length, m.
    pub length: f64,
}

impl Span {
    /// End on the line, m.
    pub fn end(&self) -> f64 {
        self.start + self.length
    }

    /// Whether line position `x` m lies in the window.
    pub fn holds(&self, x: f64) -> bool {
        x >= self.start && x <= self.end()
    }
}

/// The slab periods of `settings.length`, the window's least length.
pub fn least_periods(line: &TrackParams, settings: &WindowSettings) -> usize {
    (settings.length / line.slab_period() + 1e-9).floor() as usize
}

/// The window of `periods` slab periods on `line` that starts at slab
/// period `k`, cut by the line's end.
pub fn span_at(line: &TrackParams, k: usize, periods: usize) -> Span {
    let period = line.slab_period();
    let start = k as f64 * period;
    Span {
        start,
        length: (periods as f64 * period).min(line.track_length - start),
    }
}

/// The stretch of line, m, a window must model for loaded wheels in
/// [`lo`, `hi`] m: the wheels with their margins, and every monitoring
/// section near them ([`sections_near`]) with its section margin either
/// side. A window that moves while the wheels pass a section so keeps
/// its ends, and the transients a move starts there, that far from it.
pub fn reach(line: &TrackParams, settings: &WindowSettings, lo: f64, hi: f64) -> (f64, f64) {
    let margin = settings.section_margin;
    sections_near(line, settings, lo, hi)
        .fold(wheels_reach(settings, lo, hi), |(rear, front), x| {
            (rear.min(x - margin), front.max(x + margin))
        })
}

/// The wheels in [`lo`, `hi`] m with their margins, m.
fn wheels_reach(settings: &WindowSettings, lo: f64, hi: f64) -> (f64, f64) {
    (lo - settings.rear_margin, hi + settings.front_margin)
}

/// The monitoring sections, m (the scalar one and a line file's), from
/// the start of the window of `window.length` that the wheels in [`lo`,
/// `hi`] m would get on intact track to the front margin past its end. A
/// section so comes near a front margin before that window's end reaches
/// it, and the window then holds it with its section margin until the
/// wheels' own window starts past it: it enters the window a section
/// margin from the front end, with the end it replaces about a front
/// margin before it, and leaves it behind the start. A section margin of
/// 0 m holds none: the window's ends then follow the wheels alone.
fn sections_near<'a>(
    line: &'a TrackParams,
    settings: &WindowSettings,
    lo: f64,
    hi: f64,
) -> impl Iterator<Item = f64> + 'a {
    let start = clamp_start(line, wheels_reach(settings, lo, hi).0);
    let own = span_at(line, start, least_periods(line, settings));
    let front_margin = settings.front_margin;
    let held = settings.section_margin > 0.0;
    std::iter::once(line.monitor_x)
        .chain(line.features.monitors.iter().map(|m| m.item))
        .filter(move |&x| held && x >= own.start && x <= own.end() + front_margin)
}

/// The window for loaded wheels in [`lo`, `hi`] m, as (start, slab
/// periods): it starts at [`start_for`] and spans `settings.length`, or
/// more where that window would not end a section margin past a
/// monitoring section in the [`reach`], or would not model a mud-pumping zone
/// within the reach whole, or where taking in a zone or a section behind
/// the wheels pulled its start back so far that the foremost wheel loses
/// its front margin. It then ends a slab period past such zones, and the
/// wheels keep at least the margins they would keep on intact track. So
/// a zone near the wheels is modelled whole whatever its length; a train
/// longer than the window less its margins still does not fit.
pub fn window_for(
    line: &TrackParams,
    settings: &WindowSettings,
    lo: f64,
    hi: f64,
) -> (usize, usize) {
    let period = line.slab_period();
    let least = least_periods(line, settings);
    let reach = reach(line, settings, lo, hi);
    let start = start_for(line, lo, reach.0);
    let on_period = |x: f64| (x / period - 1e-9).ceil() * period;
    let (wheels_rear, wheels_front) = wheels_reach(settings, lo, hi);
    let for_wheels = (clamp_start(line, wheels_rear) + least) as f64 * period;
    let end = line
        .defect_zones()
        .filter(|z| z.end() >= reach.0 && z.start <= reach.1)
        .map(|z| z.end() + period)
        .chain((reach.1 > wheels_front).then(|| on_period(reach.1)))
        .fold(for_wheels.min(on_period(wheels_front)), f64::max);
    let periods = ((end - start as f64 * period) / period - 1e-9).ceil() as usize;
    (start, periods.max(least).min(line_periods(line) - start))
}

/// The longest window a single loaded wheel near `zone` is given: the
/// wheel placed every quarter slab period from the front margin before
/// the zone to the rear margin past it, where [`window_for`] takes the
/// zone in (with any zone it chains to).
pub fn longest_window_near(
    line: &TrackParams,
    settings: &WindowSettings,
    zone: &MudPumping,
) -> Span {
    let step = 0.25 * line.slab_period();
    let first = (zone.start - settings.front_margin - step).max(0.0);
    let last = (zone.end() + settings.rear_margin + step).min(line.track_length);
    let places = ((last - first) / step).ceil() as usize;
    (0..=places)
        .map(|k| (first + k as f64 * step).min(last))
        .map(|x| {
            let (start, periods) = window_for(line, settings, x, x);
            span_at(line, start, periods)
        })
        .fold(span_at(line, 0, 0), |longest, this| {
            if this.length > longest.length {
                this
            } else {
                longest
            }
        })
}

/// Slab periods of the line, the last one cut by its end.
pub fn line_periods(line: &TrackParams) -> usize {
    (line.track_length / line.slab_period() - 1e-9).ceil() as usize
}

/// The last slab period a window may start at: the one that leaves at
/// least two slab periods of line (the shortest track the model builds).
pub fn last_start(line: &TrackParams) -> usize {
    let periods = line.track_length / line.slab_period();
    ((periods - 2.0).floor().max(0.0)) as usize
}

/// The slab period the window starts at for loaded wheels from `lo` m
/// and a reach from `rear` m ([`reach`]): the rearmost one at or before
/// `rear`, and every mud-pumping zone across it at least a slab period
/// from it (so that the window models it whole).
fn start_for(line: &TrackParams, lo: f64, mut rear: f64) -> usize {
    let period = line.slab_period();
    // Moving the start back to take in one zone can reach the next one
    // behind it; the zones are finite, so this ends.
    while let Some(zone) = line
        .defect_zones()
        .filter(|z| z.end() >= rear && z.start <= lo && z.start - period < rear)
        .min_by(|a, b| a.start.total_cmp(&b.start))
    {
        rear = zone.start - period;
    }
    clamp_start(line, rear)
}

/// The slab period a window starts at to start at or before `rear` m,
/// within the line.
fn clamp_start(line: &TrackParams, rear: f64) -> usize {
    let k = (rear / line.slab_period()).floor();
    (k.max(0.0) as usize).min(last_start(line))
}

/// The node columns of the window `span`, m in window coordinates: the
/// line's `columns` inside it, and its ends. So a window meshes its
/// stretch exactly as the line's fixed track does: the mesh generator's
/// refinement decisions, made once in line coordinates, do not depend on
/// the last bits of a window's shifted coordinates.
pub fn columns(line_columns: &[f64], span: &Span) -> Vec<f64> {
    const SAME: f64 = 1e-9;
    let first = line_columns.partition_point(|&x| x <= span.start + SAME);
    let last = line_columns.partition_point(|&x| x < span.end() - SAME);
    let inside = line_columns[first..last.max(first)]
        .iter()
        .map(|x| x - span.start);
    std::iter::once(0.0)
        .chain(inside)
        .chain(std::iter::once(span.length))
        .collect()
}

/// Whether two lists of node columns are the same, m.
pub fn same_columns(a: &[f64], b: &[f64]) -> bool {
    a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() <= 1e-9)
}

/// Whether the window ends where the line does.
fn at_line_end(line: &TrackParams, span: &Span) -> bool {
    span.end() >= line.track_length - 1e-9
}

/// How far, m, a wheel's or a section's margin may fall short of a
/// window end and still count as kept: [`window_for`] rounds the ends to
/// slab periods, which can leave them a few ulp short of the margin they
/// were rounded from (287.52 + 30 m on periods of 5.04 m).
const SLACK: f64 = 1e-6;

/// Whether the window holds the stretch [`rear`, `front`] m of the line,
/// to [`SLACK`] (a stretch cut by the line's end is held by the line's
/// end): for a [`reach`], whether the loaded wheels keep their margins
/// and the sections near them theirs.
pub fn covers(line: &TrackParams, span: &Span, (rear, front): (f64, f64)) -> bool {
    let rear_ok = span.start == 0.0 || span.start <= rear + SLACK;
    let front_ok = at_line_end(line, span) || span.end() >= front - SLACK;
    rear_ok && front_ok
}

/// Whether `zone` lies in the window with a slab period of intact track
/// to spare at each window end (at a line end, the line's own end rules
/// apply).
fn zone_inside(line: &TrackParams, span: &Span, zone: &MudPumping) -> bool {
    let period = line.slab_period();
    let rear = if span.start == 0.0 { 0.0 } else { period };
    let front = if at_line_end(line, span) { 0.0 } else { period };
    zone.start >= span.start + rear && zone.end() <= span.end() - front
}

/// `zone`, which lies inside the window `span` ([`zone_inside`]), in the
/// window's coordinates. Its start shifted by the window's comes out a few
/// ulp short of the slab period it must keep from a window end when it
/// lies exactly on that bound (252 - 49 x 5.04 = 5.039999999999992 m),
/// which the window's model would refuse: the start is kept within the
/// bounds the line-coordinate test passed, a change of round-off only.
fn placed(line: &TrackParams, span: &Span, zone: &MudPumping) -> MudPumping {
    let period = line.slab_period();
    let rear = if span.start == 0.0 { 0.0 } else { period };
    let front = if at_line_end(line, span) { 0.0 } else { period };
    let shifted = zone.start - span.start;
    let start = shifted.min(span.length - front - zone.length).max(rear);
    debug_assert!(
        (start - shifted).abs() < 1e-9,
        "{shifted} m moved to {start} m"
    );
    MudPumping { start, ..*zone }
}

/// Whether the window models every mud-pumping zone that overlaps [`lo`,
/// `hi`] m of the line. A zone cut by a window end is left out, as intact
/// track: the window is placed so that this happens only far from the
/// wheels (see [`start_for`]).
pub fn models_zones_near(line: &TrackParams, span: &Span, lo: f64, hi: f64) -> bool {
    line.defect_zones()
        .filter(|z| z.end() >= lo && z.start <= hi)
        .all(|z| zone_inside(line, span, z))
}

/// The track parameters of the window `span` of `line`: the line's, in
/// window coordinates, with the zones the window holds whole, the other
/// features cut to it, and the
/// line's monitoring section when the window holds it. A window without
/// the section reads its (unused) monitor at the centre of its last slab,
/// ahead of the wheels: so windows over the same stretch of features have
/// equal parameters and share one model.
pub fn window_params(line: &TrackParams, span: &Span) -> TrackParams {
    let mut p = line.clone();
    p.track_length = span.length;
    p.irregularity_enabled = false;
    p.window_enabled = false;
    // The rail goes on past a window's ends; the line's own ends pin it.
    p.rail_ends_pinned = [span.start == 0.0, at_line_end(line, span)];
    let in_window = |z: &MudPumping| zone_inside(line, span, z).then(|| placed(line, span, z));
    p.features = line.features.window(span.start, span.length, in_window);
    p.mud_pumping = if line.mud_pumping.is_defect() && zone_inside(line, span, &line.mud_pumping) {
        placed(line, span, &line.mud_pumping)
    } else {
        MudPumping {
            start: 0.0,
            length: 0.0,
            residual: 1.0,
            ..line.mud_pumping
        }
    };
    p.monitor_x = if span.holds(line.monitor_x) {
        line.monitor_x - span.start
    } else {
        let period = line.slab_period();
        let slabs = (span.length / period + 1e-9).floor();
        (slabs - 0.5) * period
    };
    p
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::params::MudPumping;

    /// A car past a monitoring section, on a window that starts the
    /// section margin behind it: the window's end, the wheels' front
    /// margin rounded to a slab period, came out 4e-14 m short of that
    /// margin (287.52 + 30 m on slab boundaries of 5.04 m), and the
    /// wheels were refused in the middle of the rolled study's run (a
    /// 504 m line, the section at 254.52 m, 200 km/h).
    #[test]
    fn a_window_grown_for_a_section_keeps_the_wheels_margins_to_round_off() {
        let line = TrackParams {
            track_length: 504.0,
            window_enabled: true,
            monitor_x: 254.52,
            ..TrackParams::default()
        };
        let settings = line.window;
        let hi = 287.52000000000004;
        let lo = hi - 20.0;
        let (start, periods) = window_for(&line, &settings, lo, hi);
        let span = span_at(&line, start, periods);
        assert!(span.start <= 254.52 - 60.0, "{span:?}");
        assert!(
            covers(&line, &span, wheels_reach(&settings, lo, hi)),
            "{span:?}"
        );
        assert!(
            covers(&line, &span, reach(&line, &settings, lo, hi)),
            "{span:?}"
        );
    }

    /// A zone that starts on a slab boundary one period into a window: its
    /// start shifted into the window came out a few ulp short of the
    /// period, and the window's model refused it in the middle of a run
    /// (a 5.04 m zone centred at 254.52 m of a 504 m line, the car at
    /// 200 km/h). The window's parameters must be valid, with the zone
    /// where the line has it, for the scalar zone and a line file's.
    #[test]
    fn a_zone_one_slab_period_into_a_window_is_inside_it() {
        let zone = MudPumping {
            start: 252.0,
            length: 5.04,
            ..TrackParams::default().mud_pumping
        };
        let scalar = TrackParams {
            track_length: 504.0,
            window_enabled: true,
            monitor_x: 254.52,
            mud_pumping: zone,
            ..TrackParams::default()
        };
        let filed = TrackParams {
            mud_pumping: MudPumping {
                length: 0.0,
                ..zone
            },
            features: crate::line_file::parse(
                "line-file 1\nmud_pumping start=252 length=5.04 residual=0\n",
                "test.line",
            )
            .expect("a valid line file"),
            ..scalar.clone()
        };
        for line in [scalar, filed] {
            let span = span_at(&line, 49, least_periods(&line, &line.window));
            assert!(zone_inside(&line, &span, &zone), "the zone is inside");
            let p = window_params(&line, &span);
            p.validate().expect("valid window parameters");
            let starts: Vec<f64> = (p.features.zones.iter().map(|z| z.item.start))
                .chain(p.mud_pumping.is_defect().then_some(p.mud_pumping.start))
                .collect();
            assert_eq!(starts.len(), 1, "one zone: {starts:?}");
            assert!((starts[0] - 5.04).abs() < 1e-12, "{starts:?}");
        }
    }
}
