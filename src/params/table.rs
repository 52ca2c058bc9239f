//! The parameter tables: public (FMI) name, unit, meaning, valid range and
//! field access of every parameter. The FMI variable table, the generated
//! modelDescription and the range checks all read them.

use super::TrackParams;

/// Valid range of a numeric parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lower bound.
    pub min: f64,
    /// Whether `min` itself is valid.
    pub min_inclusive: bool,
    /// Upper bound.
    pub max: f64,
    /// Whether `max` itself is valid.
    pub max_inclusive: bool,
}

impl Range {
    const POSITIVE: Range = Range::open_above(0.0, false);
    const NON_NEGATIVE: Range = Range::open_above(0.0, true);
    const POISSON: Range = Range {
        min: 0.0,
        min_inclusive: true,
        max: 0.5,
        max_inclusive: false,
    };
    const FRACTION: Range = Range {
        min: 0.0,
        min_inclusive: true,
        max: 1.0,
        max_inclusive: true,
    };

    const fn open_above(min: f64, min_inclusive: bool) -> Range {
        Range {
            min,
            min_inclusive,
            max: f64::INFINITY,
            max_inclusive: false,
        }
    }

    const fn closed(min: f64, max: f64) -> Range {
        Range {
            min,
            min_inclusive: true,
            max,
            max_inclusive: true,
        }
    }

    /// Whether `value` lies in the range (NaN never does).
    pub fn contains(&self, value: f64) -> bool {
        let above = if self.min_inclusive {
            value >= self.min
        } else {
            value > self.min
        };
        let below = if self.max_inclusive {
            value <= self.max
        } else {
            value < self.max
        };
        above && below
    }

    /// The range in interval notation, e.g. "(0, inf)".
    pub fn describe(&self) -> String {
        format!(
            "{}{}, {}{}",
            if self.min_inclusive { '[' } else { '(' },
            self.min,
            if self.max.is_infinite() {
                "inf".to_owned()
            } else {
                self.max.to_string()
            },
            if self.max_inclusive { ']' } else { ')' }
        )
    }
}

/// One Real parameter: public name, unit, meaning, range and field access.
pub struct RealParameter {
    /// Public (FMI) name.
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// Meaning, for the modelDescription and documentation.
    pub description: &'static str,
    /// Valid values, before the cross-checks of [`TrackParams::validate`].
    pub range: Range,
    /// Reads the field.
    pub get: fn(&TrackParams) -> f64,
    /// Writes the field.
    pub set: fn(&mut TrackParams, f64),
}

/// One Integer parameter.
pub struct IntegerParameter {
    /// Public (FMI) name.
    pub name: &'static str,
    /// Meaning.
    pub description: &'static str,
    /// Smallest valid value.
    pub min: i32,
    /// Largest valid value.
    pub max: i32,
    /// Reads the field.
    pub get: fn(&TrackParams) -> i32,
    /// Writes the field.
    pub set: fn(&mut TrackParams, i32),
}

/// One Boolean parameter.
pub struct BooleanParameter {
    /// Public (FMI) name.
    pub name: &'static str,
    /// Meaning.
    pub description: &'static str,
    /// Reads the field.
    pub get: fn(&TrackParams) -> bool,
    /// Writes the field.
    pub set: fn(&mut TrackParams, bool),
}

macro_rules! real {
    ($name:literal, $unit:literal, $range:expr, $desc:literal, $($field:tt).+) => {
        RealParameter {
            name: $name,
            unit: $unit,
            description: $desc,
            range: $range,
            get: |p| p.$($field).+,
            set: |p, v| p.$($field).+ = v,
        }
    };
}

/// All Real parameters, in the order of the modelDescription.
#[rustfmt::skip]
pub const REAL_PARAMETERS: &[RealParameter] = &[
    real!("track.length", "m", Range::closed(10.0, 5000.0), "Length of the modelled track", track_length),
    real!("rail.E", "Pa", Range::POSITIVE, "Young's modulus of the rail", rail_youngs_modulus),
    real!("rail.I", "m4", Range::POSITIVE, "Second moment of area of the rail", rail_second_moment),
    real!("rail.mass", "kg/m", Range::POSITIVE, "Mass of the rail per length", rail_mass),
    real!("fastener.spacing", "m", Range::POSITIVE, "Distance between fasteners", fastener_spacing),
    real!("fastener.k", "N/m", Range::POSITIVE, "Stiffness of one fastener (one rail)", fastener_stiffness),
    real!("fastener.c", "N.s/m", Range::NON_NEGATIVE, "Damping of one fastener (one rail)", fastener_damping),
    real!("slab.length", "m", Range::POSITIVE, "Length of one track slab", slab_length),
    real!("slab.gap", "m", Range::POSITIVE, "Gap between consecutive slabs", slab_gap),
    real!("slab.thickness", "m", Range::POSITIVE, "Slab thickness", slab.thickness),
    real!("slab.width", "m", Range::POSITIVE, "Out-of-plane width of the slab carried by one rail", slab_width),
    real!("slab.E", "Pa", Range::POSITIVE, "Young's modulus of the slab", slab.youngs_modulus),
    real!("slab.nu", "1", Range::POISSON, "Poisson's ratio of the slab", slab.poisson),
    real!("slab.density", "kg/m3", Range::POSITIVE, "Density of the slab", slab.density),
    real!("ca.k", "N/m3", Range::POSITIVE, "Stiffness per area of the CA mortar", ca.stiffness),
    real!("ca.c", "N.s/m3", Range::NON_NEGATIVE, "Damping per area of the CA mortar", ca.damping),
    real!("ca.tangentialRatio", "1", Range::closed(1e-6, 1.0), "Tangential over normal stiffness of the CA mortar", ca.tangential_ratio),
    real!("base.thickness", "m", Range::POSITIVE, "Concrete base thickness", base.thickness),
    real!("base.width", "m", Range::POSITIVE, "Out-of-plane width of the base carried by one rail", base_width),
    real!("base.E", "Pa", Range::POSITIVE, "Young's modulus of the concrete base", base.youngs_modulus),
    real!("base.nu", "1", Range::POISSON, "Poisson's ratio of the concrete base", base.poisson),
    real!("base.density", "kg/m3", Range::POSITIVE, "Density of the concrete base", base.density),
    real!("contact.k", "N/m3", Range::POSITIVE, "Stiffness per area of the base-subgrade contact", contact.stiffness),
    real!("contact.c", "N.s/m3", Range::NON_NEGATIVE, "Damping per area of the base-subgrade contact", contact.damping),
    real!("contact.tangentialRatio", "1", Range::closed(1e-6, 1.0), "Tangential over normal stiffness of the base-subgrade contact", contact.tangential_ratio),
    real!("mudPumping.start", "m", Range::NON_NEGATIVE, "Start of the mud-pumping zone along the track", mud_start),
    real!("mudPumping.length", "m", Range::NON_NEGATIVE, "Length of the mud-pumping zone (0 = normal state)", mud_length),
    real!("mudPumping.residual", "1", Range::FRACTION, "Contact support left inside the zone (0 = total loss)", mud_residual),
    real!("subgrade.width", "m", Range::POSITIVE, "Out-of-plane width of the subgrade (plane strain)", subgrade_width),
    real!("subgrade.upper.thickness", "m", Range::POSITIVE, "Thickness of the upper layer of the subgrade bed", upper.thickness),
    real!("subgrade.upper.E", "Pa", Range::POSITIVE, "Young's modulus of the upper layer of the subgrade bed", upper.youngs_modulus),
    real!("subgrade.upper.nu", "1", Range::POISSON, "Poisson's ratio of the upper layer of the subgrade bed", upper.poisson),
    real!("subgrade.upper.density", "kg/m3", Range::POSITIVE, "Density of the upper layer of the subgrade bed", upper.density),
    real!("subgrade.bottom.thickness", "m", Range::POSITIVE, "Thickness of the bottom layer of the subgrade bed", bottom.thickness),
    real!("subgrade.bottom.E", "Pa", Range::POSITIVE, "Young's modulus of the bottom layer of the subgrade bed", bottom.youngs_modulus),
    real!("subgrade.bottom.nu", "1", Range::POISSON, "Poisson's ratio of the bottom layer of the subgrade bed", bottom.poisson),
    real!("subgrade.bottom.density", "kg/m3", Range::POSITIVE, "Density of the bottom layer of the subgrade bed", bottom.density),
    real!("subgrade.body.thickness", "m", Range::POSITIVE, "Thickness of the subgrade body", body.thickness),
    real!("subgrade.body.E", "Pa", Range::POSITIVE, "Young's modulus of the subgrade body", body.youngs_modulus),
    real!("subgrade.body.nu", "1", Range::POISSON, "Poisson's ratio of the subgrade body", body.poisson),
    real!("subgrade.body.density", "kg/m3", Range::POSITIVE, "Density of the subgrade body", body.density),
    real!("monitor.x", "m", Range::NON_NEGATIVE, "Position of the monitoring section along the track", monitor_x),
    real!("solver.dt", "s", Range { min: 0.0, min_inclusive: false, max: 0.01, max_inclusive: true }, "Internal time step (upper bound; a communication step is split into equal substeps)", dt),
    real!("damping.ratio", "1", Range { min: 0.0, min_inclusive: true, max: 1.0, max_inclusive: false }, "Rayleigh damping ratio of slab, base and subgrade", damping_ratio),
    real!("damping.f1", "Hz", Range::POSITIVE, "Lower frequency at which the Rayleigh damping ratio holds", damping_f1),
    real!("damping.f2", "Hz", Range::POSITIVE, "Upper frequency at which the Rayleigh damping ratio holds", damping_f2),
    real!("boundary.virtualDepth", "m", Range::POSITIVE, "Virtual depth t of the boundary springs E/t", boundary_depth),
    real!("mesh.elementLength", "m", Range::open_above(0.02, true), "Largest element length of slab, base and subgrade along the track", element_length),
    real!("mesh.soilTopHeight", "m", Range::open_above(0.01, true), "Height of the top row of subgrade elements", soil_top_height),
    real!("mesh.soilGrowth", "1", Range::closed(1.0, 2.0), "Growth ratio of the subgrade element heights with depth", soil_growth),
    // Appended, not grouped: a parameter's value reference is 1000 + its index.
    real!("solver.displacementLimit", "m", Range { min: 0.0, min_inclusive: false, max: 10.0, max_inclusive: true }, "Largest displacement accepted as a result; beyond it the static solve or the step fails as unphysical", displacement_limit),
];

/// All Integer parameters.
pub const INTEGER_PARAMETERS: &[IntegerParameter] = &[
    IntegerParameter {
        name: "mesh.railDivisions",
        description: "Rail beam elements per continuum element along the track",
        min: 1,
        max: 8,
        get: |p| p.rail_divisions,
        set: |p, v| p.rail_divisions = v,
    },
    IntegerParameter {
        name: "mesh.plateRows",
        description: "Element rows through the thickness of the slab and of the base",
        min: 1,
        max: 8,
        get: |p| p.plate_rows,
        set: |p, v| p.plate_rows = v,
    },
    IntegerParameter {
        name: "irregularity.seed",
        description: "Seed of the random track irregularity",
        min: 0,
        max: i32::MAX,
        get: |p| p.irregularity_seed,
        set: |p, v| p.irregularity_seed = v,
    },
    IntegerParameter {
        name: "solver.maxSubsteps",
        description: "Largest number of substeps in one communication step; a longer step is refused before it starts",
        min: 1,
        max: i32::MAX,
        get: |p| p.max_substeps,
        set: |p, v| p.max_substeps = v,
    },
];

/// All Boolean parameters.
pub const BOOLEAN_PARAMETERS: &[BooleanParameter] = &[
    BooleanParameter {
        name: "boundary.bottomAbsorbing",
        description: "Bottom boundary: false = fixed bedrock, true = spring-dashpot (Lysmer-Kuhlemeyer dashpots, springs E/t)",
        get: |p| p.bottom_absorbing,
        set: |p, v| p.bottom_absorbing = v,
    },
    BooleanParameter {
        name: "irregularity.enabled",
        description: "Apply the random vertical track irregularity (TB/T 3352-2014 spectrum)",
        get: |p| p.irregularity_enabled,
        set: |p, v| p.irregularity_enabled = v,
    },
];
