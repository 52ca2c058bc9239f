//! The stability map of a fixed-step master's exchange between track and
//! vehicle (`track_subgrade::exchange`): plain force exchange, force
//! exchange with the vehicle's contact corrected by the track's compliance,
//! and the contact inside the track, Jacobi and Gauss–Seidel, internal steps
//! solver.dt = 2.5e-5, 5e-5 and 1e-4 s, communication steps h = dt, 2 dt,
//! 5 dt, 10 dt and 1e-3 s; the car with irregularity over the intact track
//! and over 6.3 m of mud pumping at 250 and 350 km/h, 20 m of travel. Each
//! cell: the errors of the peak wheel force and of the peak rail
//! displacement under the wheels against the iterative reference at the
//! same internal step, in %, and the largest force error at any
//! communication point in % of the static wheel load; "unstable (that
//! error)" where it exceeds the static load, "diverged" where the run left
//! physical bounds or its solver failed.
//!
//! Run with `cargo run --release --bin stability_map [-- dt ...]` (solver.dt
//! values in s, default all three; about 25 minutes on 2 cores for all).

use track_subgrade::exchange::{compare, exchanged, reference, Case, Coupling, Exchange};
use track_subgrade::vehicle::{VehicleParams, WHEELS};

const CASES: [Case; 4] = [
    Case {
        mud: 0.0,
        kmh: 250.0,
        travel: 20.0,
    },
    Case {
        mud: 6.3,
        kmh: 250.0,
        travel: 20.0,
    },
    Case {
        mud: 0.0,
        kmh: 350.0,
        travel: 20.0,
    },
    Case {
        mud: 6.3,
        kmh: 350.0,
        travel: 20.0,
    },
];

/// Communication steps as multiples of dt: dt, 2 dt, 5 dt, 10 dt and
/// 1e-3 s (skipped where it is one of the others).
fn multiples(dt: f64) -> Vec<usize> {
    let mut m = vec![1, 2, 5, 10];
    let millisecond = (1e-3 / dt).round() as usize;
    if !m.contains(&millisecond) {
        m.push(millisecond);
    }
    m
}

/// One row of cells for `coupling`, `exchange`, dt and h = `k` dt.
fn row(
    dt: f64,
    k: usize,
    coupling: Coupling,
    exchange: Exchange,
    references: &[track_subgrade::exchange::Series],
) -> String {
    let load = VehicleParams::default().weight() / WHEELS as f64;
    let cells: Vec<String> = std::thread::scope(|scope| {
        let handles: Vec<_> = CASES
            .iter()
            .zip(references)
            .map(|(case, reference)| {
                scope.spawn(move || {
                    match exchanged(case, coupling, exchange, dt, k as f64 * dt)
                        .ok()
                        .and_then(|run| compare(&run, reference, k))
                    {
                        Some(c) if c.worst_force > load => {
                            format!("unstable ({:.0} %)", 100.0 * c.worst_force / load)
                        }
                        Some(c) => format!(
                            "{:.3} / {:.3} / {:.2}",
                            100.0 * c.peak_force,
                            100.0 * c.peak_rail,
                            100.0 * c.worst_force / load
                        ),
                        None => "diverged".to_owned(),
                    }
                })
            })
            .collect();
        handles
            .into_iter()
            .map(|h| h.join().unwrap_or_else(|_| "panicked".to_owned()))
            .collect()
    });
    let coupling = match coupling {
        Coupling::Force => "force",
        Coupling::ComplianceCorrected => "compliance-corrected",
        Coupling::ContactInside => "contact inside",
    };
    let exchange = match exchange {
        Exchange::Jacobi => "Jacobi",
        Exchange::GaussSeidel => "Gauss–Seidel",
    };
    format!(
        "| {coupling} | {exchange} | {:e} s ({k} dt) | {} |",
        k as f64 * dt,
        cells.join(" | ")
    )
}

fn main() {
    let steps: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("solver.dt in s"))
        .collect();
    let steps = if steps.is_empty() {
        vec![2.5e-5, 5e-5, 1e-4]
    } else {
        steps
    };
    println!("cells: peak force error % / peak rail displacement error % / worst force error % of the static load");
    for dt in steps {
        let references: Vec<_> = std::thread::scope(|scope| {
            let handles: Vec<_> = CASES
                .iter()
                .map(|case| scope.spawn(move || reference(case, dt)))
                .collect();
            handles
                .into_iter()
                .map(|h| h.join().expect("reference thread").expect("reference run"))
                .collect()
        });
        println!("\nsolver.dt = {dt:e} s\n");
        println!("| coupling | exchange | h | intact, 250 km/h | 6.3 m, 250 km/h | intact, 350 km/h | 6.3 m, 350 km/h |");
        println!("|---|---|---|---|---|---|---|");
        for coupling in [
            Coupling::Force,
            Coupling::ComplianceCorrected,
            Coupling::ContactInside,
        ] {
            for exchange in [Exchange::Jacobi, Exchange::GaussSeidel] {
                for k in multiples(dt) {
                    println!("{}", row(dt, k, coupling, exchange, &references));
                }
            }
        }
    }
}
