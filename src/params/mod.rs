//! Track parameters (per rail), their defaults and their validation.
//!
//! Defaults are Table 1 of the source paper with the ambiguities resolved as in
//! DESIGN.md section 3. Every quantity is SI. The tables [`REAL_PARAMETERS`],
//! [`INTEGER_PARAMETERS`] and [`BOOLEAN_PARAMETERS`] are the single list of
//! parameters: the FMI variable table, the generated modelDescription and the
//! range checks all read them.

mod table;

/// Largest model accepted, degrees of freedom: about 4 GB of factor, past
/// which a host process would rather get an error than an out-of-memory
/// abort.
pub const MAX_DOFS: f64 = 2.0e6;

pub use table::*;

use crate::error::ModelError;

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
    /// Length of the modelled track, m.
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
    /// Start of the mud-pumping zone, m from the track start.
    pub mud_start: f64,
    /// Length of the mud-pumping zone, m (0 = normal state).
    pub mud_length: f64,
    /// Support left inside the zone as a fraction of the contact, -.
    pub mud_residual: f64,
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
    /// Largest substep count of one communication step, -: a bound on the
    /// wall time of one fmi2DoStep call.
    pub max_substeps: i32,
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
    /// Bottom boundary: false = fixed bedrock, true = spring-dashpot.
    pub bottom_absorbing: bool,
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
    /// Whether the track irregularity is applied.
    pub irregularity_enabled: bool,
    /// Seed of the irregularity generator.
    pub irregularity_seed: i32,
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
            mud_start: 249.48,
            mud_length: 0.0,
            mud_residual: 0.0,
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
            max_substeps: 100_000,
            displacement_limit: 0.1,
            damping_ratio: 0.02,
            damping_f1: 5.0,
            damping_f2: 200.0,
            boundary_depth: 10.0,
            bottom_absorbing: false,
            element_length: 0.63,
            rail_divisions: 2,
            plate_rows: 1,
            soil_top_height: 0.2,
            soil_growth: 1.5,
            irregularity_enabled: false,
            irregularity_seed: 1,
        }
    }
}

impl TrackParams {
    /// Slab period along the track (slab plus gap), m.
    pub fn slab_period(&self) -> f64 {
        self.slab_length + self.slab_gap
    }

    /// End of the mud-pumping zone, m.
    pub fn mud_end(&self) -> f64 {
        self.mud_start + self.mud_length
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

    /// Upper estimate of the degrees of freedom of the mesh: uniform columns
    /// at `mesh.elementLength` plus the slab ends and gaps, times the node
    /// rows of slab, base and subgrade, plus the rail.
    pub fn estimated_dofs(&self) -> f64 {
        let soil_rows = crate::mesh::graded_rows(
            &[
                self.upper.thickness,
                self.bottom.thickness,
                self.body.thickness,
            ],
            self.soil_top_height,
            self.soil_growth,
        )
        .len();
        let columns =
            self.track_length / self.element_length + 3.0 * self.track_length / self.slab_period();
        let rows = (soil_rows + 1 + 2 * (self.plate_rows as usize + 1)) as f64;
        columns * (2.0 * rows + 2.0 * self.rail_divisions as f64)
    }

    /// Checks every parameter; the first violation is returned.
    pub fn validate(&self) -> Result<(), ModelError> {
        for p in REAL_PARAMETERS {
            let value = (p.get)(self);
            if !p.range.contains(value) {
                return Err(ModelError::parameter(
                    p.name,
                    value,
                    &format!("{} {}", p.range.describe(), p.unit),
                ));
            }
        }
        for p in INTEGER_PARAMETERS {
            let value = (p.get)(self);
            if value < p.min || value > p.max {
                return Err(ModelError::parameter(
                    p.name,
                    value as f64,
                    &format!("[{}, {}]", p.min, p.max),
                ));
            }
        }
        self.validate_relations()
    }

    /// Checks that need more than one parameter.
    fn validate_relations(&self) -> Result<(), ModelError> {
        let fail =
            |name: &str, value: f64, range: String| Err(ModelError::parameter(name, value, &range));
        if self.slab_gap >= self.slab_length {
            return fail(
                "slab.gap",
                self.slab_gap,
                format!("(0, slab.length = {}) m", self.slab_length),
            );
        }
        if self.fastener_spacing > 0.5 * self.slab_length {
            return fail(
                "fastener.spacing",
                self.fastener_spacing,
                format!("(0, slab.length / 2 = {}] m", 0.5 * self.slab_length),
            );
        }
        let min_length = 2.0 * self.slab_period();
        if self.track_length < min_length {
            return fail(
                "track.length",
                self.track_length,
                format!("[2 slab periods = {min_length}, 5000] m"),
            );
        }
        if self.element_length > self.fastener_spacing {
            return fail(
                "mesh.elementLength",
                self.element_length,
                format!("(0, fastener.spacing = {}] m", self.fastener_spacing),
            );
        }
        if self.soil_top_height > self.upper.thickness {
            return fail(
                "mesh.soilTopHeight",
                self.soil_top_height,
                format!("(0, subgrade.upper.thickness = {}] m", self.upper.thickness),
            );
        }
        let dofs = self.estimated_dofs();
        if dofs > MAX_DOFS {
            return fail(
                "mesh.elementLength",
                self.element_length,
                format!(
                    "values that keep the model under {MAX_DOFS:e} degrees of freedom (this mesh: about {dofs:.2e}; \
                     mesh.soilTopHeight, mesh.soilGrowth, mesh.plateRows and track.length count too)"
                ),
            );
        }
        if self.damping_f2 <= self.damping_f1 {
            return fail(
                "damping.f2",
                self.damping_f2,
                format!("(damping.f1 = {}, inf) Hz", self.damping_f1),
            );
        }
        if self.mud_start > self.track_length {
            return fail(
                "mudPumping.start",
                self.mud_start,
                format!("[0, track.length = {}] m", self.track_length),
            );
        }
        if self.mud_end() > self.track_length {
            return fail(
                "mudPumping.length",
                self.mud_length,
                format!(
                    "[0, track.length - mudPumping.start = {}] m",
                    self.track_length - self.mud_start
                ),
            );
        }
        // The base is continuous, so a slab floats only where the base does:
        // a zone with no support left that reaches a track end would leave
        // base and slabs hanging on the model's artificial end boundary.
        let margin = self.slab_period();
        if self.mud_length > 0.0 && self.mud_residual == 0.0 {
            let why =
                "when mudPumping.residual = 0, so that the base rests on the subgrade at both ends";
            if self.mud_start < margin || self.mud_start > self.track_length - margin {
                return fail(
                    "mudPumping.start",
                    self.mud_start,
                    format!(
                        "[one slab period = {margin}, track.length - one slab period = {}] m {why}",
                        self.track_length - margin
                    ),
                );
            }
            if self.mud_end() > self.track_length - margin {
                return fail(
                    "mudPumping.length",
                    self.mud_length,
                    format!(
                        "[0, track.length - one slab period - mudPumping.start = {}] m {why}",
                        self.track_length - margin - self.mud_start
                    ),
                );
            }
        }
        if self.monitor_x > self.track_length || !self.on_slab(self.monitor_x) {
            return fail(
                "monitor.x",
                self.monitor_x,
                format!(
                    "[0, track.length = {}] m and on a slab, not in a gap between slabs",
                    self.track_length
                ),
            );
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_valid() {
        TrackParams::default().validate().unwrap();
    }

    #[test]
    fn names_are_unique() {
        let mut names: Vec<&str> = REAL_PARAMETERS.iter().map(|p| p.name).collect();
        names.extend(INTEGER_PARAMETERS.iter().map(|p| p.name));
        names.extend(BOOLEAN_PARAMETERS.iter().map(|p| p.name));
        let count = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), count);
    }

    fn rejects(edit: impl Fn(&mut TrackParams), name: &str) {
        let mut p = TrackParams::default();
        edit(&mut p);
        match p.validate() {
            Err(ModelError::InvalidParameter { name: n, .. }) => assert_eq!(n, name),
            other => panic!("expected {name} to be rejected, got {other:?}"),
        }
    }

    #[test]
    fn invalid_values_are_named() {
        rejects(|p| p.fastener_stiffness = 0.0, "fastener.k");
        rejects(|p| p.slab.thickness = -0.1, "slab.thickness");
        rejects(|p| p.base.density = 0.0, "base.density");
        rejects(|p| p.dt = 0.0, "solver.dt");
        rejects(|p| p.upper.poisson = 0.5, "subgrade.upper.nu");
        rejects(|p| p.slab.poisson = -0.1, "slab.nu");
        rejects(|p| p.rail_mass = f64::NAN, "rail.mass");
        rejects(|p| p.slab_gap = 5.0, "slab.gap");
        rejects(|p| p.mud_start = 600.0, "mudPumping.start");
        rejects(|p| p.mud_length = 300.0, "mudPumping.length");
        rejects(
            |p| {
                p.mud_start = 2.0;
                p.mud_length = 6.3;
            },
            "mudPumping.start",
        );
        rejects(
            |p| {
                p.mud_start = 496.0;
                p.mud_length = 1.0;
            },
            "mudPumping.start",
        );
        rejects(
            |p| {
                p.mud_start = 480.0;
                p.mud_length = 16.0;
            },
            "mudPumping.length",
        );
        rejects(|p| p.max_substeps = 0, "solver.maxSubsteps");
        rejects(|p| p.displacement_limit = 0.0, "solver.displacementLimit");
        rejects(|p| p.monitor_x = 700.0, "monitor.x");
        rejects(|p| p.monitor_x = 5.04, "monitor.x");
        rejects(|p| p.element_length = 0.7, "mesh.elementLength");
        rejects(|p| p.plate_rows = 0, "mesh.plateRows");
        rejects(|p| p.element_length = 0.01, "mesh.elementLength");
        rejects(|p| p.soil_top_height = 0.001, "mesh.soilTopHeight");
        rejects(
            |p| {
                p.track_length = 5000.0;
                p.element_length = 0.05;
            },
            "mesh.elementLength",
        );
    }

    #[test]
    fn message_names_value_and_range() {
        let p = TrackParams {
            fastener_stiffness: -1.0,
            ..TrackParams::default()
        };
        let text = p.validate().unwrap_err().to_string();
        assert!(text.contains("fastener.k"), "{text}");
        assert!(text.contains("-1e0"), "{text}");
        assert!(text.contains("(0, inf) N/m"), "{text}");
    }
}
