//! Weld dips of the line file: the profile the wheels see, and a car that
//! follows a dip when it passes slowly.
//!
//! - The irregularity of a track, and of a line on a moving window, is the
//!   cosine dip written out here, 0.5 D (1 - cos(2 pi s / L)), to 1e-15 m:
//!   the same formula evaluated twice differs by round-off only.
//! - At 5 km/h the leading wheel crosses a 1 m, 0.3 mm dip in 0.72 s, slow
//!   against the wheelset's and bogie's modes (above 5 Hz), so it follows
//!   the rail top: its displacement against the same run without the dip
//!   is the dip's depth under it. What departs from that is the change of
//!   the rail's and the contact's deflection under the change of the wheel
//!   force, which the primary suspension bounds at about its stiffness
//!   times the depth, some hundreds of newtons, about 1 % of the depth at
//!   1.1e-8 m/N. The tolerance, 3 % of the depth, was set from that before
//!   the run.
//! - A dip off the track or of a depth out of range is refused by file,
//!   line and field.

use track_subgrade::coupled::Coupled;
use track_subgrade::line::{LineTrack, WindowSettings};
use track_subgrade::line_file;
use track_subgrade::params::MudPumping;
use track_subgrade::vehicle::VehicleParams;
use track_subgrade::{ModelError, TrackModel, TrackParams};

const CENTRE: f64 = 50.4;
const LENGTH: f64 = 1.0;
const DEPTH: f64 = 3e-4;

/// The dip written out: depth at `x` m of the dip at `CENTRE`.
fn dip(x: f64) -> f64 {
    let s = x - (CENTRE - 0.5 * LENGTH);
    if (0.0..=LENGTH).contains(&s) {
        0.5 * DEPTH * (1.0 - (2.0 * std::f64::consts::PI * s / LENGTH).cos())
    } else {
        0.0
    }
}

/// Intact 100.8 m of track (or a line of `length` m), with the dip from a
/// line file or without it.
fn track(length: f64, with_dip: bool) -> TrackParams {
    let mut p = TrackParams {
        track_length: length,
        monitor_x: 47.88,
        mud_pumping: MudPumping {
            start: 47.88,
            length: 0.0,
            ..TrackParams::default().mud_pumping
        },
        ..TrackParams::default()
    };
    if with_dip {
        let text = format!("line-file 1\nweld_dip x={CENTRE} length={LENGTH} depth={DEPTH}\n");
        p.features = line_file::parse(&text, "dip.txt").expect("a valid file");
    }
    p
}

#[test]
fn the_profile_is_the_cosine_dip_on_a_track_and_on_a_window() {
    let fixed = TrackModel::new(track(100.8, true)).unwrap();
    let line = LineTrack::new(TrackParams {
        window_enabled: true,
        window: WindowSettings {
            length: 100.8,
            rear_margin: 30.0,
            front_margin: 30.0,
            ..WindowSettings::default()
        },
        ..track(1008.0, true)
    })
    .unwrap();
    let mut worst = 0.0f64;
    for k in 0..=400 {
        let x = CENTRE - 1.0 + k as f64 * 0.005;
        worst = worst.max((fixed.irregularity(x) - dip(x)).abs());
        worst = worst.max((line.irregularity(x) - dip(x)).abs());
    }
    println!("largest departure from the cosine dip: {worst:e} m");
    assert!(worst <= 1e-15, "{worst:e} m");
    assert_eq!(fixed.irregularity(CENTRE), DEPTH);
}

#[test]
fn a_car_passing_slowly_follows_the_dip() {
    let speed = 5.0 / 3.6;
    let dt = 5e-4;
    let vehicle = VehicleParams::default();
    let lead = vehicle.wheel_offsets()[0];
    // The leading wheel from 0.5 m before the dip to 0.5 m past it.
    let start = CENTRE - LENGTH - lead;
    let steps = (2.0 * LENGTH / speed / dt).round() as usize;
    let run = |with_dip: bool| {
        let p = TrackParams {
            dt,
            ..track(100.8, with_dip)
        };
        let model = TrackModel::new(p).unwrap();
        let mut car = Coupled::new(model, vehicle.clone(), speed, start).unwrap();
        (0..steps)
            .map(|_| {
                let s = car.step().unwrap();
                (s.wheel_x[0], s.wheel_z[0])
            })
            .collect::<Vec<_>>()
    };
    let (dipped, smooth) = (run(true), run(false));
    let mut worst = 0.0f64;
    for ((x, z), (_, z0)) in dipped.iter().zip(&smooth) {
        worst = worst.max((z - z0 - dip(*x)).abs());
    }
    println!(
        "leading wheel against the dip: largest departure {worst:.3e} m, {:.2} % of the depth",
        100.0 * worst / DEPTH
    );
    assert!(worst <= 0.03 * DEPTH, "{worst:e} m against {DEPTH} m");
}

#[test]
fn a_dip_off_the_track_or_too_deep_is_refused() {
    for (line, field) in [
        ("weld_dip x=100.5 length=1 depth=0.0003", "x"),
        ("weld_dip x=50 length=1 depth=0.02", "depth"),
        ("weld_dip x=50 length=0 depth=0.0003", "length"),
    ] {
        let text = format!("line-file 1\n{line}\n");
        let p = TrackParams {
            features: line_file::parse(&text, "dips.txt").unwrap(),
            ..track(100.8, false)
        };
        match TrackModel::new(p) {
            Err(ModelError::InvalidFeature {
                origin, field: f, ..
            }) => {
                assert_eq!(
                    (origin.file.as_str(), origin.line, f),
                    ("dips.txt", 2, field)
                );
            }
            Err(other) => panic!("{line}: wrong error {other:?}"),
            Ok(_) => panic!("{line}: accepted"),
        }
    }
}
