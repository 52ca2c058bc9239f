//! What the monitoring section and a mud-pumping zone at it cost a step
//! on the moving window. Two lines of 1 km, alike but for the monitoring
//! section: at the middle of the line, where the zone (if any) is
//! centred, or 20 m from the line's far end, out of the car's reach. The
//! car's four wheels run at 250 km/h from 200 m before the middle to 200 m
//! past it on the default window (100.8 m, 30 m margins), the soil
//! explicit, dt = 1e-4 s; the two lines take each step in turn, the one
//! that goes first alternating, so that the machine's drift falls on both
//! alike. Prints per line the median and the mean time per step within
//! 50 m of the middle (car centre) and beyond, and the window models
//! built: the mean holds the builds and, with the contact, the kept
//! columns solved again after them.
//!
//! Run with `cargo run --release --no-default-features --bin section_bench
//! [-- mud m] [--contact]` (defaults 6.3 m, the wheel loads given; with
//! `--contact` the contact step, the wheels held at 0.9 mm).

use std::time::Instant;
use track_subgrade::line::{LineTrack, WindowSettings};
use track_subgrade::model::ContactWheel;
use track_subgrade::passage::{centred_case, static_wheels};
use track_subgrade::vehicle::VehicleParams;
use track_subgrade::{ModelError, TrackParams};

const LENGTH: f64 = 1_000.0;
const SPEED: f64 = 250.0 / 3.6;
const DT: f64 = 1e-4;
/// Run before and past the middle, and the stretch counted as near it, m.
const RUN: f64 = 200.0;
const NEAR: f64 = 50.0;
/// The wheels' displacement with the contact, m: about their static one.
const WHEEL_Z: f64 = 0.9e-3;

/// The 1 km line with `mud` m of mud pumping centred at its middle, its
/// monitoring section at `monitor` m (the middle if `None`).
fn line(mud: f64, monitor: Option<f64>) -> Result<LineTrack, ModelError> {
    let centred = centred_case(LENGTH, mud);
    LineTrack::new(TrackParams {
        monitor_x: monitor.unwrap_or(centred.monitor_x),
        explicit_soil: true,
        window: WindowSettings {
            length: 100.8,
            rear_margin: 30.0,
            front_margin: 30.0,
            ..WindowSettings::default()
        },
        ..centred
    })
}

/// Median and mean of the times, ms.
fn median_and_mean(mut times: Vec<f64>) -> (f64, f64) {
    let mean = times.iter().sum::<f64>() / times.len() as f64;
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], mean)
}

fn run(mud: f64, contact: bool) -> Result<(), ModelError> {
    let mut lines = [line(mud, None)?, line(mud, Some(LENGTH - 20.0))?];
    let middle = lines[0].line().monitor_x;
    let vehicle = VehicleParams::default();
    let hertz = vehicle.hertz_coefficient();
    let held = |centre: f64| -> Vec<ContactWheel> {
        static_wheels(&vehicle, centre)
            .iter()
            .map(|w| ContactWheel {
                x: w.x,
                wheel_z: WHEEL_Z,
            })
            .collect()
    };
    let first = middle - RUN;
    let mut forces = [vec![0.0; 4], vec![0.0; 4]];
    for (l, f) in lines.iter_mut().zip(&mut forces) {
        match contact {
            true => l.equilibrate_with_contact(&held(first), hertz, f)?,
            false => l.equilibrate(&static_wheels(&vehicle, first))?,
        }
    }
    let steps = (2.0 * RUN / SPEED / DT).round() as usize;
    // Per line, (near, beyond) times per step, ms.
    let mut times: [[Vec<f64>; 2]; 2] = Default::default();
    for k in 1..=steps {
        let centre = first + SPEED * DT * k as f64;
        let near = usize::from((centre - middle).abs() >= NEAR);
        for i in [k % 2, 1 - k % 2] {
            let start = Instant::now();
            match contact {
                true => lines[i].step_with_contact(DT, &held(centre), hertz, &mut forces[i])?,
                false => lines[i].step(DT, &static_wheels(&vehicle, centre))?,
            }
            times[i][near].push(start.elapsed().as_secs_f64() * 1e3);
        }
    }
    println!(
        "mud {mud} m, {}: ms per step, car centre within {NEAR} m of the middle and beyond",
        if contact {
            "the contact step"
        } else {
            "the wheel loads given"
        }
    );
    println!(
        "{:<28} {:>9} {:>9} {:>9} {:>9} {:>7}",
        "monitoring section", "near med", "near mean", "far med", "far mean", "builds"
    );
    for (i, name) in ["at the middle", "20 m from the far end"]
        .iter()
        .enumerate()
    {
        let [near, beyond] = std::mem::take(&mut times[i]);
        let ((nm, na), (fm, fa)) = (median_and_mean(near), median_and_mean(beyond));
        println!(
            "{name:<28} {nm:>9.4} {na:>9.4} {fm:>9.4} {fa:>9.4} {:>7}",
            lines[i].builds()
        );
    }
    Ok(())
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let contact = args
        .iter()
        .position(|a| a == "--contact")
        .map(|i| args.remove(i))
        .is_some();
    let mud = match args.first() {
        Some(a) => a.parse().unwrap_or_else(|_| {
            eprintln!("mud length {a:?} is not a number");
            std::process::exit(2)
        }),
        None => 6.3,
    };
    if let Err(e) = run(mud, contact) {
        eprintln!("{e}");
        std::process::exit(1);
    }
}
