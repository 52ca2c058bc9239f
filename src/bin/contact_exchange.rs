//! The peak force error of the contact-inside exchange
//! (`track_subgrade::exchange`) against the iterative reference, for
//! solver.dt 2.5e-5, 5e-5 and 1e-4 s, communication steps of 1, 2, 5 and 10
//! internal steps, the car at 250 and 350 km/h over the intact track and
//! over 6.3 m of mud pumping. Prints one row per case, in kN and in % of
//! the static wheel load.
//!
//! Run with `cargo run --release --bin contact_exchange`.

use track_subgrade::exchange::worst_error;
use track_subgrade::vehicle::{VehicleParams, WHEELS};

fn main() {
    let load = VehicleParams::default().weight() / WHEELS as f64;
    println!(
        "{:>9} {:>9} {:>6} {:>6} {:>12} {:>8}",
        "dt s", "h s", "mud m", "km/h", "error kN", "% load"
    );
    for dt in [2.5e-5, 5e-5, 1e-4] {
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
