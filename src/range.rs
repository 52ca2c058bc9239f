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

    /// The range in interval notation, e.g. "(0, inf)". A bound is printed
    /// to [`SHOWN_DIGITS`] significant digits, rounded into the range (a
    /// computed bound such as 2.479999999999997 shows as 2.47999), so
    /// that every value the message shows as valid is valid and a refused
    /// value always lies outside the printed range; more digits are shown
    /// where a narrower range needs them.
    pub fn describe(&self) -> String {
        let (min, max) = (SHOWN_DIGITS..=17)
            .map(|digits| {
                (
                    rounded(self.min, digits, Rounding::Up),
                    rounded(self.max, digits, Rounding::Down),
                )
            })
            .find(|(min, max)| min < max || (min == max && self.min == self.max))
            .unwrap_or((self.min, self.max));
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
            bound(min),
            bound(max),
            if self.max_inclusive { ']' } else { ')' }
        )
    }
}

/// Significant digits a bound is shown to in [`Range::describe`].
pub const SHOWN_DIGITS: i32 = 6;

/// Which way [`rounded`] goes.
#[derive(Clone, Copy)]
enum Rounding {
    Down,
    Up,
}

/// `x` rounded `towards` to `digits` significant decimal digits: the
/// nearest double to a decimal of that many digits, never past `x` in the
/// other direction. Infinities and 0 are kept.
fn rounded(x: f64, digits: i32, towards: Rounding) -> f64 {
    if !x.is_finite() || x == 0.0 {
        return x;
    }
    // 10^p scales x to `digits` digits before the point; powers of ten up
    // to 1e22 are exact, so the scaled value's last digit is the one
    // rounded.
    let p = digits - 1 - x.abs().log10().floor() as i32;
    if !(-22..=22).contains(&p) {
        return x;
    }
    let scale = 10f64.powi(p.abs());
    let (scaled, unscale): (f64, fn(f64, f64) -> f64) = if p >= 0 {
        (x * scale, |k, s| k / s)
    } else {
        (x / scale, |k, s| k * s)
    };
    // The scaled value may be rounded across an integer: of the integers
    // about it, take the one nearest x on the side asked for.
    let k = match towards {
        Rounding::Down => {
            let k = scaled.floor();
            if unscale(k + 1.0, scale) <= x {
                k + 1.0
            } else if unscale(k, scale) > x {
                k - 1.0
            } else {
                k
            }
        }
        Rounding::Up => {
            let k = scaled.ceil();
            if unscale(k - 1.0, scale) >= x {
                k - 1.0
            } else if unscale(k, scale) < x {
                k + 1.0
            } else {
                k
            }
        }
    };
    unscale(k, scale)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The bounds a message prints, parsed back.
    fn printed(range: &Range) -> (f64, f64) {
        let text = range.describe();
        let inner = &text[1..text.len() - 1];
        let (min, max) = inner.split_once(", ").expect("two bounds");
        let parse = |b: &str| match b {
            "inf" => f64::INFINITY,
            "-inf" => f64::NEG_INFINITY,
            _ => b.parse().expect("a number"),
        };
        (parse(min), parse(max))
    }

    #[test]
    fn short_bounds_print_as_written_and_computed_ones_rounded_inwards() {
        assert_eq!(Range::POSITIVE.describe(), "(0, inf)");
        assert_eq!(Range::closed(0.0, 0.005).describe(), "[0, 0.005]");
        assert_eq!(
            Range::closed(-1.5e-9, 2.48).describe(),
            "[-0.0000000015, 2.48]"
        );
        assert_eq!(Range::open_above(20.0, false).describe(), "(20, inf)");
        assert_eq!(
            Range::closed(0.1 + 0.2, 2.479999999999997).describe(),
            "[0.300001, 2.47999]"
        );
        assert_eq!(
            Range::closed(1e-7 / 3.0, 1e11 / 3.0).describe(),
            "[0.0000000333334, 33333300000]"
        );
    }

    #[test]
    fn the_printed_range_lies_within_the_range() {
        let mut rng = crate::splitmix::SplitMix64(7);
        for _ in 0..100_000 {
            let mut value = || {
                let mantissa = rng.next_unit() * 2.0 - 1.0;
                mantissa * 10f64.powi((rng.next_unit() * 40.0) as i32 - 20)
            };
            let (a, b) = (value(), value());
            let range = Range::closed(a.min(b), a.max(b));
            let (min, max) = printed(&range);
            assert!(
                min >= range.min && max <= range.max && min <= max,
                "{range:?} printed {}",
                range.describe()
            );
        }
    }

    #[test]
    fn a_narrow_range_gets_the_digits_it_needs() {
        let range = Range::closed(1.000_000_1, 1.000_000_2);
        assert_eq!(range.describe(), "[1.0000001, 1.0000002]");
        let (min, max) = printed(&range);
        assert!(min <= max);
    }
}
