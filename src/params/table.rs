//! The track's parameter table: key, unit, valid range and field access of
//! every parameter, in the order of the FMU's value references. The public
//! names and descriptions belong to the FMU (`track_fmu`), which maps each
//! [`TrackParam`] to them.

use super::{TrackParams, MAX_LINE_LENGTH, MAX_TRACK_LENGTH};
use crate::irregularity::spectra::{ROUGHNESS_CODES, SPECTRUM_CODES};
pub use crate::param_keys::TrackParam;
use crate::parameter::{BooleanParameter, IntegerParameter, ParameterTable, RealParameter};
pub use crate::range::Range;

macro_rules! real {
    ($key:ident, $unit:literal, $range:expr, $($field:tt).+) => {
        RealParameter {
            key: TrackParam::$key,
            unit: $unit,
            range: $range,
            get: |p| p.$($field).+,
            set: |p, v| p.$($field).+ = v,
        }
    };
}

macro_rules! integer {
    ($key:ident, $min:expr, $max:expr, $field:ident) => {
        IntegerParameter {
            key: TrackParam::$key,
            min: $min,
            max: $max,
            get: |p| p.$field,
            set: |p, v| p.$field = v,
        }
    };
}

macro_rules! boolean {
    ($key:ident, $field:ident) => {
        BooleanParameter {
            key: TrackParam::$key,
            get: |p| p.$field,
            set: |p, v| p.$field = v,
        }
    };
}

/// All Real parameters, in the order of the modelDescription.
#[rustfmt::skip]
pub const REAL_PARAMETERS: &[RealParameter<TrackParams, TrackParam>] = &[
    real!(TrackLength, "m", Range::closed(10.0, MAX_LINE_LENGTH), track_length),
    real!(RailE, "Pa", Range::POSITIVE, rail_youngs_modulus),
    real!(RailI, "m4", Range::POSITIVE, rail_second_moment),
    real!(RailMass, "kg/m", Range::POSITIVE, rail_mass),
    real!(FastenerSpacing, "m", Range::POSITIVE, fastener_spacing),
    real!(FastenerK, "N/m", Range::POSITIVE, fastener_stiffness),
    real!(FastenerC, "N.s/m", Range::NON_NEGATIVE, fastener_damping),
    real!(SlabLength, "m", Range::POSITIVE, slab_length),
    real!(SlabGap, "m", Range::POSITIVE, slab_gap),
    real!(SlabThickness, "m", Range::POSITIVE, slab.thickness),
    real!(SlabWidth, "m", Range::POSITIVE, slab_width),
    real!(SlabE, "Pa", Range::POSITIVE, slab.youngs_modulus),
    real!(SlabNu, "1", Range::POISSON, slab.poisson),
    real!(SlabDensity, "kg/m3", Range::POSITIVE, slab.density),
    real!(CaK, "N/m3", Range::POSITIVE, ca.stiffness),
    real!(CaC, "N.s/m3", Range::NON_NEGATIVE, ca.damping),
    real!(CaTangentialRatio, "1", Range::closed(1e-6, 1.0), ca.tangential_ratio),
    real!(BaseThickness, "m", Range::POSITIVE, base.thickness),
    real!(BaseWidth, "m", Range::POSITIVE, base_width),
    real!(BaseE, "Pa", Range::POSITIVE, base.youngs_modulus),
    real!(BaseNu, "1", Range::POISSON, base.poisson),
    real!(BaseDensity, "kg/m3", Range::POSITIVE, base.density),
    real!(ContactK, "N/m3", Range::POSITIVE, contact.stiffness),
    real!(ContactC, "N.s/m3", Range::NON_NEGATIVE, contact.damping),
    real!(ContactTangentialRatio, "1", Range::closed(1e-6, 1.0), contact.tangential_ratio),
    real!(MudPumpingStart, "m", Range::NON_NEGATIVE, mud_pumping.start),
    real!(MudPumpingLength, "m", Range::NON_NEGATIVE, mud_pumping.length),
    real!(MudPumpingResidual, "1", Range::FRACTION, mud_pumping.residual),
    real!(SubgradeWidth, "m", Range::POSITIVE, subgrade_width),
    real!(UpperThickness, "m", Range::POSITIVE, upper.thickness),
    real!(UpperE, "Pa", Range::POSITIVE, upper.youngs_modulus),
    real!(UpperNu, "1", Range::POISSON, upper.poisson),
    real!(UpperDensity, "kg/m3", Range::POSITIVE, upper.density),
    real!(BottomThickness, "m", Range::POSITIVE, bottom.thickness),
    real!(BottomE, "Pa", Range::POSITIVE, bottom.youngs_modulus),
    real!(BottomNu, "1", Range::POISSON, bottom.poisson),
    real!(BottomDensity, "kg/m3", Range::POSITIVE, bottom.density),
    real!(BodyThickness, "m", Range::POSITIVE, body.thickness),
    real!(BodyE, "Pa", Range::POSITIVE, body.youngs_modulus),
    real!(BodyNu, "1", Range::POISSON, body.poisson),
    real!(BodyDensity, "kg/m3", Range::POSITIVE, body.density),
    real!(MonitorX, "m", Range::NON_NEGATIVE, monitor_x),
    // A physical bound: at 1e-3 s a wheel at 350 km/h moves 0.1 m per step,
    // a third of a rail element; 0.01 s skips elements and distorts the
    // peaks, below 1e-7 s no step of a master is ever short enough.
    real!(Dt, "s", Range::closed(1e-7, 1e-3), dt),
    real!(DampingRatio, "1", Range { min: 0.0, min_inclusive: true, max: 1.0, max_inclusive: false }, damping_ratio),
    real!(DampingF1, "Hz", Range::POSITIVE, damping_f1),
    real!(DampingF2, "Hz", Range::POSITIVE, damping_f2),
    real!(BoundaryVirtualDepth, "m", Range::POSITIVE, boundary_depth),
    real!(ElementLength, "m", Range::open_above(0.02, true), element_length),
    real!(SoilTopHeight, "m", Range::open_above(0.01, true), soil_top_height),
    real!(SoilGrowth, "1", Range::closed(1.0, 2.0), soil_growth),
    // Appended, not grouped: a parameter's value reference is 1000 + its index.
    real!(DisplacementLimit, "m", Range { min: 0.0, min_inclusive: false, max: 10.0, max_inclusive: true }, displacement_limit),
    real!(MudPumpingVoidDepth, "m", Range::closed(0.0, 1.0), mud_pumping.void_depth),
    real!(WindowLength, "m", Range { min: 0.0, min_inclusive: false, max: MAX_TRACK_LENGTH, max_inclusive: true }, window.length),
    real!(WindowRearMargin, "m", Range::closed(0.0, MAX_TRACK_LENGTH), window.rear_margin),
    real!(WindowFrontMargin, "m", Range::closed(0.0, MAX_TRACK_LENGTH), window.front_margin),
    real!(SoilMaxHeight, "m", Range::open_above(0.01, true), soil_max_height),
    real!(WindowSectionMargin, "m", Range::closed(0.0, MAX_TRACK_LENGTH), window.section_margin),
    real!(BoundaryAbsorbingLength, "m", Range::closed(0.0, MAX_TRACK_LENGTH), absorbing_length),
    // A bound of its own: at 1e6 1/s the layer's damping ratio is above
    // 1 up to 80 kHz, beyond anything a step resolves.
    real!(BoundaryAbsorbingDamping, "1/s", Range::closed(0.0, 1e6), absorbing_damping),
];

/// All Integer parameters.
pub const INTEGER_PARAMETERS: &[IntegerParameter<TrackParams, TrackParam>] = &[
    integer!(RailDivisions, 1, 8, rail_divisions),
    integer!(PlateRows, 1, 8, plate_rows),
    integer!(IrregularitySeed, 0, i32::MAX, irregularity_seed),
    integer!(
        IrregularitySpectrum,
        0,
        SPECTRUM_CODES,
        irregularity_spectrum
    ),
    integer!(
        IrregularityRoughness,
        0,
        ROUGHNESS_CODES,
        irregularity_roughness
    ),
];

/// All Boolean parameters.
pub const BOOLEAN_PARAMETERS: &[BooleanParameter<TrackParams, TrackParam>] = &[
    boolean!(BottomAbsorbing, bottom_absorbing),
    boolean!(IrregularityEnabled, irregularity_enabled),
    boolean!(ContactUnilateral, contact_unilateral),
    boolean!(WindowEnabled, window_enabled),
    boolean!(ExplicitSoil, explicit_soil),
];

/// The track's parameter table.
pub const TRACK_PARAMETERS: ParameterTable<TrackParams, TrackParam> = ParameterTable {
    real: REAL_PARAMETERS,
    integer: INTEGER_PARAMETERS,
    boolean: BOOLEAN_PARAMETERS,
};
