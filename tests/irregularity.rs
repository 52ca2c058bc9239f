//! The track irregularity generator against its spectrum (TB/T 3352-2014):
//! RMS over wavelengths of 2 to 200 m, band energies of the periodogram of a
//! generated profile, and reproducibility by seed.

use std::f64::consts::PI;
use track_subgrade::irregularity::{spectrum, Profile, F_MAX, F_MIN};

/// int S df over [a, b] clipped to the 2-200 m band, mm^2, by a fine
/// midpoint rule (independent of the generator's own bin integral).
fn band_variance(a: f64, b: f64) -> f64 {
    let (a, b) = (a.max(F_MIN), b.min(F_MAX));
    let n = 20_000;
    let h = (b - a) / n as f64;
    (0..n)
        .map(|i| spectrum(a + (i as f64 + 0.5) * h))
        .sum::<f64>()
        * h
}

#[test]
fn rms_matches_the_spectrum() {
    let expected = band_variance(F_MIN, F_MAX).sqrt();
    assert!(
        (expected - 1.22).abs() < 0.005,
        "spectrum RMS {expected} mm"
    );
    let profile = Profile::generate(2000.0, 7);
    // One period: the last table point repeats the first.
    let v = &profile.values()[..profile.values().len() - 1];
    let rms = 1e3 * (v.iter().map(|z| z * z).sum::<f64>() / v.len() as f64).sqrt();
    println!("RMS: profile {rms:.4} mm, spectrum {expected:.4} mm");
    // 0.5 % (the issue asks 10 %): over one period the harmonics are
    // orthogonal and carry their bins' variance, so the RMS is exact but for
    // the two quadratures.
    assert!((rms - expected).abs() < 0.005 * expected);
}

#[test]
fn periodogram_band_energies_match_the_spectrum() {
    let length = 2000.0;
    let profile = Profile::generate(length, 11);
    let values = profile.values();
    let z: Vec<f64> = values[..values.len() - 1].iter().map(|v| 1e3 * v).collect();
    let n = z.len();
    let dx = Profile::SPACING;
    let record = n as f64 * dx;
    let df = 1.0 / record;
    // One-sided periodogram at DFT bin k: 2 dx / n |sum z e^(-i 2 pi k m / n)|^2.
    let periodogram = |k: usize| {
        let (mut re, mut im) = (0.0, 0.0);
        for (m, zm) in z.iter().enumerate() {
            let phase = 2.0 * PI * (k * m % n) as f64 / n as f64;
            re += zm * phase.cos();
            im -= zm * phase.sin();
        }
        2.0 * dx / n as f64 * (re * re + im * im)
    };
    // Eight bands, a factor of 1.78 wide each, across 2 to 200 m.
    let edges: Vec<f64> = (0..=8)
        .map(|i| F_MIN * (F_MAX / F_MIN).powf(i as f64 / 8.0))
        .collect();
    for pair in edges.windows(2) {
        let (k0, k1) = (
            (pair[0] / df).ceil() as usize,
            (pair[1] / df).floor() as usize,
        );
        let measured: f64 = (k0..=k1).map(periodogram).sum::<f64>() * df;
        let expected = band_variance((k0 as f64 - 0.5) * df, (k1 as f64 + 0.5) * df);
        let error = (measured - expected).abs() / expected;
        println!(
            "band {:.4}-{:.4} 1/m: periodogram {measured:.4e}, spectrum {expected:.4e} mm^2 ({:.1} %)",
            pair[0], pair[1], 100.0 * error
        );
        // 0.5 % (the issue asks 10 %): harmonics fall on the DFT bins and
        // carry their bins' variance, so the energies agree to the quadratures.
        assert!(error < 0.005);
    }
}

#[test]
fn same_seed_same_profile() {
    let a = Profile::generate(500.0, 3);
    let b = Profile::generate(500.0, 3);
    let c = Profile::generate(500.0, 4);
    assert_eq!(a.values(), b.values());
    assert_ne!(a.values(), c.values());
    assert_eq!(a.at(123.456), b.at(123.456));
}
