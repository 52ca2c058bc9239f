//! Features placed along a track or line besides the scalar mud-pumping
//! zone: more mud-pumping zones, changes of the subgrade's support (a
//! factor on the subgrade moduli, with linear ramps, for transition zones)
//! stretches of lost CA mortar (hanging slabs), monitoring sections, and
//! the rail top's weld dips and measured profile. They come from a line
//! file (`crate::line_file`) or from code; each remembers where it was
//! given, so that a refusal names the file and line.

use crate::elements::interface::Zone;
use crate::error::ModelError;
use crate::params::{MudPumping, TrackParams};
use crate::range::Range;

/// Where a feature was given: a line of a line file, or an entry of a list
/// built in code (`file` empty).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct Origin {
    /// The line file's path as given; empty for features built in code.
    pub file: String,
    /// 1-based line in the file (entry in the list for code).
    pub line: usize,
}

impl std::fmt::Display for Origin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        if self.file.is_empty() {
            write!(f, "feature {}", self.line)
        } else {
            write!(f, "{}, line {}", self.file, self.line)
        }
    }
}

/// A value with where it was given.
#[derive(Debug, Clone, PartialEq)]
pub struct Located<T> {
    /// The value.
    pub item: T,
    /// Where it was given.
    pub origin: Origin,
}

/// A knot of the subgrade support profile: at `x` m from the track start,
/// the subgrade moduli are multiplied by `factor`; between knots the factor
/// varies linearly, and outside the first and last knot it is 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Knot {
    /// Position, m.
    pub x: f64,
    /// Factor on the subgrade's Young's moduli, -.
    pub factor: f64,
}

/// A lost stretch of CA mortar under the slabs: its normal support is
/// `residual` of the mortar's there. The tangential springs stay: they
/// stand for the CRTS I slab's convex stoppers, which hold a hanging slab
/// in place along the track.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaLoss {
    /// Start, m from the track start.
    pub start: f64,
    /// Length, m.
    pub length: f64,
    /// Normal support left, as a fraction of the mortar's, -.
    pub residual: f64,
}

impl CaLoss {
    /// End, m.
    pub fn end(&self) -> f64 {
        self.start + self.length
    }
}

/// A weld dip of the rail top: a cosine dip of `depth` m over `length` m
/// centred at `x` m, 0.5 depth (1 - cos(2 pi s / length)) at s m from its
/// start, added to the vertical irregularity the wheels see.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailDip {
    /// Centre, m from the track start.
    pub x: f64,
    /// Length, m.
    pub length: f64,
    /// Depth at the centre, downward positive, m.
    pub depth: f64,
}

impl RailDip {
    /// The dip's depth at `x` m, downward positive, m.
    pub fn at(&self, x: f64) -> f64 {
        let s = x - (self.x - 0.5 * self.length);
        if (0.0..=self.length).contains(&s) {
            0.5 * self.depth * (1.0 - (std::f64::consts::TAU * s / self.length).cos())
        } else {
            0.0
        }
    }
}

/// Length range of a weld dip, m: from about a tenth of a fastener span to
/// about four slab periods.
pub const DIP_LENGTH: Range = Range::closed(0.06, 20.0);
/// Depth range of a weld dip, m: up to 10 mm.
pub const DIP_DEPTH: Range = Range::closed(0.0, 0.01);

/// A point of a measured vertical profile of the rail top: `z` m at `x`
/// m, downward positive as `wheel[i].eta`. Between points the profile is
/// linear; before the first and after the last it keeps their values, so
/// that it has no step at its ends.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ProfilePoint {
    /// Position, m from the track start.
    pub x: f64,
    /// Irregularity, downward positive, m.
    pub z: f64,
}

/// Range of a measured profile's values, m: the irregularity of the
/// poorest FRA class stays within about 0.1 m over 300 m wavelengths.
pub const PROFILE_Z: Range = Range::closed(-0.1, 0.1);

/// The features of a track or line beyond its scalar parameters.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Features {
    /// Mud-pumping zones besides the scalar one, by increasing start.
    pub zones: Vec<Located<MudPumping>>,
    /// The subgrade support profile's knots, by non-decreasing position.
    pub support: Vec<Located<Knot>>,
    /// Stretches of lost CA mortar, by increasing start.
    pub ca_losses: Vec<Located<CaLoss>>,
    /// Monitoring sections besides `monitor.x`, m, by increasing
    /// position.
    pub monitors: Vec<Located<f64>>,
    /// Weld dips of the rail top, in the file's order (they may overlap:
    /// their depths add).
    pub dips: Vec<Located<RailDip>>,
    /// The measured profile of the rail top, by increasing position.
    pub profile: Vec<Located<ProfilePoint>>,
}

impl Features {
    /// The rail top's irregularity from the line file at `x` m: the weld
    /// dips and the measured profile, downward positive, m.
    pub fn rail_top_at(&self, x: f64) -> f64 {
        self.dips.iter().map(|d| d.item.at(x)).sum::<f64>() + self.profile_at(x)
    }

    /// The measured profile at `x` m, m (0 without one).
    fn profile_at(&self, x: f64) -> f64 {
        let points = &self.profile;
        let (Some(first), Some(last)) = (points.first(), points.last()) else {
            return 0.0;
        };
        if x <= first.item.x {
            return first.item.z;
        }
        if x >= last.item.x {
            return last.item.z;
        }
        let i = points.partition_point(|p| p.item.x <= x);
        let (a, b) = (points[i - 1].item, points[i].item);
        a.z + (b.z - a.z) * (x - a.x) / (b.x - a.x)
    }

    /// The factor on the subgrade moduli at `x` m, -.
    pub fn subgrade_factor(&self, x: f64) -> f64 {
        let knots = &self.support;
        let i = knots.partition_point(|k| k.item.x < x);
        match knots.get(i) {
            None => 1.0,
            Some(k) if k.item.x == x => k.item.factor,
            Some(_) if i == 0 => 1.0,
            Some(b) => {
                let (a, b) = (knots[i - 1].item, b.item);
                a.factor + (b.factor - a.factor) * (x - a.x) / (b.x - a.x)
            }
        }
    }

    /// The CA mortar's zones of reduced normal support.
    pub fn ca_zones(&self) -> Vec<Zone> {
        self.ca_losses
            .iter()
            .map(|c| Zone {
                start: c.item.start,
                end: c.item.end(),
                residual: c.item.residual,
            })
            .collect()
    }

    /// The features over [`start`, `start + length`] m, in coordinates
    /// from `start`: the zones that `zone_in_window` keeps whole, as it
    /// places them in those coordinates, the monitoring sections in it,
    /// the CA losses clipped, and the support profile cut at both ends
    /// (where the factor's value becomes a knot), so that it is the same
    /// function there.
    pub fn window(
        &self,
        start: f64,
        length: f64,
        zone_in_window: impl Fn(&MudPumping) -> Option<MudPumping>,
    ) -> Self {
        let end = start + length;
        let zones = self
            .zones
            .iter()
            .filter_map(|z| {
                zone_in_window(&z.item).map(|item| Located {
                    item,
                    origin: z.origin.clone(),
                })
            })
            .collect();
        let ca_losses = self
            .ca_losses
            .iter()
            .filter(|c| c.item.end() > start && c.item.start < end)
            .map(|c| {
                // Clipped in window coordinates, so that the stretch ends
                // within the window's length to the last bit.
                let lo = (c.item.start - start).max(0.0);
                let hi = (c.item.end() - start).min(length);
                Located {
                    item: CaLoss {
                        start: lo,
                        length: hi - lo,
                        ..c.item
                    },
                    origin: c.origin.clone(),
                }
            })
            .collect();
        let mut support = Vec::new();
        let changes = |a: f64, b: f64| {
            self.support
                .iter()
                .any(|k| k.item.x > a && k.item.x < b && k.item.factor != 1.0)
        };
        let covered = self.support.first().is_some_and(|k| k.item.x < end)
            && self.support.last().is_some_and(|k| k.item.x > start);
        if covered && (changes(start, end) || self.subgrade_factor(start) != 1.0) {
            let cut = |local: f64, origin: &Origin| Located {
                item: Knot {
                    x: local,
                    factor: self.subgrade_factor(start + local),
                },
                origin: origin.clone(),
            };
            let origin = &self.support[0].origin;
            support.push(cut(0.0, origin));
            support.extend(
                self.support
                    .iter()
                    .filter(|k| k.item.x > start && k.item.x < end)
                    .map(|k| Located {
                        item: Knot {
                            x: (k.item.x - start).min(length),
                            ..k.item
                        },
                        origin: k.origin.clone(),
                    }),
            );
            support.push(cut(length, origin));
        }
        let monitors = self
            .monitors
            .iter()
            .filter(|m| m.item >= start && m.item <= end)
            .map(|m| Located {
                item: (m.item - start).min(length),
                origin: m.origin.clone(),
            })
            .collect();
        // The line, not its window, gives the profile the wheels see
        // (`LineTrack::irregularity`): a window's model has no dips nor
        // measured profile, as it has no random profile.
        Features {
            zones,
            support,
            ca_losses,
            monitors,
            dips: Vec::new(),
            profile: Vec::new(),
        }
    }
}

/// Smallest and largest factor on the subgrade moduli, -: from a soil
/// a thousand times softer to one a thousand times stiffer (a bridge
/// abutment), beyond which the model's mesh, graded for the default soil,
/// is no longer a model of it.
pub const SUPPORT_FACTOR: Range = Range::closed(1e-3, 1e3);

/// The refusal of `field` = `value` of the feature given at `origin`.
pub fn refuse(
    origin: &Origin,
    field: &'static str,
    value: impl ToString,
    valid: String,
) -> ModelError {
    ModelError::InvalidFeature {
        origin: origin.clone(),
        field,
        value: value.to_string(),
        valid,
    }
}

fn check(
    origin: &Origin,
    field: &'static str,
    value: f64,
    range: Range,
    unit: &str,
) -> Result<(), ModelError> {
    if range.contains(value) {
        Ok(())
    } else {
        Err(refuse(
            origin,
            field,
            value,
            format!("{} {unit}", range.describe()),
        ))
    }
}

/// Checks the features of `p` against its track: values in range, every
/// feature on the track, no two of a kind overlapping (nor a zone the
/// scalar one), the support profile's knots in order, and every weak zone
/// clear of the track's ends as the scalar one must be.
pub fn validate(p: &TrackParams) -> Result<(), ModelError> {
    let length = p.track_length;
    let on_track = Range::closed(0.0, length);
    let mut previous: Option<(f64, &Origin)> = None;
    for z in &p.features.zones {
        let (zone, origin) = (&z.item, &z.origin);
        check_stretch(origin, zone.start, zone.length, zone.residual, length)?;
        check(
            origin,
            "void_depth",
            zone.void_depth,
            Range::closed(0.0, 1.0),
            "m",
        )?;
        after_previous(origin, zone.start, previous)?;
        let scalar = &p.mud_pumping;
        if scalar.is_defect() && zone.start < scalar.end() && zone.end() > scalar.start {
            return Err(refuse(
                origin,
                "start",
                zone.start,
                format!(
                    "outside the zone of the scalar parameters, [{}, {}] m",
                    scalar.start,
                    scalar.end()
                ),
            ));
        }
        let margin = p.slab_period();
        let bending = p.bending_length_on(zone.residual);
        if zone.length > 0.0 && bending > margin {
            let room = Range::closed(margin, length - margin);
            let why = format!(
                "m: the base's bending length on residual {} is {bending:.3} m, over a slab \
                 period, so the zone must end a slab period clear of the track's ends",
                zone.residual
            );
            check(origin, "start", zone.start, room, &why)?;
            check(
                origin,
                "length",
                zone.length,
                Range::closed(0.0, length - margin - zone.start),
                &why,
            )?;
        }
        previous = Some((zone.end(), origin));
    }
    let mut previous: Option<(f64, &Origin)> = None;
    for c in &p.features.ca_losses {
        let (loss, origin) = (&c.item, &c.origin);
        check_stretch(origin, loss.start, loss.length, loss.residual, length)?;
        after_previous(origin, loss.start, previous)?;
        previous = Some((loss.end(), origin));
    }
    for d in &p.features.dips {
        let (dip, origin) = (&d.item, &d.origin);
        check(origin, "length", dip.length, DIP_LENGTH, "m")?;
        check(origin, "depth", dip.depth, DIP_DEPTH, "m")?;
        let half = 0.5 * dip.length;
        let centres = Range::closed(half, length - half);
        check(origin, "x", dip.x, centres, "m, the dip on the track")?;
    }
    let mut previous: Option<(f64, &Origin)> = None;
    for point in &p.features.profile {
        let (x, origin) = (point.item.x, &point.origin);
        check(origin, "x", x, on_track, "m")?;
        check(origin, "z", point.item.z, PROFILE_Z, "m, downward positive")?;
        if let Some((last, last_origin)) = previous.filter(|&(last, _)| x <= last) {
            return Err(refuse(
                origin,
                "x",
                x,
                format!("beyond {last} m, the profile point of {last_origin}: the points go by increasing x"),
            ));
        }
        previous = Some((x, origin));
    }
    let mut previous: Option<f64> = None;
    for m in &p.features.monitors {
        let x = m.item;
        check(&m.origin, "x", x, on_track, "m")?;
        if !p.on_slab(x) {
            return Err(refuse(
                &m.origin,
                "x",
                x,
                "on a slab, not in a gap between slabs".to_owned(),
            ));
        }
        if previous.is_some_and(|last| x <= last) {
            return Err(refuse(
                &m.origin,
                "x",
                x,
                format!(
                    "({}, {length}] m: monitors come in order along the track",
                    previous.unwrap_or(0.0)
                ),
            ));
        }
        previous = Some(x);
    }
    let mut previous: Option<(f64, &Origin)> = None;
    for k in &p.features.support {
        let (knot, origin) = (&k.item, &k.origin);
        check(origin, "start", knot.x, on_track, "m")?;
        check(origin, "factor", knot.factor, SUPPORT_FACTOR, "-")?;
        if let Some((last, _)) = previous {
            if knot.x < last {
                return Err(refuse(
                    origin,
                    "start",
                    knot.x,
                    format!("[{last}, {length}] m: the support profile runs along the track"),
                ));
            }
        }
        previous = Some((knot.x, origin));
    }
    Ok(())
}

/// A stretch of reduced support on a track `track_length` m long: start
/// and length on it, residual a fraction.
fn check_stretch(
    origin: &Origin,
    start: f64,
    length: f64,
    residual: f64,
    track_length: f64,
) -> Result<(), ModelError> {
    check(
        origin,
        "start",
        start,
        Range::closed(0.0, track_length),
        "m",
    )?;
    check(
        origin,
        "length",
        length,
        Range::closed(0.0, track_length - start),
        "m",
    )?;
    check(origin, "residual", residual, Range::FRACTION, "-")
}

/// A feature of a kind starts where the previous one has ended.
fn after_previous(
    origin: &Origin,
    start: f64,
    previous: Option<(f64, &Origin)>,
) -> Result<(), ModelError> {
    match previous {
        Some((end, before)) if start < end => Err(refuse(
            origin,
            "start",
            start,
            format!("[{end}, inf) m: features of a kind come in order along the track and do not overlap; the one before ({before}) ends at {end} m"),
        )),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn knot(x: f64, factor: f64) -> Located<Knot> {
        Located {
            item: Knot { x, factor },
            origin: Origin::default(),
        }
    }

    fn ramped() -> Features {
        Features {
            support: vec![
                knot(10.0, 1.0),
                knot(20.0, 3.0),
                knot(40.0, 3.0),
                knot(50.0, 1.0),
            ],
            ..Features::default()
        }
    }

    #[test]
    fn the_support_factor_is_one_outside_and_linear_on_the_ramps() {
        let f = ramped();
        for (x, want) in [
            (0.0, 1.0),
            (15.0, 2.0),
            (30.0, 3.0),
            (47.5, 1.5),
            (60.0, 1.0),
        ] {
            assert!((f.subgrade_factor(x) - want).abs() < 1e-12, "{x}");
        }
    }

    #[test]
    fn a_window_cut_inside_a_ramp_keeps_the_same_factor() {
        let f = ramped();
        let w = f.window(15.0, 30.0, |_| None);
        for i in 0..=300 {
            let x = 15.0 + 0.1 * i as f64;
            let (line, window) = (f.subgrade_factor(x), w.subgrade_factor(x - 15.0));
            assert!((line - window).abs() < 1e-12, "{x}: {line} vs {window}");
        }
        // A window over intact support carries no knots, so windows over
        // equal stretches compare equal.
        assert!(f.window(60.0, 30.0, |_| None).support.is_empty());
        assert!(f.window(0.0, 8.0, |_| None).support.is_empty());
    }
}
