//! The soil mesh's effect on the dynamic peaks at the monitoring section,
//! and its cost: a 68.7 kN load moving at 250 km/h over the 60.48 m track
//! of `tests/dynamic_convergence.rs`, intact and over 6.3 m of mud
//! pumping, on soil meshes from the default grading to rows capped at
//! 0.2 m (`mesh.soilMaxHeight`), against a reference with every soil row
//! 6 to 18 times finer and elements half as long (top row 0.025 m,
//! growth 1.5^(1/8), none taller than 0.1 m, 0.315 m). Prints per mesh
//! its DOFs, the factor's stored values, the median time per step, the
//! four peaks and their departures from the reference; then the same for
//! the part of each record below [`LOW_PASS`] Hz, which leaves out the
//! rail's fastener passing (110 Hz at 0.63 m spacing) and what it sets
//! ringing in the soil. The default, 0.3 and 0.2 m meshes and the
//! reference's own run again with the subgrade integrated explicitly
//! (`explicit_soil`, lumped soil mass).
//!
//! Then the depth at which the spring-dashpot bottom
//! (`boundary.bottomAbsorbing`) cuts deeper ground: the same passages
//! with the ground 5.7, 15.7 and 20.7 m deep over the bottom's virtual
//! depth of the rest, the two always [`GROUND`] m together (so the
//! static column below stays the same), against the bottom 24.7 m down;
//! rows no taller than 0.3 m at every depth, `subgrade.width` the 20.745
//! m calibrated for 15.7 m of ground (`bottom_calibration`).
//!
//! Run with `cargo run --release --bin soil_convergence`.

use std::time::Instant;
use track_subgrade::passage::centred_case;
use track_subgrade::{ModelError, TrackModel, TrackParams, WheelLoad};

const LOAD: f64 = 68.7e3;
const SPEED: f64 = 250.0 / 3.6;
const LENGTH: f64 = 60.48;
/// Ground depth plus the bottom's virtual depth in the bottom tables, m.
const GROUND: f64 = 25.7;
/// Upper end of the band of the second table, Hz.
const LOW_PASS: f64 = 100.0;
const NAMES: [&str; 4] = [
    "slab a m/s2",
    "base a m/s2",
    "subgrade v mm/s",
    "subgrade a m/s2",
];

/// What one passage gives: DOFs, factor values, median ms per step and
/// the peaks of |slab a|, |base a|, |subgrade v| (mm/s), |subgrade a|,
/// of the whole records and of their parts below [`LOW_PASS`] Hz.
struct Passage {
    dofs: usize,
    factor_values: usize,
    step_ms: f64,
    peaks: [f64; 4],
    low_passed: [f64; 4],
}

/// The largest magnitude of `record` (sampled every `dt` s) cut to its
/// Fourier series below `cutoff` Hz. The records start and end with the
/// load 10 m from the section, where the motion there has died down, so
/// the series' periodic extension adds no jump.
fn low_passed_peak(record: &[f64], dt: f64, cutoff: f64) -> f64 {
    let n = record.len();
    let harmonics = (cutoff * n as f64 * dt).floor() as usize;
    let angle = |k: usize, j: usize| 2.0 * std::f64::consts::PI * ((k * j) % n) as f64 / n as f64;
    let coefficients: Vec<(f64, f64)> = (0..=harmonics)
        .map(|k| {
            record
                .iter()
                .enumerate()
                .fold((0.0, 0.0), |(re, im), (j, x)| {
                    (re + x * angle(k, j).cos(), im - x * angle(k, j).sin())
                })
        })
        .collect();
    (0..n)
        .map(|j| {
            let sum: f64 = coefficients
                .iter()
                .enumerate()
                .map(|(k, &(re, im))| {
                    let weight = if k == 0 { 1.0 } else { 2.0 };
                    weight * (re * angle(k, j).cos() - im * angle(k, j).sin())
                })
                .sum();
            (sum / n as f64).abs()
        })
        .fold(0.0, f64::max)
}

fn passage(p: TrackParams) -> Result<Passage, ModelError> {
    let (dt, section) = (p.dt, p.monitor_x);
    let mut model = TrackModel::new(p)?;
    let x0 = section - 10.0;
    model.equilibrate(&[WheelLoad { x: x0, force: LOAD }])?;
    let steps = (20.0 / SPEED / dt).round() as usize;
    let mut records: [Vec<f64>; 4] = std::array::from_fn(|_| Vec::with_capacity(steps));
    let mut times = Vec::with_capacity(steps);
    for n in 1..=steps {
        let x = x0 + SPEED * dt * n as f64;
        let t = Instant::now();
        model.step(dt, &[WheelLoad { x, force: LOAD }])?;
        times.push(t.elapsed().as_secs_f64());
        let s = model.section();
        for (k, v) in [s.slab_a, s.base_a, 1e3 * s.subgrade_v, s.subgrade_a]
            .into_iter()
            .enumerate()
        {
            records[k].push(v);
        }
    }
    times.sort_by(f64::total_cmp);
    Ok(Passage {
        dofs: model.dof_count(),
        factor_values: model.factor_nnz(),
        step_ms: 1e3 * times[times.len() / 2],
        peaks: std::array::from_fn(|k| records[k].iter().fold(0.0, |m, v| v.abs().max(m))),
        low_passed: std::array::from_fn(|k| low_passed_peak(&records[k], dt, LOW_PASS)),
    })
}

/// One table: per mesh its size and cost and the chosen peaks with their
/// departures from the reference's, then the reference's.
fn table(
    title: &str,
    runs: &[(&str, Passage)],
    reference: &Passage,
    peaks: fn(&Passage) -> [f64; 4],
) {
    println!("{title}");
    print!(
        "{:>20} {:>6} {:>9} {:>8}",
        "soil rows", "DOFs", "factor", "ms/step"
    );
    for name in NAMES {
        print!(" {name:>24}");
    }
    println!();
    let row = |label: &str, run: &Passage| {
        print!(
            "{label:>20} {:>6} {:>9} {:>8.3}",
            run.dofs, run.factor_values, run.step_ms
        );
    };
    for (label, run) in runs {
        row(label, run);
        for (value, exact) in peaks(run).iter().zip(peaks(reference)) {
            let departure = 100.0 * (value - exact) / exact;
            print!(" {value:>14.4} ({departure:>+6.2} %)");
        }
        println!();
    }
    row("reference", reference);
    for value in peaks(reference) {
        print!(" {value:>14.4} {:>10}", "");
    }
    println!();
}

fn main() -> Result<(), ModelError> {
    for mud in [0.0, 6.3] {
        let base = centred_case(LENGTH, mud);
        let reference_mesh = TrackParams {
            soil_top_height: 0.025,
            soil_growth: base.soil_growth.powf(0.125),
            soil_max_height: 0.1,
            element_length: 0.5 * base.element_length,
            ..base.clone()
        };
        let reference = passage(reference_mesh.clone())?;
        let meshes = [
            ("default", base.soil_max_height, false),
            ("capped 0.6 m", 0.6, false),
            ("capped 0.4 m", 0.4, false),
            ("capped 0.3 m", 0.3, false),
            ("capped 0.2 m", 0.2, false),
            ("default, explicit", base.soil_max_height, true),
            ("0.3 m, explicit", 0.3, true),
            ("0.2 m, explicit", 0.2, true),
        ];
        let mut runs = Vec::new();
        for (label, cap, explicit_soil) in meshes {
            let run = passage(TrackParams {
                soil_max_height: cap,
                explicit_soil,
                ..base.clone()
            })?;
            runs.push((label, run));
        }
        let lumped_reference = passage(TrackParams {
            explicit_soil: true,
            ..reference_mesh
        })?;
        runs.push(("reference, explicit", lumped_reference));
        println!("\n{mud} m of mud pumping");
        table("peaks", &runs, &reference, |r| r.peaks);
        table(
            &format!("peaks of the records below {LOW_PASS} Hz"),
            &runs,
            &reference,
            |r| r.low_passed,
        );
        let cut = |depth: f64| {
            let layers = base.upper.thickness + base.bottom.thickness;
            passage(TrackParams {
                bottom_absorbing: true,
                boundary_depth: GROUND - depth,
                subgrade_width: 20.745,
                soil_max_height: 0.3,
                body: track_subgrade::params::Continuum {
                    thickness: depth - layers,
                    ..base.body
                },
                ..base.clone()
            })
        };
        let deepest = cut(24.7)?;
        let mut cuts = Vec::new();
        for (label, depth) in [
            ("bottom 5.7 m down", 5.7),
            ("15.7 m", 15.7),
            ("20.7 m", 20.7),
        ] {
            cuts.push((label, cut(depth)?));
        }
        table(
            &format!(
                "spring-dashpot bottom, against it 24.7 m down ({GROUND} m with its virtual depth)"
            ),
            &cuts,
            &deepest,
            |r| r.peaks,
        );
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::low_passed_peak;

    /// Of 2 mm at 50 Hz and 5 mm at 200 Hz over whole periods, the part
    /// below 100 Hz peaks at 2 mm (to round-off of the sums).
    #[test]
    fn the_low_pass_keeps_the_harmonics_below_the_cut_only() {
        let dt = 1e-4;
        let record: Vec<f64> = (0..2000)
            .map(|j| {
                let t = j as f64 * dt;
                let w = 2.0 * std::f64::consts::PI * t;
                2e-3 * (50.0 * w).cos() + 5e-3 * (200.0 * w).sin()
            })
            .collect();
        let peak = low_passed_peak(&record, dt, 100.0);
        assert!((peak - 2e-3).abs() < 1e-12, "{peak}");
    }
}
