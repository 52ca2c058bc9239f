//! Track parameters (per rail), their defaults and their validation.
//!
//! Defaults are Table 1 of the source paper, with its ambiguities resolved
//! as docs/model.md explains. Every quantity is SI. [`TRACK_PARAMETERS`] is
//! the single list of parameters: the FMI variable table, the generated
//! modelDescription and the range checks all read it.

pub mod features;
mod mud_pumping;
mod table;
mod window;

/// Largest model accepted, degrees of freedom: about 4 GB of factor, past
/// which a host process would rather get an error than an out-of-memory
/// abort.
pub const MAX_DOFS: f64 = 2.0e6;

/// Longest fixed track, m (the upper end of `track.length`'s range).
pub const MAX_TRACK_LENGTH: f64 = 5000.0;

/// Longest line computed on a moving window, m.
pub const MAX_LINE_LENGTH: f64 = 1.0e6;

/// Most soil element rows counted before a grading is refused: a node row
/// holds 2 dofs in each of at least 2 node columns, so any more rows give
/// more than [`MAX_DOFS`] on any track.
pub const MAX_SOIL_ROWS: usize = 500_000;

/// Default `mesh.soilMaxHeight`, m: taller than any row the default
/// grading makes (1.8 m at most), so the default mesh is uncapped. Its
/// deep rows make the intact track's subgrade velocity 6 % high against a
/// mesh finer everywhere; a cap of 0.3 m brings every peak's part below
/// 100 Hz within 1.1 %, at 2.5 times the cost per step (`cargo run
/// --release --bin soil_convergence`, docs/verification.md).
pub const DEFAULT_SOIL_MAX_HEIGHT: f64 = 100.0;

/// Default [`TrackParams::absorbing_length`], m.
pub const DEFAULT_ABSORBING_LENGTH: f64 = 15.0;

pub use features::{CaLoss, Features, Knot, Located, Origin, ProfilePoint, RailDip};
pub use mud_pumping::MudPumping;
pub use table::*;
pub use window::WindowSettings;

use crate::error::{ModelError, Valid};
use crate::grading::graded_rows;

/// A layer of elastic continuum (slab, base or a subgrade layer).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Continuum {
    /// Layer thickness, m.
    pub thickness: f64,
    /// Young's modulus, Pa.
    pub youngs_modulus: f64,
    /// Poisson's ratio, -.
    pub poisson: f64,
    /// Density, kg/m^3.
    pub density: f64,
}

/// A distributed spring-damper layer between two bodies.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interface {
    /// Normal (vertical) stiffness per area, N/m^3.
    pub stiffness: f64,
    /// Normal (vertical) damping per area, N s/m^3.
    pub damping: f64,
    /// Tangential stiffness as a fraction of the normal one, -. Holds the
    /// bodies in place horizontally; kept small so it adds no composite action.
    pub tangential_ratio: f64,
}

/// Every parameter of the track model.
#[derive(Debug, Clone, PartialEq)]
pub struct TrackParams {
    /// Length of the modelled track, m; with `window_enabled`, of the
    /// line.
    pub track_length: f64,
    /// Rail Young's modulus, Pa.
    pub rail_youngs_modulus: f64,
    /// Rail second moment of area, m^4.
    pub rail_second_moment: f64,
    /// Rail mass per length, kg/m.
    pub rail_mass: f64,
    /// Fastener spacing, m.
    pub fastener_spacing: f64,
    /// Fastener stiffness (one rail), N/m.
    pub fastener_stiffness: f64,
    /// Fastener damping (one rail), N s/m.
    pub fastener_damping: f64,
    /// Slab length, m.
    pub slab_length: f64,
    /// Gap between consecutive slabs, m.
    pub slab_gap: f64,
    /// Slab out-of-plane width (plane stress thickness), m.
    pub slab_width: f64,
    /// Slab material and thickness.
    pub slab: Continuum,
    /// CA mortar between slab and base.
    pub ca: Interface,
    /// Concrete base out-of-plane width (plane stress thickness), m.
    pub base_width: f64,
    /// Concrete base material and thickness.
    pub base: Continuum,
    /// Base-subgrade contact.
    pub contact: Interface,
    /// The mud-pumping zone of the scalar parameters.
    pub mud_pumping: MudPumping,
    /// More zones, support changes and CA losses, from a line file.
    pub features: Features,
    /// Base-subgrade contact in compression only (preloaded by the
    /// self-weight of rail, slabs and base) instead of bilateral.
    pub contact_unilateral: bool,
    /// Out-of-plane width of the subgrade (plane strain thickness), m.
    pub subgrade_width: f64,
    /// Upper layer of the subgrade bed.
    pub upper: Continuum,
    /// Bottom layer of the subgrade bed.
    pub bottom: Continuum,
    /// Subgrade body.
    pub body: Continuum,
    /// Position of the monitoring section, m from the track start.
    pub monitor_x: f64,
    /// Internal time step, s.
    pub dt: f64,
    /// Whether the subgrade's continuum elements are integrated
    /// explicitly (lumped mass, their forces from the step's predictor):
    /// the step then solves only the track above and the soil's top row.
    /// Elements not stable at `dt` stay implicit; a step longer than the
    /// model's stable step ([`crate::TrackModel::stable_step`]) is refused.
    pub explicit_soil: bool,
    /// Largest displacement accepted as a result, m: beyond it the linear
    /// model is far outside its validity and a solve or step is a fault.
    pub displacement_limit: f64,
    /// Rayleigh damping ratio of the continua, -.
    pub damping_ratio: f64,
    /// Lower frequency at which the Rayleigh damping ratio is met, Hz.
    pub damping_f1: f64,
    /// Upper frequency at which the Rayleigh damping ratio is met, Hz.
    pub damping_f2: f64,
    /// Virtual depth of the Kelvin-Voigt boundary springs (E/t), m.
    pub boundary_depth: f64,
    /// Length of the soil's absorbing layer at each end of the track (of
    /// a window, at each of its ends), m; 0 for none. Its elements carry
    /// mass-proportional damping over the Rayleigh damping, rising from 0
    /// as the square of the depth into the layer to
    /// [`TrackParams::absorbing_damping`] at the end, so that the waves
    /// the spring-dashpot ends reflect are damped before they come back.
    pub absorbing_length: f64,
    /// Mass-proportional damping coefficient of the absorbing layer at
    /// the track's ends, 1/s.
    pub absorbing_damping: f64,
    /// Bottom boundary: false = fixed bedrock, true = spring-dashpot.
    pub bottom_absorbing: bool,
    /// Whether the rail is pinned at the track's start and end (the
    /// track's own ends) or free there (where a window cut it from a line
    /// and the rail goes on). Not a parameter of the FMUs.
    pub rail_ends_pinned: [bool; 2],
    /// Largest element length of the continua along the track, m.
    pub element_length: f64,
    /// Rail elements per continuum element, -.
    pub rail_divisions: i32,
    /// Element rows through the slab and through the base, -.
    pub plate_rows: i32,
    /// Height of the top soil element row, m.
    pub soil_top_height: f64,
    /// Growth ratio of soil element heights with depth, -.
    pub soil_growth: f64,
    /// Largest soil element height, m: rows the growth would make taller
    /// are this tall. The default caps no row of the default layers.
    pub soil_max_height: f64,
    /// Whether the track irregularity is applied.
    pub irregularity_enabled: bool,
    /// Seed of the irregularity generator.
    pub irregularity_seed: i32,
    /// Spectrum of the track's geometry, a code of
    /// [`crate::irregularity::Spectrum::of_code`].
    pub irregularity_spectrum: i32,
    /// Rail roughness added to the geometry, a code of
    /// [`crate::irregularity::Spectrum::roughness_of_code`] (0: none).
    pub irregularity_roughness: i32,
    /// Whether the track is a line computed on a window that follows the
    /// wheels (`crate::line`) instead of as a whole.
    pub window_enabled: bool,
    /// The window's length and margins, used with `window_enabled`.
    pub window: WindowSettings,
}

impl Default for TrackParams {
    fn default() -> Self {
        Self {
            track_length: 500.0,
            rail_youngs_modulus: 2.059e11,
            rail_second_moment: 3.217e-5,
            rail_mass: 60.64,
            fastener_spacing: 0.63,
            fastener_stiffness: 5.0e7,
            fastener_damping: 7.0e4,
            slab_length: 4.96,
            slab_gap: 0.08,
            slab_width: 1.0,
            slab: Continuum {
                thickness: 0.19,
                youngs_modulus: 3.6e10,
                poisson: 0.2,
                density: 2500.0,
            },
            ca: Interface {
                stiffness: 3.0e8,
                damping: 3.46e4,
                tangential_ratio: 0.01,
            },
            base_width: 1.0,
            base: Continuum {
                thickness: 0.30,
                youngs_modulus: 3.25e10,
                poisson: 0.2,
                density: 2500.0,
            },
            contact: Interface {
                stiffness: 2.0e10,
                damping: 0.0,
                tangential_ratio: 0.01,
            },
            mud_pumping: MudPumping {
                start: 249.48,
                length: 0.0,
                residual: 0.0,
                void_depth: 0.01,
            },
            features: Features::default(),
            contact_unilateral: false,
            subgrade_width: 7.0,
            upper: Continuum {
                thickness: 0.4,
                youngs_modulus: 2.0e8,
                poisson: 0.3,
                density: 2140.0,
            },
            bottom: Continuum {
                thickness: 2.3,
                youngs_modulus: 1.5e8,
                poisson: 0.3,
                density: 1900.0,
            },
            body: Continuum {
                thickness: 3.0,
                youngs_modulus: 1.0e8,
                poisson: 0.35,
                density: 1900.0,
            },
            monitor_x: 249.48,
            dt: 1.0e-4,
            explicit_soil: false,
            displacement_limit: 0.1,
            damping_ratio: 0.02,
            damping_f1: 5.0,
            damping_f2: 200.0,
            boundary_depth: 10.0,
            absorbing_length: DEFAULT_ABSORBING_LENGTH,
            absorbing_damping: 200.0,
            bottom_absorbing: false,
            rail_ends_pinned: [true; 2],
            element_length: 0.63,
            rail_divisions: 2,
            plate_rows: 1,
            soil_top_height: 0.2,
            soil_growth: 1.5,
            soil_max_height: DEFAULT_SOIL_MAX_HEIGHT,
            irregularity_enabled: false,
            irregularity_seed: 1,
            irregularity_spectrum: 0,
            irregularity_roughness: 0,
            window_enabled: false,
            window: WindowSettings::default(),
        }
    }
}

impl TrackParams {
    /// Slab period along the track (slab plus gap), m.
    pub fn slab_period(&self) -> f64 {
        self.slab_length + self.slab_gap
    }

    /// Rayleigh coefficients (alpha in 1/s, beta in s) that give
    /// `damping_ratio` at `damping_f1` and `damping_f2`.
    pub fn rayleigh(&self) -> (f64, f64) {
        let w1 = 2.0 * std::f64::consts::PI * self.damping_f1;
        let w2 = 2.0 * std::f64::consts::PI * self.damping_f2;
        let xi = self.damping_ratio;
        (2.0 * xi * w1 * w2 / (w1 + w2), 2.0 * xi / (w1 + w2))
    }

    /// Whether `x` lies on a slab (not in a gap between slabs), m.
    pub fn on_slab(&self, x: f64) -> bool {
        let period = self.slab_period();
        let local = x - (x / period).floor() * period;
        local >= 0.5 * self.slab_gap && local <= period - 0.5 * self.slab_gap
    }

    /// The soil's element rows, top down: (height m, layer index); None
    /// past [`MAX_SOIL_ROWS`].
    pub fn soil_rows(&self) -> Option<Vec<(f64, usize)>> {
        graded_rows(
            &[
                self.upper.thickness,
                self.bottom.thickness,
                self.body.thickness,
            ],
            self.soil_top_height,
            self.soil_growth,
            self.soil_max_height,
            MAX_SOIL_ROWS,
        )
    }

    /// Upper estimate of the degrees of freedom of the mesh: uniform columns
    /// at `mesh.elementLength` plus the slab ends and gaps, times the node
    /// rows of slab, base and subgrade, plus the rail.
    pub fn estimated_dofs(&self) -> f64 {
        let Some(soil_rows) = self.soil_rows().map(|rows| rows.len()) else {
            return f64::INFINITY;
        };
        let columns =
            self.track_length / self.element_length + 3.0 * self.track_length / self.slab_period();
        let rows = (soil_rows + 1 + 2 * (self.plate_rows as usize + 1)) as f64;
        columns * (2.0 * rows + 2.0 * self.rail_divisions as f64)
    }

    /// Every mud-pumping zone that takes support away: the scalar one and
    /// the features', by increasing start within each.
    pub fn defect_zones(&self) -> impl Iterator<Item = &MudPumping> {
        std::iter::once(&self.mud_pumping)
            .chain(self.features.zones.iter().map(|z| &z.item))
            .filter(|z| z.is_defect())
    }

    /// The base-subgrade contact's zones of reduced support.
    pub fn support_zones(&self) -> Vec<crate::elements::interface::Zone> {
        self.defect_zones().map(MudPumping::zone).collect()
    }

    /// H(x), the base-subgrade contact's support factor at `x` m, -.
    pub fn support_factor(&self, x: f64) -> f64 {
        self.defect_zones().map(|z| z.zone().factor(x)).product()
    }

    /// The bending length (4 E I / k)^(1/4), m, of the concrete base (E I
    /// of its section, N m^2) on the support left in the mud-pumping zone
    /// (k = residual x contact stiffness x base width, N/m^2); infinite
    /// without support.
    pub fn zone_bending_length(&self) -> f64 {
        self.bending_length_on(self.mud_pumping.residual)
    }

    /// [`TrackParams::zone_bending_length`] on `residual` of the contact, m.
    pub fn bending_length_on(&self, residual: f64) -> f64 {
        let section =
            self.base.youngs_modulus * self.base_width * self.base.thickness.powi(3) / 12.0;
        let support = residual * self.contact.stiffness * self.base_width;
        if support > 0.0 {
            (4.0 * section / support).powf(0.25)
        } else {
            f64::INFINITY
        }
    }

    /// Checks every parameter of a track computed as a whole, at most
    /// [`MAX_TRACK_LENGTH`] long; the first violation is returned.
    pub fn validate(&self) -> Result<(), ModelError> {
        TRACK_PARAMETERS.check_ranges(self)?;
        if self.track_length > MAX_TRACK_LENGTH {
            return Err(ModelError::track(
                TrackParam::TrackLength,
                self.track_length,
                Valid::WholeTrackLength(MAX_TRACK_LENGTH),
            ));
        }
        self.validate_relations()?;
        self.validate_absorbing_layer(TrackParam::TrackLength, self.track_length)?;
        self.validate_size()
    }

    /// [`TrackParams::validate`] for a line computed on a moving window:
    /// `track.length` is the line's, up to [`MAX_LINE_LENGTH`] m, and the
    /// window at least two slab periods long. The mesh's
    /// size is the window's, checked when the window is built.
    pub fn validate_as_line(&self) -> Result<(), ModelError> {
        TRACK_PARAMETERS.check_ranges(self)?;
        self.validate_relations()?;
        let fail = |param, value, valid| Err(ModelError::track(param, value, valid));
        let shortest = 2.0 * self.slab_period();
        if self.window.length < shortest - 1e-9 {
            return fail(
                TrackParam::WindowLength,
                self.window.length,
                Valid::TwoSlabPeriods(shortest),
            );
        }
        self.validate_absorbing_layer(TrackParam::WindowLength, self.window.length)?;
        // No wheel enters a window's layer: a window moves before a wheel
        // comes nearer its end than a margin.
        for (margin, value) in [
            (TrackParam::WindowRearMargin, self.window.rear_margin),
            (TrackParam::WindowFrontMargin, self.window.front_margin),
        ] {
            if self.absorbing_length > value {
                return fail(
                    TrackParam::BoundaryAbsorbingLength,
                    self.absorbing_length,
                    Valid::AtMostShareOf {
                        other: crate::error::Param::Track(margin),
                        divisor: 1.0,
                        bound: value,
                    },
                );
            }
        }
        Ok(())
    }

    /// The absorbing layers at the two ends of a track `length` m long
    /// (the parameter `of`) leave at least its middle half undamped.
    fn validate_absorbing_layer(&self, of: TrackParam, length: f64) -> Result<(), ModelError> {
        let bound = 0.25 * length;
        if self.absorbing_length > bound {
            return Err(ModelError::track(
                TrackParam::BoundaryAbsorbingLength,
                self.absorbing_length,
                Valid::AtMostShareOf {
                    other: crate::error::Param::Track(of),
                    divisor: 4.0,
                    bound,
                },
            ));
        }
        Ok(())
    }

    /// The mesh fits the solver's limit.
    fn validate_size(&self) -> Result<(), ModelError> {
        let dofs = self.estimated_dofs();
        if dofs > MAX_DOFS {
            return Err(ModelError::track(
                TrackParam::ElementLength,
                self.element_length,
                Valid::MeshTooLarge {
                    max: MAX_DOFS,
                    dofs,
                },
            ));
        }
        Ok(())
    }

    /// Checks that need more than one parameter.
    fn validate_relations(&self) -> Result<(), ModelError> {
        use TrackParam::*;
        let fail = |param, value, valid| Err(ModelError::track(param, value, valid));
        let below = |other, bound, inclusive| Valid::BelowOther {
            other: crate::error::Param::Track(other),
            bound,
            inclusive,
            unit: "m",
        };
        if self.slab_gap >= self.slab_length {
            return fail(
                SlabGap,
                self.slab_gap,
                below(SlabLength, self.slab_length, false),
            );
        }
        if self.fastener_spacing > 0.5 * self.slab_length {
            return fail(
                FastenerSpacing,
                self.fastener_spacing,
                Valid::HalfSlabLength(0.5 * self.slab_length),
            );
        }
        let min_length = 2.0 * self.slab_period();
        if self.track_length < min_length {
            return fail(
                TrackLength,
                self.track_length,
                Valid::TwoSlabPeriods(min_length),
            );
        }
        if self.element_length > self.fastener_spacing {
            return fail(
                ElementLength,
                self.element_length,
                below(FastenerSpacing, self.fastener_spacing, true),
            );
        }
        if self.soil_top_height > self.upper.thickness {
            return fail(
                SoilTopHeight,
                self.soil_top_height,
                below(UpperThickness, self.upper.thickness, true),
            );
        }
        if self.damping_f2 <= self.damping_f1 {
            return fail(
                DampingF2,
                self.damping_f2,
                Valid::AboveOther {
                    other: crate::error::Param::Track(DampingF1),
                    bound: self.damping_f1,
                    unit: "Hz",
                },
            );
        }
        let zone = &self.mud_pumping;
        if zone.start > self.track_length {
            return fail(
                MudPumpingStart,
                zone.start,
                Valid::WithinTrack(self.track_length),
            );
        }
        if zone.end() > self.track_length {
            return fail(
                MudPumpingLength,
                zone.length,
                Valid::ZoneWithinTrack(self.track_length - zone.start),
            );
        }
        // The base is continuous, so a slab floats only where the base does:
        // a zone whose support is too weak to hold the base, reaching a track
        // end, would leave base and slabs hanging on the model's artificial
        // end boundary. Too weak: the base's bending length on it is longer
        // than a slab period, so it spans to the boundary rather than rest.
        let margin = self.slab_period();
        let bending = self.zone_bending_length();
        if zone.length > 0.0 && bending > margin {
            if zone.start < margin || zone.start > self.track_length - margin {
                return fail(
                    MudPumpingStart,
                    zone.start,
                    Valid::ZoneStartClearOfEnds {
                        margin,
                        last: self.track_length - margin,
                        bending,
                        residual: zone.residual,
                    },
                );
            }
            if zone.end() > self.track_length - margin {
                return fail(
                    MudPumpingLength,
                    zone.length,
                    Valid::ZoneLengthClearOfEnds {
                        room: self.track_length - margin - zone.start,
                        bending,
                        residual: zone.residual,
                    },
                );
            }
        }
        if self.monitor_x > self.track_length || !self.on_slab(self.monitor_x) {
            return fail(
                MonitorX,
                self.monitor_x,
                Valid::MonitorOnSlab(self.track_length),
            );
        }
        features::validate(self)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The residual below which a zone cannot hold the base, at the default
    /// base, contact and slab period (docs/model.md gives it): the bending
    /// length (4 E I / (r k w))^(1/4) equals the 5.04 m slab period at
    /// r = 4 E I / (k w 5.04^4) = 2.27e-5.
    #[test]
    fn a_zone_holds_the_base_above_a_residual_of_about_2_3e_5() {
        let with = |residual| {
            let mut p = TrackParams::default();
            p.mud_pumping.residual = residual;
            p.zone_bending_length()
        };
        let period = TrackParams::default().slab_period();
        assert!(with(2.2e-5) > period);
        assert!(with(2.4e-5) < period);
        assert_eq!(with(0.0), f64::INFINITY);
        // At full support the base bends over about a third of a metre.
        assert!((with(1.0) - 0.348).abs() < 1e-3, "{}", with(1.0));
    }

    /// A layer over a quarter of the track, or on a line over a quarter
    /// of the window or over a margin, is refused, the bound named.
    #[test]
    fn an_absorbing_layer_longer_than_its_track_allows_is_refused() {
        let message = |result: Result<(), ModelError>| {
            result
                .expect_err("refused")
                .describe(&crate::error::RustNames)
        };
        let fixed = TrackParams {
            absorbing_length: DEFAULT_ABSORBING_LENGTH,
            ..crate::passage::centred_case(40.32, 0.0)
        };
        assert_eq!(
            message(fixed.validate()),
            "parameter BoundaryAbsorbingLength = 1.5e1 is outside its valid range \
             [0, TrackLength / 4 = 10.08] m"
        );
        let quarter = TrackParams {
            absorbing_length: 10.08,
            ..fixed
        };
        assert!(quarter.validate().is_ok());
        let mut line = TrackParams {
            window_enabled: true,
            ..TrackParams::default()
        };
        line.window.front_margin = 12.0;
        assert_eq!(
            message(line.validate_as_line()),
            "parameter BoundaryAbsorbingLength = 1.5e1 is outside its valid range \
             [0, WindowFrontMargin = 12] m"
        );
        line.window.front_margin = 30.0;
        line.window.length = 50.4;
        assert_eq!(
            message(line.validate_as_line()),
            "parameter BoundaryAbsorbingLength = 1.5e1 is outside its valid range \
             [0, WindowLength / 4 = 12.6] m"
        );
    }
}
