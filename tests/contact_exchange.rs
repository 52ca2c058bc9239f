//! The contact-inside exchange of `track_subgrade::exchange` (a fixed-step
//! master's Jacobi or Gauss–Seidel exchange between the track with the wheel–rail contact
//! inside and a force-driven vehicle) against the iterative reference, at
//! the default solver.dt = h = 1e-4 s: the car at 250 and 350 km/h with
//! irregularity over the intact track and over 6.3 m of mud pumping.
//! Asserted, the accuracy asked of a scheme for fixed-step masters: the
//! largest force error at any communication point under 1 % of the static
//! wheel load. Plain force
//! exchange at this step diverges (docs/coupling.md).

use track_subgrade::exchange::{worst_error, Exchange};
use track_subgrade::vehicle::{VehicleParams, WHEELS};

/// Every case under `exchange`, each against its iterative reference.
fn stays_within_one_percent_of_the_reference(exchange: Exchange) {
    let load = VehicleParams::default().weight() / WHEELS as f64;
    for (mud, kmh) in [(0.0, 250.0), (6.3, 250.0), (0.0, 350.0), (6.3, 350.0)] {
        let error = worst_error(mud, kmh, exchange, 1e-4, 1e-4).expect("runs");
        println!(
            "{exchange:?}, mud {mud} m, {kmh} km/h: largest force error {:.3} kN",
            error / 1e3
        );
        assert!(
            error < 0.01 * load,
            "{exchange:?}, mud {mud} m, {kmh} km/h: {error:.0} N off the iterative reference"
        );
    }
}

// One test per exchange, so that the test threads share the cases.
#[test]
fn the_jacobi_contact_inside_exchange_stays_within_one_percent_of_the_reference() {
    stays_within_one_percent_of_the_reference(Exchange::Jacobi);
}

#[test]
fn the_gauss_seidel_contact_inside_exchange_stays_within_one_percent_of_the_reference() {
    stays_within_one_percent_of_the_reference(Exchange::GaussSeidel);
}
