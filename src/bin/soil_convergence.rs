//! The soil mesh's effect on the dynamic peaks at the monitoring section,
//! and its cost: a 68.7 kN load moving at 250 km/h over the 60.48 m track
//! of `tests/dynamic_convergence.rs`, intact and over 6.3 m of mud
//! pumping, on soil meshes from the default grading to rows capped at
//! 0.2 m (`mesh.soilMaxHeight`), against a reference with every soil row
//! about 8 times finer and elements half as long (top row 0.025 m,
//! growth 1.5^(1/8), 0.315 m). Prints per mesh its DOFs, the factor's
//! stored values, the median time per step, the four peaks and their
//! departures from the reference.
//!
//! Run with `cargo run --release --bin soil_convergence`.

use std::time::Instant;
use track_subgrade::passage::centred_case;
use track_subgrade::{ModelError, TrackModel, TrackParams, WheelLoad};

const LOAD: f64 = 68.7e3;
const SPEED: f64 = 250.0 / 3.6;
const LENGTH: f64 = 60.48;
const NAMES: [&str; 4] = [
    "slab a m/s2",
    "base a m/s2",
    "subgrade v mm/s",
    "subgrade a m/s2",
];

/// What one passage gives: DOFs, factor values, median ms per step and
/// the peaks of |slab a|, |base a|, |subgrade v| (mm/s), |subgrade a|.
struct Passage {
    dofs: usize,
    factor_values: usize,
    step_ms: f64,
    peaks: [f64; 4],
}

fn passage(p: TrackParams) -> Result<Passage, ModelError> {
    let (dt, section) = (p.dt, p.monitor_x);
    let mut model = TrackModel::new(p)?;
    let x0 = section - 10.0;
    model.equilibrate(&[WheelLoad { x: x0, force: LOAD }])?;
    let steps = (20.0 / SPEED / dt).round() as usize;
    let mut peaks = [0.0f64; 4];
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
            peaks[k] = peaks[k].max(v.abs());
        }
    }
    times.sort_by(f64::total_cmp);
    Ok(Passage {
        dofs: model.dof_count(),
        factor_values: model.factor_nnz(),
        step_ms: 1e3 * times[times.len() / 2],
        peaks,
    })
}

fn main() -> Result<(), ModelError> {
    for mud in [0.0, 6.3] {
        let base = centred_case(LENGTH, mud);
        let reference = passage(TrackParams {
            soil_top_height: 0.025,
            soil_growth: base.soil_growth.powf(0.125),
            element_length: 0.5 * base.element_length,
            ..base.clone()
        })?;
        println!(
            "\n{mud} m of mud pumping; reference: {} DOFs, {:.3} ms per step",
            reference.dofs, reference.step_ms
        );
        print!(
            "{:>18} {:>6} {:>9} {:>8}",
            "soil rows", "DOFs", "factor", "ms/step"
        );
        for name in NAMES {
            print!(" {name:>24}");
        }
        println!();
        let meshes = [
            ("default", base.soil_max_height),
            ("capped 0.6 m", 0.6),
            ("capped 0.4 m", 0.4),
            ("capped 0.3 m", 0.3),
            ("capped 0.2 m", 0.2),
        ];
        for (label, cap) in meshes {
            let run = passage(TrackParams {
                soil_max_height: cap,
                ..base.clone()
            })?;
            print!(
                "{label:>18} {:>6} {:>9} {:>8.3}",
                run.dofs, run.factor_values, run.step_ms
            );
            for (value, exact) in run.peaks.iter().zip(reference.peaks) {
                let departure = 100.0 * (value - exact) / exact;
                print!(" {value:>14.4} ({departure:>+6.2} %)");
            }
            println!();
        }
        print!(
            "{:>18} {:>6} {:>9} {:>8.3}",
            "reference", reference.dofs, reference.factor_values, reference.step_ms
        );
        for value in reference.peaks {
            print!(" {value:>14.4} {:>10}", "");
        }
        println!();
    }
    Ok(())
}
