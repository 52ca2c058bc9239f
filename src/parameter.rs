//! The one parameter-table mechanism of the physics, used by the track
//! ([`crate::params::TRACK_PARAMETERS`]) and by the vehicle run
//! ([`crate::vehicle_settings::VEHICLE_RUN`] and
//! [`crate::vehicle_settings::VEHICLE_DATA`]): per parameter its key,
//! SI unit, valid range and field access. The FMI variable tables, the
//! serialized states and the range checks all read it.

pub use crate::range::Range;

use crate::error::{ModelError, Valid};
use crate::param_keys::Param;

/// A Real parameter of the settings `P`, keyed by `K`.
pub struct RealParameter<P, K> {
    /// Which parameter.
    pub key: K,
    /// SI unit.
    pub unit: &'static str,
    /// Valid values, before the cross-checks between parameters.
    pub range: Range,
    /// Reads the field.
    pub get: fn(&P) -> f64,
    /// Writes the field.
    pub set: fn(&mut P, f64),
}

/// An Integer parameter of the settings `P`, keyed by `K`.
pub struct IntegerParameter<P, K> {
    /// Which parameter.
    pub key: K,
    /// Smallest valid value.
    pub min: i32,
    /// Largest valid value.
    pub max: i32,
    /// Reads the field.
    pub get: fn(&P) -> i32,
    /// Writes the field.
    pub set: fn(&mut P, i32),
}

/// A Boolean parameter of the settings `P`, keyed by `K`.
pub struct BooleanParameter<P, K> {
    /// Which parameter.
    pub key: K,
    /// Reads the field.
    pub get: fn(&P) -> bool,
    /// Writes the field.
    pub set: fn(&mut P, bool),
}

/// Every parameter of the settings `P`, by base type, each list in the
/// order of the FMU's value references.
pub struct ParameterTable<P: 'static, K: 'static> {
    /// Real parameters.
    pub real: &'static [RealParameter<P, K>],
    /// Integer parameters.
    pub integer: &'static [IntegerParameter<P, K>],
    /// Boolean parameters.
    pub boolean: &'static [BooleanParameter<P, K>],
}

impl<P, K: Copy + Into<Param>> ParameterTable<P, K> {
    /// Checks every parameter against its own range; the first violation
    /// is returned.
    pub fn check_ranges(&self, settings: &P) -> Result<(), ModelError> {
        for p in self.real {
            let value = (p.get)(settings);
            if !p.range.contains(value) {
                return Err(ModelError::InvalidParameter {
                    param: p.key.into(),
                    value,
                    valid: Valid::Range(p.range, p.unit),
                });
            }
        }
        for p in self.integer {
            let value = (p.get)(settings);
            if value < p.min || value > p.max {
                return Err(ModelError::InvalidParameter {
                    param: p.key.into(),
                    value: f64::from(value),
                    valid: Valid::Range(Range::closed(f64::from(p.min), f64::from(p.max)), ""),
                });
            }
        }
        Ok(())
    }
}
