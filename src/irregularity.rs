//! Random vertical track irregularity from the Chinese ballastless-track
//! spectrum (TB/T 3352-2014), S(f) = A / f^k in mm^2/(1/m), by the spectral
//! representation z(x) = sum sqrt(2 S(f_n) df) cos(2 pi f_n x + phi_n) over
//! wavelengths of 2 to 200 m, with uniformly random phases from a seeded
//! generator so that a run is reproducible.

use crate::splitmix::SplitMix64;

/// Lower band limit, 1/m (200 m wavelength).
pub const F_MIN: f64 = 1.0 / 200.0;
/// Upper band limit, 1/m (2 m wavelength).
pub const F_MAX: f64 = 1.0 / 2.0;

/// The spectrum's pieces S = A / f^k: (upper end of the piece, 1/m; A,
/// mm^2 (1/m)^(k-1); k).
const PIECES: [(f64, f64, f64); 4] = [
    (0.0187, 1.0544e-5, 3.3891),
    (0.0474, 3.5588e-3, 1.9271),
    (0.1533, 1.9784e-2, 1.3643),
    (f64::INFINITY, 3.9488e-4, 3.4516),
];

/// One-sided PSD of the vertical profile at spatial frequency `f` 1/m,
/// mm^2/(1/m).
pub fn spectrum(f: f64) -> f64 {
    let &(_, a, k) = PIECES
        .iter()
        .find(|&&(upper, _, _)| f < upper)
        .unwrap_or(&PIECES[3]);
    a / f.powf(k)
}

/// int S df over [a, b] clipped to the band, mm^2, in closed form piece by
/// piece: a harmonic carries the variance of its whole bin (S(f_n) df
/// alone would overstate the steep low end by about 10 %, and a midpoint
/// rule on the bin errs there by 1e-4).
pub fn integral(a: f64, b: f64) -> f64 {
    let (a, b) = (a.max(F_MIN), b.min(F_MAX));
    let mut lower = 0.0;
    let mut total = 0.0;
    for &(upper, coefficient, k) in &PIECES {
        let (lo, hi) = (a.max(lower), b.min(upper));
        if hi > lo {
            total += coefficient * (hi.powf(1.0 - k) - lo.powf(1.0 - k)) / (1.0 - k);
        }
        lower = upper;
    }
    total
}

/// A generated profile, tabulated along the track.
#[derive(Debug, Clone)]
pub struct Profile {
    spacing: f64,
    values: Vec<f64>,
}

impl Profile {
    /// Table spacing, m: 1/40 of the shortest wavelength, so linear
    /// interpolation errs by under 0.4 % of the amplitude.
    pub const SPACING: f64 = 0.05;

    /// Generates the profile over [0, `length`] m from `seed`. The
    /// frequencies are the harmonics n / P of a period P = max(length,
    /// 200 m), so the components are orthogonal over a period: a profile as
    /// long as P has exactly the spectrum's variance in every band, and the
    /// whole 2-200 m band is present on shorter tracks too.
    pub fn generate(length: f64, seed: u64) -> Profile {
        let period = length.max(1.0 / F_MIN);
        let df = 1.0 / period;
        let first = (F_MIN * period).ceil() as usize;
        let last = (F_MAX * period).floor() as usize;
        let mut rng = SplitMix64(seed);
        let components: Vec<(f64, f64, f64)> = (first..=last)
            .map(|n| {
                let f = n as f64 * df;
                let variance = integral(f - 0.5 * df, f + 0.5 * df);
                let amplitude = 1e-3 * (2.0 * variance).sqrt();
                (
                    amplitude,
                    2.0 * std::f64::consts::PI * f,
                    2.0 * std::f64::consts::PI * rng.next_unit(),
                )
            })
            .collect();
        let points = (length / Self::SPACING).ceil() as usize + 1;
        let values = (0..points)
            .map(|i| {
                let x = i as f64 * Self::SPACING;
                components
                    .iter()
                    .map(|&(a, w, phi)| a * (w * x + phi).cos())
                    .sum()
            })
            .collect();
        Profile {
            spacing: Self::SPACING,
            values,
        }
    }

    /// Irregularity at `x` m, m; 0 outside the table.
    pub fn at(&self, x: f64) -> f64 {
        let s = x / self.spacing;
        if s.is_nan() || s < 0.0 || s > (self.values.len() - 1) as f64 {
            return 0.0;
        }
        let i = (s.floor() as usize).min(self.values.len() - 2);
        let w = s - i as f64;
        self.values[i] * (1.0 - w) + self.values[i + 1] * w
    }

    /// Tabulated values, m, at multiples of [`Profile::SPACING`].
    pub fn values(&self) -> &[f64] {
        &self.values
    }
}
