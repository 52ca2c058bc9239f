//! The peak force error of the contact-inside exchange
//! (`track_subgrade::exchange`) against the iterative reference, for
//! communication steps of 1, 2, 5 and 10 internal steps, the car at 250 and
//! 350 km/h over the intact track and over 6.3 m of mud pumping. Prints one
//! row per case, in kN and in % of the static wheel load.
//!
//! Run with `cargo run --release --bin contact_exchange [-- dt ...]`
//! (solver.dt in s, default 1e-4; each 1e-4 s case takes some 20 s, a
//! 2.5e-5 s case some minutes, for the reference's iterations).

use track_subgrade::exchange::worst_error;
use track_subgrade::vehicle::{VehicleParams, WHEELS};

fn main() {
    let load = VehicleParams::default().weight() / WHEELS as f64;
    println!(
        "{:>9} {:>9} {:>6} {:>6} {:>12} {:>8}",
        "dt s", "h s", "mud m", "km/h", "error kN", "% load"
    );
    let steps: Vec<f64> = std::env::args()
        .skip(1)
        .map(|a| a.parse().expect("solver.dt in s"))
        .collect();
    let steps = if steps.is_empty() { vec![1e-4] } else { steps };
    for dt in steps {
        for substeps in [1.0, 2.0, 5.0, 10.0] {
            for (mud, kmh) in [(0.0, 250.0), (6.3, 250.0), (0.0, 350.0), (6.3, 350.0)] {
                let h = substeps * dt;
                match worst_error(mud, kmh, dt, h) {
                    Ok(e) => println!(
                        "{dt:>9.1e} {h:>9.1e} {mud:>6.1} {kmh:>6.0} {:>12.3} {:>8.2}",
                        e / 1e3,
                        100.0 * e / load
                    ),
                    Err(e) => println!("{dt:>9.1e} {h:>9.1e} {mud:>6.1} {kmh:>6.0} failed: {e}"),
                }
            }
        }
    }
}
