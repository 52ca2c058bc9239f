//! The wheel–rail contact solved inside the track against its definition:
//! after a step, each force is the Hertz force of the compression left by
//! the rail the step produced (read back from the state, not from the
//! compliance used to solve), and the step equals a plain step under those
//! forces. Both hold to round-off of the Newton solve (its tolerance is
//! 1e-10 of the largest force; asserted to 1e-8, and to 1e-12 of the peak
//! displacement for the state). Both with the bilateral and with the
//! unilateral base-subgrade contact, whose forces the track solves with
//! the wheels' in every substep, and with the subgrade integrated
//! implicitly and explicitly.

use track_subgrade::model::ContactWheel;
use track_subgrade::params::MudPumping;
use track_subgrade::vehicle::{hertz_force, VehicleParams};
use track_subgrade::{TrackModel, TrackParams, WheelLoad};

const CENTRE: f64 = 30.24 + 2.52;

/// (unilateral base-subgrade contact, explicit soil) of every case.
const CASES: [(bool, bool); 4] = [(false, false), (true, false), (false, true), (true, true)];

fn model(unilateral: bool, explicit_soil: bool) -> TrackModel {
    let p = TrackParams {
        track_length: 60.48,
        monitor_x: CENTRE,
        mud_pumping: MudPumping {
            start: CENTRE - 3.15,
            length: 6.3,
            ..TrackParams::default().mud_pumping
        },
        irregularity_enabled: true,
        contact_unilateral: unilateral,
        explicit_soil,
        ..TrackParams::default()
    };
    TrackModel::new(p).expect("valid parameters")
}

fn hertz() -> f64 {
    VehicleParams::default().hertz_coefficient()
}

/// Wheels pressed about 0.8 mm down, one lifted well clear of the rail.
fn wheels(t: f64) -> Vec<ContactWheel> {
    [(-1.3, 8.2e-4), (1.2, 7.9e-4), (3.9, 8.0e-4), (-6.0, -1e-3)]
        .iter()
        .map(|&(dx, z)| ContactWheel {
            x: CENTRE + dx + 69.4 * t,
            wheel_z: z,
        })
        .collect()
}

fn assert_hertz(m: &TrackModel, w: &[ContactWheel], f: &[f64]) {
    let largest = f.iter().fold(0.0f64, |a, &b| a.max(b));
    assert!(largest > 10e3, "forces {f:?} N");
    for (w, &f) in w.iter().zip(f) {
        let dz = w.wheel_z - m.rail_displacement(w.x) - m.irregularity(w.x);
        let h = hertz_force(dz, hertz());
        assert!(
            (f - h).abs() <= 1e-8 * largest,
            "F = {f} N, Hertz of the rail gives {h} N"
        );
    }
}

#[test]
fn static_contact_forces_are_hertz_of_the_static_rail() {
    for (unilateral, explicit_soil) in CASES {
        let mut m = model(unilateral, explicit_soil);
        let w = wheels(0.0);
        let mut f = vec![0.0; 4];
        m.equilibrate_with_contact(&w, hertz(), &mut f)
            .expect("static");
        assert_hertz(&m, &w, &f);
        assert_eq!(f[3], 0.0, "the lifted wheel");
        if unilateral {
            assert!(m.section().lifted_length > 0.0);
        }
    }
}

#[test]
fn a_contact_step_is_hertz_of_its_own_rail_and_a_force_step() {
    for (unilateral, explicit_soil) in CASES {
        contact_steps_are_hertz_and_force_steps(unilateral, explicit_soil);
    }
}

fn contact_steps_are_hertz_and_force_steps(unilateral: bool, explicit_soil: bool) {
    let mut m = model(unilateral, explicit_soil);
    let mut f = vec![0.0; 4];
    m.equilibrate_with_contact(&wheels(0.0), hertz(), &mut f)
        .expect("static");
    let dt = 1e-4;
    for k in 1..=20 {
        let w = wheels(k as f64 * dt);
        let before = m.state();
        m.step_with_contact(dt, &w, hertz(), &mut f)
            .expect("contact step");
        assert_hertz(&m, &w, &f);
        let contact = m.state();
        m.restore(&before).expect("restore");
        let loads: Vec<WheelLoad> = w
            .iter()
            .zip(&f)
            .map(|(w, &force)| WheelLoad { x: w.x, force })
            .collect();
        m.step(dt, &loads).expect("force step");
        let plain = m.state();
        let peak = plain
            .displacement
            .iter()
            .fold(0.0f64, |a, &b| a.max(b.abs()));
        for (a, b) in contact.displacement.iter().zip(&plain.displacement) {
            assert!((a - b).abs() <= 1e-12 * peak.max(1e-3), "{a} vs {b}");
        }
        assert_eq!(contact.time, plain.time);
    }
}
