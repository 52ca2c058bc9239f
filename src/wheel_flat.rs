//! Wheel flats: a rounded flat on a wheel's tread, which lowers the
//! wheel's contact point by 0.5 depth (1 - cos(2 pi s / length)) while the
//! flat, s m past its leading edge, rolls over the rail, once per turn of
//! the wheel. It adds to the track's irregularity under that wheel.

use crate::error::ModelError;
use crate::range::Range;
use std::f64::consts::TAU;

/// Depth range of a flat, m: up to 5 mm, beyond the flats that condemn a
/// wheel (about 1 to 2 mm).
pub const FLAT_DEPTH: Range = Range::closed(0.0, 0.005);

/// Length range of a flat, m: (0, 0.5], well under a wheel's
/// circumference.
pub const FLAT_LENGTH: Range = Range {
    min: 0.0,
    min_inclusive: false,
    max: 0.5,
    max_inclusive: true,
};

/// A value of [`WheelFlats`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FlatField {
    /// [`WheelFlats::length`].
    Length,
    /// [`WheelFlats::x`].
    X,
    /// The depth of wheel i's flat (0-based).
    Depth(usize),
}

impl FlatField {
    /// The parameter's name in the FMUs that solve the contact (the
    /// contact track and the rail-in vehicle).
    pub fn name(self) -> String {
        match self {
            FlatField::Length => "wheel.flat.length".to_owned(),
            FlatField::X => "wheel.flat.x".to_owned(),
            FlatField::Depth(i) => format!("wheel[{}].flat.depth", i + 1),
        }
    }

    /// The parameter's description in those FMUs.
    pub fn description(self) -> String {
        match self {
            FlatField::Length => "Length along the tread of every wheel flat, (0, 0.5] m: a rounded flat lowers the wheel's contact point by 0.5 depth (1 - cos(2 pi s / length)) at s m past its leading edge".to_owned(),
            FlatField::X => "Position of a wheel with a flat when the flat's centre is on the rail; it is there again every wheel circumference (2 pi times the wheel radius) before and after".to_owned(),
            FlatField::Depth(i) => format!("Depth of the flat on wheel {}, [0, 0.005] m (0: no flat)", i + 1),
        }
    }

    /// The parameter's value reference in those FMUs.
    pub fn value_reference(self) -> usize {
        match self {
            FlatField::Length => 1901,
            FlatField::X => 1902,
            FlatField::Depth(i) => 1910 + i,
        }
    }

    /// Every field of `wheels` wheels' flats, in value-reference order.
    pub fn all(wheels: usize) -> impl Iterator<Item = FlatField> {
        [FlatField::Length, FlatField::X]
            .into_iter()
            .chain((0..wheels).map(FlatField::Depth))
    }
}

/// The flats of a set of wheels of one radius: one `length` for all, a
/// depth for each wheel (0: no flat), and the phase: each flat's centre
/// meets the rail where its wheel stands at `x` m, and one circumference
/// before and after that, again and again.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelFlats {
    /// Length of the flats along the tread, m.
    pub length: f64,
    /// Position of a wheel when its flat's centre is on the rail, m.
    pub x: f64,
    /// Depth of each wheel's flat, m (0: none).
    pub depths: Vec<f64>,
}

impl WheelFlats {
    /// Default length of a flat, m: 0.05 m, whose rounded depth on a
    /// 0.43 m wheel (length^2 / (16 radius)) is 0.36 mm.
    pub const DEFAULT_LENGTH: f64 = 0.05;

    /// No flat on any of `wheels` wheels.
    pub fn none(wheels: usize) -> WheelFlats {
        WheelFlats {
            length: Self::DEFAULT_LENGTH,
            x: 0.0,
            depths: vec![0.0; wheels],
        }
    }

    /// The drop of wheel `wheel`'s contact point, m (downward positive, as
    /// the irregularity), with the wheel at `x` m and of `radius` m.
    pub fn drop(&self, wheel: usize, x: f64, radius: f64) -> f64 {
        let depth = self.depths[wheel];
        if depth == 0.0 {
            return 0.0;
        }
        let s = (x - self.x + 0.5 * self.length).rem_euclid(TAU * radius);
        if s <= self.length {
            0.5 * depth * (1.0 - (TAU * s / self.length).cos())
        } else {
            0.0
        }
    }

    /// The value of `field`, m.
    pub fn get(&self, field: FlatField) -> f64 {
        match field {
            FlatField::Length => self.length,
            FlatField::X => self.x,
            FlatField::Depth(i) => self.depths[i],
        }
    }

    /// Sets `field` to `value` m.
    pub fn set(&mut self, field: FlatField, value: f64) {
        match field {
            FlatField::Length => self.length = value,
            FlatField::X => self.x = value,
            FlatField::Depth(i) => self.depths[i] = value,
        }
    }

    /// The refusal of the first value out of its range, naming the
    /// parameter, the value and the range.
    pub fn refusal(&self) -> Option<String> {
        self.error().map(|e| e.to_string())
    }

    /// [`WheelFlats::refusal`] as the model's error.
    pub fn error(&self) -> Option<ModelError> {
        self.invalid()
            .map(|(field, value, valid)| ModelError::InvalidFlat {
                field,
                value,
                valid,
            })
    }

    /// The first value out of its range: which, its value and the range
    /// with its unit.
    pub fn invalid(&self) -> Option<(FlatField, f64, String)> {
        if !FLAT_LENGTH.contains(self.length) {
            let valid = format!("{} m", FLAT_LENGTH.describe());
            return Some((FlatField::Length, self.length, valid));
        }
        if !self.x.is_finite() {
            return Some((FlatField::X, self.x, "a finite number of m".to_owned()));
        }
        self.depths
            .iter()
            .position(|d| !FLAT_DEPTH.contains(*d))
            .map(|i| {
                let valid = format!("{} m", FLAT_DEPTH.describe());
                (FlatField::Depth(i), self.depths[i], valid)
            })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The flat of wheel 2 (0.06 m, 1 mm) on a 0.43 m wheel struck at 21 m:
    /// the rounded profile there and one circumference either side, and
    /// nothing between, nor on the wheels without a flat.
    #[test]
    fn the_flat_comes_round_once_a_turn() {
        let flats = WheelFlats {
            length: 0.06,
            x: 21.0,
            depths: vec![0.0, 1e-3, 0.0],
        };
        let c = TAU * 0.43;
        for turn in [-1.0, 0.0, 1.0, 5.0] {
            let centre = 21.0 + turn * c;
            assert!((flats.drop(1, centre, 0.43) - 1e-3).abs() < 1e-15);
            let quarter = centre - 0.015;
            assert!((flats.drop(1, quarter, 0.43) - 0.5e-3).abs() < 1e-12);
            assert_eq!(flats.drop(1, centre + 0.031, 0.43), 0.0);
            assert_eq!(flats.drop(1, centre + 0.5 * c, 0.43), 0.0);
            assert_eq!(flats.drop(0, centre, 0.43), 0.0);
        }
    }

    #[test]
    fn values_out_of_range_are_named() {
        let mut flats = WheelFlats::none(4);
        assert_eq!(flats.invalid(), None);
        flats.depths[2] = 0.01;
        let named = |f: &WheelFlats| f.invalid().map(|(field, v, _)| (field, v));
        assert_eq!(named(&flats), Some((FlatField::Depth(2), 0.01)));
        flats.length = 0.0;
        assert_eq!(named(&flats), Some((FlatField::Length, 0.0)));
        flats.length = 0.05;
        flats.x = f64::NAN;
        assert!(matches!(named(&flats), Some((FlatField::X, _))));
    }
}
