//! The valid range of a numeric parameter, in interval notation.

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
    /// (0, inf).
    pub const POSITIVE: Range = Range::open_above(0.0, false);
    /// [0, inf).
    pub const NON_NEGATIVE: Range = Range::open_above(0.0, true);
    /// [0, 0.5): Poisson's ratio of a stable isotropic solid.
    pub const POISSON: Range = Range {
        min: 0.0,
        min_inclusive: true,
        max: 0.5,
        max_inclusive: false,
    };
    /// [0, 1].
    pub const FRACTION: Range = Range::closed(0.0, 1.0);
    /// (-inf, inf): any finite value.
    pub const FINITE: Range = Range {
        min: f64::NEG_INFINITY,
        min_inclusive: false,
        max: f64::INFINITY,
        max_inclusive: false,
    };

    /// [min, inf) or (min, inf).
    pub const fn open_above(min: f64, min_inclusive: bool) -> Range {
        Range {
            min,
            min_inclusive,
            max: f64::INFINITY,
            max_inclusive: false,
        }
    }

    /// [min, max].
    pub const fn closed(min: f64, max: f64) -> Range {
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
        let bound = |x: f64| {
            if x.is_infinite() {
                if x > 0.0 { "inf" } else { "-inf" }.to_owned()
            } else {
                x.to_string()
            }
        };
        format!(
            "{}{}, {}{}",
            if self.min_inclusive { '[' } else { '(' },
            bound(self.min),
            bound(self.max),
            if self.max_inclusive { ']' } else { ')' }
        )
    }
}
